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
//! `fix_noise_m` per axis) is mapped linearly, as the method's description
//! ([`crate::reset::MethodSpec`]) says: the measurement is
//! δL = (δN − n_N)/(R_M + h), δλ = (δE − n_E)/((R_N + h) cos L);
//! a position reset sets δr_h := n and ψ := ψ + δθ(δr⁻) − δθ(n) (φ kept, eq 8);
//! an azimuth correction φ̂_U subtracts φ̂_U from ψ_U. The TPR family runs
//! the simulator's own window ([`crate::reset`]'s `window`), holding each
//! measured fix in memory states; φ̂_U is linear in the measurements, and its
//! coefficients are those of the method's estimator
//! ([`crate::reset::WindowSpec::coefficients`]: eqs 22–25 for `tpr`, the
//! lag-aware least squares for `tpr_lag` and `tpr_ls`) or of the Kalman
//! filter's own update (its gain does not depend on the measurement), read
//! off by evaluating that same code on unit inputs, so the analysis and the
//! simulator share one implementation of each method.
//! Then μ ← Tμ, Γ ← TΓ, P ← T blkdiag(P, σ²I) Tᵀ.
//!
//! ## Code
//!
//! This file: the public API and the output rows; `analysis`: the augmented
//! state and the loop over steps, fixes and outputs; `sensors`: the random
//! constants and the propagation between fixes; `discretize`: Φ, Ψ, Q_d;
//! `resets`: the map of a fix.
//!
//! ## Not modelled
//!
//! Encoder noise only enters the vehicle-attitude output, not φ or position,
//! so it is not in the model. The (2δω_ie + δω_en) × v term of eq (2) is
//! dropped as in [`crate::psi_model`] (zero at rest, second order for slow vehicles).

mod analysis;
mod discretize;
mod resets;
mod sensors;

use crate::error::Result;
use crate::reset::ResetMethod;
use crate::scenario::Scenario;
use crate::units::HOUR_S;
use analysis::Analysis;
use nalgebra::SMatrix;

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
    /// False where the linear model does not follow the simulator (see
    /// [`Notes::limits`]): every field but `time_h` is then NaN and the CSV
    /// leaves them empty.
    pub followed: bool,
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
    /// A row at `time_h` the model does not follow.
    pub(crate) fn not_followed(time_h: f64) -> Self {
        let n = f64::NAN;
        CovRow {
            time_h,
            mean_phi_east_arcmin: n,
            sigma_phi_east_arcmin: n,
            mean_phi_north_arcmin: n,
            sigma_phi_north_arcmin: n,
            mean_phi_up_arcmin: n,
            sigma_phi_up_arcmin: n,
            mean_north_m: n,
            sigma_north_m: n,
            mean_east_m: n,
            sigma_east_m: n,
            sigma_radial_m: n,
            rms_radial_m: n,
            followed: false,
        }
    }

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

/// What the analysis of a scenario assumes and where it does not follow the
/// simulator (module docs, "Where the model cannot follow").
#[derive(Debug, Clone, PartialEq)]
pub struct Notes {
    /// The vertical channel the model assumes: the configured
    /// `damping.vertical_mode`'s [`covariance`](crate::config::VerticalModeSpec::covariance) line.
    pub vertical: String,
    /// Whether that is the default mode (`loop`).
    pub default_vertical: bool,
    /// Each limit of the model for this scenario, one line: what it does not
    /// follow and why. Rows it does not follow have no values
    /// ([`CovRow::followed`]).
    pub limits: Vec<String>,
}

impl Notes {
    /// The lines a CSV of [`write_csv`] starts with (each after `# `): the
    /// vertical assumption when the mode is not the default one, and every
    /// limit; none for a scenario the model follows with the default mode.
    pub fn header(&self) -> Vec<String> {
        let vertical = (!self.default_vertical).then(|| self.vertical.clone());
        vertical
            .into_iter()
            .chain(self.limits.iter().cloned())
            .collect()
    }
}

/// The [`Notes`] of the analysis of `scenario`.
pub fn notes(scenario: &Scenario) -> Result<Notes> {
    let si = scenario.sim.si()?;
    let mode = si.damping.vertical_mode;
    let mut limits = Vec::new();
    if mode == crate::config::VerticalMode::Free {
        let t0 = crate::truth::source::TruthSource::new(&scenario.truth)?.try_sample(0.0)?;
        let t = crate::sim::vertical_divergence_time_s(&si, t0.lat_rad, t0.h_m);
        limits.push(format!(
            "not followed after {t:.0} s ({:.3} h), the free vertical channel's divergence time \
             (1-sigma height error {} m from the accelerometer): beyond it the errors grow \
             e-fold every 570 s and the linearization does not hold; those rows have no values",
            t / HOUR_S,
            crate::sim::VERTICAL_DIVERGENCE_M
        ));
    }
    Ok(Notes {
        vertical: mode.spec().covariance.to_string(),
        default_vertical: mode == crate::config::VerticalMode::default(),
        limits,
    })
}

/// Writes the rows of [`analyse`] as CSV: the lines of
/// [`Notes::header`] as `# ` comments (none for the defaults), then a
/// `method` column and [`CovRow::HEADER`]; a row the model does not follow
/// has its time only.
pub fn write_csv<W: std::io::Write>(
    mut out: W,
    results: &[(ResetMethod, Vec<CovRow>)],
    notes: &Notes,
) -> std::io::Result<()> {
    for line in notes.header() {
        writeln!(out, "# {line}")?;
    }
    let mut w = csv::Writer::from_writer(out);
    let mut header = vec!["method"];
    header.extend(CovRow::HEADER);
    w.write_record(&header)?;
    for (m, rows) in results {
        for r in rows {
            let mut rec = vec![m.name().to_string()];
            if r.followed {
                rec.extend(r.values().iter().map(|v| format!("{v:.9e}")));
            } else {
                rec.push(format!("{:.9e}", r.time_h));
                rec.extend(std::iter::repeat_n(String::new(), CovRow::HEADER.len() - 1));
            }
            w.write_record(&rec)?;
        }
    }
    w.flush()
}
