//! Position-fix resets (SYSTEM.md §2 "Resets"; paper §4.2).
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
//!     δL(t₂) = cos ΩΔ · δL(t₁) − sin ΩΔ · ψ_z^{s'}(t₁)
//!   so ψ_z^{s'}(t₁) = (cos ΩΔ · δL(t₁) − δL(t₂)) / sin ΩΔ,
//!      ψ_z^{s'}(t₂) = sin ΩΔ · δL(t₁) + cos ΩΔ · ψ_z^{s'}(t₁)      (eq 25),
//!      φ̂_U(t₂) = sec L · ψ_z^{s'}(t₂)                              (eq 24).
//!   Signs (SYSTEM.md §1): δL = INS − fix; φ_U > 0 ⇔ INS heading too large.
//!   The heading is corrected by Ĉ ← (I + [φ̂×]) Ĉ with φ̂ = [0, 0, φ̂_U]
//!   (applied as the exact rotation q(φ̂) ⊗ q̂), then the position is reset.
//!   A positive φ_U(t₁) makes δL fall (δL(t₂) ≈ −sin ΩΔ cos L φ_U(t₁)), as
//!   the tests against the internal truth confirm.

use crate::earth::OMEGA_IE_RAD_S;
use crate::error::{finite, Error, Result};
use crate::mechanization::Kinematics;
use crate::units::HOUR_S;
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// |sin ΩΔ| below which a TPR pair is rejected: the estimate divides by it,
/// and at 0.1 a 1 m latitude error already maps to ~1.6" of azimuth.
pub const MIN_SIN_OMEGA_DELTA: f64 = 0.1;

/// Reset method (FMU enumeration values in brackets).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ResetMethod {
    /// Fixes are ignored [0].
    #[default]
    None,
    /// Position := fix [1].
    Conventional,
    /// Twice Position-fix Reset, §4.2 [2].
    Tpr,
}

impl ResetMethod {
    pub const ALL: [ResetMethod; 3] = [ResetMethod::None, ResetMethod::Conventional, ResetMethod::Tpr];
    pub fn name(self) -> &'static str {
        match self {
            ResetMethod::None => "none",
            ResetMethod::Conventional => "conventional",
            ResetMethod::Tpr => "tpr",
        }
    }
}

/// Reset configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ResetConfig {
    /// `none` (default), `conventional` or `tpr`.
    #[serde(default)]
    pub method: ResetMethod,
    /// Times of scheduled fixes (h since the start). Empty = none.
    #[serde(default)]
    pub fix_times_h: Vec<f64>,
    /// Horizontal noise of the scheduled fixes, 1σ per axis (m).
    #[serde(default)]
    pub fix_noise_m: f64,
}

impl ResetConfig {
    pub fn validate(&self) -> Result<()> {
        for (i, t) in self.fix_times_h.iter().enumerate() {
            if !(t.is_finite() && *t > 0.0) {
                return Err(Error::config(format!("reset.fix_times_h[{i}]"), format!("must be > 0 h, got {t}")));
            }
            if i > 0 && !(*t > self.fix_times_h[i - 1]) {
                return Err(Error::config(
                    format!("reset.fix_times_h[{i}]"),
                    format!("{t} h is not after the previous fix at {} h (a second fix before a first)", self.fix_times_h[i - 1]),
                ));
            }
        }
        if !(self.fix_noise_m.is_finite() && self.fix_noise_m >= 0.0) {
            return Err(Error::config("reset.fix_noise_m", format!("must be >= 0, got {}", self.fix_noise_m)));
        }
        if self.method == ResetMethod::Tpr {
            for pair in self.fix_times_h.chunks(2) {
                if let [t1, t2] = pair {
                    check_delta((t2 - t1) * HOUR_S).map_err(|e| Error::config("reset.fix_times_h", e.to_string()))?;
                }
            }
        }
        Ok(())
    }
}

