"""`structure.blt`: BLT blocks in evaluation order on hand-built matched graphs."""

from __future__ import annotations

import pytest
from structure_examples import chain

from pymodelica_lite.diagnostics import InternalError
from pymodelica_lite.structure import Block, IncidenceGraph, Matching
from pymodelica_lite.structure.blt import sort_blt
from pymodelica_lite.structure.matching import match


def _graph(eq_vars, n_vars, var_to_der=None) -> IncidenceGraph:
    return IncidenceGraph(eq_vars=tuple(map(tuple, eq_vars)), n_vars=n_vars,
                          var_to_der=var_to_der or (None,) * n_vars)


def test_three_equation_chain():
    g = chain(3)
    assert sort_blt(g, match(g)) == (
        Block(eqs=(0,), vars=(0,)),
        Block(eqs=(1,), vars=(1,)),
        Block(eqs=(2,), vars=(2,)),
    )


def test_evaluation_order_follows_dependencies_not_indices():
    # e0: x2 = x1 + 1, e1: x1 = x0 + 1, e2: x0 = 1  (the chain written backwards)
    g = _graph([[1, 2], [0, 1], [0]], 3)
    m = match(g)
    assert m.var_of_eq == (2, 1, 0)
    assert sort_blt(g, m) == (
        Block(eqs=(2,), vars=(0,)),
        Block(eqs=(1,), vars=(1,)),
        Block(eqs=(0,), vars=(2,)),
    )


def test_algebraic_loop_is_one_block_with_paired_vars():
    # e0, e1: x + y = 1, x - y = 0 (a loop), e2: z = y
    g = _graph([[0, 1], [0, 1], [1, 2]], 3)
    blocks = sort_blt(g, match(g))
    assert blocks == (Block(eqs=(0, 1), vars=(0, 1)), Block(eqs=(2,), vars=(2,)))


def test_independent_blocks_by_smallest_equation():
    g = _graph([[1], [0], [2]], 3)
    assert [b.eqs for b in sort_blt(g, match(g))] == [(0,), (1,), (2,)]


def test_known_variables_create_no_dependency():
    # x' = -x + y, y = x: with the state x known, der(x) and y are explicit assignments
    # vars: x=0, y=1, der(x)=2
    g = _graph([[0, 1, 2], [0, 1]], 3, var_to_der=(2, None, None))
    unknowns = (1, 2)
    m = match(g, allowed_vars=unknowns)
    assert sort_blt(g, m, unknowns=unknowns) == (
        Block(eqs=(1,), vars=(1,)),
        Block(eqs=(0,), vars=(2,)),
    )


def test_cycle_through_three_equations_and_a_tail():
    # e0 uses x2, e1 uses x0, e2 uses x1: a 3-cycle; e3 uses x2 after it
    g = _graph([[0, 2], [0, 1], [1, 2], [2, 3]], 4)
    blocks = sort_blt(g, match(g))
    assert blocks[0].eqs == (0, 1, 2)
    assert blocks[1] == Block(eqs=(3,), vars=(3,))


def test_incomplete_matching_is_an_internal_error():
    g = _graph([[0], [0]], 1)
    with pytest.raises(InternalError):
        sort_blt(g, match(g))
    g = _graph([[0, 1]], 2)
    with pytest.raises(InternalError):  # unknown 1 is solved by no equation
        sort_blt(g, match(g))


def test_matching_to_a_known_variable_is_an_internal_error():
    g = _graph([[0, 1]], 2)
    m = Matching(var_of_eq=(0,), eq_of_var=(0, None))
    with pytest.raises(InternalError):
        sort_blt(g, m, unknowns=(1,))
