"""Algorithm sections of models (structure/algorithms.py): executed as one block whose
assigned variables start at their start values (spec 11.1.2), relations in them make
events as in equations, and they take part in algebraic loops and BLT like equations.
Checked against the analytic solution of the equations they stand for."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pymodelica_lite as pml

PIECEWISE = """
model A
  parameter Real k = 2;
  Real x(start = 1, fixed = true);
  Real y, z, w(start = 5);
  Real s[3], total;
equation
  der(x) = -k*y;
algorithm
  y := x;
  if x > 0.5 then
    z := 2*y;
  else
    z := y;
  end if;
  w := w + der(x) "w starts from its start value at every execution";
  for i in 1:3 loop
    s[i] := i*x;
  end for;
  total := 0;
  for i in 1:3 loop
    total := total + s[i];
  end for;
end A;
"""


@pytest.fixture(scope="module")
def piecewise():
    return pml.compile("A", source=PIECEWISE).simulate(stop_time=1, intervals=20,
                                                      tolerance=1e-10)


def test_algorithm_values_match_the_analytic_solution(piecewise):
    r = piecewise
    x = np.exp(-2 * r.time)
    np.testing.assert_allclose(r["x"], x, rtol=1e-7)
    np.testing.assert_allclose(r["y"], r["x"], rtol=0, atol=0)
    np.testing.assert_allclose(r["w"], 5 - 2 * r["x"], rtol=1e-12)
    for i in (1, 2, 3):
        np.testing.assert_allclose(r[f"s[{i}]"], i * r["x"], rtol=1e-12)
    np.testing.assert_allclose(r["total"], 6 * r["x"], rtol=1e-12)


def test_a_relation_in_an_algorithm_is_an_event(piecewise):
    r = piecewise
    t_switch = math.log(2) / 2  # x = 1/2
    assert r.stats.events == 1
    assert r.stats.event_times[0] == pytest.approx(t_switch, abs=1e-7)
    before, after = r.time < t_switch - 1e-9, r.time > t_switch + 1e-9
    np.testing.assert_allclose(r["z"][before], 2 * r["x"][before], rtol=1e-12)
    np.testing.assert_allclose(r["z"][after], r["x"][after], rtol=1e-12)


def test_an_algorithm_inside_an_algebraic_loop():
    src = """
    model Loop
      Real u(start = 0, fixed = true);
      Real a, b;
    equation
      der(u) = 1;
      b = 3 - a;
    algorithm
      a := 2*b + u;
    end Loop;
    """
    r = pml.compile("Loop", source=src).simulate(stop_time=1, intervals=5)
    # a = 2(3 - a) + u  ->  a = (6 + u)/3
    np.testing.assert_allclose(r["a"], (6 + r["u"]) / 3, rtol=1e-9)
    np.testing.assert_allclose(r["b"], 3 - r["a"], rtol=1e-12)


def test_an_algorithm_that_assigns_a_discrete_variable_outside_a_when_defines_it():
    src = """
    model D
      Real x(start = 0, fixed = true);
      discrete Integer n(start = 0, fixed = true);
    equation
      der(x) = 1;
    algorithm
      n := 2;
    end D;
    """
    r = pml.compile("D", source=src).simulate(stop_time=1.0)
    assert np.all(r["n"] == 2)  # the section defines n (it was S509)


@pytest.mark.parametrize("eq,sign", [("z = y", 1.0), ("z = -y", -1.0)])
def test_an_assigned_variable_that_is_also_an_alias(eq, sign):
    """Alias elimination must not rewrite the target of an assignment (`y := x` became
    `-z := x`); the algorithm becomes equations before aliases are eliminated."""
    src = f"""
    model A
      Real x(start = 1, fixed = true);
      Real z, y(start = 7);
    equation
      {eq};
      der(x) = -x;
    algorithm
      y := x;
    end A;
    """
    r = pml.compile("A", source=src).simulate(stop_time=1, intervals=4, tolerance=1e-10)
    np.testing.assert_allclose(r["y"], np.exp(-r.time), rtol=1e-8)
    np.testing.assert_allclose(r["z"], sign * r["y"], rtol=1e-12)


@pytest.mark.parametrize("stmt", ['if x > 0.25 then terminate("stop"); end if;'])
def test_terminate_in_an_algorithm_is_refused_not_ignored(stmt):
    src = f"""
    model B
      Real x(start = 0, fixed = true);
      Real y;
    equation
      der(x) = 1;
    algorithm
      y := 2*x;
      {stmt}
    end B;
    """
    with pytest.raises(pml.PmlError) as info:
        pml.compile("B", source=src)
    assert info.value.diagnostics[0].code == "S509"
    assert info.value.diagnostics[0].span is not None


def test_an_assert_in_an_algorithm_is_checked_not_ignored():
    """assert in an algorithm is checked now (tests/e2e/test_assert_terminate.py has its
    time); here: y = 2t exceeds 1 at t = 0.5."""
    src = """
    model B
      Real x(start = 0, fixed = true);
      Real y;
    equation
      der(x) = 1;
    algorithm
      y := 2*x;
      assert(y < 1, "y too big");
    end B;
    """
    with pytest.raises(pml.PmlError) as info:
        pml.compile("B", source=src).simulate(stop_time=1.0)
    assert info.value.diagnostics[0].code == "R708"
    assert abs(info.value.time - 0.5) < 1e-5


def test_an_initial_algorithm_sets_the_initial_state():
    """`initial algorithm` sections are initial conditions (they were ignored, and the
    states started from their start values with a warning)."""
    src = """
    model IA
      parameter Real a = 3;
      Real x, y;
    equation
      der(x) = -x;
      der(y) = 0;
    initial algorithm
      x := a;
      y := 2*x;
    end IA;
    """
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no "states without initial condition" warning
        r = pml.compile("IA", source=src).simulate(stop_time=1, intervals=4, tolerance=1e-10)
    np.testing.assert_allclose(r["x"], 3 * np.exp(-r.time), rtol=1e-8)
    np.testing.assert_allclose(r["y"], 6.0, rtol=1e-12)


def test_when_statements_in_an_algorithm_act_at_their_events():
    """A top-level when/elsewhen statement assigning discrete variables is a when-equation:
    its assignments run in order (m reads the new n) and one branch acts per event; the
    rest of the section stays a continuous algorithm that reads the discrete values."""
    src = """
    model AW
      Real x(start = 0, fixed = true);
      discrete Integer n(start = 0, fixed = true);
      discrete Real m(start = 0, fixed = true);
      Real y;
    equation
      der(x) = 1;
    algorithm
      y := 2*x + n;
      when x > 0.3 then
        n := pre(n) + 1;
        m := 10*n;
      elsewhen x > 0.6 then
        n := pre(n) + 5;
      end when;
    end AW;
    """
    r = pml.compile("AW", source=src).simulate(stop_time=1, intervals=10, tolerance=1e-9)
    assert r.stats.events == 2
    np.testing.assert_allclose(r.stats.event_times, [0.3, 0.6], atol=1e-7)
    assert (r.final("n"), r.final("m"), r.final("y")) == (6.0, 10.0, pytest.approx(8.0))
    # an event at an output point is recorded twice (left and right limit), not three times
    assert max(np.sum(np.isclose(r.time, t, atol=1e-9)) for t in (0.3, 0.6)) == 2
