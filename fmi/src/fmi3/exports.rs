//! Every FMI 3.0 Co-Simulation function, generic over the model, on the instance of the FMI 2.0 layer: each one
//! checks its arguments, translates FMI 3.0 value references into the FMI 2.0 variables of the table
//! ([`Fmi3Description`]) and calls [`ModelInstance`], whose messages then name the FMI 3.0 functions. What the
//! description does not declare (Event Mode, clocks, Model Exchange, Scheduled Execution, directional derivatives,
//! configuration mode) answers `fmi3Error` with a log naming the capability.
#![allow(clippy::missing_safety_doc)] // the safety contract of every export is the FMI 3.0 standard
#![allow(clippy::too_many_arguments)] // the C signatures of FMI 3.0

use super::description::{Fmi3Description, Fmi3Type};
use super::sys::*;
use crate::boundary::{
    ArgumentError, MAX_ARRAY_ELEMENTS, ReturnOnPanic, copy_string, dispatch, ffi_boundary,
    try_slice, try_slice_mut,
};
use crate::description::Kind;
use crate::instance::{Call, ModelInstance};
use crate::logger::Logger;
use crate::model::Model;
use crate::status::{Fmi2Error, Fmi2Res, Fmi2Result};
use crate::sys::{fmi2Boolean, fmi2FMUstate, fmi2Status};
use crate::variables::Value;
use std::ffi::c_char;
use std::path::PathBuf;

impl ReturnOnPanic for fmi3Status {
    fn on_panic() -> Self {
        fmi3Status::fmi3Error
    }
}

/// The layer's dispatch (NULL instance, state mask of `call`, panic boundary), answering in FMI 3.0 codes.
unsafe fn run<M: Model>(
    c: fmi3Instance,
    call: Call,
    body: impl FnOnce(&mut ModelInstance<M>) -> Fmi2Result,
) -> fmi3Status {
    fmi3Status::from(unsafe { dispatch(c, call, body) })
}

/// An FMI 2.0 status of a reused generic function, in FMI 3.0 codes.
fn status(status: fmi2Status) -> fmi3Status {
    fmi3Status::from(status)
}

fn bad_argument<M: Model>(
    instance: &ModelInstance<M>,
    function: &str,
    argument: &str,
    error: ArgumentError,
) -> Fmi2Result {
    instance.error(&format!("{function}: {argument} {error}"))
}

/// `fmi3GetVersion`: the static string "3.0".
pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr()
}

/// `fmi3SetDebugLogging`: as `fmi2SetDebugLogging`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    status(unsafe {
        crate::exports::set_debug_logging::<M>(
            c,
            fmi2Boolean::from(logging_on != fmi3False),
            n_categories,
            categories,
        )
    })
}

/// The arguments of `fmi3InstantiateCoSimulation` that this FMU checks.
pub struct Instantiation {
    pub instance_name: fmi3String,
    pub instantiation_token: fmi3String,
    pub resource_path: fmi3String,
    pub logging_on: fmi3Boolean,
    pub event_mode_used: fmi3Boolean,
    pub n_required_intermediate_variables: usize,
    pub instance_environment: fmi3InstanceEnvironment,
    pub log_message: fmi3LogMessageCallback,
}

/// `resourcePath`: an absolute directory path (with a trailing separator), NULL or empty when the importer has
/// none; a folder that does not exist is refused, as FMI 2.0's resource location is.
fn resource_directory(path: Option<&str>) -> Result<Option<PathBuf>, String> {
    let Some(path) = path.map(str::trim).filter(|p| !p.is_empty()) else {
        return Ok(None);
    };
    let directory = PathBuf::from(path);
    if !directory.is_absolute() {
        return Err(format!("resourcePath \"{path}\" is not an absolute path"));
    }
    if !directory.is_dir() {
        return Err(format!(
            "resourcePath \"{path}\" is not an existing directory"
        ));
    }
    Ok(Some(directory))
}

