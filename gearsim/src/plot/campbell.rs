//! Campbell diagram: natural frequencies (horizontal lines) against the excitation orders (rays through the
//! origin) over the mesh frequency Ω_I; a crossing is a candidate resonance.

use super::PlotError;
use super::axes::{AxesStyle, backend_error, draw_axes};
use plotters::prelude::*;
use std::path::Path;

/// An excitation order: frequency = `order` · Ω_I.
#[derive(Debug, Clone, PartialEq)]
pub struct ExcitationOrder {
    pub label: String,
    pub order: f64,
}

/// The diagram's data, all frequencies in the same unit as Ω_I (e.g. ω/ω_e).
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellDiagram {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// Ω_I range drawn.
    pub omega_max: f64,
    /// Natural frequencies with their labels.
    pub modes: Vec<(String, f64)>,
    pub orders: Vec<ExcitationOrder>,
    /// Upper end of the frequency axis.
    pub frequency_max: f64,
}

/// Ω_I where each order meets each mode, inside the drawn range: (mode index, order index, Ω_I).
pub fn crossings(diagram: &CampbellDiagram) -> Vec<(usize, usize, f64)> {
    let mut out = Vec::new();
    for (m, (_, f)) in diagram.modes.iter().enumerate() {
        for (o, order) in diagram.orders.iter().enumerate() {
            let omega = f / order.order;
            if order.order > 0.0 && omega.is_finite() && omega > 0.0 && omega <= diagram.omega_max {
                out.push((m, o, omega));
            }
        }
    }
    out
}

/// Draws the diagram to a 1200 × 800 PNG.
pub fn draw_campbell(diagram: &CampbellDiagram, path: &Path) -> Result<(), PlotError> {
    if !(diagram.omega_max > 0.0 && diagram.frequency_max > 0.0) || diagram.modes.is_empty() {
        return Err(PlotError::NoData {
            title: diagram.title.clone(),
        });
    }
    let err = |e: &dyn std::fmt::Display| backend_error(&diagram.title, path, e);
    let root = super::bitmap(path, (1200, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let labels = (diagram.x_label.as_str(), diagram.y_label.as_str());
    let (x, y) = (0.0..diagram.omega_max, 0.0..diagram.frequency_max);
    let mut ctx = draw_axes(
        &root,
        AxesStyle::Figure,
        &diagram.title,
        labels,
        x,
        y,
        None,
        path,
    )?;
    let grey = RGBColor(90, 90, 90);
    for (label, f) in diagram
        .modes
        .iter()
        .filter(|(_, f)| *f <= diagram.frequency_max)
    {
        ctx.draw_series(LineSeries::new(
            [(0.0, *f), (diagram.omega_max, *f)],
            grey.stroke_width(2),
        ))
        .map_err(|e| err(&e))?;
        ctx.draw_series(std::iter::once(Text::new(
            format!("{label} ({f:.3})"),
            (0.02 * diagram.omega_max, *f + 0.015 * diagram.frequency_max),
            ("sans-serif", 16),
        )))
        .map_err(|e| err(&e))?;
    }
    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
    ];
    for (i, order) in diagram.orders.iter().enumerate() {
        let colour = palette[i % palette.len()];
        let end = diagram.omega_max.min(diagram.frequency_max / order.order);
        ctx.draw_series(LineSeries::new(
            [(0.0, 0.0), (end, end * order.order)],
            colour.stroke_width(2),
        ))
        .map_err(|e| err(&e))?
        .label(format!("{} = {:.4} Ω_I", order.label, order.order))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(3)));
    }
    for (m, o, omega) in crossings(diagram) {
        let f = diagram.modes[m].1;
        if f <= diagram.frequency_max {
            ctx.draw_series(std::iter::once(Circle::new(
                (omega, f),
                5,
                palette[o % palette.len()].filled(),
            )))
            .map_err(|e| err(&e))?;
        }
    }
    ctx.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 18))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}
