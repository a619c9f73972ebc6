//! Strapdown mechanization in the ENU frame at the IMU rate, and its exact
//! inverse (the ideal IMU).
//!
//! One tick k−1 → k with gyro increment Δθ_k and velocity increment Δv_k in s
//! (Savage 1998; Titterton & Weston ch. 11; PSINS `insupdate`):
//!
//! - Earth terms at the middle of the interval: ω_ie^n, ω_en^n, ω_in^n, g^n and
//!   the velocity in the Coriolis term from L, h, v extrapolated to k−½ from
//!   the states at k−1 and k−2 (x_{k−½} = 3/2·x_{k−1} − 1/2·x_{k−2}; at the first
//!   tick and after a reset, the state at k−1). Evaluating them at k−1 instead
//!   delays the Schuler feedback by Δt/2, which at 10 Hz changed a 24-h run by
//!   0.1 % RMS against 200 Hz (tests/low_rate.rs).
//! - Velocity: Δv_sf^s = Δv + ½ Δθ×Δv + (Δθ_{k−1}×Δv + Δv_{k−1}×Δθ)/12
//!   (rotation + two-sample sculling); Δv_sf^n = (I − ½[ω_in^n×]Δt) C_s^n Δv_sf^s;
//!   v_k = v + Δv_sf^n + (g^n − (2ω_ie^n + ω_en^n)×v + a_damp)Δt.
//! - Position: trapezoidal in v, radii at k−½: L += v̄_N/(R_M+h)Δt,
//!   λ += v̄_E/((R_N+h)cos L)Δt, h += (v̄_U + ḣ_damp)Δt.
//! - Attitude: φ = Δθ + Δθ_{k−1}×Δθ/12 (two-sample coning);
//!   q_s^n(k) = q(−ω_in^n Δt) ⊗ q_s^n(k−1) ⊗ q(φ).
//!
//! [`invert`] solves these same equations for Δθ_k, Δv_k given the truth at
//! k−1 and k (both linear systems have the closed-form inverse
//! (I + [a×])⁻¹ b = (b − a×b + a(a·b))/(1 + |a|²)), so an error-free IMU
//! navigates on the truth up to rounding.

use crate::earth::{EarthAt, LatMemo};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// Position, velocity and sensor-frame attitude: the navigation state shared
/// by the INS and the internal truth.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Kinematics {
    pub lat_rad: f64,
    pub lon_rad: f64,
    pub h_m: f64,
    /// Ground velocity, ENU (m/s).
    pub v_eb_n: Vector3<f64>,
    /// C_s^n as a quaternion.
    pub q_s_n: UnitQuaternion<f64>,
}

/// The navigation state of the previous tick, from which the Earth terms are
/// extrapolated to the middle of the next interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EarthNode {
    pub lat_rad: f64,
    pub h_m: f64,
    pub v_eb_n: Vector3<f64>,
}

/// The previous tick's increments (for coning and sculling) and state (for
/// the mid-interval Earth terms; `None` at the start and after a reset).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Increments {
    pub dtheta_rad: Vector3<f64>,
    pub dv_mps: Vector3<f64>,
    /// The state at the start of the previous interval (k−2 for tick k).
    pub node: Option<EarthNode>,
}

impl Increments {
    /// The six numbers (for finiteness checks of restored state).
    pub fn values(&self) -> impl Iterator<Item = &f64> {
        self.dtheta_rad.iter().chain(self.dv_mps.iter())
    }
}

/// Extra terms of the damping loops, evaluated at tick k−1.
#[derive(Debug, Clone, Copy, Default)]
pub struct Corrections {
    /// Acceleration added to v̇ (m/s²).
    pub accel_n: Vector3<f64>,
    /// Rate added to ḣ (m/s).
    pub h_rate_mps: f64,
}

