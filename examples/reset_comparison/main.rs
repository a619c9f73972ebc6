//! Comparison of every position-fix reset method of drins — `conventional`,
//! `tpr` (paper eqs 22–25), `tpr_lag`, `tpr_ls`, `kalman` (src/reset/) —
//! with the same seeds, on two scenarios:
//!
//! - `stationary`: the §4.3 scenario (examples/stationary_tpr/scenario.toml,
//!   fixes at 17 h and 21 h): a noise-free run of each method and a Monte
//!   Carlo campaign (seeds 1..N per method) at `MC_RATE_HZ`;
//! - `wuhan_kaifeng`: the 133-h LandVehicle truth played back natively from a
//!   CSV (make_truth_csv.py), Table 1 after calibration, dual_axis_16,
//!   damping, fixes at 72 h and 76 h with 3 m noise: one seeded run of every
//!   method at 200 Hz and a small Monte Carlo at `WK_MC_RATE_HZ`.
//!
//! ```text
//! cargo run --release --example reset_comparison -- [--runs N] [--wk-runs M]
//!     [--scenario stationary|wuhan_kaifeng|wuhan_kaifeng_mc|all] [--out DIR] [--truth-csv PATH] [--threads T]
//!     [--mc-rate HZ]   (stationary Monte Carlo IMU rate, default 20)
//!     [--wk-hours H]   (shortened Wuhan–Kaifeng runs, for smoke tests and timing only)
//! ```
//!
//! Writes into DIR (default examples/reset_comparison/out/): per scenario a
//! time-series CSV (noise-free / seeded runs, every 60 s), the Monte Carlo
//! rows, and a markdown section; `results.md` next to this file collects the
//! sections present in DIR. `plot.py` makes the figures.

use drins::metrics::TprMetricsBuilder;
use drins::montecarlo::{quantile, run_scenarios};
use drins::reset::ResetMethod;
use drins::units::{ARCMIN, HOUR_S};
use drins::{Scenario, Simulator};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

const HERE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/reset_comparison");
const STATIONARY: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/stationary_tpr/scenario.toml"
);
const METHODS: [ResetMethod; 5] = [
    ResetMethod::Conventional,
    ResetMethod::Tpr,
    ResetMethod::TprLag,
    ResetMethod::TprLs,
    ResetMethod::Kalman,
];
/// Windows after t₂ over which the maximum radial error is taken (h).
const WINDOWS_H: [f64; 3] = [6.0, 27.0, 51.0];
/// IMU rate of the stationary runs (Hz). At rest the ideal increments are
/// exact at any rate and the root-PSD noises give rate-independent
/// statistics (see examples/stationary_tpr, `--rate-check`).
const MC_RATE_HZ: f64 = 20.0;
/// IMU rate of the Wuhan–Kaifeng Monte Carlo (Hz). The vehicle moves, so this
/// is *not* exact: the seeded 200-Hz runs are the reference.
const WK_MC_RATE_HZ: f64 = 50.0;
const WK_T1_H: f64 = 72.0;
const WK_T2_H: f64 = 76.0;
const WK_HOURS: f64 = 133.0;

fn flag(args: &[String], name: &str) -> Option<String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

/// Per-run metrics.
#[derive(Debug, Clone, Default)]
struct Metrics {
    /// φ_U at the last output before t₂ (arcmin): the true azimuth error at t₂⁻.
    phi_before: f64,
    /// φ_U at the first output at or after t₂ (arcmin, signed).
    phi_after: f64,
    /// The method's azimuth estimate (arcmin), NaN if none.
    estimate: f64,
    /// Kalman: reported 1σ azimuth after the reset at t₂ (arcmin), else NaN.
    sigma: f64,
    /// Max radial error over t₂ ≤ t ≤ t₂ + W for each window (m); the last
    /// entry is t ≥ t₂ (the rules of `drins::metrics`).
    max_radial: Vec<f64>,
    /// RMS radial error over t ≥ t₂ (m).
    rms_radial: f64,
    resets: u32,
    /// (time_h, φ_U arcmin, radial m) at every output, if requested.
    series: Vec<(f64, f64, f64)>,
}

/// What one run collects at its record points: the metrics builder and, if
/// kept, the (t [h], φ_U [′], radial [m]) series.
struct Observer {
    acc: TprMetricsBuilder,
    keep_series: bool,
    series: Vec<(f64, f64, f64)>,
}

impl Observer {
    fn new(s: &Scenario, keep_series: bool) -> Self {
        Observer {
            acc: TprMetricsBuilder::for_fix_times(&s.sim.reset.fix_times_h, &WINDOWS_H)
                .expect("the scenario needs two fixes"),
            keep_series,
            series: Vec::new(),
        }
    }

