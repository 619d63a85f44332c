//! The tool-life model (`press_line::tool_life`) as the FMU `ToolLife`: the variable table and
//! its bindings.

use serde::Deserialize;

use super::block_fmu::{decl, BlockModel};
use super::variables::{Causality, Decl, VarType, Variability};
use crate::press_line::ToolLife;

pub const MODEL_IDENTIFIER: &str = "ToolLife";
pub const RESOURCE_FILE: &str = "tool_life.json";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Var {
    WearDepth,
    StrokesDone,
    WearPerStroke,
    RemainingStrokes,
    PredictedToolLife,
    RegrindDue,
    WearLimit,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Resource {
    wear_limit: f64,
}

impl BlockModel for ToolLife {
    type Var = Var;
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const RESOURCE_FILE: &'static str = RESOURCE_FILE;
    const NOTES: &'static str = "
A tool-life model for the press line of examples/press_line/. Its inputs are a wear FMU's largest wear depth (max_wear_depth)
and its strokes_done. Whenever strokes_done grows, the wear added since the last change divided by the strokes added is the
wear_per_stroke, so a wear FMU that lets one simulated stroke stand for N strokes (strokes_per_simulated_stroke) is read
correctly. From the wear at that stroke change the tool reaches wear_limit after remaining_strokes = (wear_limit - wear) /
wear_per_stroke more strokes, at stroke predicted_tool_life: that is when to regrind. The three are 0 until a stroke has
finished. regrind_due is true once the wear has reached the limit. If strokes_done falls, a new tool is in the press (the wear
FMU was reset) and the record starts over.

The extrapolation is linear in the wear of the last finished stroke: as mu(alpha) softens and, with a geometry update, the tool
flattens, the prediction follows from stroke to stroke. At t = 0 every output is zero. Parameters are fixed; the step cannot
fail; the state can be got, set and serialized.";

    fn from_resource(json: &str) -> Result<Self, String> {
        let r: Resource = serde_json::from_str(json).map_err(|e| format!("{RESOURCE_FILE}: {e}"))?;
        let m = ToolLife::new(r.wear_limit);
        m.clone().initialize().map_err(|e| format!("{RESOURCE_FILE}: {e}"))?;
        Ok(m)
    }

    fn variables(&self) -> Vec<Decl<Var>> {
        use Causality::*;
        use VarType::*;
        use Variability::*;
        vec![
            decl("wear_depth", Real, Input, Continuous, Some(0.0), Some("m"), "the tool's largest wear depth (a wear FMU's max_wear_depth)", Var::WearDepth),
            Decl { min: Some(0.0), ..decl("strokes_done", Integer, Input, Discrete, Some(0.0), None, "strokes finished on the tool (a wear FMU's strokes_done)", Var::StrokesDone) },
            decl("wear_per_stroke", Real, Output, Continuous, None, Some("m"), "wear per stroke of the strokes finished last; 0 until a stroke has finished", Var::WearPerStroke),
            decl("remaining_strokes", Real, Output, Continuous, None, None, "strokes left until the wear reaches wear_limit at that rate; 0 until a stroke has finished", Var::RemainingStrokes),
            decl("predicted_tool_life", Real, Output, Continuous, None, None, "the stroke at which the wear reaches wear_limit (when to regrind); 0 until a stroke has finished", Var::PredictedToolLife),
            decl("regrind_due", Boolean, Output, Discrete, None, None, "the wear has reached wear_limit", Var::RegrindDue),
            Decl { min: Some(0.0), ..decl("wear_limit", Real, Parameter, Fixed, Some(self.wear_limit), Some("m"), "wear depth at which the tool is reground", Var::WearLimit) },
        ]
    }

    fn get(&self, v: Var) -> f64 {
        let o = &self.outputs;
        match v {
            Var::WearDepth => self.wear_depth,
            Var::StrokesDone => self.strokes_done as f64,
            Var::WearPerStroke => o.wear_per_stroke,
            Var::RemainingStrokes => o.remaining_strokes,
            Var::PredictedToolLife => o.predicted_tool_life,
            Var::RegrindDue => o.regrind_due as i32 as f64,
            Var::WearLimit => self.wear_limit,
        }
    }

    fn set(&mut self, v: Var, value: f64) -> Result<(), String> {
        match v {
            Var::WearDepth => self.wear_depth = value,
            Var::StrokesDone if value <= i32::MAX as f64 => self.strokes_done = value as i32,
            Var::WearLimit => self.wear_limit = value,
            _ => return Err(format!("{v:?} cannot be set to {value}")),
        }
        Ok(())
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        ToolLife::initialize(self)
    }

    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), String> {
        self.update();
        Ok(())
    }
}
