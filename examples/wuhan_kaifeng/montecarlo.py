#!/usr/bin/env python3
"""Wuhan -> Kaifeng as statistics: a Monte Carlo of every reset method on the full 133-h route.

    .venv/bin/python examples/wuhan_kaifeng/montecarlo.py --runs 200          # sharded CLI + merge + plot
    .venv/bin/python examples/wuhan_kaifeng/montecarlo.py --replot            # plot + table from mc/*.csv

With ``mc/dask_<method>.csv`` present (``examples/dask_campaign/campaign.py out/mc/<method>.toml --runs 200
--out mc/dask_<method>.csv``), the summary also compares the co-simulation path with the CLI seed by seed.

For each method (default: conventional, tpr and the beyond-TPR tpr_lag, tpr_ls, kalman) the scenario
``montecarlo.toml`` is copied to ``out/mc/<method>.toml`` with only ``[sim.reset] method`` changed; the
seeds run as two shards in parallel (``drins montecarlo --shard 0/2`` and ``1/2``, one thread each),
``drins merge`` joins them into ``mc/<method>.csv`` (committed, a few kB). The figures are the columns
of ``drins montecarlo`` computed by the core (``drins::metrics``): ``max_radial_51h_after_t2_m`` (max
radial error over the 51 h after t2 = 76 h, i.e. 76-127 h) and ``phi_up_after_t2_arcmin`` (phi_U at the
first 60-s record at or after t2). The script writes ``mc/summary.md`` (median and P90 per method with
their bootstrap standard errors, the seed-by-seed comparison with the conventional reset, wall times) and ``wk_mc_distributions.png`` beside this file.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
DRINS = REPO / "target" / "release" / "drins"
SCENARIO = HERE / "montecarlo.toml"
MC = HERE / "mc"
METHODS = ("conventional", "tpr", "tpr_lag", "tpr_ls", "kalman")
LABELS = {"conventional": "conventional", "tpr": "TPR", "tpr_lag": "TPR + lag", "tpr_ls": "TPR least squares",
          "kalman": "Kalman"}


def quantile(values, q):
    """drins::montecarlo::quantile (linear interpolation between order statistics)."""
    v = sorted(values)
    pos = q * (len(v) - 1)
    i = int(pos)
    j = min(i + 1, len(v) - 1)
    return v[i] + (pos - i) * (v[j] - v[i])


def scenario_for(method, work):
    text = SCENARIO.read_text()
    new, n = re.subn(r'(?m)^method = "tpr"', 'method = "%s"' % method, text)
    assert n == 1, "montecarlo.toml: expected one 'method = \"tpr\"' line"
    path = work / ("%s.toml" % method)
    path.write_text(new)
    return path


def run_method(method, runs, seed_base, work, shards=2):
    """Sharded CLI: `shards` processes in parallel (one thread each), then `drins merge`."""
    sc = scenario_for(method, work)
    parts = [work / ("%s_shard%d.csv" % (method, i)) for i in range(shards)]
    t0 = time.perf_counter()
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    procs = [subprocess.Popen([str(DRINS), "montecarlo", str(sc), "--runs", str(runs), "--seed-base", str(seed_base),
                               "--threads", "1", "--shard", "%d/%d" % (i, shards), "--out", str(p)],
                              stdout=subprocess.PIPE, text=True) for i, p in enumerate(parts)]
    for p in procs:
        out, _ = p.communicate()
        if p.returncode != 0:
            raise SystemExit("drins montecarlo failed for %s" % method)
    wall = time.perf_counter() - t0
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - cpu0
    dst = MC / ("%s.csv" % method)
    subprocess.run([str(DRINS), "merge", *map(str, parts), "--out", str(dst)], check=True, stdout=subprocess.DEVNULL)
    return wall, cpu


def load(method, prefix=""):
    rows = list(csv.DictReader(open(MC / ("%s%s.csv" % (prefix, method)))))
    radial = [float(r["max_radial_51h_after_t2_m"]) for r in rows]
    phi = [abs(float(r["phi_up_after_t2_arcmin"])) for r in rows]
    return [int(r["seed"]) for r in rows], radial, phi


def bootstrap_se(values, q, draws=2000, seed=1):
    """Standard error of the q-quantile: half the central 90 % of its bootstrap distribution / 1.645."""
    import random

    rng = random.Random(seed)
    n = len(values)
    est = sorted(quantile([values[rng.randrange(n)] for _ in range(n)], q) for _ in range(draws))
    return (est[int(0.95 * draws)] - est[int(0.05 * draws)]) / (2 * 1.645)


def table(methods):
    lines = ["| method | seeds | max radial 51 h after t2: median [m] | P90 [m] | abs(phi_U) after t2: median [arcmin] | P90 [arcmin] |",
             "|---|---|---|---|---|---|"]
    for m in methods:
        seeds, radial, phi = load(m)
        cells = ["%s ± %s" % (fmt % quantile(v, q), fmt % bootstrap_se(v, q))
                 for v, fmt in ((radial, "%.0f"), (phi, "%.4f")) for q in (0.5, 0.9)]
        lines.append("| %s | %d (%d-%d) | %s |" % (LABELS[m], len(seeds), min(seeds), max(seeds), " | ".join(cells)))
    return "\n".join(lines)


def paired(methods, base="conventional"):
    """Seed by seed against `base` (the same IMU errors and fix noise in both): how often a method
    has the smaller figure, and the median ratio base/method."""
    if base not in methods:
        return ""
    ref_seeds, ref_r, ref_p = load(base)
    lines = ["| method vs %s (same seeds) | max radial smaller | median ratio %s/method | abs(phi_U) smaller | median ratio %s/method |" % (base, base, base),
             "|---|---|---|---|---|"]
    for m in methods:
        if m == base:
            continue
        seeds, r, p = load(m)
        assert seeds == ref_seeds, "%s and %s ran different seeds" % (m, base)
        n = len(seeds)
        lines.append("| %s | %d of %d | %.3f | %d of %d | %.2f |" % (
            LABELS[m], sum(a < b for a, b in zip(r, ref_r)), n, quantile([b / a for a, b in zip(r, ref_r)], 0.5),
            sum(a < b for a, b in zip(p, ref_p)), n, quantile([b / max(a, 1e-12) for a, b in zip(p, ref_p)], 0.5)))
    return "\n".join(lines)


def cosim_check(methods):
    """The same seeds through the co-simulation path (examples/dask_campaign writes mc/dask_<method>.csv):
    its median and P90, and the largest per-seed difference from the sharded CLI."""
    lines = []
    for m in methods:
        if not (MC / ("dask_%s.csv" % m)).exists():
            continue
        seeds, radial, phi = load(m, "dask_")
        cli = {s: (r, p) for s, r, p in zip(*load(m))}
        missing = [s for s in seeds if s not in cli]
        assert not missing, "dask_%s.csv has seeds the CLI did not run: %s" % (m, missing[:5])
        dr = max(abs(r - cli[s][0]) for s, r in zip(seeds, radial))
        rel = max(abs(r / cli[s][0] - 1) for s, r in zip(seeds, radial))
        dp = max(abs(p - cli[s][1]) for s, p in zip(seeds, phi))
        cr = [cli[s][0] for s in seeds]
        cp = [cli[s][1] for s in seeds]
        lines.append("| %s | %d | %.0f / %.0f | %.0f / %.0f | %.4f / %.4f | %.4f / %.4f | %.2f m (%.1e) | %.1e |" % (
            LABELS[m], len(seeds), quantile(radial, 0.5), quantile(radial, 0.9), quantile(cr, 0.5), quantile(cr, 0.9),
            quantile(phi, 0.5), quantile(phi, 0.9), quantile(cp, 0.5), quantile(cp, 0.9), dr, rel, dp))
    if not lines:
        return ""
    head = ["| method | seeds | max radial 51 h, co-simulation: median / P90 [m] | CLI [m] | abs(phi_U) after t2, co-simulation [arcmin] | CLI [arcmin] | largest per-seed difference, radial (relative) | phi_U [arcmin] |",
            "|---|---|---|---|---|---|---|---|"]
    return "\n".join(head + lines)


def plot(methods, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = {m: load(m) for m in methods}
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.8))
    for k, (i, title, unit) in enumerate(((1, "max radial error, 51 h after t2 (76-127 h)", "m"),
                                          (2, "|phi_U| just after t2", "arcmin"))):
        vals = [data[m][i] for m in methods]
        ax[k].boxplot(vals, whis=(5, 95), showfliers=True, flierprops={"markersize": 2})
        ax[k].set_xticks(range(1, len(methods) + 1), ["%s\n(%d seeds)" % (LABELS[m], len(data[m][0])) for m in methods])
        for j, v in enumerate(vals):
            ax[k].plot([j + 0.75, j + 1.25], [quantile(v, 0.9)] * 2, "r-", lw=1)
        ax[k].set_title(title)
        ax[k].set_ylabel(unit)
        ax[k].grid(alpha=0.3)
    fig.suptitle("Wuhan-Kaifeng, 133 h, 10 Hz (box: quartiles and median, whiskers 5-95 %, red: P90)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--seed-base", type=int, default=1)
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--work", type=Path, default=HERE / "out" / "mc", help="scenario copies and shard CSVs")
    ap.add_argument("--replot", action="store_true", help="no runs: table and plot from mc/*.csv of --methods")
    a = ap.parse_args(argv)
    methods = a.methods.split(",")
    MC.mkdir(exist_ok=True)
    timing_path = MC / "timing.json"
    timing = json.loads(timing_path.read_text()) if timing_path.exists() else {}
    if not a.replot:
        a.work.mkdir(parents=True, exist_ok=True)
        for m in methods:
            load_before = os.getloadavg()
            wall, cpu = run_method(m, a.runs, a.seed_base, a.work)
            t = {"runs": a.runs, "wall_s": round(wall, 1), "user_cpu_s": round(cpu, 1), "shards": 2,
                 "loadavg_before": [round(x, 2) for x in load_before],
                 "loadavg_after": [round(x, 2) for x in os.getloadavg()]}
            print("%-12s %d runs in %.0f s wall, %.0f s user CPU (2 shards)" % (m, a.runs, wall, cpu), flush=True)
            # re-read: another invocation may have written other methods meanwhile
            timing = json.loads(timing_path.read_text()) if timing_path.exists() else {}
            timing[m] = t
            timing_path.write_text(json.dumps(timing, indent=1) + "\n")
    t = table(methods) + "\n\n" + paired(methods)
    c = cosim_check(methods)
    if c:
        t += "\n\nThe same seeds through the co-simulation path (examples/dask_campaign, Trajectory.fmu -> DualAxisINS.fmu):\n\n" + c
    png = HERE / "wk_mc_distributions.png"
    plot(methods, png)
    (MC / "summary.md").write_text(t + "\n\nWall times (2 shards in parallel, one thread each):\n\n" + "\n".join(
        "- %s: %d runs, %.0f s wall, %s s user CPU, load average before %s, after %s" % (
            m, v["runs"], v["wall_s"], v.get("user_cpu_s", "?"), v["loadavg_before"], v["loadavg_after"])
        for m, v in timing.items()) + "\n")
    print(t)
    print("plot: %s" % png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
