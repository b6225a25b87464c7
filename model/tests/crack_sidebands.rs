//! The crack's signature in the dynamics (MODEL.md §7, Fig. 12 and the Fig. 10 trend; A13): the cracked I1 tooth
//! lowers the stage-I stiffness once per I1 revolution, so the spectrum of u_I in case C carries the fault
//! sidebands f_I ± f_d (f_d = f_I / z_I1), and the healthy case B does not.
//!
//! Why the spectral test is posed the way it is:
//! * The window spans 80 whole I1 revolutions (2320 T_I). Then f_I, f_I ± f_d and every harmonic of the planetary
//!   mesh frequency f_sp = (7/80) f_I fall exactly on a bin, where the Hann window leaks nothing beyond ±1 bin.
//!   The resolution f_I/2320 = f_d/80 is far finer than f_d/2.
//! * Case B is excitation-locked at both Ω used here (its motion repeats every 400 T_I, MODEL.md §5 step 6), so
//!   its spectrum is a pure line spectrum at multiples of f_I/400. None of those lines of order below ~30 in
//!   (f_I, f_II, f_sp) lies on f_I ± f_d; the nearest strong one is 11 f_sp = 0.9625 f_I, 7/2320 f_I (7 bins)
//!   below f_I − f_d. A shorter window (8 revolutions: 0.7 bin apart) smears that line onto f_I − f_d, which is
//!   what made an earlier comparison at Ω = 0.6 read 8.3e-4 (C) against 3.7e-4 (B).
//! * The sidebands are weak by the physics, not by a defect: the crack's once-per-revolution stiffness component
//!   (2.1e6 N/m) is 0.6 % of k_avg, and the f_I line is mostly driven by the 2 μm transmission error. So no
//!   fraction-of-the-largest-line rule can detect them; a line is the library's presence rule, a local maximum
//!   standing 20 dB (10×) above the median of its ±20 neighbouring bins (its own ±2 leakage bins left out).

use geartrain::analysis::cases::case_params;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::spectrum::{
    GEAR_TRAIN_LINES, IdentifiedLine, LineCriteria, Window, amplitude_spectrum, identify_lines,
};
use geartrain::dynamics::Simulator;
use geartrain::params::{GearTrainParams, ThermalMode};
use geartrain::solver::SolverParams;
use geartrain::stiffness::TrainStiffness;
use std::f64::consts::TAU;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

/// Teeth of the cracked input gear I1: the stage-I table of a cracked train spans this many mesh cycles.
const Z_I1: f64 = 29.0;
/// Transient discarded before the window [mesh periods T_I].
const TRANSIENT_PERIODS: f64 = 200.0;
/// 80 I1 revolutions: f_I ± f_d and every harmonic of f_sp on a bin (see the module comment).
const WINDOW_PERIODS: f64 = Z_I1 * 80.0;
const SAMPLES_PER_PERIOD: usize = 16;
/// Period of the healthy train's excitation [T_I] (MODEL.md §5 step 6).
const EXCITATION_PERIODS: usize = 400;

/// "Not a line" in case B: below the library's own presence threshold (3× the local floor) …
const ABSENT_PROMINENCE: f64 = 3.0;
/// … and at least 20 dB below the same bin in case C.
const ABSENT_BELOW_CRACKED: f64 = 0.1;

/// The spectrum of u_I at Ω_I = `omega` for `case`, and the excitation-locked ratio
/// max |u_I(τ) − u_I(τ − 400 T)| / max |u_I| over the window.
struct Response {
    lines: Vec<IdentifiedLine>,
    locked_ratio: f64,
}

