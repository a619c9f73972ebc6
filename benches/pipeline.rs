//! Whole-pipeline benchmark: truth → ideal IMU → turntable → sensor errors →
//! mechanization with damping, on a moving, swinging vehicle with the
//! 16-position table rotating and Table 1 sensors. See BENCHMARKS.md.
//!
//! Modes (`cargo bench --bench pipeline -- MODE`):
//! - default `[--hours H --repeat N]`: median IMU samples/s of N runs. The
//!   truth is sampled in 1-h chunks outside the timed region, so memory stays
//!   flat in the run length (`--hours 133 --repeat 1` is the Wuhan–Kaifeng length).
//! - `--together K [--hours H --repeat N]`: K seeds (1..=K) of the same run
//!   advanced together (`drins::sim::Batch`: the truth half of each tick
//!   computed once); median IMU samples/s per core over all K runs.
//! - `--mc [--seeds S --hours H --repeat N]`: Monte Carlo scaling, S seeds of an
//!   H-h run through `drins::montecarlo::run_seeds` with 1 and 2 threads.
//! - `--dump PATH [--minutes M]`: writes the ideal and the noisy increments and
//!   the truth of every tick of the first M minutes (format: see `dump`).
//! - `--replay PATH OUT [--noisy]`: integrates the dumped increments with
//!   `drins::mechanization::update` (no damping), prints samples/s and writes
//!   the state at every second to OUT (for bench/strapdown_compare.py).

use drins::attitude::q_s_b_from_gimbals;
use drins::imu::ImuErrors;
use drins::mechanization::{invert, update, Corrections, Increments, Kinematics};
use drins::sim::Batch;
use drins::truth::source::{RouteConfig, Stop, Swing, SwingAxis, TruthSource, TruthSourceConfig};
use drins::truth::{Segment, TruthState};
use drins::turntable::Turntable;
use drins::units::HOUR_S;
use drins::{SimConfig, Simulator, TruthSample};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use std::io::{Read, Write};
use std::time::Instant;

fn route() -> TruthSourceConfig {
    let base = [
        [30.45, 114.3494],
        [30.45, 114.42],
        [30.50, 114.40],
        [30.52, 114.30],
        [30.40, 114.30],
    ];
    let mut wp = Vec::new();
    // 1000 laps of ~45 km: longer than any run (133 h at ≤ 15 m/s ≈ 7200 km).
    for _ in 0..1000 {
        wp.extend(base.iter().cloned());
    }
    TruthSourceConfig::Route(RouteConfig {
        start_deg: [30.3947, 114.3494],
        waypoints_deg: wp,
        height_m: 30.0,
        cruise_speed_mps: 15.0,
        accel_mps2: 1.0,
        lateral_accel_mps2: 2.0,
        initial_stop_s: 60.0,
        stops: vec![Stop {
            waypoint: 1,
            duration_s: 300.0,
        }],
        grade_amplitude_m: 5.0,
        grade_wavelength_m: 4000.0,
        swings: vec![
            Swing {
                axis: SwingAxis::Roll,
                amplitude: 1.5,
                period_s: 4.0,
                phase_deg: 0.0,
            },
            Swing {
                axis: SwingAxis::Pitch,
                amplitude: 0.8,
                period_s: 7.0,
                phase_deg: 30.0,
            },
        ],
        swings_scale_with_speed: true,
    })
}

