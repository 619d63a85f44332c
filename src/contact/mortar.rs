//! Segment-to-segment (mortar) contact kinematics in 2D, after Yang, Laursen & Meng (2005) and
//! Popp et al. (2009): the contact integrals are taken over the slave surface against the master
//! surface projected onto it, and condensed onto the slave nodes.
//!
//! One mortar segment is the overlap of a slave segment a -> b (slave body on its left) with one
//! master segment c -> d (master body on its left). On the slave segment
//!   x_s(ξ) = (1 − ξ)·x_a + ξ·x_b,  ñ(ξ) = (1 − ξ)·n_a + ξ·n_b,  ν = ñ/|ñ|,
//! with n_a, n_b the averaged outward nodal normals of the slave surface (continuous over the
//! slave nodes). The master nodes are projected onto the slave segment along ñ (ξ_c, ξ_d); the
//! overlap is [max(0, min ξ), min(1, max ξ)]. At each Gauss point of the overlap the ray
//! x_s(ξ) + λ·ν meets the master segment at x_m(η), and
//!   gap            g  = (x_m(η) − x_s(ξ))·ν           (< 0: penetration)
//!   relative slip  Δ  = (Δx_s(ξ) − Δx_m(η))·τ_j,      Δx = x − x_committed, τ_j = (−n_j,y, n_j,x)
//! so the segment adds, for its slave nodes j = a, b,
//!   weighted gap   g̃_j += ∫ N_j·g dΓ,     weighted slip  s̃_j += ∫ N_j·Δ dΓ.
//! The slip is the relative displacement of the material points that face each other now: it
//! needs no path over master segments and is the same whichever segment a node faces.
//!
//! For a rigid tool's profile with known normals (`Topology::slave_normals`) the slave segment
//! is instead the cubic Hermite curve through a and b with the tangents of those normals, and
//! ñ interpolates them: a die's arc then is the arc, not chords that sag h²/8R below it.
//!
//! Optionally (`Topology::smooth_master`) the master segment is the cubic Hermite curve
//! x_m(η) = h00·x_c + h10·L·T_c + h01·x_d + h11·L·T_d through its nodes, T the unit tangents of the
//! averaged nodal normals, L the chord: a faceted sheet wrapped on a die corner then presents a
//! surface within O(h⁴/R³) of the arc instead of chords that sag by h²/8R (6 µm for h = 0.49 mm,
//! R = 5 mm, against a penalty penetration of 0.02 µm at 20 MPa). Displacements along the
//! master stay linear in η (those of the finite elements).
//!
//! The function is written once for any `Scalar`: with second-order dual numbers over the free
//! coordinates it gives the value, gradient and Hessian of the integrals, which make the exact
//! tangent of the nodal penalty forces (see `mortar_pair`). The projections are solved by
//! Newton on plain values; their derivatives in `T` then follow from the implicit function
//! theorem (`implicit_root`).

use super::surface::FREE_END_EXTENSION;
use super::plane::{average, cross, outward, re};
use crate::dual::Scalar;

/// Coordinates of one mortar segment: slave nodes [previous, a, b, next], master nodes [c, d]
/// and the master's neighbours [before c, after d] (x and y of each).
pub const MORTAR_COORDS: usize = 16;
/// Node slots within the mortar segment's coordinates.
pub const SLOT_PREV: usize = 0;
pub const SLOT_A: usize = 1;
pub const SLOT_B: usize = 2;
pub const SLOT_NEXT: usize = 3;
pub const SLOT_C: usize = 4;
pub const SLOT_D: usize = 5;
pub const SLOT_C_PREV: usize = 6;
pub const SLOT_D_NEXT: usize = 7;

/// Which neighbours of a mortar segment exist, and how the master is represented.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Topology {
    /// The slave nodes before a and after b.
    pub slave_neighbours: [bool; 2],
    /// c starts, d ends an open master chain.
    pub free_ends: [bool; 2],
    /// The master nodes before c and after d.
    pub master_neighbours: [bool; 2],
    /// The master segment is a cubic Hermite curve through c and d with the tangents of the
    /// averaged nodal normals (C¹ over the master's nodes), not the chord.
    pub smooth_master: bool,
    /// The exact unit outward normals of the slave surface at a and b (a rigid tool's profile
    /// that translates only): they replace the averaged nodal normals, and the slave segment
    /// becomes the cubic Hermite curve through a and b with their tangents, so that a tool's
    /// arc is not a chain of chords that sag h²/8R below it.
    pub slave_normals: Option<[[f64; 2]; 2]>,
}

/// Three-point Gauss–Legendre rule on [0, 1]: exact for the polynomial part of N_j·g of degree
/// up to 5 (the gap is linear along a straight pair, the normal field adds a smooth rational
/// factor).
const GAUSS: [(f64, f64); 3] = [(0.112_701_665_379_258_3, 5.0 / 18.0), (0.5, 8.0 / 18.0), (0.887_298_334_620_741_7, 5.0 / 18.0)];

/// Integrals of one mortar segment for slave nodes [a, b].
#[derive(Clone, Copy, Debug)]
pub struct MortarIntegrals<T> {
    /// ∫ N_j·g dΓ [mm²].
    pub gap: [T; 2],
    /// ∫ N_j·Δ dΓ [mm²].
    pub slip: [T; 2],
    /// ∫ N_j dΓ over the overlap [mm] (real part).
    pub overlap: [f64; 2],
    /// Unit slave nodal tangents τ_a, τ_b (real part): friction acts on the master along them.
    pub tangent: [[f64; 2]; 2],
}

#[inline(always)]
fn pick<T: Scalar>(take_first: bool, a: T, b: T) -> T {
    if take_first {
        a
    } else {
        b
    }
}

