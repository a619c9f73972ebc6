//! One FMU instance in safe Rust: the FMI state machine, parameter and input
//! storage, the step semantics, and the versioned FMU-state bytes. The
//! `extern "C"` layer in `lib.rs` only checks pointers and delegates here.

use crate::vars::{self, Access, Causality, Inputs, OutputCtx, Params, N_TRUTH};
use drins::metrics::TprMetricsBuilder;
use drins::truth::InputDerivatives;
use drins::units::{DEG, HOUR_S};
use drins::Simulator;
use serde::{Deserialize, Serialize};
use std::cell::OnceCell;

/// Tolerance on the communication point and on the stop time (s): masters
/// that sum 0.1 s steps drift by ~1e-12 s per hour, 1e-6 s absorbs that and
/// is still far below one IMU tick (5 ms).
pub const TIME_TOL_S: f64 = 1e-6;

/// Magic and version of the FMU-state bytes.
const STATE_MAGIC: &[u8; 8] = b"DRINSFMU";
const STATE_VERSION: u32 = 3; // 3: 16 fix slots and the metrics parameters in Params

pub use drins_fmi2_shell::{mask, FmiState};

/// Everything that evolves; this is what an FMU state holds.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Core {
    pub state: FmiState,
    pub start_time_s: f64,
    pub stop_time_s: Option<f64>,
    pub time_s: f64,
    pub params: Params,
    pub inputs: Inputs,
    /// First-order input derivatives for the next step (cleared after it).
    pub input_der: InputDerivatives,
    /// fix.valid at the last step (rising-edge detection).
    pub fix_valid_prev: bool,
    pub sim: Option<Simulator>,
    pub tracking_error_m: f64,
    /// The reset metrics of the run (None: no t₂).
    pub metrics: Option<TprMetricsBuilder>,
    /// The communication point the simulator stands at is not yet observed
    /// by `metrics`: it is at the start of the next step, after an external
    /// fix taken there (or by an output read before that).
    pub metrics_pending: bool,
}

impl Default for Core {
    fn default() -> Self {
        Core {
            state: FmiState::Instantiated,
            start_time_s: 0.0,
            stop_time_s: None,
            time_s: 0.0,
            params: Params::default(),
            inputs: Inputs::default(),
            input_der: [None; N_TRUTH],
            fix_valid_prev: false,
            sim: None,
            tracking_error_m: 0.0,
            metrics: None,
            metrics_pending: false,
        }
    }
}

impl Core {
    /// Validates a decoded core like a new configuration: finite times in
    /// order, parameters that build a simulator, inputs that pass the table's
    /// checks, and a simulator (if any) that passes its own state check and
    /// sits at the FMU time.
    pub fn check(&self) -> R {
        let t_ok = |t: f64| t.is_finite() && t.abs() <= drins::limits::MAX_ABS_TIME_S;
        if !t_ok(self.start_time_s)
            || !t_ok(self.time_s)
            || self.time_s < self.start_time_s - TIME_TOL_S
        {
            return Err(format!(
                "time {} s / start time {} s expected finite and in order",
                self.time_s, self.start_time_s
            ));
        }
        if let Some(stop) = self.stop_time_s {
            if !(t_ok(stop) && stop >= self.start_time_s) {
                return Err(format!(
                    "stop time {stop} s expected finite and >= start time"
                ));
            }
        }
        self.params
            .sim_config()
            .validate()
            .map_err(|e| e.to_string())?;
        for v in vars::VARS.iter() {
            let x = match v.access {
                Access::Param { get, .. } => get(&self.params),
                Access::Input { get, .. } => get(&self.inputs),
                Access::Output(_) => continue,
            };
            vars::check_value(v, x)?;
        }
        if let Some(d) = self.input_der.iter().flatten().find(|d| !d.is_finite()) {
            return Err(format!("input derivative {d} expected finite"));
        }
        if !self.tracking_error_m.is_finite() {
            return Err(format!(
                "tracking error {} expected finite",
                self.tracking_error_m
            ));
        }
        match (&self.sim, self.state) {
            (None, FmiState::Instantiated | FmiState::InitializationMode) => Ok(()),
            (None, s) => Err(format!(
                "state {s:?} expected a simulator but there is none"
            )),
            (Some(sim), _) => {
                sim.check_state().map_err(|e| e.to_string())?;
                if sim.config() != &self.params.sim_config() {
                    return Err("simulator configuration differs from the parameters".into());
                }
                // The simulator's last tick is within one tick before the FMU time.
                let lag = self.time_s - sim.time_s();
                if !(lag > -TIME_TOL_S && lag < sim.dt_s() + TIME_TOL_S) {
                    return Err(format!(
                        "simulator time {} s does not match the FMU time {} s",
                        sim.time_s(),
                        self.time_s
                    ));
                }
                Ok(())
            }
        }
    }
}

