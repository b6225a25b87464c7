//! Tribology and thermal formulas (MODEL.md §4.4–§4.6): values computed by hand or quoted from MODEL.md §6, and
//! properties (flash temperature zero without sliding, μ inside its clamp).
//! The ranges along a whole mesh (μ 0.063–0.124, T_F 0–5.3 °C, B 19–30 µm) need the per-pair loads and are
//! checked in tests/tables.rs.

use geartrain::params::{CombinationLaw, RoughnessUnit};
use geartrain::thermal::{
    BaseCircleSign, FlankThermal, base_circle_deformation, combine_pair_stiffness, flash_stiffness,
    profile_deformation, tooth_thickness_at_radius,
};
use geartrain::tribology::{
    BenedictKelley, FrictionLaw, SurfaceHeat, SurfaceVelocities, TrainSpeeds, contact_compliance,
    effective_radius, flash_temperature, hertz_half_width,
};
use proptest::prelude::*;

/// Table 1 steel (MODEL.md §2.1).
const STEEL: SurfaceHeat = SurfaceHeat {
    conductivity: 46.47,
    density: 7850.0,
    specific_heat: 481.5,
};

/// MODEL.md §2.3 defaults: η = 0.01 Pa s, S_a = 0.4 µm read in µin, μ_max = 0.15, v_s,min = 1e-3 m/s.
fn default_friction() -> BenedictKelley {
    BenedictKelley {
        viscosity: 0.01,
        roughness: 0.4e-6,
        roughness_unit: RoughnessUnit::MicroInch,
        mu_max: 0.15,
        sliding_velocity_min: 1.0e-3,
    }
}

#[path = "common/numbers.rs"]
mod numbers;
use numbers::rel;

/// Table 1 tooth numbers of I1, I2, II1, II2, s, p, r (MODEL.md §2.1).
const TEETH: [u32; 7] = [29, 100, 36, 90, 28, 36, 100];

#[test]
fn benedict_kelley_matches_hand_computation() {
    let bk = default_friction();
    // Hand computation of eq. (16): 0.0127 · 50/(50 − 15.748) · log10(29.66·5000/(10·1.33·1.5²)) = 0.068504.
    let mu = bk.coefficient(5000.0, 1.33, 1.5);
    assert!(rel(mu, 0.068504) < 1e-4, "mu = {mu}");
    // Roughness in µm (A4 alternative): the factor becomes 50/49.6.
    let um = BenedictKelley {
        roughness_unit: RoughnessUnit::Micrometre,
        ..bk
    };
    assert!(rel(um.roughness_factor(), 50.0 / 49.6) < 1e-12);
    assert!(
        rel(
            um.coefficient(5000.0, 1.33, 1.5),
            0.068504 * (50.0 / 49.6) / (50.0 / 34.252)
        ) < 1e-3
    );
}

#[test]
fn benedict_kelley_clamps_at_pitch_point_and_standstill() {
    let bk = default_friction();
    // At the pitch point v_s = 0 is replaced by v_s,min inside the log: same value as v_s = v_s,min.
    assert_eq!(
        bk.coefficient(1e4, 0.0, 1.87),
        bk.coefficient(1e4, 1e-3, 1.87)
    );
    // Standstill: the logarithm diverges, μ takes its clamp.
    assert_eq!(bk.coefficient(1e4, 0.0, 0.0), 0.15);
    // No load: no friction.
    assert_eq!(bk.coefficient(0.0, 1.0, 1.0), 0.0);
    assert_eq!(FrictionLaw::Constant(0.06).coefficient(1e4, 1.0, 1.0), 0.06);
    assert_eq!(FrictionLaw::Off.coefficient(1e4, 1.0, 1.0), 0.0);
}

