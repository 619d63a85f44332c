//! Report §3.1: a deformable block pressed on a rigid plane and pulled along it.
//! Block 10 x 5 mm (10 x 2 elements), its bottom edge the slave; rigid surface 100 mm long in
//! 100 segments, the master. Time is the load parameter: on [0, 1] the vertical load rises to
//! its full value (pressure on the top edge), on [1, 2] the top edge is pulled horizontally by
//! `slide_distance` while the load is held.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::contact::{ContactPair, ContactParameters, ContactPointState, MasterSurface, NodeRef, ProfilePiece, RigidMotion, RigidTool, SlaveNode};
use crate::fe::{Formulation, Mesh, Spacing};
use crate::material::J2Plasticity;
use crate::model::{Amplitude, Dirichlet, EdgePressure, Model};
use crate::solver::{IncrementRecord, NewtonSettings, NewtonSolver, ProblemError, SolverError, StepControl};

/// Where the horizontal displacement is prescribed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Pull {
    /// The top edge, as in the report (the friction makes an overturning moment, so the contact
    /// pressure is roughly trapezoidal).
    #[default]
    Top,
    /// Every node of the block: no moment, uniform pressure (for closed-form checks).
    WholeBlock,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SlidingBlockConfig {
    pub block_width: f64,
    pub block_height: f64,
    pub elements_x: usize,
    pub elements_y: usize,
    pub surface_length: f64,
    pub surface_segments: usize,
    pub material: J2Plasticity,
    pub formulation: Formulation,
    /// Vertical load per unit out-of-plane width [N/mm] (the report: 200).
    pub normal_load: f64,
    /// Horizontal travel of the pulled nodes in phase 2 [mm].
    pub slide_distance: f64,
    pub pull: Pull,
    pub contact: ContactParameters,
    pub newton: NewtonSettings,
    /// Increments of the load program: phase 1 and phase 2 (the solver may sub-step).
    pub load_steps: usize,
    pub slide_steps: usize,
}

impl Default for SlidingBlockConfig {
    fn default() -> Self {
        SlidingBlockConfig {
            block_width: 10.0,
            block_height: 5.0,
            elements_x: 10,
            elements_y: 2,
            surface_length: 100.0,
            surface_segments: 100,
            material: J2Plasticity::default(),
            formulation: Formulation::MixedQ1P0,
            normal_load: 200.0,
            slide_distance: 90.0,
            pull: Pull::Top,
            contact: ContactParameters { search_radius: 0.5, ..Default::default() },
            newton: NewtonSettings::default(),
            load_steps: 5,
            slide_steps: 10,
        }
    }
}

impl SlidingBlockConfig {
    pub fn from_json(text: &str) -> Result<Self, serde_json::Error> {
        serde_json::from_str(text)
    }

    pub fn pressure(&self) -> f64 {
        self.normal_load / self.block_width
    }

    /// Step control of a phase of `steps` increments (cutback allowed below them).
    pub fn step_control(&self, steps: usize) -> StepControl {
        let dt = 1.0 / steps.max(1) as f64;
        StepControl { initial_increment: dt, max_increment: dt, min_increment: 1e-7, ..Default::default() }
    }

    pub fn validate(&self) -> Result<(), ProblemError> {
        let bad = |m: &str| Err(ProblemError::Other(format!("sliding block: {m}")));
        if !(self.block_width > 0.0 && self.block_height > 0.0 && self.surface_length > self.block_width) {
            return bad("need positive block sizes and a surface longer than the block");
        }
        if self.elements_x == 0 || self.elements_y == 0 || self.surface_segments == 0 {
            return bad("need at least one element and one surface segment");
        }
        if !(self.normal_load.is_finite() && self.normal_load >= 0.0 && self.slide_distance.is_finite() && self.slide_distance >= 0.0) {
            return bad("normal load and slide distance must be finite and >= 0");
        }
        if self.slide_distance > self.surface_length - self.block_width {
            return bad("the block would slide off the surface");
        }
        self.contact.validate().map_err(|e| ProblemError::Other(e.to_string()))?;
        self.material.validate()?;
        Ok(())
    }
}

/// The built scenario: the model and what the outputs are read from.
pub struct SlidingBlock {
    pub model: Model,
    pub layout: BlockLayout,
}

/// Where the outputs of the sliding block are read in its model.
pub struct BlockLayout {
    pub config: SlidingBlockConfig,
    /// Nodes whose horizontal displacement is prescribed (pulling reaction).
    pub pulled: Vec<usize>,
    /// Slave nodes (block bottom), ordered by x, and their tributary lengths.
    pub slave_nodes: Vec<usize>,
    pub slave_areas: Vec<f64>,
}

/// Step outputs, in solver units (mm, N/mm, MPa).
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingBlockOutputs {
    pub time: f64,
    pub pull_displacement: f64,
    pub pulling_reaction: f64,
    pub normal_reaction: f64,
    /// Σ|t_T| / Σ t_N over the active slave nodes.
    pub mu_avg: f64,
    pub max_penetration: f64,
    pub nodes: Vec<ContactPointState>,
    pub node_x: Vec<f64>,
}

