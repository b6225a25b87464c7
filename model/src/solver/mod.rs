//! Explicit Runge–Kutta integration: Dormand–Prince 5(4) with FSAL, PI step control, dense output, step
//! boundaries and event location.
//!
//! * [`System`]: the ODE y' = f(t, y) over `SVector<f64, N>`, optionally with step boundaries (times the solver
//!   must not step over, e.g. known kinks of f) and scalar event functions (kinks located from the dense output).
//! * [`DormandPrince`]: the integrator. Its whole state (t, y, the FSAL derivative, the proposed step, the
//!   controller memory, the counters) is `Clone` and serde-serialisable: a restored copy continues bit for bit
//!   like the original.
//! * [`StepObserver`]: receives every accepted step with its [`DenseStep`] interpolant (for samples at exact
//!   times) and may stop the integration.

pub mod controller;
pub mod dense;
pub mod error;
pub mod events;
pub mod stability;
pub mod stats;
pub mod tableau;

use crate::math;
use std::ops::ControlFlow;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

pub use controller::PiController;
pub use dense::DenseStep;
pub use error::SolverError;
pub use stats::Stats;

/// Which one-sided limit of a right-hand side that jumps at a step boundary is wanted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The limit from before the boundary (stages of the step that ends on it).
    Before,
    /// The limit from after the boundary (the first derivative of the next step).
    After,
}

/// An ODE y' = f(t, y) of dimension N.
pub trait System<const N: usize> {
    /// The right-hand side f(t, y), written into `dydt`. Called in the hot loop: must not allocate.
    fn rhs(&self, t: f64, y: &SVector<f64, N>, dydt: &mut SVector<f64, N>);

    /// f at a point that lies on a step boundary, as the one-sided limit `side`. A system whose f jumps at its
    /// boundaries overrides this; the default is [`System::rhs`] (f continuous there).
    fn rhs_on_boundary(
        &self,
        t: f64,
        y: &SVector<f64, N>,
        dydt: &mut SVector<f64, N>,
        _side: Side,
    ) {
        self.rhs(t, y, dydt)
    }

    /// The next time strictly after `t` that a step must not cross (a known kink of f), or `None`.
    /// The solver shortens a step to end exactly there. Boundaries are fixed times (they may depend on the
    /// state at `t` only through quantities that evolve independently of the rest of it, like a phase driven
    /// by a constant input): within one `advance_to` call the solver reuses the answer for the steps that stay
    /// short of it, and asks again from the current state before it ends a step on it (the round-off of the
    /// integrated phase moves the boundary by a few 1e-9 over a few hundred steps).
    fn next_boundary(&self, _t: f64, _y: &SVector<f64, N>) -> Option<f64> {
        None
    }

    /// Number of scalar event functions (0: no event location).
    fn n_events(&self) -> usize {
        0
    }

    /// The event functions g_i(t, y), i < `n_events()`, written into `g`. A sign change of g_i inside a step is
    /// located on the dense output and the step is redone to end on it.
    fn events(&self, _t: f64, _y: &SVector<f64, N>, _g: &mut [f64]) {}
}

/// Receives the accepted steps of [`DormandPrince::advance_to`].
pub trait StepObserver<const N: usize> {
    /// Called after each accepted step; `ControlFlow::Break(())` stops the integration after this step.
    fn on_step(&mut self, step: &DenseStep<N>, y_end: &SVector<f64, N>) -> ControlFlow<()>;

    /// Whether `on_step` for the step from `t0` to `t1` will evaluate the interpolant (default: yes). When the
    /// answer is no, the solver skips the dense-output coefficients: the step's `t0` and `h` are still set, but
    /// evaluating it is meaningless.
    fn wants_dense(&self, _t0: f64, _t1: f64) -> bool {
        true
    }
}

/// An observer that ignores every step.
pub struct NoObserver;

impl<const N: usize> StepObserver<N> for NoObserver {
    fn on_step(&mut self, _: &DenseStep<N>, _: &SVector<f64, N>) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }

    fn wants_dense(&self, _: f64, _: f64) -> bool {
        false
    }
}

impl<const N: usize, F: FnMut(&DenseStep<N>, &SVector<f64, N>) -> ControlFlow<()>> StepObserver<N>
    for F
{
    fn on_step(&mut self, step: &DenseStep<N>, y_end: &SVector<f64, N>) -> ControlFlow<()> {
        self(step, y_end)
    }
}

