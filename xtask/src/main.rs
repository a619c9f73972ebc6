//! Project tasks.
//!
//! `cargo xtask fmu` builds every FMU of [`FMUS`] for every platform of [`PLATFORMS`] and packs
//! `target/fmu/<modelIdentifier>.fmu` (modelDescription.xml, `binaries/<platform>/`,
//! `documentation/index.html` with a "Platforms" section saying which binaries are inside and how
//! each was built). It also writes the C library for the same platforms with its header to
//! `target/dist/`. It writes nothing outside `target/`.
//!
//! All crates of one platform are built by ONE cargo invocation (`-p drins-fmu -p drins-capi …`),
//! so the core and its dependencies compile once per target, in the `portable` profile (release
//! code without debug info) and in cargo's per-target directories `target/<triple>/portable/`.
//!
//! | platform | how | needs |
//! |---|---|---|
//! | linux64 | `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17` (glibc ≥ 2.17) | `.venv`: `cargo-zigbuild`, `ziglang` |
//! | win64 | `cargo build --target x86_64-pc-windows-gnu` | rustup target, `x86_64-w64-mingw32-gcc` |
//! | darwin64 | `cargo zigbuild --target x86_64-apple-darwin --target aarch64-apple-darwin`, slices joined into one universal dylib here | rustup targets, zig as above |
//!
//! A platform whose toolchain is missing is skipped with a loud message (and the FMU's
//! documentation says which platforms it has); linux64 falls back, loudly, to the native build
//! (which needs the build machine's glibc) when zig is missing or the zig build fails.
//! `DRINS_FMU_PLATFORMS=linux64,win64` restricts the build to some platforms (development).
//! `scripts/setup.sh --full` installs every toolchain.
//!
//! `cargo xtask fmu --host` builds the FMUs for the machine it runs on only: one plain native
//! `cargo build` of the FMU cdylibs in the `portable` profile (`target/portable/`), no cross
//! toolchain, no C library; the archives carry that one platform (what `./run.sh` and
//! `./test.sh --quick` use). The three-platform archives are `cargo xtask fmu`'s.
//!
//! `cargo xtask ssp [--host]` packages the Trajectory → DualAxisINS systems as SSP and OSP
//! configurations (see `ssp.rs`).
//!
//! `cargo xtask generate` writes every committed generated file ([`generated`]): both
//! modelDescription XMLs, the variable table of fmu/README.md and the C header. Nothing else
//! writes them; their tests compare and name this command when a file is stale.
//! `cargo xtask vars-md` prints the INS variable table as Markdown.

mod ssp;

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

/// One FMU: what `cargo xtask fmu` builds and packs.
struct FmuSpec {
    /// modelIdentifier: the archive's name and the binary's file stem.
    model_identifier: &'static str,
    /// Cargo package of the cdylib.
    package: &'static str,
    /// The cdylib's crate name (`[lib] name`): `lib<name>.so`, `<name>.dll`, `lib<name>.dylib`.
    lib_name: &'static str,
    model_description: fn() -> String,
    documentation_html: fn() -> String,
    /// Workspace-relative path of the committed copy of the model description
    /// (`cargo xtask generate` writes it).
    committed_model_description: &'static str,
    /// The FMI 3.0 description and documentation of the same table.
    fmi3_model_description: fn() -> String,
    fmi3_documentation_html: fn() -> String,
    /// The committed copy of the FMI 3.0 description (`cargo xtask generate` writes it).
    committed_fmi3_model_description: &'static str,
}

/// Every FMU of the project. Adding one = one entry (and its package in xtask/Cargo.toml).
/// The 34 fmi2* exports of each FMU crate are behind its `fmi-exports` feature
/// (so that xtask can link both crates for their tables without duplicate symbols).
const FMUS: &[FmuSpec] = &[
    FmuSpec {
        model_identifier: drins_fmu::xml::MODEL_IDENTIFIER,
        package: "drins-fmu",
        lib_name: "drins_fmu",
        model_description: drins_fmu::xml::model_description,
        documentation_html: drins_fmu::xml::documentation_html,
        committed_model_description: "modelDescription/modelDescription.xml",
        fmi3_model_description: drins_fmu::xml::fmi3_model_description,
        fmi3_documentation_html: drins_fmu::xml::fmi3_documentation_html,
        committed_fmi3_model_description: "modelDescription/fmi3/DualAxisINS.xml",
    },
    FmuSpec {
        model_identifier: drins_trajectory_fmu::vars::MODEL_IDENTIFIER,
        package: "drins-trajectory-fmu",
        lib_name: "drins_trajectory_fmu",
        model_description: drins_trajectory_fmu::vars::model_description,
        documentation_html: drins_trajectory_fmu::vars::documentation_html,
        committed_model_description: "modelDescription/Trajectory.xml",
        fmi3_model_description: || drins_trajectory_fmu::vars::identity().fmi3_model_description(),
        fmi3_documentation_html: || {
            drins_trajectory_fmu::vars::identity().fmi3_documentation_html()
        },
        committed_fmi3_model_description: "modelDescription/fmi3/Trajectory.xml",
    },
];

