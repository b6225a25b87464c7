//! Geometry and mesh kinematics against the MODEL.md §3 table and the §6 ratios.

use geartrain::geometry::{MeshGeometry, Ratio, TrainGeometry};
use geartrain::params::GearTrainParams;
use geartrain::valid::ValidParams;

fn train() -> TrainGeometry {
    ValidParams::new(GearTrainParams::default())
        .expect("default geometry")
        .geometry()
        .clone()
}

fn mm(x: f64) -> f64 {
    x * 1e3
}

/// Asserts |a − b| ≤ tol (in mm).
fn close_mm(what: &str, value_m: f64, expected_mm: f64, tol_mm: f64) {
    let got = mm(value_m);
    assert!(
        (got - expected_mm).abs() <= tol_mm,
        "{what}: {got} mm, expected {expected_mm} mm"
    );
}

#[test]
fn mesh_table_of_model_section_3() {
    let t = train();
    // MODEL.md §3 table: N1N2, s_A, s_P, s_E, p_b [mm] and ε, printed to 3 decimals.
    let rows: [(&str, &MeshGeometry, [f64; 5], f64); 4] = [
        (
            "I",
            &t.stage_i,
            [33.090, 3.337, 7.439, 11.083, 4.428],
            1.749,
        ),
        (
            "II",
            &t.stage_ii,
            [32.321, 5.160, 9.235, 12.982, 4.428],
            1.766,
        ),
        (
            "s-p",
            &t.sun_planet,
            [10.945, 2.290, 4.788, 7.206, 2.952],
            1.665,
        ),
        (
            "p-r",
            &t.ring_planet,
            [10.945, 2.964, 6.156, 8.655, 2.952],
            1.928,
        ),
    ];
    for (name, mesh, [n1n2, s_a, s_p, s_e, p_b], eps) in rows {
        close_mm(
            &format!("{name} N1N2"),
            mesh.tangency_distance,
            n1n2,
            1.5e-3,
        );
        close_mm(&format!("{name} s_A"), mesh.s_start, s_a, 2.5e-3);
        close_mm(&format!("{name} s_P"), mesh.s_pitch, s_p, 1.5e-3);
        close_mm(&format!("{name} s_E"), mesh.s_end, s_e, 1.5e-3);
        close_mm(&format!("{name} p_b"), mesh.base_pitch, p_b, 1.5e-3);
        assert!(
            (mesh.contact_ratio - eps).abs() < 1.5e-3,
            "{name} ε = {}",
            mesh.contact_ratio
        );
    }
    // MODEL.md §3 single-contact zones [mm].
    for (mesh, lo, hi) in [
        (&t.stage_i, 6.655, 7.766),
        (&t.stage_ii, 8.554, 9.588),
        (&t.sun_planet, 4.254, 5.242),
    ] {
        let (a, b) = mesh.single_zone();
        close_mm("single zone start", a, lo, 2.5e-3);
        close_mm("single zone end", b, hi, 2.5e-3);
    }
    // Pitch point inside the single zone of stage I (MODEL.md §3 "pitch inside").
    let (a, b) = t.stage_i.single_zone();
    assert!(a < t.stage_i.s_pitch && t.stage_i.s_pitch < b);
}

#[test]
fn gear_root_rules() {
    let t = train();
    // MODEL.md §3: r_f < r_b for I1, II1, s, p (root segment); r_f ≥ r_b for I2, II2.
    assert!(t.stage_i.driver.has_root_segment);
    assert!(!t.stage_i.driven.has_root_segment);
    assert!(t.stage_ii.driver.has_root_segment);
    assert!(!t.stage_ii.driven.has_root_segment);
    assert!(t.sun_planet.driver.has_root_segment && t.sun_planet.driven.has_root_segment);
    let i1 = &t.stage_i.driver;
    // MODEL.md §4.3: r_b sin α_2 = 1.4105 mm and h_r = 0.551 mm for I1.
    close_mm("I1 h_b", i1.base_half_thickness, 1.4105, 1e-4);
    close_mm("I1 h_r", i1.tip_half_thickness, 0.551, 1e-3);
    // Root segment: α_3 = asin(h_b / r_f), α_up = α_2.
    assert!((i1.alpha_3 - (i1.base_half_thickness / i1.root_radius).asin()).abs() < 1e-15);
    assert_eq!(i1.alpha_up, i1.alpha_2);
    // No root segment: the Tian parameter at the root circle gives the root-circle half thickness.
    let i2 = &t.stage_i.driven;
    let h_root =
        i2.base_radius * geartrain::geometry::half_thickness_ratio(i2.alpha_up, i2.alpha_2);
    assert!(
        (h_root - i2.root_radius * i2.alpha_3.sin()).abs() < 1e-12,
        "{h_root}"
    );
    assert!(i2.alpha_up < i2.alpha_2);
}

