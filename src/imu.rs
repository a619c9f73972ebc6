//! IMU sensor error model, eqs (4)–(7) of Zheng et al. 2015, in the sensor
//! frame s, applied to ideal increments.
//!
//! Gyros:  ε = b_g + S_g ω + (N_g − I) ω + K_g f + v_g          (eq 4, 6)
//! Accels: ∇ = b_a + S_a f + (N_a − I) f + v_a                   (eq 5, 7)
//!
//! N_g is lower-triangular (eq 6: the s frame is defined by the gyro axes),
//! N_a is full (eq 7). Biases, scale factors, misalignments and the g-dependent
//! matrix are drawn once per run from their 1σ values; fixed per-axis biases
//! are added on top so a closed-form check can set one error exactly. White
//! noise is given as a root PSD (ARW in deg/√h, VRW in µg/√Hz): the increment
//! noise over Δt is N·√Δt. An optional first-order Gauss-Markov bias
//! instability b_{k+1} = e^{−Δt/τ} b_k + σ√(1−e^{−2Δt/τ}) w_k is off by default.

use crate::error::{Error, Result};
use crate::params::{params, Range};
use crate::rng::{Rng, Stream};
use crate::units::*;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Largest accepted fixed scale factor residual (ppm): 10 %, far beyond any
/// navigation-grade sensor, where the first-order model still holds.
pub const MAX_SCALE_FACTOR_PPM: f64 = 1.0e5;
/// Largest accepted fixed misalignment residual (arcsec, ≈ 5.6° = 0.1 rad):
/// the small-angle form of eqs (6)–(7) holds to 0.5 %.
pub const MAX_MISALIGNMENT_ARCSEC: f64 = 2.0e4;
/// Largest accepted fixed g-dependent bias (deg/h/g).
pub const MAX_G_SENSITIVITY_DEG_PER_H_PER_G: f64 = 1.0e3;

/// A 1σ or a noise density.
const SIGMA: Range = Range::at_least(0.0);
/// A Gauss-Markov correlation time (the FMU declares 1e-3 s as its minimum).
const TAU: Range = Range::above(0.0).fmi_min(1e-3);
/// Fixed residuals stay small, so that the small-angle and first-order forms
/// of eqs (4)–(7) hold (1e5 ppm = 10 %, 2e4″ ≈ 5.6°).
const SCALE_RESIDUAL: Range = Range::symmetric(MAX_SCALE_FACTOR_PPM);
const MISALIGNMENT_RESIDUAL: Range = Range::symmetric(MAX_MISALIGNMENT_ARCSEC);
const G_RESIDUAL: Range = Range::symmetric(MAX_G_SENSITIVITY_DEG_PER_H_PER_G);

