//! The stationary TPR simulation of Zheng et al. 2015, §4.3 (Figs 7–9):
//! conventional reset vs Twice Position-fix Reset, same seed, for
//!
//! (a) a noise-free run (gyro ARW, accel VRW and encoder noise = 0),
//! (b) the seeded noisy run (seed 1, the scenario file as it is),
//! (c) Monte Carlo campaigns (seeds 1..N, both methods) at gyro ARW
//!     3e-3 deg/√h (the paper's §4.3 value) and 7e-4 deg/√h (Table 1).
//!
//! ```text
//! cargo run --release --example stationary_tpr -- [--runs N] [--out DIR] [--quick] [--rate-check K] [--skip-single]
//! ```
//!
//! Writes into DIR (default examples/stationary_tpr/out/):
//! `timeseries_noise_free.csv`, `timeseries_seed1.csv` (both methods side by
//! side, every 5 min), `montecarlo_runs.csv` (one row per campaign, method and
//! seed), `rate_check.csv`, and `results.md` (median and P90 tables).
//! Progress goes to stderr, the tables to stdout. `plot.py` makes the figures.

use drins::metrics::TprMetricsBuilder;
use drins::montecarlo::{quantile, run_scenarios, run_seeds};
use drins::reset::ResetMethod;
use drins::runner::run;
use drins::units::{ARCMIN, ARCSEC, HOUR_S};
use drins::{Scenario, Simulator};
use std::fmt::Write as _;
use std::io::Write as _;

use std::time::Instant;

const SCENARIO: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/stationary_tpr/scenario.toml"
);
const DEFAULT_OUT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/stationary_tpr/out");
/// Windows after t₂ over which the maximum radial error is taken (h).
const WINDOWS_H: [f64; 3] = [6.0, 27.0, 51.0];
/// Decimation of the time-series CSVs (s).
const SERIES_EVERY_S: f64 = 300.0;
/// IMU rate of the Monte Carlo runs (Hz).
///
/// At rest the ideal IMU increments are exact at any rate (they come from
/// inverting the strapdown equations on the internal truth, and the
/// turntable's single-axis 180° flips have no coning), and the white noises
/// are given as root PSDs (per-sample σ = N/√Δt), so the random walk they
/// drive — and every statistic of the errors below — does not depend on the
/// rate. 20 Hz instead of the scenario's 200 Hz makes a 72-h run ~10× cheaper.
/// `--rate-check K` verifies the claim: noise-free metrics at 20 vs 50 Hz,
/// and the median/P90 of K seeds at 20 vs 50 Hz (written to rate_check.csv).
const MC_RATE_HZ: f64 = 20.0;

fn flag(args: &[String], name: &str) -> Option<String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

/// The per-run metrics of one method.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Metrics {
    /// |φ_U| at the first output at or after t₂ (the TPR correction applied) (arcmin).
    phi_up_after_t2: f64,
    /// φ_U one output interval before t₂ (the true azimuth error at t₂⁻) (arcmin).
    phi_up_before_t2: f64,
    /// Max radial error over (t₂, t₂ + W] for W in WINDOWS_H (m).
    max_radial: [f64; 3],
    /// The TPR estimate (arcmin), NaN for conventional.
    estimate: f64,
}

fn scenario_for(base: &Scenario, method: ResetMethod, seed: u64) -> Scenario {
    let mut s = base.clone();
    s.sim.reset.method = method;
    s.sim.seed = seed;
    s
}

fn noise_free(mut s: Scenario) -> Scenario {
    s.sim.gyro.arw_deg_per_sqrt_h = 0.0;
    s.sim.accel.vrw_ug_per_sqrt_hz = 0.0;
    s.sim.turntable.encoder_noise_arcsec = 0.0;
    s
}

/// Runs `s`, computing the metrics; `series` (if given) receives a row
/// every SERIES_EVERY_S.
fn run_metrics(s: &Scenario, mut series: Option<&mut Vec<[f64; 7]>>) -> Result<Metrics, String> {
    let dt_out = s.run.output_interval_s;
    let every = (SERIES_EVERY_S / dt_out).round().max(1.0) as u64;
    let mut acc = TprMetricsBuilder::for_fix_times(&s.sim.reset.fix_times_h, &WINDOWS_H)
        .ok_or("the scenario needs two fixes")?;
    let mut k = 0u64;
    let (sim, _) = run(
        s,
        |sim: &Simulator| {
            acc.observe(sim);
            if let Some(rows) = series.as_deref_mut() {
                if k % every == 0 {
                    let e = sim.errors();
                    rows.push([
                        sim.time_s() / HOUR_S,
                        e.phi_n.z / ARCMIN,
                        e.north_m,
                        e.east_m,
                        e.radial_m,
                        e.dlat_rad / ARCSEC,
                        e.dlon_rad / ARCSEC,
                    ]);
                }
            }
            k += 1;
        },
        |_| {},
    )
    .map_err(|e| e.to_string())?;
    Ok(metrics_of(acc, &sim))
}

