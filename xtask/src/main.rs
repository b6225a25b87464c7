//! `cargo xtask fmu`: build the release cdylibs and package every FMU of [`fmus::FMUS`] into `target/fmu/`
//! (`GearTrain.fmu`, `Motor.fmu`, `Load.fmu`).
//!
//! A build script runs before the crate is linked, so it cannot zip the finished library; this post-build step
//! does. It runs `cargo build --release --lib --message-format=json` for all FMU packages at once, takes each
//! cdylib's path from its `compiler-artifact` message, and writes each archive:
//!
//! ```text
//! modelDescription.xml
//! <modelIdentifier>_OspModelDescription.xml  (when the crate has one; also copied beside the .fmu for libcosim)
//! binaries/linux64/<modelIdentifier>.so     (no "lib" prefix)
//! documentation/index.html                  (every variable, generated from the XML)
//! resources/README.txt                      (GearTrain: how params_file finds files here)
//! ```

mod fmus;

use fmi_build as model_description;
use fmus::{FMUS, Fmu};
use std::collections::BTreeMap;

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use zip::write::SimpleFileOptions;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => package_fmus(),
        _ => Err("usage: cargo xtask fmu    (build the release cdylibs and write target/fmu/<Model>.fmu for GearTrain, Motor, Load)".into()),
    };
    match result {
        Ok(paths) => {
            for path in paths {
                println!("{}", path.display());
            }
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

/// Build the cdylibs of all `fmus` in one cargo run and return the path cargo reports for each, by package.
fn build_cdylibs(root: &Path, fmus: &[Fmu]) -> Result<BTreeMap<String, PathBuf>, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut args = vec!["build", "--release", "--lib"];
    for fmu in fmus {
        args.extend(["--package", fmu.package]);
    }
    args.push("--message-format=json-render-diagnostics");
    let mut child = Command::new(cargo)
        .current_dir(root)
        .args(&args)
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    let stdout = child.stdout.take().ok_or("cargo has no stdout")?;
    let mut cdylibs = BTreeMap::new();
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
        let so = files
            .iter()
            .filter_map(|f| f.as_str())
            .find(|f| f.ends_with(".so"));
        // The library target of a package is named after it, with '_' for '-'.
        if let (Some(so), Some(name)) = (so, message["target"]["name"].as_str()) {
            cdylibs.insert(name.replace('_', "-"), PathBuf::from(so));
        }
    }
    let status = child
        .wait()
        .map_err(|e| format!("waiting for cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }
    for fmu in fmus {
        if !cdylibs.contains_key(fmu.package) {
            return Err(format!(
                "cargo reported no cdylib artifact (.so) for package {}",
                fmu.package
            ));
        }
    }
    Ok(cdylibs)
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `documentation/index.html`: one table row per variable, straight from the checked model description.
fn documentation(d: &model_description::CheckedDescription, fmu: &Fmu) -> String {
    let mut html = String::new();
    html.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{} FMU</title>\n",
        html_escape(&d.model_name)
    ));
    html.push_str(
        "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #999;\
         padding:2px 6px;text-align:left;vertical-align:top}th{background:#eee}</style></head>\n<body>\n",
    );
    html.push_str(&format!(
        "<h1>{} (FMI 2.0 Co-Simulation)</h1>\n",
        html_escape(&d.model_name)
    ));
    html.push_str(&format!(
        "<p>GUID <code>{}</code>, model identifier <code>{}</code>.</p>\n",
        html_escape(&d.guid),
        html_escape(&d.model_identifier)
    ));
    html.push_str(fmu.about);
    html.push_str(&format!(
        "<h2>Variables ({})</h2>\n<table>\n",
        d.variables.len()
    ));
    html.push_str(
        "<tr><th>#</th><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>variability</th>\
         <th>unit</th><th>start</th><th>min</th><th>max</th><th>description</th></tr>\n",
    );
    for v in &d.variables {
        let a = &v.attributes;
        let opt = |x: &Option<String>| html_escape(x.as_deref().unwrap_or(""));
        let ty = match &a.declared_type {
            Some(t) => format!("{:?} ({t})", v.base_type),
            None => format!("{:?}", v.base_type),
        };
        let unit = match (&a.unit, &a.display_unit) {
            (Some(u), Some(d)) => format!("{u} (display {d})"),
            (Some(u), None) => u.clone(),
            _ => String::new(),
        };
        html.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.index,
            html_escape(&v.name),
            v.value_reference,
            html_escape(&ty),
            html_escape(&v.causality),
            html_escape(&v.variability),
            html_escape(&unit),
            opt(&a.start),
            opt(&a.min),
            opt(&a.max),
            html_escape(&v.description)
        ));
    }
    html.push_str("</table>\n");
    for (name, items) in &d.enumerations {
        html.push_str(&format!(
            "<h3>Enumeration {}</h3>\n<ul>\n",
            html_escape(name)
        ));
        for (item, value, description) in items {
            html.push_str(&format!(
                "<li><code>{value}</code> {}: {}</li>\n",
                html_escape(item),
                html_escape(description)
            ));
        }
        html.push_str("</ul>\n");
    }
    html.push_str("</body>\n</html>\n");
    html
}

