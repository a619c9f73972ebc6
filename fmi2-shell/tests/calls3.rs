//! The FMI 3.0 front driven through its entry-point bodies with the toy
//! model: instantiation and its refusals, logging (nothing with loggingOn =
//! false), the FMI 3.0 type names, `time`, the intermediate update of
//! fmi3DoStep (the secant derivative, bit for bit the FMI 2.0 step with that
//! derivative), the input clock (one pulse per activation, its status, in an
//! FMU state), fmi3DoStep's out-arguments, FMU states that cross neither
//! versions nor models, and panics (fmi3Fatal, then only fmi3FreeInstance).

#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

mod toy;

use drins_fmi2_shell::fmi3::fns;
use drins_fmi2_shell::fmi3::types::*;
use drins_fmi2_shell::{fns as fns2, ClockState, FmiState, Model};
use std::ffi::{c_void, CString};
use std::path::PathBuf;
use std::ptr::{null, null_mut};
use toy::{Env, Fmu, Fmu3, Master, Toy};
use FmiState::*;

fn ok(s: Fmi3Status) {
    assert_eq!(s, Fmi3Status::Ok);
}

/// An instance in Step Mode (no Event Mode) with `required` intermediate variables.
fn stepping(required: &[u32]) -> Fmu3 {
    let f = Fmu3::new(false, required);
    unsafe {
        ok(fns::enter_initialization_mode::<Toy>(f.c, 0.0, 0, 0.0));
        assert_eq!(f.set_f64(10, 1.0), Fmi3Status::Ok, "{}", f.text());
        ok(fns::exit_initialization_mode::<Toy>(f.c));
    }
    assert_eq!(f.state(), StepComplete);
    f
}

#[test]
fn instantiation_checks_its_arguments_and_other_interface_types_are_refused() {
    let env = Box::<Env>::default();
    let e = &*env as *const Env as *mut c_void;
    let token = CString::new(Toy::identity().instantiation_token()).unwrap();
    assert_ne!(
        Toy::identity().instantiation_token(),
        Toy::identity().guid(),
        "the token hashes the FMI 3.0 description"
    );
    let logger = Some(toy_log());
    let inst = |name: &std::ffi::CStr, tok: *const i8, req: &[u32], update: bool| unsafe {
        fns::instantiate_co_simulation::<Toy>(
            name.as_ptr(),
            tok,
            null(),
            0,
            0,
            req.as_ptr(),
            req.len(),
            e,
            logger,
            update.then_some(noop_update as Fmi3IntermediateUpdateCallback),
        )
    };
    assert!(inst(c" ", token.as_ptr(), &[], false).is_null());
    assert!(inst(c"t", c"{wrong}".as_ptr(), &[], false).is_null());
    assert!(inst(c"t", null(), &[], false).is_null());
    assert!(inst(c"t", token.as_ptr(), &[1], true).is_null());
    assert!(inst(c"t", token.as_ptr(), &[0], false).is_null());
    unsafe {
        assert!(fns::instantiate_other::<Toy>(
            "fmi3InstantiateModelExchange",
            "Model Exchange",
            e,
            logger
        )
        .is_null());
    }
    let c = inst(c"t", token.as_ptr(), &[0], true);
    assert!(!c.is_null());
    unsafe { fns::free_instance::<Toy>(c) };
    let text = env.texts();
    assert_eq!(
        text.len(),
        6,
        "one line per refusal, even with loggingOn = false: {text:?}"
    );
    for (line, needle) in text.iter().zip([
        "instanceName expected a non-empty string",
        "instantiationToken expected {",
        "but was NULL",
        "requiredIntermediateVariables expected continuous inputs (intermediateUpdate = true) but names vr 1",
        "requiredIntermediateVariables expected none without an intermediateUpdate callback but names vr 0",
        "fmi3InstantiateModelExchange: Toy is a Co-Simulation FMU: Model Exchange is not supported",
    ]) {
        assert!(line.contains(needle), "{needle} not in {line}");
    }
    // resourcePath: a native path, or a file: URI.
    assert_eq!(
        fns::resource_dir(Some("/tmp/x/resources/".into())),
        Some(PathBuf::from("/tmp/x/resources/"))
    );
    assert_eq!(
        fns::resource_dir(Some("file:///tmp/a%20b".into())),
        Some(PathBuf::from("/tmp/a b"))
    );
    assert_eq!(fns::resource_dir(Some(String::new())), None);
}

