//! `drins covariance` against the project's Monte Carlo beyond the paper's
//! case (examples/covariance/README.md): Gauss–Markov terms, a moving vehicle
//! (Wuhan–Kaifeng), the lag-aware, least-squares and Kalman resets, noisy
//! damping references, the held vertical channel.
//!
//! ```text
//! cargo run --release --example covariance_validation -- [--runs N] [--threads T] [--cases a,b] [--out DIR] [--mc-csv FILE] [--cov-only]
//! ```
//!
//! For each case ([`CASES`]) it runs N seeds (default 300) of each of its
//! reset methods through `drins::montecarlo::run_scenarios` (the methods of a
//! case share the seeds, advanced together), records φ and the north/east
//! error at t₂ and at t₂ + 6, 27 and 51 h, and writes their sample mean and
//! σ with the standard error of σ (`out/mc_stats.csv`); then it runs the
//! covariance analysis of the same scenarios (`out/cov.csv`) and writes the
//! comparison (`out/validation.md`, the table of the README). `--mc-csv FILE`
//! reads the Monte Carlo statistics from FILE instead of running them
//! (`--cases` then selects among its cases); `--cov-only` prints the
//! covariance σ only.

mod table;

use drins::config::VerticalMode;
use drins::covariance::{self, CovRow};
use drins::montecarlo::run_scenarios;
use drins::reset::ResetMethod;
use drins::units::{ARCMIN, HOUR_S};
use drins::{Scenario, Simulator};
use std::fmt::Write as _;
use std::time::Instant;
use table::{checkpoints, stat, CovPoint, McRow, Stat};

const STATIONARY: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/stationary_tpr/scenario.toml"
);
const WUHAN_KAIFENG: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/wuhan_kaifeng/montecarlo.toml"
);
const DEFAULT_OUT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/covariance/out");

/// One validation case: its id, what it varies, the scenario and the methods.
struct Case {
    id: &'static str,
    title: &'static str,
    scenario: fn() -> Scenario,
    methods: &'static [ResetMethod],
}

const CONV_TPR: &[ResetMethod] = &[ResetMethod::Conventional, ResetMethod::Tpr];

/// The §4.3 scenario (at rest in Wuhan, 72 h, fixes at 17 h and 21 h) at
/// 2 Hz: at rest the statistics do not depend on the IMU rate
/// (examples/stationary_tpr/README.md, "IMU rate").
fn stationary() -> Scenario {
    let mut s = Scenario::from_path(STATIONARY).expect("the §4.3 scenario");
    s.sim.imu_rate_hz = 2.0;
    s.run.output_interval_s = 900.0;
    s.run.comm_step_s = 900.0;
    s
}

/// The main job's Monte Carlo system (examples/wuhan_kaifeng/montecarlo.toml:
/// the 133-h route, Table 1 sensors after calibration, fixes at 72 h and
/// 76 h with 3 m noise) at its 10 Hz.
fn wuhan_kaifeng() -> Scenario {
    let mut s = Scenario::from_path(WUHAN_KAIFENG).expect("the Wuhan–Kaifeng campaign file");
    s.run.output_interval_s = 900.0;
    s
}

