//! Tests of the analysis toolkit on signals whose answer is known: constructed spectra, a cubic for the Poincaré
//! interpolation, the logistic and Hénon maps and forced Duffing oscillators for the Lyapunov exponent and the
//! motion classifier, a generic sweep, and the interval comparison.

use approx::assert_relative_eq;
use geartrain::analysis::classify::{
    ClassifierParams, Regime, RegimeFamily, classify, locked_ratio,
};
use geartrain::analysis::intervals::{
    ReferenceCase, RegimeInterval, compare_intervals, merge_intervals, reference_intervals,
};
use geartrain::analysis::lyapunov::{LyapunovParams, largest_exponent};
use geartrain::analysis::poincare::{HermiteSeries, SectionPeriod, section_times};
use geartrain::analysis::spectrum::{
    GEAR_TRAIN_LINES, LineCriteria, Window, amplitude_spectrum, identify_lines,
};
use geartrain::analysis::sweep::{
    Direction, ParameterRange, PointOutcome, SweepParams, balanced_segments, run_sweep,
};
use geartrain::analysis::sweep_setting::SweepSetting;
use std::f64::consts::PI;

// ---------- helpers: a fixed-step RK4 for x'' = f(t, x, x') ----------

fn rk4_step(f: &impl Fn(f64, [f64; 2]) -> [f64; 2], t: f64, y: [f64; 2], h: f64) -> [f64; 2] {
    let add = |a: [f64; 2], b: [f64; 2], s: f64| [a[0] + s * b[0], a[1] + s * b[1]];
    let k1 = f(t, y);
    let k2 = f(t + h / 2.0, add(y, k1, h / 2.0));
    let k3 = f(t + h / 2.0, add(y, k2, h / 2.0));
    let k4 = f(t + h, add(y, k3, h));
    [
        y[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
        y[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
    ]
}

/// Advances y over one forcing period [k·T, (k+1)·T] with `steps` RK4 steps.
fn advance_period(
    f: &impl Fn(f64, [f64; 2]) -> [f64; 2],
    k: usize,
    period: f64,
    steps: usize,
    y: &mut [f64],
) {
    let h = period / steps as f64;
    let mut s = [y[0], y[1]];
    for i in 0..steps {
        s = rk4_step(f, k as f64 * period + i as f64 * h, s, h);
    }
    y[0] = s[0];
    y[1] = s[1];
}

/// Duffing x'' + c x' + a x + b x³ = F cos(w t).
fn duffing(c: f64, a: f64, b: f64, force: f64, w: f64) -> impl Fn(f64, [f64; 2]) -> [f64; 2] {
    move |t, y| {
        [
            y[1],
            force * (w * t).cos() - c * y[1] - a * y[0] - b * y[0].powi(3),
        ]
    }
}

/// Poincaré points of a Duffing oscillator at t = k·T after `transient` periods, plus the Lyapunov exponent per
/// period from the twin trajectory and the locked ratio over `locked_stride` periods.
fn duffing_section(
    f: &impl Fn(f64, [f64; 2]) -> [f64; 2],
    w: f64,
    transient: usize,
    kept: usize,
) -> (Vec<[f64; 2]>, f64, f64) {
    let period = 2.0 * PI / w;
    let mut y = vec![0.1, 0.0];
    for k in 0..transient {
        advance_period(f, k, period, 200, &mut y);
    }
    let mut points = Vec::new();
    for k in transient..transient + kept {
        advance_period(f, k, period, 200, &mut y);
        points.push([y[0], y[1]]);
    }
    let first = [points[kept / 2 - 1][0], points[kept / 2 - 1][1]];
    let last = [points[kept - 1][0], points[kept - 1][1]];
    let ratio = locked_ratio(&first, &last, &[1.0, 1.0]);
    let mut base = y.clone();
    let offset = transient + kept;
    let params = LyapunovParams {
        d0: 1e-8,
        n_transient: 20,
        n_intervals: 200,
        weights: None,
    };
    let estimate = largest_exponent(&mut base, &params, |_, k, s| {
        advance_period(f, offset + k, period, 200, s);
        Ok::<(), ()>(())
    })
    .expect("Duffing Lyapunov estimate");
    (points, estimate.per_interval, ratio)
}

// ---------- spectrum ----------

#[test]
fn spectrum_finds_known_lines_at_known_amplitudes() {
    // three on-bin sinusoids (1 Hz resolution): the Hann-corrected amplitude is exact on a bin
    let dt = 1e-3;
    let signal: Vec<f64> = (0..1000)
        .map(|i| {
            let t = i as f64 * dt;
            3.0 + 2.0 * (2.0 * PI * 50.0 * t).sin()
                + 0.5 * (2.0 * PI * 120.0 * t).sin()
                + 0.25 * (2.0 * PI * 200.0 * t).cos()
        })
        .collect();
    for window in [Window::Rectangular, Window::Hann] {
        let s = amplitude_spectrum(&signal, dt, window).expect("spectrum");
        assert_relative_eq!(s.resolution, 1.0, epsilon = 1e-12);
        assert_relative_eq!(s.amplitude[50], 2.0, epsilon = 1e-9);
        assert_relative_eq!(s.amplitude[120], 0.5, epsilon = 1e-9);
        assert_relative_eq!(s.amplitude[200], 0.25, epsilon = 1e-9);
        assert!(
            s.amplitude[0] < 1e-9,
            "mean removed, got {}",
            s.amplitude[0]
        );
        let peaks = s.peaks(0.1, 3);
        let f: Vec<f64> = peaks.iter().map(|p| p.frequency).collect();
        assert_eq!(f, vec![50.0, 120.0, 200.0]);
    }
    // off-bin (half a bin): the Hann window loses at most its scalloping loss of 1.42 dB (factor 0.849)
    let off: Vec<f64> = (0..1000)
        .map(|i| (2.0 * PI * 50.5 * i as f64 * dt).sin())
        .collect();
    let s = amplitude_spectrum(&off, dt, Window::Hann).expect("spectrum");
    let peak = s.peaks(0.0, 1)[0];
    assert!(
        peak.amplitude > 0.84 && peak.amplitude <= 1.0,
        "Hann off-bin amplitude {}",
        peak.amplitude
    );
    // orders of a reference frequency
    assert_relative_eq!(s.orders(50.0)[100], 2.0, epsilon = 1e-12);
    assert_relative_eq!(
        s.normalised().amplitude.iter().cloned().fold(0.0, f64::max),
        1.0,
        epsilon = 1e-12
    );
}

#[test]
fn spectrum_identifies_gear_train_lines() {
    // the experiment's sampling (MODEL.md §6): 3000 Hz, 2048 points; f_I = 1160 Hz at motor 40 Hz
    let (fs, n, f_i) = (3000.0, 2048, 1160.0);
    let components = [
        (1.0, 1.0),
        (0.36, 0.3),
        (0.5, 0.2),
        (1.0 - 1.0 / 29.0, 0.05),
    ];
    let signal: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            components
                .iter()
                .map(|(order, a)| a * (2.0 * PI * order * f_i * t).sin())
                .sum()
        })
        .collect();
    let s = amplitude_spectrum(&signal, 1.0 / fs, Window::Hann).expect("spectrum");
    let lines = identify_lines(&s, f_i, &GEAR_TRAIN_LINES, &LineCriteria::default());
    let get = |label: &str| lines.iter().find(|l| l.label == label).expect(label);
    for (label, amplitude) in [
        ("f_I", 1.0),
        ("f_II", 0.3),
        ("f_I/2", 0.2),
        ("f_I-f_d", 0.05),
    ] {
        let line = get(label);
        assert!(line.present, "{label} should be present: {line:?}");
        // off-bin Hann scalloping ≤ 15 %
        assert!(
            line.amplitude > 0.84 * amplitude && line.amplitude < 1.01 * amplitude,
            "{label}: {line:?}"
        );
        assert!(
            (line.frequency - line.expected_frequency).abs() <= 1.5 * s.resolution,
            "{label}: {line:?}"
        );
    }
    for label in ["2f_II", "f_I-f_II", "f_I+f_d", "f_d", "f_sp"] {
        assert!(
            !get(label).present,
            "{label} should be absent: {:?}",
            get(label)
        );
    }
}

