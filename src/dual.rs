//! Forward-mode dual numbers of fixed width for the hot contact kernels: `Dual<N>` carries a
//! gradient over N seeds, `Dual2<N, M>` a gradient and a Hessian (its upper triangle, M =
//! N(N+1)/2 entries). Plain arrays on the stack, no `Option` and no heap, so that a kernel of a
//! few hundred operations costs a few times its `f64` evaluation per derivative (num-dual's
//! general types were 50x for the gradient and 300x for an 8-variable Hessian on the mortar
//! segment, measured with `bench mortar-kernel`).
//!
//! Only what the kernels need: the four operations (with `f64` on either side), `sqrt`, and the
//! real part. The `Scalar` trait lets one kernel be written once for `f64` and for these.

use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// A real number, or one that carries derivatives: what the mortar kinematics are written for.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
    + SubAssign
{
    /// A constant (no derivatives).
    fn from(v: f64) -> Self;
    /// The value.
    fn re(&self) -> f64;
    fn sqrt(self) -> Self;
    /// h(self) for a function h of one variable, from its value, first and second derivatives
    /// at `self.re()`: one operation where h's own arithmetic would take many.
    fn compose(self, h: f64, dh: f64, d2h: f64) -> Self;
    /// Carries no derivatives (a plain number, or a dual number that is not seeded).
    fn is_constant(&self) -> bool;
    /// |self|, with the derivatives of the branch its value is on.
    #[inline(always)]
    fn abs(self) -> Self {
        if self.re() < 0.0 {
            -self
        } else {
            self
        }
    }
}

impl Scalar for f64 {
    fn from(v: f64) -> Self {
        v
    }
    fn re(&self) -> f64 {
        *self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn compose(self, h: f64, _: f64, _: f64) -> Self {
        h
    }
    #[inline(always)]
    fn is_constant(&self) -> bool {
        true
    }
}

/// Value and gradient over N seeds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const N: usize> {
    pub re: f64,
    pub eps: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// The seed variable k with value v (∂/∂x_k = 1).
    #[inline(always)]
    pub fn variable(v: f64, k: usize) -> Self {
        let mut eps = [0.0; N];
        eps[k] = 1.0;
        Self { re: v, eps }
    }

    /// f(self) from f, f'.
    #[inline(always)]
    fn chain(self, f: f64, df: f64) -> Self {
        Self { re: f, eps: self.eps.map(|e| df * e) }
    }
}

impl<const N: usize> Scalar for Dual<N> {
    #[inline(always)]
    fn from(v: f64) -> Self {
        Self { re: v, eps: [0.0; N] }
    }
    #[inline(always)]
    fn re(&self) -> f64 {
        self.re
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let s = self.re.sqrt();
        self.chain(s, 0.5 / s)
    }
    #[inline(always)]
    fn compose(self, h: f64, dh: f64, _: f64) -> Self {
        self.chain(h, dh)
    }
    #[inline(always)]
    fn is_constant(&self) -> bool {
        self.eps.iter().all(|e| *e == 0.0)
    }
}

/// Value, gradient and Hessian over N seeds (symmetric: only its upper triangle i <= j is
/// computed and stored, packed in M = N(N+1)/2 entries, which halves the work and the bytes
/// each operation moves; read it with `hessian`). Values known to be
/// constant skip the derivative arithmetic: in a contact kernel with a rigid slave most of the
/// slave's geometry is constant, and an operation with a constant costs a scaling at most.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual2<const N: usize, const M: usize> {
    pub re: f64,
    pub grad: [f64; N],
    /// The upper triangle row by row.
    hess: [f64; M],
    /// The derivatives are zero (not merely were found zero: set by construction only).
    constant: bool,
}

impl<const N: usize, const M: usize> Dual2<N, M> {
    const PACKED: () = assert!(M == N * (N + 1) / 2, "Dual2<N, M> needs M = N(N+1)/2");

    /// The seed variable k with value v.
    #[inline(always)]
    pub fn variable(v: f64, k: usize) -> Self {
        let mut d = <Self as Scalar>::from(v);
        d.grad[k] = 1.0;
        d.constant = false;
        d
    }

    /// ∂²/∂x_i∂x_j.
    #[inline(always)]
    pub fn hessian(&self, i: usize, j: usize) -> f64 {
        let (i, j) = (i.min(j), i.max(j));
        // Row i starts after the rows r < i of N − r entries each.
        self.hess[i * N - i * i.saturating_sub(1) / 2 + j - i]
    }

