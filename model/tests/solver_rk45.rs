//! Tests of the Dormand–Prince 5(4) integrator (`src/solver/`).

use std::f64::consts::PI;
use std::ops::ControlFlow;

use geartrain::solver::{
    Advance, DenseStep, Dopri5, DormandPrince, NoObserver, SolverError, SolverParams, System,
    tableau,
};
use nalgebra::SVector;

type V2 = SVector<f64, 2>;

#[path = "common/solver_systems.rs"]
mod solver_systems;
use solver_systems::{
    DeadZone, VanDerPol, assert_steps_onto_the_switch,
    continues_past_a_boundary_it_stopped_short_of, dead_zone_exact, uniform_steps,
};

/// Linear oscillator y'' = −ω² y as a first-order system; exact solution y = cos ωt for y(0) = (1, 0).
struct Oscillator {
    omega: f64,
}

impl System<2> for Oscillator {
    fn rhs(&self, _t: f64, y: &V2, dy: &mut V2) {
        dy[0] = y[1];
        dy[1] = -self.omega * self.omega * y[0];
    }
}

/// The oscillator with the position's zero crossings as events.
struct OscillatorWithEvents(Oscillator);

impl System<2> for OscillatorWithEvents {
    fn rhs(&self, t: f64, y: &V2, dy: &mut V2) {
        self.0.rhs(t, y, dy)
    }
    fn n_events(&self) -> usize {
        1
    }
    fn events(&self, _t: f64, y: &V2, g: &mut [f64]) {
        g[0] = y[0];
    }
}

fn exact(omega: f64, t: f64) -> V2 {
    V2::new((omega * t).cos(), -omega * (omega * t).sin())
}

#[test]
fn tableau_rows_sum_to_nodes() {
    for i in 0..tableau::STAGES {
        let row: f64 = tableau::A[i].iter().sum();
        assert!(
            (row - tableau::C[i]).abs() < 1e-15,
            "row {i}: {row} vs c = {}",
            tableau::C[i]
        );
    }
    // FSAL: the last row of A equals B.
    for j in 0..6 {
        assert_eq!(tableau::A[6][j], tableau::B[j]);
    }
}

/// Elementary weights Φ(t) of the rooted trees up to order 5 and their values 1/γ(t) (Hairer–Nørsett–Wanner,
/// Solving ODEs I, Table II.2.2). Returns (order, Φ with weights `b`, 1/γ).
fn order_conditions(b: &[f64; 7]) -> Vec<(usize, f64, f64)> {
    let a = &tableau::A;
    let c = &tableau::C;
    let n = tableau::STAGES;
    let ac = |i: usize| {
        (0..n)
            .map(|j| a[i].get(j).copied().unwrap_or(0.0) * c[j])
            .sum::<f64>()
    };
    let ac2 = |i: usize| {
        (0..n)
            .map(|j| a[i].get(j).copied().unwrap_or(0.0) * c[j] * c[j])
            .sum::<f64>()
    };
    let ac3 = |i: usize| {
        (0..n)
            .map(|j| a[i].get(j).copied().unwrap_or(0.0) * c[j].powi(3))
            .sum::<f64>()
    };
    let aac = |i: usize| {
        (0..n)
            .map(|j| a[i].get(j).copied().unwrap_or(0.0) * ac(j))
            .sum::<f64>()
    };
    let aac2 = |i: usize| {
        (0..n)
            .map(|j| a[i].get(j).copied().unwrap_or(0.0) * ac2(j))
            .sum::<f64>()
    };
    let aaac = |i: usize| {
        (0..n)
            .map(|j| a[i].get(j).copied().unwrap_or(0.0) * aac(j))
            .sum::<f64>()
    };
    let acac = |i: usize| {
        (0..n)
            .map(|j| a[i].get(j).copied().unwrap_or(0.0) * c[j] * ac(j))
            .sum::<f64>()
    };
    let sum = |f: &dyn Fn(usize) -> f64| (0..n).map(|i| b[i] * f(i)).sum::<f64>();
    vec![
        (1, sum(&|_| 1.0), 1.0),
        (2, sum(&|i| c[i]), 1.0 / 2.0),
        (3, sum(&|i| c[i] * c[i]), 1.0 / 3.0),
        (3, sum(&ac), 1.0 / 6.0),
        (4, sum(&|i| c[i].powi(3)), 1.0 / 4.0),
        (4, sum(&|i| c[i] * ac(i)), 1.0 / 8.0),
        (4, sum(&ac2), 1.0 / 12.0),
        (4, sum(&aac), 1.0 / 24.0),
        (5, sum(&|i| c[i].powi(4)), 1.0 / 5.0),
        (5, sum(&|i| c[i] * c[i] * ac(i)), 1.0 / 10.0),
        (5, sum(&|i| c[i] * ac2(i)), 1.0 / 15.0),
        (5, sum(&|i| c[i] * aac(i)), 1.0 / 30.0),
        (5, sum(&|i| ac(i) * ac(i)), 1.0 / 20.0),
        (5, sum(&ac3), 1.0 / 20.0),
        (5, sum(&acac), 1.0 / 40.0),
        (5, sum(&aac2), 1.0 / 60.0),
        (5, sum(&aaac), 1.0 / 120.0),
    ]
}

