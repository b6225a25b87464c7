//! Motion classifier for one operating point: periodic-n, quasi-periodic, 2T-quasi-periodic or chaotic, from the
//! Poincaré points (their spread, stride-n recurrence, two groups, closed curve), the excitation-locked test of
//! MODEL.md §13 and, when available, the largest Lyapunov exponent.
//!
//! Why not a count of distinct points: the gear train's excitation repeats only every 400 T_I (MODEL.md §5 step 6),
//! so every regular response shows hundreds of distinct points at T_I. "Locked" (the state after one full
//! excitation period returns to itself) separates regular from irregular motion; the geometry of the points then
//! says how the paper would have labelled it by eye.

use crate::math;
use serde::{Deserialize, Serialize};
use std::fmt;
use thiserror::Error;

/// A motion regime.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// The section points repeat with stride n (n = 1: one point).
    Periodic(u32),
    /// One group of points on a closed curve or band.
    QuasiPeriodic,
    /// Two alternating groups (the paper's 2T-quasi-periodic).
    TwoTQuasiPeriodic,
    /// Irregular: positive Lyapunov exponent, or scattered points that neither lock nor lie on a curve.
    Chaotic,
    /// The run was stopped by the divergence guard.
    Diverged,
}

impl Regime {
    /// The regime without its period (periodic-1 and periodic-3 are both "periodic"), as MODEL.md §7 compares.
    pub fn family(self) -> RegimeFamily {
        match self {
            Regime::Periodic(_) => RegimeFamily::Periodic,
            Regime::QuasiPeriodic => RegimeFamily::QuasiPeriodic,
            Regime::TwoTQuasiPeriodic => RegimeFamily::TwoTQuasiPeriodic,
            Regime::Chaotic => RegimeFamily::Chaotic,
            Regime::Diverged => RegimeFamily::Diverged,
        }
    }

    /// Parses the labels written by [`Display`](fmt::Display): `periodic-3`, `quasi-periodic`, `2T-quasi-periodic`,
    /// `chaotic`, `diverged`.
    pub fn parse(label: &str) -> Option<Regime> {
        match label {
            "quasi-periodic" => Some(Regime::QuasiPeriodic),
            "2T-quasi-periodic" => Some(Regime::TwoTQuasiPeriodic),
            "chaotic" => Some(Regime::Chaotic),
            "diverged" => Some(Regime::Diverged),
            other => other
                .strip_prefix("periodic-")?
                .parse()
                .ok()
                .map(Regime::Periodic),
        }
    }
}

impl fmt::Display for Regime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Regime::Periodic(n) => write!(f, "periodic-{n}"),
            Regime::QuasiPeriodic => write!(f, "quasi-periodic"),
            Regime::TwoTQuasiPeriodic => write!(f, "2T-quasi-periodic"),
            Regime::Chaotic => write!(f, "chaotic"),
            Regime::Diverged => write!(f, "diverged"),
        }
    }
}

/// A regime without the period of periodic motion: what the regime intervals are merged on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RegimeFamily {
    Periodic,
    QuasiPeriodic,
    TwoTQuasiPeriodic,
    Chaotic,
    Diverged,
}

impl fmt::Display for RegimeFamily {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RegimeFamily::Periodic => "periodic",
            RegimeFamily::QuasiPeriodic => "quasi-periodic",
            RegimeFamily::TwoTQuasiPeriodic => "2T-quasi-periodic",
            RegimeFamily::Chaotic => "chaotic",
            RegimeFamily::Diverged => "diverged",
        })
    }
}

/// Thresholds of the classifier (all dimensionless, relative to the RMS size of the section points).
#[derive(Debug, Clone, PartialEq)]
pub struct ClassifierParams {
    /// Largest stride n tried for periodic-n.
    pub max_period: u32,
    /// RMS spread of the points below this (relative to their RMS norm) is periodic-1; for n ≥ 2, a stride-n
    /// recurrence max ‖P_{k+n} − P_k‖ / scale below this is periodic-n.
    pub periodic_tolerance: f64,
    /// ‖y(800T) − y(400T)‖/‖y‖ below this is excitation-locked, i.e. regular (MODEL.md §13 measured 1e-6…1e-4).
    pub locked_tolerance: f64,
    /// A Lyapunov exponent above this [per section period] is chaos (MODEL.md §13: chaos +0.1…0.5 per forcing
    /// period, regular −0.01…−0.6).
    pub lyapunov_threshold: f64,
    /// Two groups: the even/odd centroid distance must exceed this multiple of the within-group RMS spread.
    pub group_separation: f64,
    /// A closed curve: the mean neighbour step of the angle-ordered points, relative to the mean radius and to the
    /// 2π/N step of N points evenly spread on a circle, must stay below this (a closed curve gives ≈ 1, a scattered
    /// cloud of 400 points ≈ 15–20).
    pub curve_roughness: f64,
}

