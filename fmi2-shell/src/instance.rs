//! One FMU instance in safe Rust: the lifecycle, the parameters and inputs
//! of the model's table, the pending input derivatives and the model once
//! built. Every fmi2* and fmi3* call ends here after [`crate::fns`] or
//! [`crate::fmi3::fns`] checked its pointers and its state mask; the same
//! methods serve tests and tools that drive a model without the C layer.
//! The variable dispatch (type checks, atomic set arrays, fixed parameters,
//! outputs, one view per get) is the same for both versions; an FMI 3.0
//! instance names types the FMI 3.0 way and, in IntermediateUpdateMode,
//! takes the intermediate values of its continuous inputs (see
//! [`crate::fmi3`]).

use crate::lifecycle::{FmiState, FmiVersion, Lifecycle};
use crate::model::{Ctx, Events, Model};
use crate::table::{Access, Var};
use crate::R;
use std::cell::OnceCell;
use std::path::PathBuf;

pub struct Instance<M: Model> {
    pub(crate) life: Lifecycle,
    pub(crate) params: M::Params,
    pub(crate) inputs: M::Inputs,
    /// First derivatives of the continuous inputs for the next step
    /// (fmi2SetRealInputDerivatives), cleared after it.
    pub(crate) derivatives: Vec<Option<f64>>,
    /// The model, from fmi2ExitInitializationMode on.
    pub(crate) model: Option<M>,
    pub(crate) resource_dir: Option<PathBuf>,
    pub(crate) events: Events,
    /// The version of the front that made the instance.
    pub(crate) version: FmiVersion,
    /// What its FMU states carry in their header and handles: the GUID
    /// (FMI 2.0) or the instantiationToken (FMI 3.0).
    pub(crate) state_id: &'static str,
    /// FMI 3.0: eventModeUsed of fmi3InstantiateCoSimulation.
    pub(crate) event_mode_used: bool,
    /// FMI 3.0, per continuous input: whether the master set it among its
    /// requiredIntermediateVariables (with an intermediateUpdate callback),
    /// and the value it set in the current IntermediateUpdateMode.
    pub(crate) intermediate: Vec<(bool, Option<f64>)>,
    /// The message of the call that put the instance in Error, kept until
    /// the next error after it left Error (fmi2Reset clears it).
    pub(crate) error: Option<String>,
    /// The message of the last call that returned a warning.
    pub(crate) warning: Option<String>,
}

impl<M: Model> Default for Instance<M> {
    fn default() -> Self {
        let n = M::identity().n_continuous_inputs();
        Instance {
            life: Lifecycle::default(),
            params: M::Params::default(),
            inputs: M::Inputs::default(),
            derivatives: vec![None; n],
            model: None,
            resource_dir: None,
            events: Events::default(),
            version: FmiVersion::Fmi2,
            state_id: M::identity().guid(),
            event_mode_used: false,
            intermediate: vec![(false, None); n],
            error: None,
            warning: None,
        }
    }
}

/// The context of a model call, from the instance's fields (a function, not
/// a method, so that the model can be borrowed mutably next to it).
pub(crate) fn ctx<'a, M: Model>(
    params: &'a M::Params,
    inputs: &'a M::Inputs,
    life: &Lifecycle,
    resource_dir: &'a Option<PathBuf>,
) -> Ctx<'a, M> {
    Ctx {
        params,
        inputs,
        start_time_s: life.start_time_s,
        stop_time_s: life.stop_time_s,
        resource_dir: resource_dir.as_deref(),
    }
}

impl<M: Model> Instance<M> {
    pub fn new() -> Self {
        Self::default()
    }

    /// An instance whose model finds its files in `dir` (fmi2Instantiate's
    /// resource location).
    pub fn with_resource_dir(dir: Option<PathBuf>) -> Self {
        Instance {
            resource_dir: dir,
            ..Self::default()
        }
    }

    pub fn state(&self) -> FmiState {
        self.life.state
    }

    /// The FMI version of the front that made the instance.
    pub fn version(&self) -> FmiVersion {
        self.version
    }

