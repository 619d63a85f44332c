//! Coulomb friction with a coefficient that softens with the internal variable alpha, integrated
//! by the report's elastic predictor / frictional return mapping (§2.2, appendix `contas` and
//! `gamma_form`):
//!   trial   T = t_T,n + eps_T·Δs,  Φ_trial = |T| − mu(alpha_n)·t_N
//!   slip    Φ(γ) = |T| − eps_T·γ − mu(alpha(γ))·t_N = 0,
//!           alpha(γ) = alpha_n + γ·[(1−ω) + ω·|T| − ω·eps_T·γ],   t_T = mu(alpha)·t_N·sign(T).
//! With ω = 0 alpha is the accumulated slip [mm], with ω = 1 the density of frictional work
//! [N/mm = N·mm/mm²].

use super::Real;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrictionError {
    #[error("frictional return mapping did not converge in {iterations} iterations (Φ_trial = {phi_trial:e}, t_N = {t_n:e}, alpha = {alpha:e})")]
    NotConverged { iterations: usize, phi_trial: f64, t_n: f64, alpha: f64 },
    #[error("invalid friction parameter: {0}")]
    InvalidParameter(String),
}

/// mu(alpha) = mu0 + a1·alpha + ... + a5·alpha^5 (the appendix's `rmua`), clamped at zero.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct FrictionLaw {
    pub mu0: f64,
    /// [a1, ..., a5]; units (N/mm)^-k for ω = 1, mm^-k for ω = 0.
    pub alpha_coefficients: [f64; 5],
    /// 0: alpha is the accumulated slip; 1: alpha is the frictional work density.
    pub omega: f64,
    /// Return-mapping Newton stops when |Δγ| <= tolerance·max|γ| (appendix: 1e-3; tighter
    /// here so that the global Newton keeps its quadratic rate).
    pub tolerance: f64,
    pub max_iterations: usize,
}

impl Default for FrictionLaw {
    fn default() -> Self {
        // Report §3.1: mu = 0.1 − 0.666e-3·alpha with alpha in kN/mm, i.e. a1 = −6.66e-7 mm/N.
        FrictionLaw { mu0: 0.1, alpha_coefficients: [-6.66e-7, 0.0, 0.0, 0.0, 0.0], omega: 1.0, tolerance: 1e-13, max_iterations: 50 }
    }
}

/// Result of the frictional update at one slave node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionUpdate<T> {
    /// Tangential traction, signed along the master tangent [MPa].
    pub traction: T,
    /// Slip multiplier γ [mm] (0 in stick).
    pub gamma: f64,
    pub alpha: f64,
    pub slip: bool,
    pub iterations: usize,
}

impl FrictionLaw {
    pub fn validate(&self) -> Result<(), FrictionError> {
        let ok = self.mu0.is_finite()
            && self.mu0 >= 0.0
            && self.alpha_coefficients.iter().all(|a| a.is_finite())
            && (self.omega == 0.0 || self.omega == 1.0)
            && self.tolerance > 0.0
            && self.tolerance < 1.0
            && self.max_iterations >= 1;
        if ok {
            Ok(())
        } else {
            Err(FrictionError::InvalidParameter(format!("need mu0 >= 0, finite coefficients, omega 0 or 1, 0 < tolerance < 1: {self:?}")))
        }
    }

    fn polynomial<T: Real>(&self, alpha: T) -> T {
        let mut p = T::from(0.0);
        for a in self.alpha_coefficients.iter().rev() {
            p = (p + *a) * alpha;
        }
        p + self.mu0
    }

    /// mu(alpha), clamped at zero.
    pub fn mu<T: Real>(&self, alpha: T) -> T {
        let p = self.polynomial(alpha);
        if p.re() > 0.0 { p } else { T::from(0.0) }
    }

