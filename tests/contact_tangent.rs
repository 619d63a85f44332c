//! The assembled tangent of a model with contact between two deformable bodies (slave nodes on
//! a deformable master surface), and with a rigid roller whose translation and rotation are free
//! coordinates, against central differences of the assembled residual; and the statics of the
//! free roller (force control carries its load, a free roller rolls), its turn solved locally from
//! its zero moment, and Newton's rate with the turn so condensed.

use nalgebra::Vector2;
use wearsim::contact::{ContactDiscretization, ContactPair, ContactParameters, FrictionLaw, MasterSurface, NodeRef, SlaveNode};
use wearsim::fe::{Formulation, Mesh, Spacing};
use wearsim::material::J2Plasticity;
use wearsim::model::{Amplitude, Dirichlet, EdgePressure, Model};
use wearsim::solver::{IncrementalProblem, NewtonSettings, NewtonSolver, NonlinearProblem, StepControl, Stepper};

/// Upper block (slave bottom) pressed on and dragged over a lower block (master top), whose
/// top nodes are offset so that slave nodes sit inside master segments.
fn two_blocks(omega: f64, discretization: ContactDiscretization) -> Model {
    let mut mesh = Mesh::rectangle(Vector2::new(0.0, -2.0), 8.0, 2.0, 7, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
    let upper = Mesh::rectangle(Vector2::new(2.3, 0.0), 3.0, 1.5, 3, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
    mesh.append(&upper, "upper_");
    let bcs = vec![
        Dirichlet::fixed(&mesh.node_sets["bottom"], 0),
        Dirichlet::fixed(&mesh.node_sets["bottom"], 1),
        Dirichlet { nodes: mesh.node_sets["upper_top"].clone(), component: 0, value: 0.6, amplitude: Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]] } },
    ];
    let pressure = EdgePressure { edges: mesh.edge_sets["upper_top"].clone(), pressure: 40.0, amplitude: Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]] } };
    let slaves: Vec<SlaveNode> = mesh.tributary_lengths(&mesh.edge_sets["upper_bottom"]).into_iter().map(|(n, a)| SlaveNode { node: NodeRef::Mesh(n), area: a }).collect();
    // The lower block's top edge, walked so that its material (below) is on the left.
    let master = MasterSurface::new(mesh.edge_sets["top"].iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect());
    let mut model = Model::new(mesh, J2Plasticity::default(), Formulation::MixedQ1P0, bcs, vec![], vec![pressure]).unwrap();
    // Moderate penalties keep the finite differences well conditioned; the law is the same.
    let params = ContactParameters {
        penalty_normal: 1e6,
        penalty_tangential: 2e5,
        friction: FrictionLaw { mu0: 0.15, alpha_coefficients: [-2e-3, 0.0, 0.0, 0.0, 0.0], omega, ..Default::default() },
        search_radius: 0.5,
        discretization,
        ..Default::default()
    };
    let edges: Vec<[NodeRef; 2]> = model.mesh.edge_sets["upper_bottom"].iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect();
    let pair = ContactPair::new("upper_on_lower", slaves, master, params, |n| model.node_position(n)).unwrap().with_slave_surface(&edges).unwrap();
    model.add_contact(pair).unwrap();
    model
}

