//! The integration tests, one module per file of tests/, built as one test binary: twenty
//! binaries took twenty links against the library, and cargo ran them one after another, so
//! a long test held one of CI's two cores while the other idled. Here the harness runs the
//! tests of every file side by side (`cargo test --release --test integration <file>::` runs
//! one file's).

mod common;

mod bending_under_tension;
mod but_fmu;
mod but_step_size;
mod cli;
mod contact_tangent;
mod cutting_fmu;
mod draw_bead_fmu;
mod fmi2_abi;
mod fmu_reference;
mod fmu_rust;
mod model_description;
mod mortar_contact;
mod output;
mod predictor;
mod press_line_fmus;
mod process_window;
mod sliding_block;
mod solid;
mod strokes;
