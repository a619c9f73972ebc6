//! End-to-end tests of the C API from C: builds `examples/c/*.c` with
//! `gcc -std=c99 -Wall -Wextra -Werror -pedantic` against both libdrins.so and
//! libdrins.a, runs them, and checks that every number they print equals the
//! Rust core's result for the same scenario and seed (bit for bit: the
//! examples print with %.17e, which round-trips f64). Also: the header
//! compiles as C++17, and valgrind memcheck finds no leaks or invalid
//! accesses in short runs of the examples.
//!
//! Needs gcc, g++ and valgrind (`bash scripts/setup.sh` installs them). The
//! library is built with `cargo build -p drins-capi --release` by the test
//! itself (the artifact paths come from cargo's JSON messages).

use drins_core::runner;
use drins_core::units::{ARCMIN, DEG, HOUR_S};
use drins_core::{Scenario, Simulator, TruthSample};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}
fn examples() -> PathBuf {
    repo().join("examples/c")
}
fn include() -> PathBuf {
    repo().join("capi/include")
}
fn work() -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("c_examples");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// (libdrins.so, libdrins.a), built once per test process.
fn libs() -> &'static (PathBuf, PathBuf) {
    static LIBS: OnceLock<(PathBuf, PathBuf)> = OnceLock::new();
    LIBS.get_or_init(|| {
        let out = Command::new(env!("CARGO"))
            .args([
                "build",
                "-p",
                "drins-capi",
                "--release",
                "--message-format=json-render-diagnostics",
            ])
            .current_dir(repo())
            .output()
            .expect("run cargo build");
        assert!(
            out.status.success(),
            "cargo build -p drins-capi --release failed:\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let (mut so, mut a) = (None, None);
        for line in String::from_utf8_lossy(&out.stdout).lines() {
            let Ok(v) = serde_json::from_str::<serde_json::Value>(line) else {
                continue;
            };
            if v["reason"] != "compiler-artifact"
                || v["target"]["name"] != "drins"
                || !v["package_id"].as_str().unwrap_or("").contains("capi")
            {
                continue;
            }
            for f in v["filenames"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|f| f.as_str())
            {
                if f.ends_with("libdrins.so") {
                    so = Some(PathBuf::from(f));
                } else if f.ends_with("libdrins.a") {
                    a = Some(PathBuf::from(f));
                }
            }
        }
        (
            so.expect("cargo reported no libdrins.so"),
            a.expect("cargo reported no libdrins.a"),
        )
    })
}

fn run_checked(cmd: &mut Command) -> String {
    let out = cmd.output().unwrap_or_else(|e| {
        panic!("cannot run {cmd:?}: {e} (is it installed? try bash scripts/setup.sh)")
    });
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\nstdout:\n{}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

const CFLAGS: [&str; 6] = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-g"];

/// Compiles `src` against the shared (`static_link = false`) or static library.
fn build_c(src: &Path, static_link: bool) -> PathBuf {
    let (so, a) = libs();
    let name = format!(
        "{}_{}",
        src.file_stem().unwrap().to_str().unwrap(),
        if static_link { "static" } else { "shared" }
    );
    let exe = work().join(name);
    let mut cmd = Command::new("gcc");
    cmd.args(CFLAGS)
        .arg("-I")
        .arg(include())
        .arg(src)
        .arg("-o")
        .arg(&exe);
    if static_link {
        cmd.arg(a).args(["-lpthread", "-ldl", "-lm"]);
    } else {
        let dir = so.parent().unwrap();
        cmd.arg("-L")
            .arg(dir)
            .arg("-ldrins")
            .arg(format!("-Wl,-rpath,{}", dir.display()));
    }
    run_checked(&mut cmd);
    exe
}

/// Parses the whitespace-separated numeric rows (skipping `#` and text lines).
fn rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            l.split_whitespace()
                .map(|x| x.parse::<f64>().ok())
                .collect::<Option<Vec<_>>>()
        })
        .filter(|r| !r.is_empty())
        .collect()
}

fn assert_same(c: &[Vec<f64>], rust: &[Vec<f64>], what: &str) {
    assert_eq!(
        c.len(),
        rust.len(),
        "{what}: {} rows from C, {} from the core",
        c.len(),
        rust.len()
    );
    for (i, (a, b)) in c.iter().zip(rust).enumerate() {
        assert_eq!(a.len(), b.len(), "{what} row {i}");
        for (j, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                x.to_bits() == y.to_bits(),
                "{what} row {i} col {j}: C printed {x:e}, the core computed {y:e}"
            );
        }
    }
}