/// The C library (`target/dist/`), built in the same cargo invocation as the FMUs.
const CAPI_PACKAGE: &str = "drins-capi";
const CAPI_LIB_NAME: &str = "drins";
const CAPI_HEADER: &str = "capi/include/drins.h";

/// Cargo profile of every shipped binary (workspace Cargo.toml).
const PROFILE: &str = "portable";

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Os {
    Linux,
    Windows,
    Darwin,
}

/// One FMI 2.0 platform.
struct Platform {
    /// The `binaries/` folder name of FMI 2.0.
    fmi: &'static str,
    os: Os,
    /// `--target`s of the build (zigbuild accepts the glibc suffix). Several targets = Mach-O
    /// slices joined into one universal binary by [`universal_macho`].
    targets: &'static [&'static str],
    /// rustup targets the build needs.
    rust_targets: &'static [&'static str],
    /// Built with `cargo zigbuild` (else plain `cargo build`).
    zig: bool,
    /// C linker the build needs on PATH (besides zig).
    linker: Option<&'static str>,
    /// One sentence for the FMU documentation and target/dist/BUILD.txt.
    how: &'static str,
}

const PLATFORMS: &[Platform] = &[
    Platform {
        fmi: "linux64",
        os: Os::Linux,
        targets: &["x86_64-unknown-linux-gnu.2.17"],
        rust_targets: &["x86_64-unknown-linux-gnu"],
        zig: true,
        linker: None,
        how: "x86_64 ELF shared object, cargo zigbuild --target x86_64-unknown-linux-gnu.2.17 \
              (zig as linker against glibc 2.17 stubs): loads on glibc 2.17 or newer \
              (RHEL/CentOS 7+, Ubuntu 14.04+, Debian 8+)",
    },
    Platform {
        fmi: "win64",
        os: Os::Windows,
        targets: &["x86_64-pc-windows-gnu"],
        rust_targets: &["x86_64-pc-windows-gnu"],
        zig: false,
        linker: Some("x86_64-w64-mingw32-gcc"),
        how: "x86_64 PE DLL, cargo build --target x86_64-pc-windows-gnu with the MinGW-w64 \
              linker; imports system DLLs only (no MinGW runtime DLL), needs Windows 10 or \
              newer (bcryptprimitives.dll)",
    },
    Platform {
        fmi: "darwin64",
        os: Os::Darwin,
        targets: &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        rust_targets: &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        zig: true,
        linker: None,
        how: "universal Mach-O dylib (x86_64 and arm64 slices), cargo zigbuild --target \
              x86_64-apple-darwin --target aarch64-apple-darwin (no Apple SDK), slices joined by \
              cargo xtask; cross-built and inspected, not executed by the project's tests",
    },
];

/// What `--host` says of its binaries.
const HOST_HOW: &str = "native cargo build for the build machine (cargo xtask fmu --host): needs \
    its C library or newer; the release archives are built by cargo xtask fmu";

/// The FMI 2.0 platform of the machine xtask runs on (xtask is built for it).
fn host_platform() -> Result<&'static Platform, String> {
    let (os, arch) = (std::env::consts::OS, std::env::consts::ARCH);
    let fmi = match (os, arch) {
        ("linux", "x86_64") => "linux64",
        ("windows", "x86_64") => "win64",
        ("macos", "x86_64" | "aarch64") => "darwin64",
        _ => {
            return Err(format!(
                "no FMI 2.0 platform of the project for {os}/{arch}"
            ))
        }
    };
    Ok(PLATFORMS
        .iter()
        .find(|p| p.fmi == fmi)
        .expect("every host platform is in PLATFORMS"))
}

/// The native fallback for linux64 (build machine's glibc).
const NATIVE_LINUX_HOW: &str = "x86_64 ELF shared object, native cargo build (FALLBACK: \
    needs the glibc of the build machine or newer, see GLIBC_ versions in objdump -T)";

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

/// Prints a message nobody can miss in a build log.
fn loud(msg: &str) {
    let bar = "!".repeat(100);
    eprintln!("{bar}\n!!! xtask: {msg}\n{bar}");
}

