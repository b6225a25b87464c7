//! Regime intervals of a sweep and their comparison with the paper's (MODEL.md §7 via
//! `geartrain::analysis::intervals`): the boundary errors a calibration or a sensitivity study measures.

use crate::convert::{case_of, value_error};
use geartrain::analysis::classify::Regime;
use geartrain::analysis::intervals::{
    RegimeInterval, compare_intervals, merge_intervals, reference_intervals as paper_intervals,
};
use geartrain::analysis::observations::paper_observations as observations_of;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

fn interval_list<'py>(
    py: Python<'py>,
    intervals: &[RegimeInterval],
) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for iv in intervals {
        let d = PyDict::new(py);
        d.set_item("regime", iv.regime.to_string())?;
        d.set_item("start", iv.start)?;
        d.set_item("end", iv.end)?;
        d.set_item("points", iv.points)?;
        list.append(d)?;
    }
    Ok(list)
}

#[pyfunction]
pub fn reference_intervals<'py>(py: Python<'py>, case: &str) -> PyResult<Bound<'py, PyList>> {
    interval_list(py, &paper_intervals(case_of(case)?))
}

#[pyfunction]
pub fn paper_observations<'py>(py: Python<'py>, case: &str) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for o in observations_of(case_of(case)?) {
        let d = PyDict::new(py);
        d.set_item("omega", o.omega)?;
        d.set_item("regime", o.regime.to_string())?;
        d.set_item("lines", o.lines.to_vec())?;
        d.set_item("only", o.only)?;
        list.append(d)?;
    }
    Ok(list)
}

#[pyfunction]
pub fn compare_with_paper<'py>(
    py: Python<'py>,
    omegas: Vec<f64>,
    regimes: Vec<String>,
    case: &str,
) -> PyResult<Bound<'py, PyDict>> {
    if omegas.len() != regimes.len() {
        return Err(value_error(format!(
            "omegas has {} entries and regimes {}: one regime per Omega_I",
            omegas.len(),
            regimes.len()
        )));
    }
    let mut points = Vec::with_capacity(omegas.len());
    for (w, label) in omegas.iter().zip(&regimes) {
        let regime = Regime::parse(label).ok_or_else(|| {
            value_error(format!(
                "regime {label:?} is not one of periodic-N, quasi-periodic, 2T-quasi-periodic, chaotic, diverged"
            ))
        })?;
        points.push((*w, regime));
    }
    let intervals = merge_intervals(&points, 1);
    let c = compare_intervals(&intervals, &paper_intervals(case_of(case)?));
    let out = PyDict::new(py);
    out.set_item("intervals", interval_list(py, &intervals)?)?;
    let boundaries = PyList::empty(py);
    for b in &c.boundaries {
        let d = PyDict::new(py);
        d.set_item("from", b.from.to_string())?;
        d.set_item("to", b.to.to_string())?;
        d.set_item("reference", b.reference)?;
        d.set_item("simulated", b.simulated)?;
        d.set_item("one_sided", b.one_sided)?;
        boundaries.append(d)?;
    }
    out.set_item("boundaries", boundaries)?;
    out.set_item("mean_abs_error", c.mean_abs_error)?;
    out.set_item(
        "mean_abs_error_with_one_sided",
        c.mean_abs_error_with_one_sided,
    )?;
    out.set_item("unmatched_reference", c.unmatched_reference)?;
    out.set_item("unmatched_simulated", c.unmatched_simulated)?;
    Ok(out)
}
