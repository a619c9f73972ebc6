//! `drins` command line: run a scenario file, write a results CSV, print a summary.
//!
//! ```text
//! drins run <scenario.toml|json> [--out results.csv] [--quiet]
//! drins montecarlo <scenario> --runs N [--seed-base S] [--threads T] [--shard i/N] [--out runs.csv]
//! drins merge <a.csv> <b.csv> ... [--out all.csv]   # shard outputs -> one CSV sorted by seed
//! drins defaults            # print the default scenario as TOML
//! ```
//!
//! Arguments are parsed by clap: `--help` on every subcommand, unknown
//! options and bad values exit 2 with a message. Results are written to a
//! temporary file next to `--out` and renamed over it only when the command
//! succeeds, so a failing run never truncates or half-writes earlier results;
//! a device, FIFO or descriptor (`/dev/null`, `/dev/stdout`) is written
//! through, never replaced (`AtomicOut`).

use clap::{Args, Parser, Subcommand};
use drins::covariance;
use drins::limits::{MAX_RUNS, MAX_THREADS};
use drins::metrics::{TprMetricsBuilder, PAPER_WINDOW_H};
use drins::montecarlo::{for_each_run, quantile, shard_seed_iter};
use drins::reset::ResetMethod;
use drins::runner::{run_threads, Record};
use drins::units::ARCMIN;
use drins::Scenario;
use std::io::Write;
#[cfg(unix)]
use std::os::fd::AsFd;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser, Debug)]
#[command(
    name = "drins",
    version,
    about = "Dual-axis rotational INS simulator (Zheng et al. 2015): run scenarios, Monte Carlo campaigns"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand, Debug)]
enum Cmd {
    /// Run one scenario: results CSV (one row per output interval) and a summary.
    Run(RunArgs),
    /// Run a scenario for many seeds in parallel: one summary row per seed.
    Montecarlo(McArgs),
    /// Merge `drins montecarlo` CSVs (e.g. shards) into one, sorted by seed.
    Merge(MergeArgs),
    /// Linear covariance analysis of the scenario (psi-angle model, eqs 1–3,
    /// with the resets as linear maps): mean and σ of the errors per method.
    Covariance(CovArgs),
    /// Print every scenario field with its default, as TOML.
    Defaults,
}

#[derive(Args, Debug)]
struct RunArgs {
    /// Scenario file (.toml, or .json).
    scenario: String,
    /// Results CSV (written to a temporary file, renamed on success).
    #[arg(long, default_value = "results.csv")]
    out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
    /// Threads: 2 runs the truth halves of the ticks (internal truth, ideal
    /// IMU) on a second thread, ahead of the INS; the results are the same.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..=2))]
    threads: u64,
}

#[derive(Args, Debug)]
struct McArgs {
    /// Scenario file (.toml, or .json).
    scenario: String,
    /// Number of runs (seeds seed-base .. seed-base + runs - 1).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=MAX_RUNS))]
    runs: u64,
    /// First seed.
    #[arg(long, default_value_t = 1)]
    seed_base: u64,
    /// Worker threads (0 = all cores).
    #[arg(long, default_value_t = 0, value_parser = clap::value_parser!(u64).range(0..=MAX_THREADS as u64))]
    threads: u64,
    /// Run only shard i of N (0-based): the seeds k with k mod N = i.
    #[arg(long, value_parser = parse_shard)]
    shard: Option<(u64, u64)>,
    /// Summary CSV (written to a temporary file, renamed on success).
    #[arg(long, default_value = "montecarlo.csv")]
    out: PathBuf,
}

#[derive(Args, Debug)]
struct MergeArgs {
    /// `drins montecarlo` CSVs to merge.
    #[arg(required = true)]
    inputs: Vec<String>,
    /// Merged CSV (written to a temporary file, renamed on success).
    #[arg(long, default_value = "montecarlo.csv")]
    out: PathBuf,
}

#[derive(Args, Debug)]
struct CovArgs {
    /// Scenario file (.toml, or .json); with --from-fmu-params its [run] and
    /// [truth] only (default: the default scenario, at rest in Wuhan for 24 h).
    #[arg(required_unless_present = "from_fmu_params")]
    scenario: Option<String>,
    /// Results CSV with a `method` column (written to a temporary file, renamed on success).
    #[arg(long)]
    out: PathBuf,
    /// Reset methods, comma-separated (default: the scenario's).
    #[arg(long, value_delimiter = ',', value_parser = parse_method)]
    methods: Vec<ResetMethod>,
    /// The [sim] of DualAxisINS.fmu's parameters: a JSON object of FMU
    /// variable names and values (an fmpy `start_values` dict written with
    /// json.dump), on top of the FMU's defaults; each name is mapped to its
    /// scenario key as the FMU's modelDescription.xml states it.
    #[arg(long, value_name = "FILE")]
    from_fmu_params: Option<PathBuf>,
    /// Run length (h), instead of the scenario's `run.duration_h`.
    #[arg(long)]
    hours: Option<f64>,
}

