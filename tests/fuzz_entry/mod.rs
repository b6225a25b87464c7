//! The bodies of the fuzz targets, one function per parser or decoder, each taking arbitrary bytes: libFuzzer
//! drives them in `fuzz/fuzz_targets/` (scripts/fuzz.sh), proptest in `tests/fuzz_inputs.rs` (the suite). A
//! function returns normally for every input, saying whether the input got through ([`Outcome`]); a panic, an
//! abort or a sanitizer report is a finding.
#![allow(dead_code)]

#[path = "../../fmi/testing/abi.rs"]
mod fmi2_support;

use fmi_build as model_description;

use geartrain::params::GearTrainParams;
use geartrain_fmu::fmi2::description::GUID;
use geartrain_fmu::fmi2::exports::*;
use geartrain_fmu::fmi2::state::{FORMAT_VERSION, MAGIC};
use geartrain_fmu::fmi2::sys::*;
use std::sync::OnceLock;

/// What an entry point did with its input: got through every check, or was refused with an error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    Accepted,
    Refused,
}

impl Outcome {
    fn of(accepted: bool) -> Self {
        if accepted {
            Outcome::Accepted
        } else {
            Outcome::Refused
        }
    }
}

/// The two JSON parts of a real blob (after one step from the default case).
fn real_parts() -> &'static (Vec<u8>, Vec<u8>) {
    static PARTS: OnceLock<(Vec<u8>, Vec<u8>)> = OnceLock::new();
    PARTS.get_or_init(|| {
        let fmu = fmi2_support::Fmu::new("seed");
        fmu.initialize();
        assert_eq!(fmu.do_step(0.0, 1e-4), fmi2Status::fmi2OK);
        let blob = fmu.serialize_state();
        // Skip magic, version and the GUID block; then two length-prefixed parts.
        let mut at = MAGIC.len() + 4;
        let mut block = || {
            let n = u32::from_le_bytes(blob[at..at + 4].try_into().unwrap()) as usize;
            let part = blob[at + 4..at + 4 + n].to_vec();
            at += 4 + n;
            part
        };
        let _guid = block();
        let instance = block();
        let model = block();
        (instance, model)
    })
}

