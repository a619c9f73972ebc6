//! # drins-fmi2-shell — the one generic FMI 2.0 Co-Simulation shell
//!
//! Both FMUs of the project (`DualAxisINS.fmu`, `Trajectory.fmu`) are this
//! shell over a small per-model type implementing [`Model`] (the way the
//! Reference-FMUs have one C shell over small model files):
//!
//! * [`export_fmi2!`] emits the 34 `extern "C"` FMI 2.0 functions for a model
//!   type; each cdylib invokes it once.
//! * Every entry point: panic boundary → NULL check → allowed-state mask →
//!   delegate to the model → status + one log line.
//! * [`xml`] writes `modelDescription.xml`, the GUID and the HTML
//!   documentation from a model's variable table ([`xml::ModelInfo`]).
//!
//! Every function that fails returns fmi2Error (state → Error; fmi2Reset,
//! fmi2SetFMUstate and fmi2FreeInstance still work) and logs one line
//! `"fmi2X: <what> expected <…> but was <…>"` in category `logStatusError`.
//! Errors are logged even with loggingOn = false; other categories follow
//! fmi2SetDebugLogging. A call in a state its mask forbids logs
//! `"fmi2X: Illegal call sequence: …"`, returns fmi2Error and leaves the state.
//! There is no global mutable state.

#![allow(clippy::missing_safety_doc)]

pub mod types;
pub mod xml;

use std::ffi::{c_char, c_int, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use types::*;

/// FMI 2.0 Co-Simulation states (one bit each, for the allowed-state masks).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum FmiState {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepFailed = 8,
    Terminated = 16,
    Error = 32,
}

/// Per-function allowed-state masks (FMI 2.0 CS state machine).
pub mod mask {
    use super::FmiState::*;
    pub const INST: u32 = Instantiated as u32;
    pub const INIT: u32 = InitializationMode as u32;
    pub const STEP: u32 = StepComplete as u32;
    pub const FAILED: u32 = StepFailed as u32;
    pub const TERM: u32 = Terminated as u32;
    pub const ERR: u32 = Error as u32;
    pub const ANY: u32 = INST | INIT | STEP | FAILED | TERM | ERR;
    pub const SETUP_EXPERIMENT: u32 = INST;
    pub const ENTER_INIT: u32 = INST;
    pub const EXIT_INIT: u32 = INIT;
    pub const TERMINATE: u32 = STEP | FAILED;
    pub const RESET: u32 = ANY;
    pub const GET: u32 = INIT | STEP | FAILED | TERM | ERR;
    pub const SET: u32 = INST | INIT | STEP;
    pub const STATE: u32 = ANY;
    pub const SET_INPUT_DER: u32 = INST | INIT | STEP;
    pub const GET_OUTPUT_DER: u32 = STEP | FAILED | TERM | ERR;
    pub const DIRECTIONAL: u32 = INIT | STEP | FAILED | TERM | ERR;
    pub const DO_STEP: u32 = STEP;
    pub const CANCEL_STEP: u32 = STEP;
    pub const STATUS: u32 = STEP | FAILED | TERM;
}

/// Indices of the log categories every model declares first
/// ([`xml::LOG_CATEGORIES`]).
pub const LOG_ERROR: usize = 0;
pub const LOG_WARNING: usize = 1;
pub const LOG_EVENTS: usize = 2;
pub const LOG_CALLS: usize = 3;

/// Result of a model call: the message names the argument and the value.
pub type R<T = ()> = Result<T, String>;

