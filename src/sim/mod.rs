//! The simulator (docs/model.md; ARCHITECTURE.md "The path of one IMU tick"):
//! [`Simulator`] is a truth half (`truth::Truth`: internal truth, gimbals,
//! ideal IMU; seed-independent) and an INS half (`ins::Ins`: sensor errors,
//! damping, mechanization, resets), advanced one IMU tick at a time by the
//! one tick loop (`drive`). A [`Batch`] is one truth and many INS halves; the
//! two-thread run hands truth ticks from a producer (`handover`). The saved
//! form is the configuration and what evolves (`state`).

use crate::attitude::Euler;
use crate::config::SimConfig;
use crate::error::{Error, Result};
use crate::errors::{nav_errors, vehicle_euler, NavErrors};
use crate::imu::ImuErrors;
use crate::mechanization::Kinematics;
use crate::reset::{Fix, ResetState};
use crate::truth::frames::{self, Anchor, Given, InputPoint, LocalInputs, Resolved};
use crate::truth::{target_rates, tracking_error_m, TruthSample, TruthState};
use crate::turntable::{GimbalAngles, Turntable};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

mod batch;
mod drive;
pub(crate) mod handover;
mod ins;
mod state;
mod truth;

pub use batch::Batch;
pub(crate) use ins::loops;
pub use ins::{vertical_divergence_time_s, VERTICAL_DIVERGENCE_M};
pub use state::decode_state;

use ins::Ins;
use truth::Truth;

/// The navigation solution (SI, radians; heading in [0, 2π)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NavSolution {
    pub lat_rad: f64,
    pub lon_rad: f64,
    pub h_m: f64,
    pub v_eb_n: Vector3<f64>,
    /// Vehicle attitude from the IMU attitude and the encoder readings.
    pub euler: Euler,
}

/// The whole simulated system: the configuration, the sample it started
/// from, the truth and INS halves, the tracking error of the internal truth
/// and the plausibility episodes of its inputs. Serializes as its saved form
/// (configuration + what evolves; see [`to_bytes`](Self::to_bytes)).
#[derive(Debug, Clone)]
pub struct Simulator {
    cfg: SimConfig,
    /// The start sample: t0, and the latitude and height the damping gains
    /// and the reset context are computed at.
    start: TruthSample,
    truth: Truth,
    ins: Ins,
    tracking_error_m: f64,
    /// Soft-bound plausibility episodes in progress.
    episodes: crate::truth::plausibility::Episodes,
    /// The inputs of the last communication point taken through
    /// [`accept`](Self::accept), for `derive_velocity` (None without it).
    inputs_prev: Option<InputPoint>,
}

impl Simulator {
    /// Builds the simulator with the internal truth at `initial`.
    pub fn new(cfg: &SimConfig, initial: &TruthSample) -> Result<Self> {
        let si = cfg.si()?;
        initial.validate()?;
        if initial.t_s.abs() > crate::limits::MAX_ABS_TIME_S {
            return Err(Error::input(
                "truth.time",
                format!(
                    "start time {} s is beyond ±{:e} s",
                    initial.t_s,
                    crate::limits::MAX_ABS_TIME_S
                ),
            ));
        }
        let dt_s = 1.0 / si.imu_rate_hz;
        let turntable = Turntable::new(&si.turntable, si.seed)?;
        let anchor = Anchor::start(&cfg.truth, initial.lat_rad, initial.lon_rad, initial.h_m);
        let truth = Truth::new(turntable.clone(), dt_s, initial, anchor);
        let ins = Ins::new(&si, dt_s, initial, &truth.now.kin, turntable);
        Ok(Simulator {
            cfg: cfg.clone(),
            start: *initial,
            truth,
            ins,
            tracking_error_m: 0.0,
            episodes: Default::default(),
            inputs_prev: None,
        })
    }

    /// The simulator of the truth inputs at the start time `t0_s`, in the
    /// configured frame (`cfg.truth`): the inputs resolved from the origin
    /// ([`frames::resolve`]), the internal truth started at them
    /// ([`new`](Self::new)) and the point accepted ([`accept`](Self::accept)).
    pub fn start(cfg: &SimConfig, t0_s: f64, given: Given) -> Result<Self> {
        let r = frames::resolve(
            &cfg.truth,
            &Anchor::origin(&cfg.truth),
            None,
            t0_s,
            given,
            &[],
        )?;
        let mut sim = Simulator::new(cfg, &r.inputs.to_sample(t0_s, None))?;
        sim.accept(&r);
        Ok(sim)
    }

