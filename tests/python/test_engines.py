"""Trajectory.fmu -> DualAxisINS.fmu in real co-simulation engines (offline gate 7 of docs/fmu-contract.md).

The Wuhan-Kaifeng system shortened to 2 h (trajectory.duration = 2), TPR chosen *through the
engine* as the Integer parameter reset.method = 2, scheduled fixes at 0.5 h and 0.9 h, the main
job's sensors (Table 1 after calibration, 16-position rotation, damping 0.707) at a modest 50 Hz
IMU rate, communication step 1 s:

* libcosimpy (DNV Open Simulation Platform) through its API,
* ecospy (ecos) through its API,
* the project's fmpy FMU2Slave loop over both FMUs.

Every engine steps both FMUs from t to t + 1 s and then passes the trajectory's outputs at t + 1 s
to the INS inputs (a Jacobi step), so the INS sees the same inputs at the same communication
points everywhere: the results must be bit-identical, and are compared as such. The INS truth
inputs start at the trajectory's outputs at t = 0 (start values), so a master that initializes
before connecting starts right too.

ecospy needs libtbb (PyPI `tbb`, in <venv>/lib) and the exec bit on its bundled binaries;
scripts/setup.sh does both; here libtbb is preloaded with RTLD_GLOBAL so the test also runs
without LD_LIBRARY_PATH.
"""

from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
TRAJ_FMU = ROOT / "target" / "fmu" / "Trajectory.fmu"

STEP_S = 1.0
HOURS = 2.0
T1_H, T2_H = 0.5, 0.9
TRUTH = ["truth.latitude", "truth.longitude", "truth.height", "truth.v_east", "truth.v_north",
         "truth.v_up", "truth.roll", "truth.pitch", "truth.heading"]
TRAJ_PARAMS = {"trajectory.kind": 1, "trajectory.duration": HOURS, "trajectory.seed": 1}
INS_PARAMS = {"gyro.scale_factor_sigma": 0.0, "gyro.misalignment_sigma": 0.0,
              "accel.scale_factor_sigma": 0.0, "accel.misalignment_sigma": 0.0,
              "turntable.scheme": 2, "damping.enabled": True, "damping.ratio": 0.707,
              "reset.method": 2, "reset.t1": T1_H, "reset.t2": T2_H, "fix.noise": 3.0,
              "seed": 1, "imu.rate": 50.0}
COMPARE = ["error.radial", "error.phi_up", "tpr.azimuth_estimate"]
# Land vehicle, 1 s steps, no input derivatives: the INS extrapolates position along the input
# velocity and holds velocity and attitude, so its internal truth misses the next input by about
# a*h^2/2 with a <= 0.8 m/s^2 (plus the turn and swing terms): well under 2 m.
TRACKING_MAX_M = 2.0


@pytest.fixture(scope="module")
def fmus(fmu_path):
    assert TRAJ_FMU.exists(), f"{TRAJ_FMU} was not built by cargo xtask fmu"
    return {"traj": TRAJ_FMU, "ins": fmu_path}


def typed(md):
    return {v.name: v for v in md.modelVariables}


def start_values(traj_path):
    """The trajectory's outputs at t = 0 for the parameters above (read in initialization mode)."""
    md = read_model_description(str(traj_path))
    vs = typed(md)
    d = extract(str(traj_path))
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="Trajectory", instanceName="t0")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        for k, v in TRAJ_PARAMS.items():
            setter = s.setInteger if vs[k].type == "Integer" else s.setReal
            setter([vs[k].valueReference], [v])
        out = dict(zip(TRUTH, s.getReal([vs[n].valueReference for n in TRUTH])))
        s.exitInitializationMode()
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return out


def check_run(name, res):
    assert res["reset.count"] == 2, f"{name}: reset.count {res['reset.count']}"
    assert res["truth.tracking_error"] < TRACKING_MAX_M, f"{name}: {res['truth.tracking_error']}"
    assert res["tpr.azimuth_estimate"] != 0.0, name
    assert 0.0 < res["error.radial"] < 2000.0, f"{name}: {res}"


