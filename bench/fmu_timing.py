"""Wall time of a long co-simulation of DualAxisINS.fmu through fmpy (BENCHMARKS.md).

Runs examples/cosim's FMU2Slave loop (one instance, the Wuhan-Kaifeng land vehicle,
1 s communication step, 200 Hz IMU inside the FMU) for --hours and prints the split between the
truth model, the FMU calls and recording, plus the FMU-internal share estimated from the native
rate (--native-msps, from `cargo bench --bench pipeline`).

    .venv/bin/python bench/fmu_timing.py --hours 13.3 [--fmu target/fmu/DualAxisINS.fmu]
"""
import argparse
import resource
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "examples"))

from cosim import cosimulate, format_timing  # noqa: E402
from models.land_vehicle import LandVehicle  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--hours", type=float, default=13.3)
ap.add_argument("--fmu", default=str(REPO / "target" / "fmu" / "DualAxisINS.fmu"))
ap.add_argument("--record-every", type=float, default=60.0)
ap.add_argument("--native-msps", type=float, default=0.0, help="native M samples/s (for the FMU-internal estimate)")
a = ap.parse_args()

t0 = time.perf_counter()
model = LandVehicle(duration_h=max(a.hours, 1.0), seed=1)
t_model_build = time.perf_counter() - t0
t_end = round(a.hours * 3600.0)
res = cosimulate(model, {"tpr": {"reset.method": 2}}, t_end, step=1.0, record_every=a.record_every,
                 fmu_path=a.fmu, progress=False)
t = res.timing
print("fmpy co-simulation: %.1f h at 1 s steps (%d steps), model built in %.2f s" % (a.hours, res.steps, t_model_build))
print(format_timing(res))
if a.native_msps > 0:
    ticks = t_end * 200.0
    inside = ticks / (a.native_msps * 1e6)
    print("FMU-internal physics at the native rate: %.1f s of the %.1f s FMU-call time; fmpy/ctypes/driver "
          "overhead in the FMU calls: %.1f s (%.0f us per step)"
          % (inside, t["fmu"], t["fmu"] - inside, 1e6 * (t["fmu"] - inside) / max(1, res.steps)))
    print("scaled to 133 h: %.0f s wall" % (t["total"] * 133.0 / a.hours))
print("peak RSS %.0f MB" % (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0))
