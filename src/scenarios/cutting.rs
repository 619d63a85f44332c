//! Report §3.4, the cutting test: a sheet sheared between two rigid tools that leave a clearance
//! between their cutting edges.
//!
//! Geometry (x to the right, y up, mm): the sheet, thickness t, lies on y = 0…t from x = 0 to
//! x = L (7 × 0.5 mm in the report), stress free, with symmetry conditions on both ends
//! (u_x = 0 at x = 0 and x = L). The lower tool (the die) is fixed under the sheet's right part:
//! its top face is y = 0 from x = L/2 + c/2 to L, its cutting edge at (L/2 + c/2, 0) and its
//! flank goes down from the edge. The upper tool (the punch) sits on the left part: its bottom
//! face is y = t from x = 0 to L/2 − c/2, its edge at (L/2 − c/2, t) and its flank goes up. With
//! the report's c = 0.05 mm (10 % of the thickness) each tool is 3.475 mm long. Time is the load
//! parameter: on [0, 1] the punch goes down by `punch_travel` (displacement control).
//!
//! The tools are rigid slave surfaces (their wear is a slave-node history), the sheet's top and
//! bottom surfaces the masters. Each tool is a polyline: the face, the edge (sharp, or an arc of
//! `edge_radius`) and the flank, with segments graded geometrically from `tool_edge_segment` at
//! the edge (finer than the sheet's elements there, as node to segment wants the slave side).
//! The sheet's mesh is uniform in the cutting zone (`fine_zone_width` about x = L/2, elements of
//! `fine_element_length`) and graded geometrically from there to both ends.

use nalgebra::{Matrix2, Vector2};
use serde::{Deserialize, Serialize};

use crate::contact::{ContactDiscretization, ContactPair, ContactParameters, ContactPointState, ContactStatus, FreeCoordinate, FrictionLaw, MasterSurface, NodeRef, RigidMotion, RigidTool, SlaveNode};
use crate::fe::quadrature::{q4_shape_derivatives, GAUSS_2X2};
use crate::fe::{Formulation, Mesh, Spacing};
use crate::material::J2Plasticity;
use crate::model::{Amplitude, Dirichlet, Model};
use crate::solver::{IncrementRecord, NewtonSettings, NewtonSolver, Predictor, ProblemError, SolverError, StepControl};

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CuttingConfig {
    /// The sheet spans x from 0 to `sheet_length` [mm].
    pub sheet_length: f64,
    pub sheet_thickness: f64,
    /// Elements through the thickness (uniform).
    pub sheet_layers: usize,
    /// Horizontal distance between the two cutting edges [mm] (the report: 0.05, 10 % of t).
    pub clearance: f64,
    /// Width of the uniformly meshed cutting zone, centred on x = L/2 [mm].
    pub fine_zone_width: f64,
    /// Element length along x in the cutting zone [mm].
    pub fine_element_length: f64,
    /// Elements along x on each side of the cutting zone, graded geometrically from the fine
    /// length at the zone to the sheet's end.
    pub coarse_elements: usize,
    /// Element size at the tools' edges [mm]; 0: no local refinement. Where > 0, the elements
    /// shrink to it along x between the two edges and `edge_zone` beyond each, and the layers
    /// to it at the sheet's two surfaces, each growing back by `EDGE_GRADING` per unit of
    /// distance to the fine length (x) and to t / `sheet_layers` (y).
    pub edge_element_length: f64,
    /// Width of the refined band beyond each edge along x [mm].
    pub edge_zone: f64,
    /// Radius of each tool's cutting edge [mm]; 0: sharp (the report).
    pub edge_radius: f64,
    /// Segments of each tool's face, and of its flank; the arc of a rounded edge has
    /// `edge_segments` more.
    pub tool_face_segments: usize,
    pub tool_flank_segments: usize,
    pub edge_segments: usize,
    /// Length of each tool's flank, away from the sheet [mm].
    pub flank_length: f64,
    /// Length of the tools' face and flank segments next to the edge [mm].
    pub tool_edge_segment: f64,
    /// Downward travel of the punch [mm] (the report: 0.1, 20 % of t).
    pub punch_travel: f64,
    /// Whether the hold-down pad is modelled: a rigid tool under the sheet's left part, the
    /// punch's profile mirrored (face y = 0 from x = 0 to the punch's edge, the same rounded
    /// edge, flank down), free to move in y and pressed up against the sheet by `pad_force`.
    /// Off by default, as the report has no pad. An idle pad (force 0) only follows the sheet,
    /// but its contact at zero force opens and closes from one iteration to the next: the
    /// default run takes 9.9 Newton iterations per increment with it against 3.4 without
    /// (measured with `bench -- cutting`).
    pub hold_down_pad: bool,
    /// Force of the pad on the sheet, upward [N/mm], held from the start of the stroke
    /// (the FMU's input `blank_holder_force` sets it per step instead).
    pub pad_force: f64,
    pub material: J2Plasticity,
    pub formulation: Formulation,
    pub contact: ContactParameters,
    pub newton: NewtonSettings,
    /// Increments of the punch travel (the solver may cut back below them).
    pub steps: usize,
}

