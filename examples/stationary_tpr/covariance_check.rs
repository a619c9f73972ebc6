//! Covariance analysis (`drins::covariance`) against the project's own Monte
//! Carlo on the §4.3 stationary TPR scenario: the same scenario, conventional
//! and TPR, at gyro ARW 3e-3 deg/√h (§4.3) and 7e-4 deg/√h (Table 1).
//!
//! ```text
//! cargo run --release --example covariance_check -- [--runs N] [--seed-base S] [--rate HZ] [--threads T] [--out DIR] [--mc-csv FILE]
//! ```
//!
//! The Monte Carlo runs N seeds (default 200) of each method and ARW at
//! `--rate` Hz (default 5; the statistics do not depend on the IMU rate at rest,
//! see examples/stationary_tpr/README.md): seeds S..S+N−1 (default S = 1) at
//! the first ARW and S+N..S+2N−1 at the second, so that the two campaigns are
//! independent samples; both methods see the same seeds. It records φ and the north/east
//! error every 15 min. Per time it writes the sample mean and standard
//! deviation with the standard error of that σ, estimated from the sample's
//! own fourth moment: SE(s)/s = √((m₄/s⁴ − 1)/(4N)) (≈ 1/√(2N) when Gaussian).
//! `--mc-csv FILE` reuses such a file instead of running the Monte Carlo.
//!
//! Then it runs the covariance analysis of the same scenarios and writes
//! `covariance_check.md` (the comparison table: σ of φ_U just after t₂ and of
//! north/east at 6, 27 and 51 h after t₂), `covariance_mc.csv` and
//! `covariance_cov.csv` into DIR (default examples/stationary_tpr/out/).
//! `plot_covariance.py` draws the σ envelopes over the Monte Carlo spread.

use drins::covariance::{self, CovRow};
use drins::montecarlo::run_scenario;
use drins::reset::ResetMethod;
use drins::units::{ARCMIN, HOUR_S};
use drins::{Scenario, Simulator};
use std::fmt::Write as _;
use std::time::Instant;
// The sample statistics of the validation table (examples/covariance).
#[allow(dead_code)]
#[path = "../covariance/table.rs"]
mod table;
use table::{stat, Stat};

const SCENARIO: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/stationary_tpr/scenario.toml"
);
const DEFAULT_OUT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/stationary_tpr/out");
/// Spacing of the recorded Monte Carlo samples (s).
const SAMPLE_EVERY_S: f64 = 900.0;
/// Checkpoints after t₂ (h).
const AFTER_T2_H: [f64; 3] = [6.0, 27.0, 51.0];
const ARWS: [f64; 2] = [0.003, 0.0007];
const METHODS: [ResetMethod; 2] = [ResetMethod::Conventional, ResetMethod::Tpr];
/// Recorded channels.
const CHANNELS: [&str; 5] = [
    "phi_east_arcmin",
    "phi_north_arcmin",
    "phi_up_arcmin",
    "north_m",
    "east_m",
];

fn flag(args: &[String], name: &str) -> Option<String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

/// One Monte Carlo run: the channels at every SAMPLE_EVERY_S.
/// The errors at every SAMPLE_EVERY_S of one run, from its record points.
fn observe(rows: &mut Vec<[f64; 5]>, sim: &Simulator) {
    let t = sim.time_s();
    let k = (t / SAMPLE_EVERY_S).round();
    if (t - k * SAMPLE_EVERY_S).abs() < 1e-6 {
        let e = sim.errors();
        rows.push([
            e.phi_n.x / ARCMIN,
            e.phi_n.y / ARCMIN,
            e.phi_n.z / ARCMIN,
            e.north_m,
            e.east_m,
        ]);
    }
}

/// Monte Carlo statistics: (arw, method, time_h, n, stats per channel).
type McRow = (f64, String, f64, usize, [Stat; 5]);

