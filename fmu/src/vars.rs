//! THE variable table of DualAxisINS: the one place where every FMU variable
//! is declared, as rows of the shell's generic table
//! ([`drins_fmi2_shell::Var`]). Parameters and inputs are written here; the
//! outputs are the rows of the core's output table ([`drins::outputs`], value
//! reference = the row's id), plus the FMU's own `metrics.*`
//! ([`FMU_OUTPUTS`]). With the units and the model's identity ([`identity`])
//! it drives the get/set dispatch of the binary *and* generates
//! `modelDescription.xml` and `documentation/index.html`. The GUID is a hash
//! of the generated XML, so a binary and a model description from different
//! tables can never be paired.
//!
//! Choice parameters (`turntable.scheme`, `reset.method`) are FMI `Integer`
//! with min/max and their value list in the description (SYSTEM.md §3:
//! libcosim and ecos drop Enumeration variables).
//!
//! Start values of parameters and inputs are *read* through the getters from
//! [`Params::default`] / [`Inputs::default`], so the XML cannot disagree with
//! the binary's defaults.

use crate::model::DualAxisIns;
use drins::config::{
    MAX_DAMPING_RATIO, MAX_IMU_RATE_HZ, MIN_IMU_RATE_HZ, MIN_VERTICAL_TIME_CONSTANT_S,
};
use drins::imu::{
    MAX_G_SENSITIVITY_DEG_PER_H_PER_G, MAX_MISALIGNMENT_ARCSEC, MAX_SCALE_FACTOR_PPM,
};
use drins::metrics::{TprMetrics, TprMetricsBuilder, PAPER_WINDOW_H};
use drins::outputs::{self, Kind, Output, OUTPUTS};
use drins::reset::ResetMethod;
use drins::truth::TruthInputs;
use drins::truth::{
    MAX_ABS_HEADING_DEG, MAX_ABS_HEIGHT_M, MAX_ABS_LAT_DEG, MAX_ABS_LON_DEG, MAX_ABS_PITCH_DEG,
    MAX_ABS_ROLL_DEG,
};
use drins::turntable::Scheme;
use drins::units::{ARCMIN, DEG, DEG_PER_H};
use drins::SimConfig;
use drins_fmi2_shell::{Choices, GuidCell, Identity, Table};
use serde::{Deserialize, Serialize};
use std::cell::OnceCell;
use std::sync::{LazyLock, OnceLock};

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

/// The values of `turntable.scheme` (positions in [`Scheme::ALL`]).
pub const SCHEME_CHOICES: Choices = &[
    ("none", 0, "Turntable locked: strapdown INS"),
    ("single_axis_4", 1, "Azimuth +180, -180, -180, +180"),
    ("dual_axis_16", 2, "Improved 16-position dual-axis scheme"),
];

/// The values of `reset.method` (positions in [`ResetMethod::ALL`]).
pub const RESET_CHOICES: Choices = &[
    ("none", 0, "Fixes are ignored"),
    ("conventional", 1, "Position := fix"),
    ("tpr", 2, "Twice Position-fix Reset (paper section 4.2)"),
    (
        "tpr_lag",
        3,
        "TPR with the velocity-damping lag 2 zeta/omega_s",
    ),
    (
        "tpr_ls",
        4,
        "TPR with latitude and longitude errors, least squares",
    ),
    (
        "kalman",
        5,
        "Kalman-filter optimum reset (Bona and Smay 1966)",
    ),
];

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
        cfg.reset.fix_times_h = self.reset_t_h.into_iter().filter(|t| *t != 0.0).collect();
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
}

/// Number of continuous truth inputs (they take input derivatives), in the
/// order of [`TruthInputs::to_array`].
pub const N_TRUTH: usize = TruthInputs::N;

/// Input values in FMU units (deg, m, m/s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// The nine `truth.*` inputs.
    pub truth: TruthInputs,
    pub fix_lat_deg: f64,
    pub fix_lon_deg: f64,
    pub fix_valid: bool,
    pub ref_v_east_mps: f64,
    pub ref_v_north_mps: f64,
    pub ref_valid: bool,
}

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

