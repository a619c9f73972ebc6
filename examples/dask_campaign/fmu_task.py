"""Worker side of the dask campaign: one Monte Carlo run of DualAxisINS.fmu through fmpy.

This module is shipped to the workers (``Client.upload_file``) so that its module-level cache
lives in the worker process: each FMU (DualAxisINS, Trajectory) is extracted once per worker
(keyed by the SHA-256 of the archive bytes) and every task after that only instantiates new
``FMU2Slave``s from the extracted directories.

The stepping mirrors ``drins::runner::run``:

* **stationary truth**: the truth inputs are the scenario's constant sample (velocity 0), set
  before every step with zero input derivatives (order 1) for all nine ``truth.*`` inputs, so that
  the FMU's target at t + h is the same constant sample with attitude rates exactly 0 -- what the
  native stationary source hands the core (``TruthSample::stationary`` has ``euler_rate = Some(0)``);
* **moving truth** (a named route): the system Trajectory.fmu -> DualAxisINS.fmu. Trajectory.fmu
  (``trajectory.kind``, ``.seed``, ``.duration``; no inputs) is stepped one communication step
  ahead, so before the INS steps from t to t + h the task holds the route at t and at t + h: it sets
  the nine ``truth.*`` inputs to the values at t and their derivatives to the secant
  (x(t + h) - x(t)) / h, so the INS targets the route at t + h (to rounding) with the secant slopes
  as attitude rates. The native runner instead hands the core the route sample at t + h itself, in
  radians, with central-difference attitude rates: the two internal truths differ between the
  communication points and the per-seed results agree closely but not bit for bit (see README);
* fmi2DoStep((i-1)·h, h) for i = 1..N with h = ``run.comm_step_s`` and
  N = round(duration / h); the native runner targets i·h, the FMU (i-1)·h + h, the same double as
  long as h is a multiple of 2^-k with small integer multiples (h = 1 s here);
* ``error.radial`` and ``error.phi_up`` are read after step i when i % every == 0 or i == N,
  every = round(output_interval / h): the native runner's record points. Over them the task takes
  the max radial error and, with two or more fixes, the two-fix figures of ``drins::metrics``
  (``TprMetricsBuilder``; same rules, restated in :func:`_after_t2`).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
import threading

#: The per-seed metrics, in the column order of ``drins montecarlo``'s CSV.
COLUMNS = ("seed", "max_radial_m", "final_radial_m", "final_phi_up_arcmin", "tpr_azimuth_estimate_arcmin",
           "max_radial_51h_after_t2_m", "phi_up_after_t2_arcmin")

#: drins::metrics::PAPER_WINDOW_H and TIME_EPS_S.
PAPER_WINDOW_H = 51.0
TIME_EPS_S = 1e-6

TRUTH_INPUTS = ("truth.latitude", "truth.longitude", "truth.height", "truth.v_east", "truth.v_north",
                "truth.v_up", "truth.roll", "truth.pitch", "truth.heading")

_CACHE: dict = {}  # sha256 -> (unzip_dir, model_description, {name: variable})
_LOCK = threading.Lock()
EXTRACTIONS = []  # sha256 of each extraction done in this process (for tests / diagnostics)


def fmu_blob(path) -> tuple[str, bytes]:
    """(sha256, bytes) of an FMU archive, the payload scattered to the workers."""
    data = open(path, "rb").read()
    return hashlib.sha256(data).hexdigest(), data


def _extracted(blob):
    """The extracted FMU for this blob, extracting it on first use in this process."""
    sha, data = blob
    with _LOCK:
        hit = _CACHE.get(sha)
        if hit is not None:
            return hit
        from fmpy import extract, read_model_description

        d = tempfile.mkdtemp(prefix="drins_fmu_%s_" % sha[:12])
        fmu = os.path.join(d, "model.fmu")
        with open(fmu, "wb") as fh:
            fh.write(data)
        unzip = extract(fmu, unzipdir=os.path.join(d, "x"))
        md = read_model_description(fmu, validate=False)
        hit = (unzip, md, {v.name: v for v in md.modelVariables})
        _CACHE[sha] = hit
        EXTRACTIONS.append(sha)
        return hit


def cleanup():
    """Removes this process's extracted FMUs (optional; temp dirs otherwise stay until reboot)."""
    with _LOCK:
        for unzip, _, _ in _CACHE.values():
            shutil.rmtree(os.path.dirname(unzip), ignore_errors=True)
        _CACHE.clear()


class _AfterT2:
    """drins::metrics::TprMetricsBuilder over the record points: phi_U at the first record with
    t >= t2 - TIME_EPS_S and the max radial error over t2 <= t <= t2 + 51 h (+ TIME_EPS_S)."""

    def __init__(self, t2_s):
        self.t2_s, self.phi_after, self.max_window = t2_s, None, 0.0

    def observe(self, t_s, phi_up, radial):
        if self.t2_s is None or t_s < self.t2_s - TIME_EPS_S:
            return
        if self.phi_after is None:
            self.phi_after = phi_up
        if t_s - self.t2_s <= PAPER_WINDOW_H * 3600.0 + TIME_EPS_S:
            self.max_window = max(self.max_window, radial)


def _slave(blob, name):
    from fmpy.fmi2 import FMU2Slave

    unzip, md, var = _extracted(blob)
    f = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    return f, var


