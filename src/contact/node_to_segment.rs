//! Node-to-segment penalty contact element: one slave node against one straight master
//! segment x1 -> x2 (master body on its left, outward normal n = (e_y, −e_x)).
//!   penetration p_N = −(x_s − x1)·n,  t_N = eps_N·<p_N>,
//!   slip increment Δs along e, trial t_T = t_T,n + eps_T·Δs, then the frictional update;
//!   force on the slave F_s = A·(t_N·n − t_T·e), on the master nodes −(1−ξ)·F_s and −ξ·F_s.
//! The element is written once for any `Real`; evaluated with dual numbers over the six
//! coordinates it yields the exact (non-symmetric) tangent, master-node terms included.

use num_dual::DualSVec64;

use super::friction::{FrictionError, FrictionLaw};
use super::Real;

/// Where the tangential slip of this increment is measured from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SlipOrigin {
    /// First contact: no slip in this increment.
    None,
    /// The committed contact point lies on this segment at ξ_n: Δs = (x_s − x1)·e − ξ_n·l.
    SameSegment { xi_n: f64 },
    /// The committed point lies `offset` mm (arc length, committed lengths) before node 1 of
    /// this segment, or after its node 2: Δs = (x_s − x1)·e + offset, or (x_s − x2)·e − offset.
    BeforeNode1 { offset: f64 },
    AfterNode2 { offset: f64 },
}

#[derive(Clone, Copy, Debug)]
pub struct NtsParameters<'a> {
    pub penalty_normal: f64,
    pub penalty_tangential: f64,
    pub friction: &'a FrictionLaw,
    /// Tributary length of the slave node [mm].
    pub area: f64,
}

#[derive(Clone, Copy, Debug)]
pub struct NtsResult<T> {
    /// Forces acting on [slave x, slave y, node 1 x, node 1 y, node 2 x, node 2 y] [N/mm].
    pub forces: [T; 6],
    pub penetration: f64,
    pub xi: f64,
    pub t_n: f64,
    pub t_t: f64,
    pub slip_increment: f64,
    pub gamma: f64,
    pub alpha: f64,
    pub slip: bool,
}

/// Kinematics only: (penetration, ξ) of point `xs` on segment x1 -> x2.
pub fn project(xs: [f64; 2], x1: [f64; 2], x2: [f64; 2]) -> (f64, f64) {
    let (tx, ty) = (x2[0] - x1[0], x2[1] - x1[1]);
    let l = tx.hypot(ty);
    let (ex, ey) = (tx / l, ty / l);
    let (dx, dy) = (xs[0] - x1[0], xs[1] - x1[1]);
    (-(dx * ey - dy * ex), (dx * ex + dy * ey) / l)
}

