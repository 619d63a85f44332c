//! Report §3.3, the draw bead simulator (DBS): a strip drawn through three rollers of radius
//! 5 mm that bend it up and down, as a draw bead does in a blank holder.
//!
//! Geometry (x to the right, y up, mm): the strip, thickness t, lies flat on y = 0…t from
//! x = −L/2 to +L/2, stress free. The two lower rollers (the die) are centred at (∓11.5, −5), so
//! their tops touch the strip's bottom; the upper roller (the blank holder) at (0, t + R) touches
//! its top. Time is the load parameter: on [0, 1] the upper roller goes down by `bead_depth`
//! (phase 1), on [1, 2] the strip's right end is drawn by `draw_distance` in +x (phase 2), the
//! roller held. The right end is held in x throughout (the grip). With `guides` (the default)
//! both ends are also held at their height, for the report's two guide rollers and the puller:
//! the strip runs in and out level with the lower rollers' tops, the left end free to move along
//! it. Without them the tails turn freely and the strip barely wraps the lower rollers.
//!
//! The rollers are rigid slave surfaces (their wear is a slave-node history), full circles; the
//! strip's surfaces are the masters. Their segments are a quarter of the strip's element length
//! (the slave side finer than the master, as node to segment wants it). The rollers are `fixed`
//! (the report) or `free`: each turns about its axis under zero moment (a free coordinate of the
//! model), so that the contact rolls and what is left of F_D is bending. The upper roller is driven by its travel
//! (`bead_control` = displacement, the report) or pressed by the force `bead_force` (force
//! control: its height is a free coordinate).

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::contact::{ContactDiscretization, ContactPair, ContactParameters, ContactPointState, FreeCoordinate, FrictionLaw, MasterSurface, NodeRef, ProfilePiece, RigidMotion, RigidTool, SlaveNode};
use crate::fe::{Formulation, Mesh, Spacing};
use crate::material::J2Plasticity;
use crate::model::{Amplitude, Dirichlet, Model};
use crate::solver::{IncrementRecord, NewtonSettings, NewtonSolver, Predictor, ProblemError, SolverError, StepControl};

/// How the rollers are held.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RollerSupport {
    /// Locked (the report): the strip slides over them.
    #[default]
    Fixed,
    /// Each turns freely about its axis: the contact rolls.
    Free,
}

/// What drives the upper roller in phase 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BeadControl {
    /// Its travel, `bead_depth` (the report).
    #[default]
    Displacement,
    /// The force `bead_force` pressing it down; its height follows from equilibrium.
    Force,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DrawBeadConfig {
    pub sheet_thickness: f64,
    /// The strip spans x from −sheet_length/2 to +sheet_length/2 at the start [mm].
    pub sheet_length: f64,
    pub sheet_layers: usize,
    /// Element length along the strip (uniform: all of the strip that ends up drawn passes the
    /// rollers) [mm].
    pub element_length: f64,
    pub roller_radius: f64,
    /// Roller segment length over the strip's element length. The default 0.25 (256 segments
    /// per roller on 0.5 mm elements): with segments as long as the elements (1), each roller
    /// node rocks over the strip's nodes, the wear maps zigzag from node to node (roughness 0.66
    /// to 1.6 against 0.17 to 0.34) and sum to twice Σ F_N·slip, and the run takes 1074
    /// increments instead of 909 (docs/draw_bead.md).
    pub roller_segment_ratio: f64,
    /// Lower rollers' centres at (∓lower_roller_spacing/2, −roller_radius) [mm].
    pub lower_roller_spacing: f64,
    /// Travel of the upper roller in phase 1 (downward) [mm] (the report: 6.35).
    pub bead_depth: f64,
    /// Draw of the strip's right end in phase 2 [mm] (the report: 20).
    pub draw_distance: f64,
    pub rollers: RollerSupport,
    pub bead_control: BeadControl,
    /// Force control: the force pressing the upper roller down at the end of phase 1 (ramped
    /// over phase 1, held in phase 2) [N/mm].
    pub bead_force: f64,
    pub material: J2Plasticity,
    pub formulation: Formulation,
    pub contact: ContactParameters,
    /// The strip's surfaces as C¹ Hermite curves where they wrap the rollers (node to segment
    /// and mortar): the strip's 0.5 mm chords sag 5.7 µm below a wrap of 5.5 mm radius, a hundred
    /// times the penalty penetration, and the rollers' nodes between two strip nodes would carry
    /// that sag as load (docs/draw_bead.md).
    pub roller_master_smoothing: bool,
    /// Guides at the entry and the exit (the report's two guide rollers): both ends of the
    /// strip held at their height (y), free to move along it at the entry, so the strip runs in
    /// and out at the lower rollers' height and wraps all three rollers as in a real DBS.
    /// Without them the tails turn freely and the strip barely wraps the lower rollers.
    pub guides: bool,
    pub newton: NewtonSettings,
    /// Increments of phase 1 and phase 2 (the solver may cut back below them).
    pub bead_steps: usize,
    pub draw_steps: usize,
}

