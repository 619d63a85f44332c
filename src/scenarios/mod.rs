//! Scenario builders: parameters -> models with their loads and outputs.

pub mod bending_under_tension;
pub mod draw_bead;
pub mod sliding_block;
pub mod strip_bending;
pub mod wear_profile;
