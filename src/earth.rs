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
/// computed here once. The latitude terms (sin L, cos L, R_M, R_N, γ₀) come
/// from a memo (the caller's [`LatMemo`]) of exact values at anchors 2⁻²² rad apart plus a
/// short Taylor step (no libm call, square root or division on most ticks);
/// then three divisions, whose reciprocals are kept so the position update
/// multiplies instead of dividing.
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
        Self::new_memo(lat_rad, h_m, v_eb_n, &mut LatMemo::default())
    }

    /// [`new`](Self::new) with the caller's latitude memo: the same numbers
    /// bit for bit, and on most ticks no libm call, square root or division
    /// for the latitude terms (a track moves less than an anchor spacing
    /// between ticks).
    #[inline(always)]
    pub fn new_memo(lat_rad: f64, h_m: f64, v_eb_n: &Vector3<f64>, memo: &mut LatMemo) -> Self {
        let a = LatTerms::at(lat_rad, memo);
        let (sin_lat, cos_lat) = (a.s, a.c);
        let s2 = sin_lat * sin_lat;
        let (r_m_m, r_n_m) = (a.r_m, a.r_n);
        // `gravity`'s height terms with the constant quotients folded (no division).
        let g_mps2 = a.g0
            * (1.0 - (2.0 / A_M) * (1.0 + F + M_RATIO - 2.0 * F * s2) * h_m
                + (3.0 / (A_M * A_M)) * (h_m * h_m));
        let omega_ie_n = Vector3::new(0.0, OMEGA_IE_RAD_S * cos_lat, OMEGA_IE_RAD_S * sin_lat);
        let inv_rm_h = 1.0 / (r_m_m + h_m);
        let inv_rn_h = 1.0 / (r_n_m + h_m);
        let inv_rn_h_cos = 1.0 / ((r_n_m + h_m) * cos_lat);
        let omega_en_n = Vector3::new(
            -v_eb_n.y * inv_rm_h,
            v_eb_n.x * inv_rn_h,
            v_eb_n.x * sin_lat * inv_rn_h_cos,
        );
        EarthAt {
            sin_lat,
            cos_lat,
            r_m_m,
            r_n_m,
            g_mps2,
            omega_ie_n,
            omega_en_n,
            inv_rm_h,
            inv_rn_h_cos,
        }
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

/// Latitude-only terms of the Earth model: sin L, cos L, R_M, R_N and the
/// sea-level normal gravity γ₀(L), with their first derivatives.
#[derive(Debug, Clone, Copy)]
struct LatTerms {
    k: i64,
    s: f64,
    c: f64,
    r_m: f64,
    r_n: f64,
    g0: f64,
    dr_m: f64,
    dr_n: f64,
    dg0: f64,
}

/// Anchor spacing of [`LatTerms::at`]: 2⁻²² rad (≈ 1.5 m of latitude), so k·h is exact.
const LAT_ANCHOR_SCALE: f64 = 4_194_304.0;
/// The exact latitude terms at the last anchor used: a memo of a pure
/// function (the terms at an anchor), so results never depend on what it
/// holds. Each navigation state (the INS, the internal truth) keeps its own.
#[derive(Debug, Clone, Copy)]
pub struct LatMemo(LatTerms);

impl Default for LatMemo {
    fn default() -> Self {
        LatMemo(LatTerms {
            k: i64::MIN,
            s: 0.0,
            c: 1.0,
            r_m: 0.0,
            r_n: 0.0,
            g0: 0.0,
            dr_m: 0.0,
            dr_n: 0.0,
            dg0: 0.0,
        })
    }
}

impl LatTerms {
    /// Exact terms and derivatives at `lat_rad` (libm sin/cos, one sqrt).
    fn exact(k: i64, lat_rad: f64) -> Self {
        let (s, c) = lat_rad.sin_cos();
        let s2 = s * s;
        let w2 = 1.0 - E2 * s2;
        let inv_w = 1.0 / w2.sqrt();
        let r_n = A_M * inv_w;
        let r_m = r_n * (1.0 - E2) * (inv_w * inv_w);
        let g0 = GAMMA_E * (1.0 + SOMIGLIANA_K * s2) * inv_w;
        // d/dL of w⁻¹ is e² s c w⁻³.
        let esc_w2 = E2 * s * c / w2;
        LatTerms {
            k,
            s,
            c,
            r_m,
            r_n,
            g0,
            dr_n: r_n * esc_w2,
            dr_m: 3.0 * r_m * esc_w2,
            dg0: 2.0 * GAMMA_E * SOMIGLIANA_K * s * c * inv_w + g0 * esc_w2,
        }
    }

    /// The terms at `lat_rad` from the exact ones at the anchor k·2⁻²² below it
    /// (|δ| < 2.4e-7 rad): sin/cos to second order in δ (first omitted term
    /// δ³/6 < 2.3e-21), R_M, R_N, γ₀ to first order (omitted ½f''δ² below
    /// 2e-16 relative; checked against `radii`/`gravity` by a test). Non-finite
    /// or out-of-range latitudes are evaluated exactly.
    #[inline(always)]
    fn at(lat_rad: f64, memo: &mut LatMemo) -> Self {
        if !(lat_rad.abs() < 2.0) {
            return Self::exact(0, lat_rad);
        }
        // |lat·2²²| < 8.4e6: the saturating cast truncates exactly, as an unchecked one would.
        let k = (lat_rad * LAT_ANCHOR_SCALE) as i64;
        let d = lat_rad - k as f64 * (1.0 / LAT_ANCHOR_SCALE);
        if memo.0.k != k {
            memo.0 = Self::exact(k, k as f64 * (1.0 / LAT_ANCHOR_SCALE));
        }
        let a = memo.0;
        LatTerms {
            k,
            s: a.s + d * (a.c - 0.5 * a.s * d),
            c: a.c - d * (a.s + 0.5 * a.c * d),
            r_m: a.r_m + a.dr_m * d,
            r_n: a.r_n + a.dr_n * d,
            g0: a.g0 + a.dg0 * d,
            ..a
        }
    }
}

/// The radii of curvature of the WGS-84 ellipsoid at one latitude (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Radii {
    /// Meridian radius R_M (north-south curvature).
    pub r_m: f64,
    /// Prime-vertical radius R_N (east-west curvature).
    pub r_n: f64,
}