/// The core's numbers for stationary_tpr: runner::run with hourly records.
fn stationary_reference(json: &str, hours: f64) -> Vec<Vec<f64>> {
    let mut sc = Scenario::from_json(json, "stationary_tpr.json").unwrap();
    sc.run.duration_h = hours;
    sc.run.output_interval_s = HOUR_S;
    let mut out = Vec::new();
    runner::run(
        &sc,
        |s: &Simulator| {
            let e = s.errors();
            out.push(vec![
                s.time_s() / HOUR_S,
                e.radial_m,
                e.phi_n.z / ARCMIN,
                s.reset_state().count as f64,
            ]);
        },
        |_| {},
    )
    .unwrap();
    out
}

#[test]
fn stationary_tpr_matches_core_shared_and_static() {
    let src = examples().join("stationary_tpr.c");
    let json_path = examples().join("stationary_tpr.json");
    let json = std::fs::read_to_string(&json_path).unwrap();
    let reference = stationary_reference(&json, 3.0);
    assert_eq!(reference.len(), 4);
    for static_link in [false, true] {
        let exe = build_c(&src, static_link);
        let out = run_checked(Command::new(&exe).arg(&json_path).arg("3"));
        assert_same(
            &rows(&out),
            &reference,
            &format!("stationary_tpr (static={static_link})"),
        );
    }
}

/// The same scenario with the TPR fix pair moved to 0.5 h and 1.5 h, so the
/// default suite exercises both resets through the C API.
#[test]
fn stationary_tpr_with_early_fixes_matches_core() {
    let mut v: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(examples().join("stationary_tpr.json")).unwrap(),
    )
    .unwrap();
    v["sim"]["reset"]["fix_times_h"] = serde_json::json!([0.5, 1.5]);
    let json = v.to_string();
    let path = work().join("stationary_tpr_early_fixes.json");
    std::fs::write(&path, &json).unwrap();
    let reference = stationary_reference(&json, 2.0);
    assert_eq!(reference.last().unwrap()[3], 2.0, "both fixes applied");
    let exe = build_c(&examples().join("stationary_tpr.c"), false);
    let out = run_checked(Command::new(&exe).arg(&path).arg("2"));
    assert_same(&rows(&out), &reference, "stationary_tpr early fixes");
}

/// The core's numbers for csv_truth: parse the CSV, advance row by row, fix
/// at row 150, record every 10th row.
fn csv_reference() -> Vec<Vec<f64>> {
    let sc = Scenario::from_json(
        &std::fs::read_to_string(examples().join("csv_truth.json")).unwrap(),
        "csv_truth.json",
    )
    .unwrap();
    let text = std::fs::read_to_string(examples().join("truth.csv")).unwrap();
    let samples: Vec<TruthSample> = text
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            TruthSample {
                t_s: f[0],
                lat_rad: f[1] * DEG,
                lon_rad: f[2] * DEG,
                h_m: f[3],
                v_eb_n: [f[4], f[5], f[6]],
                euler: drins_core::attitude::Euler {
                    roll_rad: f[7] * DEG,
                    pitch_rad: f[8] * DEG,
                    heading_rad: f[9] * DEG,
                },
                euler_rate_rad_s: None,
            }
        })
        .collect();
    let mut sim = Simulator::new(&sc.sim, &samples[0]).unwrap();
    let mut out = Vec::new();
    for (i, s) in samples.iter().enumerate().skip(1) {
        sim.advance_to(s).unwrap();
        if i == 150 {
            sim.apply_fix(s.lat_rad, s.lon_rad).unwrap();
        }
        if i % 10 == 0 {
            let e = sim.errors();
            out.push(vec![
                sim.time_s(),
                e.radial_m,
                e.phi_n.z / ARCMIN,
                e.heading_rad / ARCMIN,
                sim.tracking_error_m(),
            ]);
        }
    }
    assert_eq!(sim.reset_state().count, 1);
    out
}

#[test]
fn csv_truth_matches_core_shared_and_static() {
    let reference = csv_reference();
    assert_eq!(reference.len(), 30);
    for static_link in [false, true] {
        let exe = build_c(&examples().join("csv_truth.c"), static_link);
        let out = run_checked(
            Command::new(&exe)
                .arg(examples().join("truth.csv"))
                .arg(examples().join("csv_truth.json")),
        );
        assert!(out.contains("replay identical"), "{out}");
        assert_same(
            &rows(&out),
            &reference,
            &format!("csv_truth (static={static_link})"),
        );
    }
}

