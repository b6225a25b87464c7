//! The ranges of the parameter-file fields whose bounds are constants, declared once as data: the table
//! [`FIELD_RANGES`] is what `GearTrainParams::check_fields` enforces, what the shipped parameter documentation
//! (`cargo xtask fmu`: `documentation/index.html`, `resources/paper_case.toml`) prints, and what the FMU's
//! `min`/`max` of the same quantities are tested against (`tests/model_description.rs`). Ranges that depend on other
//! fields (a bore below the root radius, the dedendum above the addendum, the crack below the tooth's q_max) stay
//! in the checks of `params.rs`, with their text in the field's doc comment.

use crate::params::ParamError;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

/// One end of a range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum End {
    /// The value itself is outside.
    Open(f64),
    /// The value itself is inside.
    Closed(f64),
}

impl End {
    pub fn value(self) -> f64 {
        match self {
            End::Open(v) | End::Closed(v) => v,
        }
    }
}

/// The range of one field (or of every element of a per-mesh array, or of one field of every gear).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldRange {
    /// The dotted key of the parameter file; `*` stands for any gear (`gears.*.module`).
    pub key: &'static str,
    pub low: End,
    pub high: End,
    /// The unit, as the parameter documentation writes it (empty for a dimensionless field).
    pub unit: &'static str,
    /// The field is a per-mesh array and the range holds for each element.
    pub each: bool,
    /// What the documentation adds after the range (empty: nothing).
    pub note: &'static str,
}

const fn field(key: &'static str, low: End, high: End, unit: &'static str) -> FieldRange {
    FieldRange {
        key,
        low,
        high,
        unit,
        each: false,
        note: "",
    }
}

const fn each(key: &'static str, low: End, high: End, unit: &'static str) -> FieldRange {
    FieldRange {
        each: true,
        ..field(key, low, high, unit)
    }
}

const fn noted(range: FieldRange, note: &'static str) -> FieldRange {
    FieldRange { note, ..range }
}

use End::{Closed, Open};

/// Absolute zero [°C]: the open lower end of every temperature.
const ABSOLUTE_ZERO: f64 = -273.15;

/// Every constant range of the parameter file, in file order.
pub const FIELD_RANGES: &[FieldRange] = &[
    field("gears.*.module", Open(0.0), Open(1.0), "m"),
    field("gears.*.face_width", Open(0.0), Open(1.0), "m"),
    field("gears.*.inertia", Open(0.0), Open(f64::INFINITY), "kg m²"),
    field("gears.pressure_angle", Open(0.0), Open(FRAC_PI_4), "rad"),
    field("gears.addendum_coefficient", Open(0.0), Closed(2.0), ""),
    field(
        "gears.carrier_body_inertia",
        Open(0.0),
        Open(f64::INFINITY),
        "kg m²",
    ),
    field(
        "gears.carrier_inertia",
        Open(0.0),
        Open(f64::INFINITY),
        "kg m²",
    ),
    field("material.elastic_modulus", Open(0.0), Open(1e13), "Pa"),
    field("material.poisson_ratio", Closed(0.0), Open(0.5), ""),
    field("material.density", Open(0.0), Open(f64::INFINITY), ""),
    field(
        "material.thermal_conductivity",
        Open(0.0),
        Open(f64::INFINITY),
        "",
    ),
    field("material.specific_heat", Open(0.0), Open(f64::INFINITY), ""),
    field(
        "material.expansion_coefficient",
        Closed(0.0),
        Open(1e-3),
        "",
    ),
    field("lubricant.viscosity", Open(0.0), Open(10.0), "Pa s"),
    noted(
        field("lubricant.roughness", Closed(0.0), Open(1e-5), "m"),
        "and S_a < 50 in the chosen roughness unit",
    ),
    field("lubricant.mu_max", Closed(0.0), Closed(1.0), ""),
    field("lubricant.sliding_speed_min", Open(0.0), Closed(1.0), "m/s"),
    field("lubricant.flash_coefficient", Open(0.0), Closed(10.0), ""),
    field(
        "lubricant.half_width_coefficient",
        Open(0.0),
        Closed(10.0),
        "",
    ),
    field("operating.input_torque", Open(0.0), Open(1e5), "N m"),
    field("operating.output_torque", Open(0.0), Open(1e7), "N m"),
    field("operating.motor_frequency", Open(0.0), Open(1e4), "Hz"),
    field("operating.damping_ratio", Closed(0.0), Closed(1.0), ""),
    each("operating.te_amplitude", Closed(0.0), Open(1e-3), "m"),
    each("operating.half_backlash", Open(0.0), Open(1e-3), "m"),
    field(
        "operating.shaft_temperature",
        Open(ABSOLUTE_ZERO),
        Open(1000.0),
        "°C",
    ),
    field(
        "operating.base_circle_temperature",
        Open(ABSOLUTE_ZERO),
        Open(1000.0),
        "°C",
    ),
    field(
        "operating.initial_surface_temperature",
        Open(ABSOLUTE_ZERO),
        Open(1000.0),
        "°C",
    ),
    field(
        "operating.bulk_temperature",
        Open(ABSOLUTE_ZERO),
        Open(1000.0),
        "°C",
    ),
    field("options.kappa_th", Closed(0.0), Closed(100.0), ""),
    field("options.friction.constant", Closed(0.0), Closed(1.0), ""),
    noted(
        field("crack.angle", Open(0.0), Open(FRAC_PI_2), "rad"),
        "paper 70° = 1.2217 rad",
    ),
];

