//! The crack-detection study of MODEL.md §15.4: for every motor speed × load, healthy runs with random torque
//! variations give each condition indicator's healthy band, and a sweep of the crack length on one I1 tooth from 0 to
//! the deepest the stiffness model allows gives its trend and its detection length, for three sensors: the stage-I
//! mesh force F_I (a housing accelerometer), the I1 angular acceleration and the I1 speed ripple (an encoder on the
//! input shaft, differentiated twice or once). Each recording gets white
//! measurement noise, is resampled by the I1 angle and averaged over whole I1 revolutions (module
//! [`super::diagnostics`]). `gearsim diagnose` and `geartrain.diagnose` run it.

use super::cases::CASE_C_CRACK_ANGLE_DEG;
use super::diagnostics::{
    ConditionIndicators, DiagnosticsError, GaussianNoise, HealthyBaseline, INDICATOR_NAMES,
    IndicatorSettings, ScatterBand, condition_indicators, detection_length, moments,
    resample_by_angle, speed_ripple, sustained_detection_length, synchronous_average,
};
use super::gear_point::{GearPoint, GearPointError};
use super::operating_point::LyapunovMode;
use crate::dynamics::FourPlanetModel;
use crate::math;
use crate::params::{Crack, GearTrainParams, ParamError, TePhase};
use crate::valid::ValidParams;
use rayon::prelude::*;
use serde::Serialize;
use std::f64::consts::PI;
use thiserror::Error;

/// The fewest healthy runs a band is drawn from.
pub const MIN_HEALTHY_RUNS: usize = 20;
/// The largest standard deviation of the healthy runs' transmission-error phase offset [rad].
pub const MAX_TE_PHASE_SCATTER: f64 = 1.0;
/// Mixed into the seed for the stream of phase offsets.
const TE_PHASE_STREAM: u64 = 0x7e_9a5e;
/// Mixed into the noise seeds of the sensors after the first two, so that no two sensors and runs share a draw.
const SENSOR_NOISE_STREAM: u64 = 0x5e_4503_d15e;

