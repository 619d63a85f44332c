//! Rigid tools with prescribed motion, given as polylines or as analytic line/arc profiles
//! sampled into nodes and segments. Walking along a profile, the tool's material is on the left.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::model::Amplitude;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ProfilePiece {
    Line { from: [f64; 2], to: [f64; 2], segments: usize },
    /// Circular arc about `center` from `start_deg` to `end_deg` (counter-clockwise if end > start).
    Arc { center: [f64; 2], radius: f64, start_deg: f64, end_deg: f64, segments: usize },
}

impl ProfilePiece {
    /// Angle of an arc's i-th sampled point [rad].
    fn arc_angle(start_deg: f64, end_deg: f64, segments: usize, i: usize) -> f64 {
        (start_deg + (end_deg - start_deg) * i as f64 / segments as f64).to_radians()
    }

    fn points(&self) -> Vec<Vector2<f64>> {
        match *self {
            ProfilePiece::Line { from, to, segments } => {
                let (a, b) = (Vector2::from(from), Vector2::from(to));
                (0..=segments).map(|i| a + (b - a) * (i as f64 / segments as f64)).collect()
            }
            ProfilePiece::Arc { center, radius, start_deg, end_deg, segments } => (0..=segments)
                .map(|i| {
                    let th = Self::arc_angle(start_deg, end_deg, segments, i);
                    Vector2::from(center) + Vector2::new(th.cos(), th.sin()) * radius
                })
                .collect(),
        }
    }

    /// Unit outward normals at `points()`, the material on the left of the walk: exact for the
    /// line and the arc.
    fn normals(&self) -> Vec<Vector2<f64>> {
        match *self {
            ProfilePiece::Line { from, to, segments } => {
                let d = (Vector2::from(to) - Vector2::from(from)).normalize();
                vec![Vector2::new(d.y, -d.x); segments + 1]
            }
            ProfilePiece::Arc { start_deg, end_deg, segments, .. } => {
                // Counter-clockwise the material is inside the circle, so the outward normal points
                // away from the centre; clockwise, towards it.
                let sign = if end_deg > start_deg { 1.0 } else { -1.0 };
                (0..=segments)
                    .map(|i| {
                        let th = Self::arc_angle(start_deg, end_deg, segments, i);
                        Vector2::new(th.cos(), th.sin()) * sign
                    })
                    .collect()
            }
        }
    }
}

/// Unit outward normals at the nodes of `RigidTool::from_profile(pieces)`, in its node order:
/// exact on every piece; where two pieces meet, their mean (the exact normal where they meet
/// with a common tangent, as the BUT die's arc and flat do).
pub fn profile_normals(pieces: &[ProfilePiece]) -> Vec<[f64; 2]> {
    let mut normals: Vec<Vector2<f64>> = Vec::new();
    for piece in pieces {
        let n = piece.normals();
        match normals.last_mut() {
            Some(last) => {
                *last = (*last + n[0]).normalize();
                normals.extend_from_slice(&n[1..]);
            }
            None => normals = n,
        }
    }
    normals.iter().map(|n| [n.x, n.y]).collect()
}

/// Translation `displacement` · a(t) of every node.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct RigidMotion {
    pub displacement: [f64; 2],
    pub amplitude: Amplitude,
}

/// A coordinate of a rigid tool left to equilibrium instead of prescribed: a degree of freedom
/// of the model, on top of the prescribed `RigidMotion`, balanced by the contact forces and an
/// applied load.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum FreeCoordinate {
    /// Translation along `component` (0 x, 1 y) [mm] under the applied force `force`·a(t)
    /// [N/mm]: force control of the tool in that direction.
    Translation { component: usize, force: f64, amplitude: Amplitude },
    /// Rotation about `pivot` (a reference position, carried along by the tool's translation)
    /// under zero moment: a roller that turns freely. The coordinate is the turn as arc length at
    /// `radius`, θ·radius [mm], counter-clockwise positive, so that it has the units (and the
    /// Newton step cap) of the displacements.
    Rotation { pivot: [f64; 2], radius: f64 },
}

#[derive(Clone, Debug, PartialEq)]
pub struct RigidTool {
    pub name: String,
    /// Reference positions.
    pub nodes: Vec<Vector2<f64>>,
    /// Consecutive node pairs of the sampled profile.
    pub segments: Vec<[usize; 2]>,
    pub motion: RigidMotion,
    /// Coordinates solved for (empty: the tool's motion is fully prescribed).
    pub free: Vec<FreeCoordinate>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("rigid tool '{0}': {1}")]
pub struct RigidToolError(pub String, pub String);

