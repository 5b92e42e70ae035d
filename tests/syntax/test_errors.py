"""Bad inputs and the exact diagnostics they must produce (code, position, words, hint).

Each case is a piece of source, the error code, the 1-based line and column where the
caret must point, and fragments the message (and hint) must contain. The renders must
never show lark's terminal names (SEMICOLON, IDENT, $END, ...) nor a traceback.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from pymodelica_lite import api
from pymodelica_lite.diagnostics import PmlError
from pymodelica_lite.syntax.parser import parse

# (id, source, code, line, col, message fragment, hint fragment or None)
CASES = [
    ("missing-semicolon", "model M\n  Real x\n  Real y;\nend M;\n",
     "P102", 2, 9, "expected ';' after the declaration of 'x', found the name 'Real'", "ends with ';'"),
    ("missing-semicolon-equation", "model M\n  Real x;\nequation\n  x = 1\n  der(x) = 2;\nend M;\n",
     "P102", 4, 8, "expected ';' after the equation, found the keyword 'der'", None),
    ("missing-semicolon-after-end", "model A\nend A\nmodel B\nend B;\n",
     "P102", 2, 6, "expected ';' after 'end A', found the keyword 'model'", None),
    ("missing-semicolon-at-eof", "model M\nend M",
     "P102", 2, 6, "expected ';' after 'end M', found the end of the file", None),
    ("missing-end", "model M\n  Real x;\n",
     "P103", 2, 10, "the model 'M' (line 1) is not closed", "add 'end M;'"),
    ("missing-end-of-nested-class", "package P\n  model A\n    Real x;\nend P;\n",
     "P110", 4, 5, "the class 'A' (line 2) ends with 'end P'", "write 'end A;'"),
    ("mismatched-end-name", "model M\n  Real x;\nend N;\n",
     "P110", 3, 5, "the class 'M' (line 1) ends with 'end N'", "write 'end M;'"),
    ("end-without-name", "model M\n  Real x;\nend;\n",
     "P101", 3, 4, "expected the class name after 'end', found ';'", "write 'end M;'"),
    ("stray-semicolon", "model M\n  Real x;;\nend M;\n",
     "P101", 2, 10, "unexpected ';'", "remove the extra ';'"),
    ("stray-token", "model M\n  Real x;\n  )\nend M;\n",
     "P101", 3, 3, "found ')'", None),
    ("unterminated-string", 'model M "doc\n  Real x;\nend M;\n',
     "P106", 1, 9, "unterminated string literal", "close the string"),
    ("invalid-escape", 'model M "a\\qb"\nend M;\n',
     "P113", 1, 11, "invalid escape sequence '\\q'", "\\\\ for a backslash"),
    ("unterminated-comment", "model M\n /* hello\n  Real x;\nend M;\n",
     "P107", 2, 2, "unterminated comment", "'*/'"),
    ("unterminated-quoted-name", "model M\n  Real 'x y;\nend M;\n",
     "P109", 2, 8, "unterminated quoted identifier", None),
    ("bad-number-two-dots", "model M\n  Real x = 1.2.3;\nend M;\n",
     "P105", 2, 12, "malformed number literal '1.2.3'", "1e-3"),
    ("bad-number-no-exponent", "model M\n  Real x = 2e;\nend M;\n",
     "P105", 2, 12, "malformed number literal '2e'", None),
    ("keyword-as-name", "model M\n  Real model;\nend M;\n",
     "P108", 2, 8, "'model' is a reserved keyword and cannot be used as a name", "'model_'"),
    ("keyword-as-class-name", "model equation\nend equation;\n",
     "P108", 1, 7, "'equation' is a reserved keyword", None),
    ("misspelled-class-keyword", "modle M\n  Real x;\nend M;\n",
     "P101", 1, 1, "found the name 'modle'", "did you mean 'model'?"),
    ("misspelled-section-keyword", "model M\n  Real x;\nequaton\n  der(x) = -x;\nend M;\n",
     "P101", 4, 3, "expected a name, found the keyword 'der'", "did you mean 'equation'?"),
    ("misspelled-prefix", "model M\n  paramter Real x;\nend M;\n",
     "P102", 2, 16, "expected ';'", "did you mean 'parameter'?"),
    ("c-style-and", "model M\n  Boolean b = a && c;\nend M;\n",
     "P104", 2, 17, "unexpected character '&'", "'and'"),
    ("non-ascii-name", "model M\n  Real \u00e9t\u00e9;\nend M;\n",
     "P104", 2, 8, "unexpected character '\u00e9'", "quote other names"),
    ("equation-without-equals", "model M\nequation\n  x + 1;\nend M;\n",
     "P111", 3, 8, "expected '=' in this equation", "assert"),
    ("unclosed-parenthesis", "model M\n  Real x = (1 + 2;\nend M;\n",
     "P101", 2, 18, "expected ')' to close the '(' at 2:12, found ';'", None),
    ("unclosed-brace", "model M\n  Real x[2] = {1, 2;\nend M;\n",
     "P101", 2, 20, "expected '}' to close the '{' at 2:15", None),
    ("missing-comma-in-modification", "model M\n  Real x(start=1 fixed=true);\nend M;\n",
     "P101", 2, 18, "expected ')' to close the '(' at 2:9, found the name 'fixed'", None),
    ("connect-three-arguments", "model M\nequation\n  connect(a, b, c);\nend M;\n",
     "P101", 3, 15, "expected ')'", "connect takes exactly two connectors"),
    ("end-for-closes-if", "model M\nequation\n  if a then\n    x = 1;\n  end for;\nend M;\n",
     "P101", 5, 7, "expected 'end if' to close the 'if' at line 3, found 'end for'", "'end if;'"),
    ("missing-then", "model M\nequation\n  if a\n    x = 1;\n  end if;\nend M;\n",
     "P101", 3, 7, "expected 'then' after the condition of 'if' at line 3", None),
    ("missing-loop", "model M\nequation\n  for i in 1:3\n    x[i] = 1;\n  end for;\nend M;\n",
     "P101", 3, 15, "expected 'loop' after the for-range", None),
    ("else-without-if", "model M\nequation\n  else x = 1;\nend M;\n",
     "P101", 3, 3, "'else' without an open 'if'", None),
    ("assign-in-equation", "model M\nequation\n  x := 1;\nend M;\n",
     "P101", 3, 5, "expected '=' in an equation, found ':='", "algorithm sections"),
    ("equals-in-algorithm", "model M\nalgorithm\n  x = 1;\nend M;\n",
     "P101", 3, 5, "expected ':=' in an algorithm statement, found '='", None),
    ("double-equals", "model M\nequation\n  x = y = 1;\nend M;\n",
     "P102", 3, 8, "expected ';' after the equation, found '='", "'=='"),
    ("sign-after-operator", "model M\n  Real x = a * -b;\nend M;\n",
     "P101", 2, 16, "a sign cannot follow the operator '*'", "parentheses"),
    ("power-chain", "model M\n  Real x = a^b^c;\nend M;\n",
     "P101", 2, 15, "'^' cannot follow another power operator", "(a^b)^c"),
    ("comparison-chain", "model M\n  Boolean b = 1 < 2 < 3;\nend M;\n",
     "P101", 2, 21, "'<' cannot follow another comparison", "a < b and b < c"),
    ("empty-subscript", "model M\n  Real x[];\nend M;\n",
     "P101", 2, 10, "expected an expression or ':', found ']'", None),
    ("empty-modification-value", "model M\n  Real x(start=) = 1;\nend M;\n",
     "P101", 2, 16, "expected an expression", None),
    ("trailing-comma-in-call", "model M\n  Real x = f(1, );\nend M;\n",
     "P101", 2, 17, "expected an expression, found ')'", None),
    ("external-without-semicolon", 'function f\n  input Real u;\nexternal "C"\nend f;\n',
     "P102", 3, 13, "expected ';' after the external clause, found the keyword 'end'",
     'external "C" y = f(u)'),
    ("nul-character", "model M\n  Real x\x00;\nend M;\n",
     "P104", 2, 9, "unexpected character U+0000", None),
    # keywords in the wrong place, which are not names
    ("else-as-name", "model M\n  Real else;\nend M;\n",
     "P108", 2, 8, "'else' is a reserved keyword and cannot be used as a name", "'else_'"),
    ("not-after-comparison", "model M\nequation\n  x = a == not b;\nend M;\n",
     "P101", 3, 12, "'not' cannot follow '=='", "'a == (not b)'"),
    ("return-in-equation-section", "model M\nequation\n  return;\nend M;\n",
     "P101", 3, 3, "'return' is a statement, allowed only in an algorithm section", "'algorithm'"),
    ("connect-in-algorithm", "model M\nalgorithm\n  connect(a, b);\nend M;\n",
     "P101", 3, 3, "'connect' is allowed only in equation sections", "'equation' section"),
    ("reduction-without-expression", "model M\n  Real s = sum(for i in 1:3);\nend M;\n",
     "P101", 2, 16, "expected an expression before 'for'", "sum(x[i] for i in 1:n)"),
    # positions after a parenthesised expression are after its ')'
    ("parenthesised-equation-without-equals", "model M\nequation\n  (x + 1);\nend M;\n",
     "P111", 3, 10, "expected '=' in this equation", None),
    ("missing-semicolon-after-parenthesis", "model M\nequation\n  x = (a) then;\nend M;\n",
     "P102", 3, 10, "expected ';' after the equation, found the keyword 'then'", None),
]

_LARK_NAMES = re.compile(r"\b(SEMICOLON|IDENT|UNSIGNED_NUMBER|LPAR|RPAR|\$END|__ANON|EQUALS)\b")


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_bad_input_diagnostic(case):
    name, source, code, line, col, message, hint = case
    filename = f"{name}.nmo"
    with pytest.raises(PmlError) as info:
        parse(source, filename)
    err = info.value
    assert err.code == code, err.render()
    assert (err.span.file, err.span.line, err.span.col) == (filename, line, col), err.render()
    assert message in err.message, err.render()
    if hint is not None:
        assert err.hint is not None and hint in err.hint, err.render()
    text = err.render()
    assert text.startswith(f"{filename}:{line}:{col}: error[{code}]: ")
    assert "^" in text.splitlines()[2], text  # a caret line under the source line
    assert not _LARK_NAMES.search(text), text
    assert "Traceback" not in text


def test_at_least_25_distinct_bad_inputs():
    assert len({c[1] for c in CASES}) >= 25
    assert len({c[2] for c in CASES}) >= 10  # and they exercise many different codes


# ----------------------------------------------------------------------------- loader errors


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def test_within_mismatch(tmp_path, monkeypatch):
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "cache"))
    _write(tmp_path / "P" / "package.nmo", "package P\nend P;\n")
    _write(tmp_path / "P" / "M.nmo", "within Q;\nmodel M\nend M;\n")
    with pytest.raises(PmlError) as info:
        api.check("P.M", [tmp_path])
    err = info.value
    assert err.code == "L203"
    assert (err.span.line, err.span.col) == (1, 8)
    assert "says 'within Q;'" in err.message and "within P;" in err.message
    assert "within P;" in err.hint


def test_file_not_found(tmp_path, monkeypatch):
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "cache"))
    missing = tmp_path / "nothere.nmo"
    with pytest.raises(PmlError) as info:
        api.check(str(missing))
    assert info.value.code == "L201"
    assert f"file not found: {missing}" in info.value.message


def test_class_not_found_suggests_the_close_name(tmp_path, monkeypatch):
    monkeypatch.setenv("PML_CACHE_DIR", str(tmp_path / "cache"))
    with pytest.raises(PmlError) as info:
        api.check("Modelica.Mechanics.Translational.Components.Mas", [tmp_path])
    err = info.value
    assert err.code == "L202"
    assert "class 'Mas' not found in 'Modelica.Mechanics.Translational.Components'" in err.message
    assert "Modelica.Mechanics.Translational.Components.Mass" in err.hint
