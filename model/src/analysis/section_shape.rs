//! The second labelling of a Poincaré section: what a reader of the paper sees in the map (MODEL.md §13, "the
//! shape of the section"). The paper classifies by eye, so this label looks only at the geometry of the points,
//! never at the Lyapunov exponent or the locked test: the spread of the points and the number of their clusters,
//! both relative to the vibration amplitude, and whether the points lie on curves or fill an area.
//!
//! In this order:
//! * clusters: the connected groups of points when two points closer than [`SHAPE_LINK_DISTANCE`] belong to one
//!   group (single linkage);
//! * every cluster within [`SHAPE_POINT_RADIUS`] of its centroid: `n` dots, "periodic-n";
//! * a spread up to [`SHAPE_WIDE`]: "compact", a small blob that at the amplitude's scale shows neither dots nor
//!   a ring nor a cloud (the comparison keeps the classifier's family for it);
//! * wide, with more clusters than [`SHAPE_MAX_CURVES`], or one cluster that fills an area (local thickness above
//!   [`SHAPE_THICKNESS`]): "scattered", a wide unstructured cloud, whatever the exponent says;
//! * otherwise one curve "quasi-periodic", two "2T-quasi-periodic".

use super::classify::RegimeFamily;
use serde::{Serialize, Serializer};
use std::fmt;

/// A cluster whose RMS distance from its centroid is below this fraction of the amplitude reads as a dot.
pub const SHAPE_POINT_RADIUS: f64 = 0.02;
/// Two points closer than this fraction of the amplitude belong to one cluster.
pub const SHAPE_LINK_DISTANCE: f64 = 0.05;
/// A spread above this fraction of the amplitude is a wide set. Measured on case A (`gearsim bifurcation --case A
/// --omega 0.05:2.5:0.05`): the locked periodic and the quasi-periodic points spread 0.03–0.18, the 2T-quasi-
/// periodic and chaotic ones 0.35–0.74.
pub const SHAPE_WIDE: f64 = 0.25;
/// A wide set of more clusters than this reads as a scattered cloud: the paper names one and two curves
/// (quasi-periodic, 2T-quasi-periodic), no more.
pub const SHAPE_MAX_CURVES: usize = 2;
/// A wide single cluster whose local thickness (the median over the points of the ratio of the smaller to the
/// larger principal variance of each point with its [`SHAPE_NEIGHBOURS`] nearest neighbours) exceeds this fills an
/// area: a curve gives ≈ 0 (< 0.01 for a sampled ring), a uniform cloud ≈ 0.3–0.5.
pub const SHAPE_THICKNESS: f64 = 0.1;
/// The nearest neighbours of a point in its local thickness.
pub const SHAPE_NEIGHBOURS: usize = 8;

/// What the map looks like.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VisualRegime {
    /// `n` dots: periodic-n.
    Dots(usize),
    /// A small blob, neither dots nor wide.
    Compact,
    /// `n` closed curves or bands: quasi-periodic (n = 1), 2T-quasi-periodic (n = 2).
    Curves(usize),
    /// A wide cloud without structure.
    Scattered,
}

impl VisualRegime {
    /// The regime family the paper's text gives such a map ("scattered" is its chaos); `None` for a compact blob,
    /// which the eye cannot place.
    pub fn family(self) -> Option<RegimeFamily> {
        match self {
            VisualRegime::Dots(_) => Some(RegimeFamily::Periodic),
            VisualRegime::Compact => None,
            VisualRegime::Curves(2) => Some(RegimeFamily::TwoTQuasiPeriodic),
            VisualRegime::Curves(_) => Some(RegimeFamily::QuasiPeriodic),
            VisualRegime::Scattered => Some(RegimeFamily::Chaotic),
        }
    }
}

impl fmt::Display for VisualRegime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VisualRegime::Dots(n) => write!(f, "periodic-{n}"),
            VisualRegime::Compact => f.write_str("compact"),
            VisualRegime::Curves(1) => f.write_str("quasi-periodic"),
            VisualRegime::Curves(n) => write!(f, "{n}T-quasi-periodic"),
            VisualRegime::Scattered => f.write_str("scattered"),
        }
    }
}

impl Serialize for VisualRegime {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

/// The shape of one section.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SectionShape {
    /// RMS distance of the points from their centroid / amplitude.
    pub spread: f64,
    /// Clusters at [`SHAPE_LINK_DISTANCE`].
    pub clusters: usize,
    /// Largest RMS radius of a cluster about its centroid / amplitude.
    pub cluster_radius: f64,
    /// The local thickness (see [`SHAPE_THICKNESS`]), 0 for fewer than three points.
    pub thickness: f64,
    pub label: VisualRegime,
}

