//! `solver.method` through the C ABI: 0 = auto (the default: the classical Runge–Kutta method below
//! |Ω_I| = 0.04, Dormand–Prince above 0.05, the running method kept between, chosen at every communication point),
//! 1 = Dormand–Prince, 2 = the classical Runge–Kutta method, 3 = DOP853; a value outside [0, 3] is refused with a
//! message naming it and the range; a change between steps takes effect at the next one and is part of the FMU
//! state.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, trajectory, vr};
use geartrain_fmu::fmi2::sys::*;

const H: f64 = 2e-4;
const STEPS: usize = 10;
const AUTO: i32 = 0;
const DOPRI5: i32 = 1;
const RK43: i32 = 2;
const DOP853: i32 = 3;

/// An initialised instance at Ω_I = `omega` with `solver.method` = `method` (`None`: not set).
fn instance(method: Option<i32>, omega: f64) -> Fmu {
    let fmu = Fmu::new("method");
    if let Some(method) = method {
        assert_eq!(
            fmu.set_integer(&[vr("solver.method")], &[method]),
            fmi2Status::fmi2OK
        );
    }
    assert_eq!(fmu.set_real(&[vr("Omega")], &[omega]), fmi2Status::fmi2OK);
    fmu.initialize();
    fmu
}

#[test]
fn each_code_runs_its_own_scheme() {
    for omega in [0.05, 1.5] {
        let dopri5 = trajectory(&instance(Some(DOPRI5), omega), 0.0, H, STEPS);
        let rk43 = trajectory(&instance(Some(RK43), omega), 0.0, H, STEPS);
        let dop853 = trajectory(&instance(Some(DOP853), omega), 0.0, H, STEPS);
        assert_ne!(rk43, dopri5, "Ω_I = {omega}");
        assert_ne!(dop853, dopri5, "Ω_I = {omega}");
        assert_ne!(dop853, rk43, "Ω_I = {omega}");
    }
}

#[test]
fn the_default_is_auto_which_runs_rk43_at_low_speed_and_dormand_prince_above() {
    for (omega, scheme) in [
        (0.01, RK43),
        (0.03, RK43),
        (0.06, DOPRI5),
        (0.62, DOPRI5),
        (1.5, DOPRI5),
    ] {
        let default = instance(None, omega);
        assert_eq!(default.get_integer(&[vr("solver.method")]).unwrap(), [AUTO]);
        assert_eq!(
            trajectory(&default, 0.0, H, STEPS),
            trajectory(&instance(Some(scheme), omega), 0.0, H, STEPS),
            "Ω_I = {omega}"
        );
    }
}

/// The trajectory of `fmu` from `t0` over three steps at each (Ω_I, method to set first or `None`) of `legs` in
/// turn. A method set between steps continues the integration (step size and controller memory kept), as the
/// automatic choice does.
fn legs(fmu: &Fmu, t0: f64, legs: &[(f64, Option<i32>)]) -> Vec<Vec<u64>> {
    let mut out = Vec::new();
    for (k, &(omega, method)) in legs.iter().enumerate() {
        if let Some(method) = method {
            assert_eq!(
                fmu.set_integer(&[vr("solver.method")], &[method]),
                fmi2Status::fmi2OK
            );
        }
        assert_eq!(fmu.set_real(&[vr("Omega")], &[omega]), fmi2Status::fmi2OK);
        out.extend(trajectory(fmu, t0 + 3.0 * k as f64 * H, H, 3));
    }
    out
}

#[test]
fn auto_chooses_again_at_each_communication_point_with_a_hysteresis_band() {
    // up: 0.01 (rk43), 0.045 inside the band (rk43 kept), 0.3 (Dormand–Prince), 0.045 (Dormand–Prince kept)
    let speeds = [0.01, 0.045, 0.3, 0.045];
    let auto = legs(&instance(None, 0.01), 0.0, &speeds.map(|w| (w, None)));
    let by_hand = legs(
        &instance(Some(RK43), 0.01),
        0.0,
        &[
            (0.01, None),
            (0.045, None),
            (0.3, Some(DOPRI5)),
            (0.045, None),
        ],
    );
    assert_eq!(auto, by_hand);
    // the band is real: a run that switched at 0.045 would differ
    let switched_early = legs(
        &instance(Some(RK43), 0.01),
        0.0,
        &[
            (0.01, None),
            (0.045, Some(DOPRI5)),
            (0.3, None),
            (0.045, None),
        ],
    );
    assert_ne!(auto, switched_early);
}

#[test]
fn a_state_saved_under_auto_restores_auto() {
    let fmu = instance(None, 0.01);
    trajectory(&fmu, 0.0, H, 3);
    let saved = fmu.serialize_state();
    let after = legs(&fmu, 3.0 * H, &[(0.01, None), (0.3, None)]);
    let restored = instance(Some(DOP853), 1.5);
    assert_eq!(restored.restore_serialized(&saved), fmi2Status::fmi2OK);
    assert_eq!(
        restored.get_integer(&[vr("solver.method")]).unwrap(),
        [AUTO]
    );
    assert_eq!(
        legs(&restored, 3.0 * H, &[(0.01, None), (0.3, None)]),
        after
    );
}

#[test]
fn a_method_outside_the_codes_is_refused_and_named() {
    let fmu = Fmu::new("bad method");
    for bad in [4, -1] {
        assert_eq!(
            fmu.set_integer(&[vr("solver.method")], &[bad]),
            fmi2Status::fmi2Error
        );
        let error = fmu.last_error();
        assert!(
            error.contains(&format!("solver.method = {bad}")) && error.contains("[0, 3]"),
            "{error}"
        );
    }
    // the refused values left the default
    fmu.initialize();
    assert_eq!(fmu.get_integer(&[vr("solver.method")]).unwrap(), [AUTO]);
    trajectory(&fmu, 0.0, H, 1);
}

#[test]
fn a_method_set_between_steps_takes_effect_at_the_next_step_and_is_saved_with_the_state() {
    let reference = instance(Some(DOPRI5), 1.5);
    let switched = instance(Some(DOPRI5), 1.5);
    assert_eq!(
        trajectory(&switched, 0.0, H, 3),
        trajectory(&reference, 0.0, H, 3)
    );
    assert_eq!(
        switched.set_integer(&[vr("solver.method")], &[RK43]),
        fmi2Status::fmi2OK,
        "{}",
        switched.last_error()
    );
    assert_eq!(
        switched.get_integer(&[vr("solver.method")]).unwrap(),
        [RK43]
    );
    let saved = switched.serialize_state();
    let after = trajectory(&switched, 3.0 * H, H, 3);
    assert_ne!(after, trajectory(&reference, 3.0 * H, H, 3));
    // restored into an instance that runs Dormand–Prince, the state continues with rk43, bit for bit
    let restored = instance(Some(DOPRI5), 1.5);
    assert_eq!(restored.restore_serialized(&saved), fmi2Status::fmi2OK);
    assert_eq!(
        restored.get_integer(&[vr("solver.method")]).unwrap(),
        [RK43]
    );
    assert_eq!(trajectory(&restored, 3.0 * H, H, 3), after);
}
