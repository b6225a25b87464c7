//! One FMU instance: the FMI 2.0 Co-Simulation state machine (FMI 2.0 §4.2.4) with the allowed-state mask of every
//! function, the time bookkeeping of `fmi2DoStep`, the importer's values, and the owner of the model.
//!
//! Every method returns `Fmi2Result`; a rejected call logs why (naming the variable, the value and the rule) and
//! changes nothing, so the instance stays in its state.

use crate::description::{Causality, Kind, Variability};
use crate::experiment::Experiment;
use crate::logger::{Logger, Standard};
use crate::model::{Context, Model, StepFailure};
use crate::pending::Pending;
use crate::status::{Fmi2Error, Fmi2Res, Fmi2Result};
use crate::sys::fmi2Status;
use crate::variables::{
    MAX_INPUT_DERIVATIVE_ORDER, Value, VariableIndex, VariableStore, check_value,
};
use serde::{Deserialize, Serialize};
use std::ffi::CString;
use std::path::PathBuf;

/// The states of FMI 2.0 §4.2.4 (Co-Simulation), plus the error state that a failed or panicking call leaves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ModelState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
}

impl ModelState {
    const fn bit(self) -> u16 {
        1 << self as u16
    }
}

const INSTANTIATED: u16 = ModelState::Instantiated.bit();
const INITIALIZATION_MODE: u16 = ModelState::InitializationMode.bit();
const STEP_COMPLETE: u16 = ModelState::StepComplete.bit();
const STEP_IN_PROGRESS: u16 = ModelState::StepInProgress.bit();
const STEP_FAILED: u16 = ModelState::StepFailed.bit();
const STEP_CANCELED: u16 = ModelState::StepCanceled.bit();
const TERMINATED: u16 = ModelState::Terminated.bit();
const ERROR: u16 = ModelState::Error.bit();
const ANY: u16 = INSTANTIATED
    | INITIALIZATION_MODE
    | STEP_COMPLETE
    | STEP_IN_PROGRESS
    | STEP_FAILED
    | STEP_CANCELED
    | TERMINATED
    | ERROR;

/// Every FMI function that takes an instance; [`Call::allowed`] is its allowed-state mask (FMI.md §6, the same as the
/// Reference-FMUs masks).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    /// `fmi3GetInt64`: the enumerations of FMI 3.0 (FMI 2.0 reads them with `fmi2GetInteger`).
    GetInt64,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    /// `fmi3SetInt64`: the enumerations of FMI 3.0.
    SetInt64,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// The C name of the function.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetInt64 => "fmi3GetInt64",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetInt64 => "fmi3SetInt64",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The C name of the FMI 3.0 function that does the same, for an instance created by `fmi3InstantiateCoSimulation`
    /// (`fmi2SetupExperiment`'s values arrive with `fmi3EnterInitializationMode`); the FMI 2.0 name for a function
    /// FMI 3.0 does not have.
    pub fn fmi3_name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi3SetDebugLogging",
            Call::SetupExperiment | Call::EnterInitializationMode => "fmi3EnterInitializationMode",
            Call::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call::Terminate => "fmi3Terminate",
            Call::Reset => "fmi3Reset",
            Call::GetReal => "fmi3GetFloat64",
            Call::GetInteger => "fmi3GetInt32",
            Call::GetBoolean => "fmi3GetBoolean",
            Call::GetString => "fmi3GetString",
            Call::SetReal => "fmi3SetFloat64",
            Call::SetInteger => "fmi3SetInt32",
            Call::SetBoolean => "fmi3SetBoolean",
            Call::SetString => "fmi3SetString",
            Call::GetFMUstate => "fmi3GetFMUState",
            Call::SetFMUstate => "fmi3SetFMUState",
            Call::FreeFMUstate => "fmi3FreeFMUState",
            Call::SerializedFMUstateSize => "fmi3SerializedFMUStateSize",
            Call::SerializeFMUstate => "fmi3SerializeFMUState",
            Call::DeSerializeFMUstate => "fmi3DeserializeFMUState",
            Call::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            Call::GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
            Call::DoStep => "fmi3DoStep",
            other => other.name(),
        }
    }

    /// The states in which the function may be called.
    pub fn allowed(self) -> u16 {
        const GETTERS: u16 =
            INITIALIZATION_MODE | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
        const SETTERS: u16 = INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE;
        const STATUS: u16 = STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED;
        match self {
            Call::SetDebugLogging => ANY,
            Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,
            Call::ExitInitializationMode => INITIALIZATION_MODE,
            Call::Terminate => STEP_COMPLETE | STEP_FAILED,
            Call::Reset
            | Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate => ANY & !STEP_IN_PROGRESS,
            Call::GetReal
            | Call::GetInteger
            | Call::GetInt64
            | Call::GetBoolean
            | Call::GetString => GETTERS,
            Call::SetReal
            | Call::SetInteger
            | Call::SetInt64
            | Call::SetBoolean
            | Call::SetString => SETTERS,
            Call::GetDirectionalDerivative => GETTERS & !ERROR,
            Call::SetRealInputDerivatives => SETTERS,
            Call::GetRealOutputDerivatives => {
                STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED
            }
            Call::DoStep => STEP_COMPLETE,
            Call::CancelStep => STEP_IN_PROGRESS,
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => STATUS,
        }
    }
}

