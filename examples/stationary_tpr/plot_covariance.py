#!/usr/bin/env python3
"""σ envelopes of the covariance analysis over the Monte Carlo spread.

Reads covariance_mc.csv and covariance_cov.csv written by
`cargo run --release --example covariance_check` and writes
covariance_envelopes.png next to them:

    MPLBACKEND=Agg .venv/bin/python examples/stationary_tpr/plot_covariance.py [OUT_DIR]

One row per gyro ARW (3e-3 and 7e-4 deg/sqrt(h)), columns phi_U, north and
east error. Shaded: Monte Carlo mean ± 1σ (sample statistics over the seeds);
lines: covariance analysis mean ± 1σ; conventional in blue, TPR in red.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "out")
T_FIX = (17.0, 21.0)
COLOR = {"conventional": "tab:blue", "tpr": "tab:red"}
CHANNELS = [("phi_up_arcmin", "φ_U (′)"), ("north_m", "north error (m)"), ("east_m", "east error (m)")]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out = {}
    for r in rows:
        key = (float(r["gyro_arw_deg_per_sqrt_h"]), r["method"])
        d = out.setdefault(key, {})
        for k, v in r.items():
            if k not in ("gyro_arw_deg_per_sqrt_h", "method"):
                d.setdefault(k, []).append(float(v))
    return {k: {c: np.array(v) for c, v in d.items()} for k, d in out.items()}


def main():
    mc = read(os.path.join(OUT, "covariance_mc.csv"))
    cov = read(os.path.join(OUT, "covariance_cov.csv"))
    arws = sorted({k[0] for k in mc}, reverse=True)
    fig, axes = plt.subplots(len(arws), 3, figsize=(15, 4.2 * len(arws)), squeeze=False)
    for i, arw in enumerate(arws):
        for j, (ch, label) in enumerate(CHANNELS):
            ax = axes[i][j]
            for method in ("conventional", "tpr"):
                m, c = mc[(arw, method)], cov[(arw, method)]
                col = COLOR[method]
                mean, sd = m["mean_" + ch], m["sigma_" + ch]
                ax.fill_between(m["time_h"], mean - sd, mean + sd, color=col, alpha=0.18, lw=0,
                                label=f"{method}: Monte Carlo mean ± σ ({int(m['runs'][0])} runs)")
                cm, cs = c["mean_" + ch], c["sigma_" + ch]
                ax.plot(c["time_h"], cm + cs, color=col, lw=1.4, label=f"{method}: covariance mean ± σ")
                ax.plot(c["time_h"], cm - cs, color=col, lw=1.4)
                ax.plot(c["time_h"], cm, color=col, lw=0.8, ls=":")
            for t in T_FIX:
                ax.axvline(t, color="0.5", lw=0.8, ls="--")
            ax.set_xlabel("time (h)")
            ax.set_ylabel(label)
            ax.set_title(f"gyro ARW {arw:g} deg/√h: {label}")
            ax.grid(alpha=0.3)
            if i == 0 and j == 0:
                ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    path = os.path.join(OUT, "covariance_envelopes.png")
    fig.savefig(path, dpi=90)
    print("wrote", path)


if __name__ == "__main__":
    main()
