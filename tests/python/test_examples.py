"""End-to-end tests of the co-simulation examples (examples/wuhan_kaifeng, examples/ship).

Shortened runs of both examples go through fmpy's FMU2Slave loop against the built
DualAxisINS.fmu (the ``fmu_path`` session fixture of conftest.py runs ``cargo xtask fmu``):
they write their CSVs, PNGs and summary, the FMU's internal truth tracks the model
(``truth.tracking_error`` < 1 cm at every step) and the truth fed to the FMU is continuous and
within the vehicle's limits. Whole file: ~15-30 s.
"""

from __future__ import annotations

import csv
import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
EX = ROOT / "examples"
sys.path.insert(0, str(EX))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import test_models as tm  # noqa: E402  (model-check helpers: kinematics, KNOT, KEYS)
from cosim import cosimulate  # noqa: E402
from models import LandVehicle, Ship  # noqa: E402


def _load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


wk = _load("wk_run", EX / "wuhan_kaifeng" / "run.py")
ship_run = _load("ship_run", EX / "ship" / "run.py")

PNG_SUFFIXES = ("trajectory", "pitch_roll_error", "level_error", "azimuth_error", "latlon_error", "radial_error")


def _check_outputs(out, prefix, csv_prefix, res, hours, record_every=60.0):
    for m in ("tpr", "conventional"):
        p = out / ("%s_%s.csv" % (csv_prefix, m))
        assert p.exists() and p.stat().st_size > 0, p
        with open(p) as fh:
            rows = list(csv.reader(fh))
        header, data = rows[0], np.array(rows[1:], float)
        assert data.shape[0] == int(round(hours * 3600 / record_every)) + 1
        for col in ("time_h", "truth.latitude", "error.radial", "error.phi_up", "tpr.azimuth_estimate",
                    "reset.count", "truth.tracking_error_max"):
            assert col in header, col
        assert np.all(np.isfinite(data))
        # the FMU's internal truth tracks the model at every step (max per record interval)
        assert data[:, header.index("truth.tracking_error_max")].max() < 0.01
        assert data[-1, header.index("reset.count")] == 2
    for s in PNG_SUFFIXES:
        p = out / ("%s_%s.png" % (prefix, s))
        assert p.exists() and p.stat().st_size > 5000, p
    md = (out / "summary.md").read_text()
    assert "| TPR |" in md and "| conventional reset |" in md
    assert max(res.max_tracking_error.values()) < 0.01


def _check_same_until_first_fix(res, t1_h):
    th = res.time / 3600.0
    before = th < t1_h - 1e-6
    a, b = res.runs["tpr"], res.runs["conventional"]
    np.testing.assert_array_equal(a["error.radial"][before], b["error.radial"][before])
    assert np.all(a["reset.count"][before] == 0)


def _check_continuity(s, t):
    dt = np.diff(t)
    for k in tm.KEYS:
        kk = "heading_unwrapped" if k == "heading" else k
        jump = np.abs(np.diff(s[kk]))
        bound = np.maximum(np.abs(s["d_" + k][1:]), np.abs(s["d_" + k][:-1])) * dt
        slack = 0.05 * np.abs(s["d_" + k]).max() * dt + 1e-9
        assert np.all(jump <= bound * 1.05 + slack), k


# ---------------------------------------------------------------------------------------------
def test_wuhan_kaifeng_short_run_end_to_end(fmu_path, fmu_log, tmp_path):
    hours = 2.0
    res, rows = wk.main(["--quick", "--out", str(tmp_path), "--no-progress", "--fmu", str(fmu_path)],
                        callbacks=fmu_log.register())
    t1, t2 = wk.fix_times(hours)
    assert t1 == pytest.approx(72 / 133 * 2) and t2 - t1 == pytest.approx(0.45)
    _check_outputs(tmp_path, "wk", "wuhan_kaifeng", res, hours)
    _check_same_until_first_fix(res, t1)
    # the TPR instance corrected its heading at t2 by its estimate; the conventional one did not
    th = res.time / 3600.0
    tpr, conv = res.runs["tpr"], res.runs["conventional"]
    j = np.flatnonzero(th > t2)[0]
    est = tpr["tpr.azimuth_estimate"][-1]
    assert est != 0.0 and conv["tpr.azimuth_estimate"][-1] == 0.0
    jump = (tpr["error.phi_up"][j] - conv["error.phi_up"][j])
    assert jump == pytest.approx(-est, abs=0.05)
    # the truth the driver recorded is the model's; the INS stays within a few km of it
    assert np.abs(tpr["ins.latitude"] - res.truth["latitude"]).max() < 0.05
    assert len(rows) == 2


