//! Truth sources for the CLI and the C API: stationary, CSV playback, and a
//! route generator for land vehicles and ships. Each yields [`TruthSample`]s
//! at any time; the core's internal truth ([`super::Segment`]) tracks them.

use super::frames::{self, FrameConfig, Given, LocalInputs};
use super::{TruthInputs, TruthSample};
use crate::attitude::{wrap_pi, Euler};
use crate::earth::{radii, Radii};
use crate::error::{Error, Result};
use crate::units::DEG;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Half-width of the central difference used for attitude rates of the route
/// generator (s). The route's attitude is smooth at this scale; the error of
/// the rate is O(δ²·d³ψ/dt³) ≈ 1e-10 rad/s, far below anything sensed.
const RATE_DIFF_HALF_S: f64 = 1e-3;

/// Where the trajectory truth comes from: a generic source (at rest, CSV
/// playback, a route of the route generator) or a named route
/// generator at a duration and seed.
///
/// Scenario files spell it as a table tagged by `kind`: `"stationary"`,
/// `"csv"`, `"route"` (the fields of each variant), or the name of a named
/// trajectory with optional `duration_h` and `seed`. The names belong to the
/// registry of named trajectories ([`super::routes`]), which also implements
/// `Serialize` and `Deserialize` for this type; the derives here (`remote =
/// "Self"`) are the generic kinds' half of that syntax.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(
    remote = "Self",
    tag = "kind",
    rename_all = "snake_case",
    deny_unknown_fields
)]
pub enum TruthSourceConfig {
    /// A vehicle at rest.
    Stationary {
        latitude_deg: f64,
        longitude_deg: f64,
        #[serde(default)]
        height_m: f64,
        #[serde(default)]
        roll_deg: f64,
        #[serde(default)]
        pitch_deg: f64,
        #[serde(default)]
        heading_deg: f64,
    },
    /// Samples from a CSV file with columns `time_s, latitude_deg,
    /// longitude_deg, height_m, v_east_mps, v_north_mps, v_up_mps, roll_deg,
    /// pitch_deg, heading_deg`, linearly interpolated.
    Csv { path: String },
    /// A generated route (land vehicle or ship).
    Route(RouteConfig),
    /// A named route generator over `duration_h` hours with `seed`
    /// ([`RouteGenerator::config`]).
    #[serde(skip)]
    Named {
        generator: RouteGenerator,
        duration_h: f64,
        seed: u64,
    },
}

/// The `kind`s of the generic sources in scenario files (the variants of
/// [`TruthSourceConfig`] but `Named`).
pub const GENERIC_KINDS: [&str; 3] = ["stationary", "csv", "route"];

/// A route generator with a name: a pure function of (duration, seed) that
/// returns a route configuration. The named trajectories of the project are
/// the registry's ([`super::routes`]).
#[derive(Debug, Clone, Copy)]
pub struct RouteGenerator {
    /// Its `kind` in scenario files.
    pub name: &'static str,
    /// Its duration when none is given (h).
    pub default_duration_h: f64,
    /// The route over a duration (h) with a seed.
    pub route: fn(f64, u64) -> Result<RouteConfig>,
}

impl RouteGenerator {
    /// The truth source of this route over `duration_h` hours with `seed`.
    pub fn config(&self, duration_h: f64, seed: u64) -> TruthSourceConfig {
        TruthSourceConfig::Named {
            generator: *self,
            duration_h,
            seed,
        }
    }
}

/// Two generators are the same if they have the same name (names are unique
/// in the registry).
impl PartialEq for RouteGenerator {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl Default for TruthSourceConfig {
    fn default() -> Self {
        // Wuhan, the start of the paper's field test (§4.3, §5).
        TruthSourceConfig::Stationary {
            latitude_deg: 30.3947,
            longitude_deg: 114.3494,
            height_m: 0.0,
            roll_deg: 0.0,
            pitch_deg: 0.0,
            heading_deg: 0.0,
        }
    }
}

/// A sinusoidal swing: roll or pitch (deg) or heave (m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Swing {
    /// `roll`, `pitch` or `heave`.
    pub axis: SwingAxis,
    /// Amplitude: deg for roll/pitch, m for heave.
    pub amplitude: f64,
    /// Period (s).
    pub period_s: f64,
    /// Phase (deg).
    #[serde(default)]
    pub phase_deg: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SwingAxis {
    Roll,
    Pitch,
    Heave,
}

/// A stop at a waypoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stop {
    /// Index into `waypoints_deg` (0-based) where the vehicle halts.
    pub waypoint: usize,
    /// Time at rest (s).
    pub duration_s: f64,
}

fn default_cruise() -> f64 {
    15.0
}
fn default_accel() -> f64 {
    1.0
}
fn default_lat_accel() -> f64 {
    2.0
}
fn default_grade_wavelength() -> f64 {
    5000.0
}
fn default_true() -> bool {
    true
}

/// Route generator: waypoints joined by straight legs and circular arcs, a
/// raised-cosine speed profile between stops, road grade and swings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RouteConfig {
    /// Start, `[latitude, longitude]` in deg.
    pub start_deg: [f64; 2],
    /// Waypoints after the start, `[latitude, longitude]` in deg.
    pub waypoints_deg: Vec<[f64; 2]>,
    /// Mean height (m).
    #[serde(default)]
    pub height_m: f64,
    /// Cruise speed (m/s).
    #[serde(default = "default_cruise")]
    pub cruise_speed_mps: f64,
    /// Peak longitudinal acceleration of the raised-cosine ramps (m/s²).
    #[serde(default = "default_accel")]
    pub accel_mps2: f64,
    /// Lateral acceleration that sets the turn radius R = v²/a (m/s²).
    #[serde(default = "default_lat_accel")]
    pub lateral_accel_mps2: f64,
    /// Time at rest before moving off (s).
    #[serde(default)]
    pub initial_stop_s: f64,
    /// Stops at waypoints.
    #[serde(default)]
    pub stops: Vec<Stop>,
    /// Road-grade height undulation amplitude (m); pitch follows the grade.
    #[serde(default)]
    pub grade_amplitude_m: f64,
    /// Road-grade wavelength along the track (m).
    #[serde(default = "default_grade_wavelength")]
    pub grade_wavelength_m: f64,
    /// Roll/pitch/heave swings.
    #[serde(default)]
    pub swings: Vec<Swing>,
    /// Scale swings by speed/cruise speed (a land vehicle at rest does not
    /// sway); false for a ship, which rolls in the waves at rest too.
    #[serde(default = "default_true")]
    pub swings_scale_with_speed: bool,
}

