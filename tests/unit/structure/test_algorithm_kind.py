"""An algorithm section made a function is known by its kind, not by its name
(structure/algorithms.py, structure/incidence.py)."""

from __future__ import annotations

import dataclasses

import pymodelica_lite as pml
from pymodelica_lite.flat import ir as F
from pymodelica_lite.structure.algorithms import algorithms_as_equations
from pymodelica_lite.structure.incidence import build_system

SOURCE = """
model A
  Real x(start = 1, fixed = true);
  Real y;
equation
  der(x) = -y;
algorithm
  y := 2*x;
end A;
"""


def test_the_section_becomes_a_function_of_kind_algorithm():
    flat = pml.flatten("A", source=SOURCE)
    model = algorithms_as_equations(flat)
    (fn,) = model.functions
    assert fn.kind is F.FunctionKind.ALGORITHM
    system = build_system(flat)
    assert "(the algorithm section)" in system.equations[-1].text


def test_a_function_of_kind_function_is_an_equation_whatever_its_name():
    model = algorithms_as_equations(pml.flatten("A", source=SOURCE))
    (fn,) = model.functions
    plain = dataclasses.replace(model, functions=(dataclasses.replace(
        fn, kind=F.FunctionKind.FUNCTION),))
    texts = [eq.text for eq in build_system(plain).equations]
    assert not any("algorithm section" in t for t in texts)
    assert any(t.startswith("y = ") for t in texts)