fn args() -> Vec<String> {
    std::env::args().collect()
}
fn arg(name: &str, default: f64) -> f64 {
    let a = args();
    a.iter()
        .position(|x| x == name)
        .and_then(|i| a.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}
fn arg_str(name: &str, k: usize) -> Option<String> {
    let a = args();
    a.iter()
        .position(|x| x == name)
        .and_then(|i| a.get(i + k))
        .cloned()
}
fn flag(name: &str) -> bool {
    args().iter().any(|x| x == name)
}
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

/// Communication step of the pipeline runs (s): truth samples at 1 Hz.
const COMM_S: f64 = 1.0;
/// Truth samples per chunk (pre-sampled outside the timed region).
const CHUNK: u64 = 3600;

/// Feeds the truth samples of `hours` at COMM_S to `advance`, sampled in
/// chunks outside the timed region; returns the seconds inside `advance`.
fn timed_steps(source: &TruthSource, hours: f64, mut advance: impl FnMut(&TruthSample)) -> f64 {
    let steps = (hours * HOUR_S / COMM_S).round() as u64;
    let mut timed = 0.0;
    let mut buf: Vec<TruthSample> = Vec::with_capacity(CHUNK as usize);
    let mut i = 1;
    while i <= steps {
        let n = CHUNK.min(steps - i + 1);
        buf.clear();
        buf.extend((i..i + n).map(|k| source.sample(k as f64 * COMM_S)));
        let t0 = Instant::now();
        for s in &buf {
            advance(s);
        }
        timed += t0.elapsed().as_secs_f64();
        i += n;
    }
    timed
}

/// One run of `hours` with `cfg`; returns (ticks, seconds inside the simulator, final radial error).
fn run(source: &TruthSource, cfg: &SimConfig, hours: f64) -> (u64, f64, f64) {
    let mut sim = Simulator::new(cfg, &source.sample(0.0)).expect("sim");
    let timed = timed_steps(source, hours, |s| sim.advance_to(s).expect("step"));
    (sim.tick(), timed, sim.errors().radial_m)
}

/// `k` seeds of a run of `hours` advanced together; returns (ticks of all
/// runs, seconds inside the simulators, median final radial error).
fn run_together(source: &TruthSource, k: u64, hours: f64) -> (u64, f64, f64) {
    let s0 = source.sample(0.0);
    let cfgs: Vec<SimConfig> = (1..=k)
        .map(|seed| SimConfig {
            seed,
            ..SimConfig::default()
        })
        .collect();
    let mut batch = Batch::new(&cfgs, &s0).expect("batch");
    let timed = timed_steps(source, hours, |s| batch.advance_to(s).expect("step"));
    let sims = batch.into_simulators();
    let ticks = sims.iter().map(|s| s.tick()).sum();
    (
        ticks,
        timed,
        median(sims.iter().map(|s| s.errors().radial_m).collect()),
    )
}

fn together() {
    let k = arg("--together", 8.0) as u64;
    let hours = arg("--hours", 1.0);
    let repeat = arg("--repeat", 5.0) as usize;
    let source = TruthSource::new(&route()).expect("route");
    let mut rates = Vec::new();
    for r in 0..repeat {
        let (ticks, dt, radial) = run_together(&source, k, hours);
        let rate = ticks as f64 / dt;
        eprintln!(
            "run {r}: {k} seeds, {ticks} ticks in {dt:.3} s = {:.3} M samples/s (median radial error {radial:.1} m)",
            rate / 1e6
        );
        rates.push(rate);
    }
    println!(
        "together: {k} seeds of a {hours} h moving run at 200 Hz advanced together, median of {repeat}: {:.3} M IMU samples/s per core",
        median(rates) / 1e6
    );
}

fn pipeline() {
    let hours = arg("--hours", 1.0);
    let repeat = arg("--repeat", 5.0) as usize;
    let source = TruthSource::new(&route()).expect("route");
    let cfg = SimConfig::default();
    let mut rates = Vec::new();
    for r in 0..repeat {
        let w0 = Instant::now();
        let (ticks, dt, radial) = run(&source, &cfg, hours);
        let rate = ticks as f64 / dt;
        eprintln!(
            "run {r}: {ticks} ticks in {dt:.3} s = {:.3} M samples/s (wall incl. truth sampling {:.3} s; radial error {radial:.1} m)",
            rate / 1e6,
            w0.elapsed().as_secs_f64()
        );
        rates.push(rate);
    }
    let m = median(rates);
    println!("pipeline: {hours} h moving run at 200 Hz, median of {repeat}: {:.3} M IMU samples/s per core", m / 1e6);
    println!(
        "  → the 133-h run at 200 Hz (95.76 M ticks) takes {:.1} s of simulator time at this rate",
        133.0 * HOUR_S * 200.0 / m
    );
}

fn monte_carlo() {
    let hours = arg("--hours", 0.25);
    let seeds_n = arg("--seeds", 8.0) as u64;
    let repeat = arg("--repeat", 3.0) as usize;
    let source = TruthSource::new(&route()).expect("route");
    let seeds: Vec<u64> = (1..=seeds_n).collect();
    let mut walls = [Vec::new(), Vec::new()];
    for r in 0..repeat {
        for (slot, threads) in [1usize, 2].into_iter().enumerate() {
            let t0 = Instant::now();
            let out = drins::montecarlo::run_seeds(&seeds, threads, |seed| {
                let cfg = SimConfig {
                    seed,
                    ..SimConfig::default()
                };
                run(&source, &cfg, hours).2
            });
            let w = t0.elapsed().as_secs_f64();
            eprintln!("run {r}: {threads} thread(s): {seeds_n} seeds × {hours} h in {w:.3} s (median radial {:.1} m)", median(out));
            walls[slot].push(w);
        }
    }
    let (w1, w2) = (median(walls[0].clone()), median(walls[1].clone()));
    let ticks = seeds_n as f64 * hours * HOUR_S * 200.0;
    println!(
        "monte carlo: {seeds_n} seeds × {hours} h (wall incl. truth sampling), median of {repeat}: 1 thread {w1:.3} s ({:.2} M samples/s), 2 threads {w2:.3} s ({:.2} M samples/s), speed-up {:.2}×",
        ticks / w1 / 1e6,
        ticks / w2 / 1e6,
        w1 / w2
    );
}

fn put(out: &mut Vec<u8>, v: &[f64]) {
    for x in v {
        out.extend_from_slice(&x.to_le_bytes());
    }
}
fn kin_row(k: &Kinematics) -> [f64; 10] {
    let q = k.q_s_n.quaternion();
    [
        k.lat_rad, k.lon_rad, k.h_m, k.v_eb_n.x, k.v_eb_n.y, k.v_eb_n.z, q.w, q.i, q.j, q.k,
    ]
}

/// Dump format (little-endian f64): header of 16 values [n_ticks, dt, lat, lon, h,
/// vE, vN, vU, qw, qx, qy, qz (C_s^n), 0, 0, 0, 0], then per tick 22 values:
/// ideal dθ(3), dv(3), noisy dθ(3), dv(3) (sensor frame), truth lat, lon, h,
/// vE, vN, vU, qw, qx, qy, qz after the tick.
fn dump() {
    let path = arg_str("--dump", 1).expect("--dump PATH");
    let minutes = arg("--minutes", 10.0);
    let source = TruthSource::new(&route()).expect("route");
    let cfg = SimConfig::default();
    let dt = 1.0 / cfg.imu_rate_hz;
    let s0 = source.sample(0.0);
    let si = cfg.si().expect("configuration");
    let tt = Turntable::new(&si.turntable, cfg.seed).unwrap();
    let mut imu = ImuErrors::new(&si.gyro, &si.accel, dt, cfg.seed);
    let mut att = TruthState::from_sample(&s0);
    let g0 = tt.angles(0.0);
    let mut truth = Kinematics {
        lat_rad: s0.lat_rad,
        lon_rad: s0.lon_rad,
        h_m: s0.h_m,
        v_eb_n: Vector3::from(s0.v_eb_n),
        q_s_n: att.q_b_n * q_s_b_from_gimbals(g0.inner_rad, g0.outer_rad),
    };
    let mut prev = Increments::new(dt);
    let mut memo = drins::earth::LatMemo::default();
    let per_step = (COMM_S / dt).round() as u64;
    let steps = (minutes * 60.0 / COMM_S).round() as u64;
    let mut out = Vec::with_capacity((16 + 22 * steps * per_step) as usize * 8);
    let mut hdr = vec![(steps * per_step) as f64, dt];
    hdr.extend(kin_row(&truth));
    hdr.extend([0.0; 4]);
    put(&mut out, &hdr);
    let mut tick = 0u64;
    for step in 1..=steps {
        let target = source.sample(step as f64 * COMM_S);
        let state = TruthState {
            lat_rad: truth.lat_rad,
            lon_rad: truth.lon_rad,
            h_m: truth.h_m,
            v_eb_n: truth.v_eb_n,
            ..att
        };
        let seg = Segment::new((step - 1) as f64 * COMM_S, &state, &target).unwrap();
        for _ in 0..per_step {
            tick += 1;
            let t = tick as f64 * dt;
            let (v, euler, rates) = seg.eval(t);
            let q_b_n = drins::attitude::q_b_n_from_euler(&euler);
            let g = tt.angles(t);
            let q_s_n = q_b_n * q_s_b_from_gimbals(g.inner_rad, g.outer_rad);
            let (dth, dv) = invert(&mut truth, &mut prev, &v, &q_s_n, dt, &mut memo);
            let (dth_m, dv_m) = imu.apply(&dth, &dv);
            put(&mut out, dth.as_slice());
            put(&mut out, dv.as_slice());
            put(&mut out, dth_m.as_slice());
            put(&mut out, dv_m.as_slice());
            put(&mut out, &kin_row(&truth));
            att.euler = euler;
            att.euler_rate_rad_s = rates;
            att.q_b_n = q_b_n;
        }
    }
    std::fs::File::create(&path)
        .and_then(|mut f| f.write_all(&out))
        .expect("write dump");
    println!(
        "dump: {tick} ticks ({minutes} min at {} Hz) → {path} ({:.1} MB)",
        cfg.imu_rate_hz,
        out.len() as f64 / 1e6
    );
}

fn replay() {
    let path = arg_str("--replay", 1).expect("--replay PATH OUT");
    let out_path = arg_str("--replay", 2).expect("--replay PATH OUT");
    let noisy = flag("--noisy");
    let mut bytes = Vec::new();
    std::fs::File::open(&path)
        .and_then(|mut f| f.read_to_end(&mut bytes))
        .expect("read dump");
    let v: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let (n, dt) = (v[0] as usize, v[1]);
    let h = &v[2..12];
    let k0 = Kinematics {
        lat_rad: h[0],
        lon_rad: h[1],
        h_m: h[2],
        v_eb_n: Vector3::new(h[3], h[4], h[5]),
        q_s_n: UnitQuaternion::new_unchecked(Quaternion::new(h[6], h[7], h[8], h[9])),
    };
    let off = if noisy { 6 } else { 0 };
    let inc: Vec<(Vector3<f64>, Vector3<f64>)> = (0..n)
        .map(|i| {
            let r = &v[16 + 22 * i + off..];
            (
                Vector3::new(r[0], r[1], r[2]),
                Vector3::new(r[3], r[4], r[5]),
            )
        })
        .collect();
    let per_s = (1.0 / dt).round() as usize;
    let mut rates = Vec::new();
    let mut rows = Vec::new();
    for rep in 0..5 {
        let mut k = k0;
        let mut prev = Increments::new(dt);
        let mut memo = drins::earth::LatMemo::default();
        rows.clear();
        let t0 = Instant::now();
        for (i, (dth, dv)) in inc.iter().enumerate() {
            update(
                &mut k,
                &mut prev,
                dth,
                dv,
                &Corrections::default(),
                dt,
                &mut memo,
            );
            if (i + 1) % per_s == 0 {
                rows.push(kin_row(&k));
            }
        }
        let w = t0.elapsed().as_secs_f64();
        if rep == 0 {
            continue; // warm-up
        }
        rates.push(n as f64 / w);
    }
    let mut out = Vec::new();
    for r in &rows {
        put(&mut out, r);
    }
    std::fs::File::create(&out_path)
        .and_then(|mut f| f.write_all(&out))
        .expect("write");
    println!(
        "replay: drins::mechanization::update on {n} {} ticks, median of 4: {:.3} M samples/s",
        if noisy { "noisy" } else { "ideal" },
        median(rates) / 1e6
    );
}

fn main() {
    if flag("--mc") {
        monte_carlo()
    } else if flag("--together") {
        together()
    } else if flag("--dump") {
        dump()
    } else if flag("--replay") {
        replay()
    } else {
        pipeline()
    }
}
