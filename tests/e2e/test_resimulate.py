"""Re-simulation of a compiled model with other parameter values (issue 11: a design
sweep is made of these): parameters bound through Modelica functions follow the new
values, whether the function can run on symbols (compiled once per binding) or needs
numbers (a while loop on the value: inlined with the numbers at each evaluation).
"""

from __future__ import annotations

import math

import pytest

import pymodelica_lite as pml

SOURCE = """
package Sweep
  function gain "piecewise: 2 a below 1, a + 1 from there; a sum of 3 terms"
    input Real a;
    output Real g;
  algorithm
    if a < 1 then
      g := 2 * a;
    else
      g := a + 1;
    end if;
    for i in 1:3 loop
      g := g + 0;
    end for;
  end gain;
  function halvings "how often a halves until below 1 (a while loop on the value)"
    input Real a;
    output Real n;
  protected
    Real b;
  algorithm
    n := 0;
    b := a;
    while b >= 1 loop
      b := b / 2;
      n := n + 1;
    end while;
  end halvings;
  model Decay
    parameter Real a = 0.5;
    parameter Real k = gain(a);
    parameter Real m = halvings(8 * a);
    Real x(start = 1, fixed = true);
    Real y(start = 1, fixed = true);
  equation
    der(x) = -k * x;
    der(y) = -m * y;
  end Decay;
end Sweep;
"""


def _gain(a: float) -> float:
    return 2 * a if a < 1 else a + 1


def _halvings(b: float) -> int:
    return math.floor(math.log2(b)) + 1 if b >= 1 else 0


@pytest.mark.parametrize("a", [0.25, 0.5, 2.0, 3.0])
def test_function_bound_parameters_follow_a_new_value(a):
    model = pml.compile("Sweep.Decay", source=SOURCE)
    res = model.simulate(stop_time=1.0, tolerance=1e-9, parameters={"a": a})
    assert res["k"][0] == _gain(a)
    assert res["m"][0] == _halvings(8 * a)
    assert res.final("x") == pytest.approx(math.exp(-_gain(a)), rel=1e-6)
    assert res.final("y") == pytest.approx(math.exp(-res["m"][0]), rel=1e-6)
    # and back to the compiled value
    again = model.simulate(stop_time=1.0, tolerance=1e-9)
    assert again["k"][0] == _gain(0.5) and again["m"][0] == _halvings(4.0) == 3
