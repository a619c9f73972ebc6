//! The window of the TPR family, written once for the simulator and the
//! covariance analysis: the first fix of a window resets the position (the
//! anchor) and is measured just after that reset, with δL just before it
//! kept for the lag-held φ_N(t₁); the fixes after it are only measured; the
//! last one estimates φ̂_U, corrects the azimuth and resets the position.
//!
//! What a measurement, a reset and a correction are is the [`WindowHost`]'s:
//! numbers and the INS state in the simulator, memory states and rows of the
//! linear map in the covariance analysis.

use super::estimators::check_delta;
use super::method::WindowSpec;
use super::Meas;
use crate::error::Result;
use serde::{Deserialize, Serialize};

/// What the window does to the system at a fix.
pub(crate) trait WindowHost {
    /// A measured δL or δλ as the window keeps it: its value, or where the
    /// host holds it.
    type Held: Copy;
    /// What a correction returns (the applied φ̂_U).
    type Applied;
    /// Keeps δL, δλ (INS − fix) as they are now, as fix `k` of the window.
    fn hold(&mut self, k: usize) -> [Self::Held; 2];
    /// Keeps δL as it is now: the anchor's δL before its reset.
    fn hold_dlat_before(&mut self) -> Self::Held;
    /// Position := fix.
    fn reset_position(&mut self);
    /// Estimates φ̂_U with `spec`'s estimator from the held fixes `held`,
    /// `dlat_before` and the measurement now at (`t_s`, `lat_rad`), and
    /// corrects the azimuth.
    fn correct_azimuth(
        &mut self,
        spec: &WindowSpec,
        held: &[Meas<Self::Held>],
        dlat_before: Self::Held,
        t_s: f64,
        lat_rad: f64,
    ) -> Self::Applied;
    /// The window has closed: what it held is no longer needed.
    fn forget(&mut self, held: &[Meas<Self::Held>], dlat_before: Self::Held);
}

/// The open window.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct Window<V> {
    /// Its fixes so far; the first is the anchor, measured after its reset.
    pub(crate) open: Vec<Meas<V>>,
    /// δL just before the anchor's reset.
    pub(crate) anchor_dlat_before: V,
}

impl<V: Copy> Window<V> {
    /// One fix at `t_s`, latitude `lat_rad`, in a window of `len` fixes;
    /// returns the correction when the fix closes the window. A fix whose Δ
    /// from the anchor is rejected changes nothing.
    pub(crate) fn fix<H: WindowHost<Held = V>>(
        &mut self,
        len: usize,
        spec: &WindowSpec,
        host: &mut H,
        t_s: f64,
        lat_rad: f64,
    ) -> Result<Option<H::Applied>> {
        let Some(anchor) = self.open.first() else {
            self.anchor_dlat_before = host.hold_dlat_before();
            host.reset_position();
            self.push(host, t_s, lat_rad);
            return Ok(None);
        };
        check_delta(t_s - anchor.t_s)?;
        if self.open.len() + 1 < len {
            self.push(host, t_s, lat_rad);
            return Ok(None);
        }
        let applied = host.correct_azimuth(spec, &self.open, self.anchor_dlat_before, t_s, lat_rad);
        host.reset_position();
        host.forget(&self.open, self.anchor_dlat_before);
        self.open.clear();
        Ok(Some(applied))
    }

    fn push<H: WindowHost<Held = V>>(&mut self, host: &mut H, t_s: f64, lat_rad: f64) {
        let [dlat_rad, dlon_rad] = host.hold(self.open.len());
        self.open.push(Meas {
            t_s,
            dlat_rad,
            dlon_rad,
            lat_rad,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A host that logs what the window asks of it.
    #[derive(Default)]
    struct Log(Vec<String>);

    impl WindowHost for Log {
        type Held = usize;
        type Applied = usize;
        fn hold(&mut self, k: usize) -> [usize; 2] {
            self.0.push(format!("hold {k}"));
            [2 * k, 2 * k + 1]
        }
        fn hold_dlat_before(&mut self) -> usize {
            self.0.push("before".into());
            99
        }
        fn reset_position(&mut self) {
            self.0.push("reset".into());
        }
        fn correct_azimuth(
            &mut self,
            _: &WindowSpec,
            held: &[Meas<usize>],
            before: usize,
            _: f64,
            _: f64,
        ) -> usize {
            self.0.push(format!("correct {} {before}", held.len()));
            held.len()
        }
        fn forget(&mut self, held: &[Meas<usize>], _: usize) {
            self.0.push(format!("forget {}", held.len()));
        }
    }

    fn spec() -> WindowSpec {
        WindowSpec {
            fixes: crate::reset::WindowFixes::LsFixes,
            estimator: |_, _, _| 0.0,
        }
    }

    #[test]
    fn anchor_measured_fixes_then_the_closing_one() {
        let (mut w, mut h) = (Window::<usize>::default(), Log::default());
        let hour = 3600.0;
        let mut out = Vec::new();
        for t in [1.0, 3.0, 5.0, 6.0, 8.0] {
            out.push(w.fix(3, &spec(), &mut h, t * hour, 0.5).unwrap());
        }
        assert_eq!(out, [None, None, Some(2), None, None]);
        assert_eq!(
            h.0,
            [
                "before",
                "reset",
                "hold 0", // anchor at 1 h
                "hold 1", // measured at 3 h
                "correct 2 99",
                "reset",
                "forget 2", // closes at 5 h
                "before",
                "reset",
                "hold 0", // the next anchor at 6 h
                "hold 1"  // 8 h
            ]
        );
        assert_eq!(w.open.len(), 2);
        assert_eq!(w.open[1].t_s, 8.0 * hour);
        // A fix too close to the anchor is rejected and changes nothing.
        let before = (w.clone(), h.0.len());
        let e = w.fix(3, &spec(), &mut h, 6.2 * hour, 0.5).unwrap_err();
        assert!(e.to_string().contains("sin ΩΔ"), "{e}");
        assert_eq!((w, h.0.len()), before);
    }
}
