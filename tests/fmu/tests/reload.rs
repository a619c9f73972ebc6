//! L6: loading and unloading a packaged FMU's binary again and again (a
//! Monte Carlo that reloads the FMU, fmpy's instantiate/free cycle) must
//! not grow the process. `tests/fmu/c_reload.c`, compiled with gcc, runs
//! dlopen → instantiate → initialize → one step → free → dlclose cycles;
//! the resident set may grow by at most [`MAX_GROWTH_B_PER_CYCLE`] per
//! cycle on average after a warm-up (DualAxisINS used to keep 47 kB of
//! heap per cycle, 75 kB with a step: its variable table and the core's
//! parameter table, built once per load and never freed at dlclose).

use drins_fmu_import_test::{compile_c, packaged_fmu, root};
use std::path::Path;
use std::process::Command;

/// The bound: 1 kB per cycle on average (the resident set is counted in
/// 4-kB pages, and malloc keeps some of what is freed).
const MAX_GROWTH_B_PER_CYCLE: f64 = 1024.0;
const WARM_UP: u32 = 20;
const CYCLES: u32 = 200;

fn guid(md: &Path) -> String {
    let s = std::fs::read_to_string(md).unwrap();
    let i = s.find("guid=\"").unwrap() + 6;
    s[i..i + s[i..].find('"').unwrap()].to_string()
}

#[test]
fn reloading_either_fmu_does_not_grow_the_process() {
    packaged_fmu(); // builds both archives
    let work = std::env::temp_dir().join(format!("drins-c-reload-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    let exe = work.join("c_reload");
    compile_c(&root().join("tests/fmu/c_reload.c"), &exe, &["-ldl"]);
    for id in ["DualAxisINS", "Trajectory"] {
        let dir = work.join(id);
        let st = Command::new("unzip")
            .args(["-q", "-o"])
            .arg(root().join(format!("target/fmu/{id}.fmu")))
            .arg("-d")
            .arg(&dir)
            .status()
            .expect("unzip");
        assert!(st.success());
        let t0 = std::time::Instant::now();
        let out = Command::new(&exe)
            .arg(dir.join(format!("binaries/linux64/{id}.so")))
            .arg(guid(&dir.join("modelDescription.xml")))
            .arg(format!("file://{}/resources", dir.display()))
            .arg(WARM_UP.to_string())
            .arg(CYCLES.to_string())
            .output()
            .expect("run c_reload");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{id}: c_reload exit {:?}\n{stdout}\n{}",
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        );
        let kb = |key: &str| -> f64 {
            let at = stdout.find(key).unwrap() + key.len();
            stdout[at..]
                .split_whitespace()
                .next()
                .unwrap()
                .parse()
                .unwrap()
        };
        let per_cycle_b = (kb("end=") - kb("warm=")) * 1024.0 / CYCLES as f64;
        println!(
            "{id}: resident set {} kB after {WARM_UP} cycles, {} kB after {} more: {per_cycle_b:.0} B per cycle ({:.2} s)",
            kb("warm="),
            kb("end="),
            CYCLES,
            t0.elapsed().as_secs_f64()
        );
        assert!(
            per_cycle_b <= MAX_GROWTH_B_PER_CYCLE,
            "{id}: {per_cycle_b:.0} B per dlopen/dlclose cycle, expected at most {MAX_GROWTH_B_PER_CYCLE}"
        );
    }
    std::fs::remove_dir_all(&work).ok();
}
