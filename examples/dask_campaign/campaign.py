"""Monte Carlo campaign of DualAxisINS.fmu instances on a dask.distributed cluster.

    .venv/bin/python examples/dask_campaign/campaign.py examples/dask_campaign/scenario.toml \\
        --runs 8 [--seed-base 1] [--scheduler tcp://host:8786] [--workers 2] [--fmu PATH]
        [--trajectory-fmu PATH] [--out runs.csv]

One task per seed (seeds seed-base .. seed-base+runs-1, as ``drins montecarlo``): the task
instantiates the FMU (FMU2Slave; extracted once per worker), sets the parameters mapped from the
scenario's ``[sim]`` table plus ``seed``, feeds it the truth -- constant inputs (velocity 0) for a
stationary ``[truth]``, the system Trajectory.fmu -> DualAxisINS.fmu for a named route
(``kind = "wuhan_kaifeng"`` or ``"ship"``) -- steps to the end at ``run.comm_step_s`` and records,
over the record points (every ``run.output_interval_s``), the max radial error and the two-fix
figures (max radial over the 51 h after t2, phi_U after t2), plus final radial error, final phi_U
and the TPR azimuth estimate. The client gathers, sorts by seed, writes the same CSV as
``drins montecarlo`` (same columns, same ``%.6f`` formatting) and prints the same statistics line.

The ``[sim]`` keys are mapped onto FMU parameters by the scenario keys the FMU states in its own
modelDescription.xml (:func:`scenario_keys`); the fix times go to the scheduled-fix slots
``reset.t1`` ... ``reset.t16`` (as many fixes as the FMU has slots).

Without ``--scheduler`` a ``LocalCluster(n_workers=2, threads_per_worker=1, processes=True)`` is
started. The FMU archive is scattered to the workers as bytes (no shared filesystem needed), and
``fmu_task.py`` is uploaded to them with ``Client.upload_file``.
"""

from __future__ import annotations

import argparse
import csv
import math
import re
import sys
import time
import tomllib
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

import fmu_task  # noqa: E402

DEFAULT_FMU = REPO / "target" / "fmu" / "DualAxisINS.fmu"
#: The system's truth FMU for named routes: beside the INS FMU unless --trajectory-fmu says otherwise.
TRAJECTORY_FMU = "Trajectory.fmu"

#: Each DualAxisINS parameter's scenario key, as the FMU's own modelDescription.xml states it at
#: the end of the variable description ("... [sim] gyro.bias_deg_per_h[0]"); drins-fmu writes the
#: key each parameter is declared with in the core's parameter table (drins::params), and its
#: tests check that a value set through the FMU lands there unchanged, so this cannot drift.
KEY_RE = re.compile(r"\[sim\] ([A-Za-z0-9_.\[\]]+)")
CHOICE_RE = re.compile(r"(\w+) = (-?\d+)")

#: [truth] kinds that are named routes of drins::truth::routes, and their trajectory.kind.
ROUTES = {"wuhan_kaifeng": 1, "ship": 2}


def scenario_keys(fmu_path):
    """{scenario key: (FMU variable name, {choice name: value} or None)} from the FMU's XML."""
    from fmpy import read_model_description

    keys = {}
    for v in read_model_description(str(fmu_path), validate=False).modelVariables:
        m = KEY_RE.search(v.description or "") if v.causality == "parameter" else None
        if m:
            rest = v.description[m.end():]
            choices = dict((a, int(b)) for a, b in CHOICE_RE.findall(rest)) if rest.startswith(":") else None
            keys[m.group(1)] = (v.name, choices)
    return keys


def _leaves(d, prefix=""):
    """(key, value) of every leaf of a [sim] table: "a.b" for tables, "a[i]" for array elements."""
    for k, v in d.items():
        key = "%s.%s" % (prefix, k) if prefix else k
        if isinstance(v, dict):
            yield from _leaves(v, key)
        elif isinstance(v, list):
            yield from _items(v, key)
        else:
            yield key, v


def _items(values, key):
    for i, v in enumerate(values):
        if isinstance(v, list):
            yield from _items(v, "%s[%d]" % (key, i))
        elif isinstance(v, dict):
            yield from _leaves(v, "%s[%d]" % (key, i))
        else:
            yield "%s[%d]" % (key, i), v


