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
    fn points(&self) -> Vec<Vector2<f64>> {
        match *self {
            ProfilePiece::Line { from, to, segments } => {
                let (a, b) = (Vector2::from(from), Vector2::from(to));
                (0..=segments).map(|i| a + (b - a) * (i as f64 / segments as f64)).collect()
            }
            ProfilePiece::Arc { center, radius, start_deg, end_deg, segments } => (0..=segments)
                .map(|i| {
                    let th = (start_deg + (end_deg - start_deg) * i as f64 / segments as f64).to_radians();
                    Vector2::from(center) + Vector2::new(th.cos(), th.sin()) * radius
                })
                .collect(),
        }
    }
}

/// Translation `displacement` · a(t) of every node.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct RigidMotion {
    pub displacement: [f64; 2],
    pub amplitude: Amplitude,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RigidTool {
    pub name: String,
    /// Reference positions.
    pub nodes: Vec<Vector2<f64>>,
    /// Consecutive node pairs of the sampled profile.
    pub segments: Vec<[usize; 2]>,
    pub motion: RigidMotion,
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
        Ok(RigidTool { name: name.into(), nodes: points, segments, motion })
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

    pub fn displacement(&self, t: f64) -> Vector2<f64> {
        Vector2::from(self.motion.displacement) * self.motion.amplitude.at(t)
    }

    pub fn position(&self, node: usize, t: f64) -> Vector2<f64> {
        self.nodes[node] + self.displacement(t)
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

#[cfg(test)]
mod tests {
    use super::*;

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
}
