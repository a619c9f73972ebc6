//! A tiny model for the shell's own tests, and a master around the generic
//! entry-point bodies (`fns`) that captures the log lines. The model is
//! x' = gain · (u + du/dt) with a parameter of each type; u = 13 panics in
//! the step, u = 99 fails it, u = 7 warns. It counts the rising edges of
//! `flag` it sees at its steps (`edges`), with the level `level` at the
//! last one (`last_level`). For FMI 3.0 it has `time` at vr 99 and an
//! input clock `tick` (vr 98) that pulses `flag` and clocks `level`.

#![allow(dead_code)]

use drins_fmi2_shell::types::*;
use drins_fmi2_shell::xml::LOG_CATEGORIES;
use drins_fmi2_shell::{
    fns, Access, Component, Ctx, Events, Fmi3, FmiState, GuidCell, Identity, InputClock, Model,
    Table, Type, Var, LOG_EVENTS, LOG_WARNING, R,
};
use serde::{Deserialize, Serialize};
use std::cell::{Cell, RefCell};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::{Mutex, OnceLock};

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub gain: f64,
    pub mode: i32,
    pub label: String,
    pub fail_init: bool,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    pub u: f64,
    pub flag: bool,
    pub level: f64,
}

#[derive(Debug, Clone)]
pub struct Toy {
    pub x: f64,
    pub steps: u32,
    /// The derivative of u the last step was given.
    pub last_der: Option<f64>,
    /// Rising edges of flag seen at steps, flag at the last step, level at the last edge.
    pub edges: u32,
    pub flag_prev: bool,
    pub last_level: f64,
}

#[derive(Debug, Serialize, Deserialize)]
pub struct Saved {
    edges: u32,
    flag_prev: bool,
    last_level: f64,
    x: f64,
    steps: u32,
    last_der: Option<f64>,
}

thread_local! {
    /// Views built and models initialized on this thread.
    pub static VIEWS: Cell<u32> = const { Cell::new(0) };
    pub static INITS: Cell<u32> = const { Cell::new(0) };
}

pub struct View<'a>(&'a Toy);

pub type Getter = fn(&View) -> f64;

fn b(x: bool) -> f64 {
    x as u8 as f64
}

pub const MODES: drins_fmi2_shell::Choices =
    &[("a", 0, "first"), ("b", 1, "second"), ("c", 2, "third")];

pub static VARS: &[Var<Toy>] = &[
    Var {
        name: "u",
        vr: 0,
        ty: Type::Real,
        unit: None,
        min: Some(-100.0),
        max: Some(100.0),
        description: "Input",
        access: Access::Input {
            get: |i| i.u,
            set: |i, v| i.u = v,
            discrete: false,
        },
    },
    Var {
        name: "flag",
        vr: 1,
        ty: Type::Boolean,
        unit: None,
        min: None,
        max: None,
        description: "A discrete input",
        access: Access::Input {
            get: |i| b(i.flag),
            set: |i, v| i.flag = v != 0.0,
            discrete: true,
        },
    },
    Var {
        name: "gain",
        vr: 10,
        ty: Type::Real,
        unit: None,
        min: Some(0.0),
        max: None,
        description: "Gain",
        access: Access::Param {
            get: |p| p.gain,
            set: |p, v| p.gain = v,
        },
    },
    Var {
        name: "mode",
        vr: 11,
        ty: Type::Choice(MODES),
        unit: None,
        min: Some(0.0),
        max: Some(2.0),
        description: "Mode",
        access: Access::Param {
            get: |p| p.mode as f64,
            set: |p, v| p.mode = v as i32,
        },
    },
    Var {
        name: "label",
        vr: 12,
        ty: Type::String,
        unit: None,
        min: None,
        max: None,
        description: "Label",
        access: Access::Text {
            get: |p| &p.label,
            set: |p, v| p.label = v.to_string(),
        },
    },
    Var {
        name: "fail_init",
        vr: 13,
        ty: Type::Boolean,
        unit: None,
        min: None,
        max: None,
        description: "Makes initialization fail",
        access: Access::Param {
            get: |p| b(p.fail_init),
            set: |p, v| p.fail_init = v != 0.0,
        },
    },
    Var {
        name: "x",
        vr: 20,
        ty: Type::Real,
        unit: None,
        min: None,
        max: None,
        description: "State",
        access: Access::Output((|v: &View| v.0.x) as Getter),
    },
    Var {
        name: "steps",
        vr: 21,
        ty: Type::Integer,
        unit: None,
        min: None,
        max: None,
        description: "Steps taken",
        access: Access::Output((|v: &View| v.0.steps as f64) as Getter),
    },
    Var {
        name: "edges",
        vr: 22,
        ty: Type::Integer,
        unit: None,
        min: None,
        max: None,
        description: "Rising edges of flag seen at steps",
        access: Access::Output((|v: &View| v.0.edges as f64) as Getter),
    },
    Var {
        name: "level",
        vr: 2,
        ty: Type::Real,
        unit: None,
        min: None,
        max: None,
        description: "A discrete input read at the edges of flag",
        access: Access::Input {
            get: |i| i.level,
            set: |i, v| i.level = v,
            discrete: true,
        },
    },
    Var {
        name: "last_level",
        vr: 23,
        ty: Type::Real,
        unit: None,
        min: None,
        max: None,
        description: "level at the last edge",
        access: Access::Output((|v: &View| v.0.last_level) as Getter),
    },
];

