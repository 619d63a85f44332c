//! The finite-element model: deformable bodies in plane strain (one mesh), rigid tools, contact
//! pairs, boundary conditions and loads, presented to the solver as an `IncrementalProblem`.
//! Committed state (time, displacements, plastic and contact history) and trial state are kept
//! apart: only `commit` changes the former, so an abandoned increment needs no undo.

mod turns;

use std::collections::HashSet;

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use super::loads::{edge_pressure_forces, Dirichlet, EdgePressure, NodalLoad};
use super::sliding_frame::SlidingFrame;
use crate::fe::assembly::Block;
use crate::fe::{solid_q4, DofMap, Formulation, Mesh, Q4Geometry, SparsityPattern};
use crate::contact::{ContactBuffer, ContactContribution, ContactPair, ContactPointState, ContactStatus, FreeCoordinate, NodeKinematics, NodeRef, RigidTool};
use crate::fe::solid::Vector8;
use crate::material::{J2Plasticity, PlasticState};
use crate::solver::{Evaluation, IncrementalProblem, NonlinearProblem, ProblemError, TangentRef};

/// Per Gauss point results kept for output.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PointResult {
    /// Cauchy stress [σxx, σyy, σzz, σxy] (MPa).
    pub cauchy: [f64; 4],
    pub von_mises: f64,
    pub eps_p: f64,
}

/// The committed state: everything needed to restart from this point, bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelState {
    pub time: f64,
    /// Nodal displacements, dof = 2·node + component, followed by the rigid tools' free
    /// coordinates (`Model::tool_coordinates`).
    pub displacement: Vec<f64>,
    pub history: Vec<[PlasticState; 4]>,
    /// Internal minus external force on every dof: the reactions on the constrained ones.
    pub residual: Vec<f64>,
    /// Stresses at the Gauss points, for output.
    pub points: Vec<[PointResult; 4]>,
    /// Per contact pair: the slave nodes' history and the committed master segment lengths.
    pub contact: Vec<(Vec<ContactPointState>, Vec<f64>)>,
    /// Resultant contact force on each rigid tool [N/mm].
    pub tool_forces: Vec<Vector2<f64>>,
    /// Largest penetration over all slave nodes [mm].
    pub max_penetration: f64,
    /// Not physics but solver structure: the dofs of each contact coupling block the sparsity
    /// pattern has grown by, in order. Restoring them restores the same pattern, hence the same
    /// LU ordering and round-off, so a restored state continues bit for bit.
    #[serde(default)]
    pub coupling_blocks: Vec<Vec<usize>>,
    /// Reference node positions of each rigid tool: the built geometry, or a worn one
    /// (`Model::start_stroke` with the geometry update). Empty in states of older versions:
    /// the geometry as built.
    #[serde(default)]
    pub tool_nodes: Vec<Vec<[f64; 2]>>,
    /// The loads and prescribed values the state is in equilibrium with (`Model::load_levels`;
    /// all zero in the initial state). Empty in states of older versions: unknown, so the next
    /// increment is solved.
    #[serde(default)]
    pub load_levels: Vec<f64>,
    /// The last committed increment of `displacement` and of `load_levels`, which
    /// `Predictor::Extrapolated` repeats. Empty in the initial state and in states of older
    /// versions: nothing to extrapolate.
    #[serde(default)]
    pub last_increment: Vec<f64>,
    #[serde(default)]
    pub last_load_increment: Vec<f64>,
}

/// Stiffness of the spring that holds each free coordinate of a rigid tool to its committed
/// value, relative to the constraint rows' E·(1 mm): without it a free roller out of contact has
/// an empty row. Its force, 2e-4 N/mm per mm of the increment's motion for steel, stays well
/// below the Newton tolerance (1e-6 of forces of 1..100 N/mm), so equilibrium is unchanged.
const FREE_COORDINATE_STIFFNESS: f64 = 1e-9;

/// How far along the master surface, in nodes either way, the sparsity pattern reserves a
/// contact coupling ahead of the sliding when it first appears (`Model::reservations`).
const COUPLING_REACH: isize = 2;

/// Fewest elements worth a thread of their own: one costs 1 to 3 µs, a thread tens to start.
const ELEMENTS_PER_THREAD: usize = 128;

/// Buffers of `Model::append_free_coordinates`, reused from one contribution to the next.
#[derive(Clone, Debug, Default)]
struct FreeCoordinateScratch {
    /// (tool, free coordinate) of each generalized coordinate of the contribution.
    coords: Vec<(usize, usize)>,
    /// G = ∂x/∂q (node coordinates × generalized) and J·G.
    g: Vec<f64>,
    jg: Vec<f64>,
    forces: Vec<f64>,
    jacobian: Vec<f64>,
}

#[derive(Clone, Debug)]
pub struct Model {
    pub mesh: Mesh,
    pub material: J2Plasticity,
    pub formulation: Formulation,
    dirichlet: Vec<Dirichlet>,
    nodal_loads: Vec<NodalLoad>,
    pressures: Vec<EdgePressure>,
    geometry: Vec<Q4Geometry>,
    pub rigid_tools: Vec<RigidTool>,
    /// First global dof of each rigid tool's free coordinates (none free: the end of the dofs
    /// when it was added, and an empty range).
    tool_dof_start: Vec<usize>,
    contacts: Vec<ContactPair>,
    dofs: DofMap,
    /// Static blocks (elements, pressure edges, constraint rows) followed by the contact
    /// couplings met so far; the pattern only grows, so its version changes rarely.
    blocks: Vec<Block>,
    pattern: SparsityPattern,
    pattern_version: u64,
    contact_buffer: ContactBuffer,
    /// End of each contact pair's contributions in `contact_buffer`.
    contact_pair_ends: Vec<usize>,
    /// The dof sets of `committed.coupling_blocks`, to tell a reserved coupling from a new one.
    coupling_set: HashSet<Vec<usize>>,
    free_scratch: FreeCoordinateScratch,
    /// Free coordinates held at a value, (dof, value), while the stepper crosses a limit point
    /// of the force that drives them (`IncrementalProblem::hold_unknown`). Not part of the state:
    /// the stepper releases them before it returns, and `restore` does.
    held: Vec<(usize, f64)>,
    /// The free rotations' dofs (`turns`), and the buffer of their local solves.
    rotation_dofs: Vec<usize>,
    turn_buffer: ContactBuffer,
    /// Where each Jacobian entry of each contact contribution goes in `tangent_values`
    /// (`usize::MAX`: a constrained row or a rigid-tool coordinate), found once per evaluation
    /// by the same search that tells whether the pattern must grow.
    contact_positions: Vec<usize>,
    contact_position_offsets: Vec<usize>,
    /// The last tangent evaluation's positions, by contribution (most contributions keep their
    /// dofs from one Newton iteration to the next; the searches were 6 % of the BUT run).
    position_cache: PositionCache,
    /// Element blocks first, then one block per pressure edge, then one per constrained dof.
    pressure_block_start: usize,
    constraint_block_start: usize,
    /// Scale of the constraint rows k·(u − ū), k = E·(1 mm): their residual is then a force
    /// of the size of the element forces, which keeps the line-search energy G(s) = Δu·r
    /// balanced between prescribed and free dofs.
    constraint_stiffness: f64,
    tangent_values: Vec<f64>,

    committed: ModelState,

