//! `drins` command line: run a scenario file, write a results CSV, print a summary.
//!
//! ```text
//! drins run <scenario.toml|json> [--out results.csv] [--quiet]
//! drins montecarlo <scenario> --runs N [--seed-base S] [--threads T] [--shard i/N] [--out runs.csv]
//! drins defaults            # print the default scenario as TOML
//! ```

use drins::montecarlo::{quantile, run_seeds, shard_seeds};
use drins::runner::{run, Record};
use drins::Scenario;
use std::process::ExitCode;

fn usage() -> ExitCode {
    eprintln!(
        "usage:\n  drins run <scenario.toml|json> [--out results.csv] [--quiet]\n  \
         drins montecarlo <scenario> --runs N [--seed-base S] [--threads T] [--shard i/N] [--out runs.csv]\n  \
         drins defaults"
    );
    ExitCode::from(2)
}

fn flag(args: &[String], name: &str) -> Option<String> {
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1).cloned())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("run") if args.len() >= 2 => cmd_run(&args[1], &args[2..]),
        Some("montecarlo") if args.len() >= 2 => cmd_montecarlo(&args[1], &args[2..]),
        Some("defaults") => toml::to_string(&Scenario::default()).map(|s| print!("{s}")).map_err(|e| e.to_string()),
        _ => return usage(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("drins: {e}");
            ExitCode::FAILURE
        }
    }
}

fn cmd_run(path: &str, rest: &[String]) -> Result<(), String> {
    let scenario = Scenario::from_path(path).map_err(|e| e.to_string())?;
    let out = flag(rest, "--out").unwrap_or_else(|| "results.csv".into());
    let quiet = rest.iter().any(|a| a == "--quiet");
    let mut writer = csv::Writer::from_path(&out).map_err(|e| format!("cannot write {out}: {e}"))?;
    let mut write_err: Option<String> = None;
    let bar = if quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(1000) };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{spinner} [{elapsed_precise}] {wide_bar} {percent}% simulated, eta {eta}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let mut last = 0u64;
    let (_sim, summary) = run(
        &scenario,
        |sim| {
            if let Err(e) = writer.serialize(Record::from_sim(sim)) {
                write_err.get_or_insert(e.to_string());
            }
        },
        |f| {
            let p = (f * 1000.0) as u64;
            if p != last {
                last = p;
                bar.set_position(p);
            }
        },
    )
    .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    writer.flush().map_err(|e| e.to_string())?;
    if let Some(e) = write_err {
        return Err(format!("writing {out}: {e}"));
    }
    println!("scenario              {path}");
    println!("results               {out}");
    println!("simulated             {:.3} h ({} IMU ticks)", summary.duration_h, summary.ticks);
    println!("max radial error      {:.1} m", summary.max_radial_m);
    println!("final radial error    {:.1} m", summary.final_radial_m);
    println!("max |phi_U|           {:.4} arcmin", summary.max_abs_phi_up_arcmin);
    println!("final phi_U           {:.4} arcmin", summary.final_phi_up_arcmin);
    println!("final heading error   {:.4} arcmin", summary.final_heading_error_arcmin);
    println!("max level error       {:.4} arcmin", summary.max_abs_level_arcmin);
    println!("resets                {}", summary.resets);
    if let Some(est) = summary.tpr_azimuth_estimate_arcmin {
        println!("TPR azimuth estimate  {est:.4} arcmin");
    }
    println!("max tracking error    {:.2e} m", summary.max_tracking_error_m);
    Ok(())
}

fn cmd_montecarlo(path: &str, rest: &[String]) -> Result<(), String> {
    let scenario = Scenario::from_path(path).map_err(|e| e.to_string())?;
    let runs: u64 = flag(rest, "--runs").ok_or("--runs N is required")?.parse().map_err(|e| format!("--runs: {e}"))?;
    let base: u64 = flag(rest, "--seed-base").map(|s| s.parse().map_err(|e| format!("--seed-base: {e}"))).transpose()?.unwrap_or(1);
    let threads: usize = flag(rest, "--threads").map(|s| s.parse().map_err(|e| format!("--threads: {e}"))).transpose()?.unwrap_or(0);
    let (shard, shards) = match flag(rest, "--shard") {
        Some(s) => {
            let (i, n) = s.split_once('/').ok_or_else(|| format!("--shard {s}: expected i/N"))?;
            let (i, n): (u64, u64) = (i.parse().map_err(|e| format!("--shard: {e}"))?, n.parse().map_err(|e| format!("--shard: {e}"))?);
            if n == 0 || i >= n {
                return Err(format!("--shard {s}: need 0 <= i < N"));
            }
            (i, n)
        }
        None => (0, 1),
    };
    let seeds = shard_seeds(base, runs, shard, shards);
    let results = run_seeds(&seeds, threads, |seed| {
        let mut sc = scenario.clone();
        sc.sim.seed = seed;
        run(&sc, |_| {}, |_| {}).map(|(_, s)| s).map_err(|e| e.to_string())
    });
    let out = flag(rest, "--out").unwrap_or_else(|| "montecarlo.csv".into());
    let mut w = csv::Writer::from_path(&out).map_err(|e| format!("cannot write {out}: {e}"))?;
    w.write_record(["seed", "max_radial_m", "final_radial_m", "final_phi_up_arcmin", "tpr_azimuth_estimate_arcmin"]).map_err(|e| e.to_string())?;
    let mut radial = Vec::new();
    for (seed, r) in seeds.iter().zip(&results) {
        let s = r.as_ref().map_err(|e| format!("seed {seed}: {e}"))?;
        radial.push(s.max_radial_m);
        w.write_record([
            seed.to_string(),
            format!("{:.6}", s.max_radial_m),
            format!("{:.6}", s.final_radial_m),
            format!("{:.6}", s.final_phi_up_arcmin),
            s.tpr_azimuth_estimate_arcmin.map(|x| format!("{x:.6}")).unwrap_or_default(),
        ])
        .map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())?;
    println!("runs {} (shard {shard}/{shards}), results in {out}", seeds.len());
    println!("max radial error: median {:.1} m, 90th percentile {:.1} m", quantile(&radial, 0.5), quantile(&radial, 0.9));
    Ok(())
}
