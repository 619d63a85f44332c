//! The Cutting FMU (report §3.4): `tool_displacement` [m] moves the punch down into the sheet
//! that lies on the fixed die; each doStep runs the Newton FE solver over adaptive internal
//! increments.
//!
//! Wear stations: `wear_depth[i]` is the punch's wear at `wear_station_s[i]`, the signed
//! distance along the punch's profile from its cutting edge (negative on the face that presses
//! the sheet, positive up the flank); `lower_tool_wear_depth[j]` is the die's wear at
//! `lower_tool_station_s[j]`, likewise (negative on its top face, positive down its flank). The
//! stations are the tools' nodes of the default mesh; finer meshes are interpolated.

use super::fmu_reference::{Arrow, RigNotes};
use super::scenario_fmu::{interpolate, FmuScenario, InputDecl, InputKind, ScenarioFmu, SwitchDecl};
use super::variables::{Causality, Decl, VarType, Variability};
use crate::contact::{ContactParameters, ContactPointState, RigidMotion};
use crate::material::J2Plasticity;
use crate::model::{Amplitude, Model};
use crate::scenarios::cutting::{self, Cutting, CuttingConfig};
use crate::solver::NewtonSettings;

pub const MODEL_IDENTIFIER: &str = "Cutting";
pub const RESOURCE_FILE: &str = "cutting.json";

pub type CuttingFmu = ScenarioFmu<CuttingScenario>;

pub struct CuttingScenario;

/// Station outputs carry their position [mm] (that of the default mesh), so that a refined
/// mesh is interpolated there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Output {
    PunchForce,
    PunchLateralForce,
    /// Force of the sheet on the die, component c.
    DieForce(usize),
    MuAvg,
    MaxWearDepth,
    MaxPenetration,
    PunchTravel,
    MinJacobianRatio,
    /// The pad's push on the sheet (upward positive) and its travel downward.
    PadForce,
    PadTravel,
    ShearZonePlasticStrain,
    /// Wear of tool k (0 punch, 1 die) at signed distance s from its edge [mm].
    WearDepth(usize, f64),
    /// The report's unscaled wear measure of tool k at s.
    WearMeasure(usize, f64),
    /// A station's position (a constant: its start value).
    Station,
}

/// Signed distances from the edge [mm] of each tool's nodes in the default mesh.
fn stations(base: &CuttingConfig) -> [Vec<f64>; 2] {
    match cutting::build(base) {
        Ok(c) => c.layout.edge_distance,
        Err(_) => Default::default(),
    }
}

