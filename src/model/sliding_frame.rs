//! Newton updates that follow a curved rigid tool: the step of a node near the tool is taken in
//! the tool's curvilinear coordinates (arc length s along the profile, distance d from it).
//!
//! A strip drawn over a die corner slides along it. Newton's linear step x + Δx moves the strip's
//! nodes along the corner's tangents, off the arc by δ²/2R: for δ = 0.1 mm on R = 5 mm that is
//! 1e-3 mm, fifty times a 20 MPa penalty penetration at 1e6 N/mm³, and the next iteration is
//! thrown (why the BUT needed a 0.01 mm cap on every step and 14 iterations per increment).
//! Here the same step is split into its tangential and normal parts at the node's point of the
//! profile, Δs = Δx·T·R/(R + d) and Δd = Δx·N, and applied along the profile's offset curve:
//! x' = X(s + Δs, d + Δd). That is Δx to first order, so Newton's quadratic rate is kept (a
//! retraction), and a rigid slide of the strip along the tool is exact, so it takes one step.

use nalgebra::Vector2;

use crate::contact::ProfilePiece;

/// One G1 piece of the profile, the tool's material on its left.
#[derive(Clone, Debug, PartialEq)]
enum Piece {
    Line { from: Vector2<f64>, tangent: Vector2<f64>, length: f64 },
    /// `sign` +1 counter-clockwise (a convex corner), −1 clockwise (a concave one).
    Arc { center: Vector2<f64>, radius: f64, start: f64, sign: f64, length: f64 },
}

impl Piece {
    fn length(&self) -> f64 {
        match self {
            Piece::Line { length, .. } | Piece::Arc { length, .. } => *length,
        }
    }

    /// Point at arc length `s` from the piece's start and distance `d` along the outward normal.
    fn point(&self, s: f64, d: f64) -> Vector2<f64> {
        match *self {
            Piece::Line { from, tangent, .. } => from + tangent * s + outward(tangent) * d,
            Piece::Arc { center, radius, start, sign, .. } => {
                let phi = start + sign * s / radius;
                center + Vector2::new(phi.cos(), phi.sin()) * (radius + sign * d)
            }
        }
    }

    /// Unit tangent and the factor ds/d(offset arc length) = R/(R + d) at (s, d).
    fn tangent(&self, s: f64, d: f64) -> (Vector2<f64>, f64) {
        match *self {
            Piece::Line { tangent, .. } => (tangent, 1.0),
            Piece::Arc { radius, start, sign, .. } => {
                let phi = start + sign * s / radius;
                (Vector2::new(-phi.sin(), phi.cos()) * sign, radius / (radius + sign * d))
            }
        }
    }

    /// (s, d) of the point of this piece nearest to `x` (s clamped to the piece) and the distance.
    fn locate(&self, x: Vector2<f64>) -> (f64, f64, f64) {
        match *self {
            Piece::Line { from, tangent, length } => {
                let r = x - from;
                let s = r.dot(&tangent).clamp(0.0, length);
                let d = r.dot(&outward(tangent));
                (s, d, (x - (from + tangent * s)).norm())
            }
            Piece::Arc { center, radius, start, sign, length } => {
                let r = x - center;
                let rel = sign * (r.y.atan2(r.x) - start);
                // The angle past the start in the piece's direction, in [−π, π).
                let rel = (rel + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
                let s = (rel * radius).clamp(0.0, length);
                let d = sign * (r.norm() - radius);
                (s, d, (x - self.point(s, 0.0)).norm())
            }
        }
    }
}

fn outward(t: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(t.y, -t.x)
}

/// A fixed rigid tool's profile and the mesh nodes whose Newton steps follow it.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingFrame {
    pieces: Vec<Piece>,
    /// Arc length at each piece's start.
    starts: Vec<f64>,
    pub nodes: Vec<usize>,
}

