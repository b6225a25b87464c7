//! The FMI 3.0 functions of Motor.so for [`MotorSlave`], beside the FMI 2.0 ones of `exports.rs` in the same library.
//! The Rust names (`fmi3_do_step`, …) are callable from the in-process ABI tests.
#![allow(clippy::missing_safety_doc)] // the safety contract of every export is the FMI 3.0 standard

use super::description::FMI3_DESCRIPTION;
use super::slave::MotorSlave;

fmi::export_fmi3!(MotorSlave, FMI3_DESCRIPTION);
