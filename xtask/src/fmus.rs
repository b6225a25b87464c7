//! The FMUs `cargo xtask fmu` packages: one row per FMU crate of the workspace.

use crate::model_description::CheckedDescription;
use std::path::Path;

/// What an FMU's archive holds besides the model description, the binaries and the licences.
pub enum Contents {
    /// `documentation/index.html` listing every variable after these HTML paragraphs.
    VariableList { about: &'static str },
    /// The entries this function returns, given the workspace root, a work directory for generated files and the
    /// checked model description.
    Own(fn(&Path, &Path, &CheckedDescription) -> Result<Vec<(String, Vec<u8>)>, String>),
}

/// One FMU: where its model description lives, which package builds its cdylib, and what else the archive holds.
pub struct Fmu {
    /// `<CoSimulation modelIdentifier>`: the archive's name and the binary's base name.
    pub model_identifier: &'static str,
    /// The cargo package of the cdylib.
    pub package: &'static str,
    /// The directory (from the workspace root) of that package's `Cargo.toml` (version, authors, licence).
    pub package_dir: &'static str,
    /// The directory (from the workspace root) with `modelDescription.xml` and, when there is one,
    /// `<modelIdentifier>_OspModelDescription.xml`.
    pub model_description_dir: &'static str,
    pub contents: Contents,
}

pub const FMUS: &[Fmu] = &[
    Fmu {
        model_identifier: "GearTrain",
        package: "geartrain-fmu",
        package_dir: ".",
        model_description_dir: "modelDescription",
        contents: Contents::Own(crate::fmu_contents::entries),
    },
    Fmu {
        model_identifier: "Motor",
        package: "motor-fmu",
        package_dir: "fmus/motor",
        model_description_dir: "fmus/motor/modelDescription",
        contents: Contents::VariableList {
            about: "<p>Speed-controlled electric drive: rotor inertia J, PI speed controller with a torque limit and \
            back-calculation anti-windup, a set-point ramp (run-up, steady, coast-down), current proxy \
            &tau;<sub>airgap</sub> / k<sub>t</sub>. Input: the load torque on the shaft; outputs: speed, angle, \
            air-gap torque, current. The load torque is held over each step; a fixed-step RK4 (steps of at most \
            <code>solver.max_step</code>) reaches exactly t + h. Torques are positive when power flows from the \
            motor into the load. The OSP port <code>shaft</code> bonds <code>shaft.tau</code> and \
            <code>shaft.w</code>.</p>\n",
        },
    },
    Fmu {
        model_identifier: "Load",
        package: "load-fmu",
        package_dir: "fmus/load",
        model_description_dir: "fmus/load/modelDescription",
        contents: Contents::VariableList {
            about: "<p>Driven machine with the torque law T = T0 tanh(&omega;/&omega;<sub>s</sub>) + c &omega;|&omega;| \
            (T0 + c &omega;<sup>2</sup> when turning) on an inertia J, behind a spring-damper coupling. Input: \
            the speed of the driving flange; output: the coupling torque (positive when power flows into the \
            load), which depends directly on the input through the damper. A fixed-step RK4 (steps of at most \
            <code>solver.max_step</code>) reaches exactly t + h. The OSP port <code>flange</code> bonds \
            <code>flange.tau</code> and <code>flange.w</code>.</p>\n",
        },
    },
];
