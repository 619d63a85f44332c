//! Benchmarks (numbers, never assertions): `cargo run --release --bin bench -- solid`.

use std::time::Instant;

use wearsim::scenarios::strip_bending::{self, StripBending};
use wearsim::solver::{NewtonSettings, NewtonSolver, StepControl, Stepper};

/// Peak resident set size of this process [MiB], from /proc (Linux).
fn peak_memory_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

fn solid() {
    let params = StripBending::default();
    let (mut model, _) = strip_bending::build(&params).expect("model");
    let n_dofs = model.dofs().n_dofs();
    let nnz = model.pattern().nnz();
    let mut solver = NewtonSolver::new(NewtonSettings::default());
    let increments = 20;
    let mut stepper = Stepper::new(StepControl { initial_increment: 1.0 / increments as f64, max_increment: 1.0 / increments as f64, ..Default::default() });
    let t0 = Instant::now();
    let records = stepper.advance(&mut model, &mut solver, 1.0, |_, _| {}).expect("bending converges");
    let wall = t0.elapsed();
    let t = solver.timings;
    let iters = t.iterations.max(1) as f64;
    let plastic = model.points().iter().flatten().filter(|p| p.eps_p > 0.0).count();
    println!("solid: strip {} x {} elements ({} dofs, {} nonzeros), {} increments, {} plastic Gauss points at the end", params.elements_along, params.elements_through, n_dofs, nnz, records.len(), plastic);
    println!("  wall time                 {:8.3} s", wall.as_secs_f64());
    println!("  Newton iterations         {:8}   ({:.2} per increment)", t.iterations, iters / records.len() as f64);
    println!("  residual evaluations      {:8}   (line search included)", t.evaluations);
    println!("  assembly per iteration    {:8.3} ms (residual + tangent, all evaluations / iterations)", t.assembly.as_secs_f64() * 1e3 / iters);
    println!("  factorize+solve per iter. {:8.3} ms (symbolic analyses: {})", t.linear.as_secs_f64() * 1e3 / iters, solver.lu.symbolic_count);
    if let Some(m) = peak_memory_mib() {
        println!("  peak memory (VmHWM)       {m:8.1} MiB");
    }
}

fn sliding() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/sliding_block.json")).expect("resource");
    let config = wearsim::scenarios::sliding_block::SlidingBlockConfig::from_json(&text).expect("config");
    let mut sb = wearsim::scenarios::sliding_block::build(&config).expect("model");
    let t0 = Instant::now();
    let mut iterations = 0;
    let records = sb.run(|_, _, rec| iterations += rec.newton.iterations).expect("sliding block runs");
    let wall = t0.elapsed();
    let cutbacks: usize = records.iter().map(|r| r.cutbacks).sum();
    println!("sliding block (report 3.1, default resources): {} increments, {} Newton iterations in converged increments, {} cutbacks", records.len(), iterations, cutbacks);
    println!("  wall time                 {:8.3} s", wall.as_secs_f64());
}

/// Bending under tension (report 3.2), default penalties and contact: the straight pull (F3) and
/// the pull over the corner (F2), 30 mm in the report's 300 steps, at mesh_refinement 1, 2 and 4
/// with a table of the cost per Newton iteration against dofs; then F2 after 5 mm on the default
/// mesh and with every element size halved. `but-quick` runs only the corner at refinement 1.
fn bending_under_tension(quick: bool) {
    use wearsim::cosim::bending_under_tension_fmu::BendingUnderTensionScenario;
    use wearsim::cosim::scenario_fmu::FmuScenario;
    use wearsim::scenarios::bending_under_tension::{build, BendingUnderTensionConfig, ButGeometry};
    /// One run's cost; `iterations` counts converged increments only, `all_iterations` failed
    /// attempts too (what assembly and solve times are divided by).
    struct Cost {
        label: String,
        dofs: usize,
        wall: f64,
        increments: usize,
        iterations: usize,
        all_iterations: usize,
        assembly: f64,
        linear: f64,
        symbolic: usize,
    }
    let mut costs: Vec<Cost> = Vec::new();
    let report = |label: &str, config: &BendingUnderTensionConfig| -> (Option<f64>, Cost) {
        let mut but = build(config).expect("model");
        let n_dofs = but.model.dofs().n_dofs();
        let mut solver = NewtonSolver::new(config.newton.clone());
        let t0 = Instant::now();
        let mut last = None;
        let result = but.run_with(&mut solver, |_, o, _| last = Some((o.pull_displacement, o.pulling_reaction, o.back_tension)));
        let wall = t0.elapsed();
        let (d, f, t) = last.unwrap_or_default();
        let timings = solver.timings;
        let (mut increments, mut converged_iterations) = (0, 0);
        match &result {
            Ok(records) => {
                converged_iterations = records.iter().map(|r| r.newton.iterations).sum();
                increments = records.len();
                let cutbacks: usize = records.iter().map(|r| r.cutbacks).sum();
                println!("bending under tension, {label} ({n_dofs} dofs): {increments} increments, {converged_iterations} Newton iterations in converged increments ({:.2} per increment), {cutbacks} cutbacks", converged_iterations as f64 / increments as f64);
            }
            Err(e) => println!("bending under tension, {label} ({n_dofs} dofs): stopped: {e}"),
        }
        let all = timings.iterations.max(1) as f64;
        println!("  reached pull {d:.3} mm: pulling force {f:.2} N/mm, back tension {t:.2} N/mm");
        println!("  wall time                 {:8.3} s  ({} iterations in all, failed attempts included)", wall.as_secs_f64(), timings.iterations);
        println!("  assembly                  {:8.3} s  ({:.2} ms per iteration; contact alone {:.3} s)", timings.assembly.as_secs_f64(), timings.assembly.as_secs_f64() * 1e3 / all, but.model.contact_time.as_secs_f64());
        println!("  factorize + solve         {:8.3} s  ({:.2} ms per iteration; symbolic analyses {}, {:.3} s of it)", timings.linear.as_secs_f64(), timings.linear.as_secs_f64() * 1e3 / all, solver.lu.symbolic_count, solver.lu.symbolic_time.as_secs_f64());
        println!("  evaluations               {:8}    ({:.2} per iteration)", timings.evaluations, timings.evaluations as f64 / all);
        print_mortar_counts(&but.model);
        let cost = Cost {
            label: label.to_string(),
            dofs: n_dofs,
            wall: wall.as_secs_f64(),
            increments,
            iterations: converged_iterations,
            all_iterations: timings.iterations,
            assembly: timings.assembly.as_secs_f64(),
            linear: timings.linear.as_secs_f64(),
            symbolic: solver.lu.symbolic_count,
        };
        (result.ok().map(|_| f), cost)
    };
    if !quick {
        costs.push(report("straight (F3)", &BendingUnderTensionConfig { geometry: ButGeometry::Straight, ..Default::default() }).1);
    }
    // The report's run (30 mm in 300 steps) at mesh_refinement 1, 2, 4, the default contact.
    let corner = BendingUnderTensionConfig::default();
    for f in if quick { vec![1] } else { vec![1, 2, 4] } {
        costs.push(report(&format!("corner (F2), mesh_refinement {f}"), &BendingUnderTensionScenario::refine(&corner, f)).1);
    }
    println!("cost per run (assembly and solve per Newton iteration, failed attempts included):");
    println!("  {:<40} {:>6} {:>9} {:>6} {:>7} {:>9} {:>9} {:>8} {:>8} {:>11}", "run", "dofs", "wall [s]", "incs", "its/inc", "asm [ms]", "solve [ms]", "symbolic", "it [ms]", "it/dof [us]");
    for c in &costs {
        let all = c.all_iterations.max(1) as f64;
        let per_it = (c.assembly + c.linear) / all;
        let per_increment = c.iterations as f64 / c.increments.max(1) as f64;
        println!("  {:<40} {:>6} {:>9.2} {:>6} {:>7.2} {:>9.3} {:>9.3} {:>8} {:>8.3} {:>11.3}", c.label, c.dofs, c.wall, c.increments, per_increment, c.assembly * 1e3 / all, c.linear * 1e3 / all, c.symbolic, per_it * 1e3, per_it * 1e6 / c.dofs as f64);
    }
    if quick {
        return;
    }
    let short = BendingUnderTensionConfig { pull_distance: 5.0, pull_steps: 50, ..Default::default() };
    let halved = BendingUnderTensionConfig {
        sheet_layers: 2 * short.sheet_layers,
        corner_elements: 2 * short.corner_elements,
        coarse_element_length: short.coarse_element_length / 2.0,
        blank_holder_elements_x: 2 * short.blank_holder_elements_x,
        blank_holder_elements_y: 2 * short.blank_holder_elements_y,
        ..short.clone()
    };
    let f1 = report("corner, 5 mm, default mesh", &short).0;
    let f2 = report("corner, 5 mm, every element size halved", &halved).0;
    if let (Some(a), Some(b)) = (f1, f2) {
        println!("  F2 change on halving the element sizes: {:+.2} %", 100.0 * (b - a) / a);
    }
}

/// Each mortar pair's segments per evaluation: those integrated in plain numbers (candidates),
/// and those differentiated.
fn print_mortar_counts(model: &wearsim::model::Model) {
    for pair in model.contacts() {
        let c = pair.mortar_counts();
        if c.evaluations > 0 {
            let per = |v: usize| v as f64 / c.evaluations as f64;
            println!("  mortar {}: {} evaluations; per evaluation {:.0} candidate segment pairs, {:.1} differentiated with Hessians, {:.1} gradients only", pair.name, c.evaluations, per(c.candidates), per(c.hessians), per(c.gradients));
        }
    }
}

