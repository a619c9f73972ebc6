//! Boundary hardening of the core and the CLI (issue 12): each test names the
//! finding it covers; every one of them failed (hung, wrapped, lost data or
//! passed silently) before the fix.

mod common;
use common::*;
use drins::runner::run;
use drins::units::HOUR_S;
use drins::{Scenario, SimConfig, Simulator, TruthSample};
use std::process::Command;

fn scenario(toml: &str) -> Scenario {
    Scenario::from_toml(toml, "test.toml").unwrap()
}

fn err(r: drins::Result<impl std::fmt::Debug>) -> String {
    r.unwrap_err().to_string()
}

/// The byte offset just after the first occurrence of `pat` in `bytes`.
fn after(bytes: &[u8], pat: &[u8]) -> usize {
    bytes
        .windows(pat.len())
        .position(|w| w == pat)
        .expect("the pattern in the state bytes")
        + pat.len()
}

fn cat(parts: &[&[u8]]) -> Vec<u8> {
    parts.concat()
}

// ---- finding 2: restored states are validated like new configurations ----

/// A state holds the configuration, the start sample and what evolves; the
/// tick length, the turntable schedule, the IMU model, the gains and the
/// fix ticks are rebuilt from the configuration. So a corrupt IMU rate or
/// start time is refused as a configuration would be (by field), a
/// corrupt tick count as an evolving number, and a changed but possible
/// configuration restores as that configuration's simulator.
#[test]
fn finding2_restored_configuration_and_evolving_numbers_are_validated() {
    let t0 = 12_345.678;
    let s0 = TruthSample {
        t_s: t0,
        ..wuhan_at_rest()
    };
    let seed = 0x5eed_0123_4567_u64;
    let cfg = SimConfig {
        seed,
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(&cfg, &s0).unwrap();
    sim.advance_to(&TruthSample {
        t_s: t0 + 1.0,
        ..s0
    })
    .unwrap();
    let good = sim.to_bytes();
    assert!(Simulator::from_bytes(&good).is_ok());
    let with = |at: usize, v: &[u8]| {
        let mut b = good.clone();
        b[at..at + v.len()].copy_from_slice(v);
        b
    };
    // The IMU rate follows the seed at the head of the configuration.
    let rate_at = after(&good, &seed.to_le_bytes());
    assert_eq!(good[rate_at..rate_at + 8], 200.0f64.to_le_bytes());
    for bad_rate in [0.0, 1e-300, -200.0, f64::NAN, 1e300] {
        let m = err(Simulator::from_bytes(&with(
            rate_at,
            &bad_rate.to_le_bytes(),
        )));
        assert!(m.contains("imu_rate_hz"), "rate {bad_rate}: {m}");
    }
    // The start time is the first number of the start sample.
    let t0_at = after(&good, &t0.to_le_bytes()) - 8;
    for bad_t0 in [f64::NAN, 1e300, f64::INFINITY] {
        let m = err(Simulator::from_bytes(&with(t0_at, &bad_t0.to_le_bytes())));
        assert!(m.contains("truth.time"), "t0 {bad_t0}: {m}");
    }
    // The tick count (200) comes before the segment, which starts at t0.
    let tick_at = after(
        &good,
        &cat(&[&200u64.to_le_bytes(), &[1], &t0.to_le_bytes()]),
    ) - 17;
    let m = err(Simulator::from_bytes(&with(
        tick_at,
        &u64::MAX.to_le_bytes(),
    )));
    assert!(m.contains("tick count"), "{m}");
    // Another seed is another possible configuration: everything derived
    // from it (here the constant sensor errors) is that seed's.
    let other = Simulator::from_bytes(&with(rate_at - 8, &7u64.to_le_bytes())).unwrap();
    let fresh = Simulator::new(&SimConfig { seed: 7, ..cfg }, &s0).unwrap();
    assert_eq!(other.imu_errors().bias_g, fresh.imu_errors().bias_g);
    assert_ne!(other.imu_errors().bias_g, sim.imu_errors().bias_g);
    assert_eq!(other.tick(), sim.tick());
    // Trailing bytes after a complete state.
    let mut b = good.clone();
    b.push(0);
    let m = err(Simulator::from_bytes(&b));
    assert!(m.contains("trailing"), "{m}");
}

// ---- finding 4: the run length is exactly what was asked ----

#[test]
fn finding4_long_comm_steps_keep_the_duration() {
    for comm in [7000.0, 1e9, 0.0333, 2400.0] {
        let sc = scenario(&format!(
            "[run]\nduration_h = 1.0\ncomm_step_s = {comm}\noutput_interval_s = 600.0\n\
             [sim]\nimu_rate_hz = 20.0\n"
        ));
        let (sim, s) = run(&sc, |_| {}, |_| {}).unwrap();
        assert_eq!(s.ticks, 72_000, "comm {comm}: {} ticks", s.ticks);
        assert!(
            (sim.time_s() - HOUR_S).abs() < 1e-6,
            "comm {comm}: ended at {} s",
            sim.time_s()
        );
    }
}

// ---- finding 6: CSV truth outside its span ----

#[test]
fn finding6_csv_truth_beyond_its_span_is_an_error() {
    let dir = std::env::temp_dir().join(format!("drins-h6-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("t.csv");
    std::fs::write(
        &csv,
        "time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg\n\
         0,30,114,0,10,0,0,0,0,90\n60,30,114.00623,0,10,0,0,0,0,90\n",
    )
    .unwrap();
    let sc = scenario(&format!(
        "[run]\nduration_h = 0.1\n[truth]\nkind = \"csv\"\npath = \"{}\"\n",
        csv.display()
    ));
    let m = err(run(&sc, |_| {}, |_| {}));
    assert!(m.contains("run.duration_h") && m.contains("60"), "{m}");
    // The hold beyond the span is at rest (kinematically consistent), not
    // moving at the last row's velocity with the position frozen.
    let src = drins::truth::source::TruthSource::new(&sc.truth).unwrap();
    let held = src.sample(120.0);
    assert_eq!(held.v_eb_n, [0.0; 3]);
    let m = err(src.try_sample(120.0));
    assert!(m.contains("truth.path") && m.contains("120"), "{m}");
    std::fs::remove_dir_all(&dir).ok();
}

// ---- finding 9: bounded work ----

#[test]
fn finding9_absurd_sizes_are_rejected_by_name() {
    let m = err(Scenario::from_toml("[run]\nduration_h = 1e12\n", "s"));
    assert!(
        m.contains("run.duration_h") && m.contains("1000000000000"),
        "{m}"
    );
    let m = err(Scenario::from_toml("[run]\ncomm_step_s = 1e-300\n", "s"));
    assert!(m.contains("run.comm_step_s"), "{m}");
    let m = err(Scenario::from_toml(
        "[run]\nduration_h = 50000.0\n[sim]\nimu_rate_hz = 1000.0\n",
        "s",
    ));
    assert!(m.contains("run.duration_h") && m.contains("ticks"), "{m}");
    let mut sim = Simulator::new(&SimConfig::default(), &wuhan_at_rest()).unwrap();
    sim.set_target(&TruthSample {
        t_s: 10.0,
        ..wuhan_at_rest()
    })
    .unwrap();
    let m = err(sim.run_ticks(u64::MAX - 2));
    assert!(m.contains("ticks") && m.contains("limit"), "{m}");
    let m = err(sim.run_until(1e300));
    assert!(m.contains("ticks"), "{m}");
    assert_eq!(sim.tick(), 0, "nothing ran");
}

// ---- finding 10: JSON scenarios are objects ----

#[test]
fn finding10_json_array_is_not_a_scenario() {
    for text in ["[]", "[{}]", "3", "\"run\"", "null"] {
        let m = err(Scenario::from_json(text, "s.json"));
        assert!(m.contains("expected a JSON object"), "{text}: {m}");
    }
    assert!(Scenario::from_json("{}", "s.json").is_ok());
}

// ---- findings 3, 9, 10 through the CLI binary ----

fn drins(args: &[&str], dir: &std::path::Path) -> (i32, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_drins"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn cli_failures_keep_previous_results_and_reject_bad_arguments() {
    let dir = std::env::temp_dir().join(format!("drins-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let w = |name: &str, text: &str| std::fs::write(dir.join(name), text).unwrap();
    w("results.csv", "previous results\n");
    w(
        "missing_csv.toml",
        "[truth]\nkind = \"csv\"\npath = \"nope.csv\"\n",
    );
    w("rate0.toml", "[sim.turntable]\nrate_deg_per_s = 0.0\n");
    w(
        "ok.toml",
        "[run]\nduration_h = 0.01\n[sim]\nimu_rate_hz = 10.0\n",
    );
    w("arr.json", "[]");
    // Finding 3: a failing run leaves the previous file untouched, and no temporary file.
    for sc in ["missing_csv.toml", "rate0.toml", "arr.json"] {
        let (code, e) = drins(&["run", sc, "--out", "results.csv", "--quiet"], &dir);
        assert_eq!(code, 1, "{sc}: {e}");
        assert_eq!(
            std::fs::read_to_string(dir.join("results.csv")).unwrap(),
            "previous results\n",
            "{sc}"
        );
    }
    // Finding 10: unknown options and bad values exit 2 and write nothing.
    let (code, e) = drins(&["run", "ok.toml", "--ouput", "x.csv"], &dir);
    assert!(code == 2 && e.contains("--ouput"), "{code} {e}");
    let (code, e) = drins(&["montecarlo", "ok.toml", "--runs", "0"], &dir);
    assert!(code == 2 && e.contains("--runs"), "{code} {e}");
    // Finding 9: absurd sizes are rejected, nothing wraps.
    let (code, e) = drins(&["montecarlo", "ok.toml", "--runs", "1000000000000"], &dir);
    assert!(code == 2 && e.contains("--runs"), "{code} {e}");
    let (code, e) = drins(
        &[
            "montecarlo",
            "ok.toml",
            "--runs",
            "2",
            "--threads",
            "100000",
        ],
        &dir,
    );
    assert!(code == 2 && e.contains("--threads"), "{code} {e}");
    let max = u64::MAX.to_string();
    let (code, e) = drins(
        &["montecarlo", "ok.toml", "--runs", "2", "--seed-base", &max],
        &dir,
    );
    assert!(code == 1 && e.contains("--seed-base"), "{code} {e}");
    for sub in ["run", "montecarlo", "merge", "defaults"] {
        let (code, _) = drins(&[sub, "--help"], &dir);
        assert_eq!(code, 0, "{sub} --help");
    }
    // A good run replaces the file whole.
    let (code, e) = drins(&["run", "ok.toml", "--out", "results.csv", "--quiet"], &dir);
    assert_eq!(code, 0, "{e}");
    let text = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert!(text.starts_with("time_h,"), "{text}");
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect();
    assert!(left.is_empty(), "temporary files left: {left:?}");
    assert!(!dir.join("x.csv").exists());
    std::fs::remove_dir_all(&dir).ok();
}

// ---- randomized, seeded, time-bounded ----

use drins::rng::SplitMix64;

/// Random overwrites, bit flips, truncations and extensions of simulator
/// state bytes: each is rejected, or decodes to a state that steps 200
/// ticks like a freshly built simulator of its configuration (no hang; no
/// finite but absurd evolving number that passes the state check and then
/// breaks the first ticks; a decoded configuration whose sensor errors
/// overflow fails as a new simulator of it does). 3000 trials, seed 12.
#[test]
fn random_corrupted_state_bytes_never_hang() {
    let mut r = SplitMix64(12);
    let mut sim = Simulator::new(&SimConfig::default(), &wuhan_at_rest()).unwrap();
    sim.advance_to(&TruthSample {
        t_s: 2.0,
        ..wuhan_at_rest()
    })
    .unwrap();
    let good = sim.to_bytes();
    let (mut rejected, mut accepted) = (0, 0);
    let mut broken = Vec::new();
    let start = std::time::Instant::now();
    for trial in 0..3000 {
        let mut b = good.clone();
        match r.below(4) {
            0 => {
                let i = r.below(b.len() as u64) as usize;
                b[i] ^= 1 << r.below(8);
            }
            1 => {
                for _ in 0..1 + r.below(8) {
                    let i = r.below(b.len() as u64) as usize;
                    b[i] = r.next_u64() as u8;
                }
            }
            2 => b.truncate(r.below(b.len() as u64) as usize),
            _ => b.extend((0..1 + r.below(16)).map(|_| r.next_u64() as u8)),
        }
        match Simulator::from_bytes(&b) {
            Err(_) => rejected += 1,
            Ok(mut s) => {
                accepted += 1;
                let t = s.time_s();
                let target = TruthSample {
                    t_s: t + 1.0,
                    ..wuhan_at_rest()
                };
                if let Err(e) = s.set_target(&target).and_then(|_| s.run_ticks(200)) {
                    let mut fresh = Simulator::new(s.config(), &wuhan_at_rest()).unwrap();
                    let same = fresh
                        .set_target(&TruthSample {
                            t_s: 1.0,
                            ..wuhan_at_rest()
                        })
                        .and_then(|_| fresh.run_ticks(200));
                    if same.is_ok() {
                        broken.push(format!("trial {trial}: {e}"));
                    }
                }
            }
        }
    }
    println!(
        "corrupted states: {rejected} rejected, {accepted} accepted and stepped, {:.2} s",
        start.elapsed().as_secs_f64()
    );
    assert!(rejected > 0);
    assert!(
        broken.is_empty(),
        "accepted states that do not step: {broken:#?}"
    );
}

/// Mutated scenario text through the TOML and JSON parsers: every mutation
/// is parsed or rejected with an error, never a panic; an accepted scenario
/// passes the bounded-work limits. 4000 mutations, seed 5.
#[test]
fn random_mutated_scenarios_parse_or_fail_cleanly() {
    let toml_base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/stationary_tpr/scenario.toml"
    ))
    .unwrap();
    let json_base = serde_json::to_string(&Scenario::from_toml(&toml_base, "s").unwrap()).unwrap();
    let tokens = [
        "1e300",
        "-1",
        "0",
        "nan",
        "inf",
        "1e-300",
        "\"x\"",
        "[]",
        "{}",
        "true",
        "18446744073709551615",
        "-0.0",
    ];
    let mut r = SplitMix64(5);
    let (mut ok, mut bad) = (0, 0);
    for k in 0..4000 {
        let (base, json) = if k % 2 == 0 {
            (&toml_base, false)
        } else {
            (&json_base, true)
        };
        let mut text: Vec<char> = base.chars().collect();
        for _ in 0..1 + r.below(3) {
            let i = r.below(text.len() as u64) as usize;
            match r.below(3) {
                0 => {
                    let tok = tokens[r.below(tokens.len() as u64) as usize];
                    let end = (i + 1 + r.below(6) as usize).min(text.len());
                    text.splice(i..end, tok.chars());
                }
                1 => {
                    text.remove(i);
                }
                _ => text.insert(
                    i,
                    ['[', ']', '{', '"', '=', ',', ':', '9'][r.below(8) as usize],
                ),
            }
        }
        let text: String = text.into_iter().collect();
        let res = std::panic::catch_unwind(|| {
            if json {
                Scenario::from_json(&text, "m.json")
            } else {
                Scenario::from_toml(&text, "m.toml")
            }
        })
        .expect("the parser must not panic");
        match res {
            Ok(s) => {
                ok += 1;
                assert!(s.run.duration_h <= drins::limits::MAX_DURATION_H);
                assert!(s.run.comm_step_s >= drins::limits::MIN_COMM_STEP_S);
            }
            Err(e) => {
                bad += 1;
                assert!(!e.to_string().is_empty());
            }
        }
    }
    println!("mutated scenarios: {ok} accepted, {bad} rejected");
    assert!(bad > 0 && ok > 0);
}

// ---- second round: H1, scheduled fixes that share an IMU tick ----

/// The run of `cfg` at Wuhan over `ticks` ticks, and the restore of its own
/// saved state at the end.
fn run_fixes(cfg: &SimConfig, ticks: u64) -> drins::Result<Simulator> {
    let mut sim = Simulator::new(cfg, &wuhan_at_rest())?;
    sim.set_target(&TruthSample {
        t_s: ticks as f64 / cfg.imu_rate_hz + 1.0,
        ..wuhan_at_rest()
    })?;
    sim.run_ticks(ticks)?;
    Simulator::from_bytes(&sim.to_bytes())?;
    Ok(sim)
}

/// Two scheduled fixes that round to one IMU tick (less than half a tick
/// apart, or both before the first tick) are refused, naming both, whatever
/// the method; before, the second and every later fix were silently lost
/// ("resets 1" of 4) and the run's own saved state could not be restored.
#[test]
fn h1_fixes_on_one_tick_are_refused_naming_both() {
    use drins::reset::ResetMethod;
    for (rate, times, i) in [
        (200.0, vec![0.001, 0.0010001, 0.002, 0.003], 1),
        // 1 Hz: 0.4 s apart.
        (1.0, vec![0.5, 1.0, 1.0 + 0.4 / HOUR_S], 2),
        // Both before the first tick: each a fix at tick 1.
        (10.0, vec![0.01 / HOUR_S, 0.12 / HOUR_S], 1),
    ] {
        for method in [
            ResetMethod::None,
            ResetMethod::Conventional,
            ResetMethod::Kalman,
            ResetMethod::Tpr,
        ] {
            let mut cfg = SimConfig {
                imu_rate_hz: rate,
                ..SimConfig::default()
            };
            cfg.reset.method = method;
            cfg.reset.fix_times_h = times.clone();
            let m = err(cfg.validate());
            assert!(
                m.contains(&format!("`reset.fix_times_h[{i}]`"))
                    && m.contains(&format!("`reset.fix_times_h[{}]`", i - 1))
                    && m.contains("tick"),
                "{rate} Hz {method:?}: {m}"
            );
            let m = err(Simulator::new(&cfg, &wuhan_at_rest()));
            assert!(m.contains("same IMU tick"), "{m}");
        }
    }
    // Half a tick and more apart: every fix is taken.
    let mut cfg = SimConfig {
        imu_rate_hz: 200.0,
        ..SimConfig::default()
    };
    cfg.reset.method = ResetMethod::Conventional;
    cfg.reset.fix_times_h = vec![0.001, 0.001 + 0.0026 / HOUR_S, 0.002, 0.003];
    let sim = run_fixes(&cfg, 3000).unwrap();
    assert_eq!(sim.reset_state().count, 4);
    // Through the CLI: exit 1 naming both fixes, nothing written.
    let dir = std::env::temp_dir().join(format!("drins-h1-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("h1.toml"),
        "[run]\nduration_h = 0.01\n[sim.reset]\nmethod = \"conventional\"\n\
         fix_times_h = [0.001, 0.0010001, 0.002, 0.003]\n",
    )
    .unwrap();
    let (code, e) = drins(&["run", "h1.toml", "--out", "h1.csv", "--quiet"], &dir);
    assert!(
        code == 1 && e.contains("reset.fix_times_h[1]") && e.contains("reset.fix_times_h[0]"),
        "{code} {e}"
    );
    assert!(!dir.join("h1.csv").exists());
    std::fs::remove_dir_all(&dir).ok();
}

/// Randomized (seed 25, 400 draws): scheduled fix times drawn close
/// together — within half a tick, around one tick, a few ticks apart, the
/// first inside the first tick — at 1, 10 and 200 Hz with none,
/// conventional and kalman. Each schedule is refused naming two neighbours
/// that share a tick, or every fix is taken (the reset count, or the time
/// of the last fix for `none`) and the run's saved state restores.
#[test]
fn random_close_fix_times_each_fire_or_are_refused_by_name() {
    use drins::reset::ResetMethod;
    let mut r = SplitMix64(25);
    let (mut refused, mut taken) = (0, 0);
    for _ in 0..400 {
        let rate = [1.0, 10.0, 200.0][r.below(3) as usize];
        let method = [
            ResetMethod::None,
            ResetMethod::Conventional,
            ResetMethod::Kalman,
        ][r.below(3) as usize];
        let n = 2 + r.below(4) as usize;
        // Gaps in ticks: within half a tick, around one, or a few.
        let mut t_ticks = if r.below(4) == 0 {
            r.unit().max(1e-6)
        } else {
            1.0 + r.below(20) as f64 + r.unit()
        };
        let mut times = Vec::new();
        for _ in 0..n {
            times.push(t_ticks / rate / HOUR_S);
            t_ticks += match r.below(3) {
                0 => 0.5 * r.unit() + 1e-9,
                1 => 0.4 + 1.2 * r.unit(),
                _ => 1.0 + 5.0 * r.unit(),
            };
        }
        let mut cfg = SimConfig {
            imu_rate_hz: rate,
            ..SimConfig::default()
        };
        cfg.reset.method = method;
        cfg.reset.fix_times_h = times.clone();
        match cfg.validate() {
            Err(e) => {
                refused += 1;
                let m = e.to_string();
                let named = (1..n).any(|i| {
                    m.contains(&format!("`reset.fix_times_h[{i}]`"))
                        && m.contains(&format!("`reset.fix_times_h[{}]`", i - 1))
                });
                assert!(named && m.contains("same IMU tick"), "{times:?}: {m}");
            }
            Ok(()) => {
                taken += 1;
                let sim = run_fixes(&cfg, t_ticks.ceil() as u64 + 2)
                    .unwrap_or_else(|e| panic!("{rate} Hz {method:?} {times:?}: {e}"));
                let rs = sim.reset_state();
                if method == ResetMethod::None {
                    let last = rs.last_event.expect("the last fix was recorded").t_s;
                    let want = ((times[n - 1] * HOUR_S * rate).round()).max(1.0) / rate;
                    assert!(
                        (last - want).abs() < 1e-9,
                        "{times:?}: last fix at {last} s"
                    );
                } else {
                    assert_eq!(rs.count as usize, n, "{rate} Hz {method:?} {times:?}");
                }
            }
        }
    }
    println!("close fix times: {refused} refused, {taken} run with every fix");
    assert!(refused > 50 && taken > 50, "{refused} {taken}");
}

// ---- second round: L13, the time limit holds for the time reached ----

/// |t| <= 1e10 s is a limit on the time reached, not only on the start
/// time: running past it is refused by name (it was accepted).
#[test]
fn l13_running_past_the_time_limit_is_refused() {
    let t0 = drins::limits::MAX_ABS_TIME_S - 0.5;
    let s0 = TruthSample {
        t_s: t0,
        ..wuhan_at_rest()
    };
    let mut sim = Simulator::new(&SimConfig::default(), &s0).unwrap();
    let m = err(sim.advance_to(&TruthSample {
        t_s: t0 + 1.0,
        ..s0
    }));
    assert!(m.contains("1e10") && m.contains("time"), "{m}");
    assert_eq!(sim.tick(), 0, "nothing ran");
    // Up to the limit it runs.
    sim.advance_to(&TruthSample {
        t_s: drins::limits::MAX_ABS_TIME_S,
        ..s0
    })
    .unwrap();
}

// ---- second round: M5, L14 — inputs the core refuses by name ----

/// An external fix's longitude is range-checked: beyond one turn (±360°)
/// it is refused by name and nothing changes (1e300, 1e6 and 3600 were
/// applied, moving the INS 355 km to 15 900 km).
#[test]
fn m5_fix_longitude_beyond_one_turn_is_refused() {
    use drins::units::DEG;
    let mut cfg = SimConfig::default();
    cfg.reset.method = drins::reset::ResetMethod::Conventional;
    let mut sim = Simulator::new(&cfg, &wuhan_at_rest()).unwrap();
    sim.advance_to(&TruthSample {
        t_s: 10.0,
        ..wuhan_at_rest()
    })
    .unwrap();
    let before = sim.to_bytes();
    for lon in [1e300, 1e6, 3600.0, -360.5, f64::NAN] {
        let m = err(sim.apply_fix(WUHAN_LAT_DEG * DEG, lon * DEG));
        assert!(m.contains("fix.longitude"), "{lon}: {m}");
        assert!(!m.contains("00000000000"), "{lon}: {m}");
        assert_eq!(
            sim.to_bytes(),
            before,
            "{lon}: the refused fix changed the state"
        );
    }
    for lon in [WUHAN_LON_DEG, WUHAN_LON_DEG - 360.0, 360.0] {
        sim.apply_fix(WUHAN_LAT_DEG * DEG, lon * DEG).unwrap();
    }
    assert_eq!(sim.reset_state().count, 3);
}

/// L14: an external damping reference beyond `plausibility.speed_max` is
/// refused by name (1e300 was accepted and the next step failed as
/// non-finite without naming it); huge values print short; a speed that
/// overflows its norm is printed, not "inf m/s".
#[test]
fn l14_reference_velocity_and_message_numbers() {
    let mut sim = Simulator::new(&SimConfig::default(), &wuhan_at_rest()).unwrap();
    for r in [[1e300, 0.0], [0.0, -500.0]] {
        let m = err(sim.set_reference_velocity(Some(r)));
        assert!(
            m.contains("ref.v_") && m.contains("plausibility.speed_max"),
            "{r:?}: {m}"
        );
        assert!(!m.contains("00000000000"), "{m}");
    }
    sim.set_reference_velocity(Some([10.0, -3.0])).unwrap();
    sim.set_reference_velocity(None).unwrap();
    let fast = TruthSample {
        t_s: 1.0,
        v_eb_n: [1e200, 1e200, 0.0],
        ..wuhan_at_rest()
    };
    let m = err(sim.check_inputs(None, &fast));
    assert!(m.contains("e200 m/s") && !m.contains("inf"), "{m}");
    let far = TruthSample {
        lon_rad: 1e308,
        ..wuhan_at_rest()
    };
    let m = err(far.validate());
    assert!(
        m.contains("truth.longitude") && !m.contains("00000000000"),
        "{m}"
    );
    let m = err(Scenario::from_toml(
        "[sim.damping]\nratio = 1e308\n",
        "s.toml",
    ));
    assert!(m.contains("got 1e308"), "{m}");
}

// ---- second round: L2, JSON scenarios refuse duplicate keys ----

/// A key given twice in a JSON scenario is refused by name (serde_json
/// kept the last one; TOML refuses, and so did the earlier JSON parser).
#[test]
fn l2_duplicate_json_keys_are_refused() {
    for (text, key) in [
        (r#"{"sim": {"seed": 1, "seed": 2}}"#, "seed"),
        (
            r#"{"run": {}, "truth": {}, "run": {"duration_h": 2.0}}"#,
            "run",
        ),
        (
            r#"{"sim": {"reset": {"method": "tpr", "fix_times_h": [1.0, 5.0], "method": "none"}}}"#,
            "method",
        ),
    ] {
        let m = err(Scenario::from_json(text, "s.json"));
        assert!(
            m.contains(&format!("duplicate key `{key}`")) && m.contains("s.json"),
            "{text}: {m}"
        );
    }
    let m = err(Scenario::from_toml("[sim]\nseed = 1\nseed = 2\n", "s.toml"));
    assert!(m.contains("seed"), "{m}");
    // Keys that differ are fine, also when they repeat across objects.
    let s = Scenario::from_json(
        r#"{"run": {"duration_h": 2.0}, "sim": {"seed": 4, "reset": {"method": "tpr", "fix_times_h": [1.0, 5.0]}, "gyro": {"arw_deg_per_sqrt_h": 0.001}}}"#,
        "s.json",
    )
    .unwrap();
    assert_eq!((s.run.duration_h, s.sim.seed), (2.0, 4));
}

// ---- second round: H2, L8, L10 — what `--out` may name ----

fn tmp_files(dir: &std::path::Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect()
}

fn cli_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("drins-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("ok.toml"),
        "[run]\nduration_h = 0.01\n[sim]\nimu_rate_hz = 10.0\n",
    )
    .unwrap();
    // Tens of seconds of work: only a check before the run fails fast.
    std::fs::write(dir.join("long.toml"), "[run]\nduration_h = 1000.0\n").unwrap();
    dir
}

/// H2: `--out` is renamed over only when it names a regular file (or
/// nothing): a symlink is followed to its file and stays a symlink, a FIFO
/// is written through and stays a FIFO, a device is written through (and
/// a write error on it is reported); before, each was replaced by a
/// regular file (as root `--out /dev/full` replaced the device node).
/// L10: a directory, a missing directory or a dangling symlink is refused
/// before the run (it failed only after the whole run).
#[cfg(unix)]
#[test]
fn h2_l10_out_never_replaces_a_symlink_fifo_or_device_and_fails_first() {
    use std::os::unix::fs::FileTypeExt;
    let dir = cli_dir("out");
    std::fs::create_dir(dir.join("res")).unwrap();
    std::fs::write(dir.join("res/target.csv"), "old\n").unwrap();
    std::os::unix::fs::symlink("res/target.csv", dir.join("link.csv")).unwrap();
    let (code, e) = drins(&["run", "ok.toml", "--out", "link.csv", "--quiet"], &dir);
    assert_eq!(code, 0, "{e}");
    let link = std::fs::symlink_metadata(dir.join("link.csv")).unwrap();
    assert!(link.file_type().is_symlink(), "the symlink was replaced");
    let text = std::fs::read_to_string(dir.join("res/target.csv")).unwrap();
    assert!(text.starts_with("time_h,"), "{text}");
    assert!(tmp_files(&dir).is_empty() && tmp_files(&dir.join("res")).is_empty());

    let fifo = dir.join("pipe");
    let st = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(st.success());
    let reader = Command::new("cat")
        .arg(&fifo)
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let (code, e) = drins(&["run", "ok.toml", "--out", "pipe", "--quiet"], &dir);
    let is_fifo = std::fs::symlink_metadata(&fifo)
        .unwrap()
        .file_type()
        .is_fifo();
    if !is_fifo {
        // Unblock the reader before failing.
        let _ = std::fs::remove_file(&fifo);
        let mut reader = reader;
        let _ = reader.kill();
        panic!("the FIFO was replaced by a regular file (exit {code}: {e})");
    }
    assert_eq!(code, 0, "{e}");
    let got = reader.wait_with_output().unwrap();
    assert!(String::from_utf8_lossy(&got.stdout).starts_with("time_h,"));

    let o = Command::new(env!("CARGO_BIN_EXE_drins"))
        .args(["run", "ok.toml", "--out", "/dev/stdout", "--quiet"])
        .current_dir(&dir)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{o:?}");
    let summary = text.find("max radial error").expect("the summary");
    assert!(text.starts_with("time_h,") && summary > 1000, "{text}");
    let (code, e) = drins(&["run", "ok.toml", "--out", "/dev/null", "--quiet"], &dir);
    assert_eq!(code, 0, "{e}");
    let null = std::fs::metadata("/dev/null").unwrap();
    assert!(null.file_type().is_char_device());
    if std::path::Path::new("/dev/full").exists() {
        let (code, e) = drins(&["run", "ok.toml", "--out", "/dev/full", "--quiet"], &dir);
        assert!(code == 1 && e.contains("/dev/full"), "{code} {e}");
        let full = std::fs::metadata("/dev/full").unwrap();
        assert!(full.file_type().is_char_device());
    }

    // L10: refused before the run, naming --out.
    std::os::unix::fs::symlink("nowhere/x.csv", dir.join("dangling.csv")).unwrap();
    for (out, says) in [
        ("res", "is a directory"),
        ("missing/r.csv", "missing/r.csv"),
        ("dangling.csv", "missing file"),
    ] {
        for cmd in [
            &["run", "long.toml", "--quiet", "--out", out][..],
            &["montecarlo", "long.toml", "--runs", "4", "--out", out],
            &["covariance", "long.toml", "--out", out],
        ] {
            let t = std::time::Instant::now();
            let (code, e) = drins(cmd, &dir);
            assert!(code == 1 && e.contains(says), "{cmd:?}: {code} {e}");
            assert!(t.elapsed().as_secs_f64() < 5.0, "{cmd:?} ran first");
        }
    }
    assert!(std::fs::symlink_metadata(dir.join("res")).unwrap().is_dir());
    assert!(tmp_files(&dir).is_empty());
    std::fs::remove_dir_all(&dir).ok();
}

/// L8: the temporary file is removed when SIGINT, SIGTERM or SIGXFSZ ends
/// the run (`.out.csv.tmp-PID` was left behind), and the previous results
/// stay.
#[cfg(unix)]
#[test]
fn l8_signals_leave_no_temporary_file() {
    use std::os::unix::process::ExitStatusExt;
    let dir = cli_dir("sig");
    std::fs::write(dir.join("r.csv"), "previous\n").unwrap();
    for sig in ["INT", "TERM"] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_drins"))
            .args(["run", "long.toml", "--quiet", "--out", "r.csv"])
            .current_dir(&dir)
            .spawn()
            .unwrap();
        let t = std::time::Instant::now();
        while tmp_files(&dir).is_empty() && t.elapsed().as_secs_f64() < 20.0 {
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        assert!(!tmp_files(&dir).is_empty(), "no temporary file appeared");
        let st = Command::new("kill")
            .args([format!("-{sig}"), child.id().to_string()])
            .status()
            .unwrap();
        assert!(st.success());
        let st = child.wait().unwrap();
        assert!(st.signal().is_some(), "{sig}: {st:?}");
        assert_eq!(tmp_files(&dir), Vec::<String>::new(), "SIG{sig}");
        assert_eq!(
            std::fs::read_to_string(dir.join("r.csv")).unwrap(),
            "previous\n"
        );
    }
    // A file size limit of 1 block: SIGXFSZ at the first write past it.
    let bin = env!("CARGO_BIN_EXE_drins");
    let st = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -f 1 && exec '{bin}' run ok.toml --quiet --out r.csv"
        ))
        .current_dir(&dir)
        .status()
        .unwrap();
    assert!(!st.success(), "{st:?}");
    assert_eq!(tmp_files(&dir), Vec::<String>::new(), "SIGXFSZ");
    assert_eq!(
        std::fs::read_to_string(dir.join("r.csv")).unwrap(),
        "previous\n"
    );
    std::fs::remove_dir_all(&dir).ok();
}