impl Default for DrawBeadConfig {
    fn default() -> Self {
        DrawBeadConfig {
            sheet_thickness: 1.0,
            sheet_length: 80.0,
            sheet_layers: 4,
            element_length: 0.5,
            roller_radius: 5.0,
            roller_segment_ratio: 0.25,
            lower_roller_spacing: 23.0,
            bead_depth: 6.35,
            draw_distance: 20.0,
            rollers: RollerSupport::Fixed,
            bead_control: BeadControl::Displacement,
            bead_force: BEAD_FORCE,
            material: J2Plasticity::default(),
            formulation: Formulation::MixedQ1P0,
            // The report's 5e11 / 1e10 N/mm³ scaled as in the BUT (see there): 1e6 N/mm³ normal,
            // the report's ratio of 50 for the tangential penalty. mu = 0.144 − 0.666e-3·alpha
            // with alpha in kN/mm, i.e. a1 = −6.66e-7 mm/N.
            contact: ContactParameters {
                penalty_normal: 1e6,
                penalty_tangential: 2e4,
                friction: FrictionLaw { mu0: 0.144, ..Default::default() },
                wear_coefficient: crate::contact::pair::TOOL_STEEL_K_OVER_H,
                wear_multiplier: 1.0,
                search_radius: 0.5,
                discretization: ContactDiscretization::NodeToSegment,
                master_smoothing: false,
            },
            roller_master_smoothing: true,
            guides: true,
            // Steps capped at 0.02 mm (a strip sliding over a curved tool lifts off it by δ²/2R
            // in a linearized step, far more than the penalty penetration): 9.8 Newton
            // iterations per increment against 13.7 at 0.01 mm, 9.2 at 0.03 and 11.1 with
            // cutbacks at 0.05 (docs/draw_bead.md). Phase 1 starts each increment from the last
            // one's motion (the draw is not extrapolated: `Model::mark_drawing_drive`): its 20
            // steps took 31 of the run's 47 s from the committed state, through cutbacks.
            newton: NewtonSettings { residual_tolerance: 1e-6, max_step: Some(0.02), predictor: Predictor::Extrapolated, ..Default::default() },
            bead_steps: 20,
            draw_steps: 200,
        }
    }
}

impl DrawBeadConfig {
    pub fn from_json(text: &str) -> Result<Self, serde_json::Error> {
        serde_json::from_str(text)
    }

    pub fn step_control(&self, steps: usize) -> StepControl {
        let dt = 1.0 / steps.max(1) as f64;
        StepControl { initial_increment: dt, max_increment: dt, min_increment: 1e-7, easy_iterations: 10, ..Default::default() }
    }

    /// Segments of a roller's circle: about `roller_segment_ratio` times the strip's element
    /// length at its surface.
    pub fn roller_segments(&self) -> usize {
        2 * (std::f64::consts::PI * self.roller_radius / (self.element_length * self.roller_segment_ratio)).ceil() as usize
    }