# ------------------------------------------------------------------ fmpy FMU2Slave over both FMUs

def run_fmpy(paths, start):
    slaves, dirs, vars_ = {}, [], {}
    try:
        for key, mid in (("traj", "Trajectory"), ("ins", "DualAxisINS")):
            md = read_model_description(str(paths[key]))
            d = extract(str(paths[key]))
            dirs.append(d)
            vars_[key] = typed(md)
            s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=mid, instanceName=key)
            s.instantiate()
            s.setupExperiment(startTime=0.0, stopTime=HOURS * 3600.0)
            s.enterInitializationMode()
            slaves[key] = s

        def set_params(key, params):
            s, vs = slaves[key], vars_[key]
            for k, v in params.items():
                vr = [vs[k].valueReference]
                {"Integer": s.setInteger, "Boolean": s.setBoolean}.get(vs[k].type, s.setReal)(vr, [v])

        set_params("traj", TRAJ_PARAMS)
        set_params("ins", {**INS_PARAMS, **start})
        for s in slaves.values():
            s.exitInitializationMode()
        tv = [vars_["traj"][n].valueReference for n in TRUTH]
        iv = [vars_["ins"][n].valueReference for n in TRUTH]
        n = int(round(HOURS * 3600.0 / STEP_S))
        ins, vs = slaves["ins"], vars_["ins"]
        track = [vs["truth.tracking_error"].valueReference]
        max_track = 0.0
        for k in range(n):
            t = k * STEP_S
            slaves["traj"].doStep(t, STEP_S)
            slaves["ins"].doStep(t, STEP_S)
            slaves["ins"].setReal(iv, slaves["traj"].getReal(tv))
            max_track = max(max_track, ins.getReal(track)[0])
        res = {m: ins.getReal([vs[m].valueReference])[0]
               for m in COMPARE + ["truth.tracking_error"]}
        res["max_tracking_error"] = max_track
        res["reset.count"] = ins.getInteger([vs["reset.count"].valueReference])[0]
        for s in slaves.values():
            s.terminate()
            s.freeInstance()
    finally:
        for d in dirs:
            shutil.rmtree(d, ignore_errors=True)
    return res


# ------------------------------------------------------------------ libcosim (libcosimpy)

def run_libcosim(paths, start):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=int(STEP_S * 1e9))
    idx = {k: ex.add_local_slave(CosimLocalSlave(fmu_path=str(p), instance_name=k))
           for k, p in paths.items()}
    vr = {k: {v.name.decode(): v for v in ex.slave_variables(i)} for k, i in idx.items()}
    # All 88 INS variables are visible now that there is no Enumeration.
    assert "reset.method" in vr["ins"] and "turntable.scheme" in vr["ins"]
    assert "trajectory.kind" in vr["traj"]

    def init(key, params):
        for k, v in params.items():
            var = vr[key][k]
            if isinstance(v, bool):
                ok = ex.boolean_initial_value(idx[key], var.reference, v)
            elif isinstance(v, int):
                ok = ex.integer_initial_value(idx[key], var.reference, v)
            else:
                ok = ex.real_initial_value(idx[key], var.reference, float(v))
            assert ok, f"libcosim: initial value {key}.{k} = {v} refused"

    init("traj", TRAJ_PARAMS)
    init("ins", {**INS_PARAMS, **start})
    for n in TRUTH:
        ex.connect_real_variables(idx["traj"], vr["traj"][n].reference, idx["ins"], vr["ins"][n].reference)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(HOURS * 3600 * 1e9)), "libcosim simulate_until failed"
    ins = idx["ins"]
    res = {m: obs.last_real_values(ins, [vr["ins"][m].reference])[0]
           for m in COMPARE + ["truth.tracking_error"]}
    res["reset.count"] = obs.last_integer_values(ins, [vr["ins"]["reset.count"].reference])[0]
    return res


# ------------------------------------------------------------------ ecos (ecospy)

