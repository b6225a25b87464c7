//! Errors of the dynamics: bad inputs, a mismatched layout, integrator failures and divergence.

use thiserror::Error;

use crate::params::ParamError;
use crate::solver::SolverError;

/// Why a model could not be built or a run stopped.
#[derive(Debug, Error)]
pub enum DynamicsError {
    /// The parameter set is invalid.
    #[error(transparent)]
    Params(#[from] ParamError),
    /// The parameters ask for another number of planets than the compiled state layout holds.
    #[error(
        "gears.planets = {params}, but this model is compiled for {model} planets (state dimension 4N + 5)"
    )]
    PlanetCount { params: u32, model: usize },
    /// An input is outside its range.
    #[error("input {name} = {value:e} is invalid: allowed {allowed}")]
    Input {
        name: &'static str,
        value: f64,
        allowed: &'static str,
    },
    /// The integrator failed.
    #[error(transparent)]
    Solver(#[from] SolverError),
    /// A displacement exceeded the divergence bound (or became non-finite).
    #[error("the response diverged at tau = {tau:e}: |u| = {value:e} exceeds the bound {bound:e}")]
    Diverged { tau: f64, value: f64, bound: f64 },
    /// The static solution does not exist (singular stiffness system).
    #[error("no static solution: {reason}")]
    NoStaticSolution { reason: &'static str },
}
