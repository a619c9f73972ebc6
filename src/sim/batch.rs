//! A batch ([`Batch`]): simulators that share their truth — the seeds,
//! reset methods and sensor grades of one campaign — as one [`Truth`] and one
//! [`Ins`] per simulator. The truth half of every tick (internal truth,
//! gimbals, ideal IMU: the seed-independent part, and most of the cost) is
//! computed once, in chunks, and every INS half runs on those ticks.

use super::drive::{advance, in_chunks, Follow};
use super::ins::Ins;
use super::truth::{Truth, TruthTick};
use super::Simulator;
use crate::config::SimConfig;
use crate::error::{Error, Result};
use crate::truth::TruthSample;

/// Simulators advanced together on one truth. Each ends exactly as
/// [`Simulator::advance_to`] would leave it, bit for bit.
#[derive(Debug, Clone)]
pub struct Batch {
    /// The truth and the first simulator's configuration and INS.
    sim: Simulator,
    /// The configuration and INS of the others.
    rest: Vec<Member>,
    /// The truth ticks of a chunk.
    buf: Vec<TruthTick>,
}

#[derive(Debug, Clone)]
struct Member {
    cfg: SimConfig,
    ins: Ins,
}

/// The INS halves of a batch, as what follows its truth.
struct Members<'a> {
    first: &'a mut Ins,
    rest: &'a mut [Member],
}

impl Batch {
    /// The simulators of `cfgs`, each as [`Simulator::new`]`(cfg, initial)`
    /// builds it, on one truth: they must have the same IMU rate, turntable
    /// and truth frame (seeds, sensor errors, damping, alignment, resets and fix
    /// times may differ); anything else is an error naming the field.
    pub fn new<'a>(
        cfgs: impl IntoIterator<Item = &'a SimConfig>,
        initial: &TruthSample,
    ) -> Result<Self> {
        let mut cfgs = cfgs.into_iter();
        let Some(first) = cfgs.next() else {
            return Err(Error::config(
                "batch",
                "a batch needs at least one simulator",
            ));
        };
        let sim = Simulator::new(first, initial)?;
        let mut rest = Vec::new();
        for (k, cfg) in (1..).zip(cfgs) {
            if cfg.imu_rate_hz.to_bits() != first.imu_rate_hz.to_bits() {
                return Err(Error::config(
                    "imu_rate_hz",
                    format!(
                        "simulator {k} of a batch runs at {} Hz, simulator 0 at {} Hz: a batch shares one truth",
                        cfg.imu_rate_hz, first.imu_rate_hz
                    ),
                ));
            }
            if cfg.truth != first.truth {
                return Err(Error::config(
                    "truth",
                    format!("simulator {k} of a batch has another truth frame or origin than simulator 0: a batch shares one truth"),
                ));
            }
            if cfg.turntable != first.turntable {
                return Err(Error::config(
                    "turntable",
                    format!("simulator {k} of a batch has another turntable than simulator 0: a batch shares one truth"),
                ));
            }
            let Simulator { cfg, ins, .. } = Simulator::new(cfg, initial)?;
            rest.push(Member { cfg, ins });
        }
        Ok(Batch {
            sim,
            rest,
            buf: Vec::with_capacity(super::drive::CHUNK as usize),
        })
    }

    /// The number of simulators.
    pub fn len(&self) -> usize {
        1 + self.rest.len()
    }
    /// Never empty (a batch has at least one simulator).
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Number of IMU ticks run.
    pub fn tick(&self) -> u64 {
        self.sim.tick()
    }
    /// Time of the current tick (s).
    pub fn time_s(&self) -> f64 {
        self.sim.time_s()
    }
    /// Distance from the internal truth to the last target sample (m).
    pub fn tracking_error_m(&self) -> f64 {
        self.sim.tracking_error_m()
    }

    /// Advances every simulator to `target` as [`Simulator::advance_to`]
    /// does. A scheduled fix that the reset of any simulator rejects stops
    /// the batch at its tick with the first such error.
    pub fn advance_to(&mut self, target: &TruthSample) -> Result<()> {
        let sim = &mut self.sim;
        let mut members = Members {
            first: &mut sim.ins,
            rest: &mut self.rest,
        };
        sim.tracking_error_m = advance(&mut sim.truth, &mut members, &mut self.buf, target)?;
        Ok(())
    }

    /// `f` on simulator `k` (`k < len()`, or this panics) as it stands.
    pub fn with_member<R>(&mut self, k: usize, f: impl FnOnce(&Simulator) -> R) -> R {
        let Some(j) = k.checked_sub(1) else {
            return f(&self.sim);
        };
        // Simulator k is the truth with its own configuration and INS: they
        // are swapped into the first simulator's place for the call.
        let m = &mut self.rest[j];
        let swap = |sim: &mut Simulator, m: &mut Member| {
            std::mem::swap(&mut sim.cfg, &mut m.cfg);
            std::mem::swap(&mut sim.ins, &mut m.ins);
        };
        swap(&mut self.sim, m);
        let r = f(&self.sim);
        swap(&mut self.sim, m);
        r
    }

    /// The simulators, in the order of their configurations.
    pub fn into_simulators(self) -> Vec<Simulator> {
        let Batch { sim, rest, .. } = self;
        let others: Vec<Simulator> = rest
            .into_iter()
            .map(|m| Simulator {
                cfg: m.cfg,
                start: sim.start,
                truth: sim.truth.clone(),
                ins: m.ins,
                tracking_error_m: sim.tracking_error_m,
                episodes: sim.episodes,
                inputs_prev: sim.inputs_prev,
            })
            .collect();
        std::iter::once(sim).chain(others).collect()
    }
}

impl Follow for Members<'_> {
    fn begin(&mut self) {
        self.first.begin();
        for m in self.rest.iter_mut() {
            m.ins.begin();
        }
    }
    #[inline]
    fn chunk_end(&self, tick: u64, end: u64) -> u64 {
        let first = self.first.chunk_end(tick, end);
        self.rest
            .iter()
            .fold(first, |stop, m| m.ins.chunk_end(tick, stop))
    }
    #[inline(never)]
    fn follow_inline(&mut self, truth: &mut Truth, stop: u64, buf: &mut Vec<TruthTick>) {
        if self.rest.is_empty() {
            return self.first.follow_inline(truth, stop, buf);
        }
        in_chunks(truth, stop, buf, |ticks| self.follow(ticks));
    }
    #[inline]
    fn follow(&mut self, ticks: &[TruthTick]) {
        self.first.follow(ticks);
        for m in self.rest.iter_mut() {
            m.ins.follow(ticks);
        }
    }
    fn chunk_done(&mut self, truth: &Truth) -> Result<()> {
        let mut r = self.first.chunk_done(truth);
        for m in self.rest.iter_mut() {
            let e = m.ins.chunk_done(truth);
            if r.is_ok() {
                r = e;
            }
        }
        r
    }
    fn finish(&mut self) {
        self.first.finish();
        for m in self.rest.iter_mut() {
            m.ins.finish();
        }
    }
    fn check(&self, tick: u64) -> Result<()> {
        self.first.check(tick)?;
        self.rest.iter().try_for_each(|m| m.ins.check(tick))
    }
}