fn parse_method(s: &str) -> Result<ResetMethod, String> {
    serde_json::from_value(serde_json::Value::String(s.trim().into())).map_err(|_| {
        let known: Vec<&str> = ResetMethod::ALL.iter().map(|m| m.name()).collect();
        format!("unknown method {s:?} (known: {})", known.join(", "))
    })
}

fn parse_shard(s: &str) -> Result<(u64, u64), String> {
    let (i, n) = s
        .split_once('/')
        .ok_or_else(|| format!("expected i/N, got {s:?}"))?;
    let i: u64 = i.parse().map_err(|e| format!("shard index {i:?}: {e}"))?;
    let n: u64 = n.parse().map_err(|e| format!("shard count {n:?}: {e}"))?;
    if n == 0 || i >= n {
        return Err(format!("need 0 <= i < N, got {i}/{n}"));
    }
    Ok((i, n))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.cmd {
        Cmd::Run(a) => cmd_run(&a),
        Cmd::Montecarlo(a) => cmd_montecarlo(&a),
        Cmd::Merge(a) => cmd_merge(&a),
        Cmd::Covariance(a) => cmd_covariance(&a),
        Cmd::Defaults => toml::to_string(&Scenario::default())
            .map(|s| print!("{s}"))
            .map_err(|e| e.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("drins: {e}");
            ExitCode::FAILURE
        }
    }
}

/// An output file. `--out` naming a regular file or nothing is written
/// under a temporary name in the directory of the file it names (a symlink
/// followed to its file, so the link stays) and renamed over it by
/// [`commit`](Self::commit); dropped uncommitted, or at SIGINT, SIGTERM,
/// SIGHUP or SIGXFSZ ([`cleanup`]), the temporary file is removed and the
/// target is untouched. Anything else that can be written (a device such as
/// `/dev/null`, a FIFO, a socket, a descriptor such as `/dev/stdout`) is
/// written through and never replaced; a directory or a dangling symlink is
/// refused. Either way `--out` is opened before the command runs, so an
/// unwritable target fails before the work, not after it.
struct AtomicOut {
    /// `--out` as given (for messages).
    shown: String,
    /// The file renamed over, and the temporary file (`None`: written through).
    replace: Option<(PathBuf, PathBuf)>,
    committed: bool,
}

/// What `--out` names, symlinks followed.
enum Target {
    /// A regular file or nothing yet: written to a temporary file, renamed over it.
    Replace(PathBuf),
    /// A device, FIFO, socket or descriptor: opened and written through.
    Through,
    /// `/dev/stdout` or `/dev/stderr` (through `/proc/self/fd/1` or `2`):
    /// written to the process's own descriptor, so the results and the
    /// summary lines follow each other as printed, whatever it is redirected to.
    Std(u8),
}

fn out_target(target: &Path) -> Result<Target, String> {
    let shown = target.display();
    let meta = match std::fs::symlink_metadata(target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Ok(Target::Replace(target.into()))
        }
        Err(e) => return Err(format!("--out {shown}: {e}")),
        Ok(m) => m,
    };
    // A descriptor (/dev/stdout -> /proc/self/fd/1 -> the file or pipe of
    // the shell's redirection) is never replaced: renaming over the file it
    // shows would leave the descriptor on the old one.
    let (mut proc, mut std_fd) = (false, None);
    if meta.file_type().is_symlink() {
        let mut p = target.to_path_buf();
        for _ in 0..40 {
            let Ok(next) = std::fs::read_link(&p) else {
                break;
            };
            p = p.parent().unwrap_or(Path::new("/")).join(next);
            proc |= p.starts_with("/proc");
            for (fd, name) in [(1, "/proc/self/fd/1"), (2, "/proc/self/fd/2")] {
                if p == Path::new(name) {
                    std_fd = Some(fd);
                }
            }
        }
    }
    let followed = match std::fs::metadata(target) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(format!(
                "--out {shown}: a symlink to a missing file (name the file itself)"
            ))
        }
        Err(e) => return Err(format!("--out {shown}: {e}")),
    };
    if followed.is_dir() {
        Err(format!("--out {shown} is a directory (name a file in it)"))
    } else if let Some(fd) = std_fd {
        Ok(Target::Std(fd))
    } else if !followed.is_file() || proc {
        Ok(Target::Through)
    } else if meta.file_type().is_symlink() {
        std::fs::canonicalize(target)
            .map(Target::Replace)
            .map_err(|e| format!("--out {shown}: {e}"))
    } else {
        Ok(Target::Replace(target.into()))
    }
}