fn frame(instance: &[u8], model: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    for part in [GUID.as_bytes(), instance, model] {
        out.extend_from_slice(&(part.len() as u32).to_le_bytes());
        out.extend_from_slice(part);
    }
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

fn blob_of(data: &[u8]) -> Vec<u8> {
    let Some((&mode, rest)) = data.split_first() else {
        return Vec::new();
    };
    match mode % 3 {
        0 => rest.to_vec(),
        1 => {
            let (instance, model) = real_parts();
            let mut joined = [instance.as_slice(), model.as_slice()].concat();
            // Few edits, so that some blobs stay well-formed and reach the state checks and the step: a value
            // below 128 becomes a digit (a changed number), any other is written as it is.
            let edits = rest.len() % 4;
            for edit in rest.chunks_exact(3).take(edits) {
                let offset = u16::from_le_bytes([edit[0], edit[1]]) as usize * 7 % joined.len();
                joined[offset] = if edit[2] < 128 {
                    b'0' + edit[2] % 10
                } else {
                    edit[2]
                };
            }
            let (a, b) = joined.split_at(instance.len());
            frame(a, b)
        }
        _ => {
            let split = rest.first().map_or(0, |&b| b as usize * rest.len() / 256);
            let (a, b) = rest.split_at(split);
            frame(a, b)
        }
    }
}

/// `fmi2DeSerializeFMUstate` on arbitrary bytes, then, for an accepted blob, `fmi2SetFMUstate`, one `fmi2DoStep`
/// and the outputs: every call returns a status. Random bytes rarely pass the checksum and the GUID, so the first
/// byte chooses how the rest is used: mode 0 the raw blob; mode 1 up to three byte edits (offset, value) applied to a
/// real blob's two JSON parts, the frame and checksum redone; mode 2 the rest split into the two parts (instance JSON,
/// model JSON) and framed with the right GUID and checksum. Accepted: the FMU took the blob as its state.
pub fn state_blob(data: &[u8]) -> Outcome {
    let blob = blob_of(data);
    let fmu = fmi2_support::Fmu::new("fuzz");
    let c = fmu.c;
    let mut accepted = false;
    unsafe {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let status =
            fmi2_deserialize_fmu_state(c, blob.as_ptr() as *const fmi2Byte, blob.len(), &mut state);
        if status == fmi2Status::fmi2OK {
            assert!(!state.is_null());
            if fmi2_set_fmu_state(c, state) == fmi2Status::fmi2OK {
                accepted = true;
                // Whatever state the blob claims: every call returns a status, none crashes.
                let mut t = f64::NAN;
                fmi2_get_real_status(c, fmi2StatusKind::fmi2LastSuccessfulTime as i32, &mut t);
                let outputs = fmi2_support::real_outputs();
                let _ = fmu.get_real(&outputs);
                if t.is_finite() {
                    fmu.do_step(t, 1e-6);
                }
                let _ = fmu.get_real(&outputs);
            }
            assert_eq!(fmi2_free_fmu_state(c, &mut state), fmi2Status::fmi2OK);
        } else {
            assert!(state.is_null(), "no state is handed out on failure");
        }
    }
    Outcome::of(accepted)
}

/// `GearTrainParams::load` on arbitrary text as a `.toml` and as a `.json` file (first byte: which): a parameter set
/// that passed `check_fields()` or an error. The file lives in the temporary directory (one per process and thread,
/// rewritten on every input), so the text is read through the same path as the FMU and the CLI read it. Accepted:
/// the file loaded.
pub fn params_file(data: &[u8]) -> Outcome {
    let Some((&which, text)) = data.split_first() else {
        return Outcome::Refused;
    };
    let ext = if which % 2 == 0 { "toml" } else { "json" };
    let path = std::env::temp_dir().join(format!(
        "geartrain-fuzz-{}-{:?}.{ext}",
        std::process::id(),
        std::thread::current().id()
    ));
    std::fs::write(&path, text).expect("the temporary directory is writable");
    if let Ok(p) = GearTrainParams::load(&path) {
        // What loads has every field in range, and saving and loading it again gives the same set.
        p.check_fields()
            .expect("load() returns only field-checked sets");
        p.save(&path).expect("save");
        assert_eq!(GearTrainParams::load(&path).expect("reload"), p);
        return Outcome::Accepted;
    }
    Outcome::Refused
}

/// `fmi2SetString(params_file)` with arbitrary bytes (cut at the first NUL, as C would): `fmi2GetString` returns
/// exactly the bytes stored (invalid UTF-8 replaced), and `fmi2ExitInitializationMode` either builds the model (an
/// empty or a valid file) or fails with fmi2Error; the instance stays usable in both cases. Accepted: the model
/// was built and steps.
pub fn set_string(data: &[u8]) -> Outcome {
    let text: Vec<u8> = data
        .iter()
        .copied()
        .take_while(|&b| b != 0)
        .chain([0])
        .collect();
    let vr = fmi2_support::vr("params_file");
    let fmu = fmi2_support::Fmu::new("fuzz");
    let c = fmu.c;
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Status::fmi2OK);
    assert_eq!(fmu.enter(), fmi2Status::fmi2OK);
    unsafe {
        let value = text.as_ptr() as fmi2String;
        let status = fmi2_set_string(c, &vr, 1, &value);
        let mut back: fmi2String = std::ptr::null();
        assert_eq!(fmi2_get_string(c, &vr, 1, &mut back), fmi2Status::fmi2OK);
        let back = std::ffi::CStr::from_ptr(back).to_bytes().to_vec();
        if status == fmi2Status::fmi2OK {
            let expected = String::from_utf8_lossy(&text[..text.len() - 1]).into_owned();
            assert_eq!(back, expected.as_bytes());
        } else {
            assert_eq!(status, fmi2Status::fmi2Error);
            assert!(back.is_empty(), "a refused value changes nothing");
        }
    }
    match fmu.exit() {
        fmi2Status::fmi2OK => {
            assert_eq!(fmu.do_step(0.0, 1e-6), fmi2Status::fmi2OK);
            Outcome::Accepted
        }
        status => {
            assert_eq!(status, fmi2Status::fmi2Error);
            Outcome::Refused
        }
    }
}

/// The modelDescription parser and checker of `build.rs` (`parse`, `check`, `generate`) on arbitrary XML text: a
/// description, a list of broken rules or a parse error. Accepted: the description passed every rule.
pub fn model_description(data: &[u8]) -> Outcome {
    let Ok(xml) = std::str::from_utf8(data) else {
        return Outcome::Refused;
    };
    if let Ok(md) = model_description::parse(xml)
        && let Ok(checked) = model_description::check(&md)
    {
        let _ = model_description::generate(&checked);
        return Outcome::Accepted;
    }
    Outcome::Refused
}
