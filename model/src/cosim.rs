//! Co-simulation facade over the dynamics: plain values in (inputs, parameters), `advance_to(t_seconds)`, plain
//! values out, snapshot/restore and a versioned byte serialization. No FMI type appears here; `fmi2` calls only this.
//!
//! * Time: the facade's time is seconds; the dynamics runs in τ = ω_e t (ARCHITECTURE.md "Time and units"). A
//!   crack change rebuilds the tables and so changes ω_e; the physical state (x, ẋ, mesh phase) is carried over and
//!   τ continues from where it was, with the new scale from then on.
//! * Inputs are held until they are changed; Ω_I comes from `omega`, or from the shaft speed as z_I1 w / ω_e.
//! * Parameters: the paper case or a parameter file, with the overrides applied. The loads and the crack always
//!   come from the inputs (the file's operating torques stay the nominal point of the tables, MODEL.md A18).
//! * A failed integration (step limit, step-size underflow, divergence) keeps the last accepted state.
//! * Coupling (MODEL.md §14): `prescribed` runs the paper's model ([`Simulator`]); `speed_torque` and
//!   `torque_torque` run the ports model ([`PortSimulator`]), whose flanges read `w_in` (speed_torque) or `T_in`
//!   (torque_torque) and `T_out`. In `torque_torque` `w_in` is only the start speed. The flange outputs exist in
//!   every mode; in `prescribed` they are the nominal kinematics and the mesh reaction torques.

use crate::dynamics::ports::kinematic_ratio;
use crate::dynamics::{
    self, Contact, DynamicsError, Flanges, FourPlanetModel, MeshOutput, PortInputs, PortSimulator,
    PortSimulatorState, Simulator, SimulatorState,
};
use crate::params::{
    CarrierFriction, Coupling, Crack, FrictionKind, FrictionModel, GearTrainParams, ParamError,
    Ports, ThermalMode,
};
use crate::solver::SolverParams;
use crate::tables::{TrainTables, build_tables};
use crate::valid::ValidParams;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::sync::Arc;

/// The meshes j whose outputs are reported, in output order.
pub const MESHES: [&str; 10] = [
    "I", "II", "sp1", "sp2", "sp3", "sp4", "rp1", "rp2", "rp3", "rp4",
];
/// One real output: its name in the model description, its unit there, and how its value is read from what
/// the engine reports (`S`: a mesh's [`MeshOutput`] for the per-mesh quantities, [`OutputSources`] for the
/// others). One row per output, so a name cannot be tied to another output's value; a test checks the units
/// against modelDescription.xml.
#[derive(Clone, Copy)]
pub struct OutputSpec<S> {
    /// The name (per mesh: the prefix of `{name}_{mesh}`).
    pub name: &'static str,
    /// The unit as the model description declares it.
    pub unit: &'static str,
    /// The value, in that unit.
    pub value: fn(&S) -> f64,
}

/// A table row.
const fn output<S>(name: &'static str, unit: &'static str, value: fn(&S) -> f64) -> OutputSpec<S> {
    OutputSpec { name, unit, value }
}

/// The per-mesh real quantities, in output order (see [`Outputs::mesh`]). Temperatures from °C: the flash
/// temperature is a rise (K = °C difference), the contact temperature absolute.
pub const MESH_QUANTITIES: [OutputSpec<MeshOutput>; 9] = [
    output("x", "m", |m| m.x),
    output("xdot", "m/s", |m| m.x_dot),
    output("dte", "1", |m| m.u),
    output("F", "N", |m| m.force),
    output("F_friction", "N", |m| m.friction_force),
    output("k", "N/m", |m| m.k_sum),
    output("mu", "1", |m| m.mu),
    output("T_flash", "K", |m| m.t_flash),
    output("T_contact", "K", |m| m.t_contact + 273.15),
];

/// What the outputs that are not per mesh are read from at one instant.
pub struct OutputSources {
    /// The dynamics' outputs.
    pub outputs: dynamics::Outputs,
    /// Ω_j / Ω_I of the four meshes [-].
    pub ratio: [f64; 4],
    /// The flange ports.
    pub flanges: Flanges,
}

