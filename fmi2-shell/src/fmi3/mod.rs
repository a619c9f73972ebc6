//! The FMI 3.0 Co-Simulation front of the shell: the same models, tables,
//! instance dispatch, FMU-state bytes and value checks as FMI 2.0, behind
//! the fmi3* entry points. What is FMI 3.0's own lives here:
//!
//! | module | what |
//! |---|---|
//! | [`types`] | the C types and the callbacks of fmi3InstantiateCoSimulation |
//! | [`mask`] | the allowed-state masks of the FMI 3.0 CS state machine |
//! | [`fns`] | the bodies of every fmi3* function of fmi3Functions.h |
//! | [`crate::export_fmi3!`] | the `extern "C"` functions, once per cdylib (next to the fmi2* ones) |
//! | [`xml`] | the FMI 3.0 modelDescription.xml, the instantiationToken and the documentation |
//!
//! and, here, what a model adds for FMI 3.0 ([`Fmi3`]: the value reference
//! of the independent variable `time` and the input clocks), the instance's
//! FMI 3.0 operations (the independent variable and the clocks in the get
//! and set dispatch, clock activation, the intermediate update of fmi3DoStep)
//! and the checks of a model's FMI 3.0 additions.
//!
//! Semantics that differ from FMI 2.0:
//!
//! * a call that returns fmi3Error ends in Terminated (the shell's
//!   [`FmiState::Error`]), an illegal call included; a panic returns
//!   fmi3Fatal and leaves only fmi3FreeInstance;
//! * no input derivatives: a master that knows the inputs at the end of the
//!   step gives them in the intermediate update that fmi3DoStep(t, h) asks
//!   for at t + h (`providesIntermediateUpdate`), and the shell hands the
//!   model the secant (u(t + h) − u(t)) / h of each continuous input it got
//!   as its first derivative: the same numbers as an FMI 2.0 master that
//!   sends secant derivatives. Without it (or for the inputs not given) the
//!   model extrapolates as it does without derivatives;
//! * Event Mode (`hasEventMode`, with eventModeUsed = true) and input
//!   clocks ([`InputClock`]): activating one in Event Mode pulses a
//!   Boolean input of the table for the next step, so the model sees the
//!   rising edge an FMI 2.0 master would set. Input clocks are triggered
//!   (no interval), cannot be deactivated, and an instance with
//!   eventModeUsed = false keeps working without them;
//! * the independent variable `time` (a Float64 not in the table, read-only).

mod exports;
pub mod fns;
pub mod types;
pub mod xml;

use crate::instance::Instance;
use crate::lifecycle::{ClockState, FmiState, FmiVersion};
use crate::model::Model;
use crate::table::Access;
use crate::R;
use std::path::PathBuf;

/// What a model adds to be exported as FMI 3.0: variables FMI 2.0 has no
/// use for, which are therefore not rows of the table.
pub trait Fmi3: Model {
    /// The value reference of the independent variable `time`.
    const TIME_VR: u32;
    /// The input clocks (none by default).
    const INPUT_CLOCKS: &'static [InputClock] = &[];
}

/// An FMI 3.0 input clock (triggered: the master activates it in Event Mode
/// whenever it has something to pass).
#[derive(Debug, Clone, Copy)]
pub struct InputClock {
    pub name: &'static str,
    pub vr: u32,
    pub description: &'static str,
    /// The discrete Boolean input the clock pulses: it is set true at the
    /// activation and false again when the next fmi3DoStep ends, so the
    /// model sees a rising edge at the communication point of the event.
    pub pulses: &'static str,
    /// The discrete inputs that take their values at the clock's
    /// activations (written with `clocks="vr"`; like every input, they can
    /// also be set in Step Mode, for masters without Event Mode).
    pub clocked: &'static [&'static str],
}

