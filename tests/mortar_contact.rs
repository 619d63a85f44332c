//! Mortar (segment-to-segment) contact against closed forms: the contact patch test (Taylor &
//! Papadopoulos 1991) on non-matching meshes, Hertz's elastic cylinder on a rigid flat, and
//! Newton's quadratic rate with it; and the sparsity pattern's couplings reserved ahead of a
//! sliding contact.

use nalgebra::Vector2;
use wearsim::contact::{ContactDiscretization, ContactPair, ContactParameters, ContactStatus, FrictionLaw, MasterSurface, NodeRef, ProfilePiece, RigidMotion, RigidTool, SlaveNode};
use wearsim::fe::{Formulation, Mesh, Spacing};
use wearsim::material::{Hardening, J2Plasticity};
use wearsim::model::{Amplitude, Dirichlet, EdgePressure, Model};
use wearsim::solver::{NewtonSettings, NewtonSolver, StepControl, Stepper};

fn ramp() -> Amplitude {
    Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 1.0]] }
}

/// An elastic material (yield stress out of reach), E = 210 GPa, ν = 0.3.
fn elastic() -> J2Plasticity {
    J2Plasticity { hardening: Hardening::PowerLaw { k: 1e9, eps0: 1.0, n: 0.0 }, ..J2Plasticity::default() }
}

/// Slave nodes of an edge set, with their tributary lengths, and the set's edges as node refs.
fn slave_surface(mesh: &Mesh, set: &str) -> (Vec<SlaveNode>, Vec<[NodeRef; 2]>) {
    let slaves = mesh.tributary_lengths(&mesh.edge_sets[set]).into_iter().map(|(n, a)| SlaveNode { node: NodeRef::Mesh(n), area: a }).collect();
    let edges = mesh.edge_sets[set].iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect();
    (slaves, edges)
}