#[test]
fn base_circle_deformation_matches_model() {
    let temperatures = [20.0, 100.0]; // t(r_z), t(r_b): Table 1 (MODEL.md §2.1)
    let rb_i1 = 29.0 * 1.5e-3 / 2.0 * 20f64.to_radians().cos();
    let rb_i2 = 100.0 * 1.5e-3 / 2.0 * 20f64.to_radians().cos();
    let o =
        |rb: f64, rz: f64, sign| base_circle_deformation(1.16e-5, rb, rz, 0.3, temperatures, sign);
    // MODEL.md §4.5 and §6: o_g = 17.5 µm (I1), 63.4 µm (I2) with the "−" reading.
    assert!(rel(o(rb_i1, 5e-3, BaseCircleSign::Minus), 17.5e-6) < 0.01);
    assert!(rel(o(rb_i2, 10e-3, BaseCircleSign::Minus), 63.4e-6) < 0.01);
    // MODEL.md §4.5 and §6: 22.0 / 68.4 µm with the "+" reading (A6).
    assert!(rel(o(rb_i1, 5e-3, BaseCircleSign::Plus), 22.0e-6) < 0.01);
    assert!(rel(o(rb_i2, 10e-3, BaseCircleSign::Plus), 68.4e-6) < 0.01);
}

#[test]
fn hertz_half_width_at_stage_i_pitch_point() {
    // Stage I at the pitch point carries the whole static load alone (single contact, MODEL.md §3):
    // F = T_in / r_b,I1 = 318 N over b = 30 mm; ρ₁ = 7.439 mm, ρ₂ = 33.090 − 7.439 mm (MODEL.md §3 table).
    let f_e = 6.5 / 20.4378e-3 / 0.030;
    let r = effective_radius(7.439e-3, 33.090e-3 - 7.439e-3, false);
    let b = hertz_half_width(1.128, f_e, r, contact_compliance(206e9, 0.3, 206e9, 0.3));
    // Hand computation: 1.128·√(10 601·5.7666e-3·8.835e-12) = 26.2 µm, inside MODEL.md §6's 19–30 µm.
    assert!(rel(b, 26.215e-6) < 1e-3, "B = {b}");
    // A concave ring flank spreads the band: the internal effective radius is larger.
    assert!(effective_radius(5e-3, 15e-3, true) > effective_radius(5e-3, 15e-3, false));
}

#[test]
fn flash_temperature_matches_hand_computation() {
    // Eq. (15) near the start of stage-I contact at 40 Hz: v₁ = 0.839, v₂ = 2.168 m/s, f_e = 5000 N/m,
    // μ = 0.1, B = 13 µm. Hand computation: 0.83·0.1·5000·1.329 / ((12 139 + 19 514)·√13e-6) = 4.8326 °C.
    let v = SurfaceVelocities {
        driver: 0.839,
        driven: 2.168,
    };
    let t = flash_temperature(0.83, 0.1, 5000.0, v, [STEEL, STEEL], 13e-6);
    assert!(rel(t, 4.8326) < 1e-4, "T_F = {t}");
}

#[test]
fn planetary_speeds_are_carrier_frame() {
    let s = TrainSpeeds::from_input(2.0 * std::f64::consts::PI * 40.0, TEETH);
    // MODEL.md §3: ω_sp = z_s (ω_s − ω_c) = z_r ω_c.
    assert!(rel(28.0 * s.sun_relative, 100.0 * s.carrier) < 1e-12);
    // Rolling without sliding at the pitch points: r ω equal on both sides (module 1 mm).
    assert!(rel(14e-3 * s.sun_relative, 18e-3 * s.planet_relative) < 1e-12);
    assert!(rel(18e-3 * s.planet_relative, 50e-3 * s.ring_relative) < 1e-12);
    // MODEL.md §12 item 4: with the absolute sun speed the contact would travel 1.28 base pitches per mesh period.
    assert!(rel(s.ii2 / s.sun_relative, 1.28) < 1e-12);
}

