//! DualAxisINS fed in a local frame (`truth.frame`, `origin.*`,
//! `truth.derive_velocity`, `local.*`) and read back in it (`nav.*`): a
//! 3-DOF vessel connected with x, y and yaw only, the navigation solution
//! in the local frame, the warning for inputs of the other frame, bad
//! values, and FMU states replayed bit for bit.

use drins::units::DEG;
use drins::SimConfig;
use drins_fmi2_shell::LOG_WARNING;
use drins_fmu::vars;
use drins_fmu::Instance;
use std::f64::consts::{PI, TAU};

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

fn family(name: &str) -> &'static str {
    vars::by_name(name).unwrap().ty.family()
}

/// Every FMU parameter whose value differs between the default
/// configuration and the error-free one, at its error-free value: an ideal
/// IMU and encoders.
fn ideal_imu() -> Vec<(String, f64)> {
    let (d, e) = (SimConfig::default(), SimConfig::error_free());
    SimConfig::table()
        .iter()
        .filter_map(|row| {
            let f = row.fmu?;
            let drins::params::Access::Value { get, .. } = row.access else {
                return None;
            };
            (get(&d) != get(&e)).then(|| (f.name.to_string(), get(&e)))
        })
        .collect()
}

fn instance(params: &[(&str, f64)], extra: &[(String, f64)]) -> Instance {
    let mut i = Instance::new();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    for (n, v) in extra {
        i.set(vr(n), family(n), *v).unwrap();
    }
    for (n, v) in params {
        i.set(vr(n), family(n), *v).unwrap();
    }
    i
}

/// A DP vessel's low-frequency manoeuvres with first-order wave motion on
/// top: north, east (m) and yaw (rad, clockwise from north), and their
/// time derivatives. It starts at rest (every term's rate is 0 at t = 0):
/// with derive_velocity the first velocity the INS sees is 0.
struct Vessel;

impl Vessel {
    /// (value, derivative, second derivative) of a · (1 − cos(2πt/T)) · s,
    /// s = ±1 from the sign of `phase` (the terms start at rest).
    fn sine(t: f64, a: f64, period: f64, phase: f64) -> [f64; 3] {
        let w = TAU / period;
        let a = if phase < 0.0 { -a } else { a };
        let x = w * t;
        [a * (1.0 - x.cos()), a * w * x.sin(), a * w * w * x.cos()]
    }
    fn sum(parts: &[[f64; 3]]) -> [f64; 3] {
        [0, 1, 2].map(|k| parts.iter().map(|p| p[k]).sum())
    }
    /// North: two slow excursions of 250 m and 120 m, a 1.6-km transit, 0.4 m waves at 8 s.
    fn north(t: f64) -> [f64; 3] {
        Self::sum(&[
            Self::sine(t, 250.0, 1200.0, 0.0),
            Self::sine(t, 120.0, 500.0, 1.0),
            Self::sine(t, 800.0, 7200.0, 0.0),
            Self::sine(t, 0.4, 8.0, 0.3),
        ])
    }
    fn east(t: f64) -> [f64; 3] {
        Self::sum(&[
            Self::sine(t, 300.0, 900.0, -1.0),
            Self::sine(t, 0.3, 7.0, 2.0),
        ])
    }
    /// Yaw: turning through south and back (to 340° slowly), 0.5° waves at 10 s.
    fn yaw(t: f64) -> [f64; 3] {
        Self::sum(&[
            Self::sine(t, 170.0 * DEG, 1800.0, 0.0),
            Self::sine(t, 40.0 * DEG, 300.0, -1.0),
            Self::sine(t, 0.5 * DEG, 10.0, 1.0),
        ])
    }
}

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(TAU) - PI
}

const FRAME_LOCAL_NED: f64 = 1.0;

