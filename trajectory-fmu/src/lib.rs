//! # drins-trajectory-fmu — `Trajectory.fmu` (FMI 2.0 Co-Simulation)
//!
//! A vehicle model for DualAxisINS: the project's one FMI shell
//! ([`drins_fmi2_shell::export_fmi2!`]) over [`Trajectory`], which samples the
//! core's truth generators ([`drins::truth::routes`] for the named routes,
//! [`drins::truth::source`] for rest and CSV). [`vars`] is the variable
//! table. No physics lives here.

#![allow(clippy::missing_safety_doc)]

pub mod vars;

use drins::rng::{Rng, Stream};
use drins::truth::routes;
use drins::truth::source::{TruthSource, TruthSourceConfig};
use drins::units::DEG;
use drins_fmi2_shell::{FmiState, Model, LOG_EVENTS, R};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use vars::{Access, Outputs, Params};

/// Tolerance on the communication point and the stop time (s), as DualAxisINS.
pub const TIME_TOL_S: f64 = 1e-6;
const STATE_MAGIC: &[u8; 8] = b"DRINSTRJ";
const STATE_VERSION: u32 = 1;

/// Everything that evolves; this is what an FMU state holds.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Core {
    pub state: FmiState,
    pub start_time_s: f64,
    pub stop_time_s: Option<f64>,
    pub time_s: f64,
    pub params: Params,
    pub source: Option<TruthSource>,
    pub out: Outputs,
    pub gnss_rng: Rng,
}

impl Default for Core {
    fn default() -> Self {
        let params = Params::default();
        Core {
            state: FmiState::Instantiated,
            start_time_s: 0.0,
            stop_time_s: None,
            time_s: 0.0,
            gnss_rng: Rng::new(params.seed, Stream::Gnss),
            params,
            source: None,
            out: Outputs::default(),
        }
    }
}

/// One Trajectory instance.
#[derive(Debug, Default)]
pub struct Trajectory {
    pub core: Core,
    events: Vec<(usize, String)>,
    resource_dir: Option<PathBuf>,
}

