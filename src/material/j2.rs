//! Finite-strain J2 elastoplasticity in plane strain (Simo 1992; de Souza Neto, Perić & Owen,
//! "Computational Methods for Plasticity", ch. 14):
//! - multiplicative split F = Fe·Fp, history kept as Cp⁻¹ and the equivalent plastic strain;
//! - Hencky hyperelasticity: Kirchhoff stress τ = K·tr(εe)·1 + 2G·dev(εe), εe = ½ ln be;
//! - exponential-map return mapping, which for isotropy is the small-strain radial return on the
//!   logarithmic trial strain, with a local Newton for the plastic multiplier;
//! - consistent tangent dP/dF from the algorithmic modulus D = dτ/dεe_trial, the derivative of
//!   the tensor logarithm and the push-forward of the trial left Cauchy–Green tensor.
//! Plane strain: F has the block form [[F2, 0], [0, 1]], so be and τ are block diagonal too.

use nalgebra::{Matrix2, Matrix4, Vector3};
use serde::{Deserialize, Serialize};

use super::hardening::Hardening;
use super::spectral::{log_divided_difference, SymEigen2};
use super::MaterialError;

/// History at one integration point, committed only after an increment has converged.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlasticState {
    /// In-plane block of Cp⁻¹ = (Fpᵀ·Fp)⁻¹, row major [c11, c12, c21, c22].
    pub cp_inv: [f64; 4],
    /// Out-of-plane component (Cp⁻¹)₃₃.
    pub cp_inv_33: f64,
    /// Equivalent plastic strain.
    pub eps_p: f64,
}

impl Default for PlasticState {
    fn default() -> Self {
        PlasticState { cp_inv: [1.0, 0.0, 0.0, 1.0], cp_inv_33: 1.0, eps_p: 0.0 }
    }
}

/// Result of one stress update at a given in-plane deformation gradient.
#[derive(Clone, Copy, Debug)]
pub struct StressUpdate {
    /// In-plane first Piola–Kirchhoff stress P (per unit reference volume).
    pub first_piola: Matrix2<f64>,
    /// dP/dF over the in-plane components, flattened row-major: index 2·i + J.
    pub tangent: Matrix4<f64>,
    /// In-plane Kirchhoff stress τ and its out-of-plane component τ33.
    pub kirchhoff: Matrix2<f64>,
    pub kirchhoff_33: f64,
    pub jacobian: f64,
    pub state: PlasticState,
    pub plastic: bool,
}

impl StressUpdate {
    /// Cauchy stress components [σxx, σyy, σzz, σxy].
    pub fn cauchy(&self) -> [f64; 4] {
        let j = self.jacobian;
        [self.kirchhoff[(0, 0)] / j, self.kirchhoff[(1, 1)] / j, self.kirchhoff_33 / j, self.kirchhoff[(0, 1)] / j]
    }
}

