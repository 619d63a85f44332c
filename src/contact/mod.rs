//! Frictional contact with wear: node-to-segment and segment-to-segment (mortar) penalty
//! contact, the mu(alpha) frictional return mapping of the report, Archard wear on the slave
//! nodes.

pub mod contribution;
pub mod friction;
pub mod mortar;
pub mod node_to_segment;
pub mod mortar_pair;
pub mod pair;
mod plane;
pub mod rigid;
pub mod surface;

pub use friction::{FrictionError, FrictionLaw, FrictionUpdate};
pub use contribution::{ContactBuffer, ContactContribution};
pub use pair::{ContactDiscretization, ContactPair, ContactParameters, ContactPointState, ContactStatus, NodeKinematics, SlaveNode};
pub use rigid::{profile_normals, FreeCoordinate, ProfilePiece, RigidMotion, RigidTool};
pub use surface::{MasterSurface, NodeRef};

/// Scalars the contact kinematics are written for: f64, or the dual numbers of `crate::dual`
/// whose derivative part carries the exact linearization used for the contact tangent.
pub trait Real: crate::dual::Scalar {}
impl<T: crate::dual::Scalar> Real for T {}

/// The cubic Hermite basis [h00, h10, h01, h11] at t (`derivative` 0), and its first and second
/// derivatives in t (1, 2): the master curves of node to segment and of mortar.
#[inline(always)]
pub(crate) fn hermite_basis<T: Real>(t: T, derivative: usize) -> [T; 4] {
    let (t2, t3) = (t * t, t * t * t);
    match derivative {
        0 => [t3 * 2.0 - t2 * 3.0 + 1.0, t3 - t2 * 2.0 + t, t2 * 3.0 - t3 * 2.0, t3 - t2],
        1 => [t2 * 6.0 - t * 6.0, t2 * 3.0 - t * 4.0 + 1.0, t * 6.0 - t2 * 6.0, t2 * 3.0 - t * 2.0],
        _ => [t * 12.0 - 6.0, t * 6.0 - 4.0, -(t * 12.0) + 6.0, t * 6.0 - 2.0],
    }
}
