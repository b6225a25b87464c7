//! Motor.fmu through its exported C functions, in process: the state machine of the shared layer, bad input, the PI
//! step response against a hand-computed number, the FMU state round trip, the declared dependencies and fmi-rs.

#[path = "../../../fmi/testing/checks.rs"]
mod checks;
#[path = "../../../fmi/testing/abi.rs"]
mod fmi2_support;
use motor_fmu as fmu_under_test;

use fmi::sys::*;
use fmi2_support::{Fmu, vr};
use std::path::Path;

const XML: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/modelDescription/modelDescription.xml"
);

#[test]
fn illegal_calls_are_rejected_by_the_shared_state_machine() {
    let fmu = Fmu::new("motor");
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2Status::fmi2Error);
    assert!(
        fmu.last_error()
            .contains("fmi2DoStep: Illegal call sequence (state = Instantiated)"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(fmu.exit(), fmi2Status::fmi2Error);
    fmu.initialize();
    assert_eq!(fmu.enter(), fmi2Status::fmi2Error);
    // A fixed parameter and an output cannot be set at a communication point; a tunable one can.
    assert_eq!(
        fmu.set_real(&[vr("rotor.J")], &[0.01]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error()
            .contains("fixed parameter \"rotor.J\" cannot be set after initialization")
    );
    assert_eq!(
        fmu.set_real(&[vr("shaft.w")], &[1.0]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error()
            .contains("\"shaft.w\" is an output and cannot be set")
    );
    assert_eq!(
        fmu.set_real(&[vr("setpoint.speed")], &[100.0]),
        fmi2Status::fmi2OK
    );
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2Status::fmi2OK);
    assert_eq!(fmu.do_step(0.5, 1e-3), fmi2Status::fmi2Error);
    assert!(
        fmu.last_error().contains("does not match the FMU time"),
        "{}",
        fmu.last_error()
    );
}

#[test]
fn bad_input_names_variable_value_and_range() {
    let fmu = Fmu::new("motor");
    assert_eq!(
        fmu.set_real(&[vr("rotor.J")], &[0.0]),
        fmi2Status::fmi2Error
    );
    assert_eq!(
        fmu.last_error(),
        "fmi2SetReal: rotor.J = 0 kg.m2 is outside the allowed range [0.000001, inf] kg.m2"
    );
    assert_eq!(
        fmu.set_real(&[vr("shaft.tau")], &[f64::NAN]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error()
            .contains("shaft.tau = NaN is not a finite number"),
        "{}",
        fmu.last_error()
    );
    // Nothing was stored: the instance still initialises with the defaults.
    fmu.initialize();
    assert_eq!(fmu.get_real(&[vr("shaft.w")]).unwrap(), [0.0]);
    assert!(Fmu::try_new("motor", "{not-the-guid}", 1, None).is_err());
}

/// The FMU with the PI loop of the closed-form test: J = 0.01, K_p = 0.2, K_i = 1 (double pole at −10 1/s), a set-point
/// step to 10 rad/s at t = 0, no load, a torque limit that is never reached.
fn step_response_fmu() -> Fmu {
    let fmu = Fmu::new("step");
    let names = [
        "rotor.J",
        "controller.kp",
        "controller.ki",
        "controller.torque_limit",
        "setpoint.speed",
        "setpoint.run_up_duration",
        "torque_constant",
    ];
    let values = [0.01, 0.2, 1.0, 100.0, 10.0, 0.0, 2.0];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    assert_eq!(
        fmu.set_real(&vrs, &values),
        fmi2Status::fmi2OK,
        "{:?}",
        fmu.log()
    );
    fmu.initialize();
    fmu
}

#[test]
fn pi_step_response_matches_the_hand_computed_value() {
    // ω(t)/W = 1 − e^{−10t} + 10 t e^{−10t}: at t = 0.05 s, 1 − 0.5 e^{−0.5} = 0.696734670 (partial fractions of
    // (20 s + 100)/(s (s + 10)²); the same numbers as drive::motor's unit test, here through the C ABI with
    // communication steps of 1 ms).
    let fmu = step_response_fmu();
    let h = 1e-3;
    for k in 0..50 {
        assert_eq!(
            fmu.do_step(k as f64 * h, h),
            fmi2Status::fmi2OK,
            "{:?}",
            fmu.log()
        );
    }
    let out = fmu
        .get_real(&[
            vr("shaft.w"),
            vr("setpoint.w"),
            vr("airgap.tau"),
            vr("current"),
        ])
        .unwrap();
    assert!((out[0] / 10.0 - 0.696734670).abs() < 1e-8, "{out:?}");
    assert_eq!(out[1], 10.0);
    assert_eq!(
        out[3],
        out[2] / 2.0,
        "current = airgap.tau / torque_constant"
    );
}

#[test]
fn serialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    let h = 1e-3;
    let a = step_response_fmu();
    for k in 0..10 {
        assert_eq!(a.do_step(k as f64 * h, h), fmi2Status::fmi2OK);
    }
    let blob = a.serialize_state();
    let b = step_response_fmu();
    assert_eq!(
        b.restore_serialized(&blob),
        fmi2Status::fmi2OK,
        "{:?}",
        b.log()
    );
    let outputs = [vr("shaft.w"), vr("shaft.phi"), vr("airgap.tau")];
    for k in 10..20 {
        assert_eq!(a.do_step(k as f64 * h, h), fmi2Status::fmi2OK);
        assert_eq!(b.do_step(k as f64 * h, h), fmi2Status::fmi2OK);
        let bits = |f: &Fmu| -> Vec<u64> {
            f.get_real(&outputs)
                .unwrap()
                .iter()
                .map(|x| x.to_bits())
                .collect()
        };
        assert_eq!(bits(&a), bits(&b));
    }
}

#[test]
fn declared_dependencies_are_the_true_ones() {
    checks::outputs_change_only_through_declared_dependencies(Path::new(XML));
}

/// The load torque takes derivatives and follows them inside a step; the flange outputs' derivatives are those of
/// the right-hand side (dφ/dt = ω, dω/dt against the difference quotient); bad requests name the variable.
#[test]
fn input_and_output_derivatives() {
    let fmu = Fmu::new("motor derivatives");
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-2), fmi2Status::fmi2OK);
    assert_eq!(
        fmu.set_input_derivatives(&["shaft.tau"], &[1], &[200.0]),
        fmi2Status::fmi2OK
    );
    let rates = fmu
        .output_derivatives(&["shaft.phi", "shaft.w"], 1)
        .unwrap();
    let before = fmu.get_real(&[vr("shaft.phi"), vr("shaft.w")]).unwrap();
    assert_eq!(rates[0], before[1], "dφ/dt = ω");
    let delta = 1e-7;
    assert_eq!(fmu.do_step(1e-2, delta), fmi2Status::fmi2OK);
    let after = fmu.get_real(&[vr("shaft.w")]).unwrap()[0];
    let quotient = (after - before[1]) / delta;
    assert!(
        (quotient - rates[1]).abs() <= 1e-4 * rates[1].abs().max(1.0),
        "dω/dt {} vs difference quotient {quotient}",
        rates[1]
    );
    // The ramp acts: the same step with the torque held ends at another speed.
    let held = Fmu::new("motor held");
    held.initialize();
    assert_eq!(held.do_step(0.0, 1e-2), fmi2Status::fmi2OK);
    assert_eq!(held.do_step(1e-2, delta), fmi2Status::fmi2OK);
    assert_eq!(held.do_step(1e-2 + delta, 1e-2), fmi2Status::fmi2OK);
    assert_eq!(fmu.do_step(1e-2 + delta, 1e-2), fmi2Status::fmi2OK);
    let (w_ramp, w_held) = (
        fmu.get_real(&[vr("shaft.w")]).unwrap()[0],
        held.get_real(&[vr("shaft.w")]).unwrap()[0],
    );
    assert!(
        w_ramp < w_held,
        "a rising load torque slows the motor: {w_ramp} vs {w_held}"
    );
    let calls: [(&dyn Fn() -> fmi2Status, &[&str]); 4] = [
        (
            &|| fmu.set_input_derivatives(&["shaft.tau"], &[3], &[1.0]),
            &["order 3", "shaft.tau"][..],
        ),
        (
            &|| fmu.set_input_derivatives(&["rotor.J"], &[1], &[1.0]),
            &["rotor.J", "not an input"][..],
        ),
        (
            &|| {
                fmu.output_derivatives(&["current"], 1)
                    .map_or_else(|s| s, |_| fmi2Status::fmi2OK)
            },
            &["current", "no time derivative"][..],
        ),
        (
            &|| {
                fmu.output_derivatives(&["shaft.w"], 2)
                    .map_or_else(|s| s, |_| fmi2Status::fmi2OK)
            },
            &["order 2", "shaft.w"][..],
        ),
    ];
    for (call, words) in calls {
        fmu.clear_log();
        assert_eq!(call(), fmi2Status::fmi2Error);
        let message = fmu.last_error();
        assert!(words.iter().all(|w| message.contains(w)), "{message}");
    }
}
