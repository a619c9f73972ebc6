//! L15: the scheduled fixes (`reset.t*`) are logged under logEvents, as the
//! category's description says ("position fixes, resets") and as external
//! fixes are: one line per step with a reset, naming its time and the reset
//! count (the core's reset state before and after the step).

use drins_fmi2_shell::LOG_EVENTS;
use drins_fmu::{vars, Instance};

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

/// Conventional resets at `t_h`, 10-s steps for `n` steps: the logEvents
/// lines about scheduled fixes, with the communication point of their step.
fn scheduled(t_h: &[f64], n: usize) -> (Vec<(f64, String)>, f64) {
    let mut i = Instance::new();
    i.enter_initialization_mode().unwrap();
    i.set(vr("reset.method"), "Integer", 1.0).unwrap();
    for (k, t) in t_h.iter().enumerate() {
        i.set(vr(&format!("reset.t{}", k + 1)), "Real", *t).unwrap();
    }
    i.exit_initialization_mode().unwrap();
    let mut lines = Vec::new();
    for k in 0..n {
        let t = k as f64 * 10.0;
        i.do_step(t, 10.0).unwrap();
        for (cat, m) in i.take_events() {
            if cat == LOG_EVENTS && m.contains("scheduled fix") {
                lines.push((t, m));
            }
        }
    }
    (lines, i.get(vr("reset.count"), "Integer").unwrap())
}

#[test]
fn scheduled_resets_are_logged_under_log_events() {
    // 36 s and 72 s: one line each, in the steps that hold them.
    let (lines, count) = scheduled(&[0.01, 0.02], 10);
    assert_eq!(count, 2.0);
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert_eq!(lines[0].0, 30.0);
    assert!(
        lines[0].1.starts_with("scheduled fix applied at t = 36 s")
            && lines[0].1.ends_with("(reset count 1)"),
        "{lines:?}"
    );
    assert_eq!(lines[1].0, 70.0);
    assert!(
        lines[1].1.contains("at t = 72 s") && lines[1].1.ends_with("(reset count 2)"),
        "{lines:?}"
    );
    // Two in one step (36 s and 37.8 s): one line that counts both.
    let (lines, count) = scheduled(&[0.01, 0.0105], 10);
    assert_eq!(count, 2.0);
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0]
            .1
            .starts_with("2 scheduled fixes applied in the step, the last at t = 37.8"),
        "{lines:?}"
    );
    // No fix scheduled: nothing.
    assert!(scheduled(&[], 10).0.is_empty());
}