/// Why a study could not be run.
#[derive(Debug, Error)]
pub enum CrackStudyError {
    /// A setting outside its range; `name` is the setting's field.
    #[error("invalid value for {name}: {value} (allowed: {allowed})")]
    Setting {
        name: &'static str,
        value: String,
        allowed: String,
    },
    #[error(transparent)]
    Params(#[from] ParamError),
    #[error(transparent)]
    Point(#[from] GearPointError),
    #[error("diagnostics: {0}")]
    Diagnostics(#[from] DiagnosticsError),
    /// A run that left the divergence bound.
    #[error(
        "the run at motor {motor_hz} Hz, load factor {load_factor}, crack {crack_mm} mm diverged at tau = {tau} ({reason})"
    )]
    Diverged {
        motor_hz: f64,
        load_factor: f64,
        crack_mm: f64,
        tau: f64,
        reason: String,
    },
}

/// What the study runs; [`StudySettings::default`] is MODEL.md §15.4.
#[derive(Debug, Clone, PartialEq)]
pub struct StudySettings {
    /// Motor (input shaft) frequencies [Hz].
    pub motor_hz: Vec<f64>,
    /// Factors on both torques T_in and T_out (1: the parameter set's).
    pub loads: Vec<f64>,
    /// Cracked points of the sweep: q = q_max · i / steps, i = 1 ..= steps, after q = 0.
    pub crack_steps: usize,
    /// Healthy runs of each band (at least [`MIN_HEALTHY_RUNS`]).
    pub healthy_runs: usize,
    /// Relative standard deviation of the torques between healthy runs.
    pub load_scatter: f64,
    /// Standard deviation of the transmission-error phase between healthy runs [rad]: one offset δψ for every mesh,
    /// added to ψ_j of `options.te_phase` (`pair_entry` or `radians`; MODEL.md §4.9).
    pub te_phase_scatter: f64,
    /// Measurement noise: standard deviation / the sensor's healthy standard deviation.
    pub noise: f64,
    /// Half-width of the healthy band [standard deviations].
    pub band_sigmas: f64,
    /// Whole I1 revolutions averaged.
    pub revolutions: usize,
    /// Stage-I mesh periods discarded (rounded up to whole I1 revolutions).
    pub transient_periods: u64,
    /// Samples per stage-I mesh period.
    pub samples_per_mesh: usize,
    /// Seed of the load variations and the noise.
    pub seed: u64,
}

impl Default for StudySettings {
    fn default() -> Self {
        Self {
            motor_hz: vec![40.0],
            loads: vec![1.0],
            crack_steps: 15,
            healthy_runs: MIN_HEALTHY_RUNS,
            load_scatter: 0.02,
            te_phase_scatter: 0.1,
            noise: 0.1,
            band_sigmas: 3.0,
            revolutions: 8,
            transient_periods: 400,
            samples_per_mesh: 16,
            seed: 1,
        }
    }
}

fn setting(name: &'static str, value: impl ToString, allowed: &str) -> CrackStudyError {
    CrackStudyError::Setting {
        name,
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}

impl StudySettings {
    /// Every setting inside its range, else the error naming it.
    pub fn check(&self) -> Result<(), CrackStudyError> {
        let positive = |name, values: &[f64], hi: f64, allowed: &str| match values
            .iter()
            .find(|v| !(v.is_finite() && **v > 0.0 && **v <= hi))
        {
            Some(v) => Err(setting(name, v, allowed)),
            None if values.is_empty() => Err(setting(name, "[]", "at least one value")),
            None => Ok(()),
        };
        positive(
            "motor_hz",
            &self.motor_hz,
            1000.0,
            "0 < motor frequency <= 1000 Hz",
        )?;
        positive("loads", &self.loads, 10.0, "0 < load factor <= 10")?;
        if self.healthy_runs < MIN_HEALTHY_RUNS {
            return Err(setting(
                "healthy_runs",
                self.healthy_runs,
                &format!(">= {MIN_HEALTHY_RUNS}"),
            ));
        }
        if self.crack_steps < 1 {
            return Err(setting("crack_steps", self.crack_steps, ">= 1"));
        }
        if !(self.load_scatter.is_finite() && (0.0..=0.2).contains(&self.load_scatter)) {
            return Err(setting("load_scatter", self.load_scatter, "0 ..= 0.2"));
        }
        if !(self.te_phase_scatter.is_finite()
            && (0.0..=MAX_TE_PHASE_SCATTER).contains(&self.te_phase_scatter))
        {
            return Err(setting(
                "te_phase_scatter",
                self.te_phase_scatter,
                &format!("0 ..= {MAX_TE_PHASE_SCATTER} rad"),
            ));
        }
        if !(self.noise.is_finite() && (0.0..=10.0).contains(&self.noise)) {
            return Err(setting(
                "noise",
                self.noise,
                "0 ..= 10 (fraction of the signal's standard deviation)",
            ));
        }
        if !(self.band_sigmas.is_finite() && self.band_sigmas > 0.0) {
            return Err(setting("band_sigmas", self.band_sigmas, "> 0"));
        }
        if self.revolutions < 2 {
            return Err(setting("revolutions", self.revolutions, ">= 2"));
        }
        if !(4..=256).contains(&self.samples_per_mesh) {
            return Err(setting(
                "samples_per_mesh",
                self.samples_per_mesh,
                "4 ..= 256",
            ));
        }
        Ok(())
    }
}

/// A sensor: what it reads from the model's outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Sensor {
    /// The stage-I dynamic mesh force F_I [N]: the housing accelerometer's proxy.
    MeshForce,
    /// The angular acceleration of I1 [rad/s²]: the input-shaft encoder's proxy.
    PinionAcceleration,
    /// The I1 speed less its mean [rad/s], what an encoder on the input shaft reads: the ripple the angular
    /// acceleration of eq. (24) integrates to ([`speed_ripple`]; in the paper's model the I1 speed itself is the
    /// prescribed Ω_I, MODEL.md §15.4).
    SpeedRipple,
}

/// Every sensor of the study.
pub const SENSORS: [Sensor; 3] = [
    Sensor::MeshForce,
    Sensor::PinionAcceleration,
    Sensor::SpeedRipple,
];

impl Sensor {
    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            Sensor::MeshForce => "F_I",
            Sensor::PinionAcceleration => "alpha_I1",
            Sensor::SpeedRipple => "w_ripple_I1",
        }
    }
}

/// One run of the study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunSpec {
    /// Index into the speed × load conditions.
    pub condition: usize,
    /// `None`: a healthy run of the band; `Some(i)`: point i of the crack sweep.
    pub sweep_point: Option<usize>,
    /// Factor on the torques (the condition's load with this run's variation).
    pub load_factor: f64,
    /// Offset δψ of the transmission-error phase of every mesh [rad] (0 but in the healthy runs).
    pub te_phase_offset: f64,
    /// Crack length [mm] (0 = healthy).
    pub crack_mm: f64,
    /// Seed of this run's measurement noise.
    pub noise_seed: u64,
}

