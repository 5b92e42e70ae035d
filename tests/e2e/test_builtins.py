"""Every entry of the built-in table (`flat/builtins.py`, `BUILTINS`) end to end: for each
name a small model that uses it is compiled and simulated, and its result is compared with
an independent numpy/Python formula (issue 8 §2: "every entry has an end-to-end test").
The built-ins the back end cannot run (`runs=False`) are refused at flattening with F409
and their name.

Tolerances: algebraic variables 1e-12 relative, integrated states 1e-6 relative. A model
with no state is integrated by IDAS with an extra clock state and its algebraic variables
are then solved only to the integration tolerance; the models here have a state
(`der(clock) = 1` when nothing else is integrated), so that the back end evaluates their
algebraic variables explicitly (`backend/explicit.py`) and they can be compared tightly.

The known failures are separate strict-xfail tests with the correct expectation, each
with its reason.
"""

from __future__ import annotations

import math
import re
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.backend.results import SimResult
from pymodelica_lite.diagnostics import PmlError
from pymodelica_lite.errors import SimulationError
from pymodelica_lite.flat.builtins import BUILTINS

A = 1.7  # the parameter `a` of the models
ALG = {"rtol": 1e-12, "atol": 1e-14}  # algebraic variables: evaluated, not integrated
STATE = {"rtol": 1e-6, "atol": 1e-9}  # integrated states (tolerance 1e-10)
LN2 = math.log(2.0)
PI = "3.141592653589793"


@dataclass(frozen=True)
class Case:
    """A model `M` that uses one built-in, and the check of its compiled form."""

    model: str
    check: Callable[[pml.Model], None]


def _run(m: pml.Model, *, stop_time: float = 1.0, intervals: int = 100) -> SimResult:
    return m.simulate(stop_time=stop_time, intervals=intervals, tolerance=1e-10)


def _away_from_events(r: SimResult, width: float = 1e-9) -> np.ndarray:
    """The output points that are not at an event (an event time appears twice, with the
    left and the right limit: a formula gives one of them)."""
    ev = np.asarray(r.stats.event_times, dtype=float)
    if ev.size == 0:
        return np.ones(r.time.shape, dtype=bool)
    return np.min(np.abs(r.time[:, None] - ev[None, :]), axis=1) > width


def _close(r: SimResult, name: str, expected, tol=ALG, mask=None) -> None:
    got, want = r[name], np.broadcast_to(np.asarray(expected, dtype=float), r.time.shape)
    if mask is not None:
        got, want = got[mask], want[mask]
    np.testing.assert_allclose(got, want, err_msg=name, **tol)


# ---------------------------------------------------------------------------------------
# Scalar functions (Kind.MATH): y = f(g(time, a)) and the same function of literals
# (folded while flattening with `Builtin.fold`, where y goes through `Builtin.casadi`)

_SCALAR = """
model M
  parameter Real a = 1.7;
  Real clock(start = 0, fixed = true);
  Real y;
  Real yc;
equation
  der(clock) = 1;
  y = {expr};
  yc = {literal};
end M;
"""


def _scalar(expr: str, formula: Callable[[np.ndarray], np.ndarray], literal: str,
            value: float) -> Case:
    """`y = expr` (time-varying, over a range inside the domain) must be formula(t) at
    every output point; `yc = literal` must be `value`."""

    def check(m: pml.Model) -> None:
        r = _run(m)
        ok = _away_from_events(r)
        _close(r, "y", formula(r.time), mask=ok)
        _close(r, "yc", value)

    return Case(_SCALAR.format(expr=expr, literal=literal), check)


def _floordiv(x, y):
    return np.trunc(x / y)


