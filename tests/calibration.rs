//! Fixed calibration residuals (scale factor, misalignment of eqs 6–7) through
//! the whole pipeline, against closed forms. Stationary at Wuhan, otherwise
//! error-free, no damping; the turntable makes one turn and then dwells.
//!
//! With Ĉ = (I − [φ×]) C and a gyro error ε^s, the attitude error grows as
//! φ̇ = −C_s^n ε^s. A turn of the inner (azimuth) gimbal by α with z_s up and a
//! scale factor residual S_z gives ε_z = S_z ω_z, so φ_U = −S_z α. A half turn
//! of the outer gimbal (about y_s = north, angle θ from 0 to π) with the
//! misalignment β_zx gives ε_z = −β_zx ω_y about z_s(θ) = (sin θ, 0, cos θ),
//! so φ = β_zx ∫₀^π (sin θ, 0, cos θ) dθ = (2β_zx, 0, 0).

mod common;
use common::{quiet_config, run_stationary};
use drins::earth::OMEGA_IE_RAD_S;
use drins::turntable::{Gimbal, Scheme, StepConfig};
use drins::units::{ARCSEC, PPM};
use drins::SimConfig;

/// One turn of `gimbal` by `angle_deg` at the default 10°/s, then a long dwell.
fn one_turn(cfg: &mut SimConfig, gimbal: Gimbal, angle_deg: f64) {
    cfg.turntable.scheme = Scheme::Custom;
    cfg.turntable.steps = vec![StepConfig {
        gimbal,
        angle_deg,
        rate_deg_per_s: None,
        accel_deg_per_s2: None,
        dwell_s: Some(3600.0),
    }];
}

/// φ (E, N, U) 60 s after the start, when the turn (≈ 37 s) is over and the
/// Schuler loop (84 min) has not yet moved the tilt.
fn phi_after_turn(cfg: &SimConfig) -> [f64; 3] {
    let mut phi = [f64::NAN; 3];
    run_stationary(cfg, 60.0 / 3600.0, 60.0, |sim| {
        let p = sim.errors().phi_n;
        phi = [p.x, p.y, p.z];
    });
    phi
}

#[test]
fn inner_gimbal_turn_with_a_scale_factor_residual_gives_phi_up_minus_s_alpha() {
    let s_z = 100.0; // ppm
    for angle in [360.0, -360.0, 180.0] {
        let mut cfg = quiet_config(100.0);
        cfg.gyro.scale_factor_ppm = [0.0, 0.0, s_z];
        one_turn(&mut cfg, Gimbal::Inner, angle);
        let phi = phi_after_turn(&cfg);
        let want = -s_z * PPM * angle.to_radians(); // signed α
        eprintln!(
            "inner {angle}°: φ_U {:.6e} rad, closed form {want:.6e}",
            phi[2]
        );
        assert!(
            (phi[2] - want).abs() < 0.01 * want.abs(),
            "turn {angle}°: φ_U {} vs {want}",
            phi[2]
        );
        // The scale factor acts about z_s only; the level moves only through
        // the azimuth error crossing the north Earth rate, φ̇_E ≈ φ_U Ω cos L,
        // bounded over the 60 s by |φ_U| Ω cos L · 60 s.
        let cross = want.abs() * OMEGA_IE_RAD_S * (common::WUHAN_LAT_DEG.to_radians()).cos() * 60.0;
        assert!(
            phi[0].abs() < cross && phi[1].abs() < 1e-3 * cross,
            "{phi:?} vs {cross}"
        );
    }
    // Negative control: without the residual the turn leaves no error.
    let mut cfg = quiet_config(100.0);
    one_turn(&mut cfg, Gimbal::Inner, 360.0);
    let phi = phi_after_turn(&cfg);
    assert!(phi.iter().all(|p| p.abs() < 1e-9), "{phi:?}");
}

#[test]
fn outer_gimbal_half_turn_leaks_through_the_misalignment_into_a_tilt_of_2_beta() {
    let beta = 20.0; // arcsec
    let mut cfg = quiet_config(100.0);
    cfg.gyro.misalignment_arcsec.zx = beta;
    one_turn(&mut cfg, Gimbal::Outer, 180.0);
    let phi = phi_after_turn(&cfg);
    let want = 2.0 * beta * ARCSEC;
    eprintln!("outer 180°, β_zx {beta}″: φ = {phi:?} rad, closed form φ_E = {want:.6e}");
    assert!(
        (phi[0] - want).abs() < 0.01 * want,
        "φ_E {} vs {want}",
        phi[0]
    );
    assert!(
        phi[1].abs() < 0.01 * want && phi[2].abs() < 0.01 * want,
        "{phi:?}"
    );
}