fn check_delta(delta_s: f64) -> Result<f64> {
    let s = (OMEGA_IE_RAD_S * delta_s).sin();
    if s.abs() < MIN_SIN_OMEGA_DELTA {
        return Err(Error::input(
            "fix",
            format!(
                "TPR interval Δ = {:.3} h gives sin ΩΔ = {s:.3} (|sin ΩΔ| must be >= {MIN_SIN_OMEGA_DELTA}; use Δ of 4–6 h)",
                delta_s / HOUR_S
            ),
        ));
    }
    Ok(s)
}

/// A position fix (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fix {
    pub lat_rad: f64,
    pub lon_rad: f64,
}

impl Fix {
    pub fn validate(&self) -> Result<()> {
        finite("fix.latitude", self.lat_rad)?;
        finite("fix.longitude", self.lon_rad)?;
        crate::truth::check_latitude("fix.latitude", self.lat_rad)
    }
}

/// What the last fix did.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ResetEvent {
    pub t_s: f64,
    /// INS − fix latitude / longitude before the reset (rad).
    pub dlat_rad: f64,
    pub dlon_rad: f64,
    /// The TPR azimuth estimate φ̂_U applied at this fix (rad), if any.
    pub azimuth_estimate_rad: Option<f64>,
}

/// Reset logic state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResetState {
    pub method: ResetMethod,
    /// Number of resets performed.
    pub count: u32,
    /// Time of the last reset (s), if any.
    pub last_reset_s: Option<f64>,
    /// The latest TPR azimuth estimate (rad).
    pub azimuth_estimate_rad: Option<f64>,
    pub last_event: Option<ResetEvent>,
    /// First fix of the open TPR pair: (t₁, δL(t₁) just after the reset).
    first: Option<(f64, f64)>,
}

impl ResetState {
    pub fn new(method: ResetMethod) -> Self {
        ResetState { method, count: 0, last_reset_s: None, azimuth_estimate_rad: None, last_event: None, first: None }
    }

    /// Applies a fix at time `t_s` to the INS state.
    pub fn apply(&mut self, ins: &mut Kinematics, fix: &Fix, t_s: f64) -> Result<()> {
        fix.validate()?;
        let dlat = ins.lat_rad - fix.lat_rad;
        let dlon = crate::attitude::wrap_pi(ins.lon_rad - fix.lon_rad);
        let mut estimate = None;
        match self.method {
            ResetMethod::None => {}
            ResetMethod::Conventional => self.reset_position(ins, fix, t_s),
            ResetMethod::Tpr => match self.first.take() {
                None => {
                    self.reset_position(ins, fix, t_s);
                    // δL(t₁) measured just after the reset, against the fix.
                    self.first = Some((t_s, ins.lat_rad - fix.lat_rad));
                }
                Some((t1, dlat1)) => {
                    let s = match check_delta(t_s - t1) {
                        Ok(s) => s,
                        Err(e) => {
                            self.first = Some((t1, dlat1));
                            return Err(e);
                        }
                    };
                    let c = (OMEGA_IE_RAD_S * (t_s - t1)).cos();
                    let psi_z1 = (c * dlat1 - dlat) / s;
                    let psi_z2 = s * dlat1 + c * psi_z1;
                    let phi_u = psi_z2 / fix.lat_rad.cos();
                    ins.q_s_n = UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, phi_u)) * ins.q_s_n;
                    self.reset_position(ins, fix, t_s);
                    self.azimuth_estimate_rad = Some(phi_u);
                    estimate = Some(phi_u);
                }
            },
        }
        self.last_event = Some(ResetEvent { t_s, dlat_rad: dlat, dlon_rad: dlon, azimuth_estimate_rad: estimate });
        Ok(())
    }

    fn reset_position(&mut self, ins: &mut Kinematics, fix: &Fix, t_s: f64) {
        ins.lat_rad = fix.lat_rad;
        ins.lon_rad = fix.lon_rad;
        self.count += 1;
        self.last_reset_s = Some(t_s);
    }
}
