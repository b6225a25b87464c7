//! The linearised natural frequencies of the train (MODEL.md §12) from `dynamics::modal`: constant mean mesh
//! stiffnesses, no backlash, friction or damping, ring fixed. Printed in Hz and in units of ω_e, for the mean
//! stiffnesses of the healthy tables without flash temperature (case A, beside MODEL.md §12, which uses the
//! stiffnesses of MODEL.md §6) and with it (case B: the flash-temperature term lowers every mean stiffness).
//!
//! Run: `cargo run --release --example modal`. Writes nothing.

use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::dynamics::modal::modal_analysis;
use geartrain::params::GearTrainParams;
use geartrain::tables::build_tables;
use geartrain::valid::ValidParams;

/// MODEL.md §12: ω/ω_e of the seven elastic modes at the mean stiffnesses of MODEL.md §6.
const MODEL_SECTION_12: [f64; 7] = [0.99531, 3.42225, 21.608, 60.774, 60.774, 60.774, 61.100];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let base = GearTrainParams::default();
    for (label, case) in [
        ("case A (no flash)", ReferenceCase::A),
        ("case B (flash M1)", ReferenceCase::B),
    ] {
        let tables = build_tables(&ValidParams::new(case_params(&base, case))?)?;
        // k_avg of each mesh (I, II, s–p, r–p) from the first-harmonic fit of eq. (38).
        let k_mean = std::array::from_fn(|j| tables.meshes[j].k_avg);
        let modal = modal_analysis(&tables.derived, k_mean);
        println!(
            "{label}: ω_e = {:.1} rad/s, k_mean = {:.3e} {:.3e} {:.3e} {:.3e} N/m",
            modal.omega_e, k_mean[0], k_mean[1], k_mean[2], k_mean[3]
        );
        let with_reference = case == ReferenceCase::A;
        println!(
            "  mode {:>10} {:>10} {:>14}",
            "f [Hz]",
            "ω/ω_e",
            if with_reference { "MODEL.md §12" } else { "" }
        );
        for (i, mode) in modal.modes.iter().enumerate() {
            let reference = if with_reference {
                format!("{:.4}", MODEL_SECTION_12[i])
            } else {
                String::new()
            };
            println!(
                "  {:>4} {:>10.1} {:>10.4} {reference:>14}",
                i + 1,
                mode.hz,
                mode.omega_over_omega_e
            );
        }
    }
    Ok(())
}
