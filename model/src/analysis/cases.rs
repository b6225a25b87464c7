//! The paper's three comparison cases (MODEL.md §7), as modifications of a parameter set, and the model variants
//! of the fidelity study: case B with one modelling switch changed (MODEL.md §12, §13).

use crate::analysis::intervals::ReferenceCase;
use crate::analysis::sweep_setting::SweepSetting;
use crate::params::{
    CarrierFriction, Crack, DampingForm, DampingMass, FoundationConvention, FrictionModel,
    FrictionWindow, GearTrainParams, StiffnessAmplitude, TePhase, ThermalMode,
};

/// Crack of case C: q = 1.0 mm at ν = 70° (MODEL.md §7, Fig. 11).
pub const CASE_C_CRACK_MM: f64 = 1.0;
/// Crack angle of case C [°].
pub const CASE_C_CRACK_ANGLE_DEG: f64 = 70.0;

/// `base` set up as `case`: A healthy without flash temperature, B healthy with flash temperature (the thermal
/// mode of `base`, M1 unless changed; M1 if `base` has it off), C flash temperature + crack q = 1.0 mm, ν = 70°.
/// Every other parameter of `base` is kept (the §4.1 settings are the defaults).
pub fn case_params(base: &GearTrainParams, case: ReferenceCase) -> GearTrainParams {
    let mut p = base.clone();
    let flash_mode = match base.options.thermal_mode {
        ThermalMode::Off => ThermalMode::M1,
        mode => mode,
    };
    match case {
        ReferenceCase::A => {
            p.options.thermal_mode = ThermalMode::Off;
            p.crack = None;
        }
        ReferenceCase::B => {
            p.options.thermal_mode = flash_mode;
            p.crack = None;
        }
        ReferenceCase::C => {
            p.options.thermal_mode = flash_mode;
            p.crack = Some(Crack::from_mm_deg(CASE_C_CRACK_MM, CASE_C_CRACK_ANGLE_DEG));
        }
    }
    p
}

/// Parses `A`, `B` or `C` (case-insensitive).
pub fn parse_case(text: &str) -> Option<ReferenceCase> {
    match text.trim().to_ascii_uppercase().as_str() {
        "A" => Some(ReferenceCase::A),
        "B" => Some(ReferenceCase::B),
        "C" => Some(ReferenceCase::C),
        _ => None,
    }
}

/// The constant friction coefficient of the MODEL.md §13 reference simulation [-].
pub const VARIANT_CONSTANT_MU: f64 = 0.06;

/// A model variant of the fidelity study: case B (the paper's Fig. 6b) with one switch changed, swept over Ω_I
/// and compared with MODEL.md §7 case B. [`Variant::Default`] is case B itself, the like-for-like baseline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    /// Case B as configured, swept up.
    Default,
    /// Flash thermal mode M2 (ΔT = T_C − T_0) instead of M1 (MODEL.md §4.5, §13).
    ThermalM2,
    /// Damping with the gear masses of Table 1, the paper's literal form (A11).
    DampingGear,
    /// Sainsot's own foundation lever arm (MODEL.md §10, §13: +6–12 % k_avg).
    FoundationSainsot,
    /// Constant μ = [`VARIANT_CONSTANT_MU`] in place of Benedict–Kelley (the MODEL.md §13 reference run).
    ConstantMu,
    /// Carrier friction torque of the complete derivation (MODEL.md §12 item 1).
    CarrierConsistent,
    /// The default model swept down in Ω_I (MODEL.md §13: hysteresis at the jump).
    SweepDown,
    /// The default model with every point from its static solution (no continuation, MODEL.md §13).
    SweepFixedState,
    /// The transmission error of every mesh with the phase of its stiffness harmonic (A14).
    TePhaseShared,
    /// The transmission error of every mesh largest where its stiffness is smallest (A14).
    TePhaseLoadedSte,
    /// Mesh damping proportional to the mesh stiffness, c_j k_j(t) / k_mean,j (MODEL.md §4.9).
    DampingStiffnessProportional,
    /// The stiffness harmonic of eq. (38) with half the table's peak-to-peak range as amplitude (MODEL.md §4.9).
    StiffnessHalfPeakToPeak,
    /// The tracked friction pair of eqs (39)–(43) centred on the pitch point (MODEL.md §4.9, A19).
    FrictionPitchCentred,
}

