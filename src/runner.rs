//! Runs a [`Scenario`]: samples the truth source at the communication step,
//! advances the simulator, hands decimated records to a callback, and
//! summarises. The CLI, the examples and the Monte Carlo runner all use it.

use crate::error::{Error, Result};
use crate::outputs::{self, Kind, OUTPUTS};
use crate::scenario::Scenario;
use crate::sim::handover::{TruthAhead, TruthStep};
use crate::sim::{Batch, Simulator};
use crate::stepper::SourceStepper;
use crate::truth::source::TruthSource;
use crate::units::{ARCMIN, HOUR_S};
use serde::Serialize;

/// One decimated output row of the CLI's results CSV: the time, then every
/// output of [`crate::outputs::OUTPUTS`] in its datasheet unit, in table order.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub time_h: f64,
    /// One value per row of [`OUTPUTS`], in table order.
    pub values: Vec<f64>,
}

impl Record {
    pub fn from_sim(sim: &Simulator) -> Self {
        Record {
            time_h: sim.time_s() / HOUR_S,
            values: outputs::values(sim),
        }
    }

    /// The CSV header: `time_h`, then [`Output::column`](crate::outputs::Output::column)
    /// of every output (`error_north_m`, `ins_latitude_deg`, …).
    pub fn header() -> Vec<String> {
        std::iter::once("time_h".to_string())
            .chain(OUTPUTS.iter().map(|o| o.column()))
            .collect()
    }

    /// The value of the output called `name`, if it exists.
    pub fn get(&self, name: &str) -> Option<f64> {
        OUTPUTS
            .iter()
            .position(|o| o.name == name)
            .map(|i| self.values[i])
    }
}

/// A record serializes as a sequence of fields (Integer outputs as integers),
/// under the header of [`Record::header`].
impl Serialize for Record {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let mut seq = s.serialize_seq(Some(1 + self.values.len()))?;
        seq.serialize_element(&self.time_h)?;
        for (o, v) in OUTPUTS.iter().zip(&self.values) {
            match o.kind {
                Kind::Real => seq.serialize_element(v)?,
                Kind::Integer => seq.serialize_element(&(*v as i64))?,
            }
        }
        seq.end()
    }
}

/// Summary of a run.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Summary {
    pub duration_h: f64,
    pub ticks: u64,
    pub max_radial_m: f64,
    pub final_radial_m: f64,
    pub max_abs_phi_up_arcmin: f64,
    pub final_phi_up_arcmin: f64,
    pub max_abs_level_arcmin: f64,
    pub final_heading_error_arcmin: f64,
    pub resets: u32,
    pub tpr_azimuth_estimate_arcmin: Option<f64>,
    pub max_tracking_error_m: f64,
}

/// Runs `scenario`, calling `on_record` at every output interval (and at t = 0).
/// The run covers exactly `run.duration_h`: the communication points are
/// t_i = i·`comm_step_s`, the last one shortened to end on the duration.
/// `on_progress(done_fraction)` is called once per communication step.
pub fn run(
    scenario: &Scenario,
    on_record: impl FnMut(&Simulator),
    on_progress: impl FnMut(f64),
) -> Result<(Simulator, Summary)> {
    run_threads(scenario, 1, on_record, on_progress)
}

/// [`run`] on `threads` threads: with 2 or more, the truth halves of the
/// ticks (internal truth, gimbals, ideal IMU) run ahead on a second thread,
/// on a copy of the simulator's truth (`TruthAhead`), while this one runs
/// the same tick loop on the ticks it hands over (the INS halves, fixes and
/// records). The results are those of [`run`], bit for bit; the wall time is
/// about that of the truth halves alone when two cores are free.
pub fn run_threads(
    scenario: &Scenario,
    threads: usize,
    mut on_record: impl FnMut(&Simulator),
    mut on_progress: impl FnMut(f64),
) -> Result<(Simulator, Summary)> {
    let (source, end_s) = truth_of(scenario)?;
    let mut sim = Simulator::new(&scenario.sim, &source.try_sample(0.0)?)?;
    let stepper = SourceStepper::new(scenario.run.comm_step_s, Some(end_s))?;
    let steps = stepper.points().unwrap_or(1);
    let every = record_every(scenario);
    let mut s = Summary::default();
    on_record(&sim);
    let mut after_step = |i: u64, sim: &Simulator| {
        if s.point(sim, i % every == 0 || i == steps) {
            on_record(sim);
        }
        on_progress(i as f64 / steps as f64);
    };
    if threads < 2 {
        for i in 1..=steps {
            sim.advance_to(&source.try_sample(stepper.point_time_s(i))?)?;
            after_step(i, &sim);
        }
    } else {
        run_pipelined(&mut sim, &source, &stepper, steps, &mut after_step)?;
    }
    s.finish(&sim);
    Ok((sim, s))
}