    /// f(self) from f, f', f'': ∇f = f'·∇x, ∇²f = f'·∇²x + f''·∇x ∇xᵀ.
    #[inline(always)]
    fn chain(self, f: f64, df: f64, d2f: f64) -> Self {
        if self.constant {
            return Scalar::from(f);
        }
        let mut r = Self { re: f, grad: self.grad.map(|g| df * g), hess: self.hess, constant: false };
        let mut k = 0;
        for i in 0..N {
            for j in i..N {
                r.hess[k] = df * self.hess[k] + d2f * self.grad[i] * self.grad[j];
                k += 1;
            }
        }
        r
    }
}

impl<const N: usize, const M: usize> Scalar for Dual2<N, M> {
    #[inline(always)]
    fn from(v: f64) -> Self {
        let () = Self::PACKED;
        Self { re: v, grad: [0.0; N], hess: [0.0; M], constant: true }
    }
    #[inline(always)]
    fn re(&self) -> f64 {
        self.re
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let s = self.re.sqrt();
        self.chain(s, 0.5 / s, -0.25 / (s * self.re))
    }
    #[inline(always)]
    fn compose(self, h: f64, dh: f64, d2h: f64) -> Self {
        self.chain(h, dh, d2h)
    }
    #[inline(always)]
    fn is_constant(&self) -> bool {
        self.constant
    }
}

// The four operations, once per type: value, then derivatives by the product and quotient rules.
impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, b: Self) -> Self {
        Self { re: self.re + b.re, eps: std::array::from_fn(|i| self.eps[i] + b.eps[i]) }
    }
}
impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, b: Self) -> Self {
        Self { re: self.re - b.re, eps: std::array::from_fn(|i| self.eps[i] - b.eps[i]) }
    }
}
#[allow(clippy::suspicious_arithmetic_impl)] // the product and quotient rules
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        Self { re: self.re * b.re, eps: std::array::from_fn(|i| self.re * b.eps[i] + b.re * self.eps[i]) }
    }
}
#[allow(clippy::suspicious_arithmetic_impl)] // the product and quotient rules
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, b: Self) -> Self {
        let inv = 1.0 / b.re;
        let q = self.re / b.re;
        Self { re: q, eps: std::array::from_fn(|i| (self.eps[i] - q * b.eps[i]) * inv) }
    }
}
impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, b: f64) -> Self {
        Self { re: self.re * b, eps: self.eps.map(|e| e * b) }
    }
}

impl<const N: usize, const M: usize> Dual2<N, M> {
    /// self ± b with derivatives.
    #[inline(always)]
    fn add_scaled(mut self, b: &Self, sign: f64) -> Self {
        self.re += sign * b.re;
        if b.constant {
            return self;
        }
        if self.constant {
            let mut r = *b * sign;
            r.re = self.re;
            return r;
        }
        for (g, bg) in self.grad.iter_mut().zip(&b.grad) {
            *g += sign * bg;
        }
        for (h, bh) in self.hess.iter_mut().zip(&b.hess) {
            *h += sign * bh;
        }
        self
    }
}
impl<const N: usize, const M: usize> Add for Dual2<N, M> {
    type Output = Self;
    #[inline(always)]
    fn add(self, b: Self) -> Self {
        self.add_scaled(&b, 1.0)
    }
}
impl<const N: usize, const M: usize> Sub for Dual2<N, M> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, b: Self) -> Self {
        self.add_scaled(&b, -1.0)
    }
}
#[allow(clippy::suspicious_arithmetic_impl)] // the product and quotient rules
impl<const N: usize, const M: usize> Mul for Dual2<N, M> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        match (self.constant, b.constant) {
            (true, true) => return Scalar::from(self.re * b.re),
            (true, false) => return b * self.re,
            (false, true) => return self * b.re,
            (false, false) => {}
        }
        let mut r = Self { re: self.re * b.re, grad: std::array::from_fn(|i| self.re * b.grad[i] + b.re * self.grad[i]), hess: self.hess, constant: false };
        let mut k = 0;
        for i in 0..N {
            for j in i..N {
                r.hess[k] = self.re * b.hess[k] + b.re * self.hess[k] + self.grad[i] * b.grad[j] + b.grad[i] * self.grad[j];
                k += 1;
            }
        }
        r
    }
}
#[allow(clippy::suspicious_arithmetic_impl)] // the product and quotient rules
impl<const N: usize, const M: usize> Div for Dual2<N, M> {
    type Output = Self;
    #[inline(always)]
    fn div(self, b: Self) -> Self {
        if b.constant {
            let mut r = self * (1.0 / b.re);
            r.re = self.re / b.re;
            return r;
        }
        // q = a/b from a = q·b: ∇q = (∇a − q∇b)/b, ∇²q = (∇²a − q∇²b − ∇q∇bᵀ − ∇b∇qᵀ)/b.
        let inv = 1.0 / b.re;
        let q = self.re / b.re;
        let grad = std::array::from_fn(|i| (self.grad[i] - q * b.grad[i]) * inv);
        let mut r = Self { re: q, grad, hess: self.hess, constant: false };
        let mut k = 0;
        for i in 0..N {
            for j in i..N {
                r.hess[k] = (self.hess[k] - q * b.hess[k] - grad[i] * b.grad[j] - b.grad[i] * grad[j]) * inv;
                k += 1;
            }
        }
        r
    }
}
impl<const N: usize, const M: usize> Mul<f64> for Dual2<N, M> {
    type Output = Self;
    #[inline(always)]
    fn mul(mut self, b: f64) -> Self {
        self.re *= b;
        if !self.constant {
            self.grad.iter_mut().chain(self.hess.iter_mut()).for_each(|v| *v *= b);
        }
        self
    }
}

