//! `gearsim reproduce`: every figure of the paper the model can make — Figs 3 and 4 (stiffness), 6a, 6b and 11
//! (bifurcation diagrams of cases A, B, C), 7 and 12 (time history, phase portrait, Poincaré map, spectrum at
//! the paper's Ω values), 10 (experiment-style spectra) — as PNG + CSV, and DIR/comparison.md: our regime
//! intervals beside MODEL.md §7 with the boundary differences, the §7 observations checked one by one, and the
//! model variants of the fidelity study (case B with one switch changed, `variants.rs`).

use crate::bifurcation::{IntervalsFile, SweepWindow};
use crate::boundary_chart::{boundary_panel, write_boundary_errors};
use crate::case_arg::{CaseArg, CrackArgs, load_case_params, load_params, reference_name};
use crate::cli_error::{CliError, invalid};
use crate::experiment::{
    ALIGNED_REVOLUTIONS, ALIGNED_SAMPLES_PER_MESH, Experiment, ExperimentResult, ExperimentWindow,
    experiment_params, run_experiment, write_experiment as write_experiment_files,
};
use crate::files::{prepare_dir, write_text};
use crate::omega_grid::{Grid, omega_grid};
use crate::progress_lines::Progress;
use crate::simulate::{
    Figure, RunWindow, SimulateSummary, Simulation, simulate_point, write_simulation,
};
use crate::units::Scales;
use crate::variants::{sweep_to_dir, sweep_variants, write_variants};
use clap::Args;
use geartrain::analysis::cases::Variant;
use geartrain::analysis::classify::{Regime, RegimeFamily};
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::intervals::{
    BoundaryMatch, ReferenceCase, RegimeInterval, reference_intervals,
};
use geartrain::analysis::observations::{PaperObservation, SIDEBAND_LABELS, paper_observations};
use geartrain::analysis::operating_point::LyapunovMode;
use geartrain::analysis::spectrum::{
    GEAR_TRAIN_LINES, IdentifiedLine, LineCriteria, VISIBLE_FRACTION, Window, amplitude_spectrum,
    identify_lines,
};
use geartrain::analysis::sweep_setting::SweepSetting;
use geartrain::params::GearTrainParams;
use geartrain::valid::ValidParams;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::f64::consts::TAU;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// The full fidelity study: case sweeps over Omega_I = 0.01 … 2.5 in steps of 0.01 (250 points each) and the
    /// model variants at 0.02 (125 points each, `analysis::cases::Variant`), about 20 min on 2 cores. Without it the quick run: case
    /// sweeps over 0.05 … 2.5 in steps of 0.05 (50 points each) and no variants.
    #[arg(long)]
    pub full: bool,
    /// Omega_I step of the three case sweeps over 0.01 … 2.5 (default: the quick grid, or 0.01 with --full).
    #[arg(long, allow_negative_numbers = true)]
    pub omega_step: Option<f64>,
    /// Mesh periods discarded and kept per point (MODEL.md §5: 400 each).
    #[arg(long, default_value_t = 400)]
    pub periods: u64,
    /// Discard the whole transient at every point of the case sweeps (as `gearsim bifurcation
    /// --full-transient`); by default a point after a locked one tries a short transient first. The model
    /// variants always discard the whole transient.
    #[arg(long)]
    pub full_transient: bool,
    /// Parameter file (TOML or JSON) the cases are applied to.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Omega_I step of the model-variant sweeps (case B with one switch changed) over 0.01 … 2.5; 0 skips them
    /// (default: 0 in the quick run, 0.02 with --full or --variants-only).
    #[arg(long, allow_negative_numbers = true)]
    pub variant_step: Option<f64>,
    /// Only the model-variant sweeps and their section of comparison.md (no figures, no case sweeps).
    #[arg(long)]
    pub variants_only: bool,
    /// Spectrum panels of Figs 7 and 12 and the Fig. 10 spectra on a logarithmic amplitude axis.
    #[arg(long)]
    pub log_spectrum: bool,
}

/// The Ω_I grid of the quick run's case sweeps: 0.05 … 2.5 in steps of 0.05. It leaves out the costliest points
/// (a point costs about 1/Ω_I below 0.2) and resolves a boundary to ±0.025.
pub const QUICK_GRID: Grid = Grid {
    start: 0.05,
    step: 0.05,
};
/// The full study's grids: the case sweeps, and the variant sweeps.
pub const FULL_GRID: Grid = Grid {
    start: 0.01,
    step: 0.01,
};
pub const FULL_VARIANT_STEP: f64 = 0.02;

/// What a reproduce run sweeps, resolved from the flags.
#[derive(Debug, Clone, Copy)]
struct Plan {
    cases: Grid,
    variants: Option<Grid>,
    /// "quick", "full" or "custom": the name comparison.md and the summary give the run.
    name: &'static str,
}

