//! Input and output derivatives through the C ABI (`canInterpolateInputs`, `maxOutputDerivativeOrder = 1`,
//! MODEL.md §14.11): the continuous inputs take derivatives of order 1 and 2 and follow them inside `fmi2DoStep`;
//! `fmi2GetRealOutputDerivatives` gives the flange outputs' time derivatives; every bad request is an fmi2Error
//! that names the variable; the FMU state carries the derivatives.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, vr};
use geartrain_fmu::fmi2::sys::fmi2Status;

const FLANGES: [&str; 6] = [
    "input_shaft.phi",
    "input_shaft.w",
    "input_shaft.tau",
    "output_shaft.phi",
    "output_shaft.w",
    "output_shaft.tau",
];

/// An initialised instance in coupling mode `coupling` (1 prescribed, 2 speed_torque, 3 torque_torque).
fn instance(name: &str, coupling: i32) -> Fmu {
    let fmu = Fmu::new(name);
    assert_eq!(
        fmu.set_integer(&[vr("coupling")], &[coupling]),
        fmi2Status::fmi2OK
    );
    fmu.initialize();
    fmu
}

fn get(fmu: &Fmu, name: &str) -> f64 {
    fmu.get_real(&[vr(name)]).expect(name)[0]
}

#[test]
fn bad_derivative_requests_are_errors_that_name_the_variable() {
    let fmu = instance("bad derivatives", 2);
    let cases: [(&str, i32, f64, &[&str]); 6] = [
        ("w_in", 3, 1.0, &["order 3", "w_in", "[1, 2]"]),
        ("T_out", 0, 1.0, &["order 0", "T_out"]),
        ("crack.length", 1, 1.0, &["crack.length", "discrete"]),
        ("x_I", 1, 1.0, &["x_I", "not an input"]),
        ("damping_ratio", 1, 1.0, &["damping_ratio", "not an input"]),
        ("T_in", 1, f64::NAN, &["T_in", "not a finite number"]),
    ];
    for (name, order, value, words) in cases {
        fmu.clear_log();
        assert_eq!(
            fmu.set_input_derivatives(&[name], &[order], &[value]),
            fmi2Status::fmi2Error,
            "{name} order {order}"
        );
        let message = fmu.last_error();
        for w in words {
            assert!(message.contains(w), "{name}: {message}");
        }
    }
    // An order above maxOutputDerivativeOrder, an output without a derivative, an input.
    for (name, order, words) in [
        (
            "output_shaft.w",
            2,
            &["order 2", "output_shaft.w", "maxOutputDerivativeOrder"][..],
        ),
        ("x_I", 1, &["x_I", "no time derivative"][..]),
        ("T_in", 1, &["T_in", "not an output"][..]),
    ] {
        fmu.clear_log();
        assert_eq!(
            fmu.output_derivatives(&[name], order),
            Err(fmi2Status::fmi2Error)
        );
        let message = fmu.last_error();
        for w in words {
            assert!(message.contains(w), "{name}: {message}");
        }
    }
    // Nothing was stored by the rejected calls: the next step holds the inputs.
    let w0 = get(&fmu, "input_shaft.w");
    assert_eq!(
        fmu.do_step(0.0, 1e-4),
        fmi2Status::fmi2OK,
        "{:?}",
        fmu.log()
    );
    assert_eq!(get(&fmu, "input_shaft.w"), w0);
}

/// In `speed_torque` the input flange speed follows w_in + ẇ (t − t_a) + ½ ẅ (t − t_a)² inside the step, and the
/// ramp goes on over the following steps until the value or a derivative is set again.
#[test]
fn a_speed_ramp_acts_inside_the_step_and_goes_on() {
    let fmu = instance("ramp", 2);
    let w0 = get(&fmu, "w_in");
    let (rate, curvature) = (50.0, 4000.0);
    assert_eq!(
        fmu.set_input_derivatives(&["w_in", "w_in"], &[1, 2], &[rate, curvature]),
        fmi2Status::fmi2OK
    );
    let h = 1e-4;
    for k in 0..3 {
        let t = k as f64 * h;
        assert_eq!(fmu.do_step(t, h), fmi2Status::fmi2OK, "{:?}", fmu.log());
        let s = t + h;
        let expected = w0 + rate * s + 0.5 * curvature * s * s;
        let w = get(&fmu, "input_shaft.w");
        assert!(
            (w - expected).abs() <= 1e-12 * expected,
            "t = {s}: {w} vs {expected}"
        );
        // Its time derivative is the ramp's slope.
        let dw = fmu.output_derivatives(&["input_shaft.w"], 1).unwrap()[0];
        let slope = rate + curvature * s;
        assert!(
            (dw - slope).abs() <= 1e-9 * slope,
            "t = {s}: {dw} vs {slope}"
        );
    }
    // A new value re-anchors the ramp at the communication point (derivatives kept).
    let t = 3.0 * h;
    assert_eq!(fmu.set_real(&[vr("w_in")], &[w0]), fmi2Status::fmi2OK);
    assert_eq!(fmu.do_step(t, h), fmi2Status::fmi2OK, "{:?}", fmu.log());
    let expected = w0 + rate * h + 0.5 * curvature * h * h;
    let w = get(&fmu, "input_shaft.w");
    assert!(
        (w - expected).abs() <= 1e-12 * expected,
        "{w} vs {expected}"
    );
}

