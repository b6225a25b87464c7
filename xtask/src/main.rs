//! `cargo xtask fmu [--platform NAME]...`: build the release cdylib for every platform and package
//! `target/fmu/GearTrain.fmu`.
//!
//! A build script runs before the crate is linked, so it cannot zip the finished library; this post-build step
//! does. Each platform's build (`platforms.rs`) reports the cdylib's path in cargo's `compiler-artifact` message;
//! a stripped copy goes into the archive:
//!
//! ```text
//! modelDescription.xml
//! binaries/linux64/<modelIdentifier>.so     (no "lib" prefix; glibc 2.17)
//! binaries/win64/<modelIdentifier>.dll
//! documentation/index.html                  (every variable, generated from the XML)
//! resources/README.txt                      (how params_file finds files here)
//! ```
//!
//! Without `--platform` every platform is built, and a missing toolchain fails the command before anything is
//! built; `--platform linux64` (repeatable) packages only the platforms named.

mod platforms;

#[path = "../../build/model_description.rs"]
#[allow(dead_code)]
mod model_description;

use platforms::Platform;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

const XML: &str = "modelDescription/modelDescription.xml";
const PACKAGE: &str = "geartrain-fmu";
const USAGE: &str = "usage: cargo xtask fmu [--platform linux64|win64]...    (build the release cdylib for the \
                     platforms, every one by default, and write target/fmu/GearTrain.fmu)";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.split_first() {
        Some((command, rest)) if command == "fmu" => {
            parse_platforms(rest).and_then(|p| package_fmu(&p))
        }
        _ => Err(USAGE.into()),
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

/// The platforms `--platform NAME` options name, every platform when there is none.
fn parse_platforms(args: &[String]) -> Result<Vec<Platform>, String> {
    let mut platforms = Vec::new();
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        let name = match arg.strip_prefix("--platform=") {
            Some(name) => name,
            None if arg == "--platform" => args.next().ok_or(USAGE)?,
            None => return Err(format!("unknown argument \"{arg}\"\n{USAGE}")),
        };
        let platform =
            Platform::parse(name).ok_or_else(|| format!("unknown platform \"{name}\"\n{USAGE}"))?;
        if !platforms.contains(&platform) {
            platforms.push(platform);
        }
    }
    if platforms.is_empty() {
        platforms.extend(Platform::ALL);
    }
    Ok(platforms)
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

fn package_fmu(platforms: &[Platform]) -> Result<PathBuf, String> {
    let root = workspace_root();
    let xml =
        std::fs::read_to_string(root.join(XML)).map_err(|e| format!("cannot read {XML}: {e}"))?;
    let md = model_description::parse(&xml)?;
    let checked = model_description::check(&md).map_err(|errors| errors.join("\n"))?;
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let out_dir = target_dir.join("fmu");
    let fmu = out_dir.join(format!("{}.fmu", checked.model_identifier));
    // A failed build must not leave the previous archive looking like this one.
    if fmu.exists() {
        std::fs::remove_file(&fmu).map_err(|e| format!("cannot remove {}: {e}", fmu.display()))?;
    }
    let built = platforms::build_all(&root, PACKAGE, platforms, &out_dir.join("stripped"))?;
    let mut binaries = Vec::new();
    for binary in &built {
        let bytes = std::fs::read(&binary.stripped)
            .map_err(|e| format!("cannot read {}: {e}", binary.stripped.display()))?;
        eprintln!(
            "xtask: {} stripped {} (with debug info: {})",
            binary.platform.fmi_name(),
            binary.stripped.display(),
            binary.unstripped.display()
        );
        binaries.push((
            binary.platform.archive_path(&checked.model_identifier),
            bytes,
        ));
    }

    std::fs::create_dir_all(&out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let file =
        std::fs::File::create(&fmu).map_err(|e| format!("cannot create {}: {e}", fmu.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let docs = documentation(&checked);
    let mut entries: Vec<(String, &[u8])> = vec![("modelDescription.xml".into(), xml.as_bytes())];
    entries.extend(
        binaries
            .iter()
            .map(|(name, bytes)| (name.clone(), bytes.as_slice())),
    );
    entries.push(("documentation/index.html".into(), docs.as_bytes()));
    entries.push(("resources/README.txt".into(), RESOURCES_README.as_bytes()));
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(bytes)
            .map_err(|e| format!("zip {name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    Ok(fmu)
}
