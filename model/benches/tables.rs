//! Cost of building every mesh table of the default cracked (q = 1.0 mm, ν = 70°), flash-on (mode M1) case:
//! from scratch, after a crack change with the healthy per-pair stiffnesses cached, and on a cache hit; each with
//! all cores and with one thread. Prints the medians of repeated runs side by side. Goal: ≤ 20 ms from scratch.

use geartrain::params::{Crack, GearTrainParams, ThermalMode};
use geartrain::tables::{build_tables, build_tables_uncached};
use std::hint::black_box;
use std::time::Instant;
#[path = "../tests/common/valid.rs"]
mod valid_params;
use valid_params::valid;

fn median_ms(runs: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|i| {
            let start = Instant::now();
            f(i);
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

/// The default case with a crack of length `q_mm` at 70°.
fn cracked(q_mm: f64) -> GearTrainParams {
    let mut p = GearTrainParams::default();
    p.crack = Some(Crack::from_mm_deg(q_mm, 70.0));
    p
}

/// (from scratch, crack change, cache hit) medians [ms].
fn measure(runs: usize) -> (f64, f64, f64) {
    let params = cracked(1.0);
    let scratch = median_ms(runs, |_| {
        black_box(build_tables_uncached(&valid(&params)).expect("valid parameters"));
    });
    // A new crack length on every run: only the cracked tooth's k_t and the tribology are recomputed.
    build_tables(&valid(&params)).expect("valid parameters");
    let change = median_ms(runs, |i| {
        black_box(
            build_tables(&valid(&cracked(1.0 - 1e-4 * (i + 1) as f64))).expect("valid parameters"),
        );
    });
    let hit = median_ms(runs, |_| {
        black_box(build_tables(&valid(&params)).expect("valid parameters"));
    });
    (scratch, change, hit)
}

fn main() {
    let params = cracked(1.0);
    assert_eq!(
        params.options.thermal_mode,
        ThermalMode::M1,
        "the default case has flash on"
    );
    let runs = 31;
    let threads = rayon::current_num_threads();
    let all = measure(runs);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("one-thread pool")
        .install(|| measure(runs));
    let p = params.options.points_per_cycle;
    println!(
        "tables of the cracked (q = 1.0 mm, ν = 70°), flash M1 case, {p} points per cycle, median of {runs} runs"
    );
    println!(
        "{:<34} {:>16} {:>16} {:>10}",
        "build",
        format!("{threads} threads [ms]"),
        "1 thread [ms]",
        "ratio"
    );
    for (name, a, b) in [
        ("from scratch (no cache)", all.0, one.0),
        ("crack change (healthy k_t cached)", all.1, one.1),
        ("cache hit", all.2, one.2),
    ] {
        println!("{name:<34} {a:>16.4} {b:>16.4} {:>10.2}", b / a);
    }
    println!(
        "goal: from scratch ≤ 20 ms: {}",
        if all.0 <= 20.0 { "met" } else { "NOT met" }
    );
}
