"""Shared fixtures for the FMU tests (tests/python/test_fmu*.py).

* ``fmu_path`` (session): runs ``cargo xtask fmu`` once (incremental, ~0.3 s when up to date) and
  returns ``target/fmu/DualAxisINS.fmu``.
* fmpy 0.3.32 workaround: ``Input.__init__`` allocates exactly 9 input derivatives; we resize the
  buffer to the real number of continuous inputs in the signal table (DualAxisINS has 9 per truth
  frame, truth.* or local.*, so this is a no-op for one frame's inputs and a guard for more).
* ``fmu_log`` (session): ONE logger callback for the whole process. fmpy's native logger proxy keeps a
  single process-global target; every test that instantiates registers this same object, so no
  callback is ever garbage-collected while an instance might still log through it.
"""

from __future__ import annotations

import ctypes
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import fmpy.simulation as _fs  # noqa: E402

_orig_input_init = _fs.Input.__init__


def _input_init(self, *a, **k):
    _orig_input_init(self, *a, **k)
    self.continuous = [c._replace(derivatives=(c.values._type_ * len(c.values))())
                       for c in getattr(self, "continuous", [])]


_fs.Input.__init__ = _input_init

FMU = ROOT / "target" / "fmu" / "DualAxisINS.fmu"


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    if os.environ.get("DRINS_SKIP_XTASK") != "1":
        subprocess.run(["cargo", "xtask", "fmu"], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    assert FMU.exists(), f"{FMU} was not built"
    return FMU


class LogSink:
    """Collects (instance, status, category, message) from every FMU instance in the process."""

    def __init__(self):
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        self.messages: list[tuple[str, int, str, str]] = []
        self.callbacks = fmi2CallbackFunctions()
        self._logger = fmi2CallbackLoggerTYPE(self.log)
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)

    def log(self, env, name, status, category, message):
        self.messages.append((name.decode(), status, category.decode(), message.decode()))

    def register(self):
        """(Re)points fmpy's process-global proxy at this sink; call before every instantiate."""
        from fmpy.logging import addLoggerProxy
        addLoggerProxy(ctypes.byref(self.callbacks))
        return self.callbacks

    def python_logger(self, *args):
        """The same sink as a plain Python logger for simulate_fmu(logger=...)."""
        self.log(*args)

    def clear(self):
        self.messages.clear()

    def text(self) -> str:
        return "\n".join(m[3] for m in self.messages)


_SINK = None


@pytest.fixture(scope="session")
def fmu_log() -> LogSink:
    global _SINK
    if _SINK is None:
        _SINK = LogSink()
    return _SINK
