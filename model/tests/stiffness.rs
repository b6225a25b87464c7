//! Healthy potential-energy mesh stiffness against MODEL.md §6 (paper convention) and §10 (ROSS, `sainsot`),
//! quadrature convergence, and the positivity / periodicity properties.

use geartrain::geometry::{GearGeometry, MeshGeometry};
use geartrain::params::{FoundationConvention, GearParams, GearTrainParams, Gears};
use geartrain::stiffness::quadrature::{GaussLegendre, Quadrature, adaptive_gauss_kronrod};
use geartrain::stiffness::tooth::tooth_compliance;
use geartrain::stiffness::{Elastic, MeshStiffness, TrainStiffness};
use proptest::prelude::*;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

const POINTS: usize = 400;

/// Min, max and mean of a sampled period, the min/max over the single- and double-contact phases,
/// and the first-harmonic amplitude and phase of k ≈ k_avg + k_amp cos(2π φ + phase).
struct Summary {
    min: f64,
    max: f64,
    mean: f64,
    single: (f64, f64),
    double: (f64, f64),
    amp1: f64,
    phase1: f64,
}

fn summarize(m: &MeshStiffness) -> Summary {
    let k = m.sample_period(POINTS);
    let n = k.len() as f64;
    let mut single = (f64::INFINITY, 0.0f64);
    let mut double = (f64::INFINITY, 0.0f64);
    let (mut re, mut im) = (0.0, 0.0);
    for (i, &v) in k.iter().enumerate() {
        let phi = i as f64 / POINTS as f64;
        let zone = if m.at_phase(phi).count == 1 {
            &mut single
        } else {
            &mut double
        };
        zone.0 = zone.0.min(v);
        zone.1 = zone.1.max(v);
        let th = 2.0 * std::f64::consts::PI * phi;
        re += v * th.cos();
        im += v * th.sin();
    }
    Summary {
        min: k.iter().copied().fold(f64::INFINITY, f64::min),
        max: k.iter().copied().fold(0.0, f64::max),
        mean: k.iter().sum::<f64>() / n,
        single,
        double,
        amp1: 2.0 * re.hypot(im) / n,
        phase1: (-im).atan2(re),
    }
}

fn assert_rel(what: &str, got: f64, expected: f64, tol: f64) {
    let err = ((got - expected) / expected).abs();
    assert!(
        err <= tol,
        "{what}: got {got:.5e}, expected {expected:.5e} (rel. error {err:.2e} > {tol})"
    );
}

fn train(convention: FoundationConvention) -> TrainStiffness {
    let mut p = GearTrainParams::default();
    p.options.foundation = convention;
    TrainStiffness::new(&valid(&p)).expect("default parameters")
}

#[test]
fn stage_i_matches_model_section_6() {
    let s = summarize(&train(FoundationConvention::Paper).stage_i);
    // MODEL.md §6: stage I single-tooth k_t 2.11–2.12e8, double-tooth 3.79–3.96e8, k_avg 3.46e8,
    // k_amp 8.40e7 N/m, phase −2.34 rad (cos form, φ = 0 when a new pair enters).
    assert_rel("stage I single min", s.single.0, 2.11e8, 0.01);
    assert_rel("stage I single max", s.single.1, 2.12e8, 0.01);
    assert_rel("stage I double min", s.double.0, 3.79e8, 0.01);
    assert_rel("stage I double max", s.double.1, 3.96e8, 0.01);
    assert_rel("stage I k_avg", s.mean, 3.46e8, 0.01);
    assert_rel("stage I k_amp", s.amp1, 8.40e7, 0.01);
    assert!(
        (s.phase1 - (-2.34)).abs() < 0.01,
        "stage I phase {}",
        s.phase1
    );
    // MODEL.md §10 table, "§6 (paper convention)" column: mean 3.459e8.
    assert_rel("stage I mean (§10)", s.mean, 3.459e8, 0.01);
}