/// A piece of the planar path (local east/north metres from the start).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
enum Piece {
    Line {
        p0: [f64; 2],
        dir: [f64; 2],
    },
    Arc {
        center: [f64; 2],
        r_m: f64,
        theta0: f64,
        sign: f64,
    },
}

/// One drive between two stops, in time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Drive {
    t0_s: f64,
    s0_m: f64,
    len_m: f64,
    v_mps: f64,
    ramp_s: f64,
    cruise_s: f64,
}

/// The route, ready to sample.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Route {
    cfg: RouteConfig,
    lat0: f64,
    lon0: f64,
    rm0: f64,
    rn0_cos: f64,
    pieces: Vec<(f64, f64, Piece)>, // (s_start, length, piece)
    drives: Vec<Drive>,
    total_len_m: f64,
    /// True if a drive that has ended at some time implies every earlier
    /// drive has ended too, so the current drive can be found by bisection
    /// (checked at construction; false after deserializing: linear search).
    #[serde(skip)]
    drives_ordered: bool,
    /// The path state of the last sample, reused while the along-track
    /// distance stays the same (a vehicle at rest).
    #[serde(skip)]
    memo: PathMemo,
}

/// [`Route`]'s memo of its last [`OnPath`] and heading. Everything in it is
/// a function of the bits of the along-track distance (and of the height),
/// so a hit gives the same bits as a computation. A clone starts empty; a
/// contended or poisoned lock just computes.
#[derive(Default)]
struct PathMemo(Box<std::sync::Mutex<Option<Memo>>>);

#[derive(Debug, Clone, Copy)]
struct Memo {
    s_bits: u64,
    g: OnPath,
    h_bits: u64,
    heading: f64,
}

impl Clone for PathMemo {
    fn clone(&self) -> Self {
        PathMemo::default()
    }
}

impl std::fmt::Debug for PathMemo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("PathMemo")
    }
}

