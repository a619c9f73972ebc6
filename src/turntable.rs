//! Dual-axis turntable: inner azimuth gimbal (about z_s) and outer roll gimbal
//! (about the vehicle forward axis y_b), C_s^b = R_y(outer)·R_z(inner), with
//! angle encoders and rotation schedules (docs/conventions.md#rotation-schemes).
//!
//! A schedule is a cyclic list of steps; each step turns one gimbal by a signed
//! angle with a trapezoidal rate profile (acceleration ramp, constant rate,
//! deceleration ramp) and then dwells. Gimbal angles are exact functions of
//! time, C¹ (continuous rate), so the gimbal rates enter the sensed angular
//! rate through the ideal IMU.

use crate::error::{Error, Result};
use crate::params::{params, Kind, Range, ToSi};
use crate::rng::{counter_normal, Stream};
use crate::units::{ARCSEC, DEG};
use serde::{Deserialize, Serialize};

/// Which gimbal a step turns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Gimbal {
    /// Azimuth gimbal, about z_s.
    Inner,
    /// Roll gimbal, about the vehicle forward axis y_b.
    Outer,
}

/// Built-in rotation schemes (their descriptions: [`Scheme::spec`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Scheme {
    /// Turntable locked: a strapdown INS.
    None,
    /// Azimuth +180, −180, −180, +180.
    #[serde(rename = "single_axis_4")]
    SingleAxis4,
    /// The "improved 16-position" dual-axis scheme of docs/conventions.md#the-16-position-scheme.
    #[serde(rename = "dual_axis_16")]
    DualAxis16,
    /// The user-defined `steps` list.
    Custom,
}

/// The description of one rotation scheme.
#[derive(Debug, Clone, Copy)]
pub struct SchemeSpec {
    pub scheme: Scheme,
    /// The name in scenario files.
    pub name: &'static str,
    /// The FMU Integer value (= the position in [`Scheme::ALL`]).
    pub value: i32,
    /// One line, ASCII (the FMU's choice list).
    pub description: &'static str,
}

impl Scheme {
    /// Every scheme, in the order of their values.
    pub const ALL: [Scheme; 4] = [
        Scheme::None,
        Scheme::SingleAxis4,
        Scheme::DualAxis16,
        Scheme::Custom,
    ];

    /// The description of the scheme (the only `match` over the schemes
    /// besides their step lists, [`builtin_steps`]).
    pub const fn spec(self) -> SchemeSpec {
        let (name, value, description) = match self {
            Scheme::None => ("none", 0, "Turntable locked: strapdown INS"),
            Scheme::SingleAxis4 => ("single_axis_4", 1, "Azimuth +180, -180, -180, +180"),
            Scheme::DualAxis16 => ("dual_axis_16", 2, "Improved 16-position dual-axis scheme"),
            Scheme::Custom => ("custom", 3, "The steps list of the scenario file"),
        };
        SchemeSpec {
            scheme: self,
            name,
            value,
            description,
        }
    }

    pub const fn name(self) -> &'static str {
        self.spec().name
    }
}

// The values are positions in ALL.
const _: () = {
    let mut i = 0;
    while i < Scheme::ALL.len() {
        assert!(Scheme::ALL[i].spec().value == i as i32);
        i += 1;
    }
};

// `turntable.scheme` of the FMU: every scheme but `custom`, whose steps are a
// list (a scenario file's).
crate::params::choice!(
    Scheme,
    [Scheme::None, Scheme::SingleAxis4, Scheme::DualAxis16]
);

/// One user-defined step; rate, acceleration and dwell default to the
/// turntable-wide values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepConfig {
    pub gimbal: Gimbal,
    /// Signed rotation angle (deg).
    pub angle_deg: f64,
    pub rate_deg_per_s: Option<f64>,
    pub accel_deg_per_s2: Option<f64>,
    pub dwell_s: Option<f64>,
}

