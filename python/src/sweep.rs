//! `sweep`: the rayon bifurcation sweep of the model (`geartrain::analysis::gear_sweep`, the computation of
//! `gearsim bifurcation`) over a list of Ω_I, with the segments it cuts (`segment_ranges`), so that a distributed
//! study can run one segment per task and reproduce the CLI's points exactly.

use crate::convert::{params_of, value_error};
use crate::point::check_window;
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::gear_sweep::{point_cost, sweep_gear_train};
use geartrain::analysis::operating_point::{POINT_ATOL, POINT_RTOL, TransientMode};
use geartrain::analysis::sweep::{Direction, ParameterRange, SweepParams, balanced_segments};
use geartrain::analysis::sweep_setting::SweepSetting;
use geartrain::dynamics::model::DEFAULT_DIVERGENCE_BOUND;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `sweep`: a [`SweepSetting`] by its name.
fn sweep_setting_of(text: &str) -> PyResult<SweepSetting> {
    SweepSetting::parse(text).ok_or_else(|| {
        let names: Vec<String> = SweepSetting::ALL
            .iter()
            .map(|s| format!("{:?}", s.name()))
            .collect();
        value_error(format!(
            "sweep = {text:?} is not one of {}",
            names.join(", ")
        ))
    })
}

/// `transient`: "auto" (the CLI's default: a point continuing from an excitation-locked one tries a short
/// transient first) or "full" (`gearsim bifurcation --full-transient`).
fn transient_of(text: &str) -> PyResult<TransientMode> {
    match text {
        "auto" => Ok(TransientMode::Auto),
        "full" => Ok(TransientMode::Full),
        other => Err(value_error(format!(
            "transient = {other:?} is not one of \"auto\", \"full\""
        ))),
    }
}

/// The integrator's tolerances: 0 < rtol < 1, 0 < atol < inf (as `SolverParams::validate`).
fn check_tolerances(rtol: f64, atol: f64) -> PyResult<()> {
    if !(rtol > 0.0 && rtol < 1.0) {
        return Err(value_error(format!(
            "rtol = {rtol} is outside the allowed range (0, 1)"
        )));
    }
    if !(atol > 0.0 && atol.is_finite()) {
        return Err(value_error(format!(
            "atol = {atol} is outside the allowed range (0, inf)"
        )));
    }
    Ok(())
}

/// Ω_I values: finite, > 0, strictly ascending, at least one.
fn check_omegas(omegas: &[f64]) -> PyResult<()> {
    if omegas.is_empty() {
        return Err(value_error(
            "omegas is empty: a sweep needs at least one Omega_I",
        ));
    }
    for (i, &w) in omegas.iter().enumerate() {
        if !(w.is_finite() && w > 0.0) {
            return Err(value_error(format!(
                "omegas[{i}] = {w} is outside the allowed range (0, inf)"
            )));
        }
        if i > 0 && w <= omegas[i - 1] {
            return Err(value_error(format!(
                "omegas[{i}] = {w} is not above omegas[{}] = {}: the values must be strictly ascending",
                i - 1,
                omegas[i - 1]
            )));
        }
    }
    Ok(())
}

#[pyfunction]
pub fn parameter_range(name: &str, start: f64, stop: f64, step: f64) -> PyResult<Vec<f64>> {
    ParameterRange { start, stop, step }
        .values(name)
        .map_err(value_error)
}

#[pyfunction]
#[pyo3(signature = (omegas, segments, sweep="continuation_up"))]
pub fn segment_ranges(
    omegas: Vec<f64>,
    segments: usize,
    sweep: &str,
) -> PyResult<Vec<(usize, usize)>> {
    check_omegas(&omegas)?;
    if segments == 0 {
        return Err(value_error(
            "segments = 0 is outside the allowed range >= 1",
        ));
    }
    let mut ordered = omegas;
    if sweep_setting_of(sweep)?.direction() == Direction::Down {
        ordered.reverse();
    }
    let costs: Vec<f64> = ordered.iter().map(|&w| point_cost(w)).collect();
    Ok(balanced_segments(&costs, segments)
        .into_iter()
        .map(|r| (r.start, r.end))
        .collect())
}

#[pyfunction]
#[pyo3(signature = (params, omegas, *, sweep="continuation_up", segments=None, overlap=3, transient_periods=400,
                    periods=400, divergence_bound=DEFAULT_DIVERGENCE_BOUND, transient="auto", rtol=POINT_RTOL,
                    atol=POINT_ATOL))]
