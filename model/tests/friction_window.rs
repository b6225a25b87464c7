//! `options.friction_window` (MODEL.md §4.9, A19): which pair the tracked pair of eqs (39)–(43) is. `pair_entry`
//! (the default) follows the pair that entered last, s ∈ [s_A, s_A + p_b); `pitch_centred` the pair nearest the
//! pitch point, s ∈ [s_P − p_b/2, s_P + p_b/2). Read off the rows of the mesh tables against the geometry of
//! MODEL.md §3 and off the right-hand side.

use geartrain::dynamics::{FourPlanetModel, Inputs};
use geartrain::params::{FrictionModel, FrictionWindow, GearTrainParams, MESH_NAMES, ThermalMode};
use geartrain::solver::System;
use geartrain::tables::{MeshId, TrainTables, build_tables};
use nalgebra::SVector;
use std::sync::Arc;
#[path = "common/valid.rs"]
mod valid_params;
use valid_params::valid;

const PHASE: usize = 20;

fn with_window(window: FrictionWindow) -> GearTrainParams {
    let mut p = GearTrainParams::default();
    p.options.friction_window = window;
    p
}

fn tables(p: &GearTrainParams) -> Arc<TrainTables> {
    build_tables(&valid(p)).unwrap()
}

/// Fraction of the rows of one cycle where λ = +1 (approach) and the number of sign changes of λ around the cycle.
fn approach_share_and_flips(t: &TrainTables, id: MeshId) -> (f64, usize) {
    let rows = t.mesh(id).rows();
    let approach = rows.iter().filter(|r| r.lambda > 0.0).count() as f64 / rows.len() as f64;
    let flips = (0..rows.len())
        .filter(|&i| rows[i].lambda * rows[(i + 1) % rows.len()].lambda < 0.0)
        .count();
    (approach, flips)
}

#[test]
fn pair_entry_is_the_default_and_tracks_the_newest_pair() {
    let p = GearTrainParams::default();
    assert_eq!(p.options.friction_window, FrictionWindow::PairEntry);
    let t = tables(&p);
    let v = valid(&p);
    for (j, mesh) in v.geometry().meshes().into_iter().enumerate() {
        let table = &t.meshes[j];
        assert_eq!(table.window_phase, 0.0, "{}", MESH_NAMES[j]);
        for (k, row) in table.rows().iter().enumerate() {
            let s = mesh.s_start + table.phase_of_row(k) * mesh.base_pitch;
            assert!(
                (row.arm_driver - s).abs() < 1e-12,
                "{} row {k}: L = {} vs s_A + φ p_b = {s}",
                MESH_NAMES[j],
                row.arm_driver
            );
        }
    }
    // MODEL.md §3: on stage I (s_A 3.337, s_P 7.439, p_b 4.428 mm) the newest pair is in approach for
    // (s_P − s_A) / p_b = 0.926 of a cycle; on r–p (ρ_p from 2.964, pitch 6.156, p_b 2.952 mm) it never reaches
    // the pitch point, so λ = +1 in every row.
    let (share_i, flips_i) = approach_share_and_flips(&t, MeshId::I);
    assert!(
        (share_i - (7.439 - 3.337) / 4.428).abs() < 0.005,
        "{share_i}"
    );
    assert_eq!(flips_i, 2);
    assert_eq!(approach_share_and_flips(&t, MeshId::RingPlanet), (1.0, 0));
}

#[test]
fn pitch_centred_tracks_the_pair_nearest_the_pitch_point() {
    let p = with_window(FrictionWindow::PitchCentred);
    let t = tables(&p);
    let v = valid(&p);
    let n = p.options.points_per_cycle as f64;
    for (j, mesh) in v.geometry().meshes().into_iter().enumerate() {
        let table = &t.meshes[j];
        let (lo, hi) = (
            mesh.s_pitch - 0.5 * mesh.base_pitch,
            mesh.s_pitch + 0.5 * mesh.base_pitch,
        );
        // On all four meshes of the paper the window lies on the path of contact.
        assert!(mesh.s_start <= lo && hi <= mesh.s_end, "{}", MESH_NAMES[j]);
        for (k, row) in table.rows().iter().enumerate() {
            let s = row.arm_driver;
            assert!(
                s >= lo - 1e-12 && s < hi,
                "{} row {k}: L = {s}",
                MESH_NAMES[j]
            );
            // It is one of the pairs of the row, s_A + (φ + m) p_b.
            let m = (s - mesh.s_start) / mesh.base_pitch - table.phase_of_row(k);
            assert!(
                (m - m.round()).abs() < 1e-9,
                "{} row {k}: m = {m}",
                MESH_NAMES[j]
            );
            assert_eq!(
                row.lambda,
                tribology_sign(s, mesh.s_pitch),
                "{} row {k}",
                MESH_NAMES[j]
            );
        }
        // λ = +1 over the first half of the window, −1 over the second: two flips per cycle, half the rows each.
        let (share, flips) = approach_share_and_flips(&t, MeshId::ALL[j]);
        assert!((share - 0.5).abs() <= 1.0 / n, "{}: {share}", MESH_NAMES[j]);
        assert_eq!(flips, 2, "{}", MESH_NAMES[j]);
        let expected_window =
            ((mesh.s_pitch - mesh.s_start) / mesh.base_pitch + 0.5).rem_euclid(1.0);
        assert!((table.window_phase - expected_window).abs() < 1e-12);
    }
}