params! {
    /// Gyro error parameters (datasheet units). Defaults = Table 1.
    pub struct GyroConfig => GyroSi {
        /// Constant bias, 1σ per axis (deg/h). Default 0.005.
        bias_sigma_deg_per_h: f64 = 0.005 => bias_sigma_rad_s * DEG_PER_H, value {
            range: SIGMA,
            fmu: (Sensors, "gyro.bias_sigma", 100, "deg/h", "Gyro constant bias, 1 sigma per axis (drawn per run)"),
        };
        /// Angle random walk (deg/√h). Default 0.0007.
        arw_deg_per_sqrt_h: f64 = 0.0007 => arw_rad_per_sqrt_s * DEG_PER_SQRT_H, value {
            range: SIGMA,
            fmu: (Sensors, "gyro.arw", 101, "deg/h0.5", "Gyro angle random walk"),
        };
        /// Scale factor error, 1σ (ppm). Default 30.
        scale_factor_sigma_ppm: f64 = 30.0 => scale_factor_sigma * PPM, value {
            range: SIGMA,
            fmu: (Sensors, "gyro.scale_factor_sigma", 102, "ppm", "Gyro scale factor error, 1 sigma"),
        };
        /// Misalignment, 1σ of each β of eq (6) (arcsec). Default 20.
        misalignment_sigma_arcsec: f64 = 20.0 => misalignment_sigma_rad * ARCSEC, value {
            range: SIGMA,
            fmu: (Sensors, "gyro.misalignment_sigma", 103, "arcsec", "Gyro misalignment, 1 sigma of each angle of eq (6)"),
        };
        /// g-dependent bias, 1σ of each entry of K_g (deg/h/g). Default 0.0001.
        g_sensitivity_sigma_deg_per_h_per_g: f64 = 0.0001
            => g_sensitivity_sigma_rad_s_per_mps2 * DEG_PER_H_PER_G, value {
            range: SIGMA,
            fmu: (Sensors, "gyro.g_sensitivity_sigma", 104, "deg/h/g", "Gyro g-dependent bias, 1 sigma of each entry"),
        };
        /// Fixed bias per sensor axis added on top of the draw (deg/h).
        bias_deg_per_h: [f64; 3] = [0.0; 3] => bias_rad_s * DEG_PER_H, array {
            elements: {
                [0] fmu (Sensors, "gyro.bias_x", 105, "deg/h", "Fixed gyro bias added on top of the draw, sensor x"),
                [1] fmu (Sensors, "gyro.bias_y", 106, "deg/h", "Fixed gyro bias added on top of the draw, sensor y"),
                [2] fmu (Sensors, "gyro.bias_z", 107, "deg/h", "Fixed gyro bias added on top of the draw, sensor z"),
            },
        };
        /// Fixed scale factor residual per sensor axis, the diagonal of S_g, added
        /// on top of the draw (ppm). A calibrated unit's residuals go here.
        scale_factor_ppm: [f64; 3] = [0.0; 3] => scale_factor * PPM, array {
            range: SCALE_RESIDUAL,
            elements: {
                [0] fmu (Calibration, "gyro.scale_factor_x", 160, "ppm", "Fixed gyro scale factor residual added on top of the draw, sensor x (diagonal of S_g)"),
                [1] fmu (Calibration, "gyro.scale_factor_y", 161, "ppm", "Fixed gyro scale factor residual added on top of the draw, sensor y (diagonal of S_g)"),
                [2] fmu (Calibration, "gyro.scale_factor_z", 162, "ppm", "Fixed gyro scale factor residual added on top of the draw, sensor z (diagonal of S_g)"),
            },
        };
        /// Fixed misalignment residuals β of eq (6), added on top of the draws
        /// (arcsec). The s frame is defined by the gyro axes, so a gyro triad has
        /// three angles, not six.
        misalignment_arcsec: GyroMisalignment = GyroMisalignment::default() => misalignment_rad, nested {};
        /// Fixed g-dependent bias matrix K_g, rows = gyro axes x, y, z, columns =
        /// specific force x, y, z, added on top of the draws (deg/h/g).
        g_sensitivity_deg_per_h_per_g: [[f64; 3]; 3] = [[0.0; 3]; 3]
            => g_sensitivity_rad_s_per_mps2 * DEG_PER_H_PER_G, array {
            range: G_RESIDUAL,
            elements: {
                [0][0] fmu (Calibration, "gyro.g_sensitivity_xx", 166, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro x per g of specific force along x, added on top of the draw"),
                [0][1] fmu (Calibration, "gyro.g_sensitivity_xy", 167, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro x per g of specific force along y, added on top of the draw"),
                [0][2] fmu (Calibration, "gyro.g_sensitivity_xz", 168, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro x per g of specific force along z, added on top of the draw"),
                [1][0] fmu (Calibration, "gyro.g_sensitivity_yx", 169, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro y per g of specific force along x, added on top of the draw"),
                [1][1] fmu (Calibration, "gyro.g_sensitivity_yy", 170, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro y per g of specific force along y, added on top of the draw"),
                [1][2] fmu (Calibration, "gyro.g_sensitivity_yz", 171, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro y per g of specific force along z, added on top of the draw"),
                [2][0] fmu (Calibration, "gyro.g_sensitivity_zx", 172, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro z per g of specific force along x, added on top of the draw"),
                [2][1] fmu (Calibration, "gyro.g_sensitivity_zy", 173, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro z per g of specific force along y, added on top of the draw"),
                [2][2] fmu (Calibration, "gyro.g_sensitivity_zz", 174, "deg/h/g", "Fixed g-dependent gyro bias K_g, gyro z per g of specific force along z, added on top of the draw"),
            },
        };
        /// Gauss-Markov bias instability, 1σ (deg/h). Default 0 (off).
        gm_sigma_deg_per_h: f64 = 0.0 => gm_sigma_rad_s * DEG_PER_H, value {
            range: SIGMA,
            fmu: (Sensors, "gyro.gm_sigma", 108, "deg/h", "Gyro Gauss-Markov bias instability, 1 sigma (0 = off)"),
        };
        /// Gauss-Markov correlation time (s). Default 3600.
        gm_tau_s: f64 = 3600.0 => gm_tau_s, value {
            range: TAU,
            fmu: (Sensors, "gyro.gm_tau", 109, "s", "Gyro Gauss-Markov correlation time"),
        };
    }
}

params! {
    /// Accelerometer error parameters (datasheet units). Defaults = Table 1.
    pub struct AccelConfig => AccelSi {
        /// Constant bias, 1σ per axis (µg). Default 100.
        bias_sigma_ug: f64 = 100.0 => bias_sigma_mps2 * UG, value {
            range: SIGMA,
            fmu: (Sensors, "accel.bias_sigma", 110, "ug", "Accelerometer constant bias, 1 sigma per axis (drawn per run)"),
        };
        /// Velocity random walk (µg/√Hz). Default 50.
        vrw_ug_per_sqrt_hz: f64 = 50.0 => vrw_mps_per_sqrt_s * UG_PER_SQRT_HZ, value {
            range: SIGMA,
            fmu: (Sensors, "accel.vrw", 111, "ug/Hz0.5", "Accelerometer velocity random walk"),
        };
        /// Scale factor error, 1σ (ppm). Default 30.
        scale_factor_sigma_ppm: f64 = 30.0 => scale_factor_sigma * PPM, value {
            range: SIGMA,
            fmu: (Sensors, "accel.scale_factor_sigma", 112, "ppm", "Accelerometer scale factor error, 1 sigma"),
        };
        /// Misalignment, 1σ of each η of eq (7) (arcsec). Default 20.
        misalignment_sigma_arcsec: f64 = 20.0 => misalignment_sigma_rad * ARCSEC, value {
            range: SIGMA,
            fmu: (Sensors, "accel.misalignment_sigma", 113, "arcsec", "Accelerometer misalignment, 1 sigma of each angle of eq (7)"),
        };
        /// Fixed bias per sensor axis added on top of the draw (µg).
        bias_ug: [f64; 3] = [0.0; 3] => bias_mps2 * UG, array {
            elements: {
                [0] fmu (Sensors, "accel.bias_x", 114, "ug", "Fixed accelerometer bias added on top of the draw, sensor x"),
                [1] fmu (Sensors, "accel.bias_y", 115, "ug", "Fixed accelerometer bias added on top of the draw, sensor y"),
                [2] fmu (Sensors, "accel.bias_z", 116, "ug", "Fixed accelerometer bias added on top of the draw, sensor z"),
            },
        };
        /// Fixed scale factor residual per sensor axis, the diagonal of S_a, added
        /// on top of the draw (ppm).
        scale_factor_ppm: [f64; 3] = [0.0; 3] => scale_factor * PPM, array {
            range: SCALE_RESIDUAL,
            elements: {
                [0] fmu (Calibration, "accel.scale_factor_x", 175, "ppm", "Fixed accelerometer scale factor residual added on top of the draw, sensor x (diagonal of S_a)"),
                [1] fmu (Calibration, "accel.scale_factor_y", 176, "ppm", "Fixed accelerometer scale factor residual added on top of the draw, sensor y (diagonal of S_a)"),
                [2] fmu (Calibration, "accel.scale_factor_z", 177, "ppm", "Fixed accelerometer scale factor residual added on top of the draw, sensor z (diagonal of S_a)"),
            },
        };
        /// Fixed misalignment residuals η of eq (7), added on top of the draws (arcsec).
        misalignment_arcsec: AccelMisalignment = AccelMisalignment::default() => misalignment_rad, nested {};
        /// Gauss-Markov bias instability, 1σ (µg). Default 0 (off).
        gm_sigma_ug: f64 = 0.0 => gm_sigma_mps2 * UG, value {
            range: SIGMA,
            fmu: (Sensors, "accel.gm_sigma", 117, "ug", "Accelerometer Gauss-Markov bias instability, 1 sigma (0 = off)"),
        };
        /// Gauss-Markov correlation time (s). Default 3600.
        gm_tau_s: f64 = 3600.0 => gm_tau_s, value {
            range: TAU,
            fmu: (Sensors, "accel.gm_tau", 118, "s", "Accelerometer Gauss-Markov correlation time"),
        };
    }
}

params! {
    /// The three gyro misalignment angles of eq (6) (arcsec):
    /// N_g − I = [[0, 0, 0], [−β_yz, 0, 0], [−β_zy, −β_zx, 0]].
    #[derive(Copy)]
    pub struct GyroMisalignment => GyroMisalignmentSi {
        yz: f64 = 0.0 => yz * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "gyro.misalignment_yz", 163, "arcsec", "Fixed gyro misalignment beta_yz of eq (6), added on top of the draw"),
        };
        zy: f64 = 0.0 => zy * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "gyro.misalignment_zy", 164, "arcsec", "Fixed gyro misalignment beta_zy of eq (6), added on top of the draw"),
        };
        zx: f64 = 0.0 => zx * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "gyro.misalignment_zx", 165, "arcsec", "Fixed gyro misalignment beta_zx of eq (6), added on top of the draw"),
        };
    }
}

params! {
    /// The six accelerometer misalignment angles of eq (7) (arcsec):
    /// N_a − I = [[0, η_xz, −η_xy], [−η_yz, 0, −η_yx], [η_zy, −η_zx, 0]].
    #[derive(Copy)]
    pub struct AccelMisalignment => AccelMisalignmentSi {
        xz: f64 = 0.0 => xz * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "accel.misalignment_xz", 178, "arcsec", "Fixed accelerometer misalignment eta_xz of eq (7), added on top of the draw"),
        };
        xy: f64 = 0.0 => xy * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "accel.misalignment_xy", 179, "arcsec", "Fixed accelerometer misalignment eta_xy of eq (7), added on top of the draw"),
        };
        yz: f64 = 0.0 => yz * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "accel.misalignment_yz", 180, "arcsec", "Fixed accelerometer misalignment eta_yz of eq (7), added on top of the draw"),
        };
        yx: f64 = 0.0 => yx * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "accel.misalignment_yx", 181, "arcsec", "Fixed accelerometer misalignment eta_yx of eq (7), added on top of the draw"),
        };
        zy: f64 = 0.0 => zy * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "accel.misalignment_zy", 182, "arcsec", "Fixed accelerometer misalignment eta_zy of eq (7), added on top of the draw"),
        };
        zx: f64 = 0.0 => zx * ARCSEC, value {
            range: MISALIGNMENT_RESIDUAL,
            fmu: (Calibration, "accel.misalignment_zx", 183, "arcsec", "Fixed accelerometer misalignment eta_zx of eq (7), added on top of the draw"),
        };
    }
}

