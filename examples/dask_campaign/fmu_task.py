"""Worker side of the dask campaign: one Monte Carlo run of DualAxisINS.fmu through fmpy.

This module is shipped to the workers (``Client.upload_file``) so that its module-level cache
lives in the worker process: the FMU is extracted once per worker (keyed by the SHA-256 of the
archive bytes) and every task after that only instantiates a new ``FMU2Slave`` from the extracted
directory.

The stepping mirrors ``drins::runner::run`` exactly:

* the truth inputs are the scenario's constant stationary sample (velocity 0), set before every
  step with zero input derivatives (order 1) for all nine ``truth.*`` inputs, so that the FMU's
  target at t + h is the same constant sample with attitude rates exactly 0 -- what the native
  stationary source hands the core (``TruthSample::stationary`` has ``euler_rate = Some(0)``);
* fmi2DoStep((i-1)·h, h) for i = 1..N with h = ``run.comm_step_s`` and
  N = round(duration / h); the native runner targets i·h, the FMU (i-1)·h + h, the same double as
  long as h is a multiple of 2^-k with small integer multiples (h = 1 s here);
* ``error.radial`` is read after step i when i % every == 0 or i == N, every =
  round(output_interval / h): the native runner's record points, over which it takes the max.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
import threading

#: The per-seed metrics, in the column order of ``drins montecarlo``'s CSV.
COLUMNS = ("seed", "max_radial_m", "final_radial_m", "final_phi_up_arcmin", "tpr_azimuth_estimate_arcmin")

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
        fmu = os.path.join(d, "DualAxisINS.fmu")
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


def run_seed(blob, seed: int, params: dict, truth: dict, comm_step_s: float, duration_s: float,
             output_interval_s: float) -> dict:
    """One run: instantiate, set ``params`` (+ ``seed``), step to the end, return the metrics.

    ``params``: FMU parameter name -> value (Real/Integer/Enumeration/Boolean by declared type).
    ``truth``: the nine ``truth.*`` input values (deg, m, m/s), held constant.
    Returns floats at full precision plus ``tpr_azimuth_estimate_arcmin`` = None when the FMU
    reports exactly 0 (its "no estimate yet"; the native summary's ``None``).
    """
    from fmpy.fmi2 import FMU2Slave, fmi2Integer, fmi2Real, fmi2ValueReference

    unzip, md, var = _extracted(blob)
    f = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="seed%d" % seed)
    steps = int(round(duration_s / comm_step_s))
    every = max(int(round(output_interval_s / comm_step_s)), 1)
    t_end = steps * comm_step_s
    f.instantiate(visible=False, callbacks=None, loggingOn=False)
    try:
        f.setupExperiment(tolerance=None, startTime=0.0, stopTime=t_end)
        for name, value in list(params.items()) + [("seed", seed)] + list(truth.items()):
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
        f.enterInitializationMode()
        f.exitInitializationMode()

        n = len(TRUTH_INPUTS)
        vr_in = (fmi2ValueReference * n)(*[var[k].valueReference for k in TRUTH_INPUTS])
        val_in = (fmi2Real * n)(*[float(truth[k]) for k in TRUTH_INPUTS])
        order = (fmi2Integer * n)(*([1] * n))
        der = (fmi2Real * n)()  # zeros
        vr_rad = (fmi2ValueReference * 1)(var["error.radial"].valueReference)
        val_rad = (fmi2Real * 1)()
        comp = f.component
        set_real, set_der, do_step, get_real = (f.fmi2SetReal, f.fmi2SetRealInputDerivatives,
                                                f.fmi2DoStep, f.fmi2GetReal)
        max_radial = 0.0
        for i in range(1, steps + 1):
            set_real(comp, vr_in, n, val_in)
            set_der(comp, vr_in, n, order, der)
            do_step(comp, (i - 1) * comm_step_s, comm_step_s, 1)
            if i % every == 0 or i == steps:
                get_real(comp, vr_rad, 1, val_rad)
                # the native runner: s.max_radial_m = s.max_radial_m.max(e.radial_m)
                max_radial = max(max_radial, val_rad[0])
        final_radial, phi_up, tpr = f.getReal([var[k].valueReference for k in
                                               ("error.radial", "error.phi_up", "tpr.azimuth_estimate")])
        f.terminate()
    finally:
        f.freeInstance()
    return {"seed": int(seed), "max_radial_m": max_radial, "final_radial_m": final_radial,
            "final_phi_up_arcmin": phi_up, "tpr_azimuth_estimate_arcmin": None if tpr == 0.0 else tpr}


def extraction_count() -> int:
    """How many times this process extracted an FMU (run on every worker with Client.run)."""
    return len(EXTRACTIONS)
