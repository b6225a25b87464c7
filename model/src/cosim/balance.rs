//! The energy balance of the last communication step (MODEL.md §14.10): the mean power flows over the step (the
//! work the dynamics' quadrature integrated, divided by the step), the stored energy at its end and its mean rate
//! of change, and the efficiency η = W_out / (W_in − ΔE) of the step.

use crate::dynamics::{PowerFlows, Work};
use serde::{Deserialize, Serialize};

/// The balance the outputs `P_in`, `P_out`, `P_loss`, `Q_flow`, `E_stored` and `efficiency` report.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct StepBalance {
    /// Mean power into the gearbox, out of it, and dissipated inside over the last step [W] (before the first
    /// step: the instantaneous flows).
    pub input: f64,
    pub output: f64,
    pub loss: f64,
    /// The stored energy now [J].
    pub energy: f64,
    /// ΔE / Δt over the last step [W]; `None` before the first step.
    pub storage_rate: Option<f64>,
}

impl StepBalance {
    /// Before the first step: the instantaneous flows at the start state, no storage rate.
    pub fn at_start(flows: PowerFlows, energy: f64) -> Self {
        StepBalance {
            input: flows.input,
            output: flows.output,
            loss: flows.loss,
            energy,
            storage_rate: None,
        }
    }

    /// The step of `duration` [s] that did `work` and took the stored energy from `energy_start` to
    /// `energy_end` [J].
    pub fn of_step(duration: f64, work: Work, energy_start: f64, energy_end: f64) -> Self {
        StepBalance {
            input: work.input / duration,
            output: work.output / duration,
            loss: work.loss / duration,
            energy: energy_end,
            storage_rate: Some((energy_end - energy_start) / duration),
        }
    }

    /// η of the step: W_out / (W_in − ΔE) when power flows from the input to the output, W_in / (W_out + ΔE)
    /// when it flows back (the output flange drives), and 0 when no power flows through (standstill, or the
    /// supplied power does not exceed what is stored). Before the first step ΔE is unknown and the supplied
    /// power is taken as delivered + lost: P_out / (P_out + P_loss).
    pub fn efficiency(&self) -> f64 {
        let (p_in, p_out) = (self.input, self.output);
        let forward = match self.storage_rate {
            Some(rate) => p_in - rate,
            None => p_out + self.loss,
        };
        let backward = match self.storage_rate {
            Some(rate) => -(p_out + rate),
            None => -p_in + self.loss,
        };
        if forward > 0.0 && p_out >= 0.0 {
            p_out / forward
        } else if backward > 0.0 && p_in <= 0.0 {
            -p_in / backward
        } else {
            0.0
        }
    }
}
