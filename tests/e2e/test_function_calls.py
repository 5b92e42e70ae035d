"""Modelica functions with array and record inputs, outputs and protected variables, and
several outputs (tuple equations and assignments), simulated (each call specialized to
its argument sizes, frontend/functions.py), against the same formulas evaluated in numpy
at the simulated a(t) = exp(-t)."""

from __future__ import annotations

import numpy as np
import pytest

import pymodelica_lite as pml

FUNCTIONS = """
  function norm2 "fixed-size input"
    input Real v[2];
    output Real n;
  algorithm
    n := sqrt(v[1]^2 + v[2]^2);
  end norm2;
  function total "a loop over an input of any size"
    input Real v[:];
    output Real s;
  algorithm
    s := 0;
    for i in 1:size(v, 1) loop
      s := s + v[i];
    end for;
  end total;
  function poly "Horner, coefficients from the constant term up"
    input Real c[:];
    input Real x;
    output Real y;
  algorithm
    y := 0;
    for i in size(c, 1):-1:1 loop
      y := y*x + c[i];
    end for;
  end poly;
  function powers "a protected array and a scalar product"
    input Real c[3];
    input Real x;
    output Real y;
  protected
    Real p[3];
  algorithm
    p := {1, x, x^2};
    y := c*p;
  end powers;
  function rot "an array output"
    input Real a;
    input Real v[2];
    output Real w[2];
  algorithm
    w := {cos(a)*v[1] - sin(a)*v[2], sin(a)*v[1] + cos(a)*v[2]};
  end rot;
  function scale "an output sized by an input, from a loop"
    input Real v[:];
    input Real k;
    output Real w[size(v, 1)];
  algorithm
    for i in 1:size(v, 1) loop
      w[i] := k*v[i];
    end for;
  end scale;
  function mv "a matrix input"
    input Real A[:, :];
    input Real x[size(A, 2)];
    output Real y[size(A, 1)];
  algorithm
    y := A*x;
  end mv;
"""

MODEL = """
package F
%s
  model M
    Real a(start = 1, fixed = true);
    Real n, s2, s4, p, q;
    Real w[2], u[2], m[3];
  equation
    der(a) = -a;
    n = norm2({a, 2*a});
    s2 = total({a, 1});
    s4 = total({a, a, a, 1});
    p = poly({1, 2, 3}, a);
    q = powers({1, 2, 3}, a);
    w = rot(a, {1, 2});
    u = scale(rot(a, {1, 2}), 3);
    m = mv({{1, 2}, {3, 4}, {5, 6}}, {a, 1});
  end M;
end F;
""" % FUNCTIONS


@pytest.fixture(scope="module")
def result():
    return pml.compile("F.M", source=MODEL).simulate(stop_time=1, intervals=10,
                                                     tolerance=1e-10)


def test_array_functions_match_numpy(result):
    a = result["a"]
    np.testing.assert_allclose(a, np.exp(-result.time), rtol=1e-8)
    np.testing.assert_allclose(result["n"], np.sqrt(5) * a, rtol=1e-12)
    np.testing.assert_allclose(result["s2"], a + 1, rtol=1e-12)
    np.testing.assert_allclose(result["s4"], 3 * a + 1, rtol=1e-12)
    np.testing.assert_allclose(result["p"], 1 + 2 * a + 3 * a**2, rtol=1e-12)
    np.testing.assert_allclose(result["q"], 1 + 2 * a + 3 * a**2, rtol=1e-12)
    w = np.array([np.cos(a) - 2 * np.sin(a), np.sin(a) + 2 * np.cos(a)])
    np.testing.assert_allclose([result["w[1]"], result["w[2]"]], w, rtol=1e-12)
    np.testing.assert_allclose([result["u[1]"], result["u[2]"]], 3 * w, rtol=1e-12)
    A = np.array([[1, 2], [3, 4], [5, 6]])
    m = A @ np.array([a, np.ones_like(a)])
    np.testing.assert_allclose([result[f"m[{i}]"] for i in (1, 2, 3)], m, rtol=1e-12)


