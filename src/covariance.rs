//! Covariance analysis: the mean and 1σ of the navigation errors of a
//! scenario, for any reset method, in one linear propagation (no Monte Carlo).
//!
//! ## Model
//!
//! The error state is the psi-angle model of eqs (1)–(3) (see [`crate::psi_model`],
//! whose system matrix is used as it is), x = [ψ^n, δv^n, δr^n] with the
//! damping terms −2ζω_s δv_h and the vertical loop, augmented with
//!
//! - first-order Gauss-Markov biases (gyro and accel, sensor frame), when on:
//!   ḃ = −b/τ + w, stationary 1σ as configured;
//! - memory states of the reset method: what a method remembers of earlier
//!   fixes (TPR: δL, δλ just after the reset at t₁ and δL just before it;
//!   `tpr_ls`: every fix of the window; `kalman`: the filter's estimate x̂).
//!
//! The sensor errors of eqs (4)–(7) enter through the turntable:
//!   ψ̇ = … − C_s^n(t) ε^s,   δv̇ = … + C_s^n(t) ∇^s,
//!   ε^s·dt = b_g dt + (S_g + N_g − I) dθ^s + K_g dv^s,
//!   ∇^s·dt = b_a dt + (S_a + N_a − I) dv^s,
//! with C_s^n(t) = C_b^n(t)·C_s^b(gimbals(t)) and the true increments dθ^s, dv^s
//! of the rotating sensor frame (gimbal rates included, so a scale factor acts
//! on the turntable's own rotation). Each constant (bias, scale factor,
//! misalignment, g-sensitivity entry, with its configured 1σ) is a random
//! constant; its effect is a sensitivity column Γ, propagated as
//! Γ' = A Γ + B with B the integral over the step of the input above, taken by
//! quadrature every [`MOVE_QUADRATURE_S`] while a gimbal turns, so the
//! averaging by rotation is in the result. White noise (gyro ARW, accel VRW,
//! log and height-reference noise of the damping references, per-tick σ as
//! PSD σ²Δt) is process noise; the gyro and accel PSDs are isotropic, so
//! C_s^n Q C_s^nᵀ = Q does not depend on the rotation.
//!
//! The deterministic part (the initial attitude error φ₀ with ψ(0) = φ(0),
//! the fixed biases `gyro.bias_deg_per_h`, `accel.bias_ug`, the log bias and
//! scale factor) is propagated as the mean μ. So the state is
//! z = μ + Γ c + η with c ~ N(0, diag σ²) the constants and η the noise part of
//! covariance P; Cov z = P + Γ diag(σ²) Γᵀ.
//!
//! ## Discretization
//!
//! Over a step h with the system matrix F held (the truth at mid-step):
//! Φ = e^{Fh}, Ψ = ∫₀ʰ e^{Fs} ds, Q_d = ∫₀ʰ e^{Fs} Q_c e^{Fᵀs} ds, from a
//! Taylor series on h/2ᵏ and k doublings (Φ₂ = Φ², Ψ₂ = Ψ + ΦΨ,
//! Q₂ = Q + ΦQΦᵀ; no subtraction, so the tiny PSDs next to g keep their
//! relative accuracy). Inputs are averaged over the step (B = Ψ·Ū).
//! Steps are ≤ [`DWELL_STEP_S`] while the table stands still and the truth is
//! stationary (or throughout, when no input depends on C_s^n: white noise
//! only), [`MOVE_STEP_S`] while a gimbal turns, [`MOVING_TRUTH_STEP_S`] for a
//! moving vehicle (F then changes every step, so a run costs seconds rather
//! than the ~0.03 s CPU of the 72-h §4.3 case), and land exactly on every
//! output and fix time.
//!
//! ## Checks (tests/covariance.rs)
//!
//! Mean vs [`crate::psi_model`] (locked table, 1e-8 relative); mean vs the full
//! mechanization, noise-free with rotation, damping, fixed biases and every
//! reset method (< 2 % of the peaks, measured 0.3 %) and on a moving vehicle
//! (< 1 %); σ of random constants vs the means of fixed ones (1e-9); rotation
//! vs locked table (> 10× less σ); σ vs a seeded 48-seed Monte Carlo (3 SE).
//! The 200-seed comparison: `cargo run --release --example covariance_check`.
//!
//! ## Resets as linear maps
//!
//! At a fix, the extended vector y = [z; n_N; n_E] (n the fix noise, 1σ
//! `fix_noise_m` per axis) is mapped linearly, mirroring [`crate::reset`]:
//! the measurement is δL = (δN − n_N)/(R_M + h), δλ = (δE − n_E)/((R_N + h) cos L);
//! a position reset sets δr_h := n and ψ := ψ + δθ(δr⁻) − δθ(n) (φ kept, eq 8);
//! an azimuth correction φ̂_U subtracts φ̂_U from ψ_U. φ̂_U is linear in the
//! measurements: for `tpr` eqs (22)–(25) ([`crate::reset::tpr_estimate`]), for
//! `tpr_lag` and `tpr_ls` [`crate::reset::window_estimate`], for `kalman` the
//! filter's own update (its gain does not depend on the measurement). Their
//! coefficients are read off by evaluating that same code on unit inputs, so
//! the analysis and the simulator share one implementation of each method.
//! Then μ ← Tμ, Γ ← TΓ, P ← T blkdiag(P, σ²I) Tᵀ.
//!
//! ## Not modelled
//!
//! Encoder noise only enters the vehicle-attitude output, not φ or position,
//! so it is not in the model. The (2δω_ie + δω_en) × v term of eq (2) is
//! dropped as in [`crate::psi_model`] (zero at rest, second order for slow vehicles).

