//! The frames the truth can be given in (docs/conventions.md#local-frames):
//! geodetic (latitude, longitude, height, ENU velocity, roll/pitch/heading
//! in degrees: [`TruthInputs`]) or a flat local frame at a geodetic origin,
//! as marine models (NED: north, east, down; Forward-Right-Down body, Z-Y-X
//! Euler angles, yaw clockwise from north) and robotics simulators (ENU,
//! REP 103: east, north, up; Forward-Left-Up body, yaw counter-clockwise
//! from east) write it, in metres and radians ([`LocalInputs`]).
//!
//! The one conversion of inputs in any frame to the geodetic inputs the core
//! runs on is [`resolve`]: the FMU, the C API and the CSV truth source call
//! it (through [`crate::Simulator::resolve`] or directly). A local position
//! is mapped to geodetic coordinates by integrating along the path — dL =
//! dN/(R_M + h), dλ = dE/((R_N + h)·cos L), with the radii at the midpoint of
//! each increment — from an [`Anchor`], the last point of the path in both
//! coordinates, which the simulator moves to every truth sample it is handed.
//! So the model's "down" stays on the local vertical and its velocity and
//! heading are those of the mapped path: the local-level velocity the INS
//! senses is the model's, rotated NED/ENU, and north is true north
//! everywhere (no grid convergence). [`Anchor::local_of`] is the inverse, for
//! the `nav.*` outputs and Trajectory.fmu's `local.*`.
//!
//! With `derive_velocity` the velocity comes from the position inputs and
//! the attitude rates from the attitude inputs ([`derive`]: the backward
//! difference over the last communication step, or the input derivatives
//! where the caller gives them), so a model that gives positions and yaw
//! only can be connected directly.

use super::{InputDerivatives, TruthInputs, MAX_ABS_HEADING_DEG, MAX_ABS_HEIGHT_M};
use super::{MAX_ABS_LAT_DEG, MAX_ABS_LAT_RAD, MAX_ABS_PITCH_DEG, MAX_ABS_ROLL_DEG};
use crate::attitude::{wrap_pi, Euler};
use crate::earth::Radii;
use crate::error::{Error, Result};
use crate::params::{params, Range};
use crate::units::DEG;
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// Largest |local.x|, |local.y| (m): 1000 km from the origin. A flat frame
/// over such distances is a convention, not a geometry (docs/conventions.md
/// "Local frames"); beyond it the input is refused.
pub const MAX_ABS_LOCAL_M: f64 = 1.0e6;

/// The frame of the truth inputs (FMU `truth.frame`, scenario `[truth] frame`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Frame {
    /// `truth.*`: latitude, longitude, height, ENU velocity, roll/pitch/heading (deg).
    #[default]
    Geodetic,
    /// `local.*`: north, east, down (m) from the origin; FRD body, Z-Y-X Euler (rad), yaw clockwise from north.
    LocalNed,
    /// `local.*`: east, north, up (m) from the origin; FLU body (REP 103), yaw counter-clockwise from east.
    LocalEnu,
}

/// The description of a frame.
#[derive(Debug, Clone, Copy)]
pub struct FrameSpec {
    /// The name in scenario files.
    pub name: &'static str,
    /// The FMU Integer value (= the position in [`Frame::ALL`]).
    pub value: i32,
    /// One line, ASCII (the FMU's choice list).
    pub description: &'static str,
}

impl Frame {
    /// Every frame, in the order of their values.
    pub const ALL: [Frame; 3] = [Frame::Geodetic, Frame::LocalNed, Frame::LocalEnu];

    pub const fn spec(self) -> FrameSpec {
        let (name, value, description) = match self {
            Frame::Geodetic => (
                "geodetic",
                0,
                "truth.* inputs: latitude, longitude [deg], height [m], ENU velocity, roll/pitch/heading [deg]",
            ),
            Frame::LocalNed => (
                "local_ned",
                1,
                "local.* inputs: north, east, down [m] from origin.*; FRD body, yaw clockwise from north [rad]",
            ),
            Frame::LocalEnu => (
                "local_enu",
                2,
                "local.* inputs: east, north, up [m] from origin.*; FLU body (REP 103), yaw counter-clockwise from east [rad]",
            ),
        };
        FrameSpec {
            name,
            value,
            description,
        }
    }

    pub const fn name(self) -> &'static str {
        self.spec().name
    }

    /// True for the two local frames.
    pub fn is_local(self) -> bool {
        self != Frame::Geodetic
    }

    /// The axes of the frame's local coordinates: NED for `local_ned`, ENU
    /// for `local_enu` and for the `nav.*` outputs of `geodetic`.
    fn is_ned(self) -> bool {
        self == Frame::LocalNed
    }

    /// North, east, down of a vector given in the frame's axes.
    pub fn ned_of(self, [x, y, z]: [f64; 3]) -> [f64; 3] {
        if self.is_ned() {
            [x, y, z]
        } else {
            [y, x, -z]
        }
    }

    /// A north-east-down vector in the frame's axes (the inverse of [`ned_of`](Self::ned_of)).
    pub fn axes_of(self, [n, e, d]: [f64; 3]) -> [f64; 3] {
        if self.is_ned() {
            [n, e, d]
        } else {
            [e, n, -d]
        }
    }

    /// The vehicle attitude (docs/conventions.md: roll right side down,
    /// pitch nose up, heading clockwise from north) of the frame's (roll,
    /// pitch, yaw): NED Z-Y-X of an FRD body is the same three angles; ENU
    /// Z-Y-X of an FLU body (REP 103) has pitch nose down and yaw
    /// counter-clockwise from east: pitch = −pitch_FLU, heading = π/2 − yaw.
    pub fn euler_of(self, [roll, pitch, yaw]: [f64; 3]) -> Euler {
        if self.is_ned() {
            Euler {
                roll_rad: roll,
                pitch_rad: pitch,
                heading_rad: yaw,
            }
        } else {
            Euler {
                roll_rad: roll,
                pitch_rad: -pitch,
                heading_rad: FRAC_PI_2 - yaw,
            }
        }
    }

    /// The frame's (roll, pitch, yaw) of a vehicle attitude (the inverse of
    /// [`euler_of`](Self::euler_of); the yaw as continuous as the heading).
    pub fn angles_of(self, e: &Euler) -> [f64; 3] {
        if self.is_ned() {
            [e.roll_rad, e.pitch_rad, e.heading_rad]
        } else {
            [e.roll_rad, -e.pitch_rad, FRAC_PI_2 - e.heading_rad]
        }
    }

    /// For each of north, east, down: the index of the frame's axis that
    /// holds it and its sign.
    fn ned_axes(self) -> ([usize; 3], [f64; 3]) {
        if self.is_ned() {
            ([0, 1, 2], [1.0, 1.0, 1.0])
        } else {
            ([1, 0, 2], [1.0, 1.0, -1.0])
        }
    }

    /// The sign of the rate of (roll, pitch, yaw) in the rate of (roll,
    /// pitch, heading).
    fn rate_signs(self) -> [f64; 3] {
        if self.is_ned() {
            [1.0, 1.0, 1.0]
        } else {
            [1.0, -1.0, -1.0]
        }
    }
}

