//! The input watch (fmu/src/watch.rs) through the safe instance: truth
//! inputs whose position (or velocity) never changes while the other group
//! says the vehicle moves, and inputs held while the INS steps faster than
//! the vehicle, each give one warning per episode; consistent inputs give
//! none.

use drins::earth::radii;
use drins::units::DEG;
use drins_fmi2_shell::LOG_WARNING;
use drins_fmu::watch::{STILL_MIN_S, STILL_TRAVEL_M};
use drins_fmu::{vars, Instance};

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

const LAT0_DEG: f64 = 30.3947;
const V_MPS: f64 = 10.0;

/// An INS heading north at `V_MPS` from the start (inputs set in
/// InitializationMode), the jump warning out of the way (the internal truth
/// follows the velocity, the position inputs may not).
fn moving() -> Instance {
    let mut i = Instance::new();
    i.enter_initialization_mode().unwrap();
    i.set(vr("plausibility.jump_warn"), "Real", 9000.0).unwrap();
    i.set(vr("truth.v_north"), "Real", V_MPS).unwrap();
    i.exit_initialization_mode().unwrap();
    let _ = i.take_events();
    i
}

/// The latitude (deg) `t_s` north of the start at `V_MPS`.
fn lat_at(t_s: f64) -> f64 {
    let r = radii(LAT0_DEG * DEG);
    LAT0_DEG + V_MPS * t_s / (r.r_m + 0.0) / DEG
}

/// Steps `n` times by `h_s`, `inputs(i, t)` setting the inputs at each
/// communication point t first: the warnings (t, message).
fn run(
    i: &mut Instance,
    n: usize,
    h_s: f64,
    inputs: impl Fn(&mut Instance, f64),
) -> Vec<(f64, String)> {
    let mut out = Vec::new();
    for k in 0..n {
        let t = k as f64 * h_s;
        inputs(i, t);
        i.do_step(t, h_s).unwrap();
        for (cat, m) in i.take_events() {
            if cat == LOG_WARNING {
                out.push((t, m));
            }
        }
    }
    out
}

#[test]
fn position_inputs_that_never_change_while_the_velocity_says_moving_warn_once() {
    assert_eq!((STILL_MIN_S, STILL_TRAVEL_M), (30.0, 100.0));
    let mut i = moving();
    let w = run(&mut i, 90, 1.0, |_, _| {});
    assert_eq!(w.len(), 1, "{w:?}");
    // 30 s unchanged with 300 m implied: the first point at which both hold.
    assert_eq!(w[0].0, 30.0);
    assert!(
        w[0].1
            .contains("position inputs have not changed for 30.0 s")
            && w[0].1.contains("300.0 m"),
        "{w:?}"
    );
    // Connected (the latitude follows the velocity): nothing.
    let mut i = moving();
    let w = run(&mut i, 90, 1.0, |i, t| {
        i.set(vr("truth.latitude"), "Real", lat_at(t)).unwrap()
    });
    assert!(w.is_empty(), "{w:?}");
}

#[test]
fn velocity_inputs_that_never_change_while_the_position_moves_warn_once() {
    let mut i = Instance::new();
    i.enter_initialization_mode().unwrap();
    i.set(vr("plausibility.jump_warn"), "Real", 9000.0).unwrap();
    i.exit_initialization_mode().unwrap();
    // The position heads north at 10 m/s, the velocity inputs stay 0: the
    // position inputs miss where the velocity takes them by 10 m per second.
    let w = run(&mut i, 90, 1.0, |i, t| {
        i.set(vr("truth.latitude"), "Real", lat_at(t)).unwrap()
    });
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(w[0].0, 30.0);
    assert!(
        w[0].1
            .contains("velocity inputs have not changed for 30.0 s"),
        "{w:?}"
    );
}

/// E4: the vehicle's outputs change every second, the INS steps every
/// 0.5 s (libcosim and ecos then give it the same inputs twice): one
/// warning, at the second hold; with one step for both, none.
#[test]
fn inputs_held_while_the_ins_steps_faster_warn_once() {
    let slow = |i: &mut Instance, t: f64| {
        let held = t.floor();
        i.set(vr("truth.latitude"), "Real", lat_at(held)).unwrap();
    };
    let mut i = moving();
    let w = run(&mut i, 240, 0.5, slow);
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(w[0].0, 2.5, "{w:?}");
    assert!(
        w[0].1.contains("held while the INS steps faster") && w[0].1.contains("t = 2 s"),
        "{w:?}"
    );
    let mut i = moving();
    let w = run(&mut i, 120, 1.0, slow);
    assert!(w.is_empty(), "{w:?}");
}
