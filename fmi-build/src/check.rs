//! Checking: the FMI 2.0 rules that importers enforce, one function per part of the file, each adding the rules
//! it finds broken.

use crate::checked::{BaseType, CheckedDescription, CheckedVariable, Enumeration};
use crate::names::const_name;
use crate::parse::*;
use std::collections::{BTreeMap, BTreeSet};

/// The default `initial` of FMI 2.0 §2.2.7 for a legal (causality, variability) pair; `None` = no initial allowed.
fn default_initial(causality: &str, variability: &str) -> Result<Option<&'static str>, String> {
    Ok(match (causality, variability) {
        ("parameter", "fixed" | "tunable") => Some("exact"),
        ("calculatedParameter", "fixed" | "tunable") => Some("calculated"),
        ("input", "discrete" | "continuous") => None,
        ("output", "constant") => Some("exact"),
        ("output", "discrete" | "continuous") => Some("calculated"),
        ("local", "constant") => Some("exact"),
        ("local", "fixed" | "tunable") => Some("calculated"),
        ("local", "discrete" | "continuous") => Some("calculated"),
        ("independent", "continuous") => None,
        _ => {
            return Err(format!(
                "causality=\"{causality}\" with variability=\"{variability}\" is not a legal FMI 2.0 combination"
            ));
        }
    })
}

/// The `initial` values allowed for a legal (causality, variability) pair (FMI 2.0 §2.2.7 table).
fn allowed_initials(causality: &str, variability: &str) -> &'static [&'static str] {
    match (causality, variability) {
        ("parameter", _) => &["exact"],
        ("calculatedParameter", _) => &["calculated", "approx"],
        ("output", "constant") | ("local", "constant") => &["exact"],
        ("local", "fixed" | "tunable") => &["calculated", "approx"],
        ("output" | "local", _) => &["calculated", "exact", "approx"],
        _ => &[],
    }
}

