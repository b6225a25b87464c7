//! The drivetrain ports model (MODEL.md §14): the energy balance with friction, damping and transmission error off,
//! the mean efficiency with everything on, and the speed ratio against the kinematic ratio.

use std::ops::ControlFlow;
use std::sync::Arc;

use geartrain::dynamics::{PortInputs, PortSimulator};
use geartrain::params::{Coupling, FrictionModel, GearTrainParams, Ports};
use geartrain::solver::{DenseStep, SolverParams};
use geartrain::tables::build_tables;
use nalgebra::SVector;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

/// The motor speed of the paper's rig: 40 Hz [rad/s] (MODEL.md §2.2).
const SPEED: f64 = 80.0 * std::f64::consts::PI;

/// Three-point Gauss–Legendre nodes and weights on [−1, 1].
const GAUSS: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];

fn simulator(params: &GearTrainParams, ports: Ports, solver: SolverParams) -> PortSimulator {
    let tables = build_tables(&valid(params)).expect("tables");
    let inputs = PortInputs {
        input_speed: SPEED,
        input_torque: params.operating.input_torque,
        output_torque: params.operating.output_torque,
    };
    PortSimulator::new(
        &valid(params),
        Arc::clone(&tables),
        ports,
        inputs,
        SPEED,
        solver,
    )
    .expect("model")
}

/// ∫ f(y(τ)) dt [f's unit × s] over `tau_end` (τ = ω_e t), Gauss–Legendre on every accepted step's interpolant.
fn integrate(
    sim: &mut PortSimulator,
    tau_end: f64,
    mut integrands: impl FnMut(f64, &SVector<f64, 26>) -> Vec<f64>,
) -> Vec<f64> {
    let we = sim.model().train().constants().omega_e;
    let mut sums: Vec<f64> = Vec::new();
    let mut observer = |step: &DenseStep<26>, _: &SVector<f64, 26>| {
        for (x, w) in GAUSS {
            let tau = step.t0 + 0.5 * step.h * (1.0 + x);
            let y = step.eval(tau);
            let values = integrands(tau, &y);
            sums.resize(values.len(), 0.0);
            for (s, v) in sums.iter_mut().zip(values) {
                *s += 0.5 * step.h / we * w * v;
            }
        }
        ControlFlow::Continue(())
    };
    sim.advance_with(tau_end, &mut observer)
        .expect("integration");
    sums
}

/// The power of the time-varying mesh stiffness ½ Σ (dk_j/dφ_I)(dφ_I/dt) (p f(u_j))² [W], dk/dφ by a central
/// difference.
fn stiffness_work(model: &geartrain::dynamics::PortsModel, y: &SVector<f64, 26>) -> f64 {
    let c = model.train().constants();
    let (we, p, beta) = (c.omega_e, c.length_scale, c.beta);
    let (phi, eps) = (y[20], 1e-6);
    let (k_plus, k_minus) = (
        model.train().stiffness_at(phi + eps),
        model.train().stiffness_at(phi - eps),
    );
    let phase_rate = y[21] * we / std::f64::consts::TAU;
    let mut p_k = 0.0;
    for i in 0..10 {
        let j = geartrain::dynamics::FourPlanetModel::mesh_of(i);
        let f = p * geartrain::dynamics::dead_zone(y[i], beta[j]);
        p_k += 0.5 * (k_plus[j] - k_minus[j]) / (2.0 * eps) * phase_rate * f * f;
    }
    p_k
}

