"""Source spans of syntax nodes (STYLE.md section 4; pycparser `test_coords`).

Exact `(line, col, end_line, end_col)` of chosen nodes in one multi-line file: lines and
columns are 1-based, `end_col` is exclusive (`diagnostics.Span`). Then the properties every
parse must have: each node's span lies inside the text and inside its parent's span, and
spans take no part in equality."""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterator
from pathlib import Path

import pytest

from pymodelica_lite.diagnostics import Span
from pymodelica_lite.syntax import ast as A
from pymodelica_lite.syntax.parser import parse

ROOT = Path(__file__).resolve().parents[2]
FILE = "tank.nmo"

#         1         2         3         4         5         6
# 234567890123456789012345678901234567890123456789012345678901234
TEXT = """\
within Lib;
model Tank "a tank"
  parameter Real area(min = 0) = 2.5 "cross-section";
  Pin p, n;
  Real h(start = 1) annotation(Dialog(group = "G"));
equation
  der(h) = (p.i - n.i) / area;
  connect(p, n) annotation(Line(points = {{0, 0}, {1, 1}}));
  assert(h >= 0, "level must stay positive");
  annotation(experiment(StopTime = 10));
end Tank;
function f "doc"
  input Real u;
  output Real y;
algorithm
  y := -(u + 1);
  assert(y < 0, "neg");
  (y, ) := g(u);
end f;
model Holder
  replaceable Real k = 1 constrainedby Real "gain";
  Real w = f("\u00e9", v);
  Real z = g("one
two", z0);
end Holder;
"""


def pos(span: Span) -> tuple[int, int, int, int]:
    assert isinstance(span, Span)
    assert span.file == FILE
    return (span.line, span.col, span.end_line, span.end_col)


@pytest.fixture(scope="module")
def tree() -> A.StoredDefinition:
    return parse(TEXT, FILE)


@pytest.fixture(scope="module")
def tank(tree: A.StoredDefinition) -> A.ClassDef:
    return tree.classes[0]


@pytest.fixture(scope="module")
def func(tree: A.StoredDefinition) -> A.ClassDef:
    return tree.classes[1]


@pytest.fixture(scope="module")
def holder(tree: A.StoredDefinition) -> A.ClassDef:
    return tree.classes[2]


def _equations(cd: A.ClassDef) -> tuple[A.Equation, ...]:
    (sec,) = [s for s in cd.specifier.sections if isinstance(s, A.EquationSection)]
    return sec.equations


def _statements(cd: A.ClassDef) -> tuple[A.Statement, ...]:
    (sec,) = [s for s in cd.specifier.sections if isinstance(s, A.AlgorithmSection)]
    return sec.statements


# ------------------------------------------------------------------ classes


def test_class_def(tank: A.ClassDef) -> None:
    assert pos(tank.span) == (2, 1, 11, 9)


def test_class_name_span(tank: A.ClassDef) -> None:
    assert pos(tank.name_span) == (2, 7, 2, 11)


def test_class_end_name_span(tank: A.ClassDef) -> None:
    assert pos(tank.specifier.end_span) == (11, 5, 11, 9)


def test_second_class(func: A.ClassDef) -> None:
    assert pos(func.span) == (12, 1, 19, 6)
    assert pos(func.name_span) == (12, 10, 12, 11)


def test_class_description_string(tank: A.ClassDef) -> None:
    (doc,) = tank.specifier.description
    assert pos(doc.span) == (2, 12, 2, 20)


def test_stored_definition_starts_at_within(tree: A.StoredDefinition) -> None:
    assert pos(tree.span)[:2] == (1, 1)


def test_within_name(tree: A.StoredDefinition) -> None:
    assert pos(tree.within.span) == (1, 8, 1, 11)


# ------------------------------------------------------------------ components


def test_component_clause(tank: A.ClassDef) -> None:
    clause = tank.specifier.elements[0]
    assert isinstance(clause, A.ComponentClause)
    assert pos(clause.span) == (3, 3, 3, 53)
    assert pos(clause.type_name.span) == (3, 13, 3, 17)


