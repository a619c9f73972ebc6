"""Tests of the pure-numpy truth models in examples/models (land vehicle, ship).

Run: python -m pytest tests/python/test_models.py -q   (needs numpy + pytest only)
"""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
from models import LandVehicle, Ship, truth_table  # noqa: E402

KEYS = ("latitude", "longitude", "height", "v_east", "v_north", "v_up", "roll", "pitch", "heading")
A, F = 6378137.0, 1.0 / 298.257223563
E2 = F * (2 - F)
KNOT = 1852.0 / 3600.0
WUHAN = (30.3947, 114.3494)
KAIFENG = (34.7920, 114.3680)


def radii(lat_deg):
    s = np.sin(np.radians(lat_deg))
    w = np.sqrt(1 - E2 * s * s)
    return A * (1 - E2) / w**3, A / w


def dist_m(lat1, lon1, lat2, lon2):
    rm, rn = radii(lat1)
    dn = np.radians(lat2 - lat1) * rm
    de = np.radians(lon2 - lon1) * rn * np.cos(np.radians(lat1))
    return np.hypot(dn, de)


def kinematics(s):
    """Horizontal speed, along-track accel, yaw rate (deg/s) and lateral accel from outputs."""
    v = np.hypot(s["v_east"], s["v_north"])
    a_long = (s["v_east"] * s["d_v_east"] + s["v_north"] * s["d_v_north"]) / np.maximum(v, 1e-12)
    a_long = np.where(v > 1e-9, a_long, np.hypot(s["d_v_east"], s["d_v_north"]))
    yaw = s["d_heading"]
    a_lat = v * np.radians(yaw)
    return v, a_long, yaw, a_lat


def intervals(mask):
    """(start, end) index pairs of runs of True."""
    m = np.concatenate([[False], mask, [False]]).astype(int)
    d = np.diff(m)
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def dominant_period(x, dt):
    x = x - x.mean()
    spec = np.abs(np.fft.rfft(x * np.hanning(len(x))))
    f = np.fft.rfftfreq(len(x), dt)
    return 1.0 / f[1:][np.argmax(spec[1:])]


# ---------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def land_full():
    return LandVehicle()


@pytest.fixture(scope="module")
def land_short():
    m = LandVehicle(duration_h=2.0, seed=1)
    t = np.arange(0.0, m.duration + 1e-9, 0.1)
    return m, t, m.state(t)


@pytest.fixture(scope="module")
def ship():
    m = Ship(duration_h=72.0, seed=1)
    t = np.arange(0.0, m.duration + 1e-9, 1.0)
    return m, t, m.state(t)


# ---------------------------------------------------------------------------------------------
# land vehicle
def test_land_full_route_wuhan_to_kaifeng(land_full):
    m = land_full
    T = 133 * 3600.0
    assert m.duration == T
    s = m.state(np.array([0.0, T]))
    assert dist_m(s["latitude"][0], s["longitude"][0], *WUHAN) < 1e-3
    assert dist_m(s["latitude"][1], s["longitude"][1], *KAIFENG) < 1.0
    v = np.hypot(s["v_east"], s["v_north"])
    assert np.all(v < 1e-9)
    # road-like: several tens of waypoints, legs of a few km to tens of km, longer than the line
    wp = m.route.waypoints
    legs = np.hypot(*np.diff(wp, axis=0).T)
    assert len(wp) >= 30
    assert legs.min() > 1500.0 and legs.max() < 40e3
    assert 1.05 < m.route.length / m.straight_distance < 1.5
    # parked just before the end and still there afterwards; route never strays far
    t = np.arange(0.0, T + 1.0, 10.0)
    st = m.state(t)
    assert st["latitude"].min() >= WUHAN[0] - 0.2 and st["latitude"].max() <= KAIFENG[0] + 1e-9
    assert np.all(np.abs(st["longitude"] - 114.36) < 0.5)
    # long halts (overnight) and short stops both present
    spd = np.hypot(st["v_east"], st["v_north"])
    stops = [(t[b - 1] - t[a]) for a, b in intervals(spd < 1e-9)]
    assert sum(d > 6 * 3600 for d in stops) >= 4
    assert sum(d < 3600 for d in stops) >= 4
    assert 5 < m.drive_time / 3600 < 20


