//! The reset configuration (`[sim.reset]`) and its rules on the fix times.

use super::ResetMethod;
use crate::error::{Error, Result};
use crate::params::{params, Range};
use crate::units::{ARCMIN, HOUR_S};

params! {
    /// Reset configuration.
    pub struct ResetConfig => ResetSi {
        /// `none` (default), `conventional`, `tpr`, `tpr_lag`, `tpr_ls` or `kalman` ([`ResetMethod`]).
        method: ResetMethod = ResetMethod::None => method, value {
            fmu: (Reset, "reset.method", 136, -, "Position reset method"),
        };
        /// Times of scheduled fixes (h since the start). Empty = none.
        fix_times_h: Vec<f64> = Vec::new() => fix_times_s * HOUR_S, list {
            range: Range::above(0.0),
        };
        /// Horizontal noise of the scheduled fixes, 1σ per axis (m).
        fix_noise_m: f64 = 0.0 => fix_noise_m, value {
            range: Range::at_least(0.0),
            fmu: (Fixes, "fix.noise", 139, "m", "Horizontal noise of the scheduled fixes, 1 sigma per axis"),
        };
        /// `tpr_ls`: fixes per estimation window (≥ 2). Default 2.
        ls_fixes: usize = 2 => ls_fixes, value {
            range: Range::at_least(2.0),
        };
        /// `kalman`: filter settings.
        kalman: KalmanConfig = KalmanConfig::default() => kalman, nested {};
    }
}

params! {
    /// Kalman reset settings.
    pub struct KalmanConfig => KalmanSi {
        /// 1σ azimuth uncertainty at the start of the run (arcmin). Default 1.
        initial_azimuth_sigma_arcmin: f64 = 1.0 => initial_azimuth_sigma_rad * ARCMIN, value {
            range: Range::above(0.0),
        };
        /// 1σ level uncertainty at the start of the run (arcmin). Default 0.05.
        initial_level_sigma_arcmin: f64 = 0.05 => initial_level_sigma_rad * ARCMIN, value {
            range: Range::above(0.0),
        };
        /// Floor of the fix measurement σ, for the psi model's own error (m). Default 1.
        measurement_floor_m: f64 = 1.0 => measurement_floor_m, value {
            range: Range::above(0.0),
        };
    }
}

/// The IMU tick a scheduled fix at `t_s` (s since the start) is taken at,
/// with ticks of `dt_s`: the nearest one, and at least tick 1 (the first
/// tick must run before a fix).
pub(crate) fn fix_tick(t_s: f64, dt_s: f64) -> u64 {
    ((t_s / dt_s).round() as u64).max(1)
}

impl ResetConfig {
    /// The fix times of the FMU's scheduled-fix slots (`reset.t1` … in
    /// order, 0 = none): the nonzero ones, in slot order.
    pub fn fix_times_from_slots(slots: &[f64]) -> Vec<f64> {
        slots.iter().copied().filter(|t| *t != 0.0).collect()
    }

    /// The rules on the fix times across fields (each time's range is the
    /// table's): each after the one before it and on a later IMU tick at
    /// `imu_rate_hz` ([`fix_tick`]: one fix per tick), and the method's
    /// rules ([`MethodSpec::check_fix_times`](super::MethodSpec::check_fix_times)).
    pub fn check_fix_times(&self, imu_rate_hz: f64) -> Result<()> {
        let key = |i: usize| format!("reset.fix_times_h[{i}]");
        for (i, w) in self.fix_times_h.windows(2).enumerate() {
            if !(w[1] > w[0]) {
                return Err(Error::config(
                    key(i + 1),
                    format!(
                        "{} h is not after the previous fix at {} h (a second fix before a first)",
                        w[1], w[0]
                    ),
                ));
            }
        }
        // Two fixes on one tick: only one can be taken there, and the
        // schedule would never reach the later ones. Almost certainly a
        // duplicate or a units slip, so refused rather than merged.
        let dt_s = 1.0 / imu_rate_hz;
        let ticks: Vec<u64> = self
            .fix_times_h
            .iter()
            .map(|t| fix_tick(t * HOUR_S, dt_s))
            .collect();
        for (i, w) in ticks.windows(2).enumerate() {
            if w[1] == w[0] {
                return Err(Error::config(
                    key(i + 1),
                    format!(
                        "{} h falls on the same IMU tick ({} at {imu_rate_hz} Hz) as `{}` = {} h: \
                         one fix per tick, so scheduled fixes must be at least half a tick \
                         ({} s) apart and after the first tick (a duplicate, or a units slip?)",
                        self.fix_times_h[i + 1],
                        w[1],
                        key(i),
                        self.fix_times_h[i],
                        0.5 * dt_s
                    ),
                ));
            }
        }
        self.method.spec().check_fix_times(self)
    }
}
