#!/usr/bin/env bash
# The whole drins test suite, on a fresh machine or an old one:
#   ./test.sh
# Installs what is missing (apt packages, the Python venv), builds the FMU,
# runs the Rust tests (core, C API, FMU, the `fmi`-crate importer) and the
# Python tests (fmpy gates, examples).
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
echo "[test] building the FMUs for linux64, win64, darwin64 and target/dist (cargo xtask fmu)"
cargo xtask fmu
# Built once above: the Rust import tests and the pytest fixtures use these archives as they are.
export DRINS_SKIP_XTASK=1
echo "[test] cargo test --release --workspace"
cargo test --release --workspace
# One process per file: fmpy 0.3.32 keeps a process-wide logger trampoline, and a
# file that instantiates FMUs with a Python logger followed by one that frees it
# can crash the interpreter; separate processes keep the files independent.
status=0
for f in tests/python/test_*.py; do
  echo "[test] pytest $f"
  .venv/bin/python -m pytest "$f" -q -p no:cacheprovider || status=1
done
exit $status
