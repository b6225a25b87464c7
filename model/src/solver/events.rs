//! Event location: roots of scalar functions g_i(t, y) inside an accepted step, found on the dense output.
//!
//! An event is a sign change of g_i between the two ends of a step. The root is bracketed and refined by the
//! Illinois variant of regula falsi on the 4th-order interpolant, so its accuracy is that of the dense output
//! (O(h^5)) plus the bracketing tolerance. The integrator then redoes the step so that it ends on the root: the
//! right-hand side is smooth inside every step and the error estimator never sees the kink.

use super::System;
use super::dense::DenseStep;

/// The root-finding tolerance in t relative to the step length.
const REL_TOL: f64 = 1e-13;
/// Iteration cap of the Illinois iteration (it converges superlinearly; the cap guards pathological g).
const MAX_ITER: usize = 80;

/// The smallest step the integrator takes from `t`: shorter ones are lost in the round-off of t
/// (`SolverError::StepSizeUnderflow`).
pub(crate) fn min_step(t: f64) -> f64 {
    10.0 * f64::EPSILON * t.abs().max(1e-300)
}

/// Roots closer than this to the start of a step are the event the previous step ended on, not a new one.
/// At least twice [`min_step`]: a root the integrator could not step to lies within round-off of the start
/// (e.g. a step redone onto a root estimated from a failed trial ends a hair short of the accurate root).
pub(crate) fn min_separation(t0: f64, h: f64) -> f64 {
    2.0 * min_step(t0.abs().max(h.abs())) + 1e-10 * h.abs()
}

/// True if `a` and `b` lie strictly on opposite sides of zero.
#[inline]
pub(crate) fn crosses(a: f64, b: f64) -> bool {
    (a < 0.0 && b > 0.0) || (a > 0.0 && b < 0.0)
}

/// Location of the root of event `index` inside `step`, given its values `g_start` at `step.t0` and `g_end` at
/// `step.t1()` of opposite signs. Returns the bracket end on the far side of the root (where g has the sign of
/// `g_end`), so a step that ends there has passed the kink. `scratch` holds all event values (length
/// `system.n_events()`).
pub fn locate_root<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    step: &DenseStep<N>,
    index: usize,
    g_start: f64,
    g_end: f64,
    scratch: &mut [f64],
) -> f64 {
    let (mut a, mut fa) = (step.t0, g_start);
    let (mut b, mut fb) = (step.t1(), g_end);
    let tol = REL_TOL * step.h + 2.0 * f64::EPSILON * step.t0.abs();
    let mut side = 0i8;
    let mut y = step.eval(a);
    for _ in 0..MAX_ITER {
        if (b - a).abs() <= tol {
            break;
        }
        let mut t = (a * fb - b * fa) / (fb - fa);
        if !(t > a && t < b) {
            t = 0.5 * (a + b);
        }
        step.eval_into(t, &mut y);
        system.events(t, &y, scratch);
        let ft = scratch[index];
        if ft == 0.0 {
            return t;
        }
        if crosses(fa, ft) {
            b = t;
            fb = ft;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = t;
            fa = ft;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    b
}

/// The earliest root among all events that change sign over `step`, ignoring roots within
/// [`min_separation`] of the start (the event the step started on). Returns `(index, t_root)`.
pub fn earliest_event<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    step: &DenseStep<N>,
    g_start: &[f64],
    g_end: &[f64],
    scratch: &mut [f64],
) -> Option<(usize, f64)> {
    let skip = step.t0 + min_separation(step.t0, step.h);
    let mut best: Option<(usize, f64)> = None;
    for i in 0..g_start.len() {
        if !crosses(g_start[i], g_end[i]) {
            continue;
        }
        let t = locate_root(system, step, i, g_start[i], g_end[i], scratch);
        if t <= skip {
            continue;
        }
        if best.is_none_or(|(_, tb)| t < tb) {
            best = Some((i, t));
        }
    }
    best
}