const CASES: &[Case] = &[
    Case {
        id: "a_gauss_markov",
        title: "(a) §4.3 at rest with Table 1's ARW 7e-4 deg/√h and Gauss–Markov gyro (0.01 deg/h, τ 1 h) and accelerometer (100 µg, τ 30 min) terms",
        scenario: || {
            let mut s = stationary();
            s.sim.gyro.arw_deg_per_sqrt_h = 0.0007;
            s.sim.gyro.gm_sigma_deg_per_h = 0.01;
            s.sim.gyro.gm_tau_s = 3600.0;
            s.sim.accel.gm_sigma_ug = 100.0;
            s.sim.accel.gm_tau_s = 1800.0;
            s
        },
        methods: CONV_TPR,
    },
    Case {
        id: "b_wuhan_kaifeng",
        title: "(b) the Wuhan–Kaifeng route (133 h: turns, stops, grades), Table 1 random constants, ARW and VRW, fixes at 72 h and 76 h",
        scenario: wuhan_kaifeng,
        methods: CONV_TPR,
    },
    Case {
        id: "c_methods",
        title: "(c) §4.3 at rest with Table 1's ARW 7e-4 deg/√h, the resets beyond the paper",
        scenario: || {
            let mut s = stationary();
            s.sim.gyro.arw_deg_per_sqrt_h = 0.0007;
            s
        },
        methods: &[ResetMethod::TprLag, ResetMethod::TprLs, ResetMethod::Kalman],
    },
    Case {
        id: "d_references",
        title: "(d) §4.3 at rest without gyro and accelerometer noise: a noisy log (1 m/s per 0.5-s tick) and height reference (10 m per tick) in the damping loops",
        scenario: || {
            let mut s = stationary();
            s.sim.gyro.arw_deg_per_sqrt_h = 0.0;
            s.sim.accel.vrw_ug_per_sqrt_hz = 0.0;
            s.sim.damping.log.noise_mps = 1.0;
            s.sim.damping.height_noise_m = 10.0;
            s
        },
        methods: CONV_TPR,
    },
    Case {
        id: "e_hold",
        title: "(e) as (b), with the vertical channel held (`vertical_mode = \"hold\"`, height reference noise 1 m)",
        scenario: || {
            let mut s = wuhan_kaifeng();
            s.sim.damping.vertical_mode = VerticalMode::Hold;
            s.sim.damping.height_noise_m = 1.0;
            s
        },
        methods: CONV_TPR,
    },
];

fn flag(args: &[String], name: &str) -> Option<String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

fn t2_h(s: &Scenario) -> f64 {
    s.sim.reset.fix_times_h[1]
}

/// The channels of one run at each checkpoint (NaN until recorded).
type Samples = [[f64; 5]; 4];

fn observe(t2_h: f64) -> impl Fn(&mut Samples, &Simulator) + Sync + Send {
    move |rows, sim| {
        let t_h = sim.time_s() / HOUR_S;
        for (k, c) in checkpoints(t2_h).iter().enumerate() {
            if (t_h - c).abs() < 1e-9 {
                let e = sim.errors();
                rows[k] = [
                    e.phi_n.x / ARCMIN,
                    e.phi_n.y / ARCMIN,
                    e.phi_n.z / ARCMIN,
                    e.north_m,
                    e.east_m,
                ];
            }
        }
    }
}

