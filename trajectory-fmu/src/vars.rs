//! THE variable table of Trajectory.fmu, as rows of the shell's generic
//! table ([`drins_fmi2_shell::Var`]), with its units and the model's
//! identity ([`identity`]): it drives the get/set dispatch and generates
//! `modelDescription.xml`, `documentation/index.html` and the GUID. Start
//! values are read through the getters from [`Params::default`].

use crate::TrajectoryModel;
use drins::params::{self, Lens};
use drins::truth::{FrameConfig, LocalInputs};
use drins::units::DEG;
use drins_fmi2_shell::xml::{self, Unit};
use drins_fmi2_shell::{Access, Choices, GuidCell, Identity, StaticRows, Table, Type};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// A row of the table.
pub type Var = drins_fmi2_shell::Var<TrajectoryModel>;

pub const MODEL_NAME: &str = "Trajectory";
pub const MODEL_IDENTIFIER: &str = "Trajectory";

/// `trajectory.kind` values: the core's registry of kinds of trajectory.
pub static KINDS: Choices = &drins::truth::routes::CHOICES;
/// The default kind (at rest).
pub const KIND_STATIONARY: i32 = drins::truth::routes::KINDS[0].value;

/// Parameters in FMU units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub kind: i32,
    pub file: String,
    pub seed: u64,
    /// Route length (h); 0 = the route's own default (133 h land, 72 h ship).
    pub duration_h: f64,
    pub lat_deg: f64,
    pub lon_deg: f64,
    pub height_m: f64,
    pub heading_deg: f64,
    /// GNSS fix times (h); 0 = none.
    pub gnss_t1_h: f64,
    pub gnss_t2_h: f64,
    pub gnss_noise_m: f64,
    /// The frame and origin of the `local.*` outputs (`truth.frame`,
    /// `origin.*`: the core's rows, as DualAxisINS has them).
    pub frame: FrameConfig,
}

impl Default for Params {
    fn default() -> Self {
        // At rest where DualAxisINS's truth inputs start by default (Wuhan).
        Params {
            kind: KIND_STATIONARY,
            file: String::new(),
            seed: 1,
            duration_h: 0.0,
            lat_deg: drins::truth::routes::WUHAN_DEG[0],
            lon_deg: drins::truth::routes::WUHAN_DEG[1],
            height_m: drins::truth::routes::WUHAN_KAIFENG_HEIGHT_M,
            heading_deg: 0.0,
            gnss_t1_h: 0.0,
            gnss_t2_h: 0.0,
            gnss_noise_m: 3.0,
            frame: FrameConfig::default(),
        }
    }
}

/// Output values in FMU units.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// latitude, longitude [deg], height [m], v_east, v_north, v_up [m/s],
    /// roll, pitch [deg], heading [deg, unwrapped: continuous across north].
    pub truth: [f64; 9],
    pub fix_lat_deg: f64,
    pub fix_lon_deg: f64,
    pub fix_valid: bool,
    /// The trajectory in the local frame of `truth.frame` (geodetic: ENU at
    /// the start point), the yaw unwrapped like truth.heading.
    pub local: LocalInputs,
}

pub static UNITS: &[Unit] = &[
    Unit {
        name: "deg",
        base: Some(([0, 0, 0, 0, 0, 0, 0, 1], DEG)),
        display: &[("rad", DEG)],
    },
    Unit {
        name: "rad",
        base: Some(([0, 0, 0, 0, 0, 0, 0, 1], 1.0)),
        display: &[("deg", 1.0 / DEG)],
    },
    Unit {
        name: "m",
        base: Some(([0, 1, 0, 0, 0, 0, 0, 0], 1.0)),
        display: &[("km", 1e-3)],
    },
    Unit {
        name: "m/s",
        base: Some(([0, 1, -1, 0, 0, 0, 0, 0], 1.0)),
        display: &[("km/h", 3.6), ("kn", 3600.0 / 1852.0)],
    },
    Unit {
        name: "h",
        base: Some(([0, 0, 1, 0, 0, 0, 0, 0], 3600.0)),
        display: &[],
    },
];

/// How an output row reads [`Outputs`].
pub type Getter = fn(&Outputs) -> f64;

