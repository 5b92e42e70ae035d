"""`backend.symbolic.to_sx`: flat expressions become CasADi SX with the value the formula
has. Each operator and a set of built-ins are evaluated at numbers; relations outside
`noEvent` become event-condition symbols with their zero-crossing functions; errors are
C6xx. Expressions are hand-built `flat.ir` nodes."""

from __future__ import annotations

import math

import casadi as ca
import pytest

from pymodelica_lite.backend.symbolic import SymbolContext, relation_value, to_sx
from pymodelica_lite.diagnostics import PmlError
from pymodelica_lite.flat import ir as F

X, Y = F.Var("x"), F.Var("y")
NAMES = ("x", "y", "time", "der(x)")


def _ctx(**kwargs) -> SymbolContext:
    return SymbolContext({n: ca.SX.sym(n) for n in NAMES}, **kwargs)


def _value(sx: ca.SX, ctx: SymbolContext, **values: float) -> float:
    """The number `sx` has at x, y, time, der(x) (and the relation symbols `rel0`, ...)."""
    syms = [ctx.symbols[n] for n in NAMES] + [r.symbol for r in ctx.relations]
    args = [values.get(n.replace("(", "_").replace(")", ""), 0.0) for n in NAMES]
    args += [values.get(f"rel{k}", 0.0) for k in range(len(ctx.relations))]
    f = ca.Function("f", [ca.vertcat(*syms)], [sx])
    return float(f(ca.DM(args)))


def _eval(e: F.Expr, *, events: bool = False, **values: float) -> float:
    ctx = _ctx(events=events)
    return _value(to_sx(e, ctx), ctx, **values)


def _bin(op, a, b) -> F.Binary:
    return F.Binary(op, a, b)


def _lit(v) -> F.Lit:
    return F.Lit(v)


# ------------------------------------------------------------------ operators


@pytest.mark.parametrize(("op", "x", "y", "want"), [
    ("+", 1.5, -4.0, -2.5),
    ("-", 1.5, -4.0, 5.5),
    ("*", 1.5, -4.0, -6.0),
    ("/", 1.5, -4.0, -0.375),
    ("^", 2.0, 0.5, math.sqrt(2.0)),
    ("<", 1.0, 2.0, 1.0), ("<", 2.0, 2.0, 0.0),
    ("<=", 2.0, 2.0, 1.0), ("<=", 3.0, 2.0, 0.0),
    (">", 3.0, 2.0, 1.0), (">", 2.0, 2.0, 0.0),
    (">=", 2.0, 2.0, 1.0), (">=", 1.0, 2.0, 0.0),
    ("==", 2.0, 2.0, 1.0), ("==", 2.0, 3.0, 0.0),
    ("<>", 2.0, 3.0, 1.0), ("<>", 2.0, 2.0, 0.0),
    ("and", 1.0, 0.0, 0.0), ("and", 1.0, 1.0, 1.0),
    ("or", 1.0, 0.0, 1.0), ("or", 0.0, 0.0, 0.0),
])
def test_binary_operators(op, x, y, want):
    assert _eval(_bin(op, X, Y), x=x, y=y) == pytest.approx(want, abs=1e-15)


def test_integer_power_of_a_negative_base():
    # x^3 with an Integer exponent is defined for x < 0 (a real power would be NaN)
    assert _eval(_bin("^", X, _lit(3)), x=-2.0) == pytest.approx(-8.0)
    assert math.isnan(_eval(_bin("^", X, _lit(3.5)), x=-2.0))


def test_unary_operators_literals_and_if_expressions():
    assert _eval(F.Unary("-", X), x=2.5) == -2.5
    assert _eval(F.Unary("not", X), x=0.0) == 1.0 and _eval(F.Unary("not", X), x=1.0) == 0.0
    assert _eval(_lit(True)) == 1.0 and _eval(_lit(3)) == 3.0
    assert _eval(F.EnumLit("StateSelect", "prefer", 4)) == 4.0
    e = F.IfExp(_bin("<", X, _lit(0)), F.Unary("-", X), X)
    assert _eval(e, x=-3.0) == 3.0 and _eval(e, x=2.0) == 2.0
    assert _eval(F.Var("time"), time=0.7) == 0.7


# ------------------------------------------------------------------ built-ins


def _call(f, *args) -> F.Call:
    return F.Call(f, tuple(args))


@pytest.mark.parametrize(("f", "args", "want"), [
    ("sin", (0.5,), math.sin(0.5)),
    ("cos", (0.5,), math.cos(0.5)),
    ("tan", (0.5,), math.tan(0.5)),
    ("asin", (0.5,), math.asin(0.5)),
    ("acos", (0.5,), math.acos(0.5)),
    ("atan", (0.5,), math.atan(0.5)),
    ("sinh", (0.5,), math.sinh(0.5)),
    ("cosh", (0.5,), math.cosh(0.5)),
    ("tanh", (0.5,), math.tanh(0.5)),
    ("exp", (0.5,), math.exp(0.5)),
    ("log", (0.5,), math.log(0.5)),
    ("log10", (250.0,), math.log10(250.0)),
    ("sqrt", (2.0,), math.sqrt(2.0)),
    ("abs", (-2.5,), 2.5),
    ("sign", (-2.5,), -1.0), ("sign", (0.0,), 0.0),
    ("floor", (-2.5,), -3.0),
    ("ceil", (-2.5,), -2.0),
    ("integer", (-2.5,), -3.0),
    ("min", (1.0, -2.0), -2.0),
    ("max", (1.0, -2.0), 1.0),
    ("atan2", (1.0, -1.0), math.atan2(1.0, -1.0)),
    # spec 3.7.1: mod(x, y) = x - floor(x/y)*y, rem(x, y) = x - div(x, y)*y,
    # div(x, y) truncates toward zero
    ("mod", (-7.0, 3.0), 2.0), ("mod", (7.0, -3.0), -2.0),
    ("rem", (-7.0, 3.0), -1.0), ("rem", (7.0, -3.0), 1.0),
    ("div", (-7.0, 3.0), -2.0), ("div", (7.0, 3.0), 2.0),
    ("semiLinear", (2.0, 3.0, 5.0), 6.0), ("semiLinear", (-2.0, 3.0, 5.0), -10.0),
])
def test_built_in_functions(f, args, want):
    names = ("x", "y", "der(x)")[:len(args)]
    e = _call(f, *(F.Var(n) for n in names))
    values = dict(zip(("x", "y", "der_x"), args))
    assert _eval(e, **values) == pytest.approx(want, rel=1e-14, abs=1e-15)


