//! GearTrain as a model of the generic FMI layer: builds the co-simulation facade from the importer's values, hands
//! it inputs and tunable parameters at communication points, and reads its outputs.

use super::description::*;
use super::variables::{
    GearTrainValues, OutputSlots, VariableStore, check_strictly_positive, output_value,
};
use fmi::model::{Context, Model, StepFailure};
use fmi::pending::Pending;
use fmi::variables::Value;
use geartrain::cosim::{
    CoSimError, CoSimulation, InputChange, ParameterChange, ParameterValues, Snapshot,
};

/// One running GearTrain model: the co-simulation and where each output variable reads its value.
pub struct GearTrainSlave {
    cosim: CoSimulation,
    slots: OutputSlots,
}

impl Model for GearTrainSlave {
    const DESCRIPTION: &'static Description = &DESCRIPTION;
    type Snapshot = Snapshot;

    fn check_description() -> Result<(), String> {
        OutputSlots::new().map(|_| ())
    }

    fn check_value(variable: &VariableInfo, value: &Value) -> Result<(), String> {
        check_strictly_positive(variable, value)
    }

    fn build(context: &Context<'_>, store: &mut VariableStore) -> Result<Self, String> {
        let experiment = context.experiment;
        let configuration = store.configuration(context.resources, experiment.tolerance)?;
        if let Some(file) = &configuration.params_file {
            context.event(&format!("loading the parameter set {}", file.display()));
        }
        let mut cosim = CoSimulation::new(&configuration, &store.inputs(), experiment.start_time)
            .map_err(|e| format!("cannot set up the model: {e}"))?;
        cosim
            .set_input_ramps(&store.input_ramps())
            .map_err(|e| format!("input derivatives rejected: {e}"))?;
        match store.oil_temperature() {
            Some(kelvin) => {
                cosim
                    .set_oil_temperature(kelvin)
                    .map_err(|e| format!("cannot set up the model: {e}"))?;
            }
            // The parameter set's bulk temperature is the oil temperature in use.
            None => store.replace(
                store.position(VR_T_OIL, Kind::Real),
                Value::Real(cosim.oil_temperature()),
            ),
        }
        store.write_back(&cosim.parameter_values(), cosim.ports());
        context.event(&format!(
            "mesh tables built; static solution at t = {} s, omega_e = {} rad/s",
            experiment.start_time,
            cosim.outputs().real[0]
        ));
        Ok(GearTrainSlave {
            cosim,
            slots: OutputSlots::new()?,
        })
    }

    fn apply_changes(
        &mut self,
        context: &Context<'_>,
        store: &VariableStore,
        pending: &mut Pending,
    ) -> Result<(), String> {
        let cosim = &mut self.cosim;
        if pending.tunables {
            let solver = store.solver(context.experiment.tolerance)?;
            cosim
                .set_solver(solver)
                .map_err(|e| format!("solver parameters rejected: {e}"))?;
            let fidelity = store.fidelity()?;
            if cosim
                .set_fidelity(fidelity)
                .map_err(|e| format!("fidelity rejected at t = {} s: {e}", context.time))?
            {
                context.event(&format!(
                    "t = {} s: fidelity changed to {fidelity:?}; state mapped, integrator restarted",
                    context.time
                ));
            }
            let tunables = store.parameter_values()?;
            let in_use = cosim.parameter_values();
            let change = cosim.set_tunables(&tunables).map_err(|e| {
                format!("tunable parameters rejected at t = {} s: {e}", context.time)
            })?;
            context.event(&tunables_message(context.time, &tunables, &in_use, change));
            pending.tunables = false;
        }
        if pending.inputs {
            let t_oil = store.real(VR_T_OIL);
            let changed = cosim
                .set_oil_temperature(t_oil)
                .map_err(|e| format!("T_oil rejected at t = {} s: {e}", context.time))?;
            if changed {
                context.event(&format!(
                    "t = {} s: T_oil = {t_oil} K; the tribology and flash-temperature rows rebuilt",
                    context.time
                ));
            }
            let inputs = store.inputs();
            let ramps = store.input_ramps();
            // Inputs set again to the values and derivatives they have change nothing (and keep the integrator's
            // derivative).
            let change = if inputs == *cosim.inputs() && ramps == *cosim.input_ramps() {
                InputChange {
                    tables_rebuilt: false,
                }
            } else {
                let change = cosim
                    .set_inputs(&inputs)
                    .map_err(|e| format!("inputs rejected at t = {} s: {e}", context.time))?;
                cosim.set_input_ramps(&ramps).map_err(|e| {
                    format!("input derivatives rejected at t = {} s: {e}", context.time)
                })?;
                change
            };
            if change.tables_rebuilt {
                context.event(&format!(
                    "t = {} s: crack input changed to length = {} m, angle = {} rad; mesh tables rebuilt",
                    context.time, inputs.crack_length, inputs.crack_angle
                ));
            }
            pending.inputs = false;
        }
        Ok(())
    }