impl Route {
    pub fn new(cfg: &RouteConfig) -> Result<Self> {
        let pos = |v: f64, field: &str| -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::config(field, format!("must be positive, got {v}")))
            }
        };
        pos(cfg.cruise_speed_mps, "truth.cruise_speed_mps")?;
        pos(cfg.accel_mps2, "truth.accel_mps2")?;
        pos(cfg.lateral_accel_mps2, "truth.lateral_accel_mps2")?;
        pos(cfg.grade_wavelength_m, "truth.grade_wavelength_m")?;
        if cfg.waypoints_deg.is_empty() {
            return Err(Error::config(
                "truth.waypoints_deg",
                "needs at least one waypoint",
            ));
        }
        for sw in &cfg.swings {
            pos(sw.period_s, "truth.swings.period_s")?;
        }
        let lat0 = cfg.start_deg[0] * DEG;
        let lon0 = cfg.start_deg[1] * DEG;
        super::check_latitude("truth.start_deg", lat0)
            .map_err(|e| Error::config("truth.start_deg", e.to_string()))?;
        let Radii { r_m: rm0, r_n: rn0 } = radii(lat0);
        let rn0_cos = rn0 * lat0.cos();
        let mut pts = vec![[0.0, 0.0]];
        for (i, w) in cfg.waypoints_deg.iter().enumerate() {
            super::check_latitude("truth.waypoints_deg", w[0] * DEG)
                .map_err(|e| Error::config(format!("truth.waypoints_deg[{i}]"), e.to_string()))?;
            pts.push([
                wrap_pi(w[1] * DEG - lon0) * rn0_cos,
                (w[0] * DEG - lat0) * rm0,
            ]);
        }
        for i in 1..pts.len() {
            let d =
                ((pts[i][0] - pts[i - 1][0]).powi(2) + (pts[i][1] - pts[i - 1][1]).powi(2)).sqrt();
            if d < 1.0 {
                return Err(Error::config(
                    format!("truth.waypoints_deg[{}]", i - 1),
                    "is less than 1 m from the previous point",
                ));
            }
        }
        let r_nominal = cfg.cruise_speed_mps.powi(2) / cfg.lateral_accel_mps2;
        // Corner rounding: tangent length T = R tan(|α|/2), at most 45 % of each leg.
        let n = pts.len();
        let unit = |a: [f64; 2], b: [f64; 2]| {
            let d = [b[0] - a[0], b[1] - a[1]];
            let l = (d[0] * d[0] + d[1] * d[1]).sqrt();
            ([d[0] / l, d[1] / l], l)
        };
        let mut corner_t = vec![0.0; n];
        let mut corner_r = vec![0.0; n];
        let mut corner_a = vec![0.0; n];
        for i in 1..n - 1 {
            let (d_in, l_in) = unit(pts[i - 1], pts[i]);
            let (d_out, l_out) = unit(pts[i], pts[i + 1]);
            let cross = d_in[0] * d_out[1] - d_in[1] * d_out[0];
            let dot = d_in[0] * d_out[0] + d_in[1] * d_out[1];
            let alpha = cross.atan2(dot); // counter-clockwise positive
            if alpha.abs() < 1e-9 {
                continue;
            }
            let half_tan = (alpha.abs() / 2.0).tan();
            let t = (r_nominal * half_tan).min(0.45 * l_in.min(l_out));
            corner_t[i] = t;
            corner_r[i] = t / half_tan;
            corner_a[i] = alpha;
        }
        let mut pieces = Vec::new();
        let mut s = 0.0;
        let mut stop_s = vec![0.0; n];
        for i in 0..n - 1 {
            let (d, l) = unit(pts[i], pts[i + 1]);
            let start = [
                pts[i][0] + d[0] * corner_t[i],
                pts[i][1] + d[1] * corner_t[i],
            ];
            let line_len = l - corner_t[i] - corner_t[i + 1];
            pieces.push((s, line_len, Piece::Line { p0: start, dir: d }));
            s += line_len;
            stop_s[i + 1] = s; // a stop at waypoint i+1 halts at the start of its arc
            if i + 1 < n - 1 && corner_r[i + 1] > 0.0 {
                let r = corner_r[i + 1];
                let sign = corner_a[i + 1].signum();
                let tp = [start[0] + d[0] * line_len, start[1] + d[1] * line_len];
                let normal = [-d[1] * sign, d[0] * sign];
                let center = [tp[0] + normal[0] * r, tp[1] + normal[1] * r];
                let theta0 = (tp[1] - center[1]).atan2(tp[0] - center[0]);
                let len = r * corner_a[i + 1].abs();
                pieces.push((
                    s,
                    len,
                    Piece::Arc {
                        center,
                        r_m: r,
                        theta0,
                        sign,
                    },
                ));
                s += len;
            }
        }
        let total_len_m = s;
        // Stops: along-track positions, sorted, with dwell times.
        let mut halts: Vec<(f64, f64)> = Vec::new();
        for st in &cfg.stops {
            if st.waypoint >= cfg.waypoints_deg.len() {
                return Err(Error::config(
                    "truth.stops.waypoint",
                    format!(
                        "{} is not a waypoint index (< {})",
                        st.waypoint,
                        cfg.waypoints_deg.len()
                    ),
                ));
            }
            if !(st.duration_s >= 0.0) {
                return Err(Error::config(
                    "truth.stops.duration_s",
                    format!("must be >= 0, got {}", st.duration_s),
                ));
            }
            halts.push((stop_s[st.waypoint + 1], st.duration_s));
        }
        halts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut drives = Vec::new();
        let mut t = cfg.initial_stop_s.max(0.0);
        let mut s_prev = 0.0;
        let mut push_drive = |s_to: f64, t: &mut f64, s_prev: &mut f64| {
            let len = s_to - *s_prev;
            if len > 1e-6 {
                let mut v = cfg.cruise_speed_mps;
                let mut ramp = v * PI / (2.0 * cfg.accel_mps2);
                if v * ramp > len {
                    v = (2.0 * cfg.accel_mps2 * len / PI).sqrt();
                    ramp = v * PI / (2.0 * cfg.accel_mps2);
                }
                let cruise = (len - v * ramp) / v;
                drives.push(Drive {
                    t0_s: *t,
                    s0_m: *s_prev,
                    len_m: len,
                    v_mps: v,
                    ramp_s: ramp,
                    cruise_s: cruise.max(0.0),
                });
                *t += 2.0 * ramp + cruise.max(0.0);
            }
            *s_prev = s_to;
        };
        for (s_halt, dwell) in &halts {
            push_drive(*s_halt, &mut t, &mut s_prev);
            t += dwell;
        }
        push_drive(total_len_m, &mut t, &mut s_prev);
        Ok(Route {
            cfg: cfg.clone(),
            lat0,
            lon0,
            rm0,
            rn0_cos,
            pieces,
            drives_ordered: drives_ordered(&drives),
            drives,
            total_len_m,
            memo: PathMemo::default(),
        })
    }

    /// Time at which the vehicle reaches the end of the route (s).
    pub fn duration_s(&self) -> f64 {
        self.drives
            .last()
            .map(|d| d.t0_s + 2.0 * d.ramp_s + d.cruise_s)
            .unwrap_or(0.0)
    }

    /// Total path length (m).
    pub fn length_m(&self) -> f64 {
        self.total_len_m
    }

    /// Along-track distance and speed at `t_s`.
    #[inline]
    fn along_track(&self, t_s: f64) -> (f64, f64) {
        let start = if self.drives_ordered {
            self.drives.partition_point(|d| drive_ended(d, t_s))
        } else {
            0
        };
        self.along_track_from(t_s, start)
    }

    /// [`along_track`](Self::along_track) with the drives before `start`
    /// known to have ended at `t_s`.
    fn along_track_from(&self, t_s: f64, start: usize) -> (f64, f64) {
        let mut s_done = match start.checked_sub(1) {
            Some(i) => self.drives[i].s0_m + self.drives[i].len_m,
            None => 0.0,
        };
        for d in &self.drives[start..] {
            if t_s < d.t0_s {
                return (d.s0_m, 0.0);
            }
            let tau = t_s - d.t0_s;
            let total = 2.0 * d.ramp_s + d.cruise_s;
            if tau >= total {
                s_done = d.s0_m + d.len_m;
                continue;
            }
            let ramp_up = |x: f64| 0.5 * d.v_mps * (x - d.ramp_s / PI * (PI * x / d.ramp_s).sin());
            let speed_up = |x: f64| 0.5 * d.v_mps * (1.0 - (PI * x / d.ramp_s).cos());
            return if tau < d.ramp_s {
                (d.s0_m + ramp_up(tau), speed_up(tau))
            } else if tau < d.ramp_s + d.cruise_s {
                (
                    d.s0_m + 0.5 * d.v_mps * d.ramp_s + d.v_mps * (tau - d.ramp_s),
                    d.v_mps,
                )
            } else {
                let back = total - tau;
                (d.s0_m + d.len_m - ramp_up(back), speed_up(back))
            };
        }
        (s_done, 0.0)
    }

    /// Planar position, unit tangent and curvature (1/m, CCW positive) at `s`.
    fn path(&self, s_m: f64) -> ([f64; 2], [f64; 2], f64) {
        let idx = self
            .pieces
            .partition_point(|p| p.0 <= s_m)
            .saturating_sub(1);
        let (s0, len, piece) = self.pieces[idx];
        let u = (s_m - s0).clamp(0.0, len.max(0.0));
        match piece {
            Piece::Line { p0, dir } => ([p0[0] + dir[0] * u, p0[1] + dir[1] * u], dir, 0.0),
            Piece::Arc {
                center,
                r_m,
                theta0,
                sign,
            } => {
                let th = theta0 + sign * u / r_m;
                let (s, c) = th.sin_cos();
                (
                    [center[0] + r_m * c, center[1] + r_m * s],
                    [-sign * s, sign * c],
                    sign / r_m,
                )
            }
        }
    }

    fn swing(&self, axis: SwingAxis, t_s: f64) -> (f64, f64) {
        let mut v = 0.0;
        let mut dv = 0.0;
        for sw in self.cfg.swings.iter().filter(|s| s.axis == axis) {
            let w = 2.0 * PI / sw.period_s;
            let arg = w * t_s + sw.phase_deg * DEG;
            v += sw.amplitude * arg.sin();
            dv += sw.amplitude * w * arg.cos();
        }
        (v, dv)
    }

    /// The value of [`swing`](Self::swing) alone (the same sum, no cosines).
    fn swing_value(&self, axis: SwingAxis, t_s: f64) -> f64 {
        let mut v = 0.0;
        for sw in self.cfg.swings.iter().filter(|s| s.axis == axis) {
            let w = 2.0 * PI / sw.period_s;
            let arg = w * t_s + sw.phase_deg * DEG;
            v += sw.amplitude * arg.sin();
        }
        v
    }

    /// True if every sum of `axis` swings is finite whatever the phases:
    /// then `0 · sum` is a zero and adding it to a non-zero value is exact.
    fn swing_bounded(&self, axis: SwingAxis) -> bool {
        let mut bound = 0.0;
        for sw in self.cfg.swings.iter().filter(|s| s.axis == axis) {
            bound += sw.amplitude.abs();
        }
        bound < 1e300
    }

    /// Swing gate: speed / cruise speed, or 1.
    #[inline]
    fn gate(&self, sdot: f64) -> f64 {
        if self.cfg.swings_scale_with_speed {
            sdot / self.cfg.cruise_speed_mps
        } else {
            1.0
        }
    }

    /// The part of the state that depends on the along-track distance alone.
    #[inline]
    fn on_path(&self, s: f64) -> OnPath {
        let (p, tan, _kappa) = self.path(s);
        let k = 2.0 * PI / self.cfg.grade_wavelength_m;
        let grade_h = self.cfg.grade_amplitude_m * (k * s).sin();
        let dh_ds = self.cfg.grade_amplitude_m * k * (k * s).cos();
        let lat = self.lat0 + p[1] / self.rm0;
        let (sl, cl) = lat.sin_cos();
        let Radii { r_m: rm, r_n: rn } = Radii::from_sin_lat(sl);
        OnPath {
            p,
            tan,
            grade_h,
            dh_ds,
            grade_pitch: dh_ds.atan(),
            lat,
            cl,
            rm,
            rn,
        }
    }

    /// East and north scale factors at height `h`.
    #[inline]
    fn scales(&self, g: &OnPath, h: f64) -> (f64, f64) {
        let f_e = (g.rn + h) * g.cl / self.rn0_cos;
        let f_n = (g.rm + h) / self.rm0;
        (f_e, f_n)
    }

    /// Roll and pitch at `t_s` with swing gate `gate` on `g`. A zero gate
    /// makes the pitch swing term a zero, which leaves a non-zero grade
    /// pitch unchanged: its sines are skipped then.
    #[inline]
    fn euler(&self, t_s: f64, gate: f64, g: &OnPath, heading: f64) -> Euler {
        let roll_sw = self.swing_value(SwingAxis::Roll, t_s);
        let pitch_rad =
            if gate == 0.0 && g.grade_pitch != 0.0 && self.swing_bounded(SwingAxis::Pitch) {
                g.grade_pitch
            } else {
                g.grade_pitch + gate * self.swing_value(SwingAxis::Pitch, t_s) * DEG
            };
        Euler {
            roll_rad: gate * roll_sw * DEG,
            pitch_rad,
            heading_rad: heading,
        }
    }

    /// The attitude at `t_s`, near the time of the full state `c`: what
    /// depends on the along-track distance (and the height) only is taken
    /// from `c` when it is the same distance (and height).
    #[inline]
    fn euler_near(&self, t_s: f64, c: &Centre) -> Euler {
        let (s, sdot) = self.along_track(t_s);
        let same_s = s.to_bits() == c.s.to_bits();
        let own;
        let g = if same_s {
            &c.g
        } else {
            own = self.on_path(s);
            &own
        };
        let gate = self.gate(sdot);
        let h = self.cfg.height_m + g.grade_h + gate * self.swing_value(SwingAxis::Heave, t_s);
        let heading = if same_s && h.to_bits() == c.h.to_bits() {
            c.heading
        } else {
            let (f_e, f_n) = self.scales(g, h);
            heading_of(g, f_e, f_n)
        };
        self.euler(t_s, gate, g, heading)
    }

    /// Full sample with attitude rates (central differences of the smooth
    /// attitude at t ± [`RATE_DIFF_HALF_S`]). The three attitudes share the
    /// path, grade and heading whenever the along-track distance is the same
    /// (a vehicle at rest); every value is computed by the same operations
    /// as the state at each time on its own.
    pub fn sample(&self, t_s: f64) -> TruthSample {
        let mut memo = self.memo.0.try_lock().ok();
        let last = memo.as_deref().copied().flatten();
        let (s, sdot) = self.along_track(t_s);
        let last = last.filter(|m| m.s_bits == s.to_bits());
        let g = match &last {
            Some(m) => m.g,
            None => self.on_path(s),
        };
        let gate = self.gate(sdot);
        let (heave, dheave) = self.swing(SwingAxis::Heave, t_s);
        let h = self.cfg.height_m + g.grade_h + gate * heave;
        let v_up = g.dh_ds * sdot + gate * dheave;
        let lon = self.lon0 + g.p[0] / self.rn0_cos;
        let (f_e, f_n) = self.scales(&g, h);
        let heading = match last {
            Some(m) if m.h_bits == h.to_bits() => m.heading,
            _ => heading_of(&g, f_e, f_n),
        };
        if let Some(m) = memo.as_deref_mut() {
            *m = Some(Memo {
                s_bits: s.to_bits(),
                g,
                h_bits: h.to_bits(),
                heading,
            });
        }
        drop(memo);
        let v_e = sdot * g.tan[0] * f_e;
        let v_n = sdot * g.tan[1] * f_n;
        let euler = self.euler(t_s, gate, &g, heading);
        let c = Centre { s, g, h, heading };
        let a = self.euler_near(t_s + RATE_DIFF_HALF_S, &c);
        let b = self.euler_near(t_s - RATE_DIFF_HALF_S, &c);
        let d = 2.0 * RATE_DIFF_HALF_S;
        TruthSample {
            t_s,
            lat_rad: c.g.lat,
            lon_rad: super::wrap_pi_fast(lon),
            h_m: h,
            v_eb_n: [v_e, v_n, v_up],
            euler,
            euler_rate_rad_s: Some([
                (a.roll_rad - b.roll_rad) / d,
                (a.pitch_rad - b.pitch_rad) / d,
                super::wrap_pi_fast(a.heading_rad - b.heading_rad) / d,
            ]),
        }
    }

    /// Position, velocity and attitude (without rates) at `t_s`: the
    /// straightforward evaluation [`sample`](Self::sample) must reproduce
    /// bit for bit.
    #[cfg(test)]
    fn state_reference(&self, t_s: f64) -> TruthSample {
        let (s, sdot) = self.along_track_from(t_s, 0);
        let (p, tan, _kappa) = self.path(s);
        let gate = if self.cfg.swings_scale_with_speed {
            sdot / self.cfg.cruise_speed_mps
        } else {
            1.0
        };
        let (heave, dheave) = self.swing(SwingAxis::Heave, t_s);
        let k = 2.0 * PI / self.cfg.grade_wavelength_m;
        let grade_h = self.cfg.grade_amplitude_m * (k * s).sin();
        let dh_ds = self.cfg.grade_amplitude_m * k * (k * s).cos();
        let h = self.cfg.height_m + grade_h + gate * heave;
        let v_up = dh_ds * sdot + gate * dheave;
        let lat = self.lat0 + p[1] / self.rm0;
        let lon = self.lon0 + p[0] / self.rn0_cos;
        let (sl, cl) = lat.sin_cos();
        let Radii { r_m: rm, r_n: rn } = Radii::from_sin_lat(sl);
        let f_e = (rn + h) * cl / self.rn0_cos;
        let f_n = (rm + h) / self.rm0;
        let v_e = sdot * tan[0] * f_e;
        let v_n = sdot * tan[1] * f_n;
        let heading = (tan[0] * f_e).atan2(tan[1] * f_n).rem_euclid(2.0 * PI);
        let (roll_sw, _) = self.swing(SwingAxis::Roll, t_s);
        let (pitch_sw, _) = self.swing(SwingAxis::Pitch, t_s);
        TruthSample {
            t_s,
            lat_rad: lat,
            lon_rad: wrap_pi(lon),
            h_m: h,
            v_eb_n: [v_e, v_n, v_up],
            euler: Euler {
                roll_rad: gate * roll_sw * DEG,
                pitch_rad: dh_ds.atan() + gate * pitch_sw * DEG,
                heading_rad: heading,
            },
            euler_rate_rad_s: None,
        }
    }

    /// The sample as three independent [`state_reference`](Self::state_reference)s.
    #[cfg(test)]
    fn sample_reference(&self, t_s: f64) -> TruthSample {
        let mut s = self.state_reference(t_s);
        let a = self.state_reference(t_s + RATE_DIFF_HALF_S).euler;
        let b = self.state_reference(t_s - RATE_DIFF_HALF_S).euler;
        let d = 2.0 * RATE_DIFF_HALF_S;
        s.euler_rate_rad_s = Some([
            (a.roll_rad - b.roll_rad) / d,
            (a.pitch_rad - b.pitch_rad) / d,
            wrap_pi(a.heading_rad - b.heading_rad) / d,
        ]);
        s
    }
}

