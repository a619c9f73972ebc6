//! Every exported function with a component, in each of the six states:
//! the calls its mask allows go through, the others return fmi2Error, log
//! "fmi2X: Illegal call sequence: expected state … but was …" and leave the
//! state unchanged. The allowed states are those of the FMI 2.0 CS state
//! machine, written out here (not read from the shell's masks).

#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

mod toy;

use drins_fmi2_shell::types::*;
use drins_fmi2_shell::{fns, FmiState, FmiVersion, Model};
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::OnceLock;
use toy::{Fmu, Master, Toy};
use FmiState::*;

/// The serialized state of the donor instance.
static DONOR_BYTES: OnceLock<Vec<u8>> = OnceLock::new();

type Case = toy::Case<Fmu>;

const ALL: &[FmiState] = &FmiState::FMI2_STATES;
const GET: &[FmiState] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
const SET: &[FmiState] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[FmiState] = &[StepComplete, StepFailed, Terminated];

fn cases() -> Vec<Case> {
    unsafe fn serialize(f: &Fmu, s: Fmi2FmuState) -> Fmi2Status {
        let mut buf = vec![0 as Fmi2Byte; 1 << 12];
        fns::serialize_fmu_state::<Toy>(f.c, s, buf.as_mut_ptr(), buf.len())
    }
    vec![
        ("fmi2SetDebugLogging", ALL, |f, _| unsafe {
            fns::set_debug_logging::<Toy>(f.c, 1, 0, null())
        }),
        ("fmi2SetupExperiment", &[Instantiated], |f, _| unsafe {
            fns::setup_experiment::<Toy>(f.c, 0.0, 1, 100.0)
        }),
        (
            "fmi2EnterInitializationMode",
            &[Instantiated],
            |f, _| unsafe { fns::enter_initialization_mode::<Toy>(f.c) },
        ),
        (
            "fmi2ExitInitializationMode",
            &[InitializationMode],
            |f, _| unsafe { fns::exit_initialization_mode::<Toy>(f.c) },
        ),
        (
            "fmi2Terminate",
            &[StepComplete, StepFailed],
            |f, _| unsafe { fns::terminate::<Toy>(f.c) },
        ),
        ("fmi2Reset", ALL, |f, _| unsafe { fns::reset::<Toy>(f.c) }),
        ("fmi2GetReal", GET, |f, _| f.get_real(20).0),
        ("fmi2GetInteger", GET, |f, _| unsafe {
            let mut x = 0;
            fns::get_values::<Toy, Fmi2Integer>(
                f.c,
                "fmi2GetInteger",
                "Integer",
                &21,
                1,
                &mut x,
                fns::int_from,
            )
        }),
        ("fmi2GetBoolean", GET, |f, _| unsafe {
            let mut x = 0;
            fns::get_values::<Toy, Fmi2Boolean>(
                f.c,
                "fmi2GetBoolean",
                "Boolean",
                &1,
                1,
                &mut x,
                fns::bool_from,
            )
        }),
        ("fmi2GetString", GET, |f, _| unsafe {
            let mut p: Fmi2String = null();
            fns::get_string::<Toy>(f.c, &12, 1, &mut p)
        }),
        ("fmi2SetReal", SET, |f, _| f.set_real(0, 1.0)),
        ("fmi2SetInteger", SET, |f, _| unsafe {
            fns::set_values::<Toy, Fmi2Integer>(f.c, "fmi2SetInteger", "Integer", &11, 1, &1, |x| {
                x as f64
            })
        }),
        ("fmi2SetBoolean", SET, |f, _| unsafe {
            fns::set_values::<Toy, Fmi2Boolean>(
                f.c,
                "fmi2SetBoolean",
                "Boolean",
                &1,
                1,
                &1,
                fns::bool_to,
            )
        }),
        ("fmi2SetString", SET, |f, _| unsafe {
            let s = CString::new("a").unwrap();
            fns::set_string::<Toy>(f.c, &12, 1, &s.as_ptr())
        }),
        ("fmi2GetFMUstate", ALL, |f, _| unsafe {
            let mut s = null_mut();
            let st = fns::get_fmu_state::<Toy>(f.c, &mut s);
            fns::free_fmu_state::<Toy>(f.c, &mut s);
            st
        }),
        ("fmi2SetFMUstate", ALL, |f, s| unsafe {
            fns::set_fmu_state::<Toy>(f.c, s)
        }),
        ("fmi2FreeFMUstate", ALL, |f, _| unsafe {
            let mut s = null_mut();
            fns::free_fmu_state::<Toy>(f.c, &mut s)
        }),
        ("fmi2SerializedFMUstateSize", ALL, |f, s| unsafe {
            let mut n = 0;
            fns::serialized_fmu_state_size::<Toy>(f.c, s, &mut n)
        }),
        ("fmi2SerializeFMUstate", ALL, |f, s| unsafe {
            serialize(f, s)
        }),
        ("fmi2DeSerializeFMUstate", ALL, |f, _| unsafe {
            let b = DONOR_BYTES.get().unwrap();
            let mut out = null_mut();
            let st = fns::de_serialize_fmu_state::<Toy>(
                f.c,
                b.as_ptr() as *const Fmi2Byte,
                b.len(),
                &mut out,
            );
            fns::free_fmu_state::<Toy>(f.c, &mut out);
            st
        }),
        ("fmi2GetDirectionalDerivative", GET, |f, _| unsafe {
            fns::get_directional_derivative::<Toy>(f.c)
        }),
        ("fmi2SetRealInputDerivatives", SET, |f, _| unsafe {
            fns::set_real_input_derivatives::<Toy>(f.c, &0, 1, &1, &0.5)
        }),
        (
            "fmi2GetRealOutputDerivatives",
            &[StepComplete, StepFailed, Terminated, Error],
            |f, _| unsafe { fns::get_real_output_derivatives::<Toy>(f.c, 0) },
        ),
        ("fmi2DoStep", &[StepComplete], |f, _| f.step(f.time(), 1.0)),
        ("fmi2CancelStep", &[StepComplete], |f, _| unsafe {
            fns::cancel_step::<Toy>(f.c)
        }),
        ("fmi2GetStatus", STATUS, |f, _| unsafe {
            fns::get_status::<Toy>(f.c, "fmi2GetStatus", FMI2_DO_STEP_STATUS)
        }),
        ("fmi2GetRealStatus", STATUS, |f, _| unsafe {
            let mut x = 0.0;
            fns::get_real_status::<Toy>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut x)
        }),
        ("fmi2GetIntegerStatus", STATUS, |f, _| unsafe {
            fns::get_status::<Toy>(f.c, "fmi2GetIntegerStatus", FMI2_DO_STEP_STATUS)
        }),
        ("fmi2GetBooleanStatus", STATUS, |f, _| unsafe {
            let mut x = 7;
            fns::get_boolean_status::<Toy>(f.c, FMI2_TERMINATED, &mut x)
        }),
        ("fmi2GetStringStatus", STATUS, |f, _| unsafe {
            fns::get_status::<Toy>(f.c, "fmi2GetStringStatus", FMI2_PENDING_STATUS)
        }),
    ]
}

