//! `gearsim reproduce`: every figure of the paper the model can make — Figs 3 and 4 (stiffness), 6a, 6b and 11
//! (bifurcation diagrams of cases A, B, C), 7 and 12 (time history, phase portrait, Poincaré map, spectrum at
//! the paper's Ω values), 10 (experiment-style spectra) — as PNG + CSV, and DIR/comparison.md: our regime
//! intervals beside MODEL.md §7 with the boundary differences, and the §7 observations checked one by one.

use crate::analysis_files::{prepare_dir, write_text};
use crate::bifurcation::{IntervalsFile, SweepWindow, bifurcation_to_dir};
use crate::case_arg::{CaseArg, load_case_params};
use crate::cli_error::{CliError, invalid};
use crate::experiment::{
    ExperimentResult, ExperimentWindow, FlashArg, experiment_params, experiment_to_dir,
};
use crate::simulate::{RunWindow, SimulateSummary, simulate_to_dir};
use clap::Args;
use geartrain::analysis::classify::{Regime, RegimeFamily};
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::intervals::{RegimeInterval, reference_intervals};
use geartrain::analysis::sweep::{Direction, ParameterRange, SweepParams};
use geartrain::params::GearTrainParams;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
pub struct ReproduceArgs {
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Omega_I step of the three bifurcation sweeps over 0.01 … 2.5.
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub omega_step: f64,
    /// Mesh periods discarded and kept per point (MODEL.md §5: 400 each).
    #[arg(long, default_value_t = 400)]
    pub periods: u64,
    /// Parameter file (TOML or JSON) the cases are applied to.
    #[arg(long)]
    pub params: Option<PathBuf>,
}

/// A row of the MODEL.md §7 tables for Figs 7 and 12: Ω, the paper's state, the lines it shows, and whether the
/// paper says "only" these lines.
struct Observation {
    omega: f64,
    regime: RegimeFamily,
    lines: &'static [&'static str],
    only: bool,
}

const FIG7: [Observation; 7] = [
    Observation {
        omega: 0.62,
        regime: RegimeFamily::Chaotic,
        lines: &["f_I", "f_II", "f_I-f_II"],
        only: false,
    },
    Observation {
        omega: 0.8,
        regime: RegimeFamily::QuasiPeriodic,
        lines: &["f_I", "f_I-f_II"],
        only: false,
    },
    Observation {
        omega: 1.08,
        regime: RegimeFamily::TwoTQuasiPeriodic,
        lines: &["f_I", "f_I/2"],
        only: false,
    },
    Observation {
        omega: 1.13,
        regime: RegimeFamily::TwoTQuasiPeriodic,
        lines: &["f_I/2"],
        only: false,
    },
    Observation {
        omega: 1.5,
        regime: RegimeFamily::Chaotic,
        lines: &["f_I"],
        only: false,
    },
    Observation {
        omega: 1.78,
        regime: RegimeFamily::TwoTQuasiPeriodic,
        lines: &["f_I", "f_I/2"],
        only: false,
    },
    Observation {
        omega: 2.1,
        regime: RegimeFamily::QuasiPeriodic,
        lines: &["f_I"],
        only: true,
    },
];

const FIG12: [Observation; 6] = [
    Observation {
        omega: 0.6,
        regime: RegimeFamily::Chaotic,
        lines: &["f_I", "f_II", "f_I-f_II", "f_I-f_d", "f_I+f_d"],
        only: false,
    },
    Observation {
        omega: 0.9,
        regime: RegimeFamily::QuasiPeriodic,
        lines: &["f_I"],
        only: false,
    },
    Observation {
        omega: 1.0,
        regime: RegimeFamily::TwoTQuasiPeriodic,
        lines: &["f_I", "f_I/2"],
        only: false,
    },
    Observation {
        omega: 1.7,
        regime: RegimeFamily::Chaotic,
        lines: &["f_I"],
        only: false,
    },
    Observation {
        omega: 1.85,
        regime: RegimeFamily::TwoTQuasiPeriodic,
        lines: &["f_I", "f_I/2"],
        only: false,
    },
    Observation {
        omega: 2.0,
        regime: RegimeFamily::QuasiPeriodic,
        lines: &["f_I"],
        only: true,
    },
];