/// A C-identifier check for `modelIdentifier` (it becomes the binary's file name and a symbol prefix).
fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Structured names as used here: identifiers joined by dots (the grammar's quoted names and arrays are not used).
fn is_structured_name(s: &str) -> bool {
    !s.is_empty() && s.split('.').all(is_c_identifier)
}

fn parse_number(base: BaseType, text: &str) -> Result<f64, String> {
    match base {
        BaseType::Real => text
            .trim()
            .parse::<f64>()
            .map_err(|_| format!("\"{text}\" is not a Real")),
        BaseType::Integer | BaseType::Enumeration => text
            .trim()
            .parse::<i32>()
            .map(f64::from)
            .map_err(|_| format!("\"{text}\" is not an Integer")),
        BaseType::Boolean => match text.trim() {
            "true" | "1" => Ok(1.0),
            "false" | "0" => Ok(0.0),
            _ => Err(format!("\"{text}\" is not a Boolean (true/false)")),
        },
        BaseType::String => Ok(0.0),
    }
}

/// Check every rule; `Err` carries one line per broken rule, each naming the variable (or the element).
///
/// Each step below checks one part of the file and adds its broken rules to `errors`; a new rule is one more
/// function called from here.
pub fn check(md: &ModelDescription) -> Result<CheckedDescription, Vec<String>> {
    let mut errors = Vec::new();
    check_header(md, &mut errors);
    let (model_identifier, derivatives) = check_co_simulation(md, &mut errors);
    check_default_experiment(md, &mut errors);
    let units = declared_units(md, &mut errors);
    let enumerations = declared_enumerations(md, &mut errors);
    let real_types = declared_real_types(md, &units, &mut errors);
    let log_categories = declared_log_categories(md, &mut errors);
    let variables = check_variables(md, &units, &enumerations, &real_types, &mut errors);
    check_model_structure(md, &variables, &mut errors);

    if !errors.is_empty() {
        return Err(errors);
    }
    let de = md.default_experiment.as_ref();
    Ok(CheckedDescription {
        guid: md.guid.clone(),
        model_name: md.model_name.clone(),
        model_identifier,
        variables,
        log_categories,
        enumerations: enumerations.items,
        default_tolerance: de.and_then(|d| d.tolerance),
        default_step_size: de.and_then(|d| d.step_size),
        can_interpolate_inputs: derivatives.0,
        max_output_derivative_order: derivatives.1,
    })
}

/// `fmiVersion`, `guid`, `variableNamingConvention`, and no `<ModelExchange>`.
fn check_header(md: &ModelDescription, errors: &mut Vec<String>) {
    if md.fmi_version != "2.0" {
        errors.push(format!(
            "fmiVersion is \"{}\", must be \"2.0\"",
            md.fmi_version
        ));
    }
    if md.guid.trim().is_empty() {
        errors.push("guid is empty".to_string());
    }
    if md.naming.as_deref() != Some("structured") {
        errors.push("variableNamingConvention must be \"structured\"".to_string());
    }
    if md.model_exchange.is_some() {
        errors.push(
            "<ModelExchange> is declared, but this FMU implements Co-Simulation only".to_string(),
        );
    }
}

/// `<CoSimulation>`: a C-identifier `modelIdentifier` and the capability flags the layer implements. Returns the
/// identifier and the derivative flags (`canInterpolateInputs`, `maxOutputDerivativeOrder`).
fn check_co_simulation(md: &ModelDescription, errors: &mut Vec<String>) -> (String, (bool, u32)) {
    let Some(cs) = &md.co_simulation else {
        errors.push("<CoSimulation> is missing".to_string());
        return (String::new(), (false, 0));
    };
    if !is_c_identifier(&cs.model_identifier) {
        errors.push(format!(
            "modelIdentifier \"{}\" is not a C identifier",
            cs.model_identifier
        ));
    }
    for (flag, value) in [
        ("canGetAndSetFMUstate", &cs.can_get_and_set_fmu_state),
        ("canSerializeFMUstate", &cs.can_serialize_fmu_state),
    ] {
        if value.as_deref() != Some("true") {
            errors.push(format!(
                "<CoSimulation {flag}> must be \"true\": the FMU implements it"
            ));
        }
    }
    let interpolates = match cs.can_interpolate_inputs.as_deref() {
        None | Some("false") => false,
        Some("true") => true,
        Some(other) => {
            errors.push(format!(
                "<CoSimulation canInterpolateInputs=\"{other}\"> must be \"true\" or \"false\""
            ));
            false
        }
    };
    let order = match cs.max_output_derivative_order.as_deref() {
        None => 0,
        Some(text) => text.trim().parse::<u32>().unwrap_or_else(|_| {
            errors.push(format!(
                "<CoSimulation maxOutputDerivativeOrder=\"{text}\"> is not an unsigned integer"
            ));
            0
        }),
    };
    (cs.model_identifier.clone(), (interpolates, order))
}

/// `<DefaultExperiment>` is present (FMPy takes its step from it) and consistent.
fn check_default_experiment(md: &ModelDescription, errors: &mut Vec<String>) {
    let Some(de) = &md.default_experiment else {
        errors.push(
            "<DefaultExperiment> is missing (FMPy takes the communication step from it)"
                .to_string(),
        );
        return;
    };
    if let (Some(start), Some(stop)) = (de.start_time, de.stop_time)
        && !(start < stop)
    {
        errors.push(format!(
            "<DefaultExperiment>: startTime {start} must be before stopTime {stop}"
        ));
    }
    if de.step_size.is_some_and(|h| !(h > 0.0))
        || de.tolerance.is_some_and(|t| !(t > 0.0 && t < 1.0))
    {
        errors
            .push("<DefaultExperiment>: stepSize must be > 0 and tolerance in (0, 1)".to_string());
    }
}

/// Unit name → its display units, from `<UnitDefinitions>` (each unit once).
type Units<'a> = BTreeMap<&'a str, BTreeSet<&'a str>>;

fn declared_units<'a>(md: &'a ModelDescription, errors: &mut Vec<String>) -> Units<'a> {
    let mut units = Units::new();
    for unit in md.unit_definitions.iter().flat_map(|u| &u.units) {
        let displays = unit.display_units.iter().map(|d| d.name.as_str()).collect();
        if units.insert(unit.name.as_str(), displays).is_some() {
            errors.push(format!(
                "unit \"{}\" is declared twice in <UnitDefinitions>",
                unit.name
            ));
        }
    }
    units
}