unsafe extern "C" fn log_lines(
    env: *mut c_void,
    status: Fmi3Status,
    cat: Fmi3String,
    msg: Fmi3String,
) {
    let env = &*(env as *const Env);
    let s = |p: Fmi3String| std::ffi::CStr::from_ptr(p).to_string_lossy().into_owned();
    env.lines
        .lock()
        .unwrap()
        .push((status as i32, s(cat), s(msg)));
}

fn toy_log() -> Fmi3LogMessageCallback {
    log_lines
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn noop_update(
    _: *mut c_void,
    _: f64,
    _: Fmi3Boolean,
    _: Fmi3Boolean,
    _: Fmi3Boolean,
    _: Fmi3Boolean,
    _: *mut Fmi3Boolean,
    _: *mut f64,
) {
}

#[test]
fn logging_off_means_no_logger_call_and_on_means_every_category() {
    let env = Box::<Env>::default();
    let token = CString::new(Toy::identity().instantiation_token()).unwrap();
    let c = unsafe {
        fns::instantiate_co_simulation::<Toy>(
            c"quiet".as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            null(),
            0,
            &*env as *const Env as *mut c_void,
            Some(toy_log()),
            None,
        )
    };
    let mut x = 0.0;
    unsafe {
        ok(fns::enter_initialization_mode::<Toy>(c, 0.0, 0, 0.0));
        ok(fns::exit_initialization_mode::<Toy>(c));
        let u7 = 7.0;
        ok(fns::set_values::<Toy, f64>(
            c,
            "fmi3SetFloat64",
            "Float64",
            &0,
            1,
            &u7,
            1,
            |x| x,
        ));
        let (mut a, mut b, mut d, mut t) = (0, 0, 0, 0.0);
        assert_eq!(
            fns::do_step::<Toy>(c, 0.0, 1.0, &mut a, &mut b, &mut d, &mut t),
            Fmi3Status::Warning
        );
        assert_eq!(
            fns::get_values::<Toy, f64>(c, "fmi3GetFloat64", "Float64", &555, 1, &mut x, 1, |x| x),
            Fmi3Status::Error
        );
    }
    assert!(
        env.lines.lock().unwrap().is_empty(),
        "loggingOn = false: the logger is never called"
    );
    unsafe {
        // Switched on: every category, logCalls included.
        ok(fns::set_debug_logging::<Toy>(c, 1, 0, null()));
        ok(fns::reset::<Toy>(c));
        fns::free_instance::<Toy>(c);
    }
    let lines = env.lines.lock().unwrap().clone();
    assert!(
        lines
            .iter()
            .any(|l| l.1 == "logCalls" && l.2 == "fmi3Reset"),
        "{lines:?}"
    );
    // loggingOn = true at instantiation (the toy master then switches logCalls off).
    let f = Fmu3::new(false, &[]);
    unsafe { ok(fns::enter_initialization_mode::<Toy>(f.c, 0.0, 0, 0.0)) };
    assert!(f.lines().is_empty());
    unsafe { ok(fns::exit_initialization_mode::<Toy>(f.c)) };
    assert_eq!(
        f.lines(),
        vec![(0, "logEvents".into(), "toy initialized at 0".into())]
    );
}

#[test]
fn types_have_their_fmi3_names_and_time_is_read_only() {
    let f = stepping(&[]);
    let err = |s: Fmi3Status, needle: &str| {
        assert_eq!(s, Fmi3Status::Error, "{needle}");
        assert!(f.text().contains(needle), "{needle} not in {}", f.text());
        assert_eq!(f.state(), Error);
        f.comp().inst.set_state(StepComplete);
        f.clear();
    };
    let ok = |s: Fmi3Status| assert_eq!(s, Fmi3Status::Ok, "{}", f.text());
    unsafe {
        err(
            f.get_i32(20).0,
            "fmi3GetInt32: value reference 20 (x) is of type Float64 but was accessed as Int32",
        );
        err(
            f.get_f64(21).0,
            "value reference 21 (steps) is of type Int32 but was accessed as Float64",
        );
        let mut y = 0f32;
        err(
            fns::get_values::<Toy, f32>(f.c, "fmi3GetFloat32", "Float32", &20, 1, &mut y, 1, |x| {
                x as f32
            }),
            "value reference 20 (x) is of type Float64 but was accessed as Float32",
        );
        err(
            fns::set_values::<Toy, i64>(f.c, "fmi3SetInt64", "Int64", &11, 1, &1, 1, |x| x as f64),
            "fmi3SetInt64: value reference 11 (mode) is of type Int32 but was accessed as Int64",
        );
        let mut two = [0.0; 2];
        err(
            fns::get_values::<Toy, f64>(
                f.c,
                "fmi3GetFloat64",
                "Float64",
                &20,
                1,
                two.as_mut_ptr(),
                2,
                |x| x,
            ),
            "nValues expected 1 (one per value reference: every variable is a scalar) but was 2",
        );
        err(
            f.set_f64(99, 1.0),
            "time (vr 99) is the independent variable and cannot be set",
        );
        err(
            f.get_i32(99).0,
            "value reference 99 (time) is of type Float64 but was accessed as Int32",
        );
        err(
            f.get_f64(98).0,
            "value reference 98 (tick) is of type Clock but was accessed as Float64",
        );
        let mut p: Fmi3String = null();
        err(
            fns::get_string::<Toy>(f.c, &98, 1, &mut p, 1),
            "(tick) is of type Clock but was accessed as String",
        );
        err(f.set_f64(10, 2.0), "gain (vr 10) is a fixed parameter: expected Instantiated or InitializationMode but was StepMode");
        ok(f.step(0.0, 2.5));
        // time, read with the table's rows in one call.
        let vrs = [20, 99, 0];
        let mut out = [0.0; 3];
        ok(fns::get_values::<Toy, f64>(
            f.c,
            "fmi3GetFloat64",
            "Float64",
            vrs.as_ptr(),
            3,
            out.as_mut_ptr(),
            3,
            |x| x,
        ));
        assert_eq!(out[1], 2.5);
        let mut z = [0u8; 1];
        ok(fns::get_values::<Toy, u8>(
            f.c,
            "fmi3GetBoolean",
            "Boolean",
            &1,
            1,
            z.as_mut_ptr(),
            1,
            fns::bool_from,
        ));
        assert_eq!(z[0], 0);
        let mut s: Fmi3String = null();
        ok(fns::get_string::<Toy>(f.c, &12, 1, &mut s, 1));
        assert_eq!(std::ffi::CStr::from_ptr(s).to_str().unwrap(), "");
    }
}

#[test]
fn the_intermediate_update_gives_the_secant_bit_for_bit_the_fmi2_derivative() {
    // FMI 3.0: u(0) = 1.25, the master gives u(h) = 3.5 in the update at t + h.
    let f = stepping(&[0]);
    ok(f.set_f64(0, 1.25));
    *f.env.on_update.borrow_mut() = Some(Box::new(|c, _t| unsafe {
        let u = 3.5;
        assert_eq!(
            fns::set_values::<Toy, f64>(c, "fmi3SetFloat64", "Float64", &0, 1, &u, 1, |x| x),
            Fmi3Status::Ok
        );
    }));
    let h = 0.3;
    let (s, flags, last) = f.step_out(0.0, h);
    assert_eq!(
        (s, flags, last),
        (Fmi3Status::Ok, [0, 0, 0], h),
        "{}",
        f.text()
    );
    assert_eq!(*f.env.updates.borrow(), vec![h], "one update, at t + h");
    let m = f.comp().inst.model().unwrap().clone();
    assert_eq!(m.last_der, Some((3.5 - 1.25) / h));
    assert_eq!(
        f.get_f64(0).1,
        3.5,
        "the input holds u(t + h) after the step"
    );
    assert!(f.comp().inst.derivatives().iter().all(|d| d.is_none()));
    // FMI 2.0 with the same derivative: the same model bit for bit.
    let g = Fmu::in_state(StepComplete);
    unsafe {
        g.comp().inst.reset();
        let gain = 1.0;
        assert_eq!(fns2::enter_initialization_mode::<Toy>(g.c), Fmi3Status::Ok);
        assert_eq!(g.set_real(10, gain), Fmi3Status::Ok);
        assert_eq!(fns2::exit_initialization_mode::<Toy>(g.c), Fmi3Status::Ok);
        assert_eq!(g.set_real(0, 1.25), Fmi3Status::Ok);
        let d = (3.5 - 1.25) / h;
        assert_eq!(
            fns2::set_real_input_derivatives::<Toy>(g.c, &0, 1, &1, &d),
            Fmi3Status::Ok
        );
        assert_eq!(g.step(0.0, h), Fmi3Status::Ok);
    }
    assert_eq!(g.comp().inst.model().unwrap().x.to_bits(), m.x.to_bits());
    // An update that sets nothing: no derivative (the model holds u).
    *f.env.on_update.borrow_mut() = None;
    ok(f.step(h, 0.2));
    assert_eq!(f.comp().inst.model().unwrap().last_der, None);
    // A discrete input set in the update is refused, and the step with it.
    *f.env.on_update.borrow_mut() = Some(Box::new(|c, _| unsafe {
        let l = 1.0;
        assert_eq!(
            fns::set_values::<Toy, f64>(c, "fmi3SetFloat64", "Float64", &2, 1, &l, 1, |x| x),
            Fmi3Status::Error
        );
    }));
    let t = f.time();
    let (s, _, last) = f.step_out(t, 1.0);
    assert_eq!((s, last), (Fmi3Status::Error, t));
    assert!(
        f.text()
            .contains("level (vr 2) expected a continuous input in requiredIntermediateVariables"),
        "{}",
        f.text()
    );
    assert!(f.text().contains("fmi3DoStep (after intermediateUpdate): Illegal call sequence: expected state IntermediateUpdateMode but was Terminated (after an error)"), "{}", f.text());
    // Without requiredIntermediateVariables there is no callback.
    let g = stepping(&[]);
    ok(g.step(0.0, 1.0));
    assert!(g.env.updates.borrow().is_empty());
}

#[test]
fn an_input_clock_pulses_its_input_once_per_activation() {
    let f = Fmu3::in_state(EventMode);
    let update = |f: &Fmu3| unsafe {
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (0, 0, 0, 0, 0, 0.0);
        fns::update_discrete_states::<Toy>(f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t)
    };
    let clock = |f: &Fmu3| {
        let mut x = 7u8;
        let s = unsafe { fns::get_clock::<Toy>(f.c, &98, 1, &mut x) };
        (s, x)
    };
    unsafe {
        ok(update(&f));
        ok(fns::enter_step_mode::<Toy>(f.c));
        for k in 0..3 {
            let t = f.time();
            ok(fns::enter_event_mode::<Toy>(f.c));
            assert_eq!(clock(&f), (Fmi3Status::Ok, 0));
            if k != 1 {
                ok(f.set_f64(2, 10.0 + k as f64));
                ok(fns::set_clock::<Toy>(f.c, &98, 1, &1));
                assert_eq!(clock(&f), (Fmi3Status::Ok, 1));
                assert!(f.comp().inst.inputs().flag, "pulsed at the activation");
            }
            ok(update(&f));
            assert_eq!(clock(&f), (Fmi3Status::Ok, 0), "deactivated by the FMU");
            ok(fns::enter_step_mode::<Toy>(f.c));
            ok(f.step(t, 1.0));
            assert!(!f.comp().inst.inputs().flag, "the pulse ends with the step");
            ok(f.step(t + 1.0, 1.0));
        }
        let m = f.comp().inst.model().unwrap();
        assert_eq!(
            (m.edges, m.last_level),
            (2, 12.0),
            "one edge per activation, at its step"
        );
        // A clock cannot be deactivated once active; setting it in Step Mode is illegal.
        ok(fns::enter_event_mode::<Toy>(f.c));
        ok(fns::set_clock::<Toy>(f.c, &98, 1, &0));
        ok(fns::set_clock::<Toy>(f.c, &98, 1, &1));
        assert_eq!(fns::set_clock::<Toy>(f.c, &98, 1, &0), Fmi3Status::Error);
        assert!(
            f.text()
                .contains("tick (vr 98) expected fmi3ClockActive (canBeDeactivated = false)"),
            "{}",
            f.text()
        );
        f.comp().inst.set_state(EventMode);
        assert_eq!(fns::set_clock::<Toy>(f.c, &20, 1, &1), Fmi3Status::Error);
        assert!(f
            .text()
            .contains("value reference 20 (x) is of type Float64 but was accessed as Clock"));
    }
}

#[test]
fn a_state_with_an_active_clock_replays_bit_for_bit() {
    let f = Fmu3::in_state(EventMode);
    unsafe {
        ok(fns::enter_step_mode::<Toy>(f.c));
        ok(f.set_f64(0, 2.0));
        ok(f.step(0.0, 1.0));
        ok(fns::enter_event_mode::<Toy>(f.c));
        ok(f.set_f64(2, 4.5));
        ok(fns::set_clock::<Toy>(f.c, &98, 1, &1));
    }
    assert_eq!(f.comp().inst.lifecycle().clocks, vec![ClockState::Active]);
    let mut s = null_mut();
    unsafe { ok(fns::get_fmu_state::<Toy>(f.c, &mut s)) };
    let bytes = f.comp().inst.state_bytes().unwrap();
    let run = |f: &Fmu3| unsafe {
        ok(fns::enter_step_mode::<Toy>(f.c));
        ok(f.step(1.0, 1.0));
        ok(f.step(2.0, 1.0));
        let m = f.comp().inst.model().unwrap();
        (
            m.x.to_bits(),
            m.edges,
            m.last_level,
            f.comp().inst.inputs().flag,
        )
    };
    let first = run(&f);
    assert_eq!(first.1, 1);
    unsafe {
        ok(fns::set_fmu_state::<Toy>(f.c, s));
        assert_eq!(f.state(), EventMode);
        assert_eq!(run(&f), first, "in memory");
        let mut s2 = null_mut();
        ok(fns::deserialize_fmu_state::<Toy>(
            f.c,
            bytes.as_ptr(),
            bytes.len(),
            &mut s2,
        ));
        ok(fns::set_fmu_state::<Toy>(f.c, s2));
        assert_eq!(run(&f), first, "through bytes");
        ok(fns::free_fmu_state::<Toy>(f.c, &mut s));
        ok(fns::free_fmu_state::<Toy>(f.c, &mut s2));
    }
    // A new instance restores it too, and an instance without Event Mode refuses it.
    let g = Fmu3::new(true, &[]);
    g.comp().inst.restore_bytes(&bytes).unwrap();
    assert_eq!(run(&g), first);
    let h = Fmu3::new(false, &[]);
    let e = h.comp().inst.snapshot_from_bytes(&bytes).unwrap_err();
    assert!(
        e.contains("state EventMode expected eventModeUsed = true"),
        "{e}"
    );
}

#[test]
fn states_cross_neither_versions_nor_models() {
    let f3 = Fmu3::in_state(StepComplete);
    let f2 = Fmu::in_state(StepComplete);
    let b3 = f3.comp().inst.state_bytes().unwrap();
    let b2 = f2.comp().inst.state_bytes().unwrap();
    assert_eq!(&b3[..8], b"DRINSFMU");
    assert_eq!(
        &b3[16..54],
        Toy::identity().instantiation_token().as_bytes()
    );
    let e = f2.comp().inst.snapshot_from_bytes(&b3).unwrap_err();
    assert!(
        e.contains("different GUID (or by the FMI 3.0 front)"),
        "{e}"
    );
    let e = f3.comp().inst.snapshot_from_bytes(&b2).unwrap_err();
    assert!(
        e.contains("different instantiationToken (or by the FMI 2.0 front)"),
        "{e}"
    );
    // A handle of one version is refused by the other.
    let mut s2 = null_mut();
    unsafe {
        assert_eq!(fns2::get_fmu_state::<Toy>(f2.c, &mut s2), Fmi3Status::Ok);
        assert_eq!(fns::set_fmu_state::<Toy>(f3.c, s2), Fmi3Status::Error);
        assert!(f3.text().contains("fmi3SetFMUState: FMUstate expected a state of this FMU but was one of another model or FMI version"));
        assert_eq!(fns2::free_fmu_state::<Toy>(f2.c, &mut s2), Fmi3Status::Ok);
        assert_eq!(
            fns::set_fmu_state::<Toy>(f3.c, null_mut()),
            Fmi3Status::Error
        );
        assert!(f3
            .text()
            .contains("FMUstate expected a state from fmi3GetFMUState but was NULL"));
    }
    // A decoded FMI 3.0 state in a state of FMI 2.0 only is refused.
    let mut b = b3.clone();
    b[54] = 3; // StepFailed
    let e = f3.comp().inst.snapshot_from_bytes(&b).unwrap_err();
    assert!(e.contains("state StepFailed expected one of"), "{e}");
}

#[test]
fn do_step_writes_its_out_arguments_and_refuses_null_ones() {
    let f = stepping(&[]);
    assert_eq!(f.step_out(0.0, 2.0), (Fmi3Status::Ok, [0, 0, 0], 2.0));
    let (s, flags, last) = f.step_out(5.0, 1.0);
    assert_eq!(
        (s, flags, last),
        (Fmi3Status::Error, [0, 0, 0], 2.0),
        "the time reached"
    );
    assert!(f.text().contains(
        "fmi3DoStep: currentCommunicationPoint expected 2 (the end of the last step) but was 5"
    ));
    let g = stepping(&[]);
    let (mut a, mut b, mut c) = (0, 0, 0);
    let s = unsafe { fns::do_step::<Toy>(g.c, 0.0, 1.0, &mut a, &mut b, &mut c, null_mut()) };
    assert_eq!(s, Fmi3Status::Error);
    assert!(g
        .text()
        .contains("fmi3DoStep: lastSuccessfulTime expected a non-NULL pointer but was NULL"));
    let s =
        unsafe { fns::do_step::<Toy>(null_mut(), 0.0, 1.0, &mut a, &mut b, &mut c, null_mut()) };
    assert_eq!(s, Fmi3Status::Error, "a NULL instance");
}

#[test]
fn a_panic_is_fatal_and_leaves_only_free_instance() {
    let f = stepping(&[]);
    ok(f.set_f64(0, 13.0));
    assert_eq!(f.step(0.0, 1.0), Fmi3Status::Fatal);
    assert!(
        f.text()
            .contains("fmi3DoStep: internal error (panic): toy panic at u = 13"),
        "{}",
        f.text()
    );
    assert_eq!(f.state(), Fatal);
    unsafe {
        assert_eq!(fns::reset::<Toy>(f.c), Fmi3Status::Error);
        assert_eq!(f.get_f64(20).0, Fmi3Status::Error);
        let mut s = null_mut();
        assert_eq!(fns::get_fmu_state::<Toy>(f.c, &mut s), Fmi3Status::Error);
    }
    assert_eq!(f.state(), Fatal);
    assert!(f.text().contains("fmi3Reset: Illegal call sequence: expected state Instantiated or ConfigurationMode or InitializationMode or EventMode or StepMode or IntermediateUpdateMode or Terminated or Terminated (after an error) but was Fatal"), "{}", f.text());
}

#[test]
fn the_fmi3_additions_are_checked_against_the_table() {
    Toy::identity().check_fmi3().unwrap();
    let xml = Toy::identity().fmi3_model_description();
    for needle in [
        r#"<Float64 name="time" valueReference="99" description="Simulation time" causality="independent" variability="continuous"/>"#,
        r#"<Clock name="tick" valueReference="98" description="Pulses flag" causality="input" variability="discrete" intervalVariability="triggered"/>"#,
        r#"name="level" valueReference="2" description="A discrete input read at the edges of flag" causality="input" variability="discrete" clocks="98" start="0"/>"#,
        r#"name="u" valueReference="0" description="Input" causality="input" variability="continuous" intermediateUpdate="true" min="-100" max="100" start="0"/>"#,
        r#"<Int32 name="mode" valueReference="11" description="Mode: a = 0, b = 1, c = 2" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>"#,
        "<String name=\"label\" valueReference=\"12\" description=\"Label\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">\n      <Start value=\"\"/>\n    </String>",
        r#"<Output valueReference="20" dependencies=""/>"#,
        r#"<InitialUnknown valueReference="20"/>"#,
        r#"<Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal"/>"#,
        r#"providesIntermediateUpdate="true""#,
        r#"hasEventMode="true""#,
    ] {
        assert!(xml.contains(needle), "{needle} not in\n{xml}");
    }
    let token = Toy::identity().instantiation_token();
    assert!(xml.contains(&format!(r#"instantiationToken="{token}""#)));
    assert_eq!(
        drins_fmi2_shell::xml::guid_of(&Toy::identity().fmi3_model_description_unhashed()),
        token
    );
}
