//! Strapdown mechanization in the ENU frame at the IMU rate, and its exact
//! inverse (the ideal IMU).
//!
//! One tick k−1 → k with gyro increment Δθ_k and velocity increment Δv_k in s
//! (Savage 1998; Titterton & Weston ch. 11; PSINS `insupdate`):
//!
//! - Earth terms at the lower rate of [`EARTH_INTERVAL_S`] (Savage's
//!   multi-rate structure: coning and sculling at the IMU rate, the
//!   navigation-frame terms slower): ω_ie^n, ω_en^n, ω_in^n = ω_ie^n + ω_en^n,
//!   g^n − (2ω_ie^n + ω_en^n)×v and the inverse radii are evaluated once per
//!   Earth interval of N = ⌊0.05 s/Δt⌋ ≥ 1 ticks and held for its ticks
//!   (q(ω_in^n Δt) is formed each tick from the held ω_in^n), at the
//!   interval's middle: L, h, v extrapolated from the
//!   states at the start of this interval and of the previous one
//!   (x_mid = 3/2·x_j − 1/2·x_{j−1}; at the first tick and after a reset, x_j).
//!   Up to 20 Hz, N = 1 and this is the per-tick scheme with the terms at k−½.
//!   Evaluating them at k−1 instead delays the Schuler feedback by Δt/2, which
//!   at 10 Hz changed a 24-h run by 0.1 % RMS against 200 Hz
//!   (tests/low_rate.rs); the held terms keep the 200-Hz run within
//!   about 1e-8 (RMS, relative) of the per-tick one on a rotating stationary
//!   body with biases over 12 h, where dropping the extrapolation to the
//!   interval's middle makes it 4e-2 (test
//!   `held_earth_terms_navigate_as_per_tick_ones`).
//! - Velocity: Δv_sf^s = Δv + ½ Δθ×Δv + (Δθ_{k−1}×Δv + Δv_{k−1}×Δθ)/12
//!   (rotation + two-sample sculling); Δv_sf^n = (I − ½[ω_in^n×]Δt) C_s^n Δv_sf^s;
//!   v_k = v + Δv_sf^n + (g^n − (2ω_ie^n + ω_en^n)×v + a_damp)Δt.
//! - Position: trapezoidal in v, radii of the Earth interval: L += v̄_N/(R_M+h)Δt,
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

/// Length of the Earth interval (s): the navigation-frame terms are updated
/// at 20 Hz (every tick at IMU rates up to 20 Hz). The terms change by parts
/// in 10⁹ over 0.05 s on a land vehicle or ship; the round trip stays exact
/// because the ideal IMU ([`invert`]) holds them the same way.
pub const EARTH_INTERVAL_S: f64 = 0.05;

/// The ticks of one Earth interval at tick length `dt_s`: ⌊[`EARTH_INTERVAL_S`]/Δt⌋, at least 1.
pub fn earth_interval_ticks(dt_s: f64) -> u32 {
    (EARTH_INTERVAL_S / dt_s + 1e-9).floor().clamp(1.0, 1.0e6) as u32
}

/// The navigation-frame terms of one Earth interval, held for its ticks.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EarthTerms {
    /// ω_in^n = ω_ie^n + ω_en^n (rad/s).
    pub omega_in_n: Vector3<f64>,
    /// g^n − (2ω_ie^n + ω_en^n) × v (m/s²).
    pub accel_n: Vector3<f64>,
    /// 1/(R_M + h) (1/m).
    pub inv_rm_h: f64,
    /// 1/((R_N + h) cos L) (1/m).
    pub inv_rn_h_cos: f64,
}

/// The previous tick's increments (for coning and sculling) and the Earth
/// terms in force with the state they were extrapolated from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Increments {
    pub dtheta_rad: Vector3<f64>,
    pub dv_mps: Vector3<f64>,
    /// The state at the start of the current Earth interval (`None` at the
    /// start and after a reset).
    pub node: Option<EarthNode>,
    /// The Earth terms of the current interval (zero before the first tick;
    /// not kept when every tick starts an interval).
    pub earth: EarthTerms,
    /// Ticks of the current interval still to run (0: the next tick starts a new one).
    pub earth_ticks_left: u32,
    /// Ticks per Earth interval ([`earth_interval_ticks`] of the tick length).
    pub earth_interval_ticks: u32,
}

impl Increments {
    /// Zero increments, no Earth terms yet, Earth intervals for tick length `dt_s`.
    pub fn new(dt_s: f64) -> Self {
        Increments {
            dtheta_rad: Vector3::zeros(),
            dv_mps: Vector3::zeros(),
            node: None,
            earth: EarthTerms {
                omega_in_n: Vector3::zeros(),
                accel_n: Vector3::zeros(),
                inv_rm_h: 0.0,
                inv_rn_h_cos: 0.0,
            },
            earth_ticks_left: 0,
            earth_interval_ticks: earth_interval_ticks(dt_s),
        }
    }

    /// After a jump of the state (a reset): the next tick starts a new Earth
    /// interval from the new state instead of extrapolating across the jump.
    pub fn restart_earth(&mut self) {
        self.node = None;
        self.earth_ticks_left = 0;
    }

