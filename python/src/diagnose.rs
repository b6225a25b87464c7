//! `diagnose`: the crack-detection study of MODEL.md §15.4 (the same computation as `gearsim diagnose`), and
//! `condition_indicators` / `synchronous_average` / `detection` of the diagnostics chain for signals from elsewhere.

use crate::convert::{params_of, value_error};
use geartrain::analysis::crack_detection::{StudySettings, crack_study, deepest_crack_mm};
use geartrain::analysis::diagnostics::{
    HealthyBaseline, INDICATOR_NAMES, IndicatorSettings, ScatterBand,
    condition_indicators as indicators, detection_length, resample_by_angle,
    sustained_detection_length, synchronous_average as average,
};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A dict of one array per indicator, column `i` of `rows`.
fn by_indicator<'py>(py: Python<'py>, rows: &[[f64; 10]]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (i, name) in INDICATOR_NAMES.iter().enumerate() {
        let column: Vec<f64> = rows.iter().map(|r| r[i]).collect();
        d.set_item(*name, PyArray1::from_vec(py, column))?;
    }
    Ok(d)
}

#[pyfunction]
#[pyo3(signature = (params=None, *, motor_hz=None, loads=None, crack_steps=None, healthy_runs=None,
                    load_scatter=None, te_phase_scatter=None, noise=None, band_sigmas=None, revolutions=None, transient_periods=None,
                    samples_per_mesh=None, seed=None))]
#[allow(clippy::too_many_arguments)]
pub fn diagnose<'py>(
    py: Python<'py>,
    params: Option<&Bound<'py, PyAny>>,
    motor_hz: Option<Vec<f64>>,
    loads: Option<Vec<f64>>,
    crack_steps: Option<usize>,
    healthy_runs: Option<usize>,
    load_scatter: Option<f64>,
    te_phase_scatter: Option<f64>,
    noise: Option<f64>,
    band_sigmas: Option<f64>,
    revolutions: Option<usize>,
    transient_periods: Option<u64>,
    samples_per_mesh: Option<usize>,
    seed: Option<u64>,
) -> PyResult<Bound<'py, PyDict>> {
    let base = params_of(params)?.into_params();
    let d = StudySettings::default();
    let settings = StudySettings {
        motor_hz: motor_hz.unwrap_or(d.motor_hz),
        loads: loads.unwrap_or(d.loads),
        crack_steps: crack_steps.unwrap_or(d.crack_steps),
        healthy_runs: healthy_runs.unwrap_or(d.healthy_runs),
        load_scatter: load_scatter.unwrap_or(d.load_scatter),
        te_phase_scatter: te_phase_scatter.unwrap_or(d.te_phase_scatter),
        noise: noise.unwrap_or(d.noise),
        band_sigmas: band_sigmas.unwrap_or(d.band_sigmas),
        revolutions: revolutions.unwrap_or(d.revolutions),
        transient_periods: transient_periods.unwrap_or(d.transient_periods),
        samples_per_mesh: samples_per_mesh.unwrap_or(d.samples_per_mesh),
        seed: seed.unwrap_or(d.seed),
    };
    let study = py
        .detach(|| crack_study(&base, &settings, |_, _, _, _| {}))
        .map_err(value_error)?;
    let out = PyDict::new(py);
    out.set_item("deepest_crack_mm", study.deepest_crack_mm)?;
    out.set_item("indicators", INDICATOR_NAMES.to_vec())?;
    let mut conditions = Vec::new();
    for c in &study.conditions {
        let cd = PyDict::new(py);
        cd.set_item("motor_hz", c.condition.motor_hz)?;
        cd.set_item("load", c.condition.load)?;
        let sensors = PyDict::new(py);
        for s in &c.sensors {
            let sd = PyDict::new(py);
            let crack: Vec<f64> = s.sweep.iter().map(|(r, _)| r.crack_mm).collect();
            sd.set_item("crack_mm", PyArray1::from_vec(py, crack))?;
            let sweep: Vec<[f64; 10]> = s.sweep.iter().map(|(_, v)| v.values()).collect();
            sd.set_item("sweep", by_indicator(py, &sweep)?)?;
            let healthy: Vec<[f64; 10]> = s.healthy.iter().map(|(_, v)| v.values()).collect();
            sd.set_item("healthy", by_indicator(py, &healthy)?)?;
            let loads: Vec<f64> = s.healthy.iter().map(|(r, _)| r.load_factor).collect();
            sd.set_item("healthy_load_factor", PyArray1::from_vec(py, loads))?;
            let phases: Vec<f64> = s.healthy.iter().map(|(r, _)| r.te_phase_offset).collect();
            sd.set_item("healthy_te_phase_offset", PyArray1::from_vec(py, phases))?;
            let (bands, first, sustained) = (PyDict::new(py), PyDict::new(py), PyDict::new(py));
            for (i, name) in INDICATOR_NAMES.iter().enumerate() {
                let b = &s.bands[i];
                let bd = PyDict::new(py);
                bd.set_item("mean", b.mean)?;
                bd.set_item("std", b.std_dev)?;
                bd.set_item("lower", b.lower)?;
                bd.set_item("upper", b.upper)?;
                bands.set_item(*name, bd)?;
                first.set_item(*name, s.detection[i].first_mm)?;
                sustained.set_item(*name, s.detection[i].sustained_mm)?;
            }
            sd.set_item("band", bands)?;
            sd.set_item("detection_mm", first)?;
            sd.set_item("sustained_detection_mm", sustained)?;
            sensors.set_item(s.sensor.name(), sd)?;
        }
        cd.set_item("sensors", sensors)?;
        conditions.push(cd);
    }
    out.set_item("conditions", conditions)?;
    Ok(out)
}