#[test]
fn thermal_profile_deformation_and_flash_stiffness() {
    let m = 1.5e-3;
    let alpha0 = 20f64.to_radians();
    let r = 29.0 * m / 2.0;
    let rb = r * alpha0.cos();
    let l = std::f64::consts::PI * m / 2.0;
    // At the tip circle the tooth is thinner than at the pitch circle; for the ring (internal) it is wider.
    let tip = r + m;
    assert!(tooth_thickness_at_radius(l, r, rb, tip, alpha0, false) < l);
    assert!(tooth_thickness_at_radius(l, r, rb, tip, alpha0, true) > l * tip / r);
    // Eq. (21) with M1-like inputs: 1.16e-5 · 5 °C · (ι/2) cos α at the pitch point.
    let flank = FlankThermal {
        expansion: 1.16e-5,
        temperature_rise: 5.0,
        thickness: l,
        pressure_angle: alpha0,
        base_deformation: 0.0,
    };
    let eps = profile_deformation(1.0, &flank);
    assert!(rel(eps, 1.16e-5 * 5.0 * l / 2.0 * alpha0.cos()) < 1e-12);
    assert!(rel(profile_deformation(2.0, &flank), 2.0 * eps) < 1e-12);
    // Eq. (23): the two flank stiffnesses in series equal f_n over the summed deformation.
    let k = flash_stiffness(160.0, [eps, 2.0 * eps]);
    let k1 = 160.0 / eps;
    let k2 = 160.0 / (2.0 * eps);
    assert!(rel(k, k1 * k2 / (k1 + k2)) < 1e-12);
    assert_eq!(flash_stiffness(160.0, [0.0, 0.0]), f64::INFINITY);
    assert_eq!(
        combine_pair_stiffness(CombinationLaw::Additive, 2e8, 1e8),
        3e8
    );
    assert!(
        rel(
            combine_pair_stiffness(CombinationLaw::Series, 2e8, 2e8),
            1e8
        ) < 1e-12
    );
}

proptest! {
    #[test]
    fn flash_temperature_vanishes_without_sliding(
        v in 0.0f64..20.0, f_e in 0.0f64..1e6, mu in 0.0f64..0.3, b in 1e-7f64..1e-3,
    ) {
        let vel = SurfaceVelocities { driver: v, driven: v };
        prop_assert_eq!(flash_temperature(0.83, mu, f_e, vel, [STEEL, STEEL], b), 0.0);
    }

    #[test]
    fn flash_temperature_is_nonnegative_and_finite(
        v1 in 0.0f64..20.0, v2 in 0.0f64..20.0, f_e in 0.0f64..1e6, mu in 0.0f64..0.3, b in 0.0f64..1e-3,
    ) {
        let vel = SurfaceVelocities { driver: v1, driven: v2 };
        let t = flash_temperature(0.83, mu, f_e, vel, [STEEL, STEEL], b);
        prop_assert!(t >= 0.0 && t.is_finite());
    }

    #[test]
    fn friction_stays_inside_its_clamp(
        f_e in -1e3f64..1e7, vs in -5.0f64..30.0, vc in -5.0f64..30.0, eta in 1e-4f64..0.5,
        sa_um in 0.0f64..1.2, mu_max in 0.0f64..0.5, unit in prop::bool::ANY,
    ) {
        let bk = BenedictKelley {
            viscosity: eta,
            roughness: sa_um * 1e-6,
            roughness_unit: if unit { RoughnessUnit::MicroInch } else { RoughnessUnit::Micrometre },
            mu_max,
            sliding_velocity_min: 1e-3,
        };
        let mu = bk.coefficient(f_e, vs, vc);
        prop_assert!((0.0..=mu_max).contains(&mu), "mu = {}", mu);
    }

    #[test]
    fn friction_falls_with_sliding_velocity(vs in 1e-3f64..10.0, factor in 1.0f64..10.0) {
        let bk = default_friction();
        prop_assert!(bk.coefficient(1e4, vs * factor, 2.0) <= bk.coefficient(1e4, vs, 2.0));
    }
}
