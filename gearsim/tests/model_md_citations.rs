//! Every "MODEL.md §x", every assumption id ("A18") and every "§12 item N" cited in the repository's code, tests,
//! XML descriptions, CLI help, scripts and documents resolves in docs/MODEL.md: a cited section to a heading
//! `^#+ *(§ *)?x([ .:)]|$)`, an id to its row `| A18 |` of the assumption table, an item to the numbered entry of §12.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The workspace root (this crate lives in `gearsim/`).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

/// The text of docs/MODEL.md.
fn model_md() -> String {
    std::fs::read_to_string(root().join("docs").join("MODEL.md")).expect("docs/MODEL.md")
}

/// Folders that hold no source of the project (build output, environments, generated results).
const SKIPPED_DIRS: [&str; 6] = [
    "target",
    "results",
    "node_modules",
    "out",
    "assets",
    "__pycache__",
];
/// Extensions of the files that can cite MODEL.md.
const SCANNED: [&str; 8] = ["rs", "md", "xml", "py", "toml", "sh", "txt", "yml"];

/// Every scanned file below `dir`, except docs/MODEL.md itself.
fn source_files(dir: &Path, files: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().to_string();
        if path.is_dir() {
            if !name.starts_with('.') && !SKIPPED_DIRS.contains(&name.as_str()) {
                source_files(&path, files);
            }
        } else if path
            .extension()
            .is_some_and(|e| SCANNED.contains(&e.to_string_lossy().as_ref()))
            && !(path.parent() == Some(&root().join("docs")) && name == "MODEL.md")
        {
            files.push(path);
        }
    }
}

/// A section number at the start of `s` ("4.10" of "4.10, …"), without a trailing dot.
fn section_number(s: &str) -> Option<String> {
    let end = s
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(s.len());
    let number = s[..end].trim_end_matches('.');
    (!number.is_empty() && number.starts_with(|c: char| c.is_ascii_digit()))
        .then(|| number.to_string())
}

/// What a text cites: sections ("4.10"), assumption ids ("A18") and §12 items ("1").
#[derive(Debug, Default)]
struct Citations {
    sections: BTreeSet<String>,
    ids: BTreeSet<String>,
    items: BTreeSet<String>,
}

