//! Truth orchestration: drives a [`Simulator`] from a [`TruthSource`] at the
//! communication points t_i = i·Δt_comm (the last one clipped to the run's
//! end), exactly as the native runner does. The runner and the C API's
//! `drins_sim_step_source` both use it, so they cannot drift apart.
//!
//! The stepper counts communication points as integers (never derives them
//! from the simulator time), so a communication step that is not a whole
//! number of IMU ticks always makes progress, and a call may stop between
//! two points and continue toward the same target later. It is serializable:
//! saved with the simulator, a restore at or between communication points
//! continues bit-identically.

use crate::error::{Error, Num, Result};
use crate::limits;
use crate::sim::Simulator;
use crate::truth::source::TruthSource;
use serde::{Deserialize, Serialize};

/// Where a simulator stands relative to the communication points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Cursor {
    /// Index of the last communication point whose ticks have all run.
    reached: u64,
    /// True if the simulator's segment targets point `reached + 1`.
    targeting: bool,
}

/// Why `sim` cannot be driven by `source` from where it stands, if it
/// cannot: its internal truth is more than `plausibility.jump_max_m` from
/// the source at the simulator's time (a state saved with another truth
/// source, or a simulator that external truth took elsewhere). Driving it
/// on would move the internal truth the whole distance in one step (11 000
/// km in 1 s). A source that cannot be sampled there is not checked here
/// (sampling it fails by name when the simulator steps).
pub fn source_mismatch(sim: &Simulator, source: &TruthSource) -> Option<String> {
    use crate::units::DEG;
    let t = sim.time_s();
    let sample = source.try_sample(t).ok()?;
    let d = sim.tracking_error_to(&sample);
    let max = sim.config().plausibility.jump_max_m;
    if d <= max {
        return None;
    }
    let k = sim.truth_kinematics();
    Some(format!(
        "at t = {} s the internal truth is at ({:.4}, {:.4}) deg, {} m from the handle's truth source there ({:.4}, {:.4}) deg: more than plausibility.jump_max_m = {} m (a state saved with another truth source, or external truth fed elsewhere?)",
        Num(t),
        k.lat_rad / DEG,
        k.lon_rad / DEG,
        Num(d.round()),
        sample.lat_rad / DEG,
        sample.lon_rad / DEG,
        Num(max)
    ))
}

/// The communication-point clock of a run. Its saved form is its
/// configuration (step, end) and its position; restoring is
/// [`new`](Self::new) of that configuration with the position.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Saved")]
pub struct SourceStepper {
    comm_step_s: f64,
    /// End of the run (s): the last point is clipped to it. None: open-ended.
    end_s: Option<f64>,
    /// None until synchronized with a simulator (new handle, after external
    /// truth was fed, after restoring plain simulator bytes).
    cursor: Option<Cursor>,
}

/// The fields of a saved [`SourceStepper`], in its order.
#[derive(Deserialize)]
struct Saved {
    comm_step_s: f64,
    end_s: Option<f64>,
    cursor: Option<Cursor>,
}

impl TryFrom<Saved> for SourceStepper {
    type Error = Error;
    fn try_from(s: Saved) -> Result<Self> {
        Ok(SourceStepper {
            cursor: s.cursor,
            ..SourceStepper::new(s.comm_step_s, s.end_s)?
        })
    }
}

impl SourceStepper {
    /// A stepper for points every `comm_step_s` seconds, up to `end_s` if
    /// given. The simulator it drives must start at t = 0.
    pub fn new(comm_step_s: f64, end_s: Option<f64>) -> Result<Self> {
        if !(comm_step_s.is_finite() && comm_step_s >= limits::MIN_COMM_STEP_S) {
            return Err(Error::config(
                "run.comm_step_s",
                format!(
                    "must be >= {} s, got {comm_step_s}",
                    limits::MIN_COMM_STEP_S
                ),
            ));
        }
        if let Some(e) = end_s {
            if !(e.is_finite() && e > 0.0) {
                return Err(Error::config(
                    "run.duration_h",
                    format!("end time must be positive, got {e} s"),
                ));
            }
        }
        Ok(SourceStepper {
            comm_step_s,
            end_s,
            cursor: Some(Cursor {
                reached: 0,
                targeting: false,
            }),
        })
    }

