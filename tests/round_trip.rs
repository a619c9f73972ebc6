//! Round trip: an error-free IMU on a moving, swinging vehicle with the
//! 16-position turntable rotating navigates without error, in every vertical
//! mode (docs/validation.md#round-trip).

mod common;
use common::*;
use drins::config::VerticalMode;
use drins::truth::source::TruthSource;
use drins::units::{ARCSEC, DEG, HOUR_S};
use drins::{SimConfig, Simulator};

fn long_route() -> drins::truth::source::TruthSourceConfig {
    use drins::truth::source::TruthSourceConfig;
    // Repeat the base loop until it lasts longer than the test.
    let TruthSourceConfig::Route(mut r) = moving_route() else {
        unreachable!()
    };
    let base = r.waypoints_deg.clone();
    for _ in 0..32 {
        r.waypoints_deg.extend(base.iter().cloned());
    }
    TruthSourceConfig::Route(r)
}

fn round_trip(damping: bool, hours: f64, vertical: VerticalMode) {
    let mut cfg = SimConfig::error_free();
    cfg.damping.enabled = damping;
    cfg.damping.vertical_mode = vertical;
    let source = TruthSource::new(&long_route()).unwrap();
    if let TruthSource::Route(r) = &source {
        assert!(
            r.duration_s() > hours * HOUR_S,
            "route must last the whole test"
        );
    }
    let mut sim = Simulator::new(&cfg, &source.sample(0.0)).unwrap();
    let (mut max_pos, mut max_att, mut max_track): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut max_speed: f64 = 0.0;
    let mut rotated = false;
    drive(&mut sim, &source, hours, 1.0, |s| {
        let e = s.errors();
        max_pos = max_pos.max(e.radial_m).max(e.up_m.abs());
        max_att = max_att.max(e.phi_n.abs().max());
        max_track = max_track.max(s.tracking_error_m());
        max_speed = max_speed.max(s.truth_kinematics().v_eb_n.norm());
        rotated |= s.gimbals().outer_rad.abs() > 90.0 * DEG;
    });
    eprintln!("round trip (damping {damping}, vertical {}): max position error {max_pos:.3e} m, attitude {:.3e}\", tracking {max_track:.3e} m", vertical.name(), max_att / ARCSEC);
    assert!(
        rotated && max_speed > 10.0,
        "the test must exercise rotation and motion"
    );
    assert!(
        max_pos < 0.01,
        "position error {max_pos} m (damping {damping})"
    );
    assert!(
        max_att < 0.1 * ARCSEC,
        "attitude error {}\" (damping {damping})",
        max_att / ARCSEC
    );
    assert!(max_track < 1e-3, "tracking error {max_track} m");
}

#[test]
fn error_free_imu_navigates_without_error_damping_on() {
    round_trip(true, 24.0, VerticalMode::Loop);
}

#[test]
fn error_free_imu_navigates_without_error_damping_off() {
    round_trip(false, 24.0, VerticalMode::Loop);
}

#[test]
fn error_free_imu_navigates_without_error_vertical_held() {
    round_trip(true, 24.0, VerticalMode::Hold);
}

/// Free inertial: below the error-free IMU's divergence time (≈ 4.2 h,
/// tests/vertical.rs) the rounding has grown e^{t/570 s}: 2 h is ×3·10⁵.
#[test]
fn error_free_imu_navigates_without_error_vertical_free() {
    round_trip(true, 2.0, VerticalMode::Free);
}
