#!/usr/bin/env python3
"""Wuhan -> Kaifeng field test (Zheng et al. 2015, §5, Figs 10-14) co-simulated with fmpy.

The project's Wuhan-Kaifeng route (drins::truth::routes::wuhan_kaifeng, sampled through
Trajectory.fmu; --vehicle python uses the numpy LandVehicle example model instead) drives two
DualAxisINS.fmu instances in the same loop (one model evaluation shared): Table 1 sensors (the FMU defaults), 16-position dual-axis
rotation, velocity damping (zeta = 0.707, perfect-log internal reference), same seed; one resets
with TPR, the other conventionally. Fixes at 72 h and 76 h of a 133-h run.

    .venv/bin/python examples/wuhan_kaifeng/run.py              # full 133 h
    .venv/bin/python examples/wuhan_kaifeng/run.py --hours 12   # shortened, fixes moved
    .venv/bin/python examples/wuhan_kaifeng/run.py --quick      # = --hours 2

Shortened runs put the fixes at t1 = (72/133) H and t2 = t1 + max(0.45 h, (4/133) H): TPR solves
eq (25) with sin(Omega Delta), which needs |sin Omega Delta| >= ~0.1, i.e. Delta >= ~0.4 h.

Fixes are the FMU's *scheduled* fixes (reset.t1/t2, fix.noise = 3 m): they are taken at the exact
IMU tick, from the FMU's own truth plus seeded noise, so both instances (same seed) receive the
identical GPS-like fix; external fixes through fix.* inputs are shown in examples/ship.

Outputs in --out (default examples/wuhan_kaifeng/out/): wuhan_kaifeng_{tpr,conventional}.csv
(decimated, every --record-every s), wk_*.png (Figs 10-14 analogues) and summary.md.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from cosim import (CALIBRATED, METHODS, cosimulate, default_fmu_path, format_timing, load_csv,  # noqa: E402
                   make_plots, markdown_table, summary, write_report)
from models import LandVehicle  # noqa: E402
from models.trajectory_fmu import TrajectoryFMU  # noqa: E402

FULL_H = 133.0
PAPER_T1, PAPER_T2 = 72.0, 76.0
TAIL_H = 51.0  # the paper's window after t2 (drins::metrics::PAPER_WINDOW_H)
CSV = "wuhan_kaifeng"


def fix_times(hours):
    if abs(hours - FULL_H) < 1e-9:
        return PAPER_T1, PAPER_T2
    t1 = PAPER_T1 / FULL_H * hours
    return t1, t1 + max(0.45, (PAPER_T2 - PAPER_T1) / FULL_H * hours)


def params(method, t1, t2, seed):
    # Table 1 sensor values are the FMU defaults; set the scenario ones explicitly.
    return {**CALIBRATED, "turntable.scheme": 2, "damping.enabled": True, "damping.ratio": 0.707,
            "reset.method": METHODS[method], "reset.t1": t1, "reset.t2": t2,
            "fix.noise": 3.0, "seed": seed, "metrics.window": TAIL_H}


def main(argv=None, callbacks=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hours", type=float, default=FULL_H, help="run length in h (default 133)")
    ap.add_argument("--quick", action="store_true", help="shortened 2-h run (same as --hours 2)")
    ap.add_argument("--out", type=Path, default=HERE / "out", help="output directory")
    ap.add_argument("--seed", type=int, default=1, help="FMU seed (IMU errors, fix noise)")
    ap.add_argument("--model-seed", type=int, default=1, help="vehicle trajectory seed")
    ap.add_argument("--step", type=float, default=1.0, help="communication step, s")
    ap.add_argument("--record-every", type=float, default=60.0, help="record interval, s")
    ap.add_argument("--fmu", type=Path, default=default_fmu_path())
    ap.add_argument("--derivatives", choices=("secant", "exact", "none"), default="secant")
    ap.add_argument("--vehicle", choices=("trajectory-fmu", "python"), default="trajectory-fmu",
                    help="trajectory-fmu: the project's one Wuhan-Kaifeng route (drins::truth::routes) "
                         "through Trajectory.fmu (default); python: the numpy LandVehicle example model")
    ap.add_argument("--threads", type=int, default=None,
                    help="FMU instances stepped at once (default: one thread per instance; same results)")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--replot", action="store_true",
                    help="no simulation: rebuild plots and summary from the CSVs in --out")
    a = ap.parse_args(argv)
    hours = 2.0 if a.quick else a.hours
    t1, t2 = fix_times(hours)
    t_end = hours * 3600.0

    t0 = time.perf_counter()
    if a.vehicle == "python":
        model = LandVehicle(duration_h=hours, seed=a.model_seed)
    else:
        if a.derivatives == "exact":
            ap.error("--derivatives exact needs --vehicle python (Trajectory.fmu gives no derivatives)")
        model = TrajectoryFMU("wuhan_kaifeng", duration_h=hours, seed=a.model_seed,
                              fmu_path=a.fmu.parent / "Trajectory.fmu", callbacks=callbacks)
    t_model = time.perf_counter() - t0
    print("Wuhan -> Kaifeng: %.4g h, fixes at %.4g h and %.4g h (Delta = %.3g h), seed %d, FMU %s, vehicle %s"
          % (hours, t1, t2, t2 - t1, a.seed, a.fmu, a.vehicle))
    configs = {m: params(m, t1, t2, a.seed) for m in ("tpr", "conventional")}
    if a.replot:
        res = load_csv({m: a.out / ("%s_%s.csv" % (CSV, m)) for m in configs})
        tj = a.out / "timing.json"
        if tj.exists():  # keep the timing of the run that wrote the CSVs
            res.timing = {k: v for k, v in json.loads(tj.read_text()).items() if k not in ("hours", "max_tracking_error_m")}
            res.steps = int(round(t_end / a.step))
    else:
        res = cosimulate(model, configs, t_end, step=a.step, record_every=a.record_every, fmu_path=a.fmu, threads=a.threads,
                         derivatives=a.derivatives, progress=not a.no_progress, callbacks=callbacks, desc="wuhan-kaifeng")
    print(format_timing(res) + "; vehicle model construction %.1f s" % t_model)

    a.out.mkdir(parents=True, exist_ok=True)
    csvs = [a.out / ("%s_%s.csv" % (CSV, m)) for m in res.runs]
    if not a.replot:
        csvs = [res.write_csv(p, m) for p, m in zip(csvs, res.runs)]
    # The figures of merit are the FMU's metrics.* outputs (drins::metrics): the max radial error
    # over the paper's 51 h after t2 gets its own column when the run is longer than that.
    tail_from = hours - TAIL_H if hours - t2 >= TAIL_H else t2
    rows = summary(res, TAIL_H if hours - t2 > TAIL_H else None)
    table = markdown_table(rows)
    pngs = make_plots(res, a.out, "wk", t1, t2, tail_from, "Wuhan-Kaifeng", start_label="Wuhan (start)")
    write_report(a.out, "Wuhan -> Kaifeng co-simulation summary",
                 "Run: %.4g h, fixes at %.4g h and %.4g h, scheduled fixes with 3 m noise, seed %d, "
                 "communication step %g s, derivatives %s, vehicle %s." % (hours, t1, t2, a.seed, a.step, a.derivatives, a.vehicle),
                 table, res, hours, csvs, pngs, a.replot)
    return res, rows


if __name__ == "__main__":
    main()
