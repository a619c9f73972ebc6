//! The figures of merit of a two-fix reset (TPR and the other methods), defined
//! once and used by the tests, the examples and the CLI.
//!
//! With t₁ < t₂ the two fix times (§4.2), observed at the output points of a run:
//!
//! | figure | definition |
//! |---|---|
//! | `phi_up_before_t2_rad` | φ_U at the last observation with t < t₂ |
//! | `phi_up_after_t2_rad` | φ_U at the first observation with t ≥ t₂ (signed: the residual azimuth error the reset leaves) |
//! | `max_radial_m[i]` | max radial position error over t₂ ≤ t ≤ t₂ + W_i, for each window W_i |
//! | `max_radial_to_end_m` | max radial position error over t ≥ t₂ |
//! | `rms_radial_m` | RMS radial position error over t ≥ t₂ |
//! | `estimate_rad`, `sigma_rad`, `resets` | the reset state at the end of the run |
//!
//! "t ≥ t₂" means t ≥ t₂ − [`TIME_EPS_S`]: a record at the fix's tick is taken
//! after the fix was applied (the fix is part of the tick), so it is the first
//! "after" observation. The paper's window is 51 h after t₂ ([`PAPER_WINDOW_H`]).

use crate::sim::Simulator;
use crate::units::HOUR_S;
use serde::{Deserialize, Serialize};

/// The time tolerance of the window rules: output times are t₀ + k·Δt in
/// floating point, a few ulp of a 10⁶-s time (≈ 2e-10 s) off their nominal
/// values; 1 µs is far below any IMU period and far above that rounding.
pub const TIME_EPS_S: f64 = 1e-6;

/// The paper's evaluation window after the second fix (§4.3, §5: 51 h).
pub const PAPER_WINDOW_H: f64 = 51.0;

/// The figures of merit of one run (see the module docs for the definitions).
#[derive(Debug, Clone, PartialEq)]
pub struct TprMetrics {
    pub phi_up_before_t2_rad: f64,
    pub phi_up_after_t2_rad: f64,
    /// One entry per window of [`TprMetricsBuilder::new`].
    pub max_radial_m: Vec<f64>,
    pub max_radial_to_end_m: f64,
    pub rms_radial_m: f64,
    pub estimate_rad: Option<f64>,
    pub sigma_rad: Option<f64>,
    pub resets: u32,
}

/// Accumulates [`TprMetrics`] from the observations of a run; feed it every
/// output point with [`observe`](Self::observe) and close it with
/// [`finish`](Self::finish) (or read it at any point with [`current`](Self::current);
/// the FMU does, at every communication point). Serializable, so that a
/// saved FMU state holds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TprMetricsBuilder {
    t2_s: f64,
    windows_s: Vec<f64>,
    before: f64,
    after: Option<f64>,
    max_radial: Vec<f64>,
    max_to_end: f64,
    sum_sq: f64,
    n_after: u64,
}

impl TprMetricsBuilder {
    /// `t2_s`: the second fix time; `windows_h`: the lengths W_i after t₂ over
    /// which the maximum radial error is taken (h).
    pub fn new(t2_s: f64, windows_h: &[f64]) -> Self {
        TprMetricsBuilder {
            t2_s,
            windows_s: windows_h.iter().map(|w| w * HOUR_S).collect(),
            before: f64::NAN,
            after: None,
            max_radial: vec![0.0; windows_h.len()],
            max_to_end: 0.0,
            sum_sq: 0.0,
            n_after: 0,
        }
    }

    /// For the fix schedule of a scenario: t₂ is its second fix time; `None`
    /// with fewer than two fixes.
    pub fn for_fix_times(fix_times_h: &[f64], windows_h: &[f64]) -> Option<Self> {
        let t2_h = fix_times_h.get(1)?;
        Some(Self::new(t2_h * HOUR_S, windows_h))
    }

