//! `gearsim te-phase-study`: the readings of the transmission-error phase (`options.te_phase`, MODEL.md A14)
//! swept on case A over the grid of `gearsim bifurcation`, the best of them run unchanged on the held-out cases B
//! and C beside the default, and the tables of MODEL.md §13 ("The phase of the transmission error") written to
//! DIR/te_phase.md and stdout.

use crate::bifurcation::{IntervalsFile, SweepWindow, sweep_omegas};
use crate::boundary_chart::{boundary_panel, write_boundary_errors};
use crate::case_arg::load_params;
use crate::cli_error::{CliError, invalid};
use crate::files::{prepare_dir, write_text};
use crate::progress_lines::Progress;
use crate::variants::{jump_position, sweep_to_dir};
use clap::Args;
use geartrain::analysis::cases::case_params;
use geartrain::analysis::classify::RegimeFamily;
use geartrain::analysis::intervals::{IntervalComparison, ReferenceCase};
use geartrain::analysis::sweep_setting::SweepSetting;
use geartrain::dynamics::model::te_phase_radians;
use geartrain::params::{GearTrainParams, TePhase};
use geartrain::tables::build_tables;
use geartrain::valid::ValidParams;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The Ω_I window of the paper's first chaos interval (MODEL.md §7: 0.56–0.70 in case A) [-].
const CHAOS_WINDOW: (f64, f64) = (0.56, 0.70);

#[derive(Args, Debug)]
pub struct TePhaseStudyArgs {
    /// Output folder: DIR/<case>/<reading>/ with the files of `gearsim bifurcation`, and DIR/te_phase.md.
    #[arg(long)]
    pub out: PathBuf,
    /// Omega_I range START:STOP:STEP of every sweep (the default of `gearsim bifurcation`).
    #[arg(long, default_value = "0.01:2.5:0.01")]
    pub omega: String,
    /// Given phases psi = 2 pi k / N on every mesh, k = 1 … N−1, beside pair_entry (psi = 0), shared and
    /// loaded_ste; 0 runs the named readings only.
    #[arg(long, default_value_t = 8)]
    pub radians_count: usize,
    /// How many readings, best on case A first, are also swept on the held-out cases B and C (pair_entry, the
    /// default, and shared always are).
    #[arg(long, default_value_t = 2)]
    pub held_out: usize,
    /// Parameter file (TOML or JSON) the readings and cases are applied to.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Mesh periods discarded and kept per point (MODEL.md §5: 400 each).
    #[arg(long, default_value_t = 400)]
    pub periods: u64,
}

/// One reading of the transmission-error phase, the same on every mesh.
#[derive(Debug, Clone)]
struct Reading {
    name: String,
    te_phase: TePhase,
}

impl Reading {
    fn named(name: &str, te_phase: TePhase) -> Self {
        Self {
            name: name.to_string(),
            te_phase,
        }
    }

    /// `base` as `case` with this reading on every mesh.
    fn params(&self, base: &GearTrainParams, case: ReferenceCase) -> GearTrainParams {
        let mut p = case_params(base, case);
        p.options.te_phase = [self.te_phase; 4];
        p
    }
}

/// pair_entry, shared, loaded_ste, then ψ = 2π k / `count`, k = 1 … count − 1.
fn readings(count: usize) -> Vec<Reading> {
    let mut all = vec![
        Reading::named("pair_entry", TePhase::PairEntry),
        Reading::named("shared", TePhase::Shared),
        Reading::named("loaded_ste", TePhase::LoadedSte),
    ];
    for k in 1..count {
        let psi = std::f64::consts::TAU * k as f64 / count as f64;
        all.push(Reading::named(
            &format!("radians {psi:.4}"),
            TePhase::Radians(psi),
        ));
    }
    all
}

/// What one sweep says about the paper's regime map.
struct Outcome {
    file: IntervalsFile,
    /// ψ_j of the four meshes [rad].
    psi: [f64; 4],
}

impl Outcome {
    fn mean_error(&self) -> Option<f64> {
        self.file.comparison_with_model_md.mean_abs_error
    }