impl FmuScenario for CuttingScenario {
    type Config = CuttingConfig;
    type Sim = Cutting;
    type Output = Output;
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const RESOURCE_FILE: &'static str = RESOURCE_FILE;
    const NOTES: &'static RigNotes = &REFERENCE_NOTES;
    /// The report's increment, 1 µm of punch travel (100 steps over 0.1 mm): coarser
    /// communication steps are cut to it, so that they give the answers of the report's steps.
    const MAX_TRAVEL_INCREMENT: f64 = 1e-6;
    const STROKES: bool = true;
    /// The punch thins the sheet's through-thickness lines by its travel (20 % at the end of the
    /// report's stroke), past the necking limit: that is the cut, not a failing part.
    const PROCESS_WINDOW: bool = false;
    const INPUTS: &'static [InputDecl] = &[
        InputDecl { name: "tool_displacement", kind: InputKind::Displacement, description: "travel of the punch (the upper tool) downward into the sheet" },
        InputDecl { name: "blank_holder_force", kind: InputKind::Force, description: "force of the hold-down pad under the sheet's left part, pressing it up against the punch (0: the report's free sheet)" },
    ];

    const SWITCHES: &'static [SwitchDecl] = &[SwitchDecl { name: "hold_down_pad", options: &["none", "pad"], description: "no hold-down pad (the report), or the pad under the sheet's left part that blank_holder_force presses up" }];

    fn switch(c: &CuttingConfig, _k: usize) -> usize {
        c.hold_down_pad as usize
    }
    fn set_switch(c: &mut CuttingConfig, _k: usize, value: usize) {
        c.hold_down_pad = value == 1;
    }
    fn parse(json: &str) -> Result<CuttingConfig, String> {
        let c = CuttingConfig::from_json(json).map_err(|e| format!("line {}, column {}: {e}", e.line(), e.column()))?;
        c.validate().map_err(|e| e.to_string())?;
        Ok(c)
    }
    fn material(c: &mut CuttingConfig) -> &mut J2Plasticity {
        &mut c.material
    }
    fn contact(c: &mut CuttingConfig) -> &mut ContactParameters {
        &mut c.contact
    }
    fn newton(c: &mut CuttingConfig) -> &mut NewtonSettings {
        &mut c.newton
    }
    /// Every element size of the sheet and of the tools divided by `factor`.
    fn refine(base: &CuttingConfig, factor: usize) -> CuttingConfig {
        let f = factor as f64;
        CuttingConfig {
            sheet_layers: base.sheet_layers * factor,
            fine_element_length: base.fine_element_length / f,
            edge_element_length: base.edge_element_length / f,
            coarse_elements: base.coarse_elements * factor,
            tool_face_segments: base.tool_face_segments * factor,
            tool_flank_segments: base.tool_flank_segments * factor,
            edge_segments: base.edge_segments * factor,
            tool_edge_segment: base.tool_edge_segment / f,
            ..base.clone()
        }
    }
    fn build(c: &CuttingConfig) -> Result<Cutting, String> {
        cutting::build(c).map_err(|e| e.to_string())
    }
    fn model(sim: &Cutting) -> &Model {
        &sim.model
    }
    fn model_mut(sim: &mut Cutting) -> &mut Model {
        &mut sim.model
    }
    fn set_drives(sim: &mut Cutting, t: f64, h: f64, from: &[f64], to: &[f64]) -> Result<(), String> {
        let thickness = sim.layout.config.sheet_thickness;
        // Past the sheet's thickness the punch would pass the die: the sheet is never separated
        // in this model (no fracture), so the travel stays below it.
        if !(0.0..thickness).contains(&to[0]) {
            return Err(format!("tool_displacement must lie in [0, {thickness} mm) (the sheet's thickness: the model does not separate the sheet), got {} mm", to[0]));
        }
        if !(to[1].is_finite() && to[1] >= 0.0) {
            return Err(format!("blank_holder_force must be finite and >= 0 (the pad presses the sheet up), got {} N/mm", to[1]));
        }
        let table = |a: f64, b: f64| Amplitude::Table { points: vec![[t, a], [t + h, b]] };
        match sim.layout.pad {
            Some((pad, _)) => sim.model.rigid_tools[pad].set_applied_force(0, 1.0, table(from[1], to[1])).map_err(|e| e.to_string())?,
            None if to[1] > 0.0 => return Err(format!("blank_holder_force is {} N/mm but there is no hold-down pad to press: set the parameter hold_down_pad to 1 (pad)", to[1])),
            None => {}
        }
        sim.model.rigid_tools[sim.layout.tools[0]].motion = RigidMotion { displacement: [0.0, -1.0], amplitude: table(from[0], to[0]) };
        Ok(())
    }

    fn outputs(base: &CuttingConfig) -> Vec<Decl<Output>> {
        use Causality::Output as Out;
        use VarType::Real;
        use Variability::*;
        let decl = |name: String, variability, start: Option<f64>, unit, display_unit, description: &str, binding| Decl { name, ty: Real, causality: Out, variability, start, unit, display_unit, min: None, max: None, description: description.into(), binding };
        let [punch_s, die_s] = stations(base);
        let mut v = vec![
            decl("pulling_reaction".into(), Continuous, None, Some("N"), None, "punch force: the force of the sheet on the punch, upward positive (what the press pushes down with)", Output::PunchForce),
            decl("punch_lateral_force".into(), Continuous, None, Some("N"), None, "force of the sheet on the punch along x (toward the die positive): what pushes the tools apart", Output::PunchLateralForce),
            decl("mu_avg".into(), Continuous, None, None, None, "sum |t_T| A / sum t_N A over the tool nodes in contact", Output::MuAvg),
        ];
        for (i, s) in punch_s.iter().enumerate() {
            v.push(decl(format!("wear_depth[{}]", i + 1), Continuous, None, Some("m"), Some("mm"), "Archard wear depth (K/H) sum t_N gamma of the punch at the station", Output::WearDepth(0, *s)));
        }
        for (i, s) in punch_s.iter().enumerate() {
            v.push(decl(format!("wear_measure[{}]", i + 1), Continuous, None, Some("N/m"), None, "the report's unscaled wear measure sum t_N gamma of the punch at the station (wear_depth = K_over_H x this)", Output::WearMeasure(0, *s)));
        }
        for (i, s) in punch_s.iter().enumerate() {
            v.push(decl(format!("wear_station_s[{}]", i + 1), Constant, Some(s * 1e-3), Some("m"), Some("mm"), "station along the punch's profile from its cutting edge: negative on its face, positive up its flank", Output::Station));
        }
        for (j, s) in die_s.iter().enumerate() {
            v.push(decl(format!("lower_tool_wear_depth[{}]", j + 1), Continuous, None, Some("m"), Some("mm"), "Archard wear depth of the die (the lower tool) at the station", Output::WearDepth(1, *s)));
        }
        for (j, s) in die_s.iter().enumerate() {
            v.push(decl(format!("lower_tool_station_s[{}]", j + 1), Constant, Some(s * 1e-3), Some("m"), Some("mm"), "station along the die's profile from its cutting edge: negative on its face, positive down its flank", Output::Station));
        }
        for (c, axis) in ["x", "y"].iter().enumerate() {
            v.push(decl(format!("lower_tool_force_{axis}"), Continuous, None, Some("N"), None, &format!("force of the sheet on the die, {axis} component"), Output::DieForce(c)));
        }
        v.push(decl("punch_travel".into(), Continuous, None, Some("m"), Some("mm"), "travel of the punch downward (tool_displacement, as reached)", Output::PunchTravel));
        v.push(decl("hold_down_force".into(), Continuous, None, Some("N"), None, "force of the hold-down pad on the sheet, upward positive (blank_holder_force, as reached)", Output::PadForce));
        v.push(decl("hold_down_travel".into(), Continuous, None, Some("m"), Some("mm"), "travel of the hold-down pad downward, as the sheet pushes it", Output::PadTravel));
        v.push(decl("min_jacobian_ratio".into(), Continuous, None, None, None, "smallest det F over the sheet's Gauss points (det J / det J0 of the bilinear elements): an element inverts at 0", Output::MinJacobianRatio));
        v.push(decl("shear_zone_plastic_strain".into(), Continuous, None, None, None, "mean equivalent plastic strain of the Gauss points between the two cutting edges", Output::ShearZonePlasticStrain));
        v.push(decl("max_wear_depth".into(), Continuous, None, Some("m"), Some("mm"), "largest wear depth over all tool nodes (punch and die), whatever the stations", Output::MaxWearDepth));
        v.push(decl("max_penetration".into(), Continuous, None, Some("m"), Some("mm"), "largest penetration of a tool node", Output::MaxPenetration));
        v
    }

    fn output(sim: Option<&Cutting>, o: Output, w: f64) -> f64 {
        let Some(sim) = sim else { return 0.0 };
        let l = &sim.layout;
        let m = &sim.model;
        // A field of tool k's nodes.
        let nodal = |k: usize, field: fn(&ContactPointState) -> f64| -> Vec<f64> { m.contact_states(l.pairs[k]).iter().map(field).collect() };
        let wear = |k: usize| nodal(k, |s| s.wear);
        let force = |k: usize| m.state().tool_forces[l.tools[k]];
        match o {
            Output::PunchForce => force(0).y * w,
            Output::PunchLateralForce => force(0).x * w,
            Output::DieForce(c) => force(1)[c] * w,
            Output::MuAvg => m.mu_avg(&l.pairs),
            Output::MaxWearDepth => (0..2).flat_map(wear).fold(0.0, f64::max) * 1e-3,
            Output::MaxPenetration => m.state().max_penetration * 1e-3,
            Output::PunchTravel => -m.rigid_tools[l.tools[0]].displacement(m.state().time).y * 1e-3,
            Output::MinJacobianRatio => cutting::min_jacobian_ratio(m),
            Output::PadForce => l.pad.map_or(0.0, |(pad, _)| -m.state().tool_forces[pad].y) * w,
            Output::PadTravel => l.pad.map_or(0.0, |(pad, _)| -m.tool_coordinates(pad)[0]) * 1e-3,
            Output::ShearZonePlasticStrain => cutting::shear_zone_plastic_strain(m, &l.config),
            Output::WearDepth(k, s) => interpolate(&l.edge_distance[k], &wear(k), s) * 1e-3,
            // N/mm to N/m.
            Output::WearMeasure(k, s) => interpolate(&l.edge_distance[k], &nodal(k, |s| s.wear_measure), s) * 1e3,
            // Constants are answered from their start value by the FMU layer.
            Output::Station => 0.0,
        }
    }

    /// The sheet is the only deformable body.
    fn workpiece_elements(sim: &Cutting) -> std::ops::Range<usize> {
        0..sim.model.mesh.elements.len()
    }

    fn wear_stations(base: &CuttingConfig) -> Vec<Output> {
        stations(base)[0].iter().map(|s| Output::WearDepth(0, *s)).collect()
    }
}

