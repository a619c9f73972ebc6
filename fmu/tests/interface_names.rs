//! Core validation messages in the FMU's names: a scheduled fix is
//! `reset.tN`, the slot it was set in, not the core's `reset.fix_times_h[k]`.

use drins_fmu::{vars, Instance};

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

/// Two scheduled fixes on one IMU tick (0.36 ms apart at 200 Hz, in slots
/// 1 and 3 with slot 2 empty): initialization fails naming both slots.
#[test]
fn fixes_on_one_tick_name_their_slots() {
    let mut i = Instance::new();
    i.enter_initialization_mode().unwrap();
    i.set(vr("reset.method"), "Integer", 1.0).unwrap();
    i.set_many(
        "Real",
        &[(vr("reset.t1"), 0.001), (vr("reset.t3"), 0.0010001)],
    )
    .unwrap();
    let e = i.exit_initialization_mode().unwrap_err();
    assert!(
        e.contains("`reset.t3`") && e.contains("`reset.t1`") && e.contains("same IMU tick"),
        "{e}"
    );
    assert!(!e.contains("fix_times_h"), "{e}");
}