fn monte_carlo(case: &Case, runs: u64, threads: usize) -> Result<Vec<McRow>, String> {
    let base = (case.scenario)();
    let t2 = t2_h(&base);
    let seeds: Vec<u64> = (1..=runs).collect();
    let scenarios: Vec<Scenario> = case
        .methods
        .iter()
        .flat_map(|&m| {
            let base = &base;
            seeds.iter().map(move |&seed| {
                let mut s = base.clone();
                s.sim.reset.method = m;
                s.sim.seed = seed;
                s
            })
        })
        .collect();
    let t = Instant::now();
    let res = run_scenarios(&scenarios, threads, |_| [[f64::NAN; 5]; 4], observe(t2));
    let res: Vec<Samples> = res
        .into_iter()
        .map(|r| r.map(|(_, _, rows)| rows).map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    eprintln!(
        "[{}] {} runs in {:.1} s",
        case.id,
        res.len(),
        t.elapsed().as_secs_f64()
    );
    let mut out = Vec::new();
    for (j, m) in case.methods.iter().enumerate() {
        let mine = &res[j * seeds.len()..(j + 1) * seeds.len()];
        for (k, t_h) in checkpoints(t2).iter().enumerate() {
            let st: Vec<Stat> = (0..5)
                .map(|c| {
                    let v: Vec<f64> = mine.iter().map(|r| r[k][c]).collect();
                    assert!(
                        v.iter().all(|x| x.is_finite()),
                        "{} {}: {t_h} h not recorded",
                        case.id,
                        m.name()
                    );
                    stat(&v)
                })
                .collect();
            out.push(McRow {
                case: case.id.into(),
                method: m.name().into(),
                t2_h: t2,
                time_h: *t_h,
                runs: mine.len(),
                st: [st[0], st[1], st[2], st[3], st[4]],
            });
        }
    }
    Ok(out)
}

fn covariance_points(case: &Case) -> Result<Vec<CovPoint>, String> {
    let s = (case.scenario)();
    let t2 = t2_h(&s);
    let t = Instant::now();
    let results = covariance::analyse(&s, case.methods).map_err(|e| e.to_string())?;
    let notes = covariance::notes(&s).map_err(|e| e.to_string())?;
    eprintln!(
        "[{}] covariance of {} methods in {:.2} s ({})",
        case.id,
        case.methods.len(),
        t.elapsed().as_secs_f64(),
        notes.vertical
    );
    for l in &notes.limits {
        eprintln!("[{}] limit: {l}", case.id);
    }
    let mut out = Vec::new();
    for (m, rows) in &results {
        for t_h in checkpoints(t2) {
            let r: &CovRow = rows
                .iter()
                .find(|r| (r.time_h - t_h).abs() < 1e-9)
                .ok_or(format!("{}: no covariance row at {t_h} h", case.id))?;
            out.push(CovPoint {
                case: case.id.into(),
                method: m.name().into(),
                time_h: t_h,
                sigma: r.followed.then_some([
                    r.sigma_phi_east_arcmin,
                    r.sigma_phi_north_arcmin,
                    r.sigma_phi_up_arcmin,
                    r.sigma_north_m,
                    r.sigma_east_m,
                ]),
            });
        }
    }
    Ok(out)
}

fn main() {
    if let Err(e) = real_main() {
        eprintln!("covariance_validation: {e}");
        std::process::exit(1);
    }
}

fn real_main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs: u64 = flag(&args, "--runs")
        .map(|s| s.parse().map_err(|e| format!("--runs: {e}")))
        .transpose()?
        .unwrap_or(300);
    let threads: usize = flag(&args, "--threads")
        .map(|s| s.parse().map_err(|e| format!("--threads: {e}")))
        .transpose()?
        .unwrap_or(0);
    let out = flag(&args, "--out").unwrap_or_else(|| DEFAULT_OUT.into());
    let wanted: Option<Vec<String>> =
        flag(&args, "--cases").map(|s| s.split(',').map(|x| x.trim().to_string()).collect());
    let cases: Vec<&Case> = CASES
        .iter()
        .filter(|c| {
            wanted
                .as_ref()
                .is_none_or(|w| w.iter().any(|x| c.id.starts_with(x.as_str())))
        })
        .collect();
    if cases.is_empty() {
        let ids: Vec<&str> = CASES.iter().map(|c| c.id).collect();
        return Err(format!("--cases: none of {}", ids.join(", ")));
    }
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {out}: {e}"))?;
    let mut cov = Vec::new();
    for c in &cases {
        cov.extend(covariance_points(c)?);
    }
    if args.iter().any(|a| a == "--cov-only") {
        for p in &cov {
            println!("{} {} {:.1} h: {:?}", p.case, p.method, p.time_h, p.sigma);
        }
        return Ok(());
    }
    let mc = match flag(&args, "--mc-csv") {
        Some(p) => table::read_mc(&p)?
            .into_iter()
            .filter(|r| cases.iter().any(|c| c.id == r.case))
            .collect(),
        None => {
            let t = Instant::now();
            let mut mc = Vec::new();
            for c in &cases {
                mc.extend(monte_carlo(c, runs, threads)?);
            }
            eprintln!("Monte Carlo: {:.1} s", t.elapsed().as_secs_f64());
            table::write_mc(&format!("{out}/mc_stats.csv"), &mc)?;
            mc
        }
    };
    table::write_cov(&format!("{out}/cov.csv"), &cov)?;
    let (tab, outside) = table::table(&mc, &cov)?;
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# `drins covariance` against Monte Carlo\n\nσ at t₂ and t₂ + 6, 27, 51 h; tolerance: {} % or {} standard errors of the Monte Carlo σ, whichever is larger.\n",
        100.0 * table::REL_TOL,
        table::SE_TOL
    );
    for c in &cases {
        let s = (c.scenario)();
        let names: Vec<&str> = c.methods.iter().map(|m| m.name()).collect();
        let _ = writeln!(
            md,
            "- `{}`: {}; IMU at {} Hz; methods {}.",
            c.id,
            c.title,
            s.sim.imu_rate_hz,
            names.join(", ")
        );
    }
    let _ = writeln!(
        md,
        "\n{tab}\nOutside the tolerance: {outside} of {}.",
        tab.lines().count() - 2
    );
    print!("{md}");
    let path = format!("{out}/validation.md");
    std::fs::write(&path, &md).map_err(|e| format!("cannot write {path}: {e}"))?;
    eprintln!("wrote {path}, {out}/cov.csv");
    Ok(())
}