/// `but-mesh [nts|mortar] [chords] [noframe] [penalty=X] [layers=N] [corner=N] [die=N] [chorddie] [bh=NX] [pressure] [cap=MM] [pull=MM] [predictor=committed|extrapolated] [threads=N] [1,2,4]`: the report's BUT run (30 mm in 300 steps) at each mesh
/// refinement; F2, the die wear profile's peak, place, total and roughness, the L1 distance
/// between refinements, the cost. Writes docs/figures/but_die_wear_<contact>_r<refinement>.csv
/// and the plots of every refinement on file, but_die_wear_<contact>{,_corner}.png.
fn but_mesh(args: &[String]) {
    use wearsim::contact::ContactDiscretization;
    use wearsim::cosim::bending_under_tension_fmu::BendingUnderTensionScenario;
    use wearsim::cosim::scenario_fmu::FmuScenario;
    use wearsim::scenarios::bending_under_tension::{build, BendingUnderTensionConfig};
    use wearsim::scenarios::wear_profile::WearProfile;
    let mut discretization = ContactDiscretization::Mortar;
    let mut factors = vec![1usize, 2, 4];
    let mut chords = false;
    let mut noframe = false;
    let mut penalty: Option<f64> = None;
    let mut layers: Option<usize> = None;
    let mut bh: Option<usize> = None;
    let mut predictor = None;
    let mut die_ratio: Option<usize> = None;
    let mut corner: Option<usize> = None;
    let mut pressure = false;
    let mut chord_die = false;
    let mut pull: Option<f64> = None;
    let mut cap: Option<f64> = None;
    let mut threads: Option<usize> = None;
    for a in args {
        if let Some(v) = keyed(a, "cap", "largest Newton step, mm; 0: none") {
            cap = Some(v);
        } else if let Some(v) = keyed(a, "threads", "kernel threads, 0: all cores") {
            threads = Some(v);
        } else if let Some(v) = keyed(a, "pull", "mm") {
            pull = Some(v);
        } else if let Some(v) = keyed(a, "penalty", "N/mm³") {
            penalty = Some(v);
        } else if let Some(v) = keyed(a, "layers", "sheet element layers at refinement 1") {
            layers = Some(v);
        } else if let Some(v) = keyed(a, "corner", "sheet elements along the corner at refinement 1") {
            corner = Some(v);
        } else if let Some(v) = keyed(a, "die", "die segments per sheet element on the corner") {
            die_ratio = Some(v);
        } else if let Some(v) = keyed(a, "bh", "blank holder elements along x at refinement 1") {
            bh = Some(v);
        } else if let Some(v) = predictor_arg(a) {
            predictor = Some(v);
        } else {
            match a.as_str() {
                "nts" => discretization = ContactDiscretization::NodeToSegment,
                "mortar" => discretization = ContactDiscretization::Mortar,
                // Mortar with the sheet's die side as chords (no Hermite smoothing).
                "chords" => chords = true,
                // Newton's steps of the strip linear, not along the die's profile (with cap=0.01:
                // the method before the frame).
                "noframe" => noframe = true,
                // Print the die's contact pressure over the corner at the end.
                "pressure" => pressure = true,
                // The die's segments as chords (mortar), not Hermite curves with the exact normals.
                "chorddie" => chord_die = true,
                list => factors = list.split(',').filter_map(|f| f.parse().ok()).collect(),
            }
        }
    }
    let name = match (discretization, chords) {
        (ContactDiscretization::NodeToSegment, _) => "nts",
        (ContactDiscretization::Mortar, false) => "mortar",
        (ContactDiscretization::Mortar, true) => "mortar_chords",
    };
    let mut base = BendingUnderTensionConfig::default();
    base.contact.discretization = discretization;
    base.die_master_smoothing = !chords;
    base.sliding_frame = !noframe;
    base.die_exact_surface = !chord_die;
    // The answers do not depend on the threads (crate::parallel): the same files.
    if let Some(n) = threads {
        base.newton.threads = n;
    }
    let name = if chord_die { format!("{name}_chorddie") } else { name.to_string() };
    let name = if noframe { format!("{name}_noframe") } else { name.to_string() };
    let name = match predictor {
        Some(p) => {
            base.newton.predictor = p;
            format!("{name}_{p:?}").to_lowercase()
        }
        None => name,
    };
    // Another normal penalty, the tangential one in the default ratio; its own files.
    let name = match penalty {
        Some(p) => {
            base.contact.penalty_tangential *= p / base.contact.penalty_normal;
            base.contact.penalty_normal = p;
            format!("{name}_penalty{p:e}")
        }
        None => name,
    };
    // Other element counts (layers through the sheet, elements along the corner, die segments per
    // corner element, blank holder elements along x; refinements multiply the element counts),
    // each with its own files.
    let mut name = name;
    for (value, suffix, field) in [(layers, "layers", &mut base.sheet_layers), (corner, "corner", &mut base.corner_elements), (die_ratio, "die", &mut base.die_segments_per_corner_element), (bh, "bh", &mut base.blank_holder_elements_x)] {
        if let Some(n) = value {
            *field = n;
            name = format!("{name}_{suffix}{n}");
        }
    }
    // Another cap on Newton's steps; its own files.
    let name = match cap {
        Some(c) => {
            base.newton.max_step = Some(c).filter(|c| *c > 0.0);
            format!("{name}_cap{c}")
        }
        None => name,
    };
    // A shorter pull in the report's 0.1 mm steps (for profiles); its own files.
    let name = match pull {
        Some(d) => {
            base.pull_steps = (d / base.pull_distance * base.pull_steps as f64).round().max(1.0) as usize;
            base.pull_distance = d;
            format!("{name}_pull{d}")
        }
        None => name,
    };
    let mut profiles: Vec<(usize, f64, WearProfile)> = Vec::new();
    for f in &factors {
        let config = BendingUnderTensionScenario::refine(&base, *f);
        let mut but = build(&config).expect("model");
        let n_dofs = but.model.dofs().n_dofs();
        let mut solver = NewtonSolver::new(config.newton.clone());
        let t0 = Instant::now();
        let mut f2 = 0.0;
        let mut count = 0;
        let result = but.run_with(&mut solver, |_, o, _| {
            f2 = o.pulling_reaction;
            count += 1;
            if count % 50 == 0 {
                eprintln!("  refinement {f}: pull {:.2} mm, F2 {:.2} N/mm, {:.0} s", o.pull_displacement, o.pulling_reaction, t0.elapsed().as_secs_f64());
            }
        });
        let wall = t0.elapsed().as_secs_f64();
        let o = but.outputs();
        let profile = WearProfile::new(but.layout.die_s.clone(), o.die.iter().map(|s| s.wear_measure).collect());
        let flat_start = std::f64::consts::FRAC_PI_2 * config.die_radius + config.blank_holder_gap;
        let (peak, at) = profile.peak();
        if pressure {
            let arc = std::f64::consts::FRAC_PI_2 * config.die_radius;
            let line: Vec<String> = but.layout.die_s.iter().zip(&o.die).filter(|(s, _)| **s <= arc).map(|(s, st)| format!("{s:.3}:{:.1}", st.t_n)).collect();
            println!("  die pressure [s mm: MPa] over the corner at pull {:.2} mm: {}", o.pull_displacement, line.join(" "));
        }
        let timings = solver.timings;
        match &result {
            Ok(records) => {
                let iterations: usize = records.iter().map(|r| r.newton.iterations).sum();
                println!("BUT {name}, refinement {f} ({n_dofs} dofs): {} increments, {:.2} Newton iterations per increment, wall {wall:.2} s ({} evaluations: assembly {:.2} s, contact {:.2} s; linear {:.2} s, {} symbolic analyses taking {:.2} s)", records.len(), iterations as f64 / records.len() as f64, timings.evaluations, timings.assembly.as_secs_f64(), but.model.contact_time.as_secs_f64(), timings.linear.as_secs_f64(), solver.lu.symbolic_count, solver.lu.symbolic_time.as_secs_f64());
            }
            Err(e) => println!("BUT {name}, refinement {f}: stopped at pull {:.3} mm: {e}", o.pull_displacement),
        }
        print_mortar_counts(&but.model);
        let (wpeak, wat) = profile.windowed_peak(1.0);
        println!("  F2 {f2:.2} N/mm; die wear: peak {peak:.4} at s = {at:.3} mm, largest 1 mm mean {wpeak:.4} at s = {wat:.3} mm, total {:.4}, roughness on the flat {:.4}", profile.total(), profile.roughness(flat_start..f64::INFINITY));
        profiles.push((*f, f2, profile));
    }
    for w in profiles.windows(2) {
        let ((fa, f2a, a), (fb, f2b, b)) = (&w[0], &w[1]);
        let ((pa, sa), (pb, sb)) = (a.peak(), b.peak());
        println!(
            "  refinement {fa} -> {fb}: F2 {:+.2} %, peak wear {:+.1} % (s {sa:.3} -> {sb:.3} mm), total wear {:+.2} %, L1 distance {:.1} %",
            100.0 * (f2b - f2a) / f2a,
            100.0 * (pb - pa) / pa,
            100.0 * (b.total() - a.total()) / a.total(),
            100.0 * a.l1_distance(b)
        );
    }
    // One CSV per refinement, so that long runs can be made one at a time; the plots show every
    // refinement on file.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/figures");
    std::fs::create_dir_all(&dir).expect("docs/figures");
    for (f, _, p) in &profiles {
        let mut csv = String::from("s_mm,wear\n");
        for (s, w) in p.s.iter().zip(&p.wear) {
            csv.push_str(&format!("{s},{w}\n"));
        }
        std::fs::write(dir.join(format!("but_die_wear_{name}_r{f}.csv")), csv).expect("csv");
    }
    let mut on_file: Vec<(usize, Vec<(f64, f64)>)> = Vec::new();
    for f in 1..=8 {
        let Ok(text) = std::fs::read_to_string(dir.join(format!("but_die_wear_{name}_r{f}.csv"))) else { continue };
        let pts = text.lines().skip(1).filter_map(|l| l.split_once(',')).filter_map(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?))).collect();
        on_file.push((f, pts));
    }
    // The wear measures of every refinement on file, and their changes from one to the next.
    let flat_start = std::f64::consts::FRAC_PI_2 * base.die_radius + base.blank_holder_gap;
    let on_file_profiles: Vec<(usize, WearProfile)> = on_file.iter().map(|(f, pts)| (*f, WearProfile::new(pts.iter().map(|p| p.0).collect(), pts.iter().map(|p| p.1).collect()))).collect();
    // Under the blank holder without its two ends (2.5 mm: the sheet's thickness and one coarse
    // element), where the wear peaks at the holder's edge and at the strip's end are physics
    // that refinement resolves, not the mesh's sawtooth.
    let interior = flat_start + 2.5..flat_start + base.blank_holder_length - 2.5;
    let arc = std::f64::consts::FRAC_PI_2 * base.die_radius;
    println!("die wear on file ({name}):  refinement | peak (s) | largest 1 mm mean (s) | arc total | plateau s 3-5.5 | total | roughness on the flat | under the blank holder, ends off | stations s 1-7.5 below a third of the plateau");
    for (f, p) in &on_file_profiles {
        let ((pk, at), (wp, wat)) = (p.peak(), p.windowed_peak(1.0));
        let plateau = p.integral(3.0, 5.5) / 2.5;
        let low: Vec<String> = p.s.iter().zip(&p.wear).filter(|(s, w)| (1.0..=7.5).contains(*s) && **w < plateau / 3.0).map(|(s, _)| format!("{s:.2}")).collect();
        println!("  {f} | {pk:.0} ({at:.2}) | {wp:.0} ({wat:.2}) | {:.0} | {plateau:.0} | {:.0} | {:.4} | {:.4} | [{}]", p.integral(0.0, arc), p.total(), p.roughness(flat_start..f64::INFINITY), p.roughness(interior.clone()), low.join(", "));
    }
    for w in on_file_profiles.windows(2) {
        let ((fa, a), (fb, b)) = (&w[0], &w[1]);
        let change = |x: f64, y: f64| 100.0 * (y - x) / x;
        println!(
            "  {fa} -> {fb}: peak {:+.1} %, 1 mm mean peak {:+.1} %, total {:+.2} %, L1 {:.1} %",
            change(a.peak().0, b.peak().0),
            change(a.windowed_peak(1.0).0, b.windowed_peak(1.0).0),
            change(a.total(), b.total()),
            100.0 * a.l1_distance(b)
        );
    }
    let labels: Vec<String> = on_file.iter().map(|(f, _)| format!("refinement {f}")).collect();
    for (suffix, window) in [("", f64::INFINITY), ("_corner", 15.0)] {
        let clipped: Vec<Vec<(f64, f64)>> = on_file.iter().map(|(_, pts)| pts.iter().copied().filter(|(s, _)| *s <= window).collect()).collect();
        let series: Vec<wearsim::output::plot::Series<'_>> = labels.iter().zip(&clipped).map(|(label, pts)| wearsim::output::plot::Series { label, points: pts }).collect();
        let title = format!("BUT die wear after 30 mm ({name} contact)");
        wearsim::output::plot::line_plot(&dir.join(format!("but_die_wear_{name}{suffix}.png")), &title, "s along the die from the corner's lower end [mm]", "wear (K/H = 1) [N/mm]", &series, (900, 600)).expect("png");
    }
}

