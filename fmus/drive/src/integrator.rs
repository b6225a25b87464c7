//! The classical fourth-order Runge–Kutta method with a fixed step: enough for the small, smooth (Lipschitz)
//! right-hand sides of the motor and the load, and deterministic (the same communication steps give the same
//! numbers bit for bit).

/// Integrate y' = f(t, y) from `t0` over `h` in n = ceil(h / max_step) equal steps (at least one), in place.
/// Returns the number of steps taken.
pub fn rk4<const N: usize>(
    f: impl Fn(f64, &[f64; N]) -> [f64; N],
    t0: f64,
    y: &mut [f64; N],
    h: f64,
    max_step: f64,
) -> usize {
    let n = ((h / max_step).ceil() as usize).max(1);
    let dt = h / n as f64;
    let shifted = |y: &[f64; N], k: &[f64; N], a: f64| -> [f64; N] {
        std::array::from_fn(|i| y[i] + a * k[i])
    };
    for step in 0..n {
        // Time from the start of the step, not a running sum.
        let t = t0 + step as f64 * dt;
        let k1 = f(t, y);
        let k2 = f(t + 0.5 * dt, &shifted(y, &k1, 0.5 * dt));
        let k3 = f(t + 0.5 * dt, &shifted(y, &k2, 0.5 * dt));
        let k4 = f(t + dt, &shifted(y, &k3, dt));
        for i in 0..N {
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rk4_solves_exponential_decay() {
        // y' = -y, y(0) = 1: y(1) = e^-1.
        let mut y = [1.0];
        let n = rk4(|_, y| [-y[0]], 0.0, &mut y, 1.0, 0.01);
        assert_eq!(n, 100);
        // Global error of RK4 ≈ h^4 / 120 · e^-1 ≈ 3e-11 at h = 0.01.
        assert!((y[0] - (-1.0f64).exp()).abs() < 1e-10, "{}", y[0]);
    }

    #[test]
    fn rk4_is_fourth_order() {
        // Harmonic oscillator x'' = -x over one period: the error falls 16-fold when the step halves.
        let error = |max_step: f64| {
            let mut y = [1.0, 0.0];
            rk4(
                |_, y| [y[1], -y[0]],
                0.0,
                &mut y,
                2.0 * std::f64::consts::PI,
                max_step,
            );
            ((y[0] - 1.0).powi(2) + y[1].powi(2)).sqrt()
        };
        let ratio = error(0.1) / error(0.05);
        assert!((ratio - 16.0).abs() < 1.0, "error ratio {ratio}");
    }
}
