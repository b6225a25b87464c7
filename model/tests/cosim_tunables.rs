//! The tunable physics parameters of the co-simulation facade: a change between steps takes effect at once, keeps
//! the physical state continuous, reuses the table rows where it can, and survives a snapshot round trip, in every
//! coupling mode.

use geartrain::cosim::{
    CoSimulation, Configuration, GLOBAL_OUTPUTS, Inputs, Overrides, ParameterValues, Snapshot,
    real_output_slot,
};
use geartrain::dynamics::model::dead_zone;
use geartrain::params::{Coupling, FrictionKind, GearTrainParams};
use geartrain::tables::{build_tables, build_tables_uncached};
#[path = "common/cosim_configuration.rs"]
mod cosim_configuration;
use cosim_configuration::coupled;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

const H: f64 = 1e-4;

fn configuration(overrides: Overrides) -> Configuration {
    coupled(overrides, Coupling::Prescribed)
}

fn paper_inputs() -> Inputs {
    Inputs {
        input_torque: 6.5,
        output_torque: 265.0,
        omega: 1.5,
        shaft_speed: 0.0,
        crack_length: 0.0,
        crack_angle: 1.2217304763960306,
    }
}

/// The paper case advanced over `steps` communication steps.
fn running(overrides: Overrides, steps: usize) -> CoSimulation {
    let mut c = CoSimulation::new(&configuration(overrides), &paper_inputs(), 0.0).unwrap();
    for k in 1..=steps {
        c.advance_to(k as f64 * H).unwrap();
    }
    c
}

fn output(c: &mut CoSimulation, name: &str) -> f64 {
    c.outputs().real[real_output_slot(name).unwrap()]
}

#[test]
fn rows_are_shared_when_only_the_derived_groups_change() {
    let base = GearTrainParams::default();
    build_tables(&valid(&base)).unwrap();
    let mut changed = base.clone();
    changed.operating.damping_ratio = 0.11;
    changed.operating.half_backlash = [4e-6, 6e-6, 3e-6, 1e-6];
    changed.operating.te_amplitude = [1e-6, 3e-6, 0.0, 2.5e-6];
    let changed = valid(&changed);
    let shared = build_tables(&changed).unwrap();
    let fresh = build_tables_uncached(&changed).unwrap();
    assert_eq!(*shared, fresh, "re-derived tables equal a full build");
    // β_j = b_j / p with p = b_I = 4 μm.
    assert_eq!(shared.derived.beta, [1.0, 1.5, 0.75, 0.25]);
}

#[test]
fn a_damping_change_scales_the_damping_force_at_once() {
    let mut c = running(Overrides::default(), 20);
    let damping_force = |c: &mut CoSimulation| {
        let (x, xdot, f, k) = (
            output(c, "x_I"),
            output(c, "xdot_I"),
            output(c, "F_I"),
            output(c, "k_I"),
        );
        assert!(xdot.abs() > 1e-6, "the mesh moves ({xdot} m/s)");
        f - k * dead_zone(x, 5e-6)
    };
    let before = damping_force(&mut c);
    let x_before = output(&mut c, "x_I");
    let t = ParameterValues {
        damping_ratio: 0.14,
        ..c.parameter_values()
    };
    let change = c.set_tunables(&t).unwrap();
    assert!(change.changed && !change.rows_rebuilt);
    let after = damping_force(&mut c);
    // Eq. (36): c_j = 2 ξ √(k_avg m), linear in ξ; the state is unchanged, so c ẋ doubles with ξ 0.07 → 0.14.
    assert!(
        (after / before - 2.0).abs() < 1e-9,
        "c x' before {before}, after {after}"
    );
    assert_eq!(output(&mut c, "x_I"), x_before);
    let mut reference = running(Overrides::default(), 20);
    c.advance_to(21.0 * H).unwrap();
    reference.advance_to(21.0 * H).unwrap();
    assert_ne!(output(&mut c, "x_I"), output(&mut reference, "x_I"));
}

#[test]
fn a_backlash_change_keeps_the_physical_displacement() {
    let mut c = running(Overrides::default(), 20);
    let (x, u) = (output(&mut c, "x_I"), output(&mut c, "dte_I"));
    let xdot = output(&mut c, "xdot_I");
    let t = ParameterValues {
        half_backlash: [4e-6, 5e-6, 2e-6, 2e-6],
        ..c.parameter_values()
    };
    assert!(!c.set_tunables(&t).unwrap().rows_rebuilt);
    assert_eq!(c.parameters().operating.half_backlash[0], 4e-6);
    // p = b_I changes from 5 to 4 μm: x and ẋ stay, u = x / p grows by 5/4.
    assert!((output(&mut c, "x_I") / x - 1.0).abs() < 1e-12);
    assert!((output(&mut c, "xdot_I") / xdot - 1.0).abs() < 1e-12);
    assert!((output(&mut c, "dte_I") / u - 1.25).abs() < 1e-12);
    c.advance_to(21.0 * H).unwrap();
}

