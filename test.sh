#!/usr/bin/env bash
# The whole drins test suite, on a fresh machine or an old one:
#   ./test.sh
# Installs what is missing (apt packages, the Python venv), builds the FMU,
# runs the Rust tests (core, C API, FMU, the `fmi`-crate importer) and the
# Python tests (fmpy gates, examples).
set -euo pipefail
cd "$(dirname "$0")"
bash scripts/setup.sh
echo "[test] building the FMU (cargo xtask fmu)"
cargo xtask fmu
echo "[test] cargo test --release --workspace"
cargo test --release --workspace
echo "[test] pytest tests/python"
.venv/bin/python -m pytest tests/python -q -p no:cacheprovider
