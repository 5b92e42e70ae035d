"""Examples of the real MSL 4.1.0 that the front-end fixes of issue 12 unblock, checked
against the physics they model. The MSL is `../shared/msl-4.1.0` next to the checkout, or
`$PML_MSL`; without it these tests skip."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

import pymodelica_lite as pml

ROOT = Path(__file__).resolve().parents[2]
MSL = Path(os.environ.get("PML_MSL", ROOT.parent / "shared" / "msl-4.1.0"))

pytestmark = [
    pytest.mark.skipif(not (MSL / "Modelica" / "package.mo").is_file(),
                       reason=f"the real MSL 4.1.0 is not at {MSL} (set PML_MSL)"),
    pytest.mark.slow,
]


def _simulate(name: str, source: str | None = None, **kwargs):
    return pml.compile(name, [MSL], source=source).simulate(**kwargs)


def test_demo_power_supply_switches_between_its_three_regimes():
    """DCPowerSupply (fixed = false parameters of an initial algorithm decide its
    if-equation): constant voltage V0 - Rcv*(-i), then constant power P0, then constant
    current I0 - Gcc*v, as the load conductance rises from 1e-3 to 1e3 S."""
    res = _simulate("Modelica.Electrical.Analog.Examples.DemoPowerSupply")
    v, i = res["dcPowerSupply.v"], res["dcPowerSupply.i"]
    v0, i0, p0 = 60.0, 50.0, 1200.0
    rcv = gcc = 1e-3
    cv = (-i) <= res["dcPowerSupply.iLim"]
    cc = v <= res["dcPowerSupply.vLim"]
    # the limits of the constant-power regime, from the initial algorithm's formulas
    np.testing.assert_allclose(res["dcPowerSupply.vLim"][0],
                               (i0 - np.sqrt(i0**2 - 4 * gcc * p0)) / (2 * gcc), rtol=1e-12)
    np.testing.assert_allclose(res["dcPowerSupply.iLim"][0],
                               (v0 - np.sqrt(v0**2 - 4 * rcv * p0)) / (2 * rcv), rtol=1e-12)
    np.testing.assert_allclose(v[cv], v0 - rcv * (-i[cv]), rtol=1e-5)
    cp = ~cv & ~cc
    assert cp.sum() > 10 and cc.sum() > 10 and cv.sum() > 10
    np.testing.assert_allclose(v[cp] * -i[cp], p0, rtol=1e-5)
    np.testing.assert_allclose(-i[~cv & cc], i0 - gcc * v[~cv & cc], rtol=1e-5)


CUT = """
model Cut
  Modelica.Blocks.Sources.Sine sine(f = 2);
  Modelica.Blocks.Continuous.Filter filter(
    analogFilter = Modelica.Blocks.Types.AnalogFilter.KIND, order = ORDER, f_cut = 2);
equation
  connect(sine.y, filter.u);
end Cut;
"""


@pytest.mark.parametrize("kind, order", [("Bessel", 3), ("Butterworth", 4),
                                         ("CriticalDamping", 3), ("ChebyshevI", 3)])
def test_filter_coefficients_put_minus_3_db_at_the_cut_off_frequency(kind, order):
    """Filter.base.<kind> (output sizes from the input `order`, run while flattening): a
    normalized filter passes a sine at f_cut with amplitude 1/sqrt(2)."""
    source = CUT.replace("KIND", kind).replace("ORDER", str(order))
    res = _simulate("Cut", source, stop_time=6, intervals=6000, tolerance=1e-8)
    late = res["time"] > 4
    amplitude = np.max(np.abs(res["filter.y"][late]))
    np.testing.assert_allclose(amplitude, 1 / np.sqrt(2), rtol=2e-3)


def test_filter_with_differentiation_simulates():
    """The example FilterWithDifferentiation: a Bessel filter of order 3 (coefficients run
    while flattening) settles on the step's height 0.1 + 1 by 0.9 s, and the integral of
    its differentiated output der1.y is the filter output's change."""
    res = _simulate("Modelica.Blocks.Examples.FilterWithDifferentiation")
    t, y = res["time"], res["Bessel.y"]
    np.testing.assert_allclose(y[-1], 1.1, rtol=1e-3)
    np.testing.assert_allclose(np.trapezoid(res["der1.y"], t), y[-1] - y[0], rtol=2e-3)


