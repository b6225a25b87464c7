//! Parameters of the gear train: Table 1 of the paper, the operating data and every modelling switch
//! (MODEL.md §2 and §8). All quantities are SI (m, kg, s, N, rad, Pa); temperatures are in °C.
//!
//! `GearTrainParams::default()` is the paper's case. A parameter set can be loaded from / saved to a TOML or
//! JSON file (chosen by the file extension); missing fields take their defaults, unknown fields are rejected.
//! The constant ranges of the fields are the table `crate::ranges::FIELD_RANGES`; a range that depends on other
//! fields is checked here and written in the field's doc comment.

use crate::math;
use crate::ranges;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Errors of a parameter set: every variant names the parameter, the value and the allowed range.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ParamError {
    /// A number is NaN or infinite.
    #[error("parameter `{name}` = {value} is not a finite number (allowed range {range})")]
    NotFinite {
        name: String,
        value: f64,
        range: String,
    },
    /// A number lies outside its allowed range.
    #[error("parameter `{name}` = {value} is outside the allowed range {range}")]
    OutOfRange {
        name: String,
        value: f64,
        range: String,
    },
    /// The ring tooth number does not close the planetary geometry.
    #[error(
        "parameter `gears.ring.teeth` = {ring} is inconsistent: it must equal sun + 2 × planet = {sun} + 2 × {planet} = {expected}"
    )]
    RingTeeth {
        ring: u32,
        sun: u32,
        planet: u32,
        expected: u32,
    },
    /// Two gears of one mesh have different modules.
    #[error(
        "parameter `{name}` = {value} m must equal the module of its mate `{mate}` = {mate_value} m"
    )]
    ModuleMismatch {
        name: String,
        value: f64,
        mate: String,
        mate_value: f64,
    },
    /// A bore reaches the root circle.
    #[error(
        "parameter `gears.{gear}.bore_radius` = {bore} m must be smaller than the root radius {root} m of that gear (allowed range [0, {root}))"
    )]
    BoreTooLarge { gear: String, bore: f64, root: f64 },
    /// The crack reaches past the tooth centre line (h_c < 0, MODEL.md §4.3).
    #[error(
        "parameter `crack.length` = {length} m reaches past the tooth centre line (h_c = {h_c} m < 0); for crack angle ν = {angle} rad ({angle_deg:.3}°) the largest admissible length is q_max = r_b sin α_2 / sin ν = {q_max} m"
    )]
    CrackPastCentreLine {
        length: f64,
        angle: f64,
        angle_deg: f64,
        h_c: f64,
        q_max: f64,
    },
    /// A mesh has a geometry this model cannot represent (e.g. contact ratio below 1).
    #[error("mesh {mesh}: {quantity} = {value} is outside the allowed range {range}")]
    MeshGeometry {
        mesh: String,
        quantity: String,
        value: f64,
        range: String,
    },
    /// The planets cannot be equally spaced.
    #[error(
        "parameter `gears.planets` = {planets}: equal spacing needs (sun + ring teeth) = {sum} divisible by the planet count, and the planets must not overlap"
    )]
    PlanetSpacing { planets: u32, sum: u32 },
    /// A file could not be read or written.
    #[error("parameter file `{path}`: {message}")]
    Io { path: PathBuf, message: String },
    /// A file could not be parsed.
    #[error("parameter file `{path}` could not be parsed: {message}")]
    Parse { path: PathBuf, message: String },
    /// Parameter text (not from a file) could not be parsed.
    #[error("parameter set could not be parsed: {message}")]
    ParseText { message: String },
    /// A file extension that is neither `.toml` nor `.json`.
    #[error("parameter file `{path}` has an unknown extension; use .toml or .json")]
    UnknownFormat { path: PathBuf },
}

/// One gear of the train (Table 1 column).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearParams {
    /// Tooth number `z` [-].
    /// ```text
    /// range: ≥ 1 (practically ≥ 12; the mesh checks reject undercut and contact ratio < 1)
    /// ```
    pub teeth: u32,
    /// Module `m` [m].
    pub module: f64,
    /// Tooth (face) width `b_k` [m].
    pub face_width: f64,
    /// Shaft (bore) radius `r_int` = `r_z` [m], used by the Sainsot foundation (h_f = r_f / r_int) and the
    /// thermal base-circle term. Unused for the ring (MODEL.md A25).
    /// ```text
    /// range: (0, r_f) m for external gears; ≥ 0 for the ring
    /// ```
    pub bore_radius: f64,
    /// Gear mass [kg]; used by the damping law eq. (36) with `damping_mass = gear`. 0 for the ring (not given).
    /// ```text
    /// range: (0, ∞) kg; [0, ∞) for the ring
    /// ```
    pub mass: f64,
    /// Polar moment of inertia [kg m²]. `None` = ½ m r_b² (MODEL.md §2.1, A7).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<f64>,
}

impl GearParams {
    fn new(
        teeth: u32,
        module_mm: f64,
        face_width_mm: f64,
        bore_mm: f64,
        mass_g: f64,
        inertia: Option<f64>,
    ) -> Self {
        Self {
            teeth,
            module: module_mm * 1e-3,
            face_width: face_width_mm * 1e-3,
            bore_radius: bore_mm * 1e-3,
            mass: mass_g * 1e-3,
            inertia,
        }
    }

    /// Pitch radius `r = m z / 2` [m].
    pub fn pitch_radius(&self) -> f64 {
        0.5 * self.module * f64::from(self.teeth)
    }
}

/// The seven gears, the common tooth-form data and the planetary layout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Gears {
    /// High-speed stage driver (input) I1.
    pub i1: GearParams,
    /// High-speed stage driven gear I2.
    pub i2: GearParams,
    /// Low-speed stage driver II1 (on the shaft of I2).
    pub ii1: GearParams,
    /// Low-speed stage driven gear II2 (on the shaft of the sun).
    pub ii2: GearParams,
    /// Sun gear s.
    pub sun: GearParams,
    /// Planet p (all planets are equal).
    pub planet: GearParams,
    /// Ring r (internal, fixed).
    pub ring: GearParams,
    /// Pressure angle α₀ [rad] (standard 20°).
    pub pressure_angle: f64,
    /// Addendum coefficient h_a* [-] (tip radius r + h_a* m).
    pub addendum_coefficient: f64,
    /// Dedendum coefficient h_a* + c* [-] (root radius r − 1.25 m for the standard 1.25).
    /// ```text
    /// range: (addendum_coefficient, 3]
    /// ```
    pub dedendum_coefficient: f64,
    /// Number of planets N [-].
    /// ```text
    /// range: 1 ..= 12, equally spaced: (z_s + z_r) divisible by N
    /// ```
    pub planets: u32,
    /// Carrier body inertia J_c,body [kg m²] (a steel disc R 40 mm, t 10 mm; A7).
    pub carrier_body_inertia: f64,
    /// Carrier inertia J_c [kg m²]. `None` = J_c,body + N m_p r_c², r_c = r_bc / cos α₀ (A7).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub carrier_inertia: Option<f64>,
}