impl GyroConfig {
    /// All error terms zero: an ideal gyro triad.
    pub fn error_free() -> Self {
        GyroConfig {
            bias_sigma_deg_per_h: 0.0,
            arw_deg_per_sqrt_h: 0.0,
            scale_factor_sigma_ppm: 0.0,
            misalignment_sigma_arcsec: 0.0,
            g_sensitivity_sigma_deg_per_h_per_g: 0.0,
            bias_deg_per_h: [0.0; 3],
            scale_factor_ppm: [0.0; 3],
            misalignment_arcsec: GyroMisalignment::default(),
            g_sensitivity_deg_per_h_per_g: [[0.0; 3]; 3],
            gm_sigma_deg_per_h: 0.0,
            gm_tau_s: 3600.0,
        }
    }
}
impl AccelConfig {
    /// All error terms zero: an ideal accelerometer triad.
    pub fn error_free() -> Self {
        AccelConfig {
            bias_sigma_ug: 0.0,
            vrw_ug_per_sqrt_hz: 0.0,
            scale_factor_sigma_ppm: 0.0,
            misalignment_sigma_arcsec: 0.0,
            bias_ug: [0.0; 3],
            scale_factor_ppm: [0.0; 3],
            misalignment_arcsec: AccelMisalignment::default(),
            gm_sigma_ug: 0.0,
            gm_tau_s: 3600.0,
        }
    }
}

