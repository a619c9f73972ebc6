//! The TPR estimators (eqs 22–25 and the lag-aware least squares of the
//! module docs) and the Δ rule of a window.

use super::Meas;
use crate::earth::OMEGA_IE_RAD_S;
use crate::error::{Error, Result};
use crate::units::HOUR_S;

/// |sin ΩΔ| below which a TPR pair is rejected: the estimate divides by it,
/// and at 0.1 a 1 m latitude error already maps to ~1.6" of azimuth.
pub const MIN_SIN_OMEGA_DELTA: f64 = 0.1;

/// sin ΩΔ of a window spanning `delta_s`, or the error when |sin ΩΔ| is below
/// [`MIN_SIN_OMEGA_DELTA`].
pub(crate) fn check_delta(delta_s: f64) -> Result<f64> {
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

/// The paper's TPR estimate, eqs (22)–(25): φ̂_U(t₂) from δL(t₁) (just after
/// the first reset), δL(t₂) (just before the second), Δ = t₂ − t₁ and the
/// latitude. Linear in (δL(t₁), δL(t₂)).
pub fn tpr_estimate(dlat1_rad: f64, dlat2_rad: f64, delta_s: f64, lat_rad: f64) -> f64 {
    let (s, c) = (OMEGA_IE_RAD_S * delta_s).sin_cos();
    let psi_z1 = (c * dlat1_rad - dlat2_rad) / s;
    let psi_z2 = s * dlat1_rad + c * psi_z1;
    psi_z2 / lat_rad.cos()
}

/// Lag-aware least-squares estimate of φ_U at the last fix of a window
/// (`tpr_lag`, `tpr_ls` in the [`crate::reset`] docs). Unknowns u = (ψ_x^{s'}(t₁), ψ_z^{s'}(t₁)).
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
