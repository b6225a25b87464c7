//! Every input that would allocate or read in proportion to what the importer passes is bounded
//! (`boundary::MAX_*`, `params::MAX_PARAMETER_FILE_BYTES`): the call returns fmi2Error, logs the argument and the
//! limit, reads nothing past the limit, and the instance keeps working.

mod fmi2_support;

use fmi2_support::{Fmu, vr};
use geartrain_fmu::fmi2::boundary::{MAX_ARRAY_ELEMENTS, MAX_STATE_BYTES, MAX_STRING_BYTES};
use geartrain_fmu::fmi2::exports::*;
use geartrain_fmu::fmi2::sys::*;
use std::ffi::{CString, c_char};

fn set_string(fmu: &Fmu, vr: u32, value: *const c_char) -> fmi2Status {
    unsafe { fmi2_set_string(fmu.c, &vr, 1, &value) }
}

fn params_file(fmu: &Fmu) -> String {
    let mut value: fmi2String = std::ptr::null();
    let vr = vr("params_file");
    assert_eq!(
        unsafe { fmi2_get_string(fmu.c, &vr, 1, &mut value) },
        fmi2Status::fmi2OK
    );
    unsafe { std::ffi::CStr::from_ptr(value) }
        .to_string_lossy()
        .into_owned()
}

/// The case: `params_file = "/dev/zero"` used to make fmi2ExitInitializationMode read until the host ran out
/// of memory. Now it is refused with the path and the reason, and the instance initialises once the path is fixed.
#[test]
fn params_file_on_a_device_is_refused_and_the_instance_recovers() {
    for device in ["/dev/zero", "/dev/urandom"] {
        let fmu = Fmu::new("device");
        let path = CString::new(device).unwrap();
        assert_eq!(
            set_string(&fmu, vr("params_file"), path.as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
        assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
        assert_eq!(fmu.exit(), fmi2Status::fmi2Error);
        let message = fmu.last_error();
        assert!(message.contains(device), "{message}");
        assert!(message.contains("not a regular file"), "{message}");
        // Still in InitializationMode: a good value and the exit succeed.
        let empty = CString::new("").unwrap();
        assert_eq!(
            set_string(&fmu, vr("params_file"), empty.as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmu.exit(), fmi2Status::fmi2OK, "{:?}", fmu.log());
        assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
    }
}

#[test]
fn overlong_and_unterminated_strings_are_refused_and_nothing_changes() {
    let fmu = Fmu::new("strings");
    // fmi2GetString is legal from InitializationMode on.
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    let at_limit = CString::new("a".repeat(MAX_STRING_BYTES)).unwrap();
    assert_eq!(
        set_string(&fmu, vr("params_file"), at_limit.as_ptr()),
        fmi2Status::fmi2OK
    );
    assert_eq!(params_file(&fmu).len(), MAX_STRING_BYTES);
    let empty = CString::new("").unwrap();
    assert_eq!(
        set_string(&fmu, vr("params_file"), empty.as_ptr()),
        fmi2Status::fmi2OK
    );
    let over = CString::new("b".repeat(MAX_STRING_BYTES + 1)).unwrap();
    assert_eq!(
        set_string(&fmu, vr("params_file"), over.as_ptr()),
        fmi2Status::fmi2Error
    );
    let message = fmu.last_error();
    assert!(message.contains("fmi2SetString"), "{message}");
    assert!(
        message.contains(&format!(
            "longer than the limit of {MAX_STRING_BYTES} bytes"
        )),
        "{message}"
    );
    assert_eq!(params_file(&fmu), "");
    // A buffer of exactly limit + 1 bytes with no NUL at all: the scan stops inside it (valgrind would see a read
    // past it).
    let unterminated = vec![b'c'; MAX_STRING_BYTES + 1];
    assert_eq!(
        set_string(
            &fmu,
            vr("params_file"),
            unterminated.as_ptr() as *const c_char
        ),
        fmi2Status::fmi2Error
    );
    assert_eq!(params_file(&fmu), "");
    assert_eq!(fmu.exit(), fmi2Status::fmi2OK, "{:?}", fmu.log());
}

#[test]
fn element_counts_over_the_limit_are_refused_before_any_read() {
    let fmu = Fmu::new("counts");
    fmu.initialize();
    let vrs = [vr("Omega")];
    let mut out = [0.0f64];
    for n in [MAX_ARRAY_ELEMENTS + 1, usize::MAX] {
        // The arrays hold one element: only a count check before the slice keeps this from reading out of bounds.
        let status = unsafe { fmi2_get_real(fmu.c, vrs.as_ptr(), n, out.as_mut_ptr()) };
        assert_eq!(status, fmi2Status::fmi2Error);
        let message = fmu.last_error();
        assert!(
            message.contains(&format!("more than the limit of {MAX_ARRAY_ELEMENTS}")),
            "{message}"
        );
        let status = unsafe { fmi2_set_real(fmu.c, vrs.as_ptr(), n, out.as_ptr()) };
        assert_eq!(status, fmi2Status::fmi2Error);
        let mut strings = [std::ptr::null::<c_char>()];
        let status = unsafe { fmi2_get_string(fmu.c, vrs.as_ptr(), n, strings.as_mut_ptr()) };
        assert_eq!(status, fmi2Status::fmi2Error);
        let status = unsafe { fmi2_set_debug_logging(fmu.c, fmi2True, n, strings.as_ptr()) };
        assert_eq!(status, fmi2Status::fmi2Error);
    }
    // A large legal count works: the same VR many times.
    let many = vec![vr("Omega"); MAX_ARRAY_ELEMENTS];
    let mut values = vec![f64::NAN; many.len()];
    let status = unsafe { fmi2_get_real(fmu.c, many.as_ptr(), many.len(), values.as_mut_ptr()) };
    assert_eq!(status, fmi2Status::fmi2OK);
    assert!(values.iter().all(|&x| x == values[0]));
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
}

#[test]
fn state_blob_over_the_limit_is_refused_before_any_read() {
    let fmu = Fmu::new("blob");
    fmu.initialize();
    let blob = fmu.serialize_state();
    assert!(blob.len() < MAX_STATE_BYTES / 100, "{} bytes", blob.len());
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let status = unsafe {
        fmi2_deserialize_fmu_state(
            fmu.c,
            blob.as_ptr() as *const fmi2Byte,
            MAX_STATE_BYTES + 1,
            &mut state,
        )
    };
    assert_eq!(status, fmi2Status::fmi2Error);
    assert!(state.is_null());
    assert!(
        fmu.last_error()
            .contains(&format!("more than the limit of {MAX_STATE_BYTES}")),
        "{}",
        fmu.last_error()
    );
    assert_eq!(fmu.restore_serialized(&blob), fmi2Status::fmi2OK);
    assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
}