def load_ecospy():
    venv_lib = Path(sys.prefix) / "lib"
    for lib in sorted(venv_lib.glob("libtbb.so.*")):
        ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)
        break
    import ecospy
    bins = Path(ecospy.__file__).parent / "binaries"
    for b in ("proxyfmu", "ecos"):
        p = bins / b
        if p.exists() and not os.access(p, os.X_OK):
            pytest.fail(f"{p} is not executable: run scripts/setup.sh (chmod +x)")
    return ecospy


def ecos_structure(paths, ins_params):
    """The pair in ecos: both models, the nine truth connections, the parameter set "initial"."""
    from ecospy import EcosSimulationStructure

    ss = EcosSimulationStructure()
    ss.add_model("traj", str(paths["traj"]))
    ss.add_model("ins", str(paths["ins"]))
    for n in TRUTH:
        ss.make_real_connection(f"traj::{n}", f"ins::{n}")
    params = {f"traj::{k}": v for k, v in TRAJ_PARAMS.items()}
    params.update({f"ins::{k}": v for k, v in ins_params.items()})
    ss.add_parameter_set("initial", params)
    return ss


def run_ecos(paths, start):
    ecospy = load_ecospy()
    from ecospy import EcosSimulation

    ss = ecos_structure(paths, {**INS_PARAMS, **start})
    with EcosSimulation(structure=ss, step_size=STEP_S) as sim:
        sim.init(parameter_set="initial")
        # Through the engine: the Integer parameters are there and hold the value we set.
        assert sim.get_integer("ins::reset.method") == 2
        assert sim.get_integer("traj::trajectory.kind") == 1
        # ecospy 0.7.2: step_until(T) stops one step short (at T - h); step(n) counts exactly.
        sim.step(int(round(HOURS * 3600.0 / STEP_S)))
        assert sim.get_time() == HOURS * 3600.0, sim.get_time()
        res = {m: sim.get_real(f"ins::{m}") for m in COMPARE + ["truth.tracking_error"]}
        res["reset.count"] = sim.get_integer("ins::reset.count")
        sim.terminate()
    del ecospy
    return res


# ------------------------------------------------------------------ the tests

@pytest.fixture(scope="module")
def start(fmus):
    s = start_values(fmus["traj"])
    assert abs(s["truth.latitude"] - 30.3947) < 1e-9 and abs(s["truth.longitude"] - 114.3494) < 1e-9
    return s


@pytest.fixture(scope="module")
def fmpy_result(fmus, start):
    return run_fmpy(fmus, start)


def test_fmpy_both_fmus(fmpy_result):
    check_run("fmpy", fmpy_result)
    # Over the whole run (the vehicle drives, turns and stops), not only at the end.
    assert 0.0 < fmpy_result["max_tracking_error"] < TRACKING_MAX_M, fmpy_result


def test_libcosim_api_matches_fmpy_bit_for_bit(fmus, start, fmpy_result):
    r = run_libcosim(fmus, start)
    check_run("libcosim", r)
    for m in COMPARE:
        assert r[m] == fmpy_result[m], f"{m}: libcosim {r[m]!r} fmpy {fmpy_result[m]!r}"


def test_ecos_api_matches_fmpy_bit_for_bit(fmus, start, fmpy_result):
    r = run_ecos(fmus, start)
    check_run("ecos", r)
    for m in COMPARE:
        assert r[m] == fmpy_result[m], f"{m}: ecos {r[m]!r} fmpy {fmpy_result[m]!r}"


def test_tpr_through_the_engine_differs_from_no_reset(fmus, start, fmpy_result):
    """Negative control: the same system with reset.method = 0 makes no reset and no estimate."""
    saved = INS_PARAMS["reset.method"]
    INS_PARAMS["reset.method"] = 0
    try:
        r = run_libcosim(fmus, start)
    finally:
        INS_PARAMS["reset.method"] = saved
    assert r["reset.count"] == 0 and r["tpr.azimuth_estimate"] == 0.0
    assert r["error.radial"] != fmpy_result["error.radial"]


