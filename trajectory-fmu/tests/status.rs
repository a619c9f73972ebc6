//! E1 for Trajectory.fmu: the shell's `status` and `status.message` outputs
//! through the FMI 2.0 entry points. A step past a CSV's last row fails; an
//! engine that ignores the call's status (ecos does) reads status 2 and the
//! refusal, and the truth outputs keep their last values.

use drins_fmi2_shell::fuzz;
use drins_fmi2_shell::types::*;
use drins_trajectory_fmu::{vars, TrajectoryModel};
use std::ffi::CString;

drins_fmi2_shell::export_fmi2!(TrajectoryModel);
use fmi2_exports::*;

fn vr(name: &str) -> u32 {
    vars::by_name(name).unwrap().vr
}

/// `status` and `status.message`, each read alone.
fn health(c: Fmi2Component) -> (i32, String) {
    // SAFETY: a live instance of Trajectory.
    unsafe { fuzz::health_fmi2::<TrajectoryModel>(c) }.expect("status and status.message read")
}

#[test]
fn a_step_past_the_csv_reads_status_2_and_names_the_file() {
    let dir = std::env::temp_dir().join(format!("drins-traj-status-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("short.csv");
    let mut s = String::from("time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg\n");
    for t in 0..=10 {
        s.push_str(&format!(
            "{t},30.3947,{},25,10,0,0,0,0,90\n",
            114.3494 + t as f64 / 9600.0
        ));
    }
    std::fs::write(&csv, s).unwrap();
    let path = CString::new(csv.to_str().unwrap()).unwrap();
    let c = fuzz::instantiate_fmi2::<TrajectoryModel>("traj");
    assert!(!c.is_null());
    // SAFETY: a live instance; arrays of the stated lengths; the instance is
    // freed here.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(health(c), (0, String::new()));
        let (kind, file) = (vr("trajectory.kind"), vr("trajectory.file"));
        assert_eq!(fmi2SetInteger(c, &kind, 1, &3), Status::Ok);
        assert_eq!(fmi2SetString(c, &file, 1, &path.as_ptr()), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.0, 10.0, 1), Status::Ok);
        assert_eq!(health(c), (0, String::new()));
        assert_eq!(fmi2DoStep(c, 10.0, 1.0, 1), Status::Error);
        let (level, msg) = health(c);
        assert_eq!(level, 2);
        assert!(
            msg.starts_with("fmi2DoStep: ")
                && msg.contains("trajectory.file")
                && msg.contains("short.csv"),
            "{msg}"
        );
        let v_east = vr("truth.v_east");
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &v_east, 1, &mut x), Status::Ok);
        assert_eq!(x, 10.0);
        fmi2FreeInstance(c);
    }
    std::fs::remove_dir_all(&dir).ok();
}
