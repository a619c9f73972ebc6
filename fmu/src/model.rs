//! The DualAxisINS model of the shell: a [`drins::Simulator`] built from the
//! parameters and the truth inputs at the start time, the step semantics of
//! fmi2DoStep (fmu/README.md), and its evolving state. The shell checked the
//! call, its state and the communication point before [`Model::step`] runs.

use crate::vars::{self, Getter, Inputs, OutputCtx, Params};
use crate::watch::InputWatch;
use drins::metrics::TprMetricsBuilder;
use drins::units::{ARCMIN, ARCSEC, DEG, HOUR_S};
use drins::Simulator;
use drins_fmi2_shell::{Ctx, Events, Identity, Model, LOG_EVENTS, LOG_WARNING, R, TIME_TOL_S};
use serde::{Deserialize, Serialize};

/// One initialized INS: everything that evolves (what an FMU state holds
/// besides the shell's part and the parameters and inputs).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DualAxisIns {
    pub sim: Simulator,
    /// fix.valid at the last step (rising-edge detection).
    pub fix_valid_prev: bool,
    pub tracking_error_m: f64,
    /// The reset metrics of the run (None: no t₂).
    pub metrics: Option<TprMetricsBuilder>,
    /// The communication point the simulator stands at is not yet observed
    /// by `metrics`: it is at the start of the next step, after an external
    /// fix taken there (or by an output read before that).
    pub metrics_pending: bool,
    /// The truth inputs from one communication point to the next
    /// (unconnected or held inputs, [`crate::watch`]).
    pub watch: InputWatch,
    /// An input of the frame `truth.frame` does not read was found set (the
    /// warning is given once).
    pub other_frame_warned: bool,
}

/// The reset metrics the parameters ask for (None: no t₂).
fn metrics_for(p: &Params, start_time_s: f64) -> Option<TprMetricsBuilder> {
    let t2_h = p.metrics_t2_h();
    (t2_h > 0.0)
        .then(|| TprMetricsBuilder::new(start_time_s + t2_h * HOUR_S, &[p.metrics_window_h]))
}

/// The [`LOG_EVENTS`] line of the scheduled fixes the core applied in a
/// step (its reset state after the step, and the reset count before it;
/// the external fix, applied before the step runs, is logged on its own):
/// the count, and the time, the INS − fix offset and the azimuth estimate of
/// the last one.
fn scheduled_resets(r: &drins::reset::ResetState, count_before: u32) -> Option<String> {
    let n = r.count.checked_sub(count_before).filter(|n| *n > 0)?;
    let e = r.last_event.as_ref()?;
    let what = if n == 1 {
        "scheduled fix applied".to_string()
    } else {
        format!("{n} scheduled fixes applied in the step, the last")
    };
    let azimuth = e
        .azimuth_estimate_rad
        .map(|a| format!(", azimuth estimate {:.4} arcmin", a / ARCMIN))
        .unwrap_or_default();
    Some(format!(
        "{what} at t = {} s: INS - fix latitude {:.3} arcsec, longitude {:.3} arcsec{azimuth} (reset count {})",
        e.t_s,
        e.dlat_rad / ARCSEC,
        e.dlon_rad / ARCSEC,
        r.count
    ))
}

impl DualAxisIns {
    /// Checks the reset metrics of a decoded state: the t₂ and the window
    /// count the parameters give, figures that are finite (or NaN while
    /// undefined).
    fn check_metrics(&self, p: &Params, start_time_s: f64) -> R {
        let ok = match (metrics_for(p, start_time_s), &self.metrics) {
            (None, None) => true,
            (Some(want), Some(got)) => {
                let m = got.current(&self.sim);
                let nan_or_finite = |x: f64| x.is_nan() || x.is_finite();
                want.t2_s().to_bits() == got.t2_s().to_bits()
                    && m.max_radial_m.len() == 1
                    && [
                        m.phi_up_before_t2_rad,
                        m.phi_up_after_t2_rad,
                        m.rms_radial_m,
                    ]
                    .into_iter()
                    .all(nan_or_finite)
                    && m.max_radial_m
                        .iter()
                        .chain([&m.max_radial_to_end_m])
                        .all(|x| x.is_finite() && *x >= 0.0)
            }
            _ => false,
        };
        if !ok {
            return Err(format!(
                "reset metrics do not match metrics.t2 = {} h and metrics.window = {} h",
                p.metrics_t2_h, p.metrics_window_h
            ));
        }
        Ok(())
    }
}

