//! The evolving part of a [`ResetState`]: a state is its configuration plus
//! [`ResetProgress`], and restoring is [`ResetState::new`] plus a progress
//! checked against that configuration, so that restored bytes cannot
//! describe a method, a window or a filter the configuration does not have.

use super::kalman::Kalman;
use super::window::Window;
use super::{Meas, ResetContext, ResetEvent, ResetSi, ResetState};
use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};

/// What evolves in a [`ResetState`] as fixes are applied.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ResetProgress {
    /// Number of resets performed.
    pub count: u32,
    /// Time of the last reset (s), if any.
    pub last_reset_s: Option<f64>,
    /// The latest azimuth estimate (rad).
    pub azimuth_estimate_rad: Option<f64>,
    /// Kalman: 1σ of the azimuth error after the last reset (rad).
    pub azimuth_sigma_rad: Option<f64>,
    pub last_event: Option<ResetEvent>,
    /// The fixes of the open window; the first is the anchor, measured just
    /// after its reset.
    pub open: Vec<Meas>,
    /// δL just before the reset of the last anchor (rad; 0 before the first).
    pub anchor_dlat_before_rad: f64,
    /// The Kalman filter, for the `kalman` method only.
    pub kalman: Option<Kalman>,
}

impl ResetState {
    /// The evolving part of the state.
    pub fn progress(&self) -> ResetProgress {
        ResetProgress {
            count: self.count,
            last_reset_s: self.last_reset_s,
            azimuth_estimate_rad: self.azimuth_estimate_rad,
            azimuth_sigma_rad: self.azimuth_sigma_rad,
            last_event: self.last_event,
            open: self.window.open.clone(),
            anchor_dlat_before_rad: self.window.anchor_dlat_before,
            kalman: self.kalman.clone(),
        }
    }

    /// The state of `cfg` and `ctx` (as [`new`](Self::new)) that has made
    /// `progress`; an error names what in `progress` is not finite, does not
    /// fit the configured method or is out of order.
    pub fn resume(cfg: &ResetSi, ctx: ResetContext, progress: ResetProgress) -> Result<Self> {
        let mut s = ResetState::new(cfg, ctx);
        check(&s, cfg, &progress).map_err(|what| Error::State {
            reason: format!("reset state ({}): {what}", cfg.method.name()),
        })?;
        let ResetProgress {
            count,
            last_reset_s,
            azimuth_estimate_rad,
            azimuth_sigma_rad,
            last_event,
            open,
            anchor_dlat_before_rad,
            kalman,
        } = progress;
        s.count = count;
        s.last_reset_s = last_reset_s;
        s.azimuth_estimate_rad = azimuth_estimate_rad;
        s.azimuth_sigma_rad = azimuth_sigma_rad;
        s.last_event = last_event;
        s.window = Window {
            open,
            anchor_dlat_before: anchor_dlat_before_rad,
        };
        s.kalman = kalman;
        Ok(s)
    }
}

/// What in `p` does not fit the fresh state `s` of `cfg`, if anything.
fn check(s: &ResetState, cfg: &ResetSi, p: &ResetProgress) -> std::result::Result<(), String> {
    let spec = cfg.method.spec();
    let c = &s.ctx;
    if ![c.lag_s, c.gyro_psd_rad2_per_s, c.fix_sigma_m]
        .iter()
        .all(|x| x.is_finite())
    {
        return Err(format!("context {c:?} is not finite"));
    }
    let event = p.last_event.as_ref();
    let numbers = [p.last_reset_s, p.azimuth_estimate_rad, p.azimuth_sigma_rad]
        .into_iter()
        .flatten()
        .chain(event.iter().flat_map(|e| {
            [e.t_s, e.dlat_rad, e.dlon_rad]
                .into_iter()
                .chain(e.azimuth_estimate_rad)
        }))
        .chain([p.anchor_dlat_before_rad])
        .chain(p.kalman.iter().flat_map(|k| {
            [k.t_s]
                .into_iter()
                .chain(k.x.iter().copied())
                .chain(k.p.iter().copied())
        }));
    if !(numbers.into_iter().all(f64::is_finite) && p.open.iter().all(Meas::is_finite)) {
        return Err("a number is not finite".into());
    }
    // The method's window, filter and estimates.
    let max_open = spec.window_len(cfg.ls_fixes).map_or(0, |n| n - 1);
    if p.open.len() > max_open {
        return Err(format!(
            "{} open fixes where a window leaves at most {max_open} open",
            p.open.len()
        ));
    }
    if p.kalman.is_some() != spec.has_kalman() {
        return Err(format!(
            "a Kalman filter {} for a method {} one",
            if p.kalman.is_some() {
                "present"
            } else {
                "missing"
            },
            if spec.has_kalman() { "with" } else { "without" }
        ));
    }
    let estimates =
        p.azimuth_estimate_rad.is_some() || event.is_some_and(|e| e.azimuth_estimate_rad.is_some());
    if estimates && !spec.estimates_azimuth() {
        return Err("an azimuth estimate from a method that makes none".into());
    }
    if p.azimuth_sigma_rad
        .is_some_and(|x| !(x >= 0.0 && spec.has_kalman()))
    {
        return Err("an azimuth σ that is negative or not from a Kalman filter".into());
    }
    if p.kalman
        .as_ref()
        .is_some_and(|k| (0..3).any(|i| k.p[(i, i)] < 0.0))
    {
        return Err("a negative variance in the Kalman covariance".into());
    }
    // Times in order: the resets, the open window, the last event.
    if (p.count == 0) != p.last_reset_s.is_none() {
        return Err(format!(
            "{} resets with the last at {:?} s",
            p.count, p.last_reset_s
        ));
    }
    let event_t = event.map(|e| e.t_s);
    if let Some(t) = p.last_reset_s {
        if t < 0.0 || event_t.is_none_or(|e| e < t) {
            return Err(format!(
                "the last reset at {t} s is not before the last fix at {event_t:?} s"
            ));
        }
    }
    if let (Some(anchor), Some(last)) = (p.open.first(), p.open.last()) {
        let in_order = p.open.windows(2).all(|w| w[0].t_s <= w[1].t_s);
        if !in_order || p.last_reset_s != Some(anchor.t_s) || event_t.is_none_or(|e| e < last.t_s) {
            return Err(format!(
                "open fixes at {:?} s are not in order after the last reset at {:?} s and before the last fix at {event_t:?} s",
                p.open.iter().map(|m| m.t_s).collect::<Vec<_>>(),
                p.last_reset_s
            ));
        }
    }
    if let Some(k) = &p.kalman {
        if k.t_s != p.last_reset_s.unwrap_or(0.0) {
            return Err(format!(
                "the Kalman filter at {} s, the last reset at {:?} s",
                k.t_s, p.last_reset_s
            ));
        }
    }
    Ok(())
}