/// One first-order Gauss-Markov process per axis, with its own random stream
/// (initial state and driving noise).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct GaussMarkov {
    state: Vector3<f64>,
    phi: f64,
    q: f64,
    rng: Rng,
}

impl GaussMarkov {
    fn new(sigma: f64, tau_s: f64, dt_s: f64, seed: u64, stream: Stream) -> Option<Self> {
        if sigma == 0.0 {
            return None;
        }
        let mut rng = Rng::new(seed, stream);
        let phi = (-dt_s / tau_s).exp();
        let state = rng.normal3() * sigma;
        Some(GaussMarkov {
            state,
            phi,
            q: sigma * (1.0 - phi * phi).sqrt(),
            rng,
        })
    }
    #[inline(always)]
    fn step(&mut self) -> Vector3<f64> {
        let b = self.state;
        self.state = self.state * self.phi + self.rng.normal3() * self.q;
        b
    }

    /// This tick's value of a process that may be off (zero then). A `match`
    /// inlined into the tick, not `map_or(z, GaussMarkov::step)`: that stayed
    /// an out-of-line call of ≈ 22 instructions per tick even when off.
    #[inline(always)]
    fn step_or_zero(p: &mut Option<GaussMarkov>) -> Vector3<f64> {
        match p {
            Some(p) => p.step(),
            None => Vector3::zeros(),
        }
    }
}