#[allow(clippy::too_many_arguments)]
pub fn sweep<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    omegas: Vec<f64>,
    sweep: &str,
    segments: Option<usize>,
    overlap: usize,
    transient_periods: u64,
    periods: u64,
    divergence_bound: f64,
    transient: &str,
    rtol: f64,
    atol: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let params = params_of(params)?;
    let transient = transient_of(transient)?;
    check_tolerances(rtol, atol)?;
    check_omegas(&omegas)?;
    check_window(periods, divergence_bound)?;
    if segments == Some(0) {
        return Err(value_error(
            "segments = 0 is outside the allowed range >= 1",
        ));
    }
    let sweep = SweepParams {
        setting: sweep_setting_of(sweep)?,
        segments: segments.unwrap_or_else(rayon::current_num_threads),
        overlap,
        progress: false,
    };
    let (rows, samples) = py
        .detach(|| {
            let point = GearPoint::new(&params)?;
            let mut samples: Vec<(usize, Vec<f64>)> = Vec::new();
            let rows = sweep_gear_train(
                &point,
                &omegas,
                &sweep,
                |omega| {
                    let mut s = GearPoint::paper_settings(omega);
                    s.transient_periods = transient_periods;
                    s.kept_periods = periods;
                    s.divergence_bound = divergence_bound;
                    s.transient = transient;
                    s.solver.rtol = rtol;
                    s.solver.atol = atol;
                    s
                },
                |sample| samples.push((sample.order, sample.u.to_vec())),
            );
            Ok::<_, geartrain::analysis::gear_point::GearPointError>((rows, samples))
        })
        .map_err(value_error)?;
    // samples in Ω order (sweep order reversed for a downward sweep), each point's section in time order
    let n = omegas.len();
    let mut by_omega: Vec<Vec<f64>> = vec![Vec::new(); n];
    for (order, u) in samples {
        let index = if sweep.setting.direction() == Direction::Down {
            n - 1 - order
        } else {
            order
        };
        by_omega[index] = u;
    }
    let sample_omega: Vec<f64> = by_omega
        .iter()
        .zip(&omegas)
        .flat_map(|(u, &w)| std::iter::repeat_n(w, u.len()))
        .collect();
    let sample_u: Vec<f64> = by_omega.into_iter().flatten().collect();
    let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let out = PyDict::new(py);
    out.set_item(
        "omega",
        PyArray1::from_vec(py, rows.iter().map(|r| r.omega).collect()),
    )?;
    out.set_item(
        "regime",
        rows.iter()
            .map(|r| r.regime.to_string())
            .collect::<Vec<_>>(),
    )?;
    out.set_item(
        "family",
        rows.iter()
            .map(|r| r.regime.family().to_string())
            .collect::<Vec<_>>(),
    )?;
    out.set_item(
        "lyapunov",
        PyArray1::from_vec(py, rows.iter().map(|r| nan(r.lyapunov)).collect()),
    )?;
    out.set_item(
        "locked_ratio",
        PyArray1::from_vec(py, rows.iter().map(|r| nan(r.locked_ratio)).collect()),
    )?;
    out.set_item(
        "diverged_at",
        PyArray1::from_vec(py, rows.iter().map(|r| nan(r.diverged_at)).collect()),
    )?;
    out.set_item(
        "diverged_reason",
        rows.iter()
            .map(|r| r.diverged_reason.clone())
            .collect::<Vec<_>>(),
    )?;
    out.set_item(
        "rhs_calls",
        PyArray1::from_vec(py, rows.iter().map(|r| r.rhs_calls).collect()),
    )?;
    out.set_item(
        "method",
        rows.iter()
            .map(|r| r.method.to_string())
            .collect::<Vec<_>>(),
    )?;
    out.set_item(
        "transient_periods",
        PyArray1::from_vec(py, rows.iter().map(|r| r.transient_periods).collect()),
    )?;
    out.set_item(
        "shape",
        rows.iter()
            .map(|r| r.shape.map(|s| s.label.to_string()))
            .collect::<Vec<_>>(),
    )?;
    out.set_item(
        "shape_spread",
        PyArray1::from_vec(
            py,
            rows.iter()
                .map(|r| nan(r.shape.map(|s| s.spread)))
                .collect(),
        ),
    )?;
    out.set_item(
        "shape_clusters",
        PyArray1::from_vec(
            py,
            rows.iter()
                .map(|r| r.shape.map_or(0, |s| s.clusters as u64))
                .collect(),
        ),
    )?;
    out.set_item(
        "shape_thickness",
        PyArray1::from_vec(
            py,
            rows.iter()
                .map(|r| nan(r.shape.map(|s| s.thickness)))
                .collect(),
        ),
    )?;
    out.set_item("sample_omega", PyArray1::from_vec(py, sample_omega))?;
    out.set_item("sample_u", PyArray1::from_vec(py, sample_u))?;
    Ok(out)
}
