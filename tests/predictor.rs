//! The extrapolating predictor (`Predictor::Extrapolated`): it repeats the last committed
//! increment scaled along the loads, and it changes where Newton starts, never the answer.

use nalgebra::Vector2;
use wearsim::fe::{Formulation, Mesh, Spacing};
use wearsim::material::J2Plasticity;
use wearsim::model::{Amplitude, Dirichlet, Model};
use wearsim::solver::{IncrementalProblem, NewtonSettings, NewtonSolver, Predictor, StepControl, Stepper};

/// Cantilever strip 20 x 2 mm, clamped left, its right edge moved down by `tip`·a(t): it yields
/// at the clamp from about a third of the 2 mm ramp on.
fn bending_strip(tip: f64, amplitude: Amplitude) -> Model {
    let mesh = Mesh::rectangle(Vector2::zeros(), 20.0, 2.0, 20, 4, Spacing::Uniform, Spacing::Uniform).unwrap();
    let left = mesh.node_set("left").unwrap().to_vec();
    let right = mesh.node_set("right").unwrap().to_vec();
    let bcs = vec![Dirichlet::fixed(&left, 0), Dirichlet::fixed(&left, 1), Dirichlet { amplitude, ..Dirichlet::ramp(&right, 1, -tip) }];
    Model::new(mesh, J2Plasticity::default(), Formulation::MixedQ1P0, bcs, vec![], vec![]).unwrap()
}

fn run(model: &mut Model, steps: usize, predictor: Predictor) -> Vec<wearsim::solver::IncrementRecord> {
    let dt = 1.0 / steps as f64;
    let mut solver = NewtonSolver::new(NewtonSettings { residual_tolerance: 1e-10, predictor, ..Default::default() });
    let control = StepControl { initial_increment: dt, min_increment: dt * 1e-3, max_increment: dt, ..Default::default() };
    Stepper::new(control).advance(model, &mut solver, 1.0, |_, _| {}).expect("analysis converges")
}

#[test]
fn extrapolated_predictor_gives_the_committed_predictors_answer_in_fewer_iterations() {
    // The increment's equations do not depend on the initial guess (the return mapping starts
    // from the committed history at every evaluation), so both runs must meet the same
    // solution; Newton stops at 1e-10 of the force scale, hence the 1e-8 mm.
    let (mut a, mut b) = (bending_strip(2.0, Amplitude::Ramp), bending_strip(2.0, Amplitude::Ramp));
    let ra = run(&mut a, 10, Predictor::Committed);
    let rb = run(&mut b, 10, Predictor::Extrapolated);
    let diff = a.state().displacement.iter().zip(&b.state().displacement).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    let its = |r: &[wearsim::solver::IncrementRecord]| r.iter().map(|r| r.newton.iterations).sum::<usize>();
    let plastic = b.points().iter().flatten().filter(|p| p.eps_p > 0.0).count();
    println!("iterations committed {} / extrapolated {}; largest displacement difference {diff:.2e} mm; {plastic} plastic points", its(&ra), its(&rb));
    assert!(plastic > 10, "the strip must yield");
    assert!(diff < 1e-8, "the answers differ by {diff:e} mm");
    // From the second increment on the extrapolated start is one increment closer: its first
    // residual is smaller in every increment (measured: 10 to 100 times), and the run needs
    // fewer iterations in all.
    for (x, y) in ra.iter().zip(&rb).skip(1) {
        assert!(y.newton.residual_norms[0] < 0.5 * x.newton.residual_norms[0], "t = {}: first residual {:e} extrapolated against {:e}", x.time, y.newton.residual_norms[0], x.newton.residual_norms[0]);
    }
    assert!(its(&rb) < its(&ra));
}

/// The guess the extrapolating predictor makes for the increment to `time`, from the state
/// committed after the increments to `times`.
fn guess_after(amplitude: Amplitude, times: &[f64], time: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    guess_of(bending_strip(0.2, amplitude), times, time)
}

#[test]
fn extrapolation_scales_the_last_increment_by_the_load_change_it_repeats() {
    // rho = (change of the prescribed values now) · (the last change) / |last change|²: a
    // ramp on at the same rate repeats it (1), half the step half of it, a hold nothing, and a
    // reversal of the table goes back by it (-1).
    let check = |amplitude: Amplitude, time: f64, rho: f64| {
        let (u0, u1, x) = guess_after(amplitude, &[0.1, 0.2], time);
        let worst = u0.iter().zip(&u1).zip(&x).fold(0.0f64, |m, ((a, b), g)| m.max((g - (b + rho * (b - a))).abs()));
        assert!(worst < 1e-15, "time {time}: guess off u1 + {rho}·(u1 − u0) by {worst:e}");
        assert!(u1.iter().zip(&u0).any(|(b, a)| (b - a).abs() > 1e-3), "the last increment moved the strip");
    };
    check(Amplitude::Ramp, 0.3, 1.0);
    check(Amplitude::Ramp, 0.25, 0.5);
    let back = || Amplitude::Table { points: vec![[0.0, 0.0], [0.2, 0.2], [0.4, 0.0]] };
    check(back(), 0.3, -1.0);
    let hold = Amplitude::Table { points: vec![[0.0, 0.0], [0.2, 0.2], [1.0, 0.2]] };
    check(hold, 0.3, 0.0);
}

