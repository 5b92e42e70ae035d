"""The registry of diagnostic codes (`pymodelica_lite.errors`) against the source and the docs.

The source is read as Python syntax trees, not with a regular expression: a code is *used*
wherever a string literal of the form `X123` stands outside a docstring, and *raised* where
it is an argument of a call (an error or diagnostic constructor, or a helper that builds
one), also inside a conditional expression, or is assigned to a name or attribute `code`.
A code that is only compared (`e.code == "F406"`) is not raised."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

import pymodelica_lite
from pymodelica_lite import errors
from pymodelica_lite.diagnostics import Severity
from pymodelica_lite.errors import CODES, Phase, lookup, markdown

SRC = Path(pymodelica_lite.__file__).resolve().parent
ROOT = Path(__file__).resolve().parents[2]
CODE = re.compile(r"[PLIFSCR][0-9]{3}")


def _docstrings(tree: ast.AST) -> set[int]:
    """The ids of the docstring nodes of a module, its classes and functions."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                out.add(id(body[0].value))
    return out


def _codes_in(expr: ast.AST) -> list[ast.Constant]:
    """Code literals that `expr` evaluates to: itself, or the branches of `a if c else b`
    and of `a or b` (the condition of a conditional expression is not a value)."""
    match expr:
        case ast.Constant(value=str(v)) if CODE.fullmatch(v):
            return [expr]
        case ast.IfExp(body=a, orelse=b):
            return _codes_in(a) + _codes_in(b)
        case ast.BoolOp(values=vs):
            return [c for v in vs for c in _codes_in(v)]
    return []


def _is_code_target(t: ast.AST) -> bool:
    return isinstance(t, ast.Name) and t.id == "code" or \
        isinstance(t, ast.Attribute) and t.attr == "code"


def scan(text: str) -> tuple[list[tuple[str, int]], list[tuple[str, int]]]:
    """(every code literal, the raised ones) of one module's text, each with its line."""
    tree = ast.parse(text)
    skip = _docstrings(tree)
    used = [(n.value, n.lineno) for n in ast.walk(tree)
            if isinstance(n, ast.Constant) and isinstance(n.value, str)
            and CODE.fullmatch(n.value) and id(n) not in skip]
    raised: list[ast.Constant] = []
    for n in ast.walk(tree):
        match n:
            case ast.Call(args=args, keywords=kws):
                for a in [*args, *(k.value for k in kws)]:
                    raised += _codes_in(a)
            case ast.Assign(targets=ts, value=v) if any(map(_is_code_target, ts)):
                raised += _codes_in(v)
            case ast.AnnAssign(target=t, value=v) if v is not None and _is_code_target(t):
                raised += _codes_in(v)
    return used, [(c.value, c.lineno) for c in raised]


def _scan_source() -> tuple[dict[str, list[str]], dict[str, list[str]]]:
    """code -> places (file:line) for the whole package: used, and raised."""
    used: dict[str, list[str]] = {}
    raised: dict[str, list[str]] = {}
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC.parent)
        u, r = scan(path.read_text(encoding="utf-8"))
        for table, found in ((used, u), (raised, r)):
            for code, line in found:
                table.setdefault(code, []).append(f"{rel}:{line}")
    return used, raised


@pytest.fixture(scope="module")
def source_codes():
    return _scan_source()


# ------------------------------------------------------------------ registry vs source


def test_every_code_in_the_source_is_registered(source_codes) -> None:
    used, _ = source_codes
    missing = {c: places for c, places in sorted(used.items()) if c not in CODES}
    assert not missing, f"codes in the source but not in pymodelica_lite/errors.py: {missing}"


def test_every_registered_code_is_raised(source_codes) -> None:
    _, raised = source_codes
    unused = sorted(set(CODES) - set(raised))
    assert not unused, f"registered codes that nothing raises: {unused}"


def test_the_scan_reads_the_whole_package(source_codes) -> None:
    # a scan of the wrong directory would find nothing and pass the first test vacuously
    used, raised = source_codes
    assert len(list(SRC.rglob("*.py"))) > 50
    assert {"P101", "L202", "I314", "F411", "S509", "C605", "R708"} <= set(raised)
    assert set(raised) <= set(used)


# ------------------------------------------------------------------ the scanner can fail