def test_land_full_route_limits(land_full):
    m = land_full
    t = np.arange(0.0, m.duration, 0.5)
    s = m.state(t)
    v, a_long, yaw, a_lat = kinematics(s)
    moving = v > 0.0
    assert v.max() <= 80 / 3.6 * 1.005
    assert np.abs(a_long).max() <= 1.5
    assert np.abs(yaw).max() <= 10.0
    assert np.abs(a_lat).max() <= 3.0
    assert np.abs(s["roll"]).max() <= 2.0
    assert 0.0 < s["height"].min() and s["height"].max() < 300.0
    grade = s["v_up"][moving] / v[moving]
    assert np.abs(grade).max() < 0.06
    # most of the moving time is at 30-80 km/h
    frac = np.mean((v[moving] >= 30 / 3.6) & (v[moving] <= 80 / 3.6 * 1.005))
    assert frac > 0.85
    assert np.all((m.cruise_speeds >= 30 / 3.6) & (m.cruise_speeds <= 80 / 3.6))


def test_land_short_run(land_short):
    m, t, s = land_short
    assert dist_m(s["latitude"][0], s["longitude"][0], *WUHAN) < 1e-3
    assert dist_m(s["latitude"][-1], s["longitude"][-1], m.end_lat, m.end_lon) < 1.0
    # the short run heads for Kaifeng: its end lies on the Wuhan-Kaifeng line, ~40 km away
    assert 30e3 < dist_m(*WUHAN, m.end_lat, m.end_lon) < 50e3
    v, a_long, yaw, a_lat = kinematics(s)
    assert v[0] == 0.0 and v[-1] < 1e-9
    # stops: at least two interior halts of >= 60 s
    halts = [(a, b) for a, b in intervals(v < 1e-9) if a > 0 and b < len(t) and t[b - 1] - t[a] >= 60]
    assert len(halts) >= 2
    # heading held and roll/pitch swings absent while stopped
    for a, b in intervals(v < 1e-9):
        assert np.ptp(s["heading_unwrapped"][a:b]) < 1e-9
        assert np.all(s["roll"][a:b] == 0.0)
        assert np.ptp(s["pitch"][a:b]) < 1e-9
    # turns, accelerations
    turns = [(a, b) for a, b in intervals(np.abs(yaw) > 0.5)]
    assert len(turns) >= 5
    assert np.abs(a_long).max() > 0.4
    assert np.abs(a_lat).max() > 0.3
    # limits
    assert v.max() <= 80 / 3.6 * 1.005
    assert np.abs(a_long).max() <= 1.5
    assert np.abs(yaw).max() <= 10.0
    assert np.abs(a_lat).max() <= 3.0


def test_land_swings(land_short):
    m, t, s = land_short
    v, *_ = kinematics(s)
    mv = v > 25 / 3.6
    roll = s["roll"][mv]
    assert 0.5 <= np.abs(roll).max() <= 2.0
    swing_pitch = s["pitch"] - np.degrees(np.arctan2(s["v_up"], v))
    assert 0.3 <= np.abs(swing_pitch[mv]).max() <= 2.0
    # periods: the dominant period of the longest moving stretch lies in 2-20 s
    a, b = max(intervals(mv), key=lambda ab: ab[1] - ab[0])
    assert (b - a) * 0.1 > 600
    assert 2.0 <= dominant_period(s["roll"][a:b], 0.1) <= 20.0
    assert 2.0 <= dominant_period(swing_pitch[a:b], 0.1) <= 20.0


