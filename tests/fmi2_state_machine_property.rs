//! A state-machine property test of the whole C ABI: random sequences of calls over every exported fmi2 function,
//! on several instances at once, with random arguments (NULL pointers, zero and over-limit counts, unknown value
//! references, NaN/Inf, out-of-range values, setting outputs and fixed parameters, wrong states and times, corrupted
//! state blobs), checked against an independent model of the FMI 2.0 Co-Simulation state machine (FMI.md §6):
//! - an illegal call returns fmi2Error and changes nothing: the serialized FMU state before and after is the same
//!   byte for byte, the importer's output arrays are not written, and the state machine stays where it was;
//! - a legal call returns what FMI says (OK, or OK/Discard for fmi2DoStep) and moves the model as FMI says;
//! - getters return the values set last (also after Reset, SetFMUstate and deserialization into another instance).
//!
//! The instance keeps its state after an fmi2Error (see README "Errors and the state machine"): every rejected call
//! changes nothing, so the legal calls keep working afterwards, which this test checks on every later call.
//!
//! `GEARTRAIN_PROPERTY_CALLS` (default 100 000), `GEARTRAIN_PROPERTY_SEED` and `GEARTRAIN_PROPERTY_CHECK_EVERY`
//! (default 4: one call in 4 is fingerprinted; 1 in `scripts/long-checks.sh`) set the run; a failure prints the
//! seed, the call number and the call.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{logger, real_outputs, vr};
use geartrain_fmu::fmi2::boundary::MAX_ARRAY_ELEMENTS;
use geartrain_fmu::fmi2::description::{Causality, GUID, Kind, VARIABLES, Variability};
use geartrain_fmu::fmi2::exports::*;
use geartrain_fmu::fmi2::sys::*;
use std::collections::BTreeMap;
use std::ffi::{CStr, CString, c_char};
use std::ptr::{null, null_mut};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum S {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
}
use S::*;

const GETTERS: &[S] = &[InitializationMode, StepComplete, StepFailed, Terminated];
const SETTERS: &[S] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[S] = &[StepComplete, StepFailed, Terminated];
const ANY: &[S] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
];

/// xorshift64*: reproducible from the seed, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
}

/// What the model knows about one instance.
#[derive(Debug, Clone)]
struct Model {
    state: S,
    time: f64,
    last_successful_time: f64,
    start: f64,
    stop: Option<f64>,
    /// Values set through the setters, by (kind, value reference); a getter must return them.
    values: BTreeMap<(u8, u32), f64>,
    /// `params_file` names a file that cannot be loaded: ExitInitializationMode and the outputs in
    /// InitializationMode fail.
    bad_params_file: bool,
}

impl Model {
    fn new() -> Self {
        Model {
            state: Instantiated,
            time: 0.0,
            last_successful_time: 0.0,
            start: 0.0,
            stop: None,
            values: BTreeMap::new(),
            bad_params_file: false,
        }
    }

    /// Is the instance in one of `states`?
    fn is_in(&self, states: &[S]) -> bool {
        states.contains(&self.state)
    }
}

/// A saved FMU state and the model at the time it was saved.
struct Saved {
    state: fmi2FMUstate,
    model: Model,
}