/// The range of `key` (a dotted key of the parameter file; a gear's field matches its `gears.*.` row).
pub fn field_range(key: &str) -> Option<&'static FieldRange> {
    let gear_pattern = key
        .strip_prefix("gears.")
        .and_then(|rest| rest.split_once('.'))
        .map(|(_, field)| format!("gears.*.{field}"));
    FIELD_RANGES
        .iter()
        .find(|r| r.key == key || Some(r.key) == gear_pattern.as_deref())
}

/// A bound as the documentation and the error messages write it (`1e-3`, `π/4`, `∞`).
fn shown(v: f64) -> String {
    let named = [
        (f64::INFINITY, "∞"),
        (FRAC_PI_4, "π/4"),
        (FRAC_PI_2, "π/2"),
        (TAU, "2π"),
    ];
    if let Some((_, name)) = named.iter().find(|(x, _)| *x == v) {
        return name.to_string();
    }
    if v != 0.0 && (v.abs() >= 1e4 || v.abs() < 1e-2) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

impl FieldRange {
    /// The interval, `(0, 1e-3)`.
    pub fn interval(&self) -> String {
        let (open, low) = match self.low {
            Open(v) => ("(", v),
            Closed(v) => ("[", v),
        };
        let (close, high) = match self.high {
            Open(v) => (")", v),
            Closed(v) => ("]", v),
        };
        format!("{open}{}, {}{close}", shown(low), shown(high))
    }

    /// The range as the parameter documentation writes it: `(0, 1e-3) m each`, with the note in parentheses.
    pub fn text(&self) -> String {
        let mut text = self.interval();
        if !self.unit.is_empty() {
            text.push(' ');
            text.push_str(self.unit);
        }
        if self.each {
            text.push_str(" each");
        }
        if !self.note.is_empty() {
            text.push_str(&format!(" ({})", self.note));
        }
        text
    }

    pub fn contains(&self, value: f64) -> bool {
        let above = match self.low {
            Open(v) => value > v,
            Closed(v) => value >= v,
        };
        let below = match self.high {
            Open(v) => value < v,
            Closed(v) => value <= v,
        };
        above && below
    }

    /// `value` finite and inside, or the error naming `name` (the key, or an element of it), the value and the
    /// interval.
    pub fn check(&self, name: &str, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotFinite {
                name: name.to_string(),
                value,
                range: self.interval(),
            });
        }
        if self.contains(value) {
            Ok(())
        } else {
            Err(ParamError::OutOfRange {
                name: name.to_string(),
                value,
                range: self.interval(),
            })
        }
    }
}

/// Checks `value` of `name` against the table row of `key` (`name` = `key`, or an element such as
/// `operating.te_amplitude[2] (sp)`, or a gear's field).
pub(crate) fn check(key: &str, name: &str, value: f64) -> Result<(), ParamError> {
    match field_range(key) {
        Some(range) => range.check(name, value),
        None => unreachable!("{key} has no row in FIELD_RANGES"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_unique_and_intervals_not_empty() {
        for (i, r) in FIELD_RANGES.iter().enumerate() {
            assert!(
                FIELD_RANGES[..i].iter().all(|s| s.key != r.key),
                "{} twice",
                r.key
            );
            assert!(r.low.value() < r.high.value(), "{}", r.key);
        }
    }

    #[test]
    fn the_text_shows_open_and_closed_ends_and_named_bounds() {
        let r = field_range("operating.half_backlash").unwrap();
        assert_eq!(r.text(), "(0, 1e-3) m each");
        assert_eq!(
            field_range("gears.pressure_angle").unwrap().interval(),
            "(0, π/4)"
        );
        assert_eq!(
            field_range("gears.i1.module").unwrap().key,
            "gears.*.module"
        );
        assert_eq!(
            field_range("operating.damping_ratio").unwrap().interval(),
            "[0, 1]"
        );
        assert!(field_range("gears.i1.teeth").is_none());
    }

    #[test]
    fn check_accepts_the_closed_end_and_refuses_the_open_one() {
        let r = field_range("material.poisson_ratio").unwrap();
        assert!(r.check("p", 0.0).is_ok());
        let e = r.check("p", 0.5).unwrap_err().to_string();
        assert!(
            e.contains("p") && e.contains("0.5") && e.contains("[0, 0.5)"),
            "{e}"
        );
        assert!(matches!(
            r.check("p", f64::NAN),
            Err(ParamError::NotFinite { .. })
        ));
    }
}
