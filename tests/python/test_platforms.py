"""Platforms: every FMU in target/fmu/*.fmu carries linux64, win64 and darwin64 binaries, and the
C library in target/dist/ exists for the same three (docs/platforms.md).

* archive: the three ``binaries/`` folders, the documentation's "Platforms" section names exactly
  them, ``fmpy info`` lists them, fmpy validate and fmutool -check still pass;
* linux64 (executed by every other FMU test): glibc baseline — the newest GLIBC_ symbol version
  each binary needs is <= 2.17 (``objdump -T``), with a negative control on the native build;
* win64 (executed under Wine): exports and import table (system DLLs only), then the C master
  tests/fmu/c_master.c, cross-compiled with MinGW-w64, runs each FMU's DLL through a moving 1-h
  scenario and its outputs are compared with the same master and script on the linux64 binary;
* darwin64 (inspected only: no macOS here): universal dylib with x86_64 and arm64 slices, each
  exporting every fmi2* function (llvm-objdump, llvm-nm);
* the FMI 3.0 archives target/fmu/fmi3/*.fmu: the same binaries in the FMI 3.0 folders
  x86_64-linux, x86_64-windows, x86_64-darwin and aarch64-darwin (the darwin slices of the
  universal file, apart), each exporting every fmi3* function; the win64 DLL's fmi3* entry points
  run under Wine by tests/fmu/c_master3.c through the same moving 1-h scenario (no input
  derivatives: FMI 3.0 has none) agree with x86_64-linux, which gives the FMI 2.0 entry points'
  numbers bit for bit.

Toolchains come from scripts/setup.sh (mingw, wine64, llvm, zig); a missing one fails the test
with the command that installs it.
"""

from __future__ import annotations

import os
import re
import shutil
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
TARGET = ROOT / "target"
DIST = TARGET / "dist"
PLATFORMS = {"linux64": "so", "win64": "dll", "darwin64": "dylib"}

#: The 34 functions of FMI 2.0 Co-Simulation (common + CS), FMI 2.0.4 spec §2.1 and §4.2.
FMI2_CS_FUNCTIONS = set("""
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
""".split())

#: Every function of the FMI 3.0 header fmi3Functions.h (3.0.2): all are exported, the ones of
#: other interface types and capabilities refuse.
FMI3_FUNCTIONS = {"fmi3" + n for n in """
GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation
InstantiateScheduledExecution FreeInstance EnterInitializationMode ExitInitializationMode
EnterEventMode Terminate Reset GetFloat32 GetFloat64 GetInt8 GetUInt8 GetInt16 GetUInt16 GetInt32
GetUInt32 GetInt64 GetUInt64 GetBoolean GetString GetBinary GetClock SetFloat32 SetFloat64 SetInt8
SetUInt8 SetInt16 SetUInt16 SetInt32 SetUInt32 SetInt64 SetUInt64 SetBoolean SetString SetBinary
SetClock GetNumberOfVariableDependencies GetVariableDependencies GetFMUState SetFMUState
FreeFMUState SerializedFMUStateSize SerializeFMUState DeserializeFMUState
GetDirectionalDerivative GetAdjointDerivative EnterConfigurationMode ExitConfigurationMode
GetIntervalDecimal GetIntervalFraction GetShiftDecimal GetShiftFraction SetIntervalDecimal
SetIntervalFraction SetShiftDecimal SetShiftFraction EvaluateDiscreteStates UpdateDiscreteStates
EnterContinuousTimeMode CompletedIntegratorStep SetTime SetContinuousStates
GetContinuousStateDerivatives GetEventIndicators GetContinuousStates
GetNominalsOfContinuousStates GetNumberOfEventIndicators GetNumberOfContinuousStates
EnterStepMode GetOutputDerivatives DoStep ActivateModelPartition
""".split()}

#: The FMI 3.0 platform folders and where each binary comes from in the FMI 2.0 archive.
FMI3_PLATFORMS = {"x86_64-linux": ("linux64", "so"), "x86_64-windows": ("win64", "dll"),
                  "x86_64-darwin": ("darwin64", "dylib"), "aarch64-darwin": ("darwin64", "dylib")}

