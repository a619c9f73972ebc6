//! The vertical channel's modes (`damping.vertical_mode`, docs/model.md
//! "Vertical channel"; docs/validation.md): with a vertical accelerometer
//! bias `hold` leaves the horizontal errors exactly as without it, `loop`
//! couples its steady vertical-velocity error into the east channel through
//! Earth rate by the closed form, `free` diverges at the computed divergence
//! time and warns once. The error-free round trip of every mode is in
//! tests/round_trip.rs.

mod common;
use common::*;
use drins::config::VerticalMode;
use drins::covariance::analyse;
use drins::earth::{radii, EarthAt, OMEGA_IE_RAD_S};
use drins::reset::ResetMethod;
use drins::units::{DEG, HOUR_S, UG};
use drins::{Scenario, SimConfig};
use nalgebra::Vector3;

/// Error-free, table locked (sensor z = up), damping on, a fixed bias of
/// `bias_ug` on the vertical accelerometer, 10 Hz.
fn vertical_bias(mode: VerticalMode, bias_ug: f64, tau_s: f64) -> SimConfig {
    let mut c = quiet_config(10.0);
    c.damping.enabled = true;
    c.damping.vertical_mode = mode;
    c.damping.vertical_time_constant_s = tau_s;
    c.accel.bias_ug = [0.0, 0.0, bias_ug];
    c
}

/// (time h, east m, north m, up m, v_up m/s) every 10 min over `hours`.
fn errors(cfg: &SimConfig, hours: f64) -> Vec<[f64; 5]> {
    let mut out = Vec::new();
    run_stationary(cfg, hours, 600.0, |s| {
        let e = s.errors();
        out.push([s.time_s() / HOUR_S, e.east_m, e.north_m, e.up_m, e.dv_n.z]);
    });
    out
}

/// The horizontal errors with a horizontal error source (an east
/// accelerometer bias and a level gyro bias: 100 m-class errors), with and
/// without a vertical accelerometer bias: `hold` gives the same horizontal
/// errors to rounding, its vertical errors are one tick's drift.
#[test]
fn hold_makes_the_horizontal_errors_independent_of_a_vertical_bias() {
    for bias_z in [100.0, 1000.0] {
        let without = errors(&vertical_bias(VerticalMode::Hold, 0.0, 100.0), 24.0);
        let with = errors(&vertical_bias(VerticalMode::Hold, bias_z, 100.0), 24.0);
        let dt = 0.1;
        for (a, b) in without.iter().zip(&with) {
            assert_eq!((a[1], a[2]), (0.0, 0.0), "error-free horizontal: {a:?}");
            assert!(
                (b[1] - a[1]).abs() < 1e-9 && (b[2] - a[2]).abs() < 1e-9,
                "bias {bias_z} µg at {} h: east {} vs {}, north {} vs {}",
                a[0],
                b[1],
                a[1],
                b[2],
                a[2]
            );
            // One tick of free drift since the hold: b·Δt, b·Δt²/2.
            let b_mps2 = bias_z * UG;
            assert!(b[4].abs() <= 1.001 * b_mps2 * dt, "v_up {}", b[4]);
            assert!(
                b[3].abs() <= 0.501 * b_mps2 * dt * dt + 1e-12,
                "up {}",
                b[3]
            );
        }
    }
    // With horizontal errors of their own (tilt and azimuth from a level
    // gyro bias, an east accelerometer bias), the vertical bias still adds
    // nothing but the tilt leak φ × b_z: below 1e-3 of the errors.
    let mut base = vertical_bias(VerticalMode::Hold, 0.0, 100.0);
    base.gyro.bias_deg_per_h = [0.003, 0.0, 0.0];
    base.accel.bias_ug = [50.0, 0.0, 0.0];
    let mut biased = base.clone();
    biased.accel.bias_ug[2] = 100.0;
    let (a, b) = (errors(&base, 24.0), errors(&biased, 24.0));
    let peak = a.iter().map(|r| r[1].hypot(r[2])).fold(0.0, f64::max);
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x[1] - y[1]).hypot(x[2] - y[2]))
        .fold(0.0, f64::max);
    eprintln!("hold, horizontal errors {peak:.1} m: the vertical bias moves them by {worst:.2e} m");
    assert!(peak > 100.0 && worst < 1e-3 * peak, "{worst} vs {peak}");
}