    /// Every number it holds (for finiteness checks of restored state).
    pub fn values(&self) -> impl Iterator<Item = &f64> {
        let node = self
            .node
            .iter()
            .flat_map(|n| [&n.lat_rad, &n.h_m].into_iter().chain(n.v_eb_n.iter()));
        let e = &self.earth;
        let earth = e
            .omega_in_n
            .iter()
            .chain(e.accel_n.iter())
            .chain([&e.inv_rm_h, &e.inv_rn_h_cos]);
        self.dtheta_rad
            .iter()
            .chain(self.dv_mps.iter())
            .chain(node)
            .chain(earth)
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

/// The Earth terms for the tick that starts at state `k`: those of the
/// current Earth interval, or, at its start, evaluated at the middle of a new
/// one (see the module documentation).
#[inline(always)]
fn earth_terms(k: &Kinematics, prev: &mut Increments, memo: &mut LatMemo) -> EarthTerms {
    if prev.earth_interval_ticks == 1 {
        // Every tick starts an interval (IMU rates up to 20 Hz): nothing to hold.
        return evaluate_earth(k, prev, memo);
    }
    if prev.earth_ticks_left == 0 {
        prev.earth = evaluate_earth_held(k, prev, memo);
        prev.earth_ticks_left = prev.earth_interval_ticks;
    }
    prev.earth_ticks_left -= 1;
    prev.earth
}

/// [`evaluate_earth`] out of line, for the first tick of a held interval.
#[cold]
#[inline(never)]
fn evaluate_earth_held(k: &Kinematics, prev: &mut Increments, memo: &mut LatMemo) -> EarthTerms {
    evaluate_earth(k, prev, memo)
}

/// The Earth terms at the middle of an interval that starts at state `k`.
#[inline(always)]
fn evaluate_earth(k: &Kinematics, prev: &mut Increments, memo: &mut LatMemo) -> EarthTerms {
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
    EarthTerms {
        omega_in_n: w_in,
        accel_n: Vector3::new(0.0, 0.0, -e.g_mps2) - w.cross(&v),
        inv_rm_h: e.inv_rm_h,
        inv_rn_h_cos: e.inv_rn_h_cos,
    }
}

#[inline]
fn integrate_position(
    k: &mut Kinematics,
    e: &EarthTerms,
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
    let e = earth_terms(k, prev, memo);
    let (w_in, a) = (e.omega_in_n, e.accel_n);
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
    let e = earth_terms(k, prev, memo);
    let (w_in, a) = (e.omega_in_n, e.accel_n);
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
        let (mut pt, mut pi) = (Increments::new(dt), Increments::new(dt));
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

    /// A stationary body turning about a tilted axis at 6°/s, 200 Hz, gyro
    /// bias 0.01°/h and accelerometer bias 100 µg on every axis, free
    /// inertial for 12 h: the truth and the INS both with the Earth terms held
    /// over the 0.05-s Earth interval (10 ticks), against both evaluating them
    /// every tick. The attitude and north/east position errors, every 60 s,
    /// agree to 1e-6 of their RMS (measured: 1.0e-8; without the extrapolation
    /// to the interval's middle, 3.8e-2).
    #[test]
    fn held_earth_terms_navigate_as_per_tick_ones() {
        let dt = 0.005;
        let axis = nalgebra::Unit::new_normalize(Vector3::new(0.2, -0.3, 0.93));
        let rate = 6f64.to_radians();
        let q0 = q_b_n_from_euler(&Euler {
            roll_rad: 0.01,
            pitch_rad: -0.02,
            heading_rad: 0.3,
        });
        let gyro_bias = Vector3::repeat(0.01f64.to_radians() / 3600.0 * dt);
        let accel_bias = Vector3::repeat(100e-6 * 9.8 * dt);
        let run = |ticks_per_interval: u32| {
            let start = Kinematics {
                lat_rad: 30.5f64.to_radians(),
                lon_rad: 114.3f64.to_radians(),
                h_m: 20.0,
                v_eb_n: Vector3::zeros(),
                q_s_n: q0,
            };
            let (mut truth, mut ins) = (start, start);
            let (mut pt, mut pi) = (Increments::new(dt), Increments::new(dt));
            assert_eq!(pt.earth_interval_ticks, 10);
            pt.earth_interval_ticks = ticks_per_interval;
            pi.earth_interval_ticks = ticks_per_interval;
            let (mut mt, mut mi) = (LatMemo::default(), LatMemo::default());
            let mut out = Vec::new();
            for k in 1..=(12 * 3600 * 200) {
                let turn = UnitQuaternion::from_axis_angle(&axis, rate * k as f64 * dt);
                let (dth, dv) = invert(
                    &mut truth,
                    &mut pt,
                    &Vector3::zeros(),
                    &(q0 * turn),
                    dt,
                    &mut mt,
                );
                update(
                    &mut ins,
                    &mut pi,
                    &(dth + gyro_bias),
                    &(dv + accel_bias),
                    &Corrections::default(),
                    dt,
                    &mut mi,
                );
                if k % 12_000 == 0 {
                    let phi = quat_log(&(truth.q_s_n * ins.q_s_n.inverse()));
                    let north = (ins.lat_rad - truth.lat_rad) * 6.37e6;
                    let east = (ins.lon_rad - truth.lon_rad) * 6.37e6 * truth.lat_rad.cos();
                    out.push([phi.x, phi.y, phi.z, north, east]);
                }
            }
            out
        };
        let (held, per_tick) = (run(10), run(1));
        for (j, name) in ["phi_E", "phi_N", "phi_U", "north", "east"]
            .iter()
            .enumerate()
        {
            let rms = |f: &dyn Fn(usize) -> f64| {
                ((0..held.len()).map(|i| f(i).powi(2)).sum::<f64>() / held.len() as f64).sqrt()
            };
            let rel = rms(&|i| held[i][j] - per_tick[i][j]) / rms(&|i| per_tick[i][j]);
            eprintln!(
                "{name}: RMS difference held vs per tick {:.2e} %",
                100.0 * rel
            );
            assert!(rel < 1e-6, "{name}: {rel:e}");
            assert!(rms(&|i| per_tick[i][j]) > 0.0);
        }
    }
}
