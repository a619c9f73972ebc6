//! The shell's behaviour around the state machine, driven through the
//! generic entry-point bodies with the toy model: NULL components and
//! arrays, errors and the Error state, the logger and its categories,
//! instantiation, the variable dispatch (types, ranges, fixed parameters,
//! outputs, atomic arrays, one view per call, input derivatives), the step
//! checks, FMU states (round trips, foreign pointers, the size limit, the
//! header) and panics.

#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

mod toy;

use drins_fmi2_shell::types::*;
use drins_fmi2_shell::{fns, FmiState, Model};
use std::ffi::CString;
use std::ptr::{null, null_mut};
use toy::{Fmu, Master, Toy, INITS, VIEWS};
use FmiState::*;

fn ok(s: Fmi2Status) {
    assert_eq!(s, Fmi2Status::Ok);
}

#[test]
fn null_component_is_an_error_for_every_function() {
    let c: Fmi2Component = null_mut();
    let mut x = 0.0;
    let mut s = null_mut();
    unsafe {
        for st in [
            fns::set_debug_logging::<Toy>(c, 1, 0, null()),
            fns::setup_experiment::<Toy>(c, 0.0, 0, 0.0),
            fns::enter_initialization_mode::<Toy>(c),
            fns::exit_initialization_mode::<Toy>(c),
            fns::terminate::<Toy>(c),
            fns::reset::<Toy>(c),
            fns::get_values::<Toy, f64>(c, "fmi2GetReal", "Real", &20, 1, &mut x, |x| x),
            fns::set_values::<Toy, f64>(c, "fmi2SetReal", "Real", &0, 1, &1.0, |x| x),
            fns::get_fmu_state::<Toy>(c, &mut s),
            fns::set_fmu_state::<Toy>(c, s),
            fns::do_step::<Toy>(c, 0.0, 1.0),
            fns::get_real_status::<Toy>(c, FMI2_LAST_SUCCESSFUL_TIME, &mut x),
        ] {
            assert_eq!(st, Fmi2Status::Error);
        }
        fns::free_instance::<Toy>(c); // a no-op
    }
}

#[test]
fn null_arrays_need_nvr_zero() {
    let f = Fmu::in_state(StepComplete);
    unsafe {
        // nvr = 0 with NULL arrays is fine for every array function.
        ok(fns::get_values::<Toy, f64>(
            f.c,
            "fmi2GetReal",
            "Real",
            null(),
            0,
            null_mut(),
            |x| x,
        ));
        ok(fns::set_values::<Toy, f64>(
            f.c,
            "fmi2SetReal",
            "Real",
            null(),
            0,
            null(),
            |x| x,
        ));
        ok(fns::get_string::<Toy>(f.c, null(), 0, null_mut()));
        ok(fns::set_string::<Toy>(f.c, null(), 0, null()));
        ok(fns::set_real_input_derivatives::<Toy>(
            f.c,
            null(),
            0,
            null(),
            null(),
        ));
        ok(fns::set_debug_logging::<Toy>(f.c, 0, 0, null()));
        assert!(f.lines().is_empty(), "{:?}", f.lines());
        // nvr > 0 with NULL: an error naming the array.
        let e =
            fns::get_values::<Toy, f64>(f.c, "fmi2GetReal", "Real", null(), 3, null_mut(), |x| x);
        assert_eq!(e, Fmi2Status::Error);
        assert!(f
            .text()
            .contains("fmi2GetReal: vr expected a non-NULL array but was NULL with nvr = 3"));
        assert_eq!(f.state(), Error);
    }
    let f = Fmu::in_state(StepComplete);
    let mut x = 0.0;
    unsafe {
        let e = fns::get_values::<Toy, f64>(f.c, "fmi2GetReal", "Real", &20, 1, null_mut(), |x| x);
        assert_eq!(e, Fmi2Status::Error);
        assert!(
            f.text().contains("value expected a non-NULL array"),
            "{}",
            f.text()
        );
        assert_eq!(
            fns::get_real_status::<Toy>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut x),
            Fmi2Status::Error
        );
    }
}

