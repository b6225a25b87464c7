//! Every FMI 2.0 Co-Simulation function, generic over the model. Each one is a trampoline: the panic boundary, the
//! NULL checks, one call into [`ModelInstance`]. Ownership rules are in each doc comment. [`export_fmi2!`] exports
//! them under their C names for one model type.
//!
//! Enumerated C arguments (`fmi2Type`, `fmi2StatusKind`) are received as `c_int`, so that an out-of-range value
//! from an importer is rejected instead of being undefined behaviour.
#![allow(clippy::missing_safety_doc)] // the safety contract of every export is the FMI 2.0 standard

use crate::boundary::{
    ArgumentError, MAX_ARRAY_ELEMENTS, MAX_STATE_BYTES, copy_string, dispatch, ffi_boundary,
    try_slice, try_slice_mut,
};
use crate::description::Kind;
use crate::instance::{Call, ModelInstance, SavedState};
use crate::logger::Logger;
use crate::model::Model;
use crate::resources::existing_resource_directory;
use crate::state::{deserialize, serialize};
use crate::status::{Fmi2Error, Fmi2Res, Fmi2Result};
use crate::sys::*;
use crate::variables::Value;
use std::ffi::{c_char, c_int};

/// Log a NULL-argument error and fail.
fn null_argument<M: Model>(instance: &ModelInstance<M>, call: Call, argument: &str) -> Fmi2Result {
    bad_argument(instance, call, argument, ArgumentError::Null)
}

/// Log why an array or string argument was refused (NULL, too long) and fail.
fn bad_argument<M: Model>(
    instance: &ModelInstance<M>,
    call: Call,
    argument: &str,
    error: ArgumentError,
) -> Fmi2Result {
    instance.error(&format!("{}: {argument} {error}", instance.name_of(call)))
}

/// `fmi2GetTypesPlatform`: the static string "default".
pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

/// `fmi2GetVersion`: the static string "2.0".
pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr()
}

/// `fmi2SetDebugLogging`: `nCategories = 0` switches every category; an unknown category is an error.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetDebugLogging, |inst: &mut ModelInstance<M>| {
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
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: c_int,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let description = M::DESCRIPTION;
    let model_identifier = description.model_identifier;
    ffi_boundary(|| unsafe {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let functions = *functions;
        let name = copy_string(instance_name);
        let new_logger = |name: &str, logging_on: bool| {
            Logger::new(
                functions.logger,
                functions.componentEnvironment,
                name,
                logging_on,
                description.log_categories,
            )
        };
        let logger = new_logger(
            name.as_deref().unwrap_or(model_identifier),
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
                "fmuType = {fmu_type} is not supported: {model_identifier} is a Co-Simulation FMU (fmi2CoSimulation = 1)"
            ));
        }
        match copy_string(fmu_guid) {
            Err(e) => return fail(format!("fmuGUID {e}")),
            Ok(guid) if !ModelInstance::<M>::guid_matches(&guid) => {
                return fail(format!(
                    "fmuGUID {guid} does not match this FMU's GUID {}",
                    description.guid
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
        match ModelInstance::<M>::new(&name, resources, logger) {
            Ok(instance) => Box::into_raw(Box::new(instance)) as fmi2Component,
            Err(message) => {
                // `logger` moved into the failed constructor; report through a fresh one.
                new_logger(&name, true).log(
                    fmi2Status::fmi2Error,
                    &format!("fmi2Instantiate: {message}"),
                );
                std::ptr::null_mut()
            }
        }
    })
}

/// `fmi2FreeInstance`: releases the instance in any state. NULL is fine. Must not be called twice.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    ffi_boundary(|| {
        if !c.is_null() {
            // SAFETY: `c` came from Box::into_raw in fmi2Instantiate and is freed once.
            drop(unsafe { Box::from_raw(c as *mut ModelInstance<M>) });
        }
    })
}

