//! One analysis: the augmented state, the truth and sensor frame along the
//! scenario, the output rows, and the loop over steps, fixes and outputs.

use super::discretize::DiscCache;
use super::resets::MethodState;
use super::sensors::{constants, Const};
use super::*;
use crate::attitude::{q_b_n_from_euler, q_s_b_from_gimbals};
use crate::config::{SimSi, VerticalMode};
use crate::earth::EarthAt;
use crate::psi_model::Gains;
use crate::reset::ResetContext;
use crate::truth::source::{TruthSource, TruthSourceConfig};
use crate::turntable::Turntable;
use crate::units::*;
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3};

/// The truth and the sensor frame at one instant.
pub(super) struct Frame {
    pub(super) earth: EarthAt,
    pub(super) q_s_n: UnitQuaternion<f64>,
    pub(super) f_n: Vector3<f64>,
    pub(super) v_n: Vector3<f64>,
}

pub(super) struct Analysis {
    pub(super) scenario: Scenario,
    /// The scenario's configuration in SI.
    pub(super) si: SimSi,
    pub(super) source: TruthSource,
    pub(super) stationary: bool,
    /// The truth of a vehicle at rest: Earth terms, C_b^n, f^n.
    pub(super) at_rest: Option<(EarthAt, UnitQuaternion<f64>, Vector3<f64>)>,
    pub(super) turntable: Turntable,
    pub(super) gains: Gains,
    pub(super) ctx: ResetContext,
    /// State dimension (nav + GM + memory).
    pub(super) m: usize,
    pub(super) gm_g: Option<(usize, f64, f64)>,
    pub(super) gm_a: Option<(usize, f64, f64)>,
    pub(super) consts: Vec<(Const, f64)>,
    pub(super) fixed_g: Vector3<f64>,
    pub(super) fixed_a: Vector3<f64>,
    /// Continuous process noise PSD on the nav states.
    pub(super) qc: M9,
    /// Mean input on the nav states from the log errors (per unit v, per unit 1).
    pub(super) log_bias_n: Vector3<f64>,
    pub(super) log_scale: f64,
    /// Does any input depend on C_s^n(t)?
    pub(super) frame_dependent: bool,
    pub(super) mean: DVector<f64>,
    pub(super) gamma: DMatrix<f64>,
    pub(super) p: DMatrix<f64>,
    pub(super) method_state: MethodState,
    pub(super) cache: DiscCache,
    /// Rows after this time (s) are not followed ([`CovRow::followed`]).
    pub(super) follow_until_s: f64,
}

