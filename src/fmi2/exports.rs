//! Every FMI 2.0 Co-Simulation function, exported under its C name. Each one is a trampoline: the panic boundary,
//! the NULL checks, one call into [`ModelInstance`]. Ownership rules are in each doc comment.
//!
//! Enumerated C arguments (`fmi2Type`, `fmi2StatusKind`) are received as `c_int`, so that an out-of-range value
//! from an importer is rejected instead of being undefined behaviour.
#![allow(clippy::missing_safety_doc)] // the safety contract of every export is the FMI 2.0 standard

use super::boundary::{
    ArgumentError, MAX_ARRAY_ELEMENTS, MAX_STATE_BYTES, copy_string, dispatch, ffi_boundary,
    try_slice, try_slice_mut,
};
use super::description::{GUID, Kind, MODEL_IDENTIFIER};
use super::instance::{Call, ModelInstance, SavedState};
use super::logger::Logger;
use super::resources::existing_resource_directory;
use super::state::{deserialize, serialize};
use super::status::{Fmi2Error, Fmi2Res, Fmi2Result};
use super::sys::*;
use super::variables::Value;
use std::ffi::{c_char, c_int};

/// Log a NULL-argument error and fail.
fn null_argument(instance: &ModelInstance, call: Call, argument: &str) -> Fmi2Result {
    bad_argument(instance, call, argument, ArgumentError::Null)
}

/// Log why an array or string argument was refused (NULL, too long) and fail.
fn bad_argument(
    instance: &ModelInstance,
    call: Call,
    argument: &str,
    error: ArgumentError,
) -> Fmi2Result {
    instance.error(&format!("{}: {argument} {error}", call.name()))
}

/// `fmi2GetTypesPlatform`: the static string "default".
#[unsafe(export_name = "fmi2GetTypesPlatform")]
pub extern "C" fn fmi2_get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

/// `fmi2GetVersion`: the static string "2.0".
#[unsafe(export_name = "fmi2GetVersion")]
pub extern "C" fn fmi2_get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

/// `fmi2SetDebugLogging`: `nCategories = 0` switches every category; an unknown category is an error.
#[unsafe(export_name = "fmi2SetDebugLogging")]
pub unsafe extern "C" fn fmi2_set_debug_logging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetDebugLogging, |inst| {
            let categories = match try_slice(categories, n_categories, MAX_ARRAY_ELEMENTS) {
                Ok(categories) => categories,
                Err(e) => return bad_argument(inst, Call::SetDebugLogging, "categories", e),
            };
            let mut names = Vec::with_capacity(categories.len());
            for &category in categories {
                match copy_string(category) {
                    Ok(name) => names.push(name),
                    Err(e) => return bad_argument(inst, Call::SetDebugLogging, "a category", e),
                }
            }
            inst.set_debug_logging(logging_on != fmi2False, &names)
        })
    }
}