def test_ecos_run_with_a_refused_parameter_shows_status_2_and_the_message(fmus, start):
    """ecos ignores the FMU's errors (init and step return normally, the outputs read 0.0 or stale,
    the message only at its debug log level); the FMU's `status` and `status.message` outputs are
    what its user sees: 2 and the refusal, naming the parameter and the value. The trajectory,
    whose parameters were accepted, reads 0 and an empty message."""
    ecospy = load_ecospy()
    from ecospy import EcosSimulation

    ss = ecos_structure(fmus, {**INS_PARAMS, **start, "imu.rate": -5.0})
    with EcosSimulation(structure=ss, step_size=STEP_S) as sim:
        sim.init(parameter_set="initial")
        sim.step(10)
        status, message = sim.get_integer("ins::status"), sim.get_string("ins::status.message")
        traj = sim.get_integer("traj::status"), sim.get_string("traj::status.message")
        sim.terminate()
    del ecospy
    assert status == 2, (status, message)
    assert "imu.rate" in message and "-5" in message, message
    assert traj == (0, ""), traj


def run_libcosim_osp_steps(paths, start, tmp_path, traj_step_s, seconds):
    """The API system as an OSP configuration (libcosim's way to give an FMU its own step): the INS
    at 0.5 s, the trajectory at `traj_step_s`; the INS status and message after `seconds`."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    def values(params):
        out = []
        for k, v in params.items():
            kind = "Boolean" if isinstance(v, bool) else "Integer" if isinstance(v, int) else "Real"
            val = str(v).lower() if kind == "Boolean" else repr(v)
            out.append(f'<InitialValue variable="{k}"><{kind} value="{val}"/></InitialValue>')
        return "".join(out)

    links = "".join(f'<VariableConnection><Variable simulator="traj" name="{n}"/>'
                    f'<Variable simulator="ins" name="{n}"/></VariableConnection>' for n in TRUTH)
    (tmp_path / "OspSystemStructure.xml").write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">'
        "<StartTime>0.0</StartTime><BaseStepSize>0.5</BaseStepSize><Algorithm>fixedStep</Algorithm><Simulators>"
        f'<Simulator name="traj" source="{paths["traj"]}" stepSize="{traj_step_s}">'
        f"<InitialValues>{values(TRAJ_PARAMS)}</InitialValues></Simulator>"
        f'<Simulator name="ins" source="{paths["ins"]}" stepSize="0.5">'
        f"<InitialValues>{values({**INS_PARAMS, **start})}</InitialValues></Simulator>"
        f"</Simulators><Connections>{links}</Connections></OspSystemStructure>\n")
    ex = CosimExecution.from_osp_config_file(osp_path=str(tmp_path))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(idx["ins"])}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(seconds * 1e9))
    status = obs.last_integer_values(idx["ins"], [vr["status"]])[0]
    message = obs.last_string_values(idx["ins"], [vr["status.message"]])[0]
    return status, message.decode() if isinstance(message, bytes) else message


def test_libcosim_trajectory_slower_than_the_ins_warns_that_inputs_are_held(fmus, start, tmp_path):
    """INS 0.5 s, trajectory 1 s in libcosim: the engine holds the trajectory's outputs for two INS
    steps (8 m of tracking error over 12 h, no warning before); the INS now warns, status = 1 with
    the message. Both at 0.5 s: status 0."""
    seconds = 1200.0  # the route leaves the start within the first minutes
    status, message = run_libcosim_osp_steps(fmus, start, tmp_path, 1.0, seconds)
    assert status == 1 and "held while the INS steps faster" in message, (status, message)
    (tmp_path / "same").mkdir()
    assert run_libcosim_osp_steps(fmus, start, tmp_path / "same", 0.5, seconds) == (0, "")


# ------------------------------------------------------------------ the SSP package in each engine
#
# target/ssp/WuhanKaifeng.ssp is the full 133-h system; the tests shorten it through the engines'
# own parameter overrides (trajectory.duration = 2, reset.t1/t2 = 0.5/0.9, imu.rate = 50) and set
# the INS truth start values to the shortened route's outputs at t = 0, as the package does for the
# full one. Everything else (sensors, seeds, TPR, connections) comes from the package.

SSP = ROOT / "target" / "ssp" / "WuhanKaifeng.ssp"
SSP_OVERRIDES = {"trajectory": {"trajectory.duration": HOURS},
                 "ins": {"reset.t1": T1_H, "reset.t2": T2_H, "imu.rate": 50.0}}


@pytest.fixture(scope="module")
def ssp_path(fmus):
    if os.environ.get("DRINS_SKIP_XTASK") != "1":
        subprocess.run(["cargo", "xtask", "ssp"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    assert SSP.exists(), f"{SSP} was not built by cargo xtask ssp"
    return SSP


@pytest.fixture(scope="module")
def ssp_dir(ssp_path, tmp_path_factory):
    import zipfile
    d = tmp_path_factory.mktemp("wk_ssp")
    with zipfile.ZipFile(ssp_path) as z:
        z.extractall(d)
    return d


def ssp_overrides(start):
    return {"trajectory": dict(SSP_OVERRIDES["trajectory"]),
            "ins": {**SSP_OVERRIDES["ins"], **start}}


def test_ssp_uses_only_real_integer_boolean_and_consistent_start_values(ssp_dir):
    ssd = (ssp_dir / "SystemStructure.ssd").read_text()
    assert "ssv:Enumeration" not in ssd and "ssv:String" not in ssd
    assert '<ssv:Parameter name="reset.method"><ssv:Integer value="2"/>' in ssd
    assert '<ssv:Parameter name="trajectory.kind"><ssv:Integer value="1"/>' in ssd
    # INS truth start values = the (full-length) trajectory's outputs at t = 0.
    full = dict(TRAJ_PARAMS, **{"trajectory.duration": 133.0})
    saved = dict(TRAJ_PARAMS)
    TRAJ_PARAMS.update(full)
    try:
        s0 = start_values(ssp_dir / "resources" / "Trajectory.fmu")
    finally:
        TRAJ_PARAMS.clear()
        TRAJ_PARAMS.update(saved)
    import re
    for n in TRUTH:
        m = re.search(rf'<ssv:Parameter name="{re.escape(n)}"><ssv:Real value="([^"]+)"/>', ssd)
        assert m and float(m.group(1)) == s0[n], (n, m and m.group(1), s0[n])


def run_libcosim_ssp(ssp_dir, start):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp_dir), step_size=int(STEP_S * 1e9))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vr = {k: {v.name.decode(): v for v in ex.slave_variables(i)} for k, i in idx.items()}
    for key, params in ssp_overrides(start).items():
        for k, v in params.items():
            assert ex.real_initial_value(idx[key], vr[key][k].reference, float(v)), k
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(HOURS * 3600 * 1e9))
    ins = idx["ins"]
    res = {m: obs.last_real_values(ins, [vr["ins"][m].reference])[0]
           for m in COMPARE + ["truth.tracking_error"]}
    res["reset.count"] = obs.last_integer_values(ins, [vr["ins"]["reset.count"].reference])[0]
    return res


def derived_ssp(ssp_path, overrides, out_path):
    """A copy of the package with the packaged values of `overrides` replaced in the SSD;
    returns the overrides that the package does not set (for the engine's own setter)."""
    import re
    import zipfile
    rest = {}
    with zipfile.ZipFile(ssp_path) as z:
        ssd = z.read("SystemStructure.ssd").decode()
        for key, params in overrides.items():
            for k, v in params.items():
                pat = rf'(<ssv:Parameter name="{re.escape(k)}"><ssv:Real value=")[^"]*(")'
                ssd, n = re.subn(pat, lambda m: m.group(1) + repr(float(v)) + m.group(2), ssd)
                if n == 0:
                    rest.setdefault(key, {})[k] = v
        with zipfile.ZipFile(out_path, "w", zipfile.ZIP_DEFLATED) as o:
            for item in z.infolist():
                data = ssd.encode() if item.filename == "SystemStructure.ssd" else z.read(item)
                o.writestr(item, data)
    return rest


def run_ecos_ssp(ssp_path, start, tmp_path):
    load_ecospy()
    from ecospy import EcosSimulation

    # ecos applies the parameter set given to init() after any value set before it, so a
    # packaged parameter is overridden in the package itself; the others with set_real.
    short = tmp_path / "WuhanKaifeng_2h.ssp"
    rest = derived_ssp(ssp_path, ssp_overrides(start), short)
    with EcosSimulation(ssp_path=str(short), step_size=STEP_S) as sim:
        for key, params in rest.items():
            for k, v in params.items():
                sim.set_real(f"{key}::{k}", float(v))
        # ecos applies the SSP's parameter sets by name.
        sim.init(parameter_set="initialValues")
        assert sim.get_integer("ins::reset.method") == 2
        sim.step(int(round(HOURS * 3600.0 / STEP_S)))
        assert sim.get_time() == HOURS * 3600.0
        res = {m: sim.get_real(f"ins::{m}") for m in COMPARE + ["truth.tracking_error"]}
        res["reset.count"] = sim.get_integer("ins::reset.count")
        sim.terminate()
    return res


def run_fmpy_ssp(ssp_path, start):
    """fmpy.ssp.simulate_ssp with the two workarounds of docs/cosimulation.md."""
    import fmpy.ssp.simulation as fs
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd

    ssd = read_ssd(str(ssp_path))
    # 1. simulate_ssp applies only the parameter_set argument ("<component>.<variable>" names),
    #    not the bindings inside the SSD: build it from them, plus the overrides.
    values = {}
    for comp in find_components(ssd.system):
        for b in comp.parameterBindings:
            for ps in b.parameterValues:
                for p in ps.parameters:
                    # fmpy keeps the XML text and sets a Boolean as (value != 0.0), which makes
                    # "false" true: convert here.
                    conv = {"Real": float, "Integer": int,
                            "Boolean": lambda x: x in ("true", "1")}[p.type]
                    values[f"{comp.name}.{p.name}"] = (p.type, conv(p.value))
    for key, params in ssp_overrides(start).items():
        for k, v in params.items():
            values[f"{key}.{k}"] = ("Real", float(v))
    pset = ParameterSet(name="overrides")
    for name, (typ, value) in values.items():
        pset.parameters.append(Parameter(name=name, type=typ, value=value))
    # 2. it sets every connector to 0.0 and feeds connector values to the inputs before each
    #    doStep, so the INS would see latitude/longitude 0/0 at t = 0: seed the input connectors
    #    with the FMU's own (consistent) start values once it is initialized.
    orig = fs.instantiate_fmu

    def instantiate(component, *a, **k):
        orig(component, *a, **k)
        for c in component.connectors:
            if c.kind == "input":
                c.value = fs.get_value(component, c.name)

    fs.instantiate_fmu = instantiate
    try:
        res = fs.simulate_ssp(str(ssp_path), stop_time=HOURS * 3600.0, step_size=STEP_S,
                              parameter_set=pset)
    finally:
        fs.instantiate_fmu = orig
    last = res[-1]
    out = {m: float(last[f"ins.{m}"]) for m in COMPARE + ["truth.tracking_error"]}
    out["reset.count"] = int(last["ins.reset.count"])
    out["time"] = float(last["time"])
    return out


def test_libcosim_ssp_matches_the_api_runs(ssp_dir, start, fmpy_result):
    r = run_libcosim_ssp(ssp_dir, start)
    check_run("libcosim ssp", r)
    for m in COMPARE:
        assert r[m] == fmpy_result[m], f"{m}: libcosim ssp {r[m]!r} fmpy {fmpy_result[m]!r}"


def test_ecos_ssp_matches_the_api_runs(ssp_path, start, fmpy_result, tmp_path):
    r = run_ecos_ssp(ssp_path, start, tmp_path)
    check_run("ecos ssp", r)
    for m in COMPARE:
        assert r[m] == fmpy_result[m], f"{m}: ecos ssp {r[m]!r} fmpy {fmpy_result[m]!r}"


def test_fmpy_simulate_ssp_matches_the_api_runs(ssp_path, start, fmpy_result):
    r = run_fmpy_ssp(ssp_path, start)
    check_run("fmpy.ssp", r)
    for m in COMPARE:
        assert r[m] == fmpy_result[m], f"{m}: fmpy.ssp {r[m]!r} fmpy {fmpy_result[m]!r}"


def test_libcosim_osp_config_matches_the_api_runs(ssp_path, start, fmpy_result):
    """target/ssp/WuhanKaifeng/OspSystemStructure.xml (the same system for OSP users)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    osp_dir = ROOT / "target" / "ssp" / "WuhanKaifeng"
    text = (osp_dir / "OspSystemStructure.xml").read_text()
    assert '<InitialValue variable="reset.method"><Integer value="2"/>' in text
    ex = CosimExecution.from_osp_config_file(osp_path=str(osp_dir))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vr = {k: {v.name.decode(): v for v in ex.slave_variables(i)} for k, i in idx.items()}
    for key, params in ssp_overrides(start).items():
        for k, v in params.items():
            assert ex.real_initial_value(idx[key], vr[key][k].reference, float(v)), k
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(HOURS * 3600 * 1e9))
    ins = idx["ins"]
    r = {m: obs.last_real_values(ins, [vr["ins"][m].reference])[0]
         for m in COMPARE + ["truth.tracking_error"]}
    r["reset.count"] = obs.last_integer_values(ins, [vr["ins"]["reset.count"].reference])[0]
    check_run("libcosim osp", r)
    for m in COMPARE:
        assert r[m] == fmpy_result[m], f"{m}: libcosim osp {r[m]!r} fmpy {fmpy_result[m]!r}"


def test_ship_ssp_runs_with_external_gnss_fixes(ssp_dir, tmp_path_factory):
    """Ship.ssp, shortened to 1 h in libcosim: the fixes come from Trajectory's fix.* outputs."""
    import zipfile
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    d = tmp_path_factory.mktemp("ship_ssp")
    with zipfile.ZipFile(ROOT / "target" / "ssp" / "Ship.ssp") as z:
        z.extractall(d)
    ssd = (d / "SystemStructure.ssd").read_text()
    assert 'endConnector="fix.valid"' in ssd and "ssv:Enumeration" not in ssd
    # The ship's step (its OSP file's BaseStepSize; an SSD carries none).
    osp = (ROOT / "target" / "ssp" / "Ship" / "OspSystemStructure.xml").read_text()
    assert "<BaseStepSize>0.5</BaseStepSize>" in osp
    ex = CosimExecution.from_ssp_file(ssp_path=str(d), step_size=int(0.5e9))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vr = {k: {v.name.decode(): v for v in ex.slave_variables(i)} for k, i in idx.items()}
    over = {"trajectory": {"trajectory.duration": 1.0, "gnss.t1": 0.3, "gnss.t2": 0.75},
            "ins": {"imu.rate": 50.0}}
    for key, params in over.items():
        for k, v in params.items():
            assert ex.real_initial_value(idx[key], vr[key][k].reference, float(v)), k
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(3600 * 1e9))
    ins = idx["ins"]
    count = obs.last_integer_values(ins, [vr["ins"]["reset.count"].reference])[0]
    est, track = obs.last_real_values(ins, [vr["ins"][m].reference
                                            for m in ("tpr.azimuth_estimate", "truth.tracking_error")])
    assert count == 2 and est != 0.0, (count, est)
    assert track < TRACKING_MAX_M, track


