"""The FMI 3.0 Co-Simulation FMUs target/fmu/fmi3/DualAxisINS.fmu and Trajectory.fmu in fmpy.

* both validate clean in fmpy and in the FMU Manipulation Toolbox (fmutool -check), carry the
  variables of the FMI 2.0 FMUs (same names, value references, units, ranges, descriptions, start
  values; Real -> Float64, Integer -> Int32) plus `time` and DualAxisINS's `fix.clock`, and the same
  binaries as the FMI 2.0 archives;
* fmpy.simulate_fmu runs both, and gives the FMI 2.0 numbers bit for bit (with and without Event
  Mode);
* the Wuhan-Kaifeng slice of tests/python/test_engines.py (Trajectory -> DualAxisINS, 2 h, TPR,
  1-s Jacobi steps) through the FMI 3.0 pair in fmpy equals the FMI 2.0 pair bit for bit;
* external fixes from Trajectory: by the fix.valid edge (every FMI 3.0 importer) and by the input
  clock fix.clock in Event Mode (fmpy's FMU3Slave; fmpy.simulate_fmu cannot drive an input clock)
  give the FMI 2.0 edge run bit for bit;
* the intermediate update (the inputs at t + h given in the callback of fmi3DoStep) gives the FMI
  2.0 run with secant input derivatives bit for bit; the tracking error of the internal truth on
  the route without input derivatives at 1, 0.5 and 0.1 s steps and with the intermediate update
  (the figures of docs/cosimulation.md, printed);
* FMU state get/set/serialize/deserialize replays bit for bit;
* error paths: a wrong instantiationToken, the refused types and functions, an illegal call (then
  Terminated, as FMI 3.0 says), nothing logged with loggingOn = false.
"""

from __future__ import annotations

import ctypes
import importlib.util
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMU2 = {"ins": ROOT / "target/fmu/DualAxisINS.fmu", "traj": ROOT / "target/fmu/Trajectory.fmu"}
FMU3 = {"ins": ROOT / "target/fmu/fmi3/DualAxisINS.fmu", "traj": ROOT / "target/fmu/fmi3/Trajectory.fmu"}
MI = {"ins": "DualAxisINS", "traj": "Trajectory"}
TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}

_spec = importlib.util.spec_from_file_location("engines", Path(__file__).with_name("test_engines.py"))
engines = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(engines)
TRUTH, COMPARE = engines.TRUTH, engines.COMPARE


@pytest.fixture(scope="module")
def fmus(fmu_path):
    for p in [*FMU2.values(), *FMU3.values()]:
        assert p.exists(), f"{p} was not built by cargo xtask fmu"
    return FMU3


# ------------------------------------------------------------------ archives and descriptions

