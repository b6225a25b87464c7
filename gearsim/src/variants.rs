//! The model variants of `gearsim reproduce` (the fidelity study of MODEL.md §12, §13): case B with one switch
//! changed ([`Variant`]), each swept over Ω_I into DIR/variants/<name>/ and compared with MODEL.md §7 case B, and
//! the "Model variants" section of comparison.md.

use crate::bifurcation::{IntervalsFile, SweepWindow, bifurcation_to_dir};
use crate::cli_error::CliError;
use crate::files::prepare_dir;
use crate::progress_lines::Progress;
use crate::units::Scales;
use geartrain::analysis::cases::Variant;
use geartrain::analysis::classify::RegimeFamily;
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::intervals::{ReferenceCase, reference_intervals};
use geartrain::analysis::sweep::SweepParams;
use geartrain::analysis::sweep_setting::SweepSetting;
use geartrain::params::GearTrainParams;
use geartrain::valid::ValidParams;
use std::fmt::Write as _;
use std::path::Path;

/// One bifurcation sweep of `params` under the sweep `setting` with its progress, every file of `gearsim bifurcation`
/// written into `dir`, compared with MODEL.md §7 `case`.
#[allow(clippy::too_many_arguments)]
pub fn sweep_to_dir(
    params: &ValidParams,
    setting: SweepSetting,
    omegas: &[f64],
    omega_text: &str,
    window: &SweepWindow,
    case: ReferenceCase,
    dir: &Path,
    title: &str,
    progress: &Progress,
) -> Result<IntervalsFile, CliError> {
    let point = GearPoint::new(params)?;
    let scales = Scales::of(&point, params.gears.i1.teeth);
    let sweep = SweepParams {
        setting,
        progress: true,
        ..SweepParams::default()
    };
    progress.note(&format!("{title}, {} points", omegas.len()));
    bifurcation_to_dir(
        &point, omegas, &sweep, window, case, omega_text, dir, title, &scales,
    )
    .inspect(|file| {
        progress.note(&format!(
            "{title}: {} points in {:.1} s, mean boundary error {}",
            file.points,
            file.wall_seconds,
            file.comparison_with_model_md
                .mean_abs_error
                .map_or("n/a".to_string(), |e| format!("{e:.3}"))
        ))
    })
}

/// Sweeps every [`Variant`] over `omegas` into `dir/variants/<name>/`; the results in [`Variant::ALL`] order.
/// The variants discard the full transient at every point: the short-first transient was checked on the
/// regime intervals of cases A, B and C only.
pub fn sweep_variants(
    base: &GearTrainParams,
    omegas: &[f64],
    omega_text: &str,
    periods: u64,
    dir: &Path,
    progress: &Progress,
) -> Result<Vec<(Variant, IntervalsFile)>, CliError> {
    let root = prepare_dir(&dir.join("variants"))?;
    let mut results = Vec::with_capacity(Variant::ALL.len());
    for variant in Variant::ALL {
        let sub = prepare_dir(&root.join(variant.name()))?;
        let title = format!(
            "variant {}: case B, {}, u_I at tau = nT",
            variant.name(),
            variant.description()
        );
        let file = sweep_to_dir(
            &ValidParams::new(variant.params(base))?,
            variant.sweep_setting(),
            omegas,
            omega_text,
            &SweepWindow::paper(periods, true),
            ReferenceCase::B,
            &sub,
            &title,
            progress,
        )?;
        results.push((variant, file));
    }
    Ok(results)
}

/// The jump: the end of the first interval when it is periodic and another regime follows.
pub fn jump_position(file: &IntervalsFile) -> Option<f64> {
    match file.intervals.as_slice() {
        [first, _, ..] if first.regime == RegimeFamily::Periodic => Some(first.end),
        _ => None,
    }
}

fn error_cell(e: Option<f64>) -> String {
    e.map_or("n/a".into(), |e| format!("{e:.3}"))
}

/// The "Model variants" section of comparison.md: one row per variant, then the aligned boundaries per variant.
pub fn write_variants(report: &mut String, step: f64, variants: &[(Variant, IntervalsFile)]) {
    let reference = reference_intervals(ReferenceCase::B);
    let paper_jump = reference.first().map_or(f64::NAN, |iv| iv.end);
    let _ = writeln!(
        report,
        "## Model variants: case B with one switch changed\n"
    );
    let _ = writeln!(
        report,
        "Each variant is case B (Fig. 6b) with the one change named, swept over Omega_I = 0.01 … 2.5 in steps of \
         {step} (the default row is case B itself at the same step, for a like-for-like comparison) and compared with \
         MODEL.md §7 case B like the case sweeps: regimes merged by family and aligned in order. `mean error` counts the \
         boundaries with both neighbours aligned, `with one-sided` adds those with one; the jump is the end of the \
         first (periodic) interval (paper {paper_jump:.2}). Files: variants/<name>/ (regimes.csv, intervals.json, \
         points.csv, bifurcation.png).\n"
    );
    let _ = writeln!(
        report,
        "| variant | change | mean error | with one-sided | intervals | jump | unmatched paper / extra ours | sweep wall time [s] |\n\
         |---|---|---|---|---|---|---|---|"
    );
    for (variant, file) in variants {
        let c = &file.comparison_with_model_md;
        let _ = writeln!(
            report,
            "| {} | {} | {} | {} | {} | {} | {} / {} | {:.1} |",
            variant.name(),
            variant.description(),
            error_cell(c.mean_abs_error),
            error_cell(c.mean_abs_error_with_one_sided),
            file.intervals.len(),
            jump_position(file).map_or("none".into(), |j| format!("{j:.3}")),
            c.unmatched_reference,
            c.unmatched_simulated,
            file.wall_seconds
        );
    }
    let Some((_, first)) = variants.first() else {
        return;
    };
    let boundaries = &first.comparison_with_model_md.boundaries;
    let _ = writeln!(
        report,
        "\nAligned boundaries per variant (ours − paper; `1s` = one-sided, – = no counterpart):\n"
    );
    let _ = write!(report, "| variant |");
    for b in boundaries {
        let _ = write!(report, " {} → {} ({:.2}) |", b.from, b.to, b.reference);
    }
    let _ = writeln!(report, "\n|---|{}", "---|".repeat(boundaries.len()));
    for (variant, file) in variants {
        let _ = write!(report, "| {} |", variant.name());
        for b in &file.comparison_with_model_md.boundaries {
            let cell = b.simulated.map_or("–".into(), |s| {
                format!(
                    "{:+.3}{}",
                    s - b.reference,
                    if b.one_sided { " 1s" } else { "" }
                )
            });
            let _ = write!(report, " {cell} |");
        }
        let _ = writeln!(report);
    }
    let _ = writeln!(report);
}
