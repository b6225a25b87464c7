//! `gearsim bifurcation`: the Ω_I sweep of MODEL.md §5 step 4 with the regime of every point computed —
//! DIR/points.csv (`omega,u`: u_I at τ = nT, n = 401…800, streamed as points finish), DIR/regimes.csv
//! (`omega,regime,lyapunov,shape`: the classifier's regime and the look of the Poincaré map, MODEL.md §13),
//! DIR/diagnostics.csv (with the shape's spread, clusters and thickness), DIR/intervals.json (merged regime
//! intervals of both labellings and their comparison with MODEL.md §7) and DIR/bifurcation.png coloured by
//! regime.

use crate::case_arg::{CaseArg, CrackArgs, load_case_params};
use crate::cli_error::{CliError, check_divergence_bound, invalid};
use crate::files::{CsvFile, format_number, prepare_dir, write_json};
use crate::progress_bar::PointsBar;
use crate::units::Scales;
use clap::Args;
use gearsim::plot::bifurcation::{
    Band, BifurcationDiagram, draw_bifurcation, draw_bifurcation_over_bands,
};
use geartrain::analysis::classify::{Regime, RegimeFamily};
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::gear_sweep::{RegimeRow, sweep_gear_train};
use geartrain::analysis::intervals::{
    IntervalComparison, ReferenceCase, RegimeInterval, compare_intervals, merge_family_intervals,
    merge_intervals, reference_intervals,
};
use geartrain::analysis::operating_point::{POINT_ATOL, POINT_RTOL, TransientMode};
use geartrain::analysis::sweep::{Direction, ParameterRange, SweepParams};
use geartrain::analysis::sweep_setting::SweepSetting;
use geartrain::dynamics::model::DEFAULT_DIVERGENCE_BOUND;
use serde::Serialize;
use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args, Debug)]
pub struct BifurcationArgs {
    /// Paper case: A healthy, B flash, C flash + crack.
    #[arg(long, value_enum, ignore_case = true, default_value = "B")]
    pub case: CaseArg,
    /// Omega_I range START:STOP:STEP (inclusive), e.g. 0.01:2.5:0.01.
    #[arg(long, default_value = "0.01:2.5:0.01", allow_hyphen_values = true)]
    pub omega: String,
    /// Sweep setting: continuation_up (each point from the end of the one below), continuation_down (from the
    /// one above, visiting Omega_I downwards) or fixed_state (every point from its own static solution).
    #[arg(long, default_value = "continuation_up", value_parser = gearsim::switch_arg::sweep_setting())]
    pub sweep: SweepSetting,
    /// Parameter file (TOML or JSON); the case is applied on top of it.
    #[arg(long)]
    pub params: Option<PathBuf>,
    #[command(flatten)]
    pub crack: CrackArgs,
    /// Contiguous segments run in parallel (default: one per core). 1 = one unbroken continuation.
    #[arg(long)]
    pub segments: Option<usize>,
    /// Mesh periods discarded per point (MODEL.md §5: 400).
    #[arg(long, default_value_t = 400)]
    pub transient_periods: u64,
    /// Discard the whole transient at every point. By default a point that continues from an
    /// excitation-locked one first tries a short transient (the slowest linear mode decayed by 1e-5) and keeps
    /// it only if the kept window passes the classifier's locked test; diagnostics.csv records the periods.
    #[arg(long)]
    pub full_transient: bool,
    /// Mesh periods sectioned per point (MODEL.md §5: 400).
    #[arg(long, default_value_t = 400)]
    pub periods: u64,
    /// |u_I| beyond which a point counts as diverged (recorded in diagnostics.csv, the sweep goes on).
    #[arg(long, default_value_t = DEFAULT_DIVERGENCE_BOUND, allow_negative_numbers = true)]
    pub divergence_bound: f64,
    /// Relative tolerance of the integrator (MODEL.md §5: 1e-4). With the default cubic mesh tables, 1e-4 with
    /// --atol 1e-6 gives smaller Poincare-sample errors than the linear tables (`options.table_interpolation =
    /// "linear"` in --params) at 1e-6 / 1e-9, with fewer right-hand sides (MODEL.md §11).
    #[arg(long, default_value_t = POINT_RTOL, allow_negative_numbers = true)]
    pub rtol: f64,
    /// Absolute tolerance of the integrator (MODEL.md §5: 1e-6).
    #[arg(long, default_value_t = POINT_ATOL, allow_negative_numbers = true)]
    pub atol: f64,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
}

