"""Discrete variables defined by equations outside when (issue 9 §3): a Boolean, Integer or
`discrete Real` given by `v = expr` changes only at events (spec 8.6); it is evaluated at
every step of the event iteration and at initialization, and the continuous equations see
it as known. Also the type check of equations (a Boolean equated with a number is F405)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pymodelica_lite as pml

PULSE = """
model Pulse
  parameter Real t0 = 0.3;
  parameter Real w = 0.2;
  Boolean b = false;
  Boolean pulse = time >= t0 and time < t0 + w;
  Integer n = integer(3*time);
  Integer ci = 2;
  Real x(start = 0, fixed = true);
  discrete Integer rises(start = 0, fixed = true);
equation
  der(x) = if pulse then ci else 0;
  when edge(pulse) then
    rises = pre(rises) + 1;
  end when;
end Pulse;
"""


def _away(t: np.ndarray, instants) -> np.ndarray:
    return np.abs(t[:, None] - np.asarray(instants)[None, :]).min(axis=1) > 1e-6


def test_boolean_and_integer_equations_change_at_events():
    r = pml.compile("Pulse", source=PULSE).simulate(stop_time=1.0, tolerance=1e-9)
    jumps = [1 / 3, 2 / 3, 1.0, 0.3, 0.5]
    assert sorted(r.stats.event_times) == pytest.approx(sorted(jumps), abs=1e-9)
    ok = _away(r.time, jumps)
    t = r.time[ok]
    assert np.array_equal(r["n"][ok], np.floor(3 * t))
    assert np.array_equal(r["pulse"][ok], ((t >= 0.3) & (t < 0.5)).astype(float))
    assert not r["b"].any()
    assert r["x"][-1] == pytest.approx(2 * 0.2, abs=1e-9)  # der(x) = 2 during the pulse
    assert r["rises"][-1] == 1  # edge() of a Boolean defined by an equation


RECTIFIER = """
model Rectifier "a half-wave rectifier: an ideal diode written as the MSL writes it"
  parameter Real R = 10;
  parameter Real C = 1e-3;
  parameter Real Ron = 1e-5;
  parameter Real Goff = 1e-5;
  Real vin = 10*sin(2*3.141592653589793*50*time);
  Real v(start = 0, fixed = true) "capacitor voltage";
  Real s "the diode's curve parameter";
  Real ud;
  Real id;
  Boolean off = s < 0;
equation
  ud = s*(if off then 1 else Ron);
  id = s*(if off then Goff else 1);
  vin = ud + v;
  C*der(v) = id - v/R;
end Rectifier;
"""


def test_an_ideal_diode_with_a_boolean_equation_rectifies():
    r = pml.compile("Rectifier", source=RECTIFIER).simulate(stop_time=0.1, intervals=2000,
                                                             tolerance=1e-8)
    v, vin, off = r["v"], r["vin"], r["off"]
    assert r.stats.events >= 9  # the diode switches twice per period, 5 periods
    on = off == 0
    assert np.all(np.abs(vin[on] - v[on]) < 1e-3)  # conducting: v follows vin
    assert np.all(vin[~on] <= v[~on] + 1e-6)  # blocking: the input is below v
    assert max(v) == pytest.approx(10.0, abs=1e-3)
    # blocking (Goff negligible): v decays with the time constant R*C
    t = r.time
    i = np.flatnonzero(~on[:-1] & ~on[1:] & (np.diff(t) > 0))
    decay = v[i + 1] / v[i]
    assert np.allclose(decay, np.exp(-(t[i + 1] - t[i]) / (10 * 1e-3)), rtol=1e-3)


def test_a_type_mismatch_is_a_type_error_not_a_singular_model():
    with pytest.raises(pml.PmlError) as info:
        pml.compile("T", source="model T\n  Real x = time;\n  Boolean b = x + 1;\nend T;\n")
    d = info.value.diagnostics[0]
    assert d.code == "F405" and "Boolean" in d.message and d.span.line == 3


def test_a_number_equated_with_a_boolean_is_a_type_error():
    with pytest.raises(pml.PmlError) as info:
        pml.compile("T", source="model T\n  Real x;\nequation\n  x = true;\nend T;\n")
    assert info.value.diagnostics[0].code == "F405"


def test_a_discrete_real_defined_by_an_equation_is_piecewise_constant():
    src = """
    model DR
      discrete Real level = floor(4*time)/4;
      Real x(start = 0, fixed = true);
    equation
      der(x) = level;
    end DR;
    """
    r = pml.compile("DR", source=src).simulate(stop_time=1.0, tolerance=1e-10)
    # x = integral of floor(4t)/4 over [0, 1] = (0 + 1/4 + 2/4 + 3/4)/4
    assert r["x"][-1] == pytest.approx(1.5 / 4, abs=1e-8)
    assert r.stats.event_times == pytest.approx([0.25, 0.5, 0.75, 1.0], abs=1e-9)
    assert math.isclose(r["level"][-2], 0.75) and r["level"][-1] == 1.0  # left, right limit


def test_discrete_variables_assigned_in_an_algorithm_change_at_events():
    """An algorithm section assigning discrete variables outside a when-statement (it was
    S509): each is defined by the section and changes only at events."""
    src = """
    model AD
      Integer n;
      Boolean late;
      Real x(start = 0, fixed = true);
    algorithm
      n := integer(4*time);
      late := time > 0.6;
    equation
      der(x) = n + (if late then 10 else 0);
    end AD;
    """
    r = pml.compile("AD", source=src).simulate(stop_time=1.0, tolerance=1e-10)
    # x(1) = integral of floor(4t) over [0, 1] + 10*0.4 = 1.5 + 4
    assert r["x"][-1] == pytest.approx(5.5, abs=1e-8)
    assert r.stats.event_times == pytest.approx([0.25, 0.5, 0.6, 0.75, 1.0], abs=1e-9)


def test_a_boolean_defined_with_its_own_pre_is_a_hysteresis():
    """y = u > 0.5 or pre(y) and u >= -0.5 defines y (pre(y) is its value before the event,
    not a reference to itself); `initial equation pre(y) = ...` gives its value before the
    start. y is on from sin = 0.5 (t = 1/12) to sin = -0.5 (t = 7/12)."""
    src = """
    model H
      parameter Boolean y0 = false;
      Real u = sin(6.283185307179586*time);
      Boolean y;
      Real x(start = 0, fixed = true);
    initial equation
      pre(y) = y0;
    equation
      y = u > 0.5 or pre(y) and u >= -0.5;
      der(x) = if y then 1 else 0;
    end H;
    """
    r = pml.compile("H", source=src).simulate(stop_time=1.0, tolerance=1e-10)
    assert r["x"][-1] == pytest.approx(0.5, abs=1e-8)
    # the crossings at 5/12 (u falls below 0.5 while pre(y) holds y) and 11/12 (u rises
    # above -0.5 while y is off) change nothing: no events there, the relations take
    # their new values on the way
    assert r.stats.event_times == pytest.approx([1 / 12, 7 / 12], abs=1e-9)
    assert r.stats.inert_crossings == 2
    r2 = pml.compile("H", source=src, parameters={"y0": True}).simulate(stop_time=1.0,
                                                                        tolerance=1e-10)
    # y0 = true: y is on from the start until t = 7/12 (and from 1/12 anyway)
    assert r2["x"][-1] == pytest.approx(7 / 12, abs=1e-8)


EDGE_COUNTER = """
model EdgeCounter
  Boolean b = sin(2*3.141592653589793*time) > 0.5;
  Integer n(start = 0);
  Integer k(start = 0);
  Real m;
