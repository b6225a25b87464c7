//! The `rigid_mesh` fidelity of the coupled modes (MODEL.md §14.9): the train a rigid chain at the kinematic
//! ratios, its energy balance closed, the losses of `mean_mesh` kept, the state mapped continuously to and from
//! the other fidelities, and the codes of the FMU's `fidelity` in one table.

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
/// The load of the paper's rig [N m] (Table 2).
const LOAD: f64 = 265.0;

/// The paper's case with the FMU's carrier friction (`consistent`) in `coupling` at `fidelity`, rtol `rtol`.
fn simulator(fidelity: Fidelity, coupling: Coupling, rtol: f64) -> PortSimulator {
    let mut params = GearTrainParams::default();
    params.options.carrier_friction = CarrierFriction::Consistent;
    let tables = build_tables(&valid(&params)).expect("tables");
    let ports = Ports {
        coupling,
        fidelity,
        ..Ports::default()
    };
    let inputs = PortInputs {
        input_speed: SPEED,
        input_torque: LOAD / 39.409,
        output_torque: LOAD,
    };
    let solver = SolverParams {
        rtol,
        ..SolverParams::default()
    };
    let mut sim = PortSimulator::new(
        &valid(&params),
        Arc::clone(&tables),
        ports,
        inputs,
        SPEED,
        solver,
    )
    .expect("model");
    if fidelity != Fidelity::Mesh {
        sim.set_method(Method::Rosenbrock);
    }
    sim
}

/// [W_in, W_out, W_loss] [J] of `sim` advanced to `t1` [s]: three-point Gauss–Legendre on every accepted step's
/// interpolant, as the FMU's step averages (MODEL.md §14.10).
fn works_to(sim: &mut PortSimulator, t1: f64) -> [f64; 3] {
    let we = sim.model().train().constants().omega_e;
    let model = sim.model().clone();
    let nodes = [
        (0.5 - 0.15f64.sqrt(), 5.0 / 18.0),
        (0.5, 8.0 / 18.0),
        (0.5 + 0.15f64.sqrt(), 5.0 / 18.0),
    ];
    let mut w = [0.0; 3];
    let mut observer = |step: &DenseStep<26>, _: &nalgebra::SVector<f64, 26>| {
        for (x, weight) in nodes {
            let tau = step.t0 + step.h * x;
            let flows = model.power_flows(tau, &step.eval(tau));
            let scale = weight * step.h / we;
            w[0] += scale * flows.input;
            w[1] += scale * flows.output;
            w[2] += scale * flows.loss;
        }
        ControlFlow::Continue(())
    };
    sim.advance_with(we * t1, &mut observer)
        .expect("integration");
    w
}

/// In both coupled modes, under inputs that jump every millisecond (a master's zero-order hold: the input speed
/// or torque ±1 % about the rig's point, the load ±5 %), ΔE = W_in − W_out − W_loss closes to 1e-6 of W_loss over
/// 0.2 s (rtol 1e-8): the reduced model is energy-consistent, the mesh forces do no work on the rigid chain. The
/// flange angles advance at the kinematic ratio to 1e-4 (what differs is the output shaft's twist under the
/// jumping load, ±13 N m / k_out = ±2e-4 rad against 1.3 rad of output travel).
#[test]
fn rigid_mesh_closes_its_energy_balance_under_jumping_inputs() {
    for coupling in [Coupling::SpeedTorque, Coupling::TorqueTorque] {
        let mut sim = simulator(Fidelity::RigidMesh, coupling, 1e-8);
        let model = sim.model().clone();
        let ratio = model.kinematic_ratio();
        // Let the start transient of the speed source settle a little.
        works_to(&mut sim, 0.05);
        let start = model.flanges(sim.tau(), sim.state());
        let e0 = sim.model().stored_energy(sim.state());
        let mut w = [0.0; 3];
        for k in 0..200 {
            let wave = if k % 2 == 0 { 1.0 } else { -1.0 };
            sim.set_inputs(PortInputs {
                input_speed: SPEED * (1.0 + 0.01 * wave),
                input_torque: LOAD / ratio * (1.0 + 0.01 * wave),
                output_torque: LOAD * (1.0 - 0.05 * wave),
            })
            .expect("inputs");
            let step = works_to(&mut sim, 0.05 + 1e-3 * (k + 1) as f64);
            for (a, b) in w.iter_mut().zip(step) {
                *a += b;
            }
        }
        let end = sim.model().flanges(sim.tau(), sim.state());
        let de = sim.model().stored_energy(sim.state()) - e0;
        let residual = w[0] - w[1] - w[2] - de;
        let speed_ratio =
            (end.input_angle - start.input_angle) / (end.output_angle - start.output_angle);
        eprintln!(
            "{coupling:?}: W_in {:.4} J, W_out {:.4} J, W_loss {:.4} J, dE {de:.4e} J, residual / W_loss {:.2e}, \
             speed ratio / kinematic - 1 = {:.2e}, {} steps",
            w[0],
            w[1],
            w[2],
            residual / w[2],
            speed_ratio / ratio - 1.0,
            sim.stats().n_accepted + sim.stats().n_rejected
        );
        assert!(w[2] > 0.0 && w[1] > 0.0);
        assert!(
            residual.abs() <= 1e-6 * w[2],
            "{coupling:?}: residual {residual} J of W_loss {} J",
            w[2]
        );
        assert!(
            (speed_ratio / ratio - 1.0).abs() < 1e-4,
            "{coupling:?}: speed ratio {speed_ratio}"
        );
    }
}

