//! Trajectory.fmu through the shell's safe instance: the outputs are the
//! core's truth sources sampled at the communication points, GNSS pulses,
//! named parameter errors, and FMU states — bit-identical replays, a CSV
//! trajectory whose state stays small and is refused when the file changed,
//! and the state fuzz (byte overwrites, truncation, trailing bytes): every
//! accepted state steps and reads without NaN.

use drins::truth::source::TruthSource;
use drins::units::DEG;
use drins_fmi2_shell::{fuzz, Access, FmiState};
use drins_trajectory_fmu::{vars, Trajectory};

fn vr(n: &str) -> u32 {
    vars::by_name(n).unwrap().vr
}

fn started(kind: i32, extra: &[(&str, f64)]) -> Trajectory {
    let mut m = Trajectory::default();
    m.setup_experiment(0.0, None).unwrap();
    m.enter_initialization_mode().unwrap();
    m.set(vr("trajectory.kind"), "Integer", kind as f64)
        .unwrap();
    for (n, x) in extra {
        let fam = if n.ends_with("seed") {
            "Integer"
        } else {
            "Real"
        };
        m.set(vr(n), fam, *x).unwrap();
    }
    m.exit_initialization_mode().unwrap();
    m
}

/// Every output (Reals, then fix.valid) as bits.
fn outputs(m: &Trajectory) -> Vec<u64> {
    let rows = vars::VARS
        .iter()
        .filter(|v| matches!(v.access, Access::Output(_)));
    rows.map(|v| m.get(v.vr, v.ty.family()).unwrap().to_bits())
        .collect()
}

fn steps(m: &mut Trajectory, n: usize, h: f64) -> Vec<Vec<u64>> {
    (0..n)
        .map(|_| {
            let t = m.last_successful_time();
            m.do_step(t, h).unwrap();
            outputs(m)
        })
        .collect()
}

#[test]
fn outputs_are_the_core_route_sampled_at_the_communication_points() {
    let mut m = started(1, &[("trajectory.duration", 2.0), ("trajectory.seed", 3.0)]);
    let route = TruthSource::new(&drins::truth::routes::WUHAN_KAIFENG.config(2.0, 3)).unwrap();
    steps(&mut m, 50, 20.0);
    let s = route.sample(1000.0);
    assert_eq!(
        m.get(vr("truth.latitude"), "Real").unwrap(),
        s.lat_rad / DEG
    );
    assert_eq!(m.get(vr("truth.v_north"), "Real").unwrap(), s.v_eb_n[1]);
}

#[test]
fn fixes_are_one_step_pulses_near_the_truth() {
    let mut m = started(
        0,
        &[("gnss.t1", 0.01), ("gnss.t2", 0.02), ("gnss.noise", 5.0)],
    );
    let mut pulses = Vec::new();
    let mut t = 0.0;
    for _ in 0..100 {
        m.do_step(t, 1.0).unwrap();
        t += 1.0;
        if m.get(vr("fix.valid"), "Boolean").unwrap() == 1.0 {
            pulses.push(t);
            let dlat = (m.get(vr("fix.latitude"), "Real").unwrap() - 30.3947) * 111e3;
            assert!(dlat.abs() < 50.0 && dlat != 0.0, "{dlat}");
        }
    }
    assert_eq!(pulses, vec![36.0, 72.0]);
}

#[test]
fn bad_parameters_are_named() {
    let mut m = Trajectory::default();
    m.enter_initialization_mode().unwrap();
    let e = m.set(vr("trajectory.kind"), "Integer", 9.0).unwrap_err();
    assert!(e.contains("trajectory.kind") && e.contains('9'), "{e}");
    m.set(vr("trajectory.kind"), "Integer", 3.0).unwrap();
    let e = m.exit_initialization_mode().unwrap_err();
    assert!(e.contains("trajectory.file"), "{e}");
    m.set_strings(&[(vr("trajectory.file"), "/nonexistent.csv")])
        .unwrap();
    let e = m.exit_initialization_mode().unwrap_err();
    assert!(e.contains("nonexistent"), "{e}");
    let e = m.get(vr("trajectory.file"), "Real").unwrap_err();
    assert!(
        e.contains("is of type String but was accessed as Real"),
        "{e}"
    );
}

