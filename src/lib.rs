//! # drins — dual-axis rotational INS simulator
//!
//! The physics core of drins: the dual-axis rotational INS of Zheng, Han, Yue
//! & Yuan, *Compensation for Stochastic Error of Gyros in a Dual-axis
//! Rotational Inertial Navigation System*, J. Navigation 2015. Equation
//! numbers in this crate refer to that paper.
//!
//! ## Conventions (used everywhere, never mixed)
//!
//! Stated in full, with the function that applies each sign and the
//! 16-position table, in `docs/conventions.md`; this table is its summary.
//!
//! | thing | convention |
//! |---|---|
//! | navigation frame n | local level East-North-Up; ω_ie^n = [0, Ω cos L, Ω sin L] |
//! | vehicle frame b | Right-Forward-Up (x right, y forward, z up) |
//! | sensor frame s | gyro-defined frame of eq (6): x_s = x gyro axis, y_s in the x-y gyro plane |
//! | gimbals | inner = azimuth (about z_s), outer = roll (about y_b): C_s^b = R_y(outer)·R_z(inner) |
//! | vehicle attitude | C_b^n = R_z(−ψ)R_x(θ)R_y(γ); heading ψ clockwise from north in [0, 360°), pitch θ nose-up +, roll γ right-side-down + |
//! | attitude error φ | Ĉ^n = (I − [φ×]) C^n (computed vs true): φ_U > 0 ⇔ INS heading too large |
//! | ψ, δθ | φ = ψ + δθ (eq 8), δθ = [−δL, δλ cos L, δλ sin L] (eq 9), δ = INS − truth |
//! | units | SI and radians inside; datasheet units only in [`units`] and at the boundary (config, FMU, CSV) |
//! | noise | root PSD: ARW deg/√h, VRW µg/√Hz; increment σ over Δt = N·√Δt |
//! | time | integer IMU ticks: t = t₀ + k·Δt, never t += Δt |
//!
//! Names say what, relative to what, resolved where (`v_eb_n`, `q_s_n`,
//! `omega_ie_n`); scalars carry their unit (`lat_rad`, `dt_s`).
//!
//! ## Stages (one module each; `docs/model.md` describes each stage)
//! [`earth`] → [`truth`] (internal truth, sources) → [`turntable`] →
//! [`mechanization::invert`] (ideal IMU) → [`imu`] (eqs 4–7) →
//! [`mechanization::update`] (+ damping in [`sim`]) → [`errors`];
//! [`reset`] (conventional, TPR eqs 16–25); [`psi_model`] (eqs 1–3);
//! [`covariance`] (mean and 1σ of every reset method, no Monte Carlo);
//! [`sim::Simulator`] holds it all and is stepped one tick at a time.
//!
//! ## Getting started
//!
//! The examples below run as tests (`cargo test --doc -p drins`); each uses a
//! low IMU rate and a short run so that it takes a fraction of a second.
//!
//! ### One simulator, fed truth samples
//!
//! [`Simulator::new`] builds the system from a [`SimConfig`] and the truth at
//! the start; [`Simulator::advance_to`] runs every IMU tick up to the next
//! [`TruthSample`] (the internal truth moves smoothly toward it);
//! [`Simulator::nav`] and [`Simulator::errors`] read the navigation solution
//! and its errors against the internal truth. An error-free IMU on the
//! rotating turntable navigates on the truth to rounding:
//!
//! ```
//! use drins::attitude::Euler;
//! use drins::units::DEG;
//! use drins::{SimConfig, Simulator, TruthSample};
//!
//! let mut cfg = SimConfig::error_free(); // ideal gyros, accelerometers and encoders
//! cfg.imu_rate_hz = 20.0;
//! let level = Euler { roll_rad: 0.0, pitch_rad: 0.0, heading_rad: 0.0 };
//! let start = TruthSample::stationary(0.0, 30.3947 * DEG, 114.3494 * DEG, 25.0, level);
//! let mut sim = Simulator::new(&cfg, &start)?;
//! for t_s in 1..=60 {
//!     // At rest: the same sample, one second later each time.
//!     sim.advance_to(&TruthSample { t_s: t_s as f64, ..start })?;
//! }
//! assert_eq!(sim.tick(), 1200); // 60 s at 20 Hz, counted as integers
//! // The first step of the 16-position scheme (inner gimbal +180°) took 19 s.
//! assert!((sim.gimbals().inner_rad - 180.0 * DEG).abs() < 1e-9);
//! let nav = sim.nav();
//! assert!((nav.lat_rad - start.lat_rad).abs() < 1e-12);
//! let e = sim.errors(); // INS minus truth, SI units and radians
//! assert!(e.radial_m < 1e-3 && e.up_m.abs() < 1e-3, "{e:?}");
//! assert!(e.phi_n.norm() < 1e-9);
//! # Ok::<(), drins::Error>(())
//! ```
//!
//! ### A scenario: conventional reset against TPR
//!
//! A [`Scenario`] (TOML or JSON: `[run]`, `[truth]`, `[sim]`; `drins defaults`
//! prints every field) runs with [`runner::run`], which samples the truth
//! source at the communication step and calls back at every output record.
//! Here the §4.3 set-up without sensor noise and shortened: at rest, 1′ of
//! initial azimuth error, damping, fixes 4 h apart. The conventional reset
//! leaves the azimuth error alone; TPR estimates it from the latitude error
//! the two fixes see (eqs 22–25) and removes most of it. The figures of merit
//! come from [`metrics::TprMetricsBuilder`]:
//!
//! ```
//! use drins::imu::{AccelConfig, GyroConfig};
//! use drins::metrics::TprMetricsBuilder;
//! use drins::reset::ResetMethod;
//! use drins::units::ARCMIN;
//! use drins::{runner, Scenario};
//!
//! let toml = r#"
//! [run]
//! duration_h = 5.5
//! comm_step_s = 600.0
//! output_interval_s = 600.0
//!
//! [truth]
//! kind = "stationary"
//! latitude_deg = 30.3947
//! longitude_deg = 114.3494
//!
//! [sim]
//! imu_rate_hz = 10.0
//! align = { error_up_arcmin = 1.0 }
//! damping = { enabled = true, ratio = 0.707 }
//! reset = { method = "tpr", fix_times_h = [1.0, 5.0] }
//! "#;
//! let mut scenario = Scenario::from_toml(toml, "getting-started")?;
//! scenario.sim.gyro = GyroConfig::error_free();
//! scenario.sim.accel = AccelConfig::error_free();
//!
//! // |φ_U| just after t₂ = 5 h, for one reset method.
//! let residual_after_t2 = |method| -> drins::Result<f64> {
//!     let mut s = scenario.clone();
//!     s.sim.reset.method = method;
//!     let mut m = TprMetricsBuilder::for_fix_times(&s.sim.reset.fix_times_h, &[]).unwrap();
//!     let (sim, summary) = runner::run(&s, |sim| m.observe(sim), |_done| {})?;
//!     assert_eq!(summary.resets, 2);
//!     Ok(m.finish(&sim).phi_up_after_t2_rad.abs())
//! };
//! let conventional = residual_after_t2(ResetMethod::Conventional)?;
//! let tpr = residual_after_t2(ResetMethod::Tpr)?;
//! let (conv_arcmin, tpr_arcmin) = (conventional / ARCMIN, tpr / ARCMIN);
//! println!("φ_U after t₂: conventional {conv_arcmin:.4}′, TPR {tpr_arcmin:.4}′");
//! assert!(tpr * 3.0 < conventional);
//! # Ok::<(), drins::Error>(())
//! ```
//!
//! ### A Monte Carlo batch
//!
//! [`montecarlo::run_scenario`] runs one scenario for many seeds (in
//! parallel, in batches that share the truth half of every tick); each run
//! gets its own observer, and each result is the one [`runner::run`] gives
//! for that seed, bit for bit:
//!
//! ```
//! use drins::{montecarlo, runner, Scenario};
//!
//! let toml = r#"
//! [run]
//! duration_h = 0.25
//! comm_step_s = 10.0
//! output_interval_s = 60.0
//! [truth]
//! kind = "stationary"
//! latitude_deg = 30.3947
//! longitude_deg = 114.3494
//! [sim]
//! imu_rate_hz = 10.0 # Table 1 sensors (the defaults), drawn per seed
//! "#;
//! let scenario = Scenario::from_toml(toml, "monte-carlo")?;
//! let seeds = [1, 2, 3, 4];
//! // Observer per run: the largest radial error over its records.
//! let runs = montecarlo::run_scenario(&scenario, &seeds, 2, |_seed| 0.0_f64, |max, sim| {
//!     *max = max.max(sim.errors().radial_m)
//! });
//! let max_radial: Vec<f64> = runs
//!     .into_iter()
//!     .map(|run| run.map(|(_sim, _summary, max)| max))
//!     .collect::<drins::Result<_>>()?;
//! assert!(max_radial.windows(2).all(|w| w[0] != w[1]), "seeds draw different errors");
//!
//! let mut one = scenario.clone();
//! one.sim.seed = 3;
//! let mut max = 0.0_f64;
//! runner::run(&one, |sim| max = max.max(sim.errors().radial_m), |_| {})?;
//! assert_eq!(max.to_bits(), max_radial[2].to_bits());
//! # Ok::<(), drins::Error>(())
//! ```
//!
//! ### Covariance analysis
//!
//! [`covariance::analyse`] propagates the mean and 1σ of the errors of a
//! scenario for any reset methods in one linear pass (no Monte Carlo). The
//! point of the rotation in one number: random constant gyro biases leave a
//! far smaller azimuth spread with the 16-position scheme than with a locked
//! turntable:
//!
//! ```
//! use drins::imu::{AccelConfig, GyroConfig};
//! use drins::reset::ResetMethod;
//! use drins::turntable::Scheme;
//! use drins::{covariance, Scenario};
//!
//! let mut s = Scenario::from_toml(
//!     "[run]\nduration_h = 12.0\noutput_interval_s = 3600.0\n\
//!      [truth]\nkind = \"stationary\"\nlatitude_deg = 30.3947\nlongitude_deg = 114.3494\n",
//!     "covariance",
//! )?;
//! s.sim.gyro = GyroConfig { bias_sigma_deg_per_h: 0.005, ..GyroConfig::error_free() };
//! s.sim.accel = AccelConfig::error_free();
//! let sigma_phi_up_at_end = |s: &Scenario| -> drins::Result<f64> {
//!     let rows = covariance::analyse(s, &[ResetMethod::None])?.remove(0).1;
//!     Ok(rows.last().unwrap().sigma_phi_up_arcmin)
//! };
//! let rotating = sigma_phi_up_at_end(&s)?; // dual_axis_16, the default
//! s.sim.turntable.scheme = Scheme::None;
//! let locked = sigma_phi_up_at_end(&s)?;
//! println!("σ φ_U after 12 h: {rotating:.4}′ rotating, {locked:.4}′ locked");
//! assert!(locked > 10.0 * rotating);
//! # Ok::<(), drins::Error>(())
//! ```
//!
//! ### The output table
//!
//! [`outputs::OUTPUTS`] describes every reported quantity once: name, unit,
//! kind, stable id and a getter in that unit. The FMU's output variables, the
//! CLI's CSV columns and the C API's outputs are mappings of it:
//!
//! ```
//! use drins::attitude::Euler;
//! use drins::outputs::{self, Kind, OUTPUTS};
//! use drins::runner::Record;
//! use drins::units::DEG;
//! use drins::{SimConfig, Simulator, TruthSample};
//!
//! let level = Euler { roll_rad: 0.0, pitch_rad: 0.0, heading_rad: 0.0 };
//! let start = TruthSample::stationary(0.0, 30.0 * DEG, 114.0 * DEG, 0.0, level);
//! let cfg = SimConfig { imu_rate_hz: 10.0, ..SimConfig::default() }; // Table 1 sensors
//! let mut sim = Simulator::new(&cfg, &start)?;
//! sim.advance_to(&TruthSample { t_s: 600.0, ..start })?;
//!
//! let radial = outputs::by_name("error.radial").unwrap();
//! assert_eq!((radial.unit, radial.kind), (Some("m"), Kind::Real));
//! assert_eq!(radial.column(), "error_radial_m"); // the CLI's CSV column
//! assert_eq!(radial.value(&sim), sim.errors().radial_m);
//! let phi_up = outputs::by_name("error.phi_up").unwrap(); // arcmin, as every angle error
//! assert_eq!(phi_up.value(&sim), sim.errors().phi_n.z / drins::units::ARCMIN);
//! // One CSV column per row, after the time.
//! let header = Record::header();
//! assert_eq!(header.len(), 1 + OUTPUTS.len());
//! assert!(OUTPUTS.iter().zip(&header[1..]).all(|(o, col)| o.column() == *col));
//! # Ok::<(), drins::Error>(())
//! ```
//!
//! ## Documentation in the repository
//!
//! - `docs/conventions.md`: frames, attitude and error signs, gimbal order,
//!   units, noise, time, the rotation schemes.
//! - `docs/model.md`: the system stage by stage (Earth, truth, turntable,
//!   IMU errors, mechanization, damping, errors, resets).
//! - `docs/fmu-contract.md`: the DualAxisINS and Trajectory FMUs.
//! - `docs/validation.md`: every figure the tests hold, and the scenarios.
//! - `ARCHITECTURE.md`: the layers, the path of one tick and of one `fmi2DoStep`.

#![forbid(unsafe_code)]
// `!(x > y)` is the project's NaN-rejecting comparison: it is true for NaN,
// where `x <= y` would be false and let a NaN through a range check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod attitude;
pub mod config;
pub mod covariance;
pub mod earth;
pub mod error;
pub mod errors;
pub mod imu;
pub mod limits;
pub mod mechanization;
pub mod metrics;
pub mod montecarlo;
pub mod outputs;
pub mod params;
pub mod psi_model;
pub mod reset;
pub mod rng;
pub mod runner;
pub mod scenario;
pub mod sim;
pub mod stepper;
pub mod truth;
pub mod turntable;
pub mod units;

pub use config::SimConfig;
pub use error::{Error, Result};
pub use scenario::Scenario;
pub use sim::{NavSolution, Simulator};
pub use truth::TruthSample;
