"""Ship truth trajectory for drins (scenario 3: a few days at sea).

Pure numpy; uses the trajectory machinery of ``land_vehicle.py`` (planar route with smooth
raised-cosine-curvature turns, raised-cosine speed law, exact plane -> WGS-84 map).

Conventions (drins docs/conventions.md): navigation frame East-North-Up; vehicle frame
Right-Forward-Up; heading clockwise from true north in [0, 360) deg (``heading_unwrapped`` is the
continuous version and ``d_heading`` its derivative); pitch nose-up positive; roll
right-side-down positive; WGS-84; latitude/longitude in deg, height in m, v_east, v_north, v_up
in m/s; t in s from the start; every ``d_<name>`` is the exact time derivative per second.

Motion: always under way at 10-15 kn (cruise speeds drawn in 10.3-14.7 kn, changed with smooth
raised-cosine transitions of peak 0.005-0.02 m/s^2); course changes at random waypoints inside a
sea box (default East China Sea, 28.0-31.5 N, 123.3-127.5 E, 15 km margin) through turns whose
curvature is a raised-cosine bump (peak radius 800-3000 m, so yaw rate < 0.6 deg/s); heading =
course (no leeway/crab). Waves: roll = sum of 3 sinusoids with periods 8-12 s, slowly varying
amplitude (envelope depth 25 %, periods 20-60 min), bounded by 5 deg; pitch = 3 sinusoids, periods
6-8 s, bounded by 1.5 deg; heave = height about 0 (3 sinusoids, periods 6-11 s, bounded by 1 m)
with v_up = d(height)/dt exactly. The trajectory is defined for all t (speed held outside the
schedule) but designed for 0 <= t <= duration.
"""

from __future__ import annotations

import math

import numpy as np

try:
    from .land_vehicle import PlaneMap, Route, SineSum, TimeLaw, TrajectoryModel
except ImportError:  # run as a plain script / module on sys.path
    from land_vehicle import PlaneMap, Route, SineSum, TimeLaw, TrajectoryModel

KNOT = 1852.0 / 3600.0  # m/s
EAST_CHINA_SEA_BOX = (28.0, 31.5, 123.3, 127.5)  # lat_min, lat_max, lon_min, lon_max (deg)


class Ship(TrajectoryModel):
    """Ship at sea.

    Parameters
    ----------
    duration_h : run length in hours (default 72).
    seed : integer; the trajectory is a deterministic function of (all arguments, seed).
    start_lat, start_lon : start position in deg (default 30 N, 124 E, East China Sea).
    box : (lat_min, lat_max, lon_min, lon_max) the waypoints stay inside (15 km margin).
    start_heading : initial course in deg (None: towards the box centre with a random offset).
    """

    grade_pitch = False

    def __init__(self, duration_h=72.0, seed=1, start_lat=30.0, start_lon=124.0,
                 box=EAST_CHINA_SEA_BOX, start_heading=None):
        self.duration_h = float(duration_h)
        self.duration = self.duration_h * 3600.0
        self.seed = seed
        self.box = tuple(box)
        rng = np.random.default_rng(seed)
        lat_c, lon_c = 0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3])
        self.map = PlaneMap(lat_c, lon_c)
        self.start_lat, self.start_lon = start_lat, start_lon
        if not (box[0] < start_lat < box[1] and box[2] < start_lon < box[3]):
            raise ValueError("start position outside the sea box")
        self._build_law(rng)
        self._build_route(rng, start_heading)
        self._build_waves(rng)

    def _build_law(self, rng):
        T = self.duration
        v = rng.uniform(10.3, 14.7) * KNOT
        pieces, t = [], 0.0
        while t < T + 3600.0:
            d = rng.uniform(1.0, 6.0) * 3600.0
            pieces.append((d, v, v))
            t += d
            v2 = rng.uniform(10.3, 14.7) * KNOT
            tr = TimeLaw.transition(v, v2, rng.uniform(0.005, 0.02))
            pieces.append(tr)
            t += tr[0]
            v = v2
        pieces.append((3600.0, v, v))
        self.law = TimeLaw(pieces)
        self.cruise_speeds = np.array([p[1] for p in pieces if p[1] == p[2]])

    def _inside(self, p, margin):
        lat = self.map.lat0 + p[1] / self.map.rm0
        b = self.box
        x_lo, _ = self.map.to_plane(math.degrees(lat), b[2])
        x_hi, _ = self.map.to_plane(math.degrees(lat), b[3])
        _, y_lo = self.map.to_plane(b[0], b[2])
        _, y_hi = self.map.to_plane(b[1], b[2])
        return (x_lo + margin <= p[0] <= x_hi - margin) and (y_lo + margin <= p[1] <= y_hi - margin)

    def _build_route(self, rng, start_heading):
        s_need = float(self.law.eval(self.duration + 3600.0)[0]) + 20e3
        p = np.array(self.map.to_plane(self.start_lat, self.start_lon))
        wp = [p]
        if start_heading is None:
            hdg = math.atan2(-p[0], -p[1]) + rng.uniform(-0.6, 0.6)
        else:
            hdg = math.radians(start_heading)
        total = 0.0
        first = True
        while total < s_need + 10e3:
            for attempt in range(3000):
                # first leg keeps the initial course while possible; turns are at most ~115 deg
                dh = 0.0 if (first and attempt < 300) else rng.uniform(-2.0, 2.0)
                ln = rng.uniform(30e3, 120e3) if attempt < 1500 else rng.uniform(20e3, 40e3)
                h2 = hdg + dh
                q = wp[-1] + ln * np.array([math.sin(h2), math.cos(h2)])
                if self._inside(q, 15e3):
                    break
            else:
                raise ValueError("cannot place a waypoint inside the box")
            first = False
            wp.append(q)
            hdg = h2
            total += ln
        kap = 1.0 / rng.uniform(800.0, 3000.0, len(wp) - 2)
        self.route = Route(np.array(wp), kap, kappa_cap=1.0 / 500.0)
        if self.route.length < s_need:
            raise AssertionError("ship route too short")

    def _build_waves(self, rng):
        d2r = np.pi / 180.0

        def split(total, n=3):
            w = rng.uniform(0.5, 1.5, n)
            return total * w / w.sum()

        env = 0.25
        self.roll_sines = SineSum(split(5.0 / (1 + env)) * d2r, rng.uniform(8.0, 12.0, 3),
                                  rng.uniform(0, 2 * np.pi, 3), env, rng.uniform(1200, 3600, 3),
                                  rng.uniform(0, 2 * np.pi, 3))
        self.pitch_sines = SineSum(split(1.5 / (1 + env)) * d2r, rng.uniform(6.0, 8.0, 3),
                                   rng.uniform(0, 2 * np.pi, 3), env, rng.uniform(1200, 3600, 3),
                                   rng.uniform(0, 2 * np.pi, 3))
        self.heave_sines = SineSum(split(1.0 / (1 + env)), rng.uniform(6.0, 11.0, 3),
                                   rng.uniform(0, 2 * np.pi, 3), env, rng.uniform(1200, 3600, 3),
                                   rng.uniform(0, 2 * np.pi, 3))

    def _height(self, t, s, sd, sdd):
        h, hd, hdd = self.heave_sines.eval(t)
        return h, hd, hdd, None, None

    def _swing(self, t, sd, sdd):
        r, dr, _ = self.roll_sines.eval(t)
        p, dp, _ = self.pitch_sines.eval(t)
        return r, dr, p, dp