/// --rtol and --atol: the ranges `SolverParams::validate` allows, named as the command line spells them.
fn check_tolerances(rtol: f64, atol: f64) -> Result<(), CliError> {
    if !(rtol > 0.0 && rtol < 1.0) {
        return Err(invalid("--rtol", rtol, "0 < rtol < 1"));
    }
    if !(atol > 0.0 && atol.is_finite()) {
        return Err(invalid("--atol", atol, "0 < atol < inf"));
    }
    Ok(())
}

/// Transient, kept window and divergence bound of every point of a sweep.
#[derive(Debug, Clone, Copy)]
pub struct SweepWindow {
    pub transient_periods: u64,
    pub periods: u64,
    pub divergence_bound: f64,
    /// [`TransientMode::Auto`]: short-first after a locked point; [`TransientMode::Full`]: always
    /// `transient_periods`.
    pub transient: TransientMode,
    /// The integrator's relative and absolute tolerances.
    pub rtol: f64,
    pub atol: f64,
}

impl SweepWindow {
    /// MODEL.md §5: `periods` transient + `periods` kept (400 in the paper); bound [`DEFAULT_DIVERGENCE_BOUND`]; the transient short-first
    /// unless `full_transient`.
    pub fn paper(periods: u64, full_transient: bool) -> Self {
        Self {
            transient_periods: periods,
            periods,
            divergence_bound: DEFAULT_DIVERGENCE_BOUND,
            transient: transient_mode(full_transient),
            rtol: POINT_RTOL,
            atol: POINT_ATOL,
        }
    }
}

/// The transient of `--full-transient` (or not).
pub fn transient_mode(full_transient: bool) -> TransientMode {
    if full_transient {
        TransientMode::Full
    } else {
        TransientMode::Auto
    }
}

/// DIR/intervals.json.
#[derive(Debug, Clone, Serialize)]
pub struct IntervalsFile {
    pub case: ReferenceCase,
    /// The order the points were visited in (`up` also for `fixed_state`).
    pub direction: Direction,
    /// How each point started.
    pub sweep: SweepSetting,
    pub omega: String,
    pub points: usize,
    pub wall_seconds: f64,
    pub intervals: Vec<RegimeInterval>,
    /// Against MODEL.md §7 (merged by regime family, aligned in order).
    pub comparison_with_model_md: IntervalComparison,
    /// The intervals of the shape labelling (`analysis::section_shape`: scattered counts as chaotic; a point
    /// without a shape or with a compact one keeps the classifier's family).
    pub shape_intervals: Vec<RegimeInterval>,
    /// The shape labelling against MODEL.md §7.
    pub shape_comparison_with_model_md: IntervalComparison,
}

/// The Ω_I values of `--omega START:STOP:STEP` (inclusive), START > 0.
pub fn sweep_omegas(text: &str) -> Result<Vec<f64>, CliError> {
    let omegas = ParameterRange::parse("--omega", text)
        .and_then(|r| r.values("--omega"))
        .map_err(|e| invalid("--omega", text, &e.to_string()))?;
    if omegas[0] <= 0.0 {
        return Err(invalid(
            "--omega",
            text,
            "START > 0: Omega_I = 0 has no Poincare section",
        ));
    }
    Ok(omegas)
}

