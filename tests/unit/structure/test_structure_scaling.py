"""Scaling and determinism of the structure passes: 1e4-equation graphs, augmenting paths
longer than Python's recursion limit, and identical results on repeated runs.

The time bounds are generous (5 s where the passes take tens of milliseconds) and only catch
quadratic blow-ups; real figures come from `benchmarks/structure.py`.
"""

from __future__ import annotations

import sys
import time

import structure_examples as ex

from pymodelica_lite.structure import IncidenceGraph, Subsystem
from pymodelica_lite.structure.blt import sort_blt
from pymodelica_lite.structure.dummy_derivatives import select_states
from pymodelica_lite.structure.matching import diagnose, match
from pymodelica_lite.structure.pantelides import reduce_index

BOUND = 5.0  # seconds; the passes take ~0.01-0.05 s at this size


def _timed(f, *args, **kwargs):
    t0 = time.perf_counter()
    out = f(*args, **kwargs)
    return out, time.perf_counter() - t0


def _full_pipeline(g: IncidenceGraph):
    red, m = reduce_index(g)
    sel = select_states(red, m)
    unknowns = sel.unknowns(red.graph.n_vars)
    mm = match(red.graph, allowed_vars=unknowns)
    return red, m, sel, mm, sort_blt(red.graph, mm, unknowns=unknowns)


def test_chain_of_10000_equations():
    n = 10_000
    g = ex.chain(n)
    m, t_match = _timed(match, g)
    assert m.var_of_eq == tuple(range(n))
    blocks, t_blt = _timed(sort_blt, g, m)
    assert [b.eqs for b in blocks] == [(i,) for i in range(n)]
    (red, _), t_red = _timed(reduce_index, g)
    assert red.differentiated == ()
    assert max(t_match, t_blt, t_red) < BOUND


def test_augmenting_path_longer_than_the_recursion_limit():
    # greedy assigns e_i -> x_i; the last equation needs x_0, which frees only along the
    # whole chain: one augmenting path through n equations
    n = max(20_000, 2 * sys.getrecursionlimit())
    g = IncidenceGraph(eq_vars=tuple((i, i + 1) for i in range(n)) + ((0,),),
                       n_vars=n + 1, var_to_der=(None,) * (n + 1))
    m, t = _timed(match, g)
    assert m.var_of_eq[n] == 0 and m.var_of_eq[:3] == (1, 2, 3)
    assert diagnose(g, m) == (Subsystem(), Subsystem())  # no RecursionError
    assert all(j is not None for j in m.var_of_eq)
    (red, pm), t_red = _timed(reduce_index, g)  # Pantelides walks the same path
    assert pm.var_of_eq[n] == 0 and red.differentiated == ()
    assert max(t, t_red) < BOUND


def test_index2_system_with_10000_variables():
    g = ex.index2_chain(3334)  # 10,001 variables, 6,667 equations
    assert g.n_vars > 10_000
    (red, m, sel, mm, blocks), t = _timed(_full_pipeline, g)
    m_states = 3334
    # every constraint is differentiated once, and one state is left
    assert red.times_differentiated() == (0,) * m_states + (1,) * (m_states - 1)
    assert len(sel.states) == 1 and len(sel.dummies) == m_states - 1
    assert all(j is not None for j in mm.var_of_eq)
    assert sum(len(b.eqs) for b in blocks) == red.graph.n_eqs
    assert t < BOUND


def test_1000_rigidly_attached_masses():
    b = ex.rigid_masses(1000)
    (red, m, sel, mm, blocks), t = _timed(_full_pipeline, b.graph())
    assert len(sel.states) == 2
    assert t < BOUND


def test_repeated_runs_give_identical_results():
    for make in (lambda: ex.pendulum().graph(), lambda: ex.rigid_masses(5).graph(),
                 lambda: ex.index2_chain(50), lambda: ex.ideal_gear().graph()):
        first = _full_pipeline(make())
        for _ in range(3):
            assert _full_pipeline(make()) == first


def test_result_does_not_depend_on_the_order_within_equations():
    g = ex.rigid_masses(4).graph()
    flipped = IncidenceGraph(eq_vars=tuple(tuple(reversed(e)) for e in g.eq_vars),
                             n_vars=g.n_vars, var_to_der=g.var_to_der)
    assert _full_pipeline(flipped) == _full_pipeline(g)