/// A speed and a load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Condition {
    pub motor_hz: f64,
    pub load: f64,
}

/// Where a sweep leaves the band: its first point outside, and the point from which it stays outside.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Detection {
    pub first_mm: Option<f64>,
    pub sustained_mm: Option<f64>,
}

/// The indicators of every run of one condition and sensor, with the bands and detection lengths (one per
/// [`INDICATOR_NAMES`] entry).
#[derive(Debug, Clone)]
pub struct SensorStudy {
    pub sensor: Sensor,
    pub healthy: Vec<(RunSpec, ConditionIndicators)>,
    /// The sweep in increasing crack length.
    pub sweep: Vec<(RunSpec, ConditionIndicators)>,
    pub bands: Vec<ScatterBand>,
    pub detection: Vec<Detection>,
}

/// One speed and load.
#[derive(Debug, Clone)]
pub struct ConditionStudy {
    pub condition: Condition,
    pub sensors: Vec<SensorStudy>,
}

/// The whole study.
#[derive(Debug, Clone)]
pub struct CrackStudy {
    /// q_max of the sweep [mm].
    pub deepest_crack_mm: f64,
    pub conditions: Vec<ConditionStudy>,
}

/// The noise-free sensor signals of one run (in the order of [`SENSORS`]) and the I1 angle at the same instants.
struct Recording {
    signals: [Vec<f64>; 3],
    angle: Vec<f64>,
    teeth: usize,
    samples_per_revolution: usize,
}

/// `base` at motor frequency `motor_hz`, torques × `load_factor`, the transmission-error phase of every mesh moved
/// by `te_phase_offset` [rad], flash-temperature stiffness on and a crack of `crack_mm` at ν = 70° (none at 0).
fn run_params(
    base: &GearTrainParams,
    motor_hz: f64,
    load_factor: f64,
    te_phase_offset: f64,
    crack_mm: f64,
) -> Result<ValidParams, CrackStudyError> {
    let mut p = base.clone();
    p.operating.motor_frequency = motor_hz;
    p.operating.input_torque *= load_factor;
    p.operating.output_torque *= load_factor;
    if te_phase_offset != 0.0 {
        for phase in &mut p.options.te_phase {
            *phase = match *phase {
                TePhase::PairEntry => TePhase::Radians(te_phase_offset),
                TePhase::Radians(psi) => TePhase::Radians(psi + te_phase_offset),
                other => {
                    return Err(setting(
                        "te_phase_scatter",
                        te_phase_offset,
                        &format!(
                            "0 with options.te_phase = {other:?} (offsets need pair_entry or radians)"
                        ),
                    ));
                }
            };
        }
    }
    p.crack = (crack_mm > 0.0).then(|| Crack::from_mm_deg(crack_mm, CASE_C_CRACK_ANGLE_DEG));
    p.options.thermal_mode = base.options.thermal_mode.with_flash(true);
    Ok(ValidParams::new(p)?)
}

/// The deepest crack the stiffness model allows at ν = 70°: its tip on the tooth centre line, q_max = h_b / sin ν
/// (MODEL.md §4.3), shortened by one part in 1e9 so that rounding cannot put the tip past the line [mm].
pub fn deepest_crack_mm(base: &GearTrainParams) -> Result<f64, ParamError> {
    let valid =
        run_params(base, base.operating.motor_frequency, 1.0, 0.0, 0.0).map_err(|e| match e {
            CrackStudyError::Params(e) => e,
            other => unreachable!("without a phase offset only the parameters can fail: {other}"),
        })?;
    let h_b = valid.geometry().stage_i.driver.base_half_thickness;
    Ok(1e3 * h_b / math::sin(CASE_C_CRACK_ANGLE_DEG.to_radians()) * (1.0 - 1e-9))
}