/// Tolerances and limits of the integrator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    /// Relative tolerance (> 0).
    pub rtol: f64,
    /// Absolute tolerance, in the units of the state (> 0).
    pub atol: f64,
    /// Largest step (> 0); `None`: unlimited.
    pub h_max: Option<f64>,
    /// First step; 0 chooses it automatically (Hairer's `HINIT`).
    pub h_init: f64,
    /// Most steps attempted in one `advance_to` call before [`SolverError::StepLimit`].
    pub max_steps: u64,
    /// Locate the system's events and end steps on them.
    pub locate_events: bool,
    /// End steps on the system's step boundaries.
    pub use_boundaries: bool,
}

impl Default for SolverParams {
    /// MODEL.md §5 step 3: rtol 1e-6, atol 1e-9.
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: 1e-9,
            h_max: None,
            h_init: 0.0,
            max_steps: 100_000_000,
            locate_events: true,
            use_boundaries: true,
        }
    }
}

impl SolverParams {
    /// Checks every field against its allowed range.
    pub fn validate(&self) -> Result<(), SolverError> {
        let bad = |name, value, allowed| {
            Err(SolverError::InvalidParameter {
                name,
                value,
                allowed,
            })
        };
        if !(self.rtol > 0.0 && self.rtol < 1.0) {
            return bad("rtol", self.rtol, "0 < rtol < 1");
        }
        if !(self.atol > 0.0 && self.atol.is_finite()) {
            return bad("atol", self.atol, "0 < atol < inf");
        }
        if let Some(h_max) = self.h_max {
            if !(h_max > 0.0) {
                return bad("h_max", h_max, "h_max > 0 (or none)");
            }
        }
        if !(self.h_init >= 0.0 && self.h_init.is_finite()) {
            return bad(
                "h_init",
                self.h_init,
                "0 (automatic) or a finite h_init > 0",
            );
        }
        if self.max_steps == 0 {
            return bad("max_steps", 0.0, "max_steps >= 1");
        }
        Ok(())
    }
}

/// How an `advance_to` call ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Advance {
    /// The requested end time was reached exactly.
    Reached,
    /// The observer stopped the integration at `t`.
    Stopped { t: f64 },
}

/// Work arrays of a step; not part of the integrator's state.
#[derive(Clone, Debug)]
struct Scratch<const N: usize> {
    k: [SVector<f64, N>; tableau::STAGES],
    y_stage: SVector<f64, N>,
    y_new: SVector<f64, N>,
    dense: DenseStep<N>,
    g_end: Vec<f64>,
    g_tmp: Vec<f64>,
}

impl<const N: usize> Default for Scratch<N> {
    fn default() -> Self {
        Self {
            k: [SVector::zeros(); tableau::STAGES],
            y_stage: SVector::zeros(),
            y_new: SVector::zeros(),
            dense: DenseStep::zeros(),
            g_end: Vec::new(),
            g_tmp: Vec::new(),
        }
    }
}

/// Dormand–Prince 5(4) integrator of a [`System<N>`] (coefficients in [`tableau`]).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct DormandPrince<const N: usize> {
    params: SolverParams,
    t: f64,
    y: SVector<f64, N>,
    /// f(t, y), valid when `fsal_valid` (the FSAL stage of the last accepted step).
    f: SVector<f64, N>,
    fsal_valid: bool,
    /// Proposed size of the next step (0: not chosen yet).
    h: f64,
    last_rejected: bool,
    controller: PiController,
    stats: Stats,
    /// Event values at (t, y); empty when they must be recomputed. After a step that ended on an event, the
    /// fired event holds the sign of the far side, so that round-off at the root is not taken for a new crossing.
    g_start: Vec<f64>,
    #[serde(skip)]
    scratch: Scratch<N>,
}

impl<const N: usize> DormandPrince<N> {
    /// A new integrator at time `t0` and state `y0`.
    pub fn new(params: SolverParams, t0: f64, y0: SVector<f64, N>) -> Result<Self, SolverError> {
        params.validate()?;
        if !t0.is_finite() {
            return Err(SolverError::NonFinite { t: t0 });
        }
        if y0.iter().any(|v| !v.is_finite()) {
            return Err(SolverError::NonFinite { t: t0 });
        }
        Ok(Self {
            h: params.h_init,
            params,
            t: t0,
            y: y0,
            f: SVector::zeros(),
            fsal_valid: false,
            last_rejected: false,
            controller: PiController::default(),
            stats: Stats::default(),
            g_start: Vec::new(),
            scratch: Scratch::default(),
        })
    }

