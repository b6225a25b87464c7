//! The plain values the facade takes and gives: the inputs, the configuration (overrides, integrator settings,
//! coupling), the tunable parameters and what their changes did, and the facade's errors.

use crate::dynamics::{self, DynamicsError};
use crate::params::{Coupling, Crack, FrictionKind, ParamError, Ports, ThermalMode};
use crate::solver::{Method, SolverParams};
use crate::viscosity::WaltherLaw;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The co-simulation inputs, held constant over each step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Input torque on I1 [N m].
    pub input_torque: f64,
    /// Output torque on the carrier [N m].
    pub output_torque: f64,
    /// Dimensionless excitation frequency Ω_I [-] (used with [`Excitation::Omega`]).
    pub omega: f64,
    /// Input shaft speed [rad/s] (used with [`Excitation::ShaftSpeed`]).
    pub shaft_speed: f64,
    /// Crack length on one I1 tooth [m]; 0 = healthy.
    pub crack_length: f64,
    /// Crack angle to the tooth centre line [rad].
    pub crack_angle: f64,
}

/// How one continuous input moves over a communication step: u(t) = u_a + rate (t − t_a) + ½ curvature (t − t_a)²,
/// with u_a its value in [`Inputs`] and t_a the anchor, the communication point at which the value or a derivative
/// was last set (the importer's input derivatives). Zero rates hold the input.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputRamp {
    /// t_a [s].
    pub anchor: f64,
    /// du/dt at the anchor [unit/s].
    pub rate: f64,
    /// d²u/dt² [unit/s²].
    pub curvature: f64,
}

/// The ramps of the continuous inputs, field by field as in [`Inputs`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputRamps {
    pub input_torque: InputRamp,
    pub output_torque: InputRamp,
    pub omega: InputRamp,
    pub shaft_speed: InputRamp,
}

impl InputRamps {
    /// Finite coefficients; the error names the input.
    pub fn validate(&self) -> Result<(), CoSimError> {
        for (name, ramp) in [
            ("T_in", self.input_torque),
            ("T_out", self.output_torque),
            ("Omega", self.omega),
            ("w_in", self.shaft_speed),
        ] {
            for value in [ramp.anchor, ramp.rate, ramp.curvature] {
                if !value.is_finite() {
                    return Err(CoSimError::NotFinite { name, value });
                }
            }
        }
        Ok(())
    }
}

/// The oil temperature of the tribology and the flash-temperature model (the input `T_oil`, MODEL.md §14.12): the
/// parameter set's bulk temperature and viscosity, the law between them and the temperature in use.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OilTemperature {
    pub law: WaltherLaw,
    /// `operating.bulk_temperature` of the parameter set [°C] and `lubricant.viscosity` there [Pa s].
    pub set_celsius: f64,
    pub set_viscosity: f64,
    /// The temperature in use [K].
    pub kelvin: f64,
}

/// 0 °C [K].
pub const ZERO_CELSIUS: f64 = 273.15;

impl OilTemperature {
    /// At the parameter set's temperature.
    pub fn of(params: &crate::params::GearTrainParams, law: WaltherLaw) -> Self {
        OilTemperature {
            law,
            set_celsius: params.operating.bulk_temperature,
            set_viscosity: params.lubricant.viscosity,
            kelvin: params.operating.bulk_temperature + ZERO_CELSIUS,
        }
    }

    /// The bulk temperature [°C] and the dynamic viscosity [Pa s] at `kelvin`: the parameter set's own values at
    /// its temperature, else the viscosity scaled by the law's ν(T) / ν(T_set).
    pub fn state_at(&self, kelvin: f64) -> (f64, f64) {
        let set_kelvin = self.set_celsius + ZERO_CELSIUS;
        if kelvin == set_kelvin {
            return (self.set_celsius, self.set_viscosity);
        }
        (
            kelvin - ZERO_CELSIUS,
            self.set_viscosity * self.law.ratio(kelvin, set_kelvin),
        )
    }
}

/// Which input sets the excitation frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Excitation {
    /// Ω_I is the input `omega`.
    Omega,
    /// Ω_I = z_I1 · shaft_speed / ω_e.
    ShaftSpeed,
}

/// The [`ParameterValues`] fields that override the base parameter set; `None` keeps the base (file or paper)
/// value.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Overrides {
    /// Flash temperature on or off (off: [`ThermalMode::Off`]).
    pub flash: Option<bool>,
    /// The thermal mode when flash temperature is on (MODEL.md §4.5).
    pub thermal_mode: Option<ThermalMode>,
    /// The friction law (MODEL.md §4.4).
    pub friction: Option<FrictionKind>,
    /// Friction coefficient used with [`FrictionKind::Constant`] [-].
    pub mu_constant: Option<f64>,
    /// Damping ratio ξ [-].
    pub damping_ratio: Option<f64>,
    /// Half backlash per mesh type I, II, s–p, r–p [m].
    pub half_backlash: [Option<f64>; 4],
    /// Transmission-error amplitude per mesh type I, II, s–p, r–p [m].
    pub te_amplitude: [Option<f64>; 4],
}

/// What a change of the tunable parameters did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ParameterChange {
    /// A parameter in use changed.
    pub changed: bool,
    /// The table rows were rebuilt (μ of the constant law changed), not only the derived groups.
    pub rows_rebuilt: bool,
}

/// Integrator settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverSettings {
    /// Relative tolerance [-].
    pub rtol: f64,
    /// Absolute tolerance on the dimensionless state [-].
    pub atol: f64,
    /// Maximum number of internal steps in one `advance_to`.
    pub max_steps: u64,
    /// The integration method; [`Method::Auto`] chooses at every communication point from the current mesh
    /// speed (`dynamics::method_choice`).
    pub method: Method,
}

