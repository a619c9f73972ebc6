//! Linear psi-angle error model, eqs (1)–(3), as a propagator: for analysis,
//! and as an independent check of the full mechanization.
//!
//! State: ψ^n (rad), δv^n (m/s), δr^n = [δE, δN, δU] (m), in the true n frame.
//!   ψ̇  = −ω_in^n × ψ − C_s^n ε^s                                   (1)
//!   δv̇ = f^n × ψ − (2ω_ie^n + ω_en^n) × δv + δg^n + C_s^n ∇^s − damping   (2)
//!   δṙ = −ω_en^n × δr + δv                                           (3)
//! with δg^n = −(g/R)[δE, δN, −2δU] (the psi form of the gravity error); the
//! (2δω_ie + δω_en)×v term is dropped (zero for a vehicle at rest, second
//! order for slow vehicles). The damping loops of the mechanization appear as
//! −k_h δv_h in (2) and, with `damping.vertical_mode = "loop"`, −k₁δU, −k₂δU
//! in the vertical channel; `free` has no vertical term, and `hold` pins
//! δU = δv_U = 0 (their rows and columns of the system are zero).
//! φ = ψ + δθ with δθ = [−δL, δλ cos L, δλ sin L] (eqs 8, 9).

use crate::config::VerticalMode;
use crate::earth::EarthAt;
use nalgebra::{SMatrix, SVector, Vector3};

type State = SVector<f64, 9>;

/// Loop gains of the mechanization's damping (see `sim`).
#[derive(Debug, Clone, Copy, Default)]
pub struct Gains {
    pub k_h: f64,
    /// The vertical loop's gains (read with [`VerticalMode::Loop`] only).
    pub k1: f64,
    pub k2: f64,
    pub vertical: VerticalMode,
}

/// What the model needs of the nominal trajectory and the sensors at time t.
pub struct Inputs {
    pub earth: EarthAt,
    /// Specific force f^n (m/s²).
    pub f_n: Vector3<f64>,
    /// Gyro error in n: C_s^n ε^s (rad/s).
    pub eps_n: Vector3<f64>,
    /// Accel error in n: C_s^n ∇^s (m/s²).
    pub nabla_n: Vector3<f64>,
}

/// The psi-angle model propagator.
#[derive(Debug, Clone)]
pub struct PsiModel {
    x: State,
    pub gains: Gains,
}

impl PsiModel {
    /// Starts from an initial attitude error φ(0) with no position or velocity error (ψ(0) = φ(0)).
    pub fn new(phi0_n: Vector3<f64>, gains: Gains) -> Self {
        let mut x = State::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&phi0_n);
        PsiModel { x, gains }
    }
    pub fn psi_n(&self) -> Vector3<f64> {
        self.x.fixed_rows::<3>(0).into()
    }
    pub fn dv_n(&self) -> Vector3<f64> {
        self.x.fixed_rows::<3>(3).into()
    }
    /// δr^n = [east, north, up] (m).
    pub fn dr_n(&self) -> Vector3<f64> {
        self.x.fixed_rows::<3>(6).into()
    }
    /// φ = ψ + δθ at latitude `lat_rad`.
    pub fn phi_n(&self, e: &EarthAt) -> Vector3<f64> {
        let dr = self.dr_n();
        let dlat = dr.y / e.r_m_m;
        let dlon = dr.x / (e.r_n_m * e.cos_lat);
        self.psi_n() + Vector3::new(-dlat, dlon * e.cos_lat, dlon * e.sin_lat)
    }

    fn deriv(&self, x: &State, u: &Inputs) -> State {
        let psi: Vector3<f64> = x.fixed_rows::<3>(0).into();
        let mut dv: Vector3<f64> = x.fixed_rows::<3>(3).into();
        let mut dr: Vector3<f64> = x.fixed_rows::<3>(6).into();
        let hold = self.gains.vertical == VerticalMode::Hold;
        if hold {
            // Held to the references: no vertical error enters anything.
            dv.z = 0.0;
            dr.z = 0.0;
        }
        let e = &u.earth;
        let w_in = e.omega_in_n();
        let r = (e.r_m_m * e.r_n_m).sqrt();
        let g_over_r = e.g_mps2 / r;
        let dpsi = -w_in.cross(&psi) - u.eps_n;
        let dg = Vector3::new(-g_over_r * dr.x, -g_over_r * dr.y, 2.0 * g_over_r * dr.z);
        let mut ddv =
            u.f_n.cross(&psi) - (2.0 * e.omega_ie_n + e.omega_en_n).cross(&dv) + dg + u.nabla_n;
        ddv.x -= self.gains.k_h * dv.x;
        ddv.y -= self.gains.k_h * dv.y;
        let mut ddr = -e.omega_en_n.cross(&dr) + dv;
        match self.gains.vertical {
            VerticalMode::Loop => {
                ddv.z -= self.gains.k2 * dr.z;
                ddr.z -= self.gains.k1 * dr.z;
            }
            VerticalMode::Hold => {
                ddv.z = 0.0;
                ddr.z = 0.0;
            }
            VerticalMode::Free => {}
        }
        let mut out = State::zeros();
        out.fixed_rows_mut::<3>(0).copy_from(&dpsi);
        out.fixed_rows_mut::<3>(3).copy_from(&ddv);
        out.fixed_rows_mut::<3>(6).copy_from(&ddr);
        out
    }

    /// The system matrix F of eqs (1)–(3) with the damping terms, so that
    /// ẋ = F x + [−C_s^n ε^s; C_s^n ∇^s; 0] for x = [ψ^n, δv^n, δr^n]; built
    /// column by column from the same derivative as [`step`](Self::step).
    pub fn system_matrix(gains: Gains, earth: EarthAt, f_n: Vector3<f64>) -> SMatrix<f64, 9, 9> {
        let m = PsiModel {
            x: State::zeros(),
            gains,
        };
        let u = Inputs {
            earth,
            f_n,
            eps_n: Vector3::zeros(),
            nabla_n: Vector3::zeros(),
        };
        let mut f = SMatrix::<f64, 9, 9>::zeros();
        for j in 0..9 {
            let mut e = State::zeros();
            e[j] = 1.0;
            f.set_column(j, &m.deriv(&e, &u));
        }
        f
    }

    /// One RK4 step of length `dt_s` with inputs held over the step.
    pub fn step(&mut self, u: &Inputs, dt_s: f64) {
        let k1 = self.deriv(&self.x, u);
        let k2 = self.deriv(&(self.x + k1 * (0.5 * dt_s)), u);
        let k3 = self.deriv(&(self.x + k2 * (0.5 * dt_s)), u);
        let k4 = self.deriv(&(self.x + k3 * dt_s), u);
        self.x += (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (dt_s / 6.0);
    }
}
