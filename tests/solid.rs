//! Verification of the solid solver against closed forms (patch test, plane-strain compression,
//! Lamé's thick cylinder), Newton's convergence rate and exact rollback of failed increments.

use nalgebra::Vector2;
use wearsim::fe::{Formulation, Mesh, Spacing};
use wearsim::material::{Hardening, J2Plasticity};
use wearsim::model::{Amplitude, Dirichlet, EdgePressure, Model};
use wearsim::solver::{IncrementalProblem, NewtonSettings, NewtonSolver, SolverError, StepControl, Stepper};

fn fixed_steps(n: usize) -> StepControl {
    let dt = 1.0 / n as f64;
    StepControl { initial_increment: dt, min_increment: dt * 1e-3, max_increment: dt, ..Default::default() }
}

fn run(model: &mut Model, steps: usize, newton: NewtonSettings) -> Vec<wearsim::solver::IncrementRecord> {
    let mut solver = NewtonSolver::new(newton);
    Stepper::new(fixed_steps(steps)).advance(model, &mut solver, 1.0, |_, _| {}).expect("analysis converges")
}

/// Distorted 2x2 patch: the interior node is moved off-centre so no element is a parallelogram.
fn distorted_patch() -> Mesh {
    let mut m = Mesh::rectangle(Vector2::zeros(), 2.0, 2.0, 2, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
    m.nodes[4] = Vector2::new(1.23, 0.81);
    m.nodes[1] = Vector2::new(0.9, 0.0);
    m.nodes[7] = Vector2::new(1.1, 2.0);
    m.check().unwrap();
    m
}

#[test]
fn patch_test_distorted_mesh_reproduces_linear_field_to_machine_precision() {
    // u = c + G·X on every boundary node; the exact solution is homogeneous, so the free interior
    // node must land on the same linear field. Elastic range: |G| ~ 1e-4 << yield strain 8e-4.
    let g = [[2e-4, -1e-4], [0.5e-4, -3e-4]];
    let c = [1e-3, -2e-3];
    let lin = |x: Vector2<f64>, i: usize| c[i] + g[i][0] * x.x + g[i][1] * x.y;
    for form in [Formulation::MixedQ1P0, Formulation::Standard] {
        let mesh = distorted_patch();
        let boundary: Vec<usize> = (0..9).filter(|&n| n != 4).collect();
        let bcs: Vec<Dirichlet> = boundary
            .iter()
            .flat_map(|&n| (0..2).map(move |i| (n, i)))
            .map(|(n, i)| Dirichlet { nodes: vec![n], component: i, value: lin(mesh.nodes[n], i), amplitude: Amplitude::Ramp })
            .collect();
        let mut model = Model::new(mesh.clone(), J2Plasticity::default(), form, bcs, vec![], vec![]).unwrap();
        run(&mut model, 1, NewtonSettings { residual_tolerance: 1e-11, ..Default::default() });
        let u = model.displacement(4);
        let exact = Vector2::new(lin(mesh.nodes[4], 0), lin(mesh.nodes[4], 1));
        assert!((u - exact).norm() <= 1e-12 * exact.norm(), "{form:?}: {u} vs {exact}");
        // Uniform stress at every Gauss point.
        let s0 = model.points()[0][0].cauchy;
        for pts in model.points() {
            for p in pts {
                for k in 0..4 {
                    assert!((p.cauchy[k] - s0[k]).abs() <= 1e-9 * s0[0].abs(), "{form:?}: {:?} vs {s0:?}", p.cauchy);
                }
            }
        }
    }
}

#[test]
fn plane_strain_compression_to_half_height_follows_two_over_root_three_sigma_y() {
    // Frictionless (symmetry) supports, so the state is homogeneous. Reference: axial true stress
    // = (2/√3)·sigma_y(eps_p_bar), eps_p_bar = (2/√3)|ln λ| − q/(3G) (the elastic part of the
    // equivalent deviatoric strain, q = sigma_y), solved by fixed point. Tolerance 0.5 % (issue).
    let (w, h) = (10.0, 10.0);
    let mesh = Mesh::rectangle(Vector2::zeros(), w, h, 2, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
    let mat = J2Plasticity::default();
    let bcs = vec![
        Dirichlet::fixed(mesh.node_set("bottom").unwrap(), 1),
        Dirichlet::fixed(mesh.node_set("left").unwrap(), 0),
        Dirichlet::ramp(mesh.node_set("top").unwrap(), 1, -0.5 * h),
    ];
    let top = mesh.node_set("top").unwrap().to_vec();
    let right = mesh.node_set("right").unwrap()[0];
    let mut model = Model::new(mesh, mat.clone(), Formulation::MixedQ1P0, bcs, vec![], vec![]).unwrap();
    let mut checked = 0;
    let mut solver = NewtonSolver::new(NewtonSettings::default());
    Stepper::new(fixed_steps(25))
        .advance(&mut model, &mut solver, 1.0, |m, rec| {
            let lambda = 1.0 - 0.5 * rec.time;
            let width = m.current_position(right).x;
            let sigma_axial = -m.reaction(&top, 1) / width;
            let g = mat.shear_modulus();
            let mut ep = 2.0 / 3f64.sqrt() * lambda.ln().abs();
            let total = ep;
            for _ in 0..50 {
                ep = total - mat.hardening.evaluate(ep).0 / (3.0 * g);
            }
            if ep > 0.02 {
                let reference = 2.0 / 3f64.sqrt() * mat.hardening.evaluate(ep).0;
                let err = (sigma_axial - reference).abs() / reference;
                if rec.time == 1.0 {
                    println!("compression λ = 0.5: σ = {sigma_axial:.3} MPa, reference {reference:.3} MPa, error {err:.2e}");
                }
                assert!(err < 5e-3, "λ = {lambda}: σ = {sigma_axial}, reference {reference}, error {err}");
                checked += 1;
            }
        })
        .unwrap();
    assert!(checked >= 20);
}

/// Quarter of a thick cylinder, inner radius a, outer b, inner pressure p, plane strain.
fn lame_cylinder(form: Formulation, nu: f64, nr: usize, nt: usize) -> (f64, f64) {
    // Soft material (E = 1000 MPa) so the strains (~1e-3) sit well above the round-off floor of
    // K·ln J at ν = 0.4999, yet far below yield and in the small-strain range.
    let (a, b, p, e) = (1.0, 2.0, 1.0, 1000.0);
    let mesh = Mesh::annular_sector(a, b, 0.0, std::f64::consts::FRAC_PI_2, nr, nt).unwrap();
    // Lamé, plane strain: u(r) = (1+ν) p a² / (E (b²−a²)) · ((1−2ν) r + b²/r).
    let exact = (1.0 + nu) * p * a * a / (e * (b * b - a * a)) * ((1.0 - 2.0 * nu) * a + b * b / a);
    let bcs = vec![Dirichlet::fixed(mesh.node_set("start").unwrap(), 1), Dirichlet::fixed(mesh.node_set("end").unwrap(), 0)];
    let pressure = EdgePressure { edges: mesh.edge_set("inner").unwrap().to_vec(), pressure: p, amplitude: Amplitude::Ramp };
    let inner = mesh.node_set("inner").unwrap()[0];
    let mat = J2Plasticity { young: e, poisson: nu, hardening: Hardening::default() };
    let mut model = Model::new(mesh, mat, form, bcs, vec![], vec![pressure]).unwrap();
    run(&mut model, 1, NewtonSettings::default());
    (model.displacement(inner).x, exact)
}

#[test]
fn lame_cylinder_nearly_incompressible_q1p0_does_not_lock_and_q4_does() {
    // Closed form: Lamé's thick-walled cylinder (Timoshenko & Goodier, Theory of Elasticity,
    // §33), the classic volumetric-locking test of Nagtegaal, Parks & Rice (1974). Coarse 4 x 8
    // mesh, ν = 0.4999, p = 1 MPa (elastic, small strain). Q1/P0 within 2 % (issue); the
    // displacement Q4 is far too stiff.
    let (u_mixed, exact) = lame_cylinder(Formulation::MixedQ1P0, 0.4999, 4, 8);
    let err = (u_mixed - exact).abs() / exact;
    println!("Lamé ν = 0.4999, 4 x 8: Q1/P0 u(a) = {u_mixed:e}, exact {exact:e}, error {err:.4}");
    assert!(err < 0.02, "Q1/P0: u(a) = {u_mixed:e}, exact {exact:e}, error {err}");
    let (u_q4, _) = lame_cylinder(Formulation::Standard, 0.4999, 4, 8);
    println!("Lamé ν = 0.4999, 4 x 8: Q4 u(a) = {u_q4:e} ({:.3} of exact)", u_q4 / exact);
    assert!(u_q4 < 0.5 * exact, "plain Q4 should lock: u(a) = {u_q4:e}, exact {exact:e}");
    // At ν = 0.3 both converge to the closed form.
    let (u3, exact3) = lame_cylinder(Formulation::Standard, 0.3, 8, 16);
    assert!((u3 - exact3).abs() / exact3 < 0.02);
}

fn bending_strip(steps_to_tip: f64) -> Model {
    // Cantilever strip 20 x 2 mm, clamped left, right edge pushed down: plastic bending.
    let mesh = Mesh::rectangle(Vector2::zeros(), 20.0, 2.0, 20, 4, Spacing::Uniform, Spacing::Uniform).unwrap();
    let left = mesh.node_set("left").unwrap().to_vec();
    let right = mesh.node_set("right").unwrap().to_vec();
    let bcs = vec![Dirichlet::fixed(&left, 0), Dirichlet::fixed(&left, 1), Dirichlet::ramp(&right, 1, -steps_to_tip)];
    Model::new(mesh, J2Plasticity::default(), Formulation::MixedQ1P0, bcs, vec![], vec![]).unwrap()
}

#[test]
fn newton_converges_quadratically_in_plastic_bending() {
    // Asymptotic rate: log(r_{k+1}) / log(r_k) >= 1.8 with r the relative residual |r|/force
    // scale (the quantity the tolerance applies to), checked on the last pair still above
    // round-off (r_k² > 1e-13) once r_k < 1e-2.
    let mut model = bending_strip(2.0);
    let records = run(&mut model, 5, NewtonSettings { residual_tolerance: 1e-11, ..Default::default() });
    let plastic = model.points().iter().flatten().filter(|p| p.eps_p > 0.0).count();
    assert!(plastic > 10, "the strip must yield ({plastic} plastic points)");
    let mut checked = 0;
    for rec in &records {
        let r = &rec.newton.relative_residuals;
        let pair = (0..r.len() - 1).rev().find(|&k| r[k] < 1e-2 && r[k] * r[k] > 1e-13);
        if let Some(k) = pair {
            let rate = r[k + 1].ln() / r[k].ln();
            println!("t = {:.1}: relative residuals {:?}, rate {rate:.2}", rec.time, r.iter().map(|v| format!("{v:.1e}")).collect::<Vec<_>>());
            assert!(rate >= 1.8, "increment at t = {}: residuals {r:?}, rate {rate}", rec.time);
            checked += 1;
        }
    }
    assert!(checked >= 3, "too few increments showed an asymptotic pair: {checked}");
}

#[test]
fn failed_increment_leaves_displacements_and_history_bit_for_bit_unchanged() {
    let mut model = bending_strip(2.0);
    run(&mut model, 2, NewtonSettings::default()); // reach t = 1 with plastic history
    let before = model.state().clone();
    // A big further step that one Newton iteration cannot finish.
    let mut x = Vec::new();
    model.begin_increment(3.0, &mut x).unwrap();
    let mut solver = NewtonSolver::new(NewtonSettings { max_iterations: 1, ..Default::default() });
    let result = solver.solve(&mut model, &mut x);
    assert!(matches!(result, Err(SolverError::NotConverged { .. })), "{result:?}");
    let after = model.state();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&before.displacement), bits(&after.displacement));
    assert_eq!(before.time.to_bits(), after.time.to_bits());
    for (a, b) in before.history.iter().zip(&after.history) {
        for (pa, pb) in a.iter().zip(b) {
            assert_eq!(bits(&pa.cp_inv), bits(&pb.cp_inv));
            assert_eq!(pa.eps_p.to_bits(), pb.eps_p.to_bits());
        }
    }
    assert_eq!(*after, before);
}

