//! Simulator configuration (serde; TOML or JSON). Every field carries its unit
//! in its name and has a documented default; unknown fields are rejected with
//! the field's name, ill-typed values with the field and the value.

use crate::error::{Error, Result};
use crate::imu::{AccelConfig, GyroConfig};
use crate::reset::ResetConfig;
use crate::turntable::TurntableConfig;
use serde::{Deserialize, Serialize};

fn d_rate() -> f64 {
    200.0
}
fn d_ratio() -> f64 {
    0.707
}
fn d_true() -> bool {
    true
}
/// Slowest IMU rate (Hz): below 1 Hz the two-sample coning and sculling
/// corrections and the damping loops no longer hold.
pub const MIN_IMU_RATE_HZ: f64 = 1.0;
/// Fastest IMU rate (Hz).
pub const MAX_IMU_RATE_HZ: f64 = 100_000.0;
/// Shortest vertical-channel time constant (s): with the slowest IMU rate
/// (1 Hz) the explicit loop gains stay k1·Δt ≤ 0.2, k2·Δt² ≤ 0.01 (stable).
pub const MIN_VERTICAL_TIME_CONSTANT_S: f64 = 10.0;
/// Largest damping ratio ζ.
pub const MAX_DAMPING_RATIO: f64 = 5.0;

fn d_vtau() -> f64 {
    100.0
}

/// Initial alignment error φ(0) (arcmin).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct AlignConfig {
    #[serde(default)]
    pub error_east_arcmin: f64,
    #[serde(default)]
    pub error_north_arcmin: f64,
    #[serde(default)]
    pub error_up_arcmin: f64,
}

/// Speed-log model for the internal damping reference:
/// v_ref = (1 + scale)·v_truth + bias + white noise (horizontal, ENU).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct LogConfig {
    /// Scale factor error of the log (ppm). Default 0.
    #[serde(default)]
    pub scale_factor_ppm: f64,
    /// Constant bias east/north (m/s), e.g. an unmodelled current. Default 0.
    #[serde(default)]
    pub bias_east_mps: f64,
    #[serde(default)]
    pub bias_north_mps: f64,
    /// White noise per tick, 1σ per axis (m/s). Default 0.
    #[serde(default)]
    pub noise_mps: f64,
}

/// Velocity damping: v̇ += −2ζω_s (v − v_ref) on the horizontal channels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingConfig {
    /// Horizontal velocity damping on/off. Default true.
    #[serde(default = "d_true")]
    pub enabled: bool,
    /// Damping ratio ζ. Default 0.707.
    #[serde(default = "d_ratio")]
    pub ratio: f64,
    /// Error of the internal velocity reference (the log).
    #[serde(default)]
    pub log: LogConfig,
    /// Height-reference noise, 1σ per tick (m). Default 0.
    #[serde(default)]
    pub height_noise_m: f64,
    /// Time constant of the vertical-channel loop (s). Default 100.
    #[serde(default = "d_vtau")]
    pub vertical_time_constant_s: f64,
}

impl Default for DampingConfig {
    fn default() -> Self {
        serde_json::from_str("{}").expect("defaults")
    }
}

/// Everything the simulator needs besides the truth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimConfig {
    /// Seed of every random stream. Default 1.
    #[serde(default = "d_seed")]
    pub seed: u64,
    /// IMU output rate (Hz). Default 200 (Table 1).
    #[serde(default = "d_rate")]
    pub imu_rate_hz: f64,
    #[serde(default)]
    pub gyro: GyroConfig,
    #[serde(default)]
    pub accel: AccelConfig,
    #[serde(default)]
    pub turntable: TurntableConfig,
    #[serde(default)]
    pub align: AlignConfig,
    #[serde(default)]
    pub damping: DampingConfig,
    #[serde(default)]
    pub reset: ResetConfig,
    /// Limits on the truth inputs (FMU and C API).
    #[serde(default)]
    pub plausibility: crate::truth::plausibility::PlausibilityConfig,
}

fn d_seed() -> u64 {
    1
}

impl Default for SimConfig {
    fn default() -> Self {
        serde_json::from_str("{}").expect("defaults")
    }
}

impl SimConfig {
    /// An error-free IMU and encoders, everything else default.
    pub fn error_free() -> Self {
        let mut c = SimConfig {
            gyro: GyroConfig::error_free(),
            accel: AccelConfig::error_free(),
            ..SimConfig::default()
        };
        c.turntable.encoder_noise_arcsec = 0.0;
        c
    }

    /// Validates what the component constructors do not.
    pub fn validate(&self) -> Result<()> {
        if !(self.imu_rate_hz.is_finite() && self.imu_rate_hz > 0.0) {
            return Err(Error::config(
                "imu_rate_hz",
                format!("must be positive, got {}", self.imu_rate_hz),
            ));
        }
        if self.imu_rate_hz < MIN_IMU_RATE_HZ {
            return Err(Error::config(
                "imu_rate_hz",
                format!("{} Hz is below {MIN_IMU_RATE_HZ} Hz", self.imu_rate_hz),
            ));
        }
        if self.imu_rate_hz > MAX_IMU_RATE_HZ {
            return Err(Error::config(
                "imu_rate_hz",
                format!("{} Hz is above 100 kHz", self.imu_rate_hz),
            ));
        }
        let d = &self.damping;
        if !(d.ratio.is_finite() && d.ratio >= 0.0 && d.ratio <= MAX_DAMPING_RATIO) {
            return Err(Error::config(
                "damping.ratio",
                format!("must be in [0, {MAX_DAMPING_RATIO}], got {}", d.ratio),
            ));
        }
        if !(d.vertical_time_constant_s.is_finite()
            && d.vertical_time_constant_s >= MIN_VERTICAL_TIME_CONSTANT_S)
        {
            return Err(Error::config(
                "damping.vertical_time_constant_s",
                format!(
                    "must be >= {MIN_VERTICAL_TIME_CONSTANT_S} s (the explicit vertical loop needs tau >> one IMU tick), got {}",
                    d.vertical_time_constant_s
                ),
            ));
        }
        for (f, v) in [
            ("damping.height_noise_m", d.height_noise_m),
            ("damping.log.noise_mps", d.log.noise_mps),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::config(f, format!("must be >= 0, got {v}")));
            }
        }
        for (f, v) in [
            ("damping.log.scale_factor_ppm", d.log.scale_factor_ppm),
            ("damping.log.bias_east_mps", d.log.bias_east_mps),
            ("damping.log.bias_north_mps", d.log.bias_north_mps),
            ("align.error_east_arcmin", self.align.error_east_arcmin),
            ("align.error_north_arcmin", self.align.error_north_arcmin),
            ("align.error_up_arcmin", self.align.error_up_arcmin),
        ] {
            if !v.is_finite() {
                return Err(Error::config(f, format!("must be finite, got {v}")));
            }
        }
        self.plausibility.validate()?;
        self.reset.validate()
    }

    /// Parses JSON; errors name the field and the value.
    pub fn from_json(s: &str) -> Result<Self> {
        serde_json::from_str(s).map_err(|e| Error::Parse {
            source_name: "JSON config".into(),
            reason: e.to_string(),
        })
    }
}
