//! Dormand–Prince 5(4) as a [`Scheme`]: seven stages with FSAL, the embedded 4th-order error estimate and the
//! 4th-order continuous extension of `dopri5.f` (coefficients in [`super::tableau`]).

use nalgebra::SVector;

use super::dense::DenseStep;
use super::scheme::{Scheme, Trial};
use super::{Stats, System, tableau};

/// The stages of the last trial step (work arrays, not part of the integrator's state).
#[derive(Clone, Debug)]
pub struct Dopri5<const N: usize> {
    k: [SVector<f64, N>; tableau::STAGES],
    y_stage: SVector<f64, N>,
    y_new: SVector<f64, N>,
}

impl<const N: usize> Default for Dopri5<N> {
    fn default() -> Self {
        Self {
            k: [SVector::zeros(); tableau::STAGES],
            y_stage: SVector::zeros(),
            y_new: SVector::zeros(),
        }
    }
}

impl<const N: usize> Scheme<N> for Dopri5<N> {
    const ORDER: usize = tableau::ORDER;
    const EMBEDDED_ORDER: usize = tableau::EMBEDDED_ORDER;
    const NAME: &'static str = "Dormand-Prince 5(4)";

    /// k1 = f; the stages at c = 1 of a trial that ends on a boundary take the limit from before it.
    fn try_step<S: System<N> + ?Sized>(
        &mut self,
        system: &S,
        trial: &Trial<'_, N>,
        stats: &mut Stats,
    ) -> f64 {
        use tableau::{A, C, E};
        let h = trial.h;
        self.k[0] = *trial.f;
        for s in 1..tableau::STAGES {
            for i in 0..N {
                let mut acc = 0.0;
                for j in 0..s {
                    acc += A[s][j] * self.k[j][i];
                }
                self.y_stage[i] = trial.y[i] + h * acc;
            }
            trial.stage_rhs(system, C[s], &self.y_stage, &mut self.k[s]);
        }
        // The last row of A is B (FSAL): the 7th stage was evaluated at y_new, the last y_stage.
        self.y_new = self.y_stage;
        stats.n_function += (tableau::STAGES - 1) as u64;
        let mut err = SVector::<f64, N>::zeros();
        for i in 0..N {
            let mut e = 0.0;
            for s in 0..tableau::STAGES {
                e += E[s] * self.k[s][i];
            }
            err[i] = h * e;
        }
        trial.error_norm(&err, &self.y_new)
    }

    fn y_new(&self) -> &SVector<f64, N> {
        &self.y_new
    }

    /// `CONTD5` of `dopri5.f`.
    fn fill_dense<S: System<N> + ?Sized>(
        &mut self,
        _system: &S,
        trial: &Trial<'_, N>,
        d: &mut DenseStep<N>,
        _stats: &mut Stats,
    ) {
        use tableau::D;
        let h = trial.h;
        d.t0 = trial.t;
        d.h = h;
        d.len = 5;
        for i in 0..N {
            let y0 = trial.y[i];
            let y1 = self.y_new[i];
            let dy = y1 - y0;
            let bspl = h * self.k[0][i] - dy;
            d.r[0][i] = y0;
            d.r[1][i] = dy;
            d.r[2][i] = bspl;
            d.r[3][i] = dy - h * self.k[6][i] - bspl;
            let mut acc = 0.0;
            for s in 0..tableau::STAGES {
                acc += D[s] * self.k[s][i];
            }
            d.r[4][i] = h * acc;
        }
    }

    /// The FSAL stage.
    fn end_derivative<S: System<N> + ?Sized>(
        &mut self,
        _system: &S,
        _t_new: f64,
        f: &mut SVector<f64, N>,
        _stats: &mut Stats,
    ) {
        *f = self.k[6];
    }
}