/// Compound assignment and operations with plain numbers, the same for both types.
macro_rules! scalar_ops {
    ($t:ident $(, $m:ident)?) => {
        impl<const N: usize $(, const $m: usize)?> AddAssign for $t<N $(, $m)?> {
            #[inline(always)]
            fn add_assign(&mut self, b: Self) {
                *self = *self + b;
            }
        }
        impl<const N: usize $(, const $m: usize)?> SubAssign for $t<N $(, $m)?> {
            #[inline(always)]
            fn sub_assign(&mut self, b: Self) {
                *self = *self - b;
            }
        }
        impl<const N: usize $(, const $m: usize)?> Neg for $t<N $(, $m)?> {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                self * -1.0
            }
        }
        impl<const N: usize $(, const $m: usize)?> Add<f64> for $t<N $(, $m)?> {
            type Output = Self;
            #[inline(always)]
            fn add(mut self, b: f64) -> Self {
                self.re += b;
                self
            }
        }
        impl<const N: usize $(, const $m: usize)?> Sub<f64> for $t<N $(, $m)?> {
            type Output = Self;
            #[inline(always)]
            fn sub(mut self, b: f64) -> Self {
                self.re -= b;
                self
            }
        }
        impl<const N: usize $(, const $m: usize)?> Div<f64> for $t<N $(, $m)?> {
            type Output = Self;
            #[inline(always)]
            fn div(self, b: f64) -> Self {
                let mut r = self * (1.0 / b);
                r.re = self.re / b;
                r
            }
        }
    };
}
scalar_ops!(Dual);
scalar_ops!(Dual2, M);

#[cfg(test)]
mod tests {
    use super::*;
    use num_dual::{Dual2SVec64, DualNum};

    /// A function with every operation of the trait, written once.
    fn f<T: Scalar>(x: [T; 3]) -> T {
        let [a, b, c] = x;
        let s = (a * a + b * 3.0 + 2.0).sqrt();
        (s - c) / (a * b + 1.5) + (-c) * s * 0.5 - (b / 4.0) + a * (2.0 - c.re()) - 1.0
    }

    /// The same function for num-dual's Dual2 (an independent implementation).
    fn f_num_dual(x: [Dual2SVec64<3>; 3]) -> Dual2SVec64<3> {
        let [a, b, c] = x;
        let s = (a * a + b * 3.0 + 2.0).sqrt();
        (s - c) / (a * b + 1.5) + (-c) * s * 0.5 - (b / 4.0) + a * (2.0 - c.re) - 1.0
    }

    #[test]
    fn derivatives_agree_with_num_dual_to_round_off() {
        let x = [0.7, -0.3, 1.9];
        let d1 = f([0, 1, 2].map(|k| Dual::<3>::variable(x[k], k)));
        let d2 = f([0, 1, 2].map(|k| Dual2::<3, 6>::variable(x[k], k)));
        let r = f_num_dual([0, 1, 2].map(|k| Dual2SVec64::<3>::from_re(x[k]).derivative(k)));
        let g = r.v1.unwrap_generic(nalgebra::U1, nalgebra::Const::<3>);
        let h = r.v2.unwrap_generic(nalgebra::Const::<3>, nalgebra::Const::<3>);
        assert!((d1.re - r.re).abs() < 1e-15 && (d2.re - r.re).abs() < 1e-15 && (f(x) - r.re).abs() < 1e-15);
        for i in 0..3 {
            assert!((d1.eps[i] - g[i]).abs() < 1e-14, "gradient {i}: {} vs {}", d1.eps[i], g[i]);
            assert!((d2.grad[i] - g[i]).abs() < 1e-14, "gradient {i}: {} vs {}", d2.grad[i], g[i]);
            for j in 0..3 {
                assert!((d2.hessian(i, j) - h[(i, j)]).abs() < 1e-13, "Hessian {i}{j}: {} vs {}", d2.hessian(i, j), h[(i, j)]);
            }
        }
    }
}
