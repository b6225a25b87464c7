//! Speed of the dynamics: the bare right-hand side, the right-hand side inside the integrator, and the time of
//! one Ω point (800 T_I from the static solution, default parameters = the paper's §4.1 settings with flash mode
//! M1), medians of repeated runs. Times are the thread's CPU time (from /proc/thread-self/schedstat, so that other
//! processes on a shared machine do not inflate them), with the wall time beside them.
//!
//! `cargo bench --bench dynamics` (add `-- quick` for one repetition).

use std::hint::black_box;
use std::time::Instant;

use geartrain::dynamics::{FourPlanetModel, Simulator};
use geartrain::params::GearTrainParams;
use geartrain::solver::{SolverParams, Stats, System};
use geartrain::tables::build_tables;
use nalgebra::SVector;
#[path = "../tests/common/valid.rs"]
mod valid_params;
use valid_params::valid;

#[path = "common/cpu_time.rs"]
mod cpu_time;
use cpu_time::thread_cpu_seconds as cpu_seconds;

/// Wall and CPU time of `f` [s].
fn timed(f: impl FnOnce()) -> (f64, f64) {
    let (wall, cpu) = (Instant::now(), cpu_seconds());
    f();
    (wall.elapsed().as_secs_f64(), cpu_seconds() - cpu)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// One Ω point: 800 T_I from the static solution with Poincaré samples at τ = nT. Returns (wall, CPU, stats).
fn omega_point(params: &GearTrainParams, omega: f64, solver: &SolverParams) -> (f64, f64, Stats) {
    let tables = build_tables(&valid(params)).expect("tables");
    let mut stats = Stats::default();
    let (wall, cpu) = timed(|| {
        let mut sim = Simulator::<21>::with_tables(&valid(params), tables, omega, solver.clone())
            .expect("simulator");
        let period = std::f64::consts::TAU / omega;
        let mut last = 0.0;
        sim.advance_sampled(800.0 * period, 0.0, period, |_, y| last = y[0])
            .expect("run");
        black_box(last);
        stats = *sim.stats();
    });
    (wall, cpu, stats)
}

fn main() {
    let quick = std::env::args().any(|a| a == "quick");
    let runs = if quick { 1 } else { 3 };
    let params = GearTrainParams::default();
    let tables = build_tables(&valid(&params)).expect("tables");
    let model = FourPlanetModel::new(&valid(&params), tables).expect("model");
    let y0 = model.static_solution().expect("static").state;

    // Bare right-hand side: 2e6 evaluations at states whose phase advances (all table intervals are visited).
    let n_bare = 2_000_000usize;
    let bare: Vec<(f64, f64)> = (0..5)
        .map(|_| {
            let mut y: SVector<f64, 21> = y0;
            let mut dy = SVector::<f64, 21>::zeros();
            let (wall, cpu) = timed(|| {
                for i in 0..n_bare {
                    y[20] = i as f64 * 1.3e-4;
                    y[10] = (i & 7) as f64 * 0.1;
                    model.rhs(0.0, black_box(&y), &mut dy);
                    black_box(&dy);
                }
            });
            (n_bare as f64 / cpu, n_bare as f64 / wall)
        })
        .collect();
    let bare_wall = median(bare.iter().map(|b| b.1).collect());
    let bare = median(bare.iter().map(|b| b.0).collect());

    println!("dynamics benchmark (default parameters, rtol 1e-6, atol 1e-9; medians of {runs})");
    println!(
        "bare RHS: {:.2} M evaluations/s of CPU time ({:.2} M/s of wall time)",
        bare / 1e6,
        bare_wall / 1e6
    );
    let solver = SolverParams::default();
    let plain = SolverParams {
        locate_events: false,
        use_boundaries: false,
        ..SolverParams::default()
    };
    println!(
        "{:>6} {:>8} {:>8} {:>8} {:>10} {:>10} {:>9} {:>10} {:>8}",
        "Omega",
        "variant",
        "CPU [s]",
        "wall [s]",
        "RHS",
        "accepted",
        "rejected",
        "RHS/s [M]",
        "of bare"
    );
    for omega in [0.05, 0.62, 1.5] {
        for (name, s) in [("default", &solver), ("plain", &plain)] {
            let results: Vec<(f64, f64, Stats)> =
                (0..runs).map(|_| omega_point(&params, omega, s)).collect();
            let wall = median(results.iter().map(|r| r.0).collect());
            let cpu = median(results.iter().map(|r| r.1).collect());
            let stats = results[0].2;
            let rate = stats.n_function as f64 / cpu;
            println!(
                "{omega:>6} {name:>8} {cpu:>8.3} {wall:>8.3} {:>10} {:>10} {:>9} {:>10.2} {:>7.0}%",
                stats.n_function,
                stats.n_accepted,
                stats.n_rejected,
                rate / 1e6,
                100.0 * rate / bare
            );
        }
    }
    println!("(default: mesh-phase step boundaries and backlash events; plain: neither;");
    println!(
        " RHS/s: evaluations per CPU second inside the integrator; of bare: that rate / the bare RHS rate)"
    );
}