/// f(ξ) = (x − x_a − ξ·t) × (n_a + ξ·(n_b − n_a)) and its first and second derivatives in ξ:
/// zero where the ray of the slave normal field through x_s(ξ) passes through x.
#[inline(always)]
fn slave_ray<T: Scalar>(xi: T, x: (T, T), pa: (T, T), t: (T, T), na: (T, T), nb: (T, T)) -> (T, T, T) {
    let m = (nb.0 - na.0, nb.1 - na.1);
    let d = (x.0 - pa.0 - t.0 * xi, x.1 - pa.1 - t.1 * xi);
    let n = (na.0 + m.0 * xi, na.1 + m.1 * xi);
    (cross(d, n), cross((-t.0, -t.1), n) + cross(d, m), cross((-t.0, -t.1), m) * 2.0)
}

/// Newton on plain values from `start` for a root of `f` (residual, derivative); `None` if it
/// does not converge in 30 iterations. (An iterate returned unconverged can land anywhere: on a
/// worn BUT die it put sheet segments 1 to 3 mm away onto a die segment, with penetrations of
/// 0.16 mm.)
fn newton(start: f64, f: impl Fn(f64) -> (f64, f64)) -> Option<f64> {
    let mut xi = start;
    for _ in 0..30 {
        let (v, d) = f(xi);
        let step = v / d;
        xi -= step;
        if !xi.is_finite() {
            return None;
        }
        if step.abs() <= 1e-15 * (1.0 + xi.abs()) {
            return Some(xi);
        }
    }
    None
}

/// The root r(p) of F(r, p) = 0 with its first and second derivatives, from the plain root r*
/// and F, F_r (carrying their derivatives in p, taken at the constant r*) and F_rr there:
/// with δ = −F/F_r, r = r* + δ − F_rr/(2·F_r)·δ² is exact to second order (implicit function
/// theorem: δ holds −F_p/F_r and all of r_pp but the F_rr term, which δ² supplies). Costs a
/// division and a square instead of two Newton steps through the whole residual.
#[inline(always)]
fn implicit_root<T: Scalar>(root: f64, f: T, df: T, d2f: f64) -> T {
    let delta = -(f / df);
    delta - delta * delta * (d2f / (2.0 * df.re())) + root
}

/// ξ where the ray of the slave normal field through x_s(ξ) passes through `x` (a quadratic).
fn project_on_slave<T: Scalar>(x: (T, T), pa: (T, T), t: (T, T), na: (T, T), nb: (T, T)) -> Option<T> {
    let (xr, par, tr, nar, nbr) = (re(x), re(pa), re(t), re(na), re(nb));
    let start = ((xr.0 - par.0) * tr.0 + (xr.1 - par.1) * tr.1) / (tr.0 * tr.0 + tr.1 * tr.1);
    let root = newton(start, |xi| {
        let (f, df, _) = slave_ray(xi, xr, par, tr, nar, nbr);
        (f, df)
    })?;
    let (f, df, d2f) = slave_ray(T::from(root), x, pa, t, na, nb);
    Some(implicit_root(root, f, df, d2f.re())).filter(|r| r.re().is_finite())
}

/// A smooth slave segment: the cubic Hermite curve x_s(ξ) = c0 + c1·ξ + c2·ξ² + c3·ξ³ through
/// a (ξ = 0) and b (ξ = 1) with end tangents ta, tb (each scaled by the chord length).
#[derive(Clone, Copy)]
struct SlaveCubic<T> {
    c: [(T, T); 4],
}

impl<T: Scalar> SlaveCubic<T> {
    fn new(pa: (T, T), pb: (T, T), ta: (T, T), tb: (T, T)) -> Self {
        let (d0, d1) = (pb.0 - pa.0, pb.1 - pa.1);
        let c2 = (d0 * 3.0 - ta.0 * 2.0 - tb.0, d1 * 3.0 - ta.1 * 2.0 - tb.1);
        let c3 = (ta.0 + tb.0 - d0 * 2.0, ta.1 + tb.1 - d1 * 2.0);
        SlaveCubic { c: [pa, ta, c2, c3] }
    }

    fn re(&self) -> SlaveCubic<f64> {
        SlaveCubic { c: self.c.map(re) }
    }

    /// x_s(ξ), dx_s/dξ and d²x_s/dξ² (Horner).
    #[inline(always)]
    fn at<X: Scalar>(&self, xi: X) -> [(X, X); 3]
    where
        T: Into<X>,
    {
        let [c0, c1, c2, c3] = self.c.map(|(x, y)| -> (X, X) { (x.into(), y.into()) });
        let p = (c0.0 + xi * (c1.0 + xi * (c2.0 + xi * c3.0)), c0.1 + xi * (c1.1 + xi * (c2.1 + xi * c3.1)));
        let d = (c1.0 + xi * (c2.0 * 2.0 + xi * (c3.0 * 3.0)), c1.1 + xi * (c2.1 * 2.0 + xi * (c3.1 * 3.0)));
        let dd = (c2.0 * 2.0 + xi * (c3.0 * 6.0), c2.1 * 2.0 + xi * (c3.1 * 6.0));
        [p, d, dd]
    }
}

