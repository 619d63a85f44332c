//! What every scenario FMU shares: its inputs, the material / friction / penalty / solver
//! parameters in SI units, doStep over adaptive internal increments with exact rollback, and the
//! FMU state. A scenario adds its model, its inputs, its drives and its outputs through
//! `FmuScenario`.
//!
//! Inputs (a displacement [m] or a force [N] each, e.g. `tool_displacement` and
//! `blank_holder_force`) are interpolated linearly from their values at the start of the step to
//! the new ones across the step (fmpy sets them at the start of a step; the FMU takes them as the
//! end-of-step targets).

use std::cell::OnceCell;

use serde::{Deserialize, Serialize};

use super::serialization::{read_envelope, write_envelope};
use super::variables::{Causality, Decl, VarType, Variability, VariableTable};
use super::Slave;
use crate::contact::{ContactDiscretization, ContactParameters};
use crate::material::{Hardening, J2Plasticity};
use crate::model::thinning::{max_plastic_strain, ThicknessLines};
use crate::model::{Model, ModelState};
use crate::solver::{NewtonSettings, NewtonSolver, StepControl, Stepper};

/// Failed attempts in a row (the increment halved after each, the last at 1/32768 of the first)
/// before a step gives up, unless the rig sets its own (`FmuScenario::MAX_CUTBACKS_IN_ROW`). The
/// sliding block's first increment of sliding needs more than 10 (measured: with 10 that run
/// fails, with 12 it passes; 11 cutbacks in a row in `wearsim run sliding-block`).
pub const MAX_CUTBACKS_IN_ROW: usize = 16;
/// Residual evaluations (assemblies, the line search's included) a step may spend per
/// increment of max_increment it spans, failed attempts included: a step gives up after a
/// bounded multiple of a normal step's work instead of running on (a 1e21 Pa/m penalty
/// converged in ever smaller increments for 730 s before there was a bound). The sliding
/// block's first step of sliding takes 1062 (222 iterations, 11 cutbacks in a row, measured).
pub const EVALUATIONS_PER_INCREMENT: usize = 2000;

/// What an input is, which sets its unit and its conversion to solver units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputKind {
    /// [m], to mm.
    Displacement,
    /// [N], to N/mm per unit of the out-of-plane `width`.
    Force,
}

/// One input of a scenario FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InputDecl {
    pub name: &'static str,
    pub kind: InputKind,
    pub description: &'static str,
}

impl InputKind {
    fn unit(self) -> (&'static str, Option<&'static str>) {
        match self {
            InputKind::Displacement => ("m", Some("mm")),
            InputKind::Force => ("N", None),
        }
    }

    /// SI value to solver units; `width` [mm].
    fn to_solver(self, v: f64, width: f64) -> f64 {
        match self {
            InputKind::Displacement => v * 1e3,
            InputKind::Force => v / width,
        }
    }
}

/// A choice of a rig's build, an Integer parameter of the FMU: value i is `options[i]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SwitchDecl {
    pub name: &'static str,
    pub options: &'static [&'static str],
    pub description: &'static str,
}

/// A scenario packaged as an FMU.
pub trait FmuScenario: 'static {
    type Config: Clone + Send;
    type Sim: Send;
    /// The scenario's output variables (bound in the variable table).
    type Output: Copy + PartialEq + std::fmt::Debug + Send;
    const MODEL_IDENTIFIER: &'static str;
    const RESOURCE_FILE: &'static str;
    /// What the FMU reference says about the rig besides its variables.
    const NOTES: &'static super::fmu_reference::RigNotes;
    /// The rig's inputs, in value-reference order.
    const INPUTS: &'static [InputDecl];
    /// Residual evaluations a step may spend per increment of max_increment it spans (see
    /// `EVALUATIONS_PER_INCREMENT`, the default).
    const EVALUATIONS_PER_INCREMENT: usize = EVALUATIONS_PER_INCREMENT;
    /// Failed attempts in a row before a step gives up (see `MAX_CUTBACKS_IN_ROW`, the default).
    const MAX_CUTBACKS_IN_ROW: usize = MAX_CUTBACKS_IN_ROW;
    /// Default of the parameter `max_travel_increment` [m]: the largest change of a displacement
    /// input per internal increment (0: none). Friction, wear and plasticity are path
    /// dependent, so a bound in the tool's travel makes communication steps coarser than it give
    /// the answers of steps of its size.
    const MAX_TRAVEL_INCREMENT: f64 = 0.0;
    /// The rig's own switches (e.g. fixed or free rollers), in value-reference order.
    const SWITCHES: &'static [SwitchDecl] = &[];
    /// A rig whose tools are the slave sides: it runs strokes on worn tools (the Integer input
    /// `stroke` starts a new workpiece, the tools' history carried over).
    const STROKES: bool = false;
    /// The forming rigs' process window: the workpiece's largest thinning and plastic strain as
    /// outputs, and a warning once the thinning passes plane-strain necking. Off where the
    /// process thins the workpiece by design (cutting). Its outputs are declared with the
    /// strokes', so it goes with `STROKES`.
    const PROCESS_WINDOW: bool = Self::STROKES;

    fn parse(json: &str) -> Result<Self::Config, String>;
    fn material(c: &mut Self::Config) -> &mut J2Plasticity;
    fn contact(c: &mut Self::Config) -> &mut ContactParameters;
    fn newton(c: &mut Self::Config) -> &mut NewtonSettings;
    /// Switch k's value in `c` (an index into its options) and setting it.
    fn switch(_c: &Self::Config, _k: usize) -> usize {
        0
    }
    fn set_switch(_c: &mut Self::Config, _k: usize, _value: usize) {}
    /// `base` with every element count multiplied by `factor`.
    fn refine(base: &Self::Config, factor: usize) -> Self::Config;
    fn build(c: &Self::Config) -> Result<Self::Sim, String>;
    fn model(sim: &Self::Sim) -> &Model;
    fn model_mut(sim: &mut Self::Sim) -> &mut Model;
    /// Drives the step from the inputs `from` at `t` to `to` at `t + h` (in the order of
    /// `INPUTS`), in solver units: displacements in mm, forces per unit width in N/mm.
    fn set_drives(sim: &mut Self::Sim, t: f64, h: f64, from: &[f64], to: &[f64]) -> Result<(), String>;
    /// Output declarations (binding = the scenario's output).
    fn outputs(base: &Self::Config) -> Vec<Decl<Self::Output>>;
    /// An output in SI units; `width` is the out-of-plane width [mm]. `sim` is `None` before the
    /// model is built. Constant outputs are not asked: they are their start value.
    fn output(sim: Option<&Self::Sim>, o: Self::Output, width: f64) -> f64;
    /// The outputs `wear_depth[1..]` (the rig's wear-depth vector), in order.
    fn wear_stations(_base: &Self::Config) -> Vec<Self::Output> {
        Vec::new()
    }
    /// The workpiece's elements, layered through its thickness (`model::thinning`): the
    /// process-window outputs of the forming rigs.
    fn workpiece_elements(_sim: &Self::Sim) -> std::ops::Range<usize> {
        0..0
    }
}

