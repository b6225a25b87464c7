//! Setting values: the FMI 2.0 §2.2.7 rules (fixed parameters after initialisation, outputs never), and bad input
//! (NaN/Inf on every input, out-of-range values, a crack past the tooth centre line), each rejected with a message
//! that names the variable and the allowed range, and leaving the instance usable.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, vr};
use geartrain_fmu::fmi2::description::{Causality, Kind, VARIABLES};
use geartrain_fmu::fmi2::sys::*;

#[test]
fn fixed_parameters_cannot_be_set_after_initialization() {
    let fmu = Fmu::new("fixed");
    // Before initialisation and in initialisation mode a fixed parameter may be set.
    assert_eq!(
        fmu.set_integer(&[vr("friction_model")], &[2]),
        fmi2Status::fmi2OK
    );
    fmu.initialize();
    assert_eq!(fmu.get_integer(&[vr("friction_model")]).unwrap(), [2]);
    assert_eq!(
        fmu.set_integer(&[vr("friction_model")], &[3]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error()
            .contains("fixed parameter \"friction_model\" cannot be set after initialization"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(fmu.set_boolean(&[vr("flash")], &[0]), fmi2Status::fmi2Error);
    assert_eq!(
        fmu.get_integer(&[vr("friction_model")]).unwrap(),
        [2],
        "a rejected set changes nothing"
    );
    // A tunable parameter may be set at a communication point.
    assert_eq!(
        fmu.set_real(&[vr("solver.atol")], &[1e-10]),
        fmi2Status::fmi2OK
    );
    assert_eq!(
        fmu.do_step(0.0, 1e-4),
        fmi2Status::fmi2OK,
        "{:?}",
        fmu.log()
    );
}

#[test]
fn outputs_cannot_be_set() {
    let fmu = Fmu::new("outputs");
    for state in ["instantiated", "stepping"] {
        for v in VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            let status = match v.kind {
                Kind::Real => fmu.set_real(&[v.value_reference], &[0.0]),
                _ => fmu.set_integer(&[v.value_reference], &[0]),
            };
            assert_eq!(status, fmi2Status::fmi2Error, "{} ({state})", v.name);
            assert!(
                fmu.last_error()
                    .contains(&format!("\"{}\" is an output and cannot be set", v.name))
            );
        }
        if state == "instantiated" {
            fmu.initialize();
        }
    }
}

#[test]
fn non_finite_inputs_are_rejected_on_every_input() {
    let fmu = Fmu::new("nonfinite");
    fmu.initialize();
    let inputs: Vec<_> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    assert_eq!(inputs.len(), 7);
    for v in inputs {
        let before = fmu.get_real(&[v.value_reference]).unwrap();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(
                fmu.set_real(&[v.value_reference], &[bad]),
                fmi2Status::fmi2Error,
                "{} = {bad}",
                v.name
            );
            let message = fmu.last_error();
            assert!(
                message.contains(&format!("{} = {bad} is not a finite number", v.name)),
                "{message}"
            );
        }
        assert_eq!(fmu.get_real(&[v.value_reference]).unwrap(), before);
    }
    // Still usable.
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
}

#[test]
fn out_of_range_values_are_rejected_with_the_range() {
    let fmu = Fmu::new("range");
    fmu.initialize();
    assert_eq!(fmu.set_real(&[vr("Omega")], &[-0.5]), fmi2Status::fmi2Error);
    assert!(
        fmu.last_error()
            .contains("Omega = -0.5 is outside the allowed range [0, 10]"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(
        fmu.set_real(&[vr("crack.angle")], &[2.0]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error()
            .contains("crack.angle = 2 rad is outside the allowed range"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(
        fmu.set_integer(&[vr("solver.max_steps")], &[0]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error()
            .contains("solver.max_steps = 0 is outside the allowed range [1, inf]")
    );
    // Several values in one call: nothing is stored when one is bad.
    assert_eq!(
        fmu.set_real(&[vr("T_in"), vr("Omega")], &[7.0, -1.0]),
        fmi2Status::fmi2Error
    );
    assert_eq!(fmu.get_real(&[vr("T_in")]).unwrap(), [6.5]);
}

#[test]
fn enumerations_accept_only_their_items() {
    let fmu = Fmu::new("enum");
    assert_eq!(
        fmu.set_integer(&[vr("thermal_mode")], &[4]),
        fmi2Status::fmi2Error
    );
    assert!(
        fmu.last_error().contains("thermal_mode = 4 is not an item"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(
        fmu.set_integer(&[vr("thermal_mode")], &[2]),
        fmi2Status::fmi2OK
    );
}

#[test]
fn a_crack_past_the_centre_line_is_rejected_at_the_step_and_the_old_tables_stay() {
    let fmu = Fmu::new("crack");
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
    // MODEL.md §4.3: with ν = 70° the crack reaches the centre line at q = 1.5 mm; 2 mm is past it.
    assert_eq!(
        fmu.set_real(&[vr("crack.length")], &[2e-3]),
        fmi2Status::fmi2OK
    );
    assert_eq!(fmu.do_step(1e-4, 1e-4), fmi2Status::fmi2Error);
    let message = fmu.last_error();
    assert!(
        message.contains("crack.length") && message.contains("centre line"),
        "{message}"
    );
    // A legal crack then rebuilds the tables, logged as an event.
    assert_eq!(
        fmu.set_real(&[vr("crack.length")], &[1e-3]),
        fmi2Status::fmi2OK
    );
    fmu.clear_log();
    assert_eq!(
        fmu.do_step(1e-4, 1e-4),
        fmi2Status::fmi2OK,
        "{:?}",
        fmu.log()
    );
    assert!(
        fmu.log()
            .iter()
            .any(|l| l.category == "logEvents" && l.message.contains("mesh tables rebuilt")),
        "{:?}",
        fmu.log()
    );
}

#[test]
fn bad_step_arguments_are_rejected() {
    let fmu = Fmu::new("steps");
    assert_eq!(fmu.setup(None, 0.0, Some(1e-3)), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK);
    assert_eq!(fmu.do_step(0.0, -1e-4), fmi2Status::fmi2Error);
    assert!(
        fmu.last_error()
            .contains("communicationStepSize = -1.0000000000000000e-4 must be > 0"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(fmu.do_step(0.0, 0.0), fmi2Status::fmi2Error);
    assert_eq!(fmu.do_step(1e-4, 1e-4), fmi2Status::fmi2Error);
    assert!(
        fmu.last_error()
            .contains("does not match the FMU time 0.0000000000000000e0"),
        "{}",
        fmu.last_error()
    );
    assert_eq!(fmu.do_step(0.0, 2e-3), fmi2Status::fmi2Error);
    assert!(
        fmu.last_error().contains("passes stopTime"),
        "{}",
        fmu.last_error()
    );
    // Variable step sizes that land exactly on the stop time are fine.
    assert_eq!(fmu.do_step(0.0, 3e-4), fmi2Status::fmi2OK);
    assert_eq!(fmu.do_step(3e-4, 7e-4), fmi2Status::fmi2OK);
}
