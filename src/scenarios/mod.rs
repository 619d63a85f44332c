//! Scenario builders: parameters -> models with their loads and outputs.

pub mod strip_bending;
