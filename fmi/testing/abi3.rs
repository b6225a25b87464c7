//! Helpers for the in-process FMI 3.0 ABI tests of an FMU crate on the `fmi` layer: a `logMessage` callback that
//! records every message, and a small `Fmu3` wrapper that calls the exported `fmi3*` functions as an importer would.
//!
//! Not part of the `fmi` library: a test includes it with `#[path = ".../fmi/testing/abi3.rs"] mod fmi3_support;`
//! after naming, at its root, the crate's FMI 3.0 exports and its generated table, e.g.
//! `use geartrain_fmu::fmi3::exports as fmi3_exports;` and `use geartrain_fmu::fmi2::description as fmi3_table;`.
#![allow(dead_code)]

use crate::fmi3_exports::*;
use crate::fmi3_table::{FMI3_DESCRIPTION, FMI3_VARIABLES};
use fmi::fmi3::description::Fmi3Variable;
use fmi::fmi3::sys::*;
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

/// One message the FMU logged.
#[derive(Debug, Clone)]
pub struct LogLine3 {
    pub status: fmi3Status,
    pub category: String,
    pub message: String,
}

/// The messages of one instance (the `instanceEnvironment`).
#[derive(Default)]
pub struct LogSink3 {
    pub lines: Mutex<Vec<LogLine3>>,
}

unsafe extern "C" fn record(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let sink = unsafe { &*(env as *const LogSink3) };
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    sink.lines.lock().unwrap().push(LogLine3 {
        status,
        category: text(category),
        message: text(message),
    });
}

/// The FMI 3.0 variable of this name.
pub fn variable3(name: &str) -> &'static Fmi3Variable {
    FMI3_VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no FMI 3.0 variable {name}"))
}

/// Its value reference.
pub fn vr3(name: &str) -> u32 {
    variable3(name).value_reference
}

/// What `fmi3InstantiateCoSimulation` is given besides the logger.
pub struct Instantiation3<'a> {
    pub name: Option<&'a str>,
    pub token: Option<&'a str>,
    pub resource_path: Option<&'a str>,
    pub event_mode_used: bool,
    pub required_intermediate: &'a [u32],
}

impl Default for Instantiation3<'_> {
    fn default() -> Self {
        Instantiation3 {
            name: Some("fmi3 test"),
            token: Some(FMI3_DESCRIPTION.instantiation_token),
            resource_path: None,
            event_mode_used: false,
            required_intermediate: &[],
        }
    }
}

/// One FMI 3.0 instance with its recorded log; freed on drop.
pub struct Fmu3 {
    pub instance: fmi3Instance,
    pub sink: Box<LogSink3>,
}

/// What `fmi3DoStep` reported.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    pub status: fmi3Status,
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

impl Fmu3 {
    pub fn new(name: &str) -> Fmu3 {
        let (fmu, sink) = Fmu3::try_new(&Instantiation3 {
            name: Some(name),
            ..Instantiation3::default()
        });
        fmu.unwrap_or_else(|| panic!("instantiation failed: {:?}", sink.lines.lock().unwrap()))
    }

    /// Instantiate; `None` (with the log) when the FMU returned NULL.
    pub fn try_new(args: &Instantiation3) -> (Option<Fmu3>, Box<LogSink3>) {
        let sink = Box::new(LogSink3::default());
        let c = |s: Option<&str>| s.map(|s| CString::new(s).unwrap());
        let (name, token, path) = (c(args.name), c(args.token), c(args.resource_path));
        let ptr = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
        let instance = unsafe {
            fmi3_instantiate_co_simulation(
                ptr(&name),
                ptr(&token),
                ptr(&path),
                fmi3False,
                fmi3True,
                args.event_mode_used as fmi3Boolean,
                fmi3False,
                args.required_intermediate.as_ptr(),
                args.required_intermediate.len(),
                &*sink as *const LogSink3 as *mut c_void,
                Some(record),
                None,
            )
        };
        if instance.is_null() {
            (None, sink)
        } else {
            let log = Box::new(LogSink3::default());
            // The instance logs into `sink`; keep it and hand back an empty one for the caller's failure path.
            (Some(Fmu3 { instance, sink }), log)
        }
    }

    pub fn log(&self) -> Vec<LogLine3> {
        self.sink.lines.lock().unwrap().clone()
    }

    pub fn clear_log(&self) {
        self.sink.lines.lock().unwrap().clear();
    }

    /// The last error message (empty when none).
    pub fn last_error(&self) -> String {
        self.log()
            .iter()
            .rev()
            .find(|l| l.status == fmi3Status::fmi3Error)
            .map(|l| l.message.clone())
            .unwrap_or_default()
    }

