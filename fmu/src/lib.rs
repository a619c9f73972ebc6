//! # drins-fmu — FMI 2.0 Co-Simulation shell `DualAxisINS.fmu`
//!
//! Layers: `extern "C"` entry points (this file: panic boundary → NULL check
//! → allowed-state mask → delegate → status + one log line) over
//! [`instance::Instance`] (safe Rust state machine and step semantics) over
//! the drins core ([`drins::Simulator`]). [`vars`] is the one variable table;
//! [`xml`] generates modelDescription.xml and the documentation from it.
//! There is no physics here and no global mutable state.
//!
//! Every function that fails returns fmi2Error (state → Error; fmi2Reset,
//! fmi2SetFMUstate and fmi2FreeInstance still work) and logs one line
//! `"fmi2X: <what> expected <…> but was <…>"` in category `logStatusError`.
//! Errors are logged even with loggingOn = false; other categories follow
//! fmi2SetDebugLogging. A call in a state its mask forbids logs
//! `"fmi2X: Illegal call sequence: …"`, returns fmi2Error and leaves the state.

#![allow(clippy::missing_safety_doc)]

pub mod instance;
pub mod types;
pub mod vars;
pub mod xml;

use instance::{mask, FmiState, Instance};
use std::ffi::{c_char, c_int, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use types::*;

/// What fmi2Instantiate returns (a pointer to this).
pub struct Component {
    name: CString,
    callbacks: Fmi2CallbackFunctions,
    logging_on: bool,
    categories: [bool; 4],
    /// The resource directory, if a file URI was given.
    pub resource_dir: Option<std::path::PathBuf>,
    pub inst: Instance,
}

/// A saved FMU state (fmi2FMUstate points to one of these).
struct SavedState {
    tag: u64,
    core: instance::Core,
}
const SAVED_TAG: u64 = 0x4452_494e_5353_5441; // "DRINSSTA"

fn status_name(s: FmiState) -> &'static str {
    match s {
        FmiState::Instantiated => "Instantiated",
        FmiState::InitializationMode => "InitializationMode",
        FmiState::StepComplete => "StepComplete",
        FmiState::StepFailed => "StepFailed",
        FmiState::Terminated => "Terminated",
        FmiState::Error => "Error",
    }
}

fn mask_names(m: u32) -> String {
    use FmiState::*;
    let all = [
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ];
    all.iter()
        .filter(|s| m & (**s as u32) != 0)
        .map(|s| status_name(*s))
        .collect::<Vec<_>>()
        .join(" or ")
}

impl Component {
    fn log(&self, status: Fmi2Status, category: usize, msg: &str) {
        // Errors and warnings are always logged; other categories on request.
        let enabled = category == xml::LOG_ERROR
            || category == xml::LOG_WARNING
            || (self.logging_on && self.categories[category]);
        if !enabled {
            return;
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let cat = CString::new(xml::LOG_CATEGORIES[category].0).unwrap_or_default();
        let msg = CString::new(msg.replace('\0', "\\0")).unwrap_or_default();
        // SAFETY: the master gave us this logger; "%s" with a NUL-terminated string.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.name.as_ptr(),
                status as c_int,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }

    fn flush_events(&mut self) {
        for e in std::mem::take(&mut self.inst.events) {
            let status = if e.category == xml::LOG_WARNING {
                Fmi2Status::Warning
            } else {
                Fmi2Status::Ok
            };
            self.log(status, e.category, &e.message);
        }
    }
}

type CallResult = Result<Fmi2Status, String>;

/// The common shape of every entry point with a component.
fn call(
    c: Fmi2Component,
    fname: &str,
    allowed: u32,
    f: impl FnOnce(&mut Component) -> CallResult,
) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    // SAFETY: a non-NULL component is one we returned from fmi2Instantiate.
    let comp = unsafe { &mut *(c as *mut Component) };
    let r = catch_unwind(AssertUnwindSafe(|| {
        if !comp.inst.allowed(allowed) {
            let m = format!(
                "{fname}: Illegal call sequence: expected state {} but was {}",
                mask_names(allowed),
                status_name(comp.inst.state())
            );
            comp.log(Fmi2Status::Error, xml::LOG_ERROR, &m);
            return Fmi2Status::Error;
        }
        comp.log(Fmi2Status::Ok, xml::LOG_CALLS, fname);
        match f(comp) {
            Ok(s) => {
                comp.flush_events();
                s
            }
            Err(msg) => {
                comp.inst.events.clear();
                comp.inst.core.state = FmiState::Error;
                comp.log(
                    Fmi2Status::Error,
                    xml::LOG_ERROR,
                    &format!("{fname}: {msg}"),
                );
                Fmi2Status::Error
            }
        }
    }));
    r.unwrap_or_else(|p| {
        let what = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        let _ = catch_unwind(AssertUnwindSafe(|| {
            comp.inst.core.state = FmiState::Error;
            comp.log(
                Fmi2Status::Fatal,
                xml::LOG_ERROR,
                &format!("{fname}: internal error (panic): {what}"),
            );
        }));
        Fmi2Status::Fatal
    })
}

