//! Work counters of an integration.

use serde::{Deserialize, Serialize};

/// Counters accumulated by [`super::DormandPrince`] over its lifetime (they survive snapshot / restore).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stats {
    /// Right-hand-side evaluations.
    pub n_function: u64,
    /// Accepted steps.
    pub n_accepted: u64,
    /// Rejected steps (error estimate above tolerance).
    pub n_rejected: u64,
    /// Attempted steps: `n_accepted + n_rejected + n_events`.
    pub n_steps: u64,
    /// Located events: each is an attempt that crossed an event, was discarded and redone shorter to end on it
    /// (a kink of the right-hand side).
    pub n_events: u64,
    /// Accepted steps that were shortened to end on a step boundary announced by the system.
    pub n_boundaries: u64,
}

impl Stats {
    /// Fraction of attempted steps that were rejected (0 when nothing was attempted).
    pub fn rejection_ratio(&self) -> f64 {
        if self.n_steps == 0 {
            0.0
        } else {
            self.n_rejected as f64 / self.n_steps as f64
        }
    }
}
