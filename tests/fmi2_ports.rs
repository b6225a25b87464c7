//! The drivetrain ports through the C ABI (MODEL.md §14): the declared `dependencies` of every output against what
//! setting each input really changes before the next `fmi2DoStep` (at communication points and in initialisation
//! mode, in every coupling mode), and the bad input of the ports (unknown coupling, shaft parameters ≤ 0 or not
//! finite, a NaN flange input, a communication step too large for the port shafts).

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi_build as model_description;

use fmi2_support::{Fmu, vr};
use geartrain_fmu::fmi2::description::{Causality, Kind, VARIABLES};
use geartrain_fmu::fmi2::exports::{fmi2_free_fmu_state, fmi2_get_fmu_state, fmi2_set_fmu_state};
use geartrain_fmu::fmi2::sys::{fmi2FMUstate, fmi2Status};
use std::collections::{BTreeMap, BTreeSet};

const MODES: [(i32, &str); 3] = [(1, "prescribed"), (2, "speed_torque"), (3, "torque_torque")];

/// Declared dependencies per output name: (Outputs, InitialUnknowns), as sets of known names.
fn declared() -> BTreeMap<&'static str, (BTreeSet<String>, BTreeSet<String>)> {
    let xml = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ))
    .unwrap();
    let md = model_description::parse(&xml).unwrap();
    let by_index = |i: usize| md.model_variables.variables[i - 1].name.clone();
    let deps = |u: &model_description::Unknown| -> BTreeSet<String> {
        u.dependencies
            .as_deref()
            .expect("every unknown declares its dependencies")
            .split_whitespace()
            .map(|i| by_index(i.parse().unwrap()))
            .collect()
    };
    let mut out = BTreeMap::new();
    for v in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        let find = |list: &Option<model_description::UnknownList>| {
            list.iter()
                .flat_map(|l| &l.unknowns)
                .find(|u| by_index(u.index) == v.name)
                .map(deps)
                .unwrap_or_else(|| panic!("{} is not listed", v.name))
        };
        out.insert(
            v.name,
            (
                find(&md.model_structure.outputs),
                find(&md.model_structure.initial_unknowns),
            ),
        );
    }
    out
}

/// Every output's value as bits, by name.
fn read_outputs(fmu: &Fmu) -> BTreeMap<&'static str, u64> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| {
            let bits = if v.kind == Kind::Real {
                fmu.get_real(&[v.value_reference]).unwrap()[0].to_bits()
            } else {
                fmu.get_integer(&[v.value_reference]).unwrap()[0] as u64
            };
            (v.name, bits)
        })
        .collect()
}

/// A changed, admissible value of input `name`.
fn changed_input(name: &str) -> f64 {
    match name {
        "T_in" => 9.0,
        "T_out" => 300.0,
        "Omega" => 1.2,
        "w_in" => 200.0,
        "crack.length" => 1e-4,
        "crack.angle" => 1.0,
        "T_oil" => 353.15,
        _ => unreachable!("{name}"),
    }
}

fn inputs() -> Vec<&'static str> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name)
        .collect()
}

fn started(coupling: i32) -> Fmu {
    let fmu = Fmu::new("ports");
    assert_eq!(
        fmu.set_integer(&[vr("coupling")], &[coupling]),
        fmi2Status::fmi2OK
    );
    fmu
}