/// `fmi3InstantiateCoSimulation`: a new instance (a `Box`, released by `fmi3FreeInstance`), or NULL after logging
/// why: a NULL name or token, a token that is not this model's, `eventModeUsed` (this FMU has no Event Mode:
/// `hasEventMode = false`), required intermediate variables (`providesIntermediateUpdate = false`), a resource
/// path that is not an existing directory. `earlyReturnAllowed` needs nothing: a step never returns early. All
/// strings are copied.
pub unsafe fn instantiate_co_simulation<M: Model>(
    table: &'static Fmi3Description,
    arguments: Instantiation,
) -> fmi3Instance {
    let description = M::DESCRIPTION;
    let model_identifier = description.model_identifier;
    ffi_boundary(|| unsafe {
        let name = copy_string(arguments.instance_name);
        let new_logger = |name: &str, logging_on: bool| {
            Logger::new_fmi3(
                arguments.log_message,
                arguments.instance_environment,
                name,
                logging_on,
                description.log_categories,
            )
        };
        let logger = new_logger(
            name.as_deref().unwrap_or(model_identifier),
            arguments.logging_on != fmi3False,
        );
        let fail = |message: String| {
            logger.log(
                fmi2Status::fmi2Error,
                &format!("fmi3InstantiateCoSimulation: {message}"),
            );
            std::ptr::null_mut()
        };
        let name = match name {
            Ok(name) => name,
            Err(e) => return fail(format!("instanceName {e}")),
        };
        match copy_string(arguments.instantiation_token) {
            Err(e) => return fail(format!("instantiationToken {e}")),
            Ok(token) if token != table.instantiation_token => {
                return fail(format!(
                    "instantiationToken {token} does not match this FMU's instantiationToken {}",
                    table.instantiation_token
                ));
            }
            Ok(_) => {}
        }
        if arguments.event_mode_used != fmi3False {
            return fail(format!(
                "eventModeUsed = true, but {model_identifier} has no Event Mode (hasEventMode = false)"
            ));
        }
        if arguments.n_required_intermediate_variables > 0 {
            return fail(format!(
                "nRequiredIntermediateVariables = {}, but {model_identifier} provides no intermediate update \
                 (providesIntermediateUpdate = false)",
                arguments.n_required_intermediate_variables
            ));
        }
        let path = match copy_string(arguments.resource_path) {
            Ok(path) => Some(path),
            Err(ArgumentError::Null) => None,
            Err(e) => return fail(format!("resourcePath {e}")),
        };
        let resources = match resource_directory(path.as_deref()) {
            Ok(dir) => dir,
            Err(message) => return fail(message),
        };
        match ModelInstance::<M>::new(&name, resources, logger) {
            Ok(instance) => Box::into_raw(Box::new(instance)) as fmi3Instance,
            Err(message) => {
                new_logger(&name, true).log(
                    fmi2Status::fmi2Error,
                    &format!("fmi3InstantiateCoSimulation: {message}"),
                );
                std::ptr::null_mut()
            }
        }
    })
}

/// `fmi3InstantiateModelExchange`, `fmi3InstantiateScheduledExecution`: NULL, after logging that this FMU is a
/// Co-Simulation FMU only.
pub unsafe fn instantiate_other<M: Model>(
    function: &str,
    instance_name: fmi3String,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let description = M::DESCRIPTION;
    ffi_boundary(|| {
        let name = unsafe { copy_string(instance_name) }
            .unwrap_or_else(|_| description.model_identifier.to_string());
        Logger::new_fmi3(
            log_message,
            instance_environment,
            &name,
            true,
            description.log_categories,
        )
        .log(
            fmi2Status::fmi2Error,
            &format!(
                "{function}: {} is a Co-Simulation FMU only (use fmi3InstantiateCoSimulation)",
                description.model_identifier
            ),
        );
        std::ptr::null_mut()
    })
}

/// `fmi3FreeInstance`: releases the instance in any state; NULL is fine.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    unsafe { crate::exports::free_instance::<M>(c) }
}

/// `fmi3EnterInitializationMode`: the experiment (the values FMI 2.0 passes to `fmi2SetupExperiment`: tolerance,
/// start and optional stop time [s]), then Initialization Mode.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    unsafe {
        run(
            c,
            Call::EnterInitializationMode,
            |inst: &mut ModelInstance<M>| {
                inst.setup_experiment(
                    (tolerance_defined != fmi3False).then_some(tolerance),
                    start_time,
                    (stop_time_defined != fmi3False).then_some(stop_time),
                )?;
                inst.enter_initialization_mode()
            },
        )
    }
}

/// `fmi3ExitInitializationMode`: builds the model from the values set so far; the instance is then in Step Mode.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    status(unsafe { crate::exports::exit_initialization_mode::<M>(c) })
}

/// `fmi3Terminate`.
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    status(unsafe { crate::exports::terminate::<M>(c) })
}

/// `fmi3Reset`: back to Instantiated with all start values.
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    status(unsafe { crate::exports::reset::<M>(c) })
}

