//! One description per reset method: its name, FMU value and one-line
//! description, what it does at a fix (its window and estimator), and the
//! rules it sets on the fix times. [`ResetMethod::spec`] is the only `match`
//! over the methods; the simulator ([`super::ResetState`]) and the covariance
//! analysis read everything else from the description, so a new method is a
//! new row here (and a compile error until it has one).

use super::estimators::{check_delta, tpr_estimate, window_estimate};
use super::{Meas, ResetConfig, ResetContext};
use crate::error::{Error, Result};
use crate::units::HOUR_S;
use serde::{Deserialize, Serialize};

/// Reset method (its description: [`ResetMethod::spec`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ResetMethod {
    /// Fixes are ignored.
    #[default]
    None,
    /// Position := fix.
    Conventional,
    /// Twice Position-fix Reset, §4.2.
    Tpr,
    /// TPR with the damping lag τ = 2ζ/ω_s.
    TprLag,
    /// TPR with δL and δλ, least squares over a window of fixes, lag-aware.
    TprLs,
    /// Kalman-filter "optimum reset" (Bona & Smay 1966).
    Kalman,
}

/// φ̂_U at the last fix of a window, from the window's measurements (the
/// first taken just after the anchor's reset), δL just before the anchor's
/// reset (rad) and the context. Linear in the measured values and that δL,
/// which the covariance analysis relies on ([`WindowSpec::coefficients`]).
pub type Estimator = fn(&[Meas], f64, &ResetContext) -> f64;

/// How many fixes make a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindowFixes {
    /// Two: t₁ and t₂ of the paper.
    Pair,
    /// `reset.ls_fixes`.
    LsFixes,
}

/// A method that estimates the azimuth from a window of fixes.
#[derive(Debug, Clone, Copy)]
pub struct WindowSpec {
    pub fixes: WindowFixes,
    pub estimator: Estimator,
}

impl WindowSpec {
    /// Fixes per window with `reset.ls_fixes` = `ls_fixes`.
    pub fn len(&self, ls_fixes: usize) -> usize {
        match self.fixes {
            WindowFixes::Pair => 2,
            WindowFixes::LsFixes => ls_fixes,
        }
    }

    /// The estimate as a linear map: its coefficients on the inputs
    /// (δL₁, δλ₁, …, δL_n, δλ_n, δL before the anchor's reset) of a window of
    /// fixes at `fixes` = (time s, latitude rad), read off by evaluating the
    /// estimator on unit inputs (exact: it is linear in them).
    pub fn coefficients(&self, fixes: &[(f64, f64)], ctx: &ResetContext) -> Vec<f64> {
        let n = fixes.len();
        (0..2 * n + 1)
            .map(|j| {
                let unit = |i: usize| if i == j { 1.0 } else { 0.0 };
                let all: Vec<Meas> = fixes
                    .iter()
                    .enumerate()
                    .map(|(i, &(t_s, lat_rad))| Meas {
                        t_s,
                        dlat_rad: unit(2 * i),
                        dlon_rad: unit(2 * i + 1),
                        lat_rad,
                    })
                    .collect();
                (self.estimator)(&all, unit(2 * n), ctx)
            })
            .collect()
    }
}

/// What a method does at a fix.
#[derive(Debug, Clone, Copy)]
pub enum FixRule {
    /// The fix is recorded (`last_event`), nothing is reset.
    Ignore,
    /// Position := fix, attitude kept (eq 8).
    Position,
    /// Windows of fixes: the first resets the position (the anchor), the
    /// ones after it are only measured, the last estimates φ̂_U, corrects the
    /// azimuth and resets the position (the `reset::window` module).
    Window(WindowSpec),
    /// A Kalman update on ψ^{s'} at every fix, then the azimuth correction
    /// and the position reset ([`Kalman`](super::Kalman)).
    Kalman,
}

