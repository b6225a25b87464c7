//! `cargo xtask fmu`: build the release cdylib and package `target/fmu/GearTrain.fmu`.
//!
//! A build script runs before the crate is linked, so it cannot zip the finished library; this post-build step
//! does. It runs `cargo build --release --lib --message-format=json`, takes the cdylib's path from the
//! `compiler-artifact` message, and writes the archive:
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/<modelIdentifier>.so     (no "lib" prefix)
//! documentation/index.html                  (every variable, generated from the XML)
//! resources/README.txt                      (how params_file finds files here)
//! <modelIdentifier>_OspModelDescription.xml (OSP-IS ports, when modelDescription/ has one)
//! ```

#[path = "../../build/model_description.rs"]
#[allow(dead_code)]
mod model_description;

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use zip::write::SimpleFileOptions;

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

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `documentation/index.html`: one table row per variable, straight from the checked model description.
fn documentation(d: &model_description::CheckedDescription) -> String {
    let mut html = String::new();
    html.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>GearTrain FMU</title>\n");
    html.push_str(
        "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #999;\
         padding:2px 6px;text-align:left;vertical-align:top}th{background:#eee}</style></head>\n<body>\n",
    );
    html.push_str(&format!(
        "<h1>{} (FMI 2.0 Co-Simulation)</h1>\n",
        html_escape(&d.model_name)
    ));
    html.push_str(&format!(
        "<p>GUID <code>{}</code>, model identifier <code>{}</code>. Torsional model of a two-stage spur + \
         4-planet gear train with a cracked tooth on I1 and flash-temperature mesh stiffness. The FMU time is in \
         seconds; internally the dimensionless time is &tau; = &omega;<sub>e</sub> t. Inputs are held over each \
         communication step; the internal Dormand&ndash;Prince integrator reaches exactly t + h. A change of a \
         crack input rebuilds the mesh tables. An integrator failure returns fmi2Discard with the last good state \
         kept (fmi2GetRealStatus(fmi2LastSuccessfulTime)).</p>\n",
        html_escape(&d.guid),
        html_escape(&d.model_identifier)
    ));
    html.push_str(
        "<p><code>params_file</code> loads a full parameter set (TOML or JSON); a relative path is taken from the \
         FMU's <code>resources/</code> directory. Parameters set explicitly override the file; the loads, the \
         excitation and the crack always come from the inputs.</p>\n",
    );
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

const RESOURCES_README: &str = "Files placed here can be named in the params_file parameter by a relative path.\n\
A parameter file is the TOML or JSON form of GearTrainParams (MODEL.md section 2); missing fields take the paper's values.\n";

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
    let file =
        std::fs::File::create(&fmu).map_err(|e| format!("cannot create {}: {e}", fmu.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let docs = documentation(&checked);
    let entries: [(String, &[u8]); 4] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (
            format!("binaries/linux64/{}.so", checked.model_identifier),
            &binary,
        ),
        ("documentation/index.html".into(), docs.as_bytes()),
        ("resources/README.txt".into(), RESOURCES_README.as_bytes()),
    ];
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(bytes)
            .map_err(|e| format!("zip {name}: {e}"))?;
    }
    // The OSP-IS description at the archive root, when the model has one (libcosim bonds the FMU by its ports).
    let osp = format!("{}_OspModelDescription.xml", checked.model_identifier);
    if let Ok(bytes) = std::fs::read(root.join("modelDescription").join(&osp)) {
        zip.start_file(osp.as_str(), options)
            .map_err(|e| format!("zip {osp}: {e}"))?;
        zip.write_all(&bytes)
            .map_err(|e| format!("zip {osp}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    Ok(fmu)
}
