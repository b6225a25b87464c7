//! The model description as data: parse an FMU crate's `modelDescription/modelDescription.xml` (serde-xml-rs),
//! check it against the FMI 2.0 rules that importers enforce, and generate the Rust variable table that the `fmi`
//! layer reads.
//!
//! Used by every FMU crate's `build.rs` through [`build`] (a broken rule fails the build with a message naming the
//! variable), by `xtask` (packaging and documentation) and by `tests/model_description.rs` (which feeds it broken
//! variants of the file and checks the messages).
//!
//! One file per job: `parse.rs` reads the XML into [`ModelDescription`], `check.rs` applies the rules and returns
//! a [`CheckedDescription`] (`checked.rs`), `generate.rs` writes the table and the enumeration bindings, and
//! `names.rs` holds the Rust names of the generated constants, which the check also keeps free of collisions.
//! `fmi3.rs` derives the FMI 3.0 twin from the same checked description: its Rust table (appended to the generated
//! file) and its XML (packaged by xtask).

mod check;
mod checked;
pub mod fmi3;
mod generate;
mod names;
mod parse;

pub use check::check;
pub use checked::{BaseType, CheckedDescription, CheckedVariable, Enumeration};
pub use generate::{EnumBinding, generate, generate_bindings, set_rules};
pub use names::{const_name, enum_const_name, variant_name};
pub use parse::*;

use std::path::{Path, PathBuf};

/// The whole job of an FMU crate's build script: read `xml` (relative to the crate), check it, and write
/// `$OUT_DIR/model_description.rs`, which the crate includes after `use fmi::description::*;`. A broken rule
/// ends the build with one line per rule and the file to edit.
pub fn build(xml: &str) {
    build_with(xml, &[]);
}

/// [`build`], with the enumeration types in `bindings` bound to the model's enums.
pub fn build_with(xml: &str, bindings: &[EnumBinding]) {
    println!("cargo:rerun-if-changed={xml}");
    reproducible_dll();
    let fail = |lines: Vec<String>| -> ! {
        eprintln!("error: {xml} breaks {} FMI 2.0 rule(s):", lines.len());
        for line in &lines {
            eprintln!("  - {line}");
        }
        eprintln!(
            "Edit {xml} (see {}).",
            Path::new(xml).with_file_name("README.md").display()
        );
        std::process::exit(1);
    };
    let checked = read_and_check(Path::new(xml)).unwrap_or_else(|e| fail(e));
    let mut code = generate(&checked);
    code.push_str(&generate_bindings(&checked, bindings).unwrap_or_else(|e| fail(e)));
    code.push_str(&fmi3::generate_table(&checked).unwrap_or_else(|e| fail(e)));
    let out_dir =
        PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR for build scripts"));
    let path = out_dir.join("model_description.rs");
    std::fs::write(&path, code)
        .unwrap_or_else(|e| fail(vec![format!("cannot write {}: {e}", path.display())]));
}

/// A win64 DLL linked by GNU ld carries the link time in its PE header and export directory; without it two builds
/// of one commit give the same bytes (the packaging's strip writes the source time into the header).
fn reproducible_dll() {
    let var = |name: &str| std::env::var(name).unwrap_or_default();
    if var("CARGO_CFG_TARGET_OS") == "windows" && var("CARGO_CFG_TARGET_ENV") == "gnu" {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--no-insert-timestamp");
    }
}

/// Read, parse and check one `modelDescription.xml`; `Err` lists every broken rule.
pub fn read_and_check(path: &Path) -> Result<CheckedDescription, Vec<String>> {
    let xml = std::fs::read_to_string(path)
        .map_err(|e| vec![format!("cannot read {}: {e}", path.display())])?;
    let md = parse(&xml).map_err(|e| vec![e])?;
    check(&md)
}
