//! The reset logic of one run: the configured method applied fix by fix to
//! the INS.

use super::kalman::Kalman;
use super::method::{FixRule, WindowSpec};
use super::window::{Window, WindowHost};
use super::{Fix, Meas, ResetContext, ResetEvent, ResetMethod, ResetSi};
use crate::error::{Error, Result};
use crate::mechanization::Kinematics;
use nalgebra::Vector3;

/// The window length recorded for a method without windows (never read: only
/// the window methods use it).
const NO_WINDOW_LEN: usize = 2;

/// Reset logic state: the configuration's part (method, context, window
/// length) and what evolves ([`ResetProgress`](super::ResetProgress)).
#[derive(Debug, Clone, PartialEq)]
pub struct ResetState {
    pub method: ResetMethod,
    /// Number of resets performed.
    pub count: u32,
    /// Time of the last reset (s), if any.
    pub last_reset_s: Option<f64>,
    /// The latest azimuth estimate (rad).
    pub azimuth_estimate_rad: Option<f64>,
    /// Kalman: 1σ of the azimuth error after the last reset (rad).
    pub azimuth_sigma_rad: Option<f64>,
    pub last_event: Option<ResetEvent>,
    pub(super) ctx: ResetContext,
    /// Fixes per window (the method's; [`NO_WINDOW_LEN`] when it has none).
    pub(super) window_len: usize,
    /// The open window of the TPR family.
    pub(super) window: Window<f64>,
    pub(super) kalman: Option<Kalman>,
}

impl ResetState {
    /// The reset of a configuration's SI view ([`crate::SimConfig::si`]).
    pub fn new(cfg: &ResetSi, ctx: ResetContext) -> Self {
        let spec = cfg.method.spec();
        ResetState {
            method: cfg.method,
            count: 0,
            last_reset_s: None,
            azimuth_estimate_rad: None,
            azimuth_sigma_rad: None,
            last_event: None,
            ctx: ctx.floored(cfg),
            window_len: spec.window_len(cfg.ls_fixes).unwrap_or(NO_WINDOW_LEN),
            window: Window::default(),
            // Initial covariance given in n; the filter state lives in s'
            // (rotated at the first use by the latitude of the first fix).
            kalman: spec.has_kalman().then(|| Kalman::new(&cfg.kalman)),
        }
    }

    /// Applies a fix at time `t_s` to the INS state.
    pub fn apply(&mut self, ins: &mut Kinematics, fix: &Fix, t_s: f64) -> Result<()> {
        fix.validate()?;
        let mut at = InsAtFix {
            ins,
            fix,
            t_s,
            ctx: &self.ctx,
            count: &mut self.count,
            last_reset_s: &mut self.last_reset_s,
        };
        let [dlat, dlon] = at.measure();
        let estimate = match self.method.spec().rule {
            FixRule::Ignore => None,
            FixRule::Position => {
                at.reset_position();
                None
            }
            FixRule::Window(w) => {
                self.window
                    .fix(self.window_len, &w, &mut at, t_s, fix.lat_rad)?
            }
            FixRule::Kalman => {
                let k = self.kalman.as_mut().ok_or_else(|| Error::State {
                    reason: "the kalman reset has no filter state".into(),
                })?;
                let meas = Meas {
                    t_s,
                    dlat_rad: dlat,
                    dlon_rad: dlon,
                    lat_rad: fix.lat_rad,
                };
                let phi_u = k.fix(at.ctx, *at.count, meas);
                self.azimuth_sigma_rad = Some(k.azimuth_sigma_rad(fix.lat_rad));
                at.correct(phi_u);
                at.reset_position();
                Some(phi_u)
            }
        };
        if let Some(phi_u) = estimate {
            self.azimuth_estimate_rad = Some(phi_u);
        }
        self.last_event = Some(ResetEvent {
            t_s,
            dlat_rad: dlat,
            dlon_rad: dlon,
            azimuth_estimate_rad: estimate,
        });
        Ok(())
    }
}

/// The INS at a fix, as the window sees it.
struct InsAtFix<'a> {
    ins: &'a mut Kinematics,
    fix: &'a Fix,
    t_s: f64,
    ctx: &'a ResetContext,
    count: &'a mut u32,
    last_reset_s: &'a mut Option<f64>,
}

impl InsAtFix<'_> {
    /// δL, δλ (INS − fix) now.
    fn measure(&self) -> [f64; 2] {
        [
            self.ins.lat_rad - self.fix.lat_rad,
            crate::attitude::wrap_pi(self.ins.lon_rad - self.fix.lon_rad),
        ]
    }

    /// Heading correction Ĉ ← q(φ̂) Ĉ with φ̂ = [0, 0, φ̂_U].
    fn correct(&mut self, phi_u: f64) {
        self.ins.q_s_n =
            crate::errors::without_attitude_error(&self.ins.q_s_n, &Vector3::new(0.0, 0.0, phi_u));
    }
}

impl WindowHost for InsAtFix<'_> {
    type Held = f64;
    type Applied = f64;

    fn hold(&mut self, _: usize) -> [f64; 2] {
        self.measure()
    }

    fn hold_dlat_before(&mut self) -> f64 {
        self.measure()[0]
    }

    fn reset_position(&mut self) {
        self.ins.lat_rad = self.fix.lat_rad;
        self.ins.lon_rad = self.fix.lon_rad;
        *self.count += 1;
        *self.last_reset_s = Some(self.t_s);
    }

    fn correct_azimuth(
        &mut self,
        spec: &WindowSpec,
        held: &[Meas],
        dlat_before: f64,
        t_s: f64,
        lat_rad: f64,
    ) -> f64 {
        let [dlat_rad, dlon_rad] = self.measure();
        let mut all = held.to_vec();
        all.push(Meas {
            t_s,
            dlat_rad,
            dlon_rad,
            lat_rad,
        });
        let phi_u = (spec.estimator)(&all, dlat_before, self.ctx);
        self.correct(phi_u);
        phi_u
    }

    fn forget(&mut self, _: &[Meas], _: f64) {}
}