/// What a route state depends on through the along-track distance alone.
#[derive(Debug, Clone, Copy)]
struct OnPath {
    /// Planar position (m) and unit tangent.
    p: [f64; 2],
    tan: [f64; 2],
    grade_h: f64,
    dh_ds: f64,
    /// atan(dh/ds).
    grade_pitch: f64,
    lat: f64,
    /// cos(lat) and the radii at lat.
    cl: f64,
    rm: f64,
    rn: f64,
}

/// The heading in [0, 2π) of the tangent with scale factors `f_e`, `f_n`.
#[inline]
fn heading_of(g: &OnPath, f_e: f64, f_n: f64) -> f64 {
    super::rem_euclid_tau((g.tan[0] * f_e).atan2(g.tan[1] * f_n))
}

/// True if the search of [`Route::along_track_from`] passes over `d` at
/// `t_s` (the drive has ended).
#[inline]
fn drive_ended(d: &Drive, t_s: f64) -> bool {
    !(t_s < d.t0_s) && t_s - d.t0_s >= 2.0 * d.ramp_s + d.cruise_s
}

/// True if [`drive_ended`] is monotone along `drives` at every time: each
/// drive has ended at the start of the next. [`drive_ended`] is monotone in
/// time for each drive (a rounded `t - t0` never decreases as `t` grows), so
/// a time at which drive k+1 has ended, being at or after its start, is one
/// at which drive k has ended.
fn drives_ordered(drives: &[Drive]) -> bool {
    drives.windows(2).all(|w| drive_ended(&w[0], w[1].t0_s))
}