def test_land_heading_velocity_consistency(land_short):
    _, _, s = land_short
    v = np.hypot(s["v_east"], s["v_north"])
    mv = v > 0.1
    hd = np.degrees(np.arctan2(s["v_east"], s["v_north"])) % 360.0
    err = (s["heading"] - hd + 180.0) % 360.0 - 180.0
    assert np.abs(err[mv]).max() < 1e-6
    assert np.all((s["heading"] >= 0.0) & (s["heading"] < 360.0))
    np.testing.assert_allclose(np.mod(s["heading_unwrapped"], 360.0), s["heading"], atol=1e-9)


# ---------------------------------------------------------------------------------------------
# both models: kinematic identities, derivatives, continuity, determinism
@pytest.fixture(scope="module", params=["land", "ship"])
def model_dense(request, land_short, ship):
    if request.param == "land":
        return land_short
    m, _, _ = ship
    t = np.arange(0.0, 4 * 3600.0, 0.1)  # dense: 4 h of the ship
    return m, t, m.state(t)


def test_position_velocity_identities(model_dense):
    _, _, s = model_dense
    rm, rn = radii(s["latitude"])
    h = s["height"]
    lat_rate = np.degrees(s["v_north"] / (rm + h))
    lon_rate = np.degrees(s["v_east"] / ((rn + h) * np.cos(np.radians(s["latitude"]))))
    for got, want in ((s["d_latitude"], lat_rate), (s["d_longitude"], lon_rate), (s["d_height"], s["v_up"])):
        scale = np.abs(want).max()
        assert np.all(np.abs(got - want) <= 1e-6 * np.abs(want) + 1e-12 * scale)


