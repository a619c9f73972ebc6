//! Navigation errors against the internal truth (docs/conventions.md#attitude-error and
//! docs/conventions.md#position-errors-and-the-psi-angle): computed when
//! asked for, never in the hot loop.
//!
//! - φ: Ĉ_s^n = exp(−[φ×]) C_s^n ≈ (I − [φ×]) C_s^n (computed vs true), so
//!   φ = −rotvec(q̂_s^n ⊗ (q_s^n)⁻¹). φ_U > 0 means the INS heading is too large.
//! - δθ = [−δL, δλ cos L, δλ sin L] (eq 9), ψ = φ − δθ (eq 8).
//! - Position errors in metres: north = δL (R_M + h), east = δλ (R_N + h) cos L.

use crate::attitude::{euler_from_q_b_n, wrap_pi, Euler};
use crate::earth::{radii, Radii};
use crate::mechanization::Kinematics;
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// All error outputs at one tick (SI units, radians; INS minus truth).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NavErrors {
    /// Attitude error φ (E, N, U) of the sensor-frame attitude (rad).
    pub phi_n: Vector3<f64>,
    /// Psi angle ψ = φ − δθ (rad).
    pub psi_n: Vector3<f64>,
    /// Position angle δθ (rad).
    pub dtheta_n: Vector3<f64>,
    pub dlat_rad: f64,
    pub dlon_rad: f64,
    pub north_m: f64,
    pub east_m: f64,
    pub up_m: f64,
    /// Horizontal radial error √(north² + east²) (m).
    pub radial_m: f64,
    /// Velocity error (ENU, m/s).
    pub dv_n: Vector3<f64>,
    /// Vehicle attitude errors, INS (with encoder readings) − truth (rad).
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub heading_rad: f64,
}

/// The attitude-error convention, stated once: Ĉ_s^n = exp(−[φ×]) C_s^n.
/// [`phi_between`] measures φ, [`with_attitude_error`] imposes it (initial
/// alignment error) and [`without_attitude_error`] removes an estimate of it
/// (the azimuth correction of a reset); no other code applies the sign.
///
/// φ between a computed and a true C_s^n.
#[inline]
pub fn phi_between(q_hat_s_n: &UnitQuaternion<f64>, q_s_n: &UnitQuaternion<f64>) -> Vector3<f64> {
    -(q_hat_s_n * q_s_n.inverse()).scaled_axis()
}

/// The computed attitude with error φ: Ĉ = exp(−[φ×]) C.
#[inline]
pub fn with_attitude_error(q_s_n: &UnitQuaternion<f64>, phi: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(-phi) * q_s_n
}

/// The computed attitude corrected by an estimate φ̂ of its error:
/// Ĉ ← exp([φ̂×]) Ĉ, the inverse of [`with_attitude_error`].
#[inline]
pub fn without_attitude_error(
    q_hat_s_n: &UnitQuaternion<f64>,
    phi_hat: &Vector3<f64>,
) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(*phi_hat) * q_hat_s_n
}

/// Computes every error output.
pub fn nav_errors(
    ins: &Kinematics,
    truth: &Kinematics,
    ins_att: &Euler,
    truth_att: &Euler,
) -> NavErrors {
    let phi_n = phi_between(&ins.q_s_n, &truth.q_s_n);
    let dlat_rad = ins.lat_rad - truth.lat_rad;
    let dlon_rad = wrap_pi(ins.lon_rad - truth.lon_rad);
    let (s, c) = truth.lat_rad.sin_cos();
    let Radii { r_m: rm, r_n: rn } = radii(truth.lat_rad);
    let dtheta_n = Vector3::new(-dlat_rad, dlon_rad * c, dlon_rad * s);
    let north_m = dlat_rad * (rm + truth.h_m);
    let east_m = dlon_rad * (rn + truth.h_m) * c;
    NavErrors {
        phi_n,
        psi_n: phi_n - dtheta_n,
        dtheta_n,
        dlat_rad,
        dlon_rad,
        north_m,
        east_m,
        up_m: ins.h_m - truth.h_m,
        radial_m: north_m.hypot(east_m),
        dv_n: ins.v_eb_n - truth.v_eb_n,
        roll_rad: wrap_pi(ins_att.roll_rad - truth_att.roll_rad),
        pitch_rad: ins_att.pitch_rad - truth_att.pitch_rad,
        heading_rad: wrap_pi(ins_att.heading_rad - truth_att.heading_rad),
    }
}

/// Vehicle attitude from the sensor-frame attitude and gimbal angles:
/// C_b^n = C_s^n (C_s^b)ᵀ.
pub fn vehicle_euler(q_s_n: &UnitQuaternion<f64>, inner_rad: f64, outer_rad: f64) -> Euler {
    let q_s_b = crate::attitude::q_s_b_from_gimbals(inner_rad, outer_rad);
    euler_from_q_b_n(&(q_s_n * q_s_b.inverse()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::rot_z;

    #[test]
    fn imposing_measuring_and_removing_an_attitude_error_agree() {
        let q = UnitQuaternion::from_euler_angles(0.1, -0.2, 2.0);
        let phi = Vector3::new(3e-4, -2e-4, 5e-4);
        let q_hat = with_attitude_error(&q, &phi);
        assert!((phi_between(&q_hat, &q) - phi).norm() < 1e-15);
        assert!(without_attitude_error(&q_hat, &phi).angle_to(&q) < 1e-15);
    }

    #[test]
    fn positive_phi_up_means_heading_too_large() {
        // True attitude heading 30°; the INS frame rotated by +1' about Up
        // (Ĉ = exp([φ×])⁻¹ … with φ_U > 0) must read heading 30° + 1'.
        let truth_q = crate::attitude::q_b_n_from_euler(&Euler {
            roll_rad: 0.0,
            pitch_rad: 0.0,
            heading_rad: 30f64.to_radians(),
        });
        let phi_u = 1.0 * crate::units::ARCMIN;
        let ins_q = rot_z(-phi_u) * truth_q; // Ĉ = exp(−[φ×]) C
        let phi = phi_between(&ins_q, &truth_q);
        assert!((phi.z - phi_u).abs() < 1e-15);
        let e = euler_from_q_b_n(&ins_q);
        assert!((e.heading_rad - (30f64.to_radians() + phi_u)).abs() < 1e-12);
    }
}
