//! Helpers for the in-process ABI tests of every FMU crate on the `fmi` layer: a logger callback that records every
//! message, and a small `Fmu` wrapper that calls the exported `extern "C"` functions exactly as an importer would.
//!
//! Not part of the `fmi` library: a test includes it with `#[path = ".../fmi/testing/abi.rs"] mod fmi2_support;`
//! after naming the crate under test at its root, e.g. `use motor_fmu as fmu_under_test;` (a module with
//! `description` and `exports`).
#![allow(dead_code)]

use crate::fmu_under_test::description::{GUID, VARIABLES};
use crate::fmu_under_test::exports::*;
use fmi::sys::*;
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

/// The `file:` URI of the folder `path` as an importer passes it: forward slashes, spaces and `%` percent-encoded,
/// and on Windows the drive after a third slash (`file:///C:/dir`).
pub fn file_uri(path: &std::path::Path) -> String {
    let text = path.display().to_string().replace('\\', "/");
    let encoded = text.replace('%', "%25").replace(' ', "%20");
    if encoded.starts_with('/') {
        format!("file://{encoded}")
    } else {
        format!("file:///{encoded}")
    }
}

/// One message the FMU logged.
#[derive(Debug, Clone)]
pub struct LogLine {
    pub status: fmi2Status,
    pub category: String,
    pub format: String,
    pub message: String,
}

/// The messages of one instance (the `componentEnvironment`).
#[derive(Default)]
pub struct LogSink {
    pub lines: Mutex<Vec<LogLine>>,
}

/// The logger as the FMU calls it: five fixed arguments and one variadic `%s` argument. A C-variadic function cannot
/// be defined in stable Rust; on the C ABI of the supported platforms a call through the variadic pointer type passes
/// these six arguments exactly like a call of this six-argument function.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    let sink = unsafe { &*(env as *const LogSink) };
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    sink.lines.lock().unwrap().push(LogLine {
        status,
        category: text(category),
        format: text(format),
        message: text(arg),
    });
}

pub fn logger() -> fmi2CallbackLogger {
    type Six = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    // SAFETY: see `record`.
    Some(unsafe {
        std::mem::transmute::<
            Six,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record)
    })
}

/// The value reference of a variable by name.
pub fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// Every Real output's value reference, in XML order.
pub fn real_outputs() -> Vec<u32> {
    use crate::fmu_under_test::description::{Causality, Kind};
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind == Kind::Real)
        .map(|v| v.value_reference)
        .collect()
}