    trial_time: f64,
    trial_u: Vec<f64>,
    /// Prescribed values at the trial time (meaningful on constrained dofs only).
    prescribed: Vec<f64>,
    trial_history: Vec<[PlasticState; 4]>,
    trial_points: Vec<[PointResult; 4]>,
    /// Each element's output of the last evaluation, computed over `threads` and summed in
    /// element order (not part of the state).
    element_outputs: Vec<Option<Result<crate::fe::solid::SolidElementOutput, crate::material::MaterialError>>>,
    /// Threads of the element and contact kernels (`NewtonSettings::threads`, resolved); the
    /// answers do not depend on it.
    threads: usize,
    trial_residual: Vec<f64>,
    trial_tool_forces: Vec<Vector2<f64>>,
    trial_max_penetration: f64,
    /// Wall time spent in contact evaluation (search, return mapping, AD tangents), accumulated
    /// over the model's life: read by the benchmark.
    pub contact_time: std::time::Duration,
    /// Nodes whose Newton steps follow a fixed rigid tool's profile, if set.
    sliding_frame: Option<SlidingFrame>,
    /// Prescribed displacements that draw the material through fixed tools
    /// (`mark_drawing_drive`): the extrapolating predictor leaves their increments out.
    drawing_drives: Vec<usize>,
}

impl Model {
    pub fn new(
        mesh: Mesh,
        material: J2Plasticity,
        formulation: Formulation,
        dirichlet: Vec<Dirichlet>,
        nodal_loads: Vec<NodalLoad>,
        pressures: Vec<EdgePressure>,
    ) -> Result<Self, ProblemError> {
        material.validate()?;
        let n_nodes = mesh.nodes.len();
        let mut geometry = Vec::with_capacity(mesh.elements.len());
        for e in 0..mesh.elements.len() {
            geometry.push(Q4Geometry::new(&mesh.element_coordinates(e)).ok_or_else(|| ProblemError::Other(format!("element {e} is inverted or degenerate")))?);
        }
        let in_range = |n: &usize| *n < n_nodes;
        for d in &dirichlet {
            if d.component > 1 || !d.nodes.iter().all(in_range) || !d.value.is_finite() {
                return Err(ProblemError::Other(format!("invalid prescribed displacement {d:?}")));
            }
            d.amplitude.validate().map_err(ProblemError::Other)?;
        }
        for l in &nodal_loads {
            if l.component > 1 || !l.nodes.iter().all(in_range) || !l.value.is_finite() {
                return Err(ProblemError::Other(format!("invalid nodal load {l:?}")));
            }
            l.amplitude.validate().map_err(ProblemError::Other)?;
        }
        for p in &pressures {
            if !p.edges.iter().flatten().all(in_range) || !p.pressure.is_finite() {
                return Err(ProblemError::Other("invalid edge pressure".into()));
            }
            p.amplitude.validate().map_err(ProblemError::Other)?;
        }
        let dofs = DofMap::new(n_nodes, dirichlet.iter().flat_map(|d| d.nodes.iter().map(move |n| 2 * n + d.component)));
        let block = |nodes: &[usize]| {
            let cols: Vec<usize> = nodes.iter().flat_map(|n| [2 * n, 2 * n + 1]).collect();
            Block { rows: cols.iter().map(|d| dofs.row(*d)).collect(), cols }
        };
        let mut blocks: Vec<Block> = mesh.elements.iter().map(|e| block(e)).collect();
        let pressure_block_start = blocks.len();
        blocks.extend(pressures.iter().flat_map(|p| p.edges.iter().map(|e| block(e))));
        let constraint_block_start = blocks.len();
        blocks.extend(dofs.constrained_dofs().map(|d| Block { rows: vec![Some(d)], cols: vec![d] }));
        let pattern = SparsityPattern::from_blocks(dofs.n_dofs(), &blocks);
        let n_el = mesh.elements.len();
        let committed = ModelState {
            time: 0.0,
            displacement: vec![0.0; 2 * n_nodes],
            history: vec![[PlasticState::default(); 4]; n_el],
            residual: vec![0.0; 2 * n_nodes],
            points: vec![[PointResult::default(); 4]; n_el],
            contact: Vec::new(),
            tool_forces: Vec::new(),
            max_penetration: 0.0,
            coupling_blocks: Vec::new(),
            tool_nodes: Vec::new(),
            // The initial state carries no load.
            load_levels: vec![0.0; dirichlet.len() + nodal_loads.len() + pressures.len()],
            last_increment: Vec::new(),
            last_load_increment: Vec::new(),
        };
        Ok(Model {
            tangent_values: vec![0.0; pattern.nnz()],
            trial_time: 0.0,
            trial_u: committed.displacement.clone(),
            prescribed: committed.displacement.clone(),
            constraint_block_start,
            constraint_stiffness: material.young,
            trial_history: committed.history.clone(),
            trial_points: vec![[PointResult::default(); 4]; n_el],
            element_outputs: Vec::new(),
            threads: 1,
            trial_residual: vec![0.0; 2 * n_nodes],
            committed,
            mesh,
            material,
            formulation,
            dirichlet,
            nodal_loads,
            pressures,
            geometry,
            dofs,
            blocks,
            pattern,
            pattern_version: 0,
            pressure_block_start,
            rigid_tools: Vec::new(),
            tool_dof_start: Vec::new(),
            contacts: Vec::new(),
            contact_buffer: ContactBuffer::default(),
            contact_pair_ends: Vec::new(),
            coupling_set: HashSet::new(),
            free_scratch: FreeCoordinateScratch::default(),
            held: Vec::new(),
            rotation_dofs: Vec::new(),
            turn_buffer: ContactBuffer::default(),
            contact_positions: Vec::new(),
            contact_position_offsets: Vec::new(),
            position_cache: PositionCache::default(),
            trial_tool_forces: Vec::new(),
            trial_max_penetration: 0.0,
            contact_time: std::time::Duration::ZERO,
            sliding_frame: None,
            drawing_drives: Vec::new(),
        })
    }

    /// Makes the Newton steps of `nodes` follow the profile of a fixed rigid tool (see
    /// `SlidingFrame`): a strip sliding over a curved die corner then stays on it.
    pub fn set_sliding_frame(&mut self, profile: &[crate::contact::ProfilePiece], nodes: Vec<usize>) -> Result<(), ProblemError> {
        if nodes.iter().any(|n| *n >= self.mesh.nodes.len()) {
            return Err(ProblemError::Other("sliding frame: node out of range".into()));
        }
        // A node with a prescribed component keeps the linear step, which meets its constraint.
        let nodes = nodes.into_iter().filter(|n| !self.dofs.is_constrained(2 * n) && !self.dofs.is_constrained(2 * n + 1)).collect();
        self.sliding_frame = Some(SlidingFrame::new(profile, nodes).map_err(|e| ProblemError::Other(format!("sliding frame: {e}")))?);
        Ok(())
    }

    /// Every load and prescribed value at time `t`, in a fixed order: the prescribed
    /// displacements, the nodal loads, the edge pressures, then per rigid tool its prescribed
    /// translation and the forces on its free translations.
    pub fn load_levels(&self, t: f64) -> Vec<f64> {
        let mut levels: Vec<f64> = self.dirichlet.iter().map(|d| d.value * d.amplitude.at(t)).collect();
        levels.extend(self.nodal_loads.iter().map(|l| l.value * l.amplitude.at(t)));
        levels.extend(self.pressures.iter().map(|p| p.pressure * p.amplitude.at(t)));
        for tool in &self.rigid_tools {
            levels.extend(tool.displacement(t).iter());
            levels.extend((0..tool.free.len()).filter(|k| matches!(tool.free[*k], FreeCoordinate::Translation { .. })).map(|k| tool.applied_load(k, t)));
        }
        levels
    }

    /// The time functions of all loads and prescribed values.
    fn amplitudes(&self) -> impl Iterator<Item = &super::loads::Amplitude> {
        let tools = self.rigid_tools.iter().flat_map(|t| {
            std::iter::once(&t.motion.amplitude).chain(t.free.iter().filter_map(|c| match c {
                FreeCoordinate::Translation { amplitude, .. } => Some(amplitude),
                FreeCoordinate::Rotation { .. } => None,
            }))
        });
        self.dirichlet.iter().map(|d| &d.amplitude).chain(self.nodal_loads.iter().map(|l| &l.amplitude)).chain(self.pressures.iter().map(|p| &p.amplitude)).chain(tools)
    }

