//! Motor.fmu: the speed-controlled electric drive of [`drive::motor`] as an FMI 2.0 Co-Simulation FMU on the generic
//! `fmi` layer. See `fmus/README.md` for the equations, the defaults and the sign conventions.

pub mod description;
pub mod exports;
pub mod fmi3;
pub mod slave;
