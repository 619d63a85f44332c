//! What the nonlinear solver sees of a model: unknowns, residual, tangent, increments.

use faer::sparse::SymbolicSparseColMatRef;

use crate::material::MaterialError;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProblemError {
    #[error("{0}")]
    Material(#[from] MaterialError),
    #[error("element {element}: {source}")]
    Element { element: usize, source: MaterialError },
    #[error("{0}")]
    Other(String),
}

/// Borrowed view of the assembled tangent: pattern (with a version that changes whenever the
/// pattern does, so that the symbolic factorization can be reused) and values.
pub struct TangentRef<'a> {
    pub version: u64,
    pub symbolic: SymbolicSparseColMatRef<'a, usize>,
    pub values: &'a [f64],
    /// The last `border` unknowns couple to many others (a rigid tool's free coordinates to
    /// every node that touches the tool): the LU eliminates them by a Schur complement
    /// (`SparseLu`). The leading block must be regular on its own (the tools held).
    pub border: usize,
}

#[derive(Clone, Copy, Debug, Default)]
pub struct Evaluation {
    /// Size of the forces in play (internal and external), the scale of the relative residual.
    pub force_scale: f64,
    /// Round-off level of the residual (e.g. penalty × |coordinates| × machine epsilon): a
    /// residual below a few times this cannot be reduced further.
    pub noise: f64,
}

pub trait NonlinearProblem {
    fn size(&self) -> usize;
    /// Residual at `x` into `residual`; if `with_tangent`, the tangent is assembled too.
    fn evaluate(&mut self, x: &[f64], residual: &mut [f64], with_tangent: bool) -> Result<Evaluation, ProblemError>;
    /// The tangent of the last evaluation with `with_tangent`.
    fn tangent(&self) -> TangentRef<'_>;
    /// The iterate reached from `x` by `step` times the Newton correction `dx`, into `out`:
    /// x + step·dx, unless the problem follows a curved path that agrees with it to first order
    /// (which keeps Newton's rate), such as a node sliding along a curved rigid tool.
    fn step_to(&self, x: &[f64], dx: &[f64], step: f64, out: &mut [f64]) {
        linear_step(x, dx, step, out);
    }
    /// Solves, in place in `x`, the equations the problem satisfies on its own before each
    /// evaluation: each of `locally_solved()`'s unknowns from its own row, the other unknowns
    /// held (a free roller's turn from its zero moment). Those rows then have no residual, and
    /// Newton's step on the whole system is the step of the system condensed on the others
    /// (`NewtonSettings::local_solve` says when Newton calls it). The default solves nothing.
    fn solve_local(&mut self, _x: &mut [f64]) -> Result<(), ProblemError> {
        Ok(())
    }
    /// The unknowns `solve_local` sets: Newton's correction of them is only the local solve's
    /// starting point, so it does not count toward the step cap (`NewtonSettings::max_step`).
    fn locally_solved(&self) -> &[usize] {
        &[]
    }
    /// The threads its evaluations may use (`NewtonSettings::threads`); the default uses one.
    fn set_threads(&mut self, _threads: usize) {}
}

/// out = x + step·dx, the default of `NonlinearProblem::step_to`.
pub fn linear_step(x: &[f64], dx: &[f64], step: f64, out: &mut [f64]) {
    for ((o, xi), d) in out.iter_mut().zip(x).zip(dx) {
        *o = xi + step * d;
    }
}

/// A problem advanced in increments of a load parameter ("time"). History is committed only by
/// `commit`; an increment that is abandoned needs no undo.
pub trait IncrementalProblem: NonlinearProblem {
    /// Time of the committed state.
    fn time(&self) -> f64;
    /// Sets up the increment to `time` (prescribed values, loads) and writes the initial guess.
    fn begin_increment(&mut self, time: f64, x: &mut Vec<f64>) -> Result<(), ProblemError>;
    /// Moves the initial guess `x` that `begin_increment` wrote for the increment to `time`
    /// toward the answer by extrapolating the committed history (`Predictor::Extrapolated`).
    /// Any guess is allowed: the increment's answer does not depend on it. The default keeps it.
    fn extrapolate(&self, _time: f64, _x: &mut [f64]) {}
    /// Makes the last evaluation, which the solver made at the converged `x`, the committed state.
    fn commit(&mut self, x: &[f64]);
    /// Whether some load or prescribed value differs anywhere on [committed time, `time`]. The
    /// problems solved here are rate independent, so over an interval where none does the
    /// committed state stays the solution (`hold`). The default assumes that something changes.
    fn loads_change(&self, _time: f64) -> bool {
        true
    }
    /// Moves the committed state to `time` unchanged; called only where `loads_change` is false.
    fn hold(&mut self, time: f64);
    /// The unknowns that an applied force drives at `time` (a rigid tool pressed onto the
    /// workpiece by a load), each with the sign of its load. Where the force the workpiece
    /// carries has a limit point, the stepper crosses it along such an unknown (`Stepper`). The
    /// default has none.
    fn force_driven(&self, _time: f64) -> Vec<(usize, f64)> {
        Vec::new()
    }
    /// Holds unknown `index` at `value` (a stiff spring on its row, its own residual kept apart)
    /// or releases it (`None`). Only for the unknowns of `force_driven`.
    fn hold_unknown(&mut self, _index: usize, _value: Option<f64>) {}
    /// The residual of unknown `index` at the last evaluation, without a hold's spring: for a
    /// force-driven unknown, what the load and the workpiece leave unbalanced (negative along
    /// the load where the load exceeds what the workpiece carries).
    fn unbalanced(&self, _index: usize) -> f64 {
        0.0
    }
}