    /// Current time.
    pub fn t(&self) -> f64 {
        self.t
    }
    /// Current state.
    pub fn y(&self) -> &SVector<f64, N> {
        &self.y
    }
    /// Work counters since construction.
    pub fn stats(&self) -> &Stats {
        &self.stats
    }
    /// The tolerances and limits.
    pub fn params(&self) -> &SolverParams {
        &self.params
    }
    fn h_max(&self) -> f64 {
        self.params.h_max.unwrap_or(f64::INFINITY)
    }

    /// The step size the controller will try next (0 before the first step).
    pub fn proposed_step(&self) -> f64 {
        self.h
    }

    /// Replaces the state (e.g. after a discontinuous change of an input). The FSAL derivative is discarded;
    /// the proposed step size is kept.
    pub fn reset_state(&mut self, t: f64, y: SVector<f64, N>) {
        self.t = t;
        self.y = y;
        self.fsal_valid = false;
        self.g_start.clear();
    }

    /// Tells the integrator that the system's right-hand side changed at the current time (an input jumped):
    /// the stored FSAL derivative is recomputed before the next step.
    pub fn invalidate_derivative(&mut self) {
        self.fsal_valid = false;
    }

    /// Integrates to exactly `t_end`, calling `observer` after every accepted step.
    pub fn advance_to<S, O>(
        &mut self,
        system: &S,
        t_end: f64,
        observer: &mut O,
    ) -> Result<Advance, SolverError>
    where
        S: System<N> + ?Sized,
        O: StepObserver<N> + ?Sized,
    {
        if !t_end.is_finite() {
            return Err(SolverError::NonFinite { t: t_end });
        }
        if t_end < self.t {
            return Err(SolverError::EndBeforeStart { t: self.t, t_end });
        }
        if t_end == self.t {
            return Ok(Advance::Reached);
        }
        if !self.fsal_valid {
            system.rhs(self.t, &self.y, &mut self.f);
            self.stats.n_function += 1;
            if self.f.iter().any(|v| !v.is_finite()) {
                return Err(SolverError::NonFinite { t: self.t });
            }
            self.fsal_valid = true;
        }
        if self.h <= 0.0 {
            self.h = self.initial_step(system, t_end - self.t);
        }
        let n_events = if self.params.locate_events {
            system.n_events()
        } else {
            0
        };
        let sc = &mut self.scratch;
        sc.g_end.resize(n_events, 0.0);
        sc.g_tmp.resize(n_events, 0.0);
        if self.g_start.len() != n_events {
            self.g_start.resize(n_events, 0.0);
            if n_events > 0 {
                system.events(self.t, &self.y, &mut self.g_start);
            }
        }

        let mut attempts: u64 = 0;
        let mut non_finite_in_a_row = 0u32;
        // The step size the controller wanted before it was shortened (end time, boundary, event).
        let mut h_planned = self.h;
        // The current attempt is a redo that ends on a located event.
        let mut on_event = false;
        // That event was located on the interpolant of a trial that passed the error test (accurate): the redo
        // need not search again. A root from a failed trial is only an estimate, and the redo searches again.
        let mut precise_root = false;
        // The event being stepped onto and the sign of g beyond it.
        let mut fired: (usize, f64) = (0, 0.0);
        // The system's next step boundary, valid until the integration reaches it (`None`: ask again).
        let mut boundary: Option<Option<f64>> = None;
        loop {
            let remaining = t_end - self.t;
            if remaining <= 0.0 {
                return Ok(Advance::Reached);
            }
            if remaining <= 16.0 * f64::EPSILON * t_end.abs() {
                // A boundary or event landed within round-off of the end: that is the end.
                self.t = t_end;
                return Ok(Advance::Reached);
            }
            if attempts >= self.params.max_steps {
                return Err(SolverError::StepLimit {
                    t: self.t,
                    n: attempts,
                });
            }
            let mut h = self.h.min(self.h_max());
            let mut ends_at: Option<f64> = None;
            let mut at_boundary = false;
            if !on_event {
                h_planned = h;
                // Land exactly on t_end; avoid leaving a sliver shorter than 1 % of the step.
                if h >= remaining * 0.99 {
                    h = remaining;
                    ends_at = Some(t_end);
                }
                if self.params.use_boundaries {
                    // The cached boundary only tells that this step stays short of it. Before a step ends on
                    // it, ask again: a boundary that follows a phase in the state (the mesh kinks) drifts from
                    // a time computed many steps ago by the round-off the phase and t gathered since (3e-9 in
                    // the gear train at τ ≈ 2e4). A stale time lies past the kink, so the steps onto it fail,
                    // or a hair ahead of t once the kink is passed (step-size underflow).
                    let next = match boundary {
                        Some(Some(tb)) if tb - self.t >= h => Some(tb),
                        Some(None) => None,
                        _ => system.next_boundary(self.t, &self.y),
                    };
                    boundary = Some(next);
                    if let Some(tb) = next {
                        if tb > self.t && tb - self.t < h {
                            h = tb - self.t;
                            ends_at = Some(tb);
                            at_boundary = true;
                        }
                    }
                }
            } else {
                ends_at = Some(self.t + self.h);
            }
            if h <= events::min_step(self.t) {
                return Err(SolverError::StepSizeUnderflow { t: self.t, h });
            }
            attempts += 1;
            self.stats.n_steps += 1;
            let err = self.try_step(system, h, at_boundary);
            if !err.is_finite() {
                self.stats.n_rejected += 1;
                non_finite_in_a_row += 1;
                if non_finite_in_a_row > 20 {
                    return Err(SolverError::NonFinite { t: self.t });
                }
                self.h = h * self.controller.fac_min;
                self.last_rejected = true;
                on_event = false;
                continue;
            }
            non_finite_in_a_row = 0;
            // Look for events in every trial (also one that failed the error test, whose interpolant still
            // brackets the kink well enough): a trial that crosses one is redone to end on it.
            let mut dense_filled = false;
            if n_events > 0 && !(on_event && precise_root) {
                let sc = &mut self.scratch;
                system.events(self.t + h, &sc.y_new, &mut sc.g_end);
                let any_crossing =
                    (0..n_events).any(|i| events::crosses(self.g_start[i], sc.g_end[i]));
                if any_crossing {
                    self.fill_dense(h);
                    dense_filled = true;
                    let sc = &mut self.scratch;
                    if let Some((index, t_root)) = events::earliest_event(
                        system,
                        &sc.dense,
                        &self.g_start,
                        &sc.g_end,
                        &mut sc.g_tmp,
                    ) {
                        if t_root < self.t + h - events::min_separation(self.t, h) {
                            fired = (index, sc.g_end[index].signum());
                            self.stats.n_events += 1;
                            self.h = t_root - self.t;
                            on_event = true;
                            precise_root = err <= 1.0;
                            continue;
                        }
                    }
                }
            } else if n_events > 0 {
                let sc = &mut self.scratch;
                system.events(self.t + h, &sc.y_new, &mut sc.g_end);
            }
            if err > 1.0 {
                self.stats.n_rejected += 1;
                self.h = self.controller.reject(h, err);
                self.last_rejected = true;
                on_event = false;
                continue;
            }
            let t_new = match ends_at {
                Some(te) => te,
                None => self.t + h,
            };
            if !dense_filled {
                if observer.wants_dense(self.t, t_new) {
                    self.fill_dense(h);
                } else {
                    self.scratch.dense.t0 = self.t;
                    self.scratch.dense.h = h;
                }
            }
            // Accept.
            let h_next = self.controller.accept(h, err, self.last_rejected);
            self.last_rejected = false;
            self.stats.n_accepted += 1;
            if at_boundary {
                self.stats.n_boundaries += 1;
                boundary = None;
            }
            let sc = &mut self.scratch;
            self.y = sc.y_new;
            self.t = t_new;
            if at_boundary {
                system.rhs_on_boundary(self.t, &self.y, &mut self.f, Side::After);
                self.stats.n_function += 1;
            } else {
                self.f = sc.k[6];
            }
            if n_events > 0 {
                self.g_start.copy_from_slice(&sc.g_end);
                if on_event && precise_root && self.g_start[fired.0].signum() != fired.1 {
                    self.g_start[fired.0] = fired.1 * f64::MIN_POSITIVE;
                }
            }
            // A step shortened to the end time or a boundary says nothing about the step size the solution
            // allows: keep the planned one if larger. Beyond an event the dynamics change (contact opens or
            // closes): trust the controller, capped by the planned step.
            self.h = if on_event {
                h_next.min(h_planned)
            } else if ends_at.is_some() {
                h_next.max(h_planned)
            } else {
                h_next
            };
            on_event = false;
            if self.y.iter().any(|v| !v.is_finite()) || self.f.iter().any(|v| !v.is_finite()) {
                return Err(SolverError::NonFinite { t: self.t });
            }
            if let ControlFlow::Break(()) = observer.on_step(&self.scratch.dense, &self.y) {
                return Ok(Advance::Stopped { t: self.t });
            }
        }
    }

