//! Covariance analysis (`drins::covariance`): its mean against the psi model
//! and the full mechanization in noise-free runs, its σ of random constants
//! against its own mean of fixed ones, the rotation's averaging with a
//! negative control, and its σ of the white-noise part against a short seeded
//! Monte Carlo of the simulator. The full ≥ 200-seed comparison is
//! `cargo run --release --example covariance_check` (examples/stationary_tpr/README.md).

mod common;
use common::*;
use drins::config::VerticalMode;
use drins::covariance::{analyse, notes, write_csv, CovRow};
use drins::earth::EarthAt;
use drins::montecarlo::{run_scenario, run_seeds};
use drins::psi_model::{Gains, Inputs, PsiModel};
use drins::reset::ResetMethod;
use drins::runner::run;
use drins::turntable::Scheme;
use drins::units::*;
use drins::{Scenario, Simulator};
use nalgebra::Vector3;

fn stationary_scenario() -> Scenario {
    Scenario::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/stationary_tpr/scenario.toml"
    ))
    .unwrap()
}

/// The §4.3 scenario without any noise or random constant, with fixed biases.
fn noise_free_biased() -> Scenario {
    let mut s = stationary_scenario();
    s.sim.gyro = drins::imu::GyroConfig::error_free();
    s.sim.accel = drins::imu::AccelConfig::error_free();
    s.sim.turntable.encoder_noise_arcsec = 0.0;
    s.sim.gyro.bias_deg_per_h = [0.004, -0.003, 0.005];
    s.sim.accel.bias_ug = [60.0, -80.0, 30.0];
    s.sim.align.error_east_arcmin = 0.3;
    s.sim.align.error_north_arcmin = -0.2;
    s.sim.align.error_up_arcmin = 1.0;
    s
}

fn one(s: &Scenario, m: ResetMethod) -> Vec<CovRow> {
    analyse(s, &[m]).unwrap().remove(0).1
}

#[test]
fn mean_matches_the_psi_model_with_a_locked_table() {
    let mut s = noise_free_biased();
    s.sim.turntable.scheme = Scheme::None;
    s.sim.damping.enabled = false;
    s.sim.reset.fix_times_h.clear();
    s.run.duration_h = 24.0;
    s.run.output_interval_s = 600.0;
    let rows = one(&s, ResetMethod::None);
    let lat = WUHAN_LAT_DEG * DEG;
    let e = EarthAt::new(lat, 0.0, &Vector3::zeros());
    let tau = s.sim.damping.vertical_time_constant_s;
    let gains = Gains {
        k_h: 0.0,
        k1: 2.0 / tau,
        k2: 1.0 / (tau * tau) + 2.0 * e.g_mps2 / drins::earth::A_M,
        vertical: drins::config::VerticalMode::Loop,
    };
    let phi0 = Vector3::new(0.3, -0.2, 1.0) * ARCMIN;
    let mut model = PsiModel::new(phi0, gains);
    // Heading 0, table locked: s = b = n, so C_s^n = I.
    let u = Inputs {
        earth: e,
        f_n: Vector3::new(0.0, 0.0, e.g_mps2),
        eps_n: Vector3::from(s.sim.gyro.bias_deg_per_h) * DEG_PER_H,
        nabla_n: Vector3::from(s.sim.accel.bias_ug) * UG,
    };
    let dt = 10.0;
    let mut worst = [0.0f64; 5];
    let mut peak = [0.0f64; 5];
    for (k, r) in rows.iter().enumerate() {
        if k > 0 {
            for _ in 0..60 {
                model.step(&u, dt);
            }
        }
        let phi = model.phi_n(&e) / ARCMIN;
        let dr = model.dr_n();
        let lin = [phi.x, phi.y, phi.z, dr.y, dr.x];
        let cov = [
            r.mean_phi_east_arcmin,
            r.mean_phi_north_arcmin,
            r.mean_phi_up_arcmin,
            r.mean_north_m,
            r.mean_east_m,
        ];
        for i in 0..5 {
            worst[i] = worst[i].max((lin[i] - cov[i]).abs());
            peak[i] = peak[i].max(lin[i].abs());
        }
        assert_eq!(r.sigma_radial_m, 0.0, "no random term, σ must be 0");
    }
    for i in 0..5 {
        eprintln!(
            "channel {i}: peak {:.4e}, worst diff {:.2e}",
            peak[i], worst[i]
        );
        // Exact discretization vs RK4 at 10 s (and R_M vs R_M + h = same at h = 0).
        assert!(
            worst[i] < 1e-4 * peak[i],
            "channel {i}: {} vs peak {}",
            worst[i],
            peak[i]
        );
    }
}

