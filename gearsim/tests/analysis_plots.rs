//! The analysis plots draw PNGs from synthetic data and refuse empty data with a clear error.

use gearsim::plot::bifurcation::{BifurcationDiagram, draw_bifurcation};
use gearsim::plot::campbell::{CampbellDiagram, ExcitationOrder, crossings, draw_campbell};
use gearsim::plot::response::{ResponsePanels, draw_response_panels};
use gearsim::plot::spectrum::{LineMarker, SpectrumChart, draw_spectrum};
use geartrain::analysis::classify::RegimeFamily;
use geartrain::analysis::spectrum::{
    GEAR_TRAIN_LINES, LineCriteria, Window, amplitude_spectrum, identify_lines,
};
use std::f64::consts::PI;
use std::path::PathBuf;

fn out_dir() -> PathBuf {
    let dir = std::env::var_os("GEARTRAIN_PLOT_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            std::env::temp_dir().join(format!("geartrain-analysis-plots-{}", std::process::id()))
        });
    std::fs::create_dir_all(&dir).expect("plot dir");
    dir
}

fn is_png(path: &PathBuf) -> bool {
    std::fs::read(path)
        .map(|b| b.len() > 1000 && b.starts_with(b"\x89PNG"))
        .unwrap_or(false)
}

fn synthetic_spectrum() -> SpectrumChart {
    let dt = 2.0 * PI / 64.0;
    let signal: Vec<f64> = (0..4096)
        .map(|i| i as f64 * dt)
        .map(|t| (t).sin() + 0.3 * (0.5 * t).sin() + 0.1 * (0.36 * t).sin())
        .collect();
    let s = amplitude_spectrum(&signal, dt, Window::Hann).expect("spectrum");
    let f_i = 1.0 / (2.0 * PI);
    let lines = identify_lines(&s, f_i, &GEAR_TRAIN_LINES, &LineCriteria::default());
    SpectrumChart {
        title: "spectrum".into(),
        x_label: "frequency / f_I".into(),
        y_label: "amplitude".into(),
        x: s.orders(f_i),
        amplitude: s.amplitude.clone(),
        x_max: Some(2.0),
        markers: lines
            .iter()
            .filter(|l| l.present)
            .map(|l| LineMarker {
                label: l.label.into(),
                x: l.frequency / f_i,
                amplitude: l.amplitude,
            })
            .collect(),
        log_amplitude: false,
    }
}