#[test]
fn spectrum_captures_errors() {
    assert!(amplitude_spectrum(&[1.0, 2.0], 0.1, Window::Hann).is_err());
    assert!(amplitude_spectrum(&[1.0; 8], 0.0, Window::Hann).is_err());
    let err = amplitude_spectrum(&[1.0, 2.0, f64::NAN, 1.0], 0.1, Window::Hann).unwrap_err();
    assert_eq!(err.to_string(), "sample 2 is not finite (NaN)");
}

// ---------- Poincaré ----------

#[test]
fn poincare_interpolation_is_exact_on_a_cubic() {
    let x = |t: f64| 1.0 + 2.0 * t - 0.5 * t * t + 0.1 * t * t * t;
    let dx = |t: f64| 2.0 - t + 0.3 * t * t;
    // irregular sample times, as an adaptive integrator produces
    let times: Vec<f64> = (0..60)
        .map(|i| 0.13 * i as f64 + 0.05 * (i as f64).sin())
        .collect();
    let values: Vec<f64> = times.iter().map(|&t| x(t)).collect();
    let slopes: Vec<f64> = times.iter().map(|&t| dx(t)).collect();
    let series = HermiteSeries::new(&times, &values, &slopes).expect("series");
    let sections = section_times(0.7, 1, 10).expect("times");
    assert_eq!(sections[9], 10.0 * 0.7);
    let points = series.section(&sections).expect("section");
    for (t, p) in sections.iter().zip(&points) {
        assert_relative_eq!(p[0], x(*t), epsilon = 1e-12, max_relative = 1e-12);
        assert_relative_eq!(p[1], dx(*t), epsilon = 1e-11, max_relative = 1e-11);
    }
    assert!(series.eval(100.0).is_err());
    assert!(HermiteSeries::new(&[0.0, 0.0], &[1.0, 1.0], &[0.0, 0.0]).is_err());
}

