//! DOP853 (Dormand–Prince 8(5,3), Hairer's `dop853.f`) as a [`Scheme`]: twelve stages with FSAL, the error
//! estimate of order 8 from the 5th- and 3rd-order estimators, and the continuous extension of order 7 (three
//! more stages, only for a step whose interpolant is wanted). Coefficients in [`super::dop853_tableau`].

use nalgebra::SVector;

use super::dense::DenseStep;
use super::dop853_tableau as tab;
use super::scheme::{Scheme, Trial};
use super::{Stats, System};

/// The stages of the last trial step (work arrays, not part of the integrator's state).
#[derive(Clone, Debug)]
pub struct Dop853<const N: usize> {
    k: [SVector<f64, N>; tab::EXTENDED],
    y_stage: SVector<f64, N>,
    y_new: SVector<f64, N>,
}

impl<const N: usize> Default for Dop853<N> {
    fn default() -> Self {
        Self {
            k: [SVector::zeros(); tab::EXTENDED],
            y_stage: SVector::zeros(),
            y_new: SVector::zeros(),
        }
    }
}

impl<const N: usize> Dop853<N> {
    /// y + h Σ_{j<s} a_sj k_j into `y_stage` (the zero coefficients skipped).
    fn stage_state(&mut self, y: &SVector<f64, N>, h: f64, s: usize) {
        self.y_stage = *y;
        for j in 0..s {
            let a = tab::A[s][j];
            if a != 0.0 {
                self.y_stage.axpy(h * a, &self.k[j], 1.0);
            }
        }
    }
}

impl<const N: usize> Scheme<N> for Dop853<N> {
    const ORDER: usize = tab::ORDER;
    const EMBEDDED_ORDER: usize = tab::EMBEDDED_ORDER;
    const NAME: &'static str = "DOP853";

    /// k0 = f; the stages at c = 1 of a trial that ends on a boundary take the limit from before it. The error
    /// norm is `dop853.f`'s: |h| e5² / sqrt(N (e5² + 0.01 e3²)) of the scaled sums of squares e5², e3².
    fn try_step<S: System<N> + ?Sized>(
        &mut self,
        system: &S,
        trial: &Trial<'_, N>,
        stats: &mut Stats,
    ) -> f64 {
        let h = trial.h;
        self.k[0] = *trial.f;
        for s in 1..tab::STAGES {
            self.stage_state(trial.y, h, s);
            trial.stage_rhs(system, tab::C[s], &self.y_stage, &mut self.k[s]);
        }
        // Row 12 of A is b (FSAL): the last stage was evaluated at y_new, the last y_stage.
        self.y_new = self.y_stage;
        stats.n_function += (tab::STAGES - 1) as u64;
        let (mut e5, mut e3) = (0.0, 0.0);
        for i in 0..N {
            let (mut s5, mut s3) = (0.0, 0.0);
            for s in 0..tab::STAGES {
                s5 += tab::E5[s] * self.k[s][i];
                s3 += tab::E3[s] * self.k[s][i];
            }
            let scale = trial.atol + trial.rtol * trial.y[i].abs().max(self.y_new[i].abs());
            e5 += (s5 / scale) * (s5 / scale);
            e3 += (s3 / scale) * (s3 / scale);
        }
        let denominator = e5 + 0.01 * e3;
        if denominator == 0.0 {
            return 0.0; // an exact step (a NaN of a failed one passes on)
        }
        h.abs() * e5 / (N as f64 * denominator).sqrt()
    }

    fn y_new(&self) -> &SVector<f64, N> {
        &self.y_new
    }

    /// `CONTD8` of `dop853.f`: the three extra stages, then the eight coefficients.
    fn fill_dense<S: System<N> + ?Sized>(
        &mut self,
        system: &S,
        trial: &Trial<'_, N>,
        d: &mut DenseStep<N>,
        stats: &mut Stats,
    ) {
        let h = trial.h;
        for s in tab::STAGES..tab::EXTENDED {
            self.stage_state(trial.y, h, s);
            system.rhs(trial.t + tab::C[s] * h, &self.y_stage, &mut self.k[s]);
        }
        stats.n_function += (tab::EXTENDED - tab::STAGES) as u64;
        d.t0 = trial.t;
        d.h = h;
        d.len = 8;
        let f_new = &self.k[tab::STAGES - 1];
        for i in 0..N {
            let y0 = trial.y[i];
            let dy = self.y_new[i] - y0;
            let f0 = self.k[0][i];
            d.r[0][i] = y0;
            d.r[1][i] = dy;
            d.r[2][i] = h * f0 - dy;
            d.r[3][i] = 2.0 * dy - h * (f_new[i] + f0);
            for (row, coefficients) in tab::D.iter().enumerate() {
                let mut acc = 0.0;
                for s in 0..tab::EXTENDED {
                    acc += coefficients[s] * self.k[s][i];
                }
                d.r[4 + row][i] = h * acc;
            }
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
        *f = self.k[tab::STAGES - 1];
    }
}
