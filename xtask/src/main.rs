//! `cargo xtask fmu [--platform NAME]...`: build the release cdylibs for every platform and package every FMU of
//! [`fmus::FMUS`] into `target/fmu/`: the FMI 2.0 archives `GearTrain.fmu`, `Motor.fmu`, `Load.fmu` (linux64,
//! win64) and their FMI 3.0 twins `GearTrain-fmi3.fmu`, `Motor-fmi3.fmu`, `Load-fmi3.fmu` (x86_64-linux,
//! x86_64-windows, aarch64-linux). Each library exports both standards' functions, so one build per platform feeds
//! both archives; the FMI 3.0 model description is generated from the FMI 2.0 one (`fmi_build::fmi3`).
//!
//! A build script runs before the crate is linked, so it cannot zip the finished library; this post-build step
//! does. Each platform's build (`platforms.rs`) reports each cdylib's path in cargo's `compiler-artifact` message;
//! a stripped copy goes into the archive:
//!
//! ```text
//! modelDescription.xml                      (with the release attributes stamped in: metadata.rs)
//! binaries/linux64/<modelIdentifier>.so     (no "lib" prefix; glibc 2.17)
//! binaries/win64/<modelIdentifier>.dll
//! <modelIdentifier>_OspModelDescription.xml  (when the crate has one; also copied beside the .fmu for libcosim)
//! terminalsAndIcons/terminalsAndIcons.xml   (when the crate has one: the flange terminals, terminals.rs)
//! ...                                       (the FMU's own contents, fmus.rs: GearTrain's in fmu_contents.rs;
//!                                            the others get documentation/index.html listing every variable)
//! documentation/licenses/...                (the licence texts of every crate in the binaries: licenses.rs)
//! ```
//!
//! An FMI 3.0 archive holds the same entries, except: its `modelDescription.xml` is the generated FMI 3.0 one, the
//! binaries are under the platform tuples (`binaries/x86_64-linux/…`), and it carries no OSP description and no
//! reference result (both name the FMI 2.0 variables).
//!
//! The archive is reproducible (`archive.rs`: one timestamp from the commit, fixed order and permissions).
//!
//! Without `--platform` every platform is built, and a missing toolchain fails the command before anything is
//! built; `--platform linux64` (repeatable) packages only the platforms named (`aarch64-linux` goes into the FMI
//! 3.0 archives only). `--native` builds linux64 with this machine's own toolchain and glibc instead of zig against
//! glibc 2.17 (`platforms.rs`) and writes the FMI 2.0 archives only: what the main job packages.

mod archive;
mod documentation;
mod fmu_contents;
mod fmus;
mod licenses;
mod metadata;
mod params_doc;
mod platforms;
mod section_references;
mod terminals;

