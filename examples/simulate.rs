//! One time-domain run of the paper's case B (flash temperature M1, healthy gears) with the library's
//! [`Simulator`]: start from the static solution, integrate 200 mesh periods T_I = 2π/Ω, sample u_I, u̇_I and the
//! dynamic mesh force F_I twenty times per period, and print the integrator's work counters.
//!
//! Run: `cargo run --release --example simulate -- [OMEGA] [OUT.csv]` (defaults Ω = 0.8, `simulate.csv`).
//! Writes OUT.csv with columns `tau,u_I,u_dot_I,F_I` (τ = ω_e t dimensionless, u = x / b_I, F_I in N).

use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::dynamics::Simulator;
use geartrain::params::GearTrainParams;
use geartrain::solver::SolverParams;
use geartrain::valid::ValidParams;
use std::f64::consts::PI;
use std::io::Write;

/// Mesh periods simulated.
const PERIODS: f64 = 200.0;
/// Samples written per mesh period.
const SAMPLES_PER_PERIOD: f64 = 20.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let omega: f64 = args.next().map_or(Ok(0.8), |a| a.parse())?;
    let out = args.next().unwrap_or_else(|| "simulate.csv".into());

    let params = ValidParams::new(case_params(&GearTrainParams::default(), ReferenceCase::B))?;
    // Simulator::<21>: the paper's four planets (state = 10 displacements, 10 velocities, mesh phase φ_I).
    let mut sim = Simulator::<21>::new(&params, omega, SolverParams::default())?;
    let period = 2.0 * PI / omega;

    // advance_sampled interpolates the dense output at τ_k = k·T/20; the mesh force needs the model's outputs
    // at that state, so keep the samples and evaluate them afterwards.
    let mut samples = Vec::new();
    sim.advance_sampled(
        PERIODS * period,
        0.0,
        period / SAMPLES_PER_PERIOD,
        |tau, y| samples.push((tau, *y)),
    )?;

    let mut csv = std::io::BufWriter::new(std::fs::File::create(&out)?);
    writeln!(csv, "tau,u_I,u_dot_I,F_I")?;
    let (mut f_min, mut f_max) = (f64::INFINITY, f64::NEG_INFINITY);
    for (tau, y) in &samples {
        let stage_i = &sim.model().outputs(*tau, y).meshes[0];
        f_min = f_min.min(stage_i.force);
        f_max = f_max.max(stage_i.force);
        writeln!(
            csv,
            "{tau},{},{},{}",
            stage_i.u, stage_i.u_dot, stage_i.force
        )?;
    }
    csv.flush()?;

    let stats = sim.stats();
    println!(
        "case B, Ω = {omega}, τ = 0 … {:.1} ({PERIODS} T_I), ω_e = {:.1} rad/s",
        sim.tau(),
        sim.model().constants().omega_e
    );
    println!(
        "RHS calls {}, accepted steps {}, rejected {}, backlash events {}, phase boundaries {}",
        stats.n_function, stats.n_accepted, stats.n_rejected, stats.n_events, stats.n_boundaries
    );
    println!("F_I range over the run: {f_min:.1} … {f_max:.1} N");
    println!("wrote {} samples to {out}", samples.len());
    Ok(())
}
