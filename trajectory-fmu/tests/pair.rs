//! Trajectory -> DualAxisINS in-process, stepped like the engines do (both
//! from t to t + h, then the trajectory's outputs at t + h to the INS
//! inputs): what the INS makes of Trajectory's GNSS fixes.

use drins_fmi2_shell::{Access, LOG_EVENTS};
use drins_trajectory_fmu::{vars, Trajectory};

fn tvr(n: &str) -> u32 {
    vars::by_name(n).unwrap().vr
}

fn ivr(n: &str) -> u32 {
    drins_fmu::vars::by_name(n).unwrap().vr
}

/// The pair at rest at Wuhan with GNSS fixes at `t1_s`, `t2_s`, the INS
/// resetting conventionally on each rising edge of fix.valid, stepped
/// `n` times by `h_s`: the INS reset count, Trajectory's fix.valid at each
/// point and its events.
fn pair(t1_s: f64, t2_s: f64, h_s: f64, n: usize) -> (f64, Vec<f64>, Vec<String>) {
    let mut traj = Trajectory::default();
    traj.enter_initialization_mode().unwrap();
    traj.set_many(
        "Real",
        &[
            (tvr("gnss.t1"), t1_s / 3600.0),
            (tvr("gnss.t2"), t2_s / 3600.0),
        ],
    )
    .unwrap();
    traj.exit_initialization_mode().unwrap();
    let mut ins = drins_fmu::Instance::new();
    ins.enter_initialization_mode().unwrap();
    ins.set(ivr("reset.method"), "Integer", 1.0).unwrap();
    ins.exit_initialization_mode().unwrap();
    let outs: Vec<_> = vars::VARS
        .iter()
        .filter(|v| matches!(v.access, Access::Output(_)))
        .collect();
    let mut valid = Vec::new();
    for k in 0..n {
        let t = k as f64 * h_s;
        traj.do_step(t, h_s).unwrap();
        ins.do_step(t, h_s).unwrap();
        for v in &outs {
            let x = traj.get(v.vr, v.ty.family()).unwrap();
            ins.set(ivr(v.name), v.ty.family(), x).unwrap();
        }
        valid.push(traj.get(tvr("fix.valid"), "Boolean").unwrap());
    }
    let events = traj
        .take_events()
        .into_iter()
        .filter(|(c, _)| *c == LOG_EVENTS)
        .map(|(_, m)| m)
        .collect();
    (
        ins.get(ivr("reset.count"), "Integer").unwrap(),
        valid,
        events,
    )
}

/// L5: two GNSS fixes of Trajectory.fmu in adjacent or the same
/// communication steps used to reach the INS as one rising edge (one
/// reset). A fix needs fix.valid low for one step before it: the second
/// pulse is delayed until then, and the delay is logged.
#[test]
fn fixes_in_adjacent_or_the_same_steps_are_two_rising_edges() {
    for (t2, expect) in [
        (10.5, [0.0, 1.0, 0.0, 1.0, 0.0]), // adjacent steps: (9, 10] and (10, 11]
        (10.0, [0.0, 1.0, 0.0, 1.0, 0.0]), // the same time
        (9.7, [0.0, 1.0, 0.0, 1.0, 0.0]),  // the same step
        (12.0, [0.0, 1.0, 0.0, 1.0, 0.0]), // one low step between: on time
    ] {
        let (count, valid, events) = pair(9.5, t2, 1.0, 14);
        assert_eq!(valid[8..13], expect, "t2 = {t2} s: {valid:?}");
        assert_eq!(count, 2.0, "t2 = {t2} s: reset count");
        let delayed = events.iter().filter(|e| e.contains("delayed")).count();
        assert_eq!(delayed, usize::from(t2 < 12.0), "t2 = {t2} s: {events:#?}");
        if t2 < 12.0 {
            let e = events.iter().find(|e| e.contains("delayed")).unwrap();
            assert!(
                e.contains("gnss.t2") && e.contains("t = 12 s") && e.contains("one step"),
                "{e}"
            );
        }
    }
}
