//! Linear against cubic interpolation of the mesh tables (`options.table_interpolation`), side by side in one
//! run on case B:
//! * the interpolants against the tabulated function between the rows: both tables at 400 rows per cycle
//!   evaluated at the mid-nodes, against the rows of the same columns tabulated at 800 per cycle (whose odd
//!   rows are those mid-nodes), the largest error per mesh relative to the column's largest value;
//! * single Ω points (800 T_I: 400 discarded + 400 sectioned, rtol 1e-6, atol 1e-9, twin off): RHS calls,
//!   accepted steps, median thread CPU time, and the error of the Poincaré samples against the same interpolant
//!   at rtol 1e-9 (max |Δu_I|), plus how far the two interpolants' rtol-1e-9 samples lie apart;
//! * DOP853 at rtol 1e-6 and 1.5e-7 with each interpolant, its error against Dormand–Prince at rtol 1e-9 with
//!   the same interpolant;
//! * what limits the steps at the same points: RHS calls, rejected steps, located events and step boundaries
//!   with each interpolant, with no friction (all table columns zero in case B: no interpolant can save more
//!   than this) and with the full tabulated stiffness (`stiffness_repr = full_table`, where the stiffness
//!   itself goes through the table) with each interpolant;
//! * the tolerance table: each interpolant at the (rtol, atol) pairs of [`TOLERANCES`] on the points
//!   `TOLERANCE_POINTS` (default 0.05,0.3,0.62,1.5,2.4): RHS calls against the former default (linear, rtol
//!   1e-6, atol 1e-9) and the error of the Poincaré samples against the same interpolant at rtol 1e-9, atol 1e-12
//!   (none at the chaotic points `CHAOTIC_POINTS`, default 1.5, whose samples part at any tolerance);
//! * the full case-B sweep Ω = 0.01:2.5:`SWEEP_STEP` as the paper runs it (twin when unlocked): the former
//!   default (linear, rtol 1e-6, atol 1e-9) and each interpolant at `SWEEP_RTOL`, `SWEEP_ATOL` (default 1e-4,
//!   1e-6, with the cubic today's default; `SWEEP_INTERP=cubic` runs only the cubic there): process CPU time,
//!   RHS calls and every point whose regime differs from the former default, with the largest Lyapunov exponent
//!   of either run (`SWEEP_SKIP=1` skips it).
//!
//! Every run is Dormand–Prince 5(4), so that only the interpolant differs (`--bench methods` compares the methods).
//!
//! `cargo bench -p geartrain --bench interpolation`. Environment: `POINTS` (comma-separated Ω, default
//! 0.05,0.62,1.5,2.4), `POINT_REPEATS` (default 3), `REFERENCE_SKIP=1` skips the rtol-1e-9 references;
//! `ONLY=tolerances` or `ONLY=sweep` runs that part alone.

use geartrain::analysis::cases::case_params;
use geartrain::analysis::gear_point::{GearPoint, STATE};
use geartrain::analysis::gear_sweep::sweep_gear_train;
use geartrain::analysis::intervals::ReferenceCase;
use geartrain::analysis::operating_point::{LyapunovMode, Method, PointRun, PointSettings};
use geartrain::params::{
    FrictionModel, GearTrainParams, StiffnessRepresentation, TableInterpolation,
};
#[path = "../tests/common/valid.rs"]
mod valid_params;
use valid_params::valid;

#[path = "common/cpu_time.rs"]
mod cpu_time;
#[path = "common/paper_sweep.rs"]
mod paper_sweep;
use cpu_time::{process_cpu_seconds, thread_cpu_seconds};
use paper_sweep::{env_or, paper_sweep};

/// The tolerances of the work-precision comparison (at atol 1e-9; the first is the former default's).
const RTOLS: [f64; 4] = [1e-6, 3e-6, 1e-5, 3e-5];

/// The (rtol, atol) pairs of the tolerance table (the first is the former default's, the last today's).
const TOLERANCES: [(f64, f64); 5] = [
    (1e-6, 1e-9),
    (1e-5, 1e-8),
    (3e-5, 3e-8),
    (1e-4, 1e-7),
    (1e-4, 1e-6),
];

/// The reference of the tolerance table.
const REFERENCE_TOLERANCE: (f64, f64) = (1e-9, 1e-12);

const INTERPOLANTS: [TableInterpolation; 2] =
    [TableInterpolation::Linear, TableInterpolation::Cubic];

