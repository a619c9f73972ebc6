//! Position-fix resets (docs/model.md#resets; paper §4.2).
//!
//! - `conventional`: INS position := fix; the attitude quaternion is kept, so
//!   φ is unchanged and ψ jumps: ψ⁺ = ψ⁻ + δθ⁻ (eq 8 with δθ⁺ = 0).
//! - `tpr` (Twice Position-fix Reset): fixes come in pairs. The first of a
//!   pair (t₁) is a conventional reset; δL(t₁) is measured just after it
//!   against the fix (= 0 by construction). At the second (t₂, Δ = t₂ − t₁):
//!
//!   In the frame s' = C_n^{s'} ψ^n of eq (16) (x east, y along the Earth axis),
//!   with level errors damped (φ_E = φ_N = 0, eq 21) and gyro noise ignored
//!   between the fixes (eq 15), eq (22) gives δL = ψ_x^{s'} and
//!   φ_U = sec L · ψ_z^{s'}; eq (19)–(20) propagate ψ^{s'} from t₁ to t₂:
//!
//!   ```text
//!   δL(t₂) = cos ΩΔ · δL(t₁) − sin ΩΔ · ψ_z^{s'}(t₁)
//!   so ψ_z^{s'}(t₁) = (cos ΩΔ · δL(t₁) − δL(t₂)) / sin ΩΔ,
//!      ψ_z^{s'}(t₂) = sin ΩΔ · δL(t₁) + cos ΩΔ · ψ_z^{s'}(t₁)      (eq 25),
//!      φ̂_U(t₂) = sec L · ψ_z^{s'}(t₂)                              (eq 24).
//!   ```
//!
//!   Signs (docs/conventions.md#attitude-error): δL = INS − fix; φ_U > 0 ⇔ INS heading too large.
//!   The heading is corrected by Ĉ ← (I + [φ̂×]) Ĉ with φ̂ = [0, 0, φ̂_U]
//!   (applied as the exact rotation q(φ̂) ⊗ q̂), then the position is reset.
//!   A positive φ_U(t₁) makes δL fall (δL(t₂) ≈ −sin ΩΔ cos L φ_U(t₁)), as
//!   the tests against the internal truth confirm.
//!
//! Beyond the paper (docs/model.md#beyond-the-paper):
//! - `tpr_lag`: with velocity damping the measured position error lags ψ by
//!   τ ≈ 2ζ/ω_s (the low-frequency delay of the damped Schuler loop
//!   ω_s²/(s² + 2ζω_s s + ω_s²) ≈ e^{−2ζs/ω_s}). The position measured at t₂
//!   is then ψ at t₂ − τ, so eq (25) is solved with Ω(Δ − τ), and the azimuth
//!   at t₂ is taken without the level assumption of eq (21):
//!   φ_U = sin L·ψ_y^{s'} + cos L·ψ_z^{s'}(t₂) + sin L·δλ(t₂) (eqs 8, 9, 16),
//!   with ψ_y^{s'} = tan L·ψ_z^{s'}(t₁) − δλ(t₁) from eq (22) at t₁; the lag
//!   also holds level errors φ_E ≈ −τΩψ_z^{s'} and φ_N ≈ −τΩ sin L·ψ_x^{s'}
//!   in place of eq (21)'s zeros, which enter the t₁ relations.
//! - `tpr_ls`: the same model, using δλ (eq 22) as well as δL, solved by
//!   least squares in metres over every fix of a window of `ls_fixes` fixes
//!   (the first fix resets the position; the others are only measured until
//!   the last, which corrects azimuth and position).
//! - `kalman`: the "optimum reset" of Bona & Smay (1966): a Kalman filter on
//!   the psi-angle model of eq (13) in the frame s' (x east, y along the Earth
//!   axis) with the gyro white noise as process noise (isotropic, so
//!   Q = q·Δt·I exactly for the rotation T of eq 20), position fixes as
//!   measurements (eq 22, lag-aware), and after each fix a reset of the
//!   position and of the estimated azimuth. Its 1σ azimuth uncertainty is an
//!   output.
//!
//! ## Code
//!
//! - `method`: one description per method ([`ResetMethod::spec`], the only
//!   `match` over the methods): name, FMU value, description, what it does at
//!   a fix ([`FixRule`]: its window and estimator), its rules on the fix times;
//! - `window`: the TPR window, written once for [`ResetState`] and the
//!   covariance analysis;
//! - `estimators`: eqs (22)–(25), the lag-aware least squares, the Δ rule;
//! - `kalman`: the filter, its update at a fix and that update as a linear map;
//! - `state`: [`ResetState`], the reset of one run, fix by fix;
//! - `progress`: its evolving part [`ResetProgress`] and [`ResetState::resume`];
//! - `config`: [`ResetConfig`], [`KalmanConfig`].