impl SlidingFrame {
    /// The profile must be G1 (pieces joined with the same tangent): its offset curves are then
    /// continuous and so is the update.
    pub fn new(profile: &[ProfilePiece], nodes: Vec<usize>) -> Result<Self, String> {
        let mut pieces = Vec::new();
        for p in profile {
            pieces.push(match *p {
                ProfilePiece::Line { from, to, .. } => {
                    let (a, b) = (Vector2::from(from), Vector2::from(to));
                    let length = (b - a).norm();
                    if !(length > 0.0) {
                        return Err("a line of zero length".into());
                    }
                    Piece::Line { from: a, tangent: (b - a) / length, length }
                }
                ProfilePiece::Arc { center, radius, start_deg, end_deg, .. } => {
                    if !(radius > 0.0) || start_deg == end_deg {
                        return Err("an arc needs a radius > 0 and a sweep".into());
                    }
                    let sweep = (end_deg - start_deg).to_radians();
                    Piece::Arc { center: Vector2::from(center), radius, start: start_deg.to_radians(), sign: sweep.signum(), length: radius * sweep.abs() }
                }
            });
        }
        if pieces.is_empty() {
            return Err("an empty profile".into());
        }
        for w in pieces.windows(2) {
            let (end, start) = (w[0].point(w[0].length(), 0.0), w[1].point(0.0, 0.0));
            let (t0, t1) = (w[0].tangent(w[0].length(), 0.0).0, w[1].tangent(0.0, 0.0).0);
            if (end - start).norm() > 1e-9 * (1.0 + end.norm()) || (t0 - t1).norm() > 1e-9 {
                return Err(format!("profile pieces must join with the same tangent (at {end:?})"));
            }
        }
        let mut starts = vec![0.0];
        for p in &pieces[..pieces.len() - 1] {
            starts.push(starts.last().unwrap() + p.length());
        }
        Ok(SlidingFrame { pieces, starts, nodes })
    }

    fn total(&self) -> f64 {
        self.starts.last().unwrap() + self.pieces.last().unwrap().length()
    }

    /// The point at profile coordinate `s` and distance `d`, the unit tangent there and the
    /// factor R/(R + d) from offset to profile arc length; beyond the ends the end tangents
    /// continue as straight lines.
    fn at(&self, s: f64, d: f64) -> (Vector2<f64>, Vector2<f64>, f64) {
        let total = self.total();
        let (first, last) = (&self.pieces[0], self.pieces.last().unwrap());
        if s < 0.0 {
            let (t, _) = first.tangent(0.0, 0.0);
            return (first.point(0.0, d) + t * s, t, 1.0);
        }
        if s > total {
            let l = last.length();
            let (t, _) = last.tangent(l, 0.0);
            return (last.point(l, d) + t * (s - total), t, 1.0);
        }
        let k = self.starts.partition_point(|a| *a <= s).saturating_sub(1);
        let local = s - self.starts[k];
        let (t, scale) = self.pieces[k].tangent(local, d);
        (self.pieces[k].point(local, d), t, scale)
    }

    /// Profile coordinates (s, d) of `x`: at the nearest piece, or on the end tangents beyond the
    /// profile's ends.
    fn locate(&self, x: Vector2<f64>) -> (f64, f64) {
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for (k, p) in self.pieces.iter().enumerate() {
            let (s, d, dist) = p.locate(x);
            if dist < best.0 {
                best = (dist, self.starts[k] + s, d);
            }
        }
        let (_, s, d) = best;
        // Past an end: the coordinate along the end tangent.
        let total = self.total();
        if s <= 0.0 || s >= total {
            let (p, t, _) = self.at(s, 0.0);
            let r = x - p;
            return (s + r.dot(&t), r.dot(&outward(t)));
        }
        (s, d)
    }

    /// Which piece the profile coordinate `s` is on (`None` beyond the ends, on the tangents).
    fn piece_of(&self, s: f64) -> Option<usize> {
        (0.0..=self.total()).contains(&s).then(|| self.starts.partition_point(|a| *a <= s).saturating_sub(1))
    }

