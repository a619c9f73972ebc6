//! A seeded fuzz of FMU-state bytes, shared by the models' tests: byte
//! overwrites, bit flips, truncation and trailing bytes of a good state, each
//! read back through the one validated path
//! ([`Instance::snapshot_from_bytes`]); every state that is accepted is
//! restored into a fresh instance and handed to the caller's check (step it,
//! read its outputs). And what the randomized call-sequence tests of both
//! versions share: the awkward values ([`value`]) and the budget ([`Budget`]).

use crate::fmu_state::MAGIC;
use crate::instance::Instance;
use crate::model::Model;
use crate::table::Type;
use drins::rng::SplitMix64;

/// A value of typical size, or one of the awkward ones (NaN, ±inf, ±1e300,
/// 0, 1e-300, the negated typical value).
pub fn value(r: &mut SplitMix64, typical: f64) -> f64 {
    match r.below(12) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e300,
        4 => -1e300,
        5 => 0.0,
        6 => 1e-300,
        7 => -typical,
        _ => typical * (0.5 + r.unit()),
    }
}

/// The budget of a randomized call-sequence test: `RANDOM_CALLS_BUDGET_S`
/// seconds in total (default 8), `RANDOM_CALLS_SEEDS` seeds (default 4),
/// at most `RANDOM_CALLS_PER_SEED` calls per seed (default 20 000).
#[derive(Debug, Clone, Copy)]
pub struct Budget {
    pub per_seed: std::time::Duration,
    pub seeds: u64,
    pub max_calls: u64,
}

impl Budget {
    pub fn from_env() -> Self {
        fn var<T: std::str::FromStr>(name: &str, default: T) -> T {
            std::env::var(name)
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(default)
        }
        let seeds: u64 = var("RANDOM_CALLS_SEEDS", 4);
        Budget {
            per_seed: std::time::Duration::from_secs_f64(
                var("RANDOM_CALLS_BUDGET_S", 8.0) / seeds.max(1) as f64,
            ),
            seeds,
            max_calls: var("RANDOM_CALLS_PER_SEED", 20_000),
        }
    }
}

/// What the fuzz did.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Counts {
    pub rejected: u64,
    pub accepted: u64,
}

/// One corrupted copy of `good`: 1-8 overwritten bytes (mostly after the
/// header, where the decoder has to catch them), a flipped bit, a truncation
/// or 1-16 trailing bytes.
pub fn corrupt(good: &[u8], r: &mut SplitMix64) -> Vec<u8> {
    let mut b = good.to_vec();
    let n = b.len() as u64;
    // The header: magic, two versions, a 38-character GUID.
    let body = (MAGIC.len() + 8 + 38).min(b.len()) as u64;
    let at = |r: &mut SplitMix64| {
        if r.below(4) == 0 || body >= n {
            r.below(n) as usize
        } else {
            (body + r.below(n - body)) as usize
        }
    };
    match r.below(4) {
        0 => {
            for _ in 0..1 + r.below(8) {
                let i = at(r);
                b[i] = r.next_u64() as u8;
            }
        }
        1 => {
            let i = at(r);
            b[i] ^= 1 << r.below(8);
        }
        2 => b.truncate(r.below(n) as usize),
        _ => b.extend((0..1 + r.below(16)).map(|_| r.next_u64() as u8)),
    }
    b
}

/// `trials` corrupted copies of `good` (a state of `inst`'s model) read back
/// by `inst`; each accepted one is restored into a new instance like `inst`
/// ([`Instance::fresh`]: its resource directory, version and clocks) and
/// passed to `check`.
pub fn states<M: Model>(
    inst: &Instance<M>,
    good: &[u8],
    seed: u64,
    trials: u64,
    mut check: impl FnMut(&mut Instance<M>),
) -> Counts {
    let mut r = SplitMix64(seed);
    let mut counts = Counts::default();
    for _ in 0..trials {
        let b = corrupt(good, &mut r);
        match inst.snapshot_from_bytes(&b) {
            Err(_) => counts.rejected += 1,
            Ok(s) => {
                counts.accepted += 1;
                let mut fresh = inst.fresh();
                fresh.restore(&s);
                check(&mut fresh);
            }
        }
    }
    counts
}

/// The first numeric variable of the table whose value is not finite (name,
/// value), or the error of reading it.
pub fn first_non_finite<M: Model>(
    inst: &Instance<M>,
) -> Option<(&'static str, Result<f64, String>)> {
    M::identity()
        .vars
        .0
        .iter()
        .filter(|v| v.ty != Type::String)
        .map(|v| (v.name, inst.get(v.vr, v.ty.family())))
        .find(|(_, x)| !matches!(x, Ok(x) if x.is_finite()))
}

/// The lengths of the truncations of `good` (every `stride`-th) and of its
/// extensions by 1-16 trailing bytes that `inst` accepts (none should be).
pub fn truncated_or_extended_accepted<M: Model>(
    inst: &Instance<M>,
    good: &[u8],
    stride: usize,
) -> Vec<usize> {
    let extended = (1..=16).map(|n| [good, &vec![0; n]].concat());
    (0..good.len())
        .step_by(stride.max(1))
        .map(|n| good[..n].to_vec())
        .chain(extended)
        .filter(|b| inst.snapshot_from_bytes(b).is_ok())
        .map(|b| b.len())
        .collect()
}
