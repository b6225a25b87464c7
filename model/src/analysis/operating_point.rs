//! One operating point of a periodically forced system, as the bifurcation sweep and the single-run commands need
//! it (MODEL.md §5 steps 3–4, §13): integrate over the transient (400 T by default), take the Poincaré section of
//! one displacement/velocity pair at exact multiples of the section period from the dense output over the kept
//! window (400 T), measure the excitation-locked ratio ‖y(end) − y(end of transient)‖/‖y‖, estimate the largest
//! Lyapunov exponent from a twin trajectory when needed, and classify the motion. A divergence guard stops a run
//! whose displacement leaves a bound and keeps what was sampled until then.
//!
//! Generic over any [`System<N>`], so it is tested on a forced Duffing oscillator.

use super::classify::{Classification, ClassifierParams, Regime, classify, locked_ratio};
use super::lyapunov::{LyapunovError, LyapunovParams, Trajectory, largest_exponent};
use crate::dynamics::model::DEFAULT_DIVERGENCE_BOUND;
use crate::solver::{
    Advance, AnyIntegrator, DenseStep, SolverError, SolverParams, Stats, StepObserver, System,
};
use nalgebra::SVector;
use std::ops::ControlFlow;
use thiserror::Error;

/// Why a point could not be run (bad settings; a divergence is a result, not an error).
#[derive(Debug, Error, PartialEq)]
pub enum PointError {
    #[error("section period {period} must be finite and > 0")]
    BadPeriod { period: f64 },
    #[error("kept window must hold at least 1 period, got {kept}")]
    NoKeptPeriods { kept: u64 },
    #[error("state index {index} is outside the state of dimension {dimension}")]
    BadIndex { index: usize, dimension: usize },
    #[error("divergence bound {bound} must be finite and > 0")]
    BadBound { bound: f64 },
    #[error("uniform sample interval {dt} must be finite and > 0")]
    BadSampleInterval { dt: f64 },
    #[error("solver: {0}")]
    Solver(#[from] SolverError),
}

/// When to run the twin trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LyapunovMode {
    /// Never.
    Off,
    /// Only if the excitation-locked test fails (a locked orbit is regular; saves the twin's cost).
    WhenUnlocked,
    /// Always.
    Always,
}

pub use crate::solver::Method;

/// How long the discarded transient is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TransientMode {
    /// Always `transient_periods`.
    Full,
    /// Try this many periods first. The kept window keeps its full length and the classifier's own locked test
    /// over it decides: a point that comes out excitation-locked has converged (its state repeats over the whole
    /// kept window); any other point is run again with the full transient, so only locked points ever end their
    /// transient early.
    TryShort(u64),
    /// The caller that knows the system's slowest decay chooses (`GearPoint::run`); [`run_point`] runs `Full`.
    Auto,
}

/// Which state components the section and the distances use.
#[derive(Debug, Clone, PartialEq)]
pub struct StateLayout<const N: usize> {
    /// Index of the sectioned displacement (u_I).
    pub displacement: usize,
    /// Index of its velocity (du_I/dτ).
    pub velocity: usize,
    /// Weights of the locked-ratio and Lyapunov norms; 0 excludes a component (e.g. a mesh phase).
    pub weights: [f64; N],
}

/// Settings of one point.
#[derive(Debug, Clone, PartialEq)]
pub struct PointSettings {
    /// Section period T (e.g. 2π/Ω_I).
    pub period: f64,
    /// Periods discarded before the section (MODEL.md §5 step 3: 400).
    pub transient_periods: u64,
    /// Periods kept (MODEL.md §5 step 4: 400, samples n = 401 … 800).
    pub kept_periods: u64,
    pub lyapunov: LyapunovMode,
    /// Intervals (of one period) of the twin trajectory: alignment, then accumulation. The twin runs beside the
    /// last `lyapunov_transient + lyapunov_intervals` periods of the kept window (fewer if the window is shorter:
    /// see [`PointSettings::twin_window`]).
    pub lyapunov_transient: usize,
    pub lyapunov_intervals: usize,
    /// Initial (and renormalised) separation of the twin [units of the state]. It must stand well above the
    /// difference that integration error alone makes between two runs at the solver's tolerance, or the
    /// estimate measures that error instead of the dynamics (see [`PointSettings::paper`]).
    pub lyapunov_d0: f64,
    /// |displacement| above this stops the run as diverged.
    pub divergence_bound: f64,
    /// Record the state every this many time units over the kept window (`None`: no time series).
    pub uniform_dt: Option<f64>,
    pub solver: SolverParams,
    pub method: Method,
    pub transient: TransientMode,
    pub classifier: ClassifierParams,
}