/// η = W_out / (W_in − ΔE) over [t0, t1] s (MODEL.md §14.6) and the integrator steps taken to t1.
fn efficiency(fidelity: Fidelity, t0: f64, t1: f64) -> (f64, u64) {
    let mut sim = simulator(fidelity, Coupling::SpeedTorque, 1e-6);
    works_to(&mut sim, t0);
    let e0 = sim.model().stored_energy(sim.state());
    let w = works_to(&mut sim, t1);
    let de = sim.model().stored_energy(sim.state()) - e0;
    (
        w[1] / (w[0] - de),
        sim.stats().n_accepted + sim.stats().n_rejected,
    )
}

/// At the rig's point the rigid chain has the efficiency of `mean_mesh` within 1e-4 (the same mean friction; the
/// mesh damping dissipates nothing in steady rotation), in fewer integrator steps.
#[test]
fn rigid_mesh_keeps_the_losses_of_mean_mesh() {
    let (mean, mean_steps) = efficiency(Fidelity::MeanMesh, 0.25, 0.75);
    let (rigid, rigid_steps) = efficiency(Fidelity::RigidMesh, 0.25, 0.75);
    eprintln!(
        "efficiency 0.25-0.75 s: mean_mesh {mean:.6} ({mean_steps} steps), rigid_mesh {rigid:.6} ({rigid_steps} steps)"
    );
    assert!((rigid - mean).abs() < 1e-4, "rigid {rigid} vs mean {mean}");
    assert!(
        rigid_steps < mean_steps,
        "steps {rigid_steps} vs {mean_steps}"
    );
}

