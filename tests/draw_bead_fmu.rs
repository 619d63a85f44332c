//! The DrawBead slave (the FMU's safe layer below the C ABI): the strip's force balance from the
//! FMU's outputs, bad inputs refused with the state unchanged, a serialized state continuing bit
//! for bit in a fresh instance.

use wearsim::cosim::draw_bead_fmu::{DrawBeadFmu, RESOURCE_FILE};
use wearsim::cosim::Slave;

use crate::common;
use common::{resource, vr};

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
    let mut fmu = DrawBeadFmu::new(&resource(RESOURCE_FILE)).unwrap();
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
    let mut b = DrawBeadFmu::new(&resource(RESOURCE_FILE)).unwrap();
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

/// An instance with fixed or free rollers (`roller_mode`) in force control (`bead_control` = 1).
fn started_in_force_control(roller_mode: f64) -> DrawBeadFmu {
    let mut fmu = DrawBeadFmu::new(&resource(RESOURCE_FILE)).unwrap();
    fmu.set(vr(&fmu, "roller_mode"), roller_mode).unwrap();
    fmu.set(vr(&fmu, "bead_control"), 1.0).unwrap();
    fmu.initialize(0.0).unwrap();
    fmu
}

/// Step k of a force-controlled program (h = 0.01 s): the bead force ramps to 10 N (10 N/mm on
/// the default 1 mm width) in 5 steps, then 0.1 mm of draw per step.
fn force_step(fmu: &mut DrawBeadFmu, k: usize) {
    let (draw, force) = (vr(fmu, "tool_displacement"), vr(fmu, "blank_holder_force"));
    fmu.set(force, 2.0 * (k as f64).min(5.0)).unwrap();
    fmu.set(draw, 1e-4 * (k as f64 - 5.0).max(0.0)).unwrap();
    let t = fmu.time();
    fmu.do_step(t, 0.01).unwrap_or_else(|e| panic!("step {k}: {e}"));
}

#[test]
fn force_control_balances_the_bead_force_and_free_rollers_turn_with_the_strip() {
    // Statics of the upper roller: the strip's force on it (clamping_force) equals the
    // blank_holder_force pressing it down, within Newton's 1e-6 of the force scale plus the
    // holding spring's 2e-4 N/mm per mm of travel (1e-4 relative asserted). With free rollers the
    // strip running in +x turns the lower rollers clockwise and the upper one counter-clockwise;
    // rolling, each turns by about draw / R (0.3 mm / 5 mm = 0.06 rad after 3 steps of draw;
    // within 5 %, measured 1.5 %: the strip's surface fibres stretch and shorten as it bends
    // over each roller, and the bead force sets the bend).
    // Fixed rollers do not turn.
    for mode in [0.0, 1.0] {
        let mut fmu = started_in_force_control(mode);
        for k in 1..=8 {
            force_step(&mut fmu, k);
            let (f_c, applied) = (get(&fmu, "clamping_force"), fmu.get(vr(&fmu, "blank_holder_force")));
            assert!((f_c - applied).abs() <= 1e-4 * applied, "mode {mode}, step {k}: F_C {f_c} N against {applied} N");
        }
        let turns = ["left_lower", "upper", "right_lower"].map(|r| get(&fmu, &format!("{r}_roller_rotation")));
        let travel = get(&fmu, "upper_roller_travel");
        println!("roller_mode {mode}: F_D {:.4} N, F_C {:.4} N, bead travel {:.4} mm, turns {turns:?} rad", get(&fmu, "pulling_reaction"), get(&fmu, "clamping_force"), travel * 1e3);
        assert!(travel > 0.0, "the force pushes the roller down: {travel}");
        if mode == 0.0 {
            assert_eq!(turns, [0.0; 3]);
        } else {
            for (turn, sign) in turns.iter().zip([-1.0, 1.0, -1.0]) {
                assert!((turn * sign - 0.06).abs() < 0.05 * 0.06, "turns {turns:?}");
            }
        }
    }
}

#[test]
fn free_rollers_in_force_control_continue_bit_for_bit_and_refuse_bad_values() {
    let mut a = started_in_force_control(1.0);
    for k in 1..=6 {
        force_step(&mut a, k);
    }
    let saved = a.serialize();
    let mut b = DrawBeadFmu::new(&resource(RESOURCE_FILE)).unwrap();
    b.deserialize(&saved).unwrap();
    for k in 7..=8 {
        force_step(&mut a, k);
        force_step(&mut b, k);
        for n in ["pulling_reaction", "clamping_force", "upper_roller_travel", "upper_roller_rotation", "wear_depth[100]"] {
            assert_eq!(get(&a, n).to_bits(), get(&b, n).to_bits(), "{n} after step {k}");
        }
    }
    // A negative bead force is refused with the state unchanged; a switch out of range too.
    let force = vr(&a, "blank_holder_force");
    a.set(force, -1.0).unwrap();
    let before = a.serialize();
    let e = a.do_step(a.time(), 0.01).unwrap_err();
    assert!(e.contains("blank_holder_force"), "{e}");
    assert!(a.serialize() == before);
    let e = DrawBeadFmu::new(&resource(RESOURCE_FILE)).unwrap().set(vr(&a, "roller_mode"), 2.0).unwrap_err();
    assert!(e.contains("roller_mode"), "{e}");
}

