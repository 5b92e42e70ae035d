"""assert (error and warning level), terminate and their times, against the analytic
solution x = exp(-t) (x = 1/2 at t = ln 2)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.errors import SimulationError

HALF = math.log(2.0)

TEMPLATE = """
model Decay
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
  {extra}
end Decay;
"""


def _model(extra: str) -> pml.Model:
    return pml.compile("Decay", source=TEMPLATE.format(extra=extra))


def test_error_assert_stops_the_run_at_the_first_violation():
    m = _model('assert(x > 0.5, "x fell below one half");')
    with pytest.raises(SimulationError) as info:
        m.simulate(stop_time=2, intervals=10, tolerance=1e-8)
    err = info.value
    assert err.code == "R708" and "x fell below one half" in err.message
    # checked at the output points (every 0.2 s here), then located between them
    assert err.time == pytest.approx(HALF, abs=1e-6)
    assert err.span is not None and err.span.line == 6


def test_an_assert_that_holds_changes_nothing():
    res = _model('assert(x > 0.1, "never");').simulate(stop_time=2, intervals=10,
                                                           tolerance=1e-8)
    np.testing.assert_allclose(res["x"], np.exp(-res.time), rtol=1e-6)


def test_warning_assert_warns_once_and_the_run_completes():
    m = _model('assert(x > 0.5, "x is low", AssertionLevel.warning);')
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = m.simulate(stop_time=2, intervals=20, tolerance=1e-8)
    msgs = [str(w.message) for w in caught if "assertion" in str(w.message)]
    assert len(msgs) == 1 and "x is low" in msgs[0]
    assert res.time[-1] == pytest.approx(2.0)
    t_warn = float(msgs[0].split("t = ")[1].split(":")[0])
    assert HALF < t_warn <= HALF + 0.1 + 1e-9  # the first output point after the violation


def test_terminate_in_a_when_ends_the_run_at_the_event():
    m = _model('when x < 0.5 then terminate("reached one half"); end when;')
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = m.simulate(stop_time=2, intervals=20, tolerance=1e-9)
    assert any("reached one half" in str(w.message) for w in caught)
    assert res.time[-1] == pytest.approx(HALF, abs=1e-6)
    assert res["x"][-1] == pytest.approx(0.5, abs=1e-6)
    np.testing.assert_allclose(res["x"], np.exp(-res.time), rtol=1e-6)


TERMINAL = """
model Final
  Real x(start = 1, fixed = true);
  discrete Real xEnd(start = 0, fixed = true);
  Real atEnd;
equation
  der(x) = -x;
  atEnd = if terminal() then 1 else 0;
  when terminal() then
    xEnd = x;
  end when;
  {extra}
end Final;
"""


@pytest.mark.parametrize("extra,t_end", [("", 2.0),
                                         ('when x < 0.5 then terminate("half"); end when;',
                                          HALF)])
def test_terminal_is_true_once_at_the_end_of_the_run(extra, t_end):
    m = pml.compile("Final", source=TERMINAL.format(extra=extra))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # terminate's own warning
        res = m.simulate(stop_time=2, intervals=20, tolerance=1e-9)
    # the end is recorded twice: before and after terminal() becomes true
    assert res.time[-1] == res.time[-2] == pytest.approx(t_end, abs=1e-6)
    np.testing.assert_array_equal(res["atEnd"][:-1], 0.0)
    assert res["atEnd"][-1] == 1.0
    np.testing.assert_array_equal(res["xEnd"][:-1], 0.0)
    assert res["xEnd"][-1] == pytest.approx(math.exp(-t_end), rel=1e-6)


def test_a_model_without_terminal_ends_with_one_point():
    res = _model("").simulate(stop_time=1, intervals=10)
    assert len(res.time) == 11 and res.time[-1] > res.time[-2]


def test_relations_are_settled_after_terminal_acts():
    """After `when terminal()` re-initializes a state, the relations that depend on it are
    re-evaluated at the recorded end point (an event iteration, as at any event)."""
    src = """
    model M
      Real x(start = 1, fixed = true);
      Real y;
    equation
      der(x) = -x;
      y = if x > 2 then 1 else 0;
      when terminal() then
        reinit(x, 5);
      end when;
    end M;
    """
    res = pml.compile("M", source=src).simulate(stop_time=1, intervals=2)
    assert res.time[-1] == res.time[-2] == 1.0
    assert (res["x"][-2], res["x"][-1]) == (pytest.approx(math.exp(-1), rel=1e-5), 5.0)
    assert (res["y"][-2], res["y"][-1]) == (0.0, 1.0)


def test_an_assert_in_a_model_algorithm_section_is_checked_where_it_stands():
    """spec 11.1.2: assert in an algorithm section of a model (it was S509). The assert is
    reached only after t = 0.2 and fails where y = 2 exp(-t) drops below 1.5."""
    src = """
    model AA
      Real x(start = 1, fixed = true);
      Real y;
    algorithm
      y := 2*x;
      if time > 0.2 then
        assert(y > 1.5, "y dropped below 1.5");
      end if;
    equation
      der(x) = -x;
    end AA;
    """
    with pytest.raises(SimulationError) as info:
        pml.compile("AA", source=src).simulate(stop_time=1.0)
    e = info.value
    assert e.code == "R708" and "y dropped below 1.5" in e.diagnostics[0].message
    assert abs(e.time - math.log(4 / 3)) < 1e-5
    assert e.diagnostics[0].span.line == 8
