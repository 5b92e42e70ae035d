"""The documentation rule of issue 11 for `library/NavalArchitecture`: every class carries a
description string, every parameter a description, and every Real parameter a unit. The reader
is the one of test_planar_docs.py (pml's parser)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("planar_docs", Path(__file__).with_name("test_planar_docs.py"))
_docs = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_docs)

FILES = sorted((ROOT / "library" / "NavalArchitecture").rglob("*.mo"))


def test_the_naval_library_is_read():
    assert len(FILES) > 20


@pytest.mark.parametrize("file", FILES, ids=lambda p: str(p.relative_to(ROOT / "library")))
def test_classes_and_parameters_are_described(file):
    assert _docs._problems(file) == []
