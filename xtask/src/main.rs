//! Project tasks. `cargo xtask fmu` builds `target/fmu/DualAxisINS.fmu` and
//! `target/fmu/Trajectory.fmu` ([`package_fmu`]: the model's cdylib in
//! release, renamed to `binaries/linux64/<modelIdentifier>.so`, plus
//! `modelDescription.xml` and `documentation/index.html` generated from its
//! variable table). It also rewrites the committed
//! `modelDescription/modelDescription.xml` and `modelDescription/Trajectory.xml`.
//! `cargo xtask ssp` packages the Trajectory → DualAxisINS systems as SSP
//! and OSP configurations (see `ssp.rs`).
//! `cargo xtask vars-md` prints the variable table as Markdown (fmu/README.md).

mod ssp;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

/// Builds one FMU archive `target/fmu/<model_identifier>.fmu`: the cdylib of
/// `cargo_package` in release, stripped and renamed to
/// `binaries/linux64/<model_identifier>.so` (built with the crate's
/// `fmi-exports` feature: the 34 fmi2* functions), plus the given
/// modelDescription.xml and documentation/index.html.
fn package_fmu(
    model_identifier: &str,
    cargo_package: &str,
    model_description: &str,
    documentation_html: &str,
) -> Result<PathBuf, String> {
    let t0 = Instant::now();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let st = Command::new(cargo)
        .current_dir(root())
        .args(["build", "--release", "--package", cargo_package, "--lib"])
        .args(["--features", "fmi-exports"])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !st.success() {
        return Err(format!(
            "cargo build --release -p {cargo_package} failed: {st}"
        ));
    }
    let so = target_dir().join(format!("release/lib{}.so", cargo_package.replace('-', "_")));
    let out_dir = target_dir().join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    // The workspace release profile keeps line tables (debug = 1) for the
    // core's profiling; the packaged library drops them when `strip` exists.
    let stripped = out_dir.join(format!("{model_identifier}.so"));
    let strip_ok = Command::new("strip")
        .arg("--strip-debug")
        .arg("-o")
        .arg(&stripped)
        .arg(&so)
        .status()
        .map(|s| s.success())
        .unwrap_or(false);
    let so_used = if strip_ok { &stripped } else { &so };
    let so_bytes = std::fs::read(so_used).map_err(|e| format!("{}: {e}", so_used.display()))?;
    let out = out_dir.join(format!("{model_identifier}.fmu"));
    let tmp = out_dir.join(format!("{model_identifier}.fmu.tmp"));
    {
        let f = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
        let mut z = zip::ZipWriter::new(f);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let so_opts = opts.unix_permissions(0o755);
        let so_name = format!("binaries/linux64/{model_identifier}.so");
        let entries: [(&str, &[u8], _); 3] = [
            ("modelDescription.xml", model_description.as_bytes(), opts),
            (&so_name, &so_bytes, so_opts),
            (
                "documentation/index.html",
                documentation_html.as_bytes(),
                opts,
            ),
        ];
        for (name, data, o) in entries {
            z.start_file(name, o).map_err(|e| e.to_string())?;
            z.write_all(data).map_err(|e| e.to_string())?;
        }
        z.finish().map_err(|e| e.to_string())?;
    }
    // Atomic replace: a concurrent reader never sees a half-written archive.
    std::fs::rename(&tmp, &out).map_err(|e| e.to_string())?;
    eprintln!(
        "wrote {} in {:.1} s",
        out.display(),
        t0.elapsed().as_secs_f64()
    );
    Ok(out)
}

/// Both FMUs; also rewrites the committed model descriptions.
fn fmu() -> Result<Vec<PathBuf>, String> {
    let ins_md = drins_fmu::xml::model_description();
    let traj_md = drins_trajectory_fmu::vars::model_description();
    std::fs::write(
        root().join("modelDescription/modelDescription.xml"),
        &ins_md,
    )
    .map_err(|e| e.to_string())?;
    std::fs::write(root().join("modelDescription/Trajectory.xml"), &traj_md)
        .map_err(|e| e.to_string())?;
    Ok(vec![
        package_fmu(
            drins_fmu::xml::MODEL_IDENTIFIER,
            "drins-fmu",
            &ins_md,
            &drins_fmu::xml::documentation_html(),
        )?,
        package_fmu(
            drins_trajectory_fmu::vars::MODEL_IDENTIFIER,
            "drins-trajectory-fmu",
            &traj_md,
            &drins_trajectory_fmu::vars::documentation_html(),
        )?,
    ])
}

/// `cargo xtask ssp`: builds both FMUs, then writes `target/ssp/<Name>.ssp`
/// (SystemStructure.ssd + resources/*.fmu) and
/// `target/ssp/<Name>/OspSystemStructure.xml` for each packaged system.
fn ssp() -> Result<Vec<PathBuf>, String> {
    let fmus = fmu()?;
    let (ins_fmu, traj_fmu) = (&fmus[0], &fmus[1]);
    let ins_bytes = std::fs::read(ins_fmu).map_err(|e| format!("{}: {e}", ins_fmu.display()))?;
    let traj_bytes = std::fs::read(traj_fmu).map_err(|e| format!("{}: {e}", traj_fmu.display()))?;
    let out_dir = target_dir().join("ssp");
    let mut written = Vec::new();
    for sys in [ssp::wuhan_kaifeng(), ssp::ship()] {
        let ssd = ssp::ssd(&sys)?;
        let out = out_dir.join(format!("{}.ssp", sys.name));
        let tmp = out_dir.join(format!("{}.ssp.tmp", sys.name));
        std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
        {
            let f = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
            let mut z = zip::ZipWriter::new(f);
            let opts = zip::write::SimpleFileOptions::default()
                .compression_method(zip::CompressionMethod::Deflated);
            let entries: [(&str, &[u8]); 3] = [
                ("SystemStructure.ssd", ssd.as_bytes()),
                ("resources/Trajectory.fmu", &traj_bytes),
                ("resources/DualAxisINS.fmu", &ins_bytes),
            ];
            for (name, data) in entries {
                z.start_file(name, opts).map_err(|e| e.to_string())?;
                z.write_all(data).map_err(|e| e.to_string())?;
            }
            z.finish().map_err(|e| e.to_string())?;
        }
        std::fs::rename(&tmp, &out).map_err(|e| e.to_string())?;
        let osp_dir = out_dir.join(sys.name);
        std::fs::create_dir_all(&osp_dir).map_err(|e| e.to_string())?;
        let osp = ssp::osp(
            &sys,
            "../../fmu/Trajectory.fmu",
            "../../fmu/DualAxisINS.fmu",
        )?;
        let osp_path = osp_dir.join("OspSystemStructure.xml");
        std::fs::write(&osp_path, osp).map_err(|e| e.to_string())?;
        eprintln!("wrote {} and {}", out.display(), osp_path.display());
        written.push(out);
        written.push(osp_path);
    }
    Ok(written)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(String::as_str) {
        Some("fmu") => fmu().map(|ps| {
            for p in ps {
                println!("{}", p.display())
            }
        }),
        Some("ssp") => ssp().map(|ps| {
            for p in ps {
                println!("{}", p.display())
            }
        }),
        Some("vars-md") => {
            print!("{}", drins_fmu::xml::table_markup(false));
            Ok(())
        }
        _ => Err("usage: cargo xtask fmu | cargo xtask ssp | cargo xtask vars-md".into()),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