def test_component_decl(tank: A.ClassDef) -> None:
    decl = tank.specifier.elements[0].components[0]
    assert decl.name == "area"
    assert pos(decl.span) == (3, 18, 3, 53)
    assert pos(decl.description.span) == (3, 38, 3, 53)


def test_modification_and_binding(tank: A.ClassDef) -> None:
    m = tank.specifier.elements[0].components[0].modification
    assert pos(m.span) == (3, 22, 3, 37)
    assert pos(m.class_modification.span) == (3, 22, 3, 31)
    assert isinstance(m.binding, A.RealLit)
    assert pos(m.binding.span) == (3, 34, 3, 37)
    (em,) = m.class_modification.arguments
    assert pos(em.span) == (3, 23, 3, 30)
    assert pos(em.modification.binding.span) == (3, 29, 3, 30)


def test_declarations_of_one_clause(tank: A.ClassDef) -> None:
    p, n = tank.specifier.elements[1].components
    assert (pos(p.span), pos(n.span)) == ((4, 7, 4, 8), (4, 10, 4, 11))


def test_component_annotation(tank: A.ClassDef) -> None:
    decl = tank.specifier.elements[2].components[0]
    ann = decl.description.annotation
    assert pos(ann.span) == (5, 21, 5, 52)
    (dialog,) = ann.modification.arguments
    (group,) = dialog.modification.class_modification.arguments
    assert pos(group.modification.binding.span) == (5, 47, 5, 50)


def test_replaceable_component_covers_constrainedby(holder: A.ClassDef) -> None:
    clause = holder.specifier.elements[0]
    assert pos(clause.constraining.span)[:2] == (21, 26)
    assert pos(clause.span) == (21, 3, 21, 51)


def test_replaceable_class_covers_constrainedby() -> None:
    text = "model H\n  replaceable model R = A constrainedby B(k = 1);\nend H;\n"
    (cd,) = parse(text, FILE).classes[0].specifier.elements
    assert pos(cd.constraining.span) == (2, 27, 2, 49)
    assert pos(cd.span) == (2, 3, 2, 49)


def test_constraining_clause_start(holder: A.ClassDef) -> None:
    clause = holder.specifier.elements[0]
    assert pos(clause.constraining.span)[:2] == (21, 26)
    assert pos(clause.components[0].span) == (21, 20, 21, 25)


def test_columns_count_characters_not_bytes(holder: A.ClassDef) -> None:
    call = holder.specifier.elements[1].components[0].modification.binding
    s, v = call.args
    assert pos(s.span) == (22, 14, 22, 17)
    assert pos(v.span) == (22, 19, 22, 20)


def test_multi_line_string(holder: A.ClassDef) -> None:
    call = holder.specifier.elements[2].components[0].modification.binding
    s, z0 = call.args
    assert s.value == "one\ntwo"
    assert pos(s.span) == (23, 14, 24, 5)
    assert pos(z0.span) == (24, 7, 24, 9)
    assert pos(call.span) == (23, 12, 24, 10)


# ------------------------------------------------------------------ equations


def test_equation_section(tank: A.ClassDef) -> None:
    sec = tank.specifier.sections[1]
    assert isinstance(sec, A.EquationSection)
    assert pos(sec.span) == (6, 1, 9, 45)


def test_simple_equation(tank: A.ClassDef) -> None:
    eq = _equations(tank)[0]
    assert isinstance(eq, A.SimpleEquation)
    assert pos(eq.span) == (7, 3, 7, 30)


def test_call_in_equation(tank: A.ClassDef) -> None:
    der = _equations(tank)[0].lhs
    assert isinstance(der, A.Call)
    assert pos(der.span) == (7, 3, 7, 9)
    assert pos(der.func.span) == (7, 3, 7, 6)
    assert pos(der.args[0].span) == (7, 7, 7, 8)


