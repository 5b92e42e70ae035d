"""The fast driver of the LALR tables (syntax.fastparse) against lark's own parser.

The same text must give the same AST with the same spans, node for node (spans take no
part in `==`, so the comparison walks them too), and every error must be lark's: the fast
driver hands failing texts to lark. Annotations are kept as text and parsed on first use;
once parsed they are the nodes an eager parse builds, and a syntax error inside one is
still found (and reported, by lark) when the file is parsed."""

from __future__ import annotations

import dataclasses
import os
import pickle
from pathlib import Path

import pytest

from pymodelica_lite.diagnostics import Span
from pymodelica_lite.errors import ParseError
from pymodelica_lite.frontend.parse_cache import ParseCache, is_lazy, parse_file
from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax import fastparse as F
from pymodelica_lite.syntax import parser as P

ROOT = Path(__file__).resolve().parents[2]
MSL = Path(os.environ.get("PML_MSL", ROOT.parent / "shared" / "msl-4.1.0"))


def lark_parse(text: str, filename: str = "<string>") -> A.StoredDefinition:
    """The AST by lark alone (the parser as it was before the fast driver)."""
    saved = P._fast  # noqa: SLF001
    with P._lock:  # noqa: SLF001
        P._get_parser()  # noqa: SLF001
        P._fast = None  # noqa: SLF001
        try:
            return P.parse(text, filename)
        finally:
            P._fast = saved  # noqa: SLF001


def fast_parse(text: str, filename: str = "<string>") -> A.StoredDefinition:
    """The AST by the fast driver alone (no fallback to lark)."""
    with P._lock:  # noqa: SLF001
        fast = P.fast_parser()
        assert fast is not None
        P._builder.begin(filename)  # noqa: SLF001
        try:
            return fast.parse(text)
        finally:
            P._builder.end()  # noqa: SLF001


