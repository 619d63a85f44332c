//! The BendingUnderTension slave (the FMU's safe layer below the C ABI): bad inputs leave the
//! state exactly as it was, and a serialized state continues bit for bit in a fresh instance.

use wearsim::cosim::bending_under_tension_fmu::{BendingUnderTensionFmu, BendingUnderTensionScenario, RESOURCE_FILE};
use wearsim::cosim::scenario_fmu::FmuScenario;
use wearsim::cosim::Slave;

use crate::common;
use common::{resource, vr};

/// Blank holder force in 2 steps, then 5 steps of 0.1 mm of pull.
fn loaded() -> BendingUnderTensionFmu {
    loaded_with(&[])
}

/// A fresh instance with parameters set, initialized at t = 0.
fn loaded_params(params: &[(&str, f64)]) -> BendingUnderTensionFmu {
    let mut fmu = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    for (name, v) in params {
        fmu.set(vr(&fmu, name), *v).unwrap();
    }
    fmu.initialize(0.0).unwrap();
    fmu
}

/// `loaded`, with parameters set before initialization.
fn loaded_with(params: &[(&str, f64)]) -> BendingUnderTensionFmu {
    let mut fmu = loaded_params(params);
    let (u, f) = (vr(&fmu, "tool_displacement"), vr(&fmu, "blank_holder_force"));
    let h = 0.01;
    let mut t = 0.0;
    for k in 1..=7 {
        fmu.set(f, 1507.7 * (k as f64 / 2.0).min(1.0)).unwrap();
        fmu.set(u, 1e-4 * (k as f64 - 2.0).max(0.0)).unwrap();
        fmu.do_step(t, h).unwrap_or_else(|e| panic!("step {k}: {e}"));
        t += h;
    }
    fmu
}

#[test]
fn bad_inputs_are_refused_and_leave_the_state_unchanged() {
    let mut fmu = loaded();
    let (u, f) = (vr(&fmu, "tool_displacement"), vr(&fmu, "blank_holder_force"));
    let pull = fmu.get(vr(&fmu, "pulling_reaction"));
    assert!(pull > 200.0, "{pull}");
    // Beyond the strip's drawn length (30 mm in the resource file), and a negative force.
    fmu.set(u, 0.05).unwrap();
    let before = fmu.serialize();
    let e = fmu.do_step(fmu.time(), 0.01).unwrap_err();
    assert!(e.contains("tool_displacement"), "{e}");
    assert!(fmu.serialize() == before, "the refused step changed the state");
    fmu.set(u, 5e-4).unwrap();
    fmu.set(f, -1.0).unwrap();
    let before = fmu.serialize();
    let e = fmu.do_step(fmu.time(), 0.01).unwrap_err();
    assert!(e.contains("blank_holder_force"), "{e}");
    assert!(fmu.serialize() == before, "the refused step changed the state");
    assert!(fmu.set(u, f64::NAN).is_err());
}

#[test]
fn serialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    let mut a = loaded();
    let bytes = a.serialize();
    let mut b = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    b.deserialize(&bytes).unwrap();
    let u = vr(&a, "tool_displacement");
    for fmu in [&mut a, &mut b] {
        fmu.set(u, 6e-4).unwrap();
        let t = fmu.time();
        fmu.do_step(t, 0.01).unwrap();
    }
    for name in ["pulling_reaction", "back_tension", "mu_avg", "wear_depth[10]", "blank_holder_wear_depth[60]"] {
        let k = vr(&a, name);
        assert_eq!(a.get(k).to_bits(), b.get(k).to_bits(), "{name}");
    }
}

#[test]
fn contact_discretization_parameter_selects_the_contact_and_refuses_other_codes() {
    // The contact through the FMU parameter (mortar is the default, 1; node to segment 0): the
    // blank holder's normal contact force equals the applied 1507.7 N within 0.1 % with both
    // (equilibrium), F2 of one is in the other's range (within 2 %) but not bit-equal to it (the
    // parameter took effect); codes other than 0 and 1 are refused.
    let nts = loaded_with(&[("contact_discretization", 0.0)]);
    let mortar = loaded();
    let get = |f: &BendingUnderTensionFmu, name: &str| f.get(vr(f, name));
    assert_eq!((get(&mortar, "contact_discretization"), get(&nts, "contact_discretization")), (1.0, 0.0));
    for f in [&mortar, &nts] {
        let bh = get(f, "blank_holder_normal_force");
        assert!((bh - 1507.7).abs() < 1e-3 * 1507.7, "blank holder force {bh}");
    }
    let (fm, fn_) = (get(&mortar, "pulling_reaction"), get(&nts, "pulling_reaction"));
    println!("after 0.5 mm: F2 mortar {fm:.3} N, node to segment {fn_:.3} N");
    assert!((fm - fn_).abs() < 0.02 * fn_ && fm != fn_, "{fm} vs {fn_}");
    let mut fresh = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    let k = vr(&fresh, "contact_discretization");
    assert!(fresh.set(k, 2.0).is_err() && fresh.set(k, 0.5).is_err());
}