fn on_path(exe: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(exe))
        .find(|p| p.is_file())
}

/// PATH with the project venv's bin first (cargo-zigbuild and `python3 -m ziglang` live there).
fn path_with_venv() -> std::ffi::OsString {
    let mut dirs = vec![root().join(".venv/bin")];
    if let Some(p) = std::env::var_os("PATH") {
        dirs.extend(std::env::split_paths(&p));
    }
    std::env::join_paths(dirs).expect("PATH entries without separators")
}

/// Why zig builds cannot run here, or None when cargo-zigbuild and zig are found.
fn zig_missing() -> Option<String> {
    let venv = root().join(".venv/bin");
    if !venv.join("cargo-zigbuild").is_file() && on_path("cargo-zigbuild").is_none() {
        return Some("cargo-zigbuild not found (.venv/bin or PATH)".into());
    }
    let zig_ok = on_path("zig").is_some()
        || Command::new(venv.join("python3"))
            .args(["-m", "ziglang", "version"])
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false);
    if !zig_ok {
        return Some(
            "zig not found (neither `zig` on PATH nor the ziglang package in .venv)".into(),
        );
    }
    None
}

fn rust_target_installed(triple: &str) -> bool {
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    sysroot.is_some_and(|s| s.join("lib/rustlib").join(triple).join("lib").is_dir())
}

/// Why this platform's toolchain is missing, or None.
fn toolchain_missing(p: &Platform) -> Option<String> {
    for t in p.rust_targets {
        if !rust_target_installed(t) {
            return Some(format!(
                "Rust target {t} not installed (rustup target add {t})"
            ));
        }
    }
    if let Some(l) = p.linker {
        if on_path(l).is_none() {
            return Some(format!(
                "linker {l} not found (Debian: gcc-mingw-w64-x86-64)"
            ));
        }
    }
    if p.zig {
        return zig_missing();
    }
    None
}

/// The cargo invocation that builds every FMU package (and the C library: `capi`) for some
/// targets (none = native host build).
fn build(zig: bool, targets: &[&str], capi: bool) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(root()).env("PATH", path_with_venv());
    cmd.arg(if zig { "zigbuild" } else { "build" });
    cmd.args(["--profile", PROFILE, "--lib"]);
    for t in targets {
        cmd.args(["--target", t]);
    }
    for spec in FMUS {
        cmd.args(["-p", spec.package]);
        cmd.args(["--features", &format!("{}/fmi-exports", spec.package)]);
    }
    if capi {
        cmd.args(["-p", CAPI_PACKAGE]);
    }
    let args: Vec<String> = cmd
        .get_args()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    eprintln!("[xtask] cargo {} (PATH: .venv/bin first)", args.join(" "));
    let st = cmd
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if st.success() {
        Ok(())
    } else {
        Err(format!("cargo {} failed: {st}", args.join(" ")))
    }
}

/// A platform's binaries after its build.
struct Built {
    platform: &'static Platform,
    /// Where cargo put the libraries.
    dir: PathBuf,
    how: &'static str,
    seconds: f64,
}

fn lib_file(os: Os, lib_name: &str) -> String {
    match os {
        Os::Linux => format!("lib{lib_name}.so"),
        Os::Windows => format!("{lib_name}.dll"),
        Os::Darwin => format!("lib{lib_name}.dylib"),
    }
}

/// `target/<triple>/<profile>/` (zigbuild drops the glibc suffix from the folder name).
fn out_dir(target: Option<&str>) -> PathBuf {
    match target {
        Some(t) => target_dir()
            .join(t.split('.').next().expect("split yields one item"))
            .join(PROFILE),
        None => target_dir().join(PROFILE),
    }
}

