//! The project's named trajectories, **defined once**: the Wuhan–Kaifeng
//! land-vehicle route of the paper's field test (§5) and the East China Sea
//! ship, and the registry [`KINDS`] of every kind of trajectory that
//! `Trajectory.fmu` offers (at rest, the two routes, CSV playback), each with
//! its `trajectory.kind` value, name and description.
//!
//! Scenario files name a trajectory by its name (`[truth] kind =
//! "wuhan_kaifeng"`, the same JSON for the C API): the `Serialize` and
//! `Deserialize` impls of [`TruthSourceConfig`] at the end of this file look
//! the names up here; the generic sources (stationary, CSV, route) are
//! [`super::source`]'s, which knows no names. `Trajectory.fmu` and `cargo
//! xtask ssp` read the same table.
//!
//! Both routes are a pure function of (duration, seed): the seed moves the
//! intermediate waypoints sideways (stream [`Stream::Route`]), the duration
//! scales the distance covered. A shortened Wuhan–Kaifeng run drives the same
//! fraction of the way north as the full 133-h run, with the same share of
//! time at rest, so short and full runs see the same kind of motion.

use super::source::{RouteConfig, RouteGenerator, Stop, Swing, SwingAxis, TruthSourceConfig};
use crate::error::{Error, Result};
use crate::rng::{Rng, Stream};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// How a kind of trajectory gets its truth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KindTruth {
    /// At rest at a position, height and heading the caller gives.
    Stationary,
    /// A named route.
    Route(RouteGenerator),
    /// Samples of a CSV file the caller names.
    Csv,
}

/// One kind of trajectory of the registry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kind {
    /// Its value of `Trajectory.fmu`'s Integer parameter `trajectory.kind`.
    pub value: i32,
    /// One line for the FMU's documentation.
    pub description: &'static str,
    pub truth: KindTruth,
}

impl Kind {
    /// Its name: `[truth] kind` in scenario files, the FMU's choice name.
    pub const fn name(&self) -> &'static str {
        match self.truth {
            KindTruth::Stationary => "stationary",
            KindTruth::Route(g) => g.name,
            KindTruth::Csv => "csv",
        }
    }
}

/// The Wuhan–Kaifeng field-test route ([`wuhan_kaifeng`], 133 h by default).
pub const WUHAN_KAIFENG: RouteGenerator = RouteGenerator {
    name: "wuhan_kaifeng",
    default_duration_h: WUHAN_KAIFENG_H,
    route: wuhan_kaifeng,
};

/// The East China Sea ship ([`ship`], 72 h by default).
pub const SHIP: RouteGenerator = RouteGenerator {
    name: "ship",
    default_duration_h: SHIP_H,
    route: ship,
};

/// THE registry of kinds of trajectory, in `trajectory.kind` order.
pub const KINDS: [Kind; 4] = [
    Kind {
        value: 0,
        description: "At rest at a given position, height and heading",
        truth: KindTruth::Stationary,
    },
    Kind {
        value: 1,
        description: "The Wuhan-Kaifeng field-test route (drins::truth::routes::wuhan_kaifeng)",
        truth: KindTruth::Route(WUHAN_KAIFENG),
    },
    Kind {
        value: 2,
        description: "The East China Sea ship (drins::truth::routes::ship)",
        truth: KindTruth::Route(SHIP),
    },
    Kind {
        value: 3,
        description: "A CSV file with the CLI's truth columns, linearly interpolated",
        truth: KindTruth::Csv,
    },
];

/// [`KINDS`] as (name, value, description), the shape of an FMU choice list.
pub const CHOICES: [(&str, i32, &str); KINDS.len()] = {
    let mut c = [("", 0, ""); KINDS.len()];
    let mut i = 0;
    while i < KINDS.len() {
        c[i] = (KINDS[i].name(), KINDS[i].value, KINDS[i].description);
        i += 1;
    }
    c
};