impl Default for Gears {
    fn default() -> Self {
        // Table 1 (MODEL.md §2.1): z, m [mm], b [mm], shaft radius [mm], mass [g], inertia [kg m²].
        Self {
            i1: GearParams::new(29, 1.5, 30.0, 5.0, 125.0, Some(0.056)),
            i2: GearParams::new(100, 1.5, 30.0, 10.0, 1224.5, Some(0.144)),
            ii1: GearParams::new(36, 1.5, 30.0, 5.0, 224.0, Some(0.007)),
            ii2: GearParams::new(90, 1.5, 30.0, 15.0, 1111.0, Some(0.01)),
            sun: GearParams::new(28, 1.0, 20.0, 5.0, 41.0, None),
            planet: GearParams::new(36, 1.0, 20.0, 5.0, 34.6, None),
            ring: GearParams::new(100, 1.0, 20.0, 5.0, 0.0, None),
            pressure_angle: 20f64.to_radians(),
            addendum_coefficient: 1.0,
            dedendum_coefficient: 1.25,
            planets: 4,
            carrier_body_inertia: 3.16e-4,
            carrier_inertia: None,
        }
    }
}

impl Gears {
    /// The six external gears and the ring with their parameter names, in Table 1 order.
    pub fn named(&self) -> [(&'static str, &GearParams); 7] {
        [
            ("i1", &self.i1),
            ("i2", &self.i2),
            ("ii1", &self.ii1),
            ("ii2", &self.ii2),
            ("sun", &self.sun),
            ("planet", &self.planet),
            ("ring", &self.ring),
        ]
    }
}

/// Material data (Table 1; the same steel for every gear).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Material {
    /// Young's modulus E [Pa].
    pub elastic_modulus: f64,
    /// Poisson's ratio χ [-].
    pub poisson_ratio: f64,
    /// Density ρ_g [kg/m³].
    pub density: f64,
    /// Thermal conductivity y_g [W/(m K)].
    pub thermal_conductivity: f64,
    /// Specific heat σ_g [J/(kg K)].
    pub specific_heat: f64,
    /// Linear expansion coefficient λ_g [1/K].
    pub expansion_coefficient: f64,
}

impl Default for Material {
    fn default() -> Self {
        Self {
            elastic_modulus: 206e9,
            poisson_ratio: 0.3,
            density: 7850.0,
            thermal_conductivity: 46.47,
            specific_heat: 481.5,
            expansion_coefficient: 1.16e-5,
        }
    }
}

/// Unit in which S_a enters the Benedict–Kelley factor 50 / (50 − S_a) (MODEL.md A4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RoughnessUnit {
    /// Micro-inches, B&K's own unit (default; 0.4 µm = 15.7 µin).
    MicroInch,
    /// Micrometres, as many papers do (makes the factor ≈ 1).
    Micrometre,
}

/// Lubricant, surface and contact-model coefficients (MODEL.md §2.2, §2.3, §4.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Lubricant {
    /// Dynamic viscosity η_M [Pa s] (converted to cP inside eq. (16)).
    pub viscosity: f64,
    /// Average surface roughness S_a [m].
    pub roughness: f64,
    /// Unit of S_a inside 50/(50 − S_a) (A4).
    pub roughness_unit: RoughnessUnit,
    /// Upper clamp μ_max of the friction coefficient [-].
    pub mu_max: f64,
    /// Lower bound v_s,min of the sliding speed inside the B&K logarithm [m/s].
    pub sliding_speed_min: f64,
    /// Temperature-rise coefficient ϖ of the Blok flash temperature eq. (15) [-].
    pub flash_coefficient: f64,
    /// Hertz half-width coefficient ψ of eq. (20) [-].
    pub half_width_coefficient: f64,
}

impl Default for Lubricant {
    fn default() -> Self {
        Self {
            viscosity: 0.01,
            roughness: 0.4e-6,
            roughness_unit: RoughnessUnit::MicroInch,
            mu_max: 0.15,
            sliding_speed_min: 1e-3,
            flash_coefficient: 0.83,
            half_width_coefficient: 1.128,
        }
    }
}

/// Operating point, excitation and temperatures (MODEL.md §2.2). Per-mesh arrays are ordered I, II, s–p, r–p.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Operating {
    /// Input torque T_in on I1 [N m].
    pub input_torque: f64,
    /// Output torque T_out on the carrier [N m] (ignored when `options.tout_consistent`).
    pub output_torque: f64,
    /// Motor (input shaft) rotation frequency at the nominal operating point [Hz].
    pub motor_frequency: f64,
    /// Damping ratio ξ of eq. (36) [-].
    pub damping_ratio: f64,
    /// Transmission-error amplitude e_amp,j per mesh [m].
    pub te_amplitude: [f64; 4],
    /// Half backlash b_j per mesh [m]; the nominal length p = b_I.
    pub half_backlash: [f64; 4],
    /// Shaft temperature t(r_z) [°C].
    pub shaft_temperature: f64,
    /// Base-circle surface temperature t(r_b) [°C].
    pub base_circle_temperature: f64,
    /// Initial tooth-surface temperature T_0 [°C].
    pub initial_surface_temperature: f64,
    /// Steady bulk temperature of the tooth surface T_B [°C].
    pub bulk_temperature: f64,
}

impl Default for Operating {
    fn default() -> Self {
        Self {
            input_torque: 6.5,
            output_torque: 265.0,
            motor_frequency: 40.0,
            damping_ratio: 0.07,
            te_amplitude: [2e-6; 4],
            half_backlash: [5e-6, 5e-6, 2e-6, 2e-6],
            shaft_temperature: 20.0,
            base_circle_temperature: 100.0,
            initial_surface_temperature: 20.0,
            bulk_temperature: 100.0,
        }
    }
}

/// Reference circle of the Sainsot fillet-foundation lever arm (MODEL.md §4.2, §10, A16).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FoundationConvention {
    /// The paper: u_F, S_F at the base circle when r_f < r_b, at the root circle otherwise (default).
    Paper,
    /// Sainsot's own definition: u_F from the root circle minus h_K tan α₁, S_F the root chord.
    Sainsot,
}

