//! wearsim command line: runs scenarios natively and writes CSV, ParaView and PNG results.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use wearsim::contact::NodeRef;
use wearsim::model::Model;
use wearsim::output::plot::{line_plot, mesh_plot, Series};
use wearsim::output::{CsvHistory, PvdSeries};
use wearsim::output::NodalField;
use wearsim::scenarios::bending_under_tension::{self, BendingUnderTensionConfig};
use wearsim::scenarios::cutting::{self, CuttingConfig, TOOLS};
use wearsim::scenarios::draw_bead::{self, DrawBeadConfig, ROLLERS};
use wearsim::scenarios::sliding_block::{self, SlidingBlockConfig};
use wearsim::scenarios::strip_bending::{self, StripBending};
use wearsim::solver::{NewtonSettings, NewtonSolver, StepControl, Stepper};

#[derive(Parser)]
#[command(name = "wearsim", version, about = "Finite-element frictional contact with tool wear")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the scenarios.
    List,
    /// Run a scenario and write its results.
    Run {
        scenario: String,
        /// Output folder.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Override a value of the scenario's resource file, e.g. `--set contact.friction.mu0=0.12`
        /// (dotted path into the JSON; the value is parsed as JSON, else taken as a string).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
}

const SCENARIOS: &[(&str, &str)] = &[
    ("sliding-block", "report 3.1: block pressed on a rigid plane and pulled 90 mm (resources/sliding_block.json)"),
    ("bending-under-tension", "report 3.2: strip pulled 30 mm over a die corner under a blank holder (resources/bending_under_tension.json)"),
    ("draw-bead", "report 3.3: strip bent by three fixed rollers 6.35 mm deep, then drawn 20 mm (resources/draw_bead.json)"),
    ("cutting", "report 3.4: sheet 0.5 mm thick sheared 0.1 mm deep between a punch and a die 0.05 mm apart (resources/cutting.json)"),
    ("strip-bending", "cantilever strip 100 x 10 mm in plastic bending (solid solver demo)"),
];

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::List => {
            for (name, what) in SCENARIOS {
                println!("{name:16} {what}");
            }
            Ok(())
        }
        Command::Run { scenario, out, set } => match scenario.as_str() {
            "strip-bending" if set.is_empty() => run_strip_bending(&out.join("strip-bending")),
            "strip-bending" => Err("strip-bending takes no --set".into()),
            "sliding-block" => run_sliding_block(&out.join("sliding-block"), &set),
            "bending-under-tension" => run_bending_under_tension(&out.join("bending-under-tension"), &set),
            "draw-bead" => run_draw_bead(&out.join("draw-bead"), &set),
            "cutting" => run_cutting(&out.join("cutting"), &set),
            other => Err(format!("unknown scenario '{other}' (see `wearsim list`)")),
        },
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("wearsim: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run_strip_bending(dir: &std::path::Path) -> Result<(), String> {
    let params = StripBending::default();
    let (mut model, loaded) = strip_bending::build(&params).map_err(|e| e.to_string())?;
    let mut pvd = PvdSeries::new(dir, "strip").map_err(|e| e.to_string())?;
    let mut history = RunHistory::create(dir, &["time", "tip_displacement_mm", "reaction_N_per_mm", "newton_iterations", "max_eps_p"])?;
    let mut solver = NewtonSolver::new(NewtonSettings::default());
    let mut stepper = Stepper::new(StepControl { initial_increment: 0.05, max_increment: 0.05, ..Default::default() });
    let mut curve = vec![(0.0, 0.0)];
    pvd.write_step(0.0, &model, &[]).map_err(|e| e.to_string())?;
    stepper
        .advance(&mut model, &mut solver, 1.0, |m, rec| {
            let tip = rec.time * params.tip_displacement;
            let force = -m.reaction(&loaded, 1);
            let max_ep = m.points().iter().flatten().map(|p| p.eps_p).fold(0.0, f64::max);
            curve.push((tip, force));
            history.push(vec![rec.time, tip, force, rec.newton.iterations as f64, max_ep]);
            history.check(pvd.write_step(rec.time, m, &[]));
            println!("t = {:.3}  tip {:6.3} mm  force {:9.3} N/mm  {} Newton iterations  max eps_p {:.4}", rec.time, tip, force, rec.newton.iterations, max_ep);
        })
        .map_err(|e| e.to_string())?;
    history.finish()?;
    let png = dir.join("force_displacement.png");
    line_plot(&png, "Cantilever strip, plastic bending", "tip displacement [mm]", "reaction [N/mm]", &[Series { label: "wearsim Q1/P0", points: &curve }], (800, 600))
        .map_err(|e| e.to_string())?;
    println!("wrote {}, {} and {}", dir.join("history.csv").display(), pvd.pvd_path().display(), png.display());
    Ok(())
}

