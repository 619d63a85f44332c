//! Degree-of-freedom map and assembly into a compressed-sparse-column pattern that is built once
//! and refilled in place every Newton iteration (no allocation in the hot loop).

use faer::sparse::{SymbolicSparseColMat, SymbolicSparseColMatRef};

/// Two displacement dofs per node (dof = 2·node + component). Every dof is an unknown of the
/// linear system; a constrained dof's equation is u_d = prescribed value, so its row holds only
/// the diagonal while its column keeps the coupling to the free rows. The first Newton
/// correction of an increment then carries the prescribed increment into the free dofs through
/// the tangent (the consistent predictor), instead of distorting one layer of elements.
#[derive(Clone, Debug, PartialEq)]
pub struct DofMap {
    constrained: Vec<bool>,
}

impl DofMap {
    pub fn new(n_nodes: usize, constrained: impl IntoIterator<Item = usize>) -> Self {
        let mut mask = vec![false; 2 * n_nodes];
        for d in constrained {
            mask[d] = true;
        }
        DofMap { constrained: mask }
    }

    pub fn n_dofs(&self) -> usize {
        self.constrained.len()
    }

    /// Appends `count` free dofs (e.g. a rigid tool's free coordinates) after the nodes' ones.
    pub fn push_free(&mut self, count: usize) -> std::ops::Range<usize> {
        let start = self.constrained.len();
        self.constrained.resize(start + count, false);
        start..start + count
    }

    pub fn is_constrained(&self, dof: usize) -> bool {
        self.constrained[dof]
    }

    /// Row index of dof's equilibrium equation in element blocks (none when constrained).
    pub fn row(&self, dof: usize) -> Option<usize> {
        (!self.constrained[dof]).then_some(dof)
    }

    pub fn constrained_dofs(&self) -> impl Iterator<Item = usize> + '_ {
        self.constrained.iter().enumerate().filter(|(_, c)| **c).map(|(d, _)| d)
    }
}

/// One assembly block: the rows it contributes to (`None`: skipped) and its columns.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    pub rows: Vec<Option<usize>>,
    pub cols: Vec<usize>,
}

/// Sparsity of the tangent plus, for every assembly block (an element, a load, a contact pair,
/// a constraint row), the position in the value array of each of its local entries.
#[derive(Clone, Debug)]
pub struct SparsityPattern {
    symbolic: SymbolicSparseColMat<usize>,
    /// For block b: `positions[offsets[b]..offsets[b + 1]]`, row-major over its local entries,
    /// `usize::MAX` where the row is skipped.
    positions: Vec<usize>,
    offsets: Vec<usize>,
}

