//! DualAxisINS through the shell's safe instance: the state machine as the
//! model sees it, argument checks, step semantics, FMU-state bytes, and the
//! numbered findings of the boundary-hardening review.

use drins::units::DEG;
use drins_fmi2_shell::{mask, Access, Causality, FmiState, Type};
use drins_fmu::vars::{self, Inputs, N_TRUTH};
use drins_fmu::Instance;

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

fn ready() -> Instance {
    let mut i = Instance::new();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set(vr("seed"), "Integer", 3.0).unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

#[test]
fn states_follow_the_calls() {
    let mut i = Instance::new();
    let allowed = |i: &Instance, m| i.state().allows(m);
    assert_eq!(i.state(), FmiState::Instantiated);
    assert!(allowed(&i, mask::SETUP_EXPERIMENT) && !allowed(&i, mask::DO_STEP));
    i.enter_initialization_mode().unwrap();
    assert!(allowed(&i, mask::EXIT_INIT) && !allowed(&i, mask::DO_STEP));
    i.exit_initialization_mode().unwrap();
    assert!(allowed(&i, mask::DO_STEP) && allowed(&i, mask::TERMINATE));
    i.do_step(0.0, 0.1).unwrap();
    i.terminate().unwrap();
    assert!(!allowed(&i, mask::DO_STEP) && !allowed(&i, mask::TERMINATE) && allowed(&i, mask::GET));
    i.reset();
    assert_eq!(i.state(), FmiState::Instantiated);
    assert!(i.model().is_none());
}

#[test]
fn bad_steps_name_the_argument() {
    let mut i = ready();
    assert!(i
        .do_step(0.0, 0.0)
        .unwrap_err()
        .contains("communicationStepSize expected > 0 but was 0"));
    assert!(i
        .do_step(1.0, 0.1)
        .unwrap_err()
        .contains("currentCommunicationPoint expected 0"));
    i.do_step(0.0, 0.1).unwrap();
    i.do_step(0.1 + 1e-9, 0.1).unwrap();
}

#[test]
fn fixed_parameter_after_init_is_rejected() {
    let mut i = ready();
    let e = i.set(vr("gyro.arw"), "Real", 0.1).unwrap_err();
    assert!(
        e.contains("gyro.arw") && e.contains("fixed parameter"),
        "{e}"
    );
    let e = i.set(vr("ins.latitude"), "Real", 1.0).unwrap_err();
    assert!(e.contains("output"), "{e}");
    assert!(i
        .set(vr("truth.latitude"), "Integer", 1.0)
        .unwrap_err()
        .contains("type Real"));
    assert!(i
        .get(9999, "Real")
        .unwrap_err()
        .contains("unknown value reference 9999"));
}

#[test]
fn nan_input_is_rejected_at_set() {
    let mut i = ready();
    let e = i.set(vr("truth.height"), "Real", f64::NAN).unwrap_err();
    assert!(e.contains("truth.height") && e.contains("NaN"), "{e}");
    let e = i.set(vr("truth.latitude"), "Real", 95.0).unwrap_err();
    assert!(e.contains("truth.latitude") && e.contains("95"), "{e}");
}

/// Every 1σ sensor error and the encoder noise off.
fn error_free(i: &mut Instance) {
    for n in [
        "gyro.bias_sigma",
        "gyro.arw",
        "gyro.scale_factor_sigma",
        "gyro.misalignment_sigma",
        "gyro.g_sensitivity_sigma",
        "accel.bias_sigma",
        "accel.vrw",
        "accel.scale_factor_sigma",
        "accel.misalignment_sigma",
        "turntable.encoder_noise",
    ] {
        i.set(vr(n), "Real", 0.0).unwrap();
    }
}

#[test]
fn stationary_error_free_tracks_exactly() {
    let mut i = Instance::new();
    i.setup_experiment(0.0, Some(100.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    error_free(&mut i);
    i.exit_initialization_mode().unwrap();
    let mut t = 0.0;
    for _ in 0..100 {
        i.do_step(t, 1.0).unwrap();
        t += 1.0;
    }
    assert!(i.get(vr("truth.tracking_error"), "Real").unwrap() < 1e-6);
    assert!(i.get(vr("error.radial"), "Real").unwrap() < 1e-3);
    assert!(i.do_step(t, 1.0).unwrap_err().contains("stopTime"));
}

#[test]
fn fixed_calibration_residual_reaches_the_core() {
    // Error-free but a 100-ppm z gyro scale factor residual; the
    // 16-position scheme's first step turns the inner gimbal by +180°,
    // which leaves φ_U = −S_z·π (tests/calibration.rs has the closed form).
    let mut i = Instance::new();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    error_free(&mut i);
    i.set(vr("damping.enabled"), "Boolean", 0.0).unwrap();
    i.set(vr("gyro.scale_factor_z"), "Real", 100.0).unwrap();
    let e = i.set(vr("gyro.misalignment_zx"), "Real", 3e4).unwrap_err();
    assert!(
        e.contains("gyro.misalignment_zx") && e.contains("30000"),
        "{e}"
    );
    i.exit_initialization_mode().unwrap();
    let mut t = 0.0;
    let mut phi_up_after_first_flip = None;
    while t < 400.0 {
        i.do_step(t, 10.0).unwrap();
        t += 10.0;
        let inner = i.get(vr("turntable.inner"), "Real").unwrap();
        if phi_up_after_first_flip.is_none() && (inner - 180.0).abs() < 1e-9 {
            phi_up_after_first_flip = Some(i.get(vr("error.phi_up"), "Real").unwrap());
        }
    }
    let got = phi_up_after_first_flip.expect("the first step turns the inner gimbal to 180°");
    let want = -100e-6 * std::f64::consts::PI / drins::units::ARCMIN;
    assert!(
        (got - want).abs() < 0.01 * want.abs(),
        "φ_U {got}′ vs {want}′"
    );
}

#[test]
fn state_bytes_round_trip_bit_identical() {
    let mut i = ready();
    i.do_step(0.0, 1.0).unwrap();
    let bytes = i.state_bytes().unwrap();
    i.do_step(1.0, 1.0).unwrap();
    let a: Vec<f64> = vars::VARS
        .iter()
        .filter(|v| v.ty == Type::Real)
        .map(|v| i.get(v.vr, "Real").unwrap())
        .collect();
    i.restore_bytes(&bytes).unwrap();
    i.do_step(1.0, 1.0).unwrap();
    let b: Vec<f64> = vars::VARS
        .iter()
        .filter(|v| v.ty == Type::Real)
        .map(|v| i.get(v.vr, "Real").unwrap())
        .collect();
    assert_eq!(
        a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    assert!(i.snapshot_from_bytes(&bytes[..20]).is_err());
    assert!(i.snapshot_from_bytes(b"garbage").is_err());
}

#[test]
fn fix_is_taken_on_the_rising_edge_only() {
    let mut i = Instance::new();
    i.enter_initialization_mode().unwrap();
    i.set(vr("reset.method"), "Integer", 1.0).unwrap();
    i.exit_initialization_mode().unwrap();
    let lat = i.get(vr("truth.latitude"), "Real").unwrap();
    let lon = i.get(vr("truth.longitude"), "Real").unwrap();
    i.set(vr("fix.latitude"), "Real", lat).unwrap();
    i.set(vr("fix.longitude"), "Real", lon).unwrap();
    i.set(vr("fix.valid"), "Boolean", 1.0).unwrap();
    i.do_step(0.0, 1.0).unwrap();
    i.do_step(1.0, 1.0).unwrap();
    assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 1.0);
    i.set(vr("fix.valid"), "Boolean", 0.0).unwrap();
    i.do_step(2.0, 1.0).unwrap();
    i.set(vr("fix.valid"), "Boolean", 1.0).unwrap();
    i.do_step(3.0, 1.0).unwrap();
    assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 2.0);
    assert!(i.events().iter().any(|e| e.1.contains("external fix")));
}

#[test]
fn derivatives_extrapolate_linearly_and_are_cleared() {
    // The continuous inputs, in table order, are the fields of
    // TruthInputs, then those of LocalInputs, in array order: derivative i
    // belongs to field i.
    let mut inputs = Inputs::default();
    let continuous: Vec<_> = vars::VARS
        .iter()
        .filter(|v| v.causality() == Causality::Input && v.variability() == "continuous")
        .collect();
    assert_eq!(continuous.len(), N_TRUTH);
    for (k, v) in continuous.iter().enumerate() {
        if let Access::Input { set, .. } = v.access {
            set(&mut inputs, k as f64);
        }
    }
    let expect: Vec<f64> = (0..N_TRUTH).map(|k| k as f64).collect();
    let mut got = inputs.truth.to_array().to_vec();
    got.extend(inputs.local.to_array());
    assert_eq!(got, expect);
    let mut i = ready();
    i.set_input_derivative(vr("truth.heading"), 1, 0.0).unwrap();
    assert!(i.set_input_derivative(vr("fix.latitude"), 1, 0.0).is_err());
    assert!(i
        .set_input_derivative(vr("truth.heading"), 2, 0.0)
        .unwrap_err()
        .contains("order expected 1 but was 2"));
    i.do_step(0.0, 1.0).unwrap();
    assert!(i.derivatives().iter().all(|d| d.is_none()));
}

// ---- issue 12 (boundary hardening) ----

/// Finding 5: an external fix followed by a scheduled one too soon for a
/// TPR pair used to return OK with the scheduled fix silently dropped.
#[test]
fn finding5_rejected_scheduled_fix_is_an_error() {
    let mut i = Instance::new();
    i.enter_initialization_mode().unwrap();
    i.set(vr("reset.method"), "Integer", 2.0).unwrap();
    i.set(vr("reset.t1"), "Real", 0.01).unwrap();
    i.exit_initialization_mode().unwrap();
    let lat = i.get(vr("truth.latitude"), "Real").unwrap();
    let lon = i.get(vr("truth.longitude"), "Real").unwrap();
    i.do_step(0.0, 10.0).unwrap();
    i.set(vr("fix.latitude"), "Real", lat).unwrap();
    i.set(vr("fix.longitude"), "Real", lon).unwrap();
    i.set(vr("fix.valid"), "Boolean", 1.0).unwrap();
    i.do_step(10.0, 10.0).unwrap();
    assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 1.0);
    i.do_step(20.0, 10.0).unwrap();
    let e = i.do_step(30.0, 10.0).unwrap_err();
    assert!(
        e.contains("scheduled fix at t = 36") && e.contains("sin ΩΔ"),
        "{e}"
    );
}

/// Finding 5: fix.valid true at initialization is a rising edge at the
/// first step (it used to be ignored).
#[test]
fn finding5_fix_valid_during_initialization_is_applied() {
    let mut i = Instance::new();
    i.enter_initialization_mode().unwrap();
    i.set(vr("reset.method"), "Integer", 1.0).unwrap();
    let lat = i.get(vr("truth.latitude"), "Real").unwrap();
    i.set(vr("fix.latitude"), "Real", lat).unwrap();
    i.set(vr("fix.longitude"), "Real", 114.3494).unwrap();
    i.set(vr("fix.valid"), "Boolean", 1.0).unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 1.0).unwrap();
    assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 1.0);
    i.do_step(1.0, 1.0).unwrap();
    assert_eq!(i.get(vr("reset.count"), "Integer").unwrap(), 1.0);
}