    pub fn comm_step_s(&self) -> f64 {
        self.comm_step_s
    }

    /// Number of communication points of a bounded run: ⌈end/Δt⌉ (a last
    /// partial step is kept, never dropped or stretched).
    pub fn points(&self) -> Option<u64> {
        self.end_s.map(|e| {
            let n = e / self.comm_step_s;
            // 1e-9 of a step absorbs the rounding of end/Δt for whole multiples.
            ((n - 1e-9 * n.max(1.0)).ceil() as u64).max(1)
        })
    }

    /// Time of communication point `i`.
    pub fn point_time_s(&self, i: u64) -> f64 {
        let t = i as f64 * self.comm_step_s;
        match (self.end_s, self.points()) {
            (Some(e), Some(n)) if i >= n => e,
            _ => t,
        }
    }

    /// Index of the last communication point fully reached, if synchronized.
    pub fn reached(&self) -> Option<u64> {
        self.cursor.map(|c| c.reached)
    }

    /// Forgets the position: the next call resynchronizes from the
    /// simulator's time (after external truth was fed to the simulator).
    pub fn detach(&mut self) {
        self.cursor = None;
    }

    /// Synchronizes with a simulator driven by something else: the last point
    /// at or before its time counts as reached; its internal truth must be
    /// where `source` is ([`source_mismatch`]).
    fn sync(&mut self, sim: &Simulator, source: &TruthSource) -> Result<Cursor> {
        if let Some(c) = self.cursor {
            return Ok(c);
        }
        if let Some(m) = source_mismatch(sim, source) {
            return Err(Error::input("truth source", m));
        }
        let now = sim.time_s();
        if now < 0.0 {
            return Err(Error::Sequence {
                reason: format!(
                    "the simulator time {now} s is before the scenario's first communication point (0 s)"
                ),
            });
        }
        let mut i = (now / self.comm_step_s).floor() as u64;
        while i > 0 && self.point_time_s(i) > now {
            i -= 1;
        }
        while self.point_time_s(i + 1) <= now {
            i += 1;
        }
        let c = Cursor {
            reached: i,
            targeting: false,
        };
        self.cursor = Some(c);
        Ok(c)
    }

    /// Runs to the next communication point (all its ticks). Returns false,
    /// doing nothing, at the end of a bounded run.
    pub fn step_point(&mut self, sim: &mut Simulator, source: &TruthSource) -> Result<bool> {
        let c = self.sync(sim, source)?;
        let i = c.reached + 1;
        if self.points().is_some_and(|n| i > n) {
            return Ok(false);
        }
        self.reach(sim, source, c, i)?;
        Ok(true)
    }

    fn reach(
        &mut self,
        sim: &mut Simulator,
        source: &TruthSource,
        c: Cursor,
        i: u64,
    ) -> Result<()> {
        let t_i = self.point_time_s(i);
        if c.targeting && sim.target_time_s() == Some(t_i) {
            sim.run_to_target()?;
        } else {
            sim.advance_to(&source.try_sample(t_i)?)?;
        }
        self.cursor = Some(Cursor {
            reached: i,
            targeting: false,
        });
        Ok(())
    }

