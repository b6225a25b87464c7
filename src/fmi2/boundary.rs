//! The panic boundary and the NULL checks that every export goes through.
//!
//! Since Rust 1.81 a panic that unwinds out of an `extern "C"` function aborts the importer's process, so every
//! export runs its body inside [`ffi_boundary`] (`catch_unwind`), and a caught panic becomes the fallback value of
//! [`ReturnOnPanic`]: `fmi2Error` for a status, NULL for a component, nothing for `fmi2FreeInstance`.

use super::instance::{Call, ModelInstance};
use super::status::{Fmi2Error, Fmi2Result, to_status};
use super::sys::{fmi2Component, fmi2Status};
use std::panic::{AssertUnwindSafe, catch_unwind};

/// The value an export returns when its body panicked.
pub trait ReturnOnPanic {
    fn on_panic() -> Self;
}

impl ReturnOnPanic for fmi2Status {
    fn on_panic() -> Self {
        fmi2Status::fmi2Error
    }
}

impl ReturnOnPanic for fmi2Component {
    fn on_panic() -> Self {
        std::ptr::null_mut()
    }
}

impl ReturnOnPanic for () {
    fn on_panic() -> Self {}
}

/// Run `body`, turning a panic into `R::on_panic()`.
pub fn ffi_boundary<R: ReturnOnPanic>(body: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or_else(|_| R::on_panic())
}

/// The message of a caught panic payload.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The common path of every export that takes an instance: NULL check, state check against the allowed-state mask
/// of `call`, then `body`. A panic inside `body` is caught here, where the instance is still reachable: it is
/// logged and the instance moves to the error state (only getters, Reset, SetFMUstate and Free remain).
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed, used by one thread at a time.
pub unsafe fn dispatch(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut ModelInstance) -> Fmi2Result,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: the importer passes back the pointer it got from fmi2Instantiate (a Box<ModelInstance>), and FMI
    // forbids concurrent calls on one instance.
    let instance = unsafe { &mut *(c as *mut ModelInstance) };
    ffi_boundary(|| {
        if let Err(e) = instance.check_call(call) {
            return to_status(Err(e));
        }
        match catch_unwind(AssertUnwindSafe(|| body(instance))) {
            Ok(result) => to_status(result),
            Err(payload) => {
                instance.on_panic(call, &panic_message(payload.as_ref()));
                to_status(Err(Fmi2Error::Error))
            }
        }
    })
}

/// The most elements an importer array may have in one call (`nvr`, `nCategories`). The model has about a hundred
/// variables; the cap keeps a garbage count from making a slice longer than the memory behind it or an allocation
/// in proportion to it.
pub const MAX_ARRAY_ELEMENTS: usize = 1 << 16;

/// The longest string [bytes, without the NUL] copied from the importer (`fmi2SetString` values, instance name,
/// GUID, resource location, log categories). A path (`params_file`) is at most 4 KiB on Linux.
pub const MAX_STRING_BYTES: usize = 1 << 16;

/// The largest serialized FMU state [bytes] `fmi2DeSerializeFMUstate` reads; a real one is about 20 KiB.
pub const MAX_STATE_BYTES: usize = 1 << 24;

/// Why an importer array or string argument was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArgumentError {
    Null,
    TooLong { length: usize, limit: usize },
    StringTooLong { limit: usize },
}

impl std::fmt::Display for ArgumentError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArgumentError::Null => write!(f, "is NULL"),
            ArgumentError::TooLong { length, limit } => {
                write!(f, "has {length} elements, more than the limit of {limit}")
            }
            ArgumentError::StringTooLong { limit } => {
                write!(f, "is longer than the limit of {limit} bytes")
            }
        }
    }
}

fn check_length<T>(ptr: *const T, n: usize, limit: usize) -> Result<(), ArgumentError> {
    if n > limit {
        Err(ArgumentError::TooLong { length: n, limit })
    } else if n > 0 && ptr.is_null() {
        Err(ArgumentError::Null)
    } else {
        Ok(())
    }
}

/// A slice over an importer array of `n ≤ limit` elements. `n == 0` gives an empty slice without looking at the
/// pointer (`from_raw_parts(NULL, 0)` is undefined behaviour).
///
/// # Safety
/// When `0 < n ≤ limit` and `ptr` is not NULL, `ptr` must point to `n` valid elements for the duration of the call.
pub unsafe fn try_slice<'a, T>(
    ptr: *const T,
    n: usize,
    limit: usize,
) -> Result<&'a [T], ArgumentError> {
    check_length(ptr, n, limit)?;
    if n == 0 {
        Ok(&[])
    } else {
        // SAFETY: as documented above.
        Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// A mutable slice over an importer array; the same rules as [`try_slice`].
///
/// # Safety
/// When `0 < n ≤ limit` and `ptr` is not NULL, `ptr` must point to `n` writable elements for the duration of the
/// call.
pub unsafe fn try_slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    limit: usize,
) -> Result<&'a mut [T], ArgumentError> {
    check_length(ptr, n, limit)?;
    if n == 0 {
        Ok(&mut [])
    } else {
        // SAFETY: as documented above.
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// A copy of an importer string (valid only during the call) of at most [`MAX_STRING_BYTES`]. The scan for the NUL
/// stops after the limit, so an unterminated or endless string costs a bounded read.
///
/// # Safety
/// `s` is NULL or points to a NUL-terminated string, or to at least `MAX_STRING_BYTES + 1` readable bytes.
pub unsafe fn copy_string(s: *const std::ffi::c_char) -> Result<String, ArgumentError> {
    if s.is_null() {
        return Err(ArgumentError::Null);
    }
    let bytes = s as *const u8;
    // SAFETY: as documented above: every byte up to the NUL (or the limit) is readable.
    let length = (0..=MAX_STRING_BYTES).find(|&i| unsafe { *bytes.add(i) } == 0);
    let Some(length) = length else {
        return Err(ArgumentError::StringTooLong {
            limit: MAX_STRING_BYTES,
        });
    };
    // SAFETY: the `length` bytes before the NUL were just read.
    let text = unsafe { std::slice::from_raw_parts(bytes, length) };
    Ok(String::from_utf8_lossy(text).into_owned())
}
