//! The parameter table: every configuration parameter declared once.
//!
//! A configuration struct ([`SimConfig`](crate::SimConfig) and the structs it
//! nests) is one `params!` invocation, and each of its fields one entry:
//!
//! ```text
//! /// Constant bias, 1σ per axis (deg/h). Default 0.005.
//! bias_sigma_deg_per_h: f64 = 0.005 => bias_sigma_rad_s * DEG_PER_H, value {
//!     range: Range::at_least(0.0),
//!     fmu: (Sensors, "gyro.bias_sigma", 100, "deg/h", "Gyro constant bias, 1 sigma per axis (drawn per run)"),
//! };
//! ```
//!
//! that is: the field, its type and default; the field of the SI view and the
//! factor that takes the value there; the kind of row with its range; and, if
//! the FMU has it, its FMU variable (group, name, value reference, unit or `-`,
//! one-line ASCII description). From that one entry the macro derives
//! - the serde field and its default (the struct is `#[serde(default)]`, its
//!   [`Default`] lists the defaults; unknown fields are rejected),
//! - its rows of the table ([`Param`]): the scenario key (the serde path,
//!   `gyro.bias_deg_per_h[0]`), the kind, the range, the SI factor, the FMU
//!   variable and the accessors; [`SimConfig::validate`](crate::SimConfig::validate)
//!   checks every row's range and then calls the rules that span fields, and
//!   drins-fmu builds its parameter variables from the same rows,
//! - the SI view (the `…Si` struct and `to_si`): every value times its factor,
//!   once, as `value * FACTOR` (element by element for arrays).
//!
//! Kinds of rows:
//! - `value { range: …, fmu: (…), }`: one scalar ([`Value`]: `f64`, `bool`,
//!   `u64`, `usize`, or a choice enum made one with `choice!`);
//! - `array { range: …, elements: { [0] fmu (…), [1] fmu (…), … }, }`: a fixed
//!   array of `f64` (`[i][j]` for a matrix), one row and FMU variable per element;
//! - `nested {}`: a struct declared with `params!` itself, its keys under this one's;
//! - `list { range: …, }`: a `Vec<f64>` whose elements each have the range (no FMU
//!   variable: FMI 2.0 has no arrays);
//! - `opaque {}`: a field checked by a rule of its struct (the custom turntable steps).
//!
//! `range` and `fmu` may be left out (no bound but finiteness; no FMU variable).
//! A row cannot lack its field (it is made from it) and every field has its
//! rows; the tests check that the table's keys are exactly the leaves of the
//! serde form.

use crate::error::{Error, Result};
use std::marker::PhantomData;

/// One item of a choice: (name in scenario files, FMU value, one-line ASCII description).
pub type Item = (&'static str, i32, &'static str);

/// What a scalar row holds, as the FMU types it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    /// An Integer with a closed list of values.
    Choice(&'static [Item]),
}

/// A scalar parameter type: its [`Kind`] and its value as an `f64` (the FMU
/// value of a choice, 0/1 of a Boolean).
pub trait Value: Sized {
    const KIND: Kind;
    fn to_f64(&self) -> f64;
    /// The value of `v`; None if `v` is none of the type's (a choice value
    /// without an item).
    fn from_f64(v: f64) -> Option<Self>;
}

impl Value for f64 {
    const KIND: Kind = Kind::Real;
    fn to_f64(&self) -> f64 {
        *self
    }
    fn from_f64(v: f64) -> Option<Self> {
        Some(v)
    }
}

impl Value for bool {
    const KIND: Kind = Kind::Boolean;
    fn to_f64(&self) -> f64 {
        if *self {
            1.0
        } else {
            0.0
        }
    }
    fn from_f64(v: f64) -> Option<Self> {
        Some(v != 0.0)
    }
}

impl Value for u64 {
    const KIND: Kind = Kind::Integer;
    fn to_f64(&self) -> f64 {
        *self as f64
    }
    fn from_f64(v: f64) -> Option<Self> {
        Some(v as u64)
    }
}

