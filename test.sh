#!/usr/bin/env bash
# The drins test suite, on a fresh machine or an old one:
#
#   ./test.sh           the whole suite (what CI runs): installs everything (bash scripts/setup.sh
#                       --full), cargo fmt --check, the FMUs for linux64, win64 and darwin64 and the
#                       SSP packages (cargo xtask ssp), clippy, every Rust test (core, C API, FMUs,
#                       the `fmi`-crate importer), every Python test file (fmpy gates, examples,
#                       campaigns, co-simulation engines, platforms)
#   ./test.sh --quick   the inner loop: the same without cross builds and without the slow files:
#                       bash scripts/setup.sh --dev, fmt, the FMUs for this machine only (cargo
#                       xtask fmu --host), clippy, every Rust test, and the Python files but
#                       $SLOW (engines and SSP, the local frames and the DP vessel in libcosim,
#                       dask campaigns, the three platforms)
#
# The committed generated files (modelDescription/*.xml, fmu/README.md's table, capi/include/drins.h)
# are compared by their Rust tests, which fail when one is stale and name `cargo xtask generate`.
set -euo pipefail
cd "$(dirname "$0")"
SLOW="tests/python/test_engines.py tests/python/test_frames.py tests/python/test_dp_vessel.py tests/python/test_campaigns.py tests/python/test_platforms.py"
case "${1:-}" in
  "") QUICK=0 ;;
  --quick) QUICK=1 ;;
  *) echo "usage: ./test.sh [--quick]" >&2; exit 2 ;;
esac
if [ "$QUICK" -eq 1 ]; then bash scripts/setup.sh --dev; else bash scripts/setup.sh --full; fi
echo "[test] cargo fmt --all -- --check"
cargo fmt --all -- --check
if [ "$QUICK" -eq 1 ]; then
  echo "[test] building the FMUs for this machine (cargo xtask fmu --host)"
  cargo xtask fmu --host
else
  echo "[test] building the FMUs for linux64, win64, darwin64, target/dist and the SSP packages (cargo xtask ssp)"
  # `cargo xtask ssp` runs `cargo xtask fmu` first, then packs target/ssp/*.ssp from those FMUs.
  cargo xtask ssp
fi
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
  if [ "$QUICK" -eq 1 ] && [[ " $SLOW " == *" $f "* ]]; then
    echo "[test] skipped by --quick: $f"
    continue
  fi
  echo "[test] pytest $f"
  .venv/bin/python -m pytest "$f" -q -p no:cacheprovider || status=1
done
exit $status
