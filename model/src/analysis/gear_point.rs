//! The gear-train model bound to the operating-point runner: one Ω_I point of the four-planet train from a start
//! state, sectioned at τ = n·T_I on (u_I, du_I/dτ), with the mesh phase excluded from the distances (a phase
//! shift is a neutral time shift, not a separation of trajectories).

use super::operating_point::{PointError, PointRun, PointSettings, StateLayout, run_point};
use crate::dynamics::{DynamicsError, FourPlanetModel, Inputs};
use crate::params::GearTrainParams;
use crate::solver::stability::{jacobian, matrix_step_limit};
use crate::tables::build_tables;
use nalgebra::SVector;
use std::f64::consts::PI;
use thiserror::Error;

/// State dimension of the four-planet model: 10 displacements, 10 velocities, the stage-I mesh phase.
pub const STATE: usize = 21;

/// Why a gear point could not be run.
#[derive(Debug, Error)]
pub enum GearPointError {
    #[error("Omega_I = {omega} is invalid: a Poincare section needs a finite Omega_I > 0")]
    BadOmega { omega: f64 },
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    #[error(transparent)]
    Point(#[from] PointError),
}

/// The sectioned components: u_I and du_I/dτ; every displacement and velocity counts in the distances, the
/// phase does not.
pub fn gear_layout() -> StateLayout<STATE> {
    let mut weights = [1.0; STATE];
    weights[FourPlanetModel::PHASE] = 0.0;
    StateLayout {
        displacement: 0,
        velocity: FourPlanetModel::COORDS,
        weights,
    }
}

/// Stage-I mesh phases sampled for the stability limit, spread over the 400 mesh cycles after which the
/// excitation of all four meshes repeats (MODEL.md §13).
const STABILITY_PHASES: usize = 128;
const EXCITATION_REPEAT_CYCLES: f64 = 400.0;

/// The model of one parameter set, ready to run at any Ω_I.
#[derive(Clone, Debug)]
pub struct GearPoint {
    model: FourPlanetModel,
    /// Dormand–Prince's linear stability limit of the train [τ] (see [`GearPoint::stable_step`]).
    stable_step: Option<f64>,
}

impl GearPoint {
    /// Builds the tables (cached) and the model of `params`.
    pub fn new(params: &GearTrainParams) -> Result<Self, GearPointError> {
        let tables = build_tables(params).map_err(DynamicsError::from)?;
        let model = FourPlanetModel::new(params, tables)?;
        let stable_step = stability_limit(&model)?;
        Ok(Self { model, stable_step })
    }

    /// Dormand–Prince's linear stability limit [τ] for the train linearised about its static solution: the
    /// smallest over the mesh phases (the stiffest instant), set by the planet modes near 61 ω_e (MODEL.md §11,
    /// §12). [`GearPoint::run`] caps the step there unless the settings set `h_max`.
    pub fn stable_step(&self) -> Option<f64> {
        self.stable_step
    }

    /// The model with Ω_I = `omega`.
    pub fn model_at(&self, omega: f64) -> Result<FourPlanetModel, GearPointError> {
        if !(omega.is_finite() && omega > 0.0) {
            return Err(GearPointError::BadOmega { omega });
        }
        let mut model = self.model.clone();
        model.set_inputs(Inputs {
            omega,
            ..*self.model.inputs()
        })?;
        Ok(model)
    }

    /// The static solution (MODEL.md §12) at Ω_I = `omega`: the cold start of a sweep.
    pub fn static_start(&self, omega: f64) -> Result<SVector<f64, STATE>, GearPointError> {
        Ok(self.model_at(omega)?.static_solution()?.state)
    }

    /// ω_e of this parameter set [rad/s].
    pub fn omega_e(&self) -> f64 {
        self.model.constants().omega_e
    }

    /// The model as built (Ω_I of the parameters' defaults).
    pub fn model(&self) -> &FourPlanetModel {
        &self.model
    }

    /// Settings of MODEL.md §5 for Ω_I = `omega`: section period T_I = 2π/Ω_I, 400 + 400 periods.
    pub fn paper_settings(omega: f64) -> PointSettings {
        PointSettings::paper(2.0 * PI / omega)
    }

    /// Runs Ω_I = `omega` from `start` at τ = 0 with `settings`.
    pub fn run(
        &self,
        omega: f64,
        start: &SVector<f64, STATE>,
        settings: &PointSettings,
    ) -> Result<PointRun<STATE>, GearPointError> {
        let model = self.model_at(omega)?;
        if settings.solver.h_max.is_none() && self.stable_step.is_some() {
            let mut capped = settings.clone();
            capped.solver.h_max = self.stable_step;
            return Ok(run_point(&model, *start, &gear_layout(), &capped)?);
        }
        Ok(run_point(&model, *start, &gear_layout(), settings)?)
    }

    /// Runs Ω_I = `omega` from its static solution (a cold start).
    pub fn run_from_static(
        &self,
        omega: f64,
        settings: &PointSettings,
    ) -> Result<PointRun<STATE>, GearPointError> {
        let start = self.static_start(omega)?;
        self.run(omega, &start, settings)
    }
}

/// The stability limit of `model` about its static solution: the smallest over [`STABILITY_PHASES`] mesh phases.
fn stability_limit(model: &FourPlanetModel) -> Result<Option<f64>, DynamicsError> {
    let state = model.static_solution()?.state;
    let limits = (0..STABILITY_PHASES).filter_map(|k| {
        let mut y = state;
        y[FourPlanetModel::PHASE] += EXCITATION_REPEAT_CYCLES * k as f64 / STABILITY_PHASES as f64;
        let jac = jacobian(model, 0.0, &y);
        matrix_step_limit(nalgebra::DMatrix::from_column_slice(
            STATE,
            STATE,
            jac.as_slice(),
        ))
    });
    Ok(limits.reduce(f64::min))
}
