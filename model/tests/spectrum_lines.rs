//! The presence rule of identified spectral lines (MODEL.md §5 step 5): a line is present when it is a local peak
//! standing `PRESENCE_FACTOR` (10×) above its local floor — the median of the neighbouring bins without the peak's
//! own leakage bins — whatever the largest line of the spectrum is. Its size against the largest line is
//! reported, never part of presence (the crack sidebands are real at 0.03–0.5 % of f_I, tests/crack_sidebands.rs).

use geartrain::analysis::spectrum::{
    GEAR_TRAIN_LINES, IdentifiedLine, LineCriteria, PRESENCE_FACTOR, Spectrum, VISIBLE_FRACTION,
    Window, amplitude_spectrum, identify_lines,
};
use std::f64::consts::PI;

/// f_I of the hand-built spectra [Hz]: 1 Hz bins, so f_I − f_d = 965.5 Hz lies nearest bin 966.
const F_I: f64 = 1000.0;
const SIDEBAND_BIN: usize = 966;

/// A spectrum with 1 Hz bins from 0 to 2000 Hz at a flat floor `level`.
fn flat(level: f64) -> Spectrum {
    let n = 2001;
    Spectrum {
        frequency: (0..n).map(|k| k as f64).collect(),
        amplitude: vec![level; n],
        resolution: 1.0,
    }
}

fn line(lines: &[IdentifiedLine], label: &str) -> IdentifiedLine {
    lines
        .iter()
        .find(|l| l.label == label)
        .cloned()
        .unwrap_or_else(|| panic!("no line {label}"))
}

fn sideband(spectrum: &Spectrum, criteria: &LineCriteria) -> IdentifiedLine {
    line(
        &identify_lines(spectrum, F_I, &GEAR_TRAIN_LINES, criteria),
        "f_I-f_d",
    )
}

#[test]
fn presence_is_the_factor_over_the_local_floor() {
    assert_eq!(LineCriteria::default().min_prominence, PRESENCE_FACTOR);
    let mut s = flat(1.0);
    s.amplitude[SIDEBAND_BIN] = 0.99 * PRESENCE_FACTOR;
    let below = sideband(&s, &LineCriteria::default());
    assert!(!below.present, "{below:?}");
    s.amplitude[SIDEBAND_BIN] = PRESENCE_FACTOR;
    let at = sideband(&s, &LineCriteria::default());
    assert!(at.present, "{at:?}");
    assert_eq!(at.floor, 1.0);
    assert_eq!(at.prominence, PRESENCE_FACTOR);
    assert_eq!(at.frequency, SIDEBAND_BIN as f64);
}

#[test]
fn the_floor_leaves_out_the_lines_own_leakage() {
    // a Hann-like main lobe 5 – 15 – 20 – 15 – 5 on a floor of 1; over ±3 bins the lobe is 5 of the 7 bins, so a
    // median that kept it would read 5 and call the line 4× its floor
    let mut s = flat(1.0);
    for (offset, a) in [(-2, 5.0), (-1, 15.0), (0, 20.0), (1, 15.0), (2, 5.0)] {
        s.amplitude[(SIDEBAND_BIN as i64 + offset) as usize] = a;
    }
    let narrow = LineCriteria {
        floor_half_width_bins: 3,
        ..LineCriteria::default()
    };
    let l = sideband(&s, &narrow);
    assert_eq!(l.floor, 1.0, "{l:?}");
    assert_eq!(l.prominence, 20.0, "{l:?}");
    assert!(l.present);
    // without the exclusion the same line would fail
    let keeping_leakage = LineCriteria {
        leakage_half_width_bins: 0,
        ..narrow
    };
    let kept = sideband(&s, &keeping_leakage);
    assert_eq!(kept.floor, 5.0, "{kept:?}");
    assert!(!kept.present);
}