/// `fmi2Instantiate`: returns a new instance (a `Box`, released by `fmi2FreeInstance`), or NULL after logging why:
/// NULL name/GUID/callbacks, a GUID that is not this model's, `fmi2ModelExchange`, a bad resource location or one
/// whose folder does not exist.
/// All strings are copied.
#[unsafe(export_name = "fmi2Instantiate")]
pub unsafe extern "C" fn fmi2_instantiate(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    ffi_boundary(|| unsafe {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let functions = *functions;
        let name = copy_string(instance_name);
        let logger = Logger::new(
            functions.logger,
            functions.componentEnvironment,
            name.as_deref().unwrap_or(MODEL_IDENTIFIER),
            logging_on != fmi2False,
        );
        let fail = |message: String| {
            logger.log(
                fmi2Status::fmi2Error,
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        let name = match name {
            Ok(name) => name,
            Err(e) => return fail(format!("instanceName {e}")),
        };
        if fmu_type != fmi2Type::fmi2CoSimulation as c_int {
            return fail(format!(
                "fmuType = {fmu_type} is not supported: {MODEL_IDENTIFIER} is a Co-Simulation FMU (fmi2CoSimulation = 1)"
            ));
        }
        match copy_string(fmu_guid) {
            Err(e) => return fail(format!("fmuGUID {e}")),
            Ok(guid) if !ModelInstance::guid_matches(&guid) => {
                return fail(format!(
                    "fmuGUID {guid} does not match this FMU's GUID {GUID}"
                ));
            }
            Ok(_) => {}
        }
        let location = match copy_string(fmu_resource_location) {
            Ok(location) => Some(location),
            Err(ArgumentError::Null) => None,
            Err(e) => return fail(format!("fmuResourceLocation {e}")),
        };
        let resources = match existing_resource_directory(location.as_deref()) {
            Ok(dir) => dir,
            Err(message) => return fail(message),
        };
        match ModelInstance::new(&name, resources, logger) {
            Ok(instance) => Box::into_raw(Box::new(instance)) as fmi2Component,
            Err(message) => {
                // `logger` moved into the failed constructor; report through a fresh one.
                let logger = Logger::new(
                    functions.logger,
                    functions.componentEnvironment,
                    &name,
                    true,
                );
                logger.log(
                    fmi2Status::fmi2Error,
                    &format!("fmi2Instantiate: {message}"),
                );
                std::ptr::null_mut()
            }
        }
    })
}

/// `fmi2FreeInstance`: releases the instance in any state. NULL is fine. Must not be called twice.
#[unsafe(export_name = "fmi2FreeInstance")]
pub unsafe extern "C" fn fmi2_free_instance(c: fmi2Component) {
    ffi_boundary(|| {
        if !c.is_null() {
            // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and is freed once.
            drop(unsafe { Box::from_raw(c as *mut ModelInstance) });
        }
    })
}

/// `fmi2SetupExperiment`: tolerance (the integrator's relative tolerance), start and optional stop time [s].
#[unsafe(export_name = "fmi2SetupExperiment")]
pub unsafe extern "C" fn fmi2_setup_experiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetupExperiment, |inst| {
            inst.setup_experiment(
                (tolerance_defined != fmi2False).then_some(tolerance),
                start_time,
                (stop_time_defined != fmi2False).then_some(stop_time),
            )
        })
    }
}

/// `fmi2EnterInitializationMode`.
#[unsafe(export_name = "fmi2EnterInitializationMode")]
pub unsafe extern "C" fn fmi2_enter_initialization_mode(c: fmi2Component) -> fmi2Status {
    unsafe {
        dispatch(
            c,
            Call::EnterInitializationMode,
            ModelInstance::enter_initialization_mode,
        )
    }
}

/// `fmi2ExitInitializationMode`: builds the model (tables, static solution) from the values set so far.
#[unsafe(export_name = "fmi2ExitInitializationMode")]
pub unsafe extern "C" fn fmi2_exit_initialization_mode(c: fmi2Component) -> fmi2Status {
    unsafe {
        dispatch(
            c,
            Call::ExitInitializationMode,
            ModelInstance::exit_initialization_mode,
        )
    }
}

/// `fmi2Terminate`.
#[unsafe(export_name = "fmi2Terminate")]
pub unsafe extern "C" fn fmi2_terminate(c: fmi2Component) -> fmi2Status {
    unsafe { dispatch(c, Call::Terminate, ModelInstance::terminate) }
}

/// `fmi2Reset`: back to Instantiated with all start values.
#[unsafe(export_name = "fmi2Reset")]
pub unsafe extern "C" fn fmi2_reset(c: fmi2Component) -> fmi2Status {
    unsafe { dispatch(c, Call::Reset, ModelInstance::reset) }
}

/// Generates a getter/setter pair for one FMI type.
macro_rules! get_set {
    ($get_name:literal, $get_fn:ident, $set_name:literal, $set_fn:ident, $ty:ty, $kind:expr, $get_call:expr, $set_call:expr,
     |$v:ident| $to_c:expr, |$x:ident| $from_c:expr) => {
        #[doc = concat!("`", $get_name, "`: `value[k]` receives variable `vr[k]`; written only on success; `nvr = 0` is fine with NULL arrays.")]
        #[unsafe(export_name = $get_name)]
        pub unsafe extern "C" fn $get_fn(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut $ty) -> fmi2Status {
            unsafe {
                dispatch(c, $get_call, |inst| {
                    let (vrs, out) = match (try_slice(vr, nvr, MAX_ARRAY_ELEMENTS), try_slice_mut(value, nvr, MAX_ARRAY_ELEMENTS)) {
                        (Ok(vrs), Ok(out)) => (vrs, out),
                        (Err(e), _) | (_, Err(e)) => return bad_argument(inst, $get_call, "vr or value", e),
                    };
                    inst.get($get_call, $kind, vrs, |k, $v| out[k] = $to_c)
                })
            }
        }

        #[doc = concat!("`", $set_name, "`: every value is checked (known, settable now, finite, in range) before any is stored.")]
        #[unsafe(export_name = $set_name)]
        pub unsafe extern "C" fn $set_fn(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const $ty) -> fmi2Status {
            unsafe {
                dispatch(c, $set_call, |inst| {
                    let (vrs, values) = match (try_slice(vr, nvr, MAX_ARRAY_ELEMENTS), try_slice(value, nvr, MAX_ARRAY_ELEMENTS)) {
                        (Ok(vrs), Ok(values)) => (vrs, values),
                        (Err(e), _) | (_, Err(e)) => return bad_argument(inst, $set_call, "vr or value", e),
                    };
                    inst.set($set_call, $kind, vrs, |k| {
                        let $x = values[k];
                        $from_c
                    })
                })
            }
        }
    };
}

