//! The DrawBead FMU (report §3.3): `bead_displacement` [m] moves the upper roller down (the
//! bead), or `blank_holder_force` [N] presses it down (`bead_control` = 1); `tool_displacement`
//! [m] draws the strip's right end through the three rollers, fixed or turning freely
//! (`roller_mode`); each doStep runs the Newton FE solver over adaptive internal increments.
//!
//! Wear stations: `wear_depth[i]` is the wear of roller `wear_station_roller[i]` (1 left lower,
//! 2 upper, 3 right lower) at its surface node at `wear_station_angle[i]` (degrees,
//! counter-clockwise from +x about the roller's centre, in the roller's reference position),
//! interpolated linearly in the angle between the roller's nodes.

use super::fmu_reference::{Arrow, RigNotes};
use super::scenario_fmu::{interpolate, FmuScenario, InputDecl, InputKind, ScenarioFmu, SwitchDecl};
use super::variables::{Causality, Decl, VarType, Variability};
use crate::contact::{ContactParameters, ContactPointState, RigidMotion};
use crate::material::J2Plasticity;
use crate::model::{Amplitude, Model};
use crate::scenarios::draw_bead::{self, BeadControl, DrawBead, DrawBeadConfig, RollerSupport};
use crate::solver::NewtonSettings;

pub const MODEL_IDENTIFIER: &str = "DrawBead";
pub const RESOURCE_FILE: &str = "draw_bead.json";

pub type DrawBeadFmu = ScenarioFmu<DrawBeadScenario>;

pub struct DrawBeadScenario;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Output {
    PullingReaction,
    ClampingForce,
    /// Force of the strip on roller k (0 left lower, 1 upper, 2 right lower), component c.
    RollerForce(usize, usize),
    /// Force of the strip on the entry (0) or exit (1) guide, upward positive.
    GuideForce(usize),
    MuAvg,
    MaxWearDepth,
    MaxPenetration,
    /// The upper roller's travel downward.
    BeadTravel,
    /// Roller k's turn, counter-clockwise.
    RollerRotation(usize),
    /// Wear of roller k at an angle [deg].
    WearDepth(usize, f64),
    /// The report's unscaled wear measure of roller k at an angle [deg].
    WearMeasure(usize, f64),
    /// A station's roller or angle (a constant: its start value).
    Station,
}

/// Wear stations per roller, every 360/64 = 5.625 degrees.
pub const STATIONS_PER_ROLLER: usize = 64;

/// The stations (roller, angle [deg]), roller by roller.
fn stations() -> Vec<(usize, f64)> {
    (0..3).flat_map(|k| (0..STATIONS_PER_ROLLER).map(move |i| (k, 360.0 * i as f64 / STATIONS_PER_ROLLER as f64))).collect()
}

