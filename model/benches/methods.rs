//! The start configuration against each method and the new defaults on the same case-B points, in one
//! run, with ratios:
//! * single Ω points (800 T_I: 400 discarded + 400 sectioned, twin off): thread CPU time, RHS calls, accepted
//!   steps and steps per τ, and the error of the Poincaré samples against Dormand–Prince at rtol 1e-9,
//!   atol 1e-12 with the same table interpolant (the integration error alone);
//! * the Jacobian by forward differences against the analytic one (the Rosenbrock method, a shorter window);
//! * the full case-B sweep Ω = 0.01:2.5:0.01 with the start configuration and with the defaults, both with the
//!   short-first transient as `gearsim bifurcation` runs them: process CPU
//!   time, CPU / threads (the wall time of an idle machine), wall time, RHS calls, the methods the automatic
//!   choice took, and every point whose regime differs.
//!
//! Variants: `start` = the configuration before the speed work (linear tables, Dormand–Prince 5(4) capped at its
//! stability limit, rtol 1e-6, atol 1e-9, full transient); at the defaults' tolerances (rtol 1e-4, atol 1e-6)
//! and cubic tables, full transient: `dopri5`, `rk43` (the classical Runge–Kutta method with its FSAL estimate,
//! capped at its own limit), `dop853` (capped at its own limit), `ros34pw2` (Rosenbrock–W with the analytic
//! Jacobian); `default` = `GearPoint::paper_settings` on the default parameters (the method chosen from the
//! stiffness ratio, the transient tried short first).
//!
//! `cargo bench --bench methods`. Environment: `POINTS` (comma-separated Ω, default 0.01,0.05,0.2,0.62,1.5,2.4),
//! `REFERENCE_SKIP=1` skips the rtol-1e-9 references, `SWEEP_SKIP=1` the sweeps, `SWEEP_STEP` (default 0.01).

use geartrain::analysis::cases::case_params;
use geartrain::analysis::classify::Regime;
use geartrain::analysis::gear_point::{
    GearPoint, RK43_STIFFNESS_RATIO, ROSENBROCK_STIFFNESS_RATIO, STATE, gear_layout,
};
use geartrain::analysis::gear_sweep::{RegimeRow, sweep_gear_train};
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::operating_point::{
    LyapunovMode, Method, PointRun, PointSettings, TransientMode, run_point,
};
use geartrain::dynamics::FourPlanetModel;
use geartrain::params::{GearTrainParams, TableInterpolation};
use geartrain::solver::{Side, System};
use nalgebra::SVector;
use std::f64::consts::PI;
#[path = "../tests/common/valid.rs"]
mod valid_params;
use valid_params::valid;

#[path = "common/cpu_time.rs"]
mod cpu_time;
#[path = "common/paper_sweep.rs"]
mod paper_sweep;
use cpu_time::{process_cpu_seconds, thread_cpu_seconds};
use paper_sweep::{env_or, paper_sweep};

/// The gear model with the default (forward-difference) Jacobian of `System`: what a Rosenbrock method without
/// an analytic Jacobian pays.
struct FiniteDifferenceJacobian<'a>(&'a FourPlanetModel);

impl System<STATE> for FiniteDifferenceJacobian<'_> {
    fn rhs(&self, t: f64, y: &SVector<f64, STATE>, dy: &mut SVector<f64, STATE>) {
        self.0.rhs(t, y, dy)
    }
    fn rhs_on_boundary(
        &self,
        t: f64,
        y: &SVector<f64, STATE>,
        dy: &mut SVector<f64, STATE>,
        side: Side,
    ) {
        self.0.rhs_on_boundary(t, y, dy, side)
    }
    fn next_boundary(&self, t: f64, y: &SVector<f64, STATE>) -> Option<f64> {
        self.0.next_boundary(t, y)
    }
    fn n_events(&self) -> usize {
        self.0.n_events()
    }
    fn events(&self, t: f64, y: &SVector<f64, STATE>, g: &mut [f64]) {
        self.0.events(t, y, g)
    }
}

struct Variant {
    name: &'static str,
    /// `None`: the defaults (`GearPoint::paper_settings`).
    fixed: Option<(TableInterpolation, Method, f64, f64)>,
}

const START: (TableInterpolation, Method, f64, f64) = (
    TableInterpolation::Linear,
    Method::DormandPrince,
    1e-6,
    1e-9,
);

const VARIANTS: [Variant; 6] = [
    Variant {
        name: "start",
        fixed: Some(START),
    },
    Variant {
        name: "dopri5",
        fixed: Some((TableInterpolation::Cubic, Method::DormandPrince, 1e-4, 1e-6)),
    },
    Variant {
        name: "rk43",
        fixed: Some((TableInterpolation::Cubic, Method::Rk43, 1e-4, 1e-6)),
    },
    Variant {
        name: "dop853",
        fixed: Some((TableInterpolation::Cubic, Method::Dop853, 1e-4, 1e-6)),
    },
    Variant {
        name: "ros34pw2",
        fixed: Some((TableInterpolation::Cubic, Method::Rosenbrock, 1e-4, 1e-6)),
    },
    Variant {
        name: "default",
        fixed: None,
    },
];