#[test]
fn every_function_in_every_state_follows_its_mask() {
    // A state to set/serialize/deserialize, from another instance.
    let donor = Fmu::in_state(StepComplete);
    let mut st = null_mut();
    assert_eq!(
        unsafe { fns::get_fmu_state::<Toy>(donor.c, &mut st) },
        Fmi2Status::Ok
    );
    let mut n = 0;
    assert_eq!(
        unsafe { fns::serialized_fmu_state_size::<Toy>(donor.c, st, &mut n) },
        Fmi2Status::Ok
    );
    let mut bytes = vec![0 as Fmi2Byte; n];
    assert_eq!(
        unsafe { fns::serialize_fmu_state::<Toy>(donor.c, st, bytes.as_mut_ptr(), n) },
        Fmi2Status::Ok
    );
    DONOR_BYTES.get_or_init(|| bytes.iter().map(|b| *b as u8).collect());
    let cases = cases();
    assert_eq!(
        cases.len(),
        30,
        "every function with a component but fmi2FreeInstance"
    );
    let (mut allowed, mut refused) = (0, 0);
    for (name, states, call) in &cases {
        for s in FmiState::FMI2_STATES {
            let f = Fmu::in_state(s);
            let status = call(&f, st);
            let ok = states.contains(&s);
            toy::check_mask(&f, name, s, FmiVersion::Fmi2, ok, status, "", s);
            if ok {
                allowed += 1;
            } else {
                refused += 1;
            }
        }
    }
    unsafe { fns::free_fmu_state::<Toy>(donor.c, &mut st) };
    println!("{allowed} allowed and {refused} refused (function, state) pairs");
    assert!(refused > 60 && allowed > 60);
}

#[test]
fn allowed_calls_change_the_state_as_the_machine_says() {
    let f = Fmu::new();
    let step = |want: FmiState, s: Fmi2Status| {
        assert_eq!(s, Fmi2Status::Ok);
        assert_eq!(f.state(), want);
    };
    unsafe {
        step(Instantiated, fns::setup_experiment::<Toy>(f.c, 0.0, 0, 0.0));
        step(
            InitializationMode,
            fns::enter_initialization_mode::<Toy>(f.c),
        );
        step(StepComplete, fns::exit_initialization_mode::<Toy>(f.c));
        step(StepComplete, f.step(0.0, 1.0));
        step(Terminated, fns::terminate::<Toy>(f.c));
        step(Instantiated, fns::reset::<Toy>(f.c));
    }
    assert_eq!(Toy::identity().model_name, "Toy");
}