/// Thinning at which a plane-strain sheet starts to neck: a thickness strain of −n for
/// sigma_y = k (eps0 + eps_p)^n (Considère's condition in plane strain; Hill 1952), i.e. a
/// thinning of 1 − exp(−n), 19 % for the report's n = 0.21.
pub fn necking_thinning(n: f64) -> f64 {
    1.0 - (-n).exp()
}

/// Linear interpolation of `ys` over increasing `xs` at `x` (clamped to the ends): wear at a
/// station of the default mesh from the nodes of a refined one.
pub fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    match xs.len() {
        0 => 0.0,
        1 => ys[0],
        _ => {
            let k = xs.partition_point(|v| *v < x).clamp(1, xs.len() - 1);
            let w = ((x - xs[k - 1]) / (xs[k] - xs[k - 1])).clamp(0.0, 1.0);
            ys[k - 1] * (1.0 - w) + ys[k] * w
        }
    }
}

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
    MaxTravelIncrement,
    MaxIncrementsPerStep,
    NewtonTolerance,
    Threads,
    ContactDiscretization,
    /// The rig's switch k (`FmuScenario::SWITCHES`).
    Switch(usize),
    StrokesPerSimulatedStroke,
    UpdateToolGeometry,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Binding<O> {
    /// Input k of `FmuScenario::INPUTS`.
    Input(usize),
    Output(O),
    NewtonIterations,
    Increments,
    Converged,
    Param(Param),
    /// The `stroke` input, strokes done and station k's wear of the last finished stroke
    /// (rigs with `FmuScenario::STROKES`).
    Stroke,
    StrokesDone,
    LastStrokeWear(usize),
    /// The workpiece's largest thinning and equivalent plastic strain (forming rigs).
    MaxThinning,
    MaxPlasticStrain,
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
    /// Largest change of a displacement input per internal increment [m], 0 for none
    /// (`FmuScenario::MAX_TRAVEL_INCREMENT`). States of older versions have none.
    #[serde(default)]
    pub max_travel_increment: f64,
    pub max_increments_per_step: i32,
    pub newton_tolerance: f64,
    /// Threads of each evaluation's kernels, 0 for as many as the process may run
    /// (`NewtonSettings::threads`). States of older versions have none.
    #[serde(default)]
    pub threads: i32,
    /// 0 node-to-segment, 1 mortar (`ContactDiscretization::code`).
    #[serde(default)]
    pub contact_discretization: i32,
    /// The rig's switches (`FmuScenario::SWITCHES`), each an index into its options.
    #[serde(default)]
    pub switches: Vec<i32>,
    /// Strokes each simulated stroke stands for (`ContactParameters::wear_multiplier`).
    #[serde(default = "one")]
    pub strokes_per_simulated_stroke: i32,
    /// Between strokes the rigid tools' surfaces move inward by their wear (0 or 1).
    #[serde(default)]
    pub update_tool_geometry: i32,
}

/// Most threads the `threads` parameter may ask for.
const MAX_THREADS: usize = 256;

fn one() -> i32 {
    1
}