impl Analysis {
    pub(super) fn new(s: &Scenario) -> Result<Self> {
        let si = s.sim.si()?;
        let cfg = &si;
        let source = s.truth_source()?;
        let stationary = matches!(s.truth, TruthSourceConfig::Stationary { .. });
        let turntable = Turntable::new(&cfg.turntable, cfg.seed)?;
        let t0 = source.sample(0.0);
        let (damping, ctx) = crate::sim::loops(cfg, t0.lat_rad, t0.h_m);
        let gains = Gains {
            k_h: if damping.enabled { damping.k_h } else { 0.0 },
            k1: damping.k1,
            k2: damping.k2,
            vertical: damping.vertical,
        };
        // Free: the linear propagation follows the simulator up to the
        // divergence time only (module docs, "Where the model cannot follow").
        let follow_until_s = match damping.vertical {
            VerticalMode::Free => crate::sim::vertical_divergence_time_s(cfg, t0.lat_rad, t0.h_m),
            VerticalMode::Loop | VerticalMode::Hold => f64::INFINITY,
        };
        let ctx = ctx.floored(&cfg.reset);
        let mut m = 9;
        let mut gm = |sigma: f64, tau: f64| {
            (sigma > 0.0).then(|| {
                m += 3;
                (m - 3, sigma, tau)
            })
        };
        let gm_g = gm(cfg.gyro.gm_sigma_rad_s, cfg.gyro.gm_tau_s);
        let gm_a = gm(cfg.accel.gm_sigma_mps2, cfg.accel.gm_tau_s);
        let (method_state, m) = MethodState::new(&cfg.reset, m);
        let consts = constants(cfg);
        let fixed_g = Vector3::from(cfg.gyro.bias_rad_s);
        let fixed_a = Vector3::from(cfg.accel.bias_mps2);
        let dt_imu = 1.0 / cfg.imu_rate_hz;
        let mut qc = M9::zeros();
        let q_g = cfg.gyro.arw_rad_per_sqrt_s.powi(2);
        let q_a = cfg.accel.vrw_mps_per_sqrt_s.powi(2);
        for i in 0..3 {
            qc[(PSI + i, PSI + i)] = q_g;
            qc[(DV + i, DV + i)] = q_a;
        }
        let d = &cfg.damping;
        if gains.k_h > 0.0 {
            // v̇ −= k_h(v − v_ref), v_ref = (1 + s)v + b + w: k_h w is white, PSD k_h²σ²Δt.
            let q_log = (gains.k_h * d.log.noise_mps).powi(2) * dt_imu;
            qc[(DV, DV)] += q_log;
            qc[(DV + 1, DV + 1)] += q_log;
        }
        let (iu, ivu) = (DR + 2, DV + 2);
        match gains.vertical {
            VerticalMode::Loop => {
                // Height reference h + w: ḣ −= k1(δh − w), v̇_U −= k2(δh − w).
                let qh = d.height_noise_m.powi(2) * dt_imu;
                qc[(iu, iu)] += gains.k1 * gains.k1 * qh;
                qc[(ivu, ivu)] += gains.k2 * gains.k2 * qh;
                qc[(iu, ivu)] += gains.k1 * gains.k2 * qh;
                qc[(ivu, iu)] += gains.k1 * gains.k2 * qh;
            }
            // Held: δh = δv_U = 0 (`propagate` keeps them there); the
            // reference's noise on δh is not modelled. Free: no reference.
            VerticalMode::Hold | VerticalMode::Free => {}
        }
        let log_bias_n = if gains.k_h > 0.0 {
            Vector3::new(d.log.bias_east_mps, d.log.bias_north_mps, 0.0) * gains.k_h
        } else {
            Vector3::zeros()
        };
        // The one configuration value not read from the SI view: k_h·ppm·PPM
        // in this order keeps the analysis bit for bit (k_h·(ppm·PPM), the SI
        // view's, can differ in the last bit).
        let log_scale = if gains.k_h > 0.0 {
            gains.k_h * s.sim.damping.log.scale_factor_ppm * PPM
        } else {
            0.0
        };
        let frame_dependent = !consts.is_empty()
            || gm_g.is_some()
            || gm_a.is_some()
            || fixed_g != Vector3::zeros()
            || fixed_a != Vector3::zeros();
        let nc = consts.len();
        let mut mean = DVector::zeros(m);
        let a = &cfg.align;
        let phi0 = Vector3::new(a.error_east_rad, a.error_north_rad, a.error_up_rad);
        // ψ(0) = φ(0): no position error at the start.
        mean.fixed_rows_mut::<3>(PSI).copy_from(&phi0);
        let mut p = DMatrix::zeros(m, m);
        for (i0, sigma, _) in gm_g.iter().chain(gm_a.iter()) {
            for i in 0..3 {
                p[(i0 + i, i0 + i)] = sigma * sigma;
            }
        }
        let at_rest = stationary.then(|| {
            let e = EarthAt::new(t0.lat_rad, t0.h_m, &Vector3::zeros());
            (
                e,
                q_b_n_from_euler(&t0.euler),
                Vector3::new(0.0, 0.0, e.g_mps2),
            )
        });
        Ok(Analysis {
            scenario: s.clone(),
            si,
            source,
            stationary,
            at_rest,
            turntable,
            gains,
            ctx,
            m,
            gm_g,
            gm_a,
            consts,
            fixed_g,
            fixed_a,
            qc,
            log_bias_n,
            log_scale,
            frame_dependent,
            mean,
            gamma: DMatrix::zeros(m, nc),
            p,
            method_state,
            cache: DiscCache::default(),
            follow_until_s,
        })
    }