impl Plan {
    fn of(args: &ReproduceArgs) -> Result<Self, CliError> {
        if let Some(step) = args.omega_step {
            if !(step.is_finite() && step > 0.0 && step <= 0.5) {
                return Err(invalid("--omega-step", step, "0 < step <= 0.5"));
            }
        }
        if let Some(step) = args.variant_step {
            if !(step.is_finite() && (0.0..=0.5).contains(&step)) {
                return Err(invalid(
                    "--variant-step",
                    step,
                    "0 (skip the variants) or 0 < step <= 0.5",
                ));
            }
            if args.variants_only && step == 0.0 {
                return Err(invalid(
                    "--variant-step",
                    step,
                    "0 < step <= 0.5 with --variants-only",
                ));
            }
        }
        let cases = match (args.omega_step, args.full) {
            (Some(step), _) => Grid::from_step(step),
            (None, true) => FULL_GRID,
            (None, false) => QUICK_GRID,
        };
        let variant_step = match (args.variant_step, args.full || args.variants_only) {
            (Some(step), _) => step,
            (None, true) => FULL_VARIANT_STEP,
            (None, false) => 0.0,
        };
        let custom = args.omega_step.is_some() || args.variant_step.is_some();
        Ok(Self {
            cases,
            variants: (variant_step > 0.0).then(|| Grid::from_step(variant_step)),
            name: match (custom, args.full) {
                (true, _) => "custom",
                (false, true) => "full",
                (false, false) => "quick",
            },
        })
    }

    /// The flags that reproduce this plan, for the header of comparison.md.
    fn flags(&self, args: &ReproduceArgs) -> String {
        let mut flags = String::new();
        if args.full {
            flags.push_str(" --full");
        }
        if let Some(step) = args.omega_step {
            flags.push_str(&format!(" --omega-step {step}"));
        }
        if let Some(step) = args.variant_step {
            flags.push_str(&format!(" --variant-step {step}"));
        }
        if args.variants_only {
            flags.push_str(" --variants-only");
        }
        if args.full_transient {
            flags.push_str(" --full-transient");
        }
        flags
    }
}

/// The Ω_I of the paper's sideband observation (MODEL.md §7, Fig. 12: case C at 0.6 shows f_I ± f_d).
const SIDEBAND_OMEGA: f64 = 0.6;

/// Companion spectra of u_I at [`SIDEBAND_OMEGA`] in the 80-revolution window: case B and case C.
struct SidebandWindows {
    healthy: Result<Vec<IdentifiedLine>, String>,
    cracked: Result<Vec<IdentifiedLine>, String>,
}

pub fn run(args: &ReproduceArgs) -> Result<(), CliError> {
    let plan = Plan::of(args)?;
    if args.periods < 8 {
        return Err(invalid("--periods", args.periods, ">= 8 mesh periods"));
    }
    let dir = prepare_dir(&args.out)?;
    let progress = Progress::start();
    let base = load_params(args.params.as_deref())?;
    progress.note(&format!(
        "{} run: case sweeps over Omega_I = {}{}",
        plan.name,
        plan.cases.text(),
        plan.variants
            .map_or(" (no model variants; --full adds them)".to_string(), |g| {
                format!(", model variants over {}", g.text())
            })
    ));
    let mut body = String::new();
    let mut sweeps = BTreeMap::new();
    if !args.variants_only {
        sweeps = paper_sections(args, &plan, &dir, &base, &progress, &mut body)?;
    }
    let mut variants = Vec::new();
    if let Some(grid) = plan.variants {
        let (omegas, omega_text) = omega_grid("--variant-step", grid)?;
        variants = sweep_variants(&base, &omegas, &omega_text, args.periods, &dir, &progress)?;
        write_variants(&mut body, grid.step, &variants);
    }
    let mut report = String::new();
    let _ = writeln!(
        report,
        "# Comparison with MODEL.md §7
"
    );
    let _ = writeln!(
        report,
        "Generated by `gearsim reproduce --out {}{} --periods {}` in {:.0} s: the **{}** run, case sweeps over Omega_I = {} ({} points each){}. Regimes are computed by the classifier (excitation-locked test, Poincaré geometry, Lyapunov exponent from a twin trajectory), not by eye; sweeps go up in Omega_I (unless a variant says otherwise) with warm-start continuation in {} parallel segments.{}\n",
        args.out.display(),
        plan.flags(args),
        args.periods,
        progress.seconds(),
        plan.name,
        plan.cases.text(),
        omega_grid("--omega-step", plan.cases)?.0.len(),
        plan.variants
            .map_or(", no model variants".to_string(), |g| format!(
                ", model variants over {}",
                g.text()
            )),
        rayon::current_num_threads(),
        if plan.name == "quick" {
            " The quick grid resolves a boundary only to ±0.025 in Omega_I (half its step) and skips the model \
             variants: `gearsim reproduce --full` runs the fidelity study (steps 0.01 and 0.02)."
        } else {
            ""
        }
    );
    report.push_str(&body);
    let comparison = dir.join("comparison.md");
    write_text(&comparison, &report)?;
    progress.note(&format!("done; see {}", comparison.display()));
    println!(
        "{}",
        summary(&plan, &dir, &sweeps, &variants, progress.seconds())
    );
    Ok(())
}

/// The case sweeps in the paper's order (Figs 6a, 6b, 11).
fn in_paper_order<'a>(
    sweeps: &'a BTreeMap<&'static str, IntervalsFile>,
) -> impl Iterator<Item = (&'static str, &'a IntervalsFile)> {
    ["fig6a", "fig6b", "fig11"]
        .into_iter()
        .filter_map(|fig| sweeps.get(fig).map(|file| (fig, file)))
}

