//! Nonlinear solution: Newton–Raphson with line search, load stepping with cutback, sparse LU.

pub mod linear;
pub mod newton;
pub mod problem;
pub mod stepping;

pub use linear::{LinearSolverError, SparseLu};
pub use newton::{LocalSolve, NewtonReport, NewtonSettings, NewtonSolver, Predictor, SolverError, SolverTimings};
pub use problem::{Evaluation, IncrementalProblem, NonlinearProblem, ProblemError, TangentRef};
pub use stepping::{IncrementRecord, StepControl, Stepper};
