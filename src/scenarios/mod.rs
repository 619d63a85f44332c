//! Scenario builders: parameters -> models with their loads and outputs.

pub mod bending_under_tension;
pub mod cutting;
pub mod draw_bead;
pub mod sliding_block;
pub mod strip_bending;
pub mod wear_profile;

use crate::model::Model;
use crate::solver::{IncrementRecord, NewtonSolver, SolverError, StepControl, Stepper};

/// Runs a load program of phases, each up to its end time with its own step control, on `model`,
/// calling `observe` with the rig's `outputs` after every committed increment.
fn run_phases<O>(model: &mut Model, solver: &mut NewtonSolver, phases: &[(f64, StepControl)], outputs: impl Fn(&Model) -> O, mut observe: impl FnMut(&Model, O, &IncrementRecord)) -> Result<Vec<IncrementRecord>, SolverError> {
    let mut records = Vec::new();
    for (t_end, control) in phases {
        let mut stepper = Stepper::new(control.clone());
        records.extend(stepper.advance(model, solver, *t_end, |m, rec| observe(m, outputs(m), rec))?);
    }
    Ok(records)
}
