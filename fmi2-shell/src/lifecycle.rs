//! The FMI state machine and the experiment clock, for both versions: the
//! states (one enum: the states FMI 2.0 and 3.0 share, and those of one
//! version only), their names in each version, the allowed-state masks of
//! the FMI 2.0 functions ([`mask`]; the FMI 3.0 masks are in
//! [`crate::fmi3::mask`]), the start/stop time (`fmi2SetupExperiment`,
//! `fmi3EnterInitializationMode`), the communication-point checks of
//! `fmi2DoStep`/`fmi3DoStep` and the activation status of the FMI 3.0 input
//! clocks. Models never see or set any of this.

use crate::R;
use drins::limits::MAX_ABS_TIME_S;
use serde::{Deserialize, Serialize};

/// Tolerance on the communication point and on the stop time (s): masters
/// that sum 0.1 s steps drift by ~1e-12 s per hour, 1e-6 s absorbs that and
/// is still far below one IMU tick (5 ms).
pub const TIME_TOL_S: f64 = 1e-6;

/// The FMI version a front (and each instance) speaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FmiVersion {
    #[default]
    Fmi2,
    Fmi3,
}

impl FmiVersion {
    /// The prefix of the function names ("fmi2", "fmi3").
    pub fn prefix(self) -> &'static str {
        match self {
            FmiVersion::Fmi2 => "fmi2",
            FmiVersion::Fmi3 => "fmi3",
        }
    }

    /// The states of this version's Co-Simulation state machine.
    pub fn states(self) -> &'static [FmiState] {
        match self {
            FmiVersion::Fmi2 => &FmiState::FMI2_STATES,
            FmiVersion::Fmi3 => &FmiState::FMI3_STATES,
        }
    }

    /// The states an FMU state of this version can hold (those a get can be
    /// called in and that a decoded state may restore).
    fn saved_states(self) -> &'static [FmiState] {
        use FmiState::*;
        match self {
            FmiVersion::Fmi2 => &FmiState::FMI2_STATES,
            FmiVersion::Fmi3 => &[
                Instantiated,
                InitializationMode,
                EventMode,
                StepComplete,
                Terminated,
                Error,
            ],
        }
    }
}

/// The Co-Simulation states of both versions (one bit each, for the
/// allowed-state masks). The FMI 2.0 states first, in their order: an FMU
/// state stores the variant's index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FmiState {
    Instantiated = 1,
    InitializationMode = 2,
    /// FMI 2.0 StepComplete, FMI 3.0 StepMode.
    StepComplete = 4,
    /// FMI 2.0 only (never entered by these models; tests set it).
    StepFailed = 8,
    Terminated = 16,
    /// After a failed call. FMI 2.0 Error; in FMI 3.0 a call that returns
    /// fmi3Error ends in Terminated, and this is that Terminated (the same
    /// calls are allowed) with the memory that no model may exist.
    Error = 32,
    /// FMI 3.0 only: hasEventMode, entered when eventModeUsed = true.
    EventMode = 64,
    /// FMI 3.0 only: inside the intermediateUpdate callback of fmi3DoStep.
    IntermediateUpdateMode = 128,
    /// FMI 3.0 only, never entered: no structural parameters.
    ConfigurationMode = 256,
    /// FMI 3.0 only: after fmi3Fatal (a panic); only fmi3FreeInstance is allowed.
    Fatal = 512,
}

impl FmiState {
    /// The states of the FMI 2.0 Co-Simulation state machine.
    pub const FMI2_STATES: [FmiState; 6] = [
        FmiState::Instantiated,
        FmiState::InitializationMode,
        FmiState::StepComplete,
        FmiState::StepFailed,
        FmiState::Terminated,
        FmiState::Error,
    ];

    /// The states of the FMI 3.0 Co-Simulation state machine (with event
    /// mode, without Reconfiguration and Scheduled Execution states).
    pub const FMI3_STATES: [FmiState; 9] = [
        FmiState::Instantiated,
        FmiState::ConfigurationMode,
        FmiState::InitializationMode,
        FmiState::EventMode,
        FmiState::StepComplete,
        FmiState::IntermediateUpdateMode,
        FmiState::Terminated,
        FmiState::Error,
        FmiState::Fatal,
    ];

