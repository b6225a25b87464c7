//! Build script: reads `modelDescription/modelDescription.xml`, checks it against the FMI 2.0 rules (unique names and
//! value references, legal causality/variability/initial, declared units, a consistent ModelStructure) and writes
//! `$OUT_DIR/model_description.rs` (value-reference constants, per-variable set rules, GUID, model identifier),
//! which `src/fmi2/description.rs` includes. A broken rule fails the build with a message naming the variable.
//!
//! The enumeration types are bound to the model's enums of the same switches: the generated conversions match
//! every item to the variant of its name and every variant to its item, so an item or a variant added on one side
//! only fails to compile until it is handled on the other.

use fmi_build::EnumBinding;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    fmi_build::build_with(
        "modelDescription/modelDescription.xml",
        &[
            EnumBinding {
                type_name: "ThermalMode",
                rust_enum: "geartrain::params::ThermalMode",
                // no flash temperature is the Boolean `flash`, not an item
                outside: &["Off"],
            },
            EnumBinding {
                type_name: "FrictionModel",
                rust_enum: "geartrain::params::FrictionKind",
                outside: &[],
            },
            EnumBinding {
                type_name: "ExcitationInput",
                rust_enum: "geartrain::cosim::Excitation",
                outside: &[],
            },
            EnumBinding {
                type_name: "ContactState",
                rust_enum: "geartrain::cosim::ContactState",
                outside: &[],
            },
        ],
    );
}
