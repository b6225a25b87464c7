//! Parameter defaults (MODEL.md §2), file round trips and the table of invalid parameter sets.

use geartrain::params::{
    Crack, FoundationConvention, FrictionModel, GearTrainParams, ParamError, RoughnessUnit,
    ThermalMode,
};
#[path = "common/valid.rs"]
mod valid_params;
use geartrain::valid::ValidParams;
use valid_params::valid;

#[path = "common/numbers.rs"]
mod numbers;
use numbers::rel;

#[test]
fn defaults_are_table_1() {
    let p = GearTrainParams::default();
    valid(&p);
    let g = &p.gears;
    // MODEL.md §2.1 Table 1: tooth numbers, modules [m], widths [m], shaft radii [m], masses [kg], inertias.
    let teeth: Vec<u32> = g.named().iter().map(|(_, x)| x.teeth).collect();
    assert_eq!(teeth, [29, 100, 36, 90, 28, 36, 100]);
    assert_eq!(g.i1.module, 1.5e-3);
    assert_eq!(g.sun.module, 1.0e-3);
    assert_eq!(g.i2.face_width, 30e-3);
    assert_eq!(g.ring.face_width, 20e-3);
    assert_eq!(g.i2.bore_radius, 10e-3);
    assert_eq!(g.ii2.bore_radius, 15e-3);
    assert_eq!(g.i2.mass, 1.2245);
    assert_eq!(g.planet.mass, 0.0346);
    assert_eq!(g.i1.inertia, Some(0.056));
    assert_eq!(g.ii2.inertia, Some(0.01));
    assert_eq!(g.planets, 4);
    assert_eq!(p.material.elastic_modulus, 206e9);
    assert_eq!(p.material.expansion_coefficient, 1.16e-5);
    // MODEL.md §2.2 operating data.
    assert_eq!(p.operating.input_torque, 6.5);
    assert_eq!(p.operating.output_torque, 265.0);
    assert_eq!(p.operating.half_backlash, [5e-6, 5e-6, 2e-6, 2e-6]);
    assert_eq!(p.operating.te_amplitude, [2e-6; 4]);
    assert_eq!(p.lubricant.flash_coefficient, 0.83);
    assert_eq!(p.lubricant.half_width_coefficient, 1.128);
    // MODEL.md §2.3 / §8 defaults.
    assert_eq!(p.options.thermal_mode, ThermalMode::M1);
    assert_eq!(p.options.foundation, FoundationConvention::Paper);
    assert_eq!(p.options.friction, FrictionModel::BenedictKelley);
    assert_eq!(p.lubricant.roughness_unit, RoughnessUnit::MicroInch);
    assert!(p.crack.is_none());
}

#[test]
fn computed_base_radii_and_planetary_inertias() {
    let p = GearTrainParams::default();
    let g = &p.gears;
    let a = g.pressure_angle;
    // MODEL.md §2.1 "Base radius, computed m z cos 20°/2" [mm].
    for (gear, expected_mm) in [
        (&g.i1, 20.438),
        (&g.i2, 70.477),
        (&g.ii1, 25.372),
        (&g.ii2, 63.429),
        (&g.sun, 13.156),
        (&g.planet, 16.914),
        (&g.ring, 46.985),
    ] {
        assert!(
            (gear.base_radius(a) * 1e3 - expected_mm).abs() < 6e-4,
            "{expected_mm}"
        );
    }
    // MODEL.md §2.1 / A7: J_s = ½ m_s r_bs² = 3.55e-6, J_p = 4.95e-6, J_c ≈ 4.6e-4 kg m².
    assert!(rel(g.sun_inertia(), 3.55e-6) < 2e-3);
    assert!(rel(g.planet_inertia(), 4.95e-6) < 2e-3);
    assert!(rel(g.carrier_inertia(), 4.6e-4) < 1e-2);
    // MODEL.md §4.7: r_bc = 30.070 mm.
    assert!((g.carrier_base_radius() * 1e3 - 30.070).abs() < 1e-3);
    // MODEL.md §6: i_tot = 39.41; A10: T_in i_tot = 256.2 N m.
    assert!(rel(p.total_ratio(), 39.41) < 1e-3);
    let mut q = p.clone();
    q.options.tout_consistent = true;
    assert!((q.effective_output_torque() - 256.2).abs() < 0.1);
}