/// The toy's input clock.
pub const TICK: InputClock = InputClock {
    name: "tick",
    vr: 98,
    description: "Pulses flag",
    pulses: "flag",
    clocked: &["level"],
};

impl Fmi3 for Toy {
    const TIME_VR: u32 = 99;
    const INPUT_CLOCKS: &'static [InputClock] = &[TICK];
}

impl Model for Toy {
    type Params = Params;
    type Inputs = Inputs;
    type Getter = Getter;
    type View<'a> = View<'a>;
    type Saved = Saved;
    const STATE_VERSION: u32 = 7;

    fn identity() -> &'static Identity<Self> {
        static ID: OnceLock<Identity<Toy>> = OnceLock::new();
        ID.get_or_init(|| Identity {
            model_name: "Toy",
            model_identifier: "Toy",
            description: "A toy model of the shell's tests",
            generation_tool: "tests",
            source: "fmi2-shell/tests/toy/mod.rs",
            can_interpolate_inputs: true,
            units: &[],
            log_categories: LOG_CATEGORIES,
            default_experiment: (0.0, 10.0, 1.0),
            behaviour_html: "<p>Toy.</p>",
            vars: Table(VARS),
            annotate: |_| None,
            guid: GuidCell::default(),
        })
    }

    fn init(ctx: &Ctx<Self>, events: &mut Events) -> R<Self> {
        INITS.with(|c| c.set(c.get() + 1));
        if ctx.params.fail_init {
            return Err("fail_init (vr 13) is set".into());
        }
        events.push(
            LOG_EVENTS,
            format!("toy initialized at {}", ctx.start_time_s),
        );
        Ok(Toy {
            x: ctx.inputs.u,
            steps: 0,
            last_der: None,
            edges: 0,
            flag_prev: false,
            last_level: 0.0,
        })
    }

    fn step(
        &mut self,
        ctx: &Ctx<Self>,
        der: &[Option<f64>],
        _t: f64,
        h: f64,
        events: &mut Events,
    ) -> R {
        let u = ctx.inputs.u;
        if u == 13.0 {
            panic!("toy panic at u = 13");
        }
        if u == 99.0 {
            return Err("u = 99 expected anything else".into());
        }
        if u == 7.0 {
            events.push(LOG_WARNING, "u = 7 is suspicious".into());
        }
        self.last_der = der[0];
        self.x += ctx.params.gain * (u + der[0].unwrap_or(0.0)) * h;
        self.steps += 1;
        if ctx.inputs.flag && !self.flag_prev {
            self.edges += 1;
            self.last_level = ctx.inputs.level;
        }
        self.flag_prev = ctx.inputs.flag;
        Ok(())
    }

    fn view(&self) -> View<'_> {
        VIEWS.with(|c| c.set(c.get() + 1));
        View(self)
    }

    fn output(view: &View<'_>, get: Getter) -> f64 {
        get(view)
    }

    fn save(&self) -> Saved {
        Saved {
            edges: self.edges,
            flag_prev: self.flag_prev,
            last_level: self.last_level,
            x: self.x,
            steps: self.steps,
            last_der: self.last_der,
        }
    }

    fn restore(ctx: &Ctx<Self>, _time_s: f64, s: Saved) -> R<Self> {
        let mut m = Self::init(ctx, &mut Events::default())?;
        if !s.x.is_finite() {
            return Err(format!("x = {} expected finite", s.x));
        }
        m.x = s.x;
        m.steps = s.steps;
        m.last_der = s.last_der;
        m.edges = s.edges;
        m.flag_prev = s.flag_prev;
        m.last_level = s.last_level;
        Ok(m)
    }
}

