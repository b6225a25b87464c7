//! Hand-computed checks of the diagnostic chain: every reference number is derived in its comment from the
//! definition, not by the code under test.

use super::*;
use crate::math;
use std::f64::consts::PI;

/// `order` cycles per revolution of `n` samples, sample j at angle 2π j / n.
fn tone(n: usize, order: f64, amplitude: f64, phase: f64) -> Vec<f64> {
    (0..n)
        .map(|j| amplitude * math::cos(2.0 * PI * order * j as f64 / n as f64 + phase))
        .collect()
}

fn add(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x + y).collect()
}

#[test]
fn gaussian_white_noise_has_kurtosis_three() {
    // The sample kurtosis of n Gaussian samples has standard error √(24/n) (Kendall & Stuart): n = 200 000 gives
    // 0.011, the tolerance is 5.5 of them. Mean and variance: standard errors 1/√n = 0.0022 and √(2/n) = 0.0032.
    let n = 200_000;
    let x = GaussianNoise::new(7).samples(n, 1.0);
    let mean = x.iter().sum::<f64>() / n as f64;
    assert!(mean.abs() < 0.011, "mean {mean}");
    assert!((moments::variance(&x) - 1.0).abs() < 0.016);
    let k = moments::kurtosis("noise", &x).unwrap();
    assert!((k - 3.0).abs() < 0.06, "kurtosis of white noise {k}");
}

#[test]
fn fm4_of_white_noise_is_three() {
    // Removing orders from Gaussian noise leaves Gaussian noise: FM4 ≈ 3 with standard error √(24/65 536) =
    // 0.019; tolerance five of them.
    let x = GaussianNoise::new(11).samples(65_536, 2.5);
    let ci = condition_indicators(&x, &IndicatorSettings::standard(29), None).unwrap();
    assert!((ci.fm4 - 3.0).abs() < 0.1, "FM4 of white noise {}", ci.fm4);
    // NA4 without a baseline is the kurtosis of the residual, also Gaussian
    assert!((ci.na4 - 3.0).abs() < 0.1, "NA4 of white noise {}", ci.na4);
}

#[test]
fn a_sinusoid_has_kurtosis_one_and_a_half() {
    // cos⁴ averages 3/8 and cos² 1/2 over whole periods (here 7 periods in 1000 samples, 4·7 < 1000):
    // m4 / m2² = (3/8) / (1/4) = 1.5 exactly.
    let x = tone(1000, 7.0, 2.0, 0.3);
    assert!((moments::kurtosis("tone", &x).unwrap() - 1.5).abs() < 1e-12);
}

#[test]
fn the_difference_signal_removes_the_mesh_harmonics_and_first_sidebands() {
    // z = 8 on 64 samples: harmonics 8, 16, 24, 32 and sidebands 7, 9, 15, 17, 23, 25, 31 (33 is −31); orders 1
    // and 2 … 6 stay.
    let mesh = MeshOrders::first_order(8);
    let harmonics: Vec<usize> = (0..=32).filter(|&m| mesh.is_harmonic(m)).collect();
    let sidebands: Vec<usize> = (0..=32).filter(|&m| mesh.is_sideband(m)).collect();
    assert_eq!(harmonics, [8, 16, 24, 32]);
    assert_eq!(sidebands, [7, 9, 15, 17, 23, 25, 31]);
}

/// The once-per-revolution impulse case: 64 samples, z = 8, the mesh tone 3 cos 8θ and a healthy pattern sin 4θ
/// (order 4 is neither a harmonic nor a sideband, and sin 4θ vanishes at every 8th sample), with or without an
/// impulse of height 8 at sample 0.
fn impulse_case(impulse: bool) -> Vec<f64> {
    let mut x = add(&tone(64, 8.0, 3.0, 0.0), &tone(64, 4.0, 1.0, -PI / 2.0));
    if impulse {
        x[0] += 8.0;
    }
    x
}