/// Build every FMU of the table and write its archive; returns the archives' paths.
fn package_fmus() -> Result<Vec<PathBuf>, String> {
    let root = workspace_root();
    // Check every model description before the (long) build.
    let mut checked = Vec::new();
    for fmu in FMUS {
        let xml = root
            .join(fmu.model_description_dir)
            .join("modelDescription.xml");
        let d = model_description::read_and_check(&xml).map_err(|errors| errors.join("\n"))?;
        if d.model_identifier != fmu.model_identifier {
            return Err(format!(
                "{}: modelIdentifier is \"{}\", the FMU table (xtask/src/fmus.rs) says \"{}\"",
                xml.display(),
                d.model_identifier,
                fmu.model_identifier
            ));
        }
        checked.push(d);
    }
    let cdylibs = build_cdylibs(&root, FMUS)?;
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let out_dir = target_dir.join("fmu");
    std::fs::create_dir_all(&out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    FMUS.iter()
        .zip(&checked)
        .map(|(fmu, d)| package_fmu(&root, &out_dir, fmu, d, &cdylibs[fmu.package]))
        .collect()
}

/// Read a file of the workspace.
fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// Write `<out_dir>/<modelIdentifier>.fmu` (and the OSP description beside it, where libcosim looks for it).
fn package_fmu(
    root: &Path,
    out_dir: &Path,
    fmu: &Fmu,
    checked: &model_description::CheckedDescription,
    so: &Path,
) -> Result<PathBuf, String> {
    let id = fmu.model_identifier;
    let md_dir = root.join(fmu.model_description_dir);
    let xml = read(&md_dir.join("modelDescription.xml"))?;
    let binary = read(so)?;
    let osp_name = format!("{id}_OspModelDescription.xml");
    let osp = md_dir.join(&osp_name);
    let osp = if osp.exists() {
        Some(read(&osp)?)
    } else {
        None
    };
    let docs = documentation(checked, fmu);

    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), &xml),
        (format!("binaries/linux64/{id}.so"), &binary),
        ("documentation/index.html".into(), docs.as_bytes()),
    ];
    if let Some(osp) = &osp {
        entries.push((osp_name.clone(), osp));
        let beside = out_dir.join(&osp_name);
        std::fs::write(&beside, osp)
            .map_err(|e| format!("cannot write {}: {e}", beside.display()))?;
    }
    if let Some(readme) = fmu.resources_readme {
        entries.push(("resources/README.txt".into(), readme.as_bytes()));
    }

    let path = out_dir.join(format!("{id}.fmu"));
    let file = std::fs::File::create(&path)
        .map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(bytes)
            .map_err(|e| format!("zip {name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    Ok(path)
}