/// How a co-simulation is set up.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Configuration {
    /// A parameter file (TOML or JSON); `None` = the paper case.
    pub params_file: Option<PathBuf>,
    pub excitation: Excitation,
    pub overrides: Overrides,
    pub solver: SolverSettings,
    /// Coupling mode and port shafts (MODEL.md §14).
    pub ports: Ports,
    /// The oil's viscosity–temperature law (MODEL.md §14.12).
    pub oil: WaltherLaw,
}

/// The physics parameters of a co-simulation that its user sets, as values: what the overrides give after they are
/// applied to the base set (what a getter reports), and what a change between steps asks for. Of these the damping
/// ratio, the backlash, the transmission-error amplitudes and μ of the constant law are tunable
/// ([`super::CoSimulation::set_tunables`]); flash, thermal mode and friction law are fixed once the co-simulation
/// is built.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ParameterValues {
    pub flash: bool,
    /// The thermal mode with flash temperature on (the default M1 when flash is off).
    pub thermal_mode: ThermalMode,
    pub friction: FrictionKind,
    /// Friction coefficient of the constant friction law [-] (no effect with another law).
    pub mu_constant: f64,
    /// Damping ratio ξ [-].
    pub damping_ratio: f64,
    /// Half backlash per mesh type I, II, s–p, r–p [m].
    pub half_backlash: [f64; 4],
    /// Transmission-error amplitude per mesh type I, II, s–p, r–p [m].
    pub te_amplitude: [f64; 4],
}

/// Errors of the co-simulation facade.
#[derive(Debug, Clone, thiserror::Error)]
pub enum CoSimError {
    /// An input is NaN or infinite.
    #[error("input `{name}` = {value} is not a finite number")]
    NotFinite { name: &'static str, value: f64 },
    /// An input lies outside its allowed range.
    #[error("input `{name}` = {value} is outside the allowed range {range}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        range: &'static str,
    },
    /// The parameter set (file, overrides or crack input) is invalid.
    #[error("{0}")]
    Parameters(String),
    /// The integrator could not reach the requested time; the state at `time` (the last accepted step) is kept.
    #[error("integration failed at t = {time:.16e} s: {reason}")]
    StepFailed { time: f64, reason: String },
    /// A target time before the current time.
    #[error("advance_to({target:.16e} s) lies before the current time {time:.16e} s")]
    BackwardsInTime { target: f64, time: f64 },
    /// A serialized state that cannot be read.
    #[error("serialized co-simulation state: {0}")]
    Format(String),
}

/// What a change of inputs did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputChange {
    /// The crack changed, so the mesh tables were rebuilt (or taken from the cache).
    pub tables_rebuilt: bool,
}

/// The constant friction coefficient used when `Constant` is chosen without a value (MODEL.md §13) [-].
pub const DEFAULT_MU_CONSTANT: f64 = 0.06;

impl From<ParamError> for CoSimError {
    fn from(e: ParamError) -> Self {
        CoSimError::Parameters(e.to_string())
    }
}

impl Inputs {
    /// Finite values and the ranges of the model: Ω ≥ 0, crack length ≥ 0, crack angle in (0, π/2) when there is
    /// a crack, and in `prescribed` shaft speed ≥ 0 (the paper's model turns forward only). A coupled mode takes a
    /// speed of either sign: a drive can reverse, and a master may pass a small negative speed from standstill.
    pub fn validate(&self, coupling: Coupling) -> Result<(), CoSimError> {
        let fields = [
            ("T_in", self.input_torque),
            ("T_out", self.output_torque),
            ("Omega", self.omega),
            ("w_in", self.shaft_speed),
            ("crack.length", self.crack_length),
            ("crack.angle", self.crack_angle),
        ];
        for (name, value) in fields {
            if !value.is_finite() {
                return Err(CoSimError::NotFinite { name, value });
            }
        }
        let checks = [
            ("Omega", self.omega, self.omega >= 0.0, "[0, inf)"),
            (
                "w_in",
                self.shaft_speed,
                coupling != Coupling::Prescribed || self.shaft_speed >= 0.0,
                "[0, inf) rad/s in coupling = prescribed",
            ),
            (
                "crack.length",
                self.crack_length,
                self.crack_length >= 0.0,
                "[0, q_max] m",
            ),
            (
                "crack.angle",
                self.crack_angle,
                self.crack_length == 0.0
                    || (self.crack_angle > 0.0 && self.crack_angle < std::f64::consts::FRAC_PI_2),
                "(0, pi/2) rad",
            ),
        ];
        for (name, value, ok, range) in checks {
            if !ok {
                return Err(CoSimError::OutOfRange { name, value, range });
            }
        }
        Ok(())
    }

    pub(super) fn crack(&self) -> Option<Crack> {
        (self.crack_length > 0.0).then_some(Crack {
            length: self.crack_length,
            angle: self.crack_angle,
        })
    }
}

impl SolverSettings {
    pub(super) fn solver_params(&self) -> SolverParams {
        SolverParams {
            rtol: self.rtol,
            atol: self.atol,
            max_steps: self.max_steps,
            ..dynamics::default_solver_params()
        }
    }
}

/// An integration failure that keeps the last accepted state → `StepFailed`; anything else is a bad request.
pub(super) fn step_error(e: DynamicsError, time: f64) -> CoSimError {
    match e {
        DynamicsError::Solver(_) | DynamicsError::Diverged { .. } => CoSimError::StepFailed {
            time,
            reason: e.to_string(),
        },
        other => CoSimError::Parameters(other.to_string()),
    }
}