impl Radii {
    /// From sin L, for code that has it already (the same numbers as
    /// [`radii`]).
    #[inline]
    pub fn from_sin_lat(sin_lat: f64) -> Self {
        let w2 = 1.0 - E2 * sin_lat * sin_lat;
        let w = w2.sqrt();
        let r_n = A_M / w;
        Radii {
            r_m: r_n * (1.0 - E2) / w2,
            r_n,
        }
    }
}

/// Meridian and prime-vertical radii of curvature at geodetic latitude
/// `lat_rad`.
#[inline]
pub fn radii(lat_rad: f64) -> Radii {
    Radii::from_sin_lat(lat_rad.sin())
}

/// WGS-84 normal gravity (Somigliana) with the second-order height correction
/// (NIMA TR8350.2 eq. 4-3), m/s², positive magnitude.
#[inline]
pub fn gravity(sin_lat: f64, h_m: f64) -> f64 {
    let s2 = sin_lat * sin_lat;
    let g0 = GAMMA_E * (1.0 + SOMIGLIANA_K * s2) / (1.0 - E2 * s2).sqrt();
    g0 * (1.0 - 2.0 / A_M * (1.0 + F + M_RATIO - 2.0 * F * s2) * h_m
        + 3.0 * h_m * h_m / (A_M * A_M))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn radii_at_equator_and_pole() {
        let Radii { r_m: rm, r_n: rn } = radii(0.0);
        assert!((rn - A_M).abs() < 1e-6);
        assert!((rm - A_M * (1.0 - E2)).abs() < 1e-6);
        let Radii { r_m: rm, r_n: rn } = radii(std::f64::consts::FRAC_PI_2);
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
    fn a_kept_latitude_memo_gives_the_same_bits_as_a_fresh_one() {
        // A slow track (hits), jumps (misses) and out-of-range latitudes.
        let mut memo = LatMemo::default();
        let v = Vector3::new(3.0, -2.0, 0.1);
        let lats = (0..20_000)
            .map(|i| 0.53 + i as f64 * 3.7e-9)
            .chain((0..500).map(|i| ((i * 389) % 300) as f64 * 0.01 - 1.5))
            .chain([2.5, -1e-300, 0.53]);
        for lat in lats {
            let (a, b) = (
                EarthAt::new_memo(lat, 20.0, &v, &mut memo),
                EarthAt::new(lat, 20.0, &v),
            );
            let bits = |e: &EarthAt| {
                [
                    e.sin_lat,
                    e.cos_lat,
                    e.r_m_m,
                    e.r_n_m,
                    e.g_mps2,
                    e.inv_rm_h,
                    e.inv_rn_h_cos,
                ]
                .into_iter()
                .chain(e.omega_ie_n.iter().copied())
                .chain(e.omega_en_n.iter().copied())
                .map(f64::to_bits)
                .collect::<Vec<_>>()
            };
            assert_eq!(bits(&a), bits(&b), "latitude {lat}");
        }
    }

    #[test]
    fn earth_at_matches_the_reference_formulas() {
        // EarthAt takes the latitude terms from exact anchors 2⁻²² rad apart plus
        // a Taylor step and uses reciprocals; it must agree with radii()/gravity()
        // and the direct quotients to a few ulp (each side rounds ~3 times).
        let v = Vector3::new(12.0, -7.0, 0.3);
        let lats = (-89..=89)
            .map(|i| (i as f64 + 0.37) * 0.0174)
            .chain((0..2000).map(|i| 0.5 + i as f64 * 1.3e-8))
            .chain([0.0, -0.0, 1.0 / 4_194_304.0, 1.2 - 1e-17]);
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
        let mut worst = [0.0f64; 6];
        for lat in lats {
            for h in [-50.0, 0.0, 30.0, 8000.0] {
                let e = EarthAt::new(lat, h, &v);
                let (s, c) = lat.sin_cos();
                let Radii { r_m: rm, r_n: rn } = radii(lat);
                let errs = [
                    rel(e.r_m_m, rm).max(rel(e.r_n_m, rn)),
                    rel(e.g_mps2, gravity(s, h)),
                    (e.sin_lat - s).abs().max((e.cos_lat - c).abs()),
                    rel(e.omega_en_n.x, -v.y / (rm + h))
                        .max(rel(e.omega_en_n.y, v.x / (rn + h)))
                        .max(rel(e.inv_rm_h, 1.0 / (rm + h))),
                    rel(e.omega_en_n.z, v.x * s / (c * (rn + h))),
                    rel(e.inv_rn_h_cos, 1.0 / ((rn + h) * c)),
                ];
                for (w, x) in worst.iter_mut().zip(errs) {
                    *w = w.max(x);
                }
            }
        }
        let limits = [2.5e-15, 2.5e-15, 3e-16, 3e-15, 1e-14, 1e-14];
        for (k, (w, l)) in worst.iter().zip(limits).enumerate() {
            assert!(
                *w < l,
                "quantity {k}: worst error {w:e} (limit {l:e}); all: {worst:?}"
            );
        }
    }

    #[test]
    fn schuler_period_about_84_minutes() {
        let e = EarthAt::new(30.3947f64.to_radians(), 0.0, &Vector3::zeros());
        let t_min = 2.0 * std::f64::consts::PI / e.schuler_rad_s() / 60.0;
        assert!(t_min > 84.0 && t_min < 84.8, "{t_min}");
    }
}
