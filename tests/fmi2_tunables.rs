//! Tunable physics parameters through the C ABI: `damping_ratio`, `backlash.*`, `te_amplitude.*` and
//! `friction.mu_constant` may be set at a communication point; the change takes effect at the next `fmi2DoStep`,
//! is logged, is part of the FMU state (rollback and serialization), and a value the model rejects fails the step
//! with a message naming it while the last good state stays.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, trajectory, vr};
use geartrain_fmu::fmi2::sys::*;

const H: f64 = 2e-4;

fn running(name: &str) -> Fmu {
    let fmu = Fmu::new(name);
    fmu.initialize();
    trajectory(&fmu, 0.0, H, 5);
    fmu
}

fn events(fmu: &Fmu) -> Vec<String> {
    fmu.log()
        .into_iter()
        .filter(|l| l.status == fmi2Status::fmi2OK)
        .map(|l| l.message)
        .collect()
}

#[test]
fn a_tunable_change_takes_effect_at_the_next_step_and_is_logged() {
    let reference = running("reference");
    let fmu = running("tuned");
    let before = trajectory(&reference, 5.0 * H, H, 1);
    for (name, value) in [
        ("damping_ratio", 0.14),
        ("backlash.II", 4e-6),
        ("te_amplitude.I", 3e-6),
    ] {
        assert_eq!(
            fmu.set_real(&[vr(name)], &[value]),
            fmi2Status::fmi2OK,
            "{name}: {}",
            fmu.last_error()
        );
        assert_eq!(fmu.get_real(&[vr(name)]).unwrap(), [value]);
    }
    fmu.clear_log();
    let after = trajectory(&fmu, 5.0 * H, H, 1);
    assert_ne!(after, before, "the step after the change differs");
    let log = events(&fmu);
    assert!(
        log.iter().any(|m| m.contains("tunable parameters changed")
            && m.contains("damping_ratio = 0.14")
            && m.contains("table rows kept")),
        "{log:?}"
    );
    // A second step logs nothing more: the change was taken up once.
    fmu.clear_log();
    trajectory(&fmu, 6.0 * H, H, 1);
    assert!(events(&fmu).iter().all(|m| !m.contains("tunable")));
}

#[test]
fn a_constant_friction_change_rebuilds_the_tables_and_is_logged() {
    let fmu = Fmu::new("mu");
    assert_eq!(
        fmu.set_integer(&[vr("friction_model")], &[2]),
        fmi2Status::fmi2OK
    );
    fmu.initialize();
    trajectory(&fmu, 0.0, H, 2);
    assert_eq!(
        fmu.set_real(&[vr("friction.mu_constant")], &[0.1]),
        fmi2Status::fmi2OK
    );
    trajectory(&fmu, 2.0 * H, H, 1);
    assert_eq!(fmu.get_real(&[vr("mu_I")]).unwrap(), [0.1]);
    assert!(
        events(&fmu)
            .iter()
            .any(|m| m.contains("friction.mu_constant = 0.1") && m.contains("mesh tables rebuilt")),
        "{:?}",
        fmu.log()
    );
}

#[test]
fn a_tunable_change_is_part_of_the_fmu_state() {
    let fmu = running("source");
    // Saved before the change: restoring it brings the old value back and the old trajectory.
    let untouched = fmu.serialize_state();
    let reference = trajectory(&running("reference"), 5.0 * H, H, 5);
    assert_eq!(
        fmu.set_real(&[vr("damping_ratio"), vr("backlash.I")], &[0.03, 6e-6]),
        fmi2Status::fmi2OK
    );
    // Saved with the change still pending, and again after it was taken up.
    let pending = fmu.serialize_state();
    let tuned = trajectory(&fmu, 5.0 * H, H, 5);
    assert_ne!(tuned, reference);
    let taken_up = {
        let f = Fmu::new("replay");
        assert_eq!(f.restore_serialized(&pending), fmi2Status::fmi2OK);
        assert_eq!(
            trajectory(&f, 5.0 * H, H, 5),
            tuned,
            "pending change survives"
        );
        assert_eq!(f.get_real(&[vr("damping_ratio")]).unwrap(), [0.03]);
        f.serialize_state()
    };
    let continued = trajectory(&fmu, 10.0 * H, H, 5);
    let fresh = Fmu::new("fresh");
    assert_eq!(fresh.restore_serialized(&taken_up), fmi2Status::fmi2OK);
    assert_eq!(
        trajectory(&fresh, 10.0 * H, H, 5),
        continued,
        "applied change survives"
    );
    assert_eq!(fmu.restore_serialized(&untouched), fmi2Status::fmi2OK);
    assert_eq!(fmu.get_real(&[vr("damping_ratio")]).unwrap(), [0.07]);
    assert_eq!(trajectory(&fmu, 5.0 * H, H, 5), reference);
}

#[test]
fn a_rejected_tunable_value_fails_the_step_naming_it_and_keeps_the_state() {
    let fmu = running("rejected");
    let time_before = fmu.get_real(&[vr("tau")]).unwrap();
    // backlash.I is the length scale p and must be > 0 (the parameter range of operating.half_backlash).
    assert_eq!(
        fmu.set_real(&[vr("backlash.I")], &[0.0]),
        fmi2Status::fmi2OK
    );
    assert_eq!(fmu.do_step(5.0 * H, H), fmi2Status::fmi2Error);
    let error = fmu.last_error();
    assert!(
        error.contains("tunable parameters rejected")
            && error.contains("half_backlash[0]")
            && error.contains("= 0")
            && error.contains("(0, 1e-3)"),
        "{error}"
    );
    assert_eq!(fmu.get_real(&[vr("tau")]).unwrap(), time_before);
}

#[test]
fn coupled_modes_take_a_tunable_change_at_the_next_step_and_log_it() {
    // coupling = 2 (speed_torque) and 3 (torque_torque); H is below the port-shaft step limit.
    for coupling in [2, 3] {
        let start = |name: &str| {
            let fmu = Fmu::new(name);
            assert_eq!(
                fmu.set_integer(&[vr("coupling")], &[coupling]),
                fmi2Status::fmi2OK
            );
            fmu.initialize();
            trajectory(&fmu, 0.0, H, 5);
            fmu
        };
        let (reference, fmu) = (start("reference"), start("tuned"));
        let before = trajectory(&reference, 5.0 * H, H, 1);
        assert_eq!(
            fmu.set_real(&[vr("damping_ratio"), vr("backlash.I")], &[0.14, 4e-6]),
            fmi2Status::fmi2OK
        );
        fmu.clear_log();
        let after = trajectory(&fmu, 5.0 * H, H, 1);
        assert_ne!(
            after, before,
            "coupling {coupling}: the step after the change differs"
        );
        assert_eq!(fmu.get_real(&[vr("backlash.I")]).unwrap(), [4e-6]);
        let log = events(&fmu);
        assert!(
            log.iter()
                .any(|m| m.contains("tunable parameters changed")
                    && m.contains("damping_ratio = 0.14")),
            "coupling {coupling}: {log:?}"
        );
    }
}
