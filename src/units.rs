//! Datasheet units, converted to SI/radians exactly once, at the boundary.
//!
//! Inside the core every angle is in radians, every rate in rad/s, every
//! specific force in m/s². A config value `x_deg_per_h` becomes `x * DEG_PER_H`
//! rad/s in the SI view of the parameter table ([`crate::SimConfig::si`]), the
//! factor declared with the parameter ([`crate::params`]); outputs go back to
//! datasheet units in the output table ([`crate::outputs`]).

use std::f64::consts::PI;

/// One degree in radians.
pub const DEG: f64 = PI / 180.0;
/// One arc-minute in radians.
pub const ARCMIN: f64 = DEG / 60.0;
/// One arc-second in radians.
pub const ARCSEC: f64 = DEG / 3600.0;
/// One hour in seconds.
pub const HOUR_S: f64 = 3600.0;
/// deg/h → rad/s.
pub const DEG_PER_H: f64 = DEG / HOUR_S;
/// deg/√h (angle random walk, a root PSD) → rad/√s.
pub const DEG_PER_SQRT_H: f64 = DEG / 60.0;
/// Standard gravity used to define g and µg (m/s²).
pub const G0_MPS2: f64 = 9.80665;
/// One micro-g in m/s².
pub const UG: f64 = 1e-6 * G0_MPS2;
/// µg/√Hz (velocity random walk, a root PSD) → (m/s²)/√Hz = m/s/√s.
pub const UG_PER_SQRT_HZ: f64 = UG;
/// deg/h/g (g-dependent gyro bias) → (rad/s)/(m/s²).
pub const DEG_PER_H_PER_G: f64 = DEG_PER_H / G0_MPS2;
/// Parts per million.
pub const PPM: f64 = 1e-6;
/// One knot in m/s.
pub const KNOT_MPS: f64 = 1852.0 / 3600.0;