pub type Comp = Component<Toy>;

/// One logged line: status, category, message.
pub type Line = (c_int, String, String);

/// The logger: a Rust function with the fixed arguments of
/// fmi2CallbackLogger, called through the variadic type. The shell always
/// passes exactly ("%s", msg), and on x86-64 System V (the only platform
/// these tests run on) a variadic call passes those arguments in the same
/// registers as a non-variadic one.
unsafe extern "C" fn capture(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    _fmt: *const c_char,
    msg: *const c_char,
) {
    (*(env as *const Env)).push(status, category, msg);
}

pub fn logger() -> Fmi2CallbackLogger {
    // SAFETY: see `capture`.
    unsafe { std::mem::transmute::<*const (), Fmi2CallbackLogger>(capture as *const ()) }
}

/// What the callbacks of either version see: the log lines and (FMI 3.0)
/// what the intermediate update does (called with the instance and
/// intermediateUpdateTime).
#[derive(Default)]
pub struct Env {
    pub lines: Mutex<Vec<Line>>,
    pub instance: Cell<*mut c_void>,
    #[allow(clippy::type_complexity)]
    pub on_update: RefCell<Option<Box<dyn FnMut(*mut c_void, f64)>>>,
    /// intermediateUpdateTime of every callback.
    pub updates: RefCell<Vec<f64>>,
}

impl Env {
    unsafe fn push(&self, status: c_int, category: *const c_char, msg: *const c_char) {
        let s = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
        self.lines
            .lock()
            .unwrap()
            .push((status, s(category), s(msg)));
    }

    pub fn as_ptr(&self) -> *mut c_void {
        self as *const Env as *mut c_void
    }

    /// The messages logged so far.
    pub fn texts(&self) -> Vec<String> {
        self.lines
            .lock()
            .unwrap()
            .iter()
            .map(|l| l.2.clone())
            .collect()
    }
}

/// A master of one Toy instance, of either version.
pub trait Master {
    fn handle(&self) -> *mut c_void;
    fn env(&self) -> &Env;

    /// The component behind the handle, as a master holds it (a raw
    /// pointer): the tests use one such borrow at a time.
    #[allow(clippy::mut_from_ref)]
    fn comp(&self) -> &mut Comp {
        // SAFETY: a live component of this master.
        unsafe { &mut *(self.handle() as *mut Comp) }
    }

    fn state(&self) -> FmiState {
        self.comp().inst.state()
    }

    fn lines(&self) -> Vec<Line> {
        self.env().lines.lock().unwrap().clone()
    }

    /// The messages logged so far, one per line.
    fn text(&self) -> String {
        self.env()
            .texts()
            .iter()
            .map(|l| format!("{l}\n"))
            .collect()
    }

    fn clear(&self) {
        self.env().lines.lock().unwrap().clear();
    }

    fn time(&self) -> f64 {
        self.comp().inst.last_successful_time()
    }
}

/// A function under test in the mask tests: its name, the states it is
/// allowed in, a call with valid arguments (given a donor FMU state).
pub type Case<F> = (
    &'static str,
    &'static [FmiState],
    fn(&F, *mut c_void) -> drins_fmi2_shell::types::Status,
);

/// Checks one call of `name` made in state `s` of version `v` (with the
/// status it returned): if `allowed`, it was not refused as illegal and did
/// not panic; else it returned the error status, left the FMU in `after`
/// and logged one line "<name>: Illegal call sequence: expected state
/// <expected…> but was <s>" in logStatusError. Returns whether it was allowed.
#[allow(clippy::too_many_arguments)]
pub fn check_mask(
    f: &impl Master,
    name: &str,
    s: FmiState,
    v: drins_fmi2_shell::FmiVersion,
    allowed: bool,
    status: drins_fmi2_shell::types::Status,
    expected: &str,
    after: FmiState,
) -> bool {
    use drins_fmi2_shell::types::Status;
    let illegal = format!("{name}: Illegal call sequence");
    if allowed {
        let logged = f.text();
        assert!(!logged.contains(&illegal), "{name} in {s:?}: {logged}");
        assert_ne!(status, Status::Fatal, "{name} in {s:?}");
        return true;
    }
    assert_eq!(status, Status::Error, "{name} in {s:?}");
    assert_eq!(
        f.state(),
        after,
        "{name} in {s:?}: the state after the refusal"
    );
    let lines = f.lines();
    assert_eq!(lines.len(), 1, "{name} in {s:?}: {lines:?}");
    let (status, category, msg) = &lines[0];
    assert!(
        msg.starts_with(&format!("{illegal}: expected state {expected}"))
            && msg.ends_with(&format!("but was {}", s.name_in(v))),
        "{msg}"
    );
    assert_eq!(
        (*status, category.as_str()),
        (Status::Error as i32, "logStatusError")
    );
    false
}

