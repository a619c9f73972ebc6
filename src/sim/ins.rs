//! The INS half of the simulator ([`Ins`]): the sensor errors and their noise
//! streams, the damping loops and their references, the strapdown
//! mechanization, the resets and the scheduled fixes. It depends on the seed;
//! it steps on the [`TruthTick`]s of a [`Truth`] and reads that truth for its
//! fixes, so one truth can drive many of them (a batch).

use super::truth::{Truth, TruthTick};
use crate::config::{LogSi, SimSi, VerticalMode};
use crate::error::{Error, Result};
use crate::imu::ImuErrors;
use crate::mechanization::{update, Corrections, Increments, Kinematics};
use crate::reset::{Fix, ResetContext, ResetState};
use crate::rng::{Rng, Stream};
use crate::truth::TruthSample;
use crate::turntable::Turntable;
use nalgebra::Vector3;

/// Damping loop gains, fixed at construction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Damping {
    pub(crate) enabled: bool,
    /// 2ζω_s (1/s).
    pub(crate) k_h: f64,
    /// How the vertical channel is held.
    pub(crate) vertical: VerticalMode,
    /// Vertical loop gains (`loop`): ḣ −= k1 δh, v̇_U −= k2 δh.
    pub(crate) k1: f64,
    pub(crate) k2: f64,
}

/// Height error (m) at which the free vertical channel counts as diverged
/// ([`vertical_divergence_time_s`]).
pub const VERTICAL_DIVERGENCE_M: f64 = 100.0;

