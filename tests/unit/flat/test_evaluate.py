"""flat.evaluate: the one evaluator of translation-time values (front end: structural
parameters and constants; back end: parameter values)."""

from __future__ import annotations

import math

import pytest

import pymodelica_lite as pml
from pymodelica_lite.flat import ir as F
from pymodelica_lite.flat.evaluate import Undefined, binary_value, evaluate


def _v(name):
    return {"a": 3, "b": 0.5, "flag": True}[name]


@pytest.mark.parametrize("expr, value", [
    (F.Binary("+", F.Var("a"), F.Lit(2)), 5),
    (F.Binary("/", F.Var("a"), F.Lit(2)), 1.5),
    (F.Binary("^", F.Lit(2), F.Lit(10)), 1024),
    (F.Unary("-", F.Var("b")), -0.5),
    (F.Unary("not", F.Var("flag")), False),
    (F.IfExp(F.Var("flag"), F.Lit(1.0), F.Binary("/", F.Lit(1), F.Lit(0))), 1.0),
    (F.Binary("<", F.EnumLit("E", "one", 1), F.EnumLit("E", "two", 2)), True),
    (F.Call("sin", (F.Var("b"),)), math.sin(0.5)),
    (F.Call("max", (F.Var("a"), F.Var("b"))), 3),
    (F.Call("mod", (F.Lit(-7), F.Lit(3))), 2),
    (F.Call("rem", (F.Lit(-7), F.Lit(3))), -1),
    (F.Call("div", (F.Lit(-7), F.Lit(2))), -3),
    (F.Call("integer", (F.Lit(-2.5),)), -3),
    (F.Call("noEvent", (F.Call("abs", (F.Lit(-4),)),)), 4),
    (F.ArrayLit((F.Lit(1), F.Var("a"))), [1, 3]),
])
def test_values(expr, value):
    got = evaluate(expr, _v)
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize("expr, why", [
    (F.Binary("/", F.Lit(1), F.Lit(0)), "undefined"),
    (F.Binary("^", F.Lit(0), F.Lit(-1)), "undefined"),
    (F.Binary("^", F.Lit(-8.0), F.Lit(1 / 3)), "undefined"),   # complex
    (F.Binary("*", F.Lit(1e308), F.Lit(10.0)), "undefined"),   # overflow to inf
    (F.Call("log", (F.Lit(0),)), "cannot be evaluated"),
    (F.Call("mod", (F.Lit(5), F.Lit(0))), "cannot be evaluated"),
    (F.Call("integer", (F.Lit(1e300),)), "cannot be evaluated"),
    (F.Call("pre", (F.Var("a"),)), "changes during simulation"),
    (F.Call("P.f", (F.Lit(1),)), "not a built-in"),
])
def test_undefined_says_why(expr, why):
    with pytest.raises(Undefined, match=why):
        evaluate(expr, _v)


def test_binary_value_is_the_folding_of_literals():
    assert binary_value("+", "ab", "c") == "abc"
    assert binary_value("-", "ab", "c") is None
    assert binary_value("/", 1, 0) is None


def test_a_parameter_bound_to_a_division_by_zero_is_an_error_not_inf():
    src = """
    model DZ
      parameter Real z = 0;
      parameter Real k = 1/z;
      Real x(start = 1, fixed = true);
    equation
      der(x) = -k*x;
    end DZ;
    """
    with pytest.raises(pml.PmlError) as info:
        pml.compile("DZ", source=src)
    d = info.value.diagnostics[0]
    assert d.code == "R701" and "'k'" in d.message and "undefined" in d.message
    assert d.span.line == 4


def test_a_parameter_bound_through_a_function_is_evaluated():
    src = """
    package PF
      function sq
        input Real u;
        output Real y;
      algorithm
        y := u*u;
      end sq;
      model M
        parameter Real a = 3;
        parameter Real k = sq(a) + 1;
        Real x(start = 0, fixed = true);
      equation
        der(x) = k;
      end M;
    end PF;
    """
    res = pml.compile("PF.M", source=src).simulate(stop_time=1.0)
    assert res["k"][-1] == 10.0 and abs(res["x"][-1] - 10.0) < 1e-9


def test_a_held_step_of_nan_or_infinity_keeps_it():
    """floor(NaN) at an event raised a ValueError (found by the fuzzer); the value stays
    NaN and the run reports it (R710)."""
    from pymodelica_lite.flat.builtins import step_value

    assert math.isnan(step_value("floor", float("nan")))
    assert step_value("ceil", float("inf")) == float("inf")
    assert step_value("trunc", -2.5) == -2.0