#[test]
fn cutback_recovers_from_a_step_too_large_and_matches_fine_stepping() {
    // One step of the whole stroke fails and is cut back automatically; the result agrees with
    // 40 fixed increments to the path-dependence of plasticity (0.5 % on the tip reaction).
    let mut coarse = bending_strip(4.0);
    let mut solver = NewtonSolver::new(NewtonSettings { max_iterations: 8, ..Default::default() });
    let control = StepControl { initial_increment: 1.0, max_increment: 1.0, min_increment: 1e-4, ..Default::default() };
    let recs = Stepper::new(control).advance(&mut coarse, &mut solver, 1.0, |_, _| {}).unwrap();
    assert!(recs.iter().any(|r| r.cutbacks > 0), "the full step should have needed a cutback");
    let mut fine = bending_strip(4.0);
    run(&mut fine, 40, NewtonSettings::default());
    let right = coarse.mesh.node_set("right").unwrap().to_vec();
    let (rc, rf) = (coarse.reaction(&right, 1), fine.reaction(&right, 1));
    assert!((rc - rf).abs() / rf.abs() < 5e-3, "{rc} vs {rf}");
}

/// Cook's membrane (corners (0,0), (48,44), (48,60), (0,44); left edge clamped, uniform
/// vertical shear on the right edge), plane strain, ν = 0.4999; tip = the upper right corner.
fn cook_tip(form: Formulation, n: usize) -> f64 {
    let corners = [Vector2::new(0.0, 0.0), Vector2::new(48.0, 44.0), Vector2::new(48.0, 60.0), Vector2::new(0.0, 44.0)];
    let mesh = Mesh::quad_block(corners, n, n, Spacing::Uniform, Spacing::Uniform).unwrap();
    let left = mesh.node_set("left").unwrap().to_vec();
    let right = mesh.node_set("right").unwrap().to_vec();
    let tip = *right.last().unwrap();
    // Total shear 1 N/mm (strains ~1e-3: linear range, yet well above the round-off floor of
    // K·ln J at ν = 0.4999), as consistent nodal forces of a uniform traction.
    let total = 1.0;
    let loads: Vec<wearsim::model::NodalLoad> = right
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let share = if i == 0 || i == right.len() - 1 { 0.5 } else { 1.0 } / (right.len() - 1) as f64;
            wearsim::model::NodalLoad { nodes: vec![*n], component: 1, value: total * share, amplitude: Amplitude::Ramp }
        })
        .collect();
    let mat = J2Plasticity { young: 250.0, poisson: 0.4999, hardening: Hardening::default() };
    let bcs = vec![Dirichlet::fixed(&left, 0), Dirichlet::fixed(&left, 1)];
    let mut model = Model::new(mesh, mat, form, bcs, loads, vec![]).unwrap();
    run(&mut model, 1, NewtonSettings::default());
    model.displacement(tip).y
}

