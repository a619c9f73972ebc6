//! Bad use of the C API, called from Rust exactly as C would: each wrong call
//! gets its documented status and a message naming the problem, never a
//! crash; outputs are untouched on failure.

use super::*;
use drins_core::units::ARCMIN;
use drins_status::*;
use std::ptr::{null, null_mut};

fn msg(sim: *const drins_sim) -> String {
    // SAFETY: NULL or a live handle; the string is copied at once.
    unsafe { CStr::from_ptr(drins_sim_last_error(sim)) }
        .to_string_lossy()
        .into_owned()
}

fn new(json: Option<&str>) -> (drins_status, *mut drins_sim) {
    let c = json.map(|j| CString::new(j).unwrap());
    let mut h = null_mut();
    // SAFETY: valid C string or NULL, valid out pointer.
    let st = unsafe { drins_sim_new(c.as_ref().map_or(null(), |c| c.as_ptr()), &mut h) };
    (st, h)
}

fn wuhan(t_s: f64) -> drins_truth_sample {
    drins_truth_sample {
        time_s: t_s,
        latitude_deg: 30.3947,
        longitude_deg: 114.3494,
        height_m: 0.0,
        v_east_mps: 0.0,
        v_north_mps: 0.0,
        v_up_mps: 0.0,
        roll_deg: 0.0,
        pitch_deg: 0.0,
        heading_deg: 0.0,
        has_rates: 1,
        roll_rate_deg_s: 0.0,
        pitch_rate_deg_s: 0.0,
        heading_rate_deg_s: 0.0,
    }
}

#[test]
fn null_handle_and_null_outputs() {
    unsafe {
        assert_eq!(drins_sim_step(null_mut(), 1.0), DRINS_NULL_POINTER);
        assert!(msg(null()).contains("`sim` is NULL"), "{}", msg(null()));
        let mut nav = drins_nav::default();
        assert_eq!(drins_sim_get_nav(null_mut(), &mut nav), DRINS_NULL_POINTER);
        assert_eq!(drins_sim_new(null(), null_mut()), DRINS_NULL_POINTER);
        assert!(msg(null()).contains("`out`"), "{}", msg(null()));
        assert_eq!(drins_sim_free(null_mut()), DRINS_OK);
        assert_eq!(
            drins_version(null_mut(), null_mut(), null_mut()),
            DRINS_NULL_POINTER
        );

        let (st, h) = new(None);
        assert_eq!(st, DRINS_OK);
        assert_eq!(drins_sim_get_nav(h, null_mut()), DRINS_NULL_POINTER);
        assert!(msg(h).contains("`out` is NULL"), "{}", msg(h));
        assert_eq!(drins_sim_get_errors(h, null_mut()), DRINS_NULL_POINTER);
        assert_eq!(drins_sim_set_truth(h, null()), DRINS_NULL_POINTER);
        assert!(msg(h).contains("`sample`"), "{}", msg(h));
        assert_eq!(
            drins_sim_save_state(h, null_mut(), 0, null_mut()),
            DRINS_NULL_POINTER
        );
        assert_eq!(drins_sim_restore_state(h, null(), 10), DRINS_NULL_POINTER);
        drins_sim_free(h);
    }
}

#[test]
fn malformed_json_and_unknown_field_are_named() {
    let (st, h) = new(Some("{\"sim\": {\"seed\": 1,"));
    assert_eq!((st, h), (DRINS_INVALID_CONFIG, null_mut()));
    assert!(
        msg(null()).contains("scenario JSON") && msg(null()).contains("EOF"),
        "{}",
        msg(null())
    );
    let (st, h) = new(Some("{\"sim\": {\"gyro\": {\"bias_sigma\": 1.0}}}"));
    assert_eq!((st, h), (DRINS_INVALID_CONFIG, null_mut()));
    assert!(msg(null()).contains("bias_sigma"), "{}", msg(null()));
    let (st, _) = new(Some("{\"sim\": {\"imu_rate_hz\": -5}}"));
    assert_eq!(st, DRINS_INVALID_CONFIG);
    assert!(
        msg(null()).contains("imu_rate_hz") && msg(null()).contains("-5"),
        "{}",
        msg(null())
    );
    // Not UTF-8.
    let bad = [0xffu8, 0xfe, 0];
    let mut h = null_mut();
    // SAFETY: NUL-terminated buffer.
    assert_eq!(
        unsafe { drins_sim_new(bad.as_ptr().cast(), &mut h) },
        DRINS_INVALID_CONFIG
    );
    assert!(msg(null()).contains("UTF-8"));
}

