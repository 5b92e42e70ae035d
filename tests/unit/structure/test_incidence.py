"""`structure.incidence.build_system`: the continuous unknowns, the derivatives that occur,
the incidence sets of the scalar residual equations, what is kept aside (when-equations,
assertions, discrete variables) and what counts as known (parameters, inputs, time, pre).
Models come through the front door (`pml.flatten(source=...)`)."""

from __future__ import annotations

import math

import pytest

import pymodelica_lite as pml
from pymodelica_lite.flat import ir as F
from pymodelica_lite.flat.printer import expr as show
from pymodelica_lite.structure.graph import StateSelect
from pymodelica_lite.structure.incidence import build_system, state_priorities


def _system(declarations: str, equations: str, **kwargs):
    src = f"model M\n{declarations}\nequation\n{equations}\nend M;\n"
    flat = pml.flatten("M", source=src, cache=False, check=False)
    return build_system(flat, **kwargs)


def _sets(system) -> list[set[str]]:
    """The incidence sets by name."""
    return [{system.var_name(j) for j in vs} for vs in system.graph.eq_vars]


def _evaluate(e: F.Expr, values: dict[str, float]) -> float:
    """A tiny evaluator for the residuals of these tests (arithmetic, if, sin)."""
    match e:
        case F.Lit(value=v):
            return float(v)
        case F.Var(name=n):
            return values[n]
        case F.Call(func="der", args=(F.Var(name=n),)):
            return values[f"der({n})"]
        case F.Call(func="sin", args=(a,)):
            return math.sin(_evaluate(a, values))
        case F.Unary(op="-", operand=a):
            return -_evaluate(a, values)
        case F.Binary(op=op, left=a, right=b):
            x, y = _evaluate(a, values), _evaluate(b, values)
            return {"+": x + y, "-": x - y, "*": x * y, "/": x / y, "^": x ** y,
                    ">": float(x > y), "<": float(x < y)}[op]
        case F.IfExp(condition=c, then=t, else_=f):
            return _evaluate(t, values) if _evaluate(c, values) else _evaluate(f, values)
    raise AssertionError(f"no evaluation for {e!r}")


PENDULUM = ("  parameter Real L = 1;\n  parameter Real g = 9.81;\n  Real x;\n  Real y;\n"
            "  Real vx;\n  Real vy;\n  Real lam;",
            "  der(x) = vx;\n  der(y) = vy;\n  der(vx) = -lam*x;\n  der(vy) = -lam*y - g;\n"
            "  x^2 + y^2 = L^2;")


def test_pendulum_unknowns_derivatives_and_incidence():
    s = _system(*PENDULUM)
    assert s.unknowns == ("x", "y", "vx", "vy", "lam")
    # derivatives in the order they first occur, numbered after the unknowns
    assert s.derivatives == ("x", "y", "vx", "vy")
    g = s.graph
    assert g.n_vars == 9 and g.n_eqs == 5
    assert g.var_to_der == (5, 6, 7, 8, None, None, None, None, None)
    assert [s.var_name(j) for j in range(9)] == [
        "x", "y", "vx", "vy", "lam", "der(x)", "der(y)", "der(vx)", "der(vy)"]
    assert g.eq_vars == ((2, 5), (3, 6), (0, 4, 7), (1, 4, 8), (0, 1))
    assert all(vs == tuple(sorted(vs)) for vs in g.eq_vars)
    assert g.eq_to_diff == ()
    assert [e.text for e in s.equations] == [
        "der(x) = vx", "der(y) = vy", "der(vx) = -lam * x", "der(vy) = (-lam * y) - g",
        "x ^ 2 + y ^ 2 = L ^ 2"]


def test_residuals_are_lhs_minus_rhs():
    s = _system(*PENDULUM)
    point = {"x": 0.6, "y": -0.8, "vx": 1.5, "vy": 2.5, "lam": 3.0, "L": 1.0, "g": 9.81,
             "der(x)": 0.25, "der(y)": -0.5, "der(vx)": 4.0, "der(vy)": -1.0}
    got = [_evaluate(e.residual, point) for e in s.equations]
    want = [0.25 - 1.5, -0.5 - 2.5, 4.0 + 3.0 * 0.6, -1.0 - (-3.0 * -0.8 - 9.81),
            0.36 + 0.64 - 1.0]
    assert got == pytest.approx(want, abs=1e-12)


