//! Co-simulation facade over the dynamics: plain values in (inputs, parameters), `advance_to(t_seconds)`, plain
//! values out, snapshot/restore and a versioned byte serialization. No FMI type appears here; `fmi2` calls only this.
//!
//! (The dynamics `Simulator` is wired in as soon as it is available; until then `CoSimulation::new` reports that
//! the model is missing.)

use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The meshes j whose outputs are reported, in output order.
pub const MESHES: [&str; 10] = [
    "I", "II", "sp1", "sp2", "sp3", "sp4", "rp1", "rp2", "rp3", "rp4",
];
/// The per-mesh real quantities, in output order (see [`Outputs::mesh`]).
pub const MESH_QUANTITIES: [&str; 9] = [
    "x",
    "xdot",
    "dte",
    "F",
    "F_friction",
    "k",
    "mu",
    "T_flash",
    "T_contact",
];
/// The real outputs that are not per mesh, in output order.
pub const GLOBAL_OUTPUTS: [&str; 14] = [
    "omega_e",
    "Omega_I",
    "f_mesh.I",
    "f_mesh.II",
    "f_mesh.planetary",
    "tau",
    "alpha.I1",
    "alpha.I2",
    "alpha.II2",
    "alpha.carrier",
    "alpha.p1",
    "alpha.p2",
    "alpha.p3",
    "alpha.p4",
];
/// Number of real outputs.
pub const N_REAL_OUTPUTS: usize = GLOBAL_OUTPUTS.len() + MESHES.len() * MESH_QUANTITIES.len();

/// The slot of a real output in [`Outputs::real`], from its name (`x_sp1`, `T_contact_I`, `omega_e`, `alpha.p2`).
pub fn real_output_slot(name: &str) -> Option<usize> {
    if let Some(i) = GLOBAL_OUTPUTS.iter().position(|g| *g == name) {
        return Some(i);
    }
    let (quantity, mesh) = name.rsplit_once('_')?;
    let q = MESH_QUANTITIES.iter().position(|x| *x == quantity)?;
    let m = MESHES.iter().position(|x| *x == mesh)?;
    Some(GLOBAL_OUTPUTS.len() + q * MESHES.len() + m)
}

/// The slot of an integer output in [`Outputs::contact`], from its name (`contact_rp3`).
pub fn integer_output_slot(name: &str) -> Option<usize> {
    let mesh = name.strip_prefix("contact_")?;
    MESHES.iter().position(|x| *x == mesh)
}

/// Contact state of a mesh, from the backlash function (37).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ContactState {
    /// x < −b: the back flanks touch.
    BackSide = -1,
    /// |x| ≤ b: inside the backlash.
    Separated = 0,
    /// x > b: the working flanks touch.
    InContact = 1,
}

/// Everything the co-simulation reports at the current time, as plain values in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    /// [`GLOBAL_OUTPUTS`] followed by the per-mesh quantities (quantity-major: all `x_j`, then all `xdot_j`, ...).
    pub real: [f64; N_REAL_OUTPUTS],
    /// Contact state per mesh in [`MESHES`] order.
    pub contact: [ContactState; 10],
}

impl Outputs {
    /// A per-mesh quantity: `quantity` indexes [`MESH_QUANTITIES`], `mesh` indexes [`MESHES`].
    pub fn mesh(&self, quantity: usize, mesh: usize) -> f64 {
        self.real[GLOBAL_OUTPUTS.len() + quantity * MESHES.len() + mesh]
    }
}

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

/// Which input sets the excitation frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Excitation {
    /// Ω_I is the input `omega`.
    Omega,
    /// Ω_I = z_I1 · shaft_speed / ω_e.
    ShaftSpeed,
}

/// Thermal profile-deformation mode when flash temperature is on (MODEL.md §4.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ThermalChoice {
    M1,
    M2,
    M3,
}

/// Friction model (MODEL.md §4.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FrictionChoice {
    BenedictKelley,
    Constant,
    Off,
}