    /// One trial step of size `h` from (t, y) with k1 = f. Leaves the stages and y_new in the scratch and
    /// returns the scaled error norm (RMS of the error over atol + rtol·max(|y|, |y_new|)).
    /// `on_boundary`: the step ends on a step boundary, so the stages at c = 1 take the limit from before it.
    fn try_step<S: System<N> + ?Sized>(&mut self, system: &S, h: f64, on_boundary: bool) -> f64 {
        use tableau::{A, C, E};
        let sc = &mut self.scratch;
        sc.k[0] = self.f;
        for s in 1..tableau::STAGES {
            for i in 0..N {
                let mut acc = 0.0;
                for j in 0..s {
                    acc += A[s][j] * sc.k[j][i];
                }
                sc.y_stage[i] = self.y[i] + h * acc;
            }
            if on_boundary && C[s] == 1.0 {
                system.rhs_on_boundary(self.t + h, &sc.y_stage, &mut sc.k[s], Side::Before);
            } else {
                system.rhs(self.t + C[s] * h, &sc.y_stage, &mut sc.k[s]);
            }
        }
        // The last row of A is B (FSAL): the 7th stage was evaluated at y_new, the last y_stage.
        sc.y_new = sc.y_stage;
        self.stats.n_function += (tableau::STAGES - 1) as u64;
        let (atol, rtol) = (self.params.atol, self.params.rtol);
        let mut sum = 0.0;
        for i in 0..N {
            let mut e = 0.0;
            for s in 0..tableau::STAGES {
                e += E[s] * sc.k[s][i];
            }
            let scale = atol + rtol * self.y[i].abs().max(sc.y_new[i].abs());
            let r = h * e / scale;
            sum += r * r;
        }
        (sum / N as f64).sqrt()
    }