impl Value for usize {
    const KIND: Kind = Kind::Integer;
    fn to_f64(&self) -> f64 {
        *self as f64
    }
    fn from_f64(v: f64) -> Option<Self> {
        Some(v as usize)
    }
}

/// The SI view of a value: `self * factor` for a number (element by element
/// for arrays and lists), the value itself for what has no unit, the `…Si`
/// struct of a configuration struct. The conversion only: the validated view
/// is [`SimConfig::si`](crate::SimConfig::si).
pub trait ToSi {
    type Si;
    fn scaled(&self, factor: f64) -> Self::Si;
}

impl ToSi for f64 {
    type Si = f64;
    fn scaled(&self, factor: f64) -> f64 {
        *self * factor
    }
}

macro_rules! unitless {
    ($($t:ty),*) => {
        $(impl ToSi for $t {
            type Si = $t;
            fn scaled(&self, _: f64) -> $t {
                *self
            }
        })*
    };
}
unitless!(bool, u64, usize);

impl<T: ToSi, const N: usize> ToSi for [T; N] {
    type Si = [T::Si; N];
    fn scaled(&self, factor: f64) -> Self::Si {
        self.each_ref().map(|x| x.scaled(factor))
    }
}

impl<T: ToSi> ToSi for Vec<T> {
    type Si = Vec<T::Si>;
    fn scaled(&self, factor: f64) -> Self::Si {
        self.iter().map(|x| x.scaled(factor)).collect()
    }
}

/// The accepted values of a row. Reals must also be finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower bound and whether it is excluded.
    min: Option<(f64, bool)>,
    max: Option<f64>,
    /// The minimum the FMU declares (and enforces) for an excluded lower
    /// bound: FMI 2.0 has no exclusive bounds.
    fmi_min: Option<f64>,
    /// Why the bound is there, appended to the message.
    because: Option<&'static str>,
}

impl Range {
    /// No bound (a Real must still be finite).
    pub const ANY: Range = Range {
        min: None,
        max: None,
        fmi_min: None,
        because: None,
    };
    /// `lo <= x`.
    pub const fn at_least(lo: f64) -> Range {
        Range {
            min: Some((lo, false)),
            ..Range::ANY
        }
    }
    /// `lo < x`.
    pub const fn above(lo: f64) -> Range {
        Range {
            min: Some((lo, true)),
            ..Range::ANY
        }
    }
    /// `lo <= x <= hi`.
    pub const fn within(lo: f64, hi: f64) -> Range {
        Range {
            min: Some((lo, false)),
            max: Some(hi),
            ..Range::ANY
        }
    }
    /// `|x| <= limit`.
    pub const fn symmetric(limit: f64) -> Range {
        Range::within(-limit, limit)
    }
    /// The minimum the FMU declares for an excluded lower bound.
    pub const fn fmi_min(self, min: f64) -> Range {
        Range {
            fmi_min: Some(min),
            ..self
        }
    }
    /// The reason of the bound, for the message.
    pub const fn because(self, why: &'static str) -> Range {
        Range {
            because: Some(why),
            ..self
        }
    }

    /// The lower bound and whether it is excluded.
    pub fn lower(&self) -> Option<(f64, bool)> {
        self.min
    }
    pub fn upper(&self) -> Option<f64> {
        self.max
    }

    /// (min, max) as the FMU declares them: an excluded lower bound becomes
    /// its `fmi_min` (none without one: the core then refuses the bound itself).
    pub fn fmi_bounds(&self) -> (Option<f64>, Option<f64>) {
        let min = match self.min {
            Some((lo, false)) => Some(lo),
            Some((_, true)) => self.fmi_min,
            None => None,
        };
        (min, self.max)
    }