def test_main_job_and_the_ssp_package_agree_bit_for_bit(ssp_dir, fmu_log, tmp_path):
    """The main job (examples/wuhan_kaifeng/run.py, shortened with --quick) and WuhanKaifeng.ssp in
    libcosim, shortened the same way: same route definition, same seeds, same sensors, same fix
    times. The engine sends no input derivatives, so the main job runs with --derivatives none;
    then the TPR instance's outputs at the end are bit-identical."""
    import importlib.util
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    spec = importlib.util.spec_from_file_location("wk_run_e", ROOT / "examples" / "wuhan_kaifeng" / "run.py")
    wk = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(wk)
    res, _ = wk.main(["--quick", "--derivatives", "none", "--out", str(tmp_path), "--no-progress",
                      "--record-every", "3600"], callbacks=fmu_log.register())
    t1, t2 = wk.fix_times(2.0)
    job = {m: res.runs["tpr"][m][-1] for m in COMPARE}
    assert res.time[-1] == 7200.0 and res.runs["tpr"]["reset.count"][-1] == 2

    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp_dir), step_size=int(STEP_S * 1e9))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vr = {k: {v.name.decode(): v for v in ex.slave_variables(i)} for k, i in idx.items()}
    saved = dict(TRAJ_PARAMS)
    try:
        TRAJ_PARAMS["trajectory.duration"] = 2.0
        s0 = start_values(ssp_dir / "resources" / "Trajectory.fmu")
    finally:
        TRAJ_PARAMS.clear()
        TRAJ_PARAMS.update(saved)
    over = {"trajectory": {"trajectory.duration": 2.0},
            "ins": {"reset.t1": t1, "reset.t2": t2, **s0}}
    for key, params in over.items():
        for k, v in params.items():
            assert ex.real_initial_value(idx[key], vr[key][k].reference, float(v)), k
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(7200 * 1e9))
    ssp = {m: obs.last_real_values(idx["ins"], [vr["ins"][m].reference])[0] for m in COMPARE}
    for m in COMPARE:
        assert ssp[m] == job[m], f"{m}: SSP {ssp[m]!r} main job {job[m]!r}"


