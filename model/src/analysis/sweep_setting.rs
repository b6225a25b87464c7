//! How a bifurcation sweep starts each point: warm-start continuation up or down the parameter, or every point
//! from its own static solution (MODEL.md §13, "the sweep setting"). A setting of the sweep, not of the model: the
//! same parameters give the same single-point runs under every setting; only the start states differ.

use super::sweep::Direction;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The sweep setting of `gearsim bifurcation --sweep`, `geartrain.sweep(sweep=...)` and a study's `sweep` key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepSetting {
    /// Increasing parameter, each point from the end state of the one before (the paper's procedure, §5 step 4).
    #[default]
    ContinuationUp,
    /// Decreasing parameter, each point from the end state of the one before.
    ContinuationDown,
    /// Every point from its own static solution, as a plain loop of independent runs; visited in increasing order.
    FixedState,
}

impl SweepSetting {
    /// Every setting, the default first.
    pub const ALL: [SweepSetting; 3] = [
        SweepSetting::ContinuationUp,
        SweepSetting::ContinuationDown,
        SweepSetting::FixedState,
    ];

    /// The serde name, which is also the command-line value and the study key's value.
    pub fn name(self) -> &'static str {
        match self {
            SweepSetting::ContinuationUp => "continuation_up",
            SweepSetting::ContinuationDown => "continuation_down",
            SweepSetting::FixedState => "fixed_state",
        }
    }

    /// The setting of `name` (exact serde name).
    pub fn parse(name: &str) -> Option<SweepSetting> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The order the points are visited in.
    pub fn direction(self) -> Direction {
        match self {
            SweepSetting::ContinuationDown => Direction::Down,
            SweepSetting::ContinuationUp | SweepSetting::FixedState => Direction::Up,
        }
    }

    /// Whether a point starts from the end state of the point visited before it.
    pub fn continues(self) -> bool {
        self != SweepSetting::FixedState
    }
}

impl fmt::Display for SweepSetting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