    /// Moves to `s` (the shell uses it for the Error state; tests to reach
    /// StepFailed, which these models never enter themselves).
    pub fn set_state(&mut self, s: FmiState) {
        self.life.state = s;
    }

    /// A call failed with `msg`: the instance moves to `to` (Error, or
    /// Fatal after a panic of an FMI 3.0 call); `msg` becomes the health's
    /// message unless the instance already was in Error or Fatal (the
    /// first error is the cause, the later ones its consequences).
    pub fn fail(&mut self, to: FmiState, msg: &str) {
        if !matches!(self.life.state, FmiState::Error | FmiState::Fatal) {
            self.error = Some(msg.to_string());
        }
        self.life.state = to;
    }

    /// A call returned a warning with `msg`.
    pub fn warned(&mut self, msg: &str) {
        self.warning = Some(msg.to_string());
    }

    /// The instance's health, what the `status` and `status.message` rows
    /// read ([`crate::table::health_rows`]): 2 and the error that put it
    /// there while the instance is in Error (or Fatal); else 1 and the last
    /// warning if a call returned one since instantiation or reset; else 0.
    pub fn health(&self) -> (i32, String) {
        match (self.life.state, &self.warning) {
            (FmiState::Error | FmiState::Fatal, _) => (
                2,
                self.error.clone().unwrap_or_else(|| {
                    "in Error since an FMU state taken in Error was restored".into()
                }),
            ),
            (_, Some(w)) => (1, w.clone()),
            (_, None) => (0, String::new()),
        }
    }

    pub fn lifecycle(&self) -> &Lifecycle {
        &self.life
    }

    pub fn params(&self) -> &M::Params {
        &self.params
    }

    pub fn inputs(&self) -> &M::Inputs {
        &self.inputs
    }

    pub fn derivatives(&self) -> &[Option<f64>] {
        &self.derivatives
    }

    pub fn model(&self) -> Option<&M> {
        self.model.as_ref()
    }

    /// The events logged since the last [`take_events`](Self::take_events).
    pub fn events(&self) -> &[(usize, String)] {
        &self.events.0
    }

    pub fn take_events(&mut self) -> Vec<(usize, String)> {
        std::mem::take(&mut self.events.0)
    }