/// Six flange values of `f` by name.
fn flange_values(f: &geartrain::dynamics::Flanges) -> [(&'static str, f64); 6] {
    [
        ("input_angle", f.input_angle),
        ("input_speed", f.input_speed),
        ("input_torque", f.input_torque),
        ("output_angle", f.output_angle),
        ("output_speed", f.output_speed),
        ("output_torque", f.output_torque),
    ]
}

/// rigid_mesh → mean_mesh and → mesh: the flanges (angles, speeds, shaft torques) are continuous to 1e-12, and
/// into mean_mesh the mesh forces to 1e-9 (the quasi-static deflection is the mean-mesh state at rest; for mesh
/// the transmission error moves into u). mean_mesh → rigid_mesh keeps the rigid rotation, the flange speeds and the input
/// shaft torque exactly; the output shaft torque changes by its damper times the carrier's vibratory speed.
#[test]
fn switches_map_the_state_continuously() {
    let mut rigid = simulator(Fidelity::RigidMesh, Coupling::SpeedTorque, 1e-6);
    let we = rigid.model().train().constants().omega_e;
    rigid.advance_to(we * 0.0123).expect("run");
    let (tau, y) = (rigid.tau(), *rigid.state());
    let (rigid_outputs, rigid_flanges) = rigid.model().outputs(tau, &y);
    for to in [Fidelity::MeanMesh, Fidelity::Mesh] {
        let other = simulator(to, Coupling::SpeedTorque, 1e-6);
        let mapped = map_state(rigid.model(), tau, &y, to);
        let (outputs, flanges) = other.model().outputs(tau, &mapped);
        for ((name, a), (_, b)) in flange_values(&rigid_flanges)
            .into_iter()
            .zip(flange_values(&flanges))
        {
            assert!(
                (a - b).abs() <= 1e-12 * a.abs().max(1.0),
                "rigid -> {to:?}: {name} {a} vs {b}"
            );
        }
        if to == Fidelity::MeanMesh {
            // The mesh model's forces take the stiffness ripple and the transmission error's k e at once.
            let force = |o: &geartrain::dynamics::Outputs| -> Vec<f64> {
                o.meshes.iter().map(|m| m.force).collect()
            };
            let (a, b) = (force(&rigid_outputs), force(&outputs));
            for j in 0..a.len() {
                assert!(
                    (a[j] - b[j]).abs() <= 1e-9 * a[j].abs(),
                    "rigid -> mean: mesh force {j}: {a:?} vs {b:?}"
                );
            }
            assert!(
                a.iter().all(|f| *f > 0.0),
                "every mesh carries the load: {a:?}"
            );
        }
    }
    let mut mean = simulator(Fidelity::MeanMesh, Coupling::SpeedTorque, 1e-6);
    mean.advance_to(we * 0.0123).expect("run");
    let (tau, y) = (mean.tau(), *mean.state());
    let to_rigid = map_state(mean.model(), tau, &y, Fidelity::RigidMesh);
    let (a, b) = (
        mean.model().flanges(tau, &y),
        rigid.model().flanges(tau, &to_rigid),
    );
    for (name, x, z) in [
        ("input_speed", a.input_speed, b.input_speed),
        ("input_torque", a.input_torque, b.input_torque),
        ("output_speed", a.output_speed, b.output_speed),
    ] {
        assert!(
            (x - z).abs() <= 1e-12 * x.abs().max(1.0),
            "mean -> rigid: {name} {x} vs {z}"
        );
    }
    eprintln!(
        "mean -> rigid at 0.0123 s: output shaft torque {:.4} -> {:.4} N m, output angle moves {:.3e} rad",
        a.output_torque,
        b.output_torque,
        b.output_angle - a.output_angle
    );
    // Measured 2e-4 N m at 0.0123 s: the carrier's vibratory speed is small once the start transient has passed.
    assert!(
        (a.output_torque - b.output_torque).abs() < 1e-2,
        "{a:?} {b:?}"
    );
}

/// The FMU's `fidelity` codes come from one table: every fidelity's code maps back to it, the codes run 1..=3,
/// the names are the serde names, and a code outside is refused (the FMU's message lists the allowed range).
#[test]
fn fidelity_codes_and_names_are_one_table() {
    for (i, f) in Fidelity::ALL.iter().enumerate() {
        assert_eq!(f.code(), i as i32 + 1);
        assert_eq!(Fidelity::from_code(f.code()), Some(*f));
        let text = serde_json::to_string(f).expect("serde");
        assert_eq!(text, format!("\"{}\"", f.name()));
    }
    for bad in [0, -1, 4, i32::MIN, i32::MAX] {
        assert_eq!(Fidelity::from_code(bad), None, "{bad}");
    }
    assert_eq!(
        Fidelity::allowed(),
        "[1, 3] (1 = mesh, 2 = mean_mesh, 3 = rigid_mesh)"
    );
}

/// Integrator steps per communication step of 1 ms under a master's zero-order hold (the input speed ±1 %, the
/// load ±5 % jumping at every communication point, the FMU's default tolerances): every jump sets the mean-mesh
/// model's lightly damped mesh modes ringing, which ROS34PW2 resolves; the rigid chain has no mesh mode left to
/// ring. Figures for MODEL.md §14.9.
#[test]
fn rigid_mesh_needs_far_fewer_steps_under_a_zero_order_hold() {
    let mut steps = Vec::new();
    for fidelity in [Fidelity::MeanMesh, Fidelity::RigidMesh] {
        let mut sim = simulator(
            fidelity,
            Coupling::SpeedTorque,
            SolverParams::default().rtol,
        );
        let we = sim.model().train().constants().omega_e;
        sim.advance_to(we * 0.05).expect("run-in");
        let before = sim.stats().n_accepted + sim.stats().n_rejected;
        for k in 0..100 {
            let wave = if k % 2 == 0 { 1.0 } else { -1.0 };
            sim.set_inputs(PortInputs {
                input_speed: SPEED * (1.0 + 0.01 * wave),
                input_torque: 0.0,
                output_torque: LOAD * (1.0 - 0.05 * wave),
            })
            .expect("inputs");
            sim.advance_to(we * (0.05 + 1e-3 * (k + 1) as f64))
                .expect("integration");
        }
        let per_step = (sim.stats().n_accepted + sim.stats().n_rejected - before) as f64 / 100.0;
        eprintln!("{fidelity:?}: {per_step:.1} integrator steps per 1 ms communication step");
        steps.push(per_step);
    }
    assert!(
        5.0 * steps[1] < steps[0],
        "rigid {} vs mean {}",
        steps[1],
        steps[0]
    );
}
