//! The Monte Carlo runner: the statistics of a campaign do not depend on the
//! number of threads nor on sharding (bit for bit), on a 2-h version of the
//! §4.3 stationary TPR scenario at 20 Hz with fixes at 0.5 h and 1.5 h
//! (Δ = 1 h, sin ΩΔ ≈ 0.26 ≥ 0.1).

mod common;
use common::moving_noisy_scenario;
use drins::metrics::TprMetricsBuilder;
use drins::montecarlo::{quantile, run_seeds, shard_seeds};
use drins::reset::ResetMethod;
use drins::runner::run;
use drins::units::ARCMIN;
use drins::{Scenario, Simulator};

const BASE_SEED: u64 = 11;
const COUNT: u64 = 6;

fn scenario() -> Scenario {
    let mut s = Scenario::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/stationary_tpr_4_3.toml"
    ))
    .unwrap();
    s.run.duration_h = 2.0;
    s.sim.imu_rate_hz = 20.0;
    s.sim.reset.method = ResetMethod::Tpr;
    s.sim.reset.fix_times_h = vec![0.5, 1.5];
    s.sim.reset.fix_noise_m = 5.0;
    s
}

/// Per-seed metrics of [`drins::metrics`]: |φ_U| just after t₂, max radial
/// after t₂, the TPR estimate, final φ_U (as bits, so the comparison is exact).
fn metrics(base: &Scenario, seed: u64) -> [u64; 4] {
    let mut s = base.clone();
    s.sim.seed = seed;
    let mut m = TprMetricsBuilder::for_fix_times(&s.sim.reset.fix_times_h, &[]).unwrap();
    let (sim, summary) = run(&s, |sim: &Simulator| m.observe(sim), |_| {}).unwrap();
    let m = m.finish(&sim);
    assert_eq!(m.resets, 2);
    let est = m.estimate_rad.expect("TPR estimate") / ARCMIN;
    [
        (m.phi_up_after_t2_rad.abs() / ARCMIN).to_bits(),
        m.max_radial_to_end_m.to_bits(),
        est.to_bits(),
        summary.final_phi_up_arcmin.to_bits(),
    ]
}

fn stats(v: &[[u64; 4]]) -> Vec<u64> {
    (0..4)
        .flat_map(|i| {
            let col: Vec<f64> = v.iter().map(|m| f64::from_bits(m[i])).collect();
            [quantile(&col, 0.5).to_bits(), quantile(&col, 0.9).to_bits()]
        })
        .collect()
}

#[test]
fn statistics_do_not_depend_on_threads_or_shards() {
    let base = scenario();
    let seeds = shard_seeds(BASE_SEED, COUNT, 0, 1);
    assert_eq!(seeds, (BASE_SEED..BASE_SEED + COUNT).collect::<Vec<_>>());
    let one = run_seeds(&seeds, 1, |s| metrics(&base, s));
    let two = run_seeds(&seeds, 2, |s| metrics(&base, s));
    assert_eq!(one, two, "per-seed metrics, 1 vs 2 threads");
    assert_eq!(stats(&one), stats(&two));

    // The seeds really differ (the noise is seeded), so the comparison is not vacuous.
    assert!(
        one.windows(2).all(|w| w[0] != w[1]),
        "distinct seeds gave identical runs"
    );
    for m in &one {
        assert!(m.iter().all(|b| f64::from_bits(*b).is_finite()));
    }

    // Sharded 0/3, 1/3, 2/3 (run with 2, 1, 2 threads) merged by seed = unsharded.
    let mut merged: Vec<(u64, [u64; 4])> = Vec::new();
    for (i, threads) in [(0u64, 2usize), (1, 1), (2, 2)] {
        let part = shard_seeds(BASE_SEED, COUNT, i, 3);
        let r = run_seeds(&part, threads, |s| metrics(&base, s));
        merged.extend(part.into_iter().zip(r));
    }
    merged.sort_by_key(|(s, _)| *s);
    assert_eq!(merged.iter().map(|(s, _)| *s).collect::<Vec<_>>(), seeds);
    let merged: Vec<[u64; 4]> = merged.into_iter().map(|(_, m)| m).collect();
    assert_eq!(merged, one, "sharded and merged vs unsharded");
    assert_eq!(stats(&merged), stats(&one));
}

