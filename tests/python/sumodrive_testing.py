"""Shared set-up of the Python package's tests: Gymnasium or a skip (exit 77), the package, and
small fast scenarios (town01's two smoke routes, light traffic)."""

import os
import sys
import tempfile
import unittest

SKIP = 77  # CTest's SKIP_RETURN_CODE for these tests

try:
    import gymnasium  # noqa: F401
except ImportError:
    print("SKIPPED: gymnasium is not importable (pip install gymnasium, or put "
          "../shared/third_party/gymnasium-1.3.0 on PYTHONPATH)")
    sys.exit(SKIP)

import sumodrive  # noqa: E402

SOURCE_DIR = os.environ.get("SUMODRIVE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SMOKE = os.path.join(SOURCE_DIR, "experiments", "configs", "smoke.yaml")
DEMO = os.path.join(SOURCE_DIR, "experiments", "configs", "demo.yaml")
EXPERT = os.path.join(SOURCE_DIR, "experiments", "models", "agent_ppo.pt")
def model(name):
    """A shipped model checkpoint (experiments/models/NAME)."""
    return os.path.join(SOURCE_DIR, "experiments", "models", name)


LIGHT = {"traffic": {"vehicles": 10, "pedestrians": 10}}


def temp_dir():
    """A folder unique to this test run (outside the source tree), removed at exit."""
    d = tempfile.TemporaryDirectory(prefix="sumodrive_pytest_")
    unittest.addModuleCleanup(d.cleanup)
    return d.name


def main():
    unittest.main(verbosity=2)
