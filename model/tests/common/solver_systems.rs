//! Test systems shared by the solver tests: the Van der Pol oscillator (the golden step counts), a dead-zone
//! oscillator with its exact solution (events), a right-hand side that switches at a declared step boundary, and
//! one whose boundary counts as passed within a tolerance (as the gear model's mesh kinks do).

use std::f64::consts::PI;
use std::ops::ControlFlow;

use geartrain::solver::{
    DenseStep, Dopri5, Integrator, NoObserver, Scheme, Side, SolverParams, Stats, System,
};
use nalgebra::SVector;

type V2 = SVector<f64, 2>;

/// `n` steps of exactly `h` of method `M` from `y0` at t = 0: tolerances so loose that every step is accepted,
/// and `advance_to` called on the uniform grid (the controller proposes ≥ h, the end time clips it). Returns the
/// end state and every step's interpolant (for measured orders).
#[allow(dead_code)] // the explicit methods' order tests use it, the Rosenbrock tests do not
pub fn uniform_steps<const N: usize, M: Scheme<N>, S: System<N>>(
    system: &S,
    y0: SVector<f64, N>,
    h: f64,
    n: usize,
) -> (SVector<f64, N>, Vec<DenseStep<N>>) {
    let params = SolverParams {
        rtol: 0.5,
        atol: 1.0,
        h_init: h,
        ..SolverParams::default()
    };
    let mut solver = Integrator::<N, M>::new(params, 0.0, y0).unwrap();
    let mut steps = Vec::new();
    for k in 1..=n {
        let mut record = |s: &DenseStep<N>, _: &SVector<f64, N>| {
            steps.push(s.clone());
            ControlFlow::Continue(())
        };
        solver
            .advance_to(system, k as f64 * h, &mut record)
            .unwrap();
    }
    assert_eq!(
        solver.stats().n_accepted as usize,
        n,
        "{}: one step per grid interval",
        M::NAME
    );
    (*solver.y(), steps)
}

/// y'' = −y from (1, 0): y = (cos t, −sin t).
#[allow(dead_code)] // the explicit methods' dense-output tests use it
pub struct Harmonic;

impl System<2> for Harmonic {
    fn rhs(&self, _t: f64, y: &V2, dy: &mut V2) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }
}

/// Van der Pol oscillator, μ = 5 (the golden problem: y(0) = (2, 0), t ∈ [0, 20]).
#[allow(dead_code)] // the explicit methods' golden step counts use it, the Rosenbrock tests do not
pub struct VanDerPol;

impl System<2> for VanDerPol {
    fn rhs(&self, _t: f64, y: &V2, dy: &mut V2) {
        dy[0] = y[1];
        dy[1] = 5.0 * (1.0 - y[0] * y[0]) * y[1] - y[0];
    }
}

/// y'' = −f(y) with a dead zone |y| ≤ 0.5 (a backlash kink): event location on y = ±0.5 removes rejections.
pub struct DeadZone;

impl System<2> for DeadZone {
    fn rhs(&self, _t: f64, y: &V2, dy: &mut V2) {
        let f = if y[0] > 0.5 {
            y[0] - 0.5
        } else if y[0] < -0.5 {
            y[0] + 0.5
        } else {
            0.0
        };
        dy[0] = y[1];
        dy[1] = -100.0 * f;
    }
    fn n_events(&self) -> usize {
        2
    }
    fn events(&self, _t: f64, y: &V2, g: &mut [f64]) {
        g[0] = y[0] - 0.5;
        g[1] = y[0] + 0.5;
    }
}

/// Exact solution of [`DeadZone`] from y(0) = (1.5, 0): contact arcs of ω = 10 about ±0.5 (amplitude 1, a
/// quarter period π/20 from rest to the zone edge) and free flights across the zone at speed 10 (0.1 each).
pub fn dead_zone_exact(t: f64) -> V2 {
    let quarter = PI / 20.0;
    let period = 4.0 * quarter + 0.2;
    let s = t.rem_euclid(period);
    let arc = |tau: f64| (tau.sin(), tau.cos()); // phase of the contact oscillation
    if s < quarter {
        let (sn, cs) = arc(10.0 * s);
        V2::new(0.5 + cs, -10.0 * sn)
    } else if s < quarter + 0.1 {
        V2::new(0.5 - 10.0 * (s - quarter), -10.0)
    } else if s < 3.0 * quarter + 0.1 {
        let (sn, cs) = arc(10.0 * (s - quarter - 0.1));
        V2::new(-0.5 - sn, -10.0 * cs)
    } else if s < 3.0 * quarter + 0.2 {
        V2::new(-0.5 + 10.0 * (s - 3.0 * quarter - 0.1), 10.0)
    } else {
        let (sn, cs) = arc(10.0 * (s - 3.0 * quarter - 0.2));
        V2::new(0.5 + sn, 10.0 * cs)
    }
}

