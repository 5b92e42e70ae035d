"""Shared helpers of the end-to-end tests: the test models live in `models/` (one class per
`.nmo` file, the file named like the class); each is compiled once per session."""

from __future__ import annotations

from pathlib import Path

import pytest

import pymodelica_lite as pml

MODELS = Path(__file__).resolve().parent / "models"

_compiled: dict[str, pml.Model] = {}


def model_file(name: str) -> Path:
    """The `.nmo` file of the test model `name`."""
    return MODELS / f"{name}.nmo"


def compile_model(name: str) -> pml.Model:
    """The compiled test model `name` (compiled on first use; compiled models are reusable
    for many runs, which is part of what these tests rely on)."""
    if name not in _compiled:
        _compiled[name] = pml.compile(name, file=model_file(name))
    return _compiled[name]


@pytest.fixture
def model():
    """`model("RCDischarge")` -> the compiled model."""
    return compile_model