impl FmuScenario for DrawBeadScenario {
    type Config = DrawBeadConfig;
    type Sim = DrawBead;
    type Output = Output;
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const RESOURCE_FILE: &'static str = RESOURCE_FILE;
    const NOTES: &'static RigNotes = &REFERENCE_NOTES;
    /// A step of the report's phase 1 (0.32 mm of roller travel) takes 20 to 40 internal
    /// increments of about 10 iterations (docs/draw_bead.md): 400 iterations stopped it
    /// (measured: steps 10 to 25 discarded). Its bound was 80 × 25 iterations; this is that
    /// with four evaluations per iteration (the short runs of tests/draw_bead_fmu.rs take 1.3).
    const EVALUATIONS_PER_INCREMENT: usize = 8000;
    const STROKES: bool = true;
    const INPUTS: &'static [InputDecl] = &[
        InputDecl { name: "tool_displacement", kind: InputKind::Displacement, description: "draw of the strip's right end (+x), the stroke" },
        InputDecl { name: "bead_displacement", kind: InputKind::Displacement, description: "travel of the upper roller downward, the bead depth (bead_control = 0)" },
        InputDecl { name: "blank_holder_force", kind: InputKind::Force, description: "force pressing the upper roller down (bead_control = 1)" },
    ];
    const SWITCHES: &'static [SwitchDecl] = &[
        SwitchDecl { name: "roller_mode", options: &["fixed", "free"], description: "the rollers are locked (the report) or each turns freely about its axis" },
        SwitchDecl { name: "bead_control", options: &["displacement", "force"], description: "the upper roller is driven by bead_displacement or pressed by blank_holder_force" },
    ];

    fn parse(json: &str) -> Result<DrawBeadConfig, String> {
        let c = DrawBeadConfig::from_json(json).map_err(|e| format!("line {}, column {}: {e}", e.line(), e.column()))?;
        c.validate().map_err(|e| e.to_string())?;
        Ok(c)
    }
    fn material(c: &mut DrawBeadConfig) -> &mut J2Plasticity {
        &mut c.material
    }
    fn contact(c: &mut DrawBeadConfig) -> &mut ContactParameters {
        &mut c.contact
    }
    fn newton(c: &mut DrawBeadConfig) -> &mut NewtonSettings {
        &mut c.newton
    }
    fn switch(c: &DrawBeadConfig, k: usize) -> usize {
        match k {
            0 => c.rollers as usize,
            _ => c.bead_control as usize,
        }
    }
    fn set_switch(c: &mut DrawBeadConfig, k: usize, value: usize) {
        match k {
            0 => c.rollers = [RollerSupport::Fixed, RollerSupport::Free][value],
            _ => c.bead_control = [BeadControl::Displacement, BeadControl::Force][value],
        }
    }
    fn refine(base: &DrawBeadConfig, factor: usize) -> DrawBeadConfig {
        DrawBeadConfig { sheet_layers: base.sheet_layers * factor, element_length: base.element_length / factor as f64, ..base.clone() }
    }
    fn build(c: &DrawBeadConfig) -> Result<DrawBead, String> {
        draw_bead::build(c).map_err(|e| e.to_string())
    }
    fn model(sim: &DrawBead) -> &Model {
        &sim.model
    }
    fn model_mut(sim: &mut DrawBead) -> &mut Model {
        &mut sim.model
    }
    fn set_drives(sim: &mut DrawBead, t: f64, h: f64, from: &[f64], to: &[f64]) -> Result<(), String> {
        let c = &sim.layout.config;
        // The strip is long enough for `draw_distance` past the rollers.
        if !(0.0..=c.draw_distance).contains(&to[0]) {
            return Err(format!("tool_displacement must lie in [0, {} mm] (the draw the strip is long enough for, draw_distance in the resource file), got {} mm", c.draw_distance, to[0]));
        }
        let table = |a: f64, b: f64| Amplitude::Table { points: vec![[t, a], [t + h, b]] };
        sim.model.set_dirichlet_drive(0, 1.0, table(from[0], to[0])).map_err(|e| e.to_string())?;
        let upper = sim.layout.tools[1];
        match sim.layout.upper_height {
            None => {
                let deepest = 2.0 * c.roller_radius;
                if !(0.0..deepest).contains(&to[1]) {
                    return Err(format!("bead_displacement must lie in [0, {deepest} mm) (the upper roller would pass the lower ones), got {} mm", to[1]));
                }
                sim.model.rigid_tools[upper].motion = RigidMotion { displacement: [0.0, -1.0], amplitude: table(from[1], to[1]) };
            }
            Some(k) => {
                if !(to[2].is_finite() && to[2] >= 0.0) {
                    return Err(format!("blank_holder_force must be finite and >= 0 (it presses the upper roller down), got {} N/mm", to[2]));
                }
                sim.model.rigid_tools[upper].set_applied_force(k, -1.0, table(from[2], to[2])).map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    }

    fn outputs(_base: &DrawBeadConfig) -> Vec<Decl<Output>> {
        use Causality::Output as Out;
        use VarType::{Integer, Real};
        use Variability::*;
        let decl = |name: String, variability, start: Option<f64>, unit, display_unit, description: &str, binding| Decl { name, ty: Real, causality: Out, variability, start, unit, display_unit, min: None, max: None, description: description.into(), binding };
        let stations = stations();
        let mut v = vec![
            decl("pulling_reaction".into(), Continuous, None, Some("N"), None, "drawing force F_D: the pull on the strip's right end", Output::PullingReaction),
            decl("clamping_force".into(), Continuous, None, Some("N"), None, "clamping force F_C: the force of the strip on the upper roller, upward positive", Output::ClampingForce),
            decl("mu_avg".into(), Continuous, None, None, None, "sum |t_T| A / sum t_N A over the roller nodes in contact", Output::MuAvg),
        ];
        for (i, (k, angle)) in stations.iter().enumerate() {
            v.push(decl(format!("wear_depth[{}]", i + 1), Continuous, None, Some("m"), Some("mm"), "Archard wear depth (K/H) sum t_N gamma of the roller at the station", Output::WearDepth(*k, *angle)));
        }
        for (i, (k, angle)) in stations.iter().enumerate() {
            v.push(decl(format!("wear_measure[{}]", i + 1), Continuous, None, Some("N/m"), None, "the report's unscaled wear measure sum t_N gamma of the roller at the station (wear_depth = K_over_H x this)", Output::WearMeasure(*k, *angle)));
        }
        for (i, (k, _)) in stations.iter().enumerate() {
            v.push(Decl { ty: Integer, ..decl(format!("wear_station_roller[{}]", i + 1), Constant, Some((k + 1) as f64), None, None, "roller of the station: 1 left lower, 2 upper, 3 right lower", Output::Station) });
        }
        for (i, (_, angle)) in stations.iter().enumerate() {
            v.push(decl(format!("wear_station_angle[{}]", i + 1), Constant, Some(*angle), Some("deg"), None, "angle of the station on its roller, counter-clockwise from +x about the roller's centre", Output::Station));
        }
        for (k, name) in [(0, "left_lower"), (2, "right_lower")] {
            for (c, axis) in ["x", "y"].iter().enumerate() {
                v.push(decl(format!("{name}_roller_force_{axis}"), Continuous, None, Some("N"), None, &format!("force of the strip on the {} roller, {axis} component", name.replace('_', " ")), Output::RollerForce(k, c)));
            }
        }
        v.push(decl("upper_roller_force_x".into(), Continuous, None, Some("N"), None, "force of the strip on the upper roller, x component (its y component is clamping_force)", Output::RollerForce(1, 0)));
        v.push(decl("entry_guide_force".into(), Continuous, None, Some("N"), None, "force of the strip on the entry guide (its left end held at its height), upward positive", Output::GuideForce(0)));
        v.push(decl("exit_guide_force".into(), Continuous, None, Some("N"), None, "force of the strip on the grip across the draw (its right end held at its height), upward positive", Output::GuideForce(1)));
        v.push(decl("upper_roller_travel".into(), Continuous, None, Some("m"), Some("mm"), "travel of the upper roller downward: bead_displacement, or what blank_holder_force pressed it to", Output::BeadTravel));
        for (k, name) in draw_bead::ROLLERS.iter().enumerate() {
            v.push(decl(format!("{name}_roller_rotation"), Continuous, None, Some("rad"), None, &format!("turn of the {} roller, counter-clockwise (0 with roller_mode = 0)", name.replace('_', " ")), Output::RollerRotation(k)));
        }
        v.push(decl("max_wear_depth".into(), Continuous, None, Some("m"), Some("mm"), "largest wear depth over all roller nodes, whatever the stations", Output::MaxWearDepth));
        v.push(decl("max_penetration".into(), Continuous, None, Some("m"), Some("mm"), "largest penetration of a roller node", Output::MaxPenetration));
        v
    }

    fn output(sim: Option<&DrawBead>, o: Output, w: f64) -> f64 {
        let Some(sim) = sim else { return 0.0 };
        let l = &sim.layout;
        let m = &sim.model;
        // A field of roller k's nodes.
        let nodal = |k: usize, field: fn(&ContactPointState) -> f64| -> Vec<f64> { m.contact_states(l.pairs[k]).iter().map(field).collect() };
        let wear = |k: usize| nodal(k, |s| s.wear);
        match o {
            Output::PullingReaction => l.outputs(m).pulling_reaction * w,
            Output::ClampingForce => l.outputs(m).clamping_force() * w,
            Output::RollerForce(k, c) => m.state().tool_forces[l.tools[k]][c] * w,
            Output::GuideForce(k) => l.outputs(m).guide_forces[k] * w,
            Output::MuAvg => m.mu_avg(&l.pairs),
            Output::MaxWearDepth => (0..3).flat_map(wear).fold(0.0, f64::max) * 1e-3,
            Output::MaxPenetration => m.state().max_penetration * 1e-3,
            Output::BeadTravel => l.bead_travel(m) * 1e-3,
            Output::RollerRotation(k) => l.roller_rotation(m, k),
            Output::WearDepth(k, angle) => interpolate(&l.angles[k], &wear(k), angle) * 1e-3,
            // N/mm to N/m.
            Output::WearMeasure(k, angle) => interpolate(&l.angles[k], &nodal(k, |s| s.wear_measure), angle) * 1e3,
            Output::Station => 0.0,
        }
    }

    /// The strip is the only deformable body.
    fn workpiece_elements(sim: &DrawBead) -> std::ops::Range<usize> {
        0..sim.model.mesh.elements.len()
    }

    fn wear_stations(_base: &DrawBeadConfig) -> Vec<Output> {
        stations().into_iter().map(|(k, angle)| Output::WearDepth(k, angle)).collect()
    }
}

/// The FMU reference's text about this rig (`fmu_reference`).
pub const REFERENCE_NOTES: RigNotes = RigNotes {
    rig: "Report §3.3, the draw bead simulator. A strip 80 mm x 1 mm (4 layers of mixed Q1/P0 plane-strain elements of 0.5 mm, the
report's steel) lies flat between three rigid rollers of radius 5 mm: two lower ones centred at (-11.5, -5) and (11.5, -5) mm
touch its bottom, the upper one at (0, 6) mm its top. bead_displacement moves the upper roller down (the report: 6.35 mm).
tool_displacement draws the strip's right end in +x (the report: 20 mm) through the rollers. The strip's ends are held at their
height (the report's guide rollers at the entry, the grip at the exit); the left end moves freely along the strip.

roller_mode = 0 locks the rollers (the report); roller_mode = 1 lets each turn freely about its axis (a rotation of the model with
zero moment), so that the strip rolls over them instead of sliding: the drawing force is then the bending and unbending alone,
and the difference of the two runs is what friction costs (Nine's relation, docs/draw_bead.md). The turns are the outputs
*_roller_rotation. bead_control = 0 drives the upper roller by bead_displacement (the report); bead_control = 1 presses it down
with blank_holder_force and its height follows from equilibrium (upper_roller_travel), as a blank holder presses a real bead.

The rollers are the slave sides, so the wear history lives on them; the strip's surfaces are the masters. Contact is
node-to-segment with a smoothed normal field by default (contact_discretization = 1: mortar). Friction follows mu(alpha) =
mu0 + a1 alpha, with mu0 = 0.144 and alpha the density of frictional work, in both phases. The penalties are 1e6 / 2e4 N/mm^3
(1e15 / 2e13 Pa/m): the report's 5e11 / 1e10 scaled as for the other rigs, with the report's ratio of 50.

pulling_reaction is the drawing force F_D and clamping_force the force of the strip on the upper roller, F_C. The forces on the
lower rollers and on the two guides close the strip's balance: F_D equals the sum of the roller forces' x components, and the
vertical forces sum to zero.",
    load_program: "The report's program, examples/draw_bead_load_program.csv: bead_displacement goes to 6.35 mm over [0, 0.1] s, then
tool_displacement goes to 0.02 m (20 mm of draw) over [0.1, 1.1] s with the roller held. Inputs are linear between the rows. The
default experiment's step of 0.005 s gives the report's 20 steps of bead and 200 steps of draw. tool_displacement may not exceed
the 20 mm the strip is long enough for (draw_distance in the resource file), and bead_displacement must stay below 10 mm (a
negative blank_holder_force is refused likewise): other values make the step fail with fmi2Discard, and the state stays
unchanged. In force control, ramp blank_holder_force instead of bead_displacement: the report's 6.35 mm of bead take 55 N per mm
of width in displacement control, but under a force the bead converges only up to about 40 N per mm (3.8 mm of travel) on the
default mesh (docs/draw_bead.md); 35 N per mm, held through the draw, converges (bench -- dbs force).",
    load_program_csv: include_str!("../../examples/draw_bead_load_program.csv"),
    stations: "wear_depth[i] is the wear depth of roller wear_station_roller[i] (1 left lower, 2 upper, 3 right lower) at
wear_station_angle[i], the angle of the station on its roller in degrees, counter-clockwise from +x about the roller's centre
in the roller's reference position (a free roller carries its stations round as it turns): 64 stations per roller, every
5.625 degrees from 0, the wear interpolated linearly in the angle between the roller's nodes (256 per roller by default). Fixed rollers wear where the strip wraps them: at the end of the report's run about 60 to 90 degrees on
the left lower roller, 90 to 130 on the right lower one and 220 to 310 on the upper one. max_wear_depth is the largest wear over all roller nodes, between the stations too.",
    window: [-24.0, 24.0, -14.0, 14.0],
    arrows: &[Arrow { from: [17.0, 3.0], to: [23.0, 3.0], label: "tool_displacement" }, Arrow { from: [0.0, 13.5], to: [0.0, 11.5], label: "bead_displacement" }],
};
