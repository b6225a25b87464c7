//! The FMU's reference: the same case through `dynamics::Simulator` directly, without the FMI layer and without
//! the co-simulation facade, with the inputs held over given intervals exactly as a co-simulation master holds them.
//! `tests/python/test_fmpy.py` compares the FMU's results with this output.
//!
//! ```text
//! cargo run --release --example fmu_reference -- --inputs held.csv --stop 0.02 [--damping-ratio 0.06] [--t-out 265]
//! ```
//! `held.csv`: a header line, then `t_start,Omega,T_in` per interval (held from t_start to the next t_start, the
//! last one to --stop). Prints `time,x_I,F_I,x_II,F_sp1,x_rp1,tau` at t = 0 and at the end of every interval.

use geartrain::dynamics::{Inputs, Simulator, default_solver_params};
use geartrain::params::GearTrainParams;
use geartrain::valid::ValidParams;
use std::process::ExitCode;

fn value(args: &[String], flag: &str) -> Option<String> {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1))
        .cloned()
}

fn run(args: &[String]) -> Result<(), String> {
    let inputs_path = value(args, "--inputs").ok_or("missing --inputs FILE")?;
    let number = |flag: &str, default: f64| -> Result<f64, String> {
        value(args, flag).map_or(Ok(default), |v| {
            v.parse().map_err(|_| format!("{flag} {v}: not a number"))
        })
    };
    let stop = number("--stop", f64::NAN)?;
    if !stop.is_finite() {
        return Err("missing --stop SECONDS".into());
    }
    let mut params = GearTrainParams::default();
    params.operating.damping_ratio = number("--damping-ratio", params.operating.damping_ratio)?;
    let t_out = number("--t-out", 265.0)?;
    let text = std::fs::read_to_string(&inputs_path).map_err(|e| format!("{inputs_path}: {e}"))?;
    let mut rows = Vec::new();
    for (n, line) in text.lines().enumerate().skip(1) {
        let f: Vec<f64> = line
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|e| format!("{inputs_path}:{}: {e}", n + 1))?;
        if f.len() != 3 {
            return Err(format!(
                "{inputs_path}:{}: expected t_start,Omega,T_in",
                n + 1
            ));
        }
        rows.push((f[0], f[1], f[2]));
    }
    let first = *rows.first().ok_or("no input rows")?;
    let params = ValidParams::new(params).map_err(|e| e.to_string())?;
    let mut sim = Simulator::<21>::new(&params, first.1, default_solver_params())
        .map_err(|e| e.to_string())?;
    let inputs = |omega, t_in| Inputs {
        omega,
        input_torque: t_in,
        output_torque: t_out,
    };
    // Start from the static solution at the first inputs, as the FMU does at initialisation.
    sim.set_inputs(inputs(first.1, first.2))
        .map_err(|e| e.to_string())?;
    let start = sim.static_solution().map_err(|e| e.to_string())?;
    sim.reset(0.0, start.state).map_err(|e| e.to_string())?;
    let omega_e = sim.model().constants().omega_e;
    println!("time,x_I,F_I,x_II,F_sp1,x_rp1,tau");
    let print = |t: f64, sim: &Simulator<21>| {
        let o = sim.outputs();
        let m = &o.meshes;
        println!(
            "{t:?},{:?},{:?},{:?},{:?},{:?},{:?}",
            m[0].x, m[0].force, m[1].x, m[2].force, m[6].x, o.tau
        );
    };
    print(0.0, &sim);
    for (k, &(_, omega, t_in)) in rows.iter().enumerate() {
        let t_end = rows.get(k + 1).map_or(stop, |r| r.0);
        sim.set_inputs(inputs(omega, t_in))
            .map_err(|e| e.to_string())?;
        sim.advance_to(omega_e * t_end).map_err(|e| e.to_string())?;
        print(t_end, &sim);
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu_reference: {e}");
            ExitCode::FAILURE
        }
    }
}
