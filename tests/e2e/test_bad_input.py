"""Bad input gives a clear `PmlError` in the user's terms: an unbalanced model, a
structurally singular one, an over-determined initial system and a solver failure (finite
escape time). Through the CLI each is exit code 1 with the diagnostic and never a Python
traceback or an 'internal error'."""

from __future__ import annotations

import re

import pytest

import pymodelica_lite as pml
from pymodelica_lite import cli
from pymodelica_lite.backend.simulate import SimulationError

from e2e_models import model_file


def _error(name: str, **simulate) -> pml.PmlError:
    with pytest.raises(pml.PmlError) as info:
        pml.compile(name, file=model_file(name)).simulate(**simulate)
    return info.value


def _cli(name: str, capfd, *extra: str) -> str:
    """Run `pml simulate` in-process; returns everything it printed (fd level, so that
    output of the C++ solvers is included too)."""
    rc = cli.main(["simulate", name, "--file", str(model_file(name)), "--no-cache", *extra])
    out, err = capfd.readouterr()
    text = out + err
    assert rc == 1, text
    assert "Traceback" not in text and "internal error" not in text.lower(), text
    return text


# ---------------------------------------------------------------- unbalanced


def test_unbalanced_model_is_a_user_error(capfd):
    e = _error("Unbalanced")
    msg = e.render()
    assert "not balanced" in msg and "2 equations and 3 unknowns" in msg
    text = _cli("Unbalanced", capfd)
    assert "not balanced" in text and "Unbalanced.nmo" in text


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "BUG: F410 'the model 'Unbalanced' is not balanced: it has 2 equations and 3 unknowns' "
    "names no variable; 'outflow' (with der(level), the under-determined part of "
    "der(level) = inflow - outflow) is never mentioned"))
def test_unbalanced_model_names_the_undetermined_variable():
    assert "outflow" in _error("Unbalanced").render()


# ---------------------------------------------------------------- structurally singular


def test_structurally_singular_names_both_parts(capfd):
    e = _error("StructurallySingular")
    msg = e.render()
    assert "structurally singular" in msg
    assert "temperature" in msg  # nothing determines it
    assert "pressure" in msg  # determined twice
    assert "StructurallySingular.nmo:5" in msg or "StructurallySingular.nmo:6" in msg
    text = _cli("StructurallySingular", capfd)
    assert "temperature" in text and "pressure" in text


# ---------------------------------------------------------------- initial system


def test_overdetermined_initial_system_names_variable_and_equations(capfd):
    e = _error("OverdeterminedInit")
    msg = e.render()
    assert "initial" in msg
    assert "speed" in msg
    # both sources of the conflict, with their lines: the fixed start and the initial equation
    assert "OverdeterminedInit.nmo:2:" in msg and "OverdeterminedInit.nmo:6:" in msg
    text = _cli("OverdeterminedInit", capfd)
    assert "speed" in text


# ---------------------------------------------------------------- solver failure


def test_finite_escape_is_a_simulation_error_naming_the_variable(capfd):
    e = _error("FiniteEscape", stop_time=2)
    assert isinstance(e, SimulationError)
    assert "blowup" in e.variables
    assert "blowup" in e.render()
    text = _cli("FiniteEscape", capfd, "--stop-time", "2")
    assert "blowup" in text


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "BUG: blowup = 1/(1 - t) escapes at t = 1, but SimulationError.time is 0.0 and the "
    "message says 'the integrator failed near t = 0' (the start of the integration window, "
    "here the whole run; IDAS's own 'At t = 0.499999' is in scaled window time)"))
def test_finite_escape_reports_the_failure_time():
    e = _error("FiniteEscape", stop_time=2)
    assert 0.99 <= e.time <= 1.0 + 1e-9
    times = [float(x) for x in re.findall(r"t = ([0-9.eE+-]+)", e.render())]
    assert times and all(abs(t - 1.0) < 0.01 for t in times)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "BUG: the R706 message gives no step size (the issue asks for time, step size and "
    "variables)"))
def test_finite_escape_reports_the_step_size():
    assert "step" in _error("FiniteEscape", stop_time=2).render().lower()


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "BUG: the R706 message is the bare CasADi text '.../casadi/interfaces/sundials/"
    "idas_interface.cpp:620: IDASolve returned \"IDA_REP_RES_ERR\". Consult IDAS "
    "documentation.', and ~50 lines 'CasADi - ... WARNING(\"idas500:daeF failed: Inf "
    "detected ...\")' plus 'At t = 0.499999, repeated recoverable residual errors.' are "
    "printed on stdout/stderr before it"))
def test_finite_escape_message_is_in_user_terms(capfd):
    text = _cli("FiniteEscape", capfd, "--stop-time", "2")
    assert ".cpp" not in text
    assert "IDAS documentation" not in text
    assert "CasADi - " not in text
