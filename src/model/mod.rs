//! Models assembled from the FE parts: bodies, boundary conditions, loads and their state.

pub mod loads;
pub mod fe_model;
pub mod thinning;
pub mod sliding_frame;

pub use loads::{Amplitude, Dirichlet, EdgePressure, NodalLoad};
pub use fe_model::{PointResult, Model, ModelState};