/// One instance, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub sink: Box<LogSink>,
    callbacks: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    /// Instantiate with the right GUID, logging on.
    pub fn new(name: &str) -> Fmu {
        Self::try_new(name, GUID, fmi2Type::fmi2CoSimulation as i32, None)
            .expect("fmi2Instantiate returns an instance")
    }

    pub fn try_new(
        name: &str,
        guid: &str,
        fmu_type: i32,
        resources: Option<&str>,
    ) -> Result<Fmu, Vec<LogLine>> {
        let sink = Box::new(LogSink::default());
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger(),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*sink as *const LogSink as *mut c_void,
        });
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let resources = resources.map(|r| CString::new(r).unwrap());
        let c = unsafe {
            fmi2_instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &*callbacks,
                fmi2False,
                fmi2True,
            )
        };
        if c.is_null() {
            Err(sink.lines.lock().unwrap().clone())
        } else {
            Ok(Fmu { c, sink, callbacks })
        }
    }

    pub fn log(&self) -> Vec<LogLine> {
        self.sink.lines.lock().unwrap().clone()
    }

    pub fn clear_log(&self) {
        self.sink.lines.lock().unwrap().clear();
    }

    /// The last error message logged.
    pub fn last_error(&self) -> String {
        self.log()
            .iter()
            .rev()
            .find(|l| l.status == fmi2Status::fmi2Error)
            .map(|l| l.message.clone())
            .unwrap_or_default()
    }

    pub fn setup(&self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmi2_setup_experiment(
                self.c,
                tolerance.is_some() as i32,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter(&self) -> fmi2Status {
        unsafe { fmi2_enter_initialization_mode(self.c) }
    }

    pub fn exit(&self) -> fmi2Status {
        unsafe { fmi2_exit_initialization_mode(self.c) }
    }

    /// Setup at t = 0, enter and exit initialisation, asserting OK.
    pub fn initialize(&self) {
        assert_eq!(
            self.setup(None, 0.0, None),
            fmi2Status::fmi2OK,
            "{:?}",
            self.log()
        );
        assert_eq!(self.enter(), fmi2Status::fmi2OK, "{:?}", self.log());
        assert_eq!(self.exit(), fmi2Status::fmi2OK, "{:?}", self.log());
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2_do_step(self.c, t, h, fmi2True) }
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        unsafe { fmi2_set_real(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_integer(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        unsafe { fmi2_set_integer(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_boolean(&self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        unsafe { fmi2_set_boolean(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut out = vec![f64::NAN; vrs.len()];
        match unsafe { fmi2_get_real(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) } {
            fmi2Status::fmi2OK => Ok(out),
            s => Err(s),
        }
    }

    pub fn get_integer(&self, vrs: &[u32]) -> Result<Vec<i32>, fmi2Status> {
        let mut out = vec![i32::MIN; vrs.len()];
        match unsafe { fmi2_get_integer(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) } {
            fmi2Status::fmi2OK => Ok(out),
            s => Err(s),
        }
    }

    /// `fmi2SetRealInputDerivatives` of the named inputs.
    pub fn set_input_derivatives(
        &self,
        names: &[&str],
        orders: &[i32],
        values: &[f64],
    ) -> fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        unsafe {
            fmi2_set_real_input_derivatives(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        }
    }

    /// `fmi2GetRealOutputDerivatives` of order `order` of the named outputs.
    pub fn output_derivatives(&self, names: &[&str], order: i32) -> Result<Vec<f64>, fmi2Status> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let orders = vec![order; vrs.len()];
        let mut out = vec![f64::NAN; vrs.len()];
        match unsafe {
            fmi2_get_real_output_derivatives(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                out.as_mut_ptr(),
            )
        } {
            fmi2Status::fmi2OK => Ok(out),
            s => Err(s),
        }
    }

    /// The FMU state, serialized.
    pub fn serialize_state(&self) -> Vec<u8> {
        unsafe {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi2_get_fmu_state(self.c, &mut state), fmi2Status::fmi2OK);
            let mut size = 0usize;
            assert_eq!(
                fmi2_serialized_fmu_state_size(self.c, state, &mut size),
                fmi2Status::fmi2OK
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                fmi2_serialize_fmu_state(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2_free_fmu_state(self.c, &mut state), fmi2Status::fmi2OK);
            assert!(state.is_null());
            bytes
        }
    }

    /// Deserialize a blob and set it; returns the status of the first failing call.
    pub fn restore_serialized(&self, bytes: &[u8]) -> fmi2Status {
        unsafe {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            let status = fmi2_deserialize_fmu_state(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut state,
            );
            if status != fmi2Status::fmi2OK {
                assert!(state.is_null(), "no state is handed out on failure");
                return status;
            }
            let status = fmi2_set_fmu_state(self.c, state);
            assert_eq!(fmi2_free_fmu_state(self.c, &mut state), fmi2Status::fmi2OK);
            status
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2_free_instance(self.c) };
        let _ = &self.callbacks;
    }
}

/// Run `n` steps of size `h` from `t0`, returning all Real outputs after each step as bit patterns.
pub fn trajectory(fmu: &Fmu, t0: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
    let outputs = real_outputs();
    let mut rows = Vec::with_capacity(n);
    for k in 0..n {
        let t = t0 + k as f64 * h;
        assert_eq!(
            fmu.do_step(t, h),
            fmi2Status::fmi2OK,
            "step {k} at t = {t}: {:?}",
            fmu.log()
        );
        rows.push(
            fmu.get_real(&outputs)
                .expect("outputs")
                .iter()
                .map(|x| x.to_bits())
                .collect(),
        );
    }
    rows
}

impl Fmu {
    /// `fmi2GetBooleanStatus(fmi2Terminated)`, asserting the call succeeds.
    pub fn terminated(&self) -> bool {
        let mut value = fmi2False;
        let status = unsafe {
            fmi2_get_boolean_status(self.c, fmi2StatusKind::fmi2Terminated as i32, &mut value)
        };
        assert_eq!(status, fmi2Status::fmi2OK);
        value != fmi2False
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`, asserting the call succeeds.
    pub fn last_successful_time(&self) -> f64 {
        let mut value = f64::NAN;
        let status = unsafe {
            fmi2_get_real_status(
                self.c,
                fmi2StatusKind::fmi2LastSuccessfulTime as i32,
                &mut value,
            )
        };
        assert_eq!(status, fmi2Status::fmi2OK);
        value
    }
}
