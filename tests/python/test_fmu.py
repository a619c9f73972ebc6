"""Offline FMI gates 1-4 for target/fmu/DualAxisINS.fmu (docs/fmu-contract.md, "The offline gates").

Run: .venv/bin/python -m pytest tests/python -q   (the session fixture runs `cargo xtask fmu`).

Note on fmpy's input derivatives: at a communication point t that coincides with a table row,
fmpy 0.3.32 passes the slope of the table segment *ending* at t (np.searchsorted side='left'), a
backward difference. The FMU extrapolates x(t+h) = x(t) + h*der(x), so with backward slopes the
target misses the true x(t+h) by ~ x''*h^2 and truth.tracking_error reports exactly that. Shifting
the table rows (except the first) by -1 us makes fmpy pass the forward chord instead; then the
FMU's internal truth lands on the inputs to micrometres. Both cases are tested.
"""

from __future__ import annotations

import math
import shutil
import subprocess
import time
from ctypes import c_size_t, c_void_p
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from models import LandVehicle, truth_table

ROOT = Path(__file__).resolve().parents[2]
ERROR_FREE = {n: 0.0 for n in [
    "gyro.bias_sigma", "gyro.arw", "gyro.scale_factor_sigma", "gyro.misalignment_sigma",
    "gyro.g_sensitivity_sigma", "accel.bias_sigma", "accel.vrw", "accel.scale_factor_sigma",
    "accel.misalignment_sigma", "turntable.encoder_noise"]}
OUTPUTS = ["truth.tracking_error", "error.radial", "error.phi_east", "error.phi_north", "error.phi_up",
           "error.heading", "ins.latitude", "ins.v_north"]


def start_from(tab):
    return {k: float(tab[k][0]) for k in tab.dtype.names[1:]}


def forward_slopes(tab):
    """Table whose rows (but the first) sit 1 us early, so fmpy's derivative at t is the chord to t+h."""
    tab = tab.copy()
    tab["time"][1:] -= 1e-6
    return tab


# ------------------------------------------------------------------ gates 1 and 4

TRAJ_FMU = ROOT / "target" / "fmu" / "Trajectory.fmu"


@pytest.fixture(params=["DualAxisINS", "Trajectory"])
def any_fmu(request, fmu_path):
    """Both FMUs of the project (`cargo xtask fmu` builds them together)."""
    return fmu_path if request.param == "DualAxisINS" else TRAJ_FMU


def test_validate_fmu_reports_nothing(any_fmu):
    assert validate_fmu(str(any_fmu)) == []


