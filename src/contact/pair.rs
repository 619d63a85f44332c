//! A contact pair: slave nodes (with tributary lengths) against a master surface, the per-node
//! contact history (committed only after convergence) and Archard wear. The contact is
//! discretized node to segment (the report's method, `node_to_segment`) or segment to segment
//! (`mortar`, condensed onto the slave nodes in `mortar_pair`); either way the friction law, its
//! history and the wear live on the slave nodes.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::contribution::ContactBuffer;
use super::friction::{FrictionError, FrictionLaw};
use super::node_to_segment::{nts_element, nts_element_with_tangent, NtsParameters, NtsState, SlipOrigin, NTS_COORDS};
use super::surface::{Closest, MasterSurface, NodeRef, SegmentGrid, FREE_END_EXTENSION};

/// How the contact constraint is discretized.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactDiscretization {
    /// Each slave node against the closest master segment (the report's method). Nodal
    /// pressures follow the master's nodes on non-matching meshes.
    #[default]
    NodeToSegment,
    /// Weighted gaps and slips integrated over the slave surface against the projected master
    /// (passes the contact patch test on non-matching meshes).
    Mortar,
}

impl ContactDiscretization {
    /// 0 node-to-segment, 1 mortar (the FMU parameter `contact_discretization`).
    pub fn code(self) -> i32 {
        match self {
            ContactDiscretization::NodeToSegment => 0,
            ContactDiscretization::Mortar => 1,
        }
    }

    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            0 => Some(ContactDiscretization::NodeToSegment),
            1 => Some(ContactDiscretization::Mortar),
            _ => None,
        }
    }
}

/// Reference position, trial displacement and committed displacement of a contact node.
pub type NodeKinematics = (Vector2<f64>, Vector2<f64>, Vector2<f64>);

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ContactParameters {
    /// Penalties [N/mm³ = MPa/mm].
    pub penalty_normal: f64,
    pub penalty_tangential: f64,
    pub friction: FrictionLaw,
    /// Archard K/H [1/MPa]; 1 gives the report's wear_i = z_i·H/K [N/mm = MPa·mm].
    pub wear_coefficient: f64,
    /// Strokes each simulated stroke stands for: multiplies the wear (depth and measure) of
    /// every increment, the usual acceleration of tool-life studies; 1 by default.
    #[serde(default = "one")]
    pub wear_multiplier: f64,
    /// Slave nodes farther than this from every master segment are not tracked [mm].
    pub search_radius: f64,
    pub discretization: ContactDiscretization,
    /// The master surface as C¹ Hermite curves through its nodes instead of chords, for a
    /// faceted master wrapped on a curved slave: mortar's master segments, and node to
    /// segment's closest point and gap (its forces still go to the segment's two nodes
    /// linearly).
    #[serde(default)]
    pub master_smoothing: bool,
}

/// Archard's K/H of a hardened tool-steel die [1/MPa]: K = 1.3e-4 over 850 HV = 8.34 GPa
/// (Archard 1953, the table of wear constants, unlubricated; lubricated forming wears less, down
/// to K ≈ 1e-6). docs/conventions.md has the range.
pub const TOOL_STEEL_K_OVER_H: f64 = 1.56e-8;

fn one() -> f64 {
    1.0
}

impl Default for ContactParameters {
    fn default() -> Self {
        ContactParameters { penalty_normal: 1e11, penalty_tangential: 1e11, friction: FrictionLaw::default(), wear_coefficient: TOOL_STEEL_K_OVER_H, wear_multiplier: 1.0, search_radius: 1.0, discretization: ContactDiscretization::NodeToSegment, master_smoothing: false }
    }
}

