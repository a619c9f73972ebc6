"""Co-simulation of DualAxisINS.fmu through fmpy, by job:

* ``cosim.driver``: the FMU2Slave loop (``cosimulate``), external fixes (``Fix``, ``gps_fixes``),
  the output list read from modelDescription.xml (``output_names``);
* ``cosim.csvio``: results CSV per instance (``write_csv``, ``load_csv``);
* ``cosim.report``: the summary table from the FMU's metrics.* outputs (``summary``,
  ``markdown_table``, ``write_report``, ``format_timing``) and the shared run settings
  (``METHODS``, ``CALIBRATED``, ``LABELS``);
* ``cosim.plots``: Figs 10-14 analogues (``make_plots``).

examples/wuhan_kaifeng/run.py and examples/ship/run.py use it.
"""

from .csvio import load_csv, write_csv
from .driver import (TRUTH_INPUTS, Fix, Result, cosimulate, default_fmu_path, gps_fixes, metres_to_deg,
                     output_names)
from .plots import COLORS, make_plots
from .report import CALIBRATED, LABELS, METHODS, format_timing, markdown_table, summary, write_report

__all__ = ["CALIBRATED", "COLORS", "Fix", "LABELS", "METHODS", "Result", "TRUTH_INPUTS", "cosimulate",
           "default_fmu_path", "format_timing", "gps_fixes", "load_csv", "make_plots", "markdown_table",
           "metres_to_deg", "output_names", "summary", "write_csv", "write_report"]