/// A run's history: each increment's row into history.csv as it comes and kept for the plots,
/// and the first error of any file written on the way, reported once the run is over (the
/// solver's callback cannot fail).
struct RunHistory {
    csv: CsvHistory,
    rows: Vec<Vec<f64>>,
    failure: Option<String>,
}

impl RunHistory {
    fn create(dir: &std::path::Path, header: &[&str]) -> Result<Self, String> {
        Ok(RunHistory { csv: CsvHistory::create(&dir.join("history.csv"), header).map_err(|e| e.to_string())?, rows: Vec::new(), failure: None })
    }

    fn push(&mut self, row: Vec<f64>) {
        let written = self.csv.push(&row);
        self.check(written);
        self.rows.push(row);
    }

    /// Keeps the first error of a file written during the run.
    fn check<T, E: std::fmt::Display>(&mut self, written: Result<T, E>) {
        if let Err(e) = written {
            self.failure.get_or_insert(e.to_string());
        }
    }

    /// The rows, or the first error.
    fn finish(self) -> Result<Vec<Vec<f64>>, String> {
        match self.failure {
            Some(e) => Err(e),
            None => Ok(self.rows),
        }
    }
}

/// A progress bar in 1000 ticks of the load parameter (drawn on a terminal only).
fn progress() -> ProgressBar {
    let bar = ProgressBar::new(1000);
    bar.set_style(ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {percent:>3}% {msg}").expect("template").progress_chars("=> "));
    bar
}

fn tick(bar: &ProgressBar, end: f64, time: f64, message: String) {
    bar.set_position((1000.0 * time / end).round().clamp(0.0, 1000.0) as u64);
    bar.set_message(message);
}

/// Deformed elements, their mean equivalent plastic strain, the rigid tools as polylines.
struct DeformedMesh {
    quads: Vec<[(f64, f64); 4]>,
    eps_p: Vec<f64>,
    tools: Vec<Vec<(f64, f64)>>,
}

fn deformed_mesh(m: &Model) -> DeformedMesh {
    let quads = m.mesh.elements.iter().map(|e| e.map(|n| {
        let x = m.current_position(n);
        (x.x, x.y)
    })).collect();
    let eps_p = m.points().iter().map(|p| p.iter().map(|g| g.eps_p).sum::<f64>() / 4.0).collect();
    // Each tool as the chain of its segments' start nodes and the last end (a closed roller
    // ends where it starts).
    let tools = m.rigid_tools.iter().enumerate().map(|(i, tool)| {
        let chain = tool.segments.iter().map(|s| s[0]).chain(tool.segments.last().map(|s| s[1]));
        chain.map(|k| {
            let x = m.node_position(NodeRef::Rigid { tool: i, node: k });
            (x.x, x.y)
        }).collect()
    }).collect();
    DeformedMesh { quads, eps_p, tools }
}

/// Reads a scenario's resource file with `--set` overrides applied.
fn scenario_json(file: &str, overrides: &[String]) -> Result<serde_json::Value, String> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources").join(file);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut doc: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    apply_overrides(&mut doc, overrides)?;
    Ok(doc)
}

/// Applies `key=value` overrides (dotted paths) to a JSON document.
fn apply_overrides(doc: &mut serde_json::Value, overrides: &[String]) -> Result<(), String> {
    for o in overrides {
        let (key, value) = o.split_once('=').ok_or_else(|| format!("--set {o}: expected KEY=VALUE"))?;
        let value: serde_json::Value = serde_json::from_str(value).unwrap_or_else(|_| serde_json::Value::String(value.into()));
        let pointer = format!("/{}", key.replace('.', "/"));
        let slot = doc.pointer_mut(&pointer).ok_or_else(|| format!("--set {o}: no key '{key}' in the scenario file"))?;
        *slot = value;
    }
    Ok(())
}

