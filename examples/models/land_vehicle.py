"""Land-vehicle truth trajectory for drins (Wuhan -> Kaifeng field test, §5 of Zheng et al. 2015).

Pure numpy. Also holds the trajectory machinery shared with ``ship.py``.

Conventions (drins docs/conventions.md)
---------------------------------------
* navigation frame East-North-Up; vehicle frame Right-Forward-Up;
* heading clockwise from true north, reported in [0, 360) deg (``heading``) and, for
  interpolation, continuous/unwrapped (``heading_unwrapped``); ``d_heading`` is the time
  derivative of the unwrapped heading;
* pitch nose-up positive; roll right-side-down positive;
* WGS-84 (a = 6378137 m, f = 1/298.257223563); latitude/longitude in deg, height in m,
  velocities ``v_east, v_north, v_up`` in m/s, time t in s from the start of the run;
* every ``d_<name>`` is the exact time derivative of ``<name>`` per second (deg/s, m/s, m/s^2).

Construction (exact by design)
------------------------------
1. A planar route (x east, y north, metres) made of straight legs joined by smooth corner turns
   whose curvature is a raised-cosine bump in arclength, kappa(s) = (dpsi/Lt)(1 - cos 2 pi s/Lt)
   ("clothoid-like": curvature, hence yaw rate, is continuous). Positions inside a turn are
   Gauss-Legendre quadratures of (sin psi, cos psi), accurate to ~1e-12 m, so dp/ds is exactly
   the unit tangent.
2. A time law s(t) made of pieces in which the speed goes from va to vb with a raised cosine
   (cruise and stop are the special cases va = vb): speed is C1, acceleration continuous.
3. An exact map plane -> ellipsoid, L = L0 + y/R_M(L0), lambda = lambda0 + x/(R_N(L) cos L).
   Velocities are *defined* from the position derivatives, v_north = (R_M+h) dL/dt,
   v_east = (R_N+h) cos L dlambda/dt, v_up = dh/dt, so the kinematic identities hold to
   rounding. The map's small shear (|x| tan L / R, < 0.3 % for the land route) slightly changes
   speed and heading relative to the planar design; all limits are checked on the outputs.
4. Heading = atan2 of the route tangent on the ellipsoid (= atan2(v_east, v_north) when moving,
   held when stopped). Attitude swings are sums of sinusoids scaled by tanh(speed/5 m/s), so they
   vanish when stopped. Land pitch additionally contains the road grade atan(v_up/v_horizontal)
   (computed from the route tangent, so it is defined and held when stopped).
"""

from __future__ import annotations

import math

import numpy as np

# --------------------------------------------------------------------------------------------
# WGS-84
# --------------------------------------------------------------------------------------------
A_WGS84 = 6378137.0
F_WGS84 = 1.0 / 298.257223563
E2_WGS84 = F_WGS84 * (2.0 - F_WGS84)

WUHAN = (30.3947, 114.3494)  # (lat, lon) deg
KAIFENG = (34.7920, 114.3680)

KMH = 1.0 / 3.6
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(24)
_GL64_NODES, _GL64_WEIGHTS = np.polynomial.legendre.leggauss(64)


def radii(lat_rad):
    """Meridian and prime-vertical radii of curvature R_M, R_N and their d/dL (m, m/rad)."""
    s, c = np.sin(lat_rad), np.cos(lat_rad)
    w2 = 1.0 - E2_WGS84 * s * s
    w = np.sqrt(w2)
    rm = A_WGS84 * (1.0 - E2_WGS84) / (w2 * w)
    rn = A_WGS84 / w
    drm = 3.0 * A_WGS84 * (1.0 - E2_WGS84) * E2_WGS84 * s * c / (w2 * w2 * w)
    drn = A_WGS84 * E2_WGS84 * s * c / (w2 * w)
    return rm, rn, drm, drn


def _g_east(lat_rad):
    """g(L) = 1/(R_N cos L) and its first two derivatives in L."""
    s, c = np.sin(lat_rad), np.cos(lat_rad)
    w2 = 1.0 - E2_WGS84 * s * s
    w = np.sqrt(w2)
    a, e2 = A_WGS84, E2_WGS84
    g = w / (a * c)
    g1 = (1.0 - e2) * s / (a * c * c * w)
    g2 = (1.0 - e2) / (a * w) * (1.0 / c + 2.0 * s * s / c**3 + e2 * s * s / (c * w2))
    return g, g1, g2


