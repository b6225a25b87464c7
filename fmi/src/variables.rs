//! The values of the inputs and parameters as the importer set them, the lookup from value references to variables,
//! and the range check every set value passes before it is stored.

use crate::description::{Description, Kind, Start, VariableInfo};
use serde::{Deserialize, Serialize};

/// The variable of a value reference, per access kind: a dense table `vr → index + 1` (0 = none), so that a lookup
/// on the hot `fmi2GetReal` path costs one load.
#[derive(Debug, Clone)]
pub struct VariableIndex {
    real: Vec<u32>,
    integer: Vec<u32>,
    boolean: Vec<u32>,
    string: Vec<u32>,
}

impl VariableIndex {
    /// Build the tables from a variable table.
    pub fn new(variables: &[VariableInfo]) -> Self {
        let mut index = VariableIndex {
            real: Vec::new(),
            integer: Vec::new(),
            boolean: Vec::new(),
            string: Vec::new(),
        };
        for (i, v) in variables.iter().enumerate() {
            let table = index.table_mut(v.kind);
            let vr = v.value_reference as usize;
            if table.len() <= vr {
                table.resize(vr + 1, 0);
            }
            table[vr] = i as u32 + 1;
        }
        index
    }

    fn table_mut(&mut self, kind: Kind) -> &mut Vec<u32> {
        match kind {
            Kind::Real => &mut self.real,
            Kind::Integer | Kind::Enumeration => &mut self.integer,
            Kind::Boolean => &mut self.boolean,
            Kind::String => &mut self.string,
        }
    }

    /// The index into the variable table of the variable with this value reference, read with `accessor`'s
    /// functions.
    pub fn find(&self, accessor: Kind, vr: u32) -> Option<usize> {
        let table = match accessor {
            Kind::Real => &self.real,
            Kind::Integer | Kind::Enumeration => &self.integer,
            Kind::Boolean => &self.boolean,
            Kind::String => &self.string,
        };
        match table.get(vr as usize) {
            Some(&i) if i > 0 => Some(i as usize - 1),
            _ => None,
        }
    }
}

/// One value of any FMI type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// The highest derivative order `fmi2SetRealInputDerivatives` takes: a continuous input is a polynomial of this
/// degree over the communication step (1: a linear ramp, 2: a quadratic one).
pub const MAX_INPUT_DERIVATIVE_ORDER: usize = 2;

/// A continuous Real input as a polynomial in time: u(t) = u_a + u̇ (t − t_a) + ½ ü (t − t_a)², with u_a the set
/// value and t_a the anchor, the communication point at which the value or one of its derivatives was last set.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputDerivatives {
    /// [u̇, ü] in the input's unit per second and per second².
    pub orders: [f64; MAX_INPUT_DERIVATIVE_ORDER],
    /// t_a [s]; `None` until the value or a derivative is set (set before the model is built: the start time).
    pub anchor: Option<f64>,
}

impl InputDerivatives {
    /// No derivative set: the input is held.
    pub fn is_held(&self) -> bool {
        self.orders.iter().all(|d| *d == 0.0)
    }
}

/// The current values of all inputs and parameters of one model description (entries of other variables are
/// unused), whether the importer set each one explicitly (so a model can tell an explicit value from a start
/// value), and the derivatives of the continuous inputs.
#[derive(Clone)]
pub struct VariableStore {
    description: &'static Description,
    values: Vec<Value>,
    set_explicitly: Vec<bool>,
    derivatives: Vec<InputDerivatives>,
}

impl std::fmt::Debug for VariableStore {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("VariableStore")
            .field("model", &self.description.model_identifier)
            .field("values", &self.values)
            .field("set_explicitly", &self.set_explicitly)
            .field("derivatives", &self.derivatives)
            .finish()
    }
}

impl PartialEq for VariableStore {
    fn eq(&self, other: &Self) -> bool {
        self.values == other.values
            && self.set_explicitly == other.set_explicitly
            && self.derivatives == other.derivatives
    }
}

