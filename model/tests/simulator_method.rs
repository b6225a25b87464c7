//! The driver's method is a value: a change keeps the state, the time and the counters, the run goes on with the
//! new scheme, a saved state carries its method, and auto chooses from the current mesh speed with a hysteresis
//! band (`dynamics::method_choice`).

use geartrain::dynamics::{PortInputs, PortSimulator, SimulatedModel, Simulator};
use geartrain::params::{Coupling, GearTrainParams, Ports};
use geartrain::solver::{Method, SolverParams};
use geartrain::tables::build_tables;

#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

/// Ω_I where the steps sit at the explicit stability limit (MODEL.md §11: the classical Runge–Kutta method's
/// region).
const STABILITY_BOUND_OMEGA: f64 = 0.05;

#[test]
fn a_method_change_keeps_the_state_and_goes_on_with_the_new_scheme() {
    let params = valid(&GearTrainParams::default());
    let mut dopri =
        Simulator::<21>::new(&params, STABILITY_BOUND_OMEGA, SolverParams::default()).unwrap();
    dopri.advance_to(20.0).unwrap();
    let mut rk43 = dopri.clone();
    rk43.set_method(Method::Rk43);
    assert_eq!(rk43.method(), Method::Rk43);
    assert_eq!(rk43.tau(), dopri.tau());
    assert_eq!(rk43.state(), dopri.state());
    assert_eq!(rk43.stats(), dopri.stats());
    let before = dopri.stats().n_function;
    dopri.advance_to(60.0).unwrap();
    rk43.advance_to(60.0).unwrap();
    let (calls_dopri, calls_rk43) = (
        dopri.stats().n_function - before,
        rk43.stats().n_function - before,
    );
    println!(
        "τ 20 → 60 at Ω_I = {STABILITY_BOUND_OMEGA}: {calls_dopri} RHS calls with Dormand–Prince, {calls_rk43} with rk43"
    );
    assert!(calls_rk43 < calls_dopri, "{calls_rk43} vs {calls_dopri}");
    // both at rtol 1e-6: the displacements agree to well within the tolerance's scale of |u| ≈ 1
    let largest = (0..10)
        .map(|i| (rk43.state()[i] - dopri.state()[i]).abs())
        .fold(0.0, f64::max);
    assert!(largest > 0.0, "another scheme, other round-off");
    assert!(largest < 1e-4, "largest |Δu| = {largest:e}");
}

#[test]
fn auto_runs_rk43_at_low_speed_and_dormand_prince_above() {
    let params = valid(&GearTrainParams::default());
    for (omega, running) in [(0.01, Method::Rk43), (0.62, Method::DormandPrince)] {
        let mut sim = Simulator::<21>::new(&params, omega, SolverParams::default()).unwrap();
        sim.set_method(Method::Auto);
        assert_eq!(
            (sim.method(), sim.running_method()),
            (Method::Auto, running)
        );
    }
}

/// States after τ 0 → 10 → 20 → … at each (Ω_I, method to set first or `None`) of `legs` in turn.
fn run_legs(sim: &mut Simulator<21>, legs: &[(f64, Option<Method>)]) -> Vec<u64> {
    let mut bits = Vec::new();
    for (k, &(omega, method)) in legs.iter().enumerate() {
        if let Some(method) = method {
            sim.set_method(method);
        }
        sim.set_omega(omega).unwrap();
        sim.advance_to(10.0 * (k + 1) as f64).unwrap();
        bits.extend(sim.state().iter().map(|v| v.to_bits()));
    }
    bits
}

#[test]
fn auto_is_the_hand_chosen_sequence_with_its_hysteresis_band() {
    let params = valid(&GearTrainParams::default());
    let start = |method| {
        let mut sim = Simulator::<21>::new(&params, 0.01, SolverParams::default()).unwrap();
        sim.set_method(method);
        sim
    };
    // 0.045 lies inside the band [0.04, 0.05]: the method running on arrival stays
    let mut auto = start(Method::Auto);
    let auto_bits = run_legs(
        &mut auto,
        &[(0.01, None), (0.045, None), (0.3, None), (0.045, None)],
    );
    assert_eq!(auto.running_method(), Method::DormandPrince);
    let by_hand = run_legs(
        &mut start(Method::Rk43),
        &[
            (0.01, None),
            (0.045, None),
            (0.3, Some(Method::DormandPrince)),
            (0.045, None),
        ],
    );
    assert_eq!(auto_bits, by_hand);
    let switched_early = run_legs(
        &mut start(Method::Rk43),
        &[
            (0.01, None),
            (0.045, Some(Method::DormandPrince)),
            (0.3, None),
            (0.045, None),
        ],
    );
    assert_ne!(auto_bits, switched_early);
}

#[test]
fn a_saved_state_carries_its_method_and_continues_bit_for_bit() {
    let params = valid(&GearTrainParams::default());
    let mut a =
        Simulator::<21>::new(&params, STABILITY_BOUND_OMEGA, SolverParams::default()).unwrap();
    a.set_method(Method::Rk43);
    a.advance_to(10.0).unwrap();
    let json = serde_json::to_string(&a.snapshot()).unwrap();
    assert!(json.contains("\"rk43\""), "{}", &json[..80]);
    a.advance_to(30.0).unwrap();
    let mut b = Simulator::<21>::new(&params, 0.3, SolverParams::default()).unwrap();
    b.restore(&serde_json::from_str(&json).unwrap()).unwrap();
    assert_eq!(b.method(), Method::Rk43);
    b.advance_to(30.0).unwrap();
    for i in 0..21 {
        assert_eq!(
            a.state()[i].to_bits(),
            b.state()[i].to_bits(),
            "component {i}"
        );
    }
    assert_eq!(a.stats(), b.stats());
}

#[test]
fn the_ports_simulator_changes_its_method_too() {
    let params = valid(&GearTrainParams::default());
    let tables = build_tables(&params).unwrap();
    let ports = Ports {
        coupling: Coupling::SpeedTorque,
        ..Ports::default()
    };
    let inputs = PortInputs {
        input_speed: 20.0,
        input_torque: 0.0,
        output_torque: 0.0,
    };
    let mut sim = PortSimulator::new(
        &params,
        tables,
        ports,
        inputs,
        20.0,
        SolverParams::default(),
    )
    .unwrap();
    sim.advance_to(5.0).unwrap();
    let (tau, state) = (sim.tau(), *sim.state());
    sim.set_method(Method::Rk43);
    assert_eq!(
        (sim.method(), sim.tau(), *sim.state()),
        (Method::Rk43, tau, state)
    );
    sim.advance_to(15.0).unwrap();
    let json = serde_json::to_string(&sim.snapshot()).unwrap();
    assert!(json.contains("\"rk43\""));
    // auto reads the integrated Ω_I = z_I1 w_in / ω_e: 29 · 20 / 3668 ≈ 0.16 at 20 rad/s, Dormand–Prince
    sim.set_method(Method::Auto);
    assert_eq!(sim.running_method(), Method::DormandPrince);
    let expected = 29.0 * 20.0 / sim.model().train().constants().omega_e;
    let omega = sim.model().mesh_speed(sim.state());
    assert!(
        (omega - expected).abs() < 1e-2 * expected,
        "{omega} vs {expected}"
    );
}