/// L4: a set array with one bad element changes nothing (strings too).
#[test]
fn set_arrays_are_atomic() {
    let mut m = Trajectory::default();
    m.enter_initialization_mode().unwrap();
    let (noise, dur) = (vr("gnss.noise"), vr("trajectory.duration"));
    let e = m
        .set_many("Real", &[(noise, 7.0), (dur, -1.0)])
        .unwrap_err();
    assert!(e.contains("trajectory.duration") && e.contains("-1"), "{e}");
    assert_eq!(
        m.get(noise, "Real").unwrap(),
        3.0,
        "first element not applied"
    );
    let file = vr("trajectory.file");
    let e = m.set_strings(&[(file, "a.csv"), (noise, "x")]).unwrap_err();
    assert!(e.contains("gnss.noise"), "{e}");
    assert_eq!(m.get_string(file).unwrap(), "");
    m.set_many("Real", &[(noise, 7.0), (dur, 1.0)]).unwrap();
    assert_eq!(m.get(noise, "Real").unwrap(), 7.0);
}

#[test]
fn state_bytes_round_trip_bit_identical_through_both_fixes() {
    let mut m = started(
        2,
        &[
            ("trajectory.duration", 1.0),
            ("gnss.t1", 0.05),
            ("gnss.t2", 0.1),
        ],
    );
    steps(&mut m, 2, 100.0);
    // After the first fix (t = 200 s), before the second (360 s): the
    // restored GNSS generator must draw the second fix's noise again.
    let b = m.state_bytes().unwrap();
    let a = steps(&mut m, 3, 100.0);
    m.restore_bytes(&b).unwrap();
    assert_eq!(a, steps(&mut m, 3, 100.0));
    // At a pulse (fix.valid true): the state restores the pulse itself.
    let mut m = started(2, &[("trajectory.duration", 1.0), ("gnss.t1", 0.05)]);
    steps(&mut m, 2, 100.0);
    assert_eq!(m.get(vr("fix.valid"), "Boolean").unwrap(), 1.0);
    let at_pulse = outputs(&m);
    let b = m.state_bytes().unwrap();
    let a = steps(&mut m, 2, 100.0);
    m.restore_bytes(&b).unwrap();
    assert_eq!(outputs(&m), at_pulse);
    assert_eq!(a, steps(&mut m, 2, 100.0));
    assert!(m.snapshot_from_bytes(&b[..10]).is_err());
    // Between two fixes of one step, the second one pending (L5): restored,
    // it is raised at the same point with the same noise.
    let mut m = started(0, &[("gnss.t1", 0.05), ("gnss.t2", 0.0501)]);
    steps(&mut m, 2, 100.0);
    let b = m.state_bytes().unwrap();
    let a = steps(&mut m, 3, 100.0);
    let pulse = vars::VARS
        .iter()
        .filter(|v| matches!(v.access, Access::Output(_)))
        .position(|v| v.name == "fix.valid")
        .unwrap();
    assert_eq!(
        a.iter().map(|o| o[pulse]).collect::<Vec<_>>(),
        [0, 1f64.to_bits(), 0]
    );
    m.restore_bytes(&b).unwrap();
    assert_eq!(a, steps(&mut m, 3, 100.0));
}

/// A CSV trajectory of `rows` rows at 1 Hz heading east out of Wuhan.
fn write_csv(path: &std::path::Path, rows: usize, v_east: f64) {
    let mut s = String::from("time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg\n");
    for k in 0..rows {
        let lon = 114.3494 + k as f64 * v_east / 96_000.0;
        s.push_str(&format!(
            "{k},30.3947,{lon},25,{v_east},0,0,0,0,{}\n",
            (350.0 + k as f64 * 0.1) % 360.0
        ));
    }
    std::fs::write(path, s).unwrap();
}

fn csv_instance(path: &std::path::Path) -> Trajectory {
    let mut m = Trajectory::default();
    m.enter_initialization_mode().unwrap();
    m.set(vr("trajectory.kind"), "Integer", 3.0).unwrap();
    m.set(vr("gnss.t1"), "Real", 0.002).unwrap();
    m.set_strings(&[(vr("trajectory.file"), path.to_str().unwrap())])
        .unwrap();
    m.exit_initialization_mode().unwrap();
    m
}