impl AtomicOut {
    fn create(target: &Path) -> Result<(Self, std::fs::File), String> {
        let shown = target.display().to_string();
        let through =
            |f: std::io::Result<std::fs::File>| f.map_err(|e| format!("cannot write {shown}: {e}"));
        let file = match out_target(target)? {
            Target::Replace(file) => file,
            other => {
                let f = match other {
                    #[cfg(unix)]
                    Target::Std(1) => through(
                        std::io::stdout()
                            .as_fd()
                            .try_clone_to_owned()
                            .map(Into::into),
                    )?,
                    #[cfg(unix)]
                    Target::Std(_) => through(
                        std::io::stderr()
                            .as_fd()
                            .try_clone_to_owned()
                            .map(Into::into),
                    )?,
                    _ => through(std::fs::OpenOptions::new().write(true).open(target))?,
                };
                return Ok((
                    AtomicOut {
                        shown,
                        replace: None,
                        committed: false,
                    },
                    f,
                ));
            }
        };
        let name = file
            .file_name()
            .ok_or_else(|| format!("--out {shown}: not a file name"))?;
        let mut tmp_name = std::ffi::OsString::from(".");
        tmp_name.push(name);
        tmp_name.push(format!(".tmp-{}", std::process::id()));
        let tmp = file.with_file_name(tmp_name);
        let f = std::fs::File::create(&tmp)
            .map_err(|e| format!("cannot write {shown} (temporary {}): {e}", tmp.display()))?;
        cleanup::arm(&tmp);
        Ok((
            AtomicOut {
                shown,
                replace: Some((file, tmp)),
                committed: false,
            },
            f,
        ))
    }

    fn commit(mut self, f: std::fs::File) -> Result<(), String> {
        let Some((file, tmp)) = &self.replace else {
            self.committed = true;
            return Ok(());
        };
        f.sync_all()
            .map_err(|e| format!("writing {}: {e}", self.shown))?;
        drop(f);
        std::fs::rename(tmp, file)
            .map_err(|e| format!("cannot rename {} to {}: {e}", tmp.display(), file.display()))?;
        cleanup::disarm();
        self.committed = true;
        Ok(())
    }
}

impl Drop for AtomicOut {
    fn drop(&mut self) {
        if let Some((_, tmp)) = &self.replace {
            if !self.committed {
                let _ = std::fs::remove_file(tmp);
                cleanup::disarm();
            }
        }
    }
}

/// Removes the temporary output file when the process is ended by SIGINT,
/// SIGTERM, SIGHUP or SIGXFSZ (file size limit), then ends it by the same
/// signal: the handler only unlinks one path (async-signal-safe) and
/// re-raises with the default action.
#[cfg(unix)]
mod cleanup {
    use std::ffi::{c_char, c_int, CString};
    use std::os::unix::ffi::OsStrExt;
    use std::path::Path;
    use std::sync::atomic::{AtomicPtr, Ordering};
    use std::sync::Once;

    static TMP: AtomicPtr<c_char> = AtomicPtr::new(std::ptr::null_mut());
    const SIGNALS: [c_int; 4] = [libc::SIGINT, libc::SIGTERM, libc::SIGHUP, libc::SIGXFSZ];

    extern "C" fn on_signal(sig: c_int) {
        let p = TMP.swap(std::ptr::null_mut(), Ordering::SeqCst);
        // SAFETY: unlink, signal and raise are async-signal-safe; `p` is a
        // NUL-terminated path leaked by `arm` and never freed once taken here.
        unsafe {
            if !p.is_null() {
                libc::unlink(p);
            }
            libc::signal(sig, libc::SIG_DFL);
            libc::raise(sig);
        }
    }

    /// Remove `tmp` if a signal ends the process before [`disarm`].
    pub fn arm(tmp: &Path) {
        static INSTALL: Once = Once::new();
        INSTALL.call_once(|| {
            for sig in SIGNALS {
                // SAFETY: installs a handler that only does async-signal-safe calls.
                unsafe {
                    libc::signal(sig, on_signal as extern "C" fn(c_int) as libc::sighandler_t)
                };
            }
        });
        let Ok(c) = CString::new(tmp.as_os_str().as_bytes()) else {
            return;
        };
        disarm();
        TMP.store(c.into_raw(), Ordering::SeqCst);
    }