fn fmu() {
    use wearsim::cosim::FMUS;
    let json = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/sliding_block.json")).expect("resource");
    let mut slave = (FMUS[0].create)(&json).expect("slave");
    slave.initialize(0.0).expect("init");
    let (u, f) = (0, 1);
    let h = 0.05;
    let mut t = 0.0;
    let mut sliding = Vec::new();
    for k in 0..40 {
        let time = (k + 1) as f64 * h;
        slave.set(u, 0.09 * (time - 1.0).clamp(0.0, 1.0)).unwrap();
        slave.set(f, 200.0 * time.min(1.0)).unwrap();
        let t0 = Instant::now();
        slave.do_step(t, h).expect("step");
        if time > 1.2 {
            sliding.push(t0.elapsed().as_secs_f64());
        }
        t += h;
    }
    // Steps without input change: the solver converges at its first residual evaluation, so the
    // time is the doStep overhead (drives, state snapshot for rollback, one evaluation).
    let t0 = Instant::now();
    let n = 200;
    for _ in 0..n {
        slave.do_step(t, h).expect("step");
        t += h;
    }
    let idle = t0.elapsed().as_secs_f64() / n as f64;
    let t0 = Instant::now();
    let mut sum = 0.0;
    for _ in 0..1000 {
        for vr in 0..30 {
            sum += slave.get(vr);
        }
    }
    let get = t0.elapsed().as_secs_f64() / 1000.0;
    let t0 = Instant::now();
    let bytes = slave.serialize();
    let ser = t0.elapsed().as_secs_f64();
    let mean = sliding.iter().sum::<f64>() / sliding.len() as f64;
    println!("fmu (SlidingBlock slave, h = {h}):");
    println!("  doStep while sliding      {:8.3} ms (solver included)", mean * 1e3);
    println!("  doStep with no change     {:8.3} ms (overhead: drives, rollback snapshot, one residual)", idle * 1e3);
    println!("  30 outputs read           {:8.3} us", get * 1e6);
    println!("  state serialization       {:8.3} ms, {} bytes  (checksum {sum:.3})", ser * 1e3, bytes.len());
    output_sweep();
}

/// Reading every output of the DrawBead FMU (99 wear stations and their measures, forces,
/// constants) once per step, as libcosim's observers and fmpy's result recorder do: the cost of
/// the sweep over that of a step with no input change.
fn output_sweep() {
    use wearsim::cosim::variables::Causality;
    use wearsim::cosim::FMUS;
    let kind = FMUS.iter().find(|k| k.model_identifier == "DrawBead").expect("DrawBead");
    let json = std::fs::read_to_string(format!("{}/resources/{}", env!("CARGO_MANIFEST_DIR"), kind.resource_file)).expect("resource");
    let fmu = wearsim::cosim::draw_bead_fmu::DrawBeadFmu::new(&json).expect("slave");
    let outputs: Vec<u32> = fmu.table().iter().filter(|v| v.causality == Causality::Output).map(|v| v.value_reference).collect();
    let mut slave: Box<dyn wearsim::cosim::Slave> = Box::new(fmu);
    slave.initialize(0.0).expect("init");
    let (h, n) = (0.005, 40);
    let mut t = 0.0;
    let mut sum = 0.0;
    let mut run = |read: bool, t: &mut f64| {
        let t0 = Instant::now();
        for _ in 0..n {
            slave.do_step(*t, h).expect("step");
            *t += h;
            if read {
                sum += outputs.iter().map(|vr| slave.get(*vr)).sum::<f64>();
            }
        }
        t0.elapsed().as_secs_f64() / n as f64
    };
    let (idle, with_reads) = (run(false, &mut t), run(true, &mut t));
    println!("  DrawBead, {} outputs read after each step: {:8.3} ms per sweep (step with no change {:.3} ms; checksum {sum:.3})", outputs.len(), (with_reads - idle) * 1e3, idle * 1e3);
}

