//! Newton–Raphson with an energy line search (Crisfield's safeguarded secant on G(s) = Δx·r(x+sΔx)).

use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use super::linear::{LinearSolverError, SparseLu};
use super::problem::{Evaluation, NonlinearProblem, ProblemError};

/// A residual within this factor of the problem's round-off noise counts as converged.
const NOISE_FACTOR: f64 = 4.0;
/// Residual growth (against the larger of the first residual and the force scale) that ends
/// the iterations as diverged.
const DIVERGENCE_FACTOR: f64 = 1e4;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct NewtonSettings {
    pub max_iterations: usize,
    /// Converged when |r| <= residual_tolerance · force scale ...
    pub residual_tolerance: f64,
    /// ... and |Δx·r| <= energy_tolerance · (the first iteration's |Δx·r|).
    pub energy_tolerance: f64,
    pub line_search: bool,
    /// Line search runs when |G(1)| > ratio · |G(0)|.
    pub line_search_ratio: f64,
    pub line_search_max_steps: usize,
    /// Largest change of any unknown in one iteration (the step is scaled down to it): keeps a
    /// linearization taken across a contact status change from throwing a body [mm].
    pub max_step: Option<f64>,
    /// Initial guess of each increment (`Predictor`).
    pub predictor: Predictor,
    /// When the problem's own rows are solved locally (`LocalSolve`).
    pub local_solve: LocalSolve,
    /// Threads of each evaluation's element and contact kernels (0: as many as the process may
    /// run at once). The answers are the same bit for bit for any number
    /// (`crate::parallel`); set 1 where other work shares the cores (one FMU per core in a
    /// study's workers).
    pub threads: usize,
}

/// When Newton lets the problem solve its own rows (`NonlinearProblem::solve_local`: the free
/// rollers' turns) before each evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LocalSolve {
    /// Only in a second attempt at an increment whose plain Newton failed. A plain Newton
    /// moves a turn no faster than the step cap lets the strip move, which keeps a roller
    /// whose moment barely depends on its turn (new contact nodes, balanced slip) where it is;
    /// but where all of a roller's nodes slip its row is singular, and the arbitrary correction
    /// of the turn stalls the capped step (the draw bead with free rollers at 5.4 mm of bead):
    /// there the turns are solved locally and Newton runs on the condensed system.
    #[default]
    OnFailure,
    /// Before every evaluation.
    Always,
}

/// Where Newton starts an increment from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Predictor {
    /// The committed solution.
    #[default]
    Committed,
    /// The committed solution plus the last committed increment, scaled by how much of the last
    /// increment's load change the new one repeats (`IncrementalProblem::extrapolate`): on a
    /// steady stroke Newton starts next to the answer instead of an increment behind it.
    Extrapolated,
}

impl Default for NewtonSettings {
    fn default() -> Self {
        NewtonSettings {
            max_iterations: 25,
            residual_tolerance: 1e-8,
            energy_tolerance: 1e-16,
            line_search: true,
            line_search_ratio: 0.8,
            line_search_max_steps: 6,
            max_step: None,
            predictor: Predictor::Committed,
            local_solve: LocalSolve::OnFailure,
            threads: 0,
        }
    }
}