impl OutputSources {
    /// The stage-I mesh frequency f_I = Ω_I ω_e / 2π [Hz].
    fn f_mesh_i(&self) -> f64 {
        self.outputs.omega * self.outputs.omega_e / std::f64::consts::TAU
    }

    /// The angular acceleration of planet `n` [rad/s²] (NaN if the train has fewer planets).
    fn planet(&self, n: usize) -> f64 {
        let planets = &self.outputs.angular_acceleration.planets;
        planets.get(n).copied().unwrap_or(f64::NAN)
    }
}

/// The real outputs that are not per mesh, in output order.
pub const GLOBAL_OUTPUTS: [OutputSpec<OutputSources>; 20] = [
    output("omega_e", "rad/s", |s| s.outputs.omega_e),
    output("Omega_I", "1", |s| s.outputs.omega),
    output("f_mesh.I", "Hz", |s| s.f_mesh_i()),
    output("f_mesh.II", "Hz", |s| s.ratio[1] * s.f_mesh_i()),
    output("f_mesh.planetary", "Hz", |s| s.ratio[2] * s.f_mesh_i()),
    output("tau", "1", |s| s.outputs.tau),
    output("alpha.I1", "rad/s2", |s| s.outputs.angular_acceleration.i1),
    output("alpha.I2", "rad/s2", |s| s.outputs.angular_acceleration.i2),
    output("alpha.II2", "rad/s2", |s| {
        s.outputs.angular_acceleration.sun
    }),
    output("alpha.carrier", "rad/s2", |s| {
        s.outputs.angular_acceleration.carrier
    }),
    output("alpha.p1", "rad/s2", |s| s.planet(0)),
    output("alpha.p2", "rad/s2", |s| s.planet(1)),
    output("alpha.p3", "rad/s2", |s| s.planet(2)),
    output("alpha.p4", "rad/s2", |s| s.planet(3)),
    output("input_shaft.phi", "rad", |s| s.flanges.input_angle),
    output("input_shaft.w", "rad/s", |s| s.flanges.input_speed),
    output("input_shaft.tau", "N.m", |s| s.flanges.input_torque),
    output("output_shaft.phi", "rad", |s| s.flanges.output_angle),
    output("output_shaft.w", "rad/s", |s| s.flanges.output_speed),
    output("output_shaft.tau", "N.m", |s| s.flanges.output_torque),
];
/// Number of real outputs.
pub const N_REAL_OUTPUTS: usize = GLOBAL_OUTPUTS.len() + MESHES.len() * MESH_QUANTITIES.len();

/// The slot of a real output in [`Outputs::real`], from its name (`x_sp1`, `T_contact_I`, `omega_e`, `alpha.p2`).
pub fn real_output_slot(name: &str) -> Option<usize> {
    if let Some(i) = GLOBAL_OUTPUTS.iter().position(|g| g.name == name) {
        return Some(i);
    }
    let (quantity, mesh) = name.rsplit_once('_')?;
    let q = MESH_QUANTITIES.iter().position(|x| x.name == quantity)?;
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

/// Parameter values that override the base parameter set; `None` keeps the base (file or paper) value.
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

/// The physics parameters that may change between steps (the FMU's tunable parameters).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tunables {
    /// Damping ratio ξ [-].
    pub damping_ratio: f64,
    /// Half backlash per mesh type I, II, s–p, r–p [m].
    pub half_backlash: [f64; 4],
    /// Transmission-error amplitude per mesh type I, II, s–p, r–p [m].
    pub te_amplitude: [f64; 4],
    /// Friction coefficient of the constant friction law [-] (no effect with another law).
    pub mu_constant: f64,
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
}

/// The parameter values in use after the overrides were applied (what a getter should report).
#[derive(Debug, Clone, PartialEq)]
pub struct EffectiveParameters {
    pub flash: bool,
    /// The thermal mode with flash temperature on (the default M1 when flash is off).
    pub thermal_mode: ThermalMode,
    pub friction: FrictionKind,
    pub mu_constant: f64,
    pub damping_ratio: f64,
    pub half_backlash: [f64; 4],
    pub te_amplitude: [f64; 4],
    pub ports: Ports,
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

/// Version of the byte form of [`Snapshot::to_bytes`]; incremented when its content changes.
pub const SNAPSHOT_FORMAT: u32 = 2;

/// A communication step may span at most this fraction of the period of the faster port-shaft mode of a coupled
/// mode (MODEL.md §14.7): the neighbours see the shaft only at the communication points.
pub const PORT_STEP_FRACTION: f64 = 0.1;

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

