//! # drins-trajectory-fmu — `Trajectory.fmu` (FMI 2.0 and FMI 3.0 Co-Simulation)
//!
//! A vehicle model for DualAxisINS: the project's one FMI shell
//! ([`drins_fmi2_shell`], both versions' exports in one cdylib) over two
//! files: [`vars`], the variable table and the model's identity, and this
//! one, [`TrajectoryModel`], which samples the core's truth generators
//! ([`drins::truth::routes`] for the named routes, [`drins::truth::source`]
//! for rest and CSV). No physics lives here.

pub mod vars;

use drins::attitude::Euler;
use drins::earth::Radii;
use drins::rng::{Rng, Stream};
use drins::truth::frames::{self, Anchor};
use drins::truth::routes::{self, KindTruth};
use drins::truth::source::{CsvTable, TruthSource, TruthSourceConfig};
use drins::truth::{FrameConfig, LocalInputs, MAX_ABS_HEADING_DEG};
use drins::units::{DEG, HOUR_S};
use drins_fmi2_shell::xml::Fnv1a;
use drins_fmi2_shell::{Ctx, Events, Fmi3, Identity, Model, LOG_EVENTS, R, TIME_TOL_S};
use serde::{Deserialize, Serialize};
use std::io::Read;
use std::path::PathBuf;
use std::sync::Arc;
use vars::{Outputs, Params};

/// One Trajectory instance in safe Rust (what fmi2Instantiate wraps).
pub type Trajectory = drins_fmi2_shell::Instance<TrajectoryModel>;

/// An initialized trajectory: the truth source the parameters select and
/// the outputs at the current communication point.
#[derive(Debug, Clone)]
pub struct TrajectoryModel {
    /// Shared by the FMU states taken of it (a CSV table can be large).
    source: Arc<TruthSource>,
    /// Content hash of the CSV file (kind 3), kept in FMU states.
    csv_hash: Option<u64>,
    pub out: Outputs,
    gnss_rng: Rng,
    /// GNSS fix events so far (each drew two normals from `gnss_rng`).
    fixes: u8,
    /// The communication point of the last GNSS fix.
    last_fix_s: Option<f64>,
    /// The local frame's map at the current communication point.
    anchor: Anchor,
}

/// What an FMU state holds of a trajectory: only what evolves (plus the CSV
/// hash); the source, the truth outputs and the GNSS generator are rebuilt
/// from the parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Saved {
    /// truth.heading, unwrapped.
    pub heading_deg: f64,
    pub fixes: u8,
    pub last_fix_s: Option<f64>,
    pub fix_valid: bool,
    pub csv_hash: Option<u64>,
    /// The local frame's map at the communication point.
    pub anchor: Anchor,
}

/// The truth source configuration the parameters select: the kind
/// `trajectory.kind` names in the core's registry ([`routes::KINDS`]).
pub fn source_config(p: &Params, resource_dir: Option<&PathBuf>) -> R<TruthSourceConfig> {
    let kind = routes::by_value(p.kind).ok_or_else(|| {
        format!(
            "trajectory.kind expected one of {} but was {}",
            routes::value_list(),
            p.kind
        )
    })?;
    Ok(match kind.truth {
        KindTruth::Stationary => TruthSourceConfig::Stationary {
            latitude_deg: p.lat_deg,
            longitude_deg: p.lon_deg,
            height_m: p.height_m,
            roll_deg: 0.0,
            pitch_deg: 0.0,
            heading_deg: p.heading_deg,
        },
        KindTruth::Route(g) => {
            let duration_h = if p.duration_h == 0.0 {
                g.default_duration_h
            } else {
                p.duration_h
            };
            g.config(duration_h, p.seed)
        }
        KindTruth::Csv => {
            if p.file.is_empty() {
                return Err(format!(
                    "trajectory.file expected a CSV path for trajectory.kind = {} but was empty",
                    kind.value
                ));
            }
            let given = PathBuf::from(&p.file);
            let path = match resource_dir {
                Some(d) if given.is_relative() && d.join(&given).exists() => d.join(&given),
                _ => given,
            };
            TruthSourceConfig::Csv {
                path: path.to_string_lossy().into_owned(),
            }
        }
    })
}

/// Wraps `a - b` into [-180, 180) deg.
fn wrap_deg(x: f64) -> f64 {
    (x + 180.0).rem_euclid(360.0) - 180.0
}

/// A reader that hashes what passes through it.
struct Hashing<R> {
    inner: R,
    hash: Fnv1a,
}

impl<R: Read> Read for Hashing<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.hash.update(&buf[..n]);
        Ok(n)
    }
}

