//! The FMI 2.0 and FMI 3.0 interfaces of one GearTrain library give bit-identical outputs: every output (each
//! element of an FMI 3.0 array against its FMI 2.0 scalar), after every step, on the golden default run
//! (`<DefaultExperiment>` step 1e-4 s to 0.05 s, as `tests/golden_default_run.rs`) and on a `speed_torque` run with
//! a reversing input speed and a load torque step.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
#[path = "../fmi/testing/abi3.rs"]
mod fmi3_support;
use geartrain_fmu::fmi2 as fmu_under_test;
use geartrain_fmu::fmi2::description as fmi3_table;
use geartrain_fmu::fmi3::exports as fmi3_exports;

use fmi::fmi3::description::Fmi3Type;
use fmi::fmi3::sys::fmi3Status;
use fmi::sys::fmi2Status;
use fmi2_support::{Fmu, vr};
use fmi3_support::{Fmu3, vr3};
use geartrain_fmu::fmi2::description::{Causality, FMI3_VARIABLES, Kind, VARIABLES};

/// The FMI 2.0 kind of the elements of an FMI 3.0 type that has outputs.
fn fmi2_kind(fmi3_type: Fmi3Type) -> Option<Kind> {
    match fmi3_type {
        Fmi3Type::Float64 => Some(Kind::Real),
        Fmi3Type::Int32 => Some(Kind::Integer),
        Fmi3Type::Enumeration => Some(Kind::Enumeration),
        Fmi3Type::Boolean | Fmi3Type::String => None,
    }
}

/// Every output through both interfaces, as bits (enumerations as their codes), in FMI 3.0 element order.
fn outputs(fmu2: &Fmu, fmu3: &Fmu3) -> (Vec<u64>, Vec<u64>) {
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for v in FMI3_VARIABLES {
        let is_output = fmi2_kind(v.fmi3_type).is_some_and(|kind| {
            v.elements.first().is_some_and(|&e| {
                VARIABLES.iter().any(|w| {
                    w.value_reference == e && w.kind == kind && w.causality == Causality::Output
                })
            })
        });
        if !is_output {
            continue;
        }
        let n = v.elements.len();
        match v.fmi3_type {
            Fmi3Type::Float64 => {
                a.extend(
                    fmu2.get_real(v.elements)
                        .unwrap()
                        .iter()
                        .map(|x| x.to_bits()),
                );
                b.extend(
                    fmu3.get_float64(&[v.value_reference], n)
                        .unwrap()
                        .iter()
                        .map(|x| x.to_bits()),
                );
            }
            Fmi3Type::Enumeration | Fmi3Type::Int32 => {
                a.extend(
                    fmu2.get_integer(v.elements)
                        .unwrap()
                        .iter()
                        .map(|&x| x as i64 as u64),
                );
                let values = if v.fmi3_type == Fmi3Type::Enumeration {
                    fmu3.get_int64(&[v.value_reference], n).unwrap()
                } else {
                    fmu3.get_int32(&[v.value_reference], n)
                        .unwrap()
                        .iter()
                        .map(|&x| x as i64)
                        .collect()
                };
                b.extend(values.iter().map(|&x| x as u64));
            }
            Fmi3Type::Boolean | Fmi3Type::String => {}
        }
    }
    (a, b)
}

#[test]
fn default_run_is_bit_identical() {
    const H: f64 = 1e-4;
    let fmu2 = Fmu::new("fmi2");
    assert_eq!(fmu2.setup(None, 0.0, Some(0.05)), fmi2Status::fmi2OK);
    assert_eq!(fmu2.enter(), fmi2Status::fmi2OK);
    assert_eq!(fmu2.exit(), fmi2Status::fmi2OK);
    let fmu3 = Fmu3::new("fmi3");
    assert_eq!(fmu3.enter(0.0, Some(0.05)), fmi3Status::fmi3OK);
    assert_eq!(fmu3.exit(), fmi3Status::fmi3OK);
    let (a, b) = outputs(&fmu2, &fmu3);
    assert!(a.len() > 100, "{} output elements", a.len());
    assert_eq!(a, b, "t = 0");
    for k in 0..500 {
        let (t0, t1) = (k as f64 * H, (k + 1) as f64 * H);
        assert_eq!(fmu2.do_step(t0, t1 - t0), fmi2Status::fmi2OK);
        assert_eq!(fmu3.do_step(t0, t1 - t0).status, fmi3Status::fmi3OK);
        let (a, b) = outputs(&fmu2, &fmu3);
        assert_eq!(a, b, "t = {t1}");
    }
}

#[test]
fn speed_torque_run_is_bit_identical() {
    const H: f64 = 1e-4;
    let fmu2 = Fmu::new("fmi2");
    assert_eq!(
        fmu2.set_integer(&[vr("coupling")], &[2]),
        fmi2Status::fmi2OK
    );
    let fmu3 = Fmu3::new("fmi3");
    assert_eq!(fmu3.set_int32(&[vr3("coupling")], &[2]), fmi3Status::fmi3OK);
    fmu2.initialize();
    fmu3.initialize();
    for k in 0..400 {
        // A drive that slows through zero and reverses, and a load torque that steps at 0.02 s.
        let w = 30.0 - 0.2 * k as f64;
        let t_out = if k < 200 { 50.0 } else { 120.0 };
        assert_eq!(
            fmu2.set_real(&[vr("w_in"), vr("T_out")], &[w, t_out]),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmu3.set_float64(&[vr3("w_in"), vr3("T_out")], &[w, t_out]),
            fmi3Status::fmi3OK
        );
        let (a, b) = outputs(&fmu2, &fmu3);
        assert_eq!(a, b, "before step {k}");
        let t = k as f64 * H;
        assert_eq!(fmu2.do_step(t, H), fmi2Status::fmi2OK, "{:?}", fmu2.log());
        assert_eq!(
            fmu3.do_step(t, H).status,
            fmi3Status::fmi3OK,
            "{:?}",
            fmu3.log()
        );
    }
    let (a, b) = outputs(&fmu2, &fmu3);
    assert_eq!(a, b, "at the end");
    let w = fmu3.get_float64(&[vr3("output_shaft.w")], 1).unwrap()[0];
    assert!(w.is_finite(), "output_shaft.w = {w}");
}
