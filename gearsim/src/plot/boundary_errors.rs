//! Boundary errors as grouped bars: one panel per case, one group per boundary of the paper's regime map, one bar
//! per reading (ours − paper in Ω_I); a one-sided boundary is drawn pale, a boundary without counterpart gets
//! no bar and an "n/a" mark.

use super::axes::backend_error;
use super::{PlotError, finite_range};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One reading's error at every boundary of a panel: `Some((ours − paper, one_sided))`, or `None` (not found).
#[derive(Debug, Clone, PartialEq)]
pub struct ReadingErrors {
    pub label: String,
    pub errors: Vec<Option<(f64, bool)>>,
}

/// One case: its boundaries (axis labels) and the readings' errors at them.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryErrorPanel {
    pub title: String,
    pub boundaries: Vec<String>,
    pub readings: Vec<ReadingErrors>,
}

/// The panels under one title.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryErrorChart {
    pub title: String,
    pub panels: Vec<BoundaryErrorPanel>,
}

/// The colours of the readings, in order (repeated beyond six).
pub const READING_COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
];

/// Opacity of a one-sided boundary's bar.
const ONE_SIDED_OPACITY: f64 = 0.35;

/// Width of all the bars of one group, in boundary spacings.
const GROUP_WIDTH: f64 = 0.8;

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &BoundaryErrorPanel,
    path: &Path,
) -> Result<(), PlotError> {
    for r in &panel.readings {
        if r.errors.len() != panel.boundaries.len() {
            return Err(PlotError::LengthMismatch {
                title: panel.title.clone(),
                series: r.label.clone(),
                x_len: panel.boundaries.len(),
                y_len: r.errors.len(),
            });
        }
    }
    let values = panel
        .readings
        .iter()
        .flat_map(|r| r.errors.iter().flatten().map(|e| e.0))
        .chain([0.0]);
    let (lo, hi) = finite_range(values).ok_or_else(|| PlotError::NoData {
        title: panel.title.clone(),
    })?;
    let pad = 0.1 * (hi - lo);
    let (y0, y1) = (lo - pad, hi + pad);
    let n = panel.boundaries.len();
    let err = |e: &dyn std::fmt::Display| backend_error(&panel.title, path, e);
    let labels = panel.boundaries.clone();
    let mut ctx = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), y0..y1)
        .map_err(|e| err(&e))?;
    ctx.configure_mesh()
        .disable_x_mesh()
        .x_labels(n.max(1))
        .x_label_formatter(&|x| {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < labels.len() {
                labels[i as usize].clone()
            } else {
                String::new()
            }
        })
        .y_desc("ours - paper [Omega_I]")
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()
        .map_err(|e| err(&e))?;
    ctx.draw_series(LineSeries::new(
        [(-0.5, 0.0), (n as f64 - 0.5, 0.0)],
        BLACK.stroke_width(1),
    ))
    .map_err(|e| err(&e))?;
    let k = panel.readings.len().max(1) as f64;
    let width = GROUP_WIDTH / k;
    for (j, reading) in panel.readings.iter().enumerate() {
        let colour = READING_COLOURS[j % READING_COLOURS.len()];
        let left = |i: usize| i as f64 - GROUP_WIDTH / 2.0 + j as f64 * width;
        ctx.draw_series(reading.errors.iter().enumerate().filter_map(|(i, e)| {
            let (value, one_sided) = (*e)?;
            let style = if one_sided {
                colour.mix(ONE_SIDED_OPACITY).filled()
            } else {
                colour.filled()
            };
            Some(Rectangle::new(
                [(left(i), 0.0), (left(i) + 0.9 * width, value)],
                style,
            ))
        }))
        .map_err(|e| err(&e))?
        .label(reading.label.clone())
        .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], colour.filled()));
        ctx.draw_series(reading.errors.iter().enumerate().filter_map(|(i, e)| {
            e.is_none().then(|| {
                Text::new(
                    "n/a",
                    (left(i), 0.05 * (y1 - y0)),
                    ("sans-serif", 13).into_font().color(&colour),
                )
            })
        }))
        .map_err(|e| err(&e))?;
    }
    ctx.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| err(&e))?;
    Ok(())
}

/// Draws `chart` to a PNG at `path`: the panels one above the other, 1400 pixels wide, 360 high each.
pub fn draw_boundary_errors(chart: &BoundaryErrorChart, path: &Path) -> Result<(), PlotError> {
    let err = |e: &dyn std::fmt::Display| backend_error(&chart.title, path, e);
    if chart.panels.is_empty() {
        return Err(PlotError::NoData {
            title: chart.title.clone(),
        });
    }
    let rows = chart.panels.len();
    let root = super::bitmap(path, (1400, 60 + 360 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root
        .titled(&chart.title, ("sans-serif", 24))
        .map_err(|e| err(&e))?;
    let areas = root.split_evenly((rows, 1));
    for (panel, area) in chart.panels.iter().zip(&areas) {
        draw_panel(area, panel, path)?;
    }
    root.present().map_err(|e| err(&e))
}
