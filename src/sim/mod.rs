//! The simulator: one struct holding everything that evolves, advanced one IMU
//! tick at a time (SYSTEM.md §2; ARCHITECTURE.md "one IMU tick").

use crate::attitude::{q_b_n_from_euler_memo, q_s_b_from_gimbals, Euler, SinCosMemo};
use crate::config::SimConfig;
use crate::earth::LatMemo;
use crate::error::{Error, Result};
use crate::errors::{nav_errors, vehicle_euler, NavErrors};
use crate::imu::ImuErrors;
use crate::mechanization::{invert, update, Corrections, Increments, Kinematics};
use crate::reset::{Fix, ResetContext, ResetState};
use crate::rng::{Rng, Stream};
use crate::truth::{
    target_rates, tracking_error_m, tracking_error_with_rates, Segment, TruthSample, TruthState,
};
use crate::turntable::{GimbalAngles, Turntable};
use crate::units::{ARCMIN, HOUR_S, PPM};
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// Magic and version of the state bytes (`to_bytes`/`from_bytes`).
const STATE_MAGIC: &[u8; 8] = b"DRINSST\0";
const STATE_VERSION: u32 = 4;

/// Tolerance when mapping a communication time onto IMU ticks, as a fraction
/// of a tick: a master that sums 0.1 s steps lands within ~1e-12 s of the tick
/// boundary; 1e-6 of a 5 ms tick (5 ns) absorbs that without ever skipping a
/// real tick.
const TICK_SNAP: f64 = 1e-6;

/// Ticks whose truth half is computed before the simulators in lockstep run
/// their INS half on them (a few kB: stays in the first-level cache).
const SHARED_CHUNK: u64 = 256;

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

/// Damping loop gains, fixed at construction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct Damping {
    pub(crate) enabled: bool,
    /// 2ζω_s (1/s).
    pub(crate) k_h: f64,
    /// Vertical loop gains: ḣ −= k1 δh, v̇_U −= k2 δh.
    pub(crate) k1: f64,
    pub(crate) k2: f64,
}

/// The damping gains and the reset context of `cfg` for a run starting at
/// latitude `lat_rad`, height `h_m` (shared with `covariance`).
pub(crate) fn loops(cfg: &SimConfig, lat_rad: f64, h_m: f64) -> (Damping, ResetContext) {
    let e = crate::earth::EarthAt::new(lat_rad, h_m, &Vector3::zeros());
    let tau = cfg.damping.vertical_time_constant_s;
    let damping = Damping {
        enabled: cfg.damping.enabled,
        k_h: 2.0 * cfg.damping.ratio * e.schuler_rad_s(),
        k1: 2.0 / tau,
        // 1/τ² plus the 2g/R of the free-air gradient the loop must overcome.
        k2: 1.0 / (tau * tau) + 2.0 * e.g_mps2 / crate::earth::A_M,
    };
    let ctx = ResetContext {
        lag_s: if cfg.damping.enabled && damping.k_h > 0.0 {
            damping.k_h / (e.schuler_rad_s() * e.schuler_rad_s())
        } else {
            0.0
        },
        gyro_psd_rad2_per_s: (cfg.gyro.arw_deg_per_sqrt_h * crate::units::DEG_PER_SQRT_H).powi(2),
        fix_sigma_m: cfg.reset.fix_noise_m,
    };
    (damping, ctx)
}

/// The whole simulated system.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Simulator {
    cfg: SimConfig,
    dt_s: f64,
    t0_s: f64,
    tick: u64,
    // Internal truth.
    truth: Kinematics,
    truth_prev: Increments,
    truth_att: TruthState,
    segment: Option<Segment>,
    tracking_error_m: f64,
    // Turntable and IMU.
    turntable: Turntable,
    gimbals: GimbalAngles,
    /// C_s^b of `gimbals`.
    q_s_b: UnitQuaternion<f64>,
    imu: ImuErrors,
    // INS.
    ins: Kinematics,
    ins_prev: Increments,
    damping: Damping,
    external_ref: Option<[f64; 2]>,
    /// Noise of the height and the velocity (log) references: one stream each.
    height_rng: Rng,
    log_rng: Rng,
    // Resets.
    reset: ResetState,
    fix_rng: Rng,
    fix_ticks: Vec<u64>,
    next_fix: usize,
    // Means of the measured rates over the last advance.
    sum_gyro: Vector3<f64>,
    sum_accel: Vector3<f64>,
    sum_count: u64,
    mean_gyro: Vector3<f64>,
    mean_accel: Vector3<f64>,
    /// Soft-bound plausibility episodes in progress.
    episodes: crate::truth::plausibility::Episodes,
    /// Memos of pure functions for the hot loop (not state: never
    /// serialized, and any contents give the same numbers).
    #[serde(skip)]
    memo: Memos,
}

/// What the INS half of a tick needs from the truth at its start (k−1): the
/// damping references' height and velocity.
#[derive(Debug, Clone, Copy)]
struct TruthAtStart {
    h_m: f64,
    v_eb_n: Vector3<f64>,
}

impl TruthAtStart {
    #[inline]
    fn of(k: &Kinematics) -> Self {
        TruthAtStart {
            h_m: k.h_m,
            v_eb_n: k.v_eb_n,
        }
    }
}

/// The truth side of a simulator at a tick: what a simulator that runs only
/// the INS halves takes from the one that ran the truth halves.
#[derive(Debug, Clone, Copy)]
struct TruthSide {
    truth: Kinematics,
    truth_prev: Increments,
    truth_att: TruthState,
    gimbals: GimbalAngles,
    q_s_b: UnitQuaternion<f64>,
    tick: u64,
}