/// With friction, mesh damping and transmission error off and the shaft damping negligible, the work done at the
/// flanges plus the work of the varying mesh stiffness equals the change of the stored energy:
/// E(t1) − E(t0) = ∫ (P_in − P_out + ½ Σ k̇_j f_j²) dt (MODEL.md §14.6), over 58 stage-I mesh periods.
#[test]
fn energy_balance_without_losses() {
    let mut params = GearTrainParams::default();
    params.options.friction = FrictionModel::Off;
    params.operating.damping_ratio = 0.0;
    params.operating.te_amplitude = [0.0; 4];
    let solver = SolverParams {
        rtol: 1e-10,
        atol: 1e-13,
        ..SolverParams::default()
    };
    for coupling in [Coupling::SpeedTorque, Coupling::TorqueTorque] {
        let mut ports = Ports {
            coupling,
            ..Ports::default()
        };
        ports.input_shaft.damping *= 1e-12;
        ports.output_shaft.damping *= 1e-12;
        let mut sim = simulator(&params, ports, solver.clone());
        let we = sim.model().train().constants().omega_e;
        let e0 = sim.model().stored_energy(sim.state());
        let t_end = 0.05;
        let model = sim.model().clone();
        let sums = integrate(&mut sim, we * t_end, |tau, y| {
            let (p_in, p_out) = model.port_power(tau, y);
            vec![p_in, p_out, stiffness_work(&model, y), p_in.abs()]
        });
        let e1 = sim.model().stored_energy(sim.state());
        let residual = (e1 - e0) - (sums[0] - sums[1] + sums[2]);
        eprintln!(
            "{coupling:?}: ΔE = {:.9e} J, ∫P_in = {:.9e} J, ∫P_out = {:.9e} J, ∫P_k = {:.3e} J, residual {:.3e} J \
             ({:.2e} of ∫|P_in|)",
            e1 - e0,
            sums[0],
            sums[1],
            sums[2],
            residual,
            residual / sums[3]
        );
        assert!(sums[3] > 10.0, "the flanges did work: {sums:?}");
        assert!(
            residual.abs() <= 1e-6 * sums[3],
            "{coupling:?}: energy residual {residual:e} J of ∫|P_in| = {} J",
            sums[3]
        );
    }
}

/// The efficiency of the coupled gearbox with everything on (`consistent` carrier friction, as the FMU's coupled
/// modes use), at the rig's 40 Hz and the paper's 265 N m: tests/python/test_ports.py compares the FMU with it.
/// Provenance: `cargo test -p geartrain --release --test ports -- --nocapture` (MODEL.md §14.6).
const EFFICIENCY: f64 = 0.9585;

/// The efficiency over a window from the energy balance: η = W_out / (W_in − ΔE) = W_out / (W_out + losses), with
/// W = ∫P dt at the flanges and ΔE the change of the stored energy. The raw ratio W_out / W_in is off by ΔE / W_in,
/// and ΔE is not small: the train on the input shaft (≈ 18 Hz, ζ ≈ 2e-4, MODEL.md §14.3) rings for tens of
/// seconds and exchanges ±4 J with the source. Returns (η, raw ratio, mean input torque [N m]).
fn efficiency_over(sim: &mut PortSimulator, t0: f64, t1: f64) -> (f64, f64, f64) {
    let we = sim.model().train().constants().omega_e;
    sim.advance_to(we * t0).expect("run-in");
    let e0 = sim.model().stored_energy(sim.state());
    let model = sim.model().clone();
    let w = integrate(sim, we * t1, |tau, y| {
        let (p_in, p_out) = model.port_power(tau, y);
        vec![p_in, p_out]
    });
    let e1 = sim.model().stored_energy(sim.state());
    (
        w[1] / (w[0] - (e1 - e0)),
        w[1] / w[0],
        w[0] / ((t1 - t0) * SPEED),
    )
}

