//! The FMI 3.0 functions of GearTrain.so for [`GearTrainSlave`] and [`FMI3_DESCRIPTION`]. The Rust names
//! (`fmi3_do_step`, …) are callable from the in-process ABI tests.
#![allow(clippy::missing_safety_doc)] // the safety contract of every export is the FMI 3.0 standard

use crate::fmi2::description::FMI3_DESCRIPTION;
use crate::fmi2::slave::GearTrainSlave;

fmi::export_fmi3!(GearTrainSlave, FMI3_DESCRIPTION);
