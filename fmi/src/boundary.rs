//! The panic boundary and the NULL checks that every export goes through.
//!
//! Since Rust 1.81 a panic that unwinds out of an `extern "C"` function aborts the importer's process, so every
//! export runs its body inside [`ffi_boundary`] (`catch_unwind`), and a caught panic becomes the fallback value of
//! [`ReturnOnPanic`]: `fmi2Error` for a status, NULL for a component, nothing for `fmi2FreeInstance`.

use crate::instance::{Call, ModelInstance};
use crate::model::Model;
use crate::status::{Fmi2Error, Fmi2Result, to_status};
use crate::sys::{fmi2Component, fmi2Status};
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
pub unsafe fn dispatch<M: Model>(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut ModelInstance<M>) -> Fmi2Result,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: the importer passes back the pointer it got from fmi2Instantiate (a Box<ModelInstance<M>>), and FMI
    // forbids concurrent calls on one instance.
    let instance = unsafe { &mut *(c as *mut ModelInstance<M>) };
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

/// A slice over an importer array of `n` elements. `n == 0` gives an empty slice without looking at the pointer
/// (`from_raw_parts(NULL, 0)` is undefined behaviour); a NULL pointer with `n > 0` is `None`.
///
/// # Safety
/// When `n > 0` and `ptr` is not NULL, `ptr` must point to `n` valid elements for the duration of the call.
pub unsafe fn try_slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: as documented above.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// A mutable slice over an importer array; the same rules as [`try_slice`].
///
/// # Safety
/// When `n > 0` and `ptr` is not NULL, `ptr` must point to `n` writable elements for the duration of the call.
pub unsafe fn try_slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: as documented above.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}