/// Joins thin Mach-O files into one universal ("fat") file, as `lipo -create` does: a big-endian
/// `fat_header` (magic 0xcafebabe, count) and one `fat_arch` per slice (cputype and cpusubtype
/// read from the slice's own header, offset, size, alignment 2^14 = the arm64 page size), then
/// the slices at their aligned offsets. (cargo-zigbuild 0.24.1's `universal2` target pairs the
/// wrong files when one invocation builds several cdylibs, so the slices are joined here.)
fn universal_macho(slices: &[PathBuf], out: &Path) -> Result<(), String> {
    const ALIGN_LOG2: u32 = 14;
    let align = 1usize << ALIGN_LOG2;
    let mut data = Vec::new();
    for s in slices {
        let b = std::fs::read(s).map_err(|e| format!("{}: {e}", s.display()))?;
        if b.len() < 12 || b[..4] != [0xcf, 0xfa, 0xed, 0xfe] {
            return Err(format!(
                "{}: not a 64-bit little-endian Mach-O",
                s.display()
            ));
        }
        data.push(b);
    }
    let mut fat = Vec::new();
    fat.extend_from_slice(&0xcafe_babe_u32.to_be_bytes());
    fat.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let mut offset = (8 + 20 * data.len()).div_ceil(align) * align;
    let mut offsets = Vec::new();
    for b in &data {
        let cputype = u32::from_le_bytes(b[4..8].try_into().expect("4 bytes"));
        let cpusubtype = u32::from_le_bytes(b[8..12].try_into().expect("4 bytes"));
        for v in [
            cputype,
            cpusubtype,
            offset as u32,
            b.len() as u32,
            ALIGN_LOG2,
        ] {
            fat.extend_from_slice(&v.to_be_bytes());
        }
        offsets.push(offset);
        offset = (offset + b.len()).div_ceil(align) * align;
    }
    for (b, o) in data.iter().zip(offsets) {
        fat.resize(o, 0);
        fat.extend_from_slice(b);
    }
    std::fs::create_dir_all(out.parent().expect("file in a folder")).map_err(|e| e.to_string())?;
    std::fs::write(out, fat).map_err(|e| format!("{}: {e}", out.display()))
}

/// The folder of the universal binaries.
fn universal_dir() -> PathBuf {
    target_dir().join("universal-apple-darwin").join(PROFILE)
}

/// Builds one platform; `Err` = skipped, with the reason.
fn build_platform(p: &'static Platform) -> Result<Built, String> {
    let t0 = Instant::now();
    let done = |dir: PathBuf, how: &'static str| Built {
        platform: p,
        dir,
        how,
        seconds: t0.elapsed().as_secs_f64(),
    };
    let attempt = match toolchain_missing(p) {
        Some(why) => Err(why),
        None => build(p.zig, p.targets, true),
    };
    match attempt {
        Ok(()) if p.targets.len() > 1 => {
            let libs = FMUS.iter().map(|s| s.lib_name).chain([CAPI_LIB_NAME]);
            for name in libs {
                let file = lib_file(p.os, name);
                let slices: Vec<PathBuf> = p
                    .targets
                    .iter()
                    .map(|t| out_dir(Some(t)).join(&file))
                    .collect();
                universal_macho(&slices, &universal_dir().join(&file))?;
            }
            Ok(done(universal_dir(), p.how))
        }
        Ok(()) => Ok(done(out_dir(Some(p.targets[0])), p.how)),
        Err(why) if p.os == Os::Linux => {
            loud(&format!(
                "linux64: the glibc 2.17 build is not possible ({why}). FALLING BACK to the \
                 native build: the linux64 binaries need this machine's glibc or newer. Run \
                 scripts/setup.sh for the portable build."
            ));
            build(false, &[], true)?;
            Ok(done(out_dir(None), NATIVE_LINUX_HOW))
        }
        Err(why) => Err(why),
    }
}

fn platforms_html(built: &[Built], skipped: &[(&str, String)]) -> String {
    let mut h = String::new();
    let names: Vec<&str> = built.iter().map(|b| b.platform.fmi).collect();
    write!(
        h,
        "<h2>Platforms</h2>\n<p>This archive carries binaries for: <b>{}</b>.</p>\n<ul>\n",
        names.join(", ")
    )
    .unwrap();
    for b in built {
        writeln!(
            h,
            "<li><code>binaries/{}</code>: {}.</li>",
            b.platform.fmi, b.how
        )
        .unwrap();
    }
    h.push_str("</ul>\n");
    if !skipped.is_empty() {
        h.push_str("<p>Not included when this archive was built:</p>\n<ul>\n");
        for (p, why) in skipped {
            writeln!(
                h,
                "<li>{p}: {}</li>",
                why.replace('&', "&amp;").replace('<', "&lt;")
            )
            .unwrap();
        }
        h.push_str("</ul>\n");
    }
    h
}

/// Inserts the platforms section before `</body>`.
fn with_platforms(doc: String, section: &str) -> String {
    match doc.rfind("</body>") {
        Some(i) => format!("{}{section}{}", &doc[..i], &doc[i..]),
        None => doc + section,
    }
}

fn pack(spec: &FmuSpec, built: &[Built], platforms_section: &str) -> Result<PathBuf, String> {
    let binaries = built
        .iter()
        .map(|b| (b.platform.fmi.to_string(), b.dir.clone(), b.platform.os))
        .collect::<Vec<_>>();
    write_archive(
        &target_dir().join("fmu"),
        spec,
        (spec.model_description)(),
        with_platforms((spec.documentation_html)(), platforms_section),
        &binaries,
    )
}