    /// Marks prescribed displacement `i` as a drawing drive: it pulls the material through
    /// fixed tools, as the draw bead's grip does. `Predictor::Extrapolated` leaves its
    /// increments out (an increment that only draws is not extrapolated): in a draw the
    /// material's last increment says how the material moved where it was, and a node that
    /// repeats it cuts the corner of the tool it wraps (the BUT's mortar run took 114 s
    /// against 99 s with the draw extrapolated; docs/verification.md).
    pub fn mark_drawing_drive(&mut self, i: usize) -> Result<(), ProblemError> {
        if i >= self.dirichlet.len() {
            return Err(ProblemError::Other(format!("no prescribed displacement {i} to mark as drawing (there are {})", self.dirichlet.len())));
        }
        if !self.drawing_drives.contains(&i) {
            self.drawing_drives.push(i);
        }
        Ok(())
    }

    /// Replaces the value and time function of prescribed displacement `i` (e.g. the inputs of a
    /// co-simulation step). Does not touch the committed state.
    pub fn set_dirichlet_drive(&mut self, i: usize, value: f64, amplitude: super::loads::Amplitude) -> Result<(), ProblemError> {
        amplitude.validate().map_err(ProblemError::Other)?;
        let d = self.dirichlet.get_mut(i).ok_or_else(|| ProblemError::Other(format!("no prescribed displacement {i}")))?;
        d.value = value;
        d.amplitude = amplitude;
        Ok(())
    }

    /// Replaces the pressure and time function of edge load `i`.
    pub fn set_pressure_drive(&mut self, i: usize, pressure: f64, amplitude: super::loads::Amplitude) -> Result<(), ProblemError> {
        amplitude.validate().map_err(ProblemError::Other)?;
        let p = self.pressures.get_mut(i).ok_or_else(|| ProblemError::Other(format!("no edge pressure {i}")))?;
        p.pressure = pressure;
        p.amplitude = amplitude;
        Ok(())
    }

    /// Adds a rigid tool; returns its index for `NodeRef::Rigid`. Its free coordinates become
    /// dofs after all the existing ones, with the value 0 in the committed state.
    pub fn add_rigid_tool(&mut self, tool: RigidTool) -> usize {
        // Its entries of `load_levels`, unloaded (the state it joins is the initial one).
        let translations = tool.free.iter().filter(|c| matches!(c, FreeCoordinate::Translation { .. })).count();
        self.committed.load_levels.extend(std::iter::repeat_n(0.0, 2 + translations));
        let dofs = self.dofs.push_free(tool.free.len());
        self.tool_dof_start.push(dofs.start);
        if !dofs.is_empty() {
            for v in [&mut self.committed.displacement, &mut self.committed.residual, &mut self.trial_u, &mut self.trial_residual, &mut self.prescribed] {
                v.resize(dofs.end, 0.0);
            }
            // Each free coordinate's diagonal, so that its row exists while no contact touches
            // the tool (see `FREE_COORDINATE_STIFFNESS`).
            let at = self.blocks.len() - self.committed.coupling_blocks.len();
            self.blocks.splice(at..at, dofs.map(|d| Block { rows: vec![Some(d)], cols: vec![d] }));
            self.rebuild_pattern();
        }
        self.committed.tool_nodes.push(tool.nodes.iter().map(|x| [x.x, x.y]).collect());
        self.rigid_tools.push(tool);
        self.rotation_dofs = self.rotation_dofs();
        self.committed.tool_forces.push(Vector2::zeros());
        self.trial_tool_forces.push(Vector2::zeros());
        self.rigid_tools.len() - 1
    }

    /// Global dofs of tool k's free coordinates.
    fn tool_dofs(&self, tool: usize) -> std::ops::Range<usize> {
        let start = self.tool_dof_start[tool];
        start..start + self.rigid_tools[tool].free.len()
    }

    /// Committed values of tool k's free coordinates (order of `RigidTool::free`) [mm].
    pub fn tool_coordinates(&self, tool: usize) -> &[f64] {
        &self.committed.displacement[self.tool_dofs(tool)]
    }

    /// Committed residual of tool k's free coordinates: minus the contact's generalized force
    /// minus the applied load, plus the holding spring's force (`FREE_COORDINATE_STIFFNESS`),
    /// i.e. what equilibrium leaves unbalanced (for a free roller, the moment over its radius)
    /// [N/mm].
    pub fn tool_coordinate_residuals(&self, tool: usize) -> &[f64] {
        &self.committed.residual[self.tool_dofs(tool)]
    }

    pub fn add_contact(&mut self, mut pair: ContactPair) -> Result<usize, ProblemError> {
        let valid = |n: &NodeRef| match *n {
            NodeRef::Mesh(i) => i < self.mesh.nodes.len(),
            NodeRef::Rigid { tool, node } => tool < self.rigid_tools.len() && node < self.rigid_tools[tool].nodes.len(),
        };
        if !pair.slaves.iter().all(|s| valid(&s.node)) || !pair.master.nodes().all(|n| valid(&n)) {
            return Err(ProblemError::Other(format!("contact pair '{}' refers to unknown nodes", pair.name)));
        }
        let turns = |n: NodeRef| matches!(n, NodeRef::Rigid { tool, .. } if self.rigid_tools[tool].turns());
        pair.set_rigid_derivatives(pair.slaves.iter().any(|s| turns(s.node)) || pair.master.nodes().any(turns)).map_err(ProblemError::Other)?;
        // The couplings a rigid tool's contact can reach go in as static blocks, ahead of the
        // ones added as contact appears (see `ContactPair::coupling_windows`).
        let windows = pair.coupling_windows();
        if !windows.is_empty() {
            let at = self.blocks.len() - self.committed.coupling_blocks.len();
            // A slave tool's free coordinates couple with every window it can reach.
            let mut tools: Vec<usize> = pair.slaves.iter().filter_map(|s| if let NodeRef::Rigid { tool, .. } = s.node { Some(tool) } else { None }).collect();
            tools.sort_unstable();
            tools.dedup();
            let tool_dofs: Vec<usize> = tools.iter().flat_map(|t| self.tool_dofs(*t)).collect();
            let reserved: Vec<Block> = windows
                .iter()
                .map(|nodes| {
                    let mut cols: Vec<usize> = nodes.iter().filter_map(|n| if let NodeRef::Mesh(i) = n { Some(*i) } else { None }).flat_map(|i| [2 * i, 2 * i + 1]).collect();
                    cols.extend_from_slice(&tool_dofs);
                    Block { rows: cols.iter().map(|d| self.dofs.row(*d)).collect(), cols }
                })
                .collect();
            self.blocks.splice(at..at, reserved);
            self.rebuild_pattern();
        }
        // Added to a model in its initial state: the trial positions are the initial ones.
        pair.take_initial_interference(|n| self.trial_position(n)).map_err(|e| ProblemError::Other(format!("contact pair '{}': {e}", pair.name)))?;
        self.committed.contact.push((pair.states().to_vec(), pair.committed_lengths().to_vec()));
        self.contacts.push(pair);
        Ok(self.contacts.len() - 1)
    }