    /// The aligned simulated 2T-QP → QP boundary (the paper's 1.88 in case A), `1s` when one-sided.
    fn doubling_exit(&self) -> String {
        self.file
            .comparison_with_model_md
            .boundaries
            .iter()
            .find(|b| {
                b.from == RegimeFamily::TwoTQuasiPeriodic && b.to == RegimeFamily::QuasiPeriodic
            })
            .and_then(|b| {
                b.simulated
                    .map(|s| format!("{s:.3}{}", if b.one_sided { " 1s" } else { "" }))
            })
            .unwrap_or_else(|| "–".into())
    }

    /// The chaotic intervals that overlap [`CHAOS_WINDOW`], or "no".
    fn early_chaos(&self) -> String {
        let (lo, hi) = CHAOS_WINDOW;
        let found: Vec<String> = self
            .file
            .intervals
            .iter()
            .filter(|iv| iv.regime == RegimeFamily::Chaotic && iv.start < hi && iv.end > lo)
            .map(|iv| format!("{:.3}–{:.3}", iv.start, iv.end))
            .collect();
        if found.is_empty() {
            "no".into()
        } else {
            found.join(", ")
        }
    }
}

fn cell(e: Option<f64>) -> String {
    e.map_or("n/a".into(), |e| format!("{e:.3}"))
}

/// Sweeps `reading` on `case` into DIR/<case>/<n>_<reading>/.
fn sweep(
    reading: &Reading,
    index: usize,
    case: ReferenceCase,
    base: &GearTrainParams,
    omegas: &[f64],
    args: &TePhaseStudyArgs,
    progress: &Progress,
) -> Result<Outcome, CliError> {
    let params = ValidParams::new(reading.params(base, case))?;
    let psi = te_phase_radians(&params.options.te_phase, &*build_tables(&params)?);
    let folder = format!("{index:02}_{}", reading.name.replace(' ', "_"));
    let dir = prepare_dir(&args.out.join(format!("{case:?}")).join(folder))?;
    let title = format!(
        "case {case:?}, te_phase {} (psi_I = {:.3} rad), u_I at tau = nT",
        reading.name, psi[0]
    );
    let file = sweep_to_dir(
        &params,
        SweepSetting::ContinuationUp,
        omegas,
        &args.omega,
        &SweepWindow::paper(args.periods, false),
        case,
        &dir,
        &title,
        progress,
    )?;
    Ok(Outcome { file, psi })
}

pub fn run(args: &TePhaseStudyArgs) -> Result<(), CliError> {
    let omegas = sweep_omegas(&args.omega)?;
    if args.radians_count > 64 {
        return Err(invalid("--radians-count", args.radians_count, "0 ..= 64"));
    }
    if args.periods < 8 {
        return Err(invalid("--periods", args.periods, ">= 8 mesh periods"));
    }
    prepare_dir(&args.out)?;
    let base = load_params(args.params.as_deref())?;
    let progress = Progress::named("te-phase-study");
    let all = readings(args.radians_count);
    let mut case_a = Vec::with_capacity(all.len());
    for (i, reading) in all.iter().enumerate() {
        case_a.push(sweep(
            reading,
            i,
            ReferenceCase::A,
            &base,
            &omegas,
            args,
            &progress,
        )?);
    }
    // Best on case A first; a sweep without aligned boundaries ranks last.
    let mut ranked: Vec<usize> = (0..all.len()).collect();
    ranked.sort_by(|&a, &b| {
        let key = |i: usize| case_a[i].mean_error().unwrap_or(f64::INFINITY);
        key(a).total_cmp(&key(b))
    });
    // pair_entry and shared (readings 0 and 1), then the best others
    let mut chosen: Vec<usize> = vec![0, 1];
    chosen.extend(
        ranked
            .iter()
            .copied()
            .filter(|&i| i > 1)
            .take(args.held_out),
    );
    let mut held_out = Vec::with_capacity(chosen.len());
    for &i in &chosen {
        let b = sweep(
            &all[i],
            i,
            ReferenceCase::B,
            &base,
            &omegas,
            args,
            &progress,
        )?;
        let c = sweep(
            &all[i],
            i,
            ReferenceCase::C,
            &base,
            &omegas,
            args,
            &progress,
        )?;
        held_out.push((i, b, c));
    }
    let panel = |case: ReferenceCase, outcomes: Vec<&Outcome>| {
        let readings: Vec<(String, &IntervalComparison)> = held_out
            .iter()
            .zip(outcomes)
            .map(|(h, o)| (all[h.0].name.clone(), &o.file.comparison_with_model_md))
            .collect();
        boundary_panel(&format!("case {case:?}"), &readings)
    };
    write_boundary_errors(
        &args.out,
        "Boundary errors against MODEL.md §7 of the held-out readings",
        vec![
            panel(
                ReferenceCase::A,
                held_out.iter().map(|h| &case_a[h.0]).collect(),
            ),
            panel(ReferenceCase::B, held_out.iter().map(|h| &h.1).collect()),
            panel(ReferenceCase::C, held_out.iter().map(|h| &h.2).collect()),
        ],
    )?;
    let report = report(args, &all, &case_a, &held_out);
    let path = args.out.join("te_phase.md");
    write_text(&path, &report)?;
    print!("{report}");
    progress.note(&format!("wrote {}", path.display()));
    Ok(())
}