    /// In `speed_torque` a new `w_in` acts on `input_shaft.w` and `.tau` at once (their declared dependencies);
    /// new input derivatives act on the output derivatives at once (`input_shaft.w`'s is `w_in`'s there).
    fn stage_inputs(&mut self, store: &VariableStore) {
        self.cosim.stage_inputs(&store.inputs());
        // The layer stored only finite derivatives, which the facade accepts.
        let _ = self.cosim.set_input_ramps(&store.input_ramps());
    }

    fn output(&mut self, variable: usize, _store: &VariableStore) -> Value {
        match self.slots.get(variable) {
            Some(slot) => output_value(&mut self.cosim, slot),
            // Not reached: the layer asks only for outputs, and every output has a slot.
            None => Value::Real(f64::NAN),
        }
    }

    /// The first time derivatives of the flange outputs `input_shaft.*` and `output_shaft.*`.
    fn output_derivative(
        &mut self,
        variable: usize,
        _order: u32,
        _store: &VariableStore,
    ) -> Result<f64, String> {
        let rates = self.cosim.flange_rates();
        match VARIABLES[variable].value_reference {
            VR_INPUT_SHAFT_PHI => Ok(rates.input_angle),
            VR_INPUT_SHAFT_W => Ok(rates.input_speed),
            VR_INPUT_SHAFT_TAU => Ok(rates.input_torque),
            VR_OUTPUT_SHAFT_PHI => Ok(rates.output_angle),
            VR_OUTPUT_SHAFT_W => Ok(rates.output_speed),
            VR_OUTPUT_SHAFT_TAU => Ok(rates.output_torque),
            _ => Err(format!(
                "output \"{}\" has no time derivative: only the flange outputs input_shaft.* and output_shaft.* have one",
                VARIABLES[variable].name
            )),
        }
    }

    fn advance_to(&mut self, target: f64) -> Result<(), StepFailure> {
        match self.cosim.advance_to(target) {
            Ok(()) => Ok(()),
            Err(CoSimError::StepFailed { time, reason }) => {
                Err(StepFailure::Discard { time, reason })
            }
            Err(e) => Err(StepFailure::Error(e.to_string())),
        }
    }

    fn snapshot(&self) -> Snapshot {
        self.cosim.snapshot()
    }

    fn from_snapshot(snapshot: &Snapshot) -> Self {
        GearTrainSlave {
            cosim: CoSimulation::from_snapshot(snapshot),
            // Checked at fmi2Instantiate, so it cannot fail here.
            slots: OutputSlots::new().unwrap_or(OutputSlots::empty()),
        }
    }

    fn snapshot_to_bytes(snapshot: &Snapshot) -> Vec<u8> {
        snapshot.to_bytes()
    }

    fn snapshot_from_bytes(bytes: &[u8]) -> Result<Snapshot, String> {
        Snapshot::from_bytes(bytes).map_err(|e| e.to_string())
    }
}

/// What a change of the tunable parameters did, for the log.
fn tunables_message(
    time: f64,
    tunables: &ParameterValues,
    in_use: &ParameterValues,
    change: ParameterChange,
) -> String {
    if !change.changed {
        let note = if tunables.mu_constant != in_use.mu_constant {
            " (friction.mu_constant acts only with friction_model = constant)"
        } else {
            ""
        };
        return format!(
            "t = {time} s: tunable parameters set to the values in use{note}; nothing changes"
        );
    }
    let effect = if change.rows_rebuilt {
        "mesh tables rebuilt (mu enters the friction and flash temperature rows)"
    } else {
        "damping, backlash and excitation groups updated, table rows kept"
    };
    format!(
        "t = {time} s: tunable parameters changed to damping_ratio = {}, backlash = {:?} m, te_amplitude = {:?} m, \
         friction.mu_constant = {}; {effect}",
        tunables.damping_ratio, tunables.half_backlash, tunables.te_amplitude, tunables.mu_constant
    )
}