/// Everything on (Benedict–Kelley friction, mesh damping, transmission error, flash stiffness M1), speed_torque at
/// the rig's 40 Hz and the paper's 265 N m. With `consistent` carrier friction the efficiency lies in (0.9, 1), is
/// the same in every window, and the raw W_out / W_in of a 1 s window (what a master sees at the flanges) lies
/// within 0.005 of it. With `paper` carrier friction the planetary friction creates energy: η > 1 (the omission
/// of MODEL.md §12 item 1). The flange speed ratio equals the kinematic ratio (within the twist of the input-shaft
/// mode, ≈ 5e-4 rad over 25 rad of input rotation).
#[test]
fn efficiency_and_speed_ratio_with_everything_on() {
    use geartrain::params::CarrierFriction;
    for carrier in [CarrierFriction::Consistent, CarrierFriction::Paper] {
        let mut params = GearTrainParams::default();
        params.options.carrier_friction = carrier;
        let ports = Ports {
            coupling: Coupling::SpeedTorque,
            ..Ports::default()
        };
        let mut sim = simulator(&params, ports, SolverParams::default());
        let start = sim.model().flanges(sim.tau(), sim.state());
        let windows = [(0.05, 0.15), (0.15, 0.25), (0.25, 1.25)];
        let figures: Vec<_> = windows
            .iter()
            .map(|&(t0, t1)| efficiency_over(&mut sim, t0, t1))
            .collect();
        let end = sim.model().flanges(sim.tau(), sim.state());
        let ratio = (end.input_angle - start.input_angle) / (end.output_angle - start.output_angle);
        let kinematic = sim.model().kinematic_ratio();
        for (&(t0, t1), (eta, raw, torque)) in windows.iter().zip(&figures) {
            eprintln!(
                "carrier friction {carrier:?}, {t0}–{t1} s: efficiency {eta:.6} (raw W_out/W_in {raw:.6}), mean \
                 input torque {torque:.4} N m"
            );
        }
        eprintln!(
            "carrier friction {carrier:?}: speed ratio {ratio:.9} against the kinematic {kinematic:.9} (relative \
             {:.2e})",
            ratio / kinematic - 1.0
        );
        let eta: Vec<f64> = figures.iter().map(|f| f.0).collect();
        let spread = eta.iter().fold(0.0_f64, |m, e| m.max((e - eta[0]).abs()));
        assert!(spread < 1e-3, "{carrier:?}: efficiency by window {eta:?}");
        match carrier {
            CarrierFriction::Consistent => {
                assert!(eta.iter().all(|e| *e > 0.9 && *e < 1.0), "{eta:?}");
                assert!(
                    (eta[2] - EFFICIENCY).abs() < 5e-4,
                    "{eta:?} vs {EFFICIENCY}"
                );
                let raw = figures[2].1;
                assert!((raw - EFFICIENCY).abs() < 5e-3, "raw {raw} vs {EFFICIENCY}");
            }
            CarrierFriction::Paper => assert!(eta.iter().all(|e| *e > 1.0 && *e < 1.01), "{eta:?}"),
        }
        assert!(
            (ratio / kinematic - 1.0).abs() < 2e-4,
            "speed ratio {ratio} vs {kinematic}"
        );
    }
}

/// The default port shafts are the Table 1 solid steel shafts of MODEL.md §14.3, checked against numbers worked
/// out by hand from the steel's E = 206 GPa, ν = 0.3, ρ = 7850 kg/m³, L = 0.1 m, r = 5 mm (I1) and 15 mm (carrier):
/// - k = G π r⁴ / (2L) with G = E / (2(1 + ν)) = 79.23 GPa: 777.846 N m/rad (input), 63 005.5 N m/rad (output);
/// - flange inertia: half the shaft's ρ (π r⁴ / 2) L: 3.85336e-7 kg m² (input); at the output 3.12122e-5 kg m² plus
///   the coupling hub, a steel disc r = 80 mm, 40 mm thick, ½ ρ π r⁴ t = 0.0202027 kg m²: 0.0202339 kg m²;
/// - c = 2 ζ √(k J_f) with ζ = 0.07 at the input, 0.7 at the output: 2.42379e-3 and 49.9870 N m s/rad.
#[test]
fn default_shafts_follow_the_derivation() {
    let ports = Ports::default();
    let material = geartrain::params::Material::default();
    let [jf_in, jf_out] = ports.flange_inertia(&material);
    let expected = [
        (
            "input_shaft.stiffness",
            ports.input_shaft.stiffness,
            777.846,
        ),
        (
            "output_shaft.stiffness",
            ports.output_shaft.stiffness,
            63005.5,
        ),
        ("input flange inertia", jf_in, 3.85336e-7),
        ("output flange inertia", jf_out, 0.0202339),
        ("input_shaft.damping", ports.input_shaft.damping, 2.42379e-3),
        ("output_shaft.damping", ports.output_shaft.damping, 49.9870),
    ];
    for (name, got, want) in expected {
        assert!(
            (got / want - 1.0).abs() < 1e-5,
            "{name}: {got}, by hand {want}"
        );
    }
    assert_eq!(ports.validate(), Ok(()));
    let mut bad = ports;
    bad.output_shaft.damping = 0.0;
    let message = bad.validate().unwrap_err().to_string();
    assert!(
        message.contains("output_shaft.damping") && message.contains("(0, inf"),
        "{message}"
    );
}

