//! A small bifurcation diagram of case B over Ω with warm-start continuation (`analysis::sweep::run_sweep`):
//! every point runs 300 mesh periods T_I = 2π/Ω from the final state of the previous Ω and keeps the Poincaré
//! samples u_I(nT_I) of the last 100 periods. (`analysis::gear_sweep::sweep_gear_train` runs the full
//! MODEL.md §5 procedure, 400 + 400 periods and a classified regime per point, on the same sweep machinery.)
//!
//! Run: `cargo run --release --example bifurcation -- [START:STOP:STEP] [OUT.csv]`
//! (defaults `0.5:1.2:0.05`, `bifurcation.csv`). Writes OUT.csv with columns `omega,u` (one row per section point).

use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::sweep::{ParameterRange, PointOutcome, SweepParams, run_sweep};
use geartrain::dynamics::{DynamicsError, Simulator};
use geartrain::params::GearTrainParams;
use geartrain::solver::SolverParams;
use geartrain::tables::build_tables;
use geartrain::valid::ValidParams;
use nalgebra::SVector;
use std::f64::consts::PI;
use std::io::Write;

const S: usize = 21;
/// Index of the mesh phase φ_I [cycles] in the state.
const PHASE: usize = S - 1;
const PERIODS: f64 = 300.0;
const KEPT_PERIODS: f64 = 100.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let range = args.next().unwrap_or_else(|| "0.5:1.2:0.05".into());
    let out = args.next().unwrap_or_else(|| "bifurcation.csv".into());
    let omegas = ParameterRange::parse("omega", &range)?.values("omega")?;

    let params = ValidParams::new(case_params(&GearTrainParams::default(), ReferenceCase::B))?;
    let tables = build_tables(&params)?; // built once, shared by every point
    let simulator = |omega: f64| {
        Simulator::<S>::with_tables(&params, tables.clone(), omega, SolverParams::default())
    };
    // a cold start is the static solution at that Ω (`None` if there is none: the point reports the error)
    let cold = |omega: f64| simulator(omega).ok().map(|sim| *sim.state());
    let point = |omega: f64,
                 start: &Option<SVector<f64, S>>|
     -> Result<(Vec<f64>, SVector<f64, S>), DynamicsError> {
        let mut sim = simulator(omega)?;
        let mut y = start.ok_or(DynamicsError::NoStaticSolution {
            reason: "the cold start of this segment failed",
        })?;
        // Restart the excitation at phase 0 so that τ = nT_I are the section times of this Ω; the vibration
        // (displacements and velocities) is carried over from the previous point.
        y[PHASE] = 0.0;
        sim.reset(0.0, y)?;
        let period = 2.0 * PI / omega;
        let first_kept = PERIODS - KEPT_PERIODS;
        sim.advance_to(first_kept * period)?;
        // sections at τ = nT_I for n = 201 … 300, interpolated from the dense output
        let mut sections = Vec::new();
        sim.advance_sampled(PERIODS * period, 0.0, period, |_, y| sections.push(y[0]))?;
        Ok((sections, *sim.state()))
    };

    let sweep = SweepParams {
        segments: 1, // one continuous continuation; more segments run in parallel, each starting cold
        ..SweepParams::default()
    };
    let mut rows: Vec<(usize, f64, Result<Vec<f64>, DynamicsError>)> = Vec::new();
    run_sweep(
        &omegas,
        &sweep,
        cold,
        |_| 1.0,
        |omega, start| match point(omega, start) {
            Ok((sections, end)) => PointOutcome {
                result: Ok(sections),
                next_start: Some(Some(end)),
            },
            Err(e) => PointOutcome {
                result: Err(e),
                next_start: None, // the next point starts cold
            },
        },
        |finished| rows.push((finished.order, finished.value, finished.result)),
    );
    rows.sort_by_key(|row| row.0);

    let mut csv = std::io::BufWriter::new(std::fs::File::create(&out)?);
    writeln!(csv, "omega,u")?;
    println!(
        "case B, {} values of Ω, {PERIODS} T each, last {KEPT_PERIODS} kept",
        rows.len()
    );
    for (_, omega, result) in &rows {
        match result {
            Ok(sections) => {
                for u in sections {
                    writeln!(csv, "{omega},{u}")?;
                }
                let (lo, hi) = sections
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &u| {
                        (a.min(u), b.max(u))
                    });
                println!("  Ω = {omega:.3}: u_I(nT) in [{lo:.4}, {hi:.4}]");
            }
            Err(e) => println!("  Ω = {omega:.3}: {e}"),
        }
    }
    csv.flush()?;
    println!("wrote {out}");
    Ok(())
}