/// Von Mises equivalent of [σxx, σyy, σzz, σxy].
pub fn von_mises(s: &[f64; 4]) -> f64 {
    let [xx, yy, zz, xy] = *s;
    (0.5 * ((xx - yy).powi(2) + (yy - zz).powi(2) + (zz - xx).powi(2)) + 3.0 * xy * xy).sqrt()
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct J2Plasticity {
    /// Young's modulus [MPa].
    pub young: f64,
    pub poisson: f64,
    pub hardening: Hardening,
}

impl Default for J2Plasticity {
    fn default() -> Self {
        J2Plasticity { young: 210_000.0, poisson: 0.3, hardening: Hardening::default() }
    }
}

/// Local Newton on the plastic multiplier: relative tolerance on the yield function and limit.
const RETURN_TOLERANCE: f64 = 1e-13;
const RETURN_MAX_ITERATIONS: usize = 50;

impl J2Plasticity {
    pub fn validate(&self) -> Result<(), MaterialError> {
        if !(self.young.is_finite() && self.young > 0.0) {
            return Err(MaterialError::InvalidParameter(format!("Young's modulus must be > 0 (got {})", self.young)));
        }
        if !(self.poisson.is_finite() && self.poisson > -1.0 && self.poisson < 0.5) {
            return Err(MaterialError::InvalidParameter(format!(
                "Poisson's ratio must lie in (-1, 0.5) (got {})",
                self.poisson
            )));
        }
        self.hardening.validate()
    }

    pub fn shear_modulus(&self) -> f64 {
        self.young / (2.0 * (1.0 + self.poisson))
    }

    pub fn bulk_modulus(&self) -> f64 {
        self.young / (3.0 * (1.0 - 2.0 * self.poisson))
    }

    /// Stress update at the in-plane deformation gradient `f` from the committed `state`.
    pub fn update(&self, f: &Matrix2<f64>, state: &PlasticState) -> Result<StressUpdate, MaterialError> {
        self.update_with(f, state, true)
    }

    /// `update`, with the tangent only if `with_tangent` (zero otherwise): residual-only
    /// evaluations (the line search) skip its four directional derivatives.
    pub fn update_with(&self, f: &Matrix2<f64>, state: &PlasticState, with_tangent: bool) -> Result<StressUpdate, MaterialError> {
        let jac = f.determinant();
        if !(jac.is_finite() && jac > 0.0) {
            return Err(MaterialError::NonPositiveJacobian(jac));
        }
        let (g, k) = (self.shear_modulus(), self.bulk_modulus());
        let cp_inv = Matrix2::from_row_slice(&state.cp_inv);

        // Elastic predictor: be_trial = F·Cp⁻¹·Fᵀ, logarithmic trial strain in principal axes.
        let be_trial = f * cp_inv * f.transpose();
        let eig = SymEigen2::new(&be_trial);
        let (l1, l2) = (eig.values[0], eig.values[1]);
        if !(l1 > 0.0 && l2 > 0.0 && state.cp_inv_33 > 0.0) {
            return Err(MaterialError::NonPositiveJacobian(l1.min(l2)));
        }
        let eps_trial = Vector3::new(0.5 * l1.ln(), 0.5 * l2.ln(), 0.5 * state.cp_inv_33.ln());
        let vol = eps_trial.sum();
        let s_trial = (eps_trial - Vector3::repeat(vol / 3.0)) * (2.0 * g);
        let s_norm = s_trial.norm();
        let q_trial = (1.5f64).sqrt() * s_norm;

        // Plastic corrector: radial return with nonlinear hardening.
        let committed_yield = self.hardening.evaluate(state.eps_p);
        let (mut dgamma, mut slope, plastic) = (0.0, 0.0, q_trial - committed_yield.0 > 0.0);
        if plastic {
            let mut converged = false;
            for iteration in 0..RETURN_MAX_ITERATIONS {
                // The first iterate is Δγ = 0, where the committed yield stress is already known.
                let (sy, h) = if iteration == 0 { committed_yield } else { self.hardening.evaluate(state.eps_p + dgamma) };
                let phi = q_trial - 3.0 * g * dgamma - sy;
                slope = h;
                if phi.abs() <= RETURN_TOLERANCE * q_trial {
                    converged = true;
                    break;
                }
                dgamma += phi / (3.0 * g + h);
            }
            if !converged || !dgamma.is_finite() {
                return Err(MaterialError::ReturnMappingDiverged { q_trial, eps_p: state.eps_p });
            }
        }
        let factor = if plastic { 1.0 - 3.0 * g * dgamma / q_trial } else { 1.0 };
        let s = s_trial * factor;
        let tau_principal = s + Vector3::repeat(k * vol);
        let eps_e = s / (2.0 * g) + Vector3::repeat(vol / 3.0);

        let tau = eig.compose(tau_principal[0], tau_principal[1]);
        let f_inv = f.try_inverse().ok_or(MaterialError::NonPositiveJacobian(jac))?;
        let f_inv_t = f_inv.transpose();
        let first_piola = tau * f_inv_t;

        // Updated history: be = exp(2 εe), Cp⁻¹ = F⁻¹·be·F⁻ᵀ (F33 = 1). An elastic step leaves
        // Fp, so Cp⁻¹, as committed: be = be_trial, and F⁻¹·be_trial·F⁻ᵀ would only return Cp⁻¹
        // with the round-off of three exponentials and two products.
        let new_state = if plastic {
            let be = eig.compose((2.0 * eps_e[0]).exp(), (2.0 * eps_e[1]).exp());
            let cp_inv_new = f_inv * be * f_inv_t;
            PlasticState {
                cp_inv: [cp_inv_new[(0, 0)], cp_inv_new[(0, 1)], cp_inv_new[(1, 0)], cp_inv_new[(1, 1)]],
                cp_inv_33: (2.0 * eps_e[2]).exp(),
                eps_p: state.eps_p + dgamma,
            }
        } else {
            *state
        };

        // The tangent only if asked: its modulus, the divided difference (an atanh) and four
        // directional derivatives are wasted on residual-only evaluations.
        let mut tangent = Matrix4::zeros();
        if with_tangent {
            // Algorithmic modulus D = K 1⊗1 + 2G c1 I_dev + c2 N⊗N (de Souza Neto eq. 7.120), N the
            // unit trial deviator; it acts in the eigenbasis of be_trial, where N is diagonal.
            let (c1, c2) = if plastic {
                (factor, 6.0 * g * g * (dgamma / q_trial - 1.0 / (3.0 * g + slope)))
            } else {
                (1.0, 0.0)
            };
            let n = if s_norm > 0.0 { s_trial / s_norm } else { Vector3::zeros() };
            let dd = log_divided_difference(l1, l2);
            let ci_ft = cp_inv * f.transpose();

            let q = &eig.vectors;
            for col in 0..4 {
                let (i, jj) = (col / 2, col % 2);
                // dF = e_i ⊗ e_J: d be_trial = e_i ⊗ r + r ⊗ e_i with r = row J of Cp⁻¹·Fᵀ, which in
                // the eigenbasis is a ⊗ c + c ⊗ a with a = Qᵀ·e_i, c = Qᵀ·r.
                let a = q.row(i).transpose();
                let c = q.tr_mul(&ci_ft.row(jj).transpose());
                // dε = ½ d(ln be_trial) in the eigenbasis; its 33 component is zero.
                let de11 = a[0] * c[0] / l1;
                let de22 = a[1] * c[1] / l2;
                let de12 = 0.5 * dd * (a[0] * c[1] + c[0] * a[1]);
                let tr = de11 + de22;
                let nd = n[0] * de11 + n[1] * de22;
                let dt11 = k * tr + 2.0 * g * c1 * (de11 - tr / 3.0) + c2 * nd * n[0];
                let dt22 = k * tr + 2.0 * g * c1 * (de22 - tr / 3.0) + c2 * nd * n[1];
                let dt12 = 2.0 * g * c1 * de12;
                let dtau = eig.from_eigenbasis(&Matrix2::new(dt11, dt12, dt12, dt22));
                // dP = dτ·F⁻ᵀ − τ·F⁻ᵀ·dFᵀ·F⁻ᵀ, and τ·F⁻ᵀ·dFᵀ·F⁻ᵀ = (P·e_J) ⊗ (row i of F⁻ᵀ).
                let dp = dtau * f_inv_t - first_piola.column(jj) * f_inv_t.row(i);
                for row in 0..4 {
                    tangent[(row, col)] = dp[(row / 2, row % 2)];
                }
            }
        }

        Ok(StressUpdate {
            first_piola,
            tangent,
            kirchhoff: tau,
            kirchhoff_33: tau_principal[2],
            jacobian: jac,
            state: new_state,
            plastic,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Largest relative error between dP/dF and the central difference of P, h = 1e-7·|F|.
    /// Truncation O(h²) and round-off O(eps·|P|/h) both stay far below 1e-6 at this h.
    fn tangent_error(m: &J2Plasticity, f: &Matrix2<f64>, state: &PlasticState) -> f64 {
        let an = m.update(f, state).unwrap().tangent;
        let h = 1e-7;
        let mut fd = Matrix4::zeros();
        for col in 0..4 {
            let mut df = Matrix2::zeros();
            df[(col / 2, col % 2)] = h;
            let pp = m.update(&(f + df), state).unwrap().first_piola;
            let pm = m.update(&(f - df), state).unwrap().first_piola;
            let d = (pp - pm) / (2.0 * h);
            for row in 0..4 {
                fd[(row, col)] = d[(row / 2, row % 2)];
            }
        }
        (an - fd).norm() / an.norm()
    }

    fn plastic_history(m: &J2Plasticity, f: &Matrix2<f64>) -> PlasticState {
        let mut st = PlasticState::default();
        for i in 1..=5 {
            let fi = Matrix2::identity() + (f - Matrix2::identity()) * (i as f64 / 5.0);
            st = m.update(&fi, &st).unwrap().state;
        }
        st
    }

    #[test]
    fn an_elastic_step_leaves_the_committed_plastic_history_as_it_is() {
        // Contract: Fp does not change in an elastic step, so neither does Cp⁻¹ (nor eps_p).
        // From a plastic history (4 % stretch), a hundred elastic unload-reload steps commit
        // exactly the history they started from (recomputing F⁻¹·be·F⁻ᵀ instead would add the
        // round-off of three exponentials and two products at every step).
        let m = J2Plasticity::default();
        let f_plastic = Matrix2::new(1.04, 0.01, 0.0, 0.97);
        let st = plastic_history(&m, &f_plastic);
        assert!(st.eps_p > 0.0);
        let mut committed = st;
        for i in 0..100 {
            let back = Matrix2::new(1.04 - 2e-5 * (1 + i % 7) as f64, 0.01, 0.0, 0.97 + 1e-5 * (i % 3) as f64);
            let u = m.update(&back, &committed).unwrap();
            assert!(!u.plastic, "step {i} should be elastic");
            committed = u.state;
        }
        assert_eq!(committed, st);
    }

    #[test]
    fn material_tangent_matches_central_difference_elastic_small_strain() {
        let m = J2Plasticity::default();
        let f = Matrix2::new(1.0002, 0.0003, -0.0001, 0.9998);
        let u = m.update(&f, &PlasticState::default()).unwrap();
        assert!(!u.plastic);
        let err = tangent_error(&m, &f, &PlasticState::default());
        assert!(err < 1e-6, "relative tangent error {err}");
    }

    #[test]
    fn material_tangent_matches_central_difference_plastic_small_strain() {
        let m = J2Plasticity::default();
        let f = Matrix2::new(1.004, 0.002, 0.001, 0.997);
        let st = plastic_history(&m, &(Matrix2::identity() * 0.999 + Matrix2::new(0.002, 0.001, 0.0, -0.001)));
        let u = m.update(&f, &st).unwrap();
        assert!(u.plastic);
        let err = tangent_error(&m, &f, &st);
        assert!(err < 1e-6, "relative tangent error {err}");
    }

    #[test]
    fn material_tangent_matches_central_difference_at_stretch_1_5() {
        let m = J2Plasticity::default();
        // Plastic: stretch 1.5 with shear, from a plastically deformed history.
        let f = Matrix2::new(1.5, 0.2, -0.1, 1.0 / 1.5);
        let st = plastic_history(&m, &Matrix2::new(1.4, 0.15, -0.05, 0.72));
        assert!(m.update(&f, &st).unwrap().plastic);
        let err = tangent_error(&m, &f, &st);
        assert!(err < 1e-6, "plastic relative tangent error {err}");
        // Elastic at stretch 1.5: unload inside the yield surface of that history.
        let st_big = plastic_history(&m, &f);
        let f_el = f * Matrix2::new(0.9995, 0.0, 0.0, 1.0005);
        let u = m.update(&f_el, &st_big).unwrap();
        assert!(!u.plastic);
        let err = tangent_error(&m, &f_el, &st_big);
        assert!(err < 1e-6, "elastic relative tangent error {err}");
    }

    #[test]
    fn small_strain_elastic_response_is_linear_plane_strain_elasticity() {
        // Hooke's law in plane strain: σxx = (λ+2G)εxx + λεyy, σzz = λ(εxx+εyy); 1e-4 strains,
        // so the finite-strain terms are O(1e-4) relative.
        let m = J2Plasticity::default();
        let (exx, eyy) = (1e-5, -4e-6);
        let u = m.update(&Matrix2::new(1.0 + exx, 0.0, 0.0, 1.0 + eyy), &PlasticState::default()).unwrap();
        let (g, lam) = (m.shear_modulus(), m.bulk_modulus() - 2.0 * m.shear_modulus() / 3.0);
        let s = u.cauchy();
        assert!((s[0] - ((lam + 2.0 * g) * exx + lam * eyy)).abs() < 1e-3 * s[0].abs());
        assert!((s[2] - lam * (exx + eyy)).abs() < 1e-3 * s[2].abs());
    }

    #[test]
    fn plastic_state_lies_on_yield_surface_and_flow_is_isochoric() {
        let m = J2Plasticity::default();
        let f = Matrix2::new(1.3, 0.1, 0.0, 0.8);
        let u = m.update(&f, &PlasticState::default()).unwrap();
        assert!(u.plastic);
        let sy = m.hardening.evaluate(u.state.eps_p).0;
        // von Mises of the Kirchhoff stress equals sigma_y after return (to the Newton tolerance).
        let tau = [u.kirchhoff[(0, 0)], u.kirchhoff[(1, 1)], u.kirchhoff_33, u.kirchhoff[(0, 1)]];
        assert!((von_mises(&tau) - sy).abs() < 1e-9 * sy);
        // det Cp⁻¹ = 1: plastic flow preserves volume.
        let c = u.state.cp_inv;
        assert!(((c[0] * c[3] - c[1] * c[2]) * u.state.cp_inv_33 - 1.0).abs() < 1e-12);
    }
}
