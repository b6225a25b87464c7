//! Tests of the Rosenbrock–W method ROS34PW2 under the common step loop (`src/solver/rosenbrock.rs`): its order
//! with an exact and with a deliberately wrong Jacobian (a W-method keeps it), L-stability on a stiff problem,
//! events and step boundaries, and the analytic Jacobian of the gear model against forward differences.

use geartrain::dynamics::FourPlanetModel;
use geartrain::params::GearTrainParams;
use geartrain::solver::stability::jacobian;
use geartrain::solver::{
    DormandPrince, NoObserver, Ros34Pw2, Rosenbrock, SolverParams, System, rosenbrock,
};
use geartrain::tables::build_tables;
use nalgebra::{SMatrix, SVector};
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

type V2 = SVector<f64, 2>;

#[path = "common/solver_systems.rs"]
mod solver_systems;
use solver_systems::{
    assert_steps_onto_the_switch, continues_past_a_boundary_it_stopped_short_of, dead_zone_run,
};

/// y'' = −ω² y with exact y = cos ωt; `jacobian_scale` multiplies the Jacobian the method is given.
struct Oscillator {
    omega: f64,
    jacobian_scale: f64,
}

impl System<2> for Oscillator {
    fn rhs(&self, _t: f64, y: &V2, dy: &mut V2) {
        dy[0] = y[1];
        dy[1] = -self.omega * self.omega * y[0];
    }
    fn jacobian(&self, _t: f64, _y: &V2, jac: &mut SMatrix<f64, 2, 2>) {
        *jac = SMatrix::<f64, 2, 2>::new(0.0, 1.0, -self.omega * self.omega, 0.0)
            * self.jacobian_scale;
    }
}

/// Error at t = 1 with steps of exactly h (loose tolerances accept every step; h_max holds it).
fn fixed_step_error(system: &Oscillator, h: f64) -> f64 {
    let params = SolverParams {
        rtol: 0.5,
        atol: 1.0,
        h_init: h,
        h_max: Some(h),
        ..SolverParams::default()
    };
    let mut solver = Rosenbrock::new(params, 0.0, V2::new(1.0, 0.0)).unwrap();
    solver.advance_to(system, 1.0, &mut NoObserver).unwrap();
    assert_eq!(solver.stats().n_rejected, 0);
    let w = system.omega;
    (solver.y() - V2::new(w.cos(), -w * w.sin())).norm()
}

fn measured_order(system: &Oscillator) -> f64 {
    let (e1, e2) = (
        fixed_step_error(system, 1.0 / 64.0),
        fixed_step_error(system, 1.0 / 128.0),
    );
    (e1 / e2).log2()
}

/// Order 3 (Rang & Angermann 2005): halving h divides the global error by about 8.
#[test]
fn third_order_with_the_exact_jacobian() {
    let order = measured_order(&Oscillator {
        omega: 3.0,
        jacobian_scale: 1.0,
    });
    assert!((order - 3.0).abs() < 0.25, "measured order {order}");
}

/// A W-method keeps its order with any approximation of the Jacobian: here half of it, and none at all.
#[test]
fn third_order_with_a_wrong_jacobian() {
    for scale in [0.5, 0.0] {
        let order = measured_order(&Oscillator {
            omega: 3.0,
            jacobian_scale: scale,
        });
        assert!(
            (order - 3.0).abs() < 0.3,
            "Jacobian × {scale}: measured order {order}"
        );
    }
}

/// Prothero–Robinson y' = −λ (y − cos t) − sin t, λ = 1e6: exact y = cos t. The explicit method is bound to
/// h < 3.3/λ; the L-stable method follows the smooth solution with steps set by accuracy.
struct ProtheroRobinson;

impl System<1> for ProtheroRobinson {
    fn rhs(&self, t: f64, y: &SVector<f64, 1>, dy: &mut SVector<f64, 1>) {
        dy[0] = -1e6 * (y[0] - t.cos()) - t.sin();
    }
    fn jacobian(&self, _t: f64, _y: &SVector<f64, 1>, jac: &mut SMatrix<f64, 1, 1>) {
        jac[(0, 0)] = -1e6;
    }
}

#[test]
fn stiff_problem_takes_accuracy_bound_steps() {
    let params = SolverParams {
        rtol: 1e-6,
        atol: 1e-9,
        ..SolverParams::default()
    };
    let mut ros = Rosenbrock::new(params.clone(), 0.0, SVector::<f64, 1>::new(1.0)).unwrap();
    ros.advance_to(&ProtheroRobinson, 10.0, &mut NoObserver)
        .unwrap();
    let err = (ros.y()[0] - 10.0_f64.cos()).abs();
    println!("ros34pw2: {:?}, error {err:e}", ros.stats());
    assert!(err < 1e-5, "error {err:e}");
    // 10 time units at the explicit limit would be ≥ 3e6 steps
    assert!(ros.stats().n_accepted < 2_000, "{:?}", ros.stats());
    let mut dp = DormandPrince::new(params, 0.0, SVector::<f64, 1>::new(1.0)).unwrap();
    dp.advance_to(&ProtheroRobinson, 0.01, &mut NoObserver)
        .unwrap();
    assert!(
        dp.stats().n_accepted > 2_000,
        "explicit steps over 0.01: {:?}",
        dp.stats()
    );
}