struct Slot {
    c: fmi2Component,
    model: Model,
    saved: Vec<Saved>,
    _sink: Box<fmi2_support::LogSink>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

fn instantiate(guid: &str, fmu_type: i32) -> Option<Slot> {
    let sink = Box::new(fmi2_support::LogSink::default());
    let callbacks = Box::new(fmi2CallbackFunctions {
        logger: logger(),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: &*sink as *const _ as *mut std::ffi::c_void,
    });
    let name = CString::new("property").unwrap();
    let guid = CString::new(guid).unwrap();
    let c = unsafe {
        fmi2_instantiate(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            null(),
            &*callbacks,
            fmi2False,
            fmi2False,
        )
    };
    (!c.is_null()).then(|| Slot {
        c,
        model: Model::new(),
        saved: Vec::new(),
        _sink: sink,
        _callbacks: callbacks,
    })
}

fn free(slot: Slot) {
    unsafe {
        for mut s in slot.saved {
            assert_eq!(
                fmi2_free_fmu_state(slot.c, &mut s.state),
                fmi2Status::fmi2OK
            );
        }
        fmi2_free_instance(slot.c);
    }
}

/// The serialized FMU state: the fingerprint of everything an instance holds (state machine, time, values,
/// pending changes, the model's state).
fn fingerprint(c: fmi2Component) -> Vec<u8> {
    unsafe {
        let mut state: fmi2FMUstate = null_mut();
        assert_eq!(fmi2_get_fmu_state(c, &mut state), fmi2Status::fmi2OK);
        let mut size = 0;
        assert_eq!(
            fmi2_serialized_fmu_state_size(c, state, &mut size),
            fmi2Status::fmi2OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2_serialize_fmu_state(c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2_free_fmu_state(c, &mut state), fmi2Status::fmi2OK);
        bytes
    }
}

/// A variable the test sets, with legal values, and whether FMI lets it be set in each state (FMI.md §6 "When a
/// variable may be set", from its causality and variability: inputs always, fixed parameters before the end of
/// initialisation, tunable parameters always, outputs never).
struct Settable {
    kind: Kind,
    vr: u32,
    legal: &'static [f64],
    allowed: &'static [S],
}

fn settables() -> Vec<Settable> {
    let allowed_for = |name: &str| -> &'static [S] {
        let v = VARIABLES.iter().find(|v| v.name == name).unwrap();
        match (v.causality, v.variability) {
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => SETTERS,
            (Causality::Parameter, Variability::Fixed) => &[Instantiated, InitializationMode],
            _ => &[],
        }
    };
    let real = |name: &str, legal: &'static [f64]| Settable {
        kind: Kind::Real,
        vr: vr(name),
        legal,
        allowed: allowed_for(name),
    };
    let integer = |name: &str, legal: &'static [f64]| Settable {
        kind: Kind::Integer,
        vr: vr(name),
        legal,
        allowed: allowed_for(name),
    };
    vec![
        real("Omega", &[0.6, 1.0, 1.4]),
        real("T_in", &[5.0, 10.0, 15.0]),
        real("damping_ratio", &[0.05, 0.07]),
        real("solver.rtol", &[0.0, 1e-6, 1e-4]),
        real("x_I", &[0.0]),
        integer("solver.max_steps", &[1.0, 100_000.0]),
        integer("solver.method", &[0.0, 1.0, 2.0, 3.0]),
        real("crack.length", &[0.0, 1e-3]),
        Settable {
            kind: Kind::Boolean,
            vr: vr("flash"),
            legal: &[0.0, 1.0],
            allowed: allowed_for("flash"),
        },
    ]
}

fn kind_code(kind: Kind) -> u8 {
    match kind {
        Kind::Real => 0,
        Kind::Integer | Kind::Enumeration => 1,
        Kind::Boolean => 2,
        Kind::String => 3,
    }
}

/// A call made: its description, the status it returned and the outcome the model predicts.
type Outcome = (String, fmi2Status, Expect);

/// The outcome of one call as the model predicts it.
#[derive(Debug, PartialEq)]
enum Expect {
    /// fmi2Error, and the instance unchanged.
    Error,
    Ok,
    Discard,
    /// fmi2OK or fmi2Discard (a step: whether the integrator reaches t + h is physics, not the state machine).
    Step,
}

struct Run {
    rng: Rng,
    slots: Vec<Option<Slot>>,
    settables: Vec<Settable>,
    outputs: Vec<u32>,
    check_every: usize,
    calls: u64,
    errors: u64,
    fingerprinted: u64,
    step_counts: StepCounts,
}

/// The legal steps made and how many of them were discarded.
#[derive(Default)]
struct StepCounts {
    steps: u64,
    discards: u64,
}

