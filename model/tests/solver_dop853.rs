//! Tests of DOP853 (Dormand–Prince 8(5,3)) under the common step loop (`src/solver/dop853.rs`): the quadrature
//! conditions of its weights and estimators, the measured order 8 on a nonlinear problem, the order of its
//! continuous extension, events and step boundaries, a golden problem, and fewer evaluations than
//! Dormand–Prince 5(4) at a tight tolerance.

use std::f64::consts::PI;
use std::ops::ControlFlow;

use geartrain::solver::{
    DenseStep, Dop853, Dop853Integrator, DormandPrince, NoObserver, SolverParams, System,
    dop853_tableau,
};
use nalgebra::SVector;

type V2 = SVector<f64, 2>;
type V4 = SVector<f64, 4>;

#[path = "common/solver_systems.rs"]
mod solver_systems;
use solver_systems::{
    Harmonic, assert_events_pay, assert_steps_onto_the_switch, assert_van_der_pol_golden,
    continues_past_a_boundary_it_stopped_short_of, uniform_steps,
};

/// The Kepler problem (μ = 1) from perihelion with eccentricity e: period 2π, so y(2π) = y(0). Nonlinear, so a
/// measured order checks every order condition, not only those of linear problems.
struct Kepler;

impl System<4> for Kepler {
    fn rhs(&self, _t: f64, y: &V4, dy: &mut V4) {
        let r3 = (y[0] * y[0] + y[1] * y[1]).powf(1.5);
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = -y[0] / r3;
        dy[3] = -y[1] / r3;
    }
}

/// Perihelion of the orbit with semi-major axis 1 and eccentricity `e`.
fn kepler_start(e: f64) -> V4 {
    V4::new(1.0 - e, 0.0, 0.0, ((1.0 + e) / (1.0 - e)).sqrt())
}

/// Σ w_i c_i^(k−1) over the 13 stages of a step.
fn moment(w: &[f64], k: i32) -> f64 {
    w.iter()
        .zip(dop853_tableau::C)
        .map(|(w, c)| w * c.powi(k - 1))
        .sum()
}

/// Rows of A sum to the nodes (every stage, the dense-output ones too); b integrates c^(k−1) exactly for
/// k ≤ 8 and not for k = 9; the 5th- and 3rd-order estimators b − b̂ vanish on c^(k−1) up to their orders and
/// not beyond (else the estimate would be void). Hairer, Nørsett, Wanner I, §II.10 and `dop853.f`.
#[test]
fn quadrature_conditions_of_weights_and_estimators() {
    use dop853_tableau::{A, B, C, E3, E5, EXTENDED};
    for i in 0..EXTENDED {
        let row: f64 = A[i][..i].iter().sum();
        assert!((row - C[i]).abs() < 1e-14, "row {i}: {row} vs c = {}", C[i]);
    }
    for k in 1..=8 {
        let m = moment(&B, k);
        assert!((m - 1.0 / k as f64).abs() < 1e-15, "b, k = {k}: {m}");
    }
    assert!(
        (moment(&B, 9) - 1.0 / 9.0).abs() > 1e-6,
        "b is not of order 9"
    );
    for k in 1..=5 {
        assert!(moment(&E5, k).abs() < 1e-15, "E5, k = {k}");
    }
    assert!(
        moment(&E5, 6).abs() > 1e-4,
        "the 5th-order estimator is of order 5 exactly"
    );
    for k in 1..=3 {
        assert!(moment(&E3, k).abs() < 1e-15, "E3, k = {k}");
    }
    assert!(
        moment(&E3, 4).abs() > 1e-3,
        "the 3rd-order estimator is of order 3 exactly"
    );
}

/// The global error at one Kepler period (e = 0.3) for n = 80 and 160 uniform steps: halving h divides it by
/// about 2^8. (Coarser steps are not yet asymptotic, finer ones reach round-off: 4e-15 at n = 240.)
#[test]
fn measured_convergence_order_is_eight() {
    let y0 = kepler_start(0.3);
    let errors: Vec<f64> = [80usize, 160]
        .iter()
        .map(|&n| {
            let (y, _) = uniform_steps::<4, Dop853<4>, _>(&Kepler, y0, 2.0 * PI / n as f64, n);
            (y - y0).norm()
        })
        .collect();
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!("errors {:e} -> {:e}: order {order:.3}", w[0], w[1]);
        assert!((order - 8.0).abs() < 0.5, "measured order {order}");
    }
}