@pytest.mark.parametrize("key", ["ins", "traj"])
def test_validate_and_fmutool_check_are_clean(fmus, key):
    assert validate_fmu(str(fmus[key])) == []
    p = subprocess.run([str(ROOT / ".venv/bin/fmutool"), "-input", str(fmus[key]), "-check"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "compliant with FMI-3.0" in p.stdout and "No semantic error" in p.stdout, p.stdout
    assert not [l for l in p.stdout.splitlines() if l.startswith(("ERROR", "WARNING"))], p.stdout


@pytest.mark.parametrize("key", ["ins", "traj"])
def test_same_variables_as_fmi2_plus_time_and_the_clock(fmus, key):
    md2, md3 = (read_model_description(str(p[key])) for p in (FMU2, FMU3))
    assert md3.fmiVersion == "3.0" and md3.coSimulation.modelIdentifier == MI[key]
    assert md3.guid != md2.guid and len(md3.guid) == 38
    v2 = {v.name: v for v in md2.modelVariables}
    v3 = {v.name: v for v in md3.modelVariables}
    extra = {"time"} | ({"fix.clock"} if key == "ins" else set())
    assert set(v3) == set(v2) | extra
    for n, a in v2.items():
        b = v3[n]
        assert b.type == TYPES[a.type], n
        for attr in ("valueReference", "unit", "min", "max", "description", "causality",
                     "variability", "initial"):
            assert getattr(a, attr) == getattr(b, attr), (n, attr, getattr(a, attr), getattr(b, attr))
        assert str(a.start) == str(b.start) or float(a.start) == float(b.start), (n, a.start, b.start)
    assert v3["time"].causality == "independent" and v3["time"].valueReference == 1000
    if key == "ins":
        clock = v3["fix.clock"]
        assert (clock.type, clock.causality, clock.valueReference) == ("Clock", "input", 16)
        assert v3["fix.latitude"].clocks == [clock] and v3["fix.longitude"].clocks == [clock]
        assert md3.coSimulation.providesIntermediateUpdate and md3.coSimulation.hasEventMode
        # (fmpy 0.3.32 does not read intermediateUpdate: the XML itself.)
        import xml.etree.ElementTree as ET
        with zipfile.ZipFile(fmus[key]) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
        upd = {e.get("name") for e in root.find("ModelVariables") if e.get("intermediateUpdate") == "true"}
        # Every continuous input: the nine truth.* and the nine local.* (truth.frame local_ned/local_enu).
        local = {"local." + a for a in ("x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz")}
        assert upd == set(TRUTH) | local, upd
    committed = (ROOT / f"modelDescription/fmi3/{MI[key]}.xml").read_text()
    assert f'instantiationToken="{md3.guid}"' in committed
    # The very binaries of the FMI 2.0 archive: fmi3's x86_64-linux is fmi2's linux64.
    with zipfile.ZipFile(FMU2[key]) as z2, zipfile.ZipFile(fmus[key]) as z3:
        assert z3.read(f"binaries/x86_64-linux/{MI[key]}.so") == z2.read(f"binaries/linux64/{MI[key]}.so")


# ------------------------------------------------------------------ fmpy.simulate_fmu

SIM_START = {"reset.method": 1, "reset.t1": 0.05, "reset.t2": 0.1, "imu.rate": 50.0, "fix.noise": 3.0}
SIM_OUT = ["error.radial", "error.phi_up", "ins.latitude", "reset.count"]


def test_simulate_fmu_runs_both_and_equals_fmi2(fmus):
    traj = simulate_fmu(str(fmus["traj"]), stop_time=600.0, output_interval=1.0,
                        start_values={"trajectory.kind": 1, "trajectory.duration": 2.0},
                        output=["truth.latitude", "truth.v_north", "fix.valid"])
    traj2 = simulate_fmu(str(FMU2["traj"]), stop_time=600.0, output_interval=1.0,
                         start_values={"trajectory.kind": 1, "trajectory.duration": 2.0},
                         output=["truth.latitude", "truth.v_north", "fix.valid"])
    assert len(traj) == 601 and np.ptp(traj["truth.latitude"]) > 1e-4, "the vehicle moves"
    for n in traj.dtype.names:
        assert np.array_equal(traj[n], traj2[n]), n
    runs = [simulate_fmu(str(p), stop_time=600.0, output_interval=10.0, start_values=SIM_START,
                         output=SIM_OUT, **kw)
            for p, kw in [(FMU2["ins"], {}), (fmus["ins"], {}), (fmus["ins"], {"use_event_mode": True})]]
    assert runs[0]["reset.count"][-1] == 2 and runs[0]["error.radial"][-1] > 0.0
    for r in runs[1:]:
        for n in SIM_OUT:
            assert np.array_equal(r[n], runs[0][n]), n


# ------------------------------------------------------------------ co-simulation loops

def open_fmu(path, key, cls):
    """(variables by name, unzip folder, unstarted slave `cls`) of one FMU."""
    md = read_model_description(str(path))
    d = extract(str(path))
    s = cls(guid=md.guid, unzipDirectory=d, modelIdentifier=MI[key], instanceName=key)
    return {v.name: v for v in md.modelVariables}, d, s


class Pair3:
    """Trajectory and DualAxisINS as FMU3Slave instances (Jacobi steps as in test_engines.py)."""

    def __init__(self, paths, ins_params, traj_params, start, event_mode=False, intermediate=False,
                 stop=None):
        self.dirs, self.md, self.s = [], {}, {}
        self.updates = 0
        self.pending = None
        for key in ("traj", "ins"):
            self.md[key], d, s = open_fmu(paths[key], key, FMU3Slave)
            self.dirs.append(d)
            kw = {}
            if key == "ins" and intermediate:
                kw = {"intermediateUpdate": self._update,
                      "requiredIntermediateVariables": [self.vr("ins", n) for n in TRUTH]}
            s.instantiate(eventModeUsed=event_mode and key == "ins", logMessage=self._log, **kw)
            s.enterInitializationMode(startTime=0.0, stopTime=stop)
            self.s[key] = s
        self.set("traj", traj_params)
        self.set("ins", {**ins_params, **start})
        for key, s in self.s.items():
            s.exitInitializationMode()
        if event_mode:
            self.s["ins"].updateDiscreteStates()
            self.s["ins"].enterStepMode()

    @staticmethod
    def _log(env, status, category, message):
        if status >= 3:
            print("FMU:", message.decode())

    def _update(self, env, t, set_requested, get_allowed, finished, can_return_early, early, early_t):
        """The intermediate update at t + h: the trajectory's outputs there."""
        self.updates += 1
        assert set_requested and not get_allowed
        if self.pending is not None:
            self.s["ins"].setFloat64([self.vr("ins", n) for n in TRUTH], self.pending)

    def vr(self, key, name):
        return self.md[key][name].valueReference

    def set(self, key, values):
        s = self.s[key]
        for n, x in values.items():
            t = self.md[key][n].type
            {"Int32": s.setInt32, "Boolean": s.setBoolean}.get(t, s.setFloat64)([self.vr(key, n)], [x])

    def get(self, key, names):
        return self.s[key].getFloat64([self.vr(key, n) for n in names])

    def close(self):
        for s in self.s.values():
            s.terminate()
            s.freeInstance()
        for d in self.dirs:
            shutil.rmtree(d, ignore_errors=True)


def start_values3(traj_params):
    """The FMI 3.0 trajectory's outputs at t = 0 (engines.start_values through FMU3Slave)."""
    vs, d, s = open_fmu(FMU3["traj"], "traj", FMU3Slave)
    try:
        s.instantiate()
        s.enterInitializationMode(startTime=0.0)
        for k, v in traj_params.items():
            (s.setInt32 if vs[k].type == "Int32" else s.setFloat64)([vs[k].valueReference], [v])
        out = dict(zip(TRUTH, s.getFloat64([vs[n].valueReference for n in TRUTH])))
        s.exitInitializationMode()
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return out


def result(p: Pair3, max_track: float) -> dict:
    ins = p.s["ins"]
    res = dict(zip(COMPARE + ["truth.tracking_error"], p.get("ins", COMPARE + ["truth.tracking_error"])))
    res["max_tracking_error"] = max_track
    res["reset.count"] = ins.getInt32([p.vr("ins", "reset.count")])[0]
    return res


def run_jacobi3(start, hours=engines.HOURS, step=engines.STEP_S, ins_params=None, traj_params=None,
                fixes=None, event_mode=False):
    """engines.run_fmpy through the FMI 3.0 pair; `fixes` = "edge" or "clock" also passes
    Trajectory's fix.* to the INS (by the fix.valid edge, or by fix.clock in Event Mode)."""
    p = Pair3(FMU3, ins_params or engines.INS_PARAMS, traj_params or engines.TRAJ_PARAMS, start,
              event_mode=event_mode or fixes == "clock", stop=hours * 3600.0)
    try:
        n = int(round(hours * 3600.0 / step))
        tv, iv = [p.vr("traj", x) for x in TRUTH], [p.vr("ins", x) for x in TRUTH]
        fix_vr = [p.vr("traj", "fix.latitude"), p.vr("traj", "fix.longitude")]
        track, max_track = [p.vr("ins", "truth.tracking_error")], 0.0
        ins, traj = p.s["ins"], p.s["traj"]
        for k in range(n):
            t = k * step
            traj.doStep(t, step)
            ins.doStep(t, step)
            ins.setFloat64(iv, traj.getFloat64(tv))
            if fixes:
                valid = traj.getBoolean([p.vr("traj", "fix.valid")])[0]
                latlon = traj.getFloat64(fix_vr)
                if fixes == "edge":
                    ins.setFloat64([10, 11], latlon)
                    ins.setBoolean([12], [valid])
                elif valid:
                    ins.enterEventMode()
                    ins.setFloat64([10, 11], latlon)
                    ins.setClock([16], [True])
                    assert ins.getClock([16]) == [True]
                    ins.updateDiscreteStates()
                    ins.enterStepMode()
            max_track = max(max_track, ins.getFloat64(track)[0])
        return result(p, max_track)
    finally:
        p.close()


class Pair2:
    """The FMI 2.0 pair as FMU2Slave instances, initialized with the same parameters."""

    def __init__(self, start, hours, ins_params, traj_params):
        self.s, self.dirs, self.vs = {}, [], {}
        for key in ("traj", "ins"):
            self.vs[key], d, s = open_fmu(FMU2[key], key, FMU2Slave)
            self.dirs.append(d)
            s.instantiate()
            s.setupExperiment(startTime=0.0, stopTime=hours * 3600.0)
            s.enterInitializationMode()
            self.s[key] = s
        for key, params in (("traj", traj_params), ("ins", {**ins_params, **start})):
            s = self.s[key]
            for k, v in params.items():
                t = self.vs[key][k].type
                {"Integer": s.setInteger, "Boolean": s.setBoolean}.get(t, s.setReal)(
                    [self.vs[key][k].valueReference], [v])
        for s in self.s.values():
            s.exitInitializationMode()
        self.tv = [self.vs["traj"][n].valueReference for n in TRUTH]
        self.iv = [self.vs["ins"][n].valueReference for n in TRUTH]

    def result(self, names):
        ins, vs = self.s["ins"], self.vs["ins"]
        res = {m: ins.getReal([vs[m].valueReference])[0] for m in names}
        res["reset.count"] = ins.getInteger([vs["reset.count"].valueReference])[0]
        return res

    def close(self):
        for s in self.s.values():
            s.terminate()
            s.freeInstance()
        for d in self.dirs:
            shutil.rmtree(d, ignore_errors=True)


def run_jacobi2_fixes(start, hours, ins_params, traj_params):
    """The FMI 2.0 pair with Trajectory's fixes passed by the fix.valid edge."""
    p = Pair2(start, hours, ins_params, traj_params)
    try:
        traj, ins = p.s["traj"], p.s["ins"]
        for k in range(int(round(hours * 3600.0))):
            traj.doStep(float(k), 1.0)
            ins.doStep(float(k), 1.0)
            ins.setReal(p.iv, traj.getReal(p.tv))
            ins.setReal([10, 11], traj.getReal([10, 11]))
            ins.setBoolean([12], traj.getBoolean([12]))
        return p.result(COMPARE)
    finally:
        p.close()


@pytest.fixture(scope="module")
def start(fmus):
    s = start_values3(engines.TRAJ_PARAMS)
    assert s == engines.start_values(FMU2["traj"]), "the same trajectory at t = 0"
    return s


def test_wuhan_kaifeng_slice_fmi3_pair_equals_fmi2_pair_bit_for_bit(fmus, start):
    r2 = engines.run_fmpy(FMU2, start)
    r3 = run_jacobi3(start)
    engines.check_run("fmpy FMI 3.0", r3)
    for m in COMPARE + ["truth.tracking_error", "max_tracking_error", "reset.count"]:
        assert r3[m] == r2[m], f"{m}: FMI 3.0 {r3[m]!r} FMI 2.0 {r2[m]!r}"
    # And with Event Mode on (the INS enters it after initialization, nothing else).
    r3e = run_jacobi3(start, event_mode=True)
    for m in COMPARE:
        assert r3e[m] == r2[m], m


FIX_HOURS = 1.0
FIX_TRAJ = {**engines.TRAJ_PARAMS, "trajectory.duration": 2.0, "gnss.t1": 0.3, "gnss.t2": 0.75}
FIX_INS = {**engines.INS_PARAMS, "reset.t1": 0.0, "reset.t2": 0.0}


def test_fixes_by_the_clock_and_by_the_edge_equal_the_fmi2_edge(fmus):
    start = start_values3(FIX_TRAJ)
    r2 = run_jacobi2_fixes(start, FIX_HOURS, FIX_INS, FIX_TRAJ)
    assert r2["reset.count"] == 2 and r2["tpr.azimuth_estimate"] != 0.0, r2
    for how in ("edge", "clock"):
        r3 = run_jacobi3(start, hours=FIX_HOURS, ins_params=FIX_INS, traj_params=FIX_TRAJ, fixes=how)
        for m in COMPARE + ["reset.count"]:
            assert r3[m] == r2[m], f"fixes by {how}: {m}: {r3[m]!r} vs {r2[m]!r}"
    # Negative control: without passing the fixes there is no reset.
    r0 = run_jacobi3(start, hours=FIX_HOURS, ins_params=FIX_INS, traj_params=FIX_TRAJ)
    assert r0["reset.count"] == 0


def test_simulate_fmu_cannot_drive_the_input_clock(fmus):
    """fmpy 0.3.32's simulate_fmu has no setter for Clock inputs (documented in docs/cosimulation.md):
    an input table with fix.clock fails; FMU3Slave.setClock (above) is the way."""
    sig = np.array([(0.0, False), (10.0, True)], dtype=[("time", np.float64), ("fix.clock", np.bool_)])
    with pytest.raises(KeyError):
        simulate_fmu(str(fmus["ins"]), stop_time=20.0, input=sig, use_event_mode=True)


# ------------------------------------------------------------------ input derivatives in FMI 3.0

def run_gauss_seidel(start, step, hours, mode):
    """Trajectory steps first, then DualAxisINS gets its inputs at t + h: "intermediate" in the
    FMI 3.0 intermediate update, "none" not at all (FMI 3.0, inputs at t only). Returns the
    outputs, the maximum and RMS tracking error and the number of updates."""
    p = Pair3(FMU3, engines.INS_PARAMS, engines.TRAJ_PARAMS, start,
              intermediate=mode == "intermediate", stop=hours * 3600.0)
    try:
        tv, iv = [p.vr("traj", x) for x in TRUTH], [p.vr("ins", x) for x in TRUTH]
        track = [p.vr("ins", "truth.tracking_error")]
        ins, traj = p.s["ins"], p.s["traj"]
        errs = []
        n = int(round(hours * 3600.0 / step))
        for k in range(n):
            t = k * step
            traj.doStep(t, step)
            nxt = traj.getFloat64(tv)
            p.pending = nxt
            ins.doStep(t, step)
            ins.setFloat64(iv, nxt)
            errs.append(ins.getFloat64(track)[0])
        res = result(p, max(errs))
        res["rms_tracking_error"] = float(np.sqrt(np.mean(np.square(errs))))
        res["updates"] = p.updates
        return res
    finally:
        p.close()


def run_gauss_seidel2_secant(start, step, hours):
    """The FMI 2.0 INS with secant derivatives (u(t + h) - u(t)) / h of the trajectory."""
    p = Pair2(start, hours, engines.INS_PARAMS, engines.TRAJ_PARAMS)
    try:
        traj, ins = p.s["traj"], p.s["ins"]
        now = np.array([start[n] for n in TRUTH])
        for k in range(int(round(hours * 3600.0 / step))):
            t = k * step
            traj.doStep(t, step)
            nxt = np.array(traj.getReal(p.tv))
            ins.setRealInputDerivatives(p.iv, [1] * 9, list((nxt - now) / step))
            ins.doStep(t, step)
            ins.setReal(p.iv, list(nxt))
            now = nxt
        return p.result(COMPARE + ["truth.tracking_error"])
    finally:
        p.close()


def test_intermediate_update_equals_fmi2_secant_derivatives_bit_for_bit(fmus, start):
    r3 = run_gauss_seidel(start, 1.0, 0.5, "intermediate")
    r2 = run_gauss_seidel2_secant(start, 1.0, 0.5)
    assert r3["updates"] == 1800
    for m in COMPARE + ["truth.tracking_error"]:
        assert r3[m] == r2[m], f"{m}: intermediate update {r3[m]!r} FMI 2.0 secant {r2[m]!r}"


def test_tracking_error_with_and_without_the_intermediate_update(fmus, start, capsys):
    """The figures of docs/cosimulation.md: the Wuhan-Kaifeng slice (2 h), maximum and RMS of
    truth.tracking_error over every communication point."""
    rows = []
    for mode in ("none", "intermediate"):
        for step in (1.0, 0.5, 0.1):
            r = run_gauss_seidel(start, step, engines.HOURS, mode)
            rows.append((mode, step, r["max_tracking_error"], r["rms_tracking_error"], r["error.radial"]))
    with capsys.disabled():
        print("\n[fmi3] Wuhan-Kaifeng 2 h, truth.tracking_error: mode, step, max [m], rms [m], final error.radial [m]")
        for row in rows:
            print("[fmi3]   %-12s %4.1f s  %.3e  %.3e  %.3f" % row)
    none = {s: (mx, rms) for m, s, mx, rms, _ in rows if m == "none"}
    upd = {s: (mx, rms) for m, s, mx, rms, _ in rows if m == "intermediate"}
    # Without derivatives: metres at 1 s, shrinking with the step (about h^2 at most).
    assert 0.1 < none[1.0][0] < engines.TRACKING_MAX_M
    assert none[0.1][0] < none[0.5][0] < none[1.0][0]
    assert none[0.1][0] < 0.05 * none[1.0][0], "about h^2"
    # With the update the internal truth lands on the inputs (to rounding in the segment).
    for s in (1.0, 0.5, 0.1):
        assert upd[s][0] < 1e-3 and upd[s][0] < 0.1 * none[s][0], (s, upd[s], none[s])


# ------------------------------------------------------------------ FMU states

def test_fmu_state_replays_bit_for_bit(fmus):
    md = read_model_description(str(fmus["ins"]))
    d = extract(str(fmus["ins"]))
    vs = {v.name: v.valueReference for v in md.modelVariables}
    out = [vs[n] for n in ("error.radial", "error.phi_up", "ins.latitude", "tpr.azimuth_estimate")]
    try:
        def instance(name):
            s = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="DualAxisINS", instanceName=name)
            s.instantiate(eventModeUsed=True)
            s.enterInitializationMode(startTime=0.0)
            s.setInt32([vs["reset.method"]], [1])
            s.setFloat64([vs["reset.t1"], vs["reset.t2"], vs["imu.rate"]], [0.03, 0.06, 50.0])
            s.exitInitializationMode()
            s.enterStepMode()
            return s

        def run(s, t0, n):
            for k in range(n):
                s.doStep(t0 + k, 1.0)
            return s.getFloat64(out)

        a = instance("a")
        run(a, 0.0, 60)
        a.enterEventMode()
        a.setFloat64([vs["fix.latitude"], vs["fix.longitude"]], [30.3948, 114.3495])
        a.setClock([16], [True])
        state = a.getFMUState()  # in Event Mode, with the clock active
        blob = a.serializeFMUState(state)
        a.updateDiscreteStates()
        a.enterStepMode()
        first = run(a, 60.0, 200)
        a.setFMUState(state)
        assert a.getClock([16]) == [True]
        a.updateDiscreteStates()
        a.enterStepMode()
        assert run(a, 60.0, 200) == first
        b = instance("b")
        b.setFMUState(b.deserializeFMUState(blob))
        b.updateDiscreteStates()
        b.enterStepMode()
        assert run(b, 60.0, 200) == first
        assert b.getInt32([vs["reset.count"]]) == [3], "two scheduled fixes and the clocked one"
        a.freeFMUState(state)
        for s in (a, b):
            s.terminate()
            s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)


