//! Poincaré sections: samples of a trajectory at exact multiples n·T of a section period, taken from a continuous
//! (dense-output) interpolant, never from the nearest integration step (MODEL.md §11).

use thiserror::Error;

/// Why a section could not be taken.
#[derive(Debug, Error, PartialEq)]
pub enum PoincareError {
    #[error("section period {period} must be finite and > 0 (Omega_I = 0 has no Poincare section)")]
    BadPeriod { period: f64 },
    #[error("section index range {first}..={last} is empty")]
    EmptyRange { first: u64, last: u64 },
    #[error("section time {t} lies outside the sampled interval [{t_start}, {t_end}]")]
    OutOfRange { t: f64, t_start: f64, t_end: f64 },
    #[error("samples need strictly increasing times: t[{index}] = {t} does not follow {previous}")]
    NotIncreasing { index: usize, t: f64, previous: f64 },
    #[error("series lengths differ: {times} times, {values} values, {slopes} slopes")]
    LengthMismatch {
        times: usize,
        values: usize,
        slopes: usize,
    },
}

/// Which period the section is taken at (MODEL.md §5 steps 4 and 6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SectionPeriod {
    /// The stage-I mesh period T_I = 2π/Ω_I, as the paper.
    MeshI,
    /// The true excitation period 400 T_I: Ω_II/Ω_I = 9/25 and Ω_sp/Ω_I = 7/80 repeat together only then.
    Forcing,
}

/// Number of stage-I mesh periods in one full excitation period (MODEL.md §5 step 6).
pub const MESH_PERIODS_PER_FORCING_PERIOD: u64 = 400;

impl SectionPeriod {
    /// The section period in dimensionless time for a stage-I mesh frequency `omega_i` (Ω_I).
    pub fn period(self, omega_i: f64) -> Result<f64, PoincareError> {
        let t_mesh = 2.0 * std::f64::consts::PI / omega_i;
        let period = match self {
            SectionPeriod::MeshI => t_mesh,
            SectionPeriod::Forcing => MESH_PERIODS_PER_FORCING_PERIOD as f64 * t_mesh,
        };
        if period.is_finite() && period > 0.0 {
            Ok(period)
        } else {
            Err(PoincareError::BadPeriod { period })
        }
    }
}

/// The section times n·`period` for n = `first` ..= `last`, each computed as a product (no accumulated sum).
pub fn section_times(period: f64, first: u64, last: u64) -> Result<Vec<f64>, PoincareError> {
    if !(period.is_finite() && period > 0.0) {
        return Err(PoincareError::BadPeriod { period });
    }
    if last < first {
        return Err(PoincareError::EmptyRange { first, last });
    }
    Ok((first..=last).map(|n| n as f64 * period).collect())
}

/// Samples an interpolant `eval(t, out)` (e.g. a solver's dense output) at every section time.
pub fn sample_interpolant<E>(
    times: &[f64],
    dimension: usize,
    mut eval: impl FnMut(f64, &mut [f64]) -> Result<(), E>,
) -> Result<Vec<Vec<f64>>, E> {
    times
        .iter()
        .map(|&t| {
            let mut out = vec![0.0; dimension];
            eval(t, &mut out)?;
            Ok(out)
        })
        .collect()
}

/// A scalar trajectory stored as samples of value and slope (x_k, ẋ_k at t_k), interpolated by cubic Hermite
/// polynomials: C¹, and exact for any cubic polynomial in t.
#[derive(Debug, Clone, Copy)]
pub struct HermiteSeries<'a> {
    times: &'a [f64],
    values: &'a [f64],
    slopes: &'a [f64],
}

impl<'a> HermiteSeries<'a> {
    /// Checks lengths and strict monotonicity of the sample times.
    pub fn new(
        times: &'a [f64],
        values: &'a [f64],
        slopes: &'a [f64],
    ) -> Result<Self, PoincareError> {
        if times.len() != values.len() || times.len() != slopes.len() || times.len() < 2 {
            return Err(PoincareError::LengthMismatch {
                times: times.len(),
                values: values.len(),
                slopes: slopes.len(),
            });
        }
        for (index, pair) in times.windows(2).enumerate() {
            if !(pair[1] > pair[0]) {
                return Err(PoincareError::NotIncreasing {
                    index: index + 1,
                    t: pair[1],
                    previous: pair[0],
                });
            }
        }
        Ok(Self {
            times,
            values,
            slopes,
        })
    }

    /// Value and slope at `t` inside the sampled interval.
    pub fn eval(&self, t: f64) -> Result<(f64, f64), PoincareError> {
        let (t_start, t_end) = (self.times[0], self.times[self.times.len() - 1]);
        if !(t >= t_start && t <= t_end) {
            return Err(PoincareError::OutOfRange { t, t_start, t_end });
        }
        // the interval [t_k, t_{k+1}] holding t
        let k = self
            .times
            .partition_point(|&s| s <= t)
            .clamp(1, self.times.len() - 1)
            - 1;
        let h = self.times[k + 1] - self.times[k];
        let s = (t - self.times[k]) / h;
        let (x0, x1) = (self.values[k], self.values[k + 1]);
        let (m0, m1) = (self.slopes[k] * h, self.slopes[k + 1] * h);
        let s2 = s * s;
        let s3 = s2 * s;
        let value = (2.0 * s3 - 3.0 * s2 + 1.0) * x0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * x1
            + (s3 - s2) * m1;
        let slope = ((6.0 * s2 - 6.0 * s) * x0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * x1
            + (3.0 * s2 - 2.0 * s) * m1)
            / h;
        Ok((value, slope))
    }

    /// The section points (x, ẋ) at every time of `times`.
    pub fn section(&self, times: &[f64]) -> Result<Vec<[f64; 2]>, PoincareError> {
        times
            .iter()
            .map(|&t| self.eval(t).map(|(x, v)| [x, v]))
            .collect()
    }
}
