//! Determinism: one seed replays a run bit for bit; a cloned or serialized
//! simulator continues bit-identically (rapier-style snapshot tests).

mod common;
use common::*;
use drins::truth::source::TruthSource;
use drins::{SimConfig, Simulator};

fn noisy_config(seed: u64) -> SimConfig {
    let mut c = SimConfig {
        seed,
        ..SimConfig::default()
    };
    c.gyro.gm_sigma_deg_per_h = 0.002; // exercise every random stream
    c.damping.log.noise_mps = 0.01;
    c.reset.method = drins::reset::ResetMethod::Tpr;
    c.reset.fix_times_h = vec![0.05, 0.48]; // Δ = 0.43 h: |sin ΩΔ| = 0.11
    c.reset.fix_noise_m = 3.0;
    c
}

fn run_for(sim: &mut Simulator, source: &TruthSource, from_s: u64, to_s: u64) {
    for t in from_s + 1..=to_s {
        sim.advance_to(&source.sample(t as f64)).unwrap();
    }
}

#[test]
fn same_seed_same_bits_and_snapshots_continue_identically() {
    let source = TruthSource::new(&moving_route()).unwrap();
    let mut a = Simulator::new(&noisy_config(7), &source.sample(0.0)).unwrap();
    let mut b = Simulator::new(&noisy_config(7), &source.sample(0.0)).unwrap();
    run_for(&mut a, &source, 0, 900);
    run_for(&mut b, &source, 0, 900);
    assert_eq!(a.to_bytes(), b.to_bytes());
    // Snapshot at 15 min: clone and serialize, continue all three to 30 min.
    let mut c = a.clone();
    let mut d = Simulator::from_bytes(&a.to_bytes()).unwrap();
    run_for(&mut a, &source, 900, 1800);
    run_for(&mut c, &source, 900, 1800);
    run_for(&mut d, &source, 900, 1800);
    assert_eq!(a.reset_state().count, 2, "both fixes happened");
    let bytes = a.to_bytes();
    assert_eq!(bytes, c.to_bytes());
    assert_eq!(bytes, d.to_bytes());
    assert_eq!(a.errors(), d.errors());
    // Negative control: another seed differs.
    let mut e = Simulator::new(&noisy_config(8), &source.sample(0.0)).unwrap();
    run_for(&mut e, &source, 0, 1800);
    assert_ne!(e.errors(), a.errors());
}

#[test]
fn reading_outputs_does_not_perturb_the_run() {
    let source = TruthSource::new(&moving_route()).unwrap();
    let mut a = Simulator::new(&noisy_config(3), &source.sample(0.0)).unwrap();
    let mut b = a.clone();
    for t in 1..=600 {
        a.advance_to(&source.sample(t as f64)).unwrap();
        let _ = (a.errors(), a.nav(), a.gimbals_measured());
    }
    run_for(&mut b, &source, 0, 600);
    assert_eq!(a.to_bytes(), b.to_bytes());
}

#[test]
fn corrupt_state_bytes_are_rejected() {
    let s = Simulator::new(&SimConfig::default(), &wuhan_at_rest()).unwrap();
    let bytes = s.to_bytes();
    assert!(Simulator::from_bytes(&bytes[..bytes.len() / 2]).is_err());
    assert!(Simulator::from_bytes(b"not a state")
        .unwrap_err()
        .to_string()
        .contains("magic"));
}

/// `drins run --threads 2`: the truth halves of the ticks run ahead on a
/// second thread, on a copy of the simulator. On a moving route with every
/// noise effect and two TPR fixes (`moving_noisy_scenario`), at 200 Hz (Earth terms held over 10 ticks)
/// and 20 Hz (every tick), the whole simulator state at every record point
/// and at the end, and the summary, are those of the one-thread run.
#[test]
fn truth_ahead_on_a_second_thread_replays_the_run_bit_for_bit() {
    for rate in [200.0, 20.0] {
        let sc = moving_noisy_scenario(rate);
        let states = |threads: usize| {
            let mut records = Vec::new();
            let (sim, summary) =
                drins::runner::run_threads(&sc, threads, |s| records.push(s.to_bytes()), |_| {})
                    .unwrap();
            (
                records,
                sim.to_bytes(),
                serde_json::to_string(&summary).unwrap(),
            )
        };
        let (one, two) = (states(1), states(2));
        assert_eq!(one.0.len(), 181, "{rate} Hz: records");
        assert!(one.0 == two.0, "{rate} Hz: a record differs");
        assert!(one.1 == two.1, "{rate} Hz: the final state differs");
        assert_eq!(one.2, two.2, "{rate} Hz: summary");
        assert!(one.2.contains("\"resets\":2"), "{}", one.2);
    }
}