use fmi_build as model_description;
use fmus::{Contents, FMUS, Fmu};
use platforms::{Binary, Linux64Build, Platform};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask fmu [--platform linux64|win64|aarch64-linux]... [--native]    (build the \
                     release cdylibs for the platforms, every one by default, and write target/fmu/<Model>.fmu (FMI \
                     2.0: linux64, win64) and target/fmu/<Model>-fmi3.fmu (FMI 3.0: every platform) for GearTrain, \
                     Motor, Load; --native: linux64 with this machine's toolchain and glibc, not zig against glibc \
                     2.17, and the FMI 2.0 archives only)";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.split_first() {
        Some((command, rest)) if command == "fmu" => {
            parse_arguments(rest).and_then(|(p, linux64)| package_fmus(&p, linux64))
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

/// The platforms `--platform NAME` options name (every platform when there is none) and how linux64 is built.
fn parse_arguments(args: &[String]) -> Result<(Vec<Platform>, Linux64Build), String> {
    let mut platforms = Vec::new();
    let mut linux64 = Linux64Build::Portable;
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        if arg == "--native" {
            linux64 = Linux64Build::Native;
            continue;
        }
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
    if linux64 == Linux64Build::Native {
        // No FMI 3.0 archive is written, so nothing needs the aarch64 library.
        platforms.retain(|p| p.in_fmi2());
    }
    Ok((platforms, linux64))
}

/// Build every FMU of the table for `platforms` and write its archive; returns the archives' paths.
fn package_fmus(platforms: &[Platform], linux64: Linux64Build) -> Result<Vec<PathBuf>, String> {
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
    let epoch = archive::source_date_epoch(&root)?;
    let mut paths = Vec::new();
    let with_fmi3 = linux64 == Linux64Build::Portable;
    for (fmu, d) in FMUS.iter().zip(&checked) {
        let path = out_dir.join(format!("{}.fmu", fmu.model_identifier));
        let fmi3_path = out_dir.join(format!("{}-fmi3.fmu", fmu.model_identifier));
        // A failed build must not leave the previous archive looking like this one.
        for path in [&path, &fmi3_path] {
            if path.exists() {
                std::fs::remove_file(path)
                    .map_err(|e| format!("cannot remove {}: {e}", path.display()))?;
            }
        }
        let built = platforms::build_all(
            &root,
            fmu.package,
            platforms,
            linux64,
            &out_dir.join("stripped"),
            epoch,
        )?;
        for binary in &built {
            eprintln!(
                "xtask: {} {} stripped {} (with debug info: {})",
                fmu.model_identifier,
                binary.platform.fmi_name(),
                binary.stripped.display(),
                binary.unstripped.display()
            );
        }
        let work_dir = out_dir.join(fmu.model_identifier);
        std::fs::create_dir_all(&work_dir)
            .map_err(|e| format!("cannot create {}: {e}", work_dir.display()))?;
        let package = Package {
            root: &root,
            work_dir: &work_dir,
            epoch,
        };
        let fmi2: Vec<&Binary> = built.iter().filter(|b| b.platform.in_fmi2()).collect();
        if !fmi2.is_empty() {
            paths.push(package.write(&path, fmu, d, &fmi2, Standard::Fmi2)?);
        }
        if with_fmi3 {
            let all: Vec<&Binary> = built.iter().collect();
            paths.push(package.write(&fmi3_path, fmu, d, &all, Standard::Fmi3)?);
        }
    }
    Ok(paths)
}

/// Read a file of the workspace.
fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// The FMI version of an archive.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Standard {
    Fmi2,
    Fmi3,
}

/// What `documentation/index.html` of an FMI 3.0 archive says before its variable list, which names the FMI 2.0
/// variables.
const FMI3_DOCUMENTATION_NOTE: &str = "<p><strong>This is the FMI 3.0 archive.</strong> Its variables are those \
listed below with FMI 3.0 names and value references (modelDescription.xml): the four planets' elements \
<code>x_sp1</code> &hellip; <code>x_sp4</code> form the array <code>x_sp</code> of four, and so on for every \
per-planet quantity; a Real keeps its value reference, Integer and Enumeration variables add 10000, Boolean 20000, \
String 30000; <code>time</code> (value reference 0) is the independent variable. The FMI 2.0 archive of the same \
model carries the same library for linux64 and win64.</p>\n";

/// What every archive of one packaging run shares.
struct Package<'a> {
    root: &'a Path,
    /// Where generated files of this FMU go before they are archived.
    work_dir: &'a Path,
    /// The source time (SOURCE_DATE_EPOCH or the commit date) of every entry and of `generationDateAndTime`.
    epoch: i64,
}