/// The ticks of one run of truth halves up to a scheduled fix or the end of
/// a step: their increments, and the truth side after the last.
#[derive(Debug, Clone, Default)]
struct TruthPart {
    incs: Vec<(TruthAtStart, Vector3<f64>, Vector3<f64>)>,
    end: Option<TruthSide>,
}

/// One communication step's truth computed ahead, by a copy of a simulator
/// that runs only the truth halves ([`Simulator::truth_ahead`]), for the
/// simulator that runs the INS halves ([`Simulator::follow`]).
#[derive(Debug, Clone, Default)]
pub(crate) struct TruthStep {
    segment: Option<Segment>,
    parts: Vec<TruthPart>,
    tracking_error_m: f64,
}

/// The memos of the tick: sin/cos of the truth's half Euler angles, the
/// latitude terms of the truth and of the INS, and the dwell in progress.
#[derive(Debug, Clone, Copy, Default)]
struct Memos {
    euler: [SinCosMemo; 3],
    truth_lat: LatMemo,
    ins_lat: LatMemo,
    /// Time (since the start) up to which the gimbals stand still at their
    /// last angles: a margin before the end of the dwell in progress, 0 while
    /// they turn (ticks are at t > 0, so 0 means "evaluate").
    dwell_end_s: f64,
}

/// How long before the end of a dwell the gimbal angles are evaluated again
/// (s): far more than the rounding of the schedule's times (≈ 1e-10 s at
/// 133 h), far less than a tick, so every tick that could see another step
/// of the schedule takes the full evaluation.
const DWELL_MARGIN_S: f64 = 1e-6;

impl Simulator {
    /// Builds the simulator with the internal truth at `initial`.
    pub fn new(cfg: &SimConfig, initial: &TruthSample) -> Result<Self> {
        cfg.validate()?;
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
        let dt_s = 1.0 / cfg.imu_rate_hz;
        let turntable = Turntable::new(&cfg.turntable, cfg.seed)?;
        let imu = ImuErrors::new(&cfg.gyro, &cfg.accel, dt_s, cfg.seed)?;
        let truth_att = TruthState::from_sample(initial);
        let gimbals = turntable.angles(0.0);
        let q_s_b = q_s_b_from_gimbals(gimbals.inner_rad, gimbals.outer_rad);
        let q_s_n = truth_att.q_b_n * q_s_b;
        let truth = Kinematics {
            lat_rad: initial.lat_rad,
            lon_rad: initial.lon_rad,
            h_m: initial.h_m,
            v_eb_n: Vector3::from(initial.v_eb_n),
            q_s_n,
        };
        // Initial alignment error: Ĉ = exp(−[φ×]) C.
        let phi0 = Vector3::new(
            cfg.align.error_east_arcmin,
            cfg.align.error_north_arcmin,
            cfg.align.error_up_arcmin,
        ) * ARCMIN;
        let mut ins = truth;
        ins.q_s_n = crate::errors::with_attitude_error(&truth.q_s_n, &phi0);
        let (damping, reset_ctx) = loops(cfg, initial.lat_rad, initial.h_m);
        let fix_ticks = fix_ticks(cfg, dt_s);
        Ok(Simulator {
            cfg: cfg.clone(),
            dt_s,
            t0_s: initial.t_s,
            tick: 0,
            truth,
            truth_prev: Increments::new(dt_s),
            truth_att,
            segment: None,
            tracking_error_m: 0.0,
            turntable,
            gimbals,
            q_s_b,
            imu,
            ins,
            ins_prev: Increments::new(dt_s),
            damping,
            external_ref: None,
            height_rng: Rng::new(cfg.seed, Stream::HeightNoise),
            log_rng: Rng::new(cfg.seed, Stream::LogNoise),
            reset: ResetState::new(&cfg.reset, reset_ctx),
            fix_rng: Rng::new(cfg.seed, Stream::Fix),
            fix_ticks,
            next_fix: 0,
            sum_gyro: Vector3::zeros(),
            sum_accel: Vector3::zeros(),
            sum_count: 0,
            mean_gyro: Vector3::zeros(),
            mean_accel: Vector3::zeros(),
            episodes: Default::default(),
            memo: Memos::default(),
        })
    }