fn temp_path(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("geartrain-params-{}-{name}", std::process::id()))
}

#[test]
fn toml_and_json_round_trip() {
    let mut p = GearTrainParams::default();
    p.crack = Some(Crack::from_mm_deg(1.0, 70.0));
    p.options.friction = FrictionModel::Constant(0.06);
    p.options.thermal_mode = ThermalMode::M2;
    p.gears.sun.inertia = Some(4e-6);
    for ext in ["toml", "json"] {
        let path = temp_path(&format!("rt.{ext}"));
        p.save(&path).expect("save");
        let back = GearTrainParams::load(&path).expect("load");
        std::fs::remove_file(&path).ok();
        assert_eq!(back, p, "{ext} round trip");
    }
}

#[test]
fn partial_file_takes_defaults_and_unknown_fields_are_rejected() {
    let path = temp_path("partial.toml");
    std::fs::write(
        &path,
        "[operating]\ninput_torque = 10.0\n[options]\nfoundation = \"sainsot\"\n[gears.i1]\nbore_radius = 0.006\n",
    )
    .unwrap();
    let p = GearTrainParams::load(&path).expect("partial file");
    // A partial gear table keeps the other fields of that gear.
    assert_eq!(p.gears.i1.bore_radius, 0.006);
    assert_eq!(p.gears.i1.teeth, 29);
    assert_eq!(p.gears.i1.inertia, Some(0.056));
    assert_eq!(p.operating.input_torque, 10.0);
    assert_eq!(p.operating.output_torque, 265.0);
    assert_eq!(p.options.foundation, FoundationConvention::Sainsot);
    let json = temp_path("partial.json");
    std::fs::write(
        &json,
        r#"{"crack": {"length": 0.001, "angle": 1.2217304763960306}}"#,
    )
    .unwrap();
    let p = GearTrainParams::load(&json).expect("partial JSON");
    std::fs::remove_file(&json).ok();
    assert_eq!(
        p.crack,
        Some(Crack {
            length: 0.001,
            angle: 1.2217304763960306
        })
    );
    assert_eq!(p.gears, GearTrainParams::default().gears);
    std::fs::write(&path, "[operating]\ninput_torqe = 10.0\n").unwrap();
    let err = GearTrainParams::load(&path).unwrap_err();
    std::fs::remove_file(&path).ok();
    assert!(matches!(err, ParamError::Parse { .. }), "{err}");
    assert!(err.to_string().contains("input_torqe"), "{err}");
    let err = GearTrainParams::load(temp_path("x.yaml")).unwrap_err();
    assert!(
        matches!(
            err,
            ParamError::Io { .. } | ParamError::UnknownFormat { .. }
        ),
        "{err}"
    );
    let err = GearTrainParams::default()
        .save(temp_path("x.yaml"))
        .unwrap_err();
    assert!(matches!(err, ParamError::UnknownFormat { .. }), "{err}");
}

#[test]
fn non_finite_toml_literals_name_the_parameter_value_and_range() {
    // TOML has `nan` and `inf` literals: they must reach check_fields(), not fail as an anonymous type error
    let cases: [(&str, &str, &[&str]); 4] = [
        (
            "[operating]\ninput_torque = nan\n",
            "operating.input_torque",
            &["= NaN", "(0, 1e5)"],
        ),
        (
            "[gears.i2]\nface_width = inf\n",
            "gears.i2.face_width",
            &["= inf", "(0, 1)"],
        ),
        (
            "[operating]\nhalf_backlash = [5e-6, -inf, 2e-6, 2e-6]\n",
            "operating.half_backlash[1] (II)",
            &["= -inf", "(0, 1e-3)"],
        ),
        (
            "[lubricant]\nmu_max = -nan\n",
            "lubricant.mu_max",
            &["NaN", "[0, 1]"],
        ),
    ];
    let path = temp_path("nonfinite.toml");
    for (text, key, words) in cases {
        std::fs::write(&path, text).unwrap();
        let err = GearTrainParams::load(&path).unwrap_err();
        assert!(
            matches!(&err, ParamError::NotFinite { name, .. } if name == key),
            "{text}: {err:?}"
        );
        let message = err.to_string();
        assert!(message.contains(&format!("`{key}`")), "{message}");
        for w in words {
            assert!(message.contains(w), "{text}: `{message}` lacks `{w}`");
        }
    }
    // a non-finite value where an integer belongs is a parse error that still names the key
    std::fs::write(&path, "[gears.i1]\nteeth = nan\n").unwrap();
    let err = GearTrainParams::load(&path).unwrap_err();
    std::fs::remove_file(&path).ok();
    assert!(matches!(err, ParamError::Parse { .. }), "{err}");
    assert!(err.to_string().contains("gears.i1.teeth"), "{err}");
}

