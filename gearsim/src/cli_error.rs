//! The one error type of every subcommand and its exit codes (the policy of `gearsim --help`): bad input and a
//! run that stopped early (diverged, samples so far written) → 2; an internal or unexpected failure → 1.

use gearsim::plot::PlotError;
use geartrain::analysis::gear_point::GearPointError;
use geartrain::dynamics::DynamicsError;
use geartrain::params::ParamError;
use std::path::PathBuf;
use thiserror::Error;

/// Why a subcommand failed; every variant names the input or file at fault.
#[derive(Debug, Error)]
pub enum CliError {
    /// A command-line value is outside its allowed range or combination.
    #[error("invalid value for {name}: {value} (allowed: {allowed})")]
    InvalidArgument {
        name: String,
        value: String,
        allowed: String,
    },
    /// The parameter set is invalid (names the parameter, the value and the range); `context` names the
    /// command-line options or the figure case that built it.
    #[error("{}{source}", context.as_ref().map_or(String::new(), |c| format!("invalid parameters ({c}): ")))]
    Params {
        context: Option<String>,
        source: ParamError,
    },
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
            | CliError::Params { .. }
            | CliError::Unwritable { .. }
            | CliError::Diverged { .. } => 2,
            CliError::Plot(_) | CliError::Model(_) => 1,
        }
    }

    /// A [`CliError::Params`] that names the options which built the parameter set.
    pub fn params_in(context: impl Into<String>, source: ParamError) -> Self {
        CliError::Params {
            context: Some(context.into()),
            source,
        }
    }
}

impl From<ParamError> for CliError {
    fn from(source: ParamError) -> Self {
        CliError::Params {
            context: None,
            source,
        }
    }
}

impl From<GearPointError> for CliError {
    /// A rejected Ω_I or parameter set is bad input (exit 2); anything else is a model failure (exit 1).
    fn from(e: GearPointError) -> Self {
        match e {
            GearPointError::BadOmega { omega } => invalid("Omega_I", omega, "finite and > 0"),
            GearPointError::Dynamics(DynamicsError::Params(p)) => p.into(),
            other => CliError::Model(other.to_string()),
        }
    }
}

/// Checks `--divergence-bound` (the |u| that stops a run as diverged): finite and > 0.
pub fn check_divergence_bound(bound: f64) -> Result<(), CliError> {
    if bound.is_finite() && bound > 0.0 {
        Ok(())
    } else {
        Err(invalid("--divergence-bound", bound, "finite and > 0"))
    }
}

/// An [`CliError::InvalidArgument`] for `name` = `value`.
pub fn invalid(name: &str, value: impl ToString, allowed: &str) -> CliError {
    CliError::InvalidArgument {
        name: name.to_string(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}
