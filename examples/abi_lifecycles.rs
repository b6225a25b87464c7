//! Whole FMU lifecycles through the C ABI, for the memory checks of `scripts/memcheck.sh`:
//!
//! ```text
//! cargo run --release --example abi_lifecycles -- lifecycles 100    # instantiate → initialise → steps → get/set →
//!                                                                    # serialize/deserialize/set state → free, N times
//! cargo run --release --example abi_lifecycles -- soak 1000000 50000 # N fmi2DoStep on one instance, resident memory
//!                                                                    # printed every M steps
//! ```
//! Under valgrind memcheck the first form must show 0 errors and 0 bytes definitely lost; the second prints
//! `step,rss_kib` lines and the growth between the first and the last sample.

#[path = "../fmi/testing/abi.rs"]
mod fmi2_support;
use geartrain_fmu::fmi2 as fmu_under_test;

use fmi2_support::{Fmu, real_outputs, vr};
use geartrain_fmu::fmi2::exports::*;
use geartrain_fmu::fmi2::sys::*;
use std::process::ExitCode;

fn check(what: &str, status: fmi2Status, fmu: &Fmu) -> Result<(), String> {
    if status == fmi2Status::fmi2OK {
        Ok(())
    } else {
        Err(format!("{what}: {status:?}: {}", fmu.last_error()))
    }
}

/// One lifecycle; case `k` varies the inputs so that no two are alike.
fn lifecycle(k: usize) -> Result<(), String> {
    let fmu = Fmu::new(&format!("lifecycle {k}"));
    check("setup", fmu.setup(Some(1e-6), 0.0, Some(1.0)), &fmu)?;
    check("enter", fmu.enter(), &fmu)?;
    let omega = 0.6 + 0.01 * (k % 50) as f64;
    check(
        "set inputs",
        fmu.set_real(&[vr("Omega"), vr("T_in")], &[omega, 10.0]),
        &fmu,
    )?;
    let name = c"";
    let params_file = [vr("params_file")];
    check(
        "set params_file",
        unsafe { fmi2_set_string(fmu.c, params_file.as_ptr(), 1, &name.as_ptr()) },
        &fmu,
    )?;
    check("exit", fmu.exit(), &fmu)?;
    let h = 1e-4;
    let outputs = real_outputs();
    for i in 0..10 {
        check("step", fmu.do_step(i as f64 * h, h), &fmu)?;
    }
    let before = fmu.get_real(&outputs).map_err(|s| format!("get: {s:?}"))?;
    fmu.get_integer(&[vr("contact_I")])
        .map_err(|s| format!("get integer: {s:?}"))?;
    let mut text: fmi2String = std::ptr::null();
    check(
        "get string",
        unsafe { fmi2_get_string(fmu.c, params_file.as_ptr(), 1, &mut text) },
        &fmu,
    )?;
    // Rejected calls allocate and log too: an unknown value reference, a corrupted blob, an input at a bad time.
    if fmu.get_real(&[99_999]).is_ok() {
        return Err("unknown value reference accepted".into());
    }
    let blob = fmu.serialize_state();
    let mut corrupted = blob.clone();
    corrupted[blob.len() / 2] ^= 0x40;
    if fmu.restore_serialized(&corrupted) != fmi2Status::fmi2Error {
        return Err("corrupted blob accepted".into());
    }
    // In-memory state: get, step on, set back, step again: the same outputs.
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    check(
        "get state",
        unsafe { fmi2_get_fmu_state(fmu.c, &mut state) },
        &fmu,
    )?;
    check("step", fmu.do_step(10.0 * h, h), &fmu)?;
    let stepped = fmu.get_real(&outputs).map_err(|s| format!("get: {s:?}"))?;
    check(
        "get state again (overwrite)",
        unsafe { fmi2_get_fmu_state(fmu.c, &mut state) },
        &fmu,
    )?;
    check("restore blob", fmu.restore_serialized(&blob), &fmu)?;
    if fmu.get_real(&outputs).map_err(|s| format!("get: {s:?}"))? != before {
        return Err("the deserialized state does not give the outputs it was saved with".into());
    }
    check(
        "set state",
        unsafe { fmi2_set_fmu_state(fmu.c, state) },
        &fmu,
    )?;
    if fmu.get_real(&outputs).map_err(|s| format!("get: {s:?}"))? != stepped {
        return Err("fmi2SetFMUstate does not give the outputs it was saved with".into());
    }
    check(
        "free state",
        unsafe { fmi2_free_fmu_state(fmu.c, &mut state) },
        &fmu,
    )?;
    // A second instance continues from the blob.
    let other = Fmu::new("continued");
    check(
        "restore in another instance",
        other.restore_serialized(&blob),
        &other,
    )?;
    check(
        "step in another instance",
        other.do_step(10.0 * h, h),
        &other,
    )?;
    check("reset", unsafe { fmi2_reset(other.c) }, &other)?;
    check("terminate", unsafe { fmi2_terminate(fmu.c) }, &fmu)?;
    Ok(())
}

/// Resident memory [KiB] from /proc/self/statm (pages × 4 KiB).
fn rss_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: u64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .unwrap_or(0);
    pages * 4
}

fn soak(steps: usize, every: usize) -> Result<(), String> {
    let fmu = Fmu::new("soak");
    fmu.initialize();
    // Logging off: the test logger keeps every message in memory, which is not the FMU's memory.
    check(
        "logging off",
        unsafe { fmi2_set_debug_logging(fmu.c, fmi2False, 0, std::ptr::null()) },
        &fmu,
    )?;
    let outputs = real_outputs();
    let h = 1e-5;
    let mut samples = Vec::new();
    println!("step,rss_kib");
    let started = std::time::Instant::now();
    for i in 0..steps {
        check("step", fmu.do_step(i as f64 * h, h), &fmu)?;
        if i % 10 == 0 {
            fmu.get_real(&outputs).map_err(|s| format!("get: {s:?}"))?;
        }
        if (i + 1) % every == 0 {
            let rss = rss_kib();
            println!("{},{rss}", i + 1);
            samples.push(rss);
        }
    }
    let (first, last) = (samples[0], *samples.last().unwrap());
    let max = *samples.iter().max().unwrap();
    println!(
        "# {steps} steps in {:.1} s; resident memory first sample {first} KiB, last {last} KiB, max {max} KiB, growth {} KiB",
        started.elapsed().as_secs_f64(),
        last as i64 - first as i64
    );
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number =
        |i: usize, default: usize| args.get(i).and_then(|a| a.parse().ok()).unwrap_or(default);
    let result = match args.first().map(String::as_str) {
        Some("lifecycles") => (0..number(1, 100)).try_for_each(lifecycle).map(|()| {
            println!("{} lifecycles completed", number(1, 100));
        }),
        Some("soak") => soak(number(1, 1_000_000), number(2, 50_000)),
        _ => Err("usage: abi_lifecycles lifecycles N | soak STEPS EVERY".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