def difference(a, b, path: str = "") -> str | None:
    """Where `a` and `b` differ, spans and classes included (reading the fields of a lazy
    annotation parses it); None if nowhere."""
    for x in (a, b):
        if F.is_lazy_annotation(x):
            x.modification  # noqa: B018 - parses it
        elif F.is_lazy_modification(x):
            x.arguments  # noqa: B018 - parses it
        elif isinstance(x, A.ClassDef) and is_lazy(x):
            x.specifier  # noqa: B018 - loads the body from the cache's blob
    if type(a) is not type(b):
        return f"{path}: {type(a).__name__} != {type(b).__name__}"
    if isinstance(a, Span):
        return None if tuple(a) == tuple(b) else f"{path}: {a} != {b}"
    if isinstance(a, (tuple, list)):
        if len(a) != len(b):
            return f"{path}: {len(a)} != {len(b)} items"
        for i, (x, y) in enumerate(zip(a, b)):
            if (d := difference(x, y, f"{path}[{i}]")) is not None:
                return d
        return None
    if dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            if (d := difference(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}")):
                return d
        return None
    return None if a == b else f"{path}: {a!r} != {b!r}"


def nodes(x):
    """Every node under `x` (not entering lazy annotations)."""
    stack = [x]
    while stack:
        n = stack.pop()
        if isinstance(n, (tuple, list)) and not isinstance(n, Span):
            stack.extend(n)
        elif dataclasses.is_dataclass(n):
            yield n
            if F.is_lazy_annotation(n) or F.is_lazy_modification(n):
                continue
            stack.extend(getattr(n, f.name) for f in dataclasses.fields(n))


def same_error(text: str) -> ParseError:
    """parse(text) fails exactly as lark alone fails on it; that error."""
    with pytest.raises(ParseError) as fast:
        P.parse(text, "e.mo")
    with pytest.raises(ParseError) as slow:
        lark_parse(text, "e.mo")
    a, b = fast.value, slow.value
    assert a.diagnostics == b.diagnostics  # code, message, span, hint and notes
    assert str(a) == str(b)
    return a


ANNOTATED = """\
within Lib;
model M "doc"
  parameter Real k(min = -1e-3) = 2 "gain" annotation(Dialog(group = "G", enable = k > 0),
    choices(choice = 1 "one", choice = 2 "two"));
  Real x[2] annotation(Placement(transformation(extent = {{-10, -10}, {10, 10}},
    origin = {- 40, +2.5e1}, rotation = 90)));
  replaceable package P = Q constrainedby R "r" annotation(choicesAllMatching = true);
equation
  connect(a, b) annotation(Line(points = {{0, 0}, /* kink */ {1, 1}}, color = {0, 0, 255}));
  x = {1, 2} annotation(__Vendor(f(x, y = {1, {2}}), g = if a then {1} else [1, 2; 3, 4]));
  annotation(Icon(graphics = {Line(points = {{-80, 0}, {80, 0}}), Text(extent = {{-1, 1},
    {1, -1}}, textString = "%name")}), experiment(StopTime = 10, Tolerance = 1e-6),
    Documentation(info = "<html>a (b) \\"c\\"</html>"));
end M;
function f
  input Real u;
  output Real y;
external "C" y = g(u) annotation(Library = "m", IncludeDirectory = "modelica://M");
  annotation(derivative(order = 2) = df, Inline = true);
end f;
"""


def test_annotated_text_same_ast_and_spans():
    fast = fast_parse(ANNOTATED, "a.mo")
    lazy = [n for n in nodes(fast) if F.is_lazy_annotation(n)]
    assert len(lazy) == 8  # every annotation was kept as text
    assert difference(fast, lark_parse(ANNOTATED, "a.mo")) is None
    assert not any(F.is_lazy_annotation(n) for n in nodes(fast))  # all parsed by then
    assert all(type(n) is A.Annotation for n in nodes(fast) if isinstance(n, A.Annotation))


def test_lazy_annotation_parsed_on_first_read():
    sd = P.parse(ANNOTATED, "a.mo")
    ann = sd.classes[0].specifier.annotation
    assert F.is_lazy_annotation(ann)
    assert isinstance(ann, A.Annotation)  # it is an annotation before it is parsed
    assert ann.span == Span("a.mo", 11, 3, 13, 54)
    eager = lark_parse(ANNOTATED, "a.mo").classes[0].specifier.annotation
    # reading it builds its arguments; theirs stay text until read
    icon, experiment, documentation = ann.modification.arguments
    assert [str(a.name) for a in ann.modification.arguments] == ["Icon", "experiment",
                                                                 "Documentation"]
    assert all(F.is_lazy_modification(a.modification.class_modification)
               for a in (icon, experiment, documentation))
    stop_time = experiment.modification.class_modification.arguments[0]
    assert not F.is_lazy_modification(experiment.modification.class_modification)
    assert F.is_lazy_modification(icon.modification.class_modification)
    assert (str(stop_time.name), stop_time.modification.binding.value) == ("StopTime", 10)
    assert stop_time.span == Span("a.mo", 12, 51, 12, 64)
    assert ann.modification == eager.modification
    assert not F.is_lazy_annotation(ann) and type(ann) is A.Annotation
    assert difference(ann, eager) is None
    # comparing, hashing and printing an unparsed annotation parse it first
    for probe in (lambda a: a == eager, hash, repr):
        fresh = P.parse(ANNOTATED, "a.mo").classes[0].specifier.annotation
        assert F.is_lazy_annotation(fresh)
        probe(fresh)
        assert type(fresh) is A.Annotation


def test_damaged_annotation_text_is_a_load_error():
    """Text that does not parse (a damaged cache entry: the cache checks CRCs, so only
    by hand here) is reported as a damaged cache, never as a traceback."""
    from pymodelica_lite.errors import LoadError

    ann = P.parse(ANNOTATED, "a.mo").classes[0].specifier.annotation
    ann.__dict__["_src"] = "(x = )"
    with pytest.raises(LoadError) as e:
        ann.modification  # noqa: B018
    assert e.value.code == "L207" and e.value.diagnostics[0].span == ann.span


def test_lazy_annotation_pickles_as_text(tmp_path):
    sd = P.parse(ANNOTATED, "a.mo")
    back = pickle.loads(pickle.dumps(sd))
    assert F.is_lazy_annotation(back.classes[0].specifier.annotation)
    assert difference(back, lark_parse(ANNOTATED, "a.mo")) is None
    # through the parse cache, in its own pickles
    f = tmp_path / "M.mo"
    f.write_text(ANNOTATED, encoding="utf-8")
    cache = ParseCache(tmp_path / "cache")
    parse_file(f, cache)
    warm = parse_file(f, cache)
    assert cache.hits == 1
    ann = warm.classes[0].specifier.annotation
    assert F.is_lazy_annotation(ann)
    assert difference(warm, lark_parse(ANNOTATED, str(f))) is None


@pytest.mark.parametrize("text", [
    # errors inside annotations are found when the file is parsed
    "model M annotation(Icon(graphics = {Line(points = {{0, 0}, {1, 1}}, )}));\nend M;",
    "model M annotation(Icon(x = ));\nend M;",
    "model M annotation(x = {1, 2x});\nend M;",
    "model M annotation(x = {1.5e3.2});\nend M;",
    "model M annotation(x = {});\nend M;",
    "model M annotation(x = {1, });\nend M;",
    "model M annotation(x = {{1, 2}, {3, 4}} {1});\nend M;",
    "model M annotation(x = \"a \\q b\");\nend M;",
    "model M annotation(x = \"open);\nend M;",
    "model M annotation(x = 1 /* open);\nend M;",
    "model M annotation(x = f(a.b = 1));\nend M;",
    "model M annotation(x = 1) annotation(y = 2);\nend M;",
    "model M annotation(x = (1);\nend M;",
    "model M annotation(x = 1)\nend M;",
    "model M annotation(x = 1);",
    "model M annotation(",
    "model M\n  Real x annotation(Dialog(group = \"G\")) = 1;\nend M;",
    "model M\n  Real x annotation(Dialog(group = \"G\"));\nend N;",
    # errors outside annotations, and lexical errors, as before
    "model M\n  Real x = 1 +;\nend M;",
    "model M\n  Real x = 2e;\nend M;",
    "model M\n  Real x = 'a\nb';\nend M;",
    "model M\n  Real x = 1 & 2;\nend M;",
    "model M\nequation\n  x;\nend M;",
])
def test_errors_are_lark_s(text):
    same_error(text)


@pytest.mark.parametrize("text", [
    "", "within;", "within A.B;\nmodel M end M;", "model M end M;",
    "model M\n  Real x[end] = {1, 2};\nequation\n  y = x[end - 1] + initial();\nend M;",
    "model M annotation();\nend M;",
    "model M annotation(x = {-1, +2, 3.}, y = {{{1}}}, z = {{{{1}}}});\nend M;",
    "model M annotation(x = {1e+5, 2E-3}, y = {1 // line\n, 2});\nend M;",
    "model M annotation(x = 'q x'.y, '\u00e9t\u00e9' = \"\u00e9\");\nend M;",
])
def test_small_texts_same_ast_and_spans(text):
    assert difference(fast_parse(text, "s.mo"), lark_parse(text, "s.mo")) is None


def _library_files(root: Path) -> list[Path]:
    return sorted(p for p in root.rglob("*") if p.suffix in (".mo", ".nmo"))


def test_bundled_library_same_ast_and_spans():
    files = _library_files(ROOT / "library")
    assert len(files) > 50
    for f in files:
        text = f.read_text(encoding="utf-8")
        d = difference(fast_parse(text, str(f)), lark_parse(text, str(f)))
        assert d is None, f"{f}: {d}"


@pytest.mark.slow
def test_real_msl_same_ast_and_spans():
    """Every third file of the real MSL 4.1.0 (most of its text is annotations; every
    file with PML_MSL_EVERY=1: lark takes minutes over all of them)."""
    if not (MSL / "Modelica" / "package.mo").is_file():
        pytest.skip(f"the MSL 4.1.0 sources are not at {MSL} (set PML_MSL to the folder that "
                    "holds Modelica/, ModelicaServices/ and Complex.mo)")
    files = _library_files(MSL)
    assert len(files) > 2500
    for f in files[::int(os.environ.get("PML_MSL_EVERY", "3"))]:
        text = f.read_text(encoding="utf-8")
        d = difference(fast_parse(text, str(f)), lark_parse(text, str(f)))
        assert d is None, f"{f}: {d}"