    fn observe(&mut self, sim: &Simulator) {
        self.acc.observe(sim);
        if self.keep_series {
            let e = sim.errors();
            self.series
                .push((sim.time_s() / HOUR_S, e.phi_n.z / ARCMIN, e.radial_m));
        }
    }

    fn finish(self, sim: &Simulator) -> Metrics {
        let m = self.acc.finish(sim);
        let mut max_radial = m.max_radial_m;
        max_radial.push(m.max_radial_to_end_m);
        Metrics {
            phi_before: m.phi_up_before_t2_rad / ARCMIN,
            phi_after: m.phi_up_after_t2_rad / ARCMIN,
            estimate: m.estimate_rad.map_or(f64::NAN, |x| x / ARCMIN),
            sigma: m.sigma_rad.map_or(f64::NAN, |x| x / ARCMIN),
            max_radial,
            rms_radial: m.rms_radial_m,
            resets: m.resets,
            series: self.series,
        }
    }
}

/// Runs every (method, seed) pair in parallel, results in (seed, method) order.
fn campaign(
    base: &Scenario,
    seeds: &[u64],
    threads: usize,
    label: &str,
    keep_series: bool,
) -> (Vec<Vec<Metrics>>, f64) {
    let scenarios: Vec<Scenario> = seeds
        .iter()
        .flat_map(|&seed| {
            METHODS.map(|m| {
                let mut s = base.clone();
                s.sim.reset.method = m;
                s.sim.seed = seed;
                s
            })
        })
        .collect();
    let t0 = Instant::now();
    eprintln!(
        "  {label}: {} runs in batches advancing together ...",
        scenarios.len()
    );
    // The methods and seeds share the truth: batches advance together.
    let flat: Vec<Metrics> = run_scenarios(
        &scenarios,
        threads,
        |k| Observer::new(&scenarios[k], keep_series),
        Observer::observe,
    )
    .into_iter()
    .map(|r| {
        let (sim, _, o) = r.unwrap_or_else(|e| panic!("run failed: {e}"));
        o.finish(&sim)
    })
    .collect();
    let wall = t0.elapsed().as_secs_f64();
    let mut per_method: Vec<Vec<Metrics>> = vec![Vec::new(); METHODS.len()];
    for (k, r) in flat.into_iter().enumerate() {
        per_method[k % METHODS.len()].push(r);
    }
    (per_method, wall)
}

fn noise_free(mut s: Scenario) -> Scenario {
    s.sim.gyro.arw_deg_per_sqrt_h = 0.0;
    s.sim.accel.vrw_ug_per_sqrt_hz = 0.0;
    s.sim.turntable.encoder_noise_arcsec = 0.0;
    s
}

fn write_series(path: &Path, res: &[Vec<Metrics>]) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).expect("series CSV"));
    writeln!(f, "method,time_h,phi_up_arcmin,radial_m").unwrap();
    for (mi, runs) in res.iter().enumerate() {
        for &(t, p, r) in &runs[0].series {
            writeln!(f, "{},{t:.6},{p:.6e},{r:.4}", METHODS[mi].name()).unwrap();
        }
    }
}

fn write_mc(path: &Path, res: &[Vec<Metrics>], seeds: &[u64]) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).expect("MC CSV"));
    write!(
        f,
        "method,seed,phi_before_arcmin,phi_after_arcmin,estimate_arcmin,sigma_arcmin"
    )
    .unwrap();
    for w in WINDOWS_H {
        write!(f, ",max_radial_{w}h_m").unwrap();
    }
    writeln!(f, ",max_radial_to_end_m,rms_radial_after_t2_m,resets").unwrap();
    for (mi, runs) in res.iter().enumerate() {
        for (r, seed) in runs.iter().zip(seeds) {
            write!(
                f,
                "{},{seed},{:.6e},{:.6e},{:.6e},{:.6e}",
                METHODS[mi].name(),
                r.phi_before,
                r.phi_after,
                r.estimate,
                r.sigma
            )
            .unwrap();
            for x in &r.max_radial {
                write!(f, ",{x:.4}").unwrap();
            }
            writeln!(f, ",{:.4},{}", r.rms_radial, r.resets).unwrap();
        }
    }
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    (
        mean,
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0)).sqrt(),
    )
}

