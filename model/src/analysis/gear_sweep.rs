//! The bifurcation sweep of the gear train over Ω_I (MODEL.md §5 step 4): warm-start continuation in the sweep
//! direction (or every point from its static solution), parallel contiguous segments, section samples streamed to a sink as each point finishes.

use super::classify::Regime;
use super::gear_point::{GearPoint, STATE};
use super::operating_point::{Method, PointSettings, TransientMode};
use super::section_shape::{SectionShape, amplitude_about, section_shape};
use super::sweep::{PointOutcome, SweepParams, run_sweep};
use nalgebra::SVector;
use serde::Serialize;

/// The per-Ω summary of a sweep (one row of `regimes.csv`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RegimeRow {
    pub omega: f64,
    pub regime: Regime,
    /// Largest Lyapunov exponent per T_I, if the twin ran.
    pub lyapunov: Option<f64>,
    /// ‖y(800T) − y(400T)‖/‖y‖.
    pub locked_ratio: Option<f64>,
    /// τ at which a diverged run stopped, and why.
    pub diverged_at: Option<f64>,
    pub diverged_reason: Option<String>,
    /// RHS evaluations of the main trajectory.
    pub rhs_calls: u64,
    /// The integration method (the automatic choice resolved).
    pub method: Method,
    /// The transient periods discarded (shorter than the settings' for a locked point when the transient was
    /// allowed to end early).
    pub transient_periods: u64,
    /// What the Poincaré map looks like (the second labelling, [`gear_section_shape`]); `None` for a diverged
    /// point or one without section points.
    pub shape: Option<SectionShape>,
}

/// The shape of the section `sections` (u_I, du_I/dτ) at Ω_I = `omega`, in the plane (u_I, du_I/dτ / Ω_I) where
/// harmonic motion at the mesh frequency is a circle, against the vibration amplitude about the static solution
/// (its u_I, velocity 0).
pub fn gear_section_shape(
    point: &GearPoint,
    omega: f64,
    sections: &[[f64; 2]],
) -> Option<SectionShape> {
    let centre = [point.static_start(omega).ok()?[0], 0.0];
    let plane: Vec<[f64; 2]> = sections.iter().map(|p| [p[0], p[1] / omega]).collect();
    section_shape(&plane, amplitude_about(&plane, centre))
}

/// One finished point as the sink sees it: its row and its section samples u_I(nT).
pub struct SweepSample<'a> {
    pub order: usize,
    pub row: &'a RegimeRow,
    pub u: &'a [f64],
}

/// Expected relative cost of one point at Ω_I = `omega`, which balances the segments of a sweep (MODEL.md §11:
/// stability-bound below Ω ≈ 0.5, ∝ 1/Ω; above, accuracy-bound steps, and the points that are not excitation-locked
/// run the full transient and the twin trajectory). The constant is measured on the case-B sweep
/// Ω_I = 0.01:2.5:0.01 at the defaults (cubic tables, rtol 1e-4, atol 1e-6, the classical Runge–Kutta method
/// below Ω_I ≈ 0.52): the per-point RHS calls of `diagnostics.csv` (plus the twin of each unlocked point, 110 of its
/// periods) put the balanced split of two segments after Ω_I = 0.50, where this model splits. Public so
/// that a distributed study can cut the same segments as [`sweep_gear_train`].
pub fn point_cost(omega: f64) -> f64 {
    1.0 / omega.max(1e-3) + 1.9
}

/// Sweeps Ω_I over `omegas` (ascending) under `params.setting`; `settings(omega)` gives each point's settings.
/// Under [`SweepSetting::FixedState`](super::sweep_setting::SweepSetting) every point is
/// [`GearPoint::run_from_static`] with its settings.
/// Every finished point goes to `sink` at once; the rows are returned sorted by Ω_I. A [`TransientMode::Auto`]
/// point tries a short transient only if the point it continues from was excitation-locked (a point that is not
/// locked would pay for the short try and then the full run).
pub fn sweep_gear_train(
    point: &GearPoint,
    omegas: &[f64],
    params: &SweepParams,
    settings: impl Fn(f64) -> PointSettings + Sync,
    mut sink: impl FnMut(SweepSample<'_>),
) -> Vec<RegimeRow> {
    // a point that cannot even start has no state to continue from: the zero state is never used because
    // `next_start = None` sends the next point back to its own static solution
    // the start state and whether the point it came from was excitation-locked
    let cold = |omega: f64| point.static_start(omega).ok().map(|s| (s, true));
    let compute = |omega: f64,
                   start: &Option<(SVector<f64, STATE>, bool)>|
     -> PointOutcome<(RegimeRow, Vec<f64>), Option<(SVector<f64, STATE>, bool)>> {
        let failed = |reason: Option<f64>| PointOutcome {
            result: (
                RegimeRow {
                    omega,
                    regime: Regime::Diverged,
                    lyapunov: None,
                    locked_ratio: None,
                    diverged_at: reason,
                    diverged_reason: Some("no start state (static solution failed)".into()),
                    rhs_calls: 0,
                    method: Method::Auto,
                    transient_periods: 0,
                    shape: None,
                },
                Vec::new(),
            ),
            next_start: None,
        };
        let Some((start, after_locked)) = start.or_else(|| cold(omega)) else {
            return failed(None);
        };
        let mut point_settings = settings(omega);
        if point_settings.transient == TransientMode::Auto && !after_locked {
            point_settings.transient = TransientMode::Full;
        }
        match point.run(omega, &start, &point_settings) {
            Ok(run) => {
                let locked = run
                    .locked_ratio
                    .is_some_and(|r| r < point_settings.classifier.locked_tolerance);
                let row = RegimeRow {
                    omega,
                    regime: run.regime,
                    lyapunov: run.lyapunov,
                    locked_ratio: run.locked_ratio,
                    diverged_at: run.divergence.as_ref().map(|d| d.t),
                    diverged_reason: run.divergence.as_ref().map(|d| d.reason.clone()),
                    rhs_calls: run.stats.n_function,
                    method: run.method,
                    transient_periods: run.transient_periods,
                    shape: run
                        .divergence
                        .is_none()
                        .then(|| gear_section_shape(point, omega, &run.sections))
                        .flatten(),
                };
                let u = run.sections.iter().map(|p| p[0]).collect();
                PointOutcome {
                    result: (row, u),
                    next_start: run.final_state.map(|s| Some((s, locked))),
                }
            }
            Err(_) => failed(None),
        }
    };
    let mut rows = Vec::with_capacity(omegas.len());
    run_sweep(omegas, params, cold, point_cost, compute, |finished| {
        let (row, u) = &finished.result;
        sink(SweepSample {
            order: finished.order,
            row,
            u,
        });
        rows.push(finished.result.0);
    });
    rows.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    rows
}