/// Runs `spec` and records the sensors.
fn record(
    base: &GearTrainParams,
    condition: Condition,
    spec: &RunSpec,
    settings: &StudySettings,
) -> Result<Recording, CrackStudyError> {
    let params = run_params(
        base,
        condition.motor_hz,
        spec.load_factor,
        spec.te_phase_offset,
        spec.crack_mm,
    )?;
    let teeth = params.gears.i1.teeth as usize;
    let point = GearPoint::new(&params)?;
    let omega = 2.0 * PI * condition.motor_hz * teeth as f64 / point.omega_e();
    let mut run_settings = GearPoint::paper_settings(omega);
    // whole revolutions of transient: the recording starts at a revolution of I1
    run_settings.transient_periods =
        settings.transient_periods.div_ceil(teeth as u64) * teeth as u64;
    // one revolution more than averaged for the first reference, one for the rounding of the last sample
    run_settings.kept_periods = ((settings.revolutions + 2) * teeth) as u64;
    run_settings.uniform_dt = Some(run_settings.period / settings.samples_per_mesh as f64);
    run_settings.lyapunov = LyapunovMode::Off;
    let run = point.run_from_static(omega, &run_settings)?;
    if let Some(d) = &run.divergence {
        return Err(CrackStudyError::Diverged {
            motor_hz: condition.motor_hz,
            load_factor: spec.load_factor,
            crack_mm: spec.crack_mm,
            tau: d.t,
            reason: d.reason.clone(),
        });
    }
    let model = point.model_at(omega)?;
    let mut force = Vec::with_capacity(run.samples.len());
    let mut acceleration = Vec::with_capacity(run.samples.len());
    let mut time = Vec::with_capacity(run.samples.len());
    let mut angle = Vec::with_capacity(run.samples.len());
    for (tau, y) in &run.samples {
        let o = model.outputs(*tau, y);
        force.push(o.meshes[0].force);
        acceleration.push(o.angular_acceleration.i1);
        time.push(o.time);
        // the I1 angle: z_I1 mesh cycles per revolution
        angle.push(2.0 * PI * y[FourPlanetModel::PHASE] / teeth as f64);
    }
    // the samples are uniform in time
    let span = time.last().zip(time.first()).map_or(0.0, |(b, a)| b - a);
    let dt = span / time.len().saturating_sub(1).max(1) as f64;
    let ripple = speed_ripple(&acceleration, dt)?;
    Ok(Recording {
        signals: [force, acceleration, ripple],
        angle,
        teeth,
        samples_per_revolution: teeth * settings.samples_per_mesh,
    })
}

/// `recording`'s sensor `k` with noise of standard deviation `sigma`, resampled and averaged over its first
/// `revolutions` whole revolutions.
fn averaged(
    recording: &Recording,
    k: usize,
    sigma: f64,
    seed: u64,
    revolutions: usize,
) -> Result<Vec<f64>, DiagnosticsError> {
    let clean = &recording.signals[k];
    let noise = GaussianNoise::new(seed).samples(clean.len(), sigma);
    let measured: Vec<f64> = clean.iter().zip(&noise).map(|(x, n)| x + n).collect();
    let samples_per_revolution = recording.samples_per_revolution;
    let mut resampled = resample_by_angle(&measured, &recording.angle, samples_per_revolution)?;
    // exactly `revolutions` of the recorded revolutions + 2, wherever the first reference falls
    resampled
        .values
        .truncate(revolutions * samples_per_revolution);
    let average = synchronous_average(&resampled)?;
    if average.revolutions < revolutions {
        return Err(DiagnosticsError::TooFewRevolutions {
            name: "recording",
            revolutions: average.revolutions,
            min: revolutions,
        });
    }
    Ok(average.values)
}

