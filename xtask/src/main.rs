//! `cargo xtask fmu`: build the release cdylib and package `target/fmu/GearTrain.fmu`.
//!
//! A build script runs before the crate is linked, so it cannot zip the finished library; this post-build step
//! does. It runs `cargo build --release --lib --message-format=json`, takes the cdylib's path from the
//! `compiler-artifact` message, and writes the archive:
//!
//! `binaries/linux64/<modelIdentifier>.so` (no "lib" prefix) and everything else the archive holds
//! (`fmu_contents.rs`), reproducibly (`archive.rs`: one timestamp, fixed order and permissions).

mod archive;
mod documentation;
mod fmu_contents;
mod licenses;
mod metadata;
#[path = "../../build/model_description.rs"]
#[allow(dead_code)]
mod model_description;
mod params_doc;

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

const XML: &str = "modelDescription/modelDescription.xml";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => package_fmu(),
        _ => Err("usage: cargo xtask fmu    (build the release cdylib and write target/fmu/GearTrain.fmu)".into()),
    };
    match result {
        Ok(path) => {
            println!("{}", path.display());
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The workspace root (the parent of this crate).
fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// Build the cdylib and return the path cargo reports for it.
fn build_cdylib(root: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut child = Command::new(cargo)
        .current_dir(root)
        .args([
            "build",
            "--release",
            "--lib",
            "--package",
            "geartrain-fmu",
            "--message-format=json-render-diagnostics",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    let stdout = child.stdout.take().ok_or("cargo has no stdout")?;
    let mut cdylib = None;
    for line in BufReader::new(stdout).lines() {
        let line = line.map_err(|e| format!("reading cargo's output: {e}"))?;
        let Ok(message) = serde_json::from_str::<serde_json::Value>(&line) else {
            continue;
        };
        if message["reason"] != "compiler-artifact" {
            continue;
        }
        let is_cdylib = message["target"]["kind"]
            .as_array()
            .is_some_and(|k| k.iter().any(|k| k == "cdylib"));
        if !is_cdylib {
            continue;
        }
        let files = message["filenames"].as_array().cloned().unwrap_or_default();
        cdylib = files
            .iter()
            .filter_map(|f| f.as_str())
            .find(|f| f.ends_with(".so"))
            .map(PathBuf::from);
    }
    let status = child
        .wait()
        .map_err(|e| format!("waiting for cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }
    cdylib.ok_or_else(|| "cargo reported no cdylib artifact (.so) for package geartrain".into())
}

fn package_fmu() -> Result<PathBuf, String> {
    let root = workspace_root();
    let xml =
        std::fs::read_to_string(root.join(XML)).map_err(|e| format!("cannot read {XML}: {e}"))?;
    let md = model_description::parse(&xml)?;
    let checked = model_description::check(&md).map_err(|errors| errors.join("\n"))?;
    let so = build_cdylib(&root)?;
    let binary = std::fs::read(&so).map_err(|e| format!("cannot read {}: {e}", so.display()))?;

    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let out_dir = target_dir.join("fmu");
    std::fs::create_dir_all(&out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let fmu = out_dir.join(format!("{}.fmu", checked.model_identifier));
    let epoch = archive::source_date_epoch(&root)?;
    let release = fmu_contents::release(&root, epoch)?;
    let binaries = vec![(
        format!("binaries/linux64/{}.so", checked.model_identifier),
        binary,
    )];
    let entries = fmu_contents::entries(
        &root,
        &out_dir,
        &xml,
        &checked,
        &release,
        &["x86_64-unknown-linux-gnu"],
        binaries,
    )?;
    archive::write_zip(&fmu, &entries, epoch)?;
    Ok(fmu)
}
