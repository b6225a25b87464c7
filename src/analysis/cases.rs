//! The paper's three comparison cases (MODEL.md §7), as modifications of a parameter set.

use crate::analysis::intervals::ReferenceCase;
use crate::params::{Crack, GearTrainParams, ThermalMode};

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