/// The RMS distance of `points` from `centre`: the vibration amplitude the shape is measured against when
/// `centre` is the static equilibrium.
pub fn amplitude_about(points: &[[f64; 2]], centre: [f64; 2]) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    let sum: f64 = points
        .iter()
        .map(|p| (p[0] - centre[0]).powi(2) + (p[1] - centre[1]).powi(2))
        .sum();
    (sum / points.len() as f64).sqrt()
}

/// The shape of the section `points` (coordinates of one unit, e.g. displacement and velocity / Ω) against the
/// vibration `amplitude` (> 0, same unit). `None` when there is no point, a point is not finite or the amplitude
/// is not positive and finite.
pub fn section_shape(points: &[[f64; 2]], amplitude: f64) -> Option<SectionShape> {
    if points.is_empty()
        || !(amplitude.is_finite() && amplitude > 0.0)
        || points
            .iter()
            .any(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return None;
    }
    let z: Vec<[f64; 2]> = points
        .iter()
        .map(|p| [p[0] / amplitude, p[1] / amplitude])
        .collect();
    let spread = rms_radius(&z);
    let groups = clusters(&z, SHAPE_LINK_DISTANCE);
    let cluster_radius = groups
        .iter()
        .map(|g| rms_radius(&g.iter().map(|&i| z[i]).collect::<Vec<_>>()))
        .fold(0.0, f64::max);
    let thickness = local_thickness(&z, SHAPE_NEIGHBOURS);
    let n = groups.len();
    let label = if cluster_radius <= SHAPE_POINT_RADIUS {
        VisualRegime::Dots(n)
    } else if spread <= SHAPE_WIDE {
        VisualRegime::Compact
    } else if n > SHAPE_MAX_CURVES || (n == 1 && thickness > SHAPE_THICKNESS) {
        VisualRegime::Scattered
    } else {
        VisualRegime::Curves(n)
    };
    Some(SectionShape {
        spread,
        clusters: n,
        cluster_radius,
        thickness,
        label,
    })
}

/// RMS distance of `points` from their centroid.
fn rms_radius(points: &[[f64; 2]]) -> f64 {
    let n = points.len() as f64;
    let c = centroid(points);
    let sum: f64 = points
        .iter()
        .map(|p| (p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2))
        .sum();
    (sum / n).sqrt()
}

fn centroid(points: &[[f64; 2]]) -> [f64; 2] {
    let n = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
    [sx / n, sy / n]
}

fn distance2(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

/// The single-linkage clusters of `points` at `link`: the indices of each, clusters in order of their first point.
fn clusters(points: &[[f64; 2]], link: f64) -> Vec<Vec<usize>> {
    let n = points.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let link2 = link * link;
    for i in 0..n {
        for j in i + 1..n {
            if distance2(points[i], points[j]) < link2 {
                let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
    }
    let mut index_of_root = vec![usize::MAX; n];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for i in 0..n {
        let r = root(&mut parent, i);
        if index_of_root[r] == usize::MAX {
            index_of_root[r] = groups.len();
            groups.push(Vec::new());
        }
        groups[index_of_root[r]].push(i);
    }
    groups
}

/// The median over the points of λ_min / λ_max of the covariance of each point with its `k` nearest neighbours
/// (0 where both vanish: coincident points); 0 for fewer than three points.
fn local_thickness(points: &[[f64; 2]], k: usize) -> f64 {
    let n = points.len();
    if n < 3 {
        return 0.0;
    }
    let k = k.min(n - 1);
    let mut ratios: Vec<f64> = Vec::with_capacity(n);
    let mut by_distance: Vec<(f64, usize)> = Vec::with_capacity(n);
    for (i, &p) in points.iter().enumerate() {
        by_distance.clear();
        by_distance.extend(
            points
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(j, &q)| (distance2(p, q), j)),
        );
        by_distance.select_nth_unstable_by(k - 1, |a, b| a.0.total_cmp(&b.0));
        let mut local: Vec<[f64; 2]> = by_distance[..k].iter().map(|&(_, j)| points[j]).collect();
        local.push(p);
        ratios.push(eigen_ratio(&local));
    }
    ratios.sort_by(f64::total_cmp);
    ratios[n / 2]
}

/// λ_min / λ_max of the covariance of `points` (0 when λ_max is 0).
fn eigen_ratio(points: &[[f64; 2]]) -> f64 {
    let c = centroid(points);
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for p in points {
        let (dx, dy) = (p[0] - c[0], p[1] - c[1]);
        sxx += dx * dx;
        syy += dy * dy;
        sxy += dx * dy;
    }
    let mean = 0.5 * (sxx + syy);
    let half_gap = (0.25 * (sxx - syy).powi(2) + sxy * sxy).sqrt();
    let (large, small) = (mean + half_gap, (mean - half_gap).max(0.0));
    if large > 0.0 { small / large } else { 0.0 }
}