/// A [`StepConfig`] in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepSi {
    pub gimbal: Gimbal,
    pub angle_rad: f64,
    pub rate_rad_s: Option<f64>,
    pub accel_rad_s2: Option<f64>,
    pub dwell_s: Option<f64>,
}

impl ToSi for StepConfig {
    type Si = StepSi;
    fn scaled(&self, _: f64) -> StepSi {
        StepSi {
            gimbal: self.gimbal,
            angle_rad: self.angle_deg * DEG,
            rate_rad_s: self.rate_deg_per_s.map(|r| r * DEG),
            accel_rad_s2: self.accel_deg_per_s2.map(|a| a * DEG),
            dwell_s: self.dwell_s,
        }
    }
}

params! {
    /// Turntable configuration.
    pub struct TurntableConfig => TurntableSi {
        /// `none`, `single_axis_4`, `dual_axis_16` (default) or `custom`.
        scheme: Scheme = Scheme::DualAxis16 => scheme, value {
            fmu: (Turntable, "turntable.scheme", 120, -, "Rotation scheme"),
        };
        /// Constant rotation rate (deg/s), default 10.
        rate_deg_per_s: f64 = 10.0 => rate_rad_s * DEG, value {
            range: POSITIVE,
            fmu: (Turntable, "turntable.rate", 121, "deg/s", "Gimbal rotation rate"),
        };
        /// Rotation acceleration (deg/s²), default 10.
        accel_deg_per_s2: f64 = 10.0 => accel_rad_s2 * DEG, value {
            range: POSITIVE,
            fmu: (Turntable, "turntable.accel", 122, "deg/s2", "Gimbal rotation acceleration"),
        };
        /// Dwell after each rotation (s), default 180.
        dwell_s: f64 = 180.0 => dwell_s, value {
            range: Range::at_least(0.0),
            fmu: (Turntable, "turntable.dwell", 123, "s", "Dwell after each rotation"),
        };
        /// Encoder angle noise, 1σ (arcsec), default 18 (Table 1).
        encoder_noise_arcsec: f64 = 18.0 => encoder_noise_rad * ARCSEC, value {
            range: Range::at_least(0.0),
            fmu: (Turntable, "turntable.encoder_noise", 124, "arcsec", "Encoder angle noise, 1 sigma"),
        };
        /// Steps of the `custom` scheme (checked by [`TurntableConfig::check_steps`]).
        steps: Vec<StepConfig> = Vec::new() => steps, opaque {};
    }
}

/// A rate or an acceleration: positive (the FMU declares 1e-3 as its minimum).
const POSITIVE: Range = Range::above(0.0).fmi_min(1e-3);

impl TurntableConfig {
    /// The rules on the `custom` steps (the table checks the turntable-wide
    /// values): each step's angle finite, its own rate and acceleration
    /// positive and its dwell >= 0; then the schedule they make
    /// ([`Turntable::new`]: `custom` needs a step, a cycle takes time).
    pub fn check_steps(&self) -> Result<()> {
        if self.scheme == Scheme::Custom {
            for (i, s) in self.steps.iter().enumerate() {
                let f = |n: &str| format!("turntable.steps[{i}].{n}");
                Range::ANY.check(&f("angle_deg"), Kind::Real, s.angle_deg)?;
                for (n, v, range) in [
                    ("rate_deg_per_s", s.rate_deg_per_s, POSITIVE),
                    ("accel_deg_per_s2", s.accel_deg_per_s2, POSITIVE),
                    ("dwell_s", s.dwell_s, Range::at_least(0.0)),
                ] {
                    if let Some(v) = v {
                        range.check(&f(n), Kind::Real, v)?;
                    }
                }
            }
        }
        Turntable::new(&self.to_si(), 0).map(drop)
    }
}

