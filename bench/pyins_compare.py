"""Side-by-side: drins' strapdown vs pyins' (python-ins 1.0.1) on the same IMU increments.

pyins is published on PyPI as **python-ins**. It is not a project dependency: install it into a
throwaway venv and run this file with that interpreter (pyins is imported at run time only):

    python3 -m venv /tmp/pyins_venv && /tmp/pyins_venv/bin/pip install python-ins==1.0.1
    cargo bench --bench pipeline -- --dump /tmp/imu.bin --minutes 10
    cargo bench --bench pipeline -- --replay /tmp/imu.bin /tmp/drins_ideal.bin
    cargo bench --bench pipeline -- --replay /tmp/imu.bin /tmp/drins_noisy.bin --noisy
    /tmp/pyins_venv/bin/python bench/pyins_compare.py /tmp/imu.bin /tmp/drins_ideal.bin /tmp/drins_noisy.bin

Conventions. drins: navigation frame ENU, increments in the sensor frame s, q_s_n maps s -> ENU,
lat/lon in rad, velocity [vE, vN, vU]. pyins: NED, lat/lon in degrees, velocity [VN, VE, VD],
attitude `mat_nb` (body -> NED) with roll/pitch/heading = scipy `from_euler('xyz', rph,
degrees=True)`, i.e. C_b^n = Rz(heading) Ry(pitch) Rx(roll). pyins' body frame is taken to be drins'
s frame itself (any right-handed frame works), so the increments are passed unchanged and
C_s^NED = C_ENU^NED C_s^ENU with C_ENU^NED = [[0,1,0],[1,0,0],[0,0,-1]].

pyins' `Integrator.integrate` applies no coning/sculling: those (two-sample, the same form as
drins' `mechanization::update`: theta = dth + dth_prev x dth / 12, dv + dth x dv / 2 +
(dth_prev x dv + dv_prev x dth) / 12) are applied by `strapdown.compute_increments_from_imu(imu,
'increment')`, which is therefore called first, with a zero "before" sample (drins starts with zero
previous increments). Its dt column (diff of the time index) is then overwritten with the exact dt.

Timing: `Integrator.integrate` only (it includes pyins' per-call DataFrame assembly and the
matrix -> roll/pitch/heading conversion of every tick); the first call compiles the numba kernel,
so it is timed on a 1000-tick slice with a fresh Integrator and reported separately; then the median
of 5 runs on the whole data, each with a fresh Integrator. `compute_increments_from_imu` (numpy,
vectorized) and the bare numba kernel are timed too, for the split.

Attitude is compared from pyins' own DCMs (`Integrator.mat_nb`), not through roll/pitch/heading.
As a diagnostic, pyins' kernel is also run with its gravity replaced by drins' (WGS-84 Somigliana
with the full free-air terms; pyins uses only (1 - 2h/a)): that run shows how much of the
pyins-drins difference is the gravity model.
"""
import math
import sys
import time
import types

import numpy as np

from strapdown_compare import load_dump  # the dump format, read in one place

A = 6378137.0
F = 1.0 / 298.257223563
E2 = F * (2.0 - F)
GM_RATIO = 0.00344978650684
R2AS = 206264.80624709636
C_ENU_NED = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # also NED -> ENU