def test_nested_expression_operands(tank: A.ClassDef) -> None:
    div = _equations(tank)[0].rhs
    assert div.op is A.BinaryOperator.DIV
    sub = div.left
    assert sub.op is A.BinaryOperator.SUB
    assert pos(sub.span) == (7, 13, 7, 22)  # the expression inside the parentheses
    assert pos(sub.left.span) == (7, 13, 7, 16)
    assert pos(sub.right.span) == (7, 19, 7, 22)
    assert pos(sub.right.parts[1].span) == (7, 21, 7, 22)
    assert pos(div.right.span) == (7, 26, 7, 30)


def test_binary_span_includes_parenthesised_operand(tank: A.ClassDef) -> None:
    div = _equations(tank)[0].rhs
    assert pos(div.span) == (7, 12, 7, 30)


PARENS = """\
model P
  Real a = (1);
equation
  x = (a + b);
  y = ((a)) * 2;
  z = if c then 1 else (2);
  w = f((2):(3), k = (1));
  (u) = -((v));
end P;
"""


def _paren_equations() -> tuple[A.ClassDef, tuple[A.Equation, ...]]:
    (cd,) = parse(PARENS, FILE).classes
    return cd, _equations(cd)


def test_parentheses_are_inside_the_enclosing_spans_only() -> None:
    cd, (x, y, z, w, u) = _paren_equations()
    assert pos(cd.specifier.elements[0].components[0].modification.span) == (2, 10, 2, 15)
    assert pos(cd.specifier.elements[0].components[0].modification.binding.span) == (2, 13, 2, 14)
    assert pos(x.span) == (4, 3, 4, 14)
    assert pos(x.rhs.span) == (4, 8, 4, 13)  # the expression inside the parentheses
    assert pos(y.rhs.span) == (5, 7, 5, 16)
    assert pos(y.rhs.left.span) == (5, 9, 5, 10)
    assert pos(z.rhs.span) == (6, 7, 6, 27)
    named, = w.rhs.named
    assert pos(named.span) == (7, 18, 7, 25)
    rng, = w.rhs.args
    assert pos(rng.span) == (7, 9, 7, 16)
    assert pos(u.span) == (8, 3, 8, 15)
    assert pos(u.rhs.span) == (8, 9, 8, 15)
    assert pos(u.rhs.operand.span) == (8, 12, 8, 13)


def test_parenthesised_spans_are_nested_and_inside_the_text() -> None:
    assert _span_problems(PARENS, FILE) == []


def test_parentheses_leave_no_trace_in_equality() -> None:
    plain = PARENS.replace("((a))", "a").replace("((v))", "v")
    assert parse(plain, FILE) == parse(PARENS, FILE)


def test_connect(tank: A.ClassDef) -> None:
    eq = _equations(tank)[1]
    assert isinstance(eq, A.ConnectEquation)
    assert pos(eq.span) == (8, 3, 8, 60)
    assert pos(eq.a.span) == (8, 11, 8, 12)
    assert pos(eq.b.span) == (8, 14, 8, 15)
    assert pos(eq.description.annotation.span) == (8, 17, 8, 60)


def test_call_equation_and_string(tank: A.ClassDef) -> None:
    eq = _equations(tank)[2]
    assert isinstance(eq, A.CallEquation)
    assert pos(eq.span) == (9, 3, 9, 45)
    assert pos(eq.call.span) == (9, 3, 9, 45)
    cond, msg = eq.call.args
    assert pos(cond.span) == (9, 10, 9, 16)
    assert isinstance(msg, A.StringLit)
    assert pos(msg.span) == (9, 18, 9, 44)


def test_class_annotation(tank: A.ClassDef) -> None:
    ann = tank.specifier.annotation
    assert pos(ann.span) == (10, 3, 10, 40)
    (exp,) = ann.modification.arguments
    assert pos(exp.name.span) == (10, 14, 10, 24)


# ------------------------------------------------------------------ statements


def test_assignment_target(func: A.ClassDef) -> None:
    st = _statements(func)[0]
    assert isinstance(st, A.Assignment)
    assert pos(st.span)[:2] == (16, 3)
    assert pos(st.target.span) == (16, 3, 16, 4)
    assert pos(st.value.operand.span) == (16, 10, 16, 15)