/// One element named by an FMI 3.0 value reference.
#[derive(Clone, Copy)]
enum Element {
    /// The independent variable: the FMU time.
    Time,
    /// An FMI 2.0 variable of the table.
    Variable(u32),
}

/// The FMI 2.0 accessor of an FMI 3.0 type.
fn accessor(fmi3_type: Fmi3Type) -> Kind {
    match fmi3_type {
        Fmi3Type::Float64 => Kind::Real,
        Fmi3Type::Int32 | Fmi3Type::Enumeration => Kind::Integer,
        Fmi3Type::Boolean => Kind::Boolean,
        Fmi3Type::String => Kind::String,
    }
}

/// The elements of `vrs`, in order, all of `fmi3_type`, `n_values` in all; `Err` logs the first bad value
/// reference or the count that does not match. With `settable`, the independent variable is refused.
fn resolve<M: Model>(
    inst: &ModelInstance<M>,
    table: &Fmi3Description,
    call: Call,
    fmi3_type: Fmi3Type,
    vrs: &[u32],
    n_values: usize,
    settable: bool,
) -> Result<Vec<Element>, Fmi2Error> {
    let function = inst.name_of(call);
    let mut elements = Vec::with_capacity(n_values.min(MAX_ARRAY_ELEMENTS));
    for &vr in vrs {
        let variable = match table.find(vr) {
            Some(v) if v.fmi3_type == fmi3_type => v,
            _ => {
                return inst.error(&format!(
                    "{function}: unknown value reference {vr} (no {fmi3_type:?} variable has it)"
                ));
            }
        };
        if variable.independent {
            if settable {
                return inst.error(&format!(
                    "{function}: \"{}\" is the independent variable and cannot be set",
                    variable.name
                ));
            }
            elements.push(Element::Time);
        } else {
            elements.extend(variable.elements.iter().map(|&e| Element::Variable(e)));
        }
    }
    if elements.len() != n_values {
        return inst.error(&format!(
            "{function}: nValues = {n_values}, but the {} value references name {} values",
            vrs.len(),
            elements.len()
        ));
    }
    Ok(elements)
}

/// The FMI 2.0 value references among `elements`.
fn variables(elements: &[Element]) -> Vec<u32> {
    elements
        .iter()
        .filter_map(|e| match e {
            Element::Variable(vr) => Some(*vr),
            Element::Time => None,
        })
        .collect()
}

/// The getter of one FMI 3.0 type: `values` receives the elements of `vr[0]`, then of `vr[1]`, …; written only on
/// success; `nvr = 0` is fine with NULL arrays.
pub unsafe fn get_values<M: Model, T: Copy>(
    c: fmi3Instance,
    table: &'static Fmi3Description,
    call: Call,
    fmi3_type: Fmi3Type,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    to_c: fn(Value) -> T,
) -> fmi3Status {
    unsafe {
        run(c, call, |inst: &mut ModelInstance<M>| {
            let function = inst.name_of(call);
            let vrs = match try_slice(vr, nvr, MAX_ARRAY_ELEMENTS) {
                Ok(vrs) => vrs,
                Err(e) => return bad_argument(inst, function, "valueReferences", e),
            };
            let out = match try_slice_mut(values, n_values, MAX_ARRAY_ELEMENTS) {
                Ok(out) => out,
                Err(e) => return bad_argument(inst, function, "values", e),
            };
            let elements = resolve(inst, table, call, fmi3_type, vrs, n_values, false)?;
            let fmi2_vrs = variables(&elements);
            let mut got = Vec::with_capacity(fmi2_vrs.len());
            inst.get(call, accessor(fmi3_type), &fmi2_vrs, |_, v| {
                got.push(to_c(v))
            })?;
            let mut got = got.into_iter();
            for (slot, element) in out.iter_mut().zip(&elements) {
                *slot = match element {
                    Element::Time => to_c(Value::Real(inst.time())),
                    Element::Variable(_) => got.next().ok_or(Fmi2Error::Error)?,
                };
            }
            Ok(Fmi2Res::OK)
        })
    }
}