/// Is `a` the same communication point as `b`? Masters add step sizes in floating point, so allow a few ulps
/// of accumulated round-off relative to the time (and 1e-12 s absolute near t = 0), no more.
pub fn is_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12_f64.max(1e-9 * a.abs().max(b.abs()))
}

/// The whole evolving state of an instance: what `fmi2GetFMUstate` saves.
pub struct SavedState<M: Model> {
    pub state: ModelState,
    pub time: f64,
    pub last_successful_time: f64,
    pub experiment: Experiment,
    pub store: VariableStore,
    pub pending: Pending,
    pub model: Option<M::Snapshot>,
}

/// What the model sees of an instance, borrowed field by field so that the model itself can be borrowed mutably.
macro_rules! context {
    ($instance:ident) => {
        Context {
            resources: $instance.resources.as_deref(),
            experiment: &$instance.experiment,
            time: $instance.time,
            logger: &$instance.logger,
        }
    };
}

/// One FMU instance of model `M` (`fmi2Component` points to a `Box<ModelInstance<M>>`).
pub struct ModelInstance<M: Model> {
    name: String,
    resources: Option<PathBuf>,
    pub(crate) logger: Logger,
    state: ModelState,
    index: VariableIndex,
    store: VariableStore,
    experiment: Experiment,
    /// The FMU time [s]: the end of the last completed step.
    time: f64,
    last_successful_time: f64,
    pending: Pending,
    model: Option<M>,
    /// Strings handed out by `fmi2GetString`, valid until the next call on this instance.
    returned_strings: Vec<CString>,
}

impl<M: Model> ModelInstance<M> {
    /// A new instance in state Instantiated with all start values. Fails (with a message for the logger) only if
    /// the model description and the model disagree ([`Model::check_description`]).
    pub fn new(name: &str, resources: Option<PathBuf>, logger: Logger) -> Result<Self, String> {
        M::check_description()?;
        Ok(ModelInstance {
            name: name.to_string(),
            resources,
            logger,
            state: ModelState::Instantiated,
            index: VariableIndex::new(M::DESCRIPTION.variables),
            store: VariableStore::new(M::DESCRIPTION),
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            pending: Pending {
                rebuild: true,
                ..Pending::default()
            },
            model: None,
            returned_strings: Vec::new(),
        })
    }

    /// The instance name given to `fmi2Instantiate`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The current model state.
    pub fn state(&self) -> ModelState {
        self.state
    }