    /// Appends the value positions of contribution `c`'s Jacobian entries to
    /// `contact_positions`; false if one of them is not in the pattern yet.
    /// A contribution with the dofs of one in the last evaluation's list, at about its place
    /// (`PositionCache::get`), takes its cached positions while the pattern stays.
    fn find_contact_positions(&mut self, c: &ContactContribution) -> bool {
        if self.contact_position_offsets.is_empty() {
            self.contact_position_offsets.push(0);
        }
        let n = c.coordinates();
        let start = self.contact_positions.len();
        if let Some(cached) = self.position_cache.get(self.pattern_version, c) {
            self.contact_positions.extend_from_slice(cached);
            self.contact_position_offsets.push(self.contact_positions.len());
            return true;
        }
        self.contact_positions.resize(start + n * n, usize::MAX);
        let mut complete = true;
        // A node's two rows, one column: a block adds both rows of a node, so the second row
        // sits right after the first in the column and one search finds both. The generalized
        // coordinates after the nodes go one row at a time.
        let node_coords = 2 * c.nodes.len();
        for first in (0..node_coords).step_by(2).chain(node_coords..n) {
            let local = if first < node_coords { [Some(first), Some(first + 1)] } else { [Some(first), None] };
            let rows = local.map(|i| i.and_then(|i| c.dof(i)).and_then(|d| self.dofs.row(d)));
            if rows == [None, None] {
                continue;
            }
            for j in 0..n {
                let Some(col) = c.dof(j) else { continue };
                let [p0, p1] = self.pattern.positions_of_rows(rows, col);
                for (i, (row, p)) in rows.iter().zip([p0, p1]).enumerate() {
                    if row.is_some() {
                        complete &= p.is_some();
                        self.contact_positions[start + (first + i) * n + j] = p.unwrap_or(usize::MAX);
                    }
                }
            }
        }
        self.contact_position_offsets.push(self.contact_positions.len());
        complete
    }

    /// The pattern of the current blocks, with its value storage; a new version for the solver's
    /// symbolic factorization.
    fn rebuild_pattern(&mut self) {
        self.pattern = SparsityPattern::from_blocks(self.dofs.n_dofs(), &self.blocks);
        self.tangent_values.resize(self.pattern.nnz(), 0.0);
        self.pattern_version += 1;
    }

    /// `rebuild_pattern` for blocks appended since the pattern was built: their entries are
    /// merged into it (the same pattern, bit for bit, without sorting the others again).
    fn grow_pattern(&mut self) {
        let built = self.pattern.blocks();
        self.pattern = self.pattern.with_blocks_added(&self.blocks[built..]);
        self.tangent_values.resize(self.pattern.nnz(), 0.0);
        self.pattern_version += 1;
    }

    pub fn contacts(&self) -> &[ContactPair] {
        &self.contacts
    }

    /// Committed position of a contact node.
    pub fn node_position(&self, n: NodeRef) -> Vector2<f64> {
        match n {
            NodeRef::Mesh(i) => self.current_position(i),
            NodeRef::Rigid { tool, node } => self.rigid_tools[tool].position(node, self.committed.time, self.tool_coordinates(tool)),
        }
    }

    /// Committed contact history of pair `k`, one entry per slave node.
    pub fn contact_states(&self, k: usize) -> &[ContactPointState] {
        &self.committed.contact[k].0
    }

    /// Σ|t_T|·A / Σ t_N·A over the committed slave nodes in contact of the contact pairs
    /// `pairs`: the friction coefficient the tools see on average (0 without contact).
    pub fn mu_avg(&self, pairs: &[usize]) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for &k in pairs {
            for (st, sl) in self.contact_states(k).iter().zip(&self.contacts[k].slaves).filter(|(st, _)| st.status != ContactStatus::Open) {
                num += st.t_t.abs() * sl.area;
                den += st.t_n * sl.area;
            }
        }
        if den > 0.0 {
            num / den
        } else {
            0.0
        }
    }

    pub fn state(&self) -> &ModelState {
        &self.committed
    }

    /// Restores a state taken from `state()` of this model.
    pub fn restore(&mut self, state: ModelState) -> Result<(), ProblemError> {
        let c = &self.committed;
        let fits = state.displacement.len() == c.displacement.len()
            && state.residual.len() == c.residual.len()
            && state.history.len() == c.history.len()
            && state.points.len() == c.points.len()
            && state.contact.len() == c.contact.len()
            && state.tool_forces.len() == c.tool_forces.len();
        if !fits {
            return Err(ProblemError::Other("state does not fit this model".into()));
        }
        let n_dofs = self.dofs.n_dofs();
        if state.coupling_blocks.iter().flatten().any(|d| *d >= n_dofs) {
            return Err(ProblemError::Other("state does not fit this model (coupling dofs)".into()));
        }
        let tools_fit = state.tool_nodes.is_empty()
            || (state.tool_nodes.len() == self.rigid_tools.len() && state.tool_nodes.iter().zip(&self.rigid_tools).all(|(n, t)| n.len() == t.nodes.len() && n.iter().flatten().all(|v| v.is_finite())));
        if !tools_fit {
            return Err(ProblemError::Other("state does not fit this model (rigid tool nodes)".into()));
        }
        let history_fits = (state.last_increment.is_empty() || state.last_increment.len() == state.displacement.len()) && state.last_increment.iter().chain(&state.last_load_increment).all(|v| v.is_finite());
        if !history_fits {
            return Err(ProblemError::Other("state does not fit this model (last increment)".into()));
        }
        for (pair, (states, lengths)) in self.contacts.iter_mut().zip(&state.contact) {
            pair.set_states(states.clone(), lengths.clone()).map_err(ProblemError::Other)?;
        }
        if state.coupling_blocks != self.committed.coupling_blocks {
            self.replace_coupling_blocks(self.committed.coupling_blocks.len(), &state.coupling_blocks);
        }
        // Last, after everything that can refuse the state.
        for (tool, nodes) in self.rigid_tools.iter_mut().zip(&state.tool_nodes) {
            for (x, n) in tool.nodes.iter_mut().zip(nodes) {
                *x = Vector2::from(*n);
            }
        }
        self.committed = state;
        self.held.clear();
        Ok(())
    }

    /// Makes this freshly built model's committed state, its initial one, the start of a new
    /// stroke on worn tools: the slave nodes' tool history (alpha, slip, frictional work, wear)
    /// comes from `worn`, a state of a model built from the same configuration, and so do the turns of
    /// free rollers (their worn nodes stay where they wore); the workpiece and every other
    /// history start afresh at `time`. With `update_geometry`, every rigid slave node moves
    /// into its tool by its accumulated wear depth along the tool's outward normal (of the
    /// geometry as built), so that pressure and wear redistribute on the worn surface.
    pub fn start_stroke(&mut self, worn: &ModelState, time: f64, update_geometry: bool) -> Result<(), ProblemError> {
        let mut st = self.committed.clone();
        let fits = worn.displacement.len() == st.displacement.len() && worn.contact.len() == st.contact.len() && worn.contact.iter().zip(&st.contact).all(|(a, b)| a.0.len() == b.0.len());
        if !fits || !time.is_finite() {
            return Err(ProblemError::Other("worn state does not fit this model".into()));
        }
        for (pair, ((fresh, _), (old, _))) in self.contacts.iter().zip(st.contact.iter_mut().zip(&worn.contact)) {
            for (f, o) in fresh.iter_mut().zip(old) {
                *f = ContactPointState { alpha: o.alpha, mu: pair.params.friction.mu(o.alpha), slip: o.slip, work: o.work, wear: o.wear, wear_measure: o.wear_measure, ..*f };
            }
        }
        for (tool, t) in self.rigid_tools.iter().enumerate() {
            for (k, d) in self.tool_dofs(tool).enumerate() {
                if matches!(t.free[k], FreeCoordinate::Rotation { .. }) {
                    st.displacement[d] = worn.displacement[d];
                }
            }
        }
        if update_geometry {
            for (pair, (states, _)) in self.contacts.iter().zip(&worn.contact) {
                for (slave, o) in pair.slaves.iter().zip(states) {
                    if let NodeRef::Rigid { tool, node } = slave.node {
                        let t = &self.rigid_tools[tool];
                        let moved = t.nodes[node] - o.wear * t.outward_normal(node);
                        st.tool_nodes[tool][node] = [moved.x, moved.y];
                    }
                }
            }
        }
        st.time = time;
        self.restore(st)
    }

    pub fn dofs(&self) -> &DofMap {
        &self.dofs
    }

    pub fn pattern(&self) -> &SparsityPattern {
        &self.pattern
    }

    pub fn displacement(&self, node: usize) -> Vector2<f64> {
        Vector2::new(self.committed.displacement[2 * node], self.committed.displacement[2 * node + 1])
    }

    pub fn current_position(&self, node: usize) -> Vector2<f64> {
        self.mesh.nodes[node] + self.displacement(node)
    }

    /// Sum of the reaction forces (internal minus external) on `nodes` in `component`.
    pub fn reaction(&self, nodes: &[usize], component: usize) -> f64 {
        nodes.iter().map(|n| self.committed.residual[2 * n + component]).sum()
    }

    pub fn points(&self) -> &[[PointResult; 4]] {
        &self.committed.points
    }

    fn element_displacement(&self, e: usize) -> Vector8 {
        let mut u = Vector8::zeros();
        for (a, n) in self.mesh.elements[e].iter().enumerate() {
            u[2 * a] = self.trial_u[2 * n];
            u[2 * a + 1] = self.trial_u[2 * n + 1];
        }
        u
    }
}

