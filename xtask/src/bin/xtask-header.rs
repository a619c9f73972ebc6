//! Prints `capi/include/drins.h` as cbindgen generates it. `cargo xtask generate` runs this
//! binary (`--features header`) and writes its output; it is separate so that cbindgen is
//! compiled only when the header is generated.

use std::path::Path;
use std::process::ExitCode;

#[path = "../header.rs"]
mod header;

fn main() -> ExitCode {
    let capi = Path::new(env!("CARGO_MANIFEST_DIR")).join("../capi");
    match header::generate(&capi) {
        Ok(h) => {
            print!("{h}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("xtask-header: {e}");
            ExitCode::FAILURE
        }
    }
}
