//! The BendingUnderTension FMU (report §3.2): `blank_holder_force` [N] presses the blank holder
//! on the strip, `tool_displacement` [m] pulls the strip's end (down over the die corner, or
//! horizontally for `geometry: straight` in the resource file), each doStep runs the Newton FE
//! solver over adaptive internal increments.
//!
//! Wear stations: `wear_depth[i]` is the die's wear at its i-th surface node of the default mesh,
//! at `wear_station_s[i]` along the die surface from the corner's lower end (the corner arc is
//! s <= πR/2 = 7.85 mm, the flat beyond); `blank_holder_wear_depth[j]` is the blank holder's
//! wear at `blank_holder_station_x[j]`. Finer meshes (`mesh_refinement`) are interpolated.

use super::fmu_reference::{Arrow, RigNotes};
use super::scenario_fmu::{interpolate, FmuScenario, InputDecl, InputKind, ScenarioFmu};
use super::variables::{Causality, Decl, VarType, Variability};
use crate::contact::{ContactParameters, ContactPointState};
use crate::material::J2Plasticity;
use crate::model::{Amplitude, Model};
use crate::scenarios::bending_under_tension::{self, BendingUnderTension, BendingUnderTensionConfig};
use crate::solver::NewtonSettings;

pub const MODEL_IDENTIFIER: &str = "BendingUnderTension";
pub const RESOURCE_FILE: &str = "bending_under_tension.json";

pub type BendingUnderTensionFmu = ScenarioFmu<BendingUnderTensionScenario>;

pub struct BendingUnderTensionScenario;

/// Station outputs carry their position [mm] (that of the default mesh), so that a refined
/// mesh is interpolated there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Output {
    PullingReaction,
    MuAvg,
    BackTension,
    BlankHolderNormalForce,
    MaxWearDepth,
    MaxPenetration,
    /// Die wear at surface coordinate s.
    WearDepth(f64),
    /// The report's unscaled wear measure of the die at s.
    WearMeasure(f64),
    /// Blank holder wear at x.
    BlankHolderWearDepth(f64),
    /// A station's position (a constant: its start value).
    Station,
}

/// Station positions of the default mesh [mm]: die surface coordinates and blank holder x.
fn stations(base: &BendingUnderTensionConfig) -> (Vec<f64>, Vec<f64>) {
    match bending_under_tension::build(base) {
        Ok(b) => (b.layout.die_s, b.layout.blank_holder_x),
        Err(_) => (Vec::new(), Vec::new()),
    }
}