/// The flange derivatives are those of the right-hand side: the angles' rates are the speeds, and every rate
/// matches the difference quotient of the output over a short step (in `speed_torque` with a speed ramp, in
/// `torque_torque` with torque ramps, in `prescribed` with an Omega ramp).
#[test]
fn flange_derivatives_match_the_outputs_motion() {
    let ramps: [(i32, &[&str], &[f64]); 3] = [
        (1, &["Omega", "T_in"], &[20.0, 50.0]),
        (2, &["w_in", "T_out"], &[30.0, 500.0]),
        (3, &["T_in", "T_out"], &[40.0, 500.0]),
    ];
    for (coupling, names, rates) in ramps {
        let fmu = instance("flange rates", coupling);
        // Off the start transient's first instants.
        for k in 0..20 {
            assert_eq!(fmu.do_step(k as f64 * 1e-4, 1e-4), fmi2Status::fmi2OK);
        }
        let orders = vec![1; names.len()];
        assert_eq!(
            fmu.set_input_derivatives(names, &orders, rates),
            fmi2Status::fmi2OK
        );
        let t = 2e-3;
        let before: Vec<f64> = FLANGES.iter().map(|n| get(&fmu, n)).collect();
        let rate: Vec<f64> = fmu.output_derivatives(&FLANGES, 1).unwrap();
        assert_eq!(
            rate[0], before[1],
            "coupling {coupling}: d(input_shaft.phi)/dt = input_shaft.w"
        );
        assert_eq!(
            rate[3], before[4],
            "coupling {coupling}: d(output_shaft.phi)/dt = output_shaft.w"
        );
        // The difference quotient over δ = 1e-9 s: its error ½ δ × the second derivative stays below the
        // tolerance also for the input flange of torque_torque (3.9e-7 kg m², a 7 kHz mode, whose acceleration
        // changes by ≈ 1 rad/s² within 1e-8 s).
        let delta = 1e-9;
        assert_eq!(fmu.do_step(t, delta), fmi2Status::fmi2OK, "{:?}", fmu.log());
        let after: Vec<f64> = FLANGES.iter().map(|n| get(&fmu, n)).collect();
        for (i, name) in FLANGES.iter().enumerate() {
            let quotient = (after[i] - before[i]) / delta;
            let scale = rate[i].abs().max(quotient.abs()).max(1e-6);
            assert!(
                (quotient - rate[i]).abs() <= 2e-3 * scale,
                "coupling {coupling}, {name}: derivative {} vs difference quotient {quotient}",
                rate[i]
            );
        }
    }
}

/// `fmi2GetFMUstate` / `fmi2SetFMUstate` and the serialized state carry the input derivatives: a restored
/// instance continues the ramp bit for bit.
#[test]
fn the_fmu_state_carries_the_derivatives() {
    let fmu = instance("state", 2);
    assert_eq!(
        fmu.set_input_derivatives(&["w_in"], &[1], &[80.0]),
        fmi2Status::fmi2OK
    );
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
    let saved = fmu.serialize_state();
    let first = fmi2_support::trajectory(&fmu, 1e-4, 1e-4, 5);
    let other = instance("restored", 2);
    assert_eq!(
        other.restore_serialized(&saved),
        fmi2Status::fmi2OK,
        "{:?}",
        other.log()
    );
    let second = fmi2_support::trajectory(&other, 1e-4, 1e-4, 5);
    assert_eq!(first, second);
    // And the restored ramp is the derivative's, not a held input.
    let w = get(&other, "input_shaft.w");
    let w0 = get(&other, "w_in");
    assert!(
        (w - (w0 + 80.0 * 6e-4)).abs() < 1e-9,
        "{w} vs {w0} + 80 * 6e-4"
    );
}
