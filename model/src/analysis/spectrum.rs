//! Amplitude spectrum of a uniformly sampled signal (rustfft), with a Hann window, an amplitude-true
//! normalisation, a frequency axis in Hz and in orders of the stage-I mesh frequency f_I, peak picking and the
//! identification of the mesh-frequency lines of MODEL.md §5 step 5.
//!
//! A line is *present* when it is a local peak standing [`PRESENCE_FACTOR`] above the local floor (the median of
//! its neighbouring bins, its own leakage bins excluded), whatever the largest line is; how large it is against the
//! largest line is reported beside it ([`IdentifiedLine::relative_amplitude`]).

use crate::math;
use rustfft::{FftPlanner, num_complex::Complex};
use thiserror::Error;

/// Why a spectrum could not be computed.
#[derive(Debug, Error, PartialEq)]
pub enum SpectrumError {
    #[error("spectrum needs at least 4 samples, got {n}")]
    TooFewSamples { n: usize },
    #[error("sample interval dt = {dt} must be finite and > 0")]
    BadSampleInterval { dt: f64 },
    #[error("sample {index} is not finite ({value})")]
    NonFiniteSample { index: usize, value: f64 },
}

/// Window applied before the FFT.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Window {
    /// No window (rectangular): exact amplitudes for lines on a bin, strong leakage otherwise.
    Rectangular,
    /// Hann window w_n = ½(1 − cos(2πn/N)); amplitudes corrected by its coherent gain ½.
    Hann,
}

impl Window {
    fn weights(self, n: usize) -> Vec<f64> {
        match self {
            Window::Rectangular => vec![1.0; n],
            // periodic Hann: the DFT-even form keeps on-bin lines exact
            Window::Hann => (0..n)
                .map(|i| 0.5 * (1.0 - math::cos(2.0 * std::f64::consts::PI * i as f64 / n as f64)))
                .collect(),
        }
    }
}

/// A single-sided amplitude spectrum: a sinusoid A·sin(2πft) on a bin shows amplitude A at f.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Bin frequencies, 0 … Nyquist [Hz, or 1/(unit of the sample interval)].
    pub frequency: Vec<f64>,
    /// Amplitude per bin [unit of the signal]. The mean (bin 0) is removed before the FFT.
    pub amplitude: Vec<f64>,
    /// Bin spacing 1/(N·dt).
    pub resolution: f64,
}

/// Amplitude spectrum of `signal` sampled every `dt`. The mean is removed first so the static deflection does not
/// dominate; the result is single-sided and corrected for the window's coherent gain.
pub fn amplitude_spectrum(
    signal: &[f64],
    dt: f64,
    window: Window,
) -> Result<Spectrum, SpectrumError> {
    let n = signal.len();
    if n < 4 {
        return Err(SpectrumError::TooFewSamples { n });
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(SpectrumError::BadSampleInterval { dt });
    }
    if let Some((index, &value)) = signal.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(SpectrumError::NonFiniteSample { index, value });
    }
    let mean = signal.iter().sum::<f64>() / n as f64;
    let weights = window.weights(n);
    let coherent_gain = weights.iter().sum::<f64>() / n as f64;
    let mut buffer: Vec<Complex<f64>> = signal
        .iter()
        .zip(&weights)
        .map(|(x, w)| Complex::new((x - mean) * w, 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buffer);
    let n_bins = n / 2 + 1;
    let scale = 1.0 / (n as f64 * coherent_gain);
    let amplitude = (0..n_bins)
        .map(|k| {
            // single-sided: double every bin except DC and (for even N) Nyquist
            let fold = if k == 0 || (n % 2 == 0 && k == n / 2) {
                1.0
            } else {
                2.0
            };
            fold * buffer[k].norm() * scale
        })
        .collect();
    let resolution = 1.0 / (n as f64 * dt);
    let frequency = (0..n_bins).map(|k| k as f64 * resolution).collect();
    Ok(Spectrum {
        frequency,
        amplitude,
        resolution,
    })
}

