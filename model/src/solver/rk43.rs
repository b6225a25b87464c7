//! The classical Runge–Kutta method of order 4 with an FSAL error estimate of order 3, as a [`Scheme`]: for
//! stability-bound problems, where its stability region reaches farther per evaluation than that of
//! Dormand–Prince 5(4).
//!
//! The propagated solution is Kutta's 4th-order method (c = 0, ½, ½, 1; b = 1/6, 1/3, 1/3, 1/6; E. Hairer, S. P. Nørsett,
//! G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., Springer 1993, §II.1). A fifth stage k5 = f(t + h, y_new)
//! is the first stage of the next step (FSAL), so a step costs four evaluations. The embedded solution
//! ŷ = y + h (k1/6 + k2/3 + k3/3 + k5/6) — k4 replaced by k5 — satisfies the four conditions of order 3 (with
//! a_5j = b_j: Σb̂ = 1, Σb̂c = ½, Σb̂c² = ⅓, Σb̂(Ac) = ⅙; ibid. §II.2) and not Σb̂(Ac²) = 1/12, so
//! y − ŷ = h (k4 − k5)/6 estimates the error of order 3 (`rk43_order_conditions` in the tests checks all of
//! this on the tableau).
//!
//! Along the ray of the train's planet modes (arg λ ≈ 95.7°, MODEL.md §11) its stability polynomial
//! 1 + z + z²/2 + z³/6 + z⁴/24 stays below one up to |z| = 2.95, against 2.68 for Dormand–Prince's degree-6
//! polynomial at six evaluations: 0.74 against 0.45 per evaluation. The continuous extension is the cubic
//! Hermite interpolant of the step's end values and derivatives (order 3).

use nalgebra::SVector;

use super::dense::DenseStep;
use super::scheme::{Scheme, Trial};
use super::{Stats, System};

/// Stages, the FSAL stage included.
pub const STAGES: usize = 5;
/// Nodes c_i.
pub const C: [f64; STAGES] = [0.0, 0.5, 0.5, 1.0, 1.0];
/// Coupling coefficients a_ij (row i, j < i); the last row is B (FSAL).
pub const A: [[f64; 4]; STAGES] = [
    [0.0, 0.0, 0.0, 0.0],
    [0.5, 0.0, 0.0, 0.0],
    [0.0, 0.5, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
];
/// Weights of the propagated 4th-order solution.
pub const B: [f64; STAGES] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0, 0.0];
/// Weights of the embedded 3rd-order solution.
pub const B_HAT: [f64; STAGES] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 0.0, 1.0 / 6.0];

/// The stages of the last trial step (work arrays, not part of the integrator's state).
#[derive(Clone, Debug)]
pub struct Rk43<const N: usize> {
    k: [SVector<f64, N>; STAGES],
    y_stage: SVector<f64, N>,
    y_new: SVector<f64, N>,
}

impl<const N: usize> Default for Rk43<N> {
    fn default() -> Self {
        Self {
            k: [SVector::zeros(); STAGES],
            y_stage: SVector::zeros(),
            y_new: SVector::zeros(),
        }
    }
}

impl<const N: usize> Scheme<N> for Rk43<N> {
    const ORDER: usize = 4;
    const EMBEDDED_ORDER: usize = 3;
    const NAME: &'static str = "Runge-Kutta 4(3)";

    /// k1 = f; the stages at c = 1 of a trial that ends on a boundary take the limit from before it.
    fn try_step<S: System<N> + ?Sized>(
        &mut self,
        system: &S,
        trial: &Trial<'_, N>,
        stats: &mut Stats,
    ) -> f64 {
        let h = trial.h;
        self.k[0] = *trial.f;
        // each row of A has one nonzero entry but the last (y_new, from B)
        for s in 1..STAGES - 1 {
            self.y_stage = *trial.y;
            self.y_stage.axpy(h * A[s][s - 1], &self.k[s - 1], 1.0);
            trial.stage_rhs(system, C[s], &self.y_stage, &mut self.k[s]);
        }
        for i in 0..N {
            let k = |s: usize| self.k[s][i];
            self.y_new[i] =
                trial.y[i] + h * (B[0] * k(0) + B[1] * k(1) + B[2] * k(2) + B[3] * k(3));
        }
        let last = STAGES - 1;
        trial.stage_rhs(system, C[last], &self.y_new, &mut self.k[last]);
        stats.n_function += (STAGES - 1) as u64;
        let mut err = SVector::<f64, N>::zeros();
        for i in 0..N {
            err[i] = h * B_HAT[last] * (self.k[3][i] - self.k[last][i]);
        }
        trial.error_norm(&err, &self.y_new)
    }

    fn y_new(&self) -> &SVector<f64, N> {
        &self.y_new
    }

    /// The cubic Hermite interpolant of (y, f) at both ends, in the nested form of [`DenseStep`].
    fn fill_dense<S: System<N> + ?Sized>(
        &mut self,
        _system: &S,
        trial: &Trial<'_, N>,
        d: &mut DenseStep<N>,
        _stats: &mut Stats,
    ) {
        d.set_cubic_hermite(
            trial.t,
            trial.h,
            (trial.y, &self.k[0]),
            (&self.y_new, &self.k[STAGES - 1]),
        );
    }

    /// The FSAL stage.
    fn end_derivative<S: System<N> + ?Sized>(
        &mut self,
        _system: &S,
        _t_new: f64,
        f: &mut SVector<f64, N>,
        _stats: &mut Stats,
    ) {
        *f = self.k[STAGES - 1];
    }
}
