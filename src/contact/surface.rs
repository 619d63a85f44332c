//! Contact surfaces: nodes of deformable meshes or rigid tools, master segment chains with
//! neighbour links, and a bucket grid so that the closest-segment search costs about O(1) per
//! slave node.

use nalgebra::Vector2;

/// How far, relative to its length, a master chain's end segment is taken to continue past a
/// free end: a slave node that slides exactly to the end of a surface, or overhangs it by
/// round-off or Poisson expansion, does not flip between open and closed.
pub const FREE_END_EXTENSION: f64 = 1e-2;

/// A node taking part in contact: a mesh node (with dofs) or a node of rigid tool `tool`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum NodeRef {
    Mesh(usize),
    Rigid { tool: usize, node: usize },
}

/// Straight segments [a, b] with the master body on the left of a -> b, linked to their
/// neighbours through shared nodes (chains may be open or closed, several per surface).
#[derive(Clone, Debug, PartialEq)]
pub struct MasterSurface {
    pub segments: Vec<[NodeRef; 2]>,
    next: Vec<Option<usize>>,
    prev: Vec<Option<usize>>,
    /// (start node, segment) and (end node, segment), sorted: walks along the chains.
    by_start: Vec<(NodeRef, usize)>,
    by_end: Vec<(NodeRef, usize)>,
}

impl MasterSurface {
    pub fn new(segments: Vec<[NodeRef; 2]>) -> Self {
        let n = segments.len();
        let (mut next, mut prev) = (vec![None; n], vec![None; n]);
        let mut by_start: Vec<(NodeRef, usize)> = segments.iter().enumerate().map(|(i, s)| (s[0], i)).collect();
        by_start.sort();
        let mut by_end: Vec<(NodeRef, usize)> = segments.iter().enumerate().map(|(i, s)| (s[1], i)).collect();
        by_end.sort();
        for (i, s) in segments.iter().enumerate() {
            if let Ok(k) = by_start.binary_search_by(|(node, _)| node.cmp(&s[1])) {
                let j = by_start[k].1;
                next[i] = Some(j);
                prev[j] = Some(i);
            }
        }
        MasterSurface { segments, next, prev, by_start, by_end }
    }

    /// The node `shift` nodes further along its chain (back for a negative shift); `None` if
    /// `node` is not on this surface or the chain ends before.
    pub fn node_along(&self, node: NodeRef, shift: isize) -> Option<NodeRef> {
        let find = |list: &[(NodeRef, usize)], n: NodeRef| list.binary_search_by(|(m, _)| m.cmp(&n)).ok().map(|k| list[k].1);
        if shift == 0 {
            return (find(&self.by_start, node).is_some() || find(&self.by_end, node).is_some()).then_some(node);
        }
        let mut n = node;
        for _ in 0..shift.unsigned_abs() {
            n = if shift > 0 { self.segments[find(&self.by_start, n)?][1] } else { self.segments[find(&self.by_end, n)?][0] };
        }
        Some(n)
    }

    pub fn next(&self, s: usize) -> Option<usize> {
        self.next[s]
    }

    pub fn prev(&self, s: usize) -> Option<usize> {
        self.prev[s]
    }

    pub fn nodes(&self) -> impl Iterator<Item = NodeRef> + '_ {
        self.segments.iter().flatten().copied()
    }
}

/// Closest segment to a point: index, convective coordinate on that segment's line and the
/// distance to the segment (clamped point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    pub segment: usize,
    pub xi: f64,
    pub distance: f64,
}

/// Uniform bucket grid over segment bounding boxes, rebuilt in place each evaluation
/// (sorted (cell, segment) entries: no allocation once warmed up).
#[derive(Clone, Debug, Default)]
pub struct SegmentGrid {
    cell: f64,
    entries: Vec<((i64, i64), u32)>,
}

impl SegmentGrid {
    /// Indexes segments with end points `ends[s]`, each box inflated by `radius`.
    pub fn rebuild(&mut self, ends: &[[Vector2<f64>; 2]], radius: f64) {
        self.entries.clear();
        let longest = ends.iter().map(|[a, b]| (b - a).norm()).fold(0.0, f64::max);
        self.cell = (longest + 2.0 * radius).max(1e-12);
        for (s, [a, b]) in ends.iter().enumerate() {
            let lo = a.inf(b).add_scalar(-radius);
            let hi = a.sup(b).add_scalar(radius);
            let (i0, j0) = self.key(&lo);
            let (i1, j1) = self.key(&hi);
            for i in i0..=i1 {
                for j in j0..=j1 {
                    self.entries.push(((i, j), s as u32));
                }
            }
        }
        self.entries.sort_unstable();
    }