impl Model for DualAxisIns {
    type Params = Params;
    type Inputs = Inputs;
    type Getter = Getter;
    type View<'a> = OutputCtx<'a>;
    type Saved = DualAxisIns;
    /// 2: the evolving part of the generic shell's state (the layout of the
    /// simulator's serde form included: bump with it); 2 added the input
    /// watch, the local frame's anchor and input point, the other-frame
    /// warning.
    const STATE_VERSION: u32 = 2;

    fn identity() -> &'static Identity<Self> {
        vars::identity()
    }

    /// The simulator from the parameters and the truth inputs at the start
    /// time, in the frame of `truth.frame`.
    fn init(ctx: &Ctx<Self>, events: &mut Events) -> R<Self> {
        let frame = &ctx.params.cfg.truth;
        let (given, _) = ctx.inputs.given(frame.frame, &[]);
        let sim = Simulator::start(&ctx.params.sim_config(), ctx.start_time_s, given)
            .map_err(|e| ctx.params.interface_names(&e.to_string()))?;
        let place = if frame.frame.is_local() {
            format!(
                ", truth.frame {} at origin ({}, {}) deg, {} m",
                frame.frame.name(),
                frame.origin_latitude_deg,
                frame.origin_longitude_deg,
                frame.origin_height_m
            )
        } else {
            String::new()
        };
        events.push(
            LOG_EVENTS,
            format!(
                "initialized at t = {} s (seed {}{place})",
                ctx.start_time_s, ctx.params.cfg.seed
            ),
        );
        Ok(DualAxisIns {
            sim,
            // A fix.valid already true at initialization is a rising edge at
            // the first communication point (taken by the first fmi2DoStep).
            fix_valid_prev: false,
            tracking_error_m: 0.0,
            metrics: metrics_for(ctx.params, ctx.start_time_s),
            metrics_pending: true,
            watch: InputWatch::new(ctx.start_time_s),
            other_frame_warned: false,
        })
    }

    /// fmi2DoStep(t, h): see fmu/README.md. A truth plausibility warning, a
    /// warning of the input watch ([`crate::watch`]) and the step that passes
    /// the free vertical channel's divergence time are [`LOG_WARNING`] events
    /// (the call returns fmi2Warning).
    fn step(
        &mut self,
        ctx: &Ctx<Self>,
        derivatives: &[Option<f64>],
        t_s: f64,
        h_s: f64,
        events: &mut Events,
    ) -> R {
        let inputs = ctx.inputs;
        let frame = ctx.params.cfg.truth.frame;
        // The continuous inputs of the table: truth.* then local.*, each in array order.
        let (given, der) = inputs.given(frame, derivatives);
        let sim = &mut self.sim;
        let resolved = sim.resolve(t_s, given, der).map_err(|e| e.to_string())?;
        let mapped = |e: drins::Error| {
            if frame.is_local() {
                format!(
                    "{e} (the local.* inputs of {} mapped to geodetic truth)",
                    frame.name()
                )
            } else {
                e.to_string()
            }
        };
        let sample = resolved.inputs.to_sample(t_s, None);
        sample.validate().map_err(mapped)?;
        let target = resolved.inputs.extrapolate(&resolved.derivatives, t_s, h_s);
        let ticks = h_s / sim.dt_s();
        if ticks > drins::limits::MAX_TICKS_PER_CALL as f64 {
            return Err(format!(
                "communicationStepSize expected <= {} s ({} IMU ticks per call) but was {h_s}; split the step",
                drins::limits::MAX_TICKS_PER_CALL as f64 * sim.dt_s(),
                drins::limits::MAX_TICKS_PER_CALL
            ));
        }
        let mut warnings = sim.check_inputs(Some(&sample), &target).map_err(|e| {
            format!(
                "{} (inputs at t = {t_s} s extrapolated to t + h = {} s)",
                mapped(e),
                t_s + h_s
            )
        })?;
        let mut watch = self.watch;
        let held = watch.observe(&sample);
        let mut fix_event = None;
        if inputs.fix_valid && !self.fix_valid_prev {
            sim.apply_fix(inputs.fix_lat_deg * DEG, inputs.fix_lon_deg * DEG)
                .map_err(|e| e.to_string())?;
            fix_event = Some(format!(
                "external fix ({}, {}) deg applied at t = {t_s} s (reset count {})",
                inputs.fix_lat_deg,
                inputs.fix_lon_deg,
                sim.reset_state().count
            ));
        }
        let reference = inputs
            .ref_valid
            .then_some([inputs.ref_v_east_mps, inputs.ref_v_north_mps]);
        sim.set_reference_velocity(reference)
            .map_err(|e| e.to_string())?;
        self.tracking_error_m = sim.tracking_error_to(&sample);
        if let (Some(m), true) = (self.metrics.as_mut(), self.metrics_pending) {
            m.observe(sim);
        }
        self.metrics_pending = true;
        sim.accept(&resolved);
        sim.set_target(&target).map_err(|e| e.to_string())?;
        let resets_before = sim.reset_state().count;
        let from_s = sim.time_s();
        sim.run_until(t_s + h_s).map_err(|e| e.to_string())?;
        if let Some(w) = sim.vertical_warning(from_s) {
            events.push(LOG_WARNING, format!("fmi2DoStep: at t = {t_s} s: {w}"));
        }
        self.fix_valid_prev = inputs.fix_valid;
        if !self.other_frame_warned {
            if let Some((name, value)) = inputs.other_frame_input(frame) {
                self.other_frame_warned = true;
                warnings.push(format!(
                    "{name} = {value} is set but truth.frame = {} ({}) reads the {} inputs: {name} is ignored (a wiring for another truth.frame?)",
                    frame.name(),
                    frame.spec().value,
                    if frame.is_local() { "local.*" } else { "truth.*" }
                ));
            }
        }
        if let Some(m) = fix_event {
            events.push(LOG_EVENTS, m);
        }
        if let Some(m) = scheduled_resets(sim.reset_state(), resets_before) {
            events.push(LOG_EVENTS, m);
        }
        self.watch = watch;
        for w in warnings.into_iter().chain(held) {
            events.push(LOG_WARNING, format!("fmi2DoStep: at t = {t_s} s: {w}"));
        }
        Ok(())
    }

    fn view(&self) -> OutputCtx<'_> {
        OutputCtx::new(
            &self.sim,
            self.tracking_error_m,
            self.metrics.as_ref().map(|m| (m, self.metrics_pending)),
        )
    }

    fn output(view: &OutputCtx<'_>, get: Getter) -> f64 {
        get.eval(view)
    }

    fn save(&self) -> DualAxisIns {
        self.clone()
    }

    /// The evolving state checked against the parameters: the simulator's
    /// configuration is theirs and it passes its own state check, its last
    /// tick is within one tick before the communication point, and the
    /// tracking error and reset metrics are sane.
    fn restore(ctx: &Ctx<Self>, time_s: f64, s: DualAxisIns) -> R<Self> {
        if s.sim.config() != &ctx.params.sim_config() {
            return Err("simulator configuration differs from the parameters".into());
        }
        // A decoded simulator was validated by its own decoding (drins::sim::state).
        let lag = time_s - s.sim.time_s();
        if !(lag > -TIME_TOL_S && lag < s.sim.dt_s() + TIME_TOL_S) {
            return Err(format!(
                "simulator time {} s does not match the FMU time {time_s} s",
                s.sim.time_s()
            ));
        }
        if !(s.tracking_error_m.is_finite() && s.tracking_error_m >= 0.0) {
            return Err(format!(
                "tracking error {} m expected finite and >= 0",
                s.tracking_error_m
            ));
        }
        s.check_metrics(ctx.params, ctx.start_time_s)?;
        s.watch.check()?;
        Ok(s)
    }
}
