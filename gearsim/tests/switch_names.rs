//! One name per switch value: the command line's values of a params switch (clap's `ValueEnum`, feature `clap`
//! of the model) are its serde names, in the order and number of the switch's `ALL`.

use clap::ValueEnum;
use geartrain::params::{FrictionKind, FrictionModel, ThermalMode};

#[test]
fn thermal_mode_has_one_name_in_files_and_on_the_command_line() {
    // clap's variant list comes from the enum's declaration, so it also checks that ALL misses no variant
    assert_eq!(ThermalMode::value_variants(), ThermalMode::ALL.as_slice());
    let names: Vec<&str> = ThermalMode::ALL.iter().map(|m| m.name()).collect();
    assert_eq!(names, ["off", "m1", "m2", "m3"]);
    for mode in ThermalMode::ALL {
        let clap_name = mode.to_possible_value().expect("no hidden value");
        assert_eq!(clap_name.get_name(), mode.name());
        assert_eq!(serde_json::to_value(mode).unwrap(), mode.name());
        assert_eq!(ThermalMode::from_str(mode.name(), false), Ok(mode));
    }
}

#[test]
fn friction_law_has_one_name_and_round_trips_its_model() {
    assert_eq!(FrictionKind::value_variants(), FrictionKind::ALL.as_slice());
    let names: Vec<&str> = FrictionKind::ALL.iter().map(|l| l.name()).collect();
    assert_eq!(names, ["benedict_kelley", "constant", "off"]);
    for law in FrictionKind::ALL {
        assert_eq!(law.to_possible_value().unwrap().get_name(), law.name());
        assert_eq!(serde_json::to_value(law).unwrap(), law.name());
        assert_eq!(law.with_mu(0.05).kind(), law);
    }
    assert_eq!(
        FrictionKind::Constant.with_mu(0.05),
        FrictionModel::Constant(0.05)
    );
    assert_eq!(FrictionModel::Constant(0.05).constant_mu(), Some(0.05));
    assert_eq!(FrictionModel::BenedictKelley.constant_mu(), None);
}
