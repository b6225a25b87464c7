//! `documentation/licenses/`: the project's licence and the licence texts of every crate built into the FMU
//! binaries, collected at packaging time from the dependency graph and the build that just ran.
//!
//! The crates are those of `cargo tree -p <FMU package> -e normal --target T` (the normal dependencies,
//! proc-macros included, for every target packaged), with the licence expression and repository of each manifest.
//! Each crate's source directory is the one the build compiled (the `manifest_path` of cargo's `compiler-artifact`
//! messages, [`crate::platforms::Built`]), from which every `LICENSE*`, `LICENCE*`, `COPYING*`, `COPYRIGHT*` and
//! `NOTICE*` file is copied; the workspace's own crates (`cargo metadata --no-deps`) carry the root's licence files.
//! Nothing here reads a crate the build did not fetch, so packaging works in a cargo home that holds only what the
//! packaged targets need. A crate without any licence file, or one of the tree that the build did not compile,
//! fails the packaging, so the listing is never silently incomplete.

use crate::documentation::html_escape;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

/// One crate built into the binaries.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct Crate {
    pub name: String,
    pub version: String,
    /// The SPDX licence expression of its manifest.
    pub license: String,
    pub repository: String,
    /// The licence files, as (file name, contents).
    pub files: Vec<(String, Vec<u8>)>,
}

impl Crate {
    /// The folder of its files below `documentation/licenses/`.
    pub fn folder(&self) -> String {
        format!("{}-{}", self.name, self.version)
    }
}

/// A crate's name and version, the key of a crate in the tree and in the build.
pub type CrateKey = (String, String);

/// What `cargo tree` says of one crate: its licence expression and repository (empty when the manifest has none).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TreeEntry {
    pub license: String,
    pub repository: String,
}

fn cargo() -> Command {
    Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
}

fn run(command: &mut Command) -> Result<String, String> {
    let out = command
        .output()
        .map_err(|e| format!("cannot run {command:?}: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{command:?} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    String::from_utf8(out.stdout).map_err(|e| format!("{command:?}: output is not UTF-8: {e}"))
}

/// Every crate of `cargo tree -p <package> -e normal` for the targets, with its licence and repository.
pub fn crates_in_tree(
    root: &Path,
    package: &str,
    targets: &[&str],
) -> Result<BTreeMap<CrateKey, TreeEntry>, String> {
    let mut crates = BTreeMap::new();
    for target in targets {
        let text = run(cargo().current_dir(root).args([
            "tree",
            "--locked",
            "--package",
            package,
            "--edges",
            "normal",
            "--prefix",
            "none",
            "--format",
            "{p}\t{l}\t{r}",
            "--target",
            target,
        ]))?;
        for line in text.lines().filter(|l| !l.trim().is_empty()) {
            let mut fields = line.split('\t');
            let (Some(id), Some(license), Some(repository)) =
                (fields.next(), fields.next(), fields.next())
            else {
                return Err(format!("cargo tree printed an unexpected line: {line}"));
            };
            let mut words = id.split_whitespace();
            let (Some(name), Some(version)) = (words.next(), words.next()) else {
                return Err(format!("cargo tree printed an unexpected line: {line}"));
            };
            let version = version.strip_prefix('v').unwrap_or(version);
            crates.insert(
                (name.to_string(), version.to_string()),
                TreeEntry {
                    license: license.trim().to_string(),
                    repository: repository.trim().to_string(),
                },
            );
        }
    }
    Ok(crates)
}

/// (name, version) of the workspace's own packages: `cargo metadata --no-deps`, which reads only the workspace's
/// manifests.
fn workspace_packages(root: &Path) -> Result<BTreeSet<CrateKey>, String> {
    let metadata = run(cargo().current_dir(root).args([
        "metadata",
        "--no-deps",
        "--offline",
        "--format-version",
        "1",
    ]))?;
    let metadata: serde_json::Value =
        serde_json::from_str(&metadata).map_err(|e| format!("cargo metadata: {e}"))?;
    Ok(metadata["packages"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|p| {
            let text = |key: &str| p[key].as_str().unwrap_or("").to_string();
            (text("name"), text("version"))
        })
        .collect())
}

/// The (name, version) of the package whose manifest is `manifest` (a crate's `Cargo.toml` as cargo reported it).
fn manifest_key(manifest: &Path) -> Result<CrateKey, String> {
    let text = std::fs::read_to_string(manifest)
        .map_err(|e| format!("cannot read {}: {e}", manifest.display()))?;
    let value: toml::Table =
        toml::from_str(&text).map_err(|e| format!("{}: {e}", manifest.display()))?;
    let field = |key: &str| {
        value
            .get("package")
            .and_then(|p| p.get(key))
            .and_then(|v| v.as_str())
            .map(str::to_string)
            .ok_or_else(|| format!("{}: no package.{key}", manifest.display()))
    };
    Ok((field("name")?, field("version")?))
}

/// The source directory of every crate whose manifest the build reported, by (name, version).
pub fn source_dirs(manifests: &BTreeSet<PathBuf>) -> Result<BTreeMap<CrateKey, PathBuf>, String> {
    manifests
        .iter()
        .map(|manifest| {
            let dir = manifest
                .parent()
                .ok_or_else(|| format!("{} has no folder", manifest.display()))?;
            Ok((manifest_key(manifest)?, dir.to_path_buf()))
        })
        .collect()
}

/// Is this file name a licence, copyright or notice text?
fn is_licence_file(name: &str) -> bool {
    let upper = name.to_ascii_uppercase();
    ["LICENSE", "LICENCE", "COPYING", "COPYRIGHT", "NOTICE"]
        .iter()
        .any(|prefix| upper.starts_with(prefix))
}

/// The licence files of the folder `dir`, as (file name, contents), sorted by name.
fn licence_files(dir: &Path) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut files = Vec::new();
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if is_licence_file(&name) && entry.path().is_file() {
            let bytes = std::fs::read(entry.path())
                .map_err(|e| format!("cannot read {}: {e}", entry.path().display()))?;
            files.push((name, bytes));
        }
    }
    files.sort();
    Ok(files)
}