    fn crack(&self) -> Option<Crack> {
        (self.crack_length > 0.0).then_some(Crack {
            length: self.crack_length,
            angle: self.crack_angle,
        })
    }
}

impl SolverSettings {
    fn solver_params(&self) -> SolverParams {
        SolverParams {
            rtol: self.rtol,
            atol: self.atol,
            max_steps: self.max_steps,
            ..dynamics::default_solver_params()
        }
    }
}

/// The parameter set a configuration describes, before the crack input is applied.
fn base_parameters(configuration: &Configuration) -> Result<GearTrainParams, CoSimError> {
    let mut p = match &configuration.params_file {
        Some(path) => GearTrainParams::load(path)?,
        None => GearTrainParams::default(),
    };
    let o = &configuration.overrides;
    let base = p.options.clone();
    let flash = o.flash.unwrap_or(base.thermal_mode != ThermalMode::Off);
    p.options.thermal_mode = o
        .thermal_mode
        .unwrap_or(base.thermal_mode)
        .with_flash(flash);
    let base_mu = base.friction.constant_mu().unwrap_or(DEFAULT_MU_CONSTANT);
    let law = o.friction.unwrap_or(base.friction.kind());
    p.options.friction = law.with_mu(o.mu_constant.unwrap_or(base_mu));
    if let Some(xi) = o.damping_ratio {
        p.operating.damping_ratio = xi;
    }
    // A drivetrain component must not create energy: without the carrier term the planetary friction produces
    // ≈ 9 W at the rig's operating point, an efficiency of 1.005 (MODEL.md §12 item 1, §14.6).
    if configuration.ports.coupling != Coupling::Prescribed {
        p.options.carrier_friction = CarrierFriction::Consistent;
    }
    for j in 0..4 {
        if let Some(b) = o.half_backlash[j] {
            p.operating.half_backlash[j] = b;
        }
        if let Some(e) = o.te_amplitude[j] {
            p.operating.te_amplitude[j] = e;
        }
    }
    Ok(p)
}

fn effective_parameters(p: &GearTrainParams, ports: Ports) -> EffectiveParameters {
    let mode = p.options.thermal_mode;
    let friction = p.options.friction;
    EffectiveParameters {
        flash: mode != ThermalMode::Off,
        thermal_mode: mode.with_flash(true),
        friction: friction.kind(),
        mu_constant: friction.constant_mu().unwrap_or(DEFAULT_MU_CONSTANT),
        damping_ratio: p.operating.damping_ratio,
        half_backlash: p.operating.half_backlash,
        te_amplitude: p.operating.te_amplitude,
        ports,
    }
}

/// An integration failure that keeps the last accepted state → `StepFailed`; anything else is a bad request.
fn step_error(e: DynamicsError, time: f64) -> CoSimError {
    match e {
        DynamicsError::Solver(_) | DynamicsError::Diverged { .. } => CoSimError::StepFailed {
            time,
            reason: e.to_string(),
        },
        other => CoSimError::Parameters(other.to_string()),
    }
}

/// The dynamics behind the facade: the paper's model, or the ports model of a coupled mode.
#[derive(Debug, Clone)]
enum Engine {
    Prescribed(Simulator<21>),
    Ports(PortSimulator),
}

impl Engine {
    fn omega_e(&self) -> f64 {
        match self {
            Engine::Prescribed(sim) => sim.model().constants().omega_e,
            Engine::Ports(sim) => sim.model().train().constants().omega_e,
        }
    }

    fn tau(&self) -> f64 {
        match self {
            Engine::Prescribed(sim) => sim.tau(),
            Engine::Ports(sim) => sim.tau(),
        }
    }

    fn advance_to(&mut self, tau_end: f64) -> Result<(), DynamicsError> {
        match self {
            Engine::Prescribed(sim) => sim.advance_to(tau_end),
            Engine::Ports(sim) => sim.advance_to(tau_end),
        }
    }

    /// The length scale p = b_I of the dimensionless displacements [m].
    fn length_scale(&self) -> f64 {
        match self {
            Engine::Prescribed(sim) => sim.model().constants().length_scale,
            Engine::Ports(sim) => sim.model().train().constants().length_scale,
        }
    }

