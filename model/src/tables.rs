//! Mesh tables: every mesh's resultant stiffness and tribology tabulated over one period at the nominal operating
//! point, their first-harmonic fits and the derived dimensionless groups (MODEL.md §5 steps 1–2).
//!
//! Built once per parameter set by [`build_tables`] and cached by parameter value; [`MeshTable::sample`] is an
//! O(1) periodic lookup at any mesh phase. Phase convention (docs/ARCHITECTURE.md): φ in mesh cycles, φ = 0 when
//! a new tooth pair enters contact at s_A; a cracked stage-I table spans one I1 revolution (z_I1 cycles) and the
//! cracked tooth enters contact at φ_I = 0.

mod build;
mod cache;
pub mod contact;
pub mod derived;
mod grid;
pub mod harmonic;
mod rows;

pub use build::{build_tables_uncached, pair_contacts};
pub use derived::Derived;

use crate::params::{GearTrainParams, ParamError};
use crate::valid::ValidParams;
use std::sync::Arc;

/// The four meshes; `as usize` gives the index into [`TrainTables::meshes`] and the per-mesh arrays.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum MeshId {
    /// High-speed stage I1 → I2.
    I,
    /// Low-speed stage II1 → II2.
    II,
    /// Sun → planet (carrier frame).
    SunPlanet,
    /// Planet → ring (carrier frame).
    RingPlanet,
}

impl MeshId {
    /// The four meshes in index order.
    pub const ALL: [MeshId; 4] = [MeshId::I, MeshId::II, MeshId::SunPlanet, MeshId::RingPlanet];

    /// Short name used on the command line and in files: `I`, `II`, `sp`, `rp`.
    pub fn short_name(self) -> &'static str {
        match self {
            MeshId::I => "I",
            MeshId::II => "II",
            MeshId::SunPlanet => "sp",
            MeshId::RingPlanet => "rp",
        }
    }
}

/// The tabulated state of a mesh at one phase (SI units, temperatures in °C).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct MeshSample {
    /// Resultant stiffness k_sum = Σ_y k_sum,y, eq. (1) [N/m] (equals k_t without flash).
    pub k_sum: f64,
    /// Potential-energy stiffness k_t = Σ_y k_t,y, eqs (7)–(8), (13)–(14) [N/m].
    pub k_t: f64,
    /// Friction coefficient μ of the tracked pair (load-weighted mean with `friction_arm = load_shared`) [-].
    pub mu: f64,
    /// Friction direction λ of eq. (39): +1 approach, −1 recess (+1 with `load_shared`, the arms carry the sign) [-].
    pub lambda: f64,
    /// Friction arm of the driver L₁ (L_p for the planet–ring mesh), eqs (40), (42) [m].
    pub arm_driver: f64,
    /// Friction arm of the driven member L₂ (L_r), eqs (41), (43) [m].
    pub arm_driven: f64,
    /// Flash temperature T_F of the hottest pair in contact, eq. (15) [°C].
    pub t_flash: f64,
    /// Contact temperature T_C = T_F + T_B of the hottest pair [°C].
    pub t_contact: f64,
}

impl MeshSample {
    /// Linear blend (1 − t)·a + t·b of every column.
    fn lerp(a: &MeshSample, b: &MeshSample, t: f64) -> MeshSample {
        let l = |x: f64, y: f64| x + t * (y - x);
        MeshSample {
            k_sum: l(a.k_sum, b.k_sum),
            k_t: l(a.k_t, b.k_t),
            mu: l(a.mu, b.mu),
            lambda: l(a.lambda, b.lambda),
            arm_driver: l(a.arm_driver, b.arm_driver),
            arm_driven: l(a.arm_driven, b.arm_driven),
            t_flash: l(a.t_flash, b.t_flash),
            t_contact: l(a.t_contact, b.t_contact),
        }
    }
}

/// One mesh tabulated over its period: `cycles` × `points_per_cycle` rows at φ_i = i / points_per_cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshTable {
    /// Which mesh.
    pub id: MeshId,
    /// Mesh cycles in the table: 1, or z_I1 = 29 for a cracked stage I.
    pub cycles: usize,
    /// Rows per mesh cycle (≥ 400).
    pub points_per_cycle: usize,
    /// Mean of k_sum over the table [N/m].
    pub k_avg: f64,
    /// Amplitude of the mesh-frequency harmonic of k_sum [N/m].
    pub k_amp: f64,
    /// Phase of that harmonic: k_sum ≈ k_avg + k_amp cos(2π φ + k_phase), φ in cycles [rad].
    pub k_phase: f64,
    /// Contact ratio ε [-].
    pub contact_ratio: f64,
    /// Phase inside a cycle where the tracked pair passes the pitch point (λ flips) [cycles].
    pub pitch_phase: f64,
    /// Phase inside a cycle where the oldest pair leaves contact, ε − ⌊ε⌋ [cycles].
    pub exit_phase: f64,
    /// Phase inside a cycle where the tracked pair of `options.friction_window` hands over to the next (the
    /// friction columns jump): 0 for `pair_entry`, the pitch phase + ½ for `pitch_centred` [cycles].
    pub window_phase: f64,
    rows: Vec<MeshSample>,
}