/// The crates of `package`'s tree with their licence expression and texts; `sources` are the source directories
/// of the crates the build compiled ([`source_dirs`]). The workspace's own crates carry the project licence, the
/// repository root's `LICENSE-MIT` and `LICENSE-APACHE`.
pub fn collect(
    root: &Path,
    package: &str,
    targets: &[&str],
    sources: &BTreeMap<CrateKey, PathBuf>,
) -> Result<Vec<Crate>, String> {
    let wanted = crates_in_tree(root, package, targets)?;
    let workspace = workspace_packages(root)?;
    let mut crates = Vec::with_capacity(wanted.len());
    for ((name, version), entry) in wanted {
        let key = (name, version);
        let source_dir = if workspace.contains(&key) {
            root
        } else {
            sources.get(&key).ok_or_else(|| {
                format!(
                    "crate {} {} of cargo tree -p {package} is not among the crates the build compiled",
                    key.0, key.1
                )
            })?
        };
        let files = licence_files(source_dir)?;
        if files.is_empty() {
            return Err(format!(
                "crate {} {} (licence {}) has no licence file in {}",
                key.0,
                key.1,
                entry.license,
                source_dir.display()
            ));
        }
        let license = match entry.license {
            l if l.is_empty() => format!("see {}", files[0].0),
            l => l,
        };
        crates.push(Crate {
            name: key.0,
            version: key.1,
            license,
            repository: entry.repository,
            files,
        });
    }
    Ok(crates)
}

/// The archive entries of the FMU `model` built from `package`: `documentation/licenses/index.html` (one row per
/// crate, linking its files) and the files.
pub fn entries(crates: &[Crate], package: &str, model: &str) -> Vec<(String, Vec<u8>)> {
    let own = crates.iter().find(|c| c.name == package);
    let own_folder = html_escape(&own.map(Crate::folder).unwrap_or_default());
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{model} FMU: licences</title>\n\
         <style>body{{font-family:sans-serif;margin:2em}}table{{border-collapse:collapse}}td,th{{border:1px solid #999;\
         padding:2px 6px;text-align:left}}th{{background:#eee}}</style></head>\n<body>\n\
         <h1>Licences</h1>\n<p>The {model} FMU is licensed under the MIT licence or the Apache License 2.0, at your option \
         (<a href=\"{own_folder}/LICENSE-MIT\">LICENSE-MIT</a>, <a href=\"{own_folder}/LICENSE-APACHE\">LICENSE-APACHE</a>). \
         The binaries in <code>binaries/</code> are built from the {} crates below; the licence texts of each are in \
         the folder named after it.</p>\n<table>\n<tr><th>crate</th><th>version</th><th>licence</th><th>files</th>\
         <th>source</th></tr>\n",
        crates.len()
    );
    let mut out = Vec::new();
    // The project's own texts are always written in full, so they are the copy the others name.
    let mut written: std::collections::HashMap<Vec<u8>, String> = own
        .into_iter()
        .flat_map(|c| {
            c.files.iter().map(move |(name, bytes)| {
                (
                    bytes.clone(),
                    format!("documentation/licenses/{}/{name}", c.folder()),
                )
            })
        })
        .collect();
    for c in crates {
        let links: Vec<String> = c
            .files
            .iter()
            .map(|(name, _)| {
                format!(
                    "<a href=\"{}/{}\">{}</a>",
                    html_escape(&c.folder()),
                    html_escape(name),
                    html_escape(name)
                )
            })
            .collect();
        html.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&c.name),
            html_escape(&c.version),
            html_escape(&c.license),
            links.join(", "),
            html_escape(&c.repository)
        ));
        for (name, bytes) in &c.files {
            let path = format!("documentation/licenses/{}/{name}", c.folder());
            // A text identical to one already in the archive is written once; the others name that copy (the
            // archive stays within its size limit, and every crate's folder still says where its text is).
            let content = match written.get(bytes) {
                Some(first) if *first != path => format!(
                    "The licence text of {} {} ({name}) is word for word the one in {first}, included once.\n",
                    c.name, c.version
                )
                .into_bytes(),
                _ => {
                    written.insert(bytes.clone(), path.clone());
                    bytes.clone()
                }
            };
            out.push((path, content));
        }
    }
    html.push_str("</table>\n</body>\n</html>\n");
    out.insert(
        0,
        (
            "documentation/licenses/index.html".to_string(),
            html.into_bytes(),
        ),
    );
    out
}