#[test]
fn setting_the_values_in_use_changes_nothing() {
    let mut c = running(Overrides::default(), 10);
    let mut reference = c.clone();
    let same = c.parameter_values();
    assert_eq!(c.set_tunables(&same).unwrap().changed, false);
    c.advance_to(11.0 * H).unwrap();
    reference.advance_to(11.0 * H).unwrap();
    assert_eq!(c.outputs(), reference.outputs());
}

#[test]
fn a_transmission_error_change_takes_effect_at_the_next_step() {
    let mut c = running(Overrides::default(), 10);
    let mut reference = c.clone();
    let t = ParameterValues {
        te_amplitude: [0.0; 4],
        ..c.parameter_values()
    };
    c.set_tunables(&t).unwrap();
    assert_eq!(c.outputs(), reference.outputs(), "no jump in the state");
    c.advance_to(11.0 * H).unwrap();
    reference.advance_to(11.0 * H).unwrap();
    let (a, b) = (output(&mut c, "x_I"), output(&mut reference, "x_I"));
    assert!((a - b).abs() > 1e-3 * b.abs(), "{a} vs {b}");
}

#[test]
fn a_constant_friction_change_rebuilds_the_rows() {
    let overrides = Overrides {
        friction: Some(FrictionKind::Constant),
        ..Overrides::default()
    };
    let mut c = running(overrides, 10);
    assert_eq!(output(&mut c, "mu_I"), 0.06);
    let t = ParameterValues {
        mu_constant: 0.1,
        ..c.parameter_values()
    };
    let change = c.set_tunables(&t).unwrap();
    assert!(change.changed && change.rows_rebuilt);
    assert_eq!(output(&mut c, "mu_I"), 0.1);
    c.advance_to(11.0 * H).unwrap();
}

#[test]
fn mu_constant_does_nothing_with_the_benedict_kelley_law() {
    let mut c = running(Overrides::default(), 5);
    let t = ParameterValues {
        mu_constant: 0.1,
        ..c.parameter_values()
    };
    assert_eq!(c.set_tunables(&t).unwrap().changed, false);
}

#[test]
fn a_rejected_change_keeps_everything() {
    let mut c = running(Overrides::default(), 5);
    let before = c.clone().outputs().clone();
    let t = ParameterValues {
        half_backlash: [0.0, 5e-6, 2e-6, 2e-6],
        ..c.parameter_values()
    };
    let error = c.set_tunables(&t).unwrap_err().to_string();
    assert!(error.contains("half_backlash"), "{error}");
    assert_eq!(c.outputs(), &before);
    assert_eq!(c.parameter_values().half_backlash[0], 5e-6);
}

#[test]
fn a_changed_state_survives_the_byte_round_trip() {
    let mut c = running(Overrides::default(), 10);
    let t = ParameterValues {
        damping_ratio: 0.05,
        half_backlash: [6e-6, 5e-6, 2e-6, 3e-6],
        te_amplitude: [1e-6, 2e-6, 2e-6, 0.5e-6],
        ..c.parameter_values()
    };
    c.set_tunables(&t).unwrap();
    c.advance_to(11.0 * H).unwrap();
    let restored = continue_after_round_trip(&mut c);
    assert_eq!(restored.parameter_values(), t);
}

/// `c` and its copy through the byte form, both advanced from step 11 to 20: they continue bit for bit.
fn continue_after_round_trip(c: &mut CoSimulation) -> CoSimulation {
    let bytes = c.snapshot().to_bytes();
    let mut restored = CoSimulation::from_snapshot(&Snapshot::from_bytes(&bytes).unwrap());
    for k in 12..=20 {
        c.advance_to(k as f64 * H).unwrap();
        restored.advance_to(k as f64 * H).unwrap();
    }
    assert_eq!(
        c.outputs(),
        restored.outputs(),
        "bit-identical continuation"
    );
    restored
}

/// The paper's operating point in a coupled mode: w_in = 251.3 rad/s (the input speed of Ω_I = 1.5 is irrelevant
/// there), advanced over `steps` communication steps (H is below the port-shaft step limit).
fn running_coupled(coupling: Coupling, steps: usize) -> CoSimulation {
    let inputs = Inputs {
        shaft_speed: 251.32741228718345,
        ..paper_inputs()
    };
    let mut c = CoSimulation::new(&coupled(Overrides::default(), coupling), &inputs, 0.0).unwrap();
    assert!(c.max_communication_step().unwrap() > H);
    for k in 1..=steps {
        c.advance_to(k as f64 * H).unwrap();
    }
    c
}

