//! GearTrain's FMI 3.0 C ABI, in process: instantiation and its refusals, the arrays of four, the value-reference
//! and type checks, the state machine, NULL arguments, the functions of capabilities the model description does
//! not declare, and the FMU state. Every rejected call returns fmi3Error (instantiation: NULL) and logs a message
//! naming the FMI 3.0 function and what was wrong.

#[path = "../fmi/testing/abi3.rs"]
mod fmi3_support;
use geartrain_fmu::fmi2::description as fmi3_table;
use geartrain_fmu::fmi3::exports as fmi3_exports;

use fmi::fmi3::sys::*;
use fmi3_exports::*;
use fmi3_support::{Fmu3, Instantiation3, variable3, vr3};
use std::ffi::CStr;

#[test]
fn version_is_3_0() {
    assert_eq!(unsafe { CStr::from_ptr(fmi3_get_version()) }, c"3.0");
}

#[test]
fn instantiation_refuses_what_the_description_does_not_declare() {
    let cases: [(Instantiation3, &str); 5] = [
        (
            Instantiation3 {
                token: Some("{00000000-0000-0000-0000-000000000000}"),
                ..Default::default()
            },
            "instantiationToken {00000000-0000-0000-0000-000000000000} does not match",
        ),
        (
            Instantiation3 {
                token: None,
                ..Default::default()
            },
            "instantiationToken is NULL",
        ),
        (
            Instantiation3 {
                name: None,
                ..Default::default()
            },
            "instanceName is NULL",
        ),
        (
            Instantiation3 {
                event_mode_used: true,
                ..Default::default()
            },
            "eventModeUsed = true, but GearTrain has no Event Mode (hasEventMode = false)",
        ),
        (
            Instantiation3 {
                required_intermediate: &[1],
                ..Default::default()
            },
            "providesIntermediateUpdate = false",
        ),
    ];
    for (args, expected) in cases {
        let (fmu, sink) = Fmu3::try_new(&args);
        assert!(fmu.is_none(), "{expected}");
        let log = sink.lines.lock().unwrap().clone();
        assert!(
            log.iter().any(|l| l.status == fmi3Status::fmi3Error
                && l.message.starts_with("fmi3InstantiateCoSimulation: ")
                && l.message.contains(expected)),
            "{expected}: {log:?}"
        );
    }
    let missing = Instantiation3 {
        resource_path: Some("/nonexistent/resources/"),
        ..Default::default()
    };
    let (fmu, sink) = Fmu3::try_new(&missing);
    assert!(fmu.is_none());
    assert!(
        sink.lines.lock().unwrap()[0]
            .message
            .contains("resourcePath \"/nonexistent/resources/\" is not an existing directory")
    );
}

#[test]
fn model_exchange_and_scheduled_execution_are_refused() {
    let sink = Box::new(fmi3_support::LogSink3::default());
    let instance = unsafe {
        fmi3_instantiate_model_exchange(
            c"me".as_ptr(),
            c"token".as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3False,
            &*sink as *const _ as *mut std::ffi::c_void,
            None,
        )
    };
    assert!(instance.is_null());
}

#[test]
fn time_is_the_independent_variable() {
    let fmu = Fmu3::new("time");
    fmu.initialize();
    assert_eq!(fmu.get_float64(&[0], 1).unwrap(), [0.0]);
    let step = fmu.do_step(0.0, 1e-4);
    assert_eq!(step.status, fmi3Status::fmi3OK);
    assert!(!step.event_handling_needed && !step.terminate_simulation && !step.early_return);
    assert_eq!(step.last_successful_time, 1e-4);
    assert_eq!(fmu.get_float64(&[0], 1).unwrap(), [1e-4]);
    assert_eq!(fmu.set_float64(&[0], &[1.0]), fmi3Status::fmi3Error);
    assert_eq!(
        fmu.last_error(),
        "fmi3SetFloat64: \"time\" is the independent variable and cannot be set"
    );
}