/// The full state at the centre time of a sample, for its neighbours.
struct Centre {
    s: f64,
    g: OnPath,
    h: f64,
    heading: f64,
}

/// CSV playback table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CsvTable {
    rows: Vec<TruthSample>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CsvRow {
    time_s: f64,
    latitude_deg: f64,
    longitude_deg: f64,
    height_m: f64,
    v_east_mps: f64,
    v_north_mps: f64,
    v_up_mps: f64,
    roll_deg: f64,
    pitch_deg: f64,
    heading_deg: f64,
}

impl CsvRow {
    fn inputs(&self) -> TruthInputs {
        TruthInputs {
            lat_deg: self.latitude_deg,
            lon_deg: self.longitude_deg,
            h_m: self.height_m,
            v_east_mps: self.v_east_mps,
            v_north_mps: self.v_north_mps,
            v_up_mps: self.v_up_mps,
            roll_deg: self.roll_deg,
            pitch_deg: self.pitch_deg,
            heading_deg: self.heading_deg,
        }
    }
}

/// A row of a local truth table: position and yaw at least (a 3-DOF
/// model), z, roll and pitch 0 when absent, the velocity needed unless it
/// is derived.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LocalCsvRow {
    time_s: f64,
    x_m: f64,
    y_m: f64,
    #[serde(default)]
    z_m: f64,
    #[serde(default)]
    roll_rad: f64,
    #[serde(default)]
    pitch_rad: f64,
    yaw_rad: f64,
    vx_mps: Option<f64>,
    vy_mps: Option<f64>,
    vz_mps: Option<f64>,
}

impl LocalCsvRow {
    fn inputs(&self, derive_velocity: bool) -> std::result::Result<LocalInputs, String> {
        let v = |name: &str, x: Option<f64>, required: bool| match x {
            Some(v) => Ok(v),
            None if required && !derive_velocity => Err(format!(
                "column {name} is empty or missing (or set [truth] derive_velocity = true)"
            )),
            None => Ok(0.0),
        };
        Ok(LocalInputs {
            x_m: self.x_m,
            y_m: self.y_m,
            z_m: self.z_m,
            roll_rad: self.roll_rad,
            pitch_rad: self.pitch_rad,
            yaw_rad: self.yaw_rad,
            vx_mps: v("vx_mps", self.vx_mps, true)?,
            vy_mps: v("vy_mps", self.vy_mps, true)?,
            vz_mps: v("vz_mps", self.vz_mps, false)?,
        })
    }
}

/// The inputs of a row, in its frame.
enum RowInputs {
    Geodetic(TruthInputs),
    Local(LocalInputs),
}

impl CsvTable {
    /// A geodetic truth table (columns of [`TruthSourceConfig::Csv`]).
    pub fn from_reader<R: std::io::Read>(reader: R, source_name: &str) -> Result<Self> {
        Self::from_reader_in(reader, source_name, &FrameConfig::default())
    }

