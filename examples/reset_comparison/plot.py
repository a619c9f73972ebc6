#!/usr/bin/env python3
"""Figures of the reset comparison (reads the CSVs of `cargo run --release --example reset_comparison`).

    MPLBACKEND=Agg .venv/bin/python examples/reset_comparison/plot.py [--out DIR] [--fig-dir DIR]

Writes (into --fig-dir, default examples/reset_comparison/), for whatever inputs exist in --out:
  stationary_phi_up.png        phi_U vs time, every method, noise-free §4.3 run
  stationary_mc_radial.png     box plots of the MC max radial error (6/27/51 h after t2) per method
  stationary_mc_phi_up.png     histogram-like strip of the MC residual phi_U just after t2
  wuhan_kaifeng_radial.png     Wuhan-Kaifeng (seed 1, 200 Hz) radial error after t2 per method
  wuhan_kaifeng_mc_radial.png  box plots of the Wuhan-Kaifeng MC max radial error after t2
"""

from __future__ import annotations

import argparse
import csv
import os
from collections import defaultdict
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
METHODS = ["conventional", "tpr", "tpr_lag", "tpr_ls", "kalman"]
COLORS = {"conventional": "tab:blue", "tpr": "tab:red", "tpr_lag": "tab:orange", "tpr_ls": "tab:green",
          "kalman": "tab:purple"}
STYLES = {"conventional": "-", "tpr": "-", "tpr_lag": "--", "tpr_ls": ":", "kalman": "-"}
DPI = 100


def read(path: Path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = defaultdict(lambda: defaultdict(list))
    for r in rows:
        for k, v in r.items():
            if k != "method":
                out[r["method"]][k].append(float(v))
    return {m: {k: np.array(v) for k, v in d.items()} for m, d in out.items()}


def save(fig, path: Path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print("wrote %s (%.0f kB)" % (path, path.stat().st_size / 1024))


def phi_up_plot(series, path, t1, t2, title):
    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for m in METHODS:
        if m in series:
            s = series[m]
            a.plot(s["time_h"], s["phi_up_arcmin"], STYLES[m], color=COLORS[m], lw=1.2, label=m)
            b.plot(s["time_h"], s["phi_up_arcmin"], STYLES[m], color=COLORS[m], lw=1.2, label=m)
    for ax in (a, b):
        for t in (t1, t2):
            ax.axvline(t, color="0.5", lw=0.8, ls="--")
        ax.grid(alpha=0.3)
        ax.set_ylabel("φ_U [arcmin]")
    a.set_title(title)
    a.legend(ncol=5, fontsize=8, loc="upper right")
    b.set_ylim(-0.15, 0.15)
    b.set_title("zoom", fontsize=9)
    b.set_xlabel("time [h]")
    save(fig, path)


def box_plot(mc, cols, labels, path, title):
    fig, axes = plt.subplots(1, len(cols), figsize=(3.2 * len(cols), 4.2), squeeze=False)
    for ax, c, lab in zip(axes[0], cols, labels):
        data = [mc[m][c] for m in METHODS if m in mc]
        names = [m for m in METHODS if m in mc]
        bp = ax.boxplot(data, whis=(5, 95), showfliers=True, flierprops={"markersize": 2}, patch_artist=True)
        for patch, m in zip(bp["boxes"], names):
            patch.set_facecolor(COLORS[m])
            patch.set_alpha(0.5)
        ax.set_xticks(range(1, len(names) + 1), names, rotation=35, fontsize=8)
        ax.set_title(lab, fontsize=10)
        ax.set_ylabel("max radial error [m]")
        ax.grid(alpha=0.3, axis="y")
    n = len(next(iter(mc.values()))["seed"])
    fig.suptitle("%s (%d seeds per method; whiskers 5-95 %%)" % (title, n), fontsize=10)
    save(fig, path)


def phi_hist(mc, path, title):
    fig, ax = plt.subplots(figsize=(8, 3.8))
    allv = np.concatenate([mc[m]["phi_after_arcmin"] for m in METHODS if m in mc])
    bins = np.linspace(np.percentile(allv, 0.5), np.percentile(allv, 99.5), 41)
    for m in METHODS:
        if m in mc:
            v = mc[m]["phi_after_arcmin"]
            ax.hist(v, bins=bins, histtype="step", color=COLORS[m], lw=1.4,
                    label="%s (mean %+.3f', std %.3f')" % (m, v.mean(), v.std(ddof=1)))
    if "kalman" in mc and np.isfinite(mc["kalman"]["sigma_arcmin"][0]):
        ax.set_title("%s; Kalman reported σ = %.3f'" % (title, mc["kalman"]["sigma_arcmin"][0]), fontsize=10)
    else:
        ax.set_title(title, fontsize=10)
    ax.set_xlabel("φ_U just after t₂ [arcmin]")
    ax.set_ylabel("seeds")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    save(fig, path)


def radial_plot(series, path, t2, title):
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for m in METHODS:
        if m in series:
            s = series[m]
            k = s["time_h"] >= t2
            ax.plot(s["time_h"][k], s["radial_m"][k], STYLES[m], color=COLORS[m], lw=1.2, label=m)
    ax.set_xlabel("time [h]")
    ax.set_ylabel("radial error [m]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(ncol=5, fontsize=8)
    save(fig, path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=HERE / "out", help="directory with the example's CSVs")
    ap.add_argument("--fig-dir", type=Path, default=HERE)
    a = ap.parse_args(argv)
    a.fig_dir.mkdir(parents=True, exist_ok=True)
    p = a.out / "stationary_noise_free_series.csv"
    if p.exists():
        phi_up_plot(read(p), a.fig_dir / "stationary_phi_up.png", 17, 21,
                    "§4.3 stationary, noise-free: azimuth error φ_U (fixes at 17 h, 21 h)")
    p = a.out / "stationary_montecarlo.csv"
    if p.exists():
        mc = read(p)
        box_plot(mc, ["max_radial_6h_m", "max_radial_27h_m", "max_radial_51h_m"],
                 ["6 h after t₂", "27 h after t₂", "51 h after t₂"], a.fig_dir / "stationary_mc_radial.png",
                 "§4.3 stationary Monte Carlo: max radial error")
        phi_hist(mc, a.fig_dir / "stationary_mc_phi_up.png", "§4.3 stationary Monte Carlo: residual azimuth")
    p = a.out / "wuhan_kaifeng_seed1_series.csv"
    if p.exists():
        radial_plot(read(p), a.fig_dir / "wuhan_kaifeng_radial.png", 76,
                    "Wuhan → Kaifeng, seed 1, 200 Hz: radial error after t₂ = 76 h")
    p = a.out / "wuhan_kaifeng_montecarlo.csv"
    if p.exists():
        box_plot(read(p), ["max_radial_6h_m", "max_radial_27h_m", "max_radial_to_end_m"],
                 ["6 h after t₂", "27 h after t₂", "t₂ → end (57 h)"], a.fig_dir / "wuhan_kaifeng_mc_radial.png",
                 "Wuhan → Kaifeng Monte Carlo (50 Hz): max radial error")


if __name__ == "__main__":
    main()
