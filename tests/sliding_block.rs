//! Report §3.1, the sliding block, against the closed forms of docs/verification.md.

use wearsim::contact::{ContactDiscretization, ContactStatus, FrictionLaw};
use wearsim::scenarios::sliding_block::{self, Pull, SlidingBlockConfig, SlidingBlockOutputs};
use wearsim::solver::IncrementRecord;

fn resource_config() -> SlidingBlockConfig {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/sliding_block.json")).unwrap();
    SlidingBlockConfig::from_json(&text).unwrap()
}

/// The closed-form tests hold for both contact discretizations.
const DISCRETIZATIONS: [ContactDiscretization; 2] = [ContactDiscretization::NodeToSegment, ContactDiscretization::Mortar];

fn run(cfg: &SlidingBlockConfig) -> Vec<(SlidingBlockOutputs, IncrementRecord)> {
    let mut sb = sliding_block::build(cfg).unwrap();
    let mut out = Vec::new();
    sb.run(|_, o, rec| out.push((o, rec.clone()))).expect("the sliding block runs to the end");
    out
}

fn linear_law(mu0: f64, c: f64, omega: f64) -> FrictionLaw {
    FrictionLaw {
        mu0,
        alpha_coefficients: [-c, 0.0, 0.0, 0.0, 0.0],
        omega,
        ..Default::default()
    }
}

/// Mean slip of the interior slave nodes (the block's sliding distance s).
fn interior_mean(o: &SlidingBlockOutputs, f: impl Fn(&wearsim::contact::ContactPointState) -> f64) -> f64 {
    let n = o.nodes.len();
    o.nodes[1..n - 1].iter().map(f).sum::<f64>() / (n - 2) as f64
}

#[test]
fn sliding_block_omega0_pulling_reaction_follows_linear_law() {
    // ω = 0: alpha is the slip, mu(s) = mu0 − c·s exactly, whatever the pressure distribution
    // (docs/verification.md), so the report's top pull is fine. c = 6.66e-4 /mm; tolerance 0.5 % (issue).
    for discretization in DISCRETIZATIONS {
        let mut cfg = resource_config();
        cfg.contact.discretization = discretization;
        cfg.contact.friction = linear_law(0.1, 6.66e-4, 0.0);
        let mut checked = 0;
        for (o, _) in run(&cfg).iter().filter(|(o, _)| o.pull_displacement > 1.0) {
            let s = interior_mean(o, |n| n.slip);
            let expected = (0.1 - 6.66e-4 * s) * cfg.normal_load;
            let err = (o.pulling_reaction - expected).abs() / expected;
            assert!(err < 5e-3, "s = {s}: F = {}, expected {expected}, error {err}", o.pulling_reaction);
            assert!((o.mu_avg * cfg.normal_load - expected).abs() / expected < 5e-3);
            checked += 1;
        }
        assert!(checked >= 5);
    }
}

#[test]
fn sliding_block_omega1_uniform_pressure_follows_backward_euler_exponential() {
    // ω = 1, uniform pressure (every node pulled, no overturning moment): after increments of
    // slip Δs_k, mu = mu0·Π(1 + c·p·Δs_k)^-1 (docs/verification.md, backward Euler of dmu/ds = −c·p·mu).
    // Pulling reaction and mu_avg = mu·200 within 0.5 %, interior wear = (K/H)·p·s within 1 %,
    // penetration <= 1.01·p/eps_N (issue).
    for discretization in DISCRETIZATIONS {
        let mut cfg = resource_config();
        cfg.contact.discretization = discretization;
        cfg.pull = Pull::WholeBlock;
        let c = 6.66e-4;
        cfg.contact.friction = linear_law(0.1, c, 1.0);
        cfg.contact.wear_coefficient = 1e-3;
        let p = cfg.pressure();
        let results = run(&cfg);
        let (mut mu, mut s_prev) = (0.1, 0.0);
        let mut checked = 0;
        for (o, _) in &results {
            let s = interior_mean(o, |n| n.slip);
            mu /= 1.0 + c * p * (s - s_prev);
            s_prev = s;
            if o.pull_displacement > 0.5 {
                let err = (o.pulling_reaction - mu * cfg.normal_load).abs() / (mu * cfg.normal_load);
                assert!(err < 5e-3, "s = {s}: F = {}, mu·200 = {}", o.pulling_reaction, mu * cfg.normal_load);
                assert!((o.mu_avg - mu).abs() / mu < 5e-3, "mu_avg {} vs {mu}", o.mu_avg);
                let n = o.nodes.len();
                for node in &o.nodes[1..n - 1] {
                    let wear = cfg.contact.wear_coefficient * p * node.slip;
                    assert!((node.wear - wear).abs() / wear < 1e-2, "wear {} vs {wear}", node.wear);
                }
                checked += 1;
            }
            assert!(o.max_penetration <= 1.01 * p / cfg.contact.penalty_normal, "penetration {}", o.max_penetration);
        }
        let last = &results.last().unwrap().0;
        println!(
            "{discretization:?}, ω = 1, uniform p: s = {:.3} mm, mu = {:.5} (closed form {mu:.5}), pulling {:.4} N/mm",
            s_prev, last.mu_avg, last.pulling_reaction
        );
        assert!(checked >= 5 && mu < 0.05, "the slope must matter: mu = {mu}");
    }
}

