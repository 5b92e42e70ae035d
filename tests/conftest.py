"""Test-suite set-up: import `pymodelica_lite` from a source checkout that is not installed,
and keep every pml cache of the run in a temporary directory (never the user's ~/.cache)."""

import importlib.util
import os
import sys
import tempfile
from pathlib import Path

if importlib.util.find_spec("pymodelica_lite") is None:
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))

# set before pml is imported anywhere, so that lark's grammar cache lands here too
_CACHE = tempfile.TemporaryDirectory(prefix="pml-test-cache-")
os.environ["PML_CACHE_DIR"] = _CACHE.name


def pytest_unconfigure(config):
    _CACHE.cleanup()


def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true", default=False,
                     help="rewrite the expected results of the golden files")
