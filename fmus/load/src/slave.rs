//! The load as a model of the generic FMI layer: parameters and the flange speed from the importer's values, the
//! outputs from the load's state. `flange.tau` reads the flange speed as set now (direct feedthrough through the
//! coupling damper, declared in the model description's `dependencies`).

use crate::description::*;
use drive::load::{Load, LoadParams};
use drive::ramp::InputSignal;
use fmi::model::{Context, Model, StepFailure};
use fmi::pending::Pending;
use fmi::variables::{Value, VariableStore};
use serde::{Deserialize, Serialize};

/// Incremented when the serialized load state changes its meaning (2: the flange speed's derivatives).
const SNAPSHOT_FORMAT: u32 = 2;

/// One running load (its own FMU-state snapshot: plain data).
#[derive(Clone, Serialize, Deserialize)]
pub struct LoadSlave {
    load: Load,
}

/// The flange speed input as the importer set it, with its derivatives.
fn flange_speed(store: &VariableStore) -> InputSignal {
    let ([rate, curvature], anchor) = store.derivatives(VR_FLANGE_W);
    InputSignal {
        value: store.real(VR_FLANGE_W),
        anchor,
        rate,
        curvature,
    }
}

/// The load's parameters as the importer set them.
fn params(store: &VariableStore) -> LoadParams {
    LoadParams {
        inertia: store.real(VR_LOAD_J),
        torque_constant_part: store.real(VR_LOAD_T0),
        quadratic_coefficient: store.real(VR_LOAD_C),
        smoothing_speed: store.real(VR_LOAD_SMOOTHING_SPEED),
        coupling_stiffness: store.real(VR_COUPLING_STIFFNESS),
        coupling_damping: store.real(VR_COUPLING_DAMPING),
        max_step: store.real(VR_SOLVER_MAX_STEP),
    }
}

impl Model for LoadSlave {
    const DESCRIPTION: &'static Description = &DESCRIPTION;
    type Snapshot = Self;

    fn build(context: &Context<'_>, store: &mut VariableStore) -> Result<Self, String> {
        let start = context.experiment.start_time;
        let mut load = Load::new(
            params(store),
            start,
            store.real(VR_LOAD_W_START),
            store.real(VR_FLANGE_W),
        )?;
        load.set_flange_speed_signal(flange_speed(store))?;
        let p = load.params();
        context.event(&format!(
            "load set up at t = {start} s: T = {} + {} w^2 N.m on J = {} kg.m2",
            p.torque_constant_part, p.quadratic_coefficient, p.inertia
        ));
        Ok(LoadSlave { load })
    }

    fn apply_changes(
        &mut self,
        _context: &Context<'_>,
        store: &VariableStore,
        pending: &mut Pending,
    ) -> Result<(), String> {
        if pending.tunables {
            self.load.set_params(params(store))?;
            pending.tunables = false;
        }
        if pending.inputs {
            self.load.set_flange_speed_signal(flange_speed(store))?;
            pending.inputs = false;
        }
        Ok(())
    }

    fn output(&mut self, variable: usize, store: &VariableStore) -> Value {
        let l = &self.load;
        Value::Real(match VARIABLES[variable].value_reference {
            VR_FLANGE_TAU => l.flange_torque(flange_speed(store).at(l.state().time)),
            VR_FLANGE_PHI => l.state().flange_angle,
            VR_LOAD_W => l.state().speed,
            VR_LOAD_PHI => l.state().angle,
            VR_LOAD_TAU => l.load_torque(),
            // Not reached: the layer asks only for outputs (the drift test checks that each has a value).
            _ => f64::NAN,
        })
    }

    /// The first time derivatives of the flange outputs: dφ_f/dt = ω_f and dτ_c/dt, with the flange speed and
    /// its derivative as set now (the torque follows a set speed at once).
    fn output_derivative(
        &mut self,
        variable: usize,
        _order: u32,
        store: &VariableStore,
    ) -> Result<f64, String> {
        let l = &self.load;
        let time = l.state().time;
        let flange = flange_speed(store);
        match VARIABLES[variable].value_reference {
            VR_FLANGE_PHI => Ok(flange.at(time)),
            VR_FLANGE_TAU => Ok(l.flange_torque_rate(&flange)),
            _ => Err(format!(
                "output \"{}\" has no time derivative: only the flange outputs flange.phi and flange.tau have one",
                VARIABLES[variable].name
            )),
        }
    }

    fn advance_to(&mut self, target: f64) -> Result<(), StepFailure> {
        self.load
            .advance_to(target)
            .map_err(|reason| StepFailure::Discard {
                time: self.load.state().time,
                reason,
            })
    }

    fmi::plain_data_snapshots!(SNAPSHOT_FORMAT);
}