/// The continuous extension at θ = 0.3 and 0.7 of every step against a reference interpolant of a run 64 times
/// finer: an extension of order 7 (local error O(h^8)) converges with order ≥ 7; and the adaptive interpolant
/// stays within a small multiple of the tolerance.
#[test]
fn dense_output_is_of_order_seven() {
    let y0 = kepler_start(0.3);
    let fine_n = 120 * 64;
    let (_, fine) = uniform_steps::<4, Dop853<4>, _>(&Kepler, y0, 2.0 * PI / fine_n as f64, fine_n);
    let reference = |t: f64| {
        let i = fine.partition_point(|s| s.t1() < t).min(fine.len() - 1);
        fine[i].eval(t)
    };
    let max_dense_error = |n: usize| {
        let (_, steps) = uniform_steps::<4, Dop853<4>, _>(&Kepler, y0, 2.0 * PI / n as f64, n);
        let mut worst: f64 = 0.0;
        for s in &steps {
            for theta in [0.3, 0.7] {
                let t = s.t0 + theta * s.h;
                worst = worst.max((s.eval(t) - reference(t)).norm());
            }
        }
        worst
    };
    let (e1, e2) = (max_dense_error(60), max_dense_error(120));
    let order = (e1 / e2).log2();
    println!("dense-output errors {e1:e} -> {e2:e}: order {order:.3}");
    assert!(order > 6.7, "dense-output order {order}");
    assert!(e2 < 1e-8, "dense-output error {e2:e} at h = 2π/120");

    let params = SolverParams {
        rtol: 1e-9,
        atol: 1e-12,
        ..SolverParams::default()
    };
    let mut solver = Dop853Integrator::new(params, 0.0, V2::new(1.0, 0.0)).unwrap();
    let mut worst: f64 = 0.0;
    let mut check = |s: &DenseStep<2>, _: &V2| {
        for k in 1..10 {
            let t = s.t0 + s.h * k as f64 / 10.0;
            worst = worst.max((s.eval(t) - V2::new(t.cos(), -t.sin())).norm());
        }
        ControlFlow::Continue(())
    };
    solver.advance_to(&Harmonic, 20.0, &mut check).unwrap();
    assert!(worst < 1e-7, "adaptive dense-output error {worst:e}");
}

/// The dead-zone oscillator's four kinks per bounce are located and stepped onto: the trajectory follows the
/// exact piecewise solution, with fewer rejections and a far smaller error than without event location.
#[test]
fn events_are_located_and_stepped_onto() {
    assert_events_pay::<Dop853<2>>(1e-4);
}

#[test]
fn step_boundaries_are_never_crossed() {
    assert_steps_onto_the_switch::<Dop853<1>>();
}

/// Golden step counts at rtol = atol = 1e-6 (produced by this implementation: `cargo test --release --test
/// solver_dop853 golden -- --nocapture`), and y(20) against Dormand–Prince 5(4) at rtol = atol = 1e-12.
#[test]
fn golden_step_counts_van_der_pol() {
    assert_van_der_pol_golden::<Dop853<2>>(12, GOLDEN);
}

/// (accepted, rejected, RHS evaluations).
const GOLDEN: (u64, u64, u64) = (115, 20, 1622);

/// At rtol 1e-10 over ten Kepler periods (e = 0.5) DOP853 comes within a factor 2 of the error of
/// Dormand–Prince 5(4) with fewer than half its evaluations: what it is for.
#[test]
fn fewer_evaluations_than_dormand_prince_at_a_tight_tolerance() {
    let y0 = kepler_start(0.5);
    let params = SolverParams {
        rtol: 1e-10,
        atol: 1e-12,
        ..SolverParams::default()
    };
    let t_end = 20.0 * PI;
    let mut high = Dop853Integrator::new(params.clone(), 0.0, y0).unwrap();
    high.advance_to(&Kepler, t_end, &mut NoObserver).unwrap();
    let mut low = DormandPrince::new(params, 0.0, y0).unwrap();
    low.advance_to(&Kepler, t_end, &mut NoObserver).unwrap();
    let (e_high, e_low) = ((high.y() - y0).norm(), (low.y() - y0).norm());
    let (n_high, n_low) = (high.stats().n_function, low.stats().n_function);
    println!("DOP853 {n_high} evaluations, error {e_high:e}; DOPRI5 {n_low}, error {e_low:e}");
    assert!(e_high < 2.0 * e_low, "errors {e_high:e} vs {e_low:e}");
    assert!(2 * n_high < n_low, "evaluations {n_high} vs {n_low}");
}

/// A call that ends a round-off short of a boundary the system counts as passed continues beyond it, also at
/// the reference tolerance late in a run (the cubic-table reference run of case B at Ω = 0.62 underflowed at
/// τ = 400 T_I, where its transient ended 9e-12 cycles short of the kink every mesh sits on).
#[test]
fn a_call_ending_just_short_of_a_boundary_continues_beyond_it() {
    continues_past_a_boundary_it_stopped_short_of::<Dop853<1>>();
}