    fn key(&self, p: &Vector2<f64>) -> (i64, i64) {
        ((p.x / self.cell).floor() as i64, (p.y / self.cell).floor() as i64)
    }

    /// Every segment whose inflated box shares a cell with the box [lo, hi], each once, sorted.
    pub fn candidates(&self, lo: &Vector2<f64>, hi: &Vector2<f64>, out: &mut Vec<usize>) {
        out.clear();
        let (i0, j0) = self.key(lo);
        let (i1, j1) = self.key(hi);
        for i in i0..=i1 {
            for j in j0..=j1 {
                let start = self.entries.partition_point(|(k, _)| *k < (i, j));
                out.extend(self.entries[start..].iter().take_while(|(k, _)| *k == (i, j)).map(|(_, s)| *s as usize));
            }
        }
        out.sort_unstable();
        out.dedup();
    }

    /// Closest segment within `radius` of `p`, if any. Ties (a concave corner) go to the lower
    /// index, so the choice is deterministic.
    pub fn closest(&self, p: &Vector2<f64>, ends: &[[Vector2<f64>; 2]], radius: f64) -> Option<Closest> {
        let key = self.key(p);
        let start = self.entries.partition_point(|(k, _)| *k < key);
        let mut best: Option<Closest> = None;
        for (k, s) in &self.entries[start..] {
            if *k != key {
                break;
            }
            let [a, b] = ends[*s as usize];
            let t = b - a;
            let xi = (p - a).dot(&t) / t.norm_squared();
            let q = a + t * xi.clamp(0.0, 1.0);
            let distance = (p - q).norm();
            if distance <= radius && best.is_none_or(|c| distance < c.distance) {
                best = Some(Closest { segment: *s as usize, xi, distance });
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chain(points: &[[f64; 2]]) -> (MasterSurface, Vec<[Vector2<f64>; 2]>) {
        let segs = (0..points.len() - 1).map(|i| [NodeRef::Rigid { tool: 0, node: i }, NodeRef::Rigid { tool: 0, node: i + 1 }]).collect();
        let ends = (0..points.len() - 1).map(|i| [Vector2::from(points[i]), Vector2::from(points[i + 1])]).collect();
        (MasterSurface::new(segs), ends)
    }

    #[test]
    fn node_along_walks_the_chain_both_ways_and_stops_at_its_ends() {
        let (m, _) = chain(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]]);
        let n = |i: usize| NodeRef::Rigid { tool: 0, node: i };
        assert_eq!(m.node_along(n(1), 2), Some(n(3)));
        assert_eq!(m.node_along(n(3), -3), Some(n(0)));
        assert_eq!(m.node_along(n(2), 0), Some(n(2)));
        // Past an end of the open chain, and a node that is not on the surface.
        assert_eq!(m.node_along(n(2), 2), None);
        assert_eq!(m.node_along(n(0), -1), None);
        assert_eq!(m.node_along(n(7), 0), None);
        assert_eq!(m.node_along(n(7), 1), None);
    }

    #[test]
    fn neighbours_are_linked_through_shared_nodes() {
        let (m, _) = chain(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]);
        assert_eq!(m.next(0), Some(1));
        assert_eq!(m.prev(1), Some(0));
        assert_eq!(m.next(1), None);
        assert_eq!(m.prev(0), None);
    }

    #[test]
    fn grid_search_finds_the_closest_segment_like_brute_force() {
        // A bent chain with convex and concave corners; compare with an exhaustive search.
        let pts: Vec<[f64; 2]> = (0..40).map(|i| {
            let x = i as f64 * 0.5;
            [x, (x * 0.7).sin()]
        }).collect();
        let (_, ends) = chain(&pts);
        let mut grid = SegmentGrid::default();
        grid.rebuild(&ends, 0.3);
        for k in 0..400 {
            let p = Vector2::new(k as f64 * 0.049, ((k * 37) % 100) as f64 * 0.02 - 1.0);
            let found = grid.closest(&p, &ends, 0.3);
            let brute = ends
                .iter()
                .enumerate()
                .map(|(s, [a, b])| {
                    let t = b - a;
                    let xi = ((p - a).dot(&t) / t.norm_squared()).clamp(0.0, 1.0);
                    (s, (p - (a + t * xi)).norm())
                })
                .filter(|(_, d)| *d <= 0.3)
                .min_by(|x, y| x.1.partial_cmp(&y.1).unwrap());
            match (found, brute) {
                (Some(f), Some((_, d))) => assert!((f.distance - d).abs() < 1e-14),
                (None, None) => {}
                other => panic!("{p}: {other:?}"),
            }
        }
    }
}
