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
//!
//!   ```text
//!   δL(t₂) = cos ΩΔ · δL(t₁) − sin ΩΔ · ψ_z^{s'}(t₁)
//!   so ψ_z^{s'}(t₁) = (cos ΩΔ · δL(t₁) − δL(t₂)) / sin ΩΔ,
//!      ψ_z^{s'}(t₂) = sin ΩΔ · δL(t₁) + cos ΩΔ · ψ_z^{s'}(t₁)      (eq 25),
//!      φ̂_U(t₂) = sec L · ψ_z^{s'}(t₂)                              (eq 24).
//!   ```
//!
//!   Signs (SYSTEM.md §1): δL = INS − fix; φ_U > 0 ⇔ INS heading too large.
//!   The heading is corrected by Ĉ ← (I + [φ̂×]) Ĉ with φ̂ = [0, 0, φ̂_U]
//!   (applied as the exact rotation q(φ̂) ⊗ q̂), then the position is reset.
//!   A positive φ_U(t₁) makes δL fall (δL(t₂) ≈ −sin ΩΔ cos L φ_U(t₁)), as
//!   the tests against the internal truth confirm.
//!
//! Beyond the paper (SYSTEM.md §2, note):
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

use crate::earth::OMEGA_IE_RAD_S;
use crate::error::{finite, Error, Result};
use crate::mechanization::Kinematics;
use crate::units::HOUR_S;
use nalgebra::{Matrix3, Vector3};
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
    /// TPR with the damping lag τ = 2ζ/ω_s [3].
    TprLag,
    /// TPR with δL and δλ, least squares over a window of fixes, lag-aware [4].
    TprLs,
    /// Kalman-filter "optimum reset" (Bona & Smay 1966) [5].
    Kalman,
}

