#!/usr/bin/env python3
"""DP vessel with DualAxisINS in libcosim, twice: the DP controller fed the true position, and fed
the INS's nav.x/nav.y/nav.yaw (navigation in the loop). See README.md.

    .venv/bin/python examples/dp_vessel/run.py             # 1 h simulated (needs LD_LIBRARY_PATH)
    .venv/bin/python examples/dp_vessel/run.py --hours 0.2
    .venv/bin/python examples/dp_vessel/run.py --replot   # plots + summary from out/*.csv

Builds DPVessel.fmu (pythonfmu) into examples/dp_vessel/build/, writes the two OSP systems into
build/osp_{true,nav}/, runs them in libcosim and writes out/dp_*.png and out/summary.md
(out/dp_{true,nav}.csv, every 1 s, are not committed).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import dp  # noqa: E402

SETTLED_S = 240.0  # the hold phase is counted from here (tests/python/test_dp_vessel.py: SETTLED_S)
HOLD_S = 600.0  # dp.hold_time of vessel.py
LABEL = {"true": "true position fed back", "nav": "INS nav.* fed back"}


def write_csv(path: Path, rec: dict[str, list[float]]):
    keys = list(rec)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        w.writerows(zip(*(rec[k] for k in keys)))


def read_csv(path: Path) -> dict[str, list[float]]:
    with path.open() as f:
        rows = list(csv.reader(f))
    return {k: [float(r[i]) for r in rows[1:]] for i, k in enumerate(rows[0])}


def stats(rec, t0=0.0, t1=math.inf):
    err = [e for t, e in zip(rec["time"], dp.station_error(rec)) if t0 <= t <= t1]
    return max(err), math.sqrt(sum(e * e for e in err) / len(err))


def finish(plt, fig, ax, xlabel, ylabel, title, path: Path):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True)
    ax.legend(fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plots(runs, out: Path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 7))
    r = runs["true"]
    ax.plot(r["vessel.setpoint.east"], r["vessel.setpoint.north"], "k--", lw=1, label="set point")
    for fb, c in (("true", "C0"), ("nav", "C3")):
        ax.plot(runs[fb]["vessel.lf.east"], runs[fb]["vessel.lf.north"], c, lw=1,
                label=f"vessel (low-frequency), {LABEL[fb]}")
    ax.plot(runs["nav"]["ins.nav.y"], runs["nav"]["ins.nav.x"], "C3:", lw=1,
            label="INS nav.x/nav.y, nav fed back")
    ax.set_aspect("equal", "datalim")
    finish(plt, fig, ax, "east [m]", "north [m]", "DP vessel tracks (flat NED at the origin)",
           out / "dp_tracks.png")

    fig, ax = plt.subplots(figsize=(9, 4))
    for fb, c in (("true", "C0"), ("nav", "C3")):
        t = [x / 60 for x in runs[fb]["time"]]
        ax.plot(t, dp.station_error(runs[fb]), c, lw=1, label=LABEL[fb])
    finish(plt, fig, ax, "time [min]", "|low-frequency position - set point| [m]",
           "Station-keeping / tracking error", out / "dp_station_error.png")

    fig, ax = plt.subplots(figsize=(9, 4))
    r = runs["nav"]
    t = [x / 60 for x in r["time"]]
    for k, c in (("error.north", "C0"), ("error.east", "C1"), ("error.radial", "k")):
        ax.plot(t, r["ins." + k], c, lw=1, label=k)
    dn = [a - b for a, b in zip(runs["nav"]["vessel.lf.north"], runs["true"]["vessel.lf.north"])]
    de = [a - b for a, b in zip(runs["nav"]["vessel.lf.east"], runs["true"]["vessel.lf.east"])]
    ax.plot(t, [-x for x in dn], "C0:", lw=1, label="-(north nav run - north true run)")
    ax.plot(t, [-x for x in de], "C1:", lw=1, label="-(east nav run - east true run)")
    finish(plt, fig, ax, "time [min]", "[m]",
           "INS position error (nav run) and the track offset it causes", out / "dp_ins_error.png")


def summary(runs, seconds, walls, settled_s, hold_s, out: Path):
    r, n = runs["true"], runs["nav"]
    lines = [
        "# DP vessel + DualAxisINS in libcosim (examples/dp_vessel)", "",
        f"`.venv/bin/python examples/dp_vessel/run.py --hours {seconds / 3600:g}` — "
        f"{seconds:g} s simulated at 25 Hz in libcosim, wall {walls['true']:.0f} s (true "
        f"feedback) and {walls['nav']:.0f} s (nav feedback).", "",
        "Station-keeping error = |low-frequency position - set point| (the wave motion "
        f"excluded); hold phase = {settled_s:g}-{hold_s:g} s (the mean load ramps in over the "
        f"first 30 s and the integral action has taken it by {settled_s:g} s), the waypoints "
        "follow.", "",
        "| feedback | max error, hold phase [m] | RMS error, hold phase [m] | max error, whole run "
        "[m] | RMS error, whole run [m] |",
        "|---|---|---|---|---|",
    ]
    for fb in ("true", "nav"):
        mh, rh = stats(runs[fb], settled_s, hold_s)
        ma, ra = stats(runs[fb])
        lines.append(f"| {LABEL[fb]} | {mh:.3f} | {rh:.3f} | {ma:.3f} | {ra:.3f} |")
    dn = n["vessel.lf.north"][-1] - r["vessel.lf.north"][-1]
    de = n["vessel.lf.east"][-1] - r["vessel.lf.east"][-1]
    lines += [
        "", f"At the end ({n['time'][-1]:g} s):", "",
        f"* INS error in the nav run: north {n['ins.error.north'][-1]:.2f} m, east "
        f"{n['ins.error.east'][-1]:.2f} m, radial {n['ins.error.radial'][-1]:.2f} m, heading "
        f"{n['ins.error.heading'][-1]:.3f} arcmin (true-feedback run: radial "
        f"{r['ins.error.radial'][-1]:.2f} m);",
        f"* vessel (nav run) - vessel (true run): north {dn:.2f} m, east {de:.2f} m — the vessel "
        "holds the INS's position at the set point, so it sits off by minus the INS error;",
        f"* max truth.tracking_error: {max(n['ins.truth.tracking_error']):.3g} m.",
    ]
    (out / "summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--hours", type=float, default=1.0)
    ap.add_argument("--out", type=Path, default=HERE / "out")
    ap.add_argument("--replot", action="store_true", help="plots + summary from out/*.csv")
    args = ap.parse_args()
    seconds = args.hours * 3600.0
    args.out.mkdir(parents=True, exist_ok=True)
    walls_file = args.out / "walls.csv"
    if args.replot:
        runs = {fb: read_csv(args.out / f"dp_{fb}.csv") for fb in ("true", "nav")}
        w = read_csv(walls_file)
        walls = {"true": w["true"][0], "nav": w["nav"][0]}
        plots(runs, args.out)
        summary(runs, runs["true"]["time"][-1], walls, SETTLED_S, HOLD_S, args.out)
        return
    assert dp.INS_FMU.exists(), f"{dp.INS_FMU}: build it with cargo xtask fmu"
    dp.build_vessel()
    runs, walls = {}, {}
    for fb in ("true", "nav"):
        d = dp.BUILD / f"osp_{fb}"
        dp.write_osp(d, fb)
        t0 = time.time()
        runs[fb] = dp.run_libcosim(d, seconds)
        walls[fb] = time.time() - t0
        write_csv(args.out / f"dp_{fb}.csv", runs[fb])
    write_csv(walls_file, {k: [v] for k, v in walls.items()})
    plots(runs, args.out)
    summary(runs, seconds, walls, SETTLED_S, HOLD_S, args.out)


if __name__ == "__main__":
    main()
