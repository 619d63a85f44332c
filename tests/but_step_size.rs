//! The same load path in 30 and in 300 communication steps gives the same answers: the
//! internal increments are bounded by the tool's travel, not by the master's step.

use wearsim::cosim::bending_under_tension_fmu::{BendingUnderTensionFmu, RESOURCE_FILE};
use wearsim::cosim::Slave;

use crate::common;
use common::{resource, vr};

/// The report's run: the blank holder force ramps to 1507.7 N in 5 steps on [0, 0.05] s, then
/// the strip is pulled 30 mm on [0.05, 1.05] s in `pull_steps` equal steps. Returns the pulling
/// reaction, the largest die wear and the internal increments of the pull. The stepping, not
/// the contact, is under test: node to segment runs it in less than half the time of the
/// mortar default, which passes it too (measured 2026-12-18: 92 s against 211 s for both runs).
fn report_run(pull_steps: usize) -> (f64, f64, i64) {
    let mut fmu = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    fmu.set(vr(&fmu, "contact_discretization"), 0.0).unwrap();
    let (u, f) = (vr(&fmu, "tool_displacement"), vr(&fmu, "blank_holder_force"));
    let increments = vr(&fmu, "increments");
    fmu.initialize(0.0).unwrap();
    for k in 1..=5 {
        fmu.set(f, 1507.7 * k as f64 / 5.0).unwrap();
        fmu.do_step(0.01 * (k - 1) as f64, 0.01).unwrap();
    }
    let h = 1.0 / pull_steps as f64;
    let mut pull_increments = 0;
    for k in 1..=pull_steps {
        let t = 0.05 + h * (k - 1) as f64;
        fmu.set(u, 0.03 * k as f64 / pull_steps as f64).unwrap();
        fmu.do_step(t, h).unwrap_or_else(|e| panic!("{pull_steps} steps, step {k}: {e}"));
        pull_increments += fmu.get(increments) as i64;
    }
    (fmu.get(vr(&fmu, "pulling_reaction")), fmu.get(vr(&fmu, "max_wear_depth")), pull_increments)
}

#[test]
fn thirty_and_three_hundred_steps_of_the_reports_pull_agree() {
    let (f_300, w_300, n_300) = report_run(300);
    let (f_30, w_30, n_30) = report_run(30);
    // Measured: F2 and the largest wear agree to 1e-11 (300 increments each); without the
    // travel bound, 30 steps took 168 increments and the largest wear was 3.1 % lower.
    eprintln!("300 steps: F2 {f_300} N, largest wear {w_300:e} m, {n_300} increments; 30 steps: F2 {f_30} N, largest wear {w_30:e} m, {n_30} increments");
    // The tolerances: F2 within 0.5 %, the largest die wear within 2 %.
    assert!(((f_30 - f_300) / f_300).abs() < 5e-3);
    assert!(((w_30 - w_300) / w_300).abs() < 2e-2);
}
