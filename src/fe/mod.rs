//! Finite-element building blocks: meshes, quadrature and shape functions, the solid element,
//! the dof map and assembly into a fixed sparsity pattern.

pub mod assembly;
pub mod mesh;
pub mod quadrature;
pub mod solid;

pub use assembly::{DofMap, SparsityPattern};
pub use mesh::{Mesh, MeshError, Spacing};
pub use quadrature::Q4Geometry;
pub use solid::{solid_q4, Formulation, SolidElementOutput};
