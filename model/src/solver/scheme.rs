//! What a one-step method supplies to the common step loop of [`super::Integrator`]: a trial step with its error
//! estimate, the interpolant of that trial, and the derivative at its end. The loop itself (end time, step
//! boundaries, events, step control, observers) is the same for every method.

use nalgebra::SVector;

use super::dense::DenseStep;
use super::{Side, Stats, System};

/// One trial step: from (t, y) with f = f(t, y) over h.
pub struct Trial<'a, const N: usize> {
    pub t: f64,
    pub y: &'a SVector<f64, N>,
    /// f(t, y) (after a step boundary: the limit from after it).
    pub f: &'a SVector<f64, N>,
    pub h: f64,
    /// The trial ends on a step boundary: stages at its end take the limit from before it.
    pub on_boundary: bool,
    pub rtol: f64,
    pub atol: f64,
}

impl<const N: usize> Trial<'_, N> {
    /// f at t + c·h of the stage state `y` into `out`; at the end (c = 1) of a trial that ends on a step boundary,
    /// the limit from before the boundary.
    #[inline]
    pub fn stage_rhs<S: System<N> + ?Sized>(
        &self,
        system: &S,
        c: f64,
        y: &SVector<f64, N>,
        out: &mut SVector<f64, N>,
    ) {
        if self.on_boundary && c == 1.0 {
            system.rhs_on_boundary(self.t + self.h, y, out, Side::Before);
        } else {
            system.rhs(self.t + c * self.h, y, out);
        }
    }

    /// The scaled RMS norm of the error estimate `err` against atol + rtol·max(|y|, |y_new|).
    pub fn error_norm(&self, err: &SVector<f64, N>, y_new: &SVector<f64, N>) -> f64 {
        let mut sum = 0.0;
        for i in 0..N {
            let scale = self.atol + self.rtol * self.y[i].abs().max(y_new[i].abs());
            let r = err[i] / scale;
            sum += r * r;
        }
        (sum / N as f64).sqrt()
    }
}

/// A one-step method with an embedded error estimate and a continuous extension.
pub trait Scheme<const N: usize>: Clone + std::fmt::Debug + Default {
    /// Order of the propagated solution (for the first-step guess).
    const ORDER: usize;
    /// Order of the embedded solution: the error estimate is O(h^(EMBEDDED_ORDER + 1)).
    const EMBEDDED_ORDER: usize;
    /// Name for reports.
    const NAME: &'static str;

    /// Takes the trial step: leaves the new state in [`Scheme::y_new`] and returns the scaled error norm
    /// ([`Trial::error_norm`]; not finite if the step failed). Counts its evaluations in `stats`.
    fn try_step<S: System<N> + ?Sized>(
        &mut self,
        system: &S,
        trial: &Trial<'_, N>,
        stats: &mut Stats,
    ) -> f64;

    /// The state at the end of the last trial.
    fn y_new(&self) -> &SVector<f64, N>;

    /// The interpolant of the last trial into `dense`.
    fn fill_dense<S: System<N> + ?Sized>(
        &mut self,
        system: &S,
        trial: &Trial<'_, N>,
        dense: &mut DenseStep<N>,
        stats: &mut Stats,
    );

    /// f at the end (t_new, y_new) of the last trial, accepted and not on a step boundary.
    fn end_derivative<S: System<N> + ?Sized>(
        &mut self,
        system: &S,
        t_new: f64,
        f: &mut SVector<f64, N>,
        stats: &mut Stats,
    );
}