/// The FMU reference's text about this rig (`fmu_reference`).
pub const REFERENCE_NOTES: RigNotes = RigNotes {
    rig: "Report §3.4, the cutting test. A sheet 7 mm x 0.5 mm of the report's steel (mixed Q1/P0 plane-strain elements: 25
layers, elements of 10 µm along x over the 0.4 mm cutting zone, 8 elements graded to each end; 1400 in all) lies on y = 0...0.5
mm, held in x at both ends (the report's symmetry conditions). Two rigid tools 3.475 mm long, with cutting edges 0.05 mm apart
(10 % of the thickness): the die under the sheet's right part is fixed, its edge at (3.525, 0) mm; the punch on its left part,
edge at (3.475, 0.5) mm, moves down by tool_displacement. The report's edges are sharp; here each is rounded by 5 µm (1 % of the
thickness), which puts the largest wear at the edge and makes it converge far better with the mesh than a sharp corner node
(docs/cutting.md).

The tools are the slave sides, as in the report, so the wear history lives on them: each is a polyline of 124 segments (90 on
the face, 4 on the edge's arc, 30 on a flank 0.3 mm long), graded from 2.5 µm at the edge, finer than the sheet's elements
there. Contact is node-to-segment. Friction follows mu(alpha) = mu0 + a1 alpha, with mu0 = 0.144 and a1 = -6.66e-7 mm/N (the report's 0.666e-3 per
kN/mm). The penalties are 3e8 / 3e6 N/mm^3 (3e17 / 3e15 Pa/m), the report's ratio of 100: the sheet presses on the tools' edges with
several GPa, and below these the wear at the edge still grows with the penalties (docs/cutting.md).

With the parameter hold_down_pad = 1 (pad) a hold-down pad lies under the sheet's left part, under the punch: a rigid tool with
the punch's profile mirrored (its face y = 0 from x = 0 to the punch's edge, the same rounded edge), free to move in y.
blank_holder_force presses it up against the sheet, so that the part under the punch is clamped between the two, as by a
fine-blanking tool's counter-punch. The default, 0 (none), is the report's setup without a pad; blank_holder_force must then
stay 0.