/// Steps of truth handed over at once: enough ticks that the hand-over
/// (a channel message) costs little next to them.
const TICKS_PER_HANDOVER: u64 = 4096;

/// The communication points 1..=`steps` with the truth halves on a scoped
/// second thread, `after_step(i, sim)` after each point on this one.
fn run_pipelined(
    sim: &mut Simulator,
    source: &TruthSource,
    stepper: &SourceStepper,
    steps: u64,
    after_step: &mut dyn FnMut(u64, &Simulator),
) -> Result<()> {
    let ticks_per_step = (stepper.comm_step_s() / sim.dt_s()).max(1.0);
    let per_message = ((TICKS_PER_HANDOVER as f64 / ticks_per_step).ceil() as u64).clamp(1, steps);
    // A few messages in flight; the consumer returns emptied buffers.
    let (tx, rx) = std::sync::mpsc::sync_channel::<Result<Vec<TruthStep>>>(4);
    let (back_tx, back_rx) = std::sync::mpsc::channel::<Vec<TruthStep>>();
    let mut ahead = TruthAhead::of(sim);
    std::thread::scope(|scope| {
        scope.spawn(move || {
            let mut i = 1;
            while i <= steps {
                let mut batch = back_rx.try_recv().unwrap_or_default();
                let n = per_message.min(steps - i + 1) as usize;
                batch.resize_with(n, TruthStep::default);
                let r = batch
                    .iter_mut()
                    .enumerate()
                    .try_for_each(|(j, step)| {
                        let target = source.try_sample(stepper.point_time_s(i + j as u64))?;
                        ahead.step(&target, step)
                    })
                    .map(|()| batch);
                let failed = r.is_err();
                // A closed channel: the consumer stopped on an error of its own.
                if tx.send(r).is_err() || failed {
                    return;
                }
                i += n as u64;
            }
        });
        // Owned here, so an error below drops it before the scope joins the
        // truth thread, whose next send then fails instead of blocking.
        let rx = rx;
        let mut i = 1;
        while i <= steps {
            let batch = rx.recv().map_err(|_| Error::Sequence {
                reason: "the truth thread stopped before the end of the run".into(),
            })??;
            for step in &batch {
                sim.follow_step(step)?;
                after_step(i, sim);
                i += 1;
            }
            // The truth thread may have finished; a buffer it will not reuse is dropped.
            let _ = back_tx.send(batch);
        }
        Ok(())
    })
}

/// [`run`] for several scenarios that share their truth and their run
/// settings and differ only in what the INS side of a tick sees (seed,
/// sensor errors, reset method, damping, alignment, fix times …), as one
/// [`Batch`]: the truth is sampled once per communication point and the
/// internal truth and ideal IMU are computed once per tick for all of them.
/// Each result is the one [`run`] gives for that scenario, bit for bit;
/// `on_record(k, sim)` is called for `scenarios[k]` where [`run`] calls
/// `on_record(sim)`. Scenarios that do not share the truth (another truth,
/// run section, IMU rate or turntable) are an error, and so is an error of
/// any run: run the scenarios one by one to learn which.
pub fn run_together(
    scenarios: &[Scenario],
    mut on_record: impl FnMut(usize, &Simulator),
) -> Result<Vec<(Simulator, Summary)>> {
    let Some(first) = scenarios.first() else {
        return Ok(Vec::new());
    };
    for s in &scenarios[1..] {
        if s.run != first.run || s.truth != first.truth {
            return Err(crate::Error::config(
                "truth",
                "scenarios run together must have the same [truth] and [run] sections".to_string(),
            ));
        }
    }
    let (source, end_s) = truth_of(first)?;
    let s0 = source.try_sample(0.0)?;
    for s in scenarios {
        s.validate()?;
    }
    let mut batch = Batch::new(scenarios.iter().map(|s| &s.sim), &s0)?;
    let stepper = SourceStepper::new(first.run.comm_step_s, Some(end_s))?;
    let steps = stepper.points().unwrap_or(1);
    let every = record_every(first);
    let mut sums = vec![Summary::default(); batch.len()];
    for k in 0..batch.len() {
        batch.with_member(k, |sim| on_record(k, sim));
    }
    for i in 1..=steps {
        batch.advance_to(&source.try_sample(stepper.point_time_s(i))?)?;
        let record = i % every == 0 || i == steps;
        for (k, s) in sums.iter_mut().enumerate() {
            s.track(batch.tracking_error_m());
            if record {
                batch.with_member(k, |sim| {
                    s.observe(sim);
                    on_record(k, sim);
                });
            }
        }
    }
    Ok(batch
        .into_simulators()
        .into_iter()
        .zip(sums)
        .map(|(sim, mut s)| {
            s.finish(&sim);
            (sim, s)
        })
        .collect())
}