impl FmuScenario for BendingUnderTensionScenario {
    type Config = BendingUnderTensionConfig;
    type Sim = BendingUnderTension;
    type Output = Output;
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const RESOURCE_FILE: &'static str = RESOURCE_FILE;
    const NOTES: &'static RigNotes = &REFERENCE_NOTES;
    const STROKES: bool = true;
    /// Steps of the report's kind take up to 311 evaluations (a step of the process window's
    /// sweep, 122 iterations) and never more than one cutback in a row (measured 2026-12-18 over
    /// tests/but_fmu.rs, strokes.rs and process_window.rs).
    const EVALUATIONS_PER_INCREMENT: usize = 1000;
    /// Four failed attempts in a row (the increment down to 1/8) stop a step: the two hopeless
    /// cases of tests/but_fmu.rs fail their first increment 7 times in a row before attempts of
    /// 1/128 converge, then fail again; under the default bounds they spent 456 and 1812
    /// evaluations (12 and 25 s) before giving up.
    const MAX_CUTBACKS_IN_ROW: usize = 4;
    /// The report's increment, 0.1 mm of pull: 30 steps of 1 mm then give the answers of 300
    /// of 0.1 mm (F2 0.05 %, largest die wear 3.1 % apart without the bound, measured).
    const MAX_TRAVEL_INCREMENT: f64 = 1e-4;
    const INPUTS: &'static [InputDecl] = &[
        InputDecl { name: "tool_displacement", kind: InputKind::Displacement, description: "displacement of the strip's pulled end (down over the die corner; along the strip for the straight variant)" },
        InputDecl { name: "blank_holder_force", kind: InputKind::Force, description: "blank holder force pressing the strip on the die's flat" },
    ];

    fn parse(json: &str) -> Result<BendingUnderTensionConfig, String> {
        let c = BendingUnderTensionConfig::from_json(json).map_err(|e| format!("line {}, column {}: {e}", e.line(), e.column()))?;
        c.validate().map_err(|e| e.to_string())?;
        Ok(c)
    }
    fn material(c: &mut BendingUnderTensionConfig) -> &mut J2Plasticity {
        &mut c.material
    }
    fn contact(c: &mut BendingUnderTensionConfig) -> &mut ContactParameters {
        &mut c.contact
    }
    fn newton(c: &mut BendingUnderTensionConfig) -> &mut NewtonSettings {
        &mut c.newton
    }
    fn refine(base: &BendingUnderTensionConfig, factor: usize) -> BendingUnderTensionConfig {
        let f = factor as f64;
        BendingUnderTensionConfig {
            sheet_layers: base.sheet_layers * factor,
            corner_elements: base.corner_elements * factor,
            coarse_element_length: base.coarse_element_length / f,
            blank_holder_elements_x: base.blank_holder_elements_x * factor,
            blank_holder_elements_y: base.blank_holder_elements_y * factor,
            ..base.clone()
        }
    }
    fn build(c: &BendingUnderTensionConfig) -> Result<BendingUnderTension, String> {
        bending_under_tension::build(c).map_err(|e| e.to_string())
    }
    fn model(sim: &BendingUnderTension) -> &Model {
        &sim.model
    }
    fn model_mut(sim: &mut BendingUnderTension) -> &mut Model {
        &mut sim.model
    }
    fn set_drives(sim: &mut BendingUnderTension, t: f64, h: f64, from: &[f64], to: &[f64]) -> Result<(), String> {
        let c = &sim.layout.config;
        // The sheet is meshed long enough to stay under the blank holder for `pull_distance`.
        if !(0.0..=c.pull_distance).contains(&to[0]) {
            return Err(format!("tool_displacement must lie in [0, {} mm] (the strip's drawn length in the resource file), got {} mm", c.pull_distance, to[0]));
        }
        if to[1] < 0.0 {
            return Err(format!("blank_holder_force must be >= 0 (got {} N/mm)", to[1]));
        }
        let table = |a: f64, b: f64| Amplitude::Table { points: vec![[t, a], [t + h, b]] };
        // The corner pull is downward (−y); the blank holder pressure is force / its length.
        let sign = if sim.layout.pull_component == 1 { -1.0 } else { 1.0 };
        let l = c.blank_holder_length;
        sim.model.set_dirichlet_drive(0, sign, table(from[0], to[0])).map_err(|e| e.to_string())?;
        sim.model.set_pressure_drive(0, 1.0, table(from[1] / l, to[1] / l)).map_err(|e| e.to_string())
    }

    fn outputs(base: &BendingUnderTensionConfig) -> Vec<Decl<Output>> {
        use Causality::Output as Out;
        use VarType::Real;
        use Variability::*;
        let decl = |name: String, variability, start: Option<f64>, unit, display_unit, description: &str, binding| Decl { name, ty: Real, causality: Out, variability, start, unit, display_unit, min: None, max: None, description: description.into(), binding };
        let (die_s, bh_x) = stations(base);
        let mut v = vec![
            decl("pulling_reaction".into(), Continuous, None, Some("N"), None, "force on the pulled end of the strip (F2 over the corner, F3 straight)", Output::PullingReaction),
            decl("mu_avg".into(), Continuous, None, None, None, "sum |t_T| A / sum t_N A over the tool nodes in contact", Output::MuAvg),
        ];
        for (i, s) in die_s.iter().enumerate() {
            v.push(decl(format!("wear_depth[{}]", i + 1), Continuous, None, Some("m"), Some("mm"), "Archard wear depth (K/H) sum t_N gamma of the die at the station", Output::WearDepth(*s)));
        }
        for (i, s) in die_s.iter().enumerate() {
            v.push(decl(format!("wear_measure[{}]", i + 1), Continuous, None, Some("N/m"), None, "the report's unscaled wear measure sum t_N gamma of the die at the station (wear_depth = K_over_H x this)", Output::WearMeasure(*s)));
        }
        for (i, s) in die_s.iter().enumerate() {
            v.push(decl(format!("wear_station_s[{}]", i + 1), Constant, Some(s * 1e-3), Some("m"), Some("mm"), "station along the die surface from the corner's lower end (corner arc, then flat)", Output::Station));
        }
        for (j, x) in bh_x.iter().enumerate() {
            v.push(decl(format!("blank_holder_wear_depth[{}]", j + 1), Continuous, None, Some("m"), Some("mm"), "Archard wear depth of the blank holder at the station", Output::BlankHolderWearDepth(*x)));
        }
        for (j, x) in bh_x.iter().enumerate() {
            v.push(decl(format!("blank_holder_station_x[{}]", j + 1), Constant, Some(x * 1e-3), Some("m"), Some("mm"), "blank holder station x (the die corner starts at x = 0)", Output::Station));
        }
        v.push(decl("back_tension".into(), Continuous, None, Some("N"), None, "tension of the strip between the blank holder and the corner (the friction of the flat section)", Output::BackTension));
        v.push(decl("blank_holder_normal_force".into(), Continuous, None, Some("N"), None, "sum of the normal contact forces on the blank holder", Output::BlankHolderNormalForce));
        v.push(decl("max_wear_depth".into(), Continuous, None, Some("m"), Some("mm"), "largest wear depth over all tool nodes (die and blank holder), whatever the stations", Output::MaxWearDepth));
        v.push(decl("max_penetration".into(), Continuous, None, Some("m"), Some("mm"), "largest penetration of a tool node", Output::MaxPenetration));
        v
    }

    fn output(sim: Option<&BendingUnderTension>, o: Output, w: f64) -> f64 {
        let Some(sim) = sim else { return 0.0 };
        let l = &sim.layout;
        let m = &sim.model;
        // A field of pair k's slave nodes.
        let nodal = |k: usize, field: fn(&ContactPointState) -> f64| -> Vec<f64> { m.contact_states(k).iter().map(field).collect() };
        let wear = |k: usize| nodal(k, |s| s.wear);
        match o {
            Output::PullingReaction => l.outputs(m).pulling_reaction * w,
            Output::MuAvg => m.mu_avg(&[l.die_pair, l.blank_holder_pair]),
            Output::BackTension => l.outputs(m).back_tension * w,
            Output::BlankHolderNormalForce => l.outputs(m).blank_holder_normal_force * w,
            Output::MaxWearDepth => wear(l.die_pair).into_iter().chain(wear(l.blank_holder_pair)).fold(0.0, f64::max) * 1e-3,
            Output::MaxPenetration => m.state().max_penetration * 1e-3,
            Output::WearDepth(s) => interpolate(&l.die_s, &wear(l.die_pair), s) * 1e-3,
            // N/mm to N/m.
            Output::WearMeasure(s) => interpolate(&l.die_s, &nodal(l.die_pair, |s| s.wear_measure), s) * 1e3,
            Output::BlankHolderWearDepth(x) => interpolate(&l.blank_holder_x, &wear(l.blank_holder_pair), x) * 1e-3,
            // Constants are answered from their start value by the FMU layer.
            Output::Station => 0.0,
        }
    }

    fn workpiece_elements(sim: &BendingUnderTension) -> std::ops::Range<usize> {
        0..sim.layout.sheet_elements
    }

    fn wear_stations(base: &BendingUnderTensionConfig) -> Vec<Output> {
        stations(base).0.into_iter().map(Output::WearDepth).collect()
    }
}

