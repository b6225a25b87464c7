//! Every function called outside its allowed states returns fmi2Error and logs "Illegal call sequence", and changes
//! nothing. The allowed states are the table of FMI.md §6 (the Reference-FMUs masks), written out here
//! independently of the implementation's masks.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, vr};
use geartrain_fmu::fmi2::exports::*;
use geartrain_fmu::fmi2::sys::*;
use std::ptr::{null, null_mut};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum S {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
}

use S::*;

/// An instance driven into state `s`.
fn instance_in(s: S) -> Fmu {
    let fmu = Fmu::new("state machine");
    if s == Instantiated {
        return fmu;
    }
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    if s == InitializationMode {
        return fmu;
    }
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK, "{:?}", fmu.log());
    match s {
        StepFailed => {
            // One internal step per communication step cannot reach t + h: fmi2Discard (FMI.md §6).
            assert_eq!(
                fmu.set_integer(&[vr("solver.max_steps")], &[1]),
                fmi2Status::fmi2OK
            );
            assert_eq!(
                fmu.do_step(0.0, 1e-2),
                fmi2Status::fmi2Discard,
                "{:?}",
                fmu.log()
            );
        }
        Terminated => assert_eq!(unsafe { fmi2_terminate(fmu.c) }, fmi2Status::fmi2OK),
        _ => {}
    }
    fmu
}

type Function = (&'static str, &'static [S], fn(&Fmu) -> fmi2Status);

const SETTERS: &[S] = &[Instantiated, InitializationMode, StepComplete];
const GETTERS: &[S] = &[InitializationMode, StepComplete, StepFailed, Terminated];
const STATUS: &[S] = &[StepComplete, StepFailed, Terminated];

/// FMI.md §6 "allowed in (CS)". Only the functions with a restricted set are listed: Reset, FreeInstance and the FMU
/// state functions are allowed in every state reached here.
const FUNCTIONS: &[Function] = &[
    ("fmi2SetupExperiment", &[Instantiated], |f| unsafe {
        fmi2_setup_experiment(f.c, 0, 0.0, 0.0, 0, 0.0)
    }),
    ("fmi2EnterInitializationMode", &[Instantiated], |f| unsafe {
        fmi2_enter_initialization_mode(f.c)
    }),
    (
        "fmi2ExitInitializationMode",
        &[InitializationMode],
        |f| unsafe { fmi2_exit_initialization_mode(f.c) },
    ),
    ("fmi2SetReal", SETTERS, |f| {
        f.set_real(&[vr("T_in")], &[6.5])
    }),
    ("fmi2SetInteger", SETTERS, |f| {
        f.set_integer(&[vr("solver.max_steps")], &[1000])
    }),
    ("fmi2SetBoolean", SETTERS, |f| {
        f.set_boolean(&[vr("flash")], &[1])
    }),
    ("fmi2SetString", SETTERS, |f| unsafe {
        let v = [vr("params_file")];
        let s = c"";
        fmi2_set_string(f.c, v.as_ptr(), 1, &s.as_ptr())
    }),
    ("fmi2GetReal", GETTERS, |f| {
        f.get_real(&[vr("x_I")]).err().unwrap_or(fmi2Status::fmi2OK)
    }),
    ("fmi2GetInteger", GETTERS, |f| {
        f.get_integer(&[vr("contact_I")])
            .err()
            .unwrap_or(fmi2Status::fmi2OK)
    }),
    ("fmi2GetBoolean", GETTERS, |f| unsafe {
        let mut b = 0;
        fmi2_get_boolean(f.c, [vr("flash")].as_ptr(), 1, &mut b)
    }),
    ("fmi2GetString", GETTERS, |f| unsafe {
        let mut s: fmi2String = null();
        fmi2_get_string(f.c, [vr("params_file")].as_ptr(), 1, &mut s)
    }),
    ("fmi2DoStep", &[StepComplete], |f| f.do_step(0.0, 1e-5)),
    ("fmi2CancelStep", &[], |f| unsafe { fmi2_cancel_step(f.c) }),
    ("fmi2GetRealStatus", STATUS, |f| unsafe {
        let mut x = 0.0;
        fmi2_get_real_status(f.c, fmi2StatusKind::fmi2LastSuccessfulTime as i32, &mut x)
    }),
    ("fmi2GetBooleanStatus", STATUS, |f| unsafe {
        let mut b = 0;
        fmi2_get_boolean_status(f.c, fmi2StatusKind::fmi2Terminated as i32, &mut b)
    }),
    ("fmi2Terminate", &[StepComplete, StepFailed], |f| unsafe {
        fmi2_terminate(f.c)
    }),
    ("fmi2SetRealInputDerivatives", SETTERS, |f| unsafe {
        fmi2_set_real_input_derivatives(f.c, [vr("T_in")].as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr())
    }),
    (
        "fmi2GetRealOutputDerivatives",
        &[StepComplete, StepFailed, Terminated],
        |f| unsafe {
            let mut x = 0.0;
            fmi2_get_real_output_derivatives(f.c, [vr("x_I")].as_ptr(), 1, [1].as_ptr(), &mut x)
        },
    ),
];

#[test]
fn every_function_outside_its_allowed_states_is_an_error() {
    let mut checked = 0;
    for state in [
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
    ] {
        let fmu = instance_in(state);
        for (name, allowed, call) in FUNCTIONS {
            if allowed.contains(&state) {
                continue;
            }
            fmu.clear_log();
            assert_eq!(call(&fmu), fmi2Status::fmi2Error, "{name} in {state:?}");
            let message = fmu.last_error();
            assert!(
                message.contains(name) && message.contains("Illegal call sequence"),
                "{name} in {state:?}: {message}"
            );
            checked += 1;
        }
        // The rejected calls changed nothing: the instance still behaves as in `state`.
        if state == StepComplete {
            assert_eq!(
                fmu.do_step(0.0, 1e-5),
                fmi2Status::fmi2OK,
                "{:?}",
                fmu.log()
            );
        }
    }
    // 5 states × 18 functions, minus the 46 (function, state) pairs the table allows.
    assert_eq!(checked, 5 * 18 - 46);
}

#[test]
fn after_a_discard_only_the_allowed_functions_work() {
    let fmu = instance_in(StepFailed);
    unsafe {
        assert!(fmu.terminated());
        let last = fmu.last_successful_time();
        // One accepted internal step was made before the limit stopped the integrator.
        assert!(last > 0.0 && last < 1e-2, "last successful time {last}");
        // The outputs are those of the last good state, finite.
        assert!(
            fmu.get_real(&fmi2_support::real_outputs())
                .unwrap()
                .iter()
                .all(|x| x.is_finite())
        );
        // Asynchronous-only statuses are not available.
        let mut st = fmi2Status::fmi2OK;
        assert_eq!(
            fmi2_get_status(fmu.c, fmi2StatusKind::fmi2DoStepStatus as i32, &mut st),
            fmi2Status::fmi2Discard
        );
        assert_eq!(fmi2_terminate(fmu.c), fmi2Status::fmi2OK);
        assert_eq!(fmi2_reset(fmu.c), fmi2Status::fmi2OK);
        let mut state: fmi2FMUstate = null_mut();
        assert_eq!(fmi2_get_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK);
        assert_eq!(fmi2_free_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK);
    }
}