/// The kind with this `trajectory.kind` value.
pub fn by_value(value: i32) -> Option<&'static Kind> {
    KINDS.iter().find(|k| k.value == value)
}

/// The kind with this name.
pub fn by_name(name: &str) -> Option<&'static Kind> {
    KINDS.iter().find(|k| k.name() == name)
}

/// The kind of a named route (None if it is not in the registry).
pub fn kind_of(route: &RouteGenerator) -> Option<&'static Kind> {
    KINDS
        .iter()
        .find(|k| matches!(k.truth, KindTruth::Route(g) if g == *route))
}

/// The named route with this name.
pub fn route_by_name(name: &str) -> Option<RouteGenerator> {
    KINDS.iter().find_map(|k| match k.truth {
        KindTruth::Route(g) if g.name == name => Some(g),
        _ => None,
    })
}

/// Every `[truth] kind` of scenario files: the generic sources, then the
/// named routes.
pub fn scenario_kinds() -> Vec<&'static str> {
    let mut names = super::source::GENERIC_KINDS.to_vec();
    for k in &KINDS {
        if !names.contains(&k.name()) {
            names.push(k.name());
        }
    }
    names
}

/// `stationary = 0, wuhan_kaifeng = 1, …`: the registry for error messages.
pub fn value_list() -> String {
    KINDS
        .iter()
        .map(|k| format!("{} = {}", k.name(), k.value))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Start and end of the field test (paper §5), `[latitude, longitude]` deg.
pub const WUHAN_DEG: [f64; 2] = [30.3947, 114.3494];
pub const KAIFENG_DEG: [f64; 2] = [34.7920, 114.3680];
/// Length of the field test (h).
pub const WUHAN_KAIFENG_H: f64 = 133.0;
/// Height of the land route (m): the plain between Wuhan and Kaifeng.
pub const WUHAN_KAIFENG_HEIGHT_M: f64 = 25.0;
/// Intermediate waypoints of the land route; each is a stop (town, night).
const LAND_LEGS: usize = 12;
/// 1σ sideways offset of the land waypoints (m) at full length.
const LAND_JITTER_M: f64 = 6000.0;

/// Start of the ship run, `[latitude, longitude]` deg (East China Sea).
pub const SHIP_START_DEG: [f64; 2] = [30.0, 124.0];
/// Default length of the ship run (h).
pub const SHIP_H: f64 = 72.0;
/// Ship cruise speed (m/s, ≈ 14 kn).
const SHIP_SPEED_MPS: f64 = 7.2;
/// Length of one ship leg (m).
const SHIP_LEG_M: f64 = 60_000.0;

fn check_duration(field: &str, duration_h: f64) -> Result<()> {
    if duration_h.is_finite() && duration_h > 0.0 && duration_h <= 10_000.0 {
        Ok(())
    } else {
        Err(Error::config(
            field,
            format!("must be in (0, 10000] h, got {duration_h}"),
        ))
    }
}

/// The Wuhan–Kaifeng land vehicle over `duration_h` hours: a fraction
/// `min(1, duration_h / 133)` of the way from Wuhan to Kaifeng through
/// [`LAND_LEGS`] seeded waypoints, 60 km/h cruise, gentle road grade,
/// speed-gated roll/pitch swings, an initial stop and the rest of the time
/// spread evenly over stops at the waypoints; it arrives at `duration_h`.
pub fn wuhan_kaifeng(duration_h: f64, seed: u64) -> Result<RouteConfig> {
    check_duration("truth.duration_h", duration_h)?;
    let frac = (duration_h / WUHAN_KAIFENG_H).min(1.0);
    let end = [
        WUHAN_DEG[0] + frac * (KAIFENG_DEG[0] - WUHAN_DEG[0]),
        WUHAN_DEG[1] + frac * (KAIFENG_DEG[1] - WUHAN_DEG[1]),
    ];
    let mut rng = Rng::new(seed, Stream::Route);
    let lon_m = 111_000.0 * (WUHAN_DEG[0].to_radians()).cos();
    let mut waypoints = Vec::with_capacity(LAND_LEGS + 1);
    for i in 1..LAND_LEGS {
        let f = i as f64 / LAND_LEGS as f64;
        let side_m = LAND_JITTER_M * frac * rng.normal();
        waypoints.push([
            WUHAN_DEG[0] + f * (end[0] - WUHAN_DEG[0]),
            WUHAN_DEG[1] + f * (end[1] - WUHAN_DEG[1]) + side_m / lon_m,
        ]);
    }
    waypoints.push(end);
    let mut cfg = RouteConfig {
        start_deg: WUHAN_DEG,
        waypoints_deg: waypoints,
        height_m: WUHAN_KAIFENG_HEIGHT_M,
        cruise_speed_mps: 60.0 / 3.6,
        accel_mps2: 0.8,
        lateral_accel_mps2: 1.5,
        initial_stop_s: 0.0,
        stops: Vec::new(),
        grade_amplitude_m: 8.0,
        grade_wavelength_m: 4000.0,
        swings: vec![
            Swing {
                axis: SwingAxis::Roll,
                amplitude: 0.4,
                period_s: 3.1,
                phase_deg: 0.0,
            },
            Swing {
                axis: SwingAxis::Pitch,
                amplitude: 0.25,
                period_s: 2.3,
                phase_deg: 40.0,
            },
        ],
        swings_scale_with_speed: true,
    };
    // Driving time with the vehicle halting at every waypoint (each halt
    // splits a drive into two ramps), before any time at rest is added.
    let halts = |dwell_s: f64| -> Vec<Stop> {
        (0..LAND_LEGS - 1)
            .map(|w| Stop {
                waypoint: w,
                duration_s: dwell_s,
            })
            .collect()
    };
    cfg.stops = halts(0.0);
    let driving_s = super::source::Route::new(&cfg)?.duration_s();
    let rest_s = duration_h * 3600.0 - driving_s;
    if rest_s < 0.0 {
        return Err(Error::config(
            "truth.duration_h",
            format!("{duration_h} h is shorter than the driving time {driving_s:.0} s"),
        ));
    }
    // 5 % of the rest before moving off (alignment), the rest at the stops.
    cfg.initial_stop_s = 0.05 * rest_s;
    cfg.stops = halts(0.95 * rest_s / (LAND_LEGS - 1) as f64);
    Ok(cfg)
}

/// The ship over `duration_h` hours: legs of 60 km with seeded course changes
/// around north-east from [`SHIP_START_DEG`], ≈ 14 kn, wave-induced roll,
/// pitch and heave at sea (not gated by speed); still under way at `duration_h`.
pub fn ship(duration_h: f64, seed: u64) -> Result<RouteConfig> {
    check_duration("truth.duration_h", duration_h)?;
    let mut rng = Rng::new(seed, Stream::Route);
    let need_m = SHIP_SPEED_MPS * duration_h * 3600.0 * 1.05 + SHIP_LEG_M;
    let n = (need_m / SHIP_LEG_M).ceil() as usize;
    let (mut lat, mut lon) = (SHIP_START_DEG[0], SHIP_START_DEG[1]);
    let mut course_deg: f64 = 45.0;
    let mut waypoints = Vec::with_capacity(n);
    for _ in 0..n {
        // Course wanders around north-east and turns back toward the start
        // box (28–32 N, 122–127 E) when it leaves it.
        course_deg += 35.0 * rng.normal();
        let (s, c) = course_deg.to_radians().sin_cos();
        let mut nlat = lat + SHIP_LEG_M * c / 111_000.0;
        let mut nlon = lon + SHIP_LEG_M * s / (111_000.0 * lat.to_radians().cos());
        if !(28.0..=32.0).contains(&nlat) || !(122.0..=127.0).contains(&nlon) {
            course_deg += 180.0;
            let (s, c) = course_deg.to_radians().sin_cos();
            nlat = lat + SHIP_LEG_M * c / 111_000.0;
            nlon = lon + SHIP_LEG_M * s / (111_000.0 * lat.to_radians().cos());
        }
        lat = nlat;
        lon = nlon;
        waypoints.push([lat, lon]);
    }
    Ok(RouteConfig {
        start_deg: SHIP_START_DEG,
        waypoints_deg: waypoints,
        height_m: 0.0,
        cruise_speed_mps: SHIP_SPEED_MPS,
        accel_mps2: 0.05,
        lateral_accel_mps2: 0.1,
        initial_stop_s: 0.0,
        stops: Vec::new(),
        grade_amplitude_m: 0.0,
        grade_wavelength_m: 5000.0,
        swings: vec![
            Swing {
                axis: SwingAxis::Roll,
                amplitude: 3.0,
                period_s: 9.5,
                phase_deg: 0.0,
            },
            Swing {
                axis: SwingAxis::Roll,
                amplitude: 1.0,
                period_s: 13.7,
                phase_deg: 70.0,
            },
            Swing {
                axis: SwingAxis::Pitch,
                amplitude: 1.2,
                period_s: 6.8,
                phase_deg: 20.0,
            },
            Swing {
                axis: SwingAxis::Heave,
                amplitude: 0.6,
                period_s: 7.9,
                phase_deg: 110.0,
            },
        ],
        swings_scale_with_speed: false,
    })
}

/// Scenario syntax: a generic source is its variant's table (the derives of
/// [`TruthSourceConfig`]); a named route is `kind = <name>` with optional
/// `duration_h` (its default) and `seed` (1).
impl Serialize for TruthSourceConfig {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        match self {
            TruthSourceConfig::Named {
                generator,
                duration_h,
                seed,
            } => {
                let mut t = s.serialize_struct("TruthSourceConfig", 3)?;
                t.serialize_field("kind", generator.name)?;
                t.serialize_field("duration_h", duration_h)?;
                t.serialize_field("seed", seed)?;
                t.end()
            }
            generic => TruthSourceConfig::serialize(generic, s),
        }
    }
}

