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

pub use drins_fmi2_shell::xml::Unit;

const fn exps(m: i32, s: i32, rad: i32) -> [i32; 8] {
    [0, m, s, 0, 0, 0, 0, rad]
}

pub static UNITS: &[Unit] = &[
    Unit {
        name: "deg",
        base: Some((exps(0, 0, 1), DEG)),
        display: &[("rad", DEG)],
    },
    Unit {
        name: "arcmin",
        base: Some((exps(0, 0, 1), ARCMIN)),
        display: &[("deg", 1.0 / 60.0), ("arcsec", 60.0)],
    },
    Unit {
        name: "arcsec",
        base: Some((exps(0, 0, 1), drins::units::ARCSEC)),
        display: &[],
    },
    Unit {
        name: "rad",
        base: Some((exps(0, 0, 1), 1.0)),
        display: &[("deg", 1.0 / DEG)],
    },
    Unit {
        name: "m",
        base: Some((exps(1, 0, 0), 1.0)),
        display: &[("km", 1e-3)],
    },
    Unit {
        name: "m/s",
        base: Some((exps(1, -1, 0), 1.0)),
        display: &[("km/h", 3.6), ("kn", 3600.0 / 1852.0)],
    },
    Unit {
        name: "m/s2",
        base: Some((exps(1, -2, 0), 1.0)),
        display: &[("ug", 1.0 / drins::units::UG)],
    },
    Unit {
        name: "s",
        base: Some((exps(0, 1, 0), 1.0)),
        display: &[("h", 1.0 / 3600.0)],
    },
    Unit {
        name: "h",
        base: Some((exps(0, 1, 0), 3600.0)),
        display: &[],
    },
    Unit {
        name: "Hz",
        base: Some((exps(0, -1, 0), 1.0)),
        display: &[],
    },
    Unit {
        name: "deg/s",
        base: Some((exps(0, -1, 1), DEG)),
        display: &[],
    },
    Unit {
        name: "deg/s2",
        base: Some((exps(0, -2, 1), DEG)),
        display: &[],
    },
    Unit {
        name: "deg/h",
        base: Some((exps(0, -1, 1), DEG_PER_H)),
        display: &[],
    },
    Unit {
        name: "deg/h0.5",
        base: None,
        display: &[],
    },
    Unit {
        name: "deg/h/g",
        base: Some((exps(-1, 1, 1), drins::units::DEG_PER_H_PER_G)),
        display: &[],
    },
    Unit {
        name: "ug",
        base: Some((exps(1, -2, 0), drins::units::UG)),
        display: &[],
    },
    Unit {
        name: "ug/Hz0.5",
        base: None,
        display: &[],
    },
    Unit {
        name: "ppm",
        base: Some(([0; 8], 1e-6)),
        display: &[],
    },
];

/// Scheduled-fix slots `reset.t1` … `reset.t16` (FMI 2.0 has no array
/// parameters): the nonzero ones, in slot order, are the core's
/// `reset.fix_times_h`.
pub const FIX_SLOTS: usize = 16;

/// Parameters: the simulator configuration plus the scheduled fix times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub cfg: SimConfig,
    /// Scheduled fixes (h), slot k = `reset.t{k+1}`; 0 = none.
    pub reset_t_h: [f64; FIX_SLOTS],
    /// Second fix time of the reset metrics (h); 0 = the second scheduled fix.
    pub metrics_t2_h: f64,
    /// Window after t₂ of `metrics.max_radial_window` (h).
    pub metrics_window_h: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            cfg: SimConfig::default(),
            reset_t_h: [0.0; FIX_SLOTS],
            metrics_t2_h: 0.0,
            metrics_window_h: PAPER_WINDOW_H,
        }
    }
}

impl Params {
    /// The configuration the simulator is built from.
    pub fn sim_config(&self) -> SimConfig {
        let mut cfg = self.cfg.clone();
        cfg.reset.fix_times_h = drins::reset::ResetConfig::fix_times_from_slots(&self.reset_t_h);
        cfg
    }

