//! Monte Carlo campaigns: many runs of one scenario with seeds base+0..N−1,
//! in parallel (rayon). Results are collected in seed order, so statistics do
//! not depend on the number of threads; `--shard i/N` runs a slice of seeds;
//! [`for_each_run`] streams them chunk by chunk in bounded memory.

use crate::error::Result;
use crate::runner::{self, Summary};
use crate::scenario::Scenario;
use crate::sim::Simulator;
use rayon::prelude::*;

/// Runs `f(seed)` for `seeds` in parallel on `threads` threads (0 = all
/// cores, at most [`MAX_THREADS`](crate::limits::MAX_THREADS)) and returns
/// the results in seed order. If the system cannot start the threads, the
/// seeds run on the calling thread (same results: they do not depend on the
/// number of threads).
pub fn run_seeds<T: Send>(
    seeds: &[u64],
    threads: usize,
    f: impl Fn(u64) -> T + Sync + Send,
) -> Vec<T> {
    match rayon::ThreadPoolBuilder::new()
        .num_threads(threads.min(crate::limits::MAX_THREADS))
        .build()
    {
        Ok(pool) => pool.install(|| seeds.par_iter().map(|s| f(*s)).collect()),
        Err(_) => seeds.iter().map(|s| f(*s)).collect(),
    }
}

/// Most runs advanced together in one batch of [`run_batches`]: the shared
/// truth half of a tick (≈ 1200 instructions) spread thin over the INS halves
/// (≈ 950 each), while a batch's simulators (a few kB each) stay in the
/// core's second-level cache. On the pipeline bench 8 seeds gave 12.1–12.3 M
/// samples/s per core and 32 gave 13.4–14.0 M (BENCHMARKS.md).
pub const MAX_BATCH: usize = 32;

/// Runs `f(batch)` for `items` cut into consecutive batches of at most
/// [`MAX_BATCH`], as many batches as it takes rounded up to a multiple of the
/// number of threads and all of nearly the same size (so the threads finish
/// together), the batches in parallel on `threads` threads as [`run_seeds`]
/// does; `f` returns one result per item of its batch. Results in item order.
pub fn run_batches<I: Sync, T: Send>(
    items: &[I],
    threads: usize,
    f: impl Fn(&[I]) -> Vec<T> + Sync + Send,
) -> Vec<T> {
    let workers = workers(threads);
    let batches = items.len().div_ceil(MAX_BATCH).div_ceil(workers) * workers;
    let size = items.len().div_ceil(batches.max(1)).max(1);
    let batches: Vec<&[I]> = items.chunks(size).collect();
    let ranks: Vec<u64> = (0..batches.len() as u64).collect();
    run_seeds(&ranks, threads, |i| f(batches[i as usize]))
        .into_iter()
        .flatten()
        .collect()
}

/// The worker threads `threads` stands for (0 = all cores).
fn workers(threads: usize) -> usize {
    match threads {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        t => t.min(crate::limits::MAX_THREADS),
    }
}

/// Runs [`for_each_run`] holds at once per worker thread: four full
/// batches, so the threads stay busy while a chunk's results are written.
pub const STREAM_RUNS_PER_THREAD: usize = 4 * MAX_BATCH;

/// [`run_scenario`] in consecutive chunks of seeds of
/// [`STREAM_RUNS_PER_THREAD`] per worker thread, each chunk's results handed
/// to `each(seed, result)` in seed order before the next chunk runs: memory
/// holds one chunk's final simulators (a few kB each), not the campaign's,
/// so a campaign of any length runs in the same memory. The results are
/// those of [`run_scenario`], bit for bit (they do not depend on how the
/// seeds are batched). Stops at the first error `each` returns.
pub fn for_each_run<O: Send, E>(
    scenario: &Scenario,
    seeds: impl IntoIterator<Item = u64>,
    threads: usize,
    observer: impl Fn(u64) -> O + Sync + Send,
    observe: impl Fn(&mut O, &Simulator) + Sync + Send,
    mut each: impl FnMut(u64, Result<ScenarioRun<O>>) -> std::result::Result<(), E>,
) -> std::result::Result<(), E> {
    let chunk = (workers(threads) * STREAM_RUNS_PER_THREAD).max(1);
    let mut seeds = seeds.into_iter();
    loop {
        let part: Vec<u64> = seeds.by_ref().take(chunk).collect();
        if part.is_empty() {
            return Ok(());
        }
        let runs = run_scenario(scenario, &part, threads, &observer, &observe);
        for (&seed, r) in part.iter().zip(runs) {
            each(seed, r)?;
        }
    }
}

/// One run of [`run_scenarios`]: the final simulator, the summary and the
/// run's observer.
pub type ScenarioRun<O> = (Simulator, Summary, O);

