"""The compact result layout and the direct initialization (backend/record.py,
backend/initialize.py, backend/results.py).

A result whose variables are all stored variables, signed aliases or constants keeps the
distinct rows only (`SimResult(compact=...)`); every name must read what the dense layout
gives and what the physics says (an underdamped oscillator, its aliases and a constant).
An ODE whose initial conditions each fix one state by parameters is initialized without a
Newton solve; its initial point must be the one the Newton solve finds, and the
trajectories must match the analytic solution."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.backend import run
from pymodelica_lite.backend.results import SimResult
from pymodelica_lite.backend.simulate import SimOptions

SOURCE = """
model Aliased "a damped oscillator with aliases, negated aliases and a constant"
  parameter Real k = 4;
  parameter Real d = 0.4;
  parameter Real x0 = 1.5;
  Real x(start = x0, fixed = true);
  Real v(start = 0, fixed = true);
  Real a;
  Real y "alias of x";
  Real mv "negated alias of v";
  Real c3 "a constant";
equation
  der(x) = v;
  der(v) = a;
  a = -k*x - d*v;
  y = x;
  mv = -v;
  c3 = 3;
end Aliased;
"""


@pytest.fixture(scope="module")
def model():
    return pml.compile("Aliased", source=SOURCE)


def test_compact_rows_equal_the_evaluated_outputs(model, monkeypatch):
    res = model.simulate(stop_time=2, intervals=40, tolerance=1e-9)
    assert res._compact is not None, "every output here is a variable, an alias or a constant"
    names = list(res.names)
    compact = {n: res[n].copy() for n in names}
    dense_values = res.values  # built from the compact rows
    # the same run with the index path switched off evaluates every output per point
    original = run.output_matrix

    def evaluated(recording, n_outputs, compact=True):
        return original(recording, n_outputs, compact=False)

    monkeypatch.setattr(run, "output_matrix", evaluated)
    ref = model.simulate(stop_time=2, intervals=40, tolerance=1e-9)
    assert ref._compact is None
    for i, n in enumerate(names):
        np.testing.assert_allclose(compact[n], ref[n], rtol=0, atol=1e-12, err_msg=n)
        np.testing.assert_allclose(dense_values[i], ref[n], rtol=0, atol=1e-12, err_msg=n)
    np.testing.assert_array_equal(res["y"], res["x"])
    np.testing.assert_array_equal(res["mv"], -res["v"])
    np.testing.assert_array_equal(res["c3"], np.full(len(res.time), 3.0))
    # and independently of the alias table: the underdamped oscillator itself
    w0, zeta = 2.0, 0.4 / (2 * 2.0)
    wd = w0 * np.sqrt(1 - zeta ** 2)
    t = res.time
    x = 1.5 * np.exp(-zeta * w0 * t) * (np.cos(wd * t) + zeta * w0 / wd * np.sin(wd * t))
    np.testing.assert_allclose(res["y"], x, rtol=0, atol=1e-7)
    np.testing.assert_allclose(res["a"], -4 * res["x"] - 0.4 * res["v"], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(res["der(v)"], res["a"], rtol=0, atol=0)


def test_direct_initialization_matches_newton_and_the_analytic_solution(model):
    v = model.compiled.default
    assert v.init.direct is not None, "each initial condition fixes one state"
    res = model.simulate(stop_time=2, intervals=40, tolerance=1e-10,
                         parameters={"x0": 0.7})
    # the same compiled model without the direct initialization: the Newton solve instead
    newton_model = dataclasses.replace(
        model.compiled, default=dataclasses.replace(v, init=dataclasses.replace(v.init,
                                                                                direct=None)))
    newton = run.simulate(newton_model, SimOptions(stop_time=2, intervals=40, tolerance=1e-10),
                          {"x0": 0.7})
    for n in ("x", "v", "a", "der(x)", "der(v)"):
        np.testing.assert_allclose(res[n][0], newton[n][0], rtol=0, atol=1e-9, err_msg=n)
    assert res["x"][0] == 0.7 and res["a"][0] == pytest.approx(-4 * 0.7)
    # underdamped: x = e^(-zeta w t) (A cos(wd t) + B sin(wd t)), x(0) = 0.7, v(0) = 0
    w0, zeta = 2.0, 0.4 / (2 * 2.0)
    wd = w0 * np.sqrt(1 - zeta ** 2)
    t = res.time
    exact = 0.7 * np.exp(-zeta * w0 * t) * (np.cos(wd * t) + zeta * w0 / wd * np.sin(wd * t))
    np.testing.assert_allclose(res["x"], exact, rtol=0, atol=1e-7)


def test_no_direct_initialization_when_a_condition_involves_a_derivative():
    src = """
    model Steady
      parameter Real u = 2;
      Real x(start = 0);
    initial equation
      der(x) = 0;
    equation
      der(x) = u - x;
    end Steady;
    """
    m = pml.compile("Steady", source=src)
    assert m.compiled.default.init.direct is None
    res = m.simulate(stop_time=1, intervals=10)
    np.testing.assert_allclose(res["x"], 2.0, atol=1e-8)  # starts (and stays) at steady state


def test_simresult_needs_exactly_one_layout():
    t = np.array([0.0, 1.0])
    with pytest.raises(ValueError):
        SimResult("M", t, ["a"])
    data = np.array([[1.0, 2.0]])
    r = SimResult("M", t, ["a", "b"], compact=(data, np.array([0, 0]), np.array([1.0, -1.0]),
                                                  np.array([0.0, 10.0])))
    np.testing.assert_array_equal(r["b"], [9.0, 8.0])
    np.testing.assert_array_equal(r.values, [[1.0, 2.0], [9.0, 8.0]])
    with pytest.raises(ValueError):
        SimResult("M", t, ["a"], data, compact=(data, np.array([0]), np.ones(1), np.zeros(1)))