impl Parameters {
    /// From the resource file's config (solver units mm, N, MPa -> SI).
    pub fn from_config<S: FmuScenario>(c: &S::Config) -> Self {
        let mut c = c.clone();
        let (k, eps0, n) = match &S::material(&mut c).hardening {
            Hardening::PowerLaw { k, eps0, n } => (*k, *eps0, *n),
            Hardening::Tabulated { .. } => (536.0, 0.0033, 0.21),
        };
        let (young, poisson) = (S::material(&mut c).young, S::material(&mut c).poisson);
        let newton_tolerance = S::newton(&mut c).residual_tolerance;
        let threads = S::newton(&mut c).threads.min(MAX_THREADS) as i32;
        let contact = S::contact(&mut c);
        let f = &contact.friction;
        // alpha: N/mm -> N/m (x1e3) for omega = 1, mm -> m (x1e3) for omega = 0, so a_k scales by 1e-3k.
        let mu_a = std::array::from_fn(|i| f.alpha_coefficients[i] * 1e-3f64.powi(i as i32 + 1));
        Parameters {
            mu0: f.mu0,
            mu_a,
            omega: f.omega as i32,
            k_over_h: contact.wear_coefficient * 1e-6,
            penalty_normal: contact.penalty_normal * 1e9,
            penalty_tangential: contact.penalty_tangential * 1e9,
            young: young * 1e6,
            poisson,
            hardening_k: k * 1e6,
            hardening_eps0: eps0,
            hardening_n: n,
            width: 1e-3,
            mesh_refinement: 1,
            max_increment: 0.1,
            max_travel_increment: S::MAX_TRAVEL_INCREMENT,
            max_increments_per_step: 10_000,
            newton_tolerance,
            threads,
            contact_discretization: contact.discretization.code(),
            switches: (0..S::SWITCHES.len()).map(|k| S::switch(&c, k) as i32).collect(),
            strokes_per_simulated_stroke: 1,
            update_tool_geometry: 0,
        }
    }

    /// The scenario config these parameters stand for.
    pub fn config<S: FmuScenario>(&self, base: &S::Config) -> S::Config {
        let mut c = S::refine(base, self.mesh_refinement as usize);
        let f = &mut S::contact(&mut c).friction;
        f.mu0 = self.mu0;
        f.alpha_coefficients = std::array::from_fn(|i| self.mu_a[i] * 1e3f64.powi(i as i32 + 1));
        f.omega = self.omega as f64;
        let contact = S::contact(&mut c);
        contact.wear_coefficient = self.k_over_h * 1e6;
        contact.wear_multiplier = self.strokes_per_simulated_stroke as f64;
        contact.penalty_normal = self.penalty_normal * 1e-9;
        contact.penalty_tangential = self.penalty_tangential * 1e-9;
        contact.discretization = ContactDiscretization::from_code(self.contact_discretization).unwrap_or_default();
        let m = S::material(&mut c);
        m.young = self.young * 1e-6;
        m.poisson = self.poisson;
        m.hardening = Hardening::PowerLaw { k: self.hardening_k * 1e-6, eps0: self.hardening_eps0, n: self.hardening_n };
        S::newton(&mut c).residual_tolerance = self.newton_tolerance;
        S::newton(&mut c).threads = self.threads as usize;
        for (k, v) in self.switches.iter().enumerate() {
            S::set_switch(&mut c, k, *v as usize);
        }
        c
    }

    fn set<S: FmuScenario>(&mut self, p: Param, v: f64) -> Result<(), String> {
        let finite = |v: f64| if v.is_finite() { Ok(v) } else { Err(format!("must be finite (got {v})")) };
        let positive = |v: f64| if v.is_finite() && v > 0.0 { Ok(v) } else { Err(format!("must be > 0 (got {v})")) };
        match p {
            Param::Mu0 => self.mu0 = if v.is_finite() && v >= 0.0 { v } else { return Err(format!("mu0 must be >= 0 (got {v})")) },
            Param::MuA(k) => self.mu_a[k] = finite(v)?,
            Param::Omega => self.omega = if v == 0.0 || v == 1.0 { v as i32 } else { return Err(format!("omega must be 0 or 1 (got {v})")) },
            Param::KOverH => self.k_over_h = if v.is_finite() && v >= 0.0 { v } else { return Err(format!("K_over_H must be >= 0 (got {v})")) },
            Param::PenaltyNormal => self.penalty_normal = positive(v)?,
            Param::PenaltyTangential => self.penalty_tangential = positive(v)?,
            Param::Young => self.young = positive(v).map_err(|e| format!("E {e}"))?,
            Param::Poisson => self.poisson = if v.is_finite() && v > -1.0 && v < 0.5 { v } else { return Err(format!("nu must lie in (-1, 0.5) (got {v})")) },
            Param::HardeningK => self.hardening_k = positive(v)?,
            Param::HardeningEps0 => self.hardening_eps0 = positive(v)?,
            Param::HardeningN => self.hardening_n = if v.is_finite() && (0.0..1.0).contains(&v) { v } else { return Err(format!("hardening_n must lie in [0, 1) (got {v})")) },
            Param::Width => self.width = positive(v)?,
            Param::MeshRefinement => self.mesh_refinement = if v.fract() == 0.0 && (1.0..=8.0).contains(&v) { v as i32 } else { return Err(format!("mesh_refinement must be 1..8 (got {v})")) },
            Param::MaxIncrement => self.max_increment = positive(v).map_err(|e| format!("max_increment {e}"))?,
            Param::MaxTravelIncrement => {
                self.max_travel_increment = if v.is_finite() && v >= 0.0 { v } else { return Err(format!("max_travel_increment must be >= 0 (got {v})")) }
            }
            Param::MaxIncrementsPerStep => self.max_increments_per_step = if v.fract() == 0.0 && v >= 1.0 && v <= i32::MAX as f64 { v as i32 } else { return Err(format!("max_increments_per_step must be an integer >= 1 (got {v})")) },
            Param::NewtonTolerance => self.newton_tolerance = if v.is_finite() && v > 0.0 && v < 0.1 { v } else { return Err(format!("newton_tolerance must lie in (0, 0.1) (got {v})")) },
            Param::Threads => self.threads = if v.fract() == 0.0 && v >= 0.0 && v <= MAX_THREADS as f64 { v as i32 } else { return Err(format!("threads must be an integer in [0, {MAX_THREADS}] (got {v})")) },
            Param::ContactDiscretization => self.contact_discretization = if v == 0.0 || v == 1.0 { v as i32 } else { return Err(format!("contact_discretization must be 0 (node-to-segment) or 1 (mortar) (got {v})")) },
            Param::Switch(k) => {
                let d = &S::SWITCHES[k];
                if !(v.fract() == 0.0 && v >= 0.0 && (v as usize) < d.options.len()) {
                    return Err(format!("{} must be one of {} (got {v})", d.name, switch_options(d)));
                }
                self.switches[k] = v as i32;
            }
            Param::UpdateToolGeometry => self.update_tool_geometry = if v == 0.0 || v == 1.0 { v as i32 } else { return Err(format!("update_tool_geometry must be 0 or 1 (got {v})")) },
            Param::StrokesPerSimulatedStroke => {
                self.strokes_per_simulated_stroke = if v.fract() == 0.0 && v >= 1.0 && v <= 1e9 { v as i32 } else { return Err(format!("strokes_per_simulated_stroke must be an integer in [1, 1e9] (got {v})")) }
            }
        }
        Ok(())
    }

