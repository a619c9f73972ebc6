//! Runs a [`Scenario`]: samples the truth source at the communication step,
//! advances the simulator, hands decimated records to a callback, and
//! summarises. The CLI, the examples and the Monte Carlo runner all use it.

use crate::error::Result;
use crate::outputs::{self, Kind, OUTPUTS};
use crate::scenario::Scenario;
use crate::sim::Simulator;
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
    mut on_record: impl FnMut(&Simulator),
    mut on_progress: impl FnMut(f64),
) -> Result<(Simulator, Summary)> {
    let (source, end_s) = truth_of(scenario)?;
    let mut sim = Simulator::new(&scenario.sim, &source.try_sample(0.0)?)?;
    let comm = scenario.run.comm_step_s;
    let mut stepper = SourceStepper::new(comm, Some(end_s))?;
    let steps = stepper.points().unwrap_or(1);
    let every = record_every(scenario);
    let mut s = Summary::default();
    on_record(&sim);
    while stepper.step_point(&mut sim, &source)? {
        let i = stepper.reached().unwrap_or(steps);
        if s.point(&sim, i % every == 0 || i == steps) {
            on_record(&sim);
        }
        on_progress(i as f64 / steps as f64);
    }
    s.finish(&sim);
    Ok((sim, s))
}

/// [`run`] for several scenarios that share their truth and their run
/// settings and differ only in what the INS side of a tick sees (seed,
/// sensor errors, reset method, damping, alignment …), the simulators
/// advanced together ([`Simulator::advance_together`]): the truth is sampled
/// once per communication point and the internal truth and ideal IMU are
/// computed once per tick for all of them. Each result is the one [`run`]
/// gives for that scenario, bit for bit; `on_record(k, sim)` is called for
/// `scenarios[k]` where [`run`] calls `on_record(sim)`. Scenarios that do not
/// share the truth side (another truth, run section, IMU rate, turntable or
/// fix times) are an error, and so is an error of any run: run the scenarios
/// one by one to learn which.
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
    let mut sims = scenarios
        .iter()
        .map(|s| {
            s.validate()?;
            Simulator::new(&s.sim, &s0)
        })
        .collect::<Result<Vec<_>>>()?;
    let stepper = SourceStepper::new(first.run.comm_step_s, Some(end_s))?;
    let steps = stepper.points().unwrap_or(1);
    let every = record_every(first);
    let mut sums = vec![Summary::default(); sims.len()];
    for (k, sim) in sims.iter().enumerate() {
        on_record(k, sim);
    }
    for i in 1..=steps {
        Simulator::advance_together(&mut sims, &source.try_sample(stepper.point_time_s(i))?)?;
        for (k, (sim, s)) in sims.iter().zip(&mut sums).enumerate() {
            if s.point(sim, i % every == 0 || i == steps) {
                on_record(k, sim);
            }
        }
    }
    Ok(sims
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
    let source = TruthSource::new(&scenario.truth)?;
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
        self.max_tracking_error_m = self.max_tracking_error_m.max(sim.tracking_error_m());
        record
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