    pub fn validate(&self) -> Result<(), ProblemError> {
        let bad = |m: &str| Err(ProblemError::Other(format!("draw bead: {m}")));
        let positive = [self.sheet_thickness, self.sheet_length, self.element_length, self.roller_radius, self.lower_roller_spacing, self.roller_segment_ratio];
        if !positive.iter().all(|v| v.is_finite() && *v > 0.0) {
            return bad("sizes must be finite and > 0");
        }
        if self.sheet_layers == 0 || self.sheet_layers > 20 {
            return bad("sheet_layers must lie in 1..=20");
        }
        if self.sheet_length / self.element_length > 1e4 || self.roller_segments() > 1e4 as usize {
            return bad("more than 10000 elements along the strip or segments around a roller");
        }
        if self.lower_roller_spacing <= 2.0 * self.roller_radius + self.sheet_thickness {
            return bad("the lower rollers must leave room for the strip and the upper roller between them");
        }
        if self.sheet_length < self.lower_roller_spacing + 2.0 * self.roller_radius + 2.0 * self.draw_distance {
            return bad("the strip must reach past both lower rollers by more than the draw distance");
        }
        if !(self.bead_depth.is_finite() && self.bead_depth >= 0.0 && self.bead_depth < 2.0 * self.roller_radius) {
            return bad("bead_depth must lie in [0, 2 R)");
        }
        if !(self.draw_distance.is_finite() && self.draw_distance >= 0.0) {
            return bad("draw_distance must be finite and >= 0");
        }
        if !(self.bead_force.is_finite() && self.bead_force >= 0.0) {
            return bad("bead_force must be finite and >= 0");
        }
        self.contact.validate().map_err(|e| ProblemError::Other(e.to_string()))?;
        self.material.validate()?;
        Ok(())
    }
}

/// The three rollers, in the order of the outputs.
pub const ROLLERS: [&str; 3] = ["left_lower", "upper", "right_lower"];

/// The default force of force control [N/mm]. The report's 6.35 mm of bead take 55 N/mm in
/// displacement control; pressed by a force, the bead meets a limit point of the clamping force
/// at 40.4 N/mm (3.75 mm of travel), where the roller snaps down and the stepper follows it by
/// its travel (docs/draw_bead.md; 55 N/mm converge, in twice the time); at 35 N/mm the whole program converges (3.1 mm of bead at the
/// end of phase 1; the draw lifts the roller to 1.5 mm, and it settles at 2.1 mm).
pub const BEAD_FORCE: f64 = 35.0;


/// Where the outputs are read in the model.
pub struct DrawBeadLayout {
    pub config: DrawBeadConfig,
    /// Strip nodes of the right end (the grip) and of the left end (the entry).
    pub grip: Vec<usize>,
    pub entry: Vec<usize>,
    /// Rigid tool and contact pair of each roller (order of `ROLLERS`).
    pub tools: [usize; 3],
    pub pairs: [usize; 3],
    /// Each roller's slave nodes' angle on the roller [degrees, counter-clockwise from +x, in
    /// the reference configuration].
    pub angles: [Vec<f64>; 3],
    /// Index of each roller's rotation, and of the upper roller's height, among its tool's free
    /// coordinates (none: fixed, displacement control).
    pub rotation: [Option<usize>; 3],
    pub upper_height: Option<usize>,
}

/// Outputs in solver units (mm, N/mm, MPa).
#[derive(Clone, Debug, PartialEq)]
pub struct DrawBeadOutputs {
    pub time: f64,
    /// Draw of the scenario's load program at `time` [mm] (the FMU's inputs drive the model
    /// instead).
    pub draw_displacement: f64,
    /// The upper roller's travel downward, prescribed or (force control) solved for [mm].
    pub bead_displacement: f64,
    /// Each roller's turn, counter-clockwise [rad] (0 when fixed).
    pub roller_rotations: [f64; 3],
    /// Drawing force F_D: the grip's reaction in +x [N/mm].
    pub pulling_reaction: f64,
    /// Force of the strip on each roller (order of `ROLLERS`) [N/mm].
    pub roller_forces: [Vector2<f64>; 3],
    /// Force of the strip on the guides, entry and exit [N/mm] (y only; zero without guides).
    pub guide_forces: [f64; 2],
    /// Σ|t_T|·A / Σ t_N·A over all rollers' active nodes.
    pub mu_avg: f64,
    pub max_penetration: f64,
    pub rollers: [Vec<ContactPointState>; 3],
}

impl DrawBeadOutputs {
    /// F_C: the force of the strip on the upper roller, upward positive [N/mm].
    pub fn clamping_force(&self) -> f64 {
        self.roller_forces[1].y
    }
}