/// The figures of a finished run from its metrics builder.
fn metrics_of(acc: TprMetricsBuilder, sim: &Simulator) -> Metrics {
    let m = acc.finish(sim);
    Metrics {
        phi_up_after_t2: m.phi_up_after_t2_rad.abs() / ARCMIN,
        phi_up_before_t2: m.phi_up_before_t2_rad / ARCMIN,
        max_radial: [m.max_radial_m[0], m.max_radial_m[1], m.max_radial_m[2]],
        estimate: m.estimate_rad.map_or(f64::NAN, |x| x / ARCMIN),
    }
}

/// Runs conventional and TPR with the same seed, in two threads, and writes
/// the side-by-side time series.
fn single_pair(base: &Scenario, label: &str, path: &str) -> Result<(Metrics, Metrics), String> {
    let t = Instant::now();
    eprintln!(
        "[{label}] conventional + TPR, {} h at {} Hz ...",
        base.run.duration_h, base.sim.imu_rate_hz
    );
    let (mut sc, mut st) = (Vec::new(), Vec::new());
    let (c, p) = std::thread::scope(|scope| {
        let a = scope.spawn(|| {
            run_metrics(
                &scenario_for(base, ResetMethod::Conventional, base.sim.seed),
                Some(&mut sc),
            )
        });
        let b = scope.spawn(|| {
            run_metrics(
                &scenario_for(base, ResetMethod::Tpr, base.sim.seed),
                Some(&mut st),
            )
        });
        (a.join().expect("thread"), b.join().expect("thread"))
    });
    let (c, p) = (c?, p?);
    let mut w = csv::Writer::from_path(path).map_err(|e| format!("cannot write {path}: {e}"))?;
    let cols = [
        "phi_up_arcmin",
        "north_m",
        "east_m",
        "radial_m",
        "lat_err_arcsec",
        "lon_err_arcsec",
    ];
    let mut head = vec!["time_h".to_string()];
    for m in ["conv", "tpr"] {
        head.extend(cols.iter().map(|c| format!("{m}_{c}")));
    }
    w.write_record(&head).map_err(|e| e.to_string())?;
    for (a, b) in sc.iter().zip(&st) {
        let mut row = vec![format!("{:.6}", a[0])];
        row.extend(a[1..].iter().chain(&b[1..]).map(|x| format!("{x:.6e}")));
        w.write_record(&row).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())?;
    eprintln!(
        "[{label}] done in {:.1} s: |φ_U| after t2 conv {:.4}' TPR {:.4}'; max radial 51 h conv {:.1} m TPR {:.1} m; estimate {:.4}' vs true {:.4}'",
        t.elapsed().as_secs_f64(),
        c.phi_up_after_t2,
        p.phi_up_after_t2,
        c.max_radial[2],
        p.max_radial[2],
        p.estimate,
        p.phi_up_before_t2
    );
    Ok((c, p))
}

