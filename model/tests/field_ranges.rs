//! The table of constant ranges (`geartrain::ranges::FIELD_RANGES`) is what `GearTrainParams::check_fields`
//! enforces: for every row, a value just outside each end is refused with an error naming the field and the
//! table's interval, and a closed end itself is not refused for its range. A check that drifts from the table
//! fails here.

use geartrain::params::{GearTrainParams, ParamError};
use geartrain::ranges::{End, FIELD_RANGES, FieldRange};
use serde_json::{Value, json};

/// The default parameters with the crack set (so that `crack.*` rows are checked), as JSON.
fn base() -> Value {
    let p = GearTrainParams {
        crack: Some(geartrain::params::Crack {
            length: 0.5e-3,
            angle: 70f64.to_radians(),
        }),
        ..GearTrainParams::default()
    };
    serde_json::to_value(p).unwrap()
}

/// The set with the row's field (the first gear, the first array element) at `value`.
fn with_value(row: &FieldRange, value: f64) -> GearTrainParams {
    let mut v = base();
    let key = row.key.replace("gears.*.", "gears.i1.");
    let path: Vec<&str> = key.split('.').collect();
    let (last, parents) = path.split_last().unwrap();
    let mut slot = &mut v;
    for p in parents {
        slot = &mut slot[*p];
    }
    if key == "options.friction.constant" {
        v["options"]["friction"] = json!({ "constant": value });
    } else if row.each {
        slot[*last][0] = json!(value);
    } else {
        slot[*last] = json!(value);
    }
    serde_json::from_value(v).unwrap()
}

/// The name of the field an out-of-range error is about, if it is one.
fn refused_field(p: &GearTrainParams) -> Option<(String, String)> {
    match p.check_fields() {
        Err(ParamError::OutOfRange { name, range, .. }) => Some((name, range)),
        _ => None,
    }
}

/// A value just beyond `end`, on the outside when `outward` is the direction away from the interval.
fn beyond(end: End, outward: f64) -> Option<f64> {
    let v = end.value();
    if !v.is_finite() {
        return None;
    }
    Some(match end {
        End::Closed(v) => v + outward * 1e-9 * v.abs().max(1e-12),
        End::Open(v) => v,
    })
}

#[test]
fn every_row_is_enforced_at_both_ends() {
    for row in FIELD_RANGES {
        let field = row.key.replace("gears.*.", "gears.i1.");
        for (end, outward) in [(row.low, -1.0), (row.high, 1.0)] {
            let Some(value) = beyond(end, outward) else {
                continue;
            };
            let (name, range) = refused_field(&with_value(row, value))
                .unwrap_or_else(|| panic!("{field} = {value} was not refused"));
            assert!(
                name.starts_with(&field),
                "{field} = {value}: the error names {name}"
            );
            assert_eq!(range, row.interval(), "{field}");
            if let End::Closed(v) = end {
                let at_end = refused_field(&with_value(row, v));
                assert!(
                    at_end
                        .as_ref()
                        .is_none_or(|(name, _)| !name.starts_with(&field)),
                    "{field} = {v} (a closed end) refused: {at_end:?}"
                );
            }
        }
    }
}