    /// A truth table in the frame of `frame`: geodetic columns (`time_s,
    /// latitude_deg, longitude_deg, height_m, v_east_mps, v_north_mps,
    /// v_up_mps, roll_deg, pitch_deg, heading_deg`) for the geodetic frame;
    /// local columns (`time_s, x_m, y_m, yaw_rad`, optionally `z_m,
    /// roll_rad, pitch_rad`, and `vx_mps, vy_mps` (`vz_mps` optional) unless
    /// `derive_velocity`) for the local frames, each row mapped to geodetic
    /// coordinates by [`frames::resolve`] along the rows from the origin.
    pub fn from_reader_in<R: std::io::Read>(
        reader: R,
        source_name: &str,
        frame: &FrameConfig,
    ) -> Result<Self> {
        let mut rdr = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(reader);
        let parse = |reason: String| Error::Parse {
            source_name: source_name.into(),
            reason,
        };
        let local_header = rdr
            .headers()
            .map_err(|e| parse(e.to_string()))?
            .iter()
            .any(|h| h == "x_m");
        if local_header != frame.frame.is_local() {
            return Err(parse(format!(
                "the columns are {} but the truth frame is {} (set [truth] frame, or write the columns of that frame)",
                if local_header {
                    "local (x_m, y_m, ...)"
                } else {
                    "geodetic (latitude_deg, ...)"
                },
                frame.frame.name()
            )));
        }
        let derive = frame.derive_velocity;
        let read: Box<dyn Iterator<Item = std::result::Result<(f64, RowInputs), String>>> =
            if local_header {
                Box::new(rdr.deserialize::<LocalCsvRow>().map(move |rec| {
                    let r = rec.map_err(|e| e.to_string())?;
                    Ok((r.time_s, RowInputs::Local(r.inputs(derive)?)))
                }))
            } else {
                Box::new(rdr.deserialize::<CsvRow>().map(|rec| {
                    rec.map(|r| (r.time_s, RowInputs::Geodetic(r.inputs())))
                        .map_err(|e| e.to_string())
                }))
            };
        // The local rows are mapped along the path from the origin, as the
        // simulator maps inputs: the anchor follows each row.
        let mut rows: Vec<TruthSample> = Vec::new();
        let mut anchor = frames::Anchor::origin(frame);
        let mut prev: Option<frames::InputPoint> = None;
        for (k, item) in read.enumerate() {
            let (t, inputs) = &item.map_err(|e| parse(format!("row {}: {e}", k + 1)))?;
            let row = |e: Error| parse(format!("row {}: {e}", k + 1));
            let given = match inputs {
                RowInputs::Geodetic(x) => Given::Geodetic(x),
                RowInputs::Local(x) => Given::Local(x),
            };
            let r = frames::resolve(frame, &anchor, prev.as_ref(), *t, given, &[]).map_err(row)?;
            // A geodetic table keeps its rows' samples as they were (no rates).
            let s = if local_header {
                r.sample(*t)
            } else {
                r.inputs.to_sample(*t, None)
            };
            s.validate().map_err(row)?;
            if let Some(p) = rows.last() {
                if !(s.t_s > p.t_s) {
                    return Err(parse(format!(
                        "row {}: time_s = {} is not after {}",
                        k + 1,
                        s.t_s,
                        p.t_s
                    )));
                }
            }
            anchor = anchor.follow(s.lat_rad, s.lon_rad, s.h_m);
            if frame.derive_velocity {
                prev = Some(r.point);
            }
            rows.push(s);
        }
        if rows.len() < 2 {
            return Err(parse("needs at least two rows".into()));
        }
        Ok(CsvTable { rows })
    }

    pub fn from_path(path: &str) -> Result<Self> {
        Self::from_path_in(path, &FrameConfig::default())
    }

    /// [`from_reader_in`](Self::from_reader_in) of a file.
    pub fn from_path_in(path: &str, frame: &FrameConfig) -> Result<Self> {
        let f = std::fs::File::open(path).map_err(|e| Error::Parse {
            source_name: path.into(),
            reason: e.to_string(),
        })?;
        Self::from_reader_in(f, path, frame)
    }

    pub fn duration_s(&self) -> f64 {
        self.rows.last().unwrap().t_s - self.rows[0].t_s
    }

    /// Time span of the table: first and last row (s).
    pub fn span_s(&self) -> (f64, f64) {
        (self.rows[0].t_s, self.rows[self.rows.len() - 1].t_s)
    }

    /// Linear interpolation; the attitude rates are the slopes of the row pair.
    /// Outside the table's span the vehicle is held at rest at the nearest end
    /// (position and attitude of that row, zero velocity and rates) — a
    /// kinematically consistent hold; [`TruthSource::try_sample`] rejects
    /// such times instead.
    pub fn sample(&self, t_s: f64) -> TruthSample {
        let (t_first, t_last) = self.span_s();
        if !(t_s >= t_first && t_s <= t_last) {
            let end = if t_s > t_last {
                self.rows[self.rows.len() - 1]
            } else {
                self.rows[0]
            };
            return TruthSample {
                t_s,
                v_eb_n: [0.0; 3],
                euler_rate_rad_s: Some([0.0; 3]),
                ..end
            };
        }
        let n = self.rows.len();
        let i = self.rows.partition_point(|r| r.t_s <= t_s).clamp(1, n - 1);
        let (a, b) = (&self.rows[i - 1], &self.rows[i]);
        let span = b.t_s - a.t_s;
        let w = ((t_s - a.t_s) / span).clamp(0.0, 1.0);
        let lerp = |x: f64, y: f64| x + w * (y - x);
        let dh = wrap_pi(b.euler.heading_rad - a.euler.heading_rad);
        TruthSample {
            t_s,
            lat_rad: lerp(a.lat_rad, b.lat_rad),
            lon_rad: a.lon_rad + w * wrap_pi(b.lon_rad - a.lon_rad),
            h_m: lerp(a.h_m, b.h_m),
            v_eb_n: [0, 1, 2].map(|k| lerp(a.v_eb_n[k], b.v_eb_n[k])),
            euler: Euler {
                roll_rad: lerp(a.euler.roll_rad, b.euler.roll_rad),
                pitch_rad: lerp(a.euler.pitch_rad, b.euler.pitch_rad),
                heading_rad: (a.euler.heading_rad + w * dh).rem_euclid(2.0 * PI),
            },
            euler_rate_rad_s: Some([
                (b.euler.roll_rad - a.euler.roll_rad) / span,
                (b.euler.pitch_rad - a.euler.pitch_rad) / span,
                dh / span,
            ]),
        }
    }
}

/// A ready-to-sample truth source.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum TruthSource {
    Stationary(TruthSample),
    Csv(CsvTable),
    Route(Route),
}

impl TruthSource {
    /// The source of `cfg` in the geodetic frame ([`in_frame`](Self::in_frame)).
    pub fn new(cfg: &TruthSourceConfig) -> Result<Self> {
        Self::in_frame(cfg, &FrameConfig::default())
    }

