//! The Cutting slave (the FMU's safe layer below the C ABI): the sheet's vertical balance and the
//! rig's point symmetry from the FMU's outputs, bad inputs refused with the state unchanged, a
//! serialized state continuing bit for bit in a fresh instance, a second stroke on worn tools.

use wearsim::cosim::cutting_fmu::{CuttingFmu, RESOURCE_FILE};
use wearsim::cosim::Slave;

use crate::common;
use common::{resource, vr};

fn get(fmu: &CuttingFmu, name: &str) -> f64 {
    fmu.get(vr(fmu, name))
}

/// Step k of the report's program (h = 0.01 s, 1 µm of punch travel per step).
fn step(fmu: &mut CuttingFmu, k: usize) {
    let travel = vr(fmu, "tool_displacement");
    fmu.set(travel, 1e-6 * k as f64).unwrap();
    let t = fmu.time();
    fmu.do_step(t, 0.01).unwrap_or_else(|e| panic!("step {k}: {e}"));
}

fn started() -> CuttingFmu {
    let mut fmu = CuttingFmu::new(&resource(RESOURCE_FILE)).unwrap();
    fmu.initialize(0.0).unwrap();
    fmu
}

/// An instance with the hold-down pad (the switch `hold_down_pad` = 1, "pad").
fn started_with_pad() -> CuttingFmu {
    let mut fmu = CuttingFmu::new(&resource(RESOURCE_FILE)).unwrap();
    fmu.set(vr(&fmu, "hold_down_pad"), 1.0).unwrap();
    fmu.initialize(0.0).unwrap();
    fmu
}

fn stations(fmu: &CuttingFmu, name: &str) -> Vec<f64> {
    (1..).map(|i| format!("{name}[{i}]")).take_while(|n| fmu.table().iter().any(|v| v.name == *n)).map(|n| get(fmu, &n)).collect()
}

#[test]
fn the_sheets_vertical_balance_and_the_rigs_point_symmetry_hold_at_every_step() {
    // The symmetry planes carry x forces only, so the punch's force comes out at the die; Newton
    // stops at 1e-6 of the force scale, the issue asks for 0.1 %. The rig (sheet, mesh, tools,
    // supports) maps onto itself under a half turn about the sheet's centre, which swaps the punch
    // and the die: their wear at the same distance from their edges must agree (both are computed
    // in the same floating-point sums over mirrored data, so to round-off; 1e-6 of the largest).
    let mut fmu = started();
    for k in 1..=8 {
        step(&mut fmu, k);
        let f = get(&fmu, "pulling_reaction");
        let die = get(&fmu, "lower_tool_force_y");
        println!("step {k}: punch force {f:.4} N, die {die:.4} N, lateral {:.4} N", get(&fmu, "punch_lateral_force"));
        assert!(f > 0.0, "the sheet pushes the punch up: {f}");
        assert!((f + die).abs() <= 1e-3 * f, "step {k}: punch {f} N against die {die} N");
        assert!((get(&fmu, "punch_lateral_force") + get(&fmu, "lower_tool_force_x")).abs() <= 1e-3 * f, "the half turn maps the punch's lateral force onto the die's");
    }
    let (punch, die) = (stations(&fmu, "wear_depth"), stations(&fmu, "lower_tool_wear_depth"));
    assert_eq!(punch.len(), die.len());
    for (a, b) in stations(&fmu, "wear_station_s").iter().zip(stations(&fmu, "lower_tool_station_s")) {
        assert!((a - b).abs() < 1e-15, "the tools' stations mirror each other: {a} m, {b} m");
    }
    let largest = punch.iter().cloned().fold(0.0, f64::max);
    let both = die.iter().cloned().fold(largest, f64::max);
    println!("largest wear: punch {largest:e} m, die {:e} m, max_wear_depth {:e} m", die.iter().cloned().fold(0.0, f64::max), get(&fmu, "max_wear_depth"));
    // The stations are the tools' nodes of the default mesh, so they hold the largest wear.
    assert!(largest > 0.0 && (both - get(&fmu, "max_wear_depth")).abs() <= 1e-9 * both, "interpolated at the nodes themselves: to round-off");
    for (i, (a, b)) in punch.iter().zip(&die).enumerate() {
        assert!((a - b).abs() <= 1e-6 * largest, "station {}: punch {a:e} m, die {b:e} m", i + 1);
    }
    assert!((get(&fmu, "punch_travel") - 8e-6).abs() < 1e-15);
    assert!(get(&fmu, "min_jacobian_ratio") > 0.9, "8 µm of travel barely distorts the sheet");
}

