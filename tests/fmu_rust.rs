//! The built SlidingBlock.fmu loaded with the `fmi` crate as importer (run ./build_fmu.sh first;
//! the test command does): stepping, rollback through FMU states, serialization into a fresh
//! instance, two instances in two threads.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;

use crate::common;
use common::{import_vr as vr, start};

struct Refs {
    u: u32,
    f: u32,
    pull: u32,
    mu: u32,
    wear: u32,
}

fn refs(import: &Fmi2Import) -> Refs {
    Refs { u: vr(import, "tool_displacement"), f: vr(import, "blank_holder_force"), pull: vr(import, "pulling_reaction"), mu: vr(import, "mu_avg"), wear: vr(import, "wear_depth[6]") }
}

/// The report's load program: normal force up to 200 N on [0, 1], then a 90 mm pull on [1, 2].
fn inputs_at(t: f64) -> (f64, f64) {
    (0.09 * (t - 1.0).clamp(0.0, 1.0), 200.0 * t.clamp(0.0, 1.0))
}

fn step(inst: &mut InstanceCS, r: &Refs, t: f64, h: f64) -> [f64; 3] {
    let (u, f) = inputs_at(t + h);
    Common::set_real(inst, &[r.u, r.f], &[u, f]).unwrap();
    inst.do_step(t, h, true).expect("doStep");
    let mut out = [0.0; 3];
    Common::get_real(inst, &[r.pull, r.mu, r.wear], &mut out).unwrap();
    out
}

fn run(import: &Fmi2Import, name: &str, steps: usize) -> Vec<[f64; 3]> {
    let r = refs(import);
    let mut inst = start(import, name);
    let h = 2.0 / steps as f64;
    (0..steps).map(|k| step(&mut inst, &r, k as f64 * h, h)).collect()
}

#[test]
fn sliding_block_fmu_steps_and_reproduces_friction_force() {
    let import: Fmi2Import = fmi::import::from_path(common::dist_fmu("SlidingBlock")).unwrap();
    let out = run(&import, "a", 20);
    let last = out.last().unwrap();
    // Steady sliding: F = mu_avg · 200 N (the sum of tractions is the sum of forces for equal
    // tributary lengths up to the end nodes; 0.5 %), mu close to mu0 = 0.1 for the report's tiny slope.
    assert!((last[0] - last[1] * 200.0).abs() / last[0] < 5e-3, "{last:?}");
    assert!((last[1] - 0.1).abs() < 1e-3 && last[2] > 0.0, "{last:?}");
}

#[test]
fn rollback_and_serialization_reproduce_outputs_bit_for_bit() {
    let import: Fmi2Import = fmi::import::from_path(common::dist_fmu("SlidingBlock")).unwrap();
    let r = refs(&import);
    let mut inst = start(&import, "rollback");
    let h = 0.1;
    for k in 0..12 {
        step(&mut inst, &r, k as f64 * h, h);
    }
    let t0 = 1.2;
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let first: Vec<[f64; 3]> = (0..3).map(|k| step(&mut inst, &r, t0 + k as f64 * h, h)).collect();
    inst.set_fmu_state(&saved).ok().expect("set state");
    let again: Vec<[f64; 3]> = (0..3).map(|k| step(&mut inst, &r, t0 + k as f64 * h, h)).collect();
    let bits = |v: &[[f64; 3]]| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&first), bits(&again), "restore then step must repeat the outputs exactly");

    // A fresh instance continues from the deserialized bytes identically.
    let mut fresh = start(&import, "fresh");
    let state = fresh.deserialize_fmu_state(&bytes).unwrap();
    fresh.set_fmu_state(&state).ok().expect("set state");
    let continued: Vec<[f64; 3]> = (0..3).map(|k| step(&mut fresh, &r, t0 + k as f64 * h, h)).collect();
    assert_eq!(bits(&first), bits(&continued));

    // Bytes of another format or FMU are refused.
    let mut bad = bytes.clone();
    bad[1] ^= 0xff;
    assert!(fresh.deserialize_fmu_state(&bad).is_err());
}

#[test]
fn two_instances_in_two_threads_give_identical_results() {
    let path = common::dist_fmu("SlidingBlock");
    let handles: Vec<_> = (0..2)
        .map(|i| {
            let path = path.clone();
            std::thread::spawn(move || {
                let import: Fmi2Import = fmi::import::from_path(path).unwrap();
                run(&import, &format!("thread{i}"), 20)
            })
        })
        .collect();
    let results: Vec<Vec<[f64; 3]>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    let bits = |v: &Vec<[f64; 3]>| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&results[0]), bits(&results[1]));
}

#[test]
fn results_do_not_depend_on_the_communication_step() {
    // docs/verification.md: the same load path in 20 or in 200 doSteps gives the same forces and wear
    // within a fraction of a percent (0.2 % here).
    let import: Fmi2Import = fmi::import::from_path(common::dist_fmu("SlidingBlock")).unwrap();
    let coarse = *run(&import, "coarse", 20).last().unwrap();
    let fine = *run(&import, "fine", 200).last().unwrap();
    for k in 0..3 {
        assert!((coarse[k] - fine[k]).abs() <= 2e-3 * fine[k].abs(), "output {k}: {coarse:?} vs {fine:?}");
    }
}
