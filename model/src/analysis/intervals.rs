//! Regime intervals: classified sweep points merged into runs of one regime family, and their comparison with a
//! reference list (MODEL.md §7): regimes are aligned in order (longest common subsequence of the labels) and the
//! mean absolute difference of the aligned boundaries is reported.

use super::classify::{Regime, RegimeFamily};
use serde::{Deserialize, Serialize};

/// A run of consecutive points of one regime family, [start, end] in the swept parameter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RegimeInterval {
    pub regime: RegimeFamily,
    pub start: f64,
    pub end: f64,
    /// Number of sweep points in the run (0 for a reference interval).
    pub points: usize,
}

/// Merges `(value, regime)` points into intervals. Points are sorted by value first; a boundary between two runs
/// lies midway between their neighbouring points; the outer ends are the first and last values.
/// Runs shorter than `min_points` are absorbed into the preceding run (1 keeps every run).
pub fn merge_intervals(points: &[(f64, Regime)], min_points: usize) -> Vec<RegimeInterval> {
    let families: Vec<(f64, RegimeFamily)> = points.iter().map(|&(v, r)| (v, r.family())).collect();
    merge_family_intervals(&families, min_points)
}

/// [`merge_intervals`] of points already labelled by family (e.g. by the shape of their sections).
pub fn merge_family_intervals(
    points: &[(f64, RegimeFamily)],
    min_points: usize,
) -> Vec<RegimeInterval> {
    let mut sorted = points.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut runs: Vec<(RegimeFamily, usize, usize)> = Vec::new(); // (family, first index, last index)
    for (i, &(_, family)) in sorted.iter().enumerate() {
        match runs.last_mut() {
            Some((f, _, last)) if *f == family => *last = i,
            _ => runs.push((family, i, i)),
        }
    }
    if min_points > 1 {
        let mut kept: Vec<(RegimeFamily, usize, usize)> = Vec::new();
        for run in runs {
            let short = run.2 + 1 - run.1 < min_points;
            match kept.last_mut() {
                Some(prev) if short || prev.0 == run.0 => prev.2 = run.2,
                _ => kept.push(run),
            }
        }
        runs = kept;
    }
    let n = sorted.len();
    runs.iter()
        .map(|&(regime, first, last)| {
            let start = if first == 0 {
                sorted[0].0
            } else {
                0.5 * (sorted[first - 1].0 + sorted[first].0)
            };
            let end = if last + 1 == n {
                sorted[n - 1].0
            } else {
                0.5 * (sorted[last].0 + sorted[last + 1].0)
            };
            RegimeInterval {
                regime,
                start,
                end,
                points: last + 1 - first,
            }
        })
        .collect()
}

/// Merges adjacent reference intervals of the same family (the paper's "2T-QP via period doubling" and
/// "2T-QP after cataclysm" are one 2T-QP run for a classifier).
pub fn merge_same_family(intervals: &[RegimeInterval]) -> Vec<RegimeInterval> {
    let mut merged: Vec<RegimeInterval> = Vec::new();
    for iv in intervals {
        match merged.last_mut() {
            Some(prev) if prev.regime == iv.regime => {
                prev.end = iv.end;
                prev.points += iv.points;
            }
            _ => merged.push(*iv),
        }
    }
    merged
}

/// One reference boundary and the aligned simulated one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoundaryMatch {
    pub from: RegimeFamily,
    pub to: RegimeFamily,
    pub reference: f64,
    /// The simulated boundary: the midpoint of the aligned neighbours' facing ends when both neighbouring
    /// reference intervals were aligned, else the facing end of the one that was (`one_sided`), else none.
    pub simulated: Option<f64>,
    /// Only one neighbouring reference interval had a counterpart.
    pub one_sided: bool,
}

/// Outcome of a comparison with a reference.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IntervalComparison {
    pub boundaries: Vec<BoundaryMatch>,
    /// Mean |simulated − reference| over the boundaries with both neighbours aligned (`None` if none).
    pub mean_abs_error: Option<f64>,
    /// The same mean including the one-sided boundaries (a reference interval we do not show, e.g. the paper's
    /// chaos window 0.56–0.70: its two boundaries are measured against the facing ends of our neighbours).
    pub mean_abs_error_with_one_sided: Option<f64>,
    /// Reference intervals with no simulated counterpart.
    pub unmatched_reference: usize,
    /// Simulated intervals with no reference counterpart.
    pub unmatched_simulated: usize,
}

