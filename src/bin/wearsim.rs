//! wearsim command line: runs scenarios natively and writes CSV, ParaView and PNG results.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use wearsim::output::plot::{line_plot, Series};
use wearsim::output::{CsvHistory, PvdSeries};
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
    },
}

const SCENARIOS: &[(&str, &str)] = &[("strip-bending", "cantilever strip 100 x 10 mm in plastic bending (solid solver demo)")];

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::List => {
            for (name, what) in SCENARIOS {
                println!("{name:16} {what}");
            }
            Ok(())
        }
        Command::Run { scenario, out } => match scenario.as_str() {
            "strip-bending" => run_strip_bending(&out.join("strip-bending")),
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
