//! Fidelity at low IMU rates (docs/validation.md#fidelity-at-low-imu-rates): a stationary, rotating
//! (16-position), 24-h run with constant gyro bias 0.01°/h and accelerometer
//! bias 100 µg on every axis, damping and resets off. The RMS difference of
//! φ_E, φ_N, φ_U and of the north/east position errors between a low rate and
//! 200 Hz, relative to the 200-Hz RMS of each, must stay below 0.03 % at 10 Hz.
//!
//! With the Earth terms at the start of each interval this was 0.10 % at
//! 10 Hz (east); with them at the middle (src/mechanization.rs) it is about
//! 0.0006 %. The figures for 5, 20 and 50 Hz, the rates of the Monte Carlo
//! campaigns, are printed (`cargo test --release --test low_rate -- --nocapture`)
//! and quoted in BENCHMARKS.md.

mod common;
use common::{quiet_config, run_stationary};
use drins::turntable::Scheme;
use drins::SimConfig;

fn config(rate_hz: f64) -> SimConfig {
    let mut c = quiet_config(rate_hz);
    c.turntable.scheme = Scheme::DualAxis16;
    c.gyro.bias_deg_per_h = [0.01; 3];
    c.accel.bias_ug = [100.0; 3];
    c
}

/// (φ_E, φ_N, φ_U, north, east) every 60 s over 24 h.
fn series(rate_hz: f64) -> Vec<[f64; 5]> {
    let mut out = Vec::new();
    run_stationary(&config(rate_hz), 24.0, 60.0, |sim| {
        let e = sim.errors();
        out.push([e.phi_n.x, e.phi_n.y, e.phi_n.z, e.north_m, e.east_m]);
    });
    out
}

/// The worst relative RMS difference over the five quantities.
fn worst_relative_difference(hi: &[[f64; 5]], lo: &[[f64; 5]], rate_hz: f64) -> f64 {
    assert_eq!(hi.len(), lo.len());
    let names = ["phi_E", "phi_N", "phi_U", "north", "east"];
    let mut worst = 0.0f64;
    for (k, name) in names.iter().enumerate() {
        let rms = |f: &dyn Fn(&[f64; 5], &[f64; 5]) -> f64| {
            (hi.iter().zip(lo).map(|(h, l)| f(h, l).powi(2)).sum::<f64>() / hi.len() as f64).sqrt()
        };
        let rel = rms(&|h, l| h[k] - l[k]) / rms(&|h, _| h[k]);
        worst = worst.max(rel);
        eprintln!(
            "{rate_hz:>4} Hz {name:>5}: RMS difference to 200 Hz {:.5} %",
            100.0 * rel
        );
    }
    worst
}

#[test]
fn ten_hz_is_within_0_03_percent_rms_of_200_hz() {
    let hi = series(200.0);
    for rate in [5.0, 10.0, 20.0, 50.0] {
        let worst = worst_relative_difference(&hi, &series(rate), rate);
        if rate == 10.0 {
            assert!(
                worst < 3e-4,
                "10 Hz: worst relative RMS difference {:.4} %",
                100.0 * worst
            );
        }
    }
}
