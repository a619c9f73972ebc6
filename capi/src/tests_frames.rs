//! Truth in a local frame through the C API (`drins_local_sample`): the
//! scenario JSON's `truth.frame` and origin, the map to geodetic truth done
//! by the core, the navigation solution read back in the same frame, bad
//! samples and wrong frames named, and saved states replayed bit for bit.

use super::*;
use drins_core::earth::Radii;
use drins_status::*;
use std::ptr::{null, null_mut};

fn last_error(sim: *const drins_sim) -> String {
    // SAFETY: NULL or a live handle; the string is copied at once.
    unsafe { CStr::from_ptr(drins_sim_last_error(sim)) }
        .to_string_lossy()
        .into_owned()
}

const LAT0: f64 = 63.43;
const LON0: f64 = 10.39;

fn scenario(frame: &str, derive: bool) -> CString {
    CString::new(format!(
        r#"{{"truth": {{"frame": "{frame}", "origin_latitude_deg": {LAT0}, "origin_longitude_deg": {LON0}, "origin_height_m": 0.0, "derive_velocity": {derive}}}, "sim": {{"seed": 5, "imu_rate_hz": 50.0}}}}"#
    ))
    .unwrap()
}

fn with_local(json: &CString, initial: &drins_local_sample) -> *mut drins_sim {
    let mut h = null_mut();
    // SAFETY: valid C string, sample and out pointer.
    let st = unsafe { drins_sim_new_with_local_truth(json.as_ptr(), initial, &mut h) };
    assert_eq!(st, DRINS_OK, "{}", last_error(null()));
    h
}

fn with_truth(json: &CString, initial: &drins_truth_sample) -> *mut drins_sim {
    let mut h = null_mut();
    // SAFETY: valid C string, sample and out pointer.
    let st = unsafe { drins_sim_new_with_truth(json.as_ptr(), initial, &mut h) };
    assert_eq!(st, DRINS_OK, "{}", last_error(null()));
    h
}

fn free(h: *mut drins_sim) {
    // SAFETY: a live handle, not used again.
    unsafe { drins_sim_free(h) };
}

/// Northward at 5 m/s in local_ned, heading north, at time t.
fn north_at(t_s: f64) -> drins_local_sample {
    drins_local_sample {
        time_s: t_s,
        x_m: 5.0 * t_s,
        vx_mps: 5.0,
        ..Default::default()
    }
}