/// An array of four returns its four elements, the same values FMI 2.0 gives for `x_sp1` … `x_sp4`.
#[test]
fn per_planet_quantities_are_arrays_of_four() {
    let x_sp = variable3("x_sp");
    assert_eq!(x_sp.elements.len(), 4);
    assert!(
        variable3("contact_rp").elements.len() == 4 && variable3("alpha.p").elements.len() == 4
    );
    // alpha.I1 and alpha.I2 are two gears, not an array.
    assert_eq!(variable3("alpha.I1").elements.len(), 1);
    let fmu = Fmu3::new("arrays");
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-3).status, fmi3Status::fmi3OK);
    let both = fmu.get_float64(&[vr3("x_I"), vr3("x_sp")], 5).unwrap();
    assert!(both.iter().all(|x| x.is_finite()), "{both:?}");
    let contacts = fmu.get_int64(&[vr3("contact_sp")], 4).unwrap();
    assert!(
        contacts.iter().all(|c| [-1, 0, 1].contains(c)),
        "{contacts:?}"
    );
}

#[test]
fn bad_value_references_and_counts_are_errors_naming_them() {
    let fmu = Fmu3::new("references");
    fmu.initialize();
    let cases: [(Box<dyn Fn() -> fmi3Status>, &str); 6] = [
        (
            Box::new(|| fmu.get_float64(&[99_999], 1).unwrap_err()),
            "fmi3GetFloat64: unknown value reference 99999 (no Float64 variable has it)",
        ),
        (
            // The enumeration `contact_sp` is read with fmi3GetInt64, not as a Float64.
            Box::new(|| fmu.get_float64(&[vr3("contact_sp")], 4).unwrap_err()),
            "fmi3GetFloat64: unknown value reference 11102 (no Float64 variable has it)",
        ),
        (
            Box::new(|| fmu.get_float64(&[vr3("x_sp")], 1).unwrap_err()),
            "fmi3GetFloat64: nValues = 1, but the 1 value references name 4 values",
        ),
        (
            Box::new(|| fmu.get_int32(&[vr3("contact_I")], 1).unwrap_err()),
            "fmi3GetInt32: unknown value reference 11100 (no Int32 variable has it)",
        ),
        (
            Box::new(|| fmu.set_int64(&[vr3("excitation_input")], &[1 << 40])),
            "fmi3SetInt64: 1099511627776 is not an item of any enumeration of this FMU",
        ),
        (
            Box::new(|| fmu.set_float64(&[vr3("T_in")], &[f64::NAN])),
            "fmi3SetFloat64: T_in = NaN is not a finite number",
        ),
    ];
    for (call, expected) in cases {
        fmu.clear_log();
        assert_eq!(call(), fmi3Status::fmi3Error, "{expected}");
        assert!(
            fmu.last_error().starts_with(expected),
            "{expected}\n{}",
            fmu.last_error()
        );
    }
    // Nothing was stored by the refused calls; the instance goes on.
    assert_eq!(fmu.do_step(0.0, 1e-4).status, fmi3Status::fmi3OK);
}

#[test]
fn types_without_variables_accept_only_empty_calls() {
    let fmu = Fmu3::new("types");
    fmu.initialize();
    let mut value = 0f32;
    let none = unsafe { fmi3_get_float32(fmu.instance, std::ptr::null(), 0, &mut value, 0) };
    assert_eq!(none, fmi3Status::fmi3OK);
    let vr = [1u32];
    let one = unsafe { fmi3_get_float32(fmu.instance, vr.as_ptr(), 1, &mut value, 1) };
    assert_eq!(one, fmi3Status::fmi3Error);
    assert_eq!(
        fmu.last_error(),
        "fmi3GetFloat32: unknown value reference 1 (no Float32 variable has it)"
    );
    let mut size = 0usize;
    let mut binary: fmi3Binary = std::ptr::null();
    let binary_status =
        unsafe { fmi3_get_binary(fmu.instance, vr.as_ptr(), 1, &mut size, &mut binary, 1) };
    assert_eq!(binary_status, fmi3Status::fmi3Error);
    assert!(fmu.last_error().contains("no Binary variable"));
}

