//! Trajectory truth: the samples a caller hands in, and the internal truth
//! trajectory the IMU actually senses.
//!
//! The caller (an FMI master, the CLI's truth source, a C tool) provides
//! [`TruthSample`]s at communication points. Between two points the core
//! builds a C¹ trajectory from **its own current state** toward the new sample
//! (cubic Hermite in latitude, longitude and height with the velocities as
//! slopes; cubic Hermite in roll, pitch and unwrapped heading with the input
//! attitude rates as slopes when given, the secant otherwise). The internal
//! truth is never reset: the velocity at each IMU tick is the Hermite
//! derivative, and the position is integrated from it with exactly the
//! trapezoidal rule of the mechanization, so the ideal IMU increments derived
//! from it are exactly consistent with the strapdown equations. The distance
//! between the internal truth and the inputs is reported as the tracking error.

pub mod frames;
pub mod inputs;
pub mod plausibility;
pub mod routes;
pub mod source;

use crate::attitude::{q_b_n_from_euler, Euler};
use crate::earth::{radii, Radii};
use crate::error::{finite, Error, Num, Result};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

pub use frames::{Frame, FrameConfig, LocalInputs};
pub use inputs::{InputDerivatives, TruthInputs};

/// Largest |latitude| the local-level (ENU) mechanization accepts (rad):
/// the transport rate has a tan L term, and above 89.5° it is ill-conditioned.
pub const MAX_ABS_LAT_RAD: f64 = MAX_ABS_LAT_DEG * crate::units::DEG;
/// [`MAX_ABS_LAT_RAD`] in degrees (the FMU declares it as min/max).
pub const MAX_ABS_LAT_DEG: f64 = 89.5;
/// Largest |height| of a truth sample (m).
pub const MAX_ABS_HEIGHT_M: f64 = 1.0e5;
/// Largest |pitch| (deg): the Euler angles are singular at 90°.
pub const MAX_ABS_PITCH_DEG: f64 = 89.0;
/// Largest |roll| (deg).
pub const MAX_ABS_ROLL_DEG: f64 = 180.0;
/// Largest |longitude| (deg): inputs may be unwrapped a few turns; beyond
/// that the value is not a longitude.
pub const MAX_ABS_LON_DEG: f64 = 3600.0;
/// Largest |heading| (deg): unwrapped headings of a vessel circling for days
/// stay far below this; 1e300 does not.
pub const MAX_ABS_HEADING_DEG: f64 = 3.6e6;

/// One truth sample handed in at a communication point (SI units, radians).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TruthSample {
    pub t_s: f64,
    pub lat_rad: f64,
    pub lon_rad: f64,
    pub h_m: f64,
    /// Ground velocity in ENU (m/s).
    pub v_eb_n: [f64; 3],
    pub euler: Euler,
    /// Optional time derivatives of (roll, pitch, heading) in rad/s.
    pub euler_rate_rad_s: Option<[f64; 3]>,
}

impl TruthSample {
    /// A stationary sample at a position with a given attitude.
    pub fn stationary(t_s: f64, lat_rad: f64, lon_rad: f64, h_m: f64, euler: Euler) -> Self {
        TruthSample {
            t_s,
            lat_rad,
            lon_rad,
            h_m,
            v_eb_n: [0.0; 3],
            euler,
            euler_rate_rad_s: Some([0.0; 3]),
        }
    }

    /// Checks every field; the error names the field and the value.
    #[inline]
    pub fn validate(&self) -> Result<()> {
        // The checks of `validate_each` at once (a bound `|x| <= max` also
        // fails on a NaN or an infinity); it runs only to name the failing field.
        use crate::units::DEG;
        let e = &self.euler;
        let [ve, vn, vu] = self.v_eb_n;
        let rates_finite = match self.euler_rate_rad_s {
            Some([a, b, c]) => a.is_finite() & b.is_finite() & c.is_finite(),
            None => true,
        };
        if rates_finite
            & self.t_s.is_finite()
            & ve.is_finite()
            & vn.is_finite()
            & vu.is_finite()
            & (self.lat_rad.abs() <= MAX_ABS_LAT_RAD)
            & (self.h_m.abs() <= MAX_ABS_HEIGHT_M)
            & (e.pitch_rad.abs() <= MAX_ABS_PITCH_DEG * DEG)
            & (self.lon_rad.abs() <= MAX_ABS_LON_DEG * DEG)
            & (e.roll_rad.abs() <= MAX_ABS_ROLL_DEG * DEG)
            & (e.heading_rad.abs() <= MAX_ABS_HEADING_DEG * DEG)
        {
            Ok(())
        } else {
            self.validate_each()
        }
    }

