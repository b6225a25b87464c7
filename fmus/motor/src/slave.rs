//! The motor as a model of the generic FMI layer: parameters and the load torque from the importer's values, the
//! outputs from the motor's state.

use crate::description::*;
use drive::motor::{Motor, MotorParams, SpeedRamp};
use drive::ramp::InputSignal;
use fmi::model::{Context, Model, StepFailure};
use fmi::pending::Pending;
use fmi::variables::{Value, VariableStore};
use serde::{Deserialize, Serialize};

/// Incremented when the serialized motor state changes its meaning (2: the load torque's derivatives).
const SNAPSHOT_FORMAT: u32 = 2;

/// One running motor (its own FMU-state snapshot: plain data).
#[derive(Clone, Serialize, Deserialize)]
pub struct MotorSlave {
    motor: Motor,
}

/// The load torque input as the importer set it, with its derivatives.
fn load_torque(store: &VariableStore) -> InputSignal {
    let ([rate, curvature], anchor) = store.derivatives(VR_SHAFT_TAU);
    InputSignal {
        value: store.real(VR_SHAFT_TAU),
        anchor,
        rate,
        curvature,
    }
}

/// The motor's parameters as the importer set them.
fn params(store: &VariableStore) -> MotorParams {
    MotorParams {
        rotor_inertia: store.real(VR_ROTOR_J),
        torque_constant: store.real(VR_TORQUE_CONSTANT),
        kp: store.real(VR_CONTROLLER_KP),
        ki: store.real(VR_CONTROLLER_KI),
        torque_limit: store.real(VR_CONTROLLER_TORQUE_LIMIT),
        tracking_time: store.real(VR_CONTROLLER_TRACKING_TIME),
        setpoint: SpeedRamp {
            speed: store.real(VR_SETPOINT_SPEED),
            run_up_start: store.real(VR_SETPOINT_RUN_UP_START),
            run_up_duration: store.real(VR_SETPOINT_RUN_UP_DURATION),
            coast_down_start: store.real(VR_SETPOINT_COAST_DOWN_START),
            coast_down_duration: store.real(VR_SETPOINT_COAST_DOWN_DURATION),
        },
        max_step: store.real(VR_SOLVER_MAX_STEP),
    }
}

impl Model for MotorSlave {
    const DESCRIPTION: &'static Description = &DESCRIPTION;
    type Snapshot = Self;

    fn build(context: &Context<'_>, store: &mut VariableStore) -> Result<Self, String> {
        let start = context.experiment.start_time;
        let mut motor = Motor::new(
            params(store),
            start,
            store.real(VR_SHAFT_W_START),
            store.real(VR_SHAFT_TAU),
        )?;
        motor.set_load_torque_signal(load_torque(store))?;
        let ramp = motor.params().setpoint;
        context.event(&format!(
            "motor set up at t = {start} s: set-point {} rad/s, run-up from {} s over {} s",
            ramp.speed, ramp.run_up_start, ramp.run_up_duration
        ));
        Ok(MotorSlave { motor })
    }

    fn apply_changes(
        &mut self,
        _context: &Context<'_>,
        store: &VariableStore,
        pending: &mut Pending,
    ) -> Result<(), String> {
        if pending.tunables {
            self.motor.set_params(params(store))?;
            pending.tunables = false;
        }
        if pending.inputs {
            self.motor.set_load_torque_signal(load_torque(store))?;
            pending.inputs = false;
        }
        Ok(())
    }

    fn output(&mut self, variable: usize, _store: &VariableStore) -> Value {
        let m = &self.motor;
        Value::Real(match VARIABLES[variable].value_reference {
            VR_SHAFT_W => m.state().speed,
            VR_SHAFT_PHI => m.state().angle,
            VR_AIRGAP_TAU => m.airgap_torque(),
            VR_CURRENT => m.current(),
            VR_SETPOINT_W => m.speed_reference(),
            // Not reached: the layer asks only for outputs (the drift test checks that each has a value).
            _ => f64::NAN,
        })
    }

    /// The first time derivatives of the flange outputs: dφ/dt = ω and dω/dt = (τ_airgap − τ_load) / J.
    fn output_derivative(
        &mut self,
        variable: usize,
        _order: u32,
        _store: &VariableStore,
    ) -> Result<f64, String> {
        let m = &self.motor;
        match VARIABLES[variable].value_reference {
            VR_SHAFT_PHI => Ok(m.state().speed),
            VR_SHAFT_W => Ok(m.acceleration()),
            _ => Err(format!(
                "output \"{}\" has no time derivative: only the flange outputs shaft.phi and shaft.w have one",
                VARIABLES[variable].name
            )),
        }
    }

    fn advance_to(&mut self, target: f64) -> Result<(), StepFailure> {
        self.motor
            .advance_to(target)
            .map_err(|reason| StepFailure::Discard {
                time: self.motor.state().time,
                reason,
            })
    }

    fmi::plain_data_snapshots!(SNAPSHOT_FORMAT);
}