/// Zips `<dir>/<modelIdentifier>.fmu`: the description, the documentation and the
/// cdylib of `spec` from each (platform folder, build directory, OS) of `binaries`.
fn write_archive(
    dir: &Path,
    spec: &FmuSpec,
    model_description: String,
    documentation: String,
    binaries: &[(String, PathBuf, Os)],
) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let out = dir.join(format!("{}.fmu", spec.model_identifier));
    let tmp = dir.join(format!("{}.fmu.tmp", spec.model_identifier));
    {
        let f = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
        let mut z = zip::ZipWriter::new(f);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let mut entries = vec![
            (
                "modelDescription.xml".to_string(),
                model_description.into_bytes(),
                opts,
            ),
            (
                "documentation/index.html".to_string(),
                documentation.into_bytes(),
                opts,
            ),
        ];
        for (folder, build_dir, os) in binaries {
            let src = build_dir.join(lib_file(*os, spec.lib_name));
            let bytes = std::fs::read(&src).map_err(|e| format!("{}: {e}", src.display()))?;
            let ext = src.extension().and_then(|e| e.to_str()).unwrap_or("");
            let name = format!("binaries/{folder}/{}.{ext}", spec.model_identifier);
            entries.push((name, bytes, opts.unix_permissions(0o755)));
        }
        for (name, data, o) in entries {
            z.start_file(name, o).map_err(|e| e.to_string())?;
            z.write_all(&data).map_err(|e| e.to_string())?;
        }
        z.finish().map_err(|e| e.to_string())?;
    }
    // Atomic replace: a concurrent reader never sees a half-written archive.
    std::fs::rename(&tmp, &out).map_err(|e| e.to_string())?;
    Ok(out)
}

/// The FMI 3.0 archives `target/fmu/fmi3/<id>.fmu` from the binaries already built for FMI 2.0
/// (each cdylib exports the fmi2* and the fmi3* functions): the FMI 3.0 description and
/// documentation of the same table, and the binaries in the FMI 3.0 platform folders, the darwin
/// slices separately (`x86_64-darwin`, `aarch64-darwin`) instead of the universal file. The
/// committed copies of the descriptions, `modelDescription/fmi3/<id>.xml`, are written by
/// `cargo xtask generate`.
fn pack_fmi3(built: &[Built], skipped: &[(&str, String)]) -> Result<Vec<PathBuf>, String> {
    // (FMI 3.0 platform folder, the folder cargo built it in, how) for every built slice.
    let mut slices = Vec::new();
    for b in built {
        let os = match b.platform.os {
            Os::Linux => "linux",
            Os::Windows => "windows",
            Os::Darwin => "darwin",
        };
        for t in b.platform.targets {
            let arch = t.split('-').next().expect("split yields one item");
            let dir = if b.platform.targets.len() > 1 {
                out_dir(Some(t))
            } else {
                b.dir.clone()
            };
            slices.push((format!("{arch}-{os}"), dir, b.platform.os, b.how));
        }
    }
    let mut section =
        format!(
        "<h2>Platforms</h2>\n<p>This archive carries binaries for: <b>{}</b> (the binaries of the \
         FMI 2.0 archive, which export the fmi2* and the fmi3* functions).</p>\n<ul>\n",
        slices.iter().map(|s| s.0.as_str()).collect::<Vec<_>>().join(", ")
    );
    for (folder, _, _, how) in &slices {
        writeln!(section, "<li><code>binaries/{folder}</code>: {how}.</li>").unwrap();
    }
    section.push_str("</ul>\n");
    for (p, why) in skipped {
        writeln!(
            section,
            "<p>Not included: {p}: {}</p>",
            why.replace('<', "&lt;")
        )
        .unwrap();
    }
    let binaries = slices
        .iter()
        .map(|(folder, dir, os, _)| (folder.clone(), dir.clone(), *os))
        .collect::<Vec<_>>();
    FMUS.iter()
        .map(|spec| {
            write_archive(
                &target_dir().join("fmu").join("fmi3"),
                spec,
                (spec.fmi3_model_description)(),
                with_platforms((spec.fmi3_documentation_html)(), &section),
                &binaries,
            )
        })
        .collect()
}