#[test]
fn an_error_moves_to_error_where_reset_free_getters_and_states_still_work() {
    let f = Fmu::in_state(StepComplete);
    let mut saved = null_mut();
    unsafe { ok(fns::get_fmu_state::<Toy>(f.c, &mut saved)) };
    assert_eq!(f.step(0.0, f64::NAN), Fmi2Status::Error);
    assert_eq!(f.state(), Error);
    assert!(f
        .text()
        .contains("fmi2DoStep: communicationStepSize expected > 0 but was NaN"));
    // Still working in Error: getters, logging, FMU states, reset.
    assert_eq!(f.get_real(20).0, Fmi2Status::Ok);
    unsafe {
        ok(fns::set_debug_logging::<Toy>(f.c, 1, 0, null()));
        let mut s2 = null_mut();
        ok(fns::get_fmu_state::<Toy>(f.c, &mut s2));
        ok(fns::free_fmu_state::<Toy>(f.c, &mut s2));
        // Not working: stepping, terminating, setting.
        assert_eq!(f.step(0.0, 1.0), Fmi2Status::Error);
        assert_eq!(fns::terminate::<Toy>(f.c), Fmi2Status::Error);
        assert_eq!(f.set_real(0, 1.0), Fmi2Status::Error);
        assert!(f.text().contains("fmi2Terminate: Illegal call sequence: expected state StepComplete or StepFailed but was Error"));
        // fmi2SetFMUstate leaves Error for the saved state.
        ok(fns::set_fmu_state::<Toy>(f.c, saved));
        assert_eq!(f.state(), StepComplete);
        ok(f.step(0.0, 1.0));
        ok(fns::free_fmu_state::<Toy>(f.c, &mut saved));
        assert!(saved.is_null());
        // fmi2Reset leaves Error for Instantiated.
        assert_eq!(f.step(1.0, -1.0), Fmi2Status::Error);
        ok(fns::reset::<Toy>(f.c));
        assert_eq!(f.state(), Instantiated);
    }
}

