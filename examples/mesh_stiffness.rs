//! The stage-I time-varying mesh stiffness (potential energy, no flash temperature) over one revolution of I1
//! (29 mesh cycles), healthy and with the paper's crack q = 1.0 mm, ν = 70° on one I1 tooth (MODEL.md §4.3, Fig. 3).
//! Prints the mean k_avg, the first-harmonic amplitude k_amp of eq. (38) and the minimum of each curve, and warns
//! about gears whose foundation coefficient P* lies outside the range Sainsot's formula was fitted on (A16).
//!
//! Run: `cargo run --release --example mesh_stiffness -- [OUT.csv]` (default `mesh_stiffness.csv`).
//! Writes OUT.csv with columns `phase,k_healthy,k_cracked` (phase in stage-I mesh cycles, stiffness in N/m).

use geartrain::params::{Crack, GearTrainParams, ThermalMode};
use geartrain::stiffness::TrainStiffness;
use geartrain::stiffness::foundation::SAINSOT_P_RANGE;
use geartrain::tables::build_tables;
use geartrain::valid::ValidParams;
use std::io::Write;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "mesh_stiffness.csv".into());
    let mut params = GearTrainParams::default();
    // The TVMS of Fig. 3 is the potential-energy stiffness alone: no flash-temperature term.
    params.options.thermal_mode = ThermalMode::Off;
    params.crack = Some(Crack::from_mm_deg(1.0, 70.0));

    // With a crack the tables hold the cracked stage I over 29 cycles and the healthy one beside it.
    let params = ValidParams::new(params)?;
    let tables = build_tables(&params)?;
    let cracked = &tables.meshes[0];
    let healthy = tables
        .stage_i_healthy
        .as_ref()
        .ok_or("a cracked parameter set carries the healthy stage-I table")?;

    let mut csv = std::io::BufWriter::new(std::fs::File::create(&out)?);
    writeln!(csv, "phase,k_healthy,k_cracked")?;
    let (mut min_healthy, mut min_cracked) = (f64::INFINITY, f64::INFINITY);
    for (i, row) in cracked.rows().iter().enumerate() {
        let phase = cracked.phase_of_row(i);
        let k_healthy = healthy.sample(phase).k_t; // one-cycle table, periodic lookup
        min_healthy = min_healthy.min(k_healthy);
        min_cracked = min_cracked.min(row.k_t);
        writeln!(csv, "{phase},{k_healthy},{}", row.k_t)?;
    }
    csv.flush()?;

    println!(
        "stage I, one I1 revolution ({} mesh cycles) [N/m]:",
        cracked.cycles
    );
    println!("  {:<28} {:>11} {:>11} {:>11}", "", "k_avg", "k_amp", "min");
    for (name, table, min) in [
        ("healthy", healthy, min_healthy),
        ("cracked q = 1.0 mm, ν = 70°", cracked, min_cracked),
    ] {
        println!(
            "  {name:<28} {:>11.4e} {:>11.4e} {min:>11.4e}",
            table.k_avg, table.k_amp
        );
    }
    println!(
        "  MODEL.md §6: healthy k_avg 3.46e8, k_amp 8.40e7, min 2.11e8; cracked q = 1.0 mm min 1.93e8"
    );

    // Sainsot's foundation formula (MODEL.md §4.2 eq. (6)) is a fit; outside its P* range it is extrapolated.
    let stiffness = TrainStiffness::new(&params)?;
    let (i1, i2) = stiffness.stage_i.foundation_coefficients();
    for (gear, coefficients) in [("I1", Some(i1)), ("I2", i2)] {
        if let Some(c) = coefficients.filter(|c| !c.in_fitted_range()) {
            println!(
                "warning: gear {gear}: foundation P* = {:.2} lies outside Sainsot's fitted range {:.2}–{:.2} \
                 (MODEL.md A16); its foundation compliance is extrapolated",
                c.p, SAINSOT_P_RANGE.0, SAINSOT_P_RANGE.1
            );
        }
    }
    println!("wrote {} rows to {out}", cracked.rows().len());
    Ok(())
}
