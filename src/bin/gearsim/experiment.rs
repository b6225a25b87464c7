//! `gearsim experiment`: the paper's §4.2.1 comparison (Figs 9, 10) — a run in SI time at the motor speed,
//! sampled at 3000 Hz, 2048 points, the normalised FFT of the stage-I (high-speed) mesh acceleration, and the
//! lines f_I, f_II, 2f_II, f_I ± f_d, f_d looked up (DIR/peaks.json, DIR/lines.csv, DIR/spectrum.csv, PNG).

use crate::analysis_files::{CsvFile, prepare_dir, write_json};
use crate::cli_error::{CliError, invalid};
use clap::{Args, ValueEnum};
use geartrain::analysis::cases::CASE_C_CRACK_ANGLE_DEG;
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::operating_point::LyapunovMode;
use geartrain::analysis::spectrum::{
    GEAR_TRAIN_LINES, IdentifiedLine, LineCriteria, Window, amplitude_spectrum, identify_lines,
};
use geartrain::params::{Crack, GearTrainParams, ThermalMode};
use geartrain::plot::spectrum::{LineMarker, SpectrumChart, draw_spectrum};
use serde::Serialize;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// Sampling of the paper's experiment (MODEL.md §6: 3000 Hz, 2048 points, 1.465 Hz resolution).
pub const SAMPLE_RATE_HZ: f64 = 3000.0;
pub const SAMPLES: usize = 2048;
/// The lines written to peaks.json (other tools read these names).
pub const PEAK_KEYS: [&str; 6] = ["f_I", "f_II", "2f_II", "f_I-f_d", "f_I+f_d", "f_d"];

/// Flash temperature on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FlashArg {
    On,
    Off,
}

#[derive(Args, Debug)]
pub struct ExperimentArgs {
    /// Motor (input shaft) frequency [Hz]; f_I = motor · z_I1.
    #[arg(long, default_value_t = 40.0, allow_negative_numbers = true)]
    pub motor_hz: f64,
    /// Crack length q on one I1 tooth [mm] at ν = 70°; 0 = healthy.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub crack_q: f64,
    /// Flash-temperature stiffness (mode M1 unless the parameter file says otherwise).
    #[arg(long, value_enum, default_value = "on")]
    pub flash: FlashArg,
    /// Parameter file (TOML or JSON).
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Stage-I mesh periods discarded as transient before the 2048 samples (MODEL.md §5: 400).
    #[arg(long, default_value_t = 400)]
    pub transient_periods: u64,
    /// |u_I| beyond which the run counts as diverged and stops.
    #[arg(long, default_value_t = 1e3, allow_negative_numbers = true)]
    pub divergence_bound: f64,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
}

/// Transient and divergence bound of an experiment run.
#[derive(Debug, Clone, Copy)]
pub struct ExperimentWindow {
    pub transient_periods: u64,
    pub divergence_bound: f64,
}

impl ExperimentWindow {
    /// MODEL.md §5: 400 transient periods; bound 1e3.
    pub fn paper() -> Self {
        Self {
            transient_periods: 400,
            divergence_bound: 1e3,
        }
    }
}

/// One entry of peaks.json.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PeakEntry {
    /// Frequency of the spectrum's bin at the line [Hz].
    pub hz: f64,
    /// Normalised amplitude (largest bin = 1) [-].
    pub amplitude: f64,
}

/// The parameter set of an experiment run.
pub fn experiment_params(
    base: &GearTrainParams,
    motor_hz: f64,
    crack_q_mm: f64,
    flash: FlashArg,
) -> Result<GearTrainParams, CliError> {
    if !(motor_hz.is_finite() && motor_hz > 0.0 && motor_hz <= 1000.0) {
        return Err(invalid(
            "--motor-hz",
            motor_hz,
            "0 < motor frequency <= 1000 Hz",
        ));
    }
    if !(crack_q_mm.is_finite() && crack_q_mm >= 0.0) {
        return Err(invalid("--crack-q", crack_q_mm, ">= 0 mm (0 = healthy)"));
    }
    let mut p = base.clone();
    p.operating.motor_frequency = motor_hz;
    p.crack = (crack_q_mm > 0.0).then(|| Crack::from_mm_deg(crack_q_mm, CASE_C_CRACK_ANGLE_DEG));
    p.options.thermal_mode = match (flash, base.options.thermal_mode) {
        (FlashArg::Off, _) => ThermalMode::Off,
        (FlashArg::On, ThermalMode::Off) => ThermalMode::M1,
        (FlashArg::On, mode) => mode,
    };
    p.validate()?;
    Ok(p)
}

pub fn run(args: &ExperimentArgs) -> Result<(), CliError> {
    let base = match &args.params {
        Some(path) => GearTrainParams::load(path)?,
        None => GearTrainParams::default(),
    };
    let params = experiment_params(&base, args.motor_hz, args.crack_q, args.flash)?;
    if !(args.divergence_bound.is_finite() && args.divergence_bound > 0.0) {
        return Err(invalid(
            "--divergence-bound",
            args.divergence_bound,
            "finite and > 0",
        ));
    }
    let window = ExperimentWindow {
        transient_periods: args.transient_periods,
        divergence_bound: args.divergence_bound,
    };
    let dir = prepare_dir(&args.out)?;
    let title = format!(
        "motor {} Hz, crack q = {} mm, flash {:?}",
        args.motor_hz, args.crack_q, args.flash
    );
    let result = experiment_to_dir(&params, &window, &dir, "", &title)?;
    for (k, v) in &result.peaks {
        eprintln!("  {k:>8}: {:8.1} Hz  amplitude {:.4}", v.hz, v.amplitude);
    }
    Ok(())
}

