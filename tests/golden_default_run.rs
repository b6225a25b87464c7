//! The golden default run: the paper case exactly as an importer runs the FMU by default (no start value changed,
//! `<DefaultExperiment>` step 1e-4 s and tolerance, communication points t_k = k·h as FMPy computes them), compared
//! with `tests/data/default_run.csv`, recorded before the drivetrain ports were added and again when the cubic
//! lookup of the mesh tables became the default (the paper case at Ω_I = 1.5 is chaotic: the two recordings part
//! from 1e-8 of a column at the first row to half of it at 0.05 s). Every output (Real and
//! Integer) every 10th communication point over the first 0.05 s, full precision (shortest round-trip decimals).
//!
//! Comparison: |a − b| ≤ 1e-9 · max(|b|, 1e-6 · max_t |b| of that column). Values below a millionth of their
//! column's largest magnitude (zero crossings of velocities, a separating mesh) are compared on that absolute floor
//! instead of their own size; a column that is zero throughout must stay exactly zero.
//!
//! Re-record only for an intended change of numerics, and say so in the commit:
//! `RECORD_GOLDEN=1 cargo test --release --test golden_default_run`.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::Fmu;
use geartrain_fmu::fmi2::description::{Causality, Kind, VARIABLES};
use geartrain_fmu::fmi2::sys::fmi2Status;
use std::path::PathBuf;

const H: f64 = 1e-4;
const STOP: f64 = 0.05;
const STEPS: usize = 500;
const RECORD_EVERY: usize = 10;
const RTOL: f64 = 1e-9;
const FLOOR: f64 = 1e-6;

fn golden_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/default_run.csv")
}

/// Every output in model-description order: (name, value reference, is Real).
fn outputs() -> Vec<(&'static str, u32, bool)> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| (v.name, v.value_reference, v.kind == Kind::Real))
        .collect()
}

fn row(fmu: &Fmu, t: f64, outputs: &[(&str, u32, bool)]) -> Vec<f64> {
    let mut values = vec![t];
    for &(name, vr, real) in outputs {
        let value = if real {
            fmu.get_real(&[vr]).map(|v| v[0])
        } else {
            fmu.get_integer(&[vr]).map(|v| f64::from(v[0]))
        };
        values.push(value.unwrap_or_else(|s| panic!("{name}: {s:?}")));
    }
    values
}

/// The default run through the C ABI.
fn default_run() -> Vec<Vec<f64>> {
    let outputs = outputs();
    let fmu = Fmu::new("golden");
    assert_eq!(fmu.setup(None, 0.0, Some(STOP)), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK, "{:?}", fmu.log());
    let mut rows = vec![row(&fmu, 0.0, &outputs)];
    for k in 0..STEPS {
        // FMPy's communication points: t_k = k h, step (k + 1) h − t_k.
        let (t0, t1) = (k as f64 * H, (k + 1) as f64 * H);
        assert_eq!(
            fmu.do_step(t0, t1 - t0),
            fmi2Status::fmi2OK,
            "{:?}",
            fmu.log()
        );
        if (k + 1) % RECORD_EVERY == 0 {
            rows.push(row(&fmu, t1, &outputs));
        }
    }
    rows
}

fn header() -> Vec<String> {
    std::iter::once("time".to_string())
        .chain(outputs().iter().map(|(name, _, _)| name.to_string()))
        .collect()
}

fn write_golden(rows: &[Vec<f64>]) {
    let mut text = header().join(",") + "\n";
    for r in rows {
        let cells: Vec<String> = r.iter().map(|x| format!("{x:?}")).collect();
        text += &(cells.join(",") + "\n");
    }
    std::fs::write(golden_path(), text).expect("write the golden CSV");
}

fn read_golden() -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(golden_path()).expect("tests/data/default_run.csv");
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("header")
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|c| c.parse().expect("a number")).collect())
        .collect();
    (header, rows)
}

#[test]
fn default_run_matches_the_recording() {
    let run = default_run();
    if std::env::var_os("RECORD_GOLDEN").is_some() {
        write_golden(&run);
    }
    let (names, golden) = read_golden();
    // The recorded columns must all still exist (new outputs may be added after them).
    let now = header();
    for name in &names {
        assert!(now.contains(name), "output {name} of the recording is gone");
    }
    assert_eq!(run.len(), golden.len(), "rows");
    let mut worst = (0.0_f64, String::new());
    for (c, name) in names.iter().enumerate() {
        let col = now.iter().position(|n| n == name).unwrap();
        let scale = golden.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
        for (k, (got, want)) in run.iter().zip(&golden).enumerate() {
            let (a, b) = (got[col], want[c]);
            let denominator = b.abs().max(FLOOR * scale);
            let error = if denominator == 0.0 {
                if a == b { 0.0 } else { f64::INFINITY }
            } else {
                (a - b).abs() / denominator
            };
            assert!(
                error <= RTOL,
                "{name} at row {k} (t = {}): {a:e} vs recorded {b:e} (relative {error:e})",
                want[0]
            );
            if error > worst.0 {
                worst = (error, name.clone());
            }
        }
    }
    eprintln!("largest relative difference {:e} ({})", worst.0, worst.1);
}
