//! Tests of the classical Runge–Kutta method with its FSAL error estimate under the common step loop
//! (`src/solver/rk43.rs`): the order conditions of both weight vectors, the measured orders of the solution, the
//! estimate and the interpolant, its stability polynomial and limit, events and step boundaries, a golden
//! problem, and fewer evaluations than Dormand–Prince 5(4) where both sit at their stability limits.

use std::f64::consts::PI;
use std::ops::ControlFlow;

use geartrain::solver::stability::{
    rk43_stability_coefficients, rk43_step_limit, stability_coefficients, step_limit,
};
use geartrain::solver::{
    DenseStep, DormandPrince, NoObserver, Rk43, RungeKutta43, SolverParams, System, rk43,
};
use nalgebra::{Complex, SVector};

type V2 = SVector<f64, 2>;

#[path = "common/solver_systems.rs"]
mod solver_systems;
use solver_systems::{
    Harmonic, assert_events_pay, assert_steps_onto_the_switch, assert_van_der_pol_golden,
    continues_past_a_boundary_it_stopped_short_of, uniform_steps,
};

/// y'' = −y + y³/10 (a softening spring: nonlinear, so a measured order checks more than the linear
/// conditions), from (1, 0).
struct Softening;

impl System<2> for Softening {
    fn rhs(&self, _t: f64, y: &V2, dy: &mut V2) {
        dy[0] = y[1];
        dy[1] = -y[0] + 0.1 * y[0] * y[0] * y[0];
    }
}

/// The state at t = 4 by a run 32 times finer than the finest step tested.
fn reference_end() -> V2 {
    uniform_steps::<2, Rk43<2>, _>(&Softening, V2::new(1.0, 0.0), 4.0 / 2560.0, 2560).0
}

/// Σ w_i φ_i over the five stages.
fn weighted(w: &[f64], phi: impl Fn(usize) -> f64) -> f64 {
    (0..rk43::STAGES).map(|i| w[i] * phi(i)).sum()
}

/// Rows of A sum to the nodes; b satisfies the eight conditions of order 4, b̂ the four of order 3 and not
/// Σb̂(Ac²) = 1/12 (Hairer, Nørsett, Wanner I, §II.2): the estimate b − b̂ is of order 3 exactly.
#[test]
fn rk43_order_conditions() {
    use rk43::{A, B, B_HAT, C, STAGES};
    let a = |i: usize, j: usize| if j < i { A[i][j] } else { 0.0 };
    for i in 0..STAGES {
        let row: f64 = (0..i).map(|j| a(i, j)).sum();
        assert!((row - C[i]).abs() < 1e-15, "row {i}: {row} vs c = {}", C[i]);
    }
    let ac = |i: usize| (0..STAGES).map(|j| a(i, j) * C[j]).sum::<f64>();
    let ac2 = |i: usize| (0..STAGES).map(|j| a(i, j) * C[j] * C[j]).sum::<f64>();
    let aac = |i: usize| (0..STAGES).map(|j| a(i, j) * ac(j)).sum::<f64>();
    let order3 = |w: &[f64]| {
        [
            (weighted(w, |_| 1.0), 1.0),
            (weighted(w, |i| C[i]), 0.5),
            (weighted(w, |i| C[i] * C[i]), 1.0 / 3.0),
            (weighted(w, ac), 1.0 / 6.0),
        ]
    };
    let order4_only = |w: &[f64]| {
        [
            (weighted(w, |i| C[i].powi(3)), 0.25),
            (weighted(w, |i| C[i] * ac(i)), 0.125),
            (weighted(w, ac2), 1.0 / 12.0),
            (weighted(w, aac), 1.0 / 24.0),
        ]
    };
    for (k, (got, want)) in order3(&B).into_iter().chain(order4_only(&B)).enumerate() {
        assert!(
            (got - want).abs() < 1e-15,
            "b, condition {k}: {got} vs {want}"
        );
    }
    for (k, (got, want)) in order3(&B_HAT).into_iter().enumerate() {
        assert!(
            (got - want).abs() < 1e-15,
            "b̂, condition {k}: {got} vs {want}"
        );
    }
    let (got, want) = order4_only(&B_HAT)[2];
    assert!((got - want).abs() > 1e-3, "b̂ must not be of order 4: {got}");
}

