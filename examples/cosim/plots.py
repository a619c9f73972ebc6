"""Plots of a two-fix reset co-simulation, like Figs 10-14 of Zheng et al. 2015. Every error is
an FMU output (INS minus the FMU's internal truth); nothing is recomputed here."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .driver import Result
from .report import LABELS

COLORS = {"tpr": "tab:red", "conventional": "tab:blue"}


def make_plots(res: Result, out_dir, prefix, t1_h, t2_h, tail_from_h, title, start_label="start"):
    """PNGs like Figs 10-14 of Zheng et al. 2015; returns the list of paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    th = res.time / 3600.0
    tru = res.truth
    paths = []

    def save(fig, name):
        p = out_dir / ("%s_%s.png" % (prefix, name))
        fig.tight_layout()
        fig.savefig(p, dpi=110)
        plt.close(fig)
        paths.append(p)

    def vlines(ax):
        for t in (t1_h, t2_h):
            if t > 0:
                ax.axvline(t, color="0.5", ls=":", lw=1)

    # Fig 10: trajectory
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(tru["longitude"], tru["latitude"], "k-", lw=1, label="trajectory")
    ax.plot(tru["longitude"][0], tru["latitude"][0], "r*", ms=16, label=start_label)
    ax.plot(tru["longitude"][-1], tru["latitude"][-1], "bs", ms=7, label="end")
    for t, mk in ((t1_h, "^"), (t2_h, "v")):
        if t > 0:
            j = int(np.argmin(np.abs(th - t)))
            ax.plot(tru["longitude"][j], tru["latitude"][j], mk, color="tab:green", ms=9, label="fix at %.3g h" % t)
    ax.set_xlabel("longitude [deg E]")
    ax.set_ylabel("latitude [deg N]")
    ax.set_aspect(1.0 / math.cos(math.radians(float(np.mean(tru["latitude"])))), adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title + ": trajectory")
    save(fig, "trajectory")

    def two_panels(top, bottom, title_tail, name):
        """Two stacked time series (FMU outputs, arcmin), one line per run."""
        fig, axs = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
        for ax, (var, ylabel) in zip(axs, (top, bottom)):
            for run in res.runs:
                ax.plot(th, res.runs[run][var], color=COLORS.get(run), lw=0.8, label=LABELS.get(run, run))
            ax.set_ylabel(ylabel)
            vlines(ax)
            ax.grid(True, alpha=0.3)
        axs[1].set_xlabel("time [h]")
        axs[0].legend(fontsize=8)
        axs[0].set_title(title + ": " + title_tail)
        save(fig, name)

    # Fig 11: pitch and roll errors (INS - truth, arcmin)
    two_panels(("error.pitch", "pitch error [arcmin]"), ("error.roll", "roll error [arcmin]"),
               "vehicle pitch/roll errors (INS - truth, incl. encoder noise)", "pitch_roll_error")
    # Fig 11 (as in the paper): level errors phi_E, phi_N of the damped system
    two_panels(("error.phi_east", "phi_E [arcmin]"), ("error.phi_north", "phi_N [arcmin]"),
               "level attitude errors (damped)", "level_error")

    # Fig 12: azimuth error
    fig, ax = plt.subplots(figsize=(8, 4))
    for name in res.runs:
        ax.plot(th, res.runs[name]["error.phi_up"], color=COLORS.get(name), lw=1, label=LABELS.get(name, name))
    vlines(ax)
    ax.set_xlabel("time [h]")
    ax.set_ylabel("azimuth error phi_U [arcmin]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title + ": azimuth error (fixes at %.3g h and %.3g h)" % (t1_h, t2_h))
    save(fig, "azimuth_error")

    tail = th >= tail_from_h - 1e-9
    # Fig 13: latitude / longitude errors (north / east, m) in the tail
    fig, axs = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for name in res.runs:
        r = res.runs[name]
        axs[0].plot(th[tail], r["error.north"][tail], color=COLORS.get(name), lw=1, label=LABELS.get(name, name))
        axs[1].plot(th[tail], r["error.east"][tail], color=COLORS.get(name), lw=1, label=LABELS.get(name, name))
    axs[0].set_ylabel("latitude error (north) [m]")
    axs[1].set_ylabel("longitude error (east) [m]")
    axs[1].set_xlabel("time [h]")
    for ax in axs:
        ax.grid(True, alpha=0.3)
    axs[0].legend(fontsize=8)
    axs[0].set_title(title + ": position errors from %.3g h" % tail_from_h)
    save(fig, "latlon_error")

    # Fig 14: radial error in the tail
    fig, ax = plt.subplots(figsize=(8, 4))
    for name in res.runs:
        ax.plot(th[tail], res.runs[name]["error.radial"][tail], color=COLORS.get(name), lw=1, label=LABELS.get(name, name))
    ax.set_xlabel("time [h]")
    ax.set_ylabel("radial position error [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title + ": radial error from %.3g h" % tail_from_h)
    save(fig, "radial_error")
    return paths
