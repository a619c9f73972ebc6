#!/usr/bin/env python3
"""Figures for the stationary TPR example (like Zheng et al. 2015, Figs 7-9).

Reads the CSVs written by `cargo run --release --example stationary_tpr` and
writes PNGs next to them:

    MPLBACKEND=Agg .venv/bin/python examples/stationary_tpr/plot.py [OUT_DIR]

- azimuth_<run>.png  : phi_U vs time, conventional vs TPR
- position_<run>.png : north and east position error vs time
- radial_<run>.png   : radial position error vs time
  for <run> = noise_free and seed1
- montecarlo_radial51.png : max radial error over the 51 h after t2, per
  method, for both gyro ARW campaigns (histograms and box plots)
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
DPI = 100
STYLE = {"conv": dict(color="tab:blue", label="conventional reset"), "tpr": dict(color="tab:red", label="TPR")}
TITLES = {"noise_free": "noise-free", "seed1": "seed 1, gyro ARW 3e-3 deg/sqrt(h), accel 20 ug/sqrt(Hz)"}


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def fixes(ax):
    for t in T_FIX:
        ax.axvline(t, color="0.5", lw=0.8, ls="--")


def save(fig, name):
    path = os.path.join(OUT, name)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(f"wrote {path} ({os.path.getsize(path) // 1024} kB)")


def series_plots(run):
    path = os.path.join(OUT, f"timeseries_{run}.csv")
    if not os.path.exists(path):
        print(f"skip {run}: no {path}")
        return
    d = read_columns(path)
    t = d["time_h"]
    title = TITLES[run]

    fig, ax = plt.subplots(figsize=(7, 3.6))
    for m in ("conv", "tpr"):
        ax.plot(t, d[f"{m}_phi_up_arcmin"], lw=1.2, **STYLE[m])
    fixes(ax)
    ax.axhline(0, color="k", lw=0.5)
    ax.set(xlabel="time (h)", ylabel="azimuth error phi_U (arcmin)", title=f"Azimuth error ({title})")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, f"azimuth_{run}.png")

    fig, axs = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for ax, (col, lab) in zip(axs, (("north_m", "north error (m)"), ("east_m", "east error (m)"))):
        for m in ("conv", "tpr"):
            ax.plot(t, d[f"{m}_{col}"], lw=1.2, **STYLE[m])
        fixes(ax)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axs[0].set_title(f"Position error ({title})")
    axs[0].legend(loc="best", fontsize=8)
    axs[1].set_xlabel("time (h)")
    save(fig, f"position_{run}.png")

    fig, ax = plt.subplots(figsize=(7, 3.6))
    for m in ("conv", "tpr"):
        ax.plot(t, d[f"{m}_radial_m"], lw=1.2, **STYLE[m])
    fixes(ax)
    ax.set(xlabel="time (h)", ylabel="radial position error (m)", title=f"Radial error ({title})")
    ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, f"radial_{run}.png")


def montecarlo_plot():
    path = os.path.join(OUT, "montecarlo_runs.csv")
    if not os.path.exists(path):
        print(f"skip Monte Carlo: no {path}")
        return
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    arws = sorted({r["gyro_arw_deg_per_sqrt_h"] for r in rows}, key=float, reverse=True)
    if not arws:
        print(f"skip Monte Carlo: {path} has no runs yet")
        return
    fig, axs = plt.subplots(2, len(arws), figsize=(5 * len(arws), 6.5), squeeze=False)
    for j, arw in enumerate(arws):
        data = {}
        for m, key in (("conv", "conventional"), ("tpr", "tpr")):
            data[m] = np.array([float(r["max_radial_51h_m"]) for r in rows if r["gyro_arw_deg_per_sqrt_h"] == arw and r["method"] == key])
        n = len(data["conv"])
        hi = max(v.max() for v in data.values())
        bins = np.linspace(0, hi * 1.02, 30)
        ax = axs[0, j]
        for m in ("conv", "tpr"):
            ax.hist(data[m], bins=bins, alpha=0.5, **STYLE[m])
            ax.axvline(np.median(data[m]), color=STYLE[m]["color"], lw=1.5)
        ax.set(xlabel="max radial error over 51 h after t2 (m)", ylabel="runs", title=f"gyro ARW {arw} deg/sqrt(h), {n} seeds")
        ax.legend(fontsize=8)
        ax = axs[1, j]
        ax.boxplot([data["conv"], data["tpr"]], whis=(10, 90), showfliers=True)
        ax.set_xticks([1, 2], ["conventional", "TPR"])
        ax.set(ylabel="max radial error, 51 h after t2 (m)", title="box: quartiles, whiskers: P10-P90")
        ax.grid(alpha=0.3, axis="y")
    save(fig, "montecarlo_radial51.png")


def main():
    for run in ("noise_free", "seed1"):
        series_plots(run)
    montecarlo_plot()


if __name__ == "__main__":
    main()