/// Finding 11: a set-array with one bad element changes nothing.
#[test]
fn finding11_set_arrays_are_atomic() {
    let mut i = ready();
    let (h, lat) = (vr("truth.height"), vr("truth.latitude"));
    let h0 = i.get(h, "Real").unwrap();
    let e = i.set_many("Real", &[(h, 123.0), (lat, 95.0)]).unwrap_err();
    assert!(e.contains("truth.latitude") && e.contains("95"), "{e}");
    assert_eq!(i.get(h, "Real").unwrap(), h0, "first element not applied");
    let d = vr("truth.heading");
    let e = i
        .set_input_derivatives(&[(d, 1, 0.5), (d, 2, 0.0)])
        .unwrap_err();
    assert!(e.contains("order"), "{e}");
    assert!(i.derivatives().iter().all(|x| x.is_none()));
    i.set_many("Real", &[(h, 123.0), (lat, 31.0)]).unwrap();
    assert_eq!(i.get(h, "Real").unwrap(), 123.0);
}

/// Finding 9: fmi2DoStep(0, 1e9) without a stop time used to run ~11 h.
#[test]
fn finding9_huge_step_is_rejected_before_running() {
    let mut i = ready();
    let e = i.do_step(0.0, 1e9).unwrap_err();
    assert!(
        e.contains("communicationStepSize expected <=") && e.contains("1000000000"),
        "{e}"
    );
    assert_eq!(i.model().unwrap().sim.tick(), 0);
    i.do_step(0.0, 1.0).unwrap();
}

