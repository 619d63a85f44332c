//! Report §3.2, bending under tension (BUT): a strip pressed on the flat of a die by a
//! deformable blank holder and pulled down over the die's corner radius.
//!
//! Geometry (x to the right, y up, mm): the die's flat top is y = 0 for x <= 0, its corner an arc
//! of radius R about (0, −R) down to (R, −R). The sheet (thickness t, `sheet_layers` elements
//! through) lies on the flat, is pre-curved around the corner as in the report (so it starts
//! stress-free there: the bending of the first elements that reach the arc is missing, see the
//! report) and hangs down as a leg whose end is pulled. The blank holder (125 x 4 mm) sits on the
//! sheet `blank_holder_gap` before the corner. Time is the load parameter: on [0, 1] the blank
//! holder force ramps up (phase 1), on [1, 2] the leg end is pulled by `pull_distance` (phase 2).
//!
//! The tools are the slave sides (wear is a slave-node history), the sheet's surfaces the
//! masters. The sheet nodes on the corner arc coincide with the die's arc nodes (equal element
//! sizes, as the report asks): with the default normal penalty of 1e6 N/mm³ a die node starting
//! outside a sheet chord by its sag h²/8R (6 µm for h = 0.5 mm) would already press with 6e3 MPa.
//!
//! The die nodes slide over the kinks of the faceted sheet surface (h/R = 0.1 rad between
//! segments on the corner): the contact element's smoothed normal field (see
//! `contact::node_to_segment`) is what lets Newton converge there.
//!
//! The straight variant (`geometry: straight`) has no corner: the strip is drawn horizontally
//! through the flat section only, and its pulling force is the report's F3 = 2·mu·F_BH.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::contact::{profile_normals, ContactDiscretization, ContactPair, ContactParameters, ContactPointState, ContactStatus, FrictionLaw, MasterSurface, NodeRef, ProfilePiece, RigidMotion, RigidTool, SlaveNode};
use crate::fe::{Formulation, Mesh, Spacing};
use crate::material::J2Plasticity;
use crate::model::{Amplitude, Dirichlet, EdgePressure, Model};
use crate::solver::{IncrementRecord, NewtonSettings, NewtonSolver, ProblemError, SolverError, StepControl};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ButGeometry {
    /// The strip is pulled down over the die corner: the pulling force is F2.
    #[default]
    Corner,
    /// The strip is drawn horizontally through the flat section only: the pulling force is F3.
    Straight,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BendingUnderTensionConfig {
    pub geometry: ButGeometry,
    pub sheet_thickness: f64,
    pub sheet_layers: usize,
    pub die_radius: f64,
    /// Elements of the sheet (and segments of the die) along the corner arc; their length at the
    /// die surface, πR/2 / n, is the fine element length of the sheet near the corner. Default
    /// 32 (0.25 mm, twice the report's 16): the mesh on which the largest die wear converges
    /// with mortar contact (docs/contact.md).
    pub corner_elements: usize,
    /// Mortar contact: segments of the die's corner arc per sheet element along it. The die's
    /// facets are chords of the arc that sag h²/8R below it (6 µm for the default 0.49 mm, 300
    /// times the penalty penetration): the sheet's smooth (Hermite) surface then bridges the
    /// middle of each facet, and on the default mesh two die nodes just inside the entry to the
    /// wrap carried under a third of the plateau's wear after 30 mm. A quarter of the element
    /// length (0.4 µm of sag) removes that from the wear map (docs/contact.md: the sheet's
    /// elements along the corner must still be halved for its pressure to follow the die right
    /// behind the entry peak); the die is rigid, so its nodes cost no dofs.
    /// Node to segment keeps one die segment per element (the report's mesh): a die node between
    /// two sheet nodes would start inside the sheet's faceted surface by the sag.
    pub die_segments_per_corner_element: usize,
    /// Element length of the sheet and die flat far from the corner (under the blank holder's
    /// left part, where the sheet never reaches the corner) [mm].
    pub coarse_element_length: f64,
    /// Length of the sheet's leg below the corner at the start [mm].
    pub leg_length: f64,
    pub blank_holder_length: f64,
    pub blank_holder_height: f64,
    pub blank_holder_elements_x: usize,
    pub blank_holder_elements_y: usize,
    /// Distance from the blank holder's right end to the start of the corner [mm].
    pub blank_holder_gap: f64,
    /// Blank holder force per unit out-of-plane width [N/mm] (the report: 1507.7).
    pub blank_holder_force: f64,
    /// Displacement of the pulled end in phase 2 [mm] (the report: 30).
    pub pull_distance: f64,
    pub material: J2Plasticity,
    pub formulation: Formulation,
    pub contact: ContactParameters,
    /// Mortar contact: the sheet's die side as C¹ Hermite curves (the faceted strip wrapped on
    /// the corner otherwise sags 6 µm between its nodes, 300 times the penalty penetration).
    pub die_master_smoothing: bool,
    /// Mortar contact: the die's segments as cubic Hermite curves with the profile's exact
    /// normals (`ContactPair::with_exact_slave_normals`), so that its corner is the arc and not
    /// chords that sag h²/8R (6 µm for 0.49 mm segments) below it.
    pub die_exact_surface: bool,
    pub newton: NewtonSettings,
    /// Newton steps of the strip's nodes follow the die's profile (`model::sliding_frame`): with
    /// it a 0.02 mm cap converges, which saves a quarter of the iterations of the report's run.
    pub sliding_frame: bool,
    /// Increments of phase 1 and phase 2 (the solver may cut back below them).
    pub load_steps: usize,
    pub pull_steps: usize,
}

impl Default for BendingUnderTensionConfig {
    fn default() -> Self {
        BendingUnderTensionConfig {
            geometry: ButGeometry::Corner,
            sheet_thickness: 1.0,
            sheet_layers: 3,
            die_radius: 5.0,
            corner_elements: 32,
            die_segments_per_corner_element: 4,
            coarse_element_length: 1.8,
            leg_length: 5.0,
            blank_holder_length: 125.0,
            blank_holder_height: 4.0,
            blank_holder_elements_x: 69,
            blank_holder_elements_y: 1,
            blank_holder_gap: 2.0,
            blank_holder_force: 1507.7,
            pull_distance: 30.0,
            material: J2Plasticity::default(),
            formulation: Formulation::MixedQ1P0,
            // The report's 1e12 / 1e10 N/mm³ put a 20 MPa penetration at 2e-11 mm, three orders
            // above the round-off of coordinates of 100 mm: Newton then stalls on open/close and
            // stick/slip flips (measured: no increment of phase 1 converges). 1e6 / 1e5 keep the
            // report's ratio of 100 and penetrations below 1e-4 mm (1e-4 of the thickness).
            // Mortar (segment to segment): the wear map converges with the mesh; node to
            // segment, the report's method, is the option (docs/contact.md).
            contact: ContactParameters {
                penalty_normal: 1e6,
                penalty_tangential: 1e4,
                friction: FrictionLaw { mu0: 0.078, ..Default::default() },
                wear_coefficient: crate::contact::pair::TOOL_STEEL_K_OVER_H,
                wear_multiplier: 1.0,
                search_radius: 0.5,
                discretization: ContactDiscretization::Mortar,
                master_smoothing: false,
            },
            die_master_smoothing: true,
            die_exact_surface: true,
            // Contact residuals stall near 1e-7 of the force scale (stick/slip and segment flips
            // of single nodes); 1e-6 of 1.2 kN is a force error of about 1 mN.
            // Steps are capped at 0.02 mm (2 % of the thickness): a linearization taken across
            // stick/slip and open/closed changes (where the strip enters and leaves the wrap, and
            // under the blank holder) otherwise throws it and crushes sheet elements. The strip's
            // steps follow the die's profile (`sliding_frame`): a linear step slides the strip
            // along the corner's tangents, off it by δ²/2R (20 times the penetration for
            // δ = 0.02 mm), which held the cap at 0.01 mm before: 14.1 Newton iterations per
            // increment then, 10.7 now, with the same F2 and die wear (`bench -- but-mesh
            // nts|mortar 1`; docs/verification.md). A capped step that raises the residual is
            // halved (NewtonSolver): without that a strip that necks (2000 N on the blank holder,
            // tests/process_window.rs) stops converging after necking under the 0.02 mm cap.
            // With the frame, 0.03 mm and no cap take more increments (cutbacks where the strip
            // leaves the wrap, s ≈ 1.5 mm: 474 for 30 mm at 0.03), and without it 0.02 mm takes
            // 375. Tried before the frame (6 mm of pull unless said): capping only where the
            // contact status changed, a held active set and a quadratic predictor (88, 36 and 32
            // increments for 3 mm instead of 30, or 13 % fewer iterations at best); reusing the
            // LU while the cap binds (6 mm: 4327 iterations instead of 882); caps of 0.015,
            // 0.02, 0.03 mm (926, 1391, 5758); an initial guess extrapolated from the last
            // increment (30 mm: 50 s against 30 s, off the arc by δ²/R); a second-order
            // correction of the full step with the same LU (cutbacks, slower); an augmented
            // Lagrangian with one multiplier update per increment (keeps the answers at 1e5
            // N/mm³, but 1e5 with a 0.04 mm cap takes 895 iterations in 87 increments against
            // 882 in 65). A lower penalty lets a larger cap through (linear steps, 1e5 N/mm³ and
            // 0.04 mm: 531 iterations; 1e3 and 0.3 mm: 520), but about 8 iterations per increment
            // remain from stick/slip and plastic flips. With the frame (2026-12-17, 3 mm): a guess that slides the strip's
            // material along its own shape by its last increment's advance (that shape is off the
            // die by up to 4e-3 mm at the tangent points: 145 increments instead of 35), and no
            // line search (node to segment, 0.02 mm: 10.2 iterations against 10.7).
            newton: NewtonSettings { residual_tolerance: 1e-6, max_step: Some(0.02), ..Default::default() },
            sliding_frame: true,
            load_steps: 5,
            pull_steps: 300,
        }
    }
}

/// Margin of sheet beyond the blank holder's left end after the full pull [mm].
const SHEET_MARGIN: f64 = 5.0;

impl BendingUnderTensionConfig {
    pub fn from_json(text: &str) -> Result<Self, serde_json::Error> {
        serde_json::from_str(text)
    }

    /// Element length along the sheet near the corner (and of the die's corner segments).
    pub fn fine_element_length(&self) -> f64 {
        std::f64::consts::FRAC_PI_2 * self.die_radius / self.corner_elements as f64
    }

    /// Die segments per sheet element on the corner arc (see `die_segments_per_corner_element`).
    pub fn die_arc_segments_per_element(&self) -> usize {
        match self.contact.discretization {
            ContactDiscretization::Mortar => self.die_segments_per_corner_element,
            ContactDiscretization::NodeToSegment => 1,
        }
    }

    /// Length of the flat part of the sheet: under the blank holder for the whole pull.
    pub fn sheet_flat_length(&self) -> f64 {
        self.blank_holder_length + self.blank_holder_gap + self.pull_distance + SHEET_MARGIN
    }

    /// The flat part next to the corner that is meshed with the fine length: all the sheet
    /// that reaches the corner or the leg during the pull, and the blank holder gap.
    fn fine_flat_elements(&self) -> usize {
        ((self.pull_distance + self.blank_holder_gap + 3.0) / self.fine_element_length()).ceil() as usize
    }

    pub fn blank_holder_pressure(&self) -> f64 {
        self.blank_holder_force / self.blank_holder_length
    }

    pub fn step_control(&self, steps: usize) -> StepControl {
        let dt = 1.0 / steps.max(1) as f64;
        // Contact increments take 6-9 iterations: let the increment grow back after a cutback
        // when it converged in up to 10.
        StepControl { initial_increment: dt, max_increment: dt, min_increment: 1e-7, easy_iterations: 10, ..Default::default() }
    }

    pub fn validate(&self) -> Result<(), ProblemError> {
        let bad = |m: &str| Err(ProblemError::Other(format!("bending under tension: {m}")));
        let positive = [self.sheet_thickness, self.die_radius, self.coarse_element_length, self.leg_length, self.blank_holder_length, self.blank_holder_height, self.blank_holder_gap];
        if !positive.iter().all(|v| v.is_finite() && *v > 0.0) {
            return bad("sizes must be finite and > 0");
        }
        if self.sheet_layers == 0 || self.corner_elements == 0 || self.blank_holder_elements_x == 0 || self.blank_holder_elements_y == 0 {
            return bad("element counts must be >= 1");
        }
        if self.sheet_layers > 20 || self.corner_elements > 2000 || self.blank_holder_elements_x > 5000 || self.blank_holder_elements_y > 50 {
            return bad("element counts are unreasonably large");
        }
        if !(1..=64).contains(&self.die_segments_per_corner_element) {
            return bad("die_segments_per_corner_element must lie in 1..=64");
        }
        if self.coarse_element_length < self.fine_element_length() {
            return bad("the coarse element length must be at least the corner element length");
        }
        if !(self.blank_holder_force.is_finite() && self.blank_holder_force >= 0.0 && self.pull_distance.is_finite() && self.pull_distance >= 0.0) {
            return bad("blank holder force and pull distance must be finite and >= 0");
        }
        if self.pull_distance > 1e3 {
            return bad("pull distance above 1 m");
        }
        self.contact.validate().map_err(|e| ProblemError::Other(e.to_string()))?;
        self.material.validate()?;
        Ok(())
    }
}

/// Where the outputs are read in the model.
pub struct ButLayout {
    pub config: BendingUnderTensionConfig,
    /// Pulled end nodes and the driven component (1 = y for the corner, 0 = x straight).
    pub pulled: Vec<usize>,
    pub pull_component: usize,
    /// Contact pair indices: die on sheet bottom, blank holder on sheet top.
    pub die_pair: usize,
    pub blank_holder_pair: usize,
    /// Die slave nodes ordered from the corner's lower end over the arc onto the flat, and
    /// their surface coordinate s [mm] from that end (the flat starts at s = πR/2).
    pub die_s: Vec<f64>,
    /// Blank holder slave nodes ordered by x, and their x [mm] (reference).
    pub blank_holder_x: Vec<f64>,
    /// Sheet nodes whose x is left of this cut carry the back tension (in the gap) [mm].
    pub back_tension_cut: f64,
    /// The strip's elements are the mesh's first ones (the blank holder's follow).
    pub sheet_elements: usize,
}

/// Outputs in solver units (mm, N/mm, MPa).
#[derive(Clone, Debug, PartialEq)]
pub struct ButOutputs {
    pub time: f64,
    pub pull_displacement: f64,
    /// Force needed to pull the strip (F2 with the corner, F3 straight) [N/mm].
    pub pulling_reaction: f64,
    /// Tension of the strip in the blank holder gap = the friction forces of the flat section [N/mm].
    pub back_tension: f64,
    /// Σ|t_T|·A / Σ t_N·A over all active slave nodes of both tools.
    pub mu_avg: f64,
    /// Σ t_N·A on the blank holder [N/mm].
    pub blank_holder_normal_force: f64,
    pub max_penetration: f64,
    /// Largest normal traction over the slave nodes [MPa].
    pub max_normal_traction: f64,
    pub die: Vec<ContactPointState>,
    pub blank_holder: Vec<ContactPointState>,
}

pub struct BendingUnderTension {
    pub model: Model,
    pub layout: ButLayout,
}

fn mesh_err(e: impl std::fmt::Display) -> ProblemError {
    ProblemError::Other(e.to_string())
}

pub fn build(config: &BendingUnderTensionConfig) -> Result<BendingUnderTension, ProblemError> {
    config.validate()?;
    let c = config;
    let (t, r, h) = (c.sheet_thickness, c.die_radius, c.fine_element_length());
    let n_fine = c.fine_flat_elements();
    let l_fine = n_fine as f64 * h;
    let l_flat = c.sheet_flat_length().max(l_fine + c.coarse_element_length);
    let l_coarse = l_flat - l_fine;
    let n_coarse = (l_coarse / c.coarse_element_length).round().max(1.0) as usize;
    let layers = c.sheet_layers;
    let straight = c.geometry == ButGeometry::Straight;

    // Sheet: blocks along the strip, s along it, t through the thickness from the die side.
    let mut sheet = Mesh::rectangle(Vector2::new(-l_flat, 0.0), l_coarse, t, n_coarse, layers, Spacing::Uniform, Spacing::Uniform).map_err(mesh_err)?;
    let fine = Mesh::rectangle(Vector2::new(-l_fine, 0.0), l_fine, t, n_fine, layers, Spacing::Uniform, Spacing::Uniform).map_err(mesh_err)?;
    let tol = 1e-9 * l_flat;
    sheet.merge(&fine, "fine_", tol);
    let pulled_set = if straight { "fine_right" } else { "leg_right" };
    if !straight {
        let arc = Mesh::structured(c.corner_elements, layers, Spacing::Uniform, Spacing::Uniform, |s, q| {
            let th = std::f64::consts::FRAC_PI_2 * (1.0 - s);
            Vector2::new(0.0, -r) + Vector2::new(th.cos(), th.sin()) * (r + q * t)
        })
        .map_err(mesh_err)?;
        let n_leg = (c.leg_length / h).ceil() as usize;
        let leg = Mesh::structured(n_leg, layers, Spacing::Uniform, Spacing::Uniform, |s, q| Vector2::new(r + q * t, -r - s * c.leg_length)).map_err(mesh_err)?;
        sheet.merge(&arc, "arc_", tol);
        sheet.merge(&leg, "leg_", tol);
    }
    // The die side of the whole strip, and the blank holder side of its flat part.
    let blocks: &[&str] = if straight { &["", "fine_"] } else { &["", "fine_", "arc_", "leg_"] };
    let bottom: Vec<[usize; 2]> = blocks.iter().flat_map(|b| sheet.edge_sets[&format!("{b}bottom")].iter().copied()).collect();
    let top: Vec<[usize; 2]> = ["", "fine_"].iter().flat_map(|b| sheet.edge_sets[&format!("{b}top")].iter().copied()).collect();
    let pulled = sheet.node_sets[pulled_set].clone();
    let n_sheet_nodes = sheet.nodes.len();
    let sheet_elements = sheet.elements.len();

    let bh = Mesh::rectangle(
        Vector2::new(-c.blank_holder_gap - c.blank_holder_length, t),
        c.blank_holder_length,
        c.blank_holder_height,
        c.blank_holder_elements_x,
        c.blank_holder_elements_y,
        Spacing::Uniform,
        Spacing::Uniform,
    )
    .map_err(mesh_err)?;
    let mut mesh = sheet;
    mesh.append(&bh, "bh_");
    let bh_top_nodes = mesh.node_sets["bh_top"].clone();
    let bh_top_edges = mesh.edge_sets["bh_top"].clone();
    let bh_bottom_edges = mesh.edge_sets["bh_bottom"].clone();

    // Phase 1 (t in [0, 1]): blank holder force ramps; phase 2 (t in [1, 2]): pull, force held.
    let load_amp = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]] };
    let pull_amp = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]] };
    let (pull_component, pull_value) = if straight { (0, c.pull_distance) } else { (1, -c.pull_distance) };
    let bcs = vec![
        Dirichlet { nodes: pulled.clone(), component: pull_component, value: pull_value, amplitude: pull_amp },
        // The grip holds the pulled end in the other direction.
        Dirichlet::fixed(&pulled, 1 - pull_component),
        // The press guides the blank holder: no horizontal motion of its top.
        Dirichlet::fixed(&bh_top_nodes, 0),
    ];
    let pressure = EdgePressure { edges: bh_top_edges, pressure: c.blank_holder_pressure(), amplitude: load_amp };
    let bh_tributary = mesh.tributary_lengths(&bh_bottom_edges);
    let mut model = Model::new(mesh, c.material.clone(), c.formulation, bcs, vec![], vec![pressure])?;

    // Die: walked with its material on the left, from the corner's lower end up over the arc
    // and along the flat, with the sheet's node spacing (fine, then coarse).
    let mut pieces = Vec::new();
    if !straight {
        pieces.push(ProfilePiece::Arc { center: [0.0, -r], radius: r, start_deg: 0.0, end_deg: 90.0, segments: c.corner_elements * c.die_arc_segments_per_element() });
    }
    // Straight: the flat continues past the strip's pulled end so that the strip stays supported.
    let die_ahead = if straight { c.pull_distance + SHEET_MARGIN } else { 0.0 };
    if straight {
        pieces.push(ProfilePiece::Line { from: [die_ahead, 0.0], to: [0.0, 0.0], segments: (die_ahead / h).ceil() as usize });
    }
    pieces.push(ProfilePiece::Line { from: [0.0, 0.0], to: [-l_fine, 0.0], segments: n_fine });
    // The flat ends below the blank holder's left end: the sheet's tail beyond it carries no
    // load, and unloaded nodes touching at zero gap only chatter between open and closed in
    // Newton's iterations (seen with the report's penalties).
    let x_bh_left = -(c.blank_holder_gap + c.blank_holder_length);
    let n_tail = ((l_fine + x_bh_left).abs() / (l_coarse / n_coarse as f64)).round().max(1.0) as usize;
    pieces.push(ProfilePiece::Line { from: [-l_fine, 0.0], to: [x_bh_left, 0.0], segments: n_tail });
    let die = RigidTool::from_profile("die", &pieces, RigidMotion::default()).map_err(mesh_err)?;
    if c.sliding_frame {
        model.set_sliding_frame(&pieces, (0..n_sheet_nodes).collect())?;
    }
    let die_tributary = die.tributary_lengths();
    let mut die_s = vec![0.0];
    for w in die.nodes.windows(2) {
        die_s.push(die_s.last().unwrap() + (w[1] - w[0]).norm());
    }
    // s = 0 where the flat meets the corner (straight: the strip's initial pulled end).
    die_s.iter_mut().for_each(|s| *s -= die_ahead);
    let n_die = die.nodes.len();
    let die_tool = model.add_rigid_tool(die);
    let die_slaves = (0..n_die).map(|k| SlaveNode { node: NodeRef::Rigid { tool: die_tool, node: k }, area: die_tributary[k] }).collect();
    let master = |edges: &[[usize; 2]]| MasterSurface::new(edges.iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect());
    let die_edges: Vec<[NodeRef; 2]> = (1..n_die).map(|k| [NodeRef::Rigid { tool: die_tool, node: k - 1 }, NodeRef::Rigid { tool: die_tool, node: k }]).collect();
    // Node to segment keeps the report's chords on the die side: its Hermite master was measured
    // not to settle the entry peak (docs/contact.md), and the chords are its verified results.
    let mortar = c.contact.discretization == ContactDiscretization::Mortar;
    let die_contact = ContactParameters { master_smoothing: c.die_master_smoothing && mortar, ..c.contact.clone() };
    let mut die_pair = ContactPair::new("die_on_sheet", die_slaves, master(&bottom), die_contact, |n| model.node_position(n)).and_then(|p| p.with_slave_surface(&die_edges)).map_err(mesh_err)?;
    if c.die_exact_surface {
        die_pair = die_pair.with_exact_slave_normals(profile_normals(&pieces)).map_err(mesh_err)?;
    }
    let die_pair = model.add_contact(die_pair)?;

    let mut bh_nodes: Vec<(usize, f64)> = bh_tributary;
    bh_nodes.sort_by(|a, b| model.mesh.nodes[a.0].x.total_cmp(&model.mesh.nodes[b.0].x));
    let blank_holder_x = bh_nodes.iter().map(|(n, _)| model.mesh.nodes[*n].x).collect();
    let bh_slaves = bh_nodes.iter().map(|(n, a)| SlaveNode { node: NodeRef::Mesh(*n), area: *a }).collect();
    let bh_edges: Vec<[NodeRef; 2]> = bh_bottom_edges.iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect();
    let bh_pair = ContactPair::new("blank_holder_on_sheet", bh_slaves, master(&top), c.contact.clone(), |n| model.node_position(n)).and_then(|p| p.with_slave_surface(&bh_edges)).map_err(mesh_err)?;
    let blank_holder_pair = model.add_contact(bh_pair)?;
    debug_assert!(pulled.iter().all(|n| *n < n_sheet_nodes));
    Ok(BendingUnderTension {
        model,
        layout: ButLayout { config: config.clone(), pulled, pull_component, die_pair, blank_holder_pair, die_s, blank_holder_x, back_tension_cut: -0.5 * c.blank_holder_gap, sheet_elements },
    })
}

