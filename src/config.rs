//! Simulator configuration (serde; TOML or JSON). Every field carries its unit
//! in its name and has a documented default; unknown fields are rejected with
//! the field's name, ill-typed values with the field and the value. Each
//! parameter is declared once ([`crate::params`]): its field and default, its
//! SI view, its range and its FMU variable.

use crate::error::{Error, Result};
use crate::imu::{AccelConfig, GyroConfig};
use crate::params::{self, params, Param, Range};
use crate::reset::ResetConfig;
use crate::truth::plausibility::PlausibilityConfig;
use crate::truth::FrameConfig;
use crate::turntable::TurntableConfig;
use crate::units::{ARCMIN, PPM};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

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

/// How the vertical channel is held (its description: [`VerticalMode::spec`];
/// docs/model.md, "Vertical channel").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum VerticalMode {
    /// The second-order loop on the height reference (time constant
    /// `damping.vertical_time_constant_s`).
    #[default]
    Loop,
    /// Height and vertical velocity taken from the height reference each tick.
    Hold,
    /// Pure inertial: no vertical correction (diverges).
    Free,
}

/// The description of one vertical mode.
#[derive(Debug, Clone, Copy)]
pub struct VerticalModeSpec {
    pub mode: VerticalMode,
    /// The name in scenario files.
    pub name: &'static str,
    /// The FMU Integer value (= the position in [`VerticalMode::ALL`]).
    pub value: i32,
    /// One line, ASCII (the FMU's choice list).
    pub description: &'static str,
    /// What the covariance analysis assumes of the vertical channel in this
    /// mode (one line, ASCII; `drins covariance` prints it).
    pub covariance: &'static str,
}

impl VerticalMode {
    /// Every mode, in the order of their FMU values.
    pub const ALL: [VerticalMode; 3] = [VerticalMode::Loop, VerticalMode::Hold, VerticalMode::Free];

    /// The description of the mode (the only `match` over the modes besides
    /// the INS's vertical correction and the psi model's vertical rows).
    pub const fn spec(self) -> VerticalModeSpec {
        let (name, value, description, covariance) = match self {
            VerticalMode::Loop => (
                "loop",
                0,
                "Second-order loop on the height reference (damping.vertical_time_constant)",
                "vertical channel: the loop, dh' = dv_U - k1 dh, dv_U' = ... - k2 dh, as the simulator",
            ),
            VerticalMode::Hold => (
                "hold",
                1,
                "Height and vertical velocity taken from the height reference each tick",
                "vertical channel: held (dh = dv_U = 0); the height reference noise is not modelled",
            ),
            VerticalMode::Free => (
                "free",
                2,
                "Pure inertial, no vertical correction (diverges; for analysis)",
                "vertical channel: free inertial, dv_U' = (2g/R) dh + ..., as the simulator",
            ),
        };
        VerticalModeSpec {
            mode: self,
            name,
            value,
            description,
            covariance,
        }
    }

    pub const fn name(self) -> &'static str {
        self.spec().name
    }
}

// `damping.vertical_mode` of the FMU: every mode.
crate::params::choice!(VerticalMode, VerticalMode::ALL);

// The values are positions in ALL.
const _: () = {
    let mut i = 0;
    while i < VerticalMode::ALL.len() {
        assert!(VerticalMode::ALL[i].spec().value == i as i32);
        i += 1;
    }
};

params! {
    /// Initial alignment error φ(0) (arcmin).
    pub struct AlignConfig => AlignSi {
        error_east_arcmin: f64 = 0.0 => error_east_rad * ARCMIN, value {
            fmu: (Alignment, "align.error_east", 125, "arcmin", "Initial attitude error phi_E"),
        };
        error_north_arcmin: f64 = 0.0 => error_north_rad * ARCMIN, value {
            fmu: (Alignment, "align.error_north", 126, "arcmin", "Initial attitude error phi_N"),
        };
        error_up_arcmin: f64 = 0.0 => error_up_rad * ARCMIN, value {
            fmu: (Alignment, "align.error_up", 127, "arcmin", "Initial attitude error phi_U"),
        };
    }
}