/// One Monte Carlo campaign: both methods for every seed (2·N runs on all cores).
fn campaign(
    base: &Scenario,
    label: &str,
    seeds: &[u64],
) -> Result<(Vec<Metrics>, Vec<Metrics>, f64), String> {
    let scenarios: Vec<Scenario> = seeds
        .iter()
        .flat_map(|&seed| {
            [ResetMethod::Conventional, ResetMethod::Tpr].map(|m| scenario_for(base, m, seed))
        })
        .collect();
    let total = scenarios.len();
    let t = Instant::now();
    eprintln!(
        "[{label}] {} seeds × 2 methods at {MC_RATE_HZ} Hz on all cores, in batches advancing together ...",
        seeds.len()
    );
    let res = run_scenarios(
        &scenarios,
        0,
        |k| TprMetricsBuilder::for_fix_times(&scenarios[k].sim.reset.fix_times_h, &WINDOWS_H),
        |acc, sim| {
            if let Some(a) = acc.as_mut() {
                a.observe(sim)
            }
        },
    )
    .into_iter()
    .map(|r| {
        let (sim, _, acc) = r.map_err(|e| e.to_string())?;
        Ok(metrics_of(acc.ok_or("the scenario needs two fixes")?, &sim))
    });
    let jobs = 0..total;
    let secs = t.elapsed().as_secs_f64();
    let (mut conv, mut tpr) = (Vec::new(), Vec::new());
    for (j, r) in jobs.zip(res) {
        let m = r.map_err(|e: String| format!("{label}, job {j}: {e}"))?;
        if j % 2 == 0 {
            conv.push(m)
        } else {
            tpr.push(m)
        }
    }
    eprintln!(
        "[{label}] {total} runs in {secs:.1} s ({:.2} s per run per core)",
        secs * rayon::current_num_threads() as f64 / total as f64
    );
    Ok((conv, tpr, secs))
}

fn column(ms: &[Metrics], i: usize) -> Vec<f64> {
    ms.iter()
        .map(|m| match i {
            0 => m.phi_up_after_t2,
            k => m.max_radial[k - 1],
        })
        .collect()
}

const METRICS: [&str; 4] = [
    "\\|φ_U\\| after t₂ (′)",
    "max radial 6 h after t₂ (m)",
    "max radial 27 h after t₂ (m)",
    "max radial 51 h after t₂ (m)",
];

/// The markdown table of one campaign.
fn table(conv: &[Metrics], tpr: &[Metrics]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "| metric | conventional median | conventional P90 | TPR median | TPR P90 | median ratio conv/TPR | P90 ratio conv/TPR |");
    let _ = writeln!(s, "|---|---:|---:|---:|---:|---:|---:|");
    for (i, name) in METRICS.iter().enumerate() {
        let (c, t) = (column(conv, i), column(tpr, i));
        let (cm, c9, tm, t9) = (
            quantile(&c, 0.5),
            quantile(&c, 0.9),
            quantile(&t, 0.5),
            quantile(&t, 0.9),
        );
        let f = |x: f64| {
            if i == 0 {
                format!("{x:.4}")
            } else {
                format!("{x:.1}")
            }
        };
        let _ = writeln!(
            s,
            "| {name} | {} | {} | {} | {} | {:.2} | {:.2} |",
            f(cm),
            f(c9),
            f(tm),
            f(t9),
            cm / tm,
            c9 / t9
        );
    }
    let err: Vec<f64> = tpr
        .iter()
        .map(|m| (m.estimate - m.phi_up_before_t2).abs())
        .collect();
    let truth: Vec<f64> = tpr.iter().map(|m| m.phi_up_before_t2.abs()).collect();
    let _ = writeln!(
        s,
        "\nTPR estimate error |φ̂_U − φ_U(t₂⁻)|: median {:.4}′, P90 {:.4}′ (true |φ_U(t₂⁻)|: median {:.4}′, P90 {:.4}′).",
        quantile(&err, 0.5),
        quantile(&err, 0.9),
        quantile(&truth, 0.5),
        quantile(&truth, 0.9)
    );
    s
}

fn main() {
    if let Err(e) = real_main() {
        eprintln!("stationary_tpr: {e}");
        std::process::exit(1);
    }
}

