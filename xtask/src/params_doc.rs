//! The parameter-file format, generated from the code: every key of `GearTrainParams` with its description and
//! unit from the doc comments of `model/src/params.rs` (the `[unit]` of the first sentence), its range from
//! `geartrain::ranges::FIELD_RANGES` or, for a range that depends on other fields, the doc comment's
//! ```` ```text range: ``` ```` block, its default from `GearTrainParams::default()`, and the variants of every
//! enumeration. Gives the table of `documentation/index.html` and `resources/paper_case.toml` (the paper's set as a
//! commented file a user can copy and edit; a test reads it back and gets the default).

use geartrain::params::GearTrainParams;
use std::collections::BTreeMap;

/// The source the documentation is generated from (compiled in, so it is the code that was built).
const PARAMS_RS: &str = include_str!("../../model/src/params.rs");

/// One field of a struct or one variant of an enum, with its doc comment.
#[derive(Debug, Clone)]
struct Item {
    name: String,
    /// The Rust type of a field (empty for a variant).
    ty: String,
    doc: String,
    range: String,
}

/// The structs and enums of params.rs by name.
#[derive(Debug, Default)]
struct Source {
    structs: BTreeMap<String, Vec<Item>>,
    enums: BTreeMap<String, Vec<Item>>,
}

fn snake_case(name: &str) -> String {
    let mut out = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            out.push('_');
        }
        out.push(c.to_ascii_lowercase());
    }
    out
}

fn parse_source(text: &str) -> Source {
    let mut source = Source::default();
    let mut current: Option<(bool, String, Vec<Item>)> = None;
    let (mut doc, mut range, mut in_block) = (Vec::<String>::new(), String::new(), false);
    for line in text.lines() {
        let t = line.trim();
        if let Some(rest) = t
            .strip_prefix("pub struct ")
            .or(t.strip_prefix("pub enum "))
        {
            let name = rest.trim_end_matches(" {").trim().to_string();
            if t.ends_with('{') {
                current = Some((t.starts_with("pub enum"), name, Vec::new()));
            }
            doc.clear();
            continue;
        }
        let Some((is_enum, name, items)) = current.as_mut() else {
            continue;
        };
        if t == "}" {
            let (is_enum, name, items) = current.take().unwrap_or_default();
            if is_enum {
                source.enums.insert(name, items);
            } else {
                source.structs.insert(name, items);
            }
            continue;
        }
        let _ = name;
        if let Some(d) = t.strip_prefix("///") {
            let d = d.trim();
            if d.starts_with("```") {
                in_block = !in_block;
            } else if in_block {
                if let Some(r) = d.strip_prefix("range:") {
                    range = r.trim().to_string();
                }
            } else {
                doc.push(d.to_string());
            }
            continue;
        }
        if t.starts_with("#[") || t.is_empty() {
            continue;
        }
        let item = if *is_enum {
            let name = t
                .split(|c: char| c == ',' || c == '(' || c == ' ')
                .next()
                .unwrap_or("");
            (!name.is_empty()).then(|| Item {
                name: snake_case(name),
                ty: t
                    .split_once('(')
                    .map(|(_, r)| r.trim_end_matches("),").to_string())
                    .unwrap_or_default(),
                doc: doc.join(" "),
                range: std::mem::take(&mut range),
            })
        } else {
            t.strip_prefix("pub ")
                .and_then(|r| r.split_once(':'))
                .map(|(name, ty)| Item {
                    name: name.trim().to_string(),
                    ty: ty.trim().trim_end_matches(',').to_string(),
                    doc: doc.join(" "),
                    range: std::mem::take(&mut range),
                })
        };
        if let Some(item) = item {
            items.push(item);
        }
        doc.clear();
    }
    source
}

/// One key of the parameter file.
#[derive(Debug, Clone)]
pub struct Key {
    /// Dotted path: `operating.damping_ratio`, `gears.i1.teeth`.
    pub path: String,
    pub description: String,
    /// The unit of the doc comment's `[...]`, `-` for dimensionless.
    pub unit: String,
    pub range: String,
    /// The default as TOML, or how it is computed when it has none.
    pub default: String,
    /// For an enumeration: its values with their descriptions.
    pub values: Vec<(String, String)>,
}

