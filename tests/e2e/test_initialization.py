"""Initialization (issue 9, section 2): start values given by parameter expressions are
used as guesses and as fixed values, explicit equations are solved in BLT order before
Newton, and a solve that ends far from its guesses warns (R714)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from e2e_models import compile_model

import pymodelica_lite as pml
from pymodelica_lite.errors import SimulationError, SimulationWarning

L, G = 1.0, 9.81


def _run(name: str, **kw):
    """(result, the warnings of the run)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = compile_model(name).simulate(**kw)
    return res, [w.message for w in caught]


def _codes(caught) -> list[str]:
    return [getattr(w, "code", None) for w in caught]


def test_parameterised_start_pendulum_initialises_on_the_lower_branch():
    """x(start = L*sin(theta0), fixed = true), y(start = -L*cos(theta0)): before, y's
    guess was 0 and Newton failed (R704, residual -0.99)."""
    res, caught = _run("ParamStartPendulum", stop_time=2.0, intervals=400)
    th = 0.1
    assert res["x"][0] == pytest.approx(L * math.sin(th), abs=1e-12)
    assert res["y"][0] == pytest.approx(-L * math.cos(th), abs=1e-9)
    assert "R714" not in _codes(caught)


def test_parameterised_start_pendulum_matches_the_small_angle_solution():
    """theta = theta0 cos(w t), w = sqrt(g/L); at theta0 = 0.1 the period is longer by
    theta0^2/16 (0.06 %): over 2 s the phase error is < 2e-3 rad, so x = L sin(theta)
    agrees to 1e-3 (about 1 % of the amplitude)."""
    res, _ = _run("ParamStartPendulum", stop_time=2.0, intervals=400)
    t = res.time
    w = math.sqrt(G / L)
    x_small = L * np.sin(0.1 * np.cos(w * t))
    assert np.max(np.abs(res["x"] - x_small)) < 1e-3


def test_parameterised_start_pendulum_conserves_energy():
    res, _ = _run("ParamStartPendulum", stop_time=2.0, intervals=400)
    e = 0.5 * (res["vx"] ** 2 + res["vy"] ** 2) + G * res["y"]
    assert np.max(np.abs(e - (-G * L * math.cos(0.1)))) < 1e-3
    assert np.max(np.abs(res["x"] ** 2 + res["y"] ** 2 - L ** 2)) < 1e-6


def test_start_expressions_follow_the_run_parameters():
    """theta0 = 3.0 for this run: the guess of y is -L*cos(3.0) = +0.99 (the upper
    branch), evaluated at the run's parameter values, not the compiled ones (0.1)."""
    res, caught = _run("ParamStartPendulum", stop_time=0.1, parameters={"theta0": 3.0})
    assert res["x"][0] == pytest.approx(L * math.sin(3.0), abs=1e-12)
    assert res["y"][0] == pytest.approx(-L * math.cos(3.0), abs=1e-9)
    assert "R714" not in _codes(caught)


def test_explicit_equations_are_solved_in_blt_order():
    """u = 1 - time; y = sqrt(u), no states: Newton from zero guesses took sqrt'(0)
    (R704 'u = 1 - time' cannot be satisfied, residual -1); in BLT order u = 1, y = 1."""
    res, _ = _run("SqrtOfTime", stop_time=0.9, intervals=9)
    assert (res["u"][0], res["y"][0]) == (1.0, 1.0)
    # then integrated (IDAS, tolerance 1e-6)
    assert res["y"] == pytest.approx(np.sqrt(1 - res.time), abs=1e-6)


def test_a_solve_far_from_the_guess_warns_naming_the_variable():
    """theta0 = 2.5 rad (y = +0.80 meant), y(start = -0.5): Newton goes to the nearer
    branch y = -0.80; the warning names y, its guess and where it ended."""
    res, caught = _run("BranchPendulum", stop_time=0.1)
    assert res["y"][0] == pytest.approx(-math.sqrt(1 - math.sin(2.5) ** 2), abs=1e-9)
    far = [w for w in caught if isinstance(w, SimulationWarning) and w.code == "R714"]
    assert len(far) == 1
    assert str(far[0]) == (
        "initialization converged far from the start values (guesses): y from -0.5 to "
        "-0.8011; this may be another solution than the one meant (give start values "
        "closer to it)")


def test_a_structurally_singular_initial_system_names_the_equation():
    """y = y + 1 cancels: the Newton set-up raised a raw CasADi error (internal error)."""
    with pytest.raises(SimulationError) as info:
        compile_model("CancellingEquation").simulate()
    e = info.value
    assert e.code == "R704"
    assert e.message == ("initialization failed: the initial system is singular; the "
                         "equation 'y = y + 1' determines no unknown")
    assert e.span is not None and e.span.line == 4


def test_a_literal_start_under_overridden_parameters_warns_only_on_another_branch():
    """theta0 = 0.3 for this run: y = -cos(0.3) = -0.955 is the branch meant, 48 % away
    from the literal y(start = -0.5) written for theta0 = 2.5; that is not 'far' (it
    warned before: a false alarm on every parameter study). Without the override the
    rule is the full one (test_a_solve_far_from_the_guess_warns_naming_the_variable)."""
    res, caught = _run("BranchPendulum", stop_time=0.1, parameters={"theta0": 0.3})
    assert res["y"][0] == pytest.approx(-math.cos(0.3), abs=1e-9)
    assert "R714" not in _codes(caught)


def test_a_fixed_start_of_a_variable_that_is_no_state_fixes_its_state():
    """y(fixed = true) with y = x1^3 + x1 fixes the state x1 (= 0.5); the state left
    without a condition is x2, which starts from its start value. (Taken by name, the
    start value went to x1, which no condition names, and the initial system was
    singular, R704: the real MSL's GenerationOfFMUs pattern.)"""
    src = """
model FixedAlgebraic
  Real x1;
  Real x2(start = 3);
  Real y(start = 0.625, fixed = true);
equation
  y = x1^3 + x1;
  der(x1) = -x1;
  der(x2) = -x2;
end FixedAlgebraic;
"""
    with pytest.warns(UserWarning, match=r"x2 = 3\.0 \(start value\)"):
        r = pml.compile("FixedAlgebraic", source=src).simulate(stop_time=1.0, tolerance=1e-9)
    assert r["x1"][0] == pytest.approx(0.5, abs=1e-10)
    assert r["x1"][-1] == pytest.approx(0.5 * math.exp(-1.0), rel=1e-7)
    assert r["x2"][-1] == pytest.approx(3.0 * math.exp(-1.0), rel=1e-7)