    /// The truth inputs of the communication point at `t_s` in the
    /// configured frame, with their derivatives (`der`, in the order of the
    /// input struct), resolved to geodetic inputs from the map's anchor and
    /// the last accepted point ([`frames::resolve`]). Nothing changes: take
    /// the point with [`accept`](Self::accept) once it is used.
    pub fn resolve(&self, t_s: f64, given: Given, der: &[Option<f64>]) -> Result<Resolved> {
        frames::resolve(
            &self.cfg.truth,
            &self.truth.now.anchor,
            self.inputs_prev.as_ref(),
            t_s,
            given,
            der,
        )
    }

    /// Keeps the point of `r` for the velocity derivation of the next
    /// communication point (with `derive_velocity`; otherwise nothing).
    pub fn accept(&mut self, r: &Resolved) {
        if self.cfg.truth.derive_velocity {
            self.inputs_prev = Some(r.point);
        }
    }

    /// The local frame's anchor: the local and geodetic coordinates of the
    /// last truth sample handed in.
    pub fn anchor(&self) -> &Anchor {
        &self.truth.now.anchor
    }

    /// A navigation solution in the local frame of the configuration
    /// (`truth.frame`; the geodetic frame: ENU at the start point), the yaw
    /// wrapped to (−π, π].
    pub fn local_nav(&self, nav: &NavSolution) -> LocalInputs {
        let v = nav.v_eb_n;
        let mut l = frames::local_state(
            self.cfg.truth.frame,
            &self.truth.now.anchor,
            nav.lat_rad,
            nav.lon_rad,
            nav.h_m,
            [v.x, v.y, v.z],
            &nav.euler,
        );
        l.yaw_rad = crate::attitude::wrap_pi(l.yaw_rad);
        l
    }

    pub fn config(&self) -> &SimConfig {
        &self.cfg
    }
    /// IMU tick length (s).
    pub fn dt_s(&self) -> f64 {
        self.truth.dt_s()
    }
    /// Number of IMU ticks run.
    pub fn tick(&self) -> u64 {
        self.truth.tick()
    }
    /// Time of the current tick: t0 + k·Δt (s).
    pub fn time_s(&self) -> f64 {
        self.truth.time_s()
    }
    /// Distance from the internal truth to the last input sample (m).
    pub fn tracking_error_m(&self) -> f64 {
        self.tracking_error_m
    }

    /// With `damping.vertical_mode = "free"`, the time after the start at
    /// which the free vertical channel diverges (s,
    /// [`vertical_divergence_time_s`](crate::sim::vertical_divergence_time_s));
    /// None in the other modes.
    pub fn vertical_divergence_time_s(&self) -> Option<f64> {
        (self.cfg.damping.vertical_mode == crate::config::VerticalMode::Free).then(|| {
            ins::vertical_divergence_time_s(&self.cfg.to_si(), self.start.lat_rad, self.start.h_m)
        })
    }

    /// The run-length warning of a call that advanced the simulator from
    /// `from_s` to now: Some once, on the call that passes the free vertical
    /// channel's divergence time ([`vertical_divergence_time_s`](Self::vertical_divergence_time_s)).
    pub fn vertical_warning(&self, from_s: f64) -> Option<String> {
        let t = self.start.t_s + self.vertical_divergence_time_s()?;
        (from_s < t && self.time_s() >= t).then(|| vertical_warning_text(t - self.start.t_s))
    }
}

/// The warning of a run longer than the free vertical channel's divergence
/// time `t_div_s` (CLI summary, C API, FMU).
pub fn vertical_warning_text(t_div_s: f64) -> String {
    format!(
        "damping.vertical_mode = free: the run is longer than the vertical channel's divergence \
         time {t_div_s:.0} s ({:.2} h; the 1-sigma height error from the accelerometer reaches {} m \
         there and grows e-fold every sqrt(R/2g) = 570 s), so its errors beyond it are no longer \
         a navigation result",
        t_div_s / crate::units::HOUR_S,
        ins::VERTICAL_DIVERGENCE_M
    )
}

impl Simulator {
    /// Runs every IMU tick up to `target.t_s`, the internal truth tracking
    /// `target` from its own current state. Equivalent to
    /// [`set_target`](Self::set_target) + [`run_until`](Self::run_until)`(target.t_s)`.
    pub fn advance_to(&mut self, target: &TruthSample) -> Result<()> {
        self.tracking_error_m =
            drive::advance(&mut self.truth, &mut self.ins, &mut Vec::new(), target)?;
        Ok(())
    }