/// The latitude (deg) `north_m` along the meridian from LAT0 at height 0,
/// by RK4 on dL/dN = 1/R_M(L) (independent of the core's local map).
fn meridian_lat_deg(north_m: f64) -> f64 {
    let f = |lat: f64| 1.0 / Radii::from_sin_lat(lat.sin()).r_m;
    let n = 1000;
    let h = north_m / n as f64;
    let mut lat = LAT0 * DEG;
    for _ in 0..n {
        let k1 = f(lat);
        let k2 = f(lat + 0.5 * h * k1);
        let k3 = f(lat + 0.5 * h * k2);
        let k4 = f(lat + h * k3);
        lat += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    lat / DEG
}

fn geodetic_north_at(t_s: f64) -> drins_truth_sample {
    drins_truth_sample {
        time_s: t_s,
        latitude_deg: meridian_lat_deg(5.0 * t_s),
        longitude_deg: LON0,
        height_m: 0.0,
        v_east_mps: 0.0,
        v_north_mps: 5.0,
        v_up_mps: 0.0,
        roll_deg: 0.0,
        pitch_deg: 0.0,
        heading_deg: 0.0,
        has_rates: 0,
        roll_rate_deg_s: 0.0,
        pitch_rate_deg_s: 0.0,
        heading_rate_deg_s: 0.0,
    }
}

fn errors(h: *mut drins_sim) -> drins_errors {
    let mut e = drins_errors::default();
    // SAFETY: live handle, valid out pointer.
    assert_eq!(unsafe { drins_sim_get_errors(h, &mut e) }, DRINS_OK);
    e
}

fn local_nav(h: *mut drins_sim) -> drins_local_sample {
    let mut l = drins_local_sample::default();
    // SAFETY: live handle, valid out pointer.
    assert_eq!(unsafe { drins_sim_get_local_nav(h, &mut l) }, DRINS_OK);
    l
}

#[test]
fn a_local_ned_track_drives_the_ins_as_its_geodetic_track_does() {
    // 10 min northward at 5 m/s, 1-s samples: once in local_ned through
    // drins_sim_advance_local, once as the meridian arc in degrees through
    // drins_sim_advance. Same seed, same path: the same INS errors, and the
    // local navigation solution is the model's position plus those errors.
    let local = with_local(&scenario("local_ned", false), &north_at(0.0));
    let geo = with_truth(&scenario("geodetic", false), &geodetic_north_at(0.0));
    for k in 1..=600 {
        let t = k as f64;
        // SAFETY: live handles, valid samples.
        unsafe {
            assert_eq!(
                drins_sim_advance_local(local, &north_at(t)),
                DRINS_OK,
                "{}",
                last_error(local)
            );
            assert_eq!(
                drins_sim_advance(geo, &geodetic_north_at(t)),
                DRINS_OK,
                "{}",
                last_error(geo)
            );
        }
    }
    let (el, eg) = (errors(local), errors(geo));
    assert!(eg.radial_m > 1e-3, "the INS makes errors: {}", eg.radial_m);
    for (a, b) in [
        (el.north_m, eg.north_m),
        (el.east_m, eg.east_m),
        (el.up_m, eg.up_m),
    ] {
        assert!((a - b).abs() < 1e-6, "local {a} vs geodetic {b}");
    }
    let nav = local_nav(local);
    assert_eq!(nav.time_s, 600.0);
    // Equal to first order in the error: nav.* takes the radii and cos L at
    // the midpoint of INS and truth, error.* at the truth, a difference of
    // about error²·tan L / R (1e-3 m here, for errors of 100 m).
    let err = el.radial_m + el.up_m.abs();
    let tol = 2.0 * err * err * (LAT0 * DEG).tan() / 6.37e6 + 1e-9;
    assert!(
        (nav.x_m - (3000.0 + el.north_m)).abs() < tol,
        "nav.x {} error.north {}",
        nav.x_m,
        el.north_m
    );
    assert!(
        (nav.y_m - el.east_m).abs() < tol,
        "nav.y {} error.east {}",
        nav.y_m,
        el.east_m
    );
    assert!(
        (nav.z_m + el.up_m).abs() < tol,
        "nav.z {} error.up {}",
        nav.z_m,
        el.up_m
    );
    assert!((nav.vx_mps - 5.0 - el.v_north_mps).abs() < 1e-6);
    assert!(nav.yaw_rad.abs() < 1e-3, "yaw {}", nav.yaw_rad);
    // The output table says the same.
    let name = CString::new("nav.x").unwrap();
    let mut idx = 0usize;
    // SAFETY: valid C string and out pointer.
    assert_eq!(
        unsafe { drins_output_index(name.as_ptr(), &mut idx) },
        DRINS_OK
    );
    let mut all = vec![0.0; drins_output_count()];
    // SAFETY: live handle; the buffer holds every output.
    assert_eq!(
        unsafe { drins_sim_get_outputs(local, all.as_mut_ptr(), all.len()) },
        DRINS_OK
    );
    assert_eq!(all[idx].to_bits(), nav.x_m.to_bits());
    free(local);
    free(geo);
}

#[test]
fn wrong_frames_and_bad_local_samples_are_named() {
    // A local sample for a geodetic scenario: the frame is named.
    let mut h = null_mut();
    let json = scenario("geodetic", false);
    // SAFETY: valid pointers.
    let st = unsafe { drins_sim_new_with_local_truth(json.as_ptr(), &north_at(0.0), &mut h) };
    assert_eq!(st, DRINS_INVALID_CONFIG);
    assert!(
        last_error(null()).contains("truth.frame") && last_error(null()).contains("geodetic"),
        "{}",
        last_error(null())
    );
    assert!(h.is_null());
    let geo = with_truth(&json, &geodetic_north_at(0.0));
    // SAFETY: live handle, valid sample.
    assert_eq!(
        unsafe { drins_sim_advance_local(geo, &north_at(1.0)) },
        DRINS_INVALID_CONFIG
    );
    assert!(
        last_error(geo).contains("truth.frame"),
        "{}",
        last_error(geo)
    );
    free(geo);
    // Bad values: named with the value, nothing run.
    let h = with_local(&scenario("local_enu", false), &north_at(0.0));
    for (sample, name, what) in [
        (
            drins_local_sample {
                x_m: f64::NAN,
                ..north_at(1.0)
            },
            "local.x",
            "NaN",
        ),
        (
            drins_local_sample {
                y_m: -2.0e6,
                ..north_at(1.0)
            },
            "local.y",
            "-2000000",
        ),
        (
            drins_local_sample {
                yaw_rad: f64::INFINITY,
                ..north_at(1.0)
            },
            "local.yaw",
            "inf",
        ),
        (
            drins_local_sample {
                time_s: f64::NAN,
                ..north_at(1.0)
            },
            "sample.time_s",
            "NaN",
        ),
    ] {
        // SAFETY: live handle, valid sample.
        assert_eq!(
            unsafe { drins_sim_advance_local(h, &sample) },
            DRINS_INVALID_ARGUMENT
        );
        let m = last_error(h);
        assert!(m.contains(name) && m.contains(what), "{name}: {m}");
    }
    // SAFETY: live handle; NULL sample and output.
    unsafe {
        assert_eq!(drins_sim_advance_local(h, null()), DRINS_NULL_POINTER);
        assert_eq!(drins_sim_get_local_nav(h, null_mut()), DRINS_NULL_POINTER);
    }
    assert_eq!(local_nav(h).time_s, 0.0);
    free(h);
}

/// The saved state, into a buffer of 4 MiB (the size is reported back).
fn save(h: *mut drins_sim) -> Vec<u8> {
    let mut buf = vec![0u8; 1 << 22];
    let mut len = 0usize;
    // SAFETY: live handle; the buffer and the size output are valid.
    let st = unsafe { drins_sim_save_state(h, buf.as_mut_ptr(), buf.len(), &mut len) };
    assert_eq!(st, DRINS_OK, "{}", last_error(h));
    buf.truncate(len);
    buf
}

#[test]
fn local_truth_with_derived_velocity_replays_bit_for_bit_after_restore() {
    // An ENU vessel circling (x, y and yaw only, derive_velocity on).
    let at = |t: f64| {
        let w = 2.0 * std::f64::consts::PI / 600.0;
        drins_local_sample {
            time_s: t,
            x_m: 300.0 * (w * t).sin(),
            y_m: 300.0 * (1.0 - (w * t).cos()),
            yaw_rad: w * t,
            ..Default::default()
        }
    };
    let h = with_local(&scenario("local_enu", true), &at(0.0));
    let run = |h: *mut drins_sim, from: usize, to: usize| -> Vec<u64> {
        let mut bits = Vec::new();
        for k in from..to {
            // SAFETY: live handle, valid sample.
            assert_eq!(
                unsafe { drins_sim_advance_local(h, &at(k as f64 * 0.5)) },
                DRINS_OK,
                "{}",
                last_error(h)
            );
            let n = local_nav(h);
            let e = errors(h);
            bits.extend([n.x_m, n.y_m, n.yaw_rad, n.vx_mps, e.radial_m].map(f64::to_bits));
        }
        bits
    };
    run(h, 1, 200);
    let state = save(h);
    let first = run(h, 200, 400);
    // SAFETY: live handle, the bytes saved above.
    assert_eq!(
        unsafe { drins_sim_restore_state(h, state.as_ptr(), state.len()) },
        DRINS_OK
    );
    let again = run(h, 200, 400);
    assert_eq!(first, again);
    // The derived velocity is the circle's at half a step (0.25 s) before
    // the last sample (the backward difference), to its chord error
    // (≈ r·w³·h²/24 = 4e-6 m/s): the INS velocity minus its error.
    let n = local_nav(h);
    let e = errors(h);
    let w = 2.0 * std::f64::consts::PI / 600.0;
    let t_mid = n.time_s - 0.25;
    let (ve, vn) = (300.0 * w * (w * t_mid).cos(), 300.0 * w * (w * t_mid).sin());
    assert!(
        (n.vx_mps - e.v_east_mps - ve).abs() < 1e-4,
        "{n:?} {e:?} {ve}"
    );
    assert!(
        (n.vy_mps - e.v_north_mps - vn).abs() < 1e-4,
        "{n:?} {e:?} {vn}"
    );
    free(h);
}