/// The closing summary on stdout: what was written, and the fidelity figures of comparison.md.
fn summary(
    plan: &Plan,
    dir: &Path,
    sweeps: &BTreeMap<&'static str, IntervalsFile>,
    variants: &[(Variant, IntervalsFile)],
    seconds: f64,
) -> String {
    let mut text = String::new();
    let _ = writeln!(
        text,
        "gearsim reproduce: {} run in {seconds:.0} s; case sweeps over Omega_I = {}{}",
        plan.name,
        plan.cases.text(),
        if plan.name == "quick" {
            " (boundaries to ±0.025; --full for the fidelity study)"
        } else {
            ""
        }
    );
    let _ = writeln!(
        text,
        "  wrote {}: comparison.md{}",
        dir.display(),
        if sweeps.is_empty() {
            ""
        } else {
            ", fig3_fig4/, fig6a/, fig6b/, fig7/, fig10/, fig11/, fig12/ (PNG + CSV)"
        }
    );
    if !variants.is_empty() {
        let _ = writeln!(
            text,
            "  and variants/<name>/ for {} model variants",
            variants.len()
        );
    }
    let error = |e: Option<f64>| e.map_or("n/a".to_string(), |e| format!("{e:.3}"));
    for (fig, file) in in_paper_order(sweeps) {
        let c = &file.comparison_with_model_md;
        let boundaries: Vec<String> = c
            .boundaries
            .iter()
            .map(|b| {
                b.simulated.map_or_else(
                    || format!("{:.2} –", b.reference),
                    |s| format!("{:.2} {:+.3}", b.reference, s - b.reference),
                )
            })
            .collect();
        let _ = writeln!(
            text,
            "  {fig} (case {}): mean boundary error {} (with one-sided {}); paper boundary and ours − paper: {}",
            reference_name(file.case),
            error(c.mean_abs_error),
            error(c.mean_abs_error_with_one_sided),
            boundaries.join(", ")
        );
    }
    for (variant, file) in variants {
        let _ = writeln!(
            text,
            "  variant {}: mean boundary error {}",
            variant.name(),
            error(file.comparison_with_model_md.mean_abs_error)
        );
    }
    text.trim_end().to_string()
}

/// Figs 3, 4, 6a, 6b, 7, 10, 11, 12 into `dir`, and their sections of comparison.md into `report`; returns the
/// case sweeps.
fn paper_sections(
    args: &ReproduceArgs,
    plan: &Plan,
    dir: &Path,
    base: &GearTrainParams,
    progress: &Progress,
    report: &mut String,
) -> Result<BTreeMap<&'static str, IntervalsFile>, CliError> {
    let (omegas, omega_text) = omega_grid("--omega-step", plan.cases)?;

    // Figs 3 and 4: the stiffness figures (the `figures` subcommand); its bad input is ours (exit 2)
    progress.note("figs 3 and 4");
    let figures_args = crate::figures::FiguresArgs {
        out: prepare_dir(&dir.join("fig3_fig4"))?,
        flash: geartrain::params::ThermalMode::M1,
        cycles: 3,
        params: args.params.clone(),
        crack: CrackArgs::default(),
    };
    crate::figures::run(&figures_args)?;

    // Figs 6a, 6b, 11: the three sweeps
    let mut sweeps: BTreeMap<&'static str, IntervalsFile> = BTreeMap::new();
    for (case, fig) in [
        (CaseArg::A, "fig6a"),
        (CaseArg::B, "fig6b"),
        (CaseArg::C, "fig11"),
    ] {
        let sub = prepare_dir(&dir.join(fig))?;
        let params = load_case_params(args.params.as_deref(), case, &CrackArgs::default())?;
        let title = format!("{fig}: case {case}, u_I at tau = nT");
        let file = sweep_to_dir(
            &params,
            SweepSetting::ContinuationUp,
            &omegas,
            &omega_text,
            &SweepWindow::paper(args.periods, args.full_transient),
            case.reference(),
            &sub,
            &title,
            progress,
        )?;
        sweeps.insert(fig, file);
    }
    write_boundary_errors(
        dir,
        "Boundary errors against MODEL.md §7, this run's reading",
        in_paper_order(&sweeps)
            .map(|(fig, file)| {
                boundary_panel(
                    &format!("{fig}: case {}", reference_name(file.case)),
                    &[("this run".to_string(), &file.comparison_with_model_md)],
                )
            })
            .collect(),
    )?;
    let singles = single_points(args, dir, progress)?;
    // f_I ± f_d at the Fig. 12 point in the resolved companion window, case C and (for contrast) case B
    progress.note(&format!(
        "f_I ± f_d at Omega_I = {SIDEBAND_OMEGA}, {ALIGNED_REVOLUTIONS}-revolution window, cases B and C"
    ));
    let aligned_of = |case: CaseArg| {
        load_case_params(args.params.as_deref(), case, &CrackArgs::default())
            .and_then(|p| aligned_u_lines(&p, SIDEBAND_OMEGA, args.periods))
            .map_err(|e| e.to_string())
    };
    let (healthy, cracked) = rayon::join(|| aligned_of(CaseArg::B), || aligned_of(CaseArg::C));
    let sidebands = SidebandWindows { healthy, cracked };
    let spectra = experiment_spectra(base, dir, args.log_spectrum, progress)?;

    write_interval_tables(report, &sweeps);
    write_trends(report, &sweeps, plan.cases.step);
    write_observations(
        report,
        "Fig. 7 (case B)",
        paper_observations(ReferenceCase::B),
        &singles["fig7"],
        None,
    );
    write_observations(
        report,
        "Fig. 12 (case C)",
        paper_observations(ReferenceCase::C),
        &singles["fig12"],
        Some(&sidebands.cracked),
    );
    write_sidebands(report, &sidebands);
    write_experiment(report, &spectra);
    Ok(sweeps)
}

