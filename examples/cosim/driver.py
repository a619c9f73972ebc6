"""Co-simulation driver: a truth model (examples/models) drives DualAxisINS.fmu through fmpy.

The FMU2Slave loop is written out here instead of using ``fmpy.simulate_fmu`` because it is
faster (pre-built ctypes buffers, one model evaluation shared by several FMU instances) and
gives full control over fixes, damping references and what is recorded.

Usage (library)::

    from cosim import cosimulate, default_fmu_path
    res = cosimulate(LandVehicle(2.0), {"tpr": {"reset.method": 2, ...},
                                         "conventional": {"reset.method": 1, ...}},
                     t_end=7200.0)
    res.runs["tpr"]["error.radial"]       # decimated outputs (numpy arrays): every output of
                                          # the FMU's modelDescription.xml by default
    res.truth["latitude"]                 # truth at the same record times
    res.timing                            # wall-time split

Per communication step [t, t + h] the driver, for every instance,
  1. sets the nine ``truth.*`` inputs to the model's truth at t (heading unwrapped),
  2. calls fmi2SetRealInputDerivatives (order 1) for those nine inputs,
  3. sets ``ref.*`` (optional damping reference) and ``fix.*`` (optional external fixes; the
     FMU takes a fix on the rising edge of ``fix.valid``),
  4. calls fmi2DoStep(t, h) and reads ``truth.tracking_error`` (its maximum per record
     interval is kept); every ``record_every`` seconds it reads all recorded outputs.

Input derivatives. The FMU extrapolates each truth input *linearly* over the step,
x(t + h) = x(t) + h der(x), and its internal truth (a C1 Hermite segment) runs toward that
target. ``derivatives="exact"`` passes the model's exact derivatives dx/dt(t); the target then
misses the truth at t + h by about a h^2 / 2 (a = acceleration: ~0.5-1 m for the land vehicle at
h = 1 s), which ``truth.tracking_error`` reports at the next step. ``derivatives="secant"``
(default) passes (x(t + h) - x(t)) / h, computed from the same exact model, so the linear
extrapolation lands exactly on the model's truth at t + h and the tracking error stays at
rounding level. Either way the navigation errors are computed against the FMU's own internal
truth, which stays self-consistent. ``"none"`` sends no derivatives.
"""

from __future__ import annotations

import math
import os
import shutil
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

EXAMPLES = Path(__file__).resolve().parents[1]
REPO = EXAMPLES.parent
if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))

from models.land_vehicle import STATE_KEYS  # noqa: E402  (the nine truth quantities, FMU order)

TRUTH_INPUTS = tuple("truth." + k for k in STATE_KEYS)

R_EARTH_A = 6378137.0
E2 = (1.0 / 298.257223563) * (2.0 - 1.0 / 298.257223563)


def default_fmu_path() -> Path:
    return REPO / "target" / "fmu" / "DualAxisINS.fmu"


def output_names(md):
    """(Real, Integer) output names of a model description, in its order: the FMU's outputs
    are the core's output table (drins::outputs) plus its metrics.* outputs, so this list is
    never written here. The health output `status` is left out: fmpy raises on the error
    it reports."""
    outs = [v for v in md.modelVariables if v.causality == "output" and v.name != "status"]
    return (tuple(v.name for v in outs if v.type == "Real"),
            tuple(v.name for v in outs if v.type == "Integer"))


def metres_to_deg(lat_deg, d_north_m, d_east_m):
    """Small north/east offsets (m) to (dlat, dlon) in deg on WGS-84."""
    s = math.sin(math.radians(lat_deg))
    w = math.sqrt(1.0 - E2 * s * s)
    rm = R_EARTH_A * (1.0 - E2) / w**3
    rn = R_EARTH_A / w
    return math.degrees(d_north_m / rm), math.degrees(d_east_m / (rn * math.cos(math.radians(lat_deg))))


@dataclass
class Fix:
    """External position fix taken at communication point ``t_s`` (lat/lon in deg)."""

    t_s: float
    latitude: float
    longitude: float


def gps_fixes(model, times_s, noise_m=3.0, seed=0):
    """GPS-like fixes: the model's truth at ``times_s`` plus N(0, noise_m) north/east noise."""
    rng = np.random.default_rng(seed)
    out = []
    for t in times_s:
        st = model.state(float(t))
        lat, lon = float(st["latitude"]), float(st["longitude"])
        dn, de = rng.normal(0.0, noise_m, 2)
        dl, dlo = metres_to_deg(lat, dn, de)
        out.append(Fix(float(t), lat + dl, lon + dlo))
    return out


