//! The checked model description: what `check` returns and `generate` writes out.

use crate::parse::TypeAttributes;

/// The FMI base type of a variable (Enumeration is read and written through the Integer functions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl BaseType {
    /// The value-reference space: FMI 2.0 value references are unique per C type, and Enumeration shares Integer's.
    pub fn vr_space(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer | BaseType::Enumeration => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        }
    }
}

/// One variable after checking: causality, variability and initial resolved to their (default) values.
#[derive(Debug, Clone)]
pub struct CheckedVariable {
    pub name: String,
    pub value_reference: u32,
    pub index: usize,
    pub base_type: BaseType,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub attributes: TypeAttributes,
    pub description: String,
}

/// An enumeration type: its name and its items as (name, value, description).
pub type Enumeration = (String, Vec<(String, i32, String)>);

/// The result of a successful check.
#[derive(Debug)]
pub struct CheckedDescription {
    pub guid: String,
    pub model_name: String,
    pub model_identifier: String,
    pub variables: Vec<CheckedVariable>,
    pub log_categories: Vec<String>,
    pub enumerations: Vec<Enumeration>,
    pub default_tolerance: Option<f64>,
    pub default_step_size: Option<f64>,
    /// `<CoSimulation canInterpolateInputs>`: `fmi2SetRealInputDerivatives` takes the continuous inputs' derivatives.
    pub can_interpolate_inputs: bool,
    /// `<CoSimulation maxOutputDerivativeOrder>` (0 when absent).
    pub max_output_derivative_order: u32,
}
