//! `gearsim diagnose`: which sensor sees a crack on the pinion I1 first, and at what length (MODEL.md §15.4). The
//! study is the library's (`geartrain::analysis::crack_detection`); this file maps the flags onto its settings and
//! writes indicators.csv, detection.csv, detection.md and one trend PNG per speed, load and sensor.

use crate::case_arg::load_params;
use crate::cli_error::{CliError, invalid};
use crate::files::{CsvFile, format_number, prepare_dir, write_text};
use clap::Args;
use gearsim::plot::trend::{TrendFigure, TrendPanel, draw_trends};
use geartrain::analysis::crack_detection::{
    Condition, ConditionStudy, CrackStudyError, SENSORS, SensorStudy, StudySettings, crack_study,
};
use geartrain::analysis::diagnostics::INDICATOR_NAMES;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct DiagnoseArgs {
    /// Motor (input shaft) frequencies [Hz], comma-separated; f_I = motor · z_I1.
    #[arg(
        long,
        value_delimiter = ',',
        default_values_t = StudySettings::default().motor_hz,
        allow_negative_numbers = true
    )]
    pub motor_hz: Vec<f64>,
    /// Load factors on the parameter set's input and output torques, comma-separated (1: the paper's 6.5 N m on I1
    /// and 265 N m on the carrier).
    #[arg(
        long,
        value_delimiter = ',',
        default_values_t = StudySettings::default().loads,
        allow_negative_numbers = true
    )]
    pub load: Vec<f64>,
    /// Cracked points of the sweep: q = q_max · i / steps, i = 1 ..= steps, after the healthy point q = 0.
    #[arg(long, default_value_t = StudySettings::default().crack_steps)]
    pub crack_steps: usize,
    /// Healthy runs of each band (at least 20).
    #[arg(long, default_value_t = StudySettings::default().healthy_runs)]
    pub healthy_runs: usize,
    /// Relative standard deviation of the torques from one healthy run to the next (Gaussian).
    #[arg(long, default_value_t = StudySettings::default().load_scatter, allow_negative_numbers = true)]
    pub load_scatter: f64,
    /// Standard deviation of the transmission-error phase from one healthy run to the next [rad] (one offset for
    /// every mesh, added to options.te_phase, which must be pair_entry or radians).
    #[arg(long, default_value_t = StudySettings::default().te_phase_scatter, allow_negative_numbers = true)]
    pub te_phase_scatter: f64,
    /// Measurement noise: white Gaussian noise of this fraction of the sensor's healthy standard deviation.
    #[arg(long, default_value_t = StudySettings::default().noise, allow_negative_numbers = true)]
    pub noise: f64,
    /// Half-width of the healthy band [standard deviations].
    #[arg(long, default_value_t = StudySettings::default().band_sigmas, allow_negative_numbers = true)]
    pub band_sigmas: f64,
    /// Whole I1 revolutions averaged (at least 2).
    #[arg(long, default_value_t = StudySettings::default().revolutions)]
    pub revolutions: usize,
    /// Stage-I mesh periods discarded as transient before the recording (rounded up to whole I1 revolutions).
    #[arg(long, default_value_t = StudySettings::default().transient_periods)]
    pub transient_periods: u64,
    /// Samples per stage-I mesh period (a revolution of I1 has z_I1 times as many).
    #[arg(long, default_value_t = StudySettings::default().samples_per_mesh)]
    pub samples_per_mesh: usize,
    /// Seed of the load variations and of the measurement noise.
    #[arg(long, default_value_t = StudySettings::default().seed)]
    pub seed: u64,
    /// Parameter file (TOML or JSON); the flash-temperature stiffness is switched on as in the paper's experiment.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
}

impl DiagnoseArgs {
    fn settings(&self) -> StudySettings {
        StudySettings {
            motor_hz: self.motor_hz.clone(),
            loads: self.load.clone(),
            crack_steps: self.crack_steps,
            healthy_runs: self.healthy_runs,
            load_scatter: self.load_scatter,
            te_phase_scatter: self.te_phase_scatter,
            noise: self.noise,
            band_sigmas: self.band_sigmas,
            revolutions: self.revolutions,
            transient_periods: self.transient_periods,
            samples_per_mesh: self.samples_per_mesh,
            seed: self.seed,
        }
    }
}

