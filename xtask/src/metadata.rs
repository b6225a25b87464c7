//! The packaged model description: the FMU crate's `modelDescription.xml` (what its build.rs checks and generates
//! the variable table from) with the release attributes stamped into `<fmiModelDescription>`: `author`,
//! `copyright`, `license`, `generationTool` (with the crate version) and `generationDateAndTime` (the source time,
//! so that two builds of one commit are identical). Only attributes change; the variables are the checked ones.

use crate::archive::UtcTime;
use std::path::Path;

/// What the package manifest says about the release.
#[derive(Debug, Clone)]
pub struct Release {
    /// The model identifier, which names the release in `generationTool`.
    pub name: String,
    pub version: String,
    pub authors: String,
    pub license: String,
    /// Seconds since 1970 (SOURCE_DATE_EPOCH or the commit date).
    pub epoch: i64,
}

/// The release attributes of model `name` from the `Cargo.toml` in `package_dir` and the source time.
pub fn release(package_dir: &Path, name: &str, epoch: i64) -> Result<Release, String> {
    let path = package_dir.join("Cargo.toml");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let manifest: toml::Value =
        toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let package = &manifest["package"];
    let field = |key: &str| -> Result<String, String> {
        match &package[key] {
            toml::Value::String(s) => Ok(s.clone()),
            toml::Value::Array(a) => Ok(a
                .iter()
                .filter_map(|v| v.as_str())
                .collect::<Vec<_>>()
                .join(", ")),
            _ => Err(format!("{} [package] has no {key}", path.display())),
        }
    };
    Ok(Release {
        name: name.to_string(),
        version: field("version")?,
        authors: field("authors")?,
        license: field("license")?,
        epoch,
    })
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('"', "&quot;")
}

/// The attributes as they are stamped, in order.
pub fn attributes(release: &Release) -> Vec<(&'static str, String)> {
    let time = UtcTime::from_unix(release.epoch);
    vec![
        ("author", release.authors.clone()),
        (
            "copyright",
            format!("Copyright (c) {} {}", time.year, release.authors),
        ),
        (
            "license",
            format!(
                "{}; see documentation/licenses/index.html for the licences of the crates in the binaries",
                release.license
            ),
        ),
        (
            "generationTool",
            format!("{} {} (cargo xtask fmu)", release.name, release.version),
        ),
        ("generationDateAndTime", time.xs_date_time()),
    ]
}

/// Stamp the release attributes into the `<fmiModelDescription ...>` start tag. The repository's `version` must be
/// the crate version; an attribute the repository file already sets (other than `generationTool`) is an error, so
/// that there is one source for each.
pub fn stamp(xml: &str, release: &Release) -> Result<String, String> {
    let start = xml
        .find("<fmiModelDescription")
        .ok_or("no <fmiModelDescription> element")?;
    let end = start
        + xml[start..]
            .find('>')
            .ok_or("<fmiModelDescription> is not closed")?;
    let mut tag = xml[start..end].to_string();
    let attribute = |tag: &str, name: &str| -> Option<(usize, usize)> {
        let key = format!(" {name}=\"");
        let at = tag
            .find(&key)
            .or_else(|| tag.find(&format!("\n{}", &key[1..])))?;
        let value_start = at + key.len();
        let value_end = value_start + tag[value_start..].find('"')?;
        Some((at, value_end + 1))
    };
    match attribute(&tag, "version") {
        Some((a, b)) if tag[a..b].contains(&format!("\"{}\"", release.version)) => {}
        _ => {
            return Err(format!(
                "modelDescription.xml: version must be the crate version \"{}\"",
                release.version
            ));
        }
    }
    if let Some((a, b)) = attribute(&tag, "generationTool") {
        // With the line it stood on.
        let a = tag[..a].trim_end_matches([' ', '\n']).len();
        tag.replace_range(a..b, "");
    }
    for (name, value) in attributes(release) {
        if attribute(&tag, name).is_some() {
            return Err(format!(
                "modelDescription.xml sets {name}; it is stamped at packaging time (xtask/src/metadata.rs)"
            ));
        }
        tag.push_str(&format!("\n  {name}=\"{}\"", xml_escape(&value)));
    }
    Ok(format!("{}{tag}{}", &xml[..start], &xml[end..]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamped_attributes_replace_the_generation_tool() {
        let release = Release {
            name: "GearTrain".into(),
            version: "0.1.0".into(),
            authors: "The GearTrain authors".into(),
            license: "MIT OR Apache-2.0".into(),
            epoch: 1_709_251_199,
        };
        let xml = "<?xml version=\"1.0\"?>\n<fmiModelDescription\n  fmiVersion=\"2.0\"\n  version=\"0.1.0\"\n  \
                   generationTool=\"hand\"\n  numberOfEventIndicators=\"0\">\n</fmiModelDescription>\n";
        let out = stamp(xml, &release).unwrap();
        assert!(!out.contains("hand"), "{out}");
        assert!(out.contains("generationTool=\"GearTrain 0.1.0 (cargo xtask fmu)\""));
        assert!(out.contains("generationDateAndTime=\"2024-02-29T23:59:59Z\""));
        assert!(out.contains("copyright=\"Copyright (c) 2024 The GearTrain authors\""));
        assert!(out.ends_with(">\n</fmiModelDescription>\n"), "{out}");
        let wrong = Release {
            version: "0.2.0".into(),
            ..release.clone()
        };
        assert!(stamp(xml, &wrong).unwrap_err().contains("crate version"));
        let twice = xml.replace("version=\"0.1.0\"", "version=\"0.1.0\" author=\"x\"");
        assert!(stamp(&twice, &release).unwrap_err().contains("sets author"));
    }
}