fn fix_valid(o: &Outputs) -> f64 {
    if o.fix_valid {
        1.0
    } else {
        0.0
    }
}

const fn truth_out(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    get: Getter,
) -> Var {
    Var {
        name,
        vr,
        ty: Type::Real,
        unit: Some(unit),
        min: None,
        max: None,
        description,
        access: Access::Output(get),
    }
}

#[allow(clippy::too_many_arguments)]
const fn real_param(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    min: Option<f64>,
    max: Option<f64>,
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
        max,
        description,
        access: Access::Param { get, set },
    }
}

/// The table. Order = order in ModelVariables: [`OWN`], the `local.*`
/// outputs ([`LOCAL_OUT`]), then the frame parameters of the core's table
/// ([`frame_params`]), kept in static memory ([`StaticRows`]: nothing of
/// the table stays on the heap when a host unloads the binary).
pub static VARS: StaticRows<TrajectoryModel, MAX_VARS> = StaticRows::new(|| {
    OWN.iter()
        .chain(LOCAL_OUT.iter())
        .copied()
        .chain(frame_params())
        .collect()
});

/// Room for the rows of [`VARS`].
pub const MAX_VARS: usize = 64;

/// The trajectory in a local frame: outputs named like DualAxisINS's
/// `local.*` inputs, so a master connects them one to one.
static LOCAL_OUT: [Var; LocalInputs::N] = [
    truth_out("local.x", 20, "m", "Position x in the local frame of truth.frame (local_ned: north; local_enu and geodetic: east) from origin.* (geodetic: from the start point)", |o| o.local.x_m),
    truth_out("local.y", 21, "m", "Position y (local_ned: east; local_enu and geodetic: north)", |o| o.local.y_m),
    truth_out("local.z", 22, "m", "Position z (local_ned: down; local_enu and geodetic: up)", |o| o.local.z_m),
    truth_out("local.roll", 23, "rad", "Roll, Z-Y-X Euler (NED: FRD body; ENU: FLU body)", |o| o.local.roll_rad),
    truth_out("local.pitch", 24, "rad", "Pitch (NED, FRD: nose up positive; ENU, FLU: nose down positive)", |o| o.local.pitch_rad),
    truth_out("local.yaw", 25, "rad", "Yaw (NED: clockwise from north; ENU: counter-clockwise from east), unwrapped like truth.heading", |o| o.local.yaw_rad),
    truth_out("local.vx", 26, "m/s", "Velocity along local x", |o| o.local.vx_mps),
    truth_out("local.vy", 27, "m/s", "Velocity along local y", |o| o.local.vy_mps),
    truth_out("local.vz", 28, "m/s", "Velocity along local z", |o| o.local.vz_mps),
];

/// The frame configuration in the parameters.
struct Frame;

impl Lens for Frame {
    type Root = Params;
    type Target = FrameConfig;
    fn get(p: &Params) -> &FrameConfig {
        &p.frame
    }
    fn get_mut(p: &mut Params) -> &mut FrameConfig {
        &mut p.frame
    }
}

/// `truth.frame` and `origin.*`: the core's rows ([`FrameConfig`]) with an
/// FMU variable, but `truth.derive_velocity` (Trajectory has no inputs).
fn frame_params() -> Vec<Var> {
    params::rows::<Frame>()
        .into_iter()
        .filter_map(|row| {
            let f = row.fmu?;
            let params::Access::Value { kind, get, set } = row.access else {
                return None;
            };
            let (min, max) = row.range.fmi_bounds();
            let ty = match kind {
                params::Kind::Real => Type::Real,
                params::Kind::Choice(items) => Type::Choice(items),
                _ => return None,
            };
            let (min, max) = match ty.choices() {
                Some(items) => {
                    let (lo, hi) = drins_fmi2_shell::table::choice_range(items);
                    (Some(lo), Some(hi))
                }
                None => (min, max),
            };
            let description = match f.name {
                "truth.frame" => "Frame of the local.* outputs (geodetic: ENU at the start point); the truth.* outputs are geodetic in every frame",
                _ => f.description,
            };
            Some(Var {
                name: f.name,
                vr: f.vr,
                ty,
                unit: f.unit,
                min,
                max,
                description,
                access: Access::Param { get, set },
            })
        })
        .collect()
}

