//! Randomized FMI 3.0 call sequences on DualAxisINS in-process (seeded,
//! time-bounded), like random_calls.rs for FMI 2.0: wrong states, NULL
//! arrays, NaN/inf/huge values, random value references (the table's,
//! `time`, the clock, unknown ones), every variable type, Event Mode and the
//! clock, the intermediate update (whose callback calls back into the FMU,
//! sometimes with bad values), fmi3Reset, fmi3EnterConfigurationMode and the
//! other refused functions, and FMU states saved, serialized, corrupted and
//! restored. Checked: no panic escapes (never fmi3Fatal), every call
//! returns, a call its state mask forbids returns fmi3Error and ends in
//! Terminated (the shell's Error state), a failing allowed call too, and the
//! FMU's state equals the FMI 3.0 state machine's.
//!
//! Budget: `RANDOM_CALLS_BUDGET_S` seconds in total (default 8) or
//! `RANDOM_CALLS_PER_SEED` calls per seed (default 20 000); seeds 1..=4
//! (`RANDOM_CALLS_SEEDS`): odd seeds use Event Mode, seeds 2 and 3 (mod 4)
//! the intermediate update.

use drins::rng::SplitMix64;
use drins_fmi2_shell::fmi3::mask;
use drins_fmi2_shell::fmi3::types::*;
use drins_fmi2_shell::fuzz::{value, Budget};
use drins_fmi2_shell::FmiState;
use drins_fmu::{vars, xml, DualAxisIns};
use std::cell::RefCell;
use std::ffi::{c_void, CString};
use std::ptr::{null, null_mut};
use std::time::{Duration, Instant};

type Component = drins_fmi2_shell::Component<DualAxisIns>;

// The fmi3* entry points exactly as the packaged FMU exports them (the
// library is linked without its `fmi-exports` feature, so there is one copy).
drins_fmi2_shell::export_fmi3!(DualAxisIns);
use fmi3_exports::*;

const TIME_VR: u32 = 1000;
const CLOCK_VR: u32 = 16;

fn state_of(c: Fmi3Instance) -> FmiState {
    // SAFETY: `c` is a live instance from fmi3InstantiateCoSimulation.
    unsafe { (*(c as *mut Component)).inst.state() }
}

/// What the intermediate update callback does: it sets the truth inputs
/// (vr 0..8) at t + h, usually to plausible values, sometimes to bad ones or
/// a discrete input, sometimes nothing.
struct Env {
    instance: std::cell::Cell<Fmi3Instance>,
    rng: RefCell<SplitMix64>,
    updates: std::cell::Cell<u64>,
    /// Statuses of the calls made from the callback.
    statuses: RefCell<[u64; 6]>,
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn update(
    env: *mut c_void,
    _t: f64,
    _set: Fmi3Boolean,
    _get: Fmi3Boolean,
    _finished: Fmi3Boolean,
    _early: Fmi3Boolean,
    early_requested: *mut Fmi3Boolean,
    _early_time: *mut f64,
) {
    let env = &*(env as *const Env);
    *early_requested = 0;
    env.updates.set(env.updates.get() + 1);
    let c = env.instance.get();
    let mut r = env.rng.borrow_mut();
    let (vrs, vals): (Vec<u32>, Vec<f64>) = match r.below(6) {
        0 => return,
        1 => (vec![12], vec![1.0]),
        2 => (vec![r.below(9) as u32], vec![value(&mut r, 30.0)]),
        _ => {
            let now = &(*(c as *mut Component)).inst;
            let vrs: Vec<u32> = (0..9).collect();
            let mut x = [0.0; 9];
            for (i, v) in vrs.iter().enumerate() {
                x[i] = now.get3(&[*v], "Float64").map(|v| v[0]).unwrap_or(0.0);
            }
            // A small move, as a vehicle makes in a step.
            x[0] += 1e-6;
            x[3] += 0.01;
            (vrs, x.to_vec())
        }
    };
    drop(r);
    let s = fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len());
    assert_ne!(s, Fmi3Status::Fatal, "a set from the callback panicked");
    env.statuses.borrow_mut()[s as usize] += 1;
}