    pub fn contains(&self, kind: Kind, x: f64) -> bool {
        (kind != Kind::Real || x.is_finite())
            && match self.min {
                Some((lo, true)) => x > lo,
                Some((lo, false)) => x >= lo,
                None => true,
            }
            && self.max.is_none_or(|hi| x <= hi)
    }

    /// "finite and >= 0", "in [1, 100000]", …
    fn describe(&self, kind: Kind) -> String {
        let bound = match (self.min, self.max) {
            (Some((lo, false)), Some(hi)) => Some(format!("in [{lo}, {hi}]")),
            (Some((lo, true)), Some(hi)) => Some(format!("in ({lo}, {hi}]")),
            (Some((lo, false)), None) => Some(format!(">= {lo}")),
            (Some((lo, true)), None) => Some(format!("> {lo}")),
            (None, Some(hi)) => Some(format!("<= {hi}")),
            (None, None) => None,
        };
        match (kind == Kind::Real, bound) {
            (true, Some(b)) => format!("finite and {b}"),
            (true, None) => "finite".into(),
            (false, Some(b)) => b,
            (false, None) => "any value".into(),
        }
    }

    /// Ok if `x` is in the range, else the error naming `key` and `x`.
    pub fn check(&self, key: &str, kind: Kind, x: f64) -> Result<()> {
        if self.contains(kind, x) {
            return Ok(());
        }
        let why = self.because.map(|w| format!(" ({w})")).unwrap_or_default();
        Err(Error::config(
            key,
            format!(
                "must be {}, got {}{why}",
                self.describe(kind),
                crate::error::Num(x)
            ),
        ))
    }
}

/// Where a parameter appears among the FMU's parameters: ModelVariables lists
/// them group by group in this order, each group's rows in the order of the
/// table (the core's, then the FMU's own).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Group {
    /// The frame of the truth inputs and the origin of the local frames.
    Frame,
    /// The Table 1 values as 1σ draws, the fixed biases, the Gauss-Markov terms.
    Sensors,
    /// The fixed calibration residuals (scale factors, misalignments, K_g).
    Calibration,
    Imu,
    Turntable,
    Alignment,
    Damping,
    /// The reset method and the FMU's scheduled-fix slots.
    Reset,
    Fixes,
    Seed,
    /// The FMU's own `metrics.*` parameters.
    Metrics,
    Plausibility,
}

/// The FMU variable of a row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fmu {
    pub group: Group,
    pub name: &'static str,
    pub vr: u32,
    /// The FMU unit (declared in the FMU's unit definitions).
    pub unit: Option<&'static str>,
    /// One line, ASCII.
    pub description: &'static str,
}

/// How a row reaches its value in a root `R`.
pub enum Access<R: 'static> {
    /// A scalar, as an `f64` ([`Value`]); `set` ignores a value that is none
    /// of the type's.
    Value {
        kind: Kind,
        get: fn(&R) -> f64,
        set: fn(&mut R, f64),
    },
    /// A list of Reals, each in the row's range.
    List(fn(&R) -> &[f64]),
    /// A field its struct's own rule checks.
    Opaque,
}

impl<R> Clone for Access<R> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<R> Copy for Access<R> {}

/// One row of the table: a leaf of the configuration.
pub struct Param<R: 'static> {
    /// The scenario key: the serde path below `[sim]`.
    pub key: String,
    pub range: Range,
    /// The factor of the SI view (1 where the value is already SI or has no unit).
    pub si_factor: f64,
    pub fmu: Option<Fmu>,
    pub access: Access<R>,
}

impl<R> Param<R> {
    /// Checks the row's value(s) in `r` against its range.
    pub fn check(&self, r: &R) -> Result<()> {
        match self.access {
            Access::Value { kind, get, .. } => self.range.check(&self.key, kind, get(r)),
            Access::List(get) => get(r).iter().enumerate().try_for_each(|(i, x)| {
                self.range
                    .check(&format!("{}[{i}]", self.key), Kind::Real, *x)
            }),
            Access::Opaque => Ok(()),
        }
    }
}

