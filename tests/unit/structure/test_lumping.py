"""`structure.graph.lump_derivatives`: a variable and all its derivatives as one unknown.

There were three copies of this merge (the balance diagnosis in api.py, the S501 check in
backend/compile.py, Pantelides' solvability test). The balance diagnosis merged one link
only (`base[der] = var`), so of x, der(x), der(der(x)) it lumped der(der(x)) into der(x)
and der(x) into x, leaving two unknowns where Pantelides 1988 and Pryce 2001 count one;
the other two followed whole chains. The one implementation follows whole chains, whatever
the order of the indices.
"""

from __future__ import annotations

import pytest

from pymodelica_lite.diagnostics import InternalError
from pymodelica_lite.structure import IncidenceGraph
from pymodelica_lite.structure.graph import derivative_chains, lump_derivatives
from pymodelica_lite.structure.matching import diagnose, match


def test_a_chain_of_derivatives_is_one_unknown():
    # x = 0, der(x) = 1, der(der(x)) = 2; e0: der(der(x)) = -x ... e1: x = sin(time)
    g = IncidenceGraph(eq_vars=((0, 2), (0,)), n_vars=3, var_to_der=(1, 2, None))
    lumped = lump_derivatives(g)
    assert lumped.base == (0, 0, 0)
    assert lumped.allowed == [0]
    assert lumped.graph.eq_vars == ((0,), (0,))
    assert lumped.graph.var_to_der == (None, None, None)
    # two equations for one unknown: over-determined (the one-link merge matched both)
    m = match(lumped.graph, allowed_vars=lumped.allowed)
    over, under = diagnose(lumped.graph, m, allowed_vars=lumped.allowed)
    assert over.eqs == (0, 1) and over.vars == (0,) and not under


def test_the_merge_does_not_depend_on_index_order():
    # the derivative chain runs from high to low indices: 2 -> 1 -> 0
    g = IncidenceGraph(eq_vars=((0,), (1, 2)), n_vars=3, var_to_der=(None, 0, 1))
    assert lump_derivatives(g).base == (2, 2, 2)
    assert derivative_chains(g.var_to_der) == ([2, 2, 2], [2, 1, 0])


def test_a_subset_of_equations_keeps_their_order():
    g = IncidenceGraph(eq_vars=((0,), (1, 2), (2,)), n_vars=3, var_to_der=(1, None, None))
    lumped = lump_derivatives(g, [2, 1])
    assert lumped.eqs == (2, 1)
    assert lumped.graph.eq_vars == ((2,), (0, 2))


def test_cyclic_links_are_a_caller_bug():
    with pytest.raises(InternalError):
        derivative_chains((1, 0))