    /// The FMU time [s]: the end of the last completed step (the value of FMI 3.0's independent variable).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The C name of `call` in the standard this instance was created through.
    pub fn name_of(&self, call: Call) -> &'static str {
        match self.logger.standard() {
            Standard::Fmi2 => call.name(),
            Standard::Fmi3 => call.fmi3_name(),
        }
    }

    /// May `call` be made in the current state?
    pub fn is_allowed(&self, call: Call) -> bool {
        call.allowed() & self.state.bit() != 0
    }

    /// Log an error message and return `Err(Error)`.
    pub fn error<T>(&self, message: &str) -> Result<T, Fmi2Error> {
        self.logger.log(fmi2Status::fmi2Error, message);
        Err(Fmi2Error::Error)
    }

    /// Log one line in `logCalls` (formatted only when that category is on).
    pub fn log_call(&self, message: impl FnOnce() -> String) {
        if self.logger.is_enabled(fmi2Status::fmi2OK, "logCalls") {
            self.logger
                .log_in(fmi2Status::fmi2OK, "logCalls", &message());
        }
    }

    /// The state check every export does first.
    pub fn check_call(&self, call: Call) -> Fmi2Result {
        if !self.is_allowed(call) {
            return self.error(&format!(
                "{}: Illegal call sequence (state = {:?})",
                self.name_of(call),
                self.state
            ));
        }
        Ok(Fmi2Res::OK)
    }

    /// After a caught panic: log it and move to the error state.
    pub fn on_panic(&mut self, call: Call, message: &str) {
        self.logger.log(
            fmi2Status::fmi2Error,
            &format!("{}: internal error (panic): {message}", self.name_of(call)),
        );
        self.state = ModelState::Error;
    }

    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[String]) -> Fmi2Result {
        match self.logger.set_debug_logging(logging_on, categories) {
            Ok(()) => Ok(Fmi2Res::OK),
            Err(message) => self.error(&message),
        }
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi2Result {
        let call = self.name_of(Call::SetupExperiment);
        if !start_time.is_finite() {
            return self.error(&format!("{call}: startTime = {start_time} is not finite"));
        }
        if let Some(tol) = tolerance
            && !(tol > 0.0 && tol < 1.0)
        {
            return self.error(&format!(
                "{call}: tolerance = {tol} is outside the allowed range (0, 1)"
            ));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return self.error(&format!(
                "{call}: stopTime = {stop:.16e} must be finite and not before startTime = {start_time:.16e}"
            ));
        }
        self.experiment = Experiment {
            tolerance,
            start_time,
            stop_time,
        };
        self.time = start_time;
        self.last_successful_time = start_time;
        self.pending.rebuild = true;
        Ok(Fmi2Res::OK)
    }

    pub fn enter_initialization_mode(&mut self) -> Fmi2Result {
        self.state = ModelState::InitializationMode;
        self.time = self.experiment.start_time;
        Ok(Fmi2Res::OK)
    }

    /// Build (or rebuild) the model from the current values when something changed.
    fn ensure_model(&mut self) -> Fmi2Result {
        if self.model.is_some() && !self.pending.rebuild {
            return Ok(Fmi2Res::OK);
        }
        // Inputs set before the first step are anchored at the start time; a failed build changes nothing.
        let unresolved = self.store.clone();
        self.store.resolve_anchors(self.experiment.start_time);
        let context = context!(self);
        match M::build(&context, &mut self.store) {
            Ok(model) => {
                self.model = Some(model);
                self.pending = Pending::default();
                Ok(Fmi2Res::OK)
            }
            Err(message) => {
                self.store = unresolved;
                self.error(&message)
            }
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Fmi2Result {
        self.ensure_model()?;
        self.state = ModelState::StepComplete;
        self.time = self.experiment.start_time;
        self.last_successful_time = self.time;
        Ok(Fmi2Res::OK)
    }

    pub fn terminate(&mut self) -> Fmi2Result {
        self.state = ModelState::Terminated;
        Ok(Fmi2Res::OK)
    }

    /// `fmi2Reset`: back to Instantiated with every start value restored and no model.
    pub fn reset(&mut self) -> Fmi2Result {
        self.state = ModelState::Instantiated;
        self.store = VariableStore::new(M::DESCRIPTION);
        self.experiment = Experiment::default();
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.pending = Pending {
            rebuild: true,
            ..Pending::default()
        };
        self.model = None;
        self.returned_strings.clear();
        Ok(Fmi2Res::OK)
    }

    /// Resolve all value references first, so that nothing is written when one of them is bad.
    fn resolve(&self, call: Call, accessor: Kind, vrs: &[u32]) -> Result<(), Fmi2Error> {
        for &vr in vrs {
            if self.index.find(accessor, vr).is_none() {
                return self.error(&format!(
                    "{}: unknown value reference {vr} (no {accessor:?} variable has it)",
                    self.name_of(call)
                ));
            }
        }
        Ok(())
    }

    /// The common getter: `write(k, value)` fills element k of the importer's array.
    pub fn get(
        &mut self,
        call: Call,
        accessor: Kind,
        vrs: &[u32],
        mut write: impl FnMut(usize, Value),
    ) -> Fmi2Result {
        self.resolve(call, accessor, vrs)?;
        // First make sure every requested value exists, so that the importer's array is written only on success.
        let variables = M::DESCRIPTION.variables;
        let is_output = |i: usize| variables[i].causality == Causality::Output;
        let wants_outputs = vrs
            .iter()
            .any(|&vr| self.index.find(accessor, vr).is_some_and(is_output));
        if wants_outputs {
            if self.state == ModelState::InitializationMode {
                self.ensure_model()?;
            }
            if self.model.is_none() {
                return self.error(&format!(
                    "{}: the outputs have no value: the model was not set up",
                    self.name_of(call)
                ));
            }
        }
        if wants_outputs
            && self.pending.inputs
            && let Some(model) = self.model.as_mut()
        {
            model.stage_inputs(&self.store);
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let Some(i) = self.index.find(accessor, vr) else {
                continue;
            };
            match self.model.as_mut() {
                Some(model) if is_output(i) => write(k, model.output(i, &self.store)),
                _ => write(k, self.store.get(i).clone()),
            }
        }
        Ok(Fmi2Res::OK)
    }

    /// `fmi2GetString` keeps the returned strings alive in the instance until the next call.
    pub fn get_strings(&mut self, vrs: &[u32]) -> Result<Vec<*const std::ffi::c_char>, Fmi2Error> {
        let mut strings = Vec::with_capacity(vrs.len());
        self.get(Call::GetString, Kind::String, vrs, |_, value| {
            if let Value::String(s) = value {
                strings.push(crate::logger::c_string(&s));
            }
        })?;
        self.returned_strings = strings;
        Ok(self.returned_strings.iter().map(|s| s.as_ptr()).collect())
    }

    /// The common setter: checks every value first (known VR, settable in this state, finite, in range), then
    /// stores all of them.
    pub fn set(
        &mut self,
        call: Call,
        accessor: Kind,
        vrs: &[u32],
        value: impl Fn(usize) -> Value,
    ) -> Fmi2Result {
        self.resolve(call, accessor, vrs)?;
        for (k, &vr) in vrs.iter().enumerate() {
            let i = self.index.find(accessor, vr).ok_or(Fmi2Error::Error)?;
            let v = &M::DESCRIPTION.variables[i];
            let allowed = match self.state {
                ModelState::Instantiated => v.settable.instantiated,
                ModelState::InitializationMode => v.settable.initialization,
                ModelState::StepComplete => v.settable.step_complete,
                _ => false,
            };
            if !allowed {
                let what = match (v.causality, v.variability) {
                    (Causality::Parameter, Variability::Fixed) => {
                        format!(
                            "fixed parameter \"{}\" cannot be set after initialization",
                            v.name
                        )
                    }
                    (Causality::Output, _) => {
                        format!("\"{}\" is an output and cannot be set", v.name)
                    }
                    _ => format!(
                        "variable \"{}\" cannot be set in state {:?}",
                        v.name, self.state
                    ),
                };
                return self.error(&format!("{}: {what}", self.name_of(call)));
            }
            if let Err(message) =
                check_value(v, &value(k)).and_then(|()| M::check_value(v, &value(k)))
            {
                return self.error(&format!("{}: {message}", self.name_of(call)));
            }
        }
        for (k, &vr) in vrs.iter().enumerate() {
            let i = self.index.find(accessor, vr).ok_or(Fmi2Error::Error)?;
            self.store.set(i, value(k));
            if M::DESCRIPTION.variables[i].causality == Causality::Input {
                self.store.anchor(i, self.anchor_time());
            }
            match (self.state, M::DESCRIPTION.variables[i].causality) {
                (ModelState::StepComplete, Causality::Input) => self.pending.inputs = true,
                (ModelState::StepComplete, _) => self.pending.tunables = true,
                _ => self.pending.rebuild = true,
            }
        }
        Ok(Fmi2Res::OK)
    }

    /// Where an input value or derivative set now is anchored: the communication point, or the start time
    /// (`None`) before the first step.
    fn anchor_time(&self) -> Option<f64> {
        (self.state == ModelState::StepComplete).then_some(self.time)
    }

    /// `fmi2SetRealInputDerivatives`: checks every entry first (a continuous Real input, an order in
    /// 1..=[`MAX_INPUT_DERIVATIVE_ORDER`], a finite value; `canInterpolateInputs` declared), then stores all of them
    /// and anchors each input's polynomial at the current communication point.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Fmi2Result {
        let call = Call::SetRealInputDerivatives;
        if !M::DESCRIPTION.can_interpolate_inputs {
            return self.error(&format!(
                "{}: not supported (canInterpolateInputs=false: inputs are held over a step)",
                call.name()
            ));
        }
        self.resolve(call, Kind::Real, vrs)?;
        let mut entries = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let i = self.index.find(Kind::Real, vr).ok_or(Fmi2Error::Error)?;
            let v = &M::DESCRIPTION.variables[i];
            if v.causality != Causality::Input {
                return self.error(&format!(
                    "{}: \"{}\" (value reference {vr}) is not an input: only the continuous inputs take derivatives",
                    call.name(),
                    v.name
                ));
            }
            if v.variability != Variability::Continuous {
                return self.error(&format!(
                    "{}: \"{}\" is a discrete input: it changes only at communication points and has no derivative",
                    call.name(),
                    v.name
                ));
            }
            let max = MAX_INPUT_DERIVATIVE_ORDER as i32;
            if !(1..=max).contains(&order) {
                return self.error(&format!(
                    "{}: order {order} of \"{}\" is outside the allowed range [1, {max}]",
                    call.name(),
                    v.name
                ));
            }
            if !value.is_finite() {
                return self.error(&format!(
                    "{}: derivative of order {order} of \"{}\" = {value} is not a finite number",
                    call.name(),
                    v.name
                ));
            }
            entries.push((i, order as usize, value));
        }
        let anchor = self.anchor_time();
        for (i, order, value) in entries {
            self.store.set_derivative(i, order, value);
            self.store.anchor(i, anchor);
        }
        if !vrs.is_empty() {
            match self.state {
                ModelState::StepComplete => self.pending.inputs = true,
                _ => self.pending.rebuild = true,
            }
        }
        Ok(Fmi2Res::OK)
    }

    /// `fmi2GetRealOutputDerivatives`: checks every entry first (a Real output, an order in
    /// 1..=`maxOutputDerivativeOrder`), then asks the model for each; `values` is written only on success.
    pub fn get_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Fmi2Result {
        let call = Call::GetRealOutputDerivatives;
        let max = M::DESCRIPTION.max_output_derivative_order;
        if max == 0 {
            return self.error(&format!(
                "{}: not supported (maxOutputDerivativeOrder=0)",
                call.name()
            ));
        }
        self.resolve(call, Kind::Real, vrs)?;
        let mut entries = Vec::with_capacity(vrs.len());
        for (&vr, &order) in vrs.iter().zip(orders) {
            let i = self.index.find(Kind::Real, vr).ok_or(Fmi2Error::Error)?;
            let v = &M::DESCRIPTION.variables[i];
            if v.causality != Causality::Output {
                return self.error(&format!(
                    "{}: \"{}\" (value reference {vr}) is not an output",
                    call.name(),
                    v.name
                ));
            }
            if !(order >= 1 && order as u32 <= max) {
                return self.error(&format!(
                    "{}: order {order} of \"{}\" is outside the allowed range [1, {max}] (maxOutputDerivativeOrder)",
                    call.name(),
                    v.name
                ));
            }
            entries.push((i, order as u32));
        }
        let Some(model) = self.model.as_mut() else {
            return self.error(&format!("{}: the model was not set up", call.name()));
        };
        if self.pending.inputs {
            model.stage_inputs(&self.store);
        }
        let mut results = Vec::with_capacity(entries.len());
        for (i, order) in entries {
            match model.output_derivative(i, order, &self.store) {
                Ok(x) => results.push(x),
                Err(message) => return self.error(&format!("{}: {message}", call.name())),
            }
        }
        values.copy_from_slice(&results);
        Ok(Fmi2Res::OK)
    }

    /// Hand the inputs and tunable parameters set since the last step to the model.
    fn apply_pending(&mut self) -> Fmi2Result {
        if !(self.pending.inputs || self.pending.tunables) {
            return Ok(Fmi2Res::OK);
        }
        let call = self.name_of(Call::DoStep);
        let context = context!(self);
        let Some(model) = self.model.as_mut() else {
            return self.error(&format!("{call}: the model was not set up"));
        };
        match model.apply_changes(&context, &self.store, &mut self.pending) {
            Ok(()) => Ok(Fmi2Res::OK),
            Err(message) => self.error(&format!("{call}: {message}")),
        }
    }

    /// `fmi2DoStep`: integrate from the current communication point to exactly `t + h` with the inputs held.
    pub fn do_step(&mut self, t: f64, h: f64) -> Fmi2Result {
        let call = self.name_of(Call::DoStep);
        self.log_call(|| {
            format!(
                "{call}(currentCommunicationPoint = {t:.16e}, communicationStepSize = {h:.16e})"
            )
        });
        if !t.is_finite() || !is_close(t, self.time) {
            return self.error(&format!(
                "{call}: currentCommunicationPoint = {t:.16e} does not match the FMU time {:.16e}",
                self.time
            ));
        }
        if !(h > 0.0 && h.is_finite()) {
            return self.error(&format!(
                "{call}: communicationStepSize = {h:.16e} must be > 0 and finite"
            ));
        }
        let target = t + h;
        if let Some(stop) = self.experiment.stop_time
            && target > stop
            && !is_close(target, stop)
        {
            return self.error(&format!(
                "{call}: t + h = {target:.16e} passes stopTime = {stop:.16e}"
            ));
        }
        self.apply_pending()?;
        let Some(model) = self.model.as_mut() else {
            return self.error(&format!("{call}: the model was not set up"));
        };
        match model.advance_to(target) {
            Ok(()) => {
                self.time = target;
                self.last_successful_time = target;
                Ok(Fmi2Res::OK)
            }
            Err(StepFailure::Discard { time, reason }) => {
                // The model keeps its last accepted state, at `time`.
                self.time = time;
                self.last_successful_time = time;
                self.state = ModelState::StepFailed;
                self.logger.log(
                    fmi2Status::fmi2Discard,
                    &format!(
                        "{call}: step from {t:.16e} s to {target:.16e} s discarded: {reason}; last successful time {time:.16e} s"
                    ),
                );
                Err(Fmi2Error::Discard)
            }
            Err(StepFailure::Error(message)) => self.error(&format!("{call}: {message}")),
        }
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: true after a discarded step (the integrator cannot continue from
    /// there without a rollback) and after fmi2Terminate.
    pub fn terminated(&self) -> bool {
        matches!(self.state, ModelState::StepFailed | ModelState::Terminated)
    }

    /// `fmi2GetFMUstate`.
    pub fn save(&self) -> SavedState<M> {
        SavedState {
            state: self.state,
            time: self.time,
            last_successful_time: self.last_successful_time,
            experiment: self.experiment,
            store: self.store.clone(),
            pending: self.pending,
            model: self.model.as_ref().map(M::snapshot),
        }
    }

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, saved: &SavedState<M>) -> Fmi2Result {
        self.state = saved.state;
        self.time = saved.time;
        self.last_successful_time = saved.last_successful_time;
        self.experiment = saved.experiment;
        self.store = saved.store.clone();
        self.pending = saved.pending;
        self.model = saved.model.as_ref().map(M::from_snapshot);
        Ok(Fmi2Res::OK)
    }

    /// Is this GUID ours?
    pub fn guid_matches(guid: &str) -> bool {
        guid == M::DESCRIPTION.guid
    }
}