/// Trajectory's own rows. Output names equal DualAxisINS's input names, so
/// a master connects them one to one.
static OWN: &[Var] = &[
    truth_out("truth.latitude", 0, "deg", "True geodetic latitude", |o| o.truth[0]),
    truth_out("truth.longitude", 1, "deg", "True longitude", |o| o.truth[1]),
    truth_out("truth.height", 2, "m", "True height above the WGS-84 ellipsoid", |o| o.truth[2]),
    truth_out("truth.v_east", 3, "m/s", "True ground velocity, east", |o| o.truth[3]),
    truth_out("truth.v_north", 4, "m/s", "True ground velocity, north", |o| o.truth[4]),
    truth_out("truth.v_up", 5, "m/s", "True ground velocity, up", |o| o.truth[5]),
    truth_out("truth.roll", 6, "deg", "True roll (right side down positive)", |o| o.truth[6]),
    truth_out("truth.pitch", 7, "deg", "True pitch (nose up positive)", |o| o.truth[7]),
    truth_out(
        "truth.heading",
        8,
        "deg",
        "True heading clockwise from north, unwrapped (continuous across north)",
        |o| o.truth[8],
    ),
    truth_out(
        "fix.latitude",
        10,
        "deg",
        "GNSS-like fix, latitude (truth + gnss.noise; valid while fix.valid)",
        |o| o.fix_lat_deg,
    ),
    truth_out("fix.longitude", 11, "deg", "GNSS-like fix, longitude", |o| o.fix_lon_deg),
    Var {
        name: "fix.valid",
        vr: 12,
        ty: Type::Boolean,
        unit: None,
        min: None,
        max: None,
        description: "true for one step at the first communication point at or after gnss.t1 and gnss.t2, after at least one step false (a fix due while it is true is raised one step later), else false",
        access: Access::Output(fix_valid as Getter),
    },
    Var {
        name: "trajectory.kind",
        vr: 100,
        ty: Type::Choice(KINDS),
        unit: None,
        min: Some(0.0),
        max: Some(3.0),
        description: "Trajectory",
        access: Access::Param {
            get: |p| p.kind as f64,
            set: |p, v| p.kind = v as i32,
        },
    },
    Var {
        name: "trajectory.file",
        vr: 101,
        ty: Type::String,
        unit: None,
        min: None,
        max: None,
        description: "CSV truth file for trajectory.kind = 3 (columns time_s, latitude_deg, longitude_deg, height_m, v_east_mps, v_north_mps, v_up_mps, roll_deg, pitch_deg, heading_deg); a relative path is looked up in the resources directory, then the working directory",
        access: Access::Text {
            get: |p| &p.file,
            set: |p, v| p.file = v.to_string(),
        },
    },
    Var {
        name: "trajectory.seed",
        vr: 102,
        ty: Type::Integer,
        unit: None,
        min: Some(0.0),
        max: None,
        description: "Seed of the route's waypoints and of the GNSS fix noise",
        access: Access::Param {
            get: |p| p.seed as f64,
            set: |p, v| p.seed = v as u64,
        },
    },
    real_param(
        "trajectory.duration",
        103,
        "h",
        Some(0.0),
        Some(10000.0),
        "Length of the named route (kinds 1, 2): a shorter Wuhan-Kaifeng run covers that fraction of the way; 0 = 133 h (land) or 72 h (ship)",
        |p| p.duration_h,
        |p, v| p.duration_h = v,
    ),
    real_param(
        "stationary.latitude",
        104,
        "deg",
        Some(-89.5),
        Some(89.5),
        "Latitude at rest (kind 0)",
        |p| p.lat_deg,
        |p, v| p.lat_deg = v,
    ),
    real_param(
        "stationary.longitude",
        105,
        "deg",
        Some(-180.0),
        Some(360.0),
        "Longitude at rest (kind 0)",
        |p| p.lon_deg,
        |p, v| p.lon_deg = v,
    ),
    real_param(
        "stationary.height",
        106,
        "m",
        Some(-1000.0),
        Some(20000.0),
        "Height at rest (kind 0)",
        |p| p.height_m,
        |p, v| p.height_m = v,
    ),
    real_param(
        "stationary.heading",
        107,
        "deg",
        Some(-360.0),
        Some(360.0),
        "Heading at rest (kind 0)",
        |p| p.heading_deg,
        |p, v| p.heading_deg = v,
    ),
    real_param(
        "gnss.t1",
        108,
        "h",
        Some(0.0),
        None,
        "First GNSS fix (0 = none)",
        |p| p.gnss_t1_h,
        |p, v| p.gnss_t1_h = v,
    ),
    real_param(
        "gnss.t2",
        109,
        "h",
        Some(0.0),
        None,
        "Second GNSS fix (0 = none)",
        |p| p.gnss_t2_h,
        |p, v| p.gnss_t2_h = v,
    ),
    real_param(
        "gnss.noise",
        110,
        "m",
        Some(0.0),
        Some(1e5),
        "GNSS fix noise, 1 sigma north and east",
        |p| p.gnss_noise_m,
        |p, v| p.gnss_noise_m = v,
    ),
    HEALTH[0],
    HEALTH[1],
];

