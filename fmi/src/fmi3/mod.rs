//! The FMI 3.0 Co-Simulation layer: the same models, instances, state machine and FMU state as the FMI 2.0 layer,
//! behind FMI 3.0 names, types and value references. The two standards' states match one to one without Event
//! Mode (Instantiated, Initialization Mode, Step Mode = FMI 2.0's stepComplete, Step Discarded = stepFailed,
//! Terminated), so the instance of `instance.rs` serves both; what differs is at the boundary:
//!
//! | FMI 3.0 | here |
//! |---|---|
//! | `fmi3InstantiateCoSimulation` (resource *path*, `fmi3LogMessageCallback`, `eventModeUsed`) | `exports::instantiate_co_simulation` |
//! | `fmi3EnterInitializationMode(tolerance, start, stop)` | `fmi2SetupExperiment` + `fmi2EnterInitializationMode` |
//! | one value reference per variable, arrays (`nValues` elements) | `description.rs`: FMI 3.0 VR → FMI 2.0 VRs of the elements |
//! | `fmi3GetFloat64` / `Int32` / `Int64` (enumerations) / `Boolean` / `String` | the FMI 2.0 accessors `Real` / `Integer` / `Boolean` / `String` |
//! | `time`, the independent variable | the FMU time |
//! | `fmi3DoStep(…, &eventHandlingNeeded, &terminateSimulation, &earlyReturn, &lastSuccessfulTime)` | `fmi2DoStep` + `fmi2GetRealStatus(fmi2LastSuccessfulTime)` |
//!
//! `sys.rs` holds the C types, `exports.rs` the generic functions, `macros.rs` [`export_fmi3!`](crate::export_fmi3).

pub mod description;
pub mod exports;
mod macros;
pub mod sys;
