//! Mortar contact condensed onto the slave nodes of a pair (Popp et al. 2009, penalty form as
//! Fischer & Wriggers 2005):
//!   weighted gap   g̃_j = Σ_segments ∫ N_j·g dΓ,   pressure  t_N,j = eps_N·<−g̃_j>/A_j,
//!   weighted slip  s̃_j = Σ_segments ∫ N_j·Δ dΓ,   Δs_j = s̃_j/A_j,
//! with A_j the slave node's tributary length. At each slave node the report's frictional return
//! mapping turns the trial traction t_T,n + eps_T·Δs_j into t_T,j (mu(alpha), stick or slip), and
//! Archard wear grows by (K/H)·t_N,j·γ_j. The contact forces are
//!   f = Σ_j t_N,j·∇g̃_j − t_T,j·∇s̃_j
//! (the normal part is the gradient of Σ_j eps_N·<−g̃_j>²/(2·A_j)), and their tangent
//!   K = Σ_j [∇g̃_j ⊗ ∇t_N,j − ∇s̃_j ⊗ ∇t_T,j] + ∇²(Σ_j t_N,j·g̃_j − t_T,j·s̃_j)|_{t frozen}.
//! The second term is the Hessian of one scalar per mortar segment: dual numbers of second order
//! over the segment's free coordinates (4 for a rigid slave, 8 for a rigid master or a smoothed
//! one, up to 16) give it exactly; the first term is a rank-two update per slave node.
//!
//! A uniform contact pressure passes between non-matching meshes exactly (the contact patch
//! test), because every slave node weighs the gap over its whole support.

use crate::dual::{Dual, Dual2};

use super::contribution::ContactBuffer;
use super::friction::FrictionError;
use super::mortar::{mortar_segment, mortar_segment_on, MortarIntegrals, Topology, MORTAR_COORDS, SLOT_A};
use super::pair::{ContactPair, ContactPointState, ContactStatus, NodeKinematics};
use super::surface::NodeRef;

/// Sparse gradient over node coordinates.
type Gradient = Vec<(NodeRef, [f64; 2])>;

/// Reference positions, displacements and committed displacements of a mortar segment's nodes,
/// coordinate by coordinate.
fn gather_coordinates(at: &impl Fn(NodeRef) -> NodeKinematics, nodes: &SegmentNodes) -> [[f64; MORTAR_COORDS]; 3] {
    let (mut x, mut u, mut un) = ([0.0; MORTAR_COORDS], [0.0; MORTAR_COORDS], [0.0; MORTAR_COORDS]);
    for (k, node) in nodes.iter().enumerate() {
        let (xr, ud, uc) = at(*node);
        (x[2 * k], x[2 * k + 1], u[2 * k], u[2 * k + 1], un[2 * k], un[2 * k + 1]) = (xr.x, xr.y, ud.x, ud.y, uc.x, uc.y);
    }
    [x, u, un]
}

fn add_to(g: &mut Gradient, node: NodeRef, v: [f64; 2]) {
    match g.iter_mut().find(|(n, _)| *n == node) {
        Some((_, w)) => {
            w[0] += v[0];
            w[1] += v[1];
        }
        None => g.push((node, v)),
    }
}

/// How much work the mortar evaluations of a pair did (for the benchmark's cost split).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MortarCounts {
    pub evaluations: usize,
    /// Slave and master segment pairs integrated in plain numbers (pass 1's candidates).
    pub candidates: usize,
    /// Mortar segments differentiated with their Hessian, and with their gradient only.
    pub hessians: usize,
    pub gradients: usize,
}

/// Work arrays of the mortar evaluation, kept between evaluations (no allocation once warm).
#[derive(Clone, Debug, Default)]
pub struct MortarScratch {
    pub counts: MortarCounts,
    /// (slave segment, master segment) pairs that overlap in the last evaluation.
    pairs: Vec<(usize, usize)>,
    /// Pass 1's finds, one slot per slave segment.
    overlaps: Vec<SlaveSegmentOverlaps>,
    gap: Vec<f64>,
    slip: Vec<f64>,
    overlap: Vec<f64>,
    tangent: Vec<[f64; 2]>,
    /// Largest coordinate difference or displacement met by each slave node [mm] (round-off).
    scale: Vec<f64>,
    /// Active nodes' pressure, tangential traction and d t_T / d(t_trial, t_N).
    active: Vec<bool>,
    t_n: Vec<f64>,
    t_t: Vec<f64>,
    dt_t: Vec<[f64; 2]>,
    grad_gap: Vec<Gradient>,
    grad_slip: Vec<Gradient>,
    /// One active node's coupled nodes and its gradients over them (dense).
    nodes: Vec<NodeRef>,
    dense_gap: Vec<f64>,
    dense_slip: Vec<f64>,
    /// Pass 2's segments with an active slave node, and their derivatives.
    jobs: Vec<SegmentJob>,
    derivatives: Vec<Option<SegmentDerivatives>>,
}

/// Pass 1's finds for one slave segment: the master segments the grid offered (after the box
/// test) and the integrals of those it overlaps within the search radius.
#[derive(Clone, Debug, Default)]
struct SlaveSegmentOverlaps {
    candidates: Vec<usize>,
    hits: Vec<OverlapIntegrals>,
}

/// One overlapping (slave, master) segment pair of pass 1, in plain numbers.
#[derive(Clone, Copy, Debug)]
struct OverlapIntegrals {
    master: usize,
    gap: [f64; 2],
    slip: [f64; 2],
    overlap: [f64; 2],
    tangent: [[f64; 2]; 2],
    /// Largest coordinate difference or displacement of the segment pair [mm] (round-off).
    scale: f64,
}

/// Fewest slave segments worth a thread of their own in pass 1 (a few µs each: some candidates
/// of 0.6 µs).
const SLAVE_SEGMENTS_PER_THREAD: usize = 32;

/// Fewest mortar segments worth a thread of their own (each 20 µs or more with the Hessian).
const SEGMENTS_PER_THREAD: usize = 8;

/// Which coordinates of a mortar segment are seeded (`segment_derivatives`).
#[derive(Clone, Copy, Debug)]
enum Seeding {
    AllButA,
    AllSmoothButA,
    Master,
    SmoothMaster,
    Slave,
    All,
    AllSmooth,
}

/// One mortar segment of pass 2, gathered: what its derivatives need and where they go.
#[derive(Clone, Debug)]
struct SegmentJob {
    /// Its slave segment's nodes a, b (slave indices).
    ends: [usize; 2],
    nodes: SegmentNodes,
    topology: Topology,
    x: [f64; MORTAR_COORDS],
    u: [f64; MORTAR_COORDS],
    un: [f64; MORTAR_COORDS],
    /// [t_N,a, t_N,b, −t_T,a, −t_T,b].
    weights: [f64; 4],
    seeding: Seeding,
}

