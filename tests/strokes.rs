//! Strokes on worn tools (the `stroke` input of the forming rigs), on the BendingUnderTension
//! slave: every stroke a fresh strip, the tools' wear and alpha carried over, and all of it in
//! the FMU state.

use wearsim::contact::{ContactPointState, ContactStatus};
use wearsim::cosim::bending_under_tension_fmu::{BendingUnderTensionFmu, RESOURCE_FILE};
use wearsim::cosim::Slave;

use crate::common;
use common::{resource, vr};

fn get(fmu: &BendingUnderTensionFmu, name: &str) -> f64 {
    fmu.get(vr(fmu, name))
}

fn instance(params: &[(&str, f64)]) -> BendingUnderTensionFmu {
    let mut fmu = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    for (name, v) in params {
        fmu.set(vr(&fmu, name), *v).unwrap();
    }
    fmu.initialize(0.0).unwrap();
    fmu
}

/// One short stroke: the blank holder force in 2 steps, then 1 mm of pull in 10 steps.
const STROKE_STEPS: usize = 12;

fn stroke_step(fmu: &mut BendingUnderTensionFmu, k: usize) {
    let (u, f) = (vr(fmu, "tool_displacement"), vr(fmu, "blank_holder_force"));
    fmu.set(f, 1507.7 * (k as f64 / 2.0).min(1.0)).unwrap();
    fmu.set(u, 1e-4 * (k as f64 - 2.0).max(0.0)).unwrap();
    let t = fmu.time();
    fmu.do_step(t, 0.01).unwrap_or_else(|e| panic!("step {k}: {e}"));
}

/// Runs stroke number `stroke` (raising the input first, except for the first stroke).
fn run_stroke(fmu: &mut BendingUnderTensionFmu, stroke: usize) {
    if stroke > 0 {
        fmu.set(vr(fmu, "stroke"), stroke as f64).unwrap();
    }
    for k in 1..=STROKE_STEPS {
        stroke_step(fmu, k);
    }
}

fn stations(fmu: &BendingUnderTensionFmu, base: &str) -> Vec<f64> {
    let n = fmu.table().iter().filter(|v| v.name.starts_with(&format!("{base}["))).count();
    (1..=n).map(|i| get(fmu, &format!("{base}[{i}]"))).collect()
}

fn die_states(fmu: &BendingUnderTensionFmu) -> Vec<ContactPointState> {
    let m = fmu.model().unwrap();
    let k = m.contacts().iter().position(|p| p.name == "die_on_sheet").unwrap();
    m.contact_states(k).to_vec()
}

#[test]
fn n_strokes_with_a_constant_mu_give_n_times_the_wear_of_one() {
    // mu(alpha) slope 0: every stroke is the same process, so the wear adds up stroke by stroke
    // (issue: within 1e-9 relative; each stroke's Newton iterates differ only by the round-off
    // of the drives' times).
    let mut fmu = instance(&[("mu_a1", 0.0)]);
    run_stroke(&mut fmu, 0);
    let one = stations(&fmu, "wear_depth");
    let one_max = get(&fmu, "max_wear_depth");
    assert!(one_max > 0.0 && one.iter().any(|w| *w > 0.0));
    assert_eq!(get(&fmu, "strokes_done"), 0.0);
    for n in 2..=3 {
        run_stroke(&mut fmu, n - 1);
        assert_eq!(get(&fmu, "strokes_done"), (n - 1) as f64);
        let worn = stations(&fmu, "wear_depth");
        for (i, (w, w1)) in worn.iter().zip(&one).enumerate() {
            assert!((w - n as f64 * w1).abs() <= 1e-9 * n as f64 * one_max, "stroke {n}, station {}: {w} against {n} x {w1}", i + 1);
        }
        let max = get(&fmu, "max_wear_depth");
        assert!((max - n as f64 * one_max).abs() <= 1e-9 * max, "largest wear after {n} strokes {max}, one stroke {one_max}");
        // The last finished stroke added one stroke's wear (it finished when stroke n began).
        let last = stations(&fmu, "wear_depth_last_stroke");
        for (l, w1) in last.iter().zip(&one) {
            assert!((l - w1).abs() <= 1e-9 * one_max, "{l} against {w1}");
        }
    }
}

