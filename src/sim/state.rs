//! The saved form of a [`Simulator`]: its configuration, the sample it
//! started from, and what evolves — nothing derived from them (turntable
//! schedule, IMU model and constant draws, tick length, loop gains, fix
//! ticks are rebuilt by [`Simulator::new`] on restore, never stored, never
//! compared). Restoring is `new(config, start)` plus the evolving fields,
//! which are then checked ([`Simulator::check_state`]); so a corrupt state
//! cannot describe an impossible configuration. `to_bytes`/`from_bytes` and
//! serde (the FMU state, `stepper::save`) all go through this form.

use super::truth::TruthNow;
use super::Simulator;
use crate::attitude::Euler;
use crate::config::SimConfig;
use crate::error::{Error, Num, Result};
use crate::imu::NoiseStreams;
use crate::mechanization::{EarthNode, EarthTerms, Increments, Kinematics};
use crate::reset::{ResetProgress, ResetState};
use crate::rng::Rng;
use crate::truth::frames::{Anchor, InputPoint};
use crate::truth::plausibility::Episodes;
use crate::truth::{Segment, TruthSample};
use crate::turntable::GimbalAngles;
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

/// Magic and version of the state bytes (`to_bytes`/`from_bytes`).
const STATE_MAGIC: &[u8; 8] = b"DRINSST\0";
/// 6: the configuration, the start sample and the evolving fields only (the
/// reset's evolving part, [`ResetProgress`], included).
/// 7: the local frame's anchor and the last input point (`derive_velocity`),
/// and the configuration's `damping.vertical_mode`.
const STATE_VERSION: u32 = 7;

#[derive(Serialize, Deserialize)]
struct Saved<'a> {
    cfg: Cow<'a, SimConfig>,
    start: TruthSample,
    truth: SavedTruth,
    ins: SavedIns,
    tracking_error_m: f64,
    episodes: Episodes,
    inputs_prev: Option<InputPoint>,
}

/// [`Increments`] without its tick count per Earth interval (from the tick length).
#[derive(Serialize, Deserialize)]
struct SavedIncrements {
    dtheta_rad: Vector3<f64>,
    dv_mps: Vector3<f64>,
    node: Option<EarthNode>,
    earth: EarthTerms,
    earth_ticks_left: u32,
}

/// [`TruthNow`] without C_s^b (a function of the gimbal angles).
#[derive(Serialize, Deserialize)]
struct SavedTruth {
    tick: u64,
    segment: Option<Segment>,
    kin: Kinematics,
    prev: SavedIncrements,
    euler: Euler,
    euler_rate_rad_s: [f64; 3],
    q_b_n: UnitQuaternion<f64>,
    gimbals: GimbalAngles,
    anchor: Anchor,
}

#[derive(Serialize, Deserialize)]
struct SavedIns {
    kin: Kinematics,
    prev: SavedIncrements,
    imu_noise: NoiseStreams,
    height_rng: Rng,
    log_rng: Rng,
    fix_rng: Rng,
    external_ref: Option<[f64; 2]>,
    next_fix: u64,
    sum_gyro: Vector3<f64>,
    sum_accel: Vector3<f64>,
    sum_count: u64,
    mean_gyro: Vector3<f64>,
    mean_accel: Vector3<f64>,
    reset: ResetProgress,
}

impl SavedIncrements {
    fn of(p: &Increments) -> Self {
        SavedIncrements {
            dtheta_rad: p.dtheta_rad,
            dv_mps: p.dv_mps,
            node: p.node,
            earth: p.earth,
            earth_ticks_left: p.earth_ticks_left,
        }
    }
    /// Into `fresh` (the increments of a new simulator: its Earth interval).
    fn restore(self, fresh: &Increments) -> Increments {
        Increments {
            dtheta_rad: self.dtheta_rad,
            dv_mps: self.dv_mps,
            node: self.node,
            earth: self.earth,
            earth_ticks_left: self.earth_ticks_left,
            ..*fresh
        }
    }
}

/// The saved part of the reset: its evolving part only.
fn save_reset(r: &ResetState) -> ResetProgress {
    r.progress()
}
/// The reset of a restored simulator: [`ResetState::resume`] of the
/// configuration, the context `new` derives from the start sample, and the
/// saved progress (checked against them there).
fn restore_reset(cfg: &SimConfig, start: &TruthSample, p: ResetProgress) -> Result<ResetState> {
    let si = cfg.si()?;
    let (_, ctx) = super::ins::loops(&si, start.lat_rad, start.h_m);
    ResetState::resume(&si.reset, ctx, p)
}