def test_der_pre_initial_terminal_homotopy():
    assert _eval(_call("der", X), der_x=4.0) == 4.0
    # without a pre() table, pre(x) is x (equal between events)
    assert _eval(_call("pre", X), x=1.25) == 1.25
    ctx = _ctx(pre=lambda n: ca.SX(10.0) if n == "x" else None)
    assert _value(to_sx(_call("pre", X), ctx), ctx, x=1.25) == 10.0
    assert _eval(_call("initial")) == 0.0 and _eval(_call("terminal")) == 0.0
    ctx = _ctx(initial=ca.SX(1.0), terminal=ca.SX(1.0))
    assert _value(to_sx(_call("initial"), ctx), ctx) == 1.0
    assert _value(to_sx(_call("terminal"), ctx), ctx) == 1.0
    assert _eval(_call("homotopy", _bin("*", X, X), X), x=3.0) == 9.0  # the actual value


# ------------------------------------------------------------------ relations and events


def test_a_relation_becomes_an_event_symbol_with_its_zero_crossing_function():
    ctx = _ctx()
    e = F.IfExp(_bin(">", X, _lit(0.5)), Y, F.Unary("-", Y))
    sx = to_sx(e, ctx)
    (rel,) = ctx.relations
    assert rel.op == ">" and rel.text == "x > 0.5"
    # the expression reads the symbol, not x: it is constant between events
    assert ca.depends_on(sx, rel.symbol) and not ca.depends_on(sx, ctx.symbols["x"])
    assert _value(sx, ctx, y=2.0, rel0=1.0) == 2.0 and _value(sx, ctx, y=2.0, rel0=0.0) == -2.0
    f = ca.Function("g", [ctx.symbols["x"]], [rel.indicator])
    assert float(f(2.0)) == 1.5 and float(f(0.5)) == 0.0  # lhs - rhs


@pytest.mark.parametrize(("op", "g", "want"), [
    ("<", -1.0, 1.0), ("<", 0.0, 0.0), ("<=", 0.0, 1.0), ("<=", 1.0, 0.0),
    (">", 1.0, 1.0), (">", 0.0, 0.0), (">=", 0.0, 1.0), (">=", -1.0, 0.0),
])
def test_relation_value_from_the_indicator(op, g, want):
    assert relation_value(op, g) == want


def test_the_same_relation_is_one_symbol_and_each_new_one_another():
    ctx = _ctx()
    a = to_sx(_bin("<", X, Y), ctx)
    b = to_sx(_bin("+", _bin("<", X, Y), _bin("<", X, Y)), ctx)
    c = to_sx(_bin(">=", Y, _lit(1)), ctx)
    assert [r.text for r in ctx.relations] == ["x < y", "y >= 1"]
    assert ca.depends_on(b, ctx.relations[0].symbol) and ca.is_equal(a, ctx.relations[0].symbol)
    assert ca.is_equal(c, ctx.relations[1].symbol)


def test_equality_and_logic_make_no_events():
    ctx = _ctx()
    to_sx(_bin("and", _bin("==", X, Y), _bin("<>", X, _lit(1))), ctx)
    assert ctx.relations == []


def test_no_event_and_smooth_keep_the_relation_in_the_expression():
    for wrap in (lambda e: _call("noEvent", e), lambda e: _call("smooth", _lit(1), e)):
        ctx = _ctx()
        e = wrap(F.IfExp(_bin(">", X, _lit(0)), X, F.Unary("-", X)))
        sx = to_sx(e, ctx)
        assert ctx.relations == []
        assert _value(sx, ctx, x=-3.0) == 3.0 and _value(sx, ctx, x=2.0) == 2.0


def test_events_off_builds_plain_comparisons():
    ctx = _ctx(events=False)
    sx = to_sx(_bin("<", X, Y), ctx)
    assert ctx.relations == []
    assert _value(sx, ctx, x=1.0, y=2.0) == 1.0


def test_equal_subexpressions_are_built_once():
    ctx = _ctx()
    e = _bin("*", X, Y)
    assert to_sx(e, ctx) is to_sx(_bin("*", X, Y), ctx)


# ------------------------------------------------------------------ errors


@pytest.mark.parametrize(("e", "code"), [
    (F.Var("nowhere"), "C603"),
    (_call("der", F.Var("y")), "C603"),       # der(y) is not a variable of the model
    (_lit("text"), "C604"),
    (_call("Unknown.f", X), "C601"),
])
def test_errors(e, code):
    with pytest.raises(PmlError) as info:
        to_sx(e, _ctx())
    assert info.value.code == code