impl Spectrum {
    /// The frequency axis in orders of `reference` (e.g. f_I): f / f_ref.
    pub fn orders(&self, reference: f64) -> Vec<f64> {
        self.frequency.iter().map(|f| f / reference).collect()
    }

    /// Amplitude scaled so that the largest bin is 1 (the paper's "normalised FFT").
    pub fn normalised(&self) -> Spectrum {
        let max = self.amplitude.iter().cloned().fold(0.0, f64::max);
        let factor = if max > 0.0 { 1.0 / max } else { 1.0 };
        Spectrum {
            frequency: self.frequency.clone(),
            amplitude: self.amplitude.iter().map(|a| a * factor).collect(),
            resolution: self.resolution,
        }
    }

    /// The spectrum of the `order`-th time derivative of the signal: amplitude × (2πf)^order. With the Hann
    /// window the product rule adds the window's derivative, whose spectrum has only the bins ±1: at bin k the
    /// error is about 1/(2k) of the neighbouring bins. Why: the acceleration of a gear mesh jumps when a pair enters
    /// or leaves, so its sampled spectrum folds a slowly decaying tail onto every bin; the displacement is smooth
    /// enough for its samples to be alias-free, and this turns its spectrum into the acceleration's.
    pub fn derivative(&self, order: i32) -> Spectrum {
        Spectrum {
            frequency: self.frequency.clone(),
            amplitude: self
                .frequency
                .iter()
                .zip(&self.amplitude)
                .map(|(f, a)| a * (2.0 * std::f64::consts::PI * f).powi(order))
                .collect(),
            resolution: self.resolution,
        }
    }

    /// Local maxima above `min_amplitude`, largest first, at most `max_peaks`.
    pub fn peaks(&self, min_amplitude: f64, max_peaks: usize) -> Vec<Peak> {
        let a = &self.amplitude;
        let mut peaks: Vec<Peak> = (1..a.len().saturating_sub(1))
            .filter(|&k| a[k] >= min_amplitude && a[k] > a[k - 1] && a[k] >= a[k + 1])
            .map(|k| Peak {
                bin: k,
                frequency: self.frequency[k],
                amplitude: a[k],
            })
            .collect();
        peaks.sort_by(|p, q| q.amplitude.total_cmp(&p.amplitude));
        peaks.truncate(max_peaks);
        peaks
    }

    /// The largest amplitude within ±`half_width_bins` of frequency `f`, and its bin.
    fn max_near(&self, f: f64, half_width_bins: usize) -> Option<(usize, f64)> {
        if !(f.is_finite() && f >= 0.0) {
            return None;
        }
        let centre = (f / self.resolution).round() as usize;
        if centre >= self.amplitude.len() {
            return None;
        }
        let lo = centre.saturating_sub(half_width_bins);
        let hi = (centre + half_width_bins).min(self.amplitude.len() - 1);
        (lo..=hi)
            .map(|k| (k, self.amplitude[k]))
            .max_by(|x, y| x.1.total_cmp(&y.1))
    }

    /// The local floor at `bin`: the median amplitude of the bins within ±`half_width` (DC excluded), leaving out
    /// the bins within ±`leakage` of `bin`, which carry the line's own main lobe. 0 when no bin remains.
    fn floor_around(&self, bin: usize, half_width: usize, leakage: usize) -> f64 {
        let last = self.amplitude.len() - 1;
        let lo = bin.saturating_sub(half_width).max(1);
        let hi = (bin + half_width).min(last);
        let mut values: Vec<f64> = (lo..=hi)
            .filter(|k| k.abs_diff(bin) > leakage)
            .map(|k| self.amplitude[k])
            .collect();
        if values.is_empty() {
            return 0.0;
        }
        values.sort_by(f64::total_cmp);
        values[values.len() / 2]
    }
}