impl Default for ClassifierParams {
    fn default() -> Self {
        Self {
            max_period: 8,
            periodic_tolerance: 1e-2,
            locked_tolerance: 1e-3,
            lyapunov_threshold: 0.01,
            group_separation: 2.0,
            curve_roughness: 5.0,
        }
    }
}

/// Why a point could not be classified.
#[derive(Debug, Error, PartialEq)]
pub enum ClassifyError {
    #[error("need at least {needed} section points, got {got}")]
    TooFewPoints { needed: usize, got: usize },
    #[error("section point {index} is not finite")]
    NonFinitePoint { index: usize },
}

/// What the classifier looked at, so a label can be checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Classification {
    pub regime: Regime,
    /// RMS norm of the section points (the scale of the relative measures).
    pub scale: f64,
    /// RMS distance of the points from their centroid / scale.
    pub spread: f64,
    /// Smallest stride-n recurrence and its n.
    pub best_recurrence: (u32, f64),
    /// Even/odd centroid distance / pooled within-group spread (large: two groups).
    pub group_separation: f64,
    /// Roughness of the angle-ordered point chain of each group (small: closed curve).
    pub roughness: f64,
    /// The excitation-locked ratio, if given.
    pub locked_ratio: Option<f64>,
    /// The Lyapunov exponent, if given [per section period].
    pub lyapunov: Option<f64>,
}

/// Classifies the section points `points` (e.g. (u_I, u̇_I) at n·T_I), optionally with the excitation-locked ratio
/// ‖y(800T) − y(400T)‖/‖y‖ and the largest Lyapunov exponent per section period.
pub fn classify(
    points: &[[f64; 2]],
    locked_ratio: Option<f64>,
    lyapunov: Option<f64>,
    params: &ClassifierParams,
) -> Result<Classification, ClassifyError> {
    // a stride n needs 2n + 4 points to be meaningful: fewer points try fewer strides
    let needed = 6;
    if points.len() < needed {
        return Err(ClassifyError::TooFewPoints {
            needed,
            got: points.len(),
        });
    }
    let max_period = params
        .max_period
        .min(((points.len() - 4) / 2) as u32)
        .max(1);
    if let Some(index) = points
        .iter()
        .position(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return Err(ClassifyError::NonFinitePoint { index });
    }
    let scale = (points
        .iter()
        .map(|p| p[0] * p[0] + p[1] * p[1])
        .sum::<f64>()
        / points.len() as f64)
        .sqrt()
        .max(f64::MIN_POSITIVE);
    let spread = rms_spread(points) / scale;
    let best_recurrence = (1..=max_period)
        .map(|n| (n, stride_recurrence(points, n as usize) / scale))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or((1, f64::INFINITY));
    let (even, odd): (Vec<[f64; 2]>, Vec<[f64; 2]>) = split_alternate(points);
    let pooled = ((rms_spread(&even).powi(2) + rms_spread(&odd).powi(2)) / 2.0).sqrt();
    let centre_gap = distance(centroid(&even), centroid(&odd));
    let group_separation = if pooled > 0.0 {
        centre_gap / pooled
    } else {
        f64::INFINITY
    };
    let two_groups = group_separation > params.group_separation;
    let roughness = if two_groups {
        curve_roughness_of(&even).max(curve_roughness_of(&odd))
    } else {
        curve_roughness_of(points)
    };

    let locked = locked_ratio.map(|r| r < params.locked_tolerance);
    let chaotic_exponent = lyapunov.map(|l| l > params.lyapunov_threshold);
    // periodic-1: the points sit on one spot (thinner than the tolerance, as a single dot of the diagram);
    // otherwise the smallest n ≥ 2 whose stride-n recurrence passes
    let periodic_n = if spread < params.periodic_tolerance {
        Some(1)
    } else {
        (2..=max_period)
            .find(|&n| stride_recurrence(points, n as usize) / scale < params.periodic_tolerance)
    };

    let regime = match (periodic_n, locked, chaotic_exponent) {
        // a positive exponent overrides geometry unless the orbit provably repeats with the excitation
        (_, Some(false) | None, Some(true)) => Regime::Chaotic,
        (Some(n), _, _) => Regime::Periodic(n),
        (None, Some(true), _) | (None, _, Some(false)) => {
            if two_groups {
                Regime::TwoTQuasiPeriodic
            } else {
                Regime::QuasiPeriodic
            }
        }
        // neither locked nor an exponent: fall back on the geometry of the points
        (None, _, None) => {
            if roughness > params.curve_roughness {
                Regime::Chaotic
            } else if two_groups {
                Regime::TwoTQuasiPeriodic
            } else {
                Regime::QuasiPeriodic
            }
        }
    };
    Ok(Classification {
        regime,
        scale,
        spread,
        best_recurrence,
        group_separation,
        roughness,
        locked_ratio,
        lyapunov,
    })
}

