//! `gearsim stiffness` and `gearsim figures` end to end: the summary keys other tools read, the files written, and
//! bad input giving a clear message with exit code 2.

mod common;
use common::{gearsim, rel, scratch};

fn summary_of(args: &[&str]) -> serde_json::Value {
    let out = gearsim(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("summary is JSON")
}

#[test]
fn summary_has_the_published_keys() {
    let s = summary_of(&["stiffness", "--mesh", "I", "--summary"]);
    for key in [
        "contact_ratio",
        "k_min",
        "k_max",
        "k_mean",
        "k_amp1",
        "single_min",
        "single_max",
        "double_min",
        "double_max",
        "omega_e",
    ] {
        assert!(s[key].is_f64(), "key `{key}` missing or not a number: {s}");
    }
    let v = |k: &str| s[k].as_f64().unwrap();
    // MODEL.md §6: ε_I 1.749, single 2.11–2.12e8, double 3.79–3.96e8, k_avg 3.46e8, k_amp 8.40e7 N/m,
    // ω_e 3736 rad/s (healthy, no flash: the command's default).
    assert!(rel(v("contact_ratio"), 1.749) < 0.001);
    assert!(rel(v("single_min"), 2.11e8) < 0.01 && rel(v("single_max"), 2.12e8) < 0.01);
    assert!(rel(v("double_min"), 3.79e8) < 0.01 && rel(v("double_max"), 3.96e8) < 0.01);
    assert!(rel(v("k_mean"), 3.46e8) < 0.01 && rel(v("k_amp1"), 8.40e7) < 0.01);
    assert!(rel(v("omega_e"), 3736.0) < 0.01);
    assert_eq!(v("k_min"), v("single_min"));
    assert_eq!(v("k_max"), v("double_max"));
    // MODEL.md §4.2 / A16: I2 (h_f = 7.3, P* = 14.3) lies outside Sainsot's fitted P* range 2.56–13.47; I1 inside.
    let warnings = s["warnings"].as_array().expect("`warnings` is an array");
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let warning = warnings[0].as_str().unwrap();
    assert!(warning.starts_with("gear I2:"), "{warning}");
    assert!(warning.contains("P* = 14.30"), "{warning}");
    // ω_e belongs to stage I only.
    let s2 = summary_of(&["stiffness", "--mesh", "II", "--summary"]);
    assert!(s2.get("omega_e").is_none());
    assert!(s2["warnings"].is_array());
    // MODEL.md §6: stage II mean 4.03e8 N/m.
    assert!(rel(s2["k_mean"].as_f64().unwrap(), 4.03e8) < 0.01);
}

#[test]
fn stiffness_writes_csv_json_and_png() {
    let dir = scratch("stiffness");
    let dir_str = dir.to_str().unwrap();
    let out = gearsim(&[
        "stiffness",
        "--mesh",
        "I",
        "--crack-q",
        "1.0",
        "--crack-nu",
        "70",
        "--flash",
        "m1",
        "--out",
        dir_str,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("stiffness.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "phase,k_t,k_sum,mu,lambda,arm_driver,arm_driven,t_flash,t_contact"
    );
    // A cracked stage I spans one I1 revolution: 29 cycles × 400 points.
    assert_eq!(lines.clone().count(), 29 * 400);
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(first.len(), 9);
    assert!(first[2] < first[1], "flash M1 lowers k_sum below k_t");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["cycles"], 29);
    assert_eq!(summary["flash"], "m1");
    let png = std::fs::read(dir.join("stiffness.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn figures_write_png_and_csv() {
    let dir = scratch("figures");
    let out = gearsim(&["figures", "--out", dir.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in ["fig3_tvms_crack", "fig4_resultant_flash"] {
        let png = std::fs::read(dir.join(format!("{name}.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let csv = std::fs::read_to_string(dir.join(format!("{name}.csv"))).unwrap();
        assert_eq!(
            csv.lines().next().unwrap().split(',').count(),
            5,
            "phase + 4 curves"
        );
    }
    // Fig. 3: every crack lowers the stiffness, more with larger q (MODEL.md §7, Fig. 3), at the worst position.
    let csv = std::fs::read_to_string(dir.join("fig3_tvms_crack.csv")).unwrap();
    let row: Vec<f64> = csv
        .lines()
        .nth(1 + 399)
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        row[1] > row[2] && row[2] > row[3] && row[3] > row[4],
        "{row:?}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_gives_a_clear_message_and_exit_code_2() {
    let cases: [(&[&str], &str); 5] = [
        (
            &["stiffness", "--mesh", "I", "--crack-q", "2.0", "--summary"],
            "q_max",
        ),
        (
            &[
                "stiffness",
                "--mesh",
                "I",
                "--crack-q",
                "1.0",
                "--crack-nu",
                "95",
                "--summary",
            ],
            "crack.angle",
        ),
        (
            &["stiffness", "--mesh", "I", "--crack-nu", "60", "--summary"],
            "--crack-q",
        ),
        (&["stiffness", "--mesh", "X", "--summary"], "--mesh"),
        (&["stiffness", "--mesh", "I"], "--out"),
    ];
    for (args, needle) in cases {
        let out = gearsim(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: `{err}` lacks `{needle}`");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn unwritable_output_folder_gives_exit_code_2() {
    let dir = scratch("unwritable");
    std::fs::create_dir_all(&dir).unwrap();
    // a folder below a regular file cannot be created
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let target = file.join("sub");
    let target = target.to_str().unwrap();
    let runs: [&[&str]; 2] = [
        &["stiffness", "--mesh", "I", "--out", target],
        &["figures", "--out", target],
    ];
    for args in runs {
        let out = gearsim(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("--out") && err.contains(target) && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
