//! Covariance analysis benchmark: the 72-h §4.3 stationary TPR scenario
//! (examples/stationary_tpr/scenario.toml), conventional and TPR, as it is
//! (white noise only) and with Table 1's random constants on (biases, scale
//! factors, misalignments, g-sensitivity: 30 constant states modulated by the
//! rotating table). See BENCHMARKS.md.
//!
//! `cargo bench --bench covariance [-- --repeat N]`: median wall time of N
//! runs (default 5) of each case, one method per run.

use drins::covariance::analyse;
use drins::reset::ResetMethod;
use drins::Scenario;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let repeat: usize = args
        .iter()
        .position(|a| a == "--repeat")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    let base = Scenario::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/stationary_tpr/scenario.toml"
    ))
    .expect("scenario");
    let mut table1 = base.clone();
    table1.sim.gyro = Default::default();
    table1.sim.accel = Default::default();
    table1.sim.gyro.arw_deg_per_sqrt_h = base.sim.gyro.arw_deg_per_sqrt_h;
    table1.sim.accel.vrw_ug_per_sqrt_hz = base.sim.accel.vrw_ug_per_sqrt_hz;
    for (name, s) in [("§4.3 as is", &base), ("§4.3 + Table 1 constants", &table1)] {
        for m in [ResetMethod::Conventional, ResetMethod::Tpr] {
            let mut times = Vec::new();
            let mut rows = 0;
            for _ in 0..repeat {
                let t = Instant::now();
                let r = analyse(s, &[m]).expect("analysis");
                times.push(t.elapsed().as_secs_f64());
                rows = r[0].1.len();
            }
            times.sort_by(|a, b| a.total_cmp(b));
            println!(
                "{name:<26} {:<13} {:.1} h, {rows} rows: median {:.4} s (min {:.4}, max {:.4}) of {repeat}",
                m.name(),
                s.run.duration_h,
                times[times.len() / 2],
                times[0],
                times[times.len() - 1]
            );
        }
    }
}
