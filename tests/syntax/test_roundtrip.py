"""Round trip `parse -> print -> parse` (STYLE.md section 5; pycparser's
`_assert_ctoc_correct`): for every library file and every correct test input, the printed
text parses back to an equal AST (spans aside) and printing is idempotent. A property test
does the same for random expression trees, which exercises every precedence case."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pymodelica_lite.diagnostics import Span
from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax.parser import parse
from pymodelica_lite.syntax.printer import print_equation, print_expr, print_stored_definition

ROOT = Path(__file__).resolve().parents[2]


def _is_excluded(path: Path) -> bool:
    if "bad" in path.relative_to(ROOT).parts[:-1]:
        return True
    with path.open(encoding="utf-8") as f:
        return "// status: incorrect" in f.readline()


def _source_files() -> list[Path]:
    files = [*(ROOT / "library").rglob("*.mo"), *(ROOT / "library").rglob("*.nmo"),
             *(ROOT / "tests").rglob("*.nmo")]
    return sorted(p for p in set(files) if p.is_file() and not _is_excluded(p))


FILES = _source_files()


def test_there_are_files_to_round_trip() -> None:
    assert any(p.is_relative_to(ROOT / "library") for p in FILES)
    assert ROOT / "tests" / "syntax" / "data" / "all_constructs.nmo" in FILES


@pytest.mark.parametrize("path", FILES, ids=[str(p.relative_to(ROOT)) for p in FILES])
def test_round_trip(path: Path) -> None:
    name = str(path.relative_to(ROOT))
    tree = parse(path.read_text(encoding="utf-8"), name)
    printed = print_stored_definition(tree)
    reparsed = parse(printed, name)
    assert reparsed == tree
    assert print_stored_definition(reparsed) == printed


# ------------------------------------------------------------------ random expressions

S = Span("t.nmo", 1, 1, 1, 2)


def _ref(name: str, *subs: A.Subscript) -> A.ComponentRef:
    return A.ComponentRef(parts=(A.RefPart(name=name, subscripts=subs, span=S),), span=S)


_leaves = st.one_of(
    st.integers(0, 99).map(lambda v: A.IntegerLit(value=v, span=S)),
    st.sampled_from(["1.5", "2e3", "0.25E-2", "3.", "1.0e+2"]).map(
        lambda t: A.RealLit(text=t, span=S)),
    st.sampled_from(["a", "b", "x1", "'q r'"]).map(_ref),
    st.booleans().map(lambda v: A.BoolLit(value=v, span=S)),
    st.sampled_from(["", "s", r"\"q\"\n"]).map(lambda r: A.StringLit(raw=r, span=S)),
)


def _compound(children: st.SearchStrategy[A.Expr]) -> st.SearchStrategy[A.Expr]:
    index = st.builds(lambda r: A.ForIndex(name="i", range=r, span=S), st.none() | children)
    return st.one_of(
        st.builds(lambda op, l, r: A.BinaryOp(op=op, left=l, right=r, span=S),
                  st.sampled_from(list(A.BinaryOperator)), children, children),
        st.builds(lambda op, e: A.UnaryOp(op=op, operand=e, span=S),
                  st.sampled_from(list(A.UnaryOperator)), children),
        st.builds(lambda bs, e: A.IfExpr(branches=tuple(bs), else_value=e, span=S),
                  st.lists(st.tuples(children, children), min_size=1, max_size=2), children),
        st.builds(lambda a, s, b: A.Range(start=a, step=s, stop=b, span=S),
                  children, st.none() | children, children),
        st.builds(lambda args, named: A.Call(func=_ref("f"), args=tuple(args), named=tuple(
            A.NamedArg(name=f"n{k}", value=v, span=S) for k, v in enumerate(named)), span=S),
                  st.lists(children, max_size=2), st.lists(children, max_size=2)),
        st.builds(lambda e, i: A.Call(func=_ref("sum"), args=(e,), iterators=(i,), span=S),
                  children, index),
        st.builds(lambda es: A.ArrayConstructor(elements=tuple(es), span=S),
                  st.lists(children, min_size=1, max_size=3)),
        st.builds(lambda e, i: A.ArrayConstructor(elements=(e,), iterators=(i,), span=S),
                  children, index),
        st.builds(lambda rows: A.MatrixConstructor(rows=tuple(map(tuple, rows)), span=S),
                  st.lists(st.lists(children, min_size=1, max_size=2), min_size=1, max_size=2)),
        st.builds(lambda subs: _ref("x", *subs),
                  st.lists(children | st.just(A.Colon(span=S)) | st.just(A.End(span=S)),
                           min_size=1, max_size=2)),
    )


_exprs = st.recursive(_leaves, _compound, max_leaves=10)


def _binding(text: str) -> A.Expr:
    tree = parse(f"model M\n  Real y = {text};\nend M;\n", "expr.nmo")
    (clause,) = tree.classes[0].specifier.sections[0].elements
    return clause.components[0].modification.binding


@settings(max_examples=400, deadline=None)
@given(_exprs)
def test_expression_round_trip(expr: A.Expr) -> None:
    assert _binding(print_expr(expr)) == expr


@settings(max_examples=200, deadline=None)
@given(_exprs)
def test_equation_round_trip(lhs: A.Expr) -> None:
    # The left side of an equation is a simple_expression: no bare if-expression there.
    eq = A.SimpleEquation(lhs=lhs, rhs=A.IntegerLit(value=0, span=S), span=S)
    tree = parse(f"model M\nequation\n{print_equation(eq)}\nend M;\n", "eq.nmo")
    assert tree.classes[0].specifier.sections[1].equations == (eq,)
