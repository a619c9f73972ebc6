//! The generic bodies of the 34 FMI 2.0 functions ([`crate::export_fmi2!`]
//! wraps them in `extern "C"` functions), and the parts of them the FMI 3.0
//! bodies ([`crate::fmi3::fns`]) share: the array reads and writes of the
//! getters and setters and the FMU-state functions. Each checks its pointers
//! and delegates to [`crate::Instance`] through [`call`] (panic boundary,
//! NULL component, state mask, status and log lines). Tests drive these
//! directly, without a cdylib.

mod state;

pub use state::*;

pub(crate) use crate::component::call;
use crate::component::{emit, CallResult, Callbacks, Component};
use crate::ffi::{cstr, parse_resource_uri, slice, slice_mut};
use crate::instance::Instance;
use crate::lifecycle::mask;
use crate::model::Model;
use crate::types::*;
use crate::LOG_WARNING;
use crate::R;
use std::ffi::{c_char, c_int, CString};
use std::panic::catch_unwind;

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// Logs through the master's logger before a component exists.
unsafe fn log_early(cb: &Fmi2CallbackFunctions, name: &str, msg: &str) {
    let name = CString::new(name).unwrap_or_default();
    emit(
        cb,
        &name,
        Fmi2Status::Error,
        &CString::from(c"logStatusError"),
        msg,
    );
}

pub unsafe fn instantiate<M: Model>(
    instance_name: Fmi2String,
    fmu_type: c_int,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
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
        let want = M::identity().guid();
        let g = cstr(guid).unwrap_or_else(|| "NULL".into());
        if g != want {
            log_early(
                &cb,
                &name,
                &format!("fmi2Instantiate: GUID expected {want} but was {g}"),
            );
            return std::ptr::null_mut();
        }
        let dir = cstr(resource_location).and_then(|u| parse_resource_uri(&u));
        let comp = Component::new(
            name,
            Callbacks::Fmi2(cb),
            logging_on != FMI2_FALSE,
            Instance::<M>::with_resource_dir(dir),
        );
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
        debug_logging(comp, logging_on != FMI2_FALSE, n, categories)
    })
}

/// The body of fmi2SetDebugLogging / fmi3SetDebugLogging: `on` for the
/// categories named (all if none).
pub(crate) unsafe fn debug_logging<M: Model>(
    comp: &mut Component<M>,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> CallResult {
    {
        let cats = slice(categories, n, "categories")?;
        let names = M::identity().log_categories;
        let mut new = comp.categories.clone();
        if cats.is_empty() {
            new.iter_mut().for_each(|x| *x = on);
        }
        for p in cats {
            let name = cstr(*p).ok_or("categories expected a category name but was NULL")?;
            let i = names.iter().position(|(n, _)| *n == name).ok_or_else(|| {
                format!(
                    "category expected one of {} but was {name:?}",
                    names.iter().map(|c| c.0).collect::<Vec<_>>().join(", ")
                )
            })?;
            new[i] = on;
        }
        comp.logging_on = new.iter().any(|x| *x);
        comp.categories = new;
        Ok(Status::Ok)
    }
}

pub unsafe fn setup_experiment<M: Model>(
    c: Fmi2Component,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    call::<M>(c, "fmi2SetupExperiment", mask::SETUP_EXPERIMENT, |comp| {
        let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
        ok(comp.inst.setup_experiment(start_time, stop))
    })
}

/// Ok(()) → OK.
pub(crate) fn ok(r: Result<(), String>) -> CallResult {
    r.map(|_| Status::Ok)
}

pub unsafe fn enter_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, "fmi2EnterInitializationMode", mask::ENTER_INIT, |comp| {
        ok(comp.inst.enter_initialization_mode())
    })
}

pub unsafe fn exit_initialization_mode<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, "fmi2ExitInitializationMode", mask::EXIT_INIT, |comp| {
        ok(comp.inst.exit_initialization_mode())
    })
}

pub unsafe fn terminate<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, "fmi2Terminate", mask::TERMINATE, |comp| {
        ok(comp.inst.terminate())
    })
}

pub unsafe fn reset<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, "fmi2Reset", mask::RESET, |comp| {
        comp.inst.reset();
        Ok(Status::Ok)
    })
}

/// fmi2GetReal / fmi2GetInteger / fmi2GetBoolean: one read of the instance
/// for the whole array; the outputs are written only on success.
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
        let note = read_values(vr, n, out, conv, |vrs| {
            comp.inst.get_many_noted(vrs, family)
        })?;
        Ok(noted(comp, fname, note))
    })
}

/// The status of a getter that read outputs it could not compute (in
/// Error, [`Instance::get_many_noted`]): a warning with the note logged.
pub(crate) fn noted<M: Model>(comp: &Component<M>, fname: &str, note: Option<String>) -> Status {
    match note {
        Some(n) => {
            comp.log(Status::Warning, LOG_WARNING, &format!("{fname}: {n}"));
            Status::Warning
        }
        None => Status::Ok,
    }
}

