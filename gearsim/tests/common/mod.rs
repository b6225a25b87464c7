//! What the command-line tests share: running the binary and an empty scratch folder per test.

#![allow(dead_code)] // each test file uses its own part

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `gearsim args` and waits for it.
pub fn gearsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gearsim"))
        .args(args)
        .output()
        .expect("gearsim runs")
}

/// A folder of the temporary directory named after `name` and this process, removed if it exists (not created).
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("geartrain-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// The relative difference |a − b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// The JSON value of the file at `path`.
pub fn json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).expect("valid JSON")
}

/// A mean boundary error cell: a number in [0, 2.5] (the swept Ω range) that equals `file`'s value, or `n/a`
/// exactly when the file has none.
pub fn check_error_cell(cell: &str, file: &serde_json::Value, name: &str) {
    match file.as_f64() {
        Some(e) => {
            let shown: f64 = cell
                .parse()
                .unwrap_or_else(|_| panic!("{name}: `{cell}` is not a number"));
            assert!((0.0..=2.5).contains(&shown), "{name}: error {shown}");
            assert!((shown - e).abs() <= 5e-4, "{name}: table {shown}, file {e}");
        }
        None => assert_eq!(cell, "n/a", "{name}"),
    }
}

/// The trimmed cells of one markdown table row `| a | b |`.
pub fn markdown_cells(line: &str) -> Vec<String> {
    line.trim_matches('|')
        .split('|')
        .map(|c| c.trim().to_string())
        .collect()
}

/// A decoded PNG: its size, its RGB pixels and the number of distinct colours.
pub struct DecodedPng {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<[u8; 3]>,
    pub colours: usize,
}

impl DecodedPng {
    /// The fraction of the pixels that are a pale tint: light (every channel ≥ 150), coloured (channels differ by
    /// ≥ 15), not white: the regime bands of a diagram over the paper's intervals.
    pub fn pale_fraction(&self) -> f64 {
        let pale = self
            .pixels
            .iter()
            .filter(|p| {
                let (lo, hi) = (*p.iter().min().unwrap(), *p.iter().max().unwrap());
                lo >= 150 && hi - lo >= 15
            })
            .count();
        pale as f64 / self.pixels.len() as f64
    }

    /// The pixels of exactly `colour`.
    pub fn count(&self, colour: &plotters::style::RGBColor) -> usize {
        self.pixels
            .iter()
            .filter(|p| **p == [colour.0, colour.1, colour.2])
            .count()
    }
}

/// The PNG at `path`, decoded.
pub fn decode_png(path: &Path) -> DecodedPng {
    let image = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8();
    let (width, height) = image.dimensions();
    let pixels: Vec<[u8; 3]> = image.pixels().map(|p| p.0).collect();
    let colours = pixels
        .iter()
        .collect::<std::collections::HashSet<_>>()
        .len();
    DecodedPng {
        width,
        height,
        pixels,
        colours,
    }
}