MATH_CASES = {
    "sin": _scalar("sin(a*time - 1)", lambda t: np.sin(A*t - 1), "sin(0.3)", math.sin(0.3)),
    "cos": _scalar("cos(a*time - 1)", lambda t: np.cos(A*t - 1), "cos(0.3)", math.cos(0.3)),
    "tan": _scalar("tan(a*time - 1)", lambda t: np.tan(A*t - 1), "tan(0.3)", math.tan(0.3)),
    "asin": _scalar("asin(0.9*(2*time - 1))", lambda t: np.arcsin(0.9*(2*t - 1)),
                    "asin(-0.3)", math.asin(-0.3)),
    "acos": _scalar("acos(0.9*(2*time - 1))", lambda t: np.arccos(0.9*(2*t - 1)),
                    "acos(-0.3)", math.acos(-0.3)),
    "atan": _scalar("atan(5*time - a)", lambda t: np.arctan(5*t - A), "atan(-2.5)",
                    math.atan(-2.5)),
    "atan2": _scalar("atan2(time - 0.5, a - 2*time)", lambda t: np.arctan2(t - 0.5, A - 2*t),
                     "atan2(-1, -2)", math.atan2(-1, -2)),
    "sinh": _scalar("sinh(a*time - 1)", lambda t: np.sinh(A*t - 1), "sinh(0.3)",
                    math.sinh(0.3)),
    "cosh": _scalar("cosh(a*time - 1)", lambda t: np.cosh(A*t - 1), "cosh(0.3)",
                    math.cosh(0.3)),
    "tanh": _scalar("tanh(a*time - 1)", lambda t: np.tanh(A*t - 1), "tanh(0.3)",
                    math.tanh(0.3)),
    "exp": _scalar("exp(a*time - 1)", lambda t: np.exp(A*t - 1), "exp(0.3)", math.exp(0.3)),
    "log": _scalar("log(0.01 + a*time)", lambda t: np.log(0.01 + A*t), "log(0.3)",
                   math.log(0.3)),
    "log10": _scalar("log10(0.01 + a*time)", lambda t: np.log10(0.01 + A*t), "log10(0.3)",
                     math.log10(0.3)),
    "sqrt": _scalar("sqrt(a*time)", lambda t: np.sqrt(A*t), "sqrt(0.3)", math.sqrt(0.3)),
    "abs": _scalar("abs(time - 0.373)", lambda t: np.abs(t - 0.373), "abs(-0.3)", 0.3),
    "sign": _scalar("sign(time - 0.373)", lambda t: np.sign(t - 0.373), "sign(-0.3)", -1.0),
    "semiLinear": _scalar("semiLinear(time - 0.373, a, -3)",
                          lambda t: np.where(t >= 0.373, A*(t - 0.373), -3*(t - 0.373)),
                          "semiLinear(-0.5, 2, -3)", 1.5),
    # discontinuous (spec 3.7.2), on ranges that include negative arguments, where
    # floor and truncation differ
    "floor": _scalar("floor(2*a*time - 1.3)", lambda t: np.floor(2*A*t - 1.3),
                     "floor(-2.5)", -3.0),
    "ceil": _scalar("ceil(2*a*time - 1.3)", lambda t: np.ceil(2*A*t - 1.3), "ceil(-2.5)",
                    -2.0),
    "integer": _scalar("integer(2*a*time - 1.3)", lambda t: np.floor(2*A*t - 1.3),
                       "integer(-2.5)", -3.0),
    "div": _scalar("div(7.5*time - 3.9, 1.1)", lambda t: _floordiv(7.5*t - 3.9, 1.1),
                   "div(-7, 2)", -3.0),
    "mod": _scalar("mod(7.5*time - 3.9, 1.1)", lambda t: np.mod(7.5*t - 3.9, 1.1),
                   "mod(-7, 2)", 1.0),
    "rem": _scalar("rem(7.5*time - 3.9, 1.1)", lambda t: np.fmod(7.5*t - 3.9, 1.1),
                   "rem(-7, 2)", -1.0),
}


def _min_max(name: str, np_binary, np_reduce) -> Case:
    """min/max of two scalars, of an array (a reduction) and with an iterator."""
    model = f"""
model M
  parameter Real p[3] = {{0.5, -0.2, 0.9}};
  Real clock(start = 0, fixed = true);
  Real u[3] = {{sin(3*time), 2*time - 1, 0.5 - time}};
  Real y2 = {name}(time, 1 - time);
  Real ya = {name}(u);
  Real yi = {name}(u[i] + p[i] for i in 1:3);
  Real yp = {name}(p);
equation
  der(clock) = 1;
end M;
"""

    def check(m: pml.Model) -> None:
        r = _run(m)
        t = r.time
        p = np.array([0.5, -0.2, 0.9])
        u = np.stack([np.sin(3*t), 2*t - 1, 0.5 - t])
        _close(r, "y2", np_binary(t, 1 - t))
        _close(r, "ya", np_reduce(u, axis=0))
        _close(r, "yi", np_reduce(u + p[:, None], axis=0))
        _close(r, "yp", np_reduce(p))

    return Case(model, check)


MATH_CASES["min"] = _min_max("min", np.minimum, np.min)
MATH_CASES["max"] = _min_max("max", np.maximum, np.max)


# ---------------------------------------------------------------------------------------
# Array functions (Kind.ARRAY, evaluated while flattening): arrays of time and parameters