/// The built-in step lists as (gimbal, angle in deg).
pub fn builtin_steps(scheme: Scheme) -> Vec<(Gimbal, f64)> {
    use Gimbal::{Inner as I, Outer as O};
    match scheme {
        Scheme::None | Scheme::Custom => vec![],
        Scheme::SingleAxis4 => vec![(I, 180.0), (I, -180.0), (I, -180.0), (I, 180.0)],
        // Gimbal angles after each step (docs/conventions.md#the-16-position-scheme):
        // inner 180 180 360 360 360 540 540 720 720 540 540 360 180 180 0 0
        // outer   0 180 180   0 -180 -180 0   0 180 180   0   0   0 -180 -180 0
        Scheme::DualAxis16 => vec![
            (I, 180.0),
            (O, 180.0),
            (I, 180.0),
            (O, -180.0),
            (O, -180.0),
            (I, 180.0),
            (O, 180.0),
            (I, 180.0),
            (O, 180.0),
            (I, -180.0),
            (O, -180.0),
            (I, -180.0),
            (I, -180.0),
            (O, -180.0),
            (I, -180.0),
            (O, 180.0),
        ],
    }
}

/// A step, resolved to SI with its timing.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
struct Step {
    gimbal: Gimbal,
    angle_rad: f64,
    accel_rad_s2: f64,
    peak_rate_rad_s: f64,
    ramp_s: f64,
    move_s: f64,
    t_start_s: f64,
    /// Gimbal angles (inner, outer) before this step, within one cycle.
    before: [f64; 2],
}

/// The turntable: schedule + encoders. Angles are pure functions of time.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Turntable {
    steps: Vec<Step>,
    period_s: f64,
    /// Net (inner, outer) change over one cycle (0 for the built-ins).
    net: [f64; 2],
    encoder_sigma_rad: f64,
    seed: u64,
}

/// Gimbal angles at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GimbalAngles {
    pub inner_rad: f64,
    pub outer_rad: f64,
    /// Index of the schedule step in progress or last completed (0-based);
    /// 0 for a locked turntable.
    pub position: u32,
}

impl Turntable {
    /// The turntable of a validated configuration's SI view (the step values
    /// are checked by [`TurntableConfig::check_steps`], which calls this for
    /// the schedule's own rules: `custom` needs a step, a cycle takes time).
    pub fn new(cfg: &TurntableSi, seed: u64) -> Result<Self> {
        // (gimbal, angle rad, rate rad/s, acceleration rad/s², dwell s)
        let raw: Vec<(Gimbal, f64, f64, f64, f64)> = if cfg.scheme == Scheme::Custom {
            if cfg.steps.is_empty() {
                return Err(Error::config(
                    "turntable.steps",
                    "scheme `custom` needs at least one step",
                ));
            }
            cfg.steps
                .iter()
                .map(|s| {
                    (
                        s.gimbal,
                        s.angle_rad,
                        s.rate_rad_s.unwrap_or(cfg.rate_rad_s),
                        s.accel_rad_s2.unwrap_or(cfg.accel_rad_s2),
                        s.dwell_s.unwrap_or(cfg.dwell_s),
                    )
                })
                .collect()
        } else {
            builtin_steps(cfg.scheme)
                .into_iter()
                .map(|(g, a)| (g, a * DEG, cfg.rate_rad_s, cfg.accel_rad_s2, cfg.dwell_s))
                .collect()
        };
        let mut steps = Vec::with_capacity(raw.len());
        let mut t = 0.0;
        let mut angles = [0.0, 0.0];
        for (gimbal, angle_rad, rate_rad_s, accel_rad_s2, dwell) in raw {
            let peak = rate_rad_s.min((angle_rad.abs() * accel_rad_s2).sqrt());
            let ramp_s = peak / accel_rad_s2;
            let move_s = if peak > 0.0 {
                2.0 * ramp_s + (angle_rad.abs() - peak * ramp_s) / peak
            } else {
                0.0
            };
            steps.push(Step {
                gimbal,
                angle_rad,
                accel_rad_s2,
                peak_rate_rad_s: peak,
                ramp_s,
                move_s,
                t_start_s: t,
                before: angles,
            });
            angles[gimbal as usize] += angle_rad;
            t += move_s + dwell;
        }
        if !steps.is_empty() && !(t > 0.0) {
            return Err(Error::config("turntable", "schedule has zero duration"));
        }
        Ok(Turntable {
            steps,
            period_s: t,
            net: angles,
            encoder_sigma_rad: cfg.encoder_noise_rad,
            seed,
        })
    }

