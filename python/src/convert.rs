//! Parameter sets between Python and Rust: a dict (nested like the TOML file, only the fields to change) is turned
//! into a TOML value and merged over the defaults by the model ([`GearTrainParams::from_toml_value`]), so a dict, a
//! TOML file and `--params FILE` of the CLI are validated by one piece of code. Results go back as plain dicts.

use geartrain::analysis::cases::{case_params as apply_case, parse_case};
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::params::GearTrainParams;
use geartrain::valid::ValidParams;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// Any displayable error as a Python `ValueError` carrying its message.
pub fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// `obj` (dict, list, number, bool, str) as a TOML value; `None` entries of a dict are left out (the field keeps
/// its default, e.g. `crack = None` is a healthy train). `path` names the entry in errors.
fn to_toml(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<Option<toml::Value>> {
    if obj.is_none() {
        return Ok(None);
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut table = toml::Table::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                value_error(format!("parameter keys must be strings, got {k} in {path}"))
            })?;
            let sub = if path.is_empty() {
                key.clone()
            } else {
                format!("{path}.{key}")
            };
            if let Some(value) = to_toml(&v, &sub)? {
                table.insert(key, value);
            }
        }
        return Ok(Some(toml::Value::Table(table)));
    }
    if obj.is_instance_of::<PyBool>() {
        return Ok(Some(toml::Value::Boolean(obj.extract()?)));
    }
    if obj.is_instance_of::<PyInt>() {
        let i: i64 = obj.extract().map_err(|_| {
            value_error(format!(
                "parameter `{path}` = {obj} does not fit a 64-bit integer"
            ))
        })?;
        return Ok(Some(toml::Value::Integer(i)));
    }
    if obj.is_instance_of::<PyFloat>() {
        return Ok(Some(toml::Value::Float(obj.extract()?)));
    }
    if obj.is_instance_of::<PyString>() {
        return Ok(Some(toml::Value::String(obj.extract()?)));
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, item) in obj.try_iter()?.enumerate() {
            let item = item?;
            match to_toml(&item, &format!("{path}[{i}]"))? {
                Some(v) => items.push(v),
                None => return Err(value_error(format!("parameter `{path}[{i}]` is None"))),
            }
        }
        return Ok(Some(toml::Value::Array(items)));
    }
    // numpy scalars and other number-likes
    if let Ok(x) = obj.extract::<f64>() {
        return Ok(Some(toml::Value::Float(x)));
    }
    Err(value_error(format!(
        "parameter `{path}` has an unsupported type {}",
        obj.get_type().name()?
    )))
}

/// A TOML value as a Python object (tables as dicts).
fn from_toml<'py>(py: Python<'py>, value: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        toml::Value::String(s) => s.into_pyobject(py)?.into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(x) => x.into_pyobject(py)?.into_any(),
        toml::Value::Boolean(b) => b.into_pyobject(py)?.to_owned().into_any(),
        toml::Value::Datetime(d) => d.to_string().into_pyobject(py)?.into_any(),
        toml::Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(from_toml(py, item)?)?;
            }
            list.into_any()
        }
        toml::Value::Table(table) => {
            let dict = PyDict::new(py);
            for (k, v) in table {
                dict.set_item(k, from_toml(py, v)?)?;
            }
            dict.into_any()
        }
    })
}

/// Overwrites `base` with the entries of `given`, recursing into tables present in both; a `None` entry removes
/// the field, so an optional field (e.g. `gears.i1.inertia`, `crack`) becomes unset.
fn merge_dict(base: &mut toml::Table, given: &Bound<'_, PyDict>, path: &str) -> PyResult<()> {
    for (k, v) in given.iter() {
        let key: String = k.extract().map_err(|_| {
            value_error(format!("parameter keys must be strings, got {k} in {path}"))
        })?;
        let sub = if path.is_empty() {
            key.clone()
        } else {
            format!("{path}.{key}")
        };
        if v.is_none() {
            base.remove(&key);
            continue;
        }
        if let (Ok(d), Some(toml::Value::Table(slot))) = (v.cast::<PyDict>(), base.get_mut(&key)) {
            merge_dict(slot, d, &sub)?;
            continue;
        }
        if let Some(value) = to_toml(&v, &sub)? {
            base.insert(key, value);
        }
    }
    Ok(())
}