/// The description of one reset method.
#[derive(Debug, Clone, Copy)]
pub struct MethodSpec {
    pub method: ResetMethod,
    /// The name in scenario files and on the command line.
    pub name: &'static str,
    /// The FMU Integer value (= the position in [`ResetMethod::ALL`]).
    pub value: i32,
    /// One line, ASCII (the FMU's choice list).
    pub description: &'static str,
    pub rule: FixRule,
}

impl ResetMethod {
    /// Every method, in the order of their FMU values.
    pub const ALL: [ResetMethod; 6] = [
        ResetMethod::None,
        ResetMethod::Conventional,
        ResetMethod::Tpr,
        ResetMethod::TprLag,
        ResetMethod::TprLs,
        ResetMethod::Kalman,
    ];

    /// The description of the method.
    pub const fn spec(self) -> MethodSpec {
        let (name, value, description, rule) = match self {
            ResetMethod::None => ("none", 0, "Fixes are ignored", FixRule::Ignore),
            ResetMethod::Conventional => ("conventional", 1, "Position := fix", FixRule::Position),
            ResetMethod::Tpr => (
                "tpr",
                2,
                "Twice Position-fix Reset (paper section 4.2)",
                FixRule::Window(WindowSpec {
                    fixes: WindowFixes::Pair,
                    estimator: paper_pair,
                }),
            ),
            ResetMethod::TprLag => (
                "tpr_lag",
                3,
                "TPR with the velocity-damping lag 2 zeta/omega_s",
                FixRule::Window(WindowSpec {
                    fixes: WindowFixes::Pair,
                    estimator: lag_aware_pair,
                }),
            ),
            ResetMethod::TprLs => (
                "tpr_ls",
                4,
                "TPR with latitude and longitude errors, least squares",
                FixRule::Window(WindowSpec {
                    fixes: WindowFixes::LsFixes,
                    estimator: least_squares,
                }),
            ),
            ResetMethod::Kalman => (
                "kalman",
                5,
                "Kalman-filter optimum reset (Bona and Smay 1966)",
                FixRule::Kalman,
            ),
        };
        MethodSpec {
            method: self,
            name,
            value,
            description,
            rule,
        }
    }

    pub const fn name(self) -> &'static str {
        self.spec().name
    }
}

// `reset.method` of the FMU: every method.
crate::params::choice!(ResetMethod, ResetMethod::ALL);

// The FMU maps its Integer onto a position in ALL: the two must agree.
const _: () = {
    let mut i = 0;
    while i < ResetMethod::ALL.len() {
        assert!(ResetMethod::ALL[i].spec().value == i as i32);
        i += 1;
    }
};

/// `tpr`: eqs (22)–(25), exactly as the paper, from δL after the first reset
/// and δL before the second.
fn paper_pair(all: &[Meas], _: f64, _: &ResetContext) -> f64 {
    let (first, last) = (all[0], all[all.len() - 1]);
    tpr_estimate(
        first.dlat_rad,
        last.dlat_rad,
        last.t_s - first.t_s,
        last.lat_rad,
    )
}

/// `tpr_lag`: δL only, solved with the damping lag.
fn lag_aware_pair(all: &[Meas], dlat_before: f64, ctx: &ResetContext) -> f64 {
    window_estimate(all, dlat_before, ctx.lag_s, false)
}

/// `tpr_ls`: δL and δλ of every fix of the window, least squares, lag-aware.
fn least_squares(all: &[Meas], dlat_before: f64, ctx: &ResetContext) -> f64 {
    window_estimate(all, dlat_before, ctx.lag_s, true)
}

impl MethodSpec {
    /// Fixes per window with `reset.ls_fixes` = `ls_fixes`, if the method
    /// has windows.
    pub fn window_len(&self, ls_fixes: usize) -> Option<usize> {
        match self.rule {
            FixRule::Window(w) => Some(w.len(ls_fixes)),
            FixRule::Ignore | FixRule::Position | FixRule::Kalman => None,
        }
    }

    /// Does the method keep a Kalman filter?
    pub fn has_kalman(&self) -> bool {
        match self.rule {
            FixRule::Kalman => true,
            FixRule::Ignore | FixRule::Position | FixRule::Window(_) => false,
        }
    }

