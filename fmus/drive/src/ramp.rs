//! An input of the drive over a communication step, as a polynomial in time about the point where it was set, so
//! that a master's input derivatives act inside the step; with zero rates the input is held at exactly its value.

use serde::{Deserialize, Serialize};

/// u(t) = value + rate (t − anchor) + ½ curvature (t − anchor)².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputSignal {
    /// The value at the anchor [unit].
    pub value: f64,
    /// The time the value or a derivative was set [s].
    pub anchor: f64,
    /// du/dt at the anchor [unit/s].
    pub rate: f64,
    /// d²u/dt² [unit/s²].
    pub curvature: f64,
}

impl InputSignal {
    /// An input held at `value`.
    pub fn held(value: f64) -> Self {
        InputSignal {
            value,
            anchor: 0.0,
            rate: 0.0,
            curvature: 0.0,
        }
    }

    /// u(t) (exactly `value` when held).
    pub fn at(&self, t: f64) -> f64 {
        if self.rate == 0.0 && self.curvature == 0.0 {
            return self.value;
        }
        let s = t - self.anchor;
        self.value + s * (self.rate + 0.5 * self.curvature * s)
    }

    /// du/dt at t.
    pub fn slope(&self, t: f64) -> f64 {
        self.rate + self.curvature * (t - self.anchor)
    }

    /// Every coefficient finite; the message names the input `name` [unit].
    pub fn check(&self, name: &str, unit: &str) -> Result<(), String> {
        crate::finite(name, self.value, unit)?;
        crate::finite(&format!("the anchor time of {name}"), self.anchor, "s")?;
        crate::finite(&format!("d({name})/dt"), self.rate, &format!("{unit}/s"))?;
        crate::finite(
            &format!("d2({name})/dt2"),
            self.curvature,
            &format!("{unit}/s2"),
        )
    }
}