def test_each_argument_size_is_its_own_specialization():
    flat = pml.flatten("F.M", source=MODEL)
    names = {f.name for f in flat.functions}
    assert {"F.total<v[2]>", "F.total<v[4]>", "F.poly<c[3]>", "F.rot<v[2]>",
            "F.scale<v[2]>", "F.mv<A[3,2],x[2]>", "F.norm2<v[2]>"} <= names
    scale = next(f for f in flat.functions if f.name == "F.scale<v[2]>")
    assert scale.outputs[0].dims == (2,)


@pytest.mark.parametrize("call,message", [
    ("norm2({a, a, a})", "the argument 'v' of 'F.norm2' has size [3], the function takes size [2]"),
    ("norm2(a)", "the argument 'v' of 'F.norm2' has a scalar, the function takes size [2]"),
    ("mv({a, a}, {a, a})", "the argument 'A' of 'F.mv' has size [2], the function takes size [:, :]"),
])
def test_wrong_argument_sizes_are_errors_at_the_call(call, message):
    src = MODEL.replace("    n = norm2({a, 2*a});", f"    n = {call};") if "mv" not in call \
        else MODEL.replace("    n = norm2({a, 2*a});", f"    n = sum({call});")
    with pytest.raises(pml.PmlError) as info:
        pml.flatten("F.M", source=src)
    assert message in str(info.value)
    assert info.value.diagnostics[0].span.line == src.splitlines().index(
        next(ln for ln in src.splitlines() if call in ln)) + 1


RECORDS = """
package R
  record Hull
    parameter Real L = 2 "length";
    parameter Real B = 0.5 "beam";
    constant Real rho = 1025;
    Real c[2] = {1, 2};
  end Hull;
  record Point
    Real x;
    Real y;
  end Point;
  function area "a record input (a parameter record or a constructor), with a default"
    input Hull h;
    input Real k = 1;
    output Real A;
  algorithm
    A := k*h.L*h.B + h.c[2] + h.rho/1025;
  end area;
  function mirror "a record output built by a constructor"
    input Point p;
    output Point q;
  algorithm
    q := Point(x = -p.x, y = p.y);
  end mirror;
  function dist
    input Point p;
    output Real d;
  algorithm
    d := sqrt(p.x^2 + p.y^2);
  end dist;
  model M
    parameter Hull hull(L = 3);
    Real a(start = 1, fixed = true);
    Real A, A2, d;
    Point q;
  equation
    der(a) = -a;
    A = area(hull);
    A2 = area(Hull(L = a, B = 2), k = 2);
    q = mirror(Point(x = a, y = 2*a));
    d = dist(mirror(Point(x = a, y = 2*a)));
  end M;
end R;
"""


def test_records_in_and_out_of_functions():
    res = pml.compile("R.M", source=RECORDS).simulate(stop_time=1, intervals=10,
                                                      tolerance=1e-10)
    a = res["a"]
    np.testing.assert_allclose(res["A"], 3 * 0.5 + 2 + 1, rtol=1e-12)
    np.testing.assert_allclose(res["A2"], 2 * a * 2 + 2 + 1, rtol=1e-12)
    np.testing.assert_allclose(res["q.x"], -a, rtol=1e-12)
    np.testing.assert_allclose(res["q.y"], 2 * a, rtol=1e-12)
    np.testing.assert_allclose(res["d"], np.sqrt(5) * a, rtol=1e-12)


def test_a_record_function_flattens_to_its_fields():
    flat = pml.flatten("R.M", source=RECORDS)
    area = next(f for f in flat.functions if f.name == "R.area")
    # a constant travels as its value (h.rho / 1025 is 1 in the body), not as an argument
    assert [p.name for p in area.inputs] == ["h.L", "h.B", "h.c", "k"]
    assert area.inputs[2].dims == (2,)
    mirror = next(f for f in flat.functions if f.name == "R.mirror")
    assert [p.name for p in mirror.outputs] == ["q.x", "q.y"]