/// F_D and F_C averaged over the last quarter of the draw (t = 1.75 to 2 of the load program,
/// where the draw is steady), each increment weighted by the part of its length in it.
#[derive(Clone, Copy, Debug, Default)]
pub struct SteadyForces {
    drawing: f64,
    clamping: f64,
    span: f64,
}

impl SteadyForces {
    /// Where the last quarter of the draw begins, in the load program's time.
    pub const FROM: f64 = 1.75;

    /// Adds a committed increment of length `increment` that ended at `o.time`.
    pub fn add(&mut self, o: &DrawBeadOutputs, increment: f64) {
        if o.time > Self::FROM {
            let dt = increment.min(o.time - Self::FROM);
            self.drawing += o.pulling_reaction * dt;
            self.clamping += o.clamping_force() * dt;
            self.span += dt;
        }
    }

    /// The mean F_D and F_C [N/mm], or None before the last quarter.
    pub fn means(&self) -> Option<(f64, f64)> {
        (self.span > 0.0).then(|| (self.drawing / self.span, self.clamping / self.span))
    }
}

pub struct DrawBead {
    pub model: Model,
    pub layout: DrawBeadLayout,
}

fn mesh_err(e: impl std::fmt::Display) -> ProblemError {
    ProblemError::Other(e.to_string())
}

pub fn build(config: &DrawBeadConfig) -> Result<DrawBead, ProblemError> {
    config.validate()?;
    let c = config;
    let (t, r, l) = (c.sheet_thickness, c.roller_radius, c.sheet_length);
    let n_along = (l / c.element_length).round().max(1.0) as usize;
    let mesh = Mesh::rectangle(Vector2::new(-0.5 * l, 0.0), l, t, n_along, c.sheet_layers, Spacing::Uniform, Spacing::Uniform).map_err(mesh_err)?;
    let grip = mesh.node_sets["right"].clone();
    let entry = mesh.node_sets["left"].clone();
    let bottom = mesh.edge_sets["bottom"].clone();
    let top = mesh.edge_sets["top"].clone();

    // Phase 1 (t in [0, 1]): the upper roller goes down; phase 2 (t in [1, 2]): the grip draws.
    let bead_amp = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]] };
    let draw_amp = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]] };
    let mut bcs = vec![Dirichlet { nodes: grip.clone(), component: 0, value: c.draw_distance, amplitude: draw_amp }];
    if c.guides {
        bcs.push(Dirichlet::fixed(&entry, 1));
        bcs.push(Dirichlet::fixed(&grip, 1));
    }
    let mut model = Model::new(mesh, c.material.clone(), c.formulation, bcs, vec![], vec![])?;
    // The grip's draw: phase 2 is not extrapolated, phase 1 (the bead going down) is.
    model.mark_drawing_drive(0)?;

    // Rollers as closed circles walked counter-clockwise (material on the left) from 0°.
    let n_seg = c.roller_segments();
    let half = 0.5 * c.lower_roller_spacing;
    let (upper_motion, upper_free) = match c.bead_control {
        BeadControl::Displacement => (RigidMotion { displacement: [0.0, -c.bead_depth], amplitude: bead_amp }, vec![]),
        BeadControl::Force => (RigidMotion::default(), vec![FreeCoordinate::Translation { component: 1, force: -c.bead_force, amplitude: bead_amp }]),
    };
    let upper_height = (!upper_free.is_empty()).then_some(0);
    let rollers = [("left_lower", [-half, -r], RigidMotion::default(), vec![], &bottom), ("upper", [0.0, t + r], upper_motion, upper_free, &top), ("right_lower", [half, -r], RigidMotion::default(), vec![], &bottom)];
    let mut tools = [0; 3];
    let mut pairs = [0; 3];
    let mut angles: [Vec<f64>; 3] = Default::default();
    let mut rotation = [None; 3];
    let contact = ContactParameters { master_smoothing: c.roller_master_smoothing, ..c.contact.clone() };
    for (k, (name, center, motion, mut free, master_edges)) in rollers.into_iter().enumerate() {
        if c.rollers == RollerSupport::Free {
            rotation[k] = Some(free.len());
            free.push(FreeCoordinate::Rotation { pivot: center, radius: r });
        }
        let piece = ProfilePiece::Arc { center, radius: r, start_deg: 0.0, end_deg: 360.0, segments: n_seg };
        let tool = RigidTool::closed_profile(name, &[piece], motion).and_then(|t| t.with_free_coordinates(free)).map_err(mesh_err)?;
        let tributary = tool.tributary_lengths();
        angles[k] = (0..n_seg).map(|i| 360.0 * i as f64 / n_seg as f64).collect();
        let n_nodes = tool.nodes.len();
        let segments = tool.segments.clone();
        let id = model.add_rigid_tool(tool);
        let edges: Vec<[NodeRef; 2]> = segments.iter().map(|[a, b]| [NodeRef::Rigid { tool: id, node: *a }, NodeRef::Rigid { tool: id, node: *b }]).collect();
        let slaves = (0..n_nodes).map(|i| SlaveNode { node: NodeRef::Rigid { tool: id, node: i }, area: tributary[i] }).collect();
        let master = MasterSurface::new(master_edges.iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect());
        let pair = ContactPair::new(&format!("{name}_roller_on_strip"), slaves, master, contact.clone(), |n| model.node_position(n)).and_then(|p| p.with_slave_surface(&edges)).map_err(mesh_err)?;
        tools[k] = id;
        pairs[k] = model.add_contact(pair)?;
    }
    Ok(DrawBead { model, layout: DrawBeadLayout { config: config.clone(), grip, entry, tools, pairs, angles, rotation, upper_height } })
}