/// Thermal profile-deformation mode of eq. (21) (MODEL.md §4.5, A2). The one representation of the switch: the
/// serde names are the names in parameter files, the command line's values (`gearsim`'s switch parser over
/// `ALL` and `name`) and the items of the FMU's `thermal_mode` enumeration (checked by the FMU's build).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ThermalMode {
    /// No flash-temperature stiffness: k_sum = k_t.
    Off,
    /// ΔT = T_F (the default of a parameter set).
    M1,
    /// ΔT = T_C − T_0.
    M2,
    /// ΔT = T_C − T_0 plus the base-circle term.
    M3,
}

impl ThermalMode {
    /// Every mode, in declaration order.
    pub const ALL: [ThermalMode; 4] = [
        ThermalMode::Off,
        ThermalMode::M1,
        ThermalMode::M2,
        ThermalMode::M3,
    ];

    /// The serde name (`off`, `m1`, `m2`, `m3`).
    pub fn name(self) -> &'static str {
        match self {
            ThermalMode::Off => "off",
            ThermalMode::M1 => "m1",
            ThermalMode::M2 => "m2",
            ThermalMode::M3 => "m3",
        }
    }

    /// This mode with flash temperature switched on or off (a Boolean `flash` beside the mode): off gives
    /// [`ThermalMode::Off`]; on keeps this mode, or takes the default M1 when this mode is off.
    pub fn with_flash(self, on: bool) -> ThermalMode {
        match (on, self) {
            (false, _) => ThermalMode::Off,
            (true, ThermalMode::Off) => ThermalMode::M1,
            (true, mode) => mode,
        }
    }
}

/// Combination law of k_t and k_flash in eq. (1) (A1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CombinationLaw {
    /// Compliances in series per tooth pair (default).
    Series,
    /// k_t + k_flash (raises the stiffness; kept for comparison only).
    Additive,
}

/// Friction-coefficient model (MODEL.md §4.4, A4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrictionModel {
    /// Benedict–Kelley with the clamps of `Lubricant` (default).
    BenedictKelley,
    /// A constant coefficient μ [-] (its range: `options.friction.constant` of `crate::ranges::FIELD_RANGES`).
    Constant(f64),
    /// No friction.
    Off,
}

/// The kind of a [`FrictionModel`] without its coefficient: the switch the FMU's `friction_model` enumeration
/// (its items are these serde names, checked by the FMU's build) and the command line set, beside a separate
/// coefficient μ for the constant law. (`tribology::FrictionLaw` is the law with its coefficients, as evaluated.)
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrictionKind {
    /// Benedict–Kelley with the clamps of `Lubricant`.
    BenedictKelley,
    /// A constant coefficient μ.
    Constant,
    /// No friction.
    Off,
}

impl FrictionKind {
    /// Every law, in declaration order.
    pub const ALL: [FrictionKind; 3] = [
        FrictionKind::BenedictKelley,
        FrictionKind::Constant,
        FrictionKind::Off,
    ];

    /// The serde name (`benedict_kelley`, `constant`, `off`).
    pub fn name(self) -> &'static str {
        match self {
            FrictionKind::BenedictKelley => "benedict_kelley",
            FrictionKind::Constant => "constant",
            FrictionKind::Off => "off",
        }
    }

    /// The friction model of this law; `mu` [-] is the coefficient of the constant law (unused otherwise).
    pub fn with_mu(self, mu: f64) -> FrictionModel {
        match self {
            FrictionKind::BenedictKelley => FrictionModel::BenedictKelley,
            FrictionKind::Constant => FrictionModel::Constant(mu),
            FrictionKind::Off => FrictionModel::Off,
        }
    }
}

impl FrictionModel {
    /// The kind of this model.
    pub fn kind(self) -> FrictionKind {
        match self {
            FrictionModel::BenedictKelley => FrictionKind::BenedictKelley,
            FrictionModel::Constant(_) => FrictionKind::Constant,
            FrictionModel::Off => FrictionKind::Off,
        }
    }

    /// The coefficient of the constant law, `None` for the other laws.
    pub fn constant_mu(self) -> Option<f64> {
        match self {
            FrictionModel::Constant(mu) => Some(mu),
            _ => None,
        }
    }
}

/// How the mesh stiffness enters the dynamics (A13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StiffnessRepresentation {
    /// k_avg + k_amp cos(...) of eq. (38), plus the crack deviation for a cracked gear (default).
    FirstHarmonic,
    /// The full tabulated periodic stiffness.
    FullTable,
}

/// Mass used in the damping law eq. (36) (A11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DampingMass {
    /// Torsional equivalent mass of the mesh (default).
    Equivalent,
    /// The gear masses of Table 1 (paper literal).
    Gear,
}

/// Time dependence of the mesh damping of eq. (36) (MODEL.md §4.9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DampingForm {
    /// c_j of eq. (36), constant in time (default).
    Constant,
    /// c_j k_j(t) / k_mean,j: the damping follows the mesh stiffness (a constant loss factor of the mesh spring).
    StiffnessProportional,
}

/// The amplitude k_amp,j of the stiffness harmonic of eq. (38) (MODEL.md §4.9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StiffnessAmplitude {
    /// The amplitude of the mesh-frequency Fourier coefficient of the stiffness table (default).
    FirstHarmonic,
    /// Half the peak-to-peak range (max − min) / 2 of the stiffness table: the cosine has the table's
    /// peak-to-peak range.
    HalfPeakToPeak,
}

/// Carrier friction torque (MODEL.md §12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CarrierFriction {
    /// As the paper's groups: no friction term on the carrier (default).
    Paper,
    /// The complete derivation with the r_bc tan α λ μ F term.
    Consistent,
}

/// Friction arms with two pairs in contact (A19).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrictionArm {
    /// The paper's single tracked pair, eqs (40)–(43) (default).
    PaperSinglePair,
    /// Load-shared sum over the pairs in contact.
    LoadShared,
}

/// Which pair the single tracked pair of eqs (39)–(43) is at each mesh phase (MODEL.md §4.9, A19): the window of
/// one base pitch p_b over which the friction direction λ and the arms follow one pair before the next takes over.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrictionWindow {
    /// The pair that entered contact last, s ∈ [s_A, s_A + p_b): eqs (40)–(43) with t from the pair's entry
    /// (default).
    PairEntry,
    /// The pair nearest the pitch point, s ∈ [s_P − p_b/2, s_P + p_b/2): eqs (40)–(43) with t counted over the
    /// mesh period around the pitch-point passage, so λ flips in the middle of every window.
    PitchCentred,
}