impl Run {
    /// One random call on slot `k`; returns its description for failure messages.
    fn step(&mut self, k: usize) -> String {
        let Some(slot) = self.slots[k].as_mut() else {
            // A freed slot: instantiate again, sometimes first with a wrong GUID or fmuType (NULL, nothing made).
            self.calls += 1;
            if self.rng.chance(30) {
                let bad = if self.rng.chance(50) {
                    instantiate("{00000000-0000-0000-0000-000000000000}", 1)
                } else {
                    instantiate(GUID, fmi2Type::fmi2ModelExchange as i32)
                };
                assert!(bad.is_none(), "a wrong GUID or fmuType gives NULL");
                return "fmi2Instantiate(bad)".into();
            }
            self.slots[k] = Some(instantiate(GUID, 1).expect("fmi2Instantiate"));
            return "fmi2Instantiate".into();
        };
        let c = slot.c;
        let m = slot.model.clone();
        // The fingerprint (two serializations) is most of the cost of a call: taken on one call in
        // `check_every` (GEARTRAIN_PROPERTY_CHECK_EVERY), and always before a serialization is handed to another
        // instance.
        let checked = self.rng.below(self.check_every) == 0;
        let rng = &mut self.rng;
        let op = rng.below(24);
        let before = if checked || op == 22 {
            fingerprint(c)
        } else {
            Vec::new()
        };
        let mut next = m.clone();
        // The guards draw from `rng` in this order: an operation group keeps its share of the calls.
        let (name, status, expect) = match op {
            0 => set_debug_logging(rng, c),
            1 => setup_experiment(rng, c, &m, &mut next),
            2 => enter_initialization_mode(c, &m, &mut next),
            4 if rng.chance(30) => terminate(c, &m, &mut next),
            3 | 4 => exit_initialization_mode(c, &m, &mut next),
            5 if rng.chance(20) => reset(c, &mut next),
            6..=8 => set_value(rng, c, &self.settables, &m, &mut next),
            9 => set_params_file(rng, c, &m, &mut next),
            10..=12 => get_reals(rng, c, &self.outputs, &m),
            13 => get_integers_or_booleans(rng, c, &m),
            14 => get_params_file(c, &m),
            15..=17 | 23 => do_step(rng, c, &m, &mut next, &mut self.step_counts),
            18 => status_function(rng, c, &m),
            19 => unsupported_function(rng, c),
            20 => get_fmu_state(rng, slot, &m),
            21 if !slot.saved.is_empty() => set_or_free_fmu_state(rng, slot, &mut next),
            22 => return transfer_state(rng, &mut self.slots, &mut self.calls, k, &before, &m),
            5 if rng.chance(10) => return free_instance(&mut self.slots, &mut self.calls, k),
            _ => null_instance(rng),
        };
        self.calls += 1;
        let ok = match expect {
            Expect::Error => status == fmi2Status::fmi2Error,
            Expect::Ok => status == fmi2Status::fmi2OK,
            Expect::Discard => status == fmi2Status::fmi2Discard,
            Expect::Step => matches!(status, fmi2Status::fmi2OK | fmi2Status::fmi2Discard),
        };
        assert!(
            ok,
            "{name} in {:?}: expected {expect:?}, got {status:?}; log: {:?}",
            m.state,
            slot.sink_last()
        );
        if expect == Expect::Error {
            self.errors += 1;
        }
        if expect == Expect::Error && checked {
            self.fingerprinted += 1;
            assert_eq!(
                fingerprint(c),
                before,
                "{name} in {:?} was refused but changed the instance",
                m.state
            );
        }
        slot.model = next;
        name
    }
}

/// fmi2SetDebugLogging: known categories, an unknown one, or a NULL array.
fn set_debug_logging(rng: &mut Rng, c: fmi2Component) -> Outcome {
    // Known categories, an unknown one, or a NULL array.
    let known = [c"logEvents", c"logStatusError", c"logCalls"];
    let (names, n, ok): (Vec<*const c_char>, usize, bool) = match rng.below(4) {
        0 => (vec![], 0, true),
        1 => (vec![rng.pick(&known).as_ptr()], 1, true),
        2 => (vec![c"noSuchCategory".as_ptr()], 1, false),
        _ => (vec![], 2, false),
    };
    let ptr = if names.is_empty() {
        null()
    } else {
        names.as_ptr()
    };
    let on = rng.below(2) as i32;
    let status = unsafe { fmi2_set_debug_logging(c, on, n, ptr) };
    // Logging is no part of the FMU state: the fingerprint must not change either way.
    let e = if ok { Expect::Ok } else { Expect::Error };
    (format!("fmi2SetDebugLogging(n = {n})"), status, e)
}