def test_land_vehicle_truth_fed_to_the_fmu_is_continuous_and_within_limits():
    m = LandVehicle(duration_h=2.0, seed=1)  # the numpy example model (run.py --vehicle python)
    t = np.arange(0.0, m.duration + 1e-9, 0.1)
    s = m.state(t)
    _check_continuity(s, t)
    v, a_long, yaw, a_lat = tm.kinematics(s)
    assert v.max() <= 80 / 3.6 * 1.005
    assert np.abs(a_long).max() <= 1.5
    assert np.abs(yaw).max() <= 10.0
    assert np.abs(a_lat).max() <= 3.0
    assert v.max() > 20 / 3.6  # it does drive
    # the driver's secant slopes over 1 s are the chord of the exact model
    k = np.arange(0.0, m.duration, 1.0)
    a, b = m.state(k), m.state(k + 1.0)
    assert np.abs(b["latitude"] - a["latitude"]).max() < 1e-3  # < ~100 m per step


def test_ship_short_run_end_to_end(fmu_path, fmu_log, tmp_path):
    hours = 1.5
    res, rows = ship_run.main(["--hours", str(hours), "--out", str(tmp_path), "--no-progress",
                               "--fmu", str(fmu_path)], callbacks=fmu_log.register())
    t1, t2 = ship_run.fix_times(hours)
    _check_outputs(tmp_path, "ship", "ship", res, hours)
    _check_same_until_first_fix(res, t1)
    th = res.time / 3600.0
    # external fixes: the resets happened at the communication points of the fixes
    cnt = res.runs["conventional"]["reset.count"]
    assert cnt[th < t1 - 1e-6].max() == 0 and cnt[(th > t1 + 1e-6) & (th < t2 - 1e-6)].min() == 1
    assert res.runs["tpr"]["tpr.azimuth_estimate"][-1] != 0.0
    # metrics.* (drins::metrics, fed by the FMU at every communication point): the point of the
    # second external fix is observed after the fix, so phi_U "after t2" is the corrected heading
    # error (the record at t2 itself was read before the fix was taken)
    tpr = res.runs["tpr"]
    j2 = int(np.flatnonzero(np.abs(th - t2) < 1e-6)[0])
    after = tpr["metrics.phi_up_after_t2"][-1]
    assert after == pytest.approx(tpr["error.phi_up"][j2 + 1], abs=0.03)  # 60 s later
    assert tpr["error.phi_up"][j2] - after == pytest.approx(tpr["tpr.azimuth_estimate"][-1], abs=0.01)
    assert tpr["metrics.phi_up_before_t2"][-1] == pytest.approx(tpr["error.phi_up"][j2], abs=0.01)
    assert tpr["metrics.max_radial_after_t2"][-1] == pytest.approx(np.max(tpr["error.radial"][j2 + 1:]), rel=0.05)


def test_ship_truth_fed_to_the_fmu_is_continuous_and_within_limits():
    m = Ship(duration_h=1.5, seed=1)
    t = np.arange(0.0, m.duration + 1e-9, 0.1)
    s = m.state(t)
    _check_continuity(s, t)
    v, a_long, yaw, a_lat = tm.kinematics(s)
    kn = v / tm.KNOT
    assert kn.min() >= 10.0 and kn.max() <= 15.0
    assert np.abs(yaw).max() <= 1.0
    assert np.abs(a_long).max() <= 0.05
    assert np.abs(s["roll"]).max() <= 5.0 and np.abs(s["pitch"]).max() <= 1.5
    assert np.abs(s["height"]).max() <= 1.0
    # the log reference the example feeds is truth x 1.005 + current
    ve, vn = ship_run.log_reference(s, t)
    np.testing.assert_allclose(ve - s["v_east"] * 1.005, ship_run.CURRENT[0], atol=1e-12)
    np.testing.assert_allclose(vn - s["v_north"] * 1.005, ship_run.CURRENT[1], atol=1e-12)


