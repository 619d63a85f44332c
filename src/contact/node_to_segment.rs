//! Node-to-segment penalty contact element with a smoothed normal field: one slave node
//! against the straight master segment x1 -> x2 (master body on its left), whose neighbours
//! x0 -> x1 and x2 -> x3 define averaged normals N1, N2 at its nodes.
//!   normal field    ñ(ξ) = (1 − ξ)·N1 + ξ·N2,  n = ñ/|ñ|,  tangent e = (−n_y, n_x)
//!   projection      ξ such that x_s − x(ξ) ∥ ñ(ξ),  x(ξ) = (1 − ξ)·x1 + ξ·x2  (a quadratic)
//!   penetration     p_N = −(x_s − x(ξ))·n,  t_N = eps_N·<p_N>
//!   slip increment  Δs = l·(ξ − ξ_n) (or across segment ends), trial t_T = t_T,n + eps_T·Δs,
//!                   then the frictional update;
//!   forces          slave F_s = A·(t_N·n − t_T·e); master nodes 1, 2: −(1−ξ)·F_s, −ξ·F_s.
//! With straight neighbours (N1 = N2 = segment normal) this is the classical element. On a
//! faceted curved master the normal and the point turn continuously through a node, so a slave
//! node passing a kink (h/R = 0.1 rad on a die corner) no longer flips between two normals
//! within Newton's iterations. Without a neighbour the segment's own normal is used.
//! Optionally (`NtsParameters::hermite_master`) the master point is on the cubic Hermite curve
//!   x(ξ) = h00·x1 + h10·L·τ1 + h01·x2 + h11·L·τ2,  τ = (−N_y, N_x), L = |x2 − x1|,
//! the C¹ curve through the nodes with the averaged normals' tangents (as mortar's smoothed
//! master): a sheet wrapped on a roller of radius R then sags O(h⁴/R³) below the arc instead
//! of the chord's h²/8R (5.7 µm for h = 0.5 mm, R = 5.5 mm, against a penalty penetration of
//! 0.05 µm), so a tool node between two sheet nodes is not pressed in by the chord's sag. The
//! forces still go to x1 and x2 with the linear weights: the load's line of action moves only
//! along the normal, by the sag.
//! The element is written once for any `Real`; evaluated with dual numbers over the ten
//! coordinates it yields the exact (non-symmetric) tangent, neighbour terms included.

use super::friction::{FrictionError, FrictionLaw};
use super::plane::{average, outward, re};
use super::{hermite_basis, Real};
use crate::dual::Dual;

/// Coordinates of one element: slave, previous neighbour node x0, segment nodes x1 and x2,
/// next neighbour node x3 (x and y of each).
pub const NTS_COORDS: usize = 10;

/// Where the tangential slip of this increment is measured from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SlipOrigin {
    /// First contact: no slip in this increment.
    None,
    /// The committed contact point lies on this segment at ξ_n: Δs = l·(ξ − ξ_n).
    SameSegment { xi_n: f64 },
    /// The committed point lies `offset` mm (arc length, committed lengths) before node 1 of
    /// this segment, or after its node 2: Δs = l·ξ + offset, or l·(ξ − 1) − offset.
    BeforeNode1 { offset: f64 },
    AfterNode2 { offset: f64 },
}

/// What the element needs to know of the slave node beyond coordinates: which neighbour
/// segments exist and the committed frictional history.
#[derive(Clone, Copy, Debug)]
pub struct NtsState {
    /// Whether the segments before node 1 and after node 2 exist (x0 and x3 used).
    pub neighbours: [bool; 2],
    pub origin: SlipOrigin,
    /// Committed tangential traction and internal variable.
    pub t_t_n: f64,
    pub alpha_n: f64,
    pub was_slipping: bool,
}

#[derive(Clone, Copy, Debug)]
pub struct NtsParameters<'a> {
    pub penalty_normal: f64,
    pub penalty_tangential: f64,
    pub friction: &'a FrictionLaw,
    /// Tributary length of the slave node [mm].
    pub area: f64,
    /// The master segment as the cubic Hermite curve through x1 and x2 whose end tangents are
    /// those of the averaged nodal normals (scaled by the chord), instead of the chord.
    pub hermite_master: bool,
}