#[test]
fn bad_inputs_are_refused_and_leave_the_state_unchanged() {
    let mut fmu = started();
    for k in 1..=3 {
        step(&mut fmu, k);
    }
    let travel = vr(&fmu, "tool_displacement");
    // Through the sheet's thickness (the model does not separate it), and upward past the start.
    for value in [5e-4, 1e-3, -1e-6] {
        let t = fmu.time();
        fmu.set(travel, value).unwrap();
        let before = fmu.serialize();
        let e = fmu.do_step(t, 0.01).unwrap_err();
        assert!(e.contains("tool_displacement"), "{e}");
        assert!(fmu.serialize() == before, "the refused step changed the state");
    }
    assert!(fmu.set(travel, f64::NAN).is_err());
    // A pad force without a pad, and (below) a pad that would pull the sheet down.
    let pad = vr(&fmu, "blank_holder_force");
    fmu.set(travel, 4e-6).unwrap();
    for value in [10.0, -1.0] {
        fmu.set(pad, value).unwrap();
        let before = fmu.serialize();
        let e = fmu.do_step(fmu.time(), 0.01).unwrap_err();
        assert!(e.contains("blank_holder_force"), "{e}");
        assert!(fmu.serialize() == before, "the refused step changed the state");
    }
    let mut padded = started_with_pad();
    step(&mut padded, 1);
    padded.set(pad, -1.0).unwrap();
    let before = padded.serialize();
    let e = padded.do_step(padded.time(), 0.01).unwrap_err();
    assert!(e.contains("blank_holder_force"), "{e}");
    assert!(padded.serialize() == before, "the refused step changed the state");
    fmu.set(pad, 0.0).unwrap();
    // The instance goes on after the refusals.
    step(&mut fmu, 4);
}

#[test]
fn the_hold_down_pads_push_comes_out_at_the_punch_at_every_step() {
    // The sheet's free body in y: the punch's force is the die's plus the pad's (the ends carry
    // x forces only); Newton stops at 1e-6 of the force scale, checked at 1e-4 of the punch force.
    // The pad's force is the input, ramped over the step (its free coordinate is in equilibrium).
    let mut fmu = started_with_pad();
    let pad = vr(&fmu, "blank_holder_force");
    // 20 N on the FMU's default width of 1 mm: 20 N/mm, a sixth of the punch force at the end.
    let push = 20.0;
    fmu.set(pad, push).unwrap();
    let mut bare = started_with_pad();
    for k in 1..=4 {
        step(&mut fmu, k);
        step(&mut bare, k);
        let (f, die, held) = (get(&fmu, "pulling_reaction"), get(&fmu, "lower_tool_force_y"), get(&fmu, "hold_down_force"));
        println!("step {k}: punch {f:.4} N, die {die:.4} N, pad {held:.4} N (travel {:.3e} m); without the pad's push: punch {:.4} N", get(&fmu, "hold_down_travel"), get(&bare, "pulling_reaction"));
        assert!((held - push).abs() <= 1e-4 * f, "step {k}: the pad pushes with {held} N, not {push} N");
        assert!((f + die - held).abs() <= 1e-4 * f, "step {k}: punch {f} N, die {die} N, pad {held} N");
        assert!(get(&fmu, "hold_down_travel") > 0.0, "the sheet pushes the pad down");
        assert!(f > get(&bare, "pulling_reaction"), "the punch carries the pad's push too");
    }
    assert!(get(&bare, "hold_down_force").abs() < 1e-6, "an idle pad carries nothing");
}

