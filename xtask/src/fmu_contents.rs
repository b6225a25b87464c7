//! What the GearTrain archive holds besides the model description, the binaries and the licences (which every FMU
//! of `fmus.rs` gets), in the fixed order it is written:
//!
//! ```text
//! model.png                                 (the train's layout, drawn by gearsim's plot::layout)
//! documentation/index.html                  (model, ports, modes, FMPy example, parameter file, variables,
//!                                            docs/MODEL.md rendered)
//! resources/paper_case.toml                 (the paper's parameter set, commented; generated from the code)
//! resources/README.txt
//! extra/org.fmi-standard.fmi-ls-ref/...     (the reference result of the default experiment)
//! ```

use crate::documentation::{self, MODEL_DOC};
use crate::model_description::CheckedDescription;
use crate::params_doc;
use std::path::Path;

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

/// The rendered `docs/MODEL.md`, which the page needs (its references point into it).
fn model_doc(root: &Path) -> Result<documentation::ModelDoc, String> {
    let text = std::fs::read_to_string(root.join(MODEL_DOC)).map_err(|e| {
        format!("cannot read {MODEL_DOC} (rendered into documentation/index.html): {e}")
    })?;
    Ok(documentation::render_model_doc(&text))
}

/// The entries (path in the archive, bytes). `work_dir` holds the drawn `model.png`.
pub fn entries(
    root: &Path,
    work_dir: &Path,
    checked: &CheckedDescription,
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
            "model.png".to_string(),
            std::fs::read(&png).map_err(|e| format!("cannot read {}: {e}", png.display()))?,
        ),
        (
            "documentation/index.html".to_string(),
            documentation::index_html(checked, &keys, &model_doc).into_bytes(),
        ),
    ];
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