#[test]
fn a_3dof_vessel_with_x_y_yaw_only_is_tracked_within_half_a_metre() {
    // One hour of manoeuvres at 25-Hz communication steps, only local.x,
    // local.y and local.yaw connected (z, roll, pitch and the velocities
    // stay at their start value 0), truth.derive_velocity on, an ideal IMU.
    let h = 0.04;
    let steps = 90_000;
    let mut i = instance(
        &[
            ("truth.frame", FRAME_LOCAL_NED),
            ("origin.latitude", 63.43),
            ("origin.longitude", 10.39),
            ("origin.height", 0.0),
            ("truth.derive_velocity", 1.0),
            ("local.x", Vessel::north(0.0)[0]),
            ("local.y", Vessel::east(0.0)[0]),
            ("local.yaw", Vessel::yaw(0.0)[0]),
        ],
        &ideal_imu(),
    );
    i.exit_initialization_mode().unwrap();
    let nav = ["nav.x", "nav.y", "nav.yaw", "nav.vx", "nav.vy"].map(vr);
    let (mut worst_pos, mut worst_yaw, mut worst_v, mut worst_track) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut a_max = 0.0f64;
    const LAGS: [f64; 7] = [0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0];
    let mut probe = [0.0f64; LAGS.len()];
    for k in 0..steps {
        let t = k as f64 * h;
        i.set_many(
            "Real",
            &[
                (vr("local.x"), Vessel::north(t)[0]),
                (vr("local.y"), Vessel::east(t)[0]),
                (vr("local.yaw"), Vessel::yaw(t)[0]),
            ],
        )
        .unwrap();
        i.do_step(t, h).unwrap();
        let w: Vec<_> = i
            .take_events()
            .into_iter()
            .filter(|e| e.0 == LOG_WARNING)
            .collect();
        assert!(w.is_empty(), "t = {t}: {w:?}");
        let t1 = t + h;
        let got = i.get_many(&nav, "Real").unwrap();
        let (n, e, y) = (Vessel::north(t1), Vessel::east(t1), Vessel::yaw(t1));
        worst_pos = worst_pos.max((got[0] - n[0]).hypot(got[1] - e[0]));
        worst_yaw = worst_yaw.max(wrap(got[2] - y[0]).abs());
        worst_v = worst_v.max((got[3] - n[1]).hypot(got[4] - e[1]));
        // The model's velocity some quarter steps earlier: the lag of the derived velocity.
        for (j, f) in LAGS.iter().enumerate() {
            let (nl, el) = (Vessel::north(t1 - f * h), Vessel::east(t1 - f * h));
            probe[j] = probe[j].max((got[3] - nl[1]).hypot(got[4] - el[1]));
        }
        a_max = a_max.max(n[2].hypot(e[2]));
        if k > 0 {
            worst_track = worst_track.max(i.get(vr("truth.tracking_error"), "Real").unwrap());
        }
    }
    eprintln!(
        "3-DOF, 1 h at 25 Hz: INS - model position max {worst_pos:.3e} m, heading max {:.3e} deg, \
         velocity max {worst_v:.3e} m/s (max |a| {a_max:.3} m/s2), against the model's delayed \
         by {LAGS:?} steps {probe:?} m/s, tracking error max {worst_track:.3e} m",
        worst_yaw / DEG
    );
    assert!(worst_pos < 0.5, "position {worst_pos} m");
    assert!(worst_yaw / DEG < 0.01, "heading {} deg", worst_yaw / DEG);
    // The derived velocity lags by half a step, and is held over the next:
    // 1.5 h·max|a| bounds the velocity the INS reports at a communication point.
    assert!(
        worst_v <= 1.5 * h * a_max * 1.05 + 1e-4,
        "velocity {worst_v} m/s"
    );
    // And that is a lag of between one and one and a half steps: delayed
    // by it, the velocities agree several times better.
    let best = (0..LAGS.len())
        .min_by(|&a, &b| probe[a].total_cmp(&probe[b]))
        .unwrap();
    assert!(
        (1.0..=1.5).contains(&LAGS[best]),
        "lag {} steps",
        LAGS[best]
    );
    assert!(
        probe[best] < 0.25 * worst_v,
        "delayed {probe:?} vs {worst_v} m/s"
    );
    assert!(worst_track < 0.01, "tracking error {worst_track} m");
}