/// The mean of the analysis against the simulator itself, noise-free, with
/// the table rotating, damping, fixed biases and each reset method.
#[test]
fn mean_matches_the_full_mechanization_for_every_reset_method() {
    let mut s = noise_free_biased();
    s.run.duration_h = 30.0;
    s.run.comm_step_s = 600.0;
    s.run.output_interval_s = 600.0;
    s.sim.imu_rate_hz = 10.0;
    s.sim.reset.fix_times_h = vec![17.0, 21.0];
    let methods = ResetMethod::ALL;
    let results = analyse(&s, &methods).unwrap();
    let jobs: Vec<u64> = (0..methods.len() as u64).collect();
    let sims = run_seeds(&jobs, 0, |j| {
        let mut sc = s.clone();
        sc.sim.reset.method = methods[j as usize];
        let mut rows = Vec::new();
        run(
            &sc,
            |sim: &Simulator| {
                let e = sim.errors();
                rows.push([e.phi_n.z / ARCMIN, e.north_m, e.east_m]);
            },
            |_| {},
        )
        .unwrap();
        rows
    });
    let mut failures = Vec::new();
    for ((m, cov), sim) in results.iter().zip(&sims) {
        assert_eq!(cov.len(), sim.len());
        let mut peak = [0.0f64; 3];
        let mut worst = [0.0f64; 3];
        let mut after_t2 = 0.0f64;
        for (c, r) in cov.iter().zip(sim) {
            let lin = [c.mean_phi_up_arcmin, c.mean_north_m, c.mean_east_m];
            for i in 0..3 {
                peak[i] = peak[i].max(r[i].abs());
                worst[i] = worst[i].max((lin[i] - r[i]).abs());
            }
            if (c.time_h - 21.0).abs() < 1e-9 {
                after_t2 = (lin[0] - r[0]).abs();
            }
        }
        eprintln!(
            "{}: φ_U peak {:.4}′ worst {:.2e}′ (after t₂ {after_t2:.2e}′), north peak {:.1} m worst {:.3} m, east peak {:.1} m worst {:.3} m",
            m.name(), peak[0], worst[0], peak[1], worst[1], peak[2], worst[2]
        );
        for i in 0..3 {
            // The psi model drops nothing at rest; what is left is the
            // linearization and the 10-Hz vs exact-integral discretization.
            if worst[i] >= 0.02 * peak[i] {
                failures.push(format!(
                    "{}: channel {i}: {} vs peak {}",
                    m.name(),
                    worst[i],
                    peak[i]
                ));
            }
        }
        if after_t2 >= 0.005 * peak[0] {
            failures.push(format!(
                "{}: φ_U just after t₂ off by {after_t2}′",
                m.name()
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// A random constant with 1σ = σ on each axis must have the variance of the
/// sum of the squared means of a fixed bias σ on one axis at a time.
#[test]
fn random_constants_match_fixed_ones() {
    let mut s = noise_free_biased();
    s.sim.gyro.bias_deg_per_h = [0.0; 3];
    s.sim.accel.bias_ug = [0.0; 3];
    s.sim.align = Default::default();
    s.run.duration_h = 30.0;
    s.run.output_interval_s = 1800.0;
    for m in [ResetMethod::Conventional, ResetMethod::Tpr] {
        let mut r = s.clone();
        r.sim.gyro.bias_sigma_deg_per_h = 0.005;
        let random = one(&r, m);
        let fixed: Vec<Vec<CovRow>> = (0..3)
            .map(|i| {
                let mut f = s.clone();
                f.sim.gyro.bias_deg_per_h[i] = 0.005;
                one(&f, m)
            })
            .collect();
        for (k, row) in random.iter().enumerate() {
            let var: f64 = fixed.iter().map(|f| f[k].mean_north_m.powi(2)).sum();
            let var_u: f64 = fixed.iter().map(|f| f[k].mean_phi_up_arcmin.powi(2)).sum();
            assert!((row.sigma_north_m - var.sqrt()).abs() <= 1e-9 * (1.0 + var.sqrt()));
            assert!((row.sigma_phi_up_arcmin - var_u.sqrt()).abs() <= 1e-9 * (1.0 + var_u.sqrt()));
            assert_eq!(row.mean_north_m, 0.0);
        }
        assert!(random.last().unwrap().sigma_north_m > 1.0);
    }
}

/// The rotation's averaging is in the result: random gyro and accel biases
/// give > 10× less azimuth and position σ with the 16-position scheme than
/// with a locked table (the negative control).
#[test]
fn rotation_averages_random_biases() {
    let mut s = stationary_scenario();
    s.sim.gyro = drins::imu::GyroConfig::error_free();
    s.sim.accel = drins::imu::AccelConfig::error_free();
    s.sim.gyro.bias_sigma_deg_per_h = 0.005;
    s.sim.accel.bias_sigma_ug = 100.0;
    s.sim.align = Default::default();
    s.sim.reset.fix_times_h.clear();
    s.run.duration_h = 24.0;
    s.run.output_interval_s = 3600.0;
    let rotating = one(&s, ResetMethod::None);
    s.sim.turntable.scheme = Scheme::None;
    let locked = one(&s, ResetMethod::None);
    let (r, l) = (rotating.last().unwrap(), locked.last().unwrap());
    eprintln!(
        "24 h: σ φ_U {:.4}′ rotating vs {:.4}′ locked; σ radial {:.1} m vs {:.1} m",
        r.sigma_phi_up_arcmin, l.sigma_phi_up_arcmin, r.sigma_radial_m, l.sigma_radial_m
    );
    assert!(l.sigma_phi_up_arcmin > 10.0 * r.sigma_phi_up_arcmin);
    let max_r = rotating
        .iter()
        .map(|x| x.sigma_radial_m)
        .fold(0.0, f64::max);
    let max_l = locked.iter().map(|x| x.sigma_radial_m).fold(0.0, f64::max);
    assert!(max_l > 10.0 * max_r, "{max_l} vs {max_r}");
}

/// Standard error of a sample σ from the sample's own fourth moment.
fn sigma_and_se(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let m2 = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    let m4 = v.iter().map(|x| (x - mean).powi(4)).sum::<f64>() / n;
    let s = (m2 * n / (n - 1.0)).sqrt();
    (s, s * ((m4 / (m2 * m2) - 1.0).max(0.0) / (4.0 * n)).sqrt())
}

/// Seeds per method of the short Monte Carlo: SE(σ)/σ ≈ 1/√(2·48) ≈ 10 %.
const SHORT_MC_SEEDS: u64 = 48;

/// The σ of the noise part against a short, seeded Monte Carlo of the
/// simulator: the §4.3 scenario at 5 Hz with fixes at 1 h and 5 h, 11 h in
/// all, 48 seeds per method. Tolerance: 3 standard errors of the Monte Carlo σ
/// (from its own fourth moment) plus 3 % for the model.
#[test]
fn sigma_matches_a_short_seeded_monte_carlo() {
    let mut s = stationary_scenario();
    s.sim.imu_rate_hz = 5.0;
    short_monte_carlo(&s, &[ResetMethod::Conventional, ResetMethod::Tpr]);
}

/// The short version of the validation cases of examples/covariance (its
/// README has the 300-seed table): (a) Gauss–Markov gyro and accelerometer
/// terms, (c) the Kalman reset, (d) a noisy log and height reference in the
/// damping loops, each at rest at 2 Hz (the validation's rate), as
/// [`sigma_matches_a_short_seeded_monte_carlo`].
#[test]
fn sigma_matches_a_short_monte_carlo_of_the_validation_cases() {
    let mut base = stationary_scenario();
    base.sim.imu_rate_hz = 2.0;
    let mut a = base.clone();
    a.sim.gyro.arw_deg_per_sqrt_h = 0.0007;
    a.sim.gyro.gm_sigma_deg_per_h = 0.01;
    a.sim.gyro.gm_tau_s = 3600.0;
    a.sim.accel.gm_sigma_ug = 100.0;
    a.sim.accel.gm_tau_s = 1800.0;
    short_monte_carlo(&a, &[ResetMethod::Tpr]);
    let mut c = base.clone();
    c.sim.gyro.arw_deg_per_sqrt_h = 0.0007;
    short_monte_carlo(&c, &[ResetMethod::Kalman]);
    let mut d = base;
    d.sim.gyro.arw_deg_per_sqrt_h = 0.0;
    d.sim.accel.vrw_ug_per_sqrt_hz = 0.0;
    d.sim.damping.log.noise_mps = 1.0;
    d.sim.damping.height_noise_m = 10.0;
    short_monte_carlo(&d, &[ResetMethod::Conventional]);
}

/// `s` with fixes at 1 h and 5 h, 11 h in all: σ φ_U at t₂ and σ north, east
/// at t₂ + 6 h of the covariance analysis against [`SHORT_MC_SEEDS`] seeds
/// of each method, within 3 standard errors plus 3 %.
fn short_monte_carlo(s: &Scenario, methods: &[ResetMethod]) {
    let mut s = s.clone();
    s.sim.reset.fix_times_h = vec![1.0, 5.0];
    s.run.duration_h = 11.0;
    s.run.output_interval_s = 900.0;
    s.run.comm_step_s = 900.0;
    let t2 = 5.0 * HOUR_S;
    for &m in methods {
        let mut sc = s.clone();
        sc.sim.reset.method = m;
        let cov = one(&sc, m);
        let seeds: Vec<u64> = (1..=SHORT_MC_SEEDS).collect();
        let at_t2 = |at: &mut [f64; 3], sim: &Simulator| {
            let t = sim.time_s();
            let e = sim.errors();
            if (t - t2).abs() < 1e-6 {
                at[0] = e.phi_n.z / ARCMIN;
            }
            if (t - t2 - 6.0 * HOUR_S).abs() < 1e-6 {
                at[1] = e.north_m;
                at[2] = e.east_m;
            }
        };
        let runs: Vec<[f64; 3]> = run_scenario(&sc, &seeds, 0, |_| [0.0; 3], at_t2)
            .into_iter()
            .map(|r| r.unwrap().2)
            .collect();
        let c2 = cov.iter().find(|r| (r.time_h - 5.0).abs() < 1e-9).unwrap();
        let c8 = cov.iter().find(|r| (r.time_h - 11.0).abs() < 1e-9).unwrap();
        for (i, (name, c)) in [
            ("σ φ_U at t₂ (′)", c2.sigma_phi_up_arcmin),
            ("σ north at t₂ + 6 h (m)", c8.sigma_north_m),
            ("σ east at t₂ + 6 h (m)", c8.sigma_east_m),
        ]
        .into_iter()
        .enumerate()
        {
            let v: Vec<f64> = runs.iter().map(|r| r[i]).collect();
            let (mc, se) = sigma_and_se(&v);
            let tol = 3.0 * se / mc + 0.03;
            eprintln!(
                "{} {name}: covariance {c:.4}, Monte Carlo {mc:.4} ± {se:.4} ({} seeds), cov/MC − 1 = {:+.1} % (tolerance ±{:.1} %)",
                m.name(),
                seeds.len(),
                100.0 * (c / mc - 1.0),
                100.0 * tol
            );
            assert!(
                (c / mc - 1.0).abs() < tol,
                "{} {name}: {c} vs {mc} ± {se}",
                m.name()
            );
        }
    }
}

#[test]
fn bad_scenario_is_named() {
    let mut s = stationary_scenario();
    s.sim.gyro.arw_deg_per_sqrt_h = -1.0;
    let e = analyse(&s, &[ResetMethod::Tpr]).unwrap_err().to_string();
    assert!(
        e.contains("gyro.arw_deg_per_sqrt_h") && e.contains("-1"),
        "{e}"
    );
    let mut s = stationary_scenario();
    s.sim.reset.fix_times_h = vec![17.0, 17.1];
    let e = analyse(&s, &[ResetMethod::Tpr]).unwrap_err().to_string();
    assert!(e.contains("reset.fix_times_h"), "{e}");
}

/// A `tpr_ls` window whose middle fix is too close to its anchor passes the
/// configuration's check (complete windows, first fix to last) but not the
/// window's own at that fix: the analysis stops there as the simulator does.
#[test]
fn a_window_the_simulator_rejects_is_rejected_alike() {
    let mut s = stationary_scenario();
    s.run.duration_h = 8.0;
    s.sim.imu_rate_hz = 10.0;
    s.sim.reset.method = ResetMethod::TprLs;
    s.sim.reset.ls_fixes = 3;
    s.sim.reset.fix_times_h = vec![1.0, 1.2, 6.0];
    s.validate().unwrap();
    let cov = analyse(&s, &[]).unwrap_err().to_string();
    let sim = run(&s, |_: &Simulator| {}, |_| {}).unwrap_err().to_string();
    for e in [&cov, &sim] {
        assert!(
            e.contains("reset.fix_times_h")
                && e.contains("scheduled fix at t = 4320")
                && e.contains("Δ = 0.200 h"),
            "{e}"
        );
    }
}

/// A moving vehicle (2-h land route: turns, accelerations, no swings),
/// noise-free with fixed biases and φ₀: the mean against the simulator.
#[test]
fn mean_matches_the_full_mechanization_on_a_moving_vehicle() {
    let text = r#"
[run]
duration_h = 2.0
comm_step_s = 1.0
output_interval_s = 600.0

[truth]
kind = "route"
start_deg = [30.3947, 114.3494]
waypoints_deg = [[30.45, 114.3494], [30.45, 114.42], [30.50, 114.40], [30.52, 114.30], [30.40, 114.30]]
height_m = 30.0
cruise_speed_mps = 15.0
accel_mps2 = 1.0
lateral_accel_mps2 = 2.0
initial_stop_s = 300.0
"#;
    for vertical in [VerticalMode::Loop, VerticalMode::Hold] {
        let mut s = Scenario::from_toml(text, "route").unwrap();
        let b = noise_free_biased();
        s.sim = b.sim.clone();
        s.sim.imu_rate_hz = 50.0;
        s.sim.reset.fix_times_h.clear();
        s.sim.damping.vertical_mode = vertical;
        moving_mean_matches(&s);
    }
}

fn moving_mean_matches(s: &Scenario) {
    let cov = one(s, ResetMethod::None);
    let mut sim = Vec::new();
    run(
        s,
        |x: &Simulator| {
            let e = x.errors();
            sim.push([e.phi_n.z / ARCMIN, e.north_m, e.east_m]);
        },
        |_| {},
    )
    .unwrap();
    assert_eq!(cov.len(), sim.len());
    for i in 0..3 {
        let peak = sim.iter().map(|r| r[i].abs()).fold(0.0, f64::max);
        let worst = cov
            .iter()
            .zip(&sim)
            .map(|(c, r)| {
                let lin = [c.mean_phi_up_arcmin, c.mean_north_m, c.mean_east_m][i];
                (lin - r[i]).abs()
            })
            .fold(0.0, f64::max);
        eprintln!(
            "moving, vertical {}, channel {i}: peak {peak:.4}, worst {worst:.4}",
            s.sim.damping.vertical_mode.name()
        );
        assert!(worst < 0.01 * peak, "channel {i}: {worst} vs peak {peak}");
    }
}

/// `free`: the analysis follows the vertical channel up to its divergence
/// time (here ≈ 44 min, from the accelerometer's VRW), says so in its notes
/// and in the CSV's head, and gives no values after it; `loop` has no head,
/// `hold` states its assumption.
#[test]
fn a_free_vertical_channel_is_followed_up_to_its_divergence_time() {
    let mut s = stationary_scenario();
    s.sim.damping.vertical_mode = VerticalMode::Free;
    s.sim.reset.fix_times_h = vec![0.5, 1.5];
    s.run.duration_h = 2.0;
    s.run.output_interval_s = 60.0;
    let t_div =
        drins::sim::vertical_divergence_time_s(&s.sim.si().unwrap(), WUHAN_LAT_DEG * DEG, 0.0);
    assert!(t_div > 1800.0 && t_div < 3600.0, "{t_div}");
    let n = notes(&s).unwrap();
    assert!(n.vertical.contains("free") && !n.default_vertical);
    assert_eq!(n.limits.len(), 1);
    assert!(
        n.limits[0].contains(&format!("not followed after {t_div:.0} s")),
        "{:?}",
        n.limits
    );
    let results = analyse(&s, &[ResetMethod::Tpr]).unwrap();
    let rows = &results[0].1;
    let mut followed = 0;
    for r in rows {
        if r.time_h * HOUR_S <= t_div {
            assert!(r.followed && r.sigma_north_m.is_finite(), "{r:?}");
            followed += 1;
        } else {
            assert!(
                !r.followed && r.sigma_north_m.is_nan() && r.mean_east_m.is_nan(),
                "{r:?}"
            );
        }
    }
    assert!(followed > 5 && followed < rows.len());
    let mut csv = Vec::new();
    write_csv(&mut csv, &results, &n).unwrap();
    let csv = String::from_utf8(csv).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(
        lines[0].starts_with("# vertical channel: free"),
        "{}",
        lines[0]
    );
    assert!(lines[1].starts_with("# not followed after"), "{}", lines[1]);
    assert!(lines[2].starts_with("method,time_h,"));
    assert!(
        lines.last().unwrap().starts_with("tpr,2.000000000e0,,"),
        "{}",
        lines.last().unwrap()
    );
    // The defaults: no head; hold: its assumption.
    let mut s = stationary_scenario();
    let n = notes(&s).unwrap();
    assert!(n.default_vertical && n.header().is_empty(), "{n:?}");
    s.sim.damping.vertical_mode = VerticalMode::Hold;
    let n = notes(&s).unwrap();
    assert_eq!(n.header(), vec![n.vertical.clone()]);
    assert!(n.vertical.contains("held"));
}

fn drins(args: &[&str], dir: &std::path::Path) -> String {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_drins"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}
/// A free vertical channel: `drins covariance` puts its notes on stdout and
/// at the head of the CSV, and `drins run` warns when the run is longer than
/// its divergence time; the defaults print no note.
#[test]
fn the_cli_states_the_notes_and_warns() {
    let dir = std::env::temp_dir().join(format!("drins-cov-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let read = |f: &str| std::fs::read(dir.join(f)).unwrap();
    std::fs::write(
        dir.join("loop.toml"),
        "[run]\nduration_h = 1.0\n[sim]\nimu_rate_hz = 10.0\n",
    )
    .unwrap();
    let a = drins(&["covariance", "loop.toml", "--out", "a.csv"], &dir);
    assert!(!a.contains("note:"), "{a}");
    assert!(String::from_utf8(read("a.csv"))
        .unwrap()
        .starts_with("method,"));
    std::fs::write(
        dir.join("free.toml"),
        "[run]\nduration_h = 0.25\n[sim]\nimu_rate_hz = 10.0\n[sim.damping]\nvertical_mode = \"free\"\n",
    )
    .unwrap();
    let f = drins(&["covariance", "free.toml", "--out", "f.csv"], &dir);
    assert!(
        f.contains("note: vertical channel: free") && f.contains("note: not followed after"),
        "{f}"
    );
    let csv = String::from_utf8(read("f.csv")).unwrap();
    assert!(csv.starts_with("# vertical channel: free"), "{csv}");
    let r = drins(&["run", "free.toml", "--out", "r.csv", "--quiet"], &dir);
    assert!(
        r.contains("warning               damping.vertical_mode = free"),
        "{r}"
    );
    let l = drins(&["run", "loop.toml", "--out", "r.csv", "--quiet"], &dir);
    assert!(!l.contains("warning"), "{l}");
    std::fs::remove_dir_all(&dir).ok();
}

/// `drins covariance --from-fmu-params`: the §4.3 configuration given as
/// DualAxisINS.fmu parameter values (an fmpy start_values dict) gives the
/// same CSV, byte for byte, as the scenario file; the FMU's own metrics.*
/// parameters are reported as ignored; a free vertical channel given as FMU
/// parameters has its notes.
#[test]
fn the_cli_takes_fmu_parameters() {
    let dir = std::env::temp_dir().join(format!("drins-cov-fmu-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/stationary_tpr/scenario.toml"
    );
    let text = std::fs::read_to_string(scenario).unwrap();
    std::fs::write(
        dir.join("s.toml"),
        text.replace("duration_h = 72.0", "duration_h = 22.0"),
    )
    .unwrap();
    std::fs::write(
        dir.join("p.json"),
        r#"{"seed": 1, "imu.rate": 200, "gyro.bias_sigma": 0, "gyro.arw": 0.003,
            "gyro.scale_factor_sigma": 0, "gyro.misalignment_sigma": 0, "gyro.g_sensitivity_sigma": 0,
            "accel.bias_sigma": 0, "accel.vrw": 20, "accel.scale_factor_sigma": 0,
            "accel.misalignment_sigma": 0, "turntable.scheme": 2, "turntable.encoder_noise": 18,
            "align.error_up": 1, "damping.enabled": true, "damping.ratio": 0.707,
            "reset.method": "tpr", "reset.t1": 17, "reset.t2": 21, "fix.noise": 0, "metrics.window": 51}"#,
    )
    .unwrap();
    let a = drins(
        &[
            "covariance",
            "s.toml",
            "--out",
            "a.csv",
            "--methods",
            "conventional,tpr",
        ],
        &dir,
    );
    let b = drins(
        &[
            "covariance",
            "--from-fmu-params",
            "p.json",
            "--hours",
            "22",
            "--out",
            "b.csv",
            "--methods",
            "conventional,tpr",
        ],
        &dir,
    );
    assert!(b.contains("ignored               metrics.window"), "{b}");
    let read = |f: &str| std::fs::read(dir.join(f)).unwrap();
    assert!(read("a.csv") == read("b.csv"), "{a}\n{b}");
    std::fs::write(
        dir.join("free.json"),
        r#"{"damping.vertical_mode": 2, "imu.rate": 10}"#,
    )
    .unwrap();
    let f = drins(
        &[
            "covariance",
            "--from-fmu-params",
            "free.json",
            "--hours",
            "1",
            "--out",
            "f.csv",
        ],
        &dir,
    );
    assert!(
        f.contains("note: vertical channel: free") && f.contains("note: not followed after"),
        "{f}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// L7: sensor errors whose variances overflow f64 (the simulator fails on
/// them with a non-finite INS state) are an error naming the sensor errors,
/// not σ = 0 or inf with success; large but representable ones still give
/// finite figures.
#[test]
fn overflowing_sensor_errors_are_refused_not_printed_as_zero() {
    let mut s = stationary_scenario();
    s.run.duration_h = 0.1;
    s.run.output_interval_s = 60.0;
    s.sim.reset.fix_times_h.clear();
    s.sim.reset.method = ResetMethod::None;
    for (what, set) in [
        (
            "gyro.arw",
            (|s: &mut Scenario| s.sim.gyro.arw_deg_per_sqrt_h = 1e200) as fn(&mut Scenario),
        ),
        ("gyro.bias_sigma", |s: &mut Scenario| {
            s.sim.gyro.bias_sigma_deg_per_h = 1e200
        }),
        ("accel.vrw", |s: &mut Scenario| {
            s.sim.accel.vrw_ug_per_sqrt_hz = 1e250
        }),
    ] {
        let mut bad = s.clone();
        set(&mut bad);
        let e = analyse(&bad, &[]).unwrap_err().to_string();
        assert!(
            e.contains("sensor errors") && e.contains("not finite"),
            "{what}: {e}"
        );
    }
    let mut big = s.clone();
    big.sim.gyro.arw_deg_per_sqrt_h = 1e3;
    let rows = one(&big, ResetMethod::None);
    assert!(rows.iter().all(|r| r.sigma_radial_m.is_finite()));
    assert!(rows.last().unwrap().sigma_radial_m > 0.0);
}