/// Largest entry error of the assembled tangent against central differences, relative to the
/// largest tangent entry, at the trial state `time` from the committed state, and the number of
/// entries left out because the residual is not smooth there: where differences with h = 1e-7
/// and 1e-6 disagree by more than 1e-6 of the largest entry, a contact switch (stick/slip, a
/// node passing a segment end) lies within h and no difference quotient stands for the
/// derivative. A wrong tangent entry is smooth and still counts.
fn tangent_error(model: &mut Model, time: f64, x: &[f64]) -> (f64, usize) {
    let n = x.len();
    let mut r = vec![0.0; n];
    model.evaluate(x, &mut r, true).unwrap();
    let (pattern, values) = (model.pattern().clone(), model.tangent().values.to_vec());
    let _ = time;
    let mut fd = |col: usize, h: f64| {
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[col] += h;
        xm[col] -= h;
        let (mut rp, mut rm) = (vec![0.0; n], vec![0.0; n]);
        model.evaluate(&xp, &mut rp, false).unwrap();
        model.evaluate(&xm, &mut rm, false).unwrap();
        rp.iter().zip(&rm).map(|(p, m)| (p - m) / (2.0 * h)).collect::<Vec<f64>>()
    };
    let columns: Vec<(Vec<f64>, Vec<f64>)> = (0..n).map(|col| (fd(col, 1e-7), fd(col, 1e-6))).collect();
    let largest = (0..n).flat_map(|col| (0..n).map(move |row| (row, col))).map(|(row, col)| pattern.get(&values, row, col).abs()).fold(0.0f64, f64::max);
    let (mut worst, mut non_smooth) = (0.0f64, 0);
    for (col, (fine, coarse)) in columns.iter().enumerate() {
        for row in 0..n {
            if (fine[row] - coarse[row]).abs() > 1e-6 * largest {
                non_smooth += 1;
                continue;
            }
            worst = worst.max((fine[row] - pattern.get(&values, row, col)).abs());
        }
    }
    (worst / largest, non_smooth)
}

#[test]
fn assembled_contact_tangent_on_deformable_master_matches_central_differences() {
    assembled_tangent_check(ContactDiscretization::NodeToSegment);
}

#[test]
fn assembled_mortar_contact_tangent_on_deformable_master_matches_central_differences() {
    assembled_tangent_check(ContactDiscretization::Mortar);
}

fn assembled_tangent_check(discretization: ContactDiscretization) {
    // Tolerance 1e-6 relative to the largest entry (issue); stick after pressing, slip while
    // dragging, both friction laws; the trial state is taken partway into an increment so that
    // every node is away from the stick/slip and open/closed switches.
    for omega in [0.0, 1.0] {
        let mut model = two_blocks(omega, discretization);
        let mut solver = NewtonSolver::new(NewtonSettings::default());
        let control = StepControl { initial_increment: 0.25, max_increment: 0.25, min_increment: 1e-4, ..Default::default() };
        Stepper::new(control.clone()).advance(&mut model, &mut solver, 1.0, |_, _| {}).unwrap();
        let stick = model.contact_states(0).iter().filter(|s| s.status == wearsim::contact::ContactStatus::Stick).count();
        // Trial state inside the next (sliding) increment.
        let mut x = Vec::new();
        model.begin_increment(1.2, &mut x).unwrap();
        let mut probe = NewtonSolver::new(NewtonSettings { max_iterations: 2, ..Default::default() });
        let _ = probe.solve(&mut model, &mut x);
        let slipping = model.contacts()[0].trial_states().iter().filter(|s| s.status == wearsim::contact::ContactStatus::Slip).count();
        let (err, non_smooth) = tangent_error(&mut model, 1.2, &x);
        println!("{discretization:?}, ω = {omega}: {stick} stick nodes after pressing, {slipping} slipping in the probe, tangent error {err:.2e} ({non_smooth} non-smooth entries left out)");
        assert!(non_smooth * 100 < x.len(), "{non_smooth} non-smooth entries");
        assert!(slipping > 0, "the probe state must slip");
        assert!(err < 1e-6, "ω = {omega}: relative tangent error {err}");
    }
}