/// The case-B model with `interpolation`.
fn case_b(interpolation: TableInterpolation) -> GearPoint {
    let mut params = case_params(&GearTrainParams::default(), ReferenceCase::B);
    params.options.table_interpolation = interpolation;
    GearPoint::new(&valid(&params)).expect("case-B model")
}

/// A fixed variant's settings: full transient, twin off.
fn point_settings(omega: f64, method: Method, rtol: f64, atol: f64) -> PointSettings {
    let mut s = GearPoint::paper_settings(omega);
    s.lyapunov = LyapunovMode::Off;
    s.method = method;
    s.solver.rtol = rtol;
    s.solver.atol = atol;
    s.transient = TransientMode::Full;
    s
}

/// Largest |Δu_I| and |Δu̇_I| of the sections both runs share (same section times).
fn section_error(run: &PointRun<STATE>, reference: &PointRun<STATE>) -> (f64, f64) {
    let mut worst = (0.0_f64, 0.0_f64);
    for (i, t) in run.section_times.iter().enumerate() {
        let Some(j) = reference
            .section_times
            .iter()
            .position(|r| (r - t).abs() <= 1e-9 * t.abs().max(1.0))
        else {
            continue;
        };
        let (a, b) = (run.sections[i], reference.sections[j]);
        worst.0 = worst.0.max((a[0] - b[0]).abs());
        worst.1 = worst.1.max((a[1] - b[1]).abs());
    }
    worst
}

