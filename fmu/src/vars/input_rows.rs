//! The input rows: the nine geodetic `truth.*`, the nine `local.*`, the
//! external fix and the damping reference, and the values they set
//! ([`Inputs`]).

use super::*;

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
pub(super) static INPUTS: &[Var] = &[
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