fn monte_carlo(
    base: &Scenario,
    runs: u64,
    seed_base: u64,
    threads: usize,
) -> Result<Vec<McRow>, String> {
    let mut out = Vec::new();
    for (i, arw) in ARWS.into_iter().enumerate() {
        let first = seed_base + i as u64 * runs;
        let seeds: Vec<u64> = (first..first + runs).collect();
        for method in METHODS {
            let t = Instant::now();
            let mut sc = base.clone();
            sc.sim.gyro.arw_deg_per_sqrt_h = arw;
            sc.sim.reset.method = method;
            // Seeds in batches advancing together (drins::montecarlo::run_scenario).
            let res: Vec<Result<Vec<[f64; 5]>, String>> =
                run_scenario(&sc, &seeds, threads, |_| Vec::new(), observe)
                    .into_iter()
                    .map(|r| r.map(|(_, _, rows)| rows).map_err(|e| e.to_string()))
                    .collect();
            let res = res.into_iter().collect::<Result<Vec<_>, _>>()?;
            eprintln!(
                "[MC ARW {arw} {}] {runs} runs in {:.1} s",
                method.name(),
                t.elapsed().as_secs_f64()
            );
            let times = res[0].len();
            for k in 0..times {
                let st: Vec<Stat> = (0..5)
                    .map(|c| stat(&res.iter().map(|r| r[k][c]).collect::<Vec<_>>()))
                    .collect();
                out.push((
                    arw,
                    method.name().to_string(),
                    k as f64 * SAMPLE_EVERY_S / HOUR_S,
                    res.len(),
                    [st[0], st[1], st[2], st[3], st[4]],
                ));
            }
        }
    }
    Ok(out)
}

fn write_mc(path: &str, rows: &[McRow]) -> Result<(), String> {
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("cannot write {path}: {e}"))?;
    let mut header = vec![
        "gyro_arw_deg_per_sqrt_h".to_string(),
        "method".into(),
        "time_h".into(),
        "runs".into(),
    ];
    for c in CHANNELS {
        header.push(format!("mean_{c}"));
        header.push(format!("sigma_{c}"));
        header.push(format!("sigma_se_{c}"));
    }
    w.write_record(&header).map_err(|e| e.to_string())?;
    for (arw, m, t, n, st) in rows {
        let mut rec = vec![
            format!("{arw}"),
            m.clone(),
            format!("{t:.6}"),
            n.to_string(),
        ];
        for s in st {
            rec.push(format!("{:.9e}", s.mean));
            rec.push(format!("{:.9e}", s.sigma));
            rec.push(format!("{:.9e}", s.sigma_se));
        }
        w.write_record(&rec).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())
}

fn read_mc(path: &str) -> Result<Vec<McRow>, String> {
    let mut r = csv::Reader::from_path(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    let mut out = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| format!("{path}: {e}"))?;
        let f = |i: usize| -> Result<f64, String> {
            rec[i]
                .parse::<f64>()
                .map_err(|e| format!("{path}: field {i} {:?}: {e}", &rec[i]))
        };
        let mut st = [Stat {
            mean: 0.0,
            sigma: 0.0,
            sigma_se: 0.0,
        }; 5];
        for (c, s) in st.iter_mut().enumerate() {
            *s = Stat {
                mean: f(4 + 3 * c)?,
                sigma: f(5 + 3 * c)?,
                sigma_se: f(6 + 3 * c)?,
            };
        }
        out.push((
            f(0)?,
            rec[1].to_string(),
            f(2)?,
            rec[3].parse().map_err(|e| format!("{path}: runs: {e}"))?,
            st,
        ));
    }
    Ok(out)
}

fn main() {
    if let Err(e) = real_main() {
        eprintln!("covariance_check: {e}");
        std::process::exit(1);
    }
}

fn real_main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs: u64 = flag(&args, "--runs")
        .map(|s| s.parse().map_err(|e| format!("--runs: {e}")))
        .transpose()?
        .unwrap_or(200);
    let seed_base: u64 = flag(&args, "--seed-base")
        .map(|s| s.parse().map_err(|e| format!("--seed-base: {e}")))
        .transpose()?
        .unwrap_or(1);
    let rate: f64 = flag(&args, "--rate")
        .map(|s| s.parse().map_err(|e| format!("--rate: {e}")))
        .transpose()?
        .unwrap_or(5.0);
    let threads: usize = flag(&args, "--threads")
        .map(|s| s.parse().map_err(|e| format!("--threads: {e}")))
        .transpose()?
        .unwrap_or(0);
    let out = flag(&args, "--out").unwrap_or_else(|| DEFAULT_OUT.into());
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {out}: {e}"))?;
    let mut base = Scenario::from_path(SCENARIO).map_err(|e| e.to_string())?;
    base.sim.imu_rate_hz = rate;
    let mc = match flag(&args, "--mc-csv") {
        Some(p) => read_mc(&p)?,
        None => {
            let t = Instant::now();
            let mc = monte_carlo(&base, runs, seed_base, threads)?;
            eprintln!("Monte Carlo: {:.1} s", t.elapsed().as_secs_f64());
            write_mc(&format!("{out}/covariance_mc.csv"), &mc)?;
            mc
        }
    };
    compare(&base, &mc, &out)
}

