//! # drins-fmi2-shell — the one generic FMI Co-Simulation shell (FMI 2.0 and 3.0)
//!
//! Both FMUs of the project (`DualAxisINS.fmu`, `Trajectory.fmu`) are this
//! shell over a small model (the way the Reference-FMUs have one C shell over
//! small model files). A model supplies its variable table, its identity and
//! four functions ([`Model`]: `init`, `step`, the outputs' view, the evolving
//! state); the shell owns everything else, for two fronts: FMI 2.0
//! ([`fns`], [`export_fmi2!`]) and FMI 3.0 ([`fmi3`], [`export_fmi3!`]),
//! both exported by the same cdylib. Shared by the two fronts: the model
//! trait, the table, the instance dispatch, the lifecycle, the FMU-state
//! bytes and their validation, the value checks, logging and the panic
//! boundary.
//!
//! | module | what |
//! |---|---|
//! | [`lifecycle`] | the states of both versions, the allowed-state masks of the FMI 2.0 functions, start/stop/current time, the communication-point checks of a step, the FMI 3.0 clock statuses |
//! | [`table`] | the generic variable table ([`Var`]: name, vr, type, unit, range, description, accessors), value checks |
//! | [`model`] | the [`Model`] trait and the model's [`Identity`] |
//! | [`instance`] | [`Instance`]: the safe instance (lifecycle, parameters, inputs, derivatives, model) and the table dispatch: type-family checks, atomic set arrays, fixed-parameter and output refusals, one view per get call |
//! | [`fmu_state`] | FMU states in memory and as bytes: header, size limit, trailing bytes, validation through [`Model::restore`] |
//! | [`component`] | the component of fmi2Instantiate / fmi3InstantiateCoSimulation: callbacks, log categories, the panic boundary and the mask check of every call |
//! | [`fns`] | the bodies of the 34 FMI 2.0 functions (pointers → [`Instance`]) and the parts the FMI 3.0 bodies share |
//! | [`export_fmi2!`] | the 34 `extern "C"` fmi2* functions for a model type, once per cdylib |
//! | [`fmi3`] | the FMI 3.0 front: the [`fmi3::Fmi3`] additions of a model, its masks, C types, bodies, [`export_fmi3!`] and XML writer |
//! | [`xml`] | the FMI 2.0 modelDescription.xml, the GUID, documentation/index.html and the Markdown table from the [`Identity`] |
//! | [`fuzz`] | corrupted FMU-state bytes for the models' state fuzz tests |
//!
//! There is no global mutable state.

#![allow(clippy::missing_safety_doc)]

pub mod component;
mod exports;
mod ffi;
pub mod fmi3;
pub mod fmu_state;
pub mod fns;
pub mod fuzz;
pub mod instance;
pub mod lifecycle;
pub mod model;
pub mod table;
pub mod types;
pub mod xml;

pub use component::Component;
pub use ffi::parse_resource_uri;
pub use fmi3::{Fmi3, InputClock};
pub use fmu_state::Snapshot;
pub use instance::Instance;
pub use lifecycle::{mask, ClockState, FmiState, FmiVersion, Lifecycle, TIME_TOL_S};
pub use model::{Ctx, Events, GuidCell, GuidText, Identity, Model, StaticRows};
pub use table::{Access, Causality, Choices, Table, Type, Var};

/// Indices of the log categories every model declares first
/// ([`xml::LOG_CATEGORIES`]).
pub const LOG_ERROR: usize = 0;
pub const LOG_WARNING: usize = 1;
pub const LOG_EVENTS: usize = 2;
pub const LOG_CALLS: usize = 3;

/// Result of a shell or model call: the message names the argument and the value.
pub type R<T = ()> = Result<T, String>;
