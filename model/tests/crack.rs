//! The cracked I1 tooth (MODEL.md §4.3, eqs (9)–(14)) against the §6 numbers, plus the crack properties.

use geartrain::params::{Crack, GearTrainParams};
use geartrain::stiffness::crack::{CrackCase, CrackedTooth};
use geartrain::stiffness::{MeshStiffness, TrainStiffness};
use geartrain::valid::ValidParams;
use proptest::prelude::*;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

const POINTS: usize = 400;

fn cracked_stage_i(q_mm: f64, nu_deg: f64) -> MeshStiffness {
    let mut p = GearTrainParams::default();
    p.crack = Some(Crack::from_mm_deg(q_mm, nu_deg));
    TrainStiffness::new(&valid(&p))
        .expect("admissible crack")
        .stage_i
}

/// Smallest ratio k_t(cracked pair) / k_t(healthy pair) over the contact path, and where it occurs [m].
fn worst_pair_ratio(m: &MeshStiffness) -> (f64, f64) {
    let path = &m.mesh;
    (0..=2000)
        .map(|i| path.s_start + (path.s_end - path.s_start) * f64::from(i) / 2000.0)
        .map(|s| (m.pair_stiffness(s, true) / m.pair_stiffness(s, false), s))
        .fold((f64::INFINITY, 0.0), |a, b| if b.0 < a.0 { b } else { a })
}

fn assert_rel(what: &str, got: f64, expected: f64, tol: f64) {
    let err = ((got - expected) / expected).abs();
    assert!(
        err <= tol,
        "{what}: got {got:.5e}, expected {expected:.5e} (rel. error {err:.2e} > {tol})"
    );
}

#[test]
fn crack_geometry_and_cases() {
    // MODEL.md §6: h_c = 0.941 mm (case 1) at q = 0.5, 0.471 mm (case 2) at q = 1.0, ≈ 0 at q = 1.5 mm (ν = 70°);
    // MODEL.md §4.3: h_r = 0.551 mm, h_c = 0.001 mm at q = 1.5 mm.
    for (q, h_c_mm, case_at_tip) in [
        (0.5, 0.941, CrackCase::One),
        (1.0, 0.471, CrackCase::Two),
        (1.5, 0.001, CrackCase::Two),
    ] {
        let m = cracked_stage_i(q, 70.0);
        let c = m.crack.expect("cracked");
        assert!(
            (c.h_c * 1e3 - h_c_mm).abs() < 5e-4,
            "q {q}: h_c {} mm",
            c.h_c * 1e3
        );
        assert!((c.h_r * 1e3 - 0.551).abs() < 1e-3, "h_r {} mm", c.h_r * 1e3);
        assert_eq!(c.case_at(m.mesh.driver.alpha_1_max), case_at_tip, "q {q}");
        // Below α_c the load point is itself under the crack tip: case 2 everywhere.
        if let Some(alpha_c) = c.alpha_c {
            assert_eq!(c.case_at(0.999 * alpha_c), CrackCase::Two);
            // α_c solves r_b h̄(−α_c) = h_c.
            let g = &m.mesh.driver;
            let h = g.base_radius * geartrain::geometry::half_thickness_ratio(-alpha_c, g.alpha_2);
            assert!((h - c.h_c).abs() < 1e-12, "{h} vs {}", c.h_c);
        }
    }
    // h_c ≈ 0 at q = 1.5 mm: the crack reaches the centre line (MODEL.md §4.3 "confirmed").
    let c = cracked_stage_i(1.5, 70.0).crack.expect("cracked");
    assert!(c.h_c >= 0.0 && c.h_c < 2e-6, "h_c = {}", c.h_c);
}

#[test]
fn crack_ratios_at_the_worst_position() {
    // MODEL.md §6: worst-position pair stiffness ×0.915 (q 0.5), ×0.745 (q 1.0), ×0.483 (q 1.5 mm), ν = 70°.
    for (q, expected) in [(0.5, 0.915), (1.0, 0.745), (1.5, 0.483)] {
        let m = cracked_stage_i(q, 70.0);
        let (ratio, s) = worst_pair_ratio(&m);
        eprintln!(
            "q = {q} mm: worst ratio {ratio:.4} at s = {:.3} mm",
            s * 1e3
        );
        assert_rel(&format!("crack ratio q = {q}"), ratio, expected, 0.01);
        // The worst position is the tip of the cracked I1 tooth (end of contact).
        assert!((s - m.mesh.s_end).abs() < 1e-9);
    }
}