/// Relative tolerance of an analysed point (MODEL.md §5 step 3): with the C² cubic mesh tables (the default)
/// rtol 1e-4, atol 1e-6 err less at the Poincaré samples than linear tables at rtol 1e-6, atol 1e-9 did, with
/// 0.4–0.9 of the right-hand sides (§11).
pub const POINT_RTOL: f64 = 1e-4;
/// Absolute tolerance of an analysed point, in the units of the state (see [`POINT_RTOL`]).
pub const POINT_ATOL: f64 = 1e-6;

impl PointSettings {
    /// MODEL.md §5 defaults for section period `period`: 400 + 400 periods, twin only when unlocked, rtol
    /// [`POINT_RTOL`], atol [`POINT_ATOL`].
    pub fn paper(period: f64) -> Self {
        Self {
            period,
            transient_periods: 400,
            kept_periods: 400,
            lyapunov: LyapunovMode::WhenUnlocked,
            lyapunov_transient: 10,
            lyapunov_intervals: 100,
            // On the gear train at rtol 1e-6 a separation of 1e-7 gave exponents 0.3–1.5 per period too high
            // (noise: single periods grew ×50–×200), while 1e-5…1e-4 agree within 0.02 with a reference at
            // rtol 1e-9 (tests/lyapunov_accuracy.rs); the attractors span |u| ≈ 0.1–2, so 1e-4 is still linear.
            lyapunov_d0: 1e-4,
            divergence_bound: DEFAULT_DIVERGENCE_BOUND,
            uniform_dt: None,
            solver: SolverParams {
                rtol: POINT_RTOL,
                atol: POINT_ATOL,
                ..SolverParams::default()
            },
            method: Method::DormandPrince,
            transient: TransientMode::Full,
            classifier: ClassifierParams::default(),
        }
    }

    /// (alignment, accumulation) periods of the twin inside the kept window: the settings' values, or, if the
    /// window is shorter than their sum, at least one accumulated period and the rest for alignment.
    pub fn twin_window(&self) -> (usize, usize) {
        let kept = self.kept_periods as usize;
        if self.lyapunov_transient + self.lyapunov_intervals <= kept {
            (self.lyapunov_transient, self.lyapunov_intervals)
        } else {
            let intervals = kept.saturating_sub(self.lyapunov_transient).max(1);
            (kept - intervals, intervals)
        }
    }
}

/// The run was stopped before its end.
#[derive(Debug, Clone, PartialEq)]
pub struct Divergence {
    /// Time at which the run stopped.
    pub t: f64,
    /// What stopped it.
    pub reason: String,
}

/// Everything one point produced.
#[derive(Debug, Clone)]
pub struct PointRun<const N: usize> {
    /// Section times and points (displacement, velocity) over the kept window (as far as it got).
    pub section_times: Vec<f64>,
    pub sections: Vec<[f64; 2]>,
    /// Uniform samples (t, state) over the kept window, if requested.
    pub samples: Vec<(f64, SVector<f64, N>)>,
    /// ‖y(end) − y(end of transient)‖/‖y(end)‖ (weighted).
    pub locked_ratio: Option<f64>,
    /// Largest Lyapunov exponent per section period.
    pub lyapunov: Option<f64>,
    /// The classifier's verdict and evidence (`Diverged` carries none).
    pub classification: Option<Classification>,
    pub regime: Regime,
    /// State at the end (the warm start of the next point), `None` if diverged.
    pub final_state: Option<SVector<f64, N>>,
    pub divergence: Option<Divergence>,
    /// Solver counters of the main trajectory (of both runs when a short transient was tried first).
    pub stats: Stats,
    /// The method that integrated it.
    pub method: Method,
    /// The transient periods that were discarded.
    pub transient_periods: u64,
}