impl<'a> Saved<'a> {
    fn of(sim: &'a Simulator) -> Self {
        let (t, i) = (&sim.truth.now, &sim.ins);
        Saved {
            cfg: Cow::Borrowed(&sim.cfg),
            start: sim.start,
            truth: SavedTruth {
                tick: t.tick,
                segment: t.segment,
                kin: t.kin,
                prev: SavedIncrements::of(&t.prev),
                euler: t.euler,
                euler_rate_rad_s: t.euler_rate_rad_s,
                q_b_n: t.q_b_n,
                gimbals: t.gimbals,
                anchor: t.anchor,
            },
            ins: SavedIns {
                kin: i.kin,
                prev: SavedIncrements::of(&i.prev),
                imu_noise: i.imu.noise_streams(),
                height_rng: i.height_rng.clone(),
                log_rng: i.log_rng.clone(),
                fix_rng: i.fix_rng.clone(),
                external_ref: i.external_ref,
                next_fix: i.fixes.next as u64,
                sum_gyro: i.sums.gyro,
                sum_accel: i.sums.accel,
                sum_count: i.sums.count,
                mean_gyro: i.sums.mean_gyro,
                mean_accel: i.sums.mean_accel,
                reset: save_reset(&i.reset),
            },
            tracking_error_m: sim.tracking_error_m,
            episodes: sim.episodes,
            inputs_prev: sim.inputs_prev,
        }
    }

    /// `Simulator::new` of the configuration and start sample, the evolving
    /// fields set and checked.
    fn restore(self) -> Result<Simulator> {
        let state = |what: &str, e: Error| Error::State {
            reason: format!("{what}: {e}"),
        };
        let mut sim =
            Simulator::new(&self.cfg, &self.start).map_err(|e| state("configuration", e))?;
        let (t, i) = (self.truth, self.ins);
        let gimbals = t.gimbals;
        sim.truth.adopt(&TruthNow {
            tick: t.tick,
            segment: t.segment,
            kin: t.kin,
            prev: t.prev.restore(&sim.truth.now.prev),
            euler: t.euler,
            euler_rate_rad_s: t.euler_rate_rad_s,
            q_b_n: t.q_b_n,
            gimbals,
            q_s_b: crate::attitude::q_s_b_from_gimbals(gimbals.inner_rad, gimbals.outer_rad),
            anchor: t.anchor,
        });
        let ins = &mut sim.ins;
        ins.kin = i.kin;
        ins.prev = i.prev.restore(&ins.prev);
        ins.imu.resume_noise(i.imu_noise)?;
        ins.height_rng = i.height_rng;
        ins.log_rng = i.log_rng;
        ins.fix_rng = i.fix_rng;
        ins.external_ref = i.external_ref;
        ins.fixes.next = usize::try_from(i.next_fix).unwrap_or(usize::MAX);
        ins.sums.gyro = i.sum_gyro;
        ins.sums.accel = i.sum_accel;
        ins.sums.count = i.sum_count;
        ins.sums.mean_gyro = i.mean_gyro;
        ins.sums.mean_accel = i.mean_accel;
        ins.reset = restore_reset(&self.cfg, &self.start, i.reset)?;
        sim.tracking_error_m = self.tracking_error_m;
        sim.episodes = self.episodes;
        sim.inputs_prev = self.inputs_prev;
        sim.check_state()?;
        Ok(sim)
    }
}

impl Serialize for Simulator {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        Saved::of(self).serialize(s)
    }
}

impl<'de> Deserialize<'de> for Simulator {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        Saved::deserialize(d)?.restore().map_err(|e| match e {
            Error::State { reason } => serde::de::Error::custom(reason),
            e => serde::de::Error::custom(e),
        })
    }
}

