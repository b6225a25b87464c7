//! `mesh_tables`: the four mesh tables of a parameter set (k_sum, k_t, μ, λ, friction arms, flash and contact
//! temperature over one period), their first-harmonic fit and ω_e, as numpy arrays.

use crate::convert::{params_of, value_error};
use geartrain::tables::{MeshId, build_tables};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

#[pyfunction]
#[pyo3(signature = (params=None))]
pub fn mesh_tables<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let params = params_of(params)?;
    let tables = py.detach(|| build_tables(&params)).map_err(value_error)?;
    let out = PyDict::new(py);
    out.set_item("omega_e", tables.derived.omega_e)?;
    for id in MeshId::ALL {
        let t = tables.mesh(id);
        let rows = t.rows();
        let column = |f: fn(&geartrain::tables::MeshSample) -> f64| {
            PyArray1::from_vec(py, rows.iter().map(f).collect())
        };
        let d = PyDict::new(py);
        d.set_item(
            "phase",
            PyArray1::from_vec(py, (0..rows.len()).map(|i| t.phase_of_row(i)).collect()),
        )?;
        d.set_item("k_sum", column(|r| r.k_sum))?;
        d.set_item("k_t", column(|r| r.k_t))?;
        d.set_item("mu", column(|r| r.mu))?;
        d.set_item("lambda", column(|r| r.lambda))?;
        d.set_item("arm_driver", column(|r| r.arm_driver))?;
        d.set_item("arm_driven", column(|r| r.arm_driven))?;
        d.set_item("t_flash", column(|r| r.t_flash))?;
        d.set_item("t_contact", column(|r| r.t_contact))?;
        d.set_item("cycles", t.cycles)?;
        d.set_item("points_per_cycle", t.points_per_cycle)?;
        d.set_item("k_avg", t.k_avg)?;
        d.set_item("k_amp", t.k_amp)?;
        d.set_item("k_phase", t.k_phase)?;
        d.set_item("contact_ratio", t.contact_ratio)?;
        out.set_item(id.short_name(), d)?;
    }
    Ok(out)
}
