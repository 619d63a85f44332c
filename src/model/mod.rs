//! Models assembled from the FE parts: bodies, boundary conditions, loads and their state.

pub mod loads;
pub mod solid_model;

pub use loads::{Amplitude, Dirichlet, EdgePressure, NodalLoad};
pub use solid_model::{PointResult, SolidModel, SolidState};
