"""Trajectory.fmu as a vehicle model for the fmpy driver: the project's *one* definition of the
Wuhan-Kaifeng route and the ship (drins::truth::routes, in the Rust core), sampled through the FMU.

``TrajectoryFMU(kind=1, duration_h=133.0, seed=1)`` has the ``state(t_array)`` interface of the
numpy models in this package (keys ``latitude ... heading``, ``heading_unwrapped``), so
``examples/cosim.cosimulate`` drives DualAxisINS from it. Times must not decrease within a call;
a call that starts before the FMU's current time restores the FMU state saved at t = 0
(canGetAndSetFMUstate) and steps forward again. There are no exact derivatives (``d_*``): use the
driver's secant or no derivatives.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from .land_vehicle import STATE_KEYS

REPO = Path(__file__).resolve().parents[2]
KINDS = {"stationary": 0, "wuhan_kaifeng": 1, "ship": 2}


class TrajectoryFMU:
    def __init__(self, kind="wuhan_kaifeng", duration_h=133.0, seed=1, fmu_path=None, callbacks=None):
        path = Path(fmu_path or REPO / "target" / "fmu" / "Trajectory.fmu")
        md = read_model_description(str(path))
        self._vars = {v.name: v.valueReference for v in md.modelVariables}
        self._dir = extract(str(path))
        self._fmu = FMU2Slave(guid=md.guid, unzipDirectory=self._dir, modelIdentifier="Trajectory",
                              instanceName="trajectory")
        self._fmu.instantiate(callbacks=callbacks)
        self._fmu.setupExperiment(startTime=0.0)
        self._fmu.enterInitializationMode()
        self._fmu.setInteger([self._vars["trajectory.kind"], self._vars["trajectory.seed"]],
                             [KINDS.get(kind, kind), int(seed)])
        self._fmu.setReal([self._vars["trajectory.duration"]], [float(duration_h)])
        self._fmu.exitInitializationMode()
        self._t0_state = self._fmu.getFMUstate()
        self._t = 0.0
        self._out = [self._vars["truth." + k] for k in STATE_KEYS]
        self.duration = duration_h * 3600.0
        self.duration_h = duration_h

    def _advance(self, t):
        if t < self._t - 1e-9:
            self._fmu.setFMUstate(self._t0_state)
            self._t = 0.0
        if t > self._t + 1e-9:
            self._fmu.doStep(self._t, t - self._t)
            self._t = t

    def state(self, t):
        scalar = np.ndim(t) == 0
        t = np.atleast_1d(np.asarray(t, float))
        rows = np.empty((t.size, len(STATE_KEYS)))
        for i, ti in enumerate(t):
            self._advance(float(ti))
            rows[i] = self._fmu.getReal(self._out)
        st = {k: rows[:, j] for j, k in enumerate(STATE_KEYS)}
        st["heading_unwrapped"] = st["heading"].copy()
        st["heading"] = np.mod(st["heading"], 360.0)
        if scalar:
            return {k: float(v[0]) for k, v in st.items()}
        return st

    def close(self):
        if self._fmu is not None:
            self._fmu.freeFMUstate(self._t0_state)
            self._fmu.terminate()
            self._fmu.freeInstance()
            self._fmu = None
            shutil.rmtree(self._dir, ignore_errors=True)

    def __del__(self):
        try:
            self.close()
        except Exception:  # noqa: BLE001 - best effort at interpreter exit
            pass