impl Package<'_> {
    /// Write the archive `path` (and the OSP description beside it, where libcosim looks for it).
    fn write(
        &self,
        path: &Path,
        fmu: &Fmu,
        checked: &model_description::CheckedDescription,
        binaries: &[&Binary],
        standard: Standard,
    ) -> Result<PathBuf, String> {
        let id = fmu.model_identifier;
        let md_dir = self.root.join(fmu.model_description_dir);
        let mut xml = String::from_utf8(read(&md_dir.join("modelDescription.xml"))?)
            .map_err(|e| format!("{}: {e}", md_dir.display()))?;
        if standard == Standard::Fmi3 {
            xml = model_description::fmi3::model_description(&xml).map_err(|errors| {
                format!("{id}: FMI 3.0 model description: {}", errors.join("; "))
            })?;
        }
        let release = metadata::release(&self.root.join(fmu.package_dir), id, self.epoch)?;
        let mut entries = vec![(
            "modelDescription.xml".to_string(),
            metadata::stamp(&xml, &release)?.into_bytes(),
        )];
        for binary in binaries {
            let entry = match standard {
                Standard::Fmi2 => binary.platform.archive_path(id),
                Standard::Fmi3 => binary.platform.fmi3_archive_path(id),
            };
            entries.push((entry, read(&binary.stripped)?));
        }
        let osp_name = format!("{id}_OspModelDescription.xml");
        let osp = md_dir.join(&osp_name);
        if osp.exists() && standard == Standard::Fmi2 {
            let osp = read(&osp)?;
            let beside = path.with_file_name(&osp_name);
            std::fs::write(&beside, &osp)
                .map_err(|e| format!("cannot write {}: {e}", beside.display()))?;
            entries.push((osp_name, osp));
        }
        let variables = checked.variables.iter().map(|v| v.name.as_str());
        entries.extend(terminals::entry(&md_dir, variables)?);
        let contents_start = entries.len();
        match &fmu.contents {
            Contents::Own(contents) => entries.extend(contents(self.root, self.work_dir, checked)?),
            Contents::VariableList { about } => entries.extend([
                (
                    "documentation/index.html".to_string(),
                    documentation::variable_list_html(checked, about).into_bytes(),
                ),
                // fmi2Instantiate refuses a resource location whose folder is missing, and importers pass one.
                (
                    "resources/README.txt".to_string(),
                    format!(
                        "{id} reads no files; this folder is the one its resource location names.\n"
                    )
                    .into_bytes(),
                ),
            ]),
        }
        if standard == Standard::Fmi3 {
            entries = fmi3_contents(entries, contents_start);
        }
        let targets: Vec<&str> = binaries.iter().map(|b| b.platform.rust_target()).collect();
        let manifests = binaries
            .iter()
            .copied()
            .flat_map(|b| b.manifests.iter().cloned())
            .collect();
        let sources = licenses::source_dirs(&manifests)?;
        let crates = licenses::collect(self.root, fmu.package, &targets, &sources)?;
        eprintln!(
            "xtask: {id} links {} crates; their licence texts go into documentation/licenses/",
            crates.len()
        );
        entries.extend(licenses::entries(&crates, fmu.package, id));
        archive::write_zip(path, &entries, self.epoch)?;
        Ok(path.to_path_buf())
    }
}

/// The FMU's own entries (from index `contents_start` on) as an FMI 3.0 archive holds them: without the reference
/// result, and with the documentation saying how the FMI 3.0 variables relate to the variable list.
fn fmi3_contents(entries: Vec<(String, Vec<u8>)>, contents_start: usize) -> Vec<(String, Vec<u8>)> {
    entries
        .into_iter()
        .enumerate()
        .filter(|(i, (name, _))| {
            *i < contents_start || !name.starts_with(fmu_contents::REFERENCE_DIR)
        })
        .map(|(_, (name, bytes))| {
            if name != "documentation/index.html" {
                return (name, bytes);
            }
            let html = String::from_utf8_lossy(&bytes);
            let html = match html.find("<body>") {
                Some(at) => {
                    let at = at + "<body>".len();
                    format!("{}\n{FMI3_DOCUMENTATION_NOTE}{}", &html[..at], &html[at..])
                }
                None => format!("{FMI3_DOCUMENTATION_NOTE}{html}"),
            };
            (name, html.into_bytes())
        })
        .collect()
}