/// `fmi2SetupExperiment`: tolerance (the integrator's relative tolerance), start and optional stop time [s].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetupExperiment, |inst: &mut ModelInstance<M>| {
            inst.setup_experiment(
                (tolerance_defined != fmi2False).then_some(tolerance),
                start_time,
                (stop_time_defined != fmi2False).then_some(stop_time),
            )
        })
    }
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        dispatch(
            c,
            Call::EnterInitializationMode,
            ModelInstance::<M>::enter_initialization_mode,
        )
    }
}

/// `fmi2ExitInitializationMode`: builds the model from the values set so far.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        dispatch(
            c,
            Call::ExitInitializationMode,
            ModelInstance::<M>::exit_initialization_mode,
        )
    }
}

/// `fmi2Terminate`.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { dispatch(c, Call::Terminate, ModelInstance::<M>::terminate) }
}

/// `fmi2Reset`: back to Instantiated with all start values.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { dispatch(c, Call::Reset, ModelInstance::<M>::reset) }
}

/// The getters of one FMI type: `value[k]` receives variable `vr[k]`; written only on success; `nvr = 0` is fine
/// with NULL arrays.
pub unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    call: Call,
    kind: Kind,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    to_c: fn(Value) -> T,
) -> fmi2Status {
    unsafe {
        dispatch(c, call, |inst: &mut ModelInstance<M>| {
            let (vrs, out) = match (
                try_slice(vr, nvr, MAX_ARRAY_ELEMENTS),
                try_slice_mut(value, nvr, MAX_ARRAY_ELEMENTS),
            ) {
                (Ok(vrs), Ok(out)) => (vrs, out),
                (Err(e), _) | (_, Err(e)) => return bad_argument(inst, call, "vr or value", e),
            };
            inst.get(call, kind, vrs, |k, v| out[k] = to_c(v))
        })
    }
}

/// The setters of one FMI type: every value is checked (known, settable now, finite, in range) before any is
/// stored.
pub unsafe fn set_values<M: Model, T: Copy>(
    c: fmi2Component,
    call: Call,
    kind: Kind,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    from_c: fn(T) -> Value,
) -> fmi2Status {
    unsafe {
        dispatch(c, call, |inst: &mut ModelInstance<M>| {
            let (vrs, values) = match (
                try_slice(vr, nvr, MAX_ARRAY_ELEMENTS),
                try_slice(value, nvr, MAX_ARRAY_ELEMENTS),
            ) {
                (Ok(vrs), Ok(values)) => (vrs, values),
                (Err(e), _) | (_, Err(e)) => return bad_argument(inst, call, "vr or value", e),
            };
            inst.set(call, kind, vrs, |k| from_c(values[k]))
        })
    }
}

/// `fmi2GetReal` (a non-Real value cannot occur: the value reference was resolved among the Reals).
pub fn real_to_c(v: Value) -> fmi2Real {
    match v {
        Value::Real(x) => x,
        _ => f64::NAN,
    }
}

/// `fmi2GetInteger` (Integer and Enumeration variables).
pub fn integer_to_c(v: Value) -> fmi2Integer {
    match v {
        Value::Integer(n) => n,
        _ => 0,
    }
}