/// The indicators, bands and detection lengths of sensor `k` over the `runs` of one condition.
fn study_sensor(
    runs: &[&(RunSpec, Recording)],
    k: usize,
    settings: &StudySettings,
) -> Result<SensorStudy, CrackStudyError> {
    let is_healthy = |s: &RunSpec| s.sweep_point.is_none();
    let healthy_std: Vec<f64> = runs
        .iter()
        .filter(|(s, _)| is_healthy(s))
        .map(|(_, r)| moments::variance(&r.signals[k]).sqrt())
        .collect();
    let sigma = settings.noise * healthy_std.iter().sum::<f64>() / healthy_std.len() as f64;
    let averages: Vec<(RunSpec, Vec<f64>)> = runs
        .iter()
        .map(|(s, r)| {
            // sensors 0 and 1 on the seeds 2n and 2n + 1 of run n; each further pair on a stream of its own
            let stream = (k / 2) as u64 * SENSOR_NOISE_STREAM;
            let seed = s.noise_seed.wrapping_mul(2).wrapping_add(k as u64 % 2) ^ stream;
            Ok((*s, averaged(r, k, sigma, seed, settings.revolutions)?))
        })
        .collect::<Result<_, DiagnosticsError>>()?;
    let indicator_settings = IndicatorSettings::standard(runs[0].1.teeth);
    let healthy_records: Vec<Vec<f64>> = averages
        .iter()
        .filter(|(s, _)| is_healthy(s))
        .map(|(_, a)| a.clone())
        .collect();
    let baseline = HealthyBaseline::from_records(&healthy_records, &indicator_settings)?;
    let scored: Vec<(RunSpec, ConditionIndicators)> = averages
        .iter()
        .map(|(s, a)| {
            Ok((
                *s,
                condition_indicators(a, &indicator_settings, Some(&baseline))?,
            ))
        })
        .collect::<Result<_, DiagnosticsError>>()?;
    let (healthy, mut sweep): (Vec<_>, Vec<_>) =
        scored.into_iter().partition(|(s, _)| is_healthy(s));
    sweep.sort_by_key(|(s, _)| s.sweep_point);
    let lengths: Vec<f64> = sweep.iter().map(|(s, _)| s.crack_mm).collect();
    let mut bands = Vec::new();
    let mut detection = Vec::new();
    for i in 0..INDICATOR_NAMES.len() {
        let values: Vec<f64> = healthy.iter().map(|(_, c)| c.values()[i]).collect();
        let band = ScatterBand::of(&values, settings.band_sigmas)?;
        let trend: Vec<f64> = sweep.iter().map(|(_, c)| c.values()[i]).collect();
        detection.push(Detection {
            first_mm: detection_length(&band, &lengths, &trend)?,
            sustained_mm: sustained_detection_length(&band, &lengths, &trend)?,
        });
        bands.push(band);
    }
    Ok(SensorStudy {
        sensor: SENSORS[k],
        healthy,
        sweep,
        bands,
        detection,
    })
}

/// The runs of `settings`: per condition the healthy runs (torques varied) and the sweep 0, q_max/n, …, q_max.
fn run_specs(settings: &StudySettings, conditions: &[Condition], q_max: f64) -> Vec<RunSpec> {
    let mut variation = GaussianNoise::new(settings.seed);
    // a stream of its own, so that the load variations of a seed do not depend on the phase scatter
    let mut phase_variation = GaussianNoise::new(settings.seed ^ TE_PHASE_STREAM);
    let mut specs = Vec::new();
    for (c, condition) in conditions.iter().enumerate() {
        for _ in 0..settings.healthy_runs {
            let load_factor =
                condition.load * (1.0 + settings.load_scatter * variation.next_gaussian());
            let te_phase_offset = settings.te_phase_scatter * phase_variation.next_gaussian();
            specs.push((c, None, load_factor, te_phase_offset, 0.0));
        }
        for i in 0..=settings.crack_steps {
            let q = q_max * i as f64 / settings.crack_steps as f64;
            specs.push((c, Some(i), condition.load, 0.0, q));
        }
    }
    specs
        .into_iter()
        .enumerate()
        .map(
            |(n, (condition, sweep_point, load_factor, te_phase_offset, crack_mm))| RunSpec {
                condition,
                sweep_point,
                load_factor,
                te_phase_offset,
                crack_mm,
                noise_seed: settings.seed.wrapping_mul(1_000_003).wrapping_add(n as u64),
            },
        )
        .collect()
}

