//! The SlidingBlock FMU (report §3.1): inputs drive the block's pull and normal load, each
//! doStep runs the Newton FE solver over adaptive internal increments.
//!
//! Inputs: `tool_displacement` [m] is the horizontal displacement of the pulled top edge,
//! `blank_holder_force` [N] the vertical load on the block (20 MPa on a 10 mm block of the
//! default 1 mm width is 200 N). Both are interpolated linearly from their values at the start
//! of the step to the new ones across the step. Wear stations: `wear_depth[i]` is the wear of
//! the block's bottom (the slave surface, as in the report's wear map) at
//! `wear_station_x[i]`, i mm from the block's left end in the reference configuration;
//! with `mesh_refinement` = 1 the stations are the slave nodes, finer meshes are interpolated.

use serde::{Deserialize, Serialize};

use super::serialization::{read_envelope, write_envelope};
use super::variables::{Causality, Decl, VarType, Variability, VariableTable};
use super::Slave;
use crate::model::{Amplitude, ModelState};
use crate::scenarios::sliding_block::{self, SlidingBlock, SlidingBlockConfig};
use crate::solver::{NewtonSolver, StepControl, Stepper};

pub const MODEL_IDENTIFIER: &str = "SlidingBlock";
pub const RESOURCE_FILE: &str = "sliding_block.json";
pub const STATIONS: usize = 11;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    Mu0,
    MuA(usize),
    Omega,
    KOverH,
    PenaltyNormal,
    PenaltyTangential,
    Young,
    Poisson,
    HardeningK,
    HardeningEps0,
    HardeningN,
    Width,
    MeshRefinement,
    MaxIncrement,
    MaxIncrementsPerStep,
    NewtonTolerance,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Binding {
    ToolDisplacement,
    BlankHolderForce,
    PullingReaction,
    MuAvg,
    NormalForce,
    MaxWearDepth,
    FrictionalWork,
    MaxPenetration,
    NewtonIterations,
    Increments,
    Converged,
    WearDepth(usize),
    WearStationX(usize),
    Param(Param),
}

/// FMU parameters in SI units (the scenario config is derived from them at initialization).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    pub mu0: f64,
    pub mu_a: [f64; 5],
    pub omega: i32,
    pub k_over_h: f64,
    pub penalty_normal: f64,
    pub penalty_tangential: f64,
    pub young: f64,
    pub poisson: f64,
    pub hardening_k: f64,
    pub hardening_eps0: f64,
    pub hardening_n: f64,
    pub width: f64,
    pub mesh_refinement: i32,
    pub max_increment: f64,
    pub max_increments_per_step: i32,
    pub newton_tolerance: f64,
}

impl Parameters {
    /// From the resource file's config (solver units mm, N, MPa -> SI).
    pub fn from_config(c: &SlidingBlockConfig) -> Self {
        let (k, eps0, n) = match &c.material.hardening {
            crate::material::Hardening::PowerLaw { k, eps0, n } => (*k, *eps0, *n),
            crate::material::Hardening::Tabulated { .. } => (536.0, 0.0033, 0.21),
        };
        let f = &c.contact.friction;
        // alpha: N/mm -> N/m (x1e3) for omega = 1, mm -> m (x1e3) for omega = 0, so a_k scales by 1e-3k.
        let mu_a = std::array::from_fn(|i| f.alpha_coefficients[i] * 1e-3f64.powi(i as i32 + 1));
        Parameters {
            mu0: f.mu0,
            mu_a,
            omega: f.omega as i32,
            k_over_h: c.contact.wear_coefficient * 1e-6,
            penalty_normal: c.contact.penalty_normal * 1e9,
            penalty_tangential: c.contact.penalty_tangential * 1e9,
            young: c.material.young * 1e6,
            poisson: c.material.poisson,
            hardening_k: k * 1e6,
            hardening_eps0: eps0,
            hardening_n: n,
            width: 1e-3,
            mesh_refinement: 1,
            max_increment: 0.1,
            max_increments_per_step: 10_000,
            newton_tolerance: c.newton.residual_tolerance,
        }
    }

