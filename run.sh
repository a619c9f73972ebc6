#!/usr/bin/env bash
# drins main job: the Wuhan -> Kaifeng field test (Zheng et al. 2015 §5, Figs 10-14) co-simulated
# through fmpy against DualAxisINS.fmu, TPR vs conventional reset.
#
#   ./run.sh                 # full 133-h run (a few minutes; see examples/wuhan_kaifeng/README.md)
#   ./run.sh --hours 12      # shortened run, fixes moved proportionally
#   ./run.sh --quick         # 2-h smoke run
#   ./run.sh --out /tmp/wk   # any option of examples/wuhan_kaifeng/run.py passes through
#
# On a fresh Debian 12 machine it installs what the main job needs (a C linker, the Python venv in
# .venv with fmpy: bash scripts/setup.sh) and builds both FMUs for this machine only (cargo xtask fmu
# --host: one native cargo build, no cross toolchain; needs a Rust toolchain, e.g. from rustup).
# The three-platform archives are the test suite's and the release's: cargo xtask fmu, ./test.sh.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$REPO"

echo "[run] setup (C linker + Python venv: bash scripts/setup.sh)"
bash scripts/setup.sh
if ! command -v cargo >/dev/null 2>&1; then
  [ -f "$HOME/.cargo/env" ] && . "$HOME/.cargo/env"
fi
if ! command -v cargo >/dev/null 2>&1; then
  echo "[run] error: cargo not found; install a Rust toolchain (rustup) first" >&2
  exit 1
fi
echo "[run] building the FMUs for this machine (cargo xtask fmu --host)"
cargo xtask fmu --host
echo "[run] co-simulation: .venv/bin/python examples/wuhan_kaifeng/run.py $*"

OUT="$REPO/examples/wuhan_kaifeng/out"
prev=""
for a in "$@"; do
  case "$a" in --out=*) OUT="${a#--out=}" ;; esac
  [ "$prev" = "--out" ] && OUT="$a"
  prev="$a"
done
.venv/bin/python examples/wuhan_kaifeng/run.py "$@"
echo
echo "[run] plots (Figs 10-14 analogues), CSVs and summary.md are in: $OUT"
ls -1 "$OUT" 2>/dev/null | sed 's/^/    /'