/// The results of the single points of Figs 7 and 12, by figure.
type SinglePoints = BTreeMap<&'static str, Vec<(f64, Result<SimulateSummary, String>)>>;

/// Figs 7 and 12: the single points of cases B and C at the paper's Ω_I, computed in parallel, written in order.
fn single_points(
    args: &ReproduceArgs,
    dir: &Path,
    progress: &Progress,
) -> Result<SinglePoints, CliError> {
    let mut singles = SinglePoints::new();
    for (case, fig, table) in [
        (CaseArg::B, "fig7", paper_observations(ReferenceCase::B)),
        (CaseArg::C, "fig12", paper_observations(ReferenceCase::C)),
    ] {
        let sub = prepare_dir(&dir.join(fig))?;
        let params = load_case_params(args.params.as_deref(), case, &CrackArgs::default())?;
        let point = GearPoint::new(&params)?;
        let scales = Scales::of(&point, params.gears.i1.teeth);
        progress.note(&format!(
            "{fig} (case {case}) at Omega_I = {}",
            table
                .iter()
                .map(|o| o.omega.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ));
        let window = RunWindow::paper(args.periods);
        let runs: Vec<Result<Simulation, CliError>> = table
            .par_iter()
            .map(|obs| simulate_point(&point, obs.omega, &window))
            .collect();
        let mut results = Vec::new();
        for (obs, run) in table.iter().zip(runs) {
            let figure = Figure {
                title: format!("{fig}: case {case}, {}", scales.omega_text(obs.omega)),
                scales,
                log_spectrum: args.log_spectrum,
            };
            let prefix = format!("omega_{}_", obs.omega);
            let summary = run.and_then(|sim| write_simulation(&sim, &sub, &prefix, &figure));
            results.push((obs.omega, summary.map_err(|e| e.to_string())));
        }
        singles.insert(fig, results);
    }
    Ok(singles)
}

/// Fig. 10: experiment-style spectra at motor 40 Hz, healthy and cracked, without and with flash temperature;
/// the four runs in parallel.
fn experiment_spectra(
    base: &GearTrainParams,
    dir: &Path,
    log_spectrum: bool,
    progress: &Progress,
) -> Result<BTreeMap<(bool, bool), ExperimentResult>, CliError> {
    let sub = prepare_dir(&dir.join("fig10"))?;
    progress.note("fig10: motor 40 Hz, no flash / flash, healthy / q = 1 mm");
    let cases = [(false, false), (false, true), (true, false), (true, true)];
    let runs: Vec<Result<Experiment, CliError>> = cases
        .par_iter()
        .map(|&(flash, cracked)| {
            let params = experiment_params(base, 40.0, if cracked { 1.0 } else { 0.0 }, flash)?;
            run_experiment(&params, &ExperimentWindow::paper())
        })
        .collect();
    let mut spectra = BTreeMap::new();
    for (&(flash, cracked), run) in cases.iter().zip(runs) {
        let prefix = format!(
            "{}_{}_",
            if flash { "flash" } else { "noflash" },
            if cracked { "crack1mm" } else { "healthy" }
        );
        let title = format!("fig10: {}", prefix.trim_end_matches('_'));
        let result = write_experiment_files(&run?, &sub, &prefix, &title, log_spectrum)?;
        spectra.insert((flash, cracked), result);
    }
    Ok(spectra)
}

fn family_name(f: RegimeFamily) -> String {
    f.to_string()
}

fn write_interval_tables(report: &mut String, sweeps: &BTreeMap<&'static str, IntervalsFile>) {
    for (fig, file) in in_paper_order(sweeps) {
        let _ = writeln!(
            report,
            "## {fig}: case {} — regime intervals in Omega_I\n",
            reference_name(file.case)
        );
        let _ = writeln!(
            report,
            "Two labellings of our points: the classifier's (Lyapunov exponent, locked test, geometry) and the look \
             of the Poincaré map alone (`analysis::section_shape`, MODEL.md §13: dots, curves, or scattered, which \
             counts as the paper's chaos even where the exponent is below 0.01).\n"
        );
        let _ = writeln!(
            report,
            "| MODEL.md §7 (paper) | ours (classifier) | ours (map shape) |\n|---|---|---|"
        );
        let reference = reference_intervals(file.case);
        let n = reference
            .len()
            .max(file.intervals.len())
            .max(file.shape_intervals.len());
        let cell = |iv: Option<&RegimeInterval>| {
            iv.map_or(String::new(), |iv| {
                format!(
                    "{} [{:.3}, {:.3}]",
                    family_name(iv.regime),
                    iv.start,
                    iv.end
                )
            })
        };
        for i in 0..n {
            let _ = writeln!(
                report,
                "| {} | {} | {} |",
                cell(reference.get(i)),
                cell(file.intervals.get(i)),
                cell(file.shape_intervals.get(i))
            );
        }
        let c = &file.comparison_with_model_md;
        let _ = writeln!(
            report,
            "\nBoundaries (reference intervals merged by regime family, aligned in order):\n"
        );
        let _ = writeln!(
            report,
            "| boundary | paper | ours (classifier) | difference | ours (map shape) | difference |\n\
             |---|---|---|---|---|---|"
        );
        let s = &file.shape_comparison_with_model_md;
        for (b, shape) in c.boundaries.iter().zip(&s.boundaries) {
            let _ = writeln!(
                report,
                "| {} → {} | {:.2} | {} | {} |",
                b.from,
                b.to,
                b.reference,
                boundary_cells(b),
                boundary_cells(shape)
            );
        }
        let _ = writeln!(
            report,
            "\nMean absolute boundary error: **{}** over the boundaries with both neighbours aligned, {} including \
             the one-sided ones; reference intervals without a counterpart: {}; extra intervals of ours: {}; sweep \
             wall time {:.1} s for {} points.\n",
            c.mean_abs_error
                .map_or("n/a (nothing aligned)".into(), |e| format!("{e:.3}")),
            c.mean_abs_error_with_one_sided
                .map_or("n/a".into(), |e| format!("{e:.3}")),
            c.unmatched_reference,
            c.unmatched_simulated,
            file.wall_seconds,
            file.points
        );
        let _ = writeln!(
            report,
            "Map-shape labelling: mean absolute boundary error **{}**, {} including the one-sided ones; reference \
             intervals without a counterpart: {}; extra intervals: {}; scattered (chaotic) inside the paper's \
             first chaos window: {}.\n",
            s.mean_abs_error
                .map_or("n/a (nothing aligned)".into(), |e| format!("{e:.3}")),
            s.mean_abs_error_with_one_sided
                .map_or("n/a".into(), |e| format!("{e:.3}")),
            s.unmatched_reference,
            s.unmatched_simulated,
            if overlaps_first_chaos(&file.shape_intervals, &reference) {
                "yes"
            } else {
                "no"
            }
        );
    }
}

/// The cells `ours | difference` of one aligned boundary.
fn boundary_cells(b: &BoundaryMatch) -> String {
    match b.simulated {
        Some(s) => format!(
            "{s:.3}{} | {:+.3}",
            if b.one_sided { " (one-sided)" } else { "" },
            s - b.reference
        ),
        None => "not found | –".into(),
    }
}

/// Whether a chaotic interval of `intervals` overlaps the first chaotic interval of `reference` (MODEL.md §7:
/// 0.56–0.70 in case A).
fn overlaps_first_chaos(intervals: &[RegimeInterval], reference: &[RegimeInterval]) -> bool {
    let Some(window) = reference
        .iter()
        .find(|iv| iv.regime == RegimeFamily::Chaotic)
    else {
        return false;
    };
    intervals.iter().any(|iv| {
        iv.regime == RegimeFamily::Chaotic && iv.end > window.start && iv.start < window.end
    })
}

/// Total length of our intervals of `family` inside [lo, hi].
fn length_within(file: &IntervalsFile, family: RegimeFamily, lo: f64, hi: f64) -> f64 {
    file.intervals
        .iter()
        .filter(|iv| iv.regime == family)
        .map(|iv| (iv.end.min(hi) - iv.start.max(lo)).max(0.0))
        .sum()
}

fn write_trends(report: &mut String, sweeps: &BTreeMap<&str, IntervalsFile>, step: f64) {
    let (Some(a), Some(b), Some(c)) = (
        sweeps.get("fig6a"),
        sweeps.get("fig6b"),
        sweeps.get("fig11"),
    ) else {
        return;
    };
    let _ = writeln!(report, "## Trends of MODEL.md §7\n");
    let _ = writeln!(
        report,
        "Measured as total lengths of our intervals inside a window around the paper's interval: low-frequency QP in \
         [0.5, 1.2], 2T-QP in [0.8, 1.3], high-frequency chaos in [1.0, 2.0]; 2T onset = start of the first 2T-QP \
         interval above 0.5.{}\n",
        if step > 0.02 {
            format!(
                " The paper's trends are changes of 0.01–0.07 in Omega_I, below the resolution of this run's step \
                 {step}: read them from `gearsim reproduce --full` (step 0.01)."
            )
        } else {
            String::new()
        }
    );
    let qp = |f| length_within(f, RegimeFamily::QuasiPeriodic, 0.5, 1.2);
    let two = |f| length_within(f, RegimeFamily::TwoTQuasiPeriodic, 0.8, 1.3);
    let chaos = |f| length_within(f, RegimeFamily::Chaotic, 1.0, 2.0);
    let onset = |f: &IntervalsFile| {
        f.intervals
            .iter()
            .find(|iv| iv.regime == RegimeFamily::TwoTQuasiPeriodic && iv.start > 0.5)
            .map(|iv| iv.start)
    };
    let _ = writeln!(
        report,
        "| statement (paper) | ours | holds |\n|---|---|---|"
    );
    let row = |report: &mut String, text: &str, ours: String, holds: bool| {
        let _ = writeln!(
            report,
            "| {text} | {ours} | {} |",
            if holds { "yes" } else { "no" }
        );
    };
    row(
        report,
        "A→B: low-frequency QP grows (0.22 → 0.29)",
        format!("{:.2} → {:.2}", qp(a), qp(b)),
        qp(b) > qp(a),
    );
    row(
        report,
        "A→B: 2T-QP shrinks (0.22 → 0.17)",
        format!("{:.2} → {:.2}", two(a), two(b)),
        two(b) < two(a),
    );
    row(
        report,
        "A→B: high-frequency chaos shortens (0.63 → 0.58)",
        format!("{:.2} → {:.2}", chaos(a), chaos(b)),
        chaos(b) < chaos(a),
    );
    let (ob, oc) = (onset(b), onset(c));
    row(
        report,
        "B→C: 2T-QP starts earlier (0.99 → 0.97)",
        format!("{} → {}", onset_text(ob), onset_text(oc)),
        matches!((ob, oc), (Some(x), Some(y)) if y < x),
    );
    row(
        report,
        "B→C: 2T-QP grows (0.17 → 0.19)",
        format!("{:.2} → {:.2}", two(b), two(c)),
        two(c) > two(b),
    );
    row(
        report,
        "B→C: high-frequency chaos grows (0.58 → 0.60)",
        format!("{:.2} → {:.2}", chaos(b), chaos(c)),
        chaos(c) > chaos(b),
    );
    let _ = writeln!(report);
}

/// The lines of u_I at Ω_I = `omega` in the resolved companion window: `transient` mesh periods from the static
/// start, then [`ALIGNED_REVOLUTIONS`] whole I1 revolutions sampled [`ALIGNED_SAMPLES_PER_MESH`] times per mesh
/// period. Why not the paper's 400-period window: there f_I ± f_d (bins 400 ± 13.8) fall between bins and the
/// healthy train's 11 f_sp = 0.9625 f_I lies 1.2 bins from f_I − f_d, inside its ±1-bin search; here f_I ± f_d and
/// every harmonic of f_sp sit on bins, 11 f_sp seven bins from f_I − f_d, and the lines are read on their own bin
/// (tests/crack_sidebands.rs).
fn aligned_u_lines(
    params: &ValidParams,
    omega: f64,
    transient: u64,
) -> Result<Vec<IdentifiedLine>, CliError> {
    let point = GearPoint::new(params)?;
    let periods = ALIGNED_REVOLUTIONS * params.gears.i1.teeth as u64;
    let mut settings = GearPoint::paper_settings(omega);
    settings.transient_periods = transient;
    settings.kept_periods = periods;
    settings.lyapunov = LyapunovMode::Off;
    let dt = settings.period / ALIGNED_SAMPLES_PER_MESH as f64;
    settings.uniform_dt = Some(dt);
    let run = point.run_from_static(omega, &settings)?;
    if let Some(d) = &run.divergence {
        return Err(CliError::Model(format!(
            "the {ALIGNED_REVOLUTIONS}-revolution window at Omega_I = {omega} diverged at tau = {:.6} ({})",
            d.t, d.reason
        )));
    }
    let n = (periods * ALIGNED_SAMPLES_PER_MESH) as usize;
    let u: Vec<f64> = run.samples.iter().take(n).map(|(_, y)| y[0]).collect();
    if u.len() < n {
        return Err(CliError::Model(format!(
            "the {ALIGNED_REVOLUTIONS}-revolution window at Omega_I = {omega} has {} of {n} samples",
            u.len()
        )));
    }
    let spectrum = amplitude_spectrum(&u, dt, Window::Hann)
        .map_err(|e| CliError::Model(format!("aligned spectrum: {e}")))?;
    Ok(identify_lines(
        &spectrum,
        omega / TAU,
        &GEAR_TRAIN_LINES,
        &LineCriteria::on_bin(),
    ))
}

/// "present"/"absent" with the evidence cells `peak/floor | of largest`.
fn verdict_cells(present: bool, peak_to_floor: f64, relative: f64) -> String {
    format!(
        "{} | {peak_to_floor:.1} | {relative:.1e}",
        if present { "present" } else { "absent" }
    )
}

fn find_line<'a>(lines: &'a [IdentifiedLine], label: &str) -> Option<&'a IdentifiedLine> {
    lines.iter().find(|l| l.label == label)
}

