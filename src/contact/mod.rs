//! Frictional contact with wear: node-to-segment and segment-to-segment (mortar) penalty
//! contact, the mu(alpha) frictional return mapping of the report, Archard wear on the slave
//! nodes.

pub mod contribution;
pub mod friction;
pub mod mortar;
pub mod node_to_segment;
pub mod mortar_pair;
pub mod pair;
pub mod rigid;
pub mod surface;

pub use friction::{FrictionError, FrictionLaw, FrictionUpdate};
pub use contribution::{ContactBuffer, ContactContribution};
pub use pair::{ContactDiscretization, ContactPair, ContactParameters, ContactPointState, ContactStatus, NodeKinematics, SlaveNode};
pub use rigid::{profile_normals, FreeCoordinate, ProfilePiece, RigidMotion, RigidTool};
pub use surface::{MasterSurface, NodeRef};

/// Scalars the contact kinematics are written for: f64, or dual numbers whose derivative part
/// carries the exact linearization (num-dual) used for the contact tangent.
pub trait Real: num_dual::DualNum<Primitive = f64> + Copy {}
impl<T: num_dual::DualNum<Primitive = f64> + Copy> Real for T {}