/// Allowed-state masks of the FMI 3.0 functions (CS state machine with
/// Event Mode; ANY is the super state "FMU State Settable": every state but
/// Fatal).
pub mod mask {
    use crate::lifecycle::FmiState::*;
    pub const INST: u32 = Instantiated as u32;
    pub const CONFIG: u32 = ConfigurationMode as u32;
    pub const INIT: u32 = InitializationMode as u32;
    pub const EVENT: u32 = EventMode as u32;
    pub const STEP: u32 = StepComplete as u32;
    pub const INTER: u32 = IntermediateUpdateMode as u32;
    pub const TERM: u32 = Terminated as u32;
    /// Terminated after an error.
    pub const ERR: u32 = Error as u32;
    pub const ANY: u32 = INST | CONFIG | INIT | EVENT | STEP | INTER | TERM | ERR;
    pub const ENTER_INIT: u32 = INST;
    pub const EXIT_INIT: u32 = INIT;
    pub const ENTER_EVENT: u32 = STEP;
    pub const TERMINATE: u32 = EVENT | STEP;
    pub const RESET: u32 = ANY;
    pub const GET: u32 = INST | INIT | EVENT | STEP | TERM | ERR;
    pub const SET: u32 = INST | INIT | EVENT | STEP | INTER;
    pub const GET_CLOCK: u32 = EVENT;
    pub const SET_CLOCK: u32 = EVENT;
    pub const STATE: u32 = INST | INIT | EVENT | STEP | TERM | ERR;
    pub const ENTER_CONFIG: u32 = INST | EVENT | STEP;
    pub const EXIT_CONFIG: u32 = CONFIG;
    pub const DISCRETE_STATES: u32 = EVENT;
    pub const ENTER_STEP: u32 = EVENT;
    pub const GET_OUTPUT_DER: u32 = STEP | TERM | ERR;
    pub const DO_STEP: u32 = STEP;
    /// The end of fmi3DoStep, after the intermediate update.
    pub const END_OF_STEP: u32 = INTER;
}

/// What a value reference of an FMI 3.0 instance names beyond the table.
enum Extra {
    Time,
    Clock(usize),
}

fn extra<M: Fmi3>(vr: u32) -> Option<Extra> {
    if vr == M::TIME_VR {
        return Some(Extra::Time);
    }
    M::INPUT_CLOCKS
        .iter()
        .position(|c| c.vr == vr)
        .map(Extra::Clock)
}

/// The error of accessing `time` or a clock as `family`.
fn extra_type_error<M: Fmi3>(e: &Extra, vr: u32, family: &str) -> String {
    let (name, ty) = match e {
        Extra::Time => ("time", "Float64"),
        Extra::Clock(i) => (M::INPUT_CLOCKS[*i].name, "Clock"),
    };
    format!("value reference {vr} ({name}) is of type {ty} but was accessed as {family}")
}

/// The table's input row of a clock's pulsed variable.
fn pulse_setter<M: Fmi3>(c: &InputClock) -> fn(&mut M::Inputs, f64) {
    match M::identity().vars.by_name(c.pulses).map(|v| v.access) {
        Some(Access::Input { set, .. }) => set,
        _ => unreachable!("Identity::check_fmi3: {} is an input", c.pulses),
    }
}

impl<M: Fmi3> Instance<M> {
    /// The instance of fmi3InstantiateCoSimulation: `required` are the
    /// requiredIntermediateVariables, honoured only with an intermediate
    /// update callback (`intermediate_update`), and must be continuous inputs.
    pub fn fmi3(
        resource_dir: Option<PathBuf>,
        event_mode_used: bool,
        required: &[u32],
        intermediate_update: bool,
    ) -> R<Self> {
        let id = M::identity();
        let mut inst = Instance::with_resource_dir(resource_dir);
        inst.version = FmiVersion::Fmi3;
        inst.state_id = id.instantiation_token();
        inst.event_mode_used = event_mode_used;
        inst.life.clocks = vec![ClockState::Inactive; M::INPUT_CLOCKS.len()];
        for &vr in required {
            let k = id.vars.continuous_inputs().position(|v| v.vr == vr);
            match k {
                Some(k) if intermediate_update => inst.intermediate[k].0 = true,
                Some(_) => {
                    return Err(format!(
                        "requiredIntermediateVariables expected none without an intermediateUpdate callback but names vr {vr}"
                    ))
                }
                None => {
                    return Err(format!(
                        "requiredIntermediateVariables expected continuous inputs (intermediateUpdate = true) but names vr {vr}"
                    ))
                }
            }
        }
        Ok(inst)
    }

    /// Refuses `time` and the clocks accessed as `family` (`time` is a Float64).
    pub fn refuse_extras(&self, vrs: &[u32], family: &str) -> R {
        for &vr in vrs {
            match extra::<M>(vr) {
                Some(Extra::Time) if family == "Float64" => {}
                Some(e) => return Err(extra_type_error::<M>(&e, vr, family)),
                None => {}
            }
        }
        Ok(())
    }

    /// fmi3Get{Float64, Int32, Boolean, …}: [`Instance::get_many`] with
    /// `time` read from the clock.
    pub fn get3(&self, vrs: &[u32], family: &str) -> R<Vec<f64>> {
        self.get3_noted(vrs, family).map(|(values, _)| values)
    }