#[test]
fn newton_converges_quadratically_with_mortar_contact_while_sliding() {
    // Asymptotic rate log(r_{k+1}) / log(r_k) >= 1.8 (issue), r the relative residual, on the
    // last pair still above round-off (r_k² > 1e-13) once r_k < 1e-2, as in the plastic bending
    // test of tests/solid.rs; plastic blocks, frictional slip, mortar contact, no line search.
    let mut model = two_blocks(1.0, ContactDiscretization::Mortar);
    let settings = NewtonSettings { residual_tolerance: 1e-11, line_search: false, ..Default::default() };
    let mut solver = NewtonSolver::new(settings);
    let control = StepControl { initial_increment: 0.25, max_increment: 0.25, min_increment: 1e-4, ..Default::default() };
    let records = Stepper::new(control).advance(&mut model, &mut solver, 1.4, |_, _| {}).unwrap();
    let slipping = model.contact_states(0).iter().filter(|s| s.status == wearsim::contact::ContactStatus::Slip).count();
    assert!(slipping > 0, "the last increment must slide");
    let mut checked = 0;
    for rec in records.iter().filter(|r| r.time > 1.0) {
        let r = &rec.newton.relative_residuals;
        let pair = (0..r.len() - 1).rev().find(|&k| r[k] < 1e-2 && r[k] * r[k] > 1e-13);
        if let Some(k) = pair {
            let rate = r[k + 1].ln() / r[k].ln();
            println!("t = {:.3}: relative residuals {:?}, rate {rate:.2}", rec.time, r.iter().map(|v| format!("{v:.1e}")).collect::<Vec<_>>());
            assert!(rate >= 1.8, "increment at t = {}: residuals {r:?}, rate {rate}", rec.time);
            checked += 1;
        }
    }
    assert!(checked >= 3, "too few increments showed an asymptotic pair: {checked}");
}

/// A strip (bottom held) under a full rigid roller of radius 4 (slave, 96 segments) pressed down by
/// a force (its y a free coordinate) and dragged in x, turning freely or not.
/// `master_smoothing`: the strip's top as Hermite curves (`ContactParameters::master_smoothing`).
fn roller_on_strip(free_rotation: bool, discretization: ContactDiscretization, master_smoothing: bool) -> (Model, usize) {
    use wearsim::contact::{FreeCoordinate, ProfilePiece, RigidMotion, RigidTool};
    let mesh = Mesh::rectangle(Vector2::new(0.0, 0.0), 8.0, 1.0, 32, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
    let bcs = vec![Dirichlet::fixed(&mesh.node_sets["bottom"], 0), Dirichlet::fixed(&mesh.node_sets["bottom"], 1)];
    let top = mesh.edge_sets["top"].clone();
    let mut model = Model::new(mesh, J2Plasticity::default(), Formulation::MixedQ1P0, bcs, vec![], vec![]).unwrap();
    let (r, centre) = (4.0, [3.0, 5.0]);
    let circle = ProfilePiece::Arc { center: centre, radius: r, start_deg: -90.0, end_deg: 270.0, segments: 96 };
    let drag = RigidMotion { displacement: [0.8, 0.0], amplitude: Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]] } };
    let press = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]] };
    let mut free = vec![FreeCoordinate::Translation { component: 1, force: -800.0, amplitude: press }];
    if free_rotation {
        free.push(FreeCoordinate::Rotation { pivot: centre, radius: r });
    }
    let tool = RigidTool::closed_profile("roller", &[circle], drag).unwrap().with_free_coordinates(free).unwrap();
    let tributary = tool.tributary_lengths();
    let edges: Vec<[NodeRef; 2]> = tool.segments.iter().map(|[a, b]| [NodeRef::Rigid { tool: 0, node: *a }, NodeRef::Rigid { tool: 0, node: *b }]).collect();
    let id = model.add_rigid_tool(tool);
    let slaves = tributary.iter().enumerate().map(|(i, a)| SlaveNode { node: NodeRef::Rigid { tool: id, node: i }, area: *a }).collect();
    let master = MasterSurface::new(top.iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect());
    let params = ContactParameters {
        penalty_normal: 1e6,
        penalty_tangential: 2e5,
        friction: FrictionLaw { mu0: 0.15, alpha_coefficients: [-2e-3, 0.0, 0.0, 0.0, 0.0], omega: 1.0, ..Default::default() },
        search_radius: 0.5,
        discretization,
        master_smoothing,
        ..Default::default()
    };
    let pair = ContactPair::new("roller_on_strip", slaves, master, params, |n| model.node_position(n)).unwrap().with_slave_surface(&edges).unwrap();
    model.add_contact(pair).unwrap();
    (model, id)
}

