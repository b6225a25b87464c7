//! `gearsim modal`: the linearised natural frequencies of the train at the mean mesh stiffnesses (MODEL.md §12),
//! DIR/modes.csv, DIR/crossings.csv (Ω_I where an excitation order meets a mode) and DIR/campbell.png.

use crate::case_arg::{CaseArg, CrackArgs, load_case_params};
use crate::cli_error::CliError;
use crate::files::{CsvFile, format_number, prepare_dir};
use crate::units::Scales;
use clap::Args;
use gearsim::plot::campbell::{CampbellDiagram, ExcitationOrder, crossings, draw_campbell};
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::spectrum::{ORDER_F_II, ORDER_F_SP};
use geartrain::dynamics::modal::{ModalAnalysis, modal_analysis};
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct ModalArgs {
    /// Paper case (sets ω_e and the mean stiffnesses).
    #[arg(long, value_enum, ignore_case = true, default_value = "A")]
    pub case: CaseArg,
    /// Parameter file (TOML or JSON).
    #[arg(long)]
    pub params: Option<PathBuf>,
    #[command(flatten)]
    pub crack: CrackArgs,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
}

pub fn run(args: &ModalArgs) -> Result<(), CliError> {
    let dir = prepare_dir(&args.out)?;
    let params = load_case_params(args.params.as_deref(), args.case, &args.crack)?;
    let title = format!("case {}{}", args.case, args.crack.describe());
    let analysis = modal_to_dir(&params, &dir, &title)?;
    for (i, m) in analysis.modes.iter().enumerate() {
        eprintln!(
            "  mode {}: {:10.2} Hz  {:8.4} ω_e",
            i + 1,
            m.hz,
            m.omega_over_omega_e
        );
    }
    Ok(())
}

/// The excitation orders drawn on the Campbell diagram (MODEL.md §5 step 5).
fn orders() -> Vec<ExcitationOrder> {
    [
        ("f_I", 1.0),
        ("2f_I", 2.0),
        ("f_I/2", 0.5),
        ("f_II", ORDER_F_II),
        ("2f_II", 2.0 * ORDER_F_II),
        ("f_sp", ORDER_F_SP),
    ]
    .iter()
    .map(|(label, order)| ExcitationOrder {
        label: label.to_string(),
        order: *order,
    })
    .collect()
}

/// Writes modes.csv, crossings.csv and campbell.png for `params` into `dir`.
pub fn modal_to_dir(
    params: &geartrain::valid::ValidParams,
    dir: &Path,
    title: &str,
) -> Result<ModalAnalysis, CliError> {
    let point = GearPoint::new(params)?;
    let model = point.model();
    let analysis = modal_analysis(&model.tables().derived, model.constants().k_mean);
    let scales = Scales::of(&point, params.gears.i1.teeth);
    let mut csv = CsvFile::create(
        &dir.join("modes.csv"),
        &[
            "mode",
            "omega_rad_s",
            "hz",
            "omega_over_omega_e",
            "deflections",
        ],
    )?;
    for (i, m) in analysis.modes.iter().enumerate() {
        let shape: Vec<String> = m.deflections.iter().map(|d| format!("{d:.4}")).collect();
        csv.record([
            (i + 1).to_string(),
            format_number(m.omega),
            format_number(m.hz),
            format_number(m.omega_over_omega_e),
            shape.join(" "),
        ])?;
    }
    csv.finish()?;
    let diagram = CampbellDiagram {
        title: format!(
            "Campbell diagram, {title} (omega_e = {:.1} rad/s)",
            analysis.omega_e
        ),
        x_label: scales.omega_axis(),
        y_label: scales.frequency_axis(),
        omega_max: 2.5,
        modes: analysis
            .modes
            .iter()
            .enumerate()
            .map(|(i, m)| (format!("mode {}", i + 1), m.omega_over_omega_e))
            .collect(),
        orders: orders(),
        frequency_max: 5.5,
    };
    let mut cross = CsvFile::create(
        &dir.join("crossings.csv"),
        &["mode", "order_label", "order", "omega_I"],
    )?;
    for (m, o, omega) in crossings(&diagram) {
        cross.record([
            (m + 1).to_string(),
            diagram.orders[o].label.clone(),
            format_number(diagram.orders[o].order),
            format_number(omega),
        ])?;
    }
    cross.finish()?;
    draw_campbell(&diagram, &dir.join("campbell.png"))?;
    Ok(analysis)
}