/// The shell's `status` (vr 990) and `status.message` (vr 991), as in DualAxisINS.
const HEALTH: [Var; 2] = drins_fmi2_shell::table::health_rows(990, 991);

/// Looks a variable up by name.
pub fn by_name(name: &str) -> Option<&'static Var> {
    identity().vars.by_name(name)
}

const BEHAVIOUR: &str = "<p>A thin shell over the drins core's truth generators (drins::truth::routes and drins::truth::source): no physics here. The outputs at a communication point t are the trajectory sampled at t (after fmi2ExitInitializationMode: at the start time; after fmi2DoStep(t, h): at t + h). truth.heading is unwrapped so that an interpolating master never sweeps through a 360 to 0 jump. fix.valid is true at the first communication point at or after each of gnss.t1 and gnss.t2 and false at the next one, so DualAxisINS (which takes an external fix on the rising edge of its fix.valid input) applies each fix once; a fix needs fix.valid false for one step before it, so a second fix due in the same or the next step is raised one step later (logged in logEvents); fix.latitude/longitude are the truth at that point plus gnss.noise (1 sigma north and east, seeded by trajectory.seed). Connect truth.* and fix.* to DualAxisINS's inputs of the same names. local.* is the same trajectory in the local frame of truth.frame and origin.* (mapped along the path, as DualAxisINS maps its local.* inputs; geodetic: ENU at the start point): connect local.* to DualAxisINS with the same truth.frame and origin.* instead of truth.*.</p>";

/// The model's identity and table, as the shell and its generators see them.
pub fn identity() -> &'static Identity<TrajectoryModel> {
    static ID: OnceLock<Identity<TrajectoryModel>> = OnceLock::new();
    ID.get_or_init(|| Identity {
        model_name: MODEL_NAME,
        model_identifier: MODEL_IDENTIFIER,
        description: "Vehicle truth for DualAxisINS: at rest, the Wuhan-Kaifeng field-test route, the ship, or a CSV file; GNSS-like fixes",
        generation_tool: concat!("drins-trajectory-fmu ", env!("CARGO_PKG_VERSION")),
        source: "trajectory-fmu/src/vars.rs",
        can_interpolate_inputs: false,
        units: UNITS,
        log_categories: xml::LOG_CATEGORIES,
        default_experiment: (0.0, 3600.0, 1.0),
        behaviour_html: BEHAVIOUR,
        vars: Table(VARS.as_slice()),
        annotate: |_| None,
        guid: GuidCell::default(),
    })
}

/// The GUID: a hash of the generated model description.
pub fn guid() -> &'static str {
    identity().guid()
}

pub fn model_description() -> String {
    identity().model_description()
}

pub fn documentation_html() -> String {
    identity().documentation_html()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_consistent() {
        identity().check().unwrap();
    }

    #[test]
    fn kind_is_the_choice_list_and_bad_values_are_named() {
        let k = by_name("trajectory.kind").unwrap();
        assert_eq!(k.ty, Type::Choice(KINDS));
        let e = k.check_value(4.0).unwrap_err();
        assert!(
            e.contains("trajectory.kind") && e.contains('4') && e.contains("csv = 3"),
            "{e}"
        );
    }
}