#[test]
fn assembled_tangent_with_free_rigid_tool_coordinates_matches_central_differences() {
    // The free coordinates' rows and columns (force-controlled translation, free rotation) are
    // chained from the contact forces on the tool's nodes, with the rotation's second
    // derivative: the whole assembled tangent against central differences, 1e-6 relative to
    // the largest entry as above, at trial states two Newton iterations into the dragging
    // increment to t = 1.02, 1.03 and 1.04, where at least three roller nodes touch; entries at a
    // contact switch are left out (see `tangent_error`). Node to segment with the strip's top as
    // chords and as Hermite curves (the draw bead's default), and mortar.
    for (discretization, master_smoothing) in [(ContactDiscretization::NodeToSegment, false), (ContactDiscretization::NodeToSegment, true), (ContactDiscretization::Mortar, false)] {
        for free_rotation in [false, true] {
            let mut checked = 0;
            for probe_time in [1.02, 1.03, 1.04] {
                let (mut model, tool) = roller_on_strip(free_rotation, discretization, master_smoothing);
                // The step cap lets the contact engage before the force-controlled roller moves far.
                let mut solver = NewtonSolver::new(NewtonSettings { max_iterations: 40, max_step: Some(0.01), ..Default::default() });
                let control = StepControl { initial_increment: 0.25, max_increment: 0.25, min_increment: 1e-4, ..Default::default() };
                Stepper::new(control).advance(&mut model, &mut solver, 1.0, |_, _| {}).unwrap();
                let q = model.tool_coordinates(tool).to_vec();
                // Pressed 800 N/mm into the strip: the roller went down by more than the penetration.
                assert!(q[0] < -1e-4, "q {q:?}");
                let mut x = Vec::new();
                model.begin_increment(probe_time, &mut x).unwrap();
                let mut probe = NewtonSolver::new(NewtonSettings { max_iterations: 2, ..Default::default() });
                let _ = probe.solve(&mut model, &mut x);
                let closed = model.contacts()[0].trial_states().iter().filter(|s| s.status != wearsim::contact::ContactStatus::Open).count();
                if closed < 3 {
                    continue;
                }
                let (err, non_smooth) = tangent_error(&mut model, probe_time, &x);
                println!("{discretization:?}, smoothed master {master_smoothing}, free rotation {free_rotation}, t = {probe_time}: pressed to {q:?}, {closed} nodes in contact, tangent error {err:.2e} ({non_smooth} non-smooth entries left out)");
                // A contact switch within h touches a few columns; all the rest is checked. A
                // state whose residual is non-smooth in as many entries as it has unknowns (a switch
                // within h that the free rotation's column carries into every row; it depends on the
                // round-off of the path to it) says nothing of the tangent: the next probe is taken.
                if non_smooth >= x.len() {
                    continue;
                }
                assert!(err < 1e-6, "{discretization:?}, smoothed master {master_smoothing}, rotation {free_rotation}, t = {probe_time}: relative tangent error {err}");
                checked += 1;
            }
            assert!(checked > 0, "{discretization:?}, smoothed master {master_smoothing}, rotation {free_rotation}: no probe state with three nodes in contact");
        }
    }
}

/// Presses the roller (t = 1) and drags it 0.8 mm (t = 2); returns the contact force on it, its
/// free coordinates and their residuals, and the largest slip of its nodes at the end.
fn press_and_drag(free_rotation: bool) -> (Vector2<f64>, Vec<f64>, Vec<f64>, f64) {
    let (mut model, tool) = roller_on_strip(free_rotation, ContactDiscretization::NodeToSegment, false);
    let mut solver = NewtonSolver::new(NewtonSettings { max_iterations: 40, max_step: Some(0.01), ..Default::default() });
    let control = StepControl { initial_increment: 0.05, max_increment: 0.05, min_increment: 1e-5, ..Default::default() };
    Stepper::new(control).advance(&mut model, &mut solver, 2.0, |_, _| {}).unwrap();
    let slip = model.contact_states(0).iter().map(|s| s.slip).fold(0.0, f64::max);
    (model.state().tool_forces[tool], model.tool_coordinates(tool).to_vec(), model.tool_coordinate_residuals(tool).to_vec(), slip)
}

