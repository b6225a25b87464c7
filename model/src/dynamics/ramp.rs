//! Inputs that change within an integration call: each of the three inputs of the dynamics (the speed input, the
//! input torque, the output torque) as a polynomial of degree ≤ 2 in τ about its own anchor, so that a master's
//! input derivatives (`fmi2SetRealInputDerivatives`) act inside a communication step. A flat ramp leaves the
//! input exactly at its held value, so a run without derivatives takes the same arithmetic as before.

use serde::{Deserialize, Serialize};

use super::error::DynamicsError;

/// u(τ) = u_a + rate (τ − τ_a) + ½ curvature (τ − τ_a)², about the anchor τ_a; u_a is the held input value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Ramp {
    /// τ_a [-].
    pub anchor: f64,
    /// du/dτ at the anchor [unit].
    pub rate: f64,
    /// d²u/dτ² [unit].
    pub curvature: f64,
}

impl Ramp {
    /// True when the input is held (no derivative).
    #[inline]
    pub fn is_flat(&self) -> bool {
        self.rate == 0.0 && self.curvature == 0.0
    }

    /// The value at τ of an input held at `value` at the anchor (exactly `value` when flat).
    #[inline]
    pub fn value(&self, value: f64, tau: f64) -> f64 {
        if self.is_flat() {
            return value;
        }
        let s = tau - self.anchor;
        value + s * (self.rate + 0.5 * self.curvature * s)
    }

    /// du/dτ at τ.
    #[inline]
    pub fn slope(&self, tau: f64) -> f64 {
        self.rate + self.curvature * (tau - self.anchor)
    }

    /// Finite coefficients.
    pub fn is_finite(&self) -> bool {
        self.anchor.is_finite() && self.rate.is_finite() && self.curvature.is_finite()
    }
}

/// The ramps of the three inputs of a model: the speed input (Ω_I of the paper's model, the input flange speed
/// [rad/s] of `speed_torque`), the input torque and the output torque [N m] (per τ and per τ²).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Ramps {
    pub speed: Ramp,
    pub input_torque: Ramp,
    pub output_torque: Ramp,
}

impl Ramps {
    /// Every input held.
    #[inline]
    pub fn is_flat(&self) -> bool {
        self.speed.is_flat() && self.input_torque.is_flat() && self.output_torque.is_flat()
    }

    /// The ramps if every coefficient is finite; the error names the first ramp that is not.
    pub fn checked(self) -> Result<Self, DynamicsError> {
        for (name, ramp) in [
            ("speed ramp", self.speed),
            ("input torque ramp", self.input_torque),
            ("output torque ramp", self.output_torque),
        ] {
            if !ramp.is_finite() {
                return Err(DynamicsError::Input {
                    name,
                    value: f64::NAN,
                    allowed: "finite coefficients",
                });
            }
        }
        Ok(self)
    }
}
