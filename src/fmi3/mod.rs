//! GearTrain's FMI 3.0 Co-Simulation ABI: the model, instance and state machine of [`crate::fmi2`] behind the
//! FMI 3.0 functions of the `fmi` crate (`fmi::export_fmi3!`), with the FMI 3.0 table that `build.rs` generates
//! beside the FMI 2.0 one (per-planet quantities as arrays of four). The `fmi3*` symbols live in the same cdylib as
//! the `fmi2*` ones: `GearTrain.fmu` and `GearTrain-fmi3.fmu` carry the same library.

pub mod exports;