fn response(case: ReferenceCase, omega: f64) -> Response {
    let params = case_params(&GearTrainParams::default(), case);
    let mut sim = Simulator::<21>::new(&valid(&params), omega, SolverParams::default()).unwrap();
    let period = TAU / omega;
    let dt = period / SAMPLES_PER_PERIOD as f64;
    let start = TRANSIENT_PERIODS * period;
    sim.advance_to(start).unwrap();
    let mut u_i = Vec::new();
    sim.advance_sampled(start + WINDOW_PERIODS * period, start, dt, |_, y| {
        u_i.push(y[0])
    })
    .unwrap();
    let lag = EXCITATION_PERIODS * SAMPLES_PER_PERIOD;
    let largest = u_i.iter().fold(0.0f64, |m, u| m.max(u.abs()));
    let drift = (lag..u_i.len())
        .map(|i| (u_i[i] - u_i[i - lag]).abs())
        .fold(0.0, f64::max);
    let spectrum = amplitude_spectrum(&u_i, dt, Window::Hann).unwrap();
    Response {
        lines: identify_lines(
            &spectrum,
            omega / TAU,
            &GEAR_TRAIN_LINES,
            &LineCriteria::on_bin(),
        ),
        locked_ratio: drift / largest,
    }
}

fn line<'a>(r: &'a Response, label: &str) -> &'a IdentifiedLine {
    r.lines
        .iter()
        .find(|l| l.label == label)
        .unwrap_or_else(|| panic!("no line {label}"))
}

/// Case C has both sidebands as lines, case B has neither (criteria in the constants above).
fn assert_sidebands_only_with_crack(omega: f64) {
    let healthy = response(ReferenceCase::B, omega);
    let cracked = response(ReferenceCase::C, omega);
    // The premise of a clean line spectrum: MODEL.md §13 measured 1e-6…1e-4 in every regular window.
    assert!(
        healthy.locked_ratio < 1e-3,
        "Ω = {omega}: case B is not excitation-locked (ratio {:.2e}); the test needs a regular window",
        healthy.locked_ratio
    );
    let f_i = line(&cracked, "f_I").amplitude;
    for label in ["f_I-f_d", "f_I+f_d"] {
        let c = line(&cracked, label);
        let b = line(&healthy, label);
        println!(
            "Ω = {omega} {label}: C {:.3e} (×{:.0} floor, {:.2e} of f_I), B {:.3e} (×{:.2} floor), \
             B locked ratio {:.1e}",
            c.amplitude,
            c.prominence,
            c.amplitude / f_i,
            b.amplitude,
            b.prominence,
            healthy.locked_ratio
        );
        assert!(
            c.present,
            "Ω = {omega}: {label} is not a line in case C: {c:?}"
        );
        assert!(
            b.prominence < ABSENT_PROMINENCE,
            "Ω = {omega}: {label} stands out in case B: {b:?}"
        );
        assert!(
            b.amplitude <= ABSENT_BELOW_CRACKED * c.amplitude,
            "Ω = {omega}: {label} in case B ({:.3e}) is not 20 dB below case C ({:.3e})",
            b.amplitude,
            c.amplitude
        );
    }
}

// Measured (`cargo test --release --test crack_sidebands -- --nocapture`): Ω = 0.6, f_I − f_d: C 8.9e-4
// (×662 its floor, 4.8e-3 of f_I), B 5.7e-8 (×0.78 floor); f_I + f_d: C 8.9e-4 (×521), B 7.0e-8 (×0.93); case B
// locked ratio 2.3e-5. With the Δk_crack term removed from the model, case C still shows 2.0e-6 (×38 floor) here:
// the crack also changes the load sharing and hence the friction columns; the Δk term is 450× stronger.
#[test]
fn fig_12_point_has_fault_sidebands_only_with_the_crack() {
    // Ω = 0.6: the Fig. 12 point where the paper shows f_I ± f_d for case C.
    assert_sidebands_only_with_crack(0.6);
}