    /// Does the method estimate and correct the azimuth?
    pub fn estimates_azimuth(&self) -> bool {
        match self.rule {
            FixRule::Window(_) | FixRule::Kalman => true,
            FixRule::Ignore | FixRule::Position => false,
        }
    }

    /// The method's rules on the scheduled fix times of `cfg`: each complete
    /// window spans a Δ with |sin ΩΔ| ≥ [`super::MIN_SIN_OMEGA_DELTA`].
    pub fn check_fix_times(&self, cfg: &ResetConfig) -> Result<()> {
        let Some(window) = self.window_len(cfg.ls_fixes) else {
            return Ok(());
        };
        for w in cfg.fix_times_h.chunks(window) {
            if w.len() == window {
                check_delta((w[window - 1] - w[0]) * HOUR_S)
                    .map_err(|e| Error::config("reset.fix_times_h", e.to_string()))?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_lists_every_method_once_at_its_value() {
        // Exhaustive: a new method does not compile here until it is listed.
        let listed = |m: ResetMethod| match m {
            ResetMethod::None
            | ResetMethod::Conventional
            | ResetMethod::Tpr
            | ResetMethod::TprLag
            | ResetMethod::TprLs
            | ResetMethod::Kalman => ResetMethod::ALL.iter().filter(|x| **x == m).count(),
        };
        for (i, m) in ResetMethod::ALL.iter().enumerate() {
            assert_eq!(listed(*m), 1, "{m:?}");
            let s = m.spec();
            assert_eq!((s.method, s.value), (*m, i as i32));
            // The serde name is the spec's name.
            assert_eq!(serde_json::to_string(m).unwrap(), format!("\"{}\"", s.name));
            assert!(s.description.is_ascii() && !s.description.is_empty());
        }
    }

    #[test]
    fn windows_of_each_method() {
        let lens: Vec<Option<usize>> = ResetMethod::ALL
            .iter()
            .map(|m| m.spec().window_len(4))
            .collect();
        assert_eq!(lens, [None, None, Some(2), Some(2), Some(4), None]);
        let kalman: Vec<bool> = ResetMethod::ALL
            .iter()
            .map(|m| m.spec().has_kalman())
            .collect();
        assert_eq!(kalman, [false, false, false, false, false, true]);
    }

    #[test]
    fn coefficients_reproduce_the_estimate() {
        let ctx = ResetContext {
            lag_s: 120.0,
            gyro_psd_rad2_per_s: 0.0,
            fix_sigma_m: 1.0,
        };
        let lat = 0.53;
        let fixes = [
            (3600.0, lat),
            (5.0 * 3600.0, lat + 1e-4),
            (8.0 * 3600.0, lat),
        ];
        let values = [0.0, 0.0, 3e-6, -2e-6, -5e-6, 1e-6, 4e-7];
        for m in [ResetMethod::Tpr, ResetMethod::TprLag, ResetMethod::TprLs] {
            let FixRule::Window(w) = m.spec().rule else {
                panic!("{m:?} has a window");
            };
            let n = if m == ResetMethod::TprLs { 3 } else { 2 };
            let f = &fixes[..n];
            let c = w.coefficients(f, &ctx);
            assert_eq!(c.len(), 2 * n + 1);
            let all: Vec<Meas> = f
                .iter()
                .enumerate()
                .map(|(i, &(t_s, lat_rad))| Meas {
                    t_s,
                    dlat_rad: values[2 * i],
                    dlon_rad: values[2 * i + 1],
                    lat_rad,
                })
                .collect();
            let direct = (w.estimator)(&all, values[6], &ctx);
            let x: Vec<f64> = values[..2 * n]
                .iter()
                .chain([&values[6]])
                .copied()
                .collect();
            let linear: f64 = c.iter().zip(&x).map(|(c, x)| c * x).sum();
            assert!(direct.abs() > 1e-7, "{m:?}: {direct}");
            assert!(
                (linear - direct).abs() < 1e-12 * direct.abs().max(1e-6),
                "{m:?}: {linear} vs {direct}"
            );
        }
    }
}