    #[cold]
    #[inline(never)]
    fn validate_each(&self) -> Result<()> {
        finite("truth.time", self.t_s)?;
        finite("truth.latitude", self.lat_rad)?;
        finite("truth.longitude", self.lon_rad)?;
        finite("truth.height", self.h_m)?;
        for (name, v) in ["truth.v_east", "truth.v_north", "truth.v_up"]
            .iter()
            .zip(self.v_eb_n)
        {
            finite(name, v)?;
        }
        finite("truth.roll", self.euler.roll_rad)?;
        finite("truth.pitch", self.euler.pitch_rad)?;
        finite("truth.heading", self.euler.heading_rad)?;
        if let Some(r) = self.euler_rate_rad_s {
            for (name, v) in ["der(truth.roll)", "der(truth.pitch)", "der(truth.heading)"]
                .iter()
                .zip(r)
            {
                finite(name, v)?;
            }
        }
        check_latitude("truth.latitude", self.lat_rad)?;
        if self.h_m.abs() > MAX_ABS_HEIGHT_M {
            return Err(Error::input(
                "truth.height",
                format!(
                    "{} m is outside [-{MAX_ABS_HEIGHT_M}, {MAX_ABS_HEIGHT_M}] m",
                    Num(self.h_m)
                ),
            ));
        }
        if self.euler.pitch_rad.abs() > MAX_ABS_PITCH_DEG * crate::units::DEG {
            return Err(Error::input(
                "truth.pitch",
                format!(
                    "{} deg is outside [-{MAX_ABS_PITCH_DEG}, {MAX_ABS_PITCH_DEG}] deg (Euler singularity at 90)",
                    Num(self.euler.pitch_rad.to_degrees())
                ),
            ));
        }
        for (field, v, max) in [
            ("truth.longitude", self.lon_rad, MAX_ABS_LON_DEG),
            ("truth.roll", self.euler.roll_rad, MAX_ABS_ROLL_DEG),
            ("truth.heading", self.euler.heading_rad, MAX_ABS_HEADING_DEG),
        ] {
            if v.abs() > max * crate::units::DEG {
                return Err(Error::input(
                    field,
                    format!("{} deg is outside [-{max}, {max}] deg", Num(v.to_degrees())),
                ));
            }
        }
        Ok(())
    }
}

/// Latitude range check shared by truth samples and position fixes.
pub fn check_latitude(field: &str, lat_rad: f64) -> Result<()> {
    if lat_rad.abs() > std::f64::consts::FRAC_PI_2 {
        return Err(Error::input(
            field,
            format!("{} deg is outside [-90, 90] deg", Num(lat_rad.to_degrees())),
        ));
    }
    if lat_rad.abs() > MAX_ABS_LAT_RAD {
        return Err(Error::input(
            field,
            format!("{} deg: polar latitudes beyond ±89.5 deg are not supported by the ENU mechanization", lat_rad.to_degrees()),
        ));
    }
    Ok(())
}

/// `x.rem_euclid(2π)`, the same bits, without the `fmod` call when
/// |x| < 2π: there `fmod(x, 2π)` is `x` exactly.
#[inline]
pub(crate) fn rem_euclid_tau(x: f64) -> f64 {
    use std::f64::consts::TAU;
    if x.abs() < TAU {
        if x < 0.0 {
            x + TAU
        } else {
            x
        }
    } else {
        x.rem_euclid(TAU)
    }
}

/// [`wrap_pi`](crate::attitude::wrap_pi), the same bits, through [`rem_euclid_tau`].
#[inline]
pub(crate) fn wrap_pi_fast(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let mut x = rem_euclid_tau(a + PI) - PI;
    if x <= -PI {
        x += TAU;
    }
    x
}

