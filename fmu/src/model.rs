//! The DualAxisINS model of the shell: a [`drins::Simulator`] built from the
//! parameters and the truth inputs at the start time, the step semantics of
//! fmi2DoStep (fmu/README.md), and its evolving state. The shell checked the
//! call, its state and the communication point before [`Model::step`] runs.

use crate::vars::{self, Getter, Inputs, OutputCtx, Params};
use drins::metrics::TprMetricsBuilder;
use drins::truth::InputDerivatives;
use drins::units::{DEG, HOUR_S};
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
}

/// The reset metrics the parameters ask for (None: no t₂).
fn metrics_for(p: &Params, start_time_s: f64) -> Option<TprMetricsBuilder> {
    let t2_h = p.metrics_t2_h();
    (t2_h > 0.0)
        .then(|| TprMetricsBuilder::new(start_time_s + t2_h * HOUR_S, &[p.metrics_window_h]))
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
    /// 1: the evolving part of the generic shell's state (the layout of the
    /// simulator's serde form included: bump with it).
    const STATE_VERSION: u32 = 1;

    fn identity() -> &'static Identity<Self> {
        vars::identity()
    }

    /// The simulator from the parameters and the truth inputs at the start time.
    fn init(ctx: &Ctx<Self>, events: &mut Events) -> R<Self> {
        let sample = ctx.inputs.truth.to_sample(ctx.start_time_s, None);
        let sim = Simulator::new(&ctx.params.sim_config(), &sample).map_err(|e| e.to_string())?;
        events.push(
            LOG_EVENTS,
            format!(
                "initialized at t = {} s (seed {})",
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
        })
    }

    /// fmi2DoStep(t, h): see fmu/README.md. A truth plausibility warning is
    /// a [`LOG_WARNING`] event (the call returns fmi2Warning), and so is the
    /// step that passes the free vertical channel's divergence time.
    fn step(
        &mut self,
        ctx: &Ctx<Self>,
        derivatives: &[Option<f64>],
        t_s: f64,
        h_s: f64,
        events: &mut Events,
    ) -> R {
        let inputs = ctx.inputs;
        let sample = inputs.truth.to_sample(t_s, None);
        sample.validate().map_err(|e| e.to_string())?;
        // The continuous inputs of the table are the fields of TruthInputs in array order.
        let der: InputDerivatives = std::array::from_fn(|k| derivatives.get(k).copied().flatten());
        let target = inputs.truth.extrapolate(&der, t_s, h_s);
        let sim = &mut self.sim;
        let ticks = h_s / sim.dt_s();
        if ticks > drins::limits::MAX_TICKS_PER_CALL as f64 {
            return Err(format!(
                "communicationStepSize expected <= {} s ({} IMU ticks per call) but was {h_s}; split the step",
                drins::limits::MAX_TICKS_PER_CALL as f64 * sim.dt_s(),
                drins::limits::MAX_TICKS_PER_CALL
            ));
        }
        let warnings = sim.check_inputs(Some(&sample), &target).map_err(|e| {
            format!(
                "{e} (inputs at t = {t_s} s extrapolated to t + h = {} s)",
                t_s + h_s
            )
        })?;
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
        sim.set_target(&target).map_err(|e| e.to_string())?;
        let from_s = sim.time_s();
        sim.run_until(t_s + h_s).map_err(|e| e.to_string())?;
        if let Some(w) = sim.vertical_warning(from_s) {
            events.push(LOG_WARNING, format!("fmi2DoStep: at t = {t_s} s: {w}"));
        }
        self.fix_valid_prev = inputs.fix_valid;
        if let Some(m) = fix_event {
            events.push(LOG_EVENTS, m);
        }
        for w in warnings {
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
        Ok(s)
    }
}