def test_fmutool_check_is_compliant(any_fmu):
    p = subprocess.run([str(ROOT / ".venv/bin/fmutool"), "-input", str(any_fmu), "-check"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "compliant with FMI-2.0" in p.stdout and "No semantic error" in p.stdout
    assert not [l for l in p.stdout.splitlines() if l.startswith("ERROR")], p.stdout


def test_archive_layout_and_guid(fmu_path):
    md = read_model_description(str(fmu_path))
    assert md.coSimulation.modelIdentifier == "DualAxisINS"
    committed = (ROOT / "modelDescription/modelDescription.xml").read_text()
    assert f'guid="{md.guid}"' in committed
    names = {v.name for v in md.modelVariables}
    for n in ["truth.latitude", "fix.valid", "ref.valid", "gyro.arw", "accel.vrw", "turntable.scheme",
              "reset.method", "reset.t1", "seed", "ins.heading", "error.radial", "tpr.azimuth_estimate",
              "reset.count", "truth.tracking_error", "imu.gyro_z", "imu.accel_z"]:
        assert n in names
    cont_inputs = [v for v in md.modelVariables if v.causality == "input" and v.variability == "continuous"]
    # fmpy 0.3.32 allocates 9 input derivatives per type for the inputs in its signal table: the
    # nine truth.* (geodetic) or the nine local.* (truth.frame local_ned / local_enu), one frame at a time.
    assert sorted(v.name.split(".")[0] for v in cont_inputs) == ["local"] * 9 + ["truth"] * 9


# ------------------------------------------------------------------ gate 2: simulate_fmu

@pytest.mark.parametrize("dt,stop", [(0.1, 1800.0), (1.0, 7200.0)])
def test_tracking_error_below_1mm_with_forward_slopes(fmu_path, fmu_log, dt, stop):
    model = LandVehicle(duration_h=2.0)
    tab = forward_slopes(truth_table(model, np.arange(0.0, stop + dt / 2, dt)))
    calls = []
    res = simulate_fmu(str(fmu_path), start_time=0.0, stop_time=stop, output_interval=dt, input=tab,
                       set_input_derivatives=True, start_values={**ERROR_FREE, **start_from(tab)},
                       output=OUTPUTS, fmi_type="CoSimulation", logger=fmu_log.python_logger,
                       fmi_call_logger=calls.append)
    assert len(res) == round(stop / dt) + 1
    assert any(c.startswith("fmi2SetRealInputDerivatives") for c in calls)
    assert np.max(np.abs(res["ins.v_north"])) > 5.0, "the vehicle must actually move"
    assert np.max(res["truth.tracking_error"]) < 1e-3


def test_tracking_error_reports_backward_slope_extrapolation_honestly(fmu_path, fmu_log):
    """fmpy's native (backward) slopes: the miss is O(a h^2) and is what the output reports."""
    dt, stop = 1.0, 3600.0
    model = LandVehicle(duration_h=2.0)
    tab = truth_table(model, np.arange(0.0, stop + dt / 2, dt))
    res = simulate_fmu(str(fmu_path), start_time=0.0, stop_time=stop, output_interval=dt, input=tab,
                       set_input_derivatives=True, start_values={**ERROR_FREE, **start_from(tab)},
                       output=OUTPUTS, logger=fmu_log.python_logger)
    st = model.state(tab["time"])
    accel = np.hypot(np.hypot(st["d_v_east"], st["d_v_north"]), st["d_v_up"])
    # bound: |x(t+h) - x(t) - h*(x(t)-x(t-h))/h| <= max|a| * h^2 (generous, plus the lateral part)
    bound = 2.0 * (accel.max() + 1.0) * dt * dt
    assert 1e-3 < np.max(res["truth.tracking_error"]) < bound


def test_error_free_imu_stays_on_the_trajectory_6h(fmu_path, fmu_log):
    """Ideal IMU and encoders for 6 h of a moving land vehicle at a 1 s step: errors stay ~0."""
    dt, stop = 1.0, 6 * 3600.0
    model = LandVehicle(duration_h=6.0)
    tab = forward_slopes(truth_table(model, np.arange(0.0, stop + dt / 2, dt)))
    t0 = time.perf_counter()
    res = simulate_fmu(str(fmu_path), start_time=0.0, stop_time=stop, output_interval=dt, input=tab,
                       set_input_derivatives=True, start_values={**ERROR_FREE, **start_from(tab)},
                       output=OUTPUTS, logger=fmu_log.python_logger)
    elapsed = time.perf_counter() - t0
    print(f"6 h at 1 s step (4.32 M IMU ticks): {elapsed:.2f} s")
    assert np.max(np.abs(res["error.radial"])) < 0.01
    for k in ["error.phi_east", "error.phi_north", "error.phi_up", "error.heading"]:
        assert np.max(np.abs(res[k])) < 1e-3, k  # arcmin (0.06 arcsec)
    assert np.max(res["truth.tracking_error"]) < 1e-3


def test_negative_control_gyro_bias_shows_up(fmu_path, fmu_log):
    """Switch one error on (0.01 deg/h on sensor z, no rotation): the error outputs must see it."""
    dt, stop = 1.0, 3600.0
    model = LandVehicle(duration_h=2.0)
    tab = forward_slopes(truth_table(model, np.arange(0.0, stop + dt / 2, dt)))
    sv = {**ERROR_FREE, **start_from(tab), "gyro.bias_z": 0.01, "turntable.scheme": 0}
    res = simulate_fmu(str(fmu_path), start_time=0.0, stop_time=stop, output_interval=dt, input=tab,
                       set_input_derivatives=True, start_values=sv, output=OUTPUTS, logger=fmu_log.python_logger)
    # phi_U grows at ~ -eps_U t: 0.01 deg/h for 1 h = 0.6 arcmin (damping does not touch azimuth)
    assert 0.2 < np.max(np.abs(res["error.phi_up"])) < 1.2


# ------------------------------------------------------------------ gate 3: FMU2Slave

class Slave:
    """An initialized FMU2Slave at a stationary point, logging into the session sink."""

    def __init__(self, fmu_path, sink, name="a", start=True, extra=None):
        self.md = read_model_description(str(fmu_path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.dir = extract(str(fmu_path))
        self.f = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                           modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.f.instantiate(visible=False, callbacks=sink.register(), loggingOn=True)
        if start:
            self.f.setupExperiment(tolerance=None, startTime=0.0, stopTime=None)
            self.f.enterInitializationMode()
            for k, v in (extra or {}).items():
                self.set(k, v)
            self.f.exitInitializationMode()

    def set(self, name, value):
        var = next(v for v in self.md.modelVariables if v.name == name)
        if var.type == "Real":
            self.f.setReal([self.vr[name]], [value])
        elif var.type == "Boolean":
            self.f.setBoolean([self.vr[name]], [value])
        else:
            self.f.setInteger([self.vr[name]], [value])

    def outputs(self):
        reals = [v.valueReference for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        ints = [v.valueReference for v in self.md.modelVariables if v.causality == "output" and v.type == "Integer"]
        return [float(x) for x in self.f.getReal(reals)] + list(self.f.getInteger(ints))

    def drive(self, t, h, model):
        """Sets the truth inputs of `model` at t with forward derivatives, then steps."""
        st = model.state(np.array([t]))
        names = ["latitude", "longitude", "height", "v_east", "v_north", "v_up", "roll", "pitch", "heading"]
        vrs = [self.vr["truth." + n] for n in names]
        self.f.setReal(vrs, [float(st["heading_unwrapped"][0] if n == "heading" else st[n][0]) for n in names])
        self.f.setRealInputDerivatives(vrs, [1] * 9, [float(st["d_" + n][0]) for n in names])
        self.f.doStep(t, h)

    def close(self):
        try:
            self.f.freeInstance()
        finally:
            shutil.rmtree(self.dir, ignore_errors=True)


def bits(xs):
    return [np.float64(x).tobytes() if isinstance(x, float) else x for x in xs]


def test_fmu_state_get_set_serialize_bit_identical(fmu_path, fmu_log):
    model = LandVehicle(duration_h=2.0)
    s = Slave(fmu_path, fmu_log)  # default (noisy) IMU: the RNG state must be restored too
    try:
        t = 0.0
        for _ in range(20):
            s.drive(t, 1.0, model); t += 1.0
        state = s.f.getFMUstate()
        blob = s.f.serializeFMUstate(state)
        ref = []
        for _ in range(10):
            s.drive(t, 1.0, model); t += 1.0
            ref.append(bits(s.outputs()))
        # restore the in-memory state
        s.f.setFMUstate(state)
        t = 20.0
        again = []
        for _ in range(10):
            s.drive(t, 1.0, model); t += 1.0
            again.append(bits(s.outputs()))
        assert again == ref
        # restore the serialized bytes
        st2 = s.f.deSerializeFMUstate(blob)
        s.f.setFMUstate(st2)
        assert s.f.getRealStatus(2) == 20.0  # fmi2LastSuccessfulTime
        t = 20.0
        third = []
        for _ in range(10):
            s.drive(t, 1.0, model); t += 1.0
            third.append(bits(s.outputs()))
        assert third == ref
        s.f.freeFMUstate(st2)
        s.f.freeFMUstate(state)
        s.f.terminate()
    finally:
        s.close()


def test_two_instances_interleaved_equal_sequential(fmu_path, fmu_log):
    model = LandVehicle(duration_h=2.0)

    def run_seq(seed):
        s = Slave(fmu_path, fmu_log, name=f"seq{seed}", extra={"seed": seed})
        try:
            out = []
            for k in range(15):
                s.drive(float(k), 1.0, model)
                out.append(bits(s.outputs()))
            return out
        finally:
            s.close()

    seq = {seed: run_seq(seed) for seed in (1, 2)}
    a = Slave(fmu_path, fmu_log, name="a", extra={"seed": 1})
    b = Slave(fmu_path, fmu_log, name="b", extra={"seed": 2})
    try:
        oa, ob = [], []
        for k in range(15):
            a.drive(float(k), 1.0, model)
            b.drive(float(k), 1.0, model)
            oa.append(bits(a.outputs()))
            ob.append(bits(b.outputs()))
        assert oa == seq[1] and ob == seq[2]
        assert oa != ob  # different seeds really differ
    finally:
        a.close()
        b.close()


# ------------------------------------------------------------------ bad use: fmi2Error + a precise log line

def expect_error(sink, fn, function, *needles):
    sink.clear()
    with pytest.raises(FMICallException) as e:
        fn()
    assert e.value.function == function and e.value.status == 3, str(e.value)
    text = sink.text()
    assert f"{function}:" in text, text
    for n in needles:
        assert n in text, f"{n!r} not in log: {text}"


def test_wrong_guid_returns_null_and_logs(fmu_path, fmu_log):
    md = read_model_description(str(fmu_path))
    d = extract(str(fmu_path))
    try:
        f = FMU2Slave(guid="{not-the-guid}", unzipDirectory=d, modelIdentifier="DualAxisINS", instanceName="bad")
        fmu_log.clear()
        with pytest.raises(Exception, match="Failed to instantiate"):
            f.instantiate(callbacks=fmu_log.register(), loggingOn=True)
        assert "fmi2Instantiate: GUID expected" in fmu_log.text() and "{not-the-guid}" in fmu_log.text()
        assert md.guid in fmu_log.text()
    finally:
        shutil.rmtree(d, ignore_errors=True)


CASES = {
    "step_before_init": (dict(start=False), lambda s: s.f.doStep(0.0, 1.0), "fmi2DoStep", ("Illegal call sequence", "Instantiated")),
    "h_zero": ({}, lambda s: s.f.doStep(0.0, 0.0), "fmi2DoStep", ("communicationStepSize expected > 0 but was 0",)),
    "h_negative": ({}, lambda s: s.f.doStep(0.0, -1.0), "fmi2DoStep", ("communicationStepSize expected > 0 but was -1",)),
    "wrong_point": ({}, lambda s: s.f.doStep(5.0, 1.0), "fmi2DoStep", ("currentCommunicationPoint expected 0", "but was 5")),
    "nan_input": ({}, lambda s: s.f.setReal([s.vr["truth.height"]], [math.nan]), "fmi2SetReal", ("truth.height", "NaN")),
    "latitude_91": ({}, lambda s: s.f.setReal([s.vr["truth.latitude"]], [91.0]), "fmi2SetReal", ("truth.latitude", "91")),
    "fix_latitude_95": ({}, lambda s: s.f.setReal([s.vr["fix.latitude"]], [-95.0]), "fmi2SetReal", ("fix.latitude", "-95")),
    "unknown_enum": (dict(start=False), lambda s: s.f.setInteger([s.vr["turntable.scheme"]], [7]), "fmi2SetInteger", ("turntable.scheme", "7")),
    "unknown_reset_method": (dict(start=False), lambda s: s.f.setInteger([s.vr["reset.method"]], [9]), "fmi2SetInteger", ("reset.method", "9")),
    "negative_rate": (dict(start=False), lambda s: s.f.setReal([s.vr["turntable.rate"]], [-10.0]), "fmi2SetReal", ("turntable.rate", "-10")),
    "fixed_after_init": ({}, lambda s: s.f.setReal([s.vr["gyro.arw"]], [0.1]), "fmi2SetReal", ("gyro.arw", "fixed parameter")),
    "set_output": ({}, lambda s: s.f.setReal([s.vr["ins.latitude"]], [0.0]), "fmi2SetReal", ("ins.latitude", "output")),
    "unknown_vr": ({}, lambda s: s.f.getReal([9999]), "fmi2GetReal", ("unknown value reference 9999",)),
    "wrong_type": ({}, lambda s: s.f.getInteger([s.vr["truth.latitude"]]), "fmi2GetInteger", ("truth.latitude", "Real")),
    "terminate_before_init": (dict(start=False), lambda s: s.f.terminate(), "fmi2Terminate", ("Illegal call sequence",)),
}


@pytest.mark.parametrize("case", list(CASES))
def test_bad_use_gives_error_and_log_line(fmu_path, fmu_log, case):
    kw, fn, function, needles = CASES[case]
    s = Slave(fmu_path, fmu_log, **kw)
    try:
        expect_error(fmu_log, lambda: fn(s), function, *needles)
        # still alive: the instance answers and can be reset and reused
        s.f.reset()
        s.f.setupExperiment(startTime=0.0)
        s.f.enterInitializationMode()
        s.f.exitInitializationMode()
        s.f.doStep(0.0, 1.0)
    finally:
        s.close()


def test_null_arrays_with_nonzero_count(fmu_path, fmu_log):
    s = Slave(fmu_path, fmu_log)
    try:
        dll = s.f.dll
        fmu_log.clear()
        dll.fmi2GetReal.argtypes = [c_void_p, c_void_p, c_size_t, c_void_p]
        assert dll.fmi2GetReal(s.f.component, None, c_size_t(3), None) == 3
        assert "fmi2GetReal: vr expected a non-NULL array but was NULL with nvr = 3" in fmu_log.text()
        # nvr == 0 with NULL arrays is fine
        dll.fmi2Reset(s.f.component)
        assert dll.fmi2GetReal(s.f.component, None, c_size_t(0), None) == 3  # Instantiated: not allowed
        dll.fmi2EnterInitializationMode(s.f.component)
        assert dll.fmi2GetReal(s.f.component, None, c_size_t(0), None) == 0
        dll.fmi2SetRealInputDerivatives.argtypes = [c_void_p, c_void_p, c_size_t, c_void_p, c_void_p]
        assert dll.fmi2SetRealInputDerivatives(s.f.component, None, c_size_t(2), None, None) == 3
        assert "fmi2SetRealInputDerivatives: vr expected a non-NULL array" in fmu_log.text()
    finally:
        s.close()


def test_error_state_blocks_terminate_but_not_reset(fmu_path, fmu_log):
    s = Slave(fmu_path, fmu_log)
    try:
        with pytest.raises(FMICallException):
            s.f.doStep(0.0, -1.0)
        expect_error(fmu_log, s.f.terminate, "fmi2Terminate", "Illegal call sequence", "but was Error")
        s.f.reset()
    finally:
        s.close()


def test_external_fix_rising_edge_counts_resets(fmu_path, fmu_log):
    s = Slave(fmu_path, fmu_log, extra={"reset.method": 1})
    try:
        lat, lon = s.f.getReal([s.vr["truth.latitude"], s.vr["truth.longitude"]])
        s.f.setReal([s.vr["fix.latitude"], s.vr["fix.longitude"]], [lat, lon])
        s.f.setBoolean([s.vr["fix.valid"]], [True])
        fmu_log.clear()
        for k in range(3):
            s.f.doStep(float(k), 1.0)
        assert s.f.getInteger([s.vr["reset.count"]]) == [1]
        assert "external fix" in fmu_log.text()
        s.f.setBoolean([s.vr["fix.valid"]], [False]); s.f.doStep(3.0, 1.0)
        s.f.setBoolean([s.vr["fix.valid"]], [True]); s.f.doStep(4.0, 1.0)
        assert s.f.getInteger([s.vr["reset.count"]]) == [2]
        assert s.f.getReal([s.vr["reset.last_time"]]) == [4.0]
    finally:
        s.close()


def test_new_error_outputs_are_ins_minus_truth(fmu_path, fmu_log):
    """error.up, error.pitch, error.roll are INS minus truth in their declared units (a level
    attitude with 2 deg pitch and -1 deg roll; the internal truth sits on the inputs), and the
    psi and position-angle outputs satisfy eq (8): phi = psi + delta-theta."""
    s = Slave(fmu_path, fmu_log, extra={"truth.pitch": 2.0, "truth.roll": -1.0, "truth.height": 40.0,
                                        "seed": 4})
    try:
        for k in range(600):
            s.f.doStep(float(k), 1.0)
        g = dict(zip(["ins.height", "ins.pitch", "ins.roll", "ins.latitude",
                      "error.up", "error.pitch", "error.roll", "error.delta_latitude", "error.delta_longitude",
                      "error.phi_east", "error.psi_east", "error.phi_up", "error.psi_up", "error.north"],
                     s.f.getReal([s.vr[n] for n in [
                         "ins.height", "ins.pitch", "ins.roll", "ins.latitude",
                         "error.up", "error.pitch", "error.roll", "error.delta_latitude",
                         "error.delta_longitude", "error.phi_east", "error.psi_east", "error.phi_up",
                         "error.psi_up", "error.north"]])))
        assert g["error.up"] == pytest.approx(g["ins.height"] - 40.0, abs=1e-9)
        assert g["error.pitch"] == pytest.approx((g["ins.pitch"] - 2.0) * 60.0, abs=1e-6)
        assert g["error.roll"] == pytest.approx((g["ins.roll"] + 1.0) * 60.0, abs=1e-6)
        assert abs(g["error.pitch"]) > 1e-4 and g["error.up"] != 0.0
        lat = math.radians(30.3947)  # the truth latitude (the default truth.latitude)
        # delta-theta = [-dL, dlon cos L, dlon sin L] (arcmin)
        assert g["error.phi_east"] - g["error.psi_east"] == pytest.approx(-g["error.delta_latitude"], abs=1e-9)
        assert g["error.phi_up"] - g["error.psi_up"] == pytest.approx(g["error.delta_longitude"] * math.sin(lat),
                                                                    abs=1e-6)
        assert np.sign(g["error.delta_latitude"]) == np.sign(g["error.north"])
    finally:
        s.close()


def test_output_list_is_the_core_table_plus_metrics(fmu_path):
    """The FMU's outputs are the core's output table (the CLI's CSV columns, name + unit) and
    the FMU's metrics.* outputs; examples/cosim reads this list instead of writing it."""
    from cosim import output_names
    md = read_model_description(str(fmu_path))
    reals, ints = output_names(md)
    names = list(reals) + list(ints)
    for n in ("error.up", "error.v_up", "error.psi_east", "error.psi_north", "error.roll", "error.pitch",
              "error.delta_latitude", "error.delta_longitude", "ins.v_up", "metrics.phi_up_after_t2"):
        assert n in names, n
    assert set(ints) == {"turntable.position", "reset.count"}


# ------------------------------------------------------------------ Trajectory.fmu through FMU2Slave

def test_trajectory_fmu_state_errors_and_fixes(fmu_path, fmu_log):
    """Trajectory.fmu: choice as Integer, bad kind named, GNSS pulse, state round trip bit-identical."""
    md = read_model_description(str(TRAJ_FMU))
    assert md.coSimulation.modelIdentifier == "Trajectory"
    v = {x.name: x for x in md.modelVariables}
    assert v["trajectory.kind"].type == "Integer" and v["trajectory.kind"].max == "3"
    assert not [x for x in md.modelVariables if x.type == "Enumeration"]
    d = extract(str(TRAJ_FMU))
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="Trajectory", instanceName="traj")
        fmu_log.clear()
        s.instantiate(callbacks=fmu_log.register())
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        with pytest.raises(FMICallException):
            s.setInteger([v["trajectory.kind"].valueReference], [7])
        assert "trajectory.kind" in fmu_log.text() and "7" in fmu_log.text()
        s.reset()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setInteger([v["trajectory.kind"].valueReference], [2])
        s.setReal([v["trajectory.duration"].valueReference, v["gnss.t1"].valueReference], [1.0, 0.01])
        s.exitInitializationMode()
        out = [v[n].valueReference for n in ("truth.latitude", "truth.heading", "truth.v_north", "fix.latitude")]
        valid = [v["fix.valid"].valueReference]
        pulses = []
        for k in range(40):
            s.doStep(float(k), 1.0)
            if s.getBoolean(valid)[0]:
                pulses.append(k + 1)
        assert pulses == [36]
        st = s.getFMUstate()
        blob = s.serializeFMUstate(st)
        for k in range(40, 60):
            s.doStep(float(k), 1.0)
        a = s.getReal(out)
        s.setFMUstate(s.deSerializeFMUstate(blob))
        for k in range(40, 60):
            s.doStep(float(k), 1.0)
        assert s.getReal(out) == a
        s.freeFMUstate(st)
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)


class TrajSlave:
    """Trajectory.fmu through FMU2Slave, initialized with `params` (a CSV path as `file`)."""

    def __init__(self, sink, params, file=None, stop=None):
        self.md = read_model_description(str(TRAJ_FMU))
        self.v = {x.name: x for x in self.md.modelVariables}
        self.dir = extract(str(TRAJ_FMU))
        self.f = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier="Trajectory",
                           instanceName="traj")
        self.f.instantiate(callbacks=sink.register())
        self.f.setupExperiment(startTime=0.0, stopTime=stop)
        self.f.enterInitializationMode()
        for k, x in params.items():
            (self.f.setInteger if self.v[k].type == "Integer" else self.f.setReal)([self.vr(k)], [x])
        if file is not None:
            self.f.setString([self.vr("trajectory.file")], [str(file)])

    def vr(self, name):
        return self.v[name].valueReference

    def close(self):
        try:
            self.f.freeInstance()
        finally:
            shutil.rmtree(self.dir, ignore_errors=True)


def write_east_csv(path, rows, v_east=10.0):
    lines = ["time_s,latitude_deg,longitude_deg,height_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,heading_deg"]
    lines += [f"{k},30.3947,{114.3494 + k * v_east / 96000.0},25,{v_east},0,0,0,0,90" for k in range(rows)]
    path.write_text("\n".join(lines) + "\n")


def test_trajectory_csv_past_its_rows_is_refused_as_by_the_cli(fmu_log, tmp_path):
    """M4: the CLI refuses a run longer than its CSV; Trajectory.fmu refuses the same file for the
    same run (stop time past the last row) instead of holding the vehicle at rest with fmi2OK."""
    csv = tmp_path / "short.csv"
    write_east_csv(csv, 101)
    scen = tmp_path / "s.toml"
    scen.write_text(f'[truth]\nkind = "csv"\npath = "{csv}"\n[run]\nduration_h = {150 / 3600}\ncomm_step_s = 1.0\n')
    cli = subprocess.run([str(ROOT / "target" / "release" / "drins"), "run", str(scen),
                          "--out", str(tmp_path / "o.csv")], capture_output=True, text=True)
    if cli.returncode == 127 or "No such file" in cli.stderr:
        pytest.skip("target/release/drins is not built")
    assert cli.returncode != 0 and "the CSV ends at t = 100 s" in cli.stderr, cli.stderr
    fmu_log.clear()
    s = TrajSlave(fmu_log, {"trajectory.kind": 3}, file=csv, stop=150.0)
    try:
        with pytest.raises(FMICallException):
            s.f.exitInitializationMode()
        assert "trajectory.file" in fmu_log.text() and "[0, 100] s" in fmu_log.text(), fmu_log.text()
    finally:
        s.close()
    # Without a stop time the steps inside the rows run and the one past the last row fails.
    s = TrajSlave(fmu_log, {"trajectory.kind": 3}, file=csv)
    try:
        s.f.exitInitializationMode()
        for k in range(100):
            s.f.doStep(float(k), 1.0)
        assert s.f.getReal([s.vr("truth.v_east")]) == [10.0]
        fmu_log.clear()
        with pytest.raises(FMICallException):
            s.f.doStep(100.0, 1.0)
        assert "has no truth at t = 101 s" in fmu_log.text(), fmu_log.text()
    finally:
        s.close()


def test_trajectory_state_bytes_are_validated_and_small(fmu_log, tmp_path):
    """M6: Trajectory.fmu's fmi2DeSerializeFMUstate accepted 7 136 of 7 983 byte-overwritten states
    (3 then gave NaN outputs with fmi2OK, 67 could never step again), trailing bytes, and a 162-MB
    state for a 200-MB CSV. Through fmpy: trailing bytes and a truncation are refused; every
    byte-overwritten state that is accepted steps and reads finite outputs; a CSV trajectory's
    state does not grow with the file."""
    s = TrajSlave(fmu_log, {"trajectory.kind": 2, "trajectory.duration": 1.0, "gnss.t1": 0.05,
                            "gnss.t2": 0.1})
    outs = [x.valueReference for x in s.md.modelVariables if x.causality == "output" and x.type == "Real"]
    try:
        s.f.exitInitializationMode()
        for k in range(3):
            s.f.doStep(k * 100.0, 100.0)
        good = s.f.serializeFMUstate(s.f.getFMUstate())
        for bad in (good + b"\0", good[:-1]):
            with pytest.raises(FMICallException):
                s.f.deSerializeFMUstate(bad)
            s.f.reset()
        rng = np.random.default_rng(6)
        accepted = rejected = 0
        for _ in range(400):
            b = bytearray(good)
            for i in rng.integers(len(b) // 2, len(b), size=rng.integers(1, 8)):
                b[i] = int(rng.integers(0, 256))
            try:
                st = s.f.deSerializeFMUstate(bytes(b))
            except FMICallException:
                rejected += 1
                s.f.reset()
                continue
            accepted += 1
            s.f.setFMUstate(st)
            fmu_log.clear()
            try:
                t = s.f.getRealStatus(2)  # fmi2LastSuccessfulTime
                for k in range(3):
                    s.f.doStep(t + 10.0 * k, 10.0)
            except FMICallException:
                # A state that may not step (Terminated, Error) or not by 10 s (its stop time).
                assert "Illegal call sequence" in fmu_log.text() or "stopTime" in fmu_log.text(), \
                    fmu_log.text()
            assert all(math.isfinite(x) for x in s.f.getReal(outs))
            s.f.freeFMUstate(st)
        print(f"Trajectory state bytes through fmpy: {accepted} accepted and stepped, {rejected} rejected")
        assert accepted > 0 and rejected > 0
    finally:
        s.close()
    sizes = []
    for rows in (100, 200_000):
        csv = tmp_path / f"east{rows}.csv"
        write_east_csv(csv, rows)
        s = TrajSlave(fmu_log, {"trajectory.kind": 3}, file=csv)
        try:
            s.f.exitInitializationMode()
            s.f.doStep(0.0, 10.0)
            sizes.append(len(s.f.serializeFMUstate(s.f.getFMUstate())) - len(str(csv)))
        finally:
            s.close()
    print(f"Trajectory state of a {csv.stat().st_size / 1e6:.1f}-MB CSV: {sizes[1]} bytes")
    assert sizes[0] == sizes[1] < 1000, sizes


def test_trajectory_set_real_arrays_are_atomic(fmu_log):
    """L4: fmi2SetReal of Trajectory.fmu applied the elements before a bad one. Now the array is
    checked whole: nothing of it is applied."""
    s = TrajSlave(fmu_log, {})
    try:
        noise, dur = s.vr("gnss.noise"), s.vr("trajectory.duration")
        fmu_log.clear()
        with pytest.raises(FMICallException):
            s.f.setReal([noise, dur], [7.0, -1.0])
        assert "trajectory.duration" in fmu_log.text() and "-1" in fmu_log.text()
        assert s.f.getReal([noise]) == [3.0]
    finally:
        s.close()