pub fn run(args: &ReproduceArgs) -> Result<(), CliError> {
    if !(args.omega_step.is_finite() && args.omega_step > 0.0 && args.omega_step <= 0.5) {
        return Err(invalid("--omega-step", args.omega_step, "0 < step <= 0.5"));
    }
    if args.periods < 8 {
        return Err(invalid("--periods", args.periods, ">= 8 mesh periods"));
    }
    let dir = prepare_dir(&args.out)?;
    let started = Instant::now();
    let base = match &args.params {
        Some(path) => GearTrainParams::load(path)?,
        None => GearTrainParams::default(),
    };
    let mut report = String::new();
    let omega_text = format!("0.01:2.5:{}", args.omega_step);
    let omegas = ParameterRange::parse("--omega-step", &omega_text)
        .and_then(|r| r.values("--omega-step"))
        .map_err(|e| invalid("--omega-step", args.omega_step, &e.to_string()))?;

    // Figs 3 and 4: the stiffness figures (the `figures` subcommand)
    eprintln!("gearsim reproduce: figs 3 and 4");
    let figures_args = crate::figures::FiguresArgs {
        out: prepare_dir(&dir.join("fig3_fig4"))?,
        flash: crate::stiffness::FlashArg::M1,
        cycles: 3,
        params: args.params.clone(),
    };
    crate::figures::run(&figures_args)
        .map_err(|e| CliError::Model(format!("figures 3 and 4: {e}")))?;

    // Figs 6a, 6b, 11: the three sweeps
    let mut sweeps: BTreeMap<&str, IntervalsFile> = BTreeMap::new();
    for (case, fig) in [
        (CaseArg::A, "fig6a"),
        (CaseArg::B, "fig6b"),
        (CaseArg::C, "fig11"),
    ] {
        let sub = prepare_dir(&dir.join(fig))?;
        let params = load_case_params(args.params.as_deref(), case)?;
        let point = GearPoint::new(&params)?;
        let sweep = SweepParams {
            direction: Direction::Up,
            progress: true,
            ..SweepParams::default()
        };
        eprintln!(
            "gearsim reproduce: {fig} (case {case:?}), {} points",
            omegas.len()
        );
        let title = format!("{fig}: case {case:?}, u_I at tau = nT");
        let file = bifurcation_to_dir(
            &point,
            &omegas,
            &sweep,
            &SweepWindow::paper(args.periods),
            case.reference(),
            &omega_text,
            &sub,
            &title,
        )?;
        sweeps.insert(fig, file);
    }

    // Figs 7 and 12: single points of cases B and C
    let mut singles: BTreeMap<&str, Vec<(f64, Result<SimulateSummary, String>)>> = BTreeMap::new();
    for (case, fig, table) in [
        (CaseArg::B, "fig7", &FIG7[..]),
        (CaseArg::C, "fig12", &FIG12[..]),
    ] {
        let sub = prepare_dir(&dir.join(fig))?;
        let params = load_case_params(args.params.as_deref(), case)?;
        let point = GearPoint::new(&params)?;
        let mut results = Vec::new();
        for obs in table {
            eprintln!(
                "gearsim reproduce: {fig} (case {case:?}) at Omega_I = {}",
                obs.omega
            );
            let prefix = format!("omega_{}_", obs.omega);
            let title = format!("{fig}: case {case:?}, Omega_I = {}", obs.omega);
            let summary = simulate_to_dir(
                &point,
                obs.omega,
                &RunWindow::paper(args.periods),
                &sub,
                &prefix,
                &title,
            );
            results.push((obs.omega, summary.map_err(|e| e.to_string())));
        }
        singles.insert(fig, results);
    }

    // Fig. 10: experiment-style spectra, healthy and cracked, without and with flash temperature
    let sub = prepare_dir(&dir.join("fig10"))?;
    let mut spectra: BTreeMap<(bool, bool), ExperimentResult> = BTreeMap::new();
    for flash in [false, true] {
        for cracked in [false, true] {
            let f = if flash { FlashArg::On } else { FlashArg::Off };
            let params = experiment_params(&base, 40.0, if cracked { 1.0 } else { 0.0 }, f)?;
            let prefix = format!(
                "{}_{}_",
                if flash { "flash" } else { "noflash" },
                if cracked { "crack1mm" } else { "healthy" }
            );
            eprintln!("gearsim reproduce: fig10 {prefix}");
            let title = format!("fig10: {}", prefix.trim_end_matches('_'));
            let result =
                experiment_to_dir(&params, &ExperimentWindow::paper(), &sub, &prefix, &title)?;
            spectra.insert((flash, cracked), result);
        }
    }

    let _ = writeln!(report, "# Comparison with MODEL.md §7\n");
    let _ = writeln!(
        report,
        "Generated by `gearsim reproduce --out {} --omega-step {} --periods {}` in {:.0} s. Regimes are computed by the \
         classifier (excitation-locked test, Poincaré geometry, Lyapunov exponent from a twin trajectory), not by eye; \
         sweeps go up in Omega_I with warm-start continuation in {} parallel segments.\n",
        args.out.display(),
        args.omega_step,
        args.periods,
        started.elapsed().as_secs_f64(),
        rayon::current_num_threads()
    );
    write_interval_tables(&mut report, &sweeps);
    write_trends(&mut report, &sweeps);
    write_observations(&mut report, "Fig. 7 (case B)", &FIG7, &singles["fig7"]);
    write_observations(&mut report, "Fig. 12 (case C)", &FIG12, &singles["fig12"]);
    write_experiment(&mut report, &spectra);
    write_text(&dir.join("comparison.md"), &report)?;
    eprintln!(
        "gearsim reproduce: done in {:.0} s; see {}",
        started.elapsed().as_secs_f64(),
        dir.join("comparison.md").display()
    );
    Ok(())
}

