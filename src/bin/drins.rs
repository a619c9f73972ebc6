//! `drins` command line: run a scenario file, write a results CSV, print a summary.
//!
//! ```text
//! drins run <scenario.toml|json> [--out results.csv] [--quiet]
//! drins montecarlo <scenario> --runs N [--seed-base S] [--threads T] [--shard i/N] [--out runs.csv]
//! drins merge <a.csv> <b.csv> ... [--out all.csv]   # shard outputs -> one CSV sorted by seed
//! drins covariance <scenario> --out cov.csv [--methods tpr,conventional,...]   # mean and 1σ, no Monte Carlo
//! drins defaults            # print the default scenario as TOML
//! ```

use drins::covariance;
use drins::montecarlo::{quantile, run_seeds, shard_seeds};
use drins::reset::ResetMethod;
use drins::runner::{run, Record};
use drins::Scenario;
use std::process::ExitCode;

fn usage() -> ExitCode {
    eprintln!(
        "usage:\n  drins run <scenario.toml|json> [--out results.csv] [--quiet]\n  \
         drins montecarlo <scenario> --runs N [--seed-base S] [--threads T] [--shard i/N] [--out runs.csv]\n  \
         drins merge <a.csv> <b.csv> ... [--out all.csv]\n  \
         drins covariance <scenario> --out cov.csv [--methods tpr,conventional,...]\n  \
         drins defaults"
    );
    ExitCode::from(2)
}

fn flag(args: &[String], name: &str) -> Option<String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("run") if args.len() >= 2 => cmd_run(&args[1], &args[2..]),
        Some("montecarlo") if args.len() >= 2 => cmd_montecarlo(&args[1], &args[2..]),
        Some("merge") if args.len() >= 2 => cmd_merge(&args[1..]),
        Some("covariance") if args.len() >= 2 => cmd_covariance(&args[1], &args[2..]),
        Some("defaults") => toml::to_string(&Scenario::default())
            .map(|s| print!("{s}"))
            .map_err(|e| e.to_string()),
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
    let mut writer =
        csv::Writer::from_path(&out).map_err(|e| format!("cannot write {out}: {e}"))?;
    let mut write_err: Option<String> = None;
    let bar = if quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(1000)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {wide_bar} {percent}% simulated, eta {eta}",
        )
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
    println!(
        "simulated             {:.3} h ({} IMU ticks)",
        summary.duration_h, summary.ticks
    );
    println!("max radial error      {:.1} m", summary.max_radial_m);
    println!("final radial error    {:.1} m", summary.final_radial_m);
    println!(
        "max |phi_U|           {:.4} arcmin",
        summary.max_abs_phi_up_arcmin
    );
    println!(
        "final phi_U           {:.4} arcmin",
        summary.final_phi_up_arcmin
    );
    println!(
        "final heading error   {:.4} arcmin",
        summary.final_heading_error_arcmin
    );
    println!(
        "max level error       {:.4} arcmin",
        summary.max_abs_level_arcmin
    );
    println!("resets                {}", summary.resets);
    if let Some(est) = summary.tpr_azimuth_estimate_arcmin {
        println!("TPR azimuth estimate  {est:.4} arcmin");
    }
    println!(
        "max tracking error    {:.2e} m",
        summary.max_tracking_error_m
    );
    Ok(())
}

/// Covariance analysis (`drins::covariance`): one CSV with a `method` column.
fn cmd_covariance(path: &str, rest: &[String]) -> Result<(), String> {
    let scenario = Scenario::from_path(path).map_err(|e| e.to_string())?;
    let out = flag(rest, "--out").ok_or("--out FILE.csv is required")?;
    let methods = match flag(rest, "--methods") {
        Some(list) => list
            .split(',')
            .map(|m| {
                serde_json::from_value(serde_json::Value::String(m.trim().into())).map_err(|_| {
                    let known: Vec<&str> = ResetMethod::ALL.iter().map(|m| m.name()).collect();
                    format!(
                        "--methods: unknown method {m:?} (known: {})",
                        known.join(", ")
                    )
                })
            })
            .collect::<Result<Vec<ResetMethod>, String>>()?,
        None => Vec::new(),
    };
    let t = std::time::Instant::now();
    let results = covariance::analyse(&scenario, &methods).map_err(|e| e.to_string())?;
    let file = std::fs::File::create(&out).map_err(|e| format!("cannot write {out}: {e}"))?;
    covariance::write_csv(std::io::BufWriter::new(file), &results)
        .map_err(|e| format!("writing {out}: {e}"))?;
    for (m, rows) in &results {
        let last = rows.last().map(|r| r.sigma_radial_m).unwrap_or(f64::NAN);
        println!(
            "{:<13} {} rows, final sigma_radial {last:.1} m",
            m.name(),
            rows.len()
        );
    }
    println!("results in {out} ({:.3} s)", t.elapsed().as_secs_f64());
    Ok(())
}