/// What the serialized FMU state holds of a store: the values, the explicit-set marks and the input derivatives
/// (the description is the FMU's own, identified by the GUID beside them).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StoredValues {
    values: Vec<Value>,
    set_explicitly: Vec<bool>,
    derivatives: Vec<InputDerivatives>,
}

/// The start value of a variable (the type's zero when it has none).
pub fn start_value(v: &VariableInfo) -> Value {
    match v.start {
        Start::Real(x) => Value::Real(x),
        Start::Integer(n) => Value::Integer(n),
        Start::Boolean(b) => Value::Boolean(b),
        Start::String(s) => Value::String(s.to_string()),
        Start::None => match v.kind {
            Kind::Real => Value::Real(0.0),
            Kind::Integer | Kind::Enumeration => Value::Integer(0),
            Kind::Boolean => Value::Boolean(false),
            Kind::String => Value::String(String::new()),
        },
    }
}

impl VariableStore {
    /// All start values of `description`.
    pub fn new(description: &'static Description) -> Self {
        let variables = description.variables;
        VariableStore {
            description,
            values: variables.iter().map(start_value).collect(),
            set_explicitly: vec![false; variables.len()],
            derivatives: vec![InputDerivatives::default(); variables.len()],
        }
    }

    /// The values to serialize.
    pub fn stored(&self) -> StoredValues {
        StoredValues {
            values: self.values.clone(),
            set_explicitly: self.set_explicitly.clone(),
            derivatives: self.derivatives.clone(),
        }
    }

    /// A store of `description` holding serialized values: one value and one mark per variable.
    pub fn from_stored(
        description: &'static Description,
        stored: StoredValues,
    ) -> Result<Self, String> {
        let variables = description.variables;
        let n = variables.len();
        if stored.values.len() != n
            || stored.set_explicitly.len() != n
            || stored.derivatives.len() != n
        {
            return Err(format!(
                "{} values, {} marks and {} derivative sets for the {n} variables of {}",
                stored.values.len(),
                stored.set_explicitly.len(),
                stored.derivatives.len(),
                description.model_identifier
            ));
        }
        Ok(VariableStore {
            description,
            values: stored.values,
            set_explicitly: stored.set_explicitly,
            derivatives: stored.derivatives,
        })
    }

    /// The stored value of variable `i`.
    pub fn get(&self, i: usize) -> &Value {
        &self.values[i]
    }

    /// Store an importer-set value of variable `i`.
    pub fn set(&mut self, i: usize, value: Value) {
        self.values[i] = value;
        self.set_explicitly[i] = true;
    }

    /// Move the anchor of input `i`'s polynomial to `time` [s] (its value or a derivative was set there; `None`
    /// before the first step).
    pub fn anchor(&mut self, i: usize, time: Option<f64>) {
        self.derivatives[i].anchor = time;
    }

    /// Anchor every input set before the first step (`None`) at the start time `start_time` [s].
    pub fn resolve_anchors(&mut self, start_time: f64) {
        for (d, explicit) in self.derivatives.iter_mut().zip(&self.set_explicitly) {
            if d.anchor.is_none() && (*explicit || !d.is_held()) {
                d.anchor = Some(start_time);
            }
        }
    }

    /// Store the derivative of order `order` (1..=[`MAX_INPUT_DERIVATIVE_ORDER`], checked by the caller) of input
    /// `i`.
    pub fn set_derivative(&mut self, i: usize, order: usize, value: f64) {
        self.derivatives[i].orders[order - 1] = value;
    }

    /// The derivatives of the Real input `vr` and their anchor time [s] (0 for an input never set, whose
    /// derivatives are 0).
    pub fn derivatives(&self, vr: u32) -> ([f64; MAX_INPUT_DERIVATIVE_ORDER], f64) {
        let d = self.derivatives[self.position(vr, Kind::Real)];
        (d.orders, d.anchor.unwrap_or(0.0))
    }

