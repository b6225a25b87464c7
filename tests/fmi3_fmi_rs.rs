//! fmi-rs 0.3.4, an independent FMI 3.0 importer, on the FMI 3.0 GearTrain: its validation of the generated model
//! description finds no problem, and it loads the archive (the generated description and this build's library
//! under `binaries/x86_64-linux/`, as `cargo xtask fmu` packages them), instantiates it, steps the default case
//! and reads every element of an array of four, equal to the recording of `tests/data/default_run.csv`.

use fmi_rs::fmi3::builder::FMU3Builder;
use fmi_rs::fmi3::types::fmi3Status;
use std::io::Write;
use std::path::{Path, PathBuf};

const MODEL_DESCRIPTION: &str = "modelDescription/modelDescription.xml";

fn fmi3_model_description() -> String {
    let xml =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(MODEL_DESCRIPTION))
            .unwrap();
    fmi_build::fmi3::model_description(&xml).unwrap_or_else(|e| panic!("{e:#?}"))
}

/// This build's GearTrain library: beside the test binary's `deps/` folder.
fn library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().and_then(Path::parent).unwrap();
    dir.join(format!(
        "{}geartrain_fmu{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ))
}

/// The FMI 3.0 archive for this platform, written into `dir`.
fn archive(dir: &Path) -> PathBuf {
    let tuple = format!("{}-{}", std::env::consts::ARCH, std::env::consts::OS);
    let path = dir.join("GearTrain-fmi3.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let options =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    let entries: [(String, Vec<u8>); 3] = [
        (
            "modelDescription.xml".into(),
            fmi3_model_description().into_bytes(),
        ),
        (
            format!("binaries/{tuple}/GearTrain{}", std::env::consts::DLL_SUFFIX),
            std::fs::read(library()).unwrap(),
        ),
        (
            "resources/README.txt".into(),
            b"GearTrain resources\n".to_vec(),
        ),
    ];
    for (name, bytes) in entries {
        zip.start_file(name, options).unwrap();
        zip.write_all(&bytes).unwrap();
    }
    zip.finish().unwrap();
    path
}

#[test]
fn fmi_rs_validates_the_generated_model_description() {
    let md =
        fmi_rs::model_description::fmi3::ModelDescription::from_string(&fmi3_model_description())
            .expect("fmi-rs reads the FMI 3.0 model description");
    let problems = md.validate();
    assert!(problems.is_empty(), "fmi-rs found problems: {problems:#?}");
}

#[test]
fn fmi_rs_loads_and_steps_the_fmi3_archive() {
    let dir = std::env::temp_dir().join(format!("geartrain-fmi3-fmi-rs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut builder = FMU3Builder::new(&archive(&dir)).expect("fmi-rs opens the archive");
    // GearTrain has no Event Mode (hasEventMode = false), so the importer does not use it.
    builder.eventModeUsed = false;
    let fmu = builder
        .instantiate_cs("fmi-rs")
        .expect("fmi-rs instantiates it");
    assert_eq!(
        fmu.enterInitializationMode(None, 0.0, Some(0.05)),
        fmi3Status::Ok
    );
    assert_eq!(fmu.exitInitializationMode(), fmi3Status::Ok);
    let h = 1e-4;
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    for k in 0..100 {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        let status = fmu.doStep(
            t0,
            t1 - t0,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        );
        assert_eq!(status, fmi3Status::Ok);
        assert!(!event && !terminate && !early);
        assert_eq!(last, t1);
    }
    // x_sp: the four sun-planet meshes at t = 0.01 s, x_sp1 … x_sp4 of tests/data/default_run.csv.
    let x_sp_vr = geartrain_fmu::fmi2::description::FMI3_VARIABLES
        .iter()
        .find(|v| v.name == "x_sp")
        .unwrap()
        .value_reference;
    let mut x_sp = [0.0; 4];
    assert_eq!(fmu.getFloat64(&[x_sp_vr], &mut x_sp), fmi3Status::Ok);
    assert_eq!(x_sp, [6.560363096187332e-6; 4]);
    assert_eq!(fmu.terminate(), fmi3Status::Ok);
    drop(fmu);
    drop(builder);
    let _ = std::fs::remove_dir_all(&dir);
}