#[test]
fn fifth_order_weights_satisfy_all_17_conditions() {
    for (order, phi, expected) in order_conditions(&tableau::B) {
        assert!(
            (phi - expected).abs() < 1e-14,
            "order {order}: Φ = {phi}, 1/γ = {expected}"
        );
    }
}

#[test]
fn embedded_weights_have_order_four_exactly() {
    let conditions = order_conditions(&tableau::B_HAT);
    for (order, phi, expected) in conditions.iter().filter(|c| c.0 <= 4) {
        assert!(
            (phi - expected).abs() < 1e-14,
            "order {order}: Φ = {phi}, 1/γ = {expected}"
        );
    }
    let violated = conditions
        .iter()
        .filter(|c| c.0 == 5 && (c.1 - c.2).abs() > 1e-6)
        .count();
    assert!(
        violated > 0,
        "the embedded solution must not be of order 5 (else the error estimate is void)"
    );
}

#[test]
fn linear_oscillator_matches_analytic_solution() {
    let sys = Oscillator { omega: 2.0 };
    let params = SolverParams {
        rtol: 1e-10,
        atol: 1e-12,
        ..SolverParams::default()
    };
    let mut solver = DormandPrince::new(params, 0.0, V2::new(1.0, 0.0)).unwrap();
    let t_end = 10.0;
    let outcome = solver.advance_to(&sys, t_end, &mut NoObserver).unwrap();
    assert_eq!(outcome, Advance::Reached);
    assert_eq!(solver.t(), t_end, "the end time is hit exactly");
    let err = (solver.y() - exact(2.0, t_end)).abs().max();
    assert!(err < 1e-8, "global error {err:e}");
}

/// Global error at T = 2π for h and h/2; the ratio gives the order.
#[test]
fn measured_convergence_order_is_five() {
    let sys = Oscillator { omega: 1.0 };
    let t_end = 2.0 * PI;
    let errors: Vec<f64> = [40usize, 80, 160]
        .iter()
        .map(|&n| {
            let (y, _) =
                uniform_steps::<2, Dopri5<2>, _>(&sys, V2::new(1.0, 0.0), t_end / n as f64, n);
            (y - exact(1.0, t_end)).norm()
        })
        .collect();
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!("errors {:e} → {:e}: order {order:.3}", w[0], w[1]);
        assert!((order - 5.0).abs() < 0.3, "measured order {order}");
    }
}

