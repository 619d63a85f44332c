//! Scenario builders: parameters -> models with their loads and outputs.

pub mod sliding_block;
pub mod strip_bending;