/// The unit in brackets of a doc comment (`[m]`, `[kg m²]`, `[-]`), and the text without it.
fn split_unit(doc: &str) -> (String, String) {
    let mut from = 0;
    while let Some(open) = doc[from..].find('[').map(|i| i + from) {
        let Some(close) = doc[open..].find(']').map(|i| i + open) else {
            break;
        };
        let unit = doc[open + 1..close].trim();
        let after = doc[close + 1..].chars().next();
        if unit.len() <= 12
            && !unit.contains(',')
            && matches!(after, None | Some('.' | ' ' | ',' | ';'))
        {
            let text = format!("{}{}", doc[..open].trim_end(), &doc[close + 1..]);
            return (unit.to_string(), text.trim().to_string());
        }
        from = close + 1;
    }
    ("-".into(), doc.trim().to_string())
}

/// References into the repository's model documentation dropped, for text that stands alone (the TOML comments).
fn without_references(text: &str) -> String {
    let text = crate::section_references::link_section_references(text, &[]);
    let mut out = String::with_capacity(text.len());
    let mut rest = text.as_str();
    // Assumption numbers "A7" of that documentation, alone or last in parentheses.
    while let Some(at) = rest.find('A') {
        let digits = rest[at + 1..]
            .chars()
            .take_while(char::is_ascii_digit)
            .count();
        let before = rest[..at].trim_end_matches(' ');
        let after = &rest[at + 1 + digits..];
        if digits > 0 && (before.ends_with('(') || before.ends_with(',')) && after.starts_with(')')
        {
            let kept = before.trim_end_matches(',');
            if kept.ends_with('(') {
                out.push_str(kept.trim_end_matches('(').trim_end());
                rest = &after[1..];
            } else {
                out.push_str(kept);
                rest = after;
            }
        } else {
            out.push_str(&rest[..=at]);
            rest = &rest[at + 1..];
        }
    }
    out.push_str(rest);
    out.replace("( ", "(")
}

fn value_text(value: &toml::Value) -> String {
    value.to_string()
}

/// Every key of the file, in the struct order of params.rs.
pub fn keys() -> Result<Vec<Key>, String> {
    let source = parse_source(PARAMS_RS);
    let defaults = toml::Value::try_from(GearTrainParams::default())
        .map_err(|e| format!("the default parameters do not serialize: {e}"))?;
    let mut keys = Vec::new();
    walk(&source, "GearTrainParams", "", Some(&defaults), &mut keys)?;
    Ok(keys)
}

fn walk(
    source: &Source,
    ty: &str,
    prefix: &str,
    value: Option<&toml::Value>,
    keys: &mut Vec<Key>,
) -> Result<(), String> {
    let fields = source
        .structs
        .get(ty)
        .ok_or_else(|| format!("params.rs has no struct {ty}"))?;
    for field in fields {
        let path = format!("{prefix}{}", field.name);
        let v = value.and_then(|v| v.get(&field.name));
        let inner = field
            .ty
            .strip_prefix("Option<")
            .and_then(|t| t.strip_suffix('>'))
            .unwrap_or(&field.ty);
        if source.structs.contains_key(inner) {
            walk(source, inner, &format!("{path}."), v, keys)?;
            continue;
        }
        let (unit, description) = split_unit(&field.doc);
        let values = source
            .enums
            .get(inner)
            .map(|variants| {
                variants
                    .iter()
                    .map(|variant| {
                        let shown = if variant.ty.is_empty() {
                            format!("\"{}\"", variant.name)
                        } else {
                            format!("{{ {} = <{}> }}", variant.name, variant.ty)
                        };
                        (shown, variant.doc.clone())
                    })
                    .collect()
            })
            .unwrap_or_default();
        let default = match v {
            Some(v) => value_text(v),
            // An optional field, or a field of an optional table (the crack): no default.
            None => "not set".into(),
        };
        // One source per range: the table of constant ranges, or the doc block of a field whose range depends on
        // others.
        let range = match geartrain::ranges::field_range(&path) {
            Some(_) if !field.range.is_empty() => {
                return Err(format!(
                    "{path}: the range is in geartrain::ranges::FIELD_RANGES and in a doc block of params.rs; \
                     keep the table's"
                ));
            }
            Some(r) => r.text(),
            None => field.range.clone(),
        };
        keys.push(Key {
            path,
            description,
            unit,
            range,
            default,
            values,
        });
    }
    Ok(())
}