/// What a model provides to the shell. All methods are safe Rust; the shell
/// does the pointer work, the state masks and the logging.
pub trait Model: Default + 'static {
    /// What an FMU state (fmi2FMUstate) holds.
    type Saved: Clone;
    /// The GUID compiled into the binary (must equal the XML's).
    fn guid() -> &'static str;
    fn state(&self) -> FmiState;
    /// Moves the model to `s` (the shell uses it for the Error state).
    fn set_state(&mut self, s: FmiState);
    /// The resource directory given at instantiation (None if absent).
    fn set_resource_dir(&mut self, _dir: Option<std::path::PathBuf>) {}
    fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> R;
    fn enter_initialization_mode(&mut self) -> R;
    fn exit_initialization_mode(&mut self) -> R;
    fn terminate(&mut self) -> R;
    /// fmi2Reset: back to Instantiated with the start values.
    fn reset(&mut self);
    /// Reads one Real/Integer/Boolean variable as f64 (`family` = "Real" | "Integer" | "Boolean").
    fn get(&self, vr: u32, family: &'static str) -> R<f64>;
    /// Reads several variables of one family (one fmi2Get* call); a model
    /// whose reads share work (one view of its state) overrides it.
    fn get_many(&self, vrs: &[u32], family: &'static str) -> R<Vec<f64>> {
        vrs.iter().map(|v| self.get(*v, family)).collect()
    }
    fn set(&mut self, vr: u32, family: &'static str, value: f64) -> R;
    /// Reads one String variable.
    fn get_string(&self, vr: u32) -> R<String> {
        Err(format!(
            "value reference {vr} expected a String variable but there is none"
        ))
    }
    fn set_string(&mut self, vr: u32, _value: &str) -> R {
        Err(format!(
            "value reference {vr} expected a String variable but there is none"
        ))
    }
    fn set_input_derivative(&mut self, vr: u32, _order: i32, _value: f64) -> R {
        Err(format!(
            "value reference {vr} expected a continuous Real input but this model has none"
        ))
    }
    /// fmi2Set* with several values: all are checked before any is applied.
    /// The default applies them one by one (override it for atomicity).
    fn set_many(&mut self, family: &'static str, values: &[(u32, f64)]) -> R {
        for (vr, x) in values {
            self.set(*vr, family, *x)?;
        }
        Ok(())
    }
    /// fmi2SetRealInputDerivatives with several values (see [`Model::set_many`]).
    fn set_input_derivatives(&mut self, values: &[(u32, i32, f64)]) -> R {
        for (vr, order, x) in values {
            self.set_input_derivative(*vr, *order, *x)?;
        }
        Ok(())
    }
    /// One communication step; an event of category [`LOG_WARNING`] makes
    /// the call return fmi2Warning.
    fn do_step(&mut self, t_s: f64, h_s: f64) -> R;
    /// Events to log (category index, message), drained after each successful call.
    fn take_events(&mut self) -> Vec<(usize, String)>;
    fn save(&self) -> Self::Saved;
    fn restore(&mut self, s: &Self::Saved);
    fn saved_bytes(s: &Self::Saved) -> Vec<u8>;
    fn saved_from_bytes(b: &[u8]) -> R<Self::Saved>;
    fn last_successful_time(&self) -> f64;
}

/// What fmi2Instantiate returns (a pointer to this).
pub struct Component<M: Model> {
    name: CString,
    callbacks: Fmi2CallbackFunctions,
    logging_on: bool,
    categories: Vec<bool>,
    category_names: &'static [(&'static str, &'static str)],
    pub model: M,
    /// Strings handed out by fmi2GetString (valid until the next call).
    strings: Vec<CString>,
}

/// A saved FMU state (fmi2FMUstate points to one of these). `repr(C)`: the
/// tag is at offset 0 whatever `S` is, so a foreign pointer is recognised by
/// reading the tag alone.
#[repr(C)]
struct SavedState<S> {
    #[allow(dead_code)] // read through a raw pointer in `fns::saved`
    tag: u64,
    guid: &'static str,
    saved: S,
}
const SAVED_TAG: u64 = 0x4452_494e_5353_5441; // "DRINSSTA"

fn state_name(s: FmiState) -> &'static str {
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
        .map(|s| state_name(*s))
        .collect::<Vec<_>>()
        .join(" or ")
}

