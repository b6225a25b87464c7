//! `cargo xtask fmu [--platform NAME]...`: build the release cdylibs for every platform and package every FMU of
//! [`fmus::FMUS`] into `target/fmu/` (`GearTrain.fmu`, `Motor.fmu`, `Load.fmu`).
//!
//! A build script runs before the crate is linked, so it cannot zip the finished library; this post-build step
//! does. Each platform's build (`platforms.rs`) reports each cdylib's path in cargo's `compiler-artifact` message;
//! a stripped copy goes into the archive:
//!
//! ```text
//! modelDescription.xml
//! <modelIdentifier>_OspModelDescription.xml  (when the crate has one; also copied beside the .fmu for libcosim)
//! binaries/linux64/<modelIdentifier>.so     (no "lib" prefix; glibc 2.17)
//! binaries/win64/<modelIdentifier>.dll
//! documentation/index.html                  (every variable, generated from the XML)
//! resources/README.txt                      (GearTrain: how params_file finds files here)
//! ```
//!
//! Without `--platform` every platform is built, and a missing toolchain fails the command before anything is
//! built; `--platform linux64` (repeatable) packages only the platforms named.

mod fmus;
mod platforms;

use fmi_build as model_description;
use fmus::{FMUS, Fmu};
use platforms::{Binary, Platform};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

const USAGE: &str = "usage: cargo xtask fmu [--platform linux64|win64]...    (build the release cdylibs for the \
                     platforms, every one by default, and write target/fmu/<Model>.fmu for GearTrain, Motor, Load)";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.split_first() {
        Some((command, rest)) if command == "fmu" => {
            parse_platforms(rest).and_then(|p| package_fmus(&p))
        }
        _ => Err(USAGE.into()),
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

/// Build every FMU of the table for `platforms` and write its archive; returns the archives' paths.
fn package_fmus(platforms: &[Platform]) -> Result<Vec<PathBuf>, String> {
    let root = workspace_root();
    // Check every model description before the (long) builds.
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
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let out_dir = target_dir.join("fmu");
    std::fs::create_dir_all(&out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let mut paths = Vec::new();
    for (fmu, d) in FMUS.iter().zip(&checked) {
        let path = out_dir.join(format!("{}.fmu", fmu.model_identifier));
        // A failed build must not leave the previous archive looking like this one.
        if path.exists() {
            std::fs::remove_file(&path)
                .map_err(|e| format!("cannot remove {}: {e}", path.display()))?;
        }
        let built = platforms::build_all(&root, fmu.package, platforms, &out_dir.join("stripped"))?;
        for binary in &built {
            eprintln!(
                "xtask: {} {} stripped {} (with debug info: {})",
                fmu.model_identifier,
                binary.platform.fmi_name(),
                binary.stripped.display(),
                binary.unstripped.display()
            );
        }
        paths.push(package_fmu(&root, &path, fmu, d, &built)?);
    }
    Ok(paths)
}

/// Read a file of the workspace.
fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// Write the archive `path` (and the OSP description beside it, where libcosim looks for it).
fn package_fmu(
    root: &Path,
    path: &Path,
    fmu: &Fmu,
    checked: &model_description::CheckedDescription,
    binaries: &[Binary],
) -> Result<PathBuf, String> {
    let id = fmu.model_identifier;
    let md_dir = root.join(fmu.model_description_dir);
    let xml = read(&md_dir.join("modelDescription.xml"))?;
    let mut libraries = Vec::new();
    for binary in binaries {
        libraries.push((binary.platform.archive_path(id), read(&binary.stripped)?));
    }
    let osp_name = format!("{id}_OspModelDescription.xml");
    let osp = md_dir.join(&osp_name);
    let osp = if osp.exists() {
        Some(read(&osp)?)
    } else {
        None
    };
    let docs = documentation(checked, fmu);

    let mut entries: Vec<(String, &[u8])> = vec![("modelDescription.xml".into(), &xml)];
    entries.extend(
        libraries
            .iter()
            .map(|(name, bytes)| (name.clone(), bytes.as_slice())),
    );
    entries.push(("documentation/index.html".into(), docs.as_bytes()));
    if let Some(osp) = &osp {
        entries.push((osp_name.clone(), osp));
        let beside = path.with_file_name(&osp_name);
        std::fs::write(&beside, osp)
            .map_err(|e| format!("cannot write {}: {e}", beside.display()))?;
    }
    if let Some(readme) = fmu.resources_readme {
        entries.push(("resources/README.txt".into(), readme.as_bytes()));
    }

    let file = std::fs::File::create(path)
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
    Ok(path.to_path_buf())
}
