"""Preferred derivative aliases as state candidates: der(v) for `v = der(x)` with
`stateSelect = prefer` (or always) when no equation holds der(v).

Consumes an `IncidenceGraph` (from `incidence.build_system`, with derivative aliases
linked); produces the variables to extend (`preferred_derivatives`) and the graph with a
derivative variable appended for each (`with_derivatives`), which no equation contains yet.

Why: a relative velocity `v_rel = der(s_rel)` (stateSelect prefer) whose derivative
appears nowhere is a highest derivative, so Pantelides solves the differentiated position
constraint `v_rel = v_mass` for it and the dummy derivatives can only make v_rel a dummy
(the mass keeps s and v as states). Declaring der(v_rel) an unknown makes v_rel a state
candidate: Pantelides then differentiates that constraint once more (`der(v_rel) =
a_mass`), and the stateSelect-weighted choice keeps s_rel and v_rel, as Dymola does for
the Translational and Rotational examples. This stays a valid index reduction: the extra
unknown raises the declared order of s_rel by one, and Pantelides' result is a structurally
index-1 system of equations the solution satisfies, with the same number of states (the
degrees of freedom do not depend on the declared orders: Pryce 2001, BIT 41(2), the offsets
c_i, d_j of any transversal that meets the dual's equalities give the same sum). When the
selection still leaves such a v no state, the caller removes its extension (the extra
differentiations would be for nothing) and reduces again.
"""

from __future__ import annotations

from .graph import IncidenceGraph, StateSelect, level_parts

__all__ = ["coupled_sizes", "preferred_derivatives", "with_derivatives"]


def preferred_derivatives(graph: IncidenceGraph) -> list[int]:
    """The declared variables that are derivatives (derivative aliases), have
    stateSelect prefer or always and no derivative of their own, in index order."""
    if graph.declared is None or not graph.state_priority:
        return []
    is_der = [False] * graph.n_vars
    for k in graph.var_to_der:
        if k is not None:
            is_der[k] = True
    return [j for j in range(graph.declared)
            if is_der[j] and graph.var_to_der[j] is None
            and graph.priority(j) >= StateSelect.PREFER]


def with_derivatives(graph: IncidenceGraph, variables: list[int]) -> IncidenceGraph:
    """`graph` with a new variable der(j) for each j of `variables` (appended in that
    order, with the default priority; no equation contains them)."""
    var_to_der = list(graph.var_to_der)
    n = graph.n_vars
    for k, j in enumerate(variables):
        var_to_der[j] = n + k
    var_to_der.extend([None] * len(variables))
    priority = graph.state_priority
    if priority:
        priority = tuple(priority) + (int(StateSelect.DEFAULT),) * len(variables)
    return IncidenceGraph(graph.eq_vars, n + len(variables), tuple(var_to_der),
                          graph.eq_to_diff, priority, declared=graph.declared,
                          fixed=graph.fixed)


def coupled_sizes(graph: IncidenceGraph, levels, variables: list[int]) -> dict[int, int]:
    """For each of `variables` (extended by `with_derivatives`), the number of level
    equations in the connected part of the dummy-derivative levels that holds its
    derivative: equations joined to their candidates, to the equation each was
    differentiated from, and candidates to their integrals (the blocks the run-time
    selection works on, `backend/dynamic_states.py`). 0 when its derivative is in no
    level."""
    root = level_parts(graph, levels)
    count: dict[tuple[str, int], int] = {}
    for lv in levels:
        for i in lv.eqs:
            r = root[("e", i)]
            count[r] = count.get(r, 0) + 1
    out = {}
    for j in variables:
        key = ("v", graph.var_to_der[j])
        out[j] = count.get(root[key], 0) if key in root else 0
    return out
