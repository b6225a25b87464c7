//! The paper's Fig. 7 layout for one operating point: time history, phase portrait, Poincaré map and spectrum in
//! four panels.

use super::axes::{AxesStyle, backend_error, draw_axes};
use super::spectrum::{SpectrumChart, draw_spectrum_on};
use super::{PlotError, finite_range};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// The data of the four panels.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponsePanels {
    pub title: String,
    /// Time axis of the time history and phase portrait (e.g. τ).
    pub time: Vec<f64>,
    /// Displacement (e.g. u_I).
    pub displacement: Vec<f64>,
    /// Velocity (e.g. du_I/dτ).
    pub velocity: Vec<f64>,
    /// Poincaré points (displacement, velocity).
    pub poincare: Vec<[f64; 2]>,
    /// Axis names: time, displacement, velocity.
    pub labels: [String; 3],
    /// The spectrum panel.
    pub spectrum: SpectrumChart,
}

/// Draws one x–y panel: a line (`as_line`) or dots.
fn draw_xy_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    labels: (&str, &str),
    x: &[f64],
    y: &[f64],
    as_line: bool,
    path: &Path,
) -> Result<(), PlotError> {
    let finite = || {
        x.iter()
            .zip(y)
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(|(a, b)| (*a, *b))
    };
    let no_data = || PlotError::NoData {
        title: title.to_string(),
    };
    let (x0, x1) = finite_range(finite().map(|p| p.0)).ok_or_else(no_data)?;
    let (y0, y1) = finite_range(finite().map(|p| p.1)).ok_or_else(no_data)?;
    let (px, py) = (0.03 * (x1 - x0), 0.05 * (y1 - y0));
    let err = |e: &dyn std::fmt::Display| backend_error(title, path, e);
    let (xr, yr) = ((x0 - px)..(x1 + px), (y0 - py)..(y1 + py));
    let mut ctx = draw_axes(area, AxesStyle::Panel, title, labels, xr, yr, None, path)?;
    let blue = RGBColor(31, 119, 180);
    if as_line {
        ctx.draw_series(LineSeries::new(finite(), blue.stroke_width(1)))
            .map_err(|e| err(&e))?;
    } else {
        ctx.draw_series(finite().map(|p| Circle::new(p, 2, RGBColor(214, 39, 40).filled())))
            .map_err(|e| err(&e))?;
    }
    Ok(())
}

/// Draws the four panels to a 1600 × 1100 PNG at `path`.
pub fn draw_response_panels(panels: &ResponsePanels, path: &Path) -> Result<(), PlotError> {
    let err = |e: &dyn std::fmt::Display| backend_error(&panels.title, path, e);
    let root = super::bitmap(path, (1600, 1100)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root
        .titled(&panels.title, ("sans-serif", 28))
        .map_err(|e| err(&e))?;
    let areas = root.split_evenly((2, 2));
    let [t, u, v] = [&panels.labels[0], &panels.labels[1], &panels.labels[2]];
    draw_xy_panel(
        &areas[0],
        "(a) time history",
        (t, u),
        &panels.time,
        &panels.displacement,
        true,
        path,
    )?;
    draw_xy_panel(
        &areas[1],
        "(b) phase portrait",
        (u, v),
        &panels.displacement,
        &panels.velocity,
        true,
        path,
    )?;
    let (px, py): (Vec<f64>, Vec<f64>) = panels.poincare.iter().map(|p| (p[0], p[1])).unzip();
    draw_xy_panel(&areas[2], "(c) Poincaré map", (u, v), &px, &py, false, path)?;
    draw_spectrum_on(&areas[3], &panels.spectrum, path)?;
    root.present().map_err(|e| err(&e))
}