params! {
    /// Speed-log model for the internal damping reference:
    /// v_ref = (1 + scale)·v_truth + bias + white noise (horizontal, ENU).
    pub struct LogConfig => LogSi {
        /// Scale factor error of the log (ppm). Default 0.
        scale_factor_ppm: f64 = 0.0 => scale_factor * PPM, value {
            fmu: (Damping, "damping.log_scale_factor", 130, "ppm", "Scale factor error of the internal velocity reference (log)"),
        };
        /// Constant bias east/north (m/s), e.g. an unmodelled current. Default 0.
        bias_east_mps: f64 = 0.0 => bias_east_mps, value {
            fmu: (Damping, "damping.log_bias_east", 131, "m/s", "Bias of the internal velocity reference, east"),
        };
        bias_north_mps: f64 = 0.0 => bias_north_mps, value {
            fmu: (Damping, "damping.log_bias_north", 132, "m/s", "Bias of the internal velocity reference, north"),
        };
        /// White noise per tick, 1σ per axis (m/s). Default 0.
        noise_mps: f64 = 0.0 => noise_mps, value {
            range: Range::at_least(0.0),
            fmu: (Damping, "damping.log_noise", 133, "m/s", "White noise of the internal velocity reference, 1 sigma per tick"),
        };
    }
}

params! {
    /// Velocity damping: v̇ += −2ζω_s (v − v_ref) on the horizontal channels.
    pub struct DampingConfig => DampingSi {
        /// Horizontal velocity damping on/off. Default true.
        enabled: bool = true => enabled, value {
            fmu: (Damping, "damping.enabled", 128, -, "Horizontal velocity damping on/off"),
        };
        /// Damping ratio ζ. Default 0.707.
        ratio: f64 = 0.707 => ratio, value {
            range: Range::within(0.0, MAX_DAMPING_RATIO),
            fmu: (Damping, "damping.ratio", 129, -, "Damping ratio zeta"),
        };
        /// Error of the internal velocity reference (the log).
        log: LogConfig = LogConfig::default() => log, nested {};
        /// Height-reference noise, 1σ per tick (m). Default 0.
        height_noise_m: f64 = 0.0 => height_noise_m, value {
            range: Range::at_least(0.0),
            fmu: (Damping, "damping.height_noise", 134, "m", "Height reference noise, 1 sigma per tick"),
        };
        /// Time constant of the vertical-channel loop (s), `vertical_mode =
        /// "loop"` only. Default 100.
        vertical_time_constant_s: f64 = 100.0 => vertical_time_constant_s, value {
            range: Range::at_least(MIN_VERTICAL_TIME_CONSTANT_S)
                .because("the explicit vertical loop needs tau >> one IMU tick"),
            fmu: (Damping, "damping.vertical_time_constant", 135, "s", "Time constant of the vertical-channel loop"),
        };
        /// The vertical channel: `loop` (default), `hold` or `free` ([`VerticalMode`]).
        vertical_mode: VerticalMode = VerticalMode::Loop => vertical_mode, value {
            fmu: (Damping, "damping.vertical_mode", 198, -, "Vertical channel"),
        };
    }
}