/// Checks an array argument: NULL is fine only with n == 0.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!(
            "{what} expected a non-NULL array but was NULL with nvr = {n}"
        ))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!(
            "{what} expected a non-NULL array but was NULL with nvr = {n}"
        ))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

/// Parses an FMI resource location (file:/, file:///, file://localhost/,
/// percent-encoded) into a path; None for NULL, empty or non-file URIs.
pub fn parse_resource_uri(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(r) = rest.strip_prefix("//localhost/") {
        format!("/{r}")
    } else if let Some(r) = rest.strip_prefix("///") {
        format!("/{r}")
    } else if rest.starts_with("//") {
        return None; // another host
    } else {
        rest.to_string()
    };
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3)?;
            let hex = std::str::from_utf8(hex).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(std::path::PathBuf::from(String::from_utf8(out).ok()?))
}

unsafe fn cstr(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        Some(CStr::from_ptr(p).to_string_lossy().into_owned())
    }
}

// ------------------------------------------------------------------ common

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Logs through the master's logger before a component exists.
unsafe fn log_early(cb: &Fmi2CallbackFunctions, name: &str, msg: &str) {
    if let Some(logger) = cb.logger {
        let n = CString::new(name).unwrap_or_default();
        let m = CString::new(msg.replace('\0', "\\0")).unwrap_or_default();
        logger(
            cb.component_environment,
            n.as_ptr(),
            Fmi2Status::Error as c_int,
            c"logStatusError".as_ptr(),
            c"%s".as_ptr(),
            m.as_ptr(),
        );
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let r = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let cb = *functions;
        let name = cstr(instance_name).unwrap_or_default();
        if name.is_empty() {
            log_early(
                &cb,
                "?",
                "fmi2Instantiate: instanceName expected a non-empty string but was NULL or empty",
            );
            return std::ptr::null_mut();
        }
        if fmu_type != FMI2_CO_SIMULATION {
            log_early(
                &cb,
                &name,
                &format!(
                    "fmi2Instantiate: fmuType expected fmi2CoSimulation (1) but was {fmu_type}"
                ),
            );
            return std::ptr::null_mut();
        }
        let g = cstr(guid).unwrap_or_else(|| "NULL".into());
        if g != xml::guid() {
            log_early(
                &cb,
                &name,
                &format!("fmi2Instantiate: GUID expected {} but was {g}", xml::guid()),
            );
            return std::ptr::null_mut();
        }
        let resource_dir = cstr(resource_location).and_then(|u| parse_resource_uri(&u));
        let comp = Component {
            name: CString::new(name).unwrap_or_default(),
            callbacks: cb,
            logging_on: logging_on != FMI2_FALSE,
            categories: [true, true, true, false],
            resource_dir,
            inst: Instance::new(),
        };
        Box::into_raw(Box::new(comp)) as Fmi2Component
    });
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| drop(Box::from_raw(c as *mut Component)));
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    call(c, "fmi2SetDebugLogging", mask::ANY, |comp| {
        let cats = slice(categories, n, "categories")?;
        let on = logging_on != FMI2_FALSE;
        let mut new = comp.categories;
        if cats.is_empty() {
            new = [on; 4];
        }
        for p in cats {
            let name = cstr(*p).ok_or("categories expected a category name but was NULL")?;
            let i = xml::LOG_CATEGORIES
                .iter()
                .position(|(n, _)| *n == name)
                .ok_or_else(|| {
                    format!(
                        "category expected one of {} but was {name:?}",
                        xml::LOG_CATEGORIES
                            .iter()
                            .map(|c| c.0)
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                })?;
            new[i] = on;
        }
        comp.categories = new;
        comp.logging_on = new.iter().any(|x| *x);
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    call(c, "fmi2SetupExperiment", mask::SETUP_EXPERIMENT, |comp| {
        comp.inst.setup_experiment(
            start_time,
            (stop_time_defined != FMI2_FALSE).then_some(stop_time),
        )?;
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2EnterInitializationMode", mask::ENTER_INIT, |comp| {
        comp.inst
            .enter_initialization_mode()
            .map(|_| Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2ExitInitializationMode", mask::EXIT_INIT, |comp| {
        comp.inst.exit_initialization_mode().map(|_| Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2Terminate", mask::TERMINATE, |comp| {
        comp.inst.terminate().map(|_| Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2Reset", mask::RESET, |comp| {
        comp.inst.reset();
        Ok(Fmi2Status::Ok)
    })
}

// ------------------------------------------------------------------ get/set

unsafe fn get_values<T: Copy>(
    c: Fmi2Component,
    fname: &str,
    family: &'static str,
    vr: *const Fmi2ValueReference,
    n: usize,
    out: *mut T,
    conv: fn(f64) -> T,
) -> Fmi2Status {
    call(c, fname, mask::GET, |comp| {
        let vrs = slice(vr, n, "vr")?;
        let out = slice_mut(out, n, "value")?;
        // Outputs are written only on success.
        let vals = vrs
            .iter()
            .map(|v| comp.inst.get(*v, family))
            .collect::<Result<Vec<f64>, String>>()?;
        for (o, v) in out.iter_mut().zip(vals) {
            *o = conv(v);
        }
        Ok(Fmi2Status::Ok)
    })
}

unsafe fn set_values<T: Copy>(
    c: Fmi2Component,
    fname: &str,
    family: &'static str,
    vr: *const Fmi2ValueReference,
    n: usize,
    vals: *const T,
    conv: fn(T) -> f64,
) -> Fmi2Status {
    call(c, fname, mask::SET, |comp| {
        let vrs = slice(vr, n, "vr")?;
        let vals = slice(vals, n, "value")?;
        // All values are checked before any is applied.
        let all: Vec<(u32, f64)> = vrs.iter().zip(vals).map(|(v, x)| (*v, conv(*x))).collect();
        comp.inst.set_many(family, &all)?;
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    get_values(c, "fmi2GetReal", "Real", vr, n, value, |x| x)
}
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    get_values(c, "fmi2GetInteger", "Integer", vr, n, value, |x| {
        x as Fmi2Integer
    })
}
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    get_values(c, "fmi2GetBoolean", "Boolean", vr, n, value, |x| {
        if x != 0.0 {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        }
    })
}
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    // There are no String variables: any VR is unknown as a String.
    get_values(c, "fmi2GetString", "String", vr, n, value, |_| {
        std::ptr::null()
    })
}
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    set_values(c, "fmi2SetReal", "Real", vr, n, value, |x| x)
}
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    set_values(c, "fmi2SetInteger", "Integer", vr, n, value, |x| x as f64)
}
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    set_values(c, "fmi2SetBoolean", "Boolean", vr, n, value, |x| {
        if x != FMI2_FALSE {
            1.0
        } else {
            0.0
        }
    })
}
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    set_values(c, "fmi2SetString", "String", vr, n, value, |_| 0.0)
}

