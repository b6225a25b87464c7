//! `terminalsAndIcons/terminalsAndIcons.xml`: the FMU's terminals (FMI 3.0 schema; optional in FMI 2.0.4, which
//! takes that schema over). An FMU's model-description directory may hold a `terminalsAndIcons.xml`; it goes into
//! the archive unchanged, after a check that every `variableName` it names is a variable of the FMU. The check takes
//! plain names, so the archive of either FMI version can call [`entry`] with its own variables.

use std::path::Path;

/// The file in the model-description directory.
pub const SOURCE: &str = "terminalsAndIcons.xml";
/// Where the file goes in the archive (FMI 3.0 §2.5, FMI 2.0.4 §2.3).
pub const ARCHIVE_PATH: &str = "terminalsAndIcons/terminalsAndIcons.xml";

/// The archive entry of `md_dir`'s terminals file, or `None` when the directory has none; an error names every
/// `variableName` that is not among `variables`.
pub fn entry<'a>(
    md_dir: &Path,
    variables: impl IntoIterator<Item = &'a str>,
) -> Result<Option<(String, Vec<u8>)>, String> {
    let path = md_dir.join(SOURCE);
    if !path.exists() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let known: std::collections::BTreeSet<&str> = variables.into_iter().collect();
    let unknown: Vec<&str> = member_variables(&text)
        .into_iter()
        .filter(|name| !known.contains(name))
        .collect();
    if !unknown.is_empty() {
        let list: Vec<String> = unknown.iter().map(|n| format!("\"{n}\"")).collect();
        let verb = if unknown.len() == 1 { "is" } else { "are" };
        return Err(format!(
            "{}: variableName {} {verb} not a variable of the model description",
            path.display(),
            list.join(", ")
        ));
    }
    Ok(Some((ARCHIVE_PATH.to_string(), text.into_bytes())))
}

/// The values of every `variableName="…"` attribute, in order (the project's terminal files use no entities in
/// names).
fn member_variables(text: &str) -> Vec<&str> {
    const ATTRIBUTE: &str = "variableName=\"";
    let mut names = Vec::new();
    let mut rest = text;
    while let Some(start) = rest.find(ATTRIBUTE) {
        let after = &rest[start + ATTRIBUTE.len()..];
        let Some(end) = after.find('"') else { break };
        names.push(&after[..end]);
        rest = &after[end..];
    }
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn member_variables_are_read_in_order() {
        let xml = r#"<T><TerminalMemberVariable variableName="w_in" memberName="w" variableKind="signal"/>
            <TerminalMemberVariable variableName="input_shaft.tau" memberName="tau" variableKind="signal"/></T>"#;
        assert_eq!(member_variables(xml), ["w_in", "input_shaft.tau"]);
    }

    #[test]
    fn every_terminals_file_names_variables_of_its_fmu() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        for fmu in crate::fmus::FMUS {
            let md_dir = root.join(fmu.model_description_dir);
            let checked = fmi_build::read_and_check(&md_dir.join("modelDescription.xml")).unwrap();
            let names = checked.variables.iter().map(|v| v.name.as_str());
            let (path, bytes) = entry(&md_dir, names)
                .unwrap()
                .expect("every FMU has terminals");
            assert_eq!(path, ARCHIVE_PATH);
            assert!(!bytes.is_empty());
            let err = entry(&md_dir, std::iter::empty()).unwrap_err();
            assert!(
                err.contains("not a variable of the model description"),
                "{err}"
            );
        }
    }
}
