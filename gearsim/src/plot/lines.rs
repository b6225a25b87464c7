//! Multi-series line chart to PNG.

use super::{PlotError, Series, finite_range};
use plotters::prelude::*;
use std::path::Path;

/// A line chart: one curve per [`Series`], with title, axis labels (include the unit, e.g. "k [N/m]") and legend.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title above the plot area.
    pub title: String,
    /// Label of the x axis, with its unit.
    pub x_label: String,
    /// Label of the y axis, with its unit.
    pub y_label: String,
    /// The curves, drawn in order with distinct colours.
    pub series: Vec<Series>,
    /// Image size [px].
    pub size: (u32, u32),
    /// Where the legend box sits inside the plot area.
    pub legend: LegendPosition,
}

/// Position of the legend inside the plot area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendPosition {
    UpperLeft,
    UpperRight,
    MiddleRight,
    LowerLeft,
    LowerRight,
}

impl LegendPosition {
    fn to_plotters(self) -> SeriesLabelPosition {
        match self {
            LegendPosition::UpperLeft => SeriesLabelPosition::UpperLeft,
            LegendPosition::UpperRight => SeriesLabelPosition::UpperRight,
            LegendPosition::MiddleRight => SeriesLabelPosition::MiddleRight,
            LegendPosition::LowerLeft => SeriesLabelPosition::LowerLeft,
            LegendPosition::LowerRight => SeriesLabelPosition::LowerRight,
        }
    }
}

impl LineChart {
    /// An empty 1200 × 700 px chart.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        LineChart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            size: (1200, 700),
            legend: LegendPosition::LowerRight,
        }
    }

    /// Sets the legend position (builder style).
    pub fn with_legend(mut self, legend: LegendPosition) -> Self {
        self.legend = legend;
        self
    }

    /// Adds a curve (builder style).
    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }
}

/// Colour of the i-th series: a fixed palette readable on white, repeated when exhausted.
fn series_colour(i: usize) -> RGBColor {
    const PALETTE: [RGBColor; 8] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(23, 190, 207),
    ];
    PALETTE[i % PALETTE.len()]
}

/// Draws `chart` to a PNG file at `path`. Non-finite points are skipped.
pub fn draw_line_chart(chart: &LineChart, path: &Path) -> Result<(), PlotError> {
    for s in &chart.series {
        if s.x.len() != s.y.len() {
            return Err(PlotError::LengthMismatch {
                title: chart.title.clone(),
                series: s.label.clone(),
                x_len: s.x.len(),
                y_len: s.y.len(),
            });
        }
    }
    let finite_points = || {
        chart
            .series
            .iter()
            .flat_map(|s| s.x.iter().zip(&s.y))
            .filter(|(x, y)| x.is_finite() && y.is_finite())
    };
    let no_data = || PlotError::NoData {
        title: chart.title.clone(),
    };
    let (x0, x1) = finite_range(finite_points().map(|(x, _)| *x)).ok_or_else(no_data)?;
    let (y0, y1) = finite_range(finite_points().map(|(_, y)| *y)).ok_or_else(no_data)?;
    let pad = 0.04 * (y1 - y0);
    let backend_error = |e: &dyn std::fmt::Display| PlotError::Backend {
        title: chart.title.clone(),
        path: path.to_path_buf(),
        message: e.to_string(),
    };

    let root = super::bitmap(path, chart.size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| backend_error(&e))?;
    let mut ctx = ChartBuilder::on(&root)
        .caption(&chart.title, ("sans-serif", 28))
        .margin(20)
        .x_label_area_size(55)
        .y_label_area_size(95)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
        .map_err(|e| backend_error(&e))?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .label_style(("sans-serif", 18))
        .axis_desc_style(("sans-serif", 22))
        .y_label_formatter(&|v| format!("{v:.3e}"))
        .draw()
        .map_err(|e| backend_error(&e))?;
    // plotters polygonises lines wider than 1 px, which draws spikes where a dense curve doubles back within a
    // pixel (vertical jumps of a stiffness table); dense series are therefore drawn 1 px wide.
    let plot_width = chart.size.0 as usize;
    for (i, s) in chart.series.iter().enumerate() {
        let colour = series_colour(i);
        let width = if s.x.len() > 2 * plot_width { 1 } else { 2 };
        let points =
            s.x.iter()
                .zip(&s.y)
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .map(|(x, y)| (*x, *y));
        ctx.draw_series(LineSeries::new(points, colour.stroke_width(width)))
            .map_err(|e| backend_error(&e))?
            .label(s.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(3))
            });
    }
    ctx.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 18))
        .position(chart.legend.to_plotters())
        .draw()
        .map_err(|e| backend_error(&e))?;
    root.present().map_err(|e| backend_error(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_chart_draws_png_and_captures_errors() {
        let dir = std::env::temp_dir().join(format!("geartrain-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let x: Vec<f64> = (0..100).map(|i| i as f64 / 100.0).collect();
        let chart = LineChart::new("test chart", "phase [cycles]", "k [N/m]")
            .with_series(Series::new(
                "sin",
                x.clone(),
                x.iter().map(|v| (6.0 * v).sin() * 1e8).collect(),
            ))
            .with_series(Series::new("flat", x.clone(), vec![2e8; 100]));
        let path = dir.join("lines.png");
        draw_line_chart(&chart, &path).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        let bad = LineChart::new("bad", "x", "y").with_series(Series::new("s", vec![1.0], vec![]));
        assert!(matches!(
            draw_line_chart(&bad, &path),
            Err(PlotError::LengthMismatch { .. })
        ));
        let empty = LineChart::new("empty", "x", "y").with_series(Series::new(
            "s",
            vec![f64::NAN],
            vec![1.0],
        ));
        assert!(matches!(
            draw_line_chart(&empty, &path),
            Err(PlotError::NoData { .. })
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
