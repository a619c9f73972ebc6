//! # drins — dual-axis rotational INS simulator
//!
//! The physics core of drins: the dual-axis rotational INS of Zheng, Han, Yue
//! & Yuan, *Compensation for Stochastic Error of Gyros in a Dual-axis
//! Rotational Inertial Navigation System*, J. Navigation 2015. Equation
//! numbers in this crate refer to that paper.
//!
//! ## Conventions (used everywhere, never mixed)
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
//! ## Stages (one module each, SYSTEM.md §2)
//! [`earth`] → [`truth`] (internal truth, sources) → [`turntable`] →
//! [`mechanization::invert`] (ideal IMU) → [`imu`] (eqs 4–7) →
//! [`mechanization::update`] (+ damping in [`sim`]) → [`errors`];
//! [`reset`] (conventional, TPR eqs 16–25); [`psi_model`] (eqs 1–3);
//! [`covariance`] (mean and 1σ of every reset method, no Monte Carlo);
//! [`sim::Simulator`] holds it all and is stepped one tick at a time.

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
