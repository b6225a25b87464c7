//! GearTrain: a lumped torsional model of a two-stage spur + 4-planet gear train with a cracked tooth and
//! flash-temperature stiffness (Zhang, Li, Li, J. Comput. Nonlinear Dynam. 19(12) 121004, 2024).
//!
//! Data flows one way: [`params`] (field checks) → geometry → [`valid::ValidParams`] (the one validated set,
//! checked once) → stiffness / tribology → tables (built once, cached) → dynamics (right-hand side) → solver →
//! analysis; [`cosim`] is the co-simulation facade the FMU crate drives.
//! This crate has no FMI type, no command line and no plotting.

// Doc comments give units in brackets (`[N/m]`, `[s]`), which rustdoc would otherwise read as links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod analysis;
pub mod cosim;
pub mod dynamics;
pub mod geometry;
pub mod math;
pub mod params;
pub mod ranges;
pub mod solver;
pub mod stiffness;
pub mod tables;
pub mod thermal;
pub mod tribology;
pub mod valid;
pub mod viscosity;