/// The flange outputs (`input_shaft.*`, `output_shaft.*`).
fn flanges() -> Vec<&'static str> {
    GLOBAL_OUTPUTS
        .into_iter()
        .map(|o| o.name)
        .filter(|n| n.contains("_shaft."))
        .collect()
}

#[test]
fn coupled_modes_take_damping_and_backlash_changes_with_a_continuous_state() {
    for coupling in [Coupling::SpeedTorque, Coupling::TorqueTorque] {
        let mut c = running_coupled(coupling, 20);
        let mut reference = c.clone();
        let names = ["x_I", "xdot_I", "x_rp2", "Omega_I"];
        let before: Vec<f64> = names
            .iter()
            .chain(&flanges())
            .map(|n| output(&mut c, n))
            .collect();
        let u = output(&mut c, "dte_I");
        let t = ParameterValues {
            damping_ratio: 0.14,
            half_backlash: [4e-6, 5e-6, 2e-6, 2e-6],
            ..c.parameter_values()
        };
        let change = c.set_tunables(&t).unwrap();
        assert!(change.changed && !change.rows_rebuilt, "{coupling:?}");
        // p = b_I changes from 5 to 4 μm and ξ doubles: the displacements, the speeds per unit τ and the shaft
        // twists are rescaled, so every physical quantity is where it was; only u = x / p grows by 5/4.
        for (name, b) in names.iter().chain(&flanges()).zip(&before) {
            let a = output(&mut c, name);
            assert!(
                (a - b).abs() <= 1e-12 * b.abs(),
                "{coupling:?} {name}: {b} -> {a}"
            );
        }
        assert!(
            (output(&mut c, "dte_I") / u - 1.25).abs() < 1e-12,
            "{coupling:?}"
        );
        c.advance_to(21.0 * H).unwrap();
        reference.advance_to(21.0 * H).unwrap();
        let (a, b) = (output(&mut c, "x_I"), output(&mut reference, "x_I"));
        assert!(
            (a - b).abs() > 1e-3 * b.abs(),
            "{coupling:?}: the change acts ({a} vs {b})"
        );
    }
}

#[test]
fn coupled_modes_take_transmission_error_and_friction_changes() {
    for coupling in [Coupling::SpeedTorque, Coupling::TorqueTorque] {
        let mut c = running_coupled(coupling, 10);
        let mut reference = c.clone();
        let t = ParameterValues {
            te_amplitude: [0.0; 4],
            ..c.parameter_values()
        };
        c.set_tunables(&t).unwrap();
        assert_eq!(c.parameter_values(), t);
        // The state (x, ẋ) is kept; the flange angles are not compared: the carrier's angle contains e(t).
        for name in ["x_I", "xdot_I", "input_shaft.w", "output_shaft.w"] {
            assert_eq!(
                output(&mut c, name),
                output(&mut reference, name),
                "{coupling:?} {name}"
            );
        }
        c.advance_to(11.0 * H).unwrap();
        reference.advance_to(11.0 * H).unwrap();
        let (a, b) = (output(&mut c, "x_I"), output(&mut reference, "x_I"));
        assert!((a - b).abs() > 1e-3 * b.abs(), "{coupling:?}: {a} vs {b}");
    }
    let overrides = Overrides {
        friction: Some(FrictionKind::Constant),
        ..Overrides::default()
    };
    let inputs = Inputs {
        shaft_speed: 251.32741228718345,
        ..paper_inputs()
    };
    let mut c =
        CoSimulation::new(&coupled(overrides, Coupling::SpeedTorque), &inputs, 0.0).unwrap();
    c.advance_to(H).unwrap();
    let t = ParameterValues {
        mu_constant: 0.1,
        ..c.parameter_values()
    };
    assert!(c.set_tunables(&t).unwrap().rows_rebuilt);
    assert_eq!(output(&mut c, "mu_I"), 0.1);
    c.advance_to(2.0 * H).unwrap();
}

#[test]
fn a_coupled_change_survives_the_byte_round_trip() {
    let mut c = running_coupled(Coupling::TorqueTorque, 10);
    let t = ParameterValues {
        damping_ratio: 0.05,
        half_backlash: [6e-6, 5e-6, 2e-6, 3e-6],
        ..c.parameter_values()
    };
    c.set_tunables(&t).unwrap();
    c.advance_to(11.0 * H).unwrap();
    let restored = continue_after_round_trip(&mut c);
    assert_eq!(restored.parameter_values(), t);
    assert_eq!(restored.ports().coupling, Coupling::TorqueTorque);
}
