//! The sweep setting (`analysis::sweep_setting`, MODEL.md §13) reaches the runs: `fixed_state` equals independent
//! runs from the static solution bit for bit and never runs an overlap point, `continuation_down` visits Ω in
//! decreasing order with each point started from its predecessor's end state, on the generic sweep (the logistic
//! map) and on the gear train (short windows, three points).

use geartrain::analysis::cases::case_params;
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::gear_sweep::{RegimeRow, sweep_gear_train};
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::operating_point::PointSettings;
use geartrain::analysis::sweep::{PointOutcome, SweepParams, run_sweep};
use geartrain::analysis::sweep_setting::SweepSetting;
use geartrain::params::GearTrainParams;
use geartrain::valid::ValidParams;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The logistic map from `x0` after 300 iterations.
fn logistic(r: f64, x0: f64) -> f64 {
    (0..300).fold(x0, |x, _| r * x * (1.0 - x))
}

#[test]
fn the_names_are_the_serde_names_and_parse_back() {
    let names: Vec<&str> = SweepSetting::ALL.iter().map(|s| s.name()).collect();
    assert_eq!(
        names,
        ["continuation_up", "continuation_down", "fixed_state"]
    );
    for setting in SweepSetting::ALL {
        assert_eq!(serde_json::to_value(setting).unwrap(), setting.name());
        assert_eq!(SweepSetting::parse(setting.name()), Some(setting));
        assert_eq!(setting.to_string(), setting.name());
    }
    assert_eq!(SweepSetting::default(), SweepSetting::ContinuationUp);
    assert_eq!(SweepSetting::parse("up"), None);
}

#[test]
fn fixed_state_runs_each_value_once_from_its_cold_start() {
    let values: Vec<f64> = (0..20).map(|i| 2.9 + 0.05 * i as f64).collect();
    let calls = AtomicUsize::new(0);
    let params = SweepParams {
        setting: SweepSetting::FixedState,
        segments: 3,
        overlap: 2,
        progress: false,
    };
    let mut got = Vec::new();
    // the state is (value the start came from, x): a cold start carries NaN
    let n = run_sweep(
        &values,
        &params,
        |_| (f64::NAN, 0.4),
        |r| r,
        |r, &(from, x0): &(f64, f64)| {
            calls.fetch_add(1, Ordering::Relaxed);
            let x = logistic(r, x0);
            PointOutcome {
                result: (from, x),
                next_start: Some((r, x)),
            }
        },
        |p| got.push(p),
    );
    assert_eq!(n, values.len());
    // no overlap points: every call is a delivered point
    assert_eq!(calls.load(Ordering::Relaxed), values.len());
    got.sort_by_key(|p| p.order);
    for (i, p) in got.iter().enumerate() {
        assert_eq!(p.value, values[i], "fixed_state visits upwards");
        assert!(p.result.0.is_nan(), "point {i} started from {}", p.result.0);
        assert_eq!(p.result.1.to_bits(), logistic(values[i], 0.4).to_bits());
    }
}

fn case_a_point() -> GearPoint {
    GearPoint::new(
        &ValidParams::new(case_params(&GearTrainParams::default(), ReferenceCase::A)).unwrap(),
    )
    .expect("case A")
}

/// A short window: 30 transient (short-first allowed) + 30 kept periods.
fn short_settings(omega: f64) -> PointSettings {
    let mut s = GearPoint::paper_settings(omega);
    s.transient_periods = 30;
    s.kept_periods = 30;
    s
}

const OMEGAS: [f64; 3] = [1.2, 1.25, 1.3];

/// The sweep of [`OMEGAS`] under `setting` in `segments`: rows by Ω, the sections by Ω and the Ω in visiting order.
fn gear_sweep(
    point: &GearPoint,
    setting: SweepSetting,
    segments: usize,
) -> (Vec<RegimeRow>, Vec<Vec<f64>>, Vec<f64>) {
    let params = SweepParams {
        setting,
        segments,
        overlap: 1,
        progress: false,
    };
    let mut sections = vec![Vec::new(); OMEGAS.len()];
    let mut visited = vec![f64::NAN; OMEGAS.len()];
    let rows = sweep_gear_train(point, &OMEGAS, &params, short_settings, |sample| {
        let i = OMEGAS.iter().position(|&w| w == sample.row.omega).unwrap();
        sections[i] = sample.u.to_vec();
        visited[sample.order] = sample.row.omega;
    });
    (rows, sections, visited)
}

/// u_I(nT) of an independent run of `omega` from its static solution, as bits.
fn independent(point: &GearPoint, omega: f64) -> (Vec<u64>, u64) {
    let run = point
        .run_from_static(omega, &short_settings(omega))
        .expect("run");
    (
        run.sections.iter().map(|p| p[0].to_bits()).collect(),
        run.stats.n_function,
    )
}

fn bits(u: &[f64]) -> Vec<u64> {
    u.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn gear_train_fixed_state_equals_independent_runs_from_the_static_solution() {
    let point = case_a_point();
    for segments in [1, 2] {
        let (rows, sections, visited) = gear_sweep(&point, SweepSetting::FixedState, segments);
        assert_eq!(visited, OMEGAS, "fixed_state visits upwards");
        for (i, &omega) in OMEGAS.iter().enumerate() {
            let (u, rhs) = independent(&point, omega);
            assert!(!u.is_empty(), "Ω {omega}: no section points");
            assert_eq!(bits(&sections[i]), u, "Ω {omega}, {segments} segments");
            assert_eq!(rows[i].rhs_calls, rhs, "Ω {omega}, {segments} segments");
        }
    }
}

#[test]
fn gear_train_continuation_down_visits_downwards_from_the_predecessor() {
    let point = case_a_point();
    let (_, down, visited) = gear_sweep(&point, SweepSetting::ContinuationDown, 1);
    assert_eq!(visited, [1.3, 1.25, 1.2]);
    let (_, up, visited) = gear_sweep(&point, SweepSetting::ContinuationUp, 1);
    assert_eq!(visited, OMEGAS);
    // the first point visited starts from its static solution, every later one from its predecessor's end
    let cold: Vec<Vec<u64>> = OMEGAS.iter().map(|&w| independent(&point, w).0).collect();
    assert_eq!(bits(&down[2]), cold[2]);
    assert_ne!(bits(&down[0]), cold[0]);
    assert_eq!(bits(&up[0]), cold[0]);
    assert_ne!(bits(&up[2]), cold[2]);
    // the middle point continues from different predecessors
    assert_ne!(bits(&up[1]), bits(&down[1]));
}