impl ButLayout {
    /// Horizontal friction force of the contact at slave `i` of pair `k` on the sheet:
    /// A·t_T·direction_x.
    fn friction_force_x(&self, m: &Model, k: usize, i: usize) -> f64 {
        let pair = &m.contacts()[k];
        let st = &pair.states()[i];
        if st.status == ContactStatus::Open {
            return 0.0;
        }
        pair.slaves[i].area * st.t_t * st.direction[0]
    }

    pub fn outputs(&self, m: &Model) -> ButOutputs {
        let mut max_tn = 0.0f64;
        let mut back_tension = 0.0;
        let mut bh_force = 0.0;
        for k in [self.die_pair, self.blank_holder_pair] {
            let pair = &m.contacts()[k];
            for (i, (st, sl)) in pair.states().iter().zip(&pair.slaves).enumerate() {
                if st.status == ContactStatus::Open {
                    continue;
                }
                max_tn = max_tn.max(st.t_n);
                if k == self.blank_holder_pair {
                    bh_force += st.t_n * sl.area;
                }
                // Friction on the sheet left of the cut is what the strip carries across it.
                if m.node_position(sl.node).x < self.back_tension_cut && m.node_position(sl.node).y > -1e-3 {
                    back_tension -= self.friction_force_x(m, k, i);
                }
            }
        }
        let t = m.state().time;
        let sign = if self.pull_component == 1 { -1.0 } else { 1.0 };
        ButOutputs {
            time: t,
            pull_displacement: self.config.pull_distance * (t - 1.0).clamp(0.0, 1.0),
            pulling_reaction: sign * m.reaction(&self.pulled, self.pull_component),
            back_tension,
            mu_avg: m.mu_avg(&[self.die_pair, self.blank_holder_pair]),
            blank_holder_normal_force: bh_force,
            max_penetration: m.state().max_penetration,
            max_normal_traction: max_tn,
            die: m.contact_states(self.die_pair).to_vec(),
            blank_holder: m.contact_states(self.blank_holder_pair).to_vec(),
        }
    }
}

impl BendingUnderTension {
    /// Runs the load program (phase 1 in `load_steps`, phase 2 in `pull_steps` increments),
    /// calling `observe` after every committed increment.
    pub fn run(&mut self, observe: impl FnMut(&Model, ButOutputs, &IncrementRecord)) -> Result<Vec<IncrementRecord>, SolverError> {
        let mut solver = NewtonSolver::new(self.layout.config.newton.clone());
        self.run_with(&mut solver, observe)
    }

    /// `run` with the caller's solver (whose timings the benchmark reads).
    pub fn run_with(&mut self, solver: &mut NewtonSolver, observe: impl FnMut(&Model, ButOutputs, &IncrementRecord)) -> Result<Vec<IncrementRecord>, SolverError> {
        let c = &self.layout.config;
        let phases = [(1.0, c.step_control(c.load_steps)), (2.0, c.step_control(c.pull_steps))];
        let layout = &self.layout;
        super::run_phases(&mut self.model, solver, &phases, |m| layout.outputs(m), observe)
    }

    pub fn outputs(&self) -> ButOutputs {
        self.layout.outputs(&self.model)
    }
}
