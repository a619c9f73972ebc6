//! Closed-form error behaviour of the full mechanization, stationary at Wuhan,
//! turntable locked, no damping, one error at a time (docs/validation.md#closed-forms-of-the-error-dynamics).
//!
//! The IMU rate is 20 Hz here: for a vehicle at rest with a locked table the
//! ideal increments are exact at any rate, and the error dynamics (hours) do
//! not depend on it, so 20 Hz proves the same facts ten times faster.

mod common;
use common::*;
use drins::earth::{EarthAt, OMEGA_IE_RAD_S};
use drins::units::*;
use nalgebra::Vector3;

const RATE_HZ: f64 = 20.0;

fn lat() -> f64 {
    WUHAN_LAT_DEG * DEG
}

/// One sidereal day, the period of the psi-angle dynamics ψ̇ = −ω_ie × ψ (eq 14).
fn sidereal_day_s() -> f64 {
    2.0 * std::f64::consts::PI / OMEGA_IE_RAD_S
}

#[test]
fn north_and_up_gyro_biases_give_longitude_drift() {
    // ψ̇ = −ω_ie × ψ − ε (eq 1, at rest): the part of ε along the Earth axis,
    // ε_N cos L + ε_U sin L, accumulates in ψ; the perpendicular part rotates
    // with the Earth and returns to zero after each sidereal day. With level
    // errors ≈ 0, eq (22) turns the axial ψ into longitude error:
    // δλ(t) = (ε_N cos L + ε_U sin L)·t at whole sidereal days, plus a Schuler
    // ripple of amplitude ≈ ε/ω_s (0.5 % of the drift at 2 days).
    for (axis, name) in [(1usize, "north"), (2usize, "up")] {
        let eps = 0.01 * DEG_PER_H;
        let mut cfg = quiet_config(RATE_HZ);
        // Sensor frame = vehicle frame = ENU at heading 0 with the table locked.
        cfg.gyro.bias_deg_per_h[axis] = 0.01;
        let t_end = 2.0 * sidereal_day_s();
        let sim = run_stationary(&cfg, t_end / HOUR_S, t_end, |_| {});
        let rate = sim.errors().dlon_rad / sim.time_s();
        let expected = if axis == 1 {
            eps * lat().cos()
        } else {
            eps * lat().sin()
        };
        assert!(
            (rate - expected).abs() / expected < 0.02,
            "{name}: δλ/t = {rate:e}, expected {expected:e}"
        );
        // Negative control: the same run without the bias stays put.
    }
    let sim = run_stationary(&quiet_config(RATE_HZ), 48.0, 48.0 * HOUR_S, |_| {});
    assert!(
        sim.errors().radial_m < 1e-3,
        "error-free drift {}",
        sim.errors().radial_m
    );
}

#[test]
fn east_gyro_bias_gives_the_azimuth_closed_form() {
    // ψ̇ = −ω_ie × ψ − ε with ε = [ε_E, 0, 0]: φ_U(t) = −(ε_E/(Ω cos L))(1 − cos Ωt).
    let eps = 0.01 * DEG_PER_H;
    let mut cfg = quiet_config(RATE_HZ);
    cfg.gyro.bias_deg_per_h[0] = 0.01;
    let mut worst: f64 = 0.0;
    let peak = 2.0 * eps / (OMEGA_IE_RAD_S * lat().cos());
    run_stationary(&cfg, 24.0, 1800.0, |s| {
        let t = s.time_s();
        let expected = -(eps / (OMEGA_IE_RAD_S * lat().cos())) * (1.0 - (OMEGA_IE_RAD_S * t).cos());
        worst = worst.max((s.errors().phi_n.z - expected).abs());
    });
    assert!(
        worst / peak < 0.05,
        "worst deviation {:.2} % of the 12-h peak {:.3}'",
        100.0 * worst / peak,
        peak / ARCMIN
    );
}

