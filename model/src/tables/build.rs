//! Building the tables: per-pair k_t on each mesh's grid (healthy once, the cracked I1 tooth separately), then
//! the rows of every mesh with the tribology of the nominal operating point, then the fits and derived groups.

use super::contact::{ContactModel, PairContact};
use super::derived::{derive, static_forces};
use super::grid::{PairStiffness, PhaseGrid};
use super::rows::{RowInputs, cycle_rows, row_pairs};
use super::{MeshId, MeshSample, MeshTable, TrainTables};
use crate::geometry::TrainGeometry;
use crate::params::{GearTrainParams, ParamError};
use crate::stiffness::{MeshStiffness, TrainStiffness};
use crate::tribology::TrainSpeeds;
use crate::valid::ValidParams;
use rayon::prelude::*;

/// Healthy per-pair stiffness of one mesh on its grid.
#[derive(Debug, Clone, PartialEq)]
pub struct HealthyMesh {
    /// Grid of one mesh period.
    pub grid: PhaseGrid,
    /// k_t of every pair slot with healthy teeth [N/m].
    pub k_t: PairStiffness,
}

/// Healthy per-pair stiffness of the four meshes (depends on geometry, elasticity, foundation convention and
/// grid size only).
pub fn healthy_meshes(stiffness: &TrainStiffness, points_per_cycle: usize) -> Vec<HealthyMesh> {
    stiffness
        .meshes()
        .par_iter()
        .map(|mesh| {
            let grid = PhaseGrid::new(&mesh.mesh, points_per_cycle);
            let k_t = PairStiffness::evaluate(&grid, |p| mesh.pair_stiffness(p.s, false));
            HealthyMesh { grid, k_t }
        })
        .collect()
}

/// k_t of every pair slot of stage I when the driver tooth of that slot is the cracked one [N/m].
pub fn cracked_stage_i(stage_i: &MeshStiffness, grid: &PhaseGrid) -> PairStiffness {
    PairStiffness::evaluate(grid, |p| stage_i.pair_stiffness(p.s, true))
}

/// Driver and driven speeds of every mesh at the nominal operating point, in the frame where the mesh's axes
/// are fixed (ground for I and II, carrier for the planetary stage; A18, MODEL.md §12 item 4) [rad/s].
pub fn mesh_speeds(params: &GearTrainParams, geometry: &TrainGeometry) -> [[f64; 2]; 4] {
    let w = TrainSpeeds::from_input(
        std::f64::consts::TAU * params.operating.motor_frequency,
        geometry.teeth,
    );
    [
        [w.i1, w.i2],
        [w.i2, w.ii2],
        [w.sun_relative, w.planet_relative],
        [w.planet_relative, w.ring_relative],
    ]
}

/// The contact models of the four meshes.
pub fn contact_models(params: &GearTrainParams, geometry: &TrainGeometry) -> Vec<ContactModel> {
    let speeds = mesh_speeds(params, geometry);
    geometry
        .meshes()
        .iter()
        .zip(speeds)
        .map(|(mesh, omega)| ContactModel::new(params, mesh, omega))
        .collect()
}

