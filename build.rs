//! Build script: reads modelDescription/modelDescription.xml and generates the Rust side of the variable table.
//! (Filled in by the FMU work; for now it only tracks the file.)
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
}