impl NewtonSettings {
    pub fn validate(&self) -> Result<(), String> {
        let ok = self.max_iterations >= 1
            && self.residual_tolerance > 0.0
            && self.residual_tolerance < 1.0
            && self.energy_tolerance > 0.0
            && self.energy_tolerance < 1.0
            && self.line_search_ratio > 0.0
            && self.line_search_ratio < 1.0
            && self.max_step.is_none_or(|m| m > 0.0);
        if ok {
            Ok(())
        } else {
            Err(format!("invalid Newton settings: {self:?}"))
        }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolverError {
    #[error("Newton did not converge in {iterations} iterations (last residual {residual:e}, scale {scale:e})")]
    NotConverged { iterations: usize, residual: f64, scale: f64 },
    #[error("non-finite residual in Newton iteration {0}")]
    NonFinite(usize),
    #[error("Newton diverged in iteration {iteration}: residual {residual:e} against {initial:e} at the start")]
    Diverged { iteration: usize, residual: f64, initial: f64 },
    #[error("linear solver: {0}")]
    Linear(#[from] LinearSolverError),
    #[error("model evaluation failed: {0}")]
    Problem(#[from] ProblemError),
    #[error("increment could not be completed: step {dt:e} below the minimum at time {time} ({last})")]
    StepTooSmall { time: f64, dt: f64, last: Box<SolverError> },
    #[error("increment at time {time} failed {cutbacks} times in a row, down to {dt:e} (last failure: {last})")]
    TooManyCutbacks { time: f64, cutbacks: usize, dt: f64, last: Box<SolverError> },
    #[error("gave up at time {time} on the way to {target} after {evaluations} residual evaluations ({iterations} Newton iterations), failed attempts included ({})", last_failure(.last))]
    WorkLimit { time: f64, target: f64, evaluations: usize, iterations: usize, last: Option<Box<SolverError>> },
    #[error("more than {limit} increments needed (stopped at time {time}); use smaller steps")]
    TooManyIncrements { time: f64, limit: usize },
    #[error("invalid solver settings: {0}")]
    Settings(String),
}

fn last_failure(last: &Option<Box<SolverError>>) -> String {
    match last {
        Some(e) => format!("last failure: {e}"),
        None => "every increment converged, but slowly".into(),
    }
}

#[derive(Clone, Debug, Default)]
pub struct NewtonReport {
    pub iterations: usize,
    /// |r| at each iterate, starting with the initial guess.
    pub residual_norms: Vec<f64>,
    /// |r| / force scale at each iterate: the quantity the tolerance applies to.
    pub relative_residuals: Vec<f64>,
    /// Largest change of any unknown in each iteration, as applied (after the cap and the line
    /// search) [mm]: the Newton correction, whose terminal rate shows the tangent's quality
    /// without the scale of the residual.
    pub corrections: Vec<f64>,
    pub line_search_steps: usize,
}

/// Wall-clock split, accumulated over the solver's life (read by the benchmark).
#[derive(Clone, Copy, Debug, Default)]
pub struct SolverTimings {
    pub assembly: Duration,
    pub linear: Duration,
    pub iterations: usize,
    pub evaluations: usize,
}

/// Newton solver with its work vectors and LU, reused over increments.
#[derive(Default)]
pub struct NewtonSolver {
    pub settings: NewtonSettings,
    pub lu: SparseLu,
    pub timings: SolverTimings,
    r: Vec<f64>,
    dx: Vec<f64>,
    x_trial: Vec<f64>,
    r_trial: Vec<f64>,
    /// Whether this attempt solves the problem's own rows locally (`LocalSolve`).
    condensing: bool,
    /// The increment's start, kept for the condensed second attempt.
    retry_start: Vec<f64>,
    /// `settings.threads` and what it resolved to: resolving 0 reads the process's CPU quota
    /// (files under /sys and /proc), so it is done once, not at every increment.
    threads: Option<(usize, usize)>,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

impl NewtonSolver {
    pub fn new(settings: NewtonSettings) -> Self {
        NewtonSolver { settings, ..Default::default() }
    }

    fn evaluate<P: NonlinearProblem + ?Sized>(&mut self, p: &mut P, trial: bool, with_tangent: bool) -> Result<Evaluation, ProblemError> {
        let t0 = Instant::now();
        if self.condensing {
            p.solve_local(&mut self.x_trial)?;
        }
        let (x, r) = if trial { (&self.x_trial, &mut self.r_trial) } else { (&self.x_trial, &mut self.r) };
        let out = p.evaluate(x, r, with_tangent);
        self.timings.assembly += t0.elapsed();
        self.timings.evaluations += 1;
        out
    }

    /// Solves r(x) = 0 from the initial guess in `x`. On success `x` holds the solution and the
    /// problem's last evaluation was at it; on failure `x` is unspecified.
    pub fn solve<P: NonlinearProblem + ?Sized>(&mut self, p: &mut P, x: &mut Vec<f64>) -> Result<NewtonReport, SolverError> {
        self.settings.validate().map_err(SolverError::Settings)?;
        let requested = self.settings.threads;
        let threads = match self.threads {
            Some((r, t)) if r == requested => t,
            _ => crate::parallel::resolve(requested),
        };
        self.threads = Some((requested, threads));
        p.set_threads(threads);
        let local = !p.locally_solved().is_empty();
        self.condensing = local && self.settings.local_solve == LocalSolve::Always;
        if !local || self.condensing {
            return self.attempt(p, x);
        }
        self.retry_start.clone_from(x);
        match self.attempt(p, x) {
            Err(first) => {
                x.clone_from(&self.retry_start);
                self.condensing = true;
                let second = self.attempt(p, x);
                self.condensing = false;
                // The first failure says more where the condensed attempt fails too.
                second.map_err(|_| first)
            }
            done => done,
        }
    }

    /// One Newton attempt from `x`, solving the problem's own rows locally if `condensing`.
    fn attempt<P: NonlinearProblem + ?Sized>(&mut self, p: &mut P, x: &mut Vec<f64>) -> Result<NewtonReport, SolverError> {
        let n = p.size();
        for v in [&mut self.r, &mut self.dx, &mut self.r_trial] {
            v.resize(n, 0.0);
        }
        self.x_trial.clone_from(x);
        let s = self.settings.clone();
        let mut eval = self.evaluate(p, false, true)?;
        // The local solve set some of the unknowns.
        x.clone_from(&self.x_trial);
        let r0 = norm(&self.r);
        let mut report = NewtonReport { residual_norms: vec![r0], relative_residuals: vec![r0 / eval.force_scale], ..Default::default() };
        let converged_residual = |r: f64, e: &Evaluation| r <= (s.residual_tolerance * e.force_scale).max(NOISE_FACTOR * e.noise);
        if !report.residual_norms[0].is_finite() {
            return Err(SolverError::NonFinite(0));
        }
        if converged_residual(report.residual_norms[0], &eval) {
            return Ok(report);
        }
        let mut energy0 = None;
        for it in 1..=s.max_iterations {
            let t0 = Instant::now();
            let tan = p.tangent();
            self.lu.factorize(tan.version, tan.symbolic, tan.values, tan.border)?;
            for (d, r) in self.dx.iter_mut().zip(&self.r) {
                *d = -r;
            }
            self.lu.solve_in_place(&mut self.dx)?;
            // A locally solved unknown's correction is only its local solve's start.
            let local: &[usize] = if self.condensing { p.locally_solved() } else { &[] };
            let largest = self.dx.iter().enumerate().filter(|(i, _)| !local.contains(i)).fold(0.0f64, |m, (_, d)| m.max(d.abs()));
            let mut capped = false;
            if let Some(limit) = s.max_step.filter(|m| largest > *m) {
                let scale = limit / largest;
                self.dx.iter_mut().for_each(|d| *d *= scale);
                capped = true;
            }
            self.timings.linear += t0.elapsed();
            self.timings.iterations += 1;

            let g0 = dot(&self.dx, &self.r);
            let energy = g0.abs();
            let e0 = *energy0.get_or_insert(energy);

            // Full step, then line search on G(s) if it does not reduce |G| enough.
            let mut step = 1.0;
            self.set_trial(p, x, step);
            let mut full = self.evaluate(p, true, true);
            let g1 = full.as_ref().ok().map(|_| dot(&self.dx, &self.r_trial));
            // A capped step is already a damped one: search only if the model failed there (the
            // energy test would spend evaluations on a direction that is not Newton's; BUT: 3 mm
            // of pull in 503 instead of 1563 evaluations, the same iterations, measured).
            let needs_search = s.line_search && g1.map_or(true, |g| !g.is_finite() || (!capped && g.abs() > s.line_search_ratio * g0.abs()));
            if needs_search {
                let (mut s_prev, mut g_prev) = (0.0, g0);
                let mut best: Option<(f64, f64)> = g1.filter(|g| g.is_finite()).map(|g| (1.0, g));
                let (mut s_cur, mut g_cur) = (1.0, g1.unwrap_or(f64::NAN));
                for _ in 0..s.line_search_max_steps {
                    // Secant (regula falsi) toward G(s) = 0; halve where the model failed.
                    let mut next = if g_cur.is_finite() && (g_cur - g_prev).abs() > 0.0 {
                        s_cur - g_cur * (s_cur - s_prev) / (g_cur - g_prev)
                    } else {
                        0.5 * s_cur
                    };
                    if !next.is_finite() {
                        next = 0.5 * s_cur;
                    }
                    next = next.clamp(0.1, 1.0);
                    self.set_trial(p, x, next);
                    report.line_search_steps += 1;
                    let g_next = match self.evaluate(p, true, false) {
                        Ok(_) => dot(&self.dx, &self.r_trial),
                        Err(_) => f64::NAN,
                    };
                    if g_next.is_finite() && best.map_or(true, |(_, gb)| g_next.abs() < gb.abs()) {
                        best = Some((next, g_next));
                    }
                    if g_next.is_finite() && g_next.abs() <= s.line_search_ratio * g0.abs() {
                        break;
                    }
                    if g_next.is_finite() && g_cur.is_finite() && g_next.signum() != g_cur.signum() {
                        (s_prev, g_prev) = (s_cur, g_cur);
                    }
                    (s_cur, g_cur) = (next, g_next);
                }
                step = best.map_or(0.5, |(sb, _)| sb);
                if step != 1.0 || full.is_err() {
                    self.set_trial(p, x, step);
                    full = self.evaluate(p, true, true);
                }
            }
            // A capped step that raises the residual went too far along a direction the
            // linearization does not hold on: halve it, up to three times, while it does. (A
            // necking BUT strip under a 0.02 mm cap otherwise walks in circles: capped
            // corrections alternating between 0.08 and 0.35 mm, the residual stuck at 0.5 of the
            // force scale, measured; on the steady report run no capped step raises it.)
            // The shorter steps are tried on the residual alone; the tangent is assembled once,
            // at the step taken.
            if capped && full.is_ok() {
                let current = norm(&self.r);
                let mut halvings = 0;
                while halvings < 3 && norm(&self.r_trial) > current {
                    step *= 0.5;
                    halvings += 1;
                    report.line_search_steps += 1;
                    self.set_trial(p, x, step);
                    if self.evaluate(p, true, false).is_err() {
                        // The model failed at the shorter step: back to the last one it took.
                        step *= 2.0;
                        break;
                    }
                }
                if halvings > 0 {
                    self.set_trial(p, x, step);
                    full = self.evaluate(p, true, true);
                }
            }
            eval = full?;
            let local: &[usize] = if self.condensing { p.locally_solved() } else { &[] };
            report.corrections.push(step * self.dx.iter().enumerate().filter(|(i, _)| !local.contains(i)).fold(0.0f64, |m, (_, d)| m.max(d.abs())));
            x.clone_from(&self.x_trial);
            std::mem::swap(&mut self.r, &mut self.r_trial);
            let rnorm = norm(&self.r);
            report.residual_norms.push(rnorm);
            report.relative_residuals.push(rnorm / eval.force_scale);
            report.iterations = it;
            if !rnorm.is_finite() {
                return Err(SolverError::NonFinite(it));
            }
            // Growth by orders of magnitude means a cutback will do better than more iterations.
            let reference = r0.max(eval.force_scale);
            if rnorm > DIVERGENCE_FACTOR * reference {
                return Err(SolverError::Diverged { iteration: it, residual: rnorm, initial: reference });
            }
            // The energy test can sit at round-off once the residual is far below its
            // tolerance; then the residual alone decides.
            let at_noise = rnorm <= (1e-3 * s.residual_tolerance * eval.force_scale).max(NOISE_FACTOR * eval.noise);
            if converged_residual(rnorm, &eval) && (energy <= s.energy_tolerance * e0 || at_noise) {
                return Ok(report);
            }
        }
        Err(SolverError::NotConverged {
            iterations: s.max_iterations,
            residual: *report.residual_norms.last().unwrap(),
            scale: eval.force_scale,
        })
    }

    fn set_trial<P: NonlinearProblem + ?Sized>(&mut self, p: &P, x: &[f64], step: f64) {
        p.step_to(x, &self.dx, step, &mut self.x_trial);
    }
}
