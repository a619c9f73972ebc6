//! The generic bodies of the fmi3* functions ([`crate::export_fmi3!`] wraps
//! them in `extern "C"` functions): each checks its pointers and delegates to
//! the shared [`Instance`] through the shared [`call`] (panic boundary, NULL
//! instance, state mask, status and log lines); the getters and setters,
//! strings, debug logging and FMU states are the FMI 2.0 bodies' shared parts
//! with the FMI 3.0 names and masks. A function of an interface type or a
//! capability the FMU does not have returns fmi3Error with one log line
//! saying so; the Instantiate functions of other interface types return
//! NULL with one log line. Tests drive these directly, without a cdylib.

use super::mask;
use super::types::*;
use super::Fmi3;
use crate::component::{Callbacks, Component};
use crate::ffi::{cstr, parse_resource_uri, slice, slice_mut};
use crate::fns::{
    call, debug_logging, deserialize_fmu_state_as, free_fmu_state_as, get_fmu_state_as, noted, ok,
    read_strings, read_values, serialize_fmu_state_as, serialized_fmu_state_size_as,
    set_fmu_state_as, write_strings, write_values, StateFns,
};
use crate::instance::Instance;
use crate::model::Model;
use crate::R;
use std::ffi::{c_char, c_void, CString};
use std::panic::catch_unwind;
use std::path::PathBuf;

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// FMI 3.0's names of the FMU-state functions.
pub const FMI3_STATE_FNS: StateFns = StateFns {
    get: "fmi3GetFMUState",
    set: "fmi3SetFMUState",
    free: "fmi3FreeFMUState",
    size: "fmi3SerializedFMUStateSize",
    serialize: "fmi3SerializeFMUState",
    deserialize: "fmi3DeserializeFMUState",
    mask: mask::STATE,
};

fn b(x: Fmi3Boolean) -> bool {
    x != FMI3_FALSE
}

/// Logs through the master's logMessage before an instance exists (the
/// reason an Instantiate function returns NULL is always logged).
unsafe fn log_early(log_message: Option<Fmi3LogMessageCallback>, env: *mut c_void, msg: &str) {
    let cb = Fmi3Callbacks {
        environment: env,
        log_message,
        intermediate_update: None,
    };
    cb.emit(Fmi3Status::Error, &CString::from(c"logStatusError"), msg);
}

/// An FMI 3.0 resourcePath: a native path (with a trailing separator), or a
/// `file:` URI from masters that pass one; None for NULL or empty.
pub fn resource_dir(path: Option<String>) -> Option<PathBuf> {
    let p = path.filter(|p| !p.is_empty())?;
    if p.starts_with("file:") {
        parse_resource_uri(&p)
    } else {
        Some(PathBuf::from(p))
    }
}

