"""Make `pymodelica_lite` importable from a source checkout that is not installed."""

import importlib.util
import sys
from pathlib import Path

if importlib.util.find_spec("pymodelica_lite") is None:
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))
