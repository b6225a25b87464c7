//! Parsing: the `modelDescription.xml` elements this FMU uses, as serde-xml-rs reads them.

use serde::Deserialize;

/// Parse the XML text.
pub fn parse(xml: &str) -> Result<ModelDescription, String> {
    serde_xml_rs::from_str(xml).map_err(|e| format!("modelDescription.xml does not parse: {e}"))
}

/// `<fmiModelDescription>`: only the parts this FMU uses are mapped; unknown attributes are ignored here and left
/// to the XSD validators (FMPy, fmutool).
#[derive(Debug, Deserialize)]
pub struct ModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@variableNamingConvention", default)]
    pub naming: Option<String>,
    #[serde(rename = "CoSimulation", default)]
    pub co_simulation: Option<CoSimulation>,
    #[serde(rename = "ModelExchange", default)]
    pub model_exchange: Option<CoSimulation>,
    #[serde(rename = "UnitDefinitions", default)]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions", default)]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories", default)]
    pub log_categories: Option<LogCategories>,
    #[serde(rename = "DefaultExperiment", default)]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

#[derive(Debug, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: Option<String>,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: Option<String>,
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: Option<String>,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: Option<String>,
}

#[derive(Debug, Deserialize, Default)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

#[derive(Debug, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "DisplayUnit", default)]
    pub display_units: Vec<DisplayUnit>,
}

#[derive(Debug, Deserialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
}

#[derive(Debug, Deserialize, Default)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub simple_types: Vec<SimpleType>,
}

#[derive(Debug, Deserialize)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Enumeration", default)]
    pub enumeration: Option<EnumerationType>,
    #[serde(rename = "Real", default)]
    pub real: Option<RealType>,
}

/// `<SimpleType><Real quantity unit displayUnit/></SimpleType>`: a physical quantity with its unit.
#[derive(Debug, Deserialize)]
pub struct RealType {
    #[serde(rename = "@quantity", default)]
    pub quantity: Option<String>,
    #[serde(rename = "@unit", default)]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit", default)]
    pub display_unit: Option<String>,
}

#[derive(Debug, Deserialize)]
pub struct EnumerationType {
    #[serde(rename = "Item", default)]
    pub items: Vec<EnumerationItem>,
}

#[derive(Debug, Deserialize)]
pub struct EnumerationItem {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@value")]
    pub value: i32,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
}

#[derive(Debug, Deserialize, Default)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

#[derive(Debug, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
}

#[derive(Debug, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", default)]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", default)]
    pub stop_time: Option<f64>,
    #[serde(rename = "@tolerance", default)]
    pub tolerance: Option<f64>,
    #[serde(rename = "@stepSize", default)]
    pub step_size: Option<f64>,
}

#[derive(Debug, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

#[derive(Debug, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", default)]
    pub description: Option<String>,
    #[serde(rename = "@causality", default)]
    pub causality: Option<String>,
    #[serde(rename = "@variability", default)]
    pub variability: Option<String>,
    #[serde(rename = "@initial", default)]
    pub initial: Option<String>,
    #[serde(rename = "Real", default)]
    pub real: Option<TypeAttributes>,
    #[serde(rename = "Integer", default)]
    pub integer: Option<TypeAttributes>,
    #[serde(rename = "Boolean", default)]
    pub boolean: Option<TypeAttributes>,
    #[serde(rename = "String", default)]
    pub string: Option<TypeAttributes>,
    #[serde(rename = "Enumeration", default)]
    pub enumeration: Option<TypeAttributes>,
}

/// The attributes of the type element (`<Real .../>` etc.); every one is optional in the schema.
#[derive(Debug, Deserialize, Default, Clone)]
pub struct TypeAttributes {
    #[serde(rename = "@declaredType", default)]
    pub declared_type: Option<String>,
    #[serde(rename = "@unit", default)]
    pub unit: Option<String>,
    #[serde(rename = "@displayUnit", default)]
    pub display_unit: Option<String>,
    #[serde(rename = "@min", default)]
    pub min: Option<String>,
    #[serde(rename = "@max", default)]
    pub max: Option<String>,
    #[serde(rename = "@start", default)]
    pub start: Option<String>,
}

#[derive(Debug, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", default)]
    pub outputs: Option<UnknownList>,
    #[serde(rename = "Derivatives", default)]
    pub derivatives: Option<UnknownList>,
    #[serde(rename = "InitialUnknowns", default)]
    pub initial_unknowns: Option<UnknownList>,
}

#[derive(Debug, Deserialize, Default)]
pub struct UnknownList {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

#[derive(Debug, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@index")]
    pub index: usize,
    /// Indices of the knowns this unknown depends on (absent = all of them, FMI 2.0 §2.2.8).
    #[serde(rename = "@dependencies", default)]
    pub dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind", default)]
    pub dependencies_kind: Option<String>,
}