#[test]
fn a_once_per_revolution_impulse_raises_fm4_and_na4_by_the_hand_computed_amounts() {
    // Healthy: residual = difference = sin 4θ, so FM4 = NA4 = 1.5 (a sinusoid), and its variance is 1/2.
    //
    // Residual of the impulse 8δ: removing orders 0, 8, …, 56 subtracts (8/N)·Σ_k e^{i2π 8k n/64} = 8·(1/8) at
    // n ≡ 0 (mod 8): r = 8·7/8 = 7 at n = 0, −1 at n = 8 … 56, 0 elsewhere. sin 4θ is 0 exactly there, so the
    // sums split: Σr² = 32 + 49 + 7 = 88, Σr⁴ = 24 + 2401 + 7 = 2432 (Σ sin⁴ = 3·64/8 = 24).
    // NA4 against the healthy variance 1/2: (2432/64) / (1/2)² = 152.
    //
    // Difference: the impulse also loses orders 8k ± 1 (k = 1 … 7 on the 64 bins, 22 bins with the harmonics):
    // b = 8δ − (1/8)[8 (1 + 2cos φ)·[n ≡ 0 mod 8] − 2cos φ], φ = 2πn/64. In units of 1/8: b(0) = 42/8;
    // b(8j) = −(8 + 14 cos(πj/4))/8, i.e. −(8 ± 7√2)/8 (j = 1, 7 and 3, 5), −1 (j = 2, 6), +6/8 (j = 4); and
    // b = (1/4) cos φ at the other 56 samples. Σb² = 42 (Parseval: 64·(1 − 22/64)). Σb⁴·4096 = 42⁴ + 4·51 332
    // + 2·4096 + 6⁴ + 16·(24 − 3) = 3 326 848 ((8 ± 7√2)⁴ = 51 332 ± 36 288√2), so Σb⁴ = 812.21875.
    // Cross terms with sin 4θ: Σ sin³4θ cos φ = Σ sin 4θ cos³φ = 0 and Σ sin²4θ cos²φ = 64/4, so
    // Σd⁴ = 24 + 6·(1/4)²·16 + 812.21875 = 842.21875, Σd² = 32 + 42 = 74.
    // FM4 = 64 · 842.21875 / 74² = 53 902 / 5 476 = 9.84332.
    let settings = IndicatorSettings::standard(8);
    let healthy = impulse_case(false);
    let baseline =
        HealthyBaseline::from_records(std::slice::from_ref(&healthy), &settings).unwrap();
    assert!((baseline.residual_variance - 0.5).abs() < 1e-12);
    let before = condition_indicators(&healthy, &settings, Some(&baseline)).unwrap();
    let after = condition_indicators(&impulse_case(true), &settings, Some(&baseline)).unwrap();
    assert!(
        (before.fm4 - 1.5).abs() < 1e-9,
        "healthy FM4 {}",
        before.fm4
    );
    assert!(
        (before.na4 - 1.5).abs() < 1e-9,
        "healthy NA4 {}",
        before.na4
    );
    assert!(
        (after.fm4 - 53_902.0 / 5_476.0).abs() < 1e-9,
        "FM4 {}",
        after.fm4
    );
    assert!((after.na4 - 152.0).abs() < 1e-9, "NA4 {}", after.na4);
    // without a baseline NA4 is the residual's kurtosis, 64·2432/88² = 20.0992
    let own = condition_indicators(&impulse_case(true), &settings, None).unwrap();
    assert!((own.na4 - 64.0 * 2432.0 / 88.0_f64.powi(2)).abs() < 1e-9);
}

#[test]
fn amplitude_indicators_of_hand_made_spectra() {
    // 3 cos 8θ + sin 4θ: FM0 = peak-to-peak / A(8); ER = RMS(sin 4θ) / RMS(3 cos 8θ) = 1/3.
    let settings = IndicatorSettings::standard(8);
    let x = impulse_case(false);
    let ci = condition_indicators(&x, &settings, None).unwrap();
    let (hi, lo) = x
        .iter()
        .fold((f64::MIN, f64::MAX), |(h, l), v| (h.max(*v), l.min(*v)));
    assert!((ci.fm0 - (hi - lo) / 3.0).abs() < 1e-12);
    assert!((ci.energy_ratio - 1.0 / 3.0).abs() < 1e-12);
    // cos 8θ + 0.2 cos 7θ + 0.1 cos 9θ + 0.05 cos 6θ: SL = 0.3, SER = 0.35 (orders 5 … 11), SLF = 0.3 / σ with
    // σ² = (1 + 0.04 + 0.01 + 0.0025) / 2 = 0.52625. A pure cos 8θ sampled at its peaks has FM0 = 2.
    let lines = [(8.0, 1.0), (7.0, 0.2), (9.0, 0.1), (6.0, 0.05)];
    let x = lines.iter().fold(vec![0.0; 64], |acc, &(o, a)| {
        add(&acc, &tone(64, o, a, 0.0))
    });
    let ci = condition_indicators(&x, &settings, None).unwrap();
    assert!((ci.sideband_level - 0.3).abs() < 1e-12);
    assert!((ci.sideband_energy_ratio - 0.35).abs() < 1e-12);
    assert!((ci.sideband_level_factor - 0.3 / 0.52625_f64.sqrt()).abs() < 1e-12);
    let pure = condition_indicators(&tone(64, 8.0, 1.0, 0.0), &settings, None);
    // its difference signal is zero: FM4 has no value, and the error says so
    assert!(matches!(
        pure,
        Err(DiagnosticsError::OutOfRange {
            name: "difference signal",
            ..
        })
    ));
}