    fn get(&self, p: Param) -> f64 {
        match p {
            Param::Mu0 => self.mu0,
            Param::MuA(k) => self.mu_a[k],
            Param::Omega => self.omega as f64,
            Param::KOverH => self.k_over_h,
            Param::PenaltyNormal => self.penalty_normal,
            Param::PenaltyTangential => self.penalty_tangential,
            Param::Young => self.young,
            Param::Poisson => self.poisson,
            Param::HardeningK => self.hardening_k,
            Param::HardeningEps0 => self.hardening_eps0,
            Param::HardeningN => self.hardening_n,
            Param::Width => self.width,
            Param::MeshRefinement => self.mesh_refinement as f64,
            Param::MaxIncrement => self.max_increment,
            Param::MaxTravelIncrement => self.max_travel_increment,
            Param::MaxIncrementsPerStep => self.max_increments_per_step as f64,
            Param::NewtonTolerance => self.newton_tolerance,
            Param::Threads => self.threads as f64,
            Param::ContactDiscretization => self.contact_discretization as f64,
            Param::Switch(k) => self.switches[k] as f64,
            Param::StrokesPerSimulatedStroke => self.strokes_per_simulated_stroke as f64,
            Param::UpdateToolGeometry => self.update_tool_geometry as f64,
        }
    }
}

/// "0 (fixed), 1 (free)".
fn switch_options(d: &SwitchDecl) -> String {
    d.options.iter().enumerate().map(|(i, o)| format!("{i} ({o})")).collect::<Vec<_>>().join(", ")
}

