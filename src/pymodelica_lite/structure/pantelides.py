"""Index reduction on the incidence graph: which equations to differentiate (Pantelides).

Consumes an `IncidenceGraph` and produces an `IndexReduction` — the same graph with the
differentiated equations and the new derivative variables appended (`eq_to_diff`,
`var_to_der` extended) — plus the final `Matching` of the highest-level equations
(`eq_to_diff[i] is None`) to the highest-derivative variables (`var_to_der[j] is None`).
Only the structure changes; the symbolic rebuild (`reassemble`) differentiates the equations.

Algorithm: C. C. Pantelides (1988), "The consistent initialization of differential-algebraic
systems", SIAM J. Sci. Stat. Comput. 9(2), 213–231 (the same loop as
ModelingToolkit.jl's `pantelides!`). For each equation, look for an augmenting path over the
highest-derivative variables only, colouring what the search visits. On failure the coloured
equations are a subset with fewer highest derivatives than equations: differentiate each of
them (the new equation contains the old one's variables and their derivatives), append the
derivative of every coloured variable, move the assignment up one derivative
(`assign(der v) = der(assign(v))`), and retry from the derivative of the equation.

The algorithm terminates exactly when the system is structurally solvable with every variable
and its derivatives lumped into one unknown (Pantelides 1988; Pryce 2001, "A simple
structural analysis method for DAEs", BIT 41(2), 364–394). That is checked first, with one
matching on the lumped graph, so a singular system fails at once with its over-determined
part; a bound on the differentiations (n equations × the highest derivative order, which
bounds the differentiations of a solvable system) backs the check up. Everything is
iterative, with colour stamps instead of cleared arrays and look-ahead pointers that only move
forward, so 1e4 equations take tens of milliseconds and 1e5 well under a second.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..diagnostics import InternalError
from .errors import SingularityTest, StructurallySingular
from .graph import (
    IncidenceGraph,
    IndexReduction,
    Matching,
    StateSelect,
    derivative_chains,
    lump_derivatives,
)
from .matching import diagnose, match

__all__ = ["reduce_index"]


def reduce_index(graph: IncidenceGraph) -> tuple[IndexReduction, Matching]:
    """Pantelides' algorithm: the graph augmented with differentiated equations and new
    derivative variables, and the matching of the highest-level equations to the
    highest-derivative variables.

    Raises `StructurallySingular(eqs, vars)` — original equation indices and base variable
    indices (the undifferentiated variables) of the over-determined part — when no number of
    differentiations can make the system solvable.
    """
    st = _State.load(graph)
    _check_solvable(graph, st)
    bound = max(1, graph.n_eqs) * max(1, max(st.var_order, default=0))
    for k in range(graph.n_eqs):
        if st.eq_to_diff[k] is not None:
            continue  # the input already holds this equation's derivative
        i = k
        while not _augment(st, i):
            if st.eq_level[i] >= bound:
                raise StructurallySingular(
                    tuple(sorted({st.eq_origin[e] for e in st.col_eqs})),
                    tuple(sorted({st.var_base[v] for v in st.col_vars})),
                    SingularityTest.DIFFERENTIATION_BOUND, bound,
                )
            _differentiate(st)
            i = st.eq_to_diff[i]
    return st.result(graph)


# ---------------------------------------------------------------------------------------


@dataclass(slots=True)
class _State:
    """The mutable working copy of the graph and assignment (local to one call)."""

    eq_vars: list[list[int]]
    var_to_der: list[int | None]
    eq_to_diff: list[int | None]
    priority: list[int] | None
    var_of_eq: list[int | None]
    eq_of_var: list[int | None]
    eq_level: list[int]  # differentiations since the original equation
    eq_origin: list[int]  # the original equation it derives from
    var_base: list[int]  # the undifferentiated variable it derives from
    var_order: list[int]  # derivative order relative to var_base
    vcolor: list[int]  # colour stamp of each variable (visited in attempt `stamp`)
    look: list[int]  # per equation: its variables before this index have no free highest
    stamp: int = 0
    col_eqs: list[int] | None = None
    col_vars: list[int] | None = None

    @staticmethod
    def load(graph: IncidenceGraph) -> _State:
        n, m = graph.n_eqs, graph.n_vars
        if len(graph.var_to_der) != m or graph.eq_to_diff and len(graph.eq_to_diff) != n:
            raise InternalError("var_to_der / eq_to_diff do not match the graph's size")
        eq_to_diff = list(graph.eq_to_diff) if graph.eq_to_diff else [None] * n
        var_base, var_order = derivative_chains(graph.var_to_der)
        eq_origin, eq_level = derivative_chains(eq_to_diff)
        return _State(
            eq_vars=[sorted(set(vs)) for vs in graph.eq_vars],
            var_to_der=list(graph.var_to_der),
            eq_to_diff=eq_to_diff,
            priority=list(graph.state_priority) if graph.state_priority else None,
            var_of_eq=[None] * n,
            eq_of_var=[None] * m,
            eq_level=eq_level,
            eq_origin=eq_origin,
            var_base=var_base,
            var_order=var_order,
            vcolor=[0] * m,
            look=[0] * n,
        )

    def result(self, graph: IncidenceGraph) -> tuple[IndexReduction, Matching]:
        """Freeze; the matching keeps only the highest level (lower assignments are the
        stale ones the algorithm moved up)."""
        var_of_eq = tuple(
            j if self.eq_to_diff[i] is None else None for i, j in enumerate(self.var_of_eq)
        )
        eq_of_var = tuple(
            i if self.var_to_der[j] is None else None for j, i in enumerate(self.eq_of_var)
        )
        reduced = IncidenceGraph(
            eq_vars=tuple(tuple(vs) for vs in self.eq_vars),
            n_vars=len(self.var_to_der),
            var_to_der=tuple(self.var_to_der),
            eq_to_diff=tuple(self.eq_to_diff),
            state_priority=tuple(self.priority) if self.priority is not None else (),
            declared=graph.declared, fixed=graph.fixed,
        )
        red = IndexReduction(
            graph=reduced,
            n_original_eqs=graph.n_eqs,
            n_original_vars=graph.n_vars,
            differentiated=tuple(i for i, l in enumerate(self.eq_to_diff) if l is not None),
        )
        return red, Matching(var_of_eq=var_of_eq, eq_of_var=eq_of_var)


def _check_solvable(graph: IncidenceGraph, st: _State) -> None:
    """Raise `StructurallySingular` unless the top equations can be matched when each
    variable and all its derivatives count as one unknown (Pantelides 1988; Pryce 2001)."""
    tops = [i for i in range(graph.n_eqs) if st.eq_to_diff[i] is None]
    lumped = lump_derivatives(graph, tops).graph
    m = match(lumped)
    if all(j is not None for j in m.var_of_eq):
        return
    over, _ = diagnose(lumped, m)
    raise StructurallySingular(
        tuple(sorted({st.eq_origin[tops[t]] for t in over.eqs})), over.vars,
        SingularityTest.LUMPED_MATCHING,
    )


def _augment(st: _State, root: int) -> bool:
    """Pantelides' AUGMENTPATH from equation `root` over the highest-derivative variables,
    with an explicit stack: first any free variable of the equation, else depth-first
    through the uncoloured assigned ones. Records the coloured sets for `_differentiate`."""
    st.stamp += 1
    stamp, vcolor = st.stamp, st.vcolor
    var_to_der, eq_of_var, eq_vars = st.var_to_der, st.eq_of_var, st.eq_vars
    st.col_eqs, st.col_vars = [root], []
    eqs, path, ptr = [root], [], [-1]  # ptr -1: the free-variable look-ahead is still due
    while eqs:
        vs = eq_vars[eqs[-1]]
        if ptr[-1] < 0:
            ptr[-1] = 0
            if _free_highest(st, eqs[-1]):
                path.append(vs[st.look[eqs[-1]]])
                for e, v in zip(eqs, path):
                    st.var_of_eq[e] = v
                    eq_of_var[v] = e
                return True
        p = ptr[-1]
        while p < len(vs) and (var_to_der[vs[p]] is not None or vcolor[vs[p]] == stamp):
            p += 1
        if p == len(vs):
            eqs.pop()
            ptr.pop()
            if path:
                path.pop()
            continue
        j = vs[p]
        ptr[-1] = p + 1
        vcolor[j] = stamp
        st.col_vars.append(j)
        k = eq_of_var[j]  # assigned: the look-ahead found no free variable here
        st.col_eqs.append(k)
        path.append(j)
        eqs.append(k)
        ptr.append(-1)
    return False


def _free_highest(st: _State, i: int) -> bool:
    """Whether equation i has an unassigned highest-derivative variable (left at
    `st.look[i]`). The pointer only moves forward: a variable that is assigned or has a
    derivative stays so, so each equation's list is scanned once in the whole run."""
    vs, q = st.eq_vars[i], st.look[i]
    while q < len(vs) and (st.var_to_der[vs[q]] is not None or st.eq_of_var[vs[q]] is not None):
        q += 1
    st.look[i] = q
    return q < len(vs)


