//! Shared helpers of the integration tests.
#![allow(dead_code)]

use drins::attitude::Euler;
use drins::truth::source::{RouteConfig, Stop, Swing, SwingAxis, TruthSource, TruthSourceConfig};
use drins::units::{DEG, HOUR_S};
use drins::{SimConfig, Simulator, TruthSample};

/// Wuhan, the start of the paper's runs (§4.3, §5).
pub const WUHAN_LAT_DEG: f64 = 30.3947;
pub const WUHAN_LON_DEG: f64 = 114.3494;

pub fn wuhan_at_rest() -> TruthSample {
    TruthSample::stationary(
        0.0,
        WUHAN_LAT_DEG * DEG,
        WUHAN_LON_DEG * DEG,
        0.0,
        Euler {
            roll_rad: 0.0,
            pitch_rad: 0.0,
            heading_rad: 0.0,
        },
    )
}

/// A stationary simulator at Wuhan with a locked turntable, no damping and no errors.
pub fn quiet_config(rate_hz: f64) -> SimConfig {
    let mut c = SimConfig::error_free();
    c.imu_rate_hz = rate_hz;
    c.turntable.scheme = drins::turntable::Scheme::None;
    c.damping.enabled = false;
    c
}

/// Runs a stationary simulator, calling `probe(sim)` every `every_s` seconds.
pub fn run_stationary(
    cfg: &SimConfig,
    hours: f64,
    every_s: f64,
    mut probe: impl FnMut(&Simulator),
) -> Simulator {
    let s0 = wuhan_at_rest();
    let mut sim = Simulator::new(cfg, &s0).unwrap();
    let n = (hours * HOUR_S / every_s).round() as u64;
    // One long segment: the truth is constant, so any sample spacing is exact.
    sim.set_target(&TruthSample {
        t_s: hours * HOUR_S + 1.0,
        ..s0
    })
    .unwrap();
    probe(&sim);
    for i in 1..=n {
        sim.run_until(i as f64 * every_s).unwrap();
        probe(&sim);
    }
    sim
}

/// A land route with turns, stops, accelerations and swings (≈ 20 km loop north of Wuhan).
pub fn moving_route() -> TruthSourceConfig {
    TruthSourceConfig::Route(RouteConfig {
        start_deg: [WUHAN_LAT_DEG, WUHAN_LON_DEG],
        waypoints_deg: vec![
            [30.45, 114.3494],
            [30.45, 114.42],
            [30.50, 114.40],
            [30.52, 114.30],
            [30.40, 114.30],
        ],
        height_m: 30.0,
        cruise_speed_mps: 15.0,
        accel_mps2: 1.0,
        lateral_accel_mps2: 2.0,
        initial_stop_s: 300.0,
        stops: vec![
            Stop {
                waypoint: 1,
                duration_s: 600.0,
            },
            Stop {
                waypoint: 3,
                duration_s: 300.0,
            },
        ],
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
            Swing {
                axis: SwingAxis::Heave,
                amplitude: 0.05,
                period_s: 2.5,
                phase_deg: 0.0,
            },
        ],
        swings_scale_with_speed: true,
    })
}

/// Drives `sim` along `source` at a communication step, calling `probe` at each step.
pub fn drive(
    sim: &mut Simulator,
    source: &TruthSource,
    hours: f64,
    comm_s: f64,
    mut probe: impl FnMut(&Simulator),
) {
    let n = (hours * HOUR_S / comm_s).round() as u64;
    for i in 1..=n {
        sim.advance_to(&source.sample(i as f64 * comm_s)).unwrap();
        probe(sim);
    }
}
/// A moving system with every noise effect on: the Wuhan–Kaifeng route's
/// first 1.5 h, Table 1 sensors with scale factors, misalignments and
/// Gauss–Markov terms, damping with a noisy log and height reference,
/// encoder noise, two TPR fixes with noise, at `rate_hz`.
pub fn moving_noisy_scenario(rate_hz: f64) -> drins::Scenario {
    drins::Scenario::from_toml(
        &format!(
            r#"
[run]
duration_h = 1.5
comm_step_s = 1.0
output_interval_s = 30.0
[truth]
kind = "wuhan_kaifeng"
duration_h = 1.5
seed = 3
[sim]
imu_rate_hz = {rate_hz}
[sim.gyro]
gm_sigma_deg_per_h = 0.003
gm_tau_s = 600.0
[sim.accel]
gm_sigma_ug = 30.0
gm_tau_s = 900.0
[sim.turntable]
scheme = "dual_axis_16"
encoder_noise_arcsec = 2.0
[sim.damping]
height_noise_m = 0.5
[sim.damping.log]
noise_mps = 0.02
scale_factor_ppm = 300.0
[sim.reset]
method = "tpr"
fix_times_h = [0.5, 1.2]
fix_noise_m = 3.0
"#
        ),
        "moving batch",
    )
    .unwrap()
}
