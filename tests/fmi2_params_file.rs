//! Bad parameter files through the C ABI: an unknown key, a value in a wrong unit and a value outside its range
//! each make `fmi2ExitInitializationMode` return fmi2Error with a message naming the key, the value and the allowed
//! range (or the allowed keys); a correct file in the resources folder is used.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, vr};
use geartrain_fmu::fmi2::description::GUID;
use geartrain_fmu::fmi2::exports::fmi2_set_string;
use geartrain_fmu::fmi2::sys::*;
use std::ffi::CString;
use std::path::PathBuf;

/// A resources folder holding one parameter file, and an instance that points `params_file` at it.
fn with_file(test: &str, contents: &str) -> (Fmu, PathBuf) {
    let dir = std::env::temp_dir().join(format!("geartrain-params-{test}-{}", std::process::id()));
    let resources = dir.join("resources");
    std::fs::create_dir_all(&resources).unwrap();
    std::fs::write(resources.join("case.toml"), contents).unwrap();
    let uri = fmi2_support::file_uri(&resources);
    let fmu = Fmu::try_new(test, GUID, 1, Some(&uri)).expect("instantiated");
    let name = CString::new("case.toml").unwrap();
    let vrs = [vr("params_file")];
    let status = unsafe { fmi2_set_string(fmu.c, vrs.as_ptr(), 1, &name.as_ptr()) };
    assert_eq!(status, fmi2Status::fmi2OK);
    (fmu, dir)
}

/// Initialise and return the error message; the instance must refuse to initialise.
fn rejected(test: &str, contents: &str) -> String {
    let (fmu, dir) = with_file(test, contents);
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    assert_eq!(fmu.exit(), fmi2Status::fmi2Error, "{:?}", fmu.log());
    std::fs::remove_dir_all(dir).unwrap();
    fmu.last_error()
}

#[test]
fn an_unknown_key_is_named_with_the_allowed_keys() {
    let e = rejected("unknown", "[operating]\ndamping = 0.05\n");
    assert!(e.contains("case.toml"), "{e}");
    assert!(e.contains("unknown field `damping`"), "{e}");
    assert!(
        e.contains("damping_ratio"),
        "the allowed keys are listed: {e}"
    );
}

#[test]
fn a_value_in_a_wrong_unit_is_named_with_its_range() {
    // Half backlash written in micrometres although the file is in metres (SI throughout).
    let e = rejected(
        "unit",
        "[operating]\nhalf_backlash = [5.0, 5.0, 2.0, 2.0]\n",
    );
    assert!(
        e.contains("operating.half_backlash[0]") && e.contains("= 5 ") && e.contains("(0, 1e-3)"),
        "{e}"
    );
}

#[test]
fn an_out_of_range_value_is_named_with_its_range() {
    let e = rejected("range", "[operating]\ndamping_ratio = 1.5\n");
    assert!(
        e.contains("operating.damping_ratio") && e.contains("1.5") && e.contains("[0, 1]"),
        "{e}"
    );
}

#[test]
fn a_correct_file_is_used() {
    let (fmu, dir) = with_file("good", "[operating]\ndamping_ratio = 0.035\n");
    fmu.initialize();
    assert_eq!(fmu.get_real(&[vr("damping_ratio")]).unwrap(), [0.035]);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
    std::fs::remove_dir_all(dir).unwrap();
}