impl NonlinearProblem for Model {
    fn size(&self) -> usize {
        self.dofs.n_dofs()
    }

    fn step_to(&self, x: &[f64], dx: &[f64], step: f64, out: &mut [f64]) {
        crate::solver::problem::linear_step(x, dx, step, out);
        if let Some(frame) = &self.sliding_frame {
            for &n in &frame.nodes {
                let at = self.mesh.nodes[n] + Vector2::new(x[2 * n], x[2 * n + 1]);
                let d = frame.step(at, Vector2::new(dx[2 * n], dx[2 * n + 1]) * step);
                (out[2 * n], out[2 * n + 1]) = (x[2 * n] + d.x, x[2 * n + 1] + d.y);
            }
        }
    }

    fn evaluate(&mut self, x: &[f64], residual: &mut [f64], with_tangent: bool) -> Result<Evaluation, ProblemError> {
        self.trial_u.copy_from_slice(x);
        // Contact first: its couplings may have to join the pattern before assembly.
        let t0 = std::time::Instant::now();
        let noise = self.evaluate_contact(with_tangent);
        self.contact_time += t0.elapsed();
        let noise = noise?;
        self.trial_residual.iter_mut().for_each(|v| *v = 0.0);
        if with_tangent {
            self.tangent_values.iter_mut().for_each(|v| *v = 0.0);
        }
        let mut internal_sq = 0.0;
        // The elements' kernels over the threads, each into its own slot; then summed in
        // element order, as one thread would.
        let mut outputs = std::mem::take(&mut self.element_outputs);
        outputs.clear();
        outputs.resize_with(self.mesh.elements.len(), || None);
        crate::parallel::for_each_slot(self.threads, ELEMENTS_PER_THREAD, &mut outputs, |e, slot| {
            let u = self.element_displacement(e);
            *slot = Some(solid_q4(self.formulation, &self.material, &self.geometry[e], &u, &self.committed.history[e], with_tangent));
        });
        for e in 0..self.mesh.elements.len() {
            let out = match outputs[e].take().expect("every element evaluated") {
                Ok(out) => out,
                Err(source) => {
                    self.element_outputs = outputs;
                    return Err(ProblemError::Element { element: e, source });
                }
            };
            for (a, n) in self.mesh.elements[e].iter().enumerate() {
                self.trial_residual[2 * n] += out.residual[2 * a];
                self.trial_residual[2 * n + 1] += out.residual[2 * a + 1];
            }
            internal_sq += out.residual.norm_squared();
            if with_tangent {
                // nalgebra is column-major; the pattern expects row-major blocks.
                self.pattern.add_block(e, out.tangent.transpose().as_slice(), &mut self.tangent_values);
            }
            self.trial_history[e] = out.points.map(|p| p.state);
            self.trial_points[e] = out.points.map(|p| PointResult { cauchy: p.cauchy, von_mises: crate::material::j2::von_mises(&p.cauchy), eps_p: p.state.eps_p });
        }
        self.element_outputs = outputs;

        let t = self.trial_time;
        let mut external_sq = 0.0;
        for l in &self.nodal_loads {
            let f = l.value * l.amplitude.at(t);
            for n in &l.nodes {
                self.trial_residual[2 * n + l.component] -= f;
                external_sq += f * f;
            }
        }
        let mut block = self.pressure_block_start;
        for p in &self.pressures {
            let pr = p.pressure * p.amplitude.at(t);
            for [a, b] in &p.edges {
                let pos = |n: usize| [self.mesh.nodes[n].x + self.trial_u[2 * n], self.mesh.nodes[n].y + self.trial_u[2 * n + 1]];
                let (f, df) = edge_pressure_forces(pr, pos(*a), pos(*b));
                for (i, n) in [a, a, b, b].iter().enumerate() {
                    self.trial_residual[2 * **n + i % 2] -= f[i];
                    external_sq += f[i] * f[i];
                }
                if with_tangent {
                    // residual = f_int − f_ext, so the load adds −df to the tangent.
                    let mut local = [0.0; 16];
                    for (l, v) in local.iter_mut().zip(df.iter().flatten()) {
                        *l = -v;
                    }
                    self.pattern.add_block(block, &local, &mut self.tangent_values);
                }
                block += 1;
            }
        }

        for (ci, c) in self.contact_buffer.iter().enumerate() {
            let n = c.coordinates();
            for i in 0..n {
                if let Some(d) = c.dof(i) {
                    self.trial_residual[d] -= c.forces[i];
                }
                external_sq += c.forces[i] * c.forces[i];
            }
            if with_tangent {
                let positions = &self.contact_positions[self.contact_position_offsets[ci]..self.contact_position_offsets[ci + 1]];
                for (p, v) in positions.iter().zip(&c.jacobian) {
                    if *p != usize::MAX {
                        self.tangent_values[*p] -= v;
                    }
                }
            }
        }

        // The rigid tools' free coordinates: the applied load, and a spring to the committed value
        // that keeps the row regular while no contact holds the tool.
        let spring = FREE_COORDINATE_STIFFNESS * self.constraint_stiffness;
        for (tool, start) in self.tool_dof_start.iter().enumerate() {
            for k in 0..self.rigid_tools[tool].free.len() {
                let d = start + k;
                let load = self.rigid_tools[tool].applied_load(k, t);
                let travel = x[d] - self.committed.displacement[d];
                // A tool pushed by a load that no contact holds runs off until the spring holds
                // it: refuse such a state (the solver cuts back) instead of converging to it.
                if travel.abs() > 1.0 + 1e-3 * load.abs() / spring {
                    let name = &self.rigid_tools[tool].name;
                    return Err(ProblemError::Other(format!("rigid tool '{name}': free coordinate {k} moved {travel:.3e} mm in one increment; its load {load:.3e} N/mm is not held by any contact")));
                }
                self.trial_residual[d] += spring * travel - load;
                external_sq += load * load;
                if with_tangent {
                    let p = self.pattern.position(d, d).expect("free coordinates have their diagonal in the pattern");
                    self.tangent_values[p] += spring;
                }
            }
        }

        let k = self.constraint_stiffness;
        for (d, r) in residual.iter_mut().enumerate() {
            *r = if self.dofs.is_constrained(d) { k * (x[d] - self.prescribed[d]) } else { self.trial_residual[d] };
        }
        if with_tangent {
            for (i, _) in self.dofs.constrained_dofs().enumerate() {
                self.pattern.add_block(self.constraint_block_start + i, &[k], &mut self.tangent_values);
            }
        }
        // A held coordinate: a spring of the constraint rows' stiffness to its value, on top of its
        // own row (`trial_residual`, and so the committed residual, keeps what the load and the
        // contact leave unbalanced: the stepper reads it).
        for &(d, v) in &self.held {
            residual[d] += k * (x[d] - v);
            if with_tangent {
                let p = self.pattern.position(d, d).expect("free coordinates have their diagonal in the pattern");
                self.tangent_values[p] += k;
            }
        }
        Ok(Evaluation { force_scale: internal_sq.sqrt().max(external_sq.sqrt()), noise })
    }

