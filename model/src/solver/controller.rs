//! PI step-size control of Hairer's `dopri5.f` (Gustafsson's PI controller with β = 0.04).
//!
//! With the scaled error norm `err` of the step just taken and `err_old` of the last accepted step, the factor
//! `fac = err^(1/k − 0.75 β) / err_old^β` (k = embedded order + 1: 5 for Dormand–Prince), bounded to `[1/fac_max, 1/fac_min]` after division by the safety
//! factor, divides h. A rejected step uses the I part only and never grows the step.

use crate::math;
use serde::{Deserialize, Serialize};

/// The controller's tuning constants and its memory (the error of the last accepted step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PiController {
    /// Safety factor (0.9 in `dopri5.f`).
    pub safety: f64,
    /// Smallest step ratio h_new / h (0.2).
    pub fac_min: f64,
    /// Largest step ratio h_new / h (10).
    pub fac_max: f64,
    /// PI weight β (0.04).
    pub beta: f64,
    /// Scaled error of the last accepted step, floored at 1e-4 (the "facold" of `dopri5.f`).
    pub err_old: f64,
}

impl Default for PiController {
    fn default() -> Self {
        Self {
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 10.0,
            beta: 0.04,
            err_old: 1e-4,
        }
    }
}

impl PiController {
    fn expo1(&self, error_exponent: f64) -> f64 {
        error_exponent - 0.75 * self.beta
    }

    /// New step size after an accepted step of size `h` with scaled error `err` (≤ 1) of a 5(4) pair. Updates
    /// the memory. `after_reject`: the previous attempt was rejected, so the step must not grow.
    pub fn accept(&mut self, h: f64, err: f64, after_reject: bool) -> f64 {
        self.accept_with(h, err, after_reject, 1.0 / 5.0)
    }

    /// As [`PiController::accept`] for an error estimate of order `1 / error_exponent` in h.
    pub fn accept_with(
        &mut self,
        h: f64,
        err: f64,
        after_reject: bool,
        error_exponent: f64,
    ) -> f64 {
        // err^expo1 / err_old^β as one exponential of the logarithms: cheaper than the two powers (the case-B
        // sweep takes about 8 % less CPU), equal to them up to rounding
        let log_fac =
            self.expo1(error_exponent) * math::ln(err) - self.beta * math::ln(self.err_old);
        let fac = math::exp(log_fac);
        let fac = (fac / self.safety).clamp(1.0 / self.fac_max, 1.0 / self.fac_min);
        self.err_old = err.max(1e-4);
        let h_new = h / fac;
        if after_reject { h_new.min(h) } else { h_new }
    }

    /// New (smaller) step size after a rejected step of size `h` with scaled error `err` (> 1) of a 5(4) pair.
    pub fn reject(&self, h: f64, err: f64) -> f64 {
        self.reject_with(h, err, 1.0 / 5.0)
    }

    /// As [`PiController::reject`] for an error estimate of order `1 / error_exponent` in h.
    pub fn reject_with(&self, h: f64, err: f64, error_exponent: f64) -> f64 {
        let fac11 = math::powf(err, self.expo1(error_exponent));
        h / (1.0 / self.fac_min).min(fac11 / self.safety)
    }
}
