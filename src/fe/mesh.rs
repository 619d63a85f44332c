//! 2D quadrilateral meshes: coordinates, Q4 connectivity (counter-clockwise), named node sets and
//! edge sets, structured generators and merging of several blocks.

use std::collections::{BTreeMap, HashMap};

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// Distribution of `n` intervals over [0, 1].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Spacing {
    #[default]
    Uniform,
    /// Geometric progression; `ratio` = last interval / first interval (< 1 grades toward the end).
    Geometric { ratio: f64 },
    /// Smallest intervals at the parametric position `at` in [0, 1], growing geometrically
    /// by `ratio` (largest / smallest on the longer side) away from it.
    TowardPoint { at: f64, ratio: f64 },
}

impl Spacing {
    /// The n + 1 parametric positions, from 0 to 1.
    pub fn positions(&self, n: usize) -> Vec<f64> {
        assert!(n > 0);
        let sizes: Vec<f64> = match *self {
            Spacing::Uniform => vec![1.0; n],
            Spacing::Geometric { ratio } => {
                let q = if n > 1 { ratio.powf(1.0 / (n - 1) as f64) } else { 1.0 };
                (0..n).map(|i| q.powi(i as i32)).collect()
            }
            Spacing::TowardPoint { at, ratio } => {
                let at = at.clamp(0.0, 1.0);
                let n_left = ((at * n as f64).round() as usize).min(n);
                let n_right = n - n_left;
                let longest = n_left.max(n_right).max(2);
                let q = ratio.powf(1.0 / (longest - 1) as f64);
                let mut s: Vec<f64> = (0..n_left).rev().map(|i| q.powi(i as i32)).collect();
                s.extend((0..n_right).map(|i| q.powi(i as i32)));
                s
            }
        };
        let total: f64 = sizes.iter().sum();
        let mut pos = Vec::with_capacity(n + 1);
        let mut acc = 0.0;
        pos.push(0.0);
        for s in &sizes[..n - 1] {
            acc += s / total;
            pos.push(acc);
        }
        pos.push(1.0);
        pos
    }
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub nodes: Vec<Vector2<f64>>,
    /// Q4 connectivity, counter-clockwise.
    pub elements: Vec<[usize; 4]>,
    pub node_sets: BTreeMap<String, Vec<usize>>,
    /// Boundary edges [a, b] oriented so that the body lies on the left of a -> b.
    pub edge_sets: BTreeMap<String, Vec<[usize; 2]>>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeshError {
    #[error("unknown node set '{0}'")]
    UnknownNodeSet(String),
    #[error("unknown edge set '{0}'")]
    UnknownEdgeSet(String),
    #[error("element {0} is inverted or degenerate")]
    BadElement(usize),
    #[error("invalid mesh parameter: {0}")]
    InvalidParameter(String),
}

impl Mesh {
    /// Structured block mapped by a point function `map(s, t)` of the unit square, `nx` x `ny`
    /// elements. Sets: nodes and edges "bottom" (t = 0), "right" (s = 1), "top", "left".
    pub fn structured(
        nx: usize,
        ny: usize,
        sx: Spacing,
        sy: Spacing,
        map: impl Fn(f64, f64) -> Vector2<f64>,
    ) -> Result<Mesh, MeshError> {
        if nx == 0 || ny == 0 {
            return Err(MeshError::InvalidParameter(format!("block needs nx, ny >= 1 (got {nx} x {ny})")));
        }
        let (px, py) = (sx.positions(nx), sy.positions(ny));
        let id = |i: usize, j: usize| j * (nx + 1) + i;
        let mut mesh = Mesh::default();
        for t in &py {
            for s in &px {
                mesh.nodes.push(map(*s, *t));
            }
        }
        for j in 0..ny {
            for i in 0..nx {
                mesh.elements.push([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        let bottom: Vec<usize> = (0..=nx).map(|i| id(i, 0)).collect();
        let top: Vec<usize> = (0..=nx).map(|i| id(i, ny)).collect();
        let left: Vec<usize> = (0..=ny).map(|j| id(0, j)).collect();
        let right: Vec<usize> = (0..=ny).map(|j| id(nx, j)).collect();
        let forward = |v: &[usize]| v.windows(2).map(|w| [w[0], w[1]]).collect::<Vec<_>>();
        let backward = |v: &[usize]| v.windows(2).map(|w| [w[1], w[0]]).collect::<Vec<_>>();
        mesh.edge_sets.insert("bottom".into(), forward(&bottom));
        mesh.edge_sets.insert("right".into(), forward(&right));
        mesh.edge_sets.insert("top".into(), backward(&top));
        mesh.edge_sets.insert("left".into(), backward(&left));
        mesh.node_sets.insert("bottom".into(), bottom);
        mesh.node_sets.insert("top".into(), top);
        mesh.node_sets.insert("left".into(), left);
        mesh.node_sets.insert("right".into(), right);
        mesh.check()?;
        Ok(mesh)
    }

    /// Bilinear block through four corners given counter-clockwise.
    pub fn quad_block(corners: [Vector2<f64>; 4], nx: usize, ny: usize, sx: Spacing, sy: Spacing) -> Result<Mesh, MeshError> {
        let [a, b, c, d] = corners;
        Mesh::structured(nx, ny, sx, sy, move |s, t| a * ((1.0 - s) * (1.0 - t)) + b * (s * (1.0 - t)) + c * (s * t) + d * ((1.0 - s) * t))
    }

    /// Axis-aligned rectangle with its lower-left corner at `origin`.
    pub fn rectangle(origin: Vector2<f64>, lx: f64, ly: f64, nx: usize, ny: usize, sx: Spacing, sy: Spacing) -> Result<Mesh, MeshError> {
        if !(lx > 0.0 && ly > 0.0) {
            return Err(MeshError::InvalidParameter(format!("rectangle needs positive sides (got {lx} x {ly})")));
        }
        let o = origin;
        Mesh::quad_block([o, o + Vector2::new(lx, 0.0), o + Vector2::new(lx, ly), o + Vector2::new(0.0, ly)], nx, ny, sx, sy)
    }

    /// Annular sector about the origin: s runs radially from `r_in` to `r_out`, t over the angle
    /// from `theta0` to `theta1` (radians). Sets: "inner" (= left), "outer" (= right),
    /// "start" (= bottom, theta0) and "end" (= top, theta1).
    pub fn annular_sector(r_in: f64, r_out: f64, theta0: f64, theta1: f64, nr: usize, nt: usize) -> Result<Mesh, MeshError> {
        if !(r_in > 0.0 && r_out > r_in && theta1 > theta0) {
            return Err(MeshError::InvalidParameter("annular sector needs 0 < r_in < r_out, theta0 < theta1".into()));
        }
        let mut m = Mesh::structured(nr, nt, Spacing::Uniform, Spacing::Uniform, |s, t| {
            let (r, th) = (r_in + s * (r_out - r_in), theta0 + t * (theta1 - theta0));
            Vector2::new(r * th.cos(), r * th.sin())
        })?;
        for (old, new) in [("left", "inner"), ("right", "outer"), ("bottom", "start"), ("top", "end")] {
            let n = m.node_sets.remove(old).unwrap();
            m.node_sets.insert(new.into(), n);
            let e = m.edge_sets.remove(old).unwrap();
            m.edge_sets.insert(new.into(), e);
        }
        Ok(m)
    }

    /// Appends `other` as a separate body (no node is shared), prefixing its set names.
    pub fn append(&mut self, other: &Mesh, prefix: &str) {
        let offset = self.nodes.len();
        self.nodes.extend_from_slice(&other.nodes);
        self.elements.extend(other.elements.iter().map(|e| e.map(|n| n + offset)));
        for (name, nodes) in &other.node_sets {
            self.node_sets.entry(format!("{prefix}{name}")).or_default().extend(nodes.iter().map(|n| n + offset));
        }
        for (name, edges) in &other.edge_sets {
            self.edge_sets.entry(format!("{prefix}{name}")).or_default().extend(edges.iter().map(|e| e.map(|n| n + offset)));
        }
    }

    /// Tributary length of each node of an edge set: half the length of its adjacent edges.
    pub fn tributary_lengths(&self, edges: &[[usize; 2]]) -> Vec<(usize, f64)> {
        let mut acc: BTreeMap<usize, f64> = BTreeMap::new();
        for [a, b] in edges {
            let l = (self.nodes[*b] - self.nodes[*a]).norm();
            *acc.entry(*a).or_default() += 0.5 * l;
            *acc.entry(*b).or_default() += 0.5 * l;
        }
        acc.into_iter().collect()
    }

    /// Appends `other`, prefixing its set names with `prefix`, and merges nodes that coincide
    /// within `tol` (hash-grid lookup, so the cost is linear in the node count). Sets of the same
    /// name after prefixing are concatenated.
    pub fn merge(&mut self, other: &Mesh, prefix: &str, tol: f64) {
        let cell = |p: &Vector2<f64>| ((p.x / tol).floor() as i64, (p.y / tol).floor() as i64);
        let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
        for (i, p) in self.nodes.iter().enumerate() {
            grid.entry(cell(p)).or_default().push(i);
        }
        let mut map = Vec::with_capacity(other.nodes.len());
        for p in &other.nodes {
            let (cx, cy) = cell(p);
            let found = (-1..=1)
                .flat_map(|dx| (-1..=1).map(move |dy| (cx + dx, cy + dy)))
                .filter_map(|c| grid.get(&c))
                .flatten()
                .copied()
                .find(|&i| (self.nodes[i] - p).norm() <= tol);
            map.push(found.unwrap_or_else(|| {
                self.nodes.push(*p);
                self.nodes.len() - 1
            }));
        }
        self.elements.extend(other.elements.iter().map(|e| e.map(|n| map[n])));
        for (name, nodes) in &other.node_sets {
            let set = self.node_sets.entry(format!("{prefix}{name}")).or_default();
            for n in nodes {
                if !set.contains(&map[*n]) {
                    set.push(map[*n]);
                }
            }
        }
        for (name, edges) in &other.edge_sets {
            self.edge_sets.entry(format!("{prefix}{name}")).or_default().extend(edges.iter().map(|e| e.map(|n| map[n])));
        }
    }

    pub fn node_set(&self, name: &str) -> Result<&[usize], MeshError> {
        self.node_sets.get(name).map(|v| v.as_slice()).ok_or_else(|| MeshError::UnknownNodeSet(name.into()))
    }

    pub fn edge_set(&self, name: &str) -> Result<&[[usize; 2]], MeshError> {
        self.edge_sets.get(name).map(|v| v.as_slice()).ok_or_else(|| MeshError::UnknownEdgeSet(name.into()))
    }

    pub fn element_coordinates(&self, e: usize) -> [Vector2<f64>; 4] {
        self.elements[e].map(|n| self.nodes[n])
    }

    /// Every element must have positive area at all its Gauss points.
    pub fn check(&self) -> Result<(), MeshError> {
        for e in 0..self.elements.len() {
            if super::quadrature::Q4Geometry::new(&self.element_coordinates(e)).is_none() {
                return Err(MeshError::BadElement(e));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometric_spacing_has_requested_ratio() {
        let p = Spacing::Geometric { ratio: 4.0 }.positions(5);
        let h: Vec<f64> = p.windows(2).map(|w| w[1] - w[0]).collect();
        assert!((h[4] / h[0] - 4.0).abs() < 1e-12);
        assert!((p[5] - 1.0).abs() < 1e-15 && p[0] == 0.0);
        let q = Spacing::TowardPoint { at: 0.5, ratio: 3.0 }.positions(8);
        let hq: Vec<f64> = q.windows(2).map(|w| w[1] - w[0]).collect();
        assert!((hq[3] - hq[4]).abs() < 1e-12 && (hq[0] / hq[3] - 3.0).abs() < 1e-12);
    }

    #[test]
    fn rectangle_sets_and_edge_orientation() {
        let m = Mesh::rectangle(Vector2::zeros(), 10.0, 5.0, 10, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
        assert_eq!(m.nodes.len(), 33);
        assert_eq!(m.elements.len(), 20);
        assert_eq!(m.node_set("bottom").unwrap().len(), 11);
        // Outward normal (t_y, -t_x) of each bottom edge points down.
        for [a, b] in m.edge_set("bottom").unwrap() {
            let t = m.nodes[*b] - m.nodes[*a];
            assert!(t.x > 0.0 && -t.x < 0.0);
        }
        for [a, b] in m.edge_set("top").unwrap() {
            assert!(m.nodes[*b].x < m.nodes[*a].x);
        }
    }

    #[test]
    fn merging_two_blocks_shares_interface_nodes() {
        let mut a = Mesh::rectangle(Vector2::zeros(), 1.0, 1.0, 2, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
        let b = Mesh::rectangle(Vector2::new(1.0, 0.0), 1.0, 1.0, 2, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
        a.merge(&b, "b_", 1e-9);
        assert_eq!(a.nodes.len(), 9 + 9 - 3);
        assert_eq!(a.elements.len(), 8);
        assert_eq!(a.node_set("b_left").unwrap(), a.node_set("right").unwrap());
        a.check().unwrap();
    }
}
