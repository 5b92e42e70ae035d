"""Discrete variables at initialization (spec 8.6, issue 12 item 1): an `initial equation
v = e` or an `initial algorithm` that assigns a discrete variable v (one assigned in a
when-clause) determines v at the start time, from time, parameters and the other unknowns;
from there the when-clauses go on with pre(v) that value. The MSL's Pulse, Trapezoid and
SawTooth sources start this way (`count := integer((time - startTime)/period)`)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import pymodelica_lite as pml

COUNTER = """
model Counter
  parameter Real period = 0.3;
  Real T;
  discrete Integer c;
  Real y;
initial equation
  c = integer(time/period);
  T = c*period;
equation
  when time >= (pre(c) + 1)*period then
    c = pre(c) + 1;
    T = time;
  end when;
  y = time - T;
end Counter;
"""

COUNTER_ALGORITHM = COUNTER.replace("""initial equation
  c = integer(time/period);
  T = c*period;""", """initial algorithm
  c := integer(time/period);
  T := c*period;""").replace("model Counter", "model CounterA").replace(
    "end Counter;", "end CounterA;")


def _away(t: np.ndarray, instants, eps: float = 1e-6) -> np.ndarray:
    return np.abs(t[:, None] - np.asarray(instants)[None, :]).min(axis=1) > eps


@pytest.mark.parametrize("source,name", [(COUNTER, "Counter"), (COUNTER_ALGORITHM, "CounterA")])
@pytest.mark.parametrize("start", [0.0, 0.45])
def test_discrete_variables_are_solved_at_the_start_time(source, name, start):
    """c = floor(t/period) and T = c*period, so y is the sawtooth t mod period, from any
    start time (at 0.45 the counter starts at 1, not at its start value 0)."""
    r = pml.compile(name, source=source).simulate(start_time=start, stop_time=start + 1.0,
                                                  tolerance=1e-8)
    assert r["c"][0] == math.floor(start / 0.3)
    assert r["T"][0] == pytest.approx(0.3 * math.floor(start / 0.3), abs=1e-12)
    instants = [0.3 * k for k in range(1, 6) if start < 0.3 * k <= start + 1.0]
    assert r.stats.event_times[:len(instants)] == pytest.approx(instants, abs=1e-9)
    ok = _away(r.time, instants)
    t = r.time[ok]
    assert np.array_equal(r["c"][ok], np.floor(t / 0.3 + 1e-12))
    assert r["y"][ok] == pytest.approx(np.mod(t, 0.3), abs=1e-9)


def test_a_discrete_initial_equation_can_read_continuous_unknowns():
    """`initial equation k = integer(x)` with x a state fixed at 2.7: k starts at 2, and a
    second discrete variable m = 2k reads it (solved together with the states)."""
    src = """
model ReadsState
  Real x(start = 2.7, fixed = true);
  discrete Integer k;
  discrete Real m;
initial equation
  k = integer(x);
  m = 2*k;
equation
  der(x) = 1;
  when x >= pre(k) + 2 then
    k = pre(k) + 1;
    m = 2*k;
  end when;
end ReadsState;
"""
    r = pml.compile("ReadsState", source=src).simulate(stop_time=1.0, tolerance=1e-8)
    assert (r["k"][0], r["m"][0]) == (2, 4)
    # x = 2.7 + t reaches 4 at t = 1.3: after the stop time, so k stays 2
    assert (r["k"][-1], r["m"][-1]) == (2, 4)
    assert r.stats.events == 0