params! {
    /// Everything the simulator needs besides the truth.
    pub struct SimConfig => SimSi {
        /// Seed of every random stream. Default 1.
        seed: u64 = 1 => seed, value {
            range: Range::at_least(0.0),
            fmu: (Seed, "seed", 140, -, "Seed of every random stream"),
        };
        /// IMU output rate (Hz). Default 200 (Table 1).
        imu_rate_hz: f64 = 200.0 => imu_rate_hz, value {
            range: Range::within(MIN_IMU_RATE_HZ, MAX_IMU_RATE_HZ),
            fmu: (Imu, "imu.rate", 119, "Hz", "IMU output rate"),
        };
        gyro: GyroConfig = GyroConfig::default() => gyro, nested {};
        accel: AccelConfig = AccelConfig::default() => accel, nested {};
        turntable: TurntableConfig = TurntableConfig::default() => turntable, nested {};
        align: AlignConfig = AlignConfig::default() => align, nested {};
        damping: DampingConfig = DampingConfig::default() => damping, nested {};
        reset: ResetConfig = ResetConfig::default() => reset, nested {};
        /// Limits on the truth inputs (FMU and C API).
        plausibility: PlausibilityConfig = PlausibilityConfig::default() => plausibility, nested {};
        /// The frame of the truth and the origin of the local frames (in a
        /// scenario file: keys of `[truth]`, see [`crate::scenario`]).
        truth: FrameConfig = FrameConfig::default() => truth, nested {};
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

    /// The rows of the configuration: one per leaf of its serde form
    /// ([`crate::params`]), in declaration order.
    pub fn table() -> &'static [Param<SimConfig>] {
        static TABLE: LazyLock<Vec<Param<SimConfig>>> =
            LazyLock::new(params::rows::<params::Id<SimConfig>>);
        &TABLE
    }

    /// The one validation of a configuration: every row's range
    /// ([`table`](Self::table)), then the rules across fields: the custom
    /// turntable steps ([`TurntableConfig::check_steps`]) and the reset's fix
    /// times at the IMU rate ([`ResetConfig::check_fix_times`]).
    pub fn validate(&self) -> Result<()> {
        // The rows are built here rather than read from the cached table: a
        // static's heap memory is never freed when a host unloads the FMU
        // binary, so the cache cost 27 kB per dlopen/dlclose cycle.
        for row in params::rows::<params::Id<SimConfig>>() {
            row.check(self)?;
        }
        self.turntable.check_steps()?;
        self.reset.check_fix_times(self.imu_rate_hz)
    }

    /// The configuration in SI, validated: what every consumer of a
    /// configuration value reads (datasheet units are converted here, once).
    pub fn si(&self) -> Result<SimSi> {
        self.validate()?;
        Ok(self.to_si())
    }

    /// Parses JSON; errors name the field and the value.
    pub fn from_json(s: &str) -> Result<Self> {
        serde_json::from_str(s).map_err(|e| Error::Parse {
            source_name: "JSON config".into(),
            reason: e.to_string(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Access, Kind};
    use serde_json::Value as Json;
    use std::collections::BTreeSet;

    /// The leaves of a serde form: `a.b` for tables, `a[i]` for array
    /// elements, an empty array as a leaf of its own.
    fn leaves(v: &Json, path: String, out: &mut BTreeSet<String>) {
        match v {
            Json::Object(m) => m.iter().for_each(|(k, x)| {
                let p = if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                };
                leaves(x, p, out)
            }),
            Json::Array(a) if !a.is_empty() => a
                .iter()
                .enumerate()
                .for_each(|(i, x)| leaves(x, format!("{path}[{i}]"), out)),
            _ => {
                out.insert(path);
            }
        }
    }

    #[test]
    fn the_rows_are_the_leaves_of_the_serde_form() {
        // With lists that hold something, so a list's elements are leaves too.
        let mut cfg = SimConfig::default();
        cfg.reset.fix_times_h = vec![1.0, 5.0];
        cfg.turntable.steps = vec![crate::turntable::StepConfig {
            gimbal: crate::turntable::Gimbal::Inner,
            angle_deg: 90.0,
            rate_deg_per_s: None,
            accel_deg_per_s2: None,
            dwell_s: None,
        }];
        for cfg in [SimConfig::default(), cfg] {
            let mut left = BTreeSet::new();
            leaves(
                &serde_json::to_value(&cfg).unwrap(),
                String::new(),
                &mut left,
            );
            let mut keys = BTreeSet::new();
            for row in SimConfig::table() {
                assert!(keys.insert(row.key.as_str()), "{} twice", row.key);
                let covered: Vec<String> = match row.access {
                    Access::Value { .. } => vec![row.key.clone()],
                    // A list or an opaque field: the field and what is in it.
                    Access::List(_) | Access::Opaque => left
                        .iter()
                        .filter(|k| *k == &row.key || k.starts_with(&format!("{}[", row.key)))
                        .cloned()
                        .collect(),
                };
                assert!(!covered.is_empty(), "row {} has no field", row.key);
                for k in covered {
                    assert!(left.remove(&k), "{k} is not a leaf");
                }
            }
            assert!(left.is_empty(), "fields without a row: {left:?}");
        }
    }

    #[test]
    fn fmu_names_and_value_references_are_unique_and_descriptions_ascii() {
        let mut names = BTreeSet::new();
        let mut vrs = BTreeSet::new();
        for f in SimConfig::table().iter().filter_map(|r| r.fmu) {
            assert!(
                names.insert(f.name) && vrs.insert(f.vr),
                "{} (vr {})",
                f.name,
                f.vr
            );
            assert!(
                f.description.is_ascii() && !f.description.is_empty(),
                "{}",
                f.name
            );
        }
        assert!(names.len() > 60, "{}", names.len());
    }

    #[test]
    fn the_defaults_pass_and_are_the_serde_defaults() {
        SimConfig::default().validate().unwrap();
        SimConfig::error_free().validate().unwrap();
        for row in SimConfig::table() {
            row.check(&SimConfig::default()).unwrap();
        }
        let from_empty: SimConfig = serde_json::from_str("{}").unwrap();
        assert_eq!(from_empty, SimConfig::default());
        let from_toml: SimConfig = toml::from_str("[gyro]\n[damping.log]\n").unwrap();
        assert_eq!(from_toml, SimConfig::default());
    }

    /// The next f64 above `x`.
    fn up(x: f64) -> f64 {
        if x == 0.0 {
            f64::from_bits(1)
        } else if x > 0.0 {
            f64::from_bits(x.to_bits() + 1)
        } else {
            f64::from_bits(x.to_bits() - 1)
        }
    }
    fn down(x: f64) -> f64 {
        -up(-x)
    }

    /// `cfg` with the row set to `x`, validated; Err(message) names the key
    /// and the value.
    fn with(row: &Param<SimConfig>, x: f64) -> std::result::Result<(), String> {
        let Access::Value { set, .. } = row.access else {
            unreachable!()
        };
        let mut cfg = SimConfig::default();
        set(&mut cfg, x);
        cfg.validate().map_err(|e| e.to_string())
    }

    #[test]
    fn each_bound_is_accepted_and_just_outside_is_refused_by_key_and_value() {
        let mut bounds = 0;
        for row in SimConfig::table() {
            let Access::Value { kind, get, .. } = row.access else {
                continue;
            };
            // Integers step by one; a value the type cannot hold is no test.
            let (below, above) = match kind {
                Kind::Real => (down as fn(f64) -> f64, up as fn(f64) -> f64),
                _ => (
                    (|x| x - 1.0) as fn(f64) -> f64,
                    (|x| x + 1.0) as fn(f64) -> f64,
                ),
            };
            let holds = |x: f64| {
                let Access::Value { set, .. } = row.access else {
                    unreachable!()
                };
                let mut cfg = SimConfig::default();
                set(&mut cfg, x);
                get(&cfg) == x
            };
            let refused = |x: f64| {
                let e = with(row, x).expect_err(&format!("{} = {x} accepted", row.key));
                assert!(
                    e.contains(&format!("`{}`", row.key))
                        && e.contains(&format!("got {}", crate::error::Num(x))),
                    "{e}"
                );
            };
            if let Some((lo, excluded)) = row.range.lower() {
                if excluded {
                    refused(lo);
                    with(row, above(lo)).unwrap_or_else(|e| panic!("{e}"));
                } else {
                    with(row, lo).unwrap_or_else(|e| panic!("{e}"));
                    if holds(below(lo)) {
                        refused(below(lo));
                    }
                }
                bounds += 1;
            }
            if let Some(hi) = row.range.upper() {
                with(row, hi).unwrap_or_else(|e| panic!("{e}"));
                refused(above(hi));
                bounds += 1;
            }
            if kind == Kind::Real {
                refused(f64::NAN);
                refused(f64::INFINITY);
            }
        }
        assert!(bounds > 50, "{bounds}");
        // A list's elements each in the range, named by index.
        let mut cfg = SimConfig::default();
        cfg.reset.fix_times_h = vec![2.0, 0.0];
        let e = cfg.validate().unwrap_err().to_string();
        assert!(
            e.contains("`reset.fix_times_h[1]`") && e.contains("got 0"),
            "{e}"
        );
    }

    #[test]
    fn the_si_view_is_each_value_times_its_factor() {
        let mut cfg = SimConfig::default();
        cfg.gyro.bias_deg_per_h = [0.1, -0.2, 0.3];
        cfg.gyro.g_sensitivity_deg_per_h_per_g[2][1] = 7.0;
        cfg.accel.misalignment_arcsec.zx = 11.0;
        cfg.reset.fix_times_h = vec![17.0, 21.0];
        let si = cfg.si().unwrap();
        let factor = |key: &str| {
            let row = SimConfig::table().iter().find(|r| r.key == key).unwrap();
            row.si_factor
        };
        use crate::units::*;
        assert_eq!(factor("gyro.bias_deg_per_h[2]"), DEG_PER_H);
        assert_eq!(
            si.gyro.bias_rad_s,
            [0.1 * DEG_PER_H, -0.2 * DEG_PER_H, 0.3 * DEG_PER_H]
        );
        assert_eq!(si.gyro.arw_rad_per_sqrt_s, 0.0007 * DEG_PER_SQRT_H);
        assert_eq!(
            si.gyro.g_sensitivity_rad_s_per_mps2[2][1],
            7.0 * DEG_PER_H_PER_G
        );
        assert_eq!(
            si.accel.misalignment_rad.zx,
            11.0 * factor("accel.misalignment_arcsec.zx")
        );
        assert_eq!(si.accel.vrw_mps_per_sqrt_s, 50.0 * UG_PER_SQRT_HZ);
        assert_eq!(si.turntable.encoder_noise_rad, 18.0 * ARCSEC);
        assert_eq!(si.turntable.rate_rad_s, 10.0 * DEG);
        assert_eq!(si.reset.fix_times_s, vec![17.0 * HOUR_S, 21.0 * HOUR_S]);
        assert_eq!(si.reset.kalman.initial_level_sigma_rad, 0.05 * ARCMIN);
        assert_eq!(factor("damping.ratio"), 1.0);
        assert_eq!(si.damping.ratio, 0.707);
        // si() refuses what validate() refuses.
        cfg.imu_rate_hz = 0.5;
        assert!(cfg.si().unwrap_err().to_string().contains("imu_rate_hz"));
    }
}
