//! `gearsim`: the command-line front end of the GearTrain library. One file per subcommand; `cli_error.rs` holds
//! the error type of them all, `files.rs` the output folder and the CSV / JSON writers, `case_arg.rs` the shared
//! arguments and `units.rs` the physical scales of the figures. Exit codes follow [`EXIT_CODES`]: bad input prints a message naming the offending value
//! and exits with code 2 (clap's own usage errors use the same code), and so does a run that diverges, after
//! writing its samples so far.

mod bifurcation;
mod boundary_chart;
mod case_arg;
mod cli_error;
mod diagnose;
mod experiment;
mod export;
mod figures;
mod files;
mod modal;
mod omega_grid;
mod progress_bar;
mod progress_lines;
mod reproduce;
mod simulate;
mod stiffness;
mod te_phase_study;
mod units;
mod variants;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// The exit-code policy, shown by `gearsim --help`.
const EXIT_CODES: &str = "\
Exit codes:
  0  success (a bifurcation sweep succeeds even if some points diverged: they are recorded in
     diagnostics.csv and counted on stderr)
  2  bad input: an argument or parameter outside its allowed range (the message names it, its value
     and the range), a non-finite number, an Omega range with step <= 0, an output folder that cannot
     be written; or a run that stopped early because it diverged: the samples so far are written and
     the message gives the tau where it stopped and the reason
  1  an internal or unexpected failure (a figure that cannot be drawn, a model or solver failure)";

/// Multistage gear train with tooth crack and flash temperature: analysis tools.
#[derive(Debug, Parser)]
#[command(name = "gearsim", version, about, after_help = EXIT_CODES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Mesh stiffness and tribology table of one mesh: CSV, summary JSON and a PNG.
    Stiffness(stiffness::StiffnessArgs),
    /// The paper's stiffness figures (Fig. 3 and Fig. 4) as PNG plus the CSV behind each.
    Figures(figures::FiguresArgs),
    /// One operating point: time series, Poincaré section, spectrum and the Fig. 7 panels of u_I.
    Simulate(simulate::SimulateArgs),
    /// Bifurcation sweep over Omega_I with the regime of every point (Figs 6, 11).
    Bifurcation(bifurcation::BifurcationArgs),
    /// The paper's §4.2.1 experiment comparison: SI run at the motor speed, FFT of the stage-I acceleration.
    Experiment(experiment::ExperimentArgs),
    /// Condition indicators over a crack-length sweep: healthy bands and detection lengths per sensor (MODEL.md §15.4).
    Diagnose(diagnose::DiagnoseArgs),
    /// Linearised natural frequencies and the Campbell diagram.
    Modal(modal::ModalArgs),
    /// Parameters, model constants and mesh tables as JSON (for the SciPy peer in benches/).
    Export(export::ExportArgs),
    /// Every figure the model can make, and comparison.md against MODEL.md §7 (quick grid; --full for the study).
    Reproduce(reproduce::ReproduceArgs),
    /// The transmission-error phase readings (options.te_phase) on case A, the best held out on B and C.
    TePhaseStudy(te_phase_study::TePhaseStudyArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Stiffness(args) => stiffness::run(&args),
        Command::Figures(args) => figures::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Bifurcation(args) => bifurcation::run(&args),
        Command::Experiment(args) => experiment::run(&args),
        Command::Diagnose(args) => diagnose::run(&args),
        Command::Modal(args) => modal::run(&args),
        Command::Export(args) => export::run(&args),
        Command::Reproduce(args) => reproduce::run(&args),
        Command::TePhaseStudy(args) => te_phase_study::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gearsim: error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
