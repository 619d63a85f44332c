//! Load stepping with automatic cutback: an increment that fails is abandoned (the problem's
//! committed state is untouched) and retried at half the size; easy increments let it grow.

use serde::{Deserialize, Serialize};

use super::newton::{NewtonReport, NewtonSolver, SolverError};
use super::problem::IncrementalProblem;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct StepControl {
    pub initial_increment: f64,
    pub min_increment: f64,
    pub max_increment: f64,
    /// Factor applied after an increment that took at most `easy_iterations` iterations.
    pub growth: f64,
    pub easy_iterations: usize,
    pub cutback: f64,
    /// Bound on the committed increments of one `advance` call (work per call is bounded).
    pub max_increments: usize,
}

impl Default for StepControl {
    fn default() -> Self {
        StepControl { initial_increment: 0.1, min_increment: 1e-6, max_increment: 0.1, growth: 1.5, easy_iterations: 4, cutback: 0.5, max_increments: usize::MAX }
    }
}

impl StepControl {
    pub fn validate(&self) -> Result<(), String> {
        let ok = self.min_increment > 0.0
            && self.min_increment <= self.initial_increment
            && self.initial_increment <= self.max_increment
            && self.max_increment.is_finite()
            && self.growth >= 1.0
            && self.cutback > 0.0
            && self.cutback < 1.0;
        if ok {
            Ok(())
        } else {
            Err(format!("invalid step control: {self:?}"))
        }
    }
}

#[derive(Clone, Debug)]
pub struct IncrementRecord {
    pub time: f64,
    pub increment: f64,
    pub newton: NewtonReport,
    /// Failed attempts before this increment converged.
    pub cutbacks: usize,
}

/// Stateful stepper: remembers the current increment size between calls.
#[derive(Clone, Debug)]
pub struct Stepper {
    pub control: StepControl,
    pub increment: f64,
}

impl Stepper {
    pub fn new(control: StepControl) -> Self {
        let increment = control.initial_increment;
        Stepper { control, increment }
    }

    /// Advances `problem` to `t_end`, calling `on_increment` after each committed increment.
    /// On error the problem is left at the last committed increment.
    pub fn advance<P: IncrementalProblem>(
        &mut self,
        problem: &mut P,
        newton: &mut NewtonSolver,
        t_end: f64,
        mut on_increment: impl FnMut(&P, &IncrementRecord),
    ) -> Result<Vec<IncrementRecord>, SolverError> {
        self.control.validate().map_err(SolverError::Settings)?;
        let mut records = Vec::new();
        let mut x = Vec::new();
        let mut cutbacks = 0;
        // Relative slack so that round-off does not leave a sliver increment at the end.
        let eps = 1e-12 * t_end.abs().max(1.0);
        while problem.time() < t_end - eps {
            if records.len() >= self.control.max_increments {
                return Err(SolverError::TooManyIncrements { time: problem.time(), limit: self.control.max_increments });
            }
            let t0 = problem.time();
            let dt = self.increment.min(t_end - t0);
            let t1 = if t_end - (t0 + dt) <= eps { t_end } else { t0 + dt };
            let attempt = problem.begin_increment(t1, &mut x).map_err(SolverError::from).and_then(|_| newton.solve(problem, &mut x));
            match attempt {
                Ok(report) => {
                    problem.commit(&x);
                    let rec = IncrementRecord { time: t1, increment: t1 - t0, newton: report, cutbacks };
                    on_increment(problem, &rec);
                    if rec.newton.iterations <= self.control.easy_iterations && cutbacks == 0 {
                        self.increment = (self.increment * self.control.growth).min(self.control.max_increment);
                    }
                    cutbacks = 0;
                    records.push(rec);
                }
                Err(e) => {
                    let next = dt * self.control.cutback;
                    if next < self.control.min_increment {
                        return Err(SolverError::StepTooSmall { time: t0, dt: next, last: Box::new(e) });
                    }
                    self.increment = next;
                    cutbacks += 1;
                }
            }
        }
        Ok(records)
    }
}