#[test]
fn presence_does_not_depend_on_the_largest_line() {
    let mut s = flat(1e-6);
    s.amplitude[SIDEBAND_BIN] = 1e-3;
    let alone = sideband(&s, &LineCriteria::default());
    s.amplitude[1000] = 1.0; // f_I, 1000× the sideband
    let with_f_i = sideband(&s, &LineCriteria::default());
    assert!(alone.present && with_f_i.present, "{with_f_i:?}");
    assert_eq!(alone.prominence, with_f_i.prominence);
    assert_eq!(with_f_i.relative_amplitude, 1e-3);
    // reported, not required: below the 1 % of a normalised plot, so not "visible"
    assert!(with_f_i.relative_amplitude < VISIBLE_FRACTION && !with_f_i.visible());
    assert!(
        line(
            &identify_lines(&s, F_I, &GEAR_TRAIN_LINES, &LineCriteria::default()),
            "f_I"
        )
        .visible()
    );
}

#[test]
fn a_bin_on_a_stronger_lines_skirt_is_not_a_line() {
    // a falling skirt through the sideband's search window: high above the floor, but no local maximum
    let mut s = flat(1.0);
    for k in SIDEBAND_BIN - 3..=SIDEBAND_BIN + 3 {
        s.amplitude[k] = 1000.0 / (k + 1 - (SIDEBAND_BIN - 3)) as f64;
    }
    let l = sideband(&s, &LineCriteria::default());
    assert!(l.prominence > PRESENCE_FACTOR, "{l:?}");
    assert!(!l.present, "{l:?}");
}

#[test]
fn a_silent_spectrum_has_no_lines() {
    let lines = identify_lines(&flat(0.0), F_I, &GEAR_TRAIN_LINES, &LineCriteria::default());
    assert_eq!(lines.len(), GEAR_TRAIN_LINES.len());
    for l in &lines {
        assert!(!l.present && l.prominence == 0.0, "{l:?}");
    }
}

/// Deterministic white noise, uniform in [−1, 1] (xorshift64*).
fn noise(n: usize, seed: u64) -> Vec<f64> {
    let mut x = seed;
    (0..n)
        .map(|_| {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            let r = x.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
            2.0 * (r as f64 / (1u64 << 53) as f64) - 1.0
        })
        .collect()
}

#[test]
fn a_sideband_at_a_thousandth_of_f_i_is_found_in_noise() {
    // f_I at 0.2 cycles per sample (off-bin), a sideband f_I − f_d at 1e-3 of it, white noise 1e-4: the sideband
    // stands far above the floor and far below the 1 % the former relative rule asked for; f_I + f_d is noise only
    let (n, f_i) = (8192, 0.2);
    let w = noise(n, 0x9e37_79b9_7f4a_7c15);
    let signal: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64;
            (2.0 * PI * f_i * t).sin()
                + 1e-3 * (2.0 * PI * (1.0 - 1.0 / 29.0) * f_i * t).sin()
                + 1e-4 * w[i]
        })
        .collect();
    let s = amplitude_spectrum(&signal, 1.0, Window::Hann).expect("spectrum");
    let lines = identify_lines(&s, f_i, &GEAR_TRAIN_LINES, &LineCriteria::default());
    let minus = line(&lines, "f_I-f_d");
    let plus = line(&lines, "f_I+f_d");
    println!("{minus:?}\n{plus:?}");
    assert!(minus.present, "{minus:?}");
    assert!(
        (minus.relative_amplitude - 1e-3).abs() < 0.2e-3,
        "amplitude within the Hann scalloping: {minus:?}"
    );
    assert!(!plus.present && plus.prominence < 3.0, "{plus:?}");
    assert!(line(&lines, "f_I").present);
}

#[test]
fn the_derivative_spectrum_is_the_spectrum_of_the_derivative() {
    // x = A sin(2πf t) + B sin(2πg t) on bins: ẍ has amplitudes A(2πf)², B(2πg)² at f and g
    let (n, dt) = (4096, 1e-3);
    let (f, g) = (100.0 / (n as f64 * dt), 700.0 / (n as f64 * dt));
    let x: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 * dt;
            2e-6 * (2.0 * PI * f * t).sin() + 3e-8 * (2.0 * PI * g * t).cos()
        })
        .collect();
    let a = amplitude_spectrum(&x, dt, Window::Hann)
        .expect("spectrum")
        .derivative(2);
    let w = |h: f64| (2.0 * PI * h).powi(2);
    assert!((a.amplitude[100] / (2e-6 * w(f)) - 1.0).abs() < 1e-9);
    assert!((a.amplitude[700] / (3e-8 * w(g)) - 1.0).abs() < 1e-9);
    assert_eq!(a.amplitude[0], 0.0);
}