#[derive(Clone, Copy, Debug)]
pub struct NtsResult<T> {
    /// Forces acting on [slave, node 0, node 1, node 2, node 3] (x, y each) [N/mm].
    pub forces: [T; NTS_COORDS],
    pub penetration: f64,
    pub xi: f64,
    pub t_n: f64,
    pub t_t: f64,
    pub slip_increment: f64,
    pub gamma: f64,
    pub alpha: f64,
    pub slip: bool,
}

/// Kinematics only: (penetration, ξ) of point `xs` on the straight segment x1 -> x2.
pub fn project(xs: [f64; 2], x1: [f64; 2], x2: [f64; 2]) -> (f64, f64) {
    let (tx, ty) = (x2[0] - x1[0], x2[1] - x1[1]);
    let l = tx.hypot(ty);
    let (ex, ey) = (tx / l, ty / l);
    let (dx, dy) = (xs[0] - x1[0], xs[1] - x1[1]);
    (-(dx * ey - dy * ex), (dx * ex + dy * ey) / l)
}

/// The slave's offset d = x_s − x1 against the master point X(ξ) − x1 = h10·c1 + h01·t + h11·c2
/// (c1 = c2 = t: the chord) and the normal field ñ(ξ) = n1 + ξ·m.
#[derive(Clone, Copy)]
struct RayOnMaster<T> {
    d: (T, T),
    t: (T, T),
    c1: (T, T),
    c2: (T, T),
    n1: (T, T),
    m: (T, T),
}

impl<T: Real> RayOnMaster<T> {
    fn re(&self) -> RayOnMaster<f64> {
        RayOnMaster { d: re(self.d), t: re(self.t), c1: re(self.c1), c2: re(self.c2), n1: re(self.n1), m: re(self.m) }
    }

    /// X(ξ) − x1 (`derivative` 0) or dX/dξ (1).
    #[inline(always)]
    fn point(&self, xi: T, derivative: usize) -> (T, T) {
        let [_, h10, h01, h11] = hermite_basis(xi, derivative);
        let (c1, t, c2) = (self.c1, self.t, self.c2);
        (c1.0 * h10 + t.0 * h01 + c2.0 * h11, c1.1 * h10 + t.1 * h01 + c2.1 * h11)
    }

    /// f(ξ) = (d − X(ξ)) × ñ(ξ), zero where the gap vector is parallel to the normal field, and f'(ξ).
    #[inline(always)]
    fn residual(&self, xi: T) -> (T, T) {
        let ((px, py), (qx, qy)) = (self.point(xi, 0), self.point(xi, 1));
        let ((dx, dy), (n1x, n1y), (mx, my)) = (self.d, self.n1, self.m);
        let f = (dx - px) * (n1y + my * xi) - (dy - py) * (n1x + mx * xi);
        let df = -qx * (n1y + my * xi) + (dx - px) * my + qy * (n1x + mx * xi) - (dy - py) * mx;
        (f, df)
    }
}

