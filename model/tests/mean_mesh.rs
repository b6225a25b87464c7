//! The `mean_mesh` fidelity of the coupled modes (MODEL.md §14.9): the mean efficiency and speed ratio of the
//! mesh-resolved model kept, the state mapped continuously across a switch, and far fewer integrator steps.

use std::ops::ControlFlow;
use std::sync::Arc;

use geartrain::dynamics::mean_mesh::map_state;
use geartrain::dynamics::{PortInputs, PortSimulator};
use geartrain::params::{CarrierFriction, Coupling, Fidelity, GearTrainParams, Ports};
use geartrain::solver::{DenseStep, Method, SolverParams};
use geartrain::tables::build_tables;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

/// The motor speed of the paper's rig: 40 Hz [rad/s] (MODEL.md §2.2).
const SPEED: f64 = 80.0 * std::f64::consts::PI;

/// The paper's case with the carrier friction of the FMU's coupled modes (`consistent`, MODEL.md §14.2).
/// `te`: the transmission error of the paper's case (2 μm), else none.
fn simulator(fidelity: Fidelity, te: bool) -> PortSimulator {
    let mut params = GearTrainParams::default();
    params.options.carrier_friction = CarrierFriction::Consistent;
    if !te {
        params.operating.te_amplitude = [0.0; 4];
    }
    let tables = build_tables(&valid(&params)).expect("tables");
    let ports = Ports {
        coupling: Coupling::SpeedTorque,
        fidelity,
        ..Ports::default()
    };
    let inputs = PortInputs {
        input_speed: SPEED,
        input_torque: params.operating.input_torque,
        output_torque: params.operating.output_torque,
    };
    let mut sim = PortSimulator::new(
        &valid(&params),
        Arc::clone(&tables),
        ports,
        inputs,
        SPEED,
        SolverParams::default(),
    )
    .expect("model");
    if fidelity == Fidelity::MeanMesh {
        sim.set_method(Method::Rosenbrock);
    }
    sim
}

/// η = W_out / (W_in − ΔE) over [t0, t1] s (MODEL.md §14.6), the powers integrated by the midpoint of every
/// accepted step's interpolant at 8 points.
fn efficiency_over(sim: &mut PortSimulator, t0: f64, t1: f64) -> f64 {
    let we = sim.model().train().constants().omega_e;
    sim.advance_to(we * t0).expect("run-in");
    let e0 = sim.model().stored_energy(sim.state());
    let model = sim.model().clone();
    let mut w = [0.0; 2];
    let mut observer = |step: &DenseStep<26>, _: &nalgebra::SVector<f64, 26>| {
        for k in 0..8 {
            let tau = step.t0 + step.h * (k as f64 + 0.5) / 8.0;
            let y = step.eval(tau);
            let (p_in, p_out) = model.port_power(tau, &y);
            w[0] += step.h / 8.0 / we * p_in;
            w[1] += step.h / 8.0 / we * p_out;
        }
        ControlFlow::Continue(())
    };
    sim.advance_with(we * t1, &mut observer)
        .expect("integration");
    let e1 = sim.model().stored_energy(sim.state());
    w[1] / (w[0] - (e1 - e0))
}

/// At the rig's operating point (speed_torque, 40 Hz, 265 N m, friction, damping and flash stiffness on) the
/// mean-mesh model has the efficiency of the mesh model without transmission error within 2e-3 (what the
/// correlation of the force ripple with the friction ripple adds there; measured 8e-4) and its speed ratio within
/// 2e-4, in at most a twentieth of the integrator steps. The transmission error (2 μm, off in mean_mesh) raises the
/// mesh model's efficiency by about 3e-3: the prescribed displacement does work on the train (MODEL.md §14.9).
#[test]
fn mean_mesh_keeps_efficiency_and_speed_ratio() {
    let mut figures = Vec::new();
    for (fidelity, te) in [
        (Fidelity::Mesh, false),
        (Fidelity::MeanMesh, false),
        (Fidelity::Mesh, true),
    ] {
        let mut sim = simulator(fidelity, te);
        let start = sim.model().flanges(sim.tau(), sim.state());
        let eta = efficiency_over(&mut sim, 0.25, 0.75);
        let end = sim.model().flanges(sim.tau(), sim.state());
        let ratio = (end.input_angle - start.input_angle) / (end.output_angle - start.output_angle);
        let steps = sim.stats().n_accepted + sim.stats().n_rejected;
        eprintln!(
            "{fidelity:?} (transmission error {}): efficiency {eta:.6}, speed ratio {ratio:.7}, {steps} integrator \
             steps",
            if te { "on" } else { "off" }
        );
        figures.push((eta, ratio, steps));
    }
    let (mesh, mean, with_te) = (figures[0], figures[1], figures[2]);
    assert!(
        with_te.0 > mesh.0,
        "the transmission error's work: {} vs {}",
        with_te.0,
        mesh.0
    );
    assert!(
        (mean.0 - mesh.0).abs() < 2e-3,
        "efficiency {} vs {}",
        mean.0,
        mesh.0
    );
    assert!(
        (mean.1 / mesh.1 - 1.0).abs() < 2e-4,
        "ratio {} vs {}",
        mean.1,
        mesh.1
    );
    assert!(20 * mean.2 <= mesh.2, "steps {} vs {}", mean.2, mesh.2);
}

/// A switch mesh → mean → mesh leaves every flange angle, speed and the body speeds continuous (the transmission
/// error moves between u and the body motion, map_state); the round trip gives the state back.
#[test]
fn switch_maps_the_state_continuously() {
    let mut mesh = simulator(Fidelity::Mesh, true);
    let we = mesh.model().train().constants().omega_e;
    mesh.advance_to(we * 0.0123).expect("run");
    let mean = simulator(Fidelity::MeanMesh, true);
    let y = *mesh.state();
    let tau = mesh.tau();
    let y_mean = map_state(mesh.model(), tau, &y, Fidelity::MeanMesh);
    let (a, b) = (
        mesh.model().flanges(tau, &y),
        mean.model().flanges(tau, &y_mean),
    );
    for (name, x, z) in [
        ("input_angle", a.input_angle, b.input_angle),
        ("input_speed", a.input_speed, b.input_speed),
        ("output_angle", a.output_angle, b.output_angle),
        ("output_speed", a.output_speed, b.output_speed),
    ] {
        assert!(
            (x - z).abs() <= 1e-12 * x.abs().max(1.0),
            "{name}: {x} vs {z}"
        );
    }
    // The output shaft torque holds the carrier speed, which follows the TE-corrected relative velocities.
    assert!(
        (a.output_torque - b.output_torque).abs() < 1e-9 * a.output_torque.abs(),
        "{a:?} {b:?}"
    );
    assert_ne!(
        y, y_mean,
        "the transmission error is on by default, so u must move"
    );
    let back = map_state(mean.model(), tau, &y_mean, Fidelity::Mesh);
    for i in 0..26 {
        assert!(
            (back[i] - y[i]).abs() <= 1e-12 * y[i].abs().max(1e-9),
            "entry {i}: {} vs {}",
            back[i],
            y[i]
        );
    }
}