#[test]
fn nav_outputs_are_in_the_frame_truth_frame_names() {
    // Geodetic inputs: nav.* is ENU at the start point. 100 m north of it
    // (at rest, a displaced start) nav.y is 100 m and nav.yaw the ENU yaw.
    let lat0 = 30.0;
    let dlat = 100.0 / (drins::earth::radii(lat0 * DEG).r_m + 20.0) / DEG;
    for (frame, lat_start, want) in [
        (0.0, lat0 + dlat, [0.0, 0.0]),
        (1.0, lat0 + dlat, [100.0, 0.0]),
        (2.0, lat0 + dlat, [0.0, 100.0]),
    ] {
        let mut params = vec![
            ("truth.frame", frame),
            ("origin.latitude", lat0),
            ("origin.longitude", 114.0),
            ("origin.height", 20.0),
            ("truth.latitude", lat_start),
            ("truth.longitude", 114.0),
            ("truth.height", 20.0),
            ("truth.heading", 30.0),
        ];
        if frame != 0.0 {
            params = vec![
                ("truth.frame", frame),
                ("origin.latitude", lat0),
                ("origin.longitude", 114.0),
                ("origin.height", 20.0),
            ];
            let (x, y, yaw) = if frame == 1.0 {
                (100.0, 0.0, 30.0 * DEG)
            } else {
                (0.0, 100.0, 60.0 * DEG)
            };
            params.extend([("local.x", x), ("local.y", y), ("local.yaw", yaw)]);
        }
        let mut i = instance(&params, &ideal_imu());
        i.exit_initialization_mode().unwrap();
        for k in 0..10 {
            i.do_step(k as f64, 1.0).unwrap();
        }
        let g = |n: &str| i.get(vr(n), "Real").unwrap();
        assert!(
            (g("nav.x") - want[0]).abs() < 1e-3,
            "frame {frame}: nav.x {}",
            g("nav.x")
        );
        assert!(
            (g("nav.y") - want[1]).abs() < 1e-3,
            "frame {frame}: nav.y {}",
            g("nav.y")
        );
        assert!(
            g("nav.z").abs() < 1e-3,
            "frame {frame}: nav.z {}",
            g("nav.z")
        );
        // Heading 30 deg clockwise from north: NED yaw 30 deg, ENU yaw 60 deg.
        let yaw = if frame == 1.0 { 30.0 } else { 60.0 };
        assert!(
            (g("nav.yaw") / DEG - yaw).abs() < 1e-6,
            "frame {frame}: {}",
            g("nav.yaw") / DEG
        );
        assert!(g("nav.vx").abs() < 1e-6 && g("nav.roll").abs() < 1e-6);
    }
}

#[test]
fn inputs_of_the_other_frame_warn_once_naming_the_frame() {
    let mut i = instance(
        &[
            ("truth.frame", FRAME_LOCAL_NED),
            ("origin.latitude", 59.9),
            ("origin.longitude", 10.7),
        ],
        &[],
    );
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 0.1).unwrap();
    assert!(i.take_events().iter().all(|e| e.0 != LOG_WARNING));
    i.set(vr("truth.latitude"), "Real", 59.9).unwrap();
    let mut warned = Vec::new();
    for k in 1..4 {
        i.do_step(k as f64 * 0.1, 0.1).unwrap();
        warned.extend(i.take_events().into_iter().filter(|e| e.0 == LOG_WARNING));
    }
    assert_eq!(warned.len(), 1, "{warned:?}");
    let m = &warned[0].1;
    assert!(
        m.contains("truth.latitude = 59.9") && m.contains("local_ned (1)") && m.contains("local.*"),
        "{m}"
    );
    // And local.* set while truth.frame is geodetic.
    let mut i = instance(&[("local.yaw", 1.0)], &[]);
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 0.1).unwrap();
    let w: Vec<_> = i
        .take_events()
        .into_iter()
        .filter(|e| e.0 == LOG_WARNING)
        .collect();
    assert!(
        w.len() == 1 && w[0].1.contains("local.yaw = 1") && w[0].1.contains("geodetic (0)"),
        "{w:?}"
    );
}