    pub fn enter(&self, start: f64, stop: Option<f64>) -> fmi3Status {
        unsafe {
            fmi3_enter_initialization_mode(
                self.instance,
                fmi3False,
                0.0,
                start,
                stop.is_some() as fmi3Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn exit(&self) -> fmi3Status {
        unsafe { fmi3_exit_initialization_mode(self.instance) }
    }

    /// Enter and exit initialization at t = 0 without a stop time; panics unless both succeed.
    pub fn initialize(&self) {
        assert_eq!(
            self.enter(0.0, None),
            fmi3Status::fmi3OK,
            "{:?}",
            self.log()
        );
        assert_eq!(self.exit(), fmi3Status::fmi3OK, "{:?}", self.log());
    }

    pub fn do_step(&self, t: f64, h: f64) -> Step {
        let (mut event, mut terminate, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        let status = unsafe {
            fmi3_do_step(
                self.instance,
                t,
                h,
                fmi3True,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        Step {
            status,
            event_handling_needed: event != 0,
            terminate_simulation: terminate != 0,
            early_return: early != 0,
            last_successful_time: last,
        }
    }

    pub fn get_float64(&self, vrs: &[u32], n: usize) -> Result<Vec<f64>, fmi3Status> {
        let mut v = vec![f64::NAN; n];
        match unsafe { fmi3_get_float64(self.instance, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) }
        {
            fmi3Status::fmi3OK => Ok(v),
            s => Err(s),
        }
    }

    pub fn set_float64(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        unsafe {
            fmi3_set_float64(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    pub fn get_int32(&self, vrs: &[u32], n: usize) -> Result<Vec<i32>, fmi3Status> {
        let mut v = vec![0; n];
        match unsafe { fmi3_get_int32(self.instance, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) } {
            fmi3Status::fmi3OK => Ok(v),
            s => Err(s),
        }
    }

    pub fn set_int32(&self, vrs: &[u32], values: &[i32]) -> fmi3Status {
        unsafe {
            fmi3_set_int32(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    pub fn get_int64(&self, vrs: &[u32], n: usize) -> Result<Vec<i64>, fmi3Status> {
        let mut v = vec![0; n];
        match unsafe { fmi3_get_int64(self.instance, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) } {
            fmi3Status::fmi3OK => Ok(v),
            s => Err(s),
        }
    }

    pub fn set_int64(&self, vrs: &[u32], values: &[i64]) -> fmi3Status {
        unsafe {
            fmi3_set_int64(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    pub fn get_boolean(&self, vrs: &[u32], n: usize) -> Result<Vec<bool>, fmi3Status> {
        let mut v = vec![0u8; n];
        match unsafe { fmi3_get_boolean(self.instance, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) }
        {
            fmi3Status::fmi3OK => Ok(v.into_iter().map(|b| b != 0).collect()),
            s => Err(s),
        }
    }

    pub fn get_string(&self, vrs: &[u32]) -> Result<Vec<String>, fmi3Status> {
        let mut v = vec![std::ptr::null(); vrs.len()];
        match unsafe {
            fmi3_get_string(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                v.as_mut_ptr(),
                vrs.len(),
            )
        } {
            fmi3Status::fmi3OK => Ok(v
                .iter()
                .map(|&p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
                .collect()),
            s => Err(s),
        }
    }

    pub fn set_string(&self, vrs: &[u32], values: &[&str]) -> fmi3Status {
        let owned: Vec<CString> = values.iter().map(|s| CString::new(*s).unwrap()).collect();
        let pointers: Vec<fmi3String> = owned.iter().map(|s| s.as_ptr()).collect();
        unsafe {
            fmi3_set_string(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                pointers.as_ptr(),
                pointers.len(),
            )
        }
    }

    pub fn get_state(&self) -> fmi3FMUState {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            unsafe { fmi3_get_fmu_state(self.instance, &mut state) },
            fmi3Status::fmi3OK
        );
        state
    }

    pub fn set_state(&self, state: fmi3FMUState) -> fmi3Status {
        unsafe { fmi3_set_fmu_state(self.instance, state) }
    }

    pub fn free_state(&self, mut state: fmi3FMUState) {
        assert_eq!(
            unsafe { fmi3_free_fmu_state(self.instance, &mut state) },
            fmi3Status::fmi3OK
        );
    }

    /// The serialized bytes of `state`.
    pub fn serialize(&self, state: fmi3FMUState) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { fmi3_serialized_fmu_state_size(self.instance, state, &mut size) },
            fmi3Status::fmi3OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi3_serialize_fmu_state(self.instance, state, bytes.as_mut_ptr(), size) },
            fmi3Status::fmi3OK
        );
        bytes
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi3FMUState, fmi3Status> {
        let mut state: fmi3FMUState = std::ptr::null_mut();
        match unsafe {
            fmi3_deserialize_fmu_state(self.instance, bytes.as_ptr(), bytes.len(), &mut state)
        } {
            fmi3Status::fmi3OK => Ok(state),
            s => Err(s),
        }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3_free_instance(self.instance) }
    }
}
