//! The speed ripple of a shaft from its angular acceleration: what an encoder on the shaft reads once its mean
//! speed is taken off. The angular acceleration less its mean (a uniform acceleration or deceleration of the
//! whole train is a drift of the mean speed, not a ripple) is integrated by the trapezoidal rule over the uniform
//! samples, and the mean of the result is taken off.

use super::error::{DiagnosticsError, check_samples};

/// δω_k = ∫_0^{t_k} (α − ᾱ) dt − its mean [rad/s], from the angular acceleration `acceleration` [rad/s²] sampled
/// every `dt` seconds (at least two samples).
pub fn speed_ripple(acceleration: &[f64], dt: f64) -> Result<Vec<f64>, DiagnosticsError> {
    check_samples("acceleration", acceleration, 2)?;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(DiagnosticsError::OutOfRange {
            name: "dt",
            value: dt,
            range: "> 0 s".to_string(),
        });
    }
    let n = acceleration.len() as f64;
    let mean = acceleration.iter().sum::<f64>() / n;
    let mut speed = Vec::with_capacity(acceleration.len());
    let mut v = 0.0;
    speed.push(v);
    for pair in acceleration.windows(2) {
        v += 0.5 * dt * (pair[0] + pair[1] - 2.0 * mean);
        speed.push(v);
    }
    let speed_mean = speed.iter().sum::<f64>() / n;
    Ok(speed.into_iter().map(|v| v - speed_mean).collect())
}