SAMPLE = '''
"""Module docstring naming F999 is not a use."""
class E(Exception):
    """F998 in a class docstring is not a use either."""
    code = "S597"

def f(x, e):
    """Nor F997 here."""
    if e.code == "F406":
        return None
    raise E("X" if x else "C699", "message")

def g(flag):
    code = "L299" if flag else "L298"
    return Diagnostic(code=code or "R799", message="m")

def h():
    return E(code="I399")
'''


def test_scanner_finds_codes_in_calls_conditionals_and_assignments() -> None:
    used, raised = scan(SAMPLE)
    assert sorted(c for c, _ in used) == ["C699", "F406", "I399", "L298", "L299", "R799", "S597"]
    assert sorted(c for c, _ in raised) == ["C699", "I399", "L298", "L299", "R799", "S597"]
    assert ("C699", 11) in raised  # with its line


def test_scanner_ignores_codes_in_comments_and_other_strings() -> None:
    used, raised = scan('x = "not F401"  # F402\nz = f("F4011", "f403", "F40")\n')
    assert used == [] and raised == []


# ------------------------------------------------------------------ the registry itself


def test_codes_sit_in_their_phase_range() -> None:
    for key, e in CODES.items():
        assert key == e.code and CODE.fullmatch(e.code), e
        assert e.code[0] == e.phase.letter and int(e.code[1]) == e.phase.hundreds, e
    assert [p.range for p in Phase] == ["P1xx", "L2xx", "I3xx", "F4xx", "S5xx", "C6xx", "R7xx"]


def test_every_phase_has_codes_and_every_meaning_is_one_line() -> None:
    assert {e.phase for e in CODES.values()} == set(Phase)
    for e in CODES.values():
        assert e.meaning and "\n" not in e.meaning and len(e.meaning) <= 110, e
        assert e.meaning == e.meaning.strip() and not e.meaning.endswith("."), e
        # the run's warnings (R712-R714: chattering, min/max, far from the guesses)
        # and an unusable drawing (F413)
        # are never errors
        assert e.severities and (Severity.ERROR in e.severities
                                 or e.code in WARNING_ONLY), e


def test_codes_are_listed_in_order() -> None:
    assert list(CODES) == sorted(CODES, key=lambda c: (list(Phase).index(CODES[c].phase), c))


def test_the_registry_is_read_only() -> None:
    with pytest.raises(TypeError):
        CODES["X001"] = CODES["P101"]  # type: ignore[index]
    with pytest.raises(AttributeError):
        CODES["P101"].meaning = "changed"  # type: ignore[misc]


WARNING_ONLY = {"F413", "R712", "R713", "R714"}  # F413: a drawing never makes a model invalid


def test_the_outer_without_inner_code_is_also_a_warning() -> None:
    assert CODES["I314"].severities == (Severity.ERROR, Severity.WARNING)
    assert {e.code for e in CODES.values() if Severity.WARNING in e.severities} \
        == {"I314"} | WARNING_ONLY
    assert all(CODES[c].severities == (Severity.WARNING,) for c in WARNING_ONLY)


def test_lookup() -> None:
    assert lookup("F411") is CODES["F411"]
    assert lookup(" f411\n") is CODES["F411"]
    assert CODES["F411"].phase is Phase.FLATTEN
    assert lookup("F499") is None and lookup("") is None and lookup("P1") is None


# ------------------------------------------------------------------ the documentation


def test_reference_document_is_up_to_date() -> None:
    doc = ROOT / "docs" / "error-codes.md"
    assert doc.read_text(encoding="utf-8") == markdown(), (
        "docs/error-codes.md is stale: python -m pymodelica_lite.errors --markdown "
        "> docs/error-codes.md")


def test_reference_document_has_a_table_per_phase_with_every_code() -> None:
    text = markdown()
    for phase in Phase:
        assert f"## {phase.range}: {phase.title}\n" in text
    rows = re.findall(r"^\| ([A-Z][0-9]{3}) \| (.+) \|$", text, re.MULTILINE)
    assert [c for c, _ in rows] == list(CODES)
    assert dict(rows)["F411"] == CODES["F411"].meaning


def test_readme_links_the_reference() -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "(docs/error-codes.md)" in readme
    assert "pml explain CODE" in readme


def test_module_main_prints_the_reference(capsys) -> None:
    assert errors.main(["--markdown"]) == 0
    assert capsys.readouterr().out == markdown()
    assert errors.main([]) == 2
    assert "usage" in capsys.readouterr().err
