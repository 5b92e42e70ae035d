"""Bad input gives a clear `PmlError` in the user's terms: an unbalanced model, a
structurally singular one, an over-determined initial system and a solver failure (finite
escape time). Through the CLI each is exit code 1 with the diagnostic and never a Python
traceback or an 'internal error'."""

from __future__ import annotations

import os
import re
import sys
import tempfile

import pytest
from e2e_models import model_file

import pymodelica_lite as pml
from pymodelica_lite import cli
from pymodelica_lite.errors import SimulationError

_errors: dict[tuple, pml.PmlError] = {}
_cli_runs: dict[tuple[str, ...], tuple[int, str]] = {}


def _error(name: str, **simulate) -> pml.PmlError:
    """The error of compiling and simulating `name` (each run is made once per session)."""
    key = (name, *sorted(simulate.items()))
    if key not in _errors:
        with pytest.raises(pml.PmlError) as info:
            pml.compile(name, file=model_file(name)).simulate(**simulate)
        _errors[key] = info.value
    return _errors[key]


def _cli(name: str, *extra: str) -> str:
    """`pml simulate` run in-process (once per argument list); returns everything it
    printed, captured at the file-descriptor level so that the output of the C++ solvers
    is included too. It must end with exit code 1, no traceback, no 'internal error'."""
    args = ("simulate", name, "--file", str(model_file(name)), "--no-cache", *extra)
    if args not in _cli_runs:
        sys.stdout.flush()
        sys.stderr.flush()
        saved_fds, saved_files = (os.dup(1), os.dup(2)), (sys.stdout, sys.stderr)
        with tempfile.TemporaryFile() as f:
            text = open(os.dup(f.fileno()), "w", encoding="utf-8")  # same file offset as f
            os.dup2(f.fileno(), 1)
            os.dup2(f.fileno(), 2)
            sys.stdout = sys.stderr = text
            try:
                rc = cli.main(list(args))
            finally:
                text.flush()
                sys.stdout, sys.stderr = saved_files
                for fd, saved in zip((1, 2), saved_fds):
                    os.dup2(saved, fd)
                    os.close(saved)
                text.close()
            f.seek(0)
            _cli_runs[args] = rc, f.read().decode("utf-8", "replace")
    rc, text = _cli_runs[args]
    assert rc == 1, text[-3000:]
    assert "Traceback" not in text and "internal error" not in text.lower(), text[-3000:]
    return text


# ---------------------------------------------------------------- unbalanced


def test_unbalanced_model_is_a_user_error():
    e = _error("Unbalanced")
    msg = e.render()
    assert "not balanced" in msg and "2 equations and 3 unknowns" in msg
    text = _cli("Unbalanced")
    assert "not balanced" in text and "Unbalanced.nmo" in text


def test_unbalanced_model_names_the_undetermined_variable():
    """der(level) = inflow - outflow is the only equation for der(level) and outflow."""
    msg = _error("Unbalanced").render()
    assert "outflow" in msg
    assert "Unbalanced.nmo:6" in msg  # the equation that mentions it, with its line


# ---------------------------------------------------------------- structurally singular


def test_structurally_singular_names_both_parts():
    e = _error("StructurallySingular")
    msg = e.render()
    assert "structurally singular" in msg
    assert "temperature" in msg  # nothing determines it
    assert "pressure" in msg  # determined twice
    assert "StructurallySingular.nmo:5" in msg or "StructurallySingular.nmo:6" in msg
    text = _cli("StructurallySingular")
    assert "temperature" in text and "pressure" in text


def _text_outside_excerpts(msg: str) -> str:
    """The diagnostic without its source excerpts (' 6 |   ...' and caret lines)."""
    return "\n".join(ln for ln in msg.splitlines() if not re.match(r"^\s*\d*\s*\|", ln))


def test_structurally_singular_names_the_overdetermined_part():
    msg = _error("StructurallySingular").render()
    assert "pressure" in _text_outside_excerpts(msg)
    assert "StructurallySingular.nmo:5" in msg and "StructurallySingular.nmo:6" in msg
    assert "3.0" not in msg  # the user's equation, not a rewritten one


# ---------------------------------------------------------------- initial system


def test_overdetermined_initial_system_names_variable_and_equations():
    e = _error("OverdeterminedInit")
    msg = e.render()
    assert "initial" in msg
    assert "speed" in msg
    # both sources of the conflict, with their lines: the fixed start and the initial equation
    assert "OverdeterminedInit.nmo:2:" in msg and "OverdeterminedInit.nmo:6:" in msg
    text = _cli("OverdeterminedInit")
    assert "speed" in text


# ---------------------------------------------------------------- solver failure


@pytest.mark.slow
def test_finite_escape_is_a_simulation_error_naming_the_variable():
    e = _error("FiniteEscape", stop_time=2)
    assert isinstance(e, SimulationError)
    assert "blowup" in e.variables
    assert "blowup" in e.render()
    text = _cli("FiniteEscape", "--stop-time", "2")
    assert "blowup" in text