def _array_case(decls: str, expected: dict[str, Callable[[np.ndarray], np.ndarray]]) -> Case:
    """Declarations (bindings using the array function) of a model with the vectors
    u(t) = {sin(t), t^2, 1 - t} and p = {1.5, -2, 0.25} and the parameter n = 4; each
    flat element name must follow its formula of the time grid."""
    model = f"""
model M
  parameter Real p[3] = {{1.5, -2, 0.25}};
  parameter Integer n = 4;
  Real clock(start = 0, fixed = true);
  Real u[3] = {{sin(time), time^2, 1 - time}};
{decls}
equation
  der(clock) = 1;
end M;
"""

    def check(m: pml.Model) -> None:
        r = _run(m, intervals=20)
        for name, formula in expected.items():
            _close(r, name, formula(r.time))

    return Case(model, check)


P = np.array([1.5, -2.0, 0.25])


def _u(t: np.ndarray) -> np.ndarray:
    """u(t) as a (3, len(t)) array."""
    return np.stack([np.sin(t), t**2, 1 - t])


def _elements(prefix: str, value: Callable[[np.ndarray], np.ndarray], shape) -> dict:
    """Flat names `prefix[i,j]` of an array variable with their formulas (value(t) has
    shape (*shape, len(t)) or broadcasts to it)."""
    out = {}
    for idx in np.ndindex(*shape):
        sub = ",".join(str(i + 1) for i in idx)
        out[f"{prefix}[{sub}]"] = (lambda t, idx=idx: np.broadcast_to(
            value(t), (*shape, len(t)))[idx])
    return out


ARRAY_CASES = {
    "size": _array_case("  Real s1 = size(u, 1);\n  Real s2[2] = size(fill(time, n, 3));",
                        {"s1": lambda t: 3.0, "s2[1]": lambda t: 4.0,
                         "s2[2]": lambda t: 3.0}),
    "ndims": _array_case("  Real d1 = ndims(u);\n  Real d2 = ndims(fill(time, 2, n, 1));",
                         {"d1": lambda t: 1.0, "d2": lambda t: 3.0}),
    "sum": _array_case("  Real s = sum(u);\n  Real sp = sum(p);\n"
                       "  Real si = sum(u[i]*p[i] for i in 1:3);\n"
                       "  Real sm = sum([u, u]);",
                       {"s": lambda t: _u(t).sum(axis=0), "sp": lambda t: P.sum(),
                        "si": lambda t: (_u(t)*P[:, None]).sum(axis=0),
                        "sm": lambda t: 2*_u(t).sum(axis=0)}),
    "product": _array_case("  Real q = product(u);\n  Real qp = product(p);\n"
                           "  Real qi = product(u[i] + p[i] for i in 1:3);",
                           {"q": lambda t: _u(t).prod(axis=0), "qp": lambda t: P.prod(),
                            "qi": lambda t: (_u(t) + P[:, None]).prod(axis=0)}),
    "fill": _array_case("  Real f[2, n] = fill(2*time, 2, n);",
                        _elements("f", lambda t: 2*t, (2, 4))),
    "zeros": _array_case("  Real z[n] = zeros(n) + fill(time, n);",
                         _elements("z", lambda t: t, (4,))),
    "ones": _array_case("  Real o[2, 3] = time*ones(2, 3);",
                        _elements("o", lambda t: t, (2, 3))),
    "identity": _array_case("  Real e[3] = identity(3)*u;",
                            _elements("e", _u, (3,))),
    "linspace": _array_case("  Real ls[5] = linspace(time, p[1] + time, 5);",
                            _elements("ls", lambda t: t + np.linspace(0, 1.5, 5)[:, None],
                                      (5,))),
    "cat": _array_case("  Real c[6] = cat(1, u, p);\n  Real c2[3, 2] = cat(2, [u], [p]);",
                       {**_elements("c", lambda t: np.concatenate(
                           [_u(t), np.broadcast_to(P[:, None], (3, len(t)))]), (6,)),
                        **_elements("c2", lambda t: np.stack(
                            [_u(t), np.broadcast_to(P[:, None], (3, len(t)))], axis=1),
                                    (3, 2))}),
    "transpose": _array_case("  Real tr[2, 3] = transpose([u, p]);",
                             _elements("tr", lambda t: np.stack(
                                 [_u(t), np.broadcast_to(P[:, None], (3, len(t)))]), (2, 3))),
    "cross": _array_case("  Real cr[3] = cross(u, p);",
                         _elements("cr", lambda t: np.cross(_u(t), P[:, None], axis=0),
                                   (3,))),
    "scalar": _array_case("  Real sc = scalar({{time*p[2]}});",
                          {"sc": lambda t: -2*t}),
    "vector": _array_case("  Real ve[3] = vector([u]);", _elements("ve", _u, (3,))),
    "matrix": _array_case("  Real ma[3, 1] = matrix(u);",
                          _elements("ma", lambda t: _u(t)[:, None, :], (3, 1))),
    "diagonal": _array_case("  Real dg[3, 3] = diagonal(u);",
                            _elements("dg", lambda t: np.eye(3)[:, :, None]*_u(t)[None, :, :],
                                      (3, 3))),
    "outerProduct": _array_case("  Real op[3, 3] = outerProduct(u, p);",
                                _elements("op", lambda t: _u(t)[:, None, :]*P[None, :, None],
                                          (3, 3))),
    "skew": _array_case("  Real sk[3, 3] = skew(u);\n  Real sv[3] = skew(u)*p;",
                        {**_elements("sk", lambda t: np.array(
                            [[0*t, -_u(t)[2], _u(t)[1]], [_u(t)[2], 0*t, -_u(t)[0]],
                             [-_u(t)[1], _u(t)[0], 0*t]]), (3, 3)),
                         # skew(u)*p is the cross product u x p
                         **_elements("sv", lambda t: np.cross(_u(t), P[:, None], axis=0),
                                     (3,))}),
    "symmetric": _array_case("  Real sy[2, 2] = symmetric({{time, 2*time}, {p[1], 4}});",
                             {"sy[1,1]": lambda t: t, "sy[1,2]": lambda t: 2*t,
                              "sy[2,1]": lambda t: 2*t, "sy[2,2]": lambda t: 4.0}),
    "array": _array_case("  Real ar[2, 3] = array(u, p);",
                         _elements("ar", lambda t: np.stack(
                             [_u(t), np.broadcast_to(P[:, None], (3, len(t)))]), (2, 3))),
}


