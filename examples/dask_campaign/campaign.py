"""Monte Carlo campaign of DualAxisINS.fmu instances on a dask.distributed cluster.

    .venv/bin/python examples/dask_campaign/campaign.py examples/dask_campaign/scenario.toml \\
        --runs 8 [--seed-base 1] [--scheduler tcp://host:8786] [--workers 2] [--fmu PATH] [--out runs.csv]

One task per seed (seeds seed-base .. seed-base+runs-1, as ``drins montecarlo``): the task
instantiates the FMU (FMU2Slave; extracted once per worker), sets the parameters mapped from the
scenario's ``[sim]`` table plus ``seed``, holds the stationary truth inputs constant (velocity 0),
steps to the end at ``run.comm_step_s`` and records max radial error over the record points
(every ``run.output_interval_s``), final radial error, final phi_U and the TPR azimuth estimate.
The client gathers, sorts by seed, writes the same CSV as ``drins montecarlo`` (same columns, same
``%.6f`` formatting) and prints the same statistics line.

Without ``--scheduler`` a ``LocalCluster(n_workers=2, threads_per_worker=1, processes=True)`` is
started. The FMU archive is scattered to the workers as bytes (no shared filesystem needed), and
``fmu_task.py`` is uploaded to them with ``Client.upload_file``.
"""

from __future__ import annotations

import argparse
import csv
import math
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

SCHEMES = {"none": 0, "single_axis_4": 1, "dual_axis_16": 2}
METHODS = {"none": 0, "conventional": 1, "tpr": 2, "tpr_lag": 3, "tpr_ls": 4, "kalman": 5}

# scenario [sim] key path -> FMU parameter name (or a list for 3-vectors: sensor x, y, z).
SIM_TO_FMU = {
    ("imu_rate_hz",): "imu.rate",
    ("gyro", "bias_sigma_deg_per_h"): "gyro.bias_sigma",
    ("gyro", "arw_deg_per_sqrt_h"): "gyro.arw",
    ("gyro", "scale_factor_sigma_ppm"): "gyro.scale_factor_sigma",
    ("gyro", "misalignment_sigma_arcsec"): "gyro.misalignment_sigma",
    ("gyro", "g_sensitivity_sigma_deg_per_h_per_g"): "gyro.g_sensitivity_sigma",
    ("gyro", "bias_deg_per_h"): ["gyro.bias_x", "gyro.bias_y", "gyro.bias_z"],
    ("gyro", "gm_sigma_deg_per_h"): "gyro.gm_sigma",
    ("gyro", "gm_tau_s"): "gyro.gm_tau",
    ("accel", "bias_sigma_ug"): "accel.bias_sigma",
    ("accel", "vrw_ug_per_sqrt_hz"): "accel.vrw",
    ("accel", "scale_factor_sigma_ppm"): "accel.scale_factor_sigma",
    ("accel", "misalignment_sigma_arcsec"): "accel.misalignment_sigma",
    ("accel", "bias_ug"): ["accel.bias_x", "accel.bias_y", "accel.bias_z"],
    ("accel", "gm_sigma_ug"): "accel.gm_sigma",
    ("accel", "gm_tau_s"): "accel.gm_tau",
    ("turntable", "scheme"): "turntable.scheme",
    ("turntable", "rate_deg_per_s"): "turntable.rate",
    ("turntable", "accel_deg_per_s2"): "turntable.accel",
    ("turntable", "dwell_s"): "turntable.dwell",
    ("turntable", "encoder_noise_arcsec"): "turntable.encoder_noise",
    ("align", "error_east_arcmin"): "align.error_east",
    ("align", "error_north_arcmin"): "align.error_north",
    ("align", "error_up_arcmin"): "align.error_up",
    ("damping", "enabled"): "damping.enabled",
    ("damping", "ratio"): "damping.ratio",
    ("damping", "height_noise_m"): "damping.height_noise",
    ("damping", "vertical_time_constant_s"): "damping.vertical_time_constant",
    ("damping", "log", "scale_factor_ppm"): "damping.log_scale_factor",
    ("damping", "log", "bias_east_mps"): "damping.log_bias_east",
    ("damping", "log", "bias_north_mps"): "damping.log_bias_north",
    ("damping", "log", "noise_mps"): "damping.log_noise",
    ("reset", "method"): "reset.method",
    ("reset", "fix_noise_m"): "fix.noise",
    # ("reset", "fix_times_h") -> reset.t1 / reset.t2, handled below
}


