//! `documentation/licenses/`: the project's licence and the licence texts of every crate built into the FMU
//! binaries, collected at packaging time from the dependency graph, offline.
//!
//! The crates are those of `cargo tree -p <FMU package> -e normal --target T` (the normal dependencies,
//! proc-macros included, for every target packaged); `cargo metadata` gives each one's source directory, from which every
//! `LICENSE*`, `LICENCE*`, `COPYING*`, `COPYRIGHT*` and `NOTICE*` file is copied. A crate without any such file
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

/// (name, version) of every crate of `cargo tree -p <package> -e normal` for the targets.
pub fn crates_in_tree(
    root: &Path,
    package: &str,
    targets: &[&str],
) -> Result<BTreeSet<(String, String)>, String> {
    let mut crates = BTreeSet::new();
    for target in targets {
        let text = run(cargo().current_dir(root).args([
            "tree",
            "--offline",
            "--package",
            package,
            "--edges",
            "normal",
            "--prefix",
            "none",
            "--format",
            "{p}",
            "--target",
            target,
        ]))?;
        for line in text.lines().filter(|l| !l.trim().is_empty()) {
            let mut words = line.split_whitespace();
            let (Some(name), Some(version)) = (words.next(), words.next()) else {
                return Err(format!("cargo tree printed an unexpected line: {line}"));
            };
            let version = version.strip_prefix('v').unwrap_or(version);
            crates.insert((name.to_string(), version.to_string()));
        }
    }
    Ok(crates)
}

/// Is this file name a licence, copyright or notice text?
fn is_licence_file(name: &str) -> bool {
    let upper = name.to_ascii_uppercase();
    ["LICENSE", "LICENCE", "COPYING", "COPYRIGHT", "NOTICE"]
        .iter()
        .any(|prefix| upper.starts_with(prefix))
}

/// The crates of `package`'s tree with their licence expression and texts. The workspace's own crates carry the
/// project licence, the repository root's `LICENSE-MIT` and `LICENSE-APACHE`.
pub fn collect(root: &Path, package: &str, targets: &[&str]) -> Result<Vec<Crate>, String> {
    let wanted = crates_in_tree(root, package, targets)?;
    let metadata =
        run(cargo()
            .current_dir(root)
            .args(["metadata", "--offline", "--format-version", "1"]))?;
    let metadata: serde_json::Value =
        serde_json::from_str(&metadata).map_err(|e| format!("cargo metadata: {e}"))?;
    let workspace: BTreeSet<&str> = metadata["workspace_members"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|m| m.as_str())
        .collect();
    let mut by_key: BTreeMap<(String, String), Crate> = BTreeMap::new();
    for package in metadata["packages"].as_array().into_iter().flatten() {
        let text = |key: &str| package[key].as_str().unwrap_or("").to_string();
        let key = (text("name"), text("version"));
        if !wanted.contains(&key) {
            continue;
        }
        let source_dir = if workspace.contains(package["id"].as_str().unwrap_or("")) {
            root.to_path_buf()
        } else {
            PathBuf::from(text("manifest_path"))
                .parent()
                .map(Path::to_path_buf)
                .unwrap_or_default()
        };
        let mut files = Vec::new();
        let entries = std::fs::read_dir(&source_dir)
            .map_err(|e| format!("cannot list {}: {e}", source_dir.display()))?;
        for entry in entries.flatten() {
            let name = entry.file_name().to_string_lossy().into_owned();
            if is_licence_file(&name) && entry.path().is_file() {
                let bytes = std::fs::read(entry.path())
                    .map_err(|e| format!("cannot read {}: {e}", entry.path().display()))?;
                files.push((name, bytes));
            }
        }
        files.sort();
        if files.is_empty() {
            return Err(format!(
                "crate {} {} (licence {}) has no licence file in {}",
                key.0,
                key.1,
                text("license"),
                source_dir.display()
            ));
        }
        let license = match text("license") {
            l if l.is_empty() => format!("see {}", files[0].0),
            l => l,
        };
        by_key.insert(
            key.clone(),
            Crate {
                name: key.0,
                version: key.1,
                license,
                repository: text("repository"),
                files,
            },
        );
    }
    if let Some(missing) = wanted.iter().find(|k| !by_key.contains_key(*k)) {
        return Err(format!(
            "crate {} {} of cargo tree is not in cargo metadata",
            missing.0, missing.1
        ));
    }
    Ok(by_key.into_values().collect())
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
            out.push((
                format!("documentation/licenses/{}/{name}", c.folder()),
                bytes.clone(),
            ));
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