pulling_reaction is the punch force, the force of the sheet on the punch (upward positive); punch_lateral_force is its x
component, which pushes the tools apart. hold_down_force is the pad's push on the sheet and hold_down_travel its travel down. The sheet is not separated (there is no fracture in the model), so the punch's
travel must stay below the sheet's thickness. min_jacobian_ratio tells how far the most distorted element is from inverting.",
    load_program: "The report's program, examples/cutting_load_program.csv: tool_displacement goes to 0.1 mm (20 % of the sheet's
thickness) over [0, 1] s. The default experiment's step of 0.01 s gives the report's 100 steps; a coarser step is cut into
internal increments of at most 1 µm of travel (max_travel_increment), the report's. blank_holder_force stays 0 (no pad force,
as the report). tool_displacement must lie in [0, 0.5 mm) and blank_holder_force must be >= 0: other values make the step fail
with fmi2Discard, and the state stays unchanged.",
    load_program_csv: include_str!("../../examples/cutting_load_program.csv"),
    stations: "wear_depth[i] is the punch's wear depth at wear_station_s[i], the signed distance along the punch's profile from its
cutting edge: negative along the face that presses the sheet (to -3.475 mm), positive up the flank (to 0.3 mm).
lower_tool_wear_depth[j] is the die's at lower_tool_station_s[j], likewise (negative along its top face, positive down its
flank). With mesh_refinement = 1 the stations are the tools' nodes of the default mesh; finer meshes are interpolated linearly.
max_wear_depth is the largest wear of both tools.",
    window: [2.9, 4.1, -0.35, 0.85],
    arrows: &[Arrow { from: [3.2, 0.84], to: [3.2, 0.64], label: "tool_displacement" }, Arrow { from: [3.2, -0.34], to: [3.2, -0.14], label: "blank_holder_force" }],
};