/// fmi2SetupExperiment with legal and illegal tolerances, start and stop times.
fn setup_experiment(rng: &mut Rng, c: fmi2Component, m: &Model, next: &mut Model) -> Outcome {
    let tol = rng.pick(&[Some(1e-6), Some(1e-4), None, Some(0.0), Some(f64::NAN)]);
    let start = rng.pick(&[0.0, 0.5, 0.0, f64::NAN]);
    let stop = rng.pick(&[None, Some(1e-3), Some(-1.0), Some(f64::INFINITY)]);
    let stop = stop.map(|s| if s == 1e-3 { start + s } else { s });
    let valid = tol.is_none_or(|t| t > 0.0 && t < 1.0)
        && start.is_finite()
        && stop.is_none_or(|s| s.is_finite() && s >= start);
    let status = unsafe {
        fmi2_setup_experiment(
            c,
            tol.is_some() as i32,
            tol.unwrap_or(0.0),
            start,
            stop.is_some() as i32,
            stop.unwrap_or(0.0),
        )
    };
    let e = if m.is_in(&[Instantiated]) && valid {
        next.start = start;
        next.stop = stop;
        next.time = start;
        next.last_successful_time = start;
        Expect::Ok
    } else {
        Expect::Error
    };
    (
        format!("fmi2SetupExperiment({tol:?}, {start}, {stop:?})"),
        status,
        e,
    )
}

/// fmi2EnterInitializationMode.
fn enter_initialization_mode(c: fmi2Component, m: &Model, next: &mut Model) -> Outcome {
    let status = unsafe { fmi2_enter_initialization_mode(c) };
    let e = if m.is_in(&[Instantiated]) {
        next.state = InitializationMode;
        next.time = m.start;
        Expect::Ok
    } else {
        Expect::Error
    };
    ("fmi2EnterInitializationMode".into(), status, e)
}

/// fmi2ExitInitializationMode (fails with a `params_file` that cannot be loaded).
fn exit_initialization_mode(c: fmi2Component, m: &Model, next: &mut Model) -> Outcome {
    let status = unsafe { fmi2_exit_initialization_mode(c) };
    let e = if m.is_in(&[InitializationMode]) && !m.bad_params_file {
        next.state = StepComplete;
        next.time = m.start;
        next.last_successful_time = m.start;
        Expect::Ok
    } else {
        Expect::Error
    };
    ("fmi2ExitInitializationMode".into(), status, e)
}

/// fmi2Terminate.
fn terminate(c: fmi2Component, m: &Model, next: &mut Model) -> Outcome {
    let status = unsafe { fmi2_terminate(c) };
    let e = if m.is_in(&[StepComplete, StepFailed]) {
        next.state = Terminated;
        Expect::Ok
    } else {
        Expect::Error
    };
    ("fmi2Terminate".into(), status, e)
}

/// fmi2Reset: back to a fresh instance in every state.
fn reset(c: fmi2Component, next: &mut Model) -> Outcome {
    let status = unsafe { fmi2_reset(c) };
    *next = Model::new();
    ("fmi2Reset".into(), status, Expect::Ok)
}

/// A setter: a legal value, NaN/Inf, an out-of-range value, an unknown VR, NULL, or nvr = 0.
fn set_value(
    rng: &mut Rng,
    c: fmi2Component,
    settables: &[Settable],
    m: &Model,
    next: &mut Model,
) -> Outcome {
    let s = &settables[rng.below(settables.len())];
    let variable = VARIABLES
        .iter()
        .find(|v| v.value_reference == s.vr && v.kind.accessed_as(s.kind))
        .unwrap();
    let mut value = rng.pick(s.legal);
    let mut vr = s.vr;
    let mut legal_value = true;
    let mut nvr = 1;
    let mut null_values = false;
    match rng.below(8) {
        0 if s.kind == Kind::Real => {
            value = rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
            legal_value = false;
        }
        1 if variable.min.is_some() => {
            value = variable.min.unwrap() - 1.0;
            legal_value = false;
        }
        1 if s.kind == Kind::Integer && !variable.items.is_empty() => {
            value = 99.0;
            legal_value = false;
        }
        2 => {
            vr = 987_654;
            legal_value = false;
        }
        3 => {
            null_values = true;
            legal_value = false;
        }
        4 => nvr = 0,
        5 => {
            nvr = MAX_ARRAY_ELEMENTS + 1;
            legal_value = false;
        }
        _ => {}
    }
    let vrs = [vr];
    let status = unsafe {
        match s.kind {
            Kind::Real => {
                let v = [value];
                let p = if null_values { null() } else { v.as_ptr() };
                fmi2_set_real(c, vrs.as_ptr(), nvr, p)
            }
            Kind::Integer | Kind::Enumeration => {
                let v = [value as i32];
                let p = if null_values { null() } else { v.as_ptr() };
                fmi2_set_integer(c, vrs.as_ptr(), nvr, p)
            }
            _ => {
                let v = [value as i32];
                let p = if null_values { null() } else { v.as_ptr() };
                fmi2_set_boolean(c, vrs.as_ptr(), nvr, p)
            }
        }
    };
    let e = if !m.is_in(SETTERS) {
        Expect::Error
    } else if nvr == 0 {
        Expect::Ok
    } else if !legal_value || !m.is_in(s.allowed) {
        Expect::Error
    } else {
        next.values.insert((kind_code(s.kind), s.vr), value);
        Expect::Ok
    };
    (
        format!(
            "set {} vr {vr} = {value} (nvr = {nvr}, NULL values: {null_values})",
            variable.name
        ),
        status,
        e,
    )
}

