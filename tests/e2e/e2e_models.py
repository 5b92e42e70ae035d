"""The end-to-end test models: `models/` holds one class per `.nmo` file, the file named
like the class; `compile_model` compiles each once per test session (compiled models are
reusable for many runs, which these tests rely on)."""

from __future__ import annotations

from pathlib import Path

import pymodelica_lite as pml

MODELS = Path(__file__).resolve().parent / "models"

_compiled: dict[str, pml.Model] = {}


def model_file(name: str) -> Path:
    """The `.nmo` file of the test model `name`."""
    return MODELS / f"{name}.nmo"


def compile_model(name: str) -> pml.Model:
    """The compiled test model `name` (compiled on first use)."""
    if name not in _compiled:
        _compiled[name] = pml.compile(name, file=model_file(name))
    return _compiled[name]