equation
  n = if b and not pre(b) then pre(n) + 1 else pre(n);
algorithm
  if b and not pre(b) then
    k := pre(k) + 1;
  else
    k := pre(k);
  end if;
  m := 2*k;
end EdgeCounter;
"""


def test_an_edge_counter_sees_the_new_value_and_the_pre_value_at_one_event():
    """b rises at t = 1/12 + j (sin(2 pi t) > 0.5). At the event n's equation and b's are
    solved together with pre(b) = false (spec 8.6): n counts every rise. Evaluated side by
    side, n read the old b, and at the next step of the event iteration pre(b) was the new
    b, so n stayed 0. The same counter in an algorithm section, with pre() inside it (it
    was S509), and the continuous m = 2 k."""
    r = pml.compile("EdgeCounter", source=EDGE_COUNTER).simulate(stop_time=2.2,
                                                                  tolerance=1e-8)
    t = r.time
    want = np.floor(t - 1 / 12) + 1  # rises at 1/12, 13/12, 25/12
    away = _away(t, [1 / 12, 13 / 12, 25 / 12])
    assert np.array_equal(r["n"][away], want[away])
    assert np.array_equal(r["k"][away], want[away])
    assert np.array_equal(r["m"][away], 2 * want[away])
    assert r["n"][-1] == 3


INITIAL_DEFINITION = """
model AtStart "discrete equations see initial() = true at initialization"
  Real x(start = 1, fixed = true);
  Boolean started(start = false, fixed = true);
  Integer k(start = 0, fixed = true);
equation
  der(x) = -x;
  started = initial() or pre(started);
  k = if initial() and x > 0 then 7 else pre(k);
end AtStart;
"""


def test_discrete_equations_see_initial_at_initialization_and_keep_its_result():
    r = pml.compile("AtStart", source=INITIAL_DEFINITION).simulate(stop_time=1.0, intervals=10)
    # initial() is true while the initial system is solved (spec 3.7.5): started and k
    # take their initial values from it, then keep them by pre() (they were false and 0)
    assert r["started"].all()
    assert set(r["k"]) == {7.0}


PERIODS = """
model Periods "the MSL sources' pattern: a Real assigned in a when-equation, a condition on pre"
  parameter Real period = 0.3;
  discrete Integer count(start = 0, fixed = true);
  Real T_start(start = 0, fixed = true) "not declared discrete: assigned in a when";
  Real phase = time - T_start;
equation
  when time >= (pre(count) + 1)*period then
    count = pre(count) + 1;
    T_start = time;
  end when;
end Periods;
"""


def test_a_real_assigned_in_a_when_is_discrete_and_conditions_read_pre():
    """Spec 3.8.4: a Real assigned in a when-clause is discrete-time (it keeps its value
    between events; it is no continuous unknown); the condition reads pre(count), which
    between events equals count. The events fall at the multiples of the period."""
    flat = pml.flatten("Periods", source=PERIODS)
    (t_start,) = [v for v in flat.variables if v.name == "T_start"]
    assert t_start.variability.value == "discrete"
    res = pml.compile("Periods", source=PERIODS).simulate(stop_time=1, intervals=100)
    t = res["time"]
    k = np.floor(t / 0.3 + 1e-9)
    inner = np.abs(t / 0.3 - np.round(t / 0.3)) > 1e-6  # away from the event instants
    np.testing.assert_array_equal(res["count"][inner], k[inner])
    np.testing.assert_allclose(res["T_start"][inner], 0.3 * k[inner], atol=1e-9)
    np.testing.assert_allclose(res["phase"][inner], (t - 0.3 * k)[inner], atol=1e-9)