class PlaneMap:
    """Exact map between the route plane (x east, y north; m) and (lat, lon) in radians."""

    def __init__(self, lat0_deg, lon0_deg):
        self.lat0 = math.radians(lat0_deg)
        self.lon0 = math.radians(lon0_deg)
        self.rm0 = float(radii(self.lat0)[0])

    def to_plane(self, lat_deg, lon_deg):
        lat = math.radians(lat_deg)
        y = (lat - self.lat0) * self.rm0
        x = (math.radians(lon_deg) - self.lon0) / float(_g_east(lat)[0])
        return x, y


# --------------------------------------------------------------------------------------------
# Planar route: straights + raised-cosine-curvature turns
# --------------------------------------------------------------------------------------------
def _turn_psi(sig, length, dpsi):
    """Heading offset and curvature inside a turn at arclength sig."""
    q = 2.0 * np.pi * sig / length
    off = dpsi * (sig / length - np.sin(q) / (2.0 * np.pi))
    kap = dpsi / length * (1.0 - np.cos(q))
    return off, kap


def _turn_chord(length, dpsi):
    """Chord of a turn starting at heading 0 (x = sin, y = cos integrals), GL-64."""
    u = 0.5 * length * (_GL64_NODES + 1.0)
    off, _ = _turn_psi(u, length, dpsi)
    return 0.5 * length * np.array([np.dot(_GL64_WEIGHTS, np.sin(off)), np.dot(_GL64_WEIGHTS, np.cos(off))])


class Route:
    """Planar route through waypoints, corners replaced by smooth turns.

    Corner i gets peak curvature ``kappas[i]`` (1/m); the turn length is 2|dpsi|/kappa, raised
    where needed so that its tangent length stays below 40 % of the adjacent legs (the route
    passes through the first and last waypoint exactly).
    """

    def __init__(self, waypoints, kappas, kappa_cap=1.0 / 200.0):
        wp = np.asarray(waypoints, float)
        legs = np.diff(wp, axis=0)
        leg_len = np.hypot(legs[:, 0], legs[:, 1])
        if np.any(leg_len <= 0):
            raise ValueError("repeated waypoint")
        hdg = np.arctan2(legs[:, 0], legs[:, 1])  # clockwise from north (y)
        dpsi = (np.diff(hdg) + np.pi) % (2.0 * np.pi) - np.pi
        n_c = len(dpsi)
        kappas = np.broadcast_to(np.asarray(kappas, float), (n_c,)).copy()
        tlen, tan_len = np.zeros(n_c), np.zeros(n_c)
        for i in range(n_c):
            if abs(dpsi[i]) < 1e-9:
                continue
            limit = 0.4 * min(leg_len[i], leg_len[i + 1])
            for _ in range(60):
                tlen[i] = 2.0 * abs(dpsi[i]) / kappas[i]
                ch = _turn_chord(tlen[i], dpsi[i])
                tan_len[i] = np.hypot(*ch) / (2.0 * math.cos(dpsi[i] / 2.0))
                if tan_len[i] <= limit:
                    break
                kappas[i] *= 1.1
            else:
                raise ValueError("corner %d too sharp for its legs" % i)
            if kappas[i] > kappa_cap * (1 + 1e-12):
                raise ValueError("corner %d needs curvature above cap" % i)
        self.kappas = kappas
        self.dpsi = dpsi
        # Build pieces sequentially: straight, turn, straight, ..., straight.
        kinds, s0, length, p0, psi0, dps = [], [], [], [], [], []
        pos = wp[0].copy()
        psi = hdg[0]  # unwrapped heading
        s = 0.0
        for i in range(len(legs)):
            u = np.array([math.sin(psi), math.cos(psi)])
            if i < n_c:
                target = wp[i + 1] - tan_len[i] * u
            else:
                target = wp[-1]
            lstr = float(np.dot(target - pos, u))
            if lstr < -1e-6:
                raise ValueError("negative straight length")
            lstr = max(lstr, 0.0)
            kinds.append(0); s0.append(s); length.append(lstr); p0.append(pos.copy()); psi0.append(psi); dps.append(0.0)
            pos = pos + lstr * u
            s += lstr
            if i < n_c and tlen[i] > 0:
                ch = _turn_chord(tlen[i], dpsi[i])
                c, sn = math.cos(psi), math.sin(psi)
                # rotate chord (given for heading 0) clockwise by psi
                d = np.array([ch[0] * c + ch[1] * sn, -ch[0] * sn + ch[1] * c])
                kinds.append(1); s0.append(s); length.append(tlen[i]); p0.append(pos.copy()); psi0.append(psi); dps.append(dpsi[i])
                pos = pos + d
                s += tlen[i]
                psi = psi + dpsi[i]
        self.kind = np.array(kinds)
        self.s0 = np.array(s0)
        self.length_pc = np.array(length)
        self.p0 = np.array(p0)
        self.psi0 = np.array(psi0)
        self.dpsi_pc = np.array(dps)
        self.length = s
        self.end = pos
        self.waypoints = wp

    def eval(self, s):
        """Planar position, unit tangent derivative terms, unwrapped heading and curvature at s.

        Returns x, y, x', y', x'', y'', psi, kappa (primes = d/ds). Outside [0, length] the
        first/last straight is extended.
        """
        s = np.asarray(s, float)
        idx = np.clip(np.searchsorted(self.s0, s, side="right") - 1, 0, len(self.s0) - 1)
        sig = s - self.s0[idx]
        psi = self.psi0[idx].copy()
        kap = np.zeros_like(s)
        x = self.p0[idx, 0] + sig * np.sin(psi)
        y = self.p0[idx, 1] + sig * np.cos(psi)
        tm = self.kind[idx] == 1
        if np.any(tm):
            it = idx[tm]
            L = self.length_pc[it]
            dp = self.dpsi_pc[it]
            sg = np.clip(sig[tm], 0.0, L)
            ps0 = self.psi0[it]
            off, k = _turn_psi(sg, L, dp)
            psi[tm] = ps0 + off
            kap[tm] = k
            u = 0.5 * sg[:, None] * (_GL_NODES[None, :] + 1.0)
            offn, _ = _turn_psi(u, L[:, None], dp[:, None])
            ang = ps0[:, None] + offn
            x[tm] = self.p0[it, 0] + 0.5 * sg * (np.sin(ang) @ _GL_WEIGHTS)
            y[tm] = self.p0[it, 1] + 0.5 * sg * (np.cos(ang) @ _GL_WEIGHTS)
        sp, cp = np.sin(psi), np.cos(psi)
        return x, y, sp, cp, kap * cp, -kap * sp, psi, kap