#[test]
fn non_finite_truth_is_rejected_and_named() {
    let (_, h) = new(None);
    unsafe {
        let mut s = wuhan(1.0);
        s.latitude_deg = f64::NAN;
        assert_eq!(drins_sim_advance(h, &s), DRINS_INVALID_ARGUMENT);
        assert!(
            msg(h).contains("truth.latitude") && msg(h).contains("NaN"),
            "{}",
            msg(h)
        );
        s = wuhan(1.0);
        s.heading_rate_deg_s = f64::INFINITY;
        assert_eq!(drins_sim_set_truth(h, &s), DRINS_INVALID_ARGUMENT);
        assert!(
            msg(h).contains("der(truth.heading)") && msg(h).contains("inf"),
            "{}",
            msg(h)
        );
        s = wuhan(1.0);
        s.latitude_deg = 95.0;
        assert_eq!(drins_sim_advance(h, &s), DRINS_INVALID_ARGUMENT);
        assert!(msg(h).contains("95"), "{}", msg(h));
        assert_eq!(drins_sim_step(h, f64::NAN), DRINS_INVALID_ARGUMENT);
        assert!(msg(h).contains("seconds"), "{}", msg(h));
        assert_eq!(drins_sim_step(h, -1.0), DRINS_INVALID_ARGUMENT);
        assert_eq!(
            drins_sim_apply_fix(h, f64::NAN, 0.0),
            DRINS_INVALID_ARGUMENT
        );
        assert!(msg(h).contains("fix.latitude"), "{}", msg(h));
        assert_eq!(
            drins_sim_set_reference_velocity(h, 1, f64::NAN, 0.0),
            DRINS_INVALID_ARGUMENT
        );
        assert!(msg(h).contains("ref.v_east"), "{}", msg(h));
        // Nothing ran.
        let mut nav = drins_nav::default();
        assert_eq!(drins_sim_get_nav(h, &mut nav), DRINS_OK);
        assert_eq!(nav.tick, 0);
        drins_sim_free(h);
    }
}

#[test]
fn sequence_errors() {
    let (_, h) = new(None);
    unsafe {
        assert_eq!(drins_sim_step(h, 1.0), DRINS_SEQUENCE);
        assert!(msg(h).contains("no truth sample"), "{}", msg(h));
        assert_eq!(drins_sim_advance(h, &wuhan(2.0)), DRINS_OK);
        assert_eq!(drins_sim_advance(h, &wuhan(1.0)), DRINS_SEQUENCE);
        assert!(msg(h).contains("before the internal time"), "{}", msg(h));
        assert_eq!(drins_sim_set_truth(h, &wuhan(3.0)), DRINS_OK);
        assert_eq!(drins_sim_step_ticks(h, 400), DRINS_SEQUENCE);
        assert_eq!(drins_sim_step_ticks(h, 200), DRINS_OK);
        let mut nav = drins_nav::default();
        drins_sim_get_nav(h, &mut nav);
        assert_eq!(nav.tick, 600);
        drins_sim_free(h);
    }
}

#[test]
fn state_buffer_too_small_reports_size_and_round_trips() {
    let (_, h) = new(None);
    unsafe {
        assert_eq!(drins_sim_step_source(h, 10.0), DRINS_OK);
        let mut need = 0usize;
        assert_eq!(
            drins_sim_save_state(h, null_mut(), 0, &mut need),
            DRINS_BUFFER_TOO_SMALL
        );
        assert!(need > 100);
        let mut small = vec![0xAAu8; need - 1];
        let mut got = 0usize;
        assert_eq!(
            drins_sim_save_state(h, small.as_mut_ptr(), small.len(), &mut got),
            DRINS_BUFFER_TOO_SMALL
        );
        assert_eq!(got, need);
        assert!(
            small.iter().all(|&b| b == 0xAA),
            "buffer untouched on failure"
        );
        assert!(
            msg(h).contains(&format!("{need} bytes needed"))
                && msg(h).contains(&format!("{} given", need - 1)),
            "{}",
            msg(h)
        );
        let mut buf = vec![0u8; need + 16];
        assert_eq!(
            drins_sim_save_state(h, buf.as_mut_ptr(), buf.len(), &mut got),
            DRINS_OK
        );
        assert_eq!(got, need);
        // Run on, restore, run again: bit-identical.
        let mut a = drins_errors::default();
        let mut b = drins_errors::default();
        assert_eq!(drins_sim_step_source(h, 20.0), DRINS_OK);
        drins_sim_get_errors(h, &mut a);
        assert_eq!(drins_sim_restore_state(h, buf.as_ptr(), got), DRINS_OK);
        assert_eq!(drins_sim_step_source(h, 20.0), DRINS_OK);
        drins_sim_get_errors(h, &mut b);
        assert_eq!(a, b);
        // Corrupt and truncated bytes: DRINS_STATE, handle unchanged.
        assert_eq!(drins_sim_restore_state(h, buf.as_ptr(), 5), DRINS_STATE);
        assert!(msg(h).contains("magic"), "{}", msg(h));
        assert_eq!(
            drins_sim_restore_state(h, buf.as_ptr(), got / 2),
            DRINS_STATE
        );
        let mut c = drins_errors::default();
        drins_sim_get_errors(h, &mut c);
        assert_eq!(b, c);
        drins_sim_free(h);
    }
}