#[test]
fn a_null_logger_is_never_called_and_instantiate_refuses_bad_arguments() {
    let f = Fmu::with_logger(false);
    unsafe {
        ok(fns::enter_initialization_mode::<Toy>(f.c));
        ok(fns::exit_initialization_mode::<Toy>(f.c)); // an event
        assert_eq!(f.set_real(0, 7.0), Fmi2Status::Ok);
        assert_eq!(f.step(0.0, 1.0), Fmi2Status::Warning); // a warning
        assert_eq!(f.step(5.0, 1.0), Fmi2Status::Error); // an error
        assert_eq!(fns::terminate::<Toy>(f.c), Fmi2Status::Error); // illegal
    }
    assert!(f.lines().is_empty());
    // Instantiate: NULL callbacks, empty name, Model Exchange, wrong GUID.
    let log = Box::<toy::Env>::default();
    let cb = Fmi2CallbackFunctions {
        logger: Some(toy::logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log.as_ptr(),
    };
    let guid = CString::new(Toy::identity().guid()).unwrap();
    let (name, empty, bad) = (c"toy", c"", c"{not-the-guid}");
    unsafe {
        let inst = |n: &std::ffi::CStr, ty, g: *const i8, cb: *const Fmi2CallbackFunctions| {
            fns::instantiate::<Toy>(n.as_ptr(), ty, g, null(), cb, 1)
        };
        assert!(inst(name, FMI2_CO_SIMULATION, guid.as_ptr(), null()).is_null());
        assert!(inst(empty, FMI2_CO_SIMULATION, guid.as_ptr(), &cb).is_null());
        assert!(inst(name, FMI2_MODEL_EXCHANGE, guid.as_ptr(), &cb).is_null());
        assert!(inst(name, FMI2_CO_SIMULATION, bad.as_ptr(), &cb).is_null());
        assert!(inst(name, FMI2_CO_SIMULATION, null(), &cb).is_null());
    }
    let text = log.texts();
    assert_eq!(text.len(), 4, "{text:?}");
    assert!(text[0].contains("instanceName expected a non-empty string"));
    assert!(text[1].contains("fmuType expected fmi2CoSimulation (1) but was 0"));
    assert!(text[2].contains(&format!(
        "GUID expected {} but was {{not-the-guid}}",
        Toy::identity().guid()
    )));
    assert!(text[3].ends_with("but was NULL"));
}

#[test]
fn categories_follow_set_debug_logging() {
    let f = Fmu::new(); // loggingOn = false
    let cats = |names: &[&std::ffi::CStr]| names.iter().map(|c| c.as_ptr()).collect::<Vec<_>>();
    unsafe {
        ok(fns::enter_initialization_mode::<Toy>(f.c));
        ok(fns::exit_initialization_mode::<Toy>(f.c));
        assert!(f.lines().is_empty(), "events are off without loggingOn");
        ok(f.set_real(0, 7.0));
        assert_eq!(f.step(0.0, 1.0), Fmi2Status::Warning);
        let l = f.lines();
        assert_eq!(l.len(), 1, "{l:?}");
        assert_eq!(
            (l[0].0, l[0].1.as_str()),
            (Fmi2Status::Warning as i32, "logStatusWarning")
        );
        f.clear();
        // Events on: the next initialization is logged in logEvents.
        let c = cats(&[c"logEvents"]);
        ok(fns::set_debug_logging::<Toy>(f.c, 1, 1, c.as_ptr()));
        ok(fns::reset::<Toy>(f.c));
        ok(fns::enter_initialization_mode::<Toy>(f.c));
        ok(fns::exit_initialization_mode::<Toy>(f.c));
        assert_eq!(
            f.lines(),
            vec![(
                0,
                "logEvents".to_string(),
                "toy initialized at 0".to_string()
            )]
        );
        f.clear();
        // logCalls: one line per call.
        let c = cats(&[c"logCalls"]);
        ok(fns::set_debug_logging::<Toy>(f.c, 1, 1, c.as_ptr()));
        ok(f.set_real(0, 1.0));
        assert!(
            f.lines()
                .iter()
                .any(|l| l.1 == "logCalls" && l.2 == "fmi2SetReal"),
            "{:?}",
            f.lines()
        );
        // All off: errors are still logged.
        ok(fns::set_debug_logging::<Toy>(f.c, 0, 0, null()));
        f.clear();
        ok(f.set_real(0, 2.0));
        assert!(f.lines().is_empty());
        // An unknown category: an error naming the known ones.
        let c = cats(&[c"logNothing"]);
        assert_eq!(
            fns::set_debug_logging::<Toy>(f.c, 1, 1, c.as_ptr()),
            Fmi2Status::Error
        );
        assert!(f.text().contains("category expected one of logStatusError, logStatusWarning, logEvents, logCalls but was \"logNothing\""), "{}", f.text());
    }
}

#[test]
fn variables_are_checked_by_type_range_and_state() {
    let f = Fmu::in_state(InitializationMode);
    let err = |s: Fmi2Status, needle: &str| {
        assert_eq!(s, Fmi2Status::Error);
        assert!(f.text().contains(needle), "{needle} not in {}", f.text());
        // Back to InitializationMode for the next case.
        f.comp().inst.set_state(InitializationMode);
        f.clear();
    };
    unsafe {
        err(
            f.get_real(999).0,
            "fmi2GetReal: unknown value reference 999",
        );
        err(
            f.get_real(21).0,
            "value reference 21 (steps) is of type Integer but was accessed as Real",
        );
        let mut p: Fmi2String = null();
        err(
            fns::get_string::<Toy>(f.c, &20, 1, &mut p),
            "value reference 20 (x) is of type Real but was accessed as String",
        );
        err(
            f.set_real(0, f64::INFINITY),
            "u (vr 0) must be finite but was inf",
        );
        err(f.set_real(0, 101.0), "u (vr 0) expected <= 100 but was 101");
        err(
            f.set_real(10, -1.0),
            "gain (vr 10) expected >= 0 but was -1",
        );
        err(
            fns::set_values::<Toy, Fmi2Integer>(
                f.c,
                "fmi2SetInteger",
                "Integer",
                &11,
                1,
                &5,
                |x| x as f64,
            ),
            "mode (vr 11) expected one of a = 0, b = 1, c = 2 but was 5",
        );
        err(
            f.set_real(20, 1.0),
            "x (vr 20) is an output and cannot be set",
        );
        err(
            fns::set_string::<Toy>(f.c, &12, 1, &null()),
            "value for vr 12 expected a string but was NULL",
        );
        ok(f.set_real(10, 2.0));
        ok(fns::exit_initialization_mode::<Toy>(f.c));
        assert_eq!(f.set_real(10, 3.0), Fmi2Status::Error);
        assert!(f.text().contains("fmi2SetReal: gain (vr 10) is a fixed parameter: expected Instantiated or InitializationMode but was StepComplete"));
    }
}

#[test]
fn set_arrays_are_atomic_for_every_type() {
    let f = Fmu::in_state(InitializationMode);
    unsafe {
        let vrs = [0, 10];
        let bad = [5.0, -1.0];
        assert_eq!(
            fns::set_values::<Toy, f64>(
                f.c,
                "fmi2SetReal",
                "Real",
                vrs.as_ptr(),
                2,
                bad.as_ptr(),
                |x| x
            ),
            Fmi2Status::Error
        );
        let strs = [c"new".as_ptr(), null()];
        f.comp().inst.set_state(InitializationMode);
        assert_eq!(
            fns::set_string::<Toy>(f.c, [12, 12].as_ptr(), 2, strs.as_ptr()),
            Fmi2Status::Error
        );
        f.comp().inst.set_state(InitializationMode);
        let bools = [1, 1];
        assert_eq!(
            fns::set_values::<Toy, Fmi2Boolean>(
                f.c,
                "fmi2SetBoolean",
                "Boolean",
                [1, 20].as_ptr(),
                2,
                bools.as_ptr(),
                fns::bool_to
            ),
            Fmi2Status::Error
        );
        f.comp().inst.set_state(InitializationMode);
        let ders = ([0, 0], [1, 2], [0.5, 0.5]);
        assert_eq!(
            fns::set_real_input_derivatives::<Toy>(
                f.c,
                ders.0.as_ptr(),
                2,
                ders.1.as_ptr(),
                ders.2.as_ptr()
            ),
            Fmi2Status::Error
        );
        assert!(
            f.text().contains("der(u) order expected 1 but was 2"),
            "{}",
            f.text()
        );
    }
    let inst = &f.comp().inst;
    assert_eq!(
        inst.inputs(),
        &toy::Inputs::default(),
        "no element of a refused array applied"
    );
    assert_eq!(inst.params(), &toy::Params::default());
    assert_eq!(inst.derivatives(), &[None]);
}

#[test]
fn a_get_call_reads_one_view_and_initialization_mode_builds_once() {
    let f = Fmu::in_state(InitializationMode);
    let vrs = [20, 20, 20];
    let mut out = [0.0; 3];
    let counts = || (VIEWS.with(|c| c.get()), INITS.with(|c| c.get()));
    let read = |out: &mut [f64; 3]| unsafe {
        ok(fns::get_values::<Toy, f64>(
            f.c,
            "fmi2GetReal",
            "Real",
            vrs.as_ptr(),
            3,
            out.as_mut_ptr(),
            |x| x,
        ))
    };
    ok(f.set_real(0, 4.0));
    let events = [c"logEvents".as_ptr()];
    unsafe { ok(fns::set_debug_logging::<Toy>(f.c, 1, 1, events.as_ptr())) };
    let before = counts();
    read(&mut out);
    assert_eq!(out, [4.0; 3], "the model as it would be built now");
    assert_eq!(counts(), (before.0 + 1, before.1 + 1));
    assert!(f.lines().is_empty(), "no events of the trial build");
    unsafe { ok(fns::exit_initialization_mode::<Toy>(f.c)) };
    assert_eq!(f.text(), "toy initialized at 0\n", "the real build's event");
    let before = counts();
    read(&mut out);
    assert_eq!(counts(), (before.0 + 1, before.1));
    // A parameter read needs no view.
    let before = counts();
    let (_, gain) = f.get_real(10);
    assert_eq!((gain, counts()), (0.0, before));
}

#[test]
fn steps_check_the_communication_point_and_route_derivatives() {
    let f = Fmu::new();
    unsafe {
        ok(fns::setup_experiment::<Toy>(f.c, 10.0, 1, 12.0));
        assert_eq!(
            fns::setup_experiment::<Toy>(f.c, 0.0, 1, -1.0),
            Fmi2Status::Error
        );
        assert!(f
            .text()
            .contains("stopTime expected >= startTime = 0 but was -1"));
        ok(fns::reset::<Toy>(f.c));
        ok(fns::setup_experiment::<Toy>(f.c, 10.0, 1, 12.0));
        ok(fns::enter_initialization_mode::<Toy>(f.c));
        ok(f.set_real(10, 1.0));
        ok(fns::exit_initialization_mode::<Toy>(f.c));
        ok(f.set_real(0, 1.0));
        ok(fns::set_real_input_derivatives::<Toy>(f.c, &0, 1, &1, &0.5));
        ok(f.step(10.0 + 5e-7, 1.0));
        let m = f.comp().inst.model().unwrap();
        assert_eq!(
            (m.last_der, m.x),
            (Some(0.5), 1.5),
            "x += gain (u + du/dt) h"
        );
        assert_eq!(f.comp().inst.derivatives(), &[None], "used for one step");
        let mut t = 0.0;
        ok(fns::get_real_status::<Toy>(
            f.c,
            FMI2_LAST_SUCCESSFUL_TIME,
            &mut t,
        ));
        assert_eq!(t, 11.0 + 5e-7);
        assert_eq!(f.step(10.0, 1.0), Fmi2Status::Error);
        assert!(f.text().contains("currentCommunicationPoint expected 11.0000005 (the end of the last step) but was 10"), "{}", f.text());
        f.comp().inst.set_state(StepComplete);
        assert_eq!(f.step(t, 1.5), Fmi2Status::Error);
        assert!(f.text().contains(
            "currentCommunicationPoint + communicationStepSize expected <= stopTime = 12"
        ));
        f.comp().inst.set_state(StepComplete);
        ok(f.step(t, 1.0 - 5e-7));
        // A derivative of a discrete input, or of an output, is refused.
        assert_eq!(
            fns::set_real_input_derivatives::<Toy>(f.c, &1, 1, &1, &0.5),
            Fmi2Status::Error
        );
        assert!(f
            .text()
            .contains("value reference 1 (flag) is of type Boolean but was accessed as Real"));
        f.comp().inst.set_state(StepComplete);
        assert_eq!(
            fns::set_real_input_derivatives::<Toy>(f.c, &20, 1, &1, &0.5),
            Fmi2Status::Error
        );
        assert!(f.text().contains("x (vr 20) is not a continuous input"));
    }
}

#[test]
fn warnings_errors_and_panics_of_the_model() {
    let f = Fmu::in_state(StepComplete);
    ok(f.set_real(0, 7.0));
    assert_eq!(f.step(0.0, 1.0), Fmi2Status::Warning);
    assert!(f.text().contains("u = 7 is suspicious"));
    assert_eq!(f.state(), StepComplete);
    ok(f.set_real(0, 99.0));
    assert_eq!(f.step(1.0, 1.0), Fmi2Status::Error);
    assert!(f
        .text()
        .contains("fmi2DoStep: u = 99 expected anything else"));
    assert_eq!(f.time(), 1.0, "a failed step does not advance the time");
    unsafe { ok(fns::reset::<Toy>(f.c)) };
    // A panic in the model: fmi2Fatal, not an unwind across the C boundary.
    let f = Fmu::in_state(StepComplete);
    ok(f.set_real(0, 13.0));
    assert_eq!(f.step(0.0, 1.0), Fmi2Status::Fatal);
    assert!(
        f.text()
            .contains("fmi2DoStep: internal error (panic): toy panic at u = 13"),
        "{}",
        f.text()
    );
    assert_eq!(f.state(), Error);
    unsafe { ok(fns::reset::<Toy>(f.c)) };
    // A model that fails to initialize.
    let f = Fmu::in_state(InitializationMode);
    unsafe {
        let v = [1];
        ok(fns::set_values::<Toy, Fmi2Boolean>(
            f.c,
            "fmi2SetBoolean",
            "Boolean",
            &13,
            1,
            v.as_ptr(),
            fns::bool_to,
        ));
        let (s, _) = f.get_real(20);
        assert_eq!(s, Fmi2Status::Error);
        assert!(
            f.text()
                .contains("x (vr 20) cannot be computed yet: fail_init (vr 13) is set"),
            "{}",
            f.text()
        );
        f.comp().inst.set_state(InitializationMode);
        assert_eq!(fns::exit_initialization_mode::<Toy>(f.c), Fmi2Status::Error);
        assert!(f.comp().inst.model().is_none());
    }
}

/// Serialize a state of `f` through the C functions.
fn serialize(f: &Fmu, s: Fmi2FmuState) -> Vec<u8> {
    let mut n = 0;
    unsafe {
        ok(fns::serialized_fmu_state_size::<Toy>(f.c, s, &mut n));
        let mut b = vec![0 as Fmi2Byte; n];
        assert_eq!(
            fns::serialize_fmu_state::<Toy>(f.c, s, b.as_mut_ptr(), n - 1),
            Fmi2Status::Error
        );
        f.comp().inst.set_state(StepComplete);
        ok(fns::serialize_fmu_state::<Toy>(f.c, s, b.as_mut_ptr(), n));
        b.into_iter().map(|x| x as u8).collect()
    }
}

#[test]
fn fmu_states_round_trip_in_memory_and_as_bytes() {
    let f = Fmu::in_state(StepComplete);
    ok(f.set_real(0, 3.0));
    ok(f.step(0.0, 1.0));
    let mut s = null_mut();
    unsafe { ok(fns::get_fmu_state::<Toy>(f.c, &mut s)) };
    let bytes = serialize(&f, s);
    ok(f.step(1.0, 1.0));
    let after = (f.get_real(20).1, f.time());
    unsafe {
        ok(fns::set_fmu_state::<Toy>(f.c, s));
        assert_eq!(f.time(), 1.0);
        ok(f.step(1.0, 1.0));
        assert_eq!((f.get_real(20).1, f.time()), after);
        // The same through bytes, into the handle that exists.
        ok(fns::de_serialize_fmu_state::<Toy>(
            f.c,
            bytes.as_ptr() as *const Fmi2Byte,
            bytes.len(),
            &mut s,
        ));
        ok(fns::set_fmu_state::<Toy>(f.c, s));
        ok(f.step(1.0, 1.0));
        assert_eq!((f.get_real(20).1, f.time()), after);
        // fmi2GetFMUstate into an existing handle overwrites it.
        ok(fns::get_fmu_state::<Toy>(f.c, &mut s));
        ok(fns::set_fmu_state::<Toy>(f.c, s));
        assert_eq!(f.time(), 2.0);
        ok(fns::free_fmu_state::<Toy>(f.c, &mut s));
        assert!(s.is_null());
        ok(fns::free_fmu_state::<Toy>(f.c, &mut s)); // freeing NULL is a no-op
    }
    // A state taken before initialization restores the parameters and inputs.
    let g = Fmu::in_state(Instantiated);
    ok(g.set_real(10, 2.5));
    let mut s = null_mut();
    unsafe { ok(fns::get_fmu_state::<Toy>(g.c, &mut s)) };
    let b = serialize(&g, s);
    unsafe {
        ok(fns::reset::<Toy>(g.c));
        let mut s2 = null_mut();
        ok(fns::de_serialize_fmu_state::<Toy>(
            g.c,
            b.as_ptr() as *const Fmi2Byte,
            b.len(),
            &mut s2,
        ));
        ok(fns::set_fmu_state::<Toy>(g.c, s2));
        assert_eq!(g.comp().inst.params().gain, 2.5);
        ok(fns::free_fmu_state::<Toy>(g.c, &mut s));
        ok(fns::free_fmu_state::<Toy>(g.c, &mut s2));
    }
}

#[test]
fn foreign_pointers_and_bad_bytes_are_refused() {
    let f = Fmu::in_state(StepComplete);
    let mut foreign = [0u64; 16];
    let p = foreign.as_mut_ptr() as Fmi2FmuState;
    unsafe {
        assert_eq!(fns::set_fmu_state::<Toy>(f.c, p), Fmi2Status::Error);
        assert!(f.text().contains(
            "fmi2SetFMUstate: FMUstate expected a state of this FMU but was a foreign pointer"
        ));
        let mut q = p;
        assert_eq!(fns::free_fmu_state::<Toy>(f.c, &mut q), Fmi2Status::Error);
        assert_eq!(q, p, "a foreign pointer is not freed");
        assert_eq!(
            fns::set_fmu_state::<Toy>(f.c, null_mut()),
            Fmi2Status::Error
        );
        assert!(f
            .text()
            .contains("FMUstate expected a state from fmi2GetFMUstate but was NULL"));
    }
    let f = Fmu::in_state(StepComplete);
    let good = f.comp().inst.state_bytes().unwrap();
    let inst = &f.comp().inst;
    assert!(inst.snapshot_from_bytes(&good).is_ok());
    let refused = |b: &[u8], needle: &str| match inst.snapshot_from_bytes(b) {
        Ok(s) => panic!("accepted ({needle}): {s:?}"),
        Err(e) => assert!(e.contains(needle), "{needle} not in {e}"),
    };
    let with = |i: usize, x: u8| {
        let mut b = good.clone();
        b[i] = x;
        b
    };
    refused(&with(0, b'X'), "expected to start with \"DRINSFMU\"");
    refused(&with(8, 3), "layout version expected 5 but was 3");
    refused(
        &with(12, 6),
        "FMU state version of Toy expected 7 but was 6",
    );
    refused(&with(20, b'Z'), "different GUID");
    refused(&good[..good.len() - 1], "cannot be decoded");
    refused(&[good.as_slice(), &[0]].concat(), "trailing bytes");
    // The state byte says Instantiated but a model is saved.
    refused(
        &with(54, 0),
        "state Instantiated expected no model but there is one",
    );
    // x = NaN is refused by the model's own check. The body ends with the
    // saved part: Some-tag, x (8 bytes), steps (4), last_der = None (1).
    let mut b = good.clone();
    let n = b.len();
    b[n - 13..n - 5].copy_from_slice(&f64::NAN.to_le_bytes());
    refused(&b, "x = NaN expected finite");
    // More than 16 MiB is refused before decoding.
    refused(&vec![0; (16 << 20) + 1], "expected at most 16777216 bytes");
}

#[test]
fn a_state_too_large_to_read_back_is_refused_when_taken() {
    let f = Fmu::in_state(Instantiated);
    let big = CString::new(vec![b'a'; 16 << 20]).unwrap();
    unsafe {
        ok(fns::set_string::<Toy>(f.c, &12, 1, &big.as_ptr()));
        let mut s = null_mut();
        assert_eq!(fns::get_fmu_state::<Toy>(f.c, &mut s), Fmi2Status::Error);
        assert!(s.is_null());
        assert!(
            f.text().contains("fmi2GetFMUstate: FMU state of 16777"),
            "{}",
            f.text()
        );
        assert!(f.text().contains("expected at most 16777216 bytes"));
    }
}

#[test]
fn identity_check_finds_inconsistent_tables() {
    Toy::identity().check().unwrap();
    let bad = |rows: Vec<drins_fmi2_shell::Var<Toy>>, needle: &str| {
        let id = drins_fmi2_shell::Identity::<Toy> {
            vars: drins_fmi2_shell::Table(Box::leak(rows.into_boxed_slice())),
            model_name: "Toy",
            model_identifier: "Toy",
            description: "",
            generation_tool: "",
            source: "",
            can_interpolate_inputs: false,
            units: &[],
            log_categories: drins_fmi2_shell::xml::LOG_CATEGORIES,
            default_experiment: (0.0, 1.0, 1.0),
            behaviour_html: "",
            annotate: |_| None,
            guid: Default::default(),
        };
        let e = id.check().unwrap_err();
        assert!(e.contains(needle), "{needle} not in {e}");
    };
    let v = toy::VARS;
    bad(
        vec![v[0], v[2], v[0]],
        "u (vr 0): name or value reference used twice",
    );
    bad(
        vec![drins_fmi2_shell::Var {
            unit: Some("m"),
            ..v[0]
        }],
        "unit m is not declared",
    );
    bad(
        vec![drins_fmi2_shell::Var {
            ty: drins_fmi2_shell::Type::Real,
            ..v[4]
        }],
        "a String row needs a String accessor",
    );
    bad(
        vec![drins_fmi2_shell::Var {
            ty: drins_fmi2_shell::Type::Integer,
            ..v[0]
        }],
        "a continuous input must be Real",
    );
    bad(
        vec![drins_fmi2_shell::Var {
            max: Some(3.0),
            ..v[3]
        }],
        "min/max expected 0/2",
    );
    bad(
        vec![drins_fmi2_shell::Var {
            min: Some(1.0),
            ..v[2]
        }],
        "gain (vr 10) expected >= 1 but was 0",
    );
}