    pub fn config(&self) -> &SimConfig {
        &self.cfg
    }
    /// IMU tick length (s).
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }
    /// Number of IMU ticks run.
    pub fn tick(&self) -> u64 {
        self.tick
    }
    /// Time of the current tick: t0 + k·Δt (s).
    pub fn time_s(&self) -> f64 {
        self.t0_s + self.tick as f64 * self.dt_s
    }
    /// Distance from the internal truth to the last input sample (m).
    pub fn tracking_error_m(&self) -> f64 {
        self.tracking_error_m
    }

    /// Runs every IMU tick up to `target.t_s`, the internal truth tracking
    /// `target` from its own current state. Equivalent to
    /// [`set_target`](Self::set_target) + [`run_until`](Self::run_until)`(target.t_s)`.
    pub fn advance_to(&mut self, target: &TruthSample) -> Result<()> {
        // The target's geodetic rates serve both the segment and the tracking error.
        let rates = target_rates(target);
        self.set_target_with_rates(target, rates)?;
        self.run_until(target.t_s)?;
        self.tracking_error_m =
            tracking_error_with_rates(&self.truth_state(), self.time_s(), target, rates);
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
        let speed = |s: &TruthSample| Vector3::from(s.v_eb_n).norm();
        let h = target.t_s - self.time_s();
        let m = Measured {
            speed_mps: at_start.map_or(0.0, speed).max(speed(target)),
            accel_mps2: (h >= self.dt_s)
                .then(|| (Vector3::from(target.v_eb_n) - self.truth.v_eb_n).norm() / h),
            jump_m: self.tracking_error_to(at_start.unwrap_or(target)),
        };
        let mut ep = self.episodes;
        let warnings = check(&self.cfg.plausibility, &m, &mut ep)?;
        target.validate()?;
        self.episodes = ep;
        Ok(warnings)
    }

    /// Sets the next truth sample: the internal truth will run from its
    /// current state toward it (a new C¹ segment starting now).
    pub fn set_target(&mut self, target: &TruthSample) -> Result<()> {
        self.set_target_with_rates(target, target_rates(target))
    }

    /// [`set_target`](Self::set_target) with the target's geodetic rates at hand.
    #[inline]
    fn set_target_with_rates(&mut self, target: &TruthSample, rates: (f64, f64)) -> Result<()> {
        target.validate()?;
        let t_now = self.time_s();
        if !(target.t_s > t_now - TICK_SNAP * self.dt_s) {
            return Err(Error::Sequence {
                reason: format!(
                    "truth sample at t = {} s is before the internal time {} s",
                    target.t_s, t_now
                ),
            });
        }
        if target.t_s > t_now {
            // target.t_s > t_now, so the span target.t_s − t_now is positive (IEEE
            // subtraction of two different numbers is never zero): the check
            // of Segment::with_target_rates holds, and the segment is built in place.
            let state = self.truth_att_state();
            self.segment = Some(Segment::build(t_now, &state, target, rates));
        }
        Ok(())
    }

    /// The time up to which ticks can run: the end of the current segment.
    pub fn target_time_s(&self) -> Option<f64> {
        self.segment.as_ref().map(|s| s.t_end_s)
    }

    /// Runs the ticks with t_k ≤ `t_s` (within a tick snap of 1e-6 tick).
    pub fn run_until(&mut self, t_s: f64) -> Result<()> {
        let n = self.ticks_until(t_s)?;
        self.run_ticks(n)
    }

    /// The number of ticks with t_k ≤ `t_s` still to run.
    fn ticks_until(&self, t_s: f64) -> Result<u64> {
        crate::error::finite("time", t_s)?;
        let end_tick = (((t_s - self.t0_s) / self.dt_s) + TICK_SNAP)
            .floor()
            .max(self.tick as f64);
        Ok((end_tick as u64).saturating_sub(self.tick))
    }

    /// Runs `n` IMU ticks toward the current target; it is an error to run
    /// past the target's time (the truth there is unknown) or to ask for more
    /// than [`MAX_TICKS_PER_CALL`](crate::limits::MAX_TICKS_PER_CALL) ticks.
    /// A scheduled fix that the reset logic rejects (e.g. a TPR pair too close
    /// in time) stops the run at its tick with the reset's error.
    pub fn run_ticks(&mut self, n: u64) -> Result<()> {
        Self::run_ticks_together(std::slice::from_mut(self), n)
    }

    /// The tick `n` ticks on, checked: at most
    /// [`MAX_TICKS_PER_CALL`](crate::limits::MAX_TICKS_PER_CALL) ticks, and
    /// not past the current segment (the truth beyond it is unknown).
    fn end_of_run(&self, n: u64) -> Result<u64> {
        if n > crate::limits::MAX_TICKS_PER_CALL {
            return Err(Error::input(
                "ticks",
                format!(
                    "{n} IMU ticks ({} s) in one call is more than the limit of {} ticks; split the step",
                    n as f64 * self.dt_s,
                    crate::limits::MAX_TICKS_PER_CALL
                ),
            ));
        }
        let end = self.tick + n; // no overflow: tick is bounded by the check above and in new/from_bytes
        let t_end = self.t0_s + end as f64 * self.dt_s;
        match &self.segment {
            Some(seg) if t_end <= seg.t_end_s + TICK_SNAP * self.dt_s => Ok(end),
            Some(seg) => Err(Error::Sequence {
                reason: format!("cannot run to t = {t_end} s: the truth is known only up to {} s (feed a later sample)", seg.t_end_s),
            }),
            None => Err(Error::Sequence { reason: "no truth sample after the current time has been given".into() }),
        }
    }

    /// The end of the next chunk of ticks toward `end`: the next scheduled
    /// fix if it comes first.
    fn chunk_end(&self, end: u64) -> u64 {
        match self.fix_ticks.get(self.next_fix) {
            Some(&f) if f > self.tick && f <= end => f,
            _ => end,
        }
    }

    /// True (and the fix counted as done) if a scheduled fix falls on the current tick.
    fn take_fix_tick(&mut self) -> bool {
        let due = self.fix_ticks.get(self.next_fix) == Some(&self.tick);
        if due {
            self.next_fix += 1;
        }
        due
    }

    /// Starts the sums of one call's increments (for the mean rates).
    fn clear_sums(&mut self) {
        self.sum_gyro = Vector3::zeros();
        self.sum_accel = Vector3::zeros();
        self.sum_count = 0;
    }

    /// [`run_ticks`](Self::run_ticks) for simulators in lockstep (see
    /// [`advance_together`](Self::advance_together)): the truth half of each
    /// tick is computed by the first and handed to the others.
    fn run_ticks_together(sims: &mut [Simulator], n: u64) -> Result<()> {
        let Some((lead, rest)) = sims.split_first_mut() else {
            return Ok(());
        };
        if n == 0 {
            return Ok(());
        }
        let end = lead.end_of_run(n)?;
        for sim in std::iter::once(&mut *lead).chain(rest.iter_mut()) {
            sim.clear_sums();
        }
        let mut shared = Vec::new();
        while lead.tick < end {
            // Run in chunks up to the next scheduled fix, so the hot loop has
            // no fix test and a fix's error can stop the run.
            let stop = lead.chunk_end(end);
            if rest.is_empty() {
                lead.run_alone(stop);
            } else {
                Self::run_shared(lead, rest, stop, &mut shared);
            }
            let mut failed = None;
            for sim in std::iter::once(&mut *lead).chain(rest.iter_mut()) {
                if sim.take_fix_tick() {
                    if let Err(e) = sim.scheduled_fix() {
                        failed.get_or_insert(e);
                    }
                }
            }
            if let Some(e) = failed {
                for sim in std::iter::once(&mut *lead).chain(rest.iter_mut()) {
                    sim.update_means();
                }
                return Err(e);
            }
        }
        for sim in std::iter::once(&mut *lead).chain(rest.iter_mut()) {
            sim.update_means();
            sim.check_finite()?;
        }
        Ok(())
    }

    /// The hot loop of one simulator: ticks up to `stop`.
    #[inline(never)]
    fn run_alone(&mut self, stop: u64) {
        while self.tick < stop {
            self.step();
        }
    }

    /// The hot loop of simulators in lockstep, up to `stop`: in chunks, the
    /// first computes the truth half of each tick (and its own INS half) and
    /// keeps the increments in `shared`; the others run their INS half on
    /// them and take the truth side from the first.
    #[inline(never)]
    fn run_shared(
        lead: &mut Simulator,
        rest: &mut [Simulator],
        stop: u64,
        shared: &mut Vec<(TruthAtStart, Vector3<f64>, Vector3<f64>)>,
    ) {
        while lead.tick < stop {
            let len = (stop - lead.tick).min(SHARED_CHUNK);
            shared.clear();
            for _ in 0..len {
                let at_start = TruthAtStart::of(&lead.truth);
                let (dtheta, dv) = lead.truth_step();
                lead.ins_step(&at_start, &dtheta, &dv);
                lead.tick += 1;
                shared.push((at_start, dtheta, dv));
            }
            for sim in rest.iter_mut() {
                for (at_start, dtheta, dv) in shared.iter() {
                    sim.ins_step(at_start, dtheta, dv);
                }
                sim.copy_truth_from(lead);
            }
        }
    }

    /// Takes the truth side (internal truth, its attitude, gimbals, tick)
    /// from a simulator in lockstep with this one.
    #[inline]
    fn copy_truth_from(&mut self, lead: &Simulator) {
        self.set_truth_side(&lead.truth_side());
    }

    fn truth_side(&self) -> TruthSide {
        TruthSide {
            truth: self.truth,
            truth_prev: self.truth_prev,
            truth_att: self.truth_att,
            gimbals: self.gimbals,
            q_s_b: self.q_s_b,
            tick: self.tick,
        }
    }

    fn set_truth_side(&mut self, t: &TruthSide) {
        self.truth = t.truth;
        self.truth_prev = t.truth_prev;
        self.truth_att = t.truth_att;
        self.gimbals = t.gimbals;
        self.q_s_b = t.q_s_b;
        self.tick = t.tick;
    }

    /// The truth half of [`advance_to`](Self::advance_to), ahead of the INS:
    /// this simulator (a copy of the one that will [`follow`](Self::follow))
    /// runs only the truth halves of the ticks up to `target` and writes
    /// their increments, split at the scheduled fixes, into `step` (its
    /// buffers are reused). Its own INS side does not move and means nothing
    /// afterwards.
    pub(crate) fn truth_ahead(&mut self, target: &TruthSample, step: &mut TruthStep) -> Result<()> {
        let rates = target_rates(target);
        self.set_target_with_rates(target, rates)?;
        let n = self.ticks_until(target.t_s)?;
        let end = if n == 0 {
            self.tick
        } else {
            self.end_of_run(n)?
        };
        step.segment = self.segment;
        let mut used = 0;
        while self.tick < end {
            let stop = self.chunk_end(end);
            if step.parts.len() == used {
                step.parts.push(TruthPart::default());
            }
            let part = &mut step.parts[used];
            part.incs.clear();
            while self.tick < stop {
                let at_start = TruthAtStart::of(&self.truth);
                let (dtheta, dv) = self.truth_step();
                self.tick += 1;
                part.incs.push((at_start, dtheta, dv));
            }
            part.end = Some(self.truth_side());
            // The fix itself is the follower's (an INS reset).
            self.take_fix_tick();
            used += 1;
        }
        step.parts.truncate(used);
        self.tracking_error_m =
            tracking_error_with_rates(&self.truth_state(), self.time_s(), target, rates);
        step.tracking_error_m = self.tracking_error_m;
        Ok(())
    }

    /// The INS half of [`advance_to`](Self::advance_to) on a step of truth
    /// computed ahead by [`truth_ahead`](Self::truth_ahead) on a copy of this
    /// simulator taken when both stood at the same tick, with every step in
    /// order: this simulator ends as `advance_to` would leave it, bit for bit.
    pub(crate) fn follow(&mut self, step: &TruthStep) -> Result<()> {
        self.segment = step.segment;
        if step.parts.is_empty() {
            // No tick to run (as run_ticks with n = 0: sums and means untouched).
            self.tracking_error_m = step.tracking_error_m;
            return Ok(());
        }
        self.clear_sums();
        for part in &step.parts {
            let end = part.end.as_ref().ok_or_else(|| Error::Sequence {
                reason: "a truth step without its end state".into(),
            })?;
            if end.tick != self.tick + part.incs.len() as u64 {
                return Err(Error::Sequence {
                    reason: format!(
                        "a truth step for ticks {}..{} given to a simulator at tick {}",
                        end.tick - part.incs.len() as u64,
                        end.tick,
                        self.tick
                    ),
                });
            }
            for (at_start, dtheta, dv) in &part.incs {
                self.ins_step(at_start, dtheta, dv);
            }
            self.set_truth_side(end);
            if self.take_fix_tick() {
                if let Err(e) = self.scheduled_fix() {
                    self.update_means();
                    return Err(e);
                }
            }
        }
        self.update_means();
        self.check_finite()?;
        self.tracking_error_m = step.tracking_error_m;
        Ok(())
    }

    /// Advances several simulators that share their truth side (a Monte Carlo
    /// batch: seeds, reset methods, sensor grades of one campaign) to
    /// `target`, together: the internal truth and the ideal IMU — the
    /// seed-independent half of every tick, and most of its cost — are
    /// computed once, by `sims[0]`, and each simulator runs its own sensor
    /// errors, damping, mechanization and fixes on them. Every simulator ends
    /// exactly as [`advance_to`](Self::advance_to) would leave it, bit for
    /// bit. They must be in lockstep: built from the same initial sample with
    /// the same IMU rate, turntable and fix times, and advanced only together
    /// since; anything else is an error.
    pub fn advance_together(sims: &mut [Simulator], target: &TruthSample) -> Result<()> {
        let Some((lead, rest)) = sims.split_first_mut() else {
            return Ok(());
        };
        for sim in rest.iter() {
            let lockstep = sim.tick == lead.tick
                && sim.dt_s.to_bits() == lead.dt_s.to_bits()
                && sim.t0_s.to_bits() == lead.t0_s.to_bits()
                && sim.truth == lead.truth
                && sim.truth_prev == lead.truth_prev
                && sim.truth_att == lead.truth_att
                && sim.gimbals == lead.gimbals
                && sim.fix_ticks == lead.fix_ticks
                && sim.next_fix == lead.next_fix
                && sim.cfg.turntable == lead.cfg.turntable;
            if !lockstep {
                return Err(Error::Sequence {
                    reason: "simulators advanced together must be in lockstep (the same truth, IMU rate, turntable and fix times, advanced only together)".into(),
                });
            }
        }
        // As in advance_to: the target's geodetic rates serve the segment and the tracking error.
        let rates = target_rates(target);
        lead.set_target_with_rates(target, rates)?;
        let n = lead.ticks_until(target.t_s)?;
        for sim in rest.iter_mut() {
            sim.segment = lead.segment;
        }
        Self::run_ticks_together(sims, n)?;
        let lead = &sims[0];
        let e = tracking_error_with_rates(&lead.truth_state(), lead.time_s(), target, rates);
        for sim in sims.iter_mut() {
            sim.tracking_error_m = e;
        }
        Ok(())
    }

    fn update_means(&mut self) {
        if self.sum_count > 0 {
            let n = self.sum_count as f64 * self.dt_s;
            self.mean_gyro = self.sum_gyro / n;
            self.mean_accel = self.sum_accel / n;
        }
    }

    /// Runs every tick up to the end of the current segment and updates the
    /// tracking error against its target sample: the second half of
    /// [`advance_to`](Self::advance_to), for a caller that stopped inside the
    /// segment.
    pub fn run_to_target(&mut self) -> Result<()> {
        let Some(seg) = &self.segment else {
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
        tracking_error_m(&self.truth_state(), self.time_s(), sample)
    }

    fn truth_att_state(&self) -> TruthState {
        TruthState {
            lat_rad: self.truth.lat_rad,
            lon_rad: self.truth.lon_rad,
            h_m: self.truth.h_m,
            v_eb_n: self.truth.v_eb_n,
            ..self.truth_att
        }
    }

    /// The internal truth at the current tick.
    pub fn truth_state(&self) -> TruthState {
        self.truth_att_state()
    }

    /// One IMU tick: internal truth → gimbals → damping references (truth at
    /// k−1) → ideal IMU → sensor errors → mechanization → scheduled fix.
    #[inline]
    fn step(&mut self) {
        let truth_prev = TruthAtStart::of(&self.truth);
        let (dtheta, dv) = self.truth_step();
        self.ins_step(&truth_prev, &dtheta, &dv);
        self.tick += 1;
    }

    /// The seed-independent half of tick k = tick + 1: the internal truth and
    /// the gimbals move to t_k, and the ideal IMU gives the increments that
    /// take the truth there (`tick` itself is not advanced).
    #[inline(always)]
    fn truth_step(&mut self) -> (Vector3<f64>, Vector3<f64>) {
        let t_rel = (self.tick + 1) as f64 * self.dt_s;
        let seg = self
            .segment
            .as_ref()
            .expect("advance_to builds a segment before stepping");
        let (v, euler, rates) = seg.eval(self.t0_s + t_rel);
        let q_b_n = q_b_n_from_euler_memo(&euler, &mut self.memo.euler);
        // Most ticks are in a dwell, where the gimbal angles (and C_s^b) stand
        // still: until a margin before the dwell ends they are the last ones.
        let g = if t_rel < self.memo.dwell_end_s {
            self.gimbals
        } else {
            let (g, dwell_end) = self
                .turntable
                .angles_and_dwell_end(t_rel, self.gimbals.position);
            self.memo.dwell_end_s = dwell_end.map_or(0.0, |end| end - DWELL_MARGIN_S);
            if g.inner_rad != self.gimbals.inner_rad || g.outer_rad != self.gimbals.outer_rad {
                self.q_s_b = q_s_b_from_gimbals(g.inner_rad, g.outer_rad);
            }
            g
        };
        let q_s_n = q_b_n * self.q_s_b;
        let inc = invert(
            &mut self.truth,
            &mut self.truth_prev,
            &v,
            &q_s_n,
            self.dt_s,
            &mut self.memo.truth_lat,
        );
        self.truth_att.euler = euler;
        self.truth_att.euler_rate_rad_s = rates;
        self.truth_att.q_b_n = q_b_n;
        self.gimbals = g;
        inc
    }

    /// The seed-dependent half of a tick: sensor errors on the ideal
    /// increments, damping references from the truth at k−1, mechanization.
    #[inline]
    fn ins_step(&mut self, truth_prev: &TruthAtStart, dtheta: &Vector3<f64>, dv: &Vector3<f64>) {
        let corr = self.corrections(truth_prev);
        let (dtheta_m, dv_m) = self.imu.apply(dtheta, dv);
        self.sum_gyro += dtheta_m;
        self.sum_accel += dv_m;
        self.sum_count += 1;
        update(
            &mut self.ins,
            &mut self.ins_prev,
            &dtheta_m,
            &dv_m,
            &corr,
            self.dt_s,
            &mut self.memo.ins_lat,
        );
    }

    /// Damping references come from the truth at k−1, like the mechanization's terms.
    #[inline]
    fn corrections(&mut self, truth: &TruthAtStart) -> Corrections {
        let dh = self.ins.h_m - self.height_reference(truth.h_m);
        let mut accel_n = Vector3::new(0.0, 0.0, -self.damping.k2 * dh);
        if self.damping.enabled {
            let r = self.velocity_reference(&truth.v_eb_n);
            accel_n.x = -self.damping.k_h * (self.ins.v_eb_n.x - r[0]);
            accel_n.y = -self.damping.k_h * (self.ins.v_eb_n.y - r[1]);
        }
        Corrections {
            accel_n,
            h_rate_mps: -self.damping.k1 * dh,
        }
    }

    #[inline]
    fn height_reference(&mut self, truth_h_m: f64) -> f64 {
        let sigma = self.cfg.damping.height_noise_m;
        if sigma > 0.0 {
            truth_h_m + sigma * self.height_rng.normal()
        } else {
            truth_h_m
        }
    }

    #[inline]
    fn velocity_reference(&mut self, truth_v: &Vector3<f64>) -> [f64; 2] {
        if let Some(r) = self.external_ref {
            return r;
        }
        let log = &self.cfg.damping.log;
        let s = 1.0 + log.scale_factor_ppm * PPM;
        let mut r = [
            truth_v.x * s + log.bias_east_mps,
            truth_v.y * s + log.bias_north_mps,
        ];
        if log.noise_mps > 0.0 {
            r[0] += log.noise_mps * self.log_rng.normal();
            r[1] += log.noise_mps * self.log_rng.normal();
        }
        r
    }

    fn scheduled_fix(&mut self) -> Result<()> {
        let sigma = self.cfg.reset.fix_noise_m;
        let (n_m, e_m) = if sigma > 0.0 {
            (sigma * self.fix_rng.normal(), sigma * self.fix_rng.normal())
        } else {
            (0.0, 0.0)
        };
        let c = self.truth.lat_rad.cos();
        let crate::earth::Radii { r_m: rm, r_n: rn } = crate::earth::radii(self.truth.lat_rad);
        let fix = Fix {
            lat_rad: self.truth.lat_rad + n_m / (rm + self.truth.h_m),
            lon_rad: self.truth.lon_rad + e_m / ((rn + self.truth.h_m) * c),
        };
        let t = self.time_s();
        // The scheduled times are validated at construction, but an external
        // fix in between (apply_fix) can pair with a scheduled one into a TPR
        // interval the reset rejects: that is the caller's error, reported.
        self.apply_reset(&fix, t).map_err(|e| match e {
            Error::InvalidInput { reason, .. } => Error::input(
                "reset.fix_times_h",
                format!("scheduled fix at t = {t} s: {reason}"),
            ),
            e => e,
        })
    }

    /// Applies an external position fix at the current time.
    pub fn apply_fix(&mut self, lat_rad: f64, lon_rad: f64) -> Result<()> {
        let t = self.time_s();
        self.apply_reset(&Fix { lat_rad, lon_rad }, t)
    }

    /// A reset moves the INS state: the mid-interval Earth terms restart from
    /// the new state instead of extrapolating across the jump.
    fn apply_reset(&mut self, fix: &Fix, t_s: f64) -> Result<()> {
        let r = self.reset.apply(&mut self.ins, fix, t_s);
        self.ins_prev.restart_earth();
        r
    }

    /// Sets (Some) or clears (None) an external horizontal damping reference
    /// velocity [east, north] (m/s).
    pub fn set_reference_velocity(&mut self, v: Option<[f64; 2]>) -> Result<()> {
        if let Some(r) = v {
            crate::error::finite("ref.v_east", r[0])?;
            crate::error::finite("ref.v_north", r[1])?;
        }
        self.external_ref = v;
        Ok(())
    }

    fn check_finite(&self) -> Result<()> {
        let k = &self.ins;
        let ok = k.lat_rad.is_finite()
            && k.lon_rad.is_finite()
            && k.h_m.is_finite()
            && k.v_eb_n.iter().all(|x| x.is_finite())
            && k.q_s_n.coords.iter().all(|x| x.is_finite());
        if ok {
            Ok(())
        } else {
            Err(Error::NonFinite {
                what: "INS state".into(),
                at_tick: self.tick,
            })
        }
    }

    /// True gimbal angles at the current tick.
    pub fn gimbals(&self) -> GimbalAngles {
        self.gimbals
    }
    /// Encoder readings at the current tick.
    pub fn gimbals_measured(&self) -> GimbalAngles {
        self.turntable.measured(&self.gimbals, self.tick)
    }
    pub fn turntable(&self) -> &Turntable {
        &self.turntable
    }
    pub fn reset_state(&self) -> &ResetState {
        &self.reset
    }
    pub fn imu_errors(&self) -> &ImuErrors {
        &self.imu
    }
    /// Mean measured angular rate and specific force over the last advance (s frame).
    pub fn imu_means(&self) -> (Vector3<f64>, Vector3<f64>) {
        (self.mean_gyro, self.mean_accel)
    }
    /// The INS kinematic state (sensor-frame attitude).
    pub fn ins_kinematics(&self) -> &Kinematics {
        &self.ins
    }
    /// The internal truth kinematic state (sensor-frame attitude).
    pub fn truth_kinematics(&self) -> &Kinematics {
        &self.truth
    }

    /// The navigation solution.
    pub fn nav(&self) -> NavSolution {
        let m = self.gimbals_measured();
        NavSolution {
            lat_rad: self.ins.lat_rad,
            lon_rad: crate::attitude::wrap_pi(self.ins.lon_rad),
            h_m: self.ins.h_m,
            v_eb_n: self.ins.v_eb_n,
            euler: vehicle_euler(&self.ins.q_s_n, m.inner_rad, m.outer_rad),
        }
    }

    /// Every error output against the internal truth.
    pub fn errors(&self) -> NavErrors {
        self.errors_given_nav(&self.nav())
    }

    /// [`errors`](Self::errors) for `nav` = [`nav`](Self::nav)`()` already at hand.
    pub fn errors_given_nav(&self, nav: &NavSolution) -> NavErrors {
        let ins_att = nav.euler;
        let mut truth_att = crate::attitude::euler_from_q_b_n(&self.truth_att.q_b_n);
        truth_att.heading_rad = truth_att.heading_rad.rem_euclid(std::f64::consts::TAU);
        nav_errors(&self.ins, &self.truth, &ins_att, &truth_att)
    }

    /// Serializes the whole simulator (versioned bytes).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(4096);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        // Serializing plain data into a Vec cannot fail.
        bincode::serialize_into(&mut out, self).expect("bincode into Vec");
        out
    }

    /// Restores a simulator from [`to_bytes`](Self::to_bytes) output. The
    /// bytes are validated like a new configuration: the header, no trailing
    /// bytes, at most [`MAX_STATE_BYTES`](crate::limits::MAX_STATE_BYTES), and
    /// then [`check_state`](Self::check_state).
    pub fn from_bytes(bytes: &[u8]) -> Result<Self> {
        if bytes.len() < 12 || &bytes[..8] != STATE_MAGIC {
            return Err(Error::State {
                reason: "not drins state bytes (bad magic)".into(),
            });
        }
        let v = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
        if v != STATE_VERSION {
            return Err(Error::State {
                reason: format!("state version {v}, this build reads {STATE_VERSION}"),
            });
        }
        let sim: Simulator = decode_state(&bytes[12..])?;
        sim.check_state()?;
        Ok(sim)
    }

    /// Checks a simulator that did not come from [`new`](Self::new) (decoded
    /// state bytes): the configuration validates, everything derived from it
    /// (tick length, turntable schedule, sensor model, loop gains, fix ticks)
    /// is what the configuration gives, and every evolving number is finite
    /// and in range. A state that passes runs like a freshly built one: no
    /// zero or denormal tick length, no tick count that overflows, no fix that
    /// can never fire.
    pub fn check_state(&self) -> Result<()> {
        let bad = |reason: String| Err(Error::State { reason });
        self.cfg.validate().map_err(|e| Error::State {
            reason: format!("configuration: {e}"),
        })?;
        let dt = 1.0 / self.cfg.imu_rate_hz;
        if self.dt_s.to_bits() != dt.to_bits() {
            return bad(format!(
                "IMU period dt_s = {:e} s does not match imu_rate_hz = {} Hz (expected {dt:e} s)",
                self.dt_s, self.cfg.imu_rate_hz
            ));
        }
        if !(self.t0_s.is_finite() && self.t0_s.abs() <= crate::limits::MAX_ABS_TIME_S) {
            return bad(format!(
                "start time t0_s = {} s is not finite or beyond ±{:e} s",
                self.t0_s,
                crate::limits::MAX_ABS_TIME_S
            ));
        }
        let max_tick = (2.0 * crate::limits::MAX_ABS_TIME_S / self.dt_s) as u64;
        if self.tick > max_tick || !self.time_s().is_finite() {
            return bad(format!(
                "tick count {} is beyond {max_tick} (time {} s)",
                self.tick,
                self.time_s()
            ));
        }
        let same = |a: &dyn ErasedSer, b: &dyn ErasedSer| a.bytes() == b.bytes();
        let tt = Turntable::new(&self.cfg.turntable, self.cfg.seed)?;
        if !same(&tt, &self.turntable) {
            return bad("turntable schedule does not match its configuration".into());
        }
        if !self.imu.same_model(&ImuErrors::new(
            &self.cfg.gyro,
            &self.cfg.accel,
            dt,
            self.cfg.seed,
        )?) {
            return bad("IMU error model does not match its configuration and seed".into());
        }
        let d = &self.damping;
        let tau = self.cfg.damping.vertical_time_constant_s;
        if d.enabled != self.cfg.damping.enabled
            || d.k1.to_bits() != (2.0 / tau).to_bits()
            || !(d.k2.is_finite() && d.k2 > 0.0 && d.k_h.is_finite() && d.k_h >= 0.0)
        {
            return bad(format!(
                "damping gains {d:?} do not match the configuration"
            ));
        }
        if self.fix_ticks != fix_ticks(&self.cfg, dt) || self.next_fix > self.fix_ticks.len() {
            return bad(format!(
                "scheduled fix ticks {:?} (next {}) do not match reset.fix_times_h",
                self.fix_ticks, self.next_fix
            ));
        }
        if self.next_fix > 0 && self.fix_ticks[self.next_fix - 1] > self.tick
            || self.next_fix < self.fix_ticks.len() && self.fix_ticks[self.next_fix] <= self.tick
        {
            return bad(format!(
                "next scheduled fix {} is inconsistent with tick {}",
                self.next_fix, self.tick
            ));
        }
        for (what, k) in [("internal truth", &self.truth), ("INS", &self.ins)] {
            let ok = [k.lat_rad, k.lon_rad, k.h_m]
                .iter()
                .chain(k.v_eb_n.iter())
                .chain(k.q_s_n.coords.iter())
                .all(|x| x.is_finite())
                && (k.q_s_n.coords.norm() - 1.0).abs() < 1e-6
                && k.lat_rad.abs() < std::f64::consts::FRAC_PI_2;
            if !ok {
                return bad(format!("{what} state is not finite or not normalized"));
            }
        }
        let ta = &self.truth_att;
        if ![ta.euler.roll_rad, ta.euler.pitch_rad, ta.euler.heading_rad]
            .iter()
            .chain(ta.euler_rate_rad_s.iter())
            .chain(ta.q_b_n.coords.iter())
            .chain(self.truth_prev.values())
            .chain(self.ins_prev.values())
            .chain(self.q_s_b.coords.iter())
            .chain(
                [
                    self.gimbals.inner_rad,
                    self.gimbals.outer_rad,
                    self.tracking_error_m,
                ]
                .iter(),
            )
            .chain(self.sum_gyro.iter().chain(self.sum_accel.iter()))
            .chain(self.mean_gyro.iter().chain(self.mean_accel.iter()))
            .all(|x| x.is_finite())
        {
            return bad("internal truth attitude, increments or means are not finite".into());
        }
        let n = crate::mechanization::earth_interval_ticks(dt);
        for (what, p) in [("truth", &self.truth_prev), ("INS", &self.ins_prev)] {
            if p.earth_interval_ticks != n || p.earth_ticks_left >= n {
                return bad(format!(
                    "{what} Earth interval: {} ticks with {} left, expected {n} ticks at {} Hz and fewer left",
                    p.earth_interval_ticks, p.earth_ticks_left, self.cfg.imu_rate_hz
                ));
            }
        }
        if let Some(r) = self.external_ref {
            if !(r[0].is_finite() && r[1].is_finite()) {
                return bad(format!("external reference velocity {r:?} is not finite"));
            }
        }
        if let Some(seg) = &self.segment {
            let now = self.time_s();
            if !(seg.t_start_s.is_finite()
                && seg.t_end_s.is_finite()
                && seg.t_end_s > seg.t_start_s
                && seg.t_start_s <= now + TICK_SNAP * self.dt_s
                && seg.target.t_s == seg.t_end_s)
            {
                return bad(format!(
                    "truth segment [{}, {}] s is inconsistent with the time {now} s",
                    seg.t_start_s, seg.t_end_s
                ));
            }
            seg.target.validate().map_err(|e| Error::State {
                reason: format!("truth segment target: {e}"),
            })?;
            let (v, e, r) = seg.eval(seg.t_end_s);
            if !(v.iter().chain(r.iter()).all(|x| x.is_finite())
                && [e.roll_rad, e.pitch_rad, e.heading_rad]
                    .iter()
                    .all(|x| x.is_finite()))
            {
                return bad("truth segment coefficients are not finite".into());
            }
        }
        self.reset.check_state(&self.cfg.reset)
    }
}