/// A master of one FMI 2.0 Toy instance.
pub struct Fmu {
    pub c: Fmi2Component,
    pub env: Box<Env>,
}

impl Master for Fmu {
    fn handle(&self) -> *mut c_void {
        self.c
    }
    fn env(&self) -> &Env {
        &self.env
    }
}

impl Fmu {
    pub fn new() -> Self {
        Self::with_logger(true)
    }

    /// `with`: with the capturing logger, else a NULL logger.
    pub fn with_logger(with: bool) -> Self {
        let env = Box::<Env>::default();
        let cb = Fmi2CallbackFunctions {
            logger: with.then(logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: env.as_ptr(),
        };
        let name = CString::new("toy").unwrap();
        let guid = CString::new(Toy::identity().guid()).unwrap();
        // SAFETY: valid strings and callbacks.
        let c = unsafe {
            fns::instantiate::<Toy>(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                null(),
                &cb,
                0,
            )
        };
        assert!(!c.is_null());
        Fmu { c, env }
    }

    /// An instance brought into `s` by calls (StepFailed, which the toy
    /// never enters itself, is set directly).
    pub fn in_state(s: FmiState) -> Self {
        let f = Fmu::new();
        unsafe {
            if s != FmiState::Instantiated {
                assert_eq!(fns::enter_initialization_mode::<Toy>(f.c), Fmi2Status::Ok);
            }
            if !matches!(s, FmiState::Instantiated | FmiState::InitializationMode) {
                assert_eq!(fns::exit_initialization_mode::<Toy>(f.c), Fmi2Status::Ok);
            }
            match s {
                FmiState::StepFailed => f.comp().inst.set_state(FmiState::StepFailed),
                FmiState::Terminated => assert_eq!(fns::terminate::<Toy>(f.c), Fmi2Status::Ok),
                FmiState::Error => {
                    assert_eq!(fns::do_step::<Toy>(f.c, 0.0, -1.0), Fmi2Status::Error)
                }
                _ => {}
            }
        }
        assert_eq!(f.state(), s);
        f.clear();
        f
    }

    pub fn set_real(&self, vr: u32, x: f64) -> Fmi2Status {
        unsafe { fns::set_values::<Toy, f64>(self.c, "fmi2SetReal", "Real", &vr, 1, &x, |x| x) }
    }

    pub fn get_real(&self, vr: u32) -> (Fmi2Status, f64) {
        let mut x = f64::NAN;
        let s = unsafe {
            fns::get_values::<Toy, f64>(self.c, "fmi2GetReal", "Real", &vr, 1, &mut x, |x| x)
        };
        (s, x)
    }

    pub fn step(&self, t: f64, h: f64) -> Fmi2Status {
        unsafe { fns::do_step::<Toy>(self.c, t, h) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fns::free_instance::<Toy>(self.c) };
    }
}

pub fn no_state() -> Fmi2FmuState {
    null_mut()
}

// ------------------------------------------------------------------ FMI 3.0

use drins_fmi2_shell::fmi3::fns as fns3;
use drins_fmi2_shell::fmi3::types::*;

/// The FMI 3.0 logMessage callback of the toy masters.
pub unsafe extern "C" fn log3(
    env: Fmi3InstanceEnvironment,
    status: Fmi3Status,
    category: Fmi3String,
    msg: Fmi3String,
) {
    (*(env as *const Env)).push(status as c_int, category, msg);
}

#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn update3(
    env: Fmi3InstanceEnvironment,
    t: f64,
    set_requested: Fmi3Boolean,
    get_allowed: Fmi3Boolean,
    step_finished: Fmi3Boolean,
    can_return_early: Fmi3Boolean,
    early_requested: *mut Fmi3Boolean,
    _early_time: *mut f64,
) {
    let env = &*(env as *const Env);
    assert_eq!(
        (set_requested, get_allowed, step_finished, can_return_early),
        (1, 0, 0, 0)
    );
    *early_requested = 0;
    env.updates.borrow_mut().push(t);
    if let Some(f) = env.on_update.borrow_mut().as_mut() {
        f(env.instance.get(), t);
    }
}

