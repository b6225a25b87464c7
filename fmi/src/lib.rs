//! A generic FMI 2.0 Co-Simulation layer that serves several models, as the Reference-FMUs' `fmi2Functions.c`
//! serves every model of that repository. A model crate implements [`Model`] (its variable table comes from its
//! `build.rs` through `fmi-build`) and invokes [`export_fmi2!`] once; the cdylib then exports exactly the 34
//! `fmi2*` functions of FMI 2.0 Co-Simulation. This crate has no `#[no_mangle]` symbol of its own.
//!
//! [`fmi3`] serves the same models through the FMI 3.0 Co-Simulation functions ([`export_fmi3!`]): the same
//! instance, state machine and FMU state behind FMI 3.0 names, types and value references.
//!
//! Call flow of every export:
//!
//! ```text
//! importer ──► export_fmi2!  fmi2DoStep(c, t, h, ..)       extern "C" trampoline in the model crate, C names
//!                 │ exports.rs  do_step::<M>(..)           NULL arguments, c_int for C enums, ownership
//!                 │ boundary.rs dispatch                   catch_unwind, NULL instance, allowed-state mask
//!                 ▼
//!              instance.rs  ModelInstance::<M>::do_step    state machine, argument checks, time bookkeeping
//!                 │ variables.rs                           VR → variable, set rules, range checks, stored values
//!                 ▼
//!              M::advance_to(t + h)                        the model's own integration (Model trait)
//! ```
//!
//! `model.rs` is what the model provides (the [`Model`] trait) and sees (`Context`, with the `fmi2SetupExperiment`
//! values of `experiment.rs`, and the `Pending` changes of `pending.rs`); `variables.rs` stores the importer's values
//! of one description and imports only `description.rs`. The imports go one way: `instance.rs` → `model.rs` →
//! `variables.rs`, `experiment.rs`, `pending.rs` → `description.rs`.
//! `state.rs` frames the serialized FMU state (magic, version, GUID, checksum) around the model's own bytes;
//! `logger.rs` is the `"%s"`-safe logger; `resources.rs` decodes the resource URI. Each `fmi2Component` is a
//! `Box<ModelInstance<M>>`: the layer keeps no global state, so instances may live on different threads.

pub mod boundary;
pub mod description;
pub mod experiment;
pub mod exports;
pub mod fmi3;
pub mod instance;
pub mod logger;
pub mod model;
pub mod pending;
pub mod resources;
pub mod state;
pub mod status;
pub mod sys;
pub mod variables;

pub use description::Description;
pub use model::{Context, Model, StepFailure};
