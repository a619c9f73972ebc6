//! What fmi2Instantiate returns: the instance with the master's callbacks,
//! the log categories switched on, and the common shape of every entry point
//! ([`call`]: panic boundary → NULL check → allowed-state mask → body →
//! status + log lines).
//!
//! Every function that fails returns fmi2Error (state → Error) and logs one
//! line `"fmi2X: <what> expected <…> but was <…>"` in category
//! `logStatusError`. Errors and warnings are logged even with loggingOn =
//! false; other categories follow fmi2SetDebugLogging. A call in a state its
//! mask forbids logs `"fmi2X: Illegal call sequence: …"`, returns fmi2Error
//! and leaves the state. A NULL logger is never called.

use crate::instance::Instance;
use crate::lifecycle::{mask_names, FmiState};
use crate::model::Model;
use crate::types::*;
use crate::{LOG_CALLS, LOG_ERROR, LOG_WARNING};
use std::ffi::{c_int, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub struct Component<M: Model> {
    pub(crate) name: CString,
    pub(crate) callbacks: Fmi2CallbackFunctions,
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
        callbacks: Fmi2CallbackFunctions,
        logging_on: bool,
        inst: Instance<M>,
    ) -> Self {
        let mut categories = vec![true; M::identity().log_categories.len()];
        if let Some(c) = categories.get_mut(LOG_CALLS) {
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

    pub(crate) fn log(&self, status: Fmi2Status, category: usize, msg: &str) {
        // Errors and warnings are always logged; other categories on request.
        let enabled = category == LOG_ERROR
            || category == LOG_WARNING
            || (self.logging_on && self.categories.get(category).copied().unwrap_or(false));
        if !enabled {
            return;
        }
        let names = M::identity().log_categories;
        let cat =
            CString::new(names.get(category).map_or("logStatusError", |c| c.0)).unwrap_or_default();
        // SAFETY: the logger (if any) is the master's; "%s" with a NUL-terminated string.
        unsafe { emit(&self.callbacks, &self.name, status, &cat, msg) }
    }

    /// Logs the instance's events; true if one of them was a warning.
    fn flush_events(&mut self) -> bool {
        let mut warned = false;
        for (cat, msg) in self.inst.take_events() {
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

/// Calls the master's logger as `logger(env, name, status, category, "%s", msg)`;
/// nothing if it is NULL.
pub(crate) unsafe fn emit(
    cb: &Fmi2CallbackFunctions,
    name: &CString,
    status: Fmi2Status,
    category: &CString,
    msg: &str,
) {
    if let Some(logger) = cb.logger {
        let m = CString::new(msg.replace('\0', "\\0")).unwrap_or_default();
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

pub(crate) type CallResult = Result<Fmi2Status, String>;

/// The common shape of every entry point with a component.
pub(crate) fn call<M: Model>(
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
        let state = comp.inst.state();
        if !state.allows(allowed) {
            let m = format!(
                "{fname}: Illegal call sequence: expected state {} but was {}",
                mask_names(allowed),
                state.name()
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
                let _ = comp.inst.take_events();
                comp.inst.set_state(FmiState::Error);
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
            comp.inst.set_state(FmiState::Error);
            comp.log(
                Fmi2Status::Fatal,
                LOG_ERROR,
                &format!("{fname}: internal error (panic): {what}"),
            );
        }));
        Fmi2Status::Fatal
    })
}
