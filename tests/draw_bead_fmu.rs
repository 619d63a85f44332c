//! The DrawBead slave (the FMU's safe layer below the C ABI): the strip's force balance from the
//! FMU's outputs, bad inputs refused with the state unchanged, a serialized state continuing bit
//! for bit in a fresh instance.

use wearsim::cosim::draw_bead_fmu::DrawBeadFmu;
use wearsim::cosim::Slave;

fn resource() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/draw_bead.json")).unwrap()
}

fn vr(fmu: &DrawBeadFmu, name: &str) -> u32 {
    fmu.table().iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

fn get(fmu: &DrawBeadFmu, name: &str) -> f64 {
    fmu.get(vr(fmu, name))
}

/// Step k of a short program (h = 0.01 s): 0.5 mm of bead in 5 steps, then 0.1 mm of draw per step.
fn step(fmu: &mut DrawBeadFmu, k: usize) {
    let (draw, bead) = (vr(fmu, "tool_displacement"), vr(fmu, "bead_displacement"));
    fmu.set(bead, 1e-4 * (k as f64).min(5.0)).unwrap();
    fmu.set(draw, 1e-4 * (k as f64 - 5.0).max(0.0)).unwrap();
    let t = fmu.time();
    fmu.do_step(t, 0.01).unwrap_or_else(|e| panic!("step {k}: {e}"));
}

fn started() -> DrawBeadFmu {
    let mut fmu = DrawBeadFmu::new(&resource()).unwrap();
    fmu.initialize(0.0).unwrap();
    fmu
}

#[test]
fn outputs_close_the_strips_force_balance_at_every_step() {
    // Static equilibrium of the strip, from the outputs alone: the drawing force against the
    // rollers' x forces, the rollers' and guides' vertical forces summing to zero. The issue
    // asks for 0.1 % of the largest force; Newton stops at 1e-6 of the force scale.
    let mut fmu = started();
    for k in 1..=8 {
        step(&mut fmu, k);
        let f_d = get(&fmu, "pulling_reaction");
        let f_c = get(&fmu, "clamping_force");
        let x = get(&fmu, "left_lower_roller_force_x") + get(&fmu, "upper_roller_force_x") + get(&fmu, "right_lower_roller_force_x");
        let y = get(&fmu, "left_lower_roller_force_y") + f_c + get(&fmu, "right_lower_roller_force_y") + get(&fmu, "entry_guide_force") + get(&fmu, "exit_guide_force");
        let scale = f_d.abs().max(f_c.abs());
        println!("step {k}: F_D {f_d:.4} N, F_C {f_c:.4} N, imbalance x {:.1e}, y {:.1e}", (x - f_d).abs() / scale, y.abs() / scale);
        assert!(f_c > 0.0, "the strip pushes the upper roller up: {f_c}");
        assert!((x - f_d).abs() <= 1e-3 * scale && y.abs() <= 1e-3 * scale, "step {k}: x {x} vs F_D {f_d}, y sum {y}");
    }
    assert!(get(&fmu, "pulling_reaction") > 0.0 && get(&fmu, "max_wear_depth") > 0.0);
}

#[test]
fn bad_inputs_are_refused_and_leave_the_state_unchanged() {
    let mut fmu = started();
    for k in 1..=6 {
        step(&mut fmu, k);
    }
    let (draw, bead) = (vr(&fmu, "tool_displacement"), vr(&fmu, "bead_displacement"));
    // Beyond the 20 mm the strip is long enough for, a negative draw, a bead past the rollers.
    for (input, value, name) in [(draw, 0.03, "tool_displacement"), (draw, -1e-4, "tool_displacement"), (bead, 0.011, "bead_displacement")] {
        let (d0, b0) = (fmu.get(draw), fmu.get(bead));
        fmu.set(input, value).unwrap();
        let before = fmu.serialize();
        let e = fmu.do_step(fmu.time(), 0.01).unwrap_err();
        assert!(e.contains(name), "{e}");
        assert!(fmu.serialize() == before, "the refused step changed the state");
        fmu.set(draw, d0).unwrap();
        fmu.set(bead, b0).unwrap();
    }
    assert!(fmu.set(bead, f64::NAN).is_err());
    // The instance goes on after the refusals.
    step(&mut fmu, 7);
}

#[test]
fn a_serialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    let mut a = started();
    for k in 1..=5 {
        step(&mut a, k);
    }
    let saved = a.serialize();
    let mut b = DrawBeadFmu::new(&resource()).unwrap();
    b.deserialize(&saved).unwrap();
    let names = ["pulling_reaction", "clamping_force", "mu_avg", "max_wear_depth", "wear_depth[50]"];
    for k in 6..=7 {
        step(&mut a, k);
        step(&mut b, k);
        for n in names {
            assert_eq!(get(&a, n).to_bits(), get(&b, n).to_bits(), "{n} after step {k}");
        }
    }
}

#[test]
fn a_state_with_another_number_of_inputs_is_refused_and_changes_nothing() {
    // A state whose envelope and GUID are right but whose input vectors do not match the FMU's
    // inputs (a corrupted or hand-edited state) is refused: indexing by value reference would
    // otherwise panic inside the host.
    use wearsim::cosim::serialization::{read_envelope, write_envelope};
    let mut fmu = started();
    step(&mut fmu, 1);
    let saved = fmu.serialize();
    let guid = fmu.guid();
    let mut json: serde_json::Value = serde_json::from_slice(read_envelope(&guid, &saved).unwrap()).unwrap();
    json["inputs"] = serde_json::json!([0.0]);
    let bad = write_envelope(&guid, &serde_json::to_vec(&json).unwrap());
    let e = fmu.deserialize(&bad).unwrap_err();
    assert!(e.contains("input values"), "{e}");
    assert!(fmu.serialize() == saved, "the refused state changed the instance");
    step(&mut fmu, 2);
}
