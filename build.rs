//! Build script: reads `modelDescription/modelDescription.xml`, checks it against the FMI 2.0 rules (unique names and
//! value references, legal causality/variability/initial, declared units, a consistent ModelStructure) and writes
//! `$OUT_DIR/model_description.rs` (value-reference constants, per-variable set rules, GUID, model identifier),
//! which `src/fmi2/description.rs` includes. A broken rule fails the build with a message naming the variable.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    fmi_build::build("modelDescription/modelDescription.xml");
}