def _leaves(d, prefix=()):
    for k, v in d.items():
        if isinstance(v, dict):
            yield from _leaves(v, prefix + (k,))
        else:
            yield prefix + (k,), v


def fmu_setup(scenario: dict):
    """(params, truth inputs, run) for the FMU from a parsed scenario TOML.

    Only keys present in the scenario are set; the others keep the FMU's start values, which are
    ``SimConfig::default()`` -- the same defaults the native runner's serde fills in. A scenario key
    the FMU cannot represent (a non-stationary truth, more than two fixes, a custom turntable,
    tpr_ls/kalman settings, ...) is an error rather than a silent mismatch.
    """
    run = {"duration_h": 24.0, "comm_step_s": 1.0, "output_interval_s": 60.0}
    unknown = set(scenario.get("run", {})) - set(run)
    if unknown:
        raise ValueError("[run]: unknown keys %s" % sorted(unknown))
    run.update(scenario.get("run", {}))
    t = dict(scenario.get("truth", {"kind": "stationary", "latitude_deg": 30.3947, "longitude_deg": 114.3494}))
    if t.pop("kind", None) != "stationary":
        raise ValueError("the FMU campaign supports only [truth] kind = \"stationary\"")
    names = {"latitude_deg": "truth.latitude", "longitude_deg": "truth.longitude", "height_m": "truth.height",
             "roll_deg": "truth.roll", "pitch_deg": "truth.pitch", "heading_deg": "truth.heading"}
    if set(t) - set(names):
        raise ValueError("[truth]: unknown keys %s" % sorted(set(t) - set(names)))
    truth = {k: 0.0 for k in fmu_task.TRUTH_INPUTS}  # velocity 0, height/attitude default 0
    for k, v in t.items():
        truth[names[k]] = float(v)

    params = {}
    for path, value in _leaves(scenario.get("sim", {})):
        if path == ("seed",):
            continue  # per run
        if path == ("reset", "fix_times_h"):
            if len(value) > 2 or any(x <= 0 for x in value):
                raise ValueError("the FMU has two scheduled fixes (reset.t1, reset.t2 > 0); got %s" % value)
            for name, x in zip(("reset.t1", "reset.t2"), value):
                params[name] = float(x)
            continue
        target = SIM_TO_FMU.get(path)
        if target is None:
            raise ValueError("[sim] %s has no FMU parameter" % ".".join(path))
        if isinstance(target, list):
            for name, x in zip(target, value, strict=True):
                params[name] = float(x)
        elif path == ("turntable", "scheme"):
            params[target] = SCHEMES[value]
        elif path == ("reset", "method"):
            params[target] = METHODS[value]
        elif isinstance(value, bool):
            params[target] = value
        else:
            params[target] = float(value)
    return params, truth, run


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


def write_csv(rows, path):
    """The CSV of ``drins montecarlo`` (Rust ``{:.6}`` and Python ``%.6f`` both round correctly)."""
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(fmu_task.COLUMNS)
        for r in rows:
            tpr = r["tpr_azimuth_estimate_arcmin"]
            w.writerow([r["seed"], "%.6f" % r["max_radial_m"], "%.6f" % r["final_radial_m"],
                        "%.6f" % r["final_phi_up_arcmin"], "" if tpr is None else "%.6f" % tpr])


def run_campaign(scenario_path, seeds, client, fmu_path=DEFAULT_FMU):
    """Runs one task per seed on ``client``; returns the rows sorted by seed (full precision)."""
    with open(scenario_path, "rb") as fh:
        scenario = tomllib.load(fh)
    params, truth, run = fmu_setup(scenario)
    client.upload_file(str(HERE / "fmu_task.py"))
    blob = client.scatter(fmu_task.fmu_blob(fmu_path), broadcast=True)
    futures = [client.submit(fmu_task.run_seed, blob, int(s), params, truth, float(run["comm_step_s"]),
                             float(run["duration_h"]) * 3600.0, float(run["output_interval_s"]),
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
        rows = run_campaign(a.scenario, seeds, client, a.fmu)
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