def _random_times(m, rng, n=400):
    t = rng.uniform(0.0, m.duration, n)
    if getattr(m, "stops", None):  # land: half the samples while driving
        drive = [(b, a2) for (_, b), (a2, _) in zip(m.stops, m.stops[1:] + [(m.duration, None)])]
        k = rng.integers(0, len(drive), n // 2)
        lo = np.array([drive[i][0] for i in k])
        hi = np.array([drive[i][1] for i in k])
        t[: n // 2] = lo + rng.uniform(0, 1, n // 2) * (hi - lo)
    return t


@pytest.mark.parametrize("name", ["land", "ship"])
def test_derivatives_match_central_differences(name, land_short, ship):
    """Analytic d_<key> vs central differences of the state with step dt = 0.01 s.

    The 4th-order central stencil is used because the plain 2-point one has a truncation error
    of (omega dt)^2 / 6 = 1.6e-4 for the 2-s land swing periods, above the 1e-4 target. Tolerance:
    1e-4 of |d| plus 1e-5 of the derivative's range (for samples near a zero crossing).
    """
    m = land_short[0] if name == "land" else ship[0]
    rng = np.random.default_rng(123)
    t = _random_times(m, rng)
    dt = 0.01
    st = {j: m.state(t + j * dt) for j in (-2, -1, 0, 1, 2)}
    for k in KEYS:
        kk = "heading_unwrapped" if k == "heading" else k
        fd = (st[-2][kk] - 8 * st[-1][kk] + 8 * st[1][kk] - st[2][kk]) / (12 * dt)
        fd2 = (st[1][kk] - st[-1][kk]) / (2 * dt)
        d = st[0]["d_" + k]
        scale = np.abs(d).max()
        assert scale > 0, k
        err = np.abs(fd - d)
        assert np.all(err <= 1e-4 * (np.abs(d) + 0.1 * scale)), (k, (err / (np.abs(d) + 0.1 * scale)).max())
        # the plain 2-point difference agrees to its truncation error
        assert np.all(np.abs(fd2 - d) <= 1e-3 * (np.abs(d) + 0.1 * scale)), k


def test_continuity(model_dense):
    _, t, s = model_dense
    dt = np.diff(t)
    for k in KEYS:
        kk = "heading_unwrapped" if k == "heading" else k
        jump = np.abs(np.diff(s[kk]))
        bound = np.maximum(np.abs(s["d_" + k][1:]), np.abs(s["d_" + k][:-1])) * dt
        slack = 0.05 * np.abs(s["d_" + k]).max() * dt + 1e-9
        assert np.all(jump <= bound * 1.05 + slack), k


def test_determinism_by_seed():
    t = np.linspace(0, 2 * 3600.0, 7001)
    a, b, c = LandVehicle(2.0, seed=7).state(t), LandVehicle(2.0, seed=7).state(t), LandVehicle(2.0, seed=8).state(t)
    for k in KEYS:
        np.testing.assert_array_equal(a[k], b[k])
    assert not np.allclose(a["latitude"], c["latitude"])
    t = np.linspace(0, 6 * 3600.0, 7001)
    a, b, c = Ship(6.0, seed=7).state(t), Ship(6.0, seed=7).state(t), Ship(6.0, seed=8).state(t)
    for k in KEYS:
        np.testing.assert_array_equal(a[k], b[k])
    assert not np.allclose(a["roll"], c["roll"])


def test_scalar_time_and_truth_table(land_short):
    m, _, _ = land_short
    s = m.state(1234.5)
    assert all(np.ndim(s[k]) == 0 for k in KEYS)
    t = np.arange(0.0, m.duration, 1.0)
    tab = truth_table(m, t)
    assert tab.dtype.names == ("time",) + tuple("truth." + k for k in KEYS)
    assert all(tab.dtype[n] == np.float64 for n in tab.dtype.names)
    st = m.state(t)
    np.testing.assert_array_equal(tab["truth.latitude"], st["latitude"])
    np.testing.assert_array_equal(tab["truth.heading"], st["heading_unwrapped"])
    assert np.abs(np.diff(tab["truth.heading"])).max() < 10.0  # continuous, no 360 wraps
    with pytest.raises(ValueError):
        truth_table(m, [0.0, 0.0])


# ---------------------------------------------------------------------------------------------
# ship
def test_ship_start_and_stays_at_sea(ship):
    m, t, s = ship
    assert dist_m(s["latitude"][0], s["longitude"][0], 30.0, 124.0) < 1e-3
    lat0, lat1, lon0, lon1 = m.box
    assert lat0 <= s["latitude"].min() and s["latitude"].max() <= lat1
    assert lon0 <= s["longitude"].min() and s["longitude"].max() <= lon1
    # the box is open sea: west of it lies the Zhoushan archipelago (< 123.0 E), east Ryukyu
    assert lon0 >= 123.0 and lon1 <= 128.0 and lat1 <= 32.0


def test_ship_speed_course_limits(ship):
    m, t, s = ship
    v, a_long, yaw, a_lat = kinematics(s)
    kn = v / KNOT
    assert kn.min() >= 10.0 and kn.max() <= 15.0
    assert np.abs(yaw).max() <= 1.0
    assert np.abs(a_long).max() <= 0.05
    # course and speed changes present
    assert len(intervals(np.abs(yaw) > 0.05)) >= 5
    assert np.ptp(s["heading_unwrapped"]) > 90.0
    assert np.ptp(kn) > 1.5


def test_ship_waves(ship):
    m, t, s = ship
    roll, pitch, h = s["roll"], s["pitch"], s["height"]
    assert 3.0 <= np.abs(roll).max() <= 5.0
    assert 0.7 <= np.abs(pitch).max() <= 1.5
    assert 0.5 <= np.abs(h).max() <= 1.0
    seg = slice(0, 3 * 3600)  # 3 h at 1 s
    assert 8.0 <= dominant_period(roll[seg], 1.0) <= 12.0
    assert 6.0 <= dominant_period(pitch[seg], 1.0) <= 8.0
    # mean period between upward zero crossings of roll
    up = np.flatnonzero((roll[:-1] < 0) & (roll[1:] >= 0))
    assert 7.5 <= np.mean(np.diff(t[up])) <= 12.5
    # slowly varying amplitude: hourly maxima differ
    hourly = np.abs(roll[: 72 * 3600].reshape(72, 3600)).max(axis=1)
    assert np.ptp(hourly) > 0.3