# --------------------------------------------------------------------------------------------
# Time law: raised-cosine speed pieces
# --------------------------------------------------------------------------------------------
class TimeLaw:
    """s(t) from pieces (duration, va, vb): v = va + (vb-va)(1-cos(pi tau/T))/2.

    Outside [t_start, t_end] the speed is held (va of the first / vb of the last piece).
    """

    def __init__(self, pieces, t_start=0.0):
        p = np.asarray(pieces, float).reshape(-1, 3)
        self.dur, self.va, self.vb = p[:, 0].copy(), p[:, 1].copy(), p[:, 2].copy()
        if np.any(self.dur <= 0):
            raise ValueError("non-positive piece duration")
        self.t0 = t_start + np.concatenate([[0.0], np.cumsum(self.dur)[:-1]])
        dist = self.dur * 0.5 * (self.va + self.vb)
        self.s0 = np.concatenate([[0.0], np.cumsum(dist)[:-1]])
        self.t_end = t_start + float(np.sum(self.dur))
        self.s_end = float(np.sum(dist))

    def eval(self, t):
        t = np.asarray(t, float)
        i = np.clip(np.searchsorted(self.t0, t, side="right") - 1, 0, len(self.t0) - 1)
        T, va, dv = self.dur[i], self.va[i], self.vb[i] - self.va[i]
        tau = t - self.t0[i]
        tc = np.clip(tau, 0.0, T)
        q = np.pi * tc / T
        s = self.s0[i] + va * tc + 0.5 * dv * (tc - T / np.pi * np.sin(q))
        v = va + 0.5 * dv * (1.0 - np.cos(q))
        a = 0.5 * dv * np.pi / T * np.sin(q)
        # linear extrapolation outside the piece (only happens before the first / after the last)
        s = s + v * (tau - tc)
        return s, v, a

    @staticmethod
    def transition(va, vb, a_peak):
        """Piece (duration, va, vb) whose peak acceleration is a_peak."""
        return (max(math.pi * abs(vb - va) / (2.0 * a_peak), 1e-3), va, vb)


