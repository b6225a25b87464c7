//! Speed of the dynamics: the bare right-hand side, the right-hand side inside the integrator, and the wall time
//! of one Ω point (800 T_I from the static solution, paper case A settings), medians of repeated runs.
//!
//! `cargo bench --bench dynamics` (add `-- quick` for fewer repetitions).

use std::hint::black_box;
use std::time::Instant;

use geartrain::dynamics::{FourPlanetModel, Simulator};
use geartrain::params::GearTrainParams;
use geartrain::solver::{SolverParams, Stats, System};
use geartrain::tables::build_tables;
use nalgebra::SVector;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// One Ω point: 800 T_I from the static solution. Returns (wall time [s], stats).
fn omega_point(params: &GearTrainParams, omega: f64, solver: &SolverParams) -> (f64, Stats) {
    let tables = build_tables(params).expect("tables");
    let start = Instant::now();
    let mut sim =
        Simulator::<21>::with_tables(params, tables, omega, solver.clone()).expect("simulator");
    let period = std::f64::consts::TAU / omega;
    let mut last = 0.0;
    sim.advance_sampled(800.0 * period, 0.0, period, |_, y| last = y[0])
        .expect("run");
    black_box(last);
    (start.elapsed().as_secs_f64(), *sim.stats())
}

fn main() {
    let quick = std::env::args().any(|a| a == "quick");
    let runs = if quick { 1 } else { 3 };
    let params = GearTrainParams::default();
    let tables = build_tables(&params).expect("tables");
    let model = FourPlanetModel::new(&params, tables.clone()).expect("model");
    let y0 = model.static_solution().expect("static").state;

    // Bare right-hand side: 2e6 evaluations at states whose phase advances (all table intervals are visited).
    let n_bare = 2_000_000usize;
    let bare: Vec<f64> = (0..5)
        .map(|_| {
            let mut y: SVector<f64, 21> = y0;
            let mut dy = SVector::<f64, 21>::zeros();
            let start = Instant::now();
            for i in 0..n_bare {
                y[20] = i as f64 * 1.3e-4;
                y[10] = (i & 7) as f64 * 0.1;
                model.rhs(0.0, black_box(&y), &mut dy);
                black_box(&dy);
            }
            n_bare as f64 / start.elapsed().as_secs_f64()
        })
        .collect();
    let bare = median(bare);

    println!(
        "dynamics benchmark (paper case A defaults, rtol 1e-6, atol 1e-9, boundaries + backlash events on)"
    );
    println!("bare RHS: {:.2} M evaluations/s", bare / 1e6);
    let solver = SolverParams::default();
    let mut no_events = solver.clone();
    no_events.locate_events = false;
    no_events.use_boundaries = false;
    println!(
        "{:>6} {:>10} {:>12} {:>10} {:>10} {:>9} {:>14} {:>12}",
        "Omega", "variant", "wall [s]", "RHS", "accepted", "rejected", "RHS/s [M]", "of bare"
    );
    for omega in [0.05, 0.62, 1.5] {
        for (name, s) in [("default", &solver), ("plain", &no_events)] {
            let results: Vec<(f64, Stats)> =
                (0..runs).map(|_| omega_point(&params, omega, s)).collect();
            let wall = median(results.iter().map(|r| r.0).collect());
            let stats = results[0].1;
            let rate = stats.n_function as f64 / wall;
            println!(
                "{omega:>6} {name:>10} {wall:>12.3} {:>10} {:>10} {:>9} {:>14.2} {:>11.0}%",
                stats.n_function,
                stats.n_accepted,
                stats.n_rejected,
                rate / 1e6,
                100.0 * rate / bare
            );
        }
    }
    println!(
        "(\"plain\": no step boundaries, no event location; \"of bare\": in-integrator rate / bare RHS rate)"
    );
}