/// The element for reference coordinates `x_ref` = [xs, ys, x1, y1, x2, y2] and displacements
/// `u` (same order), committed tangential traction `t_t_n` and internal variable `alpha_n`.
/// `None` when the node is not in contact (p_N < 0). Differences are formed as
/// (X_a − X_b) + (u_a − u_b): with penalties of 1e11 the round-off of absolute positions
/// (~1e-15 mm at 10 mm) would otherwise be a force noise of 1e-4 N per node.
pub fn nts_element<T: Real>(x_ref: [f64; 6], u: [T; 6], origin: SlipOrigin, t_t_n: f64, alpha_n: f64, was_slipping: bool, p: &NtsParameters<'_>) -> Result<Option<NtsResult<T>>, FrictionError> {
    let diff = |a: usize, b: usize| u[a] - u[b] + (x_ref[a] - x_ref[b]);
    let (tx, ty) = (diff(4, 2), diff(5, 3));
    let l = (tx * tx + ty * ty).sqrt();
    let (ex, ey) = (tx / l, ty / l);
    let (nx, ny) = (ey, -ex);
    let (dx, dy) = (diff(0, 2), diff(1, 3));
    let pen = -(dx * nx + dy * ny);
    // Touching (p_N = 0) counts as closed so that the penalty stiffness is there from the start.
    if pen.re() < 0.0 {
        return Ok(None);
    }
    let along = dx * ex + dy * ey;
    let xi = along / l;
    let t_n = pen * p.penalty_normal;
    let ds = match origin {
        SlipOrigin::None => T::from(0.0),
        SlipOrigin::SameSegment { xi_n } => along - l * xi_n,
        SlipOrigin::BeforeNode1 { offset } => along + offset,
        SlipOrigin::AfterNode2 { offset } => along - l - offset,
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
    Ok(Some(NtsResult {
        forces: [fx, fy, fx * w1, fy * w1, fx * w2, fy * w2],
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

/// Forces and their exact 6x6 Jacobian d forces / d x (row-major), via dual numbers.
pub fn nts_element_with_tangent(x_ref: [f64; 6], u: [f64; 6], origin: SlipOrigin, t_t_n: f64, alpha_n: f64, was_slipping: bool, p: &NtsParameters<'_>) -> Result<Option<(NtsResult<f64>, [[f64; 6]; 6])>, FrictionError> {
    let ud: [DualSVec64<6>; 6] = std::array::from_fn(|i| DualSVec64::from_re(u[i]).derivative(i));
    let Some(r) = nts_element(x_ref, ud, origin, t_t_n, alpha_n, was_slipping, p)? else { return Ok(None) };
    let mut jac = [[0.0; 6]; 6];
    for (row, f) in r.forces.iter().enumerate() {
        if let Some(d) = f.eps.0.as_ref() {
            for col in 0..6 {
                jac[row][col] = d[col];
            }
        }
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
        NtsParameters { penalty_normal: 1e4, penalty_tangential: 2e3, friction: law, area: 0.8 }
    }

    /// Relative error of the dual-number Jacobian against central differences of the forces.
    fn jacobian_error(x: [f64; 6], origin: SlipOrigin, t_t_n: f64, alpha_n: f64, law: &FrictionLaw, expect_slip: bool) -> f64 {
        let p = params(law);
        let (r, jac) = nts_element_with_tangent(x, [0.0; 6], origin, t_t_n, alpha_n, false, &p).unwrap().expect("in contact");
        assert_eq!(r.slip, expect_slip);
        let h = 1e-7;
        let (mut num, mut den) = (0.0, 0.0);
        for col in 0..6 {
            let (mut up, mut um) = ([0.0; 6], [0.0; 6]);
            up[col] += h;
            um[col] -= h;
            let fp = nts_element(x, up, origin, t_t_n, alpha_n, false, &p).unwrap().unwrap().forces;
            let fm = nts_element(x, um, origin, t_t_n, alpha_n, false, &p).unwrap().unwrap().forces;
            for row in 0..6 {
                let fd = (fp[row] - fm[row]) / (2.0 * h);
                num += (fd - jac[row][col]).powi(2);
                den += jac[row][col].powi(2);
            }
        }
        (num / den).sqrt()
    }

    // Master body above the inclined segment (0,0) -> (1,0.05); the slave has penetrated it by
    // about 1e-3 mm. Tolerance 1e-6 (issue), h = 1e-7 mm.
    const X: [f64; 6] = [0.43, 0.0225, 0.0, 0.0, 1.0, 0.05];

    #[test]
    fn tangent_stick_matches_central_difference() {
        let law = FrictionLaw { mu0: 0.3, ..Default::default() };
        let e = jacobian_error(X, SlipOrigin::SameSegment { xi_n: 0.4299 }, 0.0, 0.0, &law, false);
        assert!(e < 1e-6, "{e}");
    }

    #[test]
    fn tangent_slip_omega0_and_omega1_matches_central_difference() {
        for omega in [0.0, 1.0] {
            let law = FrictionLaw { mu0: 0.1, alpha_coefficients: [-1e-2, 0.0, 0.0, 0.0, 0.0], omega, ..Default::default() };
            let e = jacobian_error(X, SlipOrigin::SameSegment { xi_n: 0.3 }, 0.5, 1.0, &law, true);
            assert!(e < 1e-6, "ω = {omega}: {e}");
        }
    }

    #[test]
    fn tangent_after_crossing_a_segment_end_matches_central_difference() {
        let law = FrictionLaw { mu0: 0.1, alpha_coefficients: [-1e-2, 0.0, 0.0, 0.0, 0.0], ..Default::default() };
        for origin in [SlipOrigin::BeforeNode1 { offset: 0.2 }, SlipOrigin::AfterNode2 { offset: 0.1 }] {
            let e = jacobian_error(X, origin, -0.3, 2.0, &law, true);
            assert!(e < 1e-6, "{origin:?}: {e}");
        }
    }

    #[test]
    fn forces_balance_and_normal_force_is_penalty_times_penetration() {
        let law = FrictionLaw::default();
        let p = params(&law);
        let r = nts_element(X, [0.0f64; 6], SlipOrigin::None, 0.0, 0.0, false, &p).unwrap().unwrap();
        let sum_x = r.forces[0] + r.forces[2] + r.forces[4];
        let sum_y = r.forces[1] + r.forces[3] + r.forces[5];
        assert!(sum_x.abs() < 1e-15 && sum_y.abs() < 1e-15);
        let (pen, xi) = project([X[0], X[1]], [X[2], X[3]], [X[4], X[5]]);
        assert!((r.t_n - 1e4 * pen).abs() < 1e-12 && (r.xi - xi).abs() < 1e-15);
        assert!(nts_element([0.5, -0.2, 0.0, 0.0, 1.0, 0.0], [0.0f64; 6], SlipOrigin::None, 0.0, 0.0, false, &p).unwrap().is_none());
    }
}