/// The global error at t = 4 for h = 4/40 and 4/80: halving h divides it by about 2^4; the interpolant at
/// θ = 0.3, 0.7 (cubic Hermite, local error O(h^4)) converges with order ≥ 3.
#[test]
fn measured_orders_of_solution_and_interpolant() {
    let exact_end = reference_end();
    let fine = uniform_steps::<2, Rk43<2>, _>(&Softening, V2::new(1.0, 0.0), 4.0 / 2560.0, 2560).1;
    let reference = |t: f64| {
        let i = fine.partition_point(|s| s.t1() < t).min(fine.len() - 1);
        fine[i].eval(t)
    };
    let errors = |n: usize| {
        let (y, steps) =
            uniform_steps::<2, Rk43<2>, _>(&Softening, V2::new(1.0, 0.0), 4.0 / n as f64, n);
        let mut dense: f64 = 0.0;
        for s in &steps {
            for theta in [0.3, 0.7] {
                let t = s.t0 + theta * s.h;
                dense = dense.max((s.eval(t) - reference(t)).norm());
            }
        }
        ((y - exact_end).norm(), dense)
    };
    let ((e1, d1), (e2, d2)) = (errors(40), errors(80));
    let (order, dense_order) = ((e1 / e2).log2(), (d1 / d2).log2());
    println!(
        "end errors {e1:e} -> {e2:e}: order {order:.3}; dense {d1:e} -> {d2:e}: order {dense_order:.3}"
    );
    assert!((order - 4.0).abs() < 0.3, "measured order {order}");
    assert!(dense_order > 3.0, "dense-output order {dense_order}");
}

/// The polynomial from the tableau is the Taylor polynomial of e^z of degree 4 (the fifth weight is zero); its
/// limit on the negative real axis is 2.7853 and it approaches 2√2 on the imaginary axis (the classical values,
/// Hairer–Wanner II, §IV.2), and along the ray of the train's planet modes (arg λ = 95.7°, MODEL.md §11) it
/// reaches farther than Dormand–Prince: 2.95 against 2.68.
#[test]
fn stability_polynomial_and_limits() {
    let coeffs = rk43_stability_coefficients();
    let taylor = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0, 0.0];
    assert_eq!(coeffs.len(), taylor.len());
    for (k, (c, t)) in coeffs.iter().zip(taylor).enumerate() {
        assert!((c - t).abs() < 1e-15, "coefficient {k}: {c}");
    }
    let real = rk43_step_limit(Complex::new(-1.0, 0.0)).unwrap();
    assert!(
        (real - 2.785_293_563).abs() < 1e-6,
        "real-axis limit {real}"
    );
    let near_imaginary = rk43_step_limit(Complex::new(-1e-6, 1.0)).unwrap();
    assert!(
        (near_imaginary - 8f64.sqrt()).abs() < 1e-3,
        "imaginary-axis limit {near_imaginary}"
    );
    let planet = Complex::from_polar(1.0, 95.7f64.to_radians());
    let (rk, dp) = (
        rk43_step_limit(planet).unwrap(),
        step_limit(planet).unwrap(),
    );
    println!("planet ray: RK4 {rk}, Dormand-Prince {dp}");
    assert!(
        (rk - 2.95).abs() < 0.01 && (dp - 2.68).abs() < 0.01,
        "{rk}, {dp}"
    );
    assert_eq!(
        stability_coefficients().len(),
        8,
        "Dormand-Prince: 7 stages"
    );
}

/// The dead-zone oscillator's four kinks per bounce are located and stepped onto: the trajectory follows the
/// exact piecewise solution, with fewer rejections and a far smaller error than without event location.
#[test]
fn events_are_located_and_stepped_onto() {
    assert_events_pay::<Rk43<2>>(1e-5);
}

#[test]
fn step_boundaries_are_never_crossed() {
    assert_steps_onto_the_switch::<Rk43<1>>();
}

/// Golden step counts at rtol = atol = 1e-6 (produced by this implementation: `cargo test --release --test
/// solver_rk43 golden -- --nocapture`), and y(20) against Dormand–Prince 5(4) at rtol = atol = 1e-12.
#[test]
fn golden_step_counts_van_der_pol() {
    assert_van_der_pol_golden::<Rk43<2>>(4, GOLDEN);
}

