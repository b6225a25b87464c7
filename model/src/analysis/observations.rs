//! The paper's single-point observations (MODEL.md §7, Figs 7 and 12): at a few Ω_I of cases B and C, the state of
//! the motion and the spectral lines its spectrum of u_I shows. `gearsim reproduce` and the Python calibration both
//! judge the model against this one table.

use super::classify::RegimeFamily;
use super::intervals::ReferenceCase;

/// One observation: Ω_I, the paper's state, the lines it shows, and whether the paper says "only" these lines.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperObservation {
    pub omega: f64,
    pub regime: RegimeFamily,
    pub lines: &'static [&'static str],
    pub only: bool,
}

const fn seen(
    omega: f64,
    regime: RegimeFamily,
    lines: &'static [&'static str],
    only: bool,
) -> PaperObservation {
    PaperObservation {
        omega,
        regime,
        lines,
        only,
    }
}

use RegimeFamily::{Chaotic, QuasiPeriodic, TwoTQuasiPeriodic};

/// Fig. 7: case B (healthy, flash temperature on).
const FIG7: [PaperObservation; 7] = [
    seen(0.62, Chaotic, &["f_I", "f_II", "f_I-f_II"], false),
    seen(0.8, QuasiPeriodic, &["f_I", "f_I-f_II"], false),
    seen(1.08, TwoTQuasiPeriodic, &["f_I", "f_I/2"], false),
    seen(1.13, TwoTQuasiPeriodic, &["f_I/2"], false),
    seen(1.5, Chaotic, &["f_I"], false),
    seen(1.78, TwoTQuasiPeriodic, &["f_I", "f_I/2"], false),
    seen(2.1, QuasiPeriodic, &["f_I"], true),
];

/// Fig. 12: case C (cracked, flash temperature on); the sidebands f_I ± f_d are the crack's signature.
const FIG12: [PaperObservation; 6] = [
    seen(
        0.6,
        Chaotic,
        &["f_I", "f_II", "f_I-f_II", "f_I-f_d", "f_I+f_d"],
        false,
    ),
    seen(0.9, QuasiPeriodic, &["f_I"], false),
    seen(1.0, TwoTQuasiPeriodic, &["f_I", "f_I/2"], false),
    seen(1.7, Chaotic, &["f_I"], false),
    seen(1.85, TwoTQuasiPeriodic, &["f_I", "f_I/2"], false),
    seen(2.0, QuasiPeriodic, &["f_I"], true),
];

/// The fault sidebands: a spectrum resolves them only in a window long enough to separate f_I ± f_d from f_I.
pub const SIDEBAND_LABELS: [&str; 2] = ["f_I-f_d", "f_I+f_d"];

/// The observations of `case` (case A has no single-point figure).
pub fn paper_observations(case: ReferenceCase) -> &'static [PaperObservation] {
    match case {
        ReferenceCase::A => &[],
        ReferenceCase::B => &FIG7,
        ReferenceCase::C => &FIG12,
    }
}
