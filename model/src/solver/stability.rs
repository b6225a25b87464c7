//! The linear stability limit of Dormand–Prince 5(4) (and of DOP853 and the classical Runge–Kutta method): the largest step an explicit integration
//! of a stiff, lightly damped mode can take before its numerical amplification exceeds one.
//!
//! For y' = λy one step multiplies y by the stability polynomial R(hλ) = 1 + hλ bᵀ(I − hλA)⁻¹𝟙, computed here from
//! the tableau itself. Along the ray of an eigenvalue λ (Re λ < 0) the step is stable up to the first h with
//! |R(hλ)| > 1. Near that limit the step-size controller oscillates and rejects many steps (MODEL.md §11: the
//! planet modes at ≈ 61 ω_e make the train stability-bound at low Ω); capping the step a little below it keeps
//! the steps accepted and loses nothing, since the error test still decides every step.

use nalgebra::{Complex, DMatrix, SMatrix, SVector};

use super::{System, dop853_tableau, rk43, tableau};

/// Coefficients c_k of the stability polynomial R(z) = Σ c_k z^k (k = 0 … s) of the explicit method with weights
/// `b` (s stages) and coupling coefficients `a(i, j)` (j < i): c_0 = 1, c_{k+1} = bᵀ A^k 𝟙.
fn polynomial_of_tableau(b: &[f64], a: impl Fn(usize, usize) -> f64) -> Vec<f64> {
    let stages = b.len();
    let mut coeffs = vec![1.0];
    // v = A^k 𝟙, starting from 𝟙
    let mut v = vec![1.0; stages];
    for _ in 0..stages {
        coeffs.push((0..stages).map(|i| b[i] * v[i]).sum());
        v = (0..stages)
            .map(|i| (0..i).map(|j| a(i, j) * v[j]).sum())
            .collect();
    }
    coeffs
}

/// Coefficients of Dormand–Prince's stability polynomial (degree 6; its last stage, FSAL, has weight 0).
pub fn stability_coefficients() -> Vec<f64> {
    polynomial_of_tableau(&tableau::B, |i, j| tableau::A[i][j])
}

/// |R(z)| of the propagated (5th-order) solution.
pub fn amplification(z: Complex<f64>) -> f64 {
    polynomial_norm(&stability_coefficients(), z)
}

/// Coefficients of the stability polynomial of DOP853 (degree 12; the Taylor terms of e^z to z^8).
pub fn dop853_stability_coefficients() -> Vec<f64> {
    polynomial_of_tableau(&dop853_tableau::B, |i, j| dop853_tableau::A[i][j])
}

/// Coefficients of the stability polynomial of the classical Runge–Kutta method ([`super::Rk43`]; degree 4,
/// the Taylor terms of e^z).
pub fn rk43_stability_coefficients() -> Vec<f64> {
    polynomial_of_tableau(&rk43::B, |i, j| rk43::A[i][j])
}

/// |R(z)| of the polynomial with coefficients `coeffs` (lowest first).
fn polynomial_norm(coeffs: &[f64], z: Complex<f64>) -> f64 {
    polynomial_value(coeffs, z).norm()
}

/// R(z) of the polynomial with coefficients `coeffs` (lowest first), by Horner's scheme.
fn polynomial_value(coeffs: &[f64], z: Complex<f64>) -> Complex<f64> {
    coeffs
        .iter()
        .rev()
        .fold(Complex::new(0.0, 0.0), |acc, &ck| acc * z + ck)
}

/// |r| > 1, decided by |r|² where it is far from 1 (the library's hypot, which decides the rest, is accurate to
/// an ulp): the same answer as `r.norm() > 1.0` at a fraction of the cost.
fn beyond_unit_circle(r: Complex<f64>) -> bool {
    let square = r.norm_sqr();
    if square > 1.0 + 1e-9 {
        true
    } else if square < 1.0 - 1e-9 {
        false
    } else {
        r.norm() > 1.0
    }
}