/// A path from a root `Root` to a part `Target` of it (a configuration struct).
pub trait Lens: 'static {
    type Root: 'static;
    type Target: 'static;
    fn get(r: &Self::Root) -> &Self::Target;
    fn get_mut(r: &mut Self::Root) -> &mut Self::Target;
}

/// The root itself.
pub struct Id<T>(PhantomData<T>);

impl<T: 'static> Lens for Id<T> {
    type Root = T;
    type Target = T;
    fn get(r: &T) -> &T {
        r
    }
    fn get_mut(r: &mut T) -> &mut T {
        r
    }
}

/// `A`, then `B`.
pub struct Then<A, B>(PhantomData<(A, B)>);

impl<A: Lens, B: Lens<Root = A::Target>> Lens for Then<A, B> {
    type Root = A::Root;
    type Target = B::Target;
    fn get(r: &A::Root) -> &B::Target {
        B::get(A::get(r))
    }
    fn get_mut(r: &mut A::Root) -> &mut B::Target {
        B::get_mut(A::get_mut(r))
    }
}

/// A configuration struct declared with `params!`: its rows, reached
/// through `L` from a root, with keys under `prefix`.
pub trait Params: 'static {
    fn collect<L: Lens<Target = Self>>(prefix: &str, out: &mut Vec<Param<L::Root>>);
}

/// Every row of the configuration `L` leads to, in declaration order: the
/// accessors of each read and write `L::Root` (drins-fmu passes its own
/// parameter set).
pub fn rows<L: Lens>() -> Vec<Param<L::Root>>
where
    L::Target: Params,
{
    let mut out = Vec::new();
    L::Target::collect::<L>("", &mut out);
    out
}