pub fn run(args: &BifurcationArgs) -> Result<(), CliError> {
    let omegas = sweep_omegas(&args.omega)?;
    if let Some(s) = args.segments {
        if s == 0 {
            return Err(invalid("--segments", s, ">= 1"));
        }
    }
    if args.periods < 8 {
        return Err(invalid("--periods", args.periods, ">= 8 mesh periods"));
    }
    check_divergence_bound(args.divergence_bound)?;
    check_tolerances(args.rtol, args.atol)?;
    let dir = prepare_dir(&args.out)?;
    let params = load_case_params(args.params.as_deref(), args.case, &args.crack)?;
    let point = GearPoint::new(&params)?;
    let scales = Scales::of(&point, params.gears.i1.teeth);
    let sweep = SweepParams {
        setting: args.sweep,
        segments: args.segments.unwrap_or_else(rayon::current_num_threads),
        progress: true,
        ..SweepParams::default()
    };
    let title = format!(
        "case {}{}: u_I at tau = nT, sweep {}",
        args.case,
        args.crack.describe(),
        args.sweep
    );
    let file = bifurcation_to_dir(
        &point,
        &omegas,
        &sweep,
        &SweepWindow {
            transient_periods: args.transient_periods,
            periods: args.periods,
            divergence_bound: args.divergence_bound,
            transient: transient_mode(args.full_transient),
            rtol: args.rtol,
            atol: args.atol,
        },
        args.case.reference(),
        &args.omega,
        &dir,
        &title,
        &scales,
    )?;
    eprintln!(
        "gearsim bifurcation: {} points in {:.1} s; {} intervals; mean boundary error vs MODEL.md §7: {}",
        file.points,
        file.wall_seconds,
        file.intervals.len(),
        file.comparison_with_model_md
            .mean_abs_error
            .map_or("n/a".to_string(), |e| format!("{e:.3}"))
    );
    Ok(())
}

/// Runs the sweep and writes every file of the subcommand into `dir`. Diverged points are results, not
/// failures: they are recorded in diagnostics.csv and counted on stderr.
#[allow(clippy::too_many_arguments)]
pub fn bifurcation_to_dir(
    point: &GearPoint,
    omegas: &[f64],
    sweep: &SweepParams,
    window: &SweepWindow,
    case: ReferenceCase,
    omega_text: &str,
    dir: &Path,
    title: &str,
    scales: &Scales,
) -> Result<IntervalsFile, CliError> {
    let started = Instant::now();
    let points_path = dir.join("points.csv");
    let mut points = CsvFile::create(&points_path, &["omega", "u"])?;
    let mut write_error = None;
    let bar = PointsBar::new(sweep.progress, omegas.len());
    let sweep = SweepParams {
        progress: bar.plain_lines(sweep.progress),
        ..sweep.clone()
    };
    let rows = sweep_gear_train(
        point,
        omegas,
        &sweep,
        |omega| {
            let mut s = GearPoint::paper_settings(omega);
            s.transient_periods = window.transient_periods;
            s.kept_periods = window.periods;
            s.divergence_bound = window.divergence_bound;
            s.transient = window.transient;
            s.solver.rtol = window.rtol;
            s.solver.atol = window.atol;
            s
        },
        |sample| {
            bar.point_done();
            for u in sample.u {
                if let Err(e) = points.row(&[sample.row.omega, *u]) {
                    write_error.get_or_insert(e);
                }
            }
        },
    );
    if let Some(e) = write_error {
        return Err(e);
    }
    points.finish()?;
    let wall_seconds = started.elapsed().as_secs_f64();
    write_regimes(dir, &rows)?;
    let diverged = rows.iter().filter(|r| r.diverged_at.is_some()).count();
    if diverged > 0 {
        eprintln!(
            "gearsim bifurcation: {diverged} of {} points diverged, see {}",
            rows.len(),
            dir.join("diagnostics.csv").display()
        );
    }
    let classified: Vec<(f64, Regime)> = rows.iter().map(|r| (r.omega, r.regime)).collect();
    let intervals = merge_intervals(&classified, 1);
    let shape_intervals = merge_family_intervals(&shape_families(&rows), 1);
    let reference = reference_intervals(case);
    let file = IntervalsFile {
        case,
        direction: sweep.setting.direction(),
        sweep: sweep.setting,
        omega: omega_text.to_string(),
        points: rows.len(),
        wall_seconds,
        comparison_with_model_md: compare_intervals(&intervals, &reference),
        intervals,
        shape_comparison_with_model_md: compare_intervals(&shape_intervals, &reference),
        shape_intervals,
    };
    write_json(&dir.join("intervals.json"), &file)?;
    draw_from_points(&points_path, &rows, title, scales, case, dir)?;
    Ok(file)
}

/// The regime family of each row under the shape labelling: the shape's family, the classifier's where the
/// point has no shape (diverged, no section points) or a compact one.
pub fn shape_families(rows: &[RegimeRow]) -> Vec<(f64, RegimeFamily)> {
    rows.iter()
        .map(|r| {
            let family = r
                .shape
                .and_then(|s| s.label.family())
                .unwrap_or(r.regime.family());
            (r.omega, family)
        })
        .collect()
}