#[test]
fn section_periods_follow_model_md() {
    // MODEL.md §5 step 6: the full excitation period is 400 T_I
    let omega = 1.08;
    let t = SectionPeriod::MeshI.period(omega).expect("T_I");
    assert_relative_eq!(t, 2.0 * PI / omega, epsilon = 1e-15);
    assert_relative_eq!(
        SectionPeriod::Forcing.period(omega).expect("400 T_I"),
        400.0 * t,
        max_relative = 1e-15
    );
    assert!(SectionPeriod::MeshI.period(0.0).is_err());
    assert!(section_times(1.0, 5, 4).is_err());
}

// ---------- Lyapunov ----------

#[test]
fn lyapunov_of_known_maps() {
    // logistic map at r = 4: λ = ln 2 (exact)
    let params = LyapunovParams {
        d0: 1e-9,
        n_transient: 100,
        n_intervals: 50_000,
        weights: None,
    };
    let mut x = vec![0.3];
    let logistic = largest_exponent(&mut x, &params, |_, _, s| {
        s[0] = 4.0 * s[0] * (1.0 - s[0]);
        Ok::<(), ()>(())
    })
    .expect("logistic");
    assert!(
        (logistic.per_interval - 2f64.ln()).abs() < 0.02,
        "logistic λ = {}",
        logistic.per_interval
    );
    // Hénon map a = 1.4, b = 0.3: λ ≈ 0.419 (Sprott, Chaos and Time-Series Analysis, 2003, table of exponents)
    let mut y = vec![0.1, 0.1];
    let henon = largest_exponent(&mut y, &params, |_, _, s| {
        let (x, y) = (s[0], s[1]);
        s[0] = 1.0 - 1.4 * x * x + y;
        s[1] = 0.3 * x;
        Ok::<(), ()>(())
    })
    .expect("Hénon");
    assert!(
        (henon.per_interval - 0.419).abs() < 0.02,
        "Hénon λ = {}",
        henon.per_interval
    );
}

#[test]
fn lyapunov_of_damped_oscillator_is_minus_zeta() {
    // x'' + 2ζx' + x = 0: both exponents are −ζ per unit time; one interval = 1 time unit
    let zeta = 0.1;
    let f = move |_t: f64, y: [f64; 2]| [y[1], -2.0 * zeta * y[1] - y[0]];
    let mut base = vec![1.0, 0.0];
    let params = LyapunovParams {
        d0: 1e-8,
        n_transient: 5,
        n_intervals: 200,
        weights: None,
    };
    let estimate = largest_exponent(&mut base, &params, |_, k, s| {
        advance_period(&f, k, 1.0, 100, s);
        Ok::<(), ()>(())
    })
    .expect("oscillator");
    assert!(
        (estimate.per_interval + zeta).abs() < 5e-3,
        "λ = {}",
        estimate.per_interval
    );
}

#[test]
fn lyapunov_captures_errors() {
    let p = LyapunovParams {
        d0: 0.0,
        n_transient: 0,
        n_intervals: 1,
        weights: None,
    };
    assert!(largest_exponent(&mut [1.0], &p, |_, _, _| Ok::<(), ()>(())).is_err());
    let p = LyapunovParams {
        d0: 1e-6,
        n_transient: 0,
        n_intervals: 1,
        weights: Some(vec![0.0]),
    };
    assert!(largest_exponent(&mut [1.0], &p, |_, _, _| Ok::<(), ()>(())).is_err());
}

// ---------- classifier ----------

#[test]
fn classifier_labels_periodic_duffing() {
    // weakly forced hardening Duffing: a single periodic orbit
    let f = duffing(0.2, 1.0, 1.0, 0.3, 1.2);
    let (points, lyapunov, ratio) = duffing_section(&f, 1.2, 300, 100);
    assert!(lyapunov < 0.0, "regular orbit has λ < 0, got {lyapunov}");
    let c = classify(
        &points,
        Some(ratio),
        Some(lyapunov),
        &ClassifierParams::default(),
    )
    .expect("classify");
    assert_eq!(c.regime, Regime::Periodic(1), "{c:?}");
    // without the extra evidence the geometry alone gives the same answer
    let c = classify(&points, None, None, &ClassifierParams::default()).expect("classify");
    assert_eq!(c.regime, Regime::Periodic(1), "{c:?}");
}

