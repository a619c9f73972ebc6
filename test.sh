#!/usr/bin/env bash
# The whole drins test suite, on a fresh machine or an old one:
#   ./test.sh
# Installs what is missing (apt packages, the Python venv), builds the FMU,
# runs the Rust tests (core, C API, FMU, the `fmi`-crate importer) and the
# Python tests (fmpy gates, examples).
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
echo "[test] cargo fmt --all -- --check"
cargo fmt --all -- --check
echo "[test] building the FMUs for linux64, win64, darwin64, target/dist and the SSP packages (cargo xtask ssp)"
# `cargo xtask ssp` runs `cargo xtask fmu` first, then packs target/ssp/*.ssp from those FMUs.
cargo xtask ssp
# The committed generated files (modelDescription/*.xml, fmu/README.md's table, capi/include/drins.h)
# are compared by their Rust tests below, which fail when one is stale and name `cargo xtask generate`.
echo "[test] cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
# Built once above: the Rust import tests and the pytest fixtures use these archives as they are.
export DRINS_SKIP_XTASK=1
echo "[test] cargo test --release --workspace"
cargo test --release --workspace
# One process per file: fmpy 0.3.32 keeps a process-wide logger trampoline, and a
# file that instantiates FMUs with a Python logger followed by one that frees it
# can crash the interpreter; separate processes keep the files independent.
# ecospy's libecosc.so needs libtbb.so.12 from the `tbb` wheel in .venv/lib.
export LD_LIBRARY_PATH="$PWD/.venv/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
status=0
for f in tests/python/test_*.py; do
  echo "[test] pytest $f"
  .venv/bin/python -m pytest "$f" -q -p no:cacheprovider || status=1
done
exit $status