impl Simulator {
    /// The saved form (configuration, start sample, what evolves) as
    /// versioned bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(4096);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        // Serializing plain data into a Vec cannot fail.
        bincode::serialize_into(&mut out, self).expect("bincode into Vec");
        out
    }

    /// Restores a simulator from [`to_bytes`](Self::to_bytes) output: the
    /// header, no trailing bytes, at most
    /// [`MAX_STATE_BYTES`](crate::limits::MAX_STATE_BYTES); then
    /// [`new`](Self::new) of the saved configuration and start sample (which
    /// validates them like any others) with the saved evolving fields, checked
    /// by [`check_state`](Self::check_state).
    pub fn from_bytes(bytes: &[u8]) -> Result<Self> {
        if bytes.len() < 12 || &bytes[..8] != STATE_MAGIC {
            return Err(Error::State {
                reason: "not drins state bytes (bad magic)".into(),
            });
        }
        let v = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
        if v != STATE_VERSION {
            return Err(Error::State {
                reason: format!("state version {v}, this build reads {STATE_VERSION}"),
            });
        }
        let saved: Saved = decode_state(&bytes[12..])?;
        saved.restore()
    }

    /// Checks the evolving numbers (a restored state runs them through this):
    /// finite, normalized attitudes, latitudes inside ±90°, a tick count whose
    /// time is finite and in range, a segment consistent with the time, Earth
    /// intervals and the next scheduled fix consistent with the tick (the
    /// reset's part is checked by [`ResetState::resume`] on restore). A state that passes runs like a freshly built
    /// one: no tick count that overflows, no fix that can never fire.
    pub fn check_state(&self) -> Result<()> {
        let bad = |reason: String| Err(Error::State { reason });
        let dt = self.dt_s();
        let max_tick = (2.0 * crate::limits::MAX_ABS_TIME_S / dt) as u64;
        let t = &self.truth.now;
        if t.tick > max_tick || !(self.time_s().abs() <= crate::limits::MAX_ABS_TIME_S) {
            return bad(format!(
                "tick count {} is beyond {max_tick} or its time {} s beyond ±{:e} s",
                t.tick,
                Num(self.time_s()),
                crate::limits::MAX_ABS_TIME_S
            ));
        }
        for (what, k) in [("internal truth", &t.kin), ("INS", &self.ins.kin)] {
            let ok = [k.lat_rad, k.lon_rad, k.h_m]
                .iter()
                .chain(k.v_eb_n.iter())
                .chain(k.q_s_n.coords.iter())
                .all(|x| x.is_finite())
                && (k.q_s_n.coords.norm() - 1.0).abs() < 1e-6
                && k.lat_rad.abs() < std::f64::consts::FRAC_PI_2;
            if !ok {
                return bad(format!("{what} state is not finite or not normalized"));
            }
        }
        let s = &self.ins.sums;
        if ![t.euler.roll_rad, t.euler.pitch_rad, t.euler.heading_rad]
            .iter()
            .chain(t.euler_rate_rad_s.iter())
            .chain(t.q_b_n.coords.iter())
            .chain(t.prev.values())
            .chain(self.ins.prev.values())
            .chain(
                [
                    t.gimbals.inner_rad,
                    t.gimbals.outer_rad,
                    self.tracking_error_m,
                ]
                .iter(),
            )
            .chain(s.gyro.iter().chain(s.accel.iter()))
            .chain(s.mean_gyro.iter().chain(s.mean_accel.iter()))
            .all(|x| x.is_finite())
            || (t.q_b_n.coords.norm() - 1.0).abs() >= 1e-6
        {
            return bad(
                "internal truth attitude, increments, gimbal angles, tracking error or means are not finite".into(),
            );
        }
        for (what, p) in [("truth", &t.prev), ("INS", &self.ins.prev)] {
            if p.earth_ticks_left >= p.earth_interval_ticks {
                return bad(format!(
                    "{what} Earth interval: {} ticks left of {} at {} Hz",
                    p.earth_ticks_left, p.earth_interval_ticks, self.cfg.imu_rate_hz
                ));
            }
        }
        if !t.anchor.is_sane() || self.inputs_prev.is_some_and(|p| !p.is_sane()) {
            return bad(format!(
                "local frame anchor {:?} or last input point {:?} is not finite",
                t.anchor, self.inputs_prev
            ));
        }
        if self.inputs_prev.is_some() && !self.cfg.truth.derive_velocity {
            return bad("a last input point without truth.derive_velocity".into());
        }
        self.check_bounds()?;
        if let Some(seg) = &t.segment {
            let now = self.time_s();
            if !(seg.t_start_s.is_finite()
                && seg.t_end_s.is_finite()
                && seg.t_end_s > seg.t_start_s
                && seg.t_start_s <= now + super::truth::TICK_SNAP * dt
                && seg.target.t_s == seg.t_end_s)
            {
                return bad(format!(
                    "truth segment [{}, {}] s is inconsistent with the time {now} s",
                    seg.t_start_s, seg.t_end_s
                ));
            }
            seg.target.validate().map_err(|e| Error::State {
                reason: format!("truth segment target: {e}"),
            })?;
            let (v, e, r) = seg.eval(seg.t_end_s);
            if !(v.iter().chain(r.iter()).all(|x| x.is_finite())
                && [e.roll_rad, e.pitch_rad, e.heading_rad]
                    .iter()
                    .all(|x| x.is_finite()))
            {
                return bad("truth segment coefficients are not finite".into());
            }
        }
        self.ins.fixes.check(t.tick)
    }
}