    /// t₂ of the reset metrics (h; 0 = none): `metrics.t2`, else the second
    /// scheduled fix in time order.
    pub fn metrics_t2_h(&self) -> f64 {
        if self.metrics_t2_h > 0.0 {
            return self.metrics_t2_h;
        }
        let mut fixes = self.sim_config().reset.fix_times_h;
        fixes.sort_by(f64::total_cmp);
        fixes.get(1).copied().unwrap_or(0.0)
    }

    /// A message of the core in the FMU's names: each backquoted scenario key
    /// of a parameter becomes its FMU variable (`gyro.arw_deg_per_sqrt_h` →
    /// `gyro.arw`), and `reset.fix_times_h[k]` the slot `reset.tN` that holds
    /// the k-th nonzero time ([`sim_config`](Self::sim_config)).
    pub fn interface_names(&self, msg: &str) -> String {
        let slot = |key: &str| {
            let k: usize = key
                .strip_prefix("reset.fix_times_h[")?
                .strip_suffix(']')?
                .parse()
                .ok()?;
            let n = self
                .reset_t_h
                .iter()
                .enumerate()
                .filter(|(_, t)| **t != 0.0);
            n.map(|(i, _)| FIX_SLOT_VARS[i].name).nth(k)
        };
        let name = |key: &str| {
            slot(key).or_else(|| {
                SimConfig::table()
                    .iter()
                    .find(|r| r.key == key)
                    .and_then(|r| r.fmu)
                    .map(|f| f.name)
            })
        };
        // Backquoted segments are the odd pieces of a split on '`'.
        msg.split('`')
            .enumerate()
            .map(|(i, piece)| match (i % 2, name(piece)) {
                (1, Some(n)) => n,
                _ => piece,
            })
            .collect::<Vec<_>>()
            .join("`")
    }
}

/// Number of continuous truth inputs (they take input derivatives): the
/// nine `truth.*` in the order of [`TruthInputs::to_array`], then the nine
/// `local.*` in the order of [`LocalInputs::to_array`].
pub const N_TRUTH: usize = TruthInputs::N + LocalInputs::N;

/// Input values in FMU units (deg, m, m/s; rad for the local attitude).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// The nine `truth.*` inputs (read when `truth.frame` = geodetic).
    pub truth: TruthInputs,
    /// The nine `local.*` inputs (read when `truth.frame` is local).
    pub local: LocalInputs,
    pub fix_lat_deg: f64,
    pub fix_lon_deg: f64,
    pub fix_valid: bool,
    pub ref_v_east_mps: f64,
    pub ref_v_north_mps: f64,
    pub ref_valid: bool,
}

impl Inputs {
    /// The truth inputs the frame of `frame` reads, and their derivative
    /// slots among `derivatives` (the continuous inputs in table order).
    pub fn given<'a>(
        &'a self,
        frame: Frame,
        derivatives: &'a [Option<f64>],
    ) -> (Given<'a>, &'a [Option<f64>]) {
        let n = TruthInputs::N.min(derivatives.len());
        if frame.is_local() {
            (Given::Local(&self.local), &derivatives[n..])
        } else {
            (Given::Geodetic(&self.truth), &derivatives[..n])
        }
    }

    /// The first input of the frame `frame` does not read that holds
    /// another value than its start value: (name, value).
    pub fn other_frame_input(&self, frame: Frame) -> Option<(&'static str, f64)> {
        let d = Inputs::default();
        let (names, now, start): (&[&'static str], Vec<f64>, Vec<f64>) = if frame.is_local() {
            (
                &TRUTH_NAMES,
                self.truth.to_array().to_vec(),
                d.truth.to_array().to_vec(),
            )
        } else {
            (
                &LOCAL_NAMES,
                self.local.to_array().to_vec(),
                d.local.to_array().to_vec(),
            )
        };
        (0..names.len())
            .find(|&k| now[k].to_bits() != start[k].to_bits())
            .map(|k| (names[k], now[k]))
    }
}

/// The names of the `truth.*` inputs, in the order of [`TruthInputs::to_array`].
pub use drins::truth::frames::TRUTH_NAMES;

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            truth: TruthInputs {
                lat_deg: 30.3947,
                lon_deg: 114.3494,
                h_m: 25.0,
                v_east_mps: 0.0,
                v_north_mps: 0.0,
                v_up_mps: 0.0,
                roll_deg: 0.0,
                pitch_deg: 0.0,
                heading_deg: 0.0,
            },
            local: LocalInputs::default(),
            fix_lat_deg: 0.0,
            fix_lon_deg: 0.0,
            fix_valid: false,
            ref_v_east_mps: 0.0,
            ref_v_north_mps: 0.0,
            ref_valid: false,
        }
    }
}