#[test]
fn bad_frames_origins_and_local_inputs_are_errors_naming_the_variable() {
    let mut i = Instance::new();
    i.setup_experiment(0.0, None).unwrap();
    for (name, value, what) in [
        (
            "truth.frame",
            3.0,
            "expected one of geodetic = 0, local_ned = 1, local_enu = 2",
        ),
        ("truth.frame", -1.0, "but was -1"),
        ("origin.latitude", 91.0, "<= 89.5"),
        ("origin.latitude", -90.5, ">= -89.5"),
        ("origin.longitude", 181.0, "<= 180"),
        ("origin.height", f64::NAN, "finite"),
        ("local.x", 2.0e6, "<= 1000000"),
        ("local.y", -2.0e6, ">= -1000000"),
        ("local.yaw", f64::INFINITY, "finite"),
        ("local.vx", f64::NAN, "finite"),
    ] {
        let e = i.set(vr(name), family(name), value).unwrap_err();
        assert!(
            e.contains(name) && e.contains(what),
            "{name} = {value}: {e}"
        );
    }
    // A local position that maps beyond the latitude band, at initialization.
    let mut i = instance(
        &[
            ("truth.frame", 2.0),
            ("origin.latitude", 89.4),
            ("local.y", 50_000.0),
        ],
        &[],
    );
    let e = i.exit_initialization_mode().unwrap_err();
    assert!(e.contains("local.y") && e.contains("latitude"), "{e}");
}

#[test]
fn local_frame_states_replay_bit_for_bit() {
    let mut i = instance(
        &[
            ("truth.frame", 2.0),
            ("origin.latitude", 48.0),
            ("origin.longitude", -4.5),
            ("truth.derive_velocity", 1.0),
        ],
        &[],
    );
    i.exit_initialization_mode().unwrap();
    let feed = |i: &mut Instance, k: usize| {
        let t = k as f64 * 0.04;
        let (n, e, y) = (Vessel::north(t), Vessel::east(t), Vessel::yaw(t));
        // ENU: x east, y north, yaw counter-clockwise from east.
        i.set_many(
            "Real",
            &[
                (vr("local.x"), e[0]),
                (vr("local.y"), n[0]),
                (vr("local.yaw"), PI / 2.0 - y[0]),
            ],
        )
        .unwrap();
        i.do_step(t, 0.04).unwrap();
    };
    for k in 0..500 {
        feed(&mut i, k);
    }
    let bytes = i.state_bytes().unwrap();
    let outs: Vec<u32> = vars::VARS
        .iter()
        .filter(|v| v.name.starts_with("nav.") || v.name.starts_with("error."))
        .map(|v| v.vr)
        .collect();
    let run = |i: &mut Instance| {
        let mut bits = Vec::new();
        for k in 500..800 {
            feed(i, k);
            bits.extend(
                i.get_many(&outs, "Real")
                    .unwrap()
                    .iter()
                    .map(|x| x.to_bits()),
            );
        }
        bits
    };
    let first = run(&mut i);
    i.restore_bytes(&bytes).unwrap();
    let again = run(&mut i);
    assert_eq!(first, again);
}

