//! Errors of the analysis subcommands and their exit codes (the policy of `gearsim --help`): bad input and a run
//! that stopped early (diverged, samples so far written) → 2; an internal or unexpected failure → 1.

use gearsim::plot::PlotError;
use geartrain::analysis::gear_point::GearPointError;
use geartrain::dynamics::DynamicsError;
use geartrain::params::ParamError;
use std::path::PathBuf;
use thiserror::Error;

/// Why an analysis subcommand failed.
#[derive(Debug, Error)]
pub enum CliError {
    /// A command-line value is outside its allowed range.
    #[error("invalid value for {name}: {value} (allowed: {allowed})")]
    InvalidArgument {
        name: String,
        value: String,
        allowed: String,
    },
    /// The parameter set is invalid (names the parameter, the value and the range).
    #[error("{0}")]
    Params(#[from] ParamError),
    /// An output folder or file cannot be written.
    #[error("cannot write {what} `{path}`: {message}")]
    Unwritable {
        what: &'static str,
        path: PathBuf,
        message: String,
    },
    /// A figure could not be drawn.
    #[error("{0}")]
    Plot(#[from] PlotError),
    /// The model or the solver failed to set up.
    #[error("{0}")]
    Model(String),
    /// The run diverged; the samples up to `tau` were written.
    #[error(
        "the run diverged at tau = {tau:.6} ({reason}); the {samples} samples up to that time were written to `{path}`"
    )]
    Diverged {
        tau: f64,
        reason: String,
        samples: usize,
        path: PathBuf,
    },
}

impl CliError {
    /// Exit code: 2 for bad input (arguments, parameters, output folder) and for a run that stopped early
    /// (diverged: its samples so far are written); 1 for an internal failure (figure, model or solver setup).
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::InvalidArgument { .. }
            | CliError::Params(_)
            | CliError::Unwritable { .. }
            | CliError::Diverged { .. } => 2,
            CliError::Plot(_) | CliError::Model(_) => 1,
        }
    }
}

impl From<GearPointError> for CliError {
    /// A rejected Ω_I or parameter set is bad input (exit 2); anything else is a model failure (exit 1).
    fn from(e: GearPointError) -> Self {
        match e {
            GearPointError::BadOmega { omega } => invalid("Omega_I", omega, "finite and > 0"),
            GearPointError::Dynamics(DynamicsError::Params(p)) => CliError::Params(p),
            other => CliError::Model(other.to_string()),
        }
    }
}

/// An `InvalidArgument` for `name` = `value`.
/// Checks `--divergence-bound` (the |u| that stops a run as diverged): finite and > 0.
pub fn check_divergence_bound(bound: f64) -> Result<(), CliError> {
    if bound.is_finite() && bound > 0.0 {
        Ok(())
    } else {
        Err(invalid("--divergence-bound", bound, "finite and > 0"))
    }
}

pub fn invalid(name: &str, value: impl ToString, allowed: &str) -> CliError {
    CliError::InvalidArgument {
        name: name.to_string(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}
