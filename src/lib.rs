//! The GearTrain FMU: the FMI 2.0 and FMI 3.0 Co-Simulation C ABIs over the co-simulation facade of the
//! `geartrain` model crate (`geartrain::cosim`). Built as the `cdylib` that `cargo xtask fmu` packages into
//! `GearTrain.fmu` (FMI 2.0) and `GearTrain-fmi3.fmu` (FMI 3.0).

pub mod fmi2;
pub mod fmi3;
