//! The Poincaré map of one run of case B and the motion classifier's verdict. The map samples (u_I, du_I/dτ) at
//! exact multiples of the mesh period T_I = 2π/Ω from the dense output over periods 401–800 after a 400-period
//! transient (MODEL.md §5 steps 3–4); the classifier combines the spread of the points, the excitation-locked test
//! and, when the orbit does not repeat with the excitation, the largest Lyapunov exponent of a perturbed twin.
//!
//! Run: `cargo run --release --example poincare -- [OMEGA] [OUT.csv]` (defaults Ω = 1.05, `poincare.csv`).
//! Writes OUT.csv with columns `n,u_I,u_dot_I` (section index n, dimensionless displacement and velocity).

use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::operating_point::{PointSettings, StateLayout, run_point};
use geartrain::dynamics::Simulator;
use geartrain::params::GearTrainParams;
use geartrain::solver::SolverParams;
use std::f64::consts::PI;
use std::io::Write;

/// State size of the four-planet train: 10 displacements, 10 velocities, the mesh phase φ_I.
const S: usize = 21;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let omega: f64 = args.next().map_or(Ok(1.05), |a| a.parse())?;
    let out = args.next().unwrap_or_else(|| "poincare.csv".into());

    let params = case_params(&GearTrainParams::default(), ReferenceCase::B);
    // The simulator supplies the model at this Ω and its static solution; run_point integrates it itself.
    let sim = Simulator::<S>::new(&params, omega, SolverParams::default())?;
    let layout = StateLayout::<S> {
        displacement: 0, // u_I
        velocity: 10,    // du_I/dτ
        // distances over the ten displacements and velocities; the ever-growing mesh phase is left out
        weights: std::array::from_fn(|i| if i < S - 1 { 1.0 } else { 0.0 }),
    };
    let settings = PointSettings::paper(2.0 * PI / omega);
    let run = run_point(sim.model(), *sim.state(), &layout, &settings)?;

    let mut csv = std::io::BufWriter::new(std::fs::File::create(&out)?);
    writeln!(csv, "n,u_I,u_dot_I")?;
    for (t, [u, v]) in run.section_times.iter().zip(&run.sections) {
        writeln!(csv, "{},{u},{v}", (t / settings.period).round())?;
    }
    csv.flush()?;

    println!("case B, Ω = {omega}: {} section points", run.sections.len());
    if let Some(c) = &run.classification {
        println!(
            "spread {:.3e}, best recurrence n = {} ({:.3e}), group separation {:.2}, roughness {:.2}",
            c.spread, c.best_recurrence.0, c.best_recurrence.1, c.group_separation, c.roughness
        );
    }
    if let Some(ratio) = run.locked_ratio {
        println!("locked ratio ‖y(800T) − y(400T)‖/‖y‖ = {ratio:.3e}");
    }
    match run.lyapunov {
        Some(l) => println!("largest Lyapunov exponent {l:.3e} per T"),
        None => {
            println!("largest Lyapunov exponent not computed (locked orbit, or the run stopped)")
        }
    }
    if let Some(d) = &run.divergence {
        println!("stopped at τ = {:.1}: {}", d.t, d.reason);
    }
    println!("verdict: {}", run.regime);
    println!("RHS calls of the main trajectory: {}", run.stats.n_function);
    println!("wrote {out}");
    Ok(())
}