crate::params::choice!(Frame, Frame::ALL);

params! {
    /// The frame the truth is given in and the origin of the local frames
    /// (docs/conventions.md#local-frames). In scenario files these are keys
    /// of `[truth]` (`frame = "local_ned"`, `origin_latitude_deg`, …).
    pub struct FrameConfig => FrameSi {
        /// The frame of the truth inputs. Default geodetic.
        frame: Frame = Frame::Geodetic => frame, value {
            fmu: (Frame, "truth.frame", 150, -, "Frame of the truth inputs"),
        };
        /// Geodetic latitude of the local frame's origin (deg). Default 0.
        origin_latitude_deg: f64 = 0.0 => origin_latitude_rad * DEG, value {
            range: Range::symmetric(MAX_ABS_LAT_DEG)
                .because("the ENU mechanization's latitude limit"),
            fmu: (Frame, "origin.latitude", 151, "deg", "Geodetic latitude of the origin of the local frame (local_ned, local_enu)"),
        };
        /// Longitude of the origin (deg). Default 0.
        origin_longitude_deg: f64 = 0.0 => origin_longitude_rad * DEG, value {
            range: Range::symmetric(180.0),
            fmu: (Frame, "origin.longitude", 152, "deg", "Longitude of the origin of the local frame"),
        };
        /// Height of the origin above the ellipsoid (m). Default 0.
        origin_height_m: f64 = 0.0 => origin_height_m, value {
            range: Range::symmetric(MAX_ABS_HEIGHT_M),
            fmu: (Frame, "origin.height", 153, "m", "Height of the origin above the WGS-84 ellipsoid (local z = 0 there)"),
        };
        /// Velocity from the position inputs and attitude rates from the
        /// attitude inputs (the velocity inputs are ignored). Default false.
        derive_velocity: bool = false => derive_velocity, value {
            fmu: (Frame, "truth.derive_velocity", 154, -, "true: the truth velocity is derived from the position inputs and the attitude rates from the attitude inputs (velocity inputs ignored)"),
        };
    }
}

/// Truth in a local frame, as a caller hands it in (the FMU's `local.*`
/// inputs, the C API's `drins_local_sample`, a local truth CSV row): the
/// position (m) and velocity (m/s) in the frame's axes, the frame's Z-Y-X
/// Euler angles (rad; the yaw may be unwrapped).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LocalInputs {
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub yaw_rad: f64,
    pub vx_mps: f64,
    pub vy_mps: f64,
    pub vz_mps: f64,
}

/// The names of the geodetic truth inputs (the FMU's `truth.*`), in the
/// order of [`TruthInputs::to_array`].
pub const TRUTH_NAMES: [&str; TruthInputs::N] = [
    "truth.latitude",
    "truth.longitude",
    "truth.height",
    "truth.v_east",
    "truth.v_north",
    "truth.v_up",
    "truth.roll",
    "truth.pitch",
    "truth.heading",
];

/// The names of the local inputs, in the order of [`LocalInputs::to_array`].
pub const LOCAL_NAMES: [&str; LocalInputs::N] = [
    "local.x",
    "local.y",
    "local.z",
    "local.roll",
    "local.pitch",
    "local.yaw",
    "local.vx",
    "local.vy",
    "local.vz",
];

impl LocalInputs {
    /// Number of inputs.
    pub const N: usize = 9;

    /// x, y, z, roll, pitch, yaw, vx, vy, vz.
    pub fn to_array(&self) -> [f64; Self::N] {
        [
            self.x_m,
            self.y_m,
            self.z_m,
            self.roll_rad,
            self.pitch_rad,
            self.yaw_rad,
            self.vx_mps,
            self.vy_mps,
            self.vz_mps,
        ]
    }

    /// The inverse of [`to_array`](Self::to_array).
    pub fn from_array(a: [f64; Self::N]) -> Self {
        let [x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad, vx_mps, vy_mps, vz_mps] = a;
        LocalInputs {
            x_m,
            y_m,
            z_m,
            roll_rad,
            pitch_rad,
            yaw_rad,
            vx_mps,
            vy_mps,
            vz_mps,
        }
    }