#[test]
fn classifier_labels_chaotic_duffing() {
    // Ueda's oscillator x'' + 0.05x' + x³ = 7.5 cos t: chaotic (Ueda 1979), λ ≈ 0.1 per unit time
    let f = duffing(0.05, 0.0, 1.0, 7.5, 1.0);
    let (points, lyapunov, ratio) = duffing_section(&f, 1.0, 100, 300);
    assert!(lyapunov > 0.1, "λ per period = {lyapunov}");
    let c = classify(
        &points,
        Some(ratio),
        Some(lyapunov),
        &ClassifierParams::default(),
    )
    .expect("classify");
    assert_eq!(c.regime, Regime::Chaotic, "{c:?}");
    // the strange attractor's points, with no exponent given, are not a closed curve either
    let c = classify(&points, None, None, &ClassifierParams::default()).expect("classify");
    assert_eq!(c.regime, Regime::Chaotic, "{c:?}");
}

/// Points (x(2πk), x'(2πk)) of an explicit signal.
fn sample_signal(x: impl Fn(f64) -> f64, dx: impl Fn(f64) -> f64, n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| 2.0 * PI * k as f64)
        .map(|t| [x(t), dx(t)])
        .collect()
}

#[test]
fn classifier_labels_constructed_signals() {
    let params = ClassifierParams::default();
    let s2 = 2f64.sqrt();
    // quasi-periodic: an incommensurate second frequency puts the points on a closed curve
    let qp = sample_signal(
        |t| (t).cos() + 0.5 * (s2 * t).cos(),
        |t| -(t).sin() - 0.5 * s2 * (s2 * t).sin(),
        400,
    );
    for (ratio, lyap) in [(None, None), (Some(0.2), Some(-0.05))] {
        let c = classify(&qp, ratio, lyap, &params).expect("qp");
        assert_eq!(c.regime, Regime::QuasiPeriodic, "{c:?}");
    }
    // the same band locked to a slow excitation (ratio tiny) is still one group, quasi-periodic as the paper says
    let c = classify(&qp, Some(1e-6), None, &params).expect("qp");
    assert_eq!(c.regime, Regime::QuasiPeriodic, "{c:?}");
    // 2T-quasi-periodic: a subharmonic ½ alternates two groups, each a closed curve
    let two_t = sample_signal(
        |t| (0.5 * t).cos() + 0.2 * (s2 * t).cos(),
        |t| -0.5 * (0.5 * t).sin() - 0.2 * s2 * (s2 * t).sin(),
        400,
    );
    let c = classify(&two_t, None, None, &params).expect("2T");
    assert_eq!(c.regime, Regime::TwoTQuasiPeriodic, "{c:?}");
    // period-3: a subharmonic 1/3 alone
    let p3 = sample_signal(|t| (t / 3.0).cos(), |t| -(t / 3.0).sin() / 3.0, 60);
    let c = classify(&p3, None, None, &params).expect("p3");
    assert_eq!(c.regime, Regime::Periodic(3), "{c:?}");
    // a scattered cloud (two independent chaotic logistic sequences fill a square) with no exponent known falls
    // back on geometry: chaotic
    let (mut a, mut b) = (0.3_f64, 0.7123_f64);
    let cloud: Vec<[f64; 2]> = (0..400)
        .map(|_| {
            a = 4.0 * a * (1.0 - a);
            b = 4.0 * b * (1.0 - b);
            [a, b]
        })
        .collect();
    let c = classify(&cloud, None, None, &params).expect("cloud");
    assert_eq!(c.regime, Regime::Chaotic, "{c:?}");
    assert_eq!(
        Regime::parse(&Regime::Periodic(3).to_string()),
        Some(Regime::Periodic(3))
    );
    assert_eq!(
        Regime::parse("2T-quasi-periodic"),
        Some(Regime::TwoTQuasiPeriodic)
    );
}

#[test]
fn classifier_captures_errors() {
    let params = ClassifierParams::default();
    assert!(classify(&[[0.0, 0.0]; 3], None, None, &params).is_err());
    let mut pts = vec![[1.0, 0.0]; 40];
    pts[7] = [f64::INFINITY, 0.0];
    assert_eq!(
        classify(&pts, None, None, &params).unwrap_err().to_string(),
        "section point 7 is not finite"
    );
}

// ---------- sweep ----------

