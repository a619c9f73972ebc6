"""Distributed Monte Carlo campaigns (examples/dask_campaign, `drins montecarlo --shard`, `drins merge`).

* A 4-seed campaign of DualAxisINS.fmu instances on a dask LocalCluster (2 worker processes, via
  examples/dask_campaign/campaign.py) gives the same per-seed metrics as the native
  `drins montecarlo` for the same seeds: the CSVs are byte-identical and the full-precision
  values (checked against `drins run`, whose results CSV writes shortest round-trip floats) are
  bit-identical, as is the statistics line. The FMU is extracted at most once per worker.
* The same with four scheduled fixes (the FMU's fix slots reset.t1..t16): byte-identical CSVs.
* A moving truth (a 2-h Wuhan-Kaifeng route) through the system Trajectory.fmu -> DualAxisINS.fmu
  agrees per seed with `drins montecarlo` to the measured tolerance (not bit-identical: the FMU
  gets the route at communication points with secant derivatives, the CLI samples it itself).
* `drins montecarlo --shard 0/3, 1/3, 2/3` merged with `drins merge` is byte-identical to the
  unsharded run and prints the same statistics; a duplicated seed is rejected by name.

Builds `drins` (cargo build --release --bin drins) and the FMU (conftest's ``fmu_path`` fixture).
Whole file: ~30 s once both are built (2-core machine shared with other jobs).
"""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CAMPAIGN = ROOT / "examples" / "dask_campaign"
SCENARIO = CAMPAIGN / "scenario.toml"
DRINS = ROOT / "target" / "release" / "drins"
sys.path.insert(0, str(CAMPAIGN))

import campaign  # noqa: E402
import fmu_task  # noqa: E402

SEEDS = [11, 12, 13, 14]