impl Simulator {
    /// The evolving numbers within what the configuration allows, so that an
    /// accepted state steps: speeds (internal truth, INS, their Earth nodes,
    /// the segment's target) up to [`MAX_STATE_SPEED_MPS`] or ten times
    /// `plausibility.speed_max`; specific forces (increments per tick, Earth
    /// terms, means) up to [`MAX_STATE_ACCEL_MPS2`] or ten times
    /// `plausibility.accel_max`; rotations (increments, rates, Earth rates,
    /// the gyro Gauss-Markov bias) up to half a turn per tick; heights within
    /// ten times the truth's ±100 km; the external reference within
    /// `plausibility.speed_max`, as its setter. A bit flip in an exponent
    /// (6e197 m/s, 7e99 m/s) is refused by name instead of breaking the
    /// next ticks.
    ///
    /// [`MAX_STATE_SPEED_MPS`]: crate::limits::MAX_STATE_SPEED_MPS
    /// [`MAX_STATE_ACCEL_MPS2`]: crate::limits::MAX_STATE_ACCEL_MPS2
    fn check_bounds(&self) -> Result<()> {
        use crate::limits::{MAX_STATE_ACCEL_MPS2, MAX_STATE_SPEED_MPS};
        let p = &self.cfg.plausibility;
        let dt = self.dt_s();
        let speed = MAX_STATE_SPEED_MPS.max(10.0 * p.speed_max_mps);
        let accel = MAX_STATE_ACCEL_MPS2.max(10.0 * p.accel_max_mps2);
        let turn = std::f64::consts::PI;
        let height = 10.0 * crate::truth::MAX_ABS_HEIGHT_M;
        let within = |what: &str, xs: &[f64], max: f64, unit: &str| -> Result<()> {
            // The largest component: no overflow on the way, unlike a norm.
            let x = xs.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            if x <= max {
                return Ok(());
            }
            Err(Error::State {
                reason: format!(
                    "{what} {} {unit} is beyond the {} {unit} the configuration allows",
                    Num(x),
                    Num(max)
                ),
            })
        };
        let v3 = |v: &Vector3<f64>| [v.x, v.y, v.z];
        let t = &self.truth.now;
        let i = &self.ins;
        for (what, k) in [("internal truth", &t.kin), ("INS", &i.kin)] {
            within(&format!("{what} velocity"), &v3(&k.v_eb_n), speed, "m/s")?;
            within(&format!("{what} height"), &[k.h_m], height, "m")?;
        }
        for (what, inc) in [("truth", &t.prev), ("INS", &i.prev)] {
            within(
                &format!("{what} increments"),
                &v3(&inc.dtheta_rad),
                turn,
                "rad",
            )?;
            within(
                &format!("{what} increments"),
                &v3(&inc.dv_mps),
                accel * dt,
                "m/s",
            )?;
            if let Some(n) = &inc.node {
                let node = format!("{what} Earth node");
                within(&node, &v3(&n.v_eb_n), speed, "m/s")?;
                within(&node, &[n.h_m], height, "m")?;
                within(&node, &[n.lat_rad], std::f64::consts::FRAC_PI_2, "rad")?;
            }
            let e = &inc.earth;
            let terms = format!("{what} Earth terms");
            within(&terms, &v3(&e.omega_in_n), turn / dt, "rad/s")?;
            within(&terms, &v3(&e.accel_n), accel, "m/s²")?;
            within(&terms, &[e.inv_rm_h, e.inv_rn_h_cos], 1.0, "1/m")?;
        }
        let s = &i.sums;
        let n = s.count as f64;
        within("means", &v3(&s.mean_gyro), turn / dt, "rad/s")?;
        within("means", &v3(&s.mean_accel), accel, "m/s²")?;
        within(
            "sums",
            &[n],
            crate::limits::MAX_TICKS_PER_CALL as f64,
            "ticks",
        )?;
        within("sums", &v3(&s.gyro), n * turn, "rad")?;
        within("sums", &v3(&s.accel), n * accel * dt, "m/s")?;
        within(
            "truth attitude rates",
            &t.euler_rate_rad_s,
            turn / dt,
            "rad/s",
        )?;
        let e = &t.euler;
        within(
            "truth attitude",
            &[e.roll_rad, e.pitch_rad],
            2.0 * turn,
            "rad",
        )?;
        let max_heading = 2.0 * crate::truth::MAX_ABS_HEADING_DEG * crate::units::DEG;
        within("truth attitude", &[e.heading_rad], max_heading, "rad")?;
        let noise = i.imu.noise_streams();
        if let Some((b, _)) = &noise.gm_gyro {
            within("gyro Gauss-Markov state", &v3(b), turn / dt, "rad/s")?;
        }
        if let Some((b, _)) = &noise.gm_accel {
            within("accel Gauss-Markov state", &v3(b), accel, "m/s²")?;
        }
        if let Some(r) = i.external_ref {
            within("external reference velocity", &r, p.speed_max_mps, "m/s")?;
        }
        if let Some(seg) = &t.segment {
            within(
                "truth segment target velocity",
                &seg.target.v_eb_n,
                speed,
                "m/s",
            )?;
        }
        if !(self.tracking_error_m >= 0.0) {
            return Err(Error::State {
                reason: format!("tracking error {} m is negative", self.tracking_error_m),
            });
        }
        Ok(())
    }
}