/// step_source in pieces that end between comm points equals the native runner.
#[test]
fn step_source_in_odd_pieces_matches_runner() {
    // A moving vehicle, so that restarting a segment mid-way would show.
    let json = r#"{"run": {"duration_h": 0.01, "comm_step_s": 1.0, "output_interval_s": 36.0},
                   "truth": {"kind": "route", "start_deg": [30.0, 114.0], "waypoints_deg": [[30.01, 114.0]]}}"#;
    let sc = Scenario::from_json(json, "t").unwrap();
    let (sim_ref, _) = drins_core::runner::run(&sc, |_| {}, |_| {}).unwrap();
    let (_, h) = new(Some(json));
    unsafe {
        let mut done = 0.0;
        for piece in [0.3, 0.7, 2.25, 0.0, 10.0, 3.005, 19.745] {
            assert_eq!(drins_sim_step_source(h, piece), DRINS_OK, "{}", msg(h));
            done += piece;
        }
        assert!((done - 36.0f64).abs() < 1e-9);
        let mut e = drins_errors::default();
        let mut n = drins_nav::default();
        drins_sim_get_errors(h, &mut e);
        drins_sim_get_nav(h, &mut n);
        assert_eq!(n.tick, sim_ref.tick());
        assert_eq!(e.radial_m.to_bits(), sim_ref.errors().radial_m.to_bits());
        assert_eq!(
            e.phi_up_arcmin.to_bits(),
            (sim_ref.errors().phi_n.z / ARCMIN).to_bits()
        );
        drins_sim_free(h);
    }
}

#[test]
fn panic_is_caught_and_poisons_the_handle() {
    let (_, h) = new(None);
    unsafe {
        let st = with_sim(h, |_| panic!("boom"));
        assert_eq!(st, DRINS_PANIC);
        assert!(msg(h).contains("boom"), "{}", msg(h));
        assert_eq!(drins_sim_step_source(h, 1.0), DRINS_PANIC);
        assert!(msg(h).contains("poisoned"), "{}", msg(h));
        drins_sim_free(h);
    }
    assert_eq!(guard(|| panic!("bang")), DRINS_PANIC);
    assert!(msg(null()).contains("bang"));
}

#[test]
fn version_is_the_crate_version() {
    let (mut a, mut b, mut c) = (9, 9, 9);
    // SAFETY: valid out pointers.
    assert_eq!(unsafe { drins_version(&mut a, &mut b, &mut c) }, DRINS_OK);
    // SAFETY: static string.
    let s = unsafe { CStr::from_ptr(drins_version_string()) }
        .to_str()
        .unwrap();
    assert_eq!(format!("{a}.{b}.{c}"), s);
    assert_eq!(s, env!("CARGO_PKG_VERSION"));
}

#[test]
fn fixed_calibration_residuals_are_part_of_the_json_config() {
    let ok = r#"{"sim": {"gyro": {"scale_factor_ppm": [1, 2, 3], "misalignment_arcsec": {"zx": 5},
                 "g_sensitivity_deg_per_h_per_g": [[0, 0, 0.001], [0, 0, 0], [0, 0, 0]]},
                 "accel": {"scale_factor_ppm": [4, 5, 6], "misalignment_arcsec": {"xy": 7, "yx": -7}}}}"#;
    let (st, h) = new(Some(ok));
    assert_eq!(st, DRINS_OK, "{}", msg(null()));
    // SAFETY: a live handle from drins_sim_new.
    assert_eq!(unsafe { drins_sim_free(h) }, DRINS_OK);
    let (st, h) = new(Some(
        r#"{"sim": {"gyro": {"scale_factor_ppm": [0, 0, 1e9]}}}"#,
    ));
    assert_eq!((st, h), (DRINS_INVALID_CONFIG, null_mut()));
    let m = msg(null());
    assert!(
        m.contains("gyro.scale_factor_ppm[2]") && m.contains("1000000000"),
        "{m}"
    );
    let (st, _) = new(Some(
        r#"{"sim": {"accel": {"misalignment_arcsec": {"zz": 1}}}}"#,
    ));
    assert_eq!(st, DRINS_INVALID_CONFIG);
    assert!(msg(null()).contains("zz"), "{}", msg(null()));
}

// ---- issue 12 (boundary hardening) ----

fn errors_bits(h: *mut drins_sim) -> (u64, Vec<u64>) {
    let mut e = drins_errors::default();
    let mut n = drins_nav::default();
    // SAFETY: live handle, valid out pointers.
    unsafe {
        assert_eq!(drins_sim_get_errors(h, &mut e), DRINS_OK);
        assert_eq!(drins_sim_get_nav(h, &mut n), DRINS_OK);
    }
    let v = [
        e.radial_m,
        e.phi_east_arcmin,
        e.phi_up_arcmin,
        e.v_north_mps,
        n.latitude_deg,
        n.longitude_deg,
        n.heading_deg,
        n.truth_tracking_error_m,
    ];
    (n.tick, v.iter().map(|x| x.to_bits()).collect())
}

fn save(h: *mut drins_sim) -> Vec<u8> {
    let mut need = 0usize;
    // SAFETY: live handle, valid pointers.
    unsafe {
        drins_sim_save_state(h, null_mut(), 0, &mut need);
        let mut buf = vec![0u8; need];
        assert_eq!(
            drins_sim_save_state(h, buf.as_mut_ptr(), need, &mut need),
            DRINS_OK
        );
        buf
    }
}