#[test]
fn nb4_is_the_kurtosis_of_the_mesh_envelope() {
    // (1 + 0.4 cos θ) cos 8θ: orders 7, 8, 9 in the band 4 … 12; the analytic signal's modulus is 1 + 0.4 cos θ,
    // kurtosis 1.5, variance 0.4²/2 = 0.08. The tone 0.1 cos 3θ outside the band gives the difference signal
    // something to hold.
    let n = 256;
    let x: Vec<f64> = (0..n)
        .map(|j| {
            let th = 2.0 * PI * j as f64 / n as f64;
            (1.0 + 0.4 * math::cos(th)) * math::cos(8.0 * th) + 0.1 * math::cos(3.0 * th)
        })
        .collect();
    let settings = IndicatorSettings::standard(8);
    assert!((condition_indicators(&x, &settings, None).unwrap().nb4 - 1.5).abs() < 1e-9);
    let baseline = HealthyBaseline::from_records(&[x], &settings).unwrap();
    assert!((baseline.envelope_variance - 0.08).abs() < 1e-12);
}

/// `revolutions` revolutions of `n` samples of `signal(angle)`, the angle from 0.
fn angular(n: usize, revolutions: usize, signal: impl Fn(f64) -> f64) -> AngularSignal {
    let values = (0..n * revolutions)
        .map(|k| signal(2.0 * PI * k as f64 / n as f64))
        .collect();
    AngularSignal {
        values,
        samples_per_revolution: n,
        start_angle: 0.0,
    }
}

#[test]
fn averaging_cancels_what_is_not_locked_to_the_shaft() {
    // Order 10.5 over an even number of revolutions: consecutive revolutions cancel pairwise, exactly.
    let s = angular(128, 4, |th| math::cos(10.5 * th) + math::sin(3.0 * th));
    let avg = synchronous_average(&s).unwrap();
    for (j, v) in avg.values.iter().enumerate() {
        let locked = math::sin(3.0 * 2.0 * PI * j as f64 / 128.0);
        assert!((v - locked).abs() < 1e-12);
    }
    // Order 10.1 over 3 revolutions, sample 0: (cos 0 + cos 0.2π + cos 0.4π) / 3 = (1 + 0.809017 + 0.309017) / 3
    // = 0.706011.
    let s = angular(128, 3, |th| math::cos(10.1 * th));
    let avg = synchronous_average(&s).unwrap();
    assert!((avg.values[0] - 0.706_011).abs() < 1e-6);
    // White noise σ = 1 over 64 revolutions: σ/√64 = 0.125; the RMS over 1024 samples has a relative standard
    // error 1/√(2·1024) = 2.2 %, tolerance 10 %.
    let noise = GaussianNoise::new(3).samples(1024 * 64, 1.0);
    let s = AngularSignal {
        values: noise,
        samples_per_revolution: 1024,
        start_angle: 0.0,
    };
    let avg = synchronous_average(&s).unwrap();
    assert_eq!(avg.revolutions, 64);
    let rms = moments::variance(&avg.values).sqrt();
    assert!((rms - 0.125).abs() < 0.0125, "RMS after averaging {rms}");
}