/// Steps of `h` from t = 0 with the blank holder force `bhf(t)` at each step's start and no
/// pull, until `until`; every step must converge. Returns the instance.
fn blank_holder_program(params: &[(&str, f64)], h: f64, until: f64, bhf: impl Fn(f64) -> f64, mut check: impl FnMut(usize, &BendingUnderTensionFmu)) -> BendingUnderTensionFmu {
    let mut fmu = loaded_params(params);
    let (u, f) = (vr(&fmu, "tool_displacement"), vr(&fmu, "blank_holder_force"));
    let mut k = 0;
    while fmu.time() < until - 1e-12 {
        let t = fmu.time();
        fmu.set(f, bhf(t)).unwrap();
        fmu.set(u, 0.0).unwrap();
        fmu.do_step(t, h).unwrap_or_else(|e| panic!("step {k} at t = {t}, blank holder force {} N: {e}", bhf(t)));
        check(k, &fmu);
        k += 1;
    }
    fmu
}

#[test]
fn mortar_takes_the_reports_load_program_from_zero_blank_holder_force() {
    // The report's load program as fmpy feeds it (examples/bending_under_tension_load_program.csv):
    // the blank holder force ramps from 0 at t = 0 to 1507.7 N at 0.05 s, in steps of 1/300 s.
    // The first step applies no load: it holds the initial state (no Newton iteration, no
    // displacement). Then every step converges (before the initial interference was taken off,
    // the first failed: 16 cutbacks) and the blank holder's contact force is the applied one
    // within 0.1 % (issue).
    let fmu = blank_holder_program(&[("contact_discretization", 1.0)], 1.0 / 300.0, 0.055, |t| 1507.7 * (t / 0.05).min(1.0), |k, fmu| {
        if k == 0 {
            assert_eq!(fmu.get(vr(fmu, "newton_iterations")), 0.0);
            assert!(fmu.model().unwrap().state().displacement.iter().all(|d| *d == 0.0));
        }
    });
    let bh = fmu.get(vr(&fmu, "blank_holder_normal_force"));
    assert!((bh - 1507.7).abs() < 1e-3 * 1507.7, "blank holder force {bh}");
}

#[test]
fn mortar_converges_under_the_first_newtons_of_a_press_cushion() {
    // The press line's start (src/press_line/crank_press.rs defaults: 60 strokes/min, crank
    // 25 mm, rod 100 mm, cushion 1500 N reached at 48 mm of ram travel; steps of 1/128 s): the
    // blank holder force grows as the ram's travel, 1.2 N after the first step, 4.7 N after the
    // second. Mortar met such forces with the strip pushed off the wrap's ends by the initial
    // interference, and Newton cycled on the zero-pressure contacts of the flat (the second step
    // failed). Every step converges, and the contact force is the applied one within 0.1 %.
    let (r, l) = (0.025f64, 0.1f64);
    let cushion = |t: f64| {
        let phi = 2.0 * std::f64::consts::PI * t;
        let x = r * (1.0 - phi.cos()) + l - (l * l - (r * phi.sin()).powi(2)).sqrt();
        1500.0 * (x / 0.048).min(1.0)
    };
    let fmu = blank_holder_program(&[("contact_discretization", 1.0)], 1.0 / 128.0, 0.125, cushion, |_, _| {});
    let (bh, applied) = (fmu.get(vr(&fmu, "blank_holder_normal_force")), cushion(fmu.time() - 1.0 / 128.0));
    assert!(applied > 100.0 && (bh - applied).abs() < 1e-3 * applied, "blank holder force {bh} N for {applied} N");
}