/// Finding 1: a comm step that is not a whole number of IMU ticks used to
/// spin forever in drins_sim_step_source.
#[test]
fn finding1_step_source_with_odd_comm_steps_returns() {
    for comm in [0.0333, 0.0071, 0.001, 0.0049, 7.3] {
        let (st, h) = new(Some(&format!(r#"{{"run": {{"comm_step_s": {comm}}}}}"#)));
        assert_eq!(st, DRINS_OK);
        unsafe {
            assert_eq!(
                drins_sim_step_source(h, 1.0),
                DRINS_OK,
                "{comm}: {}",
                msg(h)
            );
            assert_eq!(
                drins_sim_step_source(h, 0.5),
                DRINS_OK,
                "{comm}: {}",
                msg(h)
            );
        }
        assert_eq!(errors_bits(h).0, 300, "comm {comm}");
        unsafe { drins_sim_free(h) };
    }
}

/// Save/restore at and between communication points continues bit-identically
/// to the uninterrupted run, on a moving vehicle with sensor noise and a comm
/// step that is not a whole number of ticks.
#[test]
fn save_restore_between_comm_points_is_bit_identical() {
    let json = r#"{"run": {"comm_step_s": 0.0333},
                   "truth": {"kind": "route", "start_deg": [30.0, 114.0], "waypoints_deg": [[30.01, 114.0]]}}"#;
    let (_, a) = new(Some(json));
    unsafe { assert_eq!(drins_sim_step_source(a, 60.0), DRINS_OK) };
    let reference = errors_bits(a);
    for split in [37.01, 0.0333 * 300.0, 0.002, 59.999] {
        let (_, b) = new(Some(json));
        let (_, c) = new(Some(json));
        unsafe {
            assert_eq!(drins_sim_step_source(b, split), DRINS_OK);
            let bytes = save(b);
            assert_eq!(
                drins_sim_restore_state(c, bytes.as_ptr(), bytes.len()),
                DRINS_OK,
                "{}",
                msg(c)
            );
            let mut n = drins_nav::default();
            drins_sim_get_nav(c, &mut n);
            // Continue to the same end time as the reference (steps count
            // from the simulator time, the last tick).
            assert_eq!(
                drins_sim_step_source(c, 60.0 - n.time_s),
                DRINS_OK,
                "{}",
                msg(c)
            );
        }
        assert_eq!(errors_bits(c), reference, "split at {split} s");
        unsafe {
            drins_sim_free(b);
            drins_sim_free(c);
        }
    }
    unsafe { drins_sim_free(a) };
}

/// Finding 9: UINT64_MAX-2 ticks used to wrap and return OK having done nothing.
#[test]
fn finding9_huge_tick_counts_are_rejected() {
    let (_, h) = new(None);
    unsafe {
        assert_eq!(drins_sim_set_truth(h, &wuhan(10.0)), DRINS_OK);
        assert_eq!(
            drins_sim_step_ticks(h, u64::MAX - 2),
            DRINS_INVALID_ARGUMENT
        );
        assert!(msg(h).contains("ticks"), "{}", msg(h));
        assert_eq!(drins_sim_step(h, 1e300), DRINS_INVALID_ARGUMENT);
        assert_eq!(drins_sim_step_source(h, 1e9), DRINS_INVALID_ARGUMENT);
        assert!(msg(h).contains("seconds"), "{}", msg(h));
        assert_eq!(errors_bits(h).0, 0);
        drins_sim_free(h);
    }
}

/// Finding 2: a decodable state with a zero IMU period used to hang the next
/// step (the period now comes from the saved IMU rate, checked like a new
/// configuration); trailing bytes were accepted.
#[test]
fn finding2_restored_state_is_validated() {
    let (_, h) = new(Some(r#"{"run": {"comm_step_s": 0.5}}"#));
    unsafe {
        assert_eq!(drins_sim_step_source(h, 2.0), DRINS_OK);
        let good = save(h);
        let mut long = good.clone();
        long.push(7);
        assert_eq!(
            drins_sim_restore_state(h, long.as_ptr(), long.len()),
            DRINS_STATE
        );
        assert!(msg(h).contains("trailing"), "{}", msg(h));
        // The IMU period is not saved but derived from imu_rate_hz = 200,
        // which follows the seed (1) at the head of the configuration.
        let mut pat = 1u64.to_le_bytes().to_vec();
        pat.extend_from_slice(&200.0f64.to_le_bytes());
        let at = 8 + good.windows(16).position(|w| w == pat.as_slice()).unwrap();
        for bad in [0.0, 1e-300] {
            let mut b = good.clone();
            b[at..at + 8].copy_from_slice(&f64::to_le_bytes(bad));
            assert_eq!(drins_sim_restore_state(h, b.as_ptr(), b.len()), DRINS_STATE);
            assert!(msg(h).contains("imu_rate_hz"), "{}", msg(h));
        }
        // A state saved with another comm step does not fit this handle.
        let (_, other) = new(Some(r#"{"run": {"comm_step_s": 0.25}}"#));
        assert_eq!(
            drins_sim_restore_state(other, good.as_ptr(), good.len()),
            DRINS_STATE
        );
        assert!(msg(other).contains("comm_step_s"), "{}", msg(other));
        assert_eq!(drins_sim_step_source(h, 1.0), DRINS_OK, "handle unchanged");
        drins_sim_free(other);
        drins_sim_free(h);
    }
}

/// Finding 6: a CSV truth source asked beyond its rows is an error.
#[test]
fn finding6_step_source_beyond_csv_is_an_error() {
    let dir = std::env::temp_dir().join(format!("drins-capi-csv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("t.csv");
    std::fs::write(
        &csv,
        "time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg\n\
         0,30,114,0,0,0,0,0,0,0\n10,30,114,0,0,0,0,0,0,0\n",
    )
    .unwrap();
    let (st, h) = new(Some(&format!(
        r#"{{"truth": {{"kind": "csv", "path": "{}"}}}}"#,
        csv.display()
    )));
    assert_eq!(st, DRINS_OK, "{}", msg(null()));
    unsafe {
        assert_eq!(drins_sim_step_source(h, 10.0), DRINS_OK, "{}", msg(h));
        assert_eq!(drins_sim_step_source(h, 1.0), DRINS_INVALID_ARGUMENT);
        assert!(
            msg(h).contains("truth.path") && msg(h).contains("[0, 10]"),
            "{}",
            msg(h)
        );
        drins_sim_free(h);
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// Finding 7 through the C API: hard bounds fail naming the cause, soft
/// bounds leave a warning the caller can read.
#[test]
fn finding7_plausibility_through_the_c_api() {
    let (_, h) = new(None);
    unsafe {
        let mut s = wuhan(1.0);
        s.v_east_mps = 1e10;
        assert_eq!(drins_sim_advance(h, &s), DRINS_INVALID_ARGUMENT);
        assert!(msg(h).contains("plausibility.speed_max"), "{}", msg(h));
        let mut s = wuhan(1.0);
        s.latitude_deg += 0.9;
        assert_eq!(drins_sim_advance(h, &s), DRINS_INVALID_ARGUMENT);
        assert!(msg(h).contains("not connected"), "{}", msg(h));
        let warning = |h| {
            CStr::from_ptr(drins_sim_last_warning(h))
                .to_string_lossy()
                .into_owned()
        };
        let mut s = wuhan(10.0);
        s.latitude_deg += 500.0 / 111_000.0;
        assert_eq!(drins_sim_advance(h, &s), DRINS_OK, "{}", msg(h));
        assert!(
            warning(h).contains("plausibility.jump_warn"),
            "{}",
            warning(h)
        );
        assert_eq!(drins_sim_advance(h, &wuhan(20.0)), DRINS_OK, "{}", msg(h));
        assert_eq!(warning(h), "");
        assert_eq!(
            CStr::from_ptr(drins_sim_last_warning(null())).to_bytes(),
            b""
        );
        drins_sim_free(h);
    }
}

/// Mutated scenario JSON through drins_sim_new (seeded, 1500 mutations):
/// OK with a handle, or a documented status with a message; never a panic.
#[test]
fn random_mutated_json_through_drins_sim_new() {
    let base = r#"{"run": {"duration_h": 1.0, "comm_step_s": 0.5}, "truth": {"kind": "stationary", "latitude_deg": 30.0, "longitude_deg": 114.0}, "sim": {"seed": 3, "imu_rate_hz": 50.0, "reset": {"method": "tpr", "fix_times_h": [1.0, 5.0]}}}"#;
    let tokens = [
        "1e300",
        "-1",
        "0",
        "null",
        "[]",
        "{}",
        "\"\\u0000\"",
        "1e-300",
        "18446744073709551616",
    ];
    let mut x: u64 = 77;
    let mut next = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x
    };
    let (mut ok, mut bad) = (0, 0);
    for _ in 0..1500 {
        let mut t: Vec<char> = base.chars().collect();
        let i = (next() % t.len() as u64) as usize;
        let end = (i + 1 + (next() % 5) as usize).min(t.len());
        let tok = tokens[(next() % tokens.len() as u64) as usize];
        t.splice(i..end, tok.chars());
        let text: String = t.into_iter().collect();
        let (st, h) = new(Some(&text));
        match st {
            DRINS_OK => {
                ok += 1;
                // SAFETY: live handle.
                unsafe {
                    let s = drins_sim_step_source(h, 1.0);
                    assert_ne!(s, DRINS_PANIC, "{text}");
                    drins_sim_free(h);
                }
            }
            DRINS_INVALID_CONFIG | DRINS_INVALID_ARGUMENT => {
                bad += 1;
                assert!(h.is_null());
                assert!(!msg(null()).is_empty());
            }
            other => panic!("{other:?} for {text}: {}", msg(null())),
        }
    }
    println!("mutated JSON: {ok} accepted, {bad} rejected");
    assert!(ok > 0 && bad > 0);
}

#[test]
fn output_table_queries_and_structs_agree_with_the_core_table() {
    let s = |p: *const c_char| {
        assert!(!p.is_null());
        // SAFETY: a static NUL-terminated string from the library.
        unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_owned()
    };
    let n = drins_output_count();
    assert_eq!(n, OUTPUTS.len());
    for (i, o) in OUTPUTS.iter().enumerate() {
        assert_eq!(s(drins_output_name(i)), o.name);
        assert_eq!(s(drins_output_unit(i)), o.unit.unwrap_or(""));
        assert_eq!(s(drins_output_description(i)), o.description);
        let c = CString::new(o.name).unwrap();
        let mut k = usize::MAX;
        // SAFETY: valid C string and out pointer.
        assert_eq!(unsafe { drins_output_index(c.as_ptr(), &mut k) }, DRINS_OK);
        assert_eq!(k, i);
    }
    assert!(drins_output_name(n).is_null() && drins_output_unit(n).is_null());
    let bad = CString::new("error.nowhere").unwrap();
    let mut k = 7;
    // SAFETY: valid C string and out pointer.
    assert_eq!(
        unsafe { drins_output_index(bad.as_ptr(), &mut k) },
        DRINS_INVALID_ARGUMENT
    );
    assert!(msg(null()).contains("error.nowhere") && k == 7);

    let (st, h) = new(Some(r#"{"run": {"duration_h": 0.2}}"#));
    assert_eq!(st, DRINS_OK);
    unsafe {
        assert_eq!(drins_sim_step_source(h, 600.0), DRINS_OK);
        let mut v = vec![f64::NAN; n];
        assert_eq!(
            drins_sim_get_outputs(h, v.as_mut_ptr(), n - 1),
            DRINS_BUFFER_TOO_SMALL
        );
        assert!(v.iter().all(|x| x.is_nan()), "written on failure");
        assert_eq!(drins_sim_get_outputs(h, null_mut(), n), DRINS_NULL_POINTER);
        assert_eq!(drins_sim_get_outputs(h, v.as_mut_ptr(), n), DRINS_OK);
        let mut nav = drins_nav::default();
        let mut e = drins_errors::default();
        assert_eq!(drins_sim_get_nav(h, &mut nav), DRINS_OK);
        assert_eq!(drins_sim_get_errors(h, &mut e), DRINS_OK);
        let by = |name: &str| v[OUTPUTS.iter().position(|o| o.name == name).unwrap()];
        // Every struct field is the table's value of the same quantity.
        for (field, name) in [
            (nav.latitude_deg, "ins.latitude"),
            (nav.longitude_deg, "ins.longitude"),
            (nav.height_m, "ins.height"),
            (nav.v_east_mps, "ins.v_east"),
            (nav.v_north_mps, "ins.v_north"),
            (nav.v_up_mps, "ins.v_up"),
            (nav.roll_deg, "ins.roll"),
            (nav.pitch_deg, "ins.pitch"),
            (nav.heading_deg, "ins.heading"),
            (nav.turntable_inner_deg, "turntable.inner"),
            (nav.turntable_outer_deg, "turntable.outer"),
            (nav.turntable_position as f64, "turntable.position"),
            (nav.reset_count as f64, "reset.count"),
            (nav.tpr_azimuth_estimate_arcmin, "tpr.azimuth_estimate"),
            (nav.truth_tracking_error_m, "truth.tracking_error"),
            (e.phi_east_arcmin, "error.phi_east"),
            (e.phi_north_arcmin, "error.phi_north"),
            (e.phi_up_arcmin, "error.phi_up"),
            (e.psi_east_arcmin, "error.psi_east"),
            (e.psi_north_arcmin, "error.psi_north"),
            (e.psi_up_arcmin, "error.psi_up"),
            (e.delta_latitude_arcmin, "error.delta_latitude"),
            (e.delta_longitude_arcmin, "error.delta_longitude"),
            (e.north_m, "error.north"),
            (e.east_m, "error.east"),
            (e.up_m, "error.up"),
            (e.radial_m, "error.radial"),
            (e.v_east_mps, "error.v_east"),
            (e.v_north_mps, "error.v_north"),
            (e.v_up_mps, "error.v_up"),
            (e.roll_arcmin, "error.roll"),
            (e.pitch_arcmin, "error.pitch"),
            (e.heading_arcmin, "error.heading"),
        ] {
            assert_eq!(field.to_bits(), by(name).to_bits(), "{name}");
        }
        assert!(e.up_m != 0.0);
        drins_sim_free(h);
    }
}

// ---- second round ----

/// H1 through the C API: two scheduled fixes on one IMU tick are refused at
/// creation naming both (before, the handle ran with one reset of four and
/// could not restore its own saved state).
#[test]
fn h1_fixes_on_one_tick_are_refused_at_creation() {
    for method in ["none", "conventional", "kalman"] {
        let (st, h) = new(Some(&format!(
            r#"{{"sim": {{"reset": {{"method": "{method}", "fix_times_h": [0.001, 0.0010001, 0.002, 0.003]}}}}}}"#
        )));
        assert_eq!((st, h), (DRINS_INVALID_CONFIG, null_mut()), "{method}");
        let m = msg(null());
        assert!(
            m.contains("`reset.fix_times_h[1]`") && m.contains("`reset.fix_times_h[0]`"),
            "{m}"
        );
    }
}

/// M2: one call's work is bounded in communication points as well as in
/// ticks: a 1e-4-s comm step with a 1-Hz IMU (both legal) made a legal 2e8-s
/// call run about 214 h; it is refused at once, naming the limit.
#[test]
fn m2_step_source_bounds_communication_points() {
    let (st, h) = new(Some(
        r#"{"run": {"comm_step_s": 1e-4}, "sim": {"imu_rate_hz": 1.0}}"#,
    ));
    assert_eq!(st, DRINS_OK, "{}", msg(null()));
    let t = std::time::Instant::now();
    unsafe {
        assert_eq!(drins_sim_step_source(h, 2e8), DRINS_INVALID_ARGUMENT);
        let m = msg(h);
        assert!(
            m.contains("`seconds`") && m.contains("communication points") && m.contains("1e8"),
            "{m}"
        );
        assert_eq!(errors_bits(h).0, 0, "nothing ran");
        assert_eq!(drins_sim_step_source(h, 2.0), DRINS_OK, "{}", msg(h));
        assert_eq!(errors_bits(h).0, 2);
        drins_sim_free(h);
    }
    assert!(t.elapsed().as_secs_f64() < 5.0);
}

/// M3: a state is checked against the handle's truth source: restored into
/// a handle whose source is elsewhere it is refused naming both positions
/// (it returned OK, and the next step_source moved the internal truth
/// 11 000 km in 1 s); so is step_source on a simulator that other truth
/// took away from its source.
#[test]
fn m3_state_and_truth_source_must_agree() {
    let wuhan_json = r#"{"run": {"comm_step_s": 0.5}}"#;
    let equator = r#"{"run": {"comm_step_s": 0.5}, "truth": {"kind": "stationary", "latitude_deg": 0.0, "longitude_deg": 0.0}}"#;
    let (_, a) = new(Some(wuhan_json));
    let (_, b) = new(Some(equator));
    unsafe {
        assert_eq!(drins_sim_step_source(a, 1.0), DRINS_OK);
        let bytes = save(a);
        let before = save(b);
        assert_eq!(
            drins_sim_restore_state(b, bytes.as_ptr(), bytes.len()),
            DRINS_STATE
        );
        let m = msg(b);
        assert!(
            m.contains("truth source")
                && m.contains("30.39")
                && m.contains("114.3")
                && m.contains("0, 0"),
            "{m}"
        );
        assert_eq!(save(b), before, "the handle is unchanged");
        // The same bytes into a handle with the same source restore.
        let (_, c) = new(Some(wuhan_json));
        assert_eq!(
            drins_sim_restore_state(c, bytes.as_ptr(), bytes.len()),
            DRINS_OK,
            "{}",
            msg(c)
        );
        // External truth far from the source, then step_source.
        let mut far = null_mut();
        let json = CString::new(wuhan_json).unwrap();
        assert_eq!(
            drins_sim_new_with_truth(json.as_ptr(), &wuhan(0.0), &mut far),
            DRINS_OK
        );
        // 10 m/s² north for 30 s, then 300 m/s: 25.5 km from the source at 100 s.
        for k in 1..=100 {
            let t = k as f64;
            let (north, v) = if t <= 30.0 {
                (5.0 * t * t, 10.0 * t)
            } else {
                (4500.0 + 300.0 * (t - 30.0), 300.0)
            };
            let mut s = wuhan(t);
            s.latitude_deg += north / 110_860.0;
            s.v_north_mps = v;
            assert_eq!(drins_sim_advance(far, &s), DRINS_OK, "{}", msg(far));
        }
        assert_eq!(drins_sim_step_source(far, 1.0), DRINS_INVALID_ARGUMENT);
        let m = msg(far);
        assert!(m.contains("truth source") && m.contains("jump_max"), "{m}");
        for h in [a, b, c, far] {
            drins_sim_free(h);
        }
    }
}

/// L1: a failed drins_sim_set_truth or drins_sim_advance changes no
/// plausibility episode and no warning: the next good call that exceeds the
/// soft bound still warns, and the last warning stays that of the latest
/// successful call.
#[test]
fn l1_failed_calls_change_no_warning_episode() {
    let warning = |h| unsafe {
        CStr::from_ptr(drins_sim_last_warning(h))
            .to_string_lossy()
            .into_owned()
    };
    let off = |t: f64| {
        let mut s = wuhan(t);
        s.latitude_deg += 500.0 / 111_000.0;
        s
    };
    let (_, h) = new(None);
    unsafe {
        assert_eq!(drins_sim_advance(h, &wuhan(10.0)), DRINS_OK);
        // 500 m off (soft bound) but before the simulator time: refused.
        assert_eq!(drins_sim_set_truth(h, &off(5.0)), DRINS_SEQUENCE);
        assert_eq!(warning(h), "");
        assert_eq!(drins_sim_set_truth(h, &off(20.0)), DRINS_OK, "{}", msg(h));
        assert!(warning(h).contains("jump_warn"), "{}", warning(h));
        drins_sim_step(h, 10.0);
        // Back on the source: the episode ends.
        assert_eq!(drins_sim_advance(h, &wuhan(30.0)), DRINS_OK);
        assert_eq!(drins_sim_advance(h, &wuhan(35.0)), DRINS_OK);
        assert_eq!(warning(h), "");
        // 500 m off but too far ahead to run in one call: refused.
        assert_eq!(drins_sim_advance(h, &off(1e9)), DRINS_INVALID_ARGUMENT);
        assert_eq!(warning(h), "", "a failed advance set the warning");
        assert_eq!(drins_sim_advance(h, &off(40.0)), DRINS_OK, "{}", msg(h));
        assert!(warning(h).contains("jump_warn"), "{}", warning(h));
        drins_sim_free(h);
    }
}

/// L12: a state larger than a restore accepts (16 MiB) is refused when it
/// is saved, naming the size (it was saved with OK and refused on restore).
#[test]
fn l12_a_state_too_large_to_restore_is_not_saved() {
    let times: Vec<String> = (1..=2_200_000)
        .map(|k| format!("{}", k as f64 * 0.01))
        .collect();
    let json = format!(
        r#"{{"sim": {{"reset": {{"method": "conventional", "fix_times_h": [{}]}}}}}}"#,
        times.join(",")
    );
    let (st, h) = new(Some(&json));
    assert_eq!(st, DRINS_OK, "{}", msg(null()));
    unsafe {
        let mut need = 0usize;
        assert_eq!(
            drins_sim_save_state(h, null_mut(), 0, &mut need),
            DRINS_STATE
        );
        let m = msg(h);
        assert!(m.contains("16777216") && m.contains("bytes"), "{m}");
        assert_eq!(need, 0, "no size written");
        drins_sim_free(h);
    }
}

/// `vertical_mode = "free"`: the call that runs past the vertical channel's
/// divergence time leaves the run-length warning, once.
#[test]
fn a_free_vertical_channel_warns_once_past_its_divergence_time() {
    let (st, h) = new(Some(
        r#"{"sim": {"imu_rate_hz": 10.0, "damping": {"vertical_mode": "free"}}}"#,
    ));
    assert_eq!(st, DRINS_OK, "{}", msg(null()));
    unsafe {
        let warning = || {
            CStr::from_ptr(drins_sim_last_warning(h))
                .to_string_lossy()
                .into_owned()
        };
        // Table 1's accelerometer: the channel diverges within minutes.
        let mut crossed = 0;
        for _ in 0..30 {
            assert_eq!(drins_sim_step_source(h, 60.0), DRINS_OK, "{}", msg(h));
            if warning().contains("damping.vertical_mode = free") {
                crossed += 1;
                // The next call that steps is not the one that crossed.
                assert_eq!(
                    drins_sim_advance(h, &wuhan((31.0 + crossed as f64) * 60.0)),
                    DRINS_OK
                );
                assert_eq!(warning(), "");
            }
        }
        assert_eq!(crossed, 1);
        drins_sim_free(h);
    }
}

/// L3: one handle used by two threads at once is detected (the second
/// call returns DRINS_SEQUENCE naming the rule, the first runs) instead of
/// racing (tick 37 771 after 600 000 single-tick calls).
#[test]
fn l3_a_handle_used_by_two_threads_at_once_is_detected() {
    struct Shared(*mut drins_sim);
    // SAFETY: the test's point: the handle is shared; the library detects it.
    unsafe impl Sync for Shared {}
    impl Shared {
        fn get(&self) -> *mut drins_sim {
            self.0
        }
    }
    let (_, h) = new(None);
    unsafe { assert_eq!(drins_sim_set_truth(h, &wuhan(1e5)), DRINS_OK) };
    let shared = Shared(h);
    let calls = 300_000;
    let (oks, busy) = std::thread::scope(|s| {
        let run = || {
            let (mut ok, mut busy) = (0u64, 0u64);
            for _ in 0..calls {
                // SAFETY: a live handle (shared on purpose).
                match unsafe { drins_sim_step_ticks(shared.get(), 1) } {
                    DRINS_OK => ok += 1,
                    DRINS_SEQUENCE => {
                        assert!(msg(null()).contains("another thread"), "{}", msg(null()));
                        busy += 1
                    }
                    st => panic!("{st:?}"),
                }
            }
            (ok, busy)
        };
        let a = s.spawn(run);
        let b = s.spawn(run);
        let (a, b) = (a.join().unwrap(), b.join().unwrap());
        (a.0 + b.0, a.1 + b.1)
    });
    assert_eq!(oks + busy, 2 * calls);
    assert_eq!(errors_bits(h).0, oks, "{busy} calls refused");
    println!("two threads on one handle: {oks} calls ran, {busy} refused");
    // The threads overlap thousands of times in 2 x 300 000 calls.
    assert!(busy > 0, "no overlap detected");
    unsafe { drins_sim_free(h) };
}
