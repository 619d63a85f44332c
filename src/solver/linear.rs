//! Sparse LU (faer) with the symbolic factorization computed once per sparsity pattern and the
//! numeric storage and scratch memory reused across Newton iterations.
//!
//! A tangent may end with a border: a few unknowns (the rigid tools' free coordinates) whose
//! rows and columns reach every node that touches their tool. Factorized with the rest, they
//! fill the LU (a DBS run with free rollers: 53 ms per factorization of 1613 unknowns against
//! 2.8 ms with fixed ones), so they are eliminated by a Schur complement instead: the LU of the
//! leading block A, then X = A⁻¹E for the k border columns E, and the dense k x k complement
//! S = D − F·X of the border rows F and corner D.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor as dense_lu, solve as dense_solve};
use faer::perm::PermRef;
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, LuSymbolicParams, NumericLu, SymbolicLu};
use faer::sparse::linalg::{SupernodalThreshold, SymbolicSupernodalParams};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, MatRef, Par};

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

/// The leading block's pattern, and where each entry of the whole pattern goes.
struct BorderSplit {
    pattern: SymbolicSparseColMat<usize>,
    /// Per entry of the whole matrix: its index in the leading block's values, or `usize::MAX`
    /// for an entry of the border.
    to_leading: Vec<usize>,
}

/// The border's dense parts of the last factorization, their storage kept between
/// factorizations (no allocation per Newton iteration).
#[derive(Default)]
struct Border {
    /// E (m x k, column major), then X = A⁻¹E in its place.
    x: Vec<f64>,
    /// F (k x m, row major).
    f: Vec<f64>,
    /// S = D − F·X (k x k, column major), then its LU with partial pivoting in place (faer's
    /// dense LU: unit lower triangle below the diagonal, upper triangle on and above it) ...
    schur: Vec<f64>,
    /// ... and its row permutation, forward and inverse.
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
}

fn singular_schur() -> LinearSolverError {
    LinearSolverError::Singular("the Schur complement of the free coordinates is singular".into())
}

pub struct SparseLu {
    symbolic: Option<(u64, usize, SymbolicLu<usize>, Option<BorderSplit>)>,
    numeric: NumericLu<usize, f64>,
    scratch: MemBuffer,
    leading_values: Vec<f64>,
    border: Border,
    factored: bool,
    /// Number of symbolic analyses done (one per pattern version), and the time they took.
    pub symbolic_count: usize,
    pub symbolic_time: std::time::Duration,
}

impl Default for SparseLu {
    fn default() -> Self {
        SparseLu { symbolic: None, numeric: NumericLu::new(), scratch: MemBuffer::new(StackReq::EMPTY), leading_values: Vec::new(), border: Border::default(), factored: false, symbolic_count: 0, symbolic_time: std::time::Duration::ZERO }
    }
}

/// The leading m x m block of a square pattern whose columns have sorted rows.
fn split_border(symbolic: SymbolicSparseColMatRef<'_, usize>, m: usize) -> BorderSplit {
    let (mut col_ptr, mut rows, mut to_leading) = (vec![0], Vec::new(), vec![usize::MAX; symbolic.compute_nnz()]);
    for j in 0..symbolic.ncols() {
        for (p, &i) in symbolic.col_range(j).zip(symbolic.row_idx_of_col_raw(j)) {
            if j < m && i < m {
                to_leading[p] = rows.len();
                rows.push(i);
            }
        }
        if j < m {
            col_ptr.push(rows.len());
        }
    }
    let pattern = SymbolicSparseColMat::new_checked(m, m, col_ptr, None, rows);
    BorderSplit { pattern, to_leading }
}

