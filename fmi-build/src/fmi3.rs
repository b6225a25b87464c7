//! The FMI 3.0 twin of a model description, derived from the FMI 2.0 `modelDescription.xml` (the one source of the
//! variables): [`layout`] decides the FMI 3.0 variables, [`generate_table`] writes their Rust table (what the `fmi`
//! crate's FMI 3.0 exports read) and [`model_description`] writes the FMI 3.0 XML that `cargo xtask fmu` packages.
//!
//! The rules, in one place:
//! * The four planets' elements become one array variable: a run of exactly [`ARRAY_LENGTH`] consecutive
//!   variables named `<stem>1` … `<stem>4` (`x_sp1` … `x_sp4`, `alpha.p1` … `alpha.p4`) that agree in type,
//!   causality, variability, initial, declared type, unit, display unit and bounds is the array `<stem>` with
//!   `<Dimension start="4"/>`. A shorter run (`alpha.I1`, `alpha.I2`: two different gears) stays scalar.
//! * Types: Real → `Float64`, Integer → `Int32`, Enumeration → `Enumeration` (read with `fmi3GetInt64`), Boolean,
//!   String. There is no Binary variable: no quantity of the model is an opaque byte string.
//! * Value references, unique across all types as FMI 3.0 requires: a Real keeps its FMI 2.0 value reference; the
//!   other FMI 2.0 value-reference spaces are moved by [`VR_OFFSET`] per type (Integer and Enumeration 10000,
//!   Boolean 20000, String 30000); an array takes the reference of its first element; `time`, the independent
//!   variable FMI 3.0 declares explicitly, is 0.
//! * `<ModelStructure>`: each FMI 2.0 `<Unknown index>` becomes an `<Output valueReference>` /
//!   `<InitialUnknown valueReference>` of the FMI 3.0 variable holding it (once per array); its dependencies are
//!   translated the same way.
//! * Units, log categories and the default experiment are the FMI 2.0 ones (their XML is the same in FMI 3.0);
//!   `instantiationToken` is the FMI 2.0 GUID (one binary and one variable table behind both descriptions).

use crate::checked::{BaseType, CheckedDescription, CheckedVariable};
use crate::parse::{ModelDescription, UnknownList, parse};
use serde::Deserialize;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

/// The elements of a per-planet array: the model's four planets.
pub const ARRAY_LENGTH: usize = 4;

/// The value reference of the independent variable `time`.
pub const TIME_VALUE_REFERENCE: u32 = 0;

/// The FMI 3.0 value reference of an FMI 2.0 variable: its own, moved out of the Real range for the other types.
pub const fn vr_offset(base: BaseType) -> u32 {
    match base {
        BaseType::Real => 0,
        BaseType::Integer | BaseType::Enumeration => 10_000,
        BaseType::Boolean => 20_000,
        BaseType::String => 30_000,
    }
}

/// [`vr_offset`] as a table, for the documentation.
pub const VR_OFFSET: [(&str, u32); 4] = [
    ("Real", vr_offset(BaseType::Real)),
    ("Integer, Enumeration", vr_offset(BaseType::Integer)),
    ("Boolean", vr_offset(BaseType::Boolean)),
    ("String", vr_offset(BaseType::String)),
];

/// One FMI 3.0 variable and the FMI 2.0 variables behind it.
#[derive(Debug, Clone)]
pub struct Fmi3Variable<'a> {
    pub name: String,
    pub value_reference: u32,
    /// The FMI 2.0 variables of its elements: one for a scalar, [`ARRAY_LENGTH`] for an array, none for `time`.
    pub members: Vec<&'a CheckedVariable>,
}

