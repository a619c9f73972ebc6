//! Attitude conventions and conversions (docs/conventions.md#vehicle-attitude).
//!
//! - n: East-North-Up; b: Right-Forward-Up.
//! - Heading ψ clockwise from true north, pitch θ nose-up positive, roll γ
//!   right-side-down positive: C_b^n = R_z(−ψ) · R_x(θ) · R_y(γ).
//! - A quaternion `q_b_n` maps b-frame vectors to n: v^n = q_b_n * v^b.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use std::f64::consts::{PI, TAU};

/// Vehicle attitude as Euler angles (rad): roll γ, pitch θ, heading ψ.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Euler {
    pub roll_rad: f64,
    pub pitch_rad: f64,
    pub heading_rad: f64,
}

/// Rotation about x by `a` (rad).
#[inline]
pub fn rot_x(a: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::x_axis(), a)
}
/// Rotation about y by `a` (rad).
#[inline]
pub fn rot_y(a: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::y_axis(), a)
}
/// Rotation about z by `a` (rad).
#[inline]
pub fn rot_z(a: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a)
}

/// Spacing of the anchors of [`sin_cos`] (rad): 2⁻⁷, so k·h is exact.
const ANCHOR_SCALE: f64 = 128.0;
/// Entries of the per-thread anchor memo (a power of two).
const MEMO_SIZE: usize = 64;

#[derive(Debug, Clone, Copy)]
struct Anchor {
    k: i64,
    s: f64,
    c: f64,
}

thread_local! {
    /// Per-thread memo of exact sin/cos at the anchors k·2⁻⁷. It only caches
    /// values of a pure function, so results never depend on its contents.
    static ANCHORS: [std::cell::Cell<Anchor>; MEMO_SIZE] =
        const { [const { std::cell::Cell::new(Anchor { k: i64::MIN, s: 0.0, c: 1.0 }) }; MEMO_SIZE] };
}

/// (sin a, cos a) for the hot loop, without a libm call on most calls.
///
/// a = k·h + δ with h = 2⁻⁷ and k = trunc(a/h), so |δ| < 2⁻⁷ and δ is exact.
/// sin/cos of the anchor k·h come from `f64::sin_cos` (memoized per thread),
/// those of δ from their Taylor series through δ⁷ and δ⁸: the first omitted
/// terms are δ⁹/9! < 3e-25 and δ¹⁰/10! < 3e-28, so the result is the exact
/// value up to the rounding of a few operations (≤ 2 ulp, checked by a test
/// against `f64::sin_cos`). It is a pure function of `a`: the memo never
/// changes a result, so runs stay bit-identical across threads and restarts.
/// Arguments with |a| ≥ 1e6 and non-finite ones go to `f64::sin_cos`.
#[inline(always)]
pub fn sin_cos(a: f64) -> (f64, f64) {
    if !(a.abs() < 1.0e6) {
        return a.sin_cos();
    }
    // |a·128| < 1.3e8: the saturating cast truncates exactly, as an unchecked one would.
    let k = (a * ANCHOR_SCALE) as i64;
    let (s0, c0) = ANCHORS.with(|m| {
        let cell = &m[(k as usize) & (MEMO_SIZE - 1)];
        let mut e = cell.get();
        let r = e.get(k);
        cell.set(e);
        r
    });
    from_anchor(a, k, s0, c0)
}

impl Anchor {
    /// The exact (sin, cos) at anchor k·2⁻⁷, from this entry or computed into it.
    #[inline(always)]
    fn get(&mut self, k: i64) -> (f64, f64) {
        if self.k != k {
            let (s, c) = (k as f64 * (1.0 / ANCHOR_SCALE)).sin_cos();
            *self = Anchor { k, s, c };
        }
        (self.s, self.c)
    }
}

/// sin/cos of a = k·h + δ from those of the anchor k·h (Taylor in δ).
#[inline(always)]
fn from_anchor(a: f64, k: i64, s0: f64, c0: f64) -> (f64, f64) {
    let d = a - k as f64 * (1.0 / ANCHOR_SCALE);
    let d2 = d * d;
    let sd = d + d * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0)));
    let cd = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
    (s0 * cd + c0 * sd, c0 * cd - s0 * sd)
}

/// [`sin_cos`] with a one-entry anchor memo owned by the caller instead of
/// the per-thread one: for an angle that moves slowly (an Euler angle of the
/// internal truth tick after tick) the anchor is nearly always the last one,
/// and the memo is a field, not a thread-local lookup. The same pure function
/// of `a` as [`sin_cos`], bit for bit (a test checks it).
#[derive(Debug, Clone, Copy)]
pub struct SinCosMemo(Anchor);

impl Default for SinCosMemo {
    fn default() -> Self {
        SinCosMemo(Anchor {
            k: i64::MIN,
            s: 0.0,
            c: 1.0,
        })
    }
}