/// The parameter set given from Python: a dict of the fields that differ from the defaults (or a complete one,
/// as [`params_to_dict`] gives it), merged over the defaults and validated. `None` is the default set.
pub fn params_of(params: Option<&Bound<'_, PyAny>>) -> PyResult<ValidParams> {
    let Some(obj) = params.filter(|p| !p.is_none()) else {
        return ValidParams::new(GearTrainParams::default()).map_err(value_error);
    };
    let given = obj.cast::<PyDict>().map_err(|_| {
        value_error(format!(
            "a parameter set must be a dict, got {}",
            obj.get_type()
                .name()
                .map_or("?".to_string(), |n| n.to_string())
        ))
    })?;
    let mut merged = default_table()?;
    merge_dict(&mut merged, given, "")?;
    let params: GearTrainParams =
        toml::Value::Table(merged)
            .try_into()
            .map_err(|e: toml::de::Error| {
                value_error(format!("parameter set could not be parsed: {e}"))
            })?;
    ValidParams::new(params).map_err(value_error)
}

fn default_table() -> PyResult<toml::Table> {
    match toml::Value::try_from(GearTrainParams::default()).map_err(value_error)? {
        toml::Value::Table(t) => Ok(t),
        _ => Err(value_error("the default parameter set is not a table")),
    }
}

/// Marks the fields of `defaults` that `value` leaves unset (optional fields set to none) with `None`.
fn mark_unset<'py>(
    py: Python<'py>,
    dict: &Bound<'py, PyDict>,
    value: &toml::Table,
    defaults: &toml::Table,
) -> PyResult<()> {
    for (k, d) in defaults {
        match (value.get(k), d) {
            (None, _) => dict.set_item(k, py.None())?,
            (Some(toml::Value::Table(v)), toml::Value::Table(d)) => {
                if let Ok(Some(sub)) = dict.get_item(k) {
                    if let Ok(sub) = sub.cast::<PyDict>() {
                        mark_unset(py, sub, v, d)?;
                    }
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// A parameter set as a dict (every field; an unset optional field of the defaults is `None`, so the dict
/// round-trips through [`params_of`]).
pub fn params_to_dict<'py>(
    py: Python<'py>,
    params: &GearTrainParams,
) -> PyResult<Bound<'py, PyAny>> {
    let value = toml::Value::try_from(params).map_err(value_error)?;
    let dict = from_toml(py, &value)?;
    if let (toml::Value::Table(v), Ok(d)) = (&value, dict.cast::<PyDict>()) {
        mark_unset(py, d, v, &default_table()?)?;
        // the one optional field that the defaults leave unset themselves: a healthy train has `crack = None`
        if !d.contains("crack")? {
            d.set_item("crack", py.None())?;
        }
    }
    Ok(dict)
}

/// `A`, `B` or `C`.
pub fn case_of(case: &str) -> PyResult<ReferenceCase> {
    parse_case(case).ok_or_else(|| value_error(format!("case = {case:?} is not one of A, B, C")))
}

#[pyfunction]
pub fn default_params(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    params_to_dict(py, &GearTrainParams::default())
}

#[pyfunction]
pub fn params_from_toml<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    let params = GearTrainParams::from_toml_str(text).map_err(value_error)?;
    params_to_dict(py, &params)
}

#[pyfunction]
#[pyo3(signature = (params=None))]
pub fn normalize_params<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let params = params_of(params)?;
    params_to_dict(py, &params)
}

#[pyfunction]
#[pyo3(signature = (case, params=None))]
pub fn case_params<'py>(
    py: Python<'py>,
    case: &str,
    params: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let base = params_of(params)?;
    params_to_dict(py, &apply_case(&base, case_of(case)?))
}
