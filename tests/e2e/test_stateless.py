"""Models without states (the MSL's signal examples: Blocks.Examples.CompareSincExpSine):
the unknowns are functions of time, evaluated from their explicit solution at each output
point; nothing is iterated from a predictor. Before, IDAS iterated on `x = 2*pi*f*time` from
its predictor x = 0 at t > 0 and `sin(x)/x` gave NaN: R706, or 420,018 steps for the MSL's
CompareSincExpSine (20 s; now 140 steps)."""

from __future__ import annotations

import numpy as np

import pymodelica_lite as pml

SINC = """
model Sinc
  parameter Real f = 2;
  Real x = 2*3.141592653589793*f*time;
  Real y = if noEvent(time < 1e-16) then 1 else sin(x)/x;
  Real s = if time < 0.5 then 0 else 1 "an event at 0.5";
end Sinc;
"""


def test_a_model_without_states_is_its_functions_of_time():
    m = pml.compile("Sinc", source=SINC)
    assert m.states == ()
    res = m.simulate(stop_time=1, intervals=2000)
    t = res["time"]
    x = 4 * np.pi * t
    expected = np.where(t < 1e-16, 1.0, np.sin(x) / np.where(x == 0, 1, x))
    np.testing.assert_allclose(res["y"], expected, rtol=1e-12, atol=1e-14)
    before, after = t < 0.5 - 1e-12, t > 0.5 + 1e-12
    assert np.all(res["s"][before] == 0) and np.all(res["s"][after] == 1)
    assert res.stats.events == 1
    assert res.stats.steps < 50 * (res.stats.events + 1)  # time only: a few steps per window