# --------------------------------------------------------------------------------------------
# Sinusoid sums (swings, heave)
# --------------------------------------------------------------------------------------------
class SineSum:
    """f(t) = sum_k A_k (1 + e_k sin(W_k t + c_k)) sin(w_k t + p_k) and its first two derivatives."""

    def __init__(self, amps, periods, phases, env_depth=None, env_periods=None, env_phases=None):
        self.A = np.asarray(amps, float)
        self.w = 2.0 * np.pi / np.asarray(periods, float)
        self.p = np.asarray(phases, float)
        n = len(self.A)
        self.e = np.zeros(n) if env_depth is None else np.broadcast_to(np.asarray(env_depth, float), (n,))
        self.W = np.zeros(n) if env_periods is None else 2.0 * np.pi / np.asarray(env_periods, float)
        self.c = np.zeros(n) if env_phases is None else np.asarray(env_phases, float)

    def eval(self, t):
        t = np.asarray(t, float)[..., None]
        env = 1.0 + self.e * np.sin(self.W * t + self.c)
        denv = self.e * self.W * np.cos(self.W * t + self.c)
        ddenv = -self.e * self.W**2 * np.sin(self.W * t + self.c)
        sn, cs = np.sin(self.w * t + self.p), np.cos(self.w * t + self.p)
        f = np.sum(self.A * env * sn, axis=-1)
        df = np.sum(self.A * (denv * sn + env * self.w * cs), axis=-1)
        ddf = np.sum(self.A * (ddenv * sn + 2.0 * denv * self.w * cs - env * self.w**2 * sn), axis=-1)
        return f, df, ddf

    def peak_bound(self):
        return float(np.sum(np.abs(self.A) * (1.0 + np.abs(self.e))))


# --------------------------------------------------------------------------------------------
# Shared model base
# --------------------------------------------------------------------------------------------
STATE_KEYS = ("latitude", "longitude", "height", "v_east", "v_north", "v_up", "roll", "pitch", "heading")
SWING_SPEED = 5.0  # m/s, swings scale with tanh(speed / SWING_SPEED)