/// How the lookup joins the table rows between two jumps (MODEL.md §11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TableInterpolation {
    /// One line per grid interval, a kink at every row.
    Linear,
    /// A not-a-knot cubic spline per smooth segment: C² at every row (default).
    Cubic,
}

/// The phase ψ_j of the transmission error of one mesh, e_j = e_amp,j sin(2π φ_j + ψ_j), against the phase ϕ_j of
/// the first harmonic of its stiffness, k_j = k_avg,j + k_amp,j cos(2π φ_j + ϕ_j) (eqs (35), (38); MODEL.md §4.9,
/// A14). φ_j is the mesh phase in cycles from the entry of a pair; ϕ_j is the phase of the Fourier fit of the
/// healthy stiffness table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TePhase {
    /// ψ_j = 0: the transmission error starts with the entry of a pair (default).
    PairEntry,
    /// ψ_j = ϕ_j: one initial phase for both forcings, so the TE crosses zero upwards where the stiffness peaks.
    Shared,
    /// ψ_j = ϕ_j − π/2: the TE is largest where the stiffness is smallest (the loaded static transmission error).
    LoadedSte,
    /// A given ψ_j [rad].
    /// ```text
    /// range: [-2π, 2π] rad
    /// ```
    Radians(f64),
}

impl TePhase {
    /// The largest |ψ| of [`TePhase::Radians`] [rad].
    pub const RADIANS_LIMIT: f64 = std::f64::consts::TAU;

    /// ψ_j [rad] of this reading for a mesh whose stiffness harmonic has the phase `stiffness_phase` ϕ_j [rad].
    pub fn radians(self, stiffness_phase: f64) -> f64 {
        match self {
            TePhase::PairEntry => 0.0,
            TePhase::Shared => stiffness_phase,
            TePhase::LoadedSte => stiffness_phase - std::f64::consts::FRAC_PI_2,
            TePhase::Radians(psi) => psi,
        }
    }
}

/// Ring (internal) tooth model (A17).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RingToothModel {
    /// Rack-like straight flank beam, no ring foundation.
    RackStraightFlank,
}

/// All modelling switches (MODEL.md §8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Options {
    /// Foundation lever-arm convention (§10).
    pub foundation: FoundationConvention,
    /// Thermal deformation mode (§4.5).
    pub thermal_mode: ThermalMode,
    /// Calibration factor κ_th of eq. (21) [-].
    pub kappa_th: f64,
    /// k_t / k_flash combination (A1).
    pub combination: CombinationLaw,
    /// Friction model (A4).
    pub friction: FrictionModel,
    /// Stiffness representation in the dynamics (A13).
    pub stiffness_repr: StiffnessRepresentation,
    /// Mass in the damping law (A11).
    pub damping_mass: DampingMass,
    /// Constant or stiffness-proportional mesh damping (§4.9).
    pub damping_form: DampingForm,
    /// Amplitude of the stiffness harmonic of eq. (38) (§4.9).
    pub stiffness_amplitude: StiffnessAmplitude,
    /// Carrier friction torque (§12).
    pub carrier_friction: CarrierFriction,
    /// Friction arms (A19).
    pub friction_arm: FrictionArm,
    /// The window of the tracked pair of eqs (39)–(43) (§4.9, A19).
    pub friction_window: FrictionWindow,
    /// Use T_out = T_in i_tot instead of the paper's 265 N m (A10).
    pub tout_consistent: bool,
    /// Table points per mesh period [-].
    /// ```text
    /// range: 400 ..= 100000
    /// ```
    pub points_per_cycle: usize,
    /// Interpolation of the table rows between their jumps (§11).
    pub table_interpolation: TableInterpolation,
    /// Ring tooth model (A17).
    pub ring_tooth: RingToothModel,
    /// Phase of the transmission error against the stiffness harmonic, per mesh I, II, s–p, r–p (§4.9, A14).
    pub te_phase: [TePhase; 4],
}

impl Default for Options {
    fn default() -> Self {
        Self {
            foundation: FoundationConvention::Paper,
            thermal_mode: ThermalMode::M1,
            kappa_th: 1.0,
            combination: CombinationLaw::Series,
            friction: FrictionModel::BenedictKelley,
            stiffness_repr: StiffnessRepresentation::FirstHarmonic,
            damping_mass: DampingMass::Equivalent,
            damping_form: DampingForm::Constant,
            stiffness_amplitude: StiffnessAmplitude::FirstHarmonic,
            carrier_friction: CarrierFriction::Paper,
            friction_arm: FrictionArm::PaperSinglePair,
            friction_window: FrictionWindow::PairEntry,
            tout_consistent: false,
            points_per_cycle: 400,
            table_interpolation: TableInterpolation::Cubic,
            ring_tooth: RingToothModel::RackStraightFlank,
            te_phase: [TePhase::PairEntry; 4],
        }
    }
}

/// One straight crack at the root of one I1 tooth (MODEL.md §4.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Crack {
    /// Crack length q [m].
    /// ```text
    /// range: [0, q_max] with q_max = r_b sin α_2 / sin ν (h_c ≥ 0); paper 0.5e-3, 1.0e-3, 1.5e-3 m
    /// ```
    pub length: f64,
    /// Crack angle ν to the tooth centre line [rad].
    pub angle: f64,
}

impl Crack {
    /// A crack of `length_mm` [mm] at `angle_deg` [°].
    pub fn from_mm_deg(length_mm: f64, angle_deg: f64) -> Self {
        Self {
            length: length_mm * 1e-3,
            angle: angle_deg.to_radians(),
        }
    }
}

/// The complete parameter set of the gear train.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct GearTrainParams {
    /// Gears, tooth form and planetary layout.
    pub gears: Gears,
    /// Material data.
    pub material: Material,
    /// Lubricant and contact coefficients.
    pub lubricant: Lubricant,
    /// Operating point, excitation and temperatures.
    pub operating: Operating,
    /// Modelling switches.
    pub options: Options,
    /// The crack on one I1 tooth, or `None` for a healthy train.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crack: Option<Crack>,
}

/// Checks that `value` is finite and inside `[lo, hi]` (with open ends as requested).
fn check_range(
    name: &str,
    value: f64,
    lo: f64,
    lo_open: bool,
    hi: f64,
    hi_open: bool,
) -> Result<(), ParamError> {
    let range = || {
        format!(
            "{}{}, {}{}",
            if lo_open { "(" } else { "[" },
            lo,
            hi,
            if hi_open { ")" } else { "]" }
        )
    };
    if !value.is_finite() {
        return Err(ParamError::NotFinite {
            name: name.to_string(),
            value,
            range: range(),
        });
    }
    let above = if lo_open { value > lo } else { value >= lo };
    let below = if hi_open { value < hi } else { value <= hi };
    if above && below {
        Ok(())
    } else {
        Err(ParamError::OutOfRange {
            name: name.to_string(),
            value,
            range: range(),
        })
    }
}