    /// Dense-output coefficients of the trial step in the scratch (`CONTD5` of `dopri5.f`).
    fn fill_dense(&mut self, h: f64) {
        use tableau::D;
        let sc = &mut self.scratch;
        let d = &mut sc.dense;
        d.t0 = self.t;
        d.h = h;
        for i in 0..N {
            let y0 = self.y[i];
            let y1 = sc.y_new[i];
            let dy = y1 - y0;
            let bspl = h * sc.k[0][i] - dy;
            d.r[0][i] = y0;
            d.r[1][i] = dy;
            d.r[2][i] = bspl;
            d.r[3][i] = dy - h * sc.k[6][i] - bspl;
            let mut acc = 0.0;
            for s in 0..tableau::STAGES {
                acc += D[s] * sc.k[s][i];
            }
            d.r[4][i] = h * acc;
        }
    }

    /// Hairer's `HINIT`: a first step from the local size of f and of its change.
    fn initial_step<S: System<N> + ?Sized>(&mut self, system: &S, span: f64) -> f64 {
        let (atol, rtol) = (self.params.atol, self.params.rtol);
        let norm = |v: &SVector<f64, N>, y: &SVector<f64, N>| {
            let mut s = 0.0;
            for i in 0..N {
                let r = v[i] / (atol + rtol * y[i].abs());
                s += r * r;
            }
            (s / N as f64).sqrt()
        };
        let d0 = norm(&self.y, &self.y);
        let d1 = norm(&self.f, &self.y);
        let mut h0 = if d0 < 1e-10 || d1 < 1e-10 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(self.h_max()).min(span);
        let y1 = self.y + self.f * h0;
        let mut f1 = SVector::zeros();
        system.rhs(self.t + h0, &y1, &mut f1);
        self.stats.n_function += 1;
        let d2 = norm(&(f1 - self.f), &self.y) / h0;
        let dm = d1.max(d2);
        let h1 = if dm <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            math::powf(0.01 / dm, 1.0 / tableau::ORDER as f64)
        };
        let h = (100.0 * h0).min(h1).min(self.h_max()).min(span);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            span.min(1e-6)
        }
    }
}