/// Declares every variable once: inputs, the scenario's outputs, solver statistics, parameters.
/// `wear_stations`: the number of the rig's `wear_depth[...]` stations (`FmuScenario::wear_stations`).
pub fn variables<S: FmuScenario>(base: &S::Config, defaults: &Parameters, wear_stations: usize) -> VariableTable<Binding<S::Output>> {
    use Causality::*;
    use VarType::*;
    use Variability::*;
    let mut t = VariableTable::default();
    let decl = |name: &str, ty, causality, variability, start: Option<f64>, unit, display_unit, description: &str, binding| Decl { name: name.into(), ty, causality, variability, start, unit, display_unit, min: None, max: None, description: description.into(), binding };
    for (k, input) in S::INPUTS.iter().enumerate() {
        let (unit, display_unit) = input.kind.unit();
        t.push(decl(input.name, Real, Input, Continuous, Some(0.0), Some(unit), display_unit, input.description, Binding::Input(k)));
    }
    for d in S::outputs(base) {
        t.push(Decl { name: d.name, ty: d.ty, causality: d.causality, variability: d.variability, start: d.start, unit: d.unit, display_unit: d.display_unit, min: d.min, max: d.max, description: d.description, binding: Binding::Output(d.binding) });
    }
    t.push(decl("newton_iterations", Integer, Output, Discrete, None, None, None, "Newton iterations of the last step", Binding::NewtonIterations));
    t.push(decl("increments", Integer, Output, Discrete, None, None, None, "internal increments of the last step", Binding::Increments));
    t.push(decl("converged", Boolean, Output, Discrete, None, None, None, "the last step converged", Binding::Converged));
    let p = defaults;
    let real = |name: &str, start: f64, unit: Option<&'static str>, description: &str, param| decl(name, Real, Parameter, Fixed, Some(start), unit, None, description, Binding::Param(param));
    let integer = |name: &str, start: f64, min: f64, max: Option<f64>, description: &str, param| Decl { min: Some(min), max, ..decl(name, Integer, Parameter, Fixed, Some(start), None, None, description, Binding::Param(param)) };
    t.push(real("mu0", p.mu0, None, "friction coefficient of the virgin surface", Param::Mu0));
    for k in 0..5 {
        t.push(real(&format!("mu_a{}", k + 1), p.mu_a[k], None, &format!("mu(alpha) coefficient of alpha^{}: alpha in N/m (J/m^2) for omega = 1, in m for omega = 0", k + 1), Param::MuA(k)));
    }
    t.push(integer("omega", p.omega as f64, 0.0, Some(1.0), "0: alpha = accumulated slip, 1: alpha = frictional work density", Param::Omega));
    t.push(real("K_over_H", p.k_over_h, Some("1/Pa"), "Archard wear coefficient over hardness", Param::KOverH));
    t.push(real("penalty_normal", p.penalty_normal, Some("Pa/m"), "normal penalty", Param::PenaltyNormal));
    t.push(real("penalty_tangential", p.penalty_tangential, Some("Pa/m"), "tangential penalty", Param::PenaltyTangential));
    t.push(real("E", p.young, Some("Pa"), "Young's modulus", Param::Young));
    t.push(real("nu", p.poisson, None, "Poisson's ratio", Param::Poisson));
    t.push(real("hardening_k", p.hardening_k, Some("Pa"), "sigma_y = k (eps0 + eps_p)^n: k", Param::HardeningK));
    t.push(real("hardening_eps0", p.hardening_eps0, None, "sigma_y = k (eps0 + eps_p)^n: eps0", Param::HardeningEps0));
    t.push(real("hardening_n", p.hardening_n, None, "sigma_y = k (eps0 + eps_p)^n: n", Param::HardeningN));
    t.push(real("width", p.width, Some("m"), "out-of-plane width that turns forces per unit thickness into newtons", Param::Width));
    t.push(integer("mesh_refinement", p.mesh_refinement as f64, 1.0, Some(8.0), "element subdivision factor of the meshes", Param::MeshRefinement));
    t.push(real("max_increment", p.max_increment, Some("s"), "largest internal increment of the load parameter (time)", Param::MaxIncrement));
    t.push(real("max_travel_increment", p.max_travel_increment, Some("m"), "largest change of a displacement input per internal increment, 0 for none: a step that drives further is cut into equal increments within it, so coarser communication steps give the answers of steps of this size", Param::MaxTravelIncrement));
    t.push(integer("max_increments_per_step", p.max_increments_per_step as f64, 1.0, None, "a step needing more internal increments returns fmi2Discard (bounded work per doStep)", Param::MaxIncrementsPerStep));
    t.push(real("newton_tolerance", p.newton_tolerance, None, "relative residual tolerance of Newton's method", Param::NewtonTolerance));
    t.push(integer("contact_discretization", p.contact_discretization as f64, 0.0, Some(1.0), "0: node-to-segment (the report's method), 1: segment-to-segment mortar", Param::ContactDiscretization));
    for (k, d) in S::SWITCHES.iter().enumerate() {
        let description = format!("{}: {}", d.description, switch_options(d));
        t.push(integer(d.name, p.switches[k] as f64, 0.0, Some((d.options.len() - 1) as f64), &description, Param::Switch(k)));
    }
    if S::STROKES {
        t.push(Decl { min: Some(0.0), ..decl("stroke", Integer, Input, Discrete, Some(0.0), None, None, "stroke number: raising it starts a new workpiece in its initial state on the worn tools (their wear and alpha carried over); the other inputs then start again from zero", Binding::Stroke) });
        t.push(integer("strokes_per_simulated_stroke", p.strokes_per_simulated_stroke as f64, 1.0, None, "strokes each simulated stroke stands for: its wear is multiplied by this (alpha, and so mu, is not)", Param::StrokesPerSimulatedStroke));
        t.push(Decl { min: None, max: None, ..decl("update_tool_geometry", Boolean, Parameter, Fixed, Some(p.update_tool_geometry as f64), None, None, "between strokes the rigid tools' surfaces move inward by their wear depth along their normals, so that the pressure and the wear redistribute", Binding::Param(Param::UpdateToolGeometry)) });
        t.push(decl("strokes_done", Integer, Output, Discrete, None, None, None, "strokes finished on the tools: simulated strokes finished (by raising stroke) times strokes_per_simulated_stroke", Binding::StrokesDone));
        if S::PROCESS_WINDOW {
            t.push(decl("max_thinning", Real, Output, Continuous, None, None, None, "largest thinning of the workpiece, 1 - current/initial length of its through-thickness material lines; past 1 - exp(-hardening_n) (plane-strain necking) a step logs a warning", Binding::MaxThinning));
            t.push(decl("max_plastic_strain", Real, Output, Continuous, None, None, None, "largest equivalent plastic strain in the workpiece", Binding::MaxPlasticStrain));
        }
        for k in 0..wear_stations {
            t.push(decl(&format!("wear_depth_last_stroke[{}]", k + 1), Real, Output, Discrete, None, Some("m"), Some("mm"), "wear depth added at station wear_depth[i] by the last finished simulated stroke (strokes_per_simulated_stroke strokes)", Binding::LastStrokeWear(k)));
        }
    }
    // Last, so that adding it moved no earlier value reference.
    t.push(integer("threads", p.threads as f64, 0.0, Some(MAX_THREADS as f64), "threads of each step's element and contact kernels, 0 for all the cores the process may use; the answers are the same bit for bit for any number: set 1 where a study runs one FMU per core", Param::Threads));
    t
}