/// A master of one FMI 3.0 Toy instance (loggingOn = true, logCalls off).
pub struct Fmu3 {
    pub c: Fmi3Instance,
    pub env: Box<Env>,
}

impl Fmu3 {
    /// `event_mode`: eventModeUsed; `required`: the
    /// requiredIntermediateVariables (with the update callback if any).
    pub fn new(event_mode: bool, required: &[u32]) -> Self {
        let env = Box::<Env>::default();
        let name = CString::new("toy3").unwrap();
        let token = CString::new(Toy::identity().instantiation_token()).unwrap();
        let c = unsafe {
            fns3::instantiate_co_simulation::<Toy>(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                1,
                event_mode as u8,
                required.as_ptr(),
                required.len(),
                env.as_ptr(),
                Some(log3),
                (!required.is_empty()).then_some(update3 as Fmi3IntermediateUpdateCallback),
            )
        };
        assert!(!c.is_null(), "{:?}", env.lines.lock().unwrap());
        env.instance.set(c);
        let f = Fmu3 { c, env };
        let calls = [c"logCalls".as_ptr()];
        assert_eq!(
            unsafe { fns3::set_debug_logging::<Toy>(f.c, 0, 1, calls.as_ptr()) },
            Fmi3Status::Ok
        );
        f.clear();
        f
    }

    /// An event-mode instance brought into `s` by calls (the states the toy
    /// cannot reach by calls are set directly, with a model).
    pub fn in_state(s: FmiState) -> Self {
        use FmiState::*;
        let f = Fmu3::new(true, &[0]);
        unsafe {
            if s != Instantiated && s != ConfigurationMode {
                assert_eq!(
                    fns3::enter_initialization_mode::<Toy>(f.c, 0.0, 0, 0.0),
                    Fmi3Status::Ok
                );
            }
            if !matches!(s, Instantiated | ConfigurationMode | InitializationMode) {
                assert_eq!(fns3::exit_initialization_mode::<Toy>(f.c), Fmi3Status::Ok);
                assert_eq!(f.state(), EventMode);
            }
            if !matches!(
                s,
                Instantiated | ConfigurationMode | InitializationMode | EventMode
            ) {
                assert_eq!(fns3::enter_step_mode::<Toy>(f.c), Fmi3Status::Ok);
            }
            match s {
                Terminated => assert_eq!(fns3::terminate::<Toy>(f.c), Fmi3Status::Ok),
                Error => assert_eq!(f.step(0.0, -1.0), Fmi3Status::Error),
                ConfigurationMode | IntermediateUpdateMode | Fatal => f.comp().inst.set_state(s),
                _ => {}
            }
        }
        assert_eq!(f.state(), s);
        f.clear();
        f
    }

    pub fn set_f64(&self, vr: u32, x: f64) -> Fmi3Status {
        unsafe {
            fns3::set_values::<Toy, f64>(self.c, "fmi3SetFloat64", "Float64", &vr, 1, &x, 1, |x| x)
        }
    }

    pub fn get_f64(&self, vr: u32) -> (Fmi3Status, f64) {
        let mut x = f64::NAN;
        let s = unsafe {
            fns3::get_values::<Toy, f64>(
                self.c,
                "fmi3GetFloat64",
                "Float64",
                &vr,
                1,
                &mut x,
                1,
                |x| x,
            )
        };
        (s, x)
    }

    pub fn get_i32(&self, vr: u32) -> (Fmi3Status, i32) {
        let mut x = -1;
        let s = unsafe {
            fns3::get_values::<Toy, i32>(self.c, "fmi3GetInt32", "Int32", &vr, 1, &mut x, 1, |x| {
                x as i32
            })
        };
        (s, x)
    }

    /// fmi3DoStep with all out-arguments: (status, eventHandlingNeeded,
    /// terminateSimulation, earlyReturn, lastSuccessfulTime).
    pub fn step_out(&self, t: f64, h: f64) -> (Fmi3Status, [u8; 3], f64) {
        let (mut a, mut b, mut c, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        let s = unsafe { fns3::do_step::<Toy>(self.c, t, h, &mut a, &mut b, &mut c, &mut last) };
        (s, [a, b, c], last)
    }

    pub fn step(&self, t: f64, h: f64) -> Fmi3Status {
        self.step_out(t, h).0
    }
}

impl Master for Fmu3 {
    fn handle(&self) -> *mut c_void {
        self.c
    }
    fn env(&self) -> &Env {
        &self.env
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fns3::free_instance::<Toy>(self.c) };
    }
}