/// The study's error as the command line's: a setting is named by its flag.
fn cli_error(e: CrackStudyError) -> CliError {
    match e {
        CrackStudyError::Setting {
            name,
            value,
            allowed,
        } => {
            let flag = match name {
                "loads" => "--load".to_string(),
                other => format!("--{}", other.replace('_', "-")),
            };
            invalid(&flag, value, &allowed)
        }
        CrackStudyError::Params(e) => e.into(),
        CrackStudyError::Point(e) => e.into(),
        other => CliError::Model(other.to_string()),
    }
}

pub fn run(args: &DiagnoseArgs) -> Result<(), CliError> {
    let settings = args.settings();
    settings.check().map_err(cli_error)?;
    let base = load_params(args.params.as_deref())?;
    let dir = prepare_dir(&args.out)?;
    let conditions = args.motor_hz.len() * args.load.len();
    eprintln!(
        "gearsim diagnose: {} runs ({} speeds x {} loads x ({} healthy + {} sweep points)), {} I1 revolutions each",
        conditions * (args.healthy_runs + args.crack_steps + 1),
        args.motor_hz.len(),
        args.load.len(),
        args.healthy_runs,
        args.crack_steps + 1,
        args.revolutions
    );
    let study = crack_study(&base, &settings, |done, total, spec, condition| {
        eprintln!(
            "  [{done}/{total}] motor {} Hz, load {:.4}, crack {:.4} mm",
            condition.motor_hz, spec.load_factor, spec.crack_mm
        );
    })
    .map_err(cli_error)?;
    for c in &study.conditions {
        for sensor in &c.sensors {
            draw_trend(&dir, c.condition, sensor, args.band_sigmas)?;
        }
    }
    write_indicators(&dir.join("indicators.csv"), &study.conditions)?;
    write_detection_csv(&dir.join("detection.csv"), &study.conditions)?;
    let table = detection_markdown(&study.conditions, args, study.deepest_crack_mm);
    write_text(&dir.join("detection.md"), &table)?;
    eprint!("{table}");
    eprintln!("gearsim diagnose: files in {}", dir.display());
    Ok(())
}

/// indicators.csv: every run, sensor and indicator.
fn write_indicators(path: &Path, studies: &[ConditionStudy]) -> Result<(), CliError> {
    let mut header = vec![
        "motor_hz",
        "load",
        "sensor",
        "run",
        "sweep_point",
        "load_factor",
        "te_phase_offset",
        "crack_mm",
    ];
    header.extend(INDICATOR_NAMES);
    let mut csv = CsvFile::create(path, &header)?;
    for c in studies {
        for sensor in &c.sensors {
            for (spec, indicators) in sensor.healthy.iter().chain(&sensor.sweep) {
                let (run, point) = match spec.sweep_point {
                    None => ("healthy".to_string(), String::new()),
                    Some(i) => ("sweep".to_string(), i.to_string()),
                };
                let cells = [
                    format_number(c.condition.motor_hz),
                    format_number(c.condition.load),
                    sensor.sensor.name().to_string(),
                    run,
                    point,
                    format_number(spec.load_factor),
                    format_number(spec.te_phase_offset),
                    format_number(spec.crack_mm),
                ]
                .into_iter()
                .chain(indicators.values().map(format_number));
                csv.record(cells)?;
            }
        }
    }
    csv.finish()?;
    Ok(())
}

/// An optional length as a CSV cell (empty: none).
fn optional_cell(q: Option<f64>) -> String {
    q.map(format_number).unwrap_or_default()
}