def quat_to_dcm(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def att_diff(C1, C2):
    """Rotation angle between two DCMs (rad); atan2 form, accurate for tiny angles."""
    R = C1.T @ C2
    c = 0.5 * (np.trace(R) - 1.0)
    s = 0.5 * np.linalg.norm([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return math.atan2(s, c)


def pos_diff_m(a, b):
    """a, b: [lat rad, lon rad, h m]; metres (local flat approximation, fine at these sizes)."""
    sl = math.sin(a[0])
    w2 = 1.0 - E2 * sl * sl
    rn = A / math.sqrt(w2)
    rm = rn * (1.0 - E2) / w2
    return math.sqrt(((a[0] - b[0]) * (rm + a[2])) ** 2 + ((a[1] - b[1]) * (rn + a[2]) * math.cos(a[0])) ** 2
                     + (a[2] - b[2]) ** 2)


class PyinsRun:
    def __init__(self, lla_deg, vel_ned, mat_nb):
        self.lla = lla_deg   # (m, 3) lat deg, lon deg, alt m
        self.vel = vel_ned   # (m, 3) VN, VE, VD
        self.mat = mat_nb    # (m, 3, 3) body (= s) -> NED

    def rows_drins(self):
        """[lat rad, lon rad, h, vE, vN, vU] and C_s^ENU per row."""
        k = np.column_stack([np.deg2rad(self.lla[:, 0]), np.deg2rad(self.lla[:, 1]), self.lla[:, 2],
                             self.vel[:, 1], self.vel[:, 0], -self.vel[:, 2]])
        return k, np.einsum("ij,njk->nik", C_ENU_NED, self.mat)


def main():
    dump, drins_ideal, drins_noisy = sys.argv[1], sys.argv[2], sys.argv[3]

    import numba
    import pandas as pd
    import pyins
    from pyins import strapdown, transform, _numba_integrate
    from pyins.util import TRAJECTORY_COLS

    n, dt, hdr, recs, per_s = load_dump(dump)

    # --- initial state in pyins' conventions
    C_s_enu = quat_to_dcm(hdr[6:10])
    C_s_ned = C_ENU_NED @ C_s_enu
    rph0 = transform.mat_to_rph(C_s_ned)
    rt = att_diff(transform.mat_from_rph(rph0), C_s_ned)
    pva0 = pd.Series([math.degrees(hdr[0]), math.degrees(hdr[1]), hdr[2], hdr[4], hdr[3], -hdr[5], *rph0],
                     index=TRAJECTORY_COLS)
    from importlib.metadata import version
    print("python-ins %s (pyins.__version__ %s), numba %s; initial roll/pitch/heading %.6f %.6f %.6f deg "
          "(C_s^NED -> rph -> C round trip %.1e arcsec)" % (version("python-ins"), getattr(pyins, "__version__", "?"), numba.__version__,
                                                           rph0[0], rph0[1], rph0[2], rt * R2AS))

    # truth after every second (drins row layout)
    truth = recs[per_s - 1::per_s, 12:22]
    truth_C = [quat_to_dcm(q) for q in truth[:, 6:10]]

    # drins' gravity (src/earth.rs), in pyins' kernel signature (lat in degrees), for the diagnostic
    GE, GK = 9.7803253359, 0.00193185265241

    @numba.njit
    def gravity_drins(lat, alt):
        s2 = math.sin(lat * math.pi / 180.0) ** 2
        g0 = GE * (1.0 + GK * s2) / math.sqrt(1.0 - E2 * s2)
        return g0 * (1.0 - 2.0 / A * (1.0 + F + GM_RATIO - 2.0 * F * s2) * alt + 3.0 / (A * A) * alt * alt)

    g = dict(_numba_integrate.integrate.py_func.__globals__)
    g["gravity"] = gravity_drins
    kernel_drins_g = numba.njit(types.FunctionType(_numba_integrate.integrate.py_func.__code__, g))

    def increments(cols):
        inc = recs[:, cols]
        imu = pd.DataFrame(np.vstack([np.zeros((1, 6)), inc]), index=np.arange(n + 1) * dt,
                           columns=["gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"])
        t0 = time.perf_counter()
        incr = strapdown.compute_increments_from_imu(imu, "increment")
        t_inc = time.perf_counter() - t0
        incr["dt"] = dt  # exact dt instead of diff(k*dt)
        return incr, t_inc

    def run_integrator(incr):
        integ = strapdown.Integrator(pva0)
        t0 = time.perf_counter()
        integ.integrate(incr)
        w = time.perf_counter() - t0
        m = len(incr) + 1
        return w, PyinsRun(integ.lla[:m].copy(), integ.velocity_n[:m].copy(), integ.mat_nb[:m].copy())

    def run_kernel(kernel, incr):
        m = len(incr) + 1
        lla = np.empty((m, 3)); vel = np.empty((m, 3)); mat = np.empty((m, 3, 3))
        lla[0] = pva0[["lat", "lon", "alt"]].to_numpy(float)
        vel[0] = pva0[["VN", "VE", "VD"]].to_numpy(float)
        mat[0] = transform.mat_from_rph(rph0)
        th = np.ascontiguousarray(incr[["theta_x", "theta_y", "theta_z"]].to_numpy())
        dv = np.ascontiguousarray(incr[["dv_x", "dv_y", "dv_z"]].to_numpy())
        dts = np.ascontiguousarray(incr["dt"].to_numpy())
        t0 = time.perf_counter()
        kernel(dts, lla, vel, mat, th, dv, 0, True)
        return time.perf_counter() - t0, PyinsRun(lla, vel, mat)

    def compare(label, run, d_rows, d_C):
        rows, Cs = run.rows_drins()
        rows, Cs = rows[per_s::per_s], Cs[per_s::per_s]  # after every second
        m = min(len(rows), len(d_rows))
        res = {}
        for name, (r2, C2) in (("drins", (d_rows, d_C)), ("truth", (truth, truth_C))):
            res[name] = (max(pos_diff_m(rows[k], r2[k]) for k in range(m)),
                         max(abs(rows[k, 2] - r2[k, 2]) for k in range(m)),
                         max(np.linalg.norm(rows[k, 3:6] - r2[k, 3:6]) for k in range(m)),
                         max(att_diff(Cs[k], C2[k]) for k in range(m)) * R2AS)
        for name in ("drins", "truth"):
            p, hv, v, a = res[name]
            print("  %-22s vs %-5s: position %.3e m (vertical %.3e m), velocity %.3e m/s, attitude %.3e arcsec"
                  % (label, name, p, hv, v, a))
        return res

    first = True
    for label, cols, dpath in (("ideal", slice(0, 6), drins_ideal), ("noisy", slice(6, 12), drins_noisy)):
        incr, t_inc = increments(cols)
        if first:
            w_jit, _ = run_integrator(incr.iloc[:1000])
            print("first Integrator.integrate call (1000 ticks, includes numba JIT compilation): %.3f s" % w_jit)
            run_kernel(_numba_integrate.integrate, incr.iloc[:10])
            run_kernel(kernel_drins_g, incr.iloc[:10])
            first = False
        walls, run = [], None
        for _ in range(5):
            w, run = run_integrator(incr)
            walls.append(w)
        w_int = float(np.median(walls))
        kw = []
        for _ in range(5):
            w, krun = run_kernel(_numba_integrate.integrate, incr)
            kw.append(w)
        w_k = float(np.median(kw))
        same = np.array_equal(krun.lla, run.lla) and np.array_equal(krun.mat, run.mat)
        _, grun = run_kernel(kernel_drins_g, incr)

        d = np.fromfile(dpath, dtype="<f8").reshape(-1, 10)
        d_C = [quat_to_dcm(q) for q in d[:, 6:10]]
        print("%s increments, %d ticks (%.1f min at %.0f Hz):" % (label, n, n * dt / 60, 1 / dt))
        print("  pyins Integrator.integrate (warm, median of 5): %.0f samples/s (%.4f s); bare numba kernel %.0f samples/s "
              "(%.4f s, same result: %s); compute_increments_from_imu %.4f s; increments + integrate %.0f samples/s"
              % (n / w_int, w_int, n / w_k, w_k, same, t_inc, n / (w_int + t_inc)))
        compare("pyins", run, d, d_C)
        compare("pyins, drins' gravity", grun, d, d_C)
        # drins vs truth
        m = min(len(d), len(truth))
        print("  %-22s vs truth: position %.3e m (vertical %.3e m), velocity %.3e m/s, attitude %.3e arcsec"
              % ("drins", max(pos_diff_m(d[k], truth[k]) for k in range(m)),
                 max(abs(d[k, 2] - truth[k, 2]) for k in range(m)),
                 max(np.linalg.norm(d[k, 3:6] - truth[k, 3:6]) for k in range(m)),
                 max(att_diff(d_C[k], truth_C[k]) for k in range(m)) * R2AS))
        rows, _ = run.rows_drins()
        last = rows[per_s * m]
        print("  at %d s, pyins - drins: north %.3e m, east %.3e m, up %.3e m"
              % (m, (last[0] - d[m - 1, 0]) * A * (1 - E2), (last[1] - d[m - 1, 1]) * A * math.cos(last[0]),
                 last[2] - d[m - 1, 2]))


if __name__ == "__main__":
    main()
