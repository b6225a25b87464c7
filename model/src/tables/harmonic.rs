//! First-harmonic fit of a periodic stiffness table, eq. (38): k(φ) ≈ k_avg + k_amp cos(2π φ + phase), φ in
//! mesh cycles.

use crate::math;

/// Mean, first-harmonic amplitude and phase of a function sampled at φ_i = i / `points_per_cycle`,
/// i = 0 … values.len() − 1, over a whole number of cycles. The uniform periodic grid makes the discrete Fourier
/// sums exact for the sampled data. Returns `(k_avg, k_amp, phase)` with the phase in (−π, π] [rad].
pub fn first_harmonic(values: &[f64], points_per_cycle: usize) -> (f64, f64, f64) {
    let n = values.len() as f64;
    let step = std::f64::consts::TAU / points_per_cycle as f64;
    // cos and sin repeat every cycle: compute them once.
    let basis: Vec<(f64, f64)> = (0..points_per_cycle)
        .map(|i| math::sin_cos(step * i as f64))
        .collect();
    let (mut sum, mut a, mut b) = (0.0, 0.0, 0.0);
    for (&k, &(sin, cos)) in values.iter().zip(basis.iter().cycle()) {
        sum += k;
        a += k * cos;
        b += k * sin;
    }
    let (a, b) = (2.0 * a / n, 2.0 * b / n);
    // a cos θ + b sin θ = A cos(θ + phase) with A cos(phase) = a, A sin(phase) = −b.
    (sum / n, math::hypot(a, b), math::atan2(-b, a))
}

#[cfg(test)]
mod tests {
    use super::first_harmonic;
    use crate::math;

    #[test]
    fn first_harmonic_recovers_a_cosine() {
        let n = 400;
        let values: Vec<f64> = (0..3 * n)
            .map(|i| 3.0 + 0.5 * math::cos(std::f64::consts::TAU * i as f64 / n as f64 - 2.34))
            .collect();
        let (avg, amp, phase) = first_harmonic(&values, n);
        assert!((avg - 3.0).abs() < 1e-12);
        assert!((amp - 0.5).abs() < 1e-12);
        assert!((phase + 2.34).abs() < 1e-12);
    }
}