#[test]
fn trajectory_local_outputs_drive_the_ins_as_its_truth_outputs_do() {
    // The ship route for 30 min at 1-s steps, Trajectory -> DualAxisINS
    // twice: truth.* in the geodetic frame, and local.* in local_ned from an
    // origin 2 km off the start. The two INS see the same path (the local
    // map there and back) and so make the same errors.
    use drins_trajectory_fmu::{vars as tv, Trajectory};
    let run = |frame: f64| {
        let mut traj = Trajectory::default();
        traj.setup_experiment(0.0, None).unwrap();
        traj.enter_initialization_mode().unwrap();
        let tvr = |n: &str| tv::by_name(n).unwrap().vr;
        traj.set(tvr("trajectory.kind"), "Integer", 2.0).unwrap();
        traj.set(tvr("trajectory.duration"), "Real", 1.0).unwrap();
        let origin = [
            ("origin.latitude", 30.41),
            ("origin.longitude", 122.3),
            ("origin.height", 0.0),
        ];
        traj.set(tvr("truth.frame"), "Integer", frame).unwrap();
        for (n, v) in origin {
            traj.set(tvr(n), "Real", v).unwrap();
        }
        traj.exit_initialization_mode().unwrap();
        let names: Vec<&str> = if frame == 0.0 {
            vars::TRUTH_NAMES.to_vec()
        } else {
            drins::truth::frames::LOCAL_NAMES.to_vec()
        };
        let read = |traj: &Trajectory| -> Vec<(u32, f64)> {
            names
                .iter()
                .map(|n| (vr(n), traj.get(tvr(n), "Real").unwrap()))
                .collect()
        };
        let mut params = vec![("truth.frame", frame), ("imu.rate", 50.0)];
        params.extend(origin);
        let mut ins = instance(&params, &[]);
        ins.set_many("Real", &read(&traj)).unwrap();
        ins.exit_initialization_mode().unwrap();
        let mut track = 0.0f64;
        for k in 0..1800 {
            let t = k as f64;
            traj.do_step(t, 1.0).unwrap();
            ins.do_step(t, 1.0).unwrap();
            ins.set_many("Real", &read(&traj)).unwrap();
            track = track.max(ins.get(vr("truth.tracking_error"), "Real").unwrap());
        }
        let g = |n: &str| ins.get(vr(n), "Real").unwrap();
        let local: Vec<f64> = ["local.x", "local.y"]
            .iter()
            .map(|n| traj.get(tvr(n), "Real").unwrap())
            .collect();
        (
            g("error.north"),
            g("error.east"),
            g("error.radial"),
            track,
            [g("nav.x"), g("nav.y")],
            local,
        )
    };
    let (n0, e0, r0, track0, ..) = run(0.0);
    let (n1, e1, r1, track1, nav, local) = run(1.0);
    eprintln!("geodetic: error {r0:.6} m, tracking max {track0:.4} m; local_ned: error {r1:.6} m, tracking max {track1:.4} m");
    assert!(r0 > 0.1, "the INS makes errors: {r0}");
    assert!(
        (n0 - n1).abs() < 1e-3 && (e0 - e1).abs() < 1e-3,
        "{n0} {e0} vs {n1} {e1}"
    );
    assert!((track0 - track1).abs() < 1e-3, "{track0} vs {track1}");
    // nav.* - the model's local position (at t, the INS one step on from its inputs at t - 1 s:
    // compare the errors, not the lag): within the error plus the tracking error.
    let d = (nav[0] - local[0]).hypot(nav[1] - local[1]);
    assert!(
        (d - r1).abs() < track1 + 1e-3,
        "nav - local {d} vs error {r1}"
    );
}

#[test]
fn trajectory_local_outputs_replay_bit_for_bit_after_restore() {
    use drins_trajectory_fmu::{vars as tv, Trajectory};
    let tvr = |n: &str| tv::by_name(n).unwrap().vr;
    let mut traj = Trajectory::default();
    traj.setup_experiment(0.0, None).unwrap();
    traj.enter_initialization_mode().unwrap();
    traj.set(tvr("trajectory.kind"), "Integer", 1.0).unwrap();
    traj.set(tvr("trajectory.duration"), "Real", 1.0).unwrap();
    traj.set(tvr("truth.frame"), "Integer", 2.0).unwrap();
    traj.set(tvr("origin.latitude"), "Real", 30.0).unwrap();
    traj.set(tvr("origin.longitude"), "Real", 114.0).unwrap();
    traj.exit_initialization_mode().unwrap();
    let local: Vec<u32> = drins::truth::frames::LOCAL_NAMES
        .iter()
        .map(|n| tvr(n))
        .collect();
    for k in 0..600 {
        traj.do_step(k as f64, 1.0).unwrap();
    }
    let bytes = traj.state_bytes().unwrap();
    let run = |traj: &mut Trajectory| {
        let mut bits = Vec::new();
        for k in 600..900 {
            traj.do_step(k as f64, 1.0).unwrap();
            bits.extend(
                traj.get_many(&local, "Real")
                    .unwrap()
                    .iter()
                    .map(|x| x.to_bits()),
            );
        }
        bits
    };
    let first = run(&mut traj);
    assert!(
        first.iter().any(|&b| f64::from_bits(b).abs() > 1.0),
        "the land route moves"
    );
    traj.restore_bytes(&bytes).unwrap();
    assert_eq!(first, run(&mut traj));
}
