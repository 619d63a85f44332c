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

use super::fmu_reference::{Arrow, RigNotes};
use super::scenario_fmu::{interpolate, FmuScenario, InputDecl, InputKind, ScenarioFmu};
use super::variables::{Causality, Decl, VarType, Variability};
use crate::contact::ContactParameters;
use crate::material::J2Plasticity;
use crate::model::{Amplitude, Model};
use crate::scenarios::sliding_block::{self, SlidingBlock, SlidingBlockConfig};
use crate::solver::NewtonSettings;

pub const MODEL_IDENTIFIER: &str = "SlidingBlock";
pub const RESOURCE_FILE: &str = "sliding_block.json";
pub const STATIONS: usize = 11;

pub type SlidingBlockFmu = ScenarioFmu<SlidingBlockScenario>;

pub struct SlidingBlockScenario;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    PullingReaction,
    MuAvg,
    NormalForce,
    MaxWearDepth,
    FrictionalWork,
    MaxPenetration,
    WearDepth(usize),
    WearMeasure(usize),
    WearStationX(usize),
}

/// Wear depth [mm] (or, with `measure`, the unscaled wear measure [N/mm]) at a station by
/// linear interpolation between slave nodes (reference x).
fn station_wear(sim: &SlidingBlock, i: usize, measure: bool) -> f64 {
    let xs: Vec<f64> = sim.layout.slave_nodes.iter().map(|n| sim.model.mesh.nodes[*n].x).collect();
    let wear: Vec<f64> = sim.model.contact_states(0).iter().map(|s| if measure { s.wear_measure } else { s.wear }).collect();
    interpolate(&xs, &wear, i as f64 * sim.layout.config.block_width / (STATIONS - 1) as f64)
}

impl FmuScenario for SlidingBlockScenario {
    type Config = SlidingBlockConfig;
    type Sim = SlidingBlock;
    type Output = Output;
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const RESOURCE_FILE: &'static str = RESOURCE_FILE;
    const NOTES: &'static RigNotes = &REFERENCE_NOTES;
    const INPUTS: &'static [InputDecl] = &[
        InputDecl { name: "tool_displacement", kind: InputKind::Displacement, description: "horizontal displacement of the block's pulled top edge" },
        InputDecl { name: "blank_holder_force", kind: InputKind::Force, description: "vertical load pressing the block on the surface" },
    ];

    fn parse(json: &str) -> Result<SlidingBlockConfig, String> {
        let c = SlidingBlockConfig::from_json(json).map_err(|e| format!("line {}, column {}: {e}", e.line(), e.column()))?;
        c.validate().map_err(|e| e.to_string())?;
        Ok(c)
    }
    fn material(c: &mut SlidingBlockConfig) -> &mut J2Plasticity {
        &mut c.material
    }
    fn contact(c: &mut SlidingBlockConfig) -> &mut ContactParameters {
        &mut c.contact
    }
    fn newton(c: &mut SlidingBlockConfig) -> &mut NewtonSettings {
        &mut c.newton
    }
    fn refine(base: &SlidingBlockConfig, factor: usize) -> SlidingBlockConfig {
        SlidingBlockConfig { elements_x: base.elements_x * factor, elements_y: base.elements_y * factor, ..base.clone() }
    }
    fn build(c: &SlidingBlockConfig) -> Result<SlidingBlock, String> {
        sliding_block::build(c).map_err(|e| e.to_string())
    }
    fn model(sim: &SlidingBlock) -> &Model {
        &sim.model
    }
    fn model_mut(sim: &mut SlidingBlock) -> &mut Model {
        &mut sim.model
    }
    fn set_drives(sim: &mut SlidingBlock, t: f64, h: f64, from: &[f64], to: &[f64]) -> Result<(), String> {
        let table = |a: f64, b: f64| Amplitude::Table { points: vec![[t, a], [t + h, b]] };
        // Pressure [MPa] = force per unit width [N/mm] / block width [mm].
        let b = sim.layout.config.block_width;
        sim.model.set_dirichlet_drive(0, 1.0, table(from[0], to[0])).map_err(|e| e.to_string())?;
        sim.model.set_pressure_drive(0, 1.0, table(from[1] / b, to[1] / b)).map_err(|e| e.to_string())
    }

    fn outputs(_: &SlidingBlockConfig) -> Vec<Decl<Output>> {
        use Causality::Output as Out;
        use VarType::Real;
        use Variability::*;
        let decl = |name: String, variability, start: Option<f64>, unit, display_unit, description: &str, binding| Decl { name, ty: Real, causality: Out, variability, start, unit, display_unit, min: None, max: None, description: description.into(), binding };
        let mut v = vec![
            decl("pulling_reaction".into(), Continuous, None, Some("N"), None, "horizontal reaction at the pulled nodes", Output::PullingReaction),
            decl("mu_avg".into(), Continuous, None, None, None, "sum |t_T| / sum t_N over the slave nodes in contact", Output::MuAvg),
        ];
        for i in 0..STATIONS {
            v.push(decl(format!("wear_depth[{}]", i + 1), Continuous, None, Some("m"), Some("mm"), "Archard wear depth (K/H) sum t_N gamma at the station", Output::WearDepth(i)));
        }
        for i in 0..STATIONS {
            v.push(decl(format!("wear_measure[{}]", i + 1), Continuous, None, Some("N/m"), None, "the report's unscaled wear measure sum t_N gamma at the station (wear_depth = K_over_H x this)", Output::WearMeasure(i)));
        }
        for i in 0..STATIONS {
            v.push(decl(format!("wear_station_x[{}]", i + 1), Constant, Some(i as f64 * 1e-3), Some("m"), Some("mm"), "station position along the block bottom from its left end (reference)", Output::WearStationX(i)));
        }
        v.push(decl("normal_force".into(), Continuous, None, Some("N"), None, "sum of the normal contact forces on the surface", Output::NormalForce));
        v.push(decl("max_wear_depth".into(), Continuous, None, Some("m"), Some("mm"), "largest wear depth over the slave nodes", Output::MaxWearDepth));
        v.push(decl("frictional_work".into(), Continuous, None, Some("J"), None, "frictional work dissipated on the slave surface", Output::FrictionalWork));
        v.push(decl("max_penetration".into(), Continuous, None, Some("m"), Some("mm"), "largest penetration of a slave node", Output::MaxPenetration));
        v
    }

    fn output(sim: Option<&SlidingBlock>, o: Output, w: f64) -> f64 {
        let station_x = |i: usize| i as f64 * 1e-3;
        let Some(sim) = sim else { return if let Output::WearStationX(i) = o { station_x(i) } else { 0.0 } };
        let out = || sim.outputs();
        match o {
            Output::PullingReaction => out().pulling_reaction * w,
            Output::MuAvg => out().mu_avg,
            Output::NormalForce => out().normal_reaction * w,
            Output::MaxPenetration => sim.model.state().max_penetration * 1e-3,
            Output::MaxWearDepth => sim.model.contact_states(0).iter().map(|n| n.wear).fold(0.0, f64::max) * 1e-3,
            // Σ work density [N/mm] · tributary length [mm] · width [mm] = N·mm = 1e-3 J.
            Output::FrictionalWork => sim.model.contact_states(0).iter().zip(&sim.layout.slave_areas).map(|(st, a)| st.work * a).sum::<f64>() * w * 1e-3,
            Output::WearDepth(i) => station_wear(sim, i, false) * 1e-3,
            // N/mm to N/m.
            Output::WearMeasure(i) => station_wear(sim, i, true) * 1e3,
            Output::WearStationX(i) => station_x(i),
        }
    }
}

