//! The C header `capi/include/drins.h`: what cbindgen 0.29.4 generates from `capi/src/lib.rs`
//! with `capi/cbindgen.toml`. One definition, compiled into the `xtask-header` binary (whose
//! output `cargo xtask generate` writes to the file) and into `capi/tests/header.rs` (which
//! compares the committed file with it).

use std::path::Path;

/// The header text cbindgen generates for the crate in `capi_dir`.
pub fn generate(capi_dir: &Path) -> Result<String, String> {
    let cfg = cbindgen::Config::from_file(capi_dir.join("cbindgen.toml"))
        .map_err(|e| format!("capi/cbindgen.toml: {e}"))?;
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_crate(capi_dir)
        .with_config(cfg)
        .generate()
        .map_err(|e| format!("cbindgen: {e}"))?
        .write(&mut out);
    String::from_utf8(out).map_err(|e| format!("cbindgen wrote a header that is not UTF-8: {e}"))
}
