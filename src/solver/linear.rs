//! Sparse LU (faer) with the symbolic factorization computed once per sparsity pattern and the
//! numeric storage and scratch memory reused across Newton iterations.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, LuSymbolicParams, NumericLu, SymbolicLu};
use faer::sparse::linalg::{SupernodalThreshold, SymbolicSupernodalParams};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par};

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinearSolverError {
    #[error("symbolic LU factorization failed: {0}")]
    Symbolic(String),
    #[error("numeric LU factorization failed (singular tangent?): {0}")]
    Singular(String),
    #[error("linear solve produced non-finite values")]
    NonFinite,
}

/// faer's supernode relaxation with the zero fractions allowed in merged supernodes of more
/// than 16 columns doubled (0.2 and 0.1 instead of 0.1 and 0.05): larger supernodes, denser
/// kernels, a little more fill. On 9 tangents
/// dumped from the BUT mortar run (2424 dofs) the numeric LU took 5 to 14 % less time, the same
/// residuals (5e-15 relative).
const SUPERNODE_RELAXATION: &[(usize, f64)] = &[(4, 1.0), (16, 0.8), (48, 0.2), (usize::MAX, 0.1)];

pub struct SparseLu {
    symbolic: Option<(u64, SymbolicLu<usize>)>,
    numeric: NumericLu<usize, f64>,
    scratch: MemBuffer,
    factored: bool,
    /// Number of symbolic analyses done (one per pattern version), and the time they took.
    pub symbolic_count: usize,
    pub symbolic_time: std::time::Duration,
}

impl Default for SparseLu {
    fn default() -> Self {
        SparseLu { symbolic: None, numeric: NumericLu::new(), scratch: MemBuffer::new(StackReq::EMPTY), factored: false, symbolic_count: 0, symbolic_time: std::time::Duration::ZERO }
    }
}

impl SparseLu {
    /// Factorizes the matrix with pattern `symbolic` (identified by `version`) and `values`.
    pub fn factorize(&mut self, version: u64, symbolic: SymbolicSparseColMatRef<'_, usize>, values: &[f64]) -> Result<(), LinearSolverError> {
        self.factored = false;
        if self.symbolic.as_ref().map(|(v, _)| *v) != Some(version) {
            let t0 = std::time::Instant::now();
            // faer's automatic choice picks the simplicial variant for the contact-coupled
            // tangents of bending under tension, 4x slower there than the supernodal one
            // (3 mm of pull: 3.3 s against 0.83 s of LU, measured); the strip benchmark gains too
            // (3.3 to 1.5 ms per factorization).
            let params = LuSymbolicParams { supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL, supernodal_params: SymbolicSupernodalParams { relax: Some(SUPERNODE_RELAXATION) }, ..Default::default() };
            let lu = factorize_symbolic_lu(symbolic, params).map_err(|e| LinearSolverError::Symbolic(format!("{e:?}")))?;
            let req = lu
                .factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default())
                .or(lu.solve_in_place_scratch::<f64>(1, Par::Seq));
            self.scratch = MemBuffer::new(req);
            self.symbolic = Some((version, lu));
            self.symbolic_count += 1;
            self.symbolic_time += t0.elapsed();
        }
        let (_, lu) = self.symbolic.as_ref().expect("symbolic factorization");
        let mat = SparseColMatRef::new(symbolic, values);
        lu.factorize_numeric_lu(&mut self.numeric, mat, Par::Seq, MemStack::new(&mut self.scratch), Default::default())
            .map_err(|e| LinearSolverError::Singular(format!("{e:?}")))?;
        self.factored = true;
        Ok(())
    }

    /// Solves A·x = rhs in place with the last factorization.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolverError> {
        let (_, lu) = self.symbolic.as_ref().filter(|_| self.factored).ok_or(LinearSolverError::Singular("not factorized".into()))?;
        let n = rhs.len();
        let lu_ref = LuRef::new_unchecked(lu, &self.numeric);
        lu_ref.solve_in_place_with_conj(Conj::No, MatMut::from_column_major_slice_mut(rhs, n, 1), Par::Seq, MemStack::new(&mut self.scratch));
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(LinearSolverError::NonFinite)
        }
    }
}