pub unsafe fn instantiate_other<M: Model>(
    fname: &str,
    interface: &str,
    env: *mut c_void,
    log_message: Option<Fmi3LogMessageCallback>,
) -> Fmi3Instance {
    let _ = catch_unwind(|| {
        log_early(
            log_message,
            env,
            &format!(
                "{fname}: {} is a Co-Simulation FMU: {interface} is not supported",
                M::identity().model_name
            ),
        )
    });
    std::ptr::null_mut()
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Fmi3>(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    resource_path: Fmi3String,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    required: *const Fmi3ValueReference,
    n_required: usize,
    env: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
    intermediate_update: Option<Fmi3IntermediateUpdateCallback>,
) -> Fmi3Instance {
    let r = catch_unwind(|| {
        let fail = |msg: String| {
            log_early(
                log_message,
                env,
                &format!("fmi3InstantiateCoSimulation: {msg}"),
            );
            std::ptr::null_mut()
        };
        let name = cstr(instance_name).unwrap_or_default();
        if name.trim().is_empty() {
            return fail("instanceName expected a non-empty string but was NULL or empty".into());
        }
        let want = M::identity().instantiation_token();
        let got = cstr(instantiation_token).unwrap_or_else(|| "NULL".into());
        if got != want {
            return fail(format!("instantiationToken expected {want} but was {got}"));
        }
        let required = match slice(required, n_required, "requiredIntermediateVariables") {
            Ok(r) => r,
            Err(e) => return fail(e),
        };
        let dir = resource_dir(cstr(resource_path));
        let inst = match Instance::<M>::fmi3(
            dir,
            b(event_mode_used),
            required,
            intermediate_update.is_some(),
        ) {
            Ok(i) => i,
            Err(e) => return fail(e),
        };
        let cb = Fmi3Callbacks {
            environment: env,
            log_message,
            intermediate_update,
        };
        let comp = Component::new(name, Callbacks::Fmi3(cb), b(logging_on), inst);
        Box::into_raw(Box::new(comp)) as Fmi3Instance
    });
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: Fmi3Instance) {
    crate::fns::free_instance::<M>(c)
}

pub unsafe fn set_debug_logging<M: Model>(
    c: Fmi3Instance,
    logging_on: Fmi3Boolean,
    n: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    call::<M>(c, "fmi3SetDebugLogging", mask::ANY, |comp| {
        debug_logging(comp, b(logging_on), n, categories)
    })
}

pub unsafe fn enter_initialization_mode<M: Fmi3>(
    c: Fmi3Instance,
    start_time: f64,
    stop_time_defined: Fmi3Boolean,
    stop_time: f64,
) -> Fmi3Status {
    call::<M>(c, "fmi3EnterInitializationMode", mask::ENTER_INIT, |comp| {
        let stop = b(stop_time_defined).then_some(stop_time);
        ok(comp.inst.enter_initialization_mode3(start_time, stop))
    })
}

pub unsafe fn exit_initialization_mode<M: Fmi3>(c: Fmi3Instance) -> Fmi3Status {
    call::<M>(c, "fmi3ExitInitializationMode", mask::EXIT_INIT, |comp| {
        ok(comp.inst.exit_initialization_mode3())
    })
}

pub unsafe fn enter_event_mode<M: Fmi3>(c: Fmi3Instance) -> Fmi3Status {
    call::<M>(c, "fmi3EnterEventMode", mask::ENTER_EVENT, |comp| {
        ok(comp.inst.enter_event_mode())
    })
}

pub unsafe fn terminate<M: Model>(c: Fmi3Instance) -> Fmi3Status {
    call::<M>(c, "fmi3Terminate", mask::TERMINATE, |comp| {
        ok(comp.inst.terminate())
    })
}

pub unsafe fn reset<M: Model>(c: Fmi3Instance) -> Fmi3Status {
    call::<M>(c, "fmi3Reset", mask::RESET, |comp| {
        comp.inst.reset();
        Ok(Fmi3Status::Ok)
    })
}

/// Scalars only: one value per value reference.
fn check_n_values(n_vr: usize, n_values: usize) -> R {
    if n_values != n_vr {
        return Err(format!(
            "nValues expected {n_vr} (one per value reference: every variable is a scalar) but was {n_values}"
        ));
    }
    Ok(())
}

/// fmi3GetFloat64 … fmi3GetBoolean: `family` is the FMI 3.0 type name; a
/// type the table has no row of is refused by value reference.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_values<M: Fmi3, T: Copy>(
    c: Fmi3Instance,
    fname: &str,
    family: &'static str,
    vr: *const Fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
    conv: fn(f64) -> T,
) -> Fmi3Status {
    call::<M>(c, fname, mask::GET, |comp| {
        check_n_values(n_vr, n_values)?;
        let note = read_values(vr, n_vr, values, conv, |vrs| {
            comp.inst.get3_noted(vrs, family)
        })?;
        Ok(noted(comp, fname, note))
    })
}

/// fmi3SetFloat64 … fmi3SetBoolean: all values checked before any is written.
#[allow(clippy::too_many_arguments)]
pub unsafe fn set_values<M: Fmi3, T: Copy>(
    c: Fmi3Instance,
    fname: &str,
    family: &'static str,
    vr: *const Fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    conv: fn(T) -> f64,
) -> Fmi3Status {
    call::<M>(c, fname, mask::SET, |comp| {
        check_n_values(n_vr, n_values)?;
        ok(write_values(vr, n_vr, values, conv, |all| {
            comp.inst.set3(family, all)
        }))
    })
}

pub fn bool_from(x: f64) -> Fmi3Boolean {
    (x != 0.0) as Fmi3Boolean
}

pub fn bool_to(x: Fmi3Boolean) -> f64 {
    if b(x) {
        1.0
    } else {
        0.0
    }
}

pub unsafe fn get_string<M: Fmi3>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n_vr: usize,
    values: *mut Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    call::<M>(c, "fmi3GetString", mask::GET, |comp| {
        check_n_values(n_vr, n_values)?;
        comp.inst.refuse_extras(slice(vr, n_vr, "vr")?, "String")?;
        ok(read_strings(comp, vr, n_vr, values))
    })
}

pub unsafe fn set_string<M: Fmi3>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n_vr: usize,
    values: *const Fmi3String,
    n_values: usize,
) -> Fmi3Status {
    call::<M>(c, "fmi3SetString", mask::SET, |comp| {
        check_n_values(n_vr, n_values)?;
        comp.inst.refuse_extras(slice(vr, n_vr, "vr")?, "String")?;
        ok(write_strings(&mut comp.inst, vr, n_vr, values))
    })
}