#[test]
fn cooks_membrane_nearly_incompressible_q1p0_converges_on_coarse_mesh_and_q4_locks() {
    // Reference: this code's Q1/P0 at 64 x 64, checked converged (the 32 x 32 value is within
    // 1 % of it; measured 0.5 %). E = 250 MPa, ν = 0.4999, shear 1 N/mm: linear range (the literature's linear
    // Cook membrane with this material and a load of 100 gives about 7.7, i.e. 0.077 here).
    // A 16 x 16 mesh within 2 % (issue; at 8 x 8 Q1/P0 is 4.7 % low, the bending error of
    // bilinear elements, not locking); plain Q4 locks (below 70 % of the reference).
    let reference = cook_tip(Formulation::MixedQ1P0, 64);
    let r32 = cook_tip(Formulation::MixedQ1P0, 32);
    assert!((r32 - reference).abs() / reference < 1e-2, "not converged: {r32} vs {reference}");
    let coarse = cook_tip(Formulation::MixedQ1P0, 16);
    let q4 = cook_tip(Formulation::Standard, 16);
    println!("Cook ν = 0.4999: reference {:.4e}, Q1/P0 16x16 {:.4e} ({:+.2} %), Q4 16x16 {:.4e} ({:.2} of reference)", reference, coarse, 100.0 * (coarse / reference - 1.0), q4, q4 / reference);
    assert!((coarse - reference).abs() / reference < 0.02);
    assert!(q4 < 0.7 * reference);
}