/// `value` finite and > 0.
fn positive(name: &str, value: f64) -> Result<(), ParamError> {
    check_range(name, value, 0.0, true, f64::INFINITY, true)
}

impl GearTrainParams {
    /// Checks every field's own range, in file order, and returns the first violation. The checks that need the
    /// geometry (the crack against the tooth, contact ratio, undercut) follow in [`crate::valid::ValidParams::new`],
    /// the one constructor of a validated set.
    pub fn check_fields(&self) -> Result<(), ParamError> {
        self.check_gears()?;
        self.check_material_and_lubricant()?;
        self.check_operating_and_options()?;
        self.check_planetary()?;
        self.check_crack()
    }

    fn check_gears(&self) -> Result<(), ParamError> {
        let g = &self.gears;
        let range = |key: &str, value: f64| ranges::check(key, key, value);
        range("gears.pressure_angle", g.pressure_angle)?;
        range("gears.addendum_coefficient", g.addendum_coefficient)?;
        check_range(
            "gears.dedendum_coefficient",
            g.dedendum_coefficient,
            g.addendum_coefficient,
            true,
            3.0,
            false,
        )?;
        for (gear, p) in g.named() {
            let field = |f: &str| format!("gears.{gear}.{f}");
            if p.teeth == 0 {
                return Err(ParamError::OutOfRange {
                    name: field("teeth"),
                    value: 0.0,
                    range: "[1, 10000]".into(),
                });
            }
            if p.teeth > 10000 {
                return Err(ParamError::OutOfRange {
                    name: field("teeth"),
                    value: f64::from(p.teeth),
                    range: "[1, 10000]".into(),
                });
            }
            ranges::check("gears.*.module", &field("module"), p.module)?;
            ranges::check("gears.*.face_width", &field("face_width"), p.face_width)?;
            if gear == "ring" {
                check_range(
                    &field("bore_radius"),
                    p.bore_radius,
                    0.0,
                    false,
                    f64::INFINITY,
                    true,
                )?;
                check_range(&field("mass"), p.mass, 0.0, false, f64::INFINITY, true)?;
            } else {
                positive(&field("bore_radius"), p.bore_radius)?;
                positive(&field("mass"), p.mass)?;
                let root = p.pitch_radius() - g.dedendum_coefficient * p.module;
                if root <= 0.0 {
                    return Err(ParamError::OutOfRange {
                        name: field("teeth"),
                        value: f64::from(p.teeth),
                        range: format!(
                            "[{}, 10000] (root radius r − {} m must be positive)",
                            (2.0 * g.dedendum_coefficient).floor() + 1.0,
                            g.dedendum_coefficient
                        ),
                    });
                }
                if p.bore_radius >= root {
                    return Err(ParamError::BoreTooLarge {
                        gear: gear.to_string(),
                        bore: p.bore_radius,
                        root,
                    });
                }
            }
            if let Some(j) = p.inertia {
                ranges::check("gears.*.inertia", &field("inertia"), j)?;
            }
        }
        // Mating gears share one module.
        for (a, b, pa, pb) in [
            ("i1", "i2", &g.i1, &g.i2),
            ("ii1", "ii2", &g.ii1, &g.ii2),
            ("sun", "planet", &g.sun, &g.planet),
            ("ring", "planet", &g.ring, &g.planet),
        ] {
            if (pa.module - pb.module).abs() > 1e-12 * pa.module.max(pb.module) {
                return Err(ParamError::ModuleMismatch {
                    name: format!("gears.{a}.module"),
                    value: pa.module,
                    mate: format!("gears.{b}.module"),
                    mate_value: pb.module,
                });
            }
        }
        Ok(())
    }

    fn check_material_and_lubricant(&self) -> Result<(), ParamError> {
        let (m, l) = (&self.material, &self.lubricant);
        for (key, value) in [
            ("material.elastic_modulus", m.elastic_modulus),
            ("material.poisson_ratio", m.poisson_ratio),
            ("material.density", m.density),
            ("material.thermal_conductivity", m.thermal_conductivity),
            ("material.specific_heat", m.specific_heat),
            ("material.expansion_coefficient", m.expansion_coefficient),
            ("lubricant.viscosity", l.viscosity),
            ("lubricant.roughness", l.roughness),
            ("lubricant.mu_max", l.mu_max),
            ("lubricant.sliding_speed_min", l.sliding_speed_min),
            ("lubricant.flash_coefficient", l.flash_coefficient),
            ("lubricant.half_width_coefficient", l.half_width_coefficient),
        ] {
            ranges::check(key, key, value)?;
        }
        Ok(())
    }

    fn check_operating_and_options(&self) -> Result<(), ParamError> {
        let (o, op) = (&self.operating, &self.options);
        for (key, value) in [
            ("operating.input_torque", o.input_torque),
            ("operating.output_torque", o.output_torque),
            ("operating.motor_frequency", o.motor_frequency),
            ("operating.damping_ratio", o.damping_ratio),
        ] {
            ranges::check(key, key, value)?;
        }
        for (j, mesh) in MESH_NAMES.iter().enumerate() {
            for (key, values) in [
                ("operating.te_amplitude", &o.te_amplitude),
                ("operating.half_backlash", &o.half_backlash),
            ] {
                ranges::check(key, &format!("{key}[{j}] ({mesh})"), values[j])?;
            }
        }
        for (key, value) in [
            ("operating.shaft_temperature", o.shaft_temperature),
            (
                "operating.base_circle_temperature",
                o.base_circle_temperature,
            ),
            (
                "operating.initial_surface_temperature",
                o.initial_surface_temperature,
            ),
            ("operating.bulk_temperature", o.bulk_temperature),
            ("options.kappa_th", op.kappa_th),
        ] {
            ranges::check(key, key, value)?;
        }
        if let FrictionModel::Constant(mu) = op.friction {
            ranges::check("options.friction.constant", "options.friction.constant", mu)?;
        }
        for (j, mesh) in MESH_NAMES.iter().enumerate() {
            if let TePhase::Radians(psi) = op.te_phase[j] {
                check_range(
                    &format!("options.te_phase[{j}] ({mesh}).radians"),
                    psi,
                    -TePhase::RADIANS_LIMIT,
                    false,
                    TePhase::RADIANS_LIMIT,
                    false,
                )?;
            }
        }
        if !(400..=100_000).contains(&op.points_per_cycle) {
            return Err(ParamError::OutOfRange {
                name: "options.points_per_cycle".into(),
                value: op.points_per_cycle as f64,
                range: "[400, 100000]".into(),
            });
        }
        // S_a must stay below B&K's 50 in the unit that enters 50/(50 − S_a).
        let sa = roughness_in_unit(self.lubricant.roughness, self.lubricant.roughness_unit);
        if sa >= 50.0 {
            return Err(ParamError::OutOfRange {
                name: "lubricant.roughness".into(),
                value: self.lubricant.roughness,
                range: "S_a < 50 in the selected roughness unit".into(),
            });
        }
        Ok(())
    }