/// One tick's realization of each noise effect (SI units), as
/// [`ImuErrors::apply`] adds it; zero for an effect that is off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseSample {
    /// Gyro white noise of the angle increment (rad).
    pub arw_rad: Vector3<f64>,
    /// Accelerometer white noise of the velocity increment (m/s).
    pub vrw_mps: Vector3<f64>,
    /// Gyro Gauss-Markov bias over the tick (rad/s).
    pub gm_gyro_radps: Vector3<f64>,
    /// Accelerometer Gauss-Markov bias over the tick (m/s²).
    pub gm_accel_mps2: Vector3<f64>,
}

/// What evolves in [`ImuErrors`]: the white-noise generators and each
/// Gauss-Markov process's state and generator (None: the process is off).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NoiseStreams {
    pub arw: Rng,
    pub vrw: Rng,
    pub gm_gyro: Option<(Vector3<f64>, Rng)>,
    pub gm_accel: Option<(Vector3<f64>, Rng)>,
}

/// The errors of one IMU for one run (SI units), drawn from the config.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImuErrors {
    /// Gyro constant bias b_g (rad/s), draw + fixed.
    pub bias_g: Vector3<f64>,
    /// S_g + N_g − I.
    pub m_g: Matrix3<f64>,
    /// K_g, (rad/s)/(m/s²).
    pub k_g: Matrix3<f64>,
    /// Gyro increment noise σ over one tick: ARW·√Δt (rad).
    pub dtheta_noise_rad: f64,
    /// Accel constant bias b_a (m/s²), draw + fixed.
    pub bias_a: Vector3<f64>,
    /// S_a + N_a − I.
    pub m_a: Matrix3<f64>,
    /// Accel increment noise σ over one tick: VRW·√Δt (m/s).
    pub dv_noise_mps: f64,
    gm_g: Option<GaussMarkov>,
    gm_a: Option<GaussMarkov>,
    dt_s: f64,
    arw: Rng,
    vrw: Rng,
}