/// Runs the study of `settings` on `base` (the runs in parallel); `progress(done, total, run)` is called as each
/// run finishes.
pub fn crack_study(
    base: &GearTrainParams,
    settings: &StudySettings,
    progress: impl Fn(usize, usize, &RunSpec, Condition) + Sync,
) -> Result<CrackStudy, CrackStudyError> {
    settings.check()?;
    let q_max = deepest_crack_mm(base)?;
    let conditions: Vec<Condition> = settings
        .motor_hz
        .iter()
        .flat_map(|&motor_hz| {
            settings
                .loads
                .iter()
                .map(move |&load| Condition { motor_hz, load })
        })
        .collect();
    let specs = run_specs(settings, &conditions, q_max);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let recordings: Vec<(RunSpec, Recording)> = specs
        .par_iter()
        .map(|spec| {
            let condition = conditions[spec.condition];
            let recording = record(base, condition, spec, settings)?;
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(n, specs.len(), spec, condition);
            Ok((*spec, recording))
        })
        .collect::<Result<_, CrackStudyError>>()?;
    let studies = conditions
        .iter()
        .enumerate()
        .map(|(c, &condition)| {
            let runs: Vec<&(RunSpec, Recording)> = recordings
                .iter()
                .filter(|(s, _)| s.condition == c)
                .collect();
            let sensors = (0..SENSORS.len())
                .map(|k| study_sensor(&runs, k, settings))
                .collect::<Result<_, _>>()?;
            Ok(ConditionStudy { condition, sensors })
        })
        .collect::<Result<_, CrackStudyError>>()?;
    Ok(CrackStudy {
        deepest_crack_mm: q_max,
        conditions: studies,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sweep_ends_at_the_crack_tip_on_the_centre_line() {
        // MODEL.md §4.3: r_b sin α_2 = 1.4105 mm for I1 (four digits), q_max = 1.4105 / sin 70° = 1.5010 mm
        let q = deepest_crack_mm(&GearTrainParams::default()).unwrap();
        assert!(
            (q - 1.4105 / math::sin(70f64.to_radians())).abs() < 1e-4,
            "q_max {q}"
        );
        // and the stiffness model accepts it
        assert!(run_params(&GearTrainParams::default(), 40.0, 1.0, 0.0, q).is_ok());
    }

    #[test]
    fn the_phase_scatter_varies_the_healthy_runs_only_and_leaves_the_load_draws() {
        let condition = [Condition {
            motor_hz: 40.0,
            load: 1.0,
        }];
        let without = run_specs(
            &StudySettings {
                te_phase_scatter: 0.0,
                ..StudySettings::default()
            },
            &condition,
            1.5,
        );
        let with = run_specs(&StudySettings::default(), &condition, 1.5);
        assert_eq!(StudySettings::default().te_phase_scatter, 0.1);
        assert!(without.iter().all(|r| r.te_phase_offset == 0.0));
        let offsets: Vec<f64> = with
            .iter()
            .filter(|r| r.sweep_point.is_none())
            .map(|r| r.te_phase_offset)
            .collect();
        assert_eq!(offsets.len(), MIN_HEALTHY_RUNS);
        let rms = (offsets.iter().map(|x| x * x).sum::<f64>() / offsets.len() as f64).sqrt();
        assert!(rms > 0.05 && rms < 0.2, "rms of 20 draws of σ = 0.1: {rms}");
        assert!(
            with.iter()
                .filter(|r| r.sweep_point.is_some())
                .all(|r| r.te_phase_offset == 0.0)
        );
        for (a, b) in without.iter().zip(&with) {
            assert_eq!(a.load_factor, b.load_factor);
        }
    }

    #[test]
    fn a_phase_offset_moves_pair_entry_and_radians_and_refuses_the_derived_readings() {
        let mut base = GearTrainParams::default();
        base.options.te_phase[1] = TePhase::Radians(0.5);
        let p = run_params(&base, 40.0, 1.0, 0.1, 0.0).unwrap();
        assert_eq!(p.options.te_phase[0], TePhase::Radians(0.1));
        assert_eq!(p.options.te_phase[1], TePhase::Radians(0.5 + 0.1));
        base.options.te_phase[2] = TePhase::Shared;
        let e = run_params(&base, 40.0, 1.0, 0.1, 0.0)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("te_phase_scatter") && e.contains("Shared"),
            "{e}"
        );
        // no offset, no change: the sweep runs of any reading
        assert!(run_params(&base, 40.0, 1.0, 0.0, 0.0).is_ok());
    }

    #[test]
    fn settings_out_of_range_are_named() {
        let bad = |s: StudySettings| s.check().unwrap_err().to_string();
        let e = bad(StudySettings {
            healthy_runs: 19,
            ..StudySettings::default()
        });
        assert!(e.contains("healthy_runs: 19") && e.contains(">= 20"), "{e}");
        let e = bad(StudySettings {
            motor_hz: vec![40.0, f64::NAN],
            ..StudySettings::default()
        });
        assert!(e.contains("motor_hz: NaN"), "{e}");
        let e = bad(StudySettings {
            loads: vec![],
            ..StudySettings::default()
        });
        assert!(e.contains("loads"), "{e}");
        let e = bad(StudySettings {
            te_phase_scatter: 1.5,
            ..StudySettings::default()
        });
        assert!(
            e.contains("te_phase_scatter: 1.5") && e.contains("0 ..= 1 rad"),
            "{e}"
        );
        assert!(StudySettings::default().check().is_ok());
    }
}