#[test]
fn minimum_mesh_stiffness_over_one_revolution() {
    let healthy = cracked_stage_i(0.5, 70.0).healthy().sample_period(POINTS);
    let healthy_mean = healthy.iter().sum::<f64>() / healthy.len() as f64;
    // MODEL.md §6: minimum mesh stiffness over a revolution 2.05e8 (q 0.5), 1.93e8 (q 1.0), 1.69e8 (q 1.5 mm).
    for (q, expected_min) in [(0.5, 2.05e8), (1.0, 1.93e8), (1.5, 1.69e8)] {
        let m = cracked_stage_i(q, 70.0);
        let k = m.sample_period(POINTS);
        assert_eq!(k.len(), 29 * POINTS, "one I1 revolution = 29 mesh periods");
        let min = k.iter().copied().fold(f64::INFINITY, f64::min);
        let mean = k.iter().sum::<f64>() / k.len() as f64;
        let drop = 1.0 - mean / healthy_mean;
        // Single-pair-zone reduction while the cracked tooth is the only pair (compare MODEL.md §10).
        let (z0, z1) = m.mesh.single_zone();
        let single: Vec<f64> = (0..=50)
            .map(|i| z0 + (z1 - z0) * f64::from(i) / 50.0)
            .map(|s| 1.0 - m.pair_stiffness(s, true) / m.pair_stiffness(s, false))
            .collect();
        let (lo, hi) = single
            .iter()
            .fold((f64::INFINITY, 0.0f64), |a, &x| (a.0.min(x), a.1.max(x)));
        // Shaft-order-1 amplitude of the revolution table [N/m].
        let n = k.len() as f64;
        let (re, im) = k.iter().enumerate().fold((0.0, 0.0), |acc, (i, &v)| {
            let th = 2.0 * std::f64::consts::PI * i as f64 / n;
            (acc.0 + v * th.cos(), acc.1 + v * th.sin())
        });
        let order_1 = 2.0 * re.hypot(im) / n;
        eprintln!(
            "q = {q} mm: min {min:.4e}, revolution-mean drop {:.3} %, single-zone reduction {:.2}…{:.2} %, order-1 {order_1:.3e} N/m",
            100.0 * drop,
            100.0 * lo,
            100.0 * hi
        );
        assert_rel(&format!("minimum, q = {q}"), min, expected_min, 0.01);
        if q == 1.0 {
            // MODEL.md §10: shaft-order-1 component ≈ 2.2e6 N/m at q = 1.0 mm (second PEM, Sainsot lever arm; the
            // convention differs from ours, hence the wider 5 % band).
            assert_rel("order-1 component, q = 1.0", order_1, 2.2e6, 0.05);
        }
        // MODEL.md §6: the revolution-average drop is below 1 % (one tooth of 29).
        assert!(drop > 0.0 && drop < 0.01, "mean drop {drop}");
    }
}

#[test]
fn only_the_cracked_tooth_changes_the_revolution() {
    let m = cracked_stage_i(1.0, 70.0);
    let h = m.healthy();
    let eps = m.mesh.contact_ratio;
    for i in 0..(29 * 40) {
        let phase = f64::from(i) / 40.0;
        let (kc, kh) = (m.mesh_stiffness(phase), h.mesh_stiffness(phase));
        // The cracked tooth enters at φ = 0 and leaves at φ = ε (ARCHITECTURE.md mesh phase convention).
        if phase < eps - 1e-9 {
            assert!(kc < kh, "φ = {phase}: {kc} !< {kh}");
        } else {
            assert_eq!(kc, kh, "φ = {phase}");
        }
        // Periodic over one revolution of I1 (29 cycles), for any real phase.
        let k_back = m.mesh_stiffness(phase - 29.0 * 3.0);
        assert!(((k_back - kc) / kc).abs() < 1e-12, "{k_back} vs {kc}");
    }
    // sample_period agrees with point evaluation.
    let table = m.sample_period(POINTS);
    for i in (0..table.len()).step_by(97) {
        let direct = m.mesh_stiffness(i as f64 / POINTS as f64);
        assert!(((table[i] - direct) / direct).abs() < 1e-12, "{i}");
    }
}

#[test]
fn crack_past_the_centre_line_is_rejected() {
    let m = cracked_stage_i(0.5, 70.0);
    let g = &m.mesh.driver;
    let q_max = g.base_half_thickness / 70f64.to_radians().sin();
    let err = CrackedTooth::new(
        g,
        Crack {
            length: q_max * 1.01,
            angle: 70f64.to_radians(),
        },
    )
    .unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("crack.length") && text.contains("q_max"),
        "{text}"
    );
    assert!(text.contains(&format!("{q_max}")), "{text}");
    let mut p = GearTrainParams::default();
    p.crack = Some(Crack {
        length: q_max * 1.01,
        angle: 70f64.to_radians(),
    });
    assert!(ValidParams::new(p).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// A crack never raises the pair stiffness, and a longer crack lowers it at least as much.
    #[test]
    fn crack_never_stiffens_and_grows_with_length(
        nu_deg in 5.0f64..89.0, f1 in 0.0f64..1.0, f2 in 0.0f64..1.0, position in 0.0f64..1.0,
    ) {
        let probe = cracked_stage_i(0.1, nu_deg);
        let g = probe.mesh.driver;
        let q_max = g.base_half_thickness / nu_deg.to_radians().sin();
        let (short, long) = (f1.min(f2) * q_max, f1.max(f2) * q_max);
        let s = probe.mesh.s_start + position * (probe.mesh.s_end - probe.mesh.s_start);
        let healthy = probe.pair_stiffness(s, false);
        let k_short = cracked_stage_i(short * 1e3, nu_deg).pair_stiffness(s, true);
        let k_long = cracked_stage_i(long * 1e3, nu_deg).pair_stiffness(s, true);
        prop_assert!(k_short <= healthy * (1.0 + 1e-12), "{k_short} > healthy {healthy}");
        prop_assert!(k_long <= k_short * (1.0 + 1e-12), "q {long} gives {k_long} > q {short} gives {k_short}");
        prop_assert!(k_long > 0.0);
    }

    /// Over a revolution, the cracked mesh stiffness is positive and never above the healthy one.
    #[test]
    fn cracked_mesh_stiffness_is_positive_and_below_healthy(
        fraction in 0.0f64..1.0, nu_deg in 20.0f64..85.0, phase in -100.0f64..100.0,
    ) {
        let q_max_mm = 1.4105 / nu_deg.to_radians().sin();
        let m = cracked_stage_i(fraction * 0.999 * q_max_mm, nu_deg);
        let k = m.mesh_stiffness(phase);
        prop_assert!(k > 0.0 && k <= m.healthy().mesh_stiffness(phase) * (1.0 + 1e-12));
        let k_next = m.mesh_stiffness(phase + 29.0);
        prop_assert!(((k_next - k) / k).abs() < 1e-12, "{} vs {}", k_next, k);
    }
}
