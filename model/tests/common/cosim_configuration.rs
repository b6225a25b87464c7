//! The co-simulation configuration the facade tests start from: the default parameter set with `overrides`, in
//! `coupling`, at the FMU's tolerances with Dormand–Prince.

use geartrain::cosim::{Configuration, Excitation, Overrides, SolverSettings};
use geartrain::params::{Coupling, Ports};
use geartrain::solver::Method;

pub fn coupled(overrides: Overrides, coupling: Coupling) -> Configuration {
    Configuration {
        params_file: None,
        excitation: Excitation::Omega,
        overrides,
        solver: SolverSettings {
            rtol: 1e-6,
            atol: 1e-9,
            max_steps: 1_000_000,
            method: Method::DormandPrince,
        },
        oil: Default::default(),
        ports: Ports {
            coupling,
            ..Ports::default()
        },
    }
}
