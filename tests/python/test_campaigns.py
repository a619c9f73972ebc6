"""Distributed Monte Carlo campaigns (examples/dask_campaign, `drins montecarlo --shard`, `drins merge`).

* A 4-seed campaign of DualAxisINS.fmu instances on a dask LocalCluster (2 worker processes, via
  examples/dask_campaign/campaign.py) gives the same per-seed metrics as the native
  `drins montecarlo` for the same seeds: the CSVs are byte-identical and the full-precision
  values (checked against `drins run`, whose results CSV writes shortest round-trip floats) are
  bit-identical, as is the statistics line. The FMU is extracted at most once per worker.
* `drins montecarlo --shard 0/3, 1/3, 2/3` merged with `drins merge` is byte-identical to the
  unsharded run and prints the same statistics; a duplicated seed is rejected by name.

Builds `drins` (cargo build --release --bin drins) and the FMU (conftest's ``fmu_path`` fixture).
Whole file: ~10 s once both are built.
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
    # the scenario is not degenerate: noise and the alignment error make the seeds differ
    assert len({r["max_radial_m"] for r in rows}) == len(rows)
    assert all(r["tpr_azimuth_estimate_arcmin"] is not None for r in rows)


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