# ---------------------------------------------------------------------------------------
# Operators, conversions and statements: models whose observable effect shows the meaning


def _check_der(m: pml.Model) -> None:
    r = _run(m)
    _close(r, "x", 2*np.exp(-A*r.time), STATE)
    _close(r, "y", A*np.cos(A*r.time))  # der(u) of u = sin(a*time): differentiated


_DER = """
model M
  parameter Real a = 1.7;
  Real x(start = 2, fixed = true);
  Real u = sin(a*time);
  Real y = der(u);
equation
  der(x) = -a*x;
end M;
"""

# sin(2*pi*f*t) rises through 0.5 at t_k = (1/12 + k)/f and falls through it at
# (5/12 + k)/f (spec 8.5: a when-clause acts when its condition becomes true)
F_HZ = 2.0
RISE = (1/12 + np.arange(2))/F_HZ
FALL = (5/12 + np.arange(2))/F_HZ


def _check_pre(m: pml.Model) -> None:
    r = _run(m)
    np.testing.assert_allclose(r.stats.event_times, np.sort(np.r_[RISE, FALL]), atol=1e-8)
    ok = _away_from_events(r)
    n = np.searchsorted(RISE, r.time, side="right")
    _close(r, "n", n, mask=ok)
    # tPrev = pre(tLast): the crossing before the last one (-1 before two crossings)
    prev = np.where(n >= 2, RISE[np.maximum(n - 2, 0)], -1.0)
    np.testing.assert_allclose(r["tPrev"][ok], prev[ok], atol=1e-8)


_PRE = f"""
model M
  discrete Integer n(start = 0, fixed = true);
  discrete Real tLast(start = -1, fixed = true);
  discrete Real tPrev(start = -1, fixed = true);
  Real clock(start = 0, fixed = true);
equation
  der(clock) = 1;
  when sin(2*{PI}*{F_HZ}*time) > 0.5 then
    n = pre(n) + 1;
    tPrev = pre(tLast);
    tLast = time;
  end when;
end M;
"""

# b rises at t = 0.3 (a when-clause assigns it); the clauses below read edge(b) and
# change(b) at that event (true: b is true, pre(b) false) and at t = 0.6 (false)
_EDGE_BODY = """
model M
  discrete Boolean b(start = false, fixed = true);
  discrete Integer atRise(start = 0, fixed = true);
  discrete Integer later(start = 0, fixed = true);
  Real clock(start = 0, fixed = true);
equation
  der(clock) = 1;
  when time > 0.3 then
    b = true;
  end when;
  when time > 0.3 then
    atRise = if {op}(b) then 1 else 2;
  end when;
  when time > 0.6 then
    later = if {op}(b) then 1 else 2;
  end when;
end M;
"""


def _check_edge_body(m: pml.Model) -> None:
    r = _run(m)
    np.testing.assert_allclose(r.stats.event_times, [0.3, 0.6], atol=1e-8)
    ok = _away_from_events(r)
    _close(r, "atRise", np.where(r.time > 0.3, 1, 0), mask=ok)
    _close(r, "later", np.where(r.time > 0.6, 2, 0), mask=ok)


_INITIAL = """
model M
  Real x(start = 1, fixed = true);
  discrete Real xi(start = 0, fixed = true);
  Real yi;
equation
  der(x) = -x;
  yi = if initial() then 1 else 0;
  when initial() then
    xi = x + 2;
  end when;
end M;
"""