    /// The scenario config these parameters stand for.
    pub fn config(&self, base: &SlidingBlockConfig) -> SlidingBlockConfig {
        let mut c = base.clone();
        c.contact.friction.mu0 = self.mu0;
        c.contact.friction.alpha_coefficients = std::array::from_fn(|i| self.mu_a[i] * 1e3f64.powi(i as i32 + 1));
        c.contact.friction.omega = self.omega as f64;
        c.contact.wear_coefficient = self.k_over_h * 1e6;
        c.contact.penalty_normal = self.penalty_normal * 1e-9;
        c.contact.penalty_tangential = self.penalty_tangential * 1e-9;
        c.material.young = self.young * 1e-6;
        c.material.poisson = self.poisson;
        c.material.hardening = crate::material::Hardening::PowerLaw { k: self.hardening_k * 1e-6, eps0: self.hardening_eps0, n: self.hardening_n };
        c.elements_x = base.elements_x * self.mesh_refinement as usize;
        c.elements_y = base.elements_y * self.mesh_refinement as usize;
        c.newton.residual_tolerance = self.newton_tolerance;
        c
    }
}

/// Declares every variable once.
pub fn variables(defaults: &Parameters) -> VariableTable<Binding> {
    let mut t = VariableTable::default();
    let mut add = |name: &str, ty, causality, variability, start: Option<f64>, unit, display, description: &str, binding| {
        t.push(Decl { name: name.into(), ty, causality, variability, start, unit, display_unit: display, min: None, max: None, description: description.into(), binding });
    };
    use Binding as B;
    use Causality::*;
    use VarType::*;
    use Variability::*;
    add("tool_displacement", Real, Input, Continuous, Some(0.0), Some("m"), Some("mm"), "horizontal displacement of the block's pulled top edge", B::ToolDisplacement);
    add("blank_holder_force", Real, Input, Continuous, Some(0.0), Some("N"), None, "vertical load pressing the block on the surface", B::BlankHolderForce);
    add("pulling_reaction", Real, Output, Continuous, None, Some("N"), None, "horizontal reaction at the pulled nodes", B::PullingReaction);
    add("mu_avg", Real, Output, Continuous, None, None, None, "sum |t_T| / sum t_N over the slave nodes in contact", B::MuAvg);
    for i in 0..STATIONS {
        add(&format!("wear_depth[{}]", i + 1), Real, Output, Continuous, None, Some("m"), Some("mm"), "Archard wear depth (K/H) sum t_N gamma at the station", B::WearDepth(i));
    }
    for i in 0..STATIONS {
        add(&format!("wear_station_x[{}]", i + 1), Real, Output, Constant, Some(i as f64 * 1e-3), Some("m"), Some("mm"), "station position along the block bottom from its left end (reference)", B::WearStationX(i));
    }
    add("normal_force", Real, Output, Continuous, None, Some("N"), None, "sum of the normal contact forces on the surface", B::NormalForce);
    add("max_wear_depth", Real, Output, Continuous, None, Some("m"), Some("mm"), "largest wear depth over the slave nodes", B::MaxWearDepth);
    add("frictional_work", Real, Output, Continuous, None, Some("J"), None, "frictional work dissipated on the slave surface", B::FrictionalWork);
    add("max_penetration", Real, Output, Continuous, None, Some("m"), Some("mm"), "largest penetration of a slave node", B::MaxPenetration);
    add("newton_iterations", Integer, Output, Discrete, None, None, None, "Newton iterations of the last step", B::NewtonIterations);
    add("increments", Integer, Output, Discrete, None, None, None, "internal increments of the last step", B::Increments);
    add("converged", Boolean, Output, Discrete, None, None, None, "the last step converged", B::Converged);
    let p = defaults;
    let real_param = |t: &mut VariableTable<Binding>, name: &str, start: f64, unit: Option<&'static str>, description: &str, param| {
        t.push(Decl { name: name.into(), ty: Real, causality: Parameter, variability: Fixed, start: Some(start), unit, display_unit: None, min: None, max: None, description: description.into(), binding: B::Param(param) });
    };
    real_param(&mut t, "mu0", p.mu0, None, "friction coefficient of the virgin surface", Param::Mu0);
    for k in 0..5 {
        real_param(&mut t, &format!("mu_a{}", k + 1), p.mu_a[k], None, &format!("mu(alpha) coefficient of alpha^{}: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0", k + 1), Param::MuA(k));
    }
    t.push(Decl { name: "omega".into(), ty: Integer, causality: Parameter, variability: Fixed, start: Some(p.omega as f64), unit: None, display_unit: None, min: Some(0.0), max: Some(1.0), description: "0: alpha = accumulated slip, 1: alpha = frictional work density".into(), binding: B::Param(Param::Omega) });
    real_param(&mut t, "K_over_H", p.k_over_h, Some("1/Pa"), "Archard wear coefficient over hardness", Param::KOverH);
    real_param(&mut t, "penalty_normal", p.penalty_normal, Some("Pa/m"), "normal penalty", Param::PenaltyNormal);
    real_param(&mut t, "penalty_tangential", p.penalty_tangential, Some("Pa/m"), "tangential penalty", Param::PenaltyTangential);
    real_param(&mut t, "E", p.young, Some("Pa"), "Young's modulus", Param::Young);
    real_param(&mut t, "nu", p.poisson, None, "Poisson's ratio", Param::Poisson);
    real_param(&mut t, "hardening_k", p.hardening_k, Some("Pa"), "sigma_y = k (eps0 + eps_p)^n: k", Param::HardeningK);
    real_param(&mut t, "hardening_eps0", p.hardening_eps0, None, "sigma_y = k (eps0 + eps_p)^n: eps0", Param::HardeningEps0);
    real_param(&mut t, "hardening_n", p.hardening_n, None, "sigma_y = k (eps0 + eps_p)^n: n", Param::HardeningN);
    real_param(&mut t, "width", p.width, Some("m"), "out-of-plane width that turns forces per unit thickness into newtons", Param::Width);
    t.push(Decl { name: "mesh_refinement".into(), ty: Integer, causality: Parameter, variability: Fixed, start: Some(p.mesh_refinement as f64), unit: None, display_unit: None, min: Some(1.0), max: Some(8.0), description: "element subdivision factor of the block mesh".into(), binding: B::Param(Param::MeshRefinement) });
    real_param(&mut t, "max_increment", p.max_increment, Some("s"), "largest internal increment of the load parameter (time); 0.1 gives the report's 10 increments per phase", Param::MaxIncrement);
    t.push(Decl { name: "max_increments_per_step".into(), ty: Integer, causality: Parameter, variability: Fixed, start: Some(p.max_increments_per_step as f64), unit: None, display_unit: None, min: Some(1.0), max: None, description: "a step needing more internal increments returns fmi2Discard (bounded work per doStep)".into(), binding: B::Param(Param::MaxIncrementsPerStep) });
    real_param(&mut t, "newton_tolerance", p.newton_tolerance, None, "relative residual tolerance of Newton's method", Param::NewtonTolerance);
    t
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
struct StepStats {
    newton_iterations: i32,
    increments: i32,
    converged: bool,
}

