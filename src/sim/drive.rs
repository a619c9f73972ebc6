//! The one tick loop ([`drive`]): one [`Truth`] and what follows it (one
//! [`Ins`], the INS halves of a batch, or the recorder of a truth run ahead
//! on another thread) over a run of ticks, in chunks that end at the next
//! scheduled fix of any INS; at each chunk end the fixes that are due. The
//! ticks come from a [`TickSource`]: computed here ([`Inline`]) or received
//! from the thread that computed them (`handover::Recorded`).

use super::ins::Ins;
use super::truth::{Truth, TruthTick};
use crate::error::Result;
use crate::truth::{target_rates, TruthSample};

/// Ticks whose truth half is computed before the INS halves of a batch run
/// on them (a few kB: stays in the first-level cache).
pub(crate) const CHUNK: u64 = 256;

/// What follows a truth over a run of ticks.
pub(crate) trait Follow {
    /// Before the first tick of a run.
    fn begin(&mut self);
    /// The end of the next chunk from `tick` toward `end`: the next
    /// scheduled fix if it comes first.
    fn chunk_end(&self, tick: u64, end: u64) -> u64;
    /// Steps `truth` to tick `stop`, following every tick (`buf`: room for
    /// the ticks of a chunk, if they are kept).
    fn follow_inline(&mut self, truth: &mut Truth, stop: u64, buf: &mut Vec<TruthTick>);
    /// Follows ticks computed elsewhere.
    fn follow(&mut self, ticks: &[TruthTick]);
    /// At the end of a chunk, `truth` at its last tick: the fixes due there.
    fn chunk_done(&mut self, truth: &Truth) -> Result<()>;
    /// After the last tick of a run, or a fix's error: the mean rates.
    fn finish(&mut self);
    /// After a run that went through: an error if the state is not finite.
    fn check(&self, tick: u64) -> Result<()>;
}

/// Where the ticks of a run come from.
pub(crate) trait TickSource {
    fn truth(&self) -> &Truth;
    /// Brings the truth to tick `stop`, `f` following every tick.
    fn run_to(&mut self, stop: u64, f: &mut impl Follow) -> Result<()>;
}

/// Ticks computed here, on the run's own truth.
pub(crate) struct Inline<'a> {
    pub truth: &'a mut Truth,
    pub buf: &'a mut Vec<TruthTick>,
}

impl TickSource for Inline<'_> {
    fn truth(&self) -> &Truth {
        self.truth
    }
    #[inline]
    fn run_to(&mut self, stop: u64, f: &mut impl Follow) -> Result<()> {
        f.follow_inline(self.truth, stop, self.buf);
        Ok(())
    }
}

/// Runs the ticks from the source's tick to `end` (nothing if it is there
/// already), stopping at each scheduled fix for the fixes. A fix that the
/// reset logic rejects stops the run at its tick with the reset's error
/// (every other fix due at that tick is still taken).
pub(crate) fn drive(src: &mut impl TickSource, f: &mut impl Follow, end: u64) -> Result<()> {
    if src.truth().tick() >= end {
        return Ok(());
    }
    f.begin();
    while src.truth().tick() < end {
        let stop = f.chunk_end(src.truth().tick(), end);
        src.run_to(stop, f)?;
        if let Err(e) = f.chunk_done(src.truth()) {
            f.finish();
            return Err(e);
        }
    }
    f.finish();
    f.check(src.truth().tick())
}

/// Runs `n` ticks of `truth` and `f` (none: nothing, not even the sums
/// cleared); it is an error to run past the current segment or more than
/// [`MAX_TICKS_PER_CALL`](crate::limits::MAX_TICKS_PER_CALL) ticks.
pub(crate) fn run_ticks(
    truth: &mut Truth,
    f: &mut impl Follow,
    buf: &mut Vec<TruthTick>,
    n: u64,
) -> Result<()> {
    if n == 0 {
        return Ok(());
    }
    let end = truth.end_of_run(n)?;
    drive(&mut Inline { truth, buf }, f, end)
}

/// A new segment toward `target` and every tick up to its time; returns the
/// tracking error of the truth there against `target`.
pub(crate) fn advance(
    truth: &mut Truth,
    f: &mut impl Follow,
    buf: &mut Vec<TruthTick>,
    target: &TruthSample,
) -> Result<f64> {
    // The target's geodetic rates serve both the segment and the tracking error.
    let rates = target_rates(target);
    truth.set_target(target, rates)?;
    let n = truth.ticks_until(target.t_s)?;
    run_ticks(truth, f, buf, n)?;
    Ok(truth.tracking_error(target, rates))
}

/// Steps `truth` to `stop` in chunks of at most [`CHUNK`] ticks kept in
/// `buf`, `each(chunk)` after each.
#[inline]
pub(crate) fn in_chunks(
    truth: &mut Truth,
    stop: u64,
    buf: &mut Vec<TruthTick>,
    mut each: impl FnMut(&[TruthTick]),
) {
    while truth.tick() < stop {
        let len = (stop - truth.tick()).min(CHUNK);
        buf.clear();
        truth.fill(truth.tick() + len, buf);
        each(buf);
    }
}

/// One INS: the truth and the INS halves of each tick one after the other.
impl Follow for Ins {
    fn begin(&mut self) {
        self.clear_sums();
    }
    #[inline]
    fn chunk_end(&self, tick: u64, end: u64) -> u64 {
        self.fixes.chunk_end(tick, end)
    }
    #[inline(never)]
    fn follow_inline(&mut self, truth: &mut Truth, stop: u64, _buf: &mut Vec<TruthTick>) {
        while truth.tick() < stop {
            let t = truth.step();
            self.step(&t);
        }
    }
    #[inline]
    fn follow(&mut self, ticks: &[TruthTick]) {
        for t in ticks {
            self.step(t);
        }
    }
    fn chunk_done(&mut self, truth: &Truth) -> Result<()> {
        self.fix_if_due(truth)
    }
    fn finish(&mut self) {
        self.update_means();
    }
    fn check(&self, tick: u64) -> Result<()> {
        self.check_finite(tick)
    }
}