/// Finding 2: decodable FMU state bytes with a zero IMU period or trailing
/// bytes are rejected (they used to hang the next step / be accepted).
#[test]
fn finding2_fmu_state_bytes_are_validated() {
    let mut i = ready();
    i.do_step(0.0, 1.0).unwrap();
    let good = i.state_bytes().unwrap();
    assert!(i.snapshot_from_bytes(&good).is_ok());
    let mut long = good.clone();
    long.extend_from_slice(&[0, 0, 0]);
    let e = i.snapshot_from_bytes(&long).unwrap_err();
    assert!(e.contains("trailing"), "{e}");
    // The simulator's IMU period comes from its imu_rate_hz (200), which
    // follows its seed (3): the last such pair (the first is the parameters').
    let mut pat = 3u64.to_le_bytes().to_vec();
    pat.extend_from_slice(&200.0f64.to_le_bytes());
    let at = 8 + good.windows(16).rposition(|w| w == pat.as_slice()).unwrap();
    for bad in [0.0, 1e-300] {
        let mut b = good.clone();
        b[at..at + 8].copy_from_slice(&f64::to_le_bytes(bad));
        let e = i.snapshot_from_bytes(&b).unwrap_err();
        assert!(e.contains("imu_rate_hz"), "{e}");
    }
}

