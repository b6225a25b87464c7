//! Titled cartesian axes shared by the analysis charts: one place for fonts, margins and label areas.

use super::PlotError;
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::ops::Range;
use std::path::Path;

/// Chart size class: a full figure or one panel of a multi-panel figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AxesStyle {
    Figure,
    Panel,
}

/// A chart context on f64 × f64 axes.
pub type Axes<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The backend error of a chart, with its title and file.
pub fn backend_error(title: &str, path: &Path, e: &dyn std::fmt::Display) -> PlotError {
    PlotError::Backend {
        title: title.to_string(),
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Builds titled axes over `x` × `y` on `area` and draws the mesh with the axis labels.
#[allow(clippy::too_many_arguments)]
pub fn draw_axes<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    style: AxesStyle,
    title: &str,
    labels: (&str, &str),
    x: Range<f64>,
    y: Range<f64>,
    y_format: Option<&dyn Fn(&f64) -> String>,
    path: &Path,
) -> Result<Axes<'a, DB>, PlotError> {
    let (caption, tick, desc, margin, x_area, y_area) = match style {
        AxesStyle::Figure => (28, 18, 22, 20, 55, 90),
        AxesStyle::Panel => (22, 15, 17, 12, 45, 75),
    };
    let err = |e: &dyn std::fmt::Display| backend_error(title, path, e);
    let mut ctx = ChartBuilder::on(area)
        .caption(title, ("sans-serif", caption))
        .margin(margin)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area)
        .build_cartesian_2d(x, y)
        .map_err(|e| err(&e))?;
    let mut mesh = ctx.configure_mesh();
    mesh.x_desc(labels.0)
        .y_desc(labels.1)
        .label_style(("sans-serif", tick))
        .axis_desc_style(("sans-serif", desc));
    if let Some(f) = y_format {
        mesh.y_label_formatter(f);
    }
    mesh.draw().map_err(|e| err(&e))?;
    Ok(ctx)
}