    fn check_planetary(&self) -> Result<(), ParamError> {
        let g = &self.gears;
        let expected = g.sun.teeth + 2 * g.planet.teeth;
        if g.ring.teeth != expected {
            return Err(ParamError::RingTeeth {
                ring: g.ring.teeth,
                sun: g.sun.teeth,
                planet: g.planet.teeth,
                expected,
            });
        }
        if g.planets == 0 || g.planets > 12 {
            return Err(ParamError::OutOfRange {
                name: "gears.planets".into(),
                value: f64::from(g.planets),
                range: "[1, 12]".into(),
            });
        }
        let sum = g.sun.teeth + g.ring.teeth;
        // Neighbouring planets must not touch: tip diameter < chord between planet centres.
        let centre = 0.5 * (g.sun.module * f64::from(sum)) * 0.5;
        let tip = g.planet.pitch_radius() + g.addendum_coefficient * g.planet.module;
        let chord = 2.0 * centre * math::sin(std::f64::consts::PI / f64::from(g.planets));
        if sum % g.planets != 0 || (g.planets > 1 && 2.0 * tip >= chord) {
            return Err(ParamError::PlanetSpacing {
                planets: g.planets,
                sum,
            });
        }
        ranges::check(
            "gears.carrier_body_inertia",
            "gears.carrier_body_inertia",
            g.carrier_body_inertia,
        )?;
        if let Some(j) = g.carrier_inertia {
            ranges::check("gears.carrier_inertia", "gears.carrier_inertia", j)?;
        }
        Ok(())
    }

    fn check_crack(&self) -> Result<(), ParamError> {
        let Some(crack) = self.crack else {
            return Ok(());
        };
        ranges::check("crack.angle", "crack.angle", crack.angle)?;
        check_range("crack.length", crack.length, 0.0, false, 1.0, true)
    }

    /// Loads a parameter set from a `.toml` or `.json` file and checks its fields ([`GearTrainParams::check_fields`]).
    pub fn load(path: impl AsRef<Path>) -> Result<Self, ParamError> {
        let path = path.as_ref();
        let text = read_parameter_file(path)?;
        match file_format(path)? {
            FileFormat::Toml => Self::from_toml_str(&text),
            FileFormat::Json => Self::from_json_str(&text),
        }
        .map_err(|e| match e {
            ParamError::ParseText { message } => ParamError::Parse {
                path: path.to_path_buf(),
                message,
            },
            other => other,
        })
    }

    /// A parameter set from TOML text, merged over the defaults and field-checked (see [`GearTrainParams::load`]).
    pub fn from_toml_str(text: &str) -> Result<Self, ParamError> {
        let given: toml::Value =
            toml::from_str(text).map_err(|e| text_parse_error(e.to_string()))?;
        Self::from_toml_value(given)
    }

    /// A parameter set from a TOML value (a table of the fields it sets), merged over the defaults and field-checked.
    /// Every field the value leaves out keeps its default, also inside a gear table (e.g. only
    /// `gears.i1.bore_radius`); unknown fields are still rejected by `deny_unknown_fields`. TOML is merged as TOML
    /// because its `nan` / `inf` literals have no JSON value: they reach check_fields(), which names the parameter, the
    /// value and the allowed range.
    pub fn from_toml_value(given: toml::Value) -> Result<Self, ParamError> {
        let mut merged =
            toml::Value::try_from(Self::default()).map_err(|e| text_parse_error(e.to_string()))?;
        merge_toml(&mut merged, given);
        let params: Self = merged
            .try_into()
            .map_err(|e: toml::de::Error| text_parse_error(e.to_string()))?;
        params.check_fields()?;
        Ok(params)
    }

    /// A parameter set from JSON text, merged over the defaults and field-checked.
    pub fn from_json_str(text: &str) -> Result<Self, ParamError> {
        let given: serde_json::Value =
            serde_json::from_str(text).map_err(|e| text_parse_error(e.to_string()))?;
        let mut merged =
            serde_json::to_value(Self::default()).map_err(|e| text_parse_error(e.to_string()))?;
        merge_json(&mut merged, given);
        let params: Self =
            serde_json::from_value(merged).map_err(|e| text_parse_error(e.to_string()))?;
        params.check_fields()?;
        Ok(params)
    }

    /// Saves the parameter set to a `.toml` or `.json` file.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), ParamError> {
        let path = path.as_ref();
        let text = match file_format(path)? {
            FileFormat::Toml => toml::to_string_pretty(self).map_err(|e| ParamError::Parse {
                path: path.to_path_buf(),
                message: e.to_string(),
            })?,
            FileFormat::Json => {
                serde_json::to_string_pretty(self).map_err(|e| ParamError::Parse {
                    path: path.to_path_buf(),
                    message: e.to_string(),
                })?
            }
        };
        std::fs::write(path, text).map_err(|e| ParamError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
    }

    /// Total ratio i_tot = (z_I2/z_I1)(z_II2/z_II1)(1 + z_r/z_s) [-].
    pub fn total_ratio(&self) -> f64 {
        let g = &self.gears;
        let z = |p: &GearParams| f64::from(p.teeth);
        z(&g.i2) / z(&g.i1) * z(&g.ii2) / z(&g.ii1) * (1.0 + z(&g.ring) / z(&g.sun))
    }

    /// Output torque actually applied [N m]: T_out, or T_in i_tot with `tout_consistent` (A10).
    pub fn effective_output_torque(&self) -> f64 {
        if self.options.tout_consistent {
            self.operating.input_torque * self.total_ratio()
        } else {
            self.operating.output_torque
        }
    }
}

/// A parse error of text that came from no file ([`GearTrainParams::load`] names the file).
fn text_parse_error(message: String) -> ParamError {
    ParamError::ParseText {
        message: message.trim_end().to_string(),
    }
}