fn params(interpolation: TableInterpolation, points_per_cycle: usize) -> GearTrainParams {
    let mut p = case_params(&GearTrainParams::default(), ReferenceCase::B);
    p.options.table_interpolation = interpolation;
    p.options.points_per_cycle = points_per_cycle;
    p
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The paper's point at `rtol`, atol 1e-9 (the former default's), Dormand–Prince (the interpolants compared under
/// one method), twin off.
fn settings(omega: f64, rtol: f64) -> PointSettings {
    let mut s = GearPoint::paper_settings(omega);
    s.method = Method::DormandPrince;
    s.lyapunov = LyapunovMode::Off;
    s.solver.rtol = rtol;
    s.solver.atol = 1e-9;
    s
}

fn settings_with(omega: f64, (rtol, atol): (f64, f64)) -> PointSettings {
    let mut s = settings(omega, rtol);
    s.solver.atol = atol;
    s
}

fn omega_list(name: &str, default: &[f64]) -> Vec<f64> {
    std::env::var(name)
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| default.to_vec())
}

/// Each interpolant at every pair of [`TOLERANCES`] on every point: RHS calls, accepted steps, thread CPU,
/// RHS calls against the former default (the linear table at the first pair) and the section error against the
/// same interpolant at [`REFERENCE_TOLERANCE`].
fn tolerance_table(models: &[GearPoint; 2]) {
    let points = omega_list("TOLERANCE_POINTS", &[0.05, 0.3, 0.62, 1.5, 2.4]);
    let chaotic = omega_list("CHAOTIC_POINTS", &[1.5]);
    println!(
        "tolerance table, case B, 800 T_I; RHS ratio against linear at rtol 1e-6, atol 1e-9; err = max |u_I - \
         u_I,ref| over the sections, ref = the same interpolant at rtol {:.0e}, atol {:.0e} (not at chaotic points)",
        REFERENCE_TOLERANCE.0, REFERENCE_TOLERANCE.1
    );
    println!(
        "{:>6} {:>7} {:>7} {:>7} {:>10} {:>9} {:>9} {:>10} {:>10}",
        "Omega", "interp", "rtol", "atol", "RHS calls", "accepted", "CPU [s]", "RHS ratio", "err u"
    );
    for &omega in &points {
        let mut base = None;
        for (interp, point) in INTERPOLANTS.iter().zip(models) {
            let start = point.static_start(omega).expect("static");
            let run = |tol| {
                let c0 = thread_cpu_seconds();
                let r = point
                    .run(omega, &start, &settings_with(omega, tol))
                    .expect("point");
                (r, thread_cpu_seconds() - c0)
            };
            let is_chaotic = chaotic.iter().any(|c| (c - omega).abs() < 1e-9);
            let reference = (!is_chaotic).then(|| run(REFERENCE_TOLERANCE));
            if let Some((r, cpu)) = &reference {
                assert!(
                    r.divergence.is_none(),
                    "{omega} {interp:?} reference: {:?}",
                    r.divergence
                );
                println!(
                    "{omega:>6} {:>7} {:>7.0e} {:>7.0e} {:>10} {:>9} {cpu:>9.3}",
                    format!("{interp:?}"),
                    REFERENCE_TOLERANCE.0,
                    REFERENCE_TOLERANCE.1,
                    r.stats.n_function,
                    r.stats.n_accepted
                );
            }
            for tol in TOLERANCES {
                let (r, cpu) = run(tol);
                let rhs = r.stats.n_function;
                let b = *base.get_or_insert(rhs);
                let err = reference.as_ref().map(|(reference, _)| {
                    assert_eq!(
                        r.sections.len(),
                        reference.sections.len(),
                        "{omega} {interp:?} {tol:?}"
                    );
                    section_error(&r, reference)
                });
                println!(
                    "{omega:>6} {:>7} {:>7.0e} {:>7.0e} {rhs:>10} {:>9} {cpu:>9.3} {:>10.3} {:>10}",
                    format!("{interp:?}"),
                    tol.0,
                    tol.1,
                    r.stats.n_accepted,
                    rhs as f64 / b as f64,
                    err.map_or("-".into(), |e| format!("{e:.2e}"))
                );
            }
        }
    }
}

/// Largest |Δu_I| of the sections both runs share (same section times).
fn section_error(run: &PointRun<STATE>, reference: &PointRun<STATE>) -> f64 {
    let mut worst = 0.0_f64;
    for (i, t) in run.section_times.iter().enumerate() {
        if let Some(j) = reference
            .section_times
            .iter()
            .position(|r| (r - t).abs() <= 1e-9 * t.abs().max(1.0))
        {
            worst = worst.max((run.sections[i][0] - reference.sections[j][0]).abs());
        }
    }
    worst
}