fn tribology_sign(s: f64, pitch: f64) -> f64 {
    geartrain::tribology::friction_direction(s, pitch)
}

/// The window picks a pair for the friction columns only: stiffness, flash temperature and the fit of eq. (38)
/// are the same; μ, λ and the arms differ.
#[test]
fn the_window_changes_only_the_friction_columns() {
    let (a, b) = (
        tables(&GearTrainParams::default()),
        tables(&with_window(FrictionWindow::PitchCentred)),
    );
    for j in 0..4 {
        let (x, y) = (&a.meshes[j], &b.meshes[j]);
        assert_eq!((x.k_avg, x.k_amp, x.k_phase), (y.k_avg, y.k_amp, y.k_phase));
        let mut arms_differ = 0;
        for (r, s) in x.rows().iter().zip(y.rows()) {
            assert_eq!((r.k_sum, r.k_t, r.t_flash), (s.k_sum, s.k_t, s.t_flash));
            arms_differ += usize::from(r.arm_driver != s.arm_driver);
        }
        assert!(
            arms_differ > x.rows().len() / 4,
            "{}: {arms_differ}",
            MESH_NAMES[j]
        );
    }
    assert_eq!(a.derived, b.derived);
}

fn model(params: &GearTrainParams) -> FourPlanetModel {
    let v = valid(params);
    let mut m = FourPlanetModel::new(&v, build_tables(&v).unwrap()).unwrap();
    let torques = *m.inputs();
    m.set_inputs(Inputs {
        omega: 0.9,
        ..torques
    })
    .unwrap();
    m
}

fn rhs_at(m: &FourPlanetModel, phi: f64) -> SVector<f64, 21> {
    let mut y = SVector::<f64, 21>::zeros();
    y[PHASE] = phi;
    y[0] = 3.0; // the stage-I teeth in contact, past the backlash
    let mut dy = SVector::zeros();
    m.rhs(0.0, &y, &mut dy);
    dy
}

/// Without friction the two windows give the same right-hand side bit for bit; with friction they differ where
/// the tracked pairs differ (on stage I everywhere in φ ∈ (0.05, 0.4)).
#[test]
fn the_window_reaches_the_dynamics_through_the_friction_only() {
    let mut off = GearTrainParams::default();
    off.options.thermal_mode = ThermalMode::Off;
    off.options.friction = FrictionModel::Off;
    let mut off_centred = off.clone();
    off_centred.options.friction_window = FrictionWindow::PitchCentred;
    let (on, on_centred) = (
        model(&GearTrainParams::default()),
        model(&with_window(FrictionWindow::PitchCentred)),
    );
    let (off, off_centred) = (model(&off), model(&off_centred));
    for i in 0..200 {
        let phi = i as f64 / 200.0 * 3.0;
        assert_eq!(rhs_at(&off, phi), rhs_at(&off_centred, phi), "φ = {phi}");
    }
    for phi in [0.1, 0.2, 0.3] {
        let (a, b) = (rhs_at(&on, phi), rhs_at(&on_centred, phi));
        assert!(
            (a[10] - b[10]).abs() > 1e-9 * a[10].abs(),
            "φ = {phi}: {} {}",
            a[10],
            b[10]
        );
    }
}

#[test]
fn the_window_has_one_name_in_parameter_files() {
    let p =
        GearTrainParams::from_toml_str("[options]\nfriction_window = \"pitch_centred\"\n").unwrap();
    assert_eq!(p.options.friction_window, FrictionWindow::PitchCentred);
    let e = GearTrainParams::from_toml_str("[options]\nfriction_window = \"centre\"\n")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("pair_entry") && e.contains("pitch_centred"),
        "{e}"
    );
}