    /// The state for new scales: u = x/p multiplied by `length` = p_old / p_new, u̇ by `length · speed`, and the
    /// ports model's speeds per unit τ (Ω_I, the flange speeds) by `speed` = ω_e,old / ω_e,new, so that x, ẋ and the
    /// physical speeds stay continuous across a table rebuild.
    fn rescaled_state(&self, length: f64, speed: f64) -> Vec<f64> {
        let n = FourPlanetModel::COORDS;
        let (mut y, speeds): (Vec<f64>, &[usize]) = match self {
            Engine::Prescribed(sim) => (sim.state().iter().copied().collect(), &[]),
            Engine::Ports(sim) => (sim.state().iter().copied().collect(), &[21, 23, 25]),
        };
        for i in 0..n {
            y[i] *= length;
            y[n + i] *= length * speed;
        }
        for &i in speeds {
            y[i] *= speed;
        }
        y
    }

    fn reset(&mut self, tau: f64, y: &[f64]) -> Result<(), DynamicsError> {
        match self {
            Engine::Prescribed(sim) => sim.reset(tau, nalgebra::SVector::from_column_slice(y)),
            Engine::Ports(sim) => sim.reset(tau, nalgebra::SVector::from_column_slice(y)),
        }
    }
}

/// The flanges of the prescribed model: the nominal kinematics (θ_I1 = 2π φ_I / z_I1, ω = Ω_I ω_e / z_I1, the
/// carrier at the kinematic ratio) and the mesh reaction torques (T_in − J_I1 θ̈_I1 on I1, T_out + J_c θ̈_c on the
/// carrier).
fn nominal_flanges(sim: &Simulator<21>, o: &dynamics::Outputs, z_i1: f64) -> Flanges {
    let d = &sim.model().tables().derived;
    let ratio = kinematic_ratio(&d.base_radius);
    let inputs = sim.inputs();
    let angle = std::f64::consts::TAU * o.phase / z_i1;
    let speed = o.omega * o.omega_e / z_i1;
    Flanges {
        input_angle: angle,
        input_speed: speed,
        input_torque: inputs.input_torque - d.inertia.i1 * o.angular_acceleration.i1,
        output_angle: angle / ratio,
        output_speed: speed / ratio,
        output_torque: inputs.output_torque + d.inertia.carrier * o.angular_acceleration.carrier,
    }
}

/// The facade's outputs from the engine's, in the order of [`GLOBAL_OUTPUTS`] and [`MESH_QUANTITIES`]. In
/// `speed_torque` an input speed set since the last step (`staged_speed`) acts on the input flange at once.
fn compute_outputs(engine: &Engine, z_i1: f64, staged_speed: Option<f64>) -> Outputs {
    let sources = match engine {
        Engine::Prescribed(sim) => {
            let outputs = sim.outputs();
            let flanges = nominal_flanges(sim, &outputs, z_i1);
            let ratio = sim.model().constants().ratio;
            OutputSources {
                outputs,
                ratio,
                flanges,
            }
        }
        Engine::Ports(sim) => {
            let (outputs, mut flanges) = sim.outputs();
            if let Some(speed) = staged_speed {
                flanges = sim.model().flanges_at_speed(sim.state(), speed);
            }
            let ratio = sim.model().train().constants().ratio;
            OutputSources {
                outputs,
                ratio,
                flanges,
            }
        }
    };
    let mut real = [f64::NAN; N_REAL_OUTPUTS];
    for (slot, output) in real.iter_mut().zip(&GLOBAL_OUTPUTS) {
        *slot = (output.value)(&sources);
    }
    let mut contact = [ContactState::Separated; 10];
    for (m, mesh) in sources.outputs.meshes.iter().enumerate().take(MESHES.len()) {
        for (q, quantity) in MESH_QUANTITIES.iter().enumerate() {
            real[GLOBAL_OUTPUTS.len() + q * MESHES.len() + m] = (quantity.value)(mesh);
        }
        contact[m] = match mesh.contact {
            Contact::Drive => ContactState::InContact,
            Contact::Separated => ContactState::Separated,
            Contact::Back => ContactState::BackSide,
        };
    }
    Outputs { real, contact }
}

