"""CSV I/O of co-simulation results: one file per FMU instance with time_s, time_h, the model
truth (truth.*) and the recorded outputs under their FMU names; ``load_csv`` rebuilds a Result
from such files (for --replot)."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from .driver import STATE_KEYS, Result


def write_csv(res: Result, path, name):
    """CSV of one instance: time_h, truth.*, then its recorded outputs."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    cols = {"time_s": res.time, "time_h": res.time / 3600.0}
    for k in STATE_KEYS:
        cols["truth." + k] = res.truth[k]
    for k, v in res.runs[name].items():
        cols[k] = v
    names = list(cols)
    data = np.column_stack([np.asarray(cols[n], float) for n in names])
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(names)
        for row in data:
            w.writerow(["%.10g" % x for x in row])
    return path


def load_csv(paths: dict) -> Result:
    """Rebuild a Result (no timing) from CSVs written by Result.write_csv: {name: path}."""
    runs, truth, t = {}, None, None
    for name, p in paths.items():
        with open(p) as fh:
            header = fh.readline().strip().split(",")
        data = np.loadtxt(p, delimiter=",", skiprows=1, ndmin=2)
        cols = {h: data[:, j] for j, h in enumerate(header)}
        t = cols["time_s"]
        truth = {k: cols["truth." + k] for k in STATE_KEYS}
        truth["speed"] = np.hypot(truth["v_east"], truth["v_north"])
        runs[name] = {h: v for h, v in cols.items() if not (h.startswith("time_") or h[6:] in STATE_KEYS and h.startswith("truth."))}
    mx = {n: float(np.max(r["truth.tracking_error_max"])) for n, r in runs.items()}
    return Result(time=t, truth=truth, runs=runs, timing={}, steps=0, max_tracking_error=mx)
