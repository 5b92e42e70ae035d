"""The spanning-tree construction of virtual connection graphs (spec 9.4.2) on hand-built
graphs: which roots are selected, which connects are broken, rooted and the refusals."""

from __future__ import annotations

import pytest

from pymodelica_lite.diagnostics import Span
from pymodelica_lite.errors import FlattenError
from pymodelica_lite.frontend.connection_graph import (
    BRANCH,
    POTENTIAL_ROOT,
    ROOT,
    GraphStatement,
    OptionalEdge,
    span_forest,
)

S = Span("<test>", 1, 1, 1, 2)


def _edges(*pairs: tuple[str, str]) -> list[OptionalEdge]:
    return [OptionalEdge(a, b, i, S) for i, (a, b) in enumerate(pairs)]


def _st(kind: str, *nodes: str, priority: int = 0) -> GraphStatement:
    return GraphStatement(kind, nodes, S, priority)


def test_a_chain_from_a_root_breaks_nothing_and_orders_the_branches():
    # world.b -- j.a =branch= j.b -- body.a (a potential root, not selected)
    forest = span_forest([], _edges(("w.b", "j.a"), ("j.b", "body.a")),
                         [_st(ROOT, "w.b"), _st(BRANCH, "j.a", "j.b"),
                          _st(POTENTIAL_ROOT, "body.a")])
    assert forest.roots == {"w.b"} and not forest.broken
    assert forest.depth == {"w.b": 0, "j.a": 1, "j.b": 2, "body.a": 3}
    assert forest.rooted("j.a", S) and not forest.is_root("body.a")


def test_a_loop_breaks_the_connect_reached_last_breadth_first():
    # root r; two branches s1, s2 from r to m: r-s1.a, s1.b-m, m-s2.a, s2.b-r
    edges = _edges(("r", "s1.a"), ("s1.b", "m"), ("m", "s2.a"), ("s2.b", "r"))
    sts = [_st(ROOT, "r"), _st(BRANCH, "s1.a", "s1.b"), _st(BRANCH, "s2.a", "s2.b"),
           _st(POTENTIAL_ROOT, "m")]
    forest = span_forest([], edges, sts)
    assert forest.broken == {2}  # m -- s2.a
    assert forest.rooted("s1.a", S) and not forest.rooted("s2.a", S)


def test_without_a_definite_root_the_lowest_priority_number_wins_then_the_first():
    edges = _edges(("a", "b"), ("b", "c"))
    sts = [_st(POTENTIAL_ROOT, "a", priority=2), _st(POTENTIAL_ROOT, "b", priority=1),
           _st(POTENTIAL_ROOT, "c", priority=1)]
    assert span_forest([], edges, sts).roots == {"b"}
    sts = [_st(POTENTIAL_ROOT, n) for n in ("c", "a", "b")]
    assert span_forest([], edges, sts).roots == {"c"}  # the first declared among equals


def test_separate_graphs_get_a_root_each_and_definite_roots_beat_potential_ones():
    edges = _edges(("a", "b"), ("c", "d"))
    sts = [_st(POTENTIAL_ROOT, "a"), _st(POTENTIAL_ROOT, "b"), _st(ROOT, "d"),
           _st(POTENTIAL_ROOT, "c")]
    assert span_forest([], edges, sts).roots == {"a", "d"}


def test_two_definite_roots_joined_by_a_connect_make_two_trees():
    edges = _edges(("r1", "x"), ("x", "r2"))
    forest = span_forest([], edges, [_st(ROOT, "r1"), _st(ROOT, "r2")])
    assert forest.roots == {"r1", "r2"} and len(forest.broken) == 1


def test_refusals():
    with pytest.raises(FlattenError, match="has no root"):
        span_forest([], _edges(("a", "b")), [_st(BRANCH, "b", "c")])
    with pytest.raises(FlattenError, match="closes a loop of branches"):
        span_forest([], [], [_st(ROOT, "a"), _st(BRANCH, "a", "b"), _st(BRANCH, "b", "a")])
    with pytest.raises(FlattenError, match="both definite roots"):
        span_forest([], [], [_st(ROOT, "a"), _st(BRANCH, "a", "b"), _st(ROOT, "b")])
    forest = span_forest([], [], [_st(ROOT, "a"), _st(BRANCH, "a", "b"), _st(BRANCH, "a", "c")])
    with pytest.raises(FlattenError, match="needs exactly one"):
        forest.rooted("a", S)