/// Assembles all tables from the per-pair stiffnesses. `cracked` holds stage I's cracked-tooth k_t when the
/// train has a crack.
pub fn assemble(
    params: &GearTrainParams,
    geometry: &TrainGeometry,
    healthy: &[HealthyMesh],
    cracked: Option<&PairStiffness>,
) -> TrainTables {
    let models = contact_models(params, geometry);
    let forces = static_forces(params, geometry);
    let n = params.options.points_per_cycle;
    let inputs = |j: usize| RowInputs {
        grid: &healthy[j].grid,
        model: &models[j],
        force: forces[j],
        arm: params.options.friction_arm,
        window: params.options.friction_window,
    };
    let rows_of = |j: usize| {
        let h = &healthy[j];
        cycle_rows(inputs(j), |k, m| h.k_t.get(h.grid.pairs, k, m))
    };
    let ((rows_i, rows_ii), (rows_sp, rows_rp)) = rayon::join(
        || rayon::join(|| rows_of(0), || rows_of(1)),
        || rayon::join(|| rows_of(2), || rows_of(3)),
    );
    let table = |j: usize, cycles: usize, rows: Vec<MeshSample>| {
        MeshTable::from_rows(
            MeshId::ALL[j],
            cycles,
            n,
            geometry.meshes()[j],
            params.options.friction_window,
            rows,
        )
    };
    let (stage_i, stage_i_healthy) = match cracked {
        None => (table(0, 1, rows_i), None),
        Some(cracked) => {
            let h = &healthy[0];
            let pairs = h.grid.pairs;
            let cycles = geometry.stage_i.driver.teeth as usize;
            // In cycle c the pair in slot m entered in cycle c − m; the cracked tooth enters at cycles ≡ 0
            // (mod z_I1), so it sits in slot m = c for c < M and every later cycle is healthy.
            let cracked_cycles: Vec<Vec<MeshSample>> = (0..pairs.min(cycles))
                .into_par_iter()
                .map(|c| {
                    cycle_rows(inputs(0), |k, m| {
                        if m == c {
                            cracked.get(pairs, k, m)
                        } else {
                            h.k_t.get(pairs, k, m)
                        }
                    })
                })
                .collect();
            let mut rows = Vec::with_capacity(cycles * n);
            for c in 0..cycles {
                rows.extend_from_slice(cracked_cycles.get(c).unwrap_or(&rows_i));
            }
            (table(0, cycles, rows), Some(table(0, 1, rows_i)))
        }
    };
    let meshes = [
        stage_i,
        table(1, 1, rows_ii),
        table(2, 1, rows_sp),
        table(3, 1, rows_rp),
    ];
    let derived = derive(params, geometry, meshes.each_ref().map(|t| t.k_avg));
    TrainTables {
        meshes,
        stage_i_healthy,
        derived,
    }
}

/// Builds the tables of `params` without any cache.
pub fn build_tables_uncached(params: &ValidParams) -> Result<TrainTables, ParamError> {
    let geometry = params.geometry();
    let stiffness = TrainStiffness::new(params)?;
    let healthy = healthy_meshes(&stiffness, params.options.points_per_cycle);
    let cracked = stiffness
        .stage_i
        .crack
        .is_some()
        .then(|| cracked_stage_i(&stiffness.stage_i, &healthy[0].grid));
    Ok(assemble(params, geometry, &healthy, cracked.as_ref()))
}

/// Every in-contact pair of one healthy mesh period of mesh `id` as (s [m], state), in grid order (row k, then
/// pair slot m): together the pairs cover the whole path of contact [s_A, s_E].
pub fn pair_contacts(
    params: &ValidParams,
    id: MeshId,
) -> Result<Vec<(f64, PairContact)>, ParamError> {
    let geometry = params.geometry();
    let stiffness = TrainStiffness::new(params)?;
    let j = id as usize;
    let mesh = stiffness.meshes()[j];
    let grid = PhaseGrid::new(&mesh.mesh, params.options.points_per_cycle);
    let k_t = PairStiffness::evaluate(&grid, |p| mesh.pair_stiffness(p.s, false));
    let models = contact_models(params, geometry);
    let inputs = RowInputs {
        grid: &grid,
        model: &models[j],
        force: static_forces(params, geometry)[j],
        arm: params.options.friction_arm,
        window: params.options.friction_window,
    };
    let mut pairs = Vec::new();
    let mut out = Vec::with_capacity(grid.points.len());
    for k in 0..grid.points_per_cycle {
        row_pairs(inputs, k, &|k, m| k_t.get(grid.pairs, k, m), &mut pairs);
        out.extend(pairs.iter().map(|(contact, _, s)| (*s, *contact)));
    }
    Ok(out)
}
