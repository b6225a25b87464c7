//! `modal`: the linearised natural frequencies and mode shapes of the train at its mean mesh stiffnesses (the
//! computation of `gearsim modal`).

use crate::convert::{params_of, value_error};
use geartrain::analysis::gear_point::GearPoint;
use geartrain::dynamics::modal::modal_analysis;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

#[pyfunction]
#[pyo3(signature = (params=None))]
pub fn modal<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let params = params_of(params)?;
    let analysis = py
        .detach(|| {
            let point = GearPoint::new(&params)?;
            let model = point.model();
            Ok::<_, geartrain::analysis::gear_point::GearPointError>(modal_analysis(
                &model.tables().derived,
                model.constants().k_mean,
            ))
        })
        .map_err(value_error)?;
    let modes = &analysis.modes;
    let matrix = |rows: Vec<&Vec<f64>>| -> PyResult<Bound<'py, PyAny>> {
        let width = rows.first().map_or(0, |r| r.len());
        let flat: Vec<f64> = rows.iter().flat_map(|r| r.iter().copied()).collect();
        Ok(PyArray1::from_vec(py, flat)
            .reshape([rows.len(), width])?
            .into_any())
    };
    let out = PyDict::new(py);
    out.set_item("omega_e", analysis.omega_e)?;
    out.set_item("k_mean", PyArray1::from_slice(py, &analysis.k_mean))?;
    out.set_item(
        "omega",
        PyArray1::from_vec(py, modes.iter().map(|m| m.omega).collect()),
    )?;
    out.set_item(
        "hz",
        PyArray1::from_vec(py, modes.iter().map(|m| m.hz).collect()),
    )?;
    out.set_item(
        "omega_over_omega_e",
        PyArray1::from_vec(py, modes.iter().map(|m| m.omega_over_omega_e).collect()),
    )?;
    out.set_item("angles", matrix(modes.iter().map(|m| &m.angles).collect())?)?;
    out.set_item(
        "deflections",
        matrix(modes.iter().map(|m| &m.deflections).collect())?,
    )?;
    Ok(out)
}