/// With friction (Benedict–Kelley, consistent carrier friction), mesh damping and the shaft dampers on and the
/// transmission error off, the
/// dissipation of `power_flows` closes the balance: E(t1) − E(t0) = ∫ (P_in − P_out − P_loss + ½ Σ k̇_j f_j²) dt
/// (MODEL.md §14.10), and the `advance_metered` quadrature gives the same works as the dense-output integral here.
#[test]
fn energy_balance_with_losses() {
    let mut params = GearTrainParams::default();
    params.operating.te_amplitude = [0.0; 4];
    // The FMU's coupled modes (MODEL.md §14.2); the balance closes with `paper` too, whose planetary friction then
    // makes the net dissipation negative.
    params.options.carrier_friction = geartrain::params::CarrierFriction::Consistent;
    let solver = SolverParams {
        rtol: 1e-10,
        atol: 1e-13,
        ..SolverParams::default()
    };
    for coupling in [Coupling::SpeedTorque, Coupling::TorqueTorque] {
        let ports = Ports {
            coupling,
            ..Ports::default()
        };
        let mut sim = simulator(&params, ports, solver.clone());
        let we = sim.model().train().constants().omega_e;
        sim.advance_to(we * 0.01).expect("run-in");
        let e0 = sim.model().stored_energy(sim.state());
        let mut metered = sim.clone();
        let model = sim.model().clone();
        let t_span = 0.05;
        let tau_end = sim.tau() + we * t_span;
        let sums = integrate(&mut sim, tau_end, |tau, y| {
            let flows = model.power_flows(tau, y);
            vec![
                flows.input,
                flows.output,
                flows.loss,
                stiffness_work(&model, y),
            ]
        });
        let e1 = sim.model().stored_energy(sim.state());
        let residual = (e1 - e0) - (sums[0] - sums[1] - sums[2] + sums[3]);
        let work = metered.advance_metered(tau_end, 29.0).expect("metered");
        eprintln!(
            "{coupling:?}: ΔE = {:.9e} J, ∫P_in = {:.9e} J, ∫P_out = {:.9e} J, ∫P_loss = {:.9e} J, ∫P_k = {:.3e} J, \
             residual {residual:.3e} J ({:.2e} of ∫P_loss); metered {work:?}",
            e1 - e0,
            sums[0],
            sums[1],
            sums[2],
            sums[3],
            residual / sums[2]
        );
        assert!(sums[2] > 1.0, "the gearbox dissipates: {sums:?}");
        assert!(
            residual.abs() <= 1e-6 * sums[2],
            "{coupling:?}: energy residual {residual:e} J of ∫P_loss = {} J",
            sums[2]
        );
        for (metered, dense) in [work.input, work.output, work.loss].iter().zip(&sums) {
            assert!(
                (metered - dense).abs() <= 1e-9 * dense.abs(),
                "{metered} vs {dense}"
            );
        }
    }
}
