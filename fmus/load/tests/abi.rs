//! Load.fmu through its exported C functions, in process: the state machine of the shared layer, bad input, the load
//! torque law T0 + c ω² at steady state, the direct feedthrough of the damper, the declared dependencies and fmi-rs.

#[path = "../../../fmi/testing/checks.rs"]
mod checks;
#[path = "../../../fmi/testing/abi.rs"]
mod fmi2_support;
use load_fmu as fmu_under_test;

use fmi::sys::*;
use fmi2_support::{Fmu, vr};
use std::path::Path;

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/modelDescription/modelDescription.xml"
);

#[test]
fn illegal_calls_and_bad_input_are_rejected() {
    let fmu = Fmu::new("load");
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2Status::fmi2Error);
    assert!(
        fmu.last_error().contains("Illegal call sequence"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(
        fmu.set_real(&[vr("coupling.damping")], &[-1.0]),
        fmi2Status::fmi2Error
    );
    assert_eq!(
        fmu.last_error(),
        "fmi2SetReal: coupling.damping = -1 N.m.s/rad is outside the allowed range [0, inf] N.m.s/rad"
    );
    fmu.initialize();
    assert_eq!(
        fmu.set_real(&[vr("flange.w")], &[f64::INFINITY]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error()
            .contains("flange.w = inf is not a finite number"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(
        fmu.set_real(&[vr("coupling.stiffness")], &[1.0]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error()
            .contains("fixed parameter \"coupling.stiffness\"")
    );
    // Tunable: the load law may change at a communication point.
    assert_eq!(fmu.set_real(&[vr("load.c")], &[0.5]), fmi2Status::fmi2OK);
    assert_eq!(
        fmu.do_step(0.0, 1e-3),
        fmi2Status::fmi2OK,
        "{:?}",
        fmu.log()
    );
}

#[test]
fn steady_state_torque_is_t0_plus_c_omega_squared() {
    // flange.w = 50 rad/s from t = 0, T0 = 2 N m, c = 0.01 N m s²/rad²: τ = 2 + 0.01 · 50² = 27 N m once the
    // coupling transient (ω_n = sqrt(k/J) = 316 rad/s, ζ = d / (2 sqrt(k J)) = 0.32) has died out; 1 s is > 30
    // time constants of it.
    let fmu = Fmu::new("load");
    let vrs = [vr("load.T0"), vr("load.c"), vr("flange.w")];
    assert_eq!(fmu.set_real(&vrs, &[2.0, 0.01, 50.0]), fmi2Status::fmi2OK);
    fmu.initialize();
    let h = 1e-3;
    for k in 0..1000 {
        assert_eq!(
            fmu.do_step(k as f64 * h, h),
            fmi2Status::fmi2OK,
            "{:?}",
            fmu.log()
        );
    }
    let out = fmu
        .get_real(&[
            vr("flange.tau"),
            vr("load.tau"),
            vr("load.w"),
            vr("flange.phi"),
        ])
        .unwrap();
    assert!((out[0] - 27.0).abs() < 1e-6, "{out:?}");
    assert!((out[1] - 27.0).abs() < 1e-6, "{out:?}");
    assert!((out[2] - 50.0).abs() < 1e-6, "{out:?}");
    // The flange angle is the integral of the held speed: 50 rad/s · 1 s.
    assert!((out[3] - 50.0).abs() < 1e-9, "{out:?}");
}

#[test]
fn the_damper_feeds_the_input_through_at_once() {
    // Before any step the coupling is untwisted and the load at rest: flange.tau = d · flange.w = 20 · 1.5.
    let fmu = Fmu::new("load");
    fmu.initialize();
    assert_eq!(fmu.get_real(&[vr("flange.tau")]).unwrap(), [0.0]);
    assert_eq!(fmu.set_real(&[vr("flange.w")], &[1.5]), fmi2Status::fmi2OK);
    assert_eq!(fmu.get_real(&[vr("flange.tau")]).unwrap(), [30.0]);
}

#[test]
fn declared_dependencies_are_the_true_ones() {
    checks::outputs_change_only_through_declared_dependencies(Path::new(XML));
}

/// The flange speed takes derivatives and follows them inside a step; the flange outputs' derivatives are those of
/// the right-hand side (dφ_f/dt = ω_f, dτ_c/dt against the difference quotient); bad requests name the variable.
#[test]
fn input_and_output_derivatives() {
    let fmu = Fmu::new("load derivatives");
    assert_eq!(fmu.set_real(&[vr("flange.w")], &[50.0]), fmi2Status::fmi2OK);
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-2), fmi2Status::fmi2OK);
    assert_eq!(
        fmu.set_input_derivatives(&["flange.w"], &[1], &[30.0]),
        fmi2Status::fmi2OK
    );
    let rates = fmu
        .output_derivatives(&["flange.phi", "flange.tau"], 1)
        .unwrap();
    let before = fmu.get_real(&[vr("flange.phi"), vr("flange.tau")]).unwrap();
    assert_eq!(rates[0], 50.0, "dφ_f/dt = ω_f");
    let delta = 1e-7;
    assert_eq!(fmu.do_step(1e-2, delta), fmi2Status::fmi2OK);
    let after = fmu.get_real(&[vr("flange.phi"), vr("flange.tau")]).unwrap();
    let quotient = (after[1] - before[1]) / delta;
    assert!(
        (quotient - rates[1]).abs() <= 1e-3 * rates[1].abs().max(1.0),
        "dτ/dt {} vs difference quotient {quotient}",
        rates[1]
    );
    // The flange angle moved with the ramped speed, ∫ (50 + 30 s) ds over δ.
    let moved = after[0] - before[0];
    assert!(
        (moved - (50.0 * delta + 15.0 * delta * delta)).abs() < 1e-12,
        "{moved}"
    );
    let calls: [(&dyn Fn() -> fmi2Status, &[&str]); 2] = [
        (
            &|| fmu.set_input_derivatives(&["flange.w"], &[0], &[1.0]),
            &["order 0", "flange.w"][..],
        ),
        (
            &|| {
                fmu.output_derivatives(&["load.tau"], 1)
                    .map_or_else(|s| s, |_| fmi2Status::fmi2OK)
            },
            &["load.tau", "no time derivative"][..],
        ),
    ];
    for (call, words) in calls {
        fmu.clear_log();
        assert_eq!(call(), fmi2Status::fmi2Error);
        let message = fmu.last_error();
        assert!(words.iter().all(|w| message.contains(w)), "{message}");
    }
}
