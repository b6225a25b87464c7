//! The FMUs `cargo xtask fmu` packages: one row per FMU crate of the workspace.

/// One FMU: where its model description lives, which package builds its cdylib, and its documentation text.
pub struct Fmu {
    /// `<CoSimulation modelIdentifier>`: the archive's name and the binary's base name.
    pub model_identifier: &'static str,
    /// The cargo package of the cdylib.
    pub package: &'static str,
    /// The directory (from the workspace root) with `modelDescription.xml` and, when there is one,
    /// `<modelIdentifier>_OspModelDescription.xml`.
    pub model_description_dir: &'static str,
    /// HTML paragraphs for `documentation/index.html`, after the GUID line.
    pub about: &'static str,
    /// `resources/README.txt`, for FMUs that read files from their resources.
    pub resources_readme: Option<&'static str>,
}

pub const FMUS: &[Fmu] = &[
    Fmu {
        model_identifier: "GearTrain",
        package: "geartrain-fmu",
        model_description_dir: "modelDescription",
        about: "<p>Torsional model of a two-stage spur + 4-planet gear train with a cracked tooth on I1 and \
            flash-temperature mesh stiffness. The FMU time is in seconds; internally the dimensionless time is \
            &tau; = &omega;<sub>e</sub> t. Inputs are held over each communication step; the internal \
            Dormand&ndash;Prince integrator reaches exactly t + h. A change of a crack input rebuilds the mesh \
            tables. An integrator failure returns fmi2Discard with the last good state kept \
            (fmi2GetRealStatus(fmi2LastSuccessfulTime)).</p>\n\
            <p><code>params_file</code> loads a full parameter set (TOML or JSON); a relative path is taken from \
            the FMU's <code>resources/</code> directory. Parameters set explicitly override the file; the loads, \
            the excitation and the crack always come from the inputs.</p>\n",
        resources_readme: Some(
            "Files placed here can be named in the params_file parameter by a relative path.\n\
             A parameter file is the TOML or JSON form of GearTrainParams (MODEL.md section 2); missing fields \
             take the paper's values.\n",
        ),
    },
    Fmu {
        model_identifier: "Motor",
        package: "motor-fmu",
        model_description_dir: "fmus/motor/modelDescription",
        about: "<p>Speed-controlled electric drive: rotor inertia J, PI speed controller with a torque limit and \
            back-calculation anti-windup, a set-point ramp (run-up, steady, coast-down), current proxy \
            &tau;<sub>airgap</sub> / k<sub>t</sub>. Input: the load torque on the shaft; outputs: speed, angle, \
            air-gap torque, current. The load torque is held over each step; a fixed-step RK4 (steps of at most \
            <code>solver.max_step</code>) reaches exactly t + h. Torques are positive when power flows from the \
            motor into the load. The OSP port <code>shaft</code> bonds <code>shaft.tau</code> and \
            <code>shaft.w</code>.</p>\n",
        resources_readme: None,
    },
    Fmu {
        model_identifier: "Load",
        package: "load-fmu",
        model_description_dir: "fmus/load/modelDescription",
        about: "<p>Driven machine with the torque law T = T0 tanh(&omega;/&omega;<sub>s</sub>) + c &omega;|&omega;| \
            (T0 + c &omega;<sup>2</sup> when turning) on an inertia J, behind a spring-damper coupling. Input: \
            the speed of the driving flange; output: the coupling torque (positive when power flows into the \
            load), which depends directly on the input through the damper. A fixed-step RK4 (steps of at most \
            <code>solver.max_step</code>) reaches exactly t + h. The OSP port <code>flange</code> bonds \
            <code>flange.tau</code> and <code>flange.w</code>.</p>\n",
        resources_readme: None,
    },
];
