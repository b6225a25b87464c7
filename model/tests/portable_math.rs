//! The model calls its transcendental functions through `src/math.rs` (the pure-Rust libm) only: a call of
//! `f64::sin` and its kin, which the platform's C math library answers, would let linux64 and win64 part in the
//! last bits (and chaotic trajectories after that). Finds such calls in the library's sources.

use std::path::Path;

const PLATFORM_MATH: &[&str] = &[
    "sin", "cos", "tan", "sin_cos", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
    "asinh", "acosh", "atanh", "exp", "exp2", "exp_m1", "ln", "ln_1p", "log", "log2", "log10",
    "powf", "hypot", "cbrt",
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `.name(` calls of the listed methods in the code part of a line (comments cut off).
fn platform_math_calls(line: &str) -> Vec<&'static str> {
    let code = line.split("//").next().unwrap_or("");
    PLATFORM_MATH
        .iter()
        .copied()
        .filter(|name| {
            code.match_indices(&format!(".{name}(")).next().is_some()
                || code.contains(&format!("f64::{name}("))
        })
        .collect()
}

#[test]
fn the_detector_finds_a_platform_call() {
    assert_eq!(
        platform_math_calls("let y = (2.0 * x).sin_cos();"),
        ["sin_cos"]
    );
    assert_eq!(
        platform_math_calls("a.hypot(b) + f64::ln(c)"),
        ["ln", "hypot"]
    );
    assert!(platform_math_calls("math::sin(x) // not x.cos()").is_empty());
}

#[test]
fn the_model_uses_no_platform_math() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    assert!(files.len() > 20, "found only {} source files", files.len());
    let mut found = Vec::new();
    for file in files.iter().filter(|f| !f.ends_with("math.rs")) {
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in text.lines().enumerate() {
            for name in platform_math_calls(line) {
                found.push(format!(
                    "{}:{}: .{name}( — use math::{name}",
                    file.display(),
                    n + 1
                ));
            }
        }
    }
    assert!(
        found.is_empty(),
        "platform math in the model:\n{}",
        found.join("\n")
    );
}