/// fmi3GetBinary / fmi3SetBinary: no Binary variable, refused by value reference.
pub unsafe fn binary<M: Fmi3>(
    c: Fmi3Instance,
    fname: &str,
    allowed: u32,
    vr: *const Fmi3ValueReference,
    n_vr: usize,
    n_values: usize,
) -> Fmi3Status {
    call::<M>(c, fname, allowed, |comp| {
        check_n_values(n_vr, n_values)?;
        let vrs = slice(vr, n_vr, "vr")?;
        comp.inst.refuse_extras(vrs, "Binary")?;
        ok(comp.inst.get_many(vrs, "Binary").map(|_| ()))
    })
}

pub unsafe fn get_clock<M: Fmi3>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n_vr: usize,
    values: *mut Fmi3Clock,
) -> Fmi3Status {
    call::<M>(c, "fmi3GetClock", mask::GET_CLOCK, |comp| {
        let vrs = slice(vr, n_vr, "vr")?;
        let out = slice_mut(values, n_vr, "values")?;
        for (o, on) in out.iter_mut().zip(comp.inst.get_clocks(vrs)?) {
            *o = on as Fmi3Clock;
        }
        Ok(Fmi3Status::Ok)
    })
}

pub unsafe fn set_clock<M: Fmi3>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    n_vr: usize,
    values: *const Fmi3Clock,
) -> Fmi3Status {
    call::<M>(c, "fmi3SetClock", mask::SET_CLOCK, |comp| {
        let vrs = slice(vr, n_vr, "vr")?;
        let vals = slice(values, n_vr, "values")?;
        let all: Vec<(u32, bool)> = vrs.iter().zip(vals).map(|(v, x)| (*v, b(*x))).collect();
        ok(comp.inst.set_clocks(&all))
    })
}

