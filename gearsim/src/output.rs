//! Shared pieces of the subcommands: the error type, parameter loading and file writers.

use gearsim::plot::PlotError;
use geartrain::params::{GearTrainParams, ParamError};
use std::io::Write;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Everything a subcommand can fail with; every variant says which input or file is at fault.
#[derive(Debug, Error)]
pub enum CliError {
    /// The parameter set is invalid (`context` names the command-line options that built it).
    #[error("invalid parameters ({context}): {source}")]
    Params { context: String, source: ParamError },
    /// A command-line option has a value outside its allowed range or combination.
    #[error("option `{option}` = {value}: {reason}")]
    Option {
        option: String,
        value: String,
        reason: String,
    },
    /// A file or directory could not be written.
    #[error("cannot write `{path}`: {message}")]
    Write { path: PathBuf, message: String },
    /// A chart could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
}

impl CliError {
    /// Exit code (the policy of `gearsim --help`): 2 for bad input (options, parameters, output folder), 1 for a
    /// chart that could not be drawn.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Params { .. } | CliError::Option { .. } | CliError::Write { .. } => 2,
            CliError::Plot(_) => 1,
        }
    }
}

/// The parameter set: the paper's defaults, or the file given with `--params`.
pub fn load_params(path: Option<&Path>) -> Result<GearTrainParams, CliError> {
    match path {
        None => Ok(GearTrainParams::default()),
        Some(p) => GearTrainParams::load(p).map_err(|source| CliError::Params {
            context: format!("--params {}", p.display()),
            source,
        }),
    }
}

fn write_error(path: &Path, e: impl std::fmt::Display) -> CliError {
    CliError::Write {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Creates the `--out` folder `dir` (and its parents) if needed.
pub fn ensure_dir(dir: &Path) -> Result<(), CliError> {
    std::fs::create_dir_all(dir).map_err(|e| CliError::Option {
        option: "--out".into(),
        value: dir.display().to_string(),
        reason: format!(
            "cannot create the output folder ({e}); give a folder that can be created and written"
        ),
    })
}

/// Writes a CSV file: one header line, then one line per row (values in shortest round-trip form).
pub fn write_csv(
    path: &Path,
    header: &[&str],
    rows: impl Iterator<Item = Vec<f64>>,
) -> Result<(), CliError> {
    let file = std::fs::File::create(path).map_err(|e| write_error(path, e))?;
    let mut w = std::io::BufWriter::new(file);
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        let line: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
        text.push_str(&line.join(","));
        text.push('\n');
    }
    w.write_all(text.as_bytes())
        .and_then(|()| w.flush())
        .map_err(|e| write_error(path, e))
}

/// Writes pretty-printed JSON.
pub fn write_json(path: &Path, value: &serde_json::Value) -> Result<(), CliError> {
    let text = serde_json::to_string_pretty(value).map_err(|e| write_error(path, e))?;
    std::fs::write(path, text + "\n").map_err(|e| write_error(path, e))
}
