//! The nine truth inputs in datasheet units, as a caller hands them in (the
//! FMU's `truth.*` inputs, the C API's `drins_truth_sample`, a truth CSV row),
//! their conversion to a [`TruthSample`], and the extrapolation of inputs over
//! a communication step.

use super::{geodetic_rates, TruthSample};
use crate::attitude::Euler;
use crate::units::DEG;
use serde::{Deserialize, Serialize};

/// Truth in datasheet units: position (deg, m), ground velocity ENU (m/s),
/// vehicle attitude (deg; the heading may be unwrapped).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TruthInputs {
    pub lat_deg: f64,
    pub lon_deg: f64,
    pub h_m: f64,
    pub v_east_mps: f64,
    pub v_north_mps: f64,
    pub v_up_mps: f64,
    pub roll_deg: f64,
    pub pitch_deg: f64,
    pub heading_deg: f64,
}

/// First-order time derivatives of the nine inputs, in the order of
/// [`TruthInputs::to_array`] (per second, in the inputs' units); `None` where
/// the caller gave none.
pub type InputDerivatives = [Option<f64>; TruthInputs::N];

impl TruthInputs {
    /// Number of inputs.
    pub const N: usize = 9;

    /// The inputs as an array: lat, lon, h, v_east, v_north, v_up, roll, pitch, heading.
    pub fn to_array(&self) -> [f64; Self::N] {
        [
            self.lat_deg,
            self.lon_deg,
            self.h_m,
            self.v_east_mps,
            self.v_north_mps,
            self.v_up_mps,
            self.roll_deg,
            self.pitch_deg,
            self.heading_deg,
        ]
    }

    /// The inverse of [`to_array`](Self::to_array).
    pub fn from_array(a: [f64; Self::N]) -> Self {
        let [lat_deg, lon_deg, h_m, v_east_mps, v_north_mps, v_up_mps, roll_deg, pitch_deg, heading_deg] =
            a;
        TruthInputs {
            lat_deg,
            lon_deg,
            h_m,
            v_east_mps,
            v_north_mps,
            v_up_mps,
            roll_deg,
            pitch_deg,
            heading_deg,
        }
    }

    /// The sample (SI, radians) at `t_s`; `rates_deg_s` = d/dt of (roll,
    /// pitch, heading) if known.
    pub fn to_sample(&self, t_s: f64, rates_deg_s: Option<[f64; 3]>) -> TruthSample {
        TruthSample {
            t_s,
            lat_rad: self.lat_deg * DEG,
            lon_rad: self.lon_deg * DEG,
            h_m: self.h_m,
            v_eb_n: [self.v_east_mps, self.v_north_mps, self.v_up_mps],
            euler: Euler {
                roll_rad: self.roll_deg * DEG,
                pitch_rad: self.pitch_deg * DEG,
                heading_rad: self.heading_deg * DEG,
            },
            euler_rate_rad_s: rates_deg_s.map(|r| r.map(|x| x * DEG)),
        }
    }

    /// The inputs of a sample (the time and the rates are dropped).
    pub fn from_sample(s: &TruthSample) -> Self {
        TruthInputs {
            lat_deg: s.lat_rad / DEG,
            lon_deg: s.lon_rad / DEG,
            h_m: s.h_m,
            v_east_mps: s.v_eb_n[0],
            v_north_mps: s.v_eb_n[1],
            v_up_mps: s.v_eb_n[2],
            roll_deg: s.euler.roll_rad / DEG,
            pitch_deg: s.euler.pitch_rad / DEG,
            heading_deg: s.euler.heading_rad / DEG,
        }
    }

    /// The target sample at `t_s + h_s` from the inputs at `t_s`: with a
    /// derivative, x(t+h) = x(t) + h·der(x); without, latitude, longitude and
    /// height move along the input velocity (geodetic kinematics) and
    /// velocity and attitude are held. The attitude rates of the target are
    /// the attitude derivatives if any is given (missing ones 0), else unknown.
    pub fn extrapolate(&self, der: &InputDerivatives, t_s: f64, h_s: f64) -> TruthSample {
        const HGT: usize = 2;
        let x = self.to_array();
        let mut y = x;
        let (dlat, dlon) = geodetic_rates(
            self.lat_deg * DEG,
            self.h_m,
            &[self.v_east_mps, self.v_north_mps, self.v_up_mps],
        );
        let vel_rate = [dlat / DEG, dlon / DEG, self.v_up_mps];
        for i in 0..Self::N {
            y[i] = match (der[i], i) {
                (Some(d), _) => x[i] + h_s * d,
                (None, i) if i <= HGT => x[i] + h_s * vel_rate[i],
                (None, _) => x[i],
            };
        }
        let att = [6, 7, 8];
        let rates = att
            .iter()
            .any(|i| der[*i].is_some())
            .then(|| att.map(|i| der[i].unwrap_or(0.0)));
        Self::from_array(y).to_sample(t_s + h_s, rates)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const X: TruthInputs = TruthInputs {
        lat_deg: 30.0,
        lon_deg: 114.0,
        h_m: 20.0,
        v_east_mps: 10.0,
        v_north_mps: 5.0,
        v_up_mps: 0.5,
        roll_deg: 1.0,
        pitch_deg: 2.0,
        heading_deg: 350.0,
    };

    #[test]
    fn array_and_sample_round_trip() {
        assert_eq!(TruthInputs::from_array(X.to_array()), X);
        let s = X.to_sample(3.0, Some([1.0, 0.0, 0.0]));
        assert_eq!(s.lat_rad, 30.0 * DEG);
        assert_eq!(s.euler_rate_rad_s, Some([DEG, 0.0, 0.0]));
        let back = TruthInputs::from_sample(&s).to_array();
        for (a, b) in back.iter().zip(X.to_array()) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        }
    }

    #[test]
    fn extrapolation_uses_derivatives_else_the_velocity() {
        let mut der = [None; TruthInputs::N];
        der[8] = Some(2.0);
        der[0] = Some(1e-4);
        let s = X.extrapolate(&der, 10.0, 0.5);
        assert_eq!(s.t_s, 10.5);
        assert!((s.lat_rad - (30.0 + 0.5e-4) * DEG).abs() < 1e-15);
        assert!((s.euler.heading_rad - 351.0 * DEG).abs() < 1e-12);
        assert_eq!(s.euler_rate_rad_s, Some([0.0, 0.0, 2.0 * DEG]));
        // No derivative: height along v_up, longitude along v_east, attitude held.
        assert_eq!(s.h_m, 20.25);
        assert!(s.lon_rad > 114.0 * DEG);
        assert_eq!(s.euler.roll_rad, DEG);
        let held = X.extrapolate(&[None; TruthInputs::N], 0.0, 1.0);
        assert_eq!(held.euler_rate_rad_s, None);
        assert_eq!(held.v_eb_n, [10.0, 5.0, 0.5]);
    }
}
