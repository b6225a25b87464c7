//! Amplitude spectrum with its identified lines labelled (the paper's Figs 7, 10 and 12 spectrum panels).

use super::axes::{AxesStyle, backend_error, draw_axes};
use super::{PlotError, finite_range};
use geartrain::analysis::spectrum::IdentifiedLine;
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

/// The markers of the present lines among `lines`: at frequency / `x_unit` (1 for Hz, f_I for orders), at the raw
/// amplitude or, with `relative`, at the amplitude over the largest bin.
pub fn present_line_markers(
    lines: &[IdentifiedLine],
    x_unit: f64,
    relative: bool,
) -> Vec<LineMarker> {
    lines
        .iter()
        .filter(|l| l.present)
        .map(|l| LineMarker {
            label: l.label.into(),
            x: l.frequency / x_unit,
            amplitude: if relative {
                l.relative_amplitude
            } else {
                l.amplitude
            },
        })
        .collect()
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
    /// Amplitude on a logarithmic axis (the lowest [`LOG_DECADES`] decades below the largest bin), so that lines
    /// a thousandth of the largest one (the crack sidebands f_I ± f_d) are visible.
    pub log_amplitude: bool,
}

/// Decades shown below the largest bin on a logarithmic amplitude axis.
pub const LOG_DECADES: f64 = 7.0;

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
    // the value axis: the amplitude itself, or its decimal logarithm above a floor LOG_DECADES below the largest
    let log_floor = a_max.max(f64::MIN_POSITIVE).log10() - LOG_DECADES;
    let y_of = |a: f64| {
        if chart.log_amplitude {
            a.max(f64::MIN_POSITIVE).log10().max(log_floor)
        } else {
            a
        }
    };
    let (y_base, y_top, lift) = if chart.log_amplitude {
        (log_floor, y_of(a_max) + 0.6, 0.25)
    } else {
        (0.0, a_max * 1.18, 0.05 * a_max)
    };
    let x_min = chart.x.first().copied().unwrap_or(0.0);
    let err = |e: &dyn std::fmt::Display| backend_error(&chart.title, path, e);
    let linear_format = |v: &f64| format!("{v:.2e}");
    let log_format = |v: &f64| format!("1e{v:.0}");
    let y_format: &dyn Fn(&f64) -> String = if chart.log_amplitude {
        &log_format
    } else {
        &linear_format
    };
    let y_label = if chart.log_amplitude {
        format!("{} (log scale)", chart.y_label)
    } else {
        chart.y_label.clone()
    };
    let mut ctx = draw_axes(
        area,
        AxesStyle::Panel,
        &chart.title,
        (&chart.x_label, &y_label),
        x_min..x_max,
        y_base..y_top,
        Some(y_format),
        path,
    )?;
    let blue = RGBColor(31, 119, 180);
    ctx.draw_series(
        visible().map(|(x, a)| {
            PathElement::new(vec![(*x, y_base), (*x, y_of(*a))], blue.stroke_width(1))
        }),
    )
    .map_err(|e| err(&e))?;
    let red = RGBColor(214, 39, 40);
    for m in chart
        .markers
        .iter()
        .filter(|m| m.x >= x_min && m.x <= x_max && m.amplitude.is_finite())
    {
        ctx.draw_series(std::iter::once(Circle::new(
            (m.x, y_of(m.amplitude)),
            4,
            red.filled(),
        )))
        .map_err(|e| err(&e))?;
        ctx.draw_series(std::iter::once(Text::new(
            m.label.clone(),
            (m.x, y_of(m.amplitude) + lift),
            ("sans-serif", 15).into_font().color(&red),
        )))
        .map_err(|e| err(&e))?;
    }
    Ok(())
}

/// Draws `chart` to a 1200 × 700 PNG at `path`.
pub fn draw_spectrum(chart: &SpectrumChart, path: &Path) -> Result<(), PlotError> {
    let root = super::bitmap(path, (1200, 700)).into_drawing_area();
    root.fill(&WHITE)
        .map_err(|e| backend_error(&chart.title, path, &e))?;
    draw_spectrum_on(&root, chart, path)?;
    root.present()
        .map_err(|e| backend_error(&chart.title, path, &e))
}
