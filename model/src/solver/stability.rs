//! The linear stability limit of Dormand–Prince 5(4): the largest step an explicit integration of a stiff,
//! lightly damped mode can take before its numerical amplification exceeds one.
//!
//! For y' = λy one step multiplies y by the stability polynomial R(hλ) = 1 + hλ bᵀ(I − hλA)⁻¹𝟙, computed here from
//! the tableau itself. Along the ray of an eigenvalue λ (Re λ < 0) the step is stable up to the first h with
//! |R(hλ)| > 1. Near that limit the step-size controller oscillates and rejects many steps (MODEL.md §11: the
//! planet modes at ≈ 61 ω_e make the train stability-bound at low Ω); capping the step a little below it keeps
//! the steps accepted and loses nothing, since the error test still decides every step.

use nalgebra::{Complex, DMatrix, SMatrix, SVector};

use super::{System, tableau};

/// Coefficients c_k of R(z) = Σ c_k z^k (k = 0 … STAGES − 1): c_0 = 1, c_{k+1} = bᵀ A^k 𝟙.
pub fn stability_coefficients() -> [f64; tableau::STAGES] {
    let mut coeffs = [0.0; tableau::STAGES];
    coeffs[0] = 1.0;
    // v = A^k 𝟙, starting from 𝟙
    let mut v = [1.0; tableau::STAGES];
    for c in coeffs.iter_mut().skip(1) {
        *c = (0..tableau::STAGES).map(|i| tableau::B[i] * v[i]).sum();
        let mut next = [0.0; tableau::STAGES];
        for (i, n) in next.iter_mut().enumerate() {
            *n = (0..i.min(6)).map(|j| tableau::A[i][j] * v[j]).sum();
        }
        v = next;
    }
    coeffs
}

/// |R(z)| of the propagated (5th-order) solution.
pub fn amplification(z: Complex<f64>) -> f64 {
    let c = stability_coefficients();
    c.iter()
        .rev()
        .fold(Complex::new(0.0, 0.0), |acc, &ck| acc * z + ck)
        .norm()
}

/// The largest h with |R(h'λ)| ≤ 1 for every h' in (0, h]; `None` if λ is not damped (Re λ ≥ 0: no step
/// makes such a mode decay, so it sets no limit) or is zero.
pub fn step_limit(lambda: Complex<f64>) -> Option<f64> {
    let size = lambda.norm();
    if !(size > 0.0 && size.is_finite()) || lambda.re >= -1e-12 * size {
        return None;
    }
    let dir = lambda / size;
    let unstable = |x: f64| amplification(dir * x) > 1.0;
    // |R| stays below 1 from 0 up to the boundary of the region (which lies within |z| < 6 for this pair)
    let step = 1e-3;
    let mut x = step;
    while x < 6.0 && !unstable(x) {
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
    let mut f0 = SVector::<f64, N>::zeros();
    system.rhs(t, y, &mut f0);
    let mut jac = SMatrix::<f64, N, N>::zeros();
    let mut f1 = SVector::<f64, N>::zeros();
    for j in 0..N {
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