    /// Runs every tick with t_k <= `t_end_s`, crossing communication points
    /// on the way; a call ending between two points leaves the simulator
    /// heading for the next one, which the following call continues. The
    /// whole call may run at most [`MAX_TICKS_PER_CALL`](limits::MAX_TICKS_PER_CALL) ticks
    /// and cross at most [`MAX_POINTS_PER_CALL`](limits::MAX_POINTS_PER_CALL) points.
    pub fn advance_until(
        &mut self,
        sim: &mut Simulator,
        source: &TruthSource,
        t_end_s: f64,
    ) -> Result<()> {
        let now = sim.time_s();
        let ticks = (t_end_s - now) / sim.dt_s();
        if ticks.is_nan() || ticks > limits::MAX_TICKS_PER_CALL as f64 {
            return Err(Error::input(
                "seconds",
                format!(
                    "{} s is {ticks:.3e} IMU ticks, more than the {} one call may run; split the step",
                    t_end_s - now,
                    limits::MAX_TICKS_PER_CALL
                ),
            ));
        }
        let points = (t_end_s - now) / self.comm_step_s;
        if points > limits::MAX_POINTS_PER_CALL as f64 {
            return Err(Error::input(
                "seconds",
                format!(
                    "{} s is {points:.3e} communication points of {} s, more than the {:e} one call may cross; split the step",
                    Num(t_end_s - now),
                    Num(self.comm_step_s),
                    limits::MAX_POINTS_PER_CALL as f64
                ),
            ));
        }
        // A point this close after t_end belongs to this call (masters summing
        // steps land within ~1e-12 s of it); 1e-6 of a tick never skips a tick.
        let snap = 1e-6 * sim.dt_s();
        loop {
            let c = self.sync(sim, source)?;
            let i = c.reached.checked_add(1).ok_or_else(|| Error::State {
                reason: "communication point counter overflow".into(),
            })?;
            if self.points().is_some_and(|n| i > n) {
                return if t_end_s > self.end_s.unwrap_or(f64::INFINITY) + snap {
                    Err(Error::Sequence {
                        reason: format!(
                            "t = {t_end_s} s is after the end of the run ({} s)",
                            self.end_s.unwrap_or(f64::INFINITY)
                        ),
                    })
                } else {
                    Ok(())
                };
            }
            let t_i = self.point_time_s(i);
            if t_i <= t_end_s + snap {
                self.reach(sim, source, c, i)?;
                continue;
            }
            if t_end_s > sim.time_s() {
                if !(c.targeting && sim.target_time_s() == Some(t_i)) {
                    sim.set_target(&source.try_sample(t_i)?)?;
                    self.cursor = Some(Cursor {
                        reached: c.reached,
                        targeting: true,
                    });
                }
                sim.run_until(t_end_s)?;
            }
            return Ok(());
        }
    }

    /// Checks the position of a decoded stepper against the simulator it
    /// was saved with (its configuration was checked by decoding: [`new`](Self::new)).
    pub fn check_state(&self, sim: &Simulator) -> Result<()> {
        let Some(c) = self.cursor else {
            return Ok(());
        };
        let now = sim.time_s();
        let t_r = self.point_time_s(c.reached);
        let t_next = self.point_time_s(c.reached.saturating_add(1));
        // After reaching t_r the last tick is at most one tick before it; a
        // partial step toward t_next stops at or before t_next.
        let ok = t_r.is_finite()
            && now > t_r - sim.dt_s() * (1.0 + 1e-6)
            && now <= t_next + 1e-6 * sim.dt_s()
            && (!c.targeting || sim.target_time_s() == Some(t_next));
        if ok {
            Ok(())
        } else {
            Err(Error::State {
                reason: format!(
                    "communication point {} (targeting {}) is inconsistent with the simulator time {now} s",
                    c.reached, c.targeting
                ),
            })
        }
    }
}

/// Magic and version of [`save`] bytes (a simulator driven by a stepper).
const DRIVEN_MAGIC: &[u8; 8] = b"DRINSDRV";
const DRIVEN_VERSION: u32 = 1;

/// Bytes of a simulator together with the stepper driving it: header, the
/// simulator's own [`Simulator::to_bytes`], then the stepper.
pub fn save(sim: &Simulator, stepper: &SourceStepper) -> Vec<u8> {
    let sim_bytes = sim.to_bytes();
    let mut out = Vec::with_capacity(sim_bytes.len() + 64);
    out.extend_from_slice(DRIVEN_MAGIC);
    out.extend_from_slice(&DRIVEN_VERSION.to_le_bytes());
    out.extend_from_slice(&(sim_bytes.len() as u64).to_le_bytes());
    out.extend_from_slice(&sim_bytes);
    // Serializing plain data into a Vec cannot fail.
    bincode::serialize_into(&mut out, stepper).expect("bincode into Vec");
    out
}

