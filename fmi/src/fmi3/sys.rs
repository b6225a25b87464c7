//! The C types of the FMI 3.0 headers (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`) that the exports use, spelled
//! as there.
#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use crate::sys::fmi2Status;
use std::ffi::{c_char, c_void};

/// Opaque pointer to one FMU instance (a `Box<ModelInstance<M>>`, as for FMI 2.0).
pub type fmi3Instance = *mut c_void;
/// Pointer to the importer's environment, passed back to the callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state (a `Box<SavedState<M>>`).
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C99 `bool`, received as a byte so that a value other than 0 or 1 from an importer is not undefined behaviour.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;
/// `fmi3IntervalQualifier` and `fmi3DependencyKind` are C enums.
pub type fmi3CEnum = std::ffi::c_int;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3Status`: the same codes as `fmi2Status` without `fmi2Pending`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

impl From<fmi2Status> for fmi3Status {
    fn from(status: fmi2Status) -> Self {
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Pending => fmi3Status::fmi3OK,
            fmi2Status::fmi2Warning => fmi3Status::fmi3Warning,
            fmi2Status::fmi2Discard => fmi3Status::fmi3Discard,
            fmi2Status::fmi2Error => fmi3Status::fmi3Error,
            fmi2Status::fmi2Fatal => fmi3Status::fmi3Fatal,
        }
    }
}

/// `fmi3LogMessageCallback`: one finished message, no format string.
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;

/// `fmi3IntermediateUpdateCallback` (never called: `providesIntermediateUpdate` is false).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3Boolean,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;

/// The Scheduled Execution callbacks (`fmi3ClockUpdateCallback`, `fmi3LockPreemptionCallback`,
/// `fmi3UnlockPreemptionCallback`): never called, this FMU has no Scheduled Execution.
pub type fmi3OpaqueCallback = Option<unsafe extern "C" fn()>;

/// `fmi3Version` as returned by `fmi3GetVersion`.
pub const fmi3Version: &std::ffi::CStr = c"3.0";