#: DLLs that every Windows 10+ system has (what the win64 binaries may import).
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "advapi32.dll", "bcryptprimitives.dll",
                       "msvcrt.dll", "userenv.dll", "ws2_32.dll", "bcrypt.dll", "shell32.dll",
                       "ole32.dll", "user32.dll", "secur32.dll", "crypt32.dll"}

#: Parameter overrides by name, applied to every FMU that has the variable: TPR with both fixes
#: inside the hour (INS), a moving trajectory (a vehicle FMU with `trajectory.kind`).
# trajectory.kind 2: the ship, under way from t = 0 (the land route starts with an alignment stop).
OVERRIDES = {"reset.method": 2, "reset.t1": 0.25, "reset.t2": 0.75, "trajectory.kind": 2}

#: Largest accepted relative difference, per Real output, between the win64 (Wine) and the linux64
#: run: max_t |win - linux| / max_t |linux|. The two builds differ only in libm (MinGW-w64's vs
#: glibc's sin, cos, atan2, exp, ln can differ in the last bit); such 1-ulp differences are
#: carried through one hour of navigation without chaotic growth, so anything above this bound is a
#: real platform difference (ABI, struct layout, uninitialized memory), not rounding.
MAX_REL_DIFF = 1e-8


def tool(name: str, package: str) -> str:
    for cand in (shutil.which(name), f"/usr/lib/wine/{name}"):
        if cand and os.access(cand, os.X_OK):
            return cand
    pytest.fail(f"{name} not found: run scripts/setup.sh (Debian package {package})")


@pytest.fixture(scope="module")
def fmus(fmu_path) -> list[Path]:
    """Every FMU that `cargo xtask fmu` built (the fmu_path fixture ran it)."""
    found = sorted((TARGET / "fmu").glob("*.fmu"))
    assert fmu_path in found
    return found


def model_identifier(fmu: Path) -> str:
    return read_model_description(str(fmu)).coSimulation.modelIdentifier


def extract(fmu: Path, dest: Path) -> Path:
    out = dest / fmu.stem
    with zipfile.ZipFile(fmu) as z:
        z.extractall(out)
    return out


def binary(fmu_dir: Path, mi: str, platform: str) -> Path:
    p = fmu_dir / "binaries" / platform / f"{mi}.{PLATFORMS[platform]}"
    assert p.is_file(), f"{p} missing: the FMU was built without {platform} (see the xtask log)"
    return p


def run(cmd, **kw) -> subprocess.CompletedProcess:
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    assert p.returncode == 0, f"{cmd} -> {p.returncode}\n{p.stdout[-4000:]}\n{p.stderr[-4000:]}"
    return p


def header_functions() -> set[str]:
    text = (ROOT / "capi/include/drins.h").read_text()
    return set(re.findall(r"\b(drins_\w+)\s*\(", text))


# ------------------------------------------------------------------------------------ archive

def test_every_fmu_carries_three_platforms_and_says_so(fmus):
    fmpy_exe = ROOT / ".venv/bin/fmpy"
    for fmu in fmus:
        mi = model_identifier(fmu)
        with zipfile.ZipFile(fmu) as z:
            names = set(z.namelist())
            doc = z.read("documentation/index.html").decode()
        bins = {n for n in names if n.startswith("binaries/")}
        assert bins == {f"binaries/{p}/{mi}.{e}" for p, e in PLATFORMS.items()}, (fmu, bins)
        section = doc[doc.index("<h2>Platforms</h2>"):]
        listed = re.search(r"binaries for: <b>([^<]*)</b>", section).group(1).split(", ")
        assert sorted(listed) == sorted(PLATFORMS), listed
        assert "FALLBACK" not in section, "linux64 is the native fallback build, not glibc 2.17"
        info = run([fmpy_exe, "info", fmu]).stdout
        line = next(l for l in info.splitlines() if l.strip().startswith("Platforms"))
        assert sorted(line.split(None, 1)[1].split(", ")) == sorted(PLATFORMS), line