impl SegmentJob {
    fn derivatives(&self, hessian: bool) -> Option<SegmentDerivatives> {
        let Self { x, u, un, weights, .. } = self;
        let t = &self.topology;
        // A side without dofs is one rigid tool (slave or master surface): its resultant goes
        // on its first slot.
        let (slave_rigid, master_rigid) = (Some(SLOT_A), Some(4));
        match self.seeding {
            Seeding::AllButA => segment_derivatives::<10, 55, false>(ALL_BUT_A, Some(SLOT_A), x, u, un, t, *weights, hessian),
            Seeding::AllSmoothButA => segment_derivatives::<14, 105, false>(ALL_SMOOTH_BUT_A, Some(SLOT_A), x, u, un, t, *weights, hessian),
            // A rigid slave with exact normals (the BUT die) takes the kernel for a fixed slave.
            Seeding::Master if t.slave_normals.is_some() => segment_derivatives::<4, 10, true>(MASTER_FREE, slave_rigid, x, u, un, t, *weights, hessian),
            Seeding::SmoothMaster if t.slave_normals.is_some() => segment_derivatives::<8, 36, true>(SMOOTH_MASTER_FREE, slave_rigid, x, u, un, t, *weights, hessian),
            Seeding::Master => segment_derivatives::<4, 10, false>(MASTER_FREE, slave_rigid, x, u, un, t, *weights, hessian),
            Seeding::SmoothMaster => segment_derivatives::<8, 36, false>(SMOOTH_MASTER_FREE, slave_rigid, x, u, un, t, *weights, hessian),
            Seeding::Slave => segment_derivatives::<8, 36, false>(SLAVE_FREE, master_rigid, x, u, un, t, *weights, hessian),
            Seeding::All => segment_derivatives::<12, 78, false>(ALL_FREE, None, x, u, un, t, *weights, hessian),
            Seeding::AllSmooth => segment_derivatives::<16, 136, false>(ALL_SMOOTH_FREE, None, x, u, un, t, *weights, hessian),
        }
    }
}

impl MortarScratch {
    fn reset(&mut self, n: usize) {
        self.pairs.clear();
        for v in [&mut self.gap, &mut self.slip, &mut self.overlap, &mut self.scale, &mut self.t_n, &mut self.t_t] {
            v.clear();
            v.resize(n, 0.0);
        }
        self.tangent.clear();
        self.tangent.resize(n, [0.0; 2]);
        self.active.clear();
        self.active.resize(n, false);
        self.dt_t.clear();
        self.dt_t.resize(n, [0.0; 2]);
        self.grad_gap.resize_with(n, Vec::new);
        self.grad_slip.resize_with(n, Vec::new);
        self.grad_gap.iter_mut().chain(self.grad_slip.iter_mut()).for_each(|g| g.clear());
    }
}

/// Value gradients of [g̃_a, g̃_b, s̃_a, s̃_b] and the Hessian of φ = Σ λ_j·g̃_j + μ_j·s̃_j of one
/// mortar segment, in its 16 coordinates.
#[derive(Clone, Debug)]
struct SegmentDerivatives {
    grad: [[f64; MORTAR_COORDS]; 4],
    hessian: [[f64; MORTAR_COORDS]; MORTAR_COORDS],
}

fn outputs<T: Copy>(r: &MortarIntegrals<T>) -> [T; 4] {
    [r.gap[0], r.gap[1], r.slip[0], r.slip[1]]
}

/// Gradients over the coordinates `free` (the others are a rigid tool's, or those of one node,
/// slave node a, between two bodies with dofs) and, with `hessian`, the Hessian of φ over them:
/// one pass of second-order duals, or of first-order ones without the Hessian. The other
/// coordinates' derivatives are not seeded: the integrals are invariant under a translation of
/// all 16 coordinates, so theirs sum, per direction, to minus the free ones'; that sum, and the
/// Hessian's rows and columns of the same translation, are put on `summed_slot`. That is exact
/// for a single node, and all that a tool's resultant and a translating tool's free
/// coordinates need.
/// With `FIXED_SLAVE` (only where `free` leaves out the slave's coordinates and the slave has
/// exact normals) the kernel takes the slave as fixed (`mortar_segment_on`).
fn segment_derivatives<const N: usize, const M: usize, const FIXED_SLAVE: bool>(free: [usize; N], summed_slot: Option<usize>, x: &[f64; MORTAR_COORDS], u: &[f64; MORTAR_COORDS], un: &[f64; MORTAR_COORDS], topology: &Topology, weights: [f64; 4], hessian: bool) -> Option<SegmentDerivatives> {
    let mut d = SegmentDerivatives { grad: [[0.0; MORTAR_COORDS]; 4], hessian: [[0.0; MORTAR_COORDS]; MORTAR_COORDS] };
    let seeded = |i: usize| free.iter().position(|f| *f == i);
    if hessian {
        let ud: [Dual2<N, M>; MORTAR_COORDS] = std::array::from_fn(|i| match seeded(i) {
            Some(k) => Dual2::variable(u[i], k),
            None => <Dual2<N, M> as crate::dual::Scalar>::from(u[i]),
        });
        // The kernel in its copy for the CPU's vector extensions: the duals' gradient and
        // Hessian rows fill them (1.25 to 1.4x on the BUT's segments, docs/verification.md).
        let r = crate::simd::vectorized(#[inline(always)] || mortar_segment_on::<_, FIXED_SLAVE>(x, &ud, un, topology))?;
        let mut phi = <Dual2<N, M> as crate::dual::Scalar>::from(0.0);
        for (q, v) in outputs(&r).iter().enumerate() {
            phi += *v * weights[q];
            for (k, fk) in free.iter().enumerate() {
                d.grad[q][*fk] = v.grad[k];
            }
        }
        for (k, fk) in free.iter().enumerate() {
            for (l, fl) in free.iter().enumerate() {
                d.hessian[*fk][*fl] = phi.hessian(k, l);
            }
        }
    } else {
        let ud: [Dual<N>; MORTAR_COORDS] = std::array::from_fn(|i| match seeded(i) {
            Some(k) => Dual::variable(u[i], k),
            None => <Dual<N> as crate::dual::Scalar>::from(u[i]),
        });
        let r = crate::simd::vectorized(#[inline(always)] || mortar_segment_on::<_, FIXED_SLAVE>(x, &ud, un, topology))?;
        for (q, v) in outputs(&r).iter().enumerate() {
            for (k, fk) in free.iter().enumerate() {
                d.grad[q][*fk] = v.eps[k];
            }
        }
    }
    if let Some(slot) = summed_slot {
        for g in d.grad.iter_mut() {
            for c in 0..2 {
                g[2 * slot + c] = -free.iter().filter(|f| *f % 2 == c).map(|f| g[*f]).sum::<f64>();
            }
        }
        // The same invariance for the Hessian: the tool's translation derivative D_c = −Σ_free,c ∂,
        // so ∂²φ/∂T_c∂x_f = −Σ_free,c H_if and ∂²φ/∂T_c∂T_e = Σ_free,c Σ_free,e H_ik. Exact for a
        // tool whose free coordinates translate it (all its nodes share ∂x/∂q); a tool that turns
        // is differentiated node by node instead.
        if hessian {
            let h = &mut d.hessian;
            for c in 0..2 {
                for f in free {
                    let v = -free.iter().filter(|i| *i % 2 == c).map(|i| h[*i][f]).sum::<f64>();
                    h[2 * slot + c][f] = v;
                    h[f][2 * slot + c] = v;
                }
            }
            for c in 0..2 {
                for e in 0..2 {
                    h[2 * slot + c][2 * slot + e] = free.iter().filter(|i| *i % 2 == c).flat_map(|i| free.iter().filter(|k| *k % 2 == e).map(move |k| (*i, *k))).map(|(i, k)| h[i][k]).sum::<f64>();
                }
            }
        }
    }
    Some(d)
}

/// Coordinates with dofs: the slave's 4 nodes, the master segment's 2 nodes (and its 2
/// neighbours when the master is smoothed).
const SLAVE_FREE: [usize; 8] = [0, 1, 2, 3, 4, 5, 6, 7];
const MASTER_FREE: [usize; 4] = [8, 9, 10, 11];
const SMOOTH_MASTER_FREE: [usize; 8] = [8, 9, 10, 11, 12, 13, 14, 15];
const ALL_FREE: [usize; 12] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11];
const ALL_SMOOTH_FREE: [usize; 16] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15];
/// Between two deformable bodies, all but slave node a's: its derivatives follow from the
/// others' by translation invariance (as a rigid side's do), which saves two of the 12 or 16
/// seeds (Hessian widths 55 and 105 instead of 78 and 136).
pub const ALL_BUT_A: [usize; 10] = [0, 1, 4, 5, 6, 7, 8, 9, 10, 11];
const ALL_SMOOTH_BUT_A: [usize; 14] = [0, 1, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15];

