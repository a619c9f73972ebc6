//! Scenario files (TOML or JSON): the run, the truth source and the simulator
//! configuration, in one serde schema shared by the CLI and the C API.
//!
//! ```toml
//! [run]
//! duration_h = 72.0          # run length (h)
//! comm_step_s = 1.0          # truth sample spacing handed to the core (s)
//! output_interval_s = 60.0   # results CSV decimation (s)
//!
//! [truth]
//! kind = "stationary"        # or "csv" (path = ...), "route" (see RouteConfig) or a named
//!                            # trajectory of truth::routes::KINDS: "wuhan_kaifeng", "ship"
//!                            # (duration_h = its default, seed = 1)
//! latitude_deg = 30.3947
//! longitude_deg = 114.3494
//! # frame = "local_ned"      # the frame of a CSV table's columns and of the nav.* outputs
//! # origin_latitude_deg = 63.43   (also origin_longitude_deg, origin_height_m, derive_velocity:
//! #                                truth::FrameConfig)
//!
//! [sim]
//! seed = 1
//! gyro = { arw_deg_per_sqrt_h = 0.003 }
//! reset = { method = "tpr", fix_times_h = [17.0, 21.0] }
//! ```

use crate::config::SimConfig;
use crate::error::{Error, Result};
use crate::limits;
use crate::params;
use crate::truth::source::{TruthSource, TruthSourceConfig};
use crate::truth::FrameConfig;
use serde::{Deserialize, Serialize};

fn d_duration() -> f64 {
    24.0
}
fn d_comm() -> f64 {
    1.0
}
fn d_out() -> f64 {
    60.0
}

/// Run control.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// Run length (h). Default 24.
    #[serde(default = "d_duration")]
    pub duration_h: f64,
    /// Spacing of the truth samples handed to the core (s). Default 1.
    #[serde(default = "d_comm")]
    pub comm_step_s: f64,
    /// Results CSV decimation (s). Default 60.
    #[serde(default = "d_out")]
    pub output_interval_s: f64,
}

impl Default for RunConfig {
    fn default() -> Self {
        RunConfig {
            duration_h: d_duration(),
            comm_step_s: d_comm(),
            output_interval_s: d_out(),
        }
    }
}

/// A whole scenario.
///
/// The truth frame (`frame`, `origin_latitude_deg`, `origin_longitude_deg`,
/// `origin_height_m`, `derive_velocity`: the rows of [`FrameConfig`]) is
/// written in `[truth]`, next to the source it describes, and kept in the
/// simulator configuration (`sim.truth`, where the output table and the FMU
/// read it); a scenario written back has it as `[sim.truth]`, which is read
/// too. Given in both places it is refused.
#[derive(Debug, Clone, Serialize, Default)]
pub struct Scenario {
    #[serde(default)]
    pub run: RunConfig,
    #[serde(default)]
    pub truth: TruthSourceConfig,
    #[serde(default)]
    pub sim: SimConfig,
}

impl<'de> Deserialize<'de> for Scenario {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use crate::truth::routes::buffer::Value;
        use serde::de::{Error as _, IntoDeserializer};
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Raw {
            #[serde(default)]
            run: RunConfig,
            truth: Option<Value>,
            #[serde(default)]
            sim: SimConfig,
        }
        let Raw {
            run,
            truth,
            mut sim,
        } = Raw::deserialize(d)?;
        let keys: Vec<String> = params::rows::<params::Id<FrameConfig>>()
            .into_iter()
            .map(|r| r.key)
            .collect();
        let keys: Vec<&str> = keys.iter().map(String::as_str).collect();
        let truth = match truth {
            None => TruthSourceConfig::default(),
            Some(table) => {
                let (frame, rest) = table.split(&keys);
                if !frame.is_empty() {
                    if sim.truth != FrameConfig::default() {
                        return Err(D::Error::custom(
                            "the truth frame is given twice, in [truth] and in [sim.truth]: keep the one in [truth]",
                        ));
                    }
                    sim.truth = FrameConfig::deserialize(Value::Map(frame).into_deserializer())?;
                }
                if rest.is_empty_map() {
                    Self::default_truth(&sim.truth)
                } else {
                    // The trait's (the registry's names too), not the derive's inherent one.
                    <TruthSourceConfig as Deserialize>::deserialize(rest.into_deserializer())?
                }
            }
        };
        Ok(Scenario { run, truth, sim })
    }
}