/// The divergence time of the free vertical channel (s): the time at which
/// the 1σ height error driven by the accelerometer reaches
/// [`VERTICAL_DIVERGENCE_M`] (docs/model.md, "Vertical channel"). With
/// ω_v = √(2g/R) (R = the semi-major axis, as the loop's k₂), the free
/// channel δḧ = ω_v² δh + b + w gives from rest
///
///   σ_h²(t) = (b/ω_v²)² (cosh ω_vt − 1)² + q/ω_v² · (sinh(2ω_vt)/(4ω_v) − t/2),
///
/// b = √(|b_fixed|² + σ_b² + σ_GM² + (max|S_fixed|·g)² + (σ_S·g)²) (the fixed
/// bias vector as if it pointed up, the random constant, the Gauss-Markov 1σ,
/// and the scale factors on gravity), at least g·2⁻⁵² (the
/// rounding of one velocity increment, so that an error-free IMU has a
/// finite time too), and q = VRW² (m²/s³). Solved for σ_h = 100 m by
/// bisection. Beyond it the error grows e-fold every 1/ω_v ≈ 570 s.
pub fn vertical_divergence_time_s(cfg: &SimSi, lat_rad: f64, h_m: f64) -> f64 {
    let e = crate::earth::EarthAt::new(lat_rad, h_m, &Vector3::zeros());
    let w = (2.0 * e.g_mps2 / crate::earth::A_M).sqrt();
    let a = &cfg.accel;
    let fixed = Vector3::from(a.bias_mps2).norm_squared();
    let scale = a.scale_factor.iter().fold(0.0f64, |m, s| m.max(s.abs()));
    let b = (fixed
        + a.bias_sigma_mps2.powi(2)
        + a.gm_sigma_mps2.powi(2)
        + (scale * e.g_mps2).powi(2)
        + (a.scale_factor_sigma * e.g_mps2).powi(2))
    .sqrt()
    .max(e.g_mps2 * f64::EPSILON);
    let q = a.vrw_mps_per_sqrt_s.powi(2);
    let var = |t: f64| {
        let x = w * t;
        let bias = b / (w * w) * (x.cosh() - 1.0);
        bias * bias + q / (w * w) * ((2.0 * x).sinh() / (4.0 * w) - t / 2.0)
    };
    let target = VERTICAL_DIVERGENCE_M * VERTICAL_DIVERGENCE_M;
    // σ_h(60/ω_v) > 100 m for any b ≥ g·2⁻⁵².
    let (mut lo, mut hi) = (0.0, 60.0 / w);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if var(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The damping gains and the reset context of `cfg` for a run starting at
/// latitude `lat_rad`, height `h_m` (shared with `covariance`).
pub(crate) fn loops(cfg: &SimSi, lat_rad: f64, h_m: f64) -> (Damping, ResetContext) {
    let e = crate::earth::EarthAt::new(lat_rad, h_m, &Vector3::zeros());
    let tau = cfg.damping.vertical_time_constant_s;
    let damping = Damping {
        enabled: cfg.damping.enabled,
        k_h: 2.0 * cfg.damping.ratio * e.schuler_rad_s(),
        vertical: cfg.damping.vertical_mode,
        k1: 2.0 / tau,
        // 1/τ² plus the 2g/R of the free-air gradient the loop must overcome.
        k2: 1.0 / (tau * tau) + 2.0 * e.g_mps2 / crate::earth::A_M,
    };
    let ctx = ResetContext {
        lag_s: if cfg.damping.enabled && damping.k_h > 0.0 {
            damping.k_h / (e.schuler_rad_s() * e.schuler_rad_s())
        } else {
            0.0
        },
        gyro_psd_rad2_per_s: cfg.gyro.arw_rad_per_sqrt_s.powi(2),
        fix_sigma_m: cfg.reset.fix_noise_m,
    };
    (damping, ctx)
}

/// The scheduled fixes: their ticks (from `reset.fix_times_h`, each at least
/// tick 1 and each after the one before: [`ResetConfig::check_fix_times`]
/// refuses two on one tick) and the next one to take.
///
/// [`ResetConfig::check_fix_times`]: crate::reset::ResetConfig::check_fix_times
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FixSchedule {
    ticks: Vec<u64>,
    pub(crate) next: usize,
}

impl FixSchedule {
    fn new(cfg: &SimSi, dt_s: f64) -> Self {
        let ticks = cfg
            .reset
            .fix_times_s
            .iter()
            .map(|t| crate::reset::fix_tick(*t, dt_s))
            .collect();
        FixSchedule { ticks, next: 0 }
    }

    /// The end of the next chunk of ticks from `tick` toward `end`: the next
    /// scheduled fix if it comes first.
    #[inline]
    pub(crate) fn chunk_end(&self, tick: u64, end: u64) -> u64 {
        match self.ticks.get(self.next) {
            Some(&f) if f > tick && f <= end => f,
            _ => end,
        }
    }

    /// True (and the fix counted as done) if a scheduled fix falls on `tick`.
    #[inline]
    pub(crate) fn take(&mut self, tick: u64) -> bool {
        let due = self.ticks.get(self.next) == Some(&tick);
        if due {
            self.next += 1;
        }
        due
    }

    /// Checks a restored `next` against the tick reached: every fix before
    /// it taken, none after it.
    pub(crate) fn check(&self, tick: u64) -> Result<()> {
        let n = self.next;
        if n > self.ticks.len()
            || n > 0 && self.ticks[n - 1] > tick
            || n < self.ticks.len() && self.ticks[n] <= tick
        {
            return Err(Error::State {
                reason: format!(
                    "next scheduled fix {n} (of fix ticks {:?}) is inconsistent with tick {tick}",
                    self.ticks
                ),
            });
        }
        Ok(())
    }
}

/// The measured rates of the ticks of one call, summed, and their means.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Sums {
    pub gyro: Vector3<f64>,
    pub accel: Vector3<f64>,
    pub count: u64,
    pub mean_gyro: Vector3<f64>,
    pub mean_accel: Vector3<f64>,
}

/// The INS half: what comes from the configuration (tick length, damping
/// gains and reference errors, fix noise and schedule, the encoders) and what
/// evolves (the IMU's noise streams, the navigation state, the references,
/// the reset, the sums).
#[derive(Debug, Clone)]
pub(crate) struct Ins {
    dt_s: f64,
    damping: Damping,
    height_noise_m: f64,
    log: LogSi,
    fix_noise_m: f64,
    /// The turntable with this INS's seed: its encoder readings.
    pub(crate) encoders: Turntable,
    pub(crate) fixes: FixSchedule,
    pub(crate) imu: ImuErrors,
    pub(crate) kin: Kinematics,
    pub(crate) prev: Increments,
    pub(crate) external_ref: Option<[f64; 2]>,
    /// Noise of the height and the velocity (log) references: one stream each.
    pub(crate) height_rng: Rng,
    pub(crate) log_rng: Rng,
    pub(crate) reset: ResetState,
    pub(crate) fix_rng: Rng,
    pub(crate) sums: Sums,
    /// The latitude terms of the mechanization (a memo: any contents give
    /// the same numbers).
    memo: crate::earth::LatMemo,
}

impl Ins {
    /// The INS of the SI view `cfg` of a validated configuration aligned on
    /// the truth `truth` of the start sample `initial`, with the initial
    /// alignment error.
    pub(crate) fn new(
        cfg: &SimSi,
        dt_s: f64,
        initial: &TruthSample,
        truth: &Kinematics,
        encoders: Turntable,
    ) -> Self {
        let imu = ImuErrors::new(&cfg.gyro, &cfg.accel, dt_s, cfg.seed);
        // Initial alignment error: Ĉ = exp(−[φ×]) C.
        let a = &cfg.align;
        let phi0 = Vector3::new(a.error_east_rad, a.error_north_rad, a.error_up_rad);
        let mut kin = *truth;
        kin.q_s_n = crate::errors::with_attitude_error(&truth.q_s_n, &phi0);
        let (damping, reset_ctx) = loops(cfg, initial.lat_rad, initial.h_m);
        let z = Vector3::zeros();
        Ins {
            dt_s,
            damping,
            height_noise_m: cfg.damping.height_noise_m,
            log: cfg.damping.log.clone(),
            fix_noise_m: cfg.reset.fix_noise_m,
            encoders,
            fixes: FixSchedule::new(cfg, dt_s),
            imu,
            kin,
            prev: Increments::new(dt_s),
            external_ref: None,
            height_rng: Rng::new(cfg.seed, Stream::HeightNoise),
            log_rng: Rng::new(cfg.seed, Stream::LogNoise),
            reset: ResetState::new(&cfg.reset, reset_ctx),
            fix_rng: Rng::new(cfg.seed, Stream::Fix),
            sums: Sums {
                gyro: z,
                accel: z,
                count: 0,
                mean_gyro: z,
                mean_accel: z,
            },
            memo: Default::default(),
        }
    }

    /// The INS half of a tick: sensor errors on the ideal increments,
    /// damping references from the truth at k−1, mechanization.
    #[inline]
    pub(crate) fn step(&mut self, t: &TruthTick) {
        let corr = self.corrections(t);
        let (dtheta_m, dv_m) = self.imu.apply(&t.dtheta, &t.dv);
        self.sums.gyro += dtheta_m;
        self.sums.accel += dv_m;
        self.sums.count += 1;
        update(
            &mut self.kin,
            &mut self.prev,
            &dtheta_m,
            &dv_m,
            &corr,
            self.dt_s,
            &mut self.memo,
        );
    }

    /// Damping references come from the truth at k−1, like the mechanization's
    /// terms. `hold` sets the height and vertical velocity at k−1 to the
    /// references before the tick runs, so the tick's Earth terms and
    /// Coriolis see no vertical error.
    #[inline]
    fn corrections(&mut self, t: &TruthTick) -> Corrections {
        let (mut accel_n, h_rate_mps) = match self.damping.vertical {
            VerticalMode::Loop => {
                let dh = self.kin.h_m - self.height_reference(t.h_m);
                (
                    Vector3::new(0.0, 0.0, -self.damping.k2 * dh),
                    -self.damping.k1 * dh,
                )
            }
            VerticalMode::Hold => {
                self.kin.h_m = self.height_reference(t.h_m);
                self.kin.v_eb_n.z = t.v_eb_n.z;
                (Vector3::zeros(), 0.0)
            }
            VerticalMode::Free => (Vector3::zeros(), 0.0),
        };
        if self.damping.enabled {
            let r = self.velocity_reference(&t.v_eb_n);
            accel_n.x = -self.damping.k_h * (self.kin.v_eb_n.x - r[0]);
            accel_n.y = -self.damping.k_h * (self.kin.v_eb_n.y - r[1]);
        }
        Corrections {
            accel_n,
            h_rate_mps,
        }
    }

    #[inline]
    fn height_reference(&mut self, truth_h_m: f64) -> f64 {
        let sigma = self.height_noise_m;
        if sigma > 0.0 {
            truth_h_m + sigma * self.height_rng.normal()
        } else {
            truth_h_m
        }
    }

    #[inline]
    fn velocity_reference(&mut self, truth_v: &Vector3<f64>) -> [f64; 2] {
        if let Some(r) = self.external_ref {
            return r;
        }
        let log = &self.log;
        let s = 1.0 + log.scale_factor;
        let mut r = [
            truth_v.x * s + log.bias_east_mps,
            truth_v.y * s + log.bias_north_mps,
        ];
        if log.noise_mps > 0.0 {
            r[0] += log.noise_mps * self.log_rng.normal();
            r[1] += log.noise_mps * self.log_rng.normal();
        }
        r
    }

    /// The scheduled fix at the current tick of `truth`, if one is due.
    pub(crate) fn fix_if_due(&mut self, truth: &Truth) -> Result<()> {
        if self.fixes.take(truth.tick()) {
            self.scheduled_fix(truth)
        } else {
            Ok(())
        }
    }

    /// A position fix of the truth now, with the fix noise.
    fn scheduled_fix(&mut self, truth: &Truth) -> Result<()> {
        let sigma = self.fix_noise_m;
        let (n_m, e_m) = if sigma > 0.0 {
            (sigma * self.fix_rng.normal(), sigma * self.fix_rng.normal())
        } else {
            (0.0, 0.0)
        };
        let k = &truth.now.kin;
        let c = k.lat_rad.cos();
        let crate::earth::Radii { r_m: rm, r_n: rn } = crate::earth::radii(k.lat_rad);
        let fix = Fix {
            lat_rad: k.lat_rad + n_m / (rm + k.h_m),
            lon_rad: k.lon_rad + e_m / ((rn + k.h_m) * c),
        };
        let t = truth.time_s();
        // The scheduled times are validated at construction, but an external
        // fix in between (apply_fix) can pair with a scheduled one into a TPR
        // interval the reset rejects: that is the caller's error, reported.
        self.apply_reset(&fix, t).map_err(|e| match e {
            Error::InvalidInput { reason, .. } => Error::input(
                "reset.fix_times_h",
                format!("scheduled fix at t = {t} s: {reason}"),
            ),
            e => e,
        })
    }

    /// A reset moves the INS state: the mid-interval Earth terms restart from
    /// the new state instead of extrapolating across the jump. A fix refused
    /// before it moved anything (a bad fix) changes nothing.
    pub(crate) fn apply_reset(&mut self, fix: &Fix, t_s: f64) -> Result<()> {
        let before = self.kin;
        let r = self.reset.apply(&mut self.kin, fix, t_s);
        if r.is_ok() || self.kin != before {
            self.prev.restart_earth();
        }
        r
    }

    /// Starts the sums of one call's increments (for the mean rates).
    pub(crate) fn clear_sums(&mut self) {
        self.sums.gyro = Vector3::zeros();
        self.sums.accel = Vector3::zeros();
        self.sums.count = 0;
    }

    /// The means of the summed rates (kept as they were if no tick was summed).
    pub(crate) fn update_means(&mut self) {
        let s = &mut self.sums;
        if s.count > 0 {
            let n = s.count as f64 * self.dt_s;
            s.mean_gyro = s.gyro / n;
            s.mean_accel = s.accel / n;
        }
    }

    /// An error if the navigation state is no longer finite (at `tick`).
    pub(crate) fn check_finite(&self, tick: u64) -> Result<()> {
        let k = &self.kin;
        let ok = k.lat_rad.is_finite()
            && k.lon_rad.is_finite()
            && k.h_m.is_finite()
            && k.v_eb_n.iter().all(|x| x.is_finite())
            && k.q_s_n.coords.iter().all(|x| x.is_finite());
        if ok {
            Ok(())
        } else {
            Err(Error::NonFinite {
                what: "INS state".into(),
                at_tick: tick,
            })
        }
    }
}
