//! Frictional contact with wear: node-to-segment penalty contact, the mu(alpha) frictional
//! return mapping of the report, Archard wear on the slave nodes.

pub mod friction;

pub use friction::{FrictionError, FrictionLaw, FrictionUpdate};

/// Scalars the contact kinematics are written for: f64, or dual numbers whose derivative part
/// carries the exact linearization (num-dual) used for the contact tangent.
pub trait Real: num_dual::DualNum<Primitive = f64> + Copy {}
impl<T: num_dual::DualNum<Primitive = f64> + Copy> Real for T {}