#[test]
fn a_serialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    let mut a = started_with_pad();
    // The pad pressed from step 2 on: its height is a free coordinate of the state.
    let pad = vr(&a, "blank_holder_force");
    for k in 1..=3 {
        a.set(pad, if k >= 2 { 5.0 } else { 0.0 }).unwrap();
        step(&mut a, k);
    }
    let saved = a.serialize();
    let mut b = CuttingFmu::new(&resource(RESOURCE_FILE)).unwrap();
    b.set(vr(&b, "hold_down_pad"), 1.0).unwrap();
    b.deserialize(&saved).unwrap();
    b.set(pad, 5.0).unwrap();
    let names = ["pulling_reaction", "punch_lateral_force", "mu_avg", "max_wear_depth", "wear_depth[80]", "lower_tool_wear_depth[80]", "min_jacobian_ratio", "hold_down_force", "hold_down_travel"];
    for k in 4..=5 {
        step(&mut a, k);
        step(&mut b, k);
        for n in names {
            assert_eq!(get(&a, n).to_bits(), get(&b, n).to_bits(), "{n} after step {k}");
        }
    }
}

#[test]
fn a_second_stroke_cuts_a_new_sheet_on_the_worn_tools_and_wears_them_as_much_again() {
    // Strokes on the cutting rig with a constant mu (mu_a1 = 0): the new sheet starts flat and
    // stress free at zero travel, the tools keep their wear. Same tools, same sheet: the punch
    // force repeats the first stroke's and every station of both tools wears as much again, to
    // the round-off of the drive times (the second stroke runs later in time; measured 8e-14 of
    // the largest force and wear), within 1e-9 as on the BUT (tests/strokes.rs). What the last
    // finished stroke added is the first stroke's wear exactly.
    let mut fmu = CuttingFmu::new(&resource(RESOURCE_FILE)).unwrap();
    fmu.set(vr(&fmu, "mu_a1"), 0.0).unwrap();
    fmu.initialize(0.0).unwrap();
    let run = |fmu: &mut CuttingFmu| -> Vec<f64> {
        (1..=10).map(|k| {
            step(fmu, k);
            get(fmu, "pulling_reaction")
        }).collect()
    };
    let wear = |fmu: &CuttingFmu| -> Vec<f64> { [stations(fmu, "wear_depth"), stations(fmu, "lower_tool_wear_depth")].concat() };
    let first = run(&mut fmu);
    let worn = wear(&fmu);
    let largest = worn.iter().cloned().fold(0.0, f64::max);
    assert!(largest > 0.0, "the first stroke wore nothing");
    fmu.set(vr(&fmu, "stroke"), 1.0).unwrap();
    let second = run(&mut fmu);
    assert_eq!(get(&fmu, "strokes_done"), 1.0);
    let again = wear(&fmu);
    assert!(worn.iter().zip(&again).all(|(a, b)| b >= a), "wear lost");
    let scale = first.iter().fold(0.0f64, |m, f| m.max(f.abs()));
    let force_off = first.iter().zip(&second).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / scale;
    let wear_off = worn.iter().zip(&again).map(|(a, b)| (b - 2.0 * a).abs()).fold(0.0, f64::max) / largest;
    // What the last finished stroke added at the punch's stations: the first stroke's wear.
    let last: Vec<f64> = stations(&fmu, "wear_depth_last_stroke");
    let punch = stations(&fmu, "wear_depth").len();
    let last_off = last.iter().zip(&worn[..punch]).map(|(l, w)| (l - w).abs()).fold(0.0, f64::max) / largest;
    println!("second stroke against the first: punch force {force_off:.2e} of the largest, station wear {wear_off:.2e} of the largest; last stroke's wear {last_off:.2e}");
    assert!(force_off <= 1e-9, "punch force off the first stroke's by {force_off:e} of the largest");
    assert!(wear_off <= 1e-9, "station wear after two strokes off twice one stroke's by {wear_off:e} of the largest");
    assert!(last_off == 0.0, "wear_depth_last_stroke is not the first stroke's wear: {last_off:e}");
}