/// `target/dist/<platform>/`: the C library (Windows: DLL + MinGW import library), the header
/// in `target/dist/include/`, and BUILD.txt saying how each was built.
fn dist(built: &[Built], skipped: &[(&str, String)]) -> Result<PathBuf, String> {
    let dist = target_dir().join("dist");
    if dist.exists() {
        std::fs::remove_dir_all(&dist).map_err(|e| format!("{}: {e}", dist.display()))?;
    }
    let copy = |src: &Path, dst: &Path| {
        std::fs::create_dir_all(dst.parent().expect("file in a folder"))
            .and_then(|_| std::fs::copy(src, dst))
            .map_err(|e| format!("{} -> {}: {e}", src.display(), dst.display()))
    };
    let mut notes = String::from("drins C library (header: include/drins.h)\n\n");
    for b in built {
        let mut files = vec![lib_file(b.platform.os, CAPI_LIB_NAME)];
        if b.platform.os == Os::Windows {
            files.push(format!("lib{CAPI_LIB_NAME}.dll.a"));
        }
        for f in &files {
            copy(&b.dir.join(f), &dist.join(b.platform.fmi).join(f))?;
        }
        writeln!(notes, "{}/{}: {}.", b.platform.fmi, files.join(", "), b.how).unwrap();
    }
    for (p, why) in skipped {
        writeln!(notes, "{p}: not built ({why}).").unwrap();
    }
    copy(&root().join(CAPI_HEADER), &dist.join("include/drins.h"))?;
    std::fs::write(dist.join("BUILD.txt"), notes).map_err(|e| e.to_string())?;
    Ok(dist)
}

/// Which platforms `cargo xtask fmu` builds.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Selection {
    /// Every platform of [`PLATFORMS`] (or those of `DRINS_FMU_PLATFORMS`), and `target/dist/`.
    All,
    /// The build machine's platform only, natively, FMUs only (`--host`).
    Host,
}

fn fmu(selection: Selection) -> Result<Vec<PathBuf>, String> {
    let t0 = Instant::now();
    let mut built = Vec::new();
    let mut skipped: Vec<(&str, String)> = Vec::new();
    if selection == Selection::Host {
        let host = host_platform()?;
        let t = Instant::now();
        build(false, &[], false)?;
        built.push(Built {
            platform: host,
            dir: out_dir(None),
            how: HOST_HOW,
            seconds: t.elapsed().as_secs_f64(),
        });
        for p in PLATFORMS.iter().filter(|p| p.fmi != host.fmi) {
            skipped.push((
                p.fmi,
                "cargo xtask fmu --host builds the host platform only".into(),
            ));
        }
    } else {
        let only: Option<Vec<String>> = std::env::var("DRINS_FMU_PLATFORMS")
            .ok()
            .filter(|s| !s.trim().is_empty())
            .map(|s| s.split(',').map(|p| p.trim().to_string()).collect());
        if let Some(o) = &only {
            if let Some(bad) = o
                .iter()
                .find(|p| !PLATFORMS.iter().any(|q| q.fmi == p.as_str()))
            {
                return Err(format!(
                    "DRINS_FMU_PLATFORMS: unknown platform {bad:?} (known: linux64, win64, darwin64)"
                ));
            }
        }
        for p in PLATFORMS {
            if only.as_ref().is_some_and(|o| !o.iter().any(|q| q == p.fmi)) {
                skipped.push((p.fmi, "not selected by DRINS_FMU_PLATFORMS".into()));
                continue;
            }
            match build_platform(p) {
                Ok(b) => built.push(b),
                Err(why) => {
                    loud(&format!(
                        "SKIPPING {}: {why}. Run scripts/setup.sh --full.",
                        p.fmi
                    ));
                    skipped.push((p.fmi, why));
                }
            }
        }
    }
    if built.is_empty() {
        return Err("no platform was built".into());
    }
    let section = platforms_html(&built, &skipped);
    let mut archives = Vec::new();
    for spec in FMUS {
        archives.push(pack(spec, &built, &section)?);
    }
    archives.extend(pack_fmi3(&built, &skipped)?);
    let dist_dir = match selection {
        Selection::All => Some(dist(&built, &skipped)?),
        Selection::Host => None,
    };
    for b in &built {
        eprintln!(
            "[xtask] {:<8} {:6.1} s  {}",
            b.platform.fmi, b.seconds, b.how
        );
    }
    for (p, why) in &skipped {
        eprintln!("[xtask] {p:<8} SKIPPED: {why}");
    }
    let names: Vec<&str> = built.iter().map(|b| b.platform.fmi).collect();
    let fmus: Vec<&str> = FMUS.iter().map(|s| s.model_identifier).collect();
    eprintln!(
        "[xtask] wrote {} for [{}]{} in {:.1} s",
        fmus.join(", "),
        names.join(", "),
        dist_dir.map_or(" (no C library: --host)".to_string(), |d| format!(
            " and {}",
            d.display()
        )),
        t0.elapsed().as_secs_f64()
    );
    Ok(archives)
}

