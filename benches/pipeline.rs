//! Whole-pipeline benchmark: truth → ideal IMU → turntable → sensor errors →
//! mechanization with damping, on a moving, swinging vehicle with the
//! 16-position table rotating and Table 1 sensors.
//!
//! `cargo bench --bench pipeline [-- --hours H --repeat N]` — prints the
//! median IMU samples per second of N runs (see BENCHMARKS.md).

use drins::truth::source::{RouteConfig, Stop, Swing, SwingAxis, TruthSource, TruthSourceConfig};
use drins::units::HOUR_S;
use drins::{SimConfig, Simulator};
use std::time::Instant;

fn route() -> TruthSourceConfig {
    let base = vec![[30.45, 114.3494], [30.45, 114.42], [30.50, 114.40], [30.52, 114.30], [30.40, 114.30]];
    let mut wp = Vec::new();
    for _ in 0..40 {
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
        stops: vec![Stop { waypoint: 1, duration_s: 300.0 }],
        grade_amplitude_m: 5.0,
        grade_wavelength_m: 4000.0,
        swings: vec![
            Swing { axis: SwingAxis::Roll, amplitude: 1.5, period_s: 4.0, phase_deg: 0.0 },
            Swing { axis: SwingAxis::Pitch, amplitude: 0.8, period_s: 7.0, phase_deg: 30.0 },
        ],
        swings_scale_with_speed: true,
    })
}

fn arg(name: &str, default: f64) -> f64 {
    let a: Vec<String> = std::env::args().collect();
    a.iter().position(|x| x == name).and_then(|i| a.get(i + 1)).and_then(|v| v.parse().ok()).unwrap_or(default)
}

fn main() {
    let hours = arg("--hours", 1.0);
    let repeat = arg("--repeat", 5.0) as usize;
    let source = TruthSource::new(&route()).expect("route");
    let cfg = SimConfig::default();
    let comm_s = 1.0;
    let steps = (hours * HOUR_S / comm_s).round() as u64;
    // Pre-sample the truth so the figure is the simulator's, not the route generator's.
    let samples: Vec<_> = (0..=steps).map(|i| source.sample(i as f64 * comm_s)).collect();
    let mut rates = Vec::new();
    for r in 0..repeat {
        let mut sim = Simulator::new(&cfg, &samples[0]).expect("sim");
        let t0 = Instant::now();
        for s in &samples[1..] {
            sim.advance_to(s).expect("step");
        }
        let dt = t0.elapsed().as_secs_f64();
        let rate = sim.tick() as f64 / dt;
        eprintln!("run {r}: {} ticks in {dt:.3} s = {:.3} M samples/s (radial error {:.1} m)", sim.tick(), rate / 1e6, sim.errors().radial_m);
        rates.push(rate);
    }
    rates.sort_by(|a, b| a.total_cmp(b));
    println!("pipeline: {hours} h moving run at 200 Hz, median of {repeat}: {:.3} M IMU samples/s per core", rates[rates.len() / 2] / 1e6);
}
