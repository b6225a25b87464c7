//! The amplitude spectrum of u_I for case C (flash temperature M1, crack q = 1.0 mm, ν = 70° on one I1 tooth) at
//! one Ω, with the lines of MODEL.md §5 step 5 looked up: the mesh frequencies f_I, f_II, the crack's rotation
//! frequency f_d = f_I/29 and its sidebands f_I ± f_d, and so on. Frequencies are in orders of f_I (f_I = Ω/2π in
//! the dimensionless time τ). A line is "present" by the library's default `LineCriteria` (a local maximum at least 10×
//! the local noise floor, however small against the largest line); the amplitude and prominence show how close the
//! others come.
//!
//! Run: `cargo run --release --example spectrum -- [OMEGA]` (default Ω = 0.6, the chaotic point of Fig. 12 where
//! the paper reports f_I, f_II, f_I − f_II and the fault sidebands f_I ± f_d). Writes nothing.

use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::spectrum::{
    GEAR_TRAIN_LINES, LineCriteria, Window, amplitude_spectrum, identify_lines,
};
use geartrain::dynamics::Simulator;
use geartrain::params::GearTrainParams;
use geartrain::solver::SolverParams;
use geartrain::valid::ValidParams;
use std::f64::consts::PI;

/// Transient discarded before the window [mesh periods].
const TRANSIENT_PERIODS: f64 = 200.0;
/// The window spans whole I1 revolutions (29 mesh periods each) so that f_d and its sidebands fall on bins.
const WINDOW_PERIODS: f64 = 29.0 * 8.0;
const SAMPLES_PER_PERIOD: f64 = 16.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let omega: f64 = std::env::args().nth(1).map_or(Ok(0.6), |a| a.parse())?;
    let params = ValidParams::new(case_params(&GearTrainParams::default(), ReferenceCase::C))?;
    let mut sim = Simulator::<21>::new(&params, omega, SolverParams::default())?;
    let period = 2.0 * PI / omega;
    let dt = period / SAMPLES_PER_PERIOD;

    sim.advance_to(TRANSIENT_PERIODS * period)?;
    let mut u_i = Vec::new();
    let window_end = (TRANSIENT_PERIODS + WINDOW_PERIODS) * period;
    sim.advance_sampled(window_end, TRANSIENT_PERIODS * period, dt, |_, y| {
        u_i.push(y[0])
    })?;

    let spectrum = amplitude_spectrum(&u_i, dt, Window::Hann)?;
    let f_i = omega / (2.0 * PI);
    println!(
        "case C, Ω = {omega}: {} samples of u_I, resolution {:.4} f_I",
        u_i.len(),
        spectrum.resolution / f_i
    );
    println!(
        "  {:<8} {:>9} {:>9} {:>12} {:>10}  present",
        "line", "expected", "found", "amplitude", "prominence"
    );
    for line in identify_lines(&spectrum, f_i, &GEAR_TRAIN_LINES, &LineCriteria::default()) {
        println!(
            "  {:<8} {:>9.4} {:>9.4} {:>12.4e} {:>10.1}  {}",
            line.label,
            line.expected_frequency / f_i,
            line.frequency / f_i,
            line.amplitude,
            line.prominence,
            if line.present { "yes" } else { "no" }
        );
    }
    Ok(())
}
