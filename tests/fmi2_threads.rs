//! No global state: 8 instances stepping at the same time on 8 threads give exactly the trajectories of the same 8
//! cases run one after the other.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, trajectory, vr};
use geartrain_fmu::fmi2::sys::fmi2Status;

/// Case k: its own excitation frequency and load, so that a mix-up between instances would show.
fn run_case(k: usize) -> Vec<Vec<u64>> {
    let fmu = Fmu::new(&format!("case {k}"));
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(
        fmu.set_real(
            &[vr("Omega"), vr("T_in")],
            &[0.6 + 0.15 * k as f64, 5.0 + k as f64]
        ),
        fmi2Status::fmi2OK
    );
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK, "{:?}", fmu.log());
    trajectory(&fmu, 0.0, 2e-4, 25)
}

#[test]
fn eight_instances_on_eight_threads_equal_a_serial_run() {
    let serial: Vec<_> = (0..8).map(run_case).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8).map(|k| s.spawn(move || run_case(k))).collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("no panic"))
            .collect()
    });
    for k in 0..8 {
        assert_eq!(serial[k], parallel[k], "case {k}");
    }
    // The cases really differ from each other.
    assert_ne!(serial[0], serial[1]);
}
