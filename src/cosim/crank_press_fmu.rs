//! The crank press (`press_line::crank_press`) as the FMU `CrankPress`: the variable table and
//! its bindings.

use super::block_fmu::{decl, BlockModel};
use super::variables::{Causality, Decl, VarType, Variability};
use crate::press_line::{CrankPress, PressParameters};

pub const MODEL_IDENTIFIER: &str = "CrankPress";
pub const RESOURCE_FILE: &str = "crank_press.json";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    ProcessForce,
    ToolDisplacement,
    BlankHolderForce,
    Stroke,
    RamPosition,
    CrankAngle,
    FrameDeflection,
    StrokesPerMinute,
    CrankRadius,
    RodLength,
    DrawDepth,
    FrameStiffness,
    CushionForce,
}

impl BlockModel for CrankPress {
    type Var = Var;
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const RESOURCE_FILE: &'static str = RESOURCE_FILE;
    const NOTES: &'static str = "
A mechanical crank press that drives a forming tool, for the press line of examples/press_line/. The crank turns at
strokes_per_minute; the ram follows the exact slider-crank motion x(phi) = r (1 - cos phi) + l - sqrt(l^2 - r^2 sin^2 phi)
below top dead centre (r = crank_radius, l = rod_length). Each revolution is one stroke: the Integer output stroke counts the
revolutions completed, so a wear FMU whose stroke input it drives starts a new workpiece at every top dead centre.

The tool meets the part draw_depth before bottom dead centre. From there on tool_displacement is the ram's travel past that
point less the frame deflection process_force / frame_stiffness: the frame springs under the process force, so the tool falls
short of the ram. The process force is the input of the last communication point (the coupling is explicit, as in every
co-simulation master with a fixed step), which is stable while the process stiffness dF/du stays below frame_stiffness. When the
ram has passed bottom dead centre, the tool has reached the draw depth less the sag and is off the part: tool_displacement holds
that value until the next stroke. blank_holder_force is the die cushion: it builds up with the ram's position, cushion_force x
x / (2 r - draw_depth), is full from contact on and through the return stroke, and starts from zero with the next stroke.

At t = 0 every output is zero (top dead centre). Parameters are fixed. A step has no iteration and cannot fail; the state
(parameters, input, outputs and the bottom value of the running stroke) can be got, set and serialized.";

    fn from_resource(json: &str) -> Result<Self, String> {
        let p: PressParameters = serde_json::from_str(json).map_err(|e| format!("{RESOURCE_FILE}: {e}"))?;
        p.check().map_err(|e| format!("{RESOURCE_FILE}: {e}"))?;
        Ok(CrankPress::new(p))
    }

    fn variables(&self) -> Vec<Decl<Var>> {
        use Causality::*;
        use VarType::*;
        use Variability::*;
        let p = &self.parameters;
        let positive = |v: Decl<Var>| Decl { min: Some(0.0), ..v };
        vec![
            decl("process_force", Real, Input, Continuous, Some(0.0), Some("N"), "process force on the tool (the wear FMU's pulling reaction): the frame springs under it", Var::ProcessForce),
            decl("tool_displacement", Real, Output, Continuous, None, Some("m"), "displacement that reaches the tool: ram travel past contact less the frame deflection; held at its bottom value on the return stroke", Var::ToolDisplacement),
            decl("blank_holder_force", Real, Output, Continuous, None, Some("N"), "die-cushion force: builds up while the ram closes, full from contact on", Var::BlankHolderForce),
            decl("stroke", Integer, Output, Discrete, None, None, "revolutions completed: the number of the running stroke, from 0", Var::Stroke),
            decl("ram_position", Real, Output, Continuous, None, Some("m"), "ram position below top dead centre", Var::RamPosition),
            decl("crank_angle", Real, Output, Continuous, None, Some("rad"), "crank angle in the running revolution, 0 at top dead centre", Var::CrankAngle),
            decl("frame_deflection", Real, Output, Continuous, None, Some("m"), "frame deflection process_force / frame_stiffness while the tool is on the part", Var::FrameDeflection),
            positive(decl("strokes_per_minute", Real, Parameter, Fixed, Some(p.strokes_per_minute), None, "crank speed [1/min]: one stroke per revolution", Var::StrokesPerMinute)),
            positive(decl("crank_radius", Real, Parameter, Fixed, Some(p.crank_radius), Some("m"), "crank radius: the ram's stroke is twice it", Var::CrankRadius)),
            positive(decl("rod_length", Real, Parameter, Fixed, Some(p.rod_length), Some("m"), "connecting rod length, longer than the crank radius", Var::RodLength)),
            positive(decl("draw_depth", Real, Parameter, Fixed, Some(p.draw_depth), Some("m"), "ram travel from where the tool meets the part to bottom dead centre: the tool displacement of a stroke with a rigid frame", Var::DrawDepth)),
            positive(decl("frame_stiffness", Real, Parameter, Fixed, Some(p.frame_stiffness), Some("N/m"), "stiffness of the frame between drive and tool", Var::FrameStiffness)),
            positive(decl("cushion_force", Real, Parameter, Fixed, Some(p.cushion_force), Some("N"), "die-cushion (blank holder) force", Var::CushionForce)),
        ]
    }

    fn get(&self, v: Var) -> f64 {
        let (p, o) = (&self.parameters, &self.outputs);
        match v {
            Var::ProcessForce => self.process_force,
            Var::ToolDisplacement => o.tool_displacement,
            Var::BlankHolderForce => o.blank_holder_force,
            Var::Stroke => o.stroke as f64,
            Var::RamPosition => o.ram_position,
            Var::CrankAngle => o.crank_angle,
            Var::FrameDeflection => o.frame_deflection,
            Var::StrokesPerMinute => p.strokes_per_minute,
            Var::CrankRadius => p.crank_radius,
            Var::RodLength => p.rod_length,
            Var::DrawDepth => p.draw_depth,
            Var::FrameStiffness => p.frame_stiffness,
            Var::CushionForce => p.cushion_force,
        }
    }

    fn set(&mut self, v: Var, value: f64) -> Result<(), String> {
        let p = &mut self.parameters;
        let field = match v {
            Var::ProcessForce => &mut self.process_force,
            Var::StrokesPerMinute => &mut p.strokes_per_minute,
            Var::CrankRadius => &mut p.crank_radius,
            Var::RodLength => &mut p.rod_length,
            Var::DrawDepth => &mut p.draw_depth,
            Var::FrameStiffness => &mut p.frame_stiffness,
            Var::CushionForce => &mut p.cushion_force,
            _ => return Err(format!("{v:?} is an output")),
        };
        *field = value;
        Ok(())
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        CrankPress::initialize(self, start_time)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.update(t + h);
        Ok(())
    }
}