def test_driver_derivative_modes_tracking_error(fmu_path, fmu_log):
    """Secant slopes (default) land the FMU's linear extrapolation on the truth; the model's
    exact derivatives leave the a h^2 / 2 extrapolation error, which truth.tracking_error shows."""
    m = LandVehicle(duration_h=2.0, seed=1)
    t0 = m.stops[1][1]  # the start of the second drive session: accelerating
    cb = fmu_log.register()
    out = {}
    for d in ("secant", "exact"):
        res = cosimulate(_Shifted(m, t0), {"a": {}}, t_end=600.0, derivatives=d, progress=False,
                         record_every=60.0, fmu_path=fmu_path, callbacks=cb)
        out[d] = res.max_tracking_error["a"]
    assert out["secant"] < 1e-4
    assert out["exact"] > 10 * out["secant"] and out["exact"] > 1e-3


def test_driver_instances_on_threads_give_the_same_records(fmu_path, fmu_log):
    """Two instances stepped on two threads see the same calls in the same order as on one:
    every recorded output, fixes and the damping reference included, is the same bit for bit."""
    from cosim import gps_fixes

    m = LandVehicle(duration_h=2.0, seed=1)
    cb = fmu_log.register()
    configs = {"tpr": {"reset.method": 2}, "conventional": {"reset.method": 1}}
    fixes = gps_fixes(m, [300.0, 2700.0], seed=5)  # Δ = 0.67 h: TPR accepts the pair
    runs = {}
    for threads in (1, 2):
        res = cosimulate(m, configs, t_end=3600.0, record_every=60.0, fmu_path=fmu_path, callbacks=cb,
                         fixes=fixes, reference=lambda st, t: (st["v_east"], st["v_north"]),
                         progress=False, threads=threads)
        assert res.timing["threads"] == threads
        runs[threads] = res.runs
    for name in configs:
        for k, v in runs[1][name].items():
            assert v.tobytes() == runs[2][name][k].tobytes(), (name, k)
    assert runs[1]["tpr"]["reset.count"][-1] == 2


class _Shifted:
    """The model seen from t0 on (t = 0 of the run is t0 of the model)."""

    def __init__(self, m, t0):
        self.m, self.t0 = m, t0

    def state(self, t):
        return self.m.state(np.asarray(t, float) + self.t0)


wk_mc = _load("wk_montecarlo", EX / "wuhan_kaifeng" / "montecarlo.py")


def test_wuhan_kaifeng_statistics_in_the_readme_are_computed_from_the_committed_runs():
    """The 200-seed tables of examples/wuhan_kaifeng/README.md are what montecarlo.py computes from
    the per-seed CSVs in mc/ (the sharded CLI's and the dask campaign's), not typed in."""
    readme = (EX / "wuhan_kaifeng" / "README.md").read_text()
    table = wk_mc.table(wk_mc.METHODS)
    paired = wk_mc.paired(wk_mc.METHODS)
    cosim = wk_mc.cosim_check(wk_mc.METHODS)
    for t in (table, paired, cosim):
        assert t and t in readme, t[:200]
    for m in wk_mc.METHODS:
        seeds, radial, phi = wk_mc.load(m)
        assert seeds == list(range(1, 201)) and len(radial) == len(phi) == 200, m
    # the co-simulation path covers TPR and conventional, for the same seeds
    rows = cosim.splitlines()[2:]
    assert [r.split(" | ")[:2] for r in rows] == [["| conventional", "200"], ["| TPR", "200"]], rows


def test_wuhan_kaifeng_quantile_matches_the_core_definition():
    """montecarlo.py's quantile is drins::montecarlo::quantile (linear between order statistics)."""
    v = [3.0, 1.0, 4.0, 1.5, 9.0]
    assert wk_mc.quantile(v, 0.5) == 3.0
    assert wk_mc.quantile(v, 0.0) == 1.0 and wk_mc.quantile(v, 1.0) == 9.0
    assert abs(wk_mc.quantile(v, 0.9) - (4.0 + 0.6 * 5.0)) < 1e-12