impl MeshTable {
    /// Assembles a table from its rows and fits eq. (38) to the k_sum column.
    pub(crate) fn from_rows(
        id: MeshId,
        cycles: usize,
        points_per_cycle: usize,
        geometry: &crate::geometry::MeshGeometry,
        window: crate::params::FrictionWindow,
        rows: Vec<MeshSample>,
    ) -> Self {
        let pitch_phase = (geometry.s_pitch - geometry.s_start) / geometry.base_pitch;
        let k: Vec<f64> = rows.iter().map(|r| r.k_sum).collect();
        let (k_avg, k_amp, k_phase) = harmonic::first_harmonic(&k, points_per_cycle);
        MeshTable {
            id,
            cycles,
            points_per_cycle,
            k_avg,
            k_amp,
            k_phase,
            contact_ratio: geometry.contact_ratio,
            pitch_phase,
            exit_phase: geometry.contact_ratio.fract(),
            window_phase: match window {
                crate::params::FrictionWindow::PairEntry => 0.0,
                crate::params::FrictionWindow::PitchCentred => (pitch_phase + 0.5).rem_euclid(1.0),
            },
            rows,
        }
    }

    /// The state at mesh phase `phase_cycles` (any finite real; periodic over `cycles`), O(1): every column is
    /// interpolated linearly between the two neighbouring rows, so a jump of the tabulated function (a pair
    /// entering or leaving, the pitch-point sign flip, the arm's wrap) becomes a ramp one grid interval wide.
    /// A non-finite phase returns the row at φ = 0.
    pub fn sample(&self, phase_cycles: f64) -> MeshSample {
        let n = self.rows.len();
        let x = (phase_cycles * self.points_per_cycle as f64).rem_euclid(n as f64);
        if !x.is_finite() {
            return self.rows[0];
        }
        let i = (x.floor() as usize).min(n - 1);
        let t = x - i as f64;
        MeshSample::lerp(&self.rows[i], &self.rows[(i + 1) % n], t)
    }

    /// The tabulated rows, row i at φ = i / points_per_cycle.
    pub fn rows(&self) -> &[MeshSample] {
        &self.rows
    }

    /// Phase of row `i` [cycles].
    pub fn phase_of_row(&self, i: usize) -> f64 {
        i as f64 / self.points_per_cycle as f64
    }

    /// Table length in mesh cycles.
    pub fn period_cycles(&self) -> f64 {
        self.cycles as f64
    }
}

/// All mesh tables of one parameter set.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainTables {
    /// Tables of I, II, s–p and r–p (index with `MeshId as usize`).
    pub meshes: [MeshTable; 4],
    /// The healthy stage-I table (one cycle) when stage I is cracked, for the crack deviation
    /// Δk = k_crack − k_healthy of A13; `None` for a healthy train.
    pub stage_i_healthy: Option<MeshTable>,
    /// ω_e, masses, damping, dimensionless groups, static forces.
    pub derived: Derived,
}

impl TrainTables {
    /// The table of mesh `id`.
    pub fn mesh(&self, id: MeshId) -> &MeshTable {
        &self.meshes[id as usize]
    }

    /// The same rows with the derived groups of `params` (whose rows must be these: only the damping ratio, the
    /// backlash and the transmission-error amplitudes may differ from the parameters the rows were built with).
    pub(crate) fn with_derived(
        &self,
        params: &GearTrainParams,
        geometry: &crate::geometry::TrainGeometry,
    ) -> TrainTables {
        TrainTables {
            meshes: self.meshes.clone(),
            stage_i_healthy: self.stage_i_healthy.clone(),
            derived: derived::derive(params, geometry, self.meshes.each_ref().map(|t| t.k_avg)),
        }
    }

    /// Crack deviation Δk_crack = k_sum,crack − k_sum,healthy of stage I at phase φ_I [N/m] (A13); 0 when healthy.
    pub fn crack_deviation(&self, phase_cycles: f64) -> f64 {
        match &self.stage_i_healthy {
            Some(healthy) => {
                self.meshes[0].sample(phase_cycles).k_sum - healthy.sample(phase_cycles).k_sum
            }
            None => 0.0,
        }
    }
}

/// The tables of the validated parameter set `params`, built once and cached by parameter value (the healthy
/// per-pair stiffnesses are cached separately, so that a crack or flash change rebuilds little).
pub fn build_tables(params: &ValidParams) -> Result<Arc<TrainTables>, ParamError> {
    cache::tables(params)
}