#[pyfunction]
#[pyo3(signature = (params=None))]
pub fn deepest_crack<'py>(params: Option<&Bound<'py, PyAny>>) -> PyResult<f64> {
    let base = params_of(params)?.into_params();
    deepest_crack_mm(&base).map_err(value_error)
}

#[pyfunction]
#[pyo3(signature = (signal, angle, samples_per_revolution))]
pub fn synchronous_average<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'py, f64>,
    angle: PyReadonlyArray1<'py, f64>,
    samples_per_revolution: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let resampled = resample_by_angle(
        signal.as_slice()?,
        angle.as_slice()?,
        samples_per_revolution,
    )
    .map_err(value_error)?;
    let tsa = average(&resampled).map_err(value_error)?;
    let out = PyDict::new(py);
    out.set_item("average", PyArray1::from_vec(py, tsa.values))?;
    out.set_item("revolutions", tsa.revolutions)?;
    out.set_item("start_angle", resampled.start_angle)?;
    Ok(out)
}

#[pyfunction]
#[pyo3(signature = (average, teeth, *, healthy=None))]
pub fn condition_indicators<'py>(
    py: Python<'py>,
    average: PyReadonlyArray1<'py, f64>,
    teeth: usize,
    healthy: Option<Vec<Vec<f64>>>,
) -> PyResult<Bound<'py, PyDict>> {
    let settings = IndicatorSettings::standard(teeth);
    let baseline = healthy
        .map(|records| HealthyBaseline::from_records(&records, &settings))
        .transpose()
        .map_err(value_error)?;
    let values = indicators(average.as_slice()?, &settings, baseline.as_ref())
        .map_err(value_error)?
        .values();
    let out = PyDict::new(py);
    for (name, v) in INDICATOR_NAMES.iter().zip(values) {
        out.set_item(*name, v)?;
    }
    Ok(out)
}

#[pyfunction]
#[pyo3(signature = (healthy, crack_mm, values, *, band_sigmas=3.0))]
pub fn detection<'py>(
    py: Python<'py>,
    healthy: Vec<f64>,
    crack_mm: Vec<f64>,
    values: Vec<f64>,
    band_sigmas: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let band = ScatterBand::of(&healthy, band_sigmas).map_err(value_error)?;
    let first = detection_length(&band, &crack_mm, &values).map_err(value_error)?;
    let sustained = sustained_detection_length(&band, &crack_mm, &values).map_err(value_error)?;
    let out = PyDict::new(py);
    out.set_item("mean", band.mean)?;
    out.set_item("std", band.std_dev)?;
    out.set_item("lower", band.lower)?;
    out.set_item("upper", band.upper)?;
    out.set_item("runs", band.runs)?;
    out.set_item("detection_mm", first)?;
    out.set_item("sustained_detection_mm", sustained)?;
    Ok(out)
}
