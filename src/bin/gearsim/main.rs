//! `gearsim`: the command-line front end of the GearTrain library. One file per subcommand; `output.rs` holds the
//! shared file helpers and the error type. Bad input prints a message naming the offending value and exits with
//! code 2 (clap's own usage errors use the same code).

mod figures;
mod output;
mod stiffness;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Multistage gear train with tooth crack and flash temperature: analysis tools.
#[derive(Debug, Parser)]
#[command(name = "gearsim", version, about)]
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
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Stiffness(args) => stiffness::run(&args),
        Command::Figures(args) => figures::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("gearsim: error: {e}");
            ExitCode::from(2)
        }
    }
}