#[test]
fn stage_ii_and_sun_planet_match_model_section_6() {
    let t = train(FoundationConvention::Paper);
    let ii = summarize(&t.stage_ii);
    // MODEL.md §6: stage II single 2.46, double 4.35–4.57, avg 4.03, k_amp 0.91 (×1e8 N/m).
    assert_rel("II single min", ii.single.0, 2.46e8, 0.01);
    assert_rel("II double min", ii.double.0, 4.35e8, 0.01);
    assert_rel("II double max", ii.double.1, 4.57e8, 0.01);
    assert_rel("II k_avg", ii.mean, 4.03e8, 0.01);
    assert_rel("II k_amp", ii.amp1, 0.91e8, 0.01);
    let sp = summarize(&t.sun_planet);
    // MODEL.md §6: s–p single 2.17–2.21, double 3.73–3.90, avg 3.30, k_amp 0.93 (×1e8 N/m).
    assert_rel("s-p single min", sp.single.0, 2.17e8, 0.01);
    assert_rel("s-p single max", sp.single.1, 2.21e8, 0.01);
    assert_rel("s-p double min", sp.double.0, 3.73e8, 0.01);
    assert_rel("s-p double max", sp.double.1, 3.90e8, 0.01);
    assert_rel("s-p k_avg", sp.mean, 3.30e8, 0.01);
    assert_rel("s-p k_amp", sp.amp1, 0.93e8, 0.01);
}

#[test]
fn ring_planet_matches_the_approximate_model_values() {
    let rp = summarize(&train(FoundationConvention::Paper).ring_planet);
    // MODEL.md §6 "p–r (approx.)": min 3.28, max 6.01, avg 5.62, k_amp 0.55 (×1e8 N/m), rack-like ring tooth (A17).
    assert_rel("r-p min", rp.min, 3.28e8, 0.01);
    assert_rel("r-p max", rp.max, 6.01e8, 0.01);
    assert_rel("r-p k_avg", rp.mean, 5.62e8, 0.01);
    assert_rel("r-p k_amp", rp.amp1, 0.55e8, 0.01);
}

#[test]
fn components_at_the_stage_i_pitch_point() {
    let t = train(FoundationConvention::Paper);
    let m = &t.stage_i;
    let c = m.pair(m.mesh.s_pitch, false);
    // MODEL.md §6 "Components at the stage I pitch point (I1 / I2)" [N/m].
    assert_rel("k_b I1", 1.0 / c.driver.bending, 1.02e10, 0.01);
    assert_rel("k_b I2", 1.0 / c.driven.bending, 1.79e10, 0.01);
    assert_rel("k_s I1", 1.0 / c.driver.shear, 3.08e9, 0.01);
    assert_rel("k_s I2", 1.0 / c.driven.shear, 3.43e9, 0.01);
    assert_rel("k_a I1", 1.0 / c.driver.axial, 1.04e11, 0.01);
    assert_rel("k_a I2", 1.0 / c.driven.axial, 8.9e10, 0.01);
    assert_rel("k_f I1", 1.0 / c.driver_foundation, 8.4e8, 0.01);
    // Printed with two digits (the "softest element", A16): accept the printed rounding interval [3.85, 3.95)e8.
    let k_f2 = 1.0 / c.driven_foundation;
    assert!((3.85e8..3.95e8).contains(&k_f2), "k_f I2 = {k_f2:e}");
    // MODEL.md §6: k_h = 5.33e9 N/m (eq. (5), b = 30 mm).
    assert_rel("k_h", m.hertz, 5.33e9, 0.01);
    assert_rel("k_h = 1/hertz", 1.0 / c.hertz, m.hertz, 1e-14);
    // MODEL.md §10: the foundation carries about 78 % of the single-pair compliance at the pitch point.
    let foundation_share = (c.driver_foundation + c.driven_foundation) * c.stiffness();
    assert!(
        (0.70..0.85).contains(&foundation_share),
        "foundation share {foundation_share}"
    );
}

#[test]
fn i2_foundation_lies_outside_sainsot_range() {
    let t = train(FoundationConvention::Paper);
    let (i1, i2) = t.stage_i.foundation_coefficients();
    let i2 = i2.expect("external driven gear");
    // MODEL.md §4.2 / A16: I2 has h_f = 7.3 and P* = 14.3 > 13.47, outside Sainsot's fit; I1 is inside.
    let g = &t.stage_i.mesh.driven;
    assert!((g.root_radius / g.bore_radius - 7.3).abs() < 0.05);
    assert!((i2.p - 14.3).abs() < 0.05, "P* = {}", i2.p);
    assert!(!i2.in_fitted_range());
    assert!(i1.in_fitted_range(), "I1 P* = {}", i1.p);
    // The ring has no foundation term (A17).
    assert!(t.ring_planet.foundation_coefficients().1.is_none());
    assert_eq!(
        t.ring_planet
            .pair(t.ring_planet.mesh.s_pitch, false)
            .driven_foundation,
        0.0
    );
}