# ------------------------------------------------------------------ error paths

def test_error_paths_name_the_problem(fmus):
    md = read_model_description(str(fmus["ins"]))
    d = extract(str(fmus["ins"]))
    lines = []

    def log(env, status, category, message):
        lines.append((status, category.decode(), message.decode()))

    try:
        s = FMU3Slave(guid="{not-the-token}", unzipDirectory=d, modelIdentifier="DualAxisINS",
                      instanceName="bad")
        with pytest.raises(Exception, match="Failed to instantiate"):
            s.instantiate(logMessage=log)
        assert "instantiationToken expected " + md.guid in lines[-1][2], lines
        s.freeLibrary()

        s = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="DualAxisINS", instanceName="e")
        s.instantiate(loggingOn=True, logMessage=log)
        s.setDebugLogging(False, ["logCalls"])
        lines.clear()

        def err(call, needle):
            with pytest.raises(FMICallException) as e:
                call()
            assert e.value.status == 3
            assert any(needle in m for _, c, m in lines if c == "logStatusError"), (needle, lines)
            s.reset()
            lines.clear()

        err(lambda: s.setFloat64([1000], [1.0]), "fmi3SetFloat64: time (vr 1000) is the independent variable")
        err(lambda: s.setFloat32([0], [1.0]), "value reference 0 (truth.latitude) is of type Float64 but was accessed as Float32")
        err(lambda: s.setInt32([136], [9]), "reset.method (vr 136) expected one of none = 0")
        err(lambda: s.setFloat64([0], [float("nan")]), "truth.latitude (vr 0) must be finite but was NaN")
        err(lambda: s.exitInitializationMode(), "fmi3ExitInitializationMode: Illegal call sequence: expected state InitializationMode but was Instantiated")
        err(lambda: s.enterConfigurationMode(), "fmi3EnterConfigurationMode: not supported: the FMU has no structural parameters")
        err(lambda: s.getDirectionalDerivative([200], [0], [1.0]), "not supported: providesDirectionalDerivatives = false")
        s.enterInitializationMode(startTime=0.0, stopTime=10.0)
        s.exitInitializationMode()
        err(lambda: s.enterEventMode(), "eventModeUsed expected fmi3True")
        s.enterInitializationMode(startTime=0.0, stopTime=10.0)
        s.exitInitializationMode()
        s.doStep(0.0, 5.0)
        with pytest.raises(FMICallException):
            s.doStep(5.0, 6.0)
        assert any("stopTime = 10" in m for _, _, m in lines), lines
        # After an fmi3Error the FMU is Terminated: getters still work, stepping does not.
        assert s.getFloat64([1000]) == [5.0]
        with pytest.raises(FMICallException):
            s.doStep(5.0, 1.0)
        assert "but was Terminated (after an error)" in lines[-1][2], lines
        s.reset()
        s.freeInstance()
        # loggingOn = false: the logger is never called, errors included.
        lines.clear()
        q = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="DualAxisINS", instanceName="q")
        q.instantiate(loggingOn=False, logMessage=log)
        with pytest.raises(FMICallException):
            q.setFloat64([1000], [1.0])
        q.freeInstance()
        assert lines == []
        # The other interface types are refused with a log line.
        lib = ctypes.CDLL(str(Path(d) / "binaries/x86_64-linux/DualAxisINS.so"))
        lib.fmi3InstantiateModelExchange.restype = ctypes.c_void_p
        cb = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)(log)
        assert lib.fmi3InstantiateModelExchange(b"me", md.guid.encode(), None, False, False, None, cb) is None
        assert "Model Exchange is not supported" in lines[-1][2]
    finally:
        shutil.rmtree(d, ignore_errors=True)