/// Finding 7: impossible truth inputs used to pass with fmi2OK.
#[test]
fn finding7_implausible_truth_is_refused_with_its_cause() {
    let mut i = ready();
    i.set(vr("truth.v_east"), "Real", 1e10).unwrap();
    let e = i.do_step(0.0, 1.0).unwrap_err();
    assert!(
        e.contains("speed") && e.contains("plausibility.speed_max"),
        "{e}"
    );
    // A 100-km jump in 1 s.
    let mut i = ready();
    i.do_step(0.0, 1.0).unwrap();
    let lat = i.get(vr("truth.latitude"), "Real").unwrap();
    i.set(vr("truth.latitude"), "Real", lat + 0.9).unwrap();
    let e = i.do_step(1.0, 1.0).unwrap_err();
    assert!(
        e.contains("from the internal truth") && e.contains("not connected"),
        "{e}"
    );
    // Inputs connected only after initialization (an ~11 000 km jump).
    let mut i = ready();
    i.set_many(
        "Real",
        &[(vr("truth.latitude"), 52.0), (vr("truth.longitude"), 4.0)],
    )
    .unwrap();
    let e = i.do_step(0.0, 1.0).unwrap_err();
    assert!(e.contains("not connected at initialization"), "{e}");
}

/// Soft bound: one warning per episode.
#[test]
fn soft_bound_warns_once_per_episode() {
    let mut i = ready();
    let warnings = |i: &Instance| {
        i.events()
            .iter()
            .filter(|e| e.0 == drins_fmi2_shell::LOG_WARNING)
            .count()
    };
    let (ve, lon) = (vr("truth.v_east"), vr("truth.longitude"));
    let lat = i.get(vr("truth.latitude"), "Real").unwrap();
    let m_per_deg = drins::earth::radii(lat * DEG).r_n * (lat * DEG).cos() * DEG;
    let mut lon_deg = i.get(lon, "Real").unwrap();
    let mut t = 0.0;
    let mut step = |i: &mut Instance, v: f64| {
        i.set_many("Real", &[(ve, v), (lon, lon_deg)]).unwrap();
        let before = warnings(i);
        i.do_step(t, 10.0).unwrap();
        lon_deg += v * 10.0 / m_per_deg;
        t += 10.0;
        warnings(i) > before
    };
    assert!(step(&mut i, 150.0), "speed above 100 m/s warns");
    assert!(!step(&mut i, 150.0), "same episode: no second warning");
    assert!(!step(&mut i, 50.0));
    assert!(step(&mut i, 150.0), "a new episode warns again");
    assert_eq!(warnings(&i), 2);
}

