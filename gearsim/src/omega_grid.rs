//! The Ω_I grids of the reproduce study's sweeps.

use crate::cli_error::{CliError, invalid};
use geartrain::analysis::sweep::ParameterRange;

/// An Ω_I grid START … 2.5 in steps of STEP.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub start: f64,
    pub step: f64,
}

impl Grid {
    /// The grid of an explicit `--omega-step` / `--variant-step`: from 0.01.
    pub fn from_step(step: f64) -> Self {
        Self { start: 0.01, step }
    }

    /// "START:2.5:STEP".
    pub fn text(&self) -> String {
        format!("{}:2.5:{}", self.start, self.step)
    }
}

/// Ω_I values of a reproduce sweep over `grid` (validated by the caller), and their text.
pub fn omega_grid(flag: &str, grid: Grid) -> Result<(Vec<f64>, String), CliError> {
    let text = grid.text();
    let omegas = ParameterRange::parse(flag, &text)
        .and_then(|r| r.values(flag))
        .map_err(|e| invalid(flag, grid.step, &e.to_string()))?;
    Ok((omegas, text))
}