def test_finite_escape_reports_the_failure_time():
    """blowup = 1/(1 - t): the solver must give up just before t = 1, and say so."""
    e = _error("FiniteEscape", stop_time=2)
    assert 0.99 <= e.time <= 1.0 + 1e-9
    times = [float(x) for x in re.findall(r"t = ([0-9.eE+-]+)", e.render())]
    assert times and all(abs(t - 1.0) < 0.01 for t in times)


def test_finite_escape_reports_the_step_size():
    """The issue asks for the time, the step size and the variables involved."""
    assert "step" in _error("FiniteEscape", stop_time=2).render().lower()


@pytest.mark.slow
def test_finite_escape_message_is_in_user_terms():
    """No bare CasADi/SUNDIALS text (source paths, 'Consult ... documentation')."""
    text = _cli("FiniteEscape", "--stop-time", "2")
    assert ".cpp" not in text
    assert "documentation." not in text
    assert "CasADi - " not in text  # no solver warnings flooding the output either


def test_a_component_simulated_on_its_own_names_its_loose_connectors():
    """A component model with unconnected connectors is structurally singular (their
    flows are zero); the hint says so in the user's names."""
    import pymodelica_lite as pml

    with pytest.raises(pml.PmlError) as info:
        pml.compile("Modelica.Mechanics.Rotational.Components.Spring", parameters={"c": 1.0})
    d = info.value.diagnostics[0]
    assert d.code == "S501"
    assert "'flange_a', 'flange_b' are not connected" in d.hint


# ---------------------------------------------------------------- parameters without value

_NO_VALUE = """
model NoValue
  parameter Real k;
  parameter Real a(start = 2.5);
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*a*x;
end NoValue;
"""


def test_a_parameter_with_neither_binding_nor_start_is_an_error_naming_it():
    with pytest.raises(pml.PmlError) as info:
        pml.compile("NoValue", source=_NO_VALUE).simulate(stop_time=1.0)
    d = info.value.diagnostics[0]
    assert d.code == "R701" and "'k' has no value" in d.message
    assert d.span is not None and d.span.line == 3  # the declaration of k
    assert "--override k=" in (d.hint or "")


def test_a_parameter_with_only_a_start_value_takes_it_with_a_warning():
    with pytest.warns(UserWarning, match="'a' has no value; using its start value 2.5"):
        model = pml.compile("NoValue", source=_NO_VALUE, parameters={"k": 0.4})
        res = model.simulate(stop_time=1.0, tolerance=1e-9)
    # x' = -k a x with k a = 1: x(1) = exp(-1)
    assert abs(res["x"][-1] - 0.36787944117144233) < 1e-6


# ---------------------------------------------------------------- found by the fuzzer

@pytest.mark.parametrize("src, code, line", [
    # a component whose size depends on itself (RecursionError before)
    ("model T\n  Real d[d];\nequation\n  d = {time};\nend T;\n", "I308", 2),
    # a function output with a size that is not a non-negative Integer (AssertionError)
    ("package P\n  function f\n    input Real x;\n    output Real v[(-1e300)];\n"
     "  algorithm\n    v := {x};\n  end f;\n  model T\n    Real y[1] = f(time);\n"
     "  end T;\nend P;\n", "F404", 4),
    # a String where a number is expected in a parameter's binding (ValueError)
    ("model T\n  parameter Real J = \"Motor inertia\";\n  Real x(start = 0, fixed = true);\n"
     "equation\n  der(x) = J;\nend T;\n", "F405", 2),
])
def test_mutants_that_raised_internal_errors(src, code, line):
    name = "P.T" if src.startswith("package") else "T"
    with pytest.raises(pml.PmlError) as info:
        pml.compile(name, source=src).simulate(stop_time=0.1)
    d = info.value.diagnostics[0]
    assert d.code == code and d.span.line == line


MISSING_INNER = """
package MI
  model World "the shared world"
    parameter Real g = 9.81;
    annotation(missingInnerMessage = "No 'world' here: put 'inner MI.World world' at the top");
  end World;
  model Plain
    parameter Real k = 1;
  end Plain;
  model Body
    outer World world;
    outer Plain plain;
    Real v(start = 0, fixed = true);
  equation
    der(v) = -world.g * plain.k;
  end Body;
  model Top
    Body body;
  end Top;
end MI;
"""


def test_a_missing_inner_says_the_classs_missing_inner_message():
    """spec 5.4: the class of the outer component says what to do where no inner is
    declared (PlanarMechanics.PlanarWorld, NavalArchitecture's Environment do); without
    that annotation the generic hint names the declaration to add."""
    with pytest.raises(pml.PmlError) as info:
        pml.compile("MI.Top", source=MISSING_INNER)
    d = info.value.diagnostic
    assert (d.code, d.hint) == ("I314", "No 'world' here: put 'inner MI.World world' at the top")
    src = "\n".join(ln for ln in MISSING_INNER.splitlines() if "missingInnerMessage" not in ln)
    src = src.replace("model Top\n    Body body;", "model Top\n    inner World world;\n    Body body;")
    with pytest.raises(pml.PmlError) as info:
        pml.compile("MI.Top", source=src)
    d = info.value.diagnostic
    assert d.code == "I314" and "'body.plain'" in d.message
    assert d.hint == ("declare 'inner Plain plain' in a model that contains this one "
                      "(usually the top-level model)")