#[test]
fn sliding_block_omega1_top_pull_each_node_follows_its_own_pressure() {
    // With the report's top pull the pressure is trapezoidal (overturning moment), so the law is
    // checked node by node: mu_i,k = mu_i,k-1 / (1 + c·p_i,k·Δs_i,k) with each node's own
    // pressure (docs/verification.md), 0.5 %. The total follows mu(s)·200 only to second order.
    for discretization in DISCRETIZATIONS {
        let mut cfg = resource_config();
        cfg.contact.discretization = discretization;
        let c = 6.66e-4;
        cfg.contact.friction = linear_law(0.1, c, 1.0);
        let results = run(&cfg);
        let n = results[0].0.nodes.len();
        let mut mu = vec![0.1; n];
        let mut slip_prev = vec![0.0; n];
        for (o, _) in &results {
            for i in 0..n {
                let st = &o.nodes[i];
                mu[i] /= 1.0 + c * st.t_n * (st.slip - slip_prev[i]);
                slip_prev[i] = st.slip;
                if st.status == ContactStatus::Slip && o.pull_displacement > 0.5 {
                    assert!((st.mu - mu[i]).abs() / mu[i] < 5e-3, "node {i}: mu {} vs {}", st.mu, mu[i]);
                }
            }
        }
        let last = &results.last().unwrap().0;
        let spread = last.nodes.iter().map(|s| s.t_n).fold(f64::NEG_INFINITY, f64::max) - last.nodes.iter().map(|s| s.t_n).fold(f64::INFINITY, f64::min);
        println!("{discretization:?}, top pull: pressure spread {spread:.2} MPa at the end, mu_avg {:.5}", last.mu_avg);
    }
}

#[test]
fn sliding_block_without_friction_pulls_with_no_force_and_constant_mu_pulls_constant() {
    // mu0 = 0: pulling reaction below 1e-9 of the normal load; c = 0: constant in steady
    // sliding, relative variation below 1e-6 (issue).
    let mut cfg = resource_config();
    cfg.contact.friction = linear_law(0.0, 0.0, 1.0);
    for (o, _) in run(&cfg) {
        assert!(o.pulling_reaction.abs() < 1e-9 * cfg.normal_load, "{}", o.pulling_reaction);
    }
    cfg.contact.friction = linear_law(0.1, 0.0, 1.0);
    let forces: Vec<f64> = run(&cfg).iter().filter(|(o, _)| o.pull_displacement > 1.0).map(|(o, _)| o.pulling_reaction).collect();
    let (lo, hi) = forces.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), f| (a.min(*f), b.max(*f)));
    assert!((hi - lo) / hi < 1e-6, "pulling force varies from {lo} to {hi}");
    assert!((hi - 0.1 * cfg.normal_load).abs() < 5e-3 * 20.0, "{hi}");
}

#[test]
fn sliding_block_default_scenario_increments_converge_within_eight_iterations() {
    // Issue: at most 8 Newton iterations per increment, quadratic terminal rate.
    let cfg = resource_config();
    let results = run(&cfg);
    for (o, rec) in &results {
        assert!(rec.newton.iterations <= 8, "t = {}: {} iterations", rec.time, rec.newton.iterations);
        let r = &rec.newton.relative_residuals;
        if let Some(k) = (1..r.len() - 1).rev().find(|&k| r[k] < 1e-1 && r[k] * r[k] > 1e-13) {
            let rate = r[k + 1].ln() / r[k].ln();
            assert!(rate >= 1.8, "t = {}: residuals {r:?}", rec.time);
        }
        let _ = o;
    }
    let cutbacks: usize = results.iter().map(|(_, r)| r.cutbacks).sum();
    let iterations: usize = results.iter().map(|(_, r)| r.newton.iterations).sum();
    println!("default sliding block: {} increments, {iterations} Newton iterations, {cutbacks} cutbacks", results.len());
    let last = &results.last().unwrap().0;
    assert!((last.pull_displacement - cfg.slide_distance).abs() < 1e-9);
    assert!((last.normal_reaction - cfg.normal_load).abs() < 1e-6 * cfg.normal_load);
}