    /// d mu / d alpha (zero where mu is clamped).
    pub fn dmu(&self, alpha: f64) -> f64 {
        if self.polynomial(alpha) <= 0.0 {
            return 0.0;
        }
        let mut d = 0.0;
        for (k, a) in self.alpha_coefficients.iter().enumerate().rev() {
            d = d * alpha + (k + 1) as f64 * a;
        }
        d
    }

    fn alpha<T: Real>(&self, alpha_n: f64, gamma: T, t_abs: T, eps_t: f64) -> T {
        let w = self.omega;
        gamma * (t_abs * w - gamma * (w * eps_t) + (1.0 - w)) + alpha_n
    }

    /// Φ(γ) of the γ-form.
    fn slip_function<T: Real>(&self, gamma: T, t_abs: T, t_n: T, alpha_n: f64, eps_t: f64) -> T {
        t_abs - gamma * eps_t - self.mu(self.alpha(alpha_n, gamma, t_abs, eps_t)) * t_n
    }

    /// Newton on γ exactly as the appendix's `gamma_form`, from γ = 0.
    pub fn gamma_form(&self, t_abs: f64, t_n: f64, alpha_n: f64, eps_t: f64) -> Result<(f64, usize), FrictionError> {
        let w = self.omega;
        let (mut gamma, mut gmax) = (0.0f64, 0.0f64);
        for iter in 1..=self.max_iterations {
            let alpha = self.alpha(alpha_n, gamma, t_abs, eps_t);
            let dalpha = (1.0 - w) + w * t_abs - 2.0 * w * eps_t * gamma;
            let fi = self.slip_function(gamma, t_abs, t_n, alpha_n, eps_t);
            let dfi = -eps_t - self.dmu(alpha) * dalpha * t_n;
            let dgamma = -fi / dfi;
            gamma += dgamma;
            gmax = gmax.max(gamma.abs());
            if !gamma.is_finite() {
                break;
            }
            // The appendix's test, or Φ at the round-off of its terms: when Φ_trial is tiny against
            // |T| (γ ≪ |T|/eps_T), the relative test on γ can ask for more digits than Φ has
            // (measured: 50 iterations with Φ_trial = 3e-4 of |T| ≈ 1 MPa, eps_T = 1e3).
            if dgamma.abs() <= self.tolerance * gmax || fi.abs() <= 4.0 * f64::EPSILON * (t_abs + self.mu(alpha) * t_n) {
                return Ok((gamma, iter));
            }
        }
        Err(FrictionError::NotConverged {
            iterations: self.max_iterations,
            phi_trial: t_abs - self.mu(alpha_n) * t_n,
            t_n,
            alpha: alpha_n,
        })
    }

