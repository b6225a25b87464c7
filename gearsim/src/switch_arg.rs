//! The command line's values of a params switch (and of the sweep setting): the switch's serde names, taken from the model's `ALL` and `name`,
//! so that a switch reads the same in a parameter file and on the command line (`tests/switch_names.rs`).

use clap::builder::{PossibleValuesParser, TypedValueParser};
use geartrain::analysis::sweep_setting::SweepSetting;
use geartrain::params::ThermalMode;

/// `--flash m1`: a [`ThermalMode`] by its serde name (the arg's `ignore_case` applies).
pub fn thermal_mode() -> impl TypedValueParser<Value = ThermalMode> {
    switch(&ThermalMode::ALL, ThermalMode::name)
}

/// `--sweep fixed_state`: a [`SweepSetting`] by its serde name.
pub fn sweep_setting() -> impl TypedValueParser<Value = SweepSetting> {
    switch(&SweepSetting::ALL, SweepSetting::name)
}

/// A parser over the values `all`, each spelled `name(value)`; clap lists the names in `--help` and in the error
/// for any other word.
fn switch<T: Copy + Send + Sync + 'static>(
    all: &'static [T],
    name: fn(T) -> &'static str,
) -> impl TypedValueParser<Value = T> {
    PossibleValuesParser::new(all.iter().map(|&value| name(value))).try_map(move |word: String| {
        all.iter()
            .copied()
            .find(|&value| name(value).eq_ignore_ascii_case(&word))
            .ok_or_else(|| format!("\"{word}\" is none of the switch's values"))
    })
}
