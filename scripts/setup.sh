#!/usr/bin/env bash
# Install what drins needs on a fresh Debian 12 machine, in three tiers (each includes the one before):
#
#   bash scripts/setup.sh           # the main job (./run.sh): a C linker for cargo, the Python venv
#                                   # .venv with fmpy, numpy, matplotlib, tqdm (scripts/requirements.txt)
#   bash scripts/setup.sh --dev     # + the inner loop (./test.sh --quick): rustfmt, clippy, libclang-dev
#                                   # (bindgen in tests/fmu), g++, make, valgrind, zip/unzip;
#                                   # pytest, fmutool (scripts/requirements-dev.txt)
#   bash scripts/setup.sh --full    # + the whole suite (./test.sh, CI): the cross toolchains of the win64
#                                   # and darwin64 binaries (rustup targets, MinGW-w64, Wine, LLVM, zig,
#                                   # cargo-zigbuild), dask and the co-simulation engines libcosimpy,
#                                   # ecospy (scripts/requirements-full.txt)
#
# Idempotent: apt packages are installed only if missing; the venv at $REPO/.venv is (re)populated
# only when a tier's requirement files (or the interpreter) changed.
# env: PYTHON=python3 chooses the interpreter.
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$REPO/.venv"
export DEBIAN_FRONTEND=noninteractive
export PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_INPUT=1

log() { printf '[setup] %s\n' "$*"; }

case "${1:-}" in
  "") TIER=1; NAME=main ;;
  --dev) TIER=2; NAME=dev ;;
  --full) TIER=3; NAME=full ;;
  *) echo "usage: bash scripts/setup.sh [--dev | --full]" >&2; exit 2 ;;
esac
# The tier's requirement files: each includes the one before (`-r`).
REQS=("$REPO/scripts/requirements.txt" "$REPO/scripts/requirements-dev.txt" "$REPO/scripts/requirements-full.txt")
REQS=("${REQS[@]:0:$TIER}")
REQ="${REQS[$((TIER - 1))]}"
STAMP="$VENV/.drins-requirements-$NAME.sha256"

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo -n"; else SUDO=""; fi
fi

is_installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }

APT_UPDATED=0
apt_install() {
  local missing=()
  for p in "$@"; do is_installed "$p" || missing+=("$p"); done
  [ "${#missing[@]}" -eq 0 ] && return 0
  if [ "$APT_UPDATED" -eq 0 ]; then
    log "apt-get update"
    $SUDO apt-get update -qq
    APT_UPDATED=1
  fi
  log "apt-get install ${missing[*]}"
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# --- system packages -------------------------------------------------------------------------
# gcc: the linker cargo calls for the host build (cargo xtask fmu --host).
apt_install gcc ca-certificates
if [ "$TIER" -ge 2 ]; then
  # libclang-dev: bindgen in the `fmi` crate (Rust FMU importer test); valgrind: memory checks of
  # the C master; g++/make: C/C++ masters; zip/unzip: inspecting FMU archives.
  apt_install libclang-dev valgrind g++ make pkg-config zip unzip binutils
fi
log "system packages ok ($NAME)"

# --- Rust components: the style checks of test.sh --------------------------------------------
if [ "$TIER" -ge 2 ]; then
  for comp in rustfmt clippy; do
    if ! cargo "${comp/rustfmt/fmt}" --version >/dev/null 2>&1; then
      log "rustup component add $comp"
      rustup component add "$comp" || { log "error: cargo ${comp/rustfmt/fmt} is missing and rustup could not add it"; exit 1; }
    fi
  done
  log "rust components ok (rustfmt, clippy)"
fi

# --- cross toolchains for the win64 and darwin64 FMU binaries (docs/platforms.md) ------------
# gcc-mingw-w64-x86-64: linker of x86_64-pc-windows-gnu; wine64: runs the win64 DLL in the tests;
# llvm: llvm-nm / llvm-objdump inspect the PE and Mach-O binaries. zig and cargo-zigbuild (linux64
# against glibc 2.17, darwin64 universal) come from PyPI into the venv below. A toolchain that
# cannot be installed is not fatal here: `cargo xtask fmu` then skips that platform loudly.
if [ "$TIER" -ge 3 ]; then
  apt_install gcc-mingw-w64-x86-64 wine64 llvm \
    || log "WARNING: cross toolchain packages not installed: win64 will be skipped by cargo xtask fmu"
  if command -v rustup >/dev/null 2>&1; then
    for t in x86_64-pc-windows-gnu x86_64-apple-darwin aarch64-apple-darwin; do
      if ! rustup target list --installed | grep -qx "$t"; then
        log "rustup target add $t"
        rustup target add "$t" >/dev/null \
          || log "WARNING: rustup target add $t failed: cargo xtask fmu will skip that platform"
      fi
    done
  else
    log "WARNING: no rustup: cannot add the Windows/macOS Rust targets (cargo xtask fmu skips them)"
  fi
fi

# --- Python interpreter ----------------------------------------------------------------------
PYTHON="${PYTHON:-python3}"
if ! command -v "$PYTHON" >/dev/null 2>&1; then
  apt_install python3
  PYTHON=/usr/bin/python3
fi
if ! "$PYTHON" -c 'import venv, ensurepip' >/dev/null 2>&1; then
  # Debian's python3 needs python3-venv for ensurepip.
  apt_install python3-venv
  if ! "$PYTHON" -c 'import venv, ensurepip' >/dev/null 2>&1; then PYTHON=/usr/bin/python3; fi
fi
PYVER="$("$PYTHON" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
case "$PYVER" in 3.1[0-9]) ;; *) log "error: need Python >= 3.10, got $PYVER ($PYTHON)"; exit 1 ;; esac