impl ImuErrors {
    /// Draws the run's errors from the SI view of a validated configuration.
    /// Constant errors come from the `Draws` stream of `seed`, each noise
    /// effect from its own stream ([`Stream`]).
    pub fn new(g: &GyroSi, a: &AccelSi, dt_s: f64, seed: u64) -> Self {
        let mut d = Rng::new(seed, Stream::Draws);
        let mut v3 = |s: f64| Vector3::new(d.normal() * s, d.normal() * s, d.normal() * s);
        let bias_g = v3(g.bias_sigma_rad_s) + Vector3::from(g.bias_rad_s);
        // The draws come first, in a fixed order, whatever the fixed values:
        // a fixed residual never shifts a random draw.
        let sf_g = v3(g.scale_factor_sigma) + Vector3::from(g.scale_factor);
        let gm = &g.misalignment_rad;
        let beta = v3(g.misalignment_sigma_rad) // β_yz, β_zy, β_zx
            + Vector3::new(gm.yz, gm.zy, gm.zx);
        let bias_a = v3(a.bias_sigma_mps2) + Vector3::from(a.bias_mps2);
        let sf_a = v3(a.scale_factor_sigma) + Vector3::from(a.scale_factor);
        let am = &a.misalignment_rad;
        let eta1 = v3(a.misalignment_sigma_rad) // η_xz, η_xy, η_yz
            + Vector3::new(am.xz, am.xy, am.yz);
        let eta2 = v3(a.misalignment_sigma_rad) // η_yx, η_zy, η_zx
            + Vector3::new(am.yx, am.zy, am.zx);
        let ks = g.g_sensitivity_sigma_rad_s_per_mps2;
        let k_fixed = &g.g_sensitivity_rad_s_per_mps2;
        let k_g = Matrix3::from_fn(|i, j| d.normal() * ks + k_fixed[i][j]);
        // eq (6): N_g − I = [[0,0,0],[−β_yz,0,0],[−β_zy,−β_zx,0]]
        let n_g = Matrix3::new(0.0, 0.0, 0.0, -beta.x, 0.0, 0.0, -beta.y, -beta.z, 0.0);
        // eq (7): N_a − I = [[0,η_xz,−η_xy],[−η_yz,0,−η_yx],[η_zy,−η_zx,0]]
        let n_a = Matrix3::new(
            0.0, eta1.x, -eta1.y, -eta1.z, 0.0, -eta2.x, eta2.y, -eta2.z, 0.0,
        );
        let gm_g = GaussMarkov::new(g.gm_sigma_rad_s, g.gm_tau_s, dt_s, seed, Stream::GyroGm);
        let gm_a = GaussMarkov::new(a.gm_sigma_mps2, a.gm_tau_s, dt_s, seed, Stream::AccelGm);
        ImuErrors {
            bias_g,
            m_g: Matrix3::from_diagonal(&sf_g) + n_g,
            k_g,
            dtheta_noise_rad: g.arw_rad_per_sqrt_s * dt_s.sqrt(),
            bias_a,
            m_a: Matrix3::from_diagonal(&sf_a) + n_a,
            dv_noise_mps: a.vrw_mps_per_sqrt_s * dt_s.sqrt(),
            gm_g,
            gm_a,
            dt_s,
            arw: Rng::new(seed, Stream::GyroArw),
            vrw: Rng::new(seed, Stream::AccelVrw),
        }
    }

    /// The noise generators and Gauss-Markov states (what evolves).
    pub fn noise_streams(&self) -> NoiseStreams {
        let gm = |p: &Option<GaussMarkov>| p.as_ref().map(|p| (p.state, p.rng.clone()));
        NoiseStreams {
            arw: self.arw.clone(),
            vrw: self.vrw.clone(),
            gm_gyro: gm(&self.gm_g),
            gm_accel: gm(&self.gm_a),
        }
    }

    /// Continues from saved [`noise_streams`](Self::noise_streams) of an IMU
    /// with this model: each Gauss-Markov process on or off as here, its
    /// state finite.
    pub fn resume_noise(&mut self, s: NoiseStreams) -> Result<()> {
        for (name, mine, saved) in [
            ("gyro", &mut self.gm_g, s.gm_gyro),
            ("accel", &mut self.gm_a, s.gm_accel),
        ] {
            match (mine, saved) {
                (Some(p), Some((state, rng))) if state.iter().all(|x| x.is_finite()) => {
                    p.state = state;
                    p.rng = rng;
                }
                (None, None) => {}
                (mine, saved) => {
                    return Err(Error::State {
                        reason: format!(
                            "{name} Gauss-Markov state {:?} does not fit the model (process {})",
                            saved.map(|(x, _)| x),
                            if mine.is_some() { "on" } else { "off" }
                        ),
                    })
                }
            }
        }
        self.arw = s.arw;
        self.vrw = s.vrw;
        Ok(())
    }

    /// This tick's realization of every noise effect (advances each effect's
    /// own stream; an effect that is off draws nothing and gives zero).
    #[inline]
    pub fn noise_sample(&mut self) -> NoiseSample {
        let z = Vector3::zeros();
        NoiseSample {
            arw_rad: if self.dtheta_noise_rad != 0.0 {
                self.arw.normal3() * self.dtheta_noise_rad
            } else {
                z
            },
            vrw_mps: if self.dv_noise_mps != 0.0 {
                self.vrw.normal3() * self.dv_noise_mps
            } else {
                z
            },
            gm_gyro_radps: GaussMarkov::step_or_zero(&mut self.gm_g),
            gm_accel_mps2: GaussMarkov::step_or_zero(&mut self.gm_a),
        }
    }