impl SinCosMemo {
    /// (sin a, cos a), identical to [`sin_cos`]`(a)`.
    #[inline(always)]
    pub fn sin_cos(&mut self, a: f64) -> (f64, f64) {
        if !(a.abs() < 1.0e6) {
            return a.sin_cos();
        }
        let k = (a * ANCHOR_SCALE) as i64;
        let (s0, c0) = self.0.get(k);
        from_anchor(a, k, s0, c0)
    }
}

/// C_b^n from Euler angles: R_z(−ψ) R_x(θ) R_y(γ), as a quaternion.
#[inline(always)]
pub fn q_b_n_from_euler(e: &Euler) -> UnitQuaternion<f64> {
    q_b_n_from_half_angles(
        sin_cos(-0.5 * e.heading_rad),
        sin_cos(0.5 * e.pitch_rad),
        sin_cos(0.5 * e.roll_rad),
    )
}

/// [`q_b_n_from_euler`] with the caller's anchor memos for heading, pitch and
/// roll (in that order): the same quaternion bit for bit, without the
/// per-thread memo (the internal truth evaluates it every IMU tick).
#[inline(always)]
pub fn q_b_n_from_euler_memo(e: &Euler, memo: &mut [SinCosMemo; 3]) -> UnitQuaternion<f64> {
    q_b_n_from_half_angles(
        memo[0].sin_cos(-0.5 * e.heading_rad),
        memo[1].sin_cos(0.5 * e.pitch_rad),
        memo[2].sin_cos(0.5 * e.roll_rad),
    )
}

/// The closed-form product of the three half-angle quaternions (faster than
/// three generic multiplications; identical to rot_z(−ψ)*rot_x(θ)*rot_y(γ)),
/// from (sin, cos) of −ψ/2, θ/2 and γ/2.
#[inline(always)]
fn q_b_n_from_half_angles(
    (sz, cz): (f64, f64),
    (sx, cx): (f64, f64),
    (sy, cy): (f64, f64),
) -> UnitQuaternion<f64> {
    // qz*qx = (cz cx, cz sx, sz sx, sz cx) in (w, i, j, k)
    let (w1, x1, y1, z1) = (cz * cx, cz * sx, sz * sx, sz * cx);
    // (w1 + x1 i + y1 j + z1 k) * (cy + sy j)
    let w = w1 * cy - y1 * sy;
    let x = x1 * cy - z1 * sy;
    let y = w1 * sy + y1 * cy;
    let z = z1 * cy + x1 * sy;
    UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(w, x, y, z))
}

/// Euler angles from C_b^n; heading in [0, 2π).
pub fn euler_from_q_b_n(q: &UnitQuaternion<f64>) -> Euler {
    euler_from_c_b_n(&q.to_rotation_matrix().into_inner())
}

/// Euler angles from the DCM C_b^n; heading in [0, 2π).
pub fn euler_from_c_b_n(c: &Matrix3<f64>) -> Euler {
    // Forward axis y_b in n: [sin ψ cos θ, cos ψ cos θ, sin θ].
    let pitch_rad = c[(2, 1)].clamp(-1.0, 1.0).asin();
    let mut heading_rad = c[(0, 1)].atan2(c[(1, 1)]);
    if heading_rad < 0.0 {
        heading_rad += TAU;
    }
    if heading_rad >= TAU {
        heading_rad -= TAU;
    }
    // Third row: [−cos θ sin γ, sin θ, cos θ cos γ].
    let roll_rad = (-c[(2, 0)]).atan2(c[(2, 2)]);
    Euler {
        roll_rad,
        pitch_rad,
        heading_rad,
    }
}

/// Gimbal rotation C_s^b = R_y(outer) · R_z(inner) (inner = azimuth gimbal
/// about z_s, outer = roll gimbal about the vehicle forward axis y_b).
#[inline(always)]
pub fn q_s_b_from_gimbals(inner_rad: f64, outer_rad: f64) -> UnitQuaternion<f64> {
    let (sy, cy) = sin_cos(0.5 * outer_rad);
    let (sz, cz) = sin_cos(0.5 * inner_rad);
    // (cy + sy j)(cz + sz k) = cy cz + cy sz k + sy cz j + sy sz (j k = i)
    UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(
        cy * cz,
        sy * sz,
        sy * cz,
        cy * sz,
    ))
}

/// Wraps an angle to (−π, π].
#[inline]
pub fn wrap_pi(a: f64) -> f64 {
    let mut x = (a + PI).rem_euclid(TAU) - PI;
    if x <= -PI {
        x += TAU;
    }
    x
}

