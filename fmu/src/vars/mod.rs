//! THE variable table of DualAxisINS, as rows of the shell's generic table
//! ([`drins_fmi2_shell::Var`]). The inputs are written here; the parameters
//! are the rows of the core's parameter table that have an FMU variable
//! ([`drins::SimConfig::table`], [`drins::params`]: name, value reference,
//! unit, range, description and scenario key declared with the field), plus
//! the FMU's own scheduled-fix slots and `metrics.*` parameters; the outputs
//! are the rows of the core's output table ([`drins::outputs`], value
//! reference = the row's id), plus the FMU's own `metrics.*`
//! ([`FMU_OUTPUTS`]). With the units and the model's identity ([`identity`])
//! it drives the get/set dispatch of the binary *and* generates
//! `modelDescription.xml` and `documentation/index.html`. The GUID is a hash
//! of the generated XML, so a binary and a model description from different
//! tables can never be paired.
//!
//! Choice parameters (`turntable.scheme`, `reset.method`) are FMI `Integer`
//! with min/max and their value list in the description (SYSTEM.md §3:
//! libcosim and ecos drop Enumeration variables); their items are the core
//! enums' descriptions (`Scheme::spec`, `ResetMethod::spec`).
//!
//! Start values of parameters and inputs are *read* through the getters from
//! [`Params::default`] / [`Inputs::default`], so the XML cannot disagree with
//! the binary's defaults.

use crate::model::DualAxisIns;
use drins::metrics::{TprMetrics, TprMetricsBuilder, PAPER_WINDOW_H};
use drins::outputs::{self, Kind, Output, OUTPUTS};
use drins::params::{self, Group, Lens};
use drins::truth::frames::{Given, LOCAL_NAMES, MAX_ABS_LOCAL_M};
use drins::truth::{Frame, LocalInputs, TruthInputs};
use drins::truth::{
    MAX_ABS_HEADING_DEG, MAX_ABS_HEIGHT_M, MAX_ABS_LAT_DEG, MAX_ABS_LON_DEG, MAX_ABS_PITCH_DEG,
    MAX_ABS_ROLL_DEG,
};
use drins::units::{ARCMIN, DEG, DEG_PER_H};
use drins::SimConfig;
use drins_fmi2_shell::table::health_rows;
use drins_fmi2_shell::{GuidCell, Identity, StaticRows, Table};
use serde::{Deserialize, Serialize};
use std::cell::OnceCell;
use std::sync::OnceLock;

pub use drins_fmi2_shell::{Access, Causality, Type};

mod input_rows;
mod output_rows;
mod param_rows;
#[cfg(test)]
mod tests;
mod units;

pub use input_rows::*;
pub use output_rows::*;
pub use param_rows::*;
pub use units::*;

/// A row of the table.
pub type Var = drins_fmi2_shell::Var<DualAxisIns>;

/// How an output is computed.
#[derive(Clone, Copy)]
pub enum Getter {
    /// A row of the core's output table ([`drins::outputs`]).
    Core(fn(&outputs::View) -> f64),
    /// An FMU-specific value.
    Fmu(fn(&OutputCtx) -> f64),
}

impl Getter {
    pub fn eval(self, c: &OutputCtx) -> f64 {
        match self {
            Getter::Core(get) => get(&c.view),
            Getter::Fmu(get) => get(c),
        }
    }
}

/// The table: the inputs ([`INPUTS`]), the parameters ([`SimConfig::table`]'s
/// rows with an FMU variable and the FMU's own, by [`Group`]), then every
/// output of the core's table ([`drins::outputs::OUTPUTS`], value reference
/// = the output's id), then [`FMU_OUTPUTS`], then the shell's `status` and
/// `status.message` ([`health_rows`]); and the scenario key of each.
/// Order = order in ModelVariables (index = position + 1); value references
/// are unique across all types.
fn layout() -> (Vec<Var>, Vec<Option<String>>) {
    INPUTS
        .iter()
        .map(|v| (*v, None))
        .chain(parameters())
        .chain(OUTPUTS.iter().map(|o| (output_var(o), None)))
        .chain(FMU_OUTPUTS.iter().map(|v| (*v, None)))
        .chain(health_rows(STATUS_VR, STATUS_VR + 1).map(|v| (v, None)))
        .unzip()
}