/// Every committed generated file (workspace-relative path) with its content: the model
/// descriptions of [`FMUS`], the variable table of fmu/README.md, the C header. `cargo xtask
/// generate` writes them; the tests of their crates compare (fmu/tests/model_description.rs,
/// trajectory-fmu/tests/model_description.rs, capi/tests/header.rs).
fn generated() -> Result<Vec<(&'static str, String)>, String> {
    let mut files: Vec<(&'static str, String)> = FMUS
        .iter()
        .map(|s| (s.committed_model_description, (s.model_description)()))
        .collect();
    files.extend(FMUS.iter().map(|s| {
        (
            s.committed_fmi3_model_description,
            (s.fmi3_model_description)(),
        )
    }));
    files.push(("fmu/README.md", fmu_readme()?));
    files.push((CAPI_HEADER, header()?));
    Ok(files)
}

/// The C header from cbindgen (`xtask/src/header.rs`), run as the `xtask-header` binary.
fn header() -> Result<String, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let args = [
        "run",
        "--quiet",
        "--package",
        "xtask",
        "--features",
        "header",
        "--bin",
        "xtask-header",
    ];
    let out = Command::new(&cargo)
        .current_dir(root())
        .args(args)
        .stderr(std::process::Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !out.status.success() {
        return Err(format!("cargo {} failed: {}", args.join(" "), out.status));
    }
    String::from_utf8(out.stdout).map_err(|e| format!("xtask-header: {e}"))
}

/// Markers of the generated variable table in fmu/README.md.
const TABLE_BEGIN: &str = "<!-- BEGIN VARIABLES -->\n";
const TABLE_END: &str = "<!-- END VARIABLES -->";

/// fmu/README.md with the variable table between its markers regenerated.
fn fmu_readme() -> Result<String, String> {
    let text = std::fs::read_to_string(root().join("fmu/README.md"))
        .map_err(|e| format!("fmu/README.md: {e}"))?;
    let (Some(i), Some(j)) = (text.find(TABLE_BEGIN), text.find(TABLE_END)) else {
        return Err(format!(
            "fmu/README.md: the markers {:?} and {TABLE_END:?} are missing",
            TABLE_BEGIN.trim_end()
        ));
    };
    let i = i + TABLE_BEGIN.len();
    Ok(format!(
        "{}{}{}",
        &text[..i],
        drins_fmu::xml::table_markup(false),
        &text[j..]
    ))
}

/// `cargo xtask generate`: writes every file of [`generated`] whose content changed.
fn generate() -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    for (rel, new) in generated()? {
        let path = root().join(rel);
        if std::fs::read_to_string(&path).ok().as_deref() == Some(new.as_str()) {
            eprintln!("[xtask] {rel}: up to date");
        } else {
            std::fs::write(&path, &new).map_err(|e| format!("{rel}: {e}"))?;
            eprintln!("[xtask] {rel}: written");
            written.push(path);
        }
    }
    Ok(written)
}