/// `dbs [mortar] [chords] [free] [force] [bead_force=N/mm] [bead=mm] [roller_ratio=] [mu0=] [eps_n=] [layers=] [h=] [cap=] [its=] [draw=] [predictor=] [threads=] [wear_csv=path]
/// [bead_steps=] [no-guides] [condensed]` (`condensed`: the free rollers' turns solved locally in
/// every Newton iteration, `LocalSolve::Always`): the report's draw bead run (6.35 mm of bead in 20 steps, 20 mm of
/// draw in 200), by default with fixed rollers in displacement control; drawing and clamping
/// force (at the end and steady over the last quarter of the draw), force balance, cost.
/// DBS_TRACE=1 prints each increment's relative residuals, DBS_TRACE_DX=1 as well its Newton
/// corrections as applied (a correction at the cap is a capped step); DBS_DEBUG: see
/// `debug_failed_increment`.
fn draw_bead(args: &[String]) {
    use wearsim::contact::ContactDiscretization;
    use wearsim::scenarios::draw_bead::{build, DrawBeadConfig, SteadyForces};
    let mut config = DrawBeadConfig::default();
    let mut wear_csv: Option<String> = None;
    for a in args {
        match a.as_str() {
            "mortar" => config.contact.discretization = ContactDiscretization::Mortar,
            "no-guides" => config.guides = false,
            // The strip's surfaces as chords, not Hermite curves (`roller_master_smoothing`).
            "chords" => config.roller_master_smoothing = false,
            "free" => config.rollers = wearsim::scenarios::draw_bead::RollerSupport::Free,
            "force" => config.bead_control = wearsim::scenarios::draw_bead::BeadControl::Force,
            "condensed" => config.newton.local_solve = wearsim::solver::LocalSolve::Always,
            _ => {}
        }
        if let Some(v) = keyed::<f64>(a, "cap", "largest Newton step, mm; 0: none") {
            config.newton.max_step = Some(v).filter(|c| *c > 0.0);
        } else if let Some(v) = keyed(a, "mu0", "friction coefficient") {
            config.contact.friction.mu0 = v;
        } else if let Some(v) = keyed::<f64>(a, "eps_n", "normal penalty, N/mm³ (the tangential one keeps its ratio)") {
            config.contact.penalty_tangential *= v / config.contact.penalty_normal;
            config.contact.penalty_normal = v;
        } else if let Some(v) = keyed(a, "layers", "n") {
            config.sheet_layers = v;
        } else if let Some(v) = keyed(a, "h", "element length, mm") {
            config.element_length = v;
        } else if let Some(v) = keyed(a, "bead_steps", "n") {
            config.bead_steps = v;
        } else if let Some(v) = keyed(a, "bead", "mm") {
            config.bead_depth = v;
        } else if let Some(v) = keyed(a, "roller_ratio", "segment length / element length") {
            config.roller_segment_ratio = v;
        } else if let Some(v) = keyed(a, "bead_force", "N/mm") {
            config.bead_force = v;
        } else if let Some(v) = keyed(a, "its", "Newton iterations") {
            config.newton.max_iterations = v;
        } else if let Some(v) = keyed(a, "threads", "kernel threads, 0: all cores") {
            config.newton.threads = v;
        } else if let Some(v) = keyed::<f64>(a, "draw", "mm") {
            config.draw_distance = v;
            config.draw_steps = (v / 0.1).round().max(1.0) as usize;
        } else if let Some(v) = predictor_arg(a) {
            config.newton.predictor = v;
        } else if let Some(v) = keyed::<String>(a, "wear_csv", "path: each roller node's wear at the end") {
            wear_csv = Some(v);
        }
    }
    let mut dbs = build(&config).expect("model");
    let n_dofs = dbs.model.dofs().n_dofs();
    let mut solver = NewtonSolver::new(config.newton.clone());
    let t0 = Instant::now();
    let mut worst_balance = 0.0f64;
    let mut count = 0;
    let mut steady = SteadyForces::default();
    let debug = std::env::var_os("DBS_DEBUG").is_some();
    let mut last_state = debug.then(|| dbs.model.state().clone());
    if let Ok(path) = std::env::var("DBS_DEBUG_LOAD") {
        let state: wearsim::model::ModelState = serde_json::from_slice(&std::fs::read(path).expect("read")).expect("state");
        debug_failed_increment(&mut dbs, state, &config);
        return;
    }
    let result = dbs.run_with(&mut solver, |m, o, rec| {
        if debug {
            last_state = Some(m.state().clone());
        }
        steady.add(&o, rec.increment);
        let sum: nalgebra::Vector2<f64> = o.roller_forces.iter().sum::<nalgebra::Vector2<f64>>() + nalgebra::Vector2::new(0.0, o.guide_forces[0] + o.guide_forces[1]);
        // The strip's free body: the grip's reaction (x) against the rollers' forces on it.
        let scale = o.pulling_reaction.abs().max(o.clamping_force().abs());
        let imbalance = ((sum.x - o.pulling_reaction).abs()).max(sum.y.abs()) / scale.max(1e-12);
        worst_balance = worst_balance.max(imbalance);
        count += 1;
        if std::env::var_os("DBS_TRACE").is_some() {
            eprintln!("  inc {count}: t {:.5} dt {:.2e} its {} cutbacks {} F_D {:.3} F_C {:.3} {}", o.time, rec.increment, rec.newton.iterations, rec.cutbacks, o.pulling_reaction, o.clamping_force(), rec.newton.relative_residuals.iter().map(|r| format!("{r:.0e}")).collect::<Vec<_>>().join(" "));
            if std::env::var_os("DBS_TRACE_DX").is_some() {
                eprintln!("    dx {}", rec.newton.corrections.iter().map(|r| format!("{r:.1e}")).collect::<Vec<_>>().join(" "));
            }
        }
        if count % 20 == 0 {
            eprintln!("  t {:.3}: bead {:.2} mm, draw {:.2} mm, F_D {:.2} N/mm, F_C {:.2} N/mm, imbalance {imbalance:.1e}, {:.0} s", o.time, o.bead_displacement, o.draw_displacement, o.pulling_reaction, o.clamping_force(), t0.elapsed().as_secs_f64());
        }
    });
    let wall = t0.elapsed().as_secs_f64();
    let o = dbs.outputs();
    let timings = solver.timings;
    match &result {
        Ok(records) => {
            let iterations: usize = records.iter().map(|r| r.newton.iterations).sum();
            println!("DBS {:?} ({n_dofs} dofs): {} increments, {:.2} Newton iterations per increment, wall {wall:.2} s (assembly {:.2} s, contact {:.2} s, linear {:.2} s, {} symbolic analyses)", config.contact.discretization, records.len(), iterations as f64 / records.len() as f64, timings.assembly.as_secs_f64(), dbs.model.contact_time.as_secs_f64(), timings.linear.as_secs_f64(), solver.lu.symbolic_count);
        }
        Err(e) => {
            println!("DBS: stopped at t = {:.4}: {e}", o.time);
            if let Some(state) = last_state {
                debug_failed_increment(&mut dbs, state, &config);
            }
        }
    }
    println!("  F_D {:.2} N/mm, F_C {:.2} N/mm, lower rollers {:?}, guides {:?}, mu_avg {:.4}, largest force imbalance {worst_balance:.2e}", o.pulling_reaction, o.clamping_force(), [o.roller_forces[0], o.roller_forces[2]].map(|f| [f.x, f.y]), o.guide_forces, o.mu_avg);
    // How closely the strip wraps each roller at the end: the largest curvature of its
    // mid-plane (circle through nodes 1 mm apart) near each roller, times R + t/2 (1: it bends
    // to the roller's radius), and the contact arc (nodes in contact times their spacing).
    let m = &dbs.model;
    let mut mid: Vec<usize> = (0..m.mesh.nodes.len()).filter(|&i| (m.mesh.nodes[i].y - 0.5 * config.sheet_thickness).abs() < 1e-9).collect();
    mid.sort_by(|a, b| m.mesh.nodes[*a].x.total_cmp(&m.mesh.nodes[*b].x));
    let step = (1.0 / config.element_length).round().max(1.0) as usize;
    let rho = config.roller_radius + 0.5 * config.sheet_thickness;
    let mut wrap = [0.0f64; 3];
    for w in (step..mid.len().saturating_sub(step)).map(|i| [mid[i - step], mid[i], mid[i + step]]) {
        let [a, b, c] = w.map(|i| m.current_position(i));
        let curvature = 2.0 * ((b - a).perp(&(c - a))).abs() / ((b - a).norm() * (c - b).norm() * (c - a).norm());
        let k = if b.x < -0.25 * config.lower_roller_spacing { 0 } else if b.x > 0.25 * config.lower_roller_spacing { 2 } else { 1 };
        wrap[k] = wrap[k].max(curvature * rho);
    }
    let arcs = dbs.layout.pairs.map(|p| m.contact_states(p).iter().filter(|s| s.status != wearsim::contact::ContactStatus::Open).count() as f64 * 2.0 * std::f64::consts::PI * config.roller_radius / config.roller_segments() as f64);
    println!("  largest mid-plane curvature x (R + t/2) near each roller {:?}; contact arcs {:?} mm", wrap.map(|v| (v * 1000.0).round() / 1000.0), arcs.map(|v| (v * 100.0).round() / 100.0));
    // Each roller's largest wear and where (the angle of its node in the reference position).
    let peaks: Vec<String> = (0..3).map(|k| {
        let states = m.contact_states(dbs.layout.pairs[k]);
        let (i, w) = states.iter().enumerate().fold((0, 0.0f64), |b, (i, s)| if s.wear_measure > b.1 { (i, s.wear_measure) } else { b });
        format!("{:.1} at {:.2}°", w, dbs.layout.angles[k][i])
    }).collect();
    println!("  largest wear per roller (left lower, upper, right lower): {}", peaks.join(", "));
    // Each roller's wear integral Σ w_i·A_i over its nodes' tributary arcs [N]: what the
    // peaks' one or two nodes under a line contact do not show.
    let integrals = dbs.layout.pairs.map(|p| m.contact_states(p).iter().zip(&m.contacts()[p].slaves).map(|(s, n)| s.wear_measure * n.area).sum::<f64>());
    println!("  wear integral per roller [N]: {:?}", integrals.map(|v| (v * 10.0).round() / 10.0));
    // Each roller's largest mean wear over an arc as long as the sheet is thick, centred at a
    // node: a line contact spreads over about an element there, so its nodal peak follows the
    // mesh where a mean over a fixed length need not.
    let window: Vec<String> = (0..3).map(|k| {
        let pair = dbs.layout.pairs[k];
        let nodes: Vec<(f64, f64, f64)> = m.contact_states(pair).iter().zip(&m.contacts()[pair].slaves).zip(&dbs.layout.angles[k]).map(|((st, n), &angle)| (angle, st.wear_measure * n.area, n.area)).collect();
        let half = 0.5 * config.sheet_thickness / config.roller_radius;
        // Angle between two nodes [rad], in (−π, π].
        let apart = |a: f64, b: f64| ((a - b).to_radians() + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
        let (at, best) = nodes.iter().fold((0.0, 0.0f64), |best, &(centre, ..)| {
            let (wear, arc) = nodes.iter().filter(|n| apart(n.0, centre).abs() <= half).fold((0.0, 0.0), |s, n| (s.0 + n.1, s.1 + n.2));
            if arc > 0.0 && wear / arc > best.1 { (centre, wear / arc) } else { best }
        });
        format!("{best:.1} at {at:.2}°")
    }).collect();
    println!("  largest mean wear over {} mm of arc per roller: {}", config.sheet_thickness, window.join(", "));
    if let Some(path) = wear_csv {
        let mut csv = String::from("roller,angle_deg,wear_measure_n_per_mm,tributary_mm\n");
        for (k, name) in ["left_lower", "upper", "right_lower"].iter().enumerate() {
            let pair = dbs.layout.pairs[k];
            for ((st, n), angle) in m.contact_states(pair).iter().zip(&m.contacts()[pair].slaves).zip(&dbs.layout.angles[k]) {
                csv.push_str(&format!("{name},{angle},{},{}\n", st.wear_measure, n.area));
            }
        }
        std::fs::write(&path, csv).expect("wear csv");
    }
    let (f_d, f_c) = steady.means().unwrap_or((f64::NAN, f64::NAN));
    println!("  last quarter of the draw: mean F_D {f_d:.3} N/mm, mean F_C {f_c:.3} N/mm; bead travel {:.3} mm, roller turns {:?} rad", o.bead_displacement, o.roller_rotations);
}

/// DBS_DEBUG: Newton one iteration at a time from the last committed state over tiny
/// increments (DBS_DEBUG_DT=a,b,..; default 1e-4, 1e-6, 2e-7), with the largest residual's dof
/// and the contact statuses after each. DBS_DEBUG_FD=1 checks as well, at each iterate, the
/// tangent times Newton's direction d against central differences of the residual along d
/// (steps of 1e-3, 1e-5 and 1e-7 mm of the largest unknown's change): differences that agree
/// at two steps and not with K·d show a kink of the residual at the iterate.
/// DBS_DEBUG_SAVE=path writes that state as JSON; DBS_DEBUG_LOAD=path starts from such a file
/// instead of running the program.
fn debug_failed_increment(dbs: &mut wearsim::scenarios::draw_bead::DrawBead, state: wearsim::model::ModelState, config: &wearsim::scenarios::draw_bead::DrawBeadConfig) {
    use wearsim::contact::ContactStatus;
    use wearsim::solver::{IncrementalProblem, NonlinearProblem};
    if let Ok(path) = std::env::var("DBS_DEBUG_SAVE") {
        std::fs::write(&path, serde_json::to_vec(&state).expect("json")).expect("write");
    }
    let dts: Vec<f64> = std::env::var("DBS_DEBUG_DT").ok().map(|v| v.split(',').map(|x| x.parse().expect("dt")).collect()).unwrap_or(vec![1e-4, 1e-6, 2e-7]);
    for dt in dts {
        println!("increment {dt:e} from t = {}", state.time);
        let m = &mut dbs.model;
        let t = state.time + dt;
        m.restore(state.clone()).expect("restore");
        let mut x = Vec::new();
        m.begin_increment(t, &mut x).expect("begin");
        let mut solver = NewtonSolver::new(wearsim::solver::NewtonSettings { max_iterations: 1, ..config.newton.clone() });
        let n_mesh = 2 * m.mesh.nodes.len();
        for it in 0..25 {
            let report = solver.solve(m, &mut x);
            let mut r = vec![0.0; x.len()];
            let ev = m.evaluate(&x, &mut r, false).expect("evaluate");
            let (worst, value) = r.iter().enumerate().fold((0, 0.0f64), |b, (i, v)| if v.abs() > b.1.abs() { (i, *v) } else { b });
            let statuses: Vec<String> = dbs.layout.pairs.iter().map(|p| {
                let st = m.contacts()[*p].trial_states();
                let count = |s: ContactStatus| st.iter().filter(|x| x.status == s).count();
                format!("{}st/{}sl", count(ContactStatus::Stick), count(ContactStatus::Slip))
            }).collect();
            let where_ = if worst < n_mesh { format!("node {} {}", worst / 2, ["x", "y"][worst % 2]) } else { format!("tool dof {}", worst - n_mesh) };
            println!("  it {it}: relative {:.2e} (scale {:.1}), largest residual {value:.3e} at {where_}, contacts {statuses:?}, tool dofs {:?}, {}", r.iter().map(|v| v * v).sum::<f64>().sqrt() / ev.force_scale, ev.force_scale, &x[n_mesh..].iter().map(|v| format!("{v:.6}")).collect::<Vec<_>>(), if report.is_ok() { "converged" } else { "" });
            if std::env::var_os("DBS_DEBUG_FD").is_some() {
                // The tangent along Newton's direction against central differences of r.
                let mut r0 = vec![0.0; x.len()];
                m.evaluate(&x, &mut r0, true).expect("evaluate");
                let tan = m.tangent();
                let mut lu = wearsim::solver::SparseLu::default();
                lu.factorize(tan.version, tan.symbolic, tan.values, tan.border).expect("lu");
                let mut d: Vec<f64> = r0.iter().map(|v| -v).collect();
                lu.solve_in_place(&mut d).expect("solve");
                let dmax = d.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let mut kd = vec![0.0; x.len()];
                let cp = tan.symbolic.col_ptr();
                let ri = tan.symbolic.row_idx();
                for j in 0..x.len() {
                    for k in cp[j]..cp[j + 1] {
                        kd[ri[k]] += tan.values[k] * d[j];
                    }
                }
                for h in [1e-3, 1e-5, 1e-7] {
                    let h = h / dmax;
                    let xp: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + h * b).collect();
                    let xm: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a - h * b).collect();
                    let (mut rp, mut rm) = (vec![0.0; x.len()], vec![0.0; x.len()]);
                    m.evaluate(&xp, &mut rp, false).expect("evaluate");
                    m.evaluate(&xm, &mut rm, false).expect("evaluate");
                    let fd: Vec<f64> = rp.iter().zip(&rm).map(|(a, b)| (a - b) / (2.0 * h)).collect();
                    let err: Vec<f64> = fd.iter().zip(&kd).map(|(a, b)| a - b).collect();
                    let en = err.iter().map(|v| v * v).sum::<f64>().sqrt();
                    let kn = kd.iter().map(|v| v * v).sum::<f64>().sqrt();
                    let (wi, wv) = err.iter().enumerate().fold((0, 0.0f64), |b, (i, v)| if v.abs() > b.1.abs() { (i, *v) } else { b });
                    let wh = if wi < n_mesh { format!("node {} {}", wi / 2, ["x", "y"][wi % 2]) } else { format!("tool dof {}", wi - n_mesh) };
                    println!("    FD h={:.1e} mm: |FD - K d| / |K d| = {:.3e}, largest {wv:.3e} at {wh} (K d there {:.3e}, FD {:.3e})", h * dmax, en / kn, kd[wi], fd[wi]);
                }
            }
            if report.is_ok() {
                break;
            }
        }
    }
}