# --- venv ------------------------------------------------------------------------------------
if [ -x "$VENV/bin/python" ] && ! "$VENV/bin/python" -c 'import sys' >/dev/null 2>&1; then
  log "broken venv at $VENV, recreating"
  rm -rf "$VENV"
fi
if [ ! -x "$VENV/bin/python" ]; then
  log "creating venv $VENV (python $PYVER)"
  "$PYTHON" -m venv "$VENV"
fi

WANT="$( { cat "${REQS[@]}" | sha256sum | cut -d' ' -f1; "$VENV/bin/python" -c 'import sys; print(sys.version)'; } | sha256sum | cut -d' ' -f1)"
if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$WANT" ]; then
  log "python packages up to date ($NAME: the stamp matches ${REQ#"$REPO"/})"
else
  log "pip install -r ${REQ#"$REPO"/}"
  "$VENV/bin/python" -m pip install -q --upgrade pip
  "$VENV/bin/python" -m pip install -q -r "$REQ"
  "$VENV/bin/python" -c 'import fmpy, fmpy.validation, numpy, matplotlib, tqdm'
  if [ "$TIER" -ge 2 ]; then
    "$VENV/bin/python" -c 'import pytest'
    "$VENV/bin/fmutool" -h >/dev/null
  fi
  if [ "$TIER" -ge 3 ]; then
    "$VENV/bin/python" -c 'import dask.distributed, libcosimpy'
    "$VENV/bin/python" -m ziglang version >/dev/null
    "$VENV/bin/cargo-zigbuild" --version >/dev/null
  fi
  echo "$WANT" > "$STAMP"
  log "python packages installed ($NAME)"
fi

# --- ecospy quirks ---------------------------------------------------------------------------
# The wheel ships its ecos/proxyfmu executables without the exec bit, and libecosc.so needs
# libtbb.so.12, which the `tbb` wheel puts in $VENV/lib (not on the loader's path): test.sh
# exports LD_LIBRARY_PATH=$VENV/lib; tests/python/test_engines.py also preloads it.
if [ "$TIER" -ge 3 ]; then
  ECOS_BIN="$("$VENV/bin/python" - <<'PY' 2>/dev/null || true
import importlib.util, pathlib
spec = importlib.util.find_spec("ecospy")
print(pathlib.Path(spec.origin).parent / "binaries" if spec else "")
PY
)"
  if [ -n "$ECOS_BIN" ] && [ -d "$ECOS_BIN" ]; then
    for b in ecos proxyfmu; do [ -f "$ECOS_BIN/$b" ] && chmod +x "$ECOS_BIN/$b"; done
    if LD_LIBRARY_PATH="$VENV/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$VENV/bin/python" -c 'import ecospy' >/dev/null 2>&1; then
      log "ecospy ok (LD_LIBRARY_PATH=$VENV/lib)"
    else
      log "warning: ecospy does not load even with LD_LIBRARY_PATH=$VENV/lib"
    fi
  fi
fi

log "done ($NAME): activate with 'source $VENV/bin/activate'"
