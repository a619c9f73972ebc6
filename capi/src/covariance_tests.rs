//! `drins_covariance` from Rust as C would call it: the rows, CSV and notes
//! equal the core's bit for bit; bad use gets its status and a message.

use super::*;
use drins_core::Scenario;
use drins_status::*;
use std::ptr::{null, null_mut};

fn thread_error() -> String {
    // SAFETY: NULL asks for the thread's message; copied at once.
    unsafe { CStr::from_ptr(crate::drins_sim_last_error(null())) }
        .to_string_lossy()
        .into_owned()
}

/// The §4.3 scenario shortened to 22 h (fixes at 17 h and 21 h), as JSON.
fn stationary_json(extra: &str) -> String {
    format!(
        r#"{{"run": {{"duration_h": 22.0, "output_interval_s": 3600.0}},
            "truth": {{"kind": "stationary", "latitude_deg": 30.3947, "longitude_deg": 114.3494}},
            "sim": {{"imu_rate_hz": 5.0,
                     "gyro": {{"bias_sigma_deg_per_h": 0.0, "arw_deg_per_sqrt_h": 0.003,
                              "scale_factor_sigma_ppm": 0.0, "misalignment_sigma_arcsec": 0.0,
                              "g_sensitivity_sigma_deg_per_h_per_g": 0.0}},
                     "accel": {{"bias_sigma_ug": 0.0, "vrw_ug_per_sqrt_hz": 20.0,
                               "scale_factor_sigma_ppm": 0.0, "misalignment_sigma_arcsec": 0.0}},
                     "align": {{"error_up_arcmin": 1.0}},
                     "damping": {{{extra}}},
                     "reset": {{"method": "tpr", "fix_times_h": [17.0, 21.0]}}}}}}"#
    )
}

fn run(json: Option<&str>, methods: Option<&str>) -> (drins_status, *mut drins_cov_result) {
    let j = json.map(|j| CString::new(j).unwrap());
    let m = methods.map(|m| CString::new(m).unwrap());
    let mut out = null_mut();
    // SAFETY: valid C strings or NULL, valid out pointer.
    let st = unsafe {
        drins_covariance(
            j.as_ref().map_or(null(), |c| c.as_ptr()),
            m.as_ref().map_or(null(), |c| c.as_ptr()),
            &mut out,
        )
    };
    (st, out)
}

#[test]
fn rows_csv_and_notes_are_the_cores() {
    let json = stationary_json("");
    let (st, cov) = run(Some(&json), Some("conventional, tpr"));
    assert_eq!(st, DRINS_OK, "{}", thread_error());
    let scenario = Scenario::from_json(&json, "test").unwrap();
    let methods = [ResetMethod::Conventional, ResetMethod::Tpr];
    let core = covariance::analyse(&scenario, &methods).unwrap();
    unsafe {
        let (mut nm, mut nr) = (0, 0);
        assert_eq!(drins_covariance_size(cov, &mut nm, &mut nr), DRINS_OK);
        assert_eq!((nm, nr), (2, 23));
        for (i, (m, rows)) in core.iter().enumerate() {
            let name = CStr::from_ptr(drins_covariance_method(cov, i));
            assert_eq!(name.to_str().unwrap(), m.name());
            for (k, r) in rows.iter().enumerate() {
                let mut c = drins_cov_row::default();
                assert_eq!(drins_covariance_row(cov, i, k, &mut c), DRINS_OK);
                assert_eq!(c, drins_cov_row::from(r));
                assert_eq!(c.followed, 1);
                assert_eq!(c.sigma_north_m.to_bits(), r.sigma_north_m.to_bits());
            }
        }
        assert!(drins_covariance_method(cov, 2).is_null());
        let mut csv = Vec::new();
        covariance::write_csv(&mut csv, &core, &covariance::notes(&scenario).unwrap()).unwrap();
        assert_eq!(
            CStr::from_ptr(drins_covariance_csv(cov)).to_bytes(),
            &csv[..]
        );
        let notes = CStr::from_ptr(drins_covariance_notes(cov))
            .to_str()
            .unwrap();
        assert!(
            notes.starts_with("model: vertical channel: the loop"),
            "{notes}"
        );
        assert!(!notes.contains("limit:"), "{notes}");
        assert_eq!(drins_covariance_free(cov), DRINS_OK);
    }
    // The scenario's own method when none is given.
    let (st, cov) = run(Some(&json), Some(""));
    assert_eq!(st, DRINS_OK);
    unsafe {
        assert_eq!(
            CStr::from_ptr(drins_covariance_method(cov, 0)).to_str(),
            Ok("tpr")
        );
        drins_covariance_free(cov);
    }
}