/// params_file: empty (the defaults), a missing file or a device.
fn set_params_file(rng: &mut Rng, c: fmi2Component, m: &Model, next: &mut Model) -> Outcome {
    let options: [(&CStr, bool); 3] = [
        (c"", false),
        (c"/nonexistent/params.toml", true),
        (c"/dev/zero", true),
    ];
    let (value, bad) = rng.pick(&options);
    let p = value.as_ptr();
    let vrs = [vr("params_file")];
    let status = unsafe { fmi2_set_string(c, vrs.as_ptr(), 1, &p) };
    let e = if m.is_in(&[Instantiated, InitializationMode]) {
        next.bad_params_file = bad;
        Expect::Ok
    } else {
        Expect::Error
    };
    (format!("fmi2SetString(params_file = {value:?})"), status, e)
}

/// A getter of Reals: set values, outputs, an unknown VR, NULL, nvr = 0.
fn get_reals(rng: &mut Rng, c: fmi2Component, outputs: &[u32], m: &Model) -> Outcome {
    let mut vrs: Vec<u32> = m
        .values
        .keys()
        .filter(|(kind, _)| *kind == 0)
        .map(|&(_, vr)| vr)
        .collect();
    vrs.push(rng.pick(outputs));
    let mut expect_ok = true;
    let mut null_out = false;
    match rng.below(6) {
        0 => {
            vrs.push(55_555);
            expect_ok = false;
        }
        1 => {
            null_out = true;
            expect_ok = false;
        }
        2 => vrs.clear(),
        _ => {}
    }
    let mut out = vec![f64::from_bits(0x7ff8_dead_beef_0001); vrs.len()];
    let p = if null_out {
        null_mut()
    } else {
        out.as_mut_ptr()
    };
    let status = unsafe { fmi2_get_real(c, vrs.as_ptr(), vrs.len(), p) };
    let outputs_available = !(m.state == InitializationMode && m.bad_params_file);
    let e = if !m.is_in(GETTERS) || !expect_ok || (!vrs.is_empty() && !outputs_available) {
        Expect::Error
    } else {
        for (k, vr) in vrs.iter().enumerate() {
            if let Some(&v) = m.values.get(&(0, *vr)) {
                assert_eq!(out[k], v, "vr {vr} returns the value set last");
            } else {
                assert!(out[k].is_finite(), "output vr {vr} = {}", out[k]);
            }
        }
        Expect::Ok
    };
    if e == Expect::Error && status == fmi2Status::fmi2Error {
        assert!(
            out.iter().all(|x| x.to_bits() == 0x7ff8_dead_beef_0001),
            "a failed getter writes nothing"
        );
    }
    (
        format!("fmi2GetReal({vrs:?}, NULL out: {null_out})"),
        status,
        e,
    )
}