/// The continuous extension between the grid points, at θ = 0.3 and 0.7 of every step.
#[test]
fn dense_output_is_accurate_inside_the_steps() {
    let sys = Oscillator { omega: 1.0 };
    let t_end = 2.0 * PI;
    let max_dense_error = |n: usize| {
        let (_, steps) =
            uniform_steps::<2, Dopri5<2>, _>(&sys, V2::new(1.0, 0.0), t_end / n as f64, n);
        let mut worst: f64 = 0.0;
        for s in &steps {
            for theta in [0.3, 0.7] {
                let t = s.t0 + theta * s.h;
                worst = worst.max((s.eval(t) - exact(1.0, t)).norm());
            }
        }
        worst
    };
    let (e1, e2) = (max_dense_error(40), max_dense_error(80));
    let order = (e1 / e2).log2();
    println!("dense-output errors {e1:e} → {e2:e}: order {order:.3}");
    // A continuous extension of order 4 has local error O(h^5): its global error converges at least with order 4.
    assert!(order > 3.7, "dense-output order {order}");
    assert!(e2 < 1e-6, "dense-output error {e2:e} at h = 2π/80");

    // With the adaptive controller, the interpolant stays within a small multiple of the tolerance.
    let params = SolverParams {
        rtol: 1e-8,
        atol: 1e-10,
        ..SolverParams::default()
    };
    let mut solver = DormandPrince::new(params, 0.0, V2::new(1.0, 0.0)).unwrap();
    let mut worst: f64 = 0.0;
    let mut check = |s: &DenseStep<2>, _: &V2| {
        for k in 1..10 {
            let t = s.t0 + s.h * k as f64 / 10.0;
            worst = worst.max((s.eval(t) - exact(1.0, t)).norm());
        }
        ControlFlow::Continue(())
    };
    solver.advance_to(&sys, 20.0, &mut check).unwrap();
    assert!(worst < 1e-6, "adaptive dense-output error {worst:e}");
}

#[test]
fn events_are_located_on_the_zero_crossings() {
    let sys = OscillatorWithEvents(Oscillator { omega: 1.0 });
    let params = SolverParams {
        rtol: 1e-8,
        atol: 1e-10,
        ..SolverParams::default()
    };
    let mut solver = DormandPrince::new(params, 0.0, V2::new(1.0, 0.0)).unwrap();
    let mut step_ends = Vec::new();
    let mut record = |s: &DenseStep<2>, _: &V2| {
        step_ends.push(s.t1());
        ControlFlow::Continue(())
    };
    solver.advance_to(&sys, 10.0, &mut record).unwrap();
    // cos t = 0 at π/2 + kπ: three roots in [0, 10]. A root first estimated on a trial that failed the error
    // test is located again on the redone step, so each root costs one or two redone attempts.
    let n_events = solver.stats().n_events;
    assert!((3..=6).contains(&n_events), "{n_events} located events");
    for k in 0..3 {
        let root = PI / 2.0 + k as f64 * PI;
        let nearest = step_ends
            .iter()
            .map(|t| (t - root).abs())
            .fold(f64::INFINITY, f64::min);
        // The root is as accurate as the interpolant, i.e. of the order of the tolerance (1e-8).
        assert!(
            nearest < 1e-8,
            "root {root}: nearest step end {nearest:e} away"
        );
    }
}

#[test]
fn event_location_removes_rejections_at_kinks() {
    let run = |locate_events: bool, tol: f64| {
        let params = SolverParams {
            rtol: tol,
            atol: tol,
            locate_events,
            ..SolverParams::default()
        };
        let mut solver = DormandPrince::new(params, 0.0, V2::new(1.5, 0.0)).unwrap();
        solver.advance_to(&DeadZone, 20.0, &mut NoObserver).unwrap();
        (*solver.stats(), *solver.y())
    };
    let reference = dead_zone_exact(20.0);
    let (with, y_with) = run(true, 1e-8);
    let (without, y_without) = run(false, 1e-8);
    let (err_with, err_without) = ((y_with - reference).norm(), (y_without - reference).norm());
    println!("with events: {with:?}, error {err_with:e}");
    println!("without:     {without:?}, error {err_without:e}");
    // 20 time units, period of a bounce ≈ 2·0.1π + 2·1/|v| ≈ 0.83: about 24 bounces, 4 kinks each.
    assert!(with.n_events > 80, "{} events", with.n_events);
    assert!(
        with.n_rejected * 2 < without.n_rejected,
        "rejections {} vs {}",
        with.n_rejected,
        without.n_rejected
    );
    assert!(with.n_function < without.n_function);
    assert!(err_with < 1e-4, "error with events {err_with:e}");
    assert!(
        10.0 * err_with < err_without,
        "errors {err_with:e} (events) vs {err_without:e}"
    );
}

#[test]
fn step_boundaries_are_never_crossed() {
    assert_steps_onto_the_switch::<Dopri5<1>>();
}