/// Aligns `simulated` with `reference` (both merged by family first) by the longest common subsequence of the
/// labels, ties broken by the smaller total boundary error, and measures each reference boundary whose two
/// neighbouring intervals are aligned: the simulated boundary is the midpoint of the end of the interval aligned
/// with the left neighbour and the start of the one aligned with the right neighbour.
pub fn compare_intervals(
    simulated: &[RegimeInterval],
    reference: &[RegimeInterval],
) -> IntervalComparison {
    let sim = merge_same_family(simulated);
    let refs = merge_same_family(reference);
    let (n, m) = (refs.len(), sim.len());
    // dp[i][j] = (matches, -error) for refs[i..], sim[j..]; a match also costs the distance of its start points
    let score = |i: usize, j: usize| {
        (refs[i].start - sim[j].start).abs() + (refs[i].end - sim[j].end).abs()
    };
    let mut dp = vec![vec![(0usize, 0.0f64); m + 1]; n + 1];
    for i in (0..n).rev() {
        for j in (0..m).rev() {
            let mut best = better(dp[i + 1][j], dp[i][j + 1]);
            if refs[i].regime == sim[j].regime {
                let (k, e) = dp[i + 1][j + 1];
                best = better(best, (k + 1, e + score(i, j)));
            }
            dp[i][j] = best;
        }
    }
    let mut aligned: Vec<Option<usize>> = vec![None; n];
    let (mut i, mut j) = (0, 0);
    while i < n && j < m {
        if refs[i].regime == sim[j].regime {
            let (k, e) = dp[i + 1][j + 1];
            if (k + 1, e + score(i, j)) == dp[i][j] {
                aligned[i] = Some(j);
                i += 1;
                j += 1;
                continue;
            }
        }
        if dp[i + 1][j] == dp[i][j] {
            i += 1;
        } else {
            j += 1;
        }
    }
    let boundaries: Vec<BoundaryMatch> = (0..n.saturating_sub(1))
        .map(|i| BoundaryMatch {
            from: refs[i].regime,
            to: refs[i + 1].regime,
            reference: refs[i].end,
            simulated: match (aligned[i], aligned[i + 1]) {
                (Some(a), Some(b)) => Some(0.5 * (sim[a].end + sim[b].start)),
                (Some(a), None) => Some(sim[a].end),
                (None, Some(b)) => Some(sim[b].start),
                (None, None) => None,
            },
            one_sided: aligned[i].is_some() != aligned[i + 1].is_some(),
        })
        .collect();
    let mean = |errors: Vec<f64>| {
        (!errors.is_empty()).then(|| errors.iter().sum::<f64>() / errors.len() as f64)
    };
    let error_of = |b: &BoundaryMatch| b.simulated.map(|s| (s - b.reference).abs());
    let matched = aligned.iter().filter(|a| a.is_some()).count();
    IntervalComparison {
        mean_abs_error: mean(
            boundaries
                .iter()
                .filter(|b| !b.one_sided)
                .filter_map(error_of)
                .collect(),
        ),
        mean_abs_error_with_one_sided: mean(boundaries.iter().filter_map(error_of).collect()),
        boundaries,
        unmatched_reference: n - matched,
        unmatched_simulated: m - matched,
    }
}

/// More matches first, then the smaller accumulated error.
fn better(a: (usize, f64), b: (usize, f64)) -> (usize, f64) {
    if a.0 != b.0 {
        if a.0 > b.0 { a } else { b }
    } else if a.1 <= b.1 {
        a
    } else {
        b
    }
}

/// The regime intervals of MODEL.md §7 for a paper case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ReferenceCase {
    /// Healthy, no flash temperature (Fig. 6a).
    A,
    /// Healthy, flash temperature (Fig. 6b).
    B,
    /// Flash temperature + crack q = 1.0 mm, ν = 70° (Fig. 11).
    C,
}

/// MODEL.md §7 table: the paper's regime intervals in Ω_I.
pub fn reference_intervals(case: ReferenceCase) -> Vec<RegimeInterval> {
    use RegimeFamily::*;
    // MODEL.md §7, columns A, B, C; rows periodic, chaos, QP, 2T-QP (doubling), 2T-QP (cataclysm), chaos,
    // 2T-QP (inverse doubling), QP
    let bounds: [f64; 9] = match case {
        ReferenceCase::A => [0.01, 0.56, 0.70, 0.92, 1.09, 1.14, 1.77, 1.88, 2.5],
        ReferenceCase::B => [0.01, 0.57, 0.70, 0.99, 1.11, 1.16, 1.74, 1.85, 2.5],
        ReferenceCase::C => [0.01, 0.57, 0.70, 0.97, 1.11, 1.16, 1.76, 1.86, 2.5],
    };
    let families = [
        Periodic,
        Chaotic,
        QuasiPeriodic,
        TwoTQuasiPeriodic,
        TwoTQuasiPeriodic,
        Chaotic,
        TwoTQuasiPeriodic,
        QuasiPeriodic,
    ];
    families
        .iter()
        .enumerate()
        .map(|(i, &regime)| RegimeInterval {
            regime,
            start: bounds[i],
            end: bounds[i + 1],
            points: 0,
        })
        .collect()
}