fn main() {
    let linear = case_b(TableInterpolation::Linear);
    let cubic = case_b(TableInterpolation::Cubic);
    let model_of = |interpolation: TableInterpolation| match interpolation {
        TableInterpolation::Linear => &linear,
        TableInterpolation::Cubic => &cubic,
    };
    let defaults = model_of(GearTrainParams::default().options.table_interpolation);
    let points: Vec<f64> = std::env::var("POINTS")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![0.01, 0.05, 0.2, 0.62, 1.5, 2.4]);
    let reference_skip = env_or("REFERENCE_SKIP", 0) == 1;
    println!(
        "case B; stability limit of Dormand-Prince {:.4} tau, of rk43 {:.4} tau, of DOP853 {:.4} tau, slowest \
         linear decay {:.4e} /tau; auto takes rk43 where T_I / h_stable > {}, ros34pw2 where > {}",
        cubic.stable_step().unwrap_or(f64::NAN),
        cubic.rk43_stable_step().unwrap_or(f64::NAN),
        cubic.dop853_stable_step().unwrap_or(f64::NAN),
        cubic.slowest_decay().unwrap_or(f64::NAN),
        RK43_STIFFNESS_RATIO,
        ROSENBROCK_STIFFNESS_RATIO
    );
    println!(
        "times are this thread's CPU time (the machine is shared); error = max |u_I - u_I,ref| over the sections, \
         the reference with the variant's table interpolant"
    );
    println!(
        "{:>6} {:>16} {:>9} {:>7} {:>11} {:>10} {:>8} {:>7} {:>6} {:>10} {:>10} {:>8}",
        "Omega",
        "variant",
        "CPU [s]",
        "speedup",
        "RHS calls",
        "accepted",
        "steps/tau",
        "rej %",
        "trans",
        "err u",
        "err du",
        "regime"
    );
    for &omega in &points {
        let start = cubic.static_start(omega).expect("static");
        let reference = |interpolation: TableInterpolation| {
            (!reference_skip).then(|| {
                let s = point_settings(omega, Method::DormandPrince, 1e-9, 1e-12);
                model_of(interpolation)
                    .run(omega, &start, &s)
                    .expect("reference")
            })
        };
        let references = [
            reference(TableInterpolation::Linear),
            reference(TableInterpolation::Cubic),
        ];
        let mut base_cpu = None;
        for v in &VARIANTS {
            let (model, s, interpolation) = match v.fixed {
                Some((interpolation, method, rtol, atol)) => (
                    model_of(interpolation),
                    point_settings(omega, method, rtol, atol),
                    interpolation,
                ),
                None => {
                    let mut s = GearPoint::paper_settings(omega);
                    s.lyapunov = LyapunovMode::Off;
                    let interpolation = GearTrainParams::default().options.table_interpolation;
                    (defaults, s, interpolation)
                }
            };
            let c0 = thread_cpu_seconds();
            let run = model.run(omega, &start, &s).expect("point");
            let cpu = thread_cpu_seconds() - c0;
            let base = *base_cpu.get_or_insert(cpu);
            let tau = (run.transient_periods + s.kept_periods) as f64 * 2.0 * PI / omega;
            let reference =
                &references[matches!(interpolation, TableInterpolation::Cubic) as usize];
            let (eu, ev) = reference
                .as_ref()
                .map_or((f64::NAN, f64::NAN), |r| section_error(&run, r));
            println!(
                "{omega:>6} {:>16} {cpu:>9.3} {:>6.2}x {:>11} {:>10} {:>8.2} {:>6.1}% {:>6} {eu:>10.2e} {ev:>10.2e} {:>8} {}",
                format!("{}:{}", v.name, run.method),
                base / cpu,
                run.stats.n_function,
                run.stats.n_accepted,
                run.stats.n_accepted as f64 / tau,
                100.0 * run.stats.rejection_ratio(),
                run.transient_periods,
                run.regime.to_string(),
                run.divergence
                    .as_ref()
                    .map_or(String::new(), |d| d.reason.clone())
            );
        }
    }

    // Why a Rosenbrock method can be slow: the Jacobian by forward differences (N + 1 RHS calls per step, not
    // counted in the RHS column) against the analytic one, 20 + 20 periods.
    println!("Jacobian by forward differences against the analytic one (ros34pw2, 20 + 20 T):");
    for &omega in points.iter().filter(|&&w| w <= 0.2) {
        let model = cubic.model_at(omega).expect("model");
        let start = cubic.static_start(omega).expect("static");
        let mut s = point_settings(omega, Method::Rosenbrock, 1e-4, 1e-6);
        s.transient_periods = 20;
        s.kept_periods = 20;
        let c0 = thread_cpu_seconds();
        let analytic = run_point(&model, start, &gear_layout(), &s).expect("analytic");
        let c1 = thread_cpu_seconds();
        let fd = run_point(&FiniteDifferenceJacobian(&model), start, &gear_layout(), &s)
            .expect("finite differences");
        let c2 = thread_cpu_seconds();
        println!(
            "{omega:>6}: analytic {:.3} s ({} steps), differences {:.3} s ({} steps): {:.2}x slower",
            c1 - c0,
            analytic.stats.n_accepted,
            c2 - c1,
            fd.stats.n_accepted,
            (c2 - c1) / (c1 - c0)
        );
    }

    if env_or("SWEEP_SKIP", 0) == 1 {
        return;
    }
    let (step, omegas, sweep) = paper_sweep();
    let threads = rayon::current_num_threads() as f64;
    let run_sweep = |name: &str,
                     point: &GearPoint,
                     settings: &(dyn Fn(f64) -> PointSettings + Sync)| {
        let c0 = process_cpu_seconds();
        let t0 = std::time::Instant::now();
        let rows = sweep_gear_train(point, &omegas, &sweep, settings, |_| {});
        let cpu = process_cpu_seconds() - c0;
        let wall = t0.elapsed().as_secs_f64();
        let rhs: u64 = rows.iter().map(|r| r.rhs_calls).sum();
        let count = |m: Method| rows.iter().filter(|r| r.method == m).count();
        let short = rows.iter().filter(|r| r.transient_periods < 400).count();
        let diverged = rows.iter().filter(|r| r.regime == Regime::Diverged).count();
        println!(
            "sweep {name:>8}: {} points, CPU {cpu:.1} s, CPU / {threads} threads {:.1} s, wall {wall:.1} s, \
             {:.3e} RHS calls; {} dopri5, {} rk43, {} ros34pw2; {short} with a short transient, {diverged} diverged",
            rows.len(),
            cpu / threads,
            rhs as f64,
            count(Method::DormandPrince),
            count(Method::Rk43),
            count(Method::Rosenbrock),
        );
        (rows, cpu, wall, rhs)
    };
    println!("case-B sweep 0.01:2.5:{step} (twin when unlocked, as reproduce runs it):");
    let (start, cpu_start, wall_start, rhs_start) = run_sweep("start", &linear, &|w| {
        let (_, method, rtol, atol) = START;
        let mut s = GearPoint::paper_settings(w);
        s.method = method;
        s.solver.rtol = rtol;
        s.solver.atol = atol;
        s.transient = TransientMode::Auto;
        s
    });
    // both with the short-first transient, as `gearsim bifurcation` runs them
    let (new, cpu_new, wall_new, rhs_new) = run_sweep("default", defaults, &|w| {
        let mut s = GearPoint::paper_settings(w);
        s.transient = TransientMode::Auto;
        s
    });
    println!(
        "sweep start / default: CPU {:.2}x, wall {:.2}x, RHS calls {:.2}x",
        cpu_start / cpu_new,
        wall_start / wall_new,
        rhs_start as f64 / rhs_new as f64
    );
    let differ: Vec<(&RegimeRow, &RegimeRow)> = start
        .iter()
        .zip(&new)
        .filter(|(a, b)| a.regime != b.regime)
        .collect();
    println!("{} of {} points change regime:", differ.len(), start.len());
    for (a, b) in differ {
        println!(
            "  Omega {:.2}: {} -> {} (lyapunov {:?} -> {:?}, locked ratio {:?} -> {:?}; new: {}, {} transient periods)",
            a.omega,
            a.regime,
            b.regime,
            a.lyapunov,
            b.lyapunov,
            a.locked_ratio,
            b.locked_ratio,
            b.method,
            b.transient_periods
        );
    }
}