impl DrawBeadLayout {
    /// The upper roller's travel downward, prescribed or (force control) solved for [mm].
    pub fn bead_travel(&self, m: &Model) -> f64 {
        let upper = self.tools[1];
        -m.rigid_tools[upper].displacement(m.state().time).y - self.upper_height.map_or(0.0, |k| m.tool_coordinates(upper)[k])
    }

    /// Roller k's turn, counter-clockwise [rad] (0 when fixed).
    pub fn roller_rotation(&self, m: &Model, k: usize) -> f64 {
        self.rotation[k].map_or(0.0, |i| m.tool_coordinates(self.tools[k])[i] / self.config.roller_radius)
    }

    pub fn outputs(&self, m: &Model) -> DrawBeadOutputs {
        let time = m.state().time;
        let c = &self.config;
        DrawBeadOutputs {
            time,
            draw_displacement: c.draw_distance * (time - 1.0).clamp(0.0, 1.0),
            bead_displacement: self.bead_travel(m),
            roller_rotations: [0, 1, 2].map(|k| self.roller_rotation(m, k)),
            pulling_reaction: m.reaction(&self.grip, 0),
            roller_forces: self.tools.map(|k| m.state().tool_forces[k]),
            // The reaction on a held end is the force of the guide on the strip.
            guide_forces: if c.guides { [-m.reaction(&self.entry, 1), -m.reaction(&self.grip, 1)] } else { [0.0; 2] },
            mu_avg: m.mu_avg(&self.pairs),
            max_penetration: m.state().max_penetration,
            rollers: self.pairs.map(|k| m.contact_states(k).to_vec()),
        }
    }
}

impl DrawBead {
    /// Runs the load program (phase 1 in `bead_steps`, phase 2 in `draw_steps` increments),
    /// calling `observe` after every committed increment.
    pub fn run(&mut self, observe: impl FnMut(&Model, DrawBeadOutputs, &IncrementRecord)) -> Result<Vec<IncrementRecord>, SolverError> {
        let mut solver = NewtonSolver::new(self.layout.config.newton.clone());
        self.run_with(&mut solver, observe)
    }

    /// `run` with the caller's solver (whose timings the benchmark reads).
    pub fn run_with(&mut self, solver: &mut NewtonSolver, observe: impl FnMut(&Model, DrawBeadOutputs, &IncrementRecord)) -> Result<Vec<IncrementRecord>, SolverError> {
        let c = &self.layout.config;
        let phases = [(1.0, c.step_control(c.bead_steps)), (2.0, c.step_control(c.draw_steps))];
        let layout = &self.layout;
        super::run_phases(&mut self.model, solver, &phases, |m| layout.outputs(m), observe)
    }