# ------------------------------------------------------------------ libcosim and initialization errors

LIBCOSIM_CHILD = """
import sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimSlave import CosimLocalSlave
ex = CosimExecution.from_step_size(step_size=int(1e9))
i = ex.add_local_slave(CosimLocalSlave(fmu_path=sys.argv[1], instance_name="ins"))
vr = {v.name.decode(): v.reference for v in ex.slave_variables(i)}
ex.real_initial_value(i, vr[sys.argv[2]], float(sys.argv[3]))
print("simulating", flush=True)
print("simulate_until:", ex.simulate_until(target_time=int(10e9)), flush=True)
"""


def validate_with_fmpy(fmu, params):
    """The advice of docs/cosimulation.md for libcosim users: set the parameters through fmpy and
    initialize once; the FMU's message (status.message) for the first one refused, else None."""
    md = read_model_description(str(fmu))
    vs = typed(md)
    d = extract(str(fmu))
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="check")
    try:
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        try:
            for k, v in params.items():
                setter = {"Integer": s.setInteger, "Boolean": s.setBoolean}.get(vs[k].type, s.setReal)
                setter([vs[k].valueReference], [v])
            s.exitInitializationMode()
            return None
        except Exception:
            return s.getString([vs["status.message"].valueReference])[0].decode()
        finally:
            s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)