get_set!(
    "fmi2GetReal",
    fmi2_get_real,
    "fmi2SetReal",
    fmi2_set_real,
    fmi2Real,
    Kind::Real,
    Call::GetReal,
    Call::SetReal,
    |v| match v {
        Value::Real(x) => x,
        _ => f64::NAN,
    },
    |x| Value::Real(x)
);
get_set!(
    "fmi2GetInteger",
    fmi2_get_integer,
    "fmi2SetInteger",
    fmi2_set_integer,
    fmi2Integer,
    Kind::Integer,
    Call::GetInteger,
    Call::SetInteger,
    |v| match v {
        Value::Integer(n) => n,
        _ => 0,
    },
    |x| Value::Integer(x)
);
get_set!(
    "fmi2GetBoolean",
    fmi2_get_boolean,
    "fmi2SetBoolean",
    fmi2_set_boolean,
    fmi2Boolean,
    Kind::Boolean,
    Call::GetBoolean,
    Call::SetBoolean,
    |v| match v {
        Value::Boolean(b) => b as fmi2Boolean,
        _ => fmi2False,
    },
    |x| Value::Boolean(x != fmi2False)
);

/// `fmi2GetString`: the returned pointers stay valid until the next call on this instance.
#[unsafe(export_name = "fmi2GetString")]
pub unsafe extern "C" fn fmi2_get_string(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetString, |inst| {
            let (vrs, out) = match (
                try_slice(vr, nvr, MAX_ARRAY_ELEMENTS),
                try_slice_mut(value, nvr, MAX_ARRAY_ELEMENTS),
            ) {
                (Ok(vrs), Ok(out)) => (vrs, out),
                (Err(e), _) | (_, Err(e)) => {
                    return bad_argument(inst, Call::GetString, "vr or value", e);
                }
            };
            let pointers = inst.get_strings(vrs)?;
            out.copy_from_slice(&pointers);
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2SetString`: the strings are copied; a NULL string is an error.
#[unsafe(export_name = "fmi2SetString")]
pub unsafe extern "C" fn fmi2_set_string(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetString, |inst| {
            let (vrs, values) = match (
                try_slice(vr, nvr, MAX_ARRAY_ELEMENTS),
                try_slice(value, nvr, MAX_ARRAY_ELEMENTS),
            ) {
                (Ok(vrs), Ok(values)) => (vrs, values),
                (Err(e), _) | (_, Err(e)) => {
                    return bad_argument(inst, Call::SetString, "vr or value", e);
                }
            };
            let mut strings = Vec::with_capacity(nvr);
            for &s in values {
                match copy_string(s) {
                    Ok(s) => strings.push(s),
                    Err(e) => return bad_argument(inst, Call::SetString, "a string value", e),
                }
            }
            inst.set(Call::SetString, Kind::String, vrs, |k| {
                Value::String(strings[k].clone())
            })
        })
    }
}

/// `fmi2GetFMUstate`: `*state == NULL` allocates a new state (released by `fmi2FreeFMUstate`); otherwise the state
/// it points to (one returned before by this FMU) is overwritten.
#[unsafe(export_name = "fmi2GetFMUstate")]
pub unsafe extern "C" fn fmi2_get_fmu_state(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetFMUstate, |inst| {
            if state.is_null() {
                return null_argument(inst, Call::GetFMUstate, "FMUstate");
            }
            let saved = inst.save();
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(saved)) as fmi2FMUstate;
            } else {
                *(*state as *mut SavedState) = saved;
            }
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2SetFMUstate`: restore a state from `fmi2GetFMUstate` or `fmi2DeSerializeFMUstate`; the state stays owned by
/// the importer.
#[unsafe(export_name = "fmi2SetFMUstate")]
pub unsafe extern "C" fn fmi2_set_fmu_state(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetFMUstate, |inst| {
            if state.is_null() {
                return null_argument(inst, Call::SetFMUstate, "FMUstate");
            }
            inst.restore(&*(state as *const SavedState))
        })
    }
}

