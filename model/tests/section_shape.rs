//! The second labelling (`analysis::section_shape`, MODEL.md §13) on constructed point sets whose look is known:
//! one fixed point, a period-2 orbit, a ring (quasi-periodic), two rings (2T-quasi-periodic), a filled 2-D cloud
//! and a sparse cloud (scattered); the thresholds at their edges.

use geartrain::analysis::classify::RegimeFamily;
use geartrain::analysis::section_shape::{
    SHAPE_LINK_DISTANCE, SHAPE_MAX_CURVES, SHAPE_POINT_RADIUS, SHAPE_THICKNESS, SHAPE_WIDE,
    VisualRegime, amplitude_about, section_shape,
};
use geartrain::math;
use std::f64::consts::TAU;

/// Deterministic uniform numbers in [0, 1) (a 64-bit linear congruential generator, Knuth's MMIX constants).
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The points `centre` + `jitter` × (uniform in [−1, 1]²), `n` of them.
fn jittered(centre: [f64; 2], jitter: f64, n: usize, random: &mut Uniform) -> Vec<[f64; 2]> {
    (0..n)
        .map(|_| {
            [
                centre[0] + jitter * (2.0 * random.next() - 1.0),
                centre[1] + jitter * (2.0 * random.next() - 1.0),
            ]
        })
        .collect()
}

/// `n` points on the circle of `radius` about `centre`, at the irrational rotation of a quasi-periodic section.
fn ring(centre: [f64; 2], radius: f64, n: usize) -> Vec<[f64; 2]> {
    let rotation = (5f64.sqrt() - 1.0) / 2.0;
    (0..n)
        .map(|k| {
            let angle = TAU * (k as f64 * rotation).fract();
            [
                centre[0] + radius * math::cos(angle),
                centre[1] + radius * math::sin(angle),
            ]
        })
        .collect()
}

/// `n` points uniform in the disc of `radius` about `centre`.
fn disc(centre: [f64; 2], radius: f64, n: usize, random: &mut Uniform) -> Vec<[f64; 2]> {
    (0..n)
        .map(|_| {
            let r = radius * random.next().sqrt();
            let angle = TAU * random.next();
            [
                centre[0] + r * math::cos(angle),
                centre[1] + r * math::sin(angle),
            ]
        })
        .collect()
}

/// The static equilibrium of the constructed sections; the amplitude is measured about it.
const EQUILIBRIUM: [f64; 2] = [0.0, 0.0];

fn label(points: &[[f64; 2]]) -> (VisualRegime, usize, f64, f64) {
    let shape = section_shape(points, amplitude_about(points, EQUILIBRIUM)).expect("a shape");
    (shape.label, shape.clusters, shape.spread, shape.thickness)
}

#[test]
fn one_fixed_point_is_one_dot() {
    let mut random = Uniform(1);
    // 400 samples of a locked periodic-1 response: distinct values within 1e-4 of the amplitude
    let points = jittered([1.0, 0.5], 1e-4, 400, &mut random);
    let (label, clusters, spread, _) = label(&points);
    assert_eq!(label, VisualRegime::Dots(1));
    assert_eq!(clusters, 1);
    assert!(spread < 1e-3, "spread {spread}");
    assert_eq!(label.to_string(), "periodic-1");
    assert_eq!(label.family(), Some(RegimeFamily::Periodic));
}

#[test]
fn a_period_two_orbit_is_two_dots() {
    let mut random = Uniform(2);
    let (a, b) = (
        jittered([1.0, 0.4], 1e-4, 200, &mut random),
        jittered([-0.6, -0.9], 1e-4, 200, &mut random),
    );
    let points: Vec<[f64; 2]> = a.iter().zip(&b).flat_map(|(p, q)| [*p, *q]).collect();
    let (label, clusters, spread, _) = label(&points);
    assert_eq!(label, VisualRegime::Dots(2));
    assert_eq!(clusters, 2);
    // half the distance between the dots over the amplitude: a wide set of two compact clusters
    assert!(spread > 0.5, "spread {spread}");
    assert_eq!(label.to_string(), "periodic-2");
}

#[test]
fn a_ring_is_quasi_periodic() {
    let points = ring([0.8, 0.2], 0.3, 400);
    let (label, clusters, spread, thickness) = label(&points);
    assert_eq!(label, VisualRegime::Curves(1));
    assert_eq!(clusters, 1);
    assert!(thickness < 0.01, "thickness {thickness}");
    assert!(spread > SHAPE_POINT_RADIUS, "spread {spread}");
    assert_eq!(label.to_string(), "quasi-periodic");
    assert_eq!(label.family(), Some(RegimeFamily::QuasiPeriodic));
}