/// Below this |θ|² the rotation-vector exponential and logarithm use their
/// Taylor series: for |θ| < 1e-3 the first omitted terms (θ⁶/46080 and
/// 5θ⁶/112·…) are below 1e-22, far under the rounding of the exact forms,
/// and the series avoid a sin/cos or atan2 per call in the hot loop.
const SERIES_THETA2: f64 = 1e-6;

/// 1/12 of the two-sample coning and sculling terms (a multiplication by the
/// rounded reciprocal instead of a division: ≤ 1 ulp on a term that is itself
/// ~1e-6 of the increment).
const TWELFTH: f64 = 1.0 / 12.0;

/// q(θ): the unit quaternion of rotation vector θ.
#[inline]
pub fn quat_exp(v: &Vector3<f64>) -> UnitQuaternion<f64> {
    let t2 = v.norm_squared();
    if t2 < SERIES_THETA2 {
        // cos(θ/2) = 1 − θ²/8 + θ⁴/384; sin(θ/2)/θ = 1/2 − θ²/48 + θ⁴/3840
        // (constant reciprocals: multiplications instead of divisions)
        let w = 1.0 - t2 * (1.0 / 8.0) + t2 * t2 * (1.0 / 384.0);
        let s = 0.5 - t2 * (1.0 / 48.0) + t2 * t2 * (1.0 / 3840.0);
        UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(w, v.x * s, v.y * s, v.z * s))
    } else {
        UnitQuaternion::from_scaled_axis(*v)
    }
}

/// The rotation vector of a unit quaternion (shortest rotation).
#[inline]
pub fn quat_log(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let c = q.as_ref().coords; // (i, j, k, w)
    let (u, w) = if c.w >= 0.0 {
        (Vector3::new(c.x, c.y, c.z), c.w)
    } else {
        (Vector3::new(-c.x, -c.y, -c.z), -c.w)
    };
    let u2 = u.norm_squared();
    if u2 < SERIES_THETA2 {
        // θ = 2 asin|u|: θ/|u| = 2(1 + |u|²/6 + 3|u|⁴/40)
        u * (2.0 * (1.0 + u2 * (1.0 / 6.0) + 0.075 * u2 * u2))
    } else {
        let n = u2.sqrt();
        u * (2.0 * n.atan2(w) / n)
    }
}

/// Brings a product of unit quaternions back to unit norm. Such a product is
/// off by ε = |q|² − 1 of a few ulp; q(3 − |q|²)/2 has |q'|² − 1 = O(ε²), so
/// one Newton step is as good as dividing by √|q|² and needs neither a square
/// root nor a division. Anything farther from unit norm (|ε| > 1e-8, which a
/// tick never produces) is normalized exactly.
#[inline]
pub fn renormalize(q: nalgebra::Quaternion<f64>) -> UnitQuaternion<f64> {
    let n2 = q.coords.norm_squared();
    if (n2 - 1.0).abs() < 1e-8 {
        UnitQuaternion::new_unchecked(q * (1.5 - 0.5 * n2))
    } else {
        UnitQuaternion::new_normalize(q)
    }
}

/// (I + [a×])⁻¹ b in closed form.
#[inline]
fn solve_i_plus_skew(a: &Vector3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    (b - a.cross(b) + a * a.dot(b)) * (1.0 / (1.0 + a.norm_squared()))
}

/// Earth terms of one tick: ω_in^n and the non-specific-force acceleration
/// g^n − (2ω_ie^n + ω_en^n) × v.
#[inline(always)]
fn tick_terms(
    k: &Kinematics,
    prev: &mut Increments,
    memo: &mut LatMemo,
) -> (EarthAt, Vector3<f64>, Vector3<f64>) {
    let (lat, h, v) = match prev.node {
        Some(n) => (
            1.5 * k.lat_rad - 0.5 * n.lat_rad,
            1.5 * k.h_m - 0.5 * n.h_m,
            1.5 * k.v_eb_n - 0.5 * n.v_eb_n,
        ),
        None => (k.lat_rad, k.h_m, k.v_eb_n),
    };
    prev.node = Some(EarthNode {
        lat_rad: k.lat_rad,
        h_m: k.h_m,
        v_eb_n: k.v_eb_n,
    });
    let e = EarthAt::new_memo(lat, h, &v, memo);
    let w_in = e.omega_in_n();
    let w = 2.0 * e.omega_ie_n + e.omega_en_n;
    let a = Vector3::new(0.0, 0.0, -e.g_mps2) - w.cross(&v);
    (e, w_in, a)
}

