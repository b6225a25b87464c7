//! `gearsim bifurcation --sweep`: `fixed_state` writes the points of one-point runs (each from its static
//! solution) bit for bit whatever the segments, `continuation_down` starts from the static solution at the top
//! of the range, intervals.json names the setting, a bad value exits 2 naming the allowed ones.

mod common;
use common::{gearsim, json, scratch};
use std::collections::BTreeMap;
use std::path::Path;

/// Case A, `--omega` `range`, 20 + 20 periods, `extra` flags, into `dir`; the u samples of points.csv by Ω
/// (as bit patterns, in file order).
fn sweep(dir: &Path, range: &str, extra: &[&str]) -> BTreeMap<u64, Vec<u64>> {
    let mut args = vec![
        "bifurcation",
        "--case",
        "A",
        "--omega",
        range,
        "--transient-periods",
        "20",
        "--periods",
        "20",
        "--out",
        dir.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = gearsim(&args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let mut by_omega: BTreeMap<u64, Vec<u64>> = BTreeMap::new();
    let text = std::fs::read_to_string(dir.join("points.csv")).unwrap();
    for line in text.lines().skip(1) {
        let (w, u) = line.split_once(',').unwrap();
        let w: f64 = w.parse().unwrap();
        let u: f64 = u.parse().unwrap();
        by_omega.entry(w.to_bits()).or_default().push(u.to_bits());
    }
    by_omega
}

const OMEGAS: [&str; 3] = ["1.2", "1.25", "1.3"];

/// The samples of a one-point sweep of each of [`OMEGAS`] (a run from its static solution).
fn one_point_runs(root: &Path) -> Vec<Vec<u64>> {
    OMEGAS
        .iter()
        .map(|w| {
            let single = sweep(
                &root.join(format!("single-{w}")),
                &format!("{w}:{w}:0.05"),
                &[],
            );
            assert_eq!(single.len(), 1);
            single.into_values().next().unwrap()
        })
        .collect()
}

#[test]
fn fixed_state_equals_one_point_runs_and_down_starts_at_the_top() {
    let root = scratch("sweep-setting");
    let singles = one_point_runs(&root);
    for segments in ["1", "2"] {
        let dir = root.join(format!("fixed-{segments}"));
        let fixed = sweep(
            &dir,
            "1.2:1.3:0.05",
            &["--sweep", "fixed_state", "--segments", segments],
        );
        let got: Vec<Vec<u64>> = fixed.into_values().collect();
        assert_eq!(got, singles, "fixed_state, {segments} segments");
        let file = json(&dir.join("intervals.json"));
        assert_eq!(file["sweep"], "fixed_state");
        assert_eq!(file["direction"], "up");
    }
    let dir = root.join("down");
    let down: Vec<Vec<u64>> = sweep(
        &dir,
        "1.2:1.3:0.05",
        &["--sweep", "continuation_down", "--segments", "1"],
    )
    .into_values()
    .collect();
    let file = json(&dir.join("intervals.json"));
    assert_eq!(file["sweep"], "continuation_down");
    assert_eq!(file["direction"], "down");
    // visited downwards: the top point is the cold one, the others continue from the point above them
    assert_eq!(down[2], singles[2]);
    assert_ne!(down[0], singles[0]);
    let up: Vec<Vec<u64>> = sweep(&root.join("up"), "1.2:1.3:0.05", &["--segments", "1"])
        .into_values()
        .collect();
    assert_eq!(up[0], singles[0]);
    assert_ne!(up[2], singles[2]);
}

#[test]
fn an_unknown_sweep_setting_exits_2_naming_the_allowed_ones() {
    let out = scratch("sweep-setting-bad");
    let o = gearsim(&[
        "bifurcation",
        "--sweep",
        "up",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let message = String::from_utf8_lossy(&o.stderr);
    for word in [
        "--sweep",
        "up",
        "continuation_up",
        "continuation_down",
        "fixed_state",
    ] {
        assert!(message.contains(word), "{message}");
    }
    assert!(!out.exists());
}