/// Overwrites `base` with `given`, recursing into tables present in both.
fn merge_json(base: &mut serde_json::Value, given: serde_json::Value) {
    match (base, given) {
        (serde_json::Value::Object(b), serde_json::Value::Object(g)) => {
            for (key, value) in g {
                match b.get_mut(&key) {
                    Some(slot) => merge_json(slot, value),
                    None => {
                        b.insert(key, value);
                    }
                }
            }
        }
        (slot, value) => *slot = value,
    }
}

/// [`merge_json`] for TOML values.
fn merge_toml(base: &mut toml::Value, given: toml::Value) {
    match (base, given) {
        (toml::Value::Table(b), toml::Value::Table(g)) => {
            for (key, value) in g {
                match b.get_mut(&key) {
                    Some(slot) => merge_toml(slot, value),
                    None => {
                        b.insert(key, value);
                    }
                }
            }
        }
        (slot, value) => *slot = value,
    }
}

/// Mesh names in the order of the per-mesh arrays.
pub const MESH_NAMES: [&str; 4] = ["I", "II", "sun-planet", "ring-planet"];

/// S_a [m] expressed in the unit of the B&K factor (µin or µm).
pub fn roughness_in_unit(roughness: f64, unit: RoughnessUnit) -> f64 {
    match unit {
        RoughnessUnit::MicroInch => roughness / 25.4e-9,
        RoughnessUnit::Micrometre => roughness * 1e6,
    }
}

/// The largest parameter file [bytes] that [`GearTrainParams::load`] reads. A full parameter set is a few KiB; the
/// cap keeps a wrong path (a device, an endless file) from consuming the memory of the process that loads it.
pub const MAX_PARAMETER_FILE_BYTES: u64 = 1 << 20;

/// The contents of a parameter file: a regular file (after symbolic links) of at most
/// [`MAX_PARAMETER_FILE_BYTES`], valid UTF-8. Devices, FIFOs, sockets and directories are refused before they are
/// read; the file is opened non-blocking, so a FIFO put in place after the check cannot block the open either, and
/// the read stops one byte past the cap whatever the file claims its size is.
fn read_parameter_file(path: &Path) -> Result<String, ParamError> {
    use std::io::Read;
    let io_error = |message: String| ParamError::Io {
        path: path.to_path_buf(),
        message,
    };
    let check_kind = |metadata: &std::fs::Metadata| {
        if metadata.is_file() {
            Ok(())
        } else {
            Err(io_error(format!(
                "is not a regular file (it is {}); a parameter file must be a regular .toml or .json file",
                file_kind(&metadata.file_type())
            )))
        }
    };
    check_kind(&std::fs::metadata(path).map_err(|e| io_error(e.to_string()))?)?;
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path).map_err(|e| io_error(e.to_string()))?;
    check_kind(&file.metadata().map_err(|e| io_error(e.to_string()))?)?;
    let mut bytes = Vec::new();
    file.take(MAX_PARAMETER_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| io_error(e.to_string()))?;
    if bytes.len() as u64 > MAX_PARAMETER_FILE_BYTES {
        return Err(io_error(format!(
            "is larger than the limit of {MAX_PARAMETER_FILE_BYTES} bytes (1 MiB) for a parameter file"
        )));
    }
    String::from_utf8(bytes).map_err(|e| io_error(format!("is not valid UTF-8 text: {e}")))
}

/// A readable name of a file type, for the error of [`read_parameter_file`].
fn file_kind(kind: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if kind.is_char_device() {
            return "a character device";
        }
        if kind.is_block_device() {
            return "a block device";
        }
        if kind.is_fifo() {
            return "a FIFO";
        }
        if kind.is_socket() {
            return "a socket";
        }
    }
    if kind.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

enum FileFormat {
    Toml,
    Json,
}

fn file_format(path: &Path) -> Result<FileFormat, ParamError> {
    match path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("toml") => Ok(FileFormat::Toml),
        Some("json") => Ok(FileFormat::Json),
        _ => Err(ParamError::UnknownFormat {
            path: path.to_path_buf(),
        }),
    }
}

/// How the gearbox is bonded to its neighbours (MODEL.md §14.1). The serde names are the mode names of the FMU's
/// `coupling` parameter (codes 1, 2, 3 in this order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Coupling {
    /// The paper's model: the excitation frequency is prescribed, T_in and T_out act on I1 and the carrier.
    #[default]
    Prescribed,
    /// The input flange takes a speed and returns the reaction torque; the output flange takes the load torque
    /// and returns speed and angle.
    SpeedTorque,
    /// Both flanges take torques and return speeds and angles.
    TorqueTorque,
}

/// How finely the coupled modes resolve the meshes (MODEL.md §14.9). The serde names are the mode names of the
/// FMU's `fidelity` parameter, its codes [`Fidelity::code`] (1, 2, 3 in [`Fidelity::ALL`]'s order).
/// `prescribed` always resolves the meshes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// The mesh-resolved model: tabulated stiffness and friction along the mesh cycle, transmission error,
    /// backlash events, the integrator of `solver.method`.
    #[default]
    Mesh,
    /// Shafts, inertias, port dynamics and losses kept, the mesh ripple gone: every mesh at the cycle means of
    /// its stiffness and friction products, no transmission error, integrated by ROS34PW2 (not held to the
    /// planet modes' explicit stability limit).
    MeanMesh,
    /// The meshes of `mean_mesh` held at their quasi-static deflection: the train a rigid chain at the kinematic
    /// ratios between its port shafts, with its inertia and the mean friction losses; no mesh mode.
    RigidMesh,
}

impl Fidelity {
    /// Every fidelity, in the order of its code.
    pub const ALL: [Fidelity; 3] = [Fidelity::Mesh, Fidelity::MeanMesh, Fidelity::RigidMesh];

    /// The code of the FMU's `fidelity` Integer: 1 + the position in [`Fidelity::ALL`].
    pub fn code(self) -> i32 {
        1 + Self::ALL.iter().position(|f| *f == self).unwrap_or(0) as i32
    }

    /// The fidelity of a code, `None` outside [1, `ALL.len()`].
    pub fn from_code(code: i32) -> Option<Fidelity> {
        usize::try_from(code - 1)
            .ok()
            .and_then(|i| Self::ALL.get(i).copied())
    }

    /// The serde name (`mesh`, `mean_mesh`, `rigid_mesh`).
    pub fn name(self) -> &'static str {
        match self {
            Fidelity::Mesh => "mesh",
            Fidelity::MeanMesh => "mean_mesh",
            Fidelity::RigidMesh => "rigid_mesh",
        }
    }

    /// The allowed codes and their names, for messages: "[1, 3] (1 = mesh, 2 = mean_mesh, 3 = rigid_mesh)".
    pub fn allowed() -> String {
        let names: Vec<String> = Self::ALL
            .iter()
            .map(|f| format!("{} = {}", f.code(), f.name()))
            .collect();
        format!("[1, {}] ({})", Self::ALL.len(), names.join(", "))
    }
}