impl Variant {
    /// Every variant, the baseline first.
    pub const ALL: [Variant; 13] = [
        Variant::Default,
        Variant::ThermalM2,
        Variant::DampingGear,
        Variant::FoundationSainsot,
        Variant::ConstantMu,
        Variant::CarrierConsistent,
        Variant::SweepDown,
        Variant::SweepFixedState,
        Variant::TePhaseShared,
        Variant::TePhaseLoadedSte,
        Variant::DampingStiffnessProportional,
        Variant::StiffnessHalfPeakToPeak,
        Variant::FrictionPitchCentred,
    ];

    /// Short name, used as a folder name.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Default => "default",
            Variant::ThermalM2 => "thermal_m2",
            Variant::DampingGear => "damping_gear",
            Variant::FoundationSainsot => "foundation_sainsot",
            Variant::ConstantMu => "constant_mu",
            Variant::CarrierConsistent => "carrier_consistent",
            Variant::SweepDown => "sweep_down",
            Variant::SweepFixedState => "sweep_fixed_state",
            Variant::TePhaseShared => "te_phase_shared",
            Variant::TePhaseLoadedSte => "te_phase_loaded_ste",
            Variant::DampingStiffnessProportional => "damping_stiffness_proportional",
            Variant::StiffnessHalfPeakToPeak => "stiffness_half_peak_to_peak",
            Variant::FrictionPitchCentred => "friction_pitch_centred",
        }
    }

    /// What differs from case B.
    pub fn description(self) -> &'static str {
        match self {
            Variant::Default => {
                "none: case B (defaults M1, equivalent, paper, Benedict–Kelley, paper; up)"
            }
            Variant::ThermalM2 => "thermal mode M2 (ΔT = T_C − T_0)",
            Variant::DampingGear => "damping mass `gear` (Table 1 gear masses, paper literal)",
            Variant::FoundationSainsot => "foundation convention `sainsot`",
            Variant::ConstantMu => "constant friction μ = 0.06",
            Variant::CarrierConsistent => "carrier friction `consistent`",
            Variant::SweepDown => "sweep direction down",
            Variant::SweepFixedState => {
                "sweep `fixed_state` (every point from its static solution)"
            }
            Variant::TePhaseShared => "TE phase `shared` (ψ_j = ϕ_j)",
            Variant::TePhaseLoadedSte => "TE phase `loaded_ste` (ψ_j = ϕ_j − π/2)",
            Variant::DampingStiffnessProportional => {
                "damping form `stiffness_proportional` (c_j k_j(t) / k_mean,j)"
            }
            Variant::StiffnessHalfPeakToPeak => {
                "stiffness amplitude `half_peak_to_peak` ((max − min) / 2)"
            }
            Variant::FrictionPitchCentred => {
                "friction window `pitch_centred` (tracked pair s ∈ [s_P − p_b/2, s_P + p_b/2))"
            }
        }
    }

    /// Changes the variant's switch in `params` (case B already applied); the other switches are kept.
    pub fn apply(self, params: &mut GearTrainParams) {
        let o = &mut params.options;
        match self {
            Variant::Default | Variant::SweepDown | Variant::SweepFixedState => {}
            Variant::ThermalM2 => o.thermal_mode = ThermalMode::M2,
            Variant::DampingGear => o.damping_mass = DampingMass::Gear,
            Variant::FoundationSainsot => o.foundation = FoundationConvention::Sainsot,
            Variant::ConstantMu => o.friction = FrictionModel::Constant(VARIANT_CONSTANT_MU),
            Variant::CarrierConsistent => o.carrier_friction = CarrierFriction::Consistent,
            Variant::TePhaseShared => o.te_phase = [TePhase::Shared; 4],
            Variant::TePhaseLoadedSte => o.te_phase = [TePhase::LoadedSte; 4],
            Variant::DampingStiffnessProportional => {
                o.damping_form = DampingForm::StiffnessProportional
            }
            Variant::StiffnessHalfPeakToPeak => {
                o.stiffness_amplitude = StiffnessAmplitude::HalfPeakToPeak
            }
            Variant::FrictionPitchCentred => o.friction_window = FrictionWindow::PitchCentred,
        }
    }

    /// The sweep setting of the variant's sweep.
    pub fn sweep_setting(self) -> SweepSetting {
        match self {
            Variant::SweepDown => SweepSetting::ContinuationDown,
            Variant::SweepFixedState => SweepSetting::FixedState,
            _ => SweepSetting::ContinuationUp,
        }
    }

    /// `base` set up as case B with this variant applied.
    pub fn params(self, base: &GearTrainParams) -> GearTrainParams {
        let mut p = case_params(base, ReferenceCase::B);
        self.apply(&mut p);
        p
    }
}
