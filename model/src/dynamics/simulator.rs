//! [`Simulator`]: the model, the integrator and the time in one value that can be advanced, sampled, cloned and
//! snapshotted. This is the API the analysis toolkit and the co-simulation facade build on.
//!
//! * `advance_to(τ_end)` integrates to exactly τ_end with the mesh-phase step boundaries and the backlash events
//!   (both switchable in [`SolverParams`]), checking the divergence bound after every step.
//! * `advance_sampled(τ_end, origin, spacing, f)` also calls `f(τ, y)` at every τ = origin + k·spacing inside the
//!   interval, interpolated from the dense output (Poincaré sections at τ = nT, uniform samples for spectra).
//! * `advance_with(τ_end, observer)` hands every accepted step's interpolant to a [`StepObserver`].
//! * Inputs (Ω, T_in, T_out) may change between calls; the mesh phase is integrated, so a changed Ω continues
//!   without a phase jump.
//! * `snapshot()` returns a [`SimulatorState`] (Clone + serde); `restore` on a simulator of the same parameters
//!   continues bit for bit as the original did.

use std::ops::ControlFlow;
use std::sync::Arc;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use super::error::DynamicsError;
use super::model::{DEFAULT_DIVERGENCE_BOUND, GearTrainModel, Inputs};
use super::outputs::Outputs;
use super::static_solution::StaticSolution;
use crate::solver::{
    Advance, AnyIntegrator, DenseStep, Method, SolverParams, Stats, StepObserver, System,
};
use crate::tables::{TrainTables, build_tables};
use crate::valid::ValidParams;

/// Relative (to the sample spacing) distance within which a grid time counts as the interval's end point in
/// [`Simulator::advance_sampled`].
const SAMPLE_TIME_TOLERANCE: f64 = 1e-9;

/// The restorable state of a [`Simulator`]: integrator (its method, τ, y, step size, controller memory, FSAL
/// derivative, counters), inputs and divergence bound. The parameters and tables are not part of it.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SimulatorState<const S: usize> {
    pub solver: AnyIntegrator<S>,
    pub inputs: Inputs,
    pub divergence_bound: f64,
}

/// A running simulation of the train with N = (S − 5)/4 planets (default: four).
#[derive(Clone, Debug)]
pub struct Simulator<const S: usize = 21> {
    model: GearTrainModel<S>,
    solver: AnyIntegrator<S>,
    divergence_bound: f64,
}

/// The simulator of the paper's four-planet train.
pub type FourPlanetSimulator = Simulator<21>;

/// Default integrator settings of a simulation (the FMU's, MODEL.md §5 step 3): rtol 1e-6, atol 1e-9, mesh-phase
/// boundaries and backlash events on.
pub fn default_solver_params() -> SolverParams {
    SolverParams::default()
}

impl<const S: usize> Simulator<S> {
    /// A simulation of `params` (tables built or taken from the cache) at Ω_I = `omega`, started from the static
    /// solution at τ = 0.
    pub fn new(
        params: &ValidParams,
        omega: f64,
        solver: SolverParams,
    ) -> Result<Self, DynamicsError> {
        let tables = build_tables(params)?;
        Self::with_tables(params, tables, omega, solver)
    }

    /// As [`Simulator::new`] with tables already built for `params`.
    pub fn with_tables(
        params: &ValidParams,
        tables: Arc<TrainTables>,
        omega: f64,
        solver: SolverParams,
    ) -> Result<Self, DynamicsError> {
        let mut model = GearTrainModel::<S>::new(params, tables)?;
        let inputs = Inputs {
            omega,
            ..*model.inputs()
        };
        model.set_inputs(inputs)?;
        let start = model.static_solution()?;
        let solver = AnyIntegrator::new(Method::DormandPrince, solver, 0.0, start.state)?;
        Ok(Self {
            model,
            solver,
            divergence_bound: DEFAULT_DIVERGENCE_BOUND,
        })
    }

