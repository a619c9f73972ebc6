//! Rotation modulation: the 16-position scheme averages out constant sensor
//! biases (docs/validation.md#rotation-modulation), and a locked table does not (negative control).

mod common;
use common::*;
use drins::turntable::Scheme;

/// IMU rate of these 72-h runs. The ideal increments are exact at any rate
/// and the bias effects do not depend on it; 50 Hz still samples the 10°/s
/// rotations at 0.2° per tick.
const RATE_HZ: f64 = 50.0;

fn max_radial_72h(scheme: Scheme) -> f64 {
    let mut cfg = quiet_config(RATE_HZ);
    cfg.turntable.scheme = scheme;
    cfg.gyro.bias_deg_per_h = [0.005; 3];
    cfg.accel.bias_ug = [100.0; 3];
    let mut max: f64 = 0.0;
    run_stationary(&cfg, 72.0, 600.0, |s| max = max.max(s.errors().radial_m));
    max
}

#[test]
fn sixteen_position_scheme_reduces_bias_errors_tenfold() {
    let locked = max_radial_72h(Scheme::None);
    let rotating = max_radial_72h(Scheme::DualAxis16);
    eprintln!("72-h max radial error: locked {locked:.0} m, dual_axis_16 {rotating:.1} m");
    assert!(
        locked > 1000.0,
        "the locked table must show the bias error ({locked} m)"
    );
    assert!(
        rotating * 10.0 < locked,
        "dual_axis_16 {rotating} m vs locked {locked} m"
    );
}