def test_filter_example_starts_steady_and_follows_the_step():
    """Modelica.Blocks.Examples.Filter (Streams.error in solveOneNonlinearEquation, a
    function without outputs called as a statement): every filter starts in steady
    state at the step's offset 0.1; the two without overshoot end at its height 1.1."""
    res = _simulate("Modelica.Blocks.Examples.Filter")
    for name in ("CriticalDamping", "Bessel", "Butterworth", "ChebyshevI"):
        np.testing.assert_allclose(res[f"{name}.y"][0], 0.1, rtol=1e-9)
    for name in ("CriticalDamping", "Bessel"):
        np.testing.assert_allclose(res[f"{name}.y"][-1], 1.1, rtol=1e-3)


def test_bus_usage_passes_its_signals_through_expandable_connectors():
    """Blocks.Examples.BusUsage: the declared signals of the expandable ControlBus that
    nothing connects (realSignal2) are not present (spec 9.1.3); the connected ones carry
    their sources' values: the sub-bus's myRealSignal is time, booleanSignal the step."""
    res = _simulate("Modelica.Blocks.Examples.BusUsage")
    t = res["time"]
    np.testing.assert_allclose(res["controlBus.subControlBus.myRealSignal"], t, atol=1e-9)
    np.testing.assert_allclose(res["gain.y"], res["controlBus.realSignal1"], atol=1e-9)
    assert "controlBus.realSignal2" not in res.names


def test_quadrature_lobatto_of_a_partially_applied_function():
    """Math.Nonlinear.Examples.QuadratureLobatto3: s = integral of A*sin(ws*u) over [0, 1]
    by quadratureLobatto(function fun7(A = A, w = ws), 0, 1) = (1 - cos 2)/2; x = s*q for
    the oscillator q = cos(sqrt(3) t)."""
    res = _simulate("Modelica.Math.Nonlinear.Examples.QuadratureLobatto3", tolerance=1e-8)
    np.testing.assert_allclose(res["s"], (1 - np.cos(2)) / 2, rtol=1e-12)
    t = res["time"]
    np.testing.assert_allclose(res["x"], res["s"] * np.cos(np.sqrt(3) * t), rtol=1e-4,
                               atol=1e-6)


ROOT_FINDING = """
model Root
  parameter Real w = 3;
  final parameter Real u = Modelica.Math.Nonlinear.solveOneNonlinearEquation(
    function Modelica.Math.Nonlinear.Examples.UtilityFunctions.fun2(w = w), 0, 1);
  Real residue = 3*u - sin(w*u) - 1;
end Root;
"""


def test_solve_one_nonlinear_equation_of_a_partially_applied_function():
    """Math.Nonlinear.solveOneNonlinearEquation (Brent's method, with Streams.error in its
    body) on fun2(w = 3): 3 u - sin(3 u) - 1 = 0 in [0, 1]."""
    res = _simulate("Root", ROOT_FINDING, stop_time=1, intervals=2)
    assert 0 < res["u"][0] < 1
    np.testing.assert_allclose(res["residue"], 0, atol=1e-12)


def test_dc_machine_with_a_thermal_port_has_no_internal_ambient():
    """Machines.Examples.DCMachines.DCPM_Temperature (useThermalPort = true: the
    redeclared thermalAmbient keeps its condition 'if not useThermalPort' and is absent):
    the armature's power is the mechanical power, the rotor's kinetic power, the power
    stored in the armature inductance and the losses at every point, and the losses heat
    the winding from the ambient 20 degC."""
    res = _simulate("Modelica.Electrical.Machines.Examples.DCMachines.DCPM_Temperature")
    assert not [n for n in res.names if n.startswith("dcpm.thermalAmbient.")]
    pb = "dcpm.powerBalance."
    total = res[pb + "powerMechanical"] + res[pb + "powerInertiaRotor"] + \
        res[pb + "powerInertiaStator"] + res[pb + "lossPowerTotal"] + \
        res["dcpm.la.v"] * res["dcpm.la.i"]
    np.testing.assert_allclose(res[pb + "powerArmature"], total, rtol=0,
                               atol=1e-9 * np.max(np.abs(total)))
    T = res["dcpm.ra.T_heatPort"]
    np.testing.assert_allclose(T[0], 293.15, rtol=1e-9)
    assert T[-1] > 340 and np.all(np.diff(T) > -1e-6)
