//! The GearTrain FMU: the FMI 2.0 Co-Simulation C ABI over the co-simulation facade of the `geartrain` model
//! crate (`geartrain::cosim`). Built as the `cdylib` that `cargo xtask fmu` packages into `GearTrain.fmu`.

pub mod fmi2;