/// Declares a configuration struct, its SI view and its rows (module docs).
macro_rules! params {
    (
        $(#[$meta:meta])*
        pub struct $name:ident => $si_name:ident {
            $(
                $(#[$fmeta:meta])*
                $field:ident: $ty:ty = $default:expr => $si:ident $(* $factor:expr)?, $kind:ident $spec:tt;
            )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, ::serde::Serialize, ::serde::Deserialize)]
        #[serde(deny_unknown_fields, default)]
        pub struct $name {
            $($(#[$fmeta])* pub $field: $ty,)*
        }

        impl Default for $name {
            fn default() -> Self {
                $name { $($field: $default,)* }
            }
        }

        #[doc = concat!("The SI view of [`", stringify!($name), "`] (its `to_si`): each value times its factor, once.")]
        #[derive(Debug, Clone, PartialEq)]
        #[non_exhaustive]
        pub struct $si_name {
            $(
                #[doc = concat!("`", stringify!($field), "`", $(" × `", stringify!($factor), "`",)?)]
                pub $si: <$ty as $crate::params::ToSi>::Si,
            )*
        }

        impl $name {
            /// The SI view of the values (of a validated configuration; what
            /// is outside the crate reaches it through `SimConfig::si`).
            #[allow(dead_code, clippy::wrong_self_convention)]
            pub(crate) fn to_si(&self) -> $si_name {
                $crate::params::ToSi::scaled(self, 1.0)
            }
        }

        impl $crate::params::ToSi for $name {
            type Si = $si_name;
            fn scaled(&self, _: f64) -> $si_name {
                $si_name {
                    $($si: $crate::params::ToSi::scaled(&self.$field, $crate::params::factor!($($factor)?)),)*
                }
            }
        }

        impl $crate::params::Params for $name {
            fn collect<L: $crate::params::Lens<Target = Self>>(
                prefix: &str,
                out: &mut Vec<$crate::params::Param<L::Root>>,
            ) {
                $($crate::params::row!(L, $name, prefix, out, $field: $ty, ($($factor)?), $kind $spec);)*
            }
        }
    };
}
pub(crate) use params;

/// The SI factor of an entry: 1 when it has none.
macro_rules! factor {
    () => {
        1.0
    };
    ($k:expr) => {
        $k
    };
}
pub(crate) use factor;

/// The range of an entry: [`Range::ANY`] when it has none.
macro_rules! range {
    () => {
        $crate::params::Range::ANY
    };
    ($r:expr) => {
        $r
    };
}
pub(crate) use range;

/// The FMU variable of an entry, if it has one.
macro_rules! fmu {
    () => {
        None
    };
    (($group:ident, $name:literal, $vr:literal, -, $desc:literal)) => {
        Some($crate::params::Fmu {
            group: $crate::params::Group::$group,
            name: $name,
            vr: $vr,
            unit: None,
            description: $desc,
        })
    };
    (($group:ident, $name:literal, $vr:literal, $unit:literal, $desc:literal)) => {
        Some($crate::params::Fmu {
            group: $crate::params::Group::$group,
            name: $name,
            vr: $vr,
            unit: Some($unit),
            description: $desc,
        })
    };
}
pub(crate) use fmu;

/// The rows of one entry of `params!`, by kind.
macro_rules! row {
    ($L:ident, $S:ident, $prefix:ident, $out:ident, $field:ident: $ty:ty, ($($factor:expr)?),
     value { $(range: $range:expr,)? $(fmu: $fmu:tt,)? }) => {
        $out.push($crate::params::Param {
            key: format!("{}{}", $prefix, stringify!($field)),
            range: $crate::params::range!($($range)?),
            si_factor: $crate::params::factor!($($factor)?),
            fmu: $crate::params::fmu!($($fmu)?),
            access: $crate::params::Access::Value {
                kind: <$ty as $crate::params::Value>::KIND,
                get: |r| $crate::params::Value::to_f64(&$L::get(r).$field),
                set: |r, v| {
                    if let Some(x) = $crate::params::Value::from_f64(v) {
                        $L::get_mut(r).$field = x;
                    }
                },
            },
        });
    };
    ($L:ident, $S:ident, $prefix:ident, $out:ident, $field:ident: $ty:ty, ($($factor:expr)?),
     array { $(range: $range:expr,)? elements: { $($([$i:literal])+ $(fmu $fmu:tt)?),+ $(,)? }, }) => {{
        let range = $crate::params::range!($($range)?);
        let si_factor = $crate::params::factor!($($factor)?);
        $(
            let mut key = format!("{}{}", $prefix, stringify!($field));
            $(key.push_str(&format!("[{}]", $i));)+
            $out.push($crate::params::Param {
                key,
                range,
                si_factor,
                fmu: $crate::params::fmu!($($fmu)?),
                access: $crate::params::Access::Value {
                    kind: $crate::params::Kind::Real,
                    get: |r| $L::get(r).$field$([$i])+,
                    set: |r, v| $L::get_mut(r).$field$([$i])+ = v,
                },
            });
        )+
    }};
    ($L:ident, $S:ident, $prefix:ident, $out:ident, $field:ident: $ty:ty, (), nested {}) => {{
        struct Field;
        impl $crate::params::Lens for Field {
            type Root = $S;
            type Target = $ty;
            fn get(r: &$S) -> &$ty {
                &r.$field
            }
            fn get_mut(r: &mut $S) -> &mut $ty {
                &mut r.$field
            }
        }
        <$ty as $crate::params::Params>::collect::<$crate::params::Then<$L, Field>>(
            &format!("{}{}.", $prefix, stringify!($field)),
            $out,
        );
    }};
    ($L:ident, $S:ident, $prefix:ident, $out:ident, $field:ident: $ty:ty, ($($factor:expr)?),
     list { $(range: $range:expr,)? }) => {
        $out.push($crate::params::Param {
            key: format!("{}{}", $prefix, stringify!($field)),
            range: $crate::params::range!($($range)?),
            si_factor: $crate::params::factor!($($factor)?),
            fmu: None,
            access: $crate::params::Access::List(|r| $L::get(r).$field.as_slice()),
        });
    };
    ($L:ident, $S:ident, $prefix:ident, $out:ident, $field:ident: $ty:ty, (), opaque {}) => {
        $out.push($crate::params::Param {
            key: format!("{}{}", $prefix, stringify!($field)),
            range: $crate::params::Range::ANY,
            si_factor: 1.0,
            fmu: None,
            access: $crate::params::Access::Opaque,
        });
    };
}
pub(crate) use row;

/// Makes an enum a choice parameter: [`Value`] (the FMU value of its
/// `spec()`, the items of the listed variants — those the FMU offers — from
/// their `spec()`s) and [`ToSi`] (itself). The enum needs a `const fn
/// spec(self)` with `name`, `value` and `description`.
macro_rules! choice {
    ($t:ty, $offered:expr) => {
        impl $crate::params::Value for $t {
            const KIND: $crate::params::Kind = $crate::params::Kind::Choice(&{
                let offered = $offered;
                let mut items: [$crate::params::Item; $offered.len()] =
                    [("", 0, ""); $offered.len()];
                let mut i = 0;
                while i < offered.len() {
                    let s = offered[i].spec();
                    items[i] = (s.name, s.value, s.description);
                    i += 1;
                }
                items
            });
            fn to_f64(&self) -> f64 {
                f64::from(self.spec().value)
            }
            fn from_f64(v: f64) -> Option<Self> {
                $offered
                    .into_iter()
                    .find(|x| f64::from(x.spec().value) == v)
            }
        }
        impl $crate::params::ToSi for $t {
            type Si = $t;
            fn scaled(&self, _: f64) -> $t {
                *self
            }
        }
    };
}
pub(crate) use choice;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_check_and_name_the_key_and_value() {
        let r = Range::at_least(0.0);
        assert!(r.check("a.b", Kind::Real, 0.0).is_ok());
        let e = r.check("a.b", Kind::Real, -0.5).unwrap_err().to_string();
        assert!(
            e.contains("`a.b`") && e.contains("-0.5") && e.contains(">= 0"),
            "{e}"
        );
        let e = r
            .check("a.b", Kind::Real, f64::NAN)
            .unwrap_err()
            .to_string();
        assert!(e.contains("finite") && e.contains("NaN"), "{e}");
        let e = r
            .check("a.b", Kind::Real, f64::INFINITY)
            .unwrap_err()
            .to_string();
        assert!(e.contains("inf"), "{e}");
        let p = Range::above(0.0).fmi_min(1e-3);
        assert!(p.check("p", Kind::Real, 0.0).is_err() && p.check("p", Kind::Real, 1e-9).is_ok());
        assert_eq!(p.fmi_bounds(), (Some(1e-3), None));
        assert_eq!(Range::above(0.0).fmi_bounds(), (None, None));
        let w = Range::within(1.0, 5.0).because("why");
        assert_eq!(w.fmi_bounds(), (Some(1.0), Some(5.0)));
        let e = w.check("w", Kind::Real, 6.0).unwrap_err().to_string();
        assert!(e.contains("in [1, 5]") && e.contains("got 6 (why)"), "{e}");
        // Integers need no finiteness: any value of the type passes ANY.
        assert!(Range::ANY.check("i", Kind::Integer, 1e300).is_ok());
        let e = Range::at_least(2.0)
            .check("n", Kind::Integer, 1.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("must be >= 2, got 1"), "{e}");
    }

    #[test]
    fn si_of_arrays_is_element_by_element() {
        let m = [[1.0, 2.0], [3.0, 4.0]];
        assert_eq!(m.scaled(0.1), [[0.1, 2.0 * 0.1], [3.0 * 0.1, 4.0 * 0.1]]);
        assert_eq!(vec![2.0].scaled(3600.0), vec![7200.0]);
        assert!(true.scaled(5.0));
    }
}
