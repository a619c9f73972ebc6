//! The output rows: the core's output table ([`drins::outputs`]) plus the
//! FMU's own `metrics.*`, and what their getters see ([`OutputCtx`]).

use super::*;

/// What an output getter sees.
pub struct OutputCtx<'a> {
    /// The simulator, its navigation solution and errors computed on demand.
    pub view: outputs::View<'a>,
    pub tracking_error_m: f64,
    /// The reset metrics builder (None: no t₂) and whether the current point
    /// is still to be observed; finished only by a `metrics.*` getter.
    metrics: Option<(&'a TprMetricsBuilder, bool)>,
    /// The finished metrics, computed on first use.
    finished: OnceCell<Option<TprMetrics>>,
}

impl<'a> OutputCtx<'a> {
    pub fn new(
        sim: &'a drins::Simulator,
        tracking_error_m: f64,
        metrics: Option<(&'a TprMetricsBuilder, bool)>,
    ) -> Self {
        OutputCtx {
            view: outputs::View::new(sim),
            tracking_error_m,
            metrics,
            finished: OnceCell::new(),
        }
    }

    /// The reset metrics so far, the current point included (computed once per context).
    fn metrics(&self) -> Option<&TprMetrics> {
        self.finished
            .get_or_init(|| {
                let sim = self.view.sim();
                self.metrics.map(|(m, pending)| {
                    let mut m = m.clone();
                    if pending {
                        m.observe(sim);
                    }
                    m.finish(sim)
                })
            })
            .as_ref()
    }
}

/// A metrics output: 0 while undefined (no t₂, or no point after t₂ yet).
fn metric(c: &OutputCtx, f: fn(&TprMetrics) -> f64) -> f64 {
    c.metrics().map(f).filter(|x| x.is_finite()).unwrap_or(0.0)
}

/// The FMU's own outputs, after the core's: the figures of merit of a
/// two-fix reset ([`drins::metrics`], one definition for the tests, the CLI
/// and the examples), observed at every communication point (after an
/// external fix taken there). Their value references start at 300, clear of
/// the core's output ids.
pub(super) static FMU_OUTPUTS: &[Var] = &[
    fmu_out(
        "metrics.phi_up_before_t2",
        300,
        "arcmin",
        "phi_U at the last communication point before t2 (drins::metrics)",
        |c| metric(c, |m| m.phi_up_before_t2_rad / ARCMIN),
    ),
    fmu_out(
        "metrics.phi_up_after_t2",
        301,
        "arcmin",
        "phi_U at the first communication point at or after t2: the residual azimuth error (0 before)",
        |c| metric(c, |m| m.phi_up_after_t2_rad / ARCMIN),
    ),
    fmu_out(
        "metrics.max_radial_window",
        302,
        "m",
        "Max radial error over t2 <= t <= t2 + metrics.window",
        |c| metric(c, |m| m.max_radial_m.first().copied().unwrap_or(f64::NAN)),
    ),
    fmu_out(
        "metrics.max_radial_after_t2",
        303,
        "m",
        "Max radial error over t >= t2",
        |c| metric(c, |m| m.max_radial_to_end_m),
    ),
    fmu_out(
        "metrics.rms_radial_after_t2",
        304,
        "m",
        "RMS radial error over the communication points t >= t2 (0 before)",
        |c| metric(c, |m| m.rms_radial_m),
    ),
];

const fn fmu_out(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    get: fn(&OutputCtx) -> f64,
) -> Var {
    Var {
        name,
        vr,
        ty: Type::Real,
        unit: Some(unit),
        min: None,
        max: None,
        description,
        access: Access::Output(Getter::Fmu(get)),
    }
}

pub(super) fn b(x: bool) -> f64 {
    if x {
        1.0
    } else {
        0.0
    }
}

/// The FMU variable of a core output. One row differs: `truth.tracking_error`
/// is measured by the FMU at the start of each step against the inputs at t
/// (the core's value is measured at the end of a step against the sample it
/// reached, which in the FMU is only the extrapolated target).
pub(super) fn output_var(o: &'static Output) -> Var {
    let fmu_tracking = o.name == outputs::TRUTH_TRACKING_ERROR.name;
    Var {
        name: o.name,
        vr: o.id,
        ty: match o.kind {
            Kind::Real => Type::Real,
            Kind::Integer => Type::Integer,
        },
        unit: o.unit,
        min: None,
        max: None,
        description: if fmu_tracking {
            "Distance of the internal truth from the truth inputs at the start of the last step"
        } else {
            o.description
        },
        access: Access::Output(if fmu_tracking {
            Getter::Fmu(|c| c.tracking_error_m)
        } else {
            Getter::Core(o.get)
        }),
    }
}