    /// Duration of one full cycle of the schedule (s); 0 when locked.
    pub fn period_s(&self) -> f64 {
        self.period_s
    }

    /// Number of steps of the schedule.
    pub fn step_count(&self) -> usize {
        self.steps.len()
    }

    /// True gimbal angles at `t_s` (time since the start of the run).
    #[inline]
    pub fn angles(&self, t_s: f64) -> GimbalAngles {
        self.angles_near(t_s, u32::MAX)
    }

    /// [`angles`](Self::angles) with a guess of the step in progress (the
    /// previous tick's `position`): when `hint` is that step the search of the
    /// schedule is skipped. The result is identical to `angles(t_s)` for any hint.
    #[inline(always)]
    pub fn angles_near(&self, t_s: f64, hint: u32) -> GimbalAngles {
        self.angles_and_dwell_end(t_s, hint).0
    }

    /// [`angles_near`](Self::angles_near) and, from the same lookup of the
    /// schedule, [`dwell_until`](Self::dwell_until)`(t_s)`: the end of the
    /// dwell in progress (+∞ for a locked table), `None` while a gimbal turns.
    #[inline(always)]
    pub fn angles_and_dwell_end(&self, t_s: f64, hint: u32) -> (GimbalAngles, Option<f64>) {
        if self.steps.is_empty() {
            let locked = GimbalAngles {
                inner_rad: 0.0,
                outer_rad: 0.0,
                position: 0,
            };
            return (locked, Some(f64::INFINITY));
        }
        let q = t_s / self.period_s;
        // floor(q) without a libm call (exact for |q| < 2⁶³; NaN stays NaN below).
        let tq = q as i64 as f64;
        let cycles = if q.abs() < 9.0e18 {
            if tq > q {
                tq - 1.0
            } else {
                tq
            }
        } else {
            q.floor()
        };
        let tc = t_s - cycles * self.period_s;
        let h = hint as usize;
        let idx = if h < self.steps.len()
            && self.steps[h].t_start_s <= tc
            && self.steps.get(h + 1).is_none_or(|n| n.t_start_s > tc)
        {
            h
        } else {
            self.steps
                .partition_point(|s| s.t_start_s <= tc)
                .saturating_sub(1)
        };
        let s = &self.steps[idx];
        let tau = tc - s.t_start_s;
        let a = s.angle_rad.abs();
        let moved = if tau >= s.move_s {
            a
        } else if tau < s.ramp_s {
            0.5 * s.accel_rad_s2 * tau * tau
        } else if tau < s.move_s - s.ramp_s {
            0.5 * s.peak_rate_rad_s * s.ramp_s + s.peak_rate_rad_s * (tau - s.ramp_s)
        } else {
            let r = s.move_s - tau;
            a - 0.5 * s.accel_rad_s2 * r * r
        };
        let mut ang = [
            s.before[0] + cycles * self.net[0],
            s.before[1] + cycles * self.net[1],
        ];
        ang[s.gimbal as usize] += moved * s.angle_rad.signum();
        let dwell_end = (tau >= s.move_s).then(|| {
            let next = self
                .steps
                .get(idx + 1)
                .map_or(self.period_s, |n| n.t_start_s);
            cycles * self.period_s + next
        });
        let g = GimbalAngles {
            inner_rad: ang[0],
            outer_rad: ang[1],
            position: idx as u32,
        };
        (g, dwell_end)
    }