#[test]
fn resampling_a_run_up_recovers_a_constant_order_tone() {
    // Speed 5 → 25 Hz linearly over 2 s (θ = 2π (5t + 5t²), 30 revolutions), sampled at 5 kHz; the signal is
    // order 7 of the shaft, cos 7θ, 175 Hz at the end (28 samples per cycle). At 64 samples per revolution the
    // resampled signal is cos(2π·7k/64): four-point interpolation errs by about (2π/28)⁴/24 ≈ 1e-4 of it.
    let fs = 5000.0;
    let t: Vec<f64> = (0..10_001).map(|i| i as f64 / fs).collect();
    let angle: Vec<f64> = t
        .iter()
        .map(|t| 2.0 * PI * (5.0 * t + 5.0 * t * t))
        .collect();
    let signal: Vec<f64> = angle.iter().map(|th| math::cos(7.0 * th)).collect();
    let s = resample_by_angle(&signal, &angle, 64).unwrap();
    assert_eq!(s.whole_revolutions(), 30);
    let worst = s
        .values
        .iter()
        .enumerate()
        .map(|(k, v)| (v - math::cos(2.0 * PI * 7.0 * k as f64 / 64.0)).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-3, "largest resampling error {worst}");
    let spectrum = OrderSpectrum::of(&synchronous_average(&s).unwrap().values);
    assert!((spectrum.amplitude(7) - 1.0).abs() < 1e-3);
    assert!(
        (0..=32)
            .filter(|&m| m != 7)
            .all(|m| spectrum.amplitude(m) < 1e-3)
    );
}

#[test]
fn bad_input_is_an_error_naming_the_variable() {
    let angle: Vec<f64> = (0..100).map(|i| i as f64 * 0.1).collect();
    let signal = vec![1.0; 100];
    let e = resample_by_angle(&[], &[], 16).unwrap_err();
    assert!(matches!(
        e,
        DiagnosticsError::TooShort {
            name: "signal",
            len: 0,
            ..
        }
    ));
    let mut nan = signal.clone();
    nan[5] = f64::NAN;
    let e = resample_by_angle(&nan, &angle, 16).unwrap_err();
    assert!(e.to_string().contains("`signal`[5] = NaN"), "{e}");
    let mut back = angle.clone();
    back[40] = back[39];
    let e = resample_by_angle(&signal, &back, 16).unwrap_err();
    assert!(matches!(
        e,
        DiagnosticsError::NonMonotonic {
            name: "angle",
            index: 40,
            ..
        }
    ));
    let e = resample_by_angle(&signal, &angle[..50], 16).unwrap_err();
    assert!(matches!(e, DiagnosticsError::LengthMismatch { .. }));
    let e = resample_by_angle(&signal, &angle, 1).unwrap_err();
    assert!(e.to_string().contains("samples_per_revolution"), "{e}");
    // 9.9 rad is one whole revolution: too few to average
    let one = resample_by_angle(&signal, &angle, 16).unwrap();
    let e = synchronous_average(&one).unwrap_err();
    assert_eq!(
        e,
        DiagnosticsError::TooFewRevolutions {
            name: "signal",
            revolutions: 1,
            min: 2
        }
    );
    let e = condition_indicators(&[0.0; 16], &IndicatorSettings::standard(29), None).unwrap_err();
    assert!(e.to_string().contains("`teeth` = 29"), "{e}");
}

#[test]
fn the_band_and_the_detection_length() {
    // 1, 2, 3: mean 2, sample standard deviation 1, band at 3σ: [−1, 5].
    let band = ScatterBand::of(&[1.0, 2.0, 3.0], 3.0).unwrap();
    assert_eq!((band.lower, band.upper), (-1.0, 5.0));
    let lengths = [0.0, 0.5, 1.0, 1.5];
    assert_eq!(
        detection_length(&band, &lengths, &[2.0, 4.9, 5.1, 2.0]).unwrap(),
        Some(1.0)
    );
    assert_eq!(detection_length(&band, &lengths, &[2.0; 4]).unwrap(), None);
    assert_eq!(
        detection_length(&band, &lengths, &[2.0, f64::NAN, 2.0, 2.0]).unwrap(),
        Some(0.5)
    );
    // sustained: from 1.0 on everything is outside in the first sweep; nothing in a sweep ending inside
    let rising = [2.0, 6.0, 5.1, 7.0];
    assert_eq!(
        detection_length(&band, &lengths, &rising).unwrap(),
        Some(0.5)
    );
    assert_eq!(
        sustained_detection_length(&band, &lengths, &rising).unwrap(),
        Some(0.5)
    );
    let relapsing = [6.0, 2.0, 5.1, 7.0];
    assert_eq!(
        sustained_detection_length(&band, &lengths, &relapsing).unwrap(),
        Some(1.0)
    );
    assert_eq!(
        sustained_detection_length(&band, &lengths, &[6.0, 6.0, 6.0, 2.0]).unwrap(),
        None
    );
    assert!(ScatterBand::of(&[1.0, 2.0], 3.0).is_err());
}

