//! The FMU-state fuzz of Trajectory.fmu (trajectory-fmu/tests/model.rs) on
//! DualAxisINS: byte overwrites, bit flips, truncation and trailing bytes of
//! saved states, read back through the shell's one validated path. Every
//! accepted state reads without NaN and steps, or its step fails with an
//! error (inputs refused by name, or the core's non-finite check); no
//! truncated or extended state is accepted.

use drins_fmi2_shell::{fuzz, FmiState};
use drins_fmu::{vars, Instance};

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

/// A noisy INS with two conventional fixes in the run (so the reset and the
/// metrics carry state), stepped `n` times.
fn running(n: usize) -> Instance {
    let mut i = Instance::new();
    i.setup_experiment(0.0, Some(1e5)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set(vr("seed"), "Integer", 5.0).unwrap();
    i.set(vr("reset.method"), "Integer", 1.0).unwrap();
    i.set_many("Real", &[(vr("reset.t1"), 0.001), (vr("reset.t2"), 0.005)])
        .unwrap();
    i.set(vr("gyro.gm_sigma"), "Real", 0.003).unwrap();
    i.exit_initialization_mode().unwrap();
    for k in 0..n {
        i.set_input_derivative(vr("truth.heading"), 1, 0.01)
            .unwrap();
        i.do_step(k as f64 * 2.0, 2.0).unwrap();
    }
    i
}

/// What the accepted states did when stepped.
#[derive(Debug, Default)]
struct Outcome {
    stepped: u64,
    inputs_refused: u64,
    core_refused: u64,
}

fn steps_and_reads_cleanly(i: &mut Instance, o: &mut Outcome) {
    if i.state() == FmiState::StepComplete {
        for _ in 0..3 {
            let t = i.last_successful_time();
            if let Err(e) = i.do_step(t, 1.0) {
                if e.contains("non-finite INS state") {
                    // A finite but absurd evolving number (a velocity of 1e197
                    // m/s in the last Earth node, an increment of 1e99 m/s)
                    // passes Simulator::check_state; the core stops at the
                    // first tick it breaks (no NaN reaches an output).
                    o.core_refused += 1;
                } else {
                    // Inputs are part of the state: a corrupted truth input
                    // that passes its range but not the plausibility of the
                    // step is refused by name, as when a master sets it.
                    assert!(e.contains("truth") || e.contains("inputs at t ="), "{e}");
                    o.inputs_refused += 1;
                }
                return;
            }
        }
        o.stepped += 1;
    }
    if let Some((name, x)) = fuzz::first_non_finite(i) {
        panic!("{name} = {x:?} after restoring an accepted state");
    }
}

#[test]
fn state_fuzz_accepts_only_states_that_step() {
    let t0 = std::time::Instant::now();
    let mut total = fuzz::Counts::default();
    let mut outcome = Outcome::default();
    for n in [3, 20] {
        let i = running(n);
        let good = i.state_bytes().unwrap();
        let c = fuzz::states(&i, &good, 8, 1500, |i| {
            steps_and_reads_cleanly(i, &mut outcome)
        });
        total.accepted += c.accepted;
        total.rejected += c.rejected;
        let accepted = fuzz::truncated_or_extended_accepted(&i, &good, 7);
        assert!(
            accepted.is_empty(),
            "lengths {accepted:?} of {}",
            good.len()
        );
    }
    println!(
        "DualAxisINS state fuzz ({} bytes a state): {} accepted ({outcome:?}), {} rejected, {:.2} s",
        running(1).state_bytes().unwrap().len(),
        total.accepted,
        total.rejected,
        t0.elapsed().as_secs_f64()
    );
    assert!(total.accepted > 0 && total.rejected > 0, "{total:?}");
}