def test_unary_span_includes_parenthesis(func: A.ClassDef) -> None:
    st = _statements(func)[0]
    assert pos(st.value.span) == (16, 8, 16, 16)
    assert pos(st.span) == (16, 3, 16, 16)


def test_call_statement(func: A.ClassDef) -> None:
    st = _statements(func)[1]
    assert isinstance(st, A.CallStatement)
    assert pos(st.span) == (17, 3, 17, 23)


def test_call_of_call_statement(func: A.ClassDef) -> None:
    st = _statements(func)[1]
    assert pos(st.call.span) == (17, 3, 17, 23)


def test_tuple_assignment(func: A.ClassDef) -> None:
    st = _statements(func)[2]
    assert isinstance(st, A.TupleAssignment)
    assert pos(st.span) == (18, 3, 18, 16)


def test_tuple_assignment_parts(func: A.ClassDef) -> None:
    st = _statements(func)[2]
    assert pos(st.targets.span) == (18, 3, 18, 8)
    assert pos(st.value.span) == (18, 12, 18, 16)


# ------------------------------------------------------------------ imports

IMPORTS = """\
model I
  import E = A.B;
  import A.B;
  import A.B.*;
  import A.B.{c, d};
  import A.B "doc";
end I;
"""


@pytest.mark.parametrize(("index", "expected"), [
    (0, (2, 3, 2, 17)),
    (1, (3, 3, 3, 13)),
    (2, (4, 3, 4, 15)),
    (3, (5, 3, 5, 20)),
    (4, (6, 3, 6, 19)),
], ids=["renaming", "qualified", "unqualified", "multiple", "described"])
def test_import_clause(index: int, expected: tuple[int, int, int, int]) -> None:
    clause = parse(IMPORTS, FILE).classes[0].specifier.elements[index]
    assert isinstance(clause, A.ImportClause)
    assert pos(clause.span) == expected


def test_import_name() -> None:
    elements = parse(IMPORTS, FILE).classes[0].specifier.elements
    assert [pos(e.name.span) for e in elements] == [
        (2, 14, 2, 17), (3, 10, 3, 13), (4, 10, 4, 13), (5, 10, 5, 13), (6, 10, 6, 13)]


# ------------------------------------------------------------------ properties of every parse


def _children(node) -> Iterator[object]:
    for f in dataclasses.fields(node):
        if f.name == "span":
            continue
        yield from _flatten(getattr(node, f.name))


def _flatten(value) -> Iterator[object]:
    if isinstance(value, tuple):
        for v in value:
            yield from _flatten(v)
    elif dataclasses.is_dataclass(value) and hasattr(value, "span"):
        yield value


def _key(span: Span, end: bool = False) -> tuple[int, int]:
    return (span.end_line, span.end_col) if end else (span.line, span.col)


def _span_problems(text: str, filename: str, tree: A.StoredDefinition | None = None) -> list[str]:
    """Every node of `tree` (by default, the parse of `text`): a Span inside the text,
    start <= end, and inside its parent's span."""
    lines = text.split("\n")
    problems: list[str] = []

    def inside_text(sp: Span) -> bool:
        if not 1 <= sp.line <= sp.end_line <= len(lines):
            return False
        return 1 <= sp.col <= len(lines[sp.line - 1]) + 1 and \
            1 <= sp.end_col <= len(lines[sp.end_line - 1]) + 1

    def visit(node, parent) -> None:
        sp = node.span
        if not isinstance(sp, Span) or sp.file != filename:
            problems.append(f"{type(node).__name__}: no span of this file: {sp!r}")
            return
        if not inside_text(sp) or _key(sp) > _key(sp, end=True):
            problems.append(f"{type(node).__name__}: bad span {sp!r}")
        if parent is not None and parent.span is not None and not (
                _key(parent.span) <= _key(sp) and _key(sp, True) <= _key(parent.span, True)):
            problems.append(f"{type(node).__name__} {_show(sp)} sticks out of "
                            f"{type(parent).__name__} {_show(parent.span)}")
        for child in _children(node):
            visit(child, node)

    visit(parse(text, filename) if tree is None else tree, None)
    return problems


