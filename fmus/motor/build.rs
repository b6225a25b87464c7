//! Build script: checks `modelDescription/modelDescription.xml` against the FMI 2.0 rules and generates the
//! variable table that `src/description.rs` includes (see the `fmi-build` crate).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    fmi_build::build("modelDescription/modelDescription.xml");
}