/// One invalid parameter set and the words its error message must contain.
struct BadCase {
    what: &'static str,
    edit: fn(&mut GearTrainParams),
    must_contain: &'static [&'static str],
}

#[test]
fn invalid_parameter_sets_give_their_own_error() {
    let cases = [
        BadCase {
            what: "negative module",
            edit: |p| p.gears.i1.module = -1.5e-3,
            must_contain: &["gears.i1.module", "-0.0015", "(0, 1)"],
        },
        BadCase {
            what: "zero module",
            edit: |p| p.gears.ii2.module = 0.0,
            must_contain: &["gears.ii2.module", "(0, 1)"],
        },
        BadCase {
            what: "zero teeth",
            edit: |p| p.gears.planet.teeth = 0,
            must_contain: &["gears.planet.teeth", "= 0", "[1, 10000]"],
        },
        BadCase {
            what: "NaN width",
            edit: |p| p.gears.i2.face_width = f64::NAN,
            must_contain: &["gears.i2.face_width", "NaN", "not a finite", "(0, 1)"],
        },
        BadCase {
            what: "NaN elastic modulus",
            edit: |p| p.material.elastic_modulus = f64::NAN,
            must_contain: &["material.elastic_modulus", "NaN"],
        },
        BadCase {
            what: "NaN torque",
            edit: |p| p.operating.input_torque = f64::NAN,
            must_contain: &["operating.input_torque", "NaN"],
        },
        BadCase {
            what: "infinite backlash",
            edit: |p| p.operating.half_backlash[2] = f64::INFINITY,
            must_contain: &["operating.half_backlash[2]", "inf"],
        },
        BadCase {
            what: "NaN viscosity",
            edit: |p| p.lubricant.viscosity = f64::NAN,
            must_contain: &["lubricant.viscosity", "NaN"],
        },
        BadCase {
            what: "NaN kappa",
            edit: |p| p.options.kappa_th = f64::NAN,
            must_contain: &["options.kappa_th", "NaN"],
        },
        BadCase {
            what: "NaN inertia",
            edit: |p| p.gears.sun.inertia = Some(f64::NAN),
            must_contain: &["gears.sun.inertia", "NaN"],
        },
        BadCase {
            what: "NaN crack length",
            edit: |p| {
                p.crack = Some(Crack {
                    length: f64::NAN,
                    angle: 1.2,
                })
            },
            must_contain: &["crack.length", "NaN"],
        },
        BadCase {
            what: "crack angle 0",
            edit: |p| p.crack = Some(Crack::from_mm_deg(1.0, 0.0)),
            must_contain: &["crack.angle", "(0, π/2)"],
        },
        BadCase {
            what: "crack angle 90°",
            edit: |p| p.crack = Some(Crack::from_mm_deg(1.0, 90.0)),
            must_contain: &["crack.angle", "1.5707963267948966"],
        },
        BadCase {
            what: "crack angle negative",
            edit: |p| p.crack = Some(Crack::from_mm_deg(1.0, -10.0)),
            must_contain: &["crack.angle"],
        },
        BadCase {
            what: "crack past centre line",
            edit: |p| p.crack = Some(Crack::from_mm_deg(1.6, 70.0)),
            must_contain: &["crack.length", "0.0016", "centre line", "q_max", "70.000°"],
        },
        BadCase {
            what: "negative crack",
            edit: |p| p.crack = Some(Crack::from_mm_deg(-0.1, 70.0)),
            must_contain: &["crack.length", "[0, 1)"],
        },
        BadCase {
            what: "bore at the root circle",
            edit: |p| p.gears.i1.bore_radius = 0.02,
            must_contain: &["gears.i1.bore_radius", "0.02", "root radius", "0.01987"],
        },
        BadCase {
            what: "zero bore",
            edit: |p| p.gears.sun.bore_radius = 0.0,
            must_contain: &["gears.sun.bore_radius", "(0, inf)"],
        },
        BadCase {
            what: "ring teeth",
            edit: |p| p.gears.ring.teeth = 99,
            must_contain: &["gears.ring.teeth", "99", "28 + 2 × 36 = 100"],
        },
        BadCase {
            what: "module mismatch",
            edit: |p| p.gears.i2.module = 2e-3,
            must_contain: &["gears.i1.module", "gears.i2.module"],
        },
        BadCase {
            what: "Poisson ratio",
            edit: |p| p.material.poisson_ratio = 0.5,
            must_contain: &["material.poisson_ratio", "[0, 0.5)"],
        },
        BadCase {
            what: "points per cycle",
            edit: |p| p.options.points_per_cycle = 100,
            must_contain: &["options.points_per_cycle", "100", "[400, 100000]"],
        },
        BadCase {
            what: "constant friction",
            edit: |p| p.options.friction = FrictionModel::Constant(1.5),
            must_contain: &["options.friction.constant", "1.5"],
        },
        BadCase {
            what: "planet count",
            edit: |p| p.gears.planets = 3,
            must_contain: &["gears.planets", "= 3", "128"],
        },
        BadCase {
            what: "zero mass",
            edit: |p| p.gears.i2.mass = 0.0,
            must_contain: &["gears.i2.mass"],
        },
        BadCase {
            what: "pressure angle",
            edit: |p| p.gears.pressure_angle = 1.0,
            must_contain: &["gears.pressure_angle", "= 1"],
        },
        BadCase {
            what: "too few teeth (interference)",
            edit: |p| {
                p.gears.i1.teeth = 8;
                p.gears.i1.bore_radius = 1e-3;
            },
            must_contain: &["mesh I", "s_A"],
        },
        BadCase {
            what: "damping ratio",
            edit: |p| p.operating.damping_ratio = -0.1,
            must_contain: &["operating.damping_ratio", "[0, 1]"],
        },
    ];
    let mut messages = Vec::new();
    for case in &cases {
        let mut p = GearTrainParams::default();
        (case.edit)(&mut p);
        let result = std::panic::catch_unwind(|| ValidParams::new(p.clone()));
        let result = result.unwrap_or_else(|_| panic!("{}: ValidParams::new panicked", case.what));
        let err = result.expect_err(case.what);
        let text = err.to_string();
        for word in case.must_contain {
            assert!(
                text.contains(word),
                "{}: `{text}` lacks `{word}`",
                case.what
            );
        }
        messages.push(text);
    }
    let mut unique = messages.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(
        unique.len(),
        messages.len(),
        "every invalid set has its own message: {messages:#?}"
    );
}

