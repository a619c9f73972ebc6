//! The linear psi-angle model of eqs (1)–(3) against the full mechanization:
//! two independent implementations of the same error dynamics.

mod common;
use common::*;
use drins::earth::EarthAt;
use drins::psi_model::{Gains, Inputs, PsiModel};
use drins::units::*;
use nalgebra::Vector3;

#[test]
fn linear_psi_model_matches_full_mechanization_over_24h() {
    let mut cfg = quiet_config(20.0);
    cfg.gyro.bias_deg_per_h = [0.004, -0.003, 0.005];
    cfg.accel.bias_ug = [60.0, -80.0, 0.0];
    cfg.align.error_east_arcmin = 0.5;
    cfg.align.error_north_arcmin = -0.4;
    cfg.align.error_up_arcmin = 2.0;
    let lat = WUHAN_LAT_DEG * DEG;
    let e = EarthAt::new(lat, 0.0, &Vector3::zeros());
    // Heading 0, table locked: s = b = n, so C_s^n = I.
    let eps_n = Vector3::from(cfg.gyro.bias_deg_per_h) * DEG_PER_H;
    let nabla_n = Vector3::from(cfg.accel.bias_ug) * UG;
    let phi0 = Vector3::new(0.5, -0.4, 2.0) * ARCMIN;
    let tau = cfg.damping.vertical_time_constant_s;
    let gains = Gains {
        k_h: 0.0,
        k1: 2.0 / tau,
        k2: 1.0 / (tau * tau) + 2.0 * e.g_mps2 / drins::earth::A_M,
        vertical: drins::config::VerticalMode::Loop,
    };
    let mut model = PsiModel::new(phi0, gains);
    let u = Inputs {
        earth: e,
        f_n: Vector3::new(0.0, 0.0, e.g_mps2),
        eps_n,
        nabla_n,
    };
    let dt = 10.0;
    let mut mech = Vec::new();
    run_stationary(&cfg, 24.0, dt, |s| {
        let er = s.errors();
        mech.push([er.phi_n.x, er.phi_n.y, er.phi_n.z, er.east_m, er.north_m]);
    });
    let mut lin = vec![];
    for k in 0..mech.len() {
        if k > 0 {
            model.step(&u, dt);
        }
        let phi = model.phi_n(&e);
        let dr = model.dr_n();
        lin.push([phi.x, phi.y, phi.z, dr.x, dr.y]);
    }
    for (ch, name) in ["phi_E", "phi_N", "phi_U", "east", "north"]
        .iter()
        .enumerate()
    {
        let peak = mech.iter().map(|m| m[ch].abs()).fold(0.0, f64::max);
        let worst = mech
            .iter()
            .zip(&lin)
            .map(|(m, l)| (m[ch] - l[ch]).abs())
            .fold(0.0, f64::max);
        assert!(peak > 0.0);
        eprintln!(
            "{name}: peak {peak:e}, worst diff {:.3} %",
            100.0 * worst / peak
        );
        assert!(
            worst / peak < 0.05,
            "{name}: linear vs full differ by {:.2} % of the peak",
            100.0 * worst / peak
        );
    }
}
