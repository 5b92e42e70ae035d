"""No silent wrong results (issue 9, section 4): values that are not finite stop the run
naming the variable, its equation and the time (R710); diverging solutions stop (R711);
a when-condition still true after its reinit is reported (R712); min/max are checked
(R713); what CasADi and SUNDIALS print is captured, counted and shown with -v."""

from __future__ import annotations

import math
import time
import warnings

import pytest
from e2e_models import compile_model, model_file
from test_bad_input import _cli

from pymodelica_lite import cli
from pymodelica_lite.errors import SimulationError, SimulationWarning

G, E = 9.81, 0.8


def _error(name: str, **kw) -> SimulationError:
    with pytest.raises(SimulationError) as info:
        compile_model(name).simulate(**kw)
    return info.value


def _warnings(name: str, **kw):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = compile_model(name).simulate(**kw)
    return res, [w.message for w in caught if isinstance(w.message, SimulationWarning)]


# ---------------------------------------------------------------- not finite (R710)


def test_nan_at_initialization_names_variable_equation_and_time():
    e = _error("SqrtOfNegative")
    assert e.code == "R710"
    assert e.message == ("y = nan (not a number) at t = 0 at initialization: computed by "
                         "the equation 'y = sqrt(-1.0)'")
    assert (e.span.line, e.span.col) == (3, 12)
    assert e.variables == ("y",) and e.time == 0.0


def test_nan_during_integration_names_the_first_output_point():
    """x = 1 - t; y = sqrt(x) is nan from t = 1 on (x(1) is -2e-16 after rounding), an
    output point (500 intervals over 2 s); before, the run ended with exit 0 and y = nan."""
    e = _error("SqrtOfState", stop_time=2.0)
    assert e.code == "R710"
    assert e.message == ("y = nan (not a number) at t = 1 during the integration: "
                         "computed by the equation 'y = sqrt(x)'")
    assert e.span.line == 6 and e.time == pytest.approx(1.0)


def test_nan_where_the_integrator_stops_names_the_equation():
    """u = 1 - time, y = sqrt(u) without states: IDAS fails at t = 1."""
    e = _error("SqrtOfTime", stop_time=2.0)
    assert e.code == "R710" and e.variables == ("y",)
    assert "computed by the equation 'y = sqrt(u)'" in e.message
    assert e.time == pytest.approx(1.0, abs=1e-6)


def test_division_by_zero_at_an_output_point_is_infinite():
    """der(x) = 1/(time - 0.5) with t = 0.5 an output point: der(x) = inf there (seen at
    the output point, or where the integrator stopped, as the windows fall)."""
    e = _error("DivisionByZero")
    assert e.code == "R710" and e.time == 0.5
    assert e.message.startswith("der(x) = inf (infinite) at t = 0.5 ")
    assert e.message.endswith(": computed by the equation 'der(x) = 1 / (time - 0.5)'")


def test_division_by_zero_names_its_equation():
    """der(x) = 1/(time - 0.5), 0.5 between output points: 'too many steps' before,
    without an equation; now the largest value where it stopped, with its equation."""
    e = _error("DivisionByZero", stop_time=3.0)
    assert e.code == "R706"
    assert e.time == pytest.approx(0.5, abs=1e-6)
    assert "from the equation 'der(x) = 1 / (time - 0.5)'" in e.message
    assert e.span.line == 4


# ---------------------------------------------------------------- divergence (R711)


def test_exponential_growth_stops_at_the_divergence_bound():
    """x = exp(5000 t): der(x) = 5000 x passes 1e15 at ln(2e11)/5000 = 5.24 ms, so the
    first output point beyond it is 6 ms (intervals of 2 ms)."""
    t0 = time.perf_counter()
    e = _error("FastGrowth")
    assert time.perf_counter() - t0 < 10
    assert e.code == "R711" and e.time == pytest.approx(0.006)
    assert e.variables[0] == "der(x)"
    assert e.message.startswith("the solution diverges at t = 0.006: der(x) = ")


