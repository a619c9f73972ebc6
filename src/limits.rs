//! Bounds on the work one call or one run may ask for. Every shell (CLI, C
//! API, FMU) checks through the core, so an absurd size is rejected with an
//! error naming the field and the value instead of running for hours, wrapping
//! around or running out of memory (RELIABILITY.md lists them all).

/// Most IMU ticks a single call may run (`Simulator::run_ticks`, one
/// `fmi2DoStep`, one `drins_sim_step*`): at ~6 M ticks/s that is about half a
/// minute, and at 200 Hz it is 277 h of simulated time in one call.
pub const MAX_TICKS_PER_CALL: u64 = 200_000_000;

/// Most communication points a single call may cross
/// (`drins_sim_step_source`): each samples the truth source and sets a
/// segment (~0.4 µs), so 1e8 points is about the work of
/// [`MAX_TICKS_PER_CALL`] ticks. The tick bound alone let a 1e-4-s step with a
/// 1-Hz IMU (both legal) make a legal 2e8-s call run for 214 h.
pub const MAX_POINTS_PER_CALL: u64 = 100_000_000;

/// Longest scenario run (h): 100 000 h (11 years) catches unit mistakes
/// (seconds typed as hours) without limiting any real campaign.
pub const MAX_DURATION_H: f64 = 100_000.0;

/// Most IMU ticks of one scenario run (duration × IMU rate): 2e10 ticks is
/// about an hour of compute; 133 h at 200 Hz is 9.6e7.
pub const MAX_RUN_TICKS: f64 = 2.0e10;

/// Shortest communication step of a scenario (s). Steps shorter than an IMU
/// tick are allowed (they run no tick); below 0.1 ms the loop does nothing
/// but bookkeeping.
pub const MIN_COMM_STEP_S: f64 = 1.0e-4;

/// Most communication steps of one scenario run.
pub const MAX_COMM_STEPS: f64 = 1.0e9;

/// Most runs of one Monte Carlo campaign. The rows are streamed to the
/// output; each run keeps 8 bytes (its max radial error, for the exact
/// median and 90th percentile, sorted in a copy at the end): 160 MB at
/// this limit.
pub const MAX_RUNS: u64 = 10_000_000;

/// Most worker threads of a Monte Carlo campaign.
pub const MAX_THREADS: usize = 1024;

/// Largest |time| (s) the simulator accepts as a start time or reaches:
/// 1e10 s (317 years) keeps t0 + k·Δt exact to well below a microsecond.
pub const MAX_ABS_TIME_S: f64 = 1.0e10;

/// Largest saved state the decoders accept (bytes); a real one is ~4 kB.
pub const MAX_STATE_BYTES: u64 = 16 << 20;

/// Largest speed (m/s) of an evolving velocity a restored state may hold
/// (the internal truth, the INS, their Earth nodes), or ten times
/// `plausibility.speed_max` if that is more: 100 km/s is far beyond any
/// vehicle and any INS velocity error, and far below the ~1e150 m/s at
/// which the mechanization's products overflow.
pub const MAX_STATE_SPEED_MPS: f64 = 1.0e5;

/// Largest specific force or acceleration (m/s²) a restored state may hold
/// in its increments (per tick), Earth terms and means, or ten times
/// `plausibility.accel_max` if that is more (1000 g).
pub const MAX_STATE_ACCEL_MPS2: f64 = 1.0e4;