    /// The second fix time t₂ (s).
    pub fn t2_s(&self) -> f64 {
        self.t2_s
    }

    /// The metrics of the observations so far, with the current reset state.
    pub fn current(&self, sim: &Simulator) -> TprMetrics {
        self.clone().finish(sim)
    }

    /// Whether an observation at `t_s` counts as after t₂.
    pub fn is_after_t2(&self, t_s: f64) -> bool {
        t_s >= self.t2_s - TIME_EPS_S
    }

    /// One observation: the time and the errors of the simulator at an output point.
    pub fn observe(&mut self, sim: &Simulator) {
        let t = sim.time_s();
        let e = sim.errors();
        self.observe_values(t, e.phi_n.z, e.radial_m);
    }

    /// One observation from values (for callers that hold them already).
    pub fn observe_values(&mut self, t_s: f64, phi_up_rad: f64, radial_m: f64) {
        if !self.is_after_t2(t_s) {
            self.before = phi_up_rad;
            return;
        }
        self.after.get_or_insert(phi_up_rad);
        let since = t_s - self.t2_s;
        for (w, m) in self.windows_s.iter().zip(self.max_radial.iter_mut()) {
            if since <= w + TIME_EPS_S {
                *m = m.max(radial_m);
            }
        }
        self.max_to_end = self.max_to_end.max(radial_m);
        self.sum_sq += radial_m * radial_m;
        self.n_after += 1;
    }

    /// The metrics, with the reset state of the simulator at the end of the run.
    /// `phi_up_after_t2_rad` is NaN if no observation fell after t₂.
    pub fn finish(self, sim: &Simulator) -> TprMetrics {
        let r = sim.reset_state();
        TprMetrics {
            phi_up_before_t2_rad: self.before,
            phi_up_after_t2_rad: self.after.unwrap_or(f64::NAN),
            max_radial_m: self.max_radial,
            max_radial_to_end_m: self.max_to_end,
            rms_radial_m: if self.n_after > 0 {
                (self.sum_sq / self.n_after as f64).sqrt()
            } else {
                f64::NAN
            },
            estimate_rad: r.azimuth_estimate_rad,
            sigma_rad: r.azimuth_sigma_rad,
            resets: r.count,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_follow_the_stated_rules() {
        let mut b = TprMetricsBuilder::new(10.0 * HOUR_S, &[1.0, 2.0]);
        // (t h, φ_U, radial)
        for (t_h, phi, r) in [
            (9.0, 0.1, 5.0),
            (9.999, 0.2, 6.0),
            (10.0, 0.3, 1.0),
            (10.5, 0.4, 7.0),
            (11.0, 0.5, 8.0),
            (11.5, 0.6, 9.0),
            (12.0, 0.7, 10.0),
            (13.0, 0.8, 20.0),
        ] {
            b.observe_values(t_h * HOUR_S, phi, r);
        }
        assert_eq!(b.before, 0.2);
        assert_eq!(b.after, Some(0.3));
        assert_eq!(b.max_radial, vec![8.0, 10.0]);
        assert_eq!(b.max_to_end, 20.0);
        let rms = ((1.0f64 + 49.0 + 64.0 + 81.0 + 100.0 + 400.0) / 6.0).sqrt();
        assert!((((b.sum_sq / b.n_after as f64).sqrt()) - rms).abs() < 1e-12);
        // A record a rounding error before t₂ is after t₂.
        assert!(b.is_after_t2(10.0 * HOUR_S - 1e-9));
        assert!(!b.is_after_t2(10.0 * HOUR_S - 1e-3));
    }

    #[test]
    fn t2_is_the_second_fix_of_the_evaluated_pair() {
        assert!(TprMetricsBuilder::for_fix_times(&[17.0], &[]).is_none());
        let b = TprMetricsBuilder::for_fix_times(&[17.0, 21.0, 30.0], &[]).unwrap();
        assert_eq!(b.t2_s, 21.0 * HOUR_S);
    }
}