def _check_initial(m: pml.Model) -> None:
    r = _run(m)
    _close(r, "xi", 3.0)  # `when initial()` acted at the start, with x = 1
    _close(r, "yi", 0.0, mask=r.time > 0)  # false after the initialization
    _close(r, "x", np.exp(-r.time), STATE)


_TERMINAL = """
model M
  parameter Real a = 1.7;
  Real x(start = 1, fixed = true);
  discrete Real xEnd(start = 0, fixed = true);
equation
  der(x) = -a*x;
  when terminal() then
    xEnd = x;
  end when;
end M;
"""


def _check_terminal(m: pml.Model) -> None:
    r = _run(m, stop_time=0.8, intervals=8)
    # the end is recorded twice: before and after terminal() became true
    assert r.time[-1] == r.time[-2] == pytest.approx(0.8)
    np.testing.assert_array_equal(r["xEnd"][:-1], 0.0)
    assert r["xEnd"][-1] == pytest.approx(math.exp(-A*0.8), rel=1e-6)


def _no_event_case(wrap: bool) -> str:
    expr = "if time < 0.373 then 1 - time else 2*time"
    return f"""
model M
  Real clock(start = 0, fixed = true);
  Real y;
equation
  der(clock) = 1;
  y = {f"noEvent({expr})" if wrap else expr};
end M;
"""


def _check_no_event(m: pml.Model) -> None:
    r = _run(m)
    assert r.stats.events == 0  # without noEvent: one event at 0.373, see below
    _close(r, "y", np.where(r.time < 0.373, 1 - r.time, 2*r.time))


def test_the_same_if_expression_without_noevent_makes_an_event():
    """The counterpart of the noEvent case: the relation alone makes one event."""
    r = _run(pml.compile("M", source=_no_event_case(wrap=False)))
    assert r.stats.event_times == pytest.approx([0.373], abs=1e-8)


_SMOOTH = """
model M
  Real clock(start = 0, fixed = true);
  Real y;
equation
  der(clock) = 1;
  y = smooth(1, if time < 0.5 then time^2 else time - 0.25);
end M;
"""

def _check_smooth(m: pml.Model) -> None:
    r = _run(m)
    _close(r, "y", np.where(r.time < 0.5, r.time**2, r.time - 0.25))


_HOMOTOPY = """
model M
  parameter Real a = 1.7;
  Real x(start = 0.5, fixed = true);
  Real y;
equation
  der(x) = y;
  y = homotopy(-a*x^3, -a*x);
end M;
"""


def _check_homotopy(m: pml.Model) -> None:
    """The actual expression counts: x' = -a x^3, x = x0/sqrt(1 + 2 a x0^2 t)."""
    r = _run(m)
    _close(r, "x", 0.5/np.sqrt(1 + 2*A*0.25*r.time), STATE)
    _close(r, "y", -A*r["x"]**3)


_REINIT = """
model M
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
  when x < 0.5 then
    reinit(x, 2*x);
  end when;
end M;
"""


def _check_reinit(m: pml.Model) -> None:
    """x = exp(-t) until x = 1/2 at ln 2, then x = 1 and decays again."""
    r = _run(m, stop_time=1.3, intervals=130)
    assert r.stats.event_times == pytest.approx([LN2], abs=1e-7)
    ok = _away_from_events(r)
    _close(r, "x", np.where(r.time < LN2, np.exp(-r.time), np.exp(-(r.time - LN2))), STATE,
           mask=ok)
    (at,) = np.nonzero(~ok)
    assert r["x"][at] == pytest.approx([0.5, 1.0], rel=1e-6)  # left and right limits


_ASSERT = """
model M
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
  assert(x > 0.5, "x fell below one half");
end M;
"""


def _check_assert(m: pml.Model) -> None:
    with pytest.raises(SimulationError) as info:
        _run(m, stop_time=2)
    err = info.value
    assert err.code == "R708" and "x fell below one half" in err.message
    assert err.time == pytest.approx(LN2, abs=1e-6)
    # an assertion that holds changes nothing
    r = _run(pml.compile("M", source=_ASSERT.replace("0.5", "0.1")), stop_time=2)
    _close(r, "x", np.exp(-r.time), STATE)


_TERMINATE = """
model M
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
  when x < 0.5 then
    terminate("x reached one half");
  end when;
end M;
"""


def _check_terminate(m: pml.Model) -> None:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = _run(m, stop_time=2)
    assert any("x reached one half" in str(w.message) for w in caught)
    assert r.time[-1] == pytest.approx(LN2, abs=1e-7)
    assert r["x"][-1] == pytest.approx(0.5, rel=1e-6)
    _close(r, "x", np.exp(-r.time), STATE)