fn main() {
    let points: Vec<f64> = std::env::var("POINTS")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![0.05, 0.62, 1.5, 2.4]);
    let repeats: usize = env_or("POINT_REPEATS", 3);
    let reference_skip = env_or("REFERENCE_SKIP", 0) == 1;
    let gear = |i, ppc| GearPoint::new(&valid(&params(i, ppc))).expect("case-B model");
    let models = INTERPOLANTS.map(|i| gear(i, 400));
    let only = std::env::var("ONLY").unwrap_or_default();
    if only == "tolerances" {
        tolerance_table(&models);
        return;
    }
    if only == "sweep" {
        sweep(&models);
        return;
    }

    println!("case B: interpolant at the mid-nodes against the rows tabulated at 800 per cycle");
    println!(
        "  largest |error| / largest |column| per mesh and column (stiffness part, friction products), \
         all mid-nodes; those >= 3 rows from a jump"
    );
    let fine = gear(TableInterpolation::Linear, 800);
    for (interp, point) in INTERPOLANTS.iter().zip(&models) {
        for mesh in 0..4 {
            let cycles = point.model().tables().meshes[mesh].rows().len() / 400;
            let mut err = [0.0_f64; 4];
            let mut worst_phase = [0.0_f64; 4];
            let mut scale = [0.0_f64; 4];
            let mut away = [0.0_f64; 4];
            let table = &point.model().tables().meshes[mesh];
            let jumps = [
                0.0,
                1.0,
                table.exit_phase.rem_euclid(1.0),
                table.pitch_phase.rem_euclid(1.0),
            ];
            for i in 0..cycles * 400 {
                let phase = (i as f64 + 0.5) / 400.0;
                let rows_to_jump = jumps
                    .iter()
                    .map(|j| (phase.rem_euclid(1.0) - j).abs() * 400.0)
                    .fold(f64::INFINITY, f64::min);
                let got = point.model().table_columns(mesh, phase);
                let exact = fine.model().table_columns(mesh, phase);
                for k in 0..4 {
                    if rows_to_jump >= 3.0 {
                        away[k] = away[k].max((got[k] - exact[k]).abs());
                    }
                    if (got[k] - exact[k]).abs() > err[k] {
                        err[k] = (got[k] - exact[k]).abs();
                        worst_phase[k] = phase;
                    }
                    scale[k] = scale[k].max(exact[k].abs());
                }
            }
            let relative = |e: &[f64; 4]| -> Vec<String> {
                (0..4)
                    .map(|k| {
                        if scale[k] > 0.0 {
                            format!("{:.2e}", e[k] / scale[k])
                        } else {
                            "-".into()
                        }
                    })
                    .collect()
            };
            let (rel, rel_away) = (relative(&err), relative(&away));
            println!(
                "  {interp:?} mesh {mesh}: {}; >= 3 rows from a jump {} (largest at phase {:.5}, pitch {:.5}, \
                 exit {:.5})",
                rel.join(" "),
                rel_away.join(" "),
                worst_phase[1].rem_euclid(1.0),
                point.model().tables().meshes[mesh]
                    .pitch_phase
                    .rem_euclid(1.0),
                point.model().tables().meshes[mesh]
                    .exit_phase
                    .rem_euclid(1.0),
            );
        }
    }

    // What else changes with the rows per cycle: the first-harmonic fit the stiffness uses in case B.
    let finest = gear(TableInterpolation::Linear, 1600);
    for (rows, point) in [(400, &models[0]), (800, &fine), (1600, &finest)] {
        let fit: Vec<String> = point
            .model()
            .tables()
            .meshes
            .iter()
            .map(|t| format!("{:.6e}/{:.6e}", t.k_avg, t.k_amp))
            .collect();
        println!(
            "  first-harmonic k_avg/k_amp [N/m] per mesh at {rows:>4} rows per cycle: {}",
            fit.join(" ")
        );
    }

    println!(
        "case B single points, 800 T_I (CPU: median thread CPU of {repeats}); err = max |u_I - u_I,ref| over the \
         sections, ref = the same interpolant at rtol 1e-9"
    );
    println!(
        "{:>6} {:>7} {:>7} {:>10} {:>9} {:>9} {:>10} {:>10} {:>15}",
        "Omega",
        "interp",
        "rtol",
        "RHS calls",
        "accepted",
        "CPU [s]",
        "RHS ratio",
        "err u",
        "regime"
    );
    let fine_references = INTERPOLANTS.map(|i| gear(i, 1600));
    let mut all_references = Vec::new();
    for &omega in &points {
        let mut base_rhs = None;
        let mut references = Vec::new();
        for (interp, point) in INTERPOLANTS.iter().zip(&models) {
            let start = point.static_start(omega).expect("static");
            let reference = (!reference_skip).then(|| {
                point
                    .run(omega, &start, &settings(omega, 1e-9))
                    .expect("reference")
            });
            for rtol in RTOLS {
                let mut cpu = Vec::new();
                let mut last = None;
                for _ in 0..if rtol == 1e-6 { repeats } else { 1 } {
                    let c0 = thread_cpu_seconds();
                    let run = point
                        .run(omega, &start, &settings(omega, rtol))
                        .expect("point");
                    cpu.push(thread_cpu_seconds() - c0);
                    last = Some(run);
                }
                let run = last.expect("one repeat");
                let rhs = run.stats.n_function;
                let base = *base_rhs.get_or_insert(rhs);
                println!(
                    "{omega:>6} {:>7} {rtol:>7.0e} {rhs:>10} {:>9} {:>9.3} {:>10.3} {:>10.2e} {:>15}",
                    format!("{interp:?}"),
                    run.stats.n_accepted,
                    median(cpu),
                    rhs as f64 / base as f64,
                    reference
                        .as_ref()
                        .map_or(f64::NAN, |r| section_error(&run, r)),
                    run.regime.to_string()
                );
            }
            if let Some(r) = &reference {
                println!(
                    "{omega:>6} {:>7} {:>7} {:>10}",
                    format!("{interp:?}"),
                    "1e-9",
                    r.stats.n_function
                );
            }
            references.extend(reference.clone());
            all_references.push((omega, *interp, reference));
        }
        if let [linear, cubic] = references.as_slice() {
            let [fine_linear, fine] = fine_references.each_ref().map(|point| {
                let start = point.static_start(omega).expect("static");
                point
                    .run(omega, &start, &settings(omega, 1e-9))
                    .expect("fine reference")
            });
            println!(
                "{omega:>6} at rtol 1e-9: linear vs cubic {:.2e}; against cubic at 1600 rows per cycle: linear {:.2e}, \
                 cubic {:.2e} (linear at 1600 rows {:.2e})",
                section_error(linear, cubic),
                section_error(linear, &fine),
                section_error(cubic, &fine),
                section_error(&fine_linear, &fine)
            );
        }
    }

    println!(
        "DOP853 (capped at its stability limit) with each interpolant; err against Dormand-Prince at rtol 1e-9 with \
         the same interpolant"
    );
    println!(
        "{:>6} {:>7} {:>7} {:>10} {:>9} {:>9} {:>10}",
        "Omega", "interp", "rtol", "RHS calls", "accepted", "CPU [s]", "err u"
    );
    for (omega, interp, reference) in &all_references {
        let point = &models[INTERPOLANTS
            .iter()
            .position(|i| i == interp)
            .expect("interpolant")];
        for rtol in [1e-6, 1.5e-7] {
            let mut s = settings(*omega, rtol);
            s.method = Method::Dop853;
            let c0 = thread_cpu_seconds();
            let run = point.run_from_static(*omega, &s).expect("dop853");
            let cpu = thread_cpu_seconds() - c0;
            println!(
                "{omega:>6} {:>7} {rtol:>7.1e} {:>10} {:>9} {cpu:>9.3} {:>10.2e}",
                format!("{interp:?}"),
                run.stats.n_function,
                run.stats.n_accepted,
                reference
                    .as_ref()
                    .map_or(f64::NAN, |r| section_error(&run, r)),
            );
        }
    }

    println!("what limits the steps (rtol 1e-6): the table variants and two bounds");
    println!(
        "{:>6} {:>22} {:>10} {:>9} {:>9} {:>8} {:>10} {:>10}",
        "Omega",
        "variant",
        "RHS calls",
        "accepted",
        "rejected",
        "events",
        "boundaries",
        "RHS ratio"
    );
    let bounds: [(&str, fn(&mut GearTrainParams)); 5] = [
        ("linear", |_| {}),
        ("cubic", |p| {
            p.options.table_interpolation = TableInterpolation::Cubic
        }),
        ("friction off", |p| p.options.friction = FrictionModel::Off),
        ("full table, linear", |p| {
            p.options.stiffness_repr = StiffnessRepresentation::FullTable
        }),
        ("full table, cubic", |p| {
            p.options.stiffness_repr = StiffnessRepresentation::FullTable;
            p.options.table_interpolation = TableInterpolation::Cubic;
        }),
    ];
    let variants: Vec<(&str, GearPoint)> = bounds
        .iter()
        .map(|(name, set)| {
            let mut p = params(TableInterpolation::Linear, 400);
            set(&mut p);
            (*name, GearPoint::new(&valid(&p)).expect("case-B variant"))
        })
        .collect();
    for &omega in &points {
        let mut base = None;
        for (name, point) in &variants {
            let run = point
                .run_from_static(omega, &settings(omega, 1e-6))
                .expect("point");
            let st = run.stats;
            let b = *base.get_or_insert(st.n_function);
            println!(
                "{omega:>6} {name:>22} {:>10} {:>9} {:>9} {:>8} {:>10} {:>10.3}",
                st.n_function,
                st.n_accepted,
                st.n_rejected,
                st.n_events,
                st.n_boundaries,
                st.n_function as f64 / b as f64
            );
        }
    }

    tolerance_table(&models);
    if env_or("SWEEP_SKIP", 0) == 1 {
        return;
    }
    sweep(&models);
}

