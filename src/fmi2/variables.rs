//! GearTrain's reading of the values the importer set (the generic store of the `fmi` layer): the lookup from
//! output variables to the co-simulation's output slots, and the translation into the plain values of
//! [`geartrain::cosim`] (and back for the parameters in use).

use super::description::*;
use geartrain::cosim::{
    self, CoSimulation, Configuration, InputRamp, InputRamps, Inputs, Overrides, ParameterValues,
    SolverSettings,
};
use geartrain::params::{Coupling, Fidelity, Ports};
use geartrain::solver::Method;
use geartrain::viscosity::WaltherLaw;
use std::path::{Path, PathBuf};

pub use fmi::variables::{Value, VariableIndex, VariableStore};

/// Where the value of an output variable comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputSlot {
    Real(usize),
    Contact(usize),
}

/// Per variable of [`VARIABLES`]: the co-simulation slot of each output.
#[derive(Debug, Clone)]
pub struct OutputSlots(Vec<Option<OutputSlot>>);

impl OutputSlots {
    /// Fails (naming the variable) when an output has no co-simulation value, which the drift test also checks.
    pub fn new() -> Result<Self, String> {
        let mut slots = vec![None; VARIABLES.len()];
        for (i, v) in VARIABLES.iter().enumerate() {
            if v.causality == Causality::Output {
                let slot = match v.kind {
                    Kind::Real => cosim::real_output_slot(v.name).map(OutputSlot::Real),
                    _ => cosim::integer_output_slot(v.name).map(OutputSlot::Contact),
                };
                slots[i] = Some(slot.ok_or_else(|| {
                    format!("output variable \"{}\" has no value in the co-simulation facade (model/src/cosim/outputs.rs)", v.name)
                })?);
            }
        }
        Ok(OutputSlots(slots))
    }

    /// No slot at all (only a stand-in: [`OutputSlots::new`] succeeds once `fmi2Instantiate` has checked it).
    pub fn empty() -> Self {
        OutputSlots(vec![None; VARIABLES.len()])
    }