impl SparsityPattern {
    /// Pattern of an `n` x `n` matrix from its blocks.
    pub fn from_blocks(n: usize, blocks: &[Block]) -> Self {
        let mut columns: Vec<Vec<usize>> = vec![Vec::new(); n];
        for b in blocks {
            for c in &b.cols {
                columns[*c].extend(b.rows.iter().flatten());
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
        for b in blocks {
            for r in &b.rows {
                for c in &b.cols {
                    positions.push(match r {
                        Some(r) => {
                            let range = col_ptr[*c]..col_ptr[*c + 1];
                            range.start + row_idx[range].binary_search(r).expect("entry in pattern")
                        }
                        None => usize::MAX,
                    });
                }
            }
            offsets.push(positions.len());
        }
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        SparsityPattern { symbolic, positions, offsets }
    }

    /// The pattern of the blocks it was built from followed by `added`, as `from_blocks` of
    /// all of them gives it, bit for bit: the added blocks' rows missing from a column are merged
    /// into its sorted rows, and the old blocks' positions are moved by the entries inserted
    /// before them. Neither the old blocks nor their entries are sorted again, which is what a
    /// contact coupling that grows the pattern within a Newton iteration costs otherwise (BUT,
    /// mortar: `from_blocks` and its sorts 7 % of the run).
    pub fn with_blocks_added(&self, added: &[Block]) -> Self {
        let (cp, ri) = (self.symbolic.col_ptr(), self.symbolic.row_idx());
        let n = self.size();
        let mut new_entries: Vec<(usize, usize)> = Vec::new();
        for b in added {
            for c in &b.cols {
                new_entries.extend(b.rows.iter().flatten().filter(|r| self.position(**r, *c).is_none()).map(|r| (*c, *r)));
            }
        }
        new_entries.sort_unstable();
        new_entries.dedup();
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::with_capacity(ri.len() + new_entries.len());
        // old position -> new position
        let mut moved = Vec::with_capacity(ri.len());
        col_ptr.push(0);
        let mut next = new_entries.iter().peekable();
        for col in 0..n {
            for &r in &ri[cp[col]..cp[col + 1]] {
                while let Some(&&(c, nr)) = next.peek() {
                    if c != col || nr > r {
                        break;
                    }
                    row_idx.push(nr);
                    next.next();
                }
                moved.push(row_idx.len());
                row_idx.push(r);
            }
            while let Some(&&(c, nr)) = next.peek() {
                if c != col {
                    break;
                }
                row_idx.push(nr);
                next.next();
            }
            col_ptr.push(row_idx.len());
        }
        let mut positions: Vec<usize> = self.positions.iter().map(|p| if *p == usize::MAX { usize::MAX } else { moved[*p] }).collect();
        let mut offsets = self.offsets.clone();
        let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
        let (cp, ri) = (symbolic.col_ptr(), symbolic.row_idx());
        for b in added {
            for r in &b.rows {
                for c in &b.cols {
                    positions.push(match r {
                        Some(r) => cp[*c] + ri[cp[*c]..cp[*c + 1]].binary_search(r).expect("entry in pattern"),
                        None => usize::MAX,
                    });
                }
            }
            offsets.push(positions.len());
        }
        SparsityPattern { symbolic, positions, offsets }
    }

    pub fn nnz(&self) -> usize {
        self.symbolic.row_idx().len()
    }

    /// The number of blocks the pattern holds the positions of.
    pub fn blocks(&self) -> usize {
        self.offsets.len() - 1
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

    /// Index of entry (row, col) in the value array, if it is in the pattern.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let (cp, ri) = (self.symbolic.col_ptr(), self.symbolic.row_idx());
        ri[cp[col]..cp[col + 1]].binary_search(&row).ok().map(|k| cp[col] + k)
    }

    /// Positions of (rows[0], col) and (rows[1], col) for rows[1] = rows[0] + 1 (a node's two
    /// rows, either of them possibly absent): the second is looked for right after the first
    /// before it is searched for.
    pub fn positions_of_rows(&self, rows: [Option<usize>; 2], col: usize) -> [Option<usize>; 2] {
        let ri = self.symbolic.row_idx();
        let first = rows[0].and_then(|r| self.position(r, col));
        let second = rows[1].and_then(|r| match first {
            Some(p) if ri.get(p + 1) == Some(&r) && p + 1 < self.symbolic.col_ptr()[col + 1] => Some(p + 1),
            _ => self.position(r, col),
        });
        [first, second]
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
    fn blocks_assemble_into_the_pattern_and_skip_constrained_rows() {
        // Two springs 0-1 and 1-2 (1 dof per "node" here), dof 0 constrained: its row is the
        // identity, its column keeps the coupling of row 1.
        let k = [1.0, -1.0, -1.0, 1.0];
        let blocks = vec![
            Block { rows: vec![None, Some(1)], cols: vec![0, 1] },
            Block { rows: vec![Some(1), Some(2)], cols: vec![1, 2] },
            Block { rows: vec![Some(0)], cols: vec![0] },
        ];
        let pat = SparsityPattern::from_blocks(3, &blocks);
        let mut vals = vec![0.0; pat.nnz()];
        pat.add_block(0, &k, &mut vals);
        pat.add_block(1, &k, &mut vals);
        pat.add_block(2, &[1.0], &mut vals);
        assert_eq!(pat.get(&vals, 0, 0), 1.0);
        assert_eq!(pat.get(&vals, 0, 1), 0.0);
        assert_eq!(pat.get(&vals, 1, 0), -1.0);
        assert_eq!(pat.get(&vals, 1, 1), 2.0);
        assert_eq!(pat.get(&vals, 2, 1), -1.0);
        assert_eq!(pat.nnz(), 6);
    }

    /// The pattern's arrays, to compare two patterns entry for entry.
    fn arrays(p: &SparsityPattern) -> (Vec<usize>, Vec<usize>, Vec<usize>, Vec<usize>) {
        (p.symbolic.col_ptr().to_vec(), p.symbolic.row_idx().to_vec(), p.positions.clone(), p.offsets.clone())
    }

    #[test]
    fn blocks_added_to_a_pattern_give_the_pattern_of_all_the_blocks() {
        // Pseudo-random blocks over 40 dofs (a linear congruential sequence), a few rows
        // constrained, added in three batches: the merged pattern equals the one built from
        // all blocks at once, positions included; a batch whose entries are all there already
        // changes only the positions.
        let mut state = 12345u64;
        let mut next = |m: usize| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((state >> 33) as usize) % m
        };
        let block = |next: &mut dyn FnMut(usize) -> usize| {
            let cols: Vec<usize> = (0..1 + next(6)).map(|_| next(40)).collect::<std::collections::BTreeSet<_>>().into_iter().collect();
            let rows = cols.iter().map(|c| (c % 7 != 3).then_some(*c)).collect();
            Block { rows, cols }
        };
        let mut blocks: Vec<Block> = (0..30).map(|_| block(&mut next)).collect();
        let mut pattern = SparsityPattern::from_blocks(40, &blocks);
        for batch in [5, 1, 12] {
            let added: Vec<Block> = (0..batch).map(|_| block(&mut next)).collect();
            pattern = pattern.with_blocks_added(&added);
            blocks.extend(added);
            assert_eq!(arrays(&pattern), arrays(&SparsityPattern::from_blocks(40, &blocks)), "after a batch of {batch}");
        }
        let nnz = pattern.nnz();
        let again = pattern.with_blocks_added(&blocks[..3]);
        blocks.extend(blocks[..3].to_vec());
        assert_eq!(again.nnz(), nnz);
        assert_eq!(arrays(&again), arrays(&SparsityPattern::from_blocks(40, &blocks)));
    }

    #[test]
    fn a_nodes_two_rows_are_found_with_one_search_as_with_two() {
        // Nodes of dofs 0-1, 2-3 (dof 2 constrained: no row), 4-5 and 6-7; in columns 6 and 7
        // row 0 is followed by row 3, not by row 1. Every row pair against every column, entries
        // present and absent, equals two separate searches.
        let blocks = vec![
            Block { rows: vec![Some(0), Some(1), None, Some(3)], cols: vec![0, 1, 2, 3] },
            Block { rows: vec![Some(0), Some(1), Some(4), Some(5)], cols: vec![0, 1, 4, 5] },
            Block { rows: vec![Some(0), Some(3)], cols: vec![6, 7] },
        ];
        let pat = SparsityPattern::from_blocks(8, &blocks);
        let mut seen = 0;
        for rows in [[Some(0), Some(1)], [None, Some(3)], [Some(2), Some(3)], [Some(4), Some(5)], [Some(4), None]] {
            for col in 0..8 {
                let expected = rows.map(|r| r.and_then(|r| pat.position(r, col)));
                assert_eq!(pat.positions_of_rows(rows, col), expected, "rows {rows:?}, column {col}");
                seen += expected.iter().flatten().count();
            }
        }
        // Present entries met: row 0 in 8 columns, row 1 in 6, row 3 in 6 (twice), rows 4 and 5
        // in 4 (row 4 twice), row 2 in none.
        assert_eq!(seen, 8 + 6 + 2 * 6 + 4 + 2 * 4);
    }
}
