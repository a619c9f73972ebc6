//! Bad input is rejected with an error naming the field and the value; the
//! core never panics on it.

mod common;
use common::*;
use drins::units::DEG;
use drins::{Scenario, SimConfig, Simulator, TruthSample};

fn msg<T: std::fmt::Debug>(r: drins::Result<T>) -> String {
    r.unwrap_err().to_string()
}

#[test]
fn non_finite_truth_is_rejected_by_name() {
    let mut sim = Simulator::new(&SimConfig::default(), &wuhan_at_rest()).unwrap();
    let good = TruthSample {
        t_s: 1.0,
        ..wuhan_at_rest()
    };
    let mut s = good;
    s.lat_rad = f64::NAN;
    let m = msg(sim.advance_to(&s));
    assert!(m.contains("truth.latitude") && m.contains("NaN"), "{m}");
    let mut s = good;
    s.euler.heading_rad = f64::INFINITY;
    let m = msg(sim.advance_to(&s));
    assert!(m.contains("truth.heading") && m.contains("inf"), "{m}");
    // The simulator is still usable after a rejected sample.
    sim.advance_to(&good).unwrap();
    assert!(sim.errors().radial_m.is_finite());
}

#[test]
fn latitude_out_of_range_is_rejected() {
    let mut s = wuhan_at_rest();
    s.lat_rad = 91.0 * DEG;
    let m = msg(Simulator::new(&SimConfig::default(), &s));
    assert!(m.contains("truth.latitude") && m.contains("91"), "{m}");
    let mut sim = Simulator::new(&SimConfig::default(), &wuhan_at_rest()).unwrap();
    let m = msg(sim.apply_fix(-95.0 * DEG, 0.0));
    assert!(m.contains("fix.latitude") && m.contains("-95"), "{m}");
}

#[test]
fn non_positive_imu_rate_is_rejected() {
    for rate in [0.0, -200.0, f64::NAN] {
        let c = SimConfig {
            imu_rate_hz: rate,
            ..SimConfig::default()
        };
        let m = msg(Simulator::new(&c, &wuhan_at_rest()));
        assert!(m.contains("imu_rate_hz"), "{m}");
    }
}

#[test]
fn unknown_scheme_and_field_are_named() {
    let m = msg(Scenario::from_toml(
        "[sim.turntable]\nscheme = \"dual_axis_32\"\n",
        "t.toml",
    ));
    assert!(m.contains("dual_axis_32"), "{m}");
    let m = msg(Scenario::from_toml("[sim.damping]\nzeta = 0.7\n", "t.toml"));
    assert!(m.contains("zeta"), "{m}");
    let m = msg(Scenario::from_json(
        "{\"sim\": {\"seed\": \"abc\"}}",
        "t.json",
    ));
    assert!(m.contains("abc") || m.contains("seed"), "{m}");
}

#[test]
fn time_going_backwards_is_a_sequence_error() {
    let mut sim = Simulator::new(&SimConfig::default(), &wuhan_at_rest()).unwrap();
    sim.advance_to(&TruthSample {
        t_s: 10.0,
        ..wuhan_at_rest()
    })
    .unwrap();
    let m = msg(sim.advance_to(&TruthSample {
        t_s: 5.0,
        ..wuhan_at_rest()
    }));
    assert!(m.contains("5") && m.contains("before"), "{m}");
    let m = msg(sim.run_ticks(10));
    assert!(m.contains("truth is known only up to"), "{m}");
}

#[test]
fn bad_fix_schedule_is_rejected() {
    let mut c = SimConfig::default();
    c.reset.method = drins::reset::ResetMethod::Tpr;
    c.reset.fix_times_h = vec![21.0, 17.0];
    let m = msg(Simulator::new(&c, &wuhan_at_rest()));
    assert!(
        m.contains("reset.fix_times_h[1]") && m.contains("17"),
        "{m}"
    );
    c.reset.fix_times_h = vec![17.0, 17.1];
    let m = msg(Simulator::new(&c, &wuhan_at_rest()));
    assert!(m.contains("sin ΩΔ"), "{m}");
}