#[test]
fn analysis_plots_draw_pngs() {
    let dir = out_dir();
    let chart = synthetic_spectrum();
    assert_eq!(
        chart.markers.len(),
        3,
        "f_I, f_I/2 and f_II are present: {:?}",
        chart.markers
    );
    let path = dir.join("spectrum.png");
    draw_spectrum(&chart, &path).expect("spectrum png");
    assert!(is_png(&path));
    // the same on a logarithmic amplitude axis; the two images differ
    let log_chart = SpectrumChart {
        log_amplitude: true,
        ..chart.clone()
    };
    let log_path = dir.join("spectrum_log.png");
    draw_spectrum(&log_chart, &log_path).expect("log spectrum png");
    assert!(is_png(&log_path));
    assert_ne!(
        std::fs::read(&path).unwrap(),
        std::fs::read(&log_path).unwrap()
    );

    let time: Vec<f64> = (0..2000).map(|i| i as f64 * 0.05).collect();
    let u: Vec<f64> = time
        .iter()
        .map(|t| t.sin() + 0.3 * (0.5 * t).sin())
        .collect();
    let v: Vec<f64> = time
        .iter()
        .map(|t| t.cos() + 0.15 * (0.5 * t).cos())
        .collect();
    let poincare: Vec<[f64; 2]> = (0..200)
        .map(|k| 2.0 * PI * k as f64)
        .map(|t| {
            [
                t.sin() + 0.3 * (0.5 * t).sin() + 0.01 * (k_noise(t)),
                t.cos() + 0.15 * (0.5 * t).cos(),
            ]
        })
        .collect();
    let panels = ResponsePanels {
        title: "test response".into(),
        time,
        displacement: u,
        velocity: v,
        poincare,
        labels: ["τ".into(), "u_I".into(), "du_I/dτ".into()],
        spectrum: chart,
    };
    let path = dir.join("response.png");
    draw_response_panels(&panels, &path).expect("panels png");
    assert!(is_png(&path));

    let points: Vec<(f64, f64, RegimeFamily)> = (0..300)
        .flat_map(|i| {
            let r = 2.8 + i as f64 * 0.004;
            let regime = if r < 3.0 {
                RegimeFamily::Periodic
            } else if r < 3.57 {
                RegimeFamily::TwoTQuasiPeriodic
            } else {
                RegimeFamily::Chaotic
            };
            let mut x = 0.4;
            (0..200).map(move |k| {
                x = r * x * (1.0 - x);
                (r, if k > 100 { x } else { f64::NAN }, regime)
            })
        })
        .collect();
    let diagram = BifurcationDiagram {
        title: "logistic map".into(),
        x_label: "r".into(),
        y_label: "x".into(),
        points,
    };
    let path = dir.join("bifurcation.png");
    draw_bifurcation(&diagram, &path).expect("bifurcation png");
    assert!(is_png(&path));

    let campbell = CampbellDiagram {
        title: "Campbell".into(),
        x_label: "Ω_I".into(),
        y_label: "ω/ω_e".into(),
        omega_max: 2.5,
        modes: vec![("stage I".into(), 0.995), ("stage II".into(), 3.42)],
        orders: vec![
            ExcitationOrder {
                label: "f_I".into(),
                order: 1.0,
            },
            ExcitationOrder {
                label: "2f_I".into(),
                order: 2.0,
            },
            ExcitationOrder {
                label: "f_II".into(),
                order: 0.36,
            },
        ],
        frequency_max: 5.0,
    };
    // stage I meets f_I at 0.995 and 2f_I at 0.4975; stage II meets 2f_I at 1.71; f_II meets nothing below 2.5
    let c = crossings(&campbell);
    assert_eq!(c.len(), 3, "{c:?}");
    let path = dir.join("campbell.png");
    draw_campbell(&campbell, &path).expect("campbell png");
    assert!(is_png(&path));
}

fn k_noise(t: f64) -> f64 {
    (t * 12.9898).sin().fract()
}

#[test]
fn analysis_plots_capture_errors() {
    let dir = out_dir();
    let empty = BifurcationDiagram {
        title: "empty".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        points: vec![],
    };
    let err = draw_bifurcation(&empty, &dir.join("empty.png")).unwrap_err();
    assert_eq!(
        err.to_string(),
        "chart `empty`: no finite data points to draw"
    );
    let mut chart = synthetic_spectrum();
    chart.amplitude.pop();
    assert!(draw_spectrum(&chart, &dir.join("bad.png")).is_err());
}

#[test]
fn boundary_error_charts_draw_bars_and_refuse_mismatched_readings() {
    use gearsim::plot::boundary_errors::{
        BoundaryErrorChart, BoundaryErrorPanel, READING_COLOURS, ReadingErrors,
        draw_boundary_errors,
    };
    let dir = out_dir();
    let panel = |errors: Vec<Option<(f64, bool)>>| BoundaryErrorPanel {
        title: "case A".into(),
        boundaries: vec!["P→C 0.56".into(), "C→QP 0.70".into(), "QP→2T 0.92".into()],
        readings: vec![
            ReadingErrors {
                label: "default".into(),
                errors: errors.clone(),
            },
            ReadingErrors {
                label: "shared".into(),
                errors: vec![Some((0.02, false)), None, Some((-0.03, false))],
            },
        ],
    };
    let chart = BoundaryErrorChart {
        title: "boundary errors".into(),
        panels: vec![panel(vec![
            Some((0.065, true)),
            Some((-0.075, false)),
            Some((-0.105, false)),
        ])],
    };
    let path = dir.join("boundary_errors.png");
    draw_boundary_errors(&chart, &path).expect("bar chart");
    assert!(is_png(&path));
    let bad = BoundaryErrorChart {
        title: "bad".into(),
        panels: vec![panel(vec![Some((0.1, false))])],
    };
    let err = draw_boundary_errors(&bad, &dir.join("bad_bars.png")).unwrap_err();
    assert_eq!(
        err.to_string(),
        "chart `case A`, series `default`: 3 x values but 1 y values"
    );
    assert_eq!(READING_COLOURS.len(), 6);
}
