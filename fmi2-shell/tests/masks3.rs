//! Every fmi3* function with an instance, in each of the nine states of the
//! FMI 3.0 Co-Simulation state machine (with Event Mode): the calls its
//! mask allows go through, the others return fmi3Error, log "fmi3X: Illegal
//! call sequence: expected state … but was …" and end in Terminated (the
//! shell's Error; Fatal stays Fatal) as every fmi3Error does. The allowed
//! states are those of the FMI 3.0 standard, written out here (not read from
//! the shell's masks).

#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

mod toy;

use drins_fmi2_shell::fmi3::fns;
use drins_fmi2_shell::fmi3::types::*;
use drins_fmi2_shell::{FmiState, FmiVersion};
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::OnceLock;
use toy::{Fmu3, Master, Toy};
use FmiState::*;

/// The serialized state of the donor instance.
static DONOR_BYTES: OnceLock<Vec<u8>> = OnceLock::new();

type Case = toy::Case<Fmu3>;

/// Every state but Fatal (the super state "FMU State Settable").
const ANY: &[FmiState] = &[
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    StepComplete,
    IntermediateUpdateMode,
    Terminated,
    Error,
];
const GET: &[FmiState] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    StepComplete,
    Terminated,
    Error,
];
const SET: &[FmiState] = &[
    Instantiated,
    InitializationMode,
    EventMode,
    StepComplete,
    IntermediateUpdateMode,
];
const STATE: &[FmiState] = GET;