/// The truth source of the parameters, and the content hash of its CSV file.
fn open_source(ctx: &Ctx<TrajectoryModel>) -> R<(TruthSource, Option<u64>)> {
    let dir = ctx.resource_dir.map(|d| d.to_path_buf());
    let cfg = source_config(ctx.params, dir.as_ref())?;
    let fail = |e: drins::Error| format!("trajectory: {e}");
    match cfg {
        TruthSourceConfig::Csv { path } => {
            let file = std::fs::File::open(&path).map_err(|e| {
                fail(drins::Error::Parse {
                    source_name: path.clone(),
                    reason: e.to_string(),
                })
            })?;
            let mut r = Hashing {
                inner: file,
                hash: Fnv1a::default(),
            };
            let table = CsvTable::from_reader(&mut r, &path).map_err(fail)?;
            Ok((TruthSource::Csv(table), Some(r.hash.0)))
        }
        cfg => Ok((TruthSource::new(&cfg).map_err(fail)?, None)),
    }
}

/// The CSV file of the parameters as messages name it.
fn file_name(p: &Params) -> String {
    format!("trajectory.file {:?}", p.file)
}

/// The start and the stop time of the experiment checked against the time
/// span of the source (a CSV's rows; the other sources have no end): the
/// FMU never holds the vehicle at rest outside the rows.
fn check_experiment(ctx: &Ctx<TrajectoryModel>, src: &TruthSource) -> R {
    let (a, b) = src.span_s();
    let covers = |t: f64| t >= a - TIME_TOL_S && t <= b + TIME_TOL_S;
    let file = file_name(ctx.params);
    let t0 = ctx.start_time_s;
    if !covers(t0) {
        return Err(format!(
            "{file} covers [{a}, {b}] s but the experiment starts at t = {t0} s: expected a start time within the rows"
        ));
    }
    match ctx.stop_time_s {
        Some(stop) if !covers(stop) => Err(format!(
            "{file} covers [{a}, {b}] s but the experiment stops at t = {stop} s: set the stop time <= {b} s or extend the file"
        )),
        _ => Ok(()),
    }
}

/// The truth outputs at `t_s`, heading unwrapped relative to
/// `prev_heading_deg`; outside a CSV's rows (beyond [`TIME_TOL_S`]) an error
/// naming `file` and the rows' span.
fn truth_at(
    src: &TruthSource,
    file: impl Fn() -> String,
    t_s: f64,
    prev_heading_deg: Option<f64>,
) -> R<[f64; 9]> {
    let (a, b) = src.span_s();
    if !(t_s >= a - TIME_TOL_S && t_s <= b + TIME_TOL_S) {
        return Err(format!(
            "{} has no truth at t = {t_s} s: its rows cover [{a}, {b}] s (extend the file or stop the run at its last row)",
            file()
        ));
    }
    // A communication point within the tolerance of an end is on it.
    let s = src.sample(t_s.clamp(a, b));
    s.validate()
        .map_err(|e| format!("trajectory at t = {t_s} s: {e}"))?;
    let h = s.euler.heading_rad / DEG;
    let heading = match prev_heading_deg {
        Some(prev) => prev + wrap_deg(h - prev),
        None => h,
    };
    Ok([
        s.lat_rad / DEG,
        s.lon_rad / DEG,
        s.h_m,
        s.v_eb_n[0],
        s.v_eb_n[1],
        s.v_eb_n[2],
        s.euler.roll_rad / DEG,
        s.euler.pitch_rad / DEG,
        heading,
    ])
}

/// The truth outputs' position (rad, m).
fn geodetic(truth: &[f64; 9]) -> (f64, f64, f64) {
    (truth[0] * DEG, truth[1] * DEG, truth[2])
}

/// The truth outputs in the local frame of `anchor` (which stands at them).
fn local_of(frame: &FrameConfig, anchor: &Anchor, truth: &[f64; 9]) -> LocalInputs {
    let (lat, lon, h) = geodetic(truth);
    let euler = Euler {
        roll_rad: truth[6] * DEG,
        pitch_rad: truth[7] * DEG,
        heading_rad: truth[8] * DEG,
    };
    frames::local_state(
        frame.frame,
        anchor,
        lat,
        lon,
        h,
        [truth[3], truth[4], truth[5]],
        &euler,
    )
}

/// Two draws of the GNSS generator: the normals of one fix, north then east.
fn gnss_draws(rng: &mut Rng) -> (f64, f64) {
    let north = rng.normal();
    (north, rng.normal())
}

/// A GNSS fix (lat, lon deg): the truth displaced by `noise_m` times the
/// normals of [`gnss_draws`], north then east.
fn gnss_fix(truth: &[f64; 9], noise_m: f64, (north, east): (f64, f64)) -> (f64, f64) {
    let lat = truth[0] * DEG;
    let Radii { r_m: rm, r_n: rn } = drins::earth::radii(lat);
    let dn = noise_m * north;
    let de = noise_m * east;
    (
        truth[0] + dn / (rm + truth[2]) / DEG,
        truth[1] + de / ((rn + truth[2]) * lat.cos()) / DEG,
    )
}