def _differentiate(st: _State) -> None:
    """Pantelides 1988, the differentiation step: derivatives of the coloured variables, then of
    the coloured equations (old variables plus their derivatives), then the assignment moved
    up one level. New indices follow sorted order, for determinism."""
    for j in sorted(st.col_vars):
        new = len(st.var_to_der)
        st.var_to_der[j] = new
        st.var_to_der.append(None)
        st.eq_of_var.append(None)
        st.vcolor.append(0)
        st.var_base.append(st.var_base[j])
        st.var_order.append(st.var_order[j] + 1)
        if st.priority is not None:
            st.priority.append(int(StateSelect.DEFAULT))  # der(v) declares no stateSelect
    for e in sorted(st.col_eqs):
        vs = st.eq_vars[e]
        ders = [st.var_to_der[v] for v in vs]
        if None in ders:
            raise InternalError(f"coloured equation {e} has a variable without derivative")
        new = len(st.eq_vars)
        st.eq_vars.append(sorted(set(vs).union(ders)))
        st.eq_to_diff[e] = new
        st.eq_to_diff.append(None)
        st.var_of_eq.append(None)
        st.look.append(0)
        st.eq_level.append(st.eq_level[e] + 1)
        st.eq_origin.append(st.eq_origin[e])
    for j in st.col_vars:
        dj, de = st.var_to_der[j], st.eq_to_diff[st.eq_of_var[j]]
        st.eq_of_var[dj] = de
        st.var_of_eq[de] = dj