/// Everything the FMU state consists of (serialized as JSON inside the envelope).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Persistent {
    params: Parameters,
    time: f64,
    /// Current input values and the ones applied at the end of the last step [SI].
    inputs: [f64; 2],
    applied: [f64; 2],
    stats: StepStats,
    model: Option<ModelState>,
    last_increment: f64,
}

pub struct SlidingBlockFmu {
    base: SlidingBlockConfig,
    defaults: Parameters,
    table: VariableTable<Binding>,
    p: Persistent,
    sim: Option<SlidingBlock>,
    solver: NewtonSolver,
}

impl SlidingBlockFmu {
    pub fn new(resource_json: &str) -> Result<Self, String> {
        let base = SlidingBlockConfig::from_json(resource_json).map_err(|e| format!("{RESOURCE_FILE}: line {}, column {}: {e}", e.line(), e.column()))?;
        base.validate().map_err(|e| format!("{RESOURCE_FILE}: {e}"))?;
        let defaults = Parameters::from_config(&base);
        let table = variables(&defaults);
        let p = Persistent { params: defaults.clone(), time: 0.0, inputs: [0.0; 2], applied: [0.0; 2], stats: StepStats::default(), model: None, last_increment: f64::INFINITY };
        Ok(SlidingBlockFmu { base, defaults, table, p, sim: None, solver: NewtonSolver::default() })
    }