/// Finding 8: every value inside a declared range works, at the bounds.
#[test]
fn finding8_every_declared_bound_initializes_and_steps() {
    for v in vars::VARS.iter().filter(|v| v.ty == Type::Real) {
        if matches!(v.access, Access::Output(_)) {
            continue;
        }
        for bound in [v.min, v.max].into_iter().flatten() {
            let mut i = Instance::new();
            i.setup_experiment(0.0, None).unwrap();
            i.enter_initialization_mode().unwrap();
            i.set(v.vr, "Real", bound)
                .unwrap_or_else(|e| panic!("{} = {bound}: {e}", v.name));
            i.exit_initialization_mode()
                .unwrap_or_else(|e| panic!("{} = {bound}: {e}", v.name));
            for k in 0..3 {
                i.do_step(k as f64 * 2.0, 2.0)
                    .unwrap_or_else(|e| panic!("{} = {bound}: {e}", v.name));
            }
            for o in vars::VARS.iter().filter(|o| o.ty == Type::Real) {
                let x = i.get(o.vr, "Real").unwrap();
                assert!(x.is_finite(), "{} = {bound}: {} = {x}", v.name, o.name);
            }
            // The declared bounds of the damping loops keep them stable
            // (a 10 % accelerometer scale factor at its bound is a large
            // but true error, not an instability).
            if v.name.starts_with("damping.") {
                let dh = i.get(vr("ins.height"), "Real").unwrap()
                    - i.get(vr("truth.height"), "Real").unwrap();
                assert!(dh.abs() < 1.0, "{} = {bound}: height error {dh} m", v.name);
            }
        }
    }
}

/// `damping.vertical_mode = 2` (free): the step that passes the vertical
/// channel's divergence time (Table 1's accelerometer: a few minutes)
/// returns a warning, once; the default loop never does.
#[test]
fn a_free_vertical_channel_warns_once() {
    for (mode, expected) in [(2.0, 1), (0.0, 0)] {
        let mut i = Instance::new();
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.set(vr("imu.rate"), "Real", 10.0).unwrap();
        i.set(vr("damping.vertical_mode"), "Integer", mode).unwrap();
        i.exit_initialization_mode().unwrap();
        let vertical = |i: &Instance| {
            i.events()
                .iter()
                .filter(|e| {
                    e.0 == drins_fmi2_shell::LOG_WARNING && e.1.contains("vertical_mode = free")
                })
                .count()
        };
        let mut t = 0.0;
        for _ in 0..30 {
            i.do_step(t, 60.0).unwrap();
            t += 60.0;
        }
        assert_eq!(vertical(&i), expected, "mode {mode}");
    }
    let mut i = Instance::new();
    i.enter_initialization_mode().unwrap();
    let e = i
        .set(vr("damping.vertical_mode"), "Integer", 3.0)
        .unwrap_err();
    assert!(
        e.contains("damping.vertical_mode") && e.contains('3'),
        "{e}"
    );
}
