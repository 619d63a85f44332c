//! Degree-of-freedom map and assembly into a compressed-sparse-column pattern that is built once
//! and refilled in place every Newton iteration (no allocation in the hot loop).

use faer::sparse::{SymbolicSparseColMat, SymbolicSparseColMatRef};

/// Two displacement dofs per node (dof = 2·node + component); constrained dofs have no
/// equation number, free ones are numbered 0..n_free.
#[derive(Clone, Debug, PartialEq)]
pub struct DofMap {
    equation: Vec<Option<usize>>,
    n_free: usize,
}

impl DofMap {
    pub fn new(n_nodes: usize, constrained: impl IntoIterator<Item = usize>) -> Self {
        let mut fixed = vec![false; 2 * n_nodes];
        for d in constrained {
            fixed[d] = true;
        }
        let mut n_free = 0;
        let equation = fixed
            .iter()
            .map(|&f| {
                (!f).then(|| {
                    n_free += 1;
                    n_free - 1
                })
            })
            .collect();
        DofMap { equation, n_free }
    }

    pub fn n_dofs(&self) -> usize {
        self.equation.len()
    }

    pub fn n_free(&self) -> usize {
        self.n_free
    }

    pub fn equation(&self, dof: usize) -> Option<usize> {
        self.equation[dof]
    }

    pub fn equations(&self) -> &[Option<usize>] {
        &self.equation
    }
}

/// Sparsity of the free-free block of the tangent plus, for every assembly block (an element
/// or a contact pair), the position in the value array of each of its local entries.
#[derive(Clone, Debug)]
pub struct SparsityPattern {
    symbolic: SymbolicSparseColMat<usize>,
    /// For block b: `positions[offsets[b]..offsets[b + 1]]`, row-major over its local dofs,
    /// `usize::MAX` where the row or column is constrained.
    positions: Vec<usize>,
    offsets: Vec<usize>,
}

impl SparsityPattern {
    /// Pattern of an `n` x `n` matrix from blocks given as lists of equation numbers.
    pub fn from_blocks<'a>(n: usize, blocks: impl Iterator<Item = &'a [Option<usize>]> + Clone) -> Self {
        let mut columns: Vec<Vec<usize>> = vec![Vec::new(); n];
        for eqs in blocks.clone() {
            for c in eqs.iter().flatten() {
                columns[*c].extend(eqs.iter().flatten());
            }
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for col in &mut columns {
            col.sort_unstable();
            col.dedup();
            row_idx.extend_from_slice(col);
            col_ptr.push(row_idx.len());
        }
        let mut positions = Vec::new();
        let mut offsets = vec![0];
        for eqs in blocks {
            for r in eqs {
                for c in eqs {
                    positions.push(match (r, c) {
                        (Some(r), Some(c)) => {
                            let range = col_ptr[*c]..col_ptr[*c + 1];
                            range.start + row_idx[range].binary_search(r).expect("entry in pattern")
                        }
                        _ => usize::MAX,
                    });
                }
            }
            offsets.push(positions.len());
        }
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        SparsityPattern { symbolic, positions, offsets }
    }

    pub fn nnz(&self) -> usize {
        self.symbolic.row_idx().len()
    }

    pub fn size(&self) -> usize {
        self.symbolic.nrows()
    }

    pub fn symbolic(&self) -> SymbolicSparseColMatRef<'_, usize> {
        self.symbolic.as_ref()
    }

    /// Adds the row-major local matrix of block `b` into `values`.
    pub fn add_block(&self, b: usize, local: &[f64], values: &mut [f64]) {
        let pos = &self.positions[self.offsets[b]..self.offsets[b + 1]];
        debug_assert_eq!(pos.len(), local.len());
        for (p, v) in pos.iter().zip(local) {
            if *p != usize::MAX {
                values[*p] += v;
            }
        }
    }

    /// Entry (row, col) of the assembled matrix, 0 outside the pattern (for tests and output).
    pub fn get(&self, values: &[f64], row: usize, col: usize) -> f64 {
        let (cp, ri) = (self.symbolic.col_ptr(), self.symbolic.row_idx());
        ri[cp[col]..cp[col + 1]].binary_search(&row).map(|k| values[cp[col] + k]).unwrap_or(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_assemble_into_the_pattern_and_skip_constrained_dofs() {
        // Two 2-dof "springs" 0-1 and 1-2 with dof 0 constrained.
        let map = DofMap::new(2, [0]);
        assert_eq!(map.n_free(), 3);
        let b1 = [map.equation(0), map.equation(1)];
        let b2 = [map.equation(1), map.equation(2)];
        let blocks: Vec<&[Option<usize>]> = vec![&b1, &b2];
        let pat = SparsityPattern::from_blocks(3, blocks.iter().copied());
        let mut vals = vec![0.0; pat.nnz()];
        let k = [1.0, -1.0, -1.0, 1.0];
        pat.add_block(0, &k, &mut vals);
        pat.add_block(1, &k, &mut vals);
        assert_eq!(pat.get(&vals, 0, 0), 2.0);
        assert_eq!(pat.get(&vals, 0, 1), -1.0);
        assert_eq!(pat.get(&vals, 1, 1), 1.0);
        assert_eq!(pat.get(&vals, 2, 0), 0.0);
        assert_eq!(pat.nnz(), 4);
    }
}