use crate::attitude::{q_b_n_from_euler, q_s_b_from_gimbals};
use crate::earth::EarthAt;
use crate::error::{Error, Result};
use crate::psi_model::{Gains, PsiModel};
use crate::reset::{tpr_estimate, window_estimate, Kalman, Meas, ResetContext, ResetMethod};
use crate::scenario::Scenario;
use crate::truth::source::{TruthSource, TruthSourceConfig};
use crate::turntable::Turntable;
use crate::units::*;
use nalgebra::{DMatrix, DVector, Matrix3, SMatrix, UnitQuaternion, Vector3};

/// Longest step while the table stands still and the vehicle is at rest (s).
/// Φ, Ψ and Q_d are exact for held F; only the output grid limits the step.
pub const DWELL_STEP_S: f64 = 60.0;
/// Step while a gimbal turns (s): the inputs are averaged over it, so the
/// nav dynamics see them with a 1-s resolution (the Schuler loop is 84 min).
pub const MOVE_STEP_S: f64 = 1.0;
/// Quadrature spacing of the sensor-error inputs while a gimbal turns (s):
/// 2.5° of table rotation at 10°/s; midpoint rule error ~ (ωδ)²/24 ≈ 8e-5.
pub const MOVE_QUADRATURE_S: f64 = 0.25;
/// Step and quadrature spacing for a moving vehicle (s).
pub const MOVING_TRUTH_STEP_S: f64 = 1.0;
/// Largest step of the Taylor series before doubling (s), and its order.
const TAYLOR_STEP_S: f64 = 0.25;
const TAYLOR_ORDER: usize = 14;

type M9 = SMatrix<f64, 9, 9>;
type V9 = SMatrix<f64, 9, 1>;

/// Indices of the nav states.
const PSI: usize = 0;
const DV: usize = 3;
const DR: usize = 6;

/// One output row: mean and 1σ of each error, datasheet units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CovRow {
    pub time_h: f64,
    pub mean_phi_east_arcmin: f64,
    pub sigma_phi_east_arcmin: f64,
    pub mean_phi_north_arcmin: f64,
    pub sigma_phi_north_arcmin: f64,
    pub mean_phi_up_arcmin: f64,
    pub sigma_phi_up_arcmin: f64,
    pub mean_north_m: f64,
    pub sigma_north_m: f64,
    pub mean_east_m: f64,
    pub sigma_east_m: f64,
    /// √(σ_N² + σ_E²): the rms radial scatter about the mean (m).
    pub sigma_radial_m: f64,
    /// √(μ_N² + μ_E² + σ_N² + σ_E²): the rms radial error (m).
    pub rms_radial_m: f64,
}

impl CovRow {
    /// CSV column names, in the order of [`values`](Self::values).
    pub const HEADER: [&'static str; 13] = [
        "time_h",
        "mean_phi_east_arcmin",
        "sigma_phi_east_arcmin",
        "mean_phi_north_arcmin",
        "sigma_phi_north_arcmin",
        "mean_phi_up_arcmin",
        "sigma_phi_up_arcmin",
        "mean_north_m",
        "sigma_north_m",
        "mean_east_m",
        "sigma_east_m",
        "sigma_radial_m",
        "rms_radial_m",
    ];
    pub fn values(&self) -> [f64; 13] {
        [
            self.time_h,
            self.mean_phi_east_arcmin,
            self.sigma_phi_east_arcmin,
            self.mean_phi_north_arcmin,
            self.sigma_phi_north_arcmin,
            self.mean_phi_up_arcmin,
            self.sigma_phi_up_arcmin,
            self.mean_north_m,
            self.sigma_north_m,
            self.mean_east_m,
            self.sigma_east_m,
            self.sigma_radial_m,
            self.rms_radial_m,
        ]
    }
}

