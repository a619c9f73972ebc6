#!/usr/bin/env python3
"""Ship at sea (drins scenario 3) co-simulated with fmpy: log-referenced damping, GPS fixes,
TPR vs conventional reset.

A Ship truth model (examples/models: East China Sea, 10-15 kn, wave roll <= 5 deg, pitch <=
1.5 deg, heave <= 1 m) drives two DualAxisINS.fmu instances in one loop, same seed, Table 1
sensors, 16-position rotation. Velocity damping uses an *external* log reference fed through
the ref.* inputs (ref.valid = true): ref = truth velocity x (1 + 0.5 %) + a constant current
(0.05 m/s east, 0.03 m/s north; a log measures speed through the water). Two GPS-like external
fixes (truth + 3 m 1-sigma north/east noise, the same draw for both instances) are fed through
fix.latitude/fix.longitude with a rising edge of fix.valid, at t1 = H/2 and
t2 = t1 + clamp(H/18, 0.45 h, 4 h) (72 h: 36 h and 40 h).

    .venv/bin/python examples/ship/run.py               # 72 h
    .venv/bin/python examples/ship/run.py --hours 2

Outputs in --out (default examples/ship/out/): ship_{tpr,conventional}.csv, ship_*.png,
summary.md.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from cosim import (CALIBRATED, METHODS, cosimulate, default_fmu_path, format_timing, gps_fixes,  # noqa: E402
                   load_csv, make_plots, markdown_table, summary, write_report)
from models import Ship  # noqa: E402
from models.trajectory_fmu import TrajectoryFMU  # noqa: E402

LOG_SCALE = 0.005
CURRENT = (0.05, 0.03)  # east, north m/s
FIX_NOISE_M = 3.0


def fix_times(hours):
    t1 = 0.5 * hours
    return t1, t1 + min(4.0, max(0.45, hours / 18.0))


def log_reference(state, t):
    return (state["v_east"] * (1.0 + LOG_SCALE) + CURRENT[0],
            state["v_north"] * (1.0 + LOG_SCALE) + CURRENT[1])


def params(method, seed, t2_h):
    # External fixes: the metrics' t2 is the communication point of the second fix.
    return {**CALIBRATED, "turntable.scheme": 2, "damping.enabled": True, "damping.ratio": 0.707,
            "reset.method": METHODS[method], "reset.t1": 0.0, "reset.t2": 0.0, "seed": seed,
            "metrics.t2": t2_h}


def main(argv=None, callbacks=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hours", type=float, default=72.0, help="run length in h (default 72)")
    ap.add_argument("--out", type=Path, default=HERE / "out")
    ap.add_argument("--seed", type=int, default=1, help="FMU seed (IMU errors) and fix-noise seed")
    ap.add_argument("--model-seed", type=int, default=1, help="ship trajectory seed")
    ap.add_argument("--step", type=float, default=1.0, help="communication step, s")
    ap.add_argument("--record-every", type=float, default=60.0, help="record interval, s")
    ap.add_argument("--fmu", type=Path, default=default_fmu_path())
    ap.add_argument("--vehicle", choices=("trajectory-fmu", "python"), default="trajectory-fmu",
                    help="trajectory-fmu: the project's one ship route (drins::truth::routes) through "
                         "Trajectory.fmu (default); python: the numpy Ship example model")
    ap.add_argument("--threads", type=int, default=None,
                    help="FMU instances stepped at once (default: one thread per instance; same results)")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--replot", action="store_true",
                    help="no simulation: rebuild plots and summary from the CSVs in --out")
    a = ap.parse_args(argv)
    hours = a.hours
    t1, t2 = fix_times(hours)
    t_end = hours * 3600.0
    if a.vehicle == "python":
        model = Ship(duration_h=hours, seed=a.model_seed)
    else:
        model = TrajectoryFMU("ship", duration_h=hours, seed=a.model_seed,
                              fmu_path=a.fmu.parent / "Trajectory.fmu", callbacks=callbacks)
    # fix times on the communication grid (the FMU takes the fix at the communication point)
    ft = [round(t * 3600.0 / a.step) * a.step for t in (t1, t2)]
    fixes = gps_fixes(model, ft, noise_m=FIX_NOISE_M, seed=a.seed)
    print("Ship: %.4g h, external fixes at %.4g h and %.4g h, log ref x(1+%.3g) + current %s m/s, seed %d"
          % (hours, t1, t2, LOG_SCALE, CURRENT, a.seed))
    configs = {m: params(m, a.seed, ft[1] / 3600.0) for m in ("tpr", "conventional")}
    if a.replot:
        res = load_csv({m: a.out / ("ship_%s.csv" % m) for m in configs})
        tj = a.out / "timing.json"
        if tj.exists():  # keep the timing of the run that wrote the CSVs
            res.timing = {k: v for k, v in json.loads(tj.read_text()).items() if k not in ("hours", "max_tracking_error_m")}
            res.steps = int(round(t_end / a.step))
    else:
        res = cosimulate(model, configs, t_end, step=a.step, record_every=a.record_every, fmu_path=a.fmu, threads=a.threads,
                         fixes=fixes, reference=log_reference, progress=not a.no_progress, callbacks=callbacks, desc="ship")
    print(format_timing(res))
    a.out.mkdir(parents=True, exist_ok=True)
    csvs = [a.out / ("ship_%s.csv" % m) for m in res.runs]
    if not a.replot:
        csvs = [res.write_csv(p, m) for p, m in zip(csvs, res.runs)]
    rows = summary(res)
    table = markdown_table(rows)
    pngs = make_plots(res, a.out, "ship", t1, t2, t2, "Ship", start_label="start (30 N, 124 E)")
    write_report(a.out, "Ship co-simulation summary",
                 "Run: %.4g h, external GPS fixes (3 m) at %.4g h and %.4g h, log reference "
                 "x(1 + %.3g) + current (%.3g, %.3g) m/s E/N, seed %d."
                 % (hours, t1, t2, LOG_SCALE, CURRENT[0], CURRENT[1], a.seed),
                 table, res, hours, csvs, pngs, a.replot)
    return res, rows


if __name__ == "__main__":
    main()