impl Fmi3Variable<'_> {
    pub fn is_array(&self) -> bool {
        self.members.len() > 1
    }

    pub fn is_independent(&self) -> bool {
        self.members.is_empty()
    }

    /// The FMI 3.0 element name of its type (`Float64`, `Int32`, `Enumeration`, `Boolean`, `String`).
    pub fn type_element(&self) -> &'static str {
        match self.members.first().map(|m| m.base_type) {
            None | Some(BaseType::Real) => "Float64",
            Some(BaseType::Integer) => "Int32",
            Some(BaseType::Enumeration) => "Enumeration",
            Some(BaseType::Boolean) => "Boolean",
            Some(BaseType::String) => "String",
        }
    }
}

/// `stem` and index of a name ending in one digit 1–9 (`x_sp3` → (`x_sp`, 3)), when the stem does not end in a digit.
fn indexed(name: &str) -> Option<(&str, usize)> {
    let (stem, digit) = name.split_at(name.len().checked_sub(1)?);
    let index = digit.parse::<usize>().ok().filter(|&i| i >= 1)?;
    let stem_ok = stem
        .chars()
        .last()
        .is_some_and(|c| !c.is_ascii_digit() && c != '.');
    stem_ok.then_some((stem, index))
}

/// Do two variables agree in everything an array's elements share?
fn same_kind(a: &CheckedVariable, b: &CheckedVariable) -> bool {
    let (x, y) = (&a.attributes, &b.attributes);
    a.base_type == b.base_type
        && a.causality == b.causality
        && a.variability == b.variability
        && a.initial == b.initial
        && x.declared_type == y.declared_type
        && x.unit == y.unit
        && x.display_unit == y.display_unit
        && x.min == y.min
        && x.max == y.max
}

/// The FMI 3.0 variables of a checked FMI 2.0 description, in FMI 2.0 order after `time`. `Err` names a value
/// reference that would collide after the move, or an array name that another variable already has.
pub fn layout(d: &CheckedDescription) -> Result<Vec<Fmi3Variable<'_>>, Vec<String>> {
    let mut errors = Vec::new();
    let vars = &d.variables;
    let mut out = vec![Fmi3Variable {
        name: "time".into(),
        value_reference: TIME_VALUE_REFERENCE,
        members: Vec::new(),
    }];
    let mut i = 0;
    while i < vars.len() {
        let run = indexed(&vars[i].name)
            .filter(|&(_, k)| k == 1)
            .and_then(|(stem, _)| {
                let members: Vec<&CheckedVariable> = vars[i..]
                    .iter()
                    .take(ARRAY_LENGTH + 1)
                    .enumerate()
                    .take_while(|(k, v)| {
                        indexed(&v.name) == Some((stem, k + 1)) && same_kind(&vars[i], v)
                    })
                    .map(|(_, v)| v)
                    .collect();
                (members.len() == ARRAY_LENGTH).then_some((stem, members))
            });
        let (name, members) = match run {
            Some((stem, members)) => (stem.to_string(), members),
            None => (vars[i].name.clone(), vec![&vars[i]]),
        };
        let first = members[0];
        i += members.len();
        out.push(Fmi3Variable {
            value_reference: first.value_reference + vr_offset(first.base_type),
            name,
            members,
        });
    }
    let mut references = BTreeMap::new();
    let mut names = BTreeSet::new();
    for v in &out {
        if let Some(first) = v.members.first()
            && first.value_reference >= vr_offset(BaseType::Integer)
        {
            errors.push(format!(
                "{}: value reference {} is not below {}, where the FMI 3.0 value references of the next type begin",
                first.name,
                first.value_reference,
                vr_offset(BaseType::Integer)
            ));
        }
        if let Some(other) = references.insert(v.value_reference, v.name.clone()) {
            errors.push(format!(
                "FMI 3.0 value reference {} of \"{}\" is also that of \"{other}\"",
                v.value_reference, v.name
            ));
        }
        if !names.insert(v.name.clone()) {
            errors.push(format!(
                "FMI 3.0 variable name \"{}\" is used twice",
                v.name
            ));
        }
    }
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(errors)
    }
}