#[test]
fn the_noise_source_is_reproducible() {
    assert_eq!(
        GaussianNoise::new(5).samples(10, 1.0),
        GaussianNoise::new(5).samples(10, 1.0)
    );
    assert_ne!(
        GaussianNoise::new(5).samples(10, 1.0),
        GaussianNoise::new(6).samples(10, 1.0)
    );
}

#[test]
fn speed_ripple_integrates_the_acceleration_without_its_drift() {
    // α(t) = c + A ω cos ωt + B (7ω) cos 7ωt at n samples per revolution of ω, over whole revolutions. The
    // trapezoidal rule on cos(ωt) with step h gives (h/2) cot(θ/2) sin(kθ) at t_k = k h, θ = ωh (the sum of
    // cos(iθ), i = 0 … k, is 1/2 + sin((k + 1/2)θ) / (2 sin(θ/2))), so the ripple is
    // A g(θ₁) sin(kθ₁) + B g(θ₇) sin(kθ₇), g(θ) = (θ/2) cot(θ/2); its mean over whole revolutions is 0, and the
    // constant c (a uniform acceleration of the train) leaves nothing.
    let (n, revolutions, hz) = (64, 8, 40.0);
    let omega = 2.0 * PI * hz;
    let h = 1.0 / (hz * n as f64);
    let (c, a, b) = (-3.0, 0.02, 0.005);
    let samples = n * revolutions;
    let acceleration: Vec<f64> = (0..samples)
        .map(|k| {
            let t = k as f64 * h;
            c + a * omega * math::cos(omega * t) + b * 7.0 * omega * math::cos(7.0 * omega * t)
        })
        .collect();
    let g = |theta: f64| 0.5 * theta / math::tan(0.5 * theta);
    let (t1, t7) = (omega * h, 7.0 * omega * h);
    let ripple = speed_ripple(&acceleration, h).unwrap();
    assert_eq!(ripple.len(), samples);
    for (k, v) in ripple.iter().enumerate() {
        let expected = a * g(t1) * math::sin(k as f64 * t1) + b * g(t7) * math::sin(k as f64 * t7);
        assert!(
            (v - expected).abs() < 1e-12,
            "sample {k}: {v} against {expected}"
        );
    }
    // its synchronous average by the angle ωt (the targets 2π k / n, k = 0 … 8n − 1, fall on the samples: 8 whole
    // revolutions from the reference at sample 0) is one revolution of the same ripple, which repeats every n
    // samples
    let angle: Vec<f64> = (0..samples).map(|k| omega * k as f64 * h).collect();
    let tsa = synchronous_average(&resample_by_angle(&ripple, &angle, n).unwrap()).unwrap();
    assert_eq!(tsa.revolutions, revolutions);
    for (k, v) in tsa.values.iter().enumerate() {
        let expected = a * g(t1) * math::sin(k as f64 * t1) + b * g(t7) * math::sin(k as f64 * t7);
        assert!(
            (v - expected).abs() < 1e-9,
            "averaged sample {k}: {v} against {expected}"
        );
    }
}

#[test]
fn speed_ripple_names_bad_input() {
    let e = speed_ripple(&[1.0], 1e-3).unwrap_err().to_string();
    assert!(e.contains("`acceleration` has 1 samples"), "{e}");
    let e = speed_ripple(&[1.0, 2.0], 0.0).unwrap_err().to_string();
    assert!(e.contains("`dt` = 0") && e.contains("> 0 s"), "{e}");
    let e = speed_ripple(&[1.0, f64::NAN], 1e-3)
        .unwrap_err()
        .to_string();
    assert!(e.contains("`acceleration`[1] = NaN"), "{e}");
}