/// detection.csv: per speed, load, sensor and indicator the band and both detection lengths.
fn write_detection_csv(path: &Path, studies: &[ConditionStudy]) -> Result<(), CliError> {
    let mut csv = CsvFile::create(
        path,
        &[
            "motor_hz",
            "load",
            "sensor",
            "indicator",
            "healthy_mean",
            "healthy_std",
            "band_lower",
            "band_upper",
            "healthy_runs",
            "detection_mm",
            "sustained_detection_mm",
            "value_at_deepest",
        ],
    )?;
    for c in studies {
        for sensor in &c.sensors {
            for (i, indicator) in INDICATOR_NAMES.into_iter().enumerate() {
                let band = &sensor.bands[i];
                let deepest = sensor.sweep.last().map_or(f64::NAN, |(_, v)| v.values()[i]);
                let numbers = [
                    band.mean,
                    band.std_dev,
                    band.lower,
                    band.upper,
                    band.runs as f64,
                ]
                .map(format_number);
                csv.record(
                    [
                        format_number(c.condition.motor_hz),
                        format_number(c.condition.load),
                        sensor.sensor.name().to_string(),
                        indicator.to_string(),
                    ]
                    .into_iter()
                    .chain(numbers)
                    .chain([
                        optional_cell(sensor.detection[i].first_mm),
                        optional_cell(sensor.detection[i].sustained_mm),
                        format_number(deepest),
                    ]),
                )?;
            }
        }
    }
    csv.finish()?;
    Ok(())
}

/// detection.md: per speed and load, the detection lengths of every indicator on every sensor.
fn detection_markdown(studies: &[ConditionStudy], args: &DiagnoseArgs, q_max: f64) -> String {
    let mut text = format!(
        "Detection length [mm] of a crack on one I1 tooth (nu = 70 deg, swept to q_max = {q_max:.4} mm): the first \
         crack length of the sweep whose indicator leaves the healthy band mean +- {} sigma over {} healthy runs \
         (torques varied by {} % rms, transmission-error phase by {} rad rms, white measurement noise {} % of each sensor's healthy standard deviation, {} I1 \
         revolutions averaged), then the length from which every longer crack of the sweep stays outside \
         ('first / sustained'); '-' = not detected up to the deepest crack. A first detection at 0 mm is a false \
         alarm of the healthy sweep point.\n",
        args.band_sigmas,
        args.healthy_runs,
        100.0 * args.load_scatter,
        args.te_phase_scatter,
        100.0 * args.noise,
        args.revolutions
    );
    let cell = |q: Option<f64>| q.map_or("-".to_string(), |q| format!("{q:.3}"));
    for c in studies {
        text.push_str(&format!(
            "\nmotor {} Hz, load factor {}\n\n| indicator |",
            c.condition.motor_hz, c.condition.load
        ));
        for sensor in SENSORS {
            text.push_str(&format!(" {} |", sensor.name()));
        }
        text.push_str("\n|---|");
        text.push_str(&"---|".repeat(c.sensors.len()));
        text.push('\n');
        for (i, indicator) in INDICATOR_NAMES.into_iter().enumerate() {
            text.push_str(&format!("| {indicator} |"));
            for sensor in &c.sensors {
                let d = sensor.detection[i];
                text.push_str(&format!(
                    " {} / {} |",
                    cell(d.first_mm),
                    cell(d.sustained_mm)
                ));
            }
            text.push('\n');
        }
    }
    text
}

/// trend_<motor>Hz_load<L>_<sensor>.png of one condition and sensor.
fn draw_trend(
    dir: &Path,
    condition: Condition,
    study: &SensorStudy,
    band_sigmas: f64,
) -> Result<(), CliError> {
    let crack_mm: Vec<f64> = study.sweep.iter().map(|(s, _)| s.crack_mm).collect();
    let panels = INDICATOR_NAMES
        .iter()
        .enumerate()
        .map(|(i, name)| TrendPanel {
            indicator: name.to_string(),
            crack_mm: crack_mm.clone(),
            values: study.sweep.iter().map(|(_, c)| c.values()[i]).collect(),
            healthy: study.healthy.iter().map(|(_, c)| c.values()[i]).collect(),
            band: (study.bands[i].lower, study.bands[i].upper),
            detection_mm: study.detection[i].first_mm,
        })
        .collect();
    let sensor = study.sensor.name();
    let figure = TrendFigure {
        title: format!(
            "{sensor}: condition indicators against crack length (motor {} Hz, load {}; band mean +- {band_sigmas} sigma of the healthy runs)",
            condition.motor_hz, condition.load
        ),
        x_label: "crack length q [mm]".into(),
        panels,
    };
    let name = format!(
        "trend_{}Hz_load{}_{sensor}.png",
        condition.motor_hz, condition.load
    );
    draw_trends(&figure, &dir.join(name))?;
    Ok(())
}