/// Observer of the kept window: section points at exact n·T from the dense output, uniform samples, and the
/// divergence guard.
struct WindowObserver<'a, const N: usize> {
    layout: &'a StateLayout<N>,
    period: f64,
    next_section: u64,
    last_section: u64,
    uniform_dt: Option<f64>,
    next_uniform: u64,
    t_start: f64,
    bound: f64,
    section_times: Vec<f64>,
    sections: Vec<[f64; 2]>,
    samples: Vec<(f64, SVector<f64, N>)>,
    diverged_at: Option<f64>,
}

impl<'a, const N: usize> WindowObserver<'a, N> {
    /// The observer of the kept window that follows `transient_periods` discarded periods.
    fn new(layout: &'a StateLayout<N>, settings: &PointSettings, transient_periods: u64) -> Self {
        WindowObserver {
            layout,
            period: settings.period,
            next_section: transient_periods + 1,
            last_section: transient_periods + settings.kept_periods,
            uniform_dt: settings.uniform_dt,
            next_uniform: 0,
            t_start: transient_periods as f64 * settings.period,
            bound: settings.divergence_bound,
            section_times: Vec::with_capacity(settings.kept_periods as usize),
            sections: Vec::with_capacity(settings.kept_periods as usize),
            samples: Vec::new(),
            diverged_at: None,
        }
    }

    /// The window starts at the end of the transient, state `y`: the first uniform sample.
    fn start_window(&mut self, y: &SVector<f64, N>) {
        if self.uniform_dt.is_some() {
            self.samples.push((self.t_start, *y));
            self.next_uniform = 1;
        }
    }

    /// What was sampled until `solver` stopped for `reason`.
    fn into_diverged_run(
        self,
        solver: &AnyIntegrator<N>,
        reason: String,
        method: Method,
        transient_periods: u64,
    ) -> PointRun<N> {
        PointRun {
            section_times: self.section_times,
            sections: self.sections,
            samples: self.samples,
            locked_ratio: None,
            lyapunov: None,
            classification: None,
            regime: Regime::Diverged,
            final_state: None,
            divergence: Some(Divergence {
                t: self.diverged_at.unwrap_or(solver.t()),
                reason,
            }),
            stats: solver.stats().clone(),
            method,
            transient_periods,
        }
    }
    fn record(&mut self, step: &DenseStep<N>, y_end: &SVector<f64, N>) -> ControlFlow<()> {
        let t1 = step.t1();
        while self.next_section <= self.last_section {
            let t = self.next_section as f64 * self.period;
            // a section time on the step's end uses the end state itself (exact)
            if t > t1 + 1e-12 * t1.abs().max(1.0) {
                break;
            }
            let (u, v) = if (t - t1).abs() <= 1e-12 * t1.abs().max(1.0) {
                (y_end[self.layout.displacement], y_end[self.layout.velocity])
            } else {
                (
                    step.eval_component(self.layout.displacement, t),
                    step.eval_component(self.layout.velocity, t),
                )
            };
            self.section_times.push(t);
            self.sections.push([u, v]);
            self.next_section += 1;
        }
        if let Some(dt) = self.uniform_dt {
            loop {
                let t = self.t_start + self.next_uniform as f64 * dt;
                if t > t1 {
                    break;
                }
                self.samples.push((t, step.eval(t)));
                self.next_uniform += 1;
            }
        }
        self.guard(t1, y_end)
    }

