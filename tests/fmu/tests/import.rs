//! Offline gates 5 and 6 (docs/fmu-contract.md#the-offline-gates-and-their-tests): the packaged
//! DualAxisINS.fmu loaded by the `fmi`
//! crate (0.8) and by a C master compiled with gcc. Both first run
//! `cargo xtask fmu` (incremental; DRINS_SKIP_XTASK=1 uses an existing archive).

use drins_fmu_import_test::{compile_c, packaged_fmu, root};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiStatus};
use std::process::Command;
use std::sync::Mutex;

/// The two tests both (re)build the archive: serialize them.
static BUILD: Mutex<()> = Mutex::new(());

#[test]
fn fmi_crate_loads_and_runs_the_packaged_fmu() {
    let _g = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let import: Fmi2Import =
        fmi::import::from_path(packaged_fmu()).expect("import DualAxisINS.fmu");
    let md = import.model_description();
    let vr = |n: &str| {
        md.model_variable_by_name(n)
            .unwrap_or_else(|_| panic!("{n}"))
            .value_reference
    };
    let (lat, radial, track, count, arw) = (
        vr("ins.latitude"),
        vr("error.radial"),
        vr("truth.tracking_error"),
        vr("reset.count"),
        vr("gyro.arw"),
    );
    let mut inst = import
        .instantiate_cs("rust", false, true)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, Some(100.0))
        .expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.set_real(&[arw], &[0.0]).expect("set arw");
    inst.exit_initialization_mode().expect("exit init");
    let mut t = 0.0;
    for _ in 0..20 {
        inst.do_step(t, 0.5, true).expect("step");
        t += 0.5;
    }
    let mut y = [0.0; 3];
    inst.get_real(&[lat, radial, track], &mut y).expect("get");
    assert!((y[0] - 30.3947).abs() < 1e-3, "ins.latitude {}", y[0]);
    assert!(y[1] < 10.0 && y[2] < 1e-6, "{y:?}");
    let mut n = [7];
    inst.get_integer(&[count], &mut n).expect("get int");
    assert_eq!(n[0], 0);
    // state round trip through bytes
    let st = inst.get_fmu_state().expect("get state");
    let bytes = inst.serialize_fmu_state(&st).expect("serialize");
    inst.do_step(t, 1.0, true).expect("step");
    let mut a = [0.0; 3];
    inst.get_real(&[lat, radial, track], &mut a).expect("get");
    let st2 = inst.deserialize_fmu_state(&bytes).expect("deserialize");
    inst.set_fmu_state(&st2).ok().expect("set state");
    inst.do_step(t, 1.0, true).expect("step");
    let mut b = [0.0; 3];
    inst.get_real(&[lat, radial, track], &mut b).expect("get");
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
    // error paths come back as Err, the process stays alive
    assert!(inst.do_step(t, -1.0, true).is_err());
    assert!(inst.get_real(&[9999], &mut [0.0]).is_err());
}

#[test]
fn c_master_runs_a_few_steps() {
    let _g = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    let fmu = packaged_fmu();
    let work = std::env::temp_dir().join(format!("drins-c-master-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    let st = Command::new("unzip")
        .args(["-q", "-o"])
        .arg(&fmu)
        .arg("-d")
        .arg(&work)
        .status()
        .expect("unzip");
    assert!(st.success());
    let exe = work.join("c_master");
    let src = root().join("tests/fmu/c_master.c");
    compile_c(&src, &exe, &["-ldl", "-lm"]);
    let guid = drins_fmu_guid(&work.join("modelDescription.xml"));
    let uri = format!("file://{}/resources", work.display());
    let out = Command::new(&exe)
        .arg(work.join("binaries/linux64/DualAxisINS.so"))
        .arg(&guid)
        .arg(&uri)
        .output()
        .expect("run c_master");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "c_master exit {:?}\n{stdout}\n{}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("c_master OK"), "{stdout}");
    assert!(
        stdout.contains("fmi2Instantiate: GUID expected"),
        "{stdout}"
    );
    std::fs::remove_dir_all(&work).ok();
}

fn drins_fmu_guid(md: &std::path::Path) -> String {
    let s = std::fs::read_to_string(md).unwrap();
    let i = s.find("guid=\"").unwrap() + 6;
    s[i..i + s[i..].find('"').unwrap()].to_string()
}

#[test]
fn fmi_crate_loads_and_runs_the_packaged_trajectory_fmu() {
    let _g = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    packaged_fmu(); // builds both archives
    let path = root().join("target/fmu/Trajectory.fmu");
    let import: Fmi2Import = fmi::import::from_path(&path).expect("import Trajectory.fmu");
    let md = import.model_description();
    let vr = |n: &str| {
        md.model_variable_by_name(n)
            .unwrap_or_else(|_| panic!("{n}"))
            .value_reference
    };
    let (kind, dur, lat, vn) = (
        vr("trajectory.kind"),
        vr("trajectory.duration"),
        vr("truth.latitude"),
        vr("truth.v_north"),
    );
    let mut inst = import
        .instantiate_cs("rust-traj", false, true)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    inst.set_integer(&[kind], &[1]).expect("set kind");
    inst.set_real(&[dur], &[2.0]).expect("set duration");
    inst.exit_initialization_mode().expect("exit init");
    let mut t = 0.0;
    for _ in 0..3600 {
        inst.do_step(t, 1.0, true).expect("step");
        t += 1.0;
    }
    let mut y = [0.0; 2];
    inst.get_real(&[lat, vn], &mut y).expect("get");
    // One hour into the shortened route the vehicle is north of Wuhan.
    assert!(y[0] > 30.3947 && y[0] < 30.6, "truth.latitude {}", y[0]);
    // Bad choice value: an error, and the process stays alive.
    inst.reset().expect("reset");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter init");
    assert!(inst.set_integer(&[kind], &[9]).is_err());
}