pub unsafe fn get_fmu_state<M: Model>(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status {
    get_fmu_state_as::<M>(c, state, &FMI3_STATE_FNS)
}

pub unsafe fn set_fmu_state<M: Model>(c: Fmi3Instance, state: Fmi3FmuState) -> Fmi3Status {
    set_fmu_state_as::<M>(c, state, &FMI3_STATE_FNS)
}

pub unsafe fn free_fmu_state<M: Model>(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status {
    free_fmu_state_as::<M>(c, state, &FMI3_STATE_FNS)
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
    size: *mut usize,
) -> Fmi3Status {
    serialized_fmu_state_size_as::<M>(c, state, size, &FMI3_STATE_FNS)
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
    bytes: *mut Fmi3Byte,
    size: usize,
) -> Fmi3Status {
    serialize_fmu_state_as::<M>(c, state, bytes, size, &FMI3_STATE_FNS)
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: Fmi3Instance,
    bytes: *const Fmi3Byte,
    size: usize,
    state: *mut Fmi3FmuState,
) -> Fmi3Status {
    deserialize_fmu_state_as::<M>(c, bytes, size, state, &FMI3_STATE_FNS)
}

/// A function the FMU does not provide: fmi3Error with one line saying what
/// is not supported (in any state but Fatal).
pub unsafe fn not_provided<M: Model>(c: Fmi3Instance, fname: &str, why: &str) -> Fmi3Status {
    call::<M>(c, fname, mask::ANY, |_| {
        Err(format!("not supported: {why}"))
    })
}

pub unsafe fn enter_configuration_mode<M: Model>(c: Fmi3Instance) -> Fmi3Status {
    call::<M>(c, "fmi3EnterConfigurationMode", mask::ENTER_CONFIG, |_| {
        Err("not supported: the FMU has no structural parameters (ConfigurationMode cannot be entered)".into())
    })
}

pub unsafe fn exit_configuration_mode<M: Model>(c: Fmi3Instance) -> Fmi3Status {
    // ConfigurationMode is never entered: an illegal call everywhere else.
    call::<M>(c, "fmi3ExitConfigurationMode", mask::EXIT_CONFIG, |comp| {
        comp.inst
            .set_state(crate::lifecycle::FmiState::Instantiated);
        Ok(Fmi3Status::Ok)
    })
}

/// fmi3EvaluateDiscreteStates with providesEvaluateDiscreteStates = false:
/// ignored, as the standard says.
pub unsafe fn evaluate_discrete_states<M: Model>(c: Fmi3Instance) -> Fmi3Status {
    call::<M>(
        c,
        "fmi3EvaluateDiscreteStates",
        mask::DISCRETE_STATES,
        |_| Ok(Fmi3Status::Ok),
    )
}

/// A non-NULL out-argument of a CS function.
unsafe fn out<'a, T>(p: *mut T, name: &str) -> R<&'a mut T> {
    p.as_mut()
        .ok_or_else(|| format!("{name} expected a non-NULL pointer but was NULL"))
}

#[allow(clippy::too_many_arguments)]
pub unsafe fn update_discrete_states<M: Fmi3>(
    c: Fmi3Instance,
    discrete_states_need_update: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    nominals_changed: *mut Fmi3Boolean,
    values_changed: *mut Fmi3Boolean,
    next_event_time_defined: *mut Fmi3Boolean,
    next_event_time: *mut f64,
) -> Fmi3Status {
    call::<M>(
        c,
        "fmi3UpdateDiscreteStates",
        mask::DISCRETE_STATES,
        |comp| {
            let flags = [
                out(discrete_states_need_update, "discreteStatesNeedUpdate")?,
                out(terminate_simulation, "terminateSimulation")?,
                out(nominals_changed, "nominalsOfContinuousStatesChanged")?,
                out(values_changed, "valuesOfContinuousStatesChanged")?,
                out(next_event_time_defined, "nextEventTimeDefined")?,
            ];
            let t = out(next_event_time, "nextEventTime")?;
            comp.inst.deactivate_clocks();
            for f in flags {
                *f = FMI3_FALSE;
            }
            *t = 0.0;
            Ok(Fmi3Status::Ok)
        },
    )
}

pub unsafe fn enter_step_mode<M: Fmi3>(c: Fmi3Instance) -> Fmi3Status {
    call::<M>(c, "fmi3EnterStepMode", mask::ENTER_STEP, |comp| {
        comp.inst.enter_step_mode();
        Ok(Fmi3Status::Ok)
    })
}

pub unsafe fn get_output_derivatives<M: Model>(c: Fmi3Instance, n_vr: usize) -> Fmi3Status {
    call::<M>(c, "fmi3GetOutputDerivatives", mask::GET_OUTPUT_DER, |_| {
        if n_vr == 0 {
            Ok(Fmi3Status::Ok)
        } else {
            Err("output derivatives expected maxOutputDerivativeOrder >= 1 but it is 0".into())
        }
    })
}

/// fmi3DoStep(t, h). With an intermediate update (the master gave the
/// callback and continuous inputs to set in it) the step is two calls of
/// the instance around the callback, so that the master's fmi3Set* calls
/// inside it find the instance free: the first checks the arguments and
/// enters IntermediateUpdateMode, the callback at t + h takes the inputs
/// there, the second steps. The out-arguments: no event, no termination, no
/// early return, lastSuccessfulTime = the FMU's time after the call.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Fmi3>(
    c: Fmi3Instance,
    t: f64,
    h: f64,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut f64,
) -> Fmi3Status {
    let mut update = None;
    let mut status = call::<M>(c, "fmi3DoStep", mask::DO_STEP, |comp| {
        out(event_handling_needed, "eventHandlingNeeded")?;
        out(terminate_simulation, "terminateSimulation")?;
        out(early_return, "earlyReturn")?;
        out(last_successful_time, "lastSuccessfulTime")?;
        if let Callbacks::Fmi3(Fmi3Callbacks {
            environment,
            intermediate_update: Some(f),
            ..
        }) = comp.callbacks
        {
            if comp.inst.wants_intermediate_update() {
                comp.inst.begin_intermediate_update(t, h)?;
                update = Some((f, environment));
                return Ok(Fmi3Status::Ok);
            }
        }
        ok(comp.inst.do_step3(t, h))
    });
    if let (Fmi3Status::Ok, Some((f, env))) = (status, update) {
        let (mut requested, mut early_time) = (FMI3_FALSE, t + h);
        // intermediateUpdateTime = t + h, set requested, get not allowed, a
        // tentative step that cannot return early.
        f(
            env,
            t + h,
            FMI3_TRUE,
            FMI3_FALSE,
            FMI3_FALSE,
            FMI3_FALSE,
            &mut requested,
            &mut early_time,
        );
        status = call::<M>(
            c,
            "fmi3DoStep (after intermediateUpdate)",
            mask::END_OF_STEP,
            |comp| ok(comp.inst.do_step3(t, h)),
        );
    }
    if !c.is_null() {
        let time = (*(c as *mut Component<M>)).inst.last_successful_time();
        for p in [event_handling_needed, terminate_simulation, early_return] {
            if let Some(p) = p.as_mut() {
                *p = FMI3_FALSE;
            }
        }
        if let Some(p) = last_successful_time.as_mut() {
            *p = time;
        }
    }
    status
}
