//! The committed header `include/drins.h` is exactly what cbindgen 0.29.4
//! generates from `src/lib.rs` with `cbindgen.toml`.
//!
//! Regenerate after an API change: `DRINS_BLESS=1 cargo test -p drins-capi --test header`.

use std::path::Path;

#[test]
fn header_is_up_to_date() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cfg = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("read cbindgen.toml");
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_crate(dir)
        .with_config(cfg)
        .generate()
        .expect("cbindgen generates the header")
        .write(&mut out);
    let generated = String::from_utf8(out).expect("UTF-8 header");
    let path = dir.join("include/drins.h");
    if std::env::var_os("DRINS_BLESS").is_some() {
        std::fs::write(&path, &generated).expect("write include/drins.h");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed != generated {
        let first = committed
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(committed.lines().count().min(generated.lines().count()));
        panic!(
            "capi/include/drins.h is stale (first difference at line {}:\n  committed: {:?}\n  generated: {:?}).\nRegenerate with: DRINS_BLESS=1 cargo test -p drins-capi --test header",
            first + 1,
            committed.lines().nth(first),
            generated.lines().nth(first)
        );
    }
}