    /// The shell's name of the state (FMI 2.0's where it has one).
    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "Instantiated",
            FmiState::InitializationMode => "InitializationMode",
            FmiState::StepComplete => "StepComplete",
            FmiState::StepFailed => "StepFailed",
            FmiState::Terminated => "Terminated",
            FmiState::Error => "Error",
            FmiState::EventMode => "EventMode",
            FmiState::IntermediateUpdateMode => "IntermediateUpdateMode",
            FmiState::ConfigurationMode => "ConfigurationMode",
            FmiState::Fatal => "Fatal",
        }
    }

    /// The name of the state in a version's standard.
    pub fn name_in(self, v: FmiVersion) -> &'static str {
        match (v, self) {
            (FmiVersion::Fmi3, FmiState::StepComplete) => "StepMode",
            (FmiVersion::Fmi3, FmiState::Error) => "Terminated (after an error)",
            _ => self.name(),
        }
    }

    /// Whether a function with allowed-state mask `mask` may be called now.
    pub fn allows(self, mask: u32) -> bool {
        self as u32 & mask != 0
    }

    /// Whether a model exists in this state: none before
    /// the end of initialization, one after it (Error, Fatal: either).
    pub fn has_model(self) -> Option<bool> {
        match self {
            FmiState::Instantiated | FmiState::InitializationMode | FmiState::ConfigurationMode => {
                Some(false)
            }
            FmiState::StepComplete
            | FmiState::StepFailed
            | FmiState::Terminated
            | FmiState::EventMode
            | FmiState::IntermediateUpdateMode => Some(true),
            FmiState::Error | FmiState::Fatal => None,
        }
    }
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

/// The activation status of an FMI 3.0 input clock (see
/// [`crate::fmi3::InputClock`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ClockState {
    Inactive,
    /// Activated by fmi3SetClock in this Event Mode (fmi3GetClock: active).
    Active,
    /// Deactivated by fmi3UpdateDiscreteStates or fmi3EnterStepMode; the
    /// Boolean input it pulses is true until the next fmi3DoStep ends.
    Ticked,
}

/// "Instantiated or InitializationMode": the states of a version a mask allows.
pub fn mask_names(m: u32, v: FmiVersion) -> String {
    v.states()
        .iter()
        .filter(|s| s.allows(m))
        .map(|s| s.name_in(v))
        .collect::<Vec<_>>()
        .join(" or ")
}

/// The FMI state and the experiment clock of one instance. `time_s` is the
/// end of the last successful step (fmi2LastSuccessfulTime). `clocks` holds
/// one status per input clock of an FMI 3.0 instance (none in FMI 2.0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Lifecycle {
    pub state: FmiState,
    pub start_time_s: f64,
    pub stop_time_s: Option<f64>,
    pub time_s: f64,
    pub clocks: Vec<ClockState>,
}

impl Default for Lifecycle {
    fn default() -> Self {
        Lifecycle {
            state: FmiState::Instantiated,
            start_time_s: 0.0,
            stop_time_s: None,
            time_s: 0.0,
            clocks: Vec::new(),
        }
    }
}

