//! The cost of the drivetrain ports (MODEL.md §14), side by side in one run: CPU time per `fmi2DoStep` of
//! `coupling = speed_torque` against `prescribed` at the same operating point (the rig's motor at 40 Hz: prescribed
//! with `excitation_input = shaft_speed`, `w_in` = 80π rad/s; speed_torque with the flange held at that speed;
//! T_out = 265 N m; 0.2 s at the 1e-4 s communication step, every Real output read per step), medians of alternating
//! runs; and, from the speed_torque run's flange outputs, the mean efficiency ∫P_out / ∫P_in over 0.05–0.2 s and the
//! flange speed ratio against the kinematic ratio.
//!
//! `cargo bench --bench ports` (harness = false: prints medians and ratios).

use geartrain_fmu::fmi2::description::{
    Causality, GUID, Kind, VARIABLES, VR_COUPLING, VR_EXCITATION_INPUT, VR_W_IN,
};
use geartrain_fmu::fmi2::exports::*;
use geartrain_fmu::fmi2::sys::*;
use std::ffi::CString;
use std::hint::black_box;

#[path = "../model/benches/common/cpu_time.rs"]
mod cpu_time;
use cpu_time::thread_cpu_seconds as cpu_seconds;

const H: f64 = 1e-4;
const STEPS: usize = 2000;
const RUN_IN: usize = 500;
const SPEED: f64 = 80.0 * std::f64::consts::PI;

fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap()
        .value_reference
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// One run; returns the CPU seconds of the stepping loop and (efficiency, speed ratio) from the flange outputs.
fn run(coupling: i32) -> (f64, f64, f64) {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let (name, guid) = (CString::new("bench").unwrap(), CString::new(GUID).unwrap());
    let outputs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind == Kind::Real)
        .map(|v| v.value_reference)
        .collect();
    let slot = |n: &str| outputs.iter().position(|&v| v == vr(n)).unwrap();
    // phi, w, tau of the input flange, then of the output flange (the facade's output order).
    let flange: Vec<usize> = geartrain::cosim::GLOBAL_OUTPUTS
        .iter()
        .filter(|n| n.contains("_shaft."))
        .map(|n| slot(n))
        .collect();
    let mut values = vec![0.0; outputs.len()];
    let (mut work_in, mut work_out, mut phi0) = (0.0, 0.0, [0.0; 2]);
    let seconds;
    unsafe {
        let c = fmi2_instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        let (ints, int_values) = ([VR_COUPLING, VR_EXCITATION_INPUT], [coupling, 2]);
        assert_eq!(
            fmi2_set_integer(c, ints.as_ptr(), 2, int_values.as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmi2_set_real(c, [VR_W_IN].as_ptr(), 1, [SPEED].as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmi2_setup_experiment(c, 1, 1e-6, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2_enter_initialization_mode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(c), fmi2Status::fmi2OK);
        let start = cpu_seconds();
        for k in 0..STEPS {
            assert_eq!(
                fmi2_set_real(c, [VR_W_IN].as_ptr(), 1, [SPEED].as_ptr()),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2_do_step(c, k as f64 * H, H, 1), fmi2Status::fmi2OK);
            assert_eq!(
                fmi2_get_real(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()),
                fmi2Status::fmi2OK
            );
            black_box(&values);
            if k + 1 == RUN_IN {
                phi0 = [values[flange[0]], values[flange[3]]];
            } else if k + 1 > RUN_IN {
                work_in += values[flange[1]] * values[flange[2]] * H;
                work_out += values[flange[4]] * values[flange[5]] * H;
            }
        }
        seconds = cpu_seconds() - start;
        fmi2_free_instance(c);
    }
    let ratio = (values[flange[0]] - phi0[0]) / (values[flange[3]] - phi0[1]);
    (seconds, work_out / work_in, ratio)
}

fn main() {
    let kinematic = (100.0 / 29.0) * (90.0 / 36.0) * (1.0 + 100.0 / 28.0);
    let repetitions = 5;
    println!(
        "ports: {STEPS} communication steps of {H} s ({} s simulated), motor 40 Hz (w_in = {SPEED:.4} rad/s), T_out = 265 N m",
        STEPS as f64 * H
    );
    let (mut prescribed, mut coupled) = (Vec::new(), Vec::new());
    let mut figures = (0.0, 0.0);
    for _ in 0..repetitions {
        prescribed.push(run(1).0);
        let (t, efficiency, ratio) = run(2);
        coupled.push(t);
        figures = (efficiency, ratio);
    }
    let (p, s) = (median(prescribed), median(coupled));
    println!(
        "  prescribed:   median {:.2} us per fmi2DoStep ({:.1} ms per run, {repetitions} runs)",
        p / STEPS as f64 * 1e6,
        p * 1e3
    );
    println!(
        "  speed_torque: median {:.2} us per fmi2DoStep ({:.1} ms per run, {repetitions} runs)",
        s / STEPS as f64 * 1e6,
        s * 1e3
    );
    println!("  speed_torque / prescribed: {:.3}", s / p);
    println!(
        "  speed_torque efficiency (sum of P_out / sum of P_in at the communication points, 0.05-0.2 s): {:.5}",
        figures.0
    );
    println!(
        "  speed_torque flange speed ratio {:.6} vs kinematic {kinematic:.6} (relative {:+.2e})",
        figures.1,
        figures.1 / kinematic - 1.0
    );
}