fn cases() -> Vec<Case> {
    unsafe fn get_int8(f: &Fmu3, _: Fmi3FmuState) -> Fmi3Status {
        fns::get_values::<Toy, i8>(f.c, "fmi3GetInt8", "Int8", null(), 0, null_mut(), 0, |x| {
            x as i8
        })
    }
    unsafe fn set_u64(f: &Fmu3, _: Fmi3FmuState) -> Fmi3Status {
        fns::set_values::<Toy, u64>(f.c, "fmi3SetUInt64", "UInt64", null(), 0, null(), 0, |x| {
            x as f64
        })
    }
    vec![
        ("fmi3SetDebugLogging", ANY, |f, _| unsafe {
            fns::set_debug_logging::<Toy>(f.c, 1, 0, null())
        }),
        (
            "fmi3EnterInitializationMode",
            &[Instantiated],
            |f, _| unsafe { fns::enter_initialization_mode::<Toy>(f.c, 0.0, 1, 100.0) },
        ),
        (
            "fmi3ExitInitializationMode",
            &[InitializationMode],
            |f, _| unsafe { fns::exit_initialization_mode::<Toy>(f.c) },
        ),
        ("fmi3EnterEventMode", &[StepComplete], |f, _| unsafe {
            fns::enter_event_mode::<Toy>(f.c)
        }),
        ("fmi3Terminate", &[EventMode, StepComplete], |f, _| unsafe {
            fns::terminate::<Toy>(f.c)
        }),
        ("fmi3Reset", ANY, |f, _| unsafe { fns::reset::<Toy>(f.c) }),
        ("fmi3GetFloat64", GET, |f, _| f.get_f64(20).0),
        ("fmi3GetInt32", GET, |f, _| f.get_i32(21).0),
        ("fmi3GetInt8", GET, |f, s| unsafe { get_int8(f, s) }),
        ("fmi3GetBoolean", GET, |f, _| unsafe {
            let mut x = 0u8;
            fns::get_values::<Toy, u8>(
                f.c,
                "fmi3GetBoolean",
                "Boolean",
                &1,
                1,
                &mut x,
                1,
                fns::bool_from,
            )
        }),
        ("fmi3GetString", GET, |f, _| unsafe {
            let mut p: Fmi3String = null();
            fns::get_string::<Toy>(f.c, &12, 1, &mut p, 1)
        }),
        ("fmi3GetBinary", GET, |f, _| unsafe {
            fns::binary::<Toy>(
                f.c,
                "fmi3GetBinary",
                drins_fmi2_shell::fmi3::mask::GET,
                null(),
                0,
                0,
            )
        }),
        ("fmi3GetClock", &[EventMode], |f, _| unsafe {
            let mut x = 7u8;
            fns::get_clock::<Toy>(f.c, &98, 1, &mut x)
        }),
        ("fmi3SetFloat64", SET, |f, _| f.set_f64(0, 1.0)),
        ("fmi3SetUInt64", SET, |f, s| unsafe { set_u64(f, s) }),
        ("fmi3SetInt32", SET, |f, _| unsafe {
            fns::set_values::<Toy, i32>(f.c, "fmi3SetInt32", "Int32", &11, 1, &1, 1, |x| x as f64)
        }),
        ("fmi3SetString", SET, |f, _| unsafe {
            let s = CString::new("a").unwrap();
            fns::set_string::<Toy>(f.c, &12, 1, &s.as_ptr(), 1)
        }),
        ("fmi3SetBinary", SET, |f, _| unsafe {
            fns::binary::<Toy>(
                f.c,
                "fmi3SetBinary",
                drins_fmi2_shell::fmi3::mask::SET,
                null(),
                0,
                0,
            )
        }),
        ("fmi3SetClock", &[EventMode], |f, _| unsafe {
            fns::set_clock::<Toy>(f.c, &98, 1, &1)
        }),
        ("fmi3GetFMUState", STATE, |f, _| unsafe {
            let mut s = null_mut();
            let st = fns::get_fmu_state::<Toy>(f.c, &mut s);
            if st == Fmi3Status::Ok {
                fns::free_fmu_state::<Toy>(f.c, &mut s);
            }
            st
        }),
        ("fmi3SetFMUState", STATE, |f, s| unsafe {
            fns::set_fmu_state::<Toy>(f.c, s)
        }),
        ("fmi3FreeFMUState", STATE, |f, _| unsafe {
            let mut s = null_mut();
            fns::free_fmu_state::<Toy>(f.c, &mut s)
        }),
        ("fmi3SerializedFMUStateSize", STATE, |f, s| unsafe {
            let mut n = 0;
            fns::serialized_fmu_state_size::<Toy>(f.c, s, &mut n)
        }),
        ("fmi3SerializeFMUState", STATE, |f, s| unsafe {
            let mut buf = vec![0u8; 1 << 12];
            fns::serialize_fmu_state::<Toy>(f.c, s, buf.as_mut_ptr(), buf.len())
        }),
        ("fmi3DeserializeFMUState", STATE, |f, _| unsafe {
            let b = DONOR_BYTES.get().unwrap();
            let mut out = null_mut();
            let st = fns::deserialize_fmu_state::<Toy>(f.c, b.as_ptr(), b.len(), &mut out);
            if st == Fmi3Status::Ok {
                fns::free_fmu_state::<Toy>(f.c, &mut out);
            }
            st
        }),
        ("fmi3GetDirectionalDerivative", ANY, |f, _| unsafe {
            fns::not_provided::<Toy>(f.c, "fmi3GetDirectionalDerivative", "test")
        }),
        (
            "fmi3EnterConfigurationMode",
            &[Instantiated, EventMode, StepComplete],
            |f, _| unsafe { fns::enter_configuration_mode::<Toy>(f.c) },
        ),
        (
            "fmi3ExitConfigurationMode",
            &[ConfigurationMode],
            |f, _| unsafe { fns::exit_configuration_mode::<Toy>(f.c) },
        ),
        ("fmi3EvaluateDiscreteStates", &[EventMode], |f, _| unsafe {
            fns::evaluate_discrete_states::<Toy>(f.c)
        }),
        ("fmi3UpdateDiscreteStates", &[EventMode], |f, _| unsafe {
            let (mut a, mut b, mut c, mut d, mut e, mut t) = (0, 0, 0, 0, 0, 0.0);
            fns::update_discrete_states::<Toy>(f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t)
        }),
        ("fmi3EnterStepMode", &[EventMode], |f, _| unsafe {
            fns::enter_step_mode::<Toy>(f.c)
        }),
        (
            "fmi3GetOutputDerivatives",
            &[StepComplete, Terminated, Error],
            |f, _| unsafe { fns::get_output_derivatives::<Toy>(f.c, 0) },
        ),
        ("fmi3DoStep", &[StepComplete], |f, _| f.step(f.time(), 1.0)),
    ]
}