    /// A section time or a uniform sample falls inside (t0, t1]: the step's interpolant is needed.
    fn sample_due(&self, t1: f64) -> bool {
        let section_due = self.next_section <= self.last_section
            && self.next_section as f64 * self.period <= t1 + 1e-12 * t1.abs().max(1.0);
        let uniform_due = self
            .uniform_dt
            .is_some_and(|dt| self.t_start + self.next_uniform as f64 * dt <= t1);
        section_due || uniform_due
    }

    fn guard(&mut self, t: f64, y: &SVector<f64, N>) -> ControlFlow<()> {
        if y[self.layout.displacement].abs() > self.bound {
            self.diverged_at = Some(t);
            return ControlFlow::Break(());
        }
        ControlFlow::Continue(())
    }
}

impl<const N: usize> StepObserver<N> for WindowObserver<'_, N> {
    fn on_step(&mut self, step: &DenseStep<N>, y_end: &SVector<f64, N>) -> ControlFlow<()> {
        self.record(step, y_end)
    }

    fn wants_dense(&self, _t0: f64, t1: f64) -> bool {
        self.sample_due(t1)
    }
}

/// The divergence guard of the transient: looks at the step's end state only.
struct Guard<'a, const N: usize> {
    layout: &'a StateLayout<N>,
    bound: f64,
}

impl<const N: usize> StepObserver<N> for Guard<'_, N> {
    fn on_step(&mut self, _: &DenseStep<N>, y_end: &SVector<f64, N>) -> ControlFlow<()> {
        if y_end[self.layout.displacement].abs() > self.bound {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }

    fn wants_dense(&self, _: f64, _: f64) -> bool {
        false
    }
}

/// Runs one point of `system` from state `y0` at τ = 0.
pub fn run_point<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    y0: SVector<f64, N>,
    layout: &StateLayout<N>,
    settings: &PointSettings,
) -> Result<PointRun<N>, PointError> {
    check_settings(layout, settings)?;
    let run = |transient_periods: u64| run_with(system, y0, layout, settings, transient_periods);
    match short_transient(settings) {
        Some(short) => {
            let first = run(short)?;
            if first.regime != Regime::Diverged
                && first
                    .locked_ratio
                    .is_some_and(|r| r < settings.classifier.locked_tolerance)
            {
                return Ok(first);
            }
            let mut again = run(settings.transient_periods)?;
            again.stats = add_stats(&first.stats, &again.stats);
            Ok(again)
        }
        None => run(settings.transient_periods),
    }
}

/// The settings' own checks: a positive finite period, bound and sample interval, a kept window, and state
/// indices inside the state.
fn check_settings<const N: usize>(
    layout: &StateLayout<N>,
    settings: &PointSettings,
) -> Result<(), PointError> {
    let period = settings.period;
    if !(period.is_finite() && period > 0.0) {
        return Err(PointError::BadPeriod { period });
    }
    if settings.kept_periods == 0 {
        return Err(PointError::NoKeptPeriods { kept: 0 });
    }
    for index in [layout.displacement, layout.velocity] {
        if index >= N {
            return Err(PointError::BadIndex {
                index,
                dimension: N,
            });
        }
    }
    if !(settings.divergence_bound.is_finite() && settings.divergence_bound > 0.0) {
        return Err(PointError::BadBound {
            bound: settings.divergence_bound,
        });
    }
    if let Some(dt) = settings.uniform_dt {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(PointError::BadSampleInterval { dt });
        }
    }
    Ok(())
}

/// The shorter transient to try first, if the settings ask for one shorter than the full transient.
fn short_transient(settings: &PointSettings) -> Option<u64> {
    match settings.transient {
        TransientMode::TryShort(n) if n < settings.transient_periods => Some(n),
        _ => None,
    }
}

fn add_stats(a: &Stats, b: &Stats) -> Stats {
    Stats {
        n_function: a.n_function + b.n_function,
        n_accepted: a.n_accepted + b.n_accepted,
        n_rejected: a.n_rejected + b.n_rejected,
        n_steps: a.n_steps + b.n_steps,
        n_events: a.n_events + b.n_events,
        n_boundaries: a.n_boundaries + b.n_boundaries,
    }
}