/// Which outputs change when each input is set, (a) at a communication point before the next step, (b) in
/// initialisation mode; every change must be declared, and at communication points the union over the modes must
/// be exactly what is declared.
#[test]
fn declared_dependencies_are_what_the_fmu_does() {
    let declared = declared();
    let mut union: BTreeMap<&str, BTreeSet<String>> = BTreeMap::new();
    for (coupling, mode) in MODES {
        // (a) At a communication point, after two steps.
        let fmu = started(coupling);
        fmu.initialize();
        for k in 0..2 {
            assert_eq!(fmu.do_step(k as f64 * 1e-4, 1e-4), fmi2Status::fmi2OK);
        }
        for input in inputs() {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            unsafe { assert_eq!(fmi2_get_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK) };
            let before = read_outputs(&fmu);
            let value = changed_input(input);
            assert_eq!(fmu.set_real(&[vr(input)], &[value]), fmi2Status::fmi2OK);
            let after = read_outputs(&fmu);
            for (name, bits) in &after {
                if before[name] != *bits {
                    assert!(
                        declared[name].0.contains(input),
                        "{mode}: setting {input} changes {name} before the next step, but <Outputs> does not \
                         declare it"
                    );
                    union.entry(name).or_default().insert(input.to_string());
                }
            }
            if mode == "speed_torque" && input == "w_in" {
                // The input flange follows the set speed at once.
                assert_eq!(fmu.get_real(&[vr("input_shaft.w")]).unwrap()[0], value);
            }
            unsafe {
                assert_eq!(fmi2_set_fmu_state(fmu.c, state), fmi2Status::fmi2OK);
                assert_eq!(fmi2_free_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK);
            }
            assert_eq!(read_outputs(&fmu), before, "restored");
        }
        // (b) In initialisation mode (the start values follow the inputs through the static solution).
        let fmu = started(coupling);
        assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
        assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
        for input in inputs() {
            let before = read_outputs(&fmu);
            let original = fmu.get_real(&[vr(input)]).unwrap()[0];
            assert_eq!(
                fmu.set_real(&[vr(input)], &[changed_input(input)]),
                fmi2Status::fmi2OK
            );
            for (name, bits) in read_outputs(&fmu) {
                if before[name] != bits {
                    assert!(
                        declared[name].1.contains(input),
                        "{mode}: in initialisation mode {input} changes {name}, but <InitialUnknowns> does not \
                         declare it"
                    );
                }
            }
            assert_eq!(fmu.set_real(&[vr(input)], &[original]), fmi2Status::fmi2OK);
        }
    }
    for (name, (outputs, _)) in &declared {
        let seen = union.get(name).cloned().unwrap_or_default();
        assert_eq!(
            &seen, outputs,
            "{name}: <Outputs> declares {outputs:?}, the FMU shows {seen:?} over all modes"
        );
    }
}

/// Unknown coupling value, shaft stiffness or damping ≤ 0 or not finite: fmi2Error naming variable, value and
/// range; the stored value stays.
#[test]
fn bad_port_parameters_are_rejected() {
    let fmu = Fmu::new("bad");
    assert_eq!(
        fmu.set_integer(&[vr("coupling")], &[4]),
        fmi2Status::fmi2Error
    );
    let e = fmu.last_error();
    assert!(e.contains("coupling = 4") && e.contains("[1, 3]"), "{e}");
    for name in [
        "input_shaft.stiffness",
        "input_shaft.damping",
        "output_shaft.stiffness",
        "output_shaft.damping",
    ] {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(
                fmu.set_real(&[vr(name)], &[bad]),
                fmi2Status::fmi2Error,
                "{name} = {bad}"
            );
            let e = fmu.last_error();
            assert!(e.contains(&format!("{name} = {bad}")), "{e}");
            assert!(
                e.contains("(0, inf)") || e.contains("not a finite number"),
                "{e}"
            );
        }
    }
    // Nothing was stored: the instance initialises with the defaults and reports them.
    fmu.initialize();
    let k = fmu.get_real(&[vr("input_shaft.stiffness")]).unwrap()[0];
    assert!((k - 777.846257980165).abs() < 1e-9, "{k}");
    assert_eq!(fmu.get_integer(&[vr("coupling")]).unwrap()[0], 1);
}

/// A NaN speed or torque at a flange: fmi2Error naming it, and the run continues exactly as without the attempt.
#[test]
fn nan_flange_inputs_change_nothing() {
    for (coupling, mode) in &MODES[1..] {
        let reference = started(*coupling);
        reference.initialize();
        let fmu = started(*coupling);
        fmu.initialize();
        for input in ["w_in", "T_in", "T_out"] {
            assert_eq!(
                fmu.set_real(&[vr(input)], &[f64::NAN]),
                fmi2Status::fmi2Error,
                "{mode}"
            );
            let e = fmu.last_error();
            assert!(
                e.contains(&format!("{input} = NaN")) && e.contains("allowed range"),
                "{e}"
            );
        }
        for k in 0..3 {
            let t = k as f64 * 1e-4;
            assert_eq!(fmu.do_step(t, 1e-4), fmi2Status::fmi2OK);
            assert_eq!(reference.do_step(t, 1e-4), fmi2Status::fmi2OK);
        }
        assert_eq!(read_outputs(&fmu), read_outputs(&reference), "{mode}");
    }
}