impl Scenario {
    /// The truth source of a `[truth]` table that has only frame keys: at
    /// rest at the origin of a local frame, the default otherwise.
    fn default_truth(frame: &FrameConfig) -> TruthSourceConfig {
        if frame.frame.is_local() {
            TruthSourceConfig::Stationary {
                latitude_deg: frame.origin_latitude_deg,
                longitude_deg: frame.origin_longitude_deg,
                height_m: frame.origin_height_m,
                roll_deg: 0.0,
                pitch_deg: 0.0,
                heading_deg: 0.0,
            }
        } else {
            TruthSourceConfig::default()
        }
    }

    /// The scenario's truth source, in its frame (a CSV table's columns are
    /// those of `[truth] frame`): what the runner, the C API and the
    /// covariance analysis sample.
    pub fn truth_source(&self) -> Result<TruthSource> {
        TruthSource::in_frame(&self.truth, &self.sim.truth)
    }

    /// Parses TOML.
    pub fn from_toml(text: &str, source_name: &str) -> Result<Self> {
        let s: Scenario = toml::from_str(text).map_err(|e| Error::Parse {
            source_name: source_name.into(),
            reason: e.to_string(),
        })?;
        s.validate()?;
        Ok(s)
    }

    /// Parses JSON.
    pub fn from_json(text: &str, source_name: &str) -> Result<Self> {
        let parse = |reason: String| Error::Parse {
            source_name: source_name.into(),
            reason,
        };
        // A scenario is an object; serde would also take a JSON array as a
        // struct by position (`[]` = all defaults), which is never meant. A
        // key twice is refused (`Strict`), as TOML refuses it.
        let Strict(value) = serde_json::from_str(text).map_err(|e| parse(e.to_string()))?;
        if !value.is_object() {
            return Err(parse(format!(
                "expected a JSON object {{\"run\": …, \"truth\": …, \"sim\": …}} but the document is {}",
                match value {
                    serde_json::Value::Array(_) => "an array",
                    serde_json::Value::String(_) => "a string",
                    serde_json::Value::Number(_) => "a number",
                    serde_json::Value::Bool(_) => "a boolean",
                    _ => "null",
                }
            )));
        }
        let s: Scenario = serde_json::from_value(value).map_err(|e| parse(e.to_string()))?;
        s.validate()?;
        Ok(s)
    }

    /// Reads a `.toml` or `.json` file.
    pub fn from_path(path: &str) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::Parse {
            source_name: path.into(),
            reason: e.to_string(),
        })?;
        if path.ends_with(".json") {
            Self::from_json(&text, path)
        } else {
            Self::from_toml(&text, path)
        }
    }

    pub fn validate(&self) -> Result<()> {
        let r = &self.run;
        for (f, v) in [
            ("run.duration_h", r.duration_h),
            ("run.comm_step_s", r.comm_step_s),
            ("run.output_interval_s", r.output_interval_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::config(f, format!("must be positive, got {v}")));
            }
        }
        if r.duration_h > limits::MAX_DURATION_H {
            return Err(Error::config(
                "run.duration_h",
                format!(
                    "{} h is more than the limit of {} h",
                    r.duration_h,
                    limits::MAX_DURATION_H
                ),
            ));
        }
        if r.comm_step_s < limits::MIN_COMM_STEP_S {
            return Err(Error::config(
                "run.comm_step_s",
                format!(
                    "{} s is below the minimum of {} s",
                    r.comm_step_s,
                    limits::MIN_COMM_STEP_S
                ),
            ));
        }
        self.sim.validate()?;
        let duration_s = r.duration_h * crate::units::HOUR_S;
        let comm_ticks = r.comm_step_s.min(duration_s) * self.sim.imu_rate_hz;
        if comm_ticks > limits::MAX_TICKS_PER_CALL as f64 {
            return Err(Error::config(
                "run.comm_step_s",
                format!(
                    "{} s is {comm_ticks:.3e} IMU ticks per step, more than the limit of {}",
                    r.comm_step_s,
                    limits::MAX_TICKS_PER_CALL
                ),
            ));
        }
        let steps = duration_s / r.comm_step_s;
        if steps > limits::MAX_COMM_STEPS {
            return Err(Error::config(
                "run.comm_step_s",
                format!(
                    "{} s over {} h is {steps:.3e} communication steps, more than the limit of {:e}",
                    r.comm_step_s,
                    r.duration_h,
                    limits::MAX_COMM_STEPS
                ),
            ));
        }
        let ticks = duration_s * self.sim.imu_rate_hz;
        if ticks > limits::MAX_RUN_TICKS {
            return Err(Error::config(
                "run.duration_h",
                format!(
                    "{} h at {} Hz is {ticks:.3e} IMU ticks, more than the limit of {:e}",
                    r.duration_h,
                    self.sim.imu_rate_hz,
                    limits::MAX_RUN_TICKS
                ),
            ));
        }
        Ok(())
    }
}