/// Runs the analysis of `scenario` for each of `methods` (the scenario's own
/// method when empty); one list of rows per method, at t = 0, every
/// `run.output_interval_s` and at the end.
pub fn analyse(
    scenario: &Scenario,
    methods: &[ResetMethod],
) -> Result<Vec<(ResetMethod, Vec<CovRow>)>> {
    scenario.validate()?;
    let own = [scenario.sim.reset.method];
    let methods = if methods.is_empty() {
        &own[..]
    } else {
        methods
    };
    methods
        .iter()
        .map(|&m| {
            let mut s = scenario.clone();
            s.sim.reset.method = m;
            s.validate()?;
            Ok((m, Analysis::new(&s)?.run()?))
        })
        .collect()
}

/// Writes the rows of [`analyse`] as CSV: a `method` column, then [`CovRow::HEADER`].
pub fn write_csv<W: std::io::Write>(
    out: W,
    results: &[(ResetMethod, Vec<CovRow>)],
) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    let mut header = vec!["method"];
    header.extend(CovRow::HEADER);
    w.write_record(&header)?;
    for (m, rows) in results {
        for r in rows {
            let mut rec = vec![m.name().to_string()];
            rec.extend(r.values().iter().map(|v| format!("{v:.9e}")));
            w.write_record(&rec)?;
        }
    }
    w.flush()
}

/// How one random constant enters the sensor-frame increment errors:
/// ε^s dt gets b_g dt, S_g dθ, (N_g − I) dθ, K_g dv; ∇^s dt gets b_a dt, S_a dv, (N_a − I) dv.
#[derive(Debug, Clone, Copy)]
enum Const {
    GyroBias(usize),
    GyroScale(usize),
    /// Entry (row, col) of N_g − I, with its sign (eq 6).
    GyroMis(usize, usize, f64),
    GyroG(usize, usize),
    AccelBias(usize),
    AccelScale(usize),
    /// Entry (row, col) of N_a − I, with its sign (eq 7).
    AccelMis(usize, usize, f64),
}

/// The random constants of a configuration with their 1σ (SI), the zero ones left out.
fn constants(s: &Scenario) -> Vec<(Const, f64)> {
    let g = &s.sim.gyro;
    let a = &s.sim.accel;
    let mut v = Vec::new();
    let mut add = |sigma: f64, cs: &[Const]| {
        if sigma > 0.0 {
            v.extend(cs.iter().map(|c| (*c, sigma)));
        }
    };
    use Const::*;
    add(
        g.bias_sigma_deg_per_h * DEG_PER_H,
        &[GyroBias(0), GyroBias(1), GyroBias(2)],
    );
    add(
        g.scale_factor_sigma_ppm * PPM,
        &[GyroScale(0), GyroScale(1), GyroScale(2)],
    );
    // eq (6): N_g − I = [[0,0,0],[−β_yz,0,0],[−β_zy,−β_zx,0]]
    add(
        g.misalignment_sigma_arcsec * ARCSEC,
        &[
            GyroMis(1, 0, -1.0),
            GyroMis(2, 0, -1.0),
            GyroMis(2, 1, -1.0),
        ],
    );
    let kg: Vec<Const> = (0..9).map(|k| GyroG(k / 3, k % 3)).collect();
    add(g.g_sensitivity_sigma_deg_per_h_per_g * DEG_PER_H_PER_G, &kg);
    add(
        a.bias_sigma_ug * UG,
        &[AccelBias(0), AccelBias(1), AccelBias(2)],
    );
    add(
        a.scale_factor_sigma_ppm * PPM,
        &[AccelScale(0), AccelScale(1), AccelScale(2)],
    );
    // eq (7): N_a − I = [[0,η_xz,−η_xy],[−η_yz,0,−η_yx],[η_zy,−η_zx,0]]
    add(
        a.misalignment_sigma_arcsec * ARCSEC,
        &[
            AccelMis(0, 1, 1.0),
            AccelMis(0, 2, -1.0),
            AccelMis(1, 0, -1.0),
            AccelMis(1, 2, -1.0),
            AccelMis(2, 0, 1.0),
            AccelMis(2, 1, -1.0),
        ],
    );
    v
}

/// Φ, Ψ, Q_d of one step (module docs, "Discretization").
#[derive(Debug, Clone)]
struct Disc {
    phi: M9,
    psi: M9,
    q: M9,
}