/// Skew-symmetric matrix [v×].
#[inline]
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_closed_form_matches_product() {
        let e = Euler {
            roll_rad: 0.3,
            pitch_rad: -0.2,
            heading_rad: 2.1,
        };
        let q1 = q_b_n_from_euler(&e);
        let q2 = rot_z(-e.heading_rad) * rot_x(e.pitch_rad) * rot_y(e.roll_rad);
        assert!(q1.angle_to(&q2) < 1e-14);
        let back = euler_from_q_b_n(&q1);
        assert!((back.roll_rad - e.roll_rad).abs() < 1e-12);
        assert!((back.pitch_rad - e.pitch_rad).abs() < 1e-12);
        assert!((back.heading_rad - e.heading_rad).abs() < 1e-12);
    }

    #[test]
    fn conventions_forward_right_up() {
        // Heading 90° → forward axis points East.
        let q = q_b_n_from_euler(&Euler {
            roll_rad: 0.0,
            pitch_rad: 0.0,
            heading_rad: PI / 2.0,
        });
        let fwd = q * Vector3::y();
        assert!((fwd - Vector3::x()).norm() < 1e-12);
        // Pitch up → forward axis gains an Up component.
        let q = q_b_n_from_euler(&Euler {
            roll_rad: 0.0,
            pitch_rad: 0.1,
            heading_rad: 0.0,
        });
        assert!((q * Vector3::y()).z > 0.0);
        // Roll positive → right side down.
        let q = q_b_n_from_euler(&Euler {
            roll_rad: 0.1,
            pitch_rad: 0.0,
            heading_rad: 0.0,
        });
        assert!((q * Vector3::x()).z < 0.0);
    }

    #[test]
    fn memo_sin_cos_matches_libm_to_two_ulp() {
        // Dense sweep over several anchors, anchor edges, signs, large unwrapped
        // headings and tiny angles; relative error vs f64::sin_cos ≤ 2 ulp
        // (absolute 4.5e-16 near zeros of sin/cos).
        let mut worst: f64 = 0.0;
        let mut check = |a: f64| {
            let (s, c) = sin_cos(a);
            let (s1, c1) = a.sin_cos();
            for (x, y) in [(s, s1), (c, c1)] {
                let err = (x - y).abs() / y.abs().max(0.5);
                worst = worst.max(err);
            }
            // Pure function: a second call (memo hit) gives the same bits.
            assert_eq!(sin_cos(a), (s, c));
        };
        for i in -200_000..200_000 {
            check(i as f64 * 1.37e-4 + 1e-9);
        }
        for k in -300..300 {
            let edge = k as f64 / 128.0;
            for d in [0.0, 1e-300, 1e-17, -1e-17, 1e-12, 7.8e-3, -7.8e-3] {
                check(edge + d);
            }
        }
        for a in [
            1e-20,
            -3e-9,
            12345.678,
            -98765.4321,
            999_999.0,
            2.0e6,
            1e300,
        ] {
            check(a);
        }
        assert!(worst < 2.0 * f64::EPSILON, "worst relative error {worst:e}");
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }

    #[test]
    fn caller_memo_gives_the_same_bits_as_the_thread_memo() {
        // A slowly moving angle (mostly memo hits), jumps across anchors and
        // back (misses), large and non-finite arguments.
        let mut memo = SinCosMemo::default();
        let mut angles: Vec<f64> = (0..50_000).map(|i| 0.3 + i as f64 * 3.1e-6).collect();
        angles.extend((0..5_000).map(|i| ((i * 7919) % 1000) as f64 * 0.013 - 6.0));
        angles.extend([1e-300, -0.0, 999_999.0, 2.0e6, f64::NAN, f64::INFINITY]);
        for a in angles {
            let (s, c) = memo.sin_cos(a);
            let (s1, c1) = sin_cos(a);
            assert!(
                s.to_bits() == s1.to_bits() && c.to_bits() == c1.to_bits()
                    || a.is_nan()
                    || a.is_infinite(),
                "{a}"
            );
        }
        let mut m3 = [SinCosMemo::default(); 3];
        for i in 0..10_000 {
            let t = i as f64 * 0.01;
            let e = Euler {
                roll_rad: 0.1 * t.sin(),
                pitch_rad: 0.05 * (0.3 * t).cos(),
                heading_rad: 1.0 + 0.2 * t,
            };
            let (a, b) = (q_b_n_from_euler_memo(&e, &mut m3), q_b_n_from_euler(&e));
            assert_eq!(a.coords.map(f64::to_bits), b.coords.map(f64::to_bits));
        }
    }

    #[test]
    fn gimbal_closed_form_matches_product() {
        let q1 = q_s_b_from_gimbals(1.1, -0.7);
        let q2 = rot_y(-0.7) * rot_z(1.1);
        assert!(q1.angle_to(&q2) < 1e-14);
    }
}
