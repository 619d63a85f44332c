//! Boundary conditions and loads with time amplitudes: prescribed displacements, nodal forces and
//! edge pressures (follower loads on the current configuration).

use serde::{Deserialize, Serialize};

/// Time function multiplying a boundary value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Amplitude {
    /// a(t) = t.
    #[default]
    Ramp,
    /// a(t) = 1.
    Constant,
    /// Piecewise linear through (t, a) points sorted by t, held constant outside.
    Table { points: Vec<[f64; 2]> },
}

impl Amplitude {
    pub fn at(&self, t: f64) -> f64 {
        match self {
            Amplitude::Ramp => t,
            Amplitude::Constant => 1.0,
            Amplitude::Table { points } => match points.iter().position(|p| p[0] > t) {
                None => points.last().map_or(0.0, |p| p[1]),
                Some(0) => points[0][1],
                Some(i) => {
                    let ([t0, a0], [t1, a1]) = (points[i - 1], points[i]);
                    a0 + (a1 - a0) * (t - t0) / (t1 - t0)
                }
            },
        }
    }

    /// The times strictly between t0 and t1 where a(t) changes slope (a table's points): with
    /// the ends, where a piecewise linear function takes all its extreme values on [t0, t1].
    pub fn kinks_between(&self, t0: f64, t1: f64) -> impl Iterator<Item = f64> + '_ {
        let points: &[[f64; 2]] = match self {
            Amplitude::Table { points } => points,
            _ => &[],
        };
        points.iter().map(|p| p[0]).filter(move |t| *t > t0 && *t < t1)
    }

    pub fn validate(&self) -> Result<(), String> {
        if let Amplitude::Table { points } = self {
            let ok = !points.is_empty()
                && points.iter().all(|p| p[0].is_finite() && p[1].is_finite())
                && points.windows(2).all(|w| w[1][0] > w[0][0]);
            if !ok {
                return Err("amplitude table needs finite points with strictly increasing times".into());
            }
        }
        Ok(())
    }
}

/// u[component] = value · a(t) at every node of `nodes`.
#[derive(Clone, Debug, PartialEq)]
pub struct Dirichlet {
    pub nodes: Vec<usize>,
    pub component: usize,
    pub value: f64,
    pub amplitude: Amplitude,
}

impl Dirichlet {
    pub fn fixed(nodes: &[usize], component: usize) -> Self {
        Dirichlet { nodes: nodes.to_vec(), component, value: 0.0, amplitude: Amplitude::Constant }
    }

    pub fn ramp(nodes: &[usize], component: usize, value: f64) -> Self {
        Dirichlet { nodes: nodes.to_vec(), component, value, amplitude: Amplitude::Ramp }
    }
}

/// Force value · a(t) in direction `component` at each node of `nodes` [N per unit thickness].
#[derive(Clone, Debug, PartialEq)]
pub struct NodalLoad {
    pub nodes: Vec<usize>,
    pub component: usize,
    pub value: f64,
    pub amplitude: Amplitude,
}

/// Pressure · a(t) on boundary edges (body on the left of each edge a -> b), acting against the
/// current outward normal [MPa].
#[derive(Clone, Debug, PartialEq)]
pub struct EdgePressure {
    pub edges: Vec<[usize; 2]>,
    pub pressure: f64,
    pub amplitude: Amplitude,
}

/// Nodal forces of pressure p on the straight edge x1 -> x2 and their derivative.
/// With t = x2 − x1 and outward normal·length n = (t_y, −t_x), f1 = f2 = −(p/2)·n; linear in the
/// coordinates, so d f / d[x1, x2] is the constant matrix returned.
pub fn edge_pressure_forces(p: f64, x1: [f64; 2], x2: [f64; 2]) -> ([f64; 4], [[f64; 4]; 4]) {
    let (tx, ty) = (x2[0] - x1[0], x2[1] - x1[1]);
    let fx = -0.5 * p * ty;
    let fy = 0.5 * p * tx;
    // d fx / d(x1x, x1y, x2x, x2y) = (0, p/2, 0, -p/2); d fy = (-p/2, 0, p/2, 0).
    let h = 0.5 * p;
    let dfx = [0.0, h, 0.0, -h];
    let dfy = [-h, 0.0, h, 0.0];
    ([fx, fy, fx, fy], [dfx, dfy, dfx, dfy])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn amplitude_table_interpolates_and_holds() {
        let a = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 2.0], [3.0, 2.0]] };
        assert_eq!(a.at(-1.0), 0.0);
        assert_eq!(a.at(0.5), 1.0);
        assert_eq!(a.at(10.0), 2.0);
    }

    #[test]
    fn pressure_on_bottom_edge_pushes_up_with_total_p_times_length() {
        // Bottom edge of a body above it, traversed left to right: outward normal is -y.
        let (f, _) = edge_pressure_forces(2.0, [0.0, 0.0], [3.0, 0.0]);
        assert_eq!(f, [0.0, 3.0, 0.0, 3.0]);
    }
}