/// The enumeration types of `<TypeDefinitions>`: their items for the generator, their values for the checks.
struct Enumerations<'a> {
    items: Vec<Enumeration>,
    values: BTreeMap<&'a str, BTreeSet<i32>>,
}

fn declared_enumerations<'a>(
    md: &'a ModelDescription,
    errors: &mut Vec<String>,
) -> Enumerations<'a> {
    let mut enumerations = Enumerations {
        items: Vec::new(),
        values: BTreeMap::new(),
    };
    for st in md.type_definitions.iter().flat_map(|t| &t.simple_types) {
        let Some(e) = &st.enumeration else {
            if st.real.is_none() {
                errors.push(format!(
                    "<SimpleType name=\"{}\">: only Enumeration and Real types are supported by the generator",
                    st.name
                ));
            }
            continue;
        };
        let mut values = BTreeSet::new();
        let mut items = Vec::new();
        for item in &e.items {
            if !values.insert(item.value) {
                errors.push(format!(
                    "enumeration \"{}\": value {} is used twice",
                    st.name, item.value
                ));
            }
            if !is_c_identifier(&item.name) {
                errors.push(format!(
                    "enumeration \"{}\": item \"{}\" is not an identifier",
                    st.name, item.name
                ));
            }
            items.push((
                item.name.clone(),
                item.value,
                item.description.clone().unwrap_or_default(),
            ));
        }
        if items.is_empty() {
            errors.push(format!("enumeration \"{}\" has no items", st.name));
        }
        enumerations.values.insert(st.name.as_str(), values);
        enumerations.items.push((st.name.clone(), items));
    }
    enumerations
}

/// Real type name → its `<Real>` element, from `<TypeDefinitions>`.
type RealTypes<'a> = BTreeMap<&'a str, &'a RealType>;

/// The Real types of `<TypeDefinitions>`: each has a quantity and a declared unit, and its display unit is declared
/// under that unit.
fn declared_real_types<'a>(
    md: &'a ModelDescription,
    units: &Units<'_>,
    errors: &mut Vec<String>,
) -> RealTypes<'a> {
    let mut real_types = RealTypes::new();
    for st in md.type_definitions.iter().flat_map(|t| &t.simple_types) {
        let Some(real) = &st.real else {
            continue;
        };
        match (&real.unit, &real.quantity) {
            (Some(unit), Some(_)) => match units.get(unit.as_str()) {
                None => errors.push(format!(
                    "<SimpleType name=\"{}\">: unit \"{unit}\" is not declared in <UnitDefinitions>",
                    st.name
                )),
                Some(displays) => {
                    if let Some(d) = &real.display_unit
                        && !displays.contains(d.as_str())
                    {
                        errors.push(format!(
                            "<SimpleType name=\"{}\">: displayUnit \"{d}\" is not declared under unit \"{unit}\"",
                            st.name
                        ));
                    }
                }
            },
            _ => errors.push(format!(
                "<SimpleType name=\"{}\">: a Real type needs a quantity and a unit",
                st.name
            )),
        }
        real_types.insert(st.name.as_str(), real);
    }
    real_types
}

/// The `<LogCategories>` names (at least one).
fn declared_log_categories(md: &ModelDescription, errors: &mut Vec<String>) -> Vec<String> {
    let log_categories: Vec<String> = md
        .log_categories
        .iter()
        .flat_map(|c| &c.categories)
        .map(|c| c.name.clone())
        .collect();
    if log_categories.is_empty() {
        errors.push("<LogCategories> is missing or empty".to_string());
    }
    log_categories
}

/// What the variables seen so far have claimed: names, Rust constant names, value references per VR space.
#[derive(Default)]
struct Claimed<'a> {
    names: BTreeSet<&'a str>,
    const_names: BTreeMap<String, &'a str>,
    vrs: BTreeMap<(&'static str, u32), &'a str>,
}