fn real_main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--help" || a == "-h") {
        eprintln!("usage: stationary_tpr [--runs N] [--out DIR] [--quick] [--rate-check K] [--skip-single]");
        return Ok(());
    }
    let quick = args.iter().any(|a| a == "--quick");
    let runs: u64 = flag(&args, "--runs")
        .map(|s| s.parse().map_err(|e| format!("--runs: {e}")))
        .transpose()?
        .unwrap_or(if quick { 8 } else { 200 });
    let rate_check: u64 = flag(&args, "--rate-check")
        .map(|s| s.parse().map_err(|e| format!("--rate-check: {e}")))
        .transpose()?
        .unwrap_or(if quick { 0 } else { 8 });
    let out = flag(&args, "--out").unwrap_or_else(|| DEFAULT_OUT.into());
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {out}: {e}"))?;
    let base = Scenario::from_path(SCENARIO).map_err(|e| e.to_string())?;
    let t_all = Instant::now();
    let mut md = String::new();
    let _ = writeln!(md, "# Stationary TPR (Zheng et al. 2015 §4.3): results\n");
    let _ = writeln!(
        md,
        "Scenario `examples/stationary_tpr/scenario.toml`: Wuhan, at rest, φ₀ = (0′, 0′, 1′), fixes at {:?} h, {} h in all, velocity damping ζ = {}.\n",
        base.sim.reset.fix_times_h, base.run.duration_h, base.sim.damping.ratio
    );

    // (a) noise-free and (b) seed-1 runs at the scenario's rate (--quick: 20 Hz).
    let mut single = base.clone();
    if quick {
        single.sim.imu_rate_hz = MC_RATE_HZ;
    }
    let skip_single = args.iter().any(|a| a == "--skip-single");
    let path = format!("{out}/results.md");
    let write_md =
        |md: &str| std::fs::write(&path, md).map_err(|e| format!("cannot write {path}: {e}"));
    if !skip_single {
        let (nc, nt) = single_pair(
            &noise_free(single.clone()),
            "noise-free",
            &format!("{out}/timeseries_noise_free.csv"),
        )?;
        let (sc, st) = single_pair(&single, "seed 1", &format!("{out}/timeseries_seed1.csv"))?;
        let _ = writeln!(md, "## Single runs ({} Hz)\n", single.sim.imu_rate_hz);
        let _ = writeln!(md, "| run | method | \\|φ_U\\| after t₂ (′) | max radial 6 h (m) | 27 h (m) | 51 h (m) | TPR estimate (′) | true φ_U(t₂⁻) (′) |");
        let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|---:|");
        for (run_name, c, t) in [("noise-free", &nc, &nt), ("seed 1, ARW 3e-3", &sc, &st)] {
            for (name, m) in [("conventional", c), ("TPR", t)] {
                let _ = writeln!(
                    md,
                    "| {run_name} | {name} | {:.4} | {:.1} | {:.1} | {:.1} | {} | {:.4} |",
                    m.phi_up_after_t2,
                    m.max_radial[0],
                    m.max_radial[1],
                    m.max_radial[2],
                    if m.estimate.is_nan() {
                        "—".to_string()
                    } else {
                        format!("{:.4}", m.estimate)
                    },
                    m.phi_up_before_t2
                );
            }
        }
        write_md(&md)?;
    }

    // (c) Monte Carlo at 20 Hz.
    let mut mc = base.clone();
    mc.sim.imu_rate_hz = MC_RATE_HZ;
    let seeds: Vec<u64> = (1..=runs).collect();
    let mut w =
        csv::Writer::from_path(format!("{out}/montecarlo_runs.csv")).map_err(|e| e.to_string())?;
    w.write_record([
        "gyro_arw_deg_per_sqrt_h",
        "method",
        "seed",
        "phi_up_after_t2_arcmin",
        "phi_up_before_t2_arcmin",
        "max_radial_6h_m",
        "max_radial_27h_m",
        "max_radial_51h_m",
        "tpr_estimate_arcmin",
    ])
    .map_err(|e| e.to_string())?;
    let mut timings = Vec::new();
    for arw in [0.003, 0.0007] {
        let mut s = mc.clone();
        s.sim.gyro.arw_deg_per_sqrt_h = arw;
        let label = format!("MC ARW {arw}");
        let (conv, tpr, secs) = campaign(&s, &label, &seeds)?;
        timings.push((arw, secs));
        for (name, ms) in [("conventional", &conv), ("tpr", &tpr)] {
            for (seed, m) in seeds.iter().zip(ms.iter()) {
                w.write_record([
                    format!("{arw}"),
                    name.to_string(),
                    seed.to_string(),
                    format!("{:.6}", m.phi_up_after_t2),
                    format!("{:.6}", m.phi_up_before_t2),
                    format!("{:.4}", m.max_radial[0]),
                    format!("{:.4}", m.max_radial[1]),
                    format!("{:.4}", m.max_radial[2]),
                    format!("{:.6}", m.estimate),
                ])
                .map_err(|e| e.to_string())?;
            }
        }
        let _ = writeln!(
            md,
            "\n## Monte Carlo, gyro ARW {arw} deg/√h ({} seeds per method, {MC_RATE_HZ} Hz, accel VRW {} µg/√Hz, encoder noise {}″)\n",
            seeds.len(),
            s.sim.accel.vrw_ug_per_sqrt_hz,
            s.sim.turntable.encoder_noise_arcsec
        );
        md.push_str(&table(&conv, &tpr));
        let _ = writeln!(
            md,
            "\nCampaign wall time: {secs:.1} s for {} runs on {} threads.",
            2 * seeds.len(),
            rayon::current_num_threads()
        );
        w.flush().map_err(|e| e.to_string())?;
        write_md(&md)?;
    }
    w.flush().map_err(|e| e.to_string())?;

    // Rate check: 20 vs 50 Hz.
    if rate_check > 0 {
        let mut rc = String::new();
        let _ = writeln!(rc, "\n## IMU rate check: 20 Hz vs 50 Hz\n");
        let mut wr =
            csv::Writer::from_path(format!("{out}/rate_check.csv")).map_err(|e| e.to_string())?;
        wr.write_record([
            "case",
            "method",
            "rate_hz",
            "phi_up_after_t2_arcmin",
            "max_radial_6h_m",
            "max_radial_27h_m",
            "max_radial_51h_m",
            "tpr_estimate_arcmin",
        ])
        .map_err(|e| e.to_string())?;
        let _ = writeln!(rc, "| case | method | rate (Hz) | \\|φ_U\\| after t₂ (′) | max radial 6 h (m) | 27 h (m) | 51 h (m) |");
        let _ = writeln!(rc, "|---|---|---:|---:|---:|---:|---:|");
        let check_seeds: Vec<u64> = (1..=rate_check).collect();
        for rate in [MC_RATE_HZ, 50.0] {
            let mut s = base.clone();
            s.sim.imu_rate_hz = rate;
            let nf = noise_free(s.clone());
            let jobs = [ResetMethod::Conventional, ResetMethod::Tpr];
            let nfm = run_seeds(&[0, 1], 0, |j| {
                run_metrics(&scenario_for(&nf, jobs[j as usize], 1), None)
            });
            let (conv, tpr, _) = campaign(&s, &format!("rate check {rate} Hz"), &check_seeds)?;
            for (name, m) in [("conventional", &nfm[0]), ("tpr", &nfm[1])] {
                let m = m.as_ref().map_err(|e| e.clone())?;
                let _ = writeln!(
                    rc,
                    "| noise-free | {name} | {rate} | {:.5} | {:.2} | {:.2} | {:.2} |",
                    m.phi_up_after_t2, m.max_radial[0], m.max_radial[1], m.max_radial[2]
                );
                wr.write_record([
                    "noise_free".into(),
                    name.into(),
                    format!("{rate}"),
                    format!("{:.6}", m.phi_up_after_t2),
                    format!("{:.4}", m.max_radial[0]),
                    format!("{:.4}", m.max_radial[1]),
                    format!("{:.4}", m.max_radial[2]),
                    format!("{:.6}", m.estimate),
                ])
                .map_err(|e| e.to_string())?;
            }
            for (name, ms) in [("conventional", &conv), ("tpr", &tpr)] {
                for (q, qn) in [(0.5, "median"), (0.9, "P90")] {
                    let v: Vec<f64> = (0..4).map(|i| quantile(&column(ms, i), q)).collect();
                    let _ = writeln!(
                        rc,
                        "| {} seeds, {qn} | {name} | {rate} | {:.4} | {:.1} | {:.1} | {:.1} |",
                        check_seeds.len(),
                        v[0],
                        v[1],
                        v[2],
                        v[3]
                    );
                    wr.write_record([
                        format!("seeds_1_{}_{qn}", check_seeds.len()),
                        name.into(),
                        format!("{rate}"),
                        format!("{:.6}", v[0]),
                        format!("{:.4}", v[1]),
                        format!("{:.4}", v[2]),
                        format!("{:.4}", v[3]),
                        String::new(),
                    ])
                    .map_err(|e| e.to_string())?;
                }
            }
        }
        wr.flush().map_err(|e| e.to_string())?;
        md.push_str(&rc);
    }
    let _ = writeln!(
        md,
        "\nTotal wall time {:.0} s.",
        t_all.elapsed().as_secs_f64()
    );
    for (arw, secs) in &timings {
        eprintln!("campaign ARW {arw}: {secs:.1} s");
    }
    print!("{md}");
    std::io::stdout().flush().ok();
    write_md(&md)?;
    eprintln!("wrote {out}/ (results.md, timeseries_*.csv, montecarlo_runs.csv)");
    Ok(())
}