    /// [`get3`](Self::get3) with the note of [`Instance::get_many_noted`].
    pub fn get3_noted(&self, vrs: &[u32], family: &str) -> R<(Vec<f64>, Option<String>)> {
        self.refuse_extras(vrs, family)?;
        let rows: Vec<u32> = vrs
            .iter()
            .copied()
            .filter(|vr| extra::<M>(*vr).is_none())
            .collect();
        let (values, note) = self.get_many_noted(&rows, family)?;
        let mut table = values.into_iter();
        let values = vrs
            .iter()
            .map(|&vr| match extra::<M>(vr) {
                Some(_) => self.life.time_s,
                None => table.next().expect("one value per row"),
            })
            .collect();
        Ok((values, note))
    }

    /// fmi3Set{Float64, …}: [`Instance::set_many`]; `time` and clocks are refused.
    pub fn set3(&mut self, family: &str, values: &[(u32, f64)]) -> R {
        let vrs: Vec<u32> = values.iter().map(|v| v.0).collect();
        self.refuse_extras(&vrs, family)?;
        if let Some(vr) = vrs.into_iter().find(|vr| *vr == M::TIME_VR) {
            return Err(format!(
                "time (vr {vr}) is the independent variable and cannot be set"
            ));
        }
        self.set_many(family, values)
    }

    /// The clocks of some value references (anything else is an error).
    fn clock_indices(&self, vrs: &[u32]) -> R<Vec<usize>> {
        vrs.iter()
            .map(|&vr| match extra::<M>(vr) {
                Some(Extra::Clock(i)) => Ok(i),
                Some(e) => Err(extra_type_error::<M>(&e, vr, "Clock")),
                None => Err(match M::identity().vars.by_vr(vr) {
                    Some(v) => format!(
                        "value reference {vr} ({}) is of type {} but was accessed as Clock",
                        v.name,
                        v.ty.name_in(FmiVersion::Fmi3)
                    ),
                    None => format!("unknown value reference {vr}"),
                }),
            })
            .collect()
    }

    /// fmi3GetClock: active = activated by fmi3SetClock in this Event Mode.
    pub fn get_clocks(&self, vrs: &[u32]) -> R<Vec<bool>> {
        Ok(self
            .clock_indices(vrs)?
            .into_iter()
            .map(|i| self.life.clocks[i] == ClockState::Active)
            .collect())
    }

    /// fmi3SetClock: activating pulses the clock's Boolean input; a clock
    /// cannot be deactivated (canBeDeactivated = false; setting an inactive
    /// one inactive is a no-op). All checked before any is set.
    pub fn set_clocks(&mut self, values: &[(u32, bool)]) -> R {
        let vrs: Vec<u32> = values.iter().map(|v| v.0).collect();
        let idx = self.clock_indices(&vrs)?;
        for (&i, &(vr, on)) in idx.iter().zip(values) {
            if !on && self.life.clocks[i] == ClockState::Active {
                return Err(format!(
                    "{} (vr {vr}) expected fmi3ClockActive (canBeDeactivated = false) but was fmi3ClockInactive",
                    M::INPUT_CLOCKS[i].name
                ));
            }
        }
        for (i, (_, on)) in idx.into_iter().zip(values) {
            if *on {
                let c = &M::INPUT_CLOCKS[i];
                pulse_setter::<M>(c)(&mut self.inputs, 1.0);
                self.life.clocks[i] = ClockState::Active;
            }
        }
        Ok(())
    }

    /// fmi3UpdateDiscreteStates and fmi3EnterStepMode: the FMU deactivates
    /// the active clocks (their pulses last until the next step ends).
    pub fn deactivate_clocks(&mut self) {
        for c in &mut self.life.clocks {
            if *c == ClockState::Active {
                *c = ClockState::Ticked;
            }
        }
    }

    /// fmi3EnterInitializationMode(startTime, stopTime).
    pub fn enter_initialization_mode3(&mut self, start_s: f64, stop_s: Option<f64>) -> R {
        self.setup_experiment(start_s, stop_s)?;
        self.enter_initialization_mode()
    }

    /// fmi3ExitInitializationMode: Event Mode if eventModeUsed, else Step Mode.
    pub fn exit_initialization_mode3(&mut self) -> R {
        self.exit_initialization_mode()?;
        if self.event_mode_used {
            self.life.state = FmiState::EventMode;
        }
        Ok(())
    }