/// `fmi2GetBoolean`.
pub fn boolean_to_c(v: Value) -> fmi2Boolean {
    match v {
        Value::Boolean(b) => b as fmi2Boolean,
        _ => fmi2False,
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next call on this instance.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetString, |inst: &mut ModelInstance<M>| {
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
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetString, |inst: &mut ModelInstance<M>| {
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

/// `fmi2SetRealInputDerivatives`: `value[k]` is the derivative of order `order[k]` of input `vr[k]`; every entry is
/// checked before any is stored; `nvr = 0` is fine with NULL arrays.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let call = Call::SetRealInputDerivatives;
    unsafe {
        dispatch(c, call, |inst: &mut ModelInstance<M>| {
            let (vrs, orders, values) = match (
                try_slice(vr, nvr, MAX_ARRAY_ELEMENTS),
                try_slice(order, nvr, MAX_ARRAY_ELEMENTS),
                try_slice(value, nvr, MAX_ARRAY_ELEMENTS),
            ) {
                (Ok(vrs), Ok(orders), Ok(values)) => (vrs, orders, values),
                (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => {
                    return bad_argument(inst, call, "vr, order or value", e);
                }
            };
            inst.set_input_derivatives(vrs, orders, values)
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: `value[k]` receives the derivative of order `order[k]` of output `vr[k]`; written
/// only on success; `nvr = 0` is fine with NULL arrays.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let call = Call::GetRealOutputDerivatives;
    unsafe {
        dispatch(c, call, |inst: &mut ModelInstance<M>| {
            let (vrs, orders, out) = match (
                try_slice(vr, nvr, MAX_ARRAY_ELEMENTS),
                try_slice(order, nvr, MAX_ARRAY_ELEMENTS),
                try_slice_mut(value, nvr, MAX_ARRAY_ELEMENTS),
            ) {
                (Ok(vrs), Ok(orders), Ok(out)) => (vrs, orders, out),
                (Err(e), _, _) | (_, Err(e), _) | (_, _, Err(e)) => {
                    return bad_argument(inst, call, "vr, order or value", e);
                }
            };
            inst.get_output_derivatives(vrs, orders, out)
        })
    }
}

/// Store a saved state into `*state`: a new `Box` when `*state` is NULL, otherwise over the state it points to
/// (one returned before by this FMU).
unsafe fn put_state<M: Model>(state: *mut fmi2FMUstate, saved: SavedState<M>) {
    unsafe {
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(saved)) as fmi2FMUstate;
        } else {
            *(*state as *mut SavedState<M>) = saved;
        }
    }
}

/// `fmi2GetFMUstate`: `*state == NULL` allocates a new state (released by `fmi2FreeFMUstate`); otherwise the state
/// it points to (one returned before by this FMU) is overwritten.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetFMUstate, |inst: &mut ModelInstance<M>| {
            if state.is_null() {
                return null_argument(inst, Call::GetFMUstate, "FMUstate");
            }
            put_state(state, inst.save());
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2SetFMUstate`: restore a state from `fmi2GetFMUstate` or `fmi2DeSerializeFMUstate`; the state stays owned by
/// the importer.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SetFMUstate, |inst: &mut ModelInstance<M>| {
            if state.is_null() {
                return null_argument(inst, Call::SetFMUstate, "FMUstate");
            }
            inst.restore(&*(state as *const SavedState<M>))
        })
    }
}

/// `fmi2FreeFMUstate`: releases `*state` and sets it to NULL. A NULL `state` or `*state` is a no-op.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        dispatch(c, Call::FreeFMUstate, |_: &mut ModelInstance<M>| {
            if !state.is_null() && !(*state).is_null() {
                drop(Box::from_raw(*state as *mut SavedState<M>));
                *state = std::ptr::null_mut();
            }
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi2SerializedFMUstateSize`: the byte size of the serialized `state`.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        dispatch(
            c,
            Call::SerializedFMUstateSize,
            |inst: &mut ModelInstance<M>| {
                if state.is_null() || size.is_null() {
                    return null_argument(inst, Call::SerializedFMUstateSize, "FMUstate or size");
                }
                *size = serialize(&*(state as *const SavedState<M>)).len();
                Ok(Fmi2Res::OK)
            },
        )
    }
}

/// `fmi2SerializeFMUstate`: writes the blob into the importer's buffer of `size` bytes (at least
/// `fmi2SerializedFMUstateSize`).
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::SerializeFMUstate, |inst: &mut ModelInstance<M>| {
            if state.is_null() {
                return null_argument(inst, Call::SerializeFMUstate, "FMUstate");
            }
            let bytes = serialize(&*(state as *const SavedState<M>));
            if size < bytes.len() {
                return inst.error(&format!(
                    "{}: buffer of {size} bytes, {} needed",
                    inst.name_of(Call::SerializeFMUstate),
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
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        dispatch(
            c,
            Call::DeSerializeFMUstate,
            |inst: &mut ModelInstance<M>| {
                if state.is_null() {
                    return null_argument(inst, Call::DeSerializeFMUstate, "FMUstate");
                }
                let bytes = match try_slice(serialized_state as *const u8, size, MAX_STATE_BYTES) {
                    Ok(bytes) => bytes,
                    Err(e) => {
                        return bad_argument(inst, Call::DeSerializeFMUstate, "serializedState", e);
                    }
                };
                match deserialize::<M>(bytes) {
                    Ok(saved) => {
                        put_state(state, saved);
                        Ok(Fmi2Res::OK)
                    }
                    Err(e) => {
                        inst.error(&format!("{}: {e}", inst.name_of(Call::DeSerializeFMUstate)))
                    }
                }
            },
        )
    }
}

/// A function this FMU does not provide: an error naming the capability flag that says so.
pub unsafe fn unsupported<M: Model>(c: fmi2Component, call: Call, reason: &str) -> fmi2Status {
    unsafe {
        dispatch(c, call, |inst: &mut ModelInstance<M>| {
            inst.error(&format!("{}: {reason}", call.name()))
        })
    }
}

/// `fmi2DoStep`: integrates to exactly `currentCommunicationPoint + communicationStepSize` [s] with the inputs held.
/// Returns `fmi2Discard` when the model cannot complete the step (the last good state is kept, see
/// `fmi2GetRealStatus`). `noSetFMUStatePriorToCurrentPoint` is accepted either way (no history is kept).
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::DoStep, |inst: &mut ModelInstance<M>| {
            inst.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// The answer for a status that this synchronous FMU does not have.
fn no_such_status<M: Model>(inst: &ModelInstance<M>, call: Call, kind: c_int) -> Fmi2Result {
    inst.logger.log(
        fmi2Status::fmi2Discard,
        &format!(
            "{}: status kind {kind} is not available (the FMU runs synchronously)",
            call.name()
        ),
    );
    Err(Fmi2Error::Discard)
}

/// `fmi2GetStatus`, `fmi2GetIntegerStatus`, `fmi2GetStringStatus`: `fmi2DoStepStatus`/`fmi2PendingStatus` exist
/// only for asynchronous FMUs, and FMI 2.0 defines no integer status → `fmi2Discard`.
pub unsafe fn get_unavailable_status<M: Model, T>(
    c: fmi2Component,
    call: Call,
    kind: c_int,
    value: *mut T,
) -> fmi2Status {
    unsafe {
        dispatch(c, call, |inst: &mut ModelInstance<M>| {
            if value.is_null() {
                return null_argument(inst, call, "value");
            }
            no_such_status(inst, call, kind)
        })
    }
}

/// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: the time [s] up to which the last step succeeded.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetRealStatus, |inst: &mut ModelInstance<M>| {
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

/// `fmi2GetBooleanStatus(fmi2Terminated)`: true when the slave cannot continue (after a discarded step or
/// `fmi2Terminate`).
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        dispatch(c, Call::GetBooleanStatus, |inst: &mut ModelInstance<M>| {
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

/// Exports the 34 FMI 2.0 Co-Simulation functions under their C names for one model type, as `extern "C"`
/// trampolines into the generic functions of [`fmi::exports`](crate::exports). Invoke it once per cdylib:
///
/// ```ignore
/// fmi::export_fmi2!(crate::slave::GearTrainSlave);
/// ```
///
/// The Rust names (`fmi2_do_step`, …) stay callable from Rust, for in-process ABI tests.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        use ::std::ffi::{c_char, c_int};
        use $crate::description::Kind as __Kind;
        use $crate::exports as __fmi_exports;
        use $crate::instance::Call as __Call;
        use $crate::sys::*;

        /// `fmi2GetTypesPlatform`: the static string "default".
        #[unsafe(export_name = "fmi2GetTypesPlatform")]
        pub extern "C" fn fmi2_get_types_platform() -> *const c_char {
            __fmi_exports::get_types_platform()
        }

        /// `fmi2GetVersion`: the static string "2.0".
        #[unsafe(export_name = "fmi2GetVersion")]
        pub extern "C" fn fmi2_get_version() -> *const c_char {
            __fmi_exports::get_version()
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
                __fmi_exports::set_debug_logging::<$model>(c, logging_on, n_categories, categories)
            }
        }

        /// `fmi2Instantiate`: a new instance (released by `fmi2FreeInstance`) or NULL after logging why. All
        /// strings are copied.
        #[unsafe(export_name = "fmi2Instantiate")]
        pub unsafe extern "C" fn fmi2_instantiate(
            instance_name: fmi2String,
            fmu_type: c_int,
            fmu_guid: fmi2String,
            fmu_resource_location: fmi2String,
            functions: *const fmi2CallbackFunctions,
            visible: fmi2Boolean,
            logging_on: fmi2Boolean,
        ) -> fmi2Component {
            unsafe {
                __fmi_exports::instantiate::<$model>(
                    instance_name,
                    fmu_type,
                    fmu_guid,
                    fmu_resource_location,
                    functions,
                    visible,
                    logging_on,
                )
            }
        }

        /// `fmi2FreeInstance`: releases the instance in any state. NULL is fine. Must not be called twice.
        #[unsafe(export_name = "fmi2FreeInstance")]
        pub unsafe extern "C" fn fmi2_free_instance(c: fmi2Component) {
            unsafe { __fmi_exports::free_instance::<$model>(c) }
        }

        /// `fmi2SetupExperiment`: tolerance, start and optional stop time [s].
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
                __fmi_exports::setup_experiment::<$model>(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }

        /// `fmi2EnterInitializationMode`.
        #[unsafe(export_name = "fmi2EnterInitializationMode")]
        pub unsafe extern "C" fn fmi2_enter_initialization_mode(c: fmi2Component) -> fmi2Status {
            unsafe { __fmi_exports::enter_initialization_mode::<$model>(c) }
        }

        /// `fmi2ExitInitializationMode`: builds the model from the values set so far.
        #[unsafe(export_name = "fmi2ExitInitializationMode")]
        pub unsafe extern "C" fn fmi2_exit_initialization_mode(c: fmi2Component) -> fmi2Status {
            unsafe { __fmi_exports::exit_initialization_mode::<$model>(c) }
        }

        /// `fmi2Terminate`.
        #[unsafe(export_name = "fmi2Terminate")]
        pub unsafe extern "C" fn fmi2_terminate(c: fmi2Component) -> fmi2Status {
            unsafe { __fmi_exports::terminate::<$model>(c) }
        }

        /// `fmi2Reset`: back to Instantiated with all start values.
        #[unsafe(export_name = "fmi2Reset")]
        pub unsafe extern "C" fn fmi2_reset(c: fmi2Component) -> fmi2Status {
            unsafe { __fmi_exports::reset::<$model>(c) }
        }

        /// `fmi2GetReal`: `value[k]` receives variable `vr[k]`; written only on success.
        #[unsafe(export_name = "fmi2GetReal")]
        pub unsafe extern "C" fn fmi2_get_real(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::get_values::<$model, _>(
                    c,
                    __Call::GetReal,
                    __Kind::Real,
                    vr,
                    nvr,
                    value,
                    __fmi_exports::real_to_c,
                )
            }
        }

        /// `fmi2GetInteger` (Integer and Enumeration variables).
        #[unsafe(export_name = "fmi2GetInteger")]
        pub unsafe extern "C" fn fmi2_get_integer(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Integer,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::get_values::<$model, _>(
                    c,
                    __Call::GetInteger,
                    __Kind::Integer,
                    vr,
                    nvr,
                    value,
                    __fmi_exports::integer_to_c,
                )
            }
        }

        /// `fmi2GetBoolean`.
        #[unsafe(export_name = "fmi2GetBoolean")]
        pub unsafe extern "C" fn fmi2_get_boolean(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2Boolean,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::get_values::<$model, _>(
                    c,
                    __Call::GetBoolean,
                    __Kind::Boolean,
                    vr,
                    nvr,
                    value,
                    __fmi_exports::boolean_to_c,
                )
            }
        }

        /// `fmi2GetString`: the returned pointers stay valid until the next call on this instance.
        #[unsafe(export_name = "fmi2GetString")]
        pub unsafe extern "C" fn fmi2_get_string(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut fmi2String,
        ) -> fmi2Status {
            unsafe { __fmi_exports::get_string::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2SetReal`: every value is checked (known, settable now, finite, in range) before any is stored.
        #[unsafe(export_name = "fmi2SetReal")]
        pub unsafe extern "C" fn fmi2_set_real(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Real,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::set_values::<$model, _>(
                    c,
                    __Call::SetReal,
                    __Kind::Real,
                    vr,
                    nvr,
                    value,
                    $crate::variables::Value::Real,
                )
            }
        }

        /// `fmi2SetInteger`: the same checks; an Enumeration value must be one of its items.
        #[unsafe(export_name = "fmi2SetInteger")]
        pub unsafe extern "C" fn fmi2_set_integer(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Integer,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::set_values::<$model, _>(
                    c,
                    __Call::SetInteger,
                    __Kind::Integer,
                    vr,
                    nvr,
                    value,
                    $crate::variables::Value::Integer,
                )
            }
        }

        /// `fmi2SetBoolean`.
        #[unsafe(export_name = "fmi2SetBoolean")]
        pub unsafe extern "C" fn fmi2_set_boolean(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const fmi2Boolean,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::set_values::<$model, _>(
                    c,
                    __Call::SetBoolean,
                    __Kind::Boolean,
                    vr,
                    nvr,
                    value,
                    |b| $crate::variables::Value::Boolean(b != fmi2False),
                )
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
            unsafe { __fmi_exports::set_string::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2GetFMUstate`: `*state == NULL` allocates a new state (released by `fmi2FreeFMUstate`).
        #[unsafe(export_name = "fmi2GetFMUstate")]
        pub unsafe extern "C" fn fmi2_get_fmu_state(
            c: fmi2Component,
            state: *mut fmi2FMUstate,
        ) -> fmi2Status {
            unsafe { __fmi_exports::get_fmu_state::<$model>(c, state) }
        }

        /// `fmi2SetFMUstate`: the state stays owned by the importer.
        #[unsafe(export_name = "fmi2SetFMUstate")]
        pub unsafe extern "C" fn fmi2_set_fmu_state(
            c: fmi2Component,
            state: fmi2FMUstate,
        ) -> fmi2Status {
            unsafe { __fmi_exports::set_fmu_state::<$model>(c, state) }
        }

        /// `fmi2FreeFMUstate`: releases `*state` and sets it to NULL; NULL is a no-op.
        #[unsafe(export_name = "fmi2FreeFMUstate")]
        pub unsafe extern "C" fn fmi2_free_fmu_state(
            c: fmi2Component,
            state: *mut fmi2FMUstate,
        ) -> fmi2Status {
            unsafe { __fmi_exports::free_fmu_state::<$model>(c, state) }
        }

        /// `fmi2SerializedFMUstateSize`.
        #[unsafe(export_name = "fmi2SerializedFMUstateSize")]
        pub unsafe extern "C" fn fmi2_serialized_fmu_state_size(
            c: fmi2Component,
            state: fmi2FMUstate,
            size: *mut usize,
        ) -> fmi2Status {
            unsafe { __fmi_exports::serialized_fmu_state_size::<$model>(c, state, size) }
        }

        /// `fmi2SerializeFMUstate`: into the importer's buffer of `size` bytes.
        #[unsafe(export_name = "fmi2SerializeFMUstate")]
        pub unsafe extern "C" fn fmi2_serialize_fmu_state(
            c: fmi2Component,
            state: fmi2FMUstate,
            serialized_state: *mut fmi2Byte,
            size: usize,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::serialize_fmu_state::<$model>(c, state, serialized_state, size)
            }
        }

        /// `fmi2DeSerializeFMUstate`: a checked blob into a new state owned by the importer.
        #[unsafe(export_name = "fmi2DeSerializeFMUstate")]
        pub unsafe extern "C" fn fmi2_deserialize_fmu_state(
            c: fmi2Component,
            serialized_state: *const fmi2Byte,
            size: usize,
            state: *mut fmi2FMUstate,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::deserialize_fmu_state::<$model>(c, serialized_state, size, state)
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
                __fmi_exports::unsupported::<$model>(
                    c,
                    __Call::GetDirectionalDerivative,
                    "not provided by this FMU (providesDirectionalDerivative=false)",
                )
            }
        }

        /// `fmi2SetRealInputDerivatives`: the derivatives of continuous inputs (with `canInterpolateInputs`).
        #[unsafe(export_name = "fmi2SetRealInputDerivatives")]
        pub unsafe extern "C" fn fmi2_set_real_input_derivatives(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            order: *const fmi2Integer,
            value: *const fmi2Real,
        ) -> fmi2Status {
            unsafe { __fmi_exports::set_real_input_derivatives::<$model>(c, vr, nvr, order, value) }
        }

        /// `fmi2GetRealOutputDerivatives`: time derivatives of outputs (up to `maxOutputDerivativeOrder`).
        #[unsafe(export_name = "fmi2GetRealOutputDerivatives")]
        pub unsafe extern "C" fn fmi2_get_real_output_derivatives(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            order: *const fmi2Integer,
            value: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::get_real_output_derivatives::<$model>(c, vr, nvr, order, value)
            }
        }

        /// `fmi2DoStep`: to exactly `currentCommunicationPoint + communicationStepSize` [s], inputs held;
        /// `fmi2Discard` keeps the last good state.
        #[unsafe(export_name = "fmi2DoStep")]
        pub unsafe extern "C" fn fmi2_do_step(
            c: fmi2Component,
            current_communication_point: fmi2Real,
            communication_step_size: fmi2Real,
            _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::do_step::<$model>(
                    c,
                    current_communication_point,
                    communication_step_size,
                )
            }
        }

        /// `fmi2CancelStep`: only legal while a step is pending, which never happens here (steps are synchronous).
        #[unsafe(export_name = "fmi2CancelStep")]
        pub unsafe extern "C" fn fmi2_cancel_step(c: fmi2Component) -> fmi2Status {
            unsafe {
                __fmi_exports::unsupported::<$model>(c, __Call::CancelStep, "no step is pending")
            }
        }

        /// `fmi2GetStatus`: only for asynchronous FMUs → `fmi2Discard`.
        #[unsafe(export_name = "fmi2GetStatus")]
        pub unsafe extern "C" fn fmi2_get_status(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2Status,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::get_unavailable_status::<$model, _>(
                    c,
                    __Call::GetStatus,
                    kind,
                    value,
                )
            }
        }

        /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: the time [s] up to which the last step succeeded.
        #[unsafe(export_name = "fmi2GetRealStatus")]
        pub unsafe extern "C" fn fmi2_get_real_status(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2Real,
        ) -> fmi2Status {
            unsafe { __fmi_exports::get_real_status::<$model>(c, kind, value) }
        }

        /// `fmi2GetIntegerStatus`: FMI 2.0 defines no integer status → `fmi2Discard`.
        #[unsafe(export_name = "fmi2GetIntegerStatus")]
        pub unsafe extern "C" fn fmi2_get_integer_status(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2Integer,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::get_unavailable_status::<$model, _>(
                    c,
                    __Call::GetIntegerStatus,
                    kind,
                    value,
                )
            }
        }

        /// `fmi2GetBooleanStatus(fmi2Terminated)`: true after a discarded step or `fmi2Terminate`.
        #[unsafe(export_name = "fmi2GetBooleanStatus")]
        pub unsafe extern "C" fn fmi2_get_boolean_status(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2Boolean,
        ) -> fmi2Status {
            unsafe { __fmi_exports::get_boolean_status::<$model>(c, kind, value) }
        }

        /// `fmi2GetStringStatus`: only for asynchronous FMUs → `fmi2Discard`.
        #[unsafe(export_name = "fmi2GetStringStatus")]
        pub unsafe extern "C" fn fmi2_get_string_status(
            c: fmi2Component,
            kind: c_int,
            value: *mut fmi2String,
        ) -> fmi2Status {
            unsafe {
                __fmi_exports::get_unavailable_status::<$model, _>(
                    c,
                    __Call::GetStringStatus,
                    kind,
                    value,
                )
            }
        }
    };
}