fn ross_pair(convention: FoundationConvention) -> MeshStiffness {
    // MODEL.md §10: ROSS test pair 62/62, m 2 mm, b 20 mm, bore 35 mm diameter; E 206 GPa, χ 0.3.
    let gear = GearParams {
        teeth: 62,
        module: 2e-3,
        face_width: 20e-3,
        bore_radius: 17.5e-3,
        mass: 1.0,
        inertia: None,
    };
    let geometry = GearGeometry::external(&gear, &Gears::default());
    MeshStiffness::new(
        MeshGeometry::external(geometry, geometry),
        Elastic {
            modulus: 206e9,
            poisson: 0.3,
        },
        convention,
        None,
    )
}

#[test]
fn ross_pair_with_sainsot_convention() {
    let m = ross_pair(FoundationConvention::Sainsot);
    // MODEL.md §10: ε = 1.790 for the 62/62 pair.
    assert!(
        (m.mesh.contact_ratio - 1.790).abs() < 1e-3,
        "{}",
        m.mesh.contact_ratio
    );
    // MODEL.md §10: ROSS k_h = 3.5559e9 N/m (ROSS `GearElementTVMS.kh` = π E b / (4 (1 − χ²)), the same as eq. (5)).
    assert_rel("ROSS k_h", m.hertz, 3.5559e9, 2e-5);
    let s = summarize(&m);
    // MODEL.md §10: ROSS min / max / mean 2.293e8 / 4.196e8 / 3.735e8, required within 3 %.
    assert_rel("ROSS mean", s.mean, 3.735e8, 0.03);
    assert_rel("ROSS min", s.min, 2.293e8, 0.03);
    assert_rel("ROSS max", s.max, 4.196e8, 0.03);
    // MODEL.md §10: second PEM (Sainsot lever arm) 2.328e8 / 4.248e8 / 3.780e8.
    assert_rel("second PEM mean", s.mean, 3.780e8, 0.03);
}

#[test]
fn train_pairs_with_sainsot_convention_match_ross() {
    let t = train(FoundationConvention::Sainsot);
    let paper = train(FoundationConvention::Paper);
    // MODEL.md §10 table, ROSS min / max / mean [N/m].
    for (name, mesh, healthy_paper, [min, max, mean]) in [
        ("I", &t.stage_i, &paper.stage_i, [2.233e8, 4.218e8, 3.679e8]),
        (
            "II",
            &t.stage_ii,
            &paper.stage_ii,
            [2.708e8, 5.060e8, 4.452e8],
        ),
        (
            "s-p",
            &t.sun_planet,
            &paper.sun_planet,
            [2.478e8, 4.454e8, 3.749e8],
        ),
    ] {
        let s = summarize(mesh);
        assert_rel(&format!("{name} ROSS min"), s.min, min, 0.03);
        assert_rel(&format!("{name} ROSS max"), s.max, max, 0.03);
        assert_rel(&format!("{name} ROSS mean"), s.mean, mean, 0.03);
        // MODEL.md §10: the paper convention comes out 6–12 % lower.
        let drop = 1.0 - summarize(healthy_paper).mean / s.mean;
        assert!(
            (0.06..=0.12).contains(&drop),
            "{name}: paper convention lower by {drop}"
        );
    }
}

#[test]
fn gauss_legendre_rules_are_exact_for_polynomials() {
    for n in [1, 2, 5, 10, 20, 40] {
        let rule = GaussLegendre::new(n);
        assert_eq!(rule.order(), n);
        // An n-point rule integrates x^(2n−1) exactly: ∫_0^2 x^k dx = 2^(k+1)/(k+1).
        let k = 2 * n as i32 - 1;
        let [v] = rule.integrate(0.0, 2.0, |x| [x.powi(k)]);
        let exact = 2f64.powi(k + 1) / f64::from(k + 1);
        assert!(
            ((v - exact) / exact).abs() < 1e-13,
            "n = {n}: {v} vs {exact}"
        );
    }
    // Adaptive Gauss–Kronrod reaches its tolerance on a peaked integrand: ∫_0^1 1/(1e-4 + x²) dx.
    let [v] =
        adaptive_gauss_kronrod(0.0, 1.0, 1e-10, |x| [1.0 / (1e-4 + x * x)]).expect("converges");
    let exact = (1.0f64 / 1e-2).atan() / 1e-2;
    assert!(((v - exact) / exact).abs() < 1e-9, "{v} vs {exact}");
}

