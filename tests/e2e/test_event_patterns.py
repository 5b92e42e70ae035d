"""Patterns of the real MSL's event models (issue 12), each in a small model with a known
answer: an if-equation inside a when-clause (SignalExtrema), an if-equation nested in an
if-equation (IdealSwitchWithArc), a discrete variable defined by an if-equation (the
digital Pulse), and a connection set of Boolean signals whose source is defined by its own
equation (IdealTriac's gate)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pymodelica_lite as pml


def test_an_if_equation_inside_a_when_clause_assigns_by_branch():
    """Every 0.1 s: the running maximum of sin(2 pi t + 0.3) and the time it was last raised."""
    src = """
model Extrema
  Real u = sin(2*3.141592653589793*time + 0.3);
  discrete Real y_max(start = 0, fixed = true);
  discrete Real t_max(start = 0, fixed = true);
  discrete Integer kept(start = 0, fixed = true);
equation
  when sample(0.1, 0.1) then
    y_max = max(u, pre(y_max));
    if u > pre(y_max) then
      t_max = time;
      kept = pre(kept);
    else
      t_max = pre(t_max);
      kept = pre(kept) + 1;
    end if;
  end when;
end Extrema;
"""
    r = pml.compile("Extrema", source=src).simulate(stop_time=1.0, tolerance=1e-9)
    ticks = 0.1 * np.arange(1, 11)
    u = np.sin(2 * math.pi * ticks + 0.3)
    assert r["y_max"][-1] == pytest.approx(u.max(), abs=1e-9)
    assert r["t_max"][-1] == pytest.approx(ticks[np.argmax(u)], abs=1e-12)  # 0.2
    raised = np.maximum.accumulate(np.r_[0.0, u])[:-1] < u  # ticks where u beat pre(y_max)
    assert r["kept"][-1] == np.count_nonzero(~raised)  # the ticks that did not raise it


def test_an_if_equation_nested_in_an_if_equation():
    """A resistor whose resistance is chosen by two nested conditions: i = v/R(t)."""
    src = """
model Nested
  Real v = 1 + time;
  Real i;
equation
  if time < 0.5 then
    if time < 0.25 then
      v = 1*i;
    else
      v = 2*i;
    end if;
  else
    v = 4*i;
  end if;
end Nested;
"""
    r = pml.compile("Nested", source=src).simulate(stop_time=1.0, intervals=40)
    t = r.time
    ok = np.min(np.abs(t[:, None] - np.array([0.25, 0.5])[None, :]), axis=1) > 1e-9
    R = np.where(t < 0.25, 1.0, np.where(t < 0.5, 2.0, 4.0))
    assert r["i"][ok] == pytest.approx(((1 + t) / R)[ok], rel=1e-9)


def test_a_discrete_variable_defined_by_an_if_equation_and_a_boolean_connection_set():
    """y is defined by an if-equation of Booleans; g1 and g2 are the gates of two
    elements joined to the source's output `src_y` (equations taken in the order a
    connection set gives them), and src_y is defined by its own equation."""
    src = """
model Gates
  parameter Real t_on = 0.3;
  Boolean src_y;
  Boolean gate;
  Boolean g1;
  Boolean g2;
  Integer y;
  discrete Integer n1(start = 0, fixed = true);
equation
  src_y = gate;
  g1 = g2;
  g1 = gate;
  src_y = time >= t_on;
  if g2 then
    y = 2;
  else
    y = -1;
  end if;
  when g1 then
    n1 = pre(n1) + 1;
  end when;
end Gates;
"""
    r = pml.compile("Gates", source=src).simulate(stop_time=1.0, intervals=100)
    assert r.stats.event_times == pytest.approx([0.3], abs=1e-12)
    ok = np.abs(r.time - 0.3) > 1e-9
    on = r.time[ok] >= 0.3
    assert np.array_equal(r["g2"][ok], on.astype(float))
    assert np.array_equal(r["y"][ok], np.where(on, 2.0, -1.0))
    assert r["n1"][-1] == 1