#[test]
fn events_are_located_and_stepped_onto() {
    let (stats, err) = dead_zone_run::<Ros34Pw2<2>>(true);
    println!("{stats:?}, error {err:e}");
    // about 24 bounces of 4 kinks each
    assert!(stats.n_events > 80, "{stats:?}");
    assert!(err < 1e-4, "error {err:e}");
}

#[test]
fn step_boundaries_are_never_crossed() {
    assert_steps_onto_the_switch::<Ros34Pw2<1>>();
}

/// The transformed coefficients reproduce the method: stiffly accurate (b is the last row of α + Γ) and the
/// order-1 to order-3 conditions of a Rosenbrock method hold for b (HNW II, Table IV.7.1).
#[test]
fn coefficients_satisfy_the_order_conditions() {
    use rosenbrock::{ALPHA, B, B_HAT, GAMMA, GAMMA_LOWER, STAGES};
    let beta = |i: usize, j: usize| ALPHA[i][j] + if i == j { GAMMA } else { GAMMA_LOWER[i][j] };
    for j in 0..STAGES {
        assert!((B[j] - beta(STAGES - 1, j)).abs() < 1e-12, "b_{j}");
    }
    let alpha_i: Vec<f64> = (0..STAGES).map(|i| ALPHA[i].iter().sum()).collect();
    let beta_i: Vec<f64> = (0..STAGES)
        .map(|i| (0..i).map(|j| beta(i, j)).sum())
        .collect();
    let sum = |f: &dyn Fn(usize) -> f64| (0..STAGES).map(f).sum::<f64>();
    assert!((sum(&|i| B[i]) - 1.0).abs() < 1e-12);
    assert!((sum(&|i| B_HAT[i]) - 1.0).abs() < 1e-12);
    assert!((sum(&|i| B[i] * beta_i[i]) - (0.5 - GAMMA)).abs() < 1e-12);
    assert!((sum(&|i| B[i] * alpha_i[i] * alpha_i[i]) - 1.0 / 3.0).abs() < 1e-12);
    let nested = sum(&|i| B[i] * (0..i).map(|j| beta(i, j) * beta_i[j]).sum::<f64>());
    assert!((nested - (1.0 / 6.0 - GAMMA + GAMMA * GAMMA)).abs() < 1e-12);
}

/// The gear model's analytic Jacobian equals forward differences of its right-hand side in every column but
/// the phase's (which it leaves out), at states in contact, in a gap and at several mesh phases.
#[test]
fn gear_jacobian_matches_differences() {
    let params = GearTrainParams::default();
    let tables = build_tables(&valid(&params)).unwrap();
    let mut model = FourPlanetModel::new(&valid(&params), tables).unwrap();
    let mut inputs = *model.inputs();
    inputs.omega = 0.7;
    model.set_inputs(inputs).unwrap();
    let y0 = model.static_solution().unwrap().state;
    let m = FourPlanetModel::COORDS;
    for (k, phase) in [0.013, 0.37, 5.61].into_iter().enumerate() {
        let mut y = y0;
        y[FourPlanetModel::PHASE] = phase;
        // the second state opens the stage-II backlash (u_II inside the gap) and moves every velocity
        if k == 1 {
            y[1] = 0.0;
            for i in 0..m {
                y[m + i] = 0.01 * (i as f64 + 1.0);
            }
        }
        let mut analytic = SMatrix::<f64, 21, 21>::zeros();
        model.jacobian(0.0, &y, &mut analytic);
        let differences = jacobian(&model, 0.0, &y);
        let scale = differences.abs().max();
        for j in 0..FourPlanetModel::PHASE {
            for i in 0..21 {
                let (a, d) = (analytic[(i, j)], differences[(i, j)]);
                assert!(
                    (a - d).abs() <= 1e-5 * scale,
                    "state {k}: J[{i},{j}] = {a:e}, differences {d:e}"
                );
            }
        }
        assert_eq!(analytic.column(FourPlanetModel::PHASE).norm(), 0.0);
    }
}

/// A call that ends a round-off short of a boundary the system counts as passed within 1e-9 continues beyond
/// it (with the derivative before it every Rosenbrock step failed down to underflow), also at the gear train's
/// reference tolerance late in a run.
#[test]
fn a_call_ending_just_short_of_a_boundary_continues_beyond_it() {
    continues_past_a_boundary_it_stopped_short_of::<Ros34Pw2<1>>();
}