impl Default for CuttingConfig {
    fn default() -> Self {
        CuttingConfig {
            sheet_length: 7.0,
            sheet_thickness: 0.5,
            sheet_layers: 25,
            clearance: 0.05,
            fine_zone_width: 0.4,
            fine_element_length: 0.01,
            coarse_elements: 8,
            edge_element_length: 0.0,
            edge_zone: 0.02,
            edge_radius: 0.005,
            tool_face_segments: 90,
            tool_flank_segments: 30,
            edge_segments: 4,
            flank_length: 0.3,
            tool_edge_segment: 0.0025,
            punch_travel: 0.1,
            hold_down_pad: false,
            pad_force: 0.0,
            material: J2Plasticity::default(),
            formulation: Formulation::MixedQ1P0,
            // The report's ratio of 100 (its 5e14 / 5e12 Pa/m), at the size where the edge's wear
            // no longer depends on them: the sheet presses on the 5 µm arc with several GPa, and
            // at 1e7 / 1e5 N/mm³ the arc's nodes sank 0.6 µm into the sheet and the tangential
            // spring held up to 4 µm of the sliding as stick, which then wore nothing (the
            // largest wear rose 2.2 times from 1e7 to 3e8, then 6 % more to 1e9; the wear over
            // 20 µm of the edge by 2.8 %, the punch force by 0.1 %: docs/cutting.md).
            // mu = 0.144 − 0.666e-3·alpha with alpha in kN/mm, i.e. a1 = −6.66e-7 mm/N.
            contact: ContactParameters {
                penalty_normal: 3e8,
                penalty_tangential: 3e6,
                friction: FrictionLaw { mu0: 0.144, ..Default::default() },
                wear_coefficient: crate::contact::pair::TOOL_STEEL_K_OVER_H,
                wear_multiplier: 1.0,
                search_radius: 0.1,
                discretization: ContactDiscretization::NodeToSegment,
                master_smoothing: false,
            },
            // Newton starts each increment from the last one extrapolated: the punch's steady
            // travel makes that guess 3.6 times cheaper to converge from (3.4 Newton iterations
            // per increment against 12.2 from the committed state, the same forces and wear,
            // measured with `bench -- cutting`).
            newton: NewtonSettings { residual_tolerance: 1e-6, max_step: Some(0.002), predictor: Predictor::Extrapolated, ..Default::default() },
            steps: 100,
        }
    }
}

