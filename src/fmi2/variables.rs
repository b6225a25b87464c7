//! The values of the inputs and parameters as the importer set them, the lookup from value references to variables,
//! and the translation into the plain values of [`geartrain::cosim`] (and back for the outputs).

use super::description::*;
use geartrain::cosim::{
    self, Configuration, EffectiveParameters, Excitation, FrictionChoice, Inputs, Outputs,
    Overrides, SolverSettings, ThermalChoice, Tunables,
};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Where the value of an output variable comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputSlot {
    Real(usize),
    Contact(usize),
}

/// The variable of a value reference, per access kind: a dense table `vr → index + 1` (0 = none), so that a lookup
/// on the hot `fmi2GetReal` path costs one load.
#[derive(Debug, Clone)]
pub struct VariableIndex {
    real: Vec<u32>,
    integer: Vec<u32>,
    boolean: Vec<u32>,
    string: Vec<u32>,
    /// Per variable: the output slot, for outputs.
    outputs: Vec<Option<OutputSlot>>,
}

impl VariableIndex {
    /// Build the tables from [`VARIABLES`]. Fails (naming the variable) when an output has no co-simulation value,
    /// which the drift test also checks.
    pub fn new() -> Result<Self, String> {
        let mut index = VariableIndex {
            real: Vec::new(),
            integer: Vec::new(),
            boolean: Vec::new(),
            string: Vec::new(),
            outputs: vec![None; VARIABLES.len()],
        };
        for (i, v) in VARIABLES.iter().enumerate() {
            let table = match v.kind {
                Kind::Real => &mut index.real,
                Kind::Integer | Kind::Enumeration => &mut index.integer,
                Kind::Boolean => &mut index.boolean,
                Kind::String => &mut index.string,
            };
            let vr = v.value_reference as usize;
            if table.len() <= vr {
                table.resize(vr + 1, 0);
            }
            table[vr] = i as u32 + 1;
            if v.causality == Causality::Output {
                let slot = match v.kind {
                    Kind::Real => cosim::real_output_slot(v.name).map(OutputSlot::Real),
                    _ => cosim::integer_output_slot(v.name).map(OutputSlot::Contact),
                };
                index.outputs[i] = Some(slot.ok_or_else(|| {
                    format!("output variable \"{}\" has no value in the co-simulation facade (cosim.rs)", v.name)
                })?);
            }
        }
        Ok(index)
    }

    /// The index into [`VARIABLES`] of the variable with this value reference, read with `accessor`'s functions.
    pub fn find(&self, accessor: Kind, vr: u32) -> Option<usize> {
        let table = match accessor {
            Kind::Real => &self.real,
            Kind::Integer | Kind::Enumeration => &self.integer,
            Kind::Boolean => &self.boolean,
            Kind::String => &self.string,
        };
        match table.get(vr as usize) {
            Some(&i) if i > 0 => Some(i as usize - 1),
            _ => None,
        }
    }

    /// The output slot of variable `i`, if it is an output.
    pub fn output_slot(&self, i: usize) -> Option<OutputSlot> {
        self.outputs[i]
    }
}

/// The value references of `backlash.*` and `te_amplitude.*`, in the mesh order I, II, s–p, r–p.
const BACKLASH: [u32; 4] = [
    VR_BACKLASH_I,
    VR_BACKLASH_II,
    VR_BACKLASH_SP,
    VR_BACKLASH_RP,
];
const TE_AMPLITUDE: [u32; 4] = [
    VR_TE_AMPLITUDE_I,
    VR_TE_AMPLITUDE_II,
    VR_TE_AMPLITUDE_SP,
    VR_TE_AMPLITUDE_RP,
];

/// One value of any FMI type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// The current values of all inputs and parameters (entries of other variables are unused), and whether the
/// importer set each parameter explicitly (an explicitly set parameter overrides the value of `params_file`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VariableStore {
    values: Vec<Value>,
    set_explicitly: Vec<bool>,
}

fn start_value(v: &VariableInfo) -> Value {
    match v.start {
        Start::Real(x) => Value::Real(x),
        Start::Integer(n) => Value::Integer(n),
        Start::Boolean(b) => Value::Boolean(b),
        Start::String(s) => Value::String(s.to_string()),
        Start::None => match v.kind {
            Kind::Real => Value::Real(0.0),
            Kind::Integer | Kind::Enumeration => Value::Integer(0),
            Kind::Boolean => Value::Boolean(false),
            Kind::String => Value::String(String::new()),
        },
    }
}

/// Index of a variable by value reference within the table (for the fixed variables this module reads).
fn position(vr: u32, kind: Kind) -> usize {
    VARIABLES
        .iter()
        .position(|v| v.value_reference == vr && v.kind.accessed_as(kind))
        .unwrap_or_else(|| {
            panic!("value reference {vr} of kind {kind:?} is not in modelDescription.xml")
        })
}