/// `cargo xtask ssp`: builds both FMUs, then writes `target/ssp/<Name>.ssp`
/// (SystemStructure.ssd + resources/*.fmu) and
/// `target/ssp/<Name>/OspSystemStructure.xml` for each packaged system, and
/// `target/ssp/DPVessel.ssp` of examples/dp_vessel when pythonfmu is found
/// (.venv/bin or PATH) to build its vessel FMU.
fn ssp(selection: Selection) -> Result<Vec<PathBuf>, String> {
    let fmus = fmu(selection)?;
    let find = |id: &str| {
        fmus.iter()
            .find(|p| p.file_stem().is_some_and(|s| s == id))
            .ok_or_else(|| format!("{id}.fmu was not built"))
    };
    let (ins_fmu, traj_fmu) = (find("DualAxisINS")?, find("Trajectory")?);
    let ins_bytes = std::fs::read(ins_fmu).map_err(|e| format!("{}: {e}", ins_fmu.display()))?;
    let traj_bytes = std::fs::read(traj_fmu).map_err(|e| format!("{}: {e}", traj_fmu.display()))?;
    let out_dir = target_dir().join("ssp");
    let mut written = Vec::new();
    for sys in [ssp::wuhan_kaifeng(), ssp::ship()] {
        let ssd = ssp::ssd(&sys)?;
        let out = write_ssp(
            &out_dir,
            sys.name,
            &[
                ("SystemStructure.ssd", ssd.as_bytes()),
                ("resources/Trajectory.fmu", &traj_bytes),
                ("resources/DualAxisINS.fmu", &ins_bytes),
            ],
        )?;
        let osp = ssp::osp(
            &sys,
            "../../fmu/Trajectory.fmu",
            "../../fmu/DualAxisINS.fmu",
        )?;
        let osp_path = write_osp(&out_dir, sys.name, &osp)?;
        eprintln!("wrote {} and {}", out.display(), osp_path.display());
        written.push(out);
        written.push(osp_path);
    }
    let pythonfmu = [root().join(".venv/bin/pythonfmu")]
        .into_iter()
        .find(|p| p.is_file())
        .or_else(|| on_path("pythonfmu"));
    let Some(pythonfmu) = pythonfmu else {
        loud("pythonfmu not found (.venv/bin or PATH): DPVessel.ssp (examples/dp_vessel) not written");
        return Ok(written);
    };
    let name = ssp::dp_vessel::NAME;
    let build = out_dir.join(name).join("build");
    let status = Command::new(&pythonfmu)
        .args(["build", "-f"])
        .arg(root().join("examples/dp_vessel/vessel.py"))
        .arg("-d")
        .arg(&build)
        .stdout(std::process::Stdio::null())
        .status()
        .map_err(|e| format!("{}: {e}", pythonfmu.display()))?;
    if !status.success() {
        return Err(format!(
            "pythonfmu build of examples/dp_vessel/vessel.py: {status}"
        ));
    }
    let vessel_fmu = build.join("DPVessel.fmu");
    let vessel_bytes =
        std::fs::read(&vessel_fmu).map_err(|e| format!("{}: {e}", vessel_fmu.display()))?;
    let ssd = ssp::dp_vessel::ssd();
    let out = write_ssp(
        &out_dir,
        name,
        &[
            ("SystemStructure.ssd", ssd.as_bytes()),
            ("resources/DPVessel.fmu", &vessel_bytes),
            ("resources/DualAxisINS.fmu", &ins_bytes),
        ],
    )?;
    let osp = ssp::dp_vessel::osp("build/DPVessel.fmu", "../../fmu/DualAxisINS.fmu");
    let osp_path = write_osp(&out_dir, name, &osp)?;
    eprintln!("wrote {} and {}", out.display(), osp_path.display());
    written.push(out);
    written.push(osp_path);
    Ok(written)
}

/// `<out_dir>/<name>.ssp` holding `entries` (written to a temporary file, then renamed).
fn write_ssp(out_dir: &Path, name: &str, entries: &[(&str, &[u8])]) -> Result<PathBuf, String> {
    let out = out_dir.join(format!("{name}.ssp"));
    let tmp = out_dir.join(format!("{name}.ssp.tmp"));
    std::fs::create_dir_all(out_dir).map_err(|e| e.to_string())?;
    {
        let f = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
        let mut z = zip::ZipWriter::new(f);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        for (entry, data) in entries {
            z.start_file(*entry, opts).map_err(|e| e.to_string())?;
            z.write_all(data).map_err(|e| e.to_string())?;
        }
        z.finish().map_err(|e| e.to_string())?;
    }
    std::fs::rename(&tmp, &out).map_err(|e| e.to_string())?;
    Ok(out)
}

/// `<out_dir>/<name>/OspSystemStructure.xml`.
fn write_osp(out_dir: &Path, name: &str, osp: &str) -> Result<PathBuf, String> {
    let osp_dir = out_dir.join(name);
    std::fs::create_dir_all(&osp_dir).map_err(|e| e.to_string())?;
    let osp_path = osp_dir.join("OspSystemStructure.xml");
    std::fs::write(&osp_path, osp).map_err(|e| e.to_string())?;
    Ok(osp_path)
}

const USAGE: &str = "usage: cargo xtask fmu [--host] | cargo xtask ssp [--host] | cargo xtask generate | cargo xtask vars-md";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let print = |ps: Vec<PathBuf>| {
        for p in ps {
            println!("{}", p.display())
        }
    };
    let selection = match args.get(1..).unwrap_or_default() {
        [] => Ok(Selection::All),
        [h] if h == "--host" => Ok(Selection::Host),
        rest => Err(format!("unexpected arguments {rest:?}; {USAGE}")),
    };
    let r = match (args.first().map(String::as_str), selection) {
        (_, Err(e)) => Err(e),
        (Some("fmu"), Ok(s)) => fmu(s).map(print),
        (Some("ssp"), Ok(s)) => ssp(s).map(print),
        (Some("generate"), Ok(Selection::All)) => generate().map(print),
        (Some("vars-md"), Ok(Selection::All)) => {
            print!("{}", drins_fmu::xml::table_markup(false));
            Ok(())
        }
        _ => Err(USAGE.into()),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
