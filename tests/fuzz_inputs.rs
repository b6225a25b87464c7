//! The fuzz targets of `fuzz/` run in the suite as proptest properties over the same entry points
//! (tests/fuzz_entry/mod.rs), with inputs shaped like the real ones so that they get past the first checks: state
//! blobs (raw, edited real blobs, reframed parts), TOML and JSON parameter files built from real keys and hostile
//! values, `params_file` strings (paths to devices, missing files, long and non-UTF-8 text) and the real model
//! description with random byte edits. A property fails on any panic, and also when too few inputs got through
//! every check (then the inputs no longer reach the code past the first refusal). `GEARTRAIN_FUZZ_CASES` (default
//! 300) sets the cases per target; libFuzzer with AddressSanitizer runs the same functions in scripts/fuzz.sh.

#[path = "fuzz_entry/mod.rs"]
mod fuzz_entry;
use fuzz_entry::Outcome;
use geartrain_fmu::fmi2 as fmu_under_test;

use proptest::prelude::*;
use proptest::test_runner::TestRunner;
use std::sync::atomic::{AtomicUsize, Ordering};

fn config() -> ProptestConfig {
    let cases = std::env::var("GEARTRAIN_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300);
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// One TOML line from the keys of a real parameter file and hostile values.
fn toml_line() -> impl Strategy<Value = String> {
    let table = prop::sample::select(vec![
        "operating",
        "options",
        "gears.i1",
        "gears.ring",
        "crack",
        "lubricant",
        "material",
    ]);
    let key = prop::sample::select(vec![
        "input_torque",
        "damping_ratio",
        "half_backlash",
        "points_per_cycle",
        "teeth",
        "bore_radius",
        "length",
        "angle",
        "thermal_mode",
        "friction",
        "mu_max",
        "planets",
    ]);
    let value = prop_oneof![
        any::<f64>().prop_map(|x| format!("{x:e}")),
        any::<i64>().prop_map(|n| n.to_string()),
        Just("nan".to_string()),
        Just("-inf".to_string()),
        Just("[1e-6, 2e-6, -1, 1e300]".to_string()),
        "\"[a-z_]{0,12}\"",
        Just("{ constant = 0.06 }".to_string()),
    ];
    (table, key, value).prop_map(|(t, k, v)| format!("[{t}]\n{k} = {v}\n"))
}

fn json_text() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        any::<f64>().prop_map(|x| format!("{x:e}")),
        any::<i32>().prop_map(|n| n.to_string()),
        "\"[a-z_]{0,10}\"",
        Just("null".to_string()),
    ];
    let keys = prop::sample::select(vec![
        "operating",
        "crack",
        "options",
        "gears",
        "length",
        "teeth",
        "i1",
    ]);
    leaf.prop_recursive(3, 24, 4, move |inner| {
        prop::collection::vec((keys.clone(), inner), 0..4).prop_map(|fields| {
            let body: Vec<String> = fields
                .iter()
                .map(|(k, v)| format!("\"{k}\": {v}"))
                .collect();
            format!("{{{}}}", body.join(", "))
        })
    })
}

// The least share of inputs [%] that must get through every check. Logged (two runs of 1 000 cases each): state
// blobs 9.4 %, TOML files 17.4 %, JSON files 18.4 %, params_file strings 15.3 %, model descriptions 14.3 %; at the
// default 300 cases each floor is more than four standard deviations below its mean (the seeds are random).
const MIN_STATE_BLOB: usize = 2;
const MIN_TOML: usize = 8;
const MIN_JSON: usize = 8;
const MIN_SET_STRING: usize = 5;
const MIN_MODEL_DESCRIPTION: usize = 6;

/// Runs `entry` on `config().cases` inputs drawn from `strategy` (a panic fails the test, with the input proptest
/// shrank it to) and checks that at least `min_accepted` of every 100 inputs got through every check.
fn fuzz<S: Strategy>(
    name: &str,
    strategy: S,
    min_accepted: usize,
    entry: impl Fn(S::Value) -> Outcome,
) {
    let config = config();
    let cases = config.cases as usize;
    let accepted = AtomicUsize::new(0);
    TestRunner::new(config)
        .run(&strategy, |input| {
            if entry(input) == Outcome::Accepted {
                accepted.fetch_add(1, Ordering::Relaxed);
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    let accepted = accepted.into_inner();
    println!("{name}: {accepted} of {cases} inputs accepted");
    assert!(
        100 * accepted >= min_accepted * cases,
        "{name}: only {accepted} of {cases} inputs got through every check (at least {min_accepted} %)"
    );
}

#[test]
fn state_blob_decoder_never_panics() {
    let strategy = (0u8..3, prop::collection::vec(any::<u8>(), 0..2048));
    fuzz("state blob", strategy, MIN_STATE_BLOB, |(mode, rest)| {
        let mut data = vec![mode];
        data.extend(rest);
        fuzz_entry::state_blob(&data)
    });
}

#[test]
fn toml_parameter_files_never_panic() {
    let strategy = prop::collection::vec(toml_line(), 0..6);
    fuzz("TOML parameter file", strategy, MIN_TOML, |lines| {
        let mut data = vec![b'0'];
        data.extend(lines.concat().into_bytes());
        fuzz_entry::params_file(&data)
    });
}

#[test]
fn json_parameter_files_never_panic() {
    let strategy = (json_text(), any::<prop::sample::Index>());
    fuzz("JSON parameter file", strategy, MIN_JSON, |(text, cut)| {
        let mut data = vec![b'1'];
        let bytes = text.into_bytes();
        // Sometimes truncated: an unterminated document.
        let end = if bytes.is_empty() || cut.index(4) > 0 {
            bytes.len()
        } else {
            cut.index(bytes.len())
        };
        data.extend(&bytes[..end]);
        fuzz_entry::params_file(&data)
    });
}

#[test]
fn set_string_values_never_panic() {
    // A real parameter file, which the model must accept.
    let valid_file =
        std::env::temp_dir().join(format!("geartrain-fuzz-valid-{}.toml", std::process::id()));
    std::fs::write(&valid_file, "[operating]\ninput_torque = 10.0\n").unwrap();
    let strategy = prop_oneof![
        Just(valid_file.to_str().unwrap().as_bytes().to_vec()),
        Just(b"/dev/zero".to_vec()),
        Just(b"/dev/stdin".to_vec()),
        Just(b"/proc/self/status".to_vec()),
        Just(b"/".to_vec()),
        "[a-z/._ %]{0,40}".prop_map(String::into_bytes),
        prop::collection::vec(any::<u8>(), 0..300),
    ];
    fuzz("params_file string", strategy, MIN_SET_STRING, |value| {
        fuzz_entry::set_string(&value)
    });
}

#[test]
fn model_description_checker_never_panics() {
    let xml = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ))
    .unwrap();
    // From no edit (the real description) to seven.
    let strategy = prop::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0u8..3), 0..8);
    fuzz(
        "model description",
        strategy,
        MIN_MODEL_DESCRIPTION,
        |edits| {
            let mut xml = xml.clone();
            for (at, byte, op) in edits {
                let i = at.index(xml.len());
                match op {
                    0 => xml[i] = byte,
                    1 => {
                        xml.remove(i);
                    }
                    _ => xml.insert(i, byte),
                }
            }
            fuzz_entry::model_description(&xml)
        },
    );
}
