//! How the truth inputs behave from one communication point to the next,
//! checked on the truth sample the core receives (so the same for every
//! input frame): the signs of inputs that are not connected, or connected to
//! a vehicle that steps more slowly than the INS. Each is a warning once per
//! episode (fmi2Warning with one log line, `status` = 1); none changes a
//! result.
//!
//! - **Position held** (the position inputs are not connected?): the
//!   position inputs have not changed for at least [`STILL_MIN_S`] while the
//!   velocity inputs imply at least [`STILL_TRAVEL_M`] of travel over that
//!   time. Ends when the position inputs change.
//! - **Velocity held** (the velocity inputs are not connected?): the velocity
//!   inputs have not changed for at least [`STILL_MIN_S`] while the position
//!   inputs moved at least [`STILL_TRAVEL_M`] away from where that velocity
//!   takes them (the position inputs changed meanwhile: both unchanged is
//!   the warning above). Ends when the velocity inputs change.
//! - **Inputs held while the INS steps faster**: for the second time, all
//!   nine truth inputs are the same as at the previous communication point,
//!   which had new ones, while the vehicle moves (ground speed above
//!   [`HELD_SPEED_MPS`]). That is the pattern of a vehicle FMU stepped more
//!   slowly than the INS (libcosim holds its outputs to the end of its step,
//!   ecos hands them over at the first fast step). Ends after two
//!   consecutive communication points with new inputs.

use drins::earth::radii;
use drins::truth::TruthSample;
use serde::{Deserialize, Serialize};

/// How long an input group must stay unchanged before it is suspect (s).
pub const STILL_MIN_S: f64 = 30.0;
/// How far the other group must say the vehicle went meanwhile (m).
pub const STILL_TRAVEL_M: f64 = 100.0;
/// Ground speed above which unchanged inputs mean held inputs (m/s).
pub const HELD_SPEED_MPS: f64 = 0.01;

/// What the watch keeps between communication points (part of the FMU state).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputWatch {
    /// The communication point and the inputs (latitude, longitude rad,
    /// height m, ENU velocity m/s, roll, pitch, heading rad) last seen.
    t_s: f64,
    last: [f64; 9],
    /// Time the position inputs have been unchanged, and the displacement
    /// (ENU, m) the velocity inputs imply over it.
    pos_still_s: f64,
    pos_travel_m: [f64; 3],
    /// Time the velocity inputs have been unchanged, and how far (ENU, m)
    /// the position inputs moved from where that velocity takes them.
    vel_still_s: f64,
    vel_miss_m: [f64; 3],
    /// The inputs were new at the last communication point.
    changed: bool,
    /// Times the inputs were held after new ones in the current episode.
    holds: u32,
    pos_episode: bool,
    vel_episode: bool,
    held_episode: bool,
}

fn values(s: &TruthSample) -> [f64; 9] {
    let [ve, vn, vu] = s.v_eb_n;
    let e = s.euler;
    [
        s.lat_rad,
        s.lon_rad,
        s.h_m,
        ve,
        vn,
        vu,
        e.roll_rad,
        e.pitch_rad,
        e.heading_rad,
    ]
}

fn same(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

fn norm(v: &[f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

impl InputWatch {
    /// The watch of an instance initialized at `t0_s`: the first
    /// communication point (at `t0_s`, where nothing has elapsed) takes the
    /// inputs.
    pub fn new(t0_s: f64) -> Self {
        InputWatch {
            t_s: t0_s,
            ..Default::default()
        }
    }

    /// The inputs `s` at the communication point `s.t_s`: the warnings of
    /// the episodes that start there.
    pub fn observe(&mut self, s: &TruthSample) -> Vec<String> {
        let now = values(s);
        let dt = s.t_s - self.t_s;
        let mut warn = Vec::new();
        if dt.is_nan() || dt <= 0.0 {
            // The first step at the start time, or a repeated point: nothing elapsed.
            self.last = now;
            return warn;
        }
        let prev = self.last;
        let pos_same = same(&now[..3], &prev[..3]);
        let vel_same = same(&now[3..6], &prev[3..6]);
        let all_same = pos_same && vel_same && same(&now[6..], &prev[6..]);
        // Displacement of the position inputs over the step (ENU, m) and the
        // one their velocity inputs imply (trapezoid).
        let r = radii(prev[0]);
        let moved = [
            (now[1] - prev[1]) * (r.r_n + prev[2]) * prev[0].cos(),
            (now[0] - prev[0]) * (r.r_m + prev[2]),
            now[2] - prev[2],
        ];
        let implied: [f64; 3] = std::array::from_fn(|k| 0.5 * (now[3 + k] + prev[3 + k]) * dt);
        if pos_same {
            self.pos_still_s += dt;
            for (t, d) in self.pos_travel_m.iter_mut().zip(implied) {
                *t += d;
            }
        } else {
            self.pos_still_s = 0.0;
            self.pos_travel_m = [0.0; 3];
        }
        if vel_same {
            self.vel_still_s += dt;
            for (m, (p, v)) in self.vel_miss_m.iter_mut().zip(moved.iter().zip(implied)) {
                *m += p - v;
            }
        } else {
            self.vel_still_s = 0.0;
            self.vel_miss_m = [0.0; 3];
        }
        let t = s.t_s;
        let travel = norm(&self.pos_travel_m);
        let on = self.pos_still_s >= STILL_MIN_S && travel >= STILL_TRAVEL_M;
        if on && !self.pos_episode {
            warn.push(format!(
                "the position inputs have not changed for {:.1} s while the velocity inputs imply {travel:.1} m of travel (warning after {STILL_MIN_S} s and {STILL_TRAVEL_M} m): are the position inputs connected?",
                self.pos_still_s
            ));
        }
        self.pos_episode = on;
        let miss = norm(&self.vel_miss_m);
        // Both groups unchanged (nothing connected) is the position's warning.
        let on = self.vel_still_s >= STILL_MIN_S
            && miss >= STILL_TRAVEL_M
            && self.pos_still_s < self.vel_still_s;
        if on && !self.vel_episode {
            warn.push(format!(
                "the velocity inputs have not changed for {:.1} s while the position inputs moved {miss:.1} m away from where that velocity takes them (warning after {STILL_MIN_S} s and {STILL_TRAVEL_M} m): are the velocity inputs connected?",
                self.vel_still_s
            ));
        }
        self.vel_episode = on;
        let speed = now[3].hypot(now[4]);
        if all_same && self.changed && speed > HELD_SPEED_MPS {
            self.holds += 1;
            if self.holds == 2 && !self.held_episode {
                self.held_episode = true;
                warn.push(format!(
                    "the truth inputs at t = {t} s are those of t = {} s while the vehicle moves at {speed:.2} m/s, the second time after new inputs: the vehicle's outputs are held while the INS steps faster; give both FMUs one communication step",
                    self.t_s
                ));
            }
        }
        if !all_same && self.changed {
            self.holds = 0;
            self.held_episode = false;
        }
        self.changed = !all_same;
        self.t_s = t;
        self.last = now;
        warn
    }

    /// Checks a decoded watch: finite figures, non-negative times.
    pub fn check(&self) -> Result<(), String> {
        let finite = std::iter::once(self.t_s)
            .chain(self.last)
            .chain(self.pos_travel_m)
            .chain(self.vel_miss_m)
            .chain([self.pos_still_s, self.vel_still_s])
            .all(f64::is_finite);
        if !finite || self.pos_still_s < 0.0 || self.vel_still_s < 0.0 {
            return Err("input watch figures expected finite (times >= 0)".into());
        }
        Ok(())
    }
}