/// ‖y(t₂) − y(t₁)‖ / ‖y(t₂)‖ over the components with nonzero weight: the excitation-locked test of MODEL.md §13.
pub fn locked_ratio(y_first: &[f64], y_second: &[f64], weights: &[f64]) -> f64 {
    let diff: f64 = y_first
        .iter()
        .zip(y_second)
        .zip(weights)
        .map(|((a, b), w)| w * (a - b) * (a - b))
        .sum();
    let size: f64 = y_second.iter().zip(weights).map(|(b, w)| w * b * b).sum();
    (diff / size.max(f64::MIN_POSITIVE)).sqrt()
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

fn centroid(points: &[[f64; 2]]) -> [f64; 2] {
    let n = points.len().max(1) as f64;
    let (x, y) = points
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
    [x / n, y / n]
}

fn rms_spread(points: &[[f64; 2]]) -> f64 {
    let c = centroid(points);
    (points.iter().map(|p| distance(*p, c).powi(2)).sum::<f64>() / points.len().max(1) as f64)
        .sqrt()
}

/// max over k of ‖P_{k+n} − P_k‖.
fn stride_recurrence(points: &[[f64; 2]], n: usize) -> f64 {
    points
        .windows(n + 1)
        .map(|w| distance(w[0], w[n]))
        .fold(0.0, f64::max)
}

fn split_alternate(points: &[[f64; 2]]) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
    let even = points.iter().step_by(2).copied().collect();
    let odd = points.iter().skip(1).step_by(2).copied().collect();
    (even, odd)
}

/// Mean step between neighbours when the points are ordered by angle around their centroid, over the mean radius,
/// in units of 2π/N. Points evenly on a circle give 1; a scattered cloud jumps in radius at every step ⇒ ≫ 1.
fn curve_roughness_of(points: &[[f64; 2]]) -> f64 {
    let c = centroid(points);
    // normalise the axes so an elongated band is not mistaken for roughness
    let sx =
        (points.iter().map(|p| (p[0] - c[0]).powi(2)).sum::<f64>() / points.len() as f64).sqrt();
    let sy =
        (points.iter().map(|p| (p[1] - c[1]).powi(2)).sum::<f64>() / points.len() as f64).sqrt();
    let (sx, sy) = (sx.max(f64::MIN_POSITIVE), sy.max(f64::MIN_POSITIVE));
    let mut polar: Vec<(f64, [f64; 2])> = points
        .iter()
        .map(|p| {
            let q = [(p[0] - c[0]) / sx, (p[1] - c[1]) / sy];
            (math::atan2(q[1], q[0]), q)
        })
        .collect();
    polar.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mean_radius = polar
        .iter()
        .map(|(_, q)| (q[0] * q[0] + q[1] * q[1]).sqrt())
        .sum::<f64>()
        / polar.len() as f64;
    if mean_radius <= 0.0 {
        return 0.0;
    }
    let n = polar.len();
    let steps: f64 = (0..n)
        .map(|i| distance(polar[i].1, polar[(i + 1) % n].1))
        .sum();
    steps / n as f64 / mean_radius / (2.0 * std::f64::consts::PI / n as f64)
}
