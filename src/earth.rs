//! WGS-84 Earth model: radii of curvature, normal gravity with height, Earth
//! rate and transport rate, all in the ENU navigation frame.

use nalgebra::Vector3;

/// WGS-84 semi-major axis (m).
pub const A_M: f64 = 6_378_137.0;
/// WGS-84 flattening.
pub const F: f64 = 1.0 / 298.257_223_563;
/// First eccentricity squared.
pub const E2: f64 = F * (2.0 - F);
/// Earth rotation rate Ω (rad/s), WGS-84.
pub const OMEGA_IE_RAD_S: f64 = 7.292_115e-5;
/// Normal gravity at the equator (m/s²), WGS-84 Somigliana.
const GAMMA_E: f64 = 9.780_325_335_9;
/// Somigliana constant k.
const SOMIGLIANA_K: f64 = 0.001_931_852_652_41;
/// m = ω²a²b/GM for WGS-84.
const M_RATIO: f64 = 0.003_449_786_506_84;

/// Earth quantities evaluated once at a point (latitude, height) and a velocity.
///
/// Everything the mechanization needs from the Earth model in one tick is
/// computed here once: sin/cos of latitude through the memoized
/// [`crate::attitude::sin_cos`], one square root and four divisions (the
/// reciprocals are kept so the position update multiplies instead of dividing).
#[derive(Debug, Clone, Copy)]
pub struct EarthAt {
    pub sin_lat: f64,
    pub cos_lat: f64,
    /// Meridian radius of curvature R_M (m).
    pub r_m_m: f64,
    /// Prime-vertical radius of curvature R_N (m).
    pub r_n_m: f64,
    /// Normal gravity magnitude at height (m/s²), positive.
    pub g_mps2: f64,
    /// ω_ie^n = [0, Ω cos L, Ω sin L].
    pub omega_ie_n: Vector3<f64>,
    /// ω_en^n = [−v_N/(R_M+h), v_E/(R_N+h), v_E tan L/(R_N+h)].
    pub omega_en_n: Vector3<f64>,
    /// 1/(R_M + h) (1/m).
    pub inv_rm_h: f64,
    /// 1/((R_N + h) cos L) (1/m).
    pub inv_rn_h_cos: f64,
}

impl EarthAt {
    /// Evaluates the Earth model at latitude `lat_rad`, height `h_m` for
    /// ground velocity `v_eb_n` (ENU, m/s).
    #[inline]
    pub fn new(lat_rad: f64, h_m: f64, v_eb_n: &Vector3<f64>) -> Self {
        let (sin_lat, cos_lat) = crate::attitude::sin_cos(lat_rad);
        let s2 = sin_lat * sin_lat;
        // Same formulas as `radii` and `gravity`, sharing 1/√(1 − e² sin²L).
        let w2 = 1.0 - E2 * s2;
        let inv_w = 1.0 / w2.sqrt();
        let r_n_m = A_M * inv_w;
        let r_m_m = r_n_m * (1.0 - E2) * (inv_w * inv_w);
        let g0 = GAMMA_E * (1.0 + SOMIGLIANA_K * s2) * inv_w;
        let g_mps2 = g0 * (1.0 - 2.0 / A_M * (1.0 + F + M_RATIO - 2.0 * F * s2) * h_m + 3.0 * h_m * h_m / (A_M * A_M));
        let omega_ie_n = Vector3::new(0.0, OMEGA_IE_RAD_S * cos_lat, OMEGA_IE_RAD_S * sin_lat);
        let inv_rm_h = 1.0 / (r_m_m + h_m);
        let inv_rn_h = 1.0 / (r_n_m + h_m);
        let inv_rn_h_cos = 1.0 / ((r_n_m + h_m) * cos_lat);
        let omega_en_n = Vector3::new(-v_eb_n.y * inv_rm_h, v_eb_n.x * inv_rn_h, v_eb_n.x * sin_lat * inv_rn_h_cos);
        EarthAt { sin_lat, cos_lat, r_m_m, r_n_m, g_mps2, omega_ie_n, omega_en_n, inv_rm_h, inv_rn_h_cos }
    }