    /// The model (constants, tables, right-hand side, outputs).
    pub fn model(&self) -> &GearTrainModel<S> {
        &self.model
    }
    /// Current dimensionless time τ.
    pub fn tau(&self) -> f64 {
        self.solver.t()
    }
    /// Current state y = [u, u̇, φ_I].
    pub fn state(&self) -> &SVector<f64, S> {
        self.solver.y()
    }
    /// Current inputs.
    pub fn inputs(&self) -> &Inputs {
        self.model.inputs()
    }
    /// Integrator work counters since construction.
    pub fn stats(&self) -> &Stats {
        self.solver.stats()
    }
    /// The integration method (Dormand–Prince unless set).
    pub fn method(&self) -> Method {
        self.solver.method()
    }
    /// Changes how the inputs move from the current time on ([`GearTrainModel::set_ramps`]).
    pub fn set_ramps(&mut self, ramps: super::ramp::Ramps) -> Result<(), DynamicsError> {
        if ramps != *self.model.ramps() {
            self.model.set_ramps(ramps)?;
            self.solver.invalidate_derivative();
        }
        Ok(())
    }
    /// Continues with `method` from the current state ([`AnyIntegrator::set_method`]).
    pub fn set_method(&mut self, method: Method) {
        self.solver.set_method(method);
    }
    /// The bound on |u_j| beyond which `advance_*` stops with [`DynamicsError::Diverged`].
    pub fn divergence_bound(&self) -> f64 {
        self.divergence_bound
    }
    /// Sets the divergence bound (> 0).
    pub fn set_divergence_bound(&mut self, bound: f64) -> Result<(), DynamicsError> {
        if !(bound > 0.0) {
            return Err(DynamicsError::Input {
                name: "divergence_bound",
                value: bound,
                allowed: "> 0",
            });
        }
        self.divergence_bound = bound;
        Ok(())
    }

    /// Changes the inputs from the current time on (the integrator recomputes its derivative).
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), DynamicsError> {
        self.model.set_inputs(inputs)?;
        self.solver.invalidate_derivative();
        Ok(())
    }

    /// Changes Ω_I only.
    pub fn set_omega(&mut self, omega: f64) -> Result<(), DynamicsError> {
        let inputs = Inputs {
            omega,
            ..*self.inputs()
        };
        self.set_inputs(inputs)
    }

    /// The static solution at the current inputs.
    pub fn static_solution(&self) -> Result<StaticSolution<S>, DynamicsError> {
        self.model.static_solution()
    }

    /// Restarts at time `tau` from state `y` (e.g. the static solution, or a warm start from another run).
    pub fn reset(&mut self, tau: f64, y: SVector<f64, S>) -> Result<(), DynamicsError> {
        reset_checked(&mut self.solver, tau, y)
    }

    /// Integrates to exactly `tau_end`.
    pub fn advance_to(&mut self, tau_end: f64) -> Result<(), DynamicsError> {
        self.advance_with(tau_end, &mut crate::solver::NoObserver)
    }

    /// Integrates to exactly `tau_end`, handing every accepted step's interpolant to `observer` (which may stop
    /// the run early: then τ is where it stopped).
    pub fn advance_with<O: StepObserver<S> + ?Sized>(
        &mut self,
        tau_end: f64,
        observer: &mut O,
    ) -> Result<(), DynamicsError> {
        advance_guarded(
            &mut self.solver,
            &self.model,
            tau_end,
            self.divergence_bound,
            GearTrainModel::<S>::displacement_norm,
            observer,
        )
    }

    /// Integrates to exactly `tau_end` and returns the work of `flows(model, τ, y)` [W] over the call
    /// ([`super::energy::WorkMeter`]: Gauss–Legendre on every accepted step's interpolant; the steps are those of
    /// [`Self::advance_to`]).
    pub fn advance_metered(
        &mut self,
        tau_end: f64,
        flows: impl Fn(&GearTrainModel<S>, f64, &SVector<f64, S>) -> super::energy::PowerFlows,
    ) -> Result<super::energy::Work, DynamicsError> {
        let model = &self.model;
        let we = model.constants().omega_e;
        let mut meter = super::energy::WorkMeter::new(|tau, y: &SVector<f64, S>| flows(model, tau, y), we);
        advance_guarded(
            &mut self.solver,
            model,
            tau_end,
            self.divergence_bound,
            GearTrainModel::<S>::displacement_norm,
            &mut meter,
        )?;
        Ok(meter.work())
    }

    /// Integrates to exactly `tau_end` and calls `sample(τ_k, y(τ_k))` at every τ_k = origin + k·spacing with
    /// τ < τ_k ≤ τ_end, from the dense output (τ_k computed as origin + k·spacing, so no drift).
    pub fn advance_sampled<F: FnMut(f64, &SVector<f64, S>)>(
        &mut self,
        tau_end: f64,
        origin: f64,
        spacing: f64,
        mut sample: F,
    ) -> Result<(), DynamicsError> {
        if !(spacing > 0.0 && spacing.is_finite()) {
            return Err(DynamicsError::Input {
                name: "spacing",
                value: spacing,
                allowed: "finite, > 0",
            });
        }
        // Grid times are computed in floating point, and a step's end t0 + h can round just below τ_end: a
        // sample within `tol` of the interval's start belongs to the previous call, one within `tol` of τ_end
        // to this one, so chunked calls neither repeat nor drop a grid point.
        let tol = SAMPLE_TIME_TOLERANCE * spacing;
        let mut k = ((self.tau() - origin + tol) / spacing).floor() as i64 + 1;
        let mut y = SVector::<f64, S>::zeros();
        let mut observer = |step: &DenseStep<S>, _: &SVector<f64, S>| {
            let last_step = tau_end - step.t1() <= tol;
            let limit = if last_step { tau_end + tol } else { step.t1() };
            loop {
                let t = origin + k as f64 * spacing;
                if t > limit {
                    break;
                }
                step.eval_into(t.min(step.t1()), &mut y);
                sample(t, &y);
                k += 1;
            }
            ControlFlow::Continue(())
        };
        self.advance_with(tau_end, &mut observer)
    }

    /// The outputs at the current state.
    pub fn outputs(&self) -> Outputs {
        self.model.outputs(self.tau(), self.state())
    }

    /// The state for new scales p and ω_e ([`rescaled_state`]; the prescribed model has no other speeds per τ).
    pub fn rescaled_state(&self, length: f64, speed: f64) -> Vec<f64> {
        rescaled_state(
            self.state(),
            GearTrainModel::<S>::COORDS,
            length,
            speed,
            &[],
        )
    }

    /// The restorable state.
    pub fn snapshot(&self) -> SimulatorState<S> {
        SimulatorState {
            solver: self.solver.clone(),
            inputs: *self.model.inputs(),
            divergence_bound: self.divergence_bound,
        }
    }

    /// Restores a state taken with [`Simulator::snapshot`] from a simulator of the same parameters.
    pub fn restore(&mut self, state: &SimulatorState<S>) -> Result<(), DynamicsError> {
        self.model.set_inputs(state.inputs)?;
        self.solver = state.solver.clone();
        self.divergence_bound = state.divergence_bound;
        Ok(())
    }
}