/// Every `<ScalarVariable>`, in order; a variable whose type or kind cannot be resolved is reported and skipped.
fn check_variables(
    md: &ModelDescription,
    units: &Units<'_>,
    enumerations: &Enumerations<'_>,
    real_types: &RealTypes<'_>,
    errors: &mut Vec<String>,
) -> Vec<CheckedVariable> {
    let mut claimed = Claimed::default();
    let mut variables = Vec::new();
    for (i, v) in md.model_variables.variables.iter().enumerate() {
        let index = i + 1;
        let name = v.name.as_str();
        let mut problems = Vec::new();
        let types = (units, enumerations, real_types);
        let checked = check_variable(v, index, &mut claimed, types, &mut problems);
        errors.extend(
            problems
                .into_iter()
                .map(|msg| format!("variable \"{name}\" (index {index}): {msg}")),
        );
        variables.extend(checked);
    }
    variables
}

/// One variable: its name, type element, value reference, kinds, initial, start, unit, enumeration and bounds.
/// `problems` receives the broken rules without the variable's name (the caller prefixes it).
fn check_variable<'a>(
    v: &'a ScalarVariable,
    index: usize,
    claimed: &mut Claimed<'a>,
    (units, enumerations, real_types): (&Units<'_>, &Enumerations<'_>, &RealTypes<'_>),
    problems: &mut Vec<String>,
) -> Option<CheckedVariable> {
    check_name(&v.name, claimed, problems);
    let (base_type, attributes) = type_element(v, problems)?;
    check_value_reference(v, base_type, claimed, problems);
    let (causality, variability) = causality_and_variability(v, base_type, problems)?;
    let initial = resolve_initial(v, &causality, &variability, problems)?;
    check_start_presence(&attributes, &causality, initial.as_deref(), problems);
    let attributes = inherit_real_type(attributes, base_type, real_types, problems);
    check_unit(&attributes, base_type, units, problems);
    check_enumeration_type(&attributes, base_type, enumerations, problems);
    check_bounds(&attributes, base_type, problems);
    Some(CheckedVariable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        index,
        base_type,
        causality,
        variability,
        initial,
        attributes,
        description: v.description.clone().unwrap_or_default(),
    })
}

/// A structured name, used once, whose Rust constant is unique.
fn check_name<'a>(name: &'a str, claimed: &mut Claimed<'a>, problems: &mut Vec<String>) {
    if !is_structured_name(name) {
        problems.push("the name is not a structured name (identifiers joined by '.')".into());
    }
    if !claimed.names.insert(name) {
        problems.push("the name is used twice".into());
    }
    if let Some(other) = claimed.const_names.insert(const_name(name), name) {
        problems.push(format!(
            "its Rust constant {} collides with variable \"{other}\"",
            const_name(name)
        ));
    }
}

/// Exactly one type element (`<Real>`, `<Integer>`, …) and its attributes.
fn type_element(
    v: &ScalarVariable,
    problems: &mut Vec<String>,
) -> Option<(BaseType, TypeAttributes)> {
    let typed: Vec<(BaseType, &TypeAttributes)> = [
        (BaseType::Real, &v.real),
        (BaseType::Integer, &v.integer),
        (BaseType::Boolean, &v.boolean),
        (BaseType::String, &v.string),
        (BaseType::Enumeration, &v.enumeration),
    ]
    .into_iter()
    .filter_map(|(b, a)| a.as_ref().map(|a| (b, a)))
    .collect();
    match typed.as_slice() {
        [one] => Some((one.0, one.1.clone())),
        _ => {
            problems.push(format!(
                "needs exactly one type element, found {}",
                typed.len()
            ));
            None
        }
    }
}

/// A value reference unique within its VR space.
fn check_value_reference<'a>(
    v: &'a ScalarVariable,
    base_type: BaseType,
    claimed: &mut Claimed<'a>,
    problems: &mut Vec<String>,
) {
    if let Some(other) = claimed
        .vrs
        .insert((base_type.vr_space(), v.value_reference), &v.name)
    {
        problems.push(format!(
            "valueReference {} is already used by \"{other}\" among the {} variables",
            v.value_reference,
            base_type.vr_space()
        ));
    }
}

