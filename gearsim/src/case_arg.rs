//! Shared arguments of the analysis subcommands: the paper case, an optional parameter file, Ω checks.

use crate::cli_error::{CliError, invalid};
use clap::ValueEnum;
use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::params::GearTrainParams;
use std::path::Path;

/// The paper cases of MODEL.md §7, spelled `A|B|C` as in the docs; every `--case` argument sets
/// `ignore_case = true`, so `a|b|c` are accepted too.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CaseArg {
    /// Healthy, no flash temperature (Fig. 6a).
    #[value(name = "A")]
    A,
    /// Healthy, flash temperature (Fig. 6b).
    #[value(name = "B")]
    B,
    /// Flash temperature + crack q = 1.0 mm, ν = 70° (Fig. 11).
    #[value(name = "C")]
    C,
}

impl CaseArg {
    pub fn reference(self) -> ReferenceCase {
        match self {
            CaseArg::A => ReferenceCase::A,
            CaseArg::B => ReferenceCase::B,
            CaseArg::C => ReferenceCase::C,
        }
    }
}

/// The parameter set: `file` (TOML/JSON) or the defaults, set up as `case`, validated.
pub fn load_case_params(file: Option<&Path>, case: CaseArg) -> Result<GearTrainParams, CliError> {
    let base = match file {
        Some(path) => GearTrainParams::load(path)?,
        None => GearTrainParams::default(),
    };
    let params = case_params(&base, case.reference());
    params.validate()?;
    Ok(params)
}

/// Checks a dimensionless mesh frequency given on the command line.
pub fn check_omega(name: &str, omega: f64) -> Result<f64, CliError> {
    if omega.is_finite() && omega > 0.0 && omega <= 100.0 {
        Ok(omega)
    } else {
        Err(invalid(
            name,
            omega,
            "0 < Omega_I <= 100 (dimensionless stage-I mesh frequency)",
        ))
    }
}