mod config;
mod estimators;
mod kalman;
mod method;
mod progress;
#[cfg(test)]
mod progress_tests;
mod state;
pub(crate) mod window;

pub(crate) use config::fix_tick;
pub use config::{KalmanConfig, KalmanSi, ResetConfig, ResetSi};
pub use estimators::{tpr_estimate, window_estimate, MIN_SIN_OMEGA_DELTA};
pub use kalman::Kalman;
pub use method::{Estimator, FixRule, MethodSpec, ResetMethod, WindowFixes, WindowSpec};
pub use progress::ResetProgress;
pub use state::ResetState;

use crate::error::{finite, Result};
use serde::{Deserialize, Serialize};

/// A position fix (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fix {
    pub lat_rad: f64,
    pub lon_rad: f64,
}

/// Largest |longitude| of a position fix (deg): a fix reports where the
/// vehicle is, within one turn (a truth input may be unwrapped further).
pub const MAX_ABS_FIX_LON_DEG: f64 = 360.0;

impl Fix {
    /// Finite, the latitude within the mechanization's range, the longitude
    /// within ±[`MAX_ABS_FIX_LON_DEG`].
    pub fn validate(&self) -> Result<()> {
        finite("fix.latitude", self.lat_rad)?;
        finite("fix.longitude", self.lon_rad)?;
        crate::truth::check_latitude("fix.latitude", self.lat_rad)?;
        let lon_deg = self.lon_rad.to_degrees();
        if lon_deg.abs() > MAX_ABS_FIX_LON_DEG {
            return Err(crate::Error::input(
                "fix.longitude",
                format!(
                    "{} deg is outside [-{MAX_ABS_FIX_LON_DEG}, {MAX_ABS_FIX_LON_DEG}] deg (a fix's longitude is within one turn)",
                    crate::error::Num(lon_deg)
                ),
            ));
        }
        Ok(())
    }
}

/// What the last fix did.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ResetEvent {
    pub t_s: f64,
    /// INS − fix latitude / longitude before the reset (rad).
    pub dlat_rad: f64,
    pub dlon_rad: f64,
    /// The azimuth estimate φ̂_U applied at this fix (rad), if any.
    pub azimuth_estimate_rad: Option<f64>,
}

/// What the reset logic needs to know of the rest of the system.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ResetContext {
    /// Lag of the measured position behind ψ: 2ζ/ω_s with damping, else 0 (s).
    pub lag_s: f64,
    /// Gyro white-noise PSD q = ARW² (rad²/s), the Kalman process noise.
    pub gyro_psd_rad2_per_s: f64,
    /// 1σ of the fixes (m), the Kalman measurement noise (with its floor).
    pub fix_sigma_m: f64,
}

impl ResetContext {
    /// The context the reset of `cfg` works with: the fix σ raised to the
    /// Kalman measurement floor.
    pub(crate) fn floored(self, cfg: &ResetSi) -> Self {
        ResetContext {
            fix_sigma_m: self.fix_sigma_m.max(cfg.kalman.measurement_floor_m),
            ..self
        }
    }
}

/// One position-fix measurement: δ = INS − fix at time `t_s`. `V` is the
/// measured value (rad); the covariance analysis's windows keep in its place
/// the memory state that holds it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Meas<V = f64> {
    pub t_s: f64,
    /// δL (rad).
    pub dlat_rad: V,
    /// δλ (rad), wrapped to (−π, π].
    pub dlon_rad: V,
    /// Latitude of the fix L (rad).
    pub lat_rad: f64,
}

impl Meas {
    pub(crate) fn is_finite(&self) -> bool {
        [self.t_s, self.dlat_rad, self.dlon_rad, self.lat_rad]
            .iter()
            .all(|x| x.is_finite())
    }
}
