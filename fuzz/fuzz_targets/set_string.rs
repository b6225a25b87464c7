//! libFuzzer over `fuzz_entry::set_string` (tests/fuzz_entry/mod.rs says what it checks).
#![no_main]

#[path = "../../tests/fuzz_entry/mod.rs"]
mod fuzz_entry;
use geartrain_fmu::fmi2 as fmu_under_test;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = fuzz_entry::set_string(data);
});