impl ResetMethod {
    pub const ALL: [ResetMethod; 6] = [
        ResetMethod::None,
        ResetMethod::Conventional,
        ResetMethod::Tpr,
        ResetMethod::TprLag,
        ResetMethod::TprLs,
        ResetMethod::Kalman,
    ];
    pub fn name(self) -> &'static str {
        match self {
            ResetMethod::None => "none",
            ResetMethod::Conventional => "conventional",
            ResetMethod::Tpr => "tpr",
            ResetMethod::TprLag => "tpr_lag",
            ResetMethod::TprLs => "tpr_ls",
            ResetMethod::Kalman => "kalman",
        }
    }
}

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
        let window = match self.method {
            ResetMethod::Tpr | ResetMethod::TprLag => 2,
            ResetMethod::TprLs => self.ls_fixes,
            _ => 0,
        };
        if window >= 2 {
            for w in self.fix_times_h.chunks(window) {
                if w.len() == window {
                    check_delta((w[window - 1] - w[0]) * HOUR_S)
                        .map_err(|e| Error::config("reset.fix_times_h", e.to_string()))?;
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

/// Lag-aware least-squares estimate of φ_U at the last fix of a window
/// (see the module docs). Unknowns u = (ψ_x^{s'}(t₁), ψ_z^{s'}(t₁)).
/// `all`: the window's fixes, the first measured just after its reset;
/// `anchor_dlat_before`: δL just before the first reset. Linear in the
/// measured δL, δλ and `anchor_dlat_before` (the normal equations depend
/// only on times and latitudes).
pub fn window_estimate(
    all: &[Meas],
    anchor_dlat_before: f64,
    lag_s: f64,
    use_longitude: bool,
) -> f64 {
    let Meas {
        t_s: t1,
        dlat_rad: dlat1,
        dlon_rad: dlon1,
        lat_rad: lat1,
    } = all[0];
    let tau = lag_s;
    let tan1 = lat1.tan();
    let crate::earth::Radii { r_m: rm, r_n: rn } = crate::earth::radii(lat1);
    // Normal equations in metres: rows (a·u = b) with weights.
    let mut ata = nalgebra::Matrix2::<f64>::zeros();
    let mut atb = nalgebra::Vector2::<f64>::zeros();
    // The lag also holds φ_N(t₁) = τψ̇_N = −τΩ sin L·ψ_x^{s'}(t₁⁻), with
    // ψ_x(t₁⁻) ≈ δL just before the reset; then eq (16) at t₁⁺ gives
    // ψ_y = tan L·ψ_z1 − δλ(t₁) + φ_N(t₁)/cos L.
    let phi_n1 = -tau * OMEGA_IE_RAD_S * lat1.sin() * anchor_dlat_before;
    let y_extra = phi_n1 / lat1.cos();
    let mut row = |a: nalgebra::Vector2<f64>, b: f64, w: f64| {
        ata += a * a.transpose() * (w * w);
        atb += a * (b * w * w);
    };
    // Level at t₁: ψ_x(t₁⁺) = φ_E(t₁). With the lag, the damped loop holds
    // φ_E = ψ_x(t) − ψ_x(t − τ) ≈ τψ̇_x = −τΩψ_z (eq 18) instead of the
    // paper's 0 (eq 21); the reset does not change ψ_z^{s'} (δθ^{s'} has
    // no z component), so the row is ψ_x1 + τΩψ_z1 = δL(t₁) (= 0).
    row(nalgebra::Vector2::new(1.0, tau * OMEGA_IE_RAD_S), dlat1, rm);
    for m in &all[1..] {
        let (t, dlat, dlon) = (m.t_s, m.dlat_rad, m.dlon_rad);
        let (s, c) = (OMEGA_IE_RAD_S * (t - t1 - tau)).sin_cos();
        row(nalgebra::Vector2::new(c, -s), dlat, rm);
        if use_longitude {
            row(
                nalgebra::Vector2::new(tan1 * s, tan1 * (c - 1.0)),
                dlon - dlon1 + y_extra,
                rn * lat1.cos(),
            );
        }
    }
    // The window is checked to have |sin ΩΔ| ≥ 0.1, so A is well conditioned.
    let u = ata
        .try_inverse()
        .map(|m| m * atb)
        .unwrap_or_else(nalgebra::Vector2::zeros);
    let last = all.last().expect("a window has at least two fixes");
    let (tn, dlon_n, lat_n) = (last.t_s, last.dlon_rad, last.lat_rad);
    let (s, c) = (OMEGA_IE_RAD_S * (tn - t1)).sin_cos();
    let psi_zn = s * u.x + c * u.y;
    let psi_y = tan1 * u.y - dlon1 + y_extra;
    let (sl, cl) = lat_n.sin_cos();
    sl * psi_y + cl * psi_zn + sl * dlon_n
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

/// One position-fix measurement: δ = INS − fix at time `t_s`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Meas {
    pub t_s: f64,
    /// δL (rad).
    pub dlat_rad: f64,
    /// δλ (rad), wrapped to (−π, π].
    pub dlon_rad: f64,
    /// Latitude of the fix L (rad).
    pub lat_rad: f64,
}

impl Meas {
    fn is_finite(&self) -> bool {
        [self.t_s, self.dlat_rad, self.dlon_rad, self.lat_rad]
            .iter()
            .all(|x| x.is_finite())
    }
}

/// Kalman filter state on ψ^{s'} (rad).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct Kalman {
    pub(crate) t_s: f64,
    pub(crate) x: Vector3<f64>,
    pub(crate) p: Matrix3<f64>,
}

impl Kalman {
    /// The filter at the start of a run: x = 0, P from the configured 1σ
    /// (given in n; rotated into s' at the first fix).
    pub(crate) fn new(cfg: &KalmanConfig) -> Self {
        let az = cfg.initial_azimuth_sigma_arcmin * crate::units::ARCMIN;
        let lv = cfg.initial_level_sigma_arcmin * crate::units::ARCMIN;
        Kalman {
            t_s: 0.0,
            x: Vector3::zeros(),
            p: Matrix3::from_diagonal(&Vector3::new(lv * lv, lv * lv, az * az)),
        }
    }

    /// One fix: predict to the fix time, update with the measured (δL, δλ),
    /// reset the filter's position and azimuth; returns the φ̂_U to apply.
    /// `first`: the first fix of the run (the initial P is rotated into s').
    /// For a given P the map (x, δL, δλ) → (x⁺, φ̂_U) is linear (the gain and
    /// P⁺ do not depend on the measurement), which `covariance` relies on.
    pub(crate) fn fix(&mut self, ctx: &ResetContext, first: bool, meas: Meas) -> f64 {
        let k = self;
        let Meas {
            t_s: t,
            dlat_rad: dlat,
            dlon_rad: dlon,
            lat_rad: lat,
        } = meas;
        let c = c_n_s(lat);
        if first {
            // First use: the initial covariance was given in n.
            k.p = c * k.p * c.transpose();
        }
        // Predict (eq 19–20): x ← T x, P ← T P Tᵀ + q Δt I.
        let tm = t_matrix(t - k.t_s);
        k.x = tm * k.x;
        k.p = tm * k.p * tm.transpose()
            + Matrix3::identity() * (ctx.gyro_psd_rad2_per_s * (t - k.t_s));
        k.t_s = t;
        // Measurement (eq 22 at t − τ): z = H T(−τ) x + v.
        let crate::earth::Radii { r_m: rm, r_n: rn } = crate::earth::radii(lat);
        let tan = lat.tan();
        let h0 = nalgebra::Matrix2x3::new(1.0, 0.0, 0.0, 0.0, -1.0, tan);
        let h = h0 * t_matrix(-ctx.lag_s);
        let sig = ctx.fix_sigma_m;
        let r = nalgebra::Matrix2::new(
            (sig / rm).powi(2),
            0.0,
            0.0,
            (sig / (rn * lat.cos())).powi(2),
        );
        let z = nalgebra::Vector2::new(dlat, dlon);
        let s = h * k.p * h.transpose() + r;
        let gain = k.p * h.transpose() * s.try_inverse().unwrap_or_else(nalgebra::Matrix2::zeros);
        k.x += gain * (z - h * k.x);
        let ikh = Matrix3::identity() - gain * h;
        k.p = ikh * k.p * ikh.transpose() + gain * r * gain.transpose(); // Joseph form
                                                                         // Reset the position: ψ⁺ = ψ⁻ + Δθ with Δθ^n = [−δL, δλ cos L, δλ sin L] removed.
        let (sl, cl) = lat.sin_cos();
        let dtheta_n = Vector3::new(-dlat, dlon * cl, dlon * sl);
        k.x += c * dtheta_n;
        // Now δθ ≈ 0, so φ ≈ ψ: correct the estimated azimuth.
        let psi_n = c.transpose() * k.x;
        let phi_u = psi_n.z;
        k.x -= c * Vector3::new(0.0, 0.0, phi_u);
        phi_u
    }

    /// 1σ of the azimuth error in n (rad).
    pub(crate) fn azimuth_sigma_rad(&self, lat: f64) -> f64 {
        let c = c_n_s(lat);
        let p_n = c.transpose() * self.p * c;
        p_n[(2, 2)].max(0.0).sqrt()
    }
}

/// The paper's TPR estimate, eqs (22)–(25): φ̂_U(t₂) from δL(t₁) (just after
/// the first reset), δL(t₂) (just before the second), Δ = t₂ − t₁ and the
/// latitude. Linear in (δL(t₁), δL(t₂)).
pub fn tpr_estimate(dlat1_rad: f64, dlat2_rad: f64, delta_s: f64, lat_rad: f64) -> f64 {
    let (s, c) = (OMEGA_IE_RAD_S * delta_s).sin_cos();
    let psi_z1 = (c * dlat1_rad - dlat2_rad) / s;
    let psi_z2 = s * dlat1_rad + c * psi_z1;
    psi_z2 / lat_rad.cos()
}

/// Reset logic state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResetState {
    pub method: ResetMethod,
    /// Number of resets performed.
    pub count: u32,
    /// Time of the last reset (s), if any.
    pub last_reset_s: Option<f64>,
    /// The latest azimuth estimate (rad).
    pub azimuth_estimate_rad: Option<f64>,
    /// Kalman: 1σ of the azimuth error after the last reset (rad).
    pub azimuth_sigma_rad: Option<f64>,
    pub last_event: Option<ResetEvent>,
    ctx: ResetContext,
    window: usize,
    /// Fixes of the open TPR window; the first is the anchor (reset at t₁).
    open: Vec<Meas>,
    /// δL just before the anchor's reset (rad), for the lag-held φ_N(t₁).
    anchor_dlat_before: f64,
    kalman: Option<Kalman>,
}

/// C_n^{s'} of eq (16): rotation by L about east.
fn c_n_s(lat: f64) -> Matrix3<f64> {
    let (s, c) = lat.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
}

/// T(t, t₀) of eq (20) for an interval `dt_s`.
fn t_matrix(dt_s: f64) -> Matrix3<f64> {
    let (s, c) = (OMEGA_IE_RAD_S * dt_s).sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

impl ResetState {
    pub fn new(cfg: &ResetConfig, ctx: ResetContext) -> Self {
        // Initial covariance given in n; the filter state lives in s'
        // (rotated at the first use by the latitude of the first fix).
        let kalman = (cfg.method == ResetMethod::Kalman).then(|| Kalman::new(&cfg.kalman));
        let window = match cfg.method {
            ResetMethod::TprLs => cfg.ls_fixes,
            _ => 2,
        };
        ResetState {
            method: cfg.method,
            count: 0,
            last_reset_s: None,
            azimuth_estimate_rad: None,
            azimuth_sigma_rad: None,
            last_event: None,
            ctx: ResetContext {
                fix_sigma_m: ctx.fix_sigma_m.max(cfg.kalman.measurement_floor_m),
                ..ctx
            },
            window,
            open: Vec::new(),
            anchor_dlat_before: 0.0,
            kalman,
        }
    }

    /// Checks decoded reset state: window and method agree, at most one
    /// window of open fixes, every number finite.
    pub fn check_state(&self, cfg: &ResetConfig) -> Result<()> {
        let window = match cfg.method {
            ResetMethod::TprLs => cfg.ls_fixes,
            _ => 2,
        };
        let nums = [
            self.anchor_dlat_before,
            self.ctx.lag_s,
            self.ctx.gyro_psd_rad2_per_s,
            self.ctx.fix_sigma_m,
        ];
        let opt = [
            self.last_reset_s,
            self.azimuth_estimate_rad,
            self.azimuth_sigma_rad,
        ];
        let ok = self.method == cfg.method
            && self.window == window
            && nums.iter().all(|x| x.is_finite())
            && opt.iter().flatten().all(|x| x.is_finite())
            && self.open.len() <= window
            && self.open.iter().all(Meas::is_finite)
            && self.kalman.as_ref().is_none_or(|k| {
                k.t_s.is_finite()
                    && k.x.iter().all(|x| x.is_finite())
                    && k.p.iter().all(|x| x.is_finite())
            })
            && self.kalman.is_some() == (self.method == ResetMethod::Kalman);
        if ok {
            Ok(())
        } else {
            Err(Error::State {
                reason: format!(
                    "reset state ({}) is not finite or inconsistent",
                    self.method.name()
                ),
            })
        }
    }

    /// Applies a fix at time `t_s` to the INS state.
    pub fn apply(&mut self, ins: &mut Kinematics, fix: &Fix, t_s: f64) -> Result<()> {
        fix.validate()?;
        let dlat = ins.lat_rad - fix.lat_rad;
        let dlon = crate::attitude::wrap_pi(ins.lon_rad - fix.lon_rad);
        let meas = Meas {
            t_s,
            dlat_rad: dlat,
            dlon_rad: dlon,
            lat_rad: fix.lat_rad,
        };
        let estimate = match self.method {
            ResetMethod::None => None,
            ResetMethod::Conventional => {
                self.reset_position(ins, fix, t_s);
                None
            }
            ResetMethod::Tpr | ResetMethod::TprLag | ResetMethod::TprLs => {
                self.tpr(ins, fix, meas)?
            }
            ResetMethod::Kalman => Some(self.kalman(ins, fix, meas)),
        };
        if let Some(phi_u) = estimate {
            self.azimuth_estimate_rad = Some(phi_u);
        }
        self.last_event = Some(ResetEvent {
            t_s,
            dlat_rad: dlat,
            dlon_rad: dlon,
            azimuth_estimate_rad: estimate,
        });
        Ok(())
    }

    /// Heading correction Ĉ ← q(φ̂) Ĉ with φ̂ = [0, 0, φ̂_U].
    fn correct_azimuth(ins: &mut Kinematics, phi_u: f64) {
        ins.q_s_n =
            crate::errors::without_attitude_error(&ins.q_s_n, &Vector3::new(0.0, 0.0, phi_u));
    }

    fn tpr(&mut self, ins: &mut Kinematics, fix: &Fix, meas: Meas) -> Result<Option<f64>> {
        if self.open.is_empty() {
            // First fix of a window (t₁): conventional reset; δL(t₁), δλ(t₁)
            // are measured just after it against the fix (= 0).
            self.reset_position(ins, fix, meas.t_s);
            self.open.push(Meas {
                dlat_rad: ins.lat_rad - fix.lat_rad,
                dlon_rad: crate::attitude::wrap_pi(ins.lon_rad - fix.lon_rad),
                ..meas
            });
            self.anchor_dlat_before = meas.dlat_rad;
            return Ok(None);
        }
        let t1 = self.open[0].t_s;
        check_delta(meas.t_s - t1)?;
        if self.open.len() + 1 < self.window {
            // An intermediate fix of a `tpr_ls` window: measured, not applied.
            self.open.push(meas);
            return Ok(None);
        }
        let phi_u = match self.method {
            ResetMethod::Tpr => {
                // Eqs (22)–(25), exactly as the paper.
                tpr_estimate(
                    self.open[0].dlat_rad,
                    meas.dlat_rad,
                    meas.t_s - t1,
                    fix.lat_rad,
                )
            }
            _ => {
                let mut all = self.open.clone();
                all.push(meas);
                window_estimate(
                    &all,
                    self.anchor_dlat_before,
                    self.ctx.lag_s,
                    self.method == ResetMethod::TprLs,
                )
            }
        };
        self.open.clear();
        Self::correct_azimuth(ins, phi_u);
        self.reset_position(ins, fix, meas.t_s);
        Ok(Some(phi_u))
    }

    /// One Kalman update and reset at a fix; returns the applied φ̂_U.
    fn kalman(&mut self, ins: &mut Kinematics, fix: &Fix, meas: Meas) -> f64 {
        let first = self.count == 0;
        let k = self
            .kalman
            .as_mut()
            .expect("kalman state exists for the kalman method");
        let first = first && k.t_s == 0.0;
        let phi_u = k.fix(&self.ctx, first, meas);
        self.azimuth_sigma_rad = Some(k.azimuth_sigma_rad(meas.lat_rad));
        Self::correct_azimuth(ins, phi_u);
        self.reset_position(ins, fix, meas.t_s);
        phi_u
    }

    fn reset_position(&mut self, ins: &mut Kinematics, fix: &Fix, t_s: f64) {
        ins.lat_rad = fix.lat_rad;
        ins.lon_rad = fix.lon_rad;
        self.count += 1;
        self.last_reset_s = Some(t_s);
    }
}