def test_multi_platform_fmus_pass_fmpy_validate_and_fmutool_check(fmus):
    for fmu in fmus:
        assert validate_fmu(str(fmu)) == [], fmu
        p = run([ROOT / ".venv/bin/fmutool", "-input", fmu, "-check"])
        assert "compliant with FMI-2.0" in p.stdout and "No semantic error" in p.stdout, p.stdout
        assert not [l for l in p.stdout.splitlines() if l.startswith("ERROR")], p.stdout


def test_dist_has_the_c_library_for_three_platforms_and_the_header():
    for f in ["linux64/libdrins.so", "win64/drins.dll", "win64/libdrins.dll.a",
              "darwin64/libdrins.dylib", "include/drins.h", "BUILD.txt"]:
        assert (DIST / f).is_file(), f"target/dist/{f} missing (cargo xtask fmu writes it)"
    assert (DIST / "include/drins.h").read_bytes() == (ROOT / "capi/include/drins.h").read_bytes()
    # the MinGW import library names the DLL and every function of the header
    nm = run([tool("llvm-nm", "llvm"), DIST / "win64/libdrins.dll.a"]).stdout
    missing = {f for f in header_functions() if f"__imp_{f}" not in nm}
    assert not missing, missing


# ---------------------------------------------------------------------------------- linux64