def test_libcosim_init_error_aborts_only_a_subprocess_and_fmpy_names_it_first(fmus):
    """libcosim aborts the process (SIGABRT, not catchable from Python) on an FMU error during
    initialization: run in a subprocess, the parent survives and sees the signal; validated through
    fmpy first, the same parameter gives the FMU's message and a valid one gives none."""
    import signal

    r = subprocess.run([sys.executable, "-c", LIBCOSIM_CHILD, str(fmus["ins"]), "imu.rate", "-5"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == -signal.SIGABRT, (r.returncode, r.stdout, r.stderr[-2000:])
    assert "simulating" in r.stdout and "simulate_until" not in r.stdout, r.stdout
    msg = validate_with_fmpy(fmus["ins"], {"imu.rate": -5.0})
    assert msg and "imu.rate" in msg and "-5" in msg, msg
    assert validate_with_fmpy(fmus["ins"], {"imu.rate": 50.0}) is None
    ok = subprocess.run([sys.executable, "-c", LIBCOSIM_CHILD, str(fmus["ins"]), "imu.rate", "50"],
                        capture_output=True, text=True, timeout=300)
    assert ok.returncode == 0 and "simulate_until: True" in ok.stdout, (ok.returncode, ok.stdout, ok.stderr[-2000:])