/// The inputs of the dynamics: Ω_I from `omega`, or from the shaft speed as Ω_I = z_I1 w / ω_e.
fn dynamics_inputs(
    inputs: &Inputs,
    excitation: Excitation,
    z_i1: u32,
    omega_e: f64,
) -> dynamics::Inputs {
    let omega = match excitation {
        Excitation::Omega => inputs.omega,
        Excitation::ShaftSpeed => f64::from(z_i1) * inputs.shaft_speed / omega_e,
    };
    dynamics::Inputs {
        omega,
        input_torque: inputs.input_torque,
        output_torque: inputs.output_torque,
    }
}

/// The flange inputs of the ports model: w_in (speed_torque), T_in (torque_torque) and T_out.
fn port_inputs(inputs: &Inputs) -> PortInputs {
    PortInputs {
        input_speed: inputs.shaft_speed,
        input_torque: inputs.input_torque,
        output_torque: inputs.output_torque,
    }
}

/// One running co-simulation.
#[derive(Debug, Clone)]
pub struct CoSimulation {
    /// The parameters in use, crack included.
    params: ValidParams,
    tables: Arc<TrainTables>,
    engine: Engine,
    ports: Ports,
    inputs: Inputs,
    excitation: Excitation,
    solver: SolverSettings,
    /// Current time [s].
    time: f64,
    /// τ = tau_origin + ω_e (t − t_origin): the origin moves when ω_e changes (a table rebuild).
    t_origin: f64,
    tau_origin: f64,
    outputs: Option<Outputs>,
    /// `speed_torque`: an input speed set after the last step, shown by the flange outputs before the next.
    staged_speed: Option<f64>,
}

/// A saved co-simulation state: a clone of everything that evolves (the tables are shared, not copied).
#[derive(Debug, Clone)]
pub struct Snapshot(CoSimulation);

/// The byte form of a snapshot (the tables are rebuilt from `params` on reading).
#[derive(Serialize, Deserialize)]
struct SnapshotData {
    format: u32,
    params: GearTrainParams,
    ports: Ports,
    inputs: Inputs,
    excitation: Excitation,
    solver: SolverSettings,
    time: f64,
    t_origin: f64,
    tau_origin: f64,
    simulator: EngineState,
}

/// The restorable state of the engine.
#[derive(Serialize, Deserialize)]
enum EngineState {
    Prescribed(SimulatorState<21>),
    Ports(PortSimulatorState),
}

impl CoSimulation {
    /// Build the tables and the dynamics at `start_time` [s], starting from the static solution at the inputs
    /// (coupled modes: the rigid rotation at `w_in` with the static deflections of `T_out`, MODEL.md §14.5).
    pub fn new(
        configuration: &Configuration,
        inputs: &Inputs,
        start_time: f64,
    ) -> Result<Self, CoSimError> {
        inputs.validate(configuration.ports.coupling)?;
        configuration.ports.validate()?;
        let mut params = base_parameters(configuration)?;
        params.crack = inputs.crack();
        let params = ValidParams::new(params)?;
        let tables = build_tables(&params)?;
        let mut cosim = Self::assemble(
            params,
            tables,
            configuration.ports,
            *inputs,
            configuration.excitation,
            configuration.solver,
            start_time,
        )?;
        if let Engine::Prescribed(sim) = &mut cosim.engine {
            let bad = |e: DynamicsError| CoSimError::Parameters(e.to_string());
            let start = sim.static_solution().map_err(bad)?;
            sim.reset(0.0, start.state).map_err(bad)?;
        }
        Ok(cosim)
    }

