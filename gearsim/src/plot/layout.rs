//! The layout of the train as a kinematic sketch: on the left the side view (gears as blocks on their shafts,
//! heights to scale with the pitch diameters: I1–I2, II1 on the shaft of I2, II2 on the shaft of the sun, the sun
//! with the planets, the fixed ring and the carrier on the output), on the right the front view of the planetary
//! stage with its N planets. The FMU ships it as `model.png`.

use super::PlotError;
use super::axes::backend_error;
use geartrain::params::GearTrainParams;
use plotters::prelude::*;
use std::path::Path;

/// Draws the layout of `params` to a `width` × `height` PNG.
pub fn draw_layout(
    params: &GearTrainParams,
    path: &Path,
    (width, height): (u32, u32),
) -> Result<(), PlotError> {
    let title = "GearTrain layout";
    let err = |e: &dyn std::fmt::Display| backend_error(title, path, e);
    let g = &params.gears;
    let r = |gear: &geartrain::params::GearParams| gear.pitch_radius();
    let (r_i1, r_i2, r_ii1, r_ii2) = (r(&g.i1), r(&g.i2), r(&g.ii1), r(&g.ii2));
    let (r_s, r_p, r_r) = (r(&g.sun), r(&g.planet), r(&g.ring));
    // Shaft heights [m] of the side view, from the centre distances; the planetary stage sits on shaft 3.
    let y1 = 0.0;
    let y2 = y1 - (r_i1 + r_i2);
    let y3 = y2 - (r_ii1 + r_ii2);
    let top = y1 + r_i1.max(r_i2 - (r_i1 + r_i2)) + 0.02;
    let bottom = y3 - r_r.max(r_ii2) - 0.02;
    let side_width = (top - bottom) * 0.9;

    let root = super::bitmap(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (side, front) = root.split_horizontally((width as f64 * 0.58) as u32);
    let side = side
        .titled("side view", ("sans-serif", 18))
        .map_err(|e| err(&e))?;
    let front = front
        .titled(
            &format!("planetary stage, {} planets", g.planets),
            ("sans-serif", 18),
        )
        .map_err(|e| err(&e))?;

    let mut chart = ChartBuilder::on(&side)
        .margin(8)
        .build_cartesian_2d(-0.02..side_width, bottom..top)
        .map_err(|e| err(&e))?;
    let steel = RGBColor(120, 140, 170);
    let dark = RGBColor(40, 40, 40);
    let planet_colour = RGBColor(200, 140, 60);
    let block = |x: f64, w: f64, y: f64, radius: f64| [(x, y - radius), (x + w, y + radius)];
    let w = 0.018;
    let (x_i, x_ii, x_pl) = (0.03, 0.075, 0.13);
    // Shafts: input, intermediate, sun/output.
    for (y, from, to) in [
        (y1, -0.01, x_i + w + 0.01),
        (y2, x_i - 0.005, x_ii + w + 0.005),
        (y3, x_ii - 0.005, x_pl + w + 0.005),
    ] {
        chart
            .draw_series(std::iter::once(PathElement::new(
                [(from, y), (to, y)],
                dark.stroke_width(2),
            )))
            .map_err(|e| err(&e))?;
    }
    let gears = [
        ("I1", x_i, y1, r_i1, steel),
        ("I2", x_i, y2, r_i2, steel),
        ("II1", x_ii, y2, r_ii1, steel),
        ("II2", x_ii, y3, r_ii2, steel),
        ("s", x_pl, y3, r_s, steel),
        ("p", x_pl, y3 + r_s + r_p, r_p, planet_colour),
        ("p", x_pl, y3 - r_s - r_p, r_p, planet_colour),
    ];
    for (label, x, y, radius, colour) in gears {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                block(x, w, y, radius),
                colour.mix(0.8).filled(),
            )))
            .map_err(|e| err(&e))?;
        chart
            .draw_series(std::iter::once(Rectangle::new(
                block(x, w, y, radius),
                dark.stroke_width(1),
            )))
            .map_err(|e| err(&e))?;
        chart
            .draw_series(std::iter::once(Text::new(
                label.to_string(),
                (x + w + 0.002, y + radius * 0.6),
                ("sans-serif", 14).into_font().color(&dark),
            )))
            .map_err(|e| err(&e))?;
    }
    // The fixed ring (hatched grey) outside the planets, and the carrier holding them to the output shaft.
    for sign in [1.0, -1.0] {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [
                    (x_pl - 0.004, y3 + sign * r_r),
                    (x_pl + w + 0.004, y3 + sign * (r_r + 0.006)),
                ],
                RGBColor(150, 150, 150).filled(),
            )))
            .map_err(|e| err(&e))?;
        let arm = y3 + sign * (r_s + r_p);
        chart
            .draw_series(std::iter::once(PathElement::new(
                [
                    (x_pl + w / 2.0, arm),
                    (x_pl + w + 0.012, arm),
                    (x_pl + w + 0.012, y3),
                ],
                RGBColor(180, 40, 40).stroke_width(3),
            )))
            .map_err(|e| err(&e))?;
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            [(x_pl + w + 0.012, y3), (x_pl + w + 0.03, y3)],
            RGBColor(180, 40, 40).stroke_width(3),
        )))
        .map_err(|e| err(&e))?;
    for (text, x, y) in [
        ("T_in", -0.015, y1 + 0.008),
        ("ring (fixed)", x_pl - 0.03, y3 + r_r + 0.014),
        ("carrier", x_pl + w + 0.014, y3 - 0.025),
        ("T_out", x_pl + w + 0.032, y3 + 0.008),
        ("stage I", x_i - 0.01, top - 0.004),
        ("stage II", x_ii - 0.005, y2 + r_ii1 + 0.012),
    ] {
        chart
            .draw_series(std::iter::once(Text::new(
                text.to_string(),
                (x, y),
                ("sans-serif", 14).into_font().color(&dark),
            )))
            .map_err(|e| err(&e))?;
    }

    // Front view of the planetary stage.
    // Equal scales on both axes, so that the circles stay round.
    let extent = (r_r + 0.008) * 1.05;
    let (fw, fh) = front.dim_in_pixel();
    let (fw, fh) = (f64::from(fw.max(1)), f64::from(fh.max(1)));
    let metres_per_pixel = (extent / fw).max(extent / fh);
    let (x_extent, y_extent) = (metres_per_pixel * fw, metres_per_pixel * fh);
    let mut front_chart = ChartBuilder::on(&front)
        .build_cartesian_2d(-x_extent..x_extent, -y_extent..y_extent)
        .map_err(|e| err(&e))?;
    let circle = |cx: f64, cy: f64, radius: f64| -> Vec<(f64, f64)> {
        (0..=96)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 96.0;
                (cx + radius * a.cos(), cy + radius * a.sin())
            })
            .collect()
    };
    front_chart
        .draw_series(std::iter::once(Polygon::new(
            circle(0.0, 0.0, r_r + 0.006),
            RGBColor(150, 150, 150).filled(),
        )))
        .map_err(|e| err(&e))?;
    front_chart
        .draw_series(std::iter::once(Polygon::new(
            circle(0.0, 0.0, r_r),
            WHITE.filled(),
        )))
        .map_err(|e| err(&e))?;
    front_chart
        .draw_series(std::iter::once(Polygon::new(
            circle(0.0, 0.0, r_s),
            steel.mix(0.8).filled(),
        )))
        .map_err(|e| err(&e))?;
    let arm = r_s + r_p;
    for n in 0..g.planets {
        let a = std::f64::consts::TAU * f64::from(n) / f64::from(g.planets);
        let (cx, cy) = (arm * a.cos(), arm * a.sin());
        front_chart
            .draw_series(std::iter::once(Polygon::new(
                circle(cx, cy, r_p),
                planet_colour.mix(0.8).filled(),
            )))
            .map_err(|e| err(&e))?;
        front_chart
            .draw_series(std::iter::once(PathElement::new(
                [(0.0, 0.0), (cx, cy)],
                RGBColor(180, 40, 40).stroke_width(3),
            )))
            .map_err(|e| err(&e))?;
        front_chart
            .draw_series(std::iter::once(Text::new(
                format!("p{}", n + 1),
                (cx - 0.003, cy + 0.002),
                ("sans-serif", 14).into_font().color(&dark),
            )))
            .map_err(|e| err(&e))?;
    }
    front_chart
        .draw_series(std::iter::once(Text::new(
            "s".to_string(),
            (-0.002, 0.004),
            ("sans-serif", 14).into_font().color(&dark),
        )))
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
