//! Largest Lyapunov exponent from a perturbed twin trajectory (Benettin's renormalisation): a base and a twin
//! state are advanced interval by interval by the same flow map; after each interval the separation is measured,
//! its logarithmic growth accumulated, and the twin pulled back to the initial separation along the same direction.
//!
//! Generic over the flow map, so it is testable on a map (logistic, Hénon) or on any ODE.

use crate::math;
use thiserror::Error;

/// Why the estimate could not be made.
#[derive(Debug, Error, PartialEq)]
pub enum LyapunovError<E> {
    #[error("the flow map failed: {0}")]
    Flow(E),
    #[error("initial separation d0 = {d0} must be finite and > 0")]
    BadSeparation { d0: f64 },
    #[error("need at least one interval, got {n_intervals}")]
    NoIntervals { n_intervals: usize },
    #[error("weights have length {weights}, state has length {state}")]
    WeightLength { weights: usize, state: usize },
    #[error("all weights are zero: no direction to perturb")]
    NoPerturbedComponent,
    #[error("the separation became {separation} after interval {interval} (not finite or zero)")]
    DegenerateSeparation { separation: f64, interval: usize },
}

/// Which of the two trajectories a flow-map call advances (a stateful integrator may keep one per trajectory).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trajectory {
    Base,
    Twin,
}

/// Settings of the twin-trajectory estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct LyapunovParams {
    /// Initial (and renormalised) weighted separation [units of the state].
    pub d0: f64,
    /// Intervals run before accumulation starts, so the separation aligns with the leading direction.
    pub n_transient: usize,
    /// Intervals accumulated.
    pub n_intervals: usize,
    /// Per-component weights of the separation norm; a zero weight excludes a component (e.g. a mesh phase, which
    /// is a neutral time shift). `None`: every component with weight 1.
    pub weights: Option<Vec<f64>>,
}

/// The estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LyapunovEstimate {
    /// Mean logarithmic growth per interval [1/interval]; divide by the interval length for a rate per unit time.
    pub per_interval: f64,
    /// Number of intervals accumulated.
    pub n_intervals: usize,
}

fn weighted_distance(a: &[f64], b: &[f64], weights: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(weights)
        .map(|((x, y), w)| w * (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Estimates the largest Lyapunov exponent of the flow map `advance(which, k, state)`, which must move `state`
/// from the start of interval k to its end. `base` is advanced in place and ends at the final state.
pub fn largest_exponent<E>(
    base: &mut [f64],
    params: &LyapunovParams,
    mut advance: impl FnMut(Trajectory, usize, &mut [f64]) -> Result<(), E>,
) -> Result<LyapunovEstimate, LyapunovError<E>> {
    let n = base.len();
    if !(params.d0.is_finite() && params.d0 > 0.0) {
        return Err(LyapunovError::BadSeparation { d0: params.d0 });
    }
    if params.n_intervals == 0 {
        return Err(LyapunovError::NoIntervals { n_intervals: 0 });
    }
    let weights = match &params.weights {
        Some(w) if w.len() != n => {
            return Err(LyapunovError::WeightLength {
                weights: w.len(),
                state: n,
            });
        }
        Some(w) => w.clone(),
        None => vec![1.0; n],
    };
    let active: Vec<bool> = weights.iter().map(|&w| w > 0.0).collect();
    if !active.iter().any(|&a| a) {
        return Err(LyapunovError::NoPerturbedComponent);
    }
    // initial direction: equal weighted components (a fixed, reproducible choice)
    let mut twin: Vec<f64> = base.to_vec();
    let raw: Vec<f64> = weights
        .iter()
        .map(|&w| if w > 0.0 { 1.0 / w.sqrt() } else { 0.0 })
        .collect();
    let zero = vec![0.0; n];
    let raw_norm = weighted_distance(&raw, &zero, &weights);
    for i in 0..n {
        twin[i] += params.d0 * raw[i] / raw_norm;
    }
    let mut log_sum = 0.0;
    let total = params.n_transient + params.n_intervals;
    for k in 0..total {
        advance(Trajectory::Base, k, base).map_err(LyapunovError::Flow)?;
        advance(Trajectory::Twin, k, &mut twin).map_err(LyapunovError::Flow)?;
        let d = weighted_distance(base, &twin, &weights);
        if !(d.is_finite() && d > 0.0) {
            return Err(LyapunovError::DegenerateSeparation {
                separation: d,
                interval: k,
            });
        }
        if k >= params.n_transient {
            log_sum += math::ln(d / params.d0);
        }
        // pull the twin back to distance d0 along the current separation; excluded components follow the base
        for i in 0..n {
            twin[i] = if active[i] {
                base[i] + (twin[i] - base[i]) * params.d0 / d
            } else {
                base[i]
            };
        }
    }
    Ok(LyapunovEstimate {
        per_interval: log_sum / params.n_intervals as f64,
        n_intervals: params.n_intervals,
    })
}
