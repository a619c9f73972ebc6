#!/usr/bin/env python3
"""Writes the 133-h Wuhan -> Kaifeng LandVehicle truth (examples/models) at 1 s to a CSV for
drins' CSV truth source (`[truth] kind = "csv"`), columns time_s, latitude_deg, longitude_deg,
height_m, v_east_mps, v_north_mps, v_up_mps, roll_deg, pitch_deg, heading_deg.

    .venv/bin/python examples/reset_comparison/make_truth_csv.py [--hours 133] [--step 1] [--seed 1] [--out PATH]

Default output: examples/reset_comparison/out/wuhan_kaifeng_truth.csv (gitignored, ~480k rows).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from models import LandVehicle  # noqa: E402

COLS = ["time_s", "latitude_deg", "longitude_deg", "height_m", "v_east_mps", "v_north_mps",
        "v_up_mps", "roll_deg", "pitch_deg", "heading_deg"]
KEYS = ["latitude", "longitude", "height", "v_east", "v_north", "v_up", "roll", "pitch", "heading"]
FMT = ["%.1f", "%.12f", "%.12f", "%.6f", "%.9f", "%.9f", "%.9f", "%.9f", "%.9f", "%.9f"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--hours", type=float, default=133.0)
    ap.add_argument("--step", type=float, default=1.0, help="sample interval, s")
    ap.add_argument("--seed", type=int, default=1, help="LandVehicle seed")
    ap.add_argument("--out", type=Path, default=HERE / "out" / "wuhan_kaifeng_truth.csv")
    a = ap.parse_args(argv)
    t0 = time.perf_counter()
    model = LandVehicle(duration_h=a.hours, seed=a.seed)
    n = int(round(a.hours * 3600.0 / a.step)) + 1
    a.out.parent.mkdir(parents=True, exist_ok=True)
    with open(a.out, "w") as f:
        f.write(",".join(COLS) + "\n")
        for i0 in range(0, n, 50000):
            t = np.arange(i0, min(n, i0 + 50000)) * a.step
            st = model.state(t)
            np.savetxt(f, np.column_stack([t] + [np.asarray(st[k], float) for k in KEYS]),
                       fmt=FMT, delimiter=",")
    print("wrote %s: %d rows (%.4g h at %g s) in %.1f s" % (a.out, n, a.hours, a.step, time.perf_counter() - t0))


if __name__ == "__main__":
    main()
