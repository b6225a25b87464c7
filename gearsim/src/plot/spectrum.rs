//! Amplitude spectrum with its identified lines labelled (the paper's Figs 7, 10 and 12 spectrum panels).

use super::axes::{AxesStyle, backend_error, draw_axes};
use super::{PlotError, finite_range};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// A labelled line marker: drawn at `x` with its label above the bar.
#[derive(Debug, Clone, PartialEq)]
pub struct LineMarker {
    pub label: String,
    /// Position on the chart's x axis (Hz or orders, as the chart).
    pub x: f64,
    /// Amplitude at the marker.
    pub amplitude: f64,
}

/// A spectrum chart: bars of amplitude against frequency, and the labelled lines.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectrumChart {
    pub title: String,
    /// e.g. "frequency [Hz]" or "frequency / f_I".
    pub x_label: String,
    pub y_label: String,
    pub x: Vec<f64>,
    pub amplitude: Vec<f64>,
    /// Upper end of the x axis (`None`: the last bin).
    pub x_max: Option<f64>,
    pub markers: Vec<LineMarker>,
}

/// Draws `chart` into an existing drawing area (a panel of a larger figure).
pub fn draw_spectrum_on<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &SpectrumChart,
    path: &Path,
) -> Result<(), PlotError> {
    if chart.x.len() != chart.amplitude.len() {
        return Err(PlotError::LengthMismatch {
            title: chart.title.clone(),
            series: "amplitude".into(),
            x_len: chart.x.len(),
            y_len: chart.amplitude.len(),
        });
    }
    let no_data = || PlotError::NoData {
        title: chart.title.clone(),
    };
    let x_max = chart
        .x_max
        .unwrap_or_else(|| chart.x.last().copied().unwrap_or(1.0));
    let visible = || {
        chart
            .x
            .iter()
            .zip(&chart.amplitude)
            .filter(move |(x, a)| **x <= x_max && a.is_finite())
    };
    let (_, a_max) = finite_range(visible().map(|(_, a)| *a)).ok_or_else(no_data)?;
    let x_min = chart.x.first().copied().unwrap_or(0.0);
    let err = |e: &dyn std::fmt::Display| backend_error(&chart.title, path, e);
    let y_format = |v: &f64| format!("{v:.2e}");
    let mut ctx = draw_axes(
        area,
        AxesStyle::Panel,
        &chart.title,
        (&chart.x_label, &chart.y_label),
        x_min..x_max,
        0.0..a_max * 1.18,
        Some(&y_format),
        path,
    )?;
    let blue = RGBColor(31, 119, 180);
    ctx.draw_series(
        visible().map(|(x, a)| PathElement::new(vec![(*x, 0.0), (*x, *a)], blue.stroke_width(1))),
    )
    .map_err(|e| err(&e))?;
    let red = RGBColor(214, 39, 40);
    for m in chart
        .markers
        .iter()
        .filter(|m| m.x >= x_min && m.x <= x_max && m.amplitude.is_finite())
    {
        ctx.draw_series(std::iter::once(Circle::new(
            (m.x, m.amplitude),
            4,
            red.filled(),
        )))
        .map_err(|e| err(&e))?;
        ctx.draw_series(std::iter::once(Text::new(
            m.label.clone(),
            (m.x, m.amplitude + 0.05 * a_max),
            ("sans-serif", 15).into_font().color(&red),
        )))
        .map_err(|e| err(&e))?;
    }
    Ok(())
}

/// Draws `chart` to a 1200 × 700 PNG at `path`.
pub fn draw_spectrum(chart: &SpectrumChart, path: &Path) -> Result<(), PlotError> {
    let root = BitMapBackend::new(path, (1200, 700)).into_drawing_area();
    root.fill(&WHITE)
        .map_err(|e| backend_error(&chart.title, path, &e))?;
    draw_spectrum_on(&root, chart, path)?;
    root.present()
        .map_err(|e| backend_error(&chart.title, path, &e))
}