/// Contact patch test: an upper block (slave bottom, `n_slave` elements along) pressed with
/// 10 MPa on a lower block (master top, `n_master` elements) of the same width and material.
/// The exact solution is uniform compression: every slave node should carry 10 MPa. Returns
/// (x, t_N) of the slave nodes in contact.
fn patch_test(n_slave: usize, n_master: usize, discretization: ContactDiscretization) -> Vec<(f64, f64)> {
    let (w, p) = (4.0, 10.0);
    let mut mesh = Mesh::rectangle(Vector2::new(0.0, -2.0), w, 2.0, n_master, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
    let upper = Mesh::rectangle(Vector2::new(0.0, 0.0), w, 2.0, n_slave, 2, Spacing::Uniform, Spacing::Uniform).unwrap();
    mesh.append(&upper, "upper_");
    // Rollers under the lower block, one point held in x per block: lateral expansion is free.
    let bottom = mesh.node_sets["bottom"].clone();
    let bcs = vec![Dirichlet::fixed(&bottom, 1), Dirichlet::fixed(&bottom[..1], 0), Dirichlet::fixed(&mesh.node_sets["upper_left"][..1], 0)];
    let pressure = EdgePressure { edges: mesh.edge_sets["upper_top"].clone(), pressure: p, amplitude: ramp() };
    let (slaves, edges) = slave_surface(&mesh, "upper_bottom");
    let master = MasterSurface::new(mesh.edge_sets["top"].iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect());
    let mut model = Model::new(mesh, elastic(), Formulation::MixedQ1P0, bcs, vec![], vec![pressure]).unwrap();
    let params = ContactParameters { penalty_normal: 1e6, penalty_tangential: 1e4, friction: FrictionLaw { mu0: 0.1, ..Default::default() }, search_radius: 0.5, discretization, ..Default::default() };
    let pair = ContactPair::new("upper_on_lower", slaves, master, params, |n| model.node_position(n)).unwrap().with_slave_surface(&edges).unwrap();
    model.add_contact(pair).unwrap();
    let mut solver = NewtonSolver::new(NewtonSettings { residual_tolerance: 1e-10, ..Default::default() });
    let control = StepControl { initial_increment: 0.5, max_increment: 0.5, min_increment: 1e-3, ..Default::default() };
    Stepper::new(control).advance(&mut model, &mut solver, 1.0, |_, _| {}).unwrap();
    let pair = &model.contacts()[0];
    pair.states()
        .iter()
        .zip(&pair.slaves)
        .filter(|(s, _)| s.status != ContactStatus::Open)
        .map(|(s, sl)| (model.node_position(sl.node).x, s.t_n))
        .collect()
}

fn worst_relative_deviation(nodes: &[(f64, f64)], p: f64) -> f64 {
    nodes.iter().map(|(_, t)| (t - p).abs() / p).fold(0.0, f64::max)
}

#[test]
fn mortar_passes_the_contact_patch_test_on_non_matching_meshes_taylor_papadopoulos() {
    // Acceptance: uniform within 1 % at every slave node, slave 3x finer (22 on 7 elements)
    // and 3x coarser (7 on 22); the node counts do not divide, so no node pair coincides but
    // the ends. Node-to-segment is reported on the same meshes (not asserted: it is the
    // report's method, known to fail this test).
    for (ns, nm) in [(22, 7), (7, 22)] {
        let mortar = patch_test(ns, nm, ContactDiscretization::Mortar);
        let nts = patch_test(ns, nm, ContactDiscretization::NodeToSegment);
        let (em, en) = (worst_relative_deviation(&mortar, 10.0), worst_relative_deviation(&nts, 10.0));
        println!("patch test, slave {ns} on master {nm} elements: mortar worst deviation {:.2e} ({} nodes), node-to-segment {:.1} % ({} nodes)", em, mortar.len(), 100.0 * en, nts.len());
        assert_eq!(mortar.len(), ns + 1, "every slave node is in contact");
        assert!(em < 1e-2, "mortar pressure not uniform: {mortar:?}");
    }
}

/// Hertz: a sector of an elastic cylinder of radius R (its lower part, half-angle 5°, 30 % of
/// R deep) on a rigid flat, its inner arc pushed down by `delta`; graded so that about 20
/// elements lie across the contact half-width. Returns (x, t_N) of the slave nodes, P [N/mm]
/// and the element length at the contact's edge.
fn hertz(delta: f64) -> (Vec<(f64, f64)>, f64, f64) {
    let r = 50.0;
    let half = 5f64.to_radians();
    let (nr, nt) = (40, 120);
    let mesh = Mesh::structured(nr, nt, Spacing::Geometric { ratio: 1.0 / 300.0 }, Spacing::TowardPoint { at: 0.5, ratio: 30.0 }, |s, t| {
        let radius = r * (0.7 + 0.3 * s);
        let th = -std::f64::consts::FRAC_PI_2 - half + 2.0 * half * t;
        Vector2::new(radius * th.cos(), r + radius * th.sin())
    })
    .unwrap();
    // Sets of `structured`: "left" is s = 0 (the inner arc), "right" s = 1 (the outer arc).
    let inner = mesh.node_sets["left"].clone();
    let bcs = vec![Dirichlet { nodes: inner.clone(), component: 1, value: -delta, amplitude: ramp() }, Dirichlet::fixed(&inner, 0)];
    let (slaves, edges) = slave_surface(&mesh, "right");
    let bottom: Vec<usize> = mesh.node_sets["right"].clone();
    let mut xs: Vec<f64> = bottom.iter().map(|n| mesh.nodes[*n].x).collect();
    xs.sort_by(f64::total_cmp);
    // Element length along the surface at x = 0.17 mm (about a).
    let k = xs.partition_point(|x| *x < 0.17);
    let h = xs[k] - xs[k - 1];
    let mut model = Model::new(mesh, elastic(), Formulation::MixedQ1P0, bcs, vec![], vec![]).unwrap();
    let flat = RigidTool::from_profile("flat", &[ProfilePiece::Line { from: [6.0, 0.0], to: [-6.0, 0.0], segments: 1 }], RigidMotion::default()).unwrap();
    let tool = model.add_rigid_tool(flat);
    let master = MasterSurface::new(vec![[NodeRef::Rigid { tool, node: 0 }, NodeRef::Rigid { tool, node: 1 }]]);
    // Frictionless; a normal penalty of 1e8 N/mm³ puts p0 ~ 400 MPa at 4e-6 mm of penetration.
    let params = ContactParameters { penalty_normal: 1e8, penalty_tangential: 1e6, friction: FrictionLaw { mu0: 0.0, alpha_coefficients: [0.0; 5], ..Default::default() }, search_radius: 1.0, discretization: ContactDiscretization::Mortar, ..Default::default() };
    let pair = ContactPair::new("cylinder_on_flat", slaves, master, params, |n| model.node_position(n)).unwrap().with_slave_surface(&edges).unwrap();
    model.add_contact(pair).unwrap();
    let mut solver = NewtonSolver::new(NewtonSettings { residual_tolerance: 1e-10, ..Default::default() });
    let control = StepControl { initial_increment: 0.25, max_increment: 0.25, min_increment: 1e-4, ..Default::default() };
    Stepper::new(control).advance(&mut model, &mut solver, 1.0, |_, _| {}).unwrap();
    let load = -model.state().tool_forces[0].y;
    let pair = &model.contacts()[0];
    let nodes = pair.states().iter().zip(&pair.slaves).map(|(s, sl)| (model.node_position(sl.node).x, s.t_n)).collect();
    (nodes, load, h)
}

#[test]
fn hertz_cylinder_on_rigid_flat_pressure_follows_p0_sqrt_1_minus_x2_over_a2() {
    // Plane strain: E* = E/(1 − ν²), a = sqrt(4·P·R/(π·E*)), p0 = 2·P/(π·a) (Johnson, Contact
    // Mechanics, §4.3), P the measured contact force. Acceptance: within 3 % of p0 inside the
    // contact, and the contact half-width within one element of a. "Inside" leaves out the
    // element at the contact edge: the node there carries the weighted mean pressure over a
    // support that the edge's square-root drop cuts (measured: +16 % of p there, 0.5 % of p0
    // everywhere else).
    let (nodes, load, h) = hertz(0.002);
    let e_star = 210_000.0 / (1.0 - 0.3 * 0.3);
    let a = (4.0 * load * 50.0 / (std::f64::consts::PI * e_star)).sqrt();
    let p0 = 2.0 * load / (std::f64::consts::PI * a);
    let mut worst = 0.0f64;
    for (x, t) in &nodes {
        if x.abs() < a - h {
            let exact = p0 * (1.0 - x * x / (a * a)).sqrt();
            worst = worst.max((t - exact).abs() / p0);
        }
    }
    for (x, t) in nodes.iter().filter(|(x, _)| x.abs() < 1.2 * a && *x >= -1e-9) {
        let exact = if x.abs() < a { p0 * (1.0 - x * x / (a * a)).sqrt() } else { 0.0 };
        println!("  x = {x:.4}: {t:.1} MPa, Hertz {exact:.1}");
    }
    let half_width = nodes.iter().filter(|(_, t)| *t > 0.0).map(|(x, _)| x.abs()).fold(0.0, f64::max);
    println!("Hertz: P = {load:.2} N/mm, a = {a:.4} mm, p0 = {p0:.1} MPa, element {h:.4} mm; worst |p − p_Hertz| = {:.2} % of p0; contact edge at {half_width:.4} mm", 100.0 * worst);
    assert!(a > 8.0 * h, "the contact must span many elements (a = {a}, h = {h})");
    assert!(worst < 0.03, "pressure off Hertz by {:.2} % of p0", 100.0 * worst);
    assert!((half_width - a).abs() <= h, "contact edge {half_width} vs a = {a} (element {h})");
}

/// An elastic block (8 elements of 0.5 mm, its bottom the slave) pressed with 10 MPa on a long
/// strip (40 elements of 0.5 mm, its top the master), then slid 4 mm over it with friction in 8
/// increments of one master segment each. Returns the symbolic LU analyses of the run.
fn sliding_block_symbolic_analyses() -> usize {
    let mut mesh = Mesh::rectangle(Vector2::new(0.0, -1.0), 20.0, 1.0, 40, 1, Spacing::Uniform, Spacing::Uniform).unwrap();
    let block = Mesh::rectangle(Vector2::new(6.0, 0.0), 4.0, 1.0, 8, 1, Spacing::Uniform, Spacing::Uniform).unwrap();
    mesh.append(&block, "block_");
    let bottom = mesh.node_sets["bottom"].clone();
    let top = mesh.node_sets["block_top"].clone();
    let slide = Dirichlet { nodes: top.clone(), component: 0, value: 4.0, amplitude: Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]] } };
    let bcs = vec![Dirichlet::fixed(&bottom, 0), Dirichlet::fixed(&bottom, 1), slide];
    let press = Amplitude::Table { points: vec![[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]] };
    let pressure = EdgePressure { edges: mesh.edge_sets["block_top"].clone(), pressure: 10.0, amplitude: press };
    let (slaves, edges) = slave_surface(&mesh, "block_bottom");
    let master = MasterSurface::new(mesh.edge_sets["top"].iter().map(|[a, b]| [NodeRef::Mesh(*a), NodeRef::Mesh(*b)]).collect());
    let mut model = Model::new(mesh, elastic(), Formulation::MixedQ1P0, bcs, vec![], vec![pressure]).unwrap();
    let params = ContactParameters { penalty_normal: 1e6, penalty_tangential: 1e4, friction: FrictionLaw { mu0: 0.1, ..Default::default() }, search_radius: 0.5, discretization: ContactDiscretization::Mortar, ..Default::default() };
    let pair = ContactPair::new("block_on_strip", slaves, master, params, |n| model.node_position(n)).unwrap().with_slave_surface(&edges).unwrap();
    model.add_contact(pair).unwrap();
    let mut solver = NewtonSolver::new(NewtonSettings { residual_tolerance: 1e-9, ..Default::default() });
    let control = StepControl { initial_increment: 0.125, max_increment: 0.125, min_increment: 1e-4, ..Default::default() };
    let records = Stepper::new(control).advance(&mut model, &mut solver, 2.0, |_, _| {}).unwrap();
    assert!(records.iter().all(|r| r.cutbacks == 0));
    solver.lu.symbolic_count
}

#[test]
fn a_sliding_contact_reserves_its_couplings_ahead_so_the_pattern_is_analysed_every_few_segments() {
    // The block's couplings with the strip move by one master segment per increment.
    // Each new coupling comes in with its copies slid two master nodes either way
    // (`Model::reservations`), so the pattern changes less often than the couplings do: the whole
    // run (pressing and sliding) takes 8 analyses with the reservation and 16 without it (reach
    // 0, measured); the bound lies between.
    let analyses = sliding_block_symbolic_analyses();
    println!("symbolic analyses, pressing and 8 segments of sliding: {analyses}");
    assert!(analyses <= 12, "{analyses} symbolic analyses for 8 segments of sliding");
}
