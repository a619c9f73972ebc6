//! Randomized FMI call sequences on the FMU in-process (seeded, time-bounded):
//! wrong states, NULL arrays, NaN/inf/huge values, random value references,
//! state save/restore/serialize with corrupted bytes. Checked: no panic
//! escapes (never fmi2Fatal), every call returns, a call its state mask
//! forbids returns fmi2Error and leaves the state, a failing allowed call
//! moves to Error, and the FMU's state equals the state machine's.
//!
//! Budget: `RANDOM_CALLS_BUDGET_S` seconds in total (default 8) or
//! `RANDOM_CALLS_PER_SEED` calls per seed (default 20 000); seeds 1..=4
//! (`RANDOM_CALLS_SEEDS`).

use drins_fmi2_shell::{mask, FmiState};
use drins_fmu::types::*;
use drins_fmu::{vars, xml, DualAxisIns};

/// The component behind an fmi2Component handle.
type Component = drins_fmi2_shell::Component<DualAxisIns>;

// The 34 entry points exactly as the packaged FMU exports them (the library
// is linked without its `fmi-exports` feature, so there is one copy).
drins_fmi2_shell::export_fmi2!(DualAxisIns);
use fmi2_exports::*;
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::time::{Duration, Instant};

use drins::rng::SplitMix64;
use drins_fmi2_shell::fuzz::{value, Budget};

fn state_of(c: Fmi2Component) -> FmiState {
    // SAFETY: `c` is a live component from fmi2Instantiate.
    unsafe { (*(c as *mut Component)).inst.state() }
}