#[test]
fn contact_points_and_load_angles() {
    let t = train();
    let m = &t.stage_i;
    let c = m.contact_at(m.s_pitch);
    // At the pitch point both contact radii are the pitch radii and both pressure angles are α₀.
    assert!((c.radius[0] - m.driver.pitch_radius).abs() < 1e-12);
    assert!((c.radius[1] - m.driven.pitch_radius).abs() < 1e-12);
    assert!((c.pressure_angle[0] - 20f64.to_radians()).abs() < 1e-12);
    // α₁ + α₂ = tan α_K (MODEL.md §3).
    assert!((c.load_angle[0] + m.driver.alpha_2 - c.pressure_angle[0].tan()).abs() < 1e-12);
    // At s_E the driver contact radius is its tip radius, at s_A the driven one's.
    assert!((m.contact_at(m.s_end).radius[0] - m.driver.tip_radius).abs() < 1e-12);
    assert!((m.contact_at(m.s_start).radius[1] - m.driven.tip_radius).abs() < 1e-12);
    // Internal mesh: ρ_r = ρ_p + N_pN_r and the ring's contact radius at s_A is its (inner) tip radius.
    let r = &t.ring_planet;
    let c = r.contact_at(r.s_start);
    assert!((c.rho[1] - c.rho[0] - r.tangency_distance).abs() < 1e-15);
    assert!((c.radius[1] - r.driven.tip_radius).abs() < 1e-12);
}

#[test]
fn pairs_at_phase_follow_the_zones() {
    let t = train();
    for mesh in t.meshes() {
        let eps = mesh.contact_ratio;
        for i in 0..1000 {
            let phase = -3.0 + 7.0 * f64::from(i) / 1000.0;
            let pairs: Vec<_> = mesh.pairs_at_phase(phase).collect();
            let f = phase - phase.floor();
            // Pairs in contact: 2 while f ≤ ε − 1 (for 1 < ε < 2), else 1.
            let expected = if f <= eps - 1.0 { 2 } else { 1 };
            assert_eq!(pairs.len(), expected, "phase {phase}");
            let newest = pairs[0];
            assert!((newest.point.s - (mesh.s_start + f * mesh.base_pitch)).abs() < 1e-15);
            assert_eq!(newest.entry_cycle, phase.floor() as i64);
            for w in pairs.windows(2) {
                assert!((w[1].point.s - w[0].point.s - mesh.base_pitch).abs() < 1e-15);
                assert_eq!(w[1].entry_cycle, w[0].entry_cycle - 1);
            }
            assert!(
                pairs
                    .iter()
                    .all(|p| p.point.s >= mesh.s_start && p.point.s <= mesh.s_end)
            );
        }
        // Phase 0: a new pair at s_A.
        let first = mesh.pairs_at_phase(0.0).next().expect("a pair");
        assert_eq!(first.point.s, mesh.s_start);
        // The phase of the pitch point: s_A + (φ + k) p_b = s_P for an integer k.
        let phi = mesh.phase_of_position(mesh.s_pitch);
        let k = (mesh.s_pitch - mesh.s_start) / mesh.base_pitch - phi;
        assert!(
            (0.0..1.0).contains(&phi) && (k - k.round()).abs() < 1e-12,
            "{phi} {k}"
        );
    }
}

#[test]
fn frequency_and_gear_ratios() {
    let t = train();
    // MODEL.md §3: Ω_II = 9/25 Ω_I, Ω_sp = Ω_rp = 7/80 Ω_I, Ω_d = Ω_I / 29 (exact).
    assert_eq!(
        t.mesh_frequency_ratios(),
        [
            Ratio { num: 1, den: 1 },
            Ratio { num: 9, den: 25 },
            Ratio { num: 7, den: 80 },
            Ratio { num: 7, den: 80 }
        ]
    );
    assert_eq!(t.revolution_ratio(), Ratio { num: 1, den: 29 });
    // MODEL.md §6: at 40 Hz f_I 1160, f_II 417.6, f_sp 101.5 Hz.
    let f = t.mesh_frequencies_hz(40.0);
    assert!((f[0] - 1160.0).abs() < 1e-9);
    assert!((f[1] - 417.6).abs() < 1e-9);
    assert!((f[2] - 101.5).abs() < 1e-9);
    // MODEL.md §6: i_I = 3.4483, i_II = 2.5, i_pl = 4.5714, i_tot = 39.41.
    let i = t.gear_ratios();
    assert!((i.stage_i - 3.4483).abs() < 1e-4);
    assert_eq!(i.stage_ii, 2.5);
    assert!((i.planetary - 4.5714).abs() < 1e-4);
    assert!((i.total - 39.41).abs() < 5e-3);
    // MODEL.md §4.7: r_bc = 30.070 mm; r_c = r_bc / cos α = 32 mm (standard sun–planet centre distance).
    assert!((t.carrier_base_radius * 1e3 - 30.070).abs() < 1e-3);
    assert!((t.carrier_radius * 1e3 - 32.0).abs() < 1e-9);
}

#[test]
fn invalid_parameters_give_no_geometry() {
    let mut p = GearTrainParams::default();
    p.gears.sun.teeth = 0;
    assert!(ValidParams::new(p).is_err());
}