#[test]
fn a_restored_state_extrapolates_as_the_state_it_was_taken_from() {
    // The last increment is part of the committed state: a state restored (the FMU's rollback
    // and deserialization) makes the same guess as the model it came from.
    let (_, _, x) = guess_after(Amplitude::Ramp, &[0.1, 0.2], 0.3);
    let mut source = bending_strip(0.2, Amplitude::Ramp);
    run_to(&mut source, &[0.1, 0.2]);
    let text = serde_json::to_string(source.state()).unwrap();
    let mut fresh = bending_strip(0.2, Amplitude::Ramp);
    fresh.restore(serde_json::from_str(&text).unwrap()).unwrap();
    let mut y = Vec::new();
    fresh.begin_increment(0.3, &mut y).unwrap();
    fresh.extrapolate(0.3, &mut y);
    assert_eq!(x, y);
    // A state of the wrong size is refused.
    let mut bad = source.state().clone();
    bad.last_increment.pop();
    assert!(fresh.restore(bad).is_err());
}

/// The cantilever's right edge bent down over t in [0, 0.2], then drawn along x over [0.2, 0.4];
/// the draw marked as a drawing drive (`Model::mark_drawing_drive`) or not.
fn bent_then_drawn_strip(draw_marked: bool) -> Model {
    let mesh = Mesh::rectangle(Vector2::zeros(), 20.0, 2.0, 20, 4, Spacing::Uniform, Spacing::Uniform).unwrap();
    let left = mesh.node_set("left").unwrap().to_vec();
    let right = mesh.node_set("right").unwrap().to_vec();
    let bend = Amplitude::Table { points: vec![[0.0, 0.0], [0.2, 1.0], [0.4, 1.0]] };
    let draw = Amplitude::Table { points: vec![[0.0, 0.0], [0.2, 0.0], [0.4, 1.0]] };
    let bcs = vec![Dirichlet::fixed(&left, 0), Dirichlet::fixed(&left, 1), Dirichlet { amplitude: bend, ..Dirichlet::ramp(&right, 1, -0.2) }, Dirichlet { amplitude: draw, ..Dirichlet::ramp(&right, 0, 0.02) }];
    let mut m = Model::new(mesh, J2Plasticity::default(), Formulation::MixedQ1P0, bcs, vec![], vec![]).unwrap();
    if draw_marked {
        m.mark_drawing_drive(3).unwrap();
    }
    m
}

/// The guess for the increment to `time` after the increments to `times`, and the state before
/// and after the last of them.
fn guess_of(mut m: Model, times: &[f64], time: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (before, last) = times.split_at(times.len() - 1);
    run_to(&mut m, before);
    let previous = m.state().displacement.clone();
    run_to(&mut m, last);
    let mut x = Vec::new();
    m.begin_increment(time, &mut x).unwrap();
    m.extrapolate(time, &mut x);
    (previous, m.state().displacement.clone(), x)
}

#[test]
fn a_drawing_drive_is_not_extrapolated_and_the_bend_before_it_is() {
    // While the strip is bent, marking the draw changes nothing: the guess repeats the last
    // increment (rho = 1). While it is drawn, the unmarked draw is repeated (rho = 1) and the
    // marked one not at all (the guess is the committed state, bit for bit).
    let off = |(u0, u1, x): &(Vec<f64>, Vec<f64>, Vec<f64>), rho: f64| u0.iter().zip(u1).zip(x).fold(0.0f64, |m, ((a, b), g)| m.max((g - (b + rho * (b - a))).abs()));
    for marked in [false, true] {
        let bending = guess_of(bent_then_drawn_strip(marked), &[0.05, 0.1], 0.15);
        assert!(off(&bending, 1.0) < 1e-15, "marked {marked}: the bend's guess is off u1 + (u1 − u0) by {:e}", off(&bending, 1.0));
        assert!(off(&bending, 0.0) > 1e-3, "the bend moved the strip");
    }
    let drawing = guess_of(bent_then_drawn_strip(false), &[0.25, 0.3], 0.35);
    assert!(off(&drawing, 1.0) < 1e-15, "the unmarked draw's guess is off u1 + (u1 − u0) by {:e}", off(&drawing, 1.0));
    assert!(off(&drawing, 0.0) > 1e-4, "the draw moved the strip");
    let marked = guess_of(bent_then_drawn_strip(true), &[0.25, 0.3], 0.35);
    assert_eq!(marked.2, marked.1, "the marked draw is not extrapolated");
    assert!(bent_then_drawn_strip(false).mark_drawing_drive(4).is_err(), "there is no drive 4");
}

fn run_to(m: &mut Model, times: &[f64]) {
    let mut solver = NewtonSolver::new(NewtonSettings { residual_tolerance: 1e-10, ..Default::default() });
    for t in times {
        let mut x = Vec::new();
        m.begin_increment(*t, &mut x).unwrap();
        solver.solve(m, &mut x).unwrap();
        m.commit(&x);
    }
}
