//! FMU state: a rollback with fmi2Get/SetFMUstate reproduces the trajectory bit for bit (the integrator's step-size
//! controller is part of the state), a state serialized and read back into a fresh instance continues bit for bit,
//! and every damaged blob (truncated, other GUID, other format version, flipped byte) is rejected with a message.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, trajectory, vr};
use geartrain_fmu::fmi2::exports::*;
use geartrain_fmu::fmi2::state::{FORMAT_VERSION, MAGIC};
use geartrain_fmu::fmi2::sys::*;
use std::ptr::null_mut;

const H: f64 = 2e-4;

/// An instance that has run 5 steps with a change of inputs, so that the state is not the initial one.
fn running_instance(name: &str) -> Fmu {
    let fmu = Fmu::new(name);
    fmu.initialize();
    trajectory(&fmu, 0.0, H, 3);
    assert_eq!(
        fmu.set_real(&[vr("Omega"), vr("T_in")], &[1.2, 7.0]),
        fmi2Status::fmi2OK
    );
    trajectory(&fmu, 3.0 * H, H, 2);
    fmu
}

#[test]
fn rollback_reproduces_the_trajectory_bit_for_bit() {
    let fmu = running_instance("rollback");
    let mut state: fmi2FMUstate = null_mut();
    unsafe { assert_eq!(fmi2_get_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK) };
    let first = trajectory(&fmu, 5.0 * H, H, 10);
    unsafe { assert_eq!(fmi2_set_fmu_state(fmu.c, state), fmi2Status::fmi2OK) };
    let second = trajectory(&fmu, 5.0 * H, H, 10);
    assert_eq!(first, second);
    // The saved state can be restored again (it stays owned by the importer) and then freed.
    unsafe {
        assert_eq!(fmi2_set_fmu_state(fmu.c, state), fmi2Status::fmi2OK);
        assert_eq!(trajectory(&fmu, 5.0 * H, H, 10), first);
        // Overwriting an existing state object is allowed too.
        assert_eq!(fmi2_get_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK);
        assert_eq!(fmi2_free_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK);
    }
}

#[test]
fn serialized_state_continues_bit_for_bit_in_a_fresh_instance() {
    let source = running_instance("source");
    let blob = source.serialize_state();
    assert_eq!(&blob[..8], MAGIC);
    let reference = trajectory(&source, 5.0 * H, H, 10);
    // A fresh instance that was never initialised takes the state over completely.
    let target = Fmu::new("target");
    assert_eq!(
        target.restore_serialized(&blob),
        fmi2Status::fmi2OK,
        "{:?}",
        target.log()
    );
    assert_eq!(trajectory(&target, 5.0 * H, H, 10), reference);
    // The inputs set before serialisation came along.
    assert_eq!(
        target.get_real(&[vr("Omega"), vr("T_in")]).unwrap(),
        [1.2, 7.0]
    );
    // Serialising twice gives the same bytes (no pointers, no addresses in the blob).
    let again = Fmu::new("again");
    assert_eq!(again.restore_serialized(&blob), fmi2Status::fmi2OK);
    assert_eq!(again.serialize_state(), blob);
}

/// The CRC-32 trailer recomputed, for blobs changed on purpose in a field that is checked after the checksum.
fn with_checksum(mut body: Vec<u8>) -> Vec<u8> {
    let n = body.len() - 4;
    let crc = crc32fast::hash(&body[..n]);
    body[n..].copy_from_slice(&crc.to_le_bytes());
    body
}

#[test]
fn damaged_blobs_are_rejected_with_a_message() {
    let source = running_instance("source");
    let blob = source.serialize_state();
    let target = Fmu::new("target");
    let rejected = |bytes: &[u8], expected: &str| {
        target.clear_log();
        assert_eq!(
            target.restore_serialized(bytes),
            fmi2Status::fmi2Error,
            "accepted: {expected}"
        );
        let message = target.last_error();
        assert!(
            message.starts_with("fmi2DeSerializeFMUstate: ") && message.contains(expected),
            "{message}"
        );
    };
    // Truncated anywhere: in the header, in a length, in the body, or the checksum missing.
    for n in [0, 3, 8, 11, 20, 60, blob.len() / 2, blob.len() - 1] {
        rejected(&blob[..n], "truncated");
    }
    // Not ours.
    let mut other = blob.clone();
    other[0] = b'X';
    rejected(&other, "wrong magic number");
    // Another format version.
    let mut other = blob.clone();
    other[8..12].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
    rejected(&other, &format!("format version {}", FORMAT_VERSION + 1));
    // Another GUID of the same length, with a valid checksum.
    let mut other = blob.clone();
    let guid_at = 16;
    other[guid_at + 1] = if other[guid_at + 1] == b'0' {
        b'1'
    } else {
        b'0'
    };
    rejected(&with_checksum(other), "belongs to GUID");
    // One flipped bit in the body.
    for at in [blob.len() / 3, blob.len() - 10] {
        let mut other = blob.clone();
        other[at] ^= 0x10;
        rejected(&other, "corrupted: checksum");
    }
    // Extra bytes after the checksum.
    let mut other = blob.clone();
    other.extend_from_slice(&[0, 0]);
    rejected(&other, "trailing bytes");
    // The target is unharmed and still accepts the good blob.
    assert_eq!(target.restore_serialized(&blob), fmi2Status::fmi2OK);
}

#[test]
fn serialize_needs_a_large_enough_buffer() {
    let fmu = running_instance("buffer");
    unsafe {
        let mut state: fmi2FMUstate = null_mut();
        assert_eq!(fmi2_get_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK);
        let mut size = 0;
        assert_eq!(
            fmi2_serialized_fmu_state_size(fmu.c, state, &mut size),
            fmi2Status::fmi2OK
        );
        let mut buffer = vec![0u8; size - 1];
        assert_eq!(
            fmi2_serialize_fmu_state(fmu.c, state, buffer.as_mut_ptr() as *mut fmi2Byte, size - 1),
            fmi2Status::fmi2Error
        );
        assert!(fmu.last_error().contains("needed"), "{}", fmu.last_error());
        assert_eq!(fmi2_free_fmu_state(fmu.c, &mut state), fmi2Status::fmi2OK);
    }
}