fn cmd_montecarlo(path: &str, rest: &[String]) -> Result<(), String> {
    let scenario = Scenario::from_path(path).map_err(|e| e.to_string())?;
    let runs: u64 = flag(rest, "--runs")
        .ok_or("--runs N is required")?
        .parse()
        .map_err(|e| format!("--runs: {e}"))?;
    let base: u64 = flag(rest, "--seed-base")
        .map(|s| s.parse().map_err(|e| format!("--seed-base: {e}")))
        .transpose()?
        .unwrap_or(1);
    let threads: usize = flag(rest, "--threads")
        .map(|s| s.parse().map_err(|e| format!("--threads: {e}")))
        .transpose()?
        .unwrap_or(0);
    let (shard, shards) = match flag(rest, "--shard") {
        Some(s) => {
            let (i, n) = s
                .split_once('/')
                .ok_or_else(|| format!("--shard {s}: expected i/N"))?;
            let (i, n): (u64, u64) = (
                i.parse().map_err(|e| format!("--shard: {e}"))?,
                n.parse().map_err(|e| format!("--shard: {e}"))?,
            );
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
        run(&sc, |_| {}, |_| {})
            .map(|(_, s)| s)
            .map_err(|e| e.to_string())
    });
    let out = flag(rest, "--out").unwrap_or_else(|| "montecarlo.csv".into());
    let mut w = csv::Writer::from_path(&out).map_err(|e| format!("cannot write {out}: {e}"))?;
    w.write_record([
        "seed",
        "max_radial_m",
        "final_radial_m",
        "final_phi_up_arcmin",
        "tpr_azimuth_estimate_arcmin",
    ])
    .map_err(|e| e.to_string())?;
    let mut radial = Vec::new();
    for (seed, r) in seeds.iter().zip(&results) {
        let s = r.as_ref().map_err(|e| format!("seed {seed}: {e}"))?;
        radial.push(s.max_radial_m);
        w.write_record([
            seed.to_string(),
            format!("{:.6}", s.max_radial_m),
            format!("{:.6}", s.final_radial_m),
            format!("{:.6}", s.final_phi_up_arcmin),
            s.tpr_azimuth_estimate_arcmin
                .map(|x| format!("{x:.6}"))
                .unwrap_or_default(),
        ])
        .map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())?;
    println!(
        "runs {} (shard {shard}/{shards}), results in {out}",
        seeds.len()
    );
    print_stats(&radial);
    Ok(())
}

/// The statistics line shared by `montecarlo` and `merge`.
fn print_stats(radial: &[f64]) {
    println!(
        "max radial error: median {:.1} m, 90th percentile {:.1} m",
        quantile(radial, 0.5),
        quantile(radial, 0.9)
    );
}

const MC_HEADER: [&str; 5] = [
    "seed",
    "max_radial_m",
    "final_radial_m",
    "final_phi_up_arcmin",
    "tpr_azimuth_estimate_arcmin",
];