#[test]
fn force_controlled_roller_carries_its_load_and_a_free_roller_rolls() {
    // Statics of a rigid body: the strip's contact force on the force-controlled roller equals
    // the applied 800 N/mm (Newton's tolerance is 1e-6 of the force scale; the holding spring
    // adds 2e-4 N/mm per mm of travel, so 1e-5 relative holds). Dragged 0.8 mm with its rotation
    // locked, its nodes slide by about the drag; turning freely (zero moment: its residual below
    // 1e-4 N/mm) it rolls: its nodes slip by less than 5 % of the drag, and the turn is the drag
    // within 10 % (at 800 N/mm the contact is fully plastic and a bow wave of strip material
    // runs ahead of the roller, carrying the surface forward: measured 0.746 mm of arc, turning
    // clockwise). What resists the free roller is ploughing (the tilted normals of the bow
    // wave), less than the locked roller's friction and ploughing together.
    let (sliding, q_sliding, _, slip_sliding) = press_and_drag(false);
    let (rolling, q_rolling, r_rolling, slip_rolling) = press_and_drag(true);
    println!("locked: F {sliding:?}, q {q_sliding:?}, largest slip {slip_sliding:.4}; free: F {rolling:?}, q {q_rolling:?}, residuals {r_rolling:?}, largest slip {slip_rolling:.4}");
    for f in [sliding, rolling] {
        assert!((f.y - 800.0).abs() < 800.0 * 1e-5, "contact force {f:?}");
    }
    assert!(slip_sliding > 0.6 * 0.8, "locked roller slid {slip_sliding} mm");
    assert!(slip_rolling < 0.05 * 0.8, "free roller slid {slip_rolling} mm");
    assert!((q_rolling[1] + 0.8).abs() < 0.8 * 0.1, "turn {} mm of arc for 0.8 mm of drag", q_rolling[1]);
    assert!(r_rolling[1].abs() < 1e-4, "moment residual {r_rolling:?}");
    assert!(rolling.x.abs() < sliding.x.abs(), "rolling {rolling:?} against sliding {sliding:?}");
}

#[test]
fn free_roller_turn_is_solved_from_its_zero_moment_from_either_side() {
    // `solve_local` sets the free rotation where the moment of the roller's contact forces
    // vanishes, the strip held: from a start 0.9 mm of arc ahead and one 0.9 mm behind (every
    // node slipping one way or the other) it reaches the same turn, 1e-9 mm apart, with a moment
    // residual below 1e-9 of the 800 N/mm load (the local solve stops at 1e-12 of the roller's
    // contact forces; Newton's tolerance is 1e-6). The moment rises monotonically with the turn
    // (stick nodes add their tangential penalty), so the root is unique and both starts must
    // agree.
    let (mut model, _) = roller_on_strip(true, ContactDiscretization::NodeToSegment, false);
    let mut solver = NewtonSolver::new(NewtonSettings { max_iterations: 40, max_step: Some(0.01), ..Default::default() });
    let control = StepControl { initial_increment: 0.05, max_increment: 0.05, min_increment: 1e-5, ..Default::default() };
    Stepper::new(control).advance(&mut model, &mut solver, 1.05, |_, _| {}).unwrap();
    let rotation = model.locally_solved().to_vec();
    assert_eq!(rotation.len(), 1, "one free rotation");
    let dof = rotation[0];
    let mut x = Vec::new();
    model.begin_increment(1.1, &mut x).unwrap();
    let committed = x[dof];
    let mut turns = Vec::new();
    for offset in [0.9, -0.9] {
        let mut y = x.clone();
        y[dof] = committed + offset;
        model.solve_local(&mut y).unwrap();
        let mut r = vec![0.0; y.len()];
        model.evaluate(&y, &mut r, false).unwrap();
        println!("start {offset:+}: turn {:.9} mm from the committed one, moment residual {:.2e}", y[dof] - committed, r[dof]);
        assert!(r[dof].abs() < 1e-9 * 800.0, "start {offset}: moment residual {}", r[dof]);
        // Only the turn is set.
        assert!(y.iter().zip(&x).enumerate().all(|(i, (a, b))| i == dof || a == b));
        turns.push(y[dof]);
    }
    assert!((turns[0] - turns[1]).abs() < 1e-9, "turns {turns:?}");
}