    /// Replace the value of variable `i` without marking it as set by the importer (a model writes back the values
    /// it really uses).
    pub fn replace(&mut self, i: usize, value: Value) {
        self.values[i] = value;
    }

    /// Index of a variable by value reference within the table (for the fixed variables a model reads).
    pub fn position(&self, vr: u32, kind: Kind) -> usize {
        self.description
            .variables
            .iter()
            .position(|v| v.value_reference == vr && v.kind.accessed_as(kind))
            .unwrap_or_else(|| {
                panic!(
                    "value reference {vr} of kind {kind:?} is not in the modelDescription.xml of {}",
                    self.description.model_identifier
                )
            })
    }

    /// The Real variable `vr`.
    pub fn real(&self, vr: u32) -> f64 {
        match self.values[self.position(vr, Kind::Real)] {
            Value::Real(x) => x,
            _ => unreachable!("value reference {vr} is a Real"),
        }
    }

    /// The Integer or Enumeration variable `vr`.
    pub fn integer(&self, vr: u32) -> i32 {
        match self.values[self.position(vr, Kind::Integer)] {
            Value::Integer(n) => n,
            _ => unreachable!("value reference {vr} is an Integer"),
        }
    }

    /// The Boolean variable `vr`.
    pub fn boolean(&self, vr: u32) -> bool {
        match self.values[self.position(vr, Kind::Boolean)] {
            Value::Boolean(b) => b,
            _ => unreachable!("value reference {vr} is a Boolean"),
        }
    }

    /// The String variable `vr`.
    pub fn string(&self, vr: u32) -> &str {
        match &self.values[self.position(vr, Kind::String)] {
            Value::String(s) => s,
            _ => unreachable!("value reference {vr} is a String"),
        }
    }

    /// Did the importer set variable `vr` explicitly?
    pub fn explicit(&self, vr: u32, kind: Kind) -> bool {
        self.set_explicitly[self.position(vr, kind)]
    }

    /// The importer's value of Real variable `vr`, `None` when it kept the start value.
    pub fn real_override(&self, vr: u32) -> Option<f64> {
        self.explicit(vr, Kind::Real).then(|| self.real(vr))
    }
}

/// Check a value against the variable's type rules before it is stored: finite, inside [min, max], an
/// enumeration item. The message names the variable, the value and the allowed range.
pub fn check_value(v: &VariableInfo, value: &Value) -> Result<(), String> {
    let range = || {
        format!(
            "[{}, {}]",
            v.min.map_or("-inf".to_string(), |m| format!("{m}")),
            v.max.map_or("inf".to_string(), |m| format!("{m}"))
        )
    };
    let unit = if v.unit.is_empty() || v.unit == "1" {
        String::new()
    } else {
        format!(" {}", v.unit)
    };
    match value {
        Value::Real(x) => {
            if !x.is_finite() {
                return Err(format!(
                    "{} = {x} is not a finite number (allowed range {}{unit})",
                    v.name,
                    range()
                ));
            }
            if v.min.is_some_and(|m| *x < m) || v.max.is_some_and(|m| *x > m) {
                return Err(format!(
                    "{} = {x}{unit} is outside the allowed range {}{unit}",
                    v.name,
                    range()
                ));
            }
        }
        Value::Integer(n) => {
            let x = f64::from(*n);
            if v.kind == Kind::Enumeration {
                if !v.items.contains(n) {
                    return Err(format!(
                        "{} = {n} is not an item of its enumeration (allowed: {:?})",
                        v.name, v.items
                    ));
                }
            } else if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                return Err(format!(
                    "{} = {n} is outside the allowed range {}",
                    v.name,
                    range()
                ));
            }
        }
        Value::Boolean(_) | Value::String(_) => {}
    }
    Ok(())
}
