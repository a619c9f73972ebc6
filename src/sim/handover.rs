//! One simulator on two threads: a producer runs a copy of the truth half
//! ahead ([`TruthAhead`]) and records each communication step's ticks
//! ([`TruthStep`], split at the scheduled fixes, with the truth reached at
//! each split); the simulator runs the same tick loop on them
//! ([`Simulator::follow_step`]) and ends bit for bit where
//! [`Simulator::advance_to`] would leave it.

use super::drive::{advance, drive, Follow, TickSource};
use super::ins::FixSchedule;
use super::truth::{Truth, TruthNow, TruthTick};
use super::Simulator;
use crate::error::{Error, Result};
use crate::truth::{Segment, TruthSample};

/// The ticks of one run of truth up to a scheduled fix or the end of a
/// step, and the truth reached after the last.
#[derive(Debug, Clone, Default)]
pub(crate) struct TruthPart {
    ticks: Vec<TruthTick>,
    end: Option<TruthNow>,
}

/// One communication step's truth computed ahead.
#[derive(Debug, Clone, Default)]
pub(crate) struct TruthStep {
    segment: Option<Segment>,
    parts: Vec<TruthPart>,
    tracking_error_m: f64,
}

/// The truth half of a simulator run ahead: a copy of its truth and of its
/// fix schedule (to split the steps where the simulator stops for a fix).
#[derive(Debug, Clone)]
pub(crate) struct TruthAhead {
    truth: Truth,
    fixes: FixSchedule,
}

/// What follows the truth run ahead: the parts of the step being recorded.
struct Recorder<'a> {
    fixes: &'a mut FixSchedule,
    step: &'a mut TruthStep,
    used: usize,
}

impl TruthAhead {
    /// The truth of `sim` as it stands, to run ahead of it.
    pub(crate) fn of(sim: &Simulator) -> Self {
        TruthAhead {
            truth: sim.truth.clone(),
            fixes: sim.ins.fixes.clone(),
        }
    }

    /// Runs the truth to `target` as [`Simulator::advance_to`] would and
    /// records its ticks into `step` (whose buffers are reused).
    pub(crate) fn step(&mut self, target: &TruthSample, step: &mut TruthStep) -> Result<()> {
        let mut rec = Recorder {
            fixes: &mut self.fixes,
            step,
            used: 0,
        };
        let r = advance(&mut self.truth, &mut rec, &mut Vec::new(), target);
        let used = rec.used;
        step.parts.truncate(used);
        step.segment = self.truth.now.segment;
        step.tracking_error_m = r?;
        Ok(())
    }
}

impl Recorder<'_> {
    /// The part being recorded.
    fn part(&mut self) -> &mut TruthPart {
        if self.step.parts.len() == self.used {
            self.step.parts.push(TruthPart::default());
        }
        &mut self.step.parts[self.used]
    }
}

impl Follow for Recorder<'_> {
    fn begin(&mut self) {
        self.part().ticks.clear();
    }
    fn chunk_end(&self, tick: u64, end: u64) -> u64 {
        self.fixes.chunk_end(tick, end)
    }
    fn follow_inline(&mut self, truth: &mut Truth, stop: u64, _buf: &mut Vec<TruthTick>) {
        truth.fill(stop, &mut self.part().ticks);
    }
    fn follow(&mut self, ticks: &[TruthTick]) {
        self.part().ticks.extend_from_slice(ticks);
    }
    fn chunk_done(&mut self, truth: &Truth) -> Result<()> {
        self.part().end = Some(truth.now);
        self.used += 1;
        if let Some(next) = self.step.parts.get_mut(self.used) {
            next.ticks.clear();
        }
        // The fix itself is the simulator's (an INS reset).
        self.fixes.take(truth.tick());
        Ok(())
    }
    fn finish(&mut self) {}
    fn check(&self, _tick: u64) -> Result<()> {
        Ok(())
    }
}

/// Ticks recorded by a [`TruthAhead`], replayed on the simulator's truth.
struct Recorded<'a> {
    truth: &'a mut Truth,
    parts: std::slice::Iter<'a, TruthPart>,
}

impl TickSource for Recorded<'_> {
    fn truth(&self) -> &Truth {
        self.truth
    }
    fn run_to(&mut self, stop: u64, f: &mut impl Follow) -> Result<()> {
        while self.truth.tick() < stop {
            let tick = self.truth.tick();
            let Some((part, end)) = self.parts.next().and_then(|p| Some((p, p.end.as_ref()?)))
            else {
                return Err(Error::Sequence {
                    reason: format!(
                        "a truth step ends before tick {stop} (the simulator is at tick {tick})"
                    ),
                });
            };
            let start = end.tick.saturating_sub(part.ticks.len() as u64);
            if start != tick || end.tick > stop {
                return Err(Error::Sequence {
                    reason: format!(
                        "a truth step for ticks {start}..{} given to a simulator at tick {tick}",
                        end.tick
                    ),
                });
            }
            f.follow(&part.ticks);
            self.truth.adopt(end);
        }
        Ok(())
    }
}

impl Simulator {
    /// [`advance_to`](Self::advance_to) on a step of truth computed ahead by
    /// a [`TruthAhead`] of this simulator taken when both stood at the same
    /// tick, with every step in order: this simulator ends as `advance_to`
    /// would leave it, bit for bit.
    pub(crate) fn follow_step(&mut self, step: &TruthStep) -> Result<()> {
        self.truth.now.segment = step.segment;
        let n: u64 = step.parts.iter().map(|p| p.ticks.len() as u64).sum();
        let end = self.truth.tick() + n;
        let mut src = Recorded {
            truth: &mut self.truth,
            parts: step.parts.iter(),
        };
        drive(&mut src, &mut self.ins, end)?;
        self.tracking_error_m = step.tracking_error_m;
        Ok(())
    }
}