/// `resources/paper_case.toml`: every key with its default, each preceded by a comment with its description, unit
/// and range; keys without a default (computed values) and the crack appear commented out.
pub fn paper_case_toml() -> Result<String, String> {
    let mut out = String::from(
        "# The paper's parameter set (Zhang, Li, Li, J. Comput. Nonlinear Dynam. 19(12) 121004, 2024, Table 1 and the\n\
         # operating data), generated from GearTrainParams::default(). Copy it, edit it and name the copy in the FMU\n\
         # parameter params_file (a relative path is taken from the FMU's resources folder). Units are SI (m, kg, s,\n\
         # N, rad, Pa), temperatures in degrees Celsius. Keys left out take these values; unknown keys are errors.\n\
         # In the FMU the loads, the excitation and the crack come from its inputs; the operating torques here are\n\
         # the nominal point at which the mesh tables are built.\n",
    );
    // Each table's own keys before its subtables (`[gears]` before `[gears.i1]`), in the order of the structs.
    let keys = keys()?;
    let mut tables: Vec<&str> = Vec::new();
    for key in &keys {
        let table = key.path.rsplit_once('.').map_or("", |(t, _)| t);
        if !tables.contains(&table) {
            tables.push(table);
        }
    }
    let top = |t: &str| t.split('.').next().unwrap_or("").to_string();
    let mut order: Vec<&str> = tables.clone();
    order.sort_by_key(|t| {
        let first = tables.iter().position(|u| top(u) == top(t)).unwrap_or(0);
        (first, t.contains('.'), tables.iter().position(|u| u == t))
    });
    for table in order {
        let in_table: Vec<&Key> = keys
            .iter()
            .filter(|k| k.path.rsplit_once('.').map_or("", |(t, _)| t) == table)
            .collect();
        // A table without any default (the optional crack) is written commented out as a whole.
        let unset = in_table.iter().all(|k| k.default == "not set");
        out.push_str(&format!("\n{}[{table}]\n", if unset { "# " } else { "" }));
        for key in in_table {
            let name = key
                .path
                .rsplit_once('.')
                .map_or(key.path.as_str(), |(_, n)| n);
            let mut comment = without_references(&key.description);
            if key.unit != "-" {
                comment.push_str(&format!(" Unit: {}.", key.unit));
            }
            if !key.range.is_empty() {
                comment.push_str(&format!(" Range: {}.", without_references(&key.range)));
            }
            if !key.values.is_empty() {
                let shown: Vec<&str> = key.values.iter().map(|(v, _)| v.as_str()).collect();
                comment.push_str(&format!(" One of {}.", shown.join(", ")));
            }
            for line in wrap(&comment, 110) {
                out.push_str(&format!("# {line}\n"));
            }
            if key.default == "not set" {
                out.push_str(&format!(
                    "# {name} = (not set: {})\n",
                    if unset {
                        "see the range above"
                    } else {
                        "computed, see above"
                    }
                ));
            } else {
                out.push_str(&format!("{name} = {}\n", key.default));
            }
        }
    }
    Ok(out)
}

fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in text.split_whitespace() {
        let line = lines.last_mut().expect("one line");
        if !line.is_empty() && line.len() + 1 + word.len() > width {
            lines.push(word.to_string());
        } else {
            if !line.is_empty() {
                line.push(' ');
            }
            line.push_str(word);
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_case_file_reads_back_as_the_default() {
        let text = paper_case_toml().unwrap();
        let read: GearTrainParams = toml::from_str(&text).unwrap();
        assert_eq!(read, GearTrainParams::default());
        assert!(text.contains("damping_ratio = 0.07\n"), "{text}");
        assert!(!text.contains("MODEL.md") && !text.contains("§"), "{text}");
        assert!(text.find("[gears]").unwrap() < text.find("[gears.i1]").unwrap());
        assert!(text.contains("\n# [crack]\n"));
    }

    #[test]
    fn every_key_has_a_description_and_the_known_ones_their_unit_and_range() {
        let keys = keys().unwrap();
        assert!(keys.len() > 60, "{} keys", keys.len());
        for k in &keys {
            assert!(!k.description.is_empty(), "{} has no description", k.path);
        }
        let find = |p: &str| keys.iter().find(|k| k.path == p).unwrap();
        let xi = find("operating.damping_ratio");
        assert_eq!((xi.unit.as_str(), xi.range.as_str()), ("-", "[0, 1]"));
        let module = find("gears.i1.module");
        assert_eq!(
            (module.unit.as_str(), module.default.as_str()),
            ("m", "0.0015")
        );
        let flash = find("lubricant.flash_coefficient");
        assert_eq!(flash.unit, "-", "{}", flash.description);
        assert!(!flash.description.contains("[-]"));
        let friction = find("options.friction");
        assert!(
            friction
                .values
                .iter()
                .any(|(v, _)| v == "{ constant = <f64> }")
        );
        assert_eq!(find("gears.sun.inertia").default, "not set");
    }
}