/// The setter of one FMI 3.0 type: every element is checked (known, settable now, finite, in range, an
/// enumeration item) before any is stored; `from_c` refuses a value the FMI 2.0 type cannot hold (its message
/// names the value).
pub unsafe fn set_values<M: Model, T: Copy>(
    c: fmi3Instance,
    table: &'static Fmi3Description,
    call: Call,
    fmi3_type: Fmi3Type,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
    from_c: fn(T) -> Result<Value, String>,
) -> fmi3Status {
    unsafe {
        run(c, call, |inst: &mut ModelInstance<M>| {
            let function = inst.name_of(call);
            let vrs = match try_slice(vr, nvr, MAX_ARRAY_ELEMENTS) {
                Ok(vrs) => vrs,
                Err(e) => return bad_argument(inst, function, "valueReferences", e),
            };
            let input = match try_slice(values, n_values, MAX_ARRAY_ELEMENTS) {
                Ok(input) => input,
                Err(e) => return bad_argument(inst, function, "values", e),
            };
            let elements = resolve(inst, table, call, fmi3_type, vrs, n_values, true)?;
            let mut converted = Vec::with_capacity(input.len());
            for &x in input {
                match from_c(x) {
                    Ok(value) => converted.push(value),
                    Err(message) => return inst.error(&format!("{function}: {message}")),
                }
            }
            inst.set(call, accessor(fmi3_type), &variables(&elements), |k| {
                converted[k].clone()
            })
        })
    }
}

/// `fmi3GetFloat64`.
pub fn float64_to_c(v: Value) -> fmi3Float64 {
    crate::exports::real_to_c(v)
}

/// `fmi3SetFloat64`.
pub fn float64_from_c(x: fmi3Float64) -> Result<Value, String> {
    Ok(Value::Real(x))
}

/// `fmi3GetInt32`.
pub fn int32_to_c(v: Value) -> fmi3Int32 {
    crate::exports::integer_to_c(v)
}

/// `fmi3SetInt32`.
pub fn int32_from_c(x: fmi3Int32) -> Result<Value, String> {
    Ok(Value::Integer(x))
}

/// `fmi3GetInt64` (enumerations).
pub fn int64_to_c(v: Value) -> fmi3Int64 {
    i64::from(crate::exports::integer_to_c(v))
}

/// `fmi3SetInt64` (enumerations): every item of this FMU is an `i32`, so a larger value is no item.
pub fn int64_from_c(x: fmi3Int64) -> Result<Value, String> {
    i32::try_from(x)
        .map(Value::Integer)
        .map_err(|_| format!("{x} is not an item of any enumeration of this FMU"))
}

/// `fmi3GetBoolean`.
pub fn boolean_to_c(v: Value) -> fmi3Boolean {
    match v {
        Value::Boolean(true) => fmi3True,
        _ => fmi3False,
    }
}

/// `fmi3SetBoolean`: any non-zero byte is true.
pub fn boolean_from_c(x: fmi3Boolean) -> Result<Value, String> {
    Ok(Value::Boolean(x != fmi3False))
}

/// `fmi3GetString`: the returned pointers stay valid until the next call on this instance.
pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    table: &'static Fmi3Description,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        run(c, Call::GetString, |inst: &mut ModelInstance<M>| {
            let function = inst.name_of(Call::GetString);
            let vrs = match try_slice(vr, nvr, MAX_ARRAY_ELEMENTS) {
                Ok(vrs) => vrs,
                Err(e) => return bad_argument(inst, function, "valueReferences", e),
            };
            let out = match try_slice_mut(values, n_values, MAX_ARRAY_ELEMENTS) {
                Ok(out) => out,
                Err(e) => return bad_argument(inst, function, "values", e),
            };
            let elements = resolve(
                inst,
                table,
                Call::GetString,
                Fmi3Type::String,
                vrs,
                n_values,
                false,
            )?;
            let pointers = inst.get_strings(&variables(&elements))?;
            out.copy_from_slice(&pointers);
            Ok(Fmi2Res::OK)
        })
    }
}

/// `fmi3SetString`: the strings are copied; a NULL string is an error.
pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    table: &'static Fmi3Description,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    unsafe {
        run(c, Call::SetString, |inst: &mut ModelInstance<M>| {
            let function = inst.name_of(Call::SetString);
            let vrs = match try_slice(vr, nvr, MAX_ARRAY_ELEMENTS) {
                Ok(vrs) => vrs,
                Err(e) => return bad_argument(inst, function, "valueReferences", e),
            };
            let input = match try_slice(values, n_values, MAX_ARRAY_ELEMENTS) {
                Ok(input) => input,
                Err(e) => return bad_argument(inst, function, "values", e),
            };
            let elements = resolve(
                inst,
                table,
                Call::SetString,
                Fmi3Type::String,
                vrs,
                n_values,
                true,
            )?;
            let mut strings = Vec::with_capacity(input.len());
            for &s in input {
                match copy_string(s) {
                    Ok(s) => strings.push(s),
                    Err(e) => return bad_argument(inst, function, "a string value", e),
                }
            }
            inst.set(Call::SetString, Kind::String, &variables(&elements), |k| {
                Value::String(strings[k].clone())
            })
        })
    }
}