def _set(f, var, values):
    for name, value in values.items():
        v = var.get(name)
        if v is None:
            raise KeyError("%r is not a variable of the FMU" % name)
        if v.type == "Real":
            f.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            f.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            f.setBoolean([v.valueReference], [bool(value)])
        else:
            raise TypeError("%s: unsupported type %s" % (name, v.type))


def run_seed(blob, seed: int, params: dict, truth: dict, comm_step_s: float, duration_s: float,
             output_interval_s: float, t2_s=None, trajectory=None) -> dict:
    """One run: instantiate, set ``params`` (+ ``seed``), step to the end, return the metrics.

    ``params``: FMU parameter name -> value (Real/Integer/Boolean by declared type).
    ``truth``: the nine ``truth.*`` input values (deg, m, m/s), held constant (stationary), or
    ``None`` with ``trajectory = (trajectory_blob, {Trajectory.fmu parameter: value})`` for a
    moving truth. ``t2_s``: the second fix time (None: fewer than two fixes).
    Returns floats at full precision plus ``tpr_azimuth_estimate_arcmin`` = None when the FMU
    reports exactly 0 (its "no estimate yet"; the native summary's ``None``).
    """
    from fmpy.fmi2 import fmi2Integer, fmi2Real, fmi2ValueReference

    steps = int(round(duration_s / comm_step_s))
    every = max(int(round(output_interval_s / comm_step_s)), 1)
    t_end = steps * comm_step_s
    n = len(TRUTH_INPUTS)
    f, var = _slave(blob, "seed%d" % seed)
    traj = None
    f.instantiate(visible=False, callbacks=None, loggingOn=False)
    try:
        if trajectory is not None:
            traj, tvar = _slave(trajectory[0], "trajectory%d" % seed)
            traj.instantiate(visible=False, callbacks=None, loggingOn=False)
            traj.setupExperiment(tolerance=None, startTime=0.0, stopTime=t_end)
            traj.enterInitializationMode()
            _set(traj, tvar, trajectory[1])
            traj.exitInitializationMode()
            vr_out = (fmi2ValueReference * n)(*[tvar[k].valueReference for k in TRUTH_INPUTS])
            truth = dict(zip(TRUTH_INPUTS, traj.getReal(list(vr_out))))
        f.setupExperiment(tolerance=None, startTime=0.0, stopTime=t_end)
        _set(f, var, {**params, "seed": seed, **truth})
        f.enterInitializationMode()
        f.exitInitializationMode()

        vr_in = (fmi2ValueReference * n)(*[var[k].valueReference for k in TRUTH_INPUTS])
        val_in = (fmi2Real * n)(*[float(truth[k]) for k in TRUTH_INPUTS])
        order = (fmi2Integer * n)(*([1] * n))
        der = (fmi2Real * n)()  # zeros
        vr_err = (fmi2ValueReference * 2)(var["error.radial"].valueReference, var["error.phi_up"].valueReference)
        val_err = (fmi2Real * 2)()
        comp = f.component
        set_real, set_der, do_step, get_real = (f.fmi2SetReal, f.fmi2SetRealInputDerivatives,
                                                f.fmi2DoStep, f.fmi2GetReal)
        if traj is not None:
            tcomp, t_step, t_get = traj.component, traj.fmi2DoStep, traj.fmi2GetReal
            nxt = (fmi2Real * n)()
        after = _AfterT2(t2_s)
        max_radial = 0.0
        for i in range(1, steps + 1):
            t = (i - 1) * comm_step_s
            if traj is not None:
                # the route at t + h (Trajectory.fmu has no inputs: stepping it ahead is exact)
                t_step(tcomp, t, comm_step_s, 1)
                t_get(tcomp, vr_out, n, nxt)
                for k in range(n):
                    der[k] = (nxt[k] - val_in[k]) / comm_step_s
            set_real(comp, vr_in, n, val_in)
            set_der(comp, vr_in, n, order, der)
            do_step(comp, t, comm_step_s, 1)
            if traj is not None:
                val_in, nxt = nxt, val_in
            if i % every == 0 or i == steps:
                get_real(comp, vr_err, 2, val_err)
                # the native runner: s.max_radial_m = s.max_radial_m.max(e.radial_m)
                max_radial = max(max_radial, val_err[0])
                after.observe(i * comm_step_s, val_err[1], val_err[0])
        final_radial, phi_up, tpr = f.getReal([var[k].valueReference for k in
                                               ("error.radial", "error.phi_up", "tpr.azimuth_estimate")])
        f.terminate()
        if traj is not None:
            traj.terminate()
    finally:
        f.freeInstance()
        if traj is not None:
            traj.freeInstance()
    two = t2_s is not None
    return {"seed": int(seed), "max_radial_m": max_radial, "final_radial_m": final_radial,
            "final_phi_up_arcmin": phi_up, "tpr_azimuth_estimate_arcmin": None if tpr == 0.0 else tpr,
            "max_radial_51h_after_t2_m": after.max_window if two else None,
            "phi_up_after_t2_arcmin": after.phi_after if two else None}


def extraction_count() -> int:
    """How many times this process extracted an FMU (run on every worker with Client.run)."""
    return len(EXTRACTIONS)