/// A local maximum of a spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    pub bin: usize,
    pub frequency: f64,
    pub amplitude: f64,
}

/// A named spectral line at a fixed order of f_I.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralLine {
    /// Label used in files and plots (`f_I`, `2f_II`, `f_I-f_d`, …).
    pub label: &'static str,
    /// Frequency in orders of f_I.
    pub order: f64,
}

/// Stage-II mesh frequency in orders of f_I: z_II1/z_I2 = 36/100 = 9/25 (MODEL.md §5 step 6).
pub const ORDER_F_II: f64 = 9.0 / 25.0;
/// Planetary mesh frequency in orders of f_I (MODEL.md §5 step 6).
pub const ORDER_F_SP: f64 = 7.0 / 80.0;
/// Rotation frequency of the cracked input gear I1 (29 teeth) in orders of f_I (MODEL.md §5 step 5).
pub const ORDER_F_D: f64 = 1.0 / 29.0;

/// The lines of MODEL.md §5 step 5: f_I, f_II, 2f_II, f_I−f_II, ½f_I, f_d, f_I±f_d, f_sp.
pub const GEAR_TRAIN_LINES: [SpectralLine; 9] = [
    SpectralLine {
        label: "f_I",
        order: 1.0,
    },
    SpectralLine {
        label: "f_II",
        order: ORDER_F_II,
    },
    SpectralLine {
        label: "2f_II",
        order: 2.0 * ORDER_F_II,
    },
    SpectralLine {
        label: "f_I-f_II",
        order: 1.0 - ORDER_F_II,
    },
    SpectralLine {
        label: "f_I/2",
        order: 0.5,
    },
    SpectralLine {
        label: "f_d",
        order: ORDER_F_D,
    },
    SpectralLine {
        label: "f_I-f_d",
        order: 1.0 - ORDER_F_D,
    },
    SpectralLine {
        label: "f_I+f_d",
        order: 1.0 + ORDER_F_D,
    },
    SpectralLine {
        label: "f_sp",
        order: ORDER_F_SP,
    },
];

/// Presence factor of a line over its local floor: 10× (20 dB). Why this value: in a broadband (chaotic or
/// noisy) spectrum the Hann-windowed bin amplitudes are close to Rayleigh-distributed, and a Rayleigh variable
/// exceeds 10× its median with probability exp(−(10·1.177)²/2) ≈ 1e-30, while 3× already happens with 2e-3 per bin
/// (so a 3× rule over nine lines and ±1 bin gives a false line in a few percent of chaotic windows). And it
/// separates the measured physics cleanly: the crack sidebands f_I ± f_d of case C stand 100–650× above their floor
/// in an 80-revolution window, the same bins of the healthy case B ≤ 1.7× (tests/crack_sidebands.rs).
pub const PRESENCE_FACTOR: f64 = 10.0;

/// Fraction of the largest bin at which a line is visible on the paper's normalised (largest bin = 1), linear
/// plots. Reported, never part of presence: the crack sidebands are physically present at 0.03–0.5 % of f_I.
pub const VISIBLE_FRACTION: f64 = 0.01;

/// How a line is declared present.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineCriteria {
    /// Search half-width around the expected frequency [bins].
    pub half_width_bins: usize,
    /// The line must be at least this multiple of its local floor (the peak-to-floor ratio).
    pub min_prominence: f64,
    /// Half-width of the window whose median is the local floor [bins].
    pub floor_half_width_bins: usize,
    /// Bins within this distance of the peak are its own leakage and are left out of the floor [bins].
    pub leakage_half_width_bins: usize,
}

impl Default for LineCriteria {
    /// ±1 bin search (an off-bin line peaks on one of the two bins next to it); floor over ±20 bins without the
    /// peak's ±2 bins (the Hann main lobe is 4 bins wide); presence at [`PRESENCE_FACTOR`].
    fn default() -> Self {
        Self {
            half_width_bins: 1,
            min_prominence: PRESENCE_FACTOR,
            floor_half_width_bins: 20,
            leakage_half_width_bins: 2,
        }
    }
}

