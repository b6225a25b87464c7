//! The exported FMI 2.0 functions called in-process, as an importer calls them: the normal lifecycle, instantiation
//! failures (wrong GUID, Model Exchange, NULLs), NULL instances and arrays, `nvr = 0`, unknown value references,
//! reset, logging.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, vr};
use geartrain_fmu::fmi2::description::GUID;
use geartrain_fmu::fmi2::exports::*;
use geartrain_fmu::fmi2::sys::*;
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

#[test]
fn lifecycle_works() {
    let fmu = Fmu::new("lifecycle");
    assert_eq!(fmu.setup(Some(1e-6), 0.0, Some(0.01)), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(fmu.set_real(&[vr("T_in")], &[6.5]), fmi2Status::fmi2OK);
    // Outputs are available in initialisation mode (the static solution).
    let init = fmu
        .get_real(&[vr("F_I"), vr("omega_e")])
        .expect("outputs in initialization mode");
    assert!(init[0] > 0.0 && init[1] > 0.0, "{init:?}");
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK);
    let h = 1e-3;
    for k in 0..10 {
        assert_eq!(
            fmu.do_step(k as f64 * h, h),
            fmi2Status::fmi2OK,
            "{:?}",
            fmu.log()
        );
    }
    let tau = fmu.get_real(&[vr("tau"), vr("omega_e")]).unwrap();
    // τ = ω_e t (ARCHITECTURE.md "Time and units"), here after t = 10 ms.
    assert!((tau[0] - tau[1] * 0.01).abs() <= 1e-9 * tau[0], "{tau:?}");
    assert!(!fmu.terminated());
    assert!((fmu.last_successful_time() - 0.01).abs() < 1e-15);
    unsafe {
        assert_eq!(fmi2_terminate(fmu.c), fmi2Status::fmi2OK);
    }
    // Getters still work after fmi2Terminate.
    assert!(fmu.get_real(&[vr("x_I")]).is_ok());
}

#[test]
fn version_and_platform_are_static_strings() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2_get_version()).to_str().unwrap(), "2.0");
        assert_eq!(
            CStr::from_ptr(fmi2_get_types_platform()).to_str().unwrap(),
            "default"
        );
    }
}

#[test]
fn instantiate_captures_errors() {
    // Another GUID → NULL, and the log says why.
    let log = Fmu::try_new(
        "a",
        "{00000000-0000-0000-0000-000000000000}",
        fmi2Type::fmi2CoSimulation as i32,
        None,
    )
    .err()
    .expect("a wrong GUID is rejected");
    assert!(log.iter().any(|l| l.status == fmi2Status::fmi2Error
        && l.message.contains("does not match this FMU's GUID")));
    // Model Exchange → NULL.
    let log = Fmu::try_new("a", GUID, fmi2Type::fmi2ModelExchange as i32, None)
        .err()
        .expect("ME is rejected");
    assert!(
        log.iter().any(|l| l.message.contains("Co-Simulation FMU")),
        "{log:?}"
    );
    // An fmuType that is no fmi2Type at all.
    assert!(Fmu::try_new("a", GUID, 7, None).is_err());
    // A resource location that is not a file URI.
    let log = Fmu::try_new("a", GUID, 1, Some("http://example.invalid/r"))
        .err()
        .expect("rejected");
    assert!(
        log.iter().any(|l| l.message.contains("not a file URI")),
        "{log:?}"
    );
    // A percent-encoded location of an existing folder is fine.
    let dir = std::env::temp_dir().join(format!("geartrain lifecycle {}", std::process::id()));
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    let uri = fmi2_support::file_uri(&dir.join("resources"));
    assert!(Fmu::try_new("a", GUID, 1, Some(&uri)).is_ok());
    // A location whose folder is missing (an archive extracted without resources/) → NULL, saying which folder.
    std::fs::remove_dir(dir.join("resources")).unwrap();
    let log = Fmu::try_new("a", GUID, 1, Some(&uri))
        .err()
        .expect("a missing resources folder is rejected");
    assert!(
        log.iter().any(|l| l.status == fmi2Status::fmi2Error
            && l.message.contains("resources folder")
            && l.message.contains("does not exist")
            && l.message.contains(&uri)),
        "{log:?}"
    );
    std::fs::remove_dir(&dir).unwrap();
    unsafe {
        let guid = CString::new(GUID).unwrap();
        let name = CString::new("n").unwrap();
        // NULL callbacks → NULL (nothing to log with).
        assert!(fmi2_instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), null(), 0, 0).is_null());
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        // NULL name or GUID → NULL, also without a logger.
        assert!(fmi2_instantiate(null(), 1, guid.as_ptr(), null(), &callbacks, 0, 0).is_null());
        assert!(fmi2_instantiate(name.as_ptr(), 1, null(), null(), &callbacks, 0, 0).is_null());
        // No logger at all is fine for a good instantiation.
        let c = fmi2_instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &callbacks, 0, 0);
        assert!(!c.is_null());
        fmi2_free_instance(c);
    }
}