/// The state `y` for new scales, so that x, ẋ and the physical speeds stay continuous across a table rebuild: the
/// first `coords` entries (u = x/p) multiplied by `length` = p_old / p_new, the next `coords` (u̇ = ẋ/(p ω_e)) by
/// `length · speed` with `speed` = ω_e,old / ω_e,new, and the entries `speeds_per_tau` (speeds per unit τ) by
/// `speed`. Each factor is exactly 1 when its scale is unchanged.
pub fn rescaled_state<const N: usize>(
    y: &SVector<f64, N>,
    coords: usize,
    length: f64,
    speed: f64,
    speeds_per_tau: &[usize],
) -> Vec<f64> {
    let mut y: Vec<f64> = y.iter().copied().collect();
    for i in 0..coords {
        y[i] *= length;
        y[coords + i] *= length * speed;
    }
    for &i in speeds_per_tau {
        y[i] *= speed;
    }
    y
}

/// Integrates `system` to exactly `tau_end`, stopping with [`DynamicsError::Diverged`] after the first accepted step
/// whose `norm` exceeds `bound` (the solver then stays where it stopped).
pub(crate) fn advance_guarded<const N: usize, Y: System<N>, O: StepObserver<N> + ?Sized>(
    solver: &mut AnyIntegrator<N>,
    system: &Y,
    tau_end: f64,
    bound: f64,
    norm: impl Fn(&SVector<f64, N>) -> f64,
    observer: &mut O,
) -> Result<(), DynamicsError> {
    let mut diverged: Option<f64> = None;
    let mut guard = |step: &DenseStep<N>, y: &SVector<f64, N>| {
        let value = norm(y);
        if value > bound {
            diverged = Some(value);
            return ControlFlow::Break(());
        }
        observer.on_step(step, y)
    };
    let outcome = solver.advance_to(system, tau_end, &mut guard)?;
    if let (Advance::Stopped { t }, Some(value)) = (outcome, diverged) {
        return Err(DynamicsError::Diverged {
            tau: t,
            value,
            bound,
        });
    }
    Ok(())
}

/// Restarts `solver` at `tau` from `y`, both finite.
pub(crate) fn reset_checked<const N: usize>(
    solver: &mut AnyIntegrator<N>,
    tau: f64,
    y: SVector<f64, N>,
) -> Result<(), DynamicsError> {
    if !tau.is_finite() || y.iter().any(|v| !v.is_finite()) {
        return Err(DynamicsError::Input {
            name: "state",
            value: f64::NAN,
            allowed: "finite τ and y",
        });
    }
    solver.reset_state(tau, y);
    Ok(())
}