impl RigidTool {
    pub fn polyline(name: &str, points: Vec<Vector2<f64>>, motion: RigidMotion) -> Result<Self, RigidToolError> {
        if points.len() < 2 || points.iter().any(|p| !p.x.is_finite() || !p.y.is_finite()) {
            return Err(RigidToolError(name.into(), "a polyline needs at least two finite points".into()));
        }
        if points.windows(2).any(|w| (w[1] - w[0]).norm() == 0.0) {
            return Err(RigidToolError(name.into(), "zero-length segment".into()));
        }
        motion.amplitude.validate().map_err(|e| RigidToolError(name.into(), e))?;
        let segments = (0..points.len() - 1).map(|i| [i, i + 1]).collect();
        Ok(RigidTool { name: name.into(), nodes: points, segments, motion, free: Vec::new() })
    }

    /// A closed profile: the last point, which coincides with the first (within 1e-9 mm), is
    /// dropped and the last segment ends at node 0 (a full roller).
    pub fn closed_profile(name: &str, pieces: &[ProfilePiece], motion: RigidMotion) -> Result<Self, RigidToolError> {
        let mut tool = RigidTool::from_profile(name, pieces, motion)?;
        let n = tool.nodes.len();
        if n < 4 || (tool.nodes[n - 1] - tool.nodes[0]).norm() > 1e-9 {
            return Err(RigidToolError(name.into(), "a closed profile must end where it starts and have at least three segments".into()));
        }
        tool.nodes.pop();
        tool.segments.last_mut().expect("three segments")[1] = 0;
        Ok(tool)
    }

    /// Leaves `free` coordinates to equilibrium: at most one translation per component and one
    /// rotation.
    pub fn with_free_coordinates(mut self, free: Vec<FreeCoordinate>) -> Result<Self, RigidToolError> {
        let err = |m: &str| Err(RigidToolError(self.name.clone(), m.into()));
        let mut seen = [false; 3];
        for c in &free {
            let slot = match c {
                FreeCoordinate::Translation { component, force, amplitude } => {
                    if *component > 1 || !force.is_finite() {
                        return err("a free translation needs component 0 or 1 and a finite force");
                    }
                    amplitude.validate().map_err(|e| RigidToolError(self.name.clone(), e))?;
                    *component
                }
                FreeCoordinate::Rotation { pivot, radius } => {
                    if !(pivot.iter().all(|v| v.is_finite()) && radius.is_finite() && *radius > 0.0) {
                        return err("a free rotation needs a finite pivot and a radius > 0");
                    }
                    2
                }
            };
            if std::mem::replace(&mut seen[slot], true) {
                return err("a coordinate is free twice");
            }
        }
        self.free = free;
        Ok(self)
    }

    /// Whether a free coordinate turns the tool (its nodes then move differently).
    pub fn turns(&self) -> bool {
        self.free.iter().any(|c| matches!(c, FreeCoordinate::Rotation { .. }))
    }

    /// Pieces are joined end to start (a gap of more than 1e-9 mm is an error).
    pub fn from_profile(name: &str, pieces: &[ProfilePiece], motion: RigidMotion) -> Result<Self, RigidToolError> {
        let mut points: Vec<Vector2<f64>> = Vec::new();
        for piece in pieces {
            if let ProfilePiece::Line { segments: 0, .. } | ProfilePiece::Arc { segments: 0, .. } = piece {
                return Err(RigidToolError(name.into(), "a profile piece needs at least one segment".into()));
            }
            let p = piece.points();
            match points.last() {
                Some(last) if (last - p[0]).norm() > 1e-9 => return Err(RigidToolError(name.into(), format!("profile pieces do not join at {last}"))),
                Some(_) => points.extend_from_slice(&p[1..]),
                None => points = p,
            }
        }
        RigidTool::polyline(name, points, motion)
    }

    /// Unit outward normal at `node` of the reference geometry: the mean of its segments'
    /// right-hand normals (the material is on the left of the profile).
    pub fn outward_normal(&self, node: usize) -> Vector2<f64> {
        let n: Vector2<f64> = self
            .segments
            .iter()
            .filter(|[a, b]| *a == node || *b == node)
            .map(|[a, b]| {
                let d = (self.nodes[*b] - self.nodes[*a]).normalize();
                Vector2::new(d.y, -d.x)
            })
            .sum();
        n.normalize()
    }

    pub fn displacement(&self, t: f64) -> Vector2<f64> {
        Vector2::from(self.motion.displacement) * self.motion.amplitude.at(t)
    }

