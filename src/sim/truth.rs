//! The truth half of the simulator ([`Truth`]): the internal truth, the
//! turntable's gimbals and the ideal IMU, stepped one tick at a time. It does
//! not depend on the seed; each step gives the [`TruthTick`] that every INS
//! half running on this truth needs (ARCHITECTURE.md "The path of one IMU tick").

use crate::attitude::{q_b_n_from_euler_memo, q_s_b_from_gimbals, Euler, SinCosMemo};
use crate::earth::LatMemo;
use crate::error::{Error, Result};
use crate::mechanization::{invert, Increments, Kinematics};
use crate::truth::frames::Anchor;
use crate::truth::{tracking_error_with_rates, Segment, TruthSample, TruthState};
use crate::turntable::{GimbalAngles, Turntable};
use nalgebra::{UnitQuaternion, Vector3};

/// Tolerance when mapping a communication time onto IMU ticks, as a fraction
/// of a tick: a master that sums 0.1 s steps lands within ~1e-12 s of the tick
/// boundary; 1e-6 of a 5 ms tick (5 ns) absorbs that without ever skipping a
/// real tick.
pub(crate) const TICK_SNAP: f64 = 1e-6;

/// How long before the end of a dwell the gimbal angles are evaluated again
/// (s): far more than the rounding of the schedule's times (≈ 1e-10 s at
/// 133 h), far less than a tick, so every tick that could see another step
/// of the schedule takes the full evaluation.
const DWELL_MARGIN_S: f64 = 1e-6;

/// What the INS half of a tick takes from its truth half: the truth height
/// and velocity at the start of the tick (k−1, the damping references) and
/// the ideal increments over it (s frame).
#[derive(Debug, Clone, Copy)]
pub(crate) struct TruthTick {
    pub h_m: f64,
    pub v_eb_n: Vector3<f64>,
    pub dtheta: Vector3<f64>,
    pub dv: Vector3<f64>,
}

/// What evolves in the truth half, at the current tick: the whole of it is
/// saved with a state and handed from the thread that runs the truth ahead.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TruthNow {
    /// IMU ticks run.
    pub tick: u64,
    /// The internal truth toward the latest target sample.
    pub segment: Option<Segment>,
    /// Position, velocity and C_s^n.
    pub kin: Kinematics,
    /// The previous tick's increments and Earth terms of the ideal IMU.
    pub prev: Increments,
    /// Vehicle attitude (heading unwrapped), its rates, and C_b^n.
    pub euler: Euler,
    pub euler_rate_rad_s: [f64; 3],
    pub q_b_n: UnitQuaternion<f64>,
    /// True gimbal angles (their `position` is the schedule's search hint).
    pub gimbals: GimbalAngles,
    /// C_s^b of `gimbals` (a function of them: not saved).
    pub q_s_b: UnitQuaternion<f64>,
    /// The local and geodetic coordinates of the latest target sample: the
    /// map of the local frame follows the truth samples
    /// ([`crate::truth::frames`]).
    pub anchor: Anchor,
}

/// The memos of the truth half: sin/cos of the half Euler angles, the
/// latitude terms, and the dwell in progress. Not state: any contents give
/// the same numbers.
#[derive(Debug, Clone, Copy, Default)]
struct Memo {
    euler: [SinCosMemo; 3],
    lat: LatMemo,
    /// Time (since the start) up to which the gimbals stand still at their
    /// last angles: a margin before the end of the dwell in progress, 0 while
    /// they turn (ticks are at t > 0, so 0 means "evaluate").
    dwell_end_s: f64,
}

/// The truth half: the turntable schedule and the time axis (from the
/// configuration and the start sample) and what evolves ([`TruthNow`]).
#[derive(Debug, Clone)]
pub(crate) struct Truth {
    turntable: Turntable,
    dt_s: f64,
    t0_s: f64,
    pub(crate) now: TruthNow,
    memo: Memo,
}

impl Truth {
    /// The truth at `initial` (checked by the caller), the gimbals at their
    /// start angles, the local frame's map at `anchor`.
    pub(crate) fn new(
        turntable: Turntable,
        dt_s: f64,
        initial: &TruthSample,
        anchor: Anchor,
    ) -> Self {
        let att = TruthState::from_sample(initial);
        let gimbals = turntable.angles(0.0);
        let q_s_b = q_s_b_from_gimbals(gimbals.inner_rad, gimbals.outer_rad);
        let kin = Kinematics {
            lat_rad: initial.lat_rad,
            lon_rad: initial.lon_rad,
            h_m: initial.h_m,
            v_eb_n: Vector3::from(initial.v_eb_n),
            q_s_n: att.q_b_n * q_s_b,
        };
        Truth {
            turntable,
            dt_s,
            t0_s: initial.t_s,
            now: TruthNow {
                tick: 0,
                segment: None,
                kin,
                prev: Increments::new(dt_s),
                euler: att.euler,
                euler_rate_rad_s: att.euler_rate_rad_s,
                q_b_n: att.q_b_n,
                gimbals,
                q_s_b,
                anchor,
            },
            memo: Memo::default(),
        }
    }

    #[inline]
    pub(crate) fn tick(&self) -> u64 {
        self.now.tick
    }
    pub(crate) fn dt_s(&self) -> f64 {
        self.dt_s
    }
    /// Time of the current tick: t0 + k·Δt (s).
    #[inline]
    pub(crate) fn time_s(&self) -> f64 {
        self.t0_s + self.now.tick as f64 * self.dt_s
    }