/// The internal truth at one IMU tick.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TruthState {
    pub lat_rad: f64,
    pub lon_rad: f64,
    pub h_m: f64,
    pub v_eb_n: Vector3<f64>,
    /// Euler angles with the heading unwrapped (continuous, may leave [0, 2π)).
    pub euler: Euler,
    /// d/dt of (roll, pitch, unwrapped heading), rad/s.
    pub euler_rate_rad_s: [f64; 3],
    pub q_b_n: UnitQuaternion<f64>,
}

impl TruthState {
    pub fn from_sample(s: &TruthSample) -> Self {
        TruthState {
            lat_rad: s.lat_rad,
            lon_rad: s.lon_rad,
            h_m: s.h_m,
            v_eb_n: Vector3::from(s.v_eb_n),
            euler: s.euler,
            euler_rate_rad_s: s.euler_rate_rad_s.unwrap_or([0.0; 3]),
            q_b_n: q_b_n_from_euler(&s.euler),
        }
    }
}

/// A cubic Hermite on [0, T]: value p0→p1, slope m0→m1 (per second).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Hermite {
    c: [f64; 4],
}

impl Hermite {
    fn new(p0: f64, m0: f64, p1: f64, m1: f64, t_span_s: f64) -> Self {
        let t = t_span_s;
        let d = p1 - p0;
        let c2 = (3.0 * d - (2.0 * m0 + m1) * t) / (t * t);
        let c3 = (-2.0 * d + (m0 + m1) * t) / (t * t * t);
        Hermite {
            c: [p0, m0, c2, c3],
        }
    }
    #[inline]
    fn value_slope(&self, tau_s: f64) -> (f64, f64) {
        let [c0, c1, c2, c3] = self.c;
        let v = c0 + tau_s * (c1 + tau_s * (c2 + tau_s * c3));
        let s = c1 + tau_s * (2.0 * c2 + tau_s * 3.0 * c3);
        (v, s)
    }
}

/// One communication step of internal truth, from the internal state at
/// `t_start_s` to the input sample at `t_end_s`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub t_start_s: f64,
    pub t_end_s: f64,
    lat: Hermite,
    lon: Hermite,
    h: Hermite,
    roll: Hermite,
    pitch: Hermite,
    heading: Hermite,
    /// The target sample (kept for the tracking error).
    pub target: TruthSample,
    /// sin, cos of the start latitude and the radii there: the velocity is
    /// mapped from the Hermite slopes with sin/cos expanded to first order in
    /// the latitude change (≤ 1e-5 rad over a step; the omitted Δ²/2 ≈ 1e-11
    /// is below anything sensed) and the radii held (relative change
    /// e²·sinL·cosL·Δ ≈ 1e-8). The mapping only has to be smooth: the
    /// position is integrated from the velocity it gives.
    lat0: [f64; 5],
}

/// d(lat)/dt, d(lon)/dt (rad/s) of a ground velocity at a point (also the
/// input extrapolation, [`TruthInputs::extrapolate`], uses it).
#[inline]
pub fn geodetic_rates(lat_rad: f64, h_m: f64, v: &[f64; 3]) -> (f64, f64) {
    let Radii { r_m: rm, r_n: rn } = radii(lat_rad);
    (v[1] / (rm + h_m), v[0] / ((rn + h_m) * lat_rad.cos()))
}

impl Segment {
    /// Builds the segment from the internal `state` at `t_start_s` to `target`.
    pub fn new(t_start_s: f64, state: &TruthState, target: &TruthSample) -> Result<Self> {
        Self::with_target_rates(t_start_s, state, target, target_rates(target))
    }

    /// [`new`](Self::new) with the target's [`geodetic_rates`] already at
    /// hand (`rates1`, as [`target_rates`] gives them).
    #[inline]
    pub(crate) fn with_target_rates(
        t_start_s: f64,
        state: &TruthState,
        target: &TruthSample,
        rates1: (f64, f64),
    ) -> Result<Self> {
        if !(target.t_s - t_start_s > 0.0) {
            return Err(Error::Sequence {
                reason: format!(
                    "truth sample at t = {} s is not after the internal time {} s",
                    target.t_s, t_start_s
                ),
            });
        }
        Ok(Self::build(t_start_s, state, target, rates1))
    }