#[test]
fn a_free_vertical_channel_states_its_limit_and_rows() {
    let json = stationary_json(r#""vertical_mode": "free""#);
    let (st, cov) = run(Some(&json), None);
    assert_eq!(st, DRINS_OK, "{}", thread_error());
    unsafe {
        let notes = CStr::from_ptr(drins_covariance_notes(cov))
            .to_str()
            .unwrap();
        assert!(
            notes.contains("model: vertical channel: free")
                && notes.contains("limit: not followed after"),
            "{notes}"
        );
        let csv = CStr::from_ptr(drins_covariance_csv(cov)).to_str().unwrap();
        assert!(csv.starts_with("# vertical channel: free"), "{csv}");
        let mut r = drins_cov_row::default();
        assert_eq!(drins_covariance_row(cov, 0, 0, &mut r), DRINS_OK);
        assert_eq!(r.followed, 1);
        assert_eq!(drins_covariance_row(cov, 0, 22, &mut r), DRINS_OK);
        assert_eq!(r.followed, 0);
        assert!(r.sigma_north_m.is_nan() && r.time_h == 22.0);
        drins_covariance_free(cov);
    }
}

#[test]
fn bad_use_is_refused_with_its_status_and_message() {
    let json = stationary_json("");
    unsafe {
        assert_eq!(
            drins_covariance(null(), null(), null_mut()),
            DRINS_NULL_POINTER
        );
        assert!(
            thread_error().contains("`out` is NULL"),
            "{}",
            thread_error()
        );
    }
    let (st, cov) = run(Some(&json), Some("tpr,sideways"));
    assert_eq!((st, cov), (DRINS_INVALID_ARGUMENT, null_mut()));
    assert!(
        thread_error().contains("unknown method \"sideways\""),
        "{}",
        thread_error()
    );
    let (st, _) = run(
        Some(r#"{"sim": {"damping": {"vertical_mode": "sideways"}}}"#),
        None,
    );
    assert_eq!(st, DRINS_INVALID_CONFIG);
    assert!(
        thread_error().contains("`sideways`") && thread_error().contains("`loop`, `hold`, `free`"),
        "{}",
        thread_error()
    );
    let (st, _) = run(
        Some(r#"{"sim": {"gyro": {"arw_deg_per_sqrt_h": -1}}}"#),
        None,
    );
    assert_eq!(st, DRINS_INVALID_CONFIG);
    assert!(
        thread_error().contains("gyro.arw_deg_per_sqrt_h"),
        "{}",
        thread_error()
    );
    let (st, cov) = run(Some(&json), None);
    assert_eq!(st, DRINS_OK);
    unsafe {
        let mut r = drins_cov_row::default();
        assert_eq!(
            drins_covariance_row(cov, 1, 0, &mut r),
            DRINS_INVALID_ARGUMENT
        );
        assert!(
            thread_error().contains("`method`: must be < 1, got 1"),
            "{}",
            thread_error()
        );
        assert_eq!(
            drins_covariance_row(cov, 0, 23, &mut r),
            DRINS_INVALID_ARGUMENT
        );
        assert!(
            thread_error().contains("`row`: must be < 23, got 23"),
            "{}",
            thread_error()
        );
        assert_eq!(r, drins_cov_row::default(), "untouched on failure");
        assert_eq!(
            drins_covariance_row(cov, 0, 0, null_mut()),
            DRINS_NULL_POINTER
        );
        assert_eq!(
            drins_covariance_row(null(), 0, 0, &mut r),
            DRINS_NULL_POINTER
        );
        assert_eq!(
            drins_covariance_size(null(), null_mut(), null_mut()),
            DRINS_NULL_POINTER
        );
        assert_eq!(
            drins_covariance_size(cov, null_mut(), null_mut()),
            DRINS_NULL_POINTER
        );
        assert!(drins_covariance_method(null(), 0).is_null());
        assert_eq!(CStr::from_ptr(drins_covariance_csv(null())).to_bytes(), b"");
        assert_eq!(
            CStr::from_ptr(drins_covariance_notes(null())).to_bytes(),
            b""
        );
        assert_eq!(drins_covariance_free(cov), DRINS_OK);
        assert_eq!(drins_covariance_free(null_mut()), DRINS_OK);
    }
}