/// The FMU reference's text about this rig (`fmu_reference`).
pub const REFERENCE_NOTES: RigNotes = RigNotes {
    rig: "Report §3.2, bending under tension. A strip 1 mm thick (3 layers of mixed Q1/P0 plane-strain elements, the report's
steel) lies on the flat of a rigid die. As in the report it is pre-curved around the die's corner of radius R = 5 mm, and it
hangs down as a leg 5 mm long. A deformable blank holder, 125 mm x 4 mm in 69 x 1 elements, presses the strip on the flat and
ends 2 mm before the corner. tool_displacement pulls the leg's lower end down. blank_holder_force acts on the blank holder's
top as a uniform pressure, and the press guides that top (no horizontal motion).

The tools are the slave sides, so the wear history lives on the die and the blank holder; the strip's surfaces are the masters.
Contact is segment-to-segment mortar (contact_discretization = 1, the default; 0 is the report's node-to-segment with a
smoothed normal field), with the strip in 32 elements of 0.25 mm along the corner and the die in segments of 0.06 mm there:
the mesh on which the largest die wear converges. Friction follows mu(alpha) = mu0 + a1 alpha, with mu0 = 0.078 and
alpha the density of frictional work. The penalties are 1e6 / 1e4 N/mm^3 (1e15 / 1e13 Pa/m), not the report's 1e12 / 1e10: with
mm coordinates, the report's values put a contact at a penetration near the round-off of the coordinates, and Newton's method
no longer converges.

