//! Every noise effect has its own random stream: switching any one effect off
//! leaves the realization of every other effect bit-identical, and an effect
//! that is off draws nothing from any stream.

use super::Simulator;
use crate::config::SimConfig;
use crate::reset::ResetMethod;
use crate::rng::Rng;
use crate::truth::TruthSample;
use nalgebra::Vector3;

/// The realization of each effect after a run, in the order of [`EFFECTS`].
/// Constant draws are compared as the drawn values, noise streams as the
/// generator states (a generator advanced by the same draws, in the same
/// number, has the same state) and, for Gauss-Markov, the process state too.
#[derive(Debug, Clone, PartialEq)]
enum Realization {
    Values(Vec<f64>),
    Stream(Rng),
    GaussMarkov(Option<(Vector3<f64>, Rng)>),
}

type Toggle = fn(&mut SimConfig);

/// (name, switch it off).
const EFFECTS: &[(&str, Toggle)] = &[
    ("gyro bias draw", |c| c.gyro.bias_sigma_deg_per_h = 0.0),
    ("gyro scale factor draw", |c| {
        c.gyro.scale_factor_sigma_ppm = 0.0
    }),
    ("gyro misalignment draw", |c| {
        c.gyro.misalignment_sigma_arcsec = 0.0
    }),
    ("gyro g-sensitivity draw", |c| {
        c.gyro.g_sensitivity_sigma_deg_per_h_per_g = 0.0
    }),
    ("accel bias draw", |c| c.accel.bias_sigma_ug = 0.0),
    ("accel scale factor draw", |c| {
        c.accel.scale_factor_sigma_ppm = 0.0
    }),
    ("accel misalignment draw", |c| {
        c.accel.misalignment_sigma_arcsec = 0.0
    }),
    ("gyro ARW", |c| c.gyro.arw_deg_per_sqrt_h = 0.0),
    ("accel VRW", |c| c.accel.vrw_ug_per_sqrt_hz = 0.0),
    ("gyro Gauss-Markov", |c| c.gyro.gm_sigma_deg_per_h = 0.0),
    ("accel Gauss-Markov", |c| c.accel.gm_sigma_ug = 0.0),
    ("encoder noise", |c| c.turntable.encoder_noise_arcsec = 0.0),
    ("height reference noise", |c| c.damping.height_noise_m = 0.0),
    ("log noise", |c| c.damping.log.noise_mps = 0.0),
    ("fix noise", |c| c.reset.fix_noise_m = 0.0),
];

fn all_on() -> SimConfig {
    let mut c = SimConfig {
        seed: 11,
        imu_rate_hz: 100.0,
        ..SimConfig::default()
    };
    c.gyro.gm_sigma_deg_per_h = 1e-300; // tiny, as in the report that found the coupling
    c.gyro.gm_tau_s = 600.0;
    c.accel.gm_sigma_ug = 5.0;
    c.accel.gm_tau_s = 600.0;
    c.damping.enabled = true;
    c.damping.height_noise_m = 2.0;
    c.damping.log.noise_mps = 0.05;
    c.reset.method = ResetMethod::Conventional;
    c.reset.fix_times_h = vec![0.01];
    c.reset.fix_noise_m = 3.0;
    c
}

fn realizations(cfg: &SimConfig) -> (Vec<Realization>, Vec<Realization>) {
    let start = TruthSample::stationary(
        0.0,
        30f64.to_radians(),
        114f64.to_radians(),
        0.0,
        crate::attitude::Euler {
            roll_rad: 0.0,
            pitch_rad: 0.0,
            heading_rad: 0.5,
        },
    );
    let fresh = Simulator::new(cfg, &start).unwrap();
    let mut sim = fresh.clone();
    let mut end = start;
    end.t_s = 60.0;
    sim.advance_to(&end).unwrap();
    assert_eq!(sim.reset_state().count, 1, "the fix was applied");
    (observe(&fresh), observe(&sim))
}

fn observe(sim: &Simulator) -> Vec<Realization> {
    use Realization::*;
    let e = &sim.ins.imu;
    let diag = |m: &nalgebra::Matrix3<f64>| vec![m[(0, 0)], m[(1, 1)], m[(2, 2)]];
    let off = |m: &nalgebra::Matrix3<f64>| {
        let mut v = Vec::new();
        for i in 0..3 {
            for j in 0..3 {
                if i != j {
                    v.push(m[(i, j)]);
                }
            }
        }
        v
    };
    let streams = e.noise_streams();
    let g = sim.gimbals_measured();
    let t = sim.gimbals();
    vec![
        Values(e.bias_g.iter().copied().collect()),
        Values(diag(&e.m_g)),
        Values(off(&e.m_g)),
        Values(e.k_g.iter().copied().collect()),
        Values(e.bias_a.iter().copied().collect()),
        Values(diag(&e.m_a)),
        Values(off(&e.m_a)),
        Stream(streams.arw.clone()),
        Stream(streams.vrw.clone()),
        GaussMarkov(streams.gm_gyro),
        GaussMarkov(streams.gm_accel),
        Values(vec![g.inner_rad - t.inner_rad, g.outer_rad - t.outer_rad]),
        Stream(sim.ins.height_rng.clone()),
        Stream(sim.ins.log_rng.clone()),
        Stream(sim.ins.fix_rng.clone()),
    ]
}

#[test]
fn switching_one_effect_off_leaves_every_other_realization_bit_identical() {
    let base = all_on();
    let (fresh, on) = realizations(&base);
    for (i, (name, off)) in EFFECTS.iter().enumerate() {
        let mut cfg = base.clone();
        off(&mut cfg);
        let (fresh_v, run_v) = realizations(&cfg);
        for (j, (other, _)) in EFFECTS.iter().enumerate() {
            if j != i {
                assert_eq!(run_v[j], on[j], "switching {name} off changed {other}");
            }
        }
        // The switched-off effect draws nothing: its stream is untouched.
        if matches!(fresh_v[i], Realization::Stream(_)) {
            assert_eq!(
                run_v[i], fresh_v[i],
                "{name} is off but its stream advanced"
            );
            assert_ne!(
                on[i], fresh[i],
                "{name} is on but its stream never advanced"
            );
        } else {
            assert_ne!(run_v[i], on[i], "{name} is off but unchanged");
        }
    }
}
