//! The sampling grid of one mesh period and the per-pair potential-energy stiffness k_t,y on it.
//!
//! Row k (0 ≤ k < N) is the mesh phase φ = k / N inside a cycle; pair m (0 = the newest pair, which entered at
//! the start of the cycle) sits at s = s_A + (φ + m) p_b and is in contact while s ≤ s_E (MODEL.md §3, A14).

use crate::geometry::{ContactPoint, MeshGeometry};

/// Contact points of every pair slot on the grid of one mesh period.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseGrid {
    /// Grid points per mesh period N.
    pub points_per_cycle: usize,
    /// Pair slots per row M (the largest number of pairs in contact at once).
    pub pairs: usize,
    /// Contact point of slot (k, m) at index k · M + m; `None` when that pair is out of contact.
    pub points: Vec<Option<ContactPoint>>,
}

impl PhaseGrid {
    /// The grid of `mesh` with `points_per_cycle` rows.
    pub fn new(mesh: &MeshGeometry, points_per_cycle: usize) -> Self {
        // Relative tolerance so that a pair exactly at s_E still counts as in contact.
        let s_last = mesh.s_end + 1e-12 * (mesh.s_end - mesh.s_start);
        // A pair at s_A + m p_b is in contact for m ≤ ε, so ⌊ε⌋ + 1 slots cover every row.
        let pairs = mesh.contact_ratio.floor().max(0.0) as usize + 1;
        let mut points = Vec::with_capacity(points_per_cycle * pairs);
        for k in 0..points_per_cycle {
            let phase = k as f64 / points_per_cycle as f64;
            for m in 0..pairs {
                let s = mesh.s_start + (phase + m as f64) * mesh.base_pitch;
                points.push((s <= s_last).then(|| mesh.contact_at(s.min(mesh.s_end))));
            }
        }
        PhaseGrid {
            points_per_cycle,
            pairs,
            points,
        }
    }

    /// Contact point of pair `m` in row `k`, if in contact.
    pub fn point(&self, k: usize, m: usize) -> Option<&ContactPoint> {
        self.points[k * self.pairs + m].as_ref()
    }
}

/// Per-pair stiffness values on a [`PhaseGrid`] (0 where the pair is out of contact) [N/m].
#[derive(Debug, Clone, PartialEq)]
pub struct PairStiffness {
    /// k_t of slot (k, m) at index k · M + m [N/m].
    pub values: Vec<f64>,
}

impl PairStiffness {
    /// Evaluates `pair_stiffness` at every in-contact slot of `grid`.
    pub fn evaluate(
        grid: &PhaseGrid,
        pair_stiffness: impl Fn(&ContactPoint) -> f64 + Sync,
    ) -> Self {
        use rayon::prelude::*;
        let values = grid
            .points
            .par_iter()
            .map(|p| p.as_ref().map_or(0.0, &pair_stiffness))
            .collect();
        PairStiffness { values }
    }

    /// k_t of pair `m` in row `k` [N/m].
    pub fn get(&self, pairs: usize, k: usize, m: usize) -> f64 {
        self.values[k * pairs + m]
    }
}