/// The integration of one run reached its end, or stopped for the reason given.
type Reached = Result<(), String>;

/// One run of the point with the settings' method and `transient_periods` discarded periods: the transient under the
/// guard, the kept window under the observer, the twin's exponent if wanted, and the classification.
fn run_with<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    y0: SVector<f64, N>,
    layout: &StateLayout<N>,
    settings: &PointSettings,
    transient_periods: u64,
) -> Result<PointRun<N>, PointError> {
    let method = match settings.method {
        Method::Auto => Method::DormandPrince,
        chosen => chosen,
    };
    let mut solver = AnyIntegrator::new(method, settings.solver.clone(), 0.0, y0)?;
    let mut obs = WindowObserver::new(layout, settings, transient_periods);
    let diverged = |obs: WindowObserver<'_, N>, solver: &AnyIntegrator<N>, reason: String| {
        obs.into_diverged_run(solver, reason, method, transient_periods)
    };
    if let Err(reason) = run_transient(system, &mut solver, &mut obs, settings, transient_periods) {
        return Ok(diverged(obs, &solver, reason));
    }
    obs.start_window(solver.y());
    let y_transient = *solver.y();
    let twin = match run_window(system, &mut solver, &mut obs, settings, transient_periods) {
        Ok(twin) => twin,
        Err(reason) => return Ok(diverged(obs, &solver, reason)),
    };
    let y_end = *solver.y();
    let ratio = locked_ratio(y_transient.as_slice(), y_end.as_slice(), &layout.weights);
    let stats = solver.stats().clone();
    let lyapunov = match window_exponent(system, twin, ratio, layout, settings) {
        Ok(lyapunov) => lyapunov,
        Err(reason) => return Ok(diverged(obs, &solver, reason)),
    };
    let classification = classify(&obs.sections, Some(ratio), lyapunov, &settings.classifier).ok();
    let regime = classification
        .as_ref()
        .map(|c| c.regime)
        .unwrap_or(Regime::Diverged);
    Ok(PointRun {
        section_times: obs.section_times,
        sections: obs.sections,
        samples: obs.samples,
        locked_ratio: Some(ratio),
        lyapunov,
        classification,
        regime,
        final_state: Some(y_end),
        divergence: None,
        stats,
        method,
        transient_periods,
    })
}

/// The reason of a stop by the divergence guard.
fn bound_exceeded(settings: &PointSettings) -> String {
    format!(
        "|u| exceeded the divergence bound {}",
        settings.divergence_bound
    )
}

/// Integrates over the transient with only the divergence guard.
fn run_transient<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    solver: &mut AnyIntegrator<N>,
    obs: &mut WindowObserver<'_, N>,
    settings: &PointSettings,
    transient_periods: u64,
) -> Reached {
    let mut guard = Guard {
        layout: obs.layout,
        bound: settings.divergence_bound,
    };
    let t_transient = transient_periods as f64 * settings.period;
    match solver.advance_to(system, t_transient, &mut guard) {
        Ok(Advance::Reached) => Ok(()),
        Ok(Advance::Stopped { t }) => {
            obs.diverged_at = Some(t);
            Err(bound_exceeded(settings))
        }
        Err(e) => Err(e.to_string()),
    }
}

/// Where the twin trajectory starts (a copy of the main solver) and the main trajectory's (time, state) at the
/// period ends of the twin's window; `None` without a twin window.
struct TwinStart<const N: usize> {
    solver: Option<AnyIntegrator<N>>,
    base_states: Vec<(f64, SVector<f64, N>)>,
}

