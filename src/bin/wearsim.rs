//! wearsim command line: runs scenarios natively and writes CSV, ParaView and PNG results.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use wearsim::output::plot::{line_plot, Series};
use wearsim::output::{CsvHistory, PvdSeries};
use wearsim::output::NodalField;
use wearsim::scenarios::sliding_block::{self, SlidingBlockConfig};
use wearsim::scenarios::strip_bending::{self, StripBending};
use wearsim::solver::{NewtonSettings, NewtonSolver, StepControl, Stepper};

#[derive(Parser)]
#[command(name = "wearsim", about = "Finite-element frictional contact with tool wear")]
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
    let mut csv = CsvHistory::create(&dir.join("history.csv"), &["time", "tip_displacement_mm", "reaction_N_per_mm", "newton_iterations", "max_eps_p"])
        .map_err(|e| e.to_string())?;
    let mut solver = NewtonSolver::new(NewtonSettings::default());
    let mut stepper = Stepper::new(StepControl { initial_increment: 0.05, max_increment: 0.05, ..Default::default() });
    let mut curve = vec![(0.0, 0.0)];
    let mut failure = None;
    pvd.write_step(0.0, &model, &[]).map_err(|e| e.to_string())?;
    stepper
        .advance(&mut model, &mut solver, 1.0, |m, rec| {
            let tip = rec.time * params.tip_displacement;
            let force = -m.reaction(&loaded, 1);
            let max_ep = m.points().iter().flatten().map(|p| p.eps_p).fold(0.0, f64::max);
            curve.push((tip, force));
            let written = csv
                .push(&[rec.time, tip, force, rec.newton.iterations as f64, max_ep])
                .and_then(|_| pvd.write_step(rec.time, m, &[]).map(|_| ()));
            if let Err(e) = written {
                failure.get_or_insert(e.to_string());
            }
            println!("t = {:.3}  tip {:6.3} mm  force {:9.3} N/mm  {} Newton iterations  max eps_p {:.4}", rec.time, tip, force, rec.newton.iterations, max_ep);
        })
        .map_err(|e| e.to_string())?;
    if let Some(e) = failure {
        return Err(e);
    }
    let png = dir.join("force_displacement.png");
    line_plot(&png, "Cantilever strip, plastic bending", "tip displacement [mm]", "reaction [N/mm]", &[Series { label: "wearsim Q1/P0", points: &curve }], (800, 600))
        .map_err(|e| e.to_string())?;
    println!("wrote {}, {} and {}", dir.join("history.csv").display(), pvd.pvd_path().display(), png.display());
    Ok(())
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
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/sliding_block.json");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut doc: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    apply_overrides(&mut doc, overrides)?;
    let config: SlidingBlockConfig = serde_json::from_value(doc).map_err(|e| format!("{}: {e}", path.display()))?;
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
    let mut csv = CsvHistory::create(&dir.join("history.csv"), &header_refs).map_err(|e| e.to_string())?;
    let mut rows = Vec::new();
    let slave_nodes = sb.layout.slave_nodes.clone();
    let mut failure = None;
    sb.run(|m, o, rec| {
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
        if let Err(e) = pvd.write_step(o.time, m, &extra) {
            failure.get_or_insert(e.to_string());
        }
        let mut row = vec![o.time, o.pull_displacement, o.pulling_reaction, o.normal_reaction, o.mu_avg, o.max_penetration, rec.newton.iterations as f64];
        row.extend(o.nodes.iter().map(|n| n.alpha));
        row.extend(o.nodes.iter().map(|n| n.slip));
        row.extend(o.nodes.iter().map(|n| n.wear));
        row.extend(o.nodes.iter().map(|n| n.status.code()));
        rows.push(row);
        println!("t = {:.4}  pull {:7.3} mm  F = {:8.4} N/mm  mu_avg {:.5}  {} Newton iterations", o.time, o.pull_displacement, o.pulling_reaction, o.mu_avg, rec.newton.iterations);
    })
    .map_err(|e| e.to_string())?;
    if let Some(e) = failure {
        return Err(e);
    }
    for row in &rows {
        csv.push(row).map_err(|e| e.to_string())?;
    }
    let curve = |col: usize| rows.iter().filter(|r| r[0] >= 1.0).map(|r| (r[1], r[col])).collect::<Vec<_>>();
    let png = dir.join("pulling_reaction.png");
    line_plot(&png, "Sliding block: pulling reaction", "pull displacement [mm]", "pulling reaction [N/mm]", &[Series { label: "wearsim", points: &curve(2) }], (800, 600))
        .map_err(|e| e.to_string())?;
    let png_mu = dir.join("mu_avg.png");
    line_plot(&png_mu, "Sliding block: average friction coefficient", "pull displacement [mm]", "mu_avg [-]", &[Series { label: "wearsim", points: &curve(4) }], (800, 600))
        .map_err(|e| e.to_string())?;
    println!("wrote {}, {}, {} and {}", dir.join("history.csv").display(), pvd.pvd_path().display(), png.display(), png_mu.display());
    Ok(())
}