fn is_word(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

fn cite(text: &str, into: &mut Citations) {
    // "MODEL.md §4.10", and the end of a range "MODEL.md §4.4–§4.6"
    for (i, _) in text.match_indices("MODEL.md §") {
        let rest = &text[i + "MODEL.md §".len()..];
        let Some(first) = section_number(rest) else {
            continue;
        };
        let after = rest[first.len()..].trim_start_matches('.');
        if let Some(second) = after
            .strip_prefix("–§")
            .or_else(|| after.strip_prefix("-§"))
            .and_then(section_number)
        {
            into.sections.insert(second);
        }
        into.sections.insert(first);
    }
    // "§12 item 4", with or without "MODEL.md"
    for (i, _) in text.match_indices("§12 item ") {
        if let Some(n) = section_number(&text[i + "§12 item ".len()..]) {
            into.items.insert(n);
        }
    }
    // assumption ids: the word A<1–2 digits>
    let chars: Vec<char> = text.chars().collect();
    for i in 0..chars.len() {
        if chars[i] != 'A' || (i > 0 && is_word(chars[i - 1])) {
            continue;
        }
        let digits: String = chars[i + 1..]
            .iter()
            .take_while(|c| c.is_ascii_digit())
            .collect();
        let next = chars.get(i + 1 + digits.len());
        if (1..=2).contains(&digits.len()) && !next.is_some_and(|c| is_word(*c)) {
            into.ids.insert(format!("A{digits}"));
        }
    }
}

/// Does MODEL.md have a heading for section `number`?
fn has_heading(model: &str, number: &str) -> bool {
    model.lines().any(|line| {
        let Some(rest) = line.strip_prefix('#') else {
            return false;
        };
        let rest = rest.trim_start_matches('#').trim_start();
        let rest = rest.strip_prefix('§').map_or(rest, str::trim_start);
        rest.strip_prefix(number)
            .is_some_and(|tail| tail.is_empty() || tail.starts_with([' ', '.', ':', ')']))
    })
}

/// Does MODEL.md have the row of assumption `id` in its table?
fn has_assumption(model: &str, id: &str) -> bool {
    let row = format!("| {id} |");
    model.lines().any(|line| line.starts_with(&row))
}

/// Does §12 of MODEL.md have the numbered entry `n`?
fn has_section_12_item(model: &str, n: &str) -> bool {
    let mut inside = false;
    let entry = format!("{n}. ");
    for line in model.lines() {
        if line.starts_with("## ") {
            inside = has_heading(line, "12");
        } else if inside && line.starts_with(&entry) {
            return true;
        }
    }
    false
}

#[test]
fn every_citation_resolves_in_model_md() {
    let model = model_md();
    let mut files = Vec::new();
    source_files(&root(), &mut files);
    let mut unresolved = Vec::new();
    let mut counted = Citations::default();
    for file in &files {
        let Ok(text) = std::fs::read_to_string(file) else {
            continue; // not UTF-8: cites nothing
        };
        let mut c = Citations::default();
        cite(&text, &mut c);
        let name = file
            .strip_prefix(root())
            .unwrap_or(file)
            .display()
            .to_string();
        for s in &c.sections {
            if !has_heading(&model, s) {
                unresolved.push(format!("{name}: MODEL.md §{s}"));
            }
        }
        for id in &c.ids {
            if !has_assumption(&model, id) {
                unresolved.push(format!("{name}: assumption {id}"));
            }
        }
        for n in &c.items {
            if !has_section_12_item(&model, n) {
                unresolved.push(format!("{name}: §12 item {n}"));
            }
        }
        counted.sections.extend(c.sections);
        counted.ids.extend(c.ids);
        counted.items.extend(c.items);
    }
    assert!(
        unresolved.is_empty(),
        "citations without a heading or entry in docs/MODEL.md:\n{}",
        unresolved.join("\n")
    );
    // the scan found the citations the code is known to make (it cannot pass by finding nothing)
    for s in ["4.10", "5", "6", "7", "12", "13"] {
        assert!(counted.sections.contains(s), "no file cites MODEL.md §{s}");
    }
    for id in ["A11", "A13", "A18"] {
        assert!(counted.ids.contains(id), "no file cites {id}");
    }
    assert!(counted.items.contains("1"), "no file cites §12 item 1");
}

#[test]
fn the_resolver_rejects_what_does_not_exist() {
    let model = "## 4. Equations\n### 4.10 Scales\n## 12. Review\n1. first\n| A3 | x |\n## 13. Next\n2. not in 12\n";
    assert!(has_heading(model, "4") && has_heading(model, "4.10"));
    assert!(!has_heading(model, "4.1"), "4.1 is not 4.10");
    assert!(!has_heading(model, "14"));
    let missing_id = format!("A{}", 30); // spelled at run time: this file is scanned too
    assert!(has_assumption(model, "A3") && !has_assumption(model, &missing_id));
    assert!(has_section_12_item(model, "1") && !has_section_12_item(model, "2"));
    let mut c = Citations::default();
    cite(
        "see MODEL.md §4.4–§4.6, MODEL.md §7. and A18; (§12 item 3) not AB12 nor A123 nor 0xA1",
        &mut c,
    );
    let sections: Vec<&str> = c.sections.iter().map(String::as_str).collect();
    assert_eq!(sections, ["4.4", "4.6", "7"]);
    assert_eq!(c.ids.iter().collect::<Vec<_>>(), ["A18"]);
    assert_eq!(c.items.iter().collect::<Vec<_>>(), ["3"]);
}