/// `cutting [layers=n] [h=mm] [zone=mm] [coarse=n] [he=mm] [ezone=mm] [radius=mm] [eps_n=N/mm³] [cap=mm]
/// [steps=n] [travel=mm] [seg=mm] [edge=n] [face=n] [flank=n] [mortar] [predictor=committed|extrapolated] [pad=N/mm] [threads=n]`: the report's cutting test (§3.4) with the defaults of
/// resources/cutting.json: wall time, increments, Newton iterations, punch force at a quarter,
/// half, three quarters and the end of the travel against the shear estimate k·(t − travel),
/// k = sigma_y(eps_p)/sqrt 3 at the mean eps_p of the Gauss points between the two edges, the
/// smallest det F, the largest penetration and each tool's largest wear.
fn cutting(args: &[String]) {
    use wearsim::scenarios::cutting::{build, shear_zone_plastic_strain, CuttingConfig};
    let mut config = CuttingConfig::default();
    for a in args {
        if let Some(v) = keyed(a, "layers", "n") {
            config.sheet_layers = v;
        } else if let Some(v) = keyed(a, "h", "fine element length, mm") {
            config.fine_element_length = v;
        } else if let Some(v) = keyed(a, "zone", "fine zone width, mm") {
            config.fine_zone_width = v;
        } else if let Some(v) = keyed(a, "coarse", "n") {
            config.coarse_elements = v;
        } else if let Some(v) = keyed(a, "he", "element size at the tools' edges, mm") {
            config.edge_element_length = v;
        } else if let Some(v) = keyed(a, "ezone", "refined band beyond each edge, mm") {
            config.edge_zone = v;
        } else if let Some(v) = keyed(a, "radius", "edge radius, mm") {
            config.edge_radius = v;
        } else if let Some(v) = keyed::<f64>(a, "eps_n", "normal penalty, N/mm³ (tangential: 1/100)") {
            config.contact.penalty_normal = v;
            config.contact.penalty_tangential = 0.01 * v;
        } else if let Some(v) = keyed::<f64>(a, "cap", "largest Newton step, mm; 0: none") {
            config.newton.max_step = Some(v).filter(|c| *c > 0.0);
        } else if let Some(v) = keyed(a, "steps", "n") {
            config.steps = v;
        } else if let Some(v) = keyed(a, "threads", "kernel threads, 0: all cores") {
            config.newton.threads = v;
        } else if let Some(v) = keyed(a, "travel", "mm") {
            config.punch_travel = v;
        } else if let Some(v) = keyed(a, "seg", "tool edge segment, mm") {
            config.tool_edge_segment = v;
        } else if let Some(v) = keyed(a, "edge", "segments of a rounded edge") {
            config.edge_segments = v;
        } else if let Some(v) = keyed(a, "face", "segments of each tool's face") {
            config.tool_face_segments = v;
        } else if let Some(v) = keyed(a, "flank", "segments of each tool's flank") {
            config.tool_flank_segments = v;
        } else if a == "mortar" {
            config.contact.discretization = wearsim::contact::ContactDiscretization::Mortar;
        } else if let Some(v) = predictor_arg(a) {
            config.newton.predictor = v;
        } else if let Some(v) = keyed(a, "pad", "hold-down pad force, N/mm (0: an idle pad)") {
            config.hold_down_pad = true;
            config.pad_force = v;
        }
    }
    let mut cut = build(&config).expect("model");
    let n_dofs = cut.model.dofs().n_dofs();
    let n_el = cut.model.mesh.elements.len();
    let mut solver = NewtonSolver::new(config.newton.clone());
    let t0 = Instant::now();
    let mut marks: Vec<(f64, f64, f64, f64)> = Vec::new();
    let mut next_mark = 1;
    let (mut min_j, mut max_pen, mut worst) = (f64::INFINITY, 0.0f64, 0.0f64);
    let trace = std::env::var_os("CUT_TRACE").is_some();
    let mut count = 0;
    let (mut sheet_pen, mut sheet_ratio) = (0.0f64, 0.0f64);
    let cut_layout = cut.layout.clone();
    let result = cut.run_with(&mut solver, |m, o, rec| {
        count += 1;
        min_j = min_j.min(o.min_jacobian_ratio);
        max_pen = max_pen.max(o.max_penetration);
        worst = worst.max((o.tool_forces[0].y + o.tool_forces[1].y + o.pad_force.y).abs() / o.punch_force.abs().max(1e-12));
        let sheet = wearsim::scenarios::cutting::max_sheet_penetration(m, &cut_layout);
        sheet_ratio = sheet_ratio.max(sheet / (o.max_normal_traction / config.contact.penalty_normal).max(1e-300));
        sheet_pen = sheet_pen.max(sheet);
        if trace {
            eprintln!("  inc {count}: travel {:.5} its {} cutbacks {} F {:.3} lateral {:.3} min det F {:.4} pen {:.2e} {}", o.punch_travel, rec.newton.iterations, rec.cutbacks, o.punch_force, o.punch_lateral_force, o.min_jacobian_ratio, o.max_penetration, rec.newton.relative_residuals.iter().map(|r| format!("{r:.0e}")).collect::<Vec<_>>().join(" "));
        }
        while next_mark <= 4 && o.time >= 0.25 * next_mark as f64 - 1e-9 {
            let eps = shear_zone_plastic_strain(m, &config);
            let estimate = wearsim::scenarios::cutting::shear_estimate(&config, eps, o.punch_travel);
            marks.push((o.punch_travel, o.punch_force, eps, estimate));
            eprintln!("  travel {:.4} mm: F {:.2} N/mm, {:.0} s", o.punch_travel, o.punch_force, t0.elapsed().as_secs_f64());
            next_mark += 1;
        }
    });
    let wall = t0.elapsed().as_secs_f64();
    let o = cut.outputs();
    match &result {
        Ok(records) => {
            let iterations: usize = records.iter().map(|r| r.newton.iterations).sum();
            let cutbacks: usize = records.iter().map(|r| r.cutbacks).sum();
            println!("cutting ({n_el} elements, {n_dofs} dofs, eps_N {:.0e} N/mm³, edge radius {} mm): {} increments ({cutbacks} cutbacks), {:.2} Newton iterations per increment, wall {wall:.2} s", config.contact.penalty_normal, config.edge_radius, records.len(), iterations as f64 / records.len() as f64);
            let t = solver.timings;
            println!("  {} evaluations for {} iterations (failed attempts included): assembly {:.2} s (contact {:.2} s), factorize + solve {:.2} s ({} symbolic analyses, {:.2} s of it)", t.evaluations, t.iterations, t.assembly.as_secs_f64(), cut.model.contact_time.as_secs_f64(), t.linear.as_secs_f64(), solver.lu.symbolic_count, solver.lu.symbolic_time.as_secs_f64());
        }
        Err(e) => println!("cutting: stopped at travel {:.5} mm after {count} increments, {wall:.1} s: {e}", o.punch_travel),
    }
    for (travel, force, eps, estimate) in &marks {
        println!("  travel {travel:.4} mm: punch force {force:.2} N/mm; shear zone mean eps_p {eps:.4}, k·(t − travel) {estimate:.2} N/mm, ratio {:.3}", force / estimate);
    }
    println!("  lateral force on the punch {:.2} N/mm, mu_avg {:.4}, largest normal traction {:.0} MPa; punch + die + pad vertical imbalance {worst:.2e} of the punch force", o.punch_lateral_force, o.mu_avg, o.max_normal_traction);
    println!("  hold-down pad: {}; force of the sheet on it {:.3} N/mm (y), travel {:.5} mm", if config.hold_down_pad { "modelled" } else { "none" }, o.pad_force.y, o.pad_travel);
    println!("  smallest det F (Gauss points, whole run) {min_j:.4}; largest penetration {max_pen:.3e} mm (t_N/eps_N at 1000 MPa: {:.1e} mm)", 1000.0 / config.contact.penalty_normal);
    println!("  largest depth of a sheet node inside a tool {sheet_pen:.3e} mm; at its worst step {sheet_ratio:.3} x the largest t_N/eps_N of the tools' nodes");
    for (k, name) in wearsim::scenarios::cutting::TOOLS.iter().enumerate() {
        let (w, d) = o.max_wear_measure[k];
        let (z, _) = o.max_wear[k];
        println!("  {name}: largest wear measure {w:.4e} N/mm (depth {z:.3e} mm at K/H {:.2e} 1/MPa), {d:+.4} mm from the edge ({})", config.contact.wear_coefficient, if d < 0.0 { "face" } else if d > 0.0 { "flank" } else { "edge node" });
        // Means over windows along the profile: what a stylus of that width reads, and the
        // wear measure integrated over the edge's neighbourhood.
        let profile = wearsim::scenarios::wear_profile::WearProfile::new(cut.layout.edge_distance[k].clone(), o.tools_states[k].iter().map(|st| st.wear_measure).collect());
        let windows: Vec<String> = [0.005, 0.01, 0.02, 0.05].iter().map(|wd| { let (m, c) = profile.windowed_peak(*wd); format!("{:.0} µm: {m:.3} at {c:+.4} mm", wd * 1e3) }).collect();
        println!("    largest means of the wear measure over {}; integral over |s| < 0.05 mm {:.4e} N", windows.join(", "), profile.integral(-0.05, 0.05));
        if std::env::var_os("CUT_PROFILE").is_some() {
            for (st, d) in o.tools_states[k].iter().zip(&cut.layout.edge_distance[k]) {
                if d.abs() < 0.4 {
                    println!("    {name} {d:+.4} mm: wear measure {:.4e} t_N {:.1} t_T {:.1} status {:?}", st.wear_measure, st.t_n, st.t_t, st.status);
                }
            }
        }
    }
}