#[test]
fn sweep_runs_every_point_with_continuation() {
    let values = ParameterRange::parse("r", "2.8:3.99:0.01")
        .expect("range")
        .values("r")
        .expect("values");
    assert_eq!(values.len(), 120);
    for setting in [SweepSetting::ContinuationUp, SweepSetting::ContinuationDown] {
        let direction = setting.direction();
        let params = SweepParams {
            setting,
            segments: 3,
            overlap: 2,
            progress: false,
        };
        let mut got = Vec::new();
        // logistic-map bifurcation; the "state" is (previous parameter, x) so continuation can be checked
        let n = run_sweep(
            &values,
            &params,
            |_| (f64::NAN, 0.4),
            |r| r,
            |r, &(previous, x0): &(f64, f64)| {
                let mut x = x0;
                for _ in 0..500 {
                    x = r * x * (1.0 - x);
                }
                PointOutcome {
                    result: (previous, x),
                    next_start: Some((r, x)),
                }
            },
            |p| got.push(p),
        );
        assert_eq!(n, values.len());
        got.sort_by_key(|p| p.order);
        for (i, p) in got.iter().enumerate() {
            assert_eq!(p.order, i);
            let expected = if direction == Direction::Up {
                values[i]
            } else {
                values[values.len() - 1 - i]
            };
            assert_eq!(p.value, expected);
            // every point but the very first was warm-started from its predecessor in sweep order
            if i > 0 {
                let predecessor = got[i - 1].value;
                assert_eq!(
                    p.result.0, predecessor,
                    "point {i} started from {}",
                    p.result.0
                );
            } else {
                assert!(p.result.0.is_nan());
            }
        }
    }
}

#[test]
fn balanced_segments_cover_contiguously() {
    let costs: Vec<f64> = (1..=100).map(|i| 1.0 / i as f64).collect();
    let ranges = balanced_segments(&costs, 4);
    assert_eq!(ranges.len(), 4);
    assert_eq!(ranges[0].start, 0);
    assert_eq!(ranges[3].end, 100);
    for w in ranges.windows(2) {
        assert_eq!(w[0].end, w[1].start);
    }
    // the expensive low end is split into short segments
    assert!(ranges[0].len() < ranges[3].len());
}

#[test]
fn parameter_range_captures_errors() {
    let err = ParameterRange::parse("omega", "0.01:2.5:0").unwrap_err();
    assert_eq!(
        err.to_string(),
        "range omega = 0.01:2.5:0: step must be finite and > 0"
    );
    assert!(ParameterRange::parse("omega", "0.01:2.5:-0.1").is_err());
    assert!(ParameterRange::parse("omega", "2.5:0.01:0.1").is_err());
    assert!(ParameterRange::parse("omega", "a:b").is_err());
    let r = ParameterRange::parse("omega", "0.01:2.5:0.01").expect("range");
    let v = r.values("omega").expect("values");
    assert_eq!(v.len(), 250);
    assert_relative_eq!(v[249], 2.5, epsilon = 1e-12);
}

// ---------- intervals ----------

#[test]
fn intervals_merge_and_compare_with_model_md() {
    let reference = reference_intervals(ReferenceCase::A);
    // MODEL.md §7 case A: 8 rows, the two adjacent 2T rows merge when compared
    assert_eq!(reference.len(), 8);
    // build sweep points whose regimes switch 0.03 after every merged reference boundary
    let families_at = |omega: f64| -> Regime {
        let shifted = omega - 0.03;
        let iv = reference
            .iter()
            .find(|iv| shifted < iv.end)
            .unwrap_or(&reference[7]);
        match iv.regime {
            RegimeFamily::Periodic => Regime::Periodic(1),
            RegimeFamily::Chaotic => Regime::Chaotic,
            RegimeFamily::QuasiPeriodic => Regime::QuasiPeriodic,
            _ => Regime::TwoTQuasiPeriodic,
        }
    };
    // points at 0.005 + k·0.01 so every boundary r + 0.03 falls midway between two points
    let points: Vec<(f64, Regime)> = (0..250)
        .map(|k| 0.005 + 0.01 * k as f64)
        .map(|w| (w, families_at(w)))
        .collect();
    let ours = merge_intervals(&points, 1);
    assert_eq!(ours.len(), 7);
    let cmp = compare_intervals(&ours, &reference);
    assert_eq!(cmp.boundaries.len(), 6);
    assert_eq!(cmp.unmatched_reference, 0);
    let error = cmp.mean_abs_error.expect("aligned");
    assert_relative_eq!(error, 0.03, epsilon = 1e-9);
    // a spurious one-point window is an extra interval, not a shift of the alignment
    let mut flicker = points.clone();
    flicker[20].1 = Regime::Chaotic;
    let ours = merge_intervals(&flicker, 1);
    let cmp = compare_intervals(&ours, &reference);
    assert_eq!(cmp.unmatched_simulated, 2);
    assert_relative_eq!(cmp.mean_abs_error.expect("aligned"), 0.03, epsilon = 1e-9);
    // smoothing with min_points = 2 absorbs it
    assert_eq!(merge_intervals(&flicker, 2).len(), 7);
    let first: &RegimeInterval = &merge_intervals(&points, 1)[0];
    assert_eq!(
        (first.regime, first.start, first.points),
        (RegimeFamily::Periodic, 0.005, 59)
    );
}