/// What an output getter sees.
pub struct OutputCtx<'a> {
    /// The simulator, its navigation solution and errors computed on demand.
    pub view: outputs::View<'a>,
    pub tracking_error_m: f64,
    /// The reset metrics builder (None: no t₂) and whether the current point
    /// is still to be observed; finished only by a `metrics.*` getter.
    metrics: Option<(&'a TprMetricsBuilder, bool)>,
    /// The finished metrics, computed on first use.
    finished: OnceCell<Option<TprMetrics>>,
}

impl<'a> OutputCtx<'a> {
    pub fn new(
        sim: &'a drins::Simulator,
        tracking_error_m: f64,
        metrics: Option<(&'a TprMetricsBuilder, bool)>,
    ) -> Self {
        OutputCtx {
            view: outputs::View::new(sim),
            tracking_error_m,
            metrics,
            finished: OnceCell::new(),
        }
    }

    /// The reset metrics so far, the current point included (computed once per context).
    fn metrics(&self) -> Option<&TprMetrics> {
        self.finished
            .get_or_init(|| {
                let sim = self.view.sim();
                self.metrics.map(|(m, pending)| {
                    let mut m = m.clone();
                    if pending {
                        m.observe(sim);
                    }
                    m.finish(sim)
                })
            })
            .as_ref()
    }
}

/// A metrics output: 0 while undefined (no t₂, or no point after t₂ yet).
fn metric(c: &OutputCtx, f: fn(&TprMetrics) -> f64) -> f64 {
    c.metrics().map(f).filter(|x| x.is_finite()).unwrap_or(0.0)
}

/// The FMU's own outputs, after the core's: the figures of merit of a
/// two-fix reset ([`drins::metrics`], one definition for the tests, the CLI
/// and the examples), observed at every communication point (after an
/// external fix taken there). Their value references start at 300, clear of
/// the core's output ids.
static FMU_OUTPUTS: &[Var] = &[
    fmu_out(
        "metrics.phi_up_before_t2",
        300,
        "arcmin",
        "phi_U at the last communication point before t2 (drins::metrics)",
        |c| metric(c, |m| m.phi_up_before_t2_rad / ARCMIN),
    ),
    fmu_out(
        "metrics.phi_up_after_t2",
        301,
        "arcmin",
        "phi_U at the first communication point at or after t2: the residual azimuth error (0 before)",
        |c| metric(c, |m| m.phi_up_after_t2_rad / ARCMIN),
    ),
    fmu_out(
        "metrics.max_radial_window",
        302,
        "m",
        "Max radial error over t2 <= t <= t2 + metrics.window",
        |c| metric(c, |m| m.max_radial_m.first().copied().unwrap_or(f64::NAN)),
    ),
    fmu_out(
        "metrics.max_radial_after_t2",
        303,
        "m",
        "Max radial error over t >= t2",
        |c| metric(c, |m| m.max_radial_to_end_m),
    ),
    fmu_out(
        "metrics.rms_radial_after_t2",
        304,
        "m",
        "RMS radial error over the communication points t >= t2 (0 before)",
        |c| metric(c, |m| m.rms_radial_m),
    ),
];

const fn fmu_out(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    get: fn(&OutputCtx) -> f64,
) -> Var {
    Var {
        name,
        vr,
        ty: Type::Real,
        unit: Some(unit),
        min: None,
        max: None,
        description,
        access: Access::Output(Getter::Fmu(get)),
    }
}

fn b(x: bool) -> f64 {
    if x {
        1.0
    } else {
        0.0
    }
}

/// A scheduled-fix slot parameter (`reset.t1` … `reset.t16`, [`FIX_SLOTS`]).
macro_rules! fix_slot {
    ($name:literal, $vr:literal, $i:literal, $desc:literal) => {
        pr(
            $name,
            $vr,
            "h",
            $desc,
            |p| p.reset_t_h[$i],
            |p, v| p.reset_t_h[$i] = v,
        )
    };
}

/// A Real parameter of the FMU's own, >= 0.
const fn pr(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    get: fn(&Params) -> f64,
    set: fn(&mut Params, f64),
) -> Var {
    Var {
        name,
        vr,
        ty: Type::Real,
        unit: Some(unit),
        min: Some(0.0),
        max: None,
        description,
        access: Access::Param { get, set },
    }
}

/// The scheduled-fix slots: slot k lands on `reset.fix_times_h[k]` when the
/// slots before it are set.
static FIX_SLOT_VARS: [Var; FIX_SLOTS] = [
    fix_slot!("reset.t1", 137, 0, "First scheduled fix (0 = none)"),
    fix_slot!("reset.t2", 138, 1, "Second scheduled fix (0 = none)"),
    fix_slot!(
        "reset.t3",
        184,
        2,
        "Scheduled fix 3 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t4",
        185,
        3,
        "Scheduled fix 4 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t5",
        186,
        4,
        "Scheduled fix 5 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t6",
        187,
        5,
        "Scheduled fix 6 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t7",
        188,
        6,
        "Scheduled fix 7 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t8",
        189,
        7,
        "Scheduled fix 8 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t9",
        190,
        8,
        "Scheduled fix 9 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t10",
        191,
        9,
        "Scheduled fix 10 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t11",
        192,
        10,
        "Scheduled fix 11 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t12",
        193,
        11,
        "Scheduled fix 12 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t13",
        194,
        12,
        "Scheduled fix 13 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t14",
        195,
        13,
        "Scheduled fix 14 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t15",
        196,
        14,
        "Scheduled fix 15 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
    fix_slot!(
        "reset.t16",
        197,
        15,
        "Scheduled fix 16 (0 = none; the nonzero reset.t* in order are the fix times)"
    ),
];

/// Parameters of the FMU itself, not of the simulator: how its `metrics.*`
/// outputs are computed (the scenario's metrics are the CLI's own columns).
static METRICS_PARAMS: [Var; 2] = [
    pr(
        "metrics.t2",
        147,
        "h",
        "Second fix time t2 of the metrics.* outputs (0 = the second scheduled fix reset.t*; set it for external fixes)",
        |p| p.metrics_t2_h,
        |p, v| p.metrics_t2_h = v,
    ),
    pr(
        "metrics.window",
        148,
        "h",
        "Window W after t2 of metrics.max_radial_window (the paper's 51 h)",
        |p| p.metrics_window_h,
        |p, v| p.metrics_window_h = v,
    ),
];

/// The simulator's configuration in the parameters: the core's rows
/// ([`SimConfig::table`]) read and write it through this.
struct Cfg;

impl Lens for Cfg {
    type Root = Params;
    type Target = SimConfig;
    fn get(p: &Params) -> &SimConfig {
        &p.cfg
    }
    fn get_mut(p: &mut Params) -> &mut SimConfig {
        &mut p.cfg
    }
}

/// The FMU variable of a core row that has one (value reference, name, unit,
/// description from its declaration; min/max from its range or its choice
/// items; start = the default, read through the getter).
fn param_var(row: &params::Param<Params>) -> Option<(Group, Var)> {
    let f = row.fmu?;
    let params::Access::Value { kind, get, set } = row.access else {
        return None;
    };
    let (ty, (min, max)) = match kind {
        params::Kind::Real => (Type::Real, row.range.fmi_bounds()),
        params::Kind::Integer => (Type::Integer, row.range.fmi_bounds()),
        params::Kind::Boolean => (Type::Boolean, (None, None)),
        params::Kind::Choice(items) => {
            let (lo, hi) = drins_fmi2_shell::table::choice_range(items);
            (Type::Choice(items), (Some(lo), Some(hi)))
        }
    };
    let var = Var {
        name: f.name,
        vr: f.vr,
        ty,
        unit: f.unit,
        min,
        max,
        description: f.description,
        access: Access::Param { get, set },
    };
    Some((f.group, var))
}

/// Every parameter with its scenario key (None: the FMU's own), in the
/// order of ModelVariables: by [`Group`], the core's rows before the FMU's
/// own in each, each in declaration order.
fn parameters() -> Vec<(Var, Option<String>)> {
    let mut all: Vec<(Group, Var, Option<String>)> = params::rows::<Cfg>()
        .iter()
        .filter_map(|row| param_var(row).map(|(g, v)| (g, v, Some(row.key.clone()))))
        .collect();
    let slots = FIX_SLOT_VARS.iter().enumerate();
    all.extend(slots.map(|(k, v)| (Group::Reset, *v, Some(format!("reset.fix_times_h[{k}]")))));
    all.extend(METRICS_PARAMS.iter().map(|v| (Group::Metrics, *v, None)));
    all.sort_by_key(|p| p.0);
    all.into_iter().map(|(_, v, k)| (v, k)).collect()
}

/// A continuous Real truth input (a field of [`TruthInputs`]).
macro_rules! truth_in {
    ($name:literal, $vr:literal, $unit:literal, $min:expr, $max:expr, $field:ident, $desc:literal $(,)?) => {
        Var {
            name: $name,
            vr: $vr,
            ty: Type::Real,
            unit: Some($unit),
            min: $min,
            max: $max,
            description: $desc,
            access: Access::Input {
                get: |x| x.truth.$field,
                set: |x, v| x.truth.$field = v,
                discrete: false,
            },
        }
    };
}

/// A continuous Real local truth input (a field of [`LocalInputs`]).
macro_rules! local_in {
    ($name:literal, $vr:literal, $unit:literal, $lim:expr, $field:ident, $desc:literal $(,)?) => {
        Var {
            name: $name,
            vr: $vr,
            ty: Type::Real,
            unit: Some($unit),
            min: match $lim {
                Some(l) => Some(-l),
                None => None,
            },
            max: $lim,
            description: $desc,
            access: Access::Input {
                get: |x| x.local.$field,
                set: |x, v| x.local.$field = v,
                discrete: false,
            },
        }
    };
}

/// The inputs, in the order of ModelVariables.
static INPUTS: &[Var] = &[
    // ---- inputs: truth (continuous, take input derivatives) ----
    truth_in!(
        "truth.latitude",
        0,
        "deg",
        Some(-MAX_ABS_LAT_DEG),
        Some(MAX_ABS_LAT_DEG),
        lat_deg,
        "True geodetic latitude",
    ),
    truth_in!(
        "truth.longitude",
        1,
        "deg",
        Some(-MAX_ABS_LON_DEG),
        Some(MAX_ABS_LON_DEG),
        lon_deg,
        "True longitude",
    ),
    truth_in!(
        "truth.height",
        2,
        "m",
        Some(-MAX_ABS_HEIGHT_M),
        Some(MAX_ABS_HEIGHT_M),
        h_m,
        "True height above the WGS-84 ellipsoid",
    ),
    truth_in!(
        "truth.v_east",
        3,
        "m/s",
        None,
        None,
        v_east_mps,
        "True ground velocity, east",
    ),
    truth_in!(
        "truth.v_north",
        4,
        "m/s",
        None,
        None,
        v_north_mps,
        "True ground velocity, north",
    ),
    truth_in!(
        "truth.v_up",
        5,
        "m/s",
        None,
        None,
        v_up_mps,
        "True ground velocity, up",
    ),
    truth_in!(
        "truth.roll",
        6,
        "deg",
        Some(-MAX_ABS_ROLL_DEG),
        Some(MAX_ABS_ROLL_DEG),
        roll_deg,
        "True roll (right side down positive)",
    ),
    truth_in!(
        "truth.pitch",
        7,
        "deg",
        Some(-MAX_ABS_PITCH_DEG),
        Some(MAX_ABS_PITCH_DEG),
        pitch_deg,
        "True pitch (nose up positive)",
    ),
    truth_in!(
        "truth.heading",
        8,
        "deg",
        Some(-MAX_ABS_HEADING_DEG),
        Some(MAX_ABS_HEADING_DEG),
        heading_deg,
        "True heading, clockwise from north; may be unwrapped (taken modulo 360)",
    ),
    // ---- inputs: truth in a local frame (continuous; truth.frame = local_ned / local_enu) ----
    local_in!(
        "local.x",
        20,
        "m",
        Some(MAX_ABS_LOCAL_M),
        x_m,
        "Local position x from origin.* (local_ned: north; local_enu: east)",
    ),
    local_in!(
        "local.y",
        21,
        "m",
        Some(MAX_ABS_LOCAL_M),
        y_m,
        "Local position y (local_ned: east; local_enu: north)",
    ),
    local_in!(
        "local.z",
        22,
        "m",
        Some(MAX_ABS_HEIGHT_M),
        z_m,
        "Local position z (local_ned: down; local_enu: up); 0 = the height of origin.height",
    ),
    local_in!(
        "local.roll",
        23,
        "rad",
        Some(MAX_ABS_ROLL_DEG * DEG),
        roll_rad,
        "Roll, Z-Y-X Euler (local_ned: FRD body; local_enu: FLU body), right side down positive",
    ),
    local_in!(
        "local.pitch",
        24,
        "rad",
        Some(MAX_ABS_PITCH_DEG * DEG),
        pitch_rad,
        "Pitch, Z-Y-X Euler (local_ned, FRD: nose up positive; local_enu, FLU: nose down positive)",
    ),
    local_in!(
        "local.yaw",
        25,
        "rad",
        Some(MAX_ABS_HEADING_DEG * DEG),
        yaw_rad,
        "Yaw (local_ned: clockwise from north; local_enu: counter-clockwise from east); may be unwrapped",
    ),
    local_in!(
        "local.vx",
        26,
        "m/s",
        None::<f64>,
        vx_mps,
        "Velocity along local x (ignored when truth.derive_velocity)",
    ),
    local_in!(
        "local.vy",
        27,
        "m/s",
        None::<f64>,
        vy_mps,
        "Velocity along local y (ignored when truth.derive_velocity)",
    ),
    local_in!(
        "local.vz",
        28,
        "m/s",
        None::<f64>,
        vz_mps,
        "Velocity along local z (ignored when truth.derive_velocity)",
    ),
    // ---- inputs: external fix and damping reference (discrete) ----
    Var {
        name: "fix.latitude",
        vr: 10,
        ty: Type::Real,
        unit: Some("deg"),
        min: Some(-MAX_ABS_LAT_DEG),
        max: Some(MAX_ABS_LAT_DEG),
        description: "External position fix, latitude (taken on the rising edge of fix.valid)",
        access: Access::Input {
            get: |x| x.fix_lat_deg,
            set: |x, v| x.fix_lat_deg = v,
            discrete: true,
        },
    },
    Var {
        name: "fix.longitude",
        vr: 11,
        ty: Type::Real,
        unit: Some("deg"),
        min: None,
        max: None,
        description: "External position fix, longitude",
        access: Access::Input {
            get: |x| x.fix_lon_deg,
            set: |x, v| x.fix_lon_deg = v,
            discrete: true,
        },
    },
    Var {
        name: "fix.valid",
        vr: 12,
        ty: Type::Boolean,
        unit: None,
        min: None,
        max: None,
        description: "The fix is applied at the communication point where this turns true",
        access: Access::Input {
            get: |x| b(x.fix_valid),
            set: |x, v| x.fix_valid = v != 0.0,
            discrete: true,
        },
    },
    Var {
        name: "ref.v_east",
        vr: 13,
        ty: Type::Real,
        unit: Some("m/s"),
        min: None,
        max: None,
        description: "External damping reference velocity, east (used while ref.valid)",
        access: Access::Input {
            get: |x| x.ref_v_east_mps,
            set: |x, v| x.ref_v_east_mps = v,
            discrete: true,
        },
    },
    Var {
        name: "ref.v_north",
        vr: 14,
        ty: Type::Real,
        unit: Some("m/s"),
        min: None,
        max: None,
        description: "External damping reference velocity, north (used while ref.valid)",
        access: Access::Input {
            get: |x| x.ref_v_north_mps,
            set: |x, v| x.ref_v_north_mps = v,
            discrete: true,
        },
    },
    Var {
        name: "ref.valid",
        vr: 15,
        ty: Type::Boolean,
        unit: None,
        min: None,
        max: None,
        description: "true: damp against ref.v_*; false: internal reference (truth + log error)",
        access: Access::Input {
            get: |x| b(x.ref_valid),
            set: |x, v| x.ref_valid = v != 0.0,
            discrete: true,
        },
    },
];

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

/// The FMU variable of a core output. One row differs: `truth.tracking_error`
/// is measured by the FMU at the start of each step against the inputs at t
/// (the core's value is measured at the end of a step against the sample it
/// reached, which in the FMU is only the extrapolated target).
fn output_var(o: &'static Output) -> Var {
    let fmu_tracking = o.name == outputs::TRUTH_TRACKING_ERROR.name;
    Var {
        name: o.name,
        vr: o.id,
        ty: match o.kind {
            Kind::Real => Type::Real,
            Kind::Integer => Type::Integer,
        },
        unit: o.unit,
        min: None,
        max: None,
        description: if fmu_tracking {
            "Distance of the internal truth from the truth inputs at the start of the last step"
        } else {
            o.description
        },
        access: Access::Output(if fmu_tracking {
            Getter::Fmu(|c| c.tracking_error_m)
        } else {
            Getter::Core(o.get)
        }),
    }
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
        source: "fmu/src/vars.rs",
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_consistent() {
        identity().check().unwrap();
    }

    #[test]
    fn nine_geodetic_and_nine_local_continuous_inputs() {
        // fmpy 0.3.32 allocates exactly 9 input derivatives: a master that
        // feeds one frame's nine inputs with derivatives fits that buffer.
        let n = VARS
            .iter()
            .filter(|v| v.variability() == "continuous" && v.causality() == Causality::Input)
            .count();
        assert_eq!(n, N_TRUTH);
    }

    #[test]
    fn setters_round_trip_through_getters() {
        let mut p = Params::default();
        let mut i = Inputs::default();
        for v in VARS.iter() {
            let x = match v.ty {
                Type::Real => 0.25,
                Type::Boolean => 1.0,
                Type::Integer => 7.0,
                Type::Choice(items) => items[1].1 as f64,
                Type::String => continue, // status.message, an output
            };
            match v.access {
                Access::Param { get, set } => {
                    set(&mut p, x);
                    assert_eq!(get(&p), x, "{}", v.name);
                }
                Access::Input { get, set, .. } => {
                    set(&mut i, x);
                    assert_eq!(get(&i), x, "{}", v.name);
                }
                Access::Output(_) | Access::Text { .. } | Access::Health(_) => {}
            }
        }
    }

    #[test]
    fn check_value_names_variable_and_value() {
        let scheme = by_name("turntable.scheme").unwrap();
        let e = scheme.check_value(7.0).unwrap_err();
        assert!(e.contains("turntable.scheme") && e.contains('7'), "{e}");
        let lat = by_name("truth.latitude").unwrap();
        let e = lat.check_value(91.0).unwrap_err();
        assert!(e.contains("truth.latitude") && e.contains("91"), "{e}");
        assert!(lat.check_value(f64::NAN).unwrap_err().contains("NaN"));
    }

    #[test]
    fn choice_items_are_the_core_specs() {
        let items = |name| by_name(name).unwrap().ty.choices().unwrap();
        let scheme: Vec<_> = items("turntable.scheme").iter().map(|i| i.0).collect();
        assert_eq!(scheme, ["none", "single_axis_4", "dual_axis_16"]);
        for (name, v, d) in items("turntable.scheme") {
            let s = drins::turntable::Scheme::ALL[*v as usize].spec();
            assert_eq!((s.name, s.description), (*name, *d));
        }
        let methods = items("reset.method");
        assert_eq!(methods.len(), drins::reset::ResetMethod::ALL.len());
        for (name, v, d) in methods {
            let s = drins::reset::ResetMethod::ALL[*v as usize].spec();
            assert_eq!((s.name, s.description), (*name, *d));
        }
    }

    #[test]
    fn fix_times_zero_means_none() {
        let mut p = Params::default();
        assert!(p.sim_config().reset.fix_times_h.is_empty());
        p.reset_t_h[0] = 2.0;
        assert_eq!(p.sim_config().reset.fix_times_h, vec![2.0]);
        p.reset_t_h[5] = 9.0;
        p.reset_t_h[FIX_SLOTS - 1] = 30.0;
        assert_eq!(p.sim_config().reset.fix_times_h, vec![2.0, 9.0, 30.0]);
    }
}