    /// The output slot of variable `i`, if it is an output.
    pub fn get(&self, i: usize) -> Option<OutputSlot> {
        self.0.get(i).copied().flatten()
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

/// GearTrain's view of the stored values.
pub trait GearTrainValues {
    /// The co-simulation inputs.
    fn inputs(&self) -> Inputs;
    /// How the continuous inputs move over a step (their derivatives about their anchors).
    fn input_ramps(&self) -> InputRamps;
    /// The oil temperature `T_oil` [K] when the importer set it (otherwise the parameter set's is used).
    fn oil_temperature(&self) -> Option<f64>;
    /// The physics parameters as stored.
    fn parameter_values(&self) -> Result<ParameterValues, String>;
    /// The integrator settings.
    fn solver(&self, experiment_tolerance: Option<f64>) -> Result<SolverSettings, String>;
    /// The configuration of a new co-simulation.
    fn configuration(
        &self,
        resources: Option<&Path>,
        experiment_tolerance: Option<f64>,
    ) -> Result<Configuration, String>;
    /// The coupling mode and the port shafts.
    fn ports(&self) -> Result<Ports, String>;
    /// The mesh resolution of the coupled modes.
    fn fidelity(&self) -> Result<Fidelity, String>;
    /// Store the parameter values in use and the port shafts.
    fn write_back(&mut self, values: &ParameterValues, ports: &Ports);
}

impl GearTrainValues for VariableStore {
    /// The co-simulation inputs.
    fn inputs(&self) -> Inputs {
        Inputs {
            input_torque: self.real(VR_T_IN),
            output_torque: self.real(VR_T_OUT),
            omega: self.real(VR_OMEGA),
            shaft_speed: self.real(VR_W_IN),
            crack_length: self.real(VR_CRACK_LENGTH),
            crack_angle: self.real(VR_CRACK_ANGLE),
        }
    }

    fn input_ramps(&self) -> InputRamps {
        let ramp = |vr: u32| {
            let ([rate, curvature], anchor) = self.derivatives(vr);
            InputRamp {
                anchor,
                rate,
                curvature,
            }
        };
        InputRamps {
            input_torque: ramp(VR_T_IN),
            output_torque: ramp(VR_T_OUT),
            omega: ramp(VR_OMEGA),
            shaft_speed: ramp(VR_W_IN),
        }
    }

    fn oil_temperature(&self) -> Option<f64> {
        self.real_override(VR_T_OIL)
    }

    /// The physics parameters as stored.
    fn parameter_values(&self) -> Result<ParameterValues, String> {
        Ok(ParameterValues {
            flash: self.boolean(VR_FLASH),
            thermal_mode: enumeration_item(
                self.integer(VR_THERMAL_MODE),
                thermal_mode_from_code,
                ("thermal_mode", "ThermalMode", THERMAL_MODE_CODES),
            )?,
            friction: enumeration_item(
                self.integer(VR_FRICTION_MODEL),
                friction_model_from_code,
                ("friction_model", "FrictionModel", FRICTION_MODEL_CODES),
            )?,
            mu_constant: self.real(VR_FRICTION_MU_CONSTANT),
            damping_ratio: self.real(VR_DAMPING_RATIO),
            half_backlash: BACKLASH.map(|vr| self.real(vr)),
            te_amplitude: TE_AMPLITUDE.map(|vr| self.real(vr)),
        })
    }

    /// The integrator settings: `solver.rtol` = 0 means "the tolerance of `fmi2SetupExperiment`", and without
    /// one the `<DefaultExperiment>` tolerance.
    fn solver(&self, experiment_tolerance: Option<f64>) -> Result<SolverSettings, String> {
        let rtol = match self.real(VR_SOLVER_RTOL) {
            x if x > 0.0 => x,
            _ => experiment_tolerance.or(DEFAULT_TOLERANCE).unwrap_or(1e-6),
        };
        // The codes of the `solver.method` Integer (modelDescription.xml; libcosim drops Enumeration variables).
        let method = match self.integer(VR_SOLVER_METHOD) {
            0 => Method::Auto,
            1 => Method::DormandPrince,
            2 => Method::Rk43,
            3 => Method::Dop853,
            other => {
                return Err(format!(
                    "solver.method = {other} is outside the allowed range [0, 3] (0 = auto, 1 = dopri5, 2 = rk43, 3 = dop853)"
                ));
            }
        };
        Ok(SolverSettings {
            rtol,
            atol: self.real(VR_SOLVER_ATOL),
            max_steps: u64::try_from(self.integer(VR_SOLVER_MAX_STEPS)).unwrap_or(1),
            method,
        })
    }

    /// The configuration of a new co-simulation. `params_file` is resolved against the FMU's resources
    /// directory when it is relative.
    fn configuration(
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
        let excitation = enumeration_item(
            self.integer(VR_EXCITATION_INPUT),
            excitation_input_from_code,
            (
                "excitation_input",
                "ExcitationInput",
                EXCITATION_INPUT_CODES,
            ),
        )?;
        let values = self.parameter_values()?;
        let overrides = Overrides {
            flash: self
                .explicit(VR_FLASH, Kind::Boolean)
                .then_some(values.flash),
            thermal_mode: self
                .explicit(VR_THERMAL_MODE, Kind::Integer)
                .then_some(values.thermal_mode),
            friction: self
                .explicit(VR_FRICTION_MODEL, Kind::Integer)
                .then_some(values.friction),
            mu_constant: self.real_override(VR_FRICTION_MU_CONSTANT),
            damping_ratio: self.real_override(VR_DAMPING_RATIO),
            half_backlash: BACKLASH.map(|vr| self.real_override(vr)),
            te_amplitude: TE_AMPLITUDE.map(|vr| self.real_override(vr)),
        };
        Ok(Configuration {
            params_file,
            excitation,
            overrides,
            solver: self.solver(experiment_tolerance)?,
            ports: self.ports()?,
            oil: WaltherLaw {
                temperature_1: self.real(VR_OIL_T_1),
                viscosity_1: self.real(VR_OIL_NU_1),
                temperature_2: self.real(VR_OIL_T_2),
                viscosity_2: self.real(VR_OIL_NU_2),
            },
        })
    }

    /// The coupling mode and the port shafts: an importer-set value, else the default of MODEL.md §14.3.
    fn ports(&self) -> Result<Ports, String> {
        // The codes of the `coupling` Integer (modelDescription.xml; libcosim drops Enumeration variables).
        let coupling = match self.integer(VR_COUPLING) {
            1 => Coupling::Prescribed,
            2 => Coupling::SpeedTorque,
            3 => Coupling::TorqueTorque,
            other => {
                return Err(format!(
                    "coupling = {other} is outside the allowed range [1, 3] (1 = prescribed, 2 = speed_torque, 3 = torque_torque)"
                ));
            }
        };
        let mut ports = Ports {
            coupling,
            fidelity: self.fidelity()?,
            ..Ports::default()
        };
        let shafts = [
            (VR_INPUT_SHAFT_STIFFNESS, &mut ports.input_shaft.stiffness),
            (VR_INPUT_SHAFT_DAMPING, &mut ports.input_shaft.damping),
            (VR_OUTPUT_SHAFT_STIFFNESS, &mut ports.output_shaft.stiffness),
            (VR_OUTPUT_SHAFT_DAMPING, &mut ports.output_shaft.damping),
        ];
        for (vr, value) in shafts {
            if let Some(x) = self.real_override(vr) {
                *value = x;
            }
        }
        ports.validate().map_err(|e| e.to_string())?;
        Ok(ports)
    }

    /// The mesh resolution of the coupled modes (the codes of the `fidelity` Integer, modelDescription.xml).
    fn fidelity(&self) -> Result<Fidelity, String> {
        match self.integer(VR_FIDELITY) {
            1 => Ok(Fidelity::Mesh),
            2 => Ok(Fidelity::MeanMesh),
            other => Err(format!(
                "fidelity = {other} is outside the allowed range [1, 2] (1 = mesh, 2 = mean_mesh)"
            )),
        }
    }

    /// After the co-simulation is built, store the parameter values in use, so that the getters report what the
    /// model runs with (e.g. the values of `params_file`). The explicit-set marks are kept.
    fn write_back(&mut self, effective: &ParameterValues, ports: &Ports) {
        let mut put = |vr: u32, kind: Kind, value: Value| {
            self.replace(self.position(vr, kind), value);
        };
        put(VR_FLASH, Kind::Boolean, Value::Boolean(effective.flash));
        // the effective mode is a flash mode, always an item
        if let Some(thermal) = thermal_mode_code(effective.thermal_mode) {
            put(VR_THERMAL_MODE, Kind::Integer, Value::Integer(thermal));
        }
        if let Some(friction) = friction_model_code(effective.friction) {
            put(VR_FRICTION_MODEL, Kind::Integer, Value::Integer(friction));
        }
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
        let p = ports;
        for (vr, x) in [
            (VR_INPUT_SHAFT_STIFFNESS, p.input_shaft.stiffness),
            (VR_INPUT_SHAFT_DAMPING, p.input_shaft.damping),
            (VR_OUTPUT_SHAFT_STIFFNESS, p.output_shaft.stiffness),
            (VR_OUTPUT_SHAFT_DAMPING, p.output_shaft.damping),
        ] {
            put(vr, Kind::Real, Value::Real(x));
        }
        for (vr, x) in BACKLASH.into_iter().zip(effective.half_backlash) {
            put(vr, Kind::Real, Value::Real(x));
        }
        for (vr, x) in TE_AMPLITUDE.into_iter().zip(effective.te_amplitude) {
            put(vr, Kind::Real, Value::Real(x));
        }
    }
}

/// The value of an output variable (the energy balance is integrated only when one of its outputs is read).
pub fn output_value(cosim: &mut CoSimulation, slot: OutputSlot) -> Value {
    match slot {
        OutputSlot::Real(k) => Value::Real(cosim.real_output(k)),
        OutputSlot::Contact(m) => {
            Value::Integer(contact_state_code(cosim.contact_output(m)).unwrap_or(0))
        }
    }
}

/// The Real parameters that must be > 0 (a bound the XML's inclusive `min` cannot express): the port shafts.
const STRICTLY_POSITIVE: [u32; 4] = [
    VR_INPUT_SHAFT_STIFFNESS,
    VR_INPUT_SHAFT_DAMPING,
    VR_OUTPUT_SHAFT_STIFFNESS,
    VR_OUTPUT_SHAFT_DAMPING,
];

/// GearTrain's bounds beyond the table's [min, max]: the port shafts are strictly positive.
pub fn check_strictly_positive(v: &VariableInfo, value: &Value) -> Result<(), String> {
    match value {
        Value::Real(x)
            if v.kind == Kind::Real
                && STRICTLY_POSITIVE.contains(&v.value_reference)
                && *x <= 0.0 =>
        {
            Err(format!(
                "{} = {x} {} is outside the allowed range (0, inf) {}",
                v.name, v.unit, v.unit
            ))
        }
        _ => Ok(()),
    }
}

/// The model's value of an Enumeration variable's `code`, through the conversion generated from its type (build.rs);
/// `variable` is (variable name, type name, its codes) for the message of a code that is no item.
fn enumeration_item<T>(
    code: i32,
    convert: fn(i32) -> Option<T>,
    variable: (&str, &str, &str),
) -> Result<T, String> {
    let (name, type_name, codes) = variable;
    convert(code).ok_or_else(|| format!("{name} = {code} is not an item of {type_name} ({codes})"))
}
