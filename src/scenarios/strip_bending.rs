//! Cantilever strip in plastic bending: the solid solver's demo and benchmark problem.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::fe::{Formulation, Mesh, Spacing};
use crate::material::J2Plasticity;
use crate::model::{Dirichlet, Model};
use crate::solver::ProblemError;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct StripBending {
    /// Length and thickness [mm].
    pub length: f64,
    pub thickness: f64,
    pub elements_along: usize,
    pub elements_through: usize,
    /// Downward displacement of the free end at t = 1 [mm].
    pub tip_displacement: f64,
    pub material: J2Plasticity,
    pub formulation: Formulation,
}

impl Default for StripBending {
    fn default() -> Self {
        StripBending {
            length: 100.0,
            thickness: 10.0,
            elements_along: 100,
            elements_through: 10,
            tip_displacement: 10.0,
            material: J2Plasticity::default(),
            formulation: Formulation::MixedQ1P0,
        }
    }
}

/// The model and the node set of the loaded end (for the reaction).
pub fn build(p: &StripBending) -> Result<(Model, Vec<usize>), ProblemError> {
    let mesh = Mesh::rectangle(Vector2::zeros(), p.length, p.thickness, p.elements_along, p.elements_through, Spacing::Uniform, Spacing::Uniform)
        .map_err(|e| ProblemError::Other(e.to_string()))?;
    let left = mesh.node_sets["left"].clone();
    let right = mesh.node_sets["right"].clone();
    let bcs = vec![Dirichlet::fixed(&left, 0), Dirichlet::fixed(&left, 1), Dirichlet::ramp(&right, 1, -p.tip_displacement)];
    let model = Model::new(mesh, p.material.clone(), p.formulation, bcs, vec![], vec![])?;
    Ok((model, right))
}
