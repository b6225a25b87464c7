//! The FMU's cdylib links no command-line, plotting or terminal-progress crate and no system font library, and nothing in the
//! workspace needs fontconfig or freetype (plotters draws text with the embedded font through ab_glyph): checked on
//! `cargo tree` of the locked workspace, offline.

use std::process::Command;

/// The normal (non-dev, non-build) dependency tree of `package`, one crate name per line.
fn normal_tree(package: &str) -> Vec<String> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root");
    let out = Command::new(env!("CARGO"))
        .current_dir(root)
        .args([
            "tree",
            "--offline",
            "--locked",
            "-p",
            package,
            "-e",
            "normal",
        ])
        .args(["--prefix", "none", "--format", "{p}"])
        .output()
        .expect("cargo tree runs");
    assert!(
        out.status.success(),
        "cargo tree -p {package}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .map(str::to_string)
        .collect()
}

/// System font libraries (and their Rust bindings) a fresh machine may lack.
const FONT_LIBRARIES: [&str; 6] = [
    "yeslogic-fontconfig-sys",
    "servo-fontconfig",
    "servo-fontconfig-sys",
    "freetype-sys",
    "freetype-rs",
    "font-kit",
];

/// The command line, its plots and the sweep's terminal progress bar (with its terminal crate).
const CLI_CRATES: [&str; 4] = ["clap", "plotters", "indicatif", "console"];

#[test]
fn the_fmu_links_no_cli_plotting_progress_or_font_crate() {
    let tree = normal_tree("geartrain-fmu");
    assert!(tree.iter().any(|c| c == "geartrain"), "{tree:?}");
    for banned in CLI_CRATES.iter().chain(FONT_LIBRARIES.iter()) {
        assert!(
            !tree.iter().any(|c| c == banned),
            "geartrain-fmu depends on {banned}: {tree:?}"
        );
    }
}

#[test]
fn gearsim_draws_without_system_font_libraries() {
    let tree = normal_tree("gearsim");
    // the banned list of the FMU is not vacuous: gearsim has every crate of it
    for wanted in CLI_CRATES {
        assert!(tree.iter().any(|c| c == wanted), "{wanted}: {tree:?}");
    }
    assert!(tree.iter().any(|c| c == "ab_glyph"), "{tree:?}");
    for banned in FONT_LIBRARIES {
        assert!(
            !tree.iter().any(|c| c == banned),
            "gearsim depends on {banned}: {tree:?}"
        );
    }
}