/// The two tables: every reading on case A, then the held-out cases for the default and the best.
fn report(
    args: &TePhaseStudyArgs,
    all: &[Reading],
    case_a: &[Outcome],
    held_out: &[(usize, Outcome, Outcome)],
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Case A, Omega_I = {}, sweep up, {} periods discarded and kept (`gearsim te-phase-study --omega {} \
         --radians-count {} --held-out {}`). psi_j [rad] of I, II, s–p, r–p; mean error over the boundaries with \
         both neighbours aligned (MODEL.md §7); 2T→QP the aligned boundary of the paper's 1.88; chaos the chaotic \
         intervals inside {:.2}–{:.2}.\n",
        args.omega,
        args.periods,
        args.omega,
        args.radians_count,
        args.held_out,
        CHAOS_WINDOW.0,
        CHAOS_WINDOW.1
    );
    let _ = writeln!(
        s,
        "| reading | psi_I, psi_II, psi_sp, psi_rp | mean error | with one-sided | jump | 2T→QP | chaos in {:.2}–{:.2} | intervals |\n\
         |---|---|---|---|---|---|---|---|",
        CHAOS_WINDOW.0, CHAOS_WINDOW.1
    );
    for (reading, o) in all.iter().zip(case_a) {
        let c = &o.file.comparison_with_model_md;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            reading.name,
            o.psi
                .iter()
                .map(|p| format!("{p:.3}"))
                .collect::<Vec<_>>()
                .join(", "),
            cell(c.mean_abs_error),
            cell(c.mean_abs_error_with_one_sided),
            jump_position(&o.file).map_or("none".into(), |j| format!("{j:.3}")),
            o.doubling_exit(),
            o.early_chaos(),
            o.file.intervals.len()
        );
    }
    let _ = writeln!(
        s,
        "\nHeld out: the default, shared and the best {} others of case A, unchanged on cases B and C.\n",
        args.held_out
    );
    let _ = writeln!(
        s,
        "| reading | A mean error | B mean error | C mean error | B jump | C jump | B 2T→QP | C 2T→QP | B chaos | C chaos |\n\
         |---|---|---|---|---|---|---|---|---|---|"
    );
    for (i, b, c) in held_out {
        let jump =
            |o: &Outcome| jump_position(&o.file).map_or("none".into(), |j| format!("{j:.3}"));
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            all[*i].name,
            cell(case_a[*i].mean_error()),
            cell(b.mean_error()),
            cell(c.mean_error()),
            jump(b),
            jump(c),
            b.doubling_exit(),
            c.doubling_exit(),
            b.early_chaos(),
            c.early_chaos()
        );
    }
    s
}
