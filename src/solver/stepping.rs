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
    /// Held steps, each as long as Newton's step cap (`NewtonSettings::max_step`), that the
    /// stepper may take along a force-driven unknown to cross a limit point of the force the
    /// workpiece carries (`Stepper::advance`); 0: it gives up there instead.
    pub max_snap_steps: usize,
}

impl Default for StepControl {
    fn default() -> Self {
        StepControl { initial_increment: 0.1, min_increment: 1e-6, max_increment: 0.1, growth: 1.5, easy_iterations: 4, cutback: 0.5, max_increments: usize::MAX, max_evaluations: usize::MAX, max_cutbacks_in_row: usize::MAX, max_snap_steps: 50 }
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
    ///
    /// Where an increment cannot be completed and a force drives one of the unknowns
    /// (`IncrementalProblem::force_driven`: a rigid tool pressed by a load), the force may have
    /// passed a limit point of what the workpiece carries: past it there is no equilibrium next
    /// to the path, and a real tool snaps on to the next one. The stepper then follows the
    /// path by that unknown instead (`snap_through`): it holds it and moves it along the load,
    /// at the committed time, in steps of Newton's cap, committing each, until the workpiece
    /// carries the load again; then it releases it, converges the force-driven problem there and
    /// goes on. A snap is tried once per increment that fails; the increments it commits have
    /// length zero in time.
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
        // Whether a snap was tried since the last increment that advanced in time.
        let mut snapped = false;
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
                    snapped = false;
                    records.push(rec);
                    let (evaluations, iterations) = (newton.timings.evaluations - evaluations_before, newton.timings.iterations - iterations_before);
                    if evaluations >= self.control.max_evaluations && problem.time() < t_end - eps {
                        return Err(SolverError::WorkLimit { time: problem.time(), target: t_end, evaluations, iterations, last: None });
                    }
                }
                Err(e) => {
                    let next = dt * self.control.cutback;
                    let exhausted = next < self.control.min_increment || cutbacks + 1 >= self.control.max_cutbacks_in_row;
                    if exhausted && !snapped {
                        snapped = true;
                        // A failed snap leaves the original failure to report.
                        if let Ok(true) = self.snap_through(problem, newton, t0, t1, &mut on_increment, &mut records) {
                            cutbacks = 0;
                            self.increment = self.control.initial_increment;
                            continue;
                        }
                    }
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

    /// Crosses a limit point of the force that drives one of the problem's unknowns (see
    /// `advance`), from the committed state at `t0`; `t1` is where the failed increment went.
    /// Ok(true): crossed, the problem in equilibrium under its loads at `t0` on the far side.
    /// Ok(false): nothing to cross (no force-driven unknown, no step cap, or the force the
    /// workpiece carries does not fall along the load), and nothing committed. On error (a held
    /// step that does not converge, or no equilibrium where the tool is released after
    /// `max_snap_steps`) the problem is left at its last committed step, a held one.
    fn snap_through<P: IncrementalProblem>(
        &mut self,
        problem: &mut P,
        newton: &mut NewtonSolver,
        t0: f64,
        t1: f64,
        on_increment: &mut impl FnMut(&P, &IncrementRecord),
        records: &mut Vec<IncrementRecord>,
    ) -> Result<bool, SolverError> {
        let Some(step) = newton.settings.max_step else {
            return Ok(false);
        };
        let mut x = Vec::new();
        // A step of the crossing, committed at t0 and reported like any increment.
        let mut commit = |problem: &mut P, x: &[f64], newton: NewtonReport| {
            problem.commit(x);
            let rec = IncrementRecord { time: t0, increment: 0.0, newton, cutbacks: 0 };
            on_increment(problem, &rec);
            records.push(rec);
        };
        for (index, sign) in problem.force_driven(t1) {
            problem.begin_increment(t0, &mut x)?;
            let start = x[index];
            let mut held_steps = 0;
            for i in 1..=self.control.max_snap_steps {
                problem.hold_unknown(index, Some(start + sign * step * i as f64));
                let held = problem.begin_increment(t0, &mut x).map_err(SolverError::from).and_then(|_| newton.solve(problem, &mut x));
                problem.hold_unknown(index, None);
                let report = held?;
                // What the load leaves unbalanced there, negative where it exceeds what the
                // workpiece carries. The first step must find the force fallen (the far side of
                // a maximum), or there is no limit point to cross: nothing committed then.
                let unbalanced = sign * problem.unbalanced(index);
                if i == 1 && unbalanced >= 0.0 {
                    break;
                }
                commit(problem, &x, report);
                held_steps += 1;
                if unbalanced >= 0.0 {
                    break;
                }
            }
            if held_steps == 0 {
                continue;
            }
            // Released: the equilibrium under the load lies between the last two held steps (if
            // the steps ran out first, wherever the release finds one, or none).
            problem.begin_increment(t0, &mut x)?;
            let report = newton.solve(problem, &mut x)?;
            commit(problem, &x, report);
            return Ok(true);
        }
        Ok(false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::{Evaluation, NewtonSettings, NonlinearProblem, ProblemError, TangentRef};
    use faer::sparse::SymbolicSparseColMat;

    /// One unknown x whose residual is `law(x, t)` (with its slope), plus a hold's spring
    /// (`hold_unknown`); `driven` declares it force driven.
    struct OneUnknown {
        law: fn(f64, f64) -> (f64, f64),
        driven: bool,
        time: f64,
        trial_time: f64,
        x: f64,
        trial_residual: f64,
        held: Option<f64>,
        pattern: SymbolicSparseColMat<usize>,
        values: [f64; 1],
    }

    const HOLD_STIFFNESS: f64 = 1e6;

    impl OneUnknown {
        fn new(law: fn(f64, f64) -> (f64, f64), driven: bool) -> Self {
            let pattern = SymbolicSparseColMat::new_checked(1, 1, vec![0, 1], None, vec![0]);
            OneUnknown { law, driven, time: 0.0, trial_time: 0.0, x: 0.0, trial_residual: 0.0, held: None, pattern, values: [1.0] }
        }

        /// r = x − t², which Newton meets in one iteration, or, `stuck`, r = 1 whatever x
        /// (Newton's step never helps), so that every attempt fails.
        fn scalar(stuck: bool) -> Self {
            Self::new(if stuck { |_, _| (1.0, 1.0) } else { |x, t| (x - t * t, 1.0) }, false)
        }
    }

    impl NonlinearProblem for OneUnknown {
        fn size(&self) -> usize {
            1
        }
        fn evaluate(&mut self, x: &[f64], r: &mut [f64], _: bool) -> Result<Evaluation, ProblemError> {
            let (residual, slope) = (self.law)(x[0], self.trial_time);
            self.trial_residual = residual;
            r[0] = residual + self.held.map_or(0.0, |v| HOLD_STIFFNESS * (x[0] - v));
            self.values[0] = slope + if self.held.is_some() { HOLD_STIFFNESS } else { 0.0 };
            Ok(Evaluation { force_scale: 1.0, noise: 0.0 })
        }
        fn tangent(&self) -> TangentRef<'_> {
            TangentRef { version: 0, symbolic: self.pattern.as_ref(), values: &self.values, border: 0 }
        }
    }

    impl IncrementalProblem for OneUnknown {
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
        fn force_driven(&self, _time: f64) -> Vec<(usize, f64)> {
            if self.driven { vec![(0, 1.0)] } else { Vec::new() }
        }
        fn hold_unknown(&mut self, _index: usize, value: Option<f64>) {
            self.held = value;
        }
        fn unbalanced(&self, _index: usize) -> f64 {
            self.trial_residual
        }
    }

    fn newton() -> NewtonSolver {
        NewtonSolver::new(NewtonSettings { max_iterations: 5, line_search: false, ..Default::default() })
    }

    #[test]
    fn a_hopeless_increment_gives_up_after_the_cutbacks_in_a_row() {
        let (mut p, mut n) = (OneUnknown::scalar(true), newton());
        let control = StepControl { max_cutbacks_in_row: 4, ..Default::default() };
        let e = Stepper::new(control).advance(&mut p, &mut n, 1.0, |_, _| {}).unwrap_err();
        assert!(matches!(e, SolverError::TooManyCutbacks { cutbacks: 4, .. }), "{e}");
        // Four attempts of five iterations each, and the problem is left where it was.
        assert_eq!(n.timings.iterations, 20);
        assert_eq!((p.time, p.x), (0.0, 0.0));
    }

    #[test]
    fn the_evaluation_budget_bounds_a_call_that_cannot_succeed() {
        let (mut p, mut n) = (OneUnknown::scalar(true), newton());
        let control = StepControl { max_evaluations: 14, ..Default::default() };
        let e = Stepper::new(control).advance(&mut p, &mut n, 1.0, |_, _| {}).unwrap_err();
        assert!(matches!(e, SolverError::WorkLimit { last: Some(_), evaluations: 18, iterations: 15, .. }), "{e}");
        // Each attempt evaluates at its start and after each of its 5 iterations; the budget is
        // checked after each attempt: at most one attempt (6 evaluations) beyond it.
        assert_eq!(n.timings.evaluations, 18);
    }

    /// x pressed by the load L = 0.5 t against a carried force with a maximum,
    /// C(x) = x − 1.5 x² + 0.6 x³: C' = 0 at x = 0.4607 (C = 0.2010) and at x = 1.2060
    /// (C = 0.0768). Past t = 0.402 the load has no equilibrium next to the path; the next one
    /// is on the rising branch beyond x = 1.206. Residual C(x) − L.
    fn limit_point(x: f64, t: f64) -> (f64, f64) {
        (x - 1.5 * x * x + 0.6 * x * x * x - 0.5 * t, 1.0 - 3.0 * x + 1.8 * x * x)
    }

    #[test]
    fn a_force_past_the_limit_point_of_what_it_presses_snaps_to_the_far_branch_cubic() {
        // Reference: the real root of C(x) = 0.5 beyond the minimum, x = 1.8404429536 (bisection
        // of the cubic to 1e-15); Newton's tolerance 1e-10 on a slope C'(1.84) = 1.57 puts x
        // within 1e-10 of it, 1e-8 leaves room.
        let settings = NewtonSettings { max_iterations: 20, line_search: false, max_step: Some(0.05), residual_tolerance: 1e-10, ..Default::default() };
        let control = StepControl { initial_increment: 0.05, max_increment: 0.05, min_increment: 1e-6, ..Default::default() };
        let (mut p, mut n) = (OneUnknown::new(limit_point, true), NewtonSolver::new(settings.clone()));
        let records = Stepper::new(control.clone()).advance(&mut p, &mut n, 1.0, |_, _| {}).unwrap();
        assert!((p.x - 1.8404429536104496).abs() < 1e-8, "x = {}", p.x);
        assert_eq!(p.time, 1.0);
        assert!(p.held.is_none());
        // The snap: held steps of 0.05 from x = 0.46 past the minimum at 1.206 to where C is
        // back above the load 0.201 (x = 1.579: 23 steps), then the release; all at one time.
        let snap = records.iter().filter(|r| r.increment == 0.0).count();
        assert!((20..=26).contains(&snap), "{snap} increments of the snap");
        // Without the force-driven unknown declared, the same ramp stops at the maximum.
        let (mut q, mut n) = (OneUnknown::new(limit_point, false), NewtonSolver::new(settings));
        let e = Stepper::new(control).advance(&mut q, &mut n, 1.0, |_, _| {}).unwrap_err();
        assert!(matches!(e, SolverError::StepTooSmall { .. }), "{e}");
        assert!(q.time < 0.403 && q.time > 0.35, "stopped at t = {}", q.time);
    }

    #[test]
    fn the_budget_leaves_a_call_within_it_alone() {
        let (mut p, mut n) = (OneUnknown::scalar(false), newton());
        let control = StepControl { initial_increment: 0.25, max_increment: 0.25, max_evaluations: 8, max_cutbacks_in_row: 1, ..Default::default() };
        let records = Stepper::new(control).advance(&mut p, &mut n, 1.0, |_, _| {}).unwrap();
        assert_eq!(records.len(), 4);
        assert!((p.x - 1.0).abs() < 1e-12);
    }
}