/// Nodes of one mortar segment, in slot order.
type SegmentNodes = [NodeRef; MORTAR_COORDS / 2];

impl ContactPair {
    /// Slave indices [previous, a, b, next] of slave segment k (a missing neighbour repeats a / b).
    fn segment_slaves(&self, k: usize) -> ([usize; 4], [bool; 2]) {
        let [a, b] = self.slave_segments[k];
        let [p, n] = self.slave_neighbours[k];
        ([p.unwrap_or(a), a, b, n.unwrap_or(b)], [p.is_some(), n.is_some()])
    }

    /// The nodes of mortar segment (k, m) (a missing neighbour repeats its segment's node) and
    /// its topology.
    fn segment_nodes(&self, k: usize, m: usize) -> (SegmentNodes, Topology) {
        let (s, nb) = self.segment_slaves(k);
        let [c, d] = self.master.segments[m];
        let (before, after) = (self.master.prev(m), self.master.next(m));
        let slave_normals = self.slave_normals.as_ref().map(|n| [n[s[1]], n[s[2]]]);
        let topology = Topology { slave_neighbours: nb, free_ends: [before.is_none(), after.is_none()], master_neighbours: [before.is_some(), after.is_some()], smooth_master: self.params.master_smoothing, slave_normals };
        let c_prev = before.map_or(c, |j| self.master.segments[j][0]);
        let d_next = after.map_or(d, |j| self.master.segments[j][1]);
        ([self.slaves[s[0]].node, self.slaves[s[1]].node, self.slaves[s[2]].node, self.slaves[s[3]].node, c, d, c_prev, d_next], topology)
    }

    /// Pass 1 of a mortar evaluation: each slave node's weighted gap, slip and overlap, summed
    /// over the mortar segments of its support (plain f64), and the segment pairs that touch.
    /// The slave segments' overlaps are found over `threads`, each into its own slot, and summed
    /// in slave segment order, as one thread would.
    fn mortar_integrals(&self, at: &(impl Fn(NodeRef) -> NodeKinematics + Sync), threads: usize, s: &mut MortarScratch) {
        let mut found = std::mem::take(&mut s.overlaps);
        found.resize_with(self.slave_segments.len(), SlaveSegmentOverlaps::default);
        crate::parallel::for_each_slot(threads, SLAVE_SEGMENTS_PER_THREAD, &mut found, |k, slot| self.slave_segment_overlaps(at, k, slot));
        for (k, f) in found.iter().enumerate() {
            let [a, b] = self.slave_segments[k];
            s.counts.candidates += f.candidates.len();
            for hit in &f.hits {
                for (q, j) in [a, b].into_iter().enumerate() {
                    s.gap[j] += hit.gap[q];
                    s.slip[j] += hit.slip[q];
                    s.overlap[j] += hit.overlap[q];
                    s.tangent[j] = hit.tangent[q];
                    s.scale[j] = s.scale[j].max(hit.scale);
                }
                s.pairs.push((k, hit.master));
            }
        }
        s.overlaps = found;
    }

    /// The master segments that slave segment k overlaps within the search radius, and their
    /// integrals (pass 1, for one slave segment).
    fn slave_segment_overlaps(&self, at: &impl Fn(NodeRef) -> NodeKinematics, k: usize, out: &mut SlaveSegmentOverlaps) {
        let radius = self.params.search_radius;
        let [a, b] = self.slave_segments[k];
        let pos = |j: usize| {
            let (x, u, _) = at(self.slaves[j].node);
            x + u
        };
        let (xa, xb) = (pos(a), pos(b));
        self.grid.candidates(&xa.inf(&xb), &xa.sup(&xb), &mut out.candidates);
        // The grid's cells hold every master segment of a few element lengths around: those
        // whose curve lies farther than the search radius from this slave segment's in x or
        // y are dropped before their integrals. Their gap is the distance along the ray
        // (|g| = |x_m − x_s|), of one sign over the overlap (a sign change would be a point in
        // common), so the radius test below drops them too; except an "overlap" met through a
        // Hermite master curve extrapolated far beyond its ends, which the test below can
        // pass (a gap of 0.45 mm from a segment 5 mm away, in this file's tests): the box
        // keeps that out by distance, the grid only by its cell size. Each curve's box is its chord's
        // grown by the chord's length: that holds a Hermite curve's bulge (at most 0.6 of the
        // chord: |h10|, |h11| <= 4/27, tangents at most 2 apart) and a master point met a
        // little beyond the segment's end (a free end's extension, rays of a curved normal
        // field).
        let slave_margin = (xb - xa).norm();
        let (lo, hi) = (xa.inf(&xb).add_scalar(-slave_margin), xa.sup(&xb).add_scalar(slave_margin));
        out.candidates.retain(|m| {
            let [c, d] = self.ends[*m];
            let margin = radius + (d - c).norm();
            let (mlo, mhi) = (c.inf(&d).add_scalar(-margin), c.sup(&d).add_scalar(margin));
            mlo.x <= hi.x && lo.x <= mhi.x && mlo.y <= hi.y && lo.y <= mhi.y
        });
        out.hits.clear();
        for &m in &out.candidates {
            let (nodes, topology) = self.segment_nodes(k, m);
            let [x, u, un] = gather_coordinates(at, &nodes);
            let Some(r) = mortar_segment::<f64>(&x, &u, &un, &topology) else { continue };
            let length = r.overlap[0] + r.overlap[1];
            // Facing surface farther than the search radius: not this contact.
            if length > 0.0 && ((r.gap[0] + r.gap[1]) / length).abs() > radius {
                continue;
            }
            let scale = (0..MORTAR_COORDS).map(|i| u[i].abs().max((x[i] - x[2 * SLOT_A + i % 2]).abs())).fold(0.0, f64::max);
            out.hits.push(OverlapIntegrals { master: m, gap: r.gap, slip: r.slip, overlap: r.overlap, tangent: r.tangent, scale });
        }
    }