#[inline]
fn integrate_position(
    k: &mut Kinematics,
    e: &EarthAt,
    v_new: &Vector3<f64>,
    h_rate_extra: f64,
    dt_s: f64,
) {
    let v_avg = (k.v_eb_n + v_new) * 0.5;
    k.lat_rad += v_avg.y * e.inv_rm_h * dt_s;
    k.lon_rad += v_avg.x * e.inv_rn_h_cos * dt_s;
    k.h_m += (v_avg.z + h_rate_extra) * dt_s;
    k.v_eb_n = *v_new;
}

/// Advances `k` by one tick with measured increments (the INS). `memo` is the
/// latitude memo of this state (any memo gives the same numbers; one kept
/// per state is fastest).
#[inline]
pub fn update(
    k: &mut Kinematics,
    prev: &mut Increments,
    dtheta: &Vector3<f64>,
    dv: &Vector3<f64>,
    corr: &Corrections,
    dt_s: f64,
    memo: &mut LatMemo,
) {
    let (e, w_in, a) = tick_terms(k, prev, memo);
    let dv_sf_s = dv
        + 0.5 * dtheta.cross(dv)
        + (prev.dtheta_rad.cross(dv) + prev.dv_mps.cross(dtheta)) * TWELFTH;
    let c_dv = k.q_s_n * dv_sf_s;
    let dv_sf_n = c_dv - 0.5 * dt_s * w_in.cross(&c_dv);
    let v_new = k.v_eb_n + dv_sf_n + (a + corr.accel_n) * dt_s;
    integrate_position(k, &e, &v_new, corr.h_rate_mps, dt_s);
    let phi = dtheta + prev.dtheta_rad.cross(dtheta) * TWELFTH;
    let q = quat_exp(&(-w_in * dt_s)) * k.q_s_n * quat_exp(&phi);
    k.q_s_n = renormalize(q.into_inner());
    prev.dtheta_rad = *dtheta;
    prev.dv_mps = *dv;
}