    /// Position of `node` at time `t` with the free coordinates at `q` (one value per entry of
    /// `free`).
    pub fn position(&self, node: usize, t: f64, q: &[f64]) -> Vector2<f64> {
        self.nodes[node] + self.node_displacement(node, t, q)
    }

    /// Displacement of `node` from its reference position (computed without it, so that a tool
    /// without free coordinates moves by exactly `displacement(t)`).
    pub fn node_displacement(&self, node: usize, t: f64, q: &[f64]) -> Vector2<f64> {
        let x = self.nodes[node];
        let mut p = self.displacement(t);
        for (c, v) in self.free.iter().zip(q) {
            match c {
                FreeCoordinate::Translation { component, .. } => p[*component] += v,
                FreeCoordinate::Rotation { pivot, radius } => {
                    let arm = x - Vector2::from(*pivot);
                    p += rotate(arm, v / radius) - arm;
                }
            }
        }
        p
    }

    /// ∂x/∂q_k of `node` at `q`.
    pub fn position_derivative(&self, node: usize, k: usize, q: &[f64]) -> Vector2<f64> {
        match &self.free[k] {
            FreeCoordinate::Translation { component, .. } => Vector2::ith(*component, 1.0),
            FreeCoordinate::Rotation { pivot, radius } => {
                let r = rotate(self.nodes[node] - Vector2::from(*pivot), q[k] / radius);
                Vector2::new(-r.y, r.x) / *radius
            }
        }
    }

    /// ∂²x/∂q_k∂q_l of `node` at `q` (only the rotation's own is not zero).
    pub fn position_second_derivative(&self, node: usize, k: usize, l: usize, q: &[f64]) -> Vector2<f64> {
        match &self.free[k] {
            FreeCoordinate::Rotation { pivot, radius } if k == l => -rotate(self.nodes[node] - Vector2::from(*pivot), q[k] / radius) / (radius * radius),
            _ => Vector2::zeros(),
        }
    }

    /// Replaces the applied force of free translation k (e.g. the inputs of a co-simulation
    /// step).
    pub fn set_applied_force(&mut self, k: usize, value: f64, time_function: Amplitude) -> Result<(), RigidToolError> {
        time_function.validate().map_err(|e| RigidToolError(self.name.clone(), e))?;
        match self.free.get_mut(k) {
            Some(FreeCoordinate::Translation { force, amplitude, .. }) if value.is_finite() => {
                *force = value;
                *amplitude = time_function;
                Ok(())
            }
            _ => Err(RigidToolError(self.name.clone(), format!("free coordinate {k} is not a translation, or the force {value} is not finite"))),
        }
    }

    /// The load applied on free coordinate k at time t: the force of a free translation, zero
    /// (no moment) for a rotation [N/mm].
    pub fn applied_load(&self, k: usize, t: f64) -> f64 {
        match &self.free[k] {
            FreeCoordinate::Translation { force, amplitude, .. } => force * amplitude.at(t),
            FreeCoordinate::Rotation { .. } => 0.0,
        }
    }

    /// Half the length of the segments adjacent to each node (the tributary length of a node
    /// when the tool is the slave side).
    pub fn tributary_lengths(&self) -> Vec<f64> {
        let mut a = vec![0.0; self.nodes.len()];
        for [i, j] in &self.segments {
            let l = (self.nodes[*j] - self.nodes[*i]).norm();
            a[*i] += 0.5 * l;
            a[*j] += 0.5 * l;
        }
        a
    }
}

