//! Shared arguments of the subcommands: the paper case, the parameter file, the crack override, Ω checks.

use crate::cli_error::{CliError, invalid};
use clap::{Args, ValueEnum};
use geartrain::analysis::cases::{CASE_C_CRACK_ANGLE_DEG, case_params};
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::params::{Crack, GearTrainParams};
use geartrain::valid::ValidParams;
use std::fmt;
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

impl fmt::Display for CaseArg {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            CaseArg::A => "A",
            CaseArg::B => "B",
            CaseArg::C => "C",
        })
    }
}

/// `--crack-q` / `--crack-nu`: a crack on one I1 tooth that replaces the case's (or the file's) crack.
#[derive(Args, Debug, Clone, Copy, Default)]
pub struct CrackArgs {
    /// Crack length q on one I1 tooth [mm]; replaces the case's crack (0 = healthy). Stage I only.
    #[arg(long, value_name = "MM", allow_negative_numbers = true)]
    pub crack_q: Option<f64>,
    /// Crack angle ν to the tooth centre line [deg], in (0, 90); 70 when only --crack-q is given. Alone it
    /// changes the angle of the case's crack (case C).
    #[arg(long, value_name = "DEG", allow_negative_numbers = true)]
    pub crack_nu: Option<f64>,
}

impl CrackArgs {
    /// Sets the crack of `params`; the parameter check (run by the caller) names a length or angle out of range.
    pub fn apply(&self, params: &mut GearTrainParams) -> Result<(), CliError> {
        match (self.crack_q, self.crack_nu, params.crack) {
            (Some(q), _, _) if !q.is_finite() => Err(invalid("--crack-q", q, "finite, >= 0 mm")),
            (_, Some(nu), _) if !nu.is_finite() => {
                Err(invalid("--crack-nu", nu, "0 < angle < 90 deg"))
            }
            (Some(q), _, _) if q == 0.0 => {
                params.crack = None;
                Ok(())
            }
            (Some(q), nu, _) => {
                params.crack = Some(Crack::from_mm_deg(q, nu.unwrap_or(CASE_C_CRACK_ANGLE_DEG)));
                Ok(())
            }
            (None, Some(nu), Some(crack)) => {
                params.crack = Some(Crack::from_mm_deg(crack.length * 1e3, nu));
                Ok(())
            }
            (None, Some(nu), None) => Err(invalid(
                "--crack-nu",
                nu,
                "only with --crack-q (the crack length in mm) or a cracked case (C)",
            )),
            (None, None, _) => Ok(()),
        }
    }

    /// The options as typed, for error contexts ("" when none).
    pub fn describe(&self) -> String {
        let mut text = String::new();
        if let Some(q) = self.crack_q {
            text.push_str(&format!(" --crack-q {q}"));
        }
        if let Some(nu) = self.crack_nu {
            text.push_str(&format!(" --crack-nu {nu}"));
        }
        text
    }
}

/// The parameter set: the paper's defaults, or the file given with `--params` (TOML or JSON).
pub fn load_params(file: Option<&Path>) -> Result<GearTrainParams, CliError> {
    match file {
        None => Ok(GearTrainParams::default()),
        Some(path) => GearTrainParams::load(path)
            .map_err(|e| CliError::params_in(format!("--params {}", path.display()), e)),
    }
}

/// The parameter set: `file` (TOML/JSON) or the defaults, set up as `case`, with `crack` applied, validated.
pub fn load_case_params(
    file: Option<&Path>,
    case: CaseArg,
    crack: &CrackArgs,
) -> Result<ValidParams, CliError> {
    let mut params = case_params(&load_params(file)?, case.reference());
    crack.apply(&mut params)?;
    // the checks that need the geometry run here, so the message names the file too
    ValidParams::new(params).map_err(|e| {
        let file = file.map(|f| format!("--params {} ", f.display()));
        let options = crack.describe();
        match (file, options.is_empty()) {
            (None, true) => e.into(),
            (file, _) => CliError::params_in(
                format!("{}--case {case}{options}", file.unwrap_or_default()),
                e,
            ),
        }
    })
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

/// The name of a paper case (`A`, `B`, `C`).
pub fn reference_name(case: ReferenceCase) -> &'static str {
    match case {
        ReferenceCase::A => "A",
        ReferenceCase::B => "B",
        ReferenceCase::C => "C",
    }
}