/// The FMU reference's text about this rig (`fmu_reference`).
pub const REFERENCE_NOTES: RigNotes = RigNotes {
    rig: "Report §3.1. A deformable block 10 mm wide and 5 mm high (10 x 2 mixed Q1/P0 plane-strain elements of the report's
steel: E = 210 GPa, nu = 0.3, sigma_y = 536 (0.0033 + eps_p)^0.21 MPa) is pressed on a rigid plane 100 mm long and pulled
along it by its top edge. The block's bottom is the slave surface, so the wear is the block's, as in the report's wear map; the
plane is the master.

Friction follows mu(alpha) = mu0 + a1 alpha, with mu0 = 0.1 and alpha the density of frictional work (omega = 1). The default
slope is the report's 0.666e-3 per kN/mm, which is mu_a1 = -6.66e-10 m/N. The penalties are the report's, 1e11 N/mm^3 in
both directions (1e20 Pa/m): penetrations stay near 2e-10 mm against a rigid flat.

Pulling at the top edge, 5 mm above the interface, makes an overturning moment. The contact pressure is then trapezoidal rather
than uniform, and the friction law is checked node by node in the tests.",
    load_program: "The report's program, examples/sliding_block_load_program.csv: blank_holder_force ramps to 200 N over [0, 1] s (20 MPa
on the 10 mm block with the default width of 1 mm), then tool_displacement goes to 0.09 m (90 mm) over [1, 2] s with the force
held. Inputs are linear between the rows. The default experiment's step of 0.1 s gives the report's 10 steps of slide.",
    load_program_csv: include_str!("../../examples/sliding_block_load_program.csv"),
    stations: "wear_depth[i] is the Archard wear depth of the block's bottom at wear_station_x[i] = (i - 1) mm from the block's left
end, in the reference configuration (i = 1..11). With mesh_refinement = 1 the stations are the 11 bottom nodes; finer meshes
are interpolated linearly.",
    window: [-3.0, 30.0, -3.0, 11.0],
    arrows: &[
        Arrow { from: [10.5, 5.0], to: [16.0, 5.0], label: "tool_displacement" },
        Arrow { from: [2.0, 9.5], to: [2.0, 5.3], label: "blank_holder_force" },
    ],
};