impl Lifecycle {
    /// fmi2SetupExperiment: a finite start time, a stop time (if defined)
    /// not before it.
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
        self.start_time_s = start_s;
        self.time_s = start_s;
        self.stop_time_s = stop_s;
        Ok(())
    }

    /// The arguments of fmi2DoStep(t, h): h > 0 and finite, t the end of the
    /// last step within [`TIME_TOL_S`], t + h not after the stop time.
    pub fn check_step(&self, t_s: f64, h_s: f64) -> R {
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(format!("communicationStepSize expected > 0 but was {h_s}"));
        }
        if !t_s.is_finite() || (t_s - self.time_s).abs() > TIME_TOL_S {
            return Err(format!(
                "currentCommunicationPoint expected {} (the end of the last step) but was {t_s}",
                self.time_s
            ));
        }
        if let Some(stop) = self.stop_time_s {
            if t_s + h_s > stop + TIME_TOL_S {
                return Err(format!("currentCommunicationPoint + communicationStepSize expected <= stopTime = {stop} but was {}", t_s + h_s));
            }
        }
        Ok(())
    }

    /// Validates a decoded lifecycle of an instance of version `v` with
    /// `n_clocks` input clocks: a state of that version an FMU state can
    /// hold, one clock status per input clock (active only in Event Mode,
    /// ticked only in Event or Step Mode), and the times like a new
    /// experiment: finite, within ±[`MAX_ABS_TIME_S`], start ≤ time ≤ stop
    /// (within [`TIME_TOL_S`]).
    pub fn check(&self, v: FmiVersion, n_clocks: usize) -> R {
        if !v.saved_states().contains(&self.state) {
            return Err(format!(
                "state {} expected one of {}",
                self.state.name(),
                v.saved_states()
                    .iter()
                    .map(|s| s.name_in(v))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        let n = if v == FmiVersion::Fmi3 { n_clocks } else { 0 };
        if self.clocks.len() != n {
            return Err(format!(
                "{} input clock statuses expected {n}",
                self.clocks.len()
            ));
        }
        for c in &self.clocks {
            let ok = match c {
                ClockState::Inactive => true,
                ClockState::Active => self.state == FmiState::EventMode,
                ClockState::Ticked => {
                    matches!(self.state, FmiState::EventMode | FmiState::StepComplete)
                }
            };
            if !ok {
                return Err(format!(
                    "input clock {c:?} expected Inactive in state {}",
                    self.state.name_in(v)
                ));
            }
        }
        let t_ok = |t: f64| t.is_finite() && t.abs() <= MAX_ABS_TIME_S;
        if !t_ok(self.start_time_s)
            || !t_ok(self.time_s)
            || self.time_s < self.start_time_s - TIME_TOL_S
        {
            return Err(format!(
                "time {} s / start time {} s expected finite, within ±{MAX_ABS_TIME_S:e} s and in order",
                self.time_s, self.start_time_s
            ));
        }
        if let Some(stop) = self.stop_time_s {
            if !(t_ok(stop) && stop >= self.start_time_s && self.time_s <= stop + TIME_TOL_S) {
                return Err(format!(
                    "stop time {stop} s expected finite and not before the start time {} s or the time {} s",
                    self.start_time_s, self.time_s
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_name_their_states() {
        let v2 = FmiVersion::Fmi2;
        assert_eq!(
            mask_names(mask::SET, v2),
            "Instantiated or InitializationMode or StepComplete"
        );
        assert_eq!(mask_names(mask::DO_STEP, v2), "StepComplete");
        assert_eq!(mask_names(mask::DO_STEP, FmiVersion::Fmi3), "StepMode");
        assert_eq!(
            mask_names(mask::ERR | FmiState::EventMode as u32, v2),
            "Error",
            "FMI 2.0 names FMI 2.0 states only"
        );
        assert!(FmiState::Error.allows(mask::RESET) && !FmiState::Error.allows(mask::TERMINATE));
    }

    #[test]
    fn step_arguments_are_checked_in_order() {
        let mut l = Lifecycle::default();
        l.setup_experiment(10.0, Some(12.0)).unwrap();
        assert!(l
            .check_step(10.0, 0.0)
            .unwrap_err()
            .contains("> 0 but was 0"));
        assert!(l
            .check_step(10.0, f64::NAN)
            .unwrap_err()
            .contains("but was NaN"));
        assert!(l
            .check_step(11.0, 1.0)
            .unwrap_err()
            .contains("expected 10 (the end of the last step) but was 11"));
        l.check_step(10.0 + 0.9e-6, 1.0).unwrap();
        assert!(l.check_step(10.0 + 1.1e-6, 1.0).is_err());
        l.check_step(10.0, 2.0 + 0.9e-6).unwrap();
        assert!(l
            .check_step(10.0, 2.0 + 1.1e-6)
            .unwrap_err()
            .contains("stopTime = 12"));
    }

    #[test]
    fn setup_experiment_and_decoded_clocks_are_validated() {
        let mut l = Lifecycle::default();
        assert!(l
            .setup_experiment(f64::INFINITY, None)
            .unwrap_err()
            .contains("startTime expected finite"));
        assert!(l
            .setup_experiment(5.0, Some(4.0))
            .unwrap_err()
            .contains("stopTime expected >= startTime = 5 but was 4"));
        assert_eq!(l, Lifecycle::default(), "a refused setup changes nothing");
        l.setup_experiment(5.0, Some(6.0)).unwrap();
        l.check(FmiVersion::Fmi2, 1).unwrap();
        for bad in [
            Lifecycle {
                time_s: 4.0,
                ..l.clone()
            },
            Lifecycle {
                time_s: 7.0,
                ..l.clone()
            },
            Lifecycle {
                start_time_s: 2e10,
                ..l.clone()
            },
            Lifecycle {
                stop_time_s: Some(f64::NAN),
                ..l.clone()
            },
        ] {
            assert!(bad.check(FmiVersion::Fmi2, 0).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn decoded_states_and_clocks_belong_to_the_version() {
        let v3 = FmiVersion::Fmi3;
        let l = |state, clocks: &[ClockState]| Lifecycle {
            state,
            clocks: clocks.to_vec(),
            ..Lifecycle::default()
        };
        use ClockState::*;
        l(FmiState::EventMode, &[Active]).check(v3, 1).unwrap();
        l(FmiState::StepComplete, &[Ticked]).check(v3, 1).unwrap();
        for (bad, v, n, needle) in [
            (
                l(FmiState::EventMode, &[]),
                FmiVersion::Fmi2,
                0,
                "state EventMode expected one of",
            ),
            (
                l(FmiState::StepFailed, &[Inactive]),
                v3,
                1,
                "state StepFailed expected one of",
            ),
            (
                l(FmiState::Fatal, &[Inactive]),
                v3,
                1,
                "state Fatal expected",
            ),
            (
                l(FmiState::StepComplete, &[]),
                v3,
                1,
                "0 input clock statuses expected 1",
            ),
            (
                l(FmiState::StepComplete, &[Inactive]),
                FmiVersion::Fmi2,
                1,
                "expected 0",
            ),
            (
                l(FmiState::StepComplete, &[Active]),
                v3,
                1,
                "Active expected Inactive in state StepMode",
            ),
            (
                l(FmiState::Terminated, &[Ticked]),
                v3,
                1,
                "Ticked expected Inactive",
            ),
        ] {
            let e = bad.check(v, n).unwrap_err();
            assert!(e.contains(needle), "{needle} not in {e}");
        }
    }
}