#[test]
fn the_next_stroke_starts_with_the_alpha_and_mu_the_last_one_left_on_the_die() {
    // The report's slope: mu falls with the frictional work density alpha on each die node.
    let mut fmu = instance(&[]);
    run_stroke(&mut fmu, 0);
    let end_of_first = die_states(&fmu);
    let eps_p_end = fmu.model().unwrap().state().history.iter().flatten().map(|p| p.eps_p).fold(0.0, f64::max);
    assert!(end_of_first.iter().any(|s| s.alpha > 0.0));
    // The first step of the next stroke presses the new strip (half the holder force, no pull).
    fmu.set(vr(&fmu, "stroke"), 1.0).unwrap();
    stroke_step(&mut fmu, 1);
    let law = resource_friction();
    let start_of_second = die_states(&fmu);
    assert_eq!(start_of_second.len(), end_of_first.len());
    for (j, (new, old)) in start_of_second.iter().zip(&end_of_first).enumerate() {
        // Pressing without pull: the die nodes stick (or slip a little where the strip
        // settles), so alpha can only have grown from where the first stroke left it.
        assert!(new.alpha >= old.alpha, "node {j}: alpha {} below the first stroke's {}", new.alpha, old.alpha);
        assert!(new.wear >= old.wear && new.slip >= old.slip && new.work >= old.work, "node {j}: tool history lost");
        // mu at the node is the friction law's at its alpha: the carried history acts.
        let mu = law.mu(new.alpha);
        assert!((new.mu - mu).abs() <= 1e-14, "node {j}: mu {} against the law's {mu}", new.mu);
        if new.status == ContactStatus::Stick {
            assert_eq!(new.alpha, old.alpha, "node {j}: a sticking node's alpha changed");
        }
    }
    // The die worn by the first stroke has a lower mu where it slid most (1 mm of pull at the
    // report's slope of 6.66e-7 per N/mm of alpha: a few 1e-6 below mu0, far above round-off).
    let j = (0..end_of_first.len()).max_by(|&a, &b| end_of_first[a].alpha.total_cmp(&end_of_first[b].alpha)).unwrap();
    assert!(start_of_second[j].mu < law.mu0 - 1e-6, "mu {} at the most worn node, mu0 {}", start_of_second[j].mu, law.mu0);
    // The strip itself is new: the plastic strain of the first stroke's bending is gone.
    let eps_p = |m: &wearsim::model::Model| m.state().history.iter().flatten().map(|p| p.eps_p).fold(0.0, f64::max);
    let (before, after) = (eps_p_end, eps_p(fmu.model().unwrap()));
    assert!(after < 0.1 * before, "largest plastic strain {after} at the start of the second stroke, {before} at the end of the first");
}

/// The friction law of the resource file (its slope), for the checks above.
fn resource_friction() -> wearsim::contact::FrictionLaw {
    let doc: serde_json::Value = serde_json::from_str(&resource(RESOURCE_FILE)).unwrap();
    serde_json::from_value(doc["contact"]["friction"].clone()).unwrap()
}

#[test]
fn strokes_per_simulated_stroke_multiplies_the_wear_and_the_strokes_done() {
    let (mut one, mut ten) = (instance(&[]), instance(&[("strokes_per_simulated_stroke", 10.0)]));
    for fmu in [&mut one, &mut ten] {
        run_stroke(fmu, 0);
        fmu.set(vr(fmu, "stroke"), 1.0).unwrap();
        stroke_step(fmu, 1);
    }
    assert_eq!((get(&one, "strokes_done"), get(&ten, "strokes_done")), (1.0, 10.0));
    // The mechanics is the same (alpha is not multiplied), so the wear is ten times, to round-off.
    let (w1, w10) = (stations(&one, "wear_depth_last_stroke"), stations(&ten, "wear_depth_last_stroke"));
    let largest = w1.iter().cloned().fold(0.0, f64::max);
    assert!(largest > 0.0);
    for (a, b) in w1.iter().zip(&w10) {
        assert!((b - 10.0 * a).abs() <= 1e-12 * largest, "{b} against 10 x {a}");
    }
    // wear_depth = K_over_H x wear_measure, station by station.
    let k = get(&ten, "K_over_H");
    for (d, m) in stations(&ten, "wear_depth").iter().zip(stations(&ten, "wear_measure")) {
        assert!((d - k * m).abs() <= 1e-12 * d.abs().max(1e-30), "{d} against {k} x {m}");
    }
}

#[test]
fn a_state_saved_after_three_strokes_continues_bit_for_bit() {
    // With the worn geometry too: the die's worn node positions are part of the state.
    let params = [("update_tool_geometry", 1.0), ("strokes_per_simulated_stroke", 100.0)];
    let mut a = instance(&params);
    for stroke in 0..3 {
        run_stroke(&mut a, stroke);
    }
    // Saved after three strokes with the next one asked for but not started: the restored
    // instance starts it.
    a.set(vr(&a, "stroke"), 3.0).unwrap();
    let bytes = a.serialize();
    let mut b = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    b.deserialize(&bytes).unwrap();
    assert_eq!(get(&b, "update_tool_geometry"), 1.0);
    for fmu in [&mut a, &mut b] {
        for k in 1..=4 {
            stroke_step(fmu, k);
        }
    }
    assert_eq!(get(&a, "strokes_done"), 300.0);
    assert!(a.serialize() == b.serialize(), "the restored instance went another way");
    for name in ["pulling_reaction", "max_wear_depth", "wear_depth[10]", "wear_depth_last_stroke[10]", "mu_avg"] {
        assert_eq!(get(&a, name).to_bits(), get(&b, name).to_bits(), "{name}");
    }
}

