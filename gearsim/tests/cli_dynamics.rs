//! The analysis subcommands of `gearsim`: bad input exits with code 2 and a message naming the argument, its
//! value and the allowed range; a diverged run exits with code 2 after writing its samples so far; `--case`
//! takes A|B|C in either case; a small simulate run writes its files, a short sweep writes
//! points/regimes/intervals and records the transient each point discarded; a coarse `reproduce` writes the model variants table (numbers that agree with each
//! variant's intervals.json) and the variants' files. Runs are kept short (few Ω points, short windows).

use geartrain::analysis::cases::Variant;
use std::path::Path;
use std::process::Output;

mod common;
use common::{check_error_cell, decode_png, gearsim, json, markdown_cells, scratch};
use gearsim::plot::boundary_errors::READING_COLOURS;

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs `gearsim args`: exit code 2 and a message containing every one of `words` (no panic).
fn assert_bad_input(args: &[&str], words: &[&str]) {
    let o = gearsim(args);
    let message = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {message}");
    for w in words {
        assert!(message.contains(w), "{args:?}: `{message}` lacks `{w}`");
    }
    assert!(!message.contains("panicked"), "{message}");
}

#[test]
fn negative_omega_is_rejected_with_exit_code_2() {
    let out = scratch("neg");
    let out = out.to_str().unwrap();
    assert_bad_input(
        &["simulate", "--omega", "-0.5", "--out", out],
        &["--omega", "-0.5", "0 < Omega_I <= 100"],
    );
    // a sweep that starts at or below 0
    for range in ["-0.5:1.0:0.1", "0:1.0:0.1"] {
        assert_bad_input(
            &["bifurcation", &format!("--omega={range}"), "--out", out],
            &["--omega", range, "START > 0"],
        );
    }
    let file = format!("{out}/export.json");
    assert_bad_input(
        &["export", "--omega=-1", "--out", &file],
        &["--omega", "-1", "0 < Omega_I <= 100"],
    );
}

#[test]
fn omega_range_with_nonpositive_step_is_rejected() {
    let out = scratch("step");
    let out = out.to_str().unwrap();
    for range in ["0.1:1.0:0", "0.1:1.0:-0.1"] {
        assert_bad_input(
            &["bifurcation", "--case", "a", "--omega", range, "--out", out],
            &["--omega", range, "step must be finite and > 0"],
        );
    }
    assert_bad_input(
        &["reproduce", "--omega-step", "0", "--out", out],
        &["--omega-step", "0 < step <= 0.5"],
    );
}

#[test]
fn non_finite_parameter_is_rejected() {
    let dir = scratch("nan");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.toml");
    std::fs::write(&file, "[operating]\ninput_torque = nan\n").unwrap();
    let out = dir.join("out");
    let out = out.to_str().unwrap();
    // the TOML `nan` literal reaches the parameter check: key, value and allowed range are named
    assert_bad_input(
        &[
            "simulate",
            "--omega",
            "1.0",
            "--params",
            file.to_str().unwrap(),
            "--out",
            out,
        ],
        &["operating.input_torque", "NaN", "allowed range (0, 1e5)"],
    );
    // a non-finite value on the command line is named with its value and range
    assert_bad_input(
        &["experiment", "--motor-hz", "nan", "--out", out],
        &["--motor-hz", "NaN", "0 < motor frequency <= 1000 Hz"],
    );
    assert_bad_input(
        &["simulate", "--omega", "inf", "--out", out],
        &["--omega", "inf", "0 < Omega_I <= 100"],
    );
}

#[test]
fn unwritable_output_folder_is_rejected_by_every_analysis_subcommand() {
    let dir = scratch("unwritable");
    std::fs::create_dir_all(&dir).unwrap();
    // a folder below a regular file cannot be created
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let target = file.join("sub");
    let target = target.to_str().unwrap();
    let export_file = format!("{target}/export.json");
    let runs: [&[&str]; 6] = [
        &["simulate", "--omega", "1.0", "--out", target],
        &["bifurcation", "--omega", "1.4:1.6:0.1", "--out", target],
        &["experiment", "--out", target],
        &["modal", "--out", target],
        &["export", "--out", &export_file],
        &["reproduce", "--out", target],
    ];
    for args in runs {
        assert_bad_input(args, &["--out", target]);
    }
}