    /// Checks truth inputs before they are used ([`crate::truth::plausibility`]):
    /// the speed of `target` (and of `at_start`, the inputs at the start of
    /// the step, if the caller has them), the acceleration the target implies
    /// relative to the internal truth, and the distance from the internal
    /// truth to `at_start` (or to `target` moved back along its velocity).
    /// Above a hard bound: an error, nothing changed. Otherwise the warnings
    /// of soft-bound episodes that start with this call (one each).
    pub fn check_inputs(
        &mut self,
        at_start: Option<&TruthSample>,
        target: &TruthSample,
    ) -> Result<Vec<String>> {
        use crate::truth::plausibility::{check, Measured};
        // The target is validated after the plausibility check: an absurd
        // velocity extrapolates to an absurd position, and the velocity is
        // the cause to report.
        if let Some(s) = at_start {
            s.validate()?;
        }
        for v in target.v_eb_n {
            crate::error::finite("truth.velocity", v)?;
        }
        crate::error::finite("truth.time", target.t_s)?;
        let speed = |s: &TruthSample| norm_no_overflow(&Vector3::from(s.v_eb_n));
        let h = target.t_s - self.time_s();
        let m = Measured {
            speed_mps: at_start.map_or(0.0, speed).max(speed(target)),
            accel_mps2: (h >= self.dt_s()).then(|| {
                norm_no_overflow(&(Vector3::from(target.v_eb_n) - self.truth.now.kin.v_eb_n)) / h
            }),
            jump_m: self.tracking_error_to(at_start.unwrap_or(target)),
        };
        let mut ep = self.episodes;
        let warnings = check(&self.cfg.plausibility, &m, &mut ep)?;
        target.validate()?;
        self.episodes = ep;
        Ok(warnings)
    }

    /// [`check_inputs`](Self::check_inputs) of `target`, then `f`; if `f`
    /// fails, the plausibility episodes are those before the check, so a
    /// refused call consumes no warning episode. Returns `f`'s value and the
    /// warnings.
    pub fn with_checked_inputs<T>(
        &mut self,
        target: &TruthSample,
        f: impl FnOnce(&mut Self) -> Result<T>,
    ) -> Result<(T, Vec<String>)> {
        let before = self.episodes;
        let warnings = self.check_inputs(None, target)?;
        match f(self) {
            Ok(t) => Ok((t, warnings)),
            Err(e) => {
                self.episodes = before;
                Err(e)
            }
        }
    }

    /// Sets the next truth sample: the internal truth will run from its
    /// current state toward it (a new C¹ segment starting now).
    pub fn set_target(&mut self, target: &TruthSample) -> Result<()> {
        self.truth.set_target(target, target_rates(target))
    }

    /// The time up to which ticks can run: the end of the current segment.
    pub fn target_time_s(&self) -> Option<f64> {
        self.truth.now.segment.as_ref().map(|s| s.t_end_s)
    }

    /// Runs the ticks with t_k ≤ `t_s` (within a tick snap of 1e-6 tick).
    pub fn run_until(&mut self, t_s: f64) -> Result<()> {
        let n = self.truth.ticks_until(t_s)?;
        self.run_ticks(n)
    }

    /// Runs `n` IMU ticks toward the current target; it is an error to run
    /// past the target's time (the truth there is unknown) or to ask for more
    /// than [`MAX_TICKS_PER_CALL`](crate::limits::MAX_TICKS_PER_CALL) ticks.
    /// A scheduled fix that the reset logic rejects (e.g. a TPR pair too close
    /// in time) stops the run at its tick with the reset's error.
    pub fn run_ticks(&mut self, n: u64) -> Result<()> {
        drive::run_ticks(&mut self.truth, &mut self.ins, &mut Vec::new(), n)
    }

    /// Runs every tick up to the end of the current segment and updates the
    /// tracking error against its target sample: the second half of
    /// [`advance_to`](Self::advance_to), for a caller that stopped inside the
    /// segment.
    pub fn run_to_target(&mut self) -> Result<()> {
        let Some(seg) = &self.truth.now.segment else {
            return Err(Error::Sequence {
                reason: "no truth sample after the current time has been given".into(),
            });
        };
        let target = seg.target;
        self.run_until(target.t_s)?;
        self.tracking_error_m = self.tracking_error_to(&target);
        Ok(())
    }

