//! Spectral physics of the train (MODEL.md §7, Fig. 7): in a 2T window of case B the response carries ½ f_I.

use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::spectrum::{
    GEAR_TRAIN_LINES, IdentifiedLine, LineCriteria, Window, amplitude_spectrum, identify_lines,
};
use geartrain::dynamics::Simulator;
use geartrain::params::GearTrainParams;
use geartrain::solver::SolverParams;
use std::f64::consts::TAU;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

/// Transient discarded before the window [mesh periods].
const TRANSIENT_PERIODS: f64 = 200.0;
/// Whole I1 revolutions (29 mesh periods each), so that every line of MODEL.md §5 step 5 falls on a bin.
const WINDOW_PERIODS: f64 = 29.0 * 8.0;
const SAMPLES_PER_PERIOD: f64 = 16.0;

/// The identified MODEL.md §5 lines of u_I for `case` at Ω_I = `omega`.
fn lines(case: ReferenceCase, omega: f64) -> Vec<IdentifiedLine> {
    let params = case_params(&GearTrainParams::default(), case);
    let mut sim = Simulator::<21>::new(&valid(&params), omega, SolverParams::default()).unwrap();
    let period = TAU / omega;
    let dt = period / SAMPLES_PER_PERIOD;
    sim.advance_to(TRANSIENT_PERIODS * period).unwrap();
    let mut u_i = Vec::new();
    let end = (TRANSIENT_PERIODS + WINDOW_PERIODS) * period;
    sim.advance_sampled(end, TRANSIENT_PERIODS * period, dt, |_, y| u_i.push(y[0]))
        .unwrap();
    let spectrum = amplitude_spectrum(&u_i, dt, Window::Hann).unwrap();
    identify_lines(
        &spectrum,
        omega / TAU,
        &GEAR_TRAIN_LINES,
        &LineCriteria::default(),
    )
}

fn line<'a>(lines: &'a [IdentifiedLine], label: &str) -> &'a IdentifiedLine {
    lines
        .iter()
        .find(|l| l.label == label)
        .unwrap_or_else(|| panic!("no line {label}"))
}

#[test]
fn two_t_window_of_case_b_has_half_mesh_frequency() {
    // Ω = 1.08: the Fig. 7 point the paper labels 2T-quasi-periodic with f_I and ½ f_I.
    let spectrum = lines(ReferenceCase::B, 1.08);
    let half = line(&spectrum, "f_I/2");
    println!("f_I/2: {half:?}");
    assert!(half.present, "½ f_I absent at Ω = 1.08: {half:?}");
}

#[test]
fn quasi_periodic_window_of_case_b_has_no_half_mesh_frequency() {
    // Ω = 0.8: the Fig. 7 point the paper labels quasi-periodic, with f_I and f_I − f_II only.
    let spectrum = lines(ReferenceCase::B, 0.8);
    let half = line(&spectrum, "f_I/2");
    println!("f_I/2: {half:?}");
    assert!(!half.present, "½ f_I present at Ω = 0.8: {half:?}");
    assert!(line(&spectrum, "f_I").present, "f_I absent at Ω = 0.8");
}