fn run_sliding_block(dir: &std::path::Path, overrides: &[String]) -> Result<(), String> {
    let doc = scenario_json("sliding_block.json", overrides)?;
    let config: SlidingBlockConfig = serde_json::from_value(doc).map_err(|e| format!("sliding_block.json: {e}"))?;
    let mut sb = sliding_block::build(&config).map_err(|e| e.to_string())?;
    let n_slave = sb.layout.slave_nodes.len();
    let mut header: Vec<String> = ["time", "pull_displacement_mm", "pulling_reaction_N_per_mm", "normal_reaction_N_per_mm", "mu_avg", "max_penetration_mm", "newton_iterations"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for field in ["alpha", "slip", "wear", "status"] {
        header.extend((1..=n_slave).map(|i| format!("{field}[{i}]")));
    }
    let header_refs: Vec<&str> = header.iter().map(|s| s.as_str()).collect();
    let mut pvd = PvdSeries::new(dir, "sliding_block").map_err(|e| e.to_string())?;
    let mut history = RunHistory::create(dir, &header_refs)?;
    let slave_nodes = sb.layout.slave_nodes.clone();
    let bar = progress();
    let (mut increments, mut iterations) = (0, 0);
    sb.run(|m, o, rec| {
        increments += 1;
        iterations += rec.newton.iterations;
        tick(&bar, 2.0, o.time, format!("increment {increments}, {iterations} Newton iterations, pull {:.2} mm, F {:.3} N/mm", o.pull_displacement, o.pulling_reaction));
        // Contact fields on the slave nodes, zero elsewhere.
        let n_nodes = m.mesh.nodes.len();
        let mut fields = vec![vec![0.0; n_nodes]; 5];
        for (st, n) in o.nodes.iter().zip(&slave_nodes) {
            for (f, v) in fields.iter_mut().zip([st.t_n, st.alpha, st.slip, st.wear, st.status.code()]) {
                f[*n] = v;
            }
        }
        let names = ["contact_pressure", "alpha", "slip", "wear", "contact_status"];
        let extra: Vec<NodalField> = names.iter().zip(&fields).map(|(name, v)| NodalField { name, components: 1, values: v }).collect();
        history.check(pvd.write_step(o.time, m, &extra));
        let mut row = vec![o.time, o.pull_displacement, o.pulling_reaction, o.normal_reaction, o.mu_avg, o.max_penetration, rec.newton.iterations as f64];
        row.extend(o.nodes.iter().map(|n| n.alpha));
        row.extend(o.nodes.iter().map(|n| n.slip));
        row.extend(o.nodes.iter().map(|n| n.wear));
        row.extend(o.nodes.iter().map(|n| n.status.code()));
        history.push(row);
    })
    .map_err(|e| e.to_string())?;
    bar.finish();
    let rows = history.finish()?;
    let curve = |col: usize| rows.iter().filter(|r| r[0] >= 1.0).map(|r| (r[1], r[col])).collect::<Vec<_>>();
    let png = dir.join("pulling_reaction.png");
    line_plot(&png, "Sliding block: pulling reaction", "pull displacement [mm]", "pulling reaction [N/mm]", &[Series { label: "wearsim", points: &curve(2) }], (800, 600))
        .map_err(|e| e.to_string())?;
    let png_mu = dir.join("mu_avg.png");
    line_plot(&png_mu, "Sliding block: average friction coefficient", "pull displacement [mm]", "mu_avg [-]", &[Series { label: "wearsim", points: &curve(4) }], (800, 600))
        .map_err(|e| e.to_string())?;
    let DeformedMesh { quads, eps_p, tools } = deformed_mesh(&sb.model);
    let png_mesh = dir.join("deformed_mesh.png");
    let w = config.block_width;
    let x_end = config.slide_distance + w;
    mesh_plot(&png_mesh, "Sliding block: equivalent plastic strain", &quads, &eps_p, &tools, (x_end - 1.5 * w, x_end + 0.5 * w, -1.0, config.block_height + 1.0), (800, 600)).map_err(|e| e.to_string())?;
    println!("wrote {}, {}, {}, {} and {}", dir.join("history.csv").display(), pvd.pvd_path().display(), png.display(), png_mu.display(), png_mesh.display());
    Ok(())
}

fn run_bending_under_tension(dir: &std::path::Path, overrides: &[String]) -> Result<(), String> {
    let doc = scenario_json("bending_under_tension.json", overrides)?;
    let config: BendingUnderTensionConfig = serde_json::from_value(doc).map_err(|e| format!("bending_under_tension.json: {e}"))?;
    let mut but = bending_under_tension::build(&config).map_err(|e| e.to_string())?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let header = ["time", "pull_mm", "pulling_reaction_N_per_mm", "back_tension_N_per_mm", "mu_avg", "blank_holder_normal_force_N_per_mm", "max_penetration_mm", "newton_iterations"];
    let mut history = RunHistory::create(dir, &header)?;
    let mut pvd = PvdSeries::new(dir, "bending_under_tension").map_err(|e| e.to_string())?;
    let mut die_pvd = PvdSeries::new(dir, "die").map_err(|e| e.to_string())?;
    // The die's slave nodes are its tool nodes, in order.
    let die_tool = match but.model.contacts()[but.layout.die_pair].slaves[0].node {
        NodeRef::Rigid { tool, .. } => tool,
        NodeRef::Mesh(_) => return Err("the die pair's slaves are not a rigid tool".into()),
    };
    // A VTU about every 1 mm of pull (and at the end of phase 1).
    let every = (config.pull_steps as f64 / config.pull_distance.max(1e-9)).ceil().max(1.0) as usize;
    let bh_nodes: Vec<usize> = but.model.contacts()[but.layout.blank_holder_pair].slaves.iter().filter_map(|s| match s.node {
        wearsim::contact::NodeRef::Mesh(n) => Some(n),
        wearsim::contact::NodeRef::Rigid { .. } => None,
    }).collect();
    let bar = progress();
    let (mut increments, mut iterations) = (0usize, 0usize);
    let result = but.run(|m, o, rec| {
        increments += 1;
        iterations += rec.newton.iterations;
        tick(&bar, 2.0, o.time, format!("increment {increments}, {iterations} Newton iterations, pull {:.2} mm, F2 {:.1} N/mm", o.pull_displacement, o.pulling_reaction));
        let row = vec![o.time, o.pull_displacement, o.pulling_reaction, o.back_tension, o.mu_avg, o.blank_holder_normal_force, o.max_penetration, rec.newton.iterations as f64];
        history.push(row);
        if increments % every == 0 || (o.time - 1.0).abs() < 1e-12 {
            // Blank holder contact pressure and wear on its nodes (the die is rigid).
            let n_nodes = m.mesh.nodes.len();
            let (mut pressure, mut wear) = (vec![0.0; n_nodes], vec![0.0; n_nodes]);
            for (st, n) in o.blank_holder.iter().zip(&bh_nodes) {
                pressure[*n] = st.t_n;
                wear[*n] = st.wear;
            }
            let extra = [NodalField { name: "contact_pressure", components: 1, values: &pressure }, NodalField { name: "wear", components: 1, values: &wear }];
            history.check(pvd.write_step(o.time, m, &extra));
            // The die surface with its contact pressure, slip and wear.
            let die = &m.rigid_tools[die_tool];
            let nodes: Vec<(f64, f64)> = (0..die.nodes.len()).map(|k| {
                let x = m.node_position(NodeRef::Rigid { tool: die_tool, node: k });
                (x.x, x.y)
            }).collect();
            let field = |f: fn(&wearsim::contact::ContactPointState) -> f64| o.die.iter().map(f).collect::<Vec<f64>>();
            let (p, slip, w) = (field(|s| s.t_n), field(|s| s.slip), field(|s| s.wear));
            let die_fields = [NodalField { name: "contact_pressure", components: 1, values: &p }, NodalField { name: "slip", components: 1, values: &slip }, NodalField { name: "wear", components: 1, values: &w }];
            history.check(die_pvd.write_polyline_step(o.time, &nodes, &die_fields));
        }
    });
    bar.finish();
    result.map_err(|e| e.to_string())?;
    let rows = history.finish()?;
    let o = but.outputs();
    let curve = |col: usize| rows.iter().filter(|r| r[0] > 1.0).map(|r| (r[1], r[col])).collect::<Vec<_>>();
    let png = dir.join("pulling_reaction.png");
    line_plot(&png, "Bending under tension: forces", "pull [mm]", "force [N/mm]", &[Series { label: "pulling force F2", points: &curve(2) }, Series { label: "back tension (flat section)", points: &curve(3) }], (800, 600))
        .map_err(|e| e.to_string())?;
    let png_mu = dir.join("mu_avg.png");
    line_plot(&png_mu, "Bending under tension: average friction coefficient", "pull [mm]", "mu_avg [-]", &[Series { label: "wearsim", points: &curve(4) }], (800, 600)).map_err(|e| e.to_string())?;
    let die: Vec<(f64, f64)> = but.layout.die_s.iter().zip(&o.die).map(|(s, st)| (*s, st.wear)).collect();
    let bh: Vec<(f64, f64)> = but.layout.blank_holder_x.iter().zip(&o.blank_holder).map(|(x, st)| (*x, st.wear)).collect();
    let png_die = dir.join("die_wear.png");
    line_plot(&png_die, "Die wear (K/H sum t_N gamma) at the end", "s along the die from the corner's lower end [mm]", "wear [mm]", &[Series { label: "die", points: &die }], (800, 600)).map_err(|e| e.to_string())?;
    let png_bh = dir.join("blank_holder_wear.png");
    line_plot(&png_bh, "Blank holder wear at the end", "x [mm] (corner at 0)", "wear [mm]", &[Series { label: "blank holder", points: &bh }], (800, 600)).map_err(|e| e.to_string())?;
    let mut wear_csv = CsvHistory::create(&dir.join("wear_profiles.csv"), &["tool_0_die_1_blank_holder", "position_mm", "wear_mm"]).map_err(|e| e.to_string())?;
    for (tool, profile) in [(0.0, &die), (1.0, &bh)] {
        for (x, w) in profile.iter() {
            wear_csv.push(&[tool, *x, *w]).map_err(|e| e.to_string())?;
        }
    }
    let DeformedMesh { quads, eps_p, tools } = deformed_mesh(&but.model);
    let png_mesh = dir.join("deformed_mesh.png");
    let r = config.die_radius;
    mesh_plot(&png_mesh, "Bending under tension: equivalent plastic strain", &quads, &eps_p, &tools, (-3.0 * r, 2.5 * r, -3.0 * r, 1.5 * r), (800, 600)).map_err(|e| e.to_string())?;
    println!("{increments} increments, {iterations} Newton iterations; final F2 {:.2} N/mm, back tension {:.2} N/mm", o.pulling_reaction, o.back_tension);
    println!("wrote {}, {} (sheet and blank holder), {} (die surface), wear_profiles.csv and PNGs (forces, mu_avg, die and blank holder wear, deformed mesh) in {}", dir.join("history.csv").display(), pvd.pvd_path().display(), die_pvd.pvd_path().display(), dir.display());
    Ok(())
}

/// Report §3.3: history CSV, the strip's VTU series, the rollers' wear maps at the end of phase 1
/// and at steps 50, 100, 150 and 200 of phase 2 (the report's figures 3.3.4), plots.
fn run_draw_bead(dir: &std::path::Path, overrides: &[String]) -> Result<(), String> {
    let doc = scenario_json("draw_bead.json", overrides)?;
    let config: DrawBeadConfig = serde_json::from_value(doc).map_err(|e| format!("draw_bead.json: {e}"))?;
    let mut dbs = draw_bead::build(&config).map_err(|e| e.to_string())?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let header = ["time", "bead_mm", "draw_mm", "drawing_force_N_per_mm", "clamping_force_N_per_mm", "left_lower_fx", "left_lower_fy", "right_lower_fx", "right_lower_fy", "mu_avg", "max_penetration_mm", "newton_iterations"];
    let mut history = RunHistory::create(dir, &header)?;
    let mut pvd = PvdSeries::new(dir, "draw_bead").map_err(|e| e.to_string())?;
    // Wear maps where the report shows them: end of phase 1, then every 50 of the draw steps.
    let snapshots: Vec<f64> = std::iter::once(1.0).chain([50, 100, 150, 200].iter().map(|k| 1.0 + *k as f64 / 200.0)).collect();
    let mut maps: Vec<(f64, [Vec<f64>; 3])> = Vec::new();
    let bar = progress();
    let (mut increments, mut iterations) = (0usize, 0usize);
    let result = dbs.run(|m, o, rec| {
        increments += 1;
        iterations += rec.newton.iterations;
        tick(&bar, 2.0, o.time, format!("increment {increments}, {iterations} Newton iterations, bead {:.2} mm, draw {:.2} mm, F_D {:.1} N/mm", o.bead_displacement, o.draw_displacement, o.pulling_reaction));
        let [l, _, r] = o.roller_forces;
        let row = vec![o.time, o.bead_displacement, o.draw_displacement, o.pulling_reaction, o.clamping_force(), l.x, l.y, r.x, r.y, o.mu_avg, o.max_penetration, rec.newton.iterations as f64];
        history.push(row);
        if snapshots.iter().any(|t| (o.time - t).abs() < 1e-9) {
            maps.push((o.time, o.rollers.each_ref().map(|states| states.iter().map(|s| s.wear).collect())));
        }
        if increments % 10 == 0 {
            history.check(pvd.write_step(o.time, m, &[]));
        }
    });
    bar.finish();
    result.map_err(|e| e.to_string())?;
    let rows = history.finish()?;
    let o = dbs.outputs();
    let curve = |col: usize| rows.iter().filter(|r| r[0] > 1.0).map(|r| (r[2], r[col])).collect::<Vec<_>>();
    line_plot(&dir.join("forces.png"), "Draw bead: drawing and clamping force", "draw [mm]", "force [N/mm]", &[Series { label: "drawing force F_D", points: &curve(3) }, Series { label: "clamping force F_C", points: &curve(4) }], (800, 600)).map_err(|e| e.to_string())?;
    let mut wear_csv = CsvHistory::create(&dir.join("wear_maps.csv"), &["time", "draw_step", "roller_1_left_2_upper_3_right", "angle_deg", "wear_mm"]).map_err(|e| e.to_string())?;
    for (t, wear) in &maps {
        for (k, w) in wear.iter().enumerate() {
            for (angle, v) in dbs.layout.angles[k].iter().zip(w) {
                wear_csv.push(&[*t, ((t - 1.0) * 200.0).round(), (k + 1) as f64, *angle, *v]).map_err(|e| e.to_string())?;
            }
        }
    }
    for (k, name) in ROLLERS.iter().enumerate() {
        let points: Vec<(String, Vec<(f64, f64)>)> = maps.iter().map(|(t, w)| {
            let label = if *t <= 1.0 { "end of phase 1".to_string() } else { format!("draw step {}", ((t - 1.0) * 200.0).round()) };
            (label, dbs.layout.angles[k].iter().copied().zip(w[k].iter().copied()).collect())
        }).collect();
        let series: Vec<Series> = points.iter().map(|(label, p)| Series { label, points: p }).collect();
        line_plot(&dir.join(format!("wear_{name}.png")), &format!("Wear of the {} roller", name.replace('_', " ")), "angle on the roller [deg, counter-clockwise from +x]", "wear [mm]", &series, (800, 600)).map_err(|e| e.to_string())?;
    }
    let DeformedMesh { quads, eps_p, tools } = deformed_mesh(&dbs.model);
    let r = config.roller_radius;
    let half = 0.5 * config.lower_roller_spacing;
    mesh_plot(&dir.join("deformed_mesh.png"), "Draw bead: equivalent plastic strain", &quads, &eps_p, &tools, (-half - 3.0 * r, half + 3.0 * r, -2.5 * r, 2.5 * r), (900, 500)).map_err(|e| e.to_string())?;
    println!("{increments} increments, {iterations} Newton iterations; final F_D {:.2} N/mm, F_C {:.2} N/mm", o.pulling_reaction, o.clamping_force());
    println!("wrote {}, {}, wear_maps.csv and PNGs (forces, wear of each roller, deformed mesh) in {}", dir.join("history.csv").display(), pvd.pvd_path().display(), dir.display());
    Ok(())
}

/// Report §3.4: history CSV (punch force against travel, the shear estimate beside it), the
/// sheet's VTU series (equivalent plastic strain and plastic ratio among its cell fields), the
/// tools' wear maps at the end, plots and the deformed mesh in the cutting zone.
fn run_cutting(dir: &std::path::Path, overrides: &[String]) -> Result<(), String> {
    let doc = scenario_json("cutting.json", overrides)?;
    let config: CuttingConfig = serde_json::from_value(doc).map_err(|e| format!("cutting.json: {e}"))?;
    let mut cut = cutting::build(&config).map_err(|e| e.to_string())?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let header = ["time", "punch_travel_mm", "punch_force_N_per_mm", "punch_lateral_force_N_per_mm", "shear_zone_eps_p", "shear_estimate_N_per_mm", "mu_avg", "max_penetration_mm", "min_jacobian_ratio", "newton_iterations", "hold_down_force_N_per_mm"];
    let mut history = RunHistory::create(dir, &header)?;
    let mut pvd = PvdSeries::new(dir, "cutting").map_err(|e| e.to_string())?;
    let bar = progress();
    let (mut increments, mut iterations) = (0usize, 0usize);
    let result = cut.run(|m, o, rec| {
        increments += 1;
        iterations += rec.newton.iterations;
        tick(&bar, 1.0, o.time, format!("increment {increments}, {iterations} Newton iterations, travel {:.4} mm, punch force {:.1} N/mm", o.punch_travel, o.punch_force));
        let eps = cutting::shear_zone_plastic_strain(m, &config);
        let estimate = cutting::shear_estimate(&config, eps, o.punch_travel);
        let row = vec![o.time, o.punch_travel, o.punch_force, o.punch_lateral_force, eps, estimate, o.mu_avg, o.max_penetration, o.min_jacobian_ratio, rec.newton.iterations as f64, -o.pad_force.y];
        history.push(row);
        if increments % 10 == 0 {
            history.check(pvd.write_step(o.time, m, &[]));
        }
    });
    bar.finish();
    result.map_err(|e| e.to_string())?;
    let rows = history.finish()?;
    let o = cut.outputs();
    let curve = |col: usize| rows.iter().map(|r| (r[1], r[col])).collect::<Vec<_>>();
    line_plot(&dir.join("punch_force.png"), "Cutting: punch force", "punch travel [mm]", "force [N/mm]", &[Series { label: "punch force", points: &curve(2) }, Series { label: "shear estimate k (t - travel)", points: &curve(5) }, Series { label: "lateral force on the punch", points: &curve(3) }], (800, 600)).map_err(|e| e.to_string())?;
    let mut wear_csv = CsvHistory::create(&dir.join("wear_maps.csv"), &["tool_0_punch_1_die", "distance_from_edge_mm", "wear_mm", "wear_measure_N_per_mm"]).map_err(|e| e.to_string())?;
    let mut maps = Vec::new();
    for (k, states) in o.tools_states.iter().enumerate() {
        let d = &cut.layout.edge_distance[k];
        for (s, st) in d.iter().zip(states) {
            wear_csv.push(&[k as f64, *s, st.wear, st.wear_measure]).map_err(|e| e.to_string())?;
        }
        // The zone the sheet touches: 0.4 mm of face, the flank.
        maps.push(d.iter().zip(states).filter(|(s, _)| **s > -0.4).map(|(s, st)| (*s, st.wear)).collect::<Vec<_>>());
    }
    let series: Vec<Series> = TOOLS.iter().zip(&maps).map(|(name, p)| Series { label: name, points: p }).collect();
    line_plot(&dir.join("wear.png"), "Cutting: tool wear at the end (negative: face, positive: flank)", "distance from the cutting edge along the tool [mm]", "wear [mm]", &series, (800, 600)).map_err(|e| e.to_string())?;
    let DeformedMesh { quads, eps_p, tools } = deformed_mesh(&cut.model);
    let xc = 0.5 * config.sheet_length;
    let t = config.sheet_thickness;
    mesh_plot(&dir.join("deformed_mesh.png"), "Cutting zone: equivalent plastic strain", &quads, &eps_p, &tools, (xc - 1.2 * t, xc + 1.2 * t, -0.5 * t, 1.5 * t), (900, 750)).map_err(|e| e.to_string())?;
    println!("{increments} increments, {iterations} Newton iterations; punch force {:.2} N/mm at {:.3} mm of travel, lateral {:.2} N/mm, smallest det F {:.3}", o.punch_force, o.punch_travel, o.punch_lateral_force, o.min_jacobian_ratio);
    println!("wrote {}, {}, wear_maps.csv and PNGs (punch force, wear, deformed mesh) in {}", dir.join("history.csv").display(), pvd.pvd_path().display(), dir.display());
    Ok(())
}
