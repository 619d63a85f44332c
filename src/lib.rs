//! wearsim: finite-element frictional contact with tool wear for sheet-metal forming.

pub mod material;
pub mod fe;
pub mod fmi2;
pub mod solver;
pub mod model;
pub mod output;
pub mod scenarios;
pub mod contact;
pub mod dual;
pub mod parallel;
pub mod simd;
pub mod cosim;
pub mod press_line;