/// The ideal IMU: the increments that take `k` (truth at k−1) to velocity
/// `v_new` and attitude `q_new` (truth at k) under [`update`]. Advances `k`
/// to tick k (position by the same trapezoidal rule) and returns (Δθ, Δv).
#[inline]
pub fn invert(
    k: &mut Kinematics,
    prev: &mut Increments,
    v_new: &Vector3<f64>,
    q_new: &UnitQuaternion<f64>,
    dt_s: f64,
    memo: &mut LatMemo,
) -> (Vector3<f64>, Vector3<f64>) {
    let (e, w_in, a) = tick_terms(k, prev, memo);
    // q(φ) = q_s^n(k−1)⁻¹ ⊗ q(ω_in Δt) ⊗ q_s^n(k)
    let q_phi = k.q_s_n.inverse() * quat_exp(&(w_in * dt_s)) * q_new;
    let phi = quat_log(&q_phi);
    // (I + [Δθ_{k−1}×]/12) Δθ = φ
    let p12 = prev.dtheta_rad * TWELFTH;
    let dtheta = solve_i_plus_skew(&p12, &phi);
    // (I − ½[ω_in×]Δt) C Δv_sf^s = v_k − v − aΔt
    let dv_sf_n = v_new - k.v_eb_n - a * dt_s;
    let c_dv = solve_i_plus_skew(&(-0.5 * dt_s * w_in), &dv_sf_n);
    let dv_sf_s = k.q_s_n.inverse() * c_dv;
    // (I + [½Δθ + Δθ_{k−1}/12 ×]) Δv = Δv_sf^s − Δv_{k−1}×Δθ/12
    let rhs = dv_sf_s - prev.dv_mps.cross(&dtheta) * TWELFTH;
    let dv = solve_i_plus_skew(&(0.5 * dtheta + p12), &rhs);
    integrate_position(k, &e, v_new, 0.0, dt_s);
    k.q_s_n = *q_new;
    prev.dtheta_rad = dtheta;
    prev.dv_mps = dv;
    (dtheta, dv)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::{q_b_n_from_euler, Euler};

    #[test]
    fn series_exp_and_log_match_the_exact_forms() {
        for v in [
            Vector3::new(1e-4, -3e-4, 2e-4),
            Vector3::new(9e-4, 1e-5, -2e-5),
            Vector3::new(0.3, -0.2, 0.1),
        ] {
            let exact = UnitQuaternion::from_scaled_axis(v);
            assert!(quat_exp(&v).angle_to(&exact) < 1e-16);
            assert!((quat_log(&exact) - v).norm() < 1e-18 + 1e-15 * v.norm());
            // The other hemisphere of the double cover gives the same rotation vector.
            let neg = UnitQuaternion::new_unchecked(-exact.into_inner());
            assert!((quat_log(&neg) - v).norm() < 1e-15 * v.norm());
        }
    }

    #[test]
    fn renormalize_is_unit_to_rounding() {
        let q = UnitQuaternion::from_scaled_axis(Vector3::new(0.3, -1.2, 2.0)).into_inner();
        for eps in [0.0, 3e-16, -7e-16, 1e-12, -5e-9, 1e-3] {
            let r = renormalize(q * (1.0 + eps));
            assert!(
                (r.into_inner().norm() - 1.0).abs() < 3e-16,
                "eps {eps}: |q| − 1 = {:e}",
                r.into_inner().norm() - 1.0
            );
            assert!(r.angle_to(&UnitQuaternion::new_unchecked(q)) < 1e-15);
        }
    }

    #[test]
    fn closed_form_inverse_is_exact() {
        let a = Vector3::new(0.1, -0.3, 0.2);
        let b = Vector3::new(1.0, 2.0, -0.5);
        let x = solve_i_plus_skew(&a, &b);
        assert!((x + a.cross(&x) - b).norm() < 1e-15);
    }

    #[test]
    fn update_undoes_invert_for_a_tumbling_accelerating_body() {
        let dt = 0.005;
        let mut truth = Kinematics {
            lat_rad: 0.5,
            lon_rad: 2.0,
            h_m: 10.0,
            v_eb_n: Vector3::new(3.0, 4.0, 0.1),
            q_s_n: q_b_n_from_euler(&Euler {
                roll_rad: 0.1,
                pitch_rad: 0.05,
                heading_rad: 1.0,
            }),
        };
        let mut ins = truth;
        let (mut pt, mut pi) = (Increments::default(), Increments::default());
        let (mut mt, mut mi) = (LatMemo::default(), LatMemo::default());
        for k in 1..=20_000 {
            let t = k as f64 * dt;
            let e = Euler {
                roll_rad: 0.1 + 0.2 * (t).sin(),
                pitch_rad: 0.05 * (0.7 * t).cos(),
                heading_rad: 1.0 + 0.3 * t,
            };
            let v = Vector3::new(3.0 + (0.1 * t).sin(), 4.0, 0.1 * (0.5 * t).cos());
            let (dth, dv) = invert(&mut truth, &mut pt, &v, &q_b_n_from_euler(&e), dt, &mut mt);
            update(
                &mut ins,
                &mut pi,
                &dth,
                &dv,
                &Corrections::default(),
                dt,
                &mut mi,
            );
        }
        assert!((ins.v_eb_n - truth.v_eb_n).norm() < 1e-9);
        assert!(ins.q_s_n.angle_to(&truth.q_s_n) < 1e-11);
        assert!((ins.lat_rad - truth.lat_rad).abs() < 1e-13);
    }
}
