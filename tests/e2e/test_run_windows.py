"""The run loop's windows (backend/run.py): after an event the next window is short and
grows while no event comes, so that the integration past an event is not repeated to the
end of the output grid at every event (issue 9: Chua's circuit, 104 events over 50,000
intervals, integrated 3.2 times as many steps as its events need)."""

from __future__ import annotations

import numpy as np

import pymodelica_lite as pml

OSCILLATOR = """model Crossings
  Real x(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
  Integer n(start = 0, fixed = true);
equation
  der(x) = v;
  der(v) = -x;
  when x > 0.5 then
    n = pre(n) + 1;
  end when;
end Crossings;
"""

PLAIN = """model Plain
  Real x(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
equation
  der(x) = v;
  der(v) = -x;
end Plain;
"""


def test_events_do_not_repeat_the_rest_of_the_grid():
    """x = cos t crosses 0.5 twice a period: 32 events in 100 s, 16 of them upwards
    (t = 2 pi k - pi/3). The run takes about the steps of the same oscillator without
    events, not one integration of the remaining grid per event."""
    r = pml.compile("Crossings", source=OSCILLATOR).simulate(
        stop_time=100, intervals=10000, tolerance=1e-8)
    plain = pml.compile("Plain", source=PLAIN).simulate(
        stop_time=100, intervals=10000, tolerance=1e-8)
    k = np.arange(0, 20)
    crossings = np.sort(np.concatenate([2 * np.pi * k + np.pi / 3, 2 * np.pi * k - np.pi / 3]))
    crossings = crossings[(crossings > 0) & (crossings <= 100)]
    assert r.stats.events == len(crossings) == 32
    np.testing.assert_allclose(r.stats.event_times, crossings, atol=1e-6)
    assert r["n"][-1] == 16
    np.testing.assert_allclose(r["x"], np.cos(r.time), atol=1e-5)
    # measured: 1.9 times the plain run's steps (13 times before, every event integrating
    # the rest of the grid)
    assert r.stats.steps < 4 * plain.stats.steps
