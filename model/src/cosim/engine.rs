//! The dynamics behind the facade, one of two: the paper's model in `prescribed`, the ports model in the coupled
//! modes (MODEL.md §14).

use crate::dynamics::{DynamicsError, PortSimulator, PowerFlows, Simulator, Work};
use crate::solver::Method;

/// The dynamics behind the facade: the paper's model, or the ports model of a coupled mode.
#[derive(Debug, Clone)]
pub(super) enum Engine {
    Prescribed(Simulator<21>),
    Ports(PortSimulator),
}

impl Engine {
    pub(super) fn omega_e(&self) -> f64 {
        match self {
            Engine::Prescribed(sim) => sim.model().constants().omega_e,
            Engine::Ports(sim) => sim.model().train().constants().omega_e,
        }
    }

    pub(super) fn set_method(&mut self, method: Method) {
        match self {
            Engine::Prescribed(sim) => sim.set_method(method),
            Engine::Ports(sim) => sim.set_method(method),
        }
    }

    pub(super) fn tau(&self) -> f64 {
        match self {
            Engine::Prescribed(sim) => sim.tau(),
            Engine::Ports(sim) => sim.tau(),
        }
    }

    /// Integrates to `tau_end` and returns the work of the power flows over the call (MODEL.md §14.9; `z_i1`
    /// teeth on I1).
    pub(super) fn advance_metered(&mut self, tau_end: f64, z_i1: f64) -> Result<Work, DynamicsError> {
        match self {
            Engine::Prescribed(sim) => sim.advance_metered(tau_end, |model, tau, y| {
                model.prescribed_flows(tau, y, z_i1)
            }),
            Engine::Ports(sim) => sim.advance_metered(tau_end),
        }
    }

    /// The power flows at the current state [W].
    pub(super) fn power_flows(&self, z_i1: f64) -> PowerFlows {
        match self {
            Engine::Prescribed(sim) => sim.model().prescribed_flows(sim.tau(), sim.state(), z_i1),
            Engine::Ports(sim) => sim.model().power_flows(sim.tau(), sim.state()),
        }
    }

    /// The stored energy at the current state [J].
    pub(super) fn stored_energy(&self, z_i1: f64) -> f64 {
        match self {
            Engine::Prescribed(sim) => sim.model().prescribed_energy(sim.tau(), sim.state(), z_i1),
            Engine::Ports(sim) => sim.model().stored_energy(sim.state()),
        }
    }

    /// The length scale p = b_I of the dimensionless displacements [m].
    pub(super) fn length_scale(&self) -> f64 {
        match self {
            Engine::Prescribed(sim) => sim.model().constants().length_scale,
            Engine::Ports(sim) => sim.model().train().constants().length_scale,
        }
    }

    /// The state for new scales (u, u̇ and the speeds per τ rescaled so that x, ẋ and the physical speeds stay
    /// continuous across a table rebuild; `dynamics::simulator::rescaled_state`).
    pub(super) fn rescaled_state(&self, length: f64, speed: f64) -> Vec<f64> {
        match self {
            Engine::Prescribed(sim) => sim.rescaled_state(length, speed),
            Engine::Ports(sim) => sim.rescaled_state(length, speed),
        }
    }

    pub(super) fn reset(&mut self, tau: f64, y: &[f64]) -> Result<(), DynamicsError> {
        match self {
            Engine::Prescribed(sim) => sim.reset(tau, nalgebra::SVector::from_column_slice(y)),
            Engine::Ports(sim) => sim.reset(tau, nalgebra::SVector::from_column_slice(y)),
        }
    }
}