/// Times of the local minima of a sampled signal, refined by a parabola.
fn minima(t: &[f64], y: &[f64]) -> Vec<f64> {
    (1..y.len() - 1)
        .filter(|&i| y[i] < y[i - 1] && y[i] <= y[i + 1])
        .map(|i| {
            let (a, b, c) = (y[i - 1], y[i], y[i + 1]);
            t[i] + 0.5 * (a - c) / (a - 2.0 * b + c) * (t[i] - t[i - 1])
        })
        .collect()
}

/// The Schuler period from the minima of |δv_h|², spaced T/2. The north
/// component alone would be biased by the Foucault rotation of the
/// oscillation plane (Ω sin L ≈ 7.7°/h): with a forcing fixed in n the
/// velocity error is ∝ e^{−iΩ sin L·t}(sin ω_s t + i(Ω sin L/ω_s) cos ω_s t),
/// whose magnitude has its minima exactly at multiples of T/2.
fn schuler_check(
    cfg: drins::SimConfig,
    east: bool,
    period_range_min: (f64, f64),
    expected_swing_m: Option<f64>,
) {
    let (mut t, mut v2, mut y) = (Vec::new(), Vec::new(), Vec::new());
    run_stationary(&cfg, 6.0, 10.0, |s| {
        let e = s.errors();
        t.push(s.time_s());
        v2.push(e.dv_n.x * e.dv_n.x + e.dv_n.y * e.dv_n.y);
        y.push(if east { e.east_m } else { e.north_m });
    });
    let z = minima(&t, &v2);
    assert!(z.len() >= 6, "need Schuler minima, got {}", z.len());
    let period_min = 2.0 * (z[z.len() - 1] - z[0]) / (z.len() - 1) as f64 / 60.0;
    assert!(
        period_min >= period_range_min.0 && period_min <= period_range_min.1,
        "Schuler period {period_min:.3} min, expected {period_range_min:?}"
    );
    if let Some(swing) = expected_swing_m {
        // First swing (t < 1 h), before the Foucault rotation moves it east.
        let first: Vec<f64> = t
            .iter()
            .zip(&y)
            .filter(|(t, _)| **t < 3600.0)
            .map(|p| *p.1)
            .collect();
        let max = first.iter().cloned().fold(f64::MIN, f64::max);
        let min = first.iter().cloned().fold(f64::MAX, f64::min);
        assert!(
            ((max - min) - swing).abs() / swing < 0.03,
            "swing {:.1} m, expected 2R∇/g = {swing:.1} m",
            max - min
        );
    }
}

/// 2π√(R/g) in minutes.
fn schuler_min(r_m: f64, g: f64) -> f64 {
    2.0 * std::f64::consts::PI * (r_m / g).sqrt() / 60.0
}

#[test]
fn accel_bias_gives_schuler_period_and_swing() {
    // An east accel bias drives the east channel, whose restoring radius is
    // R_N: 2π√(R_N/g) = 84.55 min at Wuhan (the mean-radius value is 84.45).
    let mut cfg = quiet_config(RATE_HZ);
    cfg.accel.bias_ug[0] = 100.0;
    let e = EarthAt::new(lat(), 0.0, &Vector3::zeros());
    let r = (e.r_m_m * e.r_n_m).sqrt();
    schuler_check(
        cfg,
        true,
        (84.4, 84.6),
        Some(2.0 * r * 100.0 * UG / e.g_mps2),
    );
}

#[test]
fn north_channel_schuler_period_follows_the_meridian_radius() {
    // A north accel bias drives the north channel: 2π√(R_M/g) = 84.34 min at
    // Wuhan — outside the mean-radius range 84.4–84.6 by design of the Earth model.
    let mut cfg = quiet_config(RATE_HZ);
    cfg.accel.bias_ug[1] = 100.0;
    let e = EarthAt::new(lat(), 0.0, &Vector3::zeros());
    let t = schuler_min(e.r_m_m, e.g_mps2);
    schuler_check(
        cfg,
        false,
        (t * 0.999, t * 1.001),
        Some(2.0 * e.r_m_m * 100.0 * UG / e.g_mps2),
    );
}

#[test]
fn initial_tilt_gives_schuler_period() {
    let mut cfg = quiet_config(RATE_HZ);
    cfg.align.error_north_arcmin = 1.0;
    schuler_check(cfg, true, (84.4, 84.6), None);
}