/// The element for reference coordinates `x_ref` (slave, x0, x1, x2, x3) and displacements `u`
/// (same order); `h.neighbours` says whether x0 and x3 exist (else they are ignored). `None` when
/// the node is not in contact (p_N < 0). Differences are formed as (X_a − X_b) + (u_a − u_b):
/// with penalties of 1e11 the round-off of absolute positions (~1e-15 mm at 10 mm) would
/// otherwise be a force noise of 1e-4 N per node.
pub fn nts_element<T: Real>(x_ref: [f64; NTS_COORDS], u: [T; NTS_COORDS], h: &NtsState, p: &NtsParameters<'_>) -> Result<Option<NtsResult<T>>, FrictionError> {
    let NtsState { neighbours, origin, t_t_n, alpha_n, was_slipping } = *h;
    let diff = |a: usize, b: usize| u[a] - u[b] + (x_ref[a] - x_ref[b]);
    let (tx, ty) = (diff(6, 4), diff(7, 5));
    let l = (tx * tx + ty * ty).sqrt();
    let n_seg = outward((tx, ty));
    let n1 = if neighbours[0] { average(outward((diff(4, 2), diff(5, 3))), n_seg) } else { n_seg };
    let n2 = if neighbours[1] { average(n_seg, outward((diff(8, 6), diff(9, 7)))) } else { n_seg };
    let (dx, dy) = (diff(0, 4), diff(1, 5));
    // The master point relative to x1, X(ξ) = h10·L·τ1 + h01·(x2 − x1) + h11·L·τ2 with τ the
    // unit tangents (−n_y, n_x) of the nodal normals; with τ1 = τ2 = t/L this is ξ·t, the chord.
    let (c1, c2) = if p.hermite_master { ((-n1.1 * l, n1.0 * l), (-n2.1 * l, n2.0 * l)) } else { ((tx, ty), (tx, ty)) };
    let (mx, my) = (n2.0 - n1.0, n2.1 - n1.1);
    let ray = RayOnMaster { d: (dx, dy), t: (tx, ty), c1, c2, n1, m: (mx, my) };
    // Newton on the real parts from the straight projection, then one correction in `T` that
    // carries the exact derivative of ξ (f has a simple root, f' ≈ −l).
    let plain = ray.re();
    let mut xi_re = (dx.re() * tx.re() + dy.re() * ty.re()) / (l.re() * l.re());
    for _ in 0..30 {
        let (f, df) = plain.residual(xi_re);
        let step = f / df;
        xi_re -= step;
        if step.abs() <= 1e-15 * (1.0 + xi_re.abs()) {
            break;
        }
    }
    if !xi_re.is_finite() {
        return Ok(None);
    }
    let (f, df) = ray.residual(T::from(xi_re));
    let xi = T::from(xi_re) - f / df;
    let (nx_s, ny_s) = (n1.0 + mx * xi, n1.1 + my * xi);
    let nl = (nx_s * nx_s + ny_s * ny_s).sqrt();
    let (nx, ny) = (nx_s / nl, ny_s / nl);
    let (ex, ey) = (-ny, nx);
    let (px, py) = ray.point(xi, 0);
    let (gx, gy) = (dx - px, dy - py);
    let pen = -(gx * nx + gy * ny);
    // Touching (p_N = 0) counts as closed so that the penalty stiffness is there from the start.
    if pen.re() < 0.0 {
        return Ok(None);
    }
    let t_n = pen * p.penalty_normal;
    let ds = match origin {
        SlipOrigin::None => T::from(0.0),
        SlipOrigin::SameSegment { xi_n } => l * (xi - xi_n),
        SlipOrigin::BeforeNode1 { offset } => l * xi + offset,
        SlipOrigin::AfterNode2 { offset } => l * (xi - 1.0) - offset,
    };
    let t_trial = ds * p.penalty_tangential + t_t_n;
    // Round-off of the trial traction: eps_T times a few ulps of the coordinates.
    let magnitude = u.iter().map(|v| v.re().abs()).chain([dx.re().abs(), dy.re().abs(), l.re()]).fold(0.0f64, f64::max);
    let round_off = 16.0 * f64::EPSILON * magnitude * p.penalty_tangential;
    let fr = p.friction.update(t_trial, t_n, alpha_n, p.penalty_tangential, was_slipping, round_off)?;
    let t_t = fr.traction;
    let (fx, fy) = ((t_n * nx - t_t * ex) * p.area, (t_n * ny - t_t * ey) * p.area);
    let w1 = -(T::from(1.0) - xi);
    let w2 = -xi;
    let zero = T::from(0.0);
    Ok(Some(NtsResult {
        forces: [fx, fy, zero, zero, fx * w1, fy * w1, fx * w2, fy * w2, zero, zero],
        penetration: pen.re(),
        xi: xi.re(),
        t_n: t_n.re(),
        t_t: t_t.re(),
        slip_increment: ds.re(),
        gamma: fr.gamma,
        alpha: fr.alpha,
        slip: fr.slip,
    }))
}