@pytest.mark.parametrize(("equation", "residual"), [
    ("y = 0", "y"),              # a zero right side is dropped
    ("0 = y", "-y"),             # a zero left side: the negated right side
    ("y = x + 1", "y - (x + 1)"),
])
def test_residual_forms(equation, residual):
    s = _system("  Real x;\n  Real y;", f"  x = sin(time);\n  {equation};")
    assert show(s.equations[1].residual) == residual


def test_parameters_inputs_and_time_are_known():
    s = _system("  parameter Real k = 2;\n  input Real u;\n  Real x;",
                "  der(x) = -k*x + u + time;")
    assert s.unknowns == ("x",) and s.derivatives == ("x",)
    assert _sets(s) == [{"x", "der(x)"}]


def test_pre_is_not_an_occurrence_and_discrete_variables_are_kept_aside():
    s = _system("  discrete Real d(start = 0);\n  Real x;",
                "  der(x) = -x;\n  when x < 0.5 then\n    d = pre(d) + x;\n  end when;")
    assert s.unknowns == ("x",) and s.discrete == ("d",)
    assert _sets(s) == [{"x", "der(x)"}]
    (w,) = s.when_equations
    assert isinstance(w, F.FlatWhenEquation)
    assert show(w.branches[0][0]) == "x < 0.5"


def test_a_discrete_variable_in_a_continuous_equation_is_not_an_unknown():
    s = _system("  discrete Real d(start = 1);\n  Real x;",
                "  der(x) = -d*x;\n  when time > 1 then\n    d = 2;\n  end when;")
    assert _sets(s) == [{"x", "der(x)"}]


def test_assertions_are_kept_aside():
    s = _system("  Real x;", '  der(x) = -x;\n  assert(x > -1, "x too small");')
    assert len(s.equations) == 1
    (a,) = s.assertions
    assert a.call.func == "assert"


def test_a_dynamic_if_equation_becomes_one_conditional_residual_per_equation():
    s = _system("  Real x;\n  Real y;\n  Real z;",
                "  der(x) = 1;\n  if x > 0.5 then\n    y = x;\n    z = 2*x;\n"
                "  else\n    y = -x;\n    z = 0;\n  end if;")
    assert [e.text for e in s.equations[1:]] == ["equation 1 of an if-equation",
                                                 "equation 2 of an if-equation"]
    assert _sets(s)[1:] == [{"x", "y"}, {"x", "z"}]
    r_y, r_z = (e.residual for e in s.equations[1:])
    assert _evaluate(r_y, {"x": 0.7, "y": 0.7}) == 0.0      # then-branch: y = x
    assert _evaluate(r_y, {"x": 0.2, "y": -0.2}) == 0.0     # else-branch: y = -x
    assert _evaluate(r_z, {"x": 0.7, "z": 1.0}) == pytest.approx(1.0 - 1.4)
    assert _evaluate(r_z, {"x": 0.2, "z": 1.0}) == 1.0


def test_an_algorithm_section_becomes_equations_for_what_it_assigns():
    s = _system("  Real x;\n  Real y;\n  Real z;",
                "  der(x) = -x;\nalgorithm\n  y := 2*x;\n  z := y + 1;")
    assert s.unknowns == ("x", "y", "z")
    # one equation per assigned variable: the section as a function of what it reads
    # before assigning (x), so z depends on x, not on y
    assert _sets(s) == [{"x", "der(x)"}, {"x", "y"}, {"x", "z"}]
    assert all(e.text.endswith(":= ... (the algorithm section)") for e in s.equations[1:])


def test_state_priorities_come_from_the_state_select_attribute():
    src = ("model M\n  parameter StateSelect ss = StateSelect.never;\n"
           "  Real x(stateSelect = StateSelect.prefer);\n  Real y(stateSelect = ss);\n"
           "  Real z;\nequation\n  der(x) = -x;\n  der(y) = -y;\n  z = x + y;\nend M;\n")
    flat = pml.flatten("M", source=src, cache=False)
    ss = flat.variable("ss").binding
    prio = state_priorities(flat, {"ss": ss})
    assert prio == {"x": int(StateSelect.PREFER), "y": int(StateSelect.NEVER)}
    s = build_system(flat, prio)
    assert s.unknowns == ("x", "y", "z")
    # one priority per unknown, then the default for every derivative
    assert s.graph.state_priority == (3, 0, 2, 2, 2)
    assert build_system(flat).graph.state_priority == (2, 2, 2, 2, 2)