/// y' = +1 before t = 1 and −1 after: a discontinuous right-hand side with a declared step boundary at t = 1.
pub struct SwitchAtOne;

impl System<1> for SwitchAtOne {
    fn rhs(&self, t: f64, _y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>) {
        dy[0] = if t < 1.0 { 1.0 } else { -1.0 };
    }
    fn rhs_on_boundary(&self, _t: f64, _y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>, side: Side) {
        dy[0] = if side == Side::Before { 1.0 } else { -1.0 };
    }
    fn next_boundary(&self, t: f64, _y: &SVector<f64, 1>) -> Option<f64> {
        (t < 1.0).then_some(1.0)
    }
}

/// Integrates [`SwitchAtOne`] with method `M` from y(0) = 0 to t = 2 at the default tolerances: y(2) = 0 with one
/// step ending on the boundary and none rejected.
pub fn assert_steps_onto_the_switch<M: Scheme<1>>() {
    let mut solver =
        Integrator::<1, M>::new(SolverParams::default(), 0.0, SVector::<f64, 1>::new(0.0)).unwrap();
    solver
        .advance_to(&SwitchAtOne, 2.0, &mut NoObserver)
        .unwrap();
    let (y_end, stats) = (solver.y()[0], solver.stats());
    assert!(y_end.abs() < 1e-13, "{}: y(2) = {y_end:e}", M::NAME);
    assert_eq!(stats.n_rejected, 0, "{}", M::NAME);
    assert_eq!(stats.n_boundaries, 1, "{}", M::NAME);
}

/// [`DeadZone`] with method `M` from y(0) = (1.5, 0) to t = 20 at rtol = atol = 1e-8, with or without event
/// location: the counters and the error of y(20) against [`dead_zone_exact`].
#[allow(dead_code)] // Dormand–Prince's own event test checks more than this run
pub fn dead_zone_run<M: Scheme<2>>(locate_events: bool) -> (Stats, f64) {
    let params = SolverParams {
        rtol: 1e-8,
        atol: 1e-8,
        locate_events,
        ..SolverParams::default()
    };
    let mut solver = Integrator::<2, M>::new(params, 0.0, V2::new(1.5, 0.0)).unwrap();
    solver.advance_to(&DeadZone, 20.0, &mut NoObserver).unwrap();
    (*solver.stats(), (solver.y() - dead_zone_exact(20.0)).norm())
}

/// The golden problem with method `M` ([`VanDerPol`] from y(0) = (2, 0) to t = 20 at rtol = atol = 1e-6): the
/// counters add up, every attempt costs `stages` new evaluations (plus f(t0) and the initial-step probe), y(20)
/// lies within 1e-4 of Dormand–Prince 5(4) at rtol = atol = 1e-12, and (accepted, rejected, evaluations) equal
/// `golden` (they change only if the tableau, the error norm, the controller or the initial step change).
#[allow(dead_code)] // the explicit methods' golden step counts use it, the Rosenbrock tests do not
pub fn assert_van_der_pol_golden<M: Scheme<2>>(stages: u64, golden: (u64, u64, u64)) {
    let tolerance = |tol: f64| SolverParams {
        rtol: tol,
        atol: tol,
        ..SolverParams::default()
    };
    let mut solver = Integrator::<2, M>::new(tolerance(1e-6), 0.0, V2::new(2.0, 0.0)).unwrap();
    solver
        .advance_to(&VanDerPol, 20.0, &mut NoObserver)
        .unwrap();
    let mut reference =
        Integrator::<2, Dopri5<2>>::new(tolerance(1e-12), 0.0, V2::new(2.0, 0.0)).unwrap();
    reference
        .advance_to(&VanDerPol, 20.0, &mut NoObserver)
        .unwrap();
    let s = *solver.stats();
    let error = (solver.y() - reference.y()).norm();
    println!(
        "{}: Van der Pol μ = 5, [0, 20], rtol = atol = 1e-6: {s:?}, error {error:e}",
        M::NAME
    );
    assert_eq!(s.n_steps, s.n_accepted + s.n_rejected + s.n_events);
    assert_eq!(
        s.n_function,
        stages * s.n_steps + 2,
        "{stages} new stages per attempt + f(t0) + the HINIT probe"
    );
    assert!(error < 1e-4, "y(20) error {error:e}");
    assert_eq!((s.n_accepted, s.n_rejected, s.n_function), golden);
}