    /// The change of position of the point `x` for the step `dx` taken along the profile's
    /// offset curves. Where the path is straight (on one line piece, or beyond the ends) that is
    /// `dx` itself, bit for bit; so are steps below 1e-9 mm, whose curvature term (1e-19 mm) is
    /// below the coordinates' round-off, so that converged iterations are not held by it. Points
    /// too far inside a convex arc for its offset curves (d ≤ −R/2) take the linear step.
    pub fn step(&self, x: Vector2<f64>, dx: Vector2<f64>) -> Vector2<f64> {
        if dx.norm() < 1e-9 {
            return dx;
        }
        let (s, d) = self.locate(x);
        let (p, t, scale) = self.at(s, d);
        if !(scale.is_finite() && scale > 0.0 && scale < 2.0) || (p - x).norm() > 1e-6 * (1.0 + x.norm()) {
            return dx;
        }
        let (s1, d1) = (s + dx.dot(&t) * scale, d + dx.dot(&outward(t)));
        let straight = |k: Option<usize>| k.is_none_or(|k| matches!(self.pieces[k], Piece::Line { .. }));
        let (k0, k1) = (self.piece_of(s), self.piece_of(s1));
        if k0 == k1 && straight(k0) {
            return dx;
        }
        self.at(s1, d1).0 - p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The BUT die: a quarter circle R = 5 mm about (0, −5) from its lower end up to the top,
    /// then the flat to the left.
    fn die() -> SlidingFrame {
        let profile = [
            ProfilePiece::Arc { center: [0.0, -5.0], radius: 5.0, start_deg: 0.0, end_deg: 90.0, segments: 16 },
            ProfilePiece::Line { from: [0.0, 0.0], to: [-50.0, 0.0], segments: 10 },
        ];
        SlidingFrame::new(&profile, vec![]).unwrap()
    }

    /// A point at distance d outside the arc, stepped by the tangent times δ, lands on the same
    /// offset circle, advanced by the arc length δ (closed form of a rotation about the centre);
    /// the linear step would leave the circle by δ²/2(R + d).
    #[test]
    fn a_tangential_step_on_the_corner_stays_on_its_offset_circle() {
        let f = die();
        let (r, d, delta) = (5.0, 0.4, 0.1);
        let th = 30f64.to_radians();
        let x = Vector2::new(0.0, -5.0) + Vector2::new(th.cos(), th.sin()) * (r + d);
        let t = Vector2::new(-th.sin(), th.cos());
        let y = x + f.step(x, t * delta);
        let rel = y - Vector2::new(0.0, -5.0);
        assert!((rel.norm() - (r + d)).abs() < 1e-14, "radius {}", rel.norm());
        // Arc length along the offset circle = δ.
        assert!(((rel.y.atan2(rel.x) - th) * (r + d) - delta).abs() < 1e-14);
        // A normal step is exact too: d grows by the step.
        let z = x + f.step(x, Vector2::new(th.cos(), th.sin()) * 0.01);
        assert!(((z - Vector2::new(0.0, -5.0)).norm() - (r + d + 0.01)).abs() < 1e-14);
    }

    /// Across the arc's upper end onto the flat: a point on the flat stepped toward the corner
    /// goes onto the arc (continuity of the offset curves), and on the flat far from the corner
    /// and on the leg below it (the end tangent) the step is the linear one, bit for bit.
    #[test]
    fn steps_cross_from_the_flat_onto_the_corner_and_are_linear_on_straight_pieces() {
        let f = die();
        let x = Vector2::new(-0.05, 0.2);
        let y = x + f.step(x, Vector2::new(0.1, 0.0));
        // 0.05 mm along the flat to the tangent point, then 0.05 mm of the profile's arc (radius
        // 5) at the offset 0.2: a normal line of the flat goes over into a radius of the arc.
        let th = std::f64::consts::FRAC_PI_2 - 0.05 / 5.0;
        let expected = Vector2::new(0.0, -5.0) + Vector2::new(th.cos(), th.sin()) * 5.2;
        assert!((y - expected).norm() < 1e-13, "{y:?} against {expected:?}");
        for (x, dx) in [(Vector2::new(-20.0, 0.3), Vector2::new(0.07, -0.02)), (Vector2::new(5.1, -9.0), Vector2::new(0.01, -0.1))] {
            assert_eq!(f.step(x, dx), dx);
        }
    }

    /// The step agrees with the linear one to first order: |step(x, εv) − x − εv| = O(ε²).
    #[test]
    fn the_curved_step_is_the_linear_step_to_first_order() {
        let f = die();
        let x = Vector2::new(3.1, -1.2);
        let v = Vector2::new(-0.6, 0.8);
        let e1 = (f.step(x, v * 1e-2) - v * 1e-2).norm();
        let e2 = (f.step(x, v * 1e-3) - v * 1e-3).norm();
        assert!(e1 > 0.0 && (e1 / e2 - 100.0).abs() < 2.0, "ratio {}", e1 / e2);
    }

    #[test]
    fn a_profile_with_a_kink_is_refused() {
        let profile = [
            ProfilePiece::Line { from: [0.0, 0.0], to: [1.0, 0.0], segments: 1 },
            ProfilePiece::Line { from: [1.0, 0.0], to: [1.0, 1.0], segments: 1 },
        ];
        assert!(SlidingFrame::new(&profile, vec![]).is_err());
    }
}