def test_finite_escape_stops_at_the_escape_time_naming_the_equation():
    """x' = exp(x), x(0) = 0: x = -ln(1 - t) escapes at t = 1."""
    t0 = time.perf_counter()
    e = _error("ExpEscape", stop_time=3.0)
    assert time.perf_counter() - t0 < 20
    assert e.code in ("R706", "R711") and e.time == pytest.approx(1.0, abs=1e-3)
    assert "x" in e.variables
    assert "der(x) = exp(x)" in e.message


# ---------------------------------------------------------------- chattering (R712)

# the ball dropped from 1 m: first impact at sqrt(2/g), then bounces of 2 e^k v0 / g
T_ZENO = math.sqrt(2 / G) + 2 * E * math.sqrt(2 * G) / G / (1 - E)


def test_a_ball_at_rest_is_reported_at_the_accumulation_time():
    res, caught = _warnings("BallAtRest", stop_time=5.0)
    chat = [w for w in caught if w.code == "R712"]
    assert len(chat) == 1
    t = float(str(chat[0]).split("reinit at t = ")[1].split(":")[0])
    assert t == pytest.approx(T_ZENO, abs=0.01)
    assert "BallAtRest.nmo:8:3" in str(chat[0])
    assert res.final("h") < -1  # by the Modelica semantics it falls through, warned


def test_stop_on_chattering_ends_the_run_there():
    res, _ = _warnings("BallAtRest", stop_time=5.0, stop_on_chattering=True)
    assert res.time[-1] == pytest.approx(T_ZENO, abs=0.01)
    assert res["h"].min() > -1e-6  # never through the floor


def test_a_ball_on_the_floor_finishes():
    """h = 0, v = 0 at t = 0: the event at t = 0 repeated for ever before."""
    t0 = time.perf_counter()
    res, caught = _warnings("BallOnFloor", stop_time=0.2, stop_on_chattering=True)
    assert time.perf_counter() - t0 < 10
    assert [w.code for w in caught] == ["R712"]
    assert res.time[-1] == 0.0


def test_a_condition_that_stays_true_by_design_is_not_chattering():
    """when time > 0.5 then reinit(x, 1): true after its reinit, not caused by x."""
    res, caught = _warnings("TimedReinit")
    assert not caught
    assert res.final("x") == pytest.approx(math.exp(-0.5), rel=1e-4)


# ---------------------------------------------------------------- min/max (R713)


def test_min_attribute_is_checked_at_output_points():
    res, caught = _warnings("BelowMin")
    assert [str(w) for w in caught] == [
        "y = 1 at t = 0 is outside its attribute min = 2 (first of 501 output points)"]
    assert caught[0].code == "R713"


# ---------------------------------------------------------------- solver output


def test_solver_messages_are_captured_and_counted(capfd):
    e = _error("NoRoot")
    out, err = capfd.readouterr()
    assert "CasADi" not in out + err
    assert e.code == "R704" and len(e.solver_output) > 100
    assert any("NaN detected" in line for line in e.solver_output)
    assert e.diagnostic.notes[-1].message == (
        f"the numerical solvers printed {len(e.solver_output):,} lines of messages "
        f"(`pml simulate -v` shows them; in Python: the error's solver_output)")


def test_cli_shows_the_solver_messages_only_with_verbose():
    quiet = _cli("NoRoot")
    assert "error[R704]" in quiet and "CasADi" not in quiet
    assert "the numerical solvers printed" in quiet
    loud = _cli("NoRoot", "-v")
    assert "what the numerical solvers printed" in loud and "NaN detected" in loud


def test_cli_prints_the_code_of_a_warning(capsys):
    rc = cli.main(["simulate", "BelowMin", "--file", str(model_file("BelowMin")),
                   "--no-cache", "-q"])
    assert rc == 0
    assert "warning[R713]: y = 1 at t = 0 is outside its attribute min = 2" in \
        capsys.readouterr().err