#[test]
fn crack_error_states_the_largest_admissible_length() {
    // MODEL.md §4.3: r_b sin α_2 = 1.4105 mm for I1, so q_max = 1.4105 / sin 70° = 1.50104 mm.
    let mut p = GearTrainParams::default();
    p.crack = Some(Crack::from_mm_deg(1.51, 70.0));
    let Err(ParamError::CrackPastCentreLine { q_max, .. }) = ValidParams::new(p.clone()) else {
        panic!("expected a crack error")
    };
    assert!(
        (q_max * 1e3 - 1.4105 / 70f64.to_radians().sin()).abs() < 1e-3,
        "{q_max}"
    );
    p.crack = Some(Crack {
        length: q_max * (1.0 - 1e-9),
        angle: 70f64.to_radians(),
    });
    ValidParams::new(p.clone()).expect("q just below q_max is admissible");
    // The paper's q = 1.5 mm is admissible (h_c ≈ 0.001 mm).
    p.crack = Some(Crack::from_mm_deg(1.5, 70.0));
    ValidParams::new(p).expect("q = 1.5 mm");
}

mod robustness {
    use geartrain::params::{Crack, GearTrainParams};
    use geartrain::stiffness::TrainStiffness;
    use geartrain::valid::ValidParams;
    use proptest::prelude::*;
    use proptest::test_runner::TestRunner;
    use std::sync::atomic::{AtomicUsize, Ordering};