impl<'de> Deserialize<'de> for TruthSourceConfig {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        use buffer::Value;
        use serde::de::{Error as _, IntoDeserializer};
        let table = Value::deserialize(d)?;
        let kind = match table.field("kind") {
            Some(Value::Str(k)) => Some(k.clone()),
            _ => None,
        };
        let Some(kind) = kind else {
            // No kind, or not a string: the derive names the problem.
            return TruthSourceConfig::deserialize(table.into_deserializer());
        };
        if super::source::GENERIC_KINDS.contains(&kind.as_str()) {
            return TruthSourceConfig::deserialize(table.into_deserializer());
        }
        let Some(generator) = route_by_name(&kind) else {
            return Err(D::Error::custom(format!(
                "unknown truth kind `{kind}`, expected one of {}",
                scenario_kinds()
                    .iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        };
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Fields {
            duration_h: Option<f64>,
            seed: Option<u64>,
        }
        let f = Fields::deserialize(table.without("kind").into_deserializer())?;
        Ok(generator.config(
            f.duration_h.unwrap_or(generator.default_duration_h),
            f.seed.unwrap_or(1),
        ))
    }
}

/// A buffered serde value: the `[truth]` table is read once, its `kind`
/// looked up, then the table deserialized from here (as serde's internally
/// tagged enums do with their private buffer). Every value of TOML and JSON
/// keeps its type (u64 seeds, non-finite floats, null).
pub(crate) mod buffer {
    use serde::de::{self, Deserialize, Deserializer, IntoDeserializer, Visitor};
    use std::marker::PhantomData;

    #[derive(Debug, Clone, PartialEq)]
    pub enum Value {
        Unit,
        Bool(bool),
        I64(i64),
        U64(u64),
        F64(f64),
        Str(String),
        Seq(Vec<Value>),
        Map(Vec<(Value, Value)>),
    }

    impl Value {
        /// The value of a map's entry.
        pub fn field(&self, key: &str) -> Option<&Value> {
            match self {
                Value::Map(m) => m
                    .iter()
                    .find(|(k, _)| matches!(k, Value::Str(s) if s == key))
                    .map(|(_, v)| v),
                _ => None,
            }
        }

        /// The entries of a map whose keys are in `keys`, and the map of
        /// the others (anything but a map: nothing, and itself).
        pub fn split(self, keys: &[&str]) -> (Vec<(Value, Value)>, Value) {
            match self {
                Value::Map(m) => {
                    let (a, b) = m.into_iter().partition(
                        |(k, _)| matches!(k, Value::Str(s) if keys.contains(&s.as_str())),
                    );
                    (a, Value::Map(b))
                }
                v => (Vec::new(), v),
            }
        }

        /// True for a map without entries.
        pub fn is_empty_map(&self) -> bool {
            matches!(self, Value::Map(m) if m.is_empty())
        }

        /// A map without the entry `key` (anything else unchanged).
        pub fn without(self, key: &str) -> Value {
            match self {
                Value::Map(m) => Value::Map(
                    m.into_iter()
                        .filter(|(k, _)| !matches!(k, Value::Str(s) if s == key))
                        .collect(),
                ),
                v => v,
            }
        }
    }

    struct ValueVisitor;

    impl<'de> Visitor<'de> for ValueVisitor {
        type Value = Value;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a value")
        }
        fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
            Ok(Value::Bool(v))
        }
        fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
            Ok(Value::I64(v))
        }
        fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
            Ok(Value::U64(v))
        }
        fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
            Ok(Value::F64(v))
        }
        fn visit_str<E>(self, v: &str) -> Result<Value, E> {
            Ok(Value::Str(v.to_owned()))
        }
        fn visit_string<E>(self, v: String) -> Result<Value, E> {
            Ok(Value::Str(v))
        }
        fn visit_unit<E>(self) -> Result<Value, E> {
            Ok(Value::Unit)
        }
        fn visit_none<E>(self) -> Result<Value, E> {
            Ok(Value::Unit)
        }
        fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
            Value::deserialize(d)
        }
        fn visit_seq<A: de::SeqAccess<'de>>(self, mut a: A) -> Result<Value, A::Error> {
            let mut v = Vec::new();
            while let Some(x) = a.next_element()? {
                v.push(x);
            }
            Ok(Value::Seq(v))
        }
        fn visit_map<A: de::MapAccess<'de>>(self, mut a: A) -> Result<Value, A::Error> {
            let mut m = Vec::new();
            while let Some(e) = a.next_entry()? {
                m.push(e);
            }
            Ok(Value::Map(m))
        }
    }

    impl<'de> Deserialize<'de> for Value {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Value, D::Error> {
            d.deserialize_any(ValueVisitor)
        }
    }

    /// Deserializes from a buffered value, with the errors of the format
    /// it was read from.
    pub struct ValueDeserializer<E>(Value, PhantomData<E>);

    impl<'de, E: de::Error> IntoDeserializer<'de, E> for Value {
        type Deserializer = ValueDeserializer<E>;
        fn into_deserializer(self) -> ValueDeserializer<E> {
            ValueDeserializer(self, PhantomData)
        }
    }

    impl<'de, E: de::Error> Deserializer<'de> for ValueDeserializer<E> {
        type Error = E;
        fn deserialize_any<V: Visitor<'de>>(self, v: V) -> Result<V::Value, E> {
            match self.0 {
                Value::Unit => v.visit_unit(),
                Value::Bool(x) => v.visit_bool(x),
                Value::I64(x) => v.visit_i64(x),
                Value::U64(x) => v.visit_u64(x),
                Value::F64(x) => v.visit_f64(x),
                Value::Str(x) => v.visit_string(x),
                Value::Seq(x) => de::value::SeqDeserializer::new(x.into_iter()).deserialize_any(v),
                Value::Map(x) => de::value::MapDeserializer::new(x.into_iter()).deserialize_any(v),
            }
        }
        fn deserialize_option<V: Visitor<'de>>(self, v: V) -> Result<V::Value, E> {
            match self.0 {
                Value::Unit => v.visit_none(),
                _ => v.visit_some(self),
            }
        }
        fn deserialize_newtype_struct<V: Visitor<'de>>(
            self,
            _name: &'static str,
            v: V,
        ) -> Result<V::Value, E> {
            v.visit_newtype_struct(self)
        }
        fn deserialize_enum<V: Visitor<'de>>(
            self,
            _name: &'static str,
            _variants: &'static [&'static str],
            v: V,
        ) -> Result<V::Value, E> {
            match self.0 {
                Value::Str(s) => v.visit_enum(s.into_deserializer()),
                other => ValueDeserializer(other, PhantomData).deserialize_any(v),
            }
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
            bytes byte_buf unit unit_struct seq tuple tuple_struct map struct
            identifier ignored_any
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::source::Route;
    use super::*;

    #[test]
    fn land_route_arrives_at_kaifeng_at_the_end_of_the_full_run() {
        let r = Route::new(&wuhan_kaifeng(WUHAN_KAIFENG_H, 1).unwrap()).unwrap();
        assert!((r.duration_s() - WUHAN_KAIFENG_H * 3600.0).abs() < 1e-3);
        let end = r.sample(WUHAN_KAIFENG_H * 3600.0 + 1.0);
        assert!((end.lat_rad.to_degrees() - KAIFENG_DEG[0]).abs() < 1e-9);
        assert!((end.lon_rad.to_degrees() - KAIFENG_DEG[1]).abs() < 1e-9);
        let start = r.sample(0.0);
        assert!((start.lat_rad.to_degrees() - WUHAN_DEG[0]).abs() < 1e-12);
        assert!(
            r.length_m() > 480e3 && r.length_m() < 560e3,
            "{}",
            r.length_m()
        );
    }

    #[test]
    fn shortened_land_route_scales_and_seed_replays() {
        let a = wuhan_kaifeng(2.0, 7).unwrap();
        let b = wuhan_kaifeng(2.0, 7).unwrap();
        let c = wuhan_kaifeng(2.0, 8).unwrap();
        assert_eq!(a.waypoints_deg, b.waypoints_deg);
        assert_ne!(a.waypoints_deg, c.waypoints_deg);
        let r = Route::new(&a).unwrap();
        assert!((r.duration_s() - 7200.0).abs() < 1e-3);
        assert!(
            r.length_m() > 5e3 && r.length_m() < 12e3,
            "{}",
            r.length_m()
        );
        assert!(wuhan_kaifeng(0.0, 1).is_err());
        assert!(wuhan_kaifeng(f64::NAN, 1)
            .unwrap_err()
            .to_string()
            .contains("truth.duration_h"));
    }

    #[test]
    fn scenario_files_name_the_routes() {
        use super::super::source::TruthSource;
        let cfg: TruthSourceConfig =
            toml::from_str("kind = \"wuhan_kaifeng\"\nduration_h = 2.0\nseed = 3").unwrap();
        assert_eq!(cfg, WUHAN_KAIFENG.config(2.0, 3));
        let src = TruthSource::new(&cfg).unwrap();
        let direct = Route::new(&wuhan_kaifeng(2.0, 3).unwrap()).unwrap();
        assert_eq!(src.sample(1800.0).lat_rad, direct.sample(1800.0).lat_rad);
        let cfg: TruthSourceConfig = toml::from_str("kind = \"ship\"").unwrap();
        assert_eq!(cfg, SHIP.config(SHIP_H, 1));
        let e = toml::from_str::<TruthSourceConfig>("kind = \"ship\"\nspeed = 3")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("unknown field `speed`, expected `duration_h` or `seed`"),
            "{e}"
        );
        let e = toml::from_str::<TruthSourceConfig>("kind = \"ship\"\nseed = -1")
            .unwrap_err()
            .to_string();
        assert!(e.contains("-1"), "{e}");
        // JSON (the C API): a u64 seed beyond i64, an integer duration.
        let cfg: TruthSourceConfig = serde_json::from_str(
            r#"{"seed": 18446744073709551615, "kind": "ship", "duration_h": 3}"#,
        )
        .unwrap();
        assert_eq!(cfg, SHIP.config(3.0, u64::MAX));
    }

    #[test]
    fn unknown_kinds_list_every_kind() {
        for text in ["kind = \"train\"", "kind = \"train\"\nseed = 1"] {
            let e = toml::from_str::<TruthSourceConfig>(text)
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(
                    "unknown truth kind `train`, expected one of `stationary`, `csv`, `route`, `wuhan_kaifeng`, `ship`"
                ),
                "{e}"
            );
        }
        let e = toml::from_str::<TruthSourceConfig>("seed = 1")
            .unwrap_err()
            .to_string();
        assert!(e.contains("missing field `kind`"), "{e}");
    }

    #[test]
    fn generic_kinds_parse_and_fail_as_the_derive_says() {
        let cfg: TruthSourceConfig = toml::from_str(
            "kind = \"stationary\"\nlatitude_deg = 30.0\nlongitude_deg = 114.0\nheading_deg = nan",
        )
        .unwrap();
        let TruthSourceConfig::Stationary { heading_deg, .. } = cfg else {
            panic!("{cfg:?}")
        };
        assert!(heading_deg.is_nan());
        for (text, want) in [
            ("kind = \"stationary\"\nlatitude_deg = 30.0", "missing field `longitude_deg`"),
            ("kind = \"csv\"\npath = \"a.csv\"\nrows = 3", "unknown field `rows`"),
            ("kind = \"route\"\nstart_deg = [30.0, 114.0]\nwaypoints_deg = [[30.1, 114.0]]\nswings = [{ axis = \"yaw\", amplitude = 1.0, period_s = 2.0 }]", "unknown variant `yaw`"),
            ("kind = \"route\"\nstart_deg = [30.0]\nwaypoints_deg = [[30.1, 114.0]]", "invalid length 1"),
        ] {
            let e = toml::from_str::<TruthSourceConfig>(text)
                .unwrap_err()
                .to_string();
            assert!(e.contains(want), "{text}: {e}");
        }
        let e = serde_json::from_str::<TruthSourceConfig>(
            r#"{"kind": "stationary", "latitude_deg": null, "longitude_deg": 1}"#,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("invalid type: null, expected f64"), "{e}");
    }

    #[test]
    fn every_source_writes_back_to_itself() {
        let mut route = None;
        for text in [
            "kind = \"stationary\"\nlatitude_deg = 30.0\nlongitude_deg = 114.0\n",
            "kind = \"csv\"\npath = \"a.csv\"\n",
            "kind = \"route\"\nstart_deg = [30.0, 114.0]\nwaypoints_deg = [[30.1, 114.0]]\nswings = [{ axis = \"roll\", amplitude = 1.0, period_s = 2.0 }]\n",
            "kind = \"wuhan_kaifeng\"\nduration_h = 5.0\nseed = 2\n",
            "kind = \"ship\"\nduration_h = 72.0\nseed = 1\n",
        ] {
            let cfg: TruthSourceConfig = toml::from_str(text).unwrap();
            if matches!(cfg, TruthSourceConfig::Route(_)) {
                route = Some(cfg.clone());
            }
            let again: TruthSourceConfig = toml::from_str(&toml::to_string(&cfg).unwrap()).unwrap();
            assert_eq!(again, cfg, "{text}");
            let json: TruthSourceConfig =
                serde_json::from_str(&serde_json::to_string(&cfg).unwrap()).unwrap();
            assert_eq!(json, cfg, "{text}");
        }
        // A named route is written as the file says it (the default filled in).
        let cfg: TruthSourceConfig = toml::from_str("kind = \"ship\"").unwrap();
        assert_eq!(
            toml::to_string(&cfg).unwrap(),
            "kind = \"ship\"\nduration_h = 72.0\nseed = 1\n"
        );
        assert!(route.is_some());
    }

    #[test]
    fn the_registry_is_consistent() {
        let mut values = std::collections::HashSet::new();
        let mut names = std::collections::HashSet::new();
        for (i, k) in KINDS.iter().enumerate() {
            assert!(values.insert(k.value) && names.insert(k.name()), "{k:?}");
            assert_eq!(by_value(k.value), Some(k));
            assert_eq!(by_name(k.name()), Some(k));
            assert_eq!(CHOICES[i], (k.name(), k.value, k.description));
            // Every kind is a `[truth] kind` of scenario files.
            assert!(scenario_kinds().contains(&k.name()), "{k:?}");
            if let KindTruth::Route(g) = k.truth {
                assert_eq!(kind_of(&g), Some(k));
                assert_eq!(route_by_name(g.name), Some(g));
                let text = format!("kind = \"{}\"", g.name);
                let cfg: TruthSourceConfig = toml::from_str(&text).unwrap();
                assert_eq!(cfg, g.config(g.default_duration_h, 1));
            }
        }
        // The values are 0, 1, …: the FMU's range is the registry's.
        let mut v: Vec<i32> = values.into_iter().collect();
        v.sort();
        assert_eq!(v, (0..KINDS.len() as i32).collect::<Vec<_>>());
        assert_eq!(by_value(KINDS.len() as i32), None);
        assert_eq!(
            value_list(),
            "stationary = 0, wuhan_kaifeng = 1, ship = 2, csv = 3"
        );
        // Stationary and CSV are the generic sources of the same name.
        let stationary: TruthSourceConfig =
            toml::from_str("kind = \"stationary\"\nlatitude_deg = 1.0\nlongitude_deg = 2.0")
                .unwrap();
        assert!(matches!(stationary, TruthSourceConfig::Stationary { .. }));
        assert_eq!(by_name("stationary").unwrap().truth, KindTruth::Stationary);
        let csv: TruthSourceConfig = toml::from_str("kind = \"csv\"\npath = \"x\"").unwrap();
        assert!(matches!(csv, TruthSourceConfig::Csv { .. }));
        assert_eq!(by_name("csv").unwrap().truth, KindTruth::Csv);
        assert!(by_name("route").is_none(), "route is a scenario kind only");
    }

    #[test]
    fn named_routes_sample_the_same_bits_as_the_reference() {
        use super::super::source::tests::check_sample_bits;
        for seed in 1..=3 {
            check_sample_bits(&wuhan_kaifeng(5.0, seed).unwrap());
        }
        check_sample_bits(&wuhan_kaifeng(133.0, 1).unwrap());
        check_sample_bits(&ship(3.0, 1).unwrap());
    }

    #[test]
    fn ship_is_under_way_for_the_whole_run_and_stays_at_sea() {
        let cfg = ship(SHIP_H, 1).unwrap();
        let r = Route::new(&cfg).unwrap();
        assert!(r.duration_s() > SHIP_H * 3600.0);
        for w in &cfg.waypoints_deg {
            assert!(
                (27.0..=33.0).contains(&w[0]) && (121.0..=128.0).contains(&w[1]),
                "{w:?}"
            );
        }
        let s = r.sample(10.0 * 3600.0);
        let speed = s.v_eb_n[0].hypot(s.v_eb_n[1]);
        assert!(speed > 1.0, "{speed}");
    }
}
