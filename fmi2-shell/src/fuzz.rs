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

/// An FMI 2.0 Co-Simulation instance of `M` through the shell's
/// fmi2Instantiate, without callbacks: what the models' C-level tests start
/// from (free it with fmi2FreeInstance).
pub fn instantiate_fmi2<M: Model>(name: &str) -> crate::types::Fmi2Component {
    use crate::types::{Fmi2CallbackFunctions, FMI2_CO_SIMULATION};
    use std::ffi::CString;
    let cb = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new(name).unwrap_or_default();
    let guid = CString::new(M::identity().guid()).unwrap_or_default();
    // SAFETY: valid strings and callbacks, read during the call only.
    unsafe {
        crate::fns::instantiate::<M>(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
        )
    }
}

/// The health rows of an FMI 2.0 instance of `M` (`status`,
/// `status.message`), each read alone through the shell's getters; None if
/// a getter did not return fmi2OK.
///
/// # Safety
/// `c` is a live instance of `M` from [`instantiate_fmi2`] (or fmi2Instantiate).
pub unsafe fn health_fmi2<M: Model>(c: crate::types::Fmi2Component) -> Option<(i32, String)> {
    use crate::types::{Fmi2Integer, Status};
    let vars = &M::identity().vars;
    let (s, m) = (
        vars.by_name("status")?.vr,
        vars.by_name("status.message")?.vr,
    );
    let mut level: Fmi2Integer = -1;
    let mut text: *const std::ffi::c_char = std::ptr::null();
    let a = crate::fns::get_values::<M, Fmi2Integer>(
        c,
        "fmi2GetInteger",
        "Integer",
        &s,
        1,
        &mut level,
        crate::fns::int_from,
    );
    let b = crate::fns::get_string::<M>(c, &m, 1, &mut text);
    (a == Status::Ok && b == Status::Ok && !text.is_null()).then(|| {
        // SAFETY: the shell's string, valid until the next call on `c`.
        let msg = std::ffi::CStr::from_ptr(text)
            .to_string_lossy()
            .into_owned();
        (level, msg)
    })
}
