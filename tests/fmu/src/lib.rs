//! Test-only crate: see `tests/`. Kept out of the core's dependency graph so
//! that `cargo build -p drins` never pays for bindgen (the `fmi` crate).

use std::path::{Path, PathBuf};
use std::process::Command;

/// Workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("workspace root")
}

/// Builds `target/fmu/DualAxisINS.fmu` with `cargo xtask fmu` (incremental)
/// and returns its path. Set DRINS_SKIP_XTASK=1 to use an existing archive.
pub fn packaged_fmu() -> PathBuf {
    let fmu = root().join("target/fmu/DualAxisINS.fmu");
    if std::env::var("DRINS_SKIP_XTASK").as_deref() != Ok("1") {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let st = Command::new(cargo)
            .current_dir(root())
            .args(["xtask", "fmu"])
            .status()
            .expect("run cargo xtask fmu");
        assert!(st.success(), "cargo xtask fmu failed");
    }
    assert!(fmu.exists(), "{} missing", fmu.display());
    fmu
}

/// Compiles the C program `src` into `exe` with gcc (C99, every warning an
/// error, `libs` such as `-ldl` last); panics with gcc's message if it fails.
pub fn compile_c(src: &Path, exe: &Path, libs: &[&str]) {
    let out = Command::new("gcc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-O1",
            "-D_GNU_SOURCE",
            "-o",
        ])
        .arg(exe)
        .arg(src)
        .args(libs)
        .output()
        .expect("gcc");
    assert!(
        out.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}
