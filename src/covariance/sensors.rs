//! The sensor errors as inputs (module docs, "Model"): the random constants
//! with their 1σ, and the propagation of μ, Γ and P between fixes with the
//! inputs integrated over each step through C_s^n(t).

use super::analysis::Analysis;
use super::{DR, DV, MOVE_QUADRATURE_S, PSI, V9};
use crate::config::{SimSi, VerticalMode};
use crate::psi_model::PsiModel;
use nalgebra::{DMatrix, Matrix3, SMatrix};

/// How one random constant enters the sensor-frame increment errors:
/// ε^s dt gets b_g dt, S_g dθ, (N_g − I) dθ, K_g dv; ∇^s dt gets b_a dt, S_a dv, (N_a − I) dv.
#[derive(Debug, Clone, Copy)]
pub(super) enum Const {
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
pub(super) fn constants(cfg: &SimSi) -> Vec<(Const, f64)> {
    let g = &cfg.gyro;
    let a = &cfg.accel;
    let mut v = Vec::new();
    let mut add = |sigma: f64, cs: &[Const]| {
        if sigma > 0.0 {
            v.extend(cs.iter().map(|c| (*c, sigma)));
        }
    };
    use Const::*;
    add(g.bias_sigma_rad_s, &[GyroBias(0), GyroBias(1), GyroBias(2)]);
    add(
        g.scale_factor_sigma,
        &[GyroScale(0), GyroScale(1), GyroScale(2)],
    );
    // eq (6): N_g − I = [[0,0,0],[−β_yz,0,0],[−β_zy,−β_zx,0]]
    add(
        g.misalignment_sigma_rad,
        &[
            GyroMis(1, 0, -1.0),
            GyroMis(2, 0, -1.0),
            GyroMis(2, 1, -1.0),
        ],
    );
    let kg: Vec<Const> = (0..9).map(|k| GyroG(k / 3, k % 3)).collect();
    add(g.g_sensitivity_sigma_rad_s_per_mps2, &kg);
    add(
        a.bias_sigma_mps2,
        &[AccelBias(0), AccelBias(1), AccelBias(2)],
    );
    add(
        a.scale_factor_sigma,
        &[AccelScale(0), AccelScale(1), AccelScale(2)],
    );
    // eq (7): N_a − I = [[0,η_xz,−η_xy],[−η_yz,0,−η_yx],[η_zy,−η_zx,0]]
    add(
        a.misalignment_sigma_rad,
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

impl Analysis {
    /// Propagates μ, Γ, P from `t0` to `t1`.
    pub(super) fn propagate(&mut self, t0: f64, t1: f64) {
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
        if self.gains.vertical == VerticalMode::Hold {
            // Held: the vertical inputs and noise integrated into δh, δv_U
            // (which nothing reads: their rows and columns of F are zero)
            // are dropped.
            for i in [DV + 2, DR + 2] {
                self.mean[i] = 0.0;
                self.gamma.row_mut(i).fill(0.0);
                self.p.row_mut(i).fill(0.0);
                self.p.column_mut(i).fill(0.0);
            }
        }
    }
}