/// 90 % bootstrap interval (paired resampling of seeds, fixed generator) of
/// median(a) / median(b) − 1.
fn bootstrap_ratio(a: &[f64], b: &[f64]) -> (f64, f64) {
    let n = a.len();
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x % n as u64) as usize
    };
    let mut r: Vec<f64> = (0..2000)
        .map(|_| {
            let idx: Vec<usize> = (0..n).map(|_| next()).collect();
            let qa = quantile(&idx.iter().map(|&i| a[i]).collect::<Vec<_>>(), 0.5);
            let qb = quantile(&idx.iter().map(|&i| b[i]).collect::<Vec<_>>(), 0.5);
            qa / qb - 1.0
        })
        .collect();
    r.sort_by(|p, q| p.total_cmp(q));
    (quantile(&r, 0.05), quantile(&r, 0.95))
}

fn single_table(md: &mut String, res: &[Vec<Metrics>], end_label: &str) {
    let _ = writeln!(md, "| method | φ_U before t₂ ['] | estimate ['] | φ_U after t₂ ['] | max radial 6 h [m] | 27 h [m] | 51 h [m] | {end_label} [m] | RMS radial after t₂ [m] | resets |");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|");
    for (mi, runs) in res.iter().enumerate() {
        let r = &runs[0];
        let _ = writeln!(
            md,
            "| {} | {:.4} | {:.4} | {:.4} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {} |",
            METHODS[mi].name(),
            r.phi_before,
            r.estimate,
            r.phi_after,
            r.max_radial[0],
            r.max_radial[1],
            r.max_radial[2],
            r.max_radial[3],
            r.rms_radial,
            r.resets
        );
    }
}

fn mc_tables(md: &mut String, res: &[Vec<Metrics>], with_end: bool) {
    let n = res[0].len();
    let _ = writeln!(
        md,
        "Median / 90th percentile over {n} seeds (same seeds for every method):\n"
    );
    let mut head = "| method | \\|φ_U\\| after t₂ ['] | max radial 6 h [m] | 27 h [m] | 51 h [m] |"
        .to_string();
    if with_end {
        head.push_str(" t₂ → end [m] |");
    }
    let _ = writeln!(md, "{head}");
    let _ = writeln!(
        md,
        "|---|---|---|---|---|{}",
        if with_end { "---|" } else { "" }
    );
    let cols = if with_end { 4 } else { 3 };
    for (mi, runs) in res.iter().enumerate() {
        let abs: Vec<f64> = runs.iter().map(|r| r.phi_after.abs()).collect();
        let mut row = format!(
            "| {} | {:.4} / {:.4} |",
            METHODS[mi].name(),
            quantile(&abs, 0.5),
            quantile(&abs, 0.9)
        );
        for k in 0..cols {
            let v: Vec<f64> = runs.iter().map(|r| r.max_radial[k]).collect();
            let _ = write!(
                row,
                " {:.1} / {:.1} |",
                quantile(&v, 0.5),
                quantile(&v, 0.9)
            );
        }
        let _ = writeln!(md, "{row}");
    }
    // Residual azimuth distribution and the Kalman σ.
    let _ = writeln!(md, "\nResidual φ_U just after t₂ (signed), and paired comparison with plain `tpr` (max radial over 51 h after t₂):\n");
    let _ = writeln!(md, "| method | mean ['] | std ['] | RMS ['] | reported σ ['] | median max radial 51 h vs tpr (90 % bootstrap) | seeds better than tpr (51 h) |");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|");
    let tpr51: Vec<f64> = res[1].iter().map(|r| r.max_radial[2]).collect();
    for (mi, runs) in res.iter().enumerate() {
        let p: Vec<f64> = runs.iter().map(|r| r.phi_after).collect();
        let (mean, std) = mean_std(&p);
        let rms = (p.iter().map(|x| x * x).sum::<f64>() / p.len() as f64).sqrt();
        let sig = runs[0].sigma;
        let m51: Vec<f64> = runs.iter().map(|r| r.max_radial[2]).collect();
        let (cmp, better) = if mi == 1 {
            ("—".to_string(), "—".to_string())
        } else {
            let rel = quantile(&m51, 0.5) / quantile(&tpr51, 0.5) - 1.0;
            let (lo, hi) = bootstrap_ratio(&m51, &tpr51);
            let b = m51.iter().zip(&tpr51).filter(|(a, t)| a < t).count();
            (
                format!(
                    "{:+.1} % [{:+.1}, {:+.1}]",
                    100.0 * rel,
                    100.0 * lo,
                    100.0 * hi
                ),
                format!("{b}/{n}"),
            )
        };
        let sig_s = if sig.is_finite() {
            format!("{sig:.4}")
        } else {
            "—".into()
        };
        let _ = writeln!(
            md,
            "| {} | {mean:+.4} | {std:.4} | {rms:.4} | {sig_s} | {cmp} | {better} |",
            METHODS[mi].name()
        );
    }
}