/// The getters and setters of a type no variable of this FMU has (Float32, the other integers, Binary, Clock):
/// `nvr = 0` is fine in the states of `call`; any value reference is unknown.
pub unsafe fn no_such_type<M: Model>(
    c: fmi3Instance,
    function: &str,
    type_name: &str,
    call: Call,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    if c.is_null() {
        return fmi3Status::fmi3Error;
    }
    // SAFETY: as `dispatch`: the importer passes back the pointer fmi3InstantiateCoSimulation returned.
    let inst = unsafe { &mut *(c as *mut ModelInstance<M>) };
    ffi_boundary(|| {
        let result = if !inst.is_allowed(call) {
            inst.error(&format!(
                "{function}: Illegal call sequence (state = {:?})",
                inst.state()
            ))
        } else {
            match unsafe { try_slice(vr, nvr, MAX_ARRAY_ELEMENTS) } {
                Err(e) => bad_argument(inst, function, "valueReferences", e),
                Ok([]) => Ok(Fmi2Res::OK),
                Ok([first, ..]) => inst.error(&format!(
                    "{function}: unknown value reference {first} (no {type_name} variable has it)"
                )),
            }
        };
        status(crate::status::to_status(result))
    })
}

/// A function this FMU does not provide: `fmi3Error` with a log naming the capability flag that says so.
pub unsafe fn unsupported<M: Model>(c: fmi3Instance, function: &str, reason: &str) -> fmi3Status {
    if c.is_null() {
        return fmi3Status::fmi3Error;
    }
    // SAFETY: as `dispatch`.
    let inst = unsafe { &*(c as *const ModelInstance<M>) };
    ffi_boundary(|| {
        let _ = inst.error::<()>(&format!("{function}: {reason}"));
        fmi3Status::fmi3Error
    })
}

/// `fmi3GetFMUState`: `*state == NULL` allocates a new state (released by `fmi3FreeFMUState`).
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    status(unsafe { crate::exports::get_fmu_state::<M>(c, state as *mut fmi2FMUstate) })
}

/// `fmi3SetFMUState`: the state stays owned by the importer.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    status(unsafe { crate::exports::set_fmu_state::<M>(c, state) })
}

/// `fmi3FreeFMUState`: releases `*state` and sets it to NULL; NULL is a no-op.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    status(unsafe { crate::exports::free_fmu_state::<M>(c, state) })
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    status(unsafe { crate::exports::serialized_fmu_state_size::<M>(c, state, size) })
}

/// `fmi3SerializeFMUState`: into the importer's buffer of `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    serialized_state: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    status(unsafe {
        crate::exports::serialize_fmu_state::<M>(c, state, serialized_state as *mut c_char, size)
    })
}

/// `fmi3DeserializeFMUState`: a checked blob (the FMI 2.0 layer's format) into a new state owned by the importer.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    serialized_state: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    status(unsafe {
        crate::exports::deserialize_fmu_state::<M>(
            c,
            serialized_state as *const c_char,
            size,
            state,
        )
    })
}

/// `fmi3DoStep`: to exactly `currentCommunicationPoint + communicationStepSize` [s] with the inputs held. Never
/// returns early and never needs event handling; after `fmi3Discard` (the last good state kept, at
/// `*lastSuccessfulTime`) `*terminateSimulation` is true, since the integrator cannot go on from there without a
/// restored FMU state. The four output arguments must not be NULL.
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    unsafe {
        run(c, Call::DoStep, |inst: &mut ModelInstance<M>| {
            if event_handling_needed.is_null()
                || terminate_simulation.is_null()
                || early_return.is_null()
                || last_successful_time.is_null()
            {
                return bad_argument(
                    inst,
                    "fmi3DoStep",
                    "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime",
                    ArgumentError::Null,
                );
            }
            let result = inst.do_step(current_communication_point, communication_step_size);
            *event_handling_needed = fmi3False;
            *early_return = fmi3False;
            *terminate_simulation = if result == Err(Fmi2Error::Discard) {
                fmi3True
            } else {
                fmi3False
            };
            *last_successful_time = inst.last_successful_time();
            result
        })
    }
}