/// The full case-B sweep: the former default (linear, rtol 1e-6, atol 1e-9), then each interpolant (or
/// `SWEEP_INTERP`) at `SWEEP_RTOL`, `SWEEP_ATOL` (the cubic there is today's default); the points whose regime
/// differs from the former default with the largest Lyapunov exponent of each run.
fn sweep(models: &[GearPoint; 2]) {
    let (step, omegas, sweep) = paper_sweep();
    let loose = (env_or("SWEEP_RTOL", 1e-4), env_or("SWEEP_ATOL", 1e-6));
    let only_interp = std::env::var("SWEEP_INTERP").unwrap_or_default();
    println!(
        "case-B sweep 0.01:2.5:{step} (twin when unlocked), regimes against linear at rtol 1e-6, atol 1e-9:"
    );
    let mut baseline: Option<Vec<_>> = None;
    let mut runs = vec![(TableInterpolation::Linear, TOLERANCES[0])];
    for interp in INTERPOLANTS {
        if only_interp.is_empty() || format!("{interp:?}").eq_ignore_ascii_case(&only_interp) {
            runs.push((interp, loose));
        }
    }
    for (interp, (rtol, atol)) in runs {
        let point = &models[INTERPOLANTS
            .iter()
            .position(|i| *i == interp)
            .expect("interpolant")];
        let c0 = process_cpu_seconds();
        let t0 = std::time::Instant::now();
        let rows = sweep_gear_train(
            point,
            &omegas,
            &sweep,
            |w| {
                let mut s = GearPoint::paper_settings(w);
                s.method = Method::DormandPrince;
                s.solver.rtol = rtol;
                s.solver.atol = atol;
                s
            },
            |_| {},
        );
        let cpu = process_cpu_seconds() - c0;
        let rhs: u64 = rows.iter().map(|r| r.rhs_calls).sum();
        let base = baseline.get_or_insert_with(|| rows.clone());
        let base_rhs: u64 = base.iter().map(|r| r.rhs_calls).sum();
        let lyapunov = |l: Option<f64>| l.map_or("-".into(), |l| format!("{l:.4}"));
        let differ: Vec<String> = rows
            .iter()
            .zip(base.iter())
            .filter(|(a, b)| a.regime != b.regime)
            .map(|(a, b)| {
                format!(
                    "{:.2}: {} (λ {}) -> {} (λ {})",
                    a.omega,
                    b.regime,
                    lyapunov(b.lyapunov),
                    a.regime,
                    lyapunov(a.lyapunov)
                )
            })
            .collect();
        println!(
            "  {interp:?} rtol {rtol:.0e} atol {atol:.0e}: CPU {cpu:.1} s, wall {:.1} s, {:.4e} RHS calls ({:.3} of \
             linear 1e-6), {} regimes differ{}{}",
            t0.elapsed().as_secs_f64(),
            rhs as f64,
            rhs as f64 / base_rhs as f64,
            differ.len(),
            if differ.is_empty() { "" } else { ":\n    " },
            differ.join("\n    ")
        );
    }
}