    /// Each slave node's weighted gap g̃/A at the positions `at` (None where its support does
    /// not overlap the master), for `ContactPair::take_initial_interference`.
    pub(super) fn mortar_weighted_gaps(&mut self, at: &(impl Fn(NodeRef) -> NodeKinematics + Sync)) -> Result<Vec<Option<f64>>, FrictionError> {
        if self.slave_segments.is_empty() {
            return Err(FrictionError::InvalidParameter(format!("contact pair '{}': mortar contact needs the slave surface's segments", self.name)));
        }
        let mut s = std::mem::take(&mut self.mortar);
        s.reset(self.slaves.len());
        self.mortar_integrals(at, 1, &mut s);
        let gaps = self.slaves.iter().enumerate().map(|(j, slave)| (s.overlap[j] > 1e-9 * slave.area).then(|| s.gap[j] / slave.area)).collect();
        self.mortar = s;
        Ok(gaps)
    }

    pub(super) fn evaluate_mortar(&mut self, at: &(impl Fn(NodeRef) -> NodeKinematics + Sync), with_tangent: bool, threads: usize, out: &mut ContactBuffer) -> Result<f64, FrictionError> {
        if self.slave_segments.is_empty() && !self.slaves.is_empty() {
            return Err(FrictionError::InvalidParameter(format!("contact pair '{}': mortar contact needs the slave surface's segments", self.name)));
        }
        let n = self.slaves.len();
        let mut s = std::mem::take(&mut self.mortar);
        s.reset(n);
        s.counts.evaluations += 1;
        self.mortar_integrals(at, threads, &mut s);
        let gather = |nodes: &SegmentNodes| gather_coordinates(at, nodes);

        // Nodal pressures and the frictional return mapping at the slave nodes.
        let (eps_n, eps_t) = (self.params.penalty_normal, self.params.penalty_tangential);
        let friction = &self.params.friction;
        let mut noise_sq = 0.0;
        for j in 0..n {
            let old = self.committed[j];
            let mut st = ContactPointState { reference: None, status: ContactStatus::Open, penetration: 0.0, t_n: 0.0, t_t: 0.0, mu: friction.mu(old.alpha), ..old };
            let area = self.slaves[j].area;
            let geometric = s.gap[j] / area;
            let weighted_gap = geometric + old.interference;
            // What is left of the initial interference: no more than the penetration now.
            st.interference = old.interference.min((-geometric).max(0.0));
            // Touching (g̃ = 0) counts as closed so that the penalty stiffness is there from the start.
            // A node whose support overlaps the master only by round-off (a master node on its
            // support's end) is not in contact.
            if s.overlap[j] > 1e-9 * area && weighted_gap <= 0.0 {
                let t_n = eps_n * -weighted_gap;
                let t_trial = old.t_t + eps_t * s.slip[j] / area;
                let round_off = 16.0 * f64::EPSILON * s.scale[j] * eps_t;
                let fr = friction.update(Dual::<2>::variable(t_trial, 0), Dual::<2>::variable(t_n, 1), old.alpha, eps_t, old.status == ContactStatus::Slip, round_off)?;
                let dt = fr.traction.eps;
                st.status = if fr.slip { ContactStatus::Slip } else { ContactStatus::Stick };
                st.penetration = -weighted_gap;
                st.t_n = t_n;
                st.t_t = fr.traction.re;
                st.alpha = fr.alpha;
                st.mu = friction.mu(fr.alpha);
                st.slip = old.slip + fr.gamma;
                st.interference *= (-fr.gamma / area).exp();
                st.work = old.work + st.t_t.abs() * fr.gamma;
                let measure = self.params.wear_multiplier * t_n * fr.gamma;
                st.wear_measure = old.wear_measure + measure;
                st.wear = old.wear + self.params.wear_coefficient * measure;
                st.direction = s.tangent[j];
                s.active[j] = true;
                s.t_n[j] = t_n;
                s.t_t[j] = st.t_t;
                s.dt_t[j] = [dt[0], dt[1]];
                let noise = f64::EPSILON * s.scale[j] * (eps_n + eps_t) * area;
                noise_sq += noise * noise;
            }
            self.trial[j] = st;
        }

        // Pass 2: forces and the Hessian part of the tangent per mortar segment. The segments'
        // kernels (20 to 26 µs each with the Hessian, most of a BUT evaluation) run over the
        // threads, each into its own slot; their sums below go in pair order, as one thread's.
        s.jobs.clear();
        for pi in 0..s.pairs.len() {
            let (k, m) = s.pairs[pi];
            let [a, b] = self.slave_segments[k];
            if !s.active[a] && !s.active[b] {
                continue;
            }
            let (nodes, topology) = self.segment_nodes(k, m);
            let slave_free = nodes[..4].iter().any(|n| matches!(n, NodeRef::Mesh(_)));
            let master_free = nodes[4..].iter().any(|n| matches!(n, NodeRef::Mesh(_)));
            // A tool that turns needs its own nodes' derivatives (a rotation is not a
            // translation): all coordinates seeded. One that translates under force control gets
            // them from the translation invariance, on its slot, as a fixed tool (a pressed
            // roller: 8 instead of 12 seeded coordinates, Hessian width 36 instead of 78); between
            // two deformable bodies (the BUT blank holder on the strip) slave node a's do.
            let turns = self.rigid_derivatives;
            let (slave_free, master_free) = if turns { (true, true) } else { (slave_free, master_free) };
            let seeding = match (slave_free, master_free, topology.smooth_master) {
                (false, false, _) => continue,
                (true, true, false) if !turns => Seeding::AllButA,
                (true, true, true) if !turns => Seeding::AllSmoothButA,
                (false, true, false) => Seeding::Master,
                (false, true, true) => Seeding::SmoothMaster,
                (true, false, _) => Seeding::Slave,
                (true, true, false) => Seeding::All,
                (true, true, true) => Seeding::AllSmooth,
            };
            let [x, u, un] = gather(&nodes);
            let weights = [s.t_n[a], s.t_n[b], -s.t_t[a], -s.t_t[b]];
            s.jobs.push(SegmentJob { ends: [a, b], nodes, topology, x, u, un, weights, seeding });
        }
        if with_tangent {
            s.counts.hessians += s.jobs.len();
        } else {
            s.counts.gradients += s.jobs.len();
        }
        let (jobs, derivatives) = (&s.jobs, &mut s.derivatives);
        derivatives.clear();
        derivatives.resize_with(jobs.len(), || None);
        crate::parallel::for_each_slot(threads, SEGMENTS_PER_THREAD, derivatives, |i, slot| *slot = jobs[i].derivatives(with_tangent));
        for ji in 0..s.jobs.len() {
            let SegmentJob { ends: [a, b], nodes, weights, .. } = s.jobs[ji];
            let Some(d) = s.derivatives[ji].take() else { continue };
            let c = out.push(&nodes);
            for i in 0..MORTAR_COORDS {
                c.forces[i] = (0..4).map(|q| weights[q] * d.grad[q][i]).sum();
            }
            if with_tangent {
                for (dst, src) in c.jacobian.iter_mut().zip(d.hessian.iter().flatten()) {
                    *dst = *src;
                }
                for (q, j) in [a, b].into_iter().enumerate() {
                    if !s.active[j] {
                        continue;
                    }
                    for (slot, node) in nodes.iter().enumerate() {
                        let (gg, gs) = ([d.grad[q][2 * slot], d.grad[q][2 * slot + 1]], [d.grad[2 + q][2 * slot], d.grad[2 + q][2 * slot + 1]]);
                        if gg != [0.0; 2] {
                            add_to(&mut s.grad_gap[j], *node, gg);
                        }
                        if gs != [0.0; 2] {
                            add_to(&mut s.grad_slip[j], *node, gs);
                        }
                    }
                }
            }
        }

        // The rank-two part per active slave node: ∇g̃ ⊗ ∇t_N − ∇s̃ ⊗ ∇t_T, with
        // ∇t_N = −(eps_N/A)·∇g̃ and ∇t_T = (∂t_T/∂t_trial)·(eps_T/A)·∇s̃ + (∂t_T/∂t_N)·∇t_N.
        if with_tangent {
            for j in 0..n {
                if !s.active[j] {
                    continue;
                }
                s.nodes.clear();
                for (node, _) in s.grad_gap[j].iter().chain(&s.grad_slip[j]) {
                    if !s.nodes.contains(node) {
                        s.nodes.push(*node);
                    }
                }
                let area = self.slaves[j].area;
                let dim = 2 * s.nodes.len();
                // The two gradients over the node list, in the reused dense buffers.
                for (dense, g) in [(&mut s.dense_gap, &s.grad_gap[j]), (&mut s.dense_slip, &s.grad_slip[j])] {
                    dense.clear();
                    dense.resize(dim, 0.0);
                    for (node, w) in g {
                        let k = s.nodes.iter().position(|x| x == node).expect("listed");
                        dense[2 * k] += w[0];
                        dense[2 * k + 1] += w[1];
                    }
                }
                let (gg, gs) = (&s.dense_gap, &s.dense_slip);
                let [d_trial, d_n] = s.dt_t[j];
                let c = out.push(&s.nodes);
                for r in 0..dim {
                    for col in 0..dim {
                        let dtn = -eps_n / area * gg[col];
                        let dtt = d_trial * eps_t / area * gs[col] + d_n * dtn;
                        c.jacobian[r * dim + col] = gg[r] * dtn - gs[r] * dtt;
                    }
                }
            }
        }
        self.mortar = s;
        Ok(noise_sq.sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{ContactDiscretization, ContactParameters, FrictionLaw, MasterSurface, SlaveNode};
    use nalgebra::Vector2;

    /// A deformable slave strip of `ns` segments over a deformable master strip of `nm`
    /// segments (non-matching), both perturbed, with friction history (committed tractions
    /// `slip_history`·(i − 2), master moved by `master_moved` in −x since): the assembled contact
    /// forces' Jacobian against central differences.
    fn assembled_jacobian_error(omega: f64, slip_history: f64, master_moved: f64, master_smoothing: bool) -> (f64, usize, usize) {
        let ns = 5;
        let nm = 7;
        // Slave nodes 0..=ns along y ≈ 0 from x = 0 to 2.5 (body above), master nodes after them.
        let mut xs: Vec<Vector2<f64>> = (0..=ns).map(|i| Vector2::new(0.5 * i as f64, 0.01 * (i as f64 * 1.3).sin())).collect();
        let master_x: Vec<Vector2<f64>> = (0..=nm).map(|i| Vector2::new(2.9 - 0.47 * i as f64, 0.004 - 0.003 * (i as f64 * 0.7).cos())).collect();
        let n_slave = xs.len();
        xs.extend(master_x);
        let slaves = (0..n_slave).map(|i| SlaveNode { node: NodeRef::Mesh(i), area: if i == 0 || i == ns { 0.25 } else { 0.5 } }).collect();
        let master = MasterSurface::new((0..nm).map(|i| [NodeRef::Mesh(n_slave + i), NodeRef::Mesh(n_slave + i + 1)]).collect());
        let params = ContactParameters {
            penalty_normal: 1e4,
            penalty_tangential: 3e3,
            friction: FrictionLaw { mu0: 0.2, alpha_coefficients: [-1e-2, 0.0, 0.0, 0.0, 0.0], omega, ..Default::default() },
            search_radius: 0.5,
            discretization: ContactDiscretization::Mortar,
            master_smoothing,
            ..Default::default()
        };
        let pos = |n: NodeRef| match n {
            NodeRef::Mesh(i) => xs[i],
            NodeRef::Rigid { .. } => unreachable!(),
        };
        let mut pair = ContactPair::new("test", slaves, master, params, pos).unwrap().with_slave_surface(&(0..ns).map(|i| [NodeRef::Mesh(i), NodeRef::Mesh(i + 1)]).collect::<Vec<_>>()).unwrap();
        // Committed history: some slip and traction so that nodes slip or stick.
        let mut states = pair.states().to_vec();
        for (i, st) in states.iter_mut().enumerate() {
            st.t_t = slip_history * (i as f64 - 2.0);
            st.alpha = 0.3 * i as f64;
            st.status = if i % 2 == 0 { ContactStatus::Slip } else { ContactStatus::Stick };
        }
        let lengths = pair.committed_lengths().to_vec();
        pair.set_states(states, lengths).unwrap();
        let n_nodes = xs.len();
        let u0: Vec<f64> = (0..2 * n_nodes).map(|k| 1e-3 * ((k as f64 * 0.77).sin()) - if k % 2 == 1 && k / 2 < n_slave { 2e-3 } else { 0.0 }).collect();
        let u_committed: Vec<f64> = (0..2 * n_nodes).map(|k| if k / 2 >= n_slave && k % 2 == 0 { -master_moved } else { 0.0 }).collect();
        let forces = |pair: &mut ContactPair, u: &[f64], tangent: bool| {
            let at = |n: NodeRef| match n {
                NodeRef::Mesh(i) => (xs[i], Vector2::new(u[2 * i], u[2 * i + 1]), Vector2::new(u_committed[2 * i], u_committed[2 * i + 1])),
                NodeRef::Rigid { .. } => unreachable!(),
            };
            let mut out = ContactBuffer::default();
            pair.evaluate(at, tangent, 1, &mut out).unwrap();
            let mut f = vec![0.0; 2 * n_nodes];
            let mut k = vec![0.0; 4 * n_nodes * n_nodes];
            for c in out.iter() {
                for i in 0..c.coordinates() {
                    let di = c.dof(i).unwrap();
                    f[di] += c.forces[i];
                    for j in 0..c.coordinates() {
                        k[di * 2 * n_nodes + c.dof(j).unwrap()] += c.jacobian_at(i, j);
                    }
                }
            }
            (f, k)
        };
        let (_, k) = forces(&mut pair, &u0, true);
        let active = pair.trial_states().iter().filter(|s| s.status != ContactStatus::Open).count();
        let slipping = pair.trial_states().iter().filter(|s| s.status == ContactStatus::Slip).count();
        let h = 1e-7;
        let (mut worst, mut largest) = (0.0f64, 0.0f64);
        let dim = 2 * n_nodes;
        for col in 0..dim {
            let (mut up, mut um) = (u0.clone(), u0.clone());
            up[col] += h;
            um[col] -= h;
            let (fp, _) = forces(&mut pair, &up, false);
            let (fm, _) = forces(&mut pair, &um, false);
            for row in 0..dim {
                let fd = (fp[row] - fm[row]) / (2.0 * h);
                worst = worst.max((fd - k[row * dim + col]).abs());
                largest = largest.max(k[row * dim + col].abs());
            }
        }
        (worst / largest, active, slipping)
    }

    #[test]
    fn mortar_tangent_stick_and_slip_matches_central_differences() {
        // Deformable slave on a deformable non-matching master; tolerance 1e-6 relative to the
        // largest entry (central differences with h = 1e-7 on penalties of 1e4: ~1e-8).
        let (mut stick_seen, mut slip_seen) = (false, false);
        // The master moved 1e-7 mm since the committed state (trial tractions far inside the
        // cone: stick) or 0.02 mm (slip).
        for (omega, history, moved, smooth) in [(0.0, 0.0, 1e-7, false), (1.0, 0.0, 1e-7, false), (0.0, 2.0, 0.02, false), (1.0, 2.0, 0.02, false), (1.0, 0.0, 1e-7, true), (1.0, 2.0, 0.02, true)] {
            let (err, active, slipping) = assembled_jacobian_error(omega, history, moved, smooth);
            println!("ω = {omega}, history {history}, smoothed master {smooth}: {active} active nodes, {slipping} slipping, relative tangent error {err:.2e}");
            stick_seen |= slipping < active;
            slip_seen |= slipping > 0;
            assert!(active >= 3, "ω = {omega}: only {active} active nodes");
            assert!(err < 1e-6, "ω = {omega}, history {history}: relative tangent error {err:e}");
        }
        assert!(stick_seen && slip_seen, "both sticking and slipping nodes must be checked");
    }

    /// The force on a rigid slave tool (the BUT die), which the kernel does not differentiate
    /// for but takes from the translation invariance of the integrals, against the forces that
    /// dual numbers give the same slave when its nodes are mesh nodes; chord and Hermite
    /// master, sticking and slipping.
    #[test]
    fn rigid_slave_resultant_equals_the_differentiated_slave_forces() {
        let (ns, nm) = (5, 7);
        let slave_x: Vec<Vector2<f64>> = (0..=ns).map(|i| Vector2::new(0.5 * i as f64, 0.01 * (i as f64 * 1.3).sin())).collect();
        let master_x: Vec<Vector2<f64>> = (0..=nm).map(|i| Vector2::new(2.9 - 0.47 * i as f64, 0.004 - 0.003 * (i as f64 * 0.7).cos())).collect();
        // Mesh nodes: the master's, then (second variant) the slave's.
        let xs: Vec<Vector2<f64>> = master_x.iter().chain(&slave_x).copied().collect();
        let slave_node = |rigid: bool, i: usize| if rigid { NodeRef::Rigid { tool: 0, node: i } } else { NodeRef::Mesh(nm + 1 + i) };
        for (smooth, moved) in [(false, 1e-7), (false, 0.02), (true, 1e-7), (true, 0.02)] {
            let mut resultants = Vec::new();
            for rigid in [true, false] {
                let slaves = (0..=ns).map(|i| SlaveNode { node: slave_node(rigid, i), area: if i == 0 || i == ns { 0.25 } else { 0.5 } }).collect();
                let master = MasterSurface::new((0..nm).map(|i| [NodeRef::Mesh(i), NodeRef::Mesh(i + 1)]).collect());
                let params = ContactParameters {
                    penalty_normal: 1e4,
                    penalty_tangential: 3e3,
                    friction: FrictionLaw { mu0: 0.2, ..Default::default() },
                    search_radius: 0.5,
                    discretization: ContactDiscretization::Mortar,
                    master_smoothing: smooth,
                    ..Default::default()
                };
                let position = |n: NodeRef| match n {
                    NodeRef::Mesh(i) => xs[i],
                    NodeRef::Rigid { node, .. } => slave_x[node],
                };
                let edges: Vec<[NodeRef; 2]> = (0..ns).map(|i| [slave_node(rigid, i), slave_node(rigid, i + 1)]).collect();
                let mut pair = ContactPair::new("die", slaves, master, params, position).unwrap().with_slave_surface(&edges).unwrap();
                // The slave pressed 2e-3 mm down, the master slid by `moved` in −x since the committed state.
                let at = |n: NodeRef| match n {
                    NodeRef::Mesh(i) if i <= nm => (xs[i], Vector2::new(1e-3 * (i as f64 * 0.77).sin(), 0.0), Vector2::new(moved, 0.0)),
                    n => (position(n), Vector2::new(0.0, -2e-3), Vector2::new(0.0, -2e-3)),
                };
                for tangent in [true, false] {
                    let mut out = ContactBuffer::default();
                    pair.evaluate(at, tangent, 1, &mut out).unwrap();
                    let mut f = Vector2::zeros();
                    for c in out.iter() {
                        for (k, n) in c.nodes.iter().enumerate() {
                            if matches!(n, NodeRef::Rigid { .. }) || matches!(n, NodeRef::Mesh(i) if *i > nm) {
                                f += Vector2::new(c.forces[2 * k], c.forces[2 * k + 1]);
                            }
                        }
                    }
                    resultants.push(f);
                }
                assert!(pair.trial_states().iter().filter(|s| s.status != ContactStatus::Open).count() >= 3);
            }
            // [rigid with tangent, rigid without, mesh with, mesh without]: equal to round-off.
            let reference = resultants[2];
            assert!(reference.norm() > 1.0, "{reference}");
            for r in &resultants {
                assert!((r - reference).norm() <= 1e-12 * reference.norm(), "smooth {smooth}, moved {moved}: {r} against {reference}");
            }
        }
    }

    #[test]
    fn derivatives_summed_on_one_slot_equal_the_seeded_ones_by_translation_invariance() {
        // Slave node a's derivatives (between two deformable bodies), and a whole side's summed
        // on one slot (a tool that translates), from the others' by translation invariance,
        // against the same derivatives seeded: gradient and Hessian of φ equal to round-off
        // (1e-12 of the largest entry), chord and Hermite master.
        let x = [-1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 2.0, 0.1, 0.8, -0.05, -0.3, -0.02, 1.9, -0.15, -1.4, -0.1];
        let u = [0.01, -0.02, 0.003, 0.001, -0.002, 0.004, 0.0, 0.01, 0.02, 0.01, -0.01, 0.0, 0.003, -0.002, 0.001, 0.004];
        let un = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.03, 0.0, -0.05, 0.01, -0.02, 0.0, -0.04, 0.0];
        let weights = [3.0, -2.0, 0.7, 1.3];
        for smooth_master in [false, true] {
            let t = Topology { slave_neighbours: [true, true], master_neighbours: [true, true], smooth_master, ..Default::default() };
            let all = segment_derivatives::<16, 136, false>(ALL_SMOOTH_FREE, None, &x, &u, &un, &t, weights, true).unwrap();
            let largest = all.hessian.iter().flatten().chain(all.grad.iter().flatten()).fold(0.0f64, |m, v| m.max(v.abs()));
            let but_a = segment_derivatives::<14, 105, false>(ALL_SMOOTH_BUT_A, Some(SLOT_A), &x, &u, &un, &t, weights, true).unwrap();
            let worst = |d: &SegmentDerivatives, keep: &dyn Fn(usize) -> bool| {
                let mut w = 0.0f64;
                for i in (0..MORTAR_COORDS).filter(|i| keep(*i)) {
                    for j in (0..MORTAR_COORDS).filter(|j| keep(*j)) {
                        w = w.max((d.hessian[i][j] - all.hessian[i][j]).abs());
                    }
                    for q in 0..4 {
                        w = w.max((d.grad[q][i] - all.grad[q][i]).abs());
                    }
                }
                w
            };
            let e = worst(&but_a, &|_| true);
            assert!(e <= 1e-12 * largest, "smooth {smooth_master}: slave node a summed: {e:e} of {largest:e}");
            // The slave side summed on slot a: against the seeded derivatives summed the same way
            // (the translation of the slave's four nodes together).
            let side = segment_derivatives::<8, 36, false>(SMOOTH_MASTER_FREE, Some(SLOT_A), &x, &u, &un, &t, weights, true).unwrap();
            let slave_sum = |v: &dyn Fn(usize) -> f64, c: usize| (0..4).map(|n| v(2 * n + c)).sum::<f64>();
            for c in 0..2 {
                for f in SMOOTH_MASTER_FREE {
                    let expected = slave_sum(&|i| all.hessian[i][f], c);
                    assert!((side.hessian[2 * SLOT_A + c][f] - expected).abs() <= 1e-12 * largest, "smooth {smooth_master}: slave side against master coordinate {f}");
                }
                for e2 in 0..2 {
                    let expected: f64 = (0..4).map(|n| slave_sum(&|k| all.hessian[2 * n + c][k], e2)).sum();
                    assert!((side.hessian[2 * SLOT_A + c][2 * SLOT_A + e2] - expected).abs() <= 1e-12 * largest, "smooth {smooth_master}: slave side with itself");
                }
                for q in 0..4 {
                    assert!((side.grad[q][2 * SLOT_A + c] - slave_sum(&|i| all.grad[q][i], c)).abs() <= 1e-12 * largest);
                }
            }
            assert!(worst(&side, &|i| i >= 8) <= 1e-12 * largest);
        }
    }

    #[test]
    fn friction_force_is_exact_on_matching_meshes_after_a_long_slip_increment() {
        // Slave and master nodes at the same x (equal meshes, as a block on a surface of the
        // same element size after an integer slide): each master node projects exactly onto a
        // slave node. The tangential force on the slave must be Σ A_j·t_T,j·τ_j (1e-12
        // relative), whatever the slip increment; an overlap bound taken on one side of the tie
        // only would add t_T·Δs terms (measured without the tie rule: +12.5 against −6.0 N/mm).
        let n = 6;
        let xs: Vec<Vector2<f64>> = (0..=n).map(|i| Vector2::new(i as f64, 0.0)).chain((0..=n).map(|i| Vector2::new((n - i) as f64, 0.0))).collect();
        let slaves = (0..=n).map(|i| SlaveNode { node: NodeRef::Mesh(i), area: if i == 0 || i == n { 0.5 } else { 1.0 } }).collect();
        let master = MasterSurface::new((0..n).map(|i| [NodeRef::Mesh(n + 1 + i), NodeRef::Mesh(n + 2 + i)]).collect());
        let params = ContactParameters { penalty_normal: 1e6, penalty_tangential: 1e4, friction: FrictionLaw { mu0: 0.1, ..Default::default() }, search_radius: 0.5, discretization: ContactDiscretization::Mortar, ..Default::default() };
        let mut pair = ContactPair::new("matching", slaves, master, params, |m| match m {
            NodeRef::Mesh(i) => xs[i],
            NodeRef::Rigid { .. } => unreachable!(),
        })
        .unwrap()
        .with_slave_surface(&(0..n).map(|i| [NodeRef::Mesh(i), NodeRef::Mesh(i + 1)]).collect::<Vec<_>>())
        .unwrap();
        // The slave is pressed 1e-5 mm into the master and has slid 3.7 mm in +x this increment.
        let at = |m: NodeRef| match m {
            NodeRef::Mesh(i) if i <= n => (xs[i], Vector2::new(0.0, -1e-5), Vector2::new(-3.7, -1e-5)),
            NodeRef::Mesh(i) => (xs[i], Vector2::zeros(), Vector2::zeros()),
            NodeRef::Rigid { .. } => unreachable!(),
        };
        let mut out = ContactBuffer::default();
        pair.evaluate(at, false, 1, &mut out).unwrap();
        let mut fx = 0.0;
        for c in out.iter() {
            for k in 0..c.coordinates() {
                if k % 2 == 0 && c.dof(k).is_some_and(|d| d / 2 <= n) {
                    fx += c.forces[k];
                }
            }
        }
        let expected: f64 = pair.trial_states().iter().zip(&pair.slaves).map(|(s, sl)| -sl.area * s.t_t * s.direction[0]).sum();
        assert!(pair.trial_states().iter().all(|s| s.status == ContactStatus::Slip));
        assert!((fx - expected).abs() <= 1e-12 * expected.abs(), "{fx} vs {expected}");
    }

    /// Distance between two segments in the plane (zero where they cross).
    fn chord_distance(p: (Vector2<f64>, Vector2<f64>), q: (Vector2<f64>, Vector2<f64>)) -> f64 {
        let to_segment = |x: Vector2<f64>, (a, b): (Vector2<f64>, Vector2<f64>)| {
            let t = b - a;
            (x - (a + t * ((x - a).dot(&t) / t.norm_squared()).clamp(0.0, 1.0))).norm()
        };
        let side = |x: Vector2<f64>, (a, b): (Vector2<f64>, Vector2<f64>)| (b - a).perp(&(x - a)).signum();
        if side(p.0, q) != side(p.1, q) && side(q.0, p) != side(q.1, p) {
            return 0.0;
        }
        [to_segment(p.0, q), to_segment(p.1, q), to_segment(q.0, p), to_segment(q.1, p)].into_iter().fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn pass_one_sums_the_gaps_of_every_master_segment_within_the_search_radius() {
        // A rigid die's quarter circle of radius 5 mm (40 slave segments with the exact
        // normals: Hermite slave) under a sheet wrapped on it 1 µm into it, with straight legs
        // of 3 mm on both sides (smoothed master, 26 segments): the weighted gaps that pass 1
        // sums from the grid's candidates, less those its box test drops, against every
        // master segment within the search radius of the slave segment (chord to chord) tried
        // with the same radius test, equal bit for bit (same order of summation). A segment the
        // box test dropped wrongly would take its gap out of its nodes' sums. (Without the
        // distance, one master segment 5 mm away, the left leg's last, "overlaps" slave
        // segment 2 through its Hermite curve extrapolated far beyond its ends, with a mean
        // gap of 0.45 mm: the grid and the box test keep such a segment out.)
        let (r, ns, nm) = (5.0, 40, 20);
        let die: Vec<Vector2<f64>> = (0..=ns).map(|k| {
            let t = std::f64::consts::FRAC_PI_2 * k as f64 / ns as f64;
            Vector2::new(r * t.cos(), r * t.sin())
        }).collect();
        let normals: Vec<[f64; 2]> = die.iter().map(|p| [p.x / r, p.y / r]).collect();
        // Master walked clockwise (body outside): the left leg, the arc from π/2 down to 0, the
        // lower leg.
        let rs = r - 1e-3;
        let mut sheet: Vec<Vector2<f64>> = (0..3).map(|k| Vector2::new(-3.0 + k as f64, rs)).collect();
        sheet.extend((0..=nm).map(|k| {
            let t = std::f64::consts::FRAC_PI_2 * (1.0 - k as f64 / nm as f64);
            Vector2::new(rs * t.cos(), rs * t.sin())
        }));
        sheet.extend((1..=3).map(|k| Vector2::new(rs, -(k as f64))));
        let slaves = (0..=ns).map(|k| SlaveNode { node: NodeRef::Rigid { tool: 0, node: k }, area: 0.1 }).collect();
        let master = MasterSurface::new((0..sheet.len() - 1).map(|i| [NodeRef::Mesh(i), NodeRef::Mesh(i + 1)]).collect());
        let params = ContactParameters { penalty_normal: 1e6, search_radius: 0.5, discretization: ContactDiscretization::Mortar, master_smoothing: true, ..Default::default() };
        let position = |n: NodeRef| match n {
            NodeRef::Mesh(i) => sheet[i],
            NodeRef::Rigid { node, .. } => die[node],
        };
        let edges: Vec<[NodeRef; 2]> = (0..ns).map(|k| [NodeRef::Rigid { tool: 0, node: k }, NodeRef::Rigid { tool: 0, node: k + 1 }]).collect();
        let mut pair = ContactPair::new("die", slaves, master, params, position).unwrap().with_slave_surface(&edges).unwrap().with_exact_slave_normals(normals).unwrap();
        let at = |n: NodeRef| (position(n), Vector2::zeros(), Vector2::zeros());
        pair.evaluate(at, false, 1, &mut ContactBuffer::default()).unwrap();
        let mut gap = vec![0.0; ns + 1];
        let mut overlapping = 0;
        for k in 0..ns {
            let [a, b] = pair.slave_segments[k];
            for m in 0..pair.master.segments.len() {
                let (p, q) = ((position(pair.slaves[a].node), position(pair.slaves[b].node)), (pair.ends[m][0], pair.ends[m][1]));
                if chord_distance(p, q) > pair.params.search_radius {
                    continue;
                }
                let (nodes, topology) = pair.segment_nodes(k, m);
                let [x, u, un] = gather_coordinates(&at, &nodes);
                let Some(seg) = mortar_segment::<f64>(&x, &u, &un, &topology) else { continue };
                let length = seg.overlap[0] + seg.overlap[1];
                if length > 0.0 && ((seg.gap[0] + seg.gap[1]) / length).abs() > pair.params.search_radius {
                    continue;
                }
                overlapping += 1;
                gap[a] += seg.gap[0];
                gap[b] += seg.gap[1];
            }
        }
        let tried = ns * pair.master.segments.len();
        let candidates = pair.mortar_counts().candidates;
        println!("{overlapping} overlapping mortar segments; pass 1 integrated {candidates} of the {tried} pairs");
        assert!(overlapping > ns && candidates < tried / 3, "{overlapping} overlapping, {candidates} candidates of {tried}");
        assert_eq!(pair.mortar.gap, gap);
        assert!(gap.iter().all(|g| *g < 0.0), "every die node is covered and pressed: {gap:?}");
    }
}
