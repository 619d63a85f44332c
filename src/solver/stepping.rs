//! Load stepping with automatic cutback: an increment that fails is abandoned (the problem's
//! committed state is untouched) and retried at half the size; easy increments let it grow.

use serde::{Deserialize, Serialize};

use super::newton::{NewtonReport, NewtonSolver, Predictor, SolverError};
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
    /// Bound on the residual evaluations of one `advance` call (each an assembly; the line
    /// search's trials and failed attempts included): what makes a call that cannot succeed give
    /// up after a bounded amount of work. Evaluations, not Newton iterations, because a failing
    /// attempt backtracks in most of its iterations (measured on the BUT with a 1e21 Pa/m
    /// penalty: 4.3 evaluations per iteration, against 1.1 in a converging one).
    pub max_evaluations: usize,
    /// Failed attempts in a row (each halving the increment) before the increment is given up.
    pub max_cutbacks_in_row: usize,
}

impl Default for StepControl {
    fn default() -> Self {
        StepControl { initial_increment: 0.1, min_increment: 1e-6, max_increment: 0.1, growth: 1.5, easy_iterations: 4, cutback: 0.5, max_increments: usize::MAX, max_evaluations: usize::MAX, max_cutbacks_in_row: usize::MAX }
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
            && self.cutback < 1.0
            && self.max_increments >= 1
            && self.max_evaluations >= 1
            && self.max_cutbacks_in_row >= 1;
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
        let (iterations_before, evaluations_before) = (newton.timings.iterations, newton.timings.evaluations);
        // Relative slack so that round-off does not leave a sliver increment at the end.
        let eps = 1e-12 * t_end.abs().max(1.0);
        while problem.time() < t_end - eps {
            if records.len() >= self.control.max_increments {
                return Err(SolverError::TooManyIncrements { time: problem.time(), limit: self.control.max_increments });
            }
            let t0 = problem.time();
            // Nothing to solve where nothing is applied (the problems are rate independent): a
            // converged state stays converged, and the stress-free initial one stays so, also
            // where a mortar contact meets it with a small interference that nothing would hold
            // the strip against without load (docs/contact.md).
            if !problem.loads_change(t_end) {
                problem.hold(t_end);
                let rec = IncrementRecord { time: t_end, increment: t_end - t0, newton: NewtonReport::default(), cutbacks: 0 };
                on_increment(problem, &rec);
                records.push(rec);
                break;
            }
            let dt = self.increment.min(t_end - t0);
            let t1 = if t_end - (t0 + dt) <= eps { t_end } else { t0 + dt };
            let attempt = problem
                .begin_increment(t1, &mut x)
                .map_err(SolverError::from)
                .and_then(|_| {
                    if newton.settings.predictor == Predictor::Extrapolated {
                        problem.extrapolate(t1, &mut x);
                    }
                    newton.solve(problem, &mut x)
                });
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
                    let (evaluations, iterations) = (newton.timings.evaluations - evaluations_before, newton.timings.iterations - iterations_before);
                    if evaluations >= self.control.max_evaluations && problem.time() < t_end - eps {
                        return Err(SolverError::WorkLimit { time: problem.time(), target: t_end, evaluations, iterations, last: None });
                    }
                }
                Err(e) => {
                    let next = dt * self.control.cutback;
                    if next < self.control.min_increment {
                        return Err(SolverError::StepTooSmall { time: t0, dt: next, last: Box::new(e) });
                    }
                    if cutbacks + 1 >= self.control.max_cutbacks_in_row {
                        return Err(SolverError::TooManyCutbacks { time: t0, cutbacks: cutbacks + 1, dt, last: Box::new(e) });
                    }
                    let (evaluations, iterations) = (newton.timings.evaluations - evaluations_before, newton.timings.iterations - iterations_before);
                    if evaluations >= self.control.max_evaluations {
                        return Err(SolverError::WorkLimit { time: t0, target: t_end, evaluations, iterations, last: Some(Box::new(e)) });
                    }
                    self.increment = next;
                    cutbacks += 1;
                }
            }
        }
        Ok(records)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::{Evaluation, NewtonSettings, NonlinearProblem, ProblemError, TangentRef};
    use faer::sparse::SymbolicSparseColMat;

    /// One unknown whose residual r = x − t² Newton meets in one iteration, unless `stuck`:
    /// then r = 1 whatever x (Newton's step never helps), so every attempt fails.
    struct Scalar {
        stuck: bool,
        time: f64,
        trial_time: f64,
        x: f64,
        pattern: SymbolicSparseColMat<usize>,
        values: [f64; 1],
    }

    impl Scalar {
        fn new(stuck: bool) -> Self {
            let pattern = SymbolicSparseColMat::new_checked(1, 1, vec![0, 1], None, vec![0]);
            Scalar { stuck, time: 0.0, trial_time: 0.0, x: 0.0, pattern, values: [1.0] }
        }
    }

    impl NonlinearProblem for Scalar {
        fn size(&self) -> usize {
            1
        }
        fn evaluate(&mut self, x: &[f64], r: &mut [f64], _: bool) -> Result<Evaluation, ProblemError> {
            r[0] = if self.stuck { 1.0 } else { x[0] - self.trial_time.powi(2) };
            Ok(Evaluation { force_scale: 1.0, noise: 0.0 })
        }
        fn tangent(&self) -> TangentRef<'_> {
            TangentRef { version: 0, symbolic: self.pattern.as_ref(), values: &self.values, border: 0 }
        }
    }

    impl IncrementalProblem for Scalar {
        fn time(&self) -> f64 {
            self.time
        }
        fn begin_increment(&mut self, time: f64, x: &mut Vec<f64>) -> Result<(), ProblemError> {
            self.trial_time = time;
            *x = vec![self.x];
            Ok(())
        }
        fn commit(&mut self, x: &[f64]) {
            (self.time, self.x) = (self.trial_time, x[0]);
        }
        fn hold(&mut self, time: f64) {
            self.time = time;
        }
    }

    fn newton() -> NewtonSolver {
        NewtonSolver::new(NewtonSettings { max_iterations: 5, line_search: false, ..Default::default() })
    }

    #[test]
    fn a_hopeless_increment_gives_up_after_the_cutbacks_in_a_row() {
        let (mut p, mut n) = (Scalar::new(true), newton());
        let control = StepControl { max_cutbacks_in_row: 4, ..Default::default() };
        let e = Stepper::new(control).advance(&mut p, &mut n, 1.0, |_, _| {}).unwrap_err();
        assert!(matches!(e, SolverError::TooManyCutbacks { cutbacks: 4, .. }), "{e}");
        // Four attempts of five iterations each, and the problem is left where it was.
        assert_eq!(n.timings.iterations, 20);
        assert_eq!((p.time, p.x), (0.0, 0.0));
    }

    #[test]
    fn the_evaluation_budget_bounds_a_call_that_cannot_succeed() {
        let (mut p, mut n) = (Scalar::new(true), newton());
        let control = StepControl { max_evaluations: 14, ..Default::default() };
        let e = Stepper::new(control).advance(&mut p, &mut n, 1.0, |_, _| {}).unwrap_err();
        assert!(matches!(e, SolverError::WorkLimit { last: Some(_), evaluations: 18, iterations: 15, .. }), "{e}");
        // Each attempt evaluates at its start and after each of its 5 iterations; the budget is
        // checked after each attempt: at most one attempt (6 evaluations) beyond it.
        assert_eq!(n.timings.evaluations, 18);
    }

    #[test]
    fn the_budget_leaves_a_call_within_it_alone() {
        let (mut p, mut n) = (Scalar::new(false), newton());
        let control = StepControl { initial_increment: 0.25, max_increment: 0.25, max_evaluations: 8, max_cutbacks_in_row: 1, ..Default::default() };
        let records = Stepper::new(control).advance(&mut p, &mut n, 1.0, |_, _| {}).unwrap();
        assert_eq!(records.len(), 4);
        assert!((p.x - 1.0).abs() < 1e-12);
    }
}
