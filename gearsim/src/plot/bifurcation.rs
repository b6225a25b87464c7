//! Bifurcation diagram: section samples against the swept parameter, each point coloured by the regime the
//! classifier gave its parameter value (the paper's Figs 6 and 11, with the regimes computed rather than by eye),
//! optionally over the paper's regime intervals as pale bands in the same colours.

use super::axes::{AxesStyle, backend_error, draw_axes};
use super::{PlotError, finite_range};
use geartrain::analysis::classify::RegimeFamily;
use plotters::prelude::*;
use std::path::Path;

/// The diagram's data: one (parameter, sample, regime) triple per section point.
#[derive(Debug, Clone, PartialEq)]
pub struct BifurcationDiagram {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub points: Vec<(f64, f64, RegimeFamily)>,
}

/// A reference regime interval drawn as a pale band over the full height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    pub start: f64,
    pub end: f64,
    pub regime: RegimeFamily,
}

/// Opacity of a band's regime colour over white.
const BAND_OPACITY: f64 = 0.18;

/// Colour of a regime family (also used by the legend).
pub fn regime_colour(regime: RegimeFamily) -> RGBColor {
    match regime {
        RegimeFamily::Periodic => RGBColor(44, 160, 44),
        RegimeFamily::QuasiPeriodic => RGBColor(31, 119, 180),
        RegimeFamily::TwoTQuasiPeriodic => RGBColor(255, 127, 14),
        RegimeFamily::Chaotic => RGBColor(214, 39, 40),
        RegimeFamily::Diverged => RGBColor(0, 0, 0),
    }
}

const FAMILIES: [RegimeFamily; 5] = [
    RegimeFamily::Periodic,
    RegimeFamily::QuasiPeriodic,
    RegimeFamily::TwoTQuasiPeriodic,
    RegimeFamily::Chaotic,
    RegimeFamily::Diverged,
];

/// Draws the diagram to a 1400 × 800 PNG. Non-finite samples are skipped.
pub fn draw_bifurcation(diagram: &BifurcationDiagram, path: &Path) -> Result<(), PlotError> {
    draw(diagram, &[], "", path)
}

/// Draws the diagram over `bands` (each a pale band of its regime colour, in the legend as `band_label` and the
/// regime), to a 1400 × 800 PNG.
pub fn draw_bifurcation_over_bands(
    diagram: &BifurcationDiagram,
    bands: &[Band],
    band_label: &str,
    path: &Path,
) -> Result<(), PlotError> {
    draw(diagram, bands, band_label, path)
}

fn draw(
    diagram: &BifurcationDiagram,
    bands: &[Band],
    band_label: &str,
    path: &Path,
) -> Result<(), PlotError> {
    let finite = || {
        diagram
            .points
            .iter()
            .filter(|(x, y, _)| x.is_finite() && y.is_finite())
    };
    let no_data = || PlotError::NoData {
        title: diagram.title.clone(),
    };
    let (x0, x1) = finite_range(finite().map(|p| p.0)).ok_or_else(no_data)?;
    let (y0, y1) = finite_range(finite().map(|p| p.1)).ok_or_else(no_data)?;
    let pad = 0.04 * (y1 - y0);
    let err = |e: &dyn std::fmt::Display| backend_error(&diagram.title, path, e);
    let root = super::bitmap(path, (1400, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let labels = (diagram.x_label.as_str(), diagram.y_label.as_str());
    let y_range = (y0 - pad)..(y1 + pad);
    let mut ctx = draw_axes(
        &root,
        AxesStyle::Figure,
        &diagram.title,
        labels,
        x0..x1,
        y_range.clone(),
        None,
        path,
    )?;
    for family in FAMILIES {
        let colour = regime_colour(family).mix(BAND_OPACITY);
        let mut subset = bands.iter().filter(|b| b.regime == family).peekable();
        if subset.peek().is_none() {
            continue;
        }
        let (lo, hi) = (y_range.start, y_range.end);
        ctx.draw_series(subset.map(|b| {
            Rectangle::new(
                [(b.start.max(x0), lo), (b.end.min(x1), hi)],
                colour.filled(),
            )
        }))
        .map_err(|e| err(&e))?
        .label(format!("{band_label} {family}"))
        .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 20, y + 6)], colour.filled()));
    }
    for family in FAMILIES {
        let colour = regime_colour(family);
        let mut subset = finite().filter(|p| p.2 == family).peekable();
        if subset.peek().is_none() {
            continue;
        }
        ctx.draw_series(subset.map(|&(x, y, _)| Circle::new((x, y), 1, colour.filled())))
            .map_err(|e| err(&e))?
            .label(family.to_string())
            .legend(move |(x, y)| Circle::new((x + 10, y), 5, colour.filled()));
    }
    ctx.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 18))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}
