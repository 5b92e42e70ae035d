"""Same names, checked (issue 10): every class of the bundled `library/Modelica` exists at the
same path in the real Modelica Standard Library 4.1.0, with the same restriction, and each of
its public components (parameters, constants, connectors, variables; declared or inherited)
exists there too, with the same type, variability, causality, flow prefix and number of
dimensions. A class may declare fewer elements than the MSL's, never others.

The MSL is read with pml's own parser (`Library`, lazily: only the files on the way to the
classes we have, and to their base classes). The comparison is syntactic: names are resolved
by the lookup rules that matter for declarations (spec 5.3: local and enclosing classes,
imports, top level), not by instantiation, so that parts of the MSL that pml cannot
instantiate do not stand in the way.

The MSL folder is `../shared/msl-4.1.0` next to the checkout, or `$PML_MSL`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pytest

from pymodelica_lite.errors import ParseError
from pymodelica_lite.frontend.library import Library
from pymodelica_lite.syntax import ast as A

ROOT = Path(__file__).resolve().parents[2]
OURS = ROOT / "library"
MSL = Path(os.environ.get("PML_MSL", ROOT.parent / "shared" / "msl-4.1.0"))

PREDEFINED = {"Real", "Integer", "Boolean", "String", "StateSelect", "AssertionLevel",
              "ExternalObject", "Clock"}


class _Msl:
    """The MSL library; a class that cannot be read (a file on the way does not parse) is
    absent, and remembered as unparsed."""

    def __init__(self, path: Path) -> None:
        self._lib = Library([path])
        self._found: dict[tuple[str, ...], object] = {}
        self.unparsed: dict[tuple[str, ...], str] = {}

    def lookup(self, parts: tuple[str, ...]):
        if parts not in self._found:
            try:
                self._found[parts] = self._lib.lookup(parts)
            except ParseError as e:
                self.unparsed[parts] = e.diagnostics[0].render()
                self._found[parts] = None
        return self._found[parts]

    def unparsed_prefix(self, parts: tuple[str, ...]) -> str | None:
        """Why `parts` could not be looked up, if a file on the way failed to parse."""
        for k in range(1, len(parts) + 1):
            if parts[:k] in self.unparsed:
                return self.unparsed[parts[:k]]
        return None


@dataclass(frozen=True)
class Element:
    """What must agree between our declaration of a public component and the MSL's."""

    type: str  # full name of the declared type
    variability: str
    causality: str
    connector: str  # flow / stream / none
    dims: int

    def __str__(self) -> str:
        words = [w for w in (self.connector, self.variability, self.causality)
                 if w not in ("", "none", "continuous")]
        return " ".join([*words, self.type + "[:]" * self.dims])


def _enclosing_scopes(full: tuple[str, ...]):
    for k in range(len(full), 0, -1):
        yield full[:k]


def _import_target(clause: A.ImportClause, first: str) -> tuple[str, ...] | None:
    parts = clause.name.parts
    match clause.kind:
        case A.ImportKind.QUALIFIED:
            return parts if parts[-1] == first else None
        case A.ImportKind.RENAMING:
            return parts if clause.alias == first else None
        case A.ImportKind.MULTIPLE:
            return (*parts, first) if first in clause.names else None
        case A.ImportKind.UNQUALIFIED:
            return (*parts, first)
    return None


def _exists(lib: Library | _Msl, parts: tuple[str, ...]) -> bool:
    """The class exists, or would be in an MSL file that pml cannot parse yet (the MSL's
    Blocks/Types.mo holds the external table objects: its enumerations count as there)."""
    if lib.lookup(parts) is not None:
        return True
    return isinstance(lib, _Msl) and lib.unparsed_prefix(parts) is not None


def _resolve(lib: Library | _Msl, scope: tuple[str, ...], name: A.Name) -> str:
    """The full name of the class `name` written inside the class `scope` (spec 5.3, as far as
    declarations need it: local/enclosing classes, then imports of that scope, then the top
    level); '?name' if it is not found."""
    parts = name.parts
    if name.is_global:
        return ".".join(parts)
    first = parts[0]
    for s in _enclosing_scopes(scope):
        if _exists(lib, (*s, first)):
            return ".".join((*s, *parts))
        cls = lib.lookup(s)
        spec = cls.definition.specifier if cls is not None else None
        if isinstance(spec, A.LongClassSpecifier):
            for el in spec.elements:
                if isinstance(el, A.ImportClause):
                    target = _import_target(el, first)
                    if target is not None and _exists(lib, target):
                        return ".".join((*target, *parts[1:]))
    if first in PREDEFINED and len(parts) == 1:
        return first
    if lib.lookup((first,)) is not None:
        return ".".join(parts)
    return "?" + ".".join(parts)