/// The largest h with |R(h'λ)| ≤ 1 for every h' in (0, h]; `None` if λ is not damped (Re λ ≥ 0: no step
/// makes such a mode decay, so it sets no limit) or is zero.
pub fn step_limit(lambda: Complex<f64>) -> Option<f64> {
    // the boundary of the region lies within |z| < 6 for this pair
    step_limit_of(&stability_coefficients(), 6.0, lambda)
}

/// As [`step_limit`] for DOP853 (its region lies within |z| < 10).
pub fn dop853_step_limit(lambda: Complex<f64>) -> Option<f64> {
    step_limit_of(&dop853_stability_coefficients(), 10.0, lambda)
}

/// As [`step_limit`] for the classical Runge–Kutta method (its region lies within |z| < 4).
pub fn rk43_step_limit(lambda: Complex<f64>) -> Option<f64> {
    step_limit_of(&rk43_stability_coefficients(), 4.0, lambda)
}

/// The limit along the ray of λ for the stability polynomial `coeffs`, whose region lies within |z| < `reach`.
fn step_limit_of(coeffs: &[f64], reach: f64, lambda: Complex<f64>) -> Option<f64> {
    let size = lambda.norm();
    if !(size > 0.0 && size.is_finite()) || lambda.re >= -1e-12 * size {
        return None;
    }
    let dir = lambda / size;
    let unstable = |x: f64| beyond_unit_circle(polynomial_value(coeffs, dir * x));
    // |R| stays below 1 from 0 up to the boundary of the region
    let step = 1e-3;
    let mut x = step;
    while x < reach && !unstable(x) {
        x += step;
    }
    let (mut lo, mut hi) = (x - step, x);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(lo / size)
}

/// The smallest [`step_limit`] over the eigenvalues of `jacobian`; `None` if no eigenvalue sets one.
pub fn matrix_step_limit(jacobian: DMatrix<f64>) -> Option<f64> {
    jacobian
        .complex_eigenvalues()
        .iter()
        .filter_map(|&l| step_limit(l))
        .reduce(f64::min)
}

/// ∂f/∂y of `system` at (t, y) by forward differences.
pub fn jacobian<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    jacobian_columns(system, t, y, 0..N)
}

/// The columns `columns` of ∂f/∂y of `system` at (t, y) by forward differences, the others zero (for a system
/// whose right-hand side does not read the other entries).
pub fn jacobian_columns<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    columns: std::ops::Range<usize>,
) -> SMatrix<f64, N, N> {
    let mut f0 = SVector::<f64, N>::zeros();
    system.rhs(t, y, &mut f0);
    let mut jac = SMatrix::<f64, N, N>::zeros();
    let mut f1 = SVector::<f64, N>::zeros();
    for j in columns {
        let delta = 1e-7 * y[j].abs().max(1e-3);
        let mut yp = *y;
        yp[j] += delta;
        system.rhs(t, &yp, &mut f1);
        jac.set_column(j, &((f1 - f0) / delta));
    }
    jac
}

#[cfg(test)]
mod tests {
    use super::*;

    /// R(z) of Dormand–Prince 5(4): the Taylor terms of e^z to z^5 and 1/600 z^6 (Hairer, Nørsett, Wanner I,
    /// §IV.2 for the pair's stability function).
    #[test]
    fn coefficients_are_those_of_the_pair() {
        let c = stability_coefficients();
        let expected = [
            1.0,
            1.0,
            0.5,
            1.0 / 6.0,
            1.0 / 24.0,
            1.0 / 120.0,
            1.0 / 600.0,
        ];
        for (k, (got, want)) in c.iter().zip(expected).enumerate() {
            assert!((got - want).abs() < 1e-14, "c_{k} = {got}, expected {want}");
        }
    }