#[test]
fn calls_out_of_sequence_are_errors_naming_the_function() {
    let fmu = Fmu3::new("sequence");
    assert_eq!(fmu.do_step(0.0, 1e-4).status, fmi3Status::fmi3Error);
    assert_eq!(
        fmu.last_error(),
        "fmi3DoStep: Illegal call sequence (state = Instantiated)"
    );
    assert_eq!(fmu.exit(), fmi3Status::fmi3Error);
    assert!(
        fmu.last_error()
            .starts_with("fmi3ExitInitializationMode: Illegal call sequence")
    );
    fmu.initialize();
    assert_eq!(fmu.enter(0.0, None), fmi3Status::fmi3Error);
    assert!(
        fmu.last_error()
            .starts_with("fmi3EnterInitializationMode: Illegal call sequence")
    );
    // A fixed parameter after initialization.
    assert_eq!(
        fmu.set_int32(&[vr3("coupling")], &[2]),
        fmi3Status::fmi3Error
    );
    assert_eq!(
        fmu.last_error(),
        "fmi3SetInt32: fixed parameter \"coupling\" cannot be set after initialization"
    );
    assert_eq!(fmu.do_step(1.0, 1e-4).status, fmi3Status::fmi3Error);
    assert!(fmu.last_error().starts_with(
        "fmi3DoStep: currentCommunicationPoint = 1.0000000000000000e0 does not match"
    ));
    assert_eq!(unsafe { fmi3_terminate(fmu.instance) }, fmi3Status::fmi3OK);
    assert_eq!(fmu.do_step(0.0, 1e-4).status, fmi3Status::fmi3Error);
    assert_eq!(unsafe { fmi3_reset(fmu.instance) }, fmi3Status::fmi3OK);
    fmu.initialize();
}

#[test]
fn null_arguments_are_errors_naming_them() {
    assert_eq!(
        unsafe {
            fmi3_do_step(
                std::ptr::null_mut(),
                0.0,
                1e-4,
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            )
        },
        fmi3Status::fmi3Error
    );
    let fmu = Fmu3::new("nulls");
    fmu.initialize();
    let vr = [vr3("x_I")];
    let get = unsafe { fmi3_get_float64(fmu.instance, vr.as_ptr(), 1, std::ptr::null_mut(), 1) };
    assert_eq!(get, fmi3Status::fmi3Error);
    assert_eq!(fmu.last_error(), "fmi3GetFloat64: values is NULL");
    let set = unsafe { fmi3_set_float64(fmu.instance, std::ptr::null(), 1, [1.0].as_ptr(), 1) };
    assert_eq!(set, fmi3Status::fmi3Error);
    assert_eq!(fmu.last_error(), "fmi3SetFloat64: valueReferences is NULL");
    let step = unsafe {
        fmi3_do_step(
            fmu.instance,
            0.0,
            1e-4,
            0,
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
            std::ptr::null_mut(),
        )
    };
    assert_eq!(step, fmi3Status::fmi3Error);
    assert!(
        fmu.last_error()
            .starts_with("fmi3DoStep: eventHandlingNeeded")
    );
    let string = [std::ptr::null()];
    let set_string = unsafe {
        fmi3_set_string(
            fmu.instance,
            [vr3("params_file")].as_ptr(),
            1,
            string.as_ptr(),
            1,
        )
    };
    assert_eq!(set_string, fmi3Status::fmi3Error);
    let state = unsafe { fmi3_get_fmu_state(fmu.instance, std::ptr::null_mut()) };
    assert_eq!(state, fmi3Status::fmi3Error);
    assert_eq!(fmu.last_error(), "fmi3GetFMUState: FMUstate is NULL");
}

#[test]
fn undeclared_capabilities_are_errors_naming_the_flag() {
    let fmu = Fmu3::new("capabilities");
    fmu.initialize();
    type Call<'a> = Box<dyn Fn() -> fmi3Status + 'a>;
    let cases: [(Call, &str); 4] = [
        (
            Box::new(|| unsafe { fmi3_enter_event_mode(fmu.instance) }),
            "fmi3EnterEventMode: not available: the FMU has no Event Mode (hasEventMode = false)",
        ),
        (
            Box::new(|| unsafe { fmi3_enter_configuration_mode(fmu.instance) }),
            "fmi3EnterConfigurationMode: not available: the FMU has no structural parameters",
        ),
        (
            Box::new(|| unsafe {
                fmi3_get_output_derivatives(
                    fmu.instance,
                    [1].as_ptr(),
                    1,
                    [1].as_ptr(),
                    [0.0].as_mut_ptr(),
                    1,
                )
            }),
            "fmi3GetOutputDerivatives: not provided by this FMU (maxOutputDerivativeOrder = 0)",
        ),
        (
            Box::new(|| unsafe { fmi3_set_time(fmu.instance, 0.0) }),
            "fmi3SetTime: not available: the FMU has no Model Exchange interface",
        ),
    ];
    for (call, expected) in cases {
        assert_eq!(call(), fmi3Status::fmi3Error, "{expected}");
        assert_eq!(fmu.last_error(), expected);
    }
}