    /// Measured increments from ideal ones over one tick.
    #[inline]
    pub fn apply(
        &mut self,
        dtheta: &Vector3<f64>,
        dv: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let dt = self.dt_s;
        let n = self.noise_sample();
        let g = dtheta + self.bias_g * dt + self.m_g * dtheta + self.k_g * dv;
        let a = dv + self.bias_a * dt + self.m_a * dv;
        (
            g + n.arw_rad + n.gm_gyro_radps * dt,
            a + n.vrw_mps + n.gm_accel_mps2 * dt,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_bias_only_gives_that_bias() {
        let mut g = GyroConfig::error_free();
        g.bias_deg_per_h = [0.01, 0.0, 0.0];
        let mut e = ImuErrors::new(&g.to_si(), &AccelConfig::error_free().to_si(), 0.005, 1);
        let (dth, dv) = e.apply(&Vector3::zeros(), &Vector3::zeros());
        assert!(
            (dth.x - 0.01 * DEG_PER_H * 0.005).abs() < 1e-20
                && dth.y == 0.0
                && dv == Vector3::zeros()
        );
    }

    #[test]
    fn white_noise_matches_root_psd() {
        // ARW N deg/√h → angle after T: σ = N·√(T/h).
        let mut g = GyroConfig::error_free();
        g.arw_deg_per_sqrt_h = 0.01;
        let dt = 0.005;
        let mut e = ImuErrors::new(&g.to_si(), &AccelConfig::error_free().to_si(), dt, 3);
        let n = 400_000;
        let mut s2 = 0.0;
        for _ in 0..n {
            let (d, _) = e.apply(&Vector3::zeros(), &Vector3::zeros());
            s2 += d.x * d.x;
        }
        let psd_root = (s2 / n as f64 / dt).sqrt() / DEG_PER_SQRT_H;
        assert!((psd_root - 0.01).abs() < 0.0002, "{psd_root}");
    }

    #[test]
    fn misalignment_structure_follows_eq6_and_eq7() {
        let mut g = GyroConfig::error_free();
        g.misalignment_sigma_arcsec = 20.0;
        let mut a = AccelConfig::error_free();
        a.misalignment_sigma_arcsec = 20.0;
        let e = ImuErrors::new(&g.to_si(), &a.to_si(), 0.005, 5);
        // Gyro: strictly lower triangular (x_s is the x gyro axis, y_s in the x-y gyro plane).
        assert!(e.m_g[(0, 1)] == 0.0 && e.m_g[(0, 2)] == 0.0 && e.m_g[(1, 2)] == 0.0);
        assert!(e.m_g[(1, 0)] != 0.0 && e.m_g[(2, 0)] != 0.0 && e.m_g[(2, 1)] != 0.0);
        // Accel: all six off-diagonals, zero diagonal.
        for i in 0..3 {
            assert_eq!(e.m_a[(i, i)], 0.0);
            for j in 0..3 {
                if i != j {
                    assert!(e.m_a[(i, j)] != 0.0);
                }
            }
        }
    }

    #[test]
    fn gauss_markov_has_its_variance() {
        let mut g = GyroConfig::error_free();
        g.gm_sigma_deg_per_h = 0.01;
        g.gm_tau_s = 10.0;
        let dt = 0.01;
        let mut e = ImuErrors::new(&g.to_si(), &AccelConfig::error_free().to_si(), dt, 9);
        let n = 500_000;
        let mut s2 = 0.0;
        for _ in 0..n {
            let (d, _) = e.apply(&Vector3::zeros(), &Vector3::zeros());
            let b = d.x / dt / DEG_PER_H;
            s2 += b * b;
        }
        let sigma = (s2 / n as f64).sqrt();
        assert!((sigma - 0.01).abs() < 0.0015, "{sigma}");
    }

    #[test]
    fn negative_sigma_is_rejected_by_name() {
        let g = GyroConfig {
            arw_deg_per_sqrt_h: -1.0,
            ..GyroConfig::default()
        };
        let cfg = crate::SimConfig {
            gyro: g,
            ..Default::default()
        };
        let e = cfg.validate().unwrap_err().to_string();
        assert!(
            e.contains("gyro.arw_deg_per_sqrt_h") && e.contains("-1"),
            "{e}"
        );
    }
}
