//! Process-window outputs of the forming rigs: the workpiece's largest thinning and plastic
//! strain, and the warning when the strip necks.

use wearsim::cosim::bending_under_tension_fmu::{BendingUnderTensionFmu, RESOURCE_FILE};
use wearsim::cosim::scenario_fmu::necking_thinning;
use wearsim::cosim::Slave;

use crate::common;
use common::{resource, vr};

/// The report's program at blank holder force `bhf` [N]: the force in 15 steps of 1/300 s, then
/// 0.1 mm of pull per step up to `pull` [mm]; stops at the first warning. Returns the pull
/// reached, the warning, and (pull, F2, largest thinning, largest plastic strain) per step.
fn run(bhf: f64, pull: f64) -> (Option<String>, Vec<[f64; 4]>) {
    let mut fmu = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    fmu.initialize(0.0).unwrap();
    let (u, f) = (vr(&fmu, "tool_displacement"), vr(&fmu, "blank_holder_force"));
    let h = 1.0 / 300.0;
    let mut rows = Vec::new();
    let steps = 15 + (pull / 0.1).round() as usize;
    for k in 1..=steps {
        fmu.set(f, bhf * (k as f64 / 15.0).min(1.0)).unwrap();
        let d = 1e-4 * k.saturating_sub(15) as f64;
        fmu.set(u, d).unwrap();
        let t = fmu.time();
        fmu.do_step(t, h).unwrap_or_else(|e| panic!("step {k}: {e}"));
        let get = |n: &str| fmu.get(vr(&fmu, n));
        rows.push([1e3 * d, get("pulling_reaction"), get("max_thinning"), get("max_plastic_strain")]);
        if let Some(w) = fmu.take_warning() {
            return (Some(w), rows);
        }
    }
    (None, rows)
}

#[test]
fn a_strip_that_necks_under_a_2000_n_blank_holder_is_warned_about_once() {
    // The case: 2000 N on the blank holder puts so much back tension on the 1 mm strip
    // that it necks (and F2 later falls). Thinning past 1 - exp(-n) = 18.9 % (plane-strain
    // necking, n = 0.21) must be warned about at the step that passes it, with the numbers.
    let limit = necking_thinning(0.21);
    let (warning, rows) = run(2000.0, 6.0);
    let warning = warning.expect("no warning before 6 mm of pull");
    let last = rows.last().unwrap();
    assert!(last[2] > limit && rows[rows.len() - 2][2] <= limit, "warned at thinning {} (step before {})", last[2], rows[rows.len() - 2][2]);
    assert!(warning.contains("necks") && warning.contains(&format!("{:.1} %", 100.0 * last[2])), "{warning}");
    // Measured 2026-12-17: 2.8 mm of pull, F2 353.5 N/mm and still rising, eps_p 0.28.
    println!("necking warned at {:.1} mm: F2 {:.1} N, thinning {:.3}, eps_p {:.3}", last[0], last[1], last[2], last[3]);
    // Thinning and plastic strain grow with the pull; the strip starts unthinned.
    assert!(rows[0][2] < 1e-3 && rows.windows(2).skip(15).all(|w| w[1][2] >= w[0][2] - 1e-9 && w[1][3] >= w[0][3]));
}

#[test]
fn the_necking_warning_reaches_the_master_once_as_fmi2_warning() {
    // Through the instance layer below the C ABI: the step that passes the limit answers
    // fmi2Warning and logs the reason with status Warning; the steps before and after answer
    // fmi2OK (warned once per stroke), and the result of the warned step stands.
    use std::sync::{Arc, Mutex};
    use wearsim::cosim::variables::VarType;
    use wearsim::cosim::{Instance, Status};
    let slave = BendingUnderTensionFmu::new(&resource(RESOURCE_FILE)).unwrap();
    let (u, f) = (vr(&slave, "tool_displacement"), vr(&slave, "blank_holder_force"));
    let log: Arc<Mutex<Vec<(Status, String)>>> = Arc::new(Mutex::new(Vec::new()));
    let sink = log.clone();
    let mut inst = Instance::new("necking", Box::new(slave), Box::new(move |s: Status, _: &str, m: &str| sink.lock().unwrap().push((s, m.to_string()))), false);
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let h = 1.0 / 300.0;
    let mut statuses = Vec::new();
    for k in 1..=55usize {
        assert_eq!(inst.set("fmi2SetReal", VarType::Real, &[f, u], &[2000.0 * (k as f64 / 15.0).min(1.0), 1e-4 * k.saturating_sub(15) as f64]), Status::Ok);
        statuses.push(inst.do_step(inst.last_successful_time(), h));
    }
    let warned: Vec<usize> = statuses.iter().enumerate().filter(|(_, s)| **s == Status::Warning).map(|(k, _)| k).collect();
    assert_eq!(warned.len(), 1, "{statuses:?}");
    assert!(statuses.iter().all(|s| *s == Status::Ok || *s == Status::Warning), "{statuses:?}");
    // The warned step is a committed step: time went on past it.
    assert!((inst.last_successful_time() - 55.0 * h).abs() < 1e-9);
    let log = log.lock().unwrap();
    assert!(log.iter().any(|(s, m)| *s == Status::Warning && m.contains("necks")), "{log:?}");
}