/// ξ where the ray of the slave normal field through the smooth slave's x_s(ξ) passes through
/// `x`: f(ξ) = (x − x_s(ξ)) × ñ(ξ) = 0, by Newton on plain values from the chord's projection,
/// then its derivatives by the implicit function theorem.
fn project_on_smooth_slave<T: Scalar>(x: (T, T), slave: &SlaveCubic<T>, start: f64, na: (T, T), nb: (T, T)) -> Option<T> {
    let (plain, xr, nar, nbr) = (slave.re(), re(x), re(na), re(nb));
    let m = (nbr.0 - nar.0, nbr.1 - nar.1);
    let ray = |xi: f64| {
        let [p, d, dd] = plain.at(xi);
        let n = (nar.0 + m.0 * xi, nar.1 + m.1 * xi);
        let r = (xr.0 - p.0, xr.1 - p.1);
        (cross(r, n), cross((-d.0, -d.1), n) + cross(r, m), cross((-dd.0, -dd.1), n) + cross((-d.0, -d.1), m) * 2.0)
    };
    let root = newton(start, |xi| {
        let (f, df, _) = ray(xi);
        (f, df)
    })?;
    let d2f = ray(root).2;
    let [p, d, _] = slave.at(T::from(root));
    let mt = (nb.0 - na.0, nb.1 - na.1);
    let n = (na.0 + mt.0 * root, na.1 + mt.1 * root);
    let r = (x.0 - p.0, x.1 - p.1);
    let (f, df) = (cross(r, n), cross((-d.0, -d.1), n) + cross(r, mt));
    Some(implicit_root(root, f, df, d2f)).filter(|r| r.re().is_finite())
}

/// ν(ξ) = n/|n| of the normal field n(ξ) = n_a + ξ·(n_b − n_a) and its first and second
/// derivatives in ξ: with m = n_b − n_a, l = |n|, l' = ν·m, ν' = (m − ν·l')/l and
/// ν'' = −(2ν'·l' + ν·(ν'·m))/l.
#[inline(always)]
fn unit_normal_field(na: (f64, f64), nb: (f64, f64), xi: f64) -> [(f64, f64); 3] {
    let m = (nb.0 - na.0, nb.1 - na.1);
    let n = (na.0 + m.0 * xi, na.1 + m.1 * xi);
    let l = (n.0 * n.0 + n.1 * n.1).sqrt();
    let nu = (n.0 / l, n.1 / l);
    let dl = nu.0 * m.0 + nu.1 * m.1;
    let dnu = ((m.0 - nu.0 * dl) / l, (m.1 - nu.1 * dl) / l);
    let d2l = dnu.0 * m.0 + dnu.1 * m.1;
    let d2nu = (-(2.0 * dnu.0 * dl + nu.0 * d2l) / l, -(2.0 * dnu.1 * dl + nu.1 * d2l) / l);
    [nu, dnu, d2nu]
}

/// The master segment: the chord from c by tm, or the cubic Hermite curve through c and d with
/// end tangents tc, td (each scaled by the chord length).
#[derive(Clone, Copy)]
struct MasterCurve<T> {
    pc: (T, T),
    pd: (T, T),
    tm: (T, T),
    tc: (T, T),
    td: (T, T),
    smooth: bool,
}

impl<T: Scalar> MasterCurve<T> {
    #[inline(always)]
    fn re(&self) -> MasterCurve<f64> {
        MasterCurve { pc: re(self.pc), pd: re(self.pd), tm: re(self.tm), tc: re(self.tc), td: re(self.td), smooth: self.smooth }
    }

    /// The cubic's x_m (`derivative` 0), dx_m/dη (1) or d²x_m/dη² (2) at a plain η.
    #[inline(always)]
    fn hermite(&self, eta: f64, derivative: usize) -> (T, T) {
        let [h00, h10, h01, h11] = super::hermite_basis(eta, derivative);
        let (pc, pd, tc, td) = (&self.pc, &self.pd, &self.tc, &self.td);
        (pc.0 * h00 + tc.0 * h10 + pd.0 * h01 + td.0 * h11, pc.1 * h00 + tc.1 * h10 + pd.1 * h01 + td.1 * h11)
    }

    /// η where the ray x_s + λ·ν meets the master, and x_m(η): exact for the chord; for the
    /// cubic, Newton on plain values from the chord's η, then the derivatives of the root
    /// (`implicit_root`) and x_m(η* + δ) = x_m + x_m'·δ + x_m''·δ²/2, exact to second order.
    #[inline(always)]
    fn meet(&self, xs: (T, T), nu: (T, T)) -> Option<(T, (T, T))> {
        let chord = cross((xs.0 - self.pc.0, xs.1 - self.pc.1), nu) / cross(self.tm, nu);
        if !chord.re().is_finite() {
            return None;
        }
        if !self.smooth {
            return Some((chord, (self.pc.0 + self.tm.0 * chord, self.pc.1 + self.tm.1 * chord)));
        }
        let (plain, xsr, nur) = (self.re(), re(xs), re(nu));
        let root = newton(chord.re(), |e| {
            let (x, dx) = (plain.hermite(e, 0), plain.hermite(e, 1));
            (cross((x.0 - xsr.0, x.1 - xsr.1), nur), cross(dx, nur))
        })?;
        let (x, dx) = (self.hermite(root, 0), self.hermite(root, 1));
        // δ = η − η* vanishes at the plain root (to its round-off), so x_m'' multiplies δ², whose
        // value and gradient vanish there too: only x_m''s value enters to second order.
        let ddx = plain.hermite(root, 2);
        let d2f = cross(ddx, nur);
        let eta = implicit_root(root, cross((x.0 - xs.0, x.1 - xs.1), nu), cross(dx, nu), d2f);
        if !eta.re().is_finite() {
            return None;
        }
        let delta = eta - root;
        let half_sq = delta * delta * 0.5;
        Some((eta, (x.0 + dx.0 * delta + half_sq * ddx.0, x.1 + dx.1 * delta + half_sq * ddx.1)))
    }
}