/// The covariance rows of one ARW and method.
fn cov_rows(base: &Scenario, arw: f64, method: ResetMethod) -> Result<Vec<CovRow>, String> {
    let mut s = base.clone();
    s.sim.gyro.arw_deg_per_sqrt_h = arw;
    s.run.output_interval_s = SAMPLE_EVERY_S;
    let mut r = covariance::analyse(&s, &[method]).map_err(|e| e.to_string())?;
    Ok(r.remove(0).1)
}

fn compare(base: &Scenario, mc: &[McRow], out: &str) -> Result<(), String> {
    let t2_h = base.sim.reset.fix_times_h[1];
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# Covariance analysis vs Monte Carlo (stationary §4.3 scenario)\n"
    );
    let _ = writeln!(md, "| gyro ARW (deg/√h) | method | quantity | covariance σ | Monte Carlo σ ± SE (runs) | cov/MC − 1 | within 10 % |");
    let _ = writeln!(md, "|---|---|---|---:|---:|---:|---|");
    let mut cov_csv =
        csv::Writer::from_path(format!("{out}/covariance_cov.csv")).map_err(|e| e.to_string())?;
    let mut header = false;
    let mut worst: f64 = 0.0;
    for arw in ARWS {
        for method in METHODS {
            let t = Instant::now();
            let rows = cov_rows(base, arw, method)?;
            eprintln!(
                "covariance ARW {arw} {}: {:.3} s",
                method.name(),
                t.elapsed().as_secs_f64()
            );
            for r in &rows {
                if !header {
                    let mut h = vec!["gyro_arw_deg_per_sqrt_h".to_string(), "method".into()];
                    h.extend(CovRow::HEADER.iter().map(|s| s.to_string()));
                    cov_csv.write_record(&h).map_err(|e| e.to_string())?;
                    header = true;
                }
                let mut rec = vec![format!("{arw}"), method.name().to_string()];
                rec.extend(r.values().iter().map(|v| format!("{v:.9e}")));
                cov_csv.write_record(&rec).map_err(|e| e.to_string())?;
            }
            let at = |t_h: f64| -> Result<(&CovRow, &McRow), String> {
                let c = rows
                    .iter()
                    .find(|r| (r.time_h - t_h).abs() < 1e-6)
                    .ok_or(format!("no covariance row at {t_h} h"))?;
                let m = mc
                    .iter()
                    .find(|m| m.0 == arw && m.1 == method.name() && (m.2 - t_h).abs() < 1e-6)
                    .ok_or(format!("no Monte Carlo row at {t_h} h"))?;
                Ok((c, m))
            };
            let mut checks = vec![(t2_h, "σ φ_U just after t₂ (′)", 2usize)];
            for w in AFTER_T2_H {
                checks.push((t2_h + w, "σ north", 3));
                checks.push((t2_h + w, "σ east", 4));
            }
            for (t_h, name, ch) in checks {
                let (c, m) = at(t_h)?;
                let cs = [
                    c.sigma_phi_east_arcmin,
                    c.sigma_phi_north_arcmin,
                    c.sigma_phi_up_arcmin,
                    c.sigma_north_m,
                    c.sigma_east_m,
                ][ch];
                let ms = m.4[ch];
                let rel = cs / ms.sigma - 1.0;
                worst = worst.max(rel.abs());
                let label = if ch == 2 {
                    name.to_string()
                } else {
                    format!("{name} at t₂ + {} h (m)", t_h - t2_h)
                };
                let _ = writeln!(
                    md,
                    "| {arw} | {} | {label} | {cs:.4} | {:.4} ± {:.4} ({}) | {:+.1} % | {} |",
                    method.name(),
                    ms.sigma,
                    ms.sigma_se,
                    m.3,
                    100.0 * rel,
                    if rel.abs() <= 0.10 { "yes" } else { "no" }
                );
            }
        }
    }
    cov_csv.flush().map_err(|e| e.to_string())?;
    let _ = writeln!(md, "\nLargest |cov/MC − 1|: {:.1} %.", 100.0 * worst);
    print!("{md}");
    let path = format!("{out}/covariance_check.md");
    std::fs::write(&path, &md).map_err(|e| format!("cannot write {path}: {e}"))?;
    eprintln!("wrote {path}");
    Ok(())
}