fn stationary(out: &Path, runs: u64, threads: usize, mc_rate: f64) -> String {
    let mut base = Scenario::from_path(STATIONARY).expect("stationary scenario");
    base.sim.imu_rate_hz = MC_RATE_HZ;
    let mut md = String::new();
    let _ = writeln!(
        md,
        "## §4.3 stationary (Wuhan, fixes at 17 h and 21 h, 72 h)\n"
    );
    eprintln!("stationary: noise-free runs");
    let (nf, t_nf) = campaign(&noise_free(base.clone()), &[1], threads, "noise-free", true);
    write_series(&out.join("stationary_noise_free_series.csv"), &nf);
    let _ = writeln!(md, "### Noise-free, {MC_RATE_HZ} Hz (gyro ARW, accel VRW, encoder noise = 0; initial φ_U = 1')\n");
    single_table(&mut md, &nf, "t₂ → end (51 h)");
    let _ = writeln!(md, "\nWall time {t_nf:.1} s for the 5 runs.\n");
    if runs > 0 {
        let seeds: Vec<u64> = (1..=runs).collect();
        eprintln!(
            "stationary: Monte Carlo, {runs} seeds x {} methods",
            METHODS.len()
        );
        base.sim.imu_rate_hz = mc_rate;
        let (mc, wall) = campaign(&base, &seeds, threads, "stationary MC", false);
        write_mc(&out.join("stationary_montecarlo.csv"), &mc, &seeds);
        let _ = writeln!(md, "### Monte Carlo, {mc_rate} Hz (the scenario's noise: gyro ARW 3e-3 °/√h, accel VRW 20 µg/√Hz, encoders 18\")\n");
        mc_tables(&mut md, &mc, false);
        let nthreads = if threads == 0 {
            rayon::current_num_threads()
        } else {
            threads
        };
        let _ = writeln!(md, "\nWall time {wall:.0} s for {} runs on {nthreads} threads (shared machine; {:.2} s of wall per run per thread).\n", runs as usize * METHODS.len(), wall * nthreads as f64 / (runs as usize * METHODS.len()) as f64);
    }
    md
}

fn wk_scenario(csv: &Path, rate_hz: f64, hours: f64) -> Scenario {
    let text = format!(
        r#"
[run]
duration_h = {hours}
comm_step_s = 1.0
output_interval_s = 60.0

[truth]
kind = "csv"
path = "{}"

[sim]
seed = 1
imu_rate_hz = {rate_hz}

# Table 1 after calibration: biases and noises of Table 1 (the defaults),
# scale factors and misalignments calibrated out (eqs 10-11).
[sim.gyro]
scale_factor_sigma_ppm = 0.0
misalignment_sigma_arcsec = 0.0

[sim.accel]
scale_factor_sigma_ppm = 0.0
misalignment_sigma_arcsec = 0.0

[sim.turntable]
scheme = "dual_axis_16"

[sim.damping]
enabled = true
ratio = 0.707

[sim.reset]
method = "tpr"
fix_times_h = [{WK_T1_H}, {WK_T2_H}]
fix_noise_m = 3.0
"#,
        csv.display()
    );
    Scenario::from_toml(&text, "wuhan_kaifeng scenario").expect("Wuhan-Kaifeng scenario")
}

fn wuhan_kaifeng(out: &Path, csv: &Path, runs: u64, threads: usize, hours: f64) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "## Wuhan → Kaifeng (133 h LandVehicle truth from CSV, Table 1 after calibration, fixes at 72 h and 76 h, 3 m fix noise)\n");
    md + &wk_single(out, csv, threads, hours) + &wk_mc(out, csv, runs, threads, hours)
}

fn wk_single(out: &Path, csv: &Path, threads: usize, hours: f64) -> String {
    assert!(
        csv.exists(),
        "{} missing: run `.venv/bin/python examples/reset_comparison/make_truth_csv.py` first",
        csv.display()
    );
    let mut md = String::new();
    eprintln!("wuhan_kaifeng: seeded runs at 200 Hz");
    let (single, t_single) = campaign(
        &wk_scenario(csv, 200.0, hours),
        &[1],
        threads,
        "WK seed 1",
        true,
    );
    write_series(&out.join("wuhan_kaifeng_seed1_series.csv"), &single);
    let _ = writeln!(md, "### Seed 1, 200 Hz\n");
    single_table(&mut md, &single, "t₂ → end (57 h)");
    let _ = writeln!(
        md,
        "\nWall time {t_single:.0} s for the 5 runs of {hours} h at 200 Hz.\n"
    );
    md
}