// Measured (same command): Ω = 1.95, f_I − f_d: C 1.6e-4 (×156 floor, 3.4e-4 of f_I), B 8.6e-8 (×1.6);
// f_I + f_d: C 1.3e-4 (×99), B 4.2e-8 (×0.15); case B locked ratio 1.8e-5.
#[test]
fn experiment_speed_has_fault_sidebands_only_with_the_crack() {
    // Ω = 1.95: motor 40 Hz, f_I = 1160 Hz (MODEL.md §6), the speed of the Figs 9–10 spectra.
    assert_sidebands_only_with_crack(1.95);
}

/// The crack reaches the equations: the stage-I stiffness the dynamics uses differs between case C and case B
/// only while the cracked tooth is in mesh (ε_I = 1.749 cycles from φ_I = 0 of every revolution), by a
/// reduction that deepens towards the tooth tip, the same in every revolution; and without flash temperature the
/// reduction at the tip is the MODEL.md §6 worst-position ratio.
#[test]
fn crack_lowers_the_stage_i_stiffness_once_per_revolution() {
    let base = GearTrainParams::default();
    let model_of = |params: &GearTrainParams| {
        Simulator::<21>::new(&valid(params), 1.0, SolverParams::default())
            .unwrap()
            .model()
            .clone()
    };
    let cracked = model_of(&case_params(&base, ReferenceCase::C));
    let healthy = model_of(&case_params(&base, ReferenceCase::B));
    let table = &cracked.tables().meshes[0];
    assert_eq!(table.cycles as f64, Z_I1, "one I1 revolution");
    let contact_ratio = table.contact_ratio;
    let delta = |phi: f64| cracked.stiffness_at(phi)[0] - healthy.stiffness_at(phi)[0];
    let per_cycle = 50;
    let mut previous = 0.0;
    let mut deepening = true;
    for i in 0..(Z_I1 as usize * per_cycle) {
        let phi = (i as f64 + 0.5) / per_cycle as f64;
        let d = delta(phi);
        for revolution in [1.0, 7.0, 400.0] {
            let later = delta(phi + revolution * Z_I1);
            // equal up to the round-off of the phase lookup
            assert!(
                (d - later).abs() <= 1e-9 * table.k_avg,
                "φ = {phi}: Δk {d:e} but {later:e} {revolution} revolutions later"
            );
        }
        if phi < contact_ratio {
            assert!(
                d < 0.0,
                "φ = {phi}: the cracked tooth in mesh must soften ({d:e})"
            );
            deepening &= d <= previous;
            previous = d;
        } else {
            assert_eq!(d, 0.0, "φ = {phi}: the cracked tooth is out of mesh");
        }
    }
    assert!(deepening, "the reduction must grow towards the tooth tip");

    // Depth, without flash temperature (k_sum = k_t, so Δk is exactly the cracked pair's loss).
    let mut no_flash = case_params(&base, ReferenceCase::C);
    no_flash.options.thermal_mode = ThermalMode::Off;
    let mut no_flash_healthy = no_flash.clone();
    no_flash_healthy.crack = None;
    let (c, h) = (model_of(&no_flash), model_of(&no_flash_healthy));
    let tip = contact_ratio - 1e-6;
    let loss = h.stiffness_at(tip)[0] - c.stiffness_at(tip)[0];
    let stage_i = TrainStiffness::new(&valid(&no_flash)).unwrap().stage_i;
    let pair_at_tip = stage_i.pair_stiffness(stage_i.mesh.s_end, false);
    let ratio = 1.0 - loss / pair_at_tip;
    println!(
        "deepest Δk with flash {:.3e} N/m; tip ratio without flash {ratio:.4}",
        delta(tip)
    );
    // MODEL.md §6: q = 1.0 mm, worst-position pair stiffness ×0.745 (1 %, as tests/crack.rs). Measured 0.7430;
    // with flash (case C − case B) the deepest Δk is −3.99e7 N/m, at the tip.
    assert!(((ratio - 0.745) / 0.745).abs() < 0.01, "tip ratio {ratio}");
}
