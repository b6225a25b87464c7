//! PNG drawing helpers over `plotters`: small, reusable chart descriptions that the CLI and the examples fill in.
//!
//! Every chart has a title, axis labels with units and a legend. Drawing never panics on bad data: empty series,
//! non-finite values and degenerate ranges are handled or reported as [`PlotError`].

pub mod axes;
pub mod bifurcation;
pub mod campbell;
pub mod layout;
pub mod lines;
pub mod response;
pub mod spectrum;

pub use lines::{LegendPosition, LineChart, draw_line_chart};

use std::path::PathBuf;
use thiserror::Error;

/// Errors of the drawing helpers.
#[derive(Debug, Error)]
pub enum PlotError {
    /// Nothing finite to draw.
    #[error("chart `{title}`: no finite data points to draw")]
    NoData { title: String },
    /// A series has x and y columns of different lengths.
    #[error("chart `{title}`, series `{series}`: {x_len} x values but {y_len} y values")]
    LengthMismatch {
        title: String,
        series: String,
        x_len: usize,
        y_len: usize,
    },
    /// The drawing backend failed (fonts, file system).
    #[error("chart `{title}` could not be drawn to `{path}`: {message}")]
    Backend {
        title: String,
        path: PathBuf,
        message: String,
    },
}

/// One named curve: x and y columns of equal length, in the units of the chart's axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend entry.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
}

impl Series {
    /// A series from a label and two columns.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
        }
    }
}

/// Smallest and largest finite value of an iterator, widened when degenerate so that an axis can be drawn.
pub(crate) fn finite_range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return None;
    }
    if hi - lo > 1e-12 * hi.abs().max(lo.abs()) {
        Some((lo, hi))
    } else {
        let pad = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        Some((lo - pad, hi + pad))
    }
}