class TrajectoryModel:
    """Base: subclasses set self.map, self.route, self.law, self.duration and implement
    _height(t, s, sd, sdd) -> (h, hd, hdd, h_s, h_ss or None) and
    _swing(t, sd, sdd) -> (roll, d_roll, pitch, d_pitch) in rad and rad/s."""

    grade_pitch = False

    def state(self, t):
        """Truth at time(s) t [s]: dict of numpy arrays (see module docstring)."""
        t = np.asarray(t, float)
        s, sd, sdd = self.law.eval(t)
        x, y, x1, y1, x2, y2, psi_plane, _ = self.route.eval(s)
        m = self.map
        lat = m.lat0 + y / m.rm0
        lat1, lat2 = y1 / m.rm0, y2 / m.rm0
        g, g1, g2 = _g_east(lat)
        lon = m.lon0 + x * g
        lon1 = x1 * g + x * g1 * lat1
        lon2 = x2 * g + 2.0 * x1 * g1 * lat1 + x * g2 * lat1**2 + x * g1 * lat2
        h, hd, hdd, hs, hss = self._height(t, s, sd, sdd)
        rm, rn, drm, drn = radii(lat)
        sl, cl = np.sin(lat), np.cos(lat)
        latd, latdd = lat1 * sd, lat2 * sd * sd + lat1 * sdd
        lond, londd = lon1 * sd, lon2 * sd * sd + lon1 * sdd
        vn = (rm + h) * latd
        ve = (rn + h) * cl * lond
        dvn = (drm * latd + hd) * latd + (rm + h) * latdd
        dve = (drn * latd + hd) * cl * lond - (rn + h) * sl * latd * lond + (rn + h) * cl * londd
        # route tangent on the ellipsoid (per metre of planar arclength) and its time derivative
        es = (rn + h) * cl * lon1
        ns = (rm + h) * lat1
        des = (drn * latd + hd) * cl * lon1 - (rn + h) * sl * latd * lon1 + (rn + h) * cl * lon2 * sd
        dns = (drm * latd + hd) * lat1 + (rm + h) * lat2 * sd
        hh2 = es * es + ns * ns
        hdg_raw = np.arctan2(es, ns)
        corr = (hdg_raw - psi_plane + np.pi) % (2.0 * np.pi) - np.pi
        hdg_unw = psi_plane + corr
        dhdg = (des * ns - dns * es) / hh2
        roll, droll, pitch, dpitch = self._swing(t, sd, sdd)
        if self.grade_pitch:
            hn = np.sqrt(hh2)
            dhn = (es * des + ns * dns) / hn
            pitch = pitch + np.arctan2(hs, hn)
            dpitch = dpitch + (hss * sd * hn - hs * dhn) / (hn * hn + hs * hs)
        r2d = 180.0 / np.pi
        hdg_deg = hdg_unw * r2d
        out = {
            "latitude": lat * r2d, "longitude": lon * r2d, "height": h,
            "v_east": ve, "v_north": vn, "v_up": hd,
            "roll": roll * r2d, "pitch": pitch * r2d, "heading": np.mod(hdg_deg, 360.0),
            "heading_unwrapped": hdg_deg,
            "d_latitude": latd * r2d, "d_longitude": lond * r2d, "d_height": hd,
            "d_v_east": dve, "d_v_north": dvn, "d_v_up": hdd,
            "d_roll": droll * r2d, "d_pitch": dpitch * r2d, "d_heading": dhdg * r2d,
        }
        if np.ndim(out["heading"]) == 0:
            out["heading"] = np.asarray(out["heading"] % 360.0)  # guard -0.0/360.0 rounding
        else:
            out["heading"][out["heading"] >= 360.0] = 0.0
        return out

    def _motion_factor(self, sd, sdd):
        th = np.tanh(sd / SWING_SPEED)
        return th, (1.0 - th * th) * sdd / SWING_SPEED


