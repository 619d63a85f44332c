//! The models of the press line that a wear FMU is coupled with (examples/press_line/): a crank
//! press that drives the forming tool and a tool-life model that reads the wear per stroke. Plain
//! models with their state; `cosim::crank_press_fmu` and `cosim::tool_life_fmu` package them.

pub mod crank_press;
pub mod tool_life;

pub use crank_press::{CrankPress, PressParameters};
pub use tool_life::ToolLife;