    /// The segment of [`with_target_rates`](Self::with_target_rates) once
    /// its check passed (`target.t_s - t_start_s > 0`): a plain value, built
    /// where the caller stores it.
    #[inline(always)]
    pub(crate) fn build(
        t_start_s: f64,
        state: &TruthState,
        target: &TruthSample,
        rates1: (f64, f64),
    ) -> Self {
        let t_span = target.t_s - t_start_s;
        let v0 = [state.v_eb_n.x, state.v_eb_n.y, state.v_eb_n.z];
        // geodetic_rates(state.lat_rad, state.h_m, &v0), sharing sin, cos
        // and the radii with `lat0`.
        let (s0, c0) = state.lat_rad.sin_cos();
        let Radii { r_m: rm0, r_n: rn0 } = Radii::from_sin_lat(s0);
        let (dlat0, dlon0) = (v0[1] / (rm0 + state.h_m), v0[0] / ((rn0 + state.h_m) * c0));
        let (dlat1, dlon1) = rates1;
        // Longitude continuous across ±180°.
        let lon1 = state.lon_rad + wrap_pi_fast(target.lon_rad - state.lon_rad);
        let heading1 = state.euler.heading_rad
            + wrap_pi_fast(target.euler.heading_rad - state.euler.heading_rad);
        let ends = [
            (state.euler.roll_rad, target.euler.roll_rad),
            (state.euler.pitch_rad, target.euler.pitch_rad),
            (state.euler.heading_rad, heading1),
        ];
        let rate1 = match target.euler_rate_rad_s {
            Some(r) => r,
            None => [0, 1, 2].map(|i| (ends[i].1 - ends[i].0) / t_span),
        };
        let r0 = state.euler_rate_rad_s;
        Segment {
            t_start_s,
            t_end_s: target.t_s,
            lat: Hermite::new(state.lat_rad, dlat0, target.lat_rad, dlat1, t_span),
            lon: Hermite::new(state.lon_rad, dlon0, lon1, dlon1, t_span),
            h: Hermite::new(state.h_m, v0[2], target.h_m, target.v_eb_n[2], t_span),
            roll: Hermite::new(ends[0].0, r0[0], ends[0].1, rate1[0], t_span),
            pitch: Hermite::new(ends[1].0, r0[1], ends[1].1, rate1[1], t_span),
            heading: Hermite::new(ends[2].0, r0[2], ends[2].1, rate1[2], t_span),
            target: *target,
            lat0: [state.lat_rad, s0, c0, rm0, rn0],
        }
    }

    /// Velocity and attitude of the segment at time `t_s` (the position is
    /// integrated by the caller). Returns (v_eb_n, euler, euler_rate).
    #[inline]
    pub fn eval(&self, t_s: f64) -> (Vector3<f64>, Euler, [f64; 3]) {
        let tau = t_s - self.t_start_s;
        let (lat, dlat) = self.lat.value_slope(tau);
        let (_, dlon) = self.lon.value_slope(tau);
        let (h, dh) = self.h.value_slope(tau);
        let [lat0, s0, c0, rm, rn] = self.lat0;
        let c = c0 - s0 * (lat - lat0);
        let v = Vector3::new(dlon * (rn + h) * c, dlat * (rm + h), dh);
        let (roll, droll) = self.roll.value_slope(tau);
        let (pitch, dpitch) = self.pitch.value_slope(tau);
        let (heading, dheading) = self.heading.value_slope(tau);
        (
            v,
            Euler {
                roll_rad: roll,
                pitch_rad: pitch,
                heading_rad: heading,
            },
            [droll, dpitch, dheading],
        )
    }
}

/// [`geodetic_rates`] of a sample at its own position and velocity.
#[inline]
pub(crate) fn target_rates(target: &TruthSample) -> (f64, f64) {
    geodetic_rates(target.lat_rad, target.h_m, &target.v_eb_n)
}

/// Distance (m) between the internal truth position and the input sample,
/// the input being moved along its velocity to the internal truth's time.
pub fn tracking_error_m(state: &TruthState, state_t_s: f64, target: &TruthSample) -> f64 {
    tracking_error_with_rates(state, state_t_s, target, target_rates(target))
}