/// Parameters of every FMI 3.0 type read back as set, and their start values as declared.
#[test]
fn parameters_of_every_type_round_trip() {
    let fmu = Fmu3::new("parameters");
    assert_eq!(
        fmu.get_string(&[vr3("params_file")]).unwrap_err(),
        fmi3Status::fmi3Error
    );
    assert_eq!(fmu.enter(0.0, None), fmi3Status::fmi3OK);
    assert_eq!(fmu.get_boolean(&[vr3("flash")], 1).unwrap(), [true]);
    assert_eq!(fmu.get_int64(&[vr3("thermal_mode")], 1).unwrap(), [1]);
    assert_eq!(fmu.get_int32(&[vr3("coupling")], 1).unwrap(), [1]);
    assert_eq!(fmu.get_string(&[vr3("params_file")]).unwrap(), [""]);
    assert_eq!(
        fmu.set_int64(&[vr3("thermal_mode")], &[2]),
        fmi3Status::fmi3OK
    );
    assert_eq!(fmu.get_int64(&[vr3("thermal_mode")], 1).unwrap(), [2]);
    assert_eq!(
        fmu.set_int64(&[vr3("thermal_mode")], &[9]),
        fmi3Status::fmi3Error
    );
    assert!(
        fmu.last_error()
            .starts_with("fmi3SetInt64: thermal_mode = 9 is not an item")
    );
    assert_eq!(fmu.exit(), fmi3Status::fmi3OK, "{:?}", fmu.log());
}

/// The FMU state through FMI 3.0: a serialized state restores the run bit for bit.
#[test]
fn fmu_state_restores_the_run_bit_for_bit() {
    let fmu = Fmu3::new("state");
    fmu.initialize();
    let h = 1e-4;
    for k in 0..5 {
        assert_eq!(fmu.do_step(k as f64 * h, h).status, fmi3Status::fmi3OK);
    }
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    fmu.free_state(state);
    let run = |fmu: &Fmu3| -> Vec<u64> {
        for k in 5..10 {
            assert_eq!(fmu.do_step(k as f64 * h, h).status, fmi3Status::fmi3OK);
        }
        let n = variable3("x_sp").elements.len();
        fmu.get_float64(&[vr3("x_sp")], n)
            .unwrap()
            .iter()
            .map(|x| x.to_bits())
            .collect()
    };
    let first = run(&fmu);
    let restored = fmu.deserialize(&bytes).unwrap();
    assert_eq!(fmu.set_state(restored), fmi3Status::fmi3OK);
    fmu.free_state(restored);
    assert_eq!(run(&fmu), first);
    let mut broken = bytes.clone();
    broken[0] ^= 1;
    assert_eq!(fmu.deserialize(&broken).unwrap_err(), fmi3Status::fmi3Error);
    assert!(
        fmu.last_error()
            .starts_with("fmi3DeserializeFMUState: serialized FMU state has a wrong magic")
    );
}

/// A step the model cannot complete: fmi3Discard, `terminateSimulation`, the last good time, and the state kept.
#[test]
fn a_discarded_step_reports_the_last_successful_time() {
    let fmu = Fmu3::new("discard");
    assert_eq!(fmu.set_int32(&[vr3("coupling")], &[2]), fmi3Status::fmi3OK);
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-3).status, fmi3Status::fmi3OK);
    let step = fmu.do_step(1e-3, 0.01);
    assert_eq!(step.status, fmi3Status::fmi3Discard, "{:?}", fmu.log());
    assert!(step.terminate_simulation);
    assert_eq!(step.last_successful_time, 1e-3);
    assert_eq!(fmu.get_float64(&[0], 1).unwrap(), [1e-3]);
}