#[test]
fn case_is_accepted_in_upper_and_lower_case() {
    let out = scratch("case");
    // the same run spelled `C` and `c` gives the same result
    let mut summaries = Vec::new();
    for case in ["C", "c"] {
        let dir = out.join(case);
        let o = gearsim(&[
            "simulate",
            "--omega",
            "1.5",
            "--case",
            case,
            "--transient-periods",
            "5",
            "--periods",
            "8",
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{case}: {}", stderr(&o));
        summaries.push(std::fs::read_to_string(dir.join("summary.json")).unwrap());
    }
    assert_eq!(summaries[0], summaries[1]);
    for case in ["A", "b", "C"] {
        let o = one_point_sweep(case, &out.join(format!("sweep-{case}")), &[]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "bifurcation {case}: {}",
            stderr(&o)
        );
        let o = gearsim(&[
            "modal",
            "--case",
            case,
            "--out",
            out.join(format!("modal-{case}")).to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "modal {case}: {}", stderr(&o));
        let file = out.join(format!("export-{case}.json"));
        let o = gearsim(&["export", "--case", case, "--out", file.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(0), "export {case}: {}", stderr(&o));
        let doc: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        assert_eq!(doc["case"], case.to_uppercase());
    }
    // the help lists the cases as the docs spell them
    let o = gearsim(&["simulate", "-h"]);
    let help = String::from_utf8_lossy(&o.stdout);
    assert!(help.contains("[possible values: A, B, C]"), "{help}");
    assert_bad_input(
        &["simulate", "--omega", "1", "--case", "D", "--out", "x"],
        &["'D'", "possible values: A, B, C"],
    );
}

#[test]
fn small_simulate_run_writes_its_files() {
    let out = scratch("simulate");
    let o = gearsim(&[
        "simulate",
        "--omega",
        "1.5",
        "--case",
        "a",
        "--transient-periods",
        "20",
        "--periods",
        "40",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for f in [
        "timeseries.csv",
        "poincare.csv",
        "spectrum.csv",
        "summary.json",
        "fig7.png",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    // 40 section points after the header
    let poincare = std::fs::read_to_string(out.join("poincare.csv")).unwrap();
    assert_eq!(poincare.lines().count(), 41);
    assert!(poincare.lines().nth(1).unwrap().starts_with("21,"));
    // 40 periods × 32 samples + the start sample
    let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    assert_eq!(series.lines().count(), 1 + 40 * 32 + 1);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["omega"], 1.5);
    assert!(summary["regime"].is_string());
}

#[test]
fn short_sweep_writes_points_regimes_and_intervals() {
    let out = scratch("sweep");
    let o = gearsim(&[
        "bifurcation",
        "--case",
        "a",
        "--omega",
        "1.4:1.6:0.1",
        "--transient-periods",
        "20",
        "--periods",
        "20",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let points = std::fs::read_to_string(out.join("points.csv")).unwrap();
    assert_eq!(points.lines().next(), Some("omega,u"));
    assert_eq!(points.lines().count(), 1 + 3 * 20);
    let regimes = std::fs::read_to_string(out.join("regimes.csv")).unwrap();
    assert_eq!(regimes.lines().next(), Some("omega,regime,lyapunov,shape"));
    assert_eq!(regimes.lines().count(), 4);
    let intervals: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("intervals.json")).unwrap())
            .unwrap();
    assert!(
        intervals["intervals"]
            .as_array()
            .is_some_and(|a| !a.is_empty())
    );
    assert!(out.join("bifurcation.png").is_file());
}

/// (regime, transient periods) of every row of a sweep's diagnostics.csv.
fn regimes_and_transients(dir: &Path) -> Vec<(String, u64)> {
    let text = std::fs::read_to_string(dir.join("diagnostics.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name| header.iter().position(|h| *h == name).unwrap();
    let (regime, transient) = (column("regime"), column("transient_periods"));
    lines
        .map(|row| {
            let cols: Vec<&str> = row.split(',').collect();
            (cols[regime].to_string(), cols[transient].parse().unwrap())
        })
        .collect()
}

/// By default a sweep point after a locked one (here every point: case B at high Ω is quasi-periodic and
/// locked) keeps a short transient, recorded in diagnostics.csv; `--full-transient` discards the whole one; the
/// regimes agree. The paper's 400 + 400 periods: the locked test needs the 400 T after which the excitation
/// repeats.
#[test]
fn sweeps_keep_a_short_transient_after_locked_points_unless_told_not_to() {
    let out = scratch("short-transient");
    let sweep = |dir: &Path, extra: &[&str]| {
        let mut args = vec![
            "bifurcation",
            "--case",
            "B",
            "--omega",
            "2.3:2.5:0.1",
            "--out",
            dir.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let o = gearsim(&args);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        regimes_and_transients(dir)
    };
    let short = sweep(&out.join("default"), &[]);
    let full = sweep(&out.join("full"), &["--full-transient"]);
    assert_eq!(short.len(), 3);
    assert!(full.iter().all(|(_, t)| *t == 400), "{full:?}");
    assert!(short.iter().all(|(_, t)| *t < 400), "{short:?}");
    let regimes = |rows: &[(String, u64)]| rows.iter().map(|r| r.0.clone()).collect::<Vec<_>>();
    assert_eq!(regimes(&short), regimes(&full));
}

/// The τ and the sample count a "diverged" message states.
fn diverged_at(message: &str) -> (f64, usize) {
    let tau = message
        .split("diverged at tau = ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("no tau in `{message}`"));
    let samples = message
        .split("; the ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no sample count in `{message}`"));
    (tau, samples)
}

/// The data rows of a CSV file whose first column is τ.
fn csv_taus(path: &std::path::Path) -> Vec<f64> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect()
}

/// A run that stopped early at `bound`: exit code 2, the τ and sample count stated, and exactly those
/// samples (all before τ) in `csv`. Returns τ.
fn assert_stopped_early(o: &Output, bound: &str, csv: &std::path::Path) -> f64 {
    assert_eq!(o.status.code(), Some(2), "{}", stderr(o));
    let message = stderr(o);
    assert!(
        message.contains(&format!("exceeded the divergence bound {bound}")),
        "{message}"
    );
    let (tau, samples) = diverged_at(&message);
    let taus = csv_taus(csv);
    assert!(samples >= 2 && taus.len() == samples, "{message}: {taus:?}");
    assert!(taus.iter().all(|t| *t <= tau), "{tau}: {taus:?}");
    tau
}

#[test]
fn diverging_run_reports_tau_and_keeps_its_samples() {
    // from the static deflection u_I ≈ 1.2 the response first passes |u_I| = 1.4 after a few samples
    let out = scratch("diverge");
    let o = gearsim(&[
        "simulate",
        "--omega",
        "1.0",
        "--case",
        "a",
        "--transient-periods",
        "0",
        "--periods",
        "20",
        "--divergence-bound",
        "1.4",
        "--out",
        out.to_str().unwrap(),
    ]);
    let tau = assert_stopped_early(&o, "1.4", &out.join("timeseries.csv"));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["regime"], "diverged");
    let summary_tau = summary["diverged_at"].as_f64().unwrap();
    assert!((summary_tau - tau).abs() < 1e-6, "{summary_tau} vs {tau}");
}

#[test]
fn diverging_experiment_reports_tau_and_keeps_its_samples() {
    let out = scratch("diverge-experiment");
    let o = gearsim(&[
        "experiment",
        "--transient-periods",
        "0",
        "--divergence-bound",
        "2.0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_stopped_early(&o, "2", &out.join("acceleration.csv"));
    // no spectrum of a run that stopped early
    assert!(!out.join("peaks.json").exists());
}

#[test]
fn diverged_sweep_points_are_results_counted_on_stderr() {
    // a bound below the static deflection u_I ≈ 1.2: every point stops in its first step
    let out = scratch("diverge-sweep");
    let o = gearsim(&[
        "bifurcation",
        "--case",
        "A",
        "--omega",
        "1.4:1.6:0.1",
        "--transient-periods",
        "5",
        "--periods",
        "8",
        "--divergence-bound",
        "1.0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("3 of 3 points diverged, see"),
        "{}",
        stderr(&o)
    );
    let diagnostics = std::fs::read_to_string(out.join("diagnostics.csv")).unwrap();
    let rows: Vec<&str> = diagnostics.lines().skip(1).collect();
    assert_eq!(rows.len(), 3);
    for row in rows {
        let cols: Vec<&str> = row.split(',').collect();
        assert_eq!(cols[1], "diverged", "{row}");
        assert!(cols[4].parse::<f64>().is_ok_and(|t| t > 0.0), "{row}");
    }
    // a healthy sweep says nothing about divergence
    let o = one_point_sweep("A", &out.join("healthy"), &[]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains("diverged"), "{}", stderr(&o));
    assert_bad_input(
        &[
            "bifurcation",
            "--divergence-bound",
            "0",
            "--out",
            out.to_str().unwrap(),
        ],
        &["--divergence-bound", "finite and > 0"],
    );
}

/// `gearsim bifurcation` over the one point Ω_I = 1.5 of `case` (5 + 8 periods) into `dir`, with `extra` flags.
fn one_point_sweep(case: &str, dir: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "bifurcation",
        "--case",
        case,
        "--omega",
        "1.5:1.5:0.1",
        "--transient-periods",
        "5",
        "--periods",
        "8",
        "--out",
        dir.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    gearsim(&args)
}

/// --rtol and --atol reach the integrator: the default is rtol 1e-4, atol 1e-6 (the same right-hand sides on the
/// same point, diagnostics.csv), tighter tolerances take more, and a value out of range is bad input naming the
/// flag.
#[test]
fn bifurcation_tolerances_reach_the_integrator() {
    let out = std::env::temp_dir().join(format!("gearsim-tolerances-{}", std::process::id()));
    let rhs_calls = |name: &str, extra: &[&str]| {
        let dir = out.join(name);
        let o = one_point_sweep("A", &dir, extra);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let diagnostics = std::fs::read_to_string(dir.join("diagnostics.csv")).unwrap();
        let header: Vec<&str> = diagnostics.lines().next().unwrap().split(',').collect();
        let column = header.iter().position(|c| *c == "rhs_calls").unwrap();
        let row: Vec<&str> = diagnostics.lines().nth(1).unwrap().split(',').collect();
        row[column].parse::<u64>().unwrap()
    };
    let default = rhs_calls("default", &[]);
    let stated = rhs_calls("stated", &["--rtol", "1e-4", "--atol", "1e-6"]);
    assert_eq!(
        stated, default,
        "rhs calls at rtol 1e-4, atol 1e-6 against the default"
    );
    let tight = rhs_calls("tight", &["--rtol", "1e-6", "--atol", "1e-9"]);
    assert!(
        tight > default,
        "rhs calls at rtol 1e-6, atol 1e-9: {tight}, default {default}"
    );
    for (flag, value, allowed) in [
        ("--rtol", "0", "0 < rtol < 1"),
        ("--atol", "-1", "0 < atol < inf"),
    ] {
        assert_bad_input(
            &["bifurcation", flag, value, "--out", out.to_str().unwrap()],
            &[flag, value, allowed],
        );
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn help_states_the_exit_code_policy() {
    let o = gearsim(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    let help = String::from_utf8_lossy(&o.stdout);
    for line in [
        "Exit codes:",
        "0  success",
        "2  bad input",
        "a run that stopped early because it diverged",
        "1  an internal or unexpected failure",
    ] {
        assert!(help.contains(line), "`{line}` missing from:\n{help}");
    }
}

/// The cells of the variants table row of `name` (the table under "## Model variants").
fn variant_row(report: &str, name: &str) -> Vec<String> {
    let section = report
        .split("## Model variants")
        .nth(1)
        .expect("comparison.md has a model variants section");
    let table = section
        .lines()
        .skip_while(|l| !l.starts_with("| variant | change |"))
        .take_while(|l| l.starts_with('|'));
    let row = table
        .into_iter()
        .find(|l| l.starts_with(&format!("| {name} |")))
        .unwrap_or_else(|| panic!("no variants table row for {name}:\n{section}"));
    markdown_cells(row)
}

#[test]
fn reproduce_writes_the_model_variants_table_and_files() {
    let out = scratch("coarse");
    let o = gearsim(&[
        "reproduce",
        "--omega-step",
        "0.5",
        "--variant-step",
        "0.5",
        "--periods",
        "8",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let report = std::fs::read_to_string(out.join("comparison.md")).expect("comparison.md");
    // the case sections are still there, before the variants
    for heading in ["## fig6a: case A", "## fig6b: case B", "## fig11: case C"] {
        assert!(report.contains(heading), "comparison.md lacks {heading}");
    }
    // both labellings beside the paper: the three-column interval table and the shape's error line, per case
    assert_eq!(
        report
            .matches("| MODEL.md §7 (paper) | ours (classifier) | ours (map shape) |")
            .count(),
        3
    );
    assert_eq!(
        report.matches("Map-shape labelling: mean absolute").count(),
        3
    );
    for fig in ["fig6a", "fig6b", "fig11"] {
        let file = json(&out.join(fig).join("intervals.json"));
        assert!(
            file["shape_intervals"]
                .as_array()
                .is_some_and(|a| !a.is_empty())
        );
        let png = decode_png(&out.join(fig).join("bifurcation_paper.png"));
        assert_eq!((png.width, png.height), (1400, 800), "{fig}");
        assert!(png.pale_fraction() > 0.3, "{fig}: {}", png.pale_fraction());
    }
    let chart = decode_png(&out.join("boundary_errors.png"));
    assert_eq!((chart.width, chart.height), (1400, 60 + 3 * 360));
    assert!(chart.count(&READING_COLOURS[0]) >= 3 * 200);
    assert!(chart.colours > 10, "{} colours", chart.colours);
    for variant in Variant::ALL {
        let name = variant.name();
        let dir = out.join("variants").join(name);
        for file in ["regimes.csv", "intervals.json", "points.csv"] {
            assert!(dir.join(file).is_file(), "{name}: no {file}");
        }
        // 0.01, 0.51, …, 2.01 and the regime of each
        let regimes = std::fs::read_to_string(dir.join("regimes.csv")).unwrap();
        assert_eq!(regimes.lines().count(), 1 + 5, "{name}:\n{regimes}");
        let file = json(&dir.join("intervals.json"));
        assert_eq!(file["case"], "B", "{name}");
        let direction = if variant == Variant::SweepDown {
            "down"
        } else {
            "up"
        };
        assert_eq!(file["direction"], direction, "{name}");
        assert_eq!(file["sweep"], variant.sweep_setting().name(), "{name}");
        let cells = variant_row(&report, name);
        // variant | change | mean error | with one-sided | intervals | jump | unmatched | wall time
        assert_eq!(cells.len(), 8, "{name}: {cells:?}");
        assert_eq!(cells[1], variant.description());
        let comparison = &file["comparison_with_model_md"];
        check_error_cell(&cells[2], &comparison["mean_abs_error"], name);
        check_error_cell(
            &cells[3],
            &comparison["mean_abs_error_with_one_sided"],
            name,
        );
        let intervals = file["intervals"].as_array().expect("intervals");
        assert_eq!(cells[4], intervals.len().to_string(), "{name}");
        // the jump is the end of a leading periodic interval, inside the swept range
        match intervals.first() {
            Some(first) if first["regime"] == "periodic" && intervals.len() > 1 => {
                let jump: f64 = cells[5].parse().expect("jump is a number");
                let end = first["end"].as_f64().unwrap();
                assert!(
                    (jump - end).abs() <= 5e-4,
                    "{name}: jump {jump}, file {end}"
                );
                assert!(jump > 0.01 && jump < 2.01, "{name}: jump {jump}");
            }
            _ => assert_eq!(cells[5], "none", "{name}"),
        }
        let wall: f64 = cells[7].parse().expect("wall time is a number");
        assert!(wall >= 0.0 && wall.is_finite(), "{name}: wall time {wall}");
    }
}

#[test]
fn bad_variant_step_is_rejected_with_exit_code_2() {
    let out = scratch("variant-step");
    let out = out.to_str().unwrap();
    for (step, words) in [
        ("-0.1", &["--variant-step", "-0.1", "0 < step <= 0.5"][..]),
        ("nan", &["--variant-step", "NaN"]),
        ("0.7", &["--variant-step", "0.7"]),
    ] {
        assert_bad_input(&["reproduce", "--variant-step", step, "--out", out], words);
    }
    assert_bad_input(
        &[
            "reproduce",
            "--variant-step",
            "0",
            "--variants-only",
            "--out",
            out,
        ],
        &["--variant-step", "with --variants-only"],
    );
}

#[test]
fn bad_input_reaching_reproduce_through_its_figures_step_exits_2() {
    // with 28 pinion teeth the base set is valid, but Fig. 3's q = 1.5 mm crack passes the tooth centre line
    let dir = scratch("reproduce-figures");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("z28.toml");
    std::fs::write(&file, "[gears.i1]\nteeth = 28\n").unwrap();
    let out = dir.join("out");
    assert_bad_input(
        &[
            "reproduce",
            "--params",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        &["crack.length", "0.0015", "q_max"],
    );
}

#[test]
fn crack_options_reach_every_dynamics_subcommand() {
    let out = scratch("crack-options");
    let out = out.to_str().unwrap();
    // a crack past the centre line is rejected before any computation, naming the limit
    let runs: [&[&str]; 4] = [
        &["simulate", "--omega", "1.0"],
        &["bifurcation", "--omega", "1.4:1.6:0.1"],
        &["modal"],
        &["figures"],
    ];
    for run in runs {
        let args: Vec<&str> = run
            .iter()
            .copied()
            .chain(["--crack-q", "2.0", "--out", out])
            .collect();
        assert_bad_input(&args, &["crack.length", "q_max"]);
    }
    // an angle needs a length unless the case is cracked
    assert_bad_input(
        &["modal", "--case", "B", "--crack-nu", "60", "--out", out],
        &["--crack-nu", "60", "--crack-q"],
    );
    // the crack changes the model: the stage-I natural frequency drops (the mean mesh stiffness falls, §6)
    let stage_i_hz = |extra: &[&str]| -> f64 {
        let dir = format!("{out}/modal{}", extra.len());
        let args: Vec<&str> = ["modal", "--case", "A", "--out", &dir]
            .into_iter()
            .chain(extra.iter().copied())
            .collect();
        let o = gearsim(&args);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        let modes = std::fs::read_to_string(Path::new(&dir).join("modes.csv")).unwrap();
        let row: Vec<&str> = modes.lines().nth(1).unwrap().split(',').collect();
        row[2].parse().unwrap()
    };
    let healthy = stage_i_hz(&[]);
    let cracked = stage_i_hz(&["--crack-q", "1.5"]);
    let steeper = stage_i_hz(&["--crack-q", "1.5", "--crack-nu", "60"]);
    assert!(
        cracked < healthy,
        "healthy {healthy} Hz, cracked {cracked} Hz"
    );
    assert!(
        steeper != cracked,
        "the angle changes nothing: {steeper} Hz"
    );
}

#[test]
fn output_has_no_debug_text_and_sweeps_report_plain_progress() {
    let out = scratch("plain-output");
    let (sim, bif) = (out.join("sim"), out.join("bif"));
    let short = ["--transient-periods", "5", "--periods", "8"];
    let run = |args: &[&str], dir: &Path| {
        let all: Vec<&str> = args
            .iter()
            .chain(&short)
            .copied()
            .chain(["--out", dir.to_str().unwrap()])
            .collect();
        let o = gearsim(&all);
        assert_eq!(o.status.code(), Some(0), "{all:?}: {}", stderr(&o));
        stderr(&o)
    };
    let simulated = run(&["simulate", "--omega", "1.5", "--log-spectrum"], &sim);
    assert!(sim.join("fig7.png").is_file());
    let swept = run(
        &[
            "bifurcation",
            "--case",
            "C",
            "--crack-q",
            "0.5",
            "--omega",
            "1.4:1.6:0.1",
        ],
        &bif,
    );
    // stderr is a pipe here, not a terminal: the sweep prints plain progress lines
    assert!(swept.contains("3/3 points"), "{swept}");
    for text in [simulated, swept] {
        for debug in ["Some(", "None", "Ok(", "Err("] {
            assert!(!text.contains(debug), "debug text `{debug}` in: {text}");
        }
    }
}
