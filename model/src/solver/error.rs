//! Errors of the integrator, each with the time at which it happened.

use thiserror::Error;

/// Why [`super::DormandPrince`] stopped without reaching the requested end time.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum SolverError {
    /// The controller asked for a step smaller than the round-off limit at `t`.
    #[error("step size underflow at t = {t:e}: h = {h:e} is below the round-off limit")]
    StepSizeUnderflow { t: f64, h: f64 },
    /// The state or its derivative became NaN or infinite at `t`.
    #[error("non-finite state or derivative at t = {t:e}")]
    NonFinite { t: f64 },
    /// More than `n` steps were attempted in one call; the integration stopped at `t`.
    #[error("step limit reached at t = {t:e}: {n} steps attempted in one call")]
    StepLimit { t: f64, n: u64 },
    /// A solver parameter is outside its allowed range.
    #[error("invalid solver parameter {name} = {value:e}: allowed {allowed}")]
    InvalidParameter {
        name: &'static str,
        value: f64,
        allowed: &'static str,
    },
    /// The requested end time lies before the current time.
    #[error("end time {t_end:e} lies before the current time {t:e}")]
    EndBeforeStart { t: f64, t_end: f64 },
}