/// The loop's steady state with a vertical accelerometer bias b
/// (docs/model.md, "Vertical channel"): δh = bτ², δv_U = 2bτ, and in the
/// east channel the Coriolis term −2Ω cos L·δv_U acts as an east
/// accelerometer bias, so δE = −(R_N/g)·2Ω cos L·2bτ (ψ stays 0: no gyro
/// error); δN = 0. The covariance analysis's mean gives the same.
#[test]
fn loop_couples_the_vertical_bias_into_east_through_earth_rate() {
    let lat = WUHAN_LAT_DEG * DEG;
    let e = EarthAt::new(lat, 0.0, &Vector3::zeros());
    let r_n = radii(lat).r_n;
    for (tau, bias_ug) in [(10.0, 100.0), (100.0, 100.0), (100.0, 20.0)] {
        let b = bias_ug * UG;
        let rows = errors(&vertical_bias(VerticalMode::Loop, bias_ug, tau), 24.0);
        let dv_up = 2.0 * b * tau;
        let east = -(r_n / e.g_mps2) * 2.0 * OMEGA_IE_RAD_S * lat.cos() * dv_up;
        // The Schuler transient is damped (ζ = 0.707) after 12 h.
        let late: Vec<&[f64; 5]> = rows.iter().filter(|r| r[0] >= 12.0).collect();
        let mean = |i: usize| late.iter().map(|r| r[i]).sum::<f64>() / late.len() as f64;
        eprintln!(
            "loop τ = {tau} s, b = {bias_ug} µg: δv_U {:.5} m/s (2bτ {dv_up:.5}), δh {:.4} m (bτ² {:.4}), δE {:.4} m (closed form {east:.4}), δN {:.2e} m",
            mean(4),
            mean(3),
            b * tau * tau,
            mean(1),
            mean(2)
        );
        assert!((mean(4) / dv_up - 1.0).abs() < 2e-3, "δv_U {}", mean(4));
        assert!(
            (mean(3) / (b * tau * tau) - 1.0).abs() < 2e-3,
            "δh {}",
            mean(3)
        );
        assert!(
            (mean(1) / east - 1.0).abs() < 5e-3,
            "δE {} vs {east}",
            mean(1)
        );
        assert!(mean(2).abs() < 1e-3 * east.abs(), "δN {}", mean(2));
        for r in &late {
            assert!(
                (r[1] / east - 1.0).abs() < 0.01,
                "δE at {} h: {}",
                r[0],
                r[1]
            );
        }
        // The covariance analysis, as the simulator.
        let mut s = Scenario {
            sim: vertical_bias(VerticalMode::Loop, bias_ug, tau),
            ..Scenario::default()
        };
        s.run.duration_h = 24.0;
        s.run.output_interval_s = 3600.0;
        let cov = analyse(&s, &[ResetMethod::None]).unwrap().remove(0).1;
        let last = cov.last().unwrap();
        assert!(
            (last.mean_east_m / east - 1.0).abs() < 5e-3,
            "covariance δE {} vs {east}",
            last.mean_east_m
        );
        s.sim.damping.vertical_mode = VerticalMode::Hold;
        let held = analyse(&s, &[ResetMethod::None]).unwrap().remove(0).1;
        assert!(held
            .iter()
            .all(|r| r.mean_east_m == 0.0 && r.mean_north_m == 0.0));
    }
}

