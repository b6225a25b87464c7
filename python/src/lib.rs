//! `geartrain._native`: the Python extension over the geartrain model crate. Thin: each function converts its
//! arguments, releases the GIL while Rust computes, and converts the result to dicts and numpy arrays. Every
//! rejected input raises `ValueError` with the model's message (the parameter, its value and the allowed range).
//! The documented Python API is `geartrain/__init__.py` and `geartrain/_native.pyi`.

mod convert;
mod diagnose;
mod intervals;
mod modal;
mod point;
mod sweep;
mod tables;

use pyo3::prelude::*;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(convert::default_params, m)?)?;
    m.add_function(wrap_pyfunction!(convert::params_from_toml, m)?)?;
    m.add_function(wrap_pyfunction!(convert::normalize_params, m)?)?;
    m.add_function(wrap_pyfunction!(convert::case_params, m)?)?;
    m.add_function(wrap_pyfunction!(tables::mesh_tables, m)?)?;
    m.add_function(wrap_pyfunction!(point::run_point, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::segment_ranges, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::parameter_range, m)?)?;
    m.add_function(wrap_pyfunction!(modal::modal, m)?)?;
    m.add_function(wrap_pyfunction!(diagnose::diagnose, m)?)?;
    m.add_function(wrap_pyfunction!(diagnose::deepest_crack, m)?)?;
    m.add_function(wrap_pyfunction!(diagnose::synchronous_average, m)?)?;
    m.add_function(wrap_pyfunction!(diagnose::condition_indicators, m)?)?;
    m.add_function(wrap_pyfunction!(diagnose::detection, m)?)?;
    m.add_function(wrap_pyfunction!(intervals::compare_with_paper, m)?)?;
    m.add_function(wrap_pyfunction!(intervals::reference_intervals, m)?)?;
    m.add_function(wrap_pyfunction!(intervals::paper_observations, m)?)?;
    // the defaults of an analysed point, one source for the Python signatures (geartrain/__init__.py, spec.py)
    m.add(
        "DIVERGENCE_BOUND",
        geartrain::dynamics::model::DEFAULT_DIVERGENCE_BOUND,
    )?;
    m.add(
        "POINT_RTOL",
        geartrain::analysis::operating_point::POINT_RTOL,
    )?;
    m.add(
        "POINT_ATOL",
        geartrain::analysis::operating_point::POINT_ATOL,
    )?;
    Ok(())
}