#[test]
fn every_function_in_every_state_follows_its_mask() {
    let donor = Fmu3::in_state(StepComplete);
    let mut st = null_mut();
    assert_eq!(
        unsafe { fns::get_fmu_state::<Toy>(donor.c, &mut st) },
        Fmi3Status::Ok
    );
    let bytes = donor.comp().inst.state_bytes().unwrap();
    DONOR_BYTES.get_or_init(|| bytes);
    let cases = cases();
    let (mut allowed, mut refused) = (0, 0);
    for (name, states, call) in &cases {
        for s in FmiState::FMI3_STATES {
            let f = Fmu3::in_state(s);
            let status = call(&f, st);
            let ok = states.contains(&s);
            // An fmi3Error ends in Terminated (the shell's Error); Fatal stays Fatal.
            let after = if s == Fatal { Fatal } else { Error };
            let expected = if *name == "fmi3ExitConfigurationMode" {
                "ConfigurationMode"
            } else {
                ""
            };
            toy::check_mask(&f, name, s, FmiVersion::Fmi3, ok, status, expected, after);
            if ok {
                allowed += 1;
            } else {
                refused += 1;
            }
        }
    }
    unsafe { fns::free_fmu_state::<Toy>(donor.c, &mut st) };
    println!("{allowed} allowed and {refused} refused (function, state) pairs");
    assert_eq!(allowed + refused, cases.len() * 9);
    assert!(refused > 100 && allowed > 100);
}

#[test]
fn allowed_calls_change_the_state_as_the_machine_says() {
    let f = Fmu3::new(true, &[]);
    let step = |want: FmiState, s: Fmi3Status| {
        assert_eq!(s, Fmi3Status::Ok, "{}", f.text());
        assert_eq!(f.state(), want);
    };
    let (mut a, mut b, mut c, mut d, mut e, mut t) = (7, 7, 7, 7, 7, 7.0);
    unsafe {
        step(
            InitializationMode,
            fns::enter_initialization_mode::<Toy>(f.c, 0.0, 0, 0.0),
        );
        step(EventMode, fns::exit_initialization_mode::<Toy>(f.c));
        step(
            EventMode,
            fns::update_discrete_states::<Toy>(f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t),
        );
        assert_eq!(
            (a, b, c, d, e, t),
            (0, 0, 0, 0, 0, 0.0),
            "nothing to update, no next event"
        );
        step(StepComplete, fns::enter_step_mode::<Toy>(f.c));
        step(StepComplete, f.step(0.0, 1.0));
        step(EventMode, fns::enter_event_mode::<Toy>(f.c));
        step(StepComplete, fns::enter_step_mode::<Toy>(f.c));
        step(Terminated, fns::terminate::<Toy>(f.c));
        step(Instantiated, fns::reset::<Toy>(f.c));
    }
    // Without Event Mode: initialization ends in Step Mode, Event Mode is refused.
    let g = Fmu3::new(false, &[]);
    unsafe {
        assert_eq!(
            fns::enter_initialization_mode::<Toy>(g.c, 0.0, 0, 0.0),
            Fmi3Status::Ok
        );
        assert_eq!(fns::exit_initialization_mode::<Toy>(g.c), Fmi3Status::Ok);
        assert_eq!(g.state(), StepComplete);
        assert_eq!(fns::enter_event_mode::<Toy>(g.c), Fmi3Status::Error);
        assert!(
            g.text()
                .contains("fmi3EnterEventMode: eventModeUsed expected fmi3True"),
            "{}",
            g.text()
        );
        assert_eq!(g.state(), Error);
        // Configuration Mode is refused where the standard would allow it.
        assert_eq!(fns::reset::<Toy>(g.c), Fmi3Status::Ok);
        assert_eq!(fns::enter_configuration_mode::<Toy>(g.c), Fmi3Status::Error);
        assert!(g.text().contains(
            "fmi3EnterConfigurationMode: not supported: the FMU has no structural parameters"
        ));
    }
}