    /// Elastic predictor and frictional corrector for trial traction `t_trial` (signed) and
    /// normal traction `t_n` >= 0. Generic over dual numbers: the converged γ is corrected by
    /// one Newton step in T, which carries the exact (implicit-function) derivatives of γ with
    /// respect to the trial and normal tractions into the returned traction.
    ///
    /// On the slip surface itself (Φ_trial = 0, as at the start of every increment of a node
    /// that was slipping) both branches give the same traction; the slip branch is taken when
    /// the node `was_slipping` or when mu·t_N = 0, so that the tangent is the one of the motion
    /// that continues rather than a stick spring of stiffness eps_T. "On the surface" means
    /// within `round_off` [MPa] of it: with eps_T ~ 1e11 the trial traction recomputed at the
    /// committed position carries eps_T·(round-off of the coordinates).
    pub fn update<T: Real>(&self, t_trial: T, t_n: T, alpha_n: f64, eps_t: f64, was_slipping: bool, round_off: f64) -> Result<FrictionUpdate<T>, FrictionError> {
        let t_abs = t_trial.abs();
        let capacity = self.mu(alpha_n) * t_n.re();
        let phi_trial = t_abs.re() - capacity;
        let on_surface = phi_trial >= -(1e-12 * capacity).max(round_off);
        // A node touching without load (t_N = 0) is not slipping: it starts loading in stick.
        let slip = phi_trial > 0.0 || (on_surface && ((was_slipping && t_n.re() > 0.0) || self.mu(alpha_n) == 0.0));
        if !slip {
            return Ok(FrictionUpdate { traction: t_trial, gamma: 0.0, alpha: alpha_n, slip: false, iterations: 0 });
        }
        let (gamma, iterations) = self.gamma_form(t_abs.re(), t_n.re(), alpha_n, eps_t)?;
        let w = self.omega;
        let alpha = self.alpha(alpha_n, gamma, t_abs.re(), eps_t);
        let dfi = -eps_t - self.dmu(alpha) * ((1.0 - w) + w * t_abs.re() - 2.0 * w * eps_t * gamma) * t_n.re();
        let gamma_d = T::from(gamma) - self.slip_function(T::from(gamma), t_abs, t_n, alpha_n, eps_t) / dfi;
        let alpha_d = self.alpha(alpha_n, gamma_d, t_abs, eps_t);
        let sign = if t_trial.re() >= 0.0 { 1.0 } else { -1.0 };
        Ok(FrictionUpdate { traction: self.mu(alpha_d) * t_n * sign, gamma, alpha, slip: true, iterations })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dual::{Dual, Scalar};

    fn linear(mu0: f64, c: f64, omega: f64) -> FrictionLaw {
        FrictionLaw { mu0, alpha_coefficients: [-c, 0.0, 0.0, 0.0, 0.0], omega, ..Default::default() }
    }

    #[test]
    fn return_mapping_omega0_matches_closed_form() {
        // docs/verification.md: γ = Φ_trial / (eps_T − c·t_N) for linear mu and ω = 0; 1e-12 relative.
        let (eps_t, t_n, c, alpha_n) = (1e4, 20.0, 1e-3, 5.0);
        let law = linear(0.1, c, 0.0);
        let t_trial = 3.7;
        let phi = t_trial - (0.1 - c * alpha_n) * t_n;
        let (gamma, _) = law.gamma_form(t_trial, t_n, alpha_n, eps_t).unwrap();
        let exact = phi / (eps_t - c * t_n);
        assert!((gamma - exact).abs() <= 1e-12 * exact.abs(), "{gamma} vs {exact}");
    }

    #[test]
    fn return_mapping_omega1_matches_root_of_quadratic() {
        // ω = 1, linear mu: −c·t_N·eps_T·γ² + (c·t_N·|T| − eps_T)·γ + Φ_trial = 0, the root
        // that tends to Φ_trial/eps_T as c -> 0; 1e-12 relative.
        let (eps_t, t_n, c, alpha_n) = (1e3, 20.0, 6.66e-4, 30.0);
        let law = linear(0.1, c, 1.0);
        let t_trial = 4.0;
        let phi = t_trial - (0.1 - c * alpha_n) * t_n;
        let (a, b, cc) = (-c * t_n * eps_t, c * t_n * t_trial - eps_t, phi);
        let exact = (-b - (b * b - 4.0 * a * cc).sqrt()) / (2.0 * a);
        let (gamma, _) = law.gamma_form(t_trial, t_n, alpha_n, eps_t).unwrap();
        assert!((gamma - exact).abs() <= 1e-12 * exact.abs(), "{gamma} vs {exact}");
        // The returned traction lies on the slip surface: |t_T| = mu(alpha)·t_N.
        let up = law.update(t_trial, t_n, alpha_n, eps_t, false, 0.0).unwrap();
        assert!(up.slip && (up.traction - law.mu(up.alpha) * t_n).abs() < 1e-12);
        assert!((up.alpha - (alpha_n + exact * (t_trial - eps_t * exact))).abs() < 1e-9);
    }

    #[test]
    fn return_mapping_converges_when_phi_trial_is_near_the_round_off_of_the_traction() {
        // The blank holder node that stopped a BUT run (eps_T = 1e3, the report's law): Φ_trial
        // = 3.2e-4 MPa against |T| ≈ 0.98 MPa, so γ ≈ 3.2e-7 mm and the appendix's test
        // |Δγ| <= 1e-13·γ asks for 3e-20 mm, below the round-off of Φ/eps_T (~2e-19): it ran
        // 50 iterations and failed. The root is the closed form of ω = 1 with linear mu (the
        // quadratic of `return_mapping_omega1_matches_root_of_quadratic`), 1e-9 relative (the
        // quadratic's own cancellation, b² ≫ 4ac).
        let law = FrictionLaw { mu0: 0.078, alpha_coefficients: [-6.66e-7, 0.0, 0.0, 0.0, 0.0], omega: 1.0, tolerance: 1e-13, max_iterations: 50 };
        let (eps_t, t_n, alpha_n) = (1e3, 12.55006370037614, 3.493749186255305);
        let t_trial = law.mu(alpha_n) * t_n + 3.1862249030745193e-4;
        let (gamma, _) = law.gamma_form(t_trial, t_n, alpha_n, eps_t).unwrap();
        let c = 6.66e-7;
        let phi = t_trial - law.mu(alpha_n) * t_n;
        let (a, b) = (-c * t_n * eps_t, c * t_n * t_trial - eps_t);
        // Root of a·γ² + b·γ + Φ = 0 near Φ/eps_T, in the form without cancellation.
        let exact = -2.0 * phi / (b - (b * b - 4.0 * a * phi).sqrt());
        assert!((gamma - exact).abs() <= 1e-9 * exact, "{gamma:e} vs {exact:e}");
    }

    #[test]
    fn nonpositive_trial_slip_function_sticks() {
        let law = FrictionLaw::default();
        let up = law.update(1.9, 20.0, 0.0, 1e11, false, 0.0).unwrap();
        assert!(!up.slip && up.gamma == 0.0 && up.traction == 1.9);
        let up = law.update(-2.0, 20.0, 0.0, 1e11, false, 0.0).unwrap();
        assert!(!up.slip && up.traction == -2.0);
    }

    #[test]
    fn mu_is_clamped_at_zero() {
        let law = linear(0.1, 1.0, 1.0);
        assert_eq!(law.mu(0.5), 0.0);
        assert_eq!(law.dmu(0.5), 0.0);
        assert!((law.mu(0.05f64) - 0.05).abs() < 1e-15);
    }

    #[test]
    fn traction_derivatives_match_central_differences() {
        // d t_T / d T and d t_T / d t_N from the dual correction vs central differences, h = 1e-4
        // (round-off ~1e-12, truncation ~1e-10): agreement to 1e-9 absolute (dimensionless
        // d/dT) or 1e-7 relative.
        for omega in [0.0, 1.0] {
            let law = FrictionLaw { mu0: 0.12, alpha_coefficients: [-2e-3, 1e-5, 0.0, 0.0, 0.0], omega, ..Default::default() };
            let (t0, n0, alpha_n, eps_t) = (-5.0, 20.0, 3.0, 500.0);
            let d_t = law.update(Dual::<1>::variable(t0, 0), <Dual<1> as Scalar>::from(n0), alpha_n, eps_t, false, 0.0).unwrap().traction.eps[0];
            let d_n = law.update(<Dual<1> as Scalar>::from(t0), Dual::<1>::variable(n0, 0), alpha_n, eps_t, false, 0.0).unwrap().traction.eps[0];
            let f = |t: f64, n: f64| law.update(t, n, alpha_n, eps_t, false, 0.0).unwrap().traction;
            let h = 1e-4;
            let fd_t = (f(t0 + h, n0) - f(t0 - h, n0)) / (2.0 * h);
            let fd_n = (f(t0, n0 + h) - f(t0, n0 - h)) / (2.0 * h);
            assert!((d_t - fd_t).abs() < 1e-7 * fd_t.abs().max(1e-2), "ω={omega}: {d_t} vs {fd_t}");
            assert!((d_n - fd_n).abs() < 1e-7 * fd_n.abs().max(1e-2), "ω={omega}: {d_n} vs {fd_n}");
        }
    }
}
