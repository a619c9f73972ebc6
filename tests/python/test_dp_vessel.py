"""examples/dp_vessel, short: DPVessel.fmu (pythonfmu, built here from examples/dp_vessel/vessel.py)
connected to DualAxisINS.fmu with no adapter (north/east/yaw -> local.x/local.y/local.yaw,
truth.frame = local_ned, truth.derive_velocity), the DP controller fed the true position or the
INS's nav.x/nav.y/nav.yaw. 300 s simulated at 25 Hz (the station-keeping phase), in libcosim
through the OspSystemStructure.xml and in fmpy as a Jacobi master at the same step.

Needs the linux64 DualAxisINS.fmu (``cargo xtask fmu``), pythonfmu and libcosimpy
(LD_LIBRARY_PATH=<venv>/lib as the other engine tests).

The fmpy runs come first in the one fixture: a process that ran the pythonfmu FMU in libcosim and
then loads it again in fmpy aborts at exit (glibc "corrupted double-linked list"); the other order
exits cleanly.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "dp_vessel"))

import dp  # noqa: E402

pytest.importorskip("pythonfmu")

SECONDS = 300.0
# True feedback: |low-frequency position - set point| once the integral action has taken the
# mean load (it ramps in over the first 30 s; without the integral the offset stays at 1.8 m).
SETTLED_S = 240.0
HOLD_BOUND_M = 0.3
TRANSIENT_BOUND_M = 2.0
NS = "{http://opensimulationplatform.com/MSMI/OSPSystemStructure}"
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
SSP_DIR = ROOT / "target" / "ssp"


@pytest.fixture(scope="module")
def system(fmu_path, tmp_path_factory):
    base = tmp_path_factory.mktemp("dp_vessel")
    vessel = dp.build_vessel(base / "build")
    runs = {}
    for fb in ("true", "nav"):
        runs["fmpy", fb] = dp.run_fmpy(fb, SECONDS, vessel_fmu=vessel, ins_fmu=fmu_path)
    osps = {}
    for fb in ("true", "nav"):
        osps[fb] = dp.write_osp(base / f"osp_{fb}", fb, vessel_fmu=vessel, ins_fmu=fmu_path)
        runs["libcosim", fb] = dp.run_libcosim(osps[fb].parent, SECONDS)
    # the OSP form of target/ssp/DPVessel.ssp (cargo xtask ssp)
    if os.environ.get("DRINS_SKIP_XTASK") != "1":
        subprocess.run(["cargo", "xtask", "ssp"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    assert (SSP_DIR / "DPVessel.ssp").exists(), "DPVessel.ssp was not built by cargo xtask ssp"
    runs["ssp", "nav"] = dp.run_libcosim(SSP_DIR / "DPVessel", SECONDS)
    return runs, osps, vessel


def test_vessel_fmu_validates(system):
    from fmpy.validation import validate_fmu
    problems = validate_fmu(str(system[2]))
    assert problems == [], problems


def test_osp_connects_the_vessel_to_the_ins_with_no_adapter(system):
    osps = system[1]
    for fb, path in osps.items():
        root = ET.parse(path).getroot()
        sims = {s.get("name"): s.get("source") for s in root.iter(NS + "Simulator")}
        assert set(sims) == {"vessel", "ins"}, sims
        assert sims["vessel"].endswith("DPVessel.fmu") and sims["ins"].endswith("DualAxisINS.fmu")
        links = {(a.get("simulator"), a.get("name"), b.get("simulator"), b.get("name"))
                 for a, b in (list(c) for c in root.iter(NS + "VariableConnection"))}
        truth = {("vessel", "north", "ins", "local.x"), ("vessel", "east", "ins", "local.y"),
                 ("vessel", "yaw", "ins", "local.yaw")}
        src = "vessel" if fb == "true" else "ins"
        names = ("north", "east", "yaw") if fb == "true" else ("nav.x", "nav.y", "nav.yaw")
        feedback = {(src, n, "vessel", m) for n, m in zip(names, dp.MEASURED)}
        assert links == truth | feedback, links
        init = {i.get("variable"): list(i)[0].get("value") for i in root.iter(NS + "InitialValue")}
        assert init["truth.frame"] == "1" and init["truth.derive_velocity"] == "true", init


@pytest.mark.parametrize("engine", ["libcosim", "fmpy"])
def test_true_feedback_holds_station(system, engine):
    r = system[0][engine, "true"]
    err = dp.station_error(r)
    settled = [e for t, e in zip(r["time"], err) if t >= SETTLED_S]
    print(f"{engine}: max station error {max(err):.3f} m, after {SETTLED_S:g} s "
          f"{max(settled):.3f} m")
    assert max(err) < TRANSIENT_BOUND_M, max(err)
    assert max(settled) < HOLD_BOUND_M, max(settled)
    # the wave motion is there (the outputs are not the low-frequency position)
    wave = max(abs(a - b) for a, b in zip(r["vessel.north"], r["vessel.lf.north"]))
    assert wave > 0.2, wave
    assert max(r["ins.truth.tracking_error"]) < 0.01


@pytest.mark.parametrize("engine", ["libcosim", "fmpy"])
def test_nav_in_the_loop_is_off_by_the_ins_error(system, engine):
    true, nav = system[0][engine, "true"], system[0][engine, "nav"]
    en, ee = nav["ins.error.north"][-1], nav["ins.error.east"][-1]
    dn = nav["vessel.lf.north"][-1] - true["vessel.lf.north"][-1]
    de = nav["vessel.lf.east"][-1] - true["vessel.lf.east"][-1]
    err = math.hypot(en, ee)
    print(f"{engine}: INS error ({en:.2f}, {ee:.2f}) m, nav run - true run ({dn:.2f}, {de:.2f}) m")
    assert err > 5.0, "the INS error is too small for the comparison to mean anything"
    # The controller holds nav = true + error at the set point: the vessel sits at -error,
    # within the controller's lag behind a growing error.
    assert math.hypot(dn + en, de + ee) < 0.1 * err + 0.5, (dn, de, en, ee)
    # and nav.* is the true position plus the INS error
    n = nav["ins.nav.x"][-1] - nav["vessel.north"][-1]
    assert abs(n - en) < 0.1 * abs(en) + 0.5, (n, en)


def test_libcosim_and_fmpy_give_the_same_runs(system):
    runs = system[0]
    for fb in ("true", "nav"):
        a, b = runs["libcosim", fb], runs["fmpy", fb]
        assert a["time"] == b["time"]
        for k in ("vessel.north", "vessel.east", "vessel.yaw", "ins.nav.x", "ins.nav.y",
                  "ins.error.radial"):
            d = max(abs(x - y) for x, y in zip(a[k], b[k]))
            assert d < 1e-6, f"{fb} {k}: libcosim and fmpy differ by {d}"


def test_ssp_package_is_the_nav_in_the_loop_system(system):
    runs = system[0]
    with zipfile.ZipFile(SSP_DIR / "DPVessel.ssp") as z:
        names = set(z.namelist())
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    assert {"resources/DPVessel.fmu", "resources/DualAxisINS.fmu"} <= names, names
    comps = {c.get("name"): c for c in root.iter(SSD + "Component")}
    assert set(comps) == {"vessel", "ins"}
    links = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
              c.get("endConnector")) for c in root.iter(SSD + "Connection")}
    assert links == {("vessel", o, "ins", i) for o, i in dp.TRUTH_LINKS} | {
        ("ins", v, "vessel", m) for (_, v), m in zip(dp.FEEDBACK["nav"], dp.MEASURED)}, links
    parse = {"Real": float, "Integer": int, "Boolean": lambda x: x == "true"}
    params = {p.get("name"): parse[v.tag.removeprefix(SSV)](v.get("value"))
              for p in comps["ins"].iter(SSV + "Parameter") for v in p}
    assert params == dp.INS_PARAMS, (params, dp.INS_PARAMS)
    # its OSP form runs in libcosim to the same result as examples/dp_vessel/dp.py's OSP file
    a, b = runs["ssp", "nav"], runs["libcosim", "nav"]
    for k in ("vessel.north", "vessel.east", "ins.nav.x", "ins.error.radial"):
        assert a[k] == b[k], f"{k}: the package and dp.py's system differ"