def fmu_setup(scenario: dict, fmu_path=DEFAULT_FMU):
    """(params, truth, run, trajectory, t2_s) for the FMU from a parsed scenario TOML.

    Only keys present in the scenario are set; the others keep the FMU's start values, which are
    ``SimConfig::default()`` -- the same defaults the native runner's serde fills in. ``truth`` is
    the constant input sample of a stationary scenario (else None); ``trajectory`` the
    Trajectory.fmu parameters of a named route (else None). A scenario key the FMU cannot
    represent (a CSV truth, more fixes than the FMU has slots, a custom turntable, tpr_ls/kalman
    settings, ...) is an error rather than a silent mismatch.
    """
    run = {"duration_h": 24.0, "comm_step_s": 1.0, "output_interval_s": 60.0}
    unknown = set(scenario.get("run", {})) - set(run)
    if unknown:
        raise ValueError("[run]: unknown keys %s" % sorted(unknown))
    run.update(scenario.get("run", {}))
    t = dict(scenario.get("truth", {"kind": "stationary", "latitude_deg": 30.3947, "longitude_deg": 114.3494}))
    kind = t.pop("kind", None)
    truth = trajectory = None
    if kind == "stationary":
        names = {"latitude_deg": "truth.latitude", "longitude_deg": "truth.longitude", "height_m": "truth.height",
                 "roll_deg": "truth.roll", "pitch_deg": "truth.pitch", "heading_deg": "truth.heading"}
        if set(t) - set(names):
            raise ValueError("[truth]: unknown keys %s" % sorted(set(t) - set(names)))
        truth = {k: 0.0 for k in fmu_task.TRUTH_INPUTS}  # velocity 0, height/attitude default 0
        for k, v in t.items():
            truth[names[k]] = float(v)
    elif kind in ROUTES:
        names = {"duration_h": "trajectory.duration", "seed": "trajectory.seed"}
        if set(t) - set(names):
            raise ValueError("[truth]: unknown keys %s" % sorted(set(t) - set(names)))
        # the native defaults of TruthSourceConfig (duration 0 = the route's own length, seed 1)
        trajectory = {"trajectory.kind": ROUTES[kind], "trajectory.duration": 0.0, "trajectory.seed": 1}
        trajectory.update({names[k]: v for k, v in t.items()})
    else:
        raise ValueError("the FMU campaign supports [truth] kind = \"stationary\", %s; got %r"
                         % (", ".join('"%s"' % r for r in ROUTES), kind))

    keys = scenario_keys(fmu_path)
    params = {}
    for key, value in _leaves(scenario.get("sim", {})):
        if key == "seed":
            continue  # per run
        target = keys.get(key)
        if target is None:
            raise ValueError("[sim] %s has no FMU parameter" % key)
        name, choices = target
        if choices is not None:
            if value not in choices:
                raise ValueError("[sim] %s = %r: expected one of %s" % (key, value, sorted(choices)))
            params[name] = choices[value]
        elif isinstance(value, bool):
            params[name] = value
        else:
            params[name] = float(value)
    fixes = scenario.get("sim", {}).get("reset", {}).get("fix_times_h", [])
    t2_s = float(fixes[1]) * 3600.0 if len(fixes) >= 2 else None
    return params, truth, run, trajectory, t2_s


def quantile(values, q):
    """drins::montecarlo::quantile: finite values, linear interpolation between order statistics."""
    v = sorted(x for x in values if math.isfinite(x))
    if not v:
        return float("nan")
    pos = min(max(q, 0.0), 1.0) * (len(v) - 1)
    i = math.floor(pos)
    j = min(i + 1, len(v) - 1)
    return v[i] + (pos - i) * (v[j] - v[i])


def stats_line(rows) -> str:
    radial = [r["max_radial_m"] for r in rows]
    return "max radial error: median %.1f m, 90th percentile %.1f m" % (quantile(radial, 0.5), quantile(radial, 0.9))


def _num(x):
    """Rust ``{:.6}`` of an f64 (``NaN``, ``inf``), or empty for None."""
    if x is None:
        return ""
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return "%.6f" % x


def write_csv(rows, path):
    """The CSV of ``drins montecarlo`` (Rust ``{:.6}`` and Python ``%.6f`` both round correctly)."""
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(fmu_task.COLUMNS)
        for r in rows:
            w.writerow([r["seed"]] + [_num(r[k]) for k in fmu_task.COLUMNS[1:]])


def run_campaign(scenario_path, seeds, client, fmu_path=DEFAULT_FMU, trajectory_fmu=None):
    """Runs one task per seed on ``client``; returns the rows sorted by seed (full precision)."""
    with open(scenario_path, "rb") as fh:
        scenario = tomllib.load(fh)
    params, truth, run, trajectory, t2_s = fmu_setup(scenario, fmu_path)
    client.upload_file(str(HERE / "fmu_task.py"))
    blob = client.scatter(fmu_task.fmu_blob(fmu_path), broadcast=True)
    traj = None
    if trajectory is not None:
        tpath = trajectory_fmu or Path(fmu_path).parent / TRAJECTORY_FMU
        traj = (client.scatter(fmu_task.fmu_blob(tpath), broadcast=True), trajectory)
    futures = [client.submit(fmu_task.run_seed, blob, int(s), params, truth, float(run["comm_step_s"]),
                             float(run["duration_h"]) * 3600.0, float(run["output_interval_s"]), t2_s, traj,
                             key="drins-seed-%d" % s, pure=False)
               for s in seeds]
    rows = client.gather(futures)
    return sorted(rows, key=lambda r: r["seed"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--runs", type=int, required=True)
    ap.add_argument("--seed-base", type=int, default=1)
    ap.add_argument("--scheduler", help="address of a running dask scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    ap.add_argument("--fmu", default=str(DEFAULT_FMU))
    ap.add_argument("--trajectory-fmu", help="Trajectory.fmu for named routes (default: beside --fmu)")
    ap.add_argument("--out", default="montecarlo_fmu.csv")
    a = ap.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    t0 = time.perf_counter()
    cluster = None
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        t1 = time.perf_counter()
        seeds = range(a.seed_base, a.seed_base + a.runs)
        rows = run_campaign(a.scenario, seeds, client, a.fmu, a.trajectory_fmu)
        t2 = time.perf_counter()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    write_csv(rows, a.out)
    print("runs %d (dask, %s), results in %s" % (len(rows), a.scheduler or "LocalCluster x%d" % a.workers, a.out))
    print(stats_line(rows))
    print("wall %.1f s (cluster start %.1f s, campaign %.1f s)" % (time.perf_counter() - t0, t1 - t0, t2 - t1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