/// A JSON value read with no object key twice: serde_json's own `Value`
/// keeps the last of a repeated key, silently; this refuses it by name
/// (serde_json adds the line and column). Otherwise the same value.
struct Strict(serde_json::Value);

impl<'de> Deserialize<'de> for Strict {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        d.deserialize_any(StrictVisitor).map(Strict)
    }
}

struct StrictVisitor;

impl<'de> serde::de::Visitor<'de> for StrictVisitor {
    type Value = serde_json::Value;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> std::result::Result<Self::Value, E> {
        Ok(v.into())
    }
    fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E> {
        Ok(v.into())
    }
    fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E> {
        Ok(v.into())
    }
    fn visit_f64<E>(self, v: f64) -> std::result::Result<Self::Value, E> {
        Ok(serde_json::Number::from_f64(v).map_or(serde_json::Value::Null, Into::into))
    }
    fn visit_str<E>(self, v: &str) -> std::result::Result<Self::Value, E> {
        Ok(v.into())
    }
    fn visit_string<E>(self, v: String) -> std::result::Result<Self::Value, E> {
        Ok(v.into())
    }
    fn visit_unit<E>(self) -> std::result::Result<Self::Value, E> {
        Ok(serde_json::Value::Null)
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(
        self,
        mut seq: A,
    ) -> std::result::Result<Self::Value, A::Error> {
        let mut v = Vec::new();
        while let Some(Strict(x)) = seq.next_element()? {
            v.push(x);
        }
        Ok(v.into())
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(
        self,
        mut map: A,
    ) -> std::result::Result<Self::Value, A::Error> {
        let mut m = serde_json::Map::new();
        while let Some(k) = map.next_key::<String>()? {
            if m.contains_key(&k) {
                return Err(serde::de::Error::custom(format!(
                    "duplicate key `{k}` (each key once)"
                )));
            }
            let Strict(x) = map.next_value()?;
            m.insert(k, x);
        }
        Ok(m.into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_parse_from_empty() {
        let s = Scenario::from_toml("", "empty").unwrap();
        assert_eq!(s.sim.imu_rate_hz, 200.0);
        assert_eq!(s.sim.gyro.bias_sigma_deg_per_h, 0.005);
        assert_eq!(s.sim.accel.vrw_ug_per_sqrt_hz, 50.0);
        assert!(s.sim.damping.enabled && (s.sim.damping.ratio - 0.707).abs() < 1e-12);
    }

    #[test]
    fn unknown_field_is_named() {
        let e = Scenario::from_toml("[sim.gyro]\nbias_sigma = 1.0\n", "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("bias_sigma"), "{e}");
        let e = Scenario::from_toml("[sim]\nimu_rate_hz = \"fast\"\n", "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("imu_rate_hz") || e.contains("fast"), "{e}");
    }

    #[test]
    fn unknown_scheme_is_named() {
        let e = Scenario::from_toml("[sim.turntable]\nscheme = \"triple_axis\"\n", "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("triple_axis"), "{e}");
    }

    #[test]
    fn non_positive_rate_is_named() {
        let e = Scenario::from_toml("[sim]\nimu_rate_hz = 0.0\n", "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("imu_rate_hz") && e.contains('0'), "{e}");
    }

    #[test]
    fn route_parses_with_kind_tag() {
        let s = Scenario::from_toml(
            "[truth]\nkind = \"route\"\nstart_deg = [30.0, 114.0]\nwaypoints_deg = [[30.1, 114.0]]\n",
            "r.toml",
        )
        .unwrap();
        assert!(matches!(s.truth, TruthSourceConfig::Route(_)));
        let e = Scenario::from_toml("[truth]\nkind = \"route\"\nstart_deg = [30.0, 114.0]\nwaypoints_deg = [[30.1, 114.0]]\nspeed = 3\n", "r.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("speed"), "{e}");
    }

    #[test]
    fn the_truth_frame_is_read_from_truth_and_kept_in_sim() {
        use crate::truth::Frame;
        let text = "[truth]\nkind = \"csv\"\npath = \"v.csv\"\nframe = \"local_ned\"\n\
                    origin_latitude_deg = 63.4\norigin_longitude_deg = 10.4\nderive_velocity = true\n";
        let s = Scenario::from_toml(text, "s.toml").unwrap();
        assert_eq!(s.sim.truth.frame, Frame::LocalNed);
        assert_eq!(
            (s.sim.truth.origin_latitude_deg, s.sim.truth.derive_velocity),
            (63.4, true)
        );
        assert_eq!(
            s.truth,
            TruthSourceConfig::Csv {
                path: "v.csv".into()
            }
        );
        // Written back it is [sim.truth], which reads the same.
        let back = Scenario::from_toml(&toml::to_string(&s).unwrap(), "w").unwrap();
        assert_eq!(back.sim, s.sim);
        // Given twice: refused; an unknown frame: named.
        let twice = format!("{text}[sim.truth]\nframe = \"local_enu\"\n");
        let e = Scenario::from_toml(&twice, "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("[truth]") && e.contains("[sim.truth]"), "{e}");
        let e = Scenario::from_json(r#"{"truth": {"frame": "ecef"}}"#, "s.json")
            .unwrap_err()
            .to_string();
        assert!(e.contains("ecef") && e.contains("local_ned"), "{e}");
        let e = Scenario::from_json(
            r#"{"truth": {"frame": "local_ned", "origin_latitude_deg": 95}}"#,
            "s.json",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("truth.origin_latitude_deg") && e.contains("95"),
            "{e}"
        );
        // Frame keys alone: a local frame's default source is at rest at its origin.
        let s = Scenario::from_json(
            r#"{"truth": {"frame": "local_enu", "origin_latitude_deg": 1.5, "origin_longitude_deg": 2.5}}"#,
            "s.json",
        )
        .unwrap();
        assert!(matches!(
            s.truth,
            TruthSourceConfig::Stationary { latitude_deg, longitude_deg, .. }
                if latitude_deg == 1.5 && longitude_deg == 2.5
        ));
        let s = Scenario::from_json(r#"{"truth": {}}"#, "s.json").unwrap();
        assert_eq!(s.truth, TruthSourceConfig::default());
    }

    #[test]
    fn named_truth_parses_from_toml_and_json_and_writes_back() {
        use crate::truth::routes::WUHAN_KAIFENG;
        let toml_text = "[truth]\nkind = \"wuhan_kaifeng\"\nduration_h = 2.0\nseed = 4\n";
        let a = Scenario::from_toml(toml_text, "s.toml").unwrap();
        let b = Scenario::from_json(
            r#"{"truth": {"kind": "wuhan_kaifeng", "duration_h": 2.0, "seed": 4}}"#,
            "s.json",
        )
        .unwrap();
        assert_eq!(a.truth, WUHAN_KAIFENG.config(2.0, 4));
        assert_eq!(b.truth, a.truth);
        let written = toml::to_string(&a).unwrap();
        assert!(written.contains(toml_text), "{written}");
        assert_eq!(Scenario::from_toml(&written, "w").unwrap().truth, a.truth);
        let e = Scenario::from_toml("[truth]\nkind = \"wuhan\"\n", "s.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("s.toml") && e.contains("`wuhan`"), "{e}");
    }
}