/// A compliant port shaft between a flange and the first / last gear member (MODEL.md §14.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shaft {
    /// Torsional stiffness k [N m/rad].
    /// ```text
    /// range: (0, ∞)
    /// ```
    pub stiffness: f64,
    /// Torsional damping c [N m s/rad].
    /// ```text
    /// range: (0, ∞)
    /// ```
    pub damping: f64,
}

/// The drivetrain ports: the coupling mode and the two port shafts (MODEL.md §14).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Ports {
    pub coupling: Coupling,
    /// Between the input flange and I1.
    pub input_shaft: Shaft,
    /// Between the carrier and the output flange.
    pub output_shaft: Shaft,
    /// Free length L of both port shafts [m]; it sets the flange inertia J_f = ρ L² k / (2G) (half the shaft's
    /// own inertia, MODEL.md §14.3).
    /// ```text
    /// range: (0, 10] m
    /// ```
    pub shaft_length: f64,
    /// Mesh-resolved or mean-mesh dynamics of the coupled modes (MODEL.md §14.9).
    pub fidelity: Fidelity,
}

/// The assumed free length of the port shafts (Table 1 gives none) [m] (MODEL.md §14.3).
pub const PORT_SHAFT_LENGTH: f64 = 0.1;
/// The radius of the carrier's output shaft (Table 1 gives none): the largest shaft of Table 1 (II2) [m].
pub const CARRIER_SHAFT_RADIUS: f64 = 0.015;
/// The damping ratio of a port shaft on its flange, eq. (36) applied to the shaft (MODEL.md §14.3) [-].
pub const PORT_SHAFT_DAMPING_RATIO: f64 = 0.07;
/// The output flange carries the hub of the coupling to the driven machine, taken as a solid steel disc of this
/// radius and length [m] (a flange coupling half for the 30 mm carrier shaft, J = 0.0202 kg m²; MODEL.md §14.3).
/// A neighbour that returns a torque with a damping d in the flange speed, exchanged explicitly at a step h, is
/// stable for d h ≲ J_fo (§14.7); the shaft's own inertia alone (3.1e-5 kg m²) would limit d to 0.3 N m s/rad at
/// h = 1e-4 s.
pub const OUTPUT_HUB_RADIUS: f64 = 0.08;
pub const OUTPUT_HUB_LENGTH: f64 = 0.04;
/// The damping ratio of the output port element (carrier shaft and coupling hub) on its flange mode (281 Hz)
/// [-]: an interface mode, damped so that it settles within a communication step of up to 1 ms (decay rate
/// ζ ω = 1 235 1/s) and the explicit exchange with a damped neighbour stays stable (MODEL.md §14.3, §14.7).
pub const OUTPUT_PORT_DAMPING_RATIO: f64 = 0.7;

impl Material {
    /// Shear modulus G = E / (2 (1 + ν)) [Pa].
    pub fn shear_modulus(&self) -> f64 {
        self.elastic_modulus / (2.0 * (1.0 + self.poisson_ratio))
    }
}

impl Shaft {
    /// A solid shaft of `radius` and `length` of `material` whose flange carries `hub` [kg m²]: k = G π r⁴ / (2 L),
    /// and c = 2 ζ √(k J_f) with the flange inertia J_f of [`Ports::flange_inertia`] and the damping ratio `zeta`
    /// (MODEL.md §14.3).
    pub fn solid(radius: f64, length: f64, material: &Material, hub: f64, zeta: f64) -> Self {
        let stiffness =
            material.shear_modulus() * std::f64::consts::PI * radius.powi(4) / (2.0 * length);
        let flange = flange_inertia(stiffness, length, material) + hub;
        Shaft {
            stiffness,
            damping: 2.0 * zeta * (stiffness * flange).sqrt(),
        }
    }
}

/// Half the own inertia ρ J_p L of a solid shaft of stiffness k = G J_p / L: J_f = ρ L² k / (2 G) [kg m²].
fn flange_inertia(stiffness: f64, length: f64, material: &Material) -> f64 {
    material.density * length * length * stiffness / (2.0 * material.shear_modulus())
}

/// The inertia of the output coupling hub ([`OUTPUT_HUB_RADIUS`], [`OUTPUT_HUB_LENGTH`]) of `material` [kg m²].
pub fn output_hub_inertia(material: &Material) -> f64 {
    0.5 * material.density * std::f64::consts::PI * OUTPUT_HUB_RADIUS.powi(4) * OUTPUT_HUB_LENGTH
}

impl Default for Ports {
    /// Table 1 as solid steel shafts: the I1 shaft (r = 5 mm) at the input, the assumed carrier shaft
    /// ([`CARRIER_SHAFT_RADIUS`]) at the output, both [`PORT_SHAFT_LENGTH`] long.
    fn default() -> Self {
        let material = Material::default();
        let radius_in = Gears::default().i1.bore_radius;
        Ports {
            coupling: Coupling::Prescribed,
            input_shaft: Shaft::solid(
                radius_in,
                PORT_SHAFT_LENGTH,
                &material,
                0.0,
                PORT_SHAFT_DAMPING_RATIO,
            ),
            output_shaft: Shaft::solid(
                CARRIER_SHAFT_RADIUS,
                PORT_SHAFT_LENGTH,
                &material,
                output_hub_inertia(&material),
                OUTPUT_PORT_DAMPING_RATIO,
            ),
            shaft_length: PORT_SHAFT_LENGTH,
            fidelity: Fidelity::Mesh,
        }
    }
}

impl Ports {
    /// Every port parameter finite and > 0 (the length at most 10 m).
    pub fn validate(&self) -> Result<(), ParamError> {
        positive("input_shaft.stiffness", self.input_shaft.stiffness)?;
        positive("input_shaft.damping", self.input_shaft.damping)?;
        positive("output_shaft.stiffness", self.output_shaft.stiffness)?;
        positive("output_shaft.damping", self.output_shaft.damping)?;
        check_range("shaft_length", self.shaft_length, 0.0, true, 10.0, false)
    }

    /// The flange inertias [input, output] of `material` [kg m²]: half of each shaft's own inertia, and the
    /// coupling hub at the output.
    pub fn flange_inertia(&self, material: &Material) -> [f64; 2] {
        let half = |s: &Shaft| flange_inertia(s.stiffness, self.shaft_length, material);
        [
            half(&self.input_shaft),
            half(&self.output_shaft) + output_hub_inertia(material),
        ]
    }
}
