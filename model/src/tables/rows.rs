//! One table row per grid phase: the pairs in contact share the quasi-static mesh load in proportion to their
//! k_t (MODEL.md §4.4 end, A3); each pair gets its tribology, flash stiffness and k_sum; the row keeps the mesh
//! sums and the friction quantities of the tracked pair (eqs (39)–(43)) or their load-shared sums (A19).

use super::MeshSample;
use super::contact::{ContactModel, PairContact};
use super::grid::PhaseGrid;
use crate::geometry::MeshGeometry;
use crate::params::{FrictionArm, FrictionWindow};

/// The fixed inputs of the rows of one mesh.
#[derive(Debug, Clone, Copy)]
pub struct RowInputs<'a> {
    /// Grid with the contact points.
    pub grid: &'a PhaseGrid,
    /// Tribology and thermal model of the mesh.
    pub model: &'a ContactModel,
    /// Quasi-static mesh force F_j,static [N].
    pub force: f64,
    /// Tracked pair or load-shared friction arms.
    pub arm: FrictionArm,
    /// The window of the tracked pair.
    pub window: FrictionWindow,
}

/// Index into the in-contact positions `s` (ascending, newest pair first) of the tracked pair of eqs (39)–(43):
/// the newest pair (`pair_entry`, s ∈ [s_A, s_A + p_b)), or the first pair at or beyond s_P − p_b/2
/// (`pitch_centred`, s ∈ [s_P − p_b/2, s_P + p_b/2) whenever that window lies on the path of contact, as on all
/// four meshes of the paper; otherwise the oldest pair, the one nearest the pitch point).
pub fn tracked_pair(
    window: FrictionWindow,
    mesh: &MeshGeometry,
    s: impl Iterator<Item = f64>,
) -> usize {
    match window {
        FrictionWindow::PairEntry => 0,
        FrictionWindow::PitchCentred => {
            let start = mesh.s_pitch - 0.5 * mesh.base_pitch;
            let mut last = 0;
            for (i, s) in s.enumerate() {
                if s >= start {
                    return i;
                }
                last = i;
            }
            last
        }
    }
}

/// One pair in contact in a row: its state, k_t [N/m] and line-of-action position s [m].
pub type RowPair = (PairContact, f64, f64);

/// The pairs in contact in row `k`, newest first, each carrying its share F k_t,y / Σ k_t of the mesh force;
/// `k_t(k, m)` gives the k_t of pair slot m. Written into `out` (cleared first) so that rows reuse one buffer.
pub fn row_pairs(
    inputs: RowInputs<'_>,
    k: usize,
    k_t: &impl Fn(usize, usize) -> f64,
    out: &mut Vec<RowPair>,
) {
    let grid = inputs.grid;
    out.clear();
    let total: f64 = (0..grid.pairs)
        .filter(|&m| grid.point(k, m).is_some())
        .map(|m| k_t(k, m))
        .sum();
    for m in 0..grid.pairs {
        if let Some(point) = grid.point(k, m) {
            let kt = k_t(k, m);
            out.push((
                inputs.model.evaluate(point, inputs.force * kt / total, kt),
                kt,
                point.s,
            ));
        }
    }
}

/// The rows of one mesh period, k_t of pair m in row k given by `k_t(k, m)`.
pub fn cycle_rows(inputs: RowInputs<'_>, k_t: impl Fn(usize, usize) -> f64) -> Vec<MeshSample> {
    let mut pairs: Vec<RowPair> = Vec::with_capacity(inputs.grid.pairs);
    (0..inputs.grid.points_per_cycle)
        .map(|k| {
            row_pairs(inputs, k, &k_t, &mut pairs);
            row(inputs, &pairs)
        })
        .collect()
}

/// Sums and friction quantities of one row from its pairs (contact, k_t, s), newest pair first.
fn row(inputs: RowInputs<'_>, pairs: &[RowPair]) -> MeshSample {
    let mesh = &inputs.model.mesh;
    let k_t: f64 = pairs.iter().map(|p| p.1).sum();
    let k_sum: f64 = pairs.iter().map(|p| p.0.k_sum).sum();
    let t_flash = pairs
        .iter()
        .map(|p| p.0.flash_temperature)
        .fold(0.0, f64::max);
    let (tracked, _, s) = pairs[tracked_pair(inputs.window, mesh, pairs.iter().map(|p| p.2))];
    let (mu, lambda, arm_driver, arm_driven) = match inputs.arm {
        FrictionArm::PaperSinglePair => (tracked.mu, tracked.lambda, s, mesh.rho_driven(s)),
        FrictionArm::LoadShared => {
            // Σ_y w_y λ_y μ_y L_g,y with w_y = f_n,y / F, written as λ μ L_g with λ = +1, μ = Σ w_y μ_y and signed
            // effective arms, so that λ μ L_g is exact for both gears.
            let w = |p: &PairContact| p.load / inputs.force;
            let mu: f64 = pairs.iter().map(|p| w(&p.0) * p.0.mu).sum();
            let moment = |arm: &dyn Fn(f64) -> f64| -> f64 {
                pairs
                    .iter()
                    .map(|p| w(&p.0) * p.0.lambda * p.0.mu * arm(p.2))
                    .sum()
            };
            if mu > 0.0 {
                (
                    mu,
                    1.0,
                    moment(&|s| s) / mu,
                    moment(&|s| mesh.rho_driven(s)) / mu,
                )
            } else {
                (0.0, tracked.lambda, s, mesh.rho_driven(s))
            }
        }
    };
    MeshSample {
        k_sum,
        k_t,
        mu,
        lambda,
        arm_driver,
        arm_driven,
        t_flash,
        t_contact: t_flash + inputs.model.bulk_temperature,
    }
}