/// Parameter values that override the base parameter set; `None` keeps the base (file or paper) value.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Overrides {
    pub flash: Option<bool>,
    pub thermal_mode: Option<ThermalChoice>,
    pub friction: Option<FrictionChoice>,
    /// Friction coefficient used with [`FrictionChoice::Constant`] [-].
    pub mu_constant: Option<f64>,
    /// Damping ratio ξ [-].
    pub damping_ratio: Option<f64>,
    /// Half backlash per mesh type I, II, s–p, r–p [m].
    pub half_backlash: [Option<f64>; 4],
    /// Transmission-error amplitude per mesh type I, II, s–p, r–p [m].
    pub te_amplitude: [Option<f64>; 4],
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
}

/// How a co-simulation is set up.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Configuration {
    /// A parameter file (TOML or JSON); `None` = the paper case.
    pub params_file: Option<PathBuf>,
    pub excitation: Excitation,
    pub overrides: Overrides,
    pub solver: SolverSettings,
}

/// The parameter values in use after the overrides were applied (what a getter should report).
#[derive(Debug, Clone, PartialEq)]
pub struct EffectiveParameters {
    pub flash: bool,
    pub thermal_mode: ThermalChoice,
    pub friction: FrictionChoice,
    pub mu_constant: f64,
    pub damping_ratio: f64,
    pub half_backlash: [f64; 4],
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
    /// The dynamics model is not part of this build yet.
    #[error("the dynamics model is not available in this build")]
    ModelUnavailable,
}

/// What a change of inputs did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputChange {
    /// The crack changed, so the mesh tables were rebuilt (or taken from the cache).
    pub tables_rebuilt: bool,
}

/// A saved co-simulation state (clone of everything that evolves).
#[derive(Debug, Clone)]
pub struct Snapshot {
    never: std::convert::Infallible,
}

/// One running co-simulation.
#[derive(Debug)]
pub struct CoSimulation {
    never: std::convert::Infallible,
}

impl CoSimulation {
    /// Build the tables and the dynamics at `start_time` [s] from the static solution.
    pub fn new(
        _configuration: &Configuration,
        _inputs: &Inputs,
        _start_time: f64,
    ) -> Result<Self, CoSimError> {
        Err(CoSimError::ModelUnavailable)
    }
    /// Replace the inputs (held until the next change); a crack change rebuilds the tables.
    pub fn set_inputs(&mut self, _inputs: &Inputs) -> Result<InputChange, CoSimError> {
        match self.never {}
    }
    /// Replace the integrator settings.
    pub fn set_solver(&mut self, _solver: SolverSettings) -> Result<(), CoSimError> {
        match self.never {}
    }
    /// Integrate to exactly `t` [s].
    pub fn advance_to(&mut self, _t: f64) -> Result<(), CoSimError> {
        match self.never {}
    }
    /// Current time [s].
    pub fn time(&self) -> f64 {
        match self.never {}
    }
    /// The outputs at the current time.
    pub fn outputs(&mut self) -> &Outputs {
        match self.never {}
    }
    /// The parameter values in use.
    pub fn effective_parameters(&self) -> EffectiveParameters {
        match self.never {}
    }
    /// Save the evolving state.
    pub fn snapshot(&self) -> Snapshot {
        match self.never {}
    }
    /// A co-simulation continuing from a saved state.
    pub fn from_snapshot(snapshot: &Snapshot) -> Self {
        match snapshot.never {}
    }
}

impl Snapshot {
    /// The versioned byte form.
    pub fn to_bytes(&self) -> Vec<u8> {
        match self.never {}
    }
    /// Read [`Snapshot::to_bytes`] back (the tables are rebuilt from the parameters it holds).
    pub fn from_bytes(_bytes: &[u8]) -> Result<Self, CoSimError> {
        Err(CoSimError::ModelUnavailable)
    }
}