    fn table(&self) -> &'static crate::table::Table<M> {
        &M::identity().vars
    }

    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> R {
        self.life.setup_experiment(start_s, stop_s)
    }

    pub fn enter_initialization_mode(&mut self) -> R {
        self.life.state = FmiState::InitializationMode;
        Ok(())
    }

    /// Builds the model from the parameters and the inputs at the start time.
    pub fn exit_initialization_mode(&mut self) -> R {
        let c = ctx::<M>(&self.params, &self.inputs, &self.life, &self.resource_dir);
        let model = M::init(&c, &mut self.events)?;
        self.model = Some(model);
        self.life.time_s = self.life.start_time_s;
        self.life.state = FmiState::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) -> R {
        self.life.state = FmiState::Terminated;
        Ok(())
    }

    /// A new instance as instantiation made this one: the same resource
    /// directory, version, state id, eventModeUsed, intermediate variables
    /// and number of clocks, with the start values.
    pub fn fresh(&self) -> Self {
        let mut fresh = Instance {
            resource_dir: self.resource_dir.clone(),
            version: self.version,
            state_id: self.state_id,
            event_mode_used: self.event_mode_used,
            intermediate: self.intermediate.iter().map(|(r, _)| (*r, None)).collect(),
            ..Self::default()
        };
        fresh.life.clocks = vec![crate::lifecycle::ClockState::Inactive; self.life.clocks.len()];
        fresh
    }

    /// fmi2Reset / fmi3Reset: back to Instantiated with the start values
    /// ([`fresh`](Self::fresh)).
    pub fn reset(&mut self) {
        *self = self.fresh();
    }

    /// Reads one variable as f64 (`family` = "Real" | "Integer" | "Boolean").
    pub fn get(&self, vr: u32, family: &str) -> R<f64> {
        Ok(self.get_many(&[vr], family)?[0])
    }

    /// Reads several variables of one family (one fmi2Get* call). The
    /// outputs of one call share one view of the model; in
    /// InitializationMode the view is of the model as it would be built now
    /// (built once per call). In Error, an output that cannot be computed
    /// (no model, and the parameters do not build one) reads NaN (Integer
    /// and Boolean: 0) so that the call still answers for the others,
    /// `status` first ([`get_many_noted`](Self::get_many_noted) says so).
    pub fn get_many(&self, vrs: &[u32], family: &str) -> R<Vec<f64>> {
        self.get_many_noted(vrs, family).map(|(values, _)| values)
    }

    /// [`get_many`](Self::get_many) and, in Error, the note on the outputs
    /// that could not be computed, for the log.
    pub fn get_many_noted(&self, vrs: &[u32], family: &str) -> R<(Vec<f64>, Option<String>)> {
        let built: OnceCell<R<M>> = OnceCell::new();
        let view_cell: OnceCell<R<M::View<'_>>> = OnceCell::new();
        let view = || {
            view_cell.get_or_init(|| match &self.model {
                Some(m) => Ok(m.view()),
                None => {
                    let c = ctx::<M>(&self.params, &self.inputs, &self.life, &self.resource_dir);
                    match built.get_or_init(|| M::init(&c, &mut Events::default())) {
                        Ok(m) => Ok(m.view()),
                        Err(e) => Err(e.clone()),
                    }
                }
            })
        };
        let failed = matches!(self.life.state, FmiState::Error | FmiState::Fatal);
        let mut note = None;
        let mut values = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let v = self.table().get_in(vr, family, self.version)?;
            values.push(match v.access {
                Access::Param { get, .. } => get(&self.params),
                Access::Input { get, .. } => get(&self.inputs),
                Access::Health(_) => self.health().0 as f64,
                Access::Output(get) => match view() {
                    Ok(view) => M::output(view, get),
                    Err(e) if failed => {
                        note.get_or_insert_with(|| format!(
                            "{} (vr {vr}) and the other outputs of the model cannot be computed in state Error ({e}): they read NaN (Integers and Booleans 0); status and status.message say why",
                            v.name
                        ));
                        if v.ty == crate::table::Type::Real {
                            f64::NAN
                        } else {
                            0.0
                        }
                    }
                    Err(e) => {
                        return Err(format!("{} (vr {vr}) cannot be computed yet: {e}", v.name))
                    }
                },
                Access::Text { .. } => unreachable!("a String row is not of a numeric family"),
            });
        }
        Ok((values, note))
    }

    /// Writes one variable; the value is checked against the table first.
    pub fn set(&mut self, vr: u32, family: &str, value: f64) -> R {
        self.set_many(family, &[(vr, value)])
    }

    /// Writes several variables (one fmi2Set* call): every value is checked
    /// first and nothing is written unless all pass. In IntermediateUpdateMode
    /// the values are the intermediate values of continuous inputs at the
    /// callback's time (kept aside for the step, see [`crate::fmi3`]).
    pub fn set_many(&mut self, family: &str, values: &[(u32, f64)]) -> R {
        let checked = values
            .iter()
            .map(|&(vr, x)| {
                let v = self.settable(vr, family)?;
                v.check_value(x)?;
                Ok((v, x))
            })
            .collect::<R<Vec<_>>>()?;
        if self.life.state == FmiState::IntermediateUpdateMode {
            let slots = checked
                .iter()
                .map(|(v, x)| self.intermediate_slot(v).map(|k| (k, *x)))
                .collect::<R<Vec<_>>>()?;
            for (k, x) in slots {
                self.intermediate[k].1 = Some(x);
            }
            return Ok(());
        }
        for (v, x) in checked {
            match v.access {
                Access::Param { set, .. } => set(&mut self.params, x),
                Access::Input { set, .. } => set(&mut self.inputs, x),
                Access::Text { .. } | Access::Output(_) | Access::Health(_) => {
                    unreachable!("rejected by settable")
                }
            }
        }
        Ok(())
    }

    /// The continuous-input slot of a row set in IntermediateUpdateMode: a
    /// continuous input among the master's requiredIntermediateVariables.
    fn intermediate_slot(&self, v: &Var<M>) -> R<usize> {
        self.table()
            .continuous_inputs()
            .position(|x| x.vr == v.vr)
            .filter(|k| self.intermediate[*k].0)
            .ok_or_else(|| {
                format!(
                    "{} (vr {}) expected a continuous input in requiredIntermediateVariables (the only variables set in IntermediateUpdateMode)",
                    v.name, v.vr
                )
            })
    }

    /// Reads one String variable.
    pub fn get_string(&self, vr: u32) -> R<String> {
        match self.table().get_in(vr, "String", self.version)?.access {
            Access::Text { get, .. } => Ok(get(&self.params).to_string()),
            Access::Health(_) => Ok(self.health().1),
            _ => Err(format!(
                "value reference {vr} expected a String parameter but is not one"
            )),
        }
    }

    /// Writes several String variables (one fmi2SetString call), all checked first.
    pub fn set_strings(&mut self, values: &[(u32, &str)]) -> R {
        let checked = values
            .iter()
            .map(|&(vr, s)| self.settable(vr, "String").map(|v| (v, s)))
            .collect::<R<Vec<_>>>()?;
        for (v, s) in checked {
            if let Access::Text { set, .. } = v.access {
                set(&mut self.params, s);
            }
        }
        Ok(())
    }

    /// The row of `vr` if it may be written now: not an output, and a
    /// parameter only before the end of initialization.
    fn settable(&self, vr: u32, family: &str) -> R<&'static Var<M>> {
        let v = self.table().get_in(vr, family, self.version)?;
        match v.access {
            Access::Output(_) | Access::Health(_) => {
                Err(format!("{} (vr {vr}) is an output and cannot be set", v.name))
            }
            Access::Param { .. } | Access::Text { .. }
                if !matches!(self.life.state, FmiState::Instantiated | FmiState::InitializationMode) =>
            {
                Err(format!(
                    "{} (vr {vr}) is a fixed parameter: expected Instantiated or InitializationMode but was {}",
                    v.name, self.life.state.name_in(self.version)
                ))
            }
            _ => Ok(v),
        }
    }

    /// One input derivative (see [`set_input_derivatives`](Self::set_input_derivatives)).
    pub fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> R {
        self.set_input_derivatives(&[(vr, order, value)])
    }

    /// fmi2SetRealInputDerivatives: (vr, order, value), all checked before any is stored.
    pub fn set_input_derivatives(&mut self, values: &[(u32, i32, f64)]) -> R {
        let slots = values
            .iter()
            .map(|&(vr, order, x)| self.derivative_slot(vr, order, x).map(|k| (k, x)))
            .collect::<R<Vec<_>>>()?;
        for (k, x) in slots {
            self.derivatives[k] = Some(x);
        }
        Ok(())
    }

    fn derivative_slot(&self, vr: u32, order: i32, value: f64) -> R<usize> {
        let v = self.table().get(vr, "Real")?;
        let Some(k) = self.table().continuous_inputs().position(|x| x.vr == vr) else {
            return Err(format!(
                "{} (vr {vr}) is not a continuous input; derivatives are accepted for continuous inputs only",
                v.name
            ));
        };
        if order != 1 {
            return Err(format!("der({}) order expected 1 but was {order}", v.name));
        }
        if !value.is_finite() {
            return Err(format!(
                "der({}) (vr {vr}) must be finite but was {value}",
                v.name
            ));
        }
        Ok(k)
    }

    /// fmi2DoStep(t, h): the communication point is checked here, the step
    /// is the model's; on success the time is t + h and the derivatives are
    /// cleared.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> R {
        self.life.check_step(t_s, h_s)?;
        let c = ctx::<M>(&self.params, &self.inputs, &self.life, &self.resource_dir);
        let model = self
            .model
            .as_mut()
            .ok_or_else(|| "the model is not initialized".to_string())?;
        model.step(&c, &self.derivatives, t_s, h_s, &mut self.events)?;
        self.derivatives.iter_mut().for_each(|d| *d = None);
        self.life.time_s = t_s + h_s;
        Ok(())
    }

    /// fmi2LastSuccessfulTime.
    pub fn last_successful_time(&self) -> f64 {
        self.life.time_s
    }
}