/// Stroke bookkeeping of a rig with `FmuScenario::STROKES`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Strokes {
    /// The `stroke` input and the stroke the model is on.
    input: i32,
    running: i32,
    /// Strokes finished (simulated ones times strokes_per_simulated_stroke).
    done: i64,
    /// The running stroke's workpiece passed the necking thinning (warned once per stroke).
    #[serde(default)]
    necking_warned: bool,
    /// Station wear depths [m] when the running stroke started, and added by the last finished one.
    start_wear: Vec<f64>,
    last_wear: Vec<f64>,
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
    inputs: Vec<f64>,
    applied: Vec<f64>,
    stats: StepStats,
    model: Option<ModelState>,
    last_increment: f64,
    #[serde(default)]
    strokes: Strokes,
}

impl Persistent {
    fn fresh(params: Parameters, inputs: usize, stations: usize) -> Self {
        let strokes = Strokes { start_wear: vec![0.0; stations], last_wear: vec![0.0; stations], ..Default::default() };
        Persistent { params, time: 0.0, inputs: vec![0.0; inputs], applied: vec![0.0; inputs], stats: StepStats::default(), model: None, last_increment: f64::INFINITY, strokes }
    }
}

pub struct ScenarioFmu<S: FmuScenario> {
    base: S::Config,
    defaults: Parameters,
    table: VariableTable<Binding<S::Output>>,
    p: Persistent,
    sim: Option<S::Sim>,
    solver: NewtonSolver,
    /// The workpiece's through-thickness lines (the same mesh in every stroke).
    lines: Option<ThicknessLines>,
    /// A warning of the last step, for the FMI layer (`Slave::take_warning`).
    warning: Option<String>,
    /// `FmuScenario::wear_stations` of the base config (found once: a rig may build its model
    /// to find them).
    wear_stations: Vec<S::Output>,
    /// The outputs computed from the model, by value reference, at the first get after the
    /// model changed: a master that reads every station pays one sweep per step, not one per
    /// variable. Emptied by every call that changes the model (`invalidate`).
    computed: OnceCell<Vec<f64>>,
}

impl<S: FmuScenario> ScenarioFmu<S> {
    pub fn new(resource_json: &str) -> Result<Self, String> {
        let base = S::parse(resource_json).map_err(|e| format!("{}: {e}", S::RESOURCE_FILE))?;
        let defaults = Parameters::from_config::<S>(&base);
        let wear_stations = S::wear_stations(&base);
        let table = variables::<S>(&base, &defaults, wear_stations.len());
        Ok(ScenarioFmu { p: Persistent::fresh(defaults.clone(), S::INPUTS.len(), wear_stations.len()), base, defaults, table, sim: None, solver: NewtonSolver::default(), lines: None, warning: None, wear_stations, computed: OnceCell::new() })
    }

    /// The model changed: the computed outputs are recomputed at the next get.
    fn invalidate(&mut self) {
        self.computed = OnceCell::new();
    }

    /// Every output that is a function of the model, by value reference (0 for the others).
    fn compute_outputs(&self) -> Vec<f64> {
        let w = self.p.params.width * 1e3;
        self.table
            .iter()
            .map(|v| match v.binding {
                Binding::Output(_) if v.variability == Variability::Constant => 0.0,
                Binding::Output(o) => S::output(self.sim.as_ref(), o, w),
                Binding::MaxThinning => self.max_thinning(),
                Binding::MaxPlasticStrain => self.sim.as_ref().map_or(0.0, |sim| max_plastic_strain(S::model(sim), S::workpiece_elements(sim))),
                _ => 0.0,
            })
            .collect()
    }

    fn computed(&self, vr: u32) -> f64 {
        self.computed.get_or_init(|| self.compute_outputs())[vr as usize]
    }

    pub fn table(&self) -> &VariableTable<Binding<S::Output>> {
        &self.table
    }

    /// The model of the running stroke, once initialized.
    pub fn model(&self) -> Option<&Model> {
        self.sim.as_ref().map(S::model)
    }

    /// The solver's work so far (iterations, residual evaluations, time), for the benchmark.
    pub fn solver_timings(&self) -> crate::solver::SolverTimings {
        self.solver.timings
    }

    fn build(&mut self) -> Result<(), String> {
        (self.sim, self.solver) = self.fresh_sim().map(|(sim, solver)| (Some(sim), solver))?;
        self.lines = self.sim.as_ref().filter(|_| S::PROCESS_WINDOW).map(|sim| ThicknessLines::new(S::model(sim), S::workpiece_elements(sim)));
        Ok(())
    }