/// `free`: with a fixed vertical bias b the height error is
/// (b/ω_v²)(cosh ω_v t − 1), ω_v² = 2g/R; it reaches 100 m at the
/// divergence time of the configuration (within 2 %), and an error-free IMU
/// (its rounding, the g·2⁻⁵² floor) within 10 %. The warning is raised once,
/// by the call that passes that time; never in `loop` or `hold`.
#[test]
fn free_diverges_at_the_divergence_time_and_warns_once() {
    for (bias_ug, tol) in [(100.0, 0.02), (0.0, 0.10)] {
        let cfg = vertical_bias(VerticalMode::Free, bias_ug, 100.0);
        let si = cfg.si().unwrap();
        let t_div = drins::sim::vertical_divergence_time_s(&si, WUHAN_LAT_DEG * DEG, 0.0);
        let mut reached = None;
        let mut warnings = Vec::new();
        let mut last_t = 0.0;
        let hours = (1.5 * t_div / 5.0).floor() * 5.0 / HOUR_S;
        let sim = run_stationary(&cfg, hours, 5.0, |s| {
            if reached.is_none() && s.errors().up_m.abs() >= drins::sim::VERTICAL_DIVERGENCE_M {
                reached = Some(s.time_s());
            }
            if let Some(w) = s.vertical_warning(last_t) {
                warnings.push((s.time_s(), w));
            }
            last_t = s.time_s();
        });
        let reached = reached.expect("the free channel reaches 100 m");
        eprintln!(
            "free, b = {bias_ug} µg: divergence time {t_div:.0} s, 100 m reached at {reached:.0} s"
        );
        assert!((reached / t_div - 1.0).abs() < tol, "{reached} vs {t_div}");
        assert_eq!(sim.vertical_divergence_time_s(), Some(t_div));
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        assert!(warnings[0].0 >= t_div && warnings[0].0 < t_div + 5.0);
        assert!(warnings[0].1.contains("damping.vertical_mode = free"));
    }
    for mode in [VerticalMode::Loop, VerticalMode::Hold] {
        let sim = run_stationary(&vertical_bias(mode, 100.0, 100.0), 6.0, 3600.0, |_| {});
        assert_eq!(sim.vertical_divergence_time_s(), None);
        assert_eq!(sim.vertical_warning(0.0), None);
    }
}

/// The divergence time grows with the logarithm of 1/b and falls with the
/// accelerometer noise; the scale factors act on g.
#[test]
fn the_divergence_time_follows_the_configuration() {
    let t = |f: &dyn Fn(&mut SimConfig)| {
        let mut c = SimConfig::error_free();
        c.damping.vertical_mode = VerticalMode::Free;
        f(&mut c);
        drins::sim::vertical_divergence_time_s(&c.si().unwrap(), 0.5, 0.0)
    };
    let w = (2.0 * 9.79 / drins::earth::A_M).sqrt();
    // 10× a small bias: ln 10 / ω_v earlier (cosh x ≈ e^x/2 far out).
    let small = t(&|c| c.accel.bias_ug = [0.0, 0.0, 0.001]);
    let ten = t(&|c| c.accel.bias_ug = [0.0, 0.0, 0.01]);
    assert!(((small - ten) * w / 10f64.ln() - 1.0).abs() < 0.01);
    let b100 = t(&|c| c.accel.bias_ug = [0.0, 0.0, 100.0]);
    let noisy = t(&|c| {
        c.accel.bias_ug = [0.0, 0.0, 100.0];
        c.accel.vrw_ug_per_sqrt_hz = 500.0;
    });
    assert!(noisy < b100);
    let sigma = t(&|c| c.accel.bias_sigma_ug = 100.0);
    assert!((sigma - b100).abs() < 1e-6 * b100);
    let scale = t(&|c| c.accel.scale_factor_ppm = [0.0, 0.0, 100.0]);
    // 100 ppm of g ≈ 100 µg.
    assert!((scale / b100 - 1.0).abs() < 0.01, "{scale} vs {b100}");
    let ideal = t(&|_| {});
    assert!(ideal > 4.0 * HOUR_S && ideal < 4.5 * HOUR_S, "{ideal}");
}