    /// The source of `cfg`, a CSV table read in the frame of `frame`
    /// ([`CsvTable::from_reader_in`]; the other sources are geodetic
    /// whatever the frame).
    pub fn in_frame(cfg: &TruthSourceConfig, frame: &FrameConfig) -> Result<Self> {
        Ok(match cfg {
            TruthSourceConfig::Stationary {
                latitude_deg,
                longitude_deg,
                height_m,
                roll_deg,
                pitch_deg,
                heading_deg,
            } => {
                let s = TruthInputs {
                    lat_deg: *latitude_deg,
                    lon_deg: *longitude_deg,
                    h_m: *height_m,
                    v_east_mps: 0.0,
                    v_north_mps: 0.0,
                    v_up_mps: 0.0,
                    roll_deg: *roll_deg,
                    pitch_deg: *pitch_deg,
                    heading_deg: *heading_deg,
                }
                .to_sample(0.0, Some([0.0; 3]));
                s.validate()
                    .map_err(|e| Error::config("truth", e.to_string()))?;
                TruthSource::Stationary(s)
            }
            TruthSourceConfig::Csv { path } => {
                TruthSource::Csv(CsvTable::from_path_in(path, frame)?)
            }
            TruthSourceConfig::Route(r) => TruthSource::Route(Route::new(r)?),
            TruthSourceConfig::Named {
                generator,
                duration_h,
                seed,
            } => TruthSource::Route(Route::new(&(generator.route)(*duration_h, *seed)?)?),
        })
    }

    /// The sample at `t_s`; for a CSV table, an error if `t_s` is outside
    /// its span (the runner and the C API use this).
    pub fn try_sample(&self, t_s: f64) -> Result<TruthSample> {
        if let TruthSource::Csv(c) = self {
            let (a, b) = c.span_s();
            // A comm point within 1 ns of an end is on it.
            if !(t_s >= a - 1e-9 && t_s <= b + 1e-9) {
                return Err(Error::input(
                    "truth.path",
                    format!(
                        "no truth at t = {t_s} s: the CSV covers [{a}, {b}] s (shorten run.duration_h or extend the file)"
                    ),
                ));
            }
        }
        Ok(self.sample(t_s))
    }

    /// The time span with truth: the CSV's rows, unbounded otherwise (s).
    pub fn span_s(&self) -> (f64, f64) {
        match self {
            TruthSource::Csv(c) => c.span_s(),
            _ => (f64::NEG_INFINITY, f64::INFINITY),
        }
    }