fn family_name(f: RegimeFamily) -> String {
    f.to_string()
}

fn write_interval_tables(report: &mut String, sweeps: &BTreeMap<&str, IntervalsFile>) {
    for (fig, file) in sweeps {
        let _ = writeln!(
            report,
            "## {fig}: case {:?} — regime intervals in Omega_I\n",
            file.case
        );
        let _ = writeln!(report, "| MODEL.md §7 (paper) | ours |\n|---|---|");
        let reference = reference_intervals(file.case);
        let n = reference.len().max(file.intervals.len());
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
                "| {} | {} |",
                cell(reference.get(i)),
                cell(file.intervals.get(i))
            );
        }
        let c = &file.comparison_with_model_md;
        let _ = writeln!(
            report,
            "\nBoundaries (reference intervals merged by regime family, aligned in order):\n"
        );
        let _ = writeln!(
            report,
            "| boundary | paper | ours | difference |\n|---|---|---|---|"
        );
        for b in &c.boundaries {
            let (ours, diff) = match b.simulated {
                Some(s) => (
                    format!("{s:.3}{}", if b.one_sided { " (one-sided)" } else { "" }),
                    format!("{:+.3}", s - b.reference),
                ),
                None => ("not found".into(), "–".into()),
            };
            let _ = writeln!(
                report,
                "| {} → {} | {:.2} | {ours} | {diff} |",
                b.from, b.to, b.reference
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
    }
}

/// Total length of our intervals of `family` inside [lo, hi].
fn length_within(file: &IntervalsFile, family: RegimeFamily, lo: f64, hi: f64) -> f64 {
    file.intervals
        .iter()
        .filter(|iv| iv.regime == family)
        .map(|iv| (iv.end.min(hi) - iv.start.max(lo)).max(0.0))
        .sum()
}