#[test]
fn stiffness_quadrature_converges_to_the_adaptive_reference() {
    // The fixed rule used by the stiffness code against adaptive G7–K15 at 1e-12, for the I1 tooth (root segment)
    // and the I2 tooth (no root segment), at the start, the pitch point and the end of contact.
    let t = train(FoundationConvention::Paper);
    let m = &t.stage_i;
    let elastic = m.elastic;
    let reference = Quadrature::Adaptive { rel_tol: 1e-12 };
    let mut worst_by_order = Vec::new();
    for order in [2, 4, 8, 12, 20] {
        let rule = Quadrature::GaussLegendre(order);
        let mut worst: f64 = 0.0;
        for s in [m.mesh.s_start, m.mesh.s_pitch, m.mesh.s_end] {
            let point = m.mesh.contact_at(s);
            for (gear, alpha_1) in [
                (&m.mesh.driver, point.load_angle[0]),
                (&m.mesh.driven, point.load_angle[1]),
            ] {
                let exact = tooth_compliance(gear, alpha_1, &elastic, None, &reference);
                let approx = tooth_compliance(gear, alpha_1, &elastic, None, &rule);
                for (a, e) in [
                    (approx.bending, exact.bending),
                    (approx.shear, exact.shear),
                    (approx.axial, exact.axial),
                ] {
                    assert!(e.is_finite() && e > 0.0);
                    worst = worst.max(((a - e) / e).abs());
                }
            }
        }
        worst_by_order.push((order, worst));
    }
    eprintln!("Gauss–Legendre order vs worst relative error: {worst_by_order:?}");
    // Errors fall with the order and the production order (20) is far inside 1e-6.
    for w in worst_by_order.windows(2) {
        assert!(w[1].1 <= w[0].1 || w[1].1 < 1e-13, "{worst_by_order:?}");
    }
    let (_, production) = worst_by_order[worst_by_order.len() - 1];
    assert!(
        production < 1e-9,
        "order 20 relative error {production:e}; {worst_by_order:?}"
    );
    assert!(
        worst_by_order[0].1 > 1e-6,
        "the test must be able to fail: {worst_by_order:?}"
    );
    // The whole mesh with the adaptive reference agrees with the default to 1e-9.
    let mut adaptive = m.clone();
    adaptive.quadrature = reference;
    for i in 0..20 {
        let phi = i as f64 / 20.0;
        assert_rel(
            "mesh stiffness, adaptive vs GL20",
            m.mesh_stiffness(phi),
            adaptive.mesh_stiffness(phi),
            1e-9,
        );
    }
}

/// A stage-I parameter set over a range of tooth numbers, modules, bores and widths (`None` if invalid).
fn varied_params(
    z1: u32,
    z2: u32,
    module_mm: f64,
    bore_fraction: f64,
    width_mm: f64,
) -> Option<geartrain::valid::ValidParams> {
    let mut p = GearTrainParams::default();
    for (g, z) in [(&mut p.gears.i1, z1), (&mut p.gears.i2, z2)] {
        g.teeth = z;
        g.module = module_mm * 1e-3;
        g.face_width = width_mm * 1e-3;
        let root = g.pitch_radius() - 1.25 * g.module;
        g.bore_radius = bore_fraction * root;
    }
    geartrain::valid::ValidParams::new(p).ok()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn stiffness_is_positive_and_periodic(
        z1 in 17u32..45, z2 in 20u32..130, module_mm in 0.8f64..4.0, bore_fraction in 0.15f64..0.7,
        width_mm in 5.0f64..60.0, phase in -50.0f64..50.0,
    ) {
        let p = varied_params(z1, z2, module_mm, bore_fraction, width_mm);
        prop_assume!(p.is_some());
        let p = p.expect("assumed valid");
        let t = TrainStiffness::new(&p).expect("validated parameters");
        for m in t.meshes() {
            let k = m.mesh_stiffness(phase);
            prop_assert!(k.is_finite() && k > 0.0, "k = {k}");
            let k_next = m.mesh_stiffness(phase + 1.0);
            prop_assert!(((k_next - k) / k).abs() < 1e-9, "period: {k} vs {k_next}");
            for pair in m.at_phase(phase).iter() {
                prop_assert!(pair.stiffness > 0.0 && pair.stiffness <= k * (1.0 + 1e-12));
            }
        }
    }
}