    /// ω_in^n = ω_ie^n + ω_en^n.
    #[inline]
    pub fn omega_in_n(&self) -> Vector3<f64> {
        self.omega_ie_n + self.omega_en_n
    }

    /// Schuler angular frequency ω_s = √(g/R), R = √(R_M R_N) (rad/s).
    #[inline]
    pub fn schuler_rad_s(&self) -> f64 {
        (self.g_mps2 / (self.r_m_m * self.r_n_m).sqrt()).sqrt()
    }
}

/// Meridian and prime-vertical radii of curvature (R_M, R_N) in metres.
#[inline]
pub fn radii(sin_lat: f64) -> (f64, f64) {
    let w2 = 1.0 - E2 * sin_lat * sin_lat;
    let w = w2.sqrt();
    let r_n = A_M / w;
    let r_m = r_n * (1.0 - E2) / w2;
    (r_m, r_n)
}

/// WGS-84 normal gravity (Somigliana) with the second-order height correction
/// (NIMA TR8350.2 eq. 4-3), m/s², positive magnitude.
#[inline]
pub fn gravity(sin_lat: f64, h_m: f64) -> f64 {
    let s2 = sin_lat * sin_lat;
    let g0 = GAMMA_E * (1.0 + SOMIGLIANA_K * s2) / (1.0 - E2 * s2).sqrt();
    g0 * (1.0 - 2.0 / A_M * (1.0 + F + M_RATIO - 2.0 * F * s2) * h_m + 3.0 * h_m * h_m / (A_M * A_M))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radii_at_equator_and_pole() {
        let (rm, rn) = radii(0.0);
        assert!((rn - A_M).abs() < 1e-6);
        assert!((rm - A_M * (1.0 - E2)).abs() < 1e-6);
        let (rm, rn) = radii(1.0);
        assert!((rm - rn).abs() < 1e-6, "at the pole R_M = R_N");
    }

    #[test]
    fn gravity_known_values() {
        // Somigliana values: 9.7803253359 at the equator, 9.8321849379 at the poles.
        assert!((gravity(0.0, 0.0) - 9.780_325_335_9).abs() < 1e-9);
        assert!((gravity(1.0, 0.0) - 9.832_184_937_9).abs() < 1e-7);
        // Free-air gradient ≈ −3.086e-6 s⁻² near the surface.
        let grad = (gravity(0.5, 100.0) - gravity(0.5, 0.0)) / 100.0;
        assert!((grad + 3.086e-6).abs() < 0.01e-6, "gradient {grad}");
    }

    #[test]
    fn earth_at_matches_the_reference_formulas() {
        // EarthAt shares one square root and uses reciprocals; it must agree
        // with radii()/gravity() and the direct quotients to rounding.
        let v = Vector3::new(12.0, -7.0, 0.3);
        for i in -89..=89 {
            let lat = (i as f64 + 0.37) * 0.0174;
            for h in [-50.0, 0.0, 30.0, 8000.0] {
                let e = EarthAt::new(lat, h, &v);
                let (s, c) = lat.sin_cos();
                let (rm, rn) = radii(s);
                let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
                assert!(rel(e.r_m_m, rm) < 1e-15 && rel(e.r_n_m, rn) < 1e-15, "radii at {lat}");
                assert!(rel(e.g_mps2, gravity(s, h)) < 1e-15, "gravity at {lat}");
                assert!(rel(e.omega_en_n.x, -v.y / (rm + h)) < 1e-15);
                assert!(rel(e.omega_en_n.y, v.x / (rn + h)) < 1e-15);
                assert!(rel(e.omega_en_n.z, v.x * s / (c * (rn + h))) < 1e-14);
                assert!(rel(e.inv_rn_h_cos, 1.0 / ((rn + h) * c)) < 1e-14);
            }
        }
    }

    #[test]
    fn schuler_period_about_84_minutes() {
        let e = EarthAt::new(30.3947f64.to_radians(), 0.0, &Vector3::zeros());
        let t_min = 2.0 * std::f64::consts::PI / e.schuler_rad_s() / 60.0;
        assert!(t_min > 84.0 && t_min < 84.8, "{t_min}");
    }
}