/// Rows of several `drins montecarlo` CSVs, sorted by seed. The fields are
/// kept as written (so a merge of shards is byte-identical to the unsharded
/// file); a seed that occurs twice, a wrong header or a bad row is an error.
fn merge_rows(inputs: &[(String, String)]) -> Result<Vec<(u64, csv::StringRecord)>, String> {
    let mut rows: Vec<(u64, csv::StringRecord, String)> = Vec::new();
    for (name, text) in inputs {
        let mut r = csv::ReaderBuilder::new()
            .has_headers(true)
            .from_reader(text.as_bytes());
        let header = r.headers().map_err(|e| format!("{name}: {e}"))?.clone();
        if header.iter().ne(MC_HEADER.iter().copied()) {
            return Err(format!(
                "{name}: header expected {} but was {}",
                MC_HEADER.join(","),
                header.iter().collect::<Vec<_>>().join(",")
            ));
        }
        for (line, rec) in r.records().enumerate() {
            let rec = rec.map_err(|e| format!("{name}: {e}"))?;
            let seed: u64 = rec[0]
                .parse()
                .map_err(|e| format!("{name}, row {}: seed {:?}: {e}", line + 1, &rec[0]))?;
            rec[1]
                .parse::<f64>()
                .map_err(|e| format!("{name}, seed {seed}: max_radial_m {:?}: {e}", &rec[1]))?;
            rows.push((seed, rec, name.clone()));
        }
    }
    rows.sort_by_key(|r| r.0);
    for w in rows.windows(2) {
        if w[0].0 == w[1].0 {
            return Err(format!(
                "seed {} occurs twice (in {} and {})",
                w[0].0, w[0].2, w[1].2
            ));
        }
    }
    Ok(rows.into_iter().map(|(s, r, _)| (s, r)).collect())
}

fn cmd_merge(rest: &[String]) -> Result<(), String> {
    let out = flag(rest, "--out").unwrap_or_else(|| "montecarlo.csv".into());
    let mut paths = Vec::new();
    let mut i = 0;
    while i < rest.len() {
        if rest[i] == "--out" {
            i += 2;
            continue;
        }
        if rest[i].starts_with("--") {
            return Err(format!("merge: unknown option {}", rest[i]));
        }
        paths.push(rest[i].clone());
        i += 1;
    }
    if paths.is_empty() {
        return Err("merge: no input CSVs".into());
    }
    let inputs = paths
        .iter()
        .map(|p| {
            std::fs::read_to_string(p)
                .map(|t| (p.clone(), t))
                .map_err(|e| format!("cannot read {p}: {e}"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let rows = merge_rows(&inputs)?;
    let mut w = csv::Writer::from_path(&out).map_err(|e| format!("cannot write {out}: {e}"))?;
    w.write_record(MC_HEADER).map_err(|e| e.to_string())?;
    let mut radial = Vec::new();
    for (_, rec) in &rows {
        radial.push(rec[1].parse::<f64>().map_err(|e| e.to_string())?);
        w.write_record(rec).map_err(|e| e.to_string())?;
    }
    w.flush().map_err(|e| e.to_string())?;
    println!(
        "runs {} (merged from {} files), results in {out}",
        rows.len(),
        paths.len()
    );
    print_stats(&radial);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str, rows: &[&str]) -> (String, String) {
        (
            name.into(),
            format!("{}\n{}\n", MC_HEADER.join(","), rows.join("\n")),
        )
    }

    #[test]
    fn merge_sorts_by_seed() {
        let a = file("a.csv", &["1,10.0,1,0.1,", "4,40.0,4,0.4,0.5"]);
        let b = file("b.csv", &["2,20.0,2,0.2,", "3,30.0,3,0.3,0.25"]);
        let rows = merge_rows(&[a, b]).unwrap();
        assert_eq!(
            rows.iter().map(|r| r.0).collect::<Vec<_>>(),
            vec![1, 2, 3, 4]
        );
        assert_eq!(&rows[2].1[4], "0.25");
        assert_eq!(&rows[0].1[4], "");
    }

    #[test]
    fn merge_rejects_duplicate_seed_naming_it() {
        let a = file("a.csv", &["1,10.0,1,0.1,", "7,40.0,4,0.4,"]);
        let b = file("b.csv", &["7,20.0,2,0.2,"]);
        let e = merge_rows(&[a, b]).unwrap_err();
        assert!(
            e.contains("seed 7") && e.contains("a.csv") && e.contains("b.csv"),
            "{e}"
        );
    }

    #[test]
    fn merge_rejects_wrong_header() {
        let e = merge_rows(&[("x.csv".into(), "seed,foo\n1,2\n".into())]).unwrap_err();
        assert!(e.contains("x.csv") && e.contains("header"), "{e}");
    }
}