# --------------------------------------------------------------------------------------------
# Land vehicle
# --------------------------------------------------------------------------------------------
class LandVehicle(TrajectoryModel):
    """Land vehicle from Wuhan to Kaifeng (or a nearer point on that line for short runs).

    Parameters
    ----------
    duration_h : run length in hours (default 133). The straight-line distance driven is
        D = min(20 km/h * duration_h, |Wuhan-Kaifeng|): runs of >= ~24.5 h go all the way to
        Kaifeng (always ending there exactly at t = duration), shorter runs drive a
        proportionally shorter, equally wandering route toward Kaifeng and end at the point at
        distance D along the Wuhan->Kaifeng line (``end_lat``, ``end_lon`` attributes).
    seed : integer; the trajectory is a deterministic function of (all arguments, seed).
    start, end : (lat, lon) in deg; ``end=None`` applies the rule above.
    start_height, end_height : m (defaults 25 m, 75 m; for short runs end height is pro rata).
    grade_pitch : include road grade in pitch (default True).

    The vehicle starts at rest, drives sessions at cruise speeds 30-80 km/h separated by stops
    (minutes; for runs >= 24 h one long halt per day absorbs the remaining time), and comes to
    rest at the destination exactly at t = duration. Outside [0, duration] it is parked.
    """

    grade_pitch = True

    def __init__(self, duration_h=133.0, seed=1, start=WUHAN, end=None,
                 start_height=25.0, end_height=75.0, grade_pitch=True):
        self.duration_h = float(duration_h)
        self.duration = self.duration_h * 3600.0
        self.seed = seed
        self.grade_pitch = grade_pitch
        rng = np.random.default_rng(seed)
        self.map = PlaneMap(*start)
        full = end is None
        pe_full = np.array(self.map.to_plane(*(KAIFENG if full else end)))
        d_full = float(np.hypot(*pe_full))
        if full:
            d = min(20000.0 * self.duration_h, d_full)
        else:
            d = d_full
        if d >= d_full * (1 - 1e-12):
            pe = pe_full
            self.end_lat, self.end_lon = (KAIFENG if full else end)
            h_end = end_height
        else:
            pe = pe_full * (d / d_full)
            lat_e = self.map.lat0 + pe[1] / self.map.rm0
            lon_e = self.map.lon0 + pe[0] * float(_g_east(lat_e)[0])
            self.end_lat, self.end_lon = math.degrees(lat_e), math.degrees(lon_e)
            h_end = start_height + (end_height - start_height) * d / d_full
        self.start_lat, self.start_lon = start
        self.straight_distance = d
        self._build_route(rng, pe, d)
        self._build_height(rng, start_height, h_end)
        self._build_schedule(rng)
        self._build_swings(rng)

    # ---- construction -------------------------------------------------------------------
    def _build_route(self, rng, pe, d):
        ell = float(np.clip(d / 40.0, 2500.0, 15000.0))  # mean along-track leg
        du = []
        while sum(du) < d:
            du.append(ell * rng.uniform(0.6, 1.4))
        du = np.array(du) * (d / sum(du))
        if len(du) < 3:
            du = np.full(3, d / 3.0)
        u = np.concatenate([[0.0], np.cumsum(du)])
        u[-1] = d
        w = np.concatenate([[0.0], np.cumsum(rng.normal(0.0, 0.6 * ell, len(du)))])
        w = w - (u / d) * w[-1]  # Brownian bridge: back on the line at the end
        w_max = 0.05 * d + 2.0 * ell
        dw = np.diff(w)
        fac = min(1.0, w_max / max(np.max(np.abs(w)), 1e-9),
                  float(np.min(1.2 * du / np.maximum(np.abs(dw), 1e-9))))
        w *= fac
        w[0] = w[-1] = 0.0
        b = pe / d
        p = np.array([b[1], -b[0]])
        wp = u[:, None] * b[None, :] + w[:, None] * p[None, :]
        wp[-1] = pe
        kap = 1.0 / rng.uniform(250.0, 800.0, len(wp) - 2)
        self.route = Route(wp, kap, kappa_cap=1.0 / 200.0)

    def _build_height(self, rng, h0, h1):
        self.h0, self.h1 = h0, h1
        S = self.route.length
        lam = np.array([rng.uniform(2e3, 5e3), rng.uniform(6e3, 15e3), rng.uniform(20e3, 60e3)])
        grade = np.array([rng.uniform(0.003, 0.01), rng.uniform(0.003, 0.008), rng.uniform(0.001, 0.003)])
        amp = np.minimum(grade * lam / (2.0 * np.pi), 12.0)  # a few to ~12 m each
        if S < 3.0 * lam[2]:  # short route: keep the long undulation small too
            amp[2] = min(amp[2], 5.0)
        self._hk = 2.0 * np.pi / lam
        self._ha = amp
        self._hp = rng.uniform(0, 2 * np.pi, 3)
        self._hlin = (h1 - h0 - np.sum(amp * (np.sin(self._hk * S + self._hp) - np.sin(self._hp)))) / S
        # broad rise across the middle of the route (hill country between the plains)
        self._hbump = rng.uniform(30.0, 70.0) * min(1.0, S / 200e3)
        sg = np.linspace(0.0, S, 20001)
        z = np.zeros_like(sg)
        for _ in range(50):  # keep the road at least 5 m above the ellipsoid
            hmin = float(np.min(self._height(z, sg, z, z)[0]))
            if hmin >= 5.0:
                break
            self._ha *= 0.8
            self._hlin = (h1 - h0 - np.sum(self._ha * (np.sin(self._hk * S + self._hp) - np.sin(self._hp)))) / S

    def _height(self, t, s, sd, sdd):
        S = self.route.length
        sc = np.clip(s, 0.0, S)
        sc = sc[..., None]
        ph = self._hk * sc + self._hp
        h = self.h0 + self._hlin * sc[..., 0] + np.sum(self._ha * (np.sin(ph) - np.sin(self._hp)), axis=-1)
        hs = self._hlin + np.sum(self._ha * self._hk * np.cos(ph), axis=-1)
        hss = -np.sum(self._ha * self._hk**2 * np.sin(ph), axis=-1)
        kb = np.pi / S
        sb = sc[..., 0]
        h = h + self._hbump * np.sin(kb * sb)
        hs = hs + self._hbump * kb * np.cos(kb * sb)
        hss = hss - self._hbump * kb * kb * np.sin(kb * sb)
        # parked beyond the ends of the route: height is frozen there
        outside = (s < 0.0) | (s > S)
        if np.any(outside):
            hs = np.where(outside, 0.0, hs)
            hss = np.where(outside, 0.0, hss)
        return h, hs * sd, hss * sd * sd + hs * sdd, hs, hss

    def _session(self, rng, dist):
        """Pieces of one drive session covering exactly ``dist`` metres, from rest to rest."""
        for attempt in range(200):
            m = int(np.clip(1 + dist // 12000.0, 1, 4))
            if attempt > 50:
                m = 1
            v = rng.uniform(32.0, 78.0, m) * KMH
            if attempt > 100:
                v = v * (1.0 - attempt / 250.0)
            vs = np.concatenate([[0.0], v, [0.0]])
            tr = [TimeLaw.transition(vs[j], vs[j + 1], rng.uniform(0.5, 1.2)) for j in range(m + 1)]
            tr_dist = sum(p[0] * 0.5 * (p[1] + p[2]) for p in tr)
            rem = dist - tr_dist
            if rem < 0.3 * dist:
                continue
            wts = rng.uniform(0.5, 1.5, m)
            wts /= wts.sum()
            pieces = [tr[0]]
            for j in range(m):
                pieces.append((rem * wts[j] / v[j], v[j], v[j]))
                pieces.append(tr[j + 1])
            return pieces
        raise ValueError("cannot build a session of %.0f m" % dist)

    def _build_schedule(self, rng):
        S = self.route.length
        n_sess = max(3, int(round(S / 35000.0)))
        wts = rng.uniform(0.6, 1.4, n_sess)
        dists = S * wts / wts.sum()
        sessions = [self._session(rng, di) for di in dists]
        drive_t = sum(p[0] for ses in sessions for p in ses)
        stops = rng.uniform(5.0, 30.0, n_sess) * 60.0  # stop before each session
        T = self.duration
        n_long = min(int(self.duration_h // 24.0), n_sess - 1)
        rest = T - drive_t - stops.sum()
        if T - drive_t <= 60.0 * n_sess:
            raise ValueError("duration_h=%g too short for a %.0f km route" % (self.duration_h, S / 1e3))
        if n_long > 0 and rest > 0:
            idx = np.unique(np.round(np.arange(1, n_long + 1) * n_sess / (n_long + 1)).astype(int))
            lw = rng.uniform(0.7, 1.3, len(idx))
            stops[idx] += rest * lw / lw.sum()
        else:
            stops *= (T - drive_t) / stops.sum()
        stops *= (T - drive_t) / stops.sum()  # exact fill
        pieces = []
        self.stops = []  # (t_start, t_end)
        t = 0.0
        for k in range(n_sess):
            pieces.append((stops[k], 0.0, 0.0))
            self.stops.append((t, t + stops[k]))
            t += stops[k]
            pieces.extend(sessions[k])
            t += sum(p[0] for p in sessions[k])
        self.law = TimeLaw(pieces)  # ends at T up to float rounding (~1e-10 s)
        self.cruise_speeds = np.array([p[1] for p in pieces if p[1] == p[2] and p[1] > 0])
        self.drive_time = drive_t
        # each session covers its distance exactly, so the law ends at the route's end
        err = S - self.law.s_end
        if abs(err) > 1e-3:
            raise AssertionError("time law distance mismatch %g m" % err)

    def _build_swings(self, rng):
        self.roll_sines = SineSum(rng.uniform(0.2, 0.55, 3) * np.pi / 180.0,
                                  [rng.uniform(2.0, 4.0), rng.uniform(5.0, 9.0), rng.uniform(10.0, 20.0)],
                                  rng.uniform(0, 2 * np.pi, 3))
        self.pitch_sines = SineSum(rng.uniform(0.15, 0.45, 3) * np.pi / 180.0,
                                   [rng.uniform(2.0, 3.5), rng.uniform(4.0, 8.0), rng.uniform(9.0, 20.0)],
                                   rng.uniform(0, 2 * np.pi, 3))

    def _swing(self, t, sd, sdd):
        mf, dmf = self._motion_factor(sd, sdd)
        r, dr, _ = self.roll_sines.eval(t)
        p, dp, _ = self.pitch_sines.eval(t)
        return mf * r, dmf * r + mf * dr, mf * p, dmf * p + mf * dp