def _show(sp: Span) -> str:
    return f"{sp.line}:{sp.col}-{sp.end_line}:{sp.end_col}"


LIBRARY = sorted((ROOT / "library").rglob("*.mo"))
# the library has each form of import clause, whose spans once covered only `import`
_PATH_IMPORT = re.compile(r"\bimport\s+[\w.]+(?![\w.]|\s*=)")


def _library_case(path: Path):
    return pytest.param(path, id=str(path.relative_to(ROOT)))


def test_library_is_there() -> None:
    assert len(LIBRARY) > 10
    assert any(_PATH_IMPORT.search(p.read_text(encoding="utf-8")) for p in LIBRARY)


@pytest.mark.parametrize("path", [_library_case(p) for p in LIBRARY])
def test_library_spans_are_nested_and_inside_the_text(path: Path) -> None:
    text = path.read_text(encoding="utf-8")
    assert _span_problems(text, str(path)) == []


def test_span_checker_detects_a_bad_span() -> None:
    # the checker itself must be able to fail: here a child sticks out of its parent
    text = "model M\nalgorithm\n  f(x);\nend M;\n"
    assert _span_problems(text, "ok.nmo") == []
    tree = parse(text, "bad.nmo")
    (cd,) = tree.classes
    (sec,) = [s for s in cd.specifier.sections if isinstance(s, A.AlgorithmSection)]
    (st,) = sec.statements
    short = dataclasses.replace(st, span=st.span._replace(end_col=4))  # just `f`
    sec2 = dataclasses.replace(sec, statements=(short,))
    spec = dataclasses.replace(cd.specifier, sections=tuple(
        sec2 if s is sec else s for s in cd.specifier.sections))
    tree = dataclasses.replace(tree, classes=(dataclasses.replace(cd, specifier=spec),))
    bad = _span_problems(text, "bad.nmo", tree)
    assert any("sticks out of CallStatement" in p for p in bad)


def test_tank_spans_are_nested_and_inside_the_text() -> None:
    assert _span_problems(TEXT, FILE) == []


# ------------------------------------------------------------------ spans and equality

COMPACT = """within Lib; model Tank "a tank" parameter Real area(min=0)=2.5 "cross-section";
Pin p,n; Real h(start=1) annotation(Dialog(group="G")); equation der(h)=(p.i-n.i)/area;
connect(p,n) annotation(Line(points={{0,0},{1,1}})); assert(h>=0,"level must stay positive");
annotation(experiment(StopTime=10)); end Tank;
function f "doc" input Real u; output Real y; algorithm y:=-(u+1); assert(y<0,"neg");
(y,):=g(u); end f;
model Holder replaceable Real k=1 constrainedby Real "gain"; Real w=f("\u00e9",v);
      Real z = g("one
two",z0); end Holder;"""


def test_spans_are_ignored_by_equality(tree: A.StoredDefinition) -> None:
    other = parse(COMPACT, FILE)
    assert other == tree
    assert hash(other) == hash(tree)
    # ... while the spans really differ
    assert other.classes[0].span != tree.classes[0].span
    assert other.classes[0].specifier.elements[1].span != tree.classes[0].specifier.elements[1].span


def test_structural_difference_is_not_ignored(tree: A.StoredDefinition) -> None:
    changed = parse(COMPACT.replace("area(min=0)=2.5", "area(min=0)=2.6"), FILE)
    assert changed != tree
    changed = parse(COMPACT.replace("(p.i-n.i)/area", "p.i-n.i/area"), FILE)
    assert changed != tree


def test_file_name_goes_into_every_span() -> None:
    t = parse("model M Real x; end M;", "dir/file.nmo")
    assert t.file == "dir/file.nmo"
    assert t.classes[0].span.file == "dir/file.nmo"
    assert t.classes[0].specifier.elements[0].components[0].span.file == "dir/file.nmo"