pulling_reaction is the report's F2 and back_tension is the tension of the strip between the blank holder and the corner, i.e.
the friction of the flat section (the report's F3 = 2 mu F_BH). In steady sliding with the defaults, F2 = 275.8 N against the
capstan value 2 mu F_BH exp(mu pi/2) = 265.9 N, and the back tension is 233.9 N against F3 = 235.2 N. The difference in F2 is the
bending of the strip. With geometry: straight in the resource file the strip is drawn straight through the flat section and
pulling_reaction is F3.",
    load_program: "The report's program, examples/bending_under_tension_load_program.csv: blank_holder_force ramps to 1507.7 N over
[0, 0.05] s, then tool_displacement goes to 0.03 m (30 mm of pull) over [0.05, 1.05] s with the force held. Inputs are linear
between the rows. The default experiment's step of 1/300 s gives the report's 300 steps of pull. tool_displacement may not
exceed the 30 mm the strip is meshed for (pull_distance in the resource file): a larger value makes the step fail with
fmi2Discard, and the state stays unchanged.",
    load_program_csv: include_str!("../../examples/bending_under_tension_load_program.csv"),
    stations: "wear_depth[i] is the die's wear depth at wear_station_s[i], the arc length along the die surface from the lower end
of the corner. The corner arc is s <= pi R / 2 = 7.85 mm and the flat lies beyond, out to the blank holder's left end.
max_wear_depth is the largest die wear. blank_holder_wear_depth[j] is the blank holder's wear at blank_holder_station_x[j]; x = 0
is where the corner starts, and the blank holder spans x from -127 mm to -2 mm. With mesh_refinement = 1 the stations are the
slave nodes of the default mesh; finer meshes are interpolated linearly. Station positions are constant outputs, so a master
can read them once.",
    window: [-25.0, 12.0, -15.0, 9.0],
    arrows: &[
        Arrow { from: [5.5, -10.4], to: [5.5, -14.0], label: "tool_displacement" },
        Arrow { from: [-15.0, 8.6], to: [-15.0, 5.3], label: "blank_holder_force" },
    ],
};