def newest_glibc(lib: Path) -> tuple[int, ...]:
    out = run(["objdump", "-T", lib]).stdout
    versions = {tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", out)}
    assert versions, f"{lib}: no GLIBC_ symbol version at all (not a glibc shared object?)"
    return max(versions)


def test_linux64_binaries_need_glibc_2_17_at_most(fmus, tmp_path):
    libs = [binary(extract(f, tmp_path), model_identifier(f), "linux64") for f in fmus]
    libs.append(DIST / "linux64/libdrins.so")
    report = {lib.name: ".".join(map(str, newest_glibc(lib))) for lib in libs}
    print("newest GLIBC_ version needed:", report)
    for lib in libs:
        assert newest_glibc(lib) <= (2, 17), f"{lib} needs GLIBC_{report[lib.name]}"
    # Every packaged linux64 binary exports the 34 functions (a library built without its
    # `fmi-exports` feature loads but exports nothing), and libdrins.so every header function.
    wanted = {lib: FMI2_CS_FUNCTIONS for lib in libs[:-1]}
    wanted[libs[-1]] = header_functions()
    for lib, names in wanted.items():
        out = run(["nm", "-D", "--defined-only", lib]).stdout
        exported = {line.split()[-1] for line in out.splitlines() if line.strip()}
        assert not names - exported, f"{lib} does not export {sorted(names - exported)}"
    # Negative control: the host build of `cargo test --release` links against this machine's
    # glibc, and the same check sees its newer symbol versions.
    host = TARGET / "release/libdrins.so"
    host_glibc = tuple(int(x) for x in os.confstr("CS_GNU_LIBC_VERSION").split()[1].split("."))
    if host.is_file() and host_glibc >= (2, 34):
        assert newest_glibc(host) > (2, 17), f"{host}: the check cannot tell a native build apart"


# ---------------------------------------------------------------------------------- darwin64

def macho_archs(lib: Path) -> list[str]:
    out = run([tool("llvm-objdump", "llvm"), "--macho", "--universal-headers", lib]).stdout
    return re.findall(r"cputype CPU_TYPE_(\w+)", out)


def macho_exports(lib: Path, arch: str) -> set[str]:
    out = run([tool("llvm-nm", "llvm"), f"--arch={arch}", "-g", "--defined-only", lib]).stdout
    return {l.split()[-1].lstrip("_") for l in out.splitlines() if l.strip()}


def test_darwin64_is_universal_and_exports_every_function(fmus, tmp_path):
    """Inspected, not executed (no macOS here)."""
    libs = [(binary(extract(f, tmp_path), model_identifier(f), "darwin64"), FMI2_CS_FUNCTIONS)
            for f in fmus]
    libs.append((DIST / "darwin64/libdrins.dylib", header_functions()))
    for lib, wanted in libs:
        with open(lib, "rb") as fh:
            assert struct.unpack(">I", fh.read(4))[0] == 0xCAFEBABE, f"{lib}: not a universal binary"
        archs = macho_archs(lib)
        assert sorted(archs) == ["ARM64", "X86_64"], (lib, archs)
        for arch in ("x86_64", "arm64"):
            hdr = run([tool("llvm-objdump", "llvm"), "--macho", "--private-header",
                       f"--arch={arch}", lib]).stdout
            assert "DYLIB" in hdr, (lib, arch, hdr)
            missing = wanted - macho_exports(lib, arch)
            assert not missing, f"{lib} [{arch}] does not export {sorted(missing)}"


# ------------------------------------------------------------------------------------ win64

def pe_exports_and_imports(lib: Path) -> tuple[set[str], set[str]]:
    out = run([tool("llvm-objdump", "llvm"), "-p", lib]).stdout
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", out)}
    exports = set()
    in_exports = False
    for line in out.splitlines():
        if line.startswith("Export Table:"):
            in_exports = True
        elif in_exports and re.match(r"^\s+\d+\s+0x[0-9a-f]+\s+\w+", line):
            exports.add(line.split()[-1])
        elif in_exports and line.strip() and not line.startswith((" ", "\t")):
            in_exports = False
    return exports, imports


def test_win64_exports_every_function_and_imports_system_dlls_only(fmus, tmp_path):
    libs = [(binary(extract(f, tmp_path), model_identifier(f), "win64"), FMI2_CS_FUNCTIONS)
            for f in fmus]
    libs.append((DIST / "win64/drins.dll", header_functions()))
    for lib, wanted in libs:
        exports, imports = pe_exports_and_imports(lib)
        assert not wanted - exports, f"{lib} does not export {sorted(wanted - exports)}"
        extra = {d for d in imports
                 if d not in WINDOWS_SYSTEM_DLLS and not d.startswith("api-ms-win-")}
        assert not extra, f"{lib} imports non-system DLLs {sorted(extra)} (all: {sorted(imports)})"


def moving_inputs(md, dt_s: float, n_steps: int) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The first hour of the Wuhan-Kaifeng land vehicle (examples/models) for every continuous
    `truth.*` input the FMU has: values at the step starts and secant derivatives (the driver's
    default, examples/cosim)."""
    from models.land_vehicle import STATE_KEYS, LandVehicle

    names = {v.name for v in md.modelVariables
             if v.causality == "input" and v.variability == "continuous"}
    st = LandVehicle(duration_h=1.0, seed=1).state(np.arange(n_steps + 1) * dt_s)
    out = {}
    for k in STATE_KEYS:
        if f"truth.{k}" in names:
            x = st["heading_unwrapped" if k == "heading" else k]
            out[f"truth.{k}"] = (x[:-1], np.diff(x) / dt_s)
    return out


def bits(x: float) -> str:
    return "x%016x" % struct.unpack("<Q", struct.pack("<d", float(x)))[0]


def write_script(md, path: Path, dt_s: float, n_steps: int, derivatives: bool = True) -> list:
    """The C master's script: parameters, 1 h of moving truth inputs (with derivatives unless
    `derivatives` is false: the script of c_master3.c too), every output after every step.
    Returns the outputs (name, kind) in printed order."""
    by_name = {v.name: v for v in md.modelVariables}
    kinds = {"Real": "r", "Integer": "i", "Enumeration": "i", "Boolean": "b"}
    lines = [f"setup 0 {n_steps * dt_s!r}", "enter"]
    for name, value in OVERRIDES.items():
        v = by_name.get(name)
        if v is not None and v.causality == "parameter":
            kind = kinds[v.type]
            lines.append(f"{kind} {v.valueReference} {bits(value) if kind == 'r' else int(value)}")
    lines.append("exit")
    outputs = [v for v in md.modelVariables if v.causality == "output" and v.type in kinds]
    for v in outputs:
        lines.append(f"out {kinds[v.type]} {v.valueReference}")
    inputs = moving_inputs(md, dt_s, n_steps)
    vrs = {n: by_name[n].valueReference for n in inputs}
    for k in range(n_steps):
        if inputs:
            lines.append("r " + " ".join(f"{vrs[n]} {bits(x[k])}" for n, (x, _) in inputs.items()))
            if derivatives:
                lines.append("d " + " ".join(f"{vrs[n]} {bits(d[k])}" for n, (_, d) in inputs.items()))
        lines.append(f"step {k * dt_s!r} {dt_s!r}")
    path.write_text("\n".join(lines) + "\n")
    return [(v.name, v.type) for v in outputs]


def parse_rows(stdout: str, outputs) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    rows = [l.split()[1:] for l in stdout.splitlines() if l.startswith("= ")]
    t = np.array([float(r[0]) for r in rows])
    cols = {}
    for j, (name, ty) in enumerate(outputs, start=1):
        if ty == "Real":
            cols[name] = np.array([struct.unpack("<d", bytes.fromhex(r[j])[::-1])[0] for r in rows])
        else:
            cols[name] = np.array([int(r[j]) for r in rows])
    return t, cols


def windows_path(p: Path) -> str:
    """Wine maps the Unix root to drive Z:."""
    return "Z:" + str(p.resolve()).replace("/", "\\")


def build_masters(tmp_path: Path, name: str):
    """tests/fmu/<name>.c built for Linux and (MinGW-w64) Windows in tmp_path, with the Wine
    fixture DLL next to the .exe; returns a function running the .exe under Wine."""
    gcc_w = tool("x86_64-w64-mingw32-gcc", "gcc-mingw-w64-x86-64")
    wine = tool("wine64", "wine64")
    src = ROOT / f"tests/fmu/{name}.c"
    flags = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-O1"]
    run(["gcc", *flags, "-D_GNU_SOURCE", "-o", tmp_path / name, src, "-ldl", "-lm"])
    run([gcc_w, *flags, "-o", tmp_path / f"{name}.exe", src])
    # Test fixture only (Wine 8.0 lacks bcryptprimitives.dll); never in an FMU.
    run([gcc_w, "-O1", "-Wall", "-Wextra", "-Werror", "-shared", "-o",
         tmp_path / "bcryptprimitives.dll", ROOT / "tests/fmu/wine/bcryptprimitives.c", "-ladvapi32"])
    env = dict(os.environ, WINEPREFIX=str(TARGET / "wine-prefix"), WINEDEBUG="-all",
               WINEDLLOVERRIDES="mscoree,mshtml=")  # no Mono/Gecko installer prompts

    def wine_run(*args):
        return run([wine, windows_path(tmp_path / f"{name}.exe"), *args], env=env, timeout=600)
    return wine_run


def compare_runs(mi: str, outputs, lin: str, win: str, n_steps: int) -> tuple[int, tuple]:
    """Checks the win64 rows against the linux64 rows (Real outputs within MAX_REL_DIFF, others
    equal); returns (bit-identical outputs, (largest relative difference, its output))."""
    t_l, y_l = parse_rows(lin, outputs)
    t_w, y_w = parse_rows(win, outputs)
    assert len(t_l) == n_steps and np.array_equal(t_l, t_w)
    worst, identical = (0.0, None), 0
    for name, ty in outputs:
        a, b = y_l[name], y_w[name]
        if ty != "Real":
            assert np.array_equal(a, b), f"{mi} {name}: {ty} outputs differ"
            identical += 1
            continue
        assert np.all(np.isfinite(a)) and np.all(np.isfinite(b)), name
        if np.array_equal(a.view(np.uint64), b.view(np.uint64)):
            identical += 1
        scale = np.max(np.abs(a))
        rel = float(np.max(np.abs(a - b)) / scale) if scale > 0 else float(np.max(np.abs(b)))
        if rel > worst[0]:
            worst = (rel, name)
        assert rel <= MAX_REL_DIFF, f"{mi} {name}: win64 vs linux64 relative difference {rel:.3g}"
    return identical, worst


def test_win64_dll_under_wine_agrees_with_linux64(fmus, tmp_path, capsys):
    wine_run = build_masters(tmp_path, "c_master")

    dt_s, n_steps = 1.0, 3600
    report = []
    for fmu in fmus:
        md = read_model_description(str(fmu))
        mi = md.coSimulation.modelIdentifier
        d = extract(fmu, tmp_path)
        so, dll = binary(d, mi, "linux64"), binary(d, mi, "win64")
        # the Wine fixture never ships: the DLL folder holds the FMU's DLL only
        assert sorted(x.name for x in (d / "binaries/win64").iterdir()) == [dll.name]
        if mi == "DualAxisINS":  # the INS-specific checks and error paths, as on Linux
            out = wine_run(windows_path(dll), md.guid, "file:///" + windows_path(d / "resources")
                           .replace("\\", "/")).stdout
            assert "c_master OK" in out and "fmi2Instantiate: GUID expected" in out, out
        script = tmp_path / f"{mi}.script"
        outputs = write_script(md, script, dt_s, n_steps)
        uri_l = (d / "resources").as_uri()
        uri_w = "file:///" + windows_path(d / "resources").replace("\\", "/")
        lin = run([tmp_path / "c_master", so, md.guid, uri_l, script]).stdout
        win = wine_run(windows_path(dll), md.guid, uri_w, windows_path(script)).stdout
        assert "c_master script OK" in lin and "c_master script OK" in win, win[-2000:]
        identical, worst = compare_runs(mi, outputs, lin, win, n_steps)
        _, y_l = parse_rows(lin, outputs)
        # the scenario moves, and the INS takes both TPR fixes
        moved = {n: float(np.ptp(y_l[n])) for n in ("ins.latitude", "truth.latitude") if n in y_l}
        assert all(r > 1e-3 for r in moved.values()), moved
        if "reset.count" in y_l:
            assert y_l["reset.count"][-1] == 2, y_l["reset.count"][-1]
        report.append(f"{mi}: {len(outputs)} outputs x {n_steps} steps, {identical} bit-identical, "
                      f"largest relative difference {worst[0]:.3g} ({worst[1]}); range {moved}")
    with capsys.disabled():
        print("\n[platforms] win64 (Wine) vs linux64: " + "; ".join(report))


# ------------------------------------------------------------------------------ FMI 3.0

def fmi3_fmus() -> list[Path]:
    found = sorted((TARGET / "fmu" / "fmi3").glob("*.fmu"))
    assert [f.name for f in found] == ["DualAxisINS.fmu", "Trajectory.fmu"], found
    return found


def test_fmi3_archives_carry_the_fmi2_binaries_in_four_platform_folders(fmus, tmp_path):
    for fmu3 in fmi3_fmus():
        fmu2 = TARGET / "fmu" / fmu3.name
        mi = model_identifier(fmu3)
        with zipfile.ZipFile(fmu3) as z3, zipfile.ZipFile(fmu2) as z2:
            bins = {n for n in z3.namelist() if n.startswith("binaries/")}
            assert bins == {f"binaries/{p}/{mi}.{e}" for p, (_, e) in FMI3_PLATFORMS.items()}, bins
            doc = z3.read("documentation/index.html").decode()
            listed = re.search(r"binaries for: <b>([^<]*)</b>", doc).group(1).split(", ")
            assert sorted(listed) == sorted(FMI3_PLATFORMS), listed
            assert "FALLBACK" not in doc
            d3 = tmp_path / f"{mi}3"
            z3.extractall(d3)
            for p, (p2, e) in FMI3_PLATFORMS.items():
                b3 = z3.read(f"binaries/{p}/{mi}.{e}")
                b2 = z2.read(f"binaries/{p2}/{mi}.{e}")
                if p2 == "darwin64":
                    assert b3[:4] == bytes([0xcf, 0xfa, 0xed, 0xfe]), f"{p}: a thin Mach-O slice"
                    assert b3 in b2, f"{p}: a slice of the universal FMI 2.0 binary"
                else:
                    assert b3 == b2, f"{p}: the FMI 2.0 archive's {p2} binary"
        lib = lambda p: d3 / "binaries" / p / f"{mi}.{FMI3_PLATFORMS[p][1]}"  # noqa: E731
        out = run(["nm", "-D", "--defined-only", lib("x86_64-linux")]).stdout
        exported = {line.split()[-1] for line in out.splitlines() if line.strip()}
        assert not FMI3_FUNCTIONS - exported, sorted(FMI3_FUNCTIONS - exported)
        assert len(FMI3_FUNCTIONS) == 75
        win_exports, _ = pe_exports_and_imports(lib("x86_64-windows"))
        assert not FMI3_FUNCTIONS - win_exports, sorted(FMI3_FUNCTIONS - win_exports)
        # Thin slices, each of its architecture (Mach-O cputype: x86_64 0x01000007, arm64 0x0100000c).
        for p, cputype in (("x86_64-darwin", 0x01000007), ("aarch64-darwin", 0x0100000C)):
            with open(lib(p), "rb") as fh:
                assert struct.unpack("<I", fh.read(8)[4:])[0] == cputype, p
            o = run([tool("llvm-nm", "llvm"), "-g", "--defined-only", lib(p)]).stdout
            names = {l.split()[-1].lstrip("_") for l in o.splitlines() if l.strip()}
            assert not FMI3_FUNCTIONS - names, (p, sorted(FMI3_FUNCTIONS - names))
            hdr = run([tool("llvm-objdump", "llvm"), "--macho", "--private-header", lib(p)]).stdout
            assert "DYLIB" in hdr, (p, hdr)


def test_win64_fmi3_entry_points_under_wine_agree_with_linux64_and_fmi2(fmus, tmp_path, capsys):
    """c_master3 (FMI 3.0) runs each FMU's x86_64-windows DLL under Wine and its x86_64-linux
    library through the same 1-h script without derivatives; c_master (FMI 2.0) runs the FMI 2.0
    entry points of the same Linux library through it too: FMI 3.0 Linux = FMI 2.0 Linux bit for
    bit, FMI 3.0 Windows = FMI 3.0 Linux within MAX_REL_DIFF."""
    wine_run = build_masters(tmp_path, "c_master3")
    build_masters(tmp_path, "c_master")
    dt_s, n_steps = 1.0, 3600
    report = []
    for fmu3 in fmi3_fmus():
        md3 = read_model_description(str(fmu3))
        md2 = read_model_description(str(TARGET / "fmu" / fmu3.name))
        mi = md3.coSimulation.modelIdentifier
        d = tmp_path / f"{mi}3"
        with zipfile.ZipFile(fmu3) as z:
            z.extractall(d)
        so = d / "binaries/x86_64-linux" / f"{mi}.so"
        dll = d / "binaries/x86_64-windows" / f"{mi}.dll"
        script = tmp_path / f"{mi}3.script"
        # The FMI 2.0 description names the same variables with the same value references.
        outputs = write_script(md2, script, dt_s, n_steps, derivatives=False)
        res_l = str(d / "resources") + os.sep
        res_w = windows_path(d / "resources") + "\\"
        lin = run([tmp_path / "c_master3", so, md3.guid, res_l, script]).stdout
        win = wine_run(windows_path(dll), md3.guid, res_w, windows_path(script)).stdout
        assert "c_master3 script OK" in lin and "c_master3 script OK" in win, win[-2000:]
        d2 = extract(TARGET / "fmu" / fmu3.name, tmp_path)
        two = run([tmp_path / "c_master", binary(d2, mi, "linux64"), md2.guid,
                   (d2 / "resources").as_uri(), script]).stdout
        rows = lambda text: [l for l in text.splitlines() if l.startswith("= ")]  # noqa: E731
        assert rows(lin) == rows(two), f"{mi}: FMI 3.0 and FMI 2.0 entry points differ"
        identical, worst = compare_runs(mi, outputs, lin, win, n_steps)
        _, y_l = parse_rows(lin, outputs)
        if "reset.count" in y_l:
            assert y_l["reset.count"][-1] == 2, y_l["reset.count"][-1]
        report.append(f"{mi}: {len(outputs)} outputs x {n_steps} steps, FMI 3.0 = FMI 2.0 on Linux "
                      f"bit for bit, win64 {identical} bit-identical, largest relative difference "
                      f"{worst[0]:.3g} ({worst[1]})")
    with capsys.disabled():
        print("\n[platforms] FMI 3.0 win64 (Wine) vs x86_64-linux: " + "; ".join(report))