/// The Rust table of the FMI 3.0 variables (appended to `$OUT_DIR/model_description.rs` after the FMI 2.0 table,
/// whose `GUID` it uses): `FMI3_VARIABLES` sorted by value reference and `FMI3_DESCRIPTION`.
pub fn generate_table(d: &CheckedDescription) -> Result<String, Vec<String>> {
    let mut variables = layout(d)?;
    variables.sort_by_key(|v| v.value_reference);
    let mut out = String::new();
    let w = &mut out;
    let _ = writeln!(
        w,
        "/// The FMI 3.0 variables (fmi-build's `fmi3::layout`), sorted by value reference: each with the FMI 2.0 \
         value references of its elements."
    );
    let _ = writeln!(
        w,
        "pub const FMI3_VARIABLES: &[fmi::fmi3::description::Fmi3Variable] = &["
    );
    for v in &variables {
        let fmi3_type = match v.type_element() {
            "Int32" => "Int32",
            "Enumeration" => "Enumeration",
            "Boolean" => "Boolean",
            "String" => "String",
            _ => "Float64",
        };
        let elements: Vec<String> = v
            .members
            .iter()
            .map(|m| m.value_reference.to_string())
            .collect();
        let _ = writeln!(
            w,
            "    fmi::fmi3::description::Fmi3Variable {{ name: {:?}, value_reference: {}, fmi3_type: \
             fmi::fmi3::description::Fmi3Type::{fmi3_type}, elements: &[{}], independent: {} }},",
            v.name,
            v.value_reference,
            elements.join(", "),
            v.is_independent()
        );
    }
    let _ = writeln!(w, "];");
    let _ = writeln!(
        w,
        "/// The FMI 3.0 table, as `fmi::export_fmi3!` reads it (`instantiationToken` = the FMI 2.0 GUID)."
    );
    let _ = writeln!(
        w,
        "pub const FMI3_DESCRIPTION: fmi::fmi3::description::Fmi3Description = \
         fmi::fmi3::description::Fmi3Description {{ instantiation_token: GUID, variables: FMI3_VARIABLES }};"
    );
    Ok(out)
}

/// The attributes of `<fmiModelDescription>` and `<CoSimulation>` carried over (the parser of `parse.rs` keeps
/// only what the FMI 2.0 table needs).
#[derive(Debug, Deserialize)]
struct Header {
    #[serde(rename = "@description", default)]
    description: Option<String>,
    #[serde(rename = "@version", default)]
    version: Option<String>,
    #[serde(rename = "@generationTool", default)]
    generation_tool: Option<String>,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulationHeader,
}

#[derive(Debug, Deserialize)]
struct CoSimulationHeader {
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    variable_step: Option<String>,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    get_and_set_state: Option<String>,
    #[serde(rename = "@canSerializeFMUstate", default)]
    serialize_state: Option<String>,
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The text of element `<name>…</name>` of `xml`, as written there (units and log categories are the same XML in
/// FMI 3.0).
fn element_text<'x>(xml: &'x str, name: &str) -> Option<&'x str> {
    let start = xml.find(&format!("<{name}>"))?;
    let close = format!("</{name}>");
    let end = start + xml[start..].find(&close)? + close.len();
    Some(&xml[start..end])
}

/// The description of an array: the elements' common text, with the element's name written `stem[i]` and any
/// other place where the elements differ (the planet's number) written `i`.
fn array_description(stem: &str, members: &[&CheckedVariable]) -> String {
    let texts: Vec<Vec<char>> = members
        .iter()
        .map(|m| {
            m.description
                .replace(&m.name, &format!("{stem}[i]"))
                .chars()
                .collect()
        })
        .collect();
    let first = &texts[0];
    if texts.iter().any(|t| t.len() != first.len()) {
        return members[0].description.clone();
    }
    (0..first.len())
        .map(|k| {
            if texts.iter().all(|t| t[k] == first[k]) {
                first[k]
            } else {
                'i'
            }
        })
        .collect()
}