fn write_observations(
    report: &mut String,
    title: &str,
    table: &[PaperObservation],
    results: &[(f64, Result<SimulateSummary, String>)],
    sidebands: Option<&Result<Vec<IdentifiedLine>, String>>,
) {
    let _ = writeln!(
        report,
        "## {title}: state and spectrum at the paper's Omega_I\n"
    );
    let _ = writeln!(
        report,
        "Spectrum of u_I over the kept window. A line is present when it is a local peak at least {:.0}× its local \
         floor (the median of ±20 bins, its own ±2 leakage bins left out), however small against the largest line; \
         `of largest` is its amplitude over the largest bin. \"Only\" in the paper is read as \"no other line \
         visible at ≥ {:.0} % of the largest\" (its normalised linear plots).{}\n",
        LineCriteria::default().min_prominence,
        VISIBLE_FRACTION * 100.0,
        if sidebands.is_some() {
            format!(
                " f_I ± f_d come from the {ALIGNED_REVOLUTIONS}-revolution companion window (next section)."
            )
        } else {
            String::new()
        }
    );
    let _ = writeln!(
        report,
        "| Omega_I | paper state | our state | line | ours | peak/floor | of largest |\n|---|---|---|---|---|---|---|"
    );
    for (obs, (_, result)) in table.iter().zip(results) {
        match result {
            Err(e) => {
                let _ = writeln!(
                    report,
                    "| {} | {} | run failed: {e} | | | | |",
                    obs.omega, obs.regime
                );
            }
            Ok(s) => {
                let ours =
                    Regime::parse(&s.regime).map_or(s.regime.clone(), |r| r.family().to_string());
                let mut rows: Vec<(String, String)> = Vec::new();
                for l in obs.lines {
                    let companion = sidebands.filter(|_| {
                        SIDEBAND_LABELS.contains(l) && (obs.omega - SIDEBAND_OMEGA).abs() < 1e-12
                    });
                    let cells = match companion {
                        Some(Ok(lines)) => find_line(lines, l).map(|x| {
                            (
                                format!("{l} ({ALIGNED_REVOLUTIONS}-revolution window)"),
                                verdict_cells(x.present, x.prominence, x.relative_amplitude),
                            )
                        }),
                        Some(Err(e)) => Some((l.to_string(), format!("not measured: {e} | | "))),
                        None => s.lines.iter().find(|x| x.label == *l).map(|x| {
                            (
                                l.to_string(),
                                verdict_cells(x.present, x.peak_to_floor, x.relative_amplitude),
                            )
                        }),
                    };
                    rows.push(cells.unwrap_or((l.to_string(), "not in the spectrum | | ".into())));
                }
                if obs.only {
                    for x in s.lines.iter().filter(|x| {
                        x.present
                            && x.relative_amplitude >= VISIBLE_FRACTION
                            && !obs.lines.contains(&x.label.as_str())
                    }) {
                        rows.push((
                            format!("{} (paper: only {})", x.label, obs.lines.join(", ")),
                            format!(
                                "visible | {:.1} | {:.1e}",
                                x.peak_to_floor, x.relative_amplitude
                            ),
                        ));
                    }
                }
                for (i, (label, cells)) in rows.iter().enumerate() {
                    let (o, p, r) = if i == 0 {
                        (obs.omega.to_string(), obs.regime.to_string(), ours.clone())
                    } else {
                        (String::new(), String::new(), String::new())
                    };
                    let _ = writeln!(report, "| {o} | {p} | {r} | {label} | {cells} |");
                }
            }
        }
    }
    let _ = writeln!(report);
}

