//! Everything the GearTrain archive holds besides the binaries, in the fixed order it is written:
//!
//! ```text
//! modelDescription.xml                      (the checked XML with the release attributes stamped in)
//! model.png                                 (the train's layout, drawn by gearsim's plot::layout)
//! binaries/<platform>/<modelIdentifier>.*   (given by the caller)
//! documentation/index.html                  (model, ports, modes, FMPy example, parameter file, variables,
//!                                            docs/MODEL.md rendered)
//! documentation/licenses/...                (the project's licence and every crate's licence texts)
//! resources/paper_case.toml                 (the paper's parameter set, commented; generated from the code)
//! resources/README.txt
//! extra/org.fmi-standard.fmi-ls-ref/...     (the reference result of the default experiment)
//! ```

use crate::documentation::{self, MODEL_DOC};
use crate::metadata::{self, Release};
use crate::model_description::CheckedDescription;
use crate::{licenses, params_doc};
use std::path::Path;
use std::process::Command;

/// The recorded default run (tests/golden_default_run.rs) shipped as the reference result.
const REFERENCE_CSV: &str = "tests/data/default_run.csv";
/// Where the reference result goes (the Reference-FMUs convention).
pub const REFERENCE_DIR: &str = "extra/org.fmi-standard.fmi-ls-ref";
/// The simulation of the recording: the DefaultExperiment step and tolerance over the first 0.05 s, every 10th
/// communication point recorded.
const REFERENCE_OPT: &str =
    "StartTime,0\nStopTime,0.05\nStepSize,1e-4\nRelTol,1e-6\nOutputInterval,1e-3\n";

const RESOURCES_README: &str = "Files placed here can be named in the params_file parameter by a relative path.\n\
paper_case.toml is the paper's parameter set with a comment on every key: copy it, edit it, and set\n\
params_file to the copy's name. documentation/index.html lists every key with its unit, range and default.\n";

fn read(root: &Path, relative: &str) -> Result<Vec<u8>, String> {
    std::fs::read(root.join(relative)).map_err(|e| format!("cannot read {relative}: {e}"))
}

/// The release attributes from the FMU crate's manifest and the source time.
pub fn release(root: &Path, epoch: i64) -> Result<Release, String> {
    let manifest: toml::Value =
        toml::from_str(&String::from_utf8_lossy(&read(root, "Cargo.toml")?))
            .map_err(|e| format!("Cargo.toml: {e}"))?;
    let package = &manifest["package"];
    let text = |key: &str| -> Result<String, String> {
        match &package[key] {
            toml::Value::String(s) => Ok(s.clone()),
            toml::Value::Array(a) => Ok(a
                .iter()
                .filter_map(|v| v.as_str())
                .collect::<Vec<_>>()
                .join(", ")),
            _ => Err(format!("Cargo.toml [package] has no {key}")),
        }
    };
    Ok(Release {
        version: text("version")?,
        authors: text("authors")?,
        license: text("license")?,
        epoch,
    })
}

/// Is `relative` tracked by git (then it must be readable; a missing tracked file is an error)?
fn tracked(root: &Path, relative: &str) -> bool {
    Command::new("git")
        .current_dir(root)
        .args(["ls-files", "--error-unmatch", relative])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// The rendered `docs/MODEL.md`: required once the repository has it, skipped while it does not exist.
fn model_doc(root: &Path) -> Result<Option<documentation::ModelDoc>, String> {
    match std::fs::read_to_string(root.join(MODEL_DOC)) {
        Ok(text) => Ok(Some(documentation::render_model_doc(&text))),
        Err(e) if tracked(root, MODEL_DOC) || e.kind() != std::io::ErrorKind::NotFound => {
            Err(format!("cannot read {MODEL_DOC}: {e}"))
        }
        Err(_) => Ok(None),
    }
}

/// All entries of the archive, `binaries` (path in the archive, bytes) in their place. `work_dir` holds the
/// drawn `model.png`.
pub fn entries(
    root: &Path,
    work_dir: &Path,
    xml: &str,
    checked: &CheckedDescription,
    release: &Release,
    targets: &[&str],
    binaries: Vec<(String, Vec<u8>)>,
) -> Result<Vec<(String, Vec<u8>)>, String> {
    let png = work_dir.join("model.png");
    gearsim::plot::layout::draw_layout(
        &geartrain::params::GearTrainParams::default(),
        &png,
        (960, 600),
    )
    .map_err(|e| e.to_string())?;
    let keys = params_doc::keys()?;
    let model_doc = model_doc(root)?;
    let mut entries = vec![
        (
            "modelDescription.xml".to_string(),
            metadata::stamp(xml, release)?.into_bytes(),
        ),
        (
            "model.png".to_string(),
            std::fs::read(&png).map_err(|e| format!("cannot read {}: {e}", png.display()))?,
        ),
    ];
    entries.extend(binaries);
    entries.push((
        "documentation/index.html".to_string(),
        documentation::index_html(checked, &keys, model_doc.as_ref()).into_bytes(),
    ));
    entries.extend(licenses::entries(&licenses::collect(root, targets)?));
    entries.push((
        "resources/paper_case.toml".to_string(),
        params_doc::paper_case_toml()?.into_bytes(),
    ));
    entries.push((
        "resources/README.txt".to_string(),
        RESOURCES_README.as_bytes().to_vec(),
    ));
    let id = &checked.model_identifier;
    entries.push((
        format!("{REFERENCE_DIR}/{id}_ref.csv"),
        read(root, REFERENCE_CSV)?,
    ));
    entries.push((
        format!("{REFERENCE_DIR}/{id}_ref.opt"),
        REFERENCE_OPT.as_bytes().to_vec(),
    ));
    Ok(entries)
}
