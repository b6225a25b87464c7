//! CPU-time clocks shared by the benchmarks: other processes on a shared machine inflate wall times far more than
//! the CPU time of the measuring thread or process.

/// CPU time of this thread [s] (0 where /proc is missing: then only the wall times mean something).
pub fn thread_cpu_seconds() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| {
            s.split_whitespace()
                .next()
                .and_then(|v| v.parse::<f64>().ok())
        })
        .map_or(0.0, |ns| ns * 1e-9)
}

/// User + system CPU time of the whole process, all threads [s] (0 if unavailable).
#[allow(dead_code)] // not every benchmark times a multi-threaded run
pub fn process_cpu_seconds() -> f64 {
    // SAFETY: getrusage only writes the struct it is given.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut usage) } != 0 {
        return 0.0;
    }
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    secs(usage.ru_utime) + secs(usage.ru_stime)
}