/// What an experiment run found.
pub struct ExperimentResult {
    /// peaks.json: normalised amplitudes.
    pub peaks: BTreeMap<String, PeakEntry>,
    /// Every line of MODEL.md §5 step 5 with its raw amplitude [m/s²] and presence.
    pub lines: Vec<IdentifiedLine>,
}

/// Runs the experiment of `params` and writes `{prefix}acceleration.csv` (the sampled series),
/// `{prefix}peaks.json`, `{prefix}lines.csv`, `{prefix}spectrum.csv` and `{prefix}spectrum.png`. A diverged run
/// writes the samples it has to `{prefix}acceleration.csv` and returns [`CliError::Diverged`].
pub fn experiment_to_dir(
    params: &GearTrainParams,
    window: &ExperimentWindow,
    dir: &Path,
    prefix: &str,
    title: &str,
) -> Result<ExperimentResult, CliError> {
    let point = GearPoint::new(params)?;
    let omega_e = point.omega_e();
    let f_mesh_hz = params.operating.motor_frequency * params.gears.i1.teeth as f64;
    let omega = 2.0 * PI * f_mesh_hz / omega_e;
    let mut settings = GearPoint::paper_settings(omega);
    let dt = omega_e / SAMPLE_RATE_HZ; // one sample interval in τ
    settings.kept_periods = ((SAMPLES as f64 * dt) / settings.period).ceil() as u64 + 1;
    settings.uniform_dt = Some(dt);
    settings.lyapunov = LyapunovMode::Off;
    settings.transient_periods = window.transient_periods;
    settings.divergence_bound = window.divergence_bound;
    let run = point.run_from_static(omega, &settings)?;
    let model = point.model_at(omega)?;
    // SI acceleration of the stage-I mesh, ẍ_I = p ω_e² ü_I [m/s²]
    let series_path = dir.join(format!("{prefix}acceleration.csv"));
    let mut series = CsvFile::create(&series_path, &["tau", "time_s", "accel_I_m_s2"])?;
    let mut accel: Vec<f64> = Vec::with_capacity(SAMPLES);
    for (tau, y) in run.samples.iter().take(SAMPLES) {
        let o = model.outputs(*tau, y);
        series.row(&[*tau, o.time, o.meshes[0].x_ddot])?;
        accel.push(o.meshes[0].x_ddot);
    }
    series.finish()?;
    if let Some(d) = &run.divergence {
        return Err(CliError::Diverged {
            tau: d.t,
            reason: d.reason.clone(),
            samples: accel.len(),
            path: series_path,
        });
    }
    let raw = amplitude_spectrum(&accel, 1.0 / SAMPLE_RATE_HZ, Window::Hann)
        .map_err(|e| CliError::Model(format!("spectrum: {e}")))?;
    let lines: Vec<IdentifiedLine> =
        identify_lines(&raw, f_mesh_hz, &GEAR_TRAIN_LINES, &LineCriteria::default());
    let largest = raw.amplitude.iter().cloned().fold(0.0, f64::max);
    let scale = if largest > 0.0 { 1.0 / largest } else { 1.0 };
    let spectrum = raw.normalised();
    let mut csv = CsvFile::create(
        &dir.join(format!("{prefix}spectrum.csv")),
        &["hz", "amplitude"],
    )?;
    for (f, a) in spectrum.frequency.iter().zip(&spectrum.amplitude) {
        csv.row(&[*f, *a])?;
    }
    csv.finish()?;
    let mut table = CsvFile::create(
        &dir.join(format!("{prefix}lines.csv")),
        &[
            "label",
            "expected_hz",
            "hz",
            "amplitude_m_s2",
            "normalised_amplitude",
            "prominence",
            "present",
        ],
    )?;
    for l in &lines {
        table.line(&format!(
            "{},{},{},{},{},{},{}",
            l.label,
            l.expected_frequency,
            l.frequency,
            l.amplitude,
            l.amplitude * scale,
            l.prominence,
            l.present
        ))?;
    }
    table.finish()?;
    let peaks: BTreeMap<String, PeakEntry> = PEAK_KEYS
        .iter()
        .filter_map(|key| {
            let l = lines.iter().find(|l| l.label == *key)?;
            Some((
                key.to_string(),
                PeakEntry {
                    hz: l.frequency,
                    amplitude: l.amplitude * scale,
                },
            ))
        })
        .collect();
    write_json(&dir.join(format!("{prefix}peaks.json")), &peaks)?;
    let chart = SpectrumChart {
        title: format!("{title}: normalised FFT of the stage-I acceleration"),
        x_label: "frequency [Hz]".into(),
        y_label: "normalised amplitude".into(),
        x: spectrum.frequency.clone(),
        amplitude: spectrum.amplitude.clone(),
        x_max: None,
        markers: lines
            .iter()
            .filter(|l| l.present)
            .map(|l| LineMarker {
                label: l.label.into(),
                x: l.frequency,
                amplitude: l.amplitude * scale,
            })
            .collect(),
    };
    draw_spectrum(&chart, &dir.join(format!("{prefix}spectrum.png")))?;
    Ok(ExperimentResult { peaks, lines })
}