#[test]
fn two_alternating_rings_are_two_t_quasi_periodic() {
    let (a, b) = (ring([1.0, 0.0], 0.15, 200), ring([-1.0, 0.2], 0.15, 200));
    let points: Vec<[f64; 2]> = a.iter().zip(&b).flat_map(|(p, q)| [*p, *q]).collect();
    let (label, clusters, _, _) = label(&points);
    assert_eq!(label, VisualRegime::Curves(2));
    assert_eq!(clusters, 2);
    assert_eq!(label.to_string(), "2T-quasi-periodic");
    assert_eq!(label.family(), Some(RegimeFamily::TwoTQuasiPeriodic));
}

#[test]
fn a_filled_cloud_is_scattered() {
    let mut random = Uniform(3);
    let points = disc([0.9, 0.1], 0.4, 400, &mut random);
    let (label, _, spread, thickness) = label(&points);
    assert_eq!(label, VisualRegime::Scattered);
    assert!(thickness > SHAPE_THICKNESS, "thickness {thickness}");
    assert!(spread > 0.2, "spread {spread}");
    assert_eq!(label.to_string(), "scattered");
    assert_eq!(label.family(), Some(RegimeFamily::Chaotic));
}

#[test]
fn a_sparse_cloud_of_islands_is_scattered() {
    let mut random = Uniform(4);
    // 60 points in a disc of radius 1: their neighbours lie further apart than the link distance
    let points = disc([0.0, 1.5], 1.0, 60, &mut random);
    let shape = section_shape(&points, amplitude_about(&points, EQUILIBRIUM)).unwrap();
    assert!(shape.clusters > SHAPE_MAX_CURVES, "{shape:?}");
    assert!(shape.spread > SHAPE_WIDE, "{shape:?}");
    assert_eq!(shape.label, VisualRegime::Scattered);
}

#[test]
fn three_wide_bands_are_scattered() {
    // three rings far apart: the paper names one or two curves, not three
    let points: Vec<[f64; 2]> = [[1.0, 0.0], [-0.5, 0.9], [-0.5, -0.9]]
        .iter()
        .flat_map(|&c| ring(c, 0.1, 100))
        .collect();
    let shape = section_shape(&points, amplitude_about(&points, EQUILIBRIUM)).unwrap();
    assert_eq!(shape.clusters, 3);
    assert_eq!(shape.label, VisualRegime::Scattered);
}

#[test]
fn a_small_filled_blob_is_compact_and_left_to_the_classifier() {
    let mut random = Uniform(5);
    // the look of a locked response of the gear train: 400 points filling a blob of 0.1 A about the orbit
    let points = disc([1.0, 0.0], 0.1, 400, &mut random);
    let shape = section_shape(&points, amplitude_about(&points, EQUILIBRIUM)).unwrap();
    assert!(
        shape.spread <= SHAPE_WIDE && shape.cluster_radius > SHAPE_POINT_RADIUS,
        "{shape:?}"
    );
    assert!(shape.thickness > SHAPE_THICKNESS, "{shape:?}");
    assert_eq!(shape.label, VisualRegime::Compact);
    assert_eq!(shape.label.family(), None);
    assert_eq!(shape.label.to_string(), "compact");
}

#[test]
fn the_link_distance_decides_what_is_one_cluster() {
    // two dots apart by just under and just over the link distance (amplitude 1 exactly: points at ±1 on x)
    for (gap, clusters) in [
        (0.9 * SHAPE_LINK_DISTANCE, 1),
        (1.1 * SHAPE_LINK_DISTANCE, 2),
    ] {
        let points = [[1.0, 0.0], [1.0 - gap, 0.0]];
        let shape = section_shape(&points, 1.0).unwrap();
        assert_eq!(shape.clusters, clusters, "gap {gap}");
    }
    // two dots further apart than the link distance, each compact
    let shape = section_shape(&[[1.0, 0.0], [-1.0, 0.0]], 1.0).unwrap();
    assert_eq!(shape.label, VisualRegime::Dots(2));
    assert_eq!(shape.cluster_radius, 0.0);
}

#[test]
fn no_points_or_no_amplitude_gives_no_shape() {
    assert_eq!(section_shape(&[], 1.0), None);
    assert_eq!(section_shape(&[[1.0, 0.0]], 0.0), None);
    assert_eq!(section_shape(&[[1.0, 0.0]], f64::NAN), None);
    assert_eq!(section_shape(&[[f64::INFINITY, 0.0]], 1.0), None);
}