/// The FMI 3.0 value references that an FMI 2.0 `dependencies` list of indices names.
fn translate_dependencies(text: &str, by_index: &BTreeMap<usize, u32>) -> Result<Vec<u32>, String> {
    let mut references = Vec::new();
    for item in text.split_whitespace() {
        let index: usize = item
            .parse()
            .map_err(|_| format!("dependency \"{item}\" is not an index"))?;
        let vr = *by_index
            .get(&index)
            .ok_or_else(|| format!("dependency index {index} names no variable"))?;
        if !references.contains(&vr) {
            references.push(vr);
        }
    }
    Ok(references)
}

/// `<Output>` or `<InitialUnknown>` elements for an FMI 2.0 unknown list, once per FMI 3.0 variable.
fn unknowns(
    w: &mut String,
    element: &str,
    list: Option<&UnknownList>,
    by_index: &BTreeMap<usize, u32>,
    errors: &mut Vec<String>,
) {
    let Some(list) = list else { return };
    let mut written = BTreeSet::new();
    let mut merged: Vec<(u32, Option<Vec<(u32, String)>>)> = Vec::new();
    for unknown in &list.unknowns {
        let Some(&vr) = by_index.get(&unknown.index) else {
            errors.push(format!(
                "<{element}> of index {} names no variable",
                unknown.index
            ));
            continue;
        };
        let dependencies = match &unknown.dependencies {
            None => None,
            Some(text) => match translate_dependencies(text, by_index) {
                Ok(references) => {
                    let kinds: Vec<&str> = unknown
                        .dependencies_kind
                        .as_deref()
                        .unwrap_or("")
                        .split_whitespace()
                        .collect();
                    Some(
                        references
                            .into_iter()
                            .enumerate()
                            .map(|(k, r)| (r, kinds.get(k).unwrap_or(&"dependent").to_string()))
                            .collect(),
                    )
                }
                Err(e) => {
                    errors.push(format!("<{element}> of index {}: {e}", unknown.index));
                    continue;
                }
            },
        };
        if written.insert(vr) {
            merged.push((vr, dependencies));
        } else if let Some((_, existing)) = merged.iter_mut().find(|(r, _)| *r == vr) {
            // An array's elements: the union of their dependencies ("dependent" where the kinds differ).
            match (existing.as_mut(), dependencies) {
                (Some(have), Some(more)) => {
                    for (r, kind) in more {
                        match have.iter_mut().find(|(h, _)| *h == r) {
                            Some((_, k)) if *k != kind => *k = "dependent".into(),
                            Some(_) => {}
                            None => have.push((r, kind)),
                        }
                    }
                }
                _ => *existing = None,
            }
        }
    }
    for (vr, dependencies) in merged {
        match dependencies {
            None => {
                let _ = writeln!(w, "    <{element} valueReference=\"{vr}\"/>");
            }
            Some(d) => {
                let references: Vec<String> = d.iter().map(|(r, _)| r.to_string()).collect();
                let kinds: Vec<&str> = d.iter().map(|(_, k)| k.as_str()).collect();
                let _ = writeln!(
                    w,
                    "    <{element} valueReference=\"{vr}\" dependencies=\"{}\" dependenciesKind=\"{}\"/>",
                    references.join(" "),
                    kinds.join(" ")
                );
            }
        }
    }
}

/// The attributes of one variable's type element: declared type, unit, display unit, bounds and (except for
/// String) the start value, the elements' starts joined by spaces for an array.
fn type_attributes(v: &Fmi3Variable) -> String {
    let first = v.members[0];
    let a = &first.attributes;
    let mut out = String::new();
    let mut put = |name: &str, value: &Option<String>| {
        if let Some(value) = value {
            let _ = write!(out, " {name}=\"{}\"", escape(value));
        }
    };
    put("declaredType", &a.declared_type);
    put("unit", &a.unit);
    put("displayUnit", &a.display_unit);
    put("min", &a.min);
    put("max", &a.max);
    if first.base_type != BaseType::String {
        let starts: Option<Vec<String>> = v
            .members
            .iter()
            .map(|m| m.attributes.start.as_ref().map(|s| s.trim().to_string()))
            .collect();
        put("start", &starts.map(|s| s.join(" ")));
    }
    out
}

