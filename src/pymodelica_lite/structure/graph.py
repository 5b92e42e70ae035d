"""Integer graph IR of structural analysis: equations and variables as indices.

Consumed and produced by the structure passes (`matching`, `pantelides`,
`dummy_derivatives`, `blt`); built from a flat model by `structure.incidence` and turned
back into symbolic equations by `structure.reassemble`. Names live in side tables, never in
the algorithms (ModelingToolkit.jl keeps the same split: `pantelides!` works on the graph,
`pantelides_reassemble` rebuilds the equations).

Variables are the unknowns *and* their derivatives: variable `j` whose derivative appears
has `var_to_der[j] = k`, the index of the variable `der(j)` (and `der_to_var[k] = j`).
Equation `i` that was differentiated has `eq_to_diff[i] = l`, the index of `d/dt` of it.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

from ..diagnostics import InternalError


class StateSelect(enum.IntEnum):
    """Modelica's `stateSelect` attribute (spec 4.9.3) as the integer priority stored in
    `IncidenceGraph.state_priority`: higher means "rather a state"."""

    NEVER = 0
    AVOID = 1
    DEFAULT = 2
    PREFER = 3
    ALWAYS = 4


@dataclass(frozen=True, slots=True)
class IncidenceGraph:
    """Which variables occur in which equations, and the derivative links."""

    eq_vars: tuple[tuple[int, ...], ...]  # for each equation, the variables it contains
    n_vars: int
    var_to_der: tuple[int | None, ...]  # len n_vars
    eq_to_diff: tuple[int | None, ...] = ()  # len n_eqs (empty: nothing differentiated)
    # priorities for state selection (Modelica StateSelect: 0 never, 1 avoid, 2 default,
    # 3 prefer, 4 always), one per variable; empty means all default
    state_priority: tuple[int, ...] = ()
    # variables 0 .. declared-1 are the model's own unknowns, the rest der(x) variables
    # (None: only the variables that are no derivative count as declared); a derivative
    # alias v = der(x) is a declared variable that is a derivative (state selection keeps
    # declared variables as states rather than der(x) variables)
    declared: int | None = None
    # the variables with a fixed start value (`fixed = true`): among equal priorities
    # state selection keeps them as states
    fixed: frozenset[int] = frozenset()

    @property
    def n_eqs(self) -> int:
        return len(self.eq_vars)

    def der_to_var(self) -> list[int | None]:
        out: list[int | None] = [None] * self.n_vars
        for j, k in enumerate(self.var_to_der):
            if k is not None:
                out[k] = j
        return out

    def var_eqs(self) -> list[list[int]]:
        out: list[list[int]] = [[] for _ in range(self.n_vars)]
        for i, vs in enumerate(self.eq_vars):
            for j in vs:
                out[j].append(i)
        return out

    def diff_to_eq(self) -> list[int | None]:
        """For each equation, the equation it is the derivative of (or None)."""
        out: list[int | None] = [None] * self.n_eqs
        for i, l in enumerate(self.eq_to_diff):
            if l is not None:
                out[l] = i
        return out

    def priority(self, j: int) -> int:
        """The state priority of variable j (`StateSelect.DEFAULT` when none is stored)."""
        return self.state_priority[j] if self.state_priority else int(StateSelect.DEFAULT)


def derivative_chains(to_next: tuple[int | None, ...] | list[int | None]
                      ) -> tuple[list[int], list[int]]:
    """For links i -> to_next[i] (a variable to its derivative, an equation to the one
    differentiated from it), each node's root (the undifferentiated variable or the
    original equation) and its depth below it. A cycle is a caller bug."""
    n = len(to_next)
    has_prev = [False] * n
    for k in to_next:
        if k is not None:
            has_prev[k] = True
    root, depth = list(range(n)), [0] * n
    seen = 0
    for r in range(n):
        if has_prev[r]:
            continue
        k, d = r, 0
        while k is not None:
            root[k], depth[k] = r, d
            seen += 1
            k, d = to_next[k], d + 1
            if d > n:
                raise InternalError("cyclic derivative links")
    if seen != n:
        raise InternalError("cyclic derivative links")
    return root, depth


@dataclass(frozen=True, slots=True)
class LumpedGraph:
    """A graph in which each variable stands for itself and all its derivatives (the
    structural solvability test of Pantelides 1988 and Pryce 2001, and the balance
    diagnosis): row t is equation `eqs[t]` of the source graph over the base variables;
    `base[j]` is the undifferentiated variable of source variable j. Only base variables
    occur (`allowed`); there are no derivative links."""

    graph: IncidenceGraph
    base: tuple[int, ...]
    eqs: tuple[int, ...]

    @property
    def allowed(self) -> list[int]:
        """The base variables, sorted: the unknowns of the lumped system."""
        return sorted(set(self.base))


def lump_derivatives(graph: IncidenceGraph, eqs: list[int] | None = None) -> LumpedGraph:
    """`graph` with every variable merged with its derivatives (through whole chains:
    der(der(x)) is x too), restricted to the equations `eqs` (default all)."""
    base, _ = derivative_chains(graph.var_to_der)
    rows = list(range(graph.n_eqs)) if eqs is None else list(eqs)
    lumped = IncidenceGraph(
        eq_vars=tuple(tuple(sorted({base[j] for j in graph.eq_vars[i]})) for i in rows),
        n_vars=graph.n_vars,
        var_to_der=(None,) * graph.n_vars,
    )
    return LumpedGraph(graph=lumped, base=tuple(base), eqs=tuple(rows))


@dataclass(frozen=True, slots=True)
class Matching:
    """A (partial) matching: `eq_of_var[j]` is the equation that solves variable j (or
    None); `var_of_eq[i]` the variable equation i solves (or None)."""

    var_of_eq: tuple[int | None, ...]
    eq_of_var: tuple[int | None, ...]


@dataclass(frozen=True, slots=True)
class Subsystem:
    """A set of equations and variables (sorted indices), e.g. the over- or under-determined
    part of a Dulmage-Mendelsohn decomposition (`matching.diagnose`)."""

    eqs: tuple[int, ...] = ()
    vars: tuple[int, ...] = ()

    def __bool__(self) -> bool:
        return bool(self.eqs or self.vars)


@dataclass(frozen=True, slots=True)
class Block:
    """One strongly connected block of the BLT form, in evaluation order: equations and
    the variables they solve together (a single pair for an explicit assignment).
    `eqs` is sorted and `vars[k]` is the variable matched to `eqs[k]`."""

    eqs: tuple[int, ...]
    vars: tuple[int, ...]


@dataclass(frozen=True, slots=True)
class IndexReduction:
    """The result of Pantelides: the augmented graph (new derivative variables and
    differentiated equations appended) and how many times each equation was differentiated."""

    graph: IncidenceGraph
    n_original_eqs: int
    n_original_vars: int
    differentiated: tuple[int, ...] = field(default=())  # equations that got a derivative

    def times_differentiated(self) -> tuple[int, ...]:
        """For each original equation, how many times it was differentiated."""
        nxt = self.graph.eq_to_diff
        out = []
        for i in range(self.n_original_eqs):
            n, k = 0, i
            while nxt and nxt[k] is not None:
                k = nxt[k]
                n += 1
            out.append(n)
        return tuple(out)


@dataclass(frozen=True, slots=True)
class DummyLevel:
    """One level of the dummy-derivative selection (Mattsson & Söderlind 1993): the
    differentiated equations H_i of the level, the candidate derivatives occurring in them,
    and the |H_i| chosen as dummies. Another structurally valid choice of the level is any
    |H_i| candidates that can be matched to `eqs` — what a dynamic (run-time) selection
    would pivot among."""

    eqs: tuple[int, ...]
    candidates: tuple[int, ...]
    dummies: tuple[int, ...]


def level_parts(graph: IncidenceGraph, levels) -> dict[tuple[str, int], tuple[str, int]]:
    """The connected parts of dummy-derivative levels: every level equation ("e", i) and
    candidate ("v", d) mapped to its part's representative (its least key). A candidate
    joins the level equations it occurs in and its integral (the variable it is the
    derivative of); an equation joins the one it was differentiated from. These are the
    blocks the run-time selection works on (`backend/dynamic_states.py`) and whose sizes
    the preferred derivative extensions are limited by (`structure/preferred.py`)."""
    parent: dict[tuple[str, int], tuple[str, int]] = {}

    def find(a):
        while parent.setdefault(a, a) != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    def union(a, b):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)

    var_eqs, diff_to_eq, pred = graph.var_eqs(), graph.diff_to_eq(), graph.der_to_var()
    for lv in levels:
        eqs = set(lv.eqs)
        for d in lv.candidates:
            find(("v", d))
            for i in var_eqs[d]:
                if i in eqs:
                    union(("v", d), ("e", i))
            if pred[d] is not None:
                union(("v", d), ("v", pred[d]))
        for i in lv.eqs:
            find(("e", i))
            if diff_to_eq[i] is not None:
                union(("e", i), ("e", diff_to_eq[i]))
    return {k: find(k) for k in list(parent)}


@dataclass(frozen=True, slots=True)
class StateSelection:
    """Dummy-derivative state selection on the reduced graph: which variables are states
    (integrated), which derivatives are dummies (treated as algebraic unknowns)."""

    states: tuple[int, ...]  # variables j whose der(j) stays a derivative
    dummies: tuple[int, ...]  # derivative variables turned into algebraic unknowns
    levels: tuple[DummyLevel, ...] = ()  # highest differentiation level first

    def unknowns(self, n_vars: int) -> tuple[int, ...]:
        """The unknowns of the index-1 system: every variable that is not a state (the
        dummies, the algebraic variables and the derivatives of the states)."""
        states = set(self.states)
        return tuple(j for j in range(n_vars) if j not in states)
