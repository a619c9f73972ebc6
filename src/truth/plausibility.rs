//! Plausibility of the truth inputs: limits on speed, acceleration and the
//! jump between the inputs and the internal truth. Above a soft bound the
//! input is used and a warning is raised once per episode (the FMU returns
//! fmi2Warning with one log line, the C API keeps a message the caller can
//! read); above a hard bound the input is refused with an error that names
//! the input, the value and the likely cause.
//!
//! The defaults suit land vehicles and ships: a car at 250 km/h is 69 m/s,
//! braking hard is ~10 m/s²; a fast ferry is 25 m/s. Aircraft-like inputs
//! need larger limits (`sim.plausibility.*`, FMU `plausibility.*`).

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

fn d_speed_warn() -> f64 {
    100.0
}
fn d_speed_max() -> f64 {
    400.0
}
fn d_accel_warn() -> f64 {
    20.0
}
fn d_accel_max() -> f64 {
    100.0
}
fn d_jump_warn() -> f64 {
    100.0
}
fn d_jump_max() -> f64 {
    10_000.0
}

/// Limits on the truth inputs (SI). A `*_warn` at or above its `*_max` means
/// no warning before the error.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlausibilityConfig {
    /// Ground speed above which a warning is raised (m/s). Default 100.
    #[serde(default = "d_speed_warn")]
    pub speed_warn_mps: f64,
    /// Ground speed above which the input is refused (m/s). Default 400.
    #[serde(default = "d_speed_max")]
    pub speed_max_mps: f64,
    /// Acceleration implied by the inputs over one step, warning (m/s²). Default 20.
    #[serde(default = "d_accel_warn")]
    pub accel_warn_mps2: f64,
    /// Acceleration implied by the inputs over one step, refused (m/s²). Default 100.
    #[serde(default = "d_accel_max")]
    pub accel_max_mps2: f64,
    /// Distance from the internal truth to the inputs, warning (m). Default 100.
    #[serde(default = "d_jump_warn")]
    pub jump_warn_m: f64,
    /// Distance from the internal truth to the inputs, refused (m). Default 10 km.
    #[serde(default = "d_jump_max")]
    pub jump_max_m: f64,
}

impl Default for PlausibilityConfig {
    fn default() -> Self {
        PlausibilityConfig {
            speed_warn_mps: d_speed_warn(),
            speed_max_mps: d_speed_max(),
            accel_warn_mps2: d_accel_warn(),
            accel_max_mps2: d_accel_max(),
            jump_warn_m: d_jump_warn(),
            jump_max_m: d_jump_max(),
        }
    }
}

impl PlausibilityConfig {
    pub fn validate(&self) -> Result<()> {
        for (w, m, fw, fm) in [
            (
                self.speed_warn_mps,
                self.speed_max_mps,
                "plausibility.speed_warn_mps",
                "plausibility.speed_max_mps",
            ),
            (
                self.accel_warn_mps2,
                self.accel_max_mps2,
                "plausibility.accel_warn_mps2",
                "plausibility.accel_max_mps2",
            ),
            (
                self.jump_warn_m,
                self.jump_max_m,
                "plausibility.jump_warn_m",
                "plausibility.jump_max_m",
            ),
        ] {
            if !(w.is_finite() && w > 0.0) {
                return Err(Error::config(fw, format!("must be positive, got {w}")));
            }
            if !(m.is_finite() && m > 0.0) {
                return Err(Error::config(fm, format!("must be positive, got {m}")));
            }
        }
        Ok(())
    }
}

/// What was measured on one set of inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    pub speed_mps: f64,
    /// None when the step has no length (no acceleration can be implied).
    pub accel_mps2: Option<f64>,
    pub jump_m: f64,
}

/// Soft-bound episodes in progress (one warning each when it starts).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Episodes {
    speed: bool,
    accel: bool,
    jump: bool,
}

/// Checks `m` against `cfg`: Err above a hard bound, else the warnings of
/// soft-bound episodes that start now (`episodes` updated).
pub fn check(
    cfg: &PlausibilityConfig,
    m: &Measured,
    episodes: &mut Episodes,
) -> Result<Vec<String>> {
    let init_hint = "likely cause: truth inputs not connected at initialization, or in other units";
    if m.speed_mps > cfg.speed_max_mps {
        return Err(Error::input(
            "truth.v_east/v_north/v_up",
            format!(
                "ground speed {:.6e} m/s is above plausibility.speed_max = {} m/s; {init_hint}?",
                m.speed_mps, cfg.speed_max_mps
            ),
        ));
    }
    if let Some(a) = m.accel_mps2 {
        if a > cfg.accel_max_mps2 {
            return Err(Error::input(
                "truth.v_east/v_north/v_up",
                format!(
                    "the velocity inputs imply {a:.6e} m/s² ({:.1} g) over the step, above plausibility.accel_max = {} m/s²; {init_hint}?",
                    a / 9.80665,
                    cfg.accel_max_mps2
                ),
            ));
        }
    }
    if m.jump_m > cfg.jump_max_m {
        return Err(Error::input(
            "truth.latitude/longitude/height",
            format!(
                "the inputs are {:.0} m from the internal truth (limit plausibility.jump_max = {} m); {}? \
                 (the internal truth starts at the inputs given before fmi2ExitInitializationMode)",
                m.jump_m, cfg.jump_max_m, init_hint
            ),
        ));
    }
    let mut warn = Vec::new();
    let mut episode = |on: bool, active: &mut bool, msg: String| {
        if on && !*active {
            warn.push(msg);
        }
        *active = on;
    };
    episode(
        m.jump_m > cfg.jump_warn_m,
        &mut episodes.jump,
        format!(
            "truth inputs are {:.1} m from the internal truth (above plausibility.jump_warn = {} m); the IMU senses the internal truth",
            m.jump_m, cfg.jump_warn_m
        ),
    );
    episode(
        m.speed_mps > cfg.speed_warn_mps,
        &mut episodes.speed,
        format!(
            "ground speed {:.1} m/s is above plausibility.speed_warn = {} m/s",
            m.speed_mps, cfg.speed_warn_mps
        ),
    );
    episode(
        m.accel_mps2.is_some_and(|a| a > cfg.accel_warn_mps2),
        &mut episodes.accel,
        format!(
            "the velocity inputs imply {:.1} m/s² over the step (above plausibility.accel_warn = {} m/s²)",
            m.accel_mps2.unwrap_or(0.0),
            cfg.accel_warn_mps2
        ),
    );
    Ok(warn)
}