impl Default for VariableStore {
    fn default() -> Self {
        Self::new()
    }
}

impl VariableStore {
    /// All start values of the model description.
    pub fn new() -> Self {
        VariableStore {
            values: VARIABLES.iter().map(start_value).collect(),
            set_explicitly: vec![false; VARIABLES.len()],
        }
    }

    /// The stored value of variable `i`.
    pub fn get(&self, i: usize) -> &Value {
        &self.values[i]
    }

    /// Store an importer-set value of variable `i`.
    pub fn set(&mut self, i: usize, value: Value) {
        self.values[i] = value;
        self.set_explicitly[i] = true;
    }

    fn real(&self, vr: u32) -> f64 {
        match self.values[position(vr, Kind::Real)] {
            Value::Real(x) => x,
            _ => unreachable!("value reference {vr} is a Real"),
        }
    }

    fn integer(&self, vr: u32) -> i32 {
        match self.values[position(vr, Kind::Integer)] {
            Value::Integer(n) => n,
            _ => unreachable!("value reference {vr} is an Integer"),
        }
    }

    fn boolean(&self, vr: u32) -> bool {
        match self.values[position(vr, Kind::Boolean)] {
            Value::Boolean(b) => b,
            _ => unreachable!("value reference {vr} is a Boolean"),
        }
    }

    fn string(&self, vr: u32) -> &str {
        match &self.values[position(vr, Kind::String)] {
            Value::String(s) => s,
            _ => unreachable!("value reference {vr} is a String"),
        }
    }

    fn explicit(&self, vr: u32, kind: Kind) -> bool {
        self.set_explicitly[position(vr, kind)]
    }

    fn real_override(&self, vr: u32) -> Option<f64> {
        self.explicit(vr, Kind::Real).then(|| self.real(vr))
    }

    /// The co-simulation inputs.
    pub fn inputs(&self) -> Inputs {
        Inputs {
            input_torque: self.real(VR_T_IN),
            output_torque: self.real(VR_T_OUT),
            omega: self.real(VR_OMEGA),
            shaft_speed: self.real(VR_W_IN),
            crack_length: self.real(VR_CRACK_LENGTH),
            crack_angle: self.real(VR_CRACK_ANGLE),
        }
    }

    /// The tunable physics parameters as stored.
    pub fn tunables(&self) -> Tunables {
        Tunables {
            damping_ratio: self.real(VR_DAMPING_RATIO),
            half_backlash: BACKLASH.map(|vr| self.real(vr)),
            te_amplitude: TE_AMPLITUDE.map(|vr| self.real(vr)),
            mu_constant: self.real(VR_FRICTION_MU_CONSTANT),
        }
    }

    /// The integrator settings: `solver.rtol` = 0 means "the tolerance of `fmi2SetupExperiment`", and without
    /// one the `<DefaultExperiment>` tolerance.
    pub fn solver(&self, experiment_tolerance: Option<f64>) -> SolverSettings {
        let rtol = match self.real(VR_SOLVER_RTOL) {
            x if x > 0.0 => x,
            _ => experiment_tolerance.or(DEFAULT_TOLERANCE).unwrap_or(1e-6),
        };
        SolverSettings {
            rtol,
            atol: self.real(VR_SOLVER_ATOL),
            max_steps: u64::try_from(self.integer(VR_SOLVER_MAX_STEPS)).unwrap_or(1),
        }
    }

    /// The configuration of a new co-simulation. `params_file` is resolved against the FMU's resources
    /// directory when it is relative.
    pub fn configuration(
        &self,
        resources: Option<&Path>,
        experiment_tolerance: Option<f64>,
    ) -> Result<Configuration, String> {
        let params_file = match self.string(VR_PARAMS_FILE).trim() {
            "" => None,
            name => {
                let path = PathBuf::from(name);
                Some(match (path.is_absolute(), resources) {
                    (true, _) | (false, None) => path,
                    (false, Some(dir)) => dir.join(path),
                })
            }
        };
        let excitation = match self.integer(VR_EXCITATION_INPUT) {
            EXCITATION_INPUT_OMEGA => Excitation::Omega,
            EXCITATION_INPUT_SHAFT_SPEED => Excitation::ShaftSpeed,
            other => {
                return Err(format!(
                    "excitation_input = {other} is not an item of ExcitationInput (1, 2)"
                ));
            }
        };
        let thermal = match self.integer(VR_THERMAL_MODE) {
            THERMAL_MODE_M1 => ThermalChoice::M1,
            THERMAL_MODE_M2 => ThermalChoice::M2,
            THERMAL_MODE_M3 => ThermalChoice::M3,
            other => {
                return Err(format!(
                    "thermal_mode = {other} is not an item of ThermalMode (1, 2, 3)"
                ));
            }
        };
        let friction = match self.integer(VR_FRICTION_MODEL) {
            FRICTION_MODEL_BENEDICT_KELLEY => FrictionChoice::BenedictKelley,
            FRICTION_MODEL_CONSTANT => FrictionChoice::Constant,
            FRICTION_MODEL_OFF => FrictionChoice::Off,
            other => {
                return Err(format!(
                    "friction_model = {other} is not an item of FrictionModel (1, 2, 3)"
                ));
            }
        };
        let overrides = Overrides {
            flash: self
                .explicit(VR_FLASH, Kind::Boolean)
                .then(|| self.boolean(VR_FLASH)),
            thermal_mode: self
                .explicit(VR_THERMAL_MODE, Kind::Integer)
                .then_some(thermal),
            friction: self
                .explicit(VR_FRICTION_MODEL, Kind::Integer)
                .then_some(friction),
            mu_constant: self.real_override(VR_FRICTION_MU_CONSTANT),
            damping_ratio: self.real_override(VR_DAMPING_RATIO),
            half_backlash: BACKLASH.map(|vr| self.real_override(vr)),
            te_amplitude: TE_AMPLITUDE.map(|vr| self.real_override(vr)),
        };
        Ok(Configuration {
            params_file,
            excitation,
            overrides,
            solver: self.solver(experiment_tolerance),
        })
    }

