//! `gearsim diagnose` (MODEL.md §15.4) on a short sweep at motor 40 Hz: the files and their columns, the band as
//! defined (mean ± 3σ of the healthy runs), the deepest crack outside the FM4 band of the mesh force, and bad input
//! named with exit code 2.

mod common;

use common::{gearsim, scratch};

#[test]
fn diagnose_writes_indicators_detection_table_and_trends() {
    let dir = scratch("diagnose");
    let o = gearsim(&[
        "diagnose",
        "--crack-steps",
        "3",
        "--revolutions",
        "4",
        "--transient-periods",
        "116",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let indicators = std::fs::read_to_string(dir.join("indicators.csv")).unwrap();
    let mut lines = indicators.lines();
    assert_eq!(
        lines.next(),
        Some(
            "motor_hz,load,sensor,run,sweep_point,load_factor,te_phase_offset,crack_mm,FM0,FM4,NA4,NB4,M6A,M8A,ER,SL,SLF,SER"
        )
    );
    // 20 healthy runs and 4 sweep points (0 and three cracks), for each of the three sensors
    assert_eq!(lines.count(), 3 * (20 + 4));
    let detection = std::fs::read_to_string(dir.join("detection.csv")).unwrap();
    let rows: Vec<Vec<String>> = detection
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    assert_eq!(rows.len(), 3 * 10);
    for r in &rows {
        let num = |i: usize| r[i].parse::<f64>().unwrap();
        let (mean, std, lower, upper) = (num(4), num(5), num(6), num(7));
        assert!(
            (lower - (mean - 3.0 * std)).abs() <= 1e-9 * mean.abs().max(1.0),
            "{r:?}"
        );
        assert!(
            (upper - (mean + 3.0 * std)).abs() <= 1e-9 * mean.abs().max(1.0),
            "{r:?}"
        );
        assert_eq!(r[8], "20");
    }
    // the crack at its deepest (tip on the tooth centre line) puts FM4 of the mesh force out of its healthy band
    let fm4 = rows
        .iter()
        .find(|r| r[2] == "F_I" && r[3] == "FM4")
        .unwrap();
    let deepest: f64 = fm4[11].parse().unwrap();
    let upper: f64 = fm4[7].parse().unwrap();
    assert!(
        deepest > upper,
        "FM4 at q_max {deepest} inside the band (upper {upper})"
    );
    // the encoder's speed ripple has a band of its own, finite, and the deepest crack leaves its FM4 band too
    // (measured with these settings: FM4 5.3 at q_max against the band's upper edge 3.1)
    let ripple = rows
        .iter()
        .find(|r| r[2] == "w_ripple_I1" && r[3] == "FM4")
        .unwrap();
    let (std, upper, deepest) = (
        ripple[5].parse::<f64>().unwrap(),
        ripple[7].parse::<f64>().unwrap(),
        ripple[11].parse::<f64>().unwrap(),
    );
    assert!(
        std.is_finite() && std > 0.0 && upper.is_finite(),
        "{ripple:?}"
    );
    assert!(deepest > upper, "{ripple:?}");
    // the crack is detected, and the sustained length (if any) is not before the first crossing
    let first: f64 = fm4[9].parse().expect("FM4 of F_I detects a crack");
    assert!(
        fm4[10]
            .parse::<f64>()
            .is_ok_and(|sustained| sustained >= first),
        "{fm4:?}"
    );
    let table = std::fs::read_to_string(dir.join("detection.md")).unwrap();
    assert!(
        table.contains("| indicator | F_I | alpha_I1 | w_ripple_I1 |"),
        "{table}"
    );
    for sensor in ["F_I", "alpha_I1", "w_ripple_I1"] {
        let png = std::fs::read(dir.join(format!("trend_40Hz_load1_{sensor}.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn diagnose_names_bad_input() {
    let dir = scratch("diagnose-bad");
    let out = dir.to_str().unwrap();
    for (flag, value, allowed) in [
        ("--healthy-runs", "5", ">= 20"),
        ("--noise", "-0.1", "0 ..= 10"),
        ("--revolutions", "1", ">= 2"),
        ("--motor-hz", "nan", "0 < motor frequency"),
    ] {
        let o = gearsim(&["diagnose", flag, value, "--out", out]);
        assert_eq!(o.status.code(), Some(2), "{flag} {value}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(flag) && err.contains(allowed), "{flag}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