// ---------- one operating point of a forced system (generic over the solver's System) ----------

mod operating_point {
    use super::*;
    use geartrain::analysis::operating_point::{
        LyapunovMode, Method, PointSettings, StateLayout, TransientMode, run_point,
    };
    use geartrain::solver::System;
    use nalgebra::SVector;

    /// x'' + c x' + a x + b x³ = F cos(w t) as a solver system.
    struct Duffing {
        c: f64,
        a: f64,
        b: f64,
        force: f64,
        w: f64,
    }

    impl System<2> for Duffing {
        fn rhs(&self, t: f64, y: &SVector<f64, 2>, dydt: &mut SVector<f64, 2>) {
            dydt[0] = y[1];
            dydt[1] = self.force * (self.w * t).cos()
                - self.c * y[1]
                - self.a * y[0]
                - self.b * y[0].powi(3);
        }
    }

    /// A periodic-1 point and Ueda's chaotic one.
    const PERIODIC: Duffing = Duffing {
        c: 0.2,
        a: 1.0,
        b: 1.0,
        force: 0.3,
        w: 1.2,
    };
    const UEDA: Duffing = Duffing {
        c: 0.05,
        a: 0.0,
        b: 1.0,
        force: 7.5,
        w: 1.0,
    };

    const LAYOUT: StateLayout<2> = StateLayout {
        displacement: 0,
        velocity: 1,
        weights: [1.0, 1.0],
    };

    fn settings(w: f64) -> PointSettings {
        let mut s = PointSettings::paper(2.0 * PI / w);
        s.transient_periods = 100;
        s.kept_periods = 200;
        s.solver.rtol = 1e-9;
        s.solver.atol = 1e-11;
        s
    }

    #[test]
    fn operating_point_labels_periodic_and_chaotic_duffing() {
        let periodic = PERIODIC;
        let run = run_point(
            &periodic,
            SVector::from([0.1, 0.0]),
            &LAYOUT,
            &settings(1.2),
        )
        .expect("run");
        assert_eq!(run.sections.len(), 200);
        assert!(
            run.locked_ratio.expect("ratio") < 1e-6,
            "{:?}",
            run.locked_ratio
        );
        assert_eq!(run.lyapunov, None, "a locked orbit needs no twin");
        assert_eq!(run.regime, Regime::Periodic(1));
        // the section times are exact multiples of T
        assert_eq!(run.section_times[0], 101.0 * 2.0 * PI / 1.2);

        let ueda = UEDA;
        let mut s = settings(1.0);
        s.lyapunov = LyapunovMode::Always;
        let run = run_point(&ueda, SVector::from([0.1, 0.0]), &LAYOUT, &s).expect("run");
        let lyapunov = run.lyapunov.expect("twin ran");
        assert!(lyapunov > 0.1, "Ueda λ per period = {lyapunov}");
        assert_eq!(run.regime, Regime::Chaotic);
        assert!(run.final_state.is_some());
    }

    /// A short transient tried first is kept for a locked point (its kept window stays full length and its
    /// sections agree with the full run's: same attractor), and a point that is not locked is run again with
    /// the full transient, so its result is exactly the full run's.
    #[test]
    fn short_transient_only_for_locked_points() {
        let periodic = PERIODIC;
        let full = run_point(
            &periodic,
            SVector::from([0.1, 0.0]),
            &LAYOUT,
            &settings(1.2),
        )
        .expect("full");
        let mut s = settings(1.2);
        s.transient = TransientMode::TryShort(30);
        let short = run_point(&periodic, SVector::from([0.1, 0.0]), &LAYOUT, &s).expect("short");
        assert_eq!(short.transient_periods, 30);
        assert_eq!(short.sections.len(), 200);
        assert_eq!(short.regime, full.regime);
        assert!(short.stats.n_function < full.stats.n_function);
        // both windows sample the same periodic orbit
        let spread = (short.sections[0][0] - full.sections[0][0]).abs();
        assert!(spread < 1e-6, "first sections differ by {spread:e}");

        let ueda = UEDA;
        let mut s = settings(1.0);
        s.lyapunov = LyapunovMode::Always;
        let full = run_point(&ueda, SVector::from([0.1, 0.0]), &LAYOUT, &s).expect("full");
        s.transient = TransientMode::TryShort(30);
        let tried = run_point(&ueda, SVector::from([0.1, 0.0]), &LAYOUT, &s).expect("tried");
        assert_eq!(
            tried.transient_periods, 100,
            "not locked: the full transient"
        );
        assert_eq!(tried.sections, full.sections);
        assert_eq!(tried.regime, Regime::Chaotic);
        // the work of both runs is counted
        assert!(tried.stats.n_function > full.stats.n_function);
    }