impl LineCriteria {
    /// For a window in which every line sits exactly on a bin (whole revolutions of every gear involved): no search
    /// width, so a line of the train one bin away cannot stand in for the one looked up.
    pub fn on_bin() -> Self {
        Self {
            half_width_bins: 0,
            ..Self::default()
        }
    }
}

/// A line of [`GEAR_TRAIN_LINES`] looked up in a spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifiedLine {
    pub label: &'static str,
    /// Expected frequency order · f_I.
    pub expected_frequency: f64,
    /// Frequency of the largest bin within the search window.
    pub frequency: f64,
    /// Amplitude of that bin [unit of the signal].
    pub amplitude: f64,
    /// Local floor: the median of the bins within ±`floor_half_width_bins`, the peak's leakage bins excluded
    /// [unit of the signal].
    pub floor: f64,
    /// Peak-to-floor ratio amplitude / floor [-] (infinite on an exactly zero floor).
    pub prominence: f64,
    /// Amplitude / the spectrum's largest bin [-]: how the line shows on a normalised plot. Reported only.
    pub relative_amplitude: f64,
    /// The line is a local maximum of the spectrum, its bin lies nearer to this line than to any other of the list,
    /// and it stands at least `min_prominence` above its local floor. Independent of the largest line.
    pub present: bool,
}

impl IdentifiedLine {
    /// Present and at least [`VISIBLE_FRACTION`] of the largest bin: what the eye sees on a normalised linear plot
    /// (the paper's "only f_I" statements are of this kind).
    pub fn visible(&self) -> bool {
        self.present && self.relative_amplitude >= VISIBLE_FRACTION
    }
}

/// Looks up each of `lines` (orders of `f_mesh_i`) in `spectrum`. Lines above Nyquist are skipped.
pub fn identify_lines(
    spectrum: &Spectrum,
    f_mesh_i: f64,
    lines: &[SpectralLine],
    criteria: &LineCriteria,
) -> Vec<IdentifiedLine> {
    let global_max = spectrum.amplitude.iter().cloned().fold(0.0, f64::max);
    let last = spectrum.amplitude.len() - 1;
    lines
        .iter()
        .filter_map(|line| {
            let expected = line.order * f_mesh_i;
            let (bin, amplitude) = spectrum.max_near(expected, criteria.half_width_bins)?;
            let floor = spectrum.floor_around(
                bin,
                criteria.floor_half_width_bins,
                criteria.leakage_half_width_bins,
            );
            let prominence = if floor > 0.0 {
                amplitude / floor
            } else if amplitude > 0.0 {
                f64::INFINITY
            } else {
                0.0
            };
            // a bin on the skirt of a neighbouring stronger line is not a line of its own
            let local_max = bin > 0
                && bin < last
                && amplitude > spectrum.amplitude[bin - 1]
                && amplitude >= spectrum.amplitude[bin + 1];
            // at a coarse resolution two lines can share a bin: it belongs to the nearer expected frequency
            let f = spectrum.frequency[bin];
            let nearest = lines
                .iter()
                .min_by(|a, b| {
                    (a.order * f_mesh_i - f)
                        .abs()
                        .total_cmp(&(b.order * f_mesh_i - f).abs())
                })
                .is_some_and(|l| l.label == line.label);
            let present = local_max && nearest && prominence >= criteria.min_prominence;
            Some(IdentifiedLine {
                label: line.label,
                expected_frequency: expected,
                frequency: spectrum.frequency[bin],
                amplitude,
                floor,
                prominence,
                relative_amplitude: if global_max > 0.0 {
                    amplitude / global_max
                } else {
                    0.0
                },
                present,
            })
        })
        .collect()
}