/// Decodes [`save`] bytes, or plain [`Simulator::to_bytes`] (then the
/// stepper is None: the caller resynchronizes one). Each part is restored
/// from its saved form — a new simulator and stepper of the saved
/// configuration with the saved evolving fields, checked
/// ([`Simulator::from_bytes`]) — and the stepper's position is checked
/// against the simulator ([`SourceStepper::check_state`]); trailing bytes
/// are an error.
pub fn restore(bytes: &[u8]) -> Result<(Simulator, Option<SourceStepper>)> {
    if bytes.len() < 8 || &bytes[..8] != DRIVEN_MAGIC {
        return Ok((Simulator::from_bytes(bytes)?, None));
    }
    let bad = |reason: String| Error::State { reason };
    if bytes.len() < 20 {
        return Err(bad(format!("{} bytes: truncated header", bytes.len())));
    }
    let v = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
    if v != DRIVEN_VERSION {
        return Err(bad(format!(
            "state version {v}, this build reads {DRIVEN_VERSION}"
        )));
    }
    let mut n = [0u8; 8];
    n.copy_from_slice(&bytes[12..20]);
    let n = u64::from_le_bytes(n);
    let rest = &bytes[20..];
    if n > rest.len() as u64 {
        return Err(bad(format!(
            "simulator part of {n} bytes, only {} present",
            rest.len()
        )));
    }
    let (sim_bytes, stepper_bytes) = rest.split_at(n as usize);
    let sim = Simulator::from_bytes(sim_bytes)?;
    let stepper: SourceStepper = crate::sim::decode_state(stepper_bytes)?;
    stepper.check_state(&sim)?;
    Ok((sim, Some(stepper)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::truth::source::{TruthSource, TruthSourceConfig};

    /// A saved stepper is its configuration (step, end) and its position:
    /// restoring goes through `new`, so a step that `new` refuses is refused
    /// by name, and a position that does not fit the simulator is refused.
    #[test]
    fn a_restored_stepper_is_a_new_one_with_its_position() {
        let cfg: TruthSourceConfig = serde_json::from_str(
            r#"{"kind": "stationary", "latitude_deg": 30.0, "longitude_deg": 114.0}"#,
        )
        .unwrap();
        let source = TruthSource::new(&cfg).unwrap();
        let sim_cfg = crate::SimConfig {
            imu_rate_hz: 10.0,
            ..crate::SimConfig::default()
        };
        let mut sim = Simulator::new(&sim_cfg, &source.try_sample(0.0).unwrap()).unwrap();
        let mut st = SourceStepper::new(0.75, Some(30.0)).unwrap();
        st.advance_until(&mut sim, &source, 5.0).unwrap();
        let good = save(&sim, &st);
        let (sim2, st2) = restore(&good).unwrap();
        assert_eq!(st2.as_ref(), Some(&st));
        assert_eq!(sim2.to_bytes(), sim.to_bytes());
        // The stepper follows the simulator: step (f64), end (Option<f64>), cursor.
        let at = good.len() - (8 + 9 + 10);
        assert_eq!(good[at..at + 8], 0.75f64.to_le_bytes());
        for (bad, field) in [(0.0, "run.comm_step_s"), (f64::NAN, "run.comm_step_s")] {
            let mut b = good.clone();
            b[at..at + 8].copy_from_slice(&f64::to_le_bytes(bad));
            let e = restore(&b).unwrap_err().to_string();
            assert!(e.contains(field), "{bad}: {e}");
        }
        // A valid step whose points do not fit the simulator's time.
        let mut b = good.clone();
        b[at..at + 8].copy_from_slice(&f64::to_le_bytes(0.01));
        let e = restore(&b).unwrap_err().to_string();
        assert!(e.contains("communication point"), "{e}");
    }
}
