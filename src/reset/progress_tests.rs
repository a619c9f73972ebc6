//! [`ResetProgress`] and [`ResetState::resume`] on states made by every
//! method: the round trip, the state bytes, what a bad progress is told.

use super::*;
use crate::mechanization::Kinematics;
use crate::reset::{Fix, ResetMethod};
use crate::units::HOUR_S;
use nalgebra::{UnitQuaternion, Vector3};

fn ctx() -> ResetContext {
    ResetContext {
        lag_s: 100.0,
        gyro_psd_rad2_per_s: 1e-14,
        fix_sigma_m: 3.0,
    }
}

fn cfg(method: ResetMethod) -> ResetSi {
    ResetConfig {
        method,
        ls_fixes: 3,
        ..ResetConfig::default()
    }
    .to_si()
}

fn ins() -> Kinematics {
    Kinematics {
        lat_rad: 0.5,
        lon_rad: 2.0,
        h_m: 0.0,
        v_eb_n: Vector3::zeros(),
        q_s_n: UnitQuaternion::from_euler_angles(0.01, -0.02, 0.3),
    }
}

/// Fix `k` (4 h apart from 1 h) on an INS that drifts before it.
fn fix(s: &mut ResetState, ins: &mut Kinematics, k: u32) {
    ins.lat_rad += 1e-6 * f64::from(k + 1);
    ins.lon_rad -= 2e-6;
    let f = Fix {
        lat_rad: 0.5,
        lon_rad: 2.0,
    };
    s.apply(ins, &f, (1.0 + 4.0 * f64::from(k)) * HOUR_S)
        .unwrap();
}

/// The state of `method` after `n` fixes, and its INS.
fn after(method: ResetMethod, n: u32) -> (ResetState, Kinematics) {
    let (mut s, mut k) = (ResetState::new(&cfg(method), ctx()), ins());
    for i in 0..n {
        fix(&mut s, &mut k, i);
    }
    (s, k)
}

#[test]
fn resume_of_the_progress_is_the_state_and_goes_on_bit_for_bit() {
    for m in ResetMethod::ALL {
        for n in 0..7 {
            let (mut s, mut k) = after(m, n);
            let p: ResetProgress =
                bincode::deserialize(&bincode::serialize(&s.progress()).unwrap()).unwrap();
            let mut r = ResetState::resume(&cfg(m), ctx(), p).unwrap();
            assert_eq!(r, s, "{m:?} after {n} fixes");
            let mut kr = k;
            fix(&mut s, &mut k, n);
            fix(&mut r, &mut kr, n);
            assert_eq!(r, s, "{m:?} after {} fixes", n + 1);
            assert_eq!(kr, k, "{m:?} after {n} fixes");
        }
    }
    // The windows and the filter were exercised.
    let (s, _) = after(ResetMethod::TprLs, 2);
    assert_eq!(s.progress().open.len(), 2);
    let (s, _) = after(ResetMethod::Kalman, 2);
    assert!(s.progress().kalman.unwrap().t_s > 0.0 && s.azimuth_sigma_rad.is_some());
}

#[test]
fn a_progress_that_does_not_fit_is_named() {
    type Edit = fn(&mut ResetProgress);
    let cases: [(ResetMethod, u32, Edit, &str); 12] = [
        (
            ResetMethod::Tpr,
            1,
            |p| p.open[0].dlat_rad = f64::NAN,
            "not finite",
        ),
        (
            ResetMethod::Tpr,
            3,
            |p| p.anchor_dlat_before_rad = f64::INFINITY,
            "not finite",
        ),
        (
            ResetMethod::Kalman,
            2,
            |p| p.kalman.as_mut().unwrap().p[(1, 2)] = f64::NAN,
            "not finite",
        ),
        (
            ResetMethod::Tpr,
            1,
            |p| p.open.push(p.open[0]),
            "2 open fixes",
        ),
        (
            ResetMethod::TprLs,
            2,
            |p| p.open.push(p.open[1]),
            "3 open fixes",
        ),
        (
            ResetMethod::Conventional,
            2,
            |p| {
                p.open.push(Meas {
                    t_s: 1.0,
                    dlat_rad: 0.0,
                    dlon_rad: 0.0,
                    lat_rad: 0.5,
                })
            },
            "0 open",
        ),
        (
            ResetMethod::Kalman,
            1,
            |p| p.kalman = None,
            "Kalman filter missing",
        ),
        (
            ResetMethod::TprLag,
            1,
            |p| p.kalman = after(ResetMethod::Kalman, 0).0.progress().kalman,
            "Kalman filter present",
        ),
        (
            ResetMethod::Conventional,
            2,
            |p| p.azimuth_estimate_rad = Some(1e-4),
            "azimuth estimate",
        ),
        (
            ResetMethod::Kalman,
            2,
            |p| p.azimuth_sigma_rad = Some(-1e-4),
            "azimuth σ",
        ),
        (ResetMethod::Tpr, 2, |p| p.count = 0, "0 resets"),
        (ResetMethod::TprLs, 2, |p| p.open.swap(0, 1), "not in order"),
    ];
    for (m, n, edit, expected) in cases {
        let (s, _) = after(m, n);
        assert!(ResetState::resume(&cfg(m), ctx(), s.progress()).is_ok());
        let mut p = s.progress();
        edit(&mut p);
        let e = ResetState::resume(&cfg(m), ctx(), p)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(expected) && e.contains(m.name()),
            "{m:?}: {e} (expected {expected})"
        );
    }
    // Out of order against the last event, and a filter at another time.
    let (s, _) = after(ResetMethod::Kalman, 2);
    let mut p = s.progress();
    p.last_event.as_mut().unwrap().t_s = 0.5 * HOUR_S;
    let e = ResetState::resume(&cfg(ResetMethod::Kalman), ctx(), p).unwrap_err();
    assert!(e.to_string().contains("not before the last fix"), "{e}");
    let mut p = s.progress();
    p.kalman.as_mut().unwrap().t_s += 1.0;
    let e = ResetState::resume(&cfg(ResetMethod::Kalman), ctx(), p).unwrap_err();
    assert!(e.to_string().contains("Kalman filter at"), "{e}");
}