    pub fn table(&self) -> &VariableTable<Binding> {
        &self.table
    }

    fn width_mm(&self) -> f64 {
        self.p.params.width * 1e3
    }

    fn build(&mut self) -> Result<(), String> {
        let config = self.p.params.config(&self.base);
        let sim = sliding_block::build(&config).map_err(|e| e.to_string())?;
        self.solver = NewtonSolver::new(config.newton.clone());
        self.sim = Some(sim);
        Ok(())
    }

    /// Wear [mm] at a station by linear interpolation between slave nodes (reference x).
    fn station_wear(&self, i: usize) -> f64 {
        let Some(sim) = &self.sim else { return 0.0 };
        let states = sim.model.contact_states(0);
        let xs: Vec<f64> = sim.layout.slave_nodes.iter().map(|n| sim.model.mesh.nodes[*n].x).collect();
        let x = i as f64 * sim.layout.config.block_width / (STATIONS - 1) as f64;
        let k = xs.partition_point(|v| *v < x).clamp(1, xs.len() - 1);
        let w = ((x - xs[k - 1]) / (xs[k] - xs[k - 1])).clamp(0.0, 1.0);
        states[k - 1].wear * (1.0 - w) + states[k].wear * w
    }

    fn set_param(&mut self, p: Param, v: f64) -> Result<(), String> {
        let q = &mut self.p.params;
        let finite = |v: f64| if v.is_finite() { Ok(v) } else { Err(format!("must be finite (got {v})")) };
        let positive = |v: f64| if v.is_finite() && v > 0.0 { Ok(v) } else { Err(format!("must be > 0 (got {v})")) };
        match p {
            Param::Mu0 => q.mu0 = if v.is_finite() && v >= 0.0 { v } else { return Err(format!("mu0 must be >= 0 (got {v})")) },
            Param::MuA(k) => q.mu_a[k] = finite(v)?,
            Param::Omega => q.omega = if v == 0.0 || v == 1.0 { v as i32 } else { return Err(format!("omega must be 0 or 1 (got {v})")) },
            Param::KOverH => q.k_over_h = if v.is_finite() && v >= 0.0 { v } else { return Err(format!("K_over_H must be >= 0 (got {v})")) },
            Param::PenaltyNormal => q.penalty_normal = positive(v)?,
            Param::PenaltyTangential => q.penalty_tangential = positive(v)?,
            Param::Young => q.young = positive(v).map_err(|e| format!("E {e}"))?,
            Param::Poisson => q.poisson = if v.is_finite() && v > -1.0 && v < 0.5 { v } else { return Err(format!("nu must lie in (-1, 0.5) (got {v})")) },
            Param::HardeningK => q.hardening_k = positive(v)?,
            Param::HardeningEps0 => q.hardening_eps0 = positive(v)?,
            Param::HardeningN => q.hardening_n = if v.is_finite() && (0.0..1.0).contains(&v) { v } else { return Err(format!("hardening_n must lie in [0, 1) (got {v})")) },
            Param::Width => q.width = positive(v)?,
            Param::MeshRefinement => q.mesh_refinement = if v.fract() == 0.0 && (1.0..=8.0).contains(&v) { v as i32 } else { return Err(format!("mesh_refinement must be 1..8 (got {v})")) },
            Param::MaxIncrement => q.max_increment = positive(v).map_err(|e| format!("max_increment {e}"))?,
            Param::MaxIncrementsPerStep => q.max_increments_per_step = if v.fract() == 0.0 && v >= 1.0 && v <= i32::MAX as f64 { v as i32 } else { return Err(format!("max_increments_per_step must be an integer >= 1 (got {v})")) },
            Param::NewtonTolerance => q.newton_tolerance = if v.is_finite() && v > 0.0 && v < 0.1 { v } else { return Err(format!("newton_tolerance must lie in (0, 0.1) (got {v})")) },
        }
        Ok(())
    }