/// The mortar segment of slave a -> b and master c -> d for reference coordinates `x_ref`,
/// displacements `u` and committed displacements `u_n` (slot order, see `SLOT_*`; absent
/// neighbours, see `Topology`, are ignored). `None` when the segments do not face each other or
/// do not overlap.
///
/// At a free end the master is extended by `FREE_END_EXTENSION` of its length, as node to segment
/// does: a slave node that overhangs the end by round-off or Poisson expansion stays inside
/// the overlap. A clip that moves within a slave segment would make the slip integral's
/// derivative carry t_T·Δs of the whole increment through the moving bound.
///
/// Positions are formed relative to node a's reference position, (X_i − X_a) + u_i, so that the
/// gaps carry the round-off of the local distances rather than of absolute coordinates.
// Inlined so that `simd::vectorized` compiles it for AVX2 (its helpers are left to the
// compiler: forcing them inline too was slower).
#[inline(always)]
pub fn mortar_segment<T: Scalar>(x_ref: &[f64; MORTAR_COORDS], u: &[T; MORTAR_COORDS], u_n: &[f64; MORTAR_COORDS], topology: &Topology) -> Option<MortarIntegrals<T>> {
    mortar_segment_on::<T, false>(x_ref, u, u_n, topology)
}

/// `mortar_segment_on` with `FIXED_SLAVE`: the kernel the BUT die runs (public for the benchmark).
#[inline(always)]
pub fn mortar_segment_fixed_slave<T: Scalar>(x_ref: &[f64; MORTAR_COORDS], u: &[T; MORTAR_COORDS], u_n: &[f64; MORTAR_COORDS], topology: &Topology) -> Option<MortarIntegrals<T>> {
    mortar_segment_on::<T, true>(x_ref, u, u_n, topology)
}