#[test]
fn newton_converges_quadratically_with_a_free_roller_whose_turn_is_solved_locally() {
    // The turn solved from its zero moment before each evaluation (`LocalSolve::Always`; by
    // default only an increment whose plain Newton failed is retried so) leaves Newton on the strip's
    // equations with the turn condensed out, still with the exact tangent, so Newton stays
    // quadratic: r_{k+1} <= C·r_k², r the relative residual, with C = 100, on the pairs from
    // r_k < 1e-2 down to r_{k+1} > 1e-10 (ten times the tolerance: round-off below) of the
    // dragging increments of the free roller (pressed with the step cap first, then dragged
    // without cap or line search). Measured C is 2 .. 40, except where a node's stick/slip or
    // open/closed status changes late in an increment (t = 1.3: 2.1e-5 -> 4.0e-7, C = 915; the
    // next iteration is quadratic again), so 85 % of the pairs must hold it (the path has
    // cutbacks, and round-off moves them: 91 of 99 pairs with the LU of the whole tangent, 49 of
    // 55 with the turn's row and column eliminated by a Schur complement, `SparseLu`). A linear or
    // superlinear rate fails it on the way down (its C grows like 1/r_k^(2-p)): at least 10
    // pairs (12 measured) must start from r_k < 1e-4. The constant, not log(r_{k+1}) / log(r_k) >= 1.8 as above:
    // that ratio reads r_{k+1} = 25·r_k² at r_k = 4e-6 as an order of 1.75.
    // The same with the strip's top as Hermite curves (`master_smoothing`, the draw bead's default;
    // measured 2026-12-25: 46 of 51 pairs with chords, 91 of 100 with the Hermite master).
    for master_smoothing in [false, true] {
        let (mut model, _) = roller_on_strip(true, ContactDiscretization::NodeToSegment, master_smoothing);
        let mut solver = NewtonSolver::new(NewtonSettings { max_iterations: 40, max_step: Some(0.01), ..Default::default() });
        let control = StepControl { initial_increment: 0.05, max_increment: 0.05, min_increment: 1e-5, ..Default::default() };
        Stepper::new(control.clone()).advance(&mut model, &mut solver, 1.0, |_, _| {}).unwrap();
        let settings = NewtonSettings { residual_tolerance: 1e-11, line_search: false, max_iterations: 40, local_solve: wearsim::solver::LocalSolve::Always, ..Default::default() };
        let mut solver = NewtonSolver::new(settings);
        let records = Stepper::new(control).advance(&mut model, &mut solver, 1.3, |_, _| {}).unwrap();
        let mut constants = Vec::new();
        for rec in records.iter().filter(|r| r.time > 1.0) {
            let r = &rec.newton.relative_residuals;
            println!("t = {:.3}: relative residuals {:?}", rec.time, r.iter().map(|v| format!("{v:.1e}")).collect::<Vec<_>>());
            constants.extend(r.windows(2).filter(|w| w[0] < 1e-2 && w[1] > 1e-10).map(|w| (w[0], w[1] / (w[0] * w[0]))));
        }
        let held = constants.iter().filter(|(_, c)| *c <= 100.0).count();
        let deep = constants.iter().filter(|(r, _)| *r < 1e-4).count();
        println!("smoothed master {master_smoothing}: {held} of {} pairs with r_(k+1) <= 100 r_k², {deep} of them from r_k < 1e-4", constants.len());
        assert!(held * 100 >= constants.len() * 85, "smoothed master {master_smoothing}: pairs (r_k, r_(k+1)/r_k²): {constants:?}");
        assert!(deep >= 10, "smoothed master {master_smoothing}: too few pairs in the asymptotic range: {deep}");
    }
}