def _public_elements(lib: Library, full: tuple[str, ...], seen=()) -> dict[str, Element]:
    """The public components of the class `full`, inherited ones included."""
    cls = lib.lookup(full)
    assert cls is not None, full
    spec = cls.definition.specifier
    if not isinstance(spec, A.LongClassSpecifier) or full in seen:
        return {}
    out: dict[str, Element] = {}
    for section in spec.sections:
        if not isinstance(section, A.ElementSection) or section.visibility != A.Visibility.PUBLIC:
            continue
        for el in section.elements:
            if isinstance(el, A.ExtendsClause):
                base = _resolve(lib, full[:-1], el.name)
                if not base.startswith("?") and base not in PREDEFINED:
                    out.update(_public_elements(lib, tuple(base.split(".")), (*seen, full)))
            elif isinstance(el, A.ComponentClause):
                tp = el.type_prefix
                for decl in el.components:
                    out[decl.name] = Element(
                        type=_resolve(lib, full, el.type_name),
                        variability=tp.variability.value, causality=tp.causality.value,
                        connector=tp.connector.value,
                        dims=len(el.type_subscripts) + len(decl.subscripts))
    return out


def _shape(lib: Library, full: tuple[str, ...]) -> str:
    """What a short class or an enumeration is: its base type or its literals."""
    spec = lib.lookup(full).definition.specifier
    match spec:
        case A.ShortClassSpecifier():
            return f"= {spec.causality.value} {_resolve(lib, full[:-1], spec.type_name)}"
        case A.EnumerationSpecifier():
            return "enumeration(" + ", ".join(lit.name for lit in spec.literals) + ")"
    return "long class"


def _mismatches(ours: Library, msl: _Msl, full: tuple[str, ...]) -> list[str]:
    dotted = ".".join(full)
    theirs = msl.lookup(full)
    if theirs is None:
        if msl.unparsed_prefix(full) is not None:
            return []  # reported by the test as unchecked
        return [f"{dotted}: no such class in the MSL"]
    mine = ours.lookup(full)
    out = []
    r1, r2 = mine.definition.restriction, theirs.definition.restriction
    if r1 != r2:
        out.append(f"{dotted}: a {r1.value} here, a {r2.value} in the MSL")
    s1, s2 = _shape(ours, full), _shape(msl, full)
    if s1 != s2 and "long class" not in (s1, s2):
        out.append(f"{dotted}: {s1} here, {s2} in the MSL")
    msl_elements = _public_elements(msl, full)
    for name, el in sorted(_public_elements(ours, full).items()):
        other = msl_elements.get(name)
        if other is None:
            out.append(f"{dotted}.{name}: no public element of that name in the MSL class")
        elif other != el:
            out.append(f"{dotted}.{name}: '{el}' here, '{other}' in the MSL")
    return out


@pytest.fixture(scope="module")
def libraries() -> tuple[Library, _Msl]:
    if not (MSL / "Modelica" / "package.mo").is_file():
        pytest.skip(f"the MSL 4.1.0 sources are not at {MSL} (set PML_MSL to the folder that "
                    "holds Modelica/package.mo)")
    return Library([OURS]), _Msl(MSL)


def _our_classes(lib: Library) -> list[tuple[str, ...]]:
    return [c.full_name for c in lib.walk(lib.find("Modelica"))]


def test_every_class_of_ours_is_in_the_msl_with_the_same_public_elements(libraries):
    ours, msl = libraries
    classes = _our_classes(ours)
    assert len(classes) > 100  # the walk found the library
    problems = [p for full in classes for p in _mismatches(ours, msl, full)]
    assert not problems, "\n".join(problems)
    unchecked = {".".join(c): msl.unparsed_prefix(c) for c in classes
                 if msl.unparsed_prefix(c) is not None}
    assert not unchecked, unchecked  # every MSL file on the way parses


def test_the_check_sees_a_wrong_type_and_an_extra_element(libraries):
    """The comparison is not vacuous: a class with an element the MSL lacks, and one with
    another type, are both reported."""
    ours, msl = libraries
    fake = Library([OURS])
    fake.add_source("within Modelica.Blocks.Sources;\n"
                    "block Constant \"A wrong constant\"\n"
                    "  parameter Integer k = 1;\n"
                    "  parameter Real extra = 0;\n"
                    "  extends Modelica.Blocks.Interfaces.SO;\n"
                    "end Constant;\n", "<fake>")
    problems = _mismatches(fake, msl, ("Modelica", "Blocks", "Sources", "Constant"))
    assert problems == [
        "Modelica.Blocks.Sources.Constant.extra: no public element of that name in the MSL class",
        "Modelica.Blocks.Sources.Constant.k: 'parameter Integer' here, 'parameter Real' in the MSL",
    ]
    assert _mismatches(ours, msl, ("Modelica", "Blocks", "Sources", "Constant")) == []


def test_files_with_external_functions_are_read_with_them(libraries):
    """Utilities.Strings and Blocks.Types are in files with external functions (issue 12):
    they parse as they are, external clauses included, and compare like the others."""
    ours, msl = libraries
    length = msl.lookup(("Modelica", "Utilities", "Strings", "length"))
    x = length.definition.specifier.external
    assert (x.language, x.function, str(x.output.parts[0].name)) == (
        "C", "ModelicaStrings_length", "result")
    init = ("Modelica", "Blocks", "Types", "Init")
    assert _shape(msl, init) == _shape(ours, init) == (
        "enumeration(NoInit, SteadyState, InitialState, InitialOutput)")
    assert not msl.unparsed
