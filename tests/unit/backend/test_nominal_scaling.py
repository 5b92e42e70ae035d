"""Error control scaled by `nominal` (spec 4.9.3): the integrators work on x / nominal, so
that the absolute tolerance of a state is abstol * |nominal| (what Dymola and OpenModelica
do). Checked against the closed form of a small-amplitude oscillator, through CVODES and
IDAS, and the nominal values the DAE takes from parameters, aliases and defaults."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import pymodelica_lite as pml
from pymodelica_lite.backend import run
from pymodelica_lite.backend.simulate import SimOptions


def _oscillator(nominals: bool) -> str:
    """x'' = -w^2 x with x(0) = A = 1e-6, x'(0) = 0: x = A cos(w t)."""
    nx = ", nominal = A" if nominals else ""
    nv = ", nominal = A*w" if nominals else ""
    return f"""model Small
  parameter Real A = 1e-6;
  parameter Real w = 10;
  Real x(start = A, fixed = true{nx});
  Real v(start = 0, fixed = true{nv});
equation
  der(x) = v;
  der(v) = -w^2*x;
end Small;"""


def _errors(nominals: bool) -> tuple[float, float]:
    """Max |x - A cos(w t)| / A over 10 s at tolerance 1e-6, by CVODES and by IDAS."""
    model = pml.compile("Small", source=_oscillator(nominals))
    v = model.compiled.default
    assert v.solver == "cvodes"
    cv = model.simulate(stop_time=10, intervals=500, tolerance=1e-6)
    idas = dataclasses.replace(v, explicit_w=None, solver="idas")
    ida = run.simulate(dataclasses.replace(model.compiled, default=idas),
                       SimOptions(stop_time=10, intervals=500, tolerance=1e-6))
    assert ida.stats.solver == "idas"
    return tuple(float(np.max(np.abs(r["x"] - 1e-6*np.cos(10*r.time))))/1e-6
                 for r in (cv, ida))


def test_nominal_scales_the_absolute_tolerance():
    # without nominals abstol = 1e-7 is a tenth of the amplitude: the solution is
    # only roughly right (measured: 290 % by CVODES, 2.5 % by IDAS); with them it is
    # accurate to the relative tolerance's order (measured 2e-4 by both)
    scaled = _errors(True)
    assert max(scaled) < 2e-3, scaled
    plain = _errors(False)
    assert min(plain) > 5*max(scaled), (plain, scaled)


def test_nominal_values_of_the_states():
    model = pml.compile("Small", source=_oscillator(True))
    d = model.compiled.default.dae
    assert dict(zip(d.x, d.x_nominal)) == pytest.approx({"x": 1e-6, "v": 1e-5})
    assert model.compiled.default.x_scale is not None


def test_states_without_nominal_are_not_scaled():
    model = pml.compile("Small", source=_oscillator(False))
    assert model.compiled.default.dae.x_nominal == (1.0, 1.0)
    assert model.compiled.default.x_scale is None


def test_nominal_of_an_eliminated_alias_and_a_bad_nominal():
    src = """model M
  Real a(nominal = -1e-3);
  Real b(start = 1, fixed = true);
  Real c(start = 1, fixed = true, nominal = 0);
equation
  a = b;
  der(b) = -b;
  der(c) = -c;
end M;"""
    d = pml.compile("M", source=src).compiled.default.dae
    # the state b takes its alias a's nominal (a magnitude: the sign does not count);
    # a zero nominal is not a scale: the default 1
    assert dict(zip(d.x, d.x_nominal)) == pytest.approx({"b": 1e-3, "c": 1.0})