#[test]
fn an_interval_without_load_change_holds_the_state_and_a_pulse_inside_one_is_solved() {
    // Rate independence: where no load or prescribed value changes, the committed state is the
    // solution and the stepper takes it without a Newton iteration. A table that leaves its
    // value and comes back to it inside the interval is a change (its kink is checked).
    let mesh = distorted_patch();
    let pulse = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 0.5], [1.5, 1.0], [2.0, 0.5], [3.0, 0.5], [4.0, 1.0]] };
    let top: Vec<usize> = (0..mesh.nodes.len()).filter(|n| mesh.nodes[*n].y == 2.0).collect();
    let bottom: Vec<usize> = (0..mesh.nodes.len()).filter(|n| mesh.nodes[*n].y == 0.0).collect();
    let bcs = vec![
        Dirichlet::fixed(&bottom, 0),
        Dirichlet::fixed(&bottom, 1),
        Dirichlet { nodes: top, component: 1, value: -2e-4, amplitude: pulse },
    ];
    let mut model = Model::new(mesh, J2Plasticity::default(), Formulation::MixedQ1P0, bcs, vec![], vec![]).unwrap();
    let mut solver = NewtonSolver::new(NewtonSettings::default());
    let mut stepper = Stepper::new(StepControl { initial_increment: 0.25, max_increment: 0.25, min_increment: 1e-3, ..Default::default() });
    stepper.advance(&mut model, &mut solver, 1.0, |_, _| {}).unwrap();
    assert!(model.loads_change(2.0), "the same value at 1 and 2, but the pulse between them");
    let solved = stepper.advance(&mut model, &mut solver, 2.0, |_, _| {}).unwrap();
    assert!(solved.len() == 4 && solved.iter().all(|r| r.newton.iterations > 0), "{solved:?}");
    assert!(!model.loads_change(3.0), "constant on [2, 3]");
    let before = model.state().clone();
    let held = stepper.advance(&mut model, &mut solver, 3.0, |_, _| {}).unwrap();
    assert!(held.len() == 1 && held[0].newton.iterations == 0 && held[0].increment == 1.0, "{held:?}");
    assert_eq!(model.time(), 3.0);
    assert!(model.state().displacement == before.displacement && model.state().history == before.history);
    assert!(model.loads_change(3.5));
}