/// Integer and Boolean getters of set values.
fn get_integers_or_booleans(rng: &mut Rng, c: fmi2Component, m: &Model) -> Outcome {
    let mut kinds = [(1u8, Kind::Integer), (2u8, Kind::Boolean)];
    if rng.chance(50) {
        kinds.swap(0, 1);
    }
    let (code, _) = kinds[0];
    let vrs: Vec<u32> = m
        .values
        .keys()
        .filter(|(kind, _)| *kind == code)
        .map(|&(_, vr)| vr)
        .collect();
    let mut out = vec![i32::MIN; vrs.len()];
    let status = unsafe {
        if code == 1 {
            fmi2_get_integer(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        } else {
            fmi2_get_boolean(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        }
    };
    let e = if m.is_in(GETTERS) {
        if status == fmi2Status::fmi2OK {
            for (k, vr) in vrs.iter().enumerate() {
                assert_eq!(out[k] as f64, m.values[&(code, *vr)], "vr {vr}");
            }
        }
        Expect::Ok
    } else {
        Expect::Error
    };
    (format!("get kind {code} {vrs:?}"), status, e)
}

/// fmi2GetString of `params_file`.
fn get_params_file(c: fmi2Component, m: &Model) -> Outcome {
    let vrs = [vr("params_file")];
    let mut out: fmi2String = null();
    let status = unsafe { fmi2_get_string(c, vrs.as_ptr(), 1, &mut out) };
    let e = if m.is_in(GETTERS) {
        Expect::Ok
    } else {
        Expect::Error
    };
    ("fmi2GetString(params_file)".into(), status, e)
}

/// fmi2DoStep: at the FMU time or not, h > 0 or not, within stopTime or not.
fn do_step(
    rng: &mut Rng,
    c: fmi2Component,
    m: &Model,
    next: &mut Model,
    counts: &mut StepCounts,
) -> Outcome {
    let h = rng.pick(&[1e-5, 2e-5, 5e-5]);
    let (t, h, valid) = match rng.below(8) {
        0 => (m.time + 1e-3, h, false),
        1 => (
            m.time,
            rng.pick(&[0.0, -1e-5, f64::NAN, f64::INFINITY]),
            false,
        ),
        2 => (f64::NAN, h, false),
        _ => (m.time, h, true),
    };
    // The FMU's communication-point tolerance (instance.rs `is_close`): a few ulps past stopTime is
    // still stopTime.
    let within_stop = m.stop.is_none_or(|stop| {
        t + h <= stop || (t + h - stop).abs() <= 1e-12_f64.max(1e-9 * stop.abs())
    });
    let status = unsafe { fmi2_do_step(c, t, h, rng.below(2) as i32) };
    let e = if m.is_in(&[StepComplete]) && valid && within_stop {
        counts.steps += 1;
        match status {
            fmi2Status::fmi2OK => {
                next.time = t + h;
                next.last_successful_time = t + h;
            }
            fmi2Status::fmi2Discard => {
                counts.discards += 1;
                let mut last = f64::NAN;
                unsafe {
                    fmi2_get_real_status(
                        c,
                        fmi2StatusKind::fmi2LastSuccessfulTime as i32,
                        &mut last,
                    )
                };
                assert!(
                    last >= t && last <= t + h,
                    "last successful time {last:e} outside [{t:e}, {:e}]",
                    t + h
                );
                next.state = StepFailed;
                next.time = last;
                next.last_successful_time = last;
            }
            _ => {}
        }
        Expect::Step
    } else {
        Expect::Error
    };
    (
        format!("fmi2DoStep({t}, {h}) at FMU time {}", m.time),
        status,
        e,
    )
}

/// The status functions: the defined kinds, undefined ones, NULL.
fn status_function(rng: &mut Rng, c: fmi2Component, m: &Model) -> Outcome {
    let which = rng.below(5);
    let null_value = rng.chance(15);
    let kind = rng.pick(&[0, 1, 2, 3, 4, -1, 99]);
    let status = unsafe {
        match which {
            0 => {
                let mut v = fmi2Status::fmi2OK;
                let p = if null_value { null_mut() } else { &mut v };
                fmi2_get_status(c, kind, p)
            }
            1 => {
                let mut v = f64::NAN;
                let p = if null_value { null_mut() } else { &mut v };
                let s = fmi2_get_real_status(c, kind, p);
                if s == fmi2Status::fmi2OK {
                    assert_eq!(v, m.last_successful_time);
                }
                s
            }
            2 => {
                let mut v = 0;
                let p = if null_value { null_mut() } else { &mut v };
                fmi2_get_integer_status(c, kind, p)
            }
            3 => {
                let mut v = -1;
                let p = if null_value { null_mut() } else { &mut v };
                let s = fmi2_get_boolean_status(c, kind, p);
                if s == fmi2Status::fmi2OK {
                    assert_eq!(v != 0, matches!(m.state, StepFailed | Terminated));
                }
                s
            }
            _ => {
                let mut v: fmi2String = null();
                let p = if null_value { null_mut() } else { &mut v };
                fmi2_get_string_status(c, kind, p)
            }
        }
    };
    let defined = (which == 1 && kind == fmi2StatusKind::fmi2LastSuccessfulTime as i32)
        || (which == 3 && kind == fmi2StatusKind::fmi2Terminated as i32);
    let e = if !m.is_in(STATUS) || null_value {
        Expect::Error
    } else if defined {
        Expect::Ok
    } else {
        Expect::Discard
    };
    (
        format!("status function {which}(kind {kind}, NULL: {null_value})"),
        status,
        e,
    )
}

/// The functions this FMU does not provide, fmi2CancelStep, and the derivative functions with an order outside
/// their range: Error in every state.
fn unsupported_function(rng: &mut Rng, c: fmi2Component) -> Outcome {
    let vrs = [vr("T_in")];
    let order = [3];
    let mut x = [0.0];
    let status = unsafe {
        match rng.below(4) {
            0 => fmi2_cancel_step(c),
            1 => fmi2_get_directional_derivative(
                c,
                vrs.as_ptr(),
                1,
                vrs.as_ptr(),
                1,
                x.as_ptr(),
                x.as_mut_ptr(),
            ),
            2 => fmi2_set_real_input_derivatives(c, vrs.as_ptr(), 1, order.as_ptr(), x.as_ptr()),
            _ => {
                fmi2_get_real_output_derivatives(c, vrs.as_ptr(), 1, order.as_ptr(), x.as_mut_ptr())
            }
        }
    };
    ("unsupported function".into(), status, Expect::Error)
}

/// fmi2GetFMUstate into a new or an existing state, or with a NULL pointer.
fn get_fmu_state(rng: &mut Rng, slot: &mut Slot, m: &Model) -> Outcome {
    if rng.chance(10) {
        let status = unsafe { fmi2_get_fmu_state(slot.c, null_mut()) };
        ("fmi2GetFMUstate(NULL)".into(), status, Expect::Error)
    } else if !slot.saved.is_empty() && rng.chance(30) {
        let i = rng.below(slot.saved.len());
        let status = unsafe { fmi2_get_fmu_state(slot.c, &mut slot.saved[i].state) };
        slot.saved[i].model = m.clone();
        ("fmi2GetFMUstate(existing)".into(), status, Expect::Ok)
    } else {
        let mut state: fmi2FMUstate = null_mut();
        let status = unsafe { fmi2_get_fmu_state(slot.c, &mut state) };
        if slot.saved.len() < 4 {
            slot.saved.push(Saved {
                state,
                model: m.clone(),
            });
        } else {
            unsafe { fmi2_free_fmu_state(slot.c, &mut state) };
        }
        ("fmi2GetFMUstate(new)".into(), status, Expect::Ok)
    }
}

/// fmi2SetFMUstate of a saved state, or fmi2FreeFMUstate of it.
fn set_or_free_fmu_state(rng: &mut Rng, slot: &mut Slot, next: &mut Model) -> Outcome {
    let i = rng.below(slot.saved.len());
    if rng.chance(20) {
        let mut s = slot.saved.swap_remove(i);
        let status = unsafe { fmi2_free_fmu_state(slot.c, &mut s.state) };
        assert!(s.state.is_null());
        ("fmi2FreeFMUstate".into(), status, Expect::Ok)
    } else {
        let status = unsafe { fmi2_set_fmu_state(slot.c, slot.saved[i].state) };
        *next = slot.saved[i].model.clone();
        ("fmi2SetFMUstate".into(), status, Expect::Ok)
    }
}

/// Serialize this instance and deserialize into another one (or itself), intact or corrupted.
fn transfer_state(
    rng: &mut Rng,
    slots: &mut [Option<Slot>],
    calls: &mut u64,
    k: usize,
    before: &[u8],
    m: &Model,
) -> String {
    let target = rng.below(slots.len());
    let corrupt = rng.chance(40);
    let mut bytes = before.to_vec();
    if corrupt {
        match rng.below(3) {
            0 => bytes.truncate(rng.below(bytes.len())),
            1 => {
                let i = rng.below(bytes.len());
                bytes[i] ^= 1 << rng.below(8);
            }
            _ => bytes.push(0),
        }
    }
    let Some(other) = slots[target].as_mut() else {
        return "deserialize into a freed slot: skipped".into();
    };
    let other_before = fingerprint(other.c);
    let mut state: fmi2FMUstate = null_mut();
    let status = unsafe {
        fmi2_deserialize_fmu_state(
            other.c,
            bytes.as_ptr() as *const fmi2Byte,
            bytes.len(),
            &mut state,
        )
    };
    *calls += 1;
    if corrupt {
        assert_eq!(status, fmi2Status::fmi2Error, "a corrupted blob is refused");
        assert!(state.is_null());
        assert_eq!(fingerprint(other.c), other_before);
        return "fmi2DeSerializeFMUstate(corrupted)".into();
    }
    assert_eq!(status, fmi2Status::fmi2OK);
    let status = unsafe { fmi2_set_fmu_state(other.c, state) };
    assert_eq!(status, fmi2Status::fmi2OK);
    unsafe { fmi2_free_fmu_state(other.c, &mut state) };
    *calls += 2;
    // The other instance now holds exactly this one's state.
    assert_eq!(fingerprint(other.c), before);
    other.model = m.clone();
    format!("serialize slot {k} into slot {target}")
}

/// Free the instance in whatever state it is; NULL is a no-op.
fn free_instance(slots: &mut [Option<Slot>], calls: &mut u64, k: usize) -> String {
    unsafe { fmi2_free_instance(null_mut()) };
    let slot = slots[k].take().unwrap();
    free(slot);
    *calls += 2;
    "fmi2FreeInstance".into()
}

/// A NULL instance is an error for every function that takes one.
fn null_instance(rng: &mut Rng) -> Outcome {
    let status = unsafe {
        match rng.below(3) {
            0 => fmi2_do_step(null_mut(), 0.0, 1e-5, 1),
            1 => fmi2_reset(null_mut()),
            _ => fmi2_get_real(null_mut(), null(), 0, null_mut()),
        }
    };
    ("NULL instance".into(), status, Expect::Error)
}

impl Slot {
    fn sink_last(&self) -> Vec<String> {
        let lines = self._sink.lines.lock().unwrap();
        lines
            .iter()
            .rev()
            .take(3)
            .map(|l| l.message.clone())
            .collect()
    }
}

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn random_call_sequences_follow_the_fmi2_cs_state_machine() {
    let calls: u64 = env_or("GEARTRAIN_PROPERTY_CALLS", 100_000);
    let seed: u64 = env_or("GEARTRAIN_PROPERTY_SEED", 0x9E37_79B9_7F4A_7C15);
    let mut run = Run {
        rng: Rng(seed | 1),
        slots: (0..4).map(|_| instantiate(GUID, 1)).collect(),
        settables: settables(),
        outputs: real_outputs(),
        check_every: env_or("GEARTRAIN_PROPERTY_CHECK_EVERY", 4),
        calls: 0,
        errors: 0,
        fingerprinted: 0,
        step_counts: StepCounts::default(),
    };
    let mut visited = BTreeMap::<String, u64>::new();
    while run.calls < calls {
        let k = run.rng.below(run.slots.len());
        let state = run.slots[k].as_ref().map(|s| s.model.state);
        let before_calls = run.calls;
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run.step(k)));
        match result {
            Ok(_) => {}
            Err(e) => {
                eprintln!(
                    "failed at call {before_calls} (seed {seed:#x}, slot {k}, state {state:?})"
                );
                std::panic::resume_unwind(e);
            }
        }
        *visited.entry(format!("{state:?}")).or_default() += 1;
    }
    for slot in run.slots.into_iter().flatten() {
        free(slot);
    }
    eprintln!(
        "{} calls, {} refused with fmi2Error ({} of them checked unchanged byte for byte), {} legal steps of which {} discarded; calls per state: {visited:?}",
        run.calls, run.errors, run.fingerprinted, run.step_counts.steps, run.step_counts.discards
    );
    assert!(run.calls >= calls);
    // The run reached every state of the model and both step outcomes.
    for s in ANY {
        assert!(
            visited
                .get(&format!("Some({s:?})"))
                .is_some_and(|&n| n > 100),
            "state {s:?} visited too rarely: {visited:?}"
        );
    }
    assert!(
        run.step_counts.steps > 1000 && run.step_counts.discards > 0,
        "{} steps, {} discards",
        run.step_counts.steps,
        run.step_counts.discards
    );
}
