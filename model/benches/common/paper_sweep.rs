//! What the sweep benchmarks share: settings from the environment and the paper's Ω_I grid.

use geartrain::analysis::sweep::{ParameterRange, SweepParams};

/// The environment variable `name` parsed, or `default`.
pub fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// The sweep Ω_I = 0.01:2.5:`SWEEP_STEP` (default 0.01, the paper's resolution), its step and the sweep
/// parameters (all cores, no progress bar).
pub fn paper_sweep() -> (f64, Vec<f64>, SweepParams) {
    let step: f64 = env_or("SWEEP_STEP", 0.01);
    let omegas = ParameterRange {
        start: 0.01,
        stop: 2.5,
        step,
    }
    .values("SWEEP_STEP")
    .expect("range");
    let sweep = SweepParams {
        progress: false,
        ..SweepParams::default()
    };
    (step, omegas, sweep)
}
