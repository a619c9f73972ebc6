//! Runs a [`Scenario`]: samples the truth source at the communication step,
//! advances the simulator, hands decimated records to a callback, and
//! summarises. The CLI, the examples and the Monte Carlo runner all use it.

use crate::error::Result;
use crate::errors::NavErrors;
use crate::scenario::Scenario;
use crate::sim::{NavSolution, Simulator};
use crate::stepper::SourceStepper;
use crate::truth::source::TruthSource;
use crate::units::{ARCMIN, DEG, HOUR_S};
use serde::Serialize;

/// One decimated output row (the CLI's results CSV), in datasheet units.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Record {
    pub time_h: f64,
    pub ins_latitude_deg: f64,
    pub ins_longitude_deg: f64,
    pub ins_height_m: f64,
    pub ins_v_east_mps: f64,
    pub ins_v_north_mps: f64,
    pub ins_roll_deg: f64,
    pub ins_pitch_deg: f64,
    pub ins_heading_deg: f64,
    pub error_north_m: f64,
    pub error_east_m: f64,
    pub error_radial_m: f64,
    pub error_phi_east_arcmin: f64,
    pub error_phi_north_arcmin: f64,
    pub error_phi_up_arcmin: f64,
    pub error_psi_up_arcmin: f64,
    pub error_heading_arcmin: f64,
    pub error_v_east_mps: f64,
    pub error_v_north_mps: f64,
    pub turntable_inner_deg: f64,
    pub turntable_outer_deg: f64,
    pub reset_count: u32,
    pub tpr_azimuth_estimate_arcmin: f64,
    pub truth_tracking_error_m: f64,
}

impl Record {
    pub fn from_sim(sim: &Simulator) -> Self {
        let e: NavErrors = sim.errors();
        let n: NavSolution = sim.nav();
        let g = sim.gimbals_measured();
        let r = sim.reset_state();
        Record {
            time_h: sim.time_s() / HOUR_S,
            ins_latitude_deg: n.lat_rad / DEG,
            ins_longitude_deg: n.lon_rad / DEG,
            ins_height_m: n.h_m,
            ins_v_east_mps: n.v_eb_n.x,
            ins_v_north_mps: n.v_eb_n.y,
            ins_roll_deg: n.euler.roll_rad / DEG,
            ins_pitch_deg: n.euler.pitch_rad / DEG,
            ins_heading_deg: n.euler.heading_rad / DEG,
            error_north_m: e.north_m,
            error_east_m: e.east_m,
            error_radial_m: e.radial_m,
            error_phi_east_arcmin: e.phi_n.x / ARCMIN,
            error_phi_north_arcmin: e.phi_n.y / ARCMIN,
            error_phi_up_arcmin: e.phi_n.z / ARCMIN,
            error_psi_up_arcmin: e.psi_n.z / ARCMIN,
            error_heading_arcmin: e.heading_rad / ARCMIN,
            error_v_east_mps: e.dv_n.x,
            error_v_north_mps: e.dv_n.y,
            turntable_inner_deg: g.inner_rad / DEG,
            turntable_outer_deg: g.outer_rad / DEG,
            reset_count: r.count,
            tpr_azimuth_estimate_arcmin: r.azimuth_estimate_rad.unwrap_or(0.0) / ARCMIN,
            truth_tracking_error_m: sim.tracking_error_m(),
        }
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