/// The scheduled fix ticks of a configuration (each at least tick 1).
fn fix_ticks(cfg: &SimConfig, dt_s: f64) -> Vec<u64> {
    cfg.reset
        .fix_times_h
        .iter()
        .map(|t| ((t * HOUR_S / dt_s).round() as u64).max(1))
        .collect()
}

/// Serialized bytes of a value, for comparing derived parts of a state.
trait ErasedSer {
    fn bytes(&self) -> Vec<u8>;
}
impl<T: Serialize> ErasedSer for T {
    fn bytes(&self) -> Vec<u8> {
        bincode::serialize(self).unwrap_or_default()
    }
}

/// Decodes bincode state with the encoding of [`bincode::serialize`]
/// (fixed-width integers, little-endian), rejecting trailing bytes and sizes
/// above [`MAX_STATE_BYTES`](crate::limits::MAX_STATE_BYTES).
pub fn decode_state<T: serde::de::DeserializeOwned>(bytes: &[u8]) -> Result<T> {
    use bincode::Options;
    if bytes.len() as u64 > crate::limits::MAX_STATE_BYTES {
        return Err(Error::State {
            reason: format!(
                "{} bytes is more than the {} a state can hold",
                bytes.len(),
                crate::limits::MAX_STATE_BYTES
            ),
        });
    }
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .with_limit(crate::limits::MAX_STATE_BYTES)
        .reject_trailing_bytes()
        .deserialize(bytes)
        .map_err(|e| {
            let m = e.to_string();
            Error::State {
                reason: if m.contains("bytes remaining") {
                    "trailing bytes after the end of the state".into()
                } else {
                    m
                },
            }
        })
}

#[cfg(test)]
mod noise_tests;