    /// The temporary file was renamed or removed.
    pub fn disarm() {
        let p = TMP.swap(std::ptr::null_mut(), Ordering::SeqCst);
        if !p.is_null() {
            // SAFETY: `p` came from CString::into_raw in `arm` and the swap made it ours.
            drop(unsafe { CString::from_raw(p) });
        }
    }
}

#[cfg(not(unix))]
mod cleanup {
    pub fn arm(_: &std::path::Path) {}
    pub fn disarm() {}
}

/// A CSV writer on an [`AtomicOut`]; `finish` flushes and renames.
fn csv_out(target: &Path) -> Result<(AtomicOut, csv::Writer<std::fs::File>), String> {
    let (a, f) = AtomicOut::create(target)?;
    Ok((a, csv::Writer::from_writer(f)))
}

fn finish(a: AtomicOut, w: csv::Writer<std::fs::File>) -> Result<(), String> {
    let name = a.shown.clone();
    let mut f = w
        .into_inner()
        .map_err(|e| format!("writing {name}: {}", e.error()))?;
    f.flush().map_err(|e| format!("writing {name}: {e}"))?;
    a.commit(f)
}

fn cmd_run(args: &RunArgs) -> Result<(), String> {
    let path = &args.scenario;
    let scenario = Scenario::from_path(path).map_err(|e| e.to_string())?;
    let (atomic, mut writer) = csv_out(&args.out)?;
    let out = args.out.display().to_string();
    let mut write_err: Option<String> = None;
    let bar = if args.quiet {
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
    if let Err(e) = writer.write_record(Record::header()) {
        write_err.get_or_insert(e.to_string());
    }
    let (sim, summary) = run_threads(
        &scenario,
        args.threads as usize,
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
    if let Some(e) = write_err {
        return Err(format!("writing {out}: {e}"));
    }
    finish(atomic, writer)?;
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
    if let Some(t) = sim.vertical_divergence_time_s() {
        if summary.duration_h * drins::units::HOUR_S > t {
            println!(
                "warning               {}",
                drins::sim::vertical_warning_text(t)
            );
        }
    }
    Ok(())
}

fn cmd_montecarlo(args: &McArgs) -> Result<(), String> {
    let scenario = Scenario::from_path(&args.scenario).map_err(|e| e.to_string())?;
    let (runs, base) = (args.runs, args.seed_base);
    if base.checked_add(runs - 1).is_none() {
        return Err(format!(
            "--seed-base {base} with --runs {runs}: the last seed would pass {} (2^64 - 1)",
            u64::MAX
        ));
    }
    let (shard, shards) = args.shard.unwrap_or((0, 1));
    let count = if runs > shard {
        (runs - shard).div_ceil(shards)
    } else {
        0
    };
    let seeds = shard_seed_iter(base, runs, shard, shards);
    let (atomic, mut w) = csv_out(&args.out)?;
    let fix_times_h = &scenario.sim.reset.fix_times_h;
    let out = args.out.display().to_string();
    let write_err = |e: csv::Error| format!("writing {out}: {e}");
    w.write_record(MC_HEADER).map_err(write_err)?;
    // One number per run is kept for the quantiles (8 bytes a run); the rows
    // are written as the chunks of runs finish, in seed order
    // (drins::montecarlo::for_each_run: the seeds of a chunk run in batches
    // advancing together), the two-fix figures over the same record points
    // (drins::metrics).
    let mut radial = Vec::with_capacity(count as usize);
    for_each_run(
        &scenario,
        seeds,
        args.threads as usize,
        |_| TprMetricsBuilder::for_fix_times(fix_times_h, &[PAPER_WINDOW_H]),
        |m, sim| {
            if let Some(m) = m.as_mut() {
                m.observe(sim)
            }
        },
        |seed, r| {
            let (sim, s, m) = r.map_err(|e| format!("seed {seed}: {e}"))?;
            let m = m.map(|m| m.finish(&sim));
            radial.push(s.max_radial_m);
            let (window, after) = match m {
                Some(m) => (
                    format!("{:.6}", m.max_radial_m[0]),
                    format!("{:.6}", m.phi_up_after_t2_rad / ARCMIN),
                ),
                None => Default::default(),
            };
            w.write_record([
                seed.to_string(),
                format!("{:.6}", s.max_radial_m),
                format!("{:.6}", s.final_radial_m),
                format!("{:.6}", s.final_phi_up_arcmin),
                s.tpr_azimuth_estimate_arcmin
                    .map(|x| format!("{x:.6}"))
                    .unwrap_or_default(),
                window,
                after,
            ])
            .map_err(write_err)
        },
    )?;
    finish(atomic, w)?;
    println!(
        "runs {} (shard {shard}/{shards}), results in {out}",
        radial.len()
    );
    print_stats(&radial);
    Ok(())
}

/// The statistics line shared by `montecarlo` and `merge`.
fn print_stats(radial: &[f64]) {
    if radial.is_empty() {
        println!("max radial error: no runs");
        return;
    }
    println!(
        "max radial error: median {:.1} m, 90th percentile {:.1} m",
        quantile(radial, 0.5),
        quantile(radial, 0.9)
    );
}

/// The columns of `drins montecarlo`. The last two are the two-fix figures of
/// [`drins::metrics`] (empty with fewer than two fixes): the max radial error
/// over the paper's 51 h after t₂ and φ_U at the first record at or after t₂.
const MC_HEADER: [&str; 7] = [
    "seed",
    "max_radial_m",
    "final_radial_m",
    "final_phi_up_arcmin",
    "tpr_azimuth_estimate_arcmin",
    "max_radial_51h_after_t2_m",
    "phi_up_after_t2_arcmin",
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
            check_row(&rec).map_err(|e| format!("{name}, seed {seed}: {e}"))?;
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

/// The numbers of one `drins montecarlo` row: each column after the seed a
/// finite number (the last three may be empty: no TPR estimate, fewer than
/// two fixes), the radial errors not negative.
fn check_row(rec: &csv::StringRecord) -> Result<(), String> {
    if rec.len() != MC_HEADER.len() {
        return Err(format!(
            "{} columns, expected {}",
            rec.len(),
            MC_HEADER.len()
        ));
    }
    for (k, (field, col)) in rec.iter().zip(MC_HEADER).enumerate().skip(1) {
        if k >= 4 && field.is_empty() {
            continue;
        }
        let x: f64 = field.parse().map_err(|e| format!("{col} {field:?}: {e}"))?;
        if !x.is_finite() || (col.contains("radial") && x < 0.0) {
            return Err(format!(
                "{col} {field:?}: expected a finite{} number",
                if col.contains("radial") {
                    ", non-negative"
                } else {
                    ""
                }
            ));
        }
    }
    Ok(())
}

/// Covariance analysis (`drins::covariance`): one CSV with a `method` column.
/// The model's vertical assumption goes to stderr; the lines of
/// `Notes::header` (a vertical mode other than `loop`, the model's limits)
/// to stdout and to the head of the CSV.
fn cmd_covariance(args: &CovArgs) -> Result<(), String> {
    let mut scenario = match &args.scenario {
        Some(p) => Scenario::from_path(p).map_err(|e| e.to_string())?,
        None => Scenario::default(),
    };
    if let Some(path) = &args.from_fmu_params {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let (sim, ignored) = fmu_params::sim_config(&text)
            .map_err(|e| format!("--from-fmu-params {}: {e}", path.display()))?;
        scenario.sim = sim;
        println!("FMU parameters        {}", path.display());
        if !ignored.is_empty() {
            println!(
                "ignored               {} (they configure the FMU's metrics.* outputs, not the INS)",
                ignored.join(", ")
            );
        }
    }
    if let Some(h) = args.hours {
        scenario.run.duration_h = h;
    }
    let (atomic, mut f) = AtomicOut::create(&args.out)?;
    let t = std::time::Instant::now();
    let notes = covariance::notes(&scenario).map_err(|e| e.to_string())?;
    let results = covariance::analyse(&scenario, &args.methods).map_err(|e| e.to_string())?;
    let out = args.out.display().to_string();
    {
        let mut w = std::io::BufWriter::new(&mut f);
        covariance::write_csv(&mut w, &results, &notes)
            .map_err(|e| format!("writing {out}: {e}"))?;
        w.flush().map_err(|e| format!("writing {out}: {e}"))?;
    }
    atomic.commit(f)?;
    eprintln!("model: {}", notes.vertical);
    for line in notes.header() {
        println!("note: {line}");
    }
    for (m, rows) in &results {
        let last = rows.iter().rev().find(|r| r.followed);
        match last {
            Some(r) if r.time_h == rows[rows.len() - 1].time_h => println!(
                "{:<13} {} rows, final sigma_radial {:.1} m",
                m.name(),
                rows.len(),
                r.sigma_radial_m
            ),
            Some(r) => println!(
                "{:<13} {} rows, sigma_radial {:.1} m at {:.3} h, the last row followed",
                m.name(),
                rows.len(),
                r.sigma_radial_m,
                r.time_h
            ),
            None => println!("{:<13} {} rows, none followed", m.name(), rows.len()),
        }
    }
    println!("results in {out} ({:.3} s)", t.elapsed().as_secs_f64());
    Ok(())
}

/// `drins covariance --from-fmu-params`: DualAxisINS.fmu's parameter values
/// as a [sim] configuration. Each FMU variable is mapped to its scenario key
/// as the FMU's own modelDescription.xml states it (the description of every
/// parameter that lands on the configuration ends with `[sim] key`), and set
/// through the core's parameter table (`SimConfig::table`), so the mapping
/// is the FMU's and cannot drift from it.
mod fmu_params {
    use drins::params::{Access, Kind};
    use drins::reset::ResetConfig;
    use drins::SimConfig;
    use serde_json::Value;

    /// The FMU's model description, as committed (`cargo xtask generate`).
    const MODEL_DESCRIPTION: &str = include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ));

    /// One ScalarVariable: name, causality, scenario key (if its description has one).
    pub(super) struct FmuVar {
        pub name: String,
        pub causality: String,
        pub key: Option<String>,
    }

    fn unescape(s: &str) -> String {
        s.replace("&quot;", "\"")
            .replace("&apos;", "'")
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&amp;", "&")
    }

    fn attribute(tag: &str, name: &str) -> Option<String> {
        let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        let len = tag[start..].find('"')?;
        Some(unescape(&tag[start..start + len]))
    }

    /// The ScalarVariables of a model description.
    pub(super) fn variables(xml: &str) -> Vec<FmuVar> {
        xml.split("<ScalarVariable ")
            .skip(1)
            .filter_map(|rest| {
                let tag = format!(" {}", &rest[..rest.find('>')?]);
                let description = attribute(&tag, "description").unwrap_or_default();
                // "… [sim] gyro.arw_deg_per_sqrt_h" or "… [truth] frame" (the
                // key truth.frame): the table the key is written in.
                let key = [("[sim] ", ""), ("[truth] ", "truth.")]
                    .iter()
                    .filter_map(|(mark, prefix)| {
                        let (head, k) = description.rsplit_once(mark)?;
                        let k = k.split(':').next().unwrap_or(k).trim();
                        Some((head.len(), format!("{prefix}{k}")))
                    })
                    .max_by_key(|(at, _)| *at)
                    .map(|(_, k)| k);
                Some(FmuVar {
                    name: attribute(&tag, "name")?,
                    causality: attribute(&tag, "causality").unwrap_or_default(),
                    key,
                })
            })
            .collect()
    }

    /// The configuration of the FMU parameters in `json` (an object of
    /// names and values) on top of the FMU's defaults, validated, and the
    /// names of the given parameters that have no scenario key.
    pub(super) fn sim_config(json: &str) -> Result<(SimConfig, Vec<String>), String> {
        sim_config_from(MODEL_DESCRIPTION, json)
    }

    pub(super) fn sim_config_from(
        xml: &str,
        json: &str,
    ) -> Result<(SimConfig, Vec<String>), String> {
        let values: serde_json::Map<String, Value> =
            serde_json::from_str(json).map_err(|e| format!("expected a JSON object: {e}"))?;
        let vars = variables(xml);
        let slots: Vec<&str> = vars
            .iter()
            .filter_map(|v| v.key.as_deref())
            .filter(|k| k.starts_with("reset.fix_times_h["))
            .collect();
        let mut fix_slots = vec![0.0; slots.len()];
        let mut cfg = SimConfig::default();
        let mut ignored = Vec::new();
        for (name, value) in &values {
            let var = vars.iter().find(|v| v.name == *name).ok_or_else(|| {
                format!(
                    "`{name}` is not a variable of DualAxisINS.fmu (see its modelDescription.xml)"
                )
            })?;
            if var.causality != "parameter" {
                return Err(format!(
                    "`{name}` is not a parameter of DualAxisINS.fmu (causality {})",
                    var.causality
                ));
            }
            let Some(key) = &var.key else {
                ignored.push(name.clone());
                continue;
            };
            let place = match key.strip_prefix("truth.") {
                Some(k) => format!("[truth] {k}"),
                None => format!("[sim] {key}"),
            };
            let bad = |why: String| format!("`{name}` ({place}) = {value}: {why}");
            if let Some(k) = slots.iter().position(|s| s == key) {
                fix_slots[k] = number(value).ok_or_else(|| bad("expected a number".into()))?;
                continue;
            }
            let row = SimConfig::table()
                .iter()
                .find(|r| r.key == *key)
                .ok_or_else(|| bad("no such row in the parameter table".into()))?;
            let Access::Value { kind, get, set } = row.access else {
                return Err(bad("not a scalar".into()));
            };
            let x = match (kind, value) {
                (Kind::Boolean, Value::Bool(b)) => f64::from(u8::from(*b)),
                (Kind::Choice(items), Value::String(s)) => items
                    .iter()
                    .find(|i| i.0 == s)
                    .map(|i| f64::from(i.1))
                    .ok_or_else(|| {
                        let names: Vec<&str> = items.iter().map(|i| i.0).collect();
                        bad(format!("expected one of {}", names.join(", ")))
                    })?,
                _ => number(value).ok_or_else(|| bad("expected a number".into()))?,
            };
            set(&mut cfg, x);
            if get(&cfg) != x {
                let why = match kind {
                    Kind::Choice(items) => {
                        let v: Vec<String> =
                            items.iter().map(|i| format!("{} = {}", i.0, i.1)).collect();
                        format!("expected one of {}", v.join(", "))
                    }
                    Kind::Boolean => "expected true, false, 0 or 1".into(),
                    Kind::Integer => "expected an integer >= 0".into(),
                    Kind::Real => "not representable".into(),
                };
                return Err(bad(why));
            }
        }
        cfg.reset.fix_times_h = ResetConfig::fix_times_from_slots(&fix_slots);
        cfg.validate().map_err(|e| e.to_string())?;
        Ok((cfg, ignored))
    }

    fn number(v: &Value) -> Option<f64> {
        match v {
            Value::Number(n) => n.as_f64(),
            Value::Bool(b) => Some(f64::from(u8::from(*b))),
            Value::String(s) => s.trim().parse().ok(),
            _ => None,
        }
    }
}

fn cmd_merge(args: &MergeArgs) -> Result<(), String> {
    let paths = &args.inputs;
    let inputs = paths
        .iter()
        .map(|p| {
            std::fs::read_to_string(p)
                .map(|t| (p.clone(), t))
                .map_err(|e| format!("cannot read {p}: {e}"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let (atomic, mut w) = csv_out(&args.out)?;
    let rows = merge_rows(&inputs)?;
    let out = args.out.display().to_string();
    w.write_record(MC_HEADER).map_err(|e| e.to_string())?;
    let mut radial = Vec::new();
    for (_, rec) in &rows {
        radial.push(rec[1].parse::<f64>().map_err(|e| e.to_string())?);
        w.write_record(rec).map_err(|e| e.to_string())?;
    }
    finish(atomic, w)?;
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

    #[test]
    fn cli_definition_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }

    fn file(name: &str, rows: &[&str]) -> (String, String) {
        (
            name.into(),
            format!("{}\n{}\n", MC_HEADER.join(","), rows.join("\n")),
        )
    }

    #[test]
    fn merge_sorts_by_seed() {
        let a = file("a.csv", &["1,10.0,1,0.1,,,", "4,40.0,4,0.4,0.5,9.0,0.1"]);
        let b = file("b.csv", &["2,20.0,2,0.2,,,", "3,30.0,3,0.3,0.25,8.0,-0.2"]);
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
        let a = file("a.csv", &["1,10.0,1,0.1,,,", "7,40.0,4,0.4,,,"]);
        let b = file("b.csv", &["7,20.0,2,0.2,,,"]);
        let e = merge_rows(&[a, b]).unwrap_err();
        assert!(
            e.contains("seed 7") && e.contains("a.csv") && e.contains("b.csv"),
            "{e}"
        );
    }

    /// `--from-fmu-params`: names map onto their scenario keys as the FMU's
    /// modelDescription.xml states them, the fix slots onto the fix times
    /// (the nonzero ones in order), choices by value or name; the FMU's own
    /// metrics.* are reported as ignored.
    #[test]
    fn fmu_parameters_land_on_their_scenario_keys() {
        let (cfg, ignored) = fmu_params::sim_config(
            r#"{"reset.method": 2, "reset.t1": 17, "reset.t2": 0, "reset.t3": 21.0,
                "gyro.arw": 0.003, "damping.vertical_mode": "hold", "damping.enabled": false,
                "accel.bias_z": "12.5", "seed": 7, "metrics.t2": 21,
                "truth.frame": "local_ned", "origin.latitude": 59.9}"#,
        )
        .unwrap();
        assert_eq!(cfg.reset.method, ResetMethod::Tpr);
        assert_eq!(cfg.reset.fix_times_h, vec![17.0, 21.0]);
        assert_eq!(cfg.gyro.arw_deg_per_sqrt_h, 0.003);
        assert_eq!(cfg.damping.vertical_mode, drins::config::VerticalMode::Hold);
        assert!(!cfg.damping.enabled);
        assert_eq!(cfg.accel.bias_ug, [0.0, 0.0, 12.5]);
        assert_eq!(cfg.seed, 7);
        assert_eq!(cfg.truth.frame, drins::truth::Frame::LocalNed);
        assert_eq!(cfg.truth.origin_latitude_deg, 59.9);
        assert_eq!(ignored, vec!["metrics.t2".to_string()]);
        // Everything not given is the FMU's default.
        let (d, _) = fmu_params::sim_config("{}").unwrap();
        assert_eq!(d, drins::SimConfig::default());
    }

    #[test]
    fn every_core_row_with_an_fmu_variable_is_in_the_model_description() {
        let xml = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/modelDescription/modelDescription.xml"
        ))
        .unwrap();
        let vars = fmu_params::variables(&xml);
        for row in drins::SimConfig::table() {
            let Some(f) = row.fmu else { continue };
            let v = vars
                .iter()
                .find(|v| v.name == f.name)
                .unwrap_or_else(|| panic!("{}", f.name));
            assert_eq!(v.key.as_deref(), Some(row.key.as_str()), "{}", f.name);
            assert_eq!(v.causality, "parameter");
        }
        let slots = vars
            .iter()
            .filter(|v| {
                v.key
                    .as_deref()
                    .is_some_and(|k| k.starts_with("reset.fix_times_h["))
            })
            .count();
        assert_eq!(slots, 16);
    }

    #[test]
    fn bad_fmu_parameters_are_named() {
        let err = |json: &str| fmu_params::sim_config(json).unwrap_err();
        let e = err(r#"{"gyro.arww": 1}"#);
        assert!(e.contains("`gyro.arww` is not a variable"), "{e}");
        let e = err(r#"{"truth.latitude": 1}"#);
        assert!(e.contains("not a parameter") && e.contains("input"), "{e}");
        let e = err(r#"{"reset.method": 9}"#);
        assert!(
            e.contains("`reset.method` ([sim] reset.method) = 9") && e.contains("tpr = 2"),
            "{e}"
        );
        let e = err(r#"{"damping.vertical_mode": "sideways"}"#);
        assert!(e.contains("expected one of loop, hold, free"), "{e}");
        let e = err(r#"{"seed": 1.5}"#);
        assert!(e.contains("`seed`") && e.contains("integer"), "{e}");
        let e = err(r#"{"gyro.arw": "fast"}"#);
        assert!(
            e.contains("`gyro.arw`") && e.contains("expected a number"),
            "{e}"
        );
        let e = err(r#"{"gyro.arw": -1}"#);
        assert!(
            e.contains("gyro.arw_deg_per_sqrt_h") && e.contains("-1"),
            "{e}"
        );
        let e = err(r#"{"reset.method": 2, "reset.t1": 17, "reset.t2": 17.1}"#);
        assert!(e.contains("reset.fix_times_h"), "{e}");
        let e = err("[1, 2]");
        assert!(e.contains("expected a JSON object"), "{e}");
    }

    /// L9: merge refuses NaN, inf, negative radial errors and non-numeric
    /// columns, naming the file, the seed and the column (they were
    /// accepted); an empty result prints "no runs", not "median NaN m".
    #[test]
    fn l9_merge_refuses_bad_numbers_by_column() {
        for (row, col) in [
            ("1,NaN,1,0.1,,,", "max_radial_m"),
            ("1,inf,1,0.1,,,", "max_radial_m"),
            ("1,-3.0,1,0.1,,,", "max_radial_m"),
            ("1,3.0,-1,0.1,,,", "final_radial_m"),
            ("1,3.0,1,abc,,,", "final_phi_up_arcmin"),
            ("1,3.0,1,0.1,,x,", "max_radial_51h_after_t2_m"),
            ("1,3.0,1,0.1,,,inf", "phi_up_after_t2_arcmin"),
        ] {
            let e = merge_rows(&[file("s.csv", &[row])]).unwrap_err();
            assert!(
                e.contains("s.csv") && e.contains("seed 1") && e.contains(col),
                "{row}: {e}"
            );
        }
        assert!(merge_rows(&[file(
            "s.csv",
            &["1,3.0,1,0.1,,,", "2,3.5,1,-0.2,0.1,2.0,-0.3"]
        )])
        .is_ok());
    }

    #[test]
    fn merge_rejects_wrong_header() {
        let e = merge_rows(&[("x.csv".into(), "seed,foo\n1,2\n".into())]).unwrap_err();
        assert!(e.contains("x.csv") && e.contains("header"), "{e}");
    }
}
