"""Block lower triangular (BLT) order of a matched system.

Consumes an `IncidenceGraph` and a `Matching` that pairs every equation with one unknown
(e.g. `match(graph, allowed_vars=selection.unknowns(n))` after state selection) and produces
the `Block`s in evaluation order: each block after every block it uses a variable of.

The dependency graph has an edge k → i when equation i contains an unknown that equation k
solves; its strongly connected components are the blocks (algebraic loops), and a
topological order of the condensation is the evaluation order (Duff & Reid 1978, "An
implementation of Tarjan's algorithm for the block triangularization of a matrix"; Tarjan
1972); the components are found by an iterative Tarjan (`_strong_components`), so 1e5
equations are fine.
Ties between independent blocks go to the one with the smallest equation, so the order is a
function of the input alone.
"""

from __future__ import annotations

import heapq
from collections.abc import Collection

from ..diagnostics import InternalError
from .graph import Block, IncidenceGraph, Matching

__all__ = ["sort_blt"]


def sort_blt(
    graph: IncidenceGraph,
    matching: Matching,
    *,
    unknowns: Collection[int] | None = None,
) -> tuple[Block, ...]:
    """The BLT blocks of `graph` under `matching`, in evaluation order.

    `unknowns` are the variables solved for (default: all); the others are known (states,
    parameters, inputs) and create no dependency. The matching must pair every equation with
    a distinct unknown and leave no unknown unpaired — check the balance with
    `matching.diagnose` first; anything else is a caller bug (`InternalError`).
    """
    solved_by = _check_perfect(graph, matching, unknowns)
    edges = []
    for i, vs in enumerate(graph.eq_vars):
        for j in vs:
            k = solved_by[j]
            if k is not None and k != i:
                edges.append((k, i))
    succ: list[list[int]] = [[] for _ in range(graph.n_eqs)]
    for k, i in edges:
        succ[k].append(i)
    comps = [sorted(c) for c in _strong_components(succ)]
    comps.sort(key=lambda c: c[0])
    return tuple(
        Block(eqs=tuple(c), vars=tuple(matching.var_of_eq[i] for i in c))
        for c in _topological(graph.n_eqs, edges, comps)
    )


def _strong_components(succ: list[list[int]]) -> list[list[int]]:
    """The strongly connected components of the graph with successor lists `succ`
    (Tarjan 1972, iterative: deep chains do not recurse). Written out rather than taken
    from networkx, whose import (0.2 s) a run of a compiled model would otherwise pay
    for the BLT of its initial system (benchmarks/startup.py)."""
    n = len(succ)
    index = [-1] * n
    low = [0] * n
    on_stack = [False] * n
    stack: list[int] = []
    comps: list[list[int]] = []
    counter = 0
    for root in range(n):
        if index[root] >= 0:
            continue
        work = [(root, 0)]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack[root] = True
        while work:
            v, pos = work[-1]
            if pos < len(succ[v]):
                work[-1] = (v, pos + 1)
                w = succ[v][pos]
                if index[w] < 0:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack[w] = True
                    work.append((w, 0))
                elif on_stack[w] and index[w] < low[v]:
                    low[v] = index[w]
                continue
            work.pop()
            if work:
                parent = work[-1][0]
                if low[v] < low[parent]:
                    low[parent] = low[v]
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack[w] = False
                    comp.append(w)
                    if w == v:
                        break
                comps.append(comp)
    return comps


def _check_perfect(graph, matching, unknowns) -> list[int | None]:
    """For each variable, the equation solving it (None for known variables)."""
    if len(matching.var_of_eq) != graph.n_eqs or len(matching.eq_of_var) != graph.n_vars:
        raise InternalError("sort_blt: matching and graph differ in size")
    is_unknown = [unknowns is None] * graph.n_vars
    for j in () if unknowns is None else unknowns:
        is_unknown[j] = True
    solved_by: list[int | None] = [None] * graph.n_vars
    for i, j in enumerate(matching.var_of_eq):
        if j is None or not is_unknown[j] or matching.eq_of_var[j] != i:
            raise InternalError(f"sort_blt: equation {i} is not matched to an unknown")
        solved_by[j] = i
    missing = [j for j in range(graph.n_vars) if is_unknown[j] and solved_by[j] is None]
    if missing:
        raise InternalError(f"sort_blt: unknowns {missing[:10]} are solved by no equation")
    return solved_by


def _topological(n: int, edges: list[tuple[int, int]],
                 comps: list[list[int]]) -> list[list[int]]:
    """Kahn's algorithm on the condensation, smallest leading equation first."""
    comp_of = [0] * n
    for c, eqs in enumerate(comps):
        for i in eqs:
            comp_of[i] = c
    succ: list[list[int]] = [[] for _ in comps]  # repeated edges count in indeg alike
    indeg = [0] * len(comps)
    for k, i in edges:
        a, b = comp_of[k], comp_of[i]
        if a != b:
            succ[a].append(b)
            indeg[b] += 1
    ready = [c for c in range(len(comps)) if indeg[c] == 0]  # comps sorted: c orders by eq
    heapq.heapify(ready)
    order = []
    while ready:
        c = heapq.heappop(ready)
        order.append(comps[c])
        for b in succ[c]:
            indeg[b] -= 1
            if indeg[b] == 0:
                heapq.heappush(ready, b)
    return order
