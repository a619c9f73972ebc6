//! The FMI 2.0 Co-Simulation state machine and the experiment clock: the six
//! states, the allowed-state mask of every function, `fmi2SetupExperiment`
//! and the communication-point checks of `fmi2DoStep`. Models never see or
//! set any of this.

use crate::R;
use drins::limits::MAX_ABS_TIME_S;
use serde::{Deserialize, Serialize};

/// Tolerance on the communication point and on the stop time (s): masters
/// that sum 0.1 s steps drift by ~1e-12 s per hour, 1e-6 s absorbs that and
/// is still far below one IMU tick (5 ms).
pub const TIME_TOL_S: f64 = 1e-6;

/// FMI 2.0 Co-Simulation states (one bit each, for the allowed-state masks).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FmiState {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepFailed = 8,
    Terminated = 16,
    Error = 32,
}

impl FmiState {
    pub const ALL: [FmiState; 6] = [
        FmiState::Instantiated,
        FmiState::InitializationMode,
        FmiState::StepComplete,
        FmiState::StepFailed,
        FmiState::Terminated,
        FmiState::Error,
    ];

    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "Instantiated",
            FmiState::InitializationMode => "InitializationMode",
            FmiState::StepComplete => "StepComplete",
            FmiState::StepFailed => "StepFailed",
            FmiState::Terminated => "Terminated",
            FmiState::Error => "Error",
        }
    }

    /// Whether a function with allowed-state mask `mask` may be called now.
    pub fn allows(self, mask: u32) -> bool {
        self as u32 & mask != 0
    }

    /// Whether a model exists in this state: none before
    /// fmi2ExitInitializationMode, one after it (Error: either).
    pub fn has_model(self) -> Option<bool> {
        match self {
            FmiState::Instantiated | FmiState::InitializationMode => Some(false),
            FmiState::StepComplete | FmiState::StepFailed | FmiState::Terminated => Some(true),
            FmiState::Error => None,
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

/// "Instantiated or InitializationMode".
pub fn mask_names(m: u32) -> String {
    FmiState::ALL
        .iter()
        .filter(|s| s.allows(m))
        .map(|s| s.name())
        .collect::<Vec<_>>()
        .join(" or ")
}

/// The FMI state and the experiment clock of one instance. `time_s` is the
/// end of the last successful step (fmi2LastSuccessfulTime).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Lifecycle {
    pub state: FmiState,
    pub start_time_s: f64,
    pub stop_time_s: Option<f64>,
    pub time_s: f64,
}

impl Default for Lifecycle {
    fn default() -> Self {
        Lifecycle {
            state: FmiState::Instantiated,
            start_time_s: 0.0,
            stop_time_s: None,
            time_s: 0.0,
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

    /// Validates a decoded clock like a new experiment: finite times within
    /// ±[`MAX_ABS_TIME_S`], start ≤ time ≤ stop (within [`TIME_TOL_S`]).
    pub fn check(&self) -> R {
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
        assert_eq!(
            mask_names(mask::SET),
            "Instantiated or InitializationMode or StepComplete"
        );
        assert_eq!(mask_names(mask::DO_STEP), "StepComplete");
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
        l.check().unwrap();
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
            assert!(bad.check().is_err(), "{bad:?}");
        }
    }
}
