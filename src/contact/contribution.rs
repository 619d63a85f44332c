//! What a contact evaluation hands to the assembly: forces on a few nodes and their Jacobian,
//! kept in a pool whose vectors are reused from one evaluation to the next (no allocation per
//! contact node once warmed up).

use super::surface::NodeRef;

/// Forces on `nodes` (x and y of each) and their Jacobian d forces / d x, row-major. A node may
/// appear twice (a missing neighbour repeats a segment's node) with zero entries in its slot.
/// The coordinates of rigid-tool nodes have no dof; when their tool has free coordinates, the
/// model appends those as `generalized` dofs after the nodes' coordinates (forces = generalized
/// forces, Jacobian extended by the chain rule).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ContactContribution {
    pub nodes: Vec<NodeRef>,
    pub forces: Vec<f64>,
    pub jacobian: Vec<f64>,
    pub generalized: Vec<usize>,
}

impl ContactContribution {
    pub fn coordinates(&self) -> usize {
        2 * self.nodes.len() + self.generalized.len()
    }

    /// Jacobian entry (row i, column j) in coordinates.
    pub fn jacobian_at(&self, i: usize, j: usize) -> f64 {
        self.jacobian[i * self.coordinates() + j]
    }

    /// Global dof of coordinate k (none for a rigid-tool node).
    pub fn dof(&self, k: usize) -> Option<usize> {
        if k >= 2 * self.nodes.len() {
            return Some(self.generalized[k - 2 * self.nodes.len()]);
        }
        match self.nodes[k / 2] {
            NodeRef::Mesh(i) => Some(2 * i + k % 2),
            NodeRef::Rigid { .. } => None,
        }
    }
}

/// The contributions of one evaluation.
#[derive(Clone, Debug, Default)]
pub struct ContactBuffer {
    items: Vec<ContactContribution>,
    len: usize,
}

impl ContactBuffer {
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// A new contribution on `nodes` with zero forces and Jacobian.
    pub fn push(&mut self, nodes: &[NodeRef]) -> &mut ContactContribution {
        if self.len == self.items.len() {
            self.items.push(ContactContribution::default());
        }
        let c = &mut self.items[self.len];
        self.len += 1;
        c.nodes.clear();
        c.nodes.extend_from_slice(nodes);
        c.generalized.clear();
        let n = 2 * nodes.len();
        c.forces.clear();
        c.forces.resize(n, 0.0);
        c.jacobian.clear();
        c.jacobian.resize(n * n, 0.0);
        c
    }

    pub fn iter(&self) -> impl Iterator<Item = &ContactContribution> {
        self.items[..self.len].iter()
    }

    pub fn iter_mut(&mut self) -> impl Iterator<Item = &mut ContactContribution> {
        self.items[..self.len].iter_mut()
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}
