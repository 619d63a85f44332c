//! Constitutive models: finite-strain J2 plasticity with nonlinear isotropic hardening.

pub mod hardening;
pub mod j2;
pub mod spectral;

pub use hardening::Hardening;
pub use j2::{J2Plasticity, PlasticState, StressUpdate};

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MaterialError {
    #[error("invalid material parameter: {0}")]
    InvalidParameter(String),
    #[error("deformation gradient with non-positive determinant ({0})")]
    NonPositiveJacobian(f64),
    #[error("plastic return mapping did not converge (q_trial = {q_trial}, eps_p = {eps_p})")]
    ReturnMappingDiverged { q_trial: f64, eps_p: f64 },
}
