//! The Cutting slave (the FMU's safe layer below the C ABI): the sheet's vertical balance and the
//! rig's point symmetry from the FMU's outputs, bad inputs refused with the state unchanged, a
//! serialized state continuing bit for bit in a fresh instance.

use wearsim::cosim::cutting_fmu::{CuttingFmu, RESOURCE_FILE};
use wearsim::cosim::Slave;

mod common;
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
    // The stations are the tools' nodes of the default mesh, so they hold the largest wear.
    assert!(largest > 0.0 && (largest - get(&fmu, "max_wear_depth")).abs() <= 1e-9 * largest, "interpolated at the nodes themselves: to round-off");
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
    // The instance goes on after the refusals.
    step(&mut fmu, 4);
}

#[test]
fn a_serialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    let mut a = started();
    for k in 1..=3 {
        step(&mut a, k);
    }
    let saved = a.serialize();
    let mut b = CuttingFmu::new(&resource(RESOURCE_FILE)).unwrap();
    b.deserialize(&saved).unwrap();
    let names = ["pulling_reaction", "punch_lateral_force", "mu_avg", "max_wear_depth", "wear_depth[80]", "lower_tool_wear_depth[80]", "min_jacobian_ratio"];
    for k in 4..=5 {
        step(&mut a, k);
        step(&mut b, k);
        for n in names {
            assert_eq!(get(&a, n).to_bits(), get(&b, n).to_bits(), "{n} after step {k}");
        }
    }
}