/// [`tracking_error_m`] with [`target_rates`] already at hand.
#[inline]
pub(crate) fn tracking_error_with_rates(
    state: &TruthState,
    state_t_s: f64,
    target: &TruthSample,
    (dlat, dlon): (f64, f64),
) -> f64 {
    let dt = state_t_s - target.t_s;
    let lat_in = target.lat_rad + dlat * dt;
    let lon_in = target.lon_rad + dlon * dt;
    let h_in = target.h_m + target.v_eb_n[2] * dt;
    let c = state.lat_rad.cos();
    let Radii { r_m: rm, r_n: rn } = radii(state.lat_rad);
    let d_n = (state.lat_rad - lat_in) * (rm + state.h_m);
    let d_e = wrap_pi_fast(state.lon_rad - lon_in) * (rn + state.h_m) * c;
    let d_u = state.h_m - h_in;
    (d_n * d_n + d_e * d_e + d_u * d_u).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_hits_ends_and_slopes() {
        let h = Hermite::new(1.0, 0.5, 3.0, -0.25, 2.0);
        let (v0, s0) = h.value_slope(0.0);
        let (v1, s1) = h.value_slope(2.0);
        assert!((v0 - 1.0).abs() < 1e-15 && (s0 - 0.5).abs() < 1e-15);
        assert!((v1 - 3.0).abs() < 1e-14 && (s1 + 0.25).abs() < 1e-14);
    }

    #[test]
    fn validate_fast_path_agrees_with_the_field_by_field_checks() {
        let e = Euler {
            roll_rad: 0.1,
            pitch_rad: -0.2,
            heading_rad: 3.0,
        };
        let base = TruthSample::stationary(10.0, 0.5, 2.0, 30.0, e);
        let deg = crate::units::DEG;
        let specials = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            1e300,
            -1e300,
        ];
        let edges = |max: f64| {
            let mut v = specials.to_vec();
            for m in [max, -max] {
                v.extend([
                    m,
                    f64::from_bits(m.to_bits() + 1),
                    f64::from_bits(m.to_bits() - 1),
                ]);
            }
            v
        };
        let mut cases = Vec::new();
        for field in 0..13 {
            let values = match field {
                1 => edges(MAX_ABS_LAT_RAD)
                    .into_iter()
                    .chain(edges(std::f64::consts::FRAC_PI_2))
                    .collect(),
                2 => edges(MAX_ABS_LON_DEG * deg),
                3 => edges(MAX_ABS_HEIGHT_M),
                7 => edges(MAX_ABS_ROLL_DEG * deg),
                8 => edges(MAX_ABS_PITCH_DEG * deg),
                9 => edges(MAX_ABS_HEADING_DEG * deg),
                _ => specials.to_vec(),
            };
            for v in values {
                let mut s = base;
                match field {
                    0 => s.t_s = v,
                    1 => s.lat_rad = v,
                    2 => s.lon_rad = v,
                    3 => s.h_m = v,
                    4..=6 => s.v_eb_n[field - 4] = v,
                    7 => s.euler.roll_rad = v,
                    8 => s.euler.pitch_rad = v,
                    9 => s.euler.heading_rad = v,
                    _ => {
                        let mut r = [0.0; 3];
                        r[field - 10] = v;
                        s.euler_rate_rad_s = Some(r);
                    }
                }
                cases.push(s);
                cases.push(TruthSample {
                    euler_rate_rad_s: None,
                    ..s
                });
            }
        }
        for s in cases {
            let fast = s.validate().map_err(|e| e.to_string());
            let each = s.validate_each().map_err(|e| e.to_string());
            assert_eq!(fast, each, "{s:?}");
        }
    }

    #[test]
    fn rejects_bad_samples() {
        let e = Euler {
            roll_rad: 0.0,
            pitch_rad: 0.0,
            heading_rad: 0.0,
        };
        let mut s = TruthSample::stationary(0.0, 0.5, 2.0, 0.0, e);
        assert!(s.validate().is_ok());
        s.lat_rad = 1.7;
        let msg = s.validate().unwrap_err().to_string();
        assert!(
            msg.contains("truth.latitude") && msg.contains("97.4"),
            "{msg}"
        );
        s.lat_rad = 0.5;
        s.v_eb_n[1] = f64::NAN;
        let msg = s.validate().unwrap_err().to_string();
        assert!(
            msg.contains("truth.v_north") && msg.contains("NaN"),
            "{msg}"
        );
        s.v_eb_n[1] = 0.0;
        s.h_m = f64::INFINITY;
        assert!(s
            .validate()
            .unwrap_err()
            .to_string()
            .contains("truth.height"));
    }
}
