"""Report of a two-fix reset co-simulation: the summary table and summary.md.

The figures of merit are the FMU's ``metrics.*`` outputs, i.e. the core's one definition
(drins::metrics, ``TprMetricsBuilder``: "after t2" means t >= t2 - 1 us, the window is
t2 <= t <= t2 + W) observed at every communication point; this module only reads their final
values and formats them.
"""

from __future__ import annotations

import json

from .driver import Result

METHODS = {"tpr": 2, "conventional": 1}

# Table 1 after calibration, the sensor model of the paper's analysis (eqs 10-11):
# biases, g-dependent bias and noise at their Table 1 values (the FMU defaults),
# scale factors and misalignments calibrated out. With the raw 30 ppm / 20"
# every 180-degree turntable flip tilts the IMU by about pi*20" = 1' and the
# level errors ripple by +-0.7', which the paper's Fig. 11 (< 0.1') does not show.
CALIBRATED = {"gyro.scale_factor_sigma": 0.0, "gyro.misalignment_sigma": 0.0,
              "accel.scale_factor_sigma": 0.0, "accel.misalignment_sigma": 0.0}
LABELS = {"tpr": "TPR", "conventional": "conventional reset"}


def summary(res: Result, window_h=None):
    """Rows of the summary table, one per instance (method), from the final values of the
    FMU's metrics.* outputs. ``window_h``: the ``metrics.window`` the run used (the max radial
    error over t2 <= t <= t2 + window_h gets a column), or None for no window column."""
    rows = []
    for name, r in res.runs.items():
        def last(k):
            return float(r[k][-1])
        row = {"method": LABELS.get(name, name),
               "phi_U just before t2 [arcmin]": last("metrics.phi_up_before_t2"),
               "phi_U just after t2 [arcmin]": last("metrics.phi_up_after_t2"),
               "TPR estimate [arcmin]": last("tpr.azimuth_estimate")}
        if window_h is not None:
            row["max radial t2 to t2 + %g h [m]" % window_h] = last("metrics.max_radial_window")
        row["max radial after t2 [m]"] = last("metrics.max_radial_after_t2")
        row["RMS radial after t2 [m]"] = last("metrics.rms_radial_after_t2")
        row["resets"] = int(r["reset.count"][-1])
        rows.append(row)
    return rows


def markdown_table(rows):
    cols = list(rows[0])
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        cells = []
        for c in cols:
            v = r[c]
            cells.append(v if isinstance(v, str) else ("%d" % v if isinstance(v, int) else "%.4g" % v))
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def format_timing(res: Result) -> str:
    if not res.timing:
        return "timing: (re-plotted from CSV)"
    t = res.timing
    n = len(res.runs)
    threads = t.get("threads", 1)
    return ("wall %.1f s: model %.1f s, FMU calls %.1f s (%d instance(s) x %d steps on %d thread(s), %.0f us "
            "of wall time per step and instance), recording %.2f s, setup %.2f s"
            % (t["total"], t["model"], t["fmu"], n, res.steps, threads, t["fmu_step_us"], t["record"],
               t["setup"]))


def write_report(out_dir, title, run_line, table, res, hours, csvs, pngs, replot=False):
    """Writes summary.md (and timing.json for a fresh run) and prints the run's report."""
    max_track = max(res.max_tracking_error.values())
    md = ["# " + title, "", run_line, "", table, "",
          "Max truth.tracking_error: %.3g m. %s." % (max_track, format_timing(res)), ""]
    (out_dir / "summary.md").write_text("\n".join(md))
    if not replot:
        (out_dir / "timing.json").write_text(json.dumps({"hours": hours, **res.timing,
                                                       "max_tracking_error_m": max_track}, indent=1))
    print()
    print(table)
    print()
    print("max truth.tracking_error %.3g m" % max_track)
    print("CSV: " + ", ".join(str(p) for p in csvs))
    print("plots: " + ", ".join(str(p) for p in pngs))
    print("summary: %s" % (out_dir / "summary.md"))
