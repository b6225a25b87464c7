//! The types of a model's variable table. Each FMU crate's `build.rs` generates its table from its
//! `modelDescription.xml` with `fmi-build` (GUID, model identifier, one `VR_*` constant per variable, the
//! enumeration item constants, `VARIABLES` with the FMI 2.0 §2.2.7 set rules of each variable, and `DESCRIPTION`),
//! so a renamed or renumbered variable fails the build of the code that uses it, not a simulation.

/// The FMI base type of a variable. Enumerations are read and written through the Integer functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Enumeration,
    Boolean,
    String,
}

/// `causality` of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// `variability` of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// The `start` attribute, typed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// In which model states `fmi2Set*` may write the variable (FMI 2.0 §2.2.7, computed by `build.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Settable {
    /// Before `fmi2EnterInitializationMode`: not constant and initial exact/approx, or an input.
    pub instantiated: bool,
    /// In initialization mode: not constant and initial exact, or an input.
    pub initialization: bool,
    /// At a communication point: an input, or a tunable parameter.
    pub step_complete: bool,
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VariableInfo {
    pub name: &'static str,
    pub value_reference: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Start,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The `unit` attribute ("" when there is none).
    pub unit: &'static str,
    /// The item values of an Enumeration variable's type (empty otherwise).
    pub items: &'static [i32],
    pub settable: Settable,
}

impl Kind {
    /// Whether a variable of this kind is read and written by the functions of `accessor` (Integer also serves
    /// Enumeration).
    pub fn accessed_as(self, accessor: Kind) -> bool {
        self == accessor || (self == Kind::Enumeration && accessor == Kind::Integer)
    }
}

/// A model's whole table, as generated into its `DESCRIPTION` constant.
#[derive(Debug, Clone, Copy)]
pub struct Description {
    /// `fmi2Instantiate` rejects any other GUID; the serialized FMU state carries it.
    pub guid: &'static str,
    /// The binary's name and `<CoSimulation modelIdentifier>`.
    pub model_identifier: &'static str,
    pub model_name: &'static str,
    /// `<DefaultExperiment tolerance>`.
    pub default_tolerance: Option<f64>,
    /// `<DefaultExperiment stepSize>` [s].
    pub default_step_size: Option<f64>,
    /// `<CoSimulation canInterpolateInputs>`: `fmi2SetRealInputDerivatives` takes the derivatives of the
    /// continuous Real inputs, and the model ramps those inputs over a step.
    pub can_interpolate_inputs: bool,
    /// `<CoSimulation maxOutputDerivativeOrder>`: the highest order `fmi2GetRealOutputDerivatives` serves (0: none).
    pub max_output_derivative_order: u32,
    /// The `<LogCategories>` names.
    pub log_categories: &'static [&'static str],
    /// Every variable, in `<ModelVariables>` order (index i is the XML index i + 1).
    pub variables: &'static [VariableInfo],
}

impl Description {
    /// The index of the variable with this name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }
}