// ------------------------------------------------------------------ FMU state

unsafe fn saved<'a>(s: Fmi2FmuState) -> Result<&'a mut SavedState, String> {
    if s.is_null() {
        return Err("FMUstate expected a state from fmi2GetFMUstate but was NULL".into());
    }
    let st = &mut *(s as *mut SavedState);
    if st.tag != SAVED_TAG {
        return Err("FMUstate expected a state of this FMU but was a foreign pointer".into());
    }
    Ok(st)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    call(c, "fmi2GetFMUstate", mask::STATE, |comp| {
        if state.is_null() {
            return Err("FMUstate pointer expected non-NULL but was NULL".into());
        }
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(SavedState {
                tag: SAVED_TAG,
                core: comp.inst.core.clone(),
            })) as Fmi2FmuState;
        } else {
            saved(*state)?.core = comp.inst.core.clone();
        }
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    call(c, "fmi2SetFMUstate", mask::STATE, |comp| {
        comp.inst.core = saved(state)?.core.clone();
        comp.inst.events.clear();
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, "fmi2FreeFMUstate", mask::STATE, |_| {
        if state.is_null() || (*state).is_null() {
            return Ok(Fmi2Status::Ok);
        }
        saved(*state)?;
        drop(Box::from_raw(*state as *mut SavedState));
        *state = std::ptr::null_mut();
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    call(c, "fmi2SerializedFMUstateSize", mask::STATE, |_| {
        if size.is_null() {
            return Err("size pointer expected non-NULL but was NULL".into());
        }
        *size = Instance::core_bytes(&saved(state)?.core).len();
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    call(c, "fmi2SerializeFMUstate", mask::STATE, |_| {
        let b = Instance::core_bytes(&saved(state)?.core);
        if size < b.len() {
            return Err(format!(
                "size expected >= {} (fmi2SerializedFMUstateSize) but was {size}",
                b.len()
            ));
        }
        let out = slice_mut(bytes as *mut u8, b.len(), "serializedState")?;
        out.copy_from_slice(&b);
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(c, "fmi2DeSerializeFMUstate", mask::STATE, |_| {
        if state.is_null() {
            return Err("FMUstate pointer expected non-NULL but was NULL".into());
        }
        let b = slice(bytes as *const u8, size, "serializedState")?;
        let core = Instance::core_from_bytes(b)?;
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(SavedState {
                tag: SAVED_TAG,
                core,
            })) as Fmi2FmuState;
        } else {
            saved(*state)?.core = core;
        }
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _vu: *const Fmi2ValueReference,
    _nu: usize,
    _vk: *const Fmi2ValueReference,
    _nk: usize,
    _dvk: *const f64,
    _dvu: *mut f64,
) -> Fmi2Status {
    call(c, "fmi2GetDirectionalDerivative", mask::DIRECTIONAL, |_| {
        Err(
            "directional derivatives expected providesDirectionalDerivative = true but it is false"
                .into(),
        )
    })
}

// ------------------------------------------------------------------ co-simulation

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    order: *const Fmi2Integer,
    value: *const f64,
) -> Fmi2Status {
    call(
        c,
        "fmi2SetRealInputDerivatives",
        mask::SET_INPUT_DER,
        |comp| {
            let vrs = slice(vr, n, "vr")?;
            let ord = slice(order, n, "order")?;
            let vals = slice(value, n, "value")?;
            let all: Vec<_> = vrs
                .iter()
                .zip(ord)
                .zip(vals)
                .map(|((v, o), x)| (*v, *o, *x))
                .collect();
            comp.inst.set_input_derivatives(&all)?;
            Ok(Fmi2Status::Ok)
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    n: usize,
    _order: *const Fmi2Integer,
    _value: *mut f64,
) -> Fmi2Status {
    call(
        c,
        "fmi2GetRealOutputDerivatives",
        mask::GET_OUTPUT_DER,
        |_| {
            if n == 0 {
                Ok(Fmi2Status::Ok)
            } else {
                Err("output derivatives expected maxOutputDerivativeOrder >= 1 but it is 0".into())
            }
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2DoStep", mask::DO_STEP, |comp| {
        Ok(if comp.inst.do_step(t, h)? {
            Fmi2Status::Warning
        } else {
            Fmi2Status::Ok
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    call(c, "fmi2CancelStep", mask::CANCEL_STEP, |_| {
        Err("an asynchronous step expected (canRunAsynchronuously = true) but steps are synchronous".into())
    })
}

fn discard(fname: &str, kind: c_int, comp: &Component) -> CallResult {
    comp.log(
        Fmi2Status::Discard,
        xml::LOG_WARNING,
        &format!("{fname}: status kind {kind} is not provided"),
    );
    Ok(Fmi2Status::Discard)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut c_int,
) -> Fmi2Status {
    call(c, "fmi2GetStatus", mask::STATUS, |comp| {
        discard("fmi2GetStatus", kind, comp)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    call(c, "fmi2GetRealStatus", mask::STATUS, |comp| {
        if kind != FMI2_LAST_SUCCESSFUL_TIME {
            return discard("fmi2GetRealStatus", kind, comp);
        }
        if value.is_null() {
            return Err("value pointer expected non-NULL but was NULL".into());
        }
        *value = comp.inst.last_successful_time();
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    call(c, "fmi2GetIntegerStatus", mask::STATUS, |comp| {
        discard("fmi2GetIntegerStatus", kind, comp)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    call(c, "fmi2GetBooleanStatus", mask::STATUS, |comp| {
        if kind != FMI2_TERMINATED {
            return discard("fmi2GetBooleanStatus", kind, comp);
        }
        if value.is_null() {
            return Err("value pointer expected non-NULL but was NULL".into());
        }
        // The FMU never asks the master to stop.
        *value = FMI2_FALSE;
        Ok(Fmi2Status::Ok)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: c_int,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    call(c, "fmi2GetStringStatus", mask::STATUS, |comp| {
        discard("fmi2GetStringStatus", kind, comp)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris() {
        assert_eq!(
            parse_resource_uri("file:///tmp/a%20b/resources")
                .unwrap()
                .to_str()
                .unwrap(),
            "/tmp/a b/resources"
        );
        assert_eq!(
            parse_resource_uri("file:/tmp/x").unwrap().to_str().unwrap(),
            "/tmp/x"
        );
        assert_eq!(
            parse_resource_uri("file://localhost/tmp/x")
                .unwrap()
                .to_str()
                .unwrap(),
            "/tmp/x"
        );
        assert!(parse_resource_uri("http://x/y").is_none());
        assert!(parse_resource_uri("file://host/x").is_none());
        assert!(parse_resource_uri("file:///a%2").is_none());
    }
}
