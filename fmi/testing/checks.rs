//! Checks every FMU crate on the `fmi` layer runs against its own model description (included next to
//! `abi.rs`, see there): the declared `dependencies` of the outputs are the true ones, and fmi-rs (an independent
//! implementation of the FMI 2.0 rules) finds no problem.
#![allow(dead_code)]

use crate::fmi2_support::Fmu;
use crate::fmu_under_test::description::{Causality, Kind, VARIABLES};
use fmi::sys::fmi2Status;
use std::collections::BTreeSet;
use std::path::Path;

/// The model description as fmi-rs reads it, after asserting that fmi-rs finds no problem.
pub fn fmi_rs_description(xml: &Path) -> fmi_rs::model_description::fmi2::ModelDescription {
    let md = fmi_rs::model_description::fmi2::ModelDescription::from_path(xml)
        .expect("fmi-rs reads the model description");
    let problems: Vec<String> = md.validate().iter().map(|p| p.message.clone()).collect();
    assert!(problems.is_empty(), "fmi-rs found problems: {problems:#?}");
    assert_eq!(md.modelVariables.len(), VARIABLES.len());
    md
}

/// Set each Real input in turn (after initialisation, before any step) and read every Real output: the outputs that
/// change are exactly the ones whose `<Outputs>` entry lists that input in `dependencies`.
pub fn outputs_change_only_through_declared_dependencies(xml: &Path) {
    let md = fmi_rs_description(xml);
    let name_of = |index: u32| md.modelVariables[index as usize - 1].name.clone();
    let outputs: Vec<&_> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && v.kind == Kind::Real)
        .collect();
    let output_vrs: Vec<u32> = outputs.iter().map(|v| v.value_reference).collect();
    for input in VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Input && v.kind == Kind::Real)
    {
        let declared: BTreeSet<String> = md
            .outputs
            .iter()
            .filter(|u| {
                u.dependencies
                    .as_ref()
                    .expect("every output declares its dependencies")
                    .iter()
                    .any(|&d| name_of(d) == input.name)
            })
            .map(|u| name_of(u.index))
            .collect();
        let fmu = Fmu::new("dependencies");
        fmu.initialize();
        let before = fmu.get_real(&output_vrs).expect("outputs");
        assert_eq!(
            fmu.set_real(&[input.value_reference], &[7.25]),
            fmi2Status::fmi2OK,
            "{:?}",
            fmu.log()
        );
        let after = fmu.get_real(&output_vrs).expect("outputs");
        let changed: BTreeSet<String> = outputs
            .iter()
            .zip(before.iter().zip(&after))
            .filter(|(_, (b, a))| b.to_bits() != a.to_bits())
            .map(|(v, _)| v.name.to_string())
            .collect();
        assert_eq!(
            changed, declared,
            "setting input \"{}\" changed {changed:?} before the next step; <Outputs> declares {declared:?}",
            input.name
        );
    }
}