    fn tangent(&self) -> TangentRef<'_> {
        // The rigid tools' free coordinates, after the mesh's dofs: the tools held, the mesh's block
        // is the tangent of fixed tools, which is regular.
        TangentRef { version: self.pattern_version, symbolic: self.pattern.symbolic(), values: &self.tangent_values, border: self.dofs.n_dofs() - 2 * self.mesh.nodes.len() }
    }

    /// The free rollers' turns, from their zero moment (`turns`).
    fn solve_local(&mut self, x: &mut [f64]) -> Result<(), ProblemError> {
        self.balance_turns(x)
    }

    fn locally_solved(&self) -> &[usize] {
        &self.rotation_dofs
    }

    fn set_threads(&mut self, threads: usize) {
        self.threads = threads.max(1);
    }
}

impl Model {
    /// (reference position, trial displacement, committed displacement) of a contact node.
    fn trial_position(&self, n: NodeRef) -> NodeKinematics {
        match n {
            NodeRef::Mesh(i) => {
                let c = &self.committed.displacement;
                (self.mesh.nodes[i], Vector2::new(self.trial_u[2 * i], self.trial_u[2 * i + 1]), Vector2::new(c[2 * i], c[2 * i + 1]))
            }
            NodeRef::Rigid { tool, node } => {
                let t = &self.rigid_tools[tool];
                let dofs = self.tool_dofs(tool);
                let trial = t.node_displacement(node, self.trial_time, &self.trial_u[dofs.clone()]);
                let committed = t.node_displacement(node, self.committed.time, &self.committed.displacement[dofs]);
                (t.nodes[node], trial, committed)
            }
        }
    }

    /// Appends to `c` the free coordinates of the rigid tools among its nodes: the generalized
    /// forces Q_a = Σ_i (∂x_i/∂q_a)·f_i and their Jacobian by the chain rule,
    /// dQ_a/dq_b = Gᵀ J G + Σ_i f_i·∂²x_i/∂q_a∂q_b, with the couplings GᵀJ and JG to the
    /// other coordinates (G = ∂x/∂q of the tools' nodes, J = d forces / d x).
    fn append_free_coordinates(&self, c: &mut ContactContribution, scratch: &mut FreeCoordinateScratch) {
        let FreeCoordinateScratch { coords, g, jg, forces, jacobian } = scratch;
        coords.clear();
        for n in &c.nodes {
            if let NodeRef::Rigid { tool, .. } = *n {
                if !coords.iter().any(|(t, _)| *t == tool) {
                    coords.extend((0..self.rigid_tools[tool].free.len()).map(|k| (tool, k)));
                }
            }
        }
        if coords.is_empty() {
            return;
        }
        let (n, m) = (2 * c.nodes.len(), coords.len());
        let q = |tool: usize| &self.trial_u[self.tool_dofs(tool)];
        g.clear();
        g.resize(n * m, 0.0);
        for (a, (tool, k)) in coords.iter().enumerate() {
            for (i, node) in c.nodes.iter().enumerate() {
                if let NodeRef::Rigid { tool: t, node: j } = *node {
                    if t == *tool {
                        let d = self.rigid_tools[t].position_derivative(j, *k, q(t));
                        g[2 * i * m + a] = d.x;
                        g[(2 * i + 1) * m + a] = d.y;
                    }
                }
            }
        }
        let nn = n + m;
        let (f, jac) = (&c.forces, &c.jacobian);
        forces.clear();
        forces.resize(nn, 0.0);
        jacobian.clear();
        jacobian.resize(nn * nn, 0.0);
        forces[..n].copy_from_slice(f);
        for a in 0..m {
            forces[n + a] = (0..n).map(|i| g[i * m + a] * f[i]).sum();
        }
        // J G (n × m) first: it gives the column block and, with Gᵀ, the corner.
        jg.clear();
        jg.resize(n * m, 0.0);
        for i in 0..n {
            jacobian[i * nn..i * nn + n].copy_from_slice(&jac[i * n..(i + 1) * n]);
            for b in 0..m {
                jg[i * m + b] = (0..n).map(|j| jac[i * n + j] * g[j * m + b]).sum();
                jacobian[i * nn + n + b] = jg[i * m + b];
            }
        }
        for a in 0..m {
            for j in 0..n {
                jacobian[(n + a) * nn + j] = (0..n).map(|i| g[i * m + a] * jac[i * n + j]).sum();
            }
            for b in 0..m {
                let mut v: f64 = (0..n).map(|i| g[i * m + a] * jg[i * m + b]).sum();
                let ((ta, ka), (tb, kb)) = (coords[a], coords[b]);
                if ta == tb {
                    for (i, node) in c.nodes.iter().enumerate() {
                        if let NodeRef::Rigid { tool, node: j } = *node {
                            if tool == ta {
                                let h = self.rigid_tools[ta].position_second_derivative(j, ka, kb, q(ta));
                                v += f[2 * i] * h.x + f[2 * i + 1] * h.y;
                            }
                        }
                    }
                }
                jacobian[(n + a) * nn + n + b] = v;
            }
        }
        // Swapped, not moved: both sides keep their storage for the next contribution.
        std::mem::swap(&mut c.forces, forces);
        std::mem::swap(&mut c.jacobian, jacobian);
        c.generalized.clear();
        c.generalized.extend(coords.iter().map(|(t, k)| self.tool_dof_start[*t] + k));
    }

