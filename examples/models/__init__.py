"""Vehicle truth models for driving DualAxisINS.fmu from fmpy (pure numpy).

Conventions (drins docs/conventions.md): navigation frame East-North-Up, vehicle frame
Right-Forward-Up; heading clockwise from true north (deg), pitch nose-up positive, roll
right-side-down positive; WGS-84; latitude/longitude in deg, height in m, v_east/v_north/v_up in
m/s; time in s from the start of the run.

* ``LandVehicle(duration_h=133.0, seed=1, ...)`` — Wuhan -> Kaifeng field-test vehicle.
* ``Ship(duration_h=72.0, seed=1, start_lat=30.0, start_lon=124.0, ...)`` — East China Sea ship.
* ``model.state(t)`` -> dict of numpy arrays ``latitude, longitude, height, v_east, v_north, v_up,
  roll, pitch, heading`` (heading in [0, 360)), ``heading_unwrapped`` and the exact time
  derivatives ``d_<name>`` of the nine truth quantities (``d_heading`` = derivative of the
  unwrapped heading).
* ``truth_table(model, t_grid)`` -> structured array for ``fmpy.simulate_fmu(input=...)``.
"""

from __future__ import annotations

import numpy as np

from .land_vehicle import STATE_KEYS, LandVehicle
from .ship import Ship

__all__ = ["LandVehicle", "Ship", "truth_table", "TRUTH_DTYPE"]

TRUTH_DTYPE = np.dtype([("time", float)] + [("truth." + k, float) for k in STATE_KEYS])


def truth_table(model, t_grid):
    """Input table for fmpy: fields ``time`` and ``truth.<name>`` for the nine truth inputs.

    ``truth.heading`` is the *unwrapped* (continuous) heading in deg — it may leave [0, 360) —
    so that fmpy's linear interpolation between rows never sweeps through a 360 -> 0 jump. The
    FMU treats heading modulo 360. Times must be increasing.
    """
    t = np.asarray(t_grid, float).ravel()
    if t.size > 1 and np.any(np.diff(t) <= 0):
        raise ValueError("t_grid must be strictly increasing")
    st = model.state(t)
    out = np.empty(t.size, dtype=TRUTH_DTYPE)
    out["time"] = t
    for k in STATE_KEYS:
        out["truth." + k] = st["heading_unwrapped"] if k == "heading" else st[k]
    return out