/// Decodes bincode state with the encoding of [`bincode::serialize`]
/// (fixed-width integers, little-endian), rejecting trailing bytes and sizes
/// above [`MAX_STATE_BYTES`](crate::limits::MAX_STATE_BYTES).
pub fn decode_state<T: serde::de::DeserializeOwned>(bytes: &[u8]) -> Result<T> {
    use bincode::Options;
    if bytes.len() as u64 > crate::limits::MAX_STATE_BYTES {
        return Err(Error::State {
            reason: format!(
                "{} bytes is more than the {} a state can hold",
                bytes.len(),
                crate::limits::MAX_STATE_BYTES
            ),
        });
    }
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .with_limit(crate::limits::MAX_STATE_BYTES)
        .reject_trailing_bytes()
        .deserialize(bytes)
        .map_err(|e| {
            let m = e.to_string();
            Error::State {
                reason: if m.contains("bytes remaining") {
                    "trailing bytes after the end of the state".into()
                } else {
                    m
                },
            }
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::DEG;

    fn running() -> Simulator {
        let level = Euler {
            roll_rad: 0.0,
            pitch_rad: 0.0,
            heading_rad: 0.0,
        };
        let s0 = TruthSample::stationary(0.0, 30.0 * DEG, 114.0 * DEG, 0.0, level);
        let cfg = SimConfig {
            imu_rate_hz: 50.0,
            ..SimConfig::default()
        };
        let mut sim = Simulator::new(&cfg, &s0).unwrap();
        sim.advance_to(&TruthSample { t_s: 1.0, ..s0 }).unwrap();
        sim
    }

    /// A finite but absurd evolving number (a velocity of 6e197 m/s, an
    /// increment of 7e99 m/s: what bit flips make of ordinary values) is
    /// refused by name: before, it passed and the next ticks went non-finite.
    #[test]
    fn absurd_finite_evolving_numbers_are_refused_by_name() {
        type Edit = fn(&mut Simulator);
        let cases: [(&str, Edit); 10] = [
            ("INS velocity", |s| s.ins.kin.v_eb_n.x = 6e197),
            ("internal truth velocity", |s| {
                s.truth.now.kin.v_eb_n.y = -3e40
            }),
            ("INS height", |s| s.ins.kin.h_m = 1e30),
            ("INS increments", |s| s.ins.prev.dv_mps.z = 7e99),
            ("truth increments", |s| s.truth.now.prev.dtheta_rad.x = 1e10),
            ("INS Earth node", |s| {
                s.ins.prev.node = Some(crate::mechanization::EarthNode {
                    lat_rad: 0.5,
                    h_m: 0.0,
                    v_eb_n: Vector3::new(1e197, 0.0, 0.0),
                })
            }),
            ("INS Earth terms", |s| s.ins.prev.earth.accel_n.z = 1e200),
            ("means", |s| s.ins.sums.mean_accel.x = 1e120),
            ("truth attitude rates", |s| {
                s.truth.now.euler_rate_rad_s[2] = 1e80
            }),
            ("external reference", |s| {
                s.ins.external_ref = Some([0.0, 1e300])
            }),
        ];
        for (what, edit) in cases {
            let mut sim = running();
            sim.check_state().unwrap();
            edit(&mut sim);
            let e = sim.check_state().unwrap_err().to_string();
            assert!(e.contains(what), "{what}: {e}");
            let e = Simulator::from_bytes(&sim.to_bytes())
                .unwrap_err()
                .to_string();
            assert!(e.contains(what), "{what}: {e}");
        }
    }

    /// A restored state at a time beyond ±1e10 s is refused, like a start
    /// time there.
    #[test]
    fn restored_time_beyond_the_limit_is_refused() {
        let mut sim = running();
        sim.truth.now.tick = (1.1e10 * sim.cfg.imu_rate_hz) as u64;
        let e = sim.check_state().unwrap_err().to_string();
        assert!(e.contains("tick count"), "{e}");
    }
}