    /// After the co-simulation is built, store the parameter values in use, so that the getters report what the
    /// model runs with (e.g. the values of `params_file`). The explicit-set marks are kept.
    pub fn write_back(&mut self, effective: &EffectiveParameters) {
        let mut put = |vr: u32, kind: Kind, value: Value| {
            let i = position(vr, kind);
            self.values[i] = value;
        };
        put(VR_FLASH, Kind::Boolean, Value::Boolean(effective.flash));
        let thermal = match effective.thermal_mode {
            ThermalChoice::M1 => THERMAL_MODE_M1,
            ThermalChoice::M2 => THERMAL_MODE_M2,
            ThermalChoice::M3 => THERMAL_MODE_M3,
        };
        put(VR_THERMAL_MODE, Kind::Integer, Value::Integer(thermal));
        let friction = match effective.friction {
            FrictionChoice::BenedictKelley => FRICTION_MODEL_BENEDICT_KELLEY,
            FrictionChoice::Constant => FRICTION_MODEL_CONSTANT,
            FrictionChoice::Off => FRICTION_MODEL_OFF,
        };
        put(VR_FRICTION_MODEL, Kind::Integer, Value::Integer(friction));
        put(
            VR_FRICTION_MU_CONSTANT,
            Kind::Real,
            Value::Real(effective.mu_constant),
        );
        put(
            VR_DAMPING_RATIO,
            Kind::Real,
            Value::Real(effective.damping_ratio),
        );
        for (vr, x) in BACKLASH.into_iter().zip(effective.half_backlash) {
            put(vr, Kind::Real, Value::Real(x));
        }
        for (vr, x) in TE_AMPLITUDE.into_iter().zip(effective.te_amplitude) {
            put(vr, Kind::Real, Value::Real(x));
        }
    }
}

/// The value of an output variable.
pub fn output_value(outputs: &Outputs, slot: OutputSlot) -> Value {
    match slot {
        OutputSlot::Real(k) => Value::Real(outputs.real[k]),
        OutputSlot::Contact(m) => Value::Integer(outputs.contact[m] as i32),
    }
}

/// Check a value against the variable's type rules before it is stored: finite, inside [min, max], an
/// enumeration item. The message names the variable, the value and the allowed range.
pub fn check_value(v: &VariableInfo, value: &Value) -> Result<(), String> {
    let range = || {
        format!(
            "[{}, {}]",
            v.min.map_or("-inf".to_string(), |m| format!("{m}")),
            v.max.map_or("inf".to_string(), |m| format!("{m}"))
        )
    };
    let unit = if v.unit.is_empty() || v.unit == "1" {
        String::new()
    } else {
        format!(" {}", v.unit)
    };
    match value {
        Value::Real(x) => {
            if !x.is_finite() {
                return Err(format!(
                    "{} = {x} is not a finite number (allowed range {}{unit})",
                    v.name,
                    range()
                ));
            }
            if v.min.is_some_and(|m| *x < m) || v.max.is_some_and(|m| *x > m) {
                return Err(format!(
                    "{} = {x}{unit} is outside the allowed range {}{unit}",
                    v.name,
                    range()
                ));
            }
        }
        Value::Integer(n) => {
            let x = f64::from(*n);
            if v.kind == Kind::Enumeration {
                if !v.items.contains(n) {
                    return Err(format!(
                        "{} = {n} is not an item of its enumeration (allowed: {:?})",
                        v.name, v.items
                    ));
                }
            } else if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                return Err(format!(
                    "{} = {n} is outside the allowed range {}",
                    v.name,
                    range()
                ));
            }
        }
        Value::Boolean(_) | Value::String(_) => {}
    }
    Ok(())
}
