//! `Simulator::advance_sampled` on a grid τ_k = k·T: advanced in chunks that end on grid points, as a Poincaré
//! section or a fixed-rate recorder does, it must neither repeat nor drop a grid point, and it must agree with one
//! uninterrupted run.

use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::dynamics::Simulator;
use geartrain::params::GearTrainParams;
use geartrain::solver::SolverParams;
use std::f64::consts::TAU;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

const SECTIONS: usize = 100;

/// (τ, u_I) at every grid point k·T reached by advancing case B at Ω_I = `omega` to each `ends` in turn.
fn sections(omega: f64, ends: &[f64]) -> Vec<(f64, f64)> {
    let params = case_params(&GearTrainParams::default(), ReferenceCase::B);
    let mut sim = Simulator::<21>::new(&valid(&params), omega, SolverParams::default()).unwrap();
    let mut points = Vec::new();
    for &end in ends {
        sim.advance_sampled(end, 0.0, TAU / omega, |tau, y| points.push((tau, y[0])))
            .unwrap();
    }
    points
}

/// Chunked (one call per period, ending on the grid) and one-shot sections at Ω_I = `omega`, both checked to hold
/// exactly one point per period at the exact grid times.
fn chunked_and_one_shot(omega: f64) -> (Vec<(f64, f64)>, Vec<(f64, f64)>) {
    let period = TAU / omega;
    let ends: Vec<f64> = (1..=SECTIONS).map(|k| k as f64 * period).collect();
    let chunked = sections(omega, &ends);
    let whole = sections(omega, &[SECTIONS as f64 * period]);
    for (name, points) in [("chunked", &chunked), ("one-shot", &whole)] {
        assert_eq!(
            points.len(),
            SECTIONS,
            "{name} run at Ω = {omega}: one section per period"
        );
        for (k, (tau, _)) in points.iter().enumerate() {
            assert_eq!(
                *tau,
                (k + 1) as f64 * period,
                "{name} section {k} at the grid time"
            );
        }
    }
    (chunked, whole)
}

#[test]
fn chunked_sampling_neither_repeats_nor_drops_grid_points() {
    // Ω = 1.1: a chunk end t0 + h rounded just below k·T, so the k-th section was lost, and the next chunk began
    // by repeating the point it had just taken. (The transient there is sensitive: chunked and one-shot values
    // separate, so only the grid is compared.)
    chunked_and_one_shot(1.1);
}

#[test]
fn chunked_sampling_agrees_with_one_run_on_a_regular_orbit() {
    // Ω = 0.8 (quasi-periodic, MODEL.md §7 case B): different step sequences, the same solution within the
    // integrator's tolerance (rtol 1e-6; measured difference 6e-5 with u_I ~ 1).
    let (chunked, whole) = chunked_and_one_shot(0.8);
    let worst = chunked
        .iter()
        .zip(&whole)
        .map(|((_, a), (_, b))| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-3,
        "chunked vs one-shot u_I(kT) differ by {worst:e}"
    );
}
