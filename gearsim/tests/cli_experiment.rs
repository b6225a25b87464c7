//! `gearsim experiment` (the paper's §4.2.1 comparison, MODEL.md §7 Figs 9–10) at motor 40 Hz: lines.csv and
//! peaks.json carry the peak-to-floor evidence of every line, and in the bin-aligned 80-revolution companion window
//! the crack's sidebands f_I ± f_d are present with q = 1 mm and absent without a crack.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One row of lines.csv.
#[derive(Debug)]
struct Row {
    window: String,
    label: String,
    hz: f64,
    peak_to_floor: f64,
    normalised: f64,
    present: bool,
}

fn run_experiment(crack_q: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "geartrain-cli-{}-experiment-q{crack_q}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    let o = Command::new(env!("CARGO_BIN_EXE_gearsim"))
        .args([
            "experiment",
            "--motor-hz",
            "40",
            "--crack-q",
            crack_q,
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .expect("gearsim runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    dir
}

fn read_lines(dir: &Path) -> BTreeMap<(String, String), Row> {
    let text = std::fs::read_to_string(dir.join("lines.csv")).expect("lines.csv");
    let mut rows = text.lines();
    assert_eq!(
        rows.next(),
        Some(
            "window,label,expected_hz,hz,amplitude_m_s2,floor_m_s2,peak_to_floor,normalised_amplitude,present"
        )
    );
    rows.map(|r| {
        let c: Vec<&str> = r.split(',').collect();
        assert_eq!(c.len(), 9, "{r}");
        let num = |i: usize| c[i].parse::<f64>().unwrap_or_else(|_| panic!("{r}"));
        // the ratio is the amplitude over the floor, as written
        assert!((num(6) - num(4) / num(5)).abs() <= 1e-9 * num(6), "{r}");
        Row {
            window: c[0].into(),
            label: c[1].into(),
            hz: num(3),
            peak_to_floor: num(6),
            normalised: num(7),
            present: c[8].parse().unwrap_or_else(|_| panic!("{r}")),
        }
    })
    .map(|row| ((row.window.clone(), row.label.clone()), row))
    .collect()
}

fn row<'a>(rows: &'a BTreeMap<(String, String), Row>, window: &str, label: &str) -> &'a Row {
    rows.get(&(window.into(), label.into()))
        .unwrap_or_else(|| panic!("no {window} {label}"))
}

// Measured (`cargo test --release --test cli_experiment -- --nocapture`), peak/floor in the aligned window:
// q = 1 mm: f_I − f_d 210.8, f_I + f_d 136.5 (3.0e-4 and 2.8e-4 of f_I); healthy: 1.2 and 0.1. In the paper's
// 2048-point window the same lines read 14.4 / 6.1 (crack) and 1.0 / 1.1 (healthy): leakage and aliasing raise its
// floor (src/bin/gearsim/experiment.rs).
#[test]
fn experiment_reports_fault_sidebands_with_their_evidence() {
    let cracked_dir = run_experiment("1.0");
    let cracked = read_lines(&cracked_dir);
    let healthy = read_lines(&run_experiment("0"));
    for rows in [&cracked, &healthy] {
        assert_eq!(rows.len(), 18, "9 lines in each of the two windows");
        // MODEL.md §6: f_I = 1160 Hz at motor 40 Hz; the aligned window has 0.5 Hz bins with f_I on one
        assert_eq!(row(rows, "aligned", "f_I").hz, 1160.0);
        assert_eq!(row(rows, "aligned", "f_I").normalised, 1.0);
        // the paper's 1.465 Hz bins: f_I on the nearest one
        assert!((row(rows, "paper", "f_I").hz - 1160.0).abs() < 0.75);
        assert!(row(rows, "paper", "f_I").present && row(rows, "aligned", "f_I").present);
    }
    for label in ["f_I-f_d", "f_I+f_d"] {
        let c = row(&cracked, "aligned", label);
        let h = row(&healthy, "aligned", label);
        println!(
            "{label}: crack {:.1} ({:.1e} of f_I), paper window {:.1}; healthy {:.1}, paper window {:.1}",
            c.peak_to_floor,
            c.normalised,
            row(&cracked, "paper", label).peak_to_floor,
            h.peak_to_floor,
            row(&healthy, "paper", label).peak_to_floor
        );
        assert!(c.present, "{c:?}");
        // MODEL.md §7: the sidebands appear with the crack; far below 1 % of f_I by the physics
        assert!(c.normalised < 0.01, "{c:?}");
        // the healthy train: not even the 3× of a weak bump
        assert!(!h.present && h.peak_to_floor < 3.0, "{h:?}");
    }

    let peaks: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(cracked_dir.join("peaks.json")).expect("peaks.json"),
    )
    .expect("peaks.json is JSON");
    for key in ["f_I", "f_II", "2f_II", "f_I-f_d", "f_I+f_d", "f_d"] {
        let entry = &peaks[key];
        for field in ["hz", "amplitude", "peak_to_floor", "aligned_peak_to_floor"] {
            assert!(entry[field].is_number(), "{key}.{field}: {entry}");
        }
        assert_eq!(
            entry["aligned_present"].as_bool(),
            Some(row(&cracked, "aligned", key).present),
            "{key}"
        );
    }
}