#[test]
fn runs_advanced_together_end_as_they_do_one_by_one_bit_for_bit() {
    use drins::runner::run_together;
    let sc = moving_noisy_scenario(20.0);
    // Seeds, reset methods, sensor grades and fix times that share the truth.
    let mut scenarios = Vec::new();
    for (seed, method, arw, fixes) in [
        (5u64, ResetMethod::Tpr, 7e-4, [0.5, 1.2]),
        (6, ResetMethod::Tpr, 7e-4, [0.5, 1.2]),
        (5, ResetMethod::Conventional, 7e-4, [0.5, 1.2]),
        (7, ResetMethod::Kalman, 3e-3, [0.5, 1.2]),
        (8, ResetMethod::TprLs, 7e-4, [0.5, 1.2]),
        (9, ResetMethod::Tpr, 7e-4, [0.3, 1.0]),
    ] {
        let mut s = sc.clone();
        s.sim.seed = seed;
        s.sim.reset.method = method;
        s.sim.gyro.arw_deg_per_sqrt_h = arw;
        s.sim.reset.fix_times_h = fixes.to_vec();
        scenarios.push(s);
    }
    let mut together_records: Vec<Vec<Vec<u8>>> = vec![Vec::new(); scenarios.len()];
    let done = run_together(&scenarios, |k, sim| {
        together_records[k].push(sim.to_bytes())
    })
    .unwrap();
    assert_eq!(done.len(), scenarios.len());
    for (k, s) in scenarios.iter().enumerate() {
        let mut records = Vec::new();
        let (sim, summary) =
            run(s, |sim: &Simulator| records.push(sim.to_bytes()), |_| {}).unwrap();
        assert_eq!(sim.reset_state().count, 2, "both fixes taken");
        // The whole serialized state at every record point and at the end.
        assert_eq!(records.len(), together_records[k].len());
        for (i, (a, b)) in records.iter().zip(&together_records[k]).enumerate() {
            assert!(a == b, "run {k}: state differs at record {i}");
        }
        assert!(
            sim.to_bytes() == done[k].0.to_bytes(),
            "run {k}: final state"
        );
        assert_eq!(format!("{summary:?}"), format!("{:?}", done[k].1));
    }
    // Different seeds and methods really are different runs.
    assert_ne!(done[0].1.final_radial_m, done[1].1.final_radial_m);
    assert_ne!(done[0].1.final_radial_m, done[2].1.final_radial_m);
    // A scenario with another truth cannot join; run_scenarios then runs the
    // batch one by one with the same results.
    let mut other = scenarios[1].clone();
    other.run.output_interval_s = 60.0;
    let err = run_together(&[scenarios[0].clone(), other.clone()], |_, _| {}).unwrap_err();
    assert!(err.to_string().contains("same [truth] and [run]"), "{err}");
    let mixed =
        drins::montecarlo::run_scenarios(&[scenarios[0].clone(), other], 1, |_| (), |_, _| {});
    assert!(mixed[0].as_ref().unwrap().0.to_bytes() == done[0].0.to_bytes());
}

/// A batch is one truth: simulators that would need another one (another
/// IMU rate or turntable) are refused when it is built, by field.
#[test]
fn a_batch_refuses_simulators_that_need_another_truth() {
    use drins::sim::Batch;
    let sc = moving_noisy_scenario(20.0);
    let source = drins::truth::source::TruthSource::new(&sc.truth).unwrap();
    let s0 = source.try_sample(0.0).unwrap();
    let mut faster = sc.sim.clone();
    faster.imu_rate_hz = 50.0;
    let mut slower_table = sc.sim.clone();
    slower_table.turntable.rate_deg_per_s *= 0.5;
    let mut other_seed = sc.sim.clone();
    other_seed.seed += 1;
    for (other, field) in [(faster, "imu_rate_hz"), (slower_table, "turntable")] {
        let err = Batch::new([&sc.sim, &other_seed, &other], &s0)
            .unwrap_err()
            .to_string();
        assert!(err.contains(field) && err.contains("simulator 2"), "{err}");
    }
    let mut b = Batch::new([&sc.sim, &other_seed], &s0).unwrap();
    b.advance_to(&source.try_sample(1.0).unwrap()).unwrap();
    assert_eq!((b.len(), b.tick()), (2, 20));
    assert!(Batch::new(std::iter::empty(), &s0).is_err());
}
