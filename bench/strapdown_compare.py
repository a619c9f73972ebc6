"""Side-by-side: drins' strapdown vs an independent numpy strapdown integrator on the same IMU data.

This is the second of two independent references: pyins itself (PyPI name `python-ins`) is
compared in bench/pyins_compare.py; this file is a plain numpy integrator written from
Titterton & Weston / Savage without drins' code: DCM attitude (Rodrigues), ENU, WGS-84
Somigliana gravity with the free-air terms, two-sample coning and sculling, Earth and transport
rate at the previous state, trapezoidal position. It is labelled "numpy-independent" in
BENCHMARKS.md; it is NOT pyins.

    cargo bench --bench pipeline -- --dump /tmp/imu.bin --minutes 10
    cargo bench --bench pipeline -- --replay /tmp/imu.bin /tmp/drins_ideal.bin
    cargo bench --bench pipeline -- --replay /tmp/imu.bin /tmp/drins_noisy.bin --noisy
    .venv/bin/python bench/strapdown_compare.py /tmp/imu.bin /tmp/drins_ideal.bin /tmp/drins_noisy.bin
"""
import math
import sys
import time

import numpy as np

A = 6378137.0
F = 1.0 / 298.257223563
E2 = F * (2.0 - F)
OMEGA = 7.292115e-5
GE, GK, GM = 9.7803253359, 0.00193185265241, 0.00344978650684


def skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def rodrigues(phi):
    """DCM of rotation vector phi (exact, series below 1e-8 rad)."""
    t = math.sqrt(phi @ phi)
    k = skew(phi)
    if t < 1e-8:
        a, b = 1.0 - t * t / 6.0, 0.5 - t * t / 24.0
    else:
        a, b = math.sin(t) / t, (1.0 - math.cos(t)) / (t * t)
    return np.eye(3) + a * k + b * (k @ k)


def quat_to_dcm(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def integrate(hdr, inc, dt, per_s):
    """Free-inertial ENU strapdown; returns per-second rows [lat, lon, h, vE, vN, vU] and DCMs."""
    lat, lon, h = hdr[0], hdr[1], hdr[2]
    v = np.array(hdr[3:6])
    C = quat_to_dcm(hdr[6:10])
    dth_p = np.zeros(3)
    dv_p = np.zeros(3)
    rows, dcms = [], []
    for i in range(inc.shape[0]):
        dth, dv = inc[i, 0:3], inc[i, 3:6]
        sl, cl = math.sin(lat), math.cos(lat)
        w2 = 1.0 - E2 * sl * sl
        rn = A / math.sqrt(w2)
        rm = rn * (1.0 - E2) / w2
        g = GE * (1.0 + GK * sl * sl) / math.sqrt(w2)
        g *= 1.0 - 2.0 / A * (1.0 + F + GM - 2.0 * F * sl * sl) * h + 3.0 * h * h / (A * A)
        w_ie = np.array([0.0, OMEGA * cl, OMEGA * sl])
        w_en = np.array([-v[1] / (rm + h), v[0] / (rn + h), v[0] * sl / (cl * (rn + h))])
        w_in = w_ie + w_en
        # velocity: rotation + sculling in s, then to n with the half-step frame rotation
        dv_s = dv + 0.5 * np.cross(dth, dv) + (np.cross(dth_p, dv) + np.cross(dv_p, dth)) / 12.0
        dv_n = C @ dv_s
        dv_n = dv_n - 0.5 * dt * np.cross(w_in, dv_n)
        acc = np.array([0.0, 0.0, -g]) - np.cross(2.0 * w_ie + w_en, v)
        v_new = v + dv_n + acc * dt
        # position, trapezoidal
        va = 0.5 * (v + v_new)
        lat_new = lat + va[1] / (rm + h) * dt
        lon += va[0] / ((rn + h) * cl) * dt
        h += va[2] * dt
        lat = lat_new
        v = v_new
        # attitude: body rotation with coning, then navigation-frame rotation
        phi = dth + np.cross(dth_p, dth) / 12.0
        C = rodrigues(-w_in * dt) @ C @ rodrigues(phi)
        C = 1.5 * C - 0.5 * (C @ C.T) @ C  # re-orthonormalize (first order)
        dth_p, dv_p = dth, dv
        if (i + 1) % per_s == 0:
            rows.append([lat, lon, h, v[0], v[1], v[2]])
            dcms.append(C.copy())
    return np.array(rows), dcms


def att_diff(C1, C2):
    """Rotation angle between two DCMs (rad)."""
    R = C1.T @ C2
    c = max(-1.0, min(1.0, 0.5 * (np.trace(R) - 1.0)))
    s = np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) * 0.5
    return math.atan2(s, c)


def pos_diff_m(a, b):
    rm = A * (1 - E2)
    return math.sqrt(((a[0] - b[0]) * rm) ** 2 + ((a[1] - b[1]) * A * math.cos(a[0])) ** 2 + (a[2] - b[2]) ** 2)


def load_dump(path):
    """Reads a `cargo bench --bench pipeline -- --dump` file: (ticks, dt, header, records, ticks per s)."""
    raw = np.fromfile(path, dtype="<f8")
    n, dt = int(raw[0]), raw[1]
    return n, dt, raw[2:12], raw[16:].reshape(n, 22), int(round(1.0 / dt))


def main():
    dump, drins_ideal, drins_noisy = sys.argv[1], sys.argv[2], sys.argv[3]
    n, dt, hdr, recs, per_s = load_dump(dump)
    truth = recs[per_s - 1::per_s, 12:22]
    for label, cols, dpath in (("ideal", slice(0, 6), drins_ideal), ("noisy", slice(6, 12), drins_noisy)):
        inc = np.ascontiguousarray(recs[:, cols])
        t0 = time.perf_counter()
        rows, dcms = integrate(hdr, inc, dt, per_s)
        wall = time.perf_counter() - t0
        d = np.fromfile(dpath, dtype="<f8").reshape(-1, 10)
        m = min(len(d), len(rows))
        dp = max(pos_diff_m(rows[k], d[k]) for k in range(m))
        da = max(att_diff(dcms[k], quat_to_dcm(d[k, 6:10])) for k in range(m))
        dv = max(np.linalg.norm(rows[k, 3:6] - d[k, 3:6]) for k in range(m))
        tp = max(pos_diff_m(rows[k], truth[k]) for k in range(m))
        ta = max(att_diff(dcms[k], quat_to_dcm(truth[k, 6:10])) for k in range(m))
        dpt = max(pos_diff_m(d[k], truth[k]) for k in range(m))
        dat = max(att_diff(quat_to_dcm(d[k, 6:10]), quat_to_dcm(truth[k, 6:10])) for k in range(m))
        print("%s increments, %d ticks (%.1f min): numpy-independent %.0f samples/s (%.2f s)" % (label, n, n * dt / 60, n / wall, wall))
        print("  max over the run, numpy vs drins: position %.3e m, velocity %.3e m/s, attitude %.3e arcsec" % (dp, dv, da * 206264.806))
        print("  max vs truth: numpy position %.3e m, attitude %.3e arcsec; drins position %.3e m, attitude %.3e arcsec"
              % (tp, ta * 206264.806, dpt, dat * 206264.806))


if __name__ == "__main__":
    main()