#[test]
fn a_second_stroke_starts_a_new_strip_on_the_worn_rollers_and_free_rollers_keep_their_turn() {
    // Strokes on the DBS (mu slope 0): the new strip starts unbent at zero bead and draw, the
    // rollers keep their wear; fixed rollers then see the first stroke's forces again, free
    // ones keep the turn they ended with (their worn nodes stay where they wore).
    let run = |fmu: &mut DrawBeadFmu| -> Vec<f64> {
        (1..=8).map(|k| {
            step(fmu, k);
            get(fmu, "pulling_reaction")
        }).collect()
    };
    let wear = |fmu: &DrawBeadFmu| -> Vec<f64> { (1..=192).map(|i| get(fmu, &format!("wear_depth[{i}]"))).collect() };
    for free in [false, true] {
        let mut fmu = DrawBeadFmu::new(&resource(RESOURCE_FILE)).unwrap();
        fmu.set(vr(&fmu, "roller_mode"), if free { 1.0 } else { 0.0 }).unwrap();
        fmu.set(vr(&fmu, "mu_a1"), 0.0).unwrap();
        fmu.initialize(0.0).unwrap();
        let first = run(&mut fmu);
        let (turn, worn) = (get(&fmu, "upper_roller_rotation"), wear(&fmu));
        // Free rollers roll without slip over these steps, so they do not wear.
        assert!(free || worn.iter().any(|w| *w > 0.0));
        fmu.set(vr(&fmu, "stroke"), 1.0).unwrap();
        let second = run(&mut fmu);
        assert_eq!(get(&fmu, "strokes_done"), 1.0);
        let again = wear(&fmu);
        assert!(worn.iter().zip(&again).all(|(a, b)| b >= a), "wear lost");
        if free {
            // The upper roller went on turning from where it stopped: the second stroke's turn
            // adds to the first's (the strip draws it the same way).
            assert!(turn.abs() > 1e-4 && (get(&fmu, "upper_roller_rotation") / turn - 2.0).abs() < 0.2, "turn {} after {turn}", get(&fmu, "upper_roller_rotation"));
        } else {
            // Same rollers, new strip: the drawing force repeats and each station wears as
            // much again. Not to round-off as in the BUT (1e-9, tests/strokes.rs): measured,
            // F_D differs by up to 9e-4 of its largest value over these first steps, where the
            // strip settles on 256-segment rollers and the stick/slip of its nodes turns on the
            // round-off of the drive times (the stroke runs later in time); the bound is 2e-3, and
            // 2e-2 for the wear (measured 5e-3).
            let scale = first.iter().fold(0.0f64, |m, f| m.max(f.abs()));
            for (k, (a, b)) in first.iter().zip(&second).enumerate() {
                assert!((a - b).abs() <= 2e-3 * scale, "step {}: F_D {b} against the first stroke's {a}", k + 1);
            }
            let largest = worn.iter().cloned().fold(0.0, f64::max);
            let off = worn.iter().zip(&again).map(|(a, b)| (b - 2.0 * a).abs()).fold(0.0, f64::max) / largest;
            println!("wear after two strokes against twice one: {off:.2e} of the largest");
            assert!(off <= 2e-2, "station wear after two strokes off twice one stroke's by {off} of the largest");
        }
    }
}

#[test]
fn force_control_crosses_the_clamping_forces_limit_point_onto_the_displacement_controlled_path() {
    // Pressed in displacement control, the strip's force on the upper roller (F_C) has a local
    // maximum of 40.41 N/mm at 3.75 mm of travel (sampled every 0.01 mm, docs/draw_bead.md): a
    // force above it has no equilibrium next to the path, and force control stopped there
    // (40.46 N/mm). The stepper now follows the path by the roller's travel across it
    // (`Stepper::advance`), so a ramp to 45 N/mm converges, with F_C equal to the force.
    // Reference, an independent run: displacement control to the travel that force control
    // reached gives the same F_C within 1 % (friction makes the two paths differ a little:
    // measured 0.4 to 0.7 % at 55 N/mm).
    let mut fmu = started_in_force_control(0.0);
    let force = vr(&fmu, "blank_holder_force");
    for k in 1..=10 {
        fmu.set(force, 4.5 * k as f64).unwrap();
        let t = fmu.time();
        fmu.do_step(t, 0.01).unwrap_or_else(|e| panic!("step {k}: {e}"));
        let f_c = get(&fmu, "clamping_force");
        assert!((f_c - 4.5 * k as f64).abs() <= 1e-4 * 4.5 * k as f64, "step {k}: F_C {f_c} N");
    }
    let travel = get(&fmu, "upper_roller_travel");
    let mut reference = started();
    let bead = vr(&reference, "bead_displacement");
    for k in 1..=10 {
        reference.set(bead, travel * k as f64 / 10.0).unwrap();
        let t = reference.time();
        reference.do_step(t, 0.01).unwrap_or_else(|e| panic!("reference step {k}: {e}"));
    }
    let f_c = get(&reference, "clamping_force");
    println!("force control: 45 N at {:.4} mm of travel; displacement control there: F_C {f_c:.4} N", travel * 1e3);
    assert!(travel > 3.8e-3, "past the limit point at 3.75 mm: {travel}");
    assert!((f_c - 45.0).abs() <= 0.01 * 45.0, "F_C {f_c} N at the same travel");
}