fn discretize(f: &M9, qc: &M9, h: f64) -> Disc {
    let mut k = 0;
    let mut tau = h;
    while tau > TAYLOR_STEP_S {
        tau *= 0.5;
        k += 1;
    }
    let ft = f * tau;
    let mut term = M9::identity();
    let mut phi = M9::identity();
    let mut psi = M9::identity();
    for n in 1..=TAYLOR_ORDER {
        term = term * ft / n as f64;
        phi += term;
        psi += term / (n + 1) as f64;
    }
    psi *= tau;
    let mut y = qc * tau;
    let mut q = y;
    for n in 1..TAYLOR_ORDER {
        y = (f * y + y * f.transpose()) * (tau / (n + 1) as f64);
        q += y;
    }
    for _ in 0..k {
        q += phi * q * phi.transpose();
        psi += phi * psi;
        phi *= phi;
    }
    Disc { phi, psi, q }
}

/// A cache of [`Disc`] by step length for one F (the vehicle at rest).
#[derive(Debug, Default)]
struct DiscCache {
    f: Option<M9>,
    entries: Vec<(u64, Disc)>,
}

impl DiscCache {
    fn get(&mut self, f: &M9, qc: &M9, h: f64) -> Disc {
        if self.f.as_ref() != Some(f) {
            self.f = Some(*f);
            self.entries.clear();
        }
        let key = h.to_bits();
        if let Some((_, d)) = self.entries.iter().find(|(k, _)| *k == key) {
            return d.clone();
        }
        let d = discretize(f, qc, h);
        if self.entries.len() >= 64 {
            self.entries.remove(0);
        }
        self.entries.push((key, d.clone()));
        d
    }
}

/// The truth and the sensor frame at one instant.
struct Frame {
    earth: EarthAt,
    q_s_n: UnitQuaternion<f64>,
    f_n: Vector3<f64>,
    v_n: Vector3<f64>,
}

/// Where the reset method keeps what it remembers.
#[derive(Debug, Clone)]
enum MethodState {
    None,
    Conventional,
    /// TPR family: window length, slots (δL, δλ) of the fixes before the
    /// last, the slot of δL just before the anchor's reset, open fixes (t, L).
    Window {
        window: usize,
        slots: Vec<[usize; 2]>,
        before: usize,
        open: Vec<(f64, f64)>,
    },
    /// Kalman: the filter (its P; x lives in the slots) and the slots of x̂.
    Kalman {
        filter: Box<Kalman>,
        slots: [usize; 3],
    },
}

struct Analysis {
    scenario: Scenario,
    source: TruthSource,
    stationary: bool,
    /// The truth of a vehicle at rest: Earth terms, C_b^n, f^n.
    at_rest: Option<(EarthAt, UnitQuaternion<f64>, Vector3<f64>)>,
    turntable: Turntable,
    gains: Gains,
    ctx: ResetContext,
    method: ResetMethod,
    /// State dimension (nav + GM + memory).
    m: usize,
    gm_g: Option<(usize, f64, f64)>,
    gm_a: Option<(usize, f64, f64)>,
    consts: Vec<(Const, f64)>,
    fixed_g: Vector3<f64>,
    fixed_a: Vector3<f64>,
    /// Continuous process noise PSD on the nav states.
    qc: M9,
    /// Mean input on the nav states from the log errors (per unit v, per unit 1).
    log_bias_n: Vector3<f64>,
    log_scale: f64,
    /// Does any input depend on C_s^n(t)?
    frame_dependent: bool,
    mean: DVector<f64>,
    gamma: DMatrix<f64>,
    p: DMatrix<f64>,
    method_state: MethodState,
    fix_count: u32,
    cache: DiscCache,
}

