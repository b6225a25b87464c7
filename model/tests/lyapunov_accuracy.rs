//! The largest Lyapunov exponent of a sweep point (twin trajectory beside the main one at the sweep's
//! tolerance, rtol 1e-6) against a reference with both trajectories integrated at rtol 1e-9.
//!
//! The twin's separation must dwarf the integration error, or the estimate measures noise. Measured (case B,
//! 200 T transient, 10 + 60 intervals, `cargo test --release --test lyapunov_accuracy -- --nocapture`):
//! Ω = 1.4: λ = +0.354 per period against the reference +0.377; Ω = 1.55: −0.229 against −0.225. With the former
//! separation of 1e-7 the regular point at Ω = 1.55 came out at +0.585, i.e. chaotic.

use geartrain::analysis::cases::case_params;
use geartrain::analysis::gear_point::{GearPoint, gear_layout};
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::operating_point::LyapunovMode;
use geartrain::params::GearTrainParams;
use geartrain::solver::{DormandPrince, NoObserver, SolverParams};
use nalgebra::SVector;
use std::f64::consts::PI;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

const TRANSIENT: u64 = 200;
const ALIGN: usize = 10;
const INTERVALS: usize = 60;

/// Benettin's estimate with base and twin each integrated by its own solver at `rtol`, from `y0` at `t0`.
fn reference_exponent(
    point: &GearPoint,
    omega: f64,
    t0: f64,
    y0: SVector<f64, 21>,
    rtol: f64,
) -> f64 {
    let model = point.model_at(omega).expect("model");
    let weights = gear_layout().weights;
    let params = SolverParams {
        rtol,
        atol: rtol * 1e-3,
        ..SolverParams::default()
    };
    let d0 = 1e-6;
    let norm = |a: &SVector<f64, 21>, b: &SVector<f64, 21>| {
        (0..21)
            .map(|i| weights[i] * (a[i] - b[i]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let mut dir = SVector::<f64, 21>::from_iterator(weights.iter().copied());
    dir /= dir.norm();
    let (mut base, mut twin) = (y0, y0 + dir * d0);
    let mut solver = DormandPrince::new(params, t0, y0).expect("solver");
    let mut twin_solver = solver.clone();
    let period = 2.0 * PI / omega;
    let mut log_sum = 0.0;
    for k in 0..ALIGN + INTERVALS {
        let (ta, tb) = (t0 + k as f64 * period, t0 + (k + 1) as f64 * period);
        for (s, y) in [(&mut solver, &mut base), (&mut twin_solver, &mut twin)] {
            s.reset_state(ta, *y);
            s.advance_to(&model, tb, &mut NoObserver).expect("advance");
            *y = *s.y();
        }
        let d = norm(&base, &twin);
        if k >= ALIGN {
            log_sum += (d / d0).ln();
        }
        for i in 0..21 {
            twin[i] = base[i] + (twin[i] - base[i]) * weights[i] * d0 / d;
        }
    }
    log_sum / INTERVALS as f64
}

#[test]
fn sweep_exponent_matches_a_tight_tolerance_reference() {
    let params = case_params(&GearTrainParams::default(), ReferenceCase::B);
    let point = GearPoint::new(&valid(&params)).expect("case B");
    for (omega, chaotic) in [(1.4, true), (1.55, false)] {
        let start = point.static_start(omega).expect("static");
        let period = 2.0 * PI / omega;
        // the sweep's estimate: the twin over the last ALIGN + INTERVALS periods of the kept window
        let mut settings = GearPoint::paper_settings(omega);
        settings.transient_periods = TRANSIENT;
        settings.kept_periods = (ALIGN + INTERVALS) as u64;
        settings.lyapunov_transient = ALIGN;
        settings.lyapunov_intervals = INTERVALS;
        settings.lyapunov = LyapunovMode::Always;
        let run = point.run(omega, &start, &settings).expect("run");
        let ours = run.lyapunov.expect("twin ran");
        // the reference from the same state at the start of the twin window (the transient integrated exactly
        // as the point integrates it, with the point's step cap)
        let transient_params = SolverParams {
            h_max: point.stable_step(),
            ..settings.solver.clone()
        };
        let mut solver = DormandPrince::new(transient_params, 0.0, start).expect("solver");
        let t0 = TRANSIENT as f64 * period;
        solver
            .advance_to(&point.model_at(omega).expect("model"), t0, &mut NoObserver)
            .expect("transient");
        let reference = reference_exponent(&point, omega, t0, *solver.y(), 1e-9);
        println!("Ω = {omega}: λ = {ours:.3} per period, reference {reference:.3}");
        assert_eq!(
            reference > 0.05,
            chaotic,
            "reference λ = {reference} at Ω = {omega}"
        );
        assert!(
            (ours - reference).abs() < 0.05,
            "Ω = {omega}: λ = {ours} against the rtol 1e-9 reference {reference}"
        );
    }
}