/// The truth source configuration the parameters select.
pub fn source_config(p: &Params, resource_dir: Option<&PathBuf>) -> R<TruthSourceConfig> {
    let dur = |default_h: f64| {
        if p.duration_h == 0.0 {
            default_h
        } else {
            p.duration_h
        }
    };
    Ok(match p.kind {
        vars::KIND_STATIONARY => TruthSourceConfig::Stationary {
            latitude_deg: p.lat_deg,
            longitude_deg: p.lon_deg,
            height_m: p.height_m,
            roll_deg: 0.0,
            pitch_deg: 0.0,
            heading_deg: p.heading_deg,
        },
        vars::KIND_WUHAN_KAIFENG => {
            routes::WUHAN_KAIFENG.config(dur(routes::WUHAN_KAIFENG_H), p.seed)
        }
        vars::KIND_SHIP => routes::SHIP.config(dur(routes::SHIP_H), p.seed),
        vars::KIND_CSV => {
            if p.file.is_empty() {
                return Err(
                    "trajectory.file expected a CSV path for trajectory.kind = 3 but was empty"
                        .into(),
                );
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
        k => return Err(format!("trajectory.kind expected 0..3 but was {k}")),
    })
}

/// Wraps `a - b` into [-180, 180) deg.
fn wrap_deg(x: f64) -> f64 {
    (x + 180.0).rem_euclid(360.0) - 180.0
}

impl Trajectory {
    fn build(&self) -> R<TruthSource> {
        let cfg = source_config(&self.core.params, self.resource_dir.as_ref())?;
        TruthSource::new(&cfg).map_err(|e| format!("trajectory: {e}"))
    }

    /// The truth outputs at `t_s`, heading unwrapped relative to `prev_heading_deg`.
    fn truth_at(src: &TruthSource, t_s: f64, prev_heading_deg: Option<f64>) -> R<[f64; 9]> {
        let s = src.sample(t_s);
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

    fn var(&self, vr: u32, family: &str) -> R<&'static vars::Var> {
        let v = vars::by_vr(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        let fam = match v.ty {
            drins_fmi2_shell::xml::BaseType::Real => "Real",
            drins_fmi2_shell::xml::BaseType::Integer => "Integer",
            drins_fmi2_shell::xml::BaseType::Boolean => "Boolean",
            drins_fmi2_shell::xml::BaseType::String => "String",
        };
        if fam != family {
            return Err(format!(
                "value reference {vr} ({}) is of type {fam} but was accessed as {family}",
                v.name
            ));
        }
        Ok(v)
    }

    fn check_settable(&self, v: &vars::Var) -> R {
        if let Access::Output(_) = v.access {
            return Err(format!(
                "{} (vr {}) is an output and cannot be set",
                v.name, v.vr
            ));
        }
        if !matches!(
            self.core.state,
            FmiState::Instantiated | FmiState::InitializationMode
        ) {
            return Err(format!(
                "{} (vr {}) is a fixed parameter: expected Instantiated or InitializationMode but was {:?}",
                v.name, v.vr, self.core.state
            ));
        }
        Ok(())
    }
}

impl Model for Trajectory {
    type Saved = Core;

    fn guid() -> &'static str {
        vars::guid()
    }
    fn state(&self) -> FmiState {
        self.core.state
    }
    fn set_state(&mut self, s: FmiState) {
        self.core.state = s;
    }
    fn set_resource_dir(&mut self, dir: Option<PathBuf>) {
        self.resource_dir = dir;
    }
    fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> R {
        if !start_s.is_finite() {
            return Err(format!("startTime expected finite but was {start_s}"));
        }
        if let Some(stop) = stop_s {
            if !(stop.is_finite() && stop >= start_s) {
                return Err(format!(
                    "stopTime expected >= startTime = {start_s} but was {stop}"
                ));
            }
        }
        self.core.start_time_s = start_s;
        self.core.time_s = start_s;
        self.core.stop_time_s = stop_s;
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> R {
        self.core.state = FmiState::InitializationMode;
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> R {
        let src = self.build()?;
        let t0 = self.core.start_time_s;
        self.core.out = Outputs {
            truth: Self::truth_at(&src, t0, None)?,
            fix_lat_deg: 0.0,
            fix_lon_deg: 0.0,
            fix_valid: false,
        };
        self.core.out.fix_lat_deg = self.core.out.truth[0];
        self.core.out.fix_lon_deg = self.core.out.truth[1];
        self.core.source = Some(src);
        self.core.time_s = t0;
        self.core.gnss_rng = Rng::new(self.core.params.seed, Stream::Gnss);
        self.core.state = FmiState::StepComplete;
        self.events.push((
            LOG_EVENTS,
            format!(
                "initialized at t = {t0} s: trajectory.kind {} (seed {})",
                self.core.params.kind, self.core.params.seed
            ),
        ));
        Ok(())
    }
    fn terminate(&mut self) -> R {
        self.core.state = FmiState::Terminated;
        Ok(())
    }
    fn reset(&mut self) {
        self.core = Core::default();
        self.events.clear();
    }
    fn get(&self, vr: u32, family: &'static str) -> R<f64> {
        let v = self.var(vr, family)?;
        match v.access {
            Access::Param { get, .. } => Ok(get(&self.core.params)),
            Access::Text { .. } => unreachable!("String variables are rejected by var()"),
            Access::Output(get) => {
                if self.core.source.is_some() {
                    Ok(get(&self.core.out))
                } else {
                    // InitializationMode: the trajectory as it would be built now.
                    let src = self
                        .build()
                        .map_err(|e| format!("{} (vr {vr}) cannot be computed yet: {e}", v.name))?;
                    let truth = Self::truth_at(&src, self.core.start_time_s, None)?;
                    Ok(get(&Outputs {
                        truth,
                        fix_lat_deg: truth[0],
                        fix_lon_deg: truth[1],
                        fix_valid: false,
                    }))
                }
            }
        }
    }
    fn set(&mut self, vr: u32, family: &'static str, value: f64) -> R {
        let v = self.var(vr, family)?;
        self.check_settable(v)?;
        vars::check_value(v, value)?;
        if let Access::Param { set, .. } = v.access {
            set(&mut self.core.params, value);
        }
        Ok(())
    }
    fn get_string(&self, vr: u32) -> R<String> {
        let v = self.var(vr, "String")?;
        match v.access {
            Access::Text { get, .. } => Ok(get(&self.core.params).to_string()),
            _ => unreachable!("only String variables pass var()"),
        }
    }
    fn set_string(&mut self, vr: u32, value: &str) -> R {
        let v = self.var(vr, "String")?;
        self.check_settable(v)?;
        if let Access::Text { set, .. } = v.access {
            set(&mut self.core.params, value);
        }
        Ok(())
    }
    fn do_step(&mut self, t_s: f64, h_s: f64) -> R {
        let c = &mut self.core;
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(format!("communicationStepSize expected > 0 but was {h_s}"));
        }
        if !t_s.is_finite() || (t_s - c.time_s).abs() > TIME_TOL_S {
            return Err(format!(
                "currentCommunicationPoint expected {} (the end of the last step) but was {t_s}",
                c.time_s
            ));
        }
        if let Some(stop) = c.stop_time_s {
            if t_s + h_s > stop + TIME_TOL_S {
                return Err(format!("currentCommunicationPoint + communicationStepSize expected <= stopTime = {stop} but was {}", t_s + h_s));
            }
        }
        let src = c
            .source
            .as_ref()
            .ok_or_else(|| "no trajectory (not initialized)".to_string())?;
        let t_new = t_s + h_s;
        let truth = Self::truth_at(src, t_new, Some(c.out.truth[8]))?;
        // A fix time inside (t, t + h] raises fix.valid at t + h for one step.
        let fix_due = [c.params.gnss_t1_h, c.params.gnss_t2_h].iter().any(|th| {
            *th > 0.0 && th * 3600.0 > t_s + TIME_TOL_S && th * 3600.0 <= t_new + TIME_TOL_S
        });
        let mut event = None;
        if fix_due {
            let lat = truth[0] * DEG;
            let drins::earth::Radii { r_m: rm, r_n: rn } = drins::earth::radii(lat);
            let dn = c.params.gnss_noise_m * c.gnss_rng.normal();
            let de = c.params.gnss_noise_m * c.gnss_rng.normal();
            c.out.fix_lat_deg = truth[0] + dn / (rm + truth[2]) / DEG;
            c.out.fix_lon_deg = truth[1] + de / ((rn + truth[2]) * lat.cos()) / DEG;
            event = Some(format!(
                "GNSS fix ({}, {}) deg valid at t = {t_new} s",
                c.out.fix_lat_deg, c.out.fix_lon_deg
            ));
        }
        c.out.fix_valid = fix_due;
        c.out.truth = truth;
        c.time_s = t_new;
        if let Some(m) = event {
            self.events.push((LOG_EVENTS, m));
        }
        Ok(())
    }
    fn take_events(&mut self) -> Vec<(usize, String)> {
        std::mem::take(&mut self.events)
    }
    fn save(&self) -> Core {
        self.core.clone()
    }
    fn restore(&mut self, s: &Core) {
        self.core = s.clone();
    }
    fn saved_bytes(s: &Core) -> Vec<u8> {
        let mut out = Vec::with_capacity(4096);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_VERSION.to_le_bytes());
        out.extend_from_slice(vars::guid().as_bytes());
        bincode::serialize_into(&mut out, s).expect("bincode into a Vec cannot fail");
        out
    }
    fn saved_from_bytes(bytes: &[u8]) -> R<Core> {
        let g = vars::guid().as_bytes();
        let head = 12 + g.len();
        if bytes.len() < head || &bytes[..8] != STATE_MAGIC {
            return Err(format!(
                "FMU state expected to start with \"DRINSTRJ\" but it does not ({} bytes)",
                bytes.len()
            ));
        }
        let v = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if v != STATE_VERSION {
            return Err(format!(
                "FMU state version expected {STATE_VERSION} but was {v}"
            ));
        }
        if &bytes[12..head] != g {
            return Err("FMU state was written by an FMU with a different GUID".into());
        }
        bincode::deserialize(&bytes[head..])
            .map_err(|e| format!("FMU state cannot be decoded: {e}"))
    }
    fn last_successful_time(&self) -> f64 {
        self.core.time_s
    }
}

// The 34 FMI functions (feature `fmi-exports`, on in the packaged FMU).
#[cfg(feature = "fmi-exports")]
drins_fmi2_shell::export_fmi2!(Trajectory, drins_fmi2_shell::xml::LOG_CATEGORIES);

#[cfg(test)]
mod tests {
    use super::*;

    fn vr(n: &str) -> u32 {
        vars::by_name(n).unwrap().vr
    }

    fn started(kind: i32, extra: &[(&str, f64)]) -> Trajectory {
        let mut m = Trajectory::default();
        m.setup_experiment(0.0, None).unwrap();
        m.enter_initialization_mode().unwrap();
        m.set(vr("trajectory.kind"), "Integer", kind as f64)
            .unwrap();
        for (n, x) in extra {
            let fam = if n.ends_with("seed") {
                "Integer"
            } else {
                "Real"
            };
            m.set(vr(n), fam, *x).unwrap();
        }
        m.exit_initialization_mode().unwrap();
        m
    }

    #[test]
    fn outputs_are_the_core_route_sampled_at_the_communication_points() {
        let mut m = started(1, &[("trajectory.duration", 2.0), ("trajectory.seed", 3.0)]);
        let route = TruthSource::new(&routes::WUHAN_KAIFENG.config(2.0, 3)).unwrap();
        let mut t = 0.0;
        for _ in 0..50 {
            m.do_step(t, 20.0).unwrap();
            t += 20.0;
        }
        let s = route.sample(t);
        assert_eq!(
            m.get(vr("truth.latitude"), "Real").unwrap(),
            s.lat_rad / DEG
        );
        assert_eq!(m.get(vr("truth.v_north"), "Real").unwrap(), s.v_eb_n[1]);
    }

    #[test]
    fn fixes_are_one_step_pulses_near_the_truth() {
        let mut m = started(
            0,
            &[("gnss.t1", 0.01), ("gnss.t2", 0.02), ("gnss.noise", 5.0)],
        );
        let mut pulses = Vec::new();
        let mut t = 0.0;
        for _ in 0..100 {
            m.do_step(t, 1.0).unwrap();
            t += 1.0;
            if m.get(vr("fix.valid"), "Boolean").unwrap() == 1.0 {
                pulses.push(t);
                let dlat = (m.get(vr("fix.latitude"), "Real").unwrap() - 30.3947) * 111e3;
                assert!(dlat.abs() < 50.0 && dlat != 0.0, "{dlat}");
            }
        }
        assert_eq!(pulses, vec![36.0, 72.0]);
    }

    #[test]
    fn heading_is_unwrapped_and_bad_parameters_are_named() {
        let mut m = Trajectory::default();
        m.enter_initialization_mode().unwrap();
        let e = m.set(vr("trajectory.kind"), "Integer", 9.0).unwrap_err();
        assert!(e.contains("trajectory.kind") && e.contains('9'), "{e}");
        m.set(vr("trajectory.kind"), "Integer", 3.0).unwrap();
        let e = m.exit_initialization_mode().unwrap_err();
        assert!(e.contains("trajectory.file"), "{e}");
        m.set_string(vr("trajectory.file"), "/nonexistent.csv")
            .unwrap();
        let e = m.exit_initialization_mode().unwrap_err();
        assert!(e.contains("nonexistent"), "{e}");
        assert_eq!(wrap_deg(358.0), -2.0);
        assert_eq!(359.0 + wrap_deg(1.0 - 359.0), 361.0);
    }

    #[test]
    fn state_bytes_round_trip_bit_identical() {
        let mut m = started(2, &[("trajectory.duration", 1.0), ("gnss.t1", 0.1)]);
        m.do_step(0.0, 100.0).unwrap();
        let b = Trajectory::saved_bytes(&m.save());
        m.do_step(100.0, 300.0).unwrap();
        let a = m.core.out.clone();
        m.restore(&Trajectory::saved_from_bytes(&b).unwrap());
        m.do_step(100.0, 300.0).unwrap();
        assert_eq!(a, m.core.out);
        assert!(a.fix_valid);
        assert!(Trajectory::saved_from_bytes(&b[..10]).is_err());
    }
}