/// `dbs-fmu [steps]`: the DrawBead slave (the FMU's Rust layer) on the report's load program
/// (h = 0.005 s: 20 steps of bead, then the draw), increments and iterations per step.
fn draw_bead_fmu(args: &[String]) {
    use wearsim::cosim::draw_bead_fmu::DrawBeadFmu;
    use wearsim::cosim::Slave;
    let steps: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(220);
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/draw_bead.json")).expect("resource");
    let mut fmu = DrawBeadFmu::new(&text).expect("fmu");
    let vr = |name: &str| fmu.table().iter().find(|v| v.name == name).expect("variable").value_reference;
    let (draw, bead, inc, its, f_d) = (vr("tool_displacement"), vr("bead_displacement"), vr("increments"), vr("newton_iterations"), vr("pulling_reaction"));
    fmu.initialize(0.0).expect("init");
    let h = 0.005;
    let t0 = Instant::now();
    for k in 1..=steps {
        let t = (k - 1) as f64 * h;
        fmu.set(bead, 6.35e-3 * (k as f64 / 20.0).min(1.0)).unwrap();
        fmu.set(draw, 1e-4 * (k as f64 - 20.0).max(0.0)).unwrap();
        let s0 = Instant::now();
        let r = fmu.do_step(t, h);
        println!("step {k}: {} increments, {} iterations, F_D {:.3} N, {:.2} s{}", fmu.get(inc), fmu.get(its), fmu.get(f_d), s0.elapsed().as_secs_f64(), r.err().map(|e| format!(" FAILED: {e}")).unwrap_or_default());
    }
    println!("dbs-fmu: {steps} steps in {:.1} s", t0.elapsed().as_secs_f64());
}