/// f_I ± f_d at the Fig. 12 point in the companion window: case C beside case B (MODEL.md §7 pass criterion
/// "f_I ± f_d present only in crack cases").
fn write_sidebands(report: &mut String, windows: &SidebandWindows) {
    let _ = writeln!(
        report,
        "## Fault sidebands at Omega_I = {SIDEBAND_OMEGA} ({ALIGNED_REVOLUTIONS} whole I1 revolutions, \
         {ALIGNED_SAMPLES_PER_MESH} samples per mesh period: f_I ± f_d on bins, resolution f_d/{ALIGNED_REVOLUTIONS})\n"
    );
    let _ = writeln!(
        report,
        "| case | line | ours | peak/floor | of largest |\n|---|---|---|---|---|"
    );
    for (case, lines) in [("B", &windows.healthy), ("C", &windows.cracked)] {
        for label in SIDEBAND_LABELS {
            let cells = match lines {
                Ok(lines) => find_line(lines, label)
                    .map_or("not in the spectrum | | ".into(), |x| {
                        verdict_cells(x.present, x.prominence, x.relative_amplitude)
                    }),
                Err(e) => format!("not measured: {e} | | "),
            };
            let _ = writeln!(report, "| {case} | {label} | {cells} |");
        }
    }
    let present = |lines: &Result<Vec<IdentifiedLine>, String>| -> Option<Vec<bool>> {
        let lines = lines.as_ref().ok()?;
        SIDEBAND_LABELS
            .iter()
            .map(|l| find_line(lines, l).map(|x| x.present))
            .collect()
    };
    let holds = present(&windows.cracked)
        .zip(present(&windows.healthy))
        .map(|(c, b)| c.iter().all(|p| *p) && b.iter().all(|p| !p));
    let _ = writeln!(
        report,
        "\nf_I ± f_d present in case C and absent in case B: {}\n",
        match holds {
            Some(true) => "yes",
            Some(false) => "no",
            None => "not measured",
        }
    );
}

