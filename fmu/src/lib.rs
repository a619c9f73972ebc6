//! # drins-fmu — FMI 2.0 Co-Simulation shell `DualAxisINS.fmu`
//!
//! Layers: the 34 `extern "C"` entry points emitted by the project's one
//! generic FMI shell ([`drins_fmi2_shell::export_fmi2!`]: panic boundary →
//! NULL check → allowed-state mask → delegate → status + one log line) over
//! [`instance::Instance`] (safe Rust state machine and step semantics) over
//! the drins core ([`drins::Simulator`]). [`vars`] is the one variable table;
//! [`xml`] describes it to the shell's modelDescription/documentation writer.
//! There is no physics here and no global mutable state.

#![allow(clippy::missing_safety_doc)]

pub mod instance;
pub mod scenario_keys;
pub mod vars;
pub mod xml;

pub use drins_fmi2_shell::types;

use drins_fmi2_shell::{FmiState, Model, R};
use instance::{Core, Instance};

impl Model for Instance {
    type Saved = Core;

    fn guid() -> &'static str {
        xml::guid()
    }
    fn state(&self) -> FmiState {
        self.core.state
    }
    fn set_state(&mut self, s: FmiState) {
        self.core.state = s;
    }
    fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> R {
        Instance::setup_experiment(self, start_s, stop_s)
    }
    fn enter_initialization_mode(&mut self) -> R {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> R {
        Instance::exit_initialization_mode(self)
    }
    fn terminate(&mut self) -> R {
        Instance::terminate(self)
    }
    fn reset(&mut self) {
        Instance::reset(self)
    }
    fn get(&self, vr: u32, family: &'static str) -> R<f64> {
        Instance::get(self, vr, family)
    }
    fn get_many(&self, vrs: &[u32], family: &'static str) -> R<Vec<f64>> {
        Instance::get_many(self, vrs, family)
    }
    fn set(&mut self, vr: u32, family: &'static str, value: f64) -> R {
        Instance::set(self, vr, family, value)
    }
    fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> R {
        Instance::set_input_derivative(self, vr, order, value)
    }
    fn set_many(&mut self, family: &'static str, values: &[(u32, f64)]) -> R {
        Instance::set_many(self, family, values)
    }
    fn set_input_derivatives(&mut self, values: &[(u32, i32, f64)]) -> R {
        Instance::set_input_derivatives(self, values)
    }
    /// A plausibility warning is logged as a LOG_WARNING event, which makes
    /// the shell return fmi2Warning.
    fn do_step(&mut self, t_s: f64, h_s: f64) -> R {
        Instance::do_step(self, t_s, h_s).map(|_warned| ())
    }
    fn take_events(&mut self) -> Vec<(usize, String)> {
        std::mem::take(&mut self.events)
            .into_iter()
            .map(|e| (e.category, e.message))
            .collect()
    }
    fn save(&self) -> Core {
        self.core.clone()
    }
    fn restore(&mut self, s: &Core) {
        self.core = s.clone();
    }
    fn saved_bytes(s: &Core) -> Vec<u8> {
        Instance::core_bytes(s)
    }
    fn saved_from_bytes(b: &[u8]) -> R<Core> {
        Instance::core_from_bytes(b)
    }
    fn last_successful_time(&self) -> f64 {
        Instance::last_successful_time(self)
    }
}

// The 34 FMI functions (feature `fmi-exports`, on in the packaged FMU).
#[cfg(feature = "fmi-exports")]
drins_fmi2_shell::export_fmi2!(Instance, xml::LOG_CATEGORIES);
