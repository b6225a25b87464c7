//! Prints the potential-energy mesh stiffness of the paper's train beside the reference values of MODEL.md §6
//! (paper foundation convention) and §10 (ROSS, `sainsot` convention).
//!
//! Run: `cargo run --release --example pem_report`

use geartrain::params::{Crack, FoundationConvention, GearTrainParams};
use geartrain::stiffness::{MeshStiffness, TrainStiffness};
use geartrain::valid::ValidParams;

const POINTS: usize = 400;

/// (min, max, mean, first-harmonic amplitude) of one sampled period [N/m].
fn summary(m: &MeshStiffness) -> (f64, f64, f64, f64) {
    let k = m.sample_period(POINTS);
    let n = k.len() as f64;
    let (re, im) = k.iter().enumerate().fold((0.0, 0.0), |acc, (i, &v)| {
        let th = 2.0 * std::f64::consts::PI * i as f64 / POINTS as f64;
        (acc.0 + v * th.cos(), acc.1 + v * th.sin())
    });
    let min = k.iter().copied().fold(f64::INFINITY, f64::min);
    let max = k.iter().copied().fold(0.0, f64::max);
    (min, max, k.iter().sum::<f64>() / n, 2.0 * re.hypot(im) / n)
}

fn main() -> Result<(), geartrain::params::ParamError> {
    let mut params = GearTrainParams::default();
    for convention in [FoundationConvention::Paper, FoundationConvention::Sainsot] {
        params.options.foundation = convention;
        let train = TrainStiffness::new(&ValidParams::new(params.clone())?)?;
        println!("foundation convention {convention:?}: mesh, ε, min, max, mean, k_amp1 [N/m]");
        for (name, m) in ["I", "II", "s-p", "r-p"].iter().zip(train.meshes()) {
            let (min, max, mean, amp) = summary(m);
            println!(
                "  {name:<4} {:.4} {min:.4e} {max:.4e} {mean:.4e} {amp:.4e}",
                m.mesh.contact_ratio
            );
        }
    }
    println!(
        "MODEL.md §6 (paper): I 2.11e8 / 3.96e8 / 3.46e8 / 8.40e7; II 2.46e8 / 4.57e8 / 4.03e8 / 0.91e8;"
    );
    println!(
        "                     s-p 2.17e8 / 3.90e8 / 3.30e8 / 0.93e8; r-p 3.28e8 / 6.01e8 / 5.62e8 / 0.55e8"
    );
    println!(
        "MODEL.md §10 (ROSS): I 2.233e8 / 4.218e8 / 3.679e8; II 2.708e8 / 5.060e8 / 4.452e8; s-p 2.478e8 / 4.454e8 / 3.749e8"
    );
    params.options.foundation = FoundationConvention::Paper;
    for q in [0.5, 1.0, 1.5] {
        params.crack = Some(Crack::from_mm_deg(q, 70.0));
        let m = TrainStiffness::new(&ValidParams::new(params.clone())?)?.stage_i;
        let tip = m.mesh.s_end;
        let ratio = m.pair_stiffness(tip, true) / m.pair_stiffness(tip, false);
        let (min, _, mean, _) = summary(&m);
        let h_c = m.crack.map_or(f64::NAN, |c| c.h_c);
        println!(
            "crack q = {q} mm, ν = 70°: h_c {:.4} mm, tip ratio {ratio:.4}, revolution min {min:.4e}, mean {mean:.4e}",
            h_c * 1e3
        );
    }
    println!("MODEL.md §6: ratios 0.915 / 0.745 / 0.483, minima 2.05e8 / 1.93e8 / 1.69e8");
    Ok(())
}