impl<M: Model> Component<M> {
    fn log(&self, status: Fmi2Status, category: usize, msg: &str) {
        // Errors and warnings are always logged; other categories on request.
        let enabled = category == LOG_ERROR
            || category == LOG_WARNING
            || (self.logging_on && self.categories.get(category).copied().unwrap_or(false));
        if !enabled {
            return;
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let cat = CString::new(self.category_names[category].0).unwrap_or_default();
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

    /// Logs the model's events; true if one of them was a warning.
    fn flush_events(&mut self) -> bool {
        let mut warned = false;
        for (cat, msg) in self.model.take_events() {
            let status = if cat == LOG_WARNING {
                warned = true;
                Fmi2Status::Warning
            } else {
                Fmi2Status::Ok
            };
            self.log(status, cat, &msg);
        }
        warned
    }
}

type CallResult = Result<Fmi2Status, String>;

/// The common shape of every entry point with a component.
fn call<M: Model>(
    c: Fmi2Component,
    fname: &str,
    allowed: u32,
    f: impl FnOnce(&mut Component<M>) -> CallResult,
) -> Fmi2Status {
    if c.is_null() {
        return Fmi2Status::Error;
    }
    // SAFETY: a non-NULL component is one we returned from fmi2Instantiate.
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    let r = catch_unwind(AssertUnwindSafe(|| {
        if comp.model.state() as u32 & allowed == 0 {
            let m = format!(
                "{fname}: Illegal call sequence: expected state {} but was {}",
                mask_names(allowed),
                state_name(comp.model.state())
            );
            comp.log(Fmi2Status::Error, LOG_ERROR, &m);
            return Fmi2Status::Error;
        }
        comp.log(Fmi2Status::Ok, LOG_CALLS, fname);
        match f(comp) {
            // A call that logged a warning event (e.g. implausible truth
            // inputs below the hard bound) returns fmi2Warning.
            Ok(s) => {
                if comp.flush_events() && s == Fmi2Status::Ok {
                    Fmi2Status::Warning
                } else {
                    s
                }
            }
            Err(msg) => {
                let _ = comp.model.take_events();
                comp.model.set_state(FmiState::Error);
                comp.log(Fmi2Status::Error, LOG_ERROR, &format!("{fname}: {msg}"));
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
            comp.model.set_state(FmiState::Error);
            comp.log(
                Fmi2Status::Fatal,
                LOG_ERROR,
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

/// The generic bodies of the 34 functions; [`export_fmi2!`] wraps them.
pub mod fns {
    use super::*;

    pub fn get_types_platform() -> *const c_char {
        c"default".as_ptr()
    }

    pub fn get_version() -> *const c_char {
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

    pub unsafe fn instantiate<M: Model>(
        instance_name: Fmi2String,
        fmu_type: c_int,
        guid: Fmi2String,
        resource_location: Fmi2String,
        functions: *const Fmi2CallbackFunctions,
        logging_on: Fmi2Boolean,
        categories: &'static [(&'static str, &'static str)],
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
            if g != M::guid() {
                log_early(
                    &cb,
                    &name,
                    &format!("fmi2Instantiate: GUID expected {} but was {g}", M::guid()),
                );
                return std::ptr::null_mut();
            }
            let mut model = M::default();
            model.set_resource_dir(cstr(resource_location).and_then(|u| parse_resource_uri(&u)));
            let mut cats = vec![true; categories.len()];
            if let Some(c) = cats.get_mut(LOG_CALLS) {
                *c = false;
            }
            let comp = Component {
                name: CString::new(name).unwrap_or_default(),
                callbacks: cb,
                logging_on: logging_on != FMI2_FALSE,
                categories: cats,
                category_names: categories,
                model,
                strings: Vec::new(),
            };
            Box::into_raw(Box::new(comp)) as Fmi2Component
        });
        r.unwrap_or(std::ptr::null_mut())
    }

    pub unsafe fn free_instance<M: Model>(c: Fmi2Component) {
        if c.is_null() {
            return;
        }
        let _ = catch_unwind(|| drop(Box::from_raw(c as *mut Component<M>)));
    }

    pub unsafe fn set_debug_logging<M: Model>(
        c: Fmi2Component,
        logging_on: Fmi2Boolean,
        n: usize,
        categories: *const Fmi2String,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2SetDebugLogging", mask::ANY, |comp| {
            let cats = slice(categories, n, "categories")?;
            let on = logging_on != FMI2_FALSE;
            let mut new = comp.categories.clone();
            if cats.is_empty() {
                new.iter_mut().for_each(|x| *x = on);
            }
            for p in cats {
                let name = cstr(*p).ok_or("categories expected a category name but was NULL")?;
                let i = comp
                    .category_names
                    .iter()
                    .position(|(n, _)| *n == name)
                    .ok_or_else(|| {
                        format!(
                            "category expected one of {} but was {name:?}",
                            comp.category_names
                                .iter()
                                .map(|c| c.0)
                                .collect::<Vec<_>>()
                                .join(", ")
                        )
                    })?;
                new[i] = on;
            }
            comp.logging_on = new.iter().any(|x| *x);
            comp.categories = new;
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn setup_experiment<M: Model>(
        c: Fmi2Component,
        start_time: f64,
        stop_time_defined: Fmi2Boolean,
        stop_time: f64,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2SetupExperiment", mask::SETUP_EXPERIMENT, |comp| {
            comp.model.setup_experiment(
                start_time,
                (stop_time_defined != FMI2_FALSE).then_some(stop_time),
            )?;
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
        call::<M>(c, "fmi2EnterInitializationMode", mask::ENTER_INIT, |comp| {
            comp.model
                .enter_initialization_mode()
                .map(|_| Fmi2Status::Ok)
        })
    }

    pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
        call::<M>(c, "fmi2ExitInitializationMode", mask::EXIT_INIT, |comp| {
            comp.model
                .exit_initialization_mode()
                .map(|_| Fmi2Status::Ok)
        })
    }

    pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
        call::<M>(c, "fmi2Terminate", mask::TERMINATE, |comp| {
            comp.model.terminate().map(|_| Fmi2Status::Ok)
        })
    }

    pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
        call::<M>(c, "fmi2Reset", mask::RESET, |comp| {
            comp.model.reset();
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn get_values<M: Model, T: Copy>(
        c: Fmi2Component,
        fname: &str,
        family: &'static str,
        vr: *const Fmi2ValueReference,
        n: usize,
        out: *mut T,
        conv: fn(f64) -> T,
    ) -> Fmi2Status {
        call::<M>(c, fname, mask::GET, |comp| {
            let vrs = slice(vr, n, "vr")?;
            let out = slice_mut(out, n, "value")?;
            // Outputs are written only on success.
            let vals = comp.model.get_many(vrs, family)?;
            for (o, v) in out.iter_mut().zip(vals) {
                *o = conv(v);
            }
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn set_values<M: Model, T: Copy>(
        c: Fmi2Component,
        fname: &str,
        family: &'static str,
        vr: *const Fmi2ValueReference,
        n: usize,
        vals: *const T,
        conv: fn(T) -> f64,
    ) -> Fmi2Status {
        call::<M>(c, fname, mask::SET, |comp| {
            let vrs = slice(vr, n, "vr")?;
            let vals = slice(vals, n, "value")?;
            let all: Vec<(u32, f64)> = vrs.iter().zip(vals).map(|(v, x)| (*v, conv(*x))).collect();
            comp.model.set_many(family, &all)?;
            Ok(Fmi2Status::Ok)
        })
    }

    pub fn int_from(x: f64) -> Fmi2Integer {
        x as Fmi2Integer
    }
    pub fn bool_from(x: f64) -> Fmi2Boolean {
        if x != 0.0 {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        }
    }
    pub fn bool_to(x: Fmi2Boolean) -> f64 {
        if x != FMI2_FALSE {
            1.0
        } else {
            0.0
        }
    }

    pub unsafe fn get_string<M: Model>(
        c: Fmi2Component,
        vr: *const Fmi2ValueReference,
        n: usize,
        value: *mut Fmi2String,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2GetString", mask::GET, |comp| {
            let vrs = slice(vr, n, "vr")?;
            let out = slice_mut(value, n, "value")?;
            let vals = vrs
                .iter()
                .map(|v| comp.model.get_string(*v))
                .collect::<Result<Vec<String>, String>>()?;
            comp.strings = vals
                .into_iter()
                .map(|s| CString::new(s.replace('\0', "")).unwrap_or_default())
                .collect();
            for (o, s) in out.iter_mut().zip(&comp.strings) {
                *o = s.as_ptr();
            }
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn set_string<M: Model>(
        c: Fmi2Component,
        vr: *const Fmi2ValueReference,
        n: usize,
        value: *const Fmi2String,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2SetString", mask::SET, |comp| {
            let vrs = slice(vr, n, "vr")?;
            let vals = slice(value, n, "value")?;
            for (v, p) in vrs.iter().zip(vals) {
                let s = cstr(*p)
                    .ok_or_else(|| format!("value for vr {v} expected a string but was NULL"))?;
                comp.model.set_string(*v, &s)?;
            }
            Ok(Fmi2Status::Ok)
        })
    }

    unsafe fn saved<'a, M: Model>(s: Fmi2FmuState) -> Result<&'a mut SavedState<M::Saved>, String> {
        if s.is_null() {
            return Err("FMUstate expected a state from fmi2GetFMUstate but was NULL".into());
        }
        // The tag is the first field of every SavedState: read it before trusting the type.
        let tag = *(s as *const u64);
        if tag != SAVED_TAG {
            return Err("FMUstate expected a state of this FMU but was a foreign pointer".into());
        }
        let st = &mut *(s as *mut SavedState<M::Saved>);
        if st.guid != M::guid() {
            return Err(
                "FMUstate expected a state of this FMU but was one of another model".into(),
            );
        }
        Ok(st)
    }

    fn boxed<M: Model>(saved: M::Saved) -> Fmi2FmuState {
        Box::into_raw(Box::new(SavedState {
            tag: SAVED_TAG,
            guid: M::guid(),
            saved,
        })) as Fmi2FmuState
    }

    pub unsafe fn get_fmu_state<M: Model>(
        c: Fmi2Component,
        state: *mut Fmi2FmuState,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2GetFMUstate", mask::STATE, |comp| {
            if state.is_null() {
                return Err("FMUstate pointer expected non-NULL but was NULL".into());
            }
            if (*state).is_null() {
                *state = boxed::<M>(comp.model.save());
            } else {
                saved::<M>(*state)?.saved = comp.model.save();
            }
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn set_fmu_state<M: Model>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
        call::<M>(c, "fmi2SetFMUstate", mask::STATE, |comp| {
            let s = saved::<M>(state)?.saved.clone();
            comp.model.restore(&s);
            let _ = comp.model.take_events();
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn free_fmu_state<M: Model>(
        c: Fmi2Component,
        state: *mut Fmi2FmuState,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2FreeFMUstate", mask::STATE, |_| {
            if state.is_null() || (*state).is_null() {
                return Ok(Fmi2Status::Ok);
            }
            saved::<M>(*state)?;
            drop(Box::from_raw(*state as *mut SavedState<M::Saved>));
            *state = std::ptr::null_mut();
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn serialized_fmu_state_size<M: Model>(
        c: Fmi2Component,
        state: Fmi2FmuState,
        size: *mut usize,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2SerializedFMUstateSize", mask::STATE, |_| {
            if size.is_null() {
                return Err("size pointer expected non-NULL but was NULL".into());
            }
            *size = M::saved_bytes(&saved::<M>(state)?.saved).len();
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn serialize_fmu_state<M: Model>(
        c: Fmi2Component,
        state: Fmi2FmuState,
        bytes: *mut Fmi2Byte,
        size: usize,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2SerializeFMUstate", mask::STATE, |_| {
            let b = M::saved_bytes(&saved::<M>(state)?.saved);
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

    pub unsafe fn de_serialize_fmu_state<M: Model>(
        c: Fmi2Component,
        bytes: *const Fmi2Byte,
        size: usize,
        state: *mut Fmi2FmuState,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2DeSerializeFMUstate", mask::STATE, |_| {
            if state.is_null() {
                return Err("FMUstate pointer expected non-NULL but was NULL".into());
            }
            let b = slice(bytes as *const u8, size, "serializedState")?;
            let s = M::saved_from_bytes(b)?;
            if (*state).is_null() {
                *state = boxed::<M>(s);
            } else {
                saved::<M>(*state)?.saved = s;
            }
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn get_directional_derivative<M: Model>(c: Fmi2Component) -> Fmi2Status {
        call::<M>(c, "fmi2GetDirectionalDerivative", mask::DIRECTIONAL, |_| {
            Err(
                "directional derivatives expected providesDirectionalDerivative = true but it is false"
                    .into(),
            )
        })
    }

    pub unsafe fn set_real_input_derivatives<M: Model>(
        c: Fmi2Component,
        vr: *const Fmi2ValueReference,
        n: usize,
        order: *const Fmi2Integer,
        value: *const f64,
    ) -> Fmi2Status {
        call::<M>(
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
                comp.model.set_input_derivatives(&all)?;
                Ok(Fmi2Status::Ok)
            },
        )
    }

    pub unsafe fn get_real_output_derivatives<M: Model>(c: Fmi2Component, n: usize) -> Fmi2Status {
        call::<M>(
            c,
            "fmi2GetRealOutputDerivatives",
            mask::GET_OUTPUT_DER,
            |_| {
                if n == 0 {
                    Ok(Fmi2Status::Ok)
                } else {
                    Err(
                        "output derivatives expected maxOutputDerivativeOrder >= 1 but it is 0"
                            .into(),
                    )
                }
            },
        )
    }

    pub unsafe fn do_step<M: Model>(c: Fmi2Component, t: f64, h: f64) -> Fmi2Status {
        call::<M>(c, "fmi2DoStep", mask::DO_STEP, |comp| {
            comp.model.do_step(t, h)?;
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Fmi2Status {
        call::<M>(c, "fmi2CancelStep", mask::CANCEL_STEP, |_| {
            Err("an asynchronous step expected (canRunAsynchronuously = true) but steps are synchronous".into())
        })
    }

    fn discard<M: Model>(fname: &str, kind: c_int, comp: &Component<M>) -> CallResult {
        comp.log(
            Fmi2Status::Discard,
            LOG_WARNING,
            &format!("{fname}: status kind {kind} is not provided"),
        );
        Ok(Fmi2Status::Discard)
    }

    pub unsafe fn get_status<M: Model>(
        c: Fmi2Component,
        fname: &'static str,
        kind: c_int,
    ) -> Fmi2Status {
        call::<M>(c, fname, mask::STATUS, |comp| discard(fname, kind, comp))
    }

    pub unsafe fn get_real_status<M: Model>(
        c: Fmi2Component,
        kind: c_int,
        value: *mut f64,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2GetRealStatus", mask::STATUS, |comp| {
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return discard("fmi2GetRealStatus", kind, comp);
            }
            if value.is_null() {
                return Err("value pointer expected non-NULL but was NULL".into());
            }
            *value = comp.model.last_successful_time();
            Ok(Fmi2Status::Ok)
        })
    }

    pub unsafe fn get_boolean_status<M: Model>(
        c: Fmi2Component,
        kind: c_int,
        value: *mut Fmi2Boolean,
    ) -> Fmi2Status {
        call::<M>(c, "fmi2GetBooleanStatus", mask::STATUS, |comp| {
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
}

/// Emits the 34 FMI 2.0 Co-Simulation functions for a model type
/// `$model: Model`, with `$categories` its log categories (name, description;
/// the first four must be [`xml::LOG_CATEGORIES`]). Invoke it once per cdylib.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty, $categories:expr) => {
        pub mod fmi2_exports {
            use super::*;
            use std::ffi::{c_char, c_int};
            use $crate::fns;
            use $crate::types::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                fns::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                fns::get_version()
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
                fns::instantiate::<M>(
                    instance_name,
                    fmu_type,
                    guid,
                    resource_location,
                    functions,
                    logging_on,
                    $categories,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                fns::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Fmi2Component,
                logging_on: Fmi2Boolean,
                n: usize,
                categories: *const Fmi2String,
            ) -> Fmi2Status {
                fns::set_debug_logging::<M>(c, logging_on, n, categories)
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
                fns::setup_experiment::<M>(c, start_time, stop_time_defined, stop_time)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                fns::enter_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                fns::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                fns::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                fns::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                value: *mut f64,
            ) -> Fmi2Status {
                fns::get_values::<M, f64>(c, "fmi2GetReal", "Real", vr, n, value, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                fns::get_values::<M, Fmi2Integer>(
                    c,
                    "fmi2GetInteger",
                    "Integer",
                    vr,
                    n,
                    value,
                    fns::int_from,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                fns::get_values::<M, Fmi2Boolean>(
                    c,
                    "fmi2GetBoolean",
                    "Boolean",
                    vr,
                    n,
                    value,
                    fns::bool_from,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                value: *mut Fmi2String,
            ) -> Fmi2Status {
                fns::get_string::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                value: *const f64,
            ) -> Fmi2Status {
                fns::set_values::<M, f64>(c, "fmi2SetReal", "Real", vr, n, value, |x| x)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                value: *const Fmi2Integer,
            ) -> Fmi2Status {
                fns::set_values::<M, Fmi2Integer>(
                    c,
                    "fmi2SetInteger",
                    "Integer",
                    vr,
                    n,
                    value,
                    |x| x as f64,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                value: *const Fmi2Boolean,
            ) -> Fmi2Status {
                fns::set_values::<M, Fmi2Boolean>(
                    c,
                    "fmi2SetBoolean",
                    "Boolean",
                    vr,
                    n,
                    value,
                    fns::bool_to,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                value: *const Fmi2String,
            ) -> Fmi2Status {
                fns::set_string::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: Fmi2Component,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                fns::get_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
            ) -> Fmi2Status {
                fns::set_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: Fmi2Component,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                fns::free_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                state: Fmi2FmuState,
                size: *mut usize,
            ) -> Fmi2Status {
                fns::serialized_fmu_state_size::<M>(c, state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
                bytes: *mut Fmi2Byte,
                size: usize,
            ) -> Fmi2Status {
                fns::serialize_fmu_state::<M>(c, state, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                bytes: *const Fmi2Byte,
                size: usize,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                fns::de_serialize_fmu_state::<M>(c, bytes, size, state)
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
                fns::get_directional_derivative::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                n: usize,
                order: *const Fmi2Integer,
                value: *const f64,
            ) -> Fmi2Status {
                fns::set_real_input_derivatives::<M>(c, vr, n, order, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                n: usize,
                _order: *const Fmi2Integer,
                _value: *mut f64,
            ) -> Fmi2Status {
                fns::get_real_output_derivatives::<M>(c, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                t: f64,
                h: f64,
                _no_set_prior: Fmi2Boolean,
            ) -> Fmi2Status {
                fns::do_step::<M>(c, t, h)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                fns::cancel_step::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Fmi2Component,
                kind: c_int,
                _value: *mut c_int,
            ) -> Fmi2Status {
                fns::get_status::<M>(c, "fmi2GetStatus", kind)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Fmi2Component,
                kind: c_int,
                value: *mut f64,
            ) -> Fmi2Status {
                fns::get_real_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                kind: c_int,
                _value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                fns::get_status::<M>(c, "fmi2GetIntegerStatus", kind)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                kind: c_int,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                fns::get_boolean_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                kind: c_int,
                _value: *mut Fmi2String,
            ) -> Fmi2Status {
                fns::get_status::<M>(c, "fmi2GetStringStatus", kind)
            }
        }
    };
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