    fn get_param(&self, p: Param) -> f64 {
        let q = &self.p.params;
        match p {
            Param::Mu0 => q.mu0,
            Param::MuA(k) => q.mu_a[k],
            Param::Omega => q.omega as f64,
            Param::KOverH => q.k_over_h,
            Param::PenaltyNormal => q.penalty_normal,
            Param::PenaltyTangential => q.penalty_tangential,
            Param::Young => q.young,
            Param::Poisson => q.poisson,
            Param::HardeningK => q.hardening_k,
            Param::HardeningEps0 => q.hardening_eps0,
            Param::HardeningN => q.hardening_n,
            Param::Width => q.width,
            Param::MeshRefinement => q.mesh_refinement as f64,
            Param::MaxIncrement => q.max_increment,
            Param::MaxIncrementsPerStep => q.max_increments_per_step as f64,
            Param::NewtonTolerance => q.newton_tolerance,
        }
    }
}

impl Slave for SlidingBlockFmu {
    fn model_identifier(&self) -> &'static str {
        MODEL_IDENTIFIER
    }

    fn guid(&self) -> String {
        self.table.guid(MODEL_IDENTIFIER)
    }

    fn variable(&self, vr: u32) -> Option<(VarType, Causality, Variability)> {
        self.table.get(vr).map(|v| (v.ty, v.causality, v.variability))
    }

    fn get(&self, vr: u32) -> f64 {
        let Some(v) = self.table.get(vr) else { return f64::NAN };
        let out = self.sim.as_ref().map(|s| s.outputs());
        let w = self.width_mm();
        match v.binding {
            Binding::ToolDisplacement => self.p.inputs[0],
            Binding::BlankHolderForce => self.p.inputs[1],
            Binding::PullingReaction => out.map_or(0.0, |o| o.pulling_reaction * w),
            Binding::MuAvg => out.map_or(0.0, |o| o.mu_avg),
            Binding::NormalForce => out.map_or(0.0, |o| o.normal_reaction * w),
            Binding::MaxPenetration => out.map_or(0.0, |o| o.max_penetration * 1e-3),
            Binding::MaxWearDepth => out.map_or(0.0, |o| o.nodes.iter().map(|n| n.wear).fold(0.0, f64::max) * 1e-3),
            Binding::FrictionalWork => match &self.sim {
                // Σ work density [N/mm] · tributary length [mm] · width [mm] = N·mm = 1e-3 J.
                Some(s) => s.model.contact_states(0).iter().zip(&s.layout.slave_areas).map(|(st, a)| st.work * a).sum::<f64>() * w * 1e-3,
                None => 0.0,
            },
            Binding::NewtonIterations => self.p.stats.newton_iterations as f64,
            Binding::Increments => self.p.stats.increments as f64,
            Binding::Converged => self.p.stats.converged as i32 as f64,
            Binding::WearDepth(i) => self.station_wear(i) * 1e-3,
            Binding::WearStationX(i) => v.start.unwrap_or(i as f64 * 1e-3),
            Binding::Param(p) => self.get_param(p),
        }
    }

    fn set(&mut self, vr: u32, value: f64) -> Result<(), String> {
        let Some(v) = self.table.get(vr) else { return Err("unknown value reference".into()) };
        match v.binding {
            Binding::ToolDisplacement | Binding::BlankHolderForce => {
                if !value.is_finite() {
                    return Err(format!("input {} must be finite (got {value})", v.name));
                }
                let k = if v.binding == Binding::ToolDisplacement { 0 } else { 1 };
                self.p.inputs[k] = value;
                Ok(())
            }
            Binding::Param(p) => self.set_param(p, value),
            _ => Err(format!("{} is not settable", v.name)),
        }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.build()?;
        let sim = self.sim.as_mut().expect("built");
        let mut st = sim.model.state().clone();
        st.time = start_time;
        sim.model.restore(st).map_err(|e| e.to_string())?;
        self.p.time = start_time;
        // The model starts unloaded; the inputs at initialization are applied by the first step.
        self.p.applied = [0.0, 0.0];
        self.p.stats = StepStats { converged: true, ..Default::default() };
        self.p.model = None;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let w = self.width_mm();
        let block_width = self.base.block_width;
        let max_increment = self.p.params.max_increment;
        let last = self.p.last_increment;
        let [u0, f0] = self.p.applied;
        let [u1, f1] = self.p.inputs;
        let sim = self.sim.as_mut().ok_or("not initialized")?;
        let before = sim.model.state().clone();
        let table = |a: f64, b: f64| Amplitude::Table { points: vec![[t, a], [t + h, b]] };
        // Pull in mm; pressure in MPa = force [N] / width [mm] / block width [mm].
        sim.model.set_dirichlet_drive(0, 1.0, table(u0 * 1e3, u1 * 1e3)).map_err(|e| e.to_string())?;
        sim.model.set_pressure_drive(0, 1.0, table(f0 / w / block_width, f1 / w / block_width)).map_err(|e| e.to_string())?;
        let max = max_increment.min(h);
        let max_increments = self.p.params.max_increments_per_step as usize;
        let control = StepControl { initial_increment: last.min(max), max_increment: max, min_increment: h * 1e-7, max_increments, ..Default::default() };
        let mut stepper = Stepper::new(control);
        let mut iterations = 0;
        let result = stepper.advance(&mut sim.model, &mut self.solver, t + h, |_, rec| iterations += rec.newton.iterations);
        match result {
            Ok(records) => {
                self.p.time = t + h;
                self.p.applied = self.p.inputs;
                self.p.stats = StepStats { newton_iterations: iterations as i32, increments: records.len() as i32, converged: true };
                self.p.last_increment = stepper.increment;
                Ok(())
            }
            Err(e) => {
                sim.model.restore(before).map_err(|e| e.to_string())?;
                // Drives are rewritten at the next step from `applied` and `inputs`.
                Err(e.to_string())
            }
        }
    }

    fn time(&self) -> f64 {
        self.p.time
    }

    fn serialize(&self) -> Vec<u8> {
        let mut p = self.p.clone();
        p.model = self.sim.as_ref().map(|s| s.model.state().clone());
        let json = serde_json::to_vec(&p).expect("state serializes");
        write_envelope(&self.guid(), &json)
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let json = read_envelope(&self.guid(), bytes)?;
        let p: Persistent = serde_json::from_slice(json).map_err(|e| format!("corrupt FMU state: {e}"))?;
        let previous = std::mem::replace(&mut self.p, p);
        let previous_sim = self.sim.take();
        let restored = match self.p.model.take() {
            Some(state) => self.build().and_then(|_| self.sim.as_mut().expect("built").model.restore(state).map_err(|e| e.to_string())),
            None => {
                self.sim = None;
                Ok(())
            }
        };
        if let Err(e) = restored {
            self.p = previous;
            self.sim = previous_sim;
            return Err(e);
        }
        Ok(())
    }

    fn reset(&mut self) -> Result<(), String> {
        self.p = Persistent { params: self.defaults.clone(), time: 0.0, inputs: [0.0; 2], applied: [0.0; 2], stats: StepStats::default(), model: None, last_increment: f64::INFINITY };
        self.sim = None;
        Ok(())
    }
}