    /// Evaluates every contact pair at the trial state into `contact_buffer`, grows the pattern
    /// when a coupling is new, and sums the forces on the rigid tools. Returns the round-off
    /// noise of the contact forces.
    fn evaluate_contact(&mut self, with_tangent: bool) -> Result<f64, ProblemError> {
        let mut buffer = std::mem::take(&mut self.contact_buffer);
        buffer.clear();
        let mut contacts = std::mem::take(&mut self.contacts);
        let mut noise_sq = 0.0;
        let mut result = Ok(());
        self.contact_pair_ends.clear();
        for pair in contacts.iter_mut() {
            match pair.evaluate(|n| self.trial_position(n), with_tangent, self.threads, &mut buffer) {
                Ok(n) => noise_sq += n * n,
                Err(e) => {
                    result = Err(ProblemError::Other(format!("contact pair '{}': {e}", pair.name)));
                    break;
                }
            }
            self.contact_pair_ends.push(buffer.len());
        }
        self.trial_max_penetration = contacts.iter().flat_map(|p| p.trial_states()).map(|s| s.penetration).fold(0.0, f64::max);
        self.contacts = contacts;
        result?;
        let mut scratch = std::mem::take(&mut self.free_scratch);
        for c in buffer.iter_mut() {
            self.append_free_coordinates(c, &mut scratch);
        }
        self.free_scratch = scratch;

        for f in self.trial_tool_forces.iter_mut() {
            *f = Vector2::zeros();
        }
        let mut grow = false;
        self.contact_positions.clear();
        self.contact_position_offsets.clear();
        self.position_cache.rewind();
        for (index, c) in buffer.iter().enumerate() {
            for (k, n) in c.nodes.iter().enumerate() {
                if let NodeRef::Rigid { tool, .. } = n {
                    self.trial_tool_forces[*tool] += Vector2::new(c.forces[2 * k], c.forces[2 * k + 1]);
                }
            }
            if with_tangent && !self.find_contact_positions(c) {
                // The coupling and its copies slid a few nodes along the master, each a block of
                // its own (one block widened over all of them filled the LU more than it saved:
                // node to segment, 30 mm, 19.0 s as is, 2 segments wider 20.0 s, 4 23.4 s).
                // BUT, mortar, 30 mm: 1276 symbolic analyses and 99.7 s without the copies, 436
                // and 93.1 s with a reach of 2, 311 and no faster with 3 (the LU fills more); at
                // refinement 2 1676 against 912, and no faster (docs/verification.md).
                let pair = self.contact_pair_ends.partition_point(|end| *end <= index);
                let mut reserved = Vec::new();
                self.reservations(pair, c, &mut reserved);
                for cols in reserved {
                    if self.coupling_set.insert(cols.clone()) {
                        self.blocks.push(self.coupling_block(&cols));
                        self.committed.coupling_blocks.push(cols);
                    }
                }
                grow = true;
            }
        }
        if grow {
            self.grow_pattern();
            // Every position moved: find them again in the new pattern (all there now).
            self.contact_positions.clear();
            self.contact_position_offsets.clear();
            self.position_cache.rewind();
            for c in buffer.iter() {
                let complete = self.find_contact_positions(c);
                debug_assert!(complete);
            }
        }
        if with_tangent {
            self.position_cache.store(self.pattern_version, buffer.iter(), &self.contact_positions, &self.contact_position_offsets);
        }
        self.contact_buffer = buffer;
        Ok(noise_sq.sqrt())
    }
}

impl IncrementalProblem for Model {
    fn time(&self) -> f64 {
        self.committed.time
    }

    fn begin_increment(&mut self, time: f64, x: &mut Vec<f64>) -> Result<(), ProblemError> {
        if !time.is_finite() {
            return Err(ProblemError::Other(format!("non-finite target time {time}")));
        }
        self.trial_time = time;
        for d in &self.dirichlet {
            let v = d.value * d.amplitude.at(time);
            for n in &d.nodes {
                self.prescribed[2 * n + d.component] = v;
            }
        }
        x.clone_from(&self.committed.displacement);
        Ok(())
    }

    /// x += rho · (the last committed increment of the mesh's dofs), rho being the projection of this increment's
    /// change of the loads and prescribed values on the last one's: the same rate goes on
    /// (rho = 1 for equal increments), a reversal goes back (rho = -1), a hold or a change to other
    /// drives adds nothing (rho = 0), and a drawing drive's increments (`mark_drawing_drive`)
    /// are left out of both the change and the last one. Bounded to |rho| <= 2, the
    /// most the step control grows an increment by in one go.
    fn extrapolate(&self, time: f64, x: &mut [f64]) {
        let c = &self.committed;
        let now = self.load_levels(time);
        if c.last_increment.len() != x.len() || c.last_load_increment.len() != now.len() || c.load_levels.len() != now.len() {
            return;
        }
        let (mut along, mut last) = (0.0, 0.0);
        // The levels start with the prescribed displacements (`load_levels`).
        for (k, ((l, l0), d)) in now.iter().zip(&c.load_levels).zip(&c.last_load_increment).enumerate() {
            if self.drawing_drives.contains(&k) {
                continue;
            }
            along += (l - l0) * d;
            last += d * d;
        }
        if !(last > 0.0) {
            return;
        }
        let rho = (along / last).clamp(-2.0, 2.0);
        // The mesh's dofs, and the free translations that a force presses on the workpiece. Other
        // free coordinates start where they were committed: out of contact nothing brings one
        // back (its holding spring's force is far below the tolerance), so an extrapolated one
        // would drift on at its last rate, an idle hold-down pad sinking away from the sheet
        // increment by increment.
        let n_mesh = 2 * self.mesh.nodes.len();
        for (xi, d) in x[..n_mesh].iter_mut().zip(&c.last_increment) {
            *xi += rho * d;
        }
        for (k, tool) in self.rigid_tools.iter().enumerate() {
            for (j, free) in tool.free.iter().enumerate() {
                if matches!(free, FreeCoordinate::Translation { .. }) && tool.applied_load(j, time) != 0.0 {
                    let dof = self.tool_dof_start[k] + j;
                    x[dof] += rho * c.last_increment[dof];
                }
            }
        }
    }

    fn commit(&mut self, x: &[f64]) {
        debug_assert_eq!(x, self.trial_u.as_slice());
        let levels = self.load_levels(self.trial_time);
        self.committed.last_increment = self.trial_u.iter().zip(&self.committed.displacement).map(|(a, b)| a - b).collect();
        self.committed.last_load_increment = if levels.len() == self.committed.load_levels.len() { levels.iter().zip(&self.committed.load_levels).map(|(a, b)| a - b).collect() } else { Vec::new() };
        self.committed.time = self.trial_time;
        self.committed.displacement.clone_from(&self.trial_u);
        self.committed.history.clone_from(&self.trial_history);
        self.committed.residual.clone_from(&self.trial_residual);
        self.committed.points.clone_from(&self.trial_points);
        for (pair, slot) in self.contacts.iter_mut().zip(self.committed.contact.iter_mut()) {
            pair.commit();
            slot.0.clone_from(&pair.states().to_vec());
            slot.1.clone_from(&pair.committed_lengths().to_vec());
        }
        self.committed.tool_forces.clone_from(&self.trial_tool_forces);
        self.committed.max_penetration = self.trial_max_penetration;
        self.committed.load_levels = levels;
        self.prune_stale_couplings();
    }

    fn loads_change(&self, time: f64) -> bool {
        let t0 = self.committed.time;
        let level_changes = |t: f64| self.load_levels(t) != self.committed.load_levels;
        level_changes(time) || self.amplitudes().any(|a| a.kinks_between(t0.min(time), t0.max(time)).any(level_changes))
    }

    fn hold(&mut self, time: f64) {
        self.committed.time = time;
        self.trial_time = time;
    }

    /// The free translations pressed by a load at `time`, each with the sign of its load.
    fn force_driven(&self, time: f64) -> Vec<(usize, f64)> {
        let mut out = Vec::new();
        for (tool, start) in self.tool_dof_start.iter().enumerate() {
            for (k, free) in self.rigid_tools[tool].free.iter().enumerate() {
                let load = self.rigid_tools[tool].applied_load(k, time);
                if matches!(free, FreeCoordinate::Translation { .. }) && load != 0.0 {
                    out.push((start + k, load.signum()));
                }
            }
        }
        out
    }

    fn hold_unknown(&mut self, index: usize, value: Option<f64>) {
        self.held.retain(|(d, _)| *d != index);
        if let Some(v) = value {
            self.held.push((index, v));
        }
    }

    fn unbalanced(&self, index: usize) -> f64 {
        self.trial_residual[index]
    }
}