/// Runs the first steps of `loaded_with` (blank holder force `bhf`, then the pull) until one
/// fails; returns the failing step's message, after checking that it left the state unchanged.
fn first_failure(params: &[(&str, f64)], bhf: f64) -> String {
    let mut fmu = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    for (name, v) in params {
        fmu.set(vr(&fmu, name), *v).unwrap();
    }
    let (u, f) = (vr(&fmu, "tool_displacement"), vr(&fmu, "blank_holder_force"));
    fmu.initialize(0.0).unwrap();
    for k in 1..=7 {
        fmu.set(f, bhf * (k as f64 / 2.0).min(1.0)).unwrap();
        fmu.set(u, 1e-4 * (k as f64 - 2.0).max(0.0)).unwrap();
        let before = fmu.serialize();
        let t = fmu.time();
        if let Err(e) = fmu.do_step(t, 0.01) {
            assert!(fmu.serialize() == before, "the failed step changed the state");
            return e;
        }
    }
    panic!("every step converged");
}

/// Whether `e` is one increment failing `MAX_CUTBACKS_IN_ROW` (4) times in a row, the BUT's
/// bound that stops a hopeless step.
fn gave_up_after_cutbacks(e: &str) -> bool {
    let limit = <BendingUnderTensionScenario as FmuScenario>::MAX_CUTBACKS_IN_ROW;
    e.contains(&format!("failed {limit} times in a row"))
}

#[test]
fn the_reports_penalty_1e21_is_discarded_after_bounded_work() {
    // The report's 1e21 Pa/m (1e12 N/mm³): the blank holder force still converges, the pull does
    // not. Without any bound the step went on for 10,000 increments (730 s); with a budget of
    // 16 x 25 iterations it stopped after 1812 evaluations (25 s), its failed attempts
    // backtracking 4 times per iteration. Now the pull's first increment fails 4 times in a row
    // (measured: 327 evaluations).
    let e = first_failure(&[("penalty_normal", 1e21)], 1507.7);
    println!("{e}");
    assert!(gave_up_after_cutbacks(&e), "{e}");
}

#[test]
fn a_blank_holder_force_of_1e7_n_is_discarded_after_bounded_work() {
    // 1e7 N on the 1 mm wide strip crushes it: the first increment fails in ever smaller
    // attempts (before the bound, 7 times in a row, then increments of 1/128 converged and
    // failed again until 456 evaluations were spent). Now it fails 4 times in a row (104).
    let e = first_failure(&[], 1e7);
    println!("{e}");
    assert!(gave_up_after_cutbacks(&e), "{e}");
}

/// Every output's value, in value-reference order.
fn all_outputs(fmu: &BendingUnderTensionFmu) -> Vec<u64> {
    use wearsim::cosim::variables::Causality;
    fmu.table().iter().filter(|v| v.causality == Causality::Output).map(|v| fmu.get(v.value_reference).to_bits()).collect()
}

#[test]
fn outputs_are_those_of_the_current_model_after_a_step_a_restored_state_and_a_failed_step() {
    // The outputs are computed once per model change (ScenarioFmu's cache): each call that
    // changes the model must show in them.
    let mut fmu = loaded();
    let u = vr(&fmu, "tool_displacement");
    let before = all_outputs(&fmu);
    assert_eq!(before, all_outputs(&fmu), "two reads of the same model");
    let saved = fmu.serialize();
    fmu.set(u, 8e-4).unwrap();
    fmu.do_step(fmu.time(), 0.01).unwrap();
    let after = all_outputs(&fmu);
    assert_ne!(before, after, "the step moved the outputs");
    // A step that fails leaves the outputs of the committed model.
    fmu.set(u, 0.05).unwrap();
    assert!(fmu.do_step(fmu.time(), 0.01).is_err());
    assert_eq!(after, all_outputs(&fmu));
    fmu.deserialize(&saved).unwrap();
    assert_eq!(before, all_outputs(&fmu), "the restored state's outputs");
    fmu.reset().unwrap();
    let fresh = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    assert_eq!(all_outputs(&fresh), all_outputs(&fmu), "reset: the outputs of a fresh instance");
}

#[test]
fn threads_parameter_changes_no_output_bit_and_refuses_what_is_not_a_thread_count() {
    // The `threads` parameter reaches the solver's kernels (crate::parallel); every output after
    // the load program is the same to the last bit with 1 and 2 threads as with the default
    // (0: all cores). Negative, fractional and absurd counts are refused at set time.
    let default = all_outputs(&loaded());
    for threads in [1.0, 2.0] {
        let fmu = loaded_with(&[("threads", threads)]);
        assert_eq!(fmu.get(vr(&fmu, "threads")), threads);
        assert!(all_outputs(&fmu) == default, "outputs with threads = {threads} differ from the default's");
    }
    let mut fresh = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    let k = vr(&fresh, "threads");
    for bad in [-1.0, 1.5, 1e6, f64::NAN] {
        assert!(fresh.set(k, bad).is_err(), "threads = {bad} was accepted");
    }
}