/// Forces and their exact Jacobian d forces / d x (row-major), via dual numbers.
#[allow(clippy::type_complexity)]
pub fn nts_element_with_tangent(x_ref: [f64; NTS_COORDS], u: [f64; NTS_COORDS], h: &NtsState, p: &NtsParameters<'_>) -> Result<Option<(NtsResult<f64>, [[f64; NTS_COORDS]; NTS_COORDS])>, FrictionError> {
    let ud: [Dual<NTS_COORDS>; NTS_COORDS] = std::array::from_fn(|i| Dual::variable(u[i], i));
    let Some(r) = nts_element(x_ref, ud, h, p)? else { return Ok(None) };
    let mut jac = [[0.0; NTS_COORDS]; NTS_COORDS];
    for (row, f) in r.forces.iter().enumerate() {
        jac[row] = f.eps;
    }
    let forces = r.forces.map(|f| f.re);
    Ok(Some((
        NtsResult { forces, penetration: r.penetration, xi: r.xi, t_n: r.t_n, t_t: r.t_t, slip_increment: r.slip_increment, gamma: r.gamma, alpha: r.alpha, slip: r.slip },
        jac,
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(law: &FrictionLaw) -> NtsParameters<'_> {
        NtsParameters { penalty_normal: 1e4, penalty_tangential: 2e3, friction: law, area: 0.8, hermite_master: false }
    }

    /// Relative error of the dual-number Jacobian against central differences of the forces,
    /// for the chord master and the Hermite master (the larger of the two).
    fn jacobian_error(x: [f64; NTS_COORDS], neighbours: [bool; 2], origin: SlipOrigin, t_t_n: f64, alpha_n: f64, law: &FrictionLaw, expect_slip: bool) -> f64 {
        [false, true].map(|hermite_master| jacobian_error_with(x, neighbours, origin, t_t_n, alpha_n, &NtsParameters { hermite_master, ..params(law) }, expect_slip)).into_iter().fold(0.0, f64::max)
    }

    fn jacobian_error_with(x: [f64; NTS_COORDS], neighbours: [bool; 2], origin: SlipOrigin, t_t_n: f64, alpha_n: f64, p: &NtsParameters<'_>, expect_slip: bool) -> f64 {
        let p = *p;
        let state = NtsState { neighbours, origin, t_t_n, alpha_n, was_slipping: false };
        let (r, jac) = nts_element_with_tangent(x, [0.0; NTS_COORDS], &state, &p).unwrap().expect("in contact");
        assert_eq!(r.slip, expect_slip);
        let h = 1e-7;
        let (mut num, mut den) = (0.0, 0.0);
        for col in 0..NTS_COORDS {
            let (mut up, mut um) = ([0.0; NTS_COORDS], [0.0; NTS_COORDS]);
            up[col] += h;
            um[col] -= h;
            let fp = nts_element(x, up, &state, &p).unwrap().unwrap().forces;
            let fm = nts_element(x, um, &state, &p).unwrap().unwrap().forces;
            for row in 0..NTS_COORDS {
                let fd = (fp[row] - fm[row]) / (2.0 * h);
                num += (fd - jac[row][col]).powi(2);
                den += jac[row][col].powi(2);
            }
        }
        (num / den).sqrt()
    }

    // Master body above the inclined segment (0,0) -> (1,0.05), its neighbours bent by about
    // 0.1 rad (a faceted die corner); the slave has penetrated by about 1e-3 mm.
    const X: [f64; NTS_COORDS] = [0.43, 0.0225, -1.0, -0.05, 0.0, 0.0, 1.0, 0.05, 2.0, 0.2];
    const BOTH: [bool; 2] = [true, true];
    const NONE: [bool; 2] = [false, false];

    /// A node touching for the first time (no slip origin, no history).
    fn first_touch(neighbours: [bool; 2]) -> NtsState {
        NtsState { neighbours, origin: SlipOrigin::None, t_t_n: 0.0, alpha_n: 0.0, was_slipping: false }
    }

    #[test]
    fn tangent_stick_matches_central_difference() {
        let law = FrictionLaw { mu0: 0.3, ..Default::default() };
        for nb in [NONE, BOTH, [true, false]] {
            let e = jacobian_error(X, nb, SlipOrigin::SameSegment { xi_n: 0.4299 }, 0.0, 0.0, &law, false);
            assert!(e < 1e-6, "{nb:?}: {e}");
        }
    }

    #[test]
    fn tangent_slip_omega0_and_omega1_matches_central_difference() {
        for omega in [0.0, 1.0] {
            let law = FrictionLaw { mu0: 0.1, alpha_coefficients: [-1e-2, 0.0, 0.0, 0.0, 0.0], omega, ..Default::default() };
            for nb in [NONE, BOTH] {
                let e = jacobian_error(X, nb, SlipOrigin::SameSegment { xi_n: 0.3 }, 0.5, 1.0, &law, true);
                assert!(e < 1e-6, "ω = {omega}, {nb:?}: {e}");
            }
        }
    }

    #[test]
    fn tangent_after_crossing_a_segment_end_matches_central_difference() {
        let law = FrictionLaw { mu0: 0.1, alpha_coefficients: [-1e-2, 0.0, 0.0, 0.0, 0.0], ..Default::default() };
        for origin in [SlipOrigin::BeforeNode1 { offset: 0.2 }, SlipOrigin::AfterNode2 { offset: 0.1 }] {
            let e = jacobian_error(X, BOTH, origin, -0.3, 2.0, &law, true);
            assert!(e < 1e-6, "{origin:?}: {e}");
        }
    }

    #[test]
    fn forces_balance_and_normal_force_is_penalty_times_penetration() {
        let law = FrictionLaw::default();
        let p = params(&law);
        let r = nts_element(X, [0.0f64; NTS_COORDS], &first_touch(NONE), &p).unwrap().unwrap();
        let sum_x: f64 = r.forces.iter().step_by(2).sum();
        let sum_y: f64 = r.forces.iter().skip(1).step_by(2).sum();
        assert!(sum_x.abs() < 1e-15 && sum_y.abs() < 1e-15);
        // Without neighbours the element is the classical one.
        let (pen, xi) = project([X[0], X[1]], [X[4], X[5]], [X[6], X[7]]);
        assert!((r.t_n - 1e4 * pen).abs() < 1e-12 && (r.xi - xi).abs() < 1e-15);
        let mut open = X;
        open[1] = -0.2;
        assert!(nts_element(open, [0.0f64; NTS_COORDS], &first_touch(BOTH), &p).unwrap().is_none());
    }

    #[test]
    fn collinear_neighbours_give_the_classical_element() {
        let law = FrictionLaw::default();
        let p = params(&law);
        let x = [0.43, 0.0225, -1.0, -0.05, 0.0, 0.0, 1.0, 0.05, 2.0, 0.1];
        let a = nts_element(x, [0.0f64; NTS_COORDS], &first_touch(BOTH), &p).unwrap().unwrap();
        let b = nts_element(x, [0.0f64; NTS_COORDS], &first_touch(NONE), &p).unwrap().unwrap();
        assert!((a.xi - b.xi).abs() < 1e-14 && (a.t_n - b.t_n).abs() < 1e-9, "{} {} / {} {}", a.xi, b.xi, a.t_n, b.t_n);
    }

    #[test]
    fn smoothed_contact_is_continuous_through_a_kink_node() {
        // Segments (−1, 0.1) -> (0, 0) and (0, 0) -> (1, 0.1) meet at a 0.2 rad kink; a slave
        // node just inside the body (above) at the kink node sees the same force from either
        // segment, whereas the
        // straight element's normals differ by 0.2 rad there.
        let law = FrictionLaw::default();
        let p = params(&law);
        let xs = [1e-9, 1e-3];
        let left = [xs[0], xs[1], -2.0, 0.3, -1.0, 0.1, 0.0, 0.0, 1.0, 0.1];
        let right = [xs[0], xs[1], -1.0, 0.1, 0.0, 0.0, 1.0, 0.1, 2.0, 0.3];
        let fl = nts_element(left, [0.0f64; NTS_COORDS], &first_touch(BOTH), &p).unwrap().unwrap();
        let fr = nts_element(right, [0.0f64; NTS_COORDS], &first_touch(BOTH), &p).unwrap().unwrap();
        let (dx, dy) = (fl.forces[0] - fr.forces[0], fl.forces[1] - fr.forces[1]);
        assert!(dx.hypot(dy) < 1e-6 * fl.forces[1].abs(), "{:?} vs {:?}", &fl.forces[..2], &fr.forces[..2]);
        let sl = nts_element(left, [0.0f64; NTS_COORDS], &first_touch(NONE), &p).unwrap().unwrap();
        let sr = nts_element(right, [0.0f64; NTS_COORDS], &first_touch(NONE), &p).unwrap().unwrap();
        assert!((sl.forces[0] - sr.forces[0]).abs() > 0.1 * sl.forces[1].abs());
    }

    /// Master nodes on a circle of radius `r` about the origin at angles `a0 + k·da` (k = 0..3;
    /// da < 0 puts the master body outside the circle, on the segments' left); the slave at angle
    /// a0 + (1 + s)·da, a fraction s into segment x1 -> x2, and radius `r_s`.
    fn on_circle(r: f64, a0: f64, da: f64, s: f64, r_s: f64) -> [f64; NTS_COORDS] {
        let at = |a: f64, rr: f64| [rr * a.cos(), rr * a.sin()];
        let mut x = [0.0; NTS_COORDS];
        x[..2].copy_from_slice(&at(a0 + (1.0 + s) * da, r_s));
        for k in 0..4 {
            x[2 + 2 * k..4 + 2 * k].copy_from_slice(&at(a0 + k as f64 * da, r));
        }
        x
    }

    #[test]
    fn hermite_master_follows_a_circular_arc_where_the_chord_sags() {
        // A sheet wrapped on a roller: master nodes on a circle of R = 5.5 mm every 0.5 mm of
        // arc, clockwise, so that the sheet's body lies outside the circle. A slave node 1e-3 mm
        // outside the arc halfway between two nodes is 1e-3 mm deep for the Hermite master, whose
        // radial error against this arc is at most 2.9e-6 mm (h⁴/R³ order; computed apart from
        // the code by sampling the same cubic), while the chord sags h²/8R = 5.68e-3 mm below the
        // arc and puts the node that much deeper.
        let law = FrictionLaw::default();
        let (r, da) = (5.5, -0.5 / 5.5);
        let x = on_circle(r, 1.0, da, 0.5, r + 1e-3);
        let sagitta = 0.25 / (8.0 * r);
        let chord = nts_element(x, [0.0f64; NTS_COORDS], &first_touch(BOTH), &params(&law)).unwrap().expect("in contact");
        assert!((chord.penetration - 1e-3 - sagitta).abs() < 5e-5, "chord: penetration {} against {}", chord.penetration, 1e-3 + sagitta);
        let hermite = NtsParameters { hermite_master: true, ..params(&law) };
        let hr = nts_element(x, [0.0f64; NTS_COORDS], &first_touch(BOTH), &hermite).unwrap().expect("in contact");
        assert!((hr.penetration - 1e-3).abs() < 5e-6, "Hermite: penetration {} against 1e-3", hr.penetration);
        assert!((hr.xi - 0.5).abs() < 1e-3, "ξ {}", hr.xi);
    }

    #[test]
    fn hermite_master_is_continuous_through_a_node_and_the_chord_without_neighbours() {
        // The slave node just inside the sheet at a master node, seen from the segment that ends
        // there and from the one that starts there: the same point, normal and force (the curve
        // is C¹ there). Without neighbours the tangents are the chord's: the classical element.
        let law = FrictionLaw::default();
        let hermite = NtsParameters { hermite_master: true, ..params(&law) };
        let (r, da) = (5.5, -0.5 / 5.5);
        let before = on_circle(r, 1.0, da, 1.0, r + 1e-4);
        let after = on_circle(r, 1.0 + da, da, 0.0, r + 1e-4);
        let fb = nts_element(before, [0.0f64; NTS_COORDS], &first_touch(BOTH), &hermite).unwrap().unwrap();
        let fa = nts_element(after, [0.0f64; NTS_COORDS], &first_touch(BOTH), &hermite).unwrap().unwrap();
        assert!((fb.xi - 1.0).abs() < 1e-9 && fa.xi.abs() < 1e-9, "ξ {} and {}", fb.xi, fa.xi);
        let (dx, dy) = (fb.forces[0] - fa.forces[0], fb.forces[1] - fa.forces[1]);
        assert!(dx.hypot(dy) < 1e-9 * fb.forces[0].hypot(fb.forces[1]), "{:?} against {:?}", &fb.forces[..2], &fa.forces[..2]);
        let a = nts_element(X, [0.0f64; NTS_COORDS], &first_touch(NONE), &hermite).unwrap().unwrap();
        let b = nts_element(X, [0.0f64; NTS_COORDS], &first_touch(NONE), &params(&law)).unwrap().unwrap();
        assert!((a.xi - b.xi).abs() < 1e-14 && (a.t_n - b.t_n).abs() < 1e-9 * b.t_n, "{} {} / {} {}", a.xi, b.xi, a.t_n, b.t_n);
    }

    #[test]
    fn hermite_master_tangent_on_an_arc_matches_central_difference() {
        // Stick and slip on the wrapped arc, the node a quarter into the segment.
        let law = FrictionLaw { mu0: 0.1, alpha_coefficients: [-1e-2, 0.0, 0.0, 0.0, 0.0], ..Default::default() };
        let x = on_circle(5.5, 1.0, -0.5 / 5.5, 0.25, 5.5 + 1e-3);
        let p = NtsParameters { hermite_master: true, ..params(&law) };
        for (t_t_n, slip) in [(0.0, false), (1.5, true)] {
            let e = jacobian_error_with(x, BOTH, SlipOrigin::SameSegment { xi_n: 0.2499 }, t_t_n, 1.0, &p, slip);
            assert!(e < 1e-6, "slip {slip}: {e}");
        }
    }
}