    /// The engine over `tables` at the inputs, τ = 0 at `time` (the prescribed state is set by the caller; the
    /// ports model starts from its initial state).
    fn assemble(
        params: ValidParams,
        tables: Arc<TrainTables>,
        ports: Ports,
        inputs: Inputs,
        excitation: Excitation,
        solver: SolverSettings,
        time: f64,
    ) -> Result<Self, CoSimError> {
        let bad = |e: DynamicsError| CoSimError::Parameters(e.to_string());
        let engine = match ports.coupling {
            Coupling::Prescribed => {
                let mut sim = Simulator::<21>::with_tables(
                    &params,
                    tables.clone(),
                    0.0,
                    solver.solver_params(),
                )
                .map_err(bad)?;
                let omega_e = sim.model().constants().omega_e;
                sim.set_inputs(dynamics_inputs(
                    &inputs,
                    excitation,
                    params.gears.i1.teeth,
                    omega_e,
                ))
                .map_err(bad)?;
                Engine::Prescribed(sim)
            }
            Coupling::SpeedTorque | Coupling::TorqueTorque => Engine::Ports(
                PortSimulator::new(
                    &params,
                    tables.clone(),
                    ports,
                    port_inputs(&inputs),
                    inputs.shaft_speed,
                    solver.solver_params(),
                )
                .map_err(bad)?,
            ),
        };
        Ok(CoSimulation {
            params,
            tables,
            engine,
            ports,
            inputs,
            excitation,
            solver,
            time,
            t_origin: time,
            tau_origin: 0.0,
            outputs: None,
            staged_speed: None,
        })
    }

    /// ω_e of the current tables [rad/s].
    pub fn omega_e(&self) -> f64 {
        self.engine.omega_e()
    }

    /// The coupling mode and port shafts in use.
    pub fn ports(&self) -> &Ports {
        &self.ports
    }

    /// The largest communication step [s] a coupled mode accepts: [`PORT_STEP_FRACTION`] of the period of the
    /// faster of the two port-shaft modes with the train (the input shaft on J_I1, the output shaft on the whole
    /// train's inertia referred to the carrier; MODEL.md §14.7). None in `prescribed`.
    pub fn max_communication_step(&self) -> Option<f64> {
        if self.ports.coupling == Coupling::Prescribed {
            return None;
        }
        let d = &self.tables.derived;
        let (r, j) = (&d.base_radius, &d.inertia);
        let i = kinematic_ratio(r);
        let i_ii = (r.ii2 / r.ii1) * (2.0 * r.carrier / r.sun);
        let i_sun = 2.0 * r.carrier / r.sun;
        let train_at_carrier =
            j.i1 * i * i + j.i2_ii1 * i_ii * i_ii + j.ii2_sun * i_sun * i_sun + j.carrier;
        let w_in = (self.ports.input_shaft.stiffness / j.i1).sqrt();
        let w_out = (self.ports.output_shaft.stiffness / train_at_carrier).sqrt();
        Some(PORT_STEP_FRACTION * std::f64::consts::TAU / w_in.max(w_out))
    }

    /// Show an input speed set after the last step on the flange outputs at once (`speed_torque`, where the input
    /// flange speed and its shaft torque depend directly on `w_in`); the dynamics takes it at the next step.
    pub fn stage_inputs(&mut self, inputs: &Inputs) {
        let speed = inputs.shaft_speed;
        let direct = self.ports.coupling == Coupling::SpeedTorque && speed.is_finite();
        if direct && Some(speed) != self.staged_speed && speed != self.inputs.shaft_speed {
            self.staged_speed = Some(speed);
            self.outputs = None;
        }
    }

    /// The inputs in use.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// The parameters in use (crack included).
    pub fn parameters(&self) -> &GearTrainParams {
        &self.params
    }

    /// Replace the inputs (held until the next change). A crack change rebuilds the tables (cached by value) and
    /// carries the physical state over; a rejected change (e.g. a crack past the tooth centre line) changes nothing.
    pub fn set_inputs(&mut self, inputs: &Inputs) -> Result<InputChange, CoSimError> {
        inputs.validate(self.ports.coupling)?;
        let crack_changed = inputs.crack() != self.params.crack;
        if crack_changed {
            let mut params = self.params.params().clone();
            params.crack = inputs.crack();
            self.replace_parameters(params, *inputs)?;
        } else {
            let bad = |e: DynamicsError| CoSimError::Parameters(e.to_string());
            match &mut self.engine {
                Engine::Prescribed(sim) => sim
                    .set_inputs(dynamics_inputs(
                        inputs,
                        self.excitation,
                        self.params.gears.i1.teeth,
                        sim.model().constants().omega_e,
                    ))
                    .map_err(bad)?,
                Engine::Ports(sim) => sim.set_inputs(port_inputs(inputs)).map_err(bad)?,
            }
            self.inputs = *inputs;
        }
        self.outputs = None;
        self.staged_speed = None;
        Ok(InputChange {
            tables_rebuilt: crack_changed,
        })
    }