    /// On the negative real axis the region of DOPRI5 ends at about −3.31.
    #[test]
    fn real_axis_limit() {
        let h = step_limit(Complex::new(-1.0, 0.0)).expect("damped");
        assert!((h - 3.307).abs() < 0.005, "{h}");
        // a mode ten times faster allows a step ten times shorter
        let h10 = step_limit(Complex::new(-10.0, 0.0)).expect("damped");
        assert!((h10 * 10.0 - h).abs() < 1e-9);
        assert_eq!(step_limit(Complex::new(0.0, 1.0)), None);
        assert_eq!(step_limit(Complex::new(0.1, 1.0)), None);
    }

    /// R(z) of DOP853 agrees with e^z to z^8 (order 8) and not at z^9; its region reaches further along the
    /// negative real axis than DOPRI5's (at about twice the stages per step).
    #[test]
    fn dop853_polynomial_and_limit() {
        let c = dop853_stability_coefficients();
        let mut factorial = 1.0;
        for (k, &ck) in c.iter().enumerate().take(9) {
            if k > 0 {
                factorial *= k as f64;
            }
            assert!(
                (ck - 1.0 / factorial).abs() < 1e-13 / factorial,
                "c_{k} = {ck}"
            );
        }
        assert!((c[9] * 362880.0 - 1.0).abs() > 1e-3, "not of order 9");
        let h = dop853_step_limit(Complex::new(-1.0, 0.0)).expect("damped");
        let h5 = step_limit(Complex::new(-1.0, 0.0)).expect("damped");
        println!("real-axis limits: DOP853 {h}, DOPRI5 {h5}");
        assert!(h > 1.5 * h5 && h < 10.0, "{h} vs {h5}");
    }

    /// The cheap test |r|² against 1 gives the answer of |r| > 1 everywhere, also within rounding of the circle.
    #[test]
    fn unit_circle_test_agrees_with_the_norm() {
        for k in 0..20_000 {
            let angle = k as f64 * 0.000_314_159;
            // radii straddling 1 by a few ulps up to 1e-6, and far from it
            let offset = match k % 4 {
                0 => (k as f64 - 10_000.0) * 1e-10,
                1 => (k % 17) as f64 * f64::EPSILON - 8.0 * f64::EPSILON,
                2 => 0.3,
                _ => -0.3,
            };
            let r = Complex::from_polar(1.0 + offset, angle);
            assert_eq!(beyond_unit_circle(r), r.norm() > 1.0, "{r}");
        }
    }

    /// Conjugate eigenvalues get the same limit to the last bit (the polynomial has real coefficients).
    #[test]
    fn conjugates_share_their_limit() {
        for k in 1..200 {
            let lambda = Complex::new(-0.01 * k as f64, 61.0 + 0.37 * k as f64);
            let limit = step_limit(lambda).expect("damped");
            assert_eq!(
                limit.to_bits(),
                step_limit(lambda.conj()).expect("damped").to_bits()
            );
            let limit = dop853_step_limit(lambda).expect("damped");
            assert_eq!(
                limit.to_bits(),
                dop853_step_limit(lambda.conj()).expect("damped").to_bits()
            );
        }
    }

    /// An explicit integration of a lightly damped oscillator just below the limit decays, just above it grows.
    #[test]
    fn limit_separates_decay_from_growth() {
        let (omega, zeta) = (61.0_f64, 0.07_f64);
        let lambda = Complex::new(-zeta * omega, omega * (1.0 - zeta * zeta).sqrt());
        let h = step_limit(lambda).expect("damped");
        assert!(amplification(lambda * (0.99 * h)) < 1.0);
        assert!(amplification(lambda * (1.01 * h)) > 1.0);
        let jac = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -omega * omega, -2.0 * zeta * omega]);
        let from_matrix = matrix_step_limit(jac).expect("damped");
        assert!((from_matrix - h).abs() < 1e-9 * h, "{from_matrix} vs {h}");
    }
}