// Choice values are positions in the core's `ALL` lists (SYSTEM.md §3:
// none = 0, single_axis_4 = 1, dual_axis_16 = 2; none = 0, conventional = 1,
// tpr = 2). Only values listed in the choices pass the value check, so methods the
// core adds later stay unreachable from the FMU until they get an item here.
fn scheme_from(v: f64) -> Scheme {
    Scheme::ALL
        .get(v as usize)
        .copied()
        .unwrap_or(Scheme::DualAxis16)
}
fn scheme_to(s: Scheme) -> f64 {
    Scheme::ALL.iter().position(|x| *x == s).unwrap_or(0) as f64
}
fn method_from(v: f64) -> ResetMethod {
    ResetMethod::ALL
        .get(v as usize)
        .copied()
        .unwrap_or(ResetMethod::None)
}
fn method_to(m: ResetMethod) -> f64 {
    ResetMethod::ALL.iter().position(|x| *x == m).unwrap_or(0) as f64
}

const NONNEG: Option<f64> = Some(0.0);

/// The same variable with a declared maximum.
const fn with_max(v: Var, max: f64) -> Var {
    Var {
        max: Some(max),
        ..v
    }
}

/// A Real fixed parameter.
/// A fixed calibration residual: a Real parameter in [−limit, limit], the
/// range the core accepts ([`drins::imu`]).
macro_rules! residual {
    ($name:literal, $vr:literal, $unit:literal, $limit:expr, $desc:literal, $($field:tt)+) => {
        Var {
            name: $name,
            vr: $vr,
            ty: Type::Real,
            unit: Some($unit),
            min: Some(-$limit),
            max: Some($limit),
            description: $desc,
            access: Access::Param {
                get: |p| p.cfg.$($field)+,
                set: |p, v| p.cfg.$($field)+ = v,
            },
        }
    };
}

/// A scheduled-fix slot parameter (`reset.t1` … `reset.t16`, [`FIX_SLOTS`]).
macro_rules! fix_slot {
    ($name:literal, $vr:literal, $i:literal, $desc:literal) => {
        pr(
            $name,
            $vr,
            "h",
            NONNEG,
            $desc,
            |p| p.reset_t_h[$i],
            |p, v| p.reset_t_h[$i] = v,
        )
    };
}

