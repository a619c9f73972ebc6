//! The Kalman "optimum reset" (Bona & Smay 1966): the filter on ψ^{s'} of the
//! [`crate::reset`] docs, one update per fix, and that update as the linear map
//! the covariance analysis applies.

use super::{KalmanSi, Meas, ResetContext};
use crate::earth::OMEGA_IE_RAD_S;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Kalman filter state on ψ^{s'} (rad): all of it evolves.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Kalman {
    /// Time of the last update (s); 0 before the first.
    pub t_s: f64,
    /// The estimate x̂ of ψ^{s'} after the last reset (rad).
    pub x: Vector3<f64>,
    /// Its covariance (rad²): in n until the first update, then in s'.
    pub p: Matrix3<f64>,
}

impl Kalman {
    /// The filter at the start of a run: x = 0, P from the configured 1σ
    /// (given in n; rotated into s' at the first fix).
    pub(crate) fn new(cfg: &KalmanSi) -> Self {
        let az = cfg.initial_azimuth_sigma_rad;
        let lv = cfg.initial_level_sigma_rad;
        Kalman {
            t_s: 0.0,
            x: Vector3::zeros(),
            p: Matrix3::from_diagonal(&Vector3::new(lv * lv, lv * lv, az * az)),
        }
    }

    /// One fix: predict to the fix time, update with the measured (δL, δλ),
    /// reset the filter's position and azimuth; returns the φ̂_U to apply.
    /// `resets`: the resets before this fix (at the first, the initial P is
    /// rotated into s'). For a given P the map (x, δL, δλ) → (x⁺, φ̂_U) is
    /// linear (the gain and P⁺ do not depend on the measurement):
    /// [`linear_fix`](Self::linear_fix).
    pub(crate) fn fix(&mut self, ctx: &ResetContext, resets: u32, meas: Meas) -> f64 {
        let first = resets == 0 && self.t_s == 0.0;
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

    /// The update at a fix at `t_s`, latitude `lat_rad`, as a linear map: the
    /// coefficients of φ̂_U and of x⁺ on the inputs (x̂₁, x̂₂, x̂₃, δL, δλ),
    /// read off by updating copies of the filter on unit inputs. Advances
    /// this filter's P and time as [`fix`](Self::fix) would (its x̂ is left
    /// at 0: the caller holds it).
    pub(crate) fn linear_fix(
        &mut self,
        ctx: &ResetContext,
        resets: u32,
        t_s: f64,
        lat_rad: f64,
    ) -> KalmanMap {
        let meas = |dlat_rad: f64, dlon_rad: f64| Meas {
            t_s,
            dlat_rad,
            dlon_rad,
            lat_rad,
        };
        let mut map = KalmanMap {
            phi_u: [0.0; 5],
            x: [[0.0; 3]; 5],
        };
        for j in 0..5 {
            let mut k = self.clone();
            k.x = Vector3::zeros();
            let (mut dl, mut dn) = (0.0, 0.0);
            match j {
                0..=2 => k.x[j] = 1.0,
                3 => dl = 1.0,
                _ => dn = 1.0,
            }
            map.phi_u[j] = k.fix(ctx, resets, meas(dl, dn));
            map.x[j] = k.x.into();
        }
        self.x = Vector3::zeros();
        self.fix(ctx, resets, meas(0.0, 0.0));
        map
    }

    /// 1σ of the azimuth error in n (rad).
    pub(crate) fn azimuth_sigma_rad(&self, lat: f64) -> f64 {
        let c = c_n_s(lat);
        let p_n = c.transpose() * self.p * c;
        p_n[(2, 2)].max(0.0).sqrt()
    }
}

/// One Kalman update as a linear map on (x̂₁, x̂₂, x̂₃, δL, δλ): column j is the
/// response to a unit j-th input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KalmanMap {
    /// Coefficients of φ̂_U.
    pub(crate) phi_u: [f64; 5],
    /// x⁺ per input.
    pub(crate) x: [[f64; 3]; 5],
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