fn wk_mc(out: &Path, csv: &Path, runs: u64, threads: usize, hours: f64) -> String {
    let mut md = String::new();
    if runs > 0 {
        let seeds: Vec<u64> = (1..=runs).collect();
        eprintln!(
            "wuhan_kaifeng: Monte Carlo, {runs} seeds x {} methods at {WK_MC_RATE_HZ} Hz",
            METHODS.len()
        );
        let (mc, wall) = campaign(
            &wk_scenario(csv, WK_MC_RATE_HZ, hours),
            &seeds,
            threads,
            "WK MC",
            false,
        );
        write_mc(&out.join("wuhan_kaifeng_montecarlo.csv"), &mc, &seeds);
        let _ = writeln!(md, "### Monte Carlo, {WK_MC_RATE_HZ} Hz\n");
        mc_tables(&mut md, &mc, true);
        let _ = writeln!(
            md,
            "\nWall time {wall:.0} s for {} runs of {hours} h.\n",
            runs as usize * METHODS.len()
        );
    }
    md
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: u64 = flag(&args, "--runs").map_or(200, |s| s.parse().expect("--runs N"));
    let wk_runs: u64 = flag(&args, "--wk-runs").map_or(20, |s| s.parse().expect("--wk-runs M"));
    let threads: usize = flag(&args, "--threads").map_or(0, |s| s.parse().expect("--threads T"));
    // Shortened Wuhan–Kaifeng runs (smoke tests and timing only: the fixes stay at 72/76 h).
    let wk_hours: f64 =
        flag(&args, "--wk-hours").map_or(WK_HOURS, |s| s.parse().expect("--wk-hours H"));
    // IMU rate of the stationary Monte Carlo (Hz); default MC_RATE_HZ.
    let mc_rate: f64 =
        flag(&args, "--mc-rate").map_or(MC_RATE_HZ, |s| s.parse().expect("--mc-rate HZ"));
    let which = flag(&args, "--scenario").unwrap_or_else(|| "all".into());
    let out = PathBuf::from(flag(&args, "--out").unwrap_or_else(|| format!("{HERE}/out")));
    let csv = PathBuf::from(
        flag(&args, "--truth-csv").unwrap_or_else(|| format!("{HERE}/out/wuhan_kaifeng_truth.csv")),
    );
    std::fs::create_dir_all(&out).expect("output directory");
    let t0 = Instant::now();
    let jobs: Vec<(&str, String)> = match which.as_str() {
        "stationary" => vec![("stationary", stationary(&out, runs, threads, mc_rate))],
        "wuhan_kaifeng" => vec![(
            "wuhan_kaifeng",
            wuhan_kaifeng(&out, &csv, wk_runs, threads, wk_hours),
        )],
        // Only the Wuhan–Kaifeng Monte Carlo (its own section file).
        "wuhan_kaifeng_mc" => vec![(
            "wuhan_kaifeng_mc",
            wk_mc(&out, &csv, wk_runs, threads, wk_hours),
        )],
        "all" => vec![
            ("stationary", stationary(&out, runs, threads, mc_rate)),
            (
                "wuhan_kaifeng",
                wuhan_kaifeng(&out, &csv, wk_runs, threads, wk_hours),
            ),
        ],
        other => panic!("--scenario must be stationary, wuhan_kaifeng or all, got {other}"),
    };
    for (name, md) in &jobs {
        std::fs::write(out.join(format!("results_{name}.md")), md).expect("section");
        println!("{md}");
    }
    // results.md next to this file: every section present in `out`.
    let mut all = String::from("# Reset comparison — results\n\nGenerated by `cargo run --release --example reset_comparison`; see README.md. Angles in arcmin ('), signed φ_U > 0 ⇔ INS heading too large.\n\n");
    for name in ["stationary", "wuhan_kaifeng", "wuhan_kaifeng_mc"] {
        if let Ok(s) = std::fs::read_to_string(out.join(format!("results_{name}.md"))) {
            all.push_str(&s);
            all.push('\n');
        }
    }
    if out == Path::new(&format!("{HERE}/out")) {
        std::fs::write(format!("{HERE}/results.md"), &all).expect("results.md");
    } else {
        std::fs::write(out.join("results.md"), &all).expect("results.md");
    }
    eprintln!("done in {:.0} s", t0.elapsed().as_secs_f64());
}
