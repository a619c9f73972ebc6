//! A seeded fuzz of FMU-state bytes, shared by the models' tests: byte
//! overwrites, bit flips, truncation and trailing bytes of a good state, each
//! read back through the one validated path
//! ([`Instance::snapshot_from_bytes`]); every state that is accepted is
//! restored into a fresh instance and handed to the caller's check (step it,
//! read its outputs).

use crate::fmu_state::MAGIC;
use crate::instance::Instance;
use crate::model::Model;
use crate::table::Type;
use drins::rng::SplitMix64;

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