impl ContactParameters {
    pub fn validate(&self) -> Result<(), FrictionError> {
        let ok = self.penalty_normal.is_finite()
            && self.penalty_normal > 0.0
            && self.penalty_tangential.is_finite()
            && self.penalty_tangential > 0.0
            && self.wear_coefficient.is_finite()
            && self.wear_coefficient >= 0.0
            && self.wear_multiplier.is_finite()
            && self.wear_multiplier >= 1.0
            && self.search_radius.is_finite()
            && self.search_radius > 0.0;
        if !ok {
            return Err(FrictionError::InvalidParameter(format!("penalties and search radius must be > 0, wear coefficient >= 0, wear multiplier >= 1: {self:?}")));
        }
        self.friction.validate()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactStatus {
    #[default]
    Open,
    Stick,
    Slip,
}

impl ContactStatus {
    /// 0 open, 1 stick, 2 slip (for output arrays).
    pub fn code(self) -> f64 {
        match self {
            ContactStatus::Open => 0.0,
            ContactStatus::Stick => 1.0,
            ContactStatus::Slip => 2.0,
        }
    }
}

/// History and results at one slave node.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct ContactPointState {
    /// Master point (segment, ξ) the node was at: the origin of the next increment's slip.
    pub reference: Option<(usize, f64)>,
    pub status: ContactStatus,
    pub penetration: f64,
    /// Normal and (signed) tangential traction [MPa].
    pub t_n: f64,
    pub t_t: f64,
    /// Internal variable of mu(alpha).
    pub alpha: f64,
    pub mu: f64,
    /// Accumulated frictional slip Σγ [mm].
    pub slip: f64,
    /// Accumulated frictional work density Σ|t_T|·γ [N/mm].
    pub work: f64,
    /// Archard wear depth z = (K/H)·Σ t_N·γ [mm].
    pub wear: f64,
    /// The report's unscaled wear measure Σ t_N·γ [N/mm = MPa·mm] (times the wear multiplier).
    #[serde(default)]
    pub wear_measure: f64,
    /// Unit vector along which t_t acts on the master: the friction force on the master is
    /// A·t_t·direction (node to segment: the master segment's direction; mortar: the slave
    /// nodal tangent).
    #[serde(default)]
    pub direction: [f64; 2],
    /// Mortar: penetration of the discretized surfaces in the model's initial state that is
    /// not a load (`ContactPair::take_initial_interference`): taken off the weighted gap, never
    /// more than the current penetration, and released as the surfaces slide, by the factor
    /// e^(−γ/A) per slip increment γ over the tributary length A [mm].
    #[serde(default)]
    pub interference: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct SlaveNode {
    pub node: NodeRef,
    /// Tributary length [mm] (reference configuration).
    pub area: f64,
}

#[derive(Clone, Debug)]
pub struct ContactPair {
    pub name: String,
    pub slaves: Vec<SlaveNode>,
    pub master: MasterSurface,
    pub params: ContactParameters,
    /// Slave surface segments [a, b] as slave indices, the slave body on the left of a -> b
    /// (needed by the mortar discretization; set with `with_slave_surface`).
    pub(super) slave_segments: Vec<[usize; 2]>,
    /// Per slave segment: the slave node before a and after b along the surface, if any.
    pub(super) slave_neighbours: Vec<[Option<usize>; 2]>,
    pub(super) committed: Vec<ContactPointState>,
    pub(super) trial: Vec<ContactPointState>,
    /// Segment lengths at the committed state (arc lengths for slip across segment ends).
    committed_lengths: Vec<f64>,
    pub(super) grid: SegmentGrid,
    pub(super) ends: Vec<[Vector2<f64>; 2]>,
    pub(super) mortar: super::mortar_pair::MortarScratch,
    /// Mortar: differentiate the rigid tools' node coordinates too (set when a tool of the pair
    /// turns about a free rotation; a tool that only translates gets its derivatives from the
    /// deformable side's by translation invariance, which is cheaper).
    pub(super) rigid_derivatives: bool,
    /// Mortar: exact unit outward normals of a rigid slave tool's profile, one per slave node
    /// (`with_exact_slave_normals`).
    pub(super) slave_normals: Option<Vec<[f64; 2]>>,
}

impl ContactPair {
    pub fn new(name: &str, slaves: Vec<SlaveNode>, master: MasterSurface, params: ContactParameters, pos: impl Fn(NodeRef) -> Vector2<f64>) -> Result<Self, FrictionError> {
        params.validate()?;
        if slaves.iter().any(|s| !(s.area.is_finite() && s.area > 0.0)) {
            return Err(FrictionError::InvalidParameter(format!("contact pair '{name}': every slave node needs a positive tributary length")));
        }
        let committed_lengths = master.segments.iter().map(|[a, b]| (pos(*b) - pos(*a)).norm()).collect();
        let n = slaves.len();
        let mut pair = ContactPair {
            name: name.into(),
            slaves,
            master,
            params,
            committed: vec![ContactPointState::default(); n],
            trial: vec![ContactPointState::default(); n],
            committed_lengths,
            grid: SegmentGrid::default(),
            ends: Vec::new(),
            slave_segments: Vec::new(),
            slave_neighbours: Vec::new(),
            mortar: Default::default(),
            rigid_derivatives: false,
            slave_normals: None,
        };
        // The search structures are built once here so that `closest` works before the first
        // evaluation too.
        pair.ends = pair.master.segments.iter().map(|[a, b]| [pos(*a), pos(*b)]).collect();
        pair.grid.rebuild(&pair.ends, pair.params.search_radius);
        Ok(pair)
    }

    /// Declares the slave surface: edges [a, b] between slave nodes with the slave body on the
    /// left of a -> b (open or closed chains), as the mortar discretization needs them.
    pub fn with_slave_surface(mut self, edges: &[[NodeRef; 2]]) -> Result<Self, FrictionError> {
        let index = |n: NodeRef| self.slaves.iter().position(|s| s.node == n);
        let mut segments = Vec::with_capacity(edges.len());
        for [a, b] in edges {
            match (index(*a), index(*b)) {
                (Some(i), Some(j)) if i != j => segments.push([i, j]),
                _ => return Err(FrictionError::InvalidParameter(format!("contact pair '{}': slave surface edge {a:?} -> {b:?} must join two different slave nodes", self.name))),
            }
        }
        let ending_at = |k: usize| segments.iter().position(|s| s[1] == k);
        let starting_at = |k: usize| segments.iter().position(|s| s[0] == k);
        self.slave_neighbours = segments.iter().map(|[a, b]| [ending_at(*a).map(|s| segments[s][0]), starting_at(*b).map(|s| segments[s][1])]).collect();
        self.slave_segments = segments;
        Ok(self)
    }

    /// The closest master segment within the search radius, unless the point lies past the free
    /// end of an open master chain (there is no surface to touch there).
    fn closest(&self, xs: &Vector2<f64>) -> Option<Closest> {
        // Within 1 % of the end segment's length a node still touches its extension, so that
        // an edge node that slides exactly to the end of a surface does not flip open/closed.
        let beyond_end = |c: &Closest| (c.xi < -FREE_END_EXTENSION && self.master.prev(c.segment).is_none()) || (c.xi > 1.0 + FREE_END_EXTENSION && self.master.next(c.segment).is_none());
        self.grid.closest(xs, &self.ends, self.params.search_radius).filter(|c| !beyond_end(c))
    }

    /// Master node sets that this pair can couple wherever the contact lies, when the slave is
    /// rigid (a tool): every run of W consecutive master segments. A contribution couples the
    /// master segments that one slave node faces and their neighbours, so as the sheet slides its
    /// couplings stay inside such runs; reserving them up front spares the sparsity pattern a
    /// symbolic re-analysis each time the contact reaches a new segment. W is 3 for node to
    /// segment (a segment and its neighbours, for the averaged normals); for mortar it is the
    /// segments a slave node's support overlaps at the median lengths, plus the two neighbours.
    /// Couplings outside (a much longer slave support somewhere) are still added as they appear.
    /// Empty for a deformable slave: its couplings to the master move with the sliding.
    pub fn coupling_windows(&self) -> Vec<Vec<NodeRef>> {
        if self.slaves.iter().any(|s| matches!(s.node, NodeRef::Mesh(_))) || self.master.segments.is_empty() {
            return Vec::new();
        }
        let median = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let segments = match self.params.discretization {
            ContactDiscretization::NodeToSegment => 3,
            ContactDiscretization::Mortar => {
                let support = median(self.slaves.iter().map(|s| 2.0 * s.area).collect());
                let master = median(self.committed_lengths.clone());
                (support / master).ceil().min(16.0) as usize + 3
            }
        };
        (0..self.master.segments.len())
            .map(|first| {
                let mut nodes = self.master.segments[first].to_vec();
                let mut m = first;
                for _ in 1..segments {
                    let Some(next) = self.master.next(m) else { break };
                    nodes.push(self.master.segments[next][1]);
                    m = next;
                }
                nodes.retain(|n| matches!(n, NodeRef::Mesh(_)));
                nodes
            })
            .collect()
    }

    /// The nodes of one of this pair's contributions with its master nodes moved `shift` nodes
    /// along the master surface, the others kept: where that coupling will be once the
    /// surfaces have slid so far against each other (what the model reserves in the sparsity
    /// pattern ahead of the sliding). `false` if a master node's chain ends first.
    pub fn shifted_along_master(&self, nodes: &[NodeRef], shift: isize, out: &mut Vec<NodeRef>) -> bool {
        out.clear();
        for n in nodes {
            match self.master.node_along(*n, 0) {
                None => out.push(*n),
                Some(_) => match self.master.node_along(*n, shift) {
                    Some(m) => out.push(m),
                    None => return false,
                },
            }
        }
        true
    }

    /// The mortar evaluations' work so far (zero for node to segment).
    pub fn mortar_counts(&self) -> super::mortar_pair::MortarCounts {
        self.mortar.counts
    }

    pub fn states(&self) -> &[ContactPointState] {
        &self.committed
    }

    /// Whether the contact forces must be differentiated with respect to the rigid tools'
    /// node coordinates one by one (a tool of the pair turns about a free rotation).
    pub fn set_rigid_derivatives(&mut self, on: bool) -> Result<(), String> {
        if on && self.slave_normals.is_some() {
            return Err(format!("contact pair '{}': exact slave normals are for a tool that only translates, not one that turns", self.name));
        }
        self.rigid_derivatives = on;
        Ok(())
    }

    /// Mortar: the slave is a rigid tool's profile that only translates, with these exact unit
    /// outward normals at its nodes (`contact::profile_normals`); each slave segment is then the
    /// cubic Hermite curve through its nodes with their tangents, within O(h⁴/R³) of an arc
    /// instead of a chord that sags h²/8R. Node to segment does not use them.
    pub fn with_exact_slave_normals(mut self, normals: Vec<[f64; 2]>) -> Result<Self, FrictionError> {
        if normals.len() != self.slaves.len() {
            return Err(FrictionError::InvalidParameter(format!("contact pair '{}': {} slave normals for {} slave nodes", self.name, normals.len(), self.slaves.len())));
        }
        if self.slaves.iter().any(|s| !matches!(s.node, NodeRef::Rigid { .. })) {
            return Err(FrictionError::InvalidParameter(format!("contact pair '{}': exact slave normals need a rigid slave", self.name)));
        }
        if normals.iter().any(|n| !((n[0] * n[0] + n[1] * n[1]).sqrt() - 1.0).abs().lt(&1e-9)) {
            return Err(FrictionError::InvalidParameter(format!("contact pair '{}': slave normals must be unit vectors", self.name)));
        }
        self.slave_normals = Some(normals);
        Ok(self)
    }

    pub fn set_states(&mut self, states: Vec<ContactPointState>, lengths: Vec<f64>) -> Result<(), String> {
        if states.len() != self.committed.len() || lengths.len() != self.committed_lengths.len() {
            return Err(format!("contact state does not fit pair '{}'", self.name));
        }
        self.committed = states;
        self.committed_lengths = lengths;
        Ok(())
    }

    /// The history of the last evaluation (not yet committed).
    pub fn trial_states(&self) -> &[ContactPointState] {
        &self.trial
    }

    pub fn committed_lengths(&self) -> &[f64] {
        &self.committed_lengths
    }

    /// Where the slip of this increment starts, seen from segment `k`.
    fn slip_origin(&self, reference: Option<(usize, f64)>, k: usize) -> SlipOrigin {
        let Some((k_n, xi_n)) = reference else { return SlipOrigin::None };
        if k == k_n {
            return SlipOrigin::SameSegment { xi_n };
        }
        // Walk the chain from the committed segment in one direction, adding committed lengths.
        let l = &self.committed_lengths;
        let walk = |step: &dyn Fn(usize) -> Option<usize>, mut offset: f64| {
            let mut s = k_n;
            for _ in 0..self.master.segments.len() {
                match step(s) {
                    Some(j) if j == k => return Some(offset),
                    Some(j) => {
                        offset += l[j];
                        s = j;
                    }
                    None => break,
                }
            }
            None
        };
        if let Some(offset) = walk(&|s| self.master.next(s), (1.0 - xi_n) * l[k_n]) {
            return SlipOrigin::BeforeNode1 { offset };
        }
        if let Some(offset) = walk(&|s| self.master.prev(s), xi_n * l[k_n]) {
            return SlipOrigin::AfterNode2 { offset };
        }
        SlipOrigin::None
    }

    /// Contact forces for nodes at reference position + displacement, `(X, u, u_committed) =
    /// at(node)`, appended to `out`; the trial history is updated. Returns the round-off noise
    /// of the forces. `threads` share the mortar segments' kernels (the answers do not depend on
    /// it).
    pub fn evaluate(&mut self, at: impl Fn(NodeRef) -> NodeKinematics + Sync, with_tangent: bool, threads: usize, out: &mut ContactBuffer) -> Result<f64, FrictionError> {
        self.rebuild_search(&at);
        match self.params.discretization {
            ContactDiscretization::NodeToSegment => self.evaluate_node_to_segment(&at, with_tangent, out),
            ContactDiscretization::Mortar => self.evaluate_mortar(&at, with_tangent, threads, out),
        }
    }

    /// The master segments' current ends and the search grid over them.
    fn rebuild_search(&mut self, at: &impl Fn(NodeRef) -> NodeKinematics) {
        let pos = |n: NodeRef| {
            let (x, u, _) = at(n);
            x + u
        };
        self.ends.clear();
        self.ends.extend(self.master.segments.iter().map(|[a, b]| [pos(*a), pos(*b)]));
        let radius = self.params.search_radius;
        self.grid.rebuild(&self.ends, radius);
    }

    /// Mortar: records the penetration of each slave node's weighted gap at the positions `at`
    /// (the model's initial state) as interference that is not a load. Discretized surfaces
    /// that start in contact overlap by their interpolation error: a strip wrapped on the BUT
    /// die overlaps it by 4e-4 mm at the ends of the wrap (docs/contact.md), which would press
    /// with 400 MPa before any load. Node to segment: nothing to do (its nodes start on the
    /// master).
    pub fn take_initial_interference(&mut self, at: impl Fn(NodeRef) -> NodeKinematics + Sync) -> Result<(), FrictionError> {
        if self.params.discretization != ContactDiscretization::Mortar || self.slaves.is_empty() {
            return Ok(());
        }
        self.rebuild_search(&at);
        let gaps = self.mortar_weighted_gaps(&at)?;
        for (st, g) in self.committed.iter_mut().zip(gaps) {
            st.interference = g.map_or(0.0, |g| (-g).max(0.0));
        }
        self.trial.clone_from(&self.committed);
        Ok(())
    }

    fn evaluate_node_to_segment(&mut self, at: &impl Fn(NodeRef) -> NodeKinematics, with_tangent: bool, out: &mut ContactBuffer) -> Result<f64, FrictionError> {
        let pos = |n: NodeRef| {
            let (x, u, _) = at(n);
            x + u
        };
        let mut noise_sq = 0.0;
        for (i, slave) in self.slaves.iter().enumerate() {
            let xs = pos(slave.node);
            let old = self.committed[i];
            let mut st = ContactPointState { reference: None, status: ContactStatus::Open, penetration: 0.0, t_n: 0.0, t_t: 0.0, mu: self.params.friction.mu(old.alpha), ..old };
            if let Some(c) = self.closest(&xs) {
                let [a, b] = self.master.segments[c.segment];
                let before = self.master.prev(c.segment).map(|k| self.master.segments[k][0]);
                let after = self.master.next(c.segment).map(|k| self.master.segments[k][1]);
                let nodes = [slave.node, before.unwrap_or(a), a, b, after.unwrap_or(b)];
                st.reference = Some((c.segment, c.xi));
                let origin = self.slip_origin(old.reference, c.segment);
                let p = NtsParameters { penalty_normal: self.params.penalty_normal, penalty_tangential: self.params.penalty_tangential, friction: &self.params.friction, area: slave.area, hermite_master: self.params.master_smoothing };
                let (mut x, mut u) = ([0.0; NTS_COORDS], [0.0; NTS_COORDS]);
                for (k, n) in nodes.iter().enumerate() {
                    let (xr, un, _) = at(*n);
                    (x[2 * k], x[2 * k + 1], u[2 * k], u[2 * k + 1]) = (xr.x, xr.y, un.x, un.y);
                }
                let h = NtsState { neighbours: [before.is_some(), after.is_some()], origin, t_t_n: old.t_t, alpha_n: old.alpha, was_slipping: old.status == ContactStatus::Slip };
                let result = if with_tangent {
                    nts_element_with_tangent(x, u, &h, &p)?
                } else {
                    nts_element(x, u, &h, &p)?.map(|r| (r, [[0.0; NTS_COORDS]; NTS_COORDS]))
                };
                if let Some((r, jacobian)) = result {
                    st.reference = Some((c.segment, r.xi));
                    st.status = if r.slip { ContactStatus::Slip } else { ContactStatus::Stick };
                    st.penetration = r.penetration;
                    st.t_n = r.t_n;
                    st.t_t = r.t_t;
                    st.alpha = r.alpha;
                    st.mu = self.params.friction.mu(r.alpha);
                    st.slip = old.slip + r.gamma;
                    st.work = old.work + r.t_t.abs() * r.gamma;
                    let measure = self.params.wear_multiplier * r.t_n * r.gamma;
                    st.wear_measure = old.wear_measure + measure;
                    st.wear = old.wear + self.params.wear_coefficient * measure;
                    let (xa, xb) = (pos(a), pos(b));
                    let e = (xb - xa).normalize();
                    st.direction = [e.x, e.y];
                    // Forces carry the round-off of eps·|u or X_a − X_b|·penalty·area.
                    let rel = [x[0] - x[4], x[1] - x[5], x[6] - x[4], x[7] - x[5]];
                    let scale = u.iter().chain(&rel).fold(0.0f64, |m, v| m.max(v.abs()));
                    let n = f64::EPSILON * scale * (self.params.penalty_normal + self.params.penalty_tangential) * slave.area;
                    noise_sq += n * n;
                    let c = out.push(&nodes);
                    c.forces.copy_from_slice(&r.forces);
                    for (dst, src) in c.jacobian.iter_mut().zip(jacobian.iter().flatten()) {
                        *dst = *src;
                    }
                }
            }
            self.trial[i] = st;
        }
        Ok(noise_sq.sqrt())
    }

    /// Makes the last evaluation the committed contact state (history, wear, lengths).
    pub fn commit(&mut self) {
        self.committed.clone_from(&self.trial);
        for (l, [a, b]) in self.committed_lengths.iter_mut().zip(&self.ends) {
            *l = (b - a).norm();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rigid master chain y = 0 from x = 1 to x = 0 (body below) and one mesh slave node.
    fn pair() -> ContactPair {
        let master = MasterSurface::new(vec![[NodeRef::Rigid { tool: 0, node: 0 }, NodeRef::Rigid { tool: 0, node: 1 }]]);
        let pos = |n: NodeRef| match n {
            NodeRef::Rigid { node: 0, .. } => Vector2::new(1.0, 0.0),
            NodeRef::Rigid { .. } => Vector2::new(0.0, 0.0),
            NodeRef::Mesh(_) => Vector2::new(0.5, 0.0),
        };
        let params = ContactParameters { search_radius: 0.5, ..Default::default() };
        ContactPair::new("test", vec![SlaveNode { node: NodeRef::Mesh(0), area: 1.0 }], master, params, pos).unwrap()
    }

    fn contributions(p: &mut ContactPair, slave: Vector2<f64>) -> usize {
        let mut out = ContactBuffer::default();
        let at = |n: NodeRef| match n {
            NodeRef::Rigid { node: 0, .. } => (Vector2::new(1.0, 0.0), Vector2::zeros(), Vector2::zeros()),
            NodeRef::Rigid { .. } => (Vector2::zeros(), Vector2::zeros(), Vector2::zeros()),
            NodeRef::Mesh(_) => (slave, Vector2::zeros(), Vector2::zeros()),
        };
        p.evaluate(at, false, 1, &mut out).unwrap();
        out.len()
    }

    #[test]
    fn no_contact_past_the_free_end_of_an_open_master_chain() {
        let mut p = pair();
        // Penetrating by 1e-6 mm: over the segment, 0.5 % past its end (still its extension),
        // and 10 % past either end (no surface there).
        assert_eq!(contributions(&mut p, Vector2::new(0.5, -1e-6)), 1);
        assert_eq!(contributions(&mut p, Vector2::new(1.005, -1e-6)), 1);
        assert_eq!(contributions(&mut p, Vector2::new(1.1, -1e-6)), 0);
        assert_eq!(contributions(&mut p, Vector2::new(-0.1, -1e-6)), 0);
    }
}

#[cfg(test)]
mod coupling_window_tests {
    use super::*;
    use crate::contact::ContactBuffer;

    /// A rigid tool of `ns` segments (slave, spacing 0.5, body above) slid in +x over a mesh strip
    /// of `nm` segments (master, spacing `h`, body below), pressed 1e-4 into it: at every slide
    /// position every contribution's mesh nodes lie in one of `coupling_windows`, so the
    /// reserved pattern covers all the couplings the sliding makes (contract).
    fn windows_cover_every_contribution(discretization: ContactDiscretization, master_smoothing: bool, h: f64) {
        let (ns, nm) = (6, (8.0 / h) as usize);
        let tool: Vec<Vector2<f64>> = (0..=ns).map(|i| Vector2::new(0.5 * i as f64, 0.0)).collect();
        // Master walked in −x so that its body (below) is on the left.
        let strip: Vec<Vector2<f64>> = (0..=nm).map(|i| Vector2::new(6.0 - h * i as f64, 1e-4)).collect();
        let slaves = (0..=ns).map(|i| SlaveNode { node: NodeRef::Rigid { tool: 0, node: i }, area: if i == 0 || i == ns { 0.25 } else { 0.5 } }).collect();
        let master = MasterSurface::new((0..nm).map(|i| [NodeRef::Mesh(i), NodeRef::Mesh(i + 1)]).collect());
        let params = ContactParameters { search_radius: 0.5, discretization, master_smoothing, ..Default::default() };
        let pos = |n: NodeRef| match n {
            NodeRef::Rigid { node, .. } => tool[node],
            NodeRef::Mesh(i) => strip[i],
        };
        let edges: Vec<[NodeRef; 2]> = (0..ns).map(|i| [NodeRef::Rigid { tool: 0, node: i }, NodeRef::Rigid { tool: 0, node: i + 1 }]).collect();
        let mut pair = ContactPair::new("tool", slaves, master, params, pos).unwrap().with_slave_surface(&edges).unwrap();
        let windows = pair.coupling_windows();
        assert_eq!(windows.len(), nm);
        let mut checked = 0;
        for step in 0..40 {
            let slide = Vector2::new(0.037 * step as f64, 0.0);
            let at = |n: NodeRef| match n {
                NodeRef::Rigid { node, .. } => (tool[node], slide, slide),
                NodeRef::Mesh(i) => (strip[i], Vector2::zeros(), Vector2::zeros()),
            };
            let mut out = ContactBuffer::default();
            pair.evaluate(at, true, 1, &mut out).unwrap();
            for c in out.iter() {
                let mesh: Vec<NodeRef> = c.nodes.iter().copied().filter(|n| matches!(n, NodeRef::Mesh(_))).collect();
                assert!(windows.iter().any(|w| mesh.iter().all(|n| w.contains(n))), "{discretization:?}, slide {}: {mesh:?} in no window", slide.x);
                checked += 1;
            }
        }
        assert!(checked > 40, "only {checked} contributions");
    }

    #[test]
    fn reserved_couplings_cover_a_rigid_tool_sliding_node_to_segment() {
        windows_cover_every_contribution(ContactDiscretization::NodeToSegment, false, 0.3);
    }

    #[test]
    fn reserved_couplings_cover_a_rigid_tool_sliding_mortar() {
        // Master finer (0.3) and coarser (0.9) than the tool's 0.5, chords and Hermite.
        for (smooth, h) in [(false, 0.3), (true, 0.3), (true, 0.9)] {
            windows_cover_every_contribution(ContactDiscretization::Mortar, smooth, h);
        }
    }
}
