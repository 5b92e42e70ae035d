"""The documentation rule of issue 10 for `library/PlanarMechanics` (and the MultiBody types
it shares): every class carries a description string, every parameter a description, and
every Real parameter a unit (an `SI` type or a `unit` modifier). Read with pml's parser."""

from __future__ import annotations

from pathlib import Path

import pytest

from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax.parser import parse

ROOT = Path(__file__).resolve().parents[2]
FILES = sorted((ROOT / "library" / "PlanarMechanics").rglob("*.mo")) + [
    ROOT / "library" / "Modelica" / "Mechanics" / "MultiBody" / "Types.mo"]
# parameter types without a unit: logical, integral, textual and enumeration types
UNITLESS = {"Boolean", "Integer", "String", "StateSelect"}


def _classes(c: A.ClassDef, path: str):
    yield path, c
    spec = c.specifier
    if isinstance(spec, A.LongClassSpecifier):
        for section in spec.sections:
            for e in getattr(section, "elements", ()):
                if isinstance(e, A.ClassDef):
                    yield from _classes(e, f"{path}.{e.name}")


def _description(c: A.ClassDef) -> str:
    spec = c.specifier
    if isinstance(spec, A.LongClassSpecifier):
        return "".join(s.value for s in spec.description)
    d = getattr(spec, "description", None)
    return d.text if d is not None else ""


def _has_unit(clause: A.ComponentClause, decl: A.ComponentDecl) -> bool:
    mods = decl.modification.class_modification if decl.modification else None
    args = getattr(mods, "arguments", ()) if mods else ()
    return str(clause.type_name).startswith("SI.") or any(
        isinstance(a, A.ElementModification) and str(a.name) == "unit" for a in args)


def _problems(file: Path) -> list[str]:
    sd = parse(file.read_text(encoding="utf-8"), str(file))
    out = []
    for top in sd.classes:
        for path, c in _classes(top, top.name):
            if not _description(c).strip():
                out.append(f"{path}: class without a description")
            spec = c.specifier
            if not isinstance(spec, A.LongClassSpecifier):
                continue
            for section in spec.sections:
                for e in getattr(section, "elements", ()):
                    if not (isinstance(e, A.ComponentClause)
                            and e.type_prefix.variability is A.Variability.PARAMETER):
                        continue
                    for d in e.components:
                        if d.description is None or not d.description.text.strip():
                            out.append(f"{path}.{d.name}: parameter without a description")
                        type_name = str(e.type_name)
                        if (type_name not in UNITLESS and ".Types." not in type_name
                                and not _has_unit(e, d) and type_name == "Real"):
                            out.append(f"{path}.{d.name}: Real parameter without a unit")
    return out


def test_the_planar_library_is_read():
    assert len(FILES) > 30


@pytest.mark.parametrize("file", FILES, ids=lambda p: str(p.relative_to(ROOT / "library")))
def test_classes_and_parameters_are_described(file):
    assert _problems(file) == []