    /// Distance (m) from the internal truth now to a truth sample, the sample
    /// moved along its velocity to the current time.
    pub fn tracking_error_to(&self, sample: &TruthSample) -> f64 {
        tracking_error_m(&self.truth.state(), self.time_s(), sample)
    }

    /// The internal truth at the current tick.
    pub fn truth_state(&self) -> TruthState {
        self.truth.state()
    }

    /// Applies an external position fix at the current time.
    pub fn apply_fix(&mut self, lat_rad: f64, lon_rad: f64) -> Result<()> {
        let t = self.time_s();
        self.ins.apply_reset(&Fix { lat_rad, lon_rad }, t)
    }

    /// Sets (Some) or clears (None) an external horizontal damping reference
    /// velocity [east, north] (m/s); each component within
    /// `plausibility.speed_max` (a reference is a vehicle's velocity).
    pub fn set_reference_velocity(&mut self, v: Option<[f64; 2]>) -> Result<()> {
        if let Some(r) = v {
            let max = self.cfg.plausibility.speed_max_mps;
            for (field, x) in [("ref.v_east", r[0]), ("ref.v_north", r[1])] {
                crate::error::finite(field, x)?;
                if x.abs() > max {
                    return Err(Error::input(
                        field,
                        format!(
                            "{} m/s is beyond plausibility.speed_max = {max} m/s (a damping reference is a vehicle velocity; other units?)",
                            crate::error::Num(x)
                        ),
                    ));
                }
            }
        }
        self.ins.external_ref = v;
        Ok(())
    }

    /// True gimbal angles at the current tick.
    pub fn gimbals(&self) -> GimbalAngles {
        self.truth.now.gimbals
    }
    /// Encoder readings at the current tick.
    pub fn gimbals_measured(&self) -> GimbalAngles {
        self.ins
            .encoders
            .measured(&self.truth.now.gimbals, self.tick())
    }
    /// The turntable: its schedule, and the encoders of this simulator's seed.
    pub fn turntable(&self) -> &Turntable {
        &self.ins.encoders
    }
    pub fn reset_state(&self) -> &ResetState {
        &self.ins.reset
    }
    pub fn imu_errors(&self) -> &ImuErrors {
        &self.ins.imu
    }
    /// Mean measured angular rate and specific force over the last advance (s frame).
    pub fn imu_means(&self) -> (Vector3<f64>, Vector3<f64>) {
        (self.ins.sums.mean_gyro, self.ins.sums.mean_accel)
    }
    /// The INS kinematic state (sensor-frame attitude).
    pub fn ins_kinematics(&self) -> &Kinematics {
        &self.ins.kin
    }
    /// The internal truth kinematic state (sensor-frame attitude).
    pub fn truth_kinematics(&self) -> &Kinematics {
        &self.truth.now.kin
    }

    /// The navigation solution.
    pub fn nav(&self) -> NavSolution {
        let m = self.gimbals_measured();
        let k = &self.ins.kin;
        NavSolution {
            lat_rad: k.lat_rad,
            lon_rad: crate::attitude::wrap_pi(k.lon_rad),
            h_m: k.h_m,
            v_eb_n: k.v_eb_n,
            euler: vehicle_euler(&k.q_s_n, m.inner_rad, m.outer_rad),
        }
    }

    /// Every error output against the internal truth.
    pub fn errors(&self) -> NavErrors {
        self.errors_given_nav(&self.nav())
    }

    /// [`errors`](Self::errors) for `nav` = [`nav`](Self::nav)`()` already at hand.
    pub fn errors_given_nav(&self, nav: &NavSolution) -> NavErrors {
        let ins_att = nav.euler;
        let mut truth_att = crate::attitude::euler_from_q_b_n(&self.truth.now.q_b_n);
        truth_att.heading_rad = truth_att.heading_rad.rem_euclid(std::f64::consts::TAU);
        nav_errors(&self.ins.kin, &self.truth.now.kin, &ins_att, &truth_att)
    }
}

/// |v|, also where the sum of squares overflows (then from `hypot`): a
/// message says 1.4e200 m/s, not inf m/s. The same bits as `norm` otherwise.
fn norm_no_overflow(v: &Vector3<f64>) -> f64 {
    let n = v.norm();
    if n.is_finite() {
        n
    } else {
        v.x.hypot(v.y).hypot(v.z)
    }
}

#[cfg(test)]
mod noise_tests;
