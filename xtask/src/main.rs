//! Project tasks. `cargo xtask fmu` builds `target/fmu/DualAxisINS.fmu`:
//! the drins-fmu cdylib in release, renamed to
//! `binaries/linux64/DualAxisINS.so`, plus `modelDescription.xml` and
//! `documentation/index.html` generated from the variable table. It also
//! rewrites the committed `modelDescription/modelDescription.xml`.
//! `cargo xtask vars-md` prints the variable table as Markdown (fmu/README.md).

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

fn fmu() -> Result<PathBuf, String> {
    let t0 = Instant::now();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let st = Command::new(cargo)
        .current_dir(root())
        .args(["build", "--release", "--package", "drins-fmu", "--lib"])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !st.success() {
        return Err(format!("cargo build --release -p drins-fmu failed: {st}"));
    }
    let so = target_dir().join("release/libdrins_fmu.so");
    // The workspace release profile keeps line tables (debug = 1) for the
    // core's profiling; the packaged library drops them when `strip` exists.
    let stripped = target_dir().join("fmu/DualAxisINS.so");
    std::fs::create_dir_all(target_dir().join("fmu")).map_err(|e| e.to_string())?;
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
    let md = drins_fmu::xml::model_description();
    std::fs::write(root().join("modelDescription/modelDescription.xml"), &md)
        .map_err(|e| e.to_string())?;

    let out_dir = target_dir().join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let out = out_dir.join("DualAxisINS.fmu");
    let tmp = out_dir.join("DualAxisINS.fmu.tmp");
    {
        let f = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
        let mut z = zip::ZipWriter::new(f);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let so_opts = opts.unix_permissions(0o755);
        let doc = drins_fmu::xml::documentation_html();
        let entries: [(&str, &[u8], _); 3] = [
            ("modelDescription.xml", md.as_bytes(), opts),
            ("binaries/linux64/DualAxisINS.so", &so_bytes, so_opts),
            ("documentation/index.html", doc.as_bytes(), opts),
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
        "wrote {} (GUID {}) in {:.1} s",
        out.display(),
        drins_fmu::xml::guid(),
        t0.elapsed().as_secs_f64()
    );
    Ok(out)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(String::as_str) {
        Some("fmu") => fmu().map(|p| println!("{}", p.display())),
        Some("vars-md") => {
            print!("{}", drins_fmu::xml::table_markup(false));
            Ok(())
        }
        _ => Err("usage: cargo xtask fmu | cargo xtask vars-md".into()),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