    /// `method` labels the periodic Duffing point as Dormand–Prince does, with sections that agree to `tolerance`.
    fn assert_agrees_with_dormand_prince(method: Method, tolerance: f64) {
        let start = SVector::from([0.1, 0.0]);
        let dp = run_point(&PERIODIC, start, &LAYOUT, &settings(1.2)).expect("dopri5");
        let mut s = settings(1.2);
        s.method = method;
        let other = run_point(&PERIODIC, start, &LAYOUT, &s).expect("method");
        assert_eq!(other.method, method);
        assert_eq!(other.regime, Regime::Periodic(1));
        let worst = dp
            .sections
            .iter()
            .zip(&other.sections)
            .map(|(a, b)| (a[0] - b[0]).abs().max((a[1] - b[1]).abs()))
            .fold(0.0, f64::max);
        assert!(
            worst < tolerance,
            "{method:?}: sections differ by {worst:e}"
        );
    }

    #[test]
    fn rosenbrock_point_agrees_with_dormand_prince() {
        assert_agrees_with_dormand_prince(Method::Rosenbrock, 1e-6);
    }

    #[test]
    fn dop853_point_agrees_with_dormand_prince() {
        assert_agrees_with_dormand_prince(Method::Dop853, 1e-5);
    }

    #[test]
    fn rk43_point_agrees_with_dormand_prince() {
        assert_agrees_with_dormand_prince(Method::Rk43, 1e-5);
    }

    /// x'' = x: grows like e^t and must trip the divergence guard.
    struct Unstable;
    impl System<2> for Unstable {
        fn rhs(&self, _t: f64, y: &SVector<f64, 2>, dydt: &mut SVector<f64, 2>) {
            dydt[0] = y[1];
            dydt[1] = y[0];
        }
    }

    #[test]
    fn operating_point_stops_a_diverging_run() {
        let mut s = settings(1.0);
        s.transient_periods = 1;
        s.kept_periods = 10;
        s.divergence_bound = 100.0;
        let run = run_point(&Unstable, SVector::from([1.0, 1.0]), &LAYOUT, &s).expect("run");
        assert_eq!(run.regime, Regime::Diverged);
        let d = run.divergence.expect("divergence");
        // e^t = 100 at t = ln 100 = 4.6, inside the first (transient) period 2π
        assert!(d.t > 4.0 && d.t < 2.0 * PI, "stopped at {}", d.t);
        assert!(run.final_state.is_none());
        // a divergence in the kept window keeps the section points taken before it
        s.divergence_bound = 1e6;
        let run = run_point(&Unstable, SVector::from([1e-6, 1e-6]), &LAYOUT, &s).expect("run");
        assert_eq!(run.regime, Regime::Diverged);
        assert!(
            !run.sections.is_empty() && run.sections.len() < 10,
            "{} sections",
            run.sections.len()
        );
    }
}

#[test]
fn paper_cases_set_flash_and_crack() {
    use geartrain::analysis::cases::{case_params, parse_case};
    use geartrain::params::{GearTrainParams, ThermalMode};
    let base = GearTrainParams::default();
    let a = case_params(&base, ReferenceCase::A);
    assert_eq!((a.options.thermal_mode, a.crack), (ThermalMode::Off, None));
    let b = case_params(&a, ReferenceCase::B);
    // B restores flash temperature even from a no-flash base (mode M1, MODEL.md A2 default)
    assert_eq!((b.options.thermal_mode, b.crack), (ThermalMode::M1, None));
    let c = case_params(&base, ReferenceCase::C);
    let crack = c.crack.expect("case C is cracked");
    // MODEL.md §7: q = 1.0 mm, ν = 70°
    assert_relative_eq!(crack.length, 1.0e-3, epsilon = 1e-15);
    assert_relative_eq!(crack.angle, 70f64.to_radians(), epsilon = 1e-15);
    assert_eq!(c.options.thermal_mode, ThermalMode::M1);
    for p in [a, b, c] {
        geartrain::valid::ValidParams::new(p).expect("each case is a valid parameter set");
    }
    assert_eq!(parse_case("c"), Some(ReferenceCase::C));
    assert_eq!(parse_case("D"), None);
}

/// The short-first transient is offered to the healthy train (from its slowest linear decay) and never to a
/// cracked one, whose excitation repeats only after 11 600 T_I (MODEL.md §5).
#[test]
fn short_transient_is_for_the_uncracked_train_only() {
    use geartrain::analysis::cases::case_params;
    use geartrain::analysis::gear_point::GearPoint;
    use geartrain::params::GearTrainParams;
    use geartrain::valid::ValidParams;
    let base = GearTrainParams::default();
    let healthy = GearPoint::new(&ValidParams::new(case_params(&base, ReferenceCase::B)).unwrap())
        .expect("case B");
    let cracked = GearPoint::new(&ValidParams::new(case_params(&base, ReferenceCase::C)).unwrap())
        .expect("case C");
    let short = healthy
        .short_transient(1.0)
        .expect("a short transient for case B");
    assert!((10..400).contains(&short), "{short} periods");
    assert_eq!(cracked.short_transient(1.0), None);
}

