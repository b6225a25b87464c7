//! Build script: reads `modelDescription/modelDescription.xml`, checks it against the FMI 2.0 rules (unique names and
//! value references, legal causality/variability/initial, declared units, a consistent ModelStructure) and writes
//! `$OUT_DIR/model_description.rs` (value-reference constants, per-variable set rules, GUID, model identifier),
//! which `src/fmi2/description.rs` includes. A broken rule fails the build with a message naming the variable.

#[path = "build/model_description.rs"]
mod model_description;

use std::path::PathBuf;

const XML: &str = "modelDescription/modelDescription.xml";

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=build/model_description.rs");
    println!("cargo:rerun-if-changed={XML}");

    let fail = |lines: Vec<String>| -> ! {
        eprintln!("error: {XML} breaks {} FMI 2.0 rule(s):", lines.len());
        for line in &lines {
            eprintln!("  - {line}");
        }
        eprintln!("Edit {XML} (see modelDescription/README.md).");
        std::process::exit(1);
    };
    let xml = std::fs::read_to_string(XML)
        .unwrap_or_else(|e| fail(vec![format!("cannot read {XML}: {e}")]));
    let md = model_description::parse(&xml).unwrap_or_else(|e| fail(vec![e]));
    let checked = model_description::check(&md).unwrap_or_else(|errors| fail(errors));
    let code = model_description::generate(&checked);

    let out_dir =
        PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR for build scripts"));
    let path = out_dir.join("model_description.rs");
    std::fs::write(&path, code)
        .unwrap_or_else(|e| fail(vec![format!("cannot write {}: {e}", path.display())]));
}