    /// Takes the state reached by another copy of this truth (the thread
    /// that runs it ahead): C_s^b comes with it, the memos start afresh.
    #[inline]
    pub(crate) fn adopt(&mut self, now: &TruthNow) {
        self.now = *now;
        self.memo.dwell_end_s = 0.0;
    }

    /// The internal truth at the current tick.
    pub(crate) fn state(&self) -> TruthState {
        let k = &self.now.kin;
        TruthState {
            lat_rad: k.lat_rad,
            lon_rad: k.lon_rad,
            h_m: k.h_m,
            v_eb_n: k.v_eb_n,
            euler: self.now.euler,
            euler_rate_rad_s: self.now.euler_rate_rad_s,
            q_b_n: self.now.q_b_n,
        }
    }

    /// Distance (m) from the internal truth now to `target`, moved along its
    /// velocity (`rates`: its geodetic rates) to the current time.
    pub(crate) fn tracking_error(&self, target: &TruthSample, rates: (f64, f64)) -> f64 {
        tracking_error_with_rates(&self.state(), self.time_s(), target, rates)
    }

    /// A new C¹ segment from the current state toward `target` (`rates`: its
    /// geodetic rates); a target at the current time leaves the segment as
    /// is. The local frame's anchor moves to the target.
    #[inline]
    pub(crate) fn set_target(&mut self, target: &TruthSample, rates: (f64, f64)) -> Result<()> {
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
            let state = self.state();
            self.now.segment = Some(Segment::build(t_now, &state, target, rates));
        }
        self.now.anchor = self
            .now
            .anchor
            .follow(target.lat_rad, target.lon_rad, target.h_m);
        Ok(())
    }

    /// The number of ticks with t_k ≤ `t_s` still to run.
    pub(crate) fn ticks_until(&self, t_s: f64) -> Result<u64> {
        crate::error::finite("time", t_s)?;
        let end_tick = (((t_s - self.t0_s) / self.dt_s) + TICK_SNAP)
            .floor()
            .max(self.now.tick as f64);
        Ok((end_tick as u64).saturating_sub(self.now.tick))
    }

    /// The tick `n` ticks on, checked: at most
    /// [`MAX_TICKS_PER_CALL`](crate::limits::MAX_TICKS_PER_CALL) ticks, its
    /// time within [`MAX_ABS_TIME_S`](crate::limits::MAX_ABS_TIME_S), and
    /// not past the current segment (the truth beyond it is unknown).
    pub(crate) fn end_of_run(&self, n: u64) -> Result<u64> {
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
        let end = self.now.tick + n; // no overflow: tick is bounded by the check above and in new/restore
        let t_end = self.t0_s + end as f64 * self.dt_s;
        if t_end.abs() > crate::limits::MAX_ABS_TIME_S {
            return Err(Error::input(
                "time",
                format!(
                    "cannot run to t = {} s: the simulator time is limited to ±{:e} s",
                    crate::error::Num(t_end),
                    crate::limits::MAX_ABS_TIME_S
                ),
            ));
        }
        match &self.now.segment {
            Some(seg) if t_end <= seg.t_end_s + TICK_SNAP * self.dt_s => Ok(end),
            Some(seg) => Err(Error::Sequence {
                reason: format!("cannot run to t = {t_end} s: the truth is known only up to {} s (feed a later sample)", seg.t_end_s),
            }),
            None => Err(Error::Sequence { reason: "no truth sample after the current time has been given".into() }),
        }
    }

    /// Appends the ticks up to `stop` to `out`.
    #[inline]
    pub(crate) fn fill(&mut self, stop: u64, out: &mut Vec<TruthTick>) {
        while self.now.tick < stop {
            out.push(self.step());
        }
    }

    /// Tick k = tick + 1: the internal truth and the gimbals move to t_k,
    /// and the ideal IMU gives the increments that take the truth there.
    #[inline(always)]
    pub(crate) fn step(&mut self) -> TruthTick {
        let now = &mut self.now;
        let (h_m, v_start) = (now.kin.h_m, now.kin.v_eb_n);
        let t_rel = (now.tick + 1) as f64 * self.dt_s;
        let seg = now
            .segment
            .as_ref()
            .expect("end_of_run checks the segment before stepping");
        let (v, euler, rates) = seg.eval(self.t0_s + t_rel);
        let q_b_n = q_b_n_from_euler_memo(&euler, &mut self.memo.euler);
        // Most ticks are in a dwell, where the gimbal angles (and C_s^b) stand
        // still: until a margin before the dwell ends they are the last ones.
        let g = if t_rel < self.memo.dwell_end_s {
            now.gimbals
        } else {
            let (g, dwell_end) = self
                .turntable
                .angles_and_dwell_end(t_rel, now.gimbals.position);
            self.memo.dwell_end_s = dwell_end.map_or(0.0, |end| end - DWELL_MARGIN_S);
            if g.inner_rad != now.gimbals.inner_rad || g.outer_rad != now.gimbals.outer_rad {
                now.q_s_b = q_s_b_from_gimbals(g.inner_rad, g.outer_rad);
            }
            g
        };
        let q_s_n = q_b_n * now.q_s_b;
        let (dtheta, dv) = invert(
            &mut now.kin,
            &mut now.prev,
            &v,
            &q_s_n,
            self.dt_s,
            &mut self.memo.lat,
        );
        now.euler = euler;
        now.euler_rate_rad_s = rates;
        now.q_b_n = q_b_n;
        now.gimbals = g;
        now.tick += 1;
        TruthTick {
            h_m,
            v_eb_n: v_start,
            dtheta,
            dv,
        }
    }
}