const fn pr(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    min: Option<f64>,
    description: &'static str,
    get: fn(&Params) -> f64,
    set: fn(&mut Params, f64),
) -> Var {
    Var {
        name,
        vr,
        ty: Type::Real,
        unit: Some(unit),
        min,
        max: None,
        description,
        access: Access::Param { get, set },
    }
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

/// The parameters and inputs, in the order of ModelVariables.
static LOCAL: &[Var] = &[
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
    // ---- parameters: gyro (Table 1) ----
    pr(
        "gyro.bias_sigma",
        100,
        "deg/h",
        NONNEG,
        "Gyro constant bias, 1 sigma per axis (drawn per run)",
        |p| p.cfg.gyro.bias_sigma_deg_per_h,
        |p, v| p.cfg.gyro.bias_sigma_deg_per_h = v,
    ),
    pr(
        "gyro.arw",
        101,
        "deg/h0.5",
        NONNEG,
        "Gyro angle random walk",
        |p| p.cfg.gyro.arw_deg_per_sqrt_h,
        |p, v| p.cfg.gyro.arw_deg_per_sqrt_h = v,
    ),
    pr(
        "gyro.scale_factor_sigma",
        102,
        "ppm",
        NONNEG,
        "Gyro scale factor error, 1 sigma",
        |p| p.cfg.gyro.scale_factor_sigma_ppm,
        |p, v| p.cfg.gyro.scale_factor_sigma_ppm = v,
    ),
    pr(
        "gyro.misalignment_sigma",
        103,
        "arcsec",
        NONNEG,
        "Gyro misalignment, 1 sigma of each angle of eq (6)",
        |p| p.cfg.gyro.misalignment_sigma_arcsec,
        |p, v| p.cfg.gyro.misalignment_sigma_arcsec = v,
    ),
    pr(
        "gyro.g_sensitivity_sigma",
        104,
        "deg/h/g",
        NONNEG,
        "Gyro g-dependent bias, 1 sigma of each entry",
        |p| p.cfg.gyro.g_sensitivity_sigma_deg_per_h_per_g,
        |p, v| p.cfg.gyro.g_sensitivity_sigma_deg_per_h_per_g = v,
    ),
    pr(
        "gyro.bias_x",
        105,
        "deg/h",
        None,
        "Fixed gyro bias added on top of the draw, sensor x",
        |p| p.cfg.gyro.bias_deg_per_h[0],
        |p, v| p.cfg.gyro.bias_deg_per_h[0] = v,
    ),
    pr(
        "gyro.bias_y",
        106,
        "deg/h",
        None,
        "Fixed gyro bias added on top of the draw, sensor y",
        |p| p.cfg.gyro.bias_deg_per_h[1],
        |p, v| p.cfg.gyro.bias_deg_per_h[1] = v,
    ),
    pr(
        "gyro.bias_z",
        107,
        "deg/h",
        None,
        "Fixed gyro bias added on top of the draw, sensor z",
        |p| p.cfg.gyro.bias_deg_per_h[2],
        |p, v| p.cfg.gyro.bias_deg_per_h[2] = v,
    ),
    pr(
        "gyro.gm_sigma",
        108,
        "deg/h",
        NONNEG,
        "Gyro Gauss-Markov bias instability, 1 sigma (0 = off)",
        |p| p.cfg.gyro.gm_sigma_deg_per_h,
        |p, v| p.cfg.gyro.gm_sigma_deg_per_h = v,
    ),
    pr(
        "gyro.gm_tau",
        109,
        "s",
        Some(1e-3),
        "Gyro Gauss-Markov correlation time",
        |p| p.cfg.gyro.gm_tau_s,
        |p, v| p.cfg.gyro.gm_tau_s = v,
    ),
    // ---- parameters: accelerometer ----
    pr(
        "accel.bias_sigma",
        110,
        "ug",
        NONNEG,
        "Accelerometer constant bias, 1 sigma per axis (drawn per run)",
        |p| p.cfg.accel.bias_sigma_ug,
        |p, v| p.cfg.accel.bias_sigma_ug = v,
    ),
    pr(
        "accel.vrw",
        111,
        "ug/Hz0.5",
        NONNEG,
        "Accelerometer velocity random walk",
        |p| p.cfg.accel.vrw_ug_per_sqrt_hz,
        |p, v| p.cfg.accel.vrw_ug_per_sqrt_hz = v,
    ),
    pr(
        "accel.scale_factor_sigma",
        112,
        "ppm",
        NONNEG,
        "Accelerometer scale factor error, 1 sigma",
        |p| p.cfg.accel.scale_factor_sigma_ppm,
        |p, v| p.cfg.accel.scale_factor_sigma_ppm = v,
    ),
    pr(
        "accel.misalignment_sigma",
        113,
        "arcsec",
        NONNEG,
        "Accelerometer misalignment, 1 sigma of each angle of eq (7)",
        |p| p.cfg.accel.misalignment_sigma_arcsec,
        |p, v| p.cfg.accel.misalignment_sigma_arcsec = v,
    ),
    pr(
        "accel.bias_x",
        114,
        "ug",
        None,
        "Fixed accelerometer bias added on top of the draw, sensor x",
        |p| p.cfg.accel.bias_ug[0],
        |p, v| p.cfg.accel.bias_ug[0] = v,
    ),
    pr(
        "accel.bias_y",
        115,
        "ug",
        None,
        "Fixed accelerometer bias added on top of the draw, sensor y",
        |p| p.cfg.accel.bias_ug[1],
        |p, v| p.cfg.accel.bias_ug[1] = v,
    ),
    pr(
        "accel.bias_z",
        116,
        "ug",
        None,
        "Fixed accelerometer bias added on top of the draw, sensor z",
        |p| p.cfg.accel.bias_ug[2],
        |p, v| p.cfg.accel.bias_ug[2] = v,
    ),
    pr(
        "accel.gm_sigma",
        117,
        "ug",
        NONNEG,
        "Accelerometer Gauss-Markov bias instability, 1 sigma (0 = off)",
        |p| p.cfg.accel.gm_sigma_ug,
        |p, v| p.cfg.accel.gm_sigma_ug = v,
    ),
    pr(
        "accel.gm_tau",
        118,
        "s",
        Some(1e-3),
        "Accelerometer Gauss-Markov correlation time",
        |p| p.cfg.accel.gm_tau_s,
        |p, v| p.cfg.accel.gm_tau_s = v,
    ),
    // ---- parameters: fixed calibration residuals (added to the 1 sigma draws) ----
    residual!("gyro.scale_factor_x", 160, "ppm", MAX_SCALE_FACTOR_PPM, "Fixed gyro scale factor residual added on top of the draw, sensor x (diagonal of S_g)", gyro.scale_factor_ppm[0]),
    residual!("gyro.scale_factor_y", 161, "ppm", MAX_SCALE_FACTOR_PPM, "Fixed gyro scale factor residual added on top of the draw, sensor y (diagonal of S_g)", gyro.scale_factor_ppm[1]),
    residual!("gyro.scale_factor_z", 162, "ppm", MAX_SCALE_FACTOR_PPM, "Fixed gyro scale factor residual added on top of the draw, sensor z (diagonal of S_g)", gyro.scale_factor_ppm[2]),
    residual!("gyro.misalignment_yz", 163, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed gyro misalignment beta_yz of eq (6), added on top of the draw", gyro.misalignment_arcsec.yz),
    residual!("gyro.misalignment_zy", 164, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed gyro misalignment beta_zy of eq (6), added on top of the draw", gyro.misalignment_arcsec.zy),
    residual!("gyro.misalignment_zx", 165, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed gyro misalignment beta_zx of eq (6), added on top of the draw", gyro.misalignment_arcsec.zx),
    residual!("gyro.g_sensitivity_xx", 166, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro x per g of specific force along x, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[0][0]),
    residual!("gyro.g_sensitivity_xy", 167, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro x per g of specific force along y, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[0][1]),
    residual!("gyro.g_sensitivity_xz", 168, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro x per g of specific force along z, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[0][2]),
    residual!("gyro.g_sensitivity_yx", 169, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro y per g of specific force along x, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[1][0]),
    residual!("gyro.g_sensitivity_yy", 170, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro y per g of specific force along y, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[1][1]),
    residual!("gyro.g_sensitivity_yz", 171, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro y per g of specific force along z, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[1][2]),
    residual!("gyro.g_sensitivity_zx", 172, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro z per g of specific force along x, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[2][0]),
    residual!("gyro.g_sensitivity_zy", 173, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro z per g of specific force along y, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[2][1]),
    residual!("gyro.g_sensitivity_zz", 174, "deg/h/g", MAX_G_SENSITIVITY_DEG_PER_H_PER_G, "Fixed g-dependent gyro bias K_g, gyro z per g of specific force along z, added on top of the draw", gyro.g_sensitivity_deg_per_h_per_g[2][2]),
    residual!("accel.scale_factor_x", 175, "ppm", MAX_SCALE_FACTOR_PPM, "Fixed accelerometer scale factor residual added on top of the draw, sensor x (diagonal of S_a)", accel.scale_factor_ppm[0]),
    residual!("accel.scale_factor_y", 176, "ppm", MAX_SCALE_FACTOR_PPM, "Fixed accelerometer scale factor residual added on top of the draw, sensor y (diagonal of S_a)", accel.scale_factor_ppm[1]),
    residual!("accel.scale_factor_z", 177, "ppm", MAX_SCALE_FACTOR_PPM, "Fixed accelerometer scale factor residual added on top of the draw, sensor z (diagonal of S_a)", accel.scale_factor_ppm[2]),
    residual!("accel.misalignment_xz", 178, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed accelerometer misalignment eta_xz of eq (7), added on top of the draw", accel.misalignment_arcsec.xz),
    residual!("accel.misalignment_xy", 179, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed accelerometer misalignment eta_xy of eq (7), added on top of the draw", accel.misalignment_arcsec.xy),
    residual!("accel.misalignment_yz", 180, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed accelerometer misalignment eta_yz of eq (7), added on top of the draw", accel.misalignment_arcsec.yz),
    residual!("accel.misalignment_yx", 181, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed accelerometer misalignment eta_yx of eq (7), added on top of the draw", accel.misalignment_arcsec.yx),
    residual!("accel.misalignment_zy", 182, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed accelerometer misalignment eta_zy of eq (7), added on top of the draw", accel.misalignment_arcsec.zy),
    residual!("accel.misalignment_zx", 183, "arcsec", MAX_MISALIGNMENT_ARCSEC, "Fixed accelerometer misalignment eta_zx of eq (7), added on top of the draw", accel.misalignment_arcsec.zx),
    with_max(
        pr(
            "imu.rate",
            119,
            "Hz",
            Some(MIN_IMU_RATE_HZ),
            "IMU output rate",
            |p| p.cfg.imu_rate_hz,
            |p, v| p.cfg.imu_rate_hz = v,
        ),
        MAX_IMU_RATE_HZ,
    ),
    // ---- parameters: turntable ----
    Var {
        name: "turntable.scheme",
        vr: 120,
        ty: Type::Choice(SCHEME_CHOICES),
        unit: None,
        min: Some(0.0),
        max: Some(2.0),
        description: "Rotation scheme",
        access: Access::Param {
            get: |p| scheme_to(p.cfg.turntable.scheme),
            set: |p, v| p.cfg.turntable.scheme = scheme_from(v),
        },
    },
    pr(
        "turntable.rate",
        121,
        "deg/s",
        Some(1e-3),
        "Gimbal rotation rate",
        |p| p.cfg.turntable.rate_deg_per_s,
        |p, v| p.cfg.turntable.rate_deg_per_s = v,
    ),
    pr(
        "turntable.accel",
        122,
        "deg/s2",
        Some(1e-3),
        "Gimbal rotation acceleration",
        |p| p.cfg.turntable.accel_deg_per_s2,
        |p, v| p.cfg.turntable.accel_deg_per_s2 = v,
    ),
    pr(
        "turntable.dwell",
        123,
        "s",
        NONNEG,
        "Dwell after each rotation",
        |p| p.cfg.turntable.dwell_s,
        |p, v| p.cfg.turntable.dwell_s = v,
    ),
    pr(
        "turntable.encoder_noise",
        124,
        "arcsec",
        NONNEG,
        "Encoder angle noise, 1 sigma",
        |p| p.cfg.turntable.encoder_noise_arcsec,
        |p, v| p.cfg.turntable.encoder_noise_arcsec = v,
    ),
    // ---- parameters: alignment ----
    pr(
        "align.error_east",
        125,
        "arcmin",
        None,
        "Initial attitude error phi_E",
        |p| p.cfg.align.error_east_arcmin,
        |p, v| p.cfg.align.error_east_arcmin = v,
    ),
    pr(
        "align.error_north",
        126,
        "arcmin",
        None,
        "Initial attitude error phi_N",
        |p| p.cfg.align.error_north_arcmin,
        |p, v| p.cfg.align.error_north_arcmin = v,
    ),
    pr(
        "align.error_up",
        127,
        "arcmin",
        None,
        "Initial attitude error phi_U",
        |p| p.cfg.align.error_up_arcmin,
        |p, v| p.cfg.align.error_up_arcmin = v,
    ),
    // ---- parameters: damping ----
    Var {
        name: "damping.enabled",
        vr: 128,
        ty: Type::Boolean,
        unit: None,
        min: None,
        max: None,
        description: "Horizontal velocity damping on/off",
        access: Access::Param {
            get: |p| b(p.cfg.damping.enabled),
            set: |p, v| p.cfg.damping.enabled = v != 0.0,
        },
    },
    Var {
        name: "damping.ratio",
        vr: 129,
        ty: Type::Real,
        unit: None,
        min: Some(0.0),
        max: Some(MAX_DAMPING_RATIO),
        description: "Damping ratio zeta",
        access: Access::Param {
            get: |p| p.cfg.damping.ratio,
            set: |p, v| p.cfg.damping.ratio = v,
        },
    },
    pr(
        "damping.log_scale_factor",
        130,
        "ppm",
        None,
        "Scale factor error of the internal velocity reference (log)",
        |p| p.cfg.damping.log.scale_factor_ppm,
        |p, v| p.cfg.damping.log.scale_factor_ppm = v,
    ),
    pr(
        "damping.log_bias_east",
        131,
        "m/s",
        None,
        "Bias of the internal velocity reference, east",
        |p| p.cfg.damping.log.bias_east_mps,
        |p, v| p.cfg.damping.log.bias_east_mps = v,
    ),
    pr(
        "damping.log_bias_north",
        132,
        "m/s",
        None,
        "Bias of the internal velocity reference, north",
        |p| p.cfg.damping.log.bias_north_mps,
        |p, v| p.cfg.damping.log.bias_north_mps = v,
    ),
    pr(
        "damping.log_noise",
        133,
        "m/s",
        NONNEG,
        "White noise of the internal velocity reference, 1 sigma per tick",
        |p| p.cfg.damping.log.noise_mps,
        |p, v| p.cfg.damping.log.noise_mps = v,
    ),
    pr(
        "damping.height_noise",
        134,
        "m",
        NONNEG,
        "Height reference noise, 1 sigma per tick",
        |p| p.cfg.damping.height_noise_m,
        |p, v| p.cfg.damping.height_noise_m = v,
    ),
    pr(
        "damping.vertical_time_constant",
        135,
        "s",
        Some(MIN_VERTICAL_TIME_CONSTANT_S),
        "Time constant of the vertical-channel loop",
        |p| p.cfg.damping.vertical_time_constant_s,
        |p, v| p.cfg.damping.vertical_time_constant_s = v,
    ),
    // ---- parameters: resets ----
    Var {
        name: "reset.method",
        vr: 136,
        ty: Type::Choice(RESET_CHOICES),
        unit: None,
        min: Some(0.0),
        max: Some(5.0),
        description: "Position reset method",
        access: Access::Param {
            get: |p| method_to(p.cfg.reset.method),
            set: |p, v| p.cfg.reset.method = method_from(v),
        },
    },
    fix_slot!("reset.t1", 137, 0, "First scheduled fix (0 = none)"),
    fix_slot!("reset.t2", 138, 1, "Second scheduled fix (0 = none)"),
    fix_slot!("reset.t3", 184, 2, "Scheduled fix 3 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t4", 185, 3, "Scheduled fix 4 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t5", 186, 4, "Scheduled fix 5 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t6", 187, 5, "Scheduled fix 6 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t7", 188, 6, "Scheduled fix 7 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t8", 189, 7, "Scheduled fix 8 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t9", 190, 8, "Scheduled fix 9 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t10", 191, 9, "Scheduled fix 10 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t11", 192, 10, "Scheduled fix 11 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t12", 193, 11, "Scheduled fix 12 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t13", 194, 12, "Scheduled fix 13 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t14", 195, 13, "Scheduled fix 14 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t15", 196, 14, "Scheduled fix 15 (0 = none; the nonzero reset.t* in order are the fix times)"),
    fix_slot!("reset.t16", 197, 15, "Scheduled fix 16 (0 = none; the nonzero reset.t* in order are the fix times)"),
    pr(
        "fix.noise",
        139,
        "m",
        NONNEG,
        "Horizontal noise of the scheduled fixes, 1 sigma per axis",
        |p| p.cfg.reset.fix_noise_m,
        |p, v| p.cfg.reset.fix_noise_m = v,
    ),
    Var {
        name: "seed",
        vr: 140,
        ty: Type::Integer,
        unit: None,
        min: Some(0.0),
        max: None,
        description: "Seed of every random stream",
        access: Access::Param {
            get: |p| p.cfg.seed as f64,
            set: |p, v| p.cfg.seed = v as u64,
        },
    },
    // ---- parameters: reset metrics (drins::metrics) ----
    pr(
        "metrics.t2",
        147,
        "h",
        NONNEG,
        "Second fix time t2 of the metrics.* outputs (0 = the second scheduled fix reset.t*; set it for external fixes)",
        |p| p.metrics_t2_h,
        |p, v| p.metrics_t2_h = v,
    ),
    pr(
        "metrics.window",
        148,
        "h",
        NONNEG,
        "Window W after t2 of metrics.max_radial_window (the paper's 51 h)",
        |p| p.metrics_window_h,
        |p, v| p.metrics_window_h = v,
    ),
    // ---- parameters: plausibility of the truth inputs (drins::truth::plausibility) ----
    pr(
        "plausibility.speed_warn",
        141,
        "m/s",
        Some(1e-3),
        "Ground speed of the truth inputs above which fmi2Warning is returned (once per episode)",
        |p| p.cfg.plausibility.speed_warn_mps,
        |p, v| p.cfg.plausibility.speed_warn_mps = v,
    ),
    pr(
        "plausibility.speed_max",
        142,
        "m/s",
        Some(1e-3),
        "Ground speed of the truth inputs above which fmi2DoStep fails",
        |p| p.cfg.plausibility.speed_max_mps,
        |p, v| p.cfg.plausibility.speed_max_mps = v,
    ),
    pr(
        "plausibility.accel_warn",
        143,
        "m/s2",
        Some(1e-3),
        "Acceleration implied by the velocity inputs over a step, warning bound",
        |p| p.cfg.plausibility.accel_warn_mps2,
        |p, v| p.cfg.plausibility.accel_warn_mps2 = v,
    ),
    pr(
        "plausibility.accel_max",
        144,
        "m/s2",
        Some(1e-3),
        "Acceleration implied by the velocity inputs over a step, error bound",
        |p| p.cfg.plausibility.accel_max_mps2,
        |p, v| p.cfg.plausibility.accel_max_mps2 = v,
    ),
    pr(
        "plausibility.jump_warn",
        145,
        "m",
        Some(1e-3),
        "Distance of the truth inputs from the internal truth, warning bound",
        |p| p.cfg.plausibility.jump_warn_m,
        |p, v| p.cfg.plausibility.jump_warn_m = v,
    ),
    pr(
        "plausibility.jump_max",
        146,
        "m",
        Some(1e-3),
        "Distance of the truth inputs from the internal truth, error bound (inputs not connected at initialization?)",
        |p| p.cfg.plausibility.jump_max_m,
        |p, v| p.cfg.plausibility.jump_max_m = v,
    ),
];

/// The table: parameters and inputs ([`LOCAL`]), then every output of the
/// core's table ([`drins::outputs::OUTPUTS`], value reference = the output's
/// id), then [`FMU_OUTPUTS`]. Order = order in ModelVariables (index = position + 1); value
/// references are unique across all types.
pub static VARS: LazyLock<Vec<Var>> = LazyLock::new(|| {
    LOCAL
        .iter()
        .copied()
        .chain(OUTPUTS.iter().map(output_var))
        .chain(FMU_OUTPUTS.iter().copied())
        .collect()
});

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

const BEHAVIOUR: &str = "<p>At fmi2DoStep(t, h) the FMU applies an external fix on a rising edge of fix.valid, sets the damping reference from ref.v_* while ref.valid, reports the distance between its internal truth and the truth inputs at t as truth.tracking_error, extrapolates the inputs to t + h (with the input derivatives of fmi2SetRealInputDerivatives when given, else position along the input velocity with velocity and attitude held) and runs every IMU tick up to t + h. No direct feedthrough.</p>";

/// The model's identity and table, as the shell and its generators see them.
/// Each parameter's description ends with its scenario key
/// ([`crate::scenario_keys`]), for masters that map scenario files onto the
/// FMU: "… [sim] gyro.bias_deg_per_h[0]".
pub fn identity() -> &'static Identity<DualAxisIns> {
    static ID: OnceLock<Identity<DualAxisIns>> = OnceLock::new();
    ID.get_or_init(|| Identity {
        model_name: MODEL_NAME,
        model_identifier: MODEL_IDENTIFIER,
        description: "Dual-axis rotational INS simulator (Zheng et al. 2015): turntable, IMU errors, damped strapdown, TPR resets",
        generation_tool: format!("drins-fmu {}", env!("CARGO_PKG_VERSION")),
        source: "fmu/src/vars.rs",
        can_interpolate_inputs: true,
        units: UNITS,
        log_categories: drins_fmi2_shell::xml::LOG_CATEGORIES,
        default_experiment: (DEFAULT_START_S, DEFAULT_STOP_S, DEFAULT_STEP_S),
        behaviour_html: BEHAVIOUR,
        vars: Table(VARS.as_slice()),
        annotate: |i| {
            crate::scenario_keys::scenario_keys()[i]
                .as_ref()
                .map(|k| format!("[sim] {k}"))
        },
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
    fn exactly_nine_continuous_inputs() {
        // fmpy 0.3.32 allocates exactly 9 input derivatives.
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
                Type::String => unreachable!("DualAxisINS has no String variable"),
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
                Access::Output(_) | Access::Text { .. } => {}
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
    fn choice_items_match_the_core_order() {
        for (name, v, _) in SCHEME_CHOICES {
            assert_eq!(Scheme::ALL[*v as usize].name(), *name);
        }
        for (name, v, _) in RESET_CHOICES {
            assert_eq!(ResetMethod::ALL[*v as usize].name(), *name);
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