/// `but-strokes [pull=<mm>] [strokes=<n>]`: strokes on the worn BUT die through the FMU (mu slope
/// 0): the peak die wear added per press stroke, stroke after stroke, without the geometry
/// update and with it for N = 100, 1000 and 1e4 press strokes per simulated stroke. Writes
/// docs/figures/but_worn_die_strokes.{csv,png}.
fn but_strokes(args: &[String]) {
    use wearsim::cosim::bending_under_tension_fmu::BendingUnderTensionFmu;
    use wearsim::cosim::Slave;
    let (mut pull, mut strokes) = (1.0f64, 10usize);
    for a in args {
        if let Some(v) = keyed(a, "pull", "mm") {
            pull = v;
        } else if let Some(v) = keyed(a, "strokes", "n") {
            strokes = v;
        }
    }
    let resource = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/bending_under_tension.json")).expect("resource");
    let runs: [(&str, f64, bool); 4] = [("no update, N = 100", 100.0, false), ("update, N = 100", 100.0, true), ("update, N = 1000", 1000.0, true), ("update, N = 10000", 1e4, true)];
    let mut curves = Vec::new();
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/figures");
    let mut csv = String::from("run,press_strokes_per_simulated_stroke,geometry_update,stroke,peak_wear_per_press_stroke_m\n");
    for (label, n, update) in runs {
        let t0 = Instant::now();
        let mut fmu = BendingUnderTensionFmu::new(&resource).expect("fmu");
        let vr = |fmu: &BendingUnderTensionFmu, name: &str| fmu.table().iter().find(|v| v.name == name).expect("variable").value_reference;
        for (name, v) in [("mu_a1", 0.0), ("strokes_per_simulated_stroke", n), ("update_tool_geometry", if update { 1.0 } else { 0.0 })] {
            fmu.set(vr(&fmu, name), v).expect("parameter");
        }
        fmu.initialize(0.0).expect("init");
        let (u, f, stroke) = (vr(&fmu, "tool_displacement"), vr(&fmu, "blank_holder_force"), vr(&fmu, "stroke"));
        let die_wear = |fmu: &BendingUnderTensionFmu| -> Vec<f64> {
            let m = fmu.model().expect("model");
            let k = m.contacts().iter().position(|p| p.name == "die_on_sheet").expect("die pair");
            m.contact_states(k).iter().map(|s| s.wear).collect()
        };
        let mut before = die_wear(&fmu);
        let mut points = Vec::new();
        let steps = (pull / 0.1).round() as usize;
        for k in 0..strokes {
            fmu.set(stroke, k as f64).expect("stroke");
            for j in 1..=2 + steps {
                fmu.set(f, 1507.7 * (j as f64 / 2.0).min(1.0)).expect("force");
                fmu.set(u, 1e-4 * j.saturating_sub(2) as f64).expect("pull");
                let t = fmu.time();
                fmu.do_step(t, 0.01).unwrap_or_else(|e| panic!("{label}, stroke {k}, step {j}: {e}"));
            }
            let now = die_wear(&fmu);
            // mm per simulated stroke -> m per press stroke.
            let peak = now.iter().zip(&before).map(|(a, b)| a - b).fold(0.0, f64::max) * 1e-3 / n;
            csv.push_str(&format!("{label},{n},{update},{},{peak:.6e}\n", k + 1));
            points.push(((k + 1) as f64, peak * 1e9));
            before = now;
        }
        println!("{label}: peak wear per press stroke [nm] {:?} ({:.1} s)", points.iter().map(|p| (p.1 * 1e3).round() / 1e3).collect::<Vec<_>>(), t0.elapsed().as_secs_f64());
        curves.push((label, points));
    }
    std::fs::write(dir.join("but_worn_die_strokes.csv"), csv).expect("csv");
    let series: Vec<wearsim::output::plot::Series> = curves.iter().map(|(label, points)| wearsim::output::plot::Series { label, points }).collect();
    let title = format!("BUT, {pull} mm strokes on one die (mu slope 0): peak wear per press stroke");
    wearsim::output::plot::line_plot(&dir.join("but_worn_die_strokes.png"), &title, "simulated stroke", "peak die wear per press stroke [nm]", &series, (900, 600)).expect("png");
    println!("wrote docs/figures/but_worn_die_strokes.csv and .png");
}

/// `but-hopeless`: the two steps of the BUT FMU that cannot succeed (the report's 1e21 Pa/m
/// penalty; a blank holder force of 1e7 N), each after the load program's steps that converge
/// before it: the failing doStep's wall time, its residual evaluations and its message, against
/// a normal step of the report's program.
fn but_hopeless() {
    use wearsim::cosim::bending_under_tension_fmu::BendingUnderTensionFmu;
    use wearsim::cosim::Slave;
    let resource = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/bending_under_tension.json")).expect("resource");
    for (label, params, bhf) in [("penalty_normal = 1e21 Pa/m", vec![("penalty_normal", 1e21)], 1507.7), ("blank_holder_force = 1e7 N", vec![], 1e7), ("the report's program (normal steps)", vec![], 1507.7)] {
        let mut fmu = BendingUnderTensionFmu::new(&resource).expect("fmu");
        let vr = |fmu: &BendingUnderTensionFmu, name: &str| fmu.table().iter().find(|v| v.name == name).expect("variable").value_reference;
        for (name, v) in &params {
            fmu.set(vr(&fmu, name), *v).expect("parameter");
        }
        fmu.initialize(0.0).expect("init");
        let (u, f) = (vr(&fmu, "tool_displacement"), vr(&fmu, "blank_holder_force"));
        let mut normal = Vec::new();
        for k in 1..=7 {
            fmu.set(f, bhf * (k as f64 / 2.0).min(1.0)).expect("force");
            fmu.set(u, 1e-4 * (k as f64 - 2.0).max(0.0)).expect("pull");
            let (t, evaluations) = (fmu.time(), fmu.solver_timings().evaluations);
            let t0 = Instant::now();
            let result = fmu.do_step(t, 0.01);
            let (wall, spent) = (t0.elapsed().as_secs_f64(), fmu.solver_timings().evaluations - evaluations);
            match result {
                Ok(()) => normal.push((wall, spent)),
                Err(e) => {
                    println!("{label}: step {k} discarded after {wall:.2} s and {spent} residual evaluations: {e}");
                    break;
                }
            }
        }
        let (w, e) = normal.iter().fold((0.0f64, 0usize), |(w, e), s| (w.max(s.0), e.max(s.1)));
        println!("  {label}: {} converged steps before, the slowest {w:.2} s and {e} evaluations", normal.len());
    }
}

/// The value of a `key=value` word of the command line, parsed (a bad value stops the benchmark
/// with what the key takes).
fn keyed<T: std::str::FromStr>(arg: &str, key: &str, what: &str) -> Option<T> {
    let v = arg.strip_prefix(key)?.strip_prefix('=')?;
    Some(v.parse().unwrap_or_else(|_| panic!("{key}=<{what}>, not '{v}'")))
}

/// `predictor=committed|extrapolated`: where Newton starts each increment (`Predictor`).
fn predictor_arg(a: &str) -> Option<wearsim::solver::Predictor> {
    let v = a.strip_prefix("predictor=")?;
    Some(serde_json::from_value(serde_json::Value::String(v.into())).unwrap_or_else(|_| panic!("predictor=committed|extrapolated, not '{v}'")))
}

fn main() {
    let which: Vec<String> = std::env::args().skip(1).collect();
    let all = which.is_empty();
    if all || which.iter().any(|w| w == "solid") {
        solid();
    }
    if all || which.iter().any(|w| w == "sliding") {
        sliding();
    }
    if all || which.iter().any(|w| w == "but") {
        bending_under_tension(false);
    } else if which.iter().any(|w| w == "but-quick") {
        bending_under_tension(true);
    }
    if let Some(k) = which.iter().position(|w| w == "but-mesh") {
        but_mesh(&which[k + 1..]);
    }
    if which.iter().any(|w| w == "but-hopeless") {
        but_hopeless();
    }
    if let Some(k) = which.iter().position(|w| w == "but-strokes") {
        but_strokes(&which[k + 1..]);
    }
    if let Some(k) = which.iter().position(|w| w == "dbs-fmu") {
        draw_bead_fmu(&which[k + 1..]);
    }
    if let Some(k) = which.iter().position(|w| w == "dbs") {
        draw_bead(&which[k + 1..]);
    }
    if which.iter().any(|w| w == "dbs-lu") {
        draw_bead_lu();
    }
    if let Some(k) = which.iter().position(|w| w == "cutting") {
        cutting(&which[k + 1..]);
    }
    if all || which.iter().any(|w| w == "fmu") {
        fmu();
    }
    if all || which.iter().any(|w| w == "mortar-kernel") {
        mortar_kernel();
    }
    if all || which.iter().any(|w| w == "element") {
        element_kernel();
    }
}

/// `dbs-lu`: the draw bead's tangent at the end of the default run, factorized and solved 300
/// times with faer's LU options (supernodal as the solver forces it but with faer's own
/// relaxation, simplicial, faer's own choice) and with the solver's `SparseLu` (its relaxation):
/// what one Newton iteration's linear work costs and which variant suits the strip.
fn draw_bead_lu() {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, LuSymbolicParams, NumericLu};
    use faer::sparse::linalg::SupernodalThreshold;
    use faer::sparse::SparseColMatRef;
    use faer::{Conj, MatMut, Par};
    use wearsim::solver::NonlinearProblem;
    let config = wearsim::scenarios::draw_bead::DrawBeadConfig::default();
    let mut dbs = wearsim::scenarios::draw_bead::build(&config).expect("model");
    dbs.run(|_, _, _| {}).expect("the default run converges");
    let x = dbs.model.state().displacement.clone();
    let mut r = vec![0.0; x.len()];
    dbs.model.evaluate(&x, &mut r, true).expect("tangent");
    let tan = dbs.model.tangent();
    let (n, nnz, border) = (tan.symbolic.ncols(), tan.symbolic.compute_nnz(), tan.border);
    println!("DBS tangent at the end: {n} unknowns, {nnz} nonzeros, border {border}");
    let rounds = 300;
    let mut rhs = vec![0.0; n];
    // faer's LU alone has no Schur complement for a border (free rigid-tool coordinates).
    let variants = if border == 0 { vec![("supernodal (forced)", SupernodalThreshold::FORCE_SUPERNODAL), ("simplicial (forced)", SupernodalThreshold::FORCE_SIMPLICIAL), ("faer's choice", SupernodalThreshold::AUTO)] } else { Vec::new() };
    for (label, threshold) in variants {
        let params = LuSymbolicParams { supernodal_flop_ratio_threshold: threshold, ..Default::default() };
        let t0 = Instant::now();
        let lu = factorize_symbolic_lu(tan.symbolic, params).expect("symbolic");
        let symbolic = t0.elapsed().as_secs_f64() * 1e3;
        let req = lu.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()).or(lu.solve_in_place_scratch::<f64>(1, Par::Seq));
        let mut scratch = MemBuffer::new(req);
        let mut numeric = NumericLu::new();
        let mat = SparseColMatRef::new(tan.symbolic, tan.values);
        let (mut factor, mut solve) = (0.0, 0.0);
        for _ in 0..rounds {
            let t0 = Instant::now();
            lu.factorize_numeric_lu(&mut numeric, mat, Par::Seq, MemStack::new(&mut scratch), Default::default()).expect("numeric");
            let t1 = Instant::now();
            rhs.copy_from_slice(&r);
            LuRef::new_unchecked(&lu, &numeric).solve_in_place_with_conj(Conj::No, MatMut::from_column_major_slice_mut(&mut rhs, n, 1), Par::Seq, MemStack::new(&mut scratch));
            (factor, solve) = (factor + (t1 - t0).as_secs_f64(), solve + t1.elapsed().as_secs_f64());
        }
        println!("  {label:22} symbolic {symbolic:6.2} ms, factorize {:6.3} ms, solve {:6.3} ms", factor * 1e3 / rounds as f64, solve * 1e3 / rounds as f64);
    }
    let mut lu = wearsim::solver::SparseLu::default();
    let t0 = Instant::now();
    for _ in 0..rounds {
        lu.factorize(tan.version, tan.symbolic, tan.values, tan.border).expect("factorize");
        rhs.copy_from_slice(&r);
        lu.solve_in_place(&mut rhs).expect("solve");
    }
    println!("  {:22} factorize + solve {:6.3} ms (the solver's, relaxed supernodes)", "SparseLu", t0.elapsed().as_secs_f64() * 1e3 / rounds as f64);
}