impl Model {
    /// Drops the contact coupling blocks that no contribution of the converged state uses, once
    /// they are more than half of them. The pattern grows as the sheet slides under a
    /// deformable tool (a blank holder node meets segment after segment), and the couplings it
    /// has passed stay as zeros that the LU fills and factors (BUT, refinement 1 at 25 mm of
    /// pull: 8992 of the 10800 entries added after clamping are zero, measured). Done at commit,
    /// so that the pruned list is part of the committed state and a restored state rebuilds the
    /// same pattern.
    fn prune_stale_couplings(&mut self) {
        if self.committed.coupling_blocks.is_empty() {
            return;
        }
        // What the converged contact would reserve afresh: the couplings of its contributions
        // that needed blocks of their own, with their reach. Rebuilt once the pattern holds
        // twice that (the contact has slid on), so that the LU does not fill with couplings
        // left behind.
        let mut fresh: Vec<Vec<usize>> = Vec::new();
        let mut seen = HashSet::new();
        let mut reserved = Vec::new();
        for (index, c) in self.contact_buffer.iter().enumerate() {
            if !self.coupling_set.contains(&coupling_dofs(c)) {
                continue;
            }
            let pair = self.contact_pair_ends.partition_point(|end| *end <= index);
            self.reservations(pair, c, &mut reserved);
            fresh.extend(reserved.drain(..).filter(|cols| seen.insert(cols.clone())));
        }
        if self.committed.coupling_blocks.len() <= 2 * fresh.len().max(1) {
            return;
        }
        let current = self.committed.coupling_blocks.len();
        self.replace_coupling_blocks(current, &fresh);
        self.committed.coupling_blocks = fresh;
    }

    /// The coupling blocks reserved for contribution `c` of contact pair `pair`: its own dofs,
    /// and those of the same contribution slid by up to `COUPLING_REACH` nodes either way along
    /// the master surface. The sparsity pattern then grows, and the LU is analysed anew, once
    /// per few segments of sliding instead of at every segment the contact reaches.
    fn reservations(&self, pair: usize, c: &ContactContribution, out: &mut Vec<Vec<usize>>) {
        out.clear();
        out.push(coupling_dofs(c));
        let Some(pair) = self.contacts.get(pair) else { return };
        let mut nodes = Vec::with_capacity(c.nodes.len());
        for shift in (-COUPLING_REACH..=COUPLING_REACH).filter(|s| *s != 0) {
            if !pair.shifted_along_master(&c.nodes, shift, &mut nodes) {
                continue;
            }
            out.push(node_dofs(&nodes, &c.generalized));
        }
    }

    /// Replaces the last `current` blocks (the contact couplings) by `couplings` and rebuilds the
    /// pattern.
    fn replace_coupling_blocks(&mut self, current: usize, couplings: &[Vec<usize>]) {
        self.blocks.truncate(self.blocks.len() - current);
        for cols in couplings {
            self.blocks.push(self.coupling_block(cols));
        }
        self.coupling_set = couplings.iter().cloned().collect();
        self.rebuild_pattern();
    }

    /// The assembly block of a contact coupling over the dofs `cols`.
    fn coupling_block(&self, cols: &[usize]) -> Block {
        Block { rows: cols.iter().map(|d| self.dofs.row(*d)).collect(), cols: cols.to_vec() }
    }
}

/// Positions of the contact contributions of the last tangent evaluation (`Model::
/// find_contact_positions`), with the dofs they were found for.
#[derive(Clone, Debug, Default)]
struct PositionCache {
    version: u64,
    dofs: Vec<Option<usize>>,
    dof_offsets: Vec<usize>,
    positions: Vec<usize>,
    offsets: Vec<usize>,
    /// The cached contribution the next lookup tries first.
    cursor: usize,
}

/// How many cached contributions past the cursor a lookup tries: the contributions come in the
/// same order as in the last evaluation, less the ones that left and plus the new ones, and a
/// segment entering or leaving the contact shifts all that follow it.
const POSITION_CACHE_WINDOW: usize = 8;

impl PositionCache {
    /// Starts a pass over the contributions in their order.
    fn rewind(&mut self) {
        self.cursor = 0;
    }

    /// The positions cached for a contribution with the dofs of `c`: the next cached one, or one
    /// of the few after it (then the ones skipped left the contact). A miss leaves the cursor (a
    /// new contribution).
    fn get(&mut self, version: u64, c: &ContactContribution) -> Option<&[usize]> {
        if version != self.version {
            return None;
        }
        let cached = self.offsets.len().min(self.dof_offsets.len()).saturating_sub(1);
        let found = (self.cursor..cached.min(self.cursor + POSITION_CACHE_WINDOW)).find(|&k| {
            let dofs = &self.dofs[self.dof_offsets[k]..self.dof_offsets[k + 1]];
            dofs.len() == c.coordinates() && dofs.iter().enumerate().all(|(i, d)| *d == c.dof(i))
        })?;
        self.cursor = found + 1;
        Some(&self.positions[self.offsets[found]..self.offsets[found + 1]])
    }

    fn store<'a>(&mut self, version: u64, contributions: impl Iterator<Item = &'a ContactContribution>, positions: &[usize], offsets: &[usize]) {
        self.version = version;
        self.positions.clear();
        self.positions.extend_from_slice(positions);
        self.offsets.clear();
        self.offsets.extend_from_slice(offsets);
        self.dofs.clear();
        self.dof_offsets.clear();
        self.dof_offsets.push(0);
        for c in contributions {
            self.dofs.extend((0..c.coordinates()).map(|k| c.dof(k)));
            self.dof_offsets.push(self.dofs.len());
        }
    }
}

/// The dofs a contact contribution couples, sorted and without repeats: its coupling block's
/// columns.
fn coupling_dofs(c: &ContactContribution) -> Vec<usize> {
    node_dofs(&c.nodes, &c.generalized)
}

/// The dofs of mesh nodes `nodes` (rigid-tool nodes have none) and the generalized dofs
/// `generalized`, sorted and without repeats.
fn node_dofs(nodes: &[NodeRef], generalized: &[usize]) -> Vec<usize> {
    let mut cols: Vec<usize> = nodes.iter().filter_map(|n| if let NodeRef::Mesh(i) = n { Some(*i) } else { None }).flat_map(|i| [2 * i, 2 * i + 1]).chain(generalized.iter().copied()).collect();
    cols.sort_unstable();
    cols.dedup();
    cols
}

#[cfg(test)]
mod position_cache_tests {
    use super::*;

    fn contribution(nodes: &[usize]) -> ContactContribution {
        ContactContribution { nodes: nodes.iter().map(|n| NodeRef::Mesh(*n)).collect(), ..Default::default() }
    }

    /// Caches contributions on nodes [0, 1], [1, 2], [2, 3] (positions 10·k + coordinate), then
    /// looks up `order` in one pass: the positions found, or None.
    fn lookups(order: &[&[usize]]) -> Vec<Option<Vec<usize>>> {
        let cached: Vec<ContactContribution> = [[0, 1], [1, 2], [2, 3]].iter().map(|n| contribution(n)).collect();
        let positions: Vec<usize> = (0..3).flat_map(|k| (0..16).map(move |i| 10 * k + i)).collect();
        let offsets: Vec<usize> = (0..=3).map(|k| 16 * k).collect();
        let mut cache = PositionCache::default();
        cache.store(7, cached.iter(), &positions, &offsets);
        cache.rewind();
        order.iter().map(|nodes| cache.get(7, &contribution(nodes)).map(|p| p.to_vec())).collect()
    }

    #[test]
    fn a_contribution_that_enters_or_leaves_does_not_shift_the_cache_off_the_ones_after_it() {
        let at = |k: usize| Some((0..16).map(|i| 10 * k + i).collect::<Vec<_>>());
        // Unchanged.
        assert_eq!(lookups(&[&[0, 1], &[1, 2], &[2, 3]]), vec![at(0), at(1), at(2)]);
        // A new contribution after the first: a miss, and the two after it still hit.
        assert_eq!(lookups(&[&[0, 1], &[5, 6], &[1, 2], &[2, 3]]), vec![at(0), None, at(1), at(2)]);
        // The middle one left: the last one is found past it.
        assert_eq!(lookups(&[&[0, 1], &[2, 3]]), vec![at(0), at(2)]);
        // Other dofs at a cached place never take its positions.
        assert_eq!(lookups(&[&[0, 2]]), vec![None]);
    }
}
