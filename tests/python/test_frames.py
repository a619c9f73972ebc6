"""The truth in a local frame through libcosim (OSP): Trajectory.fmu's ``local.*`` outputs
connected to DualAxisINS.fmu's ``local.*`` inputs with ``truth.frame`` = local_ned and an
``origin.*`` off the start point, in an OspSystemStructure.xml of the form docs/cosimulation.md
("Connecting your own vehicle model") shows, against the same system connected by ``truth.*``.
The two INS see the same path and so make the same errors; ``nav.x``/``nav.y`` minus the
trajectory's own local position is the INS error in metres.

Needs the linux64 FMUs (``DRINS_FMU_PLATFORMS=linux64 cargo xtask fmu``) and libcosimpy.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
TRAJ_FMU = ROOT / "target" / "fmu" / "Trajectory.fmu"

STEP_S = 1.0
SECONDS = 1800.0
ORIGIN = {"origin.latitude": 30.41, "origin.longitude": 122.3, "origin.height": 0.0}
TRAJ_PARAMS = {"trajectory.kind": 2, "trajectory.duration": 1.0, "trajectory.seed": 1}
INS_PARAMS = {"seed": 1, "imu.rate": 50.0}
TRUTH = ["truth.latitude", "truth.longitude", "truth.height", "truth.v_east", "truth.v_north",
         "truth.v_up", "truth.roll", "truth.pitch", "truth.heading"]
LOCAL = ["local.x", "local.y", "local.z", "local.roll", "local.pitch", "local.yaw", "local.vx",
         "local.vy", "local.vz"]


def trajectory_at_start(frame: int) -> dict[str, float]:
    """Trajectory's outputs at t = 0 in ``frame`` (read in initialization mode)."""
    md = read_model_description(str(TRAJ_FMU))
    vs = {v.name: v for v in md.modelVariables}
    d = extract(str(TRAJ_FMU))
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="Trajectory", instanceName="t0")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        for k, v in {**TRAJ_PARAMS, "truth.frame": frame, **ORIGIN}.items():
            (s.setInteger if vs[k].type == "Integer" else s.setReal)([vs[k].valueReference], [v])
        names = LOCAL if frame else TRUTH
        out = dict(zip(names, s.getReal([vs[n].valueReference for n in names])))
        s.exitInitializationMode()
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return out


def value(v) -> str:
    if isinstance(v, bool):
        return f'<Boolean value="{str(v).lower()}"/>'
    if isinstance(v, int):
        return f'<Integer value="{v}"/>'
    return f'<Real value="{v!r}"/>'


def osp(dir_: Path, ins_fmu: Path, frame: int) -> Path:
    """An OspSystemStructure.xml: trajectory -> ins in ``frame``, no adapter."""
    names = LOCAL if frame else TRUTH
    traj = {**TRAJ_PARAMS, "truth.frame": frame, **ORIGIN}
    ins = {**INS_PARAMS, "truth.frame": frame, **ORIGIN, **trajectory_at_start(frame)}

    def sim(name, fmu, params):
        iv = "\n".join(f'        <InitialValue variable="{k}">{value(v)}</InitialValue>'
                       for k, v in params.items())
        src = os.path.relpath(fmu, dir_)
        return f'    <Simulator name="{name}" source="{src}">\n      <InitialValues>\n{iv}\n' \
               f'      </InitialValues>\n    </Simulator>'

    links = "\n".join(f'    <VariableConnection><Variable simulator="trajectory" name="{n}"/>'
                      f'<Variable simulator="ins" name="{n}"/></VariableConnection>' for n in names)
    xml = f"""<?xml version="1.0" encoding="UTF-8"?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>{STEP_S}</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
{sim("trajectory", TRAJ_FMU, traj)}
{sim("ins", ins_fmu, ins)}
  </Simulators>
  <Connections>
{links}
  </Connections>
</OspSystemStructure>
"""
    dir_.mkdir(parents=True, exist_ok=True)
    (dir_ / "OspSystemStructure.xml").write_text(xml)
    return dir_


def run(dir_: Path) -> dict[str, float]:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    ex = CosimExecution.from_osp_config_file(osp_path=str(dir_))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vr = {k: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for k, i in idx.items()}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(SECONDS * 1e9)), "libcosim simulate_until failed"
    ins = ["error.north", "error.east", "error.radial", "truth.tracking_error", "nav.x", "nav.y",
           "nav.yaw", "ins.heading"]
    res = dict(zip(ins, obs.last_real_values(idx["ins"], [vr["ins"][n] for n in ins])))
    traj = ["local.x", "local.y"]
    res.update({"traj." + n: v for n, v in
                zip(traj, obs.last_real_values(idx["trajectory"], [vr["trajectory"][n] for n in traj]))})
    return res


@pytest.fixture(scope="module")
def runs(fmu_path, tmp_path_factory):
    assert TRAJ_FMU.exists(), f"{TRAJ_FMU} was not built by cargo xtask fmu"
    base = tmp_path_factory.mktemp("frames")
    return {frame: run(osp(base / f"frame{frame}", fmu_path, frame)) for frame in (0, 1)}


def test_local_ned_wiring_in_libcosim_gives_the_errors_of_the_geodetic_wiring(runs):
    geo, ned = runs[0], runs[1]
    print(f"geodetic: {geo}\nlocal_ned: {ned}")
    assert geo["error.radial"] > 0.1, geo
    for k in ("error.north", "error.east", "error.radial"):
        assert abs(geo[k] - ned[k]) < 1e-3, f"{k}: geodetic {geo[k]} local_ned {ned[k]}"
    assert abs(geo["truth.tracking_error"] - ned["truth.tracking_error"]) < 1e-3
    assert abs(geo["ins.heading"] - ned["ins.heading"]) < 1e-6


def test_nav_outputs_are_the_model_position_plus_the_ins_error(runs):
    # nav.* at the last communication point is one step on from the trajectory's local.* the INS
    # last read (the Jacobi transfer), so compare with the trajectory's outputs there, which the
    # INS reaches within its tracking error.
    ned = runs[1]
    dn = ned["nav.x"] - ned["traj.local.x"]
    de = ned["nav.y"] - ned["traj.local.y"]
    slack = 2.0 * ned["truth.tracking_error"] + 0.05
    assert abs(dn - ned["error.north"]) < slack, ned
    assert abs(de - ned["error.east"]) < slack, ned
    assert abs(ned["traj.local.x"]) > 100.0, "the origin is off the start: local.x is not ~0"