/// `Method::Auto` (the paper settings) runs the classical Runge–Kutta method where Dormand–Prince's steps would sit
/// at its stability limit for more than `RK43_STIFFNESS_RATIO` steps per T_I, Dormand–Prince elsewhere, with its
/// own stability cap; the run records the method (MODEL.md §11).
#[test]
fn auto_takes_rk43_where_the_steps_are_stability_bound() {
    use geartrain::analysis::cases::case_params;
    use geartrain::analysis::gear_point::{GearPoint, RK43_STIFFNESS_RATIO};
    use geartrain::analysis::operating_point::{LyapunovMode, Method};
    use geartrain::params::GearTrainParams;
    use geartrain::valid::ValidParams;
    let point = GearPoint::new(
        &ValidParams::new(case_params(&GearTrainParams::default(), ReferenceCase::B)).unwrap(),
    )
    .expect("case B");
    let dp = point.stable_step().expect("Dormand–Prince limit");
    let rk = point.rk43_stable_step().expect("Runge–Kutta limit");
    // case B's planet modes: the classical method's limit is about 10 % longer (2.95 / 2.68 along their ray)
    assert!(rk / dp > 1.05 && rk / dp < 1.15, "{rk} / {dp}");
    for (omega, expected) in [(0.05, Method::Rk43), (1.5, Method::DormandPrince)] {
        let ratio = point.stiffness_ratio(omega).expect("ratio");
        assert_eq!(
            ratio > RK43_STIFFNESS_RATIO,
            expected == Method::Rk43,
            "Ω {omega}: {ratio}"
        );
        assert_eq!(point.method_for(omega), expected, "Ω {omega}");
        let mut settings = GearPoint::paper_settings(omega);
        assert_eq!(settings.method, Method::Auto);
        settings.transient_periods = 2;
        settings.kept_periods = 2;
        settings.lyapunov = LyapunovMode::Off;
        let start = point.static_start(omega).expect("static start");
        let run = point.run(omega, &start, &settings).expect("run");
        assert_eq!(run.method, expected, "Ω {omega}");
    }
}

#[test]
fn a_missing_reference_window_is_measured_one_sided() {
    // ours: the paper's case A sequence without its 0.56–0.70 chaos window, the periodic branch jumping at 0.64
    // straight to quasi-periodic motion (as MODEL.md §13 reports); every other boundary exact
    let reference = reference_intervals(ReferenceCase::A);
    let iv = |regime, start, end| RegimeInterval {
        regime,
        start,
        end,
        points: 1,
    };
    let ours = vec![
        iv(RegimeFamily::Periodic, 0.01, 0.64),
        iv(RegimeFamily::QuasiPeriodic, 0.64, 0.92),
        iv(RegimeFamily::TwoTQuasiPeriodic, 0.92, 1.14),
        iv(RegimeFamily::Chaotic, 1.14, 1.77),
        iv(RegimeFamily::TwoTQuasiPeriodic, 1.77, 1.88),
        iv(RegimeFamily::QuasiPeriodic, 1.88, 2.5),
    ];
    let cmp = compare_intervals(&ours, &reference);
    assert_eq!(cmp.unmatched_reference, 1);
    assert_relative_eq!(cmp.mean_abs_error.expect("strict"), 0.0, epsilon = 1e-12);
    let one_sided: Vec<f64> = cmp
        .boundaries
        .iter()
        .filter(|b| b.one_sided)
        .filter_map(|b| b.simulated)
        .collect();
    assert_eq!(one_sided, vec![0.64, 0.64]);
    // (|0.64 − 0.56| + |0.64 − 0.70| + 4 × 0) / 6
    assert_relative_eq!(
        cmp.mean_abs_error_with_one_sided.expect("all"),
        (0.08 + 0.06) / 6.0,
        epsilon = 1e-12
    );
}

#[test]
fn classifier_uses_fewer_strides_for_short_sections() {
    // 8 points of a period-2 orbit: strides above 2 cannot be tested, period 2 still is
    let points: Vec<[f64; 2]> = (0..8)
        .map(|k| if k % 2 == 0 { [1.0, 0.5] } else { [-1.0, 0.2] })
        .collect();
    let c = classify(&points, Some(1e-9), None, &ClassifierParams::default())
        .expect("8 points are enough");
    assert_eq!(c.regime, Regime::Periodic(2), "{c:?}");
    assert!(classify(&points[..5], None, None, &ClassifierParams::default()).is_err());
}
