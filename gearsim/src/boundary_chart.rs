//! DIR/boundary_errors.png of `gearsim reproduce` and `gearsim te-phase-study`: the boundary errors of each
//! case's sweeps against MODEL.md §7, one bar per reading at every boundary of the paper's regime map.

use crate::cli_error::CliError;
use gearsim::plot::boundary_errors::{
    BoundaryErrorChart, BoundaryErrorPanel, ReadingErrors, draw_boundary_errors,
};
use geartrain::analysis::classify::RegimeFamily;
use geartrain::analysis::intervals::IntervalComparison;
use std::path::Path;

/// The axis name of a regime family.
fn short_name(family: RegimeFamily) -> &'static str {
    match family {
        RegimeFamily::Periodic => "P",
        RegimeFamily::QuasiPeriodic => "QP",
        RegimeFamily::TwoTQuasiPeriodic => "2T",
        RegimeFamily::Chaotic => "C",
        RegimeFamily::Diverged => "div",
    }
}

/// One case's panel: the boundaries of the first comparison (every comparison of a case has the reference's
/// boundaries, in order) and each reading's signed errors.
pub fn boundary_panel(
    title: &str,
    readings: &[(String, &IntervalComparison)],
) -> BoundaryErrorPanel {
    let boundaries = readings.first().map_or(Vec::new(), |(_, c)| {
        c.boundaries
            .iter()
            .map(|b| {
                format!(
                    "{}→{} {:.2}",
                    short_name(b.from),
                    short_name(b.to),
                    b.reference
                )
            })
            .collect()
    });
    let readings = readings
        .iter()
        .map(|(label, c)| ReadingErrors {
            label: label.clone(),
            errors: c
                .boundaries
                .iter()
                .map(|b| b.simulated.map(|s| (s - b.reference, b.one_sided)))
                .collect(),
        })
        .collect();
    BoundaryErrorPanel {
        title: title.to_string(),
        boundaries,
        readings,
    }
}

/// Draws the panels to `dir`/boundary_errors.png.
pub fn write_boundary_errors(
    dir: &Path,
    title: &str,
    panels: Vec<BoundaryErrorPanel>,
) -> Result<(), CliError> {
    let chart = BoundaryErrorChart {
        title: format!("{title} (pale: one-sided, a paper interval without counterpart)"),
        panels,
    };
    draw_boundary_errors(&chart, &dir.join("boundary_errors.png"))?;
    Ok(())
}