    pub(super) fn frame(&self, t_s: f64) -> Frame {
        if let Some((earth, q_b_n, f_n)) = &self.at_rest {
            let g = self.turntable.angles(t_s);
            return Frame {
                earth: *earth,
                q_s_n: q_b_n * q_s_b_from_gimbals(g.inner_rad, g.outer_rad),
                f_n: *f_n,
                v_n: Vector3::zeros(),
            };
        }
        let smp = self.source.sample(t_s);
        let v_n = Vector3::from(smp.v_eb_n);
        let earth = EarthAt::new(smp.lat_rad, smp.h_m, &v_n);
        let g = self.turntable.angles(t_s);
        let q_s_n = q_b_n_from_euler(&smp.euler) * q_s_b_from_gimbals(g.inner_rad, g.outer_rad);
        let f_n = if self.stationary {
            Vector3::new(0.0, 0.0, earth.g_mps2)
        } else {
            // f = v̇ + (2ω_ie + ω_en) × v − g^n, v̇ by a central difference.
            let dt = 0.5;
            let a = (Vector3::from(self.source.sample(t_s + dt).v_eb_n)
                - Vector3::from(self.source.sample((t_s - dt).max(0.0)).v_eb_n))
                / (t_s + dt - (t_s - dt).max(0.0));
            a + (2.0 * earth.omega_ie_n + earth.omega_en_n).cross(&v_n)
                + Vector3::new(0.0, 0.0, earth.g_mps2)
        };
        Frame {
            earth,
            q_s_n,
            f_n,
            v_n,
        }
    }

    /// δθ^n per metre of [δE, δN] at `e` (eq 9): columns for δE and δN.
    pub(super) fn dtheta_of_dr(e: &EarthAt) -> [[f64; 3]; 2] {
        let per_e = e.inv_rn_h_cos * e.cos_lat;
        let per_n = e.inv_rm_h;
        // δθ = [−δL, δλ cos L, δλ sin L]
        [
            [0.0, per_e, per_e * e.sin_lat / e.cos_lat],
            [-per_n, 0.0, 0.0],
        ]
    }

    /// The output row at `t_s`.
    fn row(&self, t_s: f64) -> CovRow {
        if t_s > self.follow_until_s {
            return CovRow::not_followed(t_s / HOUR_S);
        }
        let e = self.frame(t_s).earth;
        let d = Self::dtheta_of_dr(&e);
        let m = self.m;
        let mut l = DMatrix::zeros(5, m);
        for i in 0..3 {
            l[(i, PSI + i)] = 1.0;
            l[(i, DR)] += d[0][i];
            l[(i, DR + 1)] += d[1][i];
        }
        l[(3, DR + 1)] = 1.0;
        l[(4, DR)] = 1.0;
        let mu = &l * &self.mean;
        let mut cov = &l * &self.p * l.transpose();
        if !self.consts.is_empty() {
            let lg = &l * &self.gamma;
            let sig2 =
                DVector::from_iterator(self.consts.len(), self.consts.iter().map(|c| c.1 * c.1));
            cov += &lg * DMatrix::from_diagonal(&sig2) * lg.transpose();
        }
        let sd = |i: usize| root(cov[(i, i)]);
        CovRow {
            time_h: t_s / HOUR_S,
            mean_phi_east_arcmin: mu[0] / ARCMIN,
            sigma_phi_east_arcmin: sd(0) / ARCMIN,
            mean_phi_north_arcmin: mu[1] / ARCMIN,
            sigma_phi_north_arcmin: sd(1) / ARCMIN,
            mean_phi_up_arcmin: mu[2] / ARCMIN,
            sigma_phi_up_arcmin: sd(2) / ARCMIN,
            mean_north_m: mu[3],
            sigma_north_m: sd(3),
            mean_east_m: mu[4],
            sigma_east_m: sd(4),
            sigma_radial_m: root(cov[(3, 3)] + cov[(4, 4)]),
            rms_radial_m: root(mu[3] * mu[3] + mu[4] * mu[4] + cov[(3, 3)] + cov[(4, 4)]),
            followed: true,
        }
    }