_CARDINALITY = """
model M
  connector Pin
    Real v;
    flow Real i;
  end Pin;
  model Resistor
    Pin p, n;
  equation
    p.i + n.i = 0;
    p.v - n.v = p.i;
  end Resistor;
  model Ground
    Pin p;
  equation
    p.v = 0;
  end Ground;
  model Tip "a current source where connected, a grounded pin where not"
    Pin p;
    Real k;
  equation
    k = cardinality(p);
    if cardinality(p) == 0 then
      p.v = 0;
    else
      p.i = -time;
    end if;
  end Tip;
  Tip src, free;
  Resistor r1, r2;
  Ground g;
  Real y;
equation
  connect(src.p, r1.p);
  connect(src.p, r2.p);
  connect(r1.n, g.p);
  connect(r2.n, g.p);
  y = cardinality(r1.p) + 10*cardinality(g.p);
end M;
"""


def _check_cardinality(m: pml.Model) -> None:
    r = _run(m)
    # src.p is in two connects, r1.p in one, g.p in two; free.p in none
    assert r["src.k"][-1] == 2 and r["free.k"][-1] == 0
    assert r["y"][-1] == 21
    assert np.all(r["free.p.v"] == 0)
    _close(r, "src.p.v", r.time/2)  # the current time through two 1-ohm resistors


_INTEGER = """
model M
  type Colour = enumeration(red, green, blue);
  parameter Colour col = Colour.blue;
  parameter Integer ic = Integer(col);
  Real clock(start = 0, fixed = true);
  Real yc = Integer(Colour.green);
  Real yp = ic;
  Real yt = Integer(if time < 0.5 then Colour.red else Colour.blue);
equation
  der(clock) = 1;
end M;
"""


def _check_integer(m: pml.Model) -> None:
    r = _run(m)
    ok = _away_from_events(r)
    _close(r, "yc", 2.0)
    _close(r, "yp", 3.0)
    _close(r, "yt", np.where(r.time < 0.5, 1.0, 3.0), mask=ok)
    r2 = m.simulate(stop_time=1, intervals=10, parameters={"col": 1})  # Colour.red
    _close(r2, "yp", 1.0)


_STRING = """
model M
  parameter Integer n = 42;
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
  assert(x > {bound}, "x = " + String(x) + ", n = " + String(n) + ", big = " + String(x > 2));
end M;
"""


def _check_string(m: pml.Model) -> None:
    """An assert whose message is built with String() simulates while it holds (the
    message itself, when it fails: test_string_in_an_assert_message_is_evaluated)."""
    r = _run(m)
    _close(r, "x", np.exp(-r.time), STATE)


_SAMPLE = """
model M
  discrete Integer n(start = 0, fixed = true);
  discrete Real tLast(start = -1, fixed = true);
  Real clock(start = 0, fixed = true);
equation
  der(clock) = 1;
  when sample(0.05, 0.1) then
    n = pre(n) + 1;
    tLast = clock;
  end when;
end M;
"""


_INSTANCE_NAME = """
model M
  block B
    parameter String name = getInstanceName();
    Real y = if name == "M.b" then 1 else 0;
  end B;
  B b;
  parameter String top = getInstanceName();
  Real y = if top == "M" then 2 else 0;
end M;
"""


def _check_sample(m: pml.Model) -> None:
    """Ticks at 0.05 + 0.1 k, as time events (exact); n counts them, tLast = the last."""
    r = _run(m)
    ticks = 0.05 + 0.1 * np.arange(10)
    np.testing.assert_allclose(r.stats.event_times, ticks, atol=1e-12)
    ok = _away_from_events(r)
    n = np.searchsorted(ticks, r.time, side="right")
    _close(r, "n", n, mask=ok)
    last = np.where(n >= 1, ticks[np.maximum(n - 1, 0)], -1.0)
    np.testing.assert_allclose(r["tLast"][ok], last[ok], atol=1e-9)


def _check_instance_name(m: pml.Model) -> None:
    """The model's name, then the path of the instance the call is written in."""
    r = _run(m)
    _close(r, "y", 2.0)
    _close(r, "b.y", 1.0)