class _Instance:
    """One FMU2Slave with pre-built ctypes buffers for the per-step calls."""

    def __init__(self, md, unzip_dir, name, params, real_out, int_out, t_end, ref_used, callbacks=None):
        from fmpy.fmi2 import FMU2Slave, fmi2Integer, fmi2Real, fmi2ValueReference

        self.name = name
        self.vars = {v.name: v for v in md.modelVariables}
        self.f = FMU2Slave(guid=md.guid, unzipDirectory=unzip_dir,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        f = self.f
        f.instantiate(visible=False, callbacks=callbacks, loggingOn=False)
        f.setupExperiment(tolerance=None, startTime=0.0, stopTime=t_end)
        self.set_params(params)
        f.enterInitializationMode()

        def vrs(names):
            missing = [n for n in names if n not in self.vars]
            if missing:
                raise KeyError("not in the FMU's modelDescription: %s" % missing)
            return (fmi2ValueReference * len(names))(*[self.vars[n].valueReference for n in names])

        self.n_in = len(TRUTH_INPUTS)
        self.vr_in = vrs(TRUTH_INPUTS)
        self.val_in = (fmi2Real * self.n_in)()
        self.buf_in = np.ctypeslib.as_array(self.val_in)
        self.order = (fmi2Integer * self.n_in)(*([1] * self.n_in))
        self.val_der = (fmi2Real * self.n_in)()
        self.buf_der = np.ctypeslib.as_array(self.val_der)
        self.vr_ref = vrs(("ref.v_east", "ref.v_north"))
        self.val_ref = (fmi2Real * 2)()
        self.vr_fix = vrs(("fix.latitude", "fix.longitude"))
        self.val_fix = (fmi2Real * 2)()
        self.vr_fix_valid = vrs(("fix.valid",))
        self.vr_ref_valid = vrs(("ref.valid",))
        self.vr_track = vrs(("truth.tracking_error",))
        self.val_track = (fmi2Real * 1)()
        self.real_out, self.int_out = tuple(real_out), tuple(int_out)
        self.vr_rout = vrs(self.real_out)
        self.val_rout = (fmi2Real * len(self.real_out))()
        self.vr_iout = vrs(self.int_out)
        self.val_iout = (fmi2Integer * len(self.int_out))()
        self.fix_high = False
        if ref_used:
            self.set_bool(self.vr_ref_valid, True)

    # parameters by declared type
    def set_params(self, params):
        f = self.f
        for name, value in params.items():
            if name not in self.vars:
                raise KeyError("unknown FMU variable %r" % name)
            v = self.vars[name]
            vr = [v.valueReference]
            if v.type == "Real":
                f.setReal(vr, [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                f.setInteger(vr, [int(value)])
            elif v.type == "Boolean":
                f.setBoolean(vr, [bool(value)])
            else:
                f.setString(vr, [str(value)])

    def set_bool(self, vr_arr, value):
        from fmpy.fmi2 import fmi2Boolean

        v = (fmi2Boolean * 1)(1 if value else 0)
        self.f.fmi2SetBoolean(self.f.component, vr_arr, 1, v)

    def set_truth(self, x, d):
        f = self.f
        self.buf_in[:] = x
        f.fmi2SetReal(f.component, self.vr_in, self.n_in, self.val_in)
        if d is not None:
            self.buf_der[:] = d
            f.fmi2SetRealInputDerivatives(f.component, self.vr_in, self.n_in, self.order, self.val_der)

    def set_ref(self, ve, vn):
        self.val_ref[0], self.val_ref[1] = ve, vn
        self.f.fmi2SetReal(self.f.component, self.vr_ref, 2, self.val_ref)

    def set_fix(self, fix):
        """fix: Fix -> raise fix.valid with that position; None -> lower fix.valid."""
        if fix is not None:
            self.val_fix[0], self.val_fix[1] = fix.latitude, fix.longitude
            self.f.fmi2SetReal(self.f.component, self.vr_fix, 2, self.val_fix)
            self.set_bool(self.vr_fix_valid, True)
            self.fix_high = True
        elif self.fix_high:
            self.set_bool(self.vr_fix_valid, False)
            self.fix_high = False

    def exit_init(self):
        self.f.exitInitializationMode()

    def do_step(self, t, h):
        f = self.f
        f.fmi2DoStep(f.component, t, h, 1)
        f.fmi2GetReal(f.component, self.vr_track, 1, self.val_track)
        return self.val_track[0]

    def read(self):
        f = self.f
        f.fmi2GetReal(f.component, self.vr_rout, len(self.real_out), self.val_rout)
        f.fmi2GetInteger(f.component, self.vr_iout, len(self.int_out), self.val_iout)
        return list(self.val_rout), list(self.val_iout)

    def close(self):
        try:
            self.f.terminate()
        finally:
            self.f.freeInstance()


@dataclass
class Result:
    time: np.ndarray                      # record times, s
    truth: dict                           # model truth at the record times (+ speed)
    runs: dict                            # instance name -> {output name: array}
    timing: dict = field(default_factory=dict)
    steps: int = 0
    max_tracking_error: dict = field(default_factory=dict)
    fixes: dict = field(default_factory=dict)

    def write_csv(self, path, name):
        """CSV of one instance: time, truth.*, then its recorded outputs (cosim.csvio)."""
        from .csvio import write_csv

        return write_csv(self, path, name)

def cosimulate(model, configs, t_end, step=1.0, record_every=60.0, fmu_path=None,
               fixes=None, reference=None, derivatives="secant", chunk=3600, progress=True,
               real_outputs=None, int_outputs=None, desc="co-sim",
               callbacks=None, threads=None):
    """Run one or more FMU instances side by side on the same truth.

    model      : object with ``state(t_array)`` (examples/models).
    configs    : {instance name: {FMU parameter name: value}}.
    t_end      : stop time in s (a multiple of ``step``).
    step       : communication step in s.
    record_every: record all outputs every this many s (a multiple of ``step``).
    fixes      : {instance name: [Fix, ...]} external fixes (applied at the first
                 communication point >= Fix.t_s), or a list used for every instance.
    reference  : callable(state_dict, t_array) -> (v_east, v_north) arrays: an external damping
                 reference (``ref.valid`` = true for the whole run), or None.
    derivatives: "secant" (default), "exact" or "none" (see the module docs).
    chunk      : number of steps per vectorized model evaluation.
    real_outputs, int_outputs: the Real and Integer outputs to record; None (default): every
                 output the FMU's modelDescription.xml declares (``output_names``).
    callbacks  : fmi2CallbackFunctions for fmi2Instantiate (None: fmpy's default printing
                 logger). fmpy's native logger proxy has ONE process-global target: keep the
                 callbacks alive for the whole process (see /work/notes/tooling.md).
    threads    : instances stepped at once (None: one per instance, at most the CPU count).
                 Each instance steps through a chunk on its own thread (ctypes releases the GIL
                 in the FMI calls); every instance sees the same calls in the same order either
                 way, so the results do not depend on it.
    """
    from fmpy import extract, read_model_description

    fmu_path = Path(fmu_path or default_fmu_path())
    if not fmu_path.exists():
        raise FileNotFoundError("%s not found: build it with `cargo xtask fmu`" % fmu_path)
    n_steps = int(round(t_end / step))
    if abs(n_steps * step - t_end) > 1e-9 * max(1.0, t_end):
        raise ValueError("t_end must be a multiple of step")
    rec_k = int(round(record_every / step))
    if rec_k < 1 or abs(rec_k * step - record_every) > 1e-9:
        raise ValueError("record_every must be a multiple of step")
    if derivatives not in ("secant", "exact", "none"):
        raise ValueError("derivatives must be secant, exact or none")
    if fixes is None:
        fixes = {}
    elif not isinstance(fixes, dict):
        fixes = {name: list(fixes) for name in configs}
    fix_at = {}  # name -> {step index: Fix}
    for name, fl in fixes.items():
        d = {}
        for fx in fl:
            k = int(math.ceil(fx.t_s / step - 1e-9))
            if 0 <= k < n_steps:
                d[k] = fx
        fix_at[name] = d

    timing = {"model": 0.0, "fmu": 0.0, "record": 0.0, "setup": 0.0}
    t_wall0 = time.perf_counter()
    md = read_model_description(str(fmu_path))
    all_real, all_int = output_names(md)
    real_outputs = all_real if real_outputs is None else tuple(real_outputs)
    int_outputs = all_int if int_outputs is None else tuple(int_outputs)
    unzip = extract(str(fmu_path))  # private copy: a rebuild of target/fmu mid-run is harmless
    insts = {}
    pool = None
    try:
        st0 = model.state(np.array([0.0]))
        x0 = np.array([st0["heading_unwrapped"][0] if k == "heading" else st0[k][0] for k in STATE_KEYS])
        for name, params in configs.items():
            inst = _Instance(md, unzip, name, params, real_outputs, int_outputs, t_end, reference is not None,
                             callbacks)
            inst.set_truth(x0, None)
            if reference is not None:
                ve, vn = reference(st0, np.array([0.0]))
                inst.set_ref(float(ve[0]), float(vn[0]))
            inst.exit_init()
            insts[name] = inst
        timing["setup"] = time.perf_counter() - t_wall0

        n_rec = n_steps // rec_k + 1
        rec_t = np.arange(n_rec) * rec_k * step
        rec = {name: np.full((n_rec, len(real_outputs) + len(int_outputs) + 1), np.nan) for name in insts}
        max_track = {name: 0.0 for name in insts}
        track_int = {name: 0.0 for name in insts}

        def record_one(name, inst, j):
            r, i = inst.read()
            rec[name][j, :len(r)] = r
            rec[name][j, len(r):len(r) + len(i)] = i
            rec[name][j, -1] = track_int[name]
            track_int[name] = 0.0

        def record(j):
            t0 = time.perf_counter()
            for name, inst in insts.items():
                record_one(name, inst, j)
            timing["record"] += time.perf_counter() - t0

        def run_chunk(name, inst, k0, X, D, RE, RN):
            """Steps one instance through a chunk; returns the time spent recording."""
            fa = fix_at.get(name)
            t_rec = 0.0
            for i in range(len(X) - 1):
                k = k0 + i
                inst.set_truth(X[i], None if D is None else D[i])
                if reference is not None:
                    inst.set_ref(RE[i], RN[i])
                if fa:
                    inst.set_fix(fa.get(k))
                te = inst.do_step(k * step, step)
                if te > track_int[name]:
                    track_int[name] = te
                if te > max_track[name]:
                    max_track[name] = te
                if (k + 1) % rec_k == 0:
                    r0 = time.perf_counter()
                    record_one(name, inst, (k + 1) // rec_k)
                    t_rec += time.perf_counter() - r0
            return t_rec

        n_threads = min(len(insts), threads or (os.cpu_count() or 1))
        pool = ThreadPoolExecutor(max_workers=n_threads) if n_threads > 1 else None
        timing["threads"] = n_threads
        record(0)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=n_steps, desc=desc, unit="step", unit_scale=True, mininterval=1.0,
                       file=sys.stderr, dynamic_ncols=True)
        keys_unw = ["heading_unwrapped" if k == "heading" else k for k in STATE_KEYS]
        for k0 in range(0, n_steps, chunk):
            k1 = min(k0 + chunk, n_steps)
            tm = time.perf_counter()
            tg = np.arange(k0, k1 + 1) * step
            st = model.state(tg)
            X = np.column_stack([st[k] for k in keys_unw])  # (n+1, 9)
            if derivatives == "secant":
                D = np.diff(X, axis=0) / step
            elif derivatives == "exact":
                D = np.column_stack([st["d_" + k] for k in STATE_KEYS])
            else:
                D = None
            if reference is not None:
                RE, RN = reference(st, tg)
            timing["model"] += time.perf_counter() - tm
            tf = time.perf_counter()
            if reference is None:
                RE = RN = None
            if pool is None:
                t_recs = [run_chunk(name, inst, k0, X, D, RE, RN) for name, inst in insts.items()]
            else:
                jobs = [pool.submit(run_chunk, name, inst, k0, X, D, RE, RN) for name, inst in insts.items()]
                t_recs = [j.result() for j in jobs]
            # Recording overlaps across threads: count the longest one as recording time.
            t_rec = sum(t_recs) if pool is None else max(t_recs)
            timing["record"] += t_rec
            timing["fmu"] += time.perf_counter() - tf - t_rec
            if bar is not None:
                bar.update(k1 - k0)
        if bar is not None:
            bar.close()
    finally:
        if pool is not None:
            pool.shutdown(wait=True)
        for inst in insts.values():
            try:
                inst.close()
            except Exception:  # noqa: BLE001 - best effort on the way out
                pass
        shutil.rmtree(unzip, ignore_errors=True)
    timing["total"] = time.perf_counter() - t_wall0
    timing["fmu_step_us"] = 1e6 * timing["fmu"] / max(1, n_steps * len(configs))

    tr = model.state(rec_t)
    truth = {k: tr[k] for k in STATE_KEYS}
    truth["heading_unwrapped"] = tr["heading_unwrapped"]
    truth["speed"] = np.hypot(tr["v_east"], tr["v_north"])
    names = list(real_outputs) + list(int_outputs) + ["truth.tracking_error_max"]
    runs = {name: {n: rec[name][:, j] for j, n in enumerate(names)} for name in rec}
    return Result(time=rec_t, truth=truth, runs=runs, timing=timing, steps=n_steps,
                  max_tracking_error=max_track, fixes=fixes)