@pytest.fixture(scope="session")
def drins_bin() -> Path:
    subprocess.run(["cargo", "build", "--release", "--bin", "drins"], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    assert DRINS.exists()
    return DRINS


def drins(*args, check=True):
    p = subprocess.run([str(DRINS), *map(str, args)], cwd=ROOT, capture_output=True, text=True)
    if check:
        assert p.returncode == 0, p.stderr
    return p


def stats_line(stdout: str) -> str:
    lines = [l for l in stdout.splitlines() if l.startswith("max radial error:")]
    assert len(lines) == 1, stdout
    return lines[0]


def native_full_precision(tmp_path, seed):
    """Per-seed metrics at full precision from `drins run` (its CSV has one row per record point)."""
    text = SCENARIO.read_text()
    assert "\nseed = 1 " in text
    sc = tmp_path / ("seed%d.toml" % seed)
    sc.write_text(text.replace("\nseed = 1 ", "\nseed = %d " % seed))
    out = tmp_path / ("run%d.csv" % seed)
    drins("run", sc, "--out", out, "--quiet")
    rows = list(csv.DictReader(open(out)))
    last = rows[-1]
    return {"seed": seed,
            "max_radial_m": max(float(r["error_radial_m"]) for r in rows),
            "final_radial_m": float(last["error_radial_m"]),
            "final_phi_up_arcmin": float(last["error_phi_up_arcmin"]),
            "tpr_azimuth_estimate_arcmin": float(last["tpr_azimuth_estimate_arcmin"]),
            # drins::metrics with t2 = 1.2 h: the first record at or after t2; the 51-h window covers the run
            "phi_up_after_t2_arcmin": next(float(r["error_phi_up_arcmin"]) for r in rows
                                           if float(r["time_h"]) * 3600.0 >= 1.2 * 3600.0 - 1e-6),
            "max_radial_51h_after_t2_m": max(float(r["error_radial_m"]) for r in rows
                                             if float(r["time_h"]) * 3600.0 >= 1.2 * 3600.0 - 1e-6),
            "resets": int(last["reset_count"])}


def test_dask_fmu_campaign_matches_native(tmp_path, drins_bin, fmu_path):
    from dask.distributed import Client, LocalCluster

    native_csv = tmp_path / "native.csv"
    p = drins("montecarlo", SCENARIO, "--runs", len(SEEDS), "--seed-base", SEEDS[0], "--threads", 1,
              "--out", native_csv)
    native_stats = stats_line(p.stdout)

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        rows = campaign.run_campaign(SCENARIO, SEEDS, client, fmu_path)
        extractions = client.run(fmu_task.extraction_count)
    assert [r["seed"] for r in rows] == SEEDS
    # the FMU archive is extracted at most once per worker process, however many tasks it ran
    assert len(extractions) == 2 and all(n <= 1 for n in extractions.values()), extractions
    assert sum(extractions.values()) >= 1

    fmu_csv = tmp_path / "fmu.csv"
    campaign.write_csv(rows, fmu_csv)
    assert fmu_csv.read_text() == native_csv.read_text()
    assert campaign.stats_line(rows) == native_stats

    # bit-identical, not just equal to 6 decimals
    for r in rows:
        n = native_full_precision(tmp_path, r["seed"])
        assert n["resets"] == 2
        for k in ("max_radial_m", "final_radial_m", "final_phi_up_arcmin", "tpr_azimuth_estimate_arcmin"):
            assert r[k] == n[k], (r["seed"], k, r[k], n[k])
        # the drins run CSV has time_h, not the exact record times: these two only to its precision
        assert abs(r["phi_up_after_t2_arcmin"] - n["phi_up_after_t2_arcmin"]) < 1e-12
        assert abs(r["max_radial_51h_after_t2_m"] - n["max_radial_51h_after_t2_m"]) < 1e-9
    # the scenario is not degenerate: noise and the alignment error make the seeds differ
    assert len({r["max_radial_m"] for r in rows}) == len(rows)
    assert all(r["tpr_azimuth_estimate_arcmin"] is not None for r in rows)


def scenario_variant(tmp_path, name, replacements):
    text = SCENARIO.read_text()
    for a, b in replacements:
        assert a in text, a
        text = text.replace(a, b)
    path = tmp_path / name
    path.write_text(text)
    return path


def dask_and_native(tmp_path, scenario, seeds, fmu_path):
    from dask.distributed import Client, LocalCluster

    native_csv = tmp_path / ("native_%s.csv" % scenario.stem)
    drins("montecarlo", scenario, "--runs", len(seeds), "--seed-base", seeds[0], "--threads", 1, "--out", native_csv)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        rows = campaign.run_campaign(scenario, seeds, client, fmu_path)
    fmu_csv = tmp_path / ("fmu_%s.csv" % scenario.stem)
    campaign.write_csv(rows, fmu_csv)
    return rows, native_csv, fmu_csv


def test_any_number_of_fixes_is_bit_identical(tmp_path, drins_bin, fmu_path):
    """Four scheduled fixes (Kalman reset at each) through the FMU's fix slots reset.t1..t4."""
    sc = scenario_variant(tmp_path, "four_fixes.toml", [('method = "tpr"', 'method = "kalman"'),
                                                         ("fix_times_h = [0.5, 1.2]", "fix_times_h = [0.3, 0.8, 1.2, 1.7]"),
                                                         ("fix_noise_m = 0.0", "fix_noise_m = 3.0")])
    params, _, _, _, t2_s = campaign.fmu_setup(campaign.tomllib.loads(sc.read_text()), fmu_path)
    assert [params["reset.t%d" % k] for k in (1, 2, 3, 4)] == [0.3, 0.8, 1.2, 1.7] and t2_s == 0.8 * 3600.0
    rows, native_csv, fmu_csv = dask_and_native(tmp_path, sc, [3, 4], fmu_path)
    assert fmu_csv.read_text() == native_csv.read_text()
    assert len({r["final_radial_m"] for r in rows}) == 2


#: Per-seed agreement of the FMU system (Trajectory.fmu -> DualAxisINS.fmu, secant input
#: derivatives) with `drins montecarlo` on a moving truth: the internal truths differ between the
#: communication points (see fmu_task's docstring), so not bit-identical. Measured on this 2-h
#: route at 10 Hz, seeds 21-26: radial figures within 0.19 m (of 130-1100 m), phi_U and the TPR
#: estimate within 5e-4 arcmin.
MOVING_ATOL_RADIAL_M = 0.5
MOVING_ATOL_PHI_ARCMIN = 1.5e-3


def test_moving_truth_through_the_system_agrees_with_native(tmp_path, drins_bin, fmu_path):
    sc = scenario_variant(tmp_path, "moving.toml", [
        ('kind = "stationary"        # constant truth; the FMU gets the same constant inputs, velocity 0',
         'kind = "wuhan_kaifeng"\nduration_h = 2.0\nseed = 1'),
        ("latitude_deg = 30.3947\nlongitude_deg = 114.3494\nheight_m = 0.0\nroll_deg = 0.0\npitch_deg = 0.0\n"
         "heading_deg = 0.0\n", ""),
        ("imu_rate_hz = 20.0", "imu_rate_hz = 10.0"),
        ("fix_noise_m = 0.0", "fix_noise_m = 3.0")])
    _, truth, _, trajectory, _ = campaign.fmu_setup(campaign.tomllib.loads(sc.read_text()), fmu_path)
    assert truth is None and trajectory == {"trajectory.kind": 1, "trajectory.duration": 2.0, "trajectory.seed": 1}
    seeds = [21, 22, 23]
    rows, native_csv, _ = dask_and_native(tmp_path, sc, seeds, fmu_path)
    native = list(csv.DictReader(open(native_csv)))
    assert [int(n["seed"]) for n in native] == seeds
    for r, n in zip(rows, native):
        for k in ("max_radial_m", "final_radial_m", "max_radial_51h_after_t2_m"):
            assert abs(r[k] - float(n[k])) <= MOVING_ATOL_RADIAL_M, (r["seed"], k, r[k], n[k])
        for k in ("final_phi_up_arcmin", "phi_up_after_t2_arcmin", "tpr_azimuth_estimate_arcmin"):
            assert abs(r[k] - float(n[k])) <= MOVING_ATOL_PHI_ARCMIN, (r["seed"], k, r[k], n[k])
    # the seeds differ far more than the two paths do
    spread = max(float(n["final_radial_m"]) for n in native) - min(float(n["final_radial_m"]) for n in native)
    assert spread > 100 * max(abs(r["final_radial_m"] - float(n["final_radial_m"])) for r, n in zip(rows, native))


def test_unmappable_scenarios_are_named(fmu_path):
    with pytest.raises(ValueError, match="fix_times_h\\[16\\]"):
        campaign.fmu_setup({"sim": {"reset": {"fix_times_h": [float(k) for k in range(1, 18)]}}}, fmu_path)
    with pytest.raises(ValueError, match="csv"):
        campaign.fmu_setup({"truth": {"kind": "csv", "path": "x.csv"}}, fmu_path)
    with pytest.raises(ValueError, match="ls_fixes"):
        campaign.fmu_setup({"sim": {"reset": {"ls_fixes": 3}}}, fmu_path)


def test_campaign_script_end_to_end(tmp_path, fmu_path):
    out = tmp_path / "c.csv"
    p = subprocess.run([sys.executable, str(CAMPAIGN / "campaign.py"), str(SCENARIO), "--runs", "2",
                        "--seed-base", "5", "--fmu", str(fmu_path), "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "max radial error: median" in p.stdout
    rows = list(csv.reader(open(out)))
    assert rows[0] == list(fmu_task.COLUMNS) and [r[0] for r in rows[1:]] == ["5", "6"]


def test_sharded_merge_equals_unsharded(tmp_path, drins_bin):
    runs, base = 7, 3
    full = tmp_path / "full.csv"
    full_stats = stats_line(drins("montecarlo", SCENARIO, "--runs", runs, "--seed-base", base, "--out", full).stdout)
    shards = []
    for i in range(3):
        s = tmp_path / ("shard%d.csv" % i)
        drins("montecarlo", SCENARIO, "--runs", runs, "--seed-base", base, "--shard", "%d/3" % i, "--out", s)
        shards.append(s)
    merged = tmp_path / "merged.csv"
    # shards given out of order: merge sorts by seed
    p = drins("merge", shards[2], shards[0], shards[1], "--out", merged)
    assert merged.read_bytes() == full.read_bytes()
    assert stats_line(p.stdout) == full_stats
    assert [r[0] for r in csv.reader(open(merged))][1:] == [str(s) for s in range(base, base + runs)]


def test_merge_rejects_duplicate_seed(tmp_path, drins_bin):
    a = tmp_path / "a.csv"
    drins("montecarlo", SCENARIO, "--runs", 2, "--seed-base", 40, "--out", a)
    b = tmp_path / "b.csv"
    drins("montecarlo", SCENARIO, "--runs", 2, "--seed-base", 41, "--out", b)
    p = drins("merge", a, b, "--out", tmp_path / "m.csv", check=False)
    assert p.returncode != 0
    assert "seed 41" in p.stderr and "a.csv" in p.stderr and "b.csv" in p.stderr, p.stderr
    p = drins("merge", "--out", tmp_path / "m.csv", check=False)
    assert p.returncode != 0