/// Ratio q of a geometric progression of `n` intervals, the first `first` long, that sums to
/// `total` (q >= 1 when total >= n·first).
fn geometric_ratio(first: f64, total: f64, n: usize) -> f64 {
    let sum = |q: f64| if (q - 1.0).abs() < 1e-12 { first * n as f64 } else { first * (q.powi(n as i32) - 1.0) / (q - 1.0) };
    let (mut lo, mut hi) = (1e-3, 10.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if sum(mid) > total {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// How fast the elements grow away from a refined edge: by this much of the distance (so
/// neighbours differ by about this fraction in size).
const EDGE_GRADING: f64 = 0.25;

/// Node positions from `a` to `b` whose spacing follows `size(x)` [mm]: as many intervals as
/// the integral of 1 / size rounds to, at equal steps of that integral.
fn sized_positions(a: f64, b: f64, size: impl Fn(f64) -> f64) -> Vec<f64> {
    const SAMPLES: usize = 20_000;
    let dx = (b - a) / SAMPLES as f64;
    let mut integral = Vec::with_capacity(SAMPLES + 1);
    integral.push(0.0);
    for i in 0..SAMPLES {
        let x = a + (i as f64 + 0.5) * dx;
        integral.push(integral[i] + dx / size(x));
    }
    let total = integral[SAMPLES];
    let n = total.round().max(1.0) as usize;
    let mut k = 0;
    let mut out: Vec<f64> = (0..=n)
        .map(|i| {
            let target = total * i as f64 / n as f64;
            while k + 1 < SAMPLES && integral[k + 1] < target {
                k += 1;
            }
            let f = ((target - integral[k]) / (integral[k + 1] - integral[k])).clamp(0.0, 1.0);
            a + (k as f64 + f) * dx
        })
        .collect();
    (out[0], out[n]) = (a, b);
    out
}

/// Points from `a` to `b` (`n` intervals) whose lengths grow geometrically from `first` at `a`.
fn graded_line(a: Vector2<f64>, b: Vector2<f64>, n: usize, first: f64) -> Vec<Vector2<f64>> {
    let len = (b - a).norm();
    let q = geometric_ratio(first.min(len / n as f64), len, n);
    let mut s = vec![0.0];
    let mut h = 1.0;
    for _ in 0..n {
        s.push(s.last().unwrap() + h);
        h *= q;
    }
    let total = *s.last().unwrap();
    s.iter().map(|v| a + (b - a) * (v / total)).collect()
}

impl CuttingConfig {
    pub fn from_json(text: &str) -> Result<Self, serde_json::Error> {
        serde_json::from_str(text)
    }

    pub fn step_control(&self) -> StepControl {
        let dt = 1.0 / self.steps.max(1) as f64;
        StepControl { initial_increment: dt, max_increment: dt, min_increment: 1e-7, easy_iterations: 10, ..Default::default() }
    }

    /// x of the punch's edge and of the die's edge.
    pub fn edges_x(&self) -> [f64; 2] {
        [0.5 * (self.sheet_length - self.clearance), 0.5 * (self.sheet_length + self.clearance)]
    }

    /// Length of each tool along the sheet (the report: 3.475 mm).
    pub fn tool_length(&self) -> f64 {
        self.edges_x()[0]
    }

    pub fn validate(&self) -> Result<(), ProblemError> {
        let bad = |m: &str| Err(ProblemError::Other(format!("cutting: {m}")));
        let positive = [self.sheet_length, self.sheet_thickness, self.clearance, self.fine_zone_width, self.fine_element_length, self.flank_length, self.tool_edge_segment];
        if !positive.iter().all(|v| v.is_finite() && *v > 0.0) {
            return bad("sizes must be finite and > 0");
        }
        if self.sheet_layers == 0 || self.sheet_layers > 200 || self.coarse_elements == 0 || self.coarse_elements > 1000 {
            return bad("sheet_layers must lie in 1..=200 and coarse_elements in 1..=1000");
        }
        if self.fine_zone_width / self.fine_element_length > 5000.0 {
            return bad("more than 5000 elements across the cutting zone");
        }
        let he = self.edge_element_length;
        if !(he.is_finite() && self.edge_zone.is_finite() && self.edge_zone >= 0.0 && (he == 0.0 || (he >= 1e-4 && he <= self.fine_element_length))) {
            return bad("edge_element_length must be 0 (off) or lie in [1e-4 mm, fine_element_length], edge_zone >= 0");
        }
        if self.clearance >= self.fine_zone_width || self.fine_zone_width >= self.sheet_length {
            return bad("the cutting zone must hold the clearance and lie within the sheet");
        }
        if self.tool_face_segments == 0 || self.tool_flank_segments == 0 || self.tool_face_segments + self.tool_flank_segments + self.edge_segments > 10_000 {
            return bad("tool face and flank need >= 1 segment, at most 10000 in all");
        }
        if !(self.edge_radius.is_finite() && self.edge_radius >= 0.0 && self.edge_radius < 0.5 * self.flank_length.min(self.tool_length())) {
            return bad("edge_radius must lie in [0, flank_length / 2)");
        }
        if self.edge_radius > 0.0 && (self.edge_segments == 0 || self.edge_segments % 2 != 0) {
            return bad("a rounded edge needs an even number of edge_segments");
        }
        if !(self.punch_travel.is_finite() && self.punch_travel >= 0.0 && self.punch_travel < self.sheet_thickness) {
            return bad("punch_travel must lie in [0, sheet_thickness)");
        }
        if !(self.pad_force.is_finite() && self.pad_force >= 0.0) || (self.pad_force > 0.0 && !self.hold_down_pad) {
            return bad("pad_force must be finite and >= 0, and needs hold_down_pad");
        }
        if self.steps == 0 || self.steps > 1_000_000 {
            return bad("steps must lie in 1..=1e6");
        }
        self.contact.validate().map_err(|e| ProblemError::Other(e.to_string()))?;
        self.material.validate()?;
        self.newton.validate().map_err(ProblemError::Other)?;
        Ok(())
    }

    /// The sheet's node positions along x (fine zone uniform, graded to both ends).
    fn x_positions(&self) -> Vec<f64> {
        let (l, w) = (self.sheet_length, self.fine_zone_width);
        let n_fine = (w / self.fine_element_length).round().max(1.0) as usize;
        let h = w / n_fine as f64;
        let (xa, xb) = (0.5 * (l - w), 0.5 * (l + w));
        // Left: from x_a down to 0, growing from h.
        let left = graded_line(Vector2::new(xa, 0.0), Vector2::new(0.0, 0.0), self.coarse_elements, h);
        let mut x: Vec<f64> = left.iter().rev().map(|p| p.x).collect();
        x[0] = 0.0;
        let he = self.edge_element_length;
        if he > 0.0 {
            let [xp, xd] = self.edges_x();
            let (lo, hi) = (xp - self.edge_zone, xd + self.edge_zone);
            let size = |v: f64| (he + EDGE_GRADING * (lo - v).max(v - hi).max(0.0)).min(h);
            x.extend(&sized_positions(xa, xb, size)[1..]);
        } else {
            x.extend((1..=n_fine).map(|i| xa + h * i as f64));
        }
        let right = graded_line(Vector2::new(xb, 0.0), Vector2::new(l, 0.0), self.coarse_elements, h);
        x.extend(right[1..].iter().map(|p| p.x));
        *x.last_mut().unwrap() = l;
        x
    }

    /// The sheet's node positions through the thickness: uniform layers, or refined to
    /// `edge_element_length` at both surfaces.
    fn y_positions(&self) -> Vec<f64> {
        let (t, he) = (self.sheet_thickness, self.edge_element_length);
        let layer = t / self.sheet_layers as f64;
        if he > 0.0 {
            sized_positions(0.0, t, |y| (he + EDGE_GRADING * y.min(t - y)).min(layer))
        } else {
            (0..=self.sheet_layers).map(|j| layer * j as f64).collect()
        }
    }

    /// A tool's profile, walked with its material on the left: `face_start` to the edge along
    /// the face, round the edge, then `flank_length` along the flank. `face_dir` and `flank_dir`
    /// are unit vectors of the walk. Returns the points and the index of the edge point (the
    /// sharp corner, or the middle of the arc).
    fn tool_profile(&self, face_start: Vector2<f64>, edge: Vector2<f64>, face_dir: Vector2<f64>, flank_dir: Vector2<f64>) -> (Vec<Vector2<f64>>, usize) {
        let r = self.edge_radius;
        let face_end = edge - face_dir * r;
        let mut pts = graded_line(face_end, face_start, self.tool_face_segments, self.tool_edge_segment);
        pts.reverse();
        let mut edge_index = pts.len() - 1;
        if r > 0.0 {
            // The arc's centre is r inside the tool from the face and from the flank.
            let center = face_end + flank_dir * r;
            let a0 = face_end - center;
            let a1 = (edge + flank_dir * r) - center;
            let th0 = a0.y.atan2(a0.x);
            let mut dth = a1.y.atan2(a1.x) - th0;
            if dth > std::f64::consts::PI {
                dth -= 2.0 * std::f64::consts::PI;
            } else if dth < -std::f64::consts::PI {
                dth += 2.0 * std::f64::consts::PI;
            }
            for i in 1..=self.edge_segments {
                let th = th0 + dth * i as f64 / self.edge_segments as f64;
                pts.push(center + Vector2::new(th.cos(), th.sin()) * r);
            }
            edge_index += self.edge_segments / 2;
        }
        let flank_start = edge + flank_dir * r;
        let flank = graded_line(flank_start, flank_start + flank_dir * (self.flank_length - r), self.tool_flank_segments, self.tool_edge_segment);
        pts.extend_from_slice(&flank[1..]);
        (pts, edge_index)
    }
}

/// The two tools, in the order of the outputs.
pub const TOOLS: [&str; 2] = ["punch", "die"];

/// Where the outputs are read in the model.
#[derive(Clone, Debug)]
pub struct CuttingLayout {
    pub config: CuttingConfig,
    /// Rigid tool and contact pair of the punch and of the die (order of `TOOLS`).
    pub tools: [usize; 2],
    pub pairs: [usize; 2],
    /// Each tool's slave nodes' signed distance from its cutting edge along the profile
    /// (reference): negative on the face, positive on the flank [mm].
    pub edge_distance: [Vec<f64>; 2],
    /// Sheet nodes of the left and right ends (the symmetry planes).
    pub left: Vec<usize>,
    pub right: Vec<usize>,
    /// Rigid tool and contact pair of the hold-down pad, if modelled; its height is the tool's
    /// free coordinate 0.
    pub pad: Option<(usize, usize)>,
}

/// Outputs in solver units (mm, N/mm, MPa).
#[derive(Clone, Debug, PartialEq)]
pub struct CuttingOutputs {
    pub time: f64,
    /// The punch's travel downward [mm].
    pub punch_travel: f64,
    /// Force of the punch on the sheet, downward positive [N/mm] (the vertical reaction on the
    /// upper tool).
    pub punch_force: f64,
    /// Horizontal force of the sheet on the punch, +x positive [N/mm].
    pub punch_lateral_force: f64,
    /// Force of the sheet on each tool (order of `TOOLS`) [N/mm].
    pub tool_forces: [Vector2<f64>; 2],
    /// Horizontal reactions of the symmetry planes on the sheet, left and right end [N/mm].
    pub end_reactions: [f64; 2],
    /// Force of the sheet on the hold-down pad (downward negative: minus the pad's push in
    /// equilibrium), and the pad's travel downward [mm]; zero without a pad.
    pub pad_force: Vector2<f64>,
    pub pad_travel: f64,
    /// Σ|t_T|·A / Σ t_N·A over both tools' active nodes.
    pub mu_avg: f64,
    /// Largest wear depth on each tool [mm], and the signed distance from the edge of the node
    /// that carries it [mm] (negative on the face, positive on the flank).
    pub max_wear: [(f64, f64); 2],
    /// The same for the unscaled wear measure Σ t_N·γ [N/mm].
    pub max_wear_measure: [(f64, f64); 2],
    pub max_penetration: f64,
    /// Largest normal traction over both tools' slave nodes [MPa].
    pub max_normal_traction: f64,
    /// Smallest det F over the sheet's Gauss points (= det J / det J at the reference for the
    /// bilinear elements): an element inverts where it reaches 0.
    pub min_jacobian_ratio: f64,
    pub tools_states: [Vec<ContactPointState>; 2],
}

pub struct Cutting {
    pub model: Model,
    pub layout: CuttingLayout,
}

fn mesh_err(e: impl std::fmt::Display) -> ProblemError {
    ProblemError::Other(e.to_string())
}

pub fn build(config: &CuttingConfig) -> Result<Cutting, ProblemError> {
    config.validate()?;
    let c = config;
    let (l, t) = (c.sheet_length, c.sheet_thickness);
    let xs = c.x_positions();
    let nx = xs.len() - 1;
    let ys = c.y_positions();
    let ny = ys.len() - 1;
    let mesh = Mesh::structured(nx, ny, Spacing::Uniform, Spacing::Uniform, |s, q| {
        // s and q are uniform in [0, 1]: map them onto the graded positions.
        let i = ((s * nx as f64).round() as usize).min(nx);
        let j = ((q * ny as f64).round() as usize).min(ny);
        Vector2::new(xs[i], ys[j])
    })
    .map_err(mesh_err)?;
    let left = mesh.node_sets["left"].clone();
    let right = mesh.node_sets["right"].clone();
    let bottom = mesh.edge_sets["bottom"].clone();
    let top = mesh.edge_sets["top"].clone();
    let bcs = vec![Dirichlet::fixed(&left, 0), Dirichlet::fixed(&right, 0)];
    let mut model = Model::new(mesh, c.material.clone(), c.formulation, bcs, vec![], vec![])?;

    let [xp, xd] = c.edges_x();
    // Punch: bottom face walked in +x (material above), edge, flank up.
    let (punch_pts, punch_edge) = c.tool_profile(Vector2::new(0.0, t), Vector2::new(xp, t), Vector2::new(1.0, 0.0), Vector2::new(0.0, 1.0));
    // Die: top face walked in −x (material below), edge, flank down.
    let (die_pts, die_edge) = c.tool_profile(Vector2::new(l, 0.0), Vector2::new(xd, 0.0), Vector2::new(-1.0, 0.0), Vector2::new(0.0, -1.0));
    let punch_motion = RigidMotion { displacement: [0.0, -c.punch_travel], amplitude: Amplitude::Ramp };
    // Pad: the punch's profile mirrored in y, walked from the flank's end (material below).
    let pad = c.hold_down_pad.then(|| {
        let (mut pts, edge) = c.tool_profile(Vector2::new(0.0, 0.0), Vector2::new(xp, 0.0), Vector2::new(1.0, 0.0), Vector2::new(0.0, -1.0));
        pts.reverse();
        let edge = pts.len() - 1 - edge;
        ("pad", pts, edge, -1.0, RigidMotion::default(), vec![FreeCoordinate::Translation { component: 1, force: c.pad_force, amplitude: Amplitude::Constant }], &bottom)
    });
    let specs = [("punch", punch_pts, punch_edge, 1.0, punch_motion, vec![], &top), ("die", die_pts, die_edge, 1.0, RigidMotion::default(), vec![], &bottom)];
    let mut tools = [0; 2];
    let mut pairs = [0; 2];
    let mut pad_ids = None;
    let mut edge_distance: [Vec<f64>; 2] = Default::default();
    for (k, (name, pts, edge, sense, motion, free, master_edges)) in specs.into_iter().chain(pad).enumerate() {
        let mut s = vec![0.0];
        for w in pts.windows(2) {
            s.push(s.last().unwrap() + (w[1] - w[0]).norm());
        }
        // Signed distance from the edge, negative along the face (`sense` -1 for a profile walked
        // from its flank).
        let s_edge = s[edge];
        let distance: Vec<f64> = s.iter().map(|v| sense * (v - s_edge)).collect();
        let tool = RigidTool::polyline(name, pts, motion).and_then(|t| t.with_free_coordinates(free)).map_err(mesh_err)?;
        let tributary = tool.tributary_lengths();
        let n_nodes = tool.nodes.len();
        let segments = tool.segments.clone();
        let id = model.add_rigid_tool(tool);
        let edges: Vec<[NodeRef; 2]> = segments.iter().map(|[a, b]| [NodeRef::Rigid { tool: id, node: *a }, NodeRef::Rigid { tool: id, node: *b }]).collect();
        let slaves = (0..n_nodes).map(|i| SlaveNode { node: NodeRef::Rigid { tool: id, node: i }, area: tributary[i] }).collect();
        let master = MasterSurface::new(master_edges.iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect());
        let pair = ContactPair::new(&format!("{name}_on_sheet"), slaves, master, c.contact.clone(), |n| model.node_position(n)).and_then(|p| p.with_slave_surface(&edges)).map_err(mesh_err)?;
        let pair = model.add_contact(pair)?;
        if k < 2 {
            (tools[k], pairs[k], edge_distance[k]) = (id, pair, distance);
        } else {
            pad_ids = Some((id, pair));
        }
    }
    Ok(Cutting { model, layout: CuttingLayout { config: config.clone(), tools, pairs, edge_distance, left, right, pad: pad_ids } })
}

/// Smallest det F over all Gauss points of the model's mesh (committed state).
pub fn min_jacobian_ratio(m: &Model) -> f64 {
    let mut worst = f64::INFINITY;
    for e in 0..m.mesh.elements.len() {
        let nodes = m.mesh.elements[e];
        let x_ref = nodes.map(|n| m.mesh.nodes[n]);
        let x_cur = nodes.map(|n| m.current_position(n));
        for [xi, eta] in GAUSS_2X2 {
            let dn = q4_shape_derivatives(xi, eta);
            let (mut j0, mut j1) = (Matrix2::zeros(), Matrix2::zeros());
            for a in 0..4 {
                j0 += x_ref[a] * dn[a].transpose();
                j1 += x_cur[a] * dn[a].transpose();
            }
            worst = worst.min(j1.determinant() / j0.determinant());
        }
    }
    worst
}

/// Largest depth [mm] of a sheet node inside either tool, from the tools' geometry alone (not the
/// contact's gaps, which are measured at the tools' nodes): the punch fills x <= x_edge,
/// y >= y_edge, the die x >= x_edge, y <= 0, the pad (if any) x <= the punch's x_edge, y <= its
/// height, each with its sharp edge. The contact lets the
/// tools' nodes into the sheet by t_N / eps_N; this says whether the sheet's nodes, which no gap
/// watches, stay out of the tools as well. A rounded edge is taken as the exact arc: its
/// polyline's chords lie inside the arc by up to r (1 − cos(π/4n)) for n segments (1.9 % of r
/// for 4), so there the depth is an upper bound by that much.
pub fn max_sheet_penetration(m: &Model, layout: &CuttingLayout) -> f64 {
    let [xp, xd] = layout.config.edges_x();
    let r = layout.config.edge_radius;
    let time = m.state().time;
    let y_punch = layout.config.sheet_thickness + m.rigid_tools[layout.tools[0]].displacement(time).y;
    let y_die = m.rigid_tools[layout.tools[1]].displacement(time).y;
    // The pad fills x <= x_edge (the punch's), y <= its height.
    let y_pad = layout.pad.map(|(tool, _)| m.tool_coordinates(tool)[0]);
    // Depth inside a tool from a point's distances u to its flank and v to its face (both > 0
    // inside): the nearer of the two, or, where the edge is rounded, into the arc.
    let depth = |u: f64, v: f64| if u < r && v < r { r - ((r - u).powi(2) + (r - v).powi(2)).sqrt() } else { u.min(v) };
    (0..m.mesh.nodes.len())
        .map(|n| {
            let x = m.current_position(n);
            let punch = depth(xp - x.x, x.y - y_punch);
            let die = depth(x.x - xd, y_die - x.y);
            let pad = y_pad.map_or(0.0, |y| depth(xp - x.x, y - x.y));
            punch.max(die).max(pad).max(0.0)
        })
        .fold(0.0, f64::max)
}

/// Mean equivalent plastic strain of the Gauss points whose reference position lies between
/// the two cutting edges (the shear zone), committed state.
pub fn shear_zone_plastic_strain(m: &Model, config: &CuttingConfig) -> f64 {
    let [xa, xb] = config.edges_x();
    let (mut sum, mut n) = (0.0, 0usize);
    for (e, hist) in m.state().history.iter().enumerate() {
        let x_ref = m.mesh.elements[e].map(|k| m.mesh.nodes[k]);
        for (g, [xi, eta]) in GAUSS_2X2.iter().enumerate() {
            let shape = crate::fe::quadrature::q4_shape(*xi, *eta);
            let x: f64 = (0..4).map(|a| shape[a] * x_ref[a].x).sum();
            if x > xa && x < xb {
                sum += hist[g].eps_p;
                n += 1;
            }
        }
    }
    if n > 0 {
        sum / n as f64
    } else {
        0.0
    }
}

/// The shear estimate of the punch force [N/mm]: k (t − travel), the ligament left between the
/// edges sheared at k = sigma_y(eps_p) / √3 (von Mises), with eps_p the shear zone's mean
/// plastic strain (`shear_zone_plastic_strain`).
pub fn shear_estimate(config: &CuttingConfig, eps_p: f64, punch_travel: f64) -> f64 {
    config.material.hardening.evaluate(eps_p).0 / 3f64.sqrt() * (config.sheet_thickness - punch_travel)
}

impl CuttingLayout {
    pub fn outputs(&self, m: &Model) -> CuttingOutputs {
        let mut max_tn = 0.0f64;
        let mut max_wear = [(0.0, 0.0); 2];
        let mut max_measure = [(0.0, 0.0); 2];
        for (k, &p) in self.pairs.iter().enumerate() {
            let pair = &m.contacts()[p];
            for (i, st) in pair.states().iter().enumerate() {
                if st.status != ContactStatus::Open {
                    max_tn = max_tn.max(st.t_n);
                }
                if st.wear > max_wear[k].0 {
                    max_wear[k] = (st.wear, self.edge_distance[k][i]);
                }
                if st.wear_measure > max_measure[k].0 {
                    max_measure[k] = (st.wear_measure, self.edge_distance[k][i]);
                }
            }
        }
        let time = m.state().time;
        let forces = self.tools.map(|k| m.state().tool_forces[k]);
        let (pad_force, pad_travel) = self.pad.map_or((Vector2::zeros(), 0.0), |(tool, _)| (m.state().tool_forces[tool], -m.tool_coordinates(tool)[0]));
        CuttingOutputs {
            time,
            punch_travel: -m.rigid_tools[self.tools[0]].displacement(time).y,
            punch_force: forces[0].y,
            punch_lateral_force: forces[0].x,
            tool_forces: forces,
            // The reaction on a held end is the force of the symmetry plane on the sheet.
            end_reactions: [-m.reaction(&self.left, 0), -m.reaction(&self.right, 0)],
            pad_force,
            pad_travel,
            mu_avg: m.mu_avg(&self.pairs),
            max_wear,
            max_wear_measure: max_measure,
            max_penetration: m.state().max_penetration,
            max_normal_traction: max_tn,
            min_jacobian_ratio: min_jacobian_ratio(m),
            tools_states: self.pairs.map(|k| m.contact_states(k).to_vec()),
        }
    }
}

impl Cutting {
    /// Runs the punch travel in `steps` increments, calling `observe` after every committed
    /// increment.
    pub fn run(&mut self, observe: impl FnMut(&Model, CuttingOutputs, &IncrementRecord)) -> Result<Vec<IncrementRecord>, SolverError> {
        let mut solver = NewtonSolver::new(self.layout.config.newton.clone());
        self.run_with(&mut solver, observe)
    }

    /// `run` with the caller's solver (whose timings the benchmark reads).
    pub fn run_with(&mut self, solver: &mut NewtonSolver, observe: impl FnMut(&Model, CuttingOutputs, &IncrementRecord)) -> Result<Vec<IncrementRecord>, SolverError> {
        let phases = [(1.0, self.layout.config.step_control())];
        let layout = &self.layout;
        super::run_phases(&mut self.model, solver, &phases, |m| layout.outputs(m), observe)
    }

    pub fn outputs(&self) -> CuttingOutputs {
        self.layout.outputs(&self.model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A coarser mesh and a short program: 0.01 mm of travel in 4 steps.
    fn short() -> CuttingConfig {
        CuttingConfig { sheet_layers: 10, fine_zone_width: 0.3, fine_element_length: 0.02, coarse_elements: 6, punch_travel: 0.01, steps: 4, newton: NewtonSettings { residual_tolerance: 1e-9, ..CuttingConfig::default().newton }, ..Default::default() }
    }

    #[test]
    fn resource_file_is_the_default_configuration() {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/cutting.json")).unwrap();
        assert_eq!(CuttingConfig::from_json(&text).unwrap(), CuttingConfig::default());
    }

    #[test]
    fn default_geometry_is_the_reports() {
        let c = CuttingConfig::default();
        assert!((c.tool_length() - 3.475).abs() < 1e-12);
        let cut = build(&c).unwrap();
        let m = &cut.model;
        let elements = m.mesh.elements.len();
        let [xa, xb] = [0.5 * (c.sheet_length - c.fine_zone_width), 0.5 * (c.sheet_length + c.fine_zone_width)];
        let fine = m.mesh.elements.iter().filter(|e| {
            let x = 0.25 * e.iter().map(|n| m.mesh.nodes[*n].x).sum::<f64>();
            x > xa && x < xb
        }).count();
        println!("{elements} elements, {fine} in the cutting zone; tool nodes {} / {}", m.rigid_tools[0].nodes.len(), m.rigid_tools[1].nodes.len());
        for tool in &m.rigid_tools {
            assert_eq!(tool.segments.len(), c.tool_face_segments + c.tool_flank_segments + c.edge_segments);
        }
        // The edge's arc is centred r inside the corner of the punch's face and flank at
        // (3.475, 0.5) and of the die's at (3.525, 0); its middle node is the edge (s = 0).
        let r = c.edge_radius;
        for (k, corner, inward) in [(0, Vector2::new(3.475, 0.5), Vector2::new(-1.0, 1.0)), (1, Vector2::new(3.525, 0.0), Vector2::new(1.0, -1.0))] {
            let i = cut.layout.edge_distance[k].iter().position(|d| *d == 0.0).unwrap();
            let centre = corner + inward * r;
            assert!(((m.rigid_tools[k].nodes[i] - centre).norm() - r).abs() < 1e-12, "edge node on the arc");
            assert!(((m.rigid_tools[k].nodes[i] - centre).normalize() + inward.normalize()).norm() < 1e-9, "edge node in the arc's middle");
        }
    }

    #[test]
    fn cutting_forces_balance_no_element_inverts_and_no_sheet_node_enters_a_tool() {
        // The sheet's free body: the symmetry planes carry x forces only, so the punch's force
        // must come out at the die (y), and the tools' x forces must balance the ends' reactions.
        // Newton stops at 1e-9 of the force scale: the balance is checked at 1e-6 of the punch force.
        let mut cut = build(&short()).unwrap();
        let mut worst = 0.0f64;
        let mut worst_x = 0.0f64;
        let mut min_j = f64::INFINITY;
        let mut increments = 0;
        // The issue: the largest penetration <= 1.01 t_N / eps_N at every step. The tools' nodes
        // enter the sheet by exactly t_N / eps_N (the penalty law); the sheet's nodes, which no gap
        // watches, are checked from the tools' geometry (`max_sheet_penetration`).
        let layout = cut.layout.clone();
        let eps_n = layout.config.contact.penalty_normal;
        let mut worst_sheet = 0.0f64;
        cut.run(|m, o, _| {
            let sheet = max_sheet_penetration(m, &layout);
            assert!(sheet <= 1.01 * o.max_normal_traction / eps_n, "a sheet node {sheet:e} mm inside a tool, t_N/eps_N {:e} mm", o.max_normal_traction / eps_n);
            worst_sheet = worst_sheet.max(sheet * eps_n / o.max_normal_traction.max(1e-300));
            let scale = o.punch_force.abs().max(1e-9);
            worst = worst.max((o.tool_forces[0].y + o.tool_forces[1].y + o.pad_force.y).abs() / scale);
            worst_x = worst_x.max((o.tool_forces[0].x + o.tool_forces[1].x + o.pad_force.x - o.end_reactions[0] - o.end_reactions[1]).abs() / scale);
            min_j = min_j.min(o.min_jacobian_ratio);
            increments += 1;
        })
        .unwrap();
        let o = cut.outputs();
        println!("{increments} increments; punch {:.3} N/mm, lateral {:.3} N/mm, die {:?}, ends {:?}; worst imbalance y {worst:.2e}, x {worst_x:.2e}; min det F {min_j:.4}; penetration {:.2e} mm; sheet node in a tool at worst {worst_sheet:.3} x t_N/eps_N", o.punch_force, o.punch_lateral_force, o.tool_forces[1], o.end_reactions, o.max_penetration);
        assert!((o.punch_travel - 0.01).abs() < 1e-12);
        assert!(o.punch_force > 1.0, "the punch presses on the sheet");
        assert!(worst < 1e-6, "y imbalance {worst:e}");
        assert!(worst_x < 1e-6, "x imbalance {worst_x:e}");
        assert!(min_j > 0.0, "an element inverted: det F {min_j}");
    }

    #[test]
    fn hold_down_pad_at_zero_force_changes_nothing_and_its_push_comes_out_at_the_punch() {
        let run = |config: CuttingConfig| {
            let mut cut = build(&config).unwrap();
            let mut worst = 0.0f64;
            cut.run(|_, o, _| worst = worst.max((o.tool_forces[0].y + o.tool_forces[1].y + o.pad_force.y).abs() / o.punch_force.abs().max(1e-9))).unwrap();
            (cut.outputs(), worst)
        };
        // In 10 steps neither run cuts back, so both take the same increments: friction and
        // plasticity depend on the path, and in 4 steps the two cut back differently (7 and 8
        // increments), which moved the punch force by 2e-5 (measured).
        let (bare, _) = run(CuttingConfig { steps: 10, ..short() });
        let (idle, _) = run(CuttingConfig { hold_down_pad: true, steps: 10, ..short() });
        // At zero force the pad only follows the sheet: what holds it is the free coordinate's
        // spring, 2e-4 N/mm per mm of travel, and its contact then carries no more than that.
        // The punch force must agree to Newton's tolerance (1e-9 of the force scale, here
        // taken as 1e-7 of the punch force) with the run without a pad.
        println!("punch force without pad {:.9} N/mm, with an idle pad {:.9} N/mm (pad force {:.2e}, travel {:.2e} mm)", bare.punch_force, idle.punch_force, idle.pad_force.y, idle.pad_travel);
        assert!((bare.punch_force - idle.punch_force).abs() < 1e-7 * bare.punch_force, "{} against {}", bare.punch_force, idle.punch_force);
        assert!(idle.pad_force.norm() < 1e-6);
        // Pressed with 20 N/mm, the pad holds the sheet up against the punch: the sheet's free
        // body (its ends carry x forces only) gives punch = die + pad in y, and the pad's force is
        // the one applied (its free coordinate is in equilibrium), both to Newton's tolerance.
        let (pressed, worst) = run(CuttingConfig { hold_down_pad: true, pad_force: 20.0, ..short() });
        println!("pad 20 N/mm: punch {:.4} N/mm, die {:.4} N/mm, pad {:.4} N/mm, pad travel {:.5} mm, worst y imbalance {worst:.1e}", pressed.punch_force, pressed.tool_forces[1].y, pressed.pad_force.y, pressed.pad_travel);
        assert!((pressed.pad_force.y + 20.0).abs() < 1e-6 * pressed.punch_force, "pad force {}", pressed.pad_force.y);
        assert!(worst < 1e-6, "y imbalance {worst:e}");
        assert!(pressed.pad_travel > 0.5 * pressed.punch_travel, "the pad goes down with the sheet: {} mm", pressed.pad_travel);
        assert!(pressed.punch_force > bare.punch_force + 10.0, "the punch pushes the pad down too");
    }

    #[test]
    fn edge_refinement_meshes_the_edges_and_surfaces_at_its_size_and_grades_back() {
        // Positions that follow a size function: uniform where it is constant, and the sum of
        // the intervals is the span.
        let uniform = sized_positions(1.0, 2.0, |_| 0.1);
        assert_eq!(uniform.len(), 11);
        assert!(uniform.windows(2).all(|w| ((w[1] - w[0]) - 0.1).abs() < 1e-9));
        let c = CuttingConfig { edge_element_length: 0.0025, ..Default::default() };
        let (xs, ys) = (c.x_positions(), c.y_positions());
        let dx: Vec<(f64, f64)> = xs.windows(2).map(|w| (0.5 * (w[0] + w[1]), w[1] - w[0])).collect();
        let dy: Vec<f64> = ys.windows(2).map(|w| w[1] - w[0]).collect();
        let [xp, xd] = c.edges_x();
        // Between the edges and 0.02 mm beyond them the elements are 2.5 µm (to the rounding of
        // the count), nowhere smaller; neighbours differ by at most the grading (plus rounding).
        for (x, h) in &dx {
            assert!(*h > 0.0025 * 0.95, "element of {h} mm at x = {x}");
            if *x > xp - 0.02 && *x < xd + 0.02 {
                assert!((h - 0.0025).abs() < 0.0025 * 0.05, "element of {h} mm at x = {x} in the edge band");
            }
        }
        let within_zone = |x: f64| (x - 0.5 * c.sheet_length).abs() < 0.5 * c.fine_zone_width;
        for w in dx.windows(2).filter(|w| within_zone(w[0].0) && within_zone(w[1].0)) {
            assert!(w[1].1 / w[0].1 < 1.0 + EDGE_GRADING + 0.05 && w[0].1 / w[1].1 < 1.0 + EDGE_GRADING + 0.05, "sizes {} and {} next to each other", w[0].1, w[1].1);
        }
        // The size grows from the surface on, within the first layer too: it lies between the
        // size at the surface and that grown by the grading.
        let surface = |v: f64| (0.0025..0.0025 * (1.0 + EDGE_GRADING)).contains(&v);
        assert!(surface(dy[0]) && surface(dy[dy.len() - 1]), "surface layers {} and {} mm", dy[0], dy[dy.len() - 1]);
        assert!(dy.iter().cloned().fold(0.0, f64::max) <= c.sheet_thickness / c.sheet_layers as f64 * 1.05);
        assert!((ys[ys.len() - 1] - c.sheet_thickness).abs() < 1e-15 && ys[0] == 0.0);
        let cut = build(&c).unwrap();
        println!("edge refinement 2.5 µm: {} elements ({} x {})", cut.model.mesh.elements.len(), xs.len() - 1, ys.len() - 1);
    }
}