pub fn build(config: &SlidingBlockConfig) -> Result<SlidingBlock, ProblemError> {
    config.validate()?;
    let c = config;
    let mesh = Mesh::rectangle(Vector2::zeros(), c.block_width, c.block_height, c.elements_x, c.elements_y, Spacing::Uniform, Spacing::Uniform)
        .map_err(|e| ProblemError::Other(e.to_string()))?;
    let pulled: Vec<usize> = match c.pull {
        Pull::Top => mesh.node_sets["top"].clone(),
        Pull::WholeBlock => (0..mesh.nodes.len()).collect(),
    };
    // Phase 1 (t in [0, 1]): load ramps; phase 2 (t in [1, 2]): slide, load held.
    let load_amp = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]] };
    let slide_amp = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]] };
    let bcs = vec![Dirichlet { nodes: pulled.clone(), component: 0, value: c.slide_distance, amplitude: slide_amp }];
    let pressure = EdgePressure { edges: mesh.edge_sets["top"].clone(), pressure: c.pressure(), amplitude: load_amp };
    let tributary = mesh.tributary_lengths(&mesh.edge_sets["bottom"]);
    let mut model = Model::new(mesh, c.material.clone(), c.formulation, bcs, vec![], vec![pressure])?;

    // The rigid plane y = 0 from x = 0 to the surface length, material below: walked from right
    // to left so that the material is on the left.
    let surface = RigidTool::from_profile(
        "surface",
        &[ProfilePiece::Line { from: [c.surface_length, 0.0], to: [0.0, 0.0], segments: c.surface_segments }],
        RigidMotion::default(),
    )
    .map_err(|e| ProblemError::Other(e.to_string()))?;
    let n_seg = surface.segments.len();
    let tool = model.add_rigid_tool(surface);
    let master = MasterSurface::new((0..n_seg).map(|s| [NodeRef::Rigid { tool, node: s }, NodeRef::Rigid { tool, node: s + 1 }]).collect());
    let mut slave_nodes: Vec<usize> = tributary.iter().map(|(n, _)| *n).collect();
    slave_nodes.sort_by(|a, b| model.mesh.nodes[*a].x.partial_cmp(&model.mesh.nodes[*b].x).unwrap());
    let area_of = |n: usize| tributary.iter().find(|(m, _)| *m == n).map(|(_, a)| *a).unwrap();
    let slave_areas: Vec<f64> = slave_nodes.iter().map(|n| area_of(*n)).collect();
    let slaves = slave_nodes.iter().zip(&slave_areas).map(|(n, a)| SlaveNode { node: NodeRef::Mesh(*n), area: *a }).collect();
    let bottom: Vec<[NodeRef; 2]> = model.mesh.edge_sets["bottom"].iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect();
    let pair = ContactPair::new("block_on_surface", slaves, master, c.contact.clone(), |n| model.node_position(n))
        .and_then(|p| p.with_slave_surface(&bottom))
        .map_err(|e| ProblemError::Other(e.to_string()))?;
    model.add_contact(pair)?;
    Ok(SlidingBlock { model, layout: BlockLayout { config: config.clone(), pulled, slave_nodes, slave_areas } })
}

impl BlockLayout {
    pub fn outputs(&self, m: &Model) -> SlidingBlockOutputs {
        let states = m.contact_states(0).to_vec();
        let (mut tt, mut tn) = (0.0, 0.0);
        for s in states.iter().filter(|s| s.status != crate::contact::ContactStatus::Open) {
            tt += s.t_t.abs();
            tn += s.t_n;
        }
        let t = m.state().time;
        SlidingBlockOutputs {
            time: t,
            pull_displacement: self.config.slide_distance * (t - 1.0).clamp(0.0, 1.0),
            pulling_reaction: m.reaction(&self.pulled, 0),
            normal_reaction: -m.state().tool_forces[0].y,
            mu_avg: if tn > 0.0 { tt / tn } else { 0.0 },
            max_penetration: m.state().max_penetration,
            node_x: self.slave_nodes.iter().map(|n| m.current_position(*n).x).collect(),
            nodes: states,
        }
    }
}

impl SlidingBlock {
    /// Runs the load program (phase 1 in `load_steps`, phase 2 in `slide_steps` increments, the
    /// solver cutting back where it must), calling `observe` after every committed increment.
    pub fn run(&mut self, observe: impl FnMut(&Model, SlidingBlockOutputs, &IncrementRecord)) -> Result<Vec<IncrementRecord>, SolverError> {
        let c = &self.layout.config;
        let mut solver = NewtonSolver::new(c.newton.clone());
        let phases = [(1.0, c.step_control(c.load_steps)), (2.0, c.step_control(c.slide_steps))];
        let layout = &self.layout;
        super::run_phases(&mut self.model, &mut solver, &phases, |m| layout.outputs(m), observe)
    }

    pub fn outputs(&self) -> SlidingBlockOutputs {
        self.layout.outputs(&self.model)
    }
}