fn write_experiment(report: &mut String, spectra: &BTreeMap<(bool, bool), ExperimentResult>) {
    let _ = writeln!(
        report,
        "## Fig. 10: spectra of the stage-I acceleration at motor 40 Hz\n"
    );
    let _ = writeln!(
        report,
        "Two runs of the same operating point. `paper`: ẍ_I sampled at 3000 Hz, 2048 points (§4.2.1), bins 1.465 Hz: f_d = \
         40 Hz is resolved (27 bins) but no line sits on a bin, and without an anti-alias filter the once-per-revolution \
         jump of ẍ_I (the cracked tooth leaves the mesh at its deepest stiffness loss) folds onto every multiple of \
         f_d, so its f_d and f_I ± f_d read several times too high. `aligned`: {ALIGNED_REVOLUTIONS} whole I1 \
         revolutions (2 s), {ALIGNED_SAMPLES_PER_MESH} samples per mesh period, bins f_d/{ALIGNED_REVOLUTIONS} = \
         0.5 Hz with every checked line on a bin, the acceleration spectrum as (2πf)² × the spectrum of the \
         deflection x_I (alias-free); the checks below use it. Cells: raw amplitude [m/s²], \
         (peak/floor), * = present.\n"
    );
    let labels = ["f_I", "f_II", "2f_II", "f_I-f_d", "f_I+f_d", "f_d"];
    let _ = writeln!(
        report,
        "| flash | crack | window | {} |\n|---|---|---|{}",
        labels.join(" | "),
        "---|".repeat(labels.len())
    );
    for ((flash, cracked), result) in spectra {
        for (window, lines) in [("paper", &result.lines), ("aligned", &result.aligned_lines)] {
            let cells: Vec<String> = labels
                .iter()
                .map(|l| {
                    find_line(lines, l).map_or("–".into(), |x| {
                        format!(
                            "{:.3e} ({:.1}){}",
                            x.amplitude,
                            x.prominence,
                            if x.present { " *" } else { "" }
                        )
                    })
                })
                .collect();
            let _ = writeln!(
                report,
                "| {} | {} | {window} | {} |",
                if *flash { "on" } else { "off" },
                if *cracked { "q = 1 mm" } else { "healthy" },
                cells.join(" | ")
            );
        }
    }
    let _ = writeln!(
        report,
        "\n| observation (paper) | holds | evidence |\n|---|---|---|"
    );
    let check = |report: &mut String, text: &str, holds: Option<bool>, evidence: String| {
        let verdict = match holds {
            Some(true) => "yes",
            Some(false) => "no",
            None => "not measured",
        };
        let _ = writeln!(report, "| {text} | {verdict} | {evidence} |");
    };
    let paper_line = |flash: bool, cracked: bool, label: &str| {
        find_line(&spectra.get(&(flash, cracked))?.lines, label)
    };
    let aligned_line = |flash: bool, cracked: bool, label: &str| {
        find_line(&spectra.get(&(flash, cracked))?.aligned_lines, label)
    };
    // the alias-free aligned amplitudes decide; the paper window's are shown beside them (a line at its floor there,
    // like 2f_II, has no meaningful amplitude)
    let raised = |flash: bool, label: &str| -> (Option<bool>, String) {
        let aligned = aligned_line(flash, false, label).zip(aligned_line(flash, true, label));
        let paper = paper_line(flash, false, label).zip(paper_line(flash, true, label));
        match (
            aligned.map(|(h, c)| (h.amplitude, c.amplitude)),
            paper.map(|(h, c)| (h.amplitude, c.amplitude)),
        ) {
            (Some((h, c)), Some((ph, pc))) => (
                Some(c > h),
                format!(
                    "aligned {h:.4e} → {c:.4e} m/s² ({:+.2} %); paper window {ph:.3e} → {pc:.3e}",
                    100.0 * (c / h - 1.0)
                ),
            ),
            _ => (None, String::new()),
        }
    };
    // all `labels` present (or, with `want` false, all absent) in the aligned window of (flash, cracked)
    let all = |cases: &[(bool, bool)], labels: &[&str], want: bool| -> (Option<bool>, String) {
        let mut holds = Some(true);
        let mut evidence = Vec::new();
        for &(flash, cracked) in cases {
            for l in labels {
                match aligned_line(flash, cracked, l) {
                    Some(x) => {
                        holds = holds.map(|h| h && x.present == want);
                        evidence.push(format!(
                            "{} {} {l}: aligned peak/floor {:.1}, {:.1e} of largest",
                            if flash { "flash" } else { "no flash" },
                            if cracked { "q = 1 mm" } else { "healthy" },
                            x.prominence,
                            x.relative_amplitude
                        ));
                    }
                    None => holds = None,
                }
            }
        }
        (holds, evidence.join("; "))
    };
    let (h, e) = raised(false, "f_I");
    check(report, "no flash: the crack raises f_I", h, e);
    let (h, e) = all(&[(false, true)], &SIDEBAND_LABELS, true);
    check(report, "no flash: f_I ± f_d appear with the crack", h, e);
    for label in ["f_I", "f_II", "2f_II"] {
        let (h, e) = raised(true, label);
        check(report, &format!("flash: the crack raises {label}"), h, e);
    }
    let (h, e) = all(&[(true, true)], &SIDEBAND_LABELS, true);
    check(report, "flash: f_I ± f_d appear with the crack", h, e);
    let (h, e) = all(&[(false, false), (true, false)], &SIDEBAND_LABELS, false);
    check(report, "healthy (either flash setting): no f_I ± f_d", h, e);
    let (h, e) = all(&[(false, true), (true, true)], &["f_d"], false);
    check(report, "f_d itself does not appear (torsional model)", h, e);
    let _ = writeln!(report);
}

/// A 2T onset for the trend table: Ω_I to two decimals, or "none".
fn onset_text(onset: Option<f64>) -> String {
    onset.map_or_else(|| "none".to_string(), |o| format!("{o:.2}"))
}
