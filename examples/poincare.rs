//! The Poincaré map of one run of case B and the motion classifier's verdict. The map samples (u_I, du_I/dτ) at
//! exact multiples of the mesh period T_I = 2π/Ω from the dense output over periods 401–800 after a 400-period
//! transient (MODEL.md §5 steps 3–4); the classifier combines the spread of the points, the excitation-locked test
//! and, when the orbit does not repeat with the excitation, the largest Lyapunov exponent of a perturbed twin.
//!
//! Run: `cargo run --release --example poincare -- [OMEGA] [OUT.csv]` (defaults Ω = 1.05, `poincare.csv`).
//! Writes OUT.csv with columns `n,u_I,u_dot_I` (section index n, dimensionless displacement and velocity).

use geartrain::analysis::cases::case_params;
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::params::GearTrainParams;
use geartrain::valid::ValidParams;
use std::io::Write;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let omega: f64 = args.next().map_or(Ok(1.05), |a| a.parse())?;
    let out = args.next().unwrap_or_else(|| "poincare.csv".into());

    let params = ValidParams::new(case_params(&GearTrainParams::default(), ReferenceCase::B))?;
    // GearPoint binds the four-planet model to the operating-point runner: section on (u_I, du_I/dτ), the mesh
    // phase left out of the distances, start from the static solution.
    let point = GearPoint::new(&params)?;
    let settings = GearPoint::paper_settings(omega); // T_I = 2π/Ω, 400 + 400 periods
    let run = point.run_from_static(omega, &settings)?;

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