/// Runs every scenario as [`runner::run`] does, consecutive ones in batches
/// whose simulators advance together ([`runner::run_together`]: the truth
/// half of every tick computed once per batch, so scenarios that share the
/// truth — seeds and methods of one campaign — should be neighbours), the
/// batches on `threads` threads ([`run_batches`]). Each run gets its own
/// observer `observer(k)` (k: index into `scenarios`), called as
/// `observe(&mut o, sim)` where [`runner::run`] calls `on_record`. Results
/// in order, each the one [`runner::run`] gives for that scenario, bit for
/// bit. A batch that cannot run together (scenarios that do not share the
/// truth, or an error in one run) is run one by one, so each scenario gets
/// its own result or error.
pub fn run_scenarios<O: Send>(
    scenarios: &[Scenario],
    threads: usize,
    observer: impl Fn(usize) -> O + Sync + Send,
    observe: impl Fn(&mut O, &Simulator) + Sync + Send,
) -> Vec<Result<ScenarioRun<O>>> {
    let index: Vec<usize> = (0..scenarios.len()).collect();
    run_batches(&index, threads, |batch| {
        // Batches are consecutive indices: the batch's scenarios are a slice.
        let group = &scenarios[batch[0]..batch[0] + batch.len()];
        let mut obs: Vec<O> = batch.iter().map(|&k| observer(k)).collect();
        match runner::run_together(group, |j, sim| observe(&mut obs[j], sim)) {
            Ok(done) => done
                .into_iter()
                .zip(obs)
                .map(|((sim, s), o)| Ok((sim, s, o)))
                .collect(),
            Err(_) => batch
                .iter()
                .map(|&k| {
                    let mut o = observer(k);
                    let (sim, s) = runner::run(&scenarios[k], |sim| observe(&mut o, sim), |_| {})?;
                    Ok((sim, s, o))
                })
                .collect(),
        }
    })
}

/// [`run_scenarios`] for one scenario and many seeds (its `sim.seed`
/// replaced); `observer(seed)` makes each run's observer.
pub fn run_scenario<O: Send>(
    scenario: &Scenario,
    seeds: &[u64],
    threads: usize,
    observer: impl Fn(u64) -> O + Sync + Send,
    observe: impl Fn(&mut O, &Simulator) + Sync + Send,
) -> Vec<Result<ScenarioRun<O>>> {
    let scenarios: Vec<Scenario> = seeds
        .iter()
        .map(|&seed| {
            let mut s = scenario.clone();
            s.sim.seed = seed;
            s
        })
        .collect();
    run_scenarios(&scenarios, threads, |k| observer(seeds[k]), observe)
}

/// Median and quantiles of a sample (linear interpolation between order statistics).
pub fn quantile(values: &[f64], q: f64) -> f64 {
    // One exact-size copy (a filtered collect grows by doubling: 3x the
    // sample at the peak of a 10⁶-run campaign).
    let mut v = values.to_vec();
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let pos = q.clamp(0.0, 1.0) * (v.len() - 1) as f64;
    let i = pos.floor() as usize;
    let j = (i + 1).min(v.len() - 1);
    v[i] + (pos - i as f64) * (v[j] - v[i])
}

/// The seeds of shard `i` of `n` (0-based) out of `base..base+count`.
pub fn shard_seeds(base: u64, count: u64, shard: u64, shards: u64) -> Vec<u64> {
    shard_seed_iter(base, count, shard, shards).collect()
}

/// [`shard_seeds`] one by one (a campaign of 10⁷ seeds need not hold them).
pub fn shard_seed_iter(
    base: u64,
    count: u64,
    shard: u64,
    shards: u64,
) -> impl Iterator<Item = u64> {
    (0..count)
        .filter(move |k| k % shards == shard)
        .map(move |k| base + k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles() {
        let v = [3.0, 1.0, 2.0, 4.0];
        assert_eq!(quantile(&v, 0.5), 2.5);
        assert_eq!(quantile(&v, 1.0), 4.0);
        assert_eq!(quantile(&v, 0.0), 1.0);
    }

    #[test]
    fn results_do_not_depend_on_threads() {
        let seeds: Vec<u64> = (0..64).collect();
        let f = |s: u64| (s as f64).sqrt() * 3.0;
        assert_eq!(run_seeds(&seeds, 1, f), run_seeds(&seeds, 2, f));
    }

    /// M1: the results are handed over chunk by chunk, in seed order and
    /// equal to run_scenario's, while later runs have not started (all
    /// runs' simulators were held to the end: 8.4 kB per run).
    #[test]
    fn for_each_run_streams_in_seed_order_in_bounded_chunks() {
        use std::sync::atomic::{AtomicUsize, Ordering};
        let scenario = Scenario::from_toml(
            "[run]\nduration_h = 0.0005\n[sim]\nimu_rate_hz = 10.0\n",
            "t.toml",
        )
        .unwrap();
        let seeds: Vec<u64> = (1..=600).collect();
        let started = AtomicUsize::new(0);
        let chunk = 2 * STREAM_RUNS_PER_THREAD;
        let mut got = Vec::new();
        for_each_run(
            &scenario,
            seeds.iter().copied(),
            2,
            |_| started.fetch_add(1, Ordering::SeqCst),
            |_, _| {},
            |seed, r| {
                let done = got.len() / chunk + 1;
                assert!(
                    started.load(Ordering::SeqCst) <= done * chunk,
                    "seed {seed}"
                );
                let (sim, s, _) = r.map_err(|e| e.to_string())?;
                got.push((seed, s.max_radial_m.to_bits(), sim.to_bytes()));
                Ok::<(), String>(())
            },
        )
        .unwrap();
        let all = run_scenario(&scenario, &seeds, 2, |_| (), |_, _| {});
        assert_eq!(got.len(), seeds.len());
        for ((seed, radial, bytes), (k, r)) in got.iter().zip(all.into_iter().enumerate()) {
            let (sim, s, _) = r.unwrap();
            assert_eq!(*seed, seeds[k]);
            assert_eq!(*radial, s.max_radial_m.to_bits());
            assert!(*bytes == sim.to_bytes(), "seed {seed}");
        }
    }

    #[test]
    fn shards_partition_the_seeds() {
        let mut all: Vec<u64> = (0..3).flat_map(|i| shard_seeds(100, 10, i, 3)).collect();
        all.sort();
        assert_eq!(all, (100..110).collect::<Vec<_>>());
    }
}
