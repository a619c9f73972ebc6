//! The committed header `include/drins.h` is exactly what cbindgen 0.29.4
//! generates from `src/lib.rs` with `cbindgen.toml` (the generator is
//! `xtask/src/header.rs`, shared with `cargo xtask generate`, which writes the
//! file). The test only compares.

use std::path::Path;

#[path = "../../xtask/src/header.rs"]
mod header;

#[test]
fn header_is_up_to_date() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let generated = header::generate(dir).unwrap_or_else(|e| panic!("{e}"));
    let committed = std::fs::read_to_string(dir.join("include/drins.h")).unwrap_or_default();
    if committed != generated {
        let first = committed
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(committed.lines().count().min(generated.lines().count()));
        panic!(
            "capi/include/drins.h is stale (first difference at line {}:\n  committed: {:?}\n  generated: {:?}).\nRegenerate it with `cargo xtask generate` and commit it",
            first + 1,
            committed.lines().nth(first),
            generated.lines().nth(first)
        );
    }
}