    pub(super) fn run(mut self) -> Result<Vec<CovRow>> {
        let run = &self.scenario.run;
        let end_s = run.duration_h * HOUR_S;
        let out_s = run.output_interval_s;
        let fixes: Vec<f64> = self
            .si
            .reset
            .fix_times_s
            .iter()
            .copied()
            .filter(|t| *t <= end_s)
            .collect();
        let mut rows = vec![self.row(0.0)];
        let mut t = 0.0;
        let mut next_out = 1u64;
        let mut next_fix = 0usize;
        let h_max = if self.stationary {
            DWELL_STEP_S.min(out_s)
        } else {
            MOVING_TRUTH_STEP_S
        };
        while t < end_s {
            let t_out = (next_out as f64 * out_s).min(end_s);
            let t_fix = fixes.get(next_fix).copied().unwrap_or(f64::INFINITY);
            let event = t_out.min(t_fix);
            let limit = if self.frame_dependent && self.stationary {
                match self.turntable.dwell_until(t) {
                    Some(end) => h_max.min(end - t),
                    None => MOVE_STEP_S,
                }
            } else {
                h_max
            };
            let t_next = if t + limit >= event - 1e-9 {
                event
            } else {
                t + limit
            };
            // Nothing is propagated past what the model follows (a free
            // vertical channel would overflow).
            let followed = t_next <= self.follow_until_s;
            if followed {
                self.propagate(t, t_next);
            }
            t = t_next;
            while next_fix < fixes.len() && fixes[next_fix] <= t + 1e-9 {
                if followed {
                    self.fix(t)?;
                }
                next_fix += 1;
            }
            if t >= t_out - 1e-9 {
                rows.push(self.row(t));
                next_out += 1;
            }
        }
        rows.iter().try_for_each(check_finite)?;
        Ok(rows)
    }
}

/// √x of a variance, rounding errors below 0 read as 0; a NaN stays NaN (so
/// that [`check_finite`] sees it: `f64::max` would turn it into 0).
fn root(x: f64) -> f64 {
    if x.is_nan() {
        x
    } else {
        x.max(0.0).sqrt()
    }
}

/// A followed row must be finite: sensor errors so large that their
/// variances overflow f64 make the simulator fail too (a non-finite INS
/// state at its first ticks), and the analysis says so instead of printing
/// σ = 0 or inf.
fn check_finite(r: &CovRow) -> Result<()> {
    let values = [
        r.mean_phi_east_arcmin,
        r.sigma_phi_east_arcmin,
        r.mean_phi_north_arcmin,
        r.sigma_phi_north_arcmin,
        r.mean_phi_up_arcmin,
        r.sigma_phi_up_arcmin,
        r.mean_north_m,
        r.sigma_north_m,
        r.mean_east_m,
        r.sigma_east_m,
        r.sigma_radial_m,
        r.rms_radial_m,
    ];
    if !r.followed || values.iter().all(|x| x.is_finite()) {
        return Ok(());
    }
    Err(crate::Error::config(
        "sim (sensor errors)",
        format!(
            "the covariance is not finite at t = {} h: a sensor error's variance overflows f64 (drins run fails on this configuration too, with a non-finite INS state)",
            r.time_h
        ),
    ))
}