#[test]
fn null_instance_is_an_error_everywhere() {
    let c: fmi2Component = null_mut();
    let mut x = 0.0;
    let mut n = 0;
    let mut b = 0;
    let mut s: fmi2String = null();
    let mut st = fmi2Status::fmi2OK;
    let mut state: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let vr = [1u32];
    let e = fmi2Status::fmi2Error;
    unsafe {
        assert_eq!(fmi2_set_debug_logging(c, 1, 0, null()), e);
        assert_eq!(fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), e);
        assert_eq!(fmi2_enter_initialization_mode(c), e);
        assert_eq!(fmi2_exit_initialization_mode(c), e);
        assert_eq!(fmi2_terminate(c), e);
        assert_eq!(fmi2_reset(c), e);
        assert_eq!(fmi2_get_real(c, vr.as_ptr(), 1, &mut x), e);
        assert_eq!(fmi2_get_integer(c, vr.as_ptr(), 1, &mut n), e);
        assert_eq!(fmi2_get_boolean(c, vr.as_ptr(), 1, &mut b), e);
        assert_eq!(fmi2_get_string(c, vr.as_ptr(), 1, &mut s), e);
        assert_eq!(fmi2_set_real(c, vr.as_ptr(), 1, &x), e);
        assert_eq!(fmi2_set_integer(c, vr.as_ptr(), 1, &n), e);
        assert_eq!(fmi2_set_boolean(c, vr.as_ptr(), 1, &b), e);
        assert_eq!(fmi2_set_string(c, vr.as_ptr(), 1, &s), e);
        assert_eq!(fmi2_get_fmu_state(c, &mut state), e);
        assert_eq!(fmi2_set_fmu_state(c, state), e);
        assert_eq!(fmi2_free_fmu_state(c, &mut state), e);
        assert_eq!(fmi2_serialized_fmu_state_size(c, state, &mut size), e);
        assert_eq!(fmi2_serialize_fmu_state(c, state, null_mut(), 0), e);
        assert_eq!(fmi2_deserialize_fmu_state(c, null(), 0, &mut state), e);
        assert_eq!(
            fmi2_get_directional_derivative(c, null(), 0, null(), 0, null(), null_mut()),
            e
        );
        assert_eq!(
            fmi2_set_real_input_derivatives(c, null(), 0, null(), null()),
            e
        );
        assert_eq!(
            fmi2_get_real_output_derivatives(c, null(), 0, null(), null_mut()),
            e
        );
        assert_eq!(fmi2_do_step(c, 0.0, 1e-3, 1), e);
        assert_eq!(fmi2_cancel_step(c), e);
        assert_eq!(fmi2_get_status(c, 0, &mut st), e);
        assert_eq!(fmi2_get_real_status(c, 2, &mut x), e);
        assert_eq!(fmi2_get_integer_status(c, 0, &mut n), e);
        assert_eq!(fmi2_get_boolean_status(c, 3, &mut b), e);
        assert_eq!(fmi2_get_string_status(c, 1, &mut s), e);
        fmi2_free_instance(c); // a no-op
    }
}