OPERATOR_CASES = {
    "getInstanceName": Case(_INSTANCE_NAME, _check_instance_name),
    "der": Case(_DER, _check_der),
    "pre": Case(_PRE, _check_pre),
    "edge": Case(_EDGE_BODY.format(op="edge"), _check_edge_body),
    "change": Case(_EDGE_BODY.format(op="change"), _check_edge_body),
    "initial": Case(_INITIAL, _check_initial),
    "terminal": Case(_TERMINAL, _check_terminal),
    "noEvent": Case(_no_event_case(wrap=True), _check_no_event),
    "smooth": Case(_SMOOTH, _check_smooth),
    "homotopy": Case(_HOMOTOPY, _check_homotopy),
    "reinit": Case(_REINIT, _check_reinit),
    "assert": Case(_ASSERT, _check_assert),
    "terminate": Case(_TERMINATE, _check_terminate),
    "Integer": Case(_INTEGER, _check_integer),
    "cardinality": Case(_CARDINALITY, _check_cardinality),
    "String": Case(_STRING.format(bound="0.1"), _check_string),
    "sample": Case(_SAMPLE, _check_sample),
}

CASES: dict[str, Case] = {**MATH_CASES, **ARRAY_CASES, **OPERATOR_CASES}


# ---------------------------------------------------------------------------------------
# Built-ins the back end cannot run: refused at flattening (never at compile)

REFUSED = {
    "delay": """
model M
  Real clock(start = 0, fixed = true);
  Real y;
equation
  der(clock) = 1;
  y = delay(sin(time), 0.1);
end M;
""",
    "inStream": """
model M
  Real clock(start = 0, fixed = true);
  Real y;
equation
  der(clock) = 1;
  y = inStream(clock);
end M;
""",
    "actualStream": """
model M
  Real clock(start = 0, fixed = true);
  Real y;
equation
  der(clock) = 1;
  y = actualStream(clock);
end M;
""",
}


# ---------------------------------------------------------------------------------------
# The tests


def test_every_builtin_has_a_case():
    """Adding an entry to BUILTINS without a test here fails."""
    assert not set(CASES) & set(REFUSED)
    assert set(CASES) | set(REFUSED) == set(BUILTINS)
    assert set(REFUSED) == {n for n, b in BUILTINS.items() if not b.runs}
    assert set(EVENT_CASES) == {n for n, b in BUILTINS.items() if b.events}


@pytest.mark.parametrize("name", sorted(CASES))
def test_builtin_simulates_and_matches_its_formula(name: str):
    case = CASES[name]
    assert re.search(rf"\b{name}\s*\(", case.model), f"the model of {name} does not use it"
    case.check(pml.compile("M", source=case.model))


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_builtin_outside_the_subset_is_refused_at_flattening(name: str):
    source = REFUSED[name]
    line = next(k for k, text in enumerate(source.splitlines(), 1) if f"{name}(" in text)
    for phase in (pml.flatten, pml.compile):  # compile stops at the same refusal
        with pytest.raises(PmlError) as info:
            phase("M", source=source)
        codes = [d.code for d in info.value.diagnostics]
        assert codes == ["F409"], codes
        diag = info.value.diagnostic
        assert f"{name}()" in diag.message
        assert diag.span is not None and diag.span.line == line


# ---------------------------------------------------------------------------------------
# Event-generating functions (spec 3.7.2): der(x) = f(time) with f piecewise constant or
# piecewise linear; x is the exact integral (the midpoint rule is exact on each piece)

EVENT_CASES = {
    # name: (expression, numpy formula, the times where the value jumps in (0, 1))
    "floor": ("floor(3.3*time)", lambda t: np.floor(3.3*t), np.arange(1, 4)/3.3),
    "ceil": ("ceil(3.3*time + 0.2)", lambda t: np.ceil(3.3*t + 0.2),
             (np.arange(1, 4) - 0.2)/3.3),
    "integer": ("integer(3.3*time)", lambda t: np.floor(3.3*t), np.arange(1, 4)/3.3),
    "div": ("div(4.7*time + 0.3, 0.9)", lambda t: np.trunc((4.7*t + 0.3)/0.9),
            (0.9*np.arange(1, 6) - 0.3)/4.7),
    "mod": ("mod(4.7*time + 0.3, 0.9)", lambda t: np.mod(4.7*t + 0.3, 0.9),
            (0.9*np.arange(1, 6) - 0.3)/4.7),
    "rem": ("rem(4.7*time + 0.3, 0.9)", lambda t: np.fmod(4.7*t + 0.3, 0.9),
            (0.9*np.arange(1, 6) - 0.3)/4.7),
}

_EVENTS = """
model M
  Real x(start = 0, fixed = true);
  Real y;
equation
  y = {expr};
  der(x) = y;
end M;
"""


