"""Long and deeply nested expressions (issue 9 §5): a sum or product of 10,000+ terms works
(the chain is walked, not recursed into, and becomes a balanced tree); nesting deeper
than MAX_NESTING levels is refused with a clear error at the expression, never a
RecursionError."""

from __future__ import annotations

import math
import random

import pytest

import pymodelica_lite as pml
from pymodelica_lite.frontend.lower import MAX_NESTING


def _model(expr: str) -> str:
    return ("model D\n  Real x(start = 0.5, fixed = true);\n  Real y;\nequation\n"
            f"  y = {expr};\n  der(x) = -x;\nend D;\n")


def _final(expr: str) -> tuple[float, float]:
    res = pml.compile("D", source=_model(expr)).simulate(stop_time=0.5, tolerance=1e-9)
    return res["x"][-1], res["y"][-1]


def test_a_sum_of_20000_terms_with_signs():
    rng = random.Random(7)
    signs = [rng.choice("+-") for _ in range(19_999)]
    expr = "x " + " ".join(f"{s} x" for s in signs)
    coeff = 1 + sum(1 if s == "+" else -1 for s in signs)
    x, y = _final(expr)
    assert abs(x - 0.5 * math.exp(-0.5)) < 1e-6
    assert abs(y - coeff * x) < 1e-9 * max(1.0, abs(coeff))


def test_a_product_of_10000_factors():
    expr = " * ".join(["(1 + 1e-4*x)"] * 10_000)
    x, y = _final(expr)
    assert abs(y - (1 + 1e-4 * x) ** 10_000) < 1e-9 * y


def test_a_short_chain_keeps_its_left_to_right_form():
    flat = pml.flatten("D", source=_model("x - 1 + x*2 - 3"))
    from pymodelica_lite.flat.printer import print_flat

    assert "y = x - 1 + x * 2 - 3;" in print_flat(flat)


def test_nesting_up_to_the_limit_works():
    n = MAX_NESTING - 2
    x, y = _final("abs(" * n + "-x" + ")" * n)
    assert abs(y - x) < 1e-12


@pytest.mark.parametrize("expr", [
    "abs(" * (MAX_NESTING + 50) + "x" + ")" * (MAX_NESTING + 50),
    "".join(f"if x > {i} then {i} else " for i in range(5000)) + "0",
])
def test_deeper_nesting_is_refused_at_the_expression(expr):
    with pytest.raises(pml.PmlError) as info:
        pml.compile("D", source=_model(expr))
    d = info.value.diagnostics[0]
    assert d.code == "F409" and f"more than {MAX_NESTING} levels" in d.message
    assert d.span is not None and d.span.line == 5 and "intermediate variables" in d.hint
