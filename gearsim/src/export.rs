//! `gearsim export`: the parameters, the model constants and the mesh tables as one JSON file, so that an
//! independent implementation (benches/scipy_peer.py) integrates the identical dimensionless equations, with the
//! linear lookup of the tables that the peer implements. With `--omega` the Rust run of that point is included
//! (wall time and Poincaré samples, Dormand–Prince at the peer's tolerances) for the comparison.

use crate::case_arg::{CaseArg, CrackArgs, check_omega, load_case_params};
use crate::cli_error::CliError;
use crate::files::{prepare_dir, write_json};
use clap::Args;
use geartrain::analysis::gear_point::GearPoint;
use geartrain::analysis::operating_point::{LyapunovMode, Method};
use geartrain::params::TableInterpolation;
use geartrain::tables::MeshTable;
use geartrain::valid::ValidParams;
use serde_json::{Value, json};
use std::path::PathBuf;
use std::time::Instant;

/// The tolerances of benches/scipy_peer.py (MODEL.md §11), for both runs.
const PEER_RTOL: f64 = 1e-6;
const PEER_ATOL: f64 = 1e-9;

#[derive(Args, Debug)]
pub struct ExportArgs {
    /// Paper case.
    #[arg(long, value_enum, ignore_case = true, default_value = "B")]
    pub case: CaseArg,
    /// Parameter file (TOML or JSON); the case is applied on top of it.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Also run this Omega_I in Rust and include its wall time and Poincaré samples.
    #[arg(long, allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// Mesh periods discarded and kept by that run.
    #[arg(long, default_value_t = 400)]
    pub periods: u64,
    /// Output JSON file.
    #[arg(long)]
    pub out: PathBuf,
}

fn table_json(t: &MeshTable) -> Value {
    let rows = t.rows();
    let col =
        |f: fn(&geartrain::tables::MeshSample) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    json!({
        "id": t.id.short_name(),
        "cycles": t.cycles,
        "points_per_cycle": t.points_per_cycle,
        "k_avg": t.k_avg,
        "k_amp": t.k_amp,
        "k_phase": t.k_phase,
        "pitch_phase": t.pitch_phase,
        "exit_phase": t.exit_phase,
        "k_sum": col(|s| s.k_sum),
        "mu": col(|s| s.mu),
        "lambda": col(|s| s.lambda),
        "arm_driver": col(|s| s.arm_driver),
        "arm_driven": col(|s| s.arm_driven),
    })
}

pub fn run(args: &ExportArgs) -> Result<(), CliError> {
    let omega = args.omega.map(|w| check_omega("--omega", w)).transpose()?;
    if let Some(parent) = args.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        prepare_dir(parent)?;
    }
    // the peer implements the linear lookup and integrates at the tolerances it was written for
    let mut chosen =
        load_case_params(args.params.as_deref(), args.case, &CrackArgs::default())?.into_params();
    chosen.options.table_interpolation = TableInterpolation::Linear;
    let params = ValidParams::new(chosen)?;
    let point = GearPoint::new(&params)?;
    let model = point.model();
    let tables = model.tables();
    let d = &tables.derived;
    let mut doc = json!({
        "format": "geartrain-export-1",
        "case": args.case.to_string(),
        "params": params.params(),
        "constants": model.constants(),
        "inputs": model.inputs(),
        "full_table": params.options.stiffness_repr == geartrain::params::StiffnessRepresentation::FullTable,
        "derived": {
            "inertia": { "i1": d.inertia.i1, "i2_ii1": d.inertia.i2_ii1, "ii2_sun": d.inertia.ii2_sun },
            "base_radius": {
                "i1": d.base_radius.i1, "i2": d.base_radius.i2, "ii1": d.base_radius.ii1,
                "ii2": d.base_radius.ii2, "sun": d.base_radius.sun, "planet": d.base_radius.planet
            },
        },
        "meshes": tables.meshes.iter().map(table_json).collect::<Vec<_>>(),
        "stage_i_healthy": tables.stage_i_healthy.as_ref().map(table_json),
        "solver": { "rtol": PEER_RTOL, "atol": PEER_ATOL },
    });
    if let Some(omega) = omega {
        let mut settings = GearPoint::paper_settings(omega);
        settings.transient_periods = args.periods;
        settings.kept_periods = args.periods;
        settings.lyapunov = LyapunovMode::Off;
        settings.solver.rtol = PEER_RTOL;
        settings.solver.atol = PEER_ATOL;
        // the peer's method, solve_ivp(RK45), at every Ω
        settings.method = Method::DormandPrince;
        let start = point.static_start(omega)?;
        let started = Instant::now();
        let run = point.run(omega, &start, &settings)?;
        let seconds = started.elapsed().as_secs_f64();
        doc["reference_run"] = json!({
            "omega": omega,
            "periods": args.periods,
            "start_state": start.as_slice(),
            "wall_seconds": seconds,
            "rhs_calls": run.stats.n_function,
            "accepted_steps": run.stats.n_accepted,
            "rejected_steps": run.stats.n_rejected,
            "regime": run.regime.to_string(),
            "section_times": run.section_times,
            "u_I": run.sections.iter().map(|p| p[0]).collect::<Vec<f64>>(),
            "du_I": run.sections.iter().map(|p| p[1]).collect::<Vec<f64>>(),
        });
        eprintln!(
            "gearsim export: Rust run of Omega_I = {omega}: {seconds:.3} s, {} RHS calls",
            run.stats.n_function
        );
    }
    write_json(&args.out, &doc)
}
