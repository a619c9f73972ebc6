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

use crate::error::{Error, Num, Result};
use crate::params::{params, Range};
use serde::{Deserialize, Serialize};

/// A limit: positive (the FMU declares 1e-3 as its minimum).
const LIMIT: Range = Range::above(0.0).fmi_min(1e-3);

params! {
    /// Limits on the truth inputs (SI). A `*_warn` at or above its `*_max` means
    /// no warning before the error.
    pub struct PlausibilityConfig => PlausibilitySi {
        /// Ground speed above which a warning is raised (m/s). Default 100.
        speed_warn_mps: f64 = 100.0 => speed_warn_mps, value {
            range: LIMIT,
            fmu: (Plausibility, "plausibility.speed_warn", 141, "m/s", "Ground speed of the truth inputs above which fmi2Warning is returned (once per episode)"),
        };
        /// Ground speed above which the input is refused (m/s). Default 400.
        speed_max_mps: f64 = 400.0 => speed_max_mps, value {
            range: LIMIT,
            fmu: (Plausibility, "plausibility.speed_max", 142, "m/s", "Ground speed of the truth inputs above which fmi2DoStep fails"),
        };
        /// Acceleration implied by the inputs over one step, warning (m/s²). Default 20.
        accel_warn_mps2: f64 = 20.0 => accel_warn_mps2, value {
            range: LIMIT,
            fmu: (Plausibility, "plausibility.accel_warn", 143, "m/s2", "Acceleration implied by the velocity inputs over a step, warning bound"),
        };
        /// Acceleration implied by the inputs over one step, refused (m/s²). Default 100.
        accel_max_mps2: f64 = 100.0 => accel_max_mps2, value {
            range: LIMIT,
            fmu: (Plausibility, "plausibility.accel_max", 144, "m/s2", "Acceleration implied by the velocity inputs over a step, error bound"),
        };
        /// Distance from the internal truth to the inputs, warning (m). Default 100.
        jump_warn_m: f64 = 100.0 => jump_warn_m, value {
            range: LIMIT,
            fmu: (Plausibility, "plausibility.jump_warn", 145, "m", "Distance of the truth inputs from the internal truth, warning bound"),
        };
        /// Distance from the internal truth to the inputs, refused (m). Default 10 km.
        jump_max_m: f64 = 10_000.0 => jump_max_m, value {
            range: LIMIT,
            fmu: (Plausibility, "plausibility.jump_max", 146, "m", "Distance of the truth inputs from the internal truth, error bound (inputs not connected at initialization?)"),
        };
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
                "the inputs are {} m from the internal truth (limit plausibility.jump_max = {} m); {}? \
                 (the internal truth starts at the inputs given before fmi2ExitInitializationMode)",
                Num(m.jump_m.round()), cfg.jump_max_m, init_hint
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