    /// A new simulation from the parameters, in its initial state, with its own solver (whose
    /// symbolic factorization belongs to the new model's pattern).
    fn fresh_sim(&self) -> Result<(S::Sim, NewtonSolver), String> {
        let mut config = self.p.params.config::<S>(&self.base);
        let solver = NewtonSolver::new(S::newton(&mut config).clone());
        Ok((S::build(&config)?, solver))
    }

    fn max_thinning(&self) -> f64 {
        match (&self.sim, &self.lines) {
            (Some(sim), Some(lines)) => lines.max_thinning(S::model(sim)),
            _ => 0.0,
        }
    }

    /// Wear depth at the stations [m].
    fn station_wear(&self, sim: &S::Sim) -> Vec<f64> {
        let w = self.p.params.width * 1e3;
        self.wear_stations.iter().map(|o| S::output(Some(sim), *o, w)).collect()
    }
}

impl<S: FmuScenario> Slave for ScenarioFmu<S> {
    fn model_identifier(&self) -> &'static str {
        S::MODEL_IDENTIFIER
    }

    fn guid(&self) -> String {
        self.table.guid(S::MODEL_IDENTIFIER)
    }

    fn variable(&self, vr: u32) -> Option<(VarType, Causality, Variability)> {
        self.table.get(vr).map(|v| (v.ty, v.causality, v.variability))
    }

    fn get(&self, vr: u32) -> f64 {
        let Some(v) = self.table.get(vr) else { return f64::NAN };
        match v.binding {
            Binding::Input(k) => self.p.inputs[k],
            Binding::Output(_) if v.variability == Variability::Constant => v.start.unwrap_or(0.0),
            Binding::Output(_) | Binding::MaxThinning | Binding::MaxPlasticStrain => self.computed(vr),
            Binding::NewtonIterations => self.p.stats.newton_iterations as f64,
            Binding::Increments => self.p.stats.increments as f64,
            Binding::Converged => self.p.stats.converged as i32 as f64,
            Binding::Param(p) => self.p.params.get(p),
            Binding::Stroke => self.p.strokes.input as f64,
            Binding::StrokesDone => self.p.strokes.done as f64,
            Binding::LastStrokeWear(k) => self.p.strokes.last_wear[k],
        }
    }

    fn set(&mut self, vr: u32, value: f64) -> Result<(), String> {
        // Outputs depend on the model, which a parameter such as width scales.
        self.invalidate();
        let Some(v) = self.table.get(vr) else { return Err("unknown value reference".into()) };
        match v.binding {
            Binding::Input(k) => {
                if !value.is_finite() {
                    return Err(format!("input {} must be finite (got {value})", v.name));
                }
                self.p.inputs[k] = value;
                Ok(())
            }
            Binding::Param(p) => self.p.params.set::<S>(p, value),
            Binding::Stroke => {
                // The running stroke's number can only grow: a finished workpiece is gone.
                if !(value.fract() == 0.0 && value >= self.p.strokes.running as f64 && value <= i32::MAX as f64) {
                    return Err(format!("stroke must be an integer >= the running stroke {} (got {value})", self.p.strokes.running));
                }
                self.p.strokes.input = value as i32;
                Ok(())
            }
            _ => Err(format!("{} is not settable", v.name)),
        }
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.invalidate();
        self.build()?;
        let model = S::model_mut(self.sim.as_mut().expect("built"));
        let mut st = model.state().clone();
        st.time = start_time;
        model.restore(st).map_err(|e| e.to_string())?;
        self.p.time = start_time;
        // The model starts unloaded; the inputs at initialization are applied by the first step.
        self.p.applied = vec![0.0; S::INPUTS.len()];
        self.p.stats = StepStats { converged: true, ..Default::default() };
        self.p.model = None;
        self.p.strokes.running = self.p.strokes.input;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        // A failed step restores the model exactly, so the outputs would come out the same.
        self.invalidate();
        let w = self.p.params.width * 1e3;
        let max_increment = self.p.params.max_increment;
        let last = self.p.last_increment;
        let solver_units = |values: &[f64]| -> Vec<f64> { S::INPUTS.iter().zip(values).map(|(i, v)| i.kind.to_solver(*v, w)).collect() };
        let new_stroke = S::STROKES && self.p.strokes.input > self.p.strokes.running;
        let to = solver_units(&self.p.inputs);
        let from = if new_stroke { vec![0.0; to.len()] } else { solver_units(&self.p.applied) };
        // A new stroke runs on a fresh workpiece; the finished one stays in `previous` until
        // the step has succeeded, so that a failed step leaves the instance as it was.
        let mut previous = None;
        let mut stroke_start_wear = None;
        if new_stroke {
            let worn = self.sim.as_ref().ok_or("not initialized")?;
            let (mut sim, solver) = self.fresh_sim()?;
            S::model_mut(&mut sim).start_stroke(S::model(worn).state(), t, self.p.params.update_tool_geometry != 0).map_err(|e| e.to_string())?;
            stroke_start_wear = Some(self.station_wear(&sim));
            previous = Some((self.sim.replace(sim), std::mem::replace(&mut self.solver, solver)));
        }
        let last = if new_stroke { f64::INFINITY } else { last };
        let sim = self.sim.as_mut().ok_or("not initialized")?;
        // A new stroke's failure goes back to `previous`; otherwise to the committed state.
        let before = previous.is_none().then(|| S::model(sim).state().clone());
        if let Err(e) = S::set_drives(sim, t, h, &from, &to) {
            if let Some((sim, solver)) = previous {
                (self.sim, self.solver) = (sim, solver);
            }
            return Err(e);
        }
        // Equal increments, each within the travel bound of every displacement input.
        let travel = S::INPUTS.iter().zip(from.iter().zip(&to)).filter(|(i, _)| i.kind == InputKind::Displacement).fold(0.0f64, |m, (_, (a, b))| m.max((b - a).abs()));
        let bound = self.p.params.max_travel_increment * 1e3;
        let pieces = if bound > 0.0 && travel > bound { (travel / bound * (1.0 - 1e-12)).ceil().min(1e9) } else { 1.0 };
        let max = max_increment.min(h / pieces);
        let max_increments = self.p.params.max_increments_per_step as usize;
        // Contact increments take up to about 10 iterations: grow the increment back after
        // those too, not only after the default 4.
        // A step that cannot succeed gives up after a bounded multiple of a normal step's work.
        let nominal = (h / max).ceil().min(1e9) as usize;
        let max_evaluations = nominal.max(1).saturating_mul(S::EVALUATIONS_PER_INCREMENT);
        let control = StepControl {
            initial_increment: last.min(max),
            max_increment: max,
            min_increment: h * 1e-7,
            max_increments,
            max_evaluations,
            max_cutbacks_in_row: S::MAX_CUTBACKS_IN_ROW,
            easy_iterations: 10,
            ..Default::default()
        };
        let mut stepper = Stepper::new(control);
        let mut iterations = 0;
        let result = stepper.advance(S::model_mut(sim), &mut self.solver, t + h, |_, rec| iterations += rec.newton.iterations);
        match result {
            Ok(records) => {
                if let Some(start) = stroke_start_wear {
                    let s = &mut self.p.strokes;
                    s.necking_warned = false;
                    s.last_wear = start.iter().zip(&s.start_wear).map(|(a, b)| a - b).collect();
                    s.start_wear = start;
                    s.done += self.p.params.strokes_per_simulated_stroke as i64;
                    s.running = s.input;
                }
                self.p.time = t + h;
                self.p.applied.clone_from(&self.p.inputs);
                self.p.stats = StepStats { newton_iterations: iterations as i32, increments: records.len() as i32, converged: true };
                self.p.last_increment = stepper.increment;
                let (thinning, limit) = (self.max_thinning(), necking_thinning(self.p.params.hardening_n));
                if thinning > limit && !self.p.strokes.necking_warned {
                    self.p.strokes.necking_warned = true;
                    self.warning = Some(format!(
                        "the workpiece necks: its largest thinning is {:.1} % at t = {}, past the plane-strain necking limit 1 - exp(-n) = {:.1} % (n = {}); forces from here on are those of a failing part",
                        100.0 * thinning,
                        t + h,
                        100.0 * limit,
                        self.p.params.hardening_n
                    ));
                }
                Ok(())
            }
            Err(e) => {
                if let Some((sim, solver)) = previous {
                    (self.sim, self.solver) = (sim, solver);
                } else if let Some(before) = before {
                    S::model_mut(sim).restore(before).map_err(|e| e.to_string())?;
                }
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
        p.model = self.sim.as_ref().map(|s| S::model(s).state().clone());
        let json = serde_json::to_vec(&p).expect("state serializes");
        write_envelope(&self.guid(), &json)
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), String> {
        let json = read_envelope(&self.guid(), bytes)?;
        let p: Persistent = serde_json::from_slice(json).map_err(|e| format!("corrupt FMU state: {e}"))?;
        // Input values are indexed by value reference: a state with another count would panic later.
        if p.inputs.len() != S::INPUTS.len() || p.applied.len() != S::INPUTS.len() {
            return Err(format!("corrupt FMU state: {} and {} input values for {} inputs", p.inputs.len(), p.applied.len(), S::INPUTS.len()));
        }
        if p.params.switches.len() != S::SWITCHES.len() || p.params.switches.iter().zip(S::SWITCHES).any(|(v, d)| *v < 0 || *v as usize >= d.options.len()) {
            return Err(format!("corrupt FMU state: switches {:?} for {} switches of this FMU", p.params.switches, S::SWITCHES.len()));
        }
        let stations = self.wear_stations.len();
        if p.strokes.start_wear.len() != stations || p.strokes.last_wear.len() != stations || p.strokes.input < p.strokes.running {
            return Err(format!("corrupt FMU state: stroke record {:?} for {stations} wear stations", p.strokes));
        }
        self.invalidate();
        let previous = std::mem::replace(&mut self.p, p);
        let previous_sim = self.sim.take();
        let restored = match self.p.model.take() {
            Some(state) => self.build().and_then(|_| S::model_mut(self.sim.as_mut().expect("built")).restore(state).map_err(|e| e.to_string())),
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

    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    fn reset(&mut self) -> Result<(), String> {
        self.p = Persistent::fresh(self.defaults.clone(), S::INPUTS.len(), self.wear_stations.len());
        self.sim = None;
        self.invalidate();
        Ok(())
    }
}