/// Known causality and variability (with FMI's defaults), and only Real variables continuous.
fn causality_and_variability(
    v: &ScalarVariable,
    base_type: BaseType,
    problems: &mut Vec<String>,
) -> Option<(String, String)> {
    let causality = v.causality.clone().unwrap_or_else(|| "local".into());
    let variability = v.variability.clone().unwrap_or_else(|| "continuous".into());
    if ![
        "parameter",
        "calculatedParameter",
        "input",
        "output",
        "local",
        "independent",
    ]
    .contains(&causality.as_str())
    {
        problems.push(format!("unknown causality \"{causality}\""));
        return None;
    }
    if !["constant", "fixed", "tunable", "discrete", "continuous"].contains(&variability.as_str()) {
        problems.push(format!("unknown variability \"{variability}\""));
        return None;
    }
    if variability == "continuous" && base_type != BaseType::Real {
        problems.push(format!("a {base_type:?} variable cannot be continuous"));
    }
    Some((causality, variability))
}

/// The `initial` in force: the given one if the FMI 2.0 table allows it, else the default. `None` (outer) when
/// the (causality, variability) pair itself is illegal.
fn resolve_initial(
    v: &ScalarVariable,
    causality: &str,
    variability: &str,
    problems: &mut Vec<String>,
) -> Option<Option<String>> {
    let default = match default_initial(causality, variability) {
        Err(msg) => {
            problems.push(msg);
            return None;
        }
        Ok(default) => default,
    };
    Some(match (&v.initial, default) {
        (None, d) => d.map(str::to_string),
        (Some(given), None) => {
            problems.push(format!(
                "initial=\"{given}\" is not allowed for causality=\"{causality}\""
            ));
            None
        }
        (Some(given), Some(_)) => {
            if !allowed_initials(causality, variability).contains(&given.as_str()) {
                problems.push(format!(
                    "initial=\"{given}\" is not allowed with causality=\"{causality}\", variability=\"{variability}\""
                ));
            }
            Some(given.clone())
        }
    })
}

/// A start value where FMI 2.0 requires one (inputs, initial exact/approx), none where it forbids one.
fn check_start_presence(
    attributes: &TypeAttributes,
    causality: &str,
    initial: Option<&str>,
    problems: &mut Vec<String>,
) {
    let needs_start = causality == "input" || matches!(initial, Some("exact" | "approx"));
    let forbids_start = causality == "independent" || initial == Some("calculated");
    match (&attributes.start, needs_start, forbids_start) {
        (None, true, _) => problems.push("a start value is required".into()),
        (Some(_), _, true) => problems.push(format!(
            "a start value is not allowed with initial=\"{}\"",
            initial.unwrap_or("none")
        )),
        _ => {}
    }
}

/// A Real with a declaredType names a Real type, has no unit other than the type's, and inherits its unit and
/// display unit when it gives none.
fn inherit_real_type(
    mut attributes: TypeAttributes,
    base_type: BaseType,
    real_types: &RealTypes<'_>,
    problems: &mut Vec<String>,
) -> TypeAttributes {
    let Some(t) = attributes
        .declared_type
        .as_deref()
        .filter(|_| base_type == BaseType::Real)
    else {
        return attributes;
    };
    match real_types.get(t) {
        None => problems.push(format!("declaredType \"{t}\" is not a Real <SimpleType>")),
        Some(real) => match (&attributes.unit, &real.unit) {
            (Some(own), Some(typed)) if own != typed => problems.push(format!(
                "unit \"{own}\" differs from the unit \"{typed}\" of its declaredType \"{t}\""
            )),
            (None, Some(typed)) => {
                attributes.unit = Some(typed.clone());
                if attributes.display_unit.is_none() {
                    attributes.display_unit = real.display_unit.clone();
                }
            }
            _ => {}
        },
    }
    attributes
}

/// A declared unit (every Real has one) and a display unit declared under it.
fn check_unit(
    attributes: &TypeAttributes,
    base_type: BaseType,
    units: &Units<'_>,
    problems: &mut Vec<String>,
) {
    if let Some(unit) = &attributes.unit {
        match units.get(unit.as_str()) {
            None => problems.push(format!(
                "unit \"{unit}\" is not declared in <UnitDefinitions>"
            )),
            Some(displays) => {
                if let Some(d) = &attributes.display_unit
                    && !displays.contains(d.as_str())
                {
                    problems.push(format!(
                        "displayUnit \"{d}\" is not declared under unit \"{unit}\""
                    ));
                }
            }
        }
    } else if attributes.display_unit.is_some() {
        problems.push("displayUnit without unit".into());
    } else if base_type == BaseType::Real {
        problems.push("a Real variable needs a unit (use \"1\" for dimensionless)".into());
    }
}

