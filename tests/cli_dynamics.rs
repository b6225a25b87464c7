//! The analysis subcommands of `gearsim`: bad input exits with code 2 and a message naming the argument, a
//! small simulate run writes its files, a short sweep writes points/regimes/intervals. Runs are kept short
//! (few Ω points, short windows).

use std::path::PathBuf;
use std::process::{Command, Output};

fn gearsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gearsim"))
        .args(args)
        .output()
        .expect("gearsim runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("geartrain-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn negative_omega_is_rejected_with_exit_code_2() {
    let out = scratch("neg");
    let o = gearsim(&[
        "simulate",
        "--omega",
        "-0.5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--omega") && stderr(&o).contains("-0.5"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn omega_range_with_nonpositive_step_is_rejected() {
    let out = scratch("step");
    for range in ["0.1:1.0:0", "0.1:1.0:-0.1"] {
        let o = gearsim(&[
            "bifurcation",
            "--case",
            "a",
            "--omega",
            range,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{range}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("step must be finite and > 0"),
            "{}",
            stderr(&o)
        );
    }
}

#[test]
fn non_finite_parameter_is_rejected() {
    let dir = scratch("nan");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.toml");
    std::fs::write(&file, "[operating]\ninput_torque = nan\n").unwrap();
    let o = gearsim(&[
        "simulate",
        "--omega",
        "1.0",
        "--params",
        file.to_str().unwrap(),
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("bad.toml"), "{}", stderr(&o));
    // a non-finite value on the command line is named with its value
    let o = gearsim(&[
        "experiment",
        "--motor-hz",
        "nan",
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--motor-hz") && stderr(&o).contains("NaN"),
        "{}",
        stderr(&o)
    );
    let o = gearsim(&[
        "simulate",
        "--omega",
        "inf",
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("--omega") && stderr(&o).contains("inf"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn unwritable_output_folder_is_rejected() {
    let dir = scratch("unwritable");
    std::fs::create_dir_all(&dir).unwrap();
    // a folder below a regular file cannot be created
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let target = file.join("sub");
    let o = gearsim(&[
        "simulate",
        "--omega",
        "1.0",
        "--out",
        target.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--out"), "{}", stderr(&o));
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
    assert_eq!(regimes.lines().next(), Some("omega,regime,lyapunov"));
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

#[test]
fn diverging_run_reports_tau_and_keeps_its_samples() {
    // a bound below the static deflection u_I ≈ β + F/k ≈ 1.2 stops the run in the first transient step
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
        "1.0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let message = stderr(&o);
    assert!(message.contains("diverged at tau ="), "{message}");
    assert!(out.join("timeseries.csv").is_file() && out.join("summary.json").is_file());
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["regime"], "diverged");
    assert!(summary["diverged_at"].as_f64().is_some());
}