    /// fmi3EnterEventMode (only with eventModeUsed = true).
    pub fn enter_event_mode(&mut self) -> R {
        if !self.event_mode_used {
            return Err(
                "eventModeUsed expected fmi3True at fmi3InstantiateCoSimulation to enter Event Mode but was fmi3False"
                    .into(),
            );
        }
        self.life.state = FmiState::EventMode;
        Ok(())
    }

    /// fmi3EnterStepMode.
    pub fn enter_step_mode(&mut self) {
        self.deactivate_clocks();
        self.life.state = FmiState::StepComplete;
    }

    /// Whether fmi3DoStep asks for an intermediate update (the master gave
    /// the callback and at least one continuous input to set in it).
    pub fn wants_intermediate_update(&self) -> bool {
        self.intermediate.iter().any(|(required, _)| *required)
    }

    /// The start of an fmi3DoStep(t, h) with an intermediate update: the
    /// arguments checked, IntermediateUpdateMode entered.
    pub fn begin_intermediate_update(&mut self, t_s: f64, h_s: f64) -> R {
        self.life.check_step(t_s, h_s)?;
        self.intermediate.iter_mut().for_each(|(_, v)| *v = None);
        self.life.state = FmiState::IntermediateUpdateMode;
        Ok(())
    }

    /// fmi3DoStep(t, h) after the intermediate update, if any: each
    /// continuous input the master set to u(t + h) gives the model the
    /// derivative (u(t + h) − u(t)) / h for the step, then takes u(t + h).
    /// On success the pulses of the clocks ticked before the step end.
    pub fn do_step3(&mut self, t_s: f64, h_s: f64) -> R {
        self.life.state = FmiState::StepComplete;
        let rows: Vec<_> = M::identity().vars.continuous_inputs().collect();
        let given: Vec<(usize, f64)> = self
            .intermediate
            .iter_mut()
            .enumerate()
            .filter_map(|(k, (_, v))| v.take().map(|x| (k, x)))
            .collect();
        for &(k, x) in &given {
            let Access::Input { get, .. } = rows[k].access else {
                unreachable!("a continuous input")
            };
            let d = (x - get(&self.inputs)) / h_s;
            if !d.is_finite() {
                return Err(format!(
                    "{} (vr {}) at t + h = {} gives a derivative {d} over the step",
                    rows[k].name,
                    rows[k].vr,
                    t_s + h_s
                ));
            }
            self.derivatives[k] = Some(d);
        }
        let r = self.do_step(t_s, h_s);
        self.derivatives.iter_mut().for_each(|d| *d = None);
        r?;
        for (k, x) in given {
            if let Access::Input { set, .. } = rows[k].access {
                set(&mut self.inputs, x);
            }
        }
        for (i, c) in M::INPUT_CLOCKS.iter().enumerate() {
            if self.life.clocks[i] == ClockState::Ticked {
                pulse_setter::<M>(c)(&mut self.inputs, 0.0);
                self.life.clocks[i] = ClockState::Inactive;
            }
        }
        Ok(())
    }
}

impl<M: Fmi3> crate::model::Identity<M> {
    /// Checks the model's FMI 3.0 additions against its table: `time` and
    /// the clocks have value references of their own, a clock pulses a
    /// discrete Boolean input and clocks discrete inputs.
    pub fn check_fmi3(&self) -> R {
        let mut extra: Vec<(&str, u32)> = vec![("time", M::TIME_VR)];
        extra.extend(M::INPUT_CLOCKS.iter().map(|c| (c.name, c.vr)));
        for (i, (name, vr)) in extra.iter().enumerate() {
            if let Some(v) = self.vars.by_vr(*vr) {
                return Err(format!(
                    "{name} (vr {vr}): value reference of {} too",
                    v.name
                ));
            }
            if extra[..i].iter().any(|(n, w)| w == vr || n == name)
                || self.vars.by_name(name).is_some()
            {
                return Err(format!(
                    "{name} (vr {vr}): name or value reference used twice"
                ));
            }
        }
        let discrete_input = |name: &str| {
            self.vars
                .by_name(name)
                .filter(|v| matches!(v.access, Access::Input { discrete: true, .. }))
        };
        for c in M::INPUT_CLOCKS {
            match discrete_input(c.pulses) {
                Some(v) if v.ty == crate::table::Type::Boolean => {}
                _ => {
                    return Err(format!(
                        "{}: pulses {} expected a discrete Boolean input",
                        c.name, c.pulses
                    ))
                }
            }
            if let Some(n) = c.clocked.iter().find(|n| discrete_input(n).is_none()) {
                return Err(format!("{}: clocks {n} expected a discrete input", c.name));
            }
        }
        Ok(())
    }
}