    /// The tunable physics parameters in use.
    pub fn tunables(&self) -> Tunables {
        let e = self.effective_parameters();
        Tunables {
            damping_ratio: e.damping_ratio,
            half_backlash: e.half_backlash,
            te_amplitude: e.te_amplitude,
            mu_constant: e.mu_constant,
        }
    }

    /// Change the tunable physics parameters between steps; the physical state (x, ẋ, mesh phase) is carried
    /// over. The damping ratio, the backlash and the transmission-error amplitudes keep the table rows (only the
    /// derived groups change); μ of the constant friction law enters the rows (friction, flash temperature, flash
    /// stiffness), so its change rebuilds them. `mu_constant` has no effect unless the friction law is constant.
    /// A rejected change (a value outside the parameter ranges) changes nothing.
    pub fn set_tunables(&mut self, tunables: &Tunables) -> Result<ParameterChange, CoSimError> {
        let mut params = self.params.params().clone();
        params.operating.damping_ratio = tunables.damping_ratio;
        params.operating.half_backlash = tunables.half_backlash;
        params.operating.te_amplitude = tunables.te_amplitude;
        if let FrictionModel::Constant(_) = params.options.friction {
            params.options.friction = FrictionModel::Constant(tunables.mu_constant);
        }
        if params == *self.params.params() {
            return Ok(ParameterChange::default());
        }
        let rows_rebuilt = params.options.friction != self.params.options.friction;
        self.replace_parameters(params, self.inputs)?;
        Ok(ParameterChange {
            changed: true,
            rows_rebuilt,
        })
    }

    /// Continue with other parameters from the current time: new tables (cached by value), the physical state
    /// carried over, in every coupling mode. u = x/p and u̇ = ẋ/(p ω_e) are rescaled so that x and ẋ stay
    /// continuous when p = b_I or ω_e change, and the speeds per unit τ (Ω_I and the flange speeds of the ports
    /// model) so that the physical speeds do; the phase and the shaft twists keep their values and τ continues
    /// from where it was, with the new scale from then on. On an error nothing has changed.
    fn replace_parameters(
        &mut self,
        params: GearTrainParams,
        inputs: Inputs,
    ) -> Result<(), CoSimError> {
        let params = ValidParams::new(params)?;
        let tables = build_tables(&params)?;
        let (old_p, old_omega_e) = (self.engine.length_scale(), self.omega_e());
        let tau = self.engine.tau();
        let mut next = Self::assemble(
            params,
            tables,
            self.ports,
            inputs,
            self.excitation,
            self.solver,
            self.time,
        )?;
        // Each factor is exactly 1 when its scale is unchanged, so a crack change (same p) rescales only speeds.
        let y = self.engine.rescaled_state(
            old_p / next.engine.length_scale(),
            old_omega_e / next.omega_e(),
        );
        next.engine
            .reset(tau, &y)
            .map_err(|e| CoSimError::Parameters(e.to_string()))?;
        next.t_origin = self.time;
        next.tau_origin = tau;
        *self = next;
        Ok(())
    }

    /// Replace the integrator settings: a new integrator continues from the current state (its step-size
    /// controller starts afresh).
    pub fn set_solver(&mut self, solver: SolverSettings) -> Result<(), CoSimError> {
        if solver == self.solver {
            return Ok(());
        }
        let (tau, y) = (self.engine.tau(), self.engine.rescaled_state(1.0, 1.0));
        let mut next = Self::assemble(
            self.params.clone(),
            self.tables.clone(),
            self.ports,
            self.inputs,
            self.excitation,
            solver,
            self.time,
        )?;
        next.engine
            .reset(tau, &y)
            .map_err(|e| CoSimError::Parameters(e.to_string()))?;
        next.t_origin = self.t_origin;
        next.tau_origin = self.tau_origin;
        *self = next;
        Ok(())
    }