def test_passing_a_number_for_a_record_is_an_error():
    src = RECORDS.replace("    d = dist(mirror(Point(x = a, y = 2*a)));", "    d = dist(a);")
    with pytest.raises(pml.PmlError) as info:
        pml.flatten("R.M", source=src)
    assert "the argument 'p' must be a record of type 'R.Point'" in str(info.value)


TUPLES = """
package T
  function split
    input Real x;
    output Real lo;
    output Real v[2];
    output Real hi;
  algorithm
    lo := x - 1;
    v := {x, 2*x};
    hi := x + 1;
  end split;
  function spread "a tuple assignment inside a function"
    input Real x;
    output Real y;
  protected
    Real l, h;
  algorithm
    (l, , h) := split(x);
    y := h - l;
  end spread;
  model M
    Real a(start = 1, fixed = true);
    Real lo, v[2], hi, hi2, s;
  equation
    der(a) = -a;
    (lo, v, hi) = split(a);
    (, , hi2) = split(3*a);
    s = spread(a);
  end M;
end T;
"""


def test_several_outputs_in_equations_assignments_and_function_bodies():
    res = pml.compile("T.M", source=TUPLES).simulate(stop_time=1, intervals=10,
                                                     tolerance=1e-10)
    a = res["a"]
    np.testing.assert_allclose(res["lo"], a - 1, rtol=1e-12)
    np.testing.assert_allclose(res["v[1]"], a, rtol=1e-12)
    np.testing.assert_allclose(res["v[2]"], 2 * a, rtol=1e-12)
    np.testing.assert_allclose(res["hi"], a + 1, rtol=1e-12)
    np.testing.assert_allclose(res["hi2"], 3 * a + 1, rtol=1e-12)
    np.testing.assert_allclose(res["s"], 2.0, rtol=1e-12)


CONSTANT_FIELD = """
package K
  record Hull
    Real L;
    constant Real rho = 1025;
  end Hull;
  function make "a constructor leaves the constant out"
    input Real L;
    output Hull h;
  algorithm
    h := Hull(L = L);
  end make;
  function make2 "field by field"
    input Real L;
    output Hull h;
  algorithm
    h.L := L*h.rho/1025;
  end make2;
  model M
    Real x(start = 1, fixed = true);
    Hull h, h2;
  equation
    der(x) = -x;
    h = make(x);
    h2 = make2(2*x);
  end M;
end K;
"""


def test_records_with_constant_fields_come_out_of_functions():
    res = pml.compile("K.M", source=CONSTANT_FIELD).simulate(stop_time=1, intervals=4,
                                                             tolerance=1e-10)
    np.testing.assert_allclose(res["h.L"], res["x"], rtol=1e-12)
    np.testing.assert_allclose(res["h2.L"], 2 * res["x"], rtol=1e-12)
    assert res.final("h.rho") == 1025


def test_a_nested_call_runs_once_per_argument_value(monkeypatch):
    """`w := scale(scale(v, 2), 3)` assigns w element by element: the inner and outer calls
    must each run once, not once per element (the symbolic body grew with n^2)."""
    import pymodelica_lite.backend.symbolic as BF

    runs: dict[str, int] = {}
    original = BF._execute

    def counted(fn, args, ctx, span):
        runs[fn.name] = runs.get(fn.name, 0) + 1
        return original(fn, args, ctx, span)

    monkeypatch.setattr(BF, "_execute", counted)
    src = """
    package N
      function scale
        input Real v[:];
        input Real k;
        output Real w[size(v, 1)];
      algorithm
        for i in 1:size(v, 1) loop
          w[i] := k*v[i];
        end for;
      end scale;
      function twice
        input Real v[:];
        output Real w[size(v, 1)];
      algorithm
        w := scale(scale(v, 2), 3);
      end twice;
      model M
        Real x(start = 1, fixed = true);
        Real y[8];
      equation
        der(x) = -x;
        y = twice({x, x, x, x, x, x, x, x});
      end M;
    end N;
    """
    res = pml.compile("N.M", source=src).simulate(stop_time=1, intervals=2)
    assert runs == {"N.twice<v[8]>": 1, "N.scale<v[8]>": 2}
    np.testing.assert_allclose(res["y[8]"], 6 * res["x"], rtol=1e-12)