#[test]
fn a_lower_stroke_is_refused_and_a_failed_first_step_keeps_the_finished_workpiece() {
    let mut fmu = instance(&[]);
    run_stroke(&mut fmu, 0);
    run_stroke(&mut fmu, 1);
    let stroke = vr(&fmu, "stroke");
    for bad in [0.0, 1.5, -1.0, f64::NAN] {
        assert!(fmu.set(stroke, bad).is_err(), "stroke {bad} accepted");
    }
    // The next stroke's first step asks for a pull beyond the strip (refused by the rig):
    // nothing changes, the finished strip stays, and the master may retry.
    fmu.set(stroke, 2.0).unwrap();
    fmu.set(vr(&fmu, "tool_displacement"), 1.0).unwrap();
    let before = fmu.serialize();
    let pull = get(&fmu, "pulling_reaction");
    let t = fmu.time();
    assert!(fmu.do_step(t, 0.01).unwrap_err().contains("tool_displacement"));
    assert!(fmu.serialize() == before, "the failed step changed the state");
    assert_eq!(get(&fmu, "pulling_reaction"), pull);
    assert_eq!(get(&fmu, "strokes_done"), 1.0);
    stroke_step(&mut fmu, 1);
    assert_eq!(get(&fmu, "strokes_done"), 2.0);
}

/// Die wear added by each stroke, node by node [mm], and the die's pair index.
fn die_wear(fmu: &BendingUnderTensionFmu) -> Vec<f64> {
    die_states(fmu).iter().map(|s| s.wear).collect()
}

#[test]
fn with_the_geometry_update_the_worn_die_flattens_and_the_peak_wear_per_stroke_falls() {
    // mu(alpha) slope 0, each simulated stroke standing for N = 100: its peak wear, 0.1 µm, is
    // of the order of the strip's elastic approach on the die (p·t/E = 50 MPa · 1 mm / 210 GPa
    // = 0.24 µm) and far above the penalty's penetration. Without the update every stroke
    // wears the same (the first test); with it the die flattens where it wore, the pressure
    // spreads, and the peak wear per stroke falls stroke after stroke (measured: -0.5 % per
    // stroke). The update is explicit in the strokes: with N = 1000 (1 µm a stroke) the peak
    // falls but oscillates, with N = 1e4 (10 µm) it grows (docs/conventions.md).
    const N: f64 = 100.0;
    let mut fmu = instance(&[("mu_a1", 0.0), ("strokes_per_simulated_stroke", N), ("update_tool_geometry", 1.0)]);
    let die_pair = |fmu: &BendingUnderTensionFmu| fmu.model().unwrap().contacts().iter().position(|p| p.name == "die_on_sheet").unwrap();
    let k = die_pair(&fmu);
    let positions = |fmu: &BendingUnderTensionFmu| -> Vec<nalgebra::Vector2<f64>> { let m = fmu.model().unwrap(); m.contacts()[k].slaves.iter().map(|s| m.node_position(s.node)).collect() };
    let virgin = positions(&fmu);
    let mut before = vec![0.0; virgin.len()];
    let mut peaks = Vec::new();
    for stroke in 0..6 {
        run_stroke(&mut fmu, stroke);
        let now = die_wear(&fmu);
        peaks.push(now.iter().zip(&before).map(|(a, b)| a - b).fold(0.0, f64::max));
        before = now;
    }
    for w in peaks.windows(2) {
        assert!(w[1] < w[0], "the peak wear per stroke did not fall: {peaks:?}");
    }
    // The die's nodes sit where the wear of the strokes before the last one put them: moved into
    // the die by that wear (the last stroke's is applied when the next one starts).
    fmu.set(vr(&fmu, "stroke"), 6.0).unwrap();
    stroke_step(&mut fmu, 1);
    let m = fmu.model().unwrap();
    let worn = positions(&fmu);
    for (j, (x, x0)) in worn.iter().zip(&virgin).enumerate() {
        let moved = (x0 - x).norm();
        assert!((moved - before[j]).abs() <= 1e-12, "node {j}: moved {moved} mm, worn {} mm", before[j]);
    }
    // The wear volume against the frictional work: in slip |t_T| = mu·t_N, so per unit width
    // sum measure·A = N · sum work·A / mu, node by node and in total (stick adds to neither).
    let areas: Vec<f64> = m.contacts()[k].slaves.iter().map(|s| s.area).collect();
    let states = m.contact_states(k);
    let measure: f64 = states.iter().zip(&areas).map(|(s, a)| s.wear_measure * a).sum();
    let work: f64 = states.iter().zip(&areas).map(|(s, a)| s.work * a).sum();
    let mu0 = resource_friction().mu0;
    assert!((measure - N * work / mu0).abs() <= 1e-9 * measure, "wear measure {measure} N, frictional work {work} N/mm x N / mu0 = {}", N * work / mu0);
}