/// A message for the log: severity and category index.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    pub category: usize,
    pub message: String,
}

/// One instance (safe part).
#[derive(Debug, Default)]
pub struct Instance {
    pub core: Core,
    /// Events to log (fixes, initialization), drained by the C layer.
    pub events: Vec<Event>,
}

type R<T = ()> = Result<T, String>;

impl Instance {
    pub fn new() -> Self {
        Instance::default()
    }

    pub fn state(&self) -> FmiState {
        self.core.state
    }

    /// Checks the per-function allowed-state mask.
    pub fn allowed(&self, mask: u32) -> bool {
        self.core.state as u32 & mask != 0
    }

    fn event(&mut self, category: usize, message: String) {
        self.events.push(Event { category, message });
    }

    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> R {
        if !start_s.is_finite() {
            return Err(format!("startTime expected finite but was {start_s}"));
        }
        if let Some(stop) = stop_s {
            if !(stop.is_finite() && stop >= start_s) {
                return Err(format!(
                    "stopTime expected >= startTime = {start_s} but was {stop}"
                ));
            }
        }
        self.core.start_time_s = start_s;
        self.core.time_s = start_s;
        self.core.stop_time_s = stop_s;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> R {
        self.core.state = FmiState::InitializationMode;
        Ok(())
    }

    fn build(&self) -> R<Simulator> {
        let c = &self.core;
        let sample = c.inputs.truth.to_sample(c.start_time_s, None);
        Simulator::new(&c.params.sim_config(), &sample).map_err(|e| e.to_string())
    }

    /// Builds the simulator from the parameters and the truth inputs at the start time.
    pub fn exit_initialization_mode(&mut self) -> R {
        let sim = self.build()?;
        self.core.sim = Some(sim);
        self.core.time_s = self.core.start_time_s;
        // A fix.valid already true at initialization is a rising edge at the
        // first communication point (taken by the first fmi2DoStep).
        self.core.fix_valid_prev = false;
        self.core.tracking_error_m = 0.0;
        let t2_h = self.core.params.metrics_t2_h();
        self.core.metrics = (t2_h > 0.0).then(|| {
            TprMetricsBuilder::new(
                self.core.start_time_s + t2_h * HOUR_S,
                &[self.core.params.metrics_window_h],
            )
        });
        self.core.metrics_pending = true;
        self.core.state = FmiState::StepComplete;
        self.event(
            crate::xml::LOG_EVENTS,
            format!(
                "initialized at t = {} s (seed {})",
                self.core.time_s, self.core.params.cfg.seed
            ),
        );
        Ok(())
    }

    pub fn terminate(&mut self) -> R {
        self.core.state = FmiState::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to Instantiated with the start values.
    pub fn reset(&mut self) {
        self.core = Core::default();
        self.events.clear();
    }

    fn var(&self, vr: u32, family: &str) -> R<&'static vars::Var> {
        let v = vars::by_vr(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        if v.ty.family() != family {
            return Err(format!(
                "value reference {vr} ({}) is of type {} but was accessed as {family}",
                v.name,
                v.ty.family()
            ));
        }
        Ok(v)
    }

    /// Reads one variable as f64 (`family` = "Real" | "Integer" | "Boolean").
    pub fn get(&self, vr: u32, family: &str) -> R<f64> {
        Ok(self.get_many(&[vr], family)?[0])
    }

    /// Reads several variables (one fmi2Get* call). The outputs of one call
    /// share one view of the simulator, so its navigation solution, errors
    /// and reset metrics are computed once per call, not once per variable.
    pub fn get_many(&self, vrs: &[u32], family: &str) -> R<Vec<f64>> {
        // InitializationMode: outputs of the simulator as it would be built now (built once).
        let built: OnceCell<Result<Simulator, String>> = OnceCell::new();
        let ctx: OnceCell<R<OutputCtx>> = OnceCell::new();
        let ctx = || {
            ctx.get_or_init(|| match &self.core.sim {
                Some(sim) => Ok(OutputCtx::new(
                    sim,
                    self.core.tracking_error_m,
                    self.core
                        .metrics
                        .as_ref()
                        .map(|m| (m, self.core.metrics_pending)),
                )),
                None => match built.get_or_init(|| self.build()) {
                    Ok(sim) => Ok(OutputCtx::new(sim, 0.0, None)),
                    Err(e) => Err(e.clone()),
                },
            })
        };
        vrs.iter()
            .map(|&vr| {
                let v = self.var(vr, family)?;
                Ok(match v.access {
                    Access::Param { get, .. } => get(&self.core.params),
                    Access::Input { get, .. } => get(&self.core.inputs),
                    Access::Output(get) => match ctx() {
                        Ok(c) => get.eval(c),
                        Err(e) => {
                            return Err(format!("{} (vr {vr}) cannot be computed yet: {e}", v.name))
                        }
                    },
                })
            })
            .collect()
    }

    /// Writes one variable; the value is checked against the table first.
    pub fn set(&mut self, vr: u32, family: &str, value: f64) -> R {
        self.set_many(family, &[(vr, value)])
    }

    /// Writes several variables (one fmi2Set* call): every value is checked
    /// first and nothing is written unless all pass.
    pub fn set_many(&mut self, family: &str, values: &[(u32, f64)]) -> R {
        let checked = values
            .iter()
            .map(|(vr, x)| self.check_set(*vr, family, *x).map(|v| (v, *x)))
            .collect::<R<Vec<_>>>()?;
        for (v, x) in checked {
            match v.access {
                Access::Param { set, .. } => set(&mut self.core.params, x),
                Access::Input { set, .. } => set(&mut self.core.inputs, x),
                Access::Output(_) => unreachable!("rejected by check_set"),
            }
        }
        Ok(())
    }

    fn check_set(&self, vr: u32, family: &str, value: f64) -> R<&'static vars::Var> {
        let v = self.var(vr, family)?;
        match v.access {
            Access::Output(_) => return Err(format!("{} (vr {vr}) is an output and cannot be set", v.name)),
            Access::Param { .. } if !matches!(self.core.state, FmiState::Instantiated | FmiState::InitializationMode) => {
                return Err(format!("{} (vr {vr}) is a fixed parameter: expected Instantiated or InitializationMode but was {:?}", v.name, self.core.state))
            }
            _ => {}
        }
        vars::check_value(v, value)?;
        Ok(v)
    }

    pub fn set_input_derivative(&mut self, vr: u32, order: i32, value: f64) -> R {
        self.set_input_derivatives(&[(vr, order, value)])
    }

    /// fmi2SetRealInputDerivatives: all checked before any is stored.
    pub fn set_input_derivatives(&mut self, values: &[(u32, i32, f64)]) -> R {
        let idx = values
            .iter()
            .map(|(vr, o, x)| self.check_input_derivative(*vr, *o, *x).map(|i| (i, *x)))
            .collect::<R<Vec<_>>>()?;
        for (i, x) in idx {
            self.core.input_der[i] = Some(x);
        }
        Ok(())
    }

    fn check_input_derivative(&self, vr: u32, order: i32, value: f64) -> R<usize> {
        let v = self.var(vr, "Real")?;
        let idx = vars::VARS
            .iter()
            .filter(|x| x.causality() == Causality::Input && x.variability() == "continuous")
            .position(|x| x.vr == vr);
        let Some(idx) = idx else {
            return Err(format!(
                "{} (vr {vr}) is not a continuous input; derivatives are accepted for truth.* only",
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
        Ok(idx)
    }

    /// fmi2DoStep(t, h): see the module docs of the crate and fmu/README.md.
    /// Ok(true): the step ran but a truth plausibility warning was raised
    /// (fmi2Warning; the warning is in the events).
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> R<bool> {
        let c = &mut self.core;
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(format!("communicationStepSize expected > 0 but was {h_s}"));
        }
        if !t_s.is_finite() || (t_s - c.time_s).abs() > TIME_TOL_S {
            return Err(format!(
                "currentCommunicationPoint expected {} (the end of the last step) but was {t_s}",
                c.time_s
            ));
        }
        if let Some(stop) = c.stop_time_s {
            if t_s + h_s > stop + TIME_TOL_S {
                return Err(format!("currentCommunicationPoint + communicationStepSize expected <= stopTime = {stop} but was {}", t_s + h_s));
            }
        }
        let sample = c.inputs.truth.to_sample(t_s, None);
        sample.validate().map_err(|e| e.to_string())?;
        let target = c.inputs.truth.extrapolate(&c.input_der, t_s, h_s);
        let sim = c
            .sim
            .as_mut()
            .ok_or_else(|| "no simulator (not initialized)".to_string())?;
        let ticks = h_s / sim.dt_s();
        if ticks > drins::limits::MAX_TICKS_PER_CALL as f64 {
            return Err(format!(
                "communicationStepSize expected <= {} s ({} IMU ticks per call) but was {h_s}; split the step",
                drins::limits::MAX_TICKS_PER_CALL as f64 * sim.dt_s(),
                drins::limits::MAX_TICKS_PER_CALL
            ));
        }
        let warnings = sim.check_inputs(Some(&sample), &target).map_err(|e| {
            format!(
                "{e} (inputs at t = {t_s} s extrapolated to t + h = {} s)",
                t_s + h_s
            )
        })?;
        let mut fix_event = None;
        if c.inputs.fix_valid && !c.fix_valid_prev {
            sim.apply_fix(c.inputs.fix_lat_deg * DEG, c.inputs.fix_lon_deg * DEG)
                .map_err(|e| e.to_string())?;
            fix_event = Some(format!(
                "external fix ({}, {}) deg applied at t = {t_s} s (reset count {})",
                c.inputs.fix_lat_deg,
                c.inputs.fix_lon_deg,
                sim.reset_state().count
            ));
        }
        let reference = c
            .inputs
            .ref_valid
            .then_some([c.inputs.ref_v_east_mps, c.inputs.ref_v_north_mps]);
        sim.set_reference_velocity(reference)
            .map_err(|e| e.to_string())?;
        c.tracking_error_m = sim.tracking_error_to(&sample);
        if let (Some(m), true) = (c.metrics.as_mut(), c.metrics_pending) {
            m.observe(sim);
        }
        c.metrics_pending = true;
        sim.set_target(&target).map_err(|e| e.to_string())?;
        sim.run_until(t_s + h_s).map_err(|e| e.to_string())?;
        c.fix_valid_prev = c.inputs.fix_valid;
        c.input_der = [None; N_TRUTH];
        c.time_s = t_s + h_s;
        if let Some(m) = fix_event {
            self.event(crate::xml::LOG_EVENTS, m);
        }
        let warned = !warnings.is_empty();
        for w in warnings {
            self.event(
                crate::xml::LOG_WARNING,
                format!("fmi2DoStep: at t = {t_s} s: {w}"),
            );
        }
        Ok(warned)
    }

    /// Versioned bytes of the whole instance state.
    pub fn state_bytes(&self) -> Vec<u8> {
        Self::core_bytes(&self.core)
    }

    /// Versioned bytes of a (saved) core.
    pub fn core_bytes(core: &Core) -> Vec<u8> {
        let mut out = Vec::with_capacity(8192);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(crate::xml::guid().as_bytes());
        bincode::serialize_into(&mut out, core).expect("bincode into a Vec cannot fail");
        out
    }

    /// Decodes [`state_bytes`](Self::state_bytes) output.
    pub fn core_from_bytes(bytes: &[u8]) -> R<Core> {
        let g = crate::xml::guid().as_bytes();
        let head = 12 + g.len();
        if bytes.len() < head || &bytes[..8] != STATE_MAGIC {
            return Err(format!(
                "FMU state expected to start with {:?} but it does not ({} bytes)",
                std::str::from_utf8(STATE_MAGIC).unwrap(),
                bytes.len()
            ));
        }
        let v = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
        if v != STATE_VERSION {
            return Err(format!(
                "FMU state version expected {STATE_VERSION} but was {v}"
            ));
        }
        if &bytes[12..head] != g {
            return Err("FMU state was written by an FMU with a different GUID".into());
        }
        let core: Core = drins::sim::decode_state(&bytes[head..])
            .map_err(|e| format!("FMU state cannot be decoded: {e}"))?;
        core.check()
            .map_err(|e| format!("FMU state is inconsistent: {e}"))?;
        Ok(core)
    }

    /// Status queries: fmi2LastSuccessfulTime.
    pub fn last_successful_time(&self) -> f64 {
        self.core.time_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::Type;

    fn vr(name: &str) -> u32 {
        vars::by_name(name).unwrap().vr
    }

    fn ready() -> Instance {
        let mut i = Instance::new();
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.set(vr("seed"), "Integer", 3.0).unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    #[test]
    fn states_follow_the_calls() {
        let mut i = Instance::new();
        assert_eq!(i.state(), FmiState::Instantiated);
        assert!(i.allowed(mask::SETUP_EXPERIMENT) && !i.allowed(mask::DO_STEP));
        i.enter_initialization_mode().unwrap();
        assert!(i.allowed(mask::EXIT_INIT) && !i.allowed(mask::DO_STEP));
        i.exit_initialization_mode().unwrap();
        assert!(i.allowed(mask::DO_STEP) && i.allowed(mask::TERMINATE));
        i.do_step(0.0, 0.1).unwrap();
        i.terminate().unwrap();
        assert!(!i.allowed(mask::DO_STEP) && !i.allowed(mask::TERMINATE) && i.allowed(mask::GET));
        i.reset();
        assert_eq!(i.state(), FmiState::Instantiated);
    }

    #[test]
    fn bad_steps_name_the_argument() {
        let mut i = ready();
        assert!(i
            .do_step(0.0, 0.0)
            .unwrap_err()
            .contains("communicationStepSize expected > 0 but was 0"));
        assert!(i
            .do_step(1.0, 0.1)
            .unwrap_err()
            .contains("currentCommunicationPoint expected 0"));
        i.do_step(0.0, 0.1).unwrap();
        i.do_step(0.1 + 1e-9, 0.1).unwrap();
    }

    #[test]
    fn fixed_parameter_after_init_is_rejected() {
        let mut i = ready();
        let e = i.set(vr("gyro.arw"), "Real", 0.1).unwrap_err();
        assert!(
            e.contains("gyro.arw") && e.contains("fixed parameter"),
            "{e}"
        );
        let e = i.set(vr("ins.latitude"), "Real", 1.0).unwrap_err();
        assert!(e.contains("output"), "{e}");
        assert!(i
            .set(vr("truth.latitude"), "Integer", 1.0)
            .unwrap_err()
            .contains("type Real"));
        assert!(i
            .get(9999, "Real")
            .unwrap_err()
            .contains("unknown value reference 9999"));
    }

    #[test]
    fn nan_input_is_rejected_at_set() {
        let mut i = ready();
        let e = i.set(vr("truth.height"), "Real", f64::NAN).unwrap_err();
        assert!(e.contains("truth.height") && e.contains("NaN"), "{e}");
        let e = i.set(vr("truth.latitude"), "Real", 95.0).unwrap_err();
        assert!(e.contains("truth.latitude") && e.contains("95"), "{e}");
    }

    #[test]
    fn stationary_error_free_tracks_exactly() {
        let mut i = Instance::new();
        i.setup_experiment(0.0, Some(100.0)).unwrap();
        i.enter_initialization_mode().unwrap();
        for n in [
            "gyro.bias_sigma",
            "gyro.arw",
            "gyro.scale_factor_sigma",
            "gyro.misalignment_sigma",
            "gyro.g_sensitivity_sigma",
            "accel.bias_sigma",
            "accel.vrw",
            "accel.scale_factor_sigma",
            "accel.misalignment_sigma",
            "turntable.encoder_noise",
        ] {
            i.set(vr(n), "Real", 0.0).unwrap();
        }
        i.exit_initialization_mode().unwrap();
        let mut t = 0.0;
        for _ in 0..100 {
            i.do_step(t, 1.0).unwrap();
            t += 1.0;
        }
        assert!(i.get(vr("truth.tracking_error"), "Real").unwrap() < 1e-6);
        assert!(i.get(vr("error.radial"), "Real").unwrap() < 1e-3);
        assert!(i.do_step(t, 1.0).unwrap_err().contains("stopTime"));
    }

    #[test]
    fn fixed_calibration_residual_reaches_the_core() {
        // Error-free but a 100-ppm z gyro scale factor residual; the
        // 16-position scheme's first step turns the inner gimbal by +180°,
        // which leaves φ_U = −S_z·π (tests/calibration.rs has the closed form).
        let mut i = Instance::new();
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        for n in [
            "gyro.bias_sigma",
            "gyro.arw",
            "gyro.scale_factor_sigma",
            "gyro.misalignment_sigma",
            "gyro.g_sensitivity_sigma",
            "accel.bias_sigma",
            "accel.vrw",
            "accel.scale_factor_sigma",
            "accel.misalignment_sigma",
            "turntable.encoder_noise",
        ] {
            i.set(vr(n), "Real", 0.0).unwrap();
        }
        i.set(vr("damping.enabled"), "Boolean", 0.0).unwrap();
        i.set(vr("gyro.scale_factor_z"), "Real", 100.0).unwrap();
        let e = i.set(vr("gyro.misalignment_zx"), "Real", 3e4).unwrap_err();
        assert!(
            e.contains("gyro.misalignment_zx") && e.contains("30000"),
            "{e}"
        );
        i.exit_initialization_mode().unwrap();
        let mut t = 0.0;
        let mut phi_up_after_first_flip = None;
        while t < 400.0 {
            i.do_step(t, 10.0).unwrap();
            t += 10.0;
            let inner = i.get(vr("turntable.inner"), "Real").unwrap();
            if phi_up_after_first_flip.is_none() && (inner - 180.0).abs() < 1e-9 {
                phi_up_after_first_flip = Some(i.get(vr("error.phi_up"), "Real").unwrap());
            }
        }
        let got = phi_up_after_first_flip.expect("the first step turns the inner gimbal to 180°");
        let want = -100e-6 * std::f64::consts::PI / drins::units::ARCMIN;
        assert!(
            (got - want).abs() < 0.01 * want.abs(),
            "φ_U {got}′ vs {want}′"
        );
    }

    #[test]
    fn state_bytes_round_trip_bit_identical() {
        let mut i = ready();
        i.do_step(0.0, 1.0).unwrap();
        let bytes = i.state_bytes();
        i.do_step(1.0, 1.0).unwrap();
        let a: Vec<f64> = vars::VARS
            .iter()
            .filter(|v| v.ty == Type::Real)
            .map(|v| i.get(v.vr, "Real").unwrap())
            .collect();
        i.core = Instance::core_from_bytes(&bytes).unwrap();
        i.do_step(1.0, 1.0).unwrap();
        let b: Vec<f64> = vars::VARS
            .iter()
            .filter(|v| v.ty == Type::Real)
            .map(|v| i.get(v.vr, "Real").unwrap())
            .collect();
        assert_eq!(
            a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert!(Instance::core_from_bytes(&bytes[..20]).is_err());
        assert!(Instance::core_from_bytes(b"garbage").is_err());
    }

    #[test]
    fn fix_is_taken_on_the_rising_edge_only() {
        let mut i = Instance::new();
        i.enter_initialization_mode().unwrap();
        i.set(vr("reset.method"), "Integer", 1.0).unwrap();
        i.exit_initialization_mode().unwrap();
        let lat = i.get(vr("truth.latitude"), "Real").unwrap();
        let lon = i.get(vr("truth.longitude"), "Real").unwrap();
        i.set(vr("fix.latitude"), "Real", lat).unwrap();
        i.set(vr("fix.longitude"), "Real", lon).unwrap();
        i.set(vr("fix.valid"), "Boolean", 1.0).unwrap();
        i.do_step(0.0, 1.0).unwrap();
        i.do_step(1.0, 1.0).unwrap();
        assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 1.0);
        i.set(vr("fix.valid"), "Boolean", 0.0).unwrap();
        i.do_step(2.0, 1.0).unwrap();
        i.set(vr("fix.valid"), "Boolean", 1.0).unwrap();
        i.do_step(3.0, 1.0).unwrap();
        assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 2.0);
        assert!(i.events.iter().any(|e| e.message.contains("external fix")));
    }

    #[test]
    fn derivatives_extrapolate_linearly_and_are_cleared() {
        // The continuous inputs, in table order, are the fields of
        // TruthInputs in array order: derivative i belongs to field i.
        let mut inputs = Inputs::default();
        let continuous: Vec<_> = vars::VARS
            .iter()
            .filter(|v| v.causality() == Causality::Input && v.variability() == "continuous")
            .collect();
        assert_eq!(continuous.len(), N_TRUTH);
        for (k, v) in continuous.iter().enumerate() {
            if let Access::Input { set, .. } = v.access {
                set(&mut inputs, k as f64);
            }
        }
        let expect: Vec<f64> = (0..N_TRUTH).map(|k| k as f64).collect();
        assert_eq!(inputs.truth.to_array().to_vec(), expect);
        let mut i = ready();
        i.set_input_derivative(vr("truth.heading"), 1, 0.0).unwrap();
        assert!(i.set_input_derivative(vr("fix.latitude"), 1, 0.0).is_err());
        assert!(i
            .set_input_derivative(vr("truth.heading"), 2, 0.0)
            .unwrap_err()
            .contains("order expected 1 but was 2"));
        i.do_step(0.0, 1.0).unwrap();
        assert!(i.core.input_der.iter().all(|d| d.is_none()));
    }

    // ---- issue 12 (boundary hardening) ----

    /// Finding 5: an external fix followed by a scheduled one too soon for a
    /// TPR pair used to return OK with the scheduled fix silently dropped.
    #[test]
    fn finding5_rejected_scheduled_fix_is_an_error() {
        let mut i = Instance::new();
        i.enter_initialization_mode().unwrap();
        i.set(vr("reset.method"), "Integer", 2.0).unwrap();
        i.set(vr("reset.t1"), "Real", 0.01).unwrap();
        i.exit_initialization_mode().unwrap();
        let lat = i.get(vr("truth.latitude"), "Real").unwrap();
        let lon = i.get(vr("truth.longitude"), "Real").unwrap();
        i.do_step(0.0, 10.0).unwrap();
        i.set(vr("fix.latitude"), "Real", lat).unwrap();
        i.set(vr("fix.longitude"), "Real", lon).unwrap();
        i.set(vr("fix.valid"), "Boolean", 1.0).unwrap();
        i.do_step(10.0, 10.0).unwrap();
        assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 1.0);
        i.do_step(20.0, 10.0).unwrap();
        let e = i.do_step(30.0, 10.0).unwrap_err();
        assert!(
            e.contains("scheduled fix at t = 36") && e.contains("sin ΩΔ"),
            "{e}"
        );
    }

    /// Finding 5: fix.valid true at initialization is a rising edge at the
    /// first step (it used to be ignored).
    #[test]
    fn finding5_fix_valid_during_initialization_is_applied() {
        let mut i = Instance::new();
        i.enter_initialization_mode().unwrap();
        i.set(vr("reset.method"), "Integer", 1.0).unwrap();
        let lat = i.get(vr("truth.latitude"), "Real").unwrap();
        i.set(vr("fix.latitude"), "Real", lat).unwrap();
        i.set(vr("fix.longitude"), "Real", 114.3494).unwrap();
        i.set(vr("fix.valid"), "Boolean", 1.0).unwrap();
        i.exit_initialization_mode().unwrap();
        i.do_step(0.0, 1.0).unwrap();
        assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 1.0);
        i.do_step(1.0, 1.0).unwrap();
        assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 1.0);
    }

    /// Finding 11: a set-array with one bad element changes nothing.
    #[test]
    fn finding11_set_arrays_are_atomic() {
        let mut i = ready();
        let (h, lat) = (vr("truth.height"), vr("truth.latitude"));
        let h0 = i.get(h, "Real").unwrap();
        let e = i.set_many("Real", &[(h, 123.0), (lat, 95.0)]).unwrap_err();
        assert!(e.contains("truth.latitude") && e.contains("95"), "{e}");
        assert_eq!(i.get(h, "Real").unwrap(), h0, "first element not applied");
        let d = vr("truth.heading");
        let e = i
            .set_input_derivatives(&[(d, 1, 0.5), (d, 2, 0.0)])
            .unwrap_err();
        assert!(e.contains("order"), "{e}");
        assert!(i.core.input_der.iter().all(|x| x.is_none()));
        i.set_many("Real", &[(h, 123.0), (lat, 31.0)]).unwrap();
        assert_eq!(i.get(h, "Real").unwrap(), 123.0);
    }

    /// Finding 9: fmi2DoStep(0, 1e9) without a stop time used to run ~11 h.
    #[test]
    fn finding9_huge_step_is_rejected_before_running() {
        let mut i = ready();
        let e = i.do_step(0.0, 1e9).unwrap_err();
        assert!(
            e.contains("communicationStepSize expected <=") && e.contains("1000000000"),
            "{e}"
        );
        assert_eq!(i.core.sim.as_ref().unwrap().tick(), 0);
        i.do_step(0.0, 1.0).unwrap();
    }

    /// Finding 2: decodable FMU state bytes with a zero IMU period or trailing
    /// bytes are rejected (they used to hang the next step / be accepted).
    #[test]
    fn finding2_fmu_state_bytes_are_validated() {
        let mut i = ready();
        i.do_step(0.0, 1.0).unwrap();
        let good = i.state_bytes();
        assert!(Instance::core_from_bytes(&good).is_ok());
        let mut long = good.clone();
        long.extend_from_slice(&[0, 0, 0]);
        let e = Instance::core_from_bytes(&long).unwrap_err();
        assert!(e.contains("trailing"), "{e}");
        // The simulator's IMU period comes from its imu_rate_hz (200), which
        // follows its seed (3): the last such pair (the first is the parameters').
        let mut pat = 3u64.to_le_bytes().to_vec();
        pat.extend_from_slice(&200.0f64.to_le_bytes());
        let at = 8 + good.windows(16).rposition(|w| w == pat.as_slice()).unwrap();
        for bad in [0.0, 1e-300] {
            let mut b = good.clone();
            b[at..at + 8].copy_from_slice(&f64::to_le_bytes(bad));
            let e = Instance::core_from_bytes(&b).unwrap_err();
            assert!(e.contains("imu_rate_hz"), "{e}");
        }
    }

    /// Finding 7: impossible truth inputs used to pass with fmi2OK.
    #[test]
    fn finding7_implausible_truth_is_refused_with_its_cause() {
        let mut i = ready();
        i.set(vr("truth.v_east"), "Real", 1e10).unwrap();
        let e = i.do_step(0.0, 1.0).unwrap_err();
        assert!(
            e.contains("speed") && e.contains("plausibility.speed_max"),
            "{e}"
        );
        // A 100-km jump in 1 s.
        let mut i = ready();
        i.do_step(0.0, 1.0).unwrap();
        let lat = i.get(vr("truth.latitude"), "Real").unwrap();
        i.set(vr("truth.latitude"), "Real", lat + 0.9).unwrap();
        let e = i.do_step(1.0, 1.0).unwrap_err();
        assert!(
            e.contains("from the internal truth") && e.contains("not connected"),
            "{e}"
        );
        // Inputs connected only after initialization (an ~11 000 km jump).
        let mut i = ready();
        i.set_many(
            "Real",
            &[(vr("truth.latitude"), 52.0), (vr("truth.longitude"), 4.0)],
        )
        .unwrap();
        let e = i.do_step(0.0, 1.0).unwrap_err();
        assert!(e.contains("not connected at initialization"), "{e}");
    }

    /// Soft bound: one warning per episode.
    #[test]
    fn soft_bound_warns_once_per_episode() {
        let mut i = ready();
        let warnings = |i: &Instance| {
            i.events
                .iter()
                .filter(|e| e.category == crate::xml::LOG_WARNING)
                .count()
        };
        let (ve, lon) = (vr("truth.v_east"), vr("truth.longitude"));
        let lat = i.get(vr("truth.latitude"), "Real").unwrap();
        let m_per_deg = drins::earth::radii(lat * DEG).r_n * (lat * DEG).cos() * DEG;
        let mut lon_deg = i.get(lon, "Real").unwrap();
        let mut t = 0.0;
        let mut step = |i: &mut Instance, v: f64| {
            i.set_many("Real", &[(ve, v), (lon, lon_deg)]).unwrap();
            let w = i.do_step(t, 10.0).unwrap();
            lon_deg += v * 10.0 / m_per_deg;
            t += 10.0;
            w
        };
        assert!(step(&mut i, 150.0), "speed above 100 m/s warns");
        assert!(!step(&mut i, 150.0), "same episode: no second warning");
        assert!(!step(&mut i, 50.0));
        assert!(step(&mut i, 150.0), "a new episode warns again");
        assert_eq!(warnings(&i), 2);
    }

    /// Finding 8: every value inside a declared range works, at the bounds.
    #[test]
    fn finding8_every_declared_bound_initializes_and_steps() {
        for v in vars::VARS.iter().filter(|v| v.ty == Type::Real) {
            if matches!(v.access, Access::Output(_)) {
                continue;
            }
            for bound in [v.min, v.max].into_iter().flatten() {
                let mut i = Instance::new();
                i.setup_experiment(0.0, None).unwrap();
                i.enter_initialization_mode().unwrap();
                i.set(v.vr, "Real", bound)
                    .unwrap_or_else(|e| panic!("{} = {bound}: {e}", v.name));
                i.exit_initialization_mode()
                    .unwrap_or_else(|e| panic!("{} = {bound}: {e}", v.name));
                for k in 0..3 {
                    i.do_step(k as f64 * 2.0, 2.0)
                        .unwrap_or_else(|e| panic!("{} = {bound}: {e}", v.name));
                }
                for o in vars::VARS.iter().filter(|o| o.ty == Type::Real) {
                    let x = i.get(o.vr, "Real").unwrap();
                    assert!(x.is_finite(), "{} = {bound}: {} = {x}", v.name, o.name);
                }
                // The declared bounds of the damping loops keep them stable
                // (a 10 % accelerometer scale factor at its bound is a large
                // but true error, not an instability).
                if v.name.starts_with("damping.") {
                    let dh = i.get(vr("ins.height"), "Real").unwrap()
                        - i.get(vr("truth.height"), "Real").unwrap();
                    assert!(dh.abs() < 1.0, "{} = {bound}: height error {dh} m", v.name);
                }
            }
        }
    }
}