/// The GNSS fixes of the parameters after the start time, in time order:
/// (parameter name, time in s).
fn gnss_schedule(p: &Params, start_time_s: f64) -> Vec<(&'static str, f64)> {
    let mut fixes: Vec<_> = [("gnss.t1", p.gnss_t1_h), ("gnss.t2", p.gnss_t2_h)]
        .into_iter()
        .filter(|(_, t)| *t > 0.0)
        .map(|(name, t)| (name, t * HOUR_S))
        .filter(|(_, t)| *t > start_time_s + TIME_TOL_S)
        .collect();
    fixes.sort_by(|a, b| a.1.total_cmp(&b.1));
    fixes
}

impl Model for TrajectoryModel {
    type Params = Params;
    type Inputs = ();
    type Getter = vars::Getter;
    type View<'a> = &'a Outputs;
    type Saved = Saved;
    /// 2: the evolving part of the generic shell's state (2: the local
    /// frame's anchor).
    const STATE_VERSION: u32 = 2;

    fn identity() -> &'static Identity<Self> {
        vars::identity()
    }

    fn init(ctx: &Ctx<Self>, events: &mut Events) -> R<Self> {
        let (source, csv_hash) = open_source(ctx)?;
        check_experiment(ctx, &source)?;
        let t0 = ctx.start_time_s;
        let truth = truth_at(&source, || file_name(ctx.params), t0, None)?;
        let frame = &ctx.params.frame;
        let (lat, lon, h) = geodetic(&truth);
        let anchor = Anchor::start(frame, lat, lon, h);
        events.push(
            LOG_EVENTS,
            format!(
                "initialized at t = {t0} s: trajectory.kind {} (seed {})",
                ctx.params.kind, ctx.params.seed
            ),
        );
        Ok(TrajectoryModel {
            source: Arc::new(source),
            csv_hash,
            out: Outputs {
                truth,
                fix_lat_deg: truth[0],
                fix_lon_deg: truth[1],
                fix_valid: false,
                local: local_of(frame, &anchor, &truth),
            },
            gnss_rng: Rng::new(ctx.params.seed, Stream::Gnss),
            fixes: 0,
            last_fix_s: None,
            anchor,
        })
    }

    /// The trajectory at t + h; a GNSS fix due by t + h raises fix.valid at
    /// t + h for one step, unless fix.valid is true at t: a fix needs
    /// fix.valid low for one step before it (the INS takes a fix on the
    /// rising edge), so a fix in the step after another one, or in the
    /// same step, is raised one step later, and the delay is logged.
    fn step(
        &mut self,
        ctx: &Ctx<Self>,
        _: &[Option<f64>],
        t_s: f64,
        h_s: f64,
        events: &mut Events,
    ) -> R {
        let p = ctx.params;
        let t_new = t_s + h_s;
        let file = || file_name(p);
        let truth = truth_at(&self.source, file, t_new, Some(self.out.truth[8]))?;
        let schedule = gnss_schedule(p, ctx.start_time_s);
        let next = schedule
            .get(usize::from(self.fixes))
            .filter(|(_, t)| *t <= t_new + TIME_TOL_S);
        let fix_now = next.is_some() && !self.out.fix_valid;
        if let (Some(&(name, t_fix)), true) = (next, fix_now) {
            let (lat, lon) = gnss_fix(&truth, p.gnss_noise_m, gnss_draws(&mut self.gnss_rng));
            self.out.fix_lat_deg = lat;
            self.out.fix_lon_deg = lon;
            self.fixes += 1;
            self.last_fix_s = Some(t_new);
            if t_fix <= t_s + TIME_TOL_S {
                events.push(
                    LOG_EVENTS,
                    format!(
                        "GNSS fix {name} = {} h (t = {t_fix} s) delayed to t = {t_new} s: fix.valid must be low for one step between two fixes",
                        t_fix / HOUR_S
                    ),
                );
            }
            events.push(
                LOG_EVENTS,
                format!("GNSS fix ({lat}, {lon}) deg valid at t = {t_new} s ({name})"),
            );
        }
        self.out.fix_valid = fix_now;
        self.out.truth = truth;
        let (lat, lon, h) = geodetic(&truth);
        self.anchor = self.anchor.follow(lat, lon, h);
        self.out.local = local_of(&p.frame, &self.anchor, &truth);
        Ok(())
    }

    fn view(&self) -> &Outputs {
        &self.out
    }

    fn output(view: &&Outputs, get: vars::Getter) -> f64 {
        get(view)
    }

    fn save(&self) -> Saved {
        Saved {
            heading_deg: self.out.truth[8],
            fixes: self.fixes,
            last_fix_s: self.last_fix_s,
            fix_valid: self.out.fix_valid,
            csv_hash: self.csv_hash,
            anchor: self.anchor,
        }
    }

    /// The source rebuilt from the parameters (a CSV file re-read: refused
    /// if its content changed), the truth outputs sampled at `time_s`, the
    /// GNSS generator replayed over the fixes taken; the saved numbers are
    /// checked against them.
    fn restore(ctx: &Ctx<Self>, time_s: f64, s: Saved) -> R<Self> {
        let mut m = Self::init(ctx, &mut Events::default())?;
        if m.csv_hash != s.csv_hash {
            return Err(match (m.csv_hash, s.csv_hash) {
                (Some(now), Some(then)) => format!(
                    "trajectory.file {:?} has changed since the state was saved (content hash {now:016x}, saved {then:016x})",
                    ctx.params.file
                ),
                _ => "CSV content hash expected for trajectory.kind = 3 only".into(),
            });
        }
        let file = || file_name(ctx.params);
        let mut truth = truth_at(&m.source, file, time_s, None)?;
        let h = truth[8];
        if !(s.heading_deg.is_finite()
            && s.heading_deg.abs() <= MAX_ABS_HEADING_DEG
            && wrap_deg(s.heading_deg - h).abs() <= 1e-6)
        {
            return Err(format!(
                "truth.heading {} deg expected the heading {h} deg at t = {time_s} s unwrapped (within ±{MAX_ABS_HEADING_DEG} deg)",
                s.heading_deg
            ));
        }
        truth[8] = s.heading_deg;
        let (lat, lon, h) = geodetic(&truth);
        let a = &s.anchor;
        if !(a.is_sane()
            && a.lat_rad.to_bits() == lat.to_bits()
            && a.lon_rad.to_bits() == lon.to_bits()
            && a.h_m.to_bits() == h.to_bits())
        {
            return Err(format!(
                "local frame anchor {a:?} expected finite and at the trajectory at t = {time_s} s ({lat}, {lon}) rad, {h} m"
            ));
        }
        // The fixes taken are the first ones of the schedule, each at or
        // after its time, the last one at `last_fix_s`.
        let schedule = gnss_schedule(ctx.params, ctx.start_time_s);
        let last_ok = match s.last_fix_s {
            None => s.fixes == 0 && !s.fix_valid,
            Some(tf) => {
                s.fixes > 0
                    && usize::from(s.fixes) <= schedule.len()
                    && tf.is_finite()
                    && tf >= ctx.start_time_s - TIME_TOL_S
                    && tf <= time_s
                    && schedule[usize::from(s.fixes) - 1].1 <= tf + TIME_TOL_S
                    && (!s.fix_valid || tf == time_s)
            }
        };
        if !last_ok {
            return Err(format!(
                "GNSS fixes ({} taken, the last at {:?} s, fix.valid {}) do not fit gnss.t1/gnss.t2 and t = {time_s} s",
                s.fixes, s.last_fix_s, s.fix_valid
            ));
        }
        let mut draws = (0.0, 0.0);
        for _ in 0..s.fixes {
            draws = gnss_draws(&mut m.gnss_rng);
        }
        if let Some(tf) = s.last_fix_s {
            let at_fix = truth_at(&m.source, file, tf, None)?;
            (m.out.fix_lat_deg, m.out.fix_lon_deg) =
                gnss_fix(&at_fix, ctx.params.gnss_noise_m, draws);
        }
        m.out.truth = truth;
        m.out.local = local_of(&ctx.params.frame, &s.anchor, &truth);
        m.anchor = s.anchor;
        m.out.fix_valid = s.fix_valid;
        m.fixes = s.fixes;
        m.last_fix_s = s.last_fix_s;
        Ok(m)
    }
}

/// FMI 3.0: `time` at vr 1000; no clock (its fixes are the fix.valid pulse).
impl Fmi3 for TrajectoryModel {
    const TIME_VR: u32 = 1000;
}

// The 34 fmi2* and the fmi3* functions (feature `fmi-exports`, on in the
// packaged FMU).
#[cfg(feature = "fmi-exports")]
drins_fmi2_shell::export_fmi2!(TrajectoryModel);
#[cfg(feature = "fmi-exports")]
drins_fmi2_shell::export_fmi3!(TrajectoryModel);

#[cfg(test)]
mod tests {
    #[test]
    fn headings_unwrap_across_north() {
        use super::wrap_deg;
        assert_eq!(wrap_deg(358.0), -2.0);
        assert_eq!(359.0 + wrap_deg(1.0 - 359.0), 361.0);
        assert_eq!(wrap_deg(-180.0), -180.0);
    }
}