/// Golden step counts; they change only if the tableau, the controller or the initial step change.
/// Produced by this implementation: `cargo test --release --test solver_rk45 golden -- --nocapture`.
#[test]
fn golden_step_counts_van_der_pol() {
    let params = SolverParams {
        rtol: 1e-6,
        atol: 1e-6,
        ..SolverParams::default()
    };
    let mut solver = DormandPrince::new(params, 0.0, V2::new(2.0, 0.0)).unwrap();
    solver
        .advance_to(&VanDerPol, 20.0, &mut NoObserver)
        .unwrap();
    let s = *solver.stats();
    println!(
        "Van der Pol μ = 5, [0, 20], rtol = atol = 1e-6: {s:?}, y(20) = {:?}",
        solver.y().as_slice()
    );
    assert_eq!(s.n_steps, s.n_accepted + s.n_rejected + s.n_events);
    assert_eq!(
        s.n_function,
        6 * s.n_steps + 2,
        "6 new stages per attempt + f(t0) + the HINIT probe"
    );
    assert_eq!(s.n_events, 0);
    assert_eq!((s.n_accepted, s.n_rejected, s.n_function), GOLDEN);
}

/// (accepted, rejected, RHS evaluations).
const GOLDEN: (u64, u64, u64) = (244, 27, 1628);

#[test]
fn snapshot_restore_reproduces_the_trajectory_bit_for_bit() {
    let sys = VanDerPol;
    let params = SolverParams {
        rtol: 1e-7,
        atol: 1e-9,
        ..SolverParams::default()
    };
    let mut a = DormandPrince::new(params, 0.0, V2::new(2.0, 0.0)).unwrap();
    a.advance_to(&sys, 3.3, &mut NoObserver).unwrap();
    let snapshot = serde_json::to_string(&a).unwrap();
    a.advance_to(&sys, 11.0, &mut NoObserver).unwrap();
    let mut b: DormandPrince<2> = serde_json::from_str(&snapshot).unwrap();
    b.advance_to(&sys, 11.0, &mut NoObserver).unwrap();
    assert_eq!(a.y()[0].to_bits(), b.y()[0].to_bits());
    assert_eq!(a.y()[1].to_bits(), b.y()[1].to_bits());
    assert_eq!(a.stats(), b.stats());
}

#[test]
fn errors_carry_their_context() {
    let bad = SolverParams {
        rtol: 0.0,
        ..SolverParams::default()
    };
    match DormandPrince::new(bad, 0.0, V2::new(1.0, 0.0)) {
        Err(SolverError::InvalidParameter { name, .. }) => assert_eq!(name, "rtol"),
        other => panic!("expected InvalidParameter, got {other:?}"),
    }

    let few = SolverParams {
        max_steps: 3,
        ..SolverParams::default()
    };
    let mut s = DormandPrince::new(few, 0.0, V2::new(1.0, 0.0)).unwrap();
    match s.advance_to(&Oscillator { omega: 1.0 }, 100.0, &mut NoObserver) {
        Err(SolverError::StepLimit { n, t }) => {
            assert_eq!(n, 3);
            assert!(t > 0.0 && t < 100.0);
        }
        other => panic!("expected StepLimit, got {other:?}"),
    }
    assert!(matches!(
        s.advance_to(&Oscillator { omega: 1.0 }, -1.0, &mut NoObserver),
        Err(SolverError::EndBeforeStart { .. })
    ));

    // y' = y² from y(0) = 1 blows up at t = 1.
    struct BlowUp;
    impl System<1> for BlowUp {
        fn rhs(&self, _t: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>) {
            dy[0] = y[0] * y[0];
        }
    }
    let mut s =
        DormandPrince::new(SolverParams::default(), 0.0, SVector::<f64, 1>::new(1.0)).unwrap();
    match s.advance_to(&BlowUp, 2.0, &mut NoObserver) {
        Err(SolverError::StepSizeUnderflow { t, .. }) | Err(SolverError::NonFinite { t }) => {
            assert!((t - 1.0).abs() < 1e-3, "stopped at t = {t}")
        }
        other => panic!("expected an underflow or non-finite error near t = 1, got {other:?}"),
    }
}

/// A call that ends a round-off short of a boundary the system counts as passed continues beyond it, also at
/// the reference tolerance late in a run (the cubic-table reference run of case B at Ω = 0.62 underflowed at
/// τ = 400 T_I, where its transient ended 9e-12 cycles short of the kink every mesh sits on).
#[test]
fn a_call_ending_just_short_of_a_boundary_continues_beyond_it() {
    continues_past_a_boundary_it_stopped_short_of::<Dopri5<1>>();
}
