//! Position-fix resets on the §4.3 scenario (Figs 7–9): conventional vs TPR.

mod common;
use drins::reset::ResetMethod;
use drins::runner::run;
use drins::units::{ARCMIN, HOUR_S};
use drins::{Scenario, Simulator};

fn scenario(method: ResetMethod, noise: bool) -> Scenario {
    let mut s = Scenario::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/stationary_tpr/scenario.toml")).unwrap();
    s.sim.reset.method = method;
    // 50 Hz: at rest the ideal increments are exact at any rate and the
    // root-PSD noise statistics do not depend on it.
    s.sim.imu_rate_hz = 50.0;
    if !noise {
        s.sim.gyro.arw_deg_per_sqrt_h = 0.0;
        s.sim.accel.vrw_ug_per_sqrt_hz = 0.0;
        s.sim.turntable.encoder_noise_arcsec = 0.0;
    }
    s
}

struct Outcome {
    phi_up_before_t2: f64,
    phi_up_after_t2: f64,
    max_radial_after_t2: f64,
    estimate: Option<f64>,
    resets: u32,
}

fn outcome(s: &Scenario) -> Outcome {
    let t2 = s.sim.reset.fix_times_h[1] * HOUR_S;
    let (mut before, mut after, mut max_r) = (0.0, None, 0.0f64);
    let (sim, _) = run(
        s,
        |sim: &Simulator| {
            let t = sim.time_s();
            let e = sim.errors();
            if (t - (t2 - 60.0)).abs() < 1.0 {
                before = e.phi_n.z;
            }
            if t >= t2 && after.is_none() {
                after = Some(e.phi_n.z);
            }
            if t >= t2 && t <= t2 + 51.0 * HOUR_S {
                max_r = max_r.max(e.radial_m);
            }
        },
        |_| {},
    )
    .unwrap();
    Outcome {
        phi_up_before_t2: before,
        phi_up_after_t2: after.unwrap(),
        max_radial_after_t2: max_r,
        estimate: sim.reset_state().azimuth_estimate_rad,
        resets: sim.reset_state().count,
    }
}

#[test]
fn noise_free_tpr_beats_conventional() {
    let (conv, tpr) = std::thread::scope(|sc| {
        let a = sc.spawn(|| outcome(&scenario(ResetMethod::Conventional, false)));
        let b = sc.spawn(|| outcome(&scenario(ResetMethod::Tpr, false)));
        (a.join().unwrap(), b.join().unwrap())
    });
    eprintln!(
        "conventional: |phi_U| after t2 {:.4}', max radial 51 h {:.1} m; TPR: {:.4}', {:.1} m; estimate {:.4}' vs true {:.4}'",
        conv.phi_up_after_t2.abs() / ARCMIN,
        conv.max_radial_after_t2,
        tpr.phi_up_after_t2.abs() / ARCMIN,
        tpr.max_radial_after_t2,
        tpr.estimate.unwrap_or(f64::NAN) / ARCMIN,
        tpr.phi_up_before_t2 / ARCMIN
    );
    assert_eq!((conv.resets, tpr.resets), (2, 2));
    assert!(tpr.phi_up_after_t2.abs() * 3.0 <= conv.phi_up_after_t2.abs(), "residual azimuth: TPR {} vs conventional {}", tpr.phi_up_after_t2, conv.phi_up_after_t2);
    assert!(tpr.max_radial_after_t2 * 2.5 <= conv.max_radial_after_t2, "radial: TPR {} vs conventional {}", tpr.max_radial_after_t2, conv.max_radial_after_t2);
    // The estimate matches the true φ_U(t₂) (just before the correction) within 25 %.
    let est = tpr.estimate.expect("TPR made an estimate");
    assert!((est - tpr.phi_up_before_t2).abs() < 0.25 * tpr.phi_up_before_t2.abs(), "estimate {est} vs true {}", tpr.phi_up_before_t2);
}

#[test]
fn conventional_reset_zeroes_position_and_keeps_attitude() {
    let mut s = scenario(ResetMethod::Conventional, false);
    s.sim.reset.fix_times_h = vec![];
    s.run.duration_h = 3.0;
    let (mut sim, _) = run(&s, |_| {}, |_| {}).unwrap();
    let before = sim.errors();
    let q_before = sim.ins_kinematics().q_s_n;
    assert!(before.radial_m > 1.0, "there must be a position error to reset ({} m)", before.radial_m);
    let t = sim.truth_kinematics();
    let (lat, lon) = (t.lat_rad, t.lon_rad);
    sim.apply_fix(lat, lon).unwrap();
    let after = sim.errors();
    assert!(after.radial_m < 1e-6, "position error after reset {}", after.radial_m);
    assert_eq!(sim.ins_kinematics().q_s_n, q_before, "attitude matrix kept");
    assert!((after.phi_n - before.phi_n).norm() < 1e-15, "φ unchanged");
    // ψ jumps by the old δθ: ψ⁺ = ψ⁻ + δθ⁻.
    assert!((after.psi_n - (before.psi_n + before.dtheta_n)).norm() < 1e-12);
    assert_eq!(sim.reset_state().count, 1);
}

#[test]
fn resets_never_produce_nan_and_bad_fixes_are_named() {
    let mut s = scenario(ResetMethod::Tpr, true);
    s.sim.reset.fix_times_h = vec![];
    s.run.duration_h = 0.5;
    let (mut sim, _) = run(&s, |_| {}, |_| {}).unwrap();
    let m = sim.apply_fix(f64::NAN, 0.0).unwrap_err().to_string();
    assert!(m.contains("fix.latitude") && m.contains("NaN"), "{m}");
    let m = sim.apply_fix(0.5, f64::INFINITY).unwrap_err().to_string();
    assert!(m.contains("fix.longitude") && m.contains("inf"), "{m}");
    let t = *sim.truth_kinematics();
    sim.apply_fix(t.lat_rad, t.lon_rad).unwrap();
    // A second fix 6 minutes later: sin ΩΔ ≈ 0.03 — rejected, not divided by.
    sim.advance_to(&drins::TruthSample { t_s: sim.time_s() + 360.0, ..drins::TruthSample::stationary(0.0, t.lat_rad, t.lon_rad, 0.0, drins::attitude::Euler { roll_rad: 0.0, pitch_rad: 0.0, heading_rad: 0.0 }) }).unwrap();
    let m = sim.apply_fix(t.lat_rad, t.lon_rad).unwrap_err().to_string();
    assert!(m.contains("sin ΩΔ") && m.contains("0.100 h"), "{m}");
    let e = sim.errors();
    assert!(e.phi_n.iter().all(|x| x.is_finite()) && e.radial_m.is_finite());
}