    pub fn outputs(&self) -> DrawBeadOutputs {
        self.layout.outputs(&self.model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The report's mesh (2 layers, 70 elements along), a short program: 1 mm of bead in 4
    /// steps, 0.5 mm of draw in 5.
    fn short() -> DrawBeadConfig {
        DrawBeadConfig { sheet_layers: 2, element_length: 80.0 / 70.0, bead_depth: 1.0, draw_distance: 0.5, bead_steps: 4, draw_steps: 5, newton: NewtonSettings { max_iterations: 60, ..DrawBeadConfig::default().newton }, ..Default::default() }
    }

    #[test]
    fn resource_file_is_the_default_configuration() {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/draw_bead.json")).unwrap();
        assert_eq!(DrawBeadConfig::from_json(&text).unwrap(), DrawBeadConfig::default());
    }

    #[test]
    fn draw_bead_forces_balance_at_every_increment_static_equilibrium() {
        // The strip's free body: the grip's pull (x) against the rollers' contact forces and the
        // guides' (y) on it. Newton stops at 1e-6 of the force scale, so the balance
        // holds far inside the 0.1 % (checked here at 1e-4 of the largest force).
        let mut dbs = build(&short()).unwrap();
        let mut worst = 0.0f64;
        let mut increments = 0;
        dbs.run(|_, o, _| {
            let sum: Vector2<f64> = o.roller_forces.iter().sum::<Vector2<f64>>() + Vector2::new(0.0, o.guide_forces[0] + o.guide_forces[1]);
            let scale = o.pulling_reaction.abs().max(o.clamping_force().abs()).max(1e-9);
            worst = worst.max((sum.x - o.pulling_reaction).abs().max(sum.y.abs()) / scale);
            increments += 1;
        })
        .unwrap();
        let o = dbs.outputs();
        println!("{increments} increments; F_D {:.3} N/mm, F_C {:.3} N/mm, rollers {:?}; worst imbalance {worst:.2e}", o.pulling_reaction, o.clamping_force(), o.roller_forces);
        assert!(worst < 1e-4, "imbalance {worst:e}");
        // The upper roller is pushed up, the lower ones down; the draw pulls in +x.
        assert!(o.clamping_force() > 1.0 && o.roller_forces[0].y < 0.0 && o.roller_forces[2].y < 0.0);
        assert!(o.pulling_reaction > 0.0);
        // Every roller touches the strip.
        for states in &o.rollers {
            assert!(states.iter().any(|s| s.status != crate::contact::ContactStatus::Open));
        }
    }

    /// The longest run of consecutive upper-roller nodes in contact at the end of the report's
    /// run on the default mesh, and its contact tractions.
    fn upper_roller_longest_contact_run(master_smoothing: bool) -> (usize, Vec<f64>) {
        let config = DrawBeadConfig { roller_master_smoothing: master_smoothing, ..Default::default() };
        let mut dbs = build(&config).unwrap();
        dbs.run(|_, _, _| {}).unwrap();
        let states = &dbs.outputs().rollers[1];
        // The roller is a closed circle: runs continue over its last node to its first.
        let n = states.len();
        let (mut best, mut run) = (0..0, 0..0);
        for i in 0..2 * n {
            if states[i % n].status == crate::contact::ContactStatus::Open {
                continue;
            }
            run = if run.end == i { run.start..i + 1 } else { i..i + 1 };
            if run.len() > best.len() && run.len() <= n {
                best = run.clone();
            }
        }
        (best.len(), best.map(|i| states[i % n].t_n).collect())
    }

    #[test]
    fn the_strip_as_hermite_curves_rests_on_the_upper_roller_over_its_wrap_not_on_single_nodes() {
        // At the end of the draw the strip presses on the upper roller where it enters the wrap
        // and again over about 1.2 mm of arc further on (251 to 264°, under the wear's hump; on the
        // meshes halved twice the hump is the same with chords and with Hermite curves,
        // docs/draw_bead.md). The roller's nodes are 0.125 mm apart, so a strip resting on that
        // zone keeps a run of at least 8 of them closed. As chords of 0.5 mm the strip sags
        // h²/8R = 5.7 µm between its nodes, a hundred times the penalty penetration, and rests on
        // single roller nodes with the gaps between them open (measured: runs of 1).
        let (hermite, tractions) = upper_roller_longest_contact_run(true);
        let (chords, chord_tractions) = upper_roller_longest_contact_run(false);
        println!("longest run of closed roller nodes: Hermite {hermite} ({tractions:.1?} MPa), chords {chords} ({chord_tractions:.1?} MPa)");
        assert!(hermite >= 8, "Hermite: the longest run of closed roller nodes is {hermite}");
        assert!(chords <= 2, "chords: a run of {chords} closed nodes; the test would not see the sag");
    }

    #[test]
    fn steady_forces_weigh_each_increment_by_its_part_in_the_last_quarter() {
        // Closed form: F_D = 10 on an increment from 1.7 to 1.8 (0.05 of it in the last
        // quarter), 20 from 1.8 to 2.0: (10·0.05 + 20·0.2)/0.25 = 18; F_C = 1 and 2: 1.8. An
        // increment before t = 1.75 adds nothing.
        let at = |time: f64, f_d: f64, f_c: f64| DrawBeadOutputs {
            time,
            draw_displacement: 0.0,
            bead_displacement: 0.0,
            roller_rotations: [0.0; 3],
            pulling_reaction: f_d,
            roller_forces: [Vector2::zeros(), Vector2::new(0.0, f_c), Vector2::zeros()],
            guide_forces: [0.0; 2],
            mu_avg: 0.0,
            max_penetration: 0.0,
            rollers: Default::default(),
        };
        let mut steady = SteadyForces::default();
        steady.add(&at(1.7, 1e3, 1e3), 0.1);
        assert_eq!(steady.means(), None);
        steady.add(&at(1.8, 10.0, 1.0), 0.1);
        steady.add(&at(2.0, 20.0, 2.0), 0.2);
        let (f_d, f_c) = steady.means().unwrap();
        assert!((f_d - 18.0).abs() < 1e-12 && (f_c - 1.8).abs() < 1e-12, "{f_d}, {f_c}");
    }

    /// F_D and F_C over the last quarter of the draw (`SteadyForces`), as `bench -- dbs`
    /// reports them.
    fn steady_forces(config: &DrawBeadConfig) -> (f64, f64) {
        let mut dbs = build(config).unwrap();
        let mut steady = SteadyForces::default();
        dbs.run(|_, o, rec| steady.add(&o, rec.increment)).unwrap();
        steady.means().expect("the run reaches the last quarter of the draw")
    }

    #[test]
    fn free_rollers_draw_with_the_frictionless_force_within_2_percent() {
        // The acceptance, the report's whole run on the default mesh: rollers that turn
        // freely roll with the strip, so friction no longer adds to the drawing force, and the
        // steady F_D with free rollers and mu0 = 0.144 lies within 2 % of the one with fixed
        // rollers and mu = 0 (measured: 67.77 against 67.14 N/mm, 0.9 %; what is left is the
        // rollers' rolling under a strip that bends and unbends on them). With fixed rollers
        // friction adds about 30 N/mm; Nine's relation mu_N = (F_D,fixed − F_D,free)/(π·F_C)
        // is printed, not asserted: it gives about 0.122 against 0.144, since π·F_C stands for
        // the rollers' normal forces and overestimates them (docs/draw_bead.md).
        let free = steady_forces(&DrawBeadConfig { rollers: RollerSupport::Free, ..Default::default() });
        let mut frictionless = DrawBeadConfig::default();
        frictionless.contact.friction.mu0 = 0.0;
        let frictionless = steady_forces(&frictionless);
        let fixed = steady_forces(&DrawBeadConfig::default());
        let nine = (fixed.0 - free.0) / (std::f64::consts::PI * fixed.1);
        println!("steady F_D: free rollers {:.3}, mu = 0 {:.3}, fixed {:.3} N/mm; F_C fixed {:.3} N/mm; Nine's mu {nine:.4}", free.0, frictionless.0, fixed.0, fixed.1);
        let gap = (free.0 - frictionless.0) / frictionless.0;
        assert!(gap.abs() < 0.02, "free rollers' F_D {:.3} against mu = 0 {:.3} N/mm: {:.2} %", free.0, frictionless.0, 100.0 * gap);
        assert!(fixed.0 > free.0 + 10.0, "fixed rollers' friction should add to F_D: {:.3} against {:.3} N/mm", fixed.0, free.0);
    }
}