/// Cost of one mixed Q1/P0 element (4 Gauss points, finite-strain J2), elastic and plastic, with
/// and without the tangent.
fn element_kernel() {
    use nalgebra::Vector2;
    use wearsim::fe::quadrature::Q4Geometry;
    use wearsim::fe::solid::{solid_q4, Formulation, Vector8};
    use wearsim::material::{J2Plasticity, PlasticState};
    let geo = Q4Geometry::new(&[Vector2::new(0.0, 0.0), Vector2::new(0.49, 0.0), Vector2::new(0.49, 0.33), Vector2::new(0.0, 0.33)]).expect("element");
    let material = J2Plasticity::default();
    let history = [PlasticState::default(); 4];
    let reps = 200_000;
    println!("mixed Q1/P0 element, finite-strain J2 (4 Gauss points):");
    for (label, stretch) in [("elastic", 1e-4), ("plastic", 2e-2)] {
        let u = Vector8::from_fn(|i, _| if i % 2 == 0 { stretch * [0.0, 0.49, 0.49, 0.0][i / 2] } else { -0.3 * stretch * [0.0, 0.0, 0.33, 0.33][i / 2] });
        for with_tangent in [false, true] {
            let t0 = Instant::now();
            let mut sum = 0.0;
            for _ in 0..reps {
                let out = solid_q4(Formulation::MixedQ1P0, &material, &geo, &u, &history, with_tangent).expect("element");
                sum += out.residual[2] + out.tangent[(2, 2)];
            }
            let plastic = solid_q4(Formulation::MixedQ1P0, &material, &geo, &u, &history, false).expect("element").points[0].plastic;
            println!("  {label:8} (yields: {plastic:5}), tangent {with_tangent:5}: {:7.3} us  (checksum {sum:.6e})", t0.elapsed().as_secs_f64() * 1e6 / reps as f64);
        }
    }
}

/// Cost of one mortar segment's kinematics: plain values, first derivatives over its 16
/// coordinates, and second derivatives over 8 (rigid slave, smoothed master: the BUT die) or 16.
fn mortar_kernel() {
    use wearsim::dual::{Dual, Dual2, Scalar};
    use wearsim::contact::mortar::{mortar_segment, Topology, MORTAR_COORDS};
    // A rigid slave segment (0.5 mm) above a smoothed master segment (0.45 mm), both with neighbours.
    let x: [f64; MORTAR_COORDS] = [-0.5, 0.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.01, 0.6, -1e-4, 0.15, -1e-4, 1.05, -2e-4, -0.3, 0.0];
    let u = [0.0; MORTAR_COORDS];
    let un = [0.0; MORTAR_COORDS];
    let topology = Topology { slave_neighbours: [true, true], free_ends: [false, false], master_neighbours: [true, true], smooth_master: true, slave_normals: None };
    let reps = 20_000;
    let time = |label: &str, f: &mut dyn FnMut() -> f64| {
        let t0 = Instant::now();
        let mut sum = 0.0;
        for _ in 0..reps {
            sum += f();
        }
        println!("  {label:40} {:8.2} us  (checksum {sum:.6e})", t0.elapsed().as_secs_f64() * 1e6 / reps as f64);
    };
    println!("mortar segment kinematics (3 Gauss points, Hermite master); vectorized with {}:", wearsim::simd::extensions());
    time("f64", &mut || mortar_segment::<f64>(&x, &u, &un, &topology).map_or(0.0, |r| r.gap[0]));
    time("first order, 16 coordinates", &mut || {
        let ud: [Dual<MORTAR_COORDS>; MORTAR_COORDS] = std::array::from_fn(|i| Dual::variable(u[i], i));
        mortar_segment(&x, &ud, &un, &topology).map_or(0.0, |r| r.gap[0].eps.iter().sum())
    });
    // The checksums read the derivatives, so that none of their arithmetic can be left out.
    time("second order, 8 coordinates", &mut || {
        let ud: [Dual2<8, 36>; MORTAR_COORDS] = std::array::from_fn(|i| if i >= 8 { Dual2::variable(u[i], i - 8) } else { Scalar::from(u[i]) });
        mortar_segment(&x, &ud, &un, &topology).map_or(0.0, |r| (0..8).map(|i| r.gap[0].grad[i] + (0..8).map(|j| r.gap[0].hessian(i, j)).sum::<f64>()).sum())
    });
    time("second order, 16 coordinates", &mut || {
        let ud: [Dual2<16, 136>; MORTAR_COORDS] = std::array::from_fn(|i| Dual2::variable(u[i], i));
        mortar_segment(&x, &ud, &un, &topology).map_or(0.0, |r| (0..16).map(|i| r.gap[0].grad[i] + (0..16).map(|j| r.gap[0].hessian(i, j)).sum::<f64>()).sum())
    });
    // The two kinds of the BUT run: the die (rigid slave with its profile's normals, so a Hermite
    // slave, over the smoothed sheet: 8 seeds) and the blank holder on the sheet (two deformable
    // bodies, chord master, all but slave node a seeded: 10).
    let unit = |x: f64, y: f64| [x / (x * x + y * y).sqrt(), y / (x * x + y * y).sqrt()];
    let die = Topology { slave_normals: Some([unit(0.02, -1.0), unit(-0.03, -1.0)]), ..topology };
    // The kernels as plain functions, so that they can be inlined into the vectorized copy.
    #[inline(always)]
    fn die_seeds(u: &[f64; MORTAR_COORDS]) -> [Dual2<8, 36>; MORTAR_COORDS] {
        std::array::from_fn(|i| if i >= 8 { Dual2::variable(u[i], i - 8) } else { Scalar::from(u[i]) })
    }
    #[inline(always)]
    fn die_kernel(x: &[f64; MORTAR_COORDS], u: &[f64; MORTAR_COORDS], un: &[f64; MORTAR_COORDS], die: &Topology) -> f64 {
        wearsim::contact::mortar::mortar_segment_fixed_slave(x, &die_seeds(u), un, die).map_or(0.0, |r| checksum(&r.gap[0].grad, &|i, j| r.gap[0].hessian(i, j), 8))
    }
    // The same segment through the kernel for any slave (before 2026-12-25 the die's).
    #[inline(always)]
    fn die_kernel_general(x: &[f64; MORTAR_COORDS], u: &[f64; MORTAR_COORDS], un: &[f64; MORTAR_COORDS], die: &Topology) -> f64 {
        mortar_segment(x, &die_seeds(u), un, die).map_or(0.0, |r| checksum(&r.gap[0].grad, &|i, j| r.gap[0].hessian(i, j), 8))
    }
    #[inline(always)]
    fn holder_kernel(x: &[f64; MORTAR_COORDS], u: &[f64; MORTAR_COORDS], un: &[f64; MORTAR_COORDS], holder: &Topology) -> f64 {
        let ud: [Dual2<10, 55>; MORTAR_COORDS] = std::array::from_fn(|i| match wearsim::contact::mortar_pair::ALL_BUT_A.iter().position(|f| *f == i) {
            Some(k) => Dual2::variable(u[i], k),
            None => Scalar::from(u[i]),
        });
        mortar_segment(x, &ud, un, holder).map_or(0.0, |r| checksum(&r.gap[0].grad, &|i, j| r.gap[0].hessian(i, j), 10))
    }
    #[inline(always)]
    fn checksum(g: &[f64], h: &dyn Fn(usize, usize) -> f64, n: usize) -> f64 {
        (0..n).map(|i| g[i] + (0..n).map(|j| h(i, j)).sum::<f64>()).sum::<f64>()
    }
    time("second order, 8: the BUT die", &mut || die_kernel(&x, &u, &un, &die));
    let holder = Topology { smooth_master: false, ..topology };
    time("second order, 10: the BUT blank holder", &mut || holder_kernel(&x, &u, &un, &holder));
    // What the contact pairs run: the same kernels compiled for the CPU's vector extensions.
    time("  the BUT die, vectorized", &mut || wearsim::simd::vectorized(#[inline(always)] || die_kernel(&x, &u, &un, &die)));
    time("  the BUT die, general kernel, vectorized", &mut || wearsim::simd::vectorized(#[inline(always)] || die_kernel_general(&x, &u, &un, &die)));
    time("  the BUT blank holder, vectorized", &mut || wearsim::simd::vectorized(#[inline(always)] || holder_kernel(&x, &u, &un, &holder)));
}