/// The scenario's truth source and the run's end (s), checked against each other.
fn truth_of(scenario: &Scenario) -> Result<(TruthSource, f64)> {
    scenario.validate()?;
    let source = scenario.truth_source()?;
    let end_s = scenario.run.duration_h * HOUR_S;
    let (_, t_last) = source.span_s();
    if end_s > t_last + 1e-9 {
        return Err(crate::Error::config(
            "run.duration_h",
            format!(
                "{} h runs past the end of the truth (the CSV ends at t = {t_last} s = {:.6} h)",
                scenario.run.duration_h,
                t_last / HOUR_S
            ),
        ));
    }
    Ok((source, end_s))
}

/// Communication steps per output record.
fn record_every(scenario: &Scenario) -> u64 {
    ((scenario.run.output_interval_s / scenario.run.comm_step_s).round() as u64).max(1)
}

impl Summary {
    /// After communication point reached: the tracking error into its
    /// maximum and, at a record point (`record`), the errors into theirs.
    /// Returns `record`.
    fn point(&mut self, sim: &Simulator, record: bool) -> bool {
        if record {
            self.observe(sim);
        }
        self.track(sim.tracking_error_m());
        record
    }

    /// Takes a communication point's tracking error into its maximum.
    fn track(&mut self, tracking_error_m: f64) {
        self.max_tracking_error_m = self.max_tracking_error_m.max(tracking_error_m);
    }

    /// Takes the errors of a record point into the maxima.
    fn observe(&mut self, sim: &Simulator) {
        let e = sim.errors();
        self.max_radial_m = self.max_radial_m.max(e.radial_m);
        self.max_abs_phi_up_arcmin = self.max_abs_phi_up_arcmin.max(e.phi_n.z.abs() / ARCMIN);
        self.max_abs_level_arcmin = self
            .max_abs_level_arcmin
            .max(e.phi_n.x.abs().max(e.phi_n.y.abs()) / ARCMIN);
    }

    /// The final figures of a finished run.
    fn finish(&mut self, sim: &Simulator) {
        let e = sim.errors();
        self.duration_h = sim.time_s() / HOUR_S;
        self.ticks = sim.tick();
        self.final_radial_m = e.radial_m;
        self.final_phi_up_arcmin = e.phi_n.z / ARCMIN;
        self.final_heading_error_arcmin = e.heading_rad / ARCMIN;
        self.resets = sim.reset_state().count;
        self.tpr_azimuth_estimate_arcmin =
            sim.reset_state().azimuth_estimate_rad.map(|x| x / ARCMIN);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A truth that fails part way (communication points past the end of a
    /// 60-s CSV): the truth thread's error comes back as the run's, and a
    /// truth step given to a simulator at another tick is refused — neither
    /// hangs.
    #[test]
    fn pipelined_errors_come_back_instead_of_hanging() {
        // A straight 60-s drive east at 10 m/s.
        let rows = "time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,\
                    roll_deg,pitch_deg,heading_deg\n0,30,114,0,10,0,0,0,0,90\n\
                    60,30,114.00623,0,10,0,0,0,0,90\n";
        let source = TruthSource::Csv(
            crate::truth::source::CsvTable::from_reader(rows.as_bytes(), "60-s drive").unwrap(),
        );
        let sim0 = Simulator::new(
            &crate::SimConfig::default(),
            &source.try_sample(0.0).unwrap(),
        )
        .unwrap();
        // 1-s points to 600 s: the samples after 60 s do not exist.
        let stepper = SourceStepper::new(1.0, Some(600.0)).unwrap();
        let mut sim = sim0.clone();
        let mut reached = 0;
        let e = run_pipelined(&mut sim, &source, &stepper, 600, &mut |i, _| reached = i)
            .unwrap_err()
            .to_string();
        assert!(e.contains("truth.path") && e.contains("61"), "{e}");
        assert!(reached <= 60, "reached point {reached}");

        let mut ahead = TruthAhead::of(&sim0);
        let mut step = TruthStep::default();
        ahead
            .step(&source.try_sample(1.0).unwrap(), &mut step)
            .unwrap();
        ahead
            .step(&source.try_sample(2.0).unwrap(), &mut step)
            .unwrap();
        let mut behind = sim0.clone();
        let e = behind.follow_step(&step).unwrap_err().to_string();
        assert!(e.contains("tick 0"), "{e}");
    }
}