fn write_regimes(dir: &Path, rows: &[RegimeRow]) -> Result<(), CliError> {
    let mut regimes = CsvFile::create(
        &dir.join("regimes.csv"),
        &["omega", "regime", "lyapunov", "shape"],
    )?;
    let mut diagnostics = CsvFile::create(
        &dir.join("diagnostics.csv"),
        &[
            "omega",
            "regime",
            "lyapunov",
            "locked_ratio",
            "diverged_at_tau",
            "rhs_calls",
            "method",
            "transient_periods",
            "diverged_reason",
            "shape",
            "shape_spread",
            "shape_clusters",
            "shape_thickness",
        ],
    )?;
    let opt = |v: Option<f64>| v.map_or(String::new(), format_number);
    for r in rows {
        let (omega, regime) = (format_number(r.omega), r.regime.to_string());
        let shape = r.shape.map_or(String::new(), |s| s.label.to_string());
        regimes.record([
            omega.clone(),
            regime.clone(),
            opt(r.lyapunov),
            shape.clone(),
        ])?;
        diagnostics.record([
            omega,
            regime,
            opt(r.lyapunov),
            opt(r.locked_ratio),
            opt(r.diverged_at),
            r.rhs_calls.to_string(),
            r.method.to_string(),
            r.transient_periods.to_string(),
            r.diverged_reason.clone().unwrap_or_default(),
            shape,
            opt(r.shape.map(|s| s.spread)),
            r.shape.map_or(String::new(), |s| s.clusters.to_string()),
            opt(r.shape.map(|s| s.thickness)),
        ])?;
    }
    regimes.finish()?;
    diagnostics.finish()?;
    Ok(())
}

/// The MODEL.md §7 intervals of `case` as bands of the diagram.
pub fn paper_bands(case: ReferenceCase) -> Vec<Band> {
    reference_intervals(case)
        .iter()
        .map(|iv| Band {
            start: iv.start,
            end: iv.end,
            regime: iv.regime,
        })
        .collect()
}

/// Reads points.csv back (so the sweep itself never held the samples) and draws the diagram: DIR/bifurcation.png,
/// and DIR/bifurcation_paper.png over the MODEL.md §7 intervals of `case` as pale bands.
fn draw_from_points(
    points_path: &Path,
    rows: &[RegimeRow],
    title: &str,
    scales: &Scales,
    case: ReferenceCase,
    dir: &Path,
) -> Result<(), CliError> {
    let file = std::fs::File::open(points_path).map_err(|e| CliError::Unwritable {
        what: "points file",
        path: points_path.to_path_buf(),
        message: e.to_string(),
    })?;
    let regime_of = |omega: f64| {
        let i = rows
            .partition_point(|r| r.omega < omega)
            .min(rows.len().saturating_sub(1));
        rows.get(i).map(|r| r.regime.family())
    };
    let mut pts = Vec::new();
    for line in std::io::BufReader::new(file)
        .lines()
        .skip(1)
        .map_while(Result::ok)
    {
        let mut it = line.split(',').map(|s| s.parse::<f64>());
        if let (Some(Ok(omega)), Some(Ok(u))) = (it.next(), it.next()) {
            if let Some(family) = regime_of(omega) {
                pts.push((omega, u, family));
            }
        }
    }
    if pts.is_empty() {
        return Ok(()); // every point diverged: regimes.csv says so, there is nothing to draw
    }
    let diagram = BifurcationDiagram {
        title: title.to_string(),
        x_label: scales.omega_axis(),
        y_label: scales.deflection_axis("u_I(nT)"),
        points: pts,
    };
    draw_bifurcation(&diagram, &dir.join("bifurcation.png"))?;
    let bands = paper_bands(case);
    let over_paper = BifurcationDiagram {
        title: format!("{title}; bands: paper, case {case:?} (MODEL.md §7)"),
        ..diagram
    };
    draw_bifurcation_over_bands(
        &over_paper,
        &bands,
        "paper:",
        &dir.join("bifurcation_paper.png"),
    )?;
    Ok(())
}