/// The arrays of a getter: `n` value references, `n` values written (only
/// on success) from what `get` reads for them; the note of `get`.
pub(crate) unsafe fn read_values<T>(
    vr: *const u32,
    n: usize,
    out: *mut T,
    conv: fn(f64) -> T,
    get: impl FnOnce(&[u32]) -> R<(Vec<f64>, Option<String>)>,
) -> R<Option<String>> {
    let vrs = slice(vr, n, "vr")?;
    let out = slice_mut(out, n, "value")?;
    let (vals, note) = get(vrs)?;
    for (o, v) in out.iter_mut().zip(vals) {
        *o = conv(v);
    }
    Ok(note)
}

/// The arrays of a setter: `n` (value reference, value) pairs for `set`.
pub(crate) unsafe fn write_values<T: Copy>(
    vr: *const u32,
    n: usize,
    vals: *const T,
    conv: fn(T) -> f64,
    set: impl FnOnce(&[(u32, f64)]) -> R,
) -> R {
    let vrs = slice(vr, n, "vr")?;
    let vals = slice(vals, n, "value")?;
    let all: Vec<(u32, f64)> = vrs.iter().zip(vals).map(|(v, x)| (*v, conv(*x))).collect();
    set(&all)
}

/// fmi2SetReal / fmi2SetInteger / fmi2SetBoolean: all values checked
/// before any is written.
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
        ok(write_values(vr, n, vals, conv, |all| {
            comp.inst.set_many(family, all)
        }))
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
        ok(read_strings(comp, vr, n, value))
    })
}

/// The body of fmi2GetString / fmi3GetString: the strings stay valid until
/// the next call.
pub(crate) unsafe fn read_strings<M: Model>(
    comp: &mut Component<M>,
    vr: *const u32,
    n: usize,
    value: *mut *const c_char,
) -> R {
    let vrs = slice(vr, n, "vr")?;
    let out = slice_mut(value, n, "value")?;
    let vals = vrs
        .iter()
        .map(|v| comp.inst.get_string(*v))
        .collect::<Result<Vec<String>, String>>()?;
    comp.strings = vals
        .into_iter()
        .map(|s| CString::new(s.replace('\0', "")).unwrap_or_default())
        .collect();
    for (o, s) in out.iter_mut().zip(&comp.strings) {
        *o = s.as_ptr();
    }
    Ok(())
}

pub unsafe fn set_string<M: Model>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    call::<M>(c, "fmi2SetString", mask::SET, |comp| {
        ok(write_strings(&mut comp.inst, vr, n, value))
    })
}

/// The body of fmi2SetString / fmi3SetString (all checked before any is set).
pub(crate) unsafe fn write_strings<M: Model>(
    inst: &mut Instance<M>,
    vr: *const u32,
    n: usize,
    value: *const *const c_char,
) -> R {
    let vrs = slice(vr, n, "vr")?;
    let vals = slice(value, n, "value")?;
    let strings = vrs
        .iter()
        .zip(vals)
        .map(|(v, p)| {
            cstr(*p).ok_or_else(|| format!("value for vr {v} expected a string but was NULL"))
        })
        .collect::<Result<Vec<String>, String>>()?;
    let all: Vec<(u32, &str)> = vrs
        .iter()
        .copied()
        .zip(strings.iter().map(|s| s.as_str()))
        .collect();
    inst.set_strings(&all)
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
            ok(comp.inst.set_input_derivatives(&all))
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
                Ok(Status::Ok)
            } else {
                Err("output derivatives expected maxOutputDerivativeOrder >= 1 but it is 0".into())
            }
        },
    )
}

pub unsafe fn do_step<M: Model>(c: Fmi2Component, t: f64, h: f64) -> Fmi2Status {
    call::<M>(c, "fmi2DoStep", mask::DO_STEP, |comp| {
        ok(comp.inst.do_step(t, h))
    })
}

pub unsafe fn cancel_step<M: Model>(c: Fmi2Component) -> Fmi2Status {
    call::<M>(c, "fmi2CancelStep", mask::CANCEL_STEP, |_| {
        Err("an asynchronous step expected (canRunAsynchronuously = true) but steps are synchronous".into())
    })
}

fn discard<M: Model>(fname: &str, kind: c_int, comp: &Component<M>) -> CallResult {
    comp.log(
        Status::Discard,
        LOG_WARNING,
        &format!("{fname}: status kind {kind} is not provided"),
    );
    Ok(Status::Discard)
}

/// fmi2GetStatus / fmi2GetIntegerStatus / fmi2GetStringStatus: nothing to report.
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
        *value = comp.inst.last_successful_time();
        Ok(Status::Ok)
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
        Ok(Status::Ok)
    })
}