fn rotate(v: Vector2<f64>, angle: f64) -> Vector2<f64> {
    let (s, c) = angle.sin_cos();
    Vector2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn profile_normals_are_radial_on_the_arc_and_the_segment_normals_on_the_flat() {
        // The BUT die: a quarter arc of radius 5 about (0, −5), counter-clockwise from (5, −5) to
        // (0, 0), then the flat to (−3, 0). Exact: radial on the arc (material inside), (0, 1)
        // on the flat, and at the common tangent point both pieces' normal, (0, 1). The averaged
        // segment normals of `RigidTool::outward_normal` agree with them at the interior nodes
        // but are off by a quarter of a segment angle at the tangent point (the last arc segment's
        // normal is half a segment angle off the vertical, the flat's is on it: π/128 for 16).
        let pieces = [
            ProfilePiece::Arc { center: [0.0, -5.0], radius: 5.0, start_deg: 0.0, end_deg: 90.0, segments: 16 },
            ProfilePiece::Line { from: [0.0, 0.0], to: [-3.0, 0.0], segments: 3 },
        ];
        let tool = RigidTool::from_profile("die", &pieces, RigidMotion::default()).unwrap();
        let normals = profile_normals(&pieces);
        assert_eq!(normals.len(), tool.nodes.len());
        for (k, (n, x)) in normals.iter().zip(&tool.nodes).enumerate() {
            let n = Vector2::new(n[0], n[1]);
            let exact = if k <= 16 { (x - Vector2::new(0.0, -5.0)) / 5.0 } else { Vector2::new(0.0, 1.0) };
            assert!((n - exact).norm() < 1e-12, "node {k} at {x}: {n} against {exact}");
            if k > 0 && k < tool.nodes.len() - 1 {
                let averaged = tool.outward_normal(k);
                let angle = (n.x * averaged.y - n.y * averaged.x).abs().asin();
                let expected = if k == 16 { std::f64::consts::PI / 128.0 } else { 0.0 };
                assert!((angle - expected).abs() < 1e-12, "node {k}: averaged normal {angle} rad off, expected {expected}");
            }
        }
    }

    #[test]
    fn line_and_arc_profile_samples_corner_with_requested_segments() {
        // Flat part then a 90° corner of radius 5: the die of the BUT test, sampled.
        let pieces = [
            ProfilePiece::Line { from: [-20.0, 0.0], to: [0.0, 0.0], segments: 20 },
            ProfilePiece::Arc { center: [0.0, -5.0], radius: 5.0, start_deg: 90.0, end_deg: 0.0, segments: 10 },
        ];
        let tool = RigidTool::from_profile("die", &pieces, RigidMotion::default()).unwrap();
        assert_eq!(tool.segments.len(), 30);
        assert!((tool.nodes[30] - Vector2::new(5.0, -5.0)).norm() < 1e-12);
        let total: f64 = tool.tributary_lengths().iter().sum();
        let chord = 2.0 * 5.0 * (std::f64::consts::FRAC_PI_4 / 10.0).sin() * 10.0;
        assert!((total - (20.0 + chord)).abs() < 1e-12);
        assert!(RigidTool::from_profile("bad", &[pieces[1].clone(), pieces[0].clone()], RigidMotion::default()).is_err());
    }

    #[test]
    fn position_derivatives_of_free_coordinates_match_central_differences() {
        // A full roller of radius 5 about (1, 2), free in y (force control) and in rotation.
        let circle = ProfilePiece::Arc { center: [1.0, 2.0], radius: 5.0, start_deg: 0.0, end_deg: 360.0, segments: 12 };
        let motion = RigidMotion { displacement: [0.5, -1.0], amplitude: Amplitude::Ramp };
        let free = vec![
            FreeCoordinate::Translation { component: 1, force: -3.0, amplitude: Amplitude::Ramp },
            FreeCoordinate::Rotation { pivot: [1.0, 2.0], radius: 5.0 },
        ];
        let tool = RigidTool::closed_profile("roller", &[circle], motion).unwrap().with_free_coordinates(free).unwrap();
        assert_eq!((tool.nodes.len(), tool.segments.last().unwrap()[1]), (12, 0));
        let (t, q) = (0.3, [0.2, 1.7]);
        // A rigid motion: every node keeps its distance to the moving pivot.
        let pivot = Vector2::new(1.0, 2.0) + Vector2::new(0.15, -0.3 + 0.2);
        assert!(tool.nodes.iter().enumerate().all(|(i, _)| ((tool.position(i, t, &q) - pivot).norm() - 5.0).abs() < 1e-12));
        let h = 1e-6;
        for node in [0, 5] {
            for k in 0..2 {
                let (mut qp, mut qm) = (q, q);
                qp[k] += h;
                qm[k] -= h;
                let fd = (tool.position(node, t, &qp) - tool.position(node, t, &qm)) / (2.0 * h);
                // Central differences: error O(h²) ~ 1e-12, plus round-off 1e-16/h ~ 1e-10.
                assert!((fd - tool.position_derivative(node, k, &q)).norm() < 1e-9);
                for l in 0..2 {
                    let fd2 = (tool.position_derivative(node, k, &qp_at(q, l, h)) - tool.position_derivative(node, k, &qp_at(q, l, -h))) / (2.0 * h);
                    assert!((fd2 - tool.position_second_derivative(node, k, l, &q)).norm() < 1e-9);
                }
            }
        }
        assert_eq!(tool.applied_load(0, 0.5), -1.5);
        let twice = vec![FreeCoordinate::Rotation { pivot: [0.0; 2], radius: 1.0 }; 2];
        assert!(tool.clone().with_free_coordinates(twice).is_err());
    }

    fn qp_at(mut q: [f64; 2], k: usize, h: f64) -> [f64; 2] {
        q[k] += h;
        q
    }
}
