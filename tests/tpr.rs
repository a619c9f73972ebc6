//! Position-fix resets on the §4.3 scenario (Figs 7–9): conventional vs TPR.

mod common;
use drins::metrics::{TprMetricsBuilder, PAPER_WINDOW_H};
use drins::reset::ResetMethod;
use drins::runner::run;
use drins::units::ARCMIN;
use drins::{Scenario, Simulator};

fn scenario(method: ResetMethod, noise: bool) -> Scenario {
    let mut s = Scenario::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/stationary_tpr_4_3.toml"
    ))
    .unwrap();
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

/// The figures of [`drins::metrics`] over the paper's 51-h window.
fn outcome(s: &Scenario) -> Outcome {
    let mut m = TprMetricsBuilder::for_fix_times(&s.sim.reset.fix_times_h, &[PAPER_WINDOW_H])
        .expect("two fixes");
    let (sim, _) = run(s, |sim: &Simulator| m.observe(sim), |_| {}).unwrap();
    let m = m.finish(&sim);
    Outcome {
        phi_up_before_t2: m.phi_up_before_t2_rad,
        phi_up_after_t2: m.phi_up_after_t2_rad,
        max_radial_after_t2: m.max_radial_m[0],
        estimate: m.estimate_rad,
        resets: m.resets,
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
    assert!(
        tpr.phi_up_after_t2.abs() * 3.0 <= conv.phi_up_after_t2.abs(),
        "residual azimuth: TPR {} vs conventional {}",
        tpr.phi_up_after_t2,
        conv.phi_up_after_t2
    );
    assert!(
        tpr.max_radial_after_t2 * 2.5 <= conv.max_radial_after_t2,
        "radial: TPR {} vs conventional {}",
        tpr.max_radial_after_t2,
        conv.max_radial_after_t2
    );
    // The estimate matches the true φ_U(t₂) (just before the correction) within 25 %.
    let est = tpr.estimate.expect("TPR made an estimate");
    assert!(
        (est - tpr.phi_up_before_t2).abs() < 0.25 * tpr.phi_up_before_t2.abs(),
        "estimate {est} vs true {}",
        tpr.phi_up_before_t2
    );
}

#[test]
fn conventional_reset_zeroes_position_and_keeps_attitude() {
    let mut s = scenario(ResetMethod::Conventional, false);
    s.sim.reset.fix_times_h = vec![];
    s.run.duration_h = 3.0;
    let (mut sim, _) = run(&s, |_| {}, |_| {}).unwrap();
    let before = sim.errors();
    let q_before = sim.ins_kinematics().q_s_n;
    assert!(
        before.radial_m > 1.0,
        "there must be a position error to reset ({} m)",
        before.radial_m
    );
    let t = sim.truth_kinematics();
    let (lat, lon) = (t.lat_rad, t.lon_rad);
    sim.apply_fix(lat, lon).unwrap();
    let after = sim.errors();
    assert!(
        after.radial_m < 1e-6,
        "position error after reset {}",
        after.radial_m
    );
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
    sim.advance_to(&drins::TruthSample {
        t_s: sim.time_s() + 360.0,
        ..drins::TruthSample::stationary(
            0.0,
            t.lat_rad,
            t.lon_rad,
            0.0,
            drins::attitude::Euler {
                roll_rad: 0.0,
                pitch_rad: 0.0,
                heading_rad: 0.0,
            },
        )
    })
    .unwrap();
    let m = sim.apply_fix(t.lat_rad, t.lon_rad).unwrap_err().to_string();
    assert!(m.contains("sin ΩΔ") && m.contains("0.100 h"), "{m}");
    let e = sim.errors();
    assert!(e.phi_n.iter().all(|x| x.is_finite()) && e.radial_m.is_finite());
}

/// Runs every method on one scenario variant in parallel threads.
fn all_methods(noise: bool, seed: u64) -> Vec<(ResetMethod, Outcome)> {
    let methods = [
        ResetMethod::Conventional,
        ResetMethod::Tpr,
        ResetMethod::TprLag,
        ResetMethod::TprLs,
        ResetMethod::Kalman,
    ];
    let out = drins::montecarlo::run_seeds(&methods.map(|m| m as u64), 0, |k| {
        let mut s = scenario(
            methods.iter().copied().find(|m| *m as u64 == k).unwrap(),
            noise,
        );
        s.sim.seed = seed;
        outcome(&s)
    });
    methods.into_iter().zip(out).collect()
}

#[test]
fn lag_aware_tpr_beats_plain_tpr_noise_free() {
    let res = all_methods(false, 1);
    for (m, o) in &res {
        eprintln!(
            "{:>12}: |phi_U| after t2 {:.5}', max radial 51 h {:7.1} m, estimate {:?}'",
            m.name(),
            o.phi_up_after_t2.abs() / ARCMIN,
            o.max_radial_after_t2,
            o.estimate.map(|e| e / ARCMIN)
        );
    }
    let get = |m: ResetMethod| res.iter().find(|r| r.0 == m).map(|r| &r.1).unwrap();
    let (tpr, lag) = (get(ResetMethod::Tpr), get(ResetMethod::TprLag));
    assert!(
        lag.phi_up_after_t2.abs() * 3.0 <= tpr.phi_up_after_t2.abs(),
        "lag-aware {} vs plain {}",
        lag.phi_up_after_t2,
        tpr.phi_up_after_t2
    );
    // The two-component and Kalman resets are at least as good as plain TPR here.
    for m in [ResetMethod::TprLs, ResetMethod::Kalman] {
        assert!(
            get(m).phi_up_after_t2.abs() <= tpr.phi_up_after_t2.abs(),
            "{} residual {}",
            m.name(),
            get(m).phi_up_after_t2
        );
    }
}

/// The residual azimuth spread just after t₂ over `seeds` (5 Hz, runs cut at
/// t₂ + 6 min), and the σ_U the Kalman reset reports.
fn residual_spreads(seeds: &[u64]) -> (f64, f64, f64) {
    let base = |m: ResetMethod, seed: u64| {
        let mut s = scenario(m, true);
        s.sim.seed = seed;
        s.sim.imu_rate_hz = 5.0;
        s.run.duration_h = s.sim.reset.fix_times_h[1] + 0.1;
        s
    };
    let residuals = |m: ResetMethod| -> Vec<f64> {
        drins::montecarlo::run_seeds(seeds, 0, |seed| outcome(&base(m, seed)).phi_up_after_t2)
    };
    let sd = |r: &[f64]| {
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        (r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (r.len() - 1) as f64).sqrt()
    };
    let sigma = run(&base(ResetMethod::Kalman, 1), |_| {}, |_| {})
        .unwrap()
        .0
        .reset_state()
        .azimuth_sigma_rad
        .expect("Kalman σ");
    (
        sd(&residuals(ResetMethod::Kalman)),
        sd(&residuals(ResetMethod::Tpr)),
        sigma,
    )
}

#[test]
fn kalman_reset_sigma_matches_a_short_monte_carlo() {
    // 48 seeds: the sample standard deviation has a relative standard error of
    // 1/√(2·47) = 10 %, so a 35 % band is 3.4 standard errors.
    let seeds: Vec<u64> = (1..=48).collect();
    let (kal, tpr, sigma) = residual_spreads(&seeds);
    eprintln!(
        "48 seeds: residual phi_U spread Kalman {:.4}', TPR {:.4}'; Kalman σ_U {:.4}'",
        kal / ARCMIN,
        tpr / ARCMIN,
        sigma / ARCMIN
    );
    assert!(
        (sigma - kal).abs() < 0.35 * kal,
        "reported σ {sigma} vs Monte Carlo spread {kal}"
    );
    // The same seeds drive both methods, so the comparison is paired; the
    // filter's residual is not markedly worse than TPR's.
    assert!(kal < 1.1 * tpr, "Kalman residual spread {kal} vs TPR {tpr}");
}

#[test]
#[ignore = "400 runs of 72 h at 5 Hz (minutes on 2 cores): cargo test --release -p drins --test tpr -- --ignored"]
fn kalman_reset_with_gyro_noise_matches_its_covariance_and_is_not_worse_than_tpr() {
    // 200 seeds at 5 Hz (the campaign of examples/reset_comparison): at rest the ideal increments are exact at any rate
    // (the 10°/s flips are integrated exactly by the inverse strapdown) and the
    // root-PSD noise statistics do not depend on the rate.
    let seeds: Vec<u64> = (1..=200).collect();
    let base = |m: ResetMethod, seed: u64| {
        let mut s = scenario(m, true);
        s.sim.seed = seed;
        s.sim.imu_rate_hz = 5.0;
        s
    };
    let run_method =
        |m: ResetMethod| drins::montecarlo::run_seeds(&seeds, 0, |seed| outcome(&base(m, seed)));
    let kal = run_method(ResetMethod::Kalman);
    let tpr = run_method(ResetMethod::Tpr);
    // The filter's covariance does not depend on the data: one short run gives σ.
    let mut s = base(ResetMethod::Kalman, 1);
    s.run.duration_h = 21.1;
    let sigma = run(&s, |_| {}, |_| {})
        .unwrap()
        .0
        .reset_state()
        .azimuth_sigma_rad
        .expect("Kalman σ");
    let med = |v: &[Outcome]| {
        drins::montecarlo::quantile(
            &v.iter().map(|o| o.max_radial_after_t2).collect::<Vec<_>>(),
            0.5,
        )
    };
    let spread = |v: &[Outcome]| {
        let r: Vec<f64> = v.iter().map(|o| o.phi_up_after_t2).collect();
        let mean = r.iter().sum::<f64>() / r.len() as f64;
        (r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (r.len() - 1) as f64).sqrt()
    };
    let (mk, mt) = (med(&kal), med(&tpr));
    let better = kal
        .iter()
        .zip(&tpr)
        .filter(|(k, t)| k.max_radial_after_t2 <= t.max_radial_after_t2)
        .count();
    eprintln!(
        "median max radial 51 h: Kalman {mk:.1} m, TPR {mt:.1} m (Kalman better in {better}/200); residual phi_U spread: Kalman {:.4}', TPR {:.4}'; Kalman σ_U {:.4}'",
        spread(&kal) / ARCMIN,
        spread(&tpr) / ARCMIN,
        sigma / ARCMIN
    );
    // The filter minimises the azimuth error at the reset: its residual spread
    // is not worse than plain TPR's, and neither is the median of the maximum
    // radial error over the next 51 h. That median is dominated by the gyro
    // noise after t₂: the difference is small (−0.6 % at these 200 seeds; at
    // 60 seeds it was +4 %), see examples/reset_comparison/README.md.
    assert!(
        spread(&kal) <= spread(&tpr),
        "Kalman residual spread {} vs TPR {}",
        spread(&kal),
        spread(&tpr)
    );
    assert!(mk <= mt, "Kalman median {mk} m vs TPR {mt} m");
    assert!(
        (sigma - spread(&kal)).abs() < 0.2 * spread(&kal),
        "reported σ {sigma} vs Monte Carlo spread {}",
        spread(&kal)
    );
}