    /// Finite, |x|, |y| ≤ [`MAX_ABS_LOCAL_M`], |z| within the height limit,
    /// roll, pitch and yaw within the truth limits; the error names the input and the value.
    pub fn validate(&self) -> Result<()> {
        let limits = [
            MAX_ABS_LOCAL_M,
            MAX_ABS_LOCAL_M,
            MAX_ABS_HEIGHT_M,
            MAX_ABS_ROLL_DEG * DEG,
            MAX_ABS_PITCH_DEG * DEG,
            MAX_ABS_HEADING_DEG * DEG,
            f64::INFINITY,
            f64::INFINITY,
            f64::INFINITY,
        ];
        let units = ["m", "m", "m", "rad", "rad", "rad", "m/s", "m/s", "m/s"];
        for k in 0..Self::N {
            let v = self.to_array()[k];
            if !v.is_finite() {
                return Err(Error::input(
                    LOCAL_NAMES[k],
                    format!("must be finite, got {v}"),
                ));
            }
            if v.abs() > limits[k] {
                return Err(Error::input(
                    LOCAL_NAMES[k],
                    format!(
                        "{v} {} is outside [-{l}, {l}] {}",
                        units[k],
                        units[k],
                        l = limits[k]
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// The truth inputs of one communication point in the configured frame.
#[derive(Debug, Clone, Copy)]
pub enum Given<'a> {
    Geodetic(&'a TruthInputs),
    Local(&'a LocalInputs),
}

/// A point of the path in both coordinates: its local north, east, down (m)
/// and its geodetic position. The map local ↔ geodetic integrates along the
/// path from one anchor to the next; the simulator keeps the anchor of the
/// last truth sample it was handed (saved with its state).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Anchor {
    pub ned_m: [f64; 3],
    pub lat_rad: f64,
    pub lon_rad: f64,
    pub h_m: f64,
}

/// Fixed-point iterations of the midpoint latitude in [`Anchor::geodetic_of`]:
/// each gains a factor ≈ e²·Δ/R (Δ the increment), so four reach rounding
/// for any increment up to [`MAX_ABS_LOCAL_M`].
const MIDPOINT_ITERATIONS: usize = 4;

impl Anchor {
    /// The origin of a local frame: local (0, 0, 0) at `origin.*`.
    pub fn origin(cfg: &FrameConfig) -> Anchor {
        Anchor {
            ned_m: [0.0; 3],
            lat_rad: cfg.origin_latitude_deg * DEG,
            lon_rad: cfg.origin_longitude_deg * DEG,
            h_m: cfg.origin_height_m,
        }
    }

    /// The anchor of a run that starts at a geodetic point: in the
    /// geodetic frame the local frame of the `nav.*` outputs is ENU at that
    /// start point; in a local frame the start point's local coordinates are
    /// one increment from the origin.
    pub fn start(cfg: &FrameConfig, lat_rad: f64, lon_rad: f64, h_m: f64) -> Anchor {
        let from = match cfg.frame {
            Frame::Geodetic => Anchor {
                ned_m: [0.0; 3],
                lat_rad,
                lon_rad,
                h_m,
            },
            _ => Anchor::origin(cfg),
        };
        from.follow(lat_rad, lon_rad, h_m)
    }

    /// The north, east, down increment (m) from this anchor to a geodetic
    /// point, with the radii at the midpoint: ΔN = ΔL·(R_M + h̄), ΔE =
    /// Δλ·(R_N + h̄)·cos L̄, ΔD = −Δh.
    #[inline]
    pub fn increment_to(&self, lat_rad: f64, lon_rad: f64, h_m: f64) -> [f64; 3] {
        let lat_mid = 0.5 * (self.lat_rad + lat_rad);
        let h_mid = 0.5 * (self.h_m + h_m);
        let (s, c) = lat_mid.sin_cos();
        let Radii { r_m, r_n } = Radii::from_sin_lat(s);
        [
            (lat_rad - self.lat_rad) * (r_m + h_mid),
            wrap_pi(lon_rad - self.lon_rad) * (r_n + h_mid) * c,
            -(h_m - self.h_m),
        ]
    }

    /// The local north, east, down (m) of a geodetic point: this anchor's
    /// plus the increment to it.
    #[inline]
    pub fn local_of(&self, lat_rad: f64, lon_rad: f64, h_m: f64) -> [f64; 3] {
        let d = self.increment_to(lat_rad, lon_rad, h_m);
        [0, 1, 2].map(|k| self.ned_m[k] + d[k])
    }

    /// The anchor moved to a geodetic point of the path.
    #[inline]
    pub fn follow(&self, lat_rad: f64, lon_rad: f64, h_m: f64) -> Anchor {
        Anchor {
            ned_m: self.local_of(lat_rad, lon_rad, h_m),
            lat_rad,
            lon_rad,
            h_m,
        }
    }

    /// The geodetic point (lat, lon rad; h m) of local north, east, down
    /// `ned_m`: the inverse of [`local_of`](Self::local_of) (the midpoint
    /// latitude found by fixed-point iteration).
    pub fn geodetic_of(&self, ned_m: [f64; 3]) -> (f64, f64, f64) {
        let [dn, de, dd] = [0, 1, 2].map(|k| ned_m[k] - self.ned_m[k]);
        let h = self.h_m - dd;
        let h_mid = 0.5 * (self.h_m + h);
        let mut lat_mid = self.lat_rad;
        for _ in 0..MIDPOINT_ITERATIONS {
            let r_m = Radii::from_sin_lat(lat_mid.sin()).r_m;
            lat_mid = self.lat_rad + 0.5 * dn / (r_m + h_mid);
        }
        let (s, c) = lat_mid.sin_cos();
        let Radii { r_m, r_n } = Radii::from_sin_lat(s);
        let lat = self.lat_rad + dn / (r_m + h_mid);
        let lon = self.lon_rad + de / ((r_n + h_mid) * c);
        (lat, lon, h)
    }

    /// Finite, and the latitude inside ±90°.
    pub fn is_sane(&self) -> bool {
        self.ned_m
            .iter()
            .chain(&[self.lat_rad, self.lon_rad, self.h_m])
            .all(|x| x.is_finite())
            && self.lat_rad.abs() < FRAC_PI_2
    }
}

/// One communication point of the inputs, as [`derive`] needs it: the time,
/// the position (local north, east, down in m in the local frames;
/// latitude, longitude in rad and height in m in the geodetic frame) and
/// the vehicle attitude (roll, pitch, heading in rad, the heading as
/// continuous as the inputs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputPoint {
    pub t_s: f64,
    pub pos: [f64; 3],
    pub att_rad: [f64; 3],
}

impl InputPoint {
    pub fn is_sane(&self) -> bool {
        std::iter::once(&self.t_s)
            .chain(&self.pos)
            .chain(&self.att_rad)
            .all(|x| x.is_finite())
    }
}

/// What [`derive`] gives: the ENU velocity (m/s) and the rates of roll,
/// pitch and heading (rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derived {
    pub v_enu_mps: [f64; 3],
    pub rates_rad_s: [f64; 3],
}

/// The velocity and attitude rates of the inputs at `now` from the point
/// before it: the backward difference over the step (the geodetic frame's
/// positions through [`Anchor::increment_to`]; roll and heading differences
/// wrapped to ±180°). None if `now` is not after `prev`.
///
/// The difference is the mean over the step, the derivative at its middle:
/// it lags the true velocity by half a communication step, |v_derived −
/// v(t)| ≤ (h/2)·max|a| + (h²/6)·max|jerk| (docs/cosimulation.md
/// "Connecting your own vehicle model").
pub fn derive(frame: Frame, prev: &InputPoint, now: &InputPoint) -> Option<Derived> {
    let dt = now.t_s - prev.t_s;
    if !(dt > 0.0) {
        return None;
    }
    let ned = match frame {
        Frame::Geodetic => {
            let [lat, lon, h] = prev.pos;
            let a = Anchor {
                ned_m: [0.0; 3],
                lat_rad: lat,
                lon_rad: lon,
                h_m: h,
            };
            a.increment_to(now.pos[0], now.pos[1], now.pos[2])
        }
        _ => [0, 1, 2].map(|k| now.pos[k] - prev.pos[k]),
    };
    let d = [0, 1, 2].map(|k| now.att_rad[k] - prev.att_rad[k]);
    Some(Derived {
        v_enu_mps: [ned[1] / dt, ned[0] / dt, -ned[2] / dt],
        rates_rad_s: [wrap_pi(d[0]) / dt, d[1] / dt, wrap_pi(d[2]) / dt],
    })
}

/// The inputs of one communication point resolved to the geodetic inputs
/// the core runs on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolved {
    /// Position, velocity and attitude in datasheet units (the velocity
    /// derived when `derive_velocity`).
    pub inputs: TruthInputs,
    /// Their derivatives (the input derivatives mapped to geodetic units,
    /// and with `derive_velocity` the derived attitude rates).
    pub derivatives: InputDerivatives,
    /// The point, for the next [`derive`].
    pub point: InputPoint,
}

impl Resolved {
    /// The sample at `t_s` (the attitude rates those of the derivatives, if any).
    pub fn sample(&self, t_s: f64) -> super::TruthSample {
        let d = &self.derivatives;
        let rates = d[6..]
            .iter()
            .any(Option::is_some)
            .then(|| [6, 7, 8].map(|i| d[i].unwrap_or(0.0)));
        self.inputs.to_sample(t_s, rates)
    }
}

/// The one conversion of the truth inputs of a communication point at
/// `t_s` (in the frame `cfg` names, with their time derivatives `der`, in
/// the order of the input struct; `None` where not given) to geodetic
/// inputs: a local position mapped from `anchor` ([`Anchor::geodetic_of`]),
/// velocity and attitude rotated into ENU and the vehicle convention
/// ([`Frame::euler_of`]); with `cfg.derive_velocity`, the velocity from the
/// position derivatives where given, else from the position difference to
/// `prev` ([`derive`]; zero without a point before), and the attitude rates
/// likewise. Geodetic inputs without `derive_velocity` come back unchanged.
pub fn resolve(
    cfg: &FrameConfig,
    anchor: &Anchor,
    prev: Option<&InputPoint>,
    t_s: f64,
    given: Given,
    der: &[Option<f64>],
) -> Result<Resolved> {
    let der: [Option<f64>; 9] = std::array::from_fn(|k| der.get(k).copied().flatten());
    match (cfg.frame, given) {
        (Frame::Geodetic, Given::Geodetic(x)) => Ok(resolve_geodetic(cfg, prev, t_s, x, der)),
        (f, Given::Local(x)) if f.is_local() => resolve_local(cfg, anchor, prev, t_s, x, der),
        (f, g) => Err(Error::config(
            "truth.frame",
            format!(
                "is {} ({}), but the truth was given as {} inputs",
                f.name(),
                f.spec().value,
                match g {
                    Given::Geodetic(_) => "geodetic (truth.*)",
                    Given::Local(_) => "local (local.*)",
                }
            ),
        )),
    }
}

fn resolve_geodetic(
    cfg: &FrameConfig,
    prev: Option<&InputPoint>,
    t_s: f64,
    x: &TruthInputs,
    der: InputDerivatives,
) -> Resolved {
    let point = InputPoint {
        t_s,
        pos: [x.lat_deg * DEG, x.lon_deg * DEG, x.h_m],
        att_rad: [x.roll_deg * DEG, x.pitch_deg * DEG, x.heading_deg * DEG],
    };
    let mut r = Resolved {
        inputs: *x,
        derivatives: der,
        point,
    };
    if !cfg.derive_velocity {
        return r;
    }
    let derived = prev.and_then(|p| derive(Frame::Geodetic, p, &point));
    let Radii { r_m, r_n } = Radii::from_sin_lat(point.pos[0].sin());
    let h = x.h_m;
    // A given position derivative is the velocity component exactly.
    let from_der = [
        der[1].map(|d| d * DEG * (r_n + h) * point.pos[0].cos()),
        der[0].map(|d| d * DEG * (r_m + h)),
        der[2],
    ];
    let v =
        [0, 1, 2].map(|k| from_der[k].unwrap_or_else(|| derived.map_or(0.0, |d| d.v_enu_mps[k])));
    [r.inputs.v_east_mps, r.inputs.v_north_mps, r.inputs.v_up_mps] = v;
    for k in 3..6 {
        r.derivatives[k] = None;
    }
    for k in 0..3 {
        if r.derivatives[6 + k].is_none() {
            r.derivatives[6 + k] = derived.map(|d| d.rates_rad_s[k] / DEG);
        }
    }
    r
}

fn resolve_local(
    cfg: &FrameConfig,
    anchor: &Anchor,
    prev: Option<&InputPoint>,
    t_s: f64,
    x: &LocalInputs,
    der: InputDerivatives,
) -> Result<Resolved> {
    let frame = cfg.frame;
    x.validate()?;
    let ned = frame.ned_of([x.x_m, x.y_m, x.z_m]);
    let (lat, lon, h) = anchor.geodetic_of(ned);
    let place = || {
        format!(
            "local.x = {} m, local.y = {} m, local.z = {} m ({}) from the origin ({}, {}) deg",
            x.x_m,
            x.y_m,
            x.z_m,
            frame.name(),
            cfg.origin_latitude_deg,
            cfg.origin_longitude_deg
        )
    };
    if !(lat.abs() <= MAX_ABS_LAT_RAD) {
        return Err(Error::input(
            if frame.is_ned() { "local.x" } else { "local.y" },
            format!(
                "{} maps to latitude {} deg, beyond ±{MAX_ABS_LAT_DEG} deg",
                place(),
                lat / DEG
            ),
        ));
    }
    if !(h.abs() <= MAX_ABS_HEIGHT_M) {
        return Err(Error::input(
            "local.z",
            format!(
                "{} is {h} m above the ellipsoid, beyond ±{MAX_ABS_HEIGHT_M} m",
                place()
            ),
        ));
    }
    let euler = frame.euler_of([x.roll_rad, x.pitch_rad, x.yaw_rad]);
    let point = InputPoint {
        t_s,
        pos: ned,
        att_rad: [euler.roll_rad, euler.pitch_rad, euler.heading_rad],
    };
    // The derivatives of the frame's axes as north-east-down ones (each NED
    // component is one of the frame's, so a missing one stays missing).
    let (axis, sign) = frame.ned_axes();
    let der_ned = |base: usize| [0, 1, 2].map(|k| der[base + axis[k]].map(|d| d * sign[k]));
    let pos_der = der_ned(0);
    let vel_der = der_ned(6);
    let derived = if cfg.derive_velocity {
        prev.and_then(|p| derive(frame, p, &point))
    } else {
        None
    };
    let v_ned = if cfg.derive_velocity {
        let d = derived.map_or([0.0; 3], |d| {
            let [e, n, u] = d.v_enu_mps;
            [n, e, -u]
        });
        [0, 1, 2].map(|k| pos_der[k].unwrap_or(d[k]))
    } else {
        frame.ned_of([x.vx_mps, x.vy_mps, x.vz_mps])
    };
    let (s, c) = lat.sin_cos();
    let Radii { r_m, r_n } = Radii::from_sin_lat(s);
    let rate_sign = frame.rate_signs();
    let att_der = [0, 1, 2].map(|k| {
        der[3 + k]
            .map(|d| d * rate_sign[k] / DEG)
            .or_else(|| derived.map(|d| d.rates_rad_s[k] / DEG))
    });
    // A derived velocity is held over the step; given velocity derivatives are used.
    let vel_der = if cfg.derive_velocity {
        [None; 3]
    } else {
        vel_der
    };
    let derivatives = [
        pos_der[0].map(|d| d / (r_m + h) / DEG),
        pos_der[1].map(|d| d / ((r_n + h) * c) / DEG),
        pos_der[2].map(|d| -d),
        vel_der[1],
        vel_der[0],
        vel_der[2].map(|d| -d),
        att_der[0],
        att_der[1],
        att_der[2],
    ];
    Ok(Resolved {
        inputs: TruthInputs {
            lat_deg: lat / DEG,
            lon_deg: lon / DEG,
            h_m: h,
            v_east_mps: v_ned[1],
            v_north_mps: v_ned[0],
            v_up_mps: -v_ned[2],
            roll_deg: euler.roll_rad / DEG,
            pitch_deg: euler.pitch_rad / DEG,
            heading_deg: euler.heading_rad / DEG,
        },
        derivatives,
        point,
    })
}

/// A vehicle state in a frame's local coordinates: `anchor`'s local
/// position of the geodetic point, the ENU velocity and the attitude in the
/// frame's axes and angles (the geodetic frame: ENU axes, REP 103 angles).
/// The yaw is as continuous as the heading given.
pub fn local_state(
    frame: Frame,
    anchor: &Anchor,
    lat_rad: f64,
    lon_rad: f64,
    h_m: f64,
    v_enu_mps: [f64; 3],
    euler: &Euler,
) -> LocalInputs {
    let axes = if frame.is_local() {
        frame
    } else {
        Frame::LocalEnu
    };
    let [x_m, y_m, z_m] = axes.axes_of(anchor.local_of(lat_rad, lon_rad, h_m));
    let [ve, vn, vu] = v_enu_mps;
    let [vx_mps, vy_mps, vz_mps] = axes.axes_of([vn, ve, -vu]);
    let [roll_rad, pitch_rad, yaw_rad] = axes.angles_of(euler);
    LocalInputs::from_array([
        x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad, vx_mps, vy_mps, vz_mps,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::{q_b_n_from_euler, rot_x, rot_y, rot_z};
    use crate::earth::{A_M, E2, F};

    fn cfg(frame: Frame, lat: f64, lon: f64, h: f64) -> FrameConfig {
        FrameConfig {
            frame,
            origin_latitude_deg: lat,
            origin_longitude_deg: lon,
            origin_height_m: h,
            derive_velocity: false,
        }
    }

    /// Meridian arc length from the equator (m), the series in n = f/(2 − f)
    /// through n⁴ (error < 0.1 mm).
    fn meridian_arc(lat: f64) -> f64 {
        let n = F / (2.0 - F);
        let (n2, n3, n4) = (n * n, n * n * n, n * n * n * n);
        A_M / (1.0 + n)
            * (1.0 + n2 / 4.0 + n4 / 64.0)
            * (lat - (1.5 * n - 9.0 / 16.0 * n3) * (2.0 * lat).sin()
                + (15.0 / 16.0 * n2 - 15.0 / 32.0 * n4) * (4.0 * lat).sin()
                - 35.0 / 48.0 * n3 * (6.0 * lat).sin()
                + 315.0 / 512.0 * n4 * (8.0 * lat).sin())
    }

    /// Isometric latitude ψ(L): dψ/dL = R_M / (R_N cos L).
    fn isometric(lat: f64) -> f64 {
        let e = E2.sqrt();
        lat.sin().atanh() - e * (e * lat.sin()).atanh()
    }

    /// The geodetic path of a straight track in a local frame, mapped step
    /// by step as the simulator does (the anchor following each point).
    fn map_track(c: &FrameConfig, points: impl Iterator<Item = [f64; 3]>) -> (f64, f64, f64) {
        let mut a = Anchor::origin(c);
        let mut last = (a.lat_rad, a.lon_rad, a.h_m);
        for p in points {
            last = a.geodetic_of(c.frame.ned_of(p));
            a = a.follow(last.0, last.1, last.2);
        }
        last
    }

    #[test]
    fn a_straight_ned_track_is_the_rhumb_line() {
        // 100 km at a course of 60 deg from (63.4, 10.4) at sea level, in
        // 25 m steps: a constant course is a loxodrome, whose closed form is
        // ΔM = s·cos χ and Δλ = tan χ·Δψ.
        // Steps of 25 m (a 25-Hz ship) and of 1 km (the radii at the
        // midpoint of each increment keep even those within a millimetre).
        let c = cfg(Frame::LocalNed, 63.4, 10.4, 0.0);
        let chi = 60.0 * DEG;
        for (n_steps, step) in [(4000, 25.0), (100, 1000.0)] {
            let (lat, lon, h) = map_track(
                &c,
                (1..=n_steps).map(|i| {
                    let s = i as f64 * step;
                    [s * chi.cos(), s * chi.sin(), 0.0]
                }),
            );
            let lat0 = 63.4 * DEG;
            let s = n_steps as f64 * step;
            let north_err = meridian_arc(lat) - meridian_arc(lat0) - s * chi.cos();
            let dlon = chi.tan() * (isometric(lat) - isometric(lat0));
            let east_err =
                (lon - 10.4 * DEG - dlon) * Radii::from_sin_lat(lat.sin()).r_n * lat.cos();
            assert!(
                north_err.abs() < 1e-3,
                "{step} m steps: north {north_err} m"
            );
            assert!(east_err.abs() < 1e-3, "{step} m steps: east {east_err} m");
            assert_eq!(h, 0.0);
        }
        // Due north at 50 m height: ∫(R_M + h) dL = ΔM + h·ΔL = the distance.
        let c = cfg(Frame::LocalNed, -33.0, 151.0, 50.0);
        let (lat, lon, h) = map_track(&c, (1..=2000).map(|i| [i as f64 * 50.0, 0.0, 0.0]));
        let lat0 = -33.0 * DEG;
        let err = meridian_arc(lat) - meridian_arc(lat0) + 50.0 * (lat - lat0) - 100_000.0;
        assert!(err.abs() < 1e-3, "north {err} m");
        assert_eq!((lon, h), (151.0 * DEG, 50.0));
        // ENU up is −down: 10 m up is 10 m above the origin's height.
        let c = cfg(Frame::LocalEnu, 10.0, 20.0, 5.0);
        let (_, _, h) = map_track(&c, std::iter::once([0.0, 0.0, 10.0]));
        assert_eq!(h, 15.0);
    }

    #[test]
    fn the_map_depends_on_the_path_as_the_flat_model_means_it() {
        // East then north and north then east end at the same local point
        // but not at the same longitude: dλ = dE/((R_N + h)·cos L).
        let c = cfg(Frame::LocalNed, 60.0, 5.0, 0.0);
        let legs = |first: usize| {
            (1..=200usize).map(move |i| {
                let s = (i.min(100) as f64, i.saturating_sub(100) as f64);
                let (a, b) = (s.0 * 500.0, s.1 * 500.0);
                if first == 0 {
                    [b, a, 0.0]
                } else {
                    [a, b, 0.0]
                }
            })
        };
        let (lat_a, lon_a, _) = map_track(&c, legs(0));
        let (lat_b, lon_b, _) = map_track(&c, legs(1));
        assert!((lat_a - lat_b).abs() * 6.4e6 < 1e-6);
        // E·N·tan L / R ≈ 50 km · 50 km · 1.73 / 6.4e6 ≈ 0.7 km apart.
        let de = (lon_a - lon_b) * 6.39e6 * (60.0 * DEG).cos();
        assert!(de.abs() > 500.0 && de.abs() < 900.0, "{de} m");
    }

    #[test]
    fn geodetic_to_local_to_geodetic_round_trips() {
        // A circling, climbing path of 2 h at 25 Hz: local by the inverse,
        // then geodetic again by the forward map from the same origin.
        let c = cfg(Frame::LocalEnu, 45.0, -120.0, 100.0);
        let geo = |k: usize| {
            let t = k as f64 * 0.04;
            let w = 2.0 * std::f64::consts::PI / 600.0;
            (
                (45.0 + 0.02 * (w * t).sin() + 1e-6 * t) * DEG,
                (-120.0 + 0.03 * (1.0 - (w * t).cos())) * DEG,
                100.0 + 30.0 * (w * t).sin(),
            )
        };
        let n = 180_000;
        let mut inv = Anchor::start(&c, geo(0).0, geo(0).1, geo(0).2);
        let mut fwd = Anchor::origin(&c);
        let mut worst: f64 = 0.0;
        for k in 0..n {
            let (lat, lon, h) = geo(k);
            inv = inv.follow(lat, lon, h);
            let back = fwd.geodetic_of(inv.ned_m);
            fwd = fwd.follow(back.0, back.1, back.2);
            let d = Anchor {
                ned_m: [0.0; 3],
                lat_rad: lat,
                lon_rad: lon,
                h_m: h,
            }
            .increment_to(back.0, back.1, back.2);
            worst = worst.max(d.iter().map(|x| x.abs()).fold(0.0, f64::max));
        }
        assert!(worst < 1e-6, "{worst} m");
        // And one increment of 300 km from the origin, both ways.
        let a = Anchor::origin(&c);
        let p = [250e3, -170e3, -40.0];
        let (lat, lon, h) = a.geodetic_of(p);
        let q = a.local_of(lat, lon, h);
        for k in 0..3 {
            assert!((p[k] - q[k]).abs() < 1e-7, "{p:?} {q:?}");
        }
    }

    /// C_b^n of a vehicle attitude as a matrix (b = Right-Forward-Up, n = ENU).
    fn c_b_n(e: &Euler) -> nalgebra::Matrix3<f64> {
        q_b_n_from_euler(e).to_rotation_matrix().into_inner()
    }

    #[test]
    fn attitude_conventions_of_the_local_frames() {
        // Closed cases.
        let ned = |r: f64, p: f64, y: f64| Frame::LocalNed.euler_of([r, p, y]);
        let enu = |r: f64, p: f64, y: f64| Frame::LocalEnu.euler_of([r, p, y]);
        assert_eq!(ned(0.0, 0.0, FRAC_PI_2).heading_rad, FRAC_PI_2);
        assert_eq!(enu(0.0, 0.0, 0.0).heading_rad, FRAC_PI_2);
        assert_eq!(enu(0.0, 0.0, FRAC_PI_2).heading_rad, 0.0);
        assert_eq!(
            enu(0.0, 0.1, 0.0).pitch_rad,
            -0.1,
            "FLU pitch + is nose down"
        );
        assert_eq!(ned(0.0, 0.1, 0.0).pitch_rad, 0.1, "FRD pitch + is nose up");
        assert_eq!(enu(0.2, 0.0, 0.0).roll_rad, 0.2);
        assert_eq!(ned(0.2, 0.0, 0.0).roll_rad, 0.2);
        // The general case against the rotation matrices of each convention:
        // NED: C_FRD^NED = Rz(yaw)·Ry(pitch)·Rx(roll); ENU (REP 103): C_FLU^ENU
        // likewise; the project's C_RFU^ENU relates by fixed axis permutations.
        let p_ned_enu = nalgebra::Matrix3::new(0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0);
        let frd_to_rfu = p_ned_enu; // x_r = y_f, y_f = x_f, z_u = −z_d: the same permutation
        let flu_to_rfu = rot_z(FRAC_PI_2).to_rotation_matrix().into_inner();
        let zyx = |r: f64, p: f64, y: f64| {
            (rot_z(y) * rot_y(p) * rot_x(r))
                .to_rotation_matrix()
                .into_inner()
        };
        for (r, p, y) in [(0.3, -0.4, 2.0), (-1.2, 0.7, -2.9), (0.05, 0.01, 5.0)] {
            let want_ned = zyx(r, p, y);
            let got_ned = p_ned_enu * c_b_n(&ned(r, p, y)) * frd_to_rfu;
            assert!((want_ned - got_ned).norm() < 1e-12, "NED {r} {p} {y}");
            let want_enu = zyx(r, p, y);
            let got_enu = c_b_n(&enu(r, p, y)) * flu_to_rfu;
            assert!((want_enu - got_enu).norm() < 1e-12, "ENU {r} {p} {y}");
            for f in [Frame::LocalNed, Frame::LocalEnu] {
                let back = f.angles_of(&f.euler_of([r, p, y]));
                for (a, b) in back.iter().zip([r, p, y]) {
                    assert!((a - b).abs() < 1e-15, "{f:?}");
                }
            }
        }
        // Axes: a vector round-trips, and NED ↔ ENU swap and negate.
        assert_eq!(Frame::LocalEnu.ned_of([1.0, 2.0, 3.0]), [2.0, 1.0, -3.0]);
        assert_eq!(Frame::LocalEnu.axes_of([2.0, 1.0, -3.0]), [1.0, 2.0, 3.0]);
        assert_eq!(Frame::LocalNed.ned_of([1.0, 2.0, 3.0]), [1.0, 2.0, 3.0]);
    }

    #[test]
    fn derive_is_the_backward_difference_half_a_step_late() {
        // x = a·t²/2 north, heading turning at 0.1 rad/s across north.
        let a = 0.3;
        let pt = |t: f64| InputPoint {
            t_s: t,
            pos: [0.5 * a * t * t, 2.0 * t, 0.0],
            // Across north between t − h and t.
            att_rad: [
                0.0,
                0.0,
                (std::f64::consts::TAU + 0.1 * (t - 10.0 + 0.02)).rem_euclid(std::f64::consts::TAU),
            ],
        };
        let (t, h) = (10.0, 0.04);
        let d = derive(Frame::LocalNed, &pt(t - h), &pt(t)).unwrap();
        // (x(t) − x(t−h))/h = a·(t − h/2): the velocity half a step ago.
        assert!((d.v_enu_mps[1] - a * (t - h / 2.0)).abs() < 1e-9);
        assert!((d.v_enu_mps[0] - 2.0).abs() < 1e-9);
        assert!((d.rates_rad_s[2] - 0.1).abs() < 1e-9, "{d:?}");
        assert_eq!(derive(Frame::LocalNed, &pt(t), &pt(t)), None);
        // Geodetic positions: the increment over the step.
        let g = |t: f64| InputPoint {
            t_s: t,
            pos: [0.5 + 1e-6 * t, 2.0, 10.0 + 0.5 * t],
            att_rad: [0.0; 3],
        };
        let d = derive(Frame::Geodetic, &g(0.0), &g(1.0)).unwrap();
        let rm = Radii::from_sin_lat((0.5f64 + 0.5e-6).sin()).r_m;
        assert!((d.v_enu_mps[1] - 1e-6 * (rm + 10.25)).abs() < 1e-9, "{d:?}");
        assert!((d.v_enu_mps[2] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn resolve_maps_local_inputs_and_names_bad_ones() {
        let c = cfg(Frame::LocalNed, 63.0, 10.0, 2.0);
        let o = Anchor::origin(&c);
        let x = LocalInputs {
            x_m: 100.0,
            y_m: -50.0,
            z_m: 1.0,
            yaw_rad: FRAC_PI_2,
            vx_mps: 1.0,
            vy_mps: 2.0,
            vz_mps: 0.5,
            ..Default::default()
        };
        let r = resolve(&c, &o, None, 5.0, Given::Local(&x), &[None; 9]).unwrap();
        assert_eq!(r.inputs.heading_deg, 90.0);
        assert_eq!(
            [r.inputs.v_east_mps, r.inputs.v_north_mps, r.inputs.v_up_mps],
            [2.0, 1.0, -0.5]
        );
        assert_eq!(r.inputs.h_m, 1.0);
        let back = o.local_of(r.inputs.lat_deg * DEG, r.inputs.lon_deg * DEG, r.inputs.h_m);
        assert!((back[0] - 100.0).abs() < 1e-6 && (back[1] + 50.0).abs() < 1e-6);
        assert_eq!(r.sample(5.0).euler_rate_rad_s, None);
        // Derivatives of the local inputs become geodetic ones.
        let mut der = [None; 9];
        der[0] = Some(3.0);
        der[5] = Some(0.2);
        let r = resolve(&c, &o, None, 5.0, Given::Local(&x), &der).unwrap();
        let rm = Radii::from_sin_lat((r.inputs.lat_deg * DEG).sin()).r_m;
        assert!((r.derivatives[0].unwrap() * DEG * (rm + 1.0) - 3.0).abs() < 1e-9);
        assert_eq!(r.derivatives[1], None);
        assert!((r.derivatives[8].unwrap() - 0.2 / DEG).abs() < 1e-12);
        // Bad values are named with their value.
        for (k, v, what) in [
            (0, f64::NAN, "NaN"),
            (1, 2e6, "2000000"),
            (5, f64::INFINITY, "inf"),
        ] {
            let mut a = x.to_array();
            a[k] = v;
            let bad = LocalInputs::from_array(a);
            let e = resolve(&c, &o, None, 5.0, Given::Local(&bad), &[None; 9])
                .unwrap_err()
                .to_string();
            assert!(e.contains(LOCAL_NAMES[k]) && e.contains(what), "{e}");
        }
        // The wrong kind of inputs for the frame.
        let e = resolve(
            &c,
            &o,
            None,
            0.0,
            Given::Geodetic(&TruthInputs::from_array([0.0; 9])),
            &[],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("truth.frame") && e.contains("local_ned"), "{e}");
        // Near the pole a local offset can leave the latitude band.
        let polar = cfg(Frame::LocalEnu, 89.0, 0.0, 0.0);
        let far = LocalInputs {
            y_m: 200e3,
            ..Default::default()
        };
        let e = resolve(
            &polar,
            &Anchor::origin(&polar),
            None,
            0.0,
            Given::Local(&far),
            &[],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("local.y") && e.contains("latitude"), "{e}");
    }

    #[test]
    fn derive_velocity_from_positions_and_derivatives() {
        let mut c = cfg(Frame::LocalEnu, 30.0, 114.0, 0.0);
        c.derive_velocity = true;
        let o = Anchor::origin(&c);
        let at = |t: f64| LocalInputs {
            x_m: 2.0 * t,
            y_m: -t,
            yaw_rad: 0.05 * t,
            vx_mps: 99.0, // ignored
            ..Default::default()
        };
        let r0 = resolve(&c, &o, None, 0.0, Given::Local(&at(0.0)), &[]).unwrap();
        assert_eq!(r0.inputs.v_east_mps, 0.0, "no point before: at rest");
        assert_eq!(r0.derivatives[8], None);
        let r1 = resolve(&c, &o, Some(&r0.point), 0.5, Given::Local(&at(0.5)), &[]).unwrap();
        assert!((r1.inputs.v_east_mps - 2.0).abs() < 1e-12);
        assert!((r1.inputs.v_north_mps + 1.0).abs() < 1e-12);
        // ENU yaw rate +0.05 rad/s is a heading rate of −0.05 rad/s.
        assert!((r1.derivatives[8].unwrap() * DEG + 0.05).abs() < 1e-12);
        assert_eq!(r1.derivatives[3], None, "the derived velocity is held");
        // A position derivative is the velocity itself.
        let mut der = [None; 9];
        der[1] = Some(4.0);
        let r = resolve(&c, &o, Some(&r0.point), 0.5, Given::Local(&at(0.5)), &der).unwrap();
        assert_eq!(r.inputs.v_north_mps, 4.0);
        // Geodetic inputs: velocity from the positions too.
        let mut g = cfg(Frame::Geodetic, 0.0, 0.0, 0.0);
        g.derive_velocity = true;
        let p = |t: f64| TruthInputs {
            lat_deg: 30.0 + 1e-5 * t,
            lon_deg: 114.0,
            h_m: 5.0,
            v_east_mps: 7.0,
            v_north_mps: 7.0,
            v_up_mps: 7.0,
            roll_deg: 0.0,
            pitch_deg: 0.0,
            heading_deg: 359.0 + t,
        };
        let a = resolve(&g, &o, None, 0.0, Given::Geodetic(&p(0.0)), &[]).unwrap();
        let b = resolve(&g, &o, Some(&a.point), 2.0, Given::Geodetic(&p(2.0)), &[]).unwrap();
        assert!((b.inputs.v_north_mps - 1e-5 * DEG * 6.35e6).abs() < 0.02);
        assert!(b.inputs.v_east_mps.abs() < 1e-9);
        assert!(
            (b.derivatives[8].unwrap() - 1.0).abs() < 1e-9,
            "across north"
        );
        // Without derive_velocity geodetic inputs pass unchanged.
        g.derive_velocity = false;
        let same = resolve(&g, &o, Some(&a.point), 2.0, Given::Geodetic(&p(2.0)), &[]).unwrap();
        assert_eq!(same.inputs, p(2.0));
        assert_eq!(same.derivatives, [None; 9]);
    }

    #[test]
    fn local_state_inverts_resolve() {
        for frame in [Frame::LocalNed, Frame::LocalEnu] {
            let c = cfg(frame, -45.0, 170.0, 10.0);
            let o = Anchor::origin(&c);
            let x = LocalInputs {
                x_m: 1234.5,
                y_m: -987.0,
                z_m: -3.0,
                roll_rad: 0.1,
                pitch_rad: -0.05,
                yaw_rad: 2.5,
                vx_mps: 3.0,
                vy_mps: -1.0,
                vz_mps: 0.2,
            };
            let r = resolve(&c, &o, None, 0.0, Given::Local(&x), &[]).unwrap();
            let s = r.sample(0.0);
            let back = local_state(frame, &o, s.lat_rad, s.lon_rad, s.h_m, s.v_eb_n, &s.euler);
            for (a, b) in back.to_array().iter().zip(x.to_array()) {
                assert!((a - b).abs() < 1e-6, "{frame:?}: {back:?} vs {x:?}");
            }
        }
    }
}