    const CASES: u32 = 256;

    /// Arbitrary (also absurd) values never panic: validation either rejects them with an error or the stiffness
    /// model built from them is finite and positive. At least a tenth of the cases must pass validation, so that
    /// the second half is exercised (about a fifth do with these ranges).
    #[test]
    fn arbitrary_parameters_never_panic() {
        let gears = (
            0u32..80,
            0u32..200,
            prop_oneof![1 => 0u32..60, 2 => Just(28u32)],
            prop_oneof![1 => 0u32..60, 2 => Just(36u32)],
        );
        let form = (
            prop_oneof![1 => Just(f64::NAN), 1 => -1e-3..0.2f64, 6 => 0.5e-3..5e-3f64],
            prop_oneof![1 => -1e-3..0.05f64, 4 => 1e-3..8e-3f64],
            prop_oneof![1 => -5.0f64..60.0, 4 => 14.0f64..28.0],
            prop_oneof![1 => 0.5f64..2.0, 4 => 1.1f64..1.4],
        );
        let crack = (
            prop_oneof![1 => -0.5f64..3.0, 2 => 0.0f64..1.4],
            prop_oneof![1 => -10.0f64..100.0, 2 => 70.0f64..89.0],
            -30.0f64..30.0,
        );
        let accepted = AtomicUsize::new(0);
        let mut runner = TestRunner::new(ProptestConfig::with_cases(CASES));
        let result = runner.run(
            &(gears, form, crack),
            |((z1, z2, zs, zp), (module, bore, pressure_deg, dedendum), (q_mm, nu_deg, phase))| {
                let mut p = GearTrainParams::default();
                p.gears.i1.teeth = z1;
                p.gears.i2.teeth = z2;
                p.gears.sun.teeth = zs;
                p.gears.planet.teeth = zp;
                p.gears.ring.teeth = zs + 2 * zp;
                p.gears.i1.module = module;
                p.gears.i2.module = module;
                p.gears.i1.bore_radius = bore;
                p.gears.pressure_angle = pressure_deg.to_radians();
                p.gears.dedendum_coefficient = dedendum;
                p.crack = Some(Crack::from_mm_deg(q_mm, nu_deg));
                let outcome = std::panic::catch_unwind(|| {
                    ValidParams::new(p.clone())
                        .and_then(|p| TrainStiffness::new(&p))
                        .map(|t| t.meshes().map(|m| m.mesh_stiffness(phase)))
                });
                prop_assert!(outcome.is_ok(), "panicked for {:?}", p.gears);
                if let Ok(Ok(k)) = outcome {
                    accepted.fetch_add(1, Ordering::Relaxed);
                    for v in k {
                        prop_assert!(v.is_finite() && v > 0.0, "k = {} for {:?}", v, p.gears);
                    }
                }
                Ok(())
            },
        );
        result.unwrap();
        let accepted = accepted.into_inner();
        eprintln!("{accepted} of {CASES} arbitrary parameter sets passed validation");
        assert!(
            accepted >= CASES as usize / 10,
            "only {accepted} of {CASES} cases passed validation"
        );
    }
}

/// The Boolean `flash` beside a thermal mode (the experiment command and the FMU): off always gives no flash, on
/// keeps a flash mode and turns "off" into the default M1.
#[test]
fn flash_switch_over_a_thermal_mode() {
    use geartrain::params::ThermalMode::{M1, M2, M3, Off};
    let on = [(Off, M1), (M1, M1), (M2, M2), (M3, M3)];
    for (mode, expected) in on {
        assert_eq!(mode.with_flash(true), expected, "{mode:?} on");
        assert_eq!(mode.with_flash(false), Off, "{mode:?} off");
    }
}
