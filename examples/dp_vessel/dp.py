"""The DP vessel system: DPVessel.fmu (pythonfmu, examples/dp_vessel/vessel.py) connected to
DualAxisINS.fmu with no adapter — the vessel's north/east [m] and yaw [rad] in flat NED go
straight into the INS's local.x, local.y, local.yaw (truth.frame = local_ned, derive_velocity on,
an origin at sea). Two feedbacks, differing only by three connections:

* ``true``: the vessel's own north/east/yaw -> its measured.north/east/yaw;
* ``nav``: the INS's nav.x/nav.y/nav.yaw -> measured.* (navigation in the loop).

``write_osp`` writes the OspSystemStructure.xml; ``run_libcosim`` runs it in libcosim
(libcosimpy); ``run_fmpy`` runs the same system with fmpy as a Jacobi master at the same step
(what libcosim's fixedStep algorithm does), so the two engines can be compared.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(HERE.parent))

from cosim.report import CALIBRATED  # noqa: E402
BUILD = HERE / "build"
VESSEL_FMU = BUILD / "DPVessel.fmu"
INS_FMU = ROOT / "target" / "fmu" / "DualAxisINS.fmu"

STEP_S = 0.04  # 25 Hz, the vessel's rate
ORIGIN = {"origin.latitude": 61.0, "origin.longitude": 2.0, "origin.height": 0.0}  # North Sea
# Table 1 sensors after calibration (as examples/ship), 16-position rotation, damping on (defaults)
INS_PARAMS = {"truth.frame": 1, "truth.derive_velocity": True, "seed": 1, **ORIGIN, **CALIBRATED}
# vessel -> INS, the same in both runs
TRUTH_LINKS = [("north", "local.x"), ("east", "local.y"), ("yaw", "local.yaw")]
FEEDBACK = {
    "true": [("vessel", "north"), ("vessel", "east"), ("vessel", "yaw")],
    "nav": [("ins", "nav.x"), ("ins", "nav.y"), ("ins", "nav.yaw")],
}
MEASURED = ["measured.north", "measured.east", "measured.yaw"]
VESSEL_OUT = ["north", "east", "yaw", "lf.north", "lf.east", "lf.yaw", "setpoint.north",
              "setpoint.east", "setpoint.yaw", "measured.north", "measured.east", "measured.yaw"]
INS_OUT = ["nav.x", "nav.y", "nav.yaw", "error.north", "error.east", "error.radial",
           "error.heading", "truth.tracking_error"]


def build_vessel(out: Path = BUILD) -> Path:
    """pythonfmu build -f vessel.py into ``out`` (the binaries are not committed)."""
    out.mkdir(parents=True, exist_ok=True)
    exe = Path(sys.executable).with_name("pythonfmu")
    cmd = [str(exe) if exe.exists() else "pythonfmu", "build", "-f", str(HERE / "vessel.py"),
           "-d", str(out)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return out / "DPVessel.fmu"


def _value(v) -> str:
    if isinstance(v, bool):
        return f'<Boolean value="{str(v).lower()}"/>'
    if isinstance(v, int):
        return f'<Integer value="{v}"/>'
    return f'<Real value="{v!r}"/>'


def write_osp(dir_: Path, feedback: str, vessel_params: dict | None = None,
              ins_params: dict | None = None, vessel_fmu: Path = VESSEL_FMU,
              ins_fmu: Path = INS_FMU) -> Path:
    """An OspSystemStructure.xml in ``dir_``: vessel -> ins (local NED), ``feedback`` -> vessel."""
    ins = {**INS_PARAMS, **(ins_params or {})}

    def sim(name, fmu, params):
        iv = "\n".join(f'        <InitialValue variable="{k}">{_value(v)}</InitialValue>'
                       for k, v in params.items())
        src = os.path.relpath(fmu, dir_)
        return (f'    <Simulator name="{name}" source="{src}" stepSize="{STEP_S}">\n'
                f'      <InitialValues>\n{iv}\n      </InitialValues>\n    </Simulator>')

    def link(a, va, b, vb):
        return (f'    <VariableConnection><Variable simulator="{a}" name="{va}"/>'
                f'<Variable simulator="{b}" name="{vb}"/></VariableConnection>')

    links = [link("vessel", o, "ins", i) for o, i in TRUTH_LINKS]
    links += [link(s, v, "vessel", m) for (s, v), m in zip(FEEDBACK[feedback], MEASURED)]
    nl = "\n"
    xml = f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- DP vessel + DualAxisINS, feedback: {feedback} (examples/dp_vessel) -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>{STEP_S}</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
{sim("vessel", vessel_fmu, vessel_params or {})}
{sim("ins", ins_fmu, ins)}
  </Simulators>
  <Connections>
{nl.join(links)}
  </Connections>
</OspSystemStructure>
"""
    dir_.mkdir(parents=True, exist_ok=True)
    (dir_ / "OspSystemStructure.xml").write_text(xml)
    return dir_ / "OspSystemStructure.xml"