/// Is `initial` the FMI 3.0 default of the variable's causality and variability (so the attribute is left out)?
fn default_initial(v: &CheckedVariable) -> bool {
    let default = match (v.causality.as_str(), v.variability.as_str()) {
        ("parameter", _) | (_, "constant") => Some("exact"),
        ("input" | "independent", _) => None,
        _ => Some("calculated"),
    };
    v.initial.as_deref() == default
}

/// The FMI 3.0 model description of the FMI 2.0 `modelDescription.xml` text `xml` (checked first). `Err` lists
/// every rule that fails, as [`crate::check`] does.
pub fn model_description(xml: &str) -> Result<String, Vec<String>> {
    let md: ModelDescription = parse(xml).map_err(|e| vec![e])?;
    let d = crate::check(&md)?;
    let header: Header = serde_xml_rs::from_str(xml)
        .map_err(|e| vec![format!("modelDescription.xml header: {e}")])?;
    let variables = layout(&d)?;
    let mut errors = Vec::new();
    // FMI 2.0 index (1-based) → FMI 3.0 value reference of the variable holding it.
    let by_index: BTreeMap<usize, u32> = variables
        .iter()
        .flat_map(|v| v.members.iter().map(move |m| (m.index, v.value_reference)))
        .collect();
    let mut w = String::new();
    let _ = writeln!(w, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        w,
        "<!-- The FMI 3.0 twin of the FMI 2.0 modelDescription.xml, generated from it (fmi-build/src/fmi3.rs): the \
         same variables, per-planet quantities as arrays of four; value references as described there. -->"
    );
    let _ = writeln!(w, "<fmiModelDescription");
    let _ = writeln!(w, "  fmiVersion=\"3.0\"");
    let _ = writeln!(w, "  modelName=\"{}\"", escape(&d.model_name));
    let _ = writeln!(w, "  instantiationToken=\"{}\"", escape(&d.guid));
    if let Some(description) = &header.description {
        let _ = writeln!(w, "  description=\"{}\"", escape(description));
    }
    if let Some(version) = &header.version {
        let _ = writeln!(w, "  version=\"{}\"", escape(version));
    }
    if let Some(tool) = &header.generation_tool {
        let _ = writeln!(w, "  generationTool=\"{}\"", escape(tool));
    }
    let _ = writeln!(w, "  variableNamingConvention=\"structured\">");
    let cs = &header.co_simulation;
    let _ = writeln!(w, "  <CoSimulation");
    let _ = writeln!(w, "    modelIdentifier=\"{}\"", escape(&d.model_identifier));
    for (name, value) in [
        ("canHandleVariableCommunicationStepSize", &cs.variable_step),
        ("canGetAndSetFMUState", &cs.get_and_set_state),
        ("canSerializeFMUState", &cs.serialize_state),
    ] {
        if let Some(value) = value {
            let _ = writeln!(w, "    {name}=\"{}\"", escape(value));
        }
    }
    let _ = writeln!(w, "    hasEventMode=\"false\"");
    let _ = writeln!(w, "    providesIntermediateUpdate=\"false\"/>");
    if let Some(units) = element_text(xml, "UnitDefinitions") {
        let _ = writeln!(w, "  {units}");
    }
    if let Some(types) = &md.type_definitions
        && !types.simple_types.is_empty()
    {
        let _ = writeln!(w, "  <TypeDefinitions>");
        for t in &types.simple_types {
            if let Some(real) = &t.real {
                let mut attributes = String::new();
                for (name, value) in [
                    ("quantity", &real.quantity),
                    ("unit", &real.unit),
                    ("displayUnit", &real.display_unit),
                ] {
                    if let Some(value) = value {
                        let _ = write!(attributes, " {name}=\"{}\"", escape(value));
                    }
                }
                let _ = writeln!(
                    w,
                    "    <Float64Type name=\"{}\"{attributes}/>",
                    escape(&t.name)
                );
            } else if let Some(enumeration) = &t.enumeration {
                let _ = writeln!(w, "    <EnumerationType name=\"{}\">", escape(&t.name));
                for item in &enumeration.items {
                    let description = item
                        .description
                        .as_ref()
                        .map(|d| format!(" description=\"{}\"", escape(d)))
                        .unwrap_or_default();
                    let _ = writeln!(
                        w,
                        "      <Item name=\"{}\" value=\"{}\"{description}/>",
                        escape(&item.name),
                        item.value
                    );
                }
                let _ = writeln!(w, "    </EnumerationType>");
            } else {
                errors.push(format!(
                    "type definition \"{}\" is neither Real nor Enumeration",
                    t.name
                ));
            }
        }
        let _ = writeln!(w, "  </TypeDefinitions>");
    }
    if let Some(categories) = element_text(xml, "LogCategories") {
        // The categories' descriptions name the status codes, which FMI 3.0 spells fmi3…
        let _ = writeln!(w, "  {}", categories.replace("fmi2", "fmi3"));
    }
    if let Some(e) = &md.default_experiment {
        let mut attributes = String::new();
        for (name, value) in [
            ("startTime", e.start_time),
            ("stopTime", e.stop_time),
            ("tolerance", e.tolerance),
            ("stepSize", e.step_size),
        ] {
            if let Some(value) = value {
                let _ = write!(attributes, " {name}=\"{value}\"");
            }
        }
        let _ = writeln!(w, "  <DefaultExperiment{attributes}/>");
    }
    let _ = writeln!(w, "  <ModelVariables>");
    for v in &variables {
        if v.is_independent() {
            let _ = writeln!(
                w,
                "    <Float64 name=\"time\" valueReference=\"{TIME_VALUE_REFERENCE}\" causality=\"independent\" \
                 variability=\"continuous\" description=\"Simulation time\" unit=\"s\"/>"
            );
            continue;
        }
        let first = v.members[0];
        let description = if v.is_array() {
            array_description(&v.name, &v.members)
        } else {
            first.description.clone()
        };
        let initial = if default_initial(first) {
            String::new()
        } else {
            format!(" initial=\"{}\"", first.initial.as_deref().unwrap_or(""))
        };
        let element = v.type_element();
        let head = format!(
            "    <{element} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" \
             variability=\"{}\"{initial}{}",
            escape(&v.name),
            v.value_reference,
            escape(&description),
            first.causality,
            first.variability,
            type_attributes(v)
        );
        let string_start = (first.base_type == BaseType::String)
            .then(|| first.attributes.start.as_ref())
            .flatten();
        if v.is_array() || string_start.is_some() {
            let _ = writeln!(w, "{head}>");
            if v.is_array() {
                let _ = writeln!(w, "      <Dimension start=\"{}\"/>", v.members.len());
            }
            if let Some(start) = string_start {
                let _ = writeln!(w, "      <Start value=\"{}\"/>", escape(start));
            }
            let _ = writeln!(w, "    </{element}>");
        } else {
            let _ = writeln!(w, "{head}/>");
        }
    }
    let _ = writeln!(w, "  </ModelVariables>");
    let _ = writeln!(w, "  <ModelStructure>");
    let s = &md.model_structure;
    unknowns(&mut w, "Output", s.outputs.as_ref(), &by_index, &mut errors);
    unknowns(
        &mut w,
        "InitialUnknown",
        s.initial_unknowns.as_ref(),
        &by_index,
        &mut errors,
    );
    let _ = writeln!(w, "  </ModelStructure>");
    let _ = writeln!(w, "</fmiModelDescription>");
    if errors.is_empty() {
        Ok(w)
    } else {
        Err(errors)
    }
}
