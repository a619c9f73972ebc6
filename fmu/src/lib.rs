//! # drins-fmu — `DualAxisINS.fmu`, FMI 2.0 and FMI 3.0 Co-Simulation
//!
//! The project's one generic FMI shell ([`drins_fmi2_shell`]: the fmi2* and
//! fmi3* `extern "C"` entry points, lifecycle, variable dispatch, FMU
//! states, logging, XML) over two files: [`vars`], the variable table and
//! the model's identity, and [`model`], the INS over the drins core
//! ([`drins::Simulator`]). The cdylib exports both versions' functions; the
//! FMI 2.0 and the FMI 3.0 archive carry the same binary. What FMI 3.0 adds
//! to the table is here ([`Fmi3`] for [`DualAxisIns`]). There is no physics
//! here and no global mutable state.

pub mod model;
pub mod vars;
pub mod watch;

pub use drins_fmi2_shell::types;
use drins_fmi2_shell::{Fmi3, InputClock};
pub use model::DualAxisIns;

/// The FMI 3.0 input clock of the position fixes.
pub const FIX_CLOCK: InputClock = InputClock {
    name: "fix.clock",
    vr: 16,
    description: "Position fix clock (FMI 3.0 Event Mode): activating it takes fix.latitude/fix.longitude at this communication point, as a rising edge of fix.valid does",
    pulses: "fix.valid",
    clocked: &["fix.latitude", "fix.longitude"],
};

/// FMI 3.0: `time` at vr 1000 and the fix clock.
impl Fmi3 for DualAxisIns {
    const TIME_VR: u32 = 1000;
    const INPUT_CLOCKS: &'static [InputClock] = &[FIX_CLOCK];
}

/// One DualAxisINS instance in safe Rust (what fmi2Instantiate wraps).
pub type Instance = drins_fmi2_shell::Instance<DualAxisIns>;

/// `modelDescription.xml`, the GUID, `documentation/index.html` and the
/// Markdown variable table of DualAxisINS (the shell's writers over
/// [`vars::identity`]).
pub mod xml {
    use crate::vars::identity;

    pub use crate::vars::{
        DEFAULT_START_S, DEFAULT_STEP_S, DEFAULT_STOP_S, MODEL_IDENTIFIER, MODEL_NAME,
    };
    pub use drins_fmi2_shell::xml::{guid_of, LOG_CATEGORIES};
    pub use drins_fmi2_shell::{LOG_CALLS, LOG_ERROR, LOG_EVENTS, LOG_WARNING};

    /// The GUID: a 128-bit hash of the model description written with a placeholder.
    pub fn guid() -> &'static str {
        identity().guid()
    }

    /// The model description written with the GUID placeholder (what [`guid`] hashes).
    pub fn model_description_unhashed() -> String {
        identity().model_description_unhashed()
    }

    /// The complete modelDescription.xml.
    pub fn model_description() -> String {
        identity().model_description()
    }

    /// `documentation/index.html`: the variable table as HTML.
    pub fn documentation_html() -> String {
        identity().documentation_html()
    }

    /// The variable table as an HTML table (`html`) or a Markdown table.
    pub fn table_markup(html: bool) -> String {
        identity().table_markup(html)
    }

    /// The 1-based indices (position in ModelVariables) of the outputs.
    pub fn output_indices() -> Vec<usize> {
        identity().output_indices()
    }

    /// The FMI 3.0 instantiationToken.
    pub fn instantiation_token() -> &'static str {
        identity().instantiation_token()
    }

    /// The FMI 3.0 modelDescription.xml.
    pub fn fmi3_model_description() -> String {
        identity().fmi3_model_description()
    }

    /// `documentation/index.html` of the FMI 3.0 archive.
    pub fn fmi3_documentation_html() -> String {
        identity().fmi3_documentation_html()
    }
}

// The 34 fmi2* and the fmi3* functions (feature `fmi-exports`, on in the
// packaged FMU).
#[cfg(feature = "fmi-exports")]
drins_fmi2_shell::export_fmi2!(DualAxisIns);
#[cfg(feature = "fmi-exports")]
drins_fmi2_shell::export_fmi3!(DualAxisIns);