    /// When both gimbals stand still at `t_s` (a dwell), the time the dwell
    /// ends (the start of the next step; +∞ for a locked table); `None` while
    /// a gimbal turns.
    pub fn dwell_until(&self, t_s: f64) -> Option<f64> {
        self.angles_and_dwell_end(t_s, u32::MAX).1
    }

    /// Encoder readings at tick `tick`: true angles plus white encoder noise.
    /// The noise is a pure function of (seed, tick), so reading it never
    /// perturbs any other random stream.
    pub fn measured(&self, truth: &GimbalAngles, tick: u64) -> GimbalAngles {
        if self.encoder_sigma_rad == 0.0 {
            return *truth;
        }
        GimbalAngles {
            inner_rad: truth.inner_rad
                + self.encoder_sigma_rad * counter_normal(self.seed, Stream::Encoder, 2 * tick),
            outer_rad: truth.outer_rad
                + self.encoder_sigma_rad * counter_normal(self.seed, Stream::Encoder, 2 * tick + 1),
            position: truth.position,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::q_s_b_from_gimbals;
    use nalgebra::Matrix3;

    fn table_16() -> Turntable {
        Turntable::new(&TurntableConfig::default().to_si(), 1).unwrap()
    }

    #[test]
    fn sixteen_positions_match_the_table_and_return_to_zero() {
        let tt = table_16();
        let inner = [
            180, 180, 360, 360, 360, 540, 540, 720, 720, 540, 540, 360, 180, 180, 0, 0,
        ];
        let outer = [
            0, 180, 180, 0, -180, -180, 0, 0, 180, 180, 0, 0, 0, -180, -180, 0,
        ];
        // Rotation of 180° at 10°/s with 10°/s² ramps: 1 s ramps + 17 s at rate = 19 s.
        let move_s = 19.0;
        for k in 0..16 {
            let t = tt.steps[k].t_start_s + move_s + 1.0; // in the dwell after step k
            let a = tt.angles(t);
            assert!(
                (a.inner_rad / DEG - inner[k] as f64).abs() < 1e-9,
                "step {k}: inner {}",
                a.inner_rad / DEG
            );
            assert!(
                (a.outer_rad / DEG - outer[k] as f64).abs() < 1e-9,
                "step {k}: outer {}",
                a.outer_rad / DEG
            );
        }
        assert!((tt.period_s() - 16.0 * (move_s + 180.0)).abs() < 1e-9);
        let end = tt.angles(tt.period_s() * 3.0 + 0.5 * 0.0);
        assert!(end.inner_rad.abs() < 1e-12 && end.outer_rad.abs() < 1e-12);
    }

    #[test]
    fn mean_of_c_s_b_over_a_cycle_vanishes() {
        // The point of the scheme: the time mean of C_s^b (and so of C_s^n for
        // a fixed vehicle) over one cycle is ≈ 0, so constant sensor-frame
        // biases average out.
        let tt = table_16();
        let n = 20_000;
        let mut sum = Matrix3::zeros();
        for k in 0..n {
            let t = tt.period_s() * (k as f64 + 0.5) / n as f64;
            let a = tt.angles(t);
            sum += q_s_b_from_gimbals(a.inner_rad, a.outer_rad)
                .to_rotation_matrix()
                .into_inner();
        }
        let mean = sum / n as f64;
        assert!(mean.abs().max() < 0.01, "mean C_s^b = {mean}");
        // Negative control: the locked table has mean = I.
        let locked = Turntable::new(
            &TurntableConfig {
                scheme: Scheme::None,
                ..Default::default()
            }
            .to_si(),
            1,
        )
        .unwrap();
        let a = locked.angles(123.0);
        assert_eq!((a.inner_rad, a.outer_rad), (0.0, 0.0));
    }

    #[test]
    fn rate_profile_is_continuous() {
        let tt = table_16();
        let dt = 1e-3;
        let mut prev = tt.angles(0.0);
        let mut prev_rate = 0.0;
        let mut max_rate: f64 = 0.0;
        let mut max_jump: f64 = 0.0;
        for k in 1..40_000 {
            let a = tt.angles(k as f64 * dt);
            let rate = (a.inner_rad - prev.inner_rad + a.outer_rad - prev.outer_rad) / dt;
            max_rate = max_rate.max(rate.abs());
            max_jump = max_jump.max((rate - prev_rate).abs());
            prev = a;
            prev_rate = rate;
        }
        assert!(
            (max_rate / DEG - 10.0).abs() < 0.01,
            "peak rate {}",
            max_rate / DEG
        );
        assert!(
            max_jump / DEG < 10.0 * dt * 1.01,
            "rate jump {} deg/s",
            max_jump / DEG
        );
    }

    #[test]
    fn hinted_angles_equal_searched_angles() {
        let custom = TurntableConfig {
            scheme: Scheme::Custom,
            steps: vec![
                StepConfig {
                    gimbal: Gimbal::Inner,
                    angle_deg: 90.0,
                    rate_deg_per_s: None,
                    accel_deg_per_s2: None,
                    dwell_s: Some(0.0),
                },
                StepConfig {
                    gimbal: Gimbal::Outer,
                    angle_deg: 0.0,
                    rate_deg_per_s: None,
                    accel_deg_per_s2: None,
                    dwell_s: Some(0.0),
                },
                StepConfig {
                    gimbal: Gimbal::Outer,
                    angle_deg: -45.0,
                    rate_deg_per_s: None,
                    accel_deg_per_s2: None,
                    dwell_s: Some(3.0),
                },
            ],
            ..Default::default()
        };
        for tt in [table_16(), Turntable::new(&custom.to_si(), 1).unwrap()] {
            let mut prev = tt.angles(0.0);
            for k in 0..200_000u64 {
                let t = k as f64 * 0.0173 - 5.0;
                let a = tt.angles_near(t, prev.position);
                assert_eq!(a, tt.angles_near(t, u32::MAX));
                assert_eq!(a, tt.angles_near(t, (k % 17) as u32));
                let legacy = {
                    let cycles = (t / tt.period_s).floor();
                    let tc = t - cycles * tt.period_s;
                    tt.steps
                        .partition_point(|s| s.t_start_s <= tc)
                        .saturating_sub(1) as u32
                };
                assert_eq!(a.position, legacy, "t = {t}");
                prev = a;
            }
        }
    }

    #[test]
    fn dwell_until_brackets_the_moves() {
        let tt = table_16();
        // Step 0 turns for 19 s, then dwells 180 s until step 1 starts at 199 s.
        assert_eq!(tt.dwell_until(5.0), None);
        assert_eq!(tt.dwell_until(20.0), Some(199.0));
        assert_eq!(tt.dwell_until(198.9), Some(199.0));
        assert_eq!(tt.dwell_until(199.5), None);
        let p = tt.period_s();
        assert_eq!(tt.dwell_until(p + 20.0), Some(p + 199.0));
        // The last dwell of a cycle ends at the next cycle's start.
        assert_eq!(tt.dwell_until(p - 1.0), Some(p));
        let a = tt.angles(20.0);
        assert_eq!(a, tt.angles(198.0));
        let locked = Turntable::new(
            &TurntableConfig {
                scheme: Scheme::None,
                ..Default::default()
            }
            .to_si(),
            1,
        )
        .unwrap();
        assert_eq!(locked.dwell_until(7.0), Some(f64::INFINITY));
    }

    #[test]
    fn angles_stand_still_bit_for_bit_until_just_before_the_dwell_ends() {
        // What the simulator's dwell fast path relies on: for t inside a dwell,
        // every t' in [t, dwell_until(t) − 1e-6 s) has the same angles, bit for
        // bit — at 200 Hz ticks (as the simulator forms them) over many cycles
        // of every built-in scheme, late in a long run where the rounding is largest.
        for scheme in [Scheme::None, Scheme::SingleAxis4, Scheme::DualAxis16] {
            let tt = Turntable::new(
                &TurntableConfig {
                    scheme,
                    ..Default::default()
                }
                .to_si(),
                1,
            )
            .unwrap();
            let dt = 1.0 / 200.0;
            let mut checked = 0u64;
            for start in [0u64, 95_000_000] {
                let mut held: Option<(f64, GimbalAngles)> = None;
                for k in start..start + 400_000 {
                    let t = (k + 1) as f64 * dt;
                    let a = tt.angles(t);
                    match held {
                        Some((end, g)) if t < end => {
                            assert_eq!(a, g, "{scheme:?} t = {t}");
                            checked += 1;
                        }
                        _ => held = tt.dwell_until(t).map(|end| (end - 1e-6, a)),
                    }
                }
            }
            assert!(checked > 100_000, "{scheme:?}: {checked} ticks in dwells");
        }
    }

    #[test]
    fn scheme_names_parse() {
        for s in Scheme::ALL {
            let parsed: Scheme = serde_json::from_str(&format!("\"{}\"", s.name())).unwrap();
            assert_eq!(parsed, s);
        }
    }

    #[test]
    fn bad_config_is_named() {
        let cfg = crate::SimConfig {
            turntable: TurntableConfig {
                rate_deg_per_s: -1.0,
                ..Default::default()
            },
            ..Default::default()
        };
        let e = cfg.validate().unwrap_err().to_string();
        assert!(
            e.contains("turntable.rate_deg_per_s") && e.contains("-1"),
            "{e}"
        );
        let custom = |steps: Vec<StepConfig>| TurntableConfig {
            scheme: Scheme::Custom,
            steps,
            ..Default::default()
        };
        let e = custom(vec![]).check_steps().unwrap_err().to_string();
        assert!(e.contains("turntable.steps"), "{e}");
        let step = |angle_deg: f64, rate: Option<f64>, dwell_s: Option<f64>| StepConfig {
            gimbal: Gimbal::Inner,
            angle_deg,
            rate_deg_per_s: rate,
            accel_deg_per_s2: None,
            dwell_s,
        };
        assert!(custom(vec![step(90.0, Some(5.0), Some(0.0))])
            .check_steps()
            .is_ok());
        for (bad, key, value) in [
            (
                step(f64::NAN, None, None),
                "turntable.steps[1].angle_deg",
                "NaN",
            ),
            (
                step(90.0, Some(0.0), None),
                "turntable.steps[1].rate_deg_per_s",
                "0",
            ),
            (
                step(90.0, None, Some(-2.0)),
                "turntable.steps[1].dwell_s",
                "-2",
            ),
        ] {
            let e = custom(vec![step(90.0, None, None), bad])
                .check_steps()
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(key) && e.contains(&format!("got {value}")),
                "{e}"
            );
        }
        // Steps that neither turn nor dwell make a cycle of no time.
        let e = custom(vec![step(0.0, None, Some(0.0))])
            .check_steps()
            .unwrap_err()
            .to_string();
        assert!(e.contains("zero duration"), "{e}");
    }

    #[test]
    fn scheme_values_are_positions_and_the_fmu_offers_the_builtins() {
        use crate::params::{Kind, Value};
        for (i, s) in Scheme::ALL.iter().enumerate() {
            let spec = s.spec();
            assert_eq!((spec.scheme, spec.value), (*s, i as i32));
            assert!(spec.description.is_ascii() && !spec.description.is_empty());
        }
        let Kind::Choice(items) = <Scheme as Value>::KIND else {
            panic!("the scheme is a choice");
        };
        let names: Vec<&str> = items.iter().map(|i| i.0).collect();
        assert_eq!(names, ["none", "single_axis_4", "dual_axis_16"]);
        assert_eq!(Scheme::from_f64(3.0), None);
        assert_eq!(Scheme::from_f64(1.0), Some(Scheme::SingleAxis4));
    }
}