/// An Enumeration names its enumeration type and starts at one of its items; no variable but an Enumeration or a
/// Real has a declaredType.
fn check_enumeration_type(
    attributes: &TypeAttributes,
    base_type: BaseType,
    enumerations: &Enumerations<'_>,
    problems: &mut Vec<String>,
) {
    if base_type == BaseType::Enumeration {
        match attributes
            .declared_type
            .as_deref()
            .and_then(|t| enumerations.values.get(t))
        {
            None => {
                problems.push("an Enumeration needs a declaredType naming an enumeration".into())
            }
            Some(values) => {
                if let Some(start) = &attributes.start
                    && let Ok(value) = start.trim().parse::<i32>()
                    && !values.contains(&value)
                {
                    problems.push(format!("start {value} is not an item of its enumeration"));
                }
            }
        }
    } else if let Some(t) = &attributes.declared_type
        && base_type != BaseType::Real
    {
        problems.push(format!(
            "declaredType \"{t}\" is only supported on Enumeration and Real variables"
        ));
    }
}

/// `min`, `max` and `start` parse as the variable's type, and min ≤ start ≤ max.
fn check_bounds(attributes: &TypeAttributes, base_type: BaseType, problems: &mut Vec<String>) {
    let mut bounds = [None, None, None];
    for (slot, (label, text)) in [
        ("min", &attributes.min),
        ("max", &attributes.max),
        ("start", &attributes.start),
    ]
    .into_iter()
    .enumerate()
    {
        if let Some(text) = text
            && base_type != BaseType::String
        {
            match parse_number(base_type, text) {
                Ok(x) => bounds[slot] = Some(x),
                Err(msg) => problems.push(format!("{label}: {msg}")),
            }
        }
    }
    if let (Some(min), Some(max)) = (bounds[0], bounds[1])
        && min > max
    {
        problems.push(format!("min {min} > max {max}"));
    }
    if let Some(start) = bounds[2]
        && (bounds[0].is_some_and(|min| start < min) || bounds[1].is_some_and(|max| start > max))
    {
        problems.push(format!("start {start} lies outside [min, max]"));
    }
}

/// `<ModelStructure>` (FMI 2.0 §2.2.8; indices are 1-based positions in `<ModelVariables>`): `<Outputs>` lists
/// exactly the outputs, `<InitialUnknowns>` exactly FMPy's set, and there are no `<Derivatives>`.
fn check_model_structure(
    md: &ModelDescription,
    variables: &[CheckedVariable],
    errors: &mut Vec<String>,
) {
    let by_index: BTreeMap<usize, &CheckedVariable> =
        variables.iter().map(|v| (v.index, v)).collect();
    let expected_outputs: BTreeSet<usize> = variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.index)
        .collect();
    let expected_initial: BTreeSet<usize> = variables
        .iter()
        .filter(|v| {
            (v.causality == "output"
                && matches!(v.initial.as_deref(), Some("approx" | "calculated")))
                || v.causality == "calculatedParameter"
        })
        .map(|v| v.index)
        .collect();
    check_dependencies(
        "Outputs",
        &md.model_structure.outputs,
        false,
        &by_index,
        errors,
    );
    check_dependencies(
        "InitialUnknowns",
        &md.model_structure.initial_unknowns,
        true,
        &by_index,
        errors,
    );
    check_unknown_list(
        "Outputs",
        listed(&md.model_structure.outputs),
        &expected_outputs,
        &by_index,
        errors,
    );
    check_unknown_list(
        "InitialUnknowns",
        listed(&md.model_structure.initial_unknowns),
        &expected_initial,
        &by_index,
        errors,
    );
    if md
        .model_structure
        .derivatives
        .as_ref()
        .is_some_and(|d| !d.unknowns.is_empty())
    {
        errors
            .push("<Derivatives>: this Co-Simulation FMU exposes no state derivatives".to_string());
    }
}