fn run_seed(seed: u64, budget: Duration, max_calls: u64) -> (u64, [u64; 6]) {
    let mut r = SplitMix64(seed);
    let cb = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    };
    let name = CString::new("fuzz").unwrap();
    let guid = CString::new(xml::guid()).unwrap();
    // SAFETY: valid strings and callbacks.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    let vrs: Vec<u32> = vars::VARS.iter().map(|v| v.vr).collect();
    let mut saved: Vec<(Fmi2FmuState, FmiState)> = Vec::new();
    let mut t = 0.0f64;
    let mut counts = [0u64; 6];
    let start = Instant::now();
    let mut calls = 0u64;
    while calls < max_calls && start.elapsed() < budget {
        calls += 1;
        let before = state_of(c);
        let allowed = |m: u32| before as u32 & m != 0;
        let op = match r.below(16) {
            13 if saved.is_empty() => 99,
            15 if r.below(4) != 0 => 99,
            o => o,
        };
        let vr = if r.below(8) == 0 {
            r.next_u64() as u32
        } else {
            vrs[r.below(vrs.len() as u64) as usize]
        };
        let typical = [30.0, 114.0, 25.0, 5.0, 1.0, 0.1][r.below(6) as usize];
        let null_array = r.below(20) == 0;
        // SAFETY: every pointer passed is valid for the count given, or NULL
        // with a count the FMU must reject.
        let (status, m) = unsafe {
            match op {
                0 => (
                    fmi2SetupExperiment(c, 0, 0.0, 0.0, r.below(2) as i32, value(&mut r, 100.0)),
                    mask::SETUP_EXPERIMENT,
                ),
                1 => (fmi2EnterInitializationMode(c), mask::ENTER_INIT),
                2 => {
                    let s = fmi2ExitInitializationMode(c);
                    t = 0.0;
                    (s, mask::EXIT_INIT)
                }
                3..=5 => {
                    let h = [0.005, 0.1, 1.0, 7.3, 1e9, -1.0, f64::NAN][r.below(7) as usize];
                    let tc = if r.below(10) == 0 { t + 1.0 } else { t };
                    let s = fmi2DoStep(c, tc, h, 1);
                    if matches!(s, Fmi2Status::Ok | Fmi2Status::Warning) {
                        t = tc + h;
                    }
                    (s, mask::DO_STEP)
                }
                6 | 7 => {
                    let v = value(&mut r, typical);
                    let p = if null_array { null() } else { &v as *const f64 };
                    (fmi2SetReal(c, &vr, 1, p), mask::SET)
                }
                8 => {
                    let v = [r.below(7) as i32 - 1];
                    (fmi2SetInteger(c, &vr, 1, v.as_ptr()), mask::SET)
                }
                9 => {
                    let v = [r.below(3) as i32];
                    (fmi2SetBoolean(c, &vr, 1, v.as_ptr()), mask::SET)
                }
                10 => {
                    let mut out = [0.0f64; 2];
                    let p = if null_array {
                        null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let vv = [vr, vrs[0]];
                    (fmi2GetReal(c, vv.as_ptr(), 2, p), mask::GET)
                }
                11 => {
                    let d = [value(&mut r, 1e-3)];
                    let o = [r.below(3) as i32];
                    (
                        fmi2SetRealInputDerivatives(c, &vr, 1, o.as_ptr(), d.as_ptr()),
                        mask::SET_INPUT_DER,
                    )
                }
                12 => {
                    let mut s: Fmi2FmuState = null_mut();
                    let st = fmi2GetFMUstate(c, &mut s);
                    if st == Fmi2Status::Ok {
                        saved.push((s, before));
                    }
                    (st, mask::STATE)
                }
                13 => {
                    let (s, fs) = saved[r.below(saved.len() as u64) as usize];
                    // Serialize, corrupt some bytes sometimes, deserialize, set.
                    let mut size = 0usize;
                    assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), Fmi2Status::Ok);
                    let mut buf = vec![0 as Fmi2Byte; size];
                    assert_eq!(
                        fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), size),
                        Fmi2Status::Ok
                    );
                    let corrupt = r.below(2) == 0;
                    if corrupt {
                        for _ in 0..1 + r.below(4) {
                            let i = r.below(size as u64) as usize;
                            buf[i] = r.next_u64() as Fmi2Byte;
                        }
                    }
                    let mut s2: Fmi2FmuState = null_mut();
                    let ds = fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut s2);
                    assert_ne!(ds, Fmi2Status::Fatal);
                    let after_ds = state_of(c);
                    if ds == Fmi2Status::Ok {
                        let st = fmi2SetFMUstate(c, s2);
                        let mut s2m = s2;
                        fmi2FreeFMUstate(c, &mut s2m);
                        if st == Fmi2Status::Ok {
                            // A corrupted state that decodes must still be consistent;
                            // the core's checks guarantee it steps without hanging.
                            if !corrupt {
                                assert_eq!(state_of(c), fs);
                            }
                            t = (*(c as *mut Component)).inst.last_successful_time();
                        }
                        counts[st as usize] += 1;
                        continue;
                    }
                    // A rejected deserialization is an allowed call that failed.
                    assert_eq!(ds, Fmi2Status::Error);
                    assert_eq!(after_ds, FmiState::Error);
                    counts[ds as usize] += 1;
                    continue;
                }
                14 => (fmi2Terminate(c), mask::TERMINATE),
                15 => (fmi2Reset(c), mask::RESET),
                _ => {
                    let mut out = [0i32; 1];
                    (fmi2GetInteger(c, &vr, 1, out.as_mut_ptr()), mask::GET)
                }
            }
        };
        assert_ne!(
            status,
            Fmi2Status::Fatal,
            "seed {seed}, call {calls}, op {op}: panic"
        );
        counts[status as usize] += 1;
        let after = state_of(c);
        if !allowed(m) {
            assert_eq!(
                status,
                Fmi2Status::Error,
                "seed {seed}, call {calls}, op {op} in {before:?}"
            );
            assert_eq!(after, before, "illegal call changed the state");
        } else if status == Fmi2Status::Error {
            assert_eq!(after, FmiState::Error, "seed {seed}, call {calls}, op {op}");
        } else {
            let expected = match op {
                1 => FmiState::InitializationMode,
                2 => FmiState::StepComplete,
                14 => FmiState::Terminated,
                15 => FmiState::Instantiated,
                _ => before,
            };
            assert_eq!(
                after, expected,
                "seed {seed}, call {calls}, op {op} from {before:?}"
            );
        }
    }
    for (s, _) in saved.iter_mut() {
        // SAFETY: states from fmi2GetFMUstate on this component.
        unsafe { fmi2FreeFMUstate(c, s) };
    }
    // SAFETY: live component.
    unsafe { fmi2FreeInstance(c) };
    (calls, counts)
}

#[test]
fn random_fmi_call_sequences_follow_the_state_machine() {
    let Budget {
        per_seed,
        seeds,
        max_calls,
    } = Budget::from_env();
    let mut total = 0;
    for seed in 1..=seeds {
        let (calls, counts) = run_seed(seed, per_seed, max_calls);
        println!("seed {seed}: {calls} calls, status counts [ok, warning, discard, error, fatal, pending] = {counts:?}");
        assert!(counts[0] > 0 && counts[3] > 0, "both paths exercised");
        total += calls;
    }
    println!("{total} calls in total");
}