/// `fmi2FreeFMUstate`: releases `*state` and sets it to NULL. A NULL `state` or `*state` is a no-op.
#[unsafe(export_name = "fmi2FreeFMUstate")]
pub unsafe extern "C" fn fmi2_free_fmu_state(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::FreeFMUstate, |_| {
            if !state.is_null() && !(*state).is_null() {
                drop(Box::from_raw(*state as *mut SavedState));
                *state = std::ptr::null_mut();
            }
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2SerializedFMUstateSize`: the byte size of the serialized `state`.
#[unsafe(export_name = "fmi2SerializedFMUstateSize")]
pub unsafe extern "C" fn fmi2_serialized_fmu_state_size(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SerializedFMUstateSize, |inst| {
            if state.is_null() || size.is_null() {
                return null_argument(inst, Call::SerializedFMUstateSize, "FMUstate or size");
            }
            *size = serialize(&*(state as *const SavedState)).len();
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2SerializeFMUstate`: writes the blob into the importer's buffer of `size` bytes (at least
/// `fmi2SerializedFMUstateSize`).
#[unsafe(export_name = "fmi2SerializeFMUstate")]
pub unsafe extern "C" fn fmi2_serialize_fmu_state(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SerializeFMUstate, |inst| {
            if state.is_null() {
                return null_argument(inst, Call::SerializeFMUstate, "FMUstate");
            }
            let bytes = serialize(&*(state as *const SavedState));
            if size < bytes.len() {
                return inst.error(&format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes, {} needed",
                    bytes.len()
                ));
            }
            let out = match try_slice_mut(serialized_state as *mut u8, bytes.len(), usize::MAX) {
                Ok(out) => out,
                Err(e) => return bad_argument(inst, Call::SerializeFMUstate, "serializedState", e),
            };
            out.copy_from_slice(&bytes);
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2DeSerializeFMUstate`: reads a blob (checked: magic, version, GUID, lengths, checksum) into a new state
/// owned by the importer (release it with `fmi2FreeFMUstate`).
#[unsafe(export_name = "fmi2DeSerializeFMUstate")]
pub unsafe extern "C" fn fmi2_deserialize_fmu_state(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::DeSerializeFMUstate, |inst| {
            if state.is_null() {
                return null_argument(inst, Call::DeSerializeFMUstate, "FMUstate");
            }
            let bytes = match try_slice(serialized_state as *const u8, size, MAX_STATE_BYTES) {
                Ok(bytes) => bytes,
                Err(e) => {
                    return bad_argument(inst, Call::DeSerializeFMUstate, "serializedState", e);
                }
            };
            match deserialize(bytes) {
                Ok(saved) => {
                    if (*state).is_null() {
                        *state = Box::into_raw(Box::new(saved)) as fmi2FMUstate;
                    } else {
                        *(*state as *mut SavedState) = saved;
                    }
                    Ok(Fmi2Res::OK)
                }
                Err(e) => inst.error(&format!("fmi2DeSerializeFMUstate: {e}")),
            }
        })
    }
}

/// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative` is false).
#[unsafe(export_name = "fmi2GetDirectionalDerivative")]
pub unsafe extern "C" fn fmi2_get_directional_derivative(
    c: fmi2Component,
    _v_unknown_ref: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetDirectionalDerivative, |inst| {
            inst.error("fmi2GetDirectionalDerivative: not provided by this FMU (providesDirectionalDerivative=false)")
        })
    }
}