/// A drive can reverse: in `speed_torque` a negative `w_in` (as a master passes from standstill, or a reversing
/// drive) is a legal input, at the start and during the run, and the train follows it; in `prescribed` the paper's
/// model turns forward only and a negative `w_in` is fmi2Error naming the value and the range.
#[test]
fn speed_torque_takes_a_speed_of_either_sign() {
    let fmu = started(2);
    assert_eq!(fmu.set_real(&[vr("w_in")], &[-0.0127]), fmi2Status::fmi2OK);
    fmu.initialize();
    let h = 1e-4;
    for k in 0..50 {
        let w = -0.0127 - 20.0 * k as f64 / 50.0;
        assert_eq!(fmu.set_real(&[vr("w_in")], &[w]), fmi2Status::fmi2OK);
        assert_eq!(fmu.do_step(k as f64 * h, h), fmi2Status::fmi2OK, "{w}");
    }
    let v = fmu
        .get_real(&[vr("input_shaft.w"), vr("output_shaft.w")])
        .unwrap();
    assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
    assert!(v[0] < -19.0 && v[1] < 0.0, "the train reverses: {v:?}");

    let prescribed = started(1);
    prescribed.initialize();
    // The input is checked where it is applied: at the next step.
    assert_eq!(
        prescribed.set_real(&[vr("w_in")], &[-1.0]),
        fmi2Status::fmi2OK
    );
    assert_eq!(prescribed.do_step(0.0, 1e-4), fmi2Status::fmi2Error);
    let e = prescribed.last_error();
    assert!(e.contains("`w_in` = -1") && e.contains("[0, inf)"), "{e}");
}

/// A communication step longer than a tenth of the input-shaft mode's period (MODEL.md §14.7) is discarded with
/// the reason; the last good state stays, and a shorter step from there continues.
#[test]
fn too_long_a_step_for_the_port_shafts_is_discarded() {
    let fmu = started(2);
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2Status::fmi2OK);
    let before = read_outputs(&fmu);
    fmu.clear_log();
    assert_eq!(fmu.do_step(1e-3, 0.01), fmi2Status::fmi2Discard);
    let log = fmu.log();
    let reason = log
        .iter()
        .find(|l| l.status == fmi2Status::fmi2Discard)
        .map(|l| l.message.clone())
        .unwrap_or_default();
    assert!(
        reason.contains("communication step") && reason.contains("port-shaft mode"),
        "{reason}"
    );
    assert_eq!(fmu.last_successful_time(), 1e-3);
    assert_eq!(read_outputs(&fmu), before, "the last good state is kept");
    // In prescribed mode the same step is fine.
    let prescribed = started(1);
    prescribed.initialize();
    assert_eq!(prescribed.do_step(0.0, 0.01), fmi2Status::fmi2OK);
}

/// In every mode the flange outputs satisfy the kinematics they describe (prescribed: nominal; coupled: the
/// angle lag is the shaft twists), and power flows in at the input and out at the output.
#[test]
fn flange_outputs_in_every_mode() {
    let ratio = (100.0 / 29.0) * (90.0 / 36.0) * (1.0 + 100.0 / 28.0);
    for (coupling, mode) in MODES {
        let fmu = started(coupling);
        fmu.initialize();
        let names = ["input_shaft.phi", "input_shaft.w", "input_shaft.tau"];
        let outs = ["output_shaft.phi", "output_shaft.w", "output_shaft.tau"];
        let h = 1e-4;
        for k in 0..200 {
            assert_eq!(fmu.do_step(k as f64 * h, h), fmi2Status::fmi2OK, "{mode}");
        }
        let vrs: Vec<u32> = names.iter().chain(&outs).map(|n| vr(n)).collect();
        let v = fmu.get_real(&vrs).unwrap();
        let (phi_in, w_in, tau_in, phi_out, w_out, tau_out) = (v[0], v[1], v[2], v[3], v[4], v[5]);
        eprintln!(
            "{mode}: phi_in {phi_in:.6} rad, w_in {w_in:.6} rad/s, tau_in {tau_in:.5} N m, phi_out {phi_out:.6} \
             rad, w_out {w_out:.6} rad/s, tau_out {tau_out:.4} N m"
        );
        assert!(tau_in * w_in > 0.0, "{mode}: power flows into the gearbox");
        assert!(tau_out * w_out > 0.0, "{mode}: power flows out to the load");
        if mode == "prescribed" {
            assert!((phi_in / phi_out / ratio - 1.0).abs() < 1e-12);
            assert!((w_in / w_out / ratio - 1.0).abs() < 1e-12);
        } else {
            // θ_fi − i θ_fo = the two shaft twists (τ/k, the output one referred to the input: ≈ 0.17 rad) plus
            // the mesh deflections and transmission errors referred to I1 (≈ 1e-2 rad, mostly the planetary).
            let twists = tau_in / 777.846257980165 + ratio * tau_out / 63005.54689639336;
            let lag = phi_in - ratio * phi_out;
            assert!(
                (lag - twists).abs() < 2e-2,
                "{mode}: lag {lag} rad, twists {twists} rad"
            );
        }
    }
}