impl SparseLu {
    /// Factorizes the matrix with pattern `symbolic` (identified by `version`) and `values`,
    /// its last `border` rows and columns by a Schur complement (see the module's comment).
    pub fn factorize(&mut self, version: u64, symbolic: SymbolicSparseColMatRef<'_, usize>, values: &[f64], border: usize) -> Result<(), LinearSolverError> {
        self.factored = false;
        let n = symbolic.ncols();
        let border = border.min(n);
        let m = n - border;
        if self.symbolic.as_ref().map(|(v, b, ..)| (*v, *b)) != Some((version, border)) {
            let t0 = std::time::Instant::now();
            let split = if border > 0 { Some(split_border(symbolic, m)) } else { None };
            // faer's automatic choice picks the simplicial variant for the contact-coupled
            // tangents of bending under tension, 4x slower there than the supernodal one
            // (3 mm of pull: 3.3 s against 0.83 s of LU, measured); the strip benchmark gains too
            // (3.3 to 1.5 ms per factorization).
            let params = LuSymbolicParams { supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL, supernodal_params: SymbolicSupernodalParams { relax: Some(SUPERNODE_RELAXATION) }, ..Default::default() };
            let leading = split.as_ref().map_or(symbolic, |s| s.pattern.as_ref());
            let lu = factorize_symbolic_lu(leading, params).map_err(|e| LinearSolverError::Symbolic(format!("{e:?}")))?;
            let req = lu
                .factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default())
                .or(lu.solve_in_place_scratch::<f64>(border.max(1), Par::Seq))
                .or(dense_lu::lu_in_place_scratch::<usize, f64>(border, border, Par::Seq, Default::default()))
                .or(dense_solve::solve_in_place_scratch::<usize, f64>(border, 1, Par::Seq));
            self.scratch = MemBuffer::new(req);
            self.symbolic = Some((version, border, lu, split));
            self.symbolic_count += 1;
            self.symbolic_time += t0.elapsed();
        }
        let (_, _, lu, split) = self.symbolic.as_ref().expect("symbolic factorization");
        let Some(split) = split else {
            let mat = SparseColMatRef::new(symbolic, values);
            lu.factorize_numeric_lu(&mut self.numeric, mat, Par::Seq, MemStack::new(&mut self.scratch), Default::default())
                .map_err(|e| LinearSolverError::Singular(format!("{e:?}")))?;
            self.factored = true;
            return Ok(());
        };
        // Scatter: A's values, E (m x k), F (k x m) and D (k x k).
        let k = border;
        self.leading_values.clear();
        self.leading_values.resize(split.pattern.compute_nnz(), 0.0);
        let b = &mut self.border;
        b.x.clear();
        b.x.resize(m * k, 0.0);
        b.f.clear();
        b.f.resize(k * m, 0.0);
        // D, then S = D − F·X, column major.
        let d = &mut b.schur;
        d.clear();
        d.resize(k * k, 0.0);
        for j in 0..n {
            for (p, &i) in symbolic.col_range(j).zip(symbolic.row_idx_of_col_raw(j)) {
                let v = values[p];
                match (i < m, j < m) {
                    (true, true) => self.leading_values[split.to_leading[p]] = v,
                    (true, false) => b.x[(j - m) * m + i] = v,
                    (false, true) => b.f[(i - m) * m + j] = v,
                    (false, false) => d[(j - m) * k + i - m] += v,
                }
            }
        }
        let mat = SparseColMatRef::new(split.pattern.as_ref(), &self.leading_values);
        lu.factorize_numeric_lu(&mut self.numeric, mat, Par::Seq, MemStack::new(&mut self.scratch), Default::default())
            .map_err(|e| LinearSolverError::Singular(format!("{e:?}")))?;
        LuRef::new_unchecked(lu, &self.numeric).solve_in_place_with_conj(Conj::No, MatMut::from_column_major_slice_mut(&mut b.x, m, k), Par::Seq, MemStack::new(&mut self.scratch));
        for r in 0..k {
            for c in 0..k {
                b.schur[c * k + r] -= b.f[r * m..(r + 1) * m].iter().zip(&b.x[c * m..(c + 1) * m]).map(|(f, x)| f * x).sum::<f64>();
            }
        }
        if !b.schur.iter().all(|v| v.is_finite()) {
            return Err(LinearSolverError::NonFinite);
        }
        b.perm.resize(k, 0);
        b.perm_inv.resize(k, 0);
        dense_lu::lu_in_place(MatMut::from_column_major_slice_mut(&mut b.schur, k, k), &mut b.perm, &mut b.perm_inv, Par::Seq, MemStack::new(&mut self.scratch), Default::default());
        // Partial pivoting leaves a zero pivot only where S is singular.
        if (0..k).any(|i| b.schur[i * k + i] == 0.0) {
            return Err(singular_schur());
        }
        self.factored = true;
        Ok(())
    }

    /// Solves A·x = rhs in place with the last factorization.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolverError> {
        let (_, border, lu, _) = self.symbolic.as_ref().filter(|_| self.factored).ok_or(LinearSolverError::Singular("not factorized".into()))?;
        let n = rhs.len();
        let m = n - border;
        let lu_ref = LuRef::new_unchecked(lu, &self.numeric);
        lu_ref.solve_in_place_with_conj(Conj::No, MatMut::from_column_major_slice_mut(&mut rhs[..m], m, 1), Par::Seq, MemStack::new(&mut self.scratch));
        if *border > 0 {
            // y = A⁻¹r_a is in rhs[..m]; x_d = S⁻¹(r_d − F·y), x_a = y − X·x_d.
            // r_d − F·y, in place of r_d, then S⁻¹ of it.
            let (k, b) = (*border, &self.border);
            let (ra, rd) = rhs.split_at_mut(m);
            for (r, v) in rd.iter_mut().enumerate() {
                *v -= b.f[r * m..(r + 1) * m].iter().zip(ra.iter()).map(|(f, y)| f * y).sum::<f64>();
            }
            let s = MatRef::from_column_major_slice(&b.schur, k, k);
            let perm = PermRef::new_checked(&b.perm, &b.perm_inv, k);
            dense_solve::solve_in_place_with_conj(s, s, perm, Conj::No, MatMut::from_column_major_slice_mut(rd, k, 1), Par::Seq, MemStack::new(&mut self.scratch));
            for (c, xd) in rd.iter().enumerate() {
                for (y, x) in ra.iter_mut().zip(&b.x[c * m..(c + 1) * m]) {
                    *y -= x * xd;
                }
            }
        }
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(LinearSolverError::NonFinite)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A nonsymmetric strip-like matrix of n unknowns whose last `k` rows and columns couple to
    /// every fourth unknown (as a free roller's to the strip's nodes it touches), in CSC.
    fn bordered_matrix(n: usize, k: usize) -> (SymbolicSparseColMat<usize>, Vec<f64>, DMatrix<f64>) {
        let m = n - k;
        let mut dense = DMatrix::<f64>::zeros(n, n);
        for i in 0..m {
            dense[(i, i)] = 4.0 + 0.1 * i as f64;
            if i + 1 < m {
                dense[(i, i + 1)] = -1.0 - 0.01 * i as f64;
                dense[(i + 1, i)] = -0.9;
            }
        }
        for c in 0..k {
            for i in (c..m).step_by(4) {
                dense[(i, m + c)] = 0.3 + 0.05 * c as f64;
                dense[(m + c, i)] = -0.2 - 0.01 * i as f64;
            }
            dense[(m + c, m + c)] = 1e-3 * (c + 1) as f64;
        }
        let (mut col_ptr, mut rows, mut values) = (vec![0], Vec::new(), Vec::new());
        for j in 0..n {
            for i in 0..n {
                if dense[(i, j)] != 0.0 {
                    rows.push(i);
                    values.push(dense[(i, j)]);
                }
            }
            col_ptr.push(rows.len());
        }
        (SymbolicSparseColMat::new_checked(n, n, col_ptr, None, rows), values, dense)
    }

    #[test]
    fn bordered_solve_matches_the_whole_lu_and_a_dense_solve() {
        // The Schur complement's elimination is exact algebra: its solution agrees with the LU
        // of the whole matrix and with nalgebra's dense LU to round-off (measured about 1e-15;
        // 1e-12 leaves room for the 3 x 3 complement's conditioning, whose corner is 1e-3).
        let (n, k) = (40, 3);
        let (pattern, values, dense) = bordered_matrix(n, k);
        let rhs: Vec<f64> = (0..n).map(|i| (0.7 * i as f64).sin() + 0.1).collect();
        let exact = dense.clone().lu().solve(&nalgebra::DVector::from_column_slice(&rhs)).expect("regular");
        let mut solutions = Vec::new();
        for border in [0, k] {
            let mut lu = SparseLu::default();
            lu.factorize(1, pattern.as_ref(), &values, border).unwrap();
            let mut x = rhs.clone();
            lu.solve_in_place(&mut x).unwrap();
            let err = x.iter().zip(exact.iter()).fold(0.0f64, |e, (a, b)| e.max((a - b).abs())) / exact.amax();
            assert!(err < 1e-12, "border {border}: {err:e} off the dense solve");
            // A second factorization of new values on the same pattern reuses the analysis.
            let scaled: Vec<f64> = values.iter().map(|v| 2.0 * v).collect();
            lu.factorize(1, pattern.as_ref(), &scaled, border).unwrap();
            let mut y = rhs.clone();
            lu.solve_in_place(&mut y).unwrap();
            assert!(y.iter().zip(&x).all(|(a, b)| (2.0 * a - b).abs() <= 1e-12 * exact.amax()), "border {border}: 2A·y = b");
            assert_eq!(lu.symbolic_count, 1);
            solutions.push(x);
        }
        // A singular complement is reported, not solved: the border rows zeroed.
        let mut singular = values.clone();
        for j in 0..n {
            for (p, &i) in pattern.as_ref().col_range(j).zip(pattern.as_ref().row_idx_of_col_raw(j)) {
                if i >= n - k {
                    singular[p] = 0.0;
                }
            }
        }
        assert!(matches!(SparseLu::default().factorize(1, pattern.as_ref(), &singular, k), Err(LinearSolverError::Singular(_))));
    }
}