/// The value reference of `status`, `status.message` the next one (the
/// shell's health rows, [`health_rows`]).
pub const STATUS_VR: u32 = 990;

/// Room for the variables of [`VARS`].
pub const MAX_VARS: usize = 256;

/// The variables, in the order of ModelVariables (`layout`), built once in
/// static memory ([`StaticRows`]: nothing of the table stays on the heap
/// when a host unloads the binary).
pub static VARS: StaticRows<DualAxisIns, MAX_VARS> = StaticRows::new(|| layout().0);

/// The scenario key of the variable at `index` of [`VARS`]: the path below
/// the scenario's `[sim]` where its value lands unchanged (none for inputs,
/// outputs and `metrics.*`). Built on each call (for the generators and
/// tests).
pub fn scenario_key(index: usize) -> Option<String> {
    layout().1.into_iter().nth(index).flatten()
}

/// Looks a variable up by name.
pub fn by_name(name: &str) -> Option<&'static Var> {
    identity().vars.by_name(name)
}

pub const MODEL_NAME: &str = "DualAxisINS";
pub const MODEL_IDENTIFIER: &str = "DualAxisINS";

/// Default experiment (s).
pub const DEFAULT_START_S: f64 = 0.0;
pub const DEFAULT_STOP_S: f64 = 3600.0;
pub const DEFAULT_STEP_S: f64 = 1.0;

const BEHAVIOUR: &str = "<p>At fmi2DoStep(t, h) the FMU applies an external fix on a rising edge of fix.valid, sets the damping reference from ref.v_* while ref.valid, reports the distance between its internal truth and the truth inputs at t as truth.tracking_error, extrapolates the inputs to t + h (with the input derivatives of fmi2SetRealInputDerivatives when given, else position along the input velocity with velocity and attitude held) and runs every IMU tick up to t + h. No direct feedthrough.</p><p>truth.frame selects the truth inputs: geodetic (truth.*) or a flat local frame at origin.* (local.*: local_ned north/east/down with an FRD body and yaw clockwise from north, local_enu east/north/up with an FLU body and yaw counter-clockwise from east, metres and radians), mapped to geodetic coordinates along the path (the model's down stays on the local vertical). With truth.derive_velocity the velocity comes from the position inputs and the attitude rates from the attitude inputs (the difference over the last step, or their input derivatives): a model that gives x, y and yaw only can be connected as it is. nav.* is the navigation solution in the same local frame (geodetic: ENU at the start point). An input of the frame not selected that is set away from its start value gives one fmi2Warning.</p>";

/// Where a scenario key is written in a scenario file: the truth frame's
/// keys (`truth.frame`, `truth.origin_latitude_deg`, …) in `[truth]`, every
/// other in `[sim]` (drins::scenario).
fn scenario_place(key: &str) -> String {
    match key.strip_prefix("truth.") {
        Some(k) => format!("[truth] {k}"),
        None => format!("[sim] {key}"),
    }
}

/// The model's identity and table, as the shell and its generators see them.
/// Each parameter's description ends with its scenario key
/// ([`scenario_key`]), for masters that map scenario files onto the FMU:
/// "… \[sim\] gyro.bias_deg_per_h\[0\]".
pub fn identity() -> &'static Identity<DualAxisIns> {
    static ID: OnceLock<Identity<DualAxisIns>> = OnceLock::new();
    ID.get_or_init(|| Identity {
        model_name: MODEL_NAME,
        model_identifier: MODEL_IDENTIFIER,
        description: "Dual-axis rotational INS simulator (Zheng et al. 2015): turntable, IMU errors, damped strapdown, TPR resets",
        generation_tool: concat!("drins-fmu ", env!("CARGO_PKG_VERSION")),
        source: "fmu/src/vars/",
        can_interpolate_inputs: true,
        units: UNITS,
        log_categories: drins_fmi2_shell::xml::LOG_CATEGORIES,
        default_experiment: (DEFAULT_START_S, DEFAULT_STOP_S, DEFAULT_STEP_S),
        behaviour_html: BEHAVIOUR,
        vars: Table(VARS.as_slice()),
        annotate: |i| scenario_key(i).as_deref().map(scenario_place),
        guid: GuidCell::default(),
    })
}