/// M6: the CSV is not in the state (a 200-MB file made a 162-MB state); it
/// is read again on restore and the state is refused, naming the file, when
/// its content changed.
#[test]
fn csv_state_is_small_and_checks_the_file() {
    let dir = std::env::temp_dir().join(format!("drins-traj-csv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (small, large) = (dir.join("small.csv"), dir.join("large.csv"));
    write_csv(&small, 100, 5.0);
    write_csv(&large, 50_000, 5.0);
    let mut sizes = Vec::new();
    for p in [&small, &large] {
        let mut m = csv_instance(p);
        steps(&mut m, 20, 1.0);
        let b = m.state_bytes().unwrap();
        sizes.push(b.len() - p.to_str().unwrap().len());
        let a = steps(&mut m, 5, 1.0);
        m.restore_bytes(&b).unwrap();
        assert_eq!(a, steps(&mut m, 5, 1.0), "{}", p.display());
    }
    println!(
        "state bytes without the path: {sizes:?} for a {} kB and a {} kB CSV",
        std::fs::metadata(&small).unwrap().len() / 1000,
        std::fs::metadata(&large).unwrap().len() / 1000
    );
    assert_eq!(sizes[0], sizes[1], "the state does not grow with the file");
    assert!(sizes[0] < 400, "{sizes:?}");
    let mut m = csv_instance(&large);
    steps(&mut m, 3, 1.0);
    let b = m.state_bytes().unwrap();
    write_csv(&large, 50_000, 5.5);
    let e = m.snapshot_from_bytes(&b).unwrap_err();
    assert!(
        e.contains("large.csv") && e.contains("has changed since the state was saved"),
        "{e}"
    );
    std::fs::remove_file(&large).unwrap();
    let e = m.snapshot_from_bytes(&b).unwrap_err();
    assert!(e.contains("large.csv"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

/// Steps an accepted state three times (if it may step) and reads every
/// output: nothing may fail or be NaN.
fn steps_and_reads_cleanly(m: &mut Trajectory) {
    if m.state() == FmiState::StepComplete {
        for _ in 0..3 {
            let t = m.last_successful_time();
            let h = m
                .lifecycle()
                .stop_time_s
                .map_or(10.0, |s| (s - t).min(10.0));
            if h <= 0.0 {
                break;
            }
            m.do_step(t, h)
                .unwrap_or_else(|e| panic!("an accepted state cannot step: {e}"));
        }
    }
    if let Some((name, x)) = fuzz::first_non_finite(m) {
        panic!("{name} = {x:?} after restoring an accepted state");
    }
}

/// M6: of 7 983 byte-overwritten states 7 136 used to be accepted, 3 then
/// gave NaN outputs and 67 could never step again; trailing bytes were
/// accepted. Now every accepted state steps and reads without NaN, and no
/// truncated or extended state is accepted: states of a route, of the
/// vehicle at rest, of two fixes in one step (the second one pending, L5)
/// and of a CSV trajectory (the file read again on restore).
#[test]
fn state_fuzz_accepts_only_states_that_step() {
    let t0 = std::time::Instant::now();
    let dir = temp_dir("fuzz");
    let csv = dir.join("fuzz.csv");
    write_csv_span(&csv, 0.0, 1.0, 2000, 12.0);
    let mut csv_m = Trajectory::default();
    csv_m.setup_experiment(0.0, Some(1500.0)).unwrap();
    csv_m.enter_initialization_mode().unwrap();
    csv_m.set(vr("trajectory.kind"), "Integer", 3.0).unwrap();
    csv_m.set(vr("gnss.t1"), "Real", 0.05).unwrap();
    csv_m
        .set_strings(&[(vr("trajectory.file"), csv.to_str().unwrap())])
        .unwrap();
    csv_m.exit_initialization_mode().unwrap();
    let mut total = fuzz::Counts::default();
    for mut m in [
        started(
            2,
            &[
                ("trajectory.duration", 1.0),
                ("gnss.t1", 0.05),
                ("gnss.t2", 0.1),
            ],
        ),
        started(0, &[("gnss.t1", 0.05), ("stationary.heading", 359.0)]),
        started(0, &[("gnss.t1", 0.05), ("gnss.t2", 0.0501)]),
        csv_m,
    ] {
        steps(&mut m, 2, 100.0);
        for good in [m.state_bytes().unwrap(), {
            steps(&mut m, 3, 77.0);
            m.state_bytes().unwrap()
        }] {
            let c = fuzz::states(&m, &good, 6, 1000, steps_and_reads_cleanly);
            total.accepted += c.accepted;
            total.rejected += c.rejected;
            let accepted = fuzz::truncated_or_extended_accepted(&m, &good, 1);
            assert!(
                accepted.is_empty(),
                "lengths {accepted:?} of {}",
                good.len()
            );
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    println!(
        "Trajectory state fuzz: {} accepted (stepped and read), {} rejected, {:.2} s",
        total.accepted,
        total.rejected,
        t0.elapsed().as_secs_f64()
    );
    assert!(total.accepted > 0 && total.rejected > 0, "{total:?}");
}

/// A CSV of `rows` rows every `dt_s` from `t0_s`, heading east at `v_east` m/s.
fn write_csv_span(path: &std::path::Path, t0_s: f64, dt_s: f64, rows: usize, v_east: f64) {
    let mut s = String::from("time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg\n");
    for k in 0..rows {
        let t = t0_s + k as f64 * dt_s;
        let lon = 114.3494 + t * v_east / 96_000.0;
        s.push_str(&format!("{t},30.3947,{lon},25,{v_east},0,0,0,0,90\n"));
    }
    std::fs::write(path, s).unwrap();
}

/// A CSV instance of `path` for an experiment from `start_s` to `stop_s`,
/// initialized (or the error of fmi2ExitInitializationMode).
fn csv_run(
    path: &std::path::Path,
    start_s: f64,
    stop_s: Option<f64>,
) -> Result<Trajectory, String> {
    let mut m = Trajectory::default();
    m.setup_experiment(start_s, stop_s).unwrap();
    m.enter_initialization_mode().unwrap();
    m.set(vr("trajectory.kind"), "Integer", 3.0).unwrap();
    m.set_strings(&[(vr("trajectory.file"), path.to_str().unwrap())])
        .unwrap();
    m.exit_initialization_mode()?;
    Ok(m)
}

fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("drins-traj-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// M4: a CSV shorter than the run used to hold the vehicle at rest past its
/// last row (v_east 10 → 0 m/s with fmi2OK, nothing logged) and before a late
/// first row; the CLI and the C API refuse the same file. Now a time outside
/// the rows is an error naming trajectory.file and its span: at
/// initialization for a start or a stop time outside it, at the step that
/// would leave it otherwise.
#[test]
fn csv_outside_its_rows_is_refused_naming_the_file_and_its_span() {
    let dir = temp_dir("span");
    let csv = dir.join("short.csv");
    write_csv_span(&csv, 0.0, 1.0, 101, 10.0);
    let v_east = vr("truth.v_east");
    // No stop time: the steps inside the rows run, the one past the last row fails.
    let mut m = csv_run(&csv, 0.0, None).unwrap();
    for _ in 0..10 {
        let t = m.last_successful_time();
        m.do_step(t, 10.0).unwrap();
        assert_eq!(m.get(v_east, "Real").unwrap(), 10.0, "t = {}", t + 10.0);
    }
    let e = m.do_step(100.0, 1.0).unwrap_err();
    assert!(
        e.contains("trajectory.file")
            && e.contains("short.csv")
            && e.contains("[0, 100] s")
            && e.contains("101 s"),
        "{e}"
    );
    assert_eq!(
        m.get(v_east, "Real").unwrap(),
        10.0,
        "a refused step changes nothing"
    );
    // A stop time past the last row, a start time before the first: refused at initialization.
    let e = csv_run(&csv, 0.0, Some(150.0)).err().unwrap();
    assert!(
        e.contains("trajectory.file") && e.contains("[0, 100] s") && e.contains("150"),
        "{e}"
    );
    let late = dir.join("late.csv");
    write_csv_span(&late, 50.0, 1.0, 51, 10.0);
    let e = csv_run(&late, 0.0, Some(80.0)).err().unwrap();
    assert!(
        e.contains("late.csv") && e.contains("[50, 100] s") && e.contains("starts at t = 0 s"),
        "{e}"
    );
    // Inside the rows (ends included) both run, and the last row is reached with its velocity.
    let mut m = csv_run(&late, 50.0, Some(100.0)).unwrap();
    steps(&mut m, 5, 10.0);
    assert_eq!(m.last_successful_time(), 100.0);
    assert_eq!(m.get(v_east, "Real").unwrap(), 10.0);
    std::fs::remove_dir_all(&dir).ok();
}

/// The M4 generator: CSV spans shorter than the run (late first rows, early
/// last rows, any row spacing), random start and stop times and step sizes.
/// Every initialization or step either runs inside the rows with the file's
/// own velocity (never the vehicle held at rest) or is refused naming the
/// file and its span; a refusal happens exactly when the start, the stop or
/// the step's end is outside the rows.
#[test]
fn random_csv_spans_shorter_than_the_run_never_hold_the_vehicle() {
    let t0 = std::time::Instant::now();
    let dir = temp_dir("spans");
    let mut r = drins::rng::SplitMix64(25);
    let mut counts = [0u32; 4]; // start refused, stop refused, ran to the end, step refused
    let v_east = vr("truth.v_east");
    for trial in 0..300 {
        let path = dir.join(format!("span{trial}.csv"));
        let first = [0.0, 3.0, 50.0][r.below(3) as usize];
        let dt = [0.5, 1.0, 2.0][r.below(3) as usize];
        let rows = 2 + r.below(60) as usize;
        let v = 1.0 + r.below(20) as f64;
        write_csv_span(&path, first, dt, rows, v);
        let last = first + (rows - 1) as f64 * dt;
        let start = [0.0, first, first + dt][r.below(3) as usize];
        let stop = match r.below(3) {
            0 => None,
            1 => Some(start + (last - start).max(0.0) * r.unit()),
            _ => Some(start + 200.0 * r.unit()),
        };
        let h = [0.3, 1.0, 2.5, 7.0][r.below(4) as usize];
        let inside = |t: f64| t >= first - 1e-6 && t <= last + 1e-6;
        let named = |e: &str| {
            e.contains(&format!("span{trial}.csv")) && e.contains(&format!("[{first}, {last}] s"))
        };
        let mut m = match csv_run(&path, start, stop) {
            Err(e) => {
                assert!(named(&e), "{e}");
                let start_out = !inside(start);
                assert!(
                    start_out || stop.is_some_and(|s| !inside(s)),
                    "refused inside the rows: {e}"
                );
                counts[if start_out { 0 } else { 1 }] += 1;
                continue;
            }
            Ok(m) => {
                assert!(inside(start) && stop.is_none_or(inside), "trial {trial}");
                m
            }
        };
        let end = stop.unwrap_or(last + 3.0 * h);
        loop {
            let t = m.last_successful_time();
            let step = h.min(end - t);
            if step <= 1e-9 {
                counts[2] += 1;
                break;
            }
            match m.do_step(t, step) {
                Ok(()) => {
                    assert!(inside(t + step), "trial {trial}: stepped to {} s", t + step);
                    assert_eq!(
                        m.get(v_east, "Real").unwrap(),
                        v,
                        "trial {trial}, t = {} s",
                        t + step
                    );
                }
                Err(e) => {
                    assert!(named(&e) && !inside(t + step), "trial {trial}: {e}");
                    counts[3] += 1;
                    break;
                }
            }
        }
    }
    std::fs::remove_dir_all(&dir).ok();
    println!(
        "CSV spans: {} starts and {} stops refused at initialization, {} runs to the end, {} refused at the step past the last row, {:.2} s",
        counts[0], counts[1], counts[2], counts[3], t0.elapsed().as_secs_f64()
    );
    assert!(counts.iter().all(|&n| n > 0), "{counts:?}");
}
