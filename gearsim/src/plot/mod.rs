//! PNG drawing helpers over `plotters`: small, reusable chart descriptions that the CLI and the examples fill in.
//!
//! Every chart has a title, axis labels with units and a legend. Drawing never panics on bad data: empty series,
//! non-finite values and degenerate ranges are handled or reported as [`PlotError`].

pub mod axes;
pub mod bifurcation;
pub mod boundary_errors;
pub mod campbell;
pub mod layout;
pub mod lines;
pub mod response;
pub mod spectrum;
pub mod trend;

pub use lines::{LegendPosition, LineChart, draw_line_chart};

use plotters::prelude::BitMapBackend;
use plotters::style::FontStyle;
use std::path::{Path, PathBuf};
use std::sync::Once;
use thiserror::Error;

/// DejaVu Sans (its licence: `gearsim/assets/fonts/LICENSE-DejaVu.txt`), embedded so that drawing text needs no
/// system font library (plotters' `ab_glyph` backend instead of fontconfig and freetype).
const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the embedded font under the family name the charts ask for ("sans-serif"), once per process. A font
/// that failed to register shows up as the backend error of the first text drawn.
fn register_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// A PNG canvas of `size` pixels at `path`, with the embedded font registered.
pub(crate) fn bitmap(path: &Path, size: (u32, u32)) -> BitMapBackend<'_> {
    register_font();
    BitMapBackend::new(path, size)
}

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