/// The covariance of the stationary scenario through `drins_covariance`
/// from C: every σ it prints is the core's (`covariance::analyse`).
#[test]
fn covariance_matches_core_shared_and_static() {
    let json_path = examples().join("stationary_tpr.json");
    let json = std::fs::read_to_string(&json_path).unwrap();
    let sc = Scenario::from_json(&json, "stationary_tpr.json").unwrap();
    use drins_core::reset::ResetMethod;
    let methods = [ResetMethod::Conventional, ResetMethod::Tpr];
    let reference: Vec<Vec<f64>> = drins_core::covariance::analyse(&sc, &methods)
        .unwrap()
        .iter()
        .enumerate()
        .flat_map(|(m, (_, rows))| {
            rows.iter().map(move |r| {
                vec![
                    m as f64,
                    r.time_h,
                    r.sigma_phi_up_arcmin,
                    r.sigma_north_m,
                    r.sigma_east_m,
                    r.rms_radial_m,
                ]
            })
        })
        .collect();
    assert_eq!(reference.len(), 2 * 73);
    for static_link in [false, true] {
        let exe = build_c(&examples().join("covariance.c"), static_link);
        let out = run_checked(Command::new(&exe).arg(&json_path).arg("conventional,tpr"));
        assert!(
            out.starts_with("# model: vertical channel: the loop"),
            "{out}"
        );
        assert!(out.contains("# method 1: tpr"), "{out}");
        assert_same(
            &rows(&out),
            &reference,
            &format!("covariance (static={static_link})"),
        );
    }
}

#[test]
fn header_compiles_as_cpp17_and_c99() {
    let cpp = work().join("header_check.cpp");
    std::fs::write(&cpp, "#include \"drins.h\"\nstatic_assert(DRINS_OK == 0, \"ok is 0\");\nint main() { drins_sim *s = nullptr; return drins_sim_free(s) == DRINS_OK ? 0 : 1; }\n").unwrap();
    run_checked(
        Command::new("g++")
            .args([
                "-std=c++17",
                "-fsyntax-only",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-I",
            ])
            .arg(include())
            .arg(&cpp),
    );
    let c = work().join("header_check.c");
    std::fs::write(&c, "#include \"drins.h\"\n#include \"drins.h\"\nint main(void) { return drins_sim_free(NULL) == DRINS_OK ? 0 : 1; }\n").unwrap();
    run_checked(
        Command::new("gcc")
            .args(CFLAGS)
            .arg("-fsyntax-only")
            .arg("-I")
            .arg(include())
            .arg(&c),
    );
}

fn valgrind(args: &[&std::ffi::OsStr]) {
    let out = Command::new("valgrind")
        .args([
            "--error-exitcode=9",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
            "-q",
        ])
        .args(args)
        .output()
        .expect("run valgrind (bash scripts/setup.sh installs it)");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "valgrind {args:?} exited {}:\n{stderr}",
        out.status
    );
    assert!(
        !stderr.contains("Invalid read")
            && !stderr.contains("Invalid write")
            && !stderr.contains("definitely lost"),
        "{stderr}"
    );
}

#[test]
fn valgrind_finds_no_leaks_or_invalid_accesses() {
    let st = build_c(&examples().join("stationary_tpr.c"), false);
    let json = examples().join("stationary_tpr.json");
    valgrind(&[st.as_os_str(), json.as_os_str(), "0.01".as_ref()]);
    let csv = build_c(&examples().join("csv_truth.c"), true);
    // A short CSV keeps the valgrind run quick; the fix falls at row 20.
    let text = std::fs::read_to_string(examples().join("truth.csv")).unwrap();
    let short = work().join("truth_short.csv");
    std::fs::write(
        &short,
        text.lines().take(41).collect::<Vec<_>>().join("\n") + "\n",
    )
    .unwrap();
    let cfg = examples().join("csv_truth.json");
    valgrind(&[
        csv.as_os_str(),
        short.as_os_str(),
        cfg.as_os_str(),
        "20".as_ref(),
    ]);
    let cov = build_c(&examples().join("covariance.c"), false);
    valgrind(&[cov.as_os_str(), json.as_os_str(), "tpr".as_ref()]);
}