def run_libcosim(osp_dir: Path, seconds: float, record_s: float = 1.0) -> dict[str, list[float]]:
    """Run the OSP system in libcosim; record the outputs every ``record_s``."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    ex = CosimExecution.from_osp_config_file(osp_path=str(osp_dir))
    idx = {i.name.decode(): i.index for i in ex.slave_infos()}
    vr = {k: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for k, i in idx.items()}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rec: dict[str, list[float]] = {"time": []}
    n = int(round(seconds / record_s))
    for k in range(1, n + 1):
        t = k * record_s
        assert ex.simulate_until(target_time=int(round(t * 1e9))), f"libcosim failed at {t} s"
        rec["time"].append(t)
        for sim, names in (("vessel", VESSEL_OUT), ("ins", INS_OUT)):
            vals = obs.last_real_values(idx[sim], [vr[sim][v] for v in names])
            for name, v in zip(names, vals):
                rec.setdefault(f"{sim}.{name}", []).append(v)
    return rec


def run_fmpy(feedback: str, seconds: float, record_s: float = 1.0,
             vessel_params: dict | None = None, ins_params: dict | None = None,
             vessel_fmu: Path = VESSEL_FMU, ins_fmu: Path = INS_FMU) -> dict[str, list[float]]:
    """The same system with fmpy as a Jacobi master (outputs read before each step, both FMUs
    stepped, then the connections copied), at STEP_S."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    slaves, vars_, dirs = {}, {}, []
    params = {"vessel": vessel_params or {}, "ins": {**INS_PARAMS, **(ins_params or {})}}
    try:
        for name, fmu in (("vessel", vessel_fmu), ("ins", ins_fmu)):
            md = read_model_description(str(fmu))
            d = extract(str(fmu))
            dirs.append(d)
            s = FMU2Slave(guid=md.guid, unzipDirectory=d,
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
            s.instantiate()
            s.setupExperiment(startTime=0.0)
            vs = {v.name: v for v in md.modelVariables}
            s.enterInitializationMode()
            for k, v in params[name].items():
                setter = {"Integer": s.setInteger, "Boolean": s.setBoolean}.get(vs[k].type,
                                                                               s.setReal)
                setter([vs[k].valueReference], [v])
            s.exitInitializationMode()
            slaves[name], vars_[name] = s, {k: v.valueReference for k, v in vs.items()}

        def get(sim, names):
            return slaves[sim].getReal([vars_[sim][n] for n in names])

        def transfer():
            vals = get("vessel", [o for o, _ in TRUTH_LINKS])
            slaves["ins"].setReal([vars_["ins"][i] for _, i in TRUTH_LINKS], vals)
            fb = [get(s, [v])[0] for s, v in FEEDBACK[feedback]]
            slaves["vessel"].setReal([vars_["vessel"][m] for m in MEASURED], fb)

        transfer()
        rec: dict[str, list[float]] = {"time": []}
        steps_per_rec = int(round(record_s / STEP_S))
        n = int(round(seconds / STEP_S))
        for k in range(n):
            t = k * STEP_S
            for s in slaves.values():
                s.doStep(currentCommunicationPoint=t, communicationStepSize=STEP_S)
            if (k + 1) % steps_per_rec == 0:  # before the transfer, as libcosim observes
                rec["time"].append((k + 1) * STEP_S)
                for sim, names in (("vessel", VESSEL_OUT), ("ins", INS_OUT)):
                    for name, v in zip(names, get(sim, names)):
                        rec.setdefault(f"{sim}.{name}", []).append(v)
            transfer()
        for s in slaves.values():
            s.terminate()
            s.freeInstance()
    finally:
        for d in dirs:
            shutil.rmtree(d, ignore_errors=True)
    return rec


def station_error(rec: dict[str, list[float]]) -> list[float]:
    """Horizontal distance of the vessel's low-frequency position from its set point [m]."""
    return [math.hypot(n - sn, e - se) for n, e, sn, se in
            zip(rec["vessel.lf.north"], rec["vessel.lf.east"], rec["vessel.setpoint.north"],
                rec["vessel.setpoint.east"])]
