"""Property test (issue 2, "Tests"): random token deletions, insertions, replacements and
swaps in the library files never make the parser raise anything but a `PmlError`, and
every error it raises has a span inside the text and renders.

The files are cut into tokens by a crude regular expression (identifiers, numbers, strings,
comments, operators, punctuation, whitespace). Inserted tokens come from the same file or
from a list of fragments that are hard on a lexer. Files longer than `_MAX_LINES` are cut
to a window of lines around the first mutation so that each example stays cheap."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, event, given, note, settings
from hypothesis import strategies as st

from pymodelica_lite.diagnostics import PmlError, Span
from pymodelica_lite.errors import ParseError
from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax.parser import parse

ROOT = Path(__file__).resolve().parents[2]
LIBRARY = ROOT / "library"

_TOKEN = re.compile(r"""
      "(?:[^"\\]|\\.)*"                # string
    | '(?:[^'\\]|\\.)*'                # quoted identifier
    | //[^\n]*                         # line comment
    | /\*.*?\*/                        # block comment
    | [A-Za-z_][A-Za-z_0-9]*           # identifier or keyword
    | [0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?   # number
    | :=|==|<=|>=|<>|\.\+|\.-|\.\*|\./|\.\^     # two-character operators
    | [-+*/^<>=.,;:()\[\]{}]           # one-character operators and punctuation
    | \s+                              # whitespace
    | .                                # anything else
""", re.VERBOSE | re.DOTALL)

TRICKY = ['"', "/*", "*/", "'", "end", ";", "(", ")", "1.2.3", "\u00e9", "\x00", "@", "//",
          "\\", "end if", "initial(", "[", "]", "{", "}", ".", ":=", "=", "within",
          "1e", "\t", "\ufeff", "model", "equation", "annotation(", ",", "'a", '"\\q"',
          "der", "::", "..", "-", "^"]

_MAX_LINES = 80
_WINDOW = 20  # lines kept on each side of the mutation point in a long file


def tokenize(text: str) -> list[str]:
    return _TOKEN.findall(text)


@dataclass(frozen=True)
class Source:
    name: str
    text: str
    tokens: tuple[str, ...]
    words: tuple[str, ...]  # the non-blank tokens, to draw insertions from


def _load() -> list[Source]:
    out = []
    for path in sorted(LIBRARY.rglob("*.mo")):
        text = path.read_text(encoding="utf-8")
        tokens = tuple(tokenize(text))
        words = tuple(sorted({t for t in tokens if not t.isspace()}))
        out.append(Source(str(path.relative_to(ROOT)), text, tokens, words))
    return out


SOURCES = _load()


# ------------------------------------------------------------------ the tokenizer and the sources


def test_sources_are_there() -> None:
    assert len(SOURCES) > 10
    assert all(s.tokens for s in SOURCES)


@pytest.mark.parametrize("source", SOURCES, ids=[s.name for s in SOURCES])
def test_tokenizer_is_lossless_and_the_file_parses(source: Source) -> None:
    assert "".join(source.tokens) == source.text
    assert isinstance(parse(source.text, source.name), A.StoredDefinition)


def test_tokenizer_splits_crudely() -> None:
    assert tokenize('x:=a.*b "s\\"t" // c\n/* d */1.5e3') == [
        "x", ":=", "a", ".*", "b", " ", '"s\\"t"', " ", "// c", "\n", "/* d */", "1.5e3"]


# ------------------------------------------------------------------ mutations


@dataclass(frozen=True)
class Case:
    name: str
    original: str
    text: str


def _window(text: str, center: int) -> str:
    lines = text.split("\n")
    if len(lines) <= _MAX_LINES:
        return text
    lo = max(0, center - _WINDOW)
    return "\n".join(lines[lo:center + _WINDOW])


def _skip_blank(tokens: list[str], i: int) -> int:
    """The first non-blank token at or after i (or i itself if there is none)."""
    for j in range(i, len(tokens)):
        if not tokens[j].isspace():
            return j
    return i


@st.composite
def cases(draw) -> Case:
    source = draw(st.sampled_from(SOURCES))
    tokens = list(source.tokens)
    first_at: int | None = None  # character offset of the first mutation
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["delete", "insert", "replace", "swap"]))
        n = len(tokens)
        i = _skip_blank(tokens, draw(st.integers(0, max(n - 1, 0)))) if n else 0
        if first_at is None:
            first_at = sum(len(t) for t in tokens[:i])
        if kind == "delete" and n:
            del tokens[i]
        elif kind in ("insert", "replace"):
            new = draw(st.sampled_from(TRICKY) | st.sampled_from(source.words))
            if draw(st.booleans()):
                new = " " + new + " "
            if kind == "replace" and n:
                tokens[i] = new
            else:
                tokens.insert(i, new)
        elif kind == "swap" and n > 1:
            j = i + 1 if draw(st.booleans()) else draw(st.integers(0, n - 1))
            j = _skip_blank(tokens, min(j, n - 1))
            tokens[i], tokens[j] = tokens[j], tokens[i]
    text = "".join(tokens)
    center = source.text.count("\n", 0, first_at or 0)
    return Case(source.name, _window(source.text, center), _window(text, center))


# ------------------------------------------------------------------ the property

def check_error(err: PmlError, text: str, name: str) -> None:
    """A user error: a code of the parse phase, a span inside the text, and a rendering."""
    assert isinstance(err, ParseError)
    assert re.fullmatch(r"P1\d\d", err.code), err.code
    assert err.message
    sp = err.span
    assert sp is not None and sp.file == name
    lines = text.split("\n")  # lark counts lines by '\n' only
    assert 1 <= sp.line <= len(lines) + 1, sp
    if sp.line <= len(lines):
        assert 1 <= sp.col <= len(lines[sp.line - 1]) + 1, sp
    assert (sp.line, sp.col) <= (sp.end_line, sp.end_col), sp
    for n in err.diagnostic.notes:
        if n.span is not None:
            assert 1 <= n.span.line <= len(lines) + 1, n.span
    rendered = err.render()
    assert isinstance(rendered, str)
    assert rendered.startswith(f"{name}:{sp.line}:{sp.col}: error[{err.code}]: ")
    if sp.line <= len(lines):
        # the excerpt shows the line the span points to, as lark counts lines (by '\n'
        # only, whatever other line breaks the text has; a CRLF line shown without '\r')
        shown = lines[sp.line - 1].removesuffix("\r").expandtabs(1)
        assert f" {sp.line} | {shown}" in rendered.split("\n")


@settings(max_examples=2000, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(case=cases())
def test_mutated_library_files_raise_only_pml_errors(case: Case) -> None:
    assume(case.text != case.original)
    note(f"{case.name}: {case.text!r}")
    try:
        tree = parse(case.text, case.name)
    except PmlError as err:
        event(f"error {err.code}")
        check_error(err, case.text, case.name)
    else:
        event("parsed")
        assert isinstance(tree, A.StoredDefinition)
        assert tree.file == case.name


# ---------------------------------------------------------- fixed cases; the checker can fail


@pytest.mark.parametrize(("text", "code"), [
    ('model M\n  Real x = "abc;\nend M;\n', "P106"),   # unterminated string
    ("model M\n  Real x; /* open\nend M;\n", "P107"),  # unterminated comment
    ("model M\n  Real x = 1.2.3;\nend M;\n", "P105"),  # malformed number
    ("model M\n  Real \u00e9;\nend M;\n", "P104"),     # non-ASCII name
    ("model M\n  Real x\x00;\nend M;\n", "P104"),      # NUL character
    ("model M\n  Real @x;\nend M;\n", "P104"),         # stray character
    ("model M\n  Real 'x;\nend M;\n", "P109"),         # unterminated quoted name
    ("model M\n  Real x;\n", "P103"),                  # missing end
    ("model M\n  Real x;\nend N;\n", "P110"),          # mismatched end name
    ("", None),                                       # empty is fine
    ("\ufeffmodel M end M;", None),                   # BOM is blank
])
def test_fixed_examples(text: str, code: str | None) -> None:
    try:
        tree = parse(text, "fixed.nmo")
    except PmlError as err:
        check_error(err, text, "fixed.nmo")
        assert err.code == code, err.render()
    else:
        assert code is None
        assert isinstance(tree, A.StoredDefinition)


def test_error_checker_rejects_a_span_outside_the_text() -> None:
    bad = ParseError("P101", "made up", Span("x.nmo", 9, 1, 9, 2))
    with pytest.raises(AssertionError):
        check_error(bad, "model M\nend M;\n", "x.nmo")


@pytest.mark.parametrize("brk", ["\f", "\r", "\x85", "\u2028"], ids=["ff", "cr", "nel", "ls"])
def test_render_shows_the_line_of_the_span(brk: str) -> None:
    text = f"model M // a{brk}b\n  Real x\n  Real y;\nend M;\n"
    with pytest.raises(ParseError) as info:
        parse(text, "lines.nmo")
    assert info.value.span.line == 2
    assert " 2 |   Real x" in info.value.render().split("\n")


def test_render_shows_a_crlf_line_without_its_cr() -> None:
    text = "model M\r\n  Real x\r\n  Real y;\r\nend M;\r\n"
    with pytest.raises(ParseError) as info:
        parse(text, "crlf.nmo")
    assert info.value.span.line == 2
    rendered = info.value.render().split("\n")
    assert " 2 |   Real x" in rendered
    assert not any("\r" in line for line in rendered)
