//! What fmi2Instantiate and fmi3InstantiateCoSimulation return: the
//! instance with the master's callbacks, the log categories switched on, and
//! the common shape of every entry point of both versions ([`call`]: panic
//! boundary → NULL check → allowed-state mask → body → status + log lines).
//!
//! Every function that fails returns fmi2Error/fmi3Error (state → Error,
//! which FMI 3.0 calls Terminated) and logs one line `"fmi2X: <what>
//! expected <…> but was <…>"` in category `logStatusError`. A call in a
//! state its mask forbids logs `"fmiNX: Illegal call sequence: …"` and
//! returns the error status; FMI 2.0 leaves the state, FMI 3.0 (where every
//! fmi3Error ends in Terminated) moves to Error. A panic returns Fatal: FMI
//! 2.0 moves to Error, FMI 3.0 to Fatal (only fmi3FreeInstance remains).
//!
//! Logging: FMI 2.0 logs errors and warnings even with loggingOn = false,
//! the other categories follow fmi2SetDebugLogging (logCalls starts off).
//! FMI 3.0 calls the logger only for categories switched on: loggingOn =
//! true switches all on, fmi3SetDebugLogging each. A NULL logger is never
//! called.

use crate::fmi3::types::Fmi3Callbacks;
use crate::instance::Instance;
use crate::lifecycle::{mask_names, FmiState, FmiVersion};
use crate::model::Model;
use crate::types::*;
use crate::{LOG_CALLS, LOG_ERROR, LOG_WARNING};
use std::ffi::{c_int, c_void, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The master's callbacks, as each version passes them.
#[derive(Clone, Copy)]
pub(crate) enum Callbacks {
    Fmi2(Fmi2CallbackFunctions),
    Fmi3(Fmi3Callbacks),
}

pub struct Component<M: Model> {
    pub(crate) name: CString,
    pub(crate) callbacks: Callbacks,
    pub(crate) logging_on: bool,
    /// Per log category of the model: switched on.
    pub(crate) categories: Vec<bool>,
    pub inst: Instance<M>,
    /// Strings handed out by fmi2GetString (valid until the next call).
    pub(crate) strings: Vec<CString>,
}

impl<M: Model> Component<M> {
    pub(crate) fn new(
        name: String,
        callbacks: Callbacks,
        logging_on: bool,
        inst: Instance<M>,
    ) -> Self {
        let mut categories = vec![true; M::identity().log_categories.len()];
        if let (Callbacks::Fmi2(_), Some(c)) = (callbacks, categories.get_mut(LOG_CALLS)) {
            *c = false;
        }
        Component {
            name: CString::new(name).unwrap_or_default(),
            callbacks,
            logging_on,
            categories,
            inst,
            strings: Vec::new(),
        }
    }

    pub(crate) fn log(&self, status: Status, category: usize, msg: &str) {
        let on = self.logging_on && self.categories.get(category).copied().unwrap_or(false);
        let enabled = match self.callbacks {
            // FMI 2.0: errors and warnings always; other categories on request.
            Callbacks::Fmi2(_) => on || category == LOG_ERROR || category == LOG_WARNING,
            // FMI 3.0: no logger call for a category that is off.
            Callbacks::Fmi3(_) => on,
        };
        if !enabled {
            return;
        }
        let names = M::identity().log_categories;
        let cat =
            CString::new(names.get(category).map_or("logStatusError", |c| c.0)).unwrap_or_default();
        // SAFETY: the logger (if any) is the master's; NUL-terminated strings.
        unsafe {
            match &self.callbacks {
                Callbacks::Fmi2(cb) => emit(cb, &self.name, status, &cat, msg),
                Callbacks::Fmi3(cb) => cb.emit(status, &cat, msg),
            }
        }
    }

    /// Logs the instance's events; true if one of them was a warning.
    fn flush_events(&mut self) -> bool {
        let mut warned = false;
        for (cat, msg) in self.inst.take_events() {
            let status = if cat == LOG_WARNING {
                warned = true;
                self.inst.warned(&msg);
                Status::Warning
            } else {
                Status::Ok
            };
            self.log(status, cat, &msg);
        }
        warned
    }
}

/// Calls the master's logger as `logger(env, name, status, category, "%s", msg)`;
/// nothing if it is NULL.
pub(crate) unsafe fn emit(
    cb: &Fmi2CallbackFunctions,
    name: &CString,
    status: Status,
    category: &CString,
    msg: &str,
) {
    if let Some(logger) = cb.logger {
        let m = c_message(msg);
        logger(
            cb.component_environment,
            name.as_ptr(),
            status as c_int,
            category.as_ptr(),
            c"%s".as_ptr(),
            m.as_ptr(),
        );
    }
}

/// A message as a C string (a NUL inside it is written as `\0`).
pub(crate) fn c_message(msg: &str) -> CString {
    CString::new(msg.replace('\0', "\\0")).unwrap_or_default()
}

pub(crate) type CallResult = Result<Status, String>;

/// The common shape of every entry point with a component (of either
/// version: the instance knows which).
pub(crate) fn call<M: Model>(
    c: *mut c_void,
    fname: &str,
    allowed: u32,
    f: impl FnOnce(&mut Component<M>) -> CallResult,
) -> Status {
    if c.is_null() {
        return Status::Error;
    }
    // SAFETY: a non-NULL component is one we returned from an instantiate
    // function; no other reference to it is alive (a callback into the
    // master is made between two calls, never inside one).
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    let version = comp.inst.version();
    let r = catch_unwind(AssertUnwindSafe(|| {
        let state = comp.inst.state();
        if !state.allows(allowed) {
            let m = format!(
                "{fname}: Illegal call sequence: expected state {} but was {}",
                mask_names(allowed, version),
                state.name_in(version)
            );
            comp.log(Status::Error, LOG_ERROR, &m);
            if version == FmiVersion::Fmi3 && state != FmiState::Fatal {
                comp.inst.fail(FmiState::Error, &m);
            }
            return Status::Error;
        }
        comp.log(Status::Ok, LOG_CALLS, fname);
        match f(comp) {
            // A call that logged a warning event (e.g. implausible truth
            // inputs below the hard bound) returns a warning.
            Ok(s) => {
                if comp.flush_events() && s == Status::Ok {
                    Status::Warning
                } else {
                    s
                }
            }
            Err(msg) => {
                let _ = comp.inst.take_events();
                let m = format!("{fname}: {msg}");
                comp.inst.fail(FmiState::Error, &m);
                comp.log(Status::Error, LOG_ERROR, &m);
                Status::Error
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
            let m = format!("{fname}: internal error (panic): {what}");
            let to = match version {
                FmiVersion::Fmi2 => FmiState::Error,
                FmiVersion::Fmi3 => FmiState::Fatal,
            };
            comp.inst.fail(to, &m);
            comp.log(Status::Fatal, LOG_ERROR, &m);
        }));
        Status::Fatal
    })
}
