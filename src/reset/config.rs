//! The reset configuration (`[sim.reset]`) and its checks.

use super::ResetMethod;
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// Reset configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResetConfig {
    /// `none` (default), `conventional`, `tpr`, `tpr_lag`, `tpr_ls` or `kalman` ([`ResetMethod`]).
    #[serde(default)]
    pub method: ResetMethod,
    /// Times of scheduled fixes (h since the start). Empty = none.
    #[serde(default)]
    pub fix_times_h: Vec<f64>,
    /// Horizontal noise of the scheduled fixes, 1σ per axis (m).
    #[serde(default)]
    pub fix_noise_m: f64,
    /// `tpr_ls`: fixes per estimation window (≥ 2). Default 2.
    #[serde(default = "d_ls_fixes")]
    pub ls_fixes: usize,
    /// `kalman`: filter settings.
    #[serde(default)]
    pub kalman: KalmanConfig,
}

fn d_ls_fixes() -> usize {
    2
}
fn d_az_sigma() -> f64 {
    1.0
}
fn d_level_sigma() -> f64 {
    0.05
}
fn d_meas_floor() -> f64 {
    1.0
}

/// Kalman reset settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KalmanConfig {
    /// 1σ azimuth uncertainty at the start of the run (arcmin). Default 1.
    #[serde(default = "d_az_sigma")]
    pub initial_azimuth_sigma_arcmin: f64,
    /// 1σ level uncertainty at the start of the run (arcmin). Default 0.05.
    #[serde(default = "d_level_sigma")]
    pub initial_level_sigma_arcmin: f64,
    /// Floor of the fix measurement σ, for the psi model's own error (m). Default 1.
    #[serde(default = "d_meas_floor")]
    pub measurement_floor_m: f64,
}

impl Default for KalmanConfig {
    fn default() -> Self {
        KalmanConfig {
            initial_azimuth_sigma_arcmin: d_az_sigma(),
            initial_level_sigma_arcmin: d_level_sigma(),
            measurement_floor_m: d_meas_floor(),
        }
    }
}

impl Default for ResetConfig {
    fn default() -> Self {
        ResetConfig {
            method: ResetMethod::None,
            fix_times_h: Vec::new(),
            fix_noise_m: 0.0,
            ls_fixes: d_ls_fixes(),
            kalman: KalmanConfig::default(),
        }
    }
}

impl ResetConfig {
    /// Checks every field; the fix times also against the method's rules
    /// ([`MethodSpec::check_fix_times`](super::MethodSpec::check_fix_times)).
    pub fn validate(&self) -> Result<()> {
        if self.ls_fixes < 2 {
            return Err(Error::config(
                "reset.ls_fixes",
                format!("must be >= 2, got {}", self.ls_fixes),
            ));
        }
        let k = &self.kalman;
        for (f, v) in [
            (
                "reset.kalman.initial_azimuth_sigma_arcmin",
                k.initial_azimuth_sigma_arcmin,
            ),
            (
                "reset.kalman.initial_level_sigma_arcmin",
                k.initial_level_sigma_arcmin,
            ),
            ("reset.kalman.measurement_floor_m", k.measurement_floor_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::config(f, format!("must be positive, got {v}")));
            }
        }
        for (i, t) in self.fix_times_h.iter().enumerate() {
            if !(t.is_finite() && *t > 0.0) {
                return Err(Error::config(
                    format!("reset.fix_times_h[{i}]"),
                    format!("must be > 0 h, got {t}"),
                ));
            }
            if i > 0 && !(*t > self.fix_times_h[i - 1]) {
                return Err(Error::config(
                    format!("reset.fix_times_h[{i}]"),
                    format!(
                        "{t} h is not after the previous fix at {} h (a second fix before a first)",
                        self.fix_times_h[i - 1]
                    ),
                ));
            }
        }
        if !(self.fix_noise_m.is_finite() && self.fix_noise_m >= 0.0) {
            return Err(Error::config(
                "reset.fix_noise_m",
                format!("must be >= 0, got {}", self.fix_noise_m),
            ));
        }
        self.method.spec().check_fix_times(self)
    }
}