    /// Integrate to exactly `t` [s] with the inputs held. On failure the last accepted state is kept and the error
    /// says at which time.
    pub fn advance_to(&mut self, t: f64) -> Result<(), CoSimError> {
        if !(t >= self.time) {
            return Err(CoSimError::BackwardsInTime {
                target: t,
                time: self.time,
            });
        }
        if let Some(limit) = self.max_communication_step()
            && t - self.time > limit
        {
            return Err(CoSimError::StepFailed {
                time: self.time,
                reason: format!(
                    "communication step {:e} s exceeds {limit:e} s, a tenth of the period of the port-shaft mode \
                     (input_shaft.stiffness = {} N.m/rad, output_shaft.stiffness = {} N.m/rad): take shorter steps \
                     or stiffer shafts",
                    t - self.time,
                    self.ports.input_shaft.stiffness,
                    self.ports.output_shaft.stiffness
                ),
            });
        }
        let tau_end = self.tau_origin + self.omega_e() * (t - self.t_origin);
        self.outputs = None;
        match self.engine.advance_to(tau_end) {
            Ok(()) => {
                self.time = t;
                Ok(())
            }
            Err(e) => {
                // τ → t rounds: without an accepted internal step it can land an ulp before the start of the
                // step, which the importer would then be told is the last successful time.
                let reached =
                    self.t_origin + (self.engine.tau() - self.tau_origin) / self.omega_e();
                self.time = reached.clamp(self.time, t);
                Err(step_error(e, self.time))
            }
        }
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The outputs at the current time (computed once per state).
    pub fn outputs(&mut self) -> &Outputs {
        let z_i1 = f64::from(self.params.gears.i1.teeth);
        let (engine, staged) = (&self.engine, self.staged_speed);
        self.outputs
            .get_or_insert_with(|| compute_outputs(engine, z_i1, staged))
    }

    /// The parameter values in use.
    pub fn effective_parameters(&self) -> EffectiveParameters {
        effective_parameters(&self.params, self.ports)
    }

    /// Save the evolving state.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot(self.clone())
    }

    /// A co-simulation continuing from a saved state.
    pub fn from_snapshot(snapshot: &Snapshot) -> Self {
        snapshot.0.clone()
    }
}

impl Snapshot {
    /// The versioned byte form (JSON with round-trip exact floats; the tables are not included).
    pub fn to_bytes(&self) -> Vec<u8> {
        let c = &self.0;
        let data = SnapshotData {
            format: SNAPSHOT_FORMAT,
            params: c.params.params().clone(),
            ports: c.ports,
            inputs: c.inputs,
            excitation: c.excitation,
            solver: c.solver,
            time: c.time,
            t_origin: c.t_origin,
            tau_origin: c.tau_origin,
            simulator: match &c.engine {
                Engine::Prescribed(sim) => EngineState::Prescribed(sim.snapshot()),
                Engine::Ports(sim) => EngineState::Ports(sim.snapshot()),
            },
        };
        // Plain data with finite numbers serializes; a non-finite state (never kept after a failure) would give
        // an empty blob, which `from_bytes` rejects.
        serde_json::to_vec(&data).unwrap_or_default()
    }

    /// Read [`Snapshot::to_bytes`] back: the tables are rebuilt from the parameters (or taken from the cache).
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, CoSimError> {
        let data: SnapshotData = serde_json::from_slice(bytes)
            .map_err(|e| CoSimError::Format(format!("cannot read the model state: {e}")))?;
        if data.format != SNAPSHOT_FORMAT {
            return Err(CoSimError::Format(format!(
                "model state format {} is not the supported format {SNAPSHOT_FORMAT}",
                data.format
            )));
        }
        let params = ValidParams::new(data.params)?;
        let tables = build_tables(&params)?;
        data.ports.validate()?;
        let mut c = CoSimulation::assemble(
            params,
            tables,
            data.ports,
            data.inputs,
            data.excitation,
            data.solver,
            data.time,
        )?;
        let restored = match (&mut c.engine, &data.simulator) {
            (Engine::Prescribed(sim), EngineState::Prescribed(state)) => sim.restore(state),
            (Engine::Ports(sim), EngineState::Ports(state)) => sim.restore(state),
            _ => {
                return Err(CoSimError::Format(
                    "model state of another coupling mode".to_string(),
                ));
            }
        };
        restored.map_err(|e| CoSimError::Format(format!("model state rejected: {e}")))?;
        c.t_origin = data.t_origin;
        c.tau_origin = data.tau_origin;
        Ok(Snapshot(c))
    }
}