/// The dead-zone oscillator's four kinks per bounce are located and stepped onto by method `M`: more than 80
/// events, fewer than half the rejections of the run without event location, an error below `max_error` and
/// below a quarter of that run's.
#[allow(dead_code)] // the explicit methods' event tests use it
pub fn assert_events_pay<M: Scheme<2>>(max_error: f64) {
    let (with, err_with) = dead_zone_run::<M>(true);
    let (without, err_without) = dead_zone_run::<M>(false);
    println!("{} with events: {with:?}, error {err_with:e}", M::NAME);
    println!(
        "{} without:     {without:?}, error {err_without:e}",
        M::NAME
    );
    assert!(with.n_events > 80, "{} events", with.n_events);
    assert!(with.n_rejected * 2 < without.n_rejected);
    assert!(err_with < max_error, "error with events {err_with:e}");
    assert!(4.0 * err_with < err_without);
}

/// y' = +`slope` before t = `at` and −`slope` after, whose boundary, like the gear model's mesh kinks, counts as
/// passed within `within` of it.
pub struct JumpWithTolerance {
    pub at: f64,
    pub slope: f64,
    pub within: f64,
}

impl System<1> for JumpWithTolerance {
    fn rhs(&self, t: f64, _y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>) {
        dy[0] = if t < self.at { self.slope } else { -self.slope };
    }
    fn rhs_on_boundary(&self, _t: f64, _y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>, side: Side) {
        dy[0] = if side == Side::Before {
            self.slope
        } else {
            -self.slope
        };
    }
    fn next_boundary(&self, t: f64, _y: &SVector<f64, 1>) -> Option<f64> {
        (t < self.at - self.within).then_some(self.at)
    }
}

/// A call that ends `short` before the boundary of `system`, inside its tolerance, leaves the next call on the
/// boundary, which the system announces as passed: that call must start from the derivative beyond it and
/// step over the jump. With the derivative from before it the steps have the jump `short` ahead inside them;
/// at a tight tolerance and a late time (the gear train's reference runs end their transient at τ ≈ 4e3 a
/// round-off short of the kink where every mesh sits on φ = 0) they were rejected down to step-size underflow.
/// Checks y(2 `at`) from y(0) = −slope·at and that at most `max_rejected` steps fail.
fn assert_continues_past_a_boundary_it_stopped_short_of<M: Scheme<1>>(
    system: &JumpWithTolerance,
    short: f64,
    params: SolverParams,
    max_rejected: u64,
) {
    let (at, slope) = (system.at, system.slope);
    let mut solver =
        Integrator::<1, M>::new(params, 0.0, SVector::<f64, 1>::new(-slope * at)).unwrap();
    let stop = at - short;
    solver.advance_to(system, stop, &mut NoObserver).unwrap();
    solver
        .advance_to(system, 2.0 * at, &mut NoObserver)
        .unwrap_or_else(|e| {
            panic!(
                "{}: from {short:e} short of the boundary at {at}: {e}",
                M::NAME
            )
        });
    // the integrator takes the derivative beyond the jump over the last `short` before it
    let exact = -slope * (at - stop) - slope * (2.0 * at - stop);
    assert!(
        (solver.y()[0] - exact).abs() < 1e-12 * slope * at,
        "{}: y(2 at) = {}, want {exact}",
        M::NAME,
        solver.y()[0]
    );
    assert!(
        solver.stats().n_rejected <= max_rejected,
        "{}: {:?}",
        M::NAME,
        solver.stats()
    );
}

/// [`assert_continues_past_a_boundary_it_stopped_short_of`] for method `M` early in a run at the default
/// tolerance (4 ulp short of t = 1) and late in one at the reference tolerance rtol 1e-9, atol 1e-12 (1e-10 short
/// of t = 4096, where the smallest step the round-off allows, 9e-12, is longer than any step the error test
/// accepts across the jump with the derivative before it).
pub fn continues_past_a_boundary_it_stopped_short_of<M: Scheme<1>>() {
    let early = JumpWithTolerance {
        at: 1.0,
        slope: 1000.0,
        within: 1e-9,
    };
    let late = JumpWithTolerance {
        at: 4096.0,
        slope: 1000.0,
        within: 1e-6,
    };
    let reference = SolverParams {
        rtol: 1e-9,
        atol: 1e-12,
        ..SolverParams::default()
    };
    assert_continues_past_a_boundary_it_stopped_short_of::<M>(&late, 1e-10, reference, 2);
    assert_continues_past_a_boundary_it_stopped_short_of::<M>(
        &early,
        4.0 * f64::EPSILON,
        SolverParams::default(),
        2,
    );
}
