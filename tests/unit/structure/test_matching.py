"""`structure.matching`: maximum matching (Hopcroft–Karp, iterative) and the
Dulmage–Mendelsohn diagnosis, on hand-built graphs."""

from __future__ import annotations

import random

import networkx as nx
import pytest
from structure_examples import chain

from pymodelica_lite.diagnostics import InternalError
from pymodelica_lite.structure import IncidenceGraph, Matching, Subsystem
from pymodelica_lite.structure.matching import diagnose, match


def _graph(eq_vars, n_vars) -> IncidenceGraph:
    return IncidenceGraph(eq_vars=tuple(map(tuple, eq_vars)), n_vars=n_vars,
                          var_to_der=(None,) * n_vars)


def test_three_equation_chain_adjacency_and_matching():
    g = chain(3)  # x0 = 1; x1 = x0 + 1; x2 = x1 + 1
    assert g.eq_vars == ((0,), (0, 1), (1, 2))
    assert g.var_eqs() == [[0, 1], [1, 2], [2]]
    m = match(g)
    assert m == Matching(var_of_eq=(0, 1, 2), eq_of_var=(0, 1, 2))


def test_ties_go_to_the_smallest_index():
    m = match(_graph([[0, 1], [0, 1]], 2))
    assert m.var_of_eq == (0, 1)


def test_augmenting_path_reassigns_an_earlier_equation():
    # greedy gives e0 -> v0 and leaves e1 stuck; the augmenting path moves e0 to v1
    m = match(_graph([[0, 1], [0]], 2))
    assert m.var_of_eq == (1, 0)
    assert m.eq_of_var == (1, 0)


def test_unsorted_and_repeated_incidence_is_normalised():
    assert match(_graph([[1, 0, 1], [0]], 2)) == match(_graph([[0, 1], [0]], 2))


def test_allowed_vars_restricts_the_matching():
    # x' = -x with x known (a state): only der(x) may be matched
    g = IncidenceGraph(eq_vars=((0, 1),), n_vars=2, var_to_der=(1, None))
    assert match(g).var_of_eq == (0,)
    assert match(g, allowed_vars={1}).var_of_eq == (1,)
    assert match(g, allowed_vars=()).var_of_eq == (None,)


def test_out_of_range_variable_is_an_internal_error():
    with pytest.raises(InternalError):
        match(_graph([[0, 3]], 2))


@pytest.mark.parametrize("seed", range(40))
def test_cardinality_matches_networkx_on_random_graphs(seed):
    rnd = random.Random(seed)
    n_eqs, n_vars = rnd.randint(1, 25), rnd.randint(1, 25)
    eq_vars = [rnd.sample(range(n_vars), rnd.randint(0, min(4, n_vars))) for _ in range(n_eqs)]
    m = match(_graph(eq_vars, n_vars))
    # a valid matching: consistent both ways and along edges
    for i, j in enumerate(m.var_of_eq):
        if j is not None:
            assert j in eq_vars[i] and m.eq_of_var[j] == i
    assert sum(i is not None for i in m.eq_of_var) == sum(j is not None for j in m.var_of_eq)
    b = nx.Graph()
    b.add_nodes_from(("e", i) for i in range(n_eqs))
    b.add_nodes_from(("v", j) for j in range(n_vars))
    b.add_edges_from((("e", i), ("v", j)) for i, vs in enumerate(eq_vars) for j in vs)
    ref = nx.bipartite.hopcroft_karp_matching(b, top_nodes=[("e", i) for i in range(n_eqs)])
    assert sum(j is not None for j in m.var_of_eq) == len(ref) // 2
    # maximum means no alternating path from a free equation to a free variable
    over, under = diagnose(_graph(eq_vars, n_vars), m)
    assert not set(over.vars) & set(under.vars)


# --- diagnose ------------------------------------------------------------------------


def test_diagnose_perfect_matching_is_empty():
    g = chain(3)
    over, under = diagnose(g, match(g))
    assert over == Subsystem() and under == Subsystem()
    assert not over and not under


def test_diagnose_over_determined():
    # e0: x = 1, e1: x = 2 (one too many for x), e2: y = x
    g = _graph([[0], [0], [0, 1]], 2)
    over, under = diagnose(g, match(g))
    assert over == Subsystem(eqs=(0, 1), vars=(0,))
    assert under == Subsystem()


def test_diagnose_under_determined():
    # e0: x = 1, e1: y + z = x (y and z share one equation)
    g = _graph([[0], [0, 1, 2]], 3)
    over, under = diagnose(g, match(g))
    assert over == Subsystem()
    assert under == Subsystem(eqs=(1,), vars=(1, 2))


def test_diagnose_variable_in_no_equation_is_under_determined():
    g = _graph([[0]], 2)
    over, under = diagnose(g, match(g))
    assert under == Subsystem(eqs=(), vars=(1,))


def test_diagnose_both_parts_at_once():
    # vars a=0, b=1, c=2, d=3: {e0: a, e1: a} over-determined; e2: b + c + d = 0 with
    # e3: d = 1 leaves b and c to one equation (d is well determined by e3)
    g = _graph([[0], [0], [1, 2, 3], [3]], 4)
    over, under = diagnose(g, match(g))
    assert over == Subsystem(eqs=(0, 1), vars=(0,))
    assert under == Subsystem(eqs=(2,), vars=(1, 2))


def test_diagnose_respects_allowed_vars():
    # x' = f(x), x known: balanced once the state x is left out
    g = IncidenceGraph(eq_vars=((0, 1),), n_vars=2, var_to_der=(1, None))
    m = match(g, allowed_vars=[1])
    assert diagnose(g, m, allowed_vars=[1]) == (Subsystem(), Subsystem())
    assert diagnose(g, m)[1] == Subsystem(eqs=(0,), vars=(0, 1))


def test_diagnose_rejects_a_matching_that_is_not_maximum():
    g = _graph([[0, 1], [0]], 2)
    not_maximum = Matching(var_of_eq=(0, None), eq_of_var=(0, None))
    with pytest.raises(InternalError):
        diagnose(g, not_maximum)