    pub fn sample(&self, t_s: f64) -> TruthSample {
        match self {
            TruthSource::Stationary(s) => TruthSample { t_s, ..*s },
            TruthSource::Csv(c) => c.sample(t_s),
            TruthSource::Route(r) => r.sample(t_s),
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    fn route_cfg() -> RouteConfig {
        RouteConfig {
            start_deg: [30.0, 114.0],
            waypoints_deg: vec![[30.02, 114.0], [30.02, 114.03], [30.05, 114.02]],
            height_m: 20.0,
            cruise_speed_mps: 15.0,
            accel_mps2: 1.0,
            lateral_accel_mps2: 2.0,
            initial_stop_s: 60.0,
            stops: vec![Stop {
                waypoint: 0,
                duration_s: 120.0,
            }],
            grade_amplitude_m: 5.0,
            grade_wavelength_m: 3000.0,
            swings: vec![Swing {
                axis: SwingAxis::Roll,
                amplitude: 1.0,
                period_s: 5.0,
                phase_deg: 0.0,
            }],
            swings_scale_with_speed: true,
        }
    }

    #[test]
    fn route_velocity_is_derivative_of_position_and_limits_hold() {
        let r = Route::new(&route_cfg()).unwrap();
        let dur = r.duration_s();
        assert!(dur > 600.0);
        let mut max_acc: f64 = 0.0;
        let mut t = 0.0;
        while t < dur + 100.0 {
            let a = r.sample(t - 0.01);
            let b = r.sample(t + 0.01);
            let c = r.sample(t);
            let cl = c.lat_rad.cos();
            let Radii { r_m: rm, r_n: rn } = radii(c.lat_rad);
            let vn = (b.lat_rad - a.lat_rad) / 0.02 * (rm + c.h_m);
            let ve = (b.lon_rad - a.lon_rad) / 0.02 * (rn + c.h_m) * cl;
            assert!(
                (vn - c.v_eb_n[1]).abs() < 1e-3 && (ve - c.v_eb_n[0]).abs() < 1e-3,
                "t={t}"
            );
            let acc = ((b.v_eb_n[0] - a.v_eb_n[0]).powi(2) + (b.v_eb_n[1] - a.v_eb_n[1]).powi(2))
                .sqrt()
                / 0.02;
            max_acc = max_acc.max(acc);
            t += 7.3;
        }
        // Longitudinal 1 m/s² and lateral 2 m/s² combine to at most ~2.3 m/s².
        assert!(max_acc < 2.3, "max acceleration {max_acc}");
        // Ends at the last waypoint, at rest.
        let end = r.sample(dur + 10.0);
        assert!(
            (end.lat_rad.to_degrees() - 30.05).abs() < 1e-6
                && (end.lon_rad.to_degrees() - 114.02).abs() < 1e-6
        );
        assert!(end.v_eb_n.iter().all(|v| v.abs() < 1e-9));
    }

    fn bits(s: &TruthSample) -> Vec<u64> {
        let r = s.euler_rate_rad_s.expect("route samples have rates");
        [
            s.t_s,
            s.lat_rad,
            s.lon_rad,
            s.h_m,
            s.v_eb_n[0],
            s.v_eb_n[1],
            s.v_eb_n[2],
            s.euler.roll_rad,
            s.euler.pitch_rad,
            s.euler.heading_rad,
            r[0],
            r[1],
            r[2],
        ]
        .iter()
        .map(|x| x.to_bits())
        .collect()
    }

    /// Times over the whole route, and around every drive's phase changes.
    fn times(r: &Route, n: usize) -> Vec<f64> {
        let end = r.duration_s() + 50.0;
        let mut t: Vec<f64> = (0..n)
            .map(|i| -20.0 + (end + 20.0) * i as f64 / n as f64)
            .collect();
        for d in &r.drives {
            for edge in [
                d.t0_s,
                d.t0_s + d.ramp_s,
                d.t0_s + d.ramp_s + d.cruise_s,
                d.t0_s + 2.0 * d.ramp_s + d.cruise_s,
            ] {
                for off in [-2e-3, -1e-3, -5e-4, -1e-9, 0.0, 1e-9, 5e-4, 1e-3, 2e-3, 0.7] {
                    t.push(edge + off);
                }
            }
        }
        t
    }

    #[test]
    fn sample_is_bit_identical_to_three_independent_states() {
        let mut cfgs = vec![route_cfg()];
        // No grade (zero grade pitch), gated roll, pitch and heave swings.
        let mut flat = route_cfg();
        flat.grade_amplitude_m = 0.0;
        flat.swings.push(Swing {
            axis: SwingAxis::Pitch,
            amplitude: 0.5,
            period_s: 3.3,
            phase_deg: 10.0,
        });
        flat.swings.push(Swing {
            axis: SwingAxis::Heave,
            amplitude: 0.2,
            period_s: 4.1,
            phase_deg: 0.0,
        });
        cfgs.push(flat.clone());
        flat.swings_scale_with_speed = false;
        cfgs.push(flat);
        for cfg in &cfgs {
            check_sample_bits(cfg);
        }
    }

    /// The route's sample, in time order and after distant times (memo hit
    /// and miss), is the same bits as the reference computation; its
    /// along-track bisection the same as the linear search. The named
    /// routes' test (`super::super::routes`) runs it on them too.
    pub(in crate::truth) fn check_sample_bits(cfg: &RouteConfig) {
        let r = Route::new(cfg).unwrap();
        assert!(r.drives_ordered);
        let ts = times(&r, 20_000);
        for &t in &ts {
            let at = r.along_track(t);
            let linear = r.along_track_from(t, 0);
            assert_eq!(
                (at.0.to_bits(), at.1.to_bits()),
                (linear.0.to_bits(), linear.1.to_bits()),
                "t = {t}"
            );
            // In time order (the memo hits at rest), then each time
            // again right after a distant one (it misses).
            assert_eq!(bits(&r.sample(t)), bits(&r.sample_reference(t)), "t = {t}");
        }
        let fresh = r.clone();
        for (i, &t) in ts.iter().enumerate().rev().step_by(7) {
            let far = ts[(i * 7919) % ts.len()];
            assert_eq!(bits(&fresh.sample(far)), bits(&r.sample_reference(far)));
            assert_eq!(
                bits(&fresh.sample(t)),
                bits(&r.sample_reference(t)),
                "t = {t}"
            );
        }
    }

    #[test]
    fn fast_wraps_are_the_same_bits() {
        use super::super::{rem_euclid_tau, wrap_pi_fast};
        use std::f64::consts::TAU;
        let mut xs = vec![
            0.0, -0.0, PI, -PI, TAU, -TAU, 1e-300, -1e-300, 1e300, -1e300,
        ];
        xs.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
        for k in -4000..4000 {
            let x = k as f64 * 0.0137;
            xs.extend([
                x,
                PI + x * 1e-12,
                -PI + x * 1e-12,
                TAU + x * 1e-12,
                -TAU + x * 1e-12,
            ]);
        }
        for x in xs {
            assert_eq!(
                rem_euclid_tau(x).to_bits(),
                x.rem_euclid(TAU).to_bits(),
                "{x}"
            );
            assert_eq!(wrap_pi_fast(x).to_bits(), wrap_pi(x).to_bits(), "{x}");
        }
    }

    #[test]
    fn csv_rejects_unsorted_time() {
        let csv = "time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg\n\
                   0,30,114,0,0,0,0,0,0,0\n0,30,114,0,0,0,0,0,0,0\n";
        let e = CsvTable::from_reader(csv.as_bytes(), "t.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("row 2") && e.contains("time_s"), "{e}");
    }

    #[test]
    fn a_local_csv_is_the_geodetic_path_it_was_written_from() {
        use crate::truth::frames::{local_state, Anchor, Frame};
        // The route sampled at 1 s, written in local NED coordinates from an
        // origin near its start (the inverse map following the rows), read
        // back: the rows are the route's, to well under a millimetre.
        let route = Route::new(&route_cfg()).unwrap();
        let frame = FrameConfig {
            frame: Frame::LocalNed,
            origin_latitude_deg: 30.001,
            origin_longitude_deg: 113.999,
            origin_height_m: 15.0,
            derive_velocity: false,
        };
        let s0 = route.sample(0.0);
        let mut a = Anchor::start(&frame, s0.lat_rad, s0.lon_rad, s0.h_m);
        let mut csv =
            String::from("time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad,vx_mps,vy_mps,vz_mps\n");
        let n = 600;
        for k in 0..=n {
            let s = route.sample(k as f64);
            a = a.follow(s.lat_rad, s.lon_rad, s.h_m);
            let l = local_state(
                Frame::LocalNed,
                &a,
                s.lat_rad,
                s.lon_rad,
                s.h_m,
                s.v_eb_n,
                &s.euler,
            );
            let v = l.to_array().map(|x| format!("{x:.17e}")).join(",");
            csv.push_str(&format!("{k},{v}\n"));
        }
        let t = CsvTable::from_reader_in(csv.as_bytes(), "ned.csv", &frame).unwrap();
        for k in [0, 1, 300, n] {
            let (got, want) = (&t.rows[k], route.sample(k as f64));
            let d = Anchor {
                ned_m: [0.0; 3],
                lat_rad: want.lat_rad,
                lon_rad: want.lon_rad,
                h_m: want.h_m,
            }
            .increment_to(got.lat_rad, got.lon_rad, got.h_m);
            assert!(d.iter().all(|x| x.abs() < 1e-6), "row {k}: {d:?}");
            for i in 0..3 {
                assert!((got.v_eb_n[i] - want.v_eb_n[i]).abs() < 1e-9, "row {k}");
            }
            let dh = crate::attitude::wrap_pi(got.euler.heading_rad - want.euler.heading_rad);
            assert!(dh.abs() < 1e-12, "row {k}: {dh}");
        }
        // Columns of the other frame are refused, naming both.
        let e = CsvTable::from_reader(csv.as_bytes(), "ned.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("local (x_m") && e.contains("geodetic"), "{e}");
        // A 3-DOF table: x, y, yaw; the velocity derived from the rows.
        let three = "time_s,x_m,y_m,yaw_rad\n0,0,0,0\n1,1,2,0.1\n2,2,4,0.2\n";
        let e = CsvTable::from_reader_in(three.as_bytes(), "3dof.csv", &frame)
            .unwrap_err()
            .to_string();
        assert!(e.contains("vx_mps") && e.contains("derive_velocity"), "{e}");
        let derive = FrameConfig {
            derive_velocity: true,
            ..frame
        };
        let t = CsvTable::from_reader_in(three.as_bytes(), "3dof.csv", &derive).unwrap();
        assert_eq!(t.rows[0].v_eb_n, [0.0; 3]);
        assert!(
            (t.rows[2].v_eb_n[0] - 2.0).abs() < 1e-6 && (t.rows[2].v_eb_n[1] - 1.0).abs() < 1e-6
        );
        assert!((t.rows[2].euler_rate_rad_s.unwrap()[2] - 0.1).abs() < 1e-12);
    }
}
