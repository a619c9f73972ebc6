//! E1: the FMU's health outputs `status` (Integer: 0 ok, 1 warning, 2 error)
//! and `status.message` (String), kept by the shell for every model and
//! readable in every state a get is allowed in, Error included, through the
//! C entry points of both versions. ecos ignores every FMU error (rc 0,
//! outputs 0.0, stale or plausible, the message only at its debug log
//! level); an engine's user sees these like any output.

use drins_fmi2_shell::fuzz;
use drins_fmi2_shell::types::*;
use drins_fmu::{vars, xml, DualAxisIns};
use std::ffi::{c_char, CStr, CString};
use std::ptr::{null, null_mut};

drins_fmi2_shell::export_fmi2!(DualAxisIns);
drins_fmi2_shell::export_fmi3!(DualAxisIns);
use fmi2_exports::*;
use fmi3_exports::*;

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

/// An FMI 2.0 instance in InitializationMode (no logger).
fn instance() -> Fmi2Component {
    let c = fuzz::instantiate_fmi2::<DualAxisIns>("status");
    assert!(!c.is_null());
    // SAFETY: a live instance; the test frees it.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
    }
    c
}

/// `status` and `status.message` of an FMI 2.0 instance, each read alone.
fn health(c: Fmi2Component) -> (i32, String) {
    // SAFETY: a live instance of DualAxisINS.
    unsafe { fuzz::health_fmi2::<DualAxisIns>(c) }.expect("status and status.message read")
}

fn set_real(c: Fmi2Component, name: &str, x: f64) -> Status {
    let r = vr(name);
    // SAFETY: one value reference and one value.
    unsafe { fmi2SetReal(c, &r, 1, &x) }
}

/// A refused parameter puts the instance in Error: status 2 with the
/// refusal's message, kept through the illegal calls an engine makes after
/// it; the outputs still answer (from the parameters it kept), and
/// fmi2Reset clears it.
#[test]
fn a_refused_parameter_reads_status_2_and_its_message_in_every_later_state() {
    let c = instance();
    assert_eq!(health(c), (0, String::new()));
    assert_eq!(set_real(c, "imu.rate", -5.0), Status::Error);
    let (level, msg) = health(c);
    assert_eq!(level, 2);
    assert!(
        msg.starts_with("fmi2SetReal: ") && msg.contains("imu.rate") && msg.contains("-5"),
        "{msg}"
    );
    // SAFETY: a live instance; arrays of the stated lengths.
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(c), Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), Status::Error);
        assert_eq!(
            health(c),
            (2, msg.clone()),
            "the cause, not the illegal calls after it"
        );
        let (radial, count) = (vr("error.radial"), vr("reset.count"));
        let mut x = f64::NAN;
        assert_eq!(fmi2GetReal(c, &radial, 1, &mut x), Status::Ok);
        assert_eq!(x, 0.0);
        let both = [count, vr("status")];
        let mut n = [-1; 2];
        assert_eq!(
            fmi2GetInteger(c, both.as_ptr(), 2, n.as_mut_ptr()),
            Status::Ok
        );
        assert_eq!(n, [0, 2]);
        assert_eq!(fmi2Reset(c), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(health(c), (0, String::new()));
        fmi2FreeInstance(c);
    }
}

/// A configuration refused at fmi2ExitInitializationMode leaves no model:
/// in Error the outputs that cannot be computed read NaN (Integers 0) with
/// fmi2Warning, so that one get of every output still answers, status
/// included.
#[test]
fn outputs_of_an_instance_that_failed_to_initialize_still_answer_with_status() {
    let c = instance();
    // SAFETY: a live instance; arrays of the stated lengths.
    unsafe {
        let method = vr("reset.method");
        assert_eq!(fmi2SetInteger(c, &method, 1, &2), Status::Ok);
        assert_eq!(set_real(c, "reset.t1", 1.0), Status::Ok);
        assert_eq!(set_real(c, "reset.t2", 1.0001), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Error);
        let (level, msg) = health(c);
        assert_eq!(level, 2);
        assert!(msg.starts_with("fmi2ExitInitializationMode: "), "{msg}");
        let reals = [vr("error.radial"), vr("ins.latitude")];
        let mut x = [0.0; 2];
        assert_eq!(
            fmi2GetReal(c, reals.as_ptr(), 2, x.as_mut_ptr()),
            Status::Warning
        );
        assert!(x.iter().all(|x| x.is_nan()), "{x:?}");
        let ints = [vr("reset.count"), vr("status")];
        let mut n = [-1; 2];
        assert_eq!(
            fmi2GetInteger(c, ints.as_ptr(), 2, n.as_mut_ptr()),
            Status::Warning
        );
        assert_eq!(n, [0, 2]);
        fmi2FreeInstance(c);
    }
}

/// A step that returns fmi2Warning (truth above the soft speed bound) sets
/// status 1 with its message; it stays 1 after steps without a warning.
#[test]
fn a_warning_reads_status_1_with_its_message() {
    let c = instance();
    // The position inputs stay put while the vehicle moves: keep the jump
    // between them and the internal truth (2.5 km here) below its warning.
    assert_eq!(set_real(c, "plausibility.jump_warn", 5000.0), Status::Ok);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), Status::Ok);
        assert_eq!(health(c), (0, String::new()));
        // 120 m/s reached at 12 m/s2 over a 10-s step: above the soft speed bound only.
        assert_eq!(set_real(c, "truth.v_north", 120.0), Status::Ok);
        assert_eq!(fmi2DoStep(c, 1.0, 10.0, 1), Status::Warning);
        let (level, msg) = health(c);
        assert_eq!(level, 1);
        assert!(msg.contains("fmi2DoStep") && msg.contains("speed"), "{msg}");
        assert_eq!(fmi2DoStep(c, 11.0, 1.0, 1), Status::Ok);
        assert_eq!(health(c), (1, msg));
        // An error after it: 2 with the error.
        assert_eq!(fmi2DoStep(c, 11.0, 1.0, 1), Status::Error);
        let (level, msg) = health(c);
        assert!(
            level == 2 && msg.contains("currentCommunicationPoint"),
            "{msg}"
        );
        fmi2FreeInstance(c);
    }
}

/// The same rows through the FMI 3.0 front: a refused parameter returns
/// fmi3Error and puts the instance in Error; status reads 2 with the message.
#[test]
fn fmi3_status_reads_2_and_the_message_after_an_error() {
    let name = CString::new("status3").unwrap();
    let token = CString::new(xml::instantiation_token()).unwrap();
    // SAFETY: valid strings; no callbacks; the instance is freed here.
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            Status::Ok
        );
        let rate = vr("imu.rate");
        assert_eq!(fmi3SetFloat64(c, &rate, 1, &0.5, 1), Status::Error);
        let (s, m) = (vr("status"), vr("status.message"));
        let mut level = -1;
        assert_eq!(fmi3GetInt32(c, &s, 1, &mut level, 1), Status::Ok);
        let mut text: *const c_char = null();
        assert_eq!(fmi3GetString(c, &m, 1, &mut text, 1), Status::Ok);
        let msg = CStr::from_ptr(text).to_string_lossy().into_owned();
        assert_eq!(level, 2);
        assert!(
            msg.starts_with("fmi3SetFloat64: ") && msg.contains("imu.rate"),
            "{msg}"
        );
        fmi3FreeInstance(c);
    }
}