/// `mortar_segment`, or with `FIXED_SLAVE` its version for a slave with exact normals
/// (`Topology::slave_normals`) whose coordinates carry no derivatives (a rigid tool's profile,
/// seeded on the master only; a translating tool's derivatives follow from the master's,
/// `mortar_pair`). The shape of that slave's cubic past x_a and its normal field are fixed, so
/// x_s − x_a and ν are functions of ξ alone: one operation on ξ each, instead of the cubic's
/// and the normalization's arithmetic on the derivatives. (A const parameter, so that each
/// kernel's copy has only its own path and stays as large as before.)
#[inline(always)]
pub(crate) fn mortar_segment_on<T: Scalar, const FIXED_SLAVE: bool>(x_ref: &[f64; MORTAR_COORDS], u: &[T; MORTAR_COORDS], u_n: &[f64; MORTAR_COORDS], topology: &Topology) -> Option<MortarIntegrals<T>> {
    let Topology { slave_neighbours: neighbours, free_ends, master_neighbours, smooth_master, slave_normals } = *topology;
    let p = |i: usize| (u[2 * i] + (x_ref[2 * i] - x_ref[2 * SLOT_A]), u[2 * i + 1] + (x_ref[2 * i + 1] - x_ref[2 * SLOT_A + 1]));
    let du = |i: usize| (u[2 * i] - u_n[2 * i], u[2 * i + 1] - u_n[2 * i + 1]);
    let (pa, pb, pc, pd) = (p(SLOT_A), p(SLOT_B), p(SLOT_C), p(SLOT_D));
    let ts = (pb.0 - pa.0, pb.1 - pa.1);
    let tm = (pd.0 - pc.0, pd.1 - pc.1);
    let ns = outward(ts);
    let nm = outward(tm);
    // Only surfaces that face each other touch (this also keeps the far side of a thin sheet out).
    if ns.0.re() * nm.0.re() + ns.1.re() * nm.1.re() >= 0.0 {
        return None;
    }
    // Averaged nodal normal of the segment from `from` to `to` and this segment's normal `own`
    // (that alone without a neighbour).
    let nodal = |exists: bool, from: usize, to: usize, own: (T, T)| {
        if !exists {
            return own;
        }
        let (a, b) = (p(from), p(to));
        average(outward((b.0 - a.0, b.1 - a.1)), own)
    };
    let constant = |n: [f64; 2]| (T::from(n[0]), T::from(n[1]));
    let (na, nb) = match slave_normals {
        Some([a, b]) => (constant(a), constant(b)),
        None => (nodal(neighbours[0], SLOT_PREV, SLOT_A, ns), nodal(neighbours[1], SLOT_B, SLOT_NEXT, ns)),
    };
    let ls = (ts.0 * ts.0 + ts.1 * ts.1).sqrt();
    let tangent_at = |n: (T, T), l: T| (-n.1 * l, n.0 * l);
    let slave_curve = slave_normals.map(|_| SlaveCubic::new(pa, pb, tangent_at(na, ls), tangent_at(nb, ls)));
    // A master node's projection must be computed the same way from both segments it ends
    // (bit for bit), so only free ends are moved.
    let end_c = if free_ends[0] { (pc.0 - tm.0 * FREE_END_EXTENSION, pc.1 - tm.1 * FREE_END_EXTENSION) } else { pc };
    let end_d = if free_ends[1] { (pd.0 + tm.0 * FREE_END_EXTENSION, pd.1 + tm.1 * FREE_END_EXTENSION) } else { pd };
    let project = |x: (T, T)| match &slave_curve {
        None => project_on_slave(x, pa, ts, na, nb),
        Some(curve) => {
            let chord = project_on_slave(re(x), re(pa), re(ts), re(na), re(nb))?;
            // More than a segment beyond the slave segment, the point only says on which side
            // the overlap is clipped: the chord's value does (the curve's root differs from it
            // by the sag over the length), and the curve's quartic ray equation, far from its
            // root, need not be solved.
            if !(-1.0..=2.0).contains(&chord) {
                return Some(T::from(chord));
            }
            project_on_smooth_slave(x, curve, chord, na, nb)
        }
    };
    let xi_c = project(end_c)?;
    let xi_d = project(end_d)?;
    let c_first = xi_c.re() <= xi_d.re();
    let (lo_m, hi_m) = (pick(c_first, xi_c, xi_d), pick(c_first, xi_d, xi_c));
    // Ties go to the master projection, in both clips: a master node that projects exactly
    // onto a slave node (equal meshes) then bounds both of its segments' overlaps alike.
    let lo = pick(lo_m.re() >= 0.0, lo_m, T::from(0.0));
    let hi = pick(hi_m.re() <= 1.0, hi_m, T::from(1.0));
    // An overlap of zero length is kept when its bounds move: where a master node projects onto
    // a slave node, the integrals' boundary terms of the two master segments cancel only if both
    // are there.
    if hi.re() < lo.re() {
        return None;
    }
    // The master curve: x_m(η) and dx_m/dη (the chord, or the Hermite cubic).
    let lm = (tm.0 * tm.0 + tm.1 * tm.1).sqrt();
    let tangent_of = |n: (T, T)| tangent_at(n, lm);
    let (tc, td) = if smooth_master {
        let nc = nodal(master_neighbours[0], SLOT_C_PREV, SLOT_C, nm);
        let nd = nodal(master_neighbours[1], SLOT_D, SLOT_D_NEXT, nm);
        (tangent_of(nc), tangent_of(nd))
    } else {
        (tm, tm)
    };
    let curve = MasterCurve { pc, pd, tm, tc, td, smooth: smooth_master };
    let tau = [(-na.1, na.0), (-nb.1, nb.0)];
    let zero = T::from(0.0);
    let mut out = MortarIntegrals { gap: [zero; 2], slip: [zero; 2], overlap: [0.0; 2], tangent: [[-na.1.re(), na.0.re()], [-nb.1.re(), nb.0.re()]] };
    let (dua, dub, duc, dud) = (du(SLOT_A), du(SLOT_B), du(SLOT_C), du(SLOT_D));
    // `mortar_segment_fixed_slave`: the shape of the slave's cubic past x_a.
    let rigid_shape = slave_curve.as_ref().filter(|_| FIXED_SLAVE && [pa.0, pa.1, pb.0, pb.1].iter().all(|v| v.is_constant())).map(|curve| {
        let [_, c1, c2, c3] = curve.re().c;
        SlaveCubic { c: [(0.0, 0.0), c1, c2, c3] }
    });
    for (zeta, w) in GAUSS {
        let xi = lo + (hi - lo) * zeta;
        let wk = (hi - lo) * ls * w;
        let (xs, nu) = match &rigid_shape {
            None => {
                let nt = (na.0 + (nb.0 - na.0) * xi, na.1 + (nb.1 - na.1) * xi);
                let nl = (nt.0 * nt.0 + nt.1 * nt.1).sqrt();
                let xs = match &slave_curve {
                    None => (pa.0 + ts.0 * xi, pa.1 + ts.1 * xi),
                    Some(curve) => curve.at(xi)[0],
                };
                (xs, (nt.0 / nl, nt.1 / nl))
            }
            Some(shape) => {
                let [p, d, dd] = shape.at(xi.re());
                let [n, dn, ddn] = unit_normal_field(re(na), re(nb), xi.re());
                ((pa.0 + xi.compose(p.0, d.0, dd.0), pa.1 + xi.compose(p.1, d.1, dd.1)), (xi.compose(n.0, dn.0, ddn.0), xi.compose(n.1, dn.1, ddn.1)))
            }
        };
        let (eta, xm) = curve.meet(xs, nu)?;
        let g = (xm.0 - xs.0) * nu.0 + (xm.1 - xs.1) * nu.1;
        let one = T::from(1.0);
        let dus = (dua.0 * (one - xi) + dub.0 * xi, dua.1 * (one - xi) + dub.1 * xi);
        let dum = (duc.0 * (one - eta) + dud.0 * eta, duc.1 * (one - eta) + dud.1 * eta);
        let rel = (dus.0 - dum.0, dus.1 - dum.1);
        let shape = [one - xi, xi];
        for j in 0..2 {
            let wn = wk * shape[j];
            out.gap[j] += wn * g;
            out.slip[j] += wn * (rel.0 * tau[j].0 + rel.1 * tau[j].1);
            out.overlap[j] += wn.re();
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dual::Dual2;

    /// Slave a -> b on y = 0 from x = 0 to x = 1 (body above, on the left), neighbours continuing
    /// the line; master c -> d a distance `gap` below, walked in −x (body below).
    fn flat(gap: f64) -> [f64; MORTAR_COORDS] {
        [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.7, -gap, -0.3, -gap, 1.7, -gap, -1.3, -gap]
    }

    #[test]
    fn flat_overlap_integrates_a_uniform_gap_exactly() {
        // Master node c projects to ξ = 0.7, d to ξ = −0.3 (before a): overlap [0, 0.7].
        // ∫ N_a g over it = g·∫_0^0.7 (1−ξ)dξ = g·0.455, ∫ N_b g = g·0.245 (exact).
        let x = flat(0.01);
        let r = mortar_segment::<f64>(&x, &[0.0; MORTAR_COORDS], &[0.0; MORTAR_COORDS], &Topology { slave_neighbours: [true, true], ..Default::default() }).unwrap();
        // Positive gap: the master lies 0.01 below, along the slave's outward normal (down).
        assert!((r.gap[0] - 0.01 * 0.455).abs() < 1e-15, "{:?}", r.gap);
        assert!((r.gap[1] - 0.01 * 0.245).abs() < 1e-15, "{:?}", r.gap);
        assert!((r.overlap[0] + r.overlap[1] - 0.7).abs() < 1e-14);
    }

    #[test]
    fn slip_is_the_weighted_relative_displacement() {
        // Master moved by +0.1 in x since the committed state, slave fixed: Δ·τ with τ = slave
        // direction (1, 0): relative slip (0 − 0.1)·1 = −0.1 at every point.
        let x = flat(0.0);
        let mut u = [0.0; MORTAR_COORDS];
        u[2 * SLOT_C] = 0.1;
        u[2 * SLOT_D] = 0.1;
        let r = mortar_segment::<f64>(&x, &u, &[0.0; MORTAR_COORDS], &Topology { slave_neighbours: [true, true], ..Default::default() }).unwrap();
        assert!((r.slip[0] / r.overlap[0] + 0.1).abs() < 1e-14 && (r.slip[1] / r.overlap[1] + 0.1).abs() < 1e-14);
    }

    #[test]
    fn unit_normal_field_derivatives_match_central_differences() {
        // ν(ξ) = n/|n| of n = n_a + ξ·(n_b − n_a) (unit end normals 20° apart, ξ past both
        // ends too): ν' and ν'' against central differences of ν and of ν', h = 1e-5, whose
        // truncation error is about h²·|ν'''| = 1e-10: agreement within 1e-8.
        let unit = |x: f64, y: f64| {
            let l = (x * x + y * y).sqrt();
            (x / l, y / l)
        };
        let (na, nb) = (unit(0.06, -1.0), unit(-0.3, -0.94));
        let h = 1e-5;
        for xi in [-0.3, 0.0, 0.4, 1.0, 1.4] {
            let [nu, d, dd] = unit_normal_field(na, nb, xi);
            let ([p, dp, _], [m, dm, _]) = (unit_normal_field(na, nb, xi + h), unit_normal_field(na, nb, xi - h));
            assert!((nu.0 * nu.0 + nu.1 * nu.1 - 1.0).abs() < 1e-15);
            for (exact, fd) in [(d.0, (p.0 - m.0) / (2.0 * h)), (d.1, (p.1 - m.1) / (2.0 * h)), (dd.0, (dp.0 - dm.0) / (2.0 * h)), (dd.1, (dp.1 - dm.1) / (2.0 * h))] {
                assert!((exact - fd).abs() < 1e-8, "ξ = {xi}: {exact:e} against {fd:e}");
            }
        }
    }

    #[test]
    fn a_fixed_slaves_kernel_gives_the_general_kernels_derivatives_and_central_differences() {
        // The BUT die's case: a rigid slave with exact normals, only the master's 8 coordinates
        // seeded. The fixed slave's kernel (x_s and ν as functions of ξ) against the general one
        // on the same seeds (the same integrals by other arithmetic: within 1e-12 of the largest
        // entry), and its Hessian against central differences of its gradient (h = 1e-6, 1e-6
        // relative, as the test below). Chord and Hermite master; two master positions, one
        // overlapping the slave segment's end.
        type D = Dual2<8, 36>;
        let unit = |x: f64, y: f64| {
            let l = (x * x + y * y).sqrt();
            [x / l, y / l]
        };
        let mut x = [-1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 2.0, 0.1, 0.8, -0.05, -0.3, -0.02, 1.9, -0.15, -1.4, -0.1];
        let un = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.03, 0.0, -0.05, 0.01, -0.02, 0.0, -0.04, 0.0];
        let (lam, mu) = ([3.0, -2.0], [0.7, 1.3]);
        let mut differing = 0;
        for shift in [0.0, 0.45] {
            for k in [8, 10, 12, 14] {
                x[k] += shift;
            }
            let u0 = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.02, 0.01, -0.01, 0.0, 0.003, -0.002, 0.001, 0.004];
            for smooth_master in [false, true] {
                let topology = Topology { slave_neighbours: [true, true], master_neighbours: [true, true], smooth_master, slave_normals: Some([unit(-0.06, -1.0), unit(0.04, -1.0)]), ..Default::default() };
                let seed = |u: [f64; MORTAR_COORDS]| -> [D; MORTAR_COORDS] { std::array::from_fn(|i| if i >= 2 * SLOT_C { D::variable(u[i], i - 2 * SLOT_C) } else { Scalar::from(u[i]) }) };
                let integrals = |u: [f64; MORTAR_COORDS], fixed: bool| {
                    let d = seed(u);
                    if fixed { mortar_segment_on::<D, true>(&x, &d, &un, &topology) } else { mortar_segment(&x, &d, &un, &topology) }.unwrap()
                };
                let weighted = |r: MortarIntegrals<D>| r.gap[0] * lam[0] + r.gap[1] * lam[1] + r.slip[0] * mu[0] + r.slip[1] * mu[1];
                let phi = |u: [f64; MORTAR_COORDS], fixed: bool| weighted(integrals(u, fixed));
                let (r, q) = (integrals(u0, true), integrals(u0, false));
                // Other arithmetic, other round-off: if no case's integrals differed in a bit, the
                // fixed slave's path would not have run.
                differing += usize::from(r.gap != q.gap || r.slip != q.slip);
                let (fixed, general) = (weighted(r), weighted(q));
                let largest = (0..8).flat_map(|i| (0..8).map(move |j| (i, j))).fold(0.0f64, |m, (i, j)| m.max(general.hessian(i, j).abs()));
                let largest_g = general.grad.iter().fold(0.0f64, |m, g| m.max(g.abs()));
                assert!((fixed.re - general.re).abs() <= 1e-12 * general.re.abs().max(1e-12));
                for i in 0..8 {
                    assert!((fixed.grad[i] - general.grad[i]).abs() <= 1e-12 * largest_g, "smooth {smooth_master}, shift {shift}: gradient {i}");
                    for j in 0..8 {
                        assert!((fixed.hessian(i, j) - general.hessian(i, j)).abs() <= 1e-12 * largest, "smooth {smooth_master}, shift {shift}: Hessian {i} {j}");
                    }
                }
                let h = 1e-6;
                let mut worst = 0.0f64;
                for k in 0..8 {
                    let (mut up, mut um) = (u0, u0);
                    up[2 * SLOT_C + k] += h;
                    um[2 * SLOT_C + k] -= h;
                    let (gp, gm) = (phi(up, true).grad, phi(um, true).grad);
                    for i in 0..8 {
                        worst = worst.max(((gp[i] - gm[i]) / (2.0 * h) - fixed.hessian(i, k)).abs());
                    }
                }
                assert!(worst < 1e-6 * largest, "smooth {smooth_master}, shift {shift}: Hessian error {worst:e} of {largest:e}");
            }
        }
        assert!(differing > 0, "the fixed slave's kernel gave the general one's bits in every case");
    }

    #[test]
    fn second_derivatives_match_central_differences_of_the_gradient() {
        // A curved slave (neighbours bent by 0.1 rad) over an inclined, bent master, chord and
        // Hermite master: the Hessian of φ = Σ λ_j·g̃_j + μ_j·s̃_j from Dual2 against central
        // differences of its Dual2 gradient, and that gradient against differences of the value,
        // h = 1e-6: agreement to 1e-6 relative to the largest entry.
        let x = [-1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 2.0, 0.1, 0.8, -0.05, -0.3, -0.02, 1.9, -0.15, -1.4, -0.1];
        let u0 = [0.01, -0.02, 0.003, 0.001, -0.002, 0.004, 0.0, 0.01, 0.02, 0.01, -0.01, 0.0, 0.003, -0.002, 0.001, 0.004];
        let un = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.03, 0.0, -0.05, 0.01, -0.02, 0.0, -0.04, 0.0];
        let (lam, mu) = ([3.0, -2.0], [0.7, 1.3]);
        // The exact slave normals (a tool's profile): tilted against the segment, so that the
        // Hermite slave is curved.
        let unit = |x: f64, y: f64| {
            let l = (x * x + y * y).sqrt();
            [x / l, y / l]
        };
        let exact = Some([unit(-0.06, -1.0), unit(0.04, -1.0)]);
        for (smooth_master, slave_normals) in [(false, None), (true, None), (false, exact), (true, exact)] {
            let topology = Topology { slave_neighbours: [true, true], master_neighbours: [true, true], smooth_master, slave_normals, ..Default::default() };
            let phi = |u: &[Dual2<MORTAR_COORDS, { MORTAR_COORDS * (MORTAR_COORDS + 1) / 2 }>; MORTAR_COORDS]| {
                let r = mortar_segment(&x, u, &un, &topology).unwrap();
                r.gap[0] * lam[0] + r.gap[1] * lam[1] + r.slip[0] * mu[0] + r.slip[1] * mu[1]
            };
            let seed = |u: [f64; MORTAR_COORDS]| std::array::from_fn(|i| Dual2::<MORTAR_COORDS, { MORTAR_COORDS * (MORTAR_COORDS + 1) / 2 }>::variable(u[i], i));
            let grad = |u: [f64; MORTAR_COORDS]| phi(&seed(u)).grad;
            let hess = phi(&seed(u0));
            let value = |u: [f64; MORTAR_COORDS]| phi(&seed(u)).re;
            let g0 = grad(u0);
            let h = 1e-6;
            let (mut worst, mut largest) = (0.0f64, 0.0f64);
            let (mut worst_g, mut largest_g) = (0.0f64, 0.0f64);
            for k in 0..MORTAR_COORDS {
                let (mut up, mut um) = (u0, u0);
                up[k] += h;
                um[k] -= h;
                let (gp, gm) = (grad(up), grad(um));
                for i in 0..MORTAR_COORDS {
                    let fd = (gp[i] - gm[i]) / (2.0 * h);
                    worst = worst.max((fd - hess.hessian(i, k)).abs());
                    largest = largest.max(hess.hessian(i, k).abs());
                }
                let fdg = (value(up) - value(um)) / (2.0 * h);
                worst_g = worst_g.max((fdg - g0[k]).abs());
                largest_g = largest_g.max(g0[k].abs());
            }
            assert!(worst < 1e-6 * largest, "smooth {smooth_master}, exact slave normals {}: Hessian error {worst:e} of {largest:e}", slave_normals.is_some());
            assert!(worst_g < 1e-6 * largest_g, "smooth {smooth_master}, exact slave normals {}: gradient error {worst_g:e} of {largest_g:e}", slave_normals.is_some());
            // The master's neighbours only matter for the smoothed curve.
            let moved = g0[2 * SLOT_C_PREV].abs() + g0[2 * SLOT_D_NEXT + 1].abs();
            assert_eq!(moved > 0.0, smooth_master);
        }
    }

    #[test]
    fn hermite_master_follows_a_circular_arc_where_chords_sag() {
        // Master nodes on a circle of radius 5 every 0.1 rad (the BUT die corner's element),
        // the slave a chord of the same circle inside it, passing through two points of it at a
        // third of the master elements: with chords the weighted gap mixes the chords' sag
        // h²/8R = 6.2 µm; with the Hermite curve it is the slave's own sag only. The mean gap is
        // compared with the closed form of a slave chord against the exact arc (within 1 % of the
        // sag), and the chord master's error must be of the sag's size.
        let r = 5.0;
        let at = |th: f64| [r * th.cos(), r * th.sin()];
        // Master walked clockwise (body inside the circle is on its right... the master body
        // is outside: the slave body inside). Slave a -> b counter-clockwise, body inside (left).
        let (ta, tb) = (0.033, 0.067);
        let (a, b) = (at(ta), at(tb));
        let (pa, pb) = (at(ta - 0.034), at(tb + 0.034));
        // Master (outside body): walked clockwise, c at 0.1 rad, d at 0.
        let (c, d, cp, dn) = (at(0.1), at(0.0), at(0.2), at(-0.1));
        let x = [pa[0], pa[1], a[0], a[1], b[0], b[1], pb[0], pb[1], c[0], c[1], d[0], d[1], cp[0], cp[1], dn[0], dn[1]];
        let zero = [0.0; MORTAR_COORDS];
        let mean_gap = |smooth_master| {
            let t = Topology { slave_neighbours: [true, true], master_neighbours: [true, true], smooth_master, ..Default::default() };
            let m = mortar_segment::<f64>(&x, &zero, &zero, &t).unwrap();
            (m.gap[0] + m.gap[1]) / (m.overlap[0] + m.overlap[1])
        };
        // The slave chord's own sag below the arc, averaged along it (parabola: 2/3 of the peak).
        let half = 0.5 * (tb - ta);
        let exact = 2.0 / 3.0 * r * (1.0 - half.cos());
        let sag = r * (1.0 - 0.05f64.cos());
        let (smooth, chord) = (mean_gap(true), mean_gap(false));
        println!("mean gap: Hermite {smooth:.4e}, chords {chord:.4e}, slave chord against the arc {exact:.4e} mm (master sag {sag:.2e})");
        assert!((smooth - exact).abs() < 1e-2 * sag, "Hermite: {smooth:e} vs {exact:e}");
        assert!((chord - exact).abs() > 0.3 * sag, "chord: {chord:e} vs {exact:e}");
    }

    #[test]
    fn hermite_slave_with_the_exact_normals_follows_the_arc_where_its_chord_sags() {
        // A rigid tool's arc of radius 5 mm (its material inside), slave nodes on it 0.1 rad
        // apart with the exact radial normals, against the sheet's Hermite master through nodes
        // on the same arc: the slave chord sags below the arc by R(1 − cos 0.05) = 6.25 µm, so
        // the mean gap between chord and arc is 2/3 of it; the Hermite slave with the exact
        // normals lies on the arc within 1 % of the sag (both cubics are O(h⁴/R³) off it).
        let r = 5.0;
        let at = |th: f64| [r * th.cos(), r * th.sin()];
        let (ta, tb) = (0.0, 0.1);
        // Slave counter-clockwise (material inside, on the left); master clockwise, shifted by a
        // third of a segment (non-matching).
        let (a, b, pa, pb) = (at(ta), at(tb), at(ta - 0.1), at(tb + 0.1));
        let (c, d, cp, dn) = (at(0.133), at(0.033), at(0.233), at(-0.067));
        let x = [pa[0], pa[1], a[0], a[1], b[0], b[1], pb[0], pb[1], c[0], c[1], d[0], d[1], cp[0], cp[1], dn[0], dn[1]];
        let zero = [0.0; MORTAR_COORDS];
        let mean_gap = |slave_normals| {
            let t = Topology { slave_neighbours: [true, true], master_neighbours: [true, true], smooth_master: true, slave_normals, ..Default::default() };
            let m = mortar_segment::<f64>(&x, &zero, &zero, &t).unwrap();
            (m.gap[0] + m.gap[1]) / (m.overlap[0] + m.overlap[1])
        };
        let sag = r * (1.0 - 0.05f64.cos());
        let (exact, chord) = (mean_gap(Some([[ta.cos(), ta.sin()], [tb.cos(), tb.sin()]])), mean_gap(None));
        println!("mean gap against the arc: Hermite slave {exact:.3e} mm, chord slave {chord:.3e} mm (sag {sag:.3e})");
        assert!(exact.abs() < 1e-2 * sag, "Hermite slave: {exact:e}");
        assert!(chord > 0.3 * sag, "chord slave: {chord:e}");
    }

    #[test]
    fn a_sheet_segment_millimetres_along_the_die_does_not_overlap_a_worn_die_segment() {
        // Taken from the BUT die after a stroke with the geometry update (mortar, 32 sheet
        // elements along the corner, four die segments each): die segment 126 (a at x = 0.123 mm,
        // just before the tangent point, its nodes moved into the die by their wear, the
        // profile's exact normals) and the sheet's segment 1.45 to 1.68 mm along the arc. The
        // sheet nodes project along the die's normal field 22 and 26 segments beyond it. An
        // unconverged Newton iterate of the Hermite slave's ray equation once put them both
        // inside [0, 1]: full overlap, a gap of −4.9e-3 mm, and 0.16 mm penetration at a die
        // node once summed over ten such segments.
        let x = [
            0.18402865785226402, -0.003590531931366539, 0.1227011213405154, -0.0017104505468934317, 0.0613562637837134, -0.0004928199354794252, -2.4650712346758657e-8, -8.03485790267008e-6,
            1.4514233862723116, -0.2152983213389552, 1.6844492669611002, -0.2922796740848961, 1.21490089951632, -0.14984373402728046, 1.9134171618254492, -0.3806023374435661,
        ];
        let topology = Topology {
            slave_neighbours: [true, true],
            master_neighbours: [true, true],
            smooth_master: true,
            slave_normals: Some([[0.024541228522912264, 0.9996988186962042], [0.012271538285719944, 0.9999247018391445]]),
            ..Default::default()
        };
        let zero = [0.0; MORTAR_COORDS];
        let r = mortar_segment::<f64>(&x, &zero, &zero, &topology);
        assert!(r.is_none_or(|r| r.overlap == [0.0; 2]), "overlap {:?}, gap {:?}", r.map(|r| r.overlap), r.map(|r| r.gap));
    }

    #[test]
    fn surfaces_that_do_not_face_each_other_do_not_touch() {
        let mut x = flat(0.01);
        // Master walked the other way: its body is above, like the slave's.
        x.swap(8, 10);
        x.swap(9, 11);
        assert!(mortar_segment::<f64>(&x, &[0.0; MORTAR_COORDS], &[0.0; MORTAR_COORDS], &Topology { slave_neighbours: [true, true], ..Default::default() }).is_none());
    }
}