/// (accepted, rejected, RHS evaluations).
const GOLDEN: (u64, u64, u64) = (543, 4, 2190);

/// A lightly damped stiff oscillator (λ = −5 ± 57i, the train's planet modes) driven slowly: both methods sit
/// at their stability limits (capped at 0.95 of them), where the classical method needs about 0.6 of
/// Dormand–Prince's evaluations, and its error against a tight reference stays a hundred times below the
/// absolute tolerance (Dormand–Prince's, at the shorter step and higher order, is smaller still).
struct SlowlyDrivenStiffMode;

impl System<2> for SlowlyDrivenStiffMode {
    fn rhs(&self, t: f64, y: &V2, dy: &mut V2) {
        let (sigma, omega) = (5.0, 57.0);
        dy[0] = y[1];
        dy[1] = -(sigma * sigma + omega * omega) * y[0] - 2.0 * sigma * y[1] + (0.05 * t).sin();
    }
}

#[test]
fn fewer_evaluations_than_dormand_prince_at_the_stability_limit() {
    let lambda = Complex::new(-5.0, 57.0);
    let t_end = 200.0;
    let loose = |h_max: f64| SolverParams {
        rtol: 1e-4,
        atol: 1e-6,
        h_max: Some(0.95 * h_max),
        ..SolverParams::default()
    };
    let y0 = V2::zeros();
    let mut rk = RungeKutta43::new(loose(rk43_step_limit(lambda).unwrap()), 0.0, y0).unwrap();
    rk.advance_to(&SlowlyDrivenStiffMode, t_end, &mut NoObserver)
        .unwrap();
    let mut dp = DormandPrince::new(loose(step_limit(lambda).unwrap()), 0.0, y0).unwrap();
    dp.advance_to(&SlowlyDrivenStiffMode, t_end, &mut NoObserver)
        .unwrap();
    let tight = SolverParams {
        rtol: 1e-11,
        atol: 1e-13,
        ..SolverParams::default()
    };
    let mut reference = DormandPrince::new(tight, 0.0, y0).unwrap();
    reference
        .advance_to(&SlowlyDrivenStiffMode, t_end, &mut NoObserver)
        .unwrap();
    let (e_rk, e_dp) = (
        (rk.y() - reference.y()).norm(),
        (dp.y() - reference.y()).norm(),
    );
    let (n_rk, n_dp) = (rk.stats().n_function, dp.stats().n_function);
    println!("RK4(3) {n_rk} evaluations, error {e_rk:e}; DOPRI5 {n_dp}, error {e_dp:e}");
    assert!(e_rk < 1e-8 && e_dp < 1e-8, "errors {e_rk:e} vs {e_dp:e}");
    assert!(
        (n_rk as f64) < 0.7 * n_dp as f64,
        "evaluations {n_rk} vs {n_dp}"
    );
}

/// A call that ends a round-off short of a boundary the system counts as passed continues beyond it.
#[test]
fn a_call_ending_just_short_of_a_boundary_continues_beyond_it() {
    continues_past_a_boundary_it_stopped_short_of::<Rk43<1>>();
}

/// One period of the harmonic oscillator at a tight tolerance: the adaptive run and its interpolant stay within a
/// small multiple of the tolerance of cos t.
#[test]
fn adaptive_run_follows_the_exact_solution() {
    let params = SolverParams {
        rtol: 1e-9,
        atol: 1e-12,
        ..SolverParams::default()
    };
    let mut solver = RungeKutta43::new(params, 0.0, V2::new(1.0, 0.0)).unwrap();
    let mut worst: f64 = 0.0;
    let mut check = |s: &DenseStep<2>, _: &V2| {
        for k in 1..10 {
            let t = s.t0 + s.h * k as f64 / 10.0;
            worst = worst.max((s.eval(t) - V2::new(t.cos(), -t.sin())).norm());
        }
        ControlFlow::Continue(())
    };
    solver.advance_to(&Harmonic, 2.0 * PI, &mut check).unwrap();
    println!("adaptive dense-output error {worst:e}");
    assert!(worst < 1e-7, "adaptive dense-output error {worst:e}");
}