def _piecewise_integral(f, jumps: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The integral of f from 0 to each t, f linear between the jumps."""
    edges = np.r_[0.0, jumps]
    out = np.empty_like(t)
    for k, tk in enumerate(t):
        lo = edges[edges < tk]
        hi = np.minimum(np.r_[lo[1:], tk], tk)
        out[k] = np.sum(f((lo + hi)/2)*(hi - lo))
    return out


def _event_run(name: str) -> tuple[SimResult, np.ndarray, Callable]:
    expr, formula, jumps = EVENT_CASES[name]
    r = _run(pml.compile("M", source=_EVENTS.format(expr=expr)))
    return r, jumps, formula


@pytest.mark.parametrize("name", sorted(EVENT_CASES))
def test_event_function_values_and_integral(name: str):
    r, jumps, formula = _event_run(name)
    ok = _away_from_events(r)
    _close(r, "y", formula(r.time), mask=ok)
    _close(r, "x", _piecewise_integral(formula, jumps, r.time), STATE)


@pytest.mark.parametrize("name", sorted(EVENT_CASES))
def test_event_function_makes_events(name: str):
    r, jumps, _ = _event_run(name)
    assert r.stats.events == len(jumps)
    np.testing.assert_allclose(r.stats.event_times, jumps, atol=1e-8)


# ---------------------------------------------------------------------------------------
# Known failures, with the correct expectation (strict: they fail the suite once fixed,
# so that the mark is removed)

# b is a discrete Boolean assigned in a when-clause: true on (t_k, (5/12 + k)/f)
_EDGE_WHEN = f"""
model M
  discrete Boolean b(start = false, fixed = true);
  discrete Integer n(start = 0, fixed = true);
  Real clock(start = 0, fixed = true);
equation
  der(clock) = 1;
  when sin(2*{PI}*{F_HZ}*time) > 0.5 then
    b = true;
  elsewhen sin(2*{PI}*{F_HZ}*time) < 0.5 then
    b = false;
  end when;
  when {{op}}(b) then
    n = pre(n) + 1;
  end when;
end M;
"""

_EDGE_COUNTS = {"edge": RISE, "change": np.sort(np.r_[RISE, FALL])}


@pytest.mark.parametrize("op", ["edge", "change"])
def test_edge_and_change_of_a_variable_in_a_when_condition(op: str):
    r = _run(pml.compile("M", source=_EDGE_WHEN.replace("{op}", op)))
    ok = _away_from_events(r)
    fired = _EDGE_COUNTS[op]
    _close(r, "b", np.any([(r.time > a) & (r.time < a + 1/3/F_HZ) for a in RISE], axis=0),
           mask=ok)
    _close(r, "n", np.searchsorted(fired, r.time, side="right"), mask=ok)


_EDGE_EXPR = f"""
model M
  discrete Integer n(start = 0, fixed = true);
  Real clock(start = 0, fixed = true);
equation
  der(clock) = 1;
  when {{op}}(sin(2*{PI}*{F_HZ}*time) > 0.5) then
    n = pre(n) + 1;
  end when;
end M;
"""


@pytest.mark.parametrize("op", ["edge", "change"])
def test_edge_and_change_of_an_expression_count_or_are_refused(op: str):
    source = _EDGE_EXPR.replace("{op}", op)
    try:
        model = pml.compile("M", source=source)
    except PmlError as e:  # refused while flattening, naming the operator: fine too
        assert e.code.startswith("F") and op in e.diagnostic.message
        return
    r = _run(model)
    ok = _away_from_events(r)
    _close(r, "n", np.searchsorted(_EDGE_COUNTS[op], r.time, side="right"), mask=ok)


_DER_EXPR = """
model M
  parameter Real a = 1.7;
  Real x(start = 2, fixed = true);
  Real w = der(x*x);
equation
  der(x) = -a*x;
end M;
"""


def test_der_of_an_expression_is_its_derivative_or_refused():
    try:
        model = pml.compile("M", source=_DER_EXPR)
    except PmlError as e:
        assert e.code == "F409" and "der" in e.diagnostic.message
        return
    r = _run(model)
    _close(r, "w", -2*A*r["x"]**2, STATE)  # d(x^2)/dt = 2 x x' = -2 a x^2


def test_homotopy_with_named_arguments():
    expr = "homotopy(actual = sin(a*time), simplified = a*time)"
    r = _run(pml.compile("M", source=_SCALAR.format(expr=expr, literal="0")))
    _close(r, "y", np.sin(A*r.time))


@pytest.mark.parametrize("real", ["String(x)", "String(x, significantDigits = 4)"])
def test_string_in_an_assert_message_is_evaluated(real: str):
    source = _STRING.format(bound="0.5").replace("String(x)", real)
    with pytest.raises(SimulationError) as info:
        _run(pml.compile("M", source=source), stop_time=2)
    message = info.value.message
    # String(r) has 6 significant digits unless told (spec 3.7.1.2); x is 1/2 where the run
    # stops (located to about 1e-6)
    found = re.search(r"x = ([-+.0-9e]+), n = 42, big = false", message)
    assert found is not None, message
    assert float(found.group(1)) == pytest.approx(0.5, abs=1e-5 if "4" not in real else 1e-3)
