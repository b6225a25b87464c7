//! Plain progress lines of the long subcommands, each with the seconds since the start.

use std::time::Instant;

/// Plain progress lines with the time since the start (readable in a log file, unlike a progress bar).
pub struct Progress {
    started: Instant,
    command: &'static str,
}

impl Progress {
    pub fn start() -> Self {
        Self::named("reproduce")
    }

    /// The progress of the subcommand `command`.
    pub fn named(command: &'static str) -> Self {
        Self {
            started: Instant::now(),
            command,
        }
    }

    /// Seconds since the start.
    pub fn seconds(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Prints "gearsim <command> [  12 s]: message" to stderr.
    pub fn note(&self, message: &str) {
        eprintln!(
            "gearsim {} [{:5.0} s]: {message}",
            self.command,
            self.seconds()
        );
    }
}