/// Integrates the kept window. It runs to the start of the twin's window, then period by period, so that the
/// twin's base states are exact step ends of the main trajectory (the twin itself starts from a copy of this
/// solver).
fn run_window<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    solver: &mut AnyIntegrator<N>,
    obs: &mut WindowObserver<'_, N>,
    settings: &PointSettings,
    transient_periods: u64,
) -> Result<TwinStart<N>, String> {
    let period = settings.period;
    let t_end = (transient_periods + settings.kept_periods) as f64 * period;
    let twin_periods = if settings.lyapunov == LyapunovMode::Off {
        0
    } else {
        let (align, accumulate) = settings.twin_window();
        (align + accumulate) as u64
    };
    let first_twin_period = transient_periods + settings.kept_periods - twin_periods;
    let mut stops = vec![first_twin_period as f64 * period];
    stops.extend(
        (first_twin_period + 1..=first_twin_period + twin_periods).map(|n| n as f64 * period),
    );
    let mut twin = TwinStart {
        solver: None,
        base_states: Vec::with_capacity(twin_periods as usize + 1),
    };
    for (i, &stop) in stops.iter().enumerate() {
        let stop = if i + 1 == stops.len() { t_end } else { stop };
        match solver.advance_to(system, stop, obs) {
            Ok(Advance::Reached) => {}
            Ok(Advance::Stopped { .. }) => return Err(bound_exceeded(settings)),
            Err(e) => return Err(e.to_string()),
        }
        if twin_periods > 0 {
            if i == 0 {
                twin.solver = Some(solver.clone());
            }
            twin.base_states.push((stop, *solver.y()));
        }
    }
    Ok(twin)
}

/// The twin trajectory's exponent when the settings want it (always, or when the locked ratio `ratio` says the
/// motion is not excitation-locked); a flow failure of the twin stops the point with its reason.
fn window_exponent<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    twin: TwinStart<N>,
    ratio: f64,
    layout: &StateLayout<N>,
    settings: &PointSettings,
) -> Result<Option<f64>, String> {
    let want_twin = match settings.lyapunov {
        LyapunovMode::Off => false,
        LyapunovMode::Always => true,
        LyapunovMode::WhenUnlocked => ratio >= settings.classifier.locked_tolerance,
    };
    match (want_twin, twin.solver) {
        (true, Some(start)) => {
            match twin_exponent(system, start, &twin.base_states, layout, settings) {
                Ok(l) => Ok(Some(l)),
                Err(LyapunovError::Flow(e)) => Err(format!("twin trajectory: {e}")),
                // a degenerate separation (e.g. the twin collapsed exactly onto the base) carries no exponent
                Err(_) => Ok(None),
            }
        }
        _ => Ok(None),
    }
}

/// The largest Lyapunov exponent per period by a twin trajectory beside the main one: `base_states` are the main
/// trajectory's (time, state) at the twin window's period ends (the first at its start, where `solver` was
/// copied).
fn twin_exponent<const N: usize, S: System<N> + ?Sized>(
    system: &S,
    mut solver: AnyIntegrator<N>,
    base_states: &[(f64, SVector<f64, N>)],
    layout: &StateLayout<N>,
    settings: &PointSettings,
) -> Result<f64, LyapunovError<SolverError>> {
    let (n_transient, n_intervals) = settings.twin_window();
    let params = LyapunovParams {
        d0: settings.lyapunov_d0,
        n_transient,
        n_intervals,
        weights: Some(layout.weights.to_vec()),
    };
    let mut base = base_states[0].1.as_slice().to_vec();
    let estimate = largest_exponent(&mut base, &params, |which, k, state| {
        match which {
            // the main trajectory already went there
            Trajectory::Base => state.copy_from_slice(base_states[k + 1].1.as_slice()),
            Trajectory::Twin => {
                let (t0, t1) = (base_states[k].0, base_states[k + 1].0);
                solver.reset_state(t0, SVector::from_column_slice(state));
                match solver.advance_to(system, t1, &mut crate::solver::NoObserver)? {
                    Advance::Reached => {}
                    Advance::Stopped { t } => return Err(SolverError::NonFinite { t }),
                }
                state.copy_from_slice(solver.y().as_slice());
            }
        }
        Ok(())
    })?;
    Ok(estimate.per_interval)
}