impl Analysis {
    fn new(s: &Scenario) -> Result<Self> {
        let cfg = &s.sim;
        let source = TruthSource::new(&s.truth)?;
        let stationary = matches!(s.truth, TruthSourceConfig::Stationary { .. });
        let turntable = Turntable::new(&cfg.turntable, cfg.seed)?;
        // Validate the IMU terms exactly as the simulator does.
        crate::imu::ImuErrors::new(&cfg.gyro, &cfg.accel, 1.0 / cfg.imu_rate_hz, cfg.seed)?;
        let t0 = source.sample(0.0);
        let (damping, ctx) = crate::sim::loops(cfg, t0.lat_rad, t0.h_m);
        let gains = Gains {
            k_h: if damping.enabled { damping.k_h } else { 0.0 },
            k1: damping.k1,
            k2: damping.k2,
        };
        let ctx = ResetContext {
            fix_sigma_m: ctx.fix_sigma_m.max(cfg.reset.kalman.measurement_floor_m),
            ..ctx
        };
        let mut m = 9;
        let mut gm = |sigma: f64, tau: f64| {
            (sigma > 0.0).then(|| {
                m += 3;
                (m - 3, sigma, tau)
            })
        };
        let gm_g = gm(cfg.gyro.gm_sigma_deg_per_h * DEG_PER_H, cfg.gyro.gm_tau_s);
        let gm_a = gm(cfg.accel.gm_sigma_ug * UG, cfg.accel.gm_tau_s);
        let method = cfg.reset.method;
        let method_state = match method {
            ResetMethod::None => MethodState::None,
            ResetMethod::Conventional => MethodState::Conventional,
            ResetMethod::Tpr | ResetMethod::TprLag | ResetMethod::TprLs => {
                let window = if method == ResetMethod::TprLs {
                    cfg.reset.ls_fixes
                } else {
                    2
                };
                let slots = (0..window - 1)
                    .map(|i| [m + 2 * i, m + 2 * i + 1])
                    .collect();
                let before = m + 2 * (window - 1);
                m = before + 1;
                MethodState::Window {
                    window,
                    slots,
                    before,
                    open: Vec::new(),
                }
            }
            ResetMethod::Kalman => {
                let slots = [m, m + 1, m + 2];
                m += 3;
                MethodState::Kalman {
                    filter: Box::new(Kalman::new(&cfg.reset.kalman)),
                    slots,
                }
            }
        };
        let consts = constants(s);
        let fixed_g = Vector3::from(cfg.gyro.bias_deg_per_h) * DEG_PER_H;
        let fixed_a = Vector3::from(cfg.accel.bias_ug) * UG;
        let dt_imu = 1.0 / cfg.imu_rate_hz;
        let mut qc = M9::zeros();
        let q_g = (cfg.gyro.arw_deg_per_sqrt_h * DEG_PER_SQRT_H).powi(2);
        let q_a = (cfg.accel.vrw_ug_per_sqrt_hz * UG_PER_SQRT_HZ).powi(2);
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
        // Height reference h + w: ḣ −= k1(δh − w), v̇_U −= k2(δh − w).
        let qh = d.height_noise_m.powi(2) * dt_imu;
        let (iu, ivu) = (DR + 2, DV + 2);
        qc[(iu, iu)] += gains.k1 * gains.k1 * qh;
        qc[(ivu, ivu)] += gains.k2 * gains.k2 * qh;
        qc[(iu, ivu)] += gains.k1 * gains.k2 * qh;
        qc[(ivu, iu)] += gains.k1 * gains.k2 * qh;
        let log_bias_n = if gains.k_h > 0.0 {
            Vector3::new(d.log.bias_east_mps, d.log.bias_north_mps, 0.0) * gains.k_h
        } else {
            Vector3::zeros()
        };
        let log_scale = if gains.k_h > 0.0 {
            gains.k_h * d.log.scale_factor_ppm * PPM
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
        let phi0 = Vector3::new(
            cfg.align.error_east_arcmin,
            cfg.align.error_north_arcmin,
            cfg.align.error_up_arcmin,
        ) * ARCMIN;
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
            source,
            stationary,
            at_rest,
            turntable,
            gains,
            ctx,
            method,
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
            fix_count: 0,
            cache: DiscCache::default(),
        })
    }

    fn frame(&self, t_s: f64) -> Frame {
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
    fn dtheta_of_dr(e: &EarthAt) -> [[f64; 3]; 2] {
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
        let sd = |i: usize| cov[(i, i)].max(0.0).sqrt();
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
            sigma_radial_m: (cov[(3, 3)] + cov[(4, 4)]).max(0.0).sqrt(),
            rms_radial_m: (mu[3] * mu[3] + mu[4] * mu[4] + cov[(3, 3)] + cov[(4, 4)])
                .max(0.0)
                .sqrt(),
        }
    }

    fn run(mut self) -> Result<Vec<CovRow>> {
        let run = &self.scenario.run;
        let end_s = run.duration_h * HOUR_S;
        let out_s = run.output_interval_s;
        let fixes: Vec<f64> = self
            .scenario
            .sim
            .reset
            .fix_times_h
            .iter()
            .map(|t| t * HOUR_S)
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
            self.propagate(t, t_next);
            t = t_next;
            while next_fix < fixes.len() && fixes[next_fix] <= t + 1e-9 {
                self.fix(t)?;
                next_fix += 1;
            }
            if t >= t_out - 1e-9 {
                rows.push(self.row(t));
                next_out += 1;
            }
        }
        Ok(rows)
    }

    /// Propagates μ, Γ, P from `t0` to `t1`.
    fn propagate(&mut self, t0: f64, t1: f64) {
        let h = t1 - t0;
        if h <= 0.0 {
            return;
        }
        let mid = self.frame(0.5 * (t0 + t1));
        let f = PsiModel::system_matrix(self.gains, mid.earth, mid.f_n);
        let disc = self.cache.get(&f, &self.qc, h);
        // Integrated inputs over the step, per unit of each constant, of the
        // fixed biases, and of the GM biases (held).
        let nc = self.consts.len();
        let mut u_c = DMatrix::<f64>::zeros(9, nc);
        let mut u_fixed = V9::zeros();
        let mut u_gm_g = SMatrix::<f64, 9, 3>::zeros();
        let mut u_gm_a = SMatrix::<f64, 9, 3>::zeros();
        if self.frame_dependent {
            let moving = !self.stationary || self.turntable.dwell_until(t0).is_none_or(|e| e < t1);
            let n_sub = if moving {
                (h / MOVE_QUADRATURE_S).ceil().max(1.0) as usize
            } else {
                1
            };
            let dt = h / n_sub as f64;
            // Sums over the step of C dt, C·dθ_c and C·dv_c (c = sensor axis):
            // every constant's input is a column of one of them.
            let mut s0 = Matrix3::<f64>::zeros();
            let mut s_th = [Matrix3::<f64>::zeros(); 3];
            let mut s_v = [Matrix3::<f64>::zeros(); 3];
            let mut fa = if n_sub == 1 {
                None
            } else {
                Some(self.frame(t0))
            };
            for j in 0..n_sub {
                let a = t0 + j as f64 * dt;
                let b = if j + 1 == n_sub { t1 } else { a + dt };
                let (c, dtheta, dv) = if n_sub == 1 {
                    let c = mid.q_s_n.to_rotation_matrix().into_inner();
                    let w = mid.earth.omega_in_n();
                    (c, c.transpose() * w * dt, c.transpose() * mid.f_n * dt)
                } else {
                    let fm = self.frame(0.5 * (a + b));
                    let c = fm.q_s_n.to_rotation_matrix().into_inner();
                    let fb = self.frame(b);
                    let fa_ = fa.take().expect("frame at the sub-interval start");
                    // Rotation of s relative to n over the sub-interval, plus n's own rate.
                    let rel = (fa_.q_s_n.inverse() * fb.q_s_n).scaled_axis();
                    let w = fm.earth.omega_in_n();
                    let r = (c, rel + c.transpose() * w * dt, c.transpose() * fm.f_n * dt);
                    fa = Some(fb);
                    r
                };
                s0 += c * dt;
                for k in 0..3 {
                    s_th[k] += c * dtheta[k];
                    s_v[k] += c * dv[k];
                }
            }
            for (k, (cst, _)) in self.consts.iter().enumerate() {
                // (ψ rows = −column, δv rows = +column)
                let (gyro, col) = match *cst {
                    Const::GyroBias(i) => (true, s0.column(i).into_owned()),
                    Const::GyroScale(i) => (true, s_th[i].column(i).into_owned()),
                    Const::GyroMis(r, c, sg) => (true, s_th[c].column(r) * sg),
                    Const::GyroG(r, c) => (true, s_v[c].column(r).into_owned()),
                    Const::AccelBias(i) => (false, s0.column(i).into_owned()),
                    Const::AccelScale(i) => (false, s_v[i].column(i).into_owned()),
                    Const::AccelMis(r, c, sg) => (false, s_v[c].column(r) * sg),
                };
                for i in 0..3 {
                    if gyro {
                        u_c[(PSI + i, k)] = -col[i];
                    } else {
                        u_c[(DV + i, k)] = col[i];
                    }
                }
            }
            let gn = -(s0 * self.fixed_g);
            let an = s0 * self.fixed_a;
            for i in 0..3 {
                u_fixed[PSI + i] += gn[i];
                u_fixed[DV + i] += an[i];
                for r in 0..3 {
                    u_gm_g[(PSI + r, i)] = -s0[(r, i)];
                    u_gm_a[(DV + r, i)] = s0[(r, i)];
                }
            }
        }
        // Log bias and scale factor: k_h(s·v + b) on δv_E, δv_N.
        let log_in = self.log_bias_n + mid.v_n * self.log_scale;
        for i in 0..2 {
            u_fixed[DV + i] += log_in[i] * h;
        }
        let scale = disc.psi / h;
        // A: nav block Φ, GM couplings, GM decay, memory identity.
        let m = self.m;
        let mut a = DMatrix::<f64>::identity(m, m);
        a.view_mut((0, 0), (9, 9)).copy_from(&disc.phi);
        let mut q = DMatrix::<f64>::zeros(m, m);
        q.view_mut((0, 0), (9, 9)).copy_from(&disc.q);
        for (gm, u) in [(self.gm_g, &u_gm_g), (self.gm_a, &u_gm_a)] {
            if let Some((i0, sigma, tau)) = gm {
                let decay = (-h / tau).exp();
                // The GM state decays over the step: its mean over the step is
                // (τ/h)(1 − e^{−h/τ}) times the value at the start.
                let avg = tau / h * (1.0 - decay);
                let cpl = scale * u * avg;
                a.view_mut((0, i0), (9, 3)).copy_from(&cpl);
                for i in 0..3 {
                    a[(i0 + i, i0 + i)] = decay;
                    q[(i0 + i, i0 + i)] = sigma * sigma * (1.0 - decay * decay);
                }
            }
        }
        let u_mean = scale * u_fixed;
        self.mean = &a * &self.mean;
        for i in 0..9 {
            self.mean[i] += u_mean[i];
        }
        if nc > 0 {
            let b = DMatrix::from_fn(9, 9, |r, c| scale[(r, c)]) * &u_c;
            self.gamma = &a * &self.gamma;
            let mut top = self.gamma.view_mut((0, 0), (9, nc));
            top += b;
        }
        self.p = &a * &self.p * a.transpose() + q;
    }

    /// Applies the reset method's linear map at a fix at `t_s`.
    fn fix(&mut self, t_s: f64) -> Result<()> {
        let fr = self.frame(t_s);
        let e = fr.earth;
        let lat = self.source.sample(t_s).lat_rad;
        let m = self.m;
        let me = m + 2;
        let (n_n, n_e) = (m, m + 1);
        // Rows of the measured δL, δλ (INS − fix) on the extended vector.
        let meas_rows = || {
            let mut rl = DVector::<f64>::zeros(me);
            let mut rn = DVector::<f64>::zeros(me);
            rl[DR + 1] = e.inv_rm_h;
            rl[n_n] = -e.inv_rm_h;
            rn[DR] = e.inv_rn_h_cos;
            rn[n_e] = -e.inv_rn_h_cos;
            (rl, rn)
        };
        let d = Self::dtheta_of_dr(&e);
        // Position reset: ψ += δθ(δr_h) − δθ(n); δr_h := n.
        let position_reset = || {
            let mut op = DMatrix::<f64>::identity(me, me);
            for i in 0..3 {
                op[(PSI + i, DR)] += d[0][i];
                op[(PSI + i, DR + 1)] += d[1][i];
                op[(PSI + i, n_e)] -= d[0][i];
                op[(PSI + i, n_n)] -= d[1][i];
            }
            for (r, n) in [(DR, n_e), (DR + 1, n_n)] {
                op.row_mut(r).fill(0.0);
                op[(r, n)] = 1.0;
            }
            op
        };
        let unit = |i: usize| {
            let mut v = DVector::<f64>::zeros(me);
            v[i] = 1.0;
            v
        };
        // The map, composed left to right: M ← op · M.
        let mut map = DMatrix::<f64>::identity(me, me);
        let (rl, rn) = meas_rows();
        let ctx = self.ctx;
        let method = self.method;
        let fix_count = self.fix_count;
        match &mut self.method_state {
            MethodState::None => {}
            MethodState::Conventional => map = position_reset() * map,
            MethodState::Window {
                window,
                slots,
                before,
                open,
            } => {
                let window = *window;
                if open.is_empty() {
                    // t₁: remember δL before the reset, reset, remember δL, δλ after it.
                    let mut op = DMatrix::<f64>::identity(me, me);
                    op.set_row(*before, &rl.transpose());
                    map = op * map;
                    map = position_reset() * map;
                    let mut op = DMatrix::<f64>::identity(me, me);
                    op.set_row(slots[0][0], &rl.transpose());
                    op.set_row(slots[0][1], &rn.transpose());
                    map = op * map;
                    open.push((t_s, lat));
                } else if open.len() + 1 < window {
                    let k = open.len();
                    let mut op = DMatrix::<f64>::identity(me, me);
                    op.set_row(slots[k][0], &rl.transpose());
                    op.set_row(slots[k][1], &rn.transpose());
                    map = op * map;
                    open.push((t_s, lat));
                } else {
                    // Inputs: (δL, δλ) of each open fix (slots), of this fix
                    // (live rows), then δL before the anchor's reset.
                    let mut inputs: Vec<DVector<f64>> = Vec::new();
                    for s in slots.iter() {
                        inputs.push(unit(s[0]));
                        inputs.push(unit(s[1]));
                    }
                    inputs.push(rl.clone());
                    inputs.push(rn.clone());
                    inputs.push(unit(*before));
                    let (t1, _) = open[0];
                    let times: Vec<(f64, f64)> = open.iter().copied().chain([(t_s, lat)]).collect();
                    let estimate = |x: &[f64]| -> f64 {
                        let n = times.len();
                        match method {
                            ResetMethod::Tpr => tpr_estimate(x[0], x[2 * (n - 1)], t_s - t1, lat),
                            _ => {
                                let all: Vec<Meas> = times
                                    .iter()
                                    .enumerate()
                                    .map(|(i, (t, l))| Meas {
                                        t_s: *t,
                                        dlat_rad: x[2 * i],
                                        dlon_rad: x[2 * i + 1],
                                        lat_rad: *l,
                                    })
                                    .collect();
                                window_estimate(
                                    &all,
                                    x[2 * n],
                                    ctx.lag_s,
                                    method == ResetMethod::TprLs,
                                )
                            }
                        }
                    };
                    let mut g = DVector::<f64>::zeros(me);
                    for (j, row) in inputs.iter().enumerate() {
                        let mut x = vec![0.0; inputs.len()];
                        x[j] = 1.0;
                        g += row * estimate(&x);
                    }
                    let mut op = DMatrix::<f64>::identity(me, me);
                    // φ⁺ = φ⁻ − φ̂_U e_U: ψ_U −= φ̂_U.
                    let r = op.row(PSI + 2) - g.transpose();
                    op.set_row(PSI + 2, &r);
                    map = op * map;
                    map = position_reset() * map;
                    let mut op = DMatrix::<f64>::identity(me, me);
                    for s in slots.iter() {
                        op.row_mut(s[0]).fill(0.0);
                        op.row_mut(s[1]).fill(0.0);
                    }
                    op.row_mut(*before).fill(0.0);
                    map = op * map;
                    open.clear();
                }
            }
            MethodState::Kalman { filter, slots } => {
                let first = fix_count == 0 && filter.t_s == 0.0;
                let inputs = [
                    unit(slots[0]),
                    unit(slots[1]),
                    unit(slots[2]),
                    rl.clone(),
                    rn.clone(),
                ];
                let mut g = DVector::<f64>::zeros(me);
                let mut x_rows = [
                    DVector::<f64>::zeros(me),
                    DVector::<f64>::zeros(me),
                    DVector::<f64>::zeros(me),
                ];
                for (j, row) in inputs.iter().enumerate() {
                    let mut k = (**filter).clone();
                    k.x = Vector3::zeros();
                    let (mut dl, mut dn) = (0.0, 0.0);
                    match j {
                        0..=2 => k.x[j] = 1.0,
                        3 => dl = 1.0,
                        _ => dn = 1.0,
                    }
                    let phi = k.fix(
                        &ctx,
                        first,
                        Meas {
                            t_s,
                            dlat_rad: dl,
                            dlon_rad: dn,
                            lat_rad: lat,
                        },
                    );
                    g += row * phi;
                    for (i, xr) in x_rows.iter_mut().enumerate() {
                        *xr += row * k.x[i];
                    }
                }
                // Advance the filter's own P and time (x stays in the slots).
                filter.x = Vector3::zeros();
                filter.fix(
                    &ctx,
                    first,
                    Meas {
                        t_s,
                        dlat_rad: 0.0,
                        dlon_rad: 0.0,
                        lat_rad: lat,
                    },
                );
                let mut op = DMatrix::<f64>::identity(me, me);
                let r = op.row(PSI + 2) - g.transpose();
                op.set_row(PSI + 2, &r);
                for (i, xr) in x_rows.iter().enumerate() {
                    op.set_row(slots[i], &xr.transpose());
                }
                map = op * map;
                map = position_reset() * map;
            }
        }
        if !matches!(self.method_state, MethodState::None) {
            self.fix_count += 1;
        }
        // Apply T = the first m rows of the map.
        let t = map.rows(0, m).into_owned();
        let sig = self.scenario.sim.reset.fix_noise_m;
        let mut pe = DMatrix::<f64>::zeros(me, me);
        pe.view_mut((0, 0), (m, m)).copy_from(&self.p);
        pe[(n_n, n_n)] = sig * sig;
        pe[(n_e, n_e)] = sig * sig;
        self.p = &t * pe * t.transpose();
        let tz = t.columns(0, m).into_owned();
        self.mean = &tz * &self.mean;
        self.gamma = &tz * &self.gamma;
        if !self.mean.iter().all(|x| x.is_finite()) {
            return Err(Error::NonFinite {
                what: "covariance mean after a fix".into(),
                at_tick: 0,
            });
        }
        Ok(())
    }
}
