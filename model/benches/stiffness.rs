//! Cost of the potential-energy stiffness: one full period of every mesh at 400 points per cycle, healthy and
//! with the q = 1.0 mm crack (29 cycles for stage I). Prints medians of repeated runs, side by side.

use geartrain::params::{Crack, GearTrainParams};
use geartrain::stiffness::TrainStiffness;
use std::hint::black_box;
use std::time::Instant;
#[path = "../tests/common/valid.rs"]
mod valid_params;
use valid_params::valid;

fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[t.len() / 2]
}

fn main() {
    let healthy = GearTrainParams::default();
    let mut cracked = healthy.clone();
    cracked.crack = Some(Crack::from_mm_deg(1.0, 70.0));
    let points = healthy.options.points_per_cycle;
    let runs = 21;
    let mut rows = Vec::new();
    for (name, params) in [("healthy", &healthy), ("cracked q = 1.0 mm", &cracked)] {
        let train = TrainStiffness::new(&valid(params)).expect("valid parameters");
        let all = median_ms(runs, || {
            for m in train.meshes() {
                black_box(m.sample_period(points));
            }
        });
        let stage_i = median_ms(runs, || {
            black_box(train.stage_i.sample_period(points));
        });
        let pair = median_ms(runs, || {
            let m = &train.stage_i;
            for i in 0..1000 {
                let s = m.mesh.s_start + (m.mesh.s_end - m.mesh.s_start) * f64::from(i) / 1000.0;
                black_box(m.pair_stiffness(s, false));
            }
        });
        rows.push((name, all, stage_i, pair));
    }
    println!("median of {runs} runs, {points} points per cycle");
    println!(
        "{:<20} {:>16} {:>16} {:>22}",
        "case", "4 meshes [ms]", "stage I [ms]", "1000 pair k_t [ms]"
    );
    for (name, all, stage_i, pair) in &rows {
        println!("{name:<20} {all:>16.3} {stage_i:>16.3} {pair:>22.3}");
    }
    println!("cracked / healthy (4 meshes): {:.2}", rows[1].1 / rows[0].1);
}
