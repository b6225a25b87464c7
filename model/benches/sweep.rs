//! Speed of the analysis on the gear model, measured side by side in one run:
//! * one Ω point (800 T_I, case B) at Ω = 0.05, 0.62, 1.5: median wall time and RHS evaluations per second
//!   inside the integrator;
//! * the bare right-hand side (evaluations per second, for comparison);
//! * the full case-B sweep Ω = 0.01:2.5:0.01 on all cores: wall time, the process's CPU time (which other
//!   processes on a shared machine inflate far less than the wall time; CPU / threads is the wall time an idle
//!   machine would give) and peak memory (VmHWM).
//!
//! `cargo bench --bench sweep`. Environment: `SWEEP_STEP` (default 0.01) changes the sweep's Ω step,
//! `SWEEP_SKIP=1` skips the sweep, `POINT_REPEATS` (default 3) the repetitions of each single point.

use geartrain::analysis::cases::case_params;
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::gear_sweep::sweep_gear_train;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::operating_point::LyapunovMode;
use geartrain::params::GearTrainParams;
use geartrain::solver::System;
use nalgebra::SVector;
use std::time::Instant;
#[path = "../tests/common/valid.rs"]
mod valid_params;
use valid_params::valid;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Peak resident memory of this process [MiB] (Linux /proc; None elsewhere).
fn peak_memory_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

#[path = "common/cpu_time.rs"]
mod cpu_time;
#[path = "common/paper_sweep.rs"]
mod paper_sweep;
use cpu_time::{process_cpu_seconds, thread_cpu_seconds};
use paper_sweep::{env_or, paper_sweep};

fn main() {
    let params = case_params(&GearTrainParams::default(), ReferenceCase::B);
    let point = GearPoint::new(&valid(&params)).expect("case-B model");
    let repeats: usize = env_or("POINT_REPEATS", 3);
    let solver = GearPoint::paper_settings(1.0).solver;
    println!(
        "case B, 800 T_I per point (400 discarded + 400 sectioned), {:?} tables, rtol {:.0e}, atol {:.0e}, \
         events on",
        params.options.table_interpolation, solver.rtol, solver.atol
    );
    println!(
        "{:>8} {:>12} {:>13} {:>12} {:>14} {:>10}",
        "Omega_I", "median [s]", "median CPU [s]", "RHS calls", "RHS/s (CPU)", "rejected"
    );
    for omega in [0.05, 0.62, 1.5] {
        let mut times = Vec::new();
        let mut cpu_times = Vec::new();
        let mut last = None;
        for _ in 0..repeats {
            let mut settings = GearPoint::paper_settings(omega);
            settings.lyapunov = LyapunovMode::Off;
            let start = point.static_start(omega).expect("static");
            let (t0, c0) = (Instant::now(), thread_cpu_seconds());
            let run = point.run(omega, &start, &settings).expect("point");
            times.push(t0.elapsed().as_secs_f64());
            cpu_times.push(thread_cpu_seconds() - c0);
            last = Some(run.stats);
        }
        let stats = last.expect("one repeat");
        let t = median(times);
        let cpu = median(cpu_times);
        println!(
            "{omega:>8} {t:>12.3} {cpu:>13.3} {:>12} {:>14.3e} {:>9.1}%",
            stats.n_function,
            stats.n_function as f64 / cpu.max(1e-9),
            100.0 * stats.rejection_ratio()
        );
    }

    // the bare right-hand side at a representative state
    let model = point.model_at(1.0).expect("model");
    let mut y: SVector<f64, 21> = point.static_start(1.0).expect("static");
    let mut dy = SVector::<f64, 21>::zeros();
    let n = 2_000_000;
    let t0 = Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        y[20] = i as f64 * 1e-4; // walk the mesh phase so the lookups vary
        model.rhs(i as f64 * 1e-3, &y, &mut dy);
        acc += dy[10];
    }
    let t = t0.elapsed().as_secs_f64();
    println!(
        "bare RHS: {:.3e} evaluations/s (checksum {acc:.3e})",
        n as f64 / t
    );

    if env_or("SWEEP_SKIP", 0) == 1 {
        return;
    }
    let (step, omegas, sweep) = paper_sweep();
    let (t0, c0) = (Instant::now(), process_cpu_seconds());
    let mut samples = 0usize;
    let rows = sweep_gear_train(&point, &omegas, &sweep, GearPoint::paper_settings, |s| {
        samples += s.u.len()
    });
    let t = t0.elapsed().as_secs_f64();
    let cpu = process_cpu_seconds() - c0;
    let rhs: u64 = rows.iter().map(|r| r.rhs_calls).sum();
    let diverged = rows
        .iter()
        .filter(|r| r.regime == geartrain::analysis::classify::Regime::Diverged)
        .count();
    println!(
        "case-B sweep 0.01:2.5:{step}: {} points on {} threads in {t:.1} s ({samples} section samples, {diverged} diverged, \
         {:.3e} RHS calls of the main trajectories); goal <= 60 s, stretch <= 20 s",
        rows.len(),
        rayon::current_num_threads(),
        rhs as f64
    );
    let threads = rayon::current_num_threads() as f64;
    println!(
        "sweep CPU time {cpu:.1} s on {threads} threads: CPU / threads = {:.1} s (the wall time of an idle machine); \
         parallel efficiency {:.0} %",
        cpu / threads,
        100.0 * cpu / (threads * t)
    );
    match peak_memory_mib() {
        Some(m) => println!("peak memory (VmHWM): {m:.1} MiB"),
        None => println!("peak memory: not available on this platform"),
    }
}
