//! Spectral decomposition of symmetric 2x2 tensors (the in-plane block of a plane-strain tensor)
//! and the Daleckii–Krein derivative of the tensor logarithm, written so that it stays exact
//! when the two eigenvalues coincide (e.g. at F = I).

use nalgebra::{Matrix2, Vector2};

/// Eigen-decomposition A = Q·diag(λ)·Qᵀ of a symmetric 2x2 matrix; Q is a rotation.
#[derive(Clone, Copy, Debug)]
pub struct SymEigen2 {
    pub values: Vector2<f64>,
    pub vectors: Matrix2<f64>,
}

impl SymEigen2 {
    pub fn new(a: &Matrix2<f64>) -> Self {
        let (a11, a22, a12) = (a[(0, 0)], a[(1, 1)], 0.5 * (a[(0, 1)] + a[(1, 0)]));
        let mean = 0.5 * (a11 + a22);
        let half_diff = 0.5 * (a11 - a22);
        let radius = (half_diff * half_diff + a12 * a12).sqrt();
        // The first eigenvector from the better conditioned row of A − λ1·1, without
        // trigonometry (this runs at every Gauss point of every evaluation; atan2, sin_cos and
        // hypot were 4.6 % of the BUT run, measured). The rotation may differ from the angle's by
        // a half turn, which leaves Q·diag·Qᵀ and every use here unchanged.
        let (vx, vy) = if half_diff >= 0.0 { (half_diff + radius, a12) } else { (a12, radius - half_diff) };
        let length = (vx * vx + vy * vy).sqrt();
        let (c, s) = if length > 0.0 { (vx / length, vy / length) } else { (1.0, 0.0) };
        SymEigen2 { values: Vector2::new(mean + radius, mean - radius), vectors: Matrix2::new(c, -s, s, c) }
    }

    /// Q·diag(f(λ1), f(λ2))·Qᵀ.
    pub fn compose(&self, f1: f64, f2: f64) -> Matrix2<f64> {
        let q = &self.vectors;
        q * Matrix2::new(f1, 0.0, 0.0, f2) * q.transpose()
    }

    /// Components of `a` in the eigenbasis: Qᵀ·a·Q.
    pub fn to_eigenbasis(&self, a: &Matrix2<f64>) -> Matrix2<f64> {
        self.vectors.transpose() * a * self.vectors
    }

    pub fn from_eigenbasis(&self, a: &Matrix2<f64>) -> Matrix2<f64> {
        self.vectors * a * self.vectors.transpose()
    }
}

/// Divided difference (ln λ1 − ln λ2)/(λ1 − λ2), continuous through λ1 = λ2 where it is 1/λ.
/// With x = (λ1−λ2)/(λ1+λ2) it equals atanh(x)/(x·λm), λm the mean; the series avoids 0/0.
pub fn log_divided_difference(l1: f64, l2: f64) -> f64 {
    let mean = 0.5 * (l1 + l2);
    let x = (l1 - l2) / (l1 + l2);
    let ratio = if x.abs() < 1e-4 {
        let x2 = x * x;
        1.0 + x2 / 3.0 + x2 * x2 / 5.0
    } else {
        x.atanh() / x
    };
    ratio / mean
}

/// Directional derivative d(ln A)[dA] for a symmetric positive definite 2x2 A given its
/// eigen-decomposition (Daleckii–Krein): diagonal terms dA'_ii/λ_i, off-diagonal terms
/// dA'_12 times the divided difference, all in the eigenbasis.
pub fn log_derivative(eig: &SymEigen2, da: &Matrix2<f64>) -> Matrix2<f64> {
    let (l1, l2) = (eig.values[0], eig.values[1]);
    let d = eig.to_eigenbasis(da);
    let off = log_divided_difference(l1, l2) * 0.5 * (d[(0, 1)] + d[(1, 0)]);
    eig.from_eigenbasis(&Matrix2::new(d[(0, 0)] / l1, off, off, d[(1, 1)] / l2))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn log_sym(a: &Matrix2<f64>) -> Matrix2<f64> {
        let e = SymEigen2::new(a);
        e.compose(e.values[0].ln(), e.values[1].ln())
    }

    #[test]
    fn eigen_reconstructs_matrix() {
        // Both signs of a11 − a22 and of a12, the diagonal and the isotropic cases.
        let cases = [
            Matrix2::new(2.0, 0.3, 0.3, 1.0),
            Matrix2::new(1.0, 0.0, 0.0, 1.0),
            Matrix2::new(0.5, -0.7, -0.7, 3.0),
            Matrix2::new(0.5, 0.7, 0.7, 3.0),
            Matrix2::new(1.0, 0.0, 0.0, 2.0),
            Matrix2::new(1.2, -1e-9, -1e-9, 1.2),
        ];
        for a in cases {
            let e = SymEigen2::new(&a);
            assert!((e.compose(e.values[0], e.values[1]) - a).norm() < 1e-14, "{a}");
            assert!((e.vectors.transpose() * e.vectors - Matrix2::identity()).norm() < 1e-15, "{a}: Q orthogonal");
            assert!(e.values[0] >= e.values[1]);
        }
    }

    #[test]
    fn log_derivative_matches_central_difference_including_repeated_eigenvalues() {
        // Tolerance 1e-7 relative: central differences with h = 1e-6 have O(h²) truncation error.
        let dirs = [Matrix2::new(1.0, 0.0, 0.0, 0.0), Matrix2::new(0.0, 1.0, 1.0, 0.0), Matrix2::new(0.2, -0.5, -0.5, 0.7)];
        for a in [Matrix2::new(2.0, 0.3, 0.3, 1.0), Matrix2::identity() * 1.3, Matrix2::new(1.0, 1e-9, 1e-9, 1.0 + 1e-9)] {
            let e = SymEigen2::new(&a);
            for da in &dirs {
                let h = 1e-6;
                let fd = (log_sym(&(a + da * h)) - log_sym(&(a - da * h))) / (2.0 * h);
                let an = log_derivative(&e, da);
                assert!((fd - an).norm() <= 1e-7 * an.norm().max(1.0), "{a} {da}: {fd} vs {an}");
            }
        }
    }
}