#[test]
fn null_arrays_and_zero_length_work() {
    let fmu = Fmu::new("arrays");
    fmu.initialize();
    unsafe {
        // nvr = 0 with NULL arrays: nothing to do, OK (the pointers are not looked at).
        assert_eq!(
            fmi2_get_real(fmu.c, null(), 0, null_mut()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2_set_real(fmu.c, null(), 0, null()), fmi2Status::fmi2OK);
        assert_eq!(
            fmi2_get_integer(fmu.c, null(), 0, null_mut()),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmi2_get_string(fmu.c, null(), 0, null_mut()),
            fmi2Status::fmi2OK
        );
        // NULL arrays with nvr > 0: an error naming the argument.
        let v = [1u32];
        assert_eq!(
            fmi2_get_real(fmu.c, v.as_ptr(), 1, null_mut()),
            fmi2Status::fmi2Error
        );
        assert!(
            fmu.last_error()
                .contains("fmi2GetReal: vr or value is NULL"),
            "{}",
            fmu.last_error()
        );
        assert_eq!(
            fmi2_set_real(fmu.c, null(), 1, [1.0].as_ptr()),
            fmi2Status::fmi2Error
        );
        let mut x = 0.0;
        assert_eq!(
            fmi2_get_real_status(fmu.c, 2, null_mut()),
            fmi2Status::fmi2Error
        );
        assert_eq!(fmi2_get_real_status(fmu.c, 2, &mut x), fmi2Status::fmi2OK);
        let mut state: fmi2FMUstate = null_mut();
        // Freeing a NULL state is a no-op.
        assert_eq!(fmi2_free_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK);
        assert_eq!(fmi2_free_fmu_state(fmu.c, null_mut()), fmi2Status::fmi2OK);
        assert_eq!(fmi2_set_fmu_state(fmu.c, null_mut()), fmi2Status::fmi2Error);
    }
}

#[test]
fn unknown_value_references_are_rejected_and_nothing_is_written() {
    let fmu = Fmu::new("vr");
    fmu.initialize();
    let mut out = [7.0, 7.0];
    let vrs = [vr("x_I"), 999_999];
    let status = unsafe { fmi2_get_real(fmu.c, vrs.as_ptr(), 2, out.as_mut_ptr()) };
    assert_eq!(status, fmi2Status::fmi2Error);
    assert_eq!(out, [7.0, 7.0], "output arrays are written only on success");
    assert!(
        fmu.last_error().contains("unknown value reference 999999"),
        "{}",
        fmu.last_error()
    );
    // A Real value reference used with the Boolean functions is unknown there.
    assert_eq!(fmu.set_boolean(&[vr("T_out")], &[1]), fmi2Status::fmi2Error);
    assert!(fmu.get_integer(&[vr("contact_I")]).is_ok());
}

#[test]
fn strings_are_copied_and_returned_from_instance_storage() {
    let fmu = Fmu::new("strings");
    let value = CString::new("").unwrap();
    let vrs = [vr("params_file")];
    unsafe {
        assert_eq!(
            fmi2_set_string(fmu.c, vrs.as_ptr(), 1, &value.as_ptr()),
            fmi2Status::fmi2OK
        );
        drop(value); // the FMU must have copied it
        fmu.initialize();
        let mut s: fmi2String = null();
        assert_eq!(
            fmi2_get_string(fmu.c, vrs.as_ptr(), 1, &mut s),
            fmi2Status::fmi2OK
        );
        assert_eq!(CStr::from_ptr(s).to_str().unwrap(), "");
        // A NULL string is an error, not a crash.
        let null_string: fmi2String = null();
        assert_eq!(
            fmi2_set_string(fmu.c, vrs.as_ptr(), 1, &null_string),
            fmi2Status::fmi2Error
        );
    }
}

#[test]
fn a_missing_params_file_is_an_error_naming_it() {
    let fmu = Fmu::new("params_file");
    // A '%' in the message must reach the importer unchanged: the FMU passes "%s" as the format.
    let value = CString::new("no such file 100%d.toml").unwrap();
    let vrs = [vr("params_file")];
    unsafe {
        assert_eq!(
            fmi2_set_string(fmu.c, vrs.as_ptr(), 1, &value.as_ptr()),
            fmi2Status::fmi2OK
        )
    };
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(fmu.exit(), fmi2Status::fmi2Error);
    let line = fmu
        .log()
        .into_iter()
        .rev()
        .find(|l| l.status == fmi2Status::fmi2Error)
        .unwrap();
    assert_eq!(line.format, "%s");
    assert_eq!(line.category, "logStatusError");
    assert!(
        line.message.contains("no such file 100%d.toml"),
        "{}",
        line.message
    );
}

#[test]
fn reset_restores_every_start_value() {
    let fmu = Fmu::new("reset");
    fmu.initialize();
    let names = ["T_in", "Omega", "damping_ratio", "solver.atol"];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let start = fmu.get_real(&vrs).unwrap();
    assert_eq!(
        fmu.set_real(&[vr("T_in"), vr("Omega")], &[3.0, 0.7]),
        fmi2Status::fmi2OK
    );
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2Status::fmi2OK);
    assert_eq!(unsafe { fmi2_reset(fmu.c) }, fmi2Status::fmi2OK);
    // After reset the instance is in Instantiated: getters are not allowed, so initialise again.
    fmu.initialize();
    assert_eq!(fmu.get_real(&vrs).unwrap(), start);
}

#[test]
fn debug_logging_honours_categories() {
    let fmu = Fmu::new("logging");
    unsafe {
        let unknown = CString::new("logNoSuchThing").unwrap();
        assert_eq!(
            fmi2_set_debug_logging(fmu.c, 1, 1, &unknown.as_ptr()),
            fmi2Status::fmi2Error
        );
        assert!(
            fmu.last_error()
                .contains("unknown log category \"logNoSuchThing\""),
            "{}",
            fmu.last_error()
        );
        // Only logCalls on: fmi2DoStep is logged there, table building (logEvents) is not.
        assert_eq!(
            fmi2_set_debug_logging(fmu.c, 0, 0, null()),
            fmi2Status::fmi2OK
        );
        let calls = CString::new("logCalls").unwrap();
        assert_eq!(
            fmi2_set_debug_logging(fmu.c, 1, 1, &calls.as_ptr()),
            fmi2Status::fmi2OK
        );
    }
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
    let log = fmu.log();
    assert!(
        log.iter()
            .any(|l| l.category == "logCalls" && l.message.starts_with("fmi2DoStep(")),
        "{log:?}"
    );
    assert!(!log.iter().any(|l| l.category == "logEvents"), "{log:?}");
    // All off: no messages, but errors are still reported.
    unsafe {
        assert_eq!(
            fmi2_set_debug_logging(fmu.c, 0, 0, null()),
            fmi2Status::fmi2OK
        )
    };
    fmu.clear_log();
    assert_eq!(fmu.do_step(1e-4, 1e-4), fmi2Status::fmi2OK);
    assert!(fmu.log().is_empty());
    assert_eq!(fmu.do_step(5.0, 1e-4), fmi2Status::fmi2Error);
    assert!(fmu.last_error().contains("does not match the FMU time"));
}