/// What one seed did: calls, status counts, intermediate updates, successful
/// steps, successful clock activations.
type Outcome = (u64, [u64; 6], u64, u64, u64);

fn run_seed(seed: u64, budget: Duration, max_calls: u64) -> Outcome {
    let mut r = SplitMix64(seed);
    let event_mode = seed % 2 == 1;
    let intermediate = seed % 4 >= 2;
    let env = Box::new(Env {
        instance: std::cell::Cell::new(null_mut()),
        rng: RefCell::new(SplitMix64(seed ^ 0x5eed)),
        updates: std::cell::Cell::new(0),
        statuses: RefCell::new([0; 6]),
    });
    let name = CString::new("fuzz3").unwrap();
    let token = CString::new(xml::instantiation_token()).unwrap();
    let required: Vec<u32> = if intermediate {
        (0..9).collect()
    } else {
        vec![]
    };
    // SAFETY: valid strings, array and callbacks.
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            event_mode as u8,
            0,
            required.as_ptr(),
            required.len(),
            &*env as *const Env as *mut c_void,
            None,
            intermediate.then_some(update as Fmi3IntermediateUpdateCallback),
        )
    };
    assert!(!c.is_null());
    env.instance.set(c);
    let mut vrs: Vec<u32> = vars::VARS.iter().map(|v| v.vr).collect();
    vrs.extend([TIME_VR, CLOCK_VR]);
    let mut saved: Vec<(Fmi3FmuState, FmiState)> = Vec::new();
    let mut t = 0.0f64;
    let mut counts = [0u64; 6];
    let start = Instant::now();
    let mut calls = 0u64;
    let (mut steps, mut ticks) = (0u64, 0u64);
    while calls < max_calls && start.elapsed() < budget {
        calls += 1;
        let before = state_of(c);
        let allowed = |m: u32| before as u32 & m != 0;
        // Half the calls follow the state machine's natural next call (an
        // fmi3Error ends in Terminated, so a purely random walk would spend
        // its time there); the others are random.
        let natural = match before {
            FmiState::Instantiated => 0,
            FmiState::InitializationMode => 1,
            FmiState::EventMode => [13, 4, 3][r.below(3) as usize],
            FmiState::StepComplete => [5, 5, 5, 12, 8, 2][r.below(6) as usize],
            _ => 17,
        };
        let op = match r.below(48) {
            o if o >= 24 => natural,
            15 if saved.is_empty() => 99,
            17 if r.below(4) != 0 => 99,
            o => o,
        };
        let vr = if r.below(8) == 0 {
            r.next_u64() as u32
        } else {
            vrs[r.below(vrs.len() as u64) as usize]
        };
        let typical = [30.0, 114.0, 25.0, 5.0, 1.0, 0.1][r.below(6) as usize];
        let null_array = r.below(20) == 0;
        let n_values = if r.below(30) == 0 { 2 } else { 1 };
        let (mut f1, mut f2, mut f3, mut f4, mut f5, mut tnext) = (0u8, 0u8, 0u8, 0u8, 0u8, 0.0);
        // SAFETY: every pointer passed is valid for the count given, or NULL
        // with a count the FMU must reject.
        let (status, m) = unsafe {
            match op {
                0 => (
                    fmi3EnterInitializationMode(
                        c,
                        0,
                        0.0,
                        0.0,
                        r.below(2) as u8,
                        value(&mut r, 100.0),
                    ),
                    mask::ENTER_INIT,
                ),
                1 => {
                    let s = fmi3ExitInitializationMode(c);
                    t = 0.0;
                    (s, mask::EXIT_INIT)
                }
                2 => (fmi3EnterEventMode(c), mask::ENTER_EVENT),
                3 => (fmi3EnterStepMode(c), mask::ENTER_STEP),
                4 => (
                    fmi3UpdateDiscreteStates(
                        c, &mut f1, &mut f2, &mut f3, &mut f4, &mut f5, &mut tnext,
                    ),
                    mask::DISCRETE_STATES,
                ),
                5..=7 => {
                    let h = match r.below(10) {
                        0..=6 => [0.005, 0.1, 1.0][r.below(3) as usize],
                        _ => [7.3, 1e9, -1.0, f64::NAN][r.below(4) as usize],
                    };
                    let tc = if r.below(10) == 0 { t + 1.0 } else { t };
                    let mut last = f64::NAN;
                    let s = fmi3DoStep(c, tc, h, 1, &mut f1, &mut f2, &mut f3, &mut last);
                    assert_eq!(
                        (f1, f2, f3),
                        (0, 0, 0),
                        "no event, no termination, no early return"
                    );
                    if matches!(s, Fmi3Status::Ok | Fmi3Status::Warning) {
                        assert_eq!(last, tc + h);
                        t = tc + h;
                        steps += 1;
                    }
                    (s, mask::DO_STEP)
                }
                8 | 9 => {
                    let v = [value(&mut r, typical); 2];
                    let p = if null_array { null() } else { v.as_ptr() };
                    (fmi3SetFloat64(c, &vr, 1, p, n_values), mask::SET)
                }
                10 => {
                    let v = [r.below(7) as i32 - 1; 2];
                    (fmi3SetInt32(c, &vr, 1, v.as_ptr(), n_values), mask::SET)
                }
                11 => {
                    let v = [r.below(3) as u8; 2];
                    (fmi3SetBoolean(c, &vr, 1, v.as_ptr(), n_values), mask::SET)
                }
                12 => {
                    let mut out = [0.0f64; 2];
                    let p = if null_array {
                        null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let vv = [vr, vrs[0]];
                    (fmi3GetFloat64(c, vv.as_ptr(), 2, p, 2), mask::GET)
                }
                13 => {
                    let v = [r.below(2) as u8];
                    let cv = if r.below(2) == 0 { CLOCK_VR } else { vr };
                    let s = fmi3SetClock(c, &cv, 1, v.as_ptr());
                    ticks += (s == Fmi3Status::Ok && v[0] == 1) as u64;
                    (s, mask::SET_CLOCK)
                }
                14 => {
                    let mut s: Fmi3FmuState = null_mut();
                    let st = fmi3GetFMUState(c, &mut s);
                    if st == Fmi3Status::Ok {
                        saved.push((s, before));
                    }
                    (st, mask::STATE)
                }
                15 => {
                    let (s, fs) = saved[r.below(saved.len() as u64) as usize];
                    if !allowed(mask::STATE) {
                        (fmi3SetFMUState(c, s), mask::STATE)
                    } else {
                        let mut size = 0usize;
                        assert_eq!(fmi3SerializedFMUStateSize(c, s, &mut size), Fmi3Status::Ok);
                        let mut buf = vec![0u8; size];
                        assert_eq!(
                            fmi3SerializeFMUState(c, s, buf.as_mut_ptr(), size),
                            Fmi3Status::Ok
                        );
                        // Half of them corrupted as the state fuzz does.
                        let corrupt = r.below(2) == 0;
                        if corrupt {
                            buf = drins_fmi2_shell::fuzz::corrupt(&buf, &mut r);
                        }
                        let mut s2: Fmi3FmuState = null_mut();
                        let ds = fmi3DeserializeFMUState(c, buf.as_ptr(), buf.len(), &mut s2);
                        assert_ne!(ds, Fmi3Status::Fatal);
                        if ds == Fmi3Status::Ok {
                            let st = fmi3SetFMUState(c, s2);
                            let mut s2m = s2;
                            fmi3FreeFMUState(c, &mut s2m);
                            if st == Fmi3Status::Ok {
                                if !corrupt {
                                    assert_eq!(state_of(c), fs);
                                }
                                t = (*(c as *mut Component)).inst.last_successful_time();
                            }
                            counts[st as usize] += 1;
                            continue;
                        }
                        assert_eq!(ds, Fmi3Status::Error);
                        assert_eq!(state_of(c), FmiState::Error);
                        counts[ds as usize] += 1;
                        continue;
                    }
                }
                16 => (fmi3Terminate(c), mask::TERMINATE),
                17 => (fmi3Reset(c), mask::RESET),
                18 => (fmi3EnterConfigurationMode(c), mask::ENTER_CONFIG),
                19 => {
                    let mut x = [7u8];
                    (fmi3GetClock(c, &vr, 1, x.as_mut_ptr()), mask::GET_CLOCK)
                }
                20 => {
                    let mut x = [0f32; 2];
                    (
                        fmi3GetFloat32(c, &vr, 1, x.as_mut_ptr(), n_values),
                        mask::GET,
                    )
                }
                21 => (
                    fmi3GetOutputDerivatives(c, &vr, 1, &1, &mut tnext, 1),
                    mask::GET_OUTPUT_DER,
                ),
                22 => (
                    fmi3GetDirectionalDerivative(c, &vr, 1, &vr, 1, &1.0, 1, &mut tnext, 1),
                    mask::ANY,
                ),
                _ => {
                    let mut out = [0i32; 2];
                    (
                        fmi3GetInt32(c, &vr, 1, out.as_mut_ptr(), n_values),
                        mask::GET,
                    )
                }
            }
        };
        assert_ne!(
            status,
            Fmi3Status::Fatal,
            "seed {seed}, call {calls}, op {op}: panic"
        );
        counts[status as usize] += 1;
        let after = state_of(c);
        if !allowed(m) {
            assert_eq!(
                status,
                Fmi3Status::Error,
                "seed {seed}, call {calls}, op {op} in {before:?}"
            );
            assert_eq!(after, FmiState::Error, "an illegal call ends in Terminated");
        } else if status == Fmi3Status::Error {
            assert_eq!(after, FmiState::Error, "seed {seed}, call {calls}, op {op}");
        } else {
            let expected = match op {
                0 => FmiState::InitializationMode,
                1 if event_mode => FmiState::EventMode,
                1 => FmiState::StepComplete,
                2 => FmiState::EventMode,
                3 | 5..=7 => FmiState::StepComplete,
                16 => FmiState::Terminated,
                17 => FmiState::Instantiated,
                _ => before,
            };
            assert_eq!(
                after, expected,
                "seed {seed}, call {calls}, op {op} from {before:?}"
            );
        }
    }
    for (s, _) in saved.iter_mut() {
        // SAFETY: states from fmi3GetFMUState of this instance.
        unsafe { fmi3FreeFMUState(c, s) };
    }
    // SAFETY: live instance.
    unsafe { fmi3FreeInstance(c) };
    let from_callback = env.statuses.borrow();
    assert_eq!(from_callback[4], 0, "no panic from the callback's calls");
    (calls, counts, env.updates.get(), steps, ticks)
}

#[test]
fn random_fmi3_call_sequences_follow_the_state_machine() {
    let Budget {
        per_seed,
        seeds,
        max_calls,
    } = Budget::from_env();
    let mut total = 0;
    for seed in 1..=seeds {
        let (calls, counts, updates, steps, ticks) = run_seed(seed, per_seed, max_calls);
        println!("seed {seed}: {calls} calls, {steps} steps, {ticks} clock activations, {updates} intermediate updates, status counts [ok, warning, discard, error, fatal, -] = {counts:?}");
        assert!(counts[0] > 0 && counts[3] > 0, "both paths exercised");
        assert!(steps > 0, "seed {seed}: no successful step");
        assert!(
            seed % 4 < 2 || updates > 0,
            "seed {seed}: the intermediate update was called"
        );
        assert!(
            seed % 2 == 0 || ticks > 0,
            "seed {seed}: the clock was activated"
        );
        total += calls;
    }
    println!("{total} calls in total");
}