#[test]
fn fixed_residuals_add_to_the_draws_without_shifting_them() {
    // Table 1 draws plus fixed residuals: every drawn term is the same bit for
    // bit, and the fixed part adds exactly where eqs (6)–(7) put it.
    let base = SimConfig::default();
    let mut fixed = base.clone();
    fixed.gyro.scale_factor_ppm = [1.0, 2.0, 3.0];
    fixed.gyro.misalignment_arcsec.zy = 4.0;
    fixed.gyro.g_sensitivity_deg_per_h_per_g[1][2] = 0.5;
    fixed.accel.scale_factor_ppm = [5.0, 6.0, 7.0];
    fixed.accel.misalignment_arcsec.yx = 8.0;
    let s0 = common::wuhan_at_rest();
    let a = drins::Simulator::new(&base, &s0).unwrap();
    let b = drins::Simulator::new(&fixed, &s0).unwrap();
    let (ea, eb) = (a.imu_errors(), b.imu_errors());
    assert_eq!(ea.bias_g, eb.bias_g);
    assert_eq!(ea.bias_a, eb.bias_a);
    let dg = eb.m_g - ea.m_g;
    let da = eb.m_a - ea.m_a;
    let close = |x: f64, y: f64| (x - y).abs() < 1e-9 * y.abs().max(1e-12);
    assert!(close(dg[(0, 0)], 1.0 * PPM) && close(dg[(1, 1)], 2.0 * PPM));
    assert!(close(dg[(2, 2)], 3.0 * PPM));
    assert!(close(dg[(2, 0)], -4.0 * ARCSEC), "N_g(z,x) = −β_zy: {dg}");
    assert!(close(da[(1, 2)], -8.0 * ARCSEC), "N_a(y,z) = −η_yx: {da}");
    assert!(close(da[(0, 0)], 5.0 * PPM) && close(da[(2, 2)], 7.0 * PPM));
    let dk = eb.k_g - ea.k_g;
    assert!(
        close(dk[(1, 2)], 0.5 * drins::units::DEG_PER_H_PER_G),
        "{dk}"
    );
    // Off the set entries nothing moved.
    assert_eq!(dg[(0, 1)], 0.0);
    assert_eq!(da[(0, 1)], 0.0);
    assert_eq!(dk[(0, 0)], 0.0);
}

#[test]
fn impossible_residuals_are_rejected_by_name() {
    let s0 = common::wuhan_at_rest();
    let mut c = SimConfig::default();
    c.gyro.scale_factor_ppm[2] = f64::NAN;
    let e = drins::Simulator::new(&c, &s0).unwrap_err().to_string();
    assert!(e.contains("gyro.scale_factor_ppm[2]"), "{e}");
    let mut c = SimConfig::default();
    c.accel.misalignment_arcsec.zx = 1e9;
    let e = drins::Simulator::new(&c, &s0).unwrap_err().to_string();
    assert!(
        e.contains("accel.misalignment_arcsec.zx") && e.contains("1000000000"),
        "{e}"
    );
}

#[test]
fn accelerometer_misalignment_leaks_gravity_into_the_level_channels() {
    // Locked table, z_s up: f^s = (0, 0, g). Eq (7) puts a_E = −η_xy·g on
    // x_s (east) and a_N = −η_yx·g on y_s (north). Over t = 30 s ≪ 84 min, to
    // third order in t, with the Coriolis term f = 2Ω sin L and the Schuler
    // feedback ω_s² = g/R:
    //   δv_E = a_E t + f a_N t²/2 − ω_s² a_E t³/6,
    //   δv_N = a_N t − f a_E t²/2 − ω_s² a_N t³/6.
    let (eta_xy, eta_yx) = (20.0, -10.0); // arcsec
    let mut cfg = quiet_config(100.0);
    cfg.accel.misalignment_arcsec.xy = eta_xy;
    cfg.accel.misalignment_arcsec.yx = eta_yx;
    let t = 30.0;
    let mut dv = [f64::NAN; 2];
    run_stationary(&cfg, t / 3600.0, t, |sim| {
        let e = sim.errors();
        dv = [e.dv_n.x, e.dv_n.y];
    });
    // Specific force at rest: normal gravity at Wuhan, h = 0 (WGS-84, 9.7934 m/s²).
    let (s, _) = common::WUHAN_LAT_DEG.to_radians().sin_cos();
    let g = drins::earth::gravity(s, 0.0);
    let (a_e, a_n) = (-eta_xy * ARCSEC * g, -eta_yx * ARCSEC * g);
    let f = 2.0 * OMEGA_IE_RAD_S * s;
    let ws2 = g / drins::earth::A_M;
    let want = [
        a_e * t + f * a_n * t * t / 2.0 - ws2 * a_e * t.powi(3) / 6.0,
        a_n * t - f * a_e * t * t / 2.0 - ws2 * a_n * t.powi(3) / 6.0,
    ];
    for (got, want) in dv.iter().zip(want) {
        eprintln!("δv {got:.6e} m/s, closed form {want:.6e}");
        assert!((got - want).abs() < 2e-5 * want.abs(), "δv {got} vs {want}");
    }
}
