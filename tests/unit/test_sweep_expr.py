"""The output expressions of a sweep (`sweep_expr`) against closed forms on hand-made
results: x(t) = t on [0, 10] (mean over [a, b] is (a + b)/2, the integral (b² - a²)/2),
a step with the event time twice, and the errors with their columns."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pymodelica_lite.backend.results import SimResult
from pymodelica_lite.errors import SweepError
from pymodelica_lite.sweep_expr import parse_expression


def _ramp() -> SimResult:
    t = np.linspace(0.0, 10.0, 101)
    return SimResult("Ramp", t, ["x", "y"], np.vstack([t, np.sin(t)]),
                     parameters={"k": 2.0, "p.q[2]": 0.5})


def _step() -> SimResult:
    # a step from 0 to 1 at t = 1: the event time appears twice (left, right limit)
    t = np.array([0.0, 0.5, 1.0, 1.0, 1.5, 2.0])
    return SimResult("Step", t, ["u"], np.array([[0.0, 0.0, 0.0, 1.0, 1.0, 1.0]]))


@pytest.mark.parametrize("text,expected", [
    ("final(x)", 10.0),
    ("x", 10.0),  # a trajectory left as it is: its final value
    ("initial(x) + 1", 1.0),
    ("at(x, 2.25)", 2.25),  # between samples: interpolated
    ("mean(x)", 5.0),
    ("mean(x, stop - 5, stop)", 7.5),
    ("mean(x, 2.25, 7.75)", 5.0),  # window ends between samples
    ("integral(x, 0, 4)", 8.0),
    ("integral(x)", 50.0),
    ("max(x, 1, 3.5)", 3.5),
    ("min(x, 1.05, 3)", 1.05),
    ("rms(x)", math.sqrt(100 / 3)),  # trapezoid of t² on a 0.1 grid: 1e-3 off, see tol
    ("std(x)", math.sqrt(100 / 12)),
    ("k * final(x) ^ 2 / 4", 50.0),
    ("-2 ** 2", -4.0),  # unary minus binds looser than the power
    ("2 ^ 3 ^ 2", 512.0),  # the power is right-associative
    ("p.q[2] * 4", 2.0),
    ("max(abs(y))", float(np.max(np.abs(np.sin(np.linspace(0, 10, 101)))))),
    ("sqrt(mean(x * x))", math.sqrt(100 / 3)),
    ("final(x) - stop + start", 0.0),
    ("mean(time)", 5.0),
    ("1.5e1 + .5", 15.5),
])
def test_values_against_closed_forms(text, expected):
    value = parse_expression("o", text).evaluate(_ramp())
    # the trapezoidal rule is exact for linear integrands; rms/std integrate t² on a 0.1
    # grid: the error is h²/6 of the mean of t², i.e. below 2e-3 relative
    assert value == pytest.approx(expected, rel=2e-3 if "rms" in text or "std" in text
                                  or "x * x" in text else 1e-12)


def test_event_limits():
    r = _step()
    assert parse_expression("o", "at(u, 1)").evaluate(r) == 1.0  # the right limit
    assert parse_expression("o", "mean(u, 0, 2)").evaluate(r) == pytest.approx(0.5)
    assert parse_expression("o", "max(u, 0, 1)").evaluate(r) == 0.0  # left limit at the end
    assert parse_expression("o", "integral(u, 1, 2)").evaluate(r) == pytest.approx(1.0)


def test_names_lists_variables_not_constants():
    e = parse_expression("o", "mean(x, stop - 5, stop) * k + pi + y")
    assert e.names() == ("x", "k", "y")


@pytest.mark.parametrize("text,column,words", [
    ("mean(x,", 8, "expected a number, a name or '('"),
    ("maen(x)", 1, "unknown function 'maen'"),
    ("final(x, 2)", 1, "final() takes 1 argument(s), got 2"),
    ("x + * 2", 5, "expected a number"),
    ("x $ 2", 3, "unexpected character '$'"),
    ("", 1, "the expression is empty"),
    ("(x", 3, "expected ')'"),
    ("x y", 3, "unexpected 'y' after a complete expression"),
    ("x[a]", 2, "a subscript is whole numbers"),
])
def test_syntax_errors_name_the_column(text, column, words):
    with pytest.raises(SweepError) as e:
        parse_expression("v", text)
    assert e.value.code == "R731"
    assert f"output 'v': {words}" in e.value.message
    assert f"(column {column})" in e.value.message


def test_unknown_name_suggests():
    e = parse_expression("v", "final(velocity)")
    with pytest.raises(SweepError) as err:
        e.check({"velocity_m_s", "thrust_N"})
    assert "no variable or parameter 'velocity'" in err.value.message
    assert "velocity_m_s" in err.value.hint


def test_hint_of_an_unknown_function():
    with pytest.raises(SweepError) as err:
        parse_expression("v", "avg(x)")
    assert err.value.hint.startswith("the functions are:")


def test_window_outside_the_run_fails_the_evaluation():
    e = parse_expression("late", "mean(x, 5, 20)")
    with pytest.raises(ValueError, match=r"output 'late': the window \[5, 20\]"):
        e.evaluate(_ramp())
    with pytest.raises(ValueError, match="at\\(\\): the time 11 is outside"):
        parse_expression("o", "at(x, 11)").evaluate(_ramp())
    with pytest.raises(ValueError, match="a time must be a number"):
        parse_expression("o", "mean(x, x, 2)").evaluate(_ramp())


def test_no_python_is_evaluated():
    # names with Python meaning are only names: unknown to the model, never run
    for text in ("__import__('os')", "x.__class__", "exec(x)"):
        with pytest.raises(SweepError):
            parse_expression("o", text).check({"x"})