fn write_trends(report: &mut String, sweeps: &BTreeMap<&str, IntervalsFile>) {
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
         interval above 0.5.\n"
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
        format!("{:?} → {:?}", ob, oc),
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

fn write_observations(
    report: &mut String,
    title: &str,
    table: &[Observation],
    results: &[(f64, Result<SimulateSummary, String>)],
) {
    let _ = writeln!(
        report,
        "## {title}: state and spectrum at the paper's Omega_I\n"
    );
    let _ = writeln!(
        report,
        "| Omega_I | paper state | our state | line | present |\n|---|---|---|---|---|"
    );
    for (obs, (_, result)) in table.iter().zip(results) {
        match result {
            Err(e) => {
                let _ = writeln!(
                    report,
                    "| {} | {} | run failed: {e} | | |",
                    obs.omega, obs.regime
                );
            }
            Ok(s) => {
                let ours =
                    Regime::parse(&s.regime).map_or(s.regime.clone(), |r| r.family().to_string());
                let mut first = true;
                let mut checks: Vec<(String, bool)> = obs
                    .lines
                    .iter()
                    .map(|l| {
                        (
                            l.to_string(),
                            s.lines.iter().any(|x| x.label == *l && x.present),
                        )
                    })
                    .collect();
                if obs.only {
                    for l in s
                        .lines
                        .iter()
                        .filter(|x| x.present && !obs.lines.contains(&x.label.as_str()))
                    {
                        checks.push((
                            format!("{} (paper: only {})", l.label, obs.lines.join(", ")),
                            false,
                        ));
                    }
                }
                for (label, present) in checks {
                    let (o, p, r) = if first {
                        (obs.omega.to_string(), obs.regime.to_string(), ours.clone())
                    } else {
                        (String::new(), String::new(), String::new())
                    };
                    first = false;
                    let _ = writeln!(
                        report,
                        "| {o} | {p} | {r} | {label} | {} |",
                        if present { "present" } else { "absent" }
                    );
                }
            }
        }
    }
    let _ = writeln!(report);
}

fn write_experiment(report: &mut String, spectra: &BTreeMap<(bool, bool), ExperimentResult>) {
    let _ = writeln!(
        report,
        "## Fig. 10: spectra of the stage-I acceleration at motor 40 Hz (3000 Hz, 2048 points)\n"
    );
    let _ = writeln!(
        report,
        "Raw amplitudes [m/s²] at each line (* = passes the presence test):\n"
    );
    let labels = ["f_I", "f_II", "2f_II", "f_I-f_d", "f_I+f_d", "f_d"];
    let _ = writeln!(
        report,
        "| flash | crack | {} |\n|---|---|{}",
        labels.join(" | "),
        "---|".repeat(labels.len())
    );
    let amplitude = |r: &ExperimentResult, label: &str| {
        r.lines
            .iter()
            .find(|l| l.label == label)
            .map(|l| (l.amplitude, l.present))
    };
    for ((flash, cracked), result) in spectra {
        let cells: Vec<String> = labels
            .iter()
            .map(|l| {
                amplitude(result, l).map_or("–".into(), |(a, p)| {
                    format!("{a:.3e}{}", if p { " *" } else { "" })
                })
            })
            .collect();
        let _ = writeln!(
            report,
            "| {} | {} | {} |",
            if *flash { "on" } else { "off" },
            if *cracked { "q = 1 mm" } else { "healthy" },
            cells.join(" | ")
        );
    }
    let _ = writeln!(report, "\n| observation (paper) | holds |\n|---|---|");
    let check = |report: &mut String, text: &str, holds: Option<bool>| {
        let verdict = match holds {
            Some(true) => "yes",
            Some(false) => "no",
            None => "not measured",
        };
        let _ = writeln!(report, "| {text} | {verdict} |");
    };
    let raised = |flash: bool, label: &str| -> Option<bool> {
        let healthy = amplitude(spectra.get(&(flash, false))?, label)?.0;
        let cracked = amplitude(spectra.get(&(flash, true))?, label)?.0;
        Some(cracked > healthy)
    };
    let present = |flash: bool, cracked: bool, label: &str| -> Option<bool> {
        Some(amplitude(spectra.get(&(flash, cracked))?, label)?.1)
    };
    check(
        report,
        "no flash: the crack raises f_I",
        raised(false, "f_I"),
    );
    check(
        report,
        "no flash: f_I ± f_d appear with the crack",
        present(false, true, "f_I-f_d")
            .zip(present(false, true, "f_I+f_d"))
            .map(|(a, b)| a && b),
    );
    check(report, "flash: the crack raises f_I", raised(true, "f_I"));
    check(report, "flash: the crack raises f_II", raised(true, "f_II"));
    check(
        report,
        "flash: the crack raises 2f_II",
        raised(true, "2f_II"),
    );
    check(
        report,
        "flash: f_I ± f_d appear with the crack",
        present(true, true, "f_I-f_d")
            .zip(present(true, true, "f_I+f_d"))
            .map(|(a, b)| a && b),
    );
    check(
        report,
        "healthy (either flash setting): no f_I ± f_d",
        [
            (false, "f_I-f_d"),
            (false, "f_I+f_d"),
            (true, "f_I-f_d"),
            (true, "f_I+f_d"),
        ]
        .iter()
        .map(|(flash, label)| present(*flash, false, label))
        .collect::<Option<Vec<bool>>>()
        .map(|v| v.iter().all(|p| !p)),
    );
    check(
        report,
        "f_d itself does not appear (torsional model)",
        present(false, true, "f_d")
            .zip(present(true, true, "f_d"))
            .map(|(a, b)| !a && !b),
    );
    let _ = writeln!(report);
}