/// `fmi2SetRealInputDerivatives`: not supported (`canInterpolateInputs` is false; inputs are held).
#[unsafe(export_name = "fmi2SetRealInputDerivatives")]
pub unsafe extern "C" fn fmi2_set_real_input_derivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetRealInputDerivatives, |inst| {
            inst.error("fmi2SetRealInputDerivatives: not supported (canInterpolateInputs=false: inputs are held over a step)")
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: not supported (`maxOutputDerivativeOrder` is 0).
#[unsafe(export_name = "fmi2GetRealOutputDerivatives")]
pub unsafe extern "C" fn fmi2_get_real_output_derivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetRealOutputDerivatives, |inst| {
            inst.error("fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder=0)")
        })
    }
}

/// `fmi2DoStep`: integrates to exactly `currentCommunicationPoint + communicationStepSize` [s] with the inputs held.
/// Returns `fmi2Discard` when the integrator fails (the last good state is kept, see `fmi2GetRealStatus`).
/// `noSetFMUStatePriorToCurrentPoint` is accepted either way (no history is kept).
#[unsafe(export_name = "fmi2DoStep")]
pub unsafe extern "C" fn fmi2_do_step(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::DoStep, |inst| {
            inst.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// `fmi2CancelStep`: only legal while a step is pending, which never happens here (steps are synchronous).
#[unsafe(export_name = "fmi2CancelStep")]
pub unsafe extern "C" fn fmi2_cancel_step(c: fmi2Component) -> fmi2Status {
    unsafe {
        dispatch(c, Call::CancelStep, |inst| {
            inst.error("fmi2CancelStep: no step is pending")
        })
    }
}

/// The answer for a status that this synchronous FMU does not have.
fn no_such_status(inst: &ModelInstance, call: Call, kind: c_int) -> Fmi2Result {
    inst.logger.log(
        fmi2Status::fmi2Discard,
        &format!(
            "{}: status kind {kind} is not available (the FMU runs synchronously)",
            call.name()
        ),
    );
    Err(Fmi2Error::Discard)
}

/// `fmi2GetStatus`: `fmi2DoStepStatus`/`fmi2PendingStatus` exist only for asynchronous FMUs → `fmi2Discard`.
#[unsafe(export_name = "fmi2GetStatus")]
pub unsafe extern "C" fn fmi2_get_status(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetStatus, |inst| {
            if value.is_null() {
                return null_argument(inst, Call::GetStatus, "value");
            }
            no_such_status(inst, Call::GetStatus, kind)
        })
    }
}

/// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: the time [s] up to which the last step succeeded.
#[unsafe(export_name = "fmi2GetRealStatus")]
pub unsafe extern "C" fn fmi2_get_real_status(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetRealStatus, |inst| {
            if value.is_null() {
                return null_argument(inst, Call::GetRealStatus, "value");
            }
            if kind != fmi2StatusKind::fmi2LastSuccessfulTime as c_int {
                return no_such_status(inst, Call::GetRealStatus, kind);
            }
            *value = inst.last_successful_time();
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2GetIntegerStatus`: FMI 2.0 defines no integer status → `fmi2Discard`.
#[unsafe(export_name = "fmi2GetIntegerStatus")]
pub unsafe extern "C" fn fmi2_get_integer_status(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetIntegerStatus, |inst| {
            if value.is_null() {
                return null_argument(inst, Call::GetIntegerStatus, "value");
            }
            no_such_status(inst, Call::GetIntegerStatus, kind)
        })
    }
}

/// `fmi2GetBooleanStatus(fmi2Terminated)`: true when the slave cannot continue (after a discarded step or
/// `fmi2Terminate`).
#[unsafe(export_name = "fmi2GetBooleanStatus")]
pub unsafe extern "C" fn fmi2_get_boolean_status(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetBooleanStatus, |inst| {
            if value.is_null() {
                return null_argument(inst, Call::GetBooleanStatus, "value");
            }
            if kind != fmi2StatusKind::fmi2Terminated as c_int {
                return no_such_status(inst, Call::GetBooleanStatus, kind);
            }
            *value = if inst.terminated() {
                fmi2True
            } else {
                fmi2False
            };
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` exists only for asynchronous FMUs → `fmi2Discard`.
#[unsafe(export_name = "fmi2GetStringStatus")]
pub unsafe extern "C" fn fmi2_get_string_status(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetStringStatus, |inst| {
            if value.is_null() {
                return null_argument(inst, Call::GetStringStatus, "value");
            }
            no_such_status(inst, Call::GetStringStatus, kind)
        })
    }
}