/// The indices of an `<Unknown>` list.
fn listed(list: &Option<UnknownList>) -> Vec<usize> {
    list.iter()
        .flat_map(|l| &l.unknowns)
        .map(|u| u.index)
        .collect()
}

/// `dependencies` (FMI 2.0 §2.2.8): with `dependenciesKind`, of equal length, ascending indices of knowns, legal
/// kinds. At communication points the knowns are the inputs; at initialisation also the parameters (initial
/// exact), and there only "dependent" and "constant" are kinds.
fn check_dependencies(
    what: &str,
    list: &Option<UnknownList>,
    initial: bool,
    by_index: &BTreeMap<usize, &CheckedVariable>,
    errors: &mut Vec<String>,
) {
    for u in list.iter().flat_map(|l| &l.unknowns) {
        let name = by_index.get(&u.index).map_or("?", |v| v.name.as_str());
        let (deps, kinds) = match (&u.dependencies, &u.dependencies_kind) {
            (None, None) => continue,
            (Some(d), Some(k)) => (d, k),
            _ => {
                errors.push(format!(
                    "<{what}>: \"{name}\" needs both dependencies and dependenciesKind, or neither"
                ));
                continue;
            }
        };
        let indices: Vec<Result<usize, _>> = deps.split_whitespace().map(str::parse).collect();
        let kinds: Vec<&str> = kinds.split_whitespace().collect();
        if indices.len() != kinds.len() {
            errors.push(format!(
                "<{what}>: \"{name}\" has {} dependencies but {} dependenciesKind",
                indices.len(),
                kinds.len()
            ));
        }
        let mut previous = 0;
        for index in indices {
            let Ok(index) = index else {
                errors.push(format!(
                    "<{what}>: \"{name}\": dependencies must be indices"
                ));
                continue;
            };
            if index <= previous {
                errors.push(format!(
                    "<{what}>: \"{name}\": dependencies must be ascending"
                ));
            }
            previous = index;
            match by_index.get(&index) {
                None => errors.push(format!(
                    "<{what}>: \"{name}\" depends on index {index}, which is not a variable"
                )),
                Some(k) => {
                    let known = k.causality == "input"
                        || (initial
                            && k.causality == "parameter"
                            && k.initial.as_deref() == Some("exact"));
                    if !known {
                        errors.push(format!(
                            "<{what}>: \"{name}\" depends on \"{}\", which is not a known here (causality=\"{}\")",
                            k.name, k.causality
                        ));
                    }
                }
            }
        }
        let legal: &[&str] = if initial {
            &["dependent", "constant"]
        } else {
            &["dependent", "constant", "fixed", "tunable", "discrete"]
        };
        for kind in kinds {
            if !legal.contains(&kind) {
                errors.push(format!(
                    "<{what}>: \"{name}\": dependenciesKind \"{kind}\" is not one of {legal:?}"
                ));
            }
        }
    }
}

/// One `<Unknown>` list: each index once, a variable, expected, in ascending order; every expected index present.
fn check_unknown_list(
    what: &str,
    listed: Vec<usize>,
    expected: &BTreeSet<usize>,
    by_index: &BTreeMap<usize, &CheckedVariable>,
    errors: &mut Vec<String>,
) {
    let mut seen = BTreeSet::new();
    for &i in &listed {
        if !seen.insert(i) {
            errors.push(format!("<{what}>: index {i} is listed twice"));
        }
        match by_index.get(&i) {
            None => errors.push(format!("<{what}>: index {i} is not a variable")),
            Some(v) if !expected.contains(&i) => errors.push(format!(
                "<{what}>: variable \"{}\" (index {i}) must not be listed (causality=\"{}\")",
                v.name, v.causality
            )),
            _ => {}
        }
    }
    if listed.windows(2).any(|w| w[0] >= w[1]) {
        errors.push(format!("<{what}>: indices must be in ascending order"));
    }
    for i in expected.difference(&seen) {
        errors.push(format!(
            "<{what}>: variable \"{}\" (index {i}) is missing",
            by_index[i].name
        ));
    }
}
