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
    let mut sim = Simulator::new(&scenario.sim, &source.try_sample(0.0)?)?;
    let comm = scenario.run.comm_step_s;
    let mut stepper = SourceStepper::new(comm, Some(end_s))?;
    let steps = stepper.points().unwrap_or(1);
    let every = ((scenario.run.output_interval_s / comm).round() as u64).max(1);
    let mut s = Summary::default();
    on_record(&sim);
    while stepper.step_point(&mut sim, &source)? {
        let i = stepper.reached().unwrap_or(steps);
        if i % every == 0 || i == steps {
            let e = sim.errors();
            s.max_radial_m = s.max_radial_m.max(e.radial_m);
            s.max_abs_phi_up_arcmin = s.max_abs_phi_up_arcmin.max(e.phi_n.z.abs() / ARCMIN);
            s.max_abs_level_arcmin = s
                .max_abs_level_arcmin
                .max(e.phi_n.x.abs().max(e.phi_n.y.abs()) / ARCMIN);
            on_record(&sim);
        }
        s.max_tracking_error_m = s.max_tracking_error_m.max(sim.tracking_error_m());
        on_progress(i as f64 / steps as f64);
    }
    let e = sim.errors();
    s.duration_h = sim.time_s() / HOUR_S;
    s.ticks = sim.tick();
    s.final_radial_m = e.radial_m;
    s.final_phi_up_arcmin = e.phi_n.z / ARCMIN;
    s.final_heading_error_arcmin = e.heading_rad / ARCMIN;
    s.resets = sim.reset_state().count;
    s.tpr_azimuth_estimate_arcmin = sim.reset_state().azimuth_estimate_rad.map(|x| x / ARCMIN);
    Ok((sim, s))
}
